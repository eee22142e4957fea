//! `orchestrator optimize`: the walking evaluation as a [`pso::Objective`] over the
//! controller's 72 knot coordinates (flat order, names and bounds from `fmu-controller`).
//!
//! Each optimiser worker thread builds its own [`WalkingEvaluator`] on that thread (the FMI
//! instances are not `Send`), loading its own copy of each FMU, and reuses it with
//! `fmi2Reset` between particles. An evaluation is a pure function of the position, so the
//! optimisation is bit-identical for any number of threads.

use std::path::PathBuf;

use serde::{Deserialize, Serialize};

use crate::error::Error;
use crate::monolithic;
use crate::scoring::FitnessKind;
use crate::system::{load_and_resolve, resolve, ResolvedSystem, SystemDescription};
use crate::walking::WalkingEvaluator;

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
}

impl ObjectiveSettings {
    /// The walking system these settings describe, resolved against the FMUs or the cores.
    pub fn system(&self) -> Result<ResolvedSystem, Error> {
        let mut description = SystemDescription::default_walking(&self.fmu_dir);
        description.step = self.step;
        description.stop_time = self.stop_time;
        if let Some(walking) = description.walking.as_mut() {
            walking.fitness = self.fitness;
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

/// The walking fitness of a controller parameter vector.
pub struct WalkingObjective {
    pub settings: ObjectiveSettings,
    system: ResolvedSystem,
}

/// A worker could not be created (e.g. an FMU failed to load on a worker thread).
#[derive(Debug, thiserror::Error)]
#[error("cannot create a walking evaluator: {0}")]
pub struct WorkerError(String);

impl WalkingObjective {
    pub fn new(settings: ObjectiveSettings) -> Result<Self, Error> {
        let system = settings.system()?;
        // Fail now, on the calling thread, rather than in every worker.
        let objective = WalkingObjective { settings, system };
        objective.evaluator().map_err(|e| Error::Optimize(e.to_string()))?;
        Ok(objective)
    }

    /// A fresh evaluator (FMUs or cores) for the calling thread.
    pub fn evaluator(&self) -> Result<WalkingEvaluator, Error> {
        let names = monolithic::controller_parameter_names();
        if self.settings.in_process {
            Ok(WalkingEvaluator::new(&self.system, monolithic::walking_slaves(), names)?)
        } else {
            WalkingEvaluator::from_fmus(&self.system, names)
        }
    }

    pub fn system(&self) -> &ResolvedSystem {
        &self.system
    }

    /// The position as a JSON object keyed by controller parameter names (the format of
    /// `--params`).
    pub fn named_parameters(position: &[f64]) -> serde_json::Value {
        let map: serde_json::Map<String, serde_json::Value> = monolithic::controller_parameter_names()
            .iter()
            .zip(position)
            .map(|(name, &value)| (name.clone(), serde_json::json!(value)))
            .collect();
        serde_json::Value::Object(map)
    }
}

impl pso::Objective for WalkingObjective {
    type Worker = WalkingEvaluator;
    type Error = WorkerError;

    fn bounds(&self) -> Vec<(f64, f64)> {
        monolithic::controller_parameter_bounds()
    }

    fn metric_names(&self) -> Vec<String> {
        METRIC_NAMES.iter().map(|s| (*s).to_owned()).collect()
    }

    fn new_worker(&self) -> Result<WalkingEvaluator, WorkerError> {
        self.evaluator().map_err(|e| WorkerError(e.to_string()))
    }

    fn evaluate(&self, worker: &mut WalkingEvaluator, x: &[f64]) -> pso::Evaluation {
        match worker.evaluate(x) {
            Ok(outcome) => {
                let m = outcome.metrics;
                let completed = f64::from(u8::from(outcome.stop == crate::scoring::StopReason::Completed));
                pso::Evaluation::new(
                    outcome.fitness,
                    vec![m.time, m.distance, m.torque_active, m.mean_speed(), completed],
                )
            }
            // A parameter set the controller refuses (or a slave that cannot be reset)
            // ranks worst; the optimiser carries on.
            Err(_) => pso::Evaluation::new(f64::NAN, vec![f64::NAN; METRIC_NAMES.len()]),
        }
    }
}
