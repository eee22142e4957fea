//! `orchestrator optimize`: a particle swarm or CMA-ES over the controller's parameters, its run
//! directory, and the replay of the best gait (plots, the viewer page, summary).

use std::path::PathBuf;

use clap::Args;

use crate::report::{add_summary_to_best_json, best_gait, fitness_plot};
use crate::error::Error;
use crate::locate;

pub(crate) mod mpi;

/// The report's iteration count: the default of `optimize --iterations` and of the benchmark's
/// full run.
pub const DEFAULT_ITERATIONS: usize = 300;

/// The report's swarm size: the default of `optimize --particles`.
pub const DEFAULT_PARTICLES: usize = 60;

/// CMA-ES's default budget: the swarm's default run, 60 × 300 evaluations.
pub const DEFAULT_EVALUATIONS: u64 = (DEFAULT_PARTICLES * DEFAULT_ITERATIONS) as u64;

/// A resolved [`GaitRequestArgs`]: the speed, the CPG frequency's bounds and the force limit.
pub type GaitRequest = (Option<f64>, Option<(f64, f64)>, Option<f64>);

/// What the walking objective asks for beyond its fitness function, shared by `optimize` and
/// `bench-optimize`.
#[derive(Debug, Clone, Args)]
pub struct GaitRequestArgs {
    /// Requested speed (m/s) of the effort and speed-target fitness functions [default: 1.33].
    #[arg(long)]
    pub speed: Option<f64>,
    /// Bounds LO,HI (Hz) of the CPG frequency, optimised as a 73rd parameter [default with
    /// --fitness effort: 0.5,1.3; otherwise the report's fixed 1 Hz].
    #[arg(long, value_parser = parse_bounds)]
    pub frequency_bounds: Option<(f64, f64)>,
    /// Keep the CPG at its 1 Hz with --fitness effort (the report's 72 parameters).
    #[arg(long, conflicts_with = "frequency_bounds")]
    pub fixed_frequency: bool,
    /// The effort fitness's limit on the filtered vertical foot forces (body weights)
    /// [default: 1.5].
    #[arg(long)]
    pub grf_limit: Option<f64>,
}

impl GaitRequestArgs {
    /// The objective settings' speed, frequency bounds and force limit for `fitness`; a speed
    /// or force limit that `fitness` would ignore is refused rather than dropped.
    pub fn resolve(
        &self,
        fitness: crate::walking::scoring::FitnessKind,
    ) -> Result<GaitRequest, Error> {
        use crate::walking::scoring::FitnessKind;
        if self.speed.is_some() && !matches!(fitness, FitnessKind::Effort | FitnessKind::SpeedTarget) {
            return Err(Error::Usage(format!(
                "--speed applies to --fitness effort and speed-target, not {fitness}"
            )));
        }
        if self.grf_limit.is_some() && fitness != FitnessKind::Effort {
            return Err(Error::Usage(format!("--grf-limit applies to --fitness effort, not {fitness}")));
        }
        let bounds = match (self.frequency_bounds, self.fixed_frequency) {
            (Some(bounds), _) => Some(bounds),
            (None, true) => None,
            (None, false) => fitness.asks_for_speed().then_some(crate::walking::objective::DEFAULT_FREQUENCY_BOUNDS),
        };
        Ok((self.speed, bounds, self.grf_limit))
    }
}

impl GaitRequestArgs {
    /// A resumed run evaluates the objective it started with: a request given with `--resume`
    /// is refused rather than ignored.
    pub fn refuse_on_resume(&self, dir: &std::path::Path) -> Result<(), Error> {
        let given = [
            ("--speed", self.speed.is_some()),
            ("--frequency-bounds", self.frequency_bounds.is_some()),
            ("--fixed-frequency", self.fixed_frequency),
            ("--grf-limit", self.grf_limit.is_some()),
        ];
        match given.iter().find(|(_, given)| *given) {
            Some((flag, _)) => Err(Error::Usage(format!(
                "{flag} cannot change a resumed run: {} continues with the objective it started with",
                dir.display()
            ))),
            None => Ok(()),
        }
    }
}

/// The objective's parameters read from the gait file `path` (keyed by controller parameter
/// names, as `--params` files are), in the position's order; `cpg.frequency`, absent from a
/// 72-parameter gait, is the controller's 1 Hz. Each value must lie within its bounds.
fn initial_position(objective: &crate::walking::objective::WalkingObjective, path: &std::path::Path) -> Result<Vec<f64>, Error> {
    use optim::Objective;
    let bad = |message: String| Error::Parameters { path: path.to_owned(), message };
    let text = std::fs::read_to_string(path).map_err(|e| bad(e.to_string()))?;
    let json: serde_json::Value = serde_json::from_str(&text).map_err(|e| bad(format!("not valid JSON: {e}")))?;
    let object = json.as_object().ok_or_else(|| bad("expected a JSON object {\"<parameter name>\": <number>, ...}".into()))?;
    let bounds = objective.bounds();
    let closed_loop = |name: &str| crate::walking::objective::CLOSED_LOOP_PARAMETERS.iter().position(|(n, _)| *n == name);
    // A closed-loop gait started open loop would silently lose its feedback.
    let names = objective.parameter_names();
    for (name, _) in crate::walking::objective::CLOSED_LOOP_PARAMETERS.iter().filter(|(n, _)| n.ends_with(".gain")) {
        let gain = object.get(*name).and_then(serde_json::Value::as_f64).unwrap_or(0.0);
        if gain != 0.0 && !names.iter().any(|n| n == name) && !objective.settings.fixed.contains_key(*name) {
            return Err(bad(format!("{name} = {gain}: a closed-loop gait; add --closed-loop to optimise its feedback")));
        }
    }
    let mut position: Vec<f64> = objective
        .parameter_names()
        .iter()
        .zip(bounds)
        .map(|(name, (lo, hi))| {
            let value = match object.get(name) {
                Some(v) => v.as_f64().ok_or_else(|| bad(format!("{name}: expected a number, got {v}")))?,
                None if name == crate::walking::objective::FREQUENCY_PARAMETER => 1.0,
                // Placed below: zero gains, the phases of the gait's own run.
                None if closed_loop(name).is_some() => f64::NAN,
                None => return Err(bad(format!("{name} is missing: CMA-ES starts from every optimised parameter"))),
            };
            if !(value.is_nan() || value.is_finite() && (lo..=hi).contains(&value)) {
                return Err(bad(format!("{name} = {value} lies outside its bounds [{lo}, {hi}]")));
            }
            Ok(value)
        })
        .collect::<Result<_, Error>>()?;
    let missing: Vec<usize> = (0..position.len()).filter(|&i| position[i].is_nan()).collect();
    if !missing.is_empty() {
        // Measured with both gains zero, where the phases do not act: the open-loop gait's run.
        let mut open_loop = position.clone();
        for (i, name) in names.iter().enumerate() {
            if missing.contains(&i) || closed_loop(name).is_some_and(|k| k % 2 == 0) {
                open_loop[i] = 0.0;
            }
        }
        let (reset_phase, adapt_phase) = crate::walking::objective::feedback_phases(objective, &open_loop)?;
        for &i in &missing {
            position[i] = match closed_loop(&names[i]) {
                Some(1) => reset_phase,
                Some(3) => adapt_phase,
                _ => 0.0,
            };
        }
        println!("closed loop from {}: zero gains, heel strike at phase {reset_phase:.3} rad, load share peak at {adapt_phase:.3} rad (the gait's own run)", path.display());
    }
    Ok(position)
}

/// `--fix`'s values by name; a name given twice is refused (which would win is not obvious).
fn fixed_parameters(given: &[(String, f64)]) -> Result<std::collections::BTreeMap<String, f64>, Error> {
    let mut fixed = std::collections::BTreeMap::new();
    for (name, value) in given {
        if fixed.insert(name.clone(), *value).is_some() {
            return Err(Error::Usage(format!("--fix {name} is given twice")));
        }
    }
    Ok(fixed)
}

/// The optimiser `optimize` uses for `fitness` unless `--optimizer` says otherwise: the better on
/// each in the comparison of docs/gaits.md (8 seeds, 18,000 evaluations). With the effort
/// fitness CMA-ES's best was better for 7 seeds of 8 (median −6.6 against the swarm's −67.3,
/// all walking); with Eq. 10 CMA-ES's bests scored higher but none walked (Eq. 10 pays for
/// falling forward with no torque), every one of the swarm's did.
pub fn default_optimizer(fitness: crate::walking::scoring::FitnessKind) -> OptimizerKind {
    match fitness {
        crate::walking::scoring::FitnessKind::Effort => OptimizerKind::Cmaes,
        _ => OptimizerKind::Pso,
    }
}

/// `LO,HI` as two numbers (Hz); an empty or reversed range is refused by the objective.
fn parse_bounds(text: &str) -> Result<(f64, f64), String> {
    let parts: Vec<&str> = text.split(',').map(str::trim).collect();
    match parts.as_slice() {
        [lo, hi] => match (lo.parse::<f64>(), hi.parse::<f64>()) {
            (Ok(lo), Ok(hi)) => Ok((lo, hi)),
            _ => Err(format!("{text:?}: expected two numbers LO,HI (Hz)")),
        },
        _ => Err(format!("{text:?}: expected LO,HI (Hz), e.g. 0.5,1.3")),
    }
}

/// `NAME=VALUE` with a number (a name's existence and the value's range are checked by the
/// objective).
fn parse_fixed(text: &str) -> Result<(String, f64), String> {
    let (name, value) = text
        .split_once('=')
        .ok_or_else(|| format!("{text:?}: expected NAME=VALUE, e.g. cpg.frequency=0.9"))?;
    let value = value.trim().parse::<f64>().map_err(|_| format!("{text:?}: {value:?} is not a number"))?;
    Ok((name.trim().to_owned(), value))
}

/// `orchestrator optimize`.
#[derive(Debug, Args)]
pub struct OptimizeArgs {
    /// Fitness function: eq10, torque-power, speed-target, effort.
    #[arg(long, default_value = "eq10")]
    pub fitness: crate::walking::scoring::FitnessKind,
    #[command(flatten)]
    pub request: GaitRequestArgs,
    /// Random seed: the same seed gives the same run, whatever the thread count.
    #[arg(long, default_value_t = 1)]
    pub seed: u64,
    /// Worker threads (0: all cores).
    #[arg(long, default_value_t = 0)]
    pub threads: usize,
    #[command(flatten)]
    pub optimizer: OptimizerArgs,
    /// Run directory (must not hold a run yet); default `runs/run-<unix seconds>`, a new one
    /// each time so a second run never collides with the first.
    #[arg(long)]
    pub run_dir: Option<PathBuf>,
    /// Continue the interrupted run in this directory (other options are read from it).
    #[arg(long)]
    pub resume: Option<PathBuf>,
    /// Evaluate the cores in process instead of the FMUs (same scheme and score).
    #[arg(long)]
    pub in_process: bool,
    /// Directory with body.fmu and controller.fmu (default: <workspace>/target/fmu).
    #[arg(long)]
    pub fmu_dir: Option<PathBuf>,
    /// Directory with another winter2009_gait_cycle.csv for the best gait's plots and analysis
    /// (default: the built-in copy of Winter's cycle).
    #[arg(long)]
    pub data_dir: Option<PathBuf>,
    /// Longest walking run (s).
    #[arg(long, default_value_t = crate::walking::scoring::MAX_RUN_TIME)]
    pub stop_time: f64,
    /// Communication step (s).
    #[arg(long, default_value_t = 1e-3)]
    pub step: f64,
    #[command(flatten)]
    pub check: CheckArgs,
    /// Robust optimisation: also score each candidate on the disturbances of this battery
    /// file's [[case]] list (the worst or the mean of the scores, `combine`); see
    /// `orchestrator robustness`.
    #[arg(long)]
    pub robust: Option<PathBuf>,
    /// Also optimise the closed-loop CPG's load feedback: the phase-reset gain and phase and the
    /// adaptive-frequency gain and phase (docs/closed-loop-cpg.md). With --init, those missing
    /// from the gait file start with zero gains (the gait itself) at the phases its own run shows.
    #[arg(long)]
    pub closed_loop: bool,
    /// Who walks, in which exoskeleton: a subject file (height, mass, exoskeleton preset, body
    /// values), recorded in the run's config.json [default: 1.80 m, 75 kg, no exoskeleton mass].
    #[arg(long)]
    pub subject: Option<PathBuf>,
    /// Hold a controller parameter at a value (repeatable; `NAME=VALUE`, a name as
    /// `orchestrator inspect controller.fmu` lists it): set in every run and, if the search
    /// would tune it, left out of the search; recorded in the run's config.json and written to
    /// best/params.json. E.g. `--fix cpg.frequency=0.9` or `--fix cpg.coupling=2`.
    #[arg(long = "fix", value_name = "NAME=VALUE", value_parser = parse_fixed)]
    pub fixed: Vec<(String, f64)>,
    /// Evaluate on every rank of an MPI job (`mpirun -n N orchestrator optimize --mpi …`; a
    /// build with the Cargo feature `mpi`): rank 0 runs the optimiser and its run directory,
    /// every rank evaluates on `--threads` threads of its own; the same result bit for bit as
    /// without MPI (docs/mpi.md).
    #[arg(long)]
    pub mpi: bool,
    /// With --mpi: how long (s) rank 0 waits for a word from a rank that holds candidates (a
    /// busy rank reports every second) before it ends the run, naming the rank.
    #[arg(long, default_value_t = 60.0, requires = "mpi")]
    pub mpi_timeout: f64,
    /// No progress bar (e.g. in logs).
    #[arg(long)]
    pub quiet: bool,
}

/// Which optimiser, on the command line.
#[derive(Debug, Clone, Copy, PartialEq, Eq, clap::ValueEnum)]
pub enum OptimizerKind {
    /// A particle swarm (`--pso`, `--particles`, `--iterations`).
    Pso,
    /// CMA-ES (`--evaluations`, `--population`, `--sigma0`, `--restarts`).
    Cmaes,
}

impl OptimizerKind {
    fn name(self) -> &'static str {
        match self {
            OptimizerKind::Pso => "pso",
            OptimizerKind::Cmaes => "cmaes",
        }
    }
}

/// The optimiser and its options (`optimize`). Each option belongs to one optimiser; given to
/// the other, it is refused rather than ignored.
#[derive(Debug, Args)]
pub struct OptimizerArgs {
    /// The optimiser: a particle swarm (pso) or CMA-ES (cmaes) [default: the one whose options
    /// are given, else the better of the two on the fitness in docs/gaits.md's comparison:
    /// cmaes for effort, pso for the others].
    #[arg(long, value_enum)]
    pub optimizer: Option<OptimizerKind>,
    /// Swarm: its size [default: 60].
    #[arg(long)]
    pub particles: Option<usize>,
    /// Swarm: iterations (evaluations = particles × iterations) [default: 300].
    #[arg(long)]
    pub iterations: Option<usize>,
    #[command(flatten)]
    pub swarm: SwarmArgs,
    #[command(flatten)]
    pub cmaes: CmaesArgs,
}

impl OptimizerArgs {
    /// The configuration of a fresh run, checked (so that a bad value leaves no run directory).
    pub fn config(&self, seed: u64, fitness: crate::walking::scoring::FitnessKind) -> Result<optim::OptimizerConfig, Error> {
        // Without --optimizer, options of one optimiser choose it (both: refused below).
        let swarm_given = self.particles.is_some()
            || self.iterations.is_some()
            || self.swarm.variant.is_some()
            || self.swarm.raw_coordinates;
        let kind = self.optimizer.unwrap_or_else(|| match (swarm_given, self.cmaes.given().is_some()) {
            (true, _) => OptimizerKind::Pso,
            (false, true) => OptimizerKind::Cmaes,
            (false, false) => default_optimizer(fitness),
        });
        self.refuse_others(kind, "")?;
        let config: optim::OptimizerConfig = match kind {
            OptimizerKind::Pso => optim::PsoConfig::new(
                self.particles.unwrap_or(DEFAULT_PARTICLES),
                self.iterations.unwrap_or(DEFAULT_ITERATIONS),
                seed,
            )
            .with_variant(self.swarm.variant()?)
            .into(),
            OptimizerKind::Cmaes => self.cmaes.config(self.cmaes.evaluations.unwrap_or(DEFAULT_EVALUATIONS), seed).into(),
        };
        config.validate().map_err(pso_error)?;
        Ok(config)
    }

    /// Refuses a resume of the run `config` (in `dir`) as the other optimiser: an
    /// `--optimizer` that is not the run's, or an option of the other optimiser.
    pub fn check_resume(&self, config: &optim::OptimizerConfig, dir: &std::path::Path) -> Result<(), Error> {
        let kind = match config {
            optim::OptimizerConfig::Pso(_) => OptimizerKind::Pso,
            optim::OptimizerConfig::Cmaes(_) => OptimizerKind::Cmaes,
        };
        let whose = format!(" (the run in {} is a {} run)", dir.display(), kind.name());
        if let Some(asked) = self.optimizer.filter(|&asked| asked != kind) {
            return Err(Error::Usage(format!("--optimizer {} cannot resume it{whose}", asked.name())));
        }
        self.refuse_others(kind, &whose)
    }

    /// An option that `kind` does not have is an error (`context` ends its message).
    fn refuse_others(&self, kind: OptimizerKind, context: &str) -> Result<(), Error> {
        let swarm = [
            ("--particles", self.particles.is_some()),
            ("--iterations", self.iterations.is_some()),
            ("--pso", self.swarm.variant.is_some()),
            ("--raw-coordinates", self.swarm.raw_coordinates),
        ];
        let (theirs, owner) = match kind {
            OptimizerKind::Pso => (self.cmaes.given(), "cmaes"),
            OptimizerKind::Cmaes => (swarm.iter().find(|(_, given)| *given).map(|(flag, _)| *flag), "pso"),
        };
        match theirs {
            Some(flag) => Err(Error::Usage(format!(
                "{flag} is an option of --optimizer {owner}, not of --optimizer {}{context}",
                kind.name()
            ))),
            None => Ok(()),
        }
    }
}

/// The PSO update rule on the command line.
#[derive(Debug, Clone, Copy, PartialEq, Eq, clap::ValueEnum)]
pub enum PsoVariant {
    Seed,
    Spso2011,
}

/// The swarm's update rule, shared by `optimize` and `bench-optimize`.
#[derive(Debug, Args)]
pub struct SwarmArgs {
    /// Swarm: update rule, the report's Eq. 8-9 (`seed`) or SPSO-2011 [default: spso2011].
    #[arg(long = "pso", value_enum)]
    pub variant: Option<PsoVariant>,
    /// SPSO-2011 only: draw its hypersphere in the parameters' own units, as the standard is
    /// written, instead of scaled to each parameter's range (in raw units the stiffness knots,
    /// 0-400, set its size and the angle and phase knots end up on their bounds; the comparison
    /// is in docs/validation.md).
    #[arg(long)]
    pub raw_coordinates: bool,
}

impl SwarmArgs {
    /// The [`optim::Variant`] these options select; `--raw-coordinates` with `--pso seed`, whose
    /// update has no hypersphere, is refused rather than ignored.
    pub fn variant(&self) -> Result<optim::Variant, Error> {
        match self.variant.unwrap_or(PsoVariant::Spso2011) {
            PsoVariant::Seed if self.raw_coordinates => Err(Error::Usage(
                "--raw-coordinates applies to --pso spso2011 only (the seed variant moves each coordinate on its own)".into(),
            )),
            PsoVariant::Seed => Ok(optim::Variant::Seed(optim::SeedParams::default())),
            PsoVariant::Spso2011 => Ok(optim::Variant::Spso2011(optim::Spso2011Params {
                normalise: !self.raw_coordinates,
                ..optim::Spso2011Params::default()
            })),
        }
    }
}

/// CMA-ES's options, shared by `optimize` and `bench-optimize`.
#[derive(Debug, Args)]
pub struct CmaesArgs {
    /// CMA-ES: the evaluation budget [default: 18000, the swarm's 60 × 300].
    #[arg(long)]
    pub evaluations: Option<u64>,
    /// CMA-ES: the population λ of its first run [default: 4 + ⌊3 ln n⌋, 16 for the 72
    /// parameters].
    #[arg(long)]
    pub population: Option<usize>,
    /// CMA-ES: the initial step size, in units of each parameter's range [default: 0.3].
    #[arg(long)]
    pub sigma0: Option<f64>,
    /// CMA-ES: IPOP restarts, each with twice the population, after a run meets one of
    /// Hansen's termination criteria [default: 0].
    #[arg(long)]
    pub restarts: Option<usize>,
    /// CMA-ES: start from this gait (a `--params` file, e.g. `orchestrator/gaits/*.json` or a
    /// run's `best/params.json`) instead of a uniform draw in the box; a missing
    /// `cpg.frequency` starts at the controller's 1 Hz. With a known gait, a smaller
    /// `--sigma0` (0.05-0.1) searches near it.
    #[arg(long)]
    pub init: Option<std::path::PathBuf>,
}

impl CmaesArgs {
    /// The configuration with `evaluations` (the options' own `--evaluations` aside).
    pub fn config(&self, evaluations: u64, seed: u64) -> optim::CmaesConfig {
        let mut config = optim::CmaesConfig::new(evaluations, seed)
            .with_sigma0(self.sigma0.unwrap_or(optim::CmaesConfig::DEFAULT_SIGMA0))
            .with_restarts(self.restarts.unwrap_or(0));
        config.population = self.population;
        config
    }

    /// The first of these options given, if any.
    pub fn given(&self) -> Option<&'static str> {
        [
            ("--evaluations", self.evaluations.is_some()),
            ("--population", self.population.is_some()),
            ("--sigma0", self.sigma0.is_some()),
            ("--restarts", self.restarts.is_some()),
            ("--init", self.init.is_some()),
        ]
        .into_iter()
        .find(|(_, given)| *given)
        .map(|(flag, _)| flag)
    }
}

pub(crate) static STOP: std::sync::atomic::AtomicBool = std::sync::atomic::AtomicBool::new(false);

/// How `orchestrator optimize` ended.
#[derive(Debug, Clone, Copy, PartialEq, Eq)]
pub enum RunEnd {
    Completed,
    /// Stopped by Ctrl-C after checkpointing: exit status 130, the shell's for SIGINT.
    Interrupted,
}

impl RunEnd {
    pub fn exit_code(self) -> std::process::ExitCode {
        match self {
            RunEnd::Completed => std::process::ExitCode::SUCCESS,
            RunEnd::Interrupted => std::process::ExitCode::from(130),
        }
    }
}

/// Ctrl-C handler: the first press stops the run once the evaluations under way return; the
/// unfinished iteration is dropped (a resume evaluates it again), the run checkpointed and the
/// best so far written out. A second press exits at once: the last checkpoint is complete (it
/// is replaced atomically), files under `best/` may be left half-written until the resumed
/// run rewrites them.
fn on_interrupt() {
    if STOP.swap(true, std::sync::atomic::Ordering::SeqCst) {
        eprintln!("\ninterrupted again: exiting now; --resume continues from the last checkpoint");
        std::process::exit(130);
    }
    eprintln!("\ninterrupted: stopping after the evaluations under way, then checkpointing (Ctrl-C again to exit at once)");
}

pub(crate) fn pso_error(e: optim::OptimError) -> Error {
    Error::Optimize(e.to_string())
}

/// Runs (or resumes) the optimisation and replays its best gait into the run directory; with
/// `--mpi` over the ranks of an MPI job (`mpi.rs`).
pub fn run(args: OptimizeArgs) -> Result<RunEnd, Error> {
    if args.mpi {
        return mpi::run(args);
    }
    let prepared = prepare(&args)?;
    optimise(&args, prepared, None)
}

/// What an optimisation starts from: its objective and run directory (created, or opened for
/// a resume), a fresh run's configuration, and Winter's cycle for the best gait's analysis.
struct Prepared {
    objective: crate::walking::objective::WalkingObjective,
    dir: optim::RunDir,
    /// `None` for a resumed run (its configuration is in its directory).
    config: Option<optim::OptimizerConfig>,
    normative: crate::plots::NormativeCycle,
}

/// Checks the options, builds the objective and creates (or opens) the run directory.
fn prepare(args: &OptimizeArgs) -> Result<Prepared, Error> {
    use crate::walking::objective::{ObjectiveSettings, WalkingObjective};

    // Read before the run, so that a bad --data-dir fails now and not after the optimisation.
    let normative = crate::plots::NormativeCycle::from_dir_or_builtin(args.data_dir.as_deref())?;
    // Checked before a run directory exists or a resumed one is touched (a resume reads its
    // optimiser from the run).
    let mut config = match &args.resume {
        None => Some(args.optimizer.config(args.seed, args.fitness)?),
        Some(_) => None,
    };
    let (objective, dir) = match &args.resume {
        Some(path) => {
            let dir = optim::RunDir::open(path).map_err(pso_error)?;
            let config = dir.read_config().map_err(pso_error)?;
            args.optimizer.check_resume(&config.optimizer, path)?;
            args.request.refuse_on_resume(path)?;
            if args.subject.is_some() {
                return Err(Error::Usage(format!(
                    "--subject cannot change a resumed run: {} continues with the subject it started with",
                    path.display()
                )));
            }
            if args.closed_loop {
                return Err(Error::Usage(format!(
                    "--closed-loop cannot change a resumed run: {} continues with the parameters it started with",
                    path.display()
                )));
            }
            if args.robust.is_some() {
                return Err(Error::Usage(format!(
                    "--robust cannot change a resumed run: {} continues with the disturbances it started with",
                    path.display()
                )));
            }
            if !args.fixed.is_empty() {
                return Err(Error::Usage(format!(
                    "--fix cannot change a resumed run: {} continues with the parameters it started with",
                    path.display()
                )));
            }
            let settings: ObjectiveSettings = serde_json::from_value(config.objective.clone()).map_err(|e| {
                Error::Optimize(format!("{}: the objective settings cannot be read: {e}", path.display()))
            })?;
            (WalkingObjective::new(settings)?, dir)
        }
        None => {
            let (speed, frequency_bounds, grf_limit) = args.request.resolve(args.fitness)?;
            let settings = ObjectiveSettings {
                fitness: args.fitness,
                in_process: args.in_process,
                fmu_dir: args.fmu_dir.clone().unwrap_or_else(locate::default_fmu_dir),
                step: args.step,
                stop_time: args.stop_time,
                check_step_ratio: args.check.ratio(),
                speed,
                frequency_bounds,
                grf_limit,
                robust: match &args.robust {
                    Some(path) => Some(crate::robustness::battery::Battery::from_file(path)?.robust_settings(path)?),
                    None => None,
                },
                closed_loop: args.closed_loop,
                subject: args.subject.as_deref().map(crate::subject::Subject::from_file).transpose()?,
                fixed: fixed_parameters(&args.fixed)?,
            };
            // The objective first: bad settings leave no empty run directory behind.
            let objective = WalkingObjective::new(settings)?;
            if let (Some(path), Some(optim::OptimizerConfig::Cmaes(cmaes))) = (&args.optimizer.cmaes.init, config.as_mut()) {
                cmaes.initial_mean = Some(initial_position(&objective, path)?);
            }
            let run_dir = args.run_dir.clone().unwrap_or_else(default_run_dir);
            let dir = optim::RunDir::create(&run_dir).map_err(pso_error)?;
            (objective, dir)
        }
    };
    Ok(Prepared { objective, dir, config, normative })
}

/// Runs the prepared optimisation (on this process's threads, and on the other ranks of
/// `cluster`) and replays its best gait.
fn optimise(args: &OptimizeArgs, prepared: Prepared, cluster: Option<&mpi::Cluster>) -> Result<RunEnd, Error> {
    let Prepared { objective, dir, config, normative } = prepared;
    let run_path = dir.path().to_owned();

    // Ctrl-C raises the stop flag: the run checkpoints and returns cleanly. Installed once per
    // process: a study runs run after run here, and the handler (with its static flag) serves
    // them all; a second installation would be refused.
    static HANDLER: std::sync::Once = std::sync::Once::new();
    HANDLER.call_once(|| {
        if let Err(e) = ctrlc::set_handler(on_interrupt) {
            eprintln!("warning: Ctrl-C will not checkpoint: {e}");
        }
    });

    // A fresh run has its configuration, a resumed one reads it from its directory.
    let runner = match config {
        None => optim::Runner::resume(&objective, dir).map_err(pso_error)?,
        Some(config) => {
            let info = serde_json::to_value(&objective.settings).map_err(|e| Error::Optimize(e.to_string()))?;
            optim::Runner::new(&objective, config).map_err(pso_error)?.run_dir(dir, info)
        }
    };
    let total = runner.optimizer().config().evaluation_budget();
    let bar = if args.quiet {
        indicatif::ProgressBar::hidden()
    } else {
        indicatif::ProgressBar::new(total)
    };
    bar.set_style(
        indicatif::ProgressStyle::with_template("{bar:30} {pos}/{len} evaluations  {msg}  ETA {eta}")
            .unwrap_or_else(|_| indicatif::ProgressStyle::default_bar()),
    );
    bar.set_position(runner.optimizer().evaluations());
    let outcome = mpi::with_cluster(runner, cluster)
        .threads(args.threads)
        .stop_flag(&STOP)
        .parameters(|position| objective.named_parameters(position))
        .on_progress(|p| {
            bar.set_position(p.evaluations);
            bar.set_message(format!(
                "best {:.5}  mean {:.5}  {:.1} eval/s",
                p.best_fitness, p.mean_fitness, p.evaluations_per_second
            ));
        })
        .run();
    // The other ranks end before the best gait's replay, which is this rank's alone.
    if let Some(cluster) = cluster {
        mpi::finish(cluster, outcome.as_ref().err(), &run_path);
    }
    let outcome = outcome.map_err(pso_error)?;
    bar.finish_and_clear();
    print_timing(&outcome.timing);

    let (status, end) = match outcome.status {
        optim::RunStatus::Completed => ("completed", RunEnd::Completed),
        optim::RunStatus::Interrupted => ("interrupted (resume with --resume)", RunEnd::Interrupted),
    };
    println!("{}: {status} after {} evaluations", run_path.display(), outcome.timing.evaluations);
    fitness_plot(&run_path, outcome.history())?;
    if let optim::OptimizerState::Cmaes(state) = &outcome.checkpoint.state {
        for end in &state.ends {
            println!(
                "CMA-ES run of population {} ended after generation {} ({} evaluations): {}",
                end.population,
                end.generation,
                end.evaluations,
                end.reason.name()
            );
        }
    }
    if let Some(best) = outcome.best() {
        let (iteration, member) = match outcome.checkpoint.config {
            optim::OptimizerConfig::Pso(_) => ("iteration", "particle"),
            optim::OptimizerConfig::Cmaes(_) => ("generation", "sample"),
        };
        println!(
            "best fitness {:.6} (evaluation {}, {iteration} {}, {member} {})",
            best.fitness, best.evaluation, best.iteration, best.particle
        );
        let summary = best_gait(&objective, &best.position, &run_path.join("best"), &normative)?;
        add_summary_to_best_json(&run_path, &summary)?;
    }
    Ok(end)
}

/// Prints where a run's time went, its peak memory and the machine's load.
fn print_timing(timing: &optim::RunTiming) {
    let wall = timing.wall.as_secs_f64();
    println!(
        "wall {:.2} s: {} evaluations ({:.1} eval/s), evaluating {:.2} s, optimiser update {:.3} s, recording {:.3} s; peak resident memory {}; load average {}",
        wall,
        timing.evaluations,
        timing.evaluations as f64 / wall.max(1e-9),
        timing.evaluation.as_secs_f64(),
        timing.optimizer_update.as_secs_f64(),
        timing.recording.as_secs_f64(),
        peak_resident_mib().map_or("unknown".to_owned(), |m| format!("{m:.1} MiB")),
        load_average().unwrap_or_else(|| "unknown".to_owned()),
    );
}

/// Peak resident set size of this process (MiB), from `/proc/self/status` (`VmHWM`; Linux).
pub fn peak_resident_mib() -> Option<f64> {
    let status = std::fs::read_to_string("/proc/self/status").ok()?;
    let line = status.lines().find(|l| l.starts_with("VmHWM:"))?;
    let kib: f64 = line.split_whitespace().nth(1)?.parse().ok()?;
    Some(kib / 1024.0)
}

/// The 1, 5 and 15 minute load averages (`/proc/loadavg`; Linux): other processes compete
/// for the cores, so every timing is reported with them.
pub fn load_average() -> Option<String> {
    let text = std::fs::read_to_string("/proc/loadavg").ok()?;
    Some(text.split_whitespace().take(3).collect::<Vec<_>>().join(" "))
}

/// How robust a gait must be: the second run of every evaluation
/// ([`crate::walking::objective::ObjectiveSettings::check_step_ratio`]).
#[derive(Debug, Clone, Args)]
pub struct CheckArgs {
    /// Confirm every score that beats its particle's best by a run at this fraction of the
    /// communication step, keeping the worse of the two, so that the gaits found do not
    /// depend on the step (most positions do not beat their particle's best and need no
    /// second run).
    #[arg(long, default_value_t = crate::walking::objective::DEFAULT_CHECK_STEP_RATIO)]
    pub check_step: f64,
    /// One run per particle, as in the report (gaits may then only work at the tuned step).
    #[arg(long)]
    pub single_run: bool,
}

impl CheckArgs {
    pub fn ratio(&self) -> Option<f64> {
        (!self.single_run).then_some(self.check_step)
    }
}

/// `runs/run-<unix seconds>` under the current directory: unique per start, sorted by time.
fn default_run_dir() -> PathBuf {
    let seconds = std::time::SystemTime::now()
        .duration_since(std::time::UNIX_EPOCH)
        .map_or(0, |elapsed| elapsed.as_secs());
    PathBuf::from("runs").join(format!("run-{seconds}"))
}
