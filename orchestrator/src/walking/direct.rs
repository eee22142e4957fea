//! The walking evaluation with the two cores called directly: no [`crate::master::slave::Slave`], no
//! value references, no exchange buffers; the body's state and the controller's torques
//! passed as arrays.
//!
//! It runs the default walking system's coupling scheme (SPEC 4.1), stop rules and score
//! exactly as [`crate::walking::WalkingEvaluator`] does over the in-process cores, and gives
//! the same metrics bit for bit (a test asserts it). The FMI path agrees with both while the
//! values stay finite and in range: a non-finite torque is refused by the FMU's
//! `fmi2SetReal`, which ends that run as a slave failure instead of a non-finite sample.
//!
//! It is the strictest baseline of the FMI overhead benchmark: what remains of a walking
//! evaluation when every interface is gone, so that the master's generic machinery and the
//! in-process path's adapters (table look-ups per value) count as overhead too.

use std::path::Path;

use fmu_body::{Body, BodyModel, OutputGroup, Outputs, NQ};
use fmu_controller::params::{ControllerParams, ParamError};
use fmu_controller::{ConfigError, Controller, ControllerConfig};

use crate::error::SlaveError;
use crate::master::CommunicationPoints;
use crate::system::SystemDescription;
use crate::walking::scoring::{Fitness, FitnessKind, MetricsAccumulator, RunMetrics, StopReason, StopRules, WalkingSample};

/// Why a direct run could not be set up.
#[derive(Debug, thiserror::Error)]
pub enum DirectError {
    #[error("body parameters: {0}")]
    Body(#[from] fmu_body::ParamError),
    #[error(transparent)]
    Parameters(#[from] ParamError),
    #[error(transparent)]
    Controller(#[from] ConfigError),
    /// The direct path keeps no samples, so it cannot score the effort fitness's force and
    /// likeness terms; it exists to time the report's fitness functions.
    #[error("the direct path scores eq10, torque-power and speed-target, not {0}")]
    Unsupported(FitnessKind),
}

/// The default walking system run directly: its body ([`crate::system::walking_body`]), the
/// default controller with the optimised parameters set, its communication points and stop
/// time ([`SystemDescription::default_walking`]).
#[derive(Debug, Clone)]
pub struct DirectWalking {
    model: BodyModel,
    q0: [f64; NQ],
    qd0: [f64; NQ],
    rules: StopRules,
    fitness: Fitness,
    /// The default walking system's communication points.
    clock: CommunicationPoints,
}

/// One direct run: its metrics, why it ended and its score.
#[derive(Debug, Clone, PartialEq)]
pub struct DirectOutcome {
    pub metrics: RunMetrics,
    pub stop: StopReason,
    pub fitness: f64,
}

impl DirectWalking {
    /// The default walking system's body and experiment, scored with `fitness`.
    pub fn new(fitness: FitnessKind) -> Result<Self, DirectError> {
        if fitness == FitnessKind::Effort {
            return Err(DirectError::Unsupported(fitness));
        }
        let body = crate::system::walking_body();
        let experiment = SystemDescription::default_walking(Path::new("unused"));
        let model = BodyModel::new(body.params)?;
        let passive = &body.params.passive;
        let rules = StopRules::for_ranges([passive.hip, passive.knee, passive.ankle].map(|j| (j.theta_min, j.theta_max)));
        Ok(DirectWalking {
            model,
            q0: body.q0,
            qd0: body.qd0,
            rules,
            fitness: Fitness::for_runs_of(fitness, experiment.stop_time),
            clock: CommunicationPoints::new(experiment.start_time, experiment.stop_time, experiment.step),
        })
    }

    /// One run with the 72 controller parameters `values` (flat order).
    pub fn evaluate(&self, values: &[f64]) -> Result<DirectOutcome, DirectError> {
        let params = ControllerParams::from_flat(values)?;
        let mut controller = Controller::new(&ControllerConfig { params, ..ControllerConfig::default() })?;
        let mut body = Body::new(self.model.clone(), self.clock.start, self.q0, self.qd0);
        let mut outputs = Outputs::default();
        let mut accumulator = MetricsAccumulator::new();
        let (clock, steps) = (&self.clock, self.clock.steps);
        let mut stop = StopReason::Completed;
        for k in 0..=steps {
            let time = clock.time_at(k);
            // Exchange: the body's states and vertical foot loads (and com.y for the stop rules)
            // to the controller, its torques (direct feedthrough) back to the body.
            body.state_outputs(&mut outputs);
            body.derived_outputs(OutputGroup::Motion, &mut outputs);
            let torques = controller.torques(&outputs.angle, &outputs.velocity);
            body.torque = torques;
            let sample = WalkingSample {
                time,
                angles: outputs.angle,
                velocities: outputs.velocity,
                torques,
                com_y: outputs.com[1],
                pelvis_x: outputs.pelvis[0],
                grf_y: [outputs.grf[0][1], outputs.grf[1][1]],
            };
            if let Some(reason) = accumulator.add_checked(&self.rules, &sample) {
                stop = reason;
                break;
            }
            if k == steps {
                break;
            }
            let h = clock.time_at(k + 1) - time;
            if let Err(e) = body.step(h) {
                // Worded as the master words a slave's failure (`SlaveError`'s display).
                let failure = SlaveError { instance: "body".into(), call: "do_step", status: e.to_string() };
                stop = StopReason::SlaveFailed { message: failure.to_string() };
                break;
            }
            // The loads at `time`, held over the step as the master holds `grf_<side>.y`; open
            // loop they play no part.
            if let Err(e) = controller.step_with_loads(h, sample.grf_y) {
                let failure = SlaveError { instance: "controller".into(), call: "do_step", status: e.to_string() };
                stop = StopReason::SlaveFailed { message: failure.to_string() };
                break;
            }
        }
        let mut metrics = accumulator.metrics();
        // As the walking probe reports them (the body's mass.total and gravity).
        metrics.body_mass = self.model.total_mass;
        metrics.body_weight = self.model.total_mass * self.model.params.gravity;
        Ok(DirectOutcome { fitness: self.fitness.score_run(&metrics, stop == StopReason::Completed), metrics, stop })
    }
}
