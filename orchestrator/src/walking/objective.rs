//! `orchestrator optimize`: the walking evaluation as a [`optim::Objective`] over the
//! controller's 72 knot coordinates (flat order, names and bounds from `fmu-controller`),
//! and the CPG frequency after them when the objective asks for a speed.
//!
//! Each optimiser worker thread builds its own [`WalkingEvaluator`] on that thread (the FMI
//! instances are not `Send`), loading its own copy of each FMU, and reuses it with
//! `fmi2Reset` between particles. An evaluation is a pure function of the position, so the
//! optimisation is bit-identical for any number of threads.

use std::collections::BTreeMap;
use std::path::PathBuf;

use serde::{Deserialize, Serialize};

use crate::error::Error;
use crate::system::{load_and_resolve, resolve, ResolvedSystem, SystemDescription};
use crate::walking::WalkingEvaluator;
use crate::walking::monolithic;
use crate::walking::scoring::FitnessKind;

/// How the objective was set up: written to the run's `config.json` and read back by
/// `--resume`, so that a resumed run evaluates exactly the same function.
#[derive(Debug, Clone, PartialEq, Serialize, Deserialize)]
pub struct ObjectiveSettings {
    pub fitness: FitnessKind,
    /// Run the cores in process instead of the FMUs.
    pub in_process: bool,
    /// Directory of body.fmu and controller.fmu (unused in process).
    pub fmu_dir: PathBuf,
    /// Communication step (s).
    pub step: f64,
    /// Longest run (s).
    pub stop_time: f64,
    /// Also run a particle at this fraction of the communication step (the body sub-steps to
    /// match) and score it by the worse of the two runs, whenever its first run beats its
    /// best (the only case where the second can change anything, see
    /// [`WalkingObjective`]'s `evaluate_against`); `None`: one run, as in the report. Without it the swarm finds gaits that exist only at the one step it was
    /// tuned at: the start-up is near a bifurcation, and a gait tuned at 1 ms fell at 2.4 s
    /// at 0.5, 0.9 or 1.1 ms (found in the first full runs). Absent from older run
    /// directories, which therefore resume as they started.
    #[serde(default)]
    pub check_step_ratio: Option<f64>,
    /// The requested speed of the `effort` and `speed-target` fitness functions (m/s);
    /// `None`: 1.33. Absent from older run directories.
    #[serde(default)]
    pub speed: Option<f64>,
    /// Optimise `cpg.frequency` (Hz) within these bounds as a 73rd parameter; `None`: the
    /// report's 72 knot coordinates at the controller's 1 Hz. Absent from older run
    /// directories, which therefore resume as they started.
    #[serde(default)]
    pub frequency_bounds: Option<(f64, f64)>,
    /// The `effort` fitness's force limit (body weights); `None`: 1.5. Absent from older run
    /// directories.
    #[serde(default)]
    pub grf_limit: Option<f64>,
    /// `optimize --robust`: the disturbances each candidate also meets and how their scores
    /// combine with the nominal run's; `None`: the nominal run alone. Absent from older run
    /// directories.
    #[serde(default, skip_serializing_if = "Option::is_none")]
    pub robust: Option<crate::robustness::battery::RobustSettings>,
    /// `optimize --closed-loop`: also optimise the CPG's load feedback
    /// ([`CLOSED_LOOP_PARAMETERS`], after the others). Absent from older run directories.
    #[serde(default, skip_serializing_if = "std::ops::Not::not")]
    pub closed_loop: bool,
    /// `--subject`: who walks, in which exoskeleton (the body parameters it sets); `None`: the
    /// default subject, no exoskeleton mass. Absent from older run directories.
    #[serde(default, skip_serializing_if = "Option::is_none")]
    pub subject: Option<crate::subject::Subject>,
    /// `optimize --fix NAME=VALUE` (a study's `controller.<name>` axis): controller parameters
    /// held at these values in every run; one the search would tune is left out of it. Absent
    /// from older run directories.
    #[serde(default, skip_serializing_if = "BTreeMap::is_empty")]
    pub fixed: BTreeMap<String, f64>,
}

/// The closed-loop CPG's parameters that `--closed-loop` optimises (docs/closed-loop-cpg.md),
/// with their bounds: the phase-reset gain κ ∈ [0, 1] and the phase φ* a heel strike is meant to
/// come at, the adaptive-frequency gain ε (1/s; at 8 the frequency's ripple is 0.03 Hz at 0.8 Hz
/// and it converges within about 2 s) and the phase φ_F at which a leg's load share peaks.
pub const CLOSED_LOOP_PARAMETERS: [(&str, (f64, f64)); 4] = [
    ("cpg.reset.gain", (0.0, 1.0)),
    ("cpg.reset.phase", (0.0, std::f64::consts::TAU)),
    ("cpg.adapt.gain", (0.0, 8.0)),
    ("cpg.adapt.phase", (0.0, std::f64::consts::TAU)),
];

/// The default bounds (Hz) of `cpg.frequency` when the objective asks for a speed: the stride
/// frequencies of adults walking, from the slowest cadence band Tudor-Locke et al. name (60-79
/// steps/min, "How fast is fast enough? Walking cadence as a practical estimate of intensity
/// in adults", Br J Sports Med 52:776-788, 2018): 60 steps/min = 0.5 Hz, to beyond the
/// walk-to-run transition at 135-140 steps/min (Hum Mov Sci 90:103117, 2023): 1.17 Hz, with
/// room above, 1.3 Hz. The requested speeds 0.8-1.6 m/s need about 0.75-1.0 Hz.
pub const DEFAULT_FREQUENCY_BOUNDS: (f64, f64) = (0.5, 1.3);

/// The controller parameter that carries the CPG's frequency (Hz).
pub const FREQUENCY_PARAMETER: &str = "cpg.frequency";

/// The default [`ObjectiveSettings::check_step_ratio`] of `orchestrator optimize`: a check
/// run at h/2 costs about two runs, made only for the scores that beat their particle's best
/// (a minority). With checks at 0.9·h (the default until 2026-12-16, when the swarm still
/// searched in raw coordinates) the scaled search's best gaits fell at h/2 for three seeds of
/// eight; with checks at h/2 all eight walked the 10 s also at h/4, 0.8·h and 1.1·h, and the
/// mean best fitness was higher (see the comparison in docs/validation.md).
pub const DEFAULT_CHECK_STEP_RATIO: f64 = 0.5;

impl ObjectiveSettings {
    /// The walking system these settings describe, resolved against the FMUs or the cores.
    pub fn system(&self) -> Result<ResolvedSystem, Error> {
        let mut description = SystemDescription::default_walking(&self.fmu_dir);
        description.step = self.step;
        description.stop_time = self.stop_time;
        if let Some(walking) = description.walking.as_mut() {
            walking.fitness = self.fitness;
            walking.speed = self.speed;
            walking.grf_limit = self.grf_limit;
        }
        if let Some(subject) = &self.subject {
            subject.apply(&mut description)?;
        }
        if let (true, Some((lo, hi)), Some(controller)) = (self.closed_loop, self.frequency_bounds, description.fmu.get_mut("controller")) {
            // With a gain set the controller keeps cpg.frequency within the adaptation's range:
            // that range is the optimiser's, so that no candidate is refused for it.
            controller.parameters.insert("cpg.adapt.frequency_min".into(), toml::Value::Float(lo));
            controller.parameters.insert("cpg.adapt.frequency_max".into(), toml::Value::Float(hi));
        }
        if let Some(controller) = description.fmu.get_mut("controller") {
            // Last, so that a fixed value wins over the settings above; an unknown name is
            // refused by the system's checks below, with the names it may have meant.
            for (name, &value) in &self.fixed {
                controller.parameters.insert(name.clone(), toml::Value::Float(value));
            }
        }
        Ok(if self.in_process {
            resolve(&description, monolithic::walking_interfaces())?
        } else {
            load_and_resolve(&description)?
        })
    }
}

/// Names of the metrics recorded per evaluation (history.csv, best.json).
pub const METRIC_NAMES: [&str; 5] = ["time_s", "distance_m", "torque_active_Nms", "speed_mps", "completed"];

/// The metrics the `effort` fitness records after [`METRIC_NAMES`]: its effort E, the speed
/// after start-up, ∫Στ² dt, positive work and the peak filtered vertical foot force.
pub const EFFORT_METRIC_NAMES: [&str; 5] =
    ["effort_Nms", "steady_speed_mps", "torque_squared_N2m2s", "positive_work_J", "peak_grf_bw"];

/// The walking fitness of a controller parameter vector.
pub struct WalkingObjective {
    pub settings: ObjectiveSettings,
    system: ResolvedSystem,
}

/// A worker could not be created (e.g. an FMU failed to load on a worker thread).
#[derive(Debug, thiserror::Error)]
#[error("cannot create a walking evaluator: {0}")]
pub struct WorkerError(pub(crate) String);

impl WalkingObjective {
    pub fn new(settings: ObjectiveSettings) -> Result<Self, Error> {
        if let Some(ratio) = settings.check_step_ratio {
            if !(ratio > 0.0 && ratio < 1.0) {
                return Err(Error::Usage(format!("check step ratio {ratio}: must lie in (0, 1)")));
            }
        }
        if let Some((lo, hi)) = settings.frequency_bounds {
            let (min, max) = fmu_controller::limits::FREQUENCY_HZ;
            if !(lo.is_finite() && hi.is_finite() && lo < hi && lo > min && hi <= max) {
                return Err(Error::Usage(format!(
                    "CPG frequency bounds [{lo}, {hi}] Hz: must be a non-empty range within ({min}, {max}] Hz"
                )));
            }
        }
        for (name, &value) in &settings.fixed {
            check_fixed(name, value, settings.frequency_bounds).map_err(Error::Usage)?;
        }
        let system = settings.system()?;
        if parameter_names(&settings).is_empty() {
            return Err(Error::Usage("--fix holds every optimised parameter: nothing is left to optimise".into()));
        }
        if let Some(robust) = &settings.robust {
            // Each case must be one this body can take: refused now, not scored worst later.
            if robust.cases.is_empty() {
                return Err(Error::Usage("a robust objective needs at least one disturbance case".into()));
            }
            let roles = system.walking.ok_or_else(|| Error::Usage("a robust objective needs a walking system".into()))?;
            let targets = crate::walking::disturbance::DisturbanceTargets::new(&system, roles.body, roles.controller);
            for case in &robust.cases {
                targets.check(case, system.start_time, system.stop_time).map_err(|e| Error::Usage(format!("robust case: {e}")))?;
            }
        }
        // Fail now, on the calling thread, rather than in every worker.
        let objective = WalkingObjective { settings, system };
        objective.evaluator().map_err(|e| Error::Optimize(e.to_string()))?;
        Ok(objective)
    }

    /// The optimised controller parameters' names, in the position's order.
    pub fn parameter_names(&self) -> Vec<String> {
        parameter_names(&self.settings)
    }

    /// The value of controller parameter `name` in the runs of `position`: optimised, fixed
    /// (`--fix`), or `None` where the controller's own start value holds.
    pub fn parameter_value(&self, name: &str, position: &[f64]) -> Option<f64> {
        match self.parameter_names().iter().position(|n| n == name) {
            Some(i) => position.get(i).copied(),
            None => self.settings.fixed.get(name).copied(),
        }
    }

    /// A fresh evaluator (FMUs or cores) for the calling thread.
    pub fn evaluator(&self) -> Result<WalkingEvaluator, Error> {
        let names = &self.parameter_names();
        if self.settings.in_process {
            Ok(WalkingEvaluator::new(
                &self.system,
                monolithic::walking_slaves(),
                names,
            )?)
        } else {
            WalkingEvaluator::from_fmus(&self.system, names)
        }
    }

    pub fn system(&self) -> &ResolvedSystem {
        &self.system
    }

    /// The position as a JSON object keyed by controller parameter names (the format of
    /// `--params`): the 72 knot coordinates, then `cpg.frequency` and the closed-loop
    /// parameters where optimised, then the fixed ones (`--fix`), so that the file replays
    /// the runs' controller as it was.
    pub fn named_parameters(&self, position: &[f64]) -> serde_json::Value {
        let optimised = self.parameter_names().into_iter().zip(position.iter().copied());
        let fixed = self.settings.fixed.iter().map(|(name, &value)| (name.clone(), value));
        let map: serde_json::Map<String, serde_json::Value> =
            optimised.chain(fixed).map(|(name, value)| (name, serde_json::json!(value))).collect();
        serde_json::Value::Object(map)
    }
}

impl optim::Objective for WalkingObjective {
    type Worker = WalkingEvaluator;
    type Error = WorkerError;

    fn bounds(&self) -> Vec<(f64, f64)> {
        let fixed = &self.settings.fixed;
        search_space(self.settings.frequency_bounds, self.settings.closed_loop)
            .into_iter()
            .filter(|(name, _)| !fixed.contains_key(name))
            .map(|(_, bounds)| bounds)
            .collect()
    }

    fn metric_names(&self) -> Vec<String> {
        let effort = (self.settings.fitness == FitnessKind::Effort).then_some(EFFORT_METRIC_NAMES.iter()).into_iter().flatten();
        let robust = self.settings.robust.is_some().then_some(ROBUST_METRIC_NAMES.iter()).into_iter().flatten();
        METRIC_NAMES.iter().chain(effort).chain(robust).map(|s| (*s).to_owned()).collect()
    }

    fn new_worker(&self) -> Result<WalkingEvaluator, WorkerError> {
        self.evaluator().map_err(|e| WorkerError(e.to_string()))
    }

    fn evaluate(&self, worker: &mut WalkingEvaluator, x: &[f64]) -> optim::Evaluation {
        self.evaluate_against(worker, x, f64::NEG_INFINITY)
    }

    /// The run at the nominal step, and the check run only if the nominal score beats the
    /// particle's best (`incumbent`): the score is the worse of the two, so a nominal score
    /// that does not beat it cannot either, and the swarm moves exactly as if both had run.
    /// Such a position is scored by its nominal run alone (in `history.csv` too). Most
    /// positions do not improve their particle's best, so this saves most check runs.
    ///
    /// With `--robust` every disturbed case follows at the nominal step ([`robust_score`]).
    fn evaluate_against(&self, worker: &mut WalkingEvaluator, x: &[f64], incumbent: f64) -> optim::Evaluation {
        let step = self.settings.step;
        let nominal = run_at(worker, x, step, self.settings.fitness);
        let nominal = match self.settings.check_step_ratio {
            // `!(a > b)` also holds for a NaN score, the worst.
            Some(ratio) if nominal.fitness > incumbent => {
                let check = run_at(worker, x, step * ratio, self.settings.fitness);
                worker.master_mut().set_step_size(step);
                worse(nominal, check)
            }
            _ => nominal,
        };
        match &self.settings.robust {
            None => nominal,
            Some(robust) => robust_score(worker, x, robust, nominal),
        }
    }
}

/// The phases (rad, in [0, 2π)) at which the walk of `position` puts its left and right heel
/// strikes (the circular mean of each leg's CPG phase when its load first reaches the
/// controller's threshold N_th after the start-up) and at which a leg's load share peaks (the
/// phase of the fundamental of F_L = (g_L − g_R)/(2·max(g_L + g_R, N_th)) over φ_L): where a
/// closed-loop CPG's reset and adaptation phases keep that gait as it is. A run without strikes
/// gives the controller's defaults (0 and 0.6π).
pub fn feedback_phases(objective: &WalkingObjective, position: &[f64]) -> Result<(f64, f64), Error> {
    let system = objective.system();
    // The controller's own threshold where the system sets it, else its default (50 N).
    let threshold = system
        .fmu_index("controller")
        .and_then(|c| {
            let v = system.fmus[c].interface.variable("cpg.load_threshold")?;
            system.fmus[c].start_values.iter().find_map(|s| match s.value {
                crate::master::slave::Value::Real(x) if s.value_reference == v.value_reference => Some(x),
                _ => None,
            })
        })
        .unwrap_or(50.0);
    let mut recorder = crate::master::record::Recorder::new(system, &system.record);
    objective.evaluator()?.run_with(position, &mut recorder)?;
    let series = |name: &str| {
        recorder
            .series(name)
            .ok_or_else(|| Error::Usage(format!("the walking system does not record {name}, which the closed loop's phases are measured from")))
    };
    let (time, load_l, load_r, phase_l, phase_r) = (recorder.times(), series("grf_l.y")?, series("grf_r.y")?, series("phase_l")?, series("phase_r")?);
    let (mut strikes, mut share) = ((0.0, 0.0, 0usize), (0.0, 0.0));
    for k in 1..time.len() {
        if time[k] < crate::walking::scoring::STARTUP_TIME {
            continue;
        }
        for (load, phase) in [(&load_l, &phase_l), (&load_r, &phase_r)] {
            if load[k - 1] < threshold && load[k] >= threshold {
                strikes = (strikes.0 + phase[k].sin(), strikes.1 + phase[k].cos(), strikes.2 + 1);
            }
        }
        let (g_l, g_r) = (load_l[k].max(0.0), load_r[k].max(0.0));
        let f = (g_l - g_r) / (2.0 * (g_l + g_r).max(threshold));
        share = (share.0 + f * phase_l[k].sin(), share.1 + f * phase_l[k].cos());
    }
    let wrap = |angle: f64| angle.rem_euclid(std::f64::consts::TAU);
    if strikes.2 == 0 {
        return Ok((0.0, 0.6 * std::f64::consts::PI));
    }
    Ok((wrap(strikes.0.atan2(strikes.1)), wrap(share.0.atan2(share.1))))
}

/// The metrics a robust objective records after the others: how many of its cases the
/// candidate survived, and how many ran.
pub const ROBUST_METRIC_NAMES: [&str; 2] = ["cases_survived", "cases_run"];

/// Combines the nominal evaluation with the runs of `robust`'s cases (see
/// [`WalkingObjective::evaluate_against`]). The metrics stay the nominal run's, followed by
/// [`ROBUST_METRIC_NAMES`].
fn robust_score(
    worker: &mut WalkingEvaluator,
    x: &[f64],
    robust: &crate::robustness::battery::RobustSettings,
    mut nominal: optim::Evaluation,
) -> optim::Evaluation {
    use crate::robustness::battery::Combine;
    let (mut worst, mut sum, mut survived, mut ran) = (nominal.fitness, nominal.fitness, 0usize, 0usize);
    // Every case runs for every candidate, whatever its incumbent. `survive` and `worst` take
    // the least of the scores, which cannot beat the incumbent if the nominal's does not, so the
    // swarm would move the same without them; but CMA-ES ranks a whole generation by these
    // scores, and a case not survived is 10⁶ worse than any nominal score: skipping the cases
    // would rank most samples by their nominal run alone.
    for case in &robust.cases {
        let fitness = match worker.run_disturbed(x, case, &mut crate::master::NoObserver) {
            Ok(d) => {
                survived += usize::from(d.survived);
                match robust.combine {
                    // A survived case does not bind.
                    Combine::Survive if d.survived => f64::INFINITY,
                    _ => d.robust_fitness,
                }
            }
            // The evaluator refuses only what the objective's checks let through by
            // mistake: rank it worst, as a refused parameter set is.
            Err(_) => f64::NAN,
        };
        ran += 1;
        if fitness.is_nan() || fitness < worst {
            worst = fitness;
        }
        sum += fitness;
    }
    nominal.fitness = match robust.combine {
        Combine::Survive | Combine::Worst => worst,
        Combine::Mean => sum / (1 + ran) as f64,
    };
    nominal.metrics.extend([survived as f64, ran as f64]);
    nominal
}

/// The worse of two evaluations by fitness (a NaN fitness, a refused run, is worst); the
/// first on a tie.
fn worse(a: optim::Evaluation, b: optim::Evaluation) -> optim::Evaluation {
    if b.fitness.is_nan() || b.fitness < a.fitness {
        b
    } else {
        a
    }
}

/// One scored walking run of `x` at communication step `step` (s), with the metrics of
/// `fitness` ([`METRIC_NAMES`], then [`EFFORT_METRIC_NAMES`] for the effort).
fn run_at(worker: &mut WalkingEvaluator, x: &[f64], step: f64, fitness: FitnessKind) -> optim::Evaluation {
    worker.master_mut().set_step_size(step);
    let effort = fitness == FitnessKind::Effort;
    let count = METRIC_NAMES.len() + if effort { EFFORT_METRIC_NAMES.len() } else { 0 };
    match worker.evaluate(x) {
        Ok(outcome) => {
            let m = outcome.metrics;
            let completed = f64::from(u8::from(outcome.stop == crate::walking::scoring::StopReason::Completed));
            let mut metrics = Vec::with_capacity(count);
            metrics.extend([m.time, m.distance, m.torque_active, m.mean_speed(), completed]);
            if effort {
                metrics.extend([
                    worker.fitness.effort(&m),
                    m.steady_speed(),
                    m.torque_squared,
                    m.positive_work,
                    m.peak_grf_bw,
                ]);
            }
            optim::Evaluation::new(outcome.fitness, metrics)
        }
        // A parameter set the controller refuses (or a slave that cannot be reset)
        // ranks worst; the optimiser carries on.
        Err(_) => optim::Evaluation::new(f64::NAN, vec![f64::NAN; count]),
    }
}

/// Whether controller parameter `name` may be held at `value` (`--fix`, a study's
/// `controller.<name>` axis): a settable parameter of the controller (checked against the
/// in-process controller, whose variables are the FMU's), a finite value, and within the
/// bounds the search gives it if the search may tune it (`cpg.frequency` within
/// `frequency_bounds`, or the controller's own limits when they are not known yet).
pub fn check_fixed(name: &str, value: f64, frequency_bounds: Option<(f64, f64)>) -> Result<(), String> {
    let interfaces = monolithic::walking_interfaces();
    if let Some(controller) = interfaces.iter().find(|i| i.model_identifier == "controller") {
        crate::system::settable_variable("controller", controller, name).map_err(|e| format!("--fix {name}: {e}"))?;
    }
    if !value.is_finite() {
        return Err(format!("--fix {name}={value}: the value must be finite"));
    }
    let frequency = frequency_bounds.unwrap_or(fmu_controller::limits::FREQUENCY_HZ);
    let space = search_space(Some(frequency), true);
    match space.iter().find(|(n, _)| n == name) {
        Some((_, (lo, hi))) if !(*lo..=*hi).contains(&value) => {
            Err(format!("--fix {name}={value}: outside the range [{lo}, {hi}] the search gives it"))
        }
        _ => Ok(()),
    }
}

/// The parameters the search may tune, with their bounds: the knot coordinates, then
/// [`FREQUENCY_PARAMETER`] within `frequency_bounds` if given, then [`CLOSED_LOOP_PARAMETERS`]
/// if `closed_loop`.
fn search_space(frequency_bounds: Option<(f64, f64)>, closed_loop: bool) -> Vec<(String, (f64, f64))> {
    let mut space: Vec<(String, (f64, f64))> =
        monolithic::controller_parameter_names().iter().cloned().zip(monolithic::controller_parameter_bounds()).collect();
    space.extend(frequency_bounds.map(|bounds| (FREQUENCY_PARAMETER.to_owned(), bounds)));
    if closed_loop {
        space.extend(CLOSED_LOOP_PARAMETERS.iter().map(|(name, bounds)| ((*name).to_owned(), *bounds)));
    }
    space
}

/// The optimised parameters' names, in the position's order: the search space less the fixed
/// parameters.
fn parameter_names(settings: &ObjectiveSettings) -> Vec<String> {
    search_space(settings.frequency_bounds, settings.closed_loop)
        .into_iter()
        .map(|(name, _)| name)
        .filter(|name| !settings.fixed.contains_key(name))
        .collect()
}

#[cfg(test)]
mod tests {
    use super::*;
    use optim::Objective;

    fn settings(check_step_ratio: Option<f64>) -> ObjectiveSettings {
        ObjectiveSettings {
            fitness: FitnessKind::Eq10,
            in_process: true,
            fmu_dir: PathBuf::from("unused"),
            step: 1e-3,
            stop_time: 1.0,
            check_step_ratio,
            speed: None,
            frequency_bounds: None,
            grf_limit: None,
            robust: None,
            closed_loop: false,
            subject: None,
            fixed: BTreeMap::new(),
        }
    }

    /// With a check step the score is the worse of the run at h and the run at ratio·h, each
    /// the same as a single-run objective at that step; the worker is left at h.
    #[test]
    fn checked_score_is_the_worse_of_the_two_steps() {
        let x = monolithic::default_controller_parameters();
        let checked = WalkingObjective::new(settings(Some(0.9))).expect("objective");
        let mut worker = checked.new_worker().expect("worker");
        let score = checked.evaluate(&mut worker, &x);
        assert_eq!(worker.master_mut().step_size(), 1e-3);

        let single = WalkingObjective::new(settings(None)).expect("objective");
        let mut other = single.new_worker().expect("worker");
        let at_h = single.evaluate(&mut other, &x);
        let at_check = run_at(&mut other, &x, 1e-3 * 0.9, FitnessKind::Eq10);
        assert_ne!(at_h.fitness, at_check.fitness, "the two steps should score differently");
        let expected = if at_check.fitness < at_h.fitness { &at_check } else { &at_h };
        assert_eq!(score.fitness, expected.fitness);
        assert_eq!(score.metrics, expected.metrics);
    }

    /// The check run is made only when the nominal score beats the particle's best: against
    /// an unbeatable incumbent the score is the nominal run's, against a beatable one the
    /// worse of the two, as `evaluate` gives.
    #[test]
    fn check_run_only_for_a_score_that_beats_the_incumbent() {
        let x = monolithic::default_controller_parameters();
        let checked = WalkingObjective::new(settings(Some(0.9))).expect("objective");
        let mut worker = checked.new_worker().expect("worker");
        let both = checked.evaluate(&mut worker, &x);
        let single = WalkingObjective::new(settings(None)).expect("objective");
        let mut other = single.new_worker().expect("worker");
        let nominal = single.evaluate(&mut other, &x);
        assert_ne!(both.fitness, nominal.fitness, "the check run should change this score");

        let above = checked.evaluate_against(&mut worker, &x, f64::INFINITY);
        assert_eq!((above.fitness, &above.metrics), (nominal.fitness, &nominal.metrics));
        let equal = checked.evaluate_against(&mut worker, &x, nominal.fitness);
        assert_eq!(equal.fitness, nominal.fitness, "a tie cannot improve a best: no check run");
        let below = checked.evaluate_against(&mut worker, &x, nominal.fitness - 1.0);
        assert_eq!((below.fitness, &below.metrics), (both.fitness, &both.metrics));
        assert_eq!(worker.master_mut().step_size(), 1e-3);
    }

    #[test]
    fn worse_ranks_nan_last_and_keeps_the_first_on_ties() {
        let e = |f: f64, m: f64| optim::Evaluation::new(f, vec![m]);
        assert_eq!(worse(e(2.0, 0.0), e(1.0, 1.0)).metrics, vec![1.0]);
        assert_eq!(worse(e(1.0, 0.0), e(2.0, 1.0)).metrics, vec![0.0]);
        assert_eq!(worse(e(1.0, 0.0), e(1.0, 1.0)).metrics, vec![0.0]);
        assert!(worse(e(1.0, 0.0), e(f64::NAN, 1.0)).fitness.is_nan());
        assert!(worse(e(f64::NAN, 0.0), e(1.0, 1.0)).fitness.is_nan());
    }

    /// `survive` keeps the nominal score while every case is survived and scores a case not
    /// survived as a fall; `worst` takes the cases' own scores.
    #[test]
    fn robust_cases_bind_only_when_not_survived_under_survive() {
        use crate::robustness::battery::{Combine, RobustSettings};
        use crate::walking::disturbance::{Disturbance, DisturbanceKind};
        let gait: serde_json::Map<String, serde_json::Value> = serde_json::from_str(
            &std::fs::read_to_string(concat!(env!("CARGO_MANIFEST_DIR"), "/gaits/effort-1.33.json")).expect("gait"),
        )
        .expect("json");
        let objective_with = |cases: Vec<Disturbance>, combine| {
            let mut s = settings(None);
            s.fitness = FitnessKind::Effort;
            s.stop_time = 10.0;
            s.frequency_bounds = Some(DEFAULT_FREQUENCY_BOUNDS);
            s.robust = (!cases.is_empty()).then_some(RobustSettings { combine, cases });
            WalkingObjective::new(s).expect("objective")
        };
        let nominal = objective_with(vec![], Combine::Survive);
        let x: Vec<f64> = nominal.parameter_names().iter().map(|n| gait[n].as_f64().expect("number")).collect();
        let alone = nominal.evaluate(&mut nominal.new_worker().expect("worker"), &x);
        let payload = Disturbance { kind: DisturbanceKind::Payload, magnitude: 5.0, phase: None };
        let shove = Disturbance { kind: DisturbanceKind::PushForward, magnitude: 150.0, phase: Some(0.25) };
        let survive = objective_with(vec![payload], Combine::Survive);
        let scored = survive.evaluate(&mut survive.new_worker().expect("worker"), &x);
        assert_eq!(scored.fitness, alone.fitness, "a survived case does not bind");
        assert_eq!(scored.metrics[scored.metrics.len() - 2..], [1.0, 1.0]);
        let worst = objective_with(vec![payload], Combine::Worst);
        let scored = worst.evaluate(&mut worst.new_worker().expect("worker"), &x);
        assert!(scored.fitness < alone.fitness, "the payload run costs more effort: {} vs {}", scored.fitness, alone.fitness);
        let falls = objective_with(vec![payload, shove], Combine::Survive);
        let scored = falls.evaluate(&mut falls.new_worker().expect("worker"), &x);
        assert!(scored.fitness <= -1e6, "{}", scored.fitness);
        assert_eq!(scored.metrics[scored.metrics.len() - 2..], [1.0, 2.0]);
    }

    /// A fixed optimised parameter leaves the search (its bound too) and every run has it at its
    /// value: the same score, bit for bit, as the full position with that value in its place;
    /// a fixed parameter the search does not tune changes the runs; params.json names both.
    #[test]
    fn a_fixed_parameter_is_held_in_every_run_and_left_out_of_the_search() {
        let full = WalkingObjective::new(settings(None)).expect("objective");
        let names = full.parameter_names();
        let k = names.iter().position(|n| n == "knee.stiffness.value[2]").expect("a knot value");
        let mut x = monolithic::default_controller_parameters();
        x[k] = 123.0;
        let mut fixed_settings = settings(None);
        fixed_settings.fixed.insert(names[k].clone(), 123.0);
        let fixed = WalkingObjective::new(fixed_settings).expect("objective");
        assert_eq!(fixed.parameter_names().len(), names.len() - 1);
        assert!(!fixed.parameter_names().contains(&names[k]));
        let mut bounds = full.bounds();
        bounds.remove(k);
        assert_eq!(fixed.bounds(), bounds);
        let mut reduced = x.clone();
        reduced.remove(k);
        let a = full.evaluate(&mut full.new_worker().expect("worker"), &x);
        let b = fixed.evaluate(&mut fixed.new_worker().expect("worker"), &reduced);
        assert_eq!((a.fitness.to_bits(), &a.metrics), (b.fitness.to_bits(), &b.metrics));
        assert_eq!(fixed.named_parameters(&reduced)[&names[k]], 123.0);
        assert_eq!(fixed.parameter_value(&names[k], &reduced), Some(123.0));
        assert_eq!(fixed.parameter_value(&names[0], &reduced), Some(reduced[0]));

        let default = monolithic::default_controller_parameters();
        let mut coupled = settings(None);
        coupled.fixed.insert("cpg.convergence".into(), 0.5);
        let coupled = WalkingObjective::new(coupled).expect("objective");
        assert_eq!(coupled.parameter_names(), names);
        let c = coupled.evaluate(&mut coupled.new_worker().expect("worker"), &default);
        let d = full.evaluate(&mut full.new_worker().expect("worker"), &default);
        assert_ne!(c.metrics, d.metrics, "cpg.convergence = 0.5 should change the run");
        assert_eq!(coupled.named_parameters(&default)["cpg.convergence"], 0.5);
    }

    #[test]
    fn bad_fixed_parameters_are_refused_with_the_reason() {
        let refused = |name: &str, value: f64| {
            let mut s = settings(None);
            s.fixed.insert(name.into(), value);
            match WalkingObjective::new(s) {
                Ok(_) => panic!("--fix {name}={value} accepted"),
                Err(e) => e.to_string(),
            }
        };
        let message = refused("cpg.couplin", 1.0);
        assert!(message.contains("cpg.couplin") && message.contains("cpg.coupling"), "{message}");
        let message = refused("knee.stiffness.value[2]", 1e6);
        assert!(message.contains("outside the range"), "{message}");
        assert!(refused("cpg.coupling", f64::NAN).contains("finite"));
        let mut all = settings(None);
        all.fixed = monolithic::controller_parameter_names().iter().cloned().zip(monolithic::default_controller_parameters()).collect();
        let message = WalkingObjective::new(all).err().expect("nothing to optimise").to_string();
        assert!(message.contains("nothing is left to optimise"), "{message}");
    }

    #[test]
    fn a_check_ratio_outside_zero_one_is_refused() {
        for ratio in [0.0, 1.0, 1.5, -0.1, f64::NAN] {
            assert!(WalkingObjective::new(settings(Some(ratio))).is_err(), "{ratio}");
        }
    }
}
