//! The CLI's `scenario` and `optimize` commands (argument types and drivers), kept in the
//! library so that they are documented and tested with it.

use std::path::PathBuf;

use clap::Args;

use crate::error::Error;
use crate::locate;
use crate::scenarios::{self, ScenarioKind, ScenarioOptions};

/// `orchestrator scenario <swing|impact|slide|walk>`.
#[derive(Debug, Args)]
pub struct ScenarioArgs {
    /// Which scenario of SPEC 5.
    #[arg(value_enum)]
    pub scenario: ScenarioKind,
    /// Directory for the CSV and the plots.
    #[arg(long, default_value = "scenarios")]
    pub out_dir: PathBuf,
    /// Directory with body.fmu and controller.fmu (default: <workspace>/target/fmu).
    #[arg(long)]
    pub fmu_dir: Option<PathBuf>,
    /// Reference data (Winter's gait cycle; default: <workspace>/../shared/data).
    #[arg(long)]
    pub data_dir: Option<PathBuf>,
    /// Controller parameters (JSON keyed by controller parameter names), walk only.
    #[arg(long)]
    pub params: Option<PathBuf>,
    /// Communication step (s).
    #[arg(long)]
    pub step: Option<f64>,
    /// Stop time (s).
    #[arg(long)]
    pub stop_time: Option<f64>,
}

pub fn run_scenario(args: ScenarioArgs) -> Result<(), Error> {
    let options = ScenarioOptions {
        fmu_dir: args.fmu_dir.unwrap_or_else(locate::default_fmu_dir),
        data_dir: args.data_dir.or_else(locate::default_data_dir),
        out_dir: args.out_dir,
        params: args.params,
        step: args.step,
        stop_time: args.stop_time,
    };
    let report = scenarios::run(args.scenario, &options)?;
    for warning in &report.warnings {
        eprintln!("warning: {warning}");
    }
    let simulation = &report.simulation;
    println!("{}: simulated {:.3} s", args.scenario.name(), simulation.end.end_time);
    if let Some(outcome) = &simulation.walking {
        let m = &outcome.metrics;
        println!(
            "stop: {}; distance {:.3} m, active torque {:.1} N·m·s, speed {:.3} m/s, fitness {:.6}",
            outcome.stop,
            m.distance,
            m.torque_active,
            m.mean_speed(),
            outcome.fitness
        );
    }
    for file in &report.files {
        println!("wrote {}", file.display());
    }
    match simulation.failure() {
        Some(e) => Err(e),
        None => Ok(()),
    }
}

/// `orchestrator optimize`.
#[derive(Debug, Args)]
pub struct OptimizeArgs {
    /// Fitness function: eq10, torque-power, speed-target.
    #[arg(long, default_value = "eq10")]
    pub fitness: crate::scoring::FitnessKind,
    /// Random seed: the same seed gives the same run, whatever the thread count.
    #[arg(long, default_value_t = 1)]
    pub seed: u64,
    /// Worker threads (0: all cores).
    #[arg(long, default_value_t = 0)]
    pub threads: usize,
    /// Swarm size.
    #[arg(long, default_value_t = 60)]
    pub particles: usize,
    /// Iterations.
    #[arg(long, default_value_t = 300)]
    pub iterations: usize,
    /// Update rule: the report's Eq. 8-9 (`seed`) or SPSO-2011.
    #[arg(long = "pso", value_enum, default_value = "spso2011")]
    pub variant: PsoVariant,
    /// Run directory (must not hold a run yet).
    #[arg(long, default_value = "runs/optimize")]
    pub run_dir: PathBuf,
    /// Continue the interrupted run in this directory (other options are read from it).
    #[arg(long)]
    pub resume: Option<PathBuf>,
    /// Evaluate the cores in process instead of the FMUs (same scheme and score).
    #[arg(long)]
    pub in_process: bool,
    /// Directory with body.fmu and controller.fmu (default: <workspace>/target/fmu).
    #[arg(long)]
    pub fmu_dir: Option<PathBuf>,
    /// Reference data for the best gait's plots (default: <workspace>/../shared/data).
    #[arg(long)]
    pub data_dir: Option<PathBuf>,
    /// Longest walking run (s).
    #[arg(long, default_value_t = crate::scoring::MAX_RUN_TIME)]
    pub stop_time: f64,
    /// Communication step (s).
    #[arg(long, default_value_t = 1e-3)]
    pub step: f64,
    /// No progress bar (e.g. in logs).
    #[arg(long)]
    pub quiet: bool,
}

/// The PSO update rule on the command line.
#[derive(Debug, Clone, Copy, PartialEq, Eq, clap::ValueEnum)]
pub enum PsoVariant {
    Seed,
    Spso2011,
}

static STOP: std::sync::atomic::AtomicBool = std::sync::atomic::AtomicBool::new(false);

fn pso_error(e: pso::PsoError) -> Error {
    Error::Optimize(e.to_string())
}

pub fn run_optimize(args: OptimizeArgs) -> Result<(), Error> {
    use crate::optimize::{ObjectiveSettings, WalkingObjective};

    let (objective, dir, resumed) = match &args.resume {
        Some(path) => {
            let dir = pso::RunDir::open(path).map_err(pso_error)?;
            let config = dir.read_config().map_err(pso_error)?;
            let settings: ObjectiveSettings = serde_json::from_value(config.objective.clone()).map_err(|e| {
                Error::Optimize(format!("{}: the objective settings cannot be read: {e}", path.display()))
            })?;
            (WalkingObjective::new(settings)?, dir, true)
        }
        None => {
            let settings = ObjectiveSettings {
                fitness: args.fitness,
                in_process: args.in_process,
                fmu_dir: args.fmu_dir.clone().unwrap_or_else(locate::default_fmu_dir),
                step: args.step,
                stop_time: args.stop_time,
            };
            let dir = pso::RunDir::create(&args.run_dir).map_err(pso_error)?;
            (WalkingObjective::new(settings)?, dir, false)
        }
    };
    let run_path = dir.path().to_owned();

    // Ctrl-C raises the stop flag: the run checkpoints and returns cleanly.
    if let Err(e) = ctrlc::set_handler(|| STOP.store(true, std::sync::atomic::Ordering::SeqCst)) {
        eprintln!("warning: Ctrl-C will not checkpoint: {e}");
    }

    let pso_run = if resumed {
        pso::Pso::resume(&objective, dir).map_err(pso_error)?
    } else {
        let variant = match args.variant {
            PsoVariant::Seed => pso::Variant::Seed(pso::SeedParams::default()),
            PsoVariant::Spso2011 => pso::Variant::Spso2011(pso::Spso2011Params::default()),
        };
        let config = pso::PsoConfig::new(args.particles, args.iterations, args.seed).with_variant(variant);
        let info = serde_json::to_value(&objective.settings).map_err(|e| Error::Optimize(e.to_string()))?;
        pso::Pso::new(&objective, config).map_err(pso_error)?.run_dir(dir, info)
    };
    let total = pso_run.swarm().config().iterations as u64;
    let bar = if args.quiet {
        indicatif::ProgressBar::hidden()
    } else {
        indicatif::ProgressBar::new(total)
    };
    bar.set_style(
        indicatif::ProgressStyle::with_template("{bar:30} {pos}/{len} it  {msg}  ETA {eta}")
            .unwrap_or_else(|_| indicatif::ProgressStyle::default_bar()),
    );
    bar.set_position(pso_run.swarm().iteration() as u64);
    let outcome = pso_run
        .threads(args.threads)
        .stop_flag(&STOP)
        .parameters(WalkingObjective::named_parameters)
        .on_progress(|p| {
            bar.set_position(p.iteration as u64);
            bar.set_message(format!(
                "best {:.5}  mean {:.5}  {:.1} eval/s",
                p.best_fitness, p.mean_fitness, p.evaluations_per_second
            ));
        })
        .run()
        .map_err(pso_error)?;
    bar.finish_and_clear();

    let status = match outcome.status {
        pso::RunStatus::Completed => "completed",
        pso::RunStatus::Interrupted => "interrupted (resume with --resume)",
    };
    println!("{}: {status} after {} evaluations", run_path.display(), outcome.timing.evaluations);
    fitness_plot(&run_path, outcome.history())?;
    if let Some(best) = outcome.best() {
        println!("best fitness {:.6} (iteration {}, particle {})", best.fitness, best.iteration, best.particle);
        let data_dir = args.data_dir.clone().or_else(locate::default_data_dir);
        best_gait(&objective, &best.position, &run_path.join("best"), data_dir)?;
    }
    Ok(())
}

/// fitness.png: best and mean fitness and metrics per iteration (report Fig 7).
fn fitness_plot(run_path: &std::path::Path, history: &[pso::IterationRecord]) -> Result<(), Error> {
    if history.is_empty() {
        return Ok(());
    }
    let iterations: Vec<f64> = history.iter().map(|r| r.iteration as f64).collect();
    let mut curves = vec![(
        "fitness".to_owned(),
        history.iter().map(|r| r.best_fitness).collect(),
        history.iter().map(|r| r.mean_fitness).collect(),
    )];
    for (m, name) in crate::optimize::METRIC_NAMES.iter().enumerate().take(3) {
        curves.push((
            format!("{name} (max, mean)"),
            history.iter().map(|r| r.metric_max.get(m).copied().unwrap_or(f64::NAN)).collect(),
            history.iter().map(|r| r.metric_mean.get(m).copied().unwrap_or(f64::NAN)).collect(),
        ));
    }
    crate::plots::fitness_curves(&run_path.join("fitness.png"), &iterations, &curves)
}

/// Re-runs the best position through the same system, writing its parameters, trajectory
/// CSV and walking plots into `dir`.
fn best_gait(
    objective: &crate::optimize::WalkingObjective,
    position: &[f64],
    dir: &std::path::Path,
    data_dir: Option<PathBuf>,
) -> Result<(), Error> {
    std::fs::create_dir_all(dir).map_err(|e| Error::io(format!("creating {}", dir.display()), e))?;
    let params_path = dir.join("params.json");
    let text = serde_json::to_string_pretty(&crate::optimize::WalkingObjective::named_parameters(position))
        .map_err(|e| Error::Optimize(e.to_string()))?;
    std::fs::write(&params_path, text).map_err(|e| Error::io(format!("writing {}", params_path.display()), e))?;
    let mut evaluator = objective.evaluator()?;
    let system = objective.system();
    let mut recorder = crate::record::Recorder::new(system, &system.record);
    let outcome = evaluator.run_with(position, &mut recorder)?;
    let csv = dir.join("walk.csv");
    recorder.write_csv(&csv).map_err(|e| Error::io(format!("writing {}", csv.display()), e))?;
    let m = &outcome.metrics;
    println!(
        "best gait: {}; {:.3} s, distance {:.3} m, active torque {:.1} N·m·s, speed {:.3} m/s",
        outcome.stop,
        m.time,
        m.distance,
        m.torque_active,
        m.mean_speed()
    );
    let frequency = 1.0;
    let overlay = data_dir.and_then(|d| {
        let heel_strike = crate::plots::first_heel_strike(&recorder, 1.0, 50.0).unwrap_or(0.0);
        crate::plots::NormativeOverlay::load(&d, 1.0 / frequency, heel_strike).ok()
    });
    crate::plots::joint_angles(&dir.join("walk_joint_angles.png"), "best gait", &recorder, overlay.as_ref())?;
    crate::plots::impedance(&dir.join("walk_impedance.png"), "best gait: θref, k, b", &recorder, None)?;
    let poses = crate::plots::poses(&recorder, 0.1)?;
    crate::plots::stick_figures(&dir.join("walk_stick_figures.png"), "best gait, every 0.1 s", &poses, 0.0)?;
    crate::plots::animation_html(&dir.join("walk_animation.html"), "best gait", &crate::plots::poses(&recorder, 0.02)?, 0.0)?;
    println!("wrote {}", dir.display());
    Ok(())
}
