//! What a finished optimisation leaves for people to read: `fitness.png` over the iterations,
//! and the replay of the best gait under `best/` (parameters, trajectory, plots with the
//! filtered ground force `walk_grf.png`, `summary.json` with the run's metrics, gait analysis
//! and re-runs at h/2 and h/4, and the gait viewer page `walk_viewer.html`).

use crate::commands::print_gait;
use crate::error::Error;

/// fitness.png: per iteration the max and mean of the fitness (and the best so far) and of
/// the time, distance and torque (report Fig 7).
pub fn fitness_plot(run_path: &std::path::Path, history: &[optim::IterationRecord]) -> Result<(), Error> {
    if history.is_empty() {
        return Ok(());
    }
    let iterations: Vec<f64> = history.iter().map(|r| r.iteration as f64).collect();
    let mut curves = vec![crate::plots::IterationCurves {
        name: "fitness".to_owned(),
        max: history.iter().map(|r| r.iteration_best_fitness).collect(),
        mean: history.iter().map(|r| r.mean_fitness).collect(),
        best_so_far: Some(history.iter().map(|r| r.best_fitness).collect()),
    }];
    for (m, name) in crate::walking::objective::METRIC_NAMES.iter().enumerate().take(3) {
        curves.push(crate::plots::IterationCurves {
            name: (*name).to_owned(),
            max: history.iter().map(|r| r.metric_max.get(m).copied().unwrap_or(f64::NAN)).collect(),
            mean: history.iter().map(|r| r.metric_mean.get(m).copied().unwrap_or(f64::NAN)).collect(),
            best_so_far: None,
        });
    }
    crate::plots::fitness_curves(&run_path.join("fitness.png"), &iterations, &curves)
}

/// The replay of the best position: run outcome and gait analysis, written to
/// `best/summary.json` and under `"summary"` in the run's `best.json`.
#[derive(Debug, serde::Serialize)]
pub struct BestSummary {
    pub fitness: f64,
    pub stop: crate::walking::scoring::StopReason,
    /// Walked the whole run without a stop rule firing.
    pub completed: bool,
    /// [`RunMetrics::time`](crate::walking::scoring::RunMetrics::time) again, under the name
    /// readers of earlier summaries look up.
    pub time_s: f64,
    /// Distance / time over the whole run (m/s).
    pub mean_speed_mps: f64,
    /// The run's metrics as a whole (whatever terms `RunMetrics` holds).
    pub metrics: crate::walking::scoring::RunMetrics,
    /// Heel strikes, alternation, one steady cycle against Winter's, stride and cadence
    /// against healthy adults, the filtered ground force in body weights, effort per joint.
    pub gait: crate::gait::GaitSummary,
    /// The same parameters re-run at half and a quarter of the communication step (and so of
    /// the body's internal step): a gait that only works at the step it was tuned at exploits
    /// integration error rather than walking (the optimiser's check runs saw half the step by
    /// default, never the quarter).
    pub half_step: StepCheck,
    pub quarter_step: StepCheck,
}

/// A re-run of the same parameters at another communication step.
#[derive(Debug, Clone, serde::Serialize)]
pub struct StepCheck {
    pub step_s: f64,
    pub completed: bool,
    pub stop: crate::walking::scoring::StopReason,
    pub time_s: f64,
    pub distance_m: f64,
    pub fitness: f64,
    /// Completed exactly when the run at the nominal step did.
    pub same_outcome: bool,
}

impl StepCheck {
    /// The check of `outcome`, run at `step` (s), against a nominal run that `nominal_completed`.
    pub fn from_outcome(step: f64, outcome: &crate::walking::WalkingOutcome, nominal_completed: bool) -> Self {
        let completed = outcome.stop == crate::walking::scoring::StopReason::Completed;
        StepCheck {
            step_s: step,
            completed,
            stop: outcome.stop.clone(),
            time_s: outcome.metrics.time,
            distance_m: outcome.metrics.distance,
            fitness: outcome.fitness,
            same_outcome: completed == nominal_completed,
        }
    }

    /// One line for the terminal.
    pub fn print(&self, what: &str) {
        println!(
            "at {what} ({} s): {}; {:.3} s, distance {:.3} m, fitness {:.6}{}",
            self.step_s,
            self.stop,
            self.time_s,
            self.distance_m,
            self.fitness,
            if self.same_outcome { "" } else { "  <- NOT robust to the step size" }
        );
    }
}

/// Re-runs `position` with the objective's settings at communication step `step` (s).
pub fn step_check(
    objective: &crate::walking::objective::WalkingObjective,
    position: &[f64],
    step: f64,
    nominal_completed: bool,
) -> Result<StepCheck, Error> {
    let mut settings = objective.settings.clone();
    settings.step = step;
    let outcome = crate::walking::objective::WalkingObjective::new(settings)?.evaluator()?.evaluate(position)?;
    Ok(StepCheck::from_outcome(step, &outcome, nominal_completed))
}

/// The title of `walk_torque_speed.png`.
pub(crate) const TORQUE_SPEED_TITLE: &str = "torque against speed per joint, both legs, after the start-up";

/// Re-runs the best position through the same system, writing its parameters, trajectory
/// CSV, walking plots and [`BestSummary`] into `dir`.
pub fn best_gait(
    objective: &crate::walking::objective::WalkingObjective,
    position: &[f64],
    dir: &std::path::Path,
    normative: &crate::plots::NormativeCycle,
) -> Result<BestSummary, Error> {
    std::fs::create_dir_all(dir).map_err(|e| Error::io(format!("creating {}", dir.display()), e))?;
    let params_path = dir.join("params.json");
    let text = serde_json::to_string_pretty(&objective.named_parameters(position))
        .map_err(|e| Error::Optimize(e.to_string()))?;
    std::fs::write(&params_path, text).map_err(|e| Error::io(format!("writing {}", params_path.display()), e))?;
    let mut evaluator = objective.evaluator()?;
    let system = objective.system();
    let mut recorder = crate::master::record::Recorder::new(system, &system.record);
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
    let gait = crate::gait::analyse(&recorder, normative, &crate::gait::GaitOptions::default())?;
    print_gait(&gait);
    // Winter's cycle is aligned on the steady cycle's heel strike, at its stride time; without
    // a steady cycle, at the CPG's period (its optimised or fixed frequency, else the
    // controller's 1 Hz).
    let frequency = objective.parameter_value(crate::walking::objective::FREQUENCY_PARAMETER, position).unwrap_or(1.0);
    let overlay = crate::plots::NormativeOverlay::aligned(normative.clone(), &gait, &recorder, 1.0 / frequency);
    crate::plots::joint_angles(&dir.join("walk_joint_angles.png"), "best gait", &recorder, Some(&overlay))?;
    crate::plots::impedance(&dir.join("walk_impedance.png"), "best gait: θref, k, b", &recorder, None)?;
    let poses = crate::plots::poses(&recorder, 0.1)?;
    crate::plots::stick_figures(&dir.join("walk_stick_figures.png"), "best gait, every 0.1 s", &poses, 0.0)?;
    let forces = crate::gait::filtered_forces(&recorder)?;
    crate::plots::ground_force(&dir.join("walk_grf.png"), "best gait: vertical ground force per foot, filtered", &forces, &gait.ground_force)?;
    crate::plots::torque_speed(&dir.join("walk_torque_speed.png"), TORQUE_SPEED_TITLE, &recorder, &gait.torque_speed)?;
    if let Some(cycle) = gait.cycle.as_ref() {
        // One steady stride every 0.05 s, spread 0.4 m apart so that the figures do not overlap.
        let stride: Vec<_> = crate::plots::poses(&recorder, 0.05)?
            .into_iter()
            .filter(|p| p.time >= cycle.start_s - 1e-9 && p.time <= cycle.start_s + cycle.duration_s + 1e-9)
            .collect();
        let title = format!("steady stride from {:.2} s, every 0.05 s (spread 0.4 m apart)", cycle.start_s);
        crate::plots::stick_figures(&dir.join("walk_stride.png"), &title, &crate::plots::spread_poses(&stride, 0.4), 0.0)?;
    }
    let completed = outcome.stop == crate::walking::scoring::StopReason::Completed;
    let half_step = step_check(objective, position, objective.settings.step / 2.0, completed)?;
    half_step.print("half the step");
    let quarter_step = step_check(objective, position, objective.settings.step / 4.0, completed)?;
    quarter_step.print("a quarter of the step");
    let summary = BestSummary {
        fitness: outcome.fitness,
        completed,
        stop: outcome.stop.clone(),
        time_s: m.time,
        mean_speed_mps: m.mean_speed(),
        metrics: *m,
        gait,
        half_step,
        quarter_step,
    };
    let path = dir.join("summary.json");
    let text = serde_json::to_string_pretty(&summary).map_err(|e| Error::Optimize(e.to_string()))?;
    std::fs::write(&path, text).map_err(|e| Error::io(format!("writing {}", path.display()), e))?;
    let value = serde_json::to_value(&summary).map_err(|e| Error::Optimize(e.to_string()))?;
    crate::viewer::write_run(&dir.join("walk_viewer.html"), "best gait", &recorder, &summary.gait, &overlay, Some(&value))?;
    println!("wrote {}", dir.display());
    Ok(summary)
}

/// Adds `summary` under the key `"summary"` of the run's `best.json` (written by the
/// optimiser; it ignores keys it does not know when it reads the file back).
pub fn add_summary_to_best_json(run_path: &std::path::Path, summary: &BestSummary) -> Result<(), Error> {
    let path = run_path.join(optim::RunDir::BEST);
    let text = std::fs::read_to_string(&path).map_err(|e| Error::io(format!("reading {}", path.display()), e))?;
    let mut best: serde_json::Value =
        serde_json::from_str(&text).map_err(|e| Error::Optimize(format!("{}: {e}", path.display())))?;
    let value = serde_json::to_value(summary).map_err(|e| Error::Optimize(e.to_string()))?;
    match best.as_object_mut() {
        Some(object) => {
            object.insert("summary".into(), value);
        }
        None => return Err(Error::Optimize(format!("{}: not a JSON object", path.display()))),
    }
    let tmp = path.with_extension("json.tmp");
    let text = serde_json::to_string_pretty(&best).map_err(|e| Error::Optimize(e.to_string()))?;
    std::fs::write(&tmp, text).map_err(|e| Error::io(format!("writing {}", tmp.display()), e))?;
    std::fs::rename(&tmp, &path).map_err(|e| Error::io(format!("replacing {}", path.display()), e))
}

