//! The walking evaluation: the lockstep master plus the stop rules and the fitness of
//! SPEC 4.2-4.3, over either FMUs or the in-process cores.
//!
//! [`WalkingEvaluator`] is what the optimiser calls once per particle. It owns one body and
//! one controller slave and reuses them between evaluations (`fmi2Reset`), so it must stay
//! on the thread that created it: create one per worker thread.

use crate::error::{ImportError, SlaveError, SystemError};
use crate::fmu::FmiSlave;
use crate::master::{Flow, Master, NoObserver, Observer, RunEnd};
use crate::scoring::{Fitness, MetricsAccumulator, RunMetrics, StopReason, StopRules, WalkingSample, JOINTS};
use crate::slave::{Slave, StartValue, Value};
use crate::system::{ResolvedSystem, WalkingRoles};

/// Loads every FMU of `system` as an [`FmiSlave`], in system order.
pub fn load_fmi_slaves(system: &ResolvedSystem) -> Result<Vec<Box<dyn Slave>>, ImportError> {
    let mut slaves: Vec<Box<dyn Slave>> = Vec::with_capacity(system.fmus.len());
    for fmu in &system.fmus {
        slaves.push(Box::new(FmiSlave::load(&fmu.path, &fmu.name)?));
    }
    Ok(slaves)
}

/// Reads what the stop rules and the score need at each communication point, applies the
/// stop rules and accumulates the metrics.
#[derive(Debug, Clone)]
pub struct WalkingProbe {
    body: usize,
    controller: usize,
    /// Body value references: 6 angles, 6 velocities, com.y, pelvis.x.
    body_refs: Vec<u32>,
    /// Controller value references: 6 torques.
    torque_refs: Vec<u32>,
    body_values: Vec<f64>,
    torque_values: Vec<f64>,
    pub rules: StopRules,
    accumulator: MetricsAccumulator,
    stop: Option<StopReason>,
}

impl WalkingProbe {
    /// Finds the body's `<joint>.angle`, `<joint>.velocity`, `com.y`, `pelvis.x` and the
    /// controller's `<joint>.torque` outputs.
    pub fn new(system: &ResolvedSystem, roles: WalkingRoles) -> Result<Self, SystemError> {
        let find = |fmu: usize, name: &str| -> Result<u32, SystemError> {
            let interface = &system.fmus[fmu].interface;
            interface
                .variable(name)
                .map(|v| v.value_reference)
                .ok_or_else(|| SystemError::UnknownVariable {
                    instance: system.fmus[fmu].name.clone(),
                    variable: name.to_owned(),
                    context: "[walking] stop rules and fitness".into(),
                })
        };
        let mut body_refs = Vec::with_capacity(14);
        for suffix in ["angle", "velocity"] {
            for joint in JOINTS {
                body_refs.push(find(roles.body, &format!("{joint}.{suffix}"))?);
            }
        }
        body_refs.push(find(roles.body, "com.y")?);
        body_refs.push(find(roles.body, "pelvis.x")?);
        let mut torque_refs = Vec::with_capacity(6);
        for joint in JOINTS {
            torque_refs.push(find(roles.controller, &format!("{joint}.torque"))?);
        }
        Ok(WalkingProbe {
            body: roles.body,
            controller: roles.controller,
            body_values: vec![0.0; body_refs.len()],
            torque_values: vec![0.0; torque_refs.len()],
            body_refs,
            torque_refs,
            rules: StopRules::default(),
            accumulator: MetricsAccumulator::new(),
            stop: None,
        })
    }

    /// Forgets the previous run.
    pub fn clear(&mut self) {
        self.accumulator = MetricsAccumulator::new();
        self.stop = None;
    }

    pub fn metrics(&self) -> RunMetrics {
        self.accumulator.metrics()
    }

    /// The stop rule that ended the run, if one did.
    pub fn stop_reason(&self) -> Option<&StopReason> {
        self.stop.as_ref()
    }

    /// The last sample that entered the metrics.
    pub fn last_sample(&self) -> &WalkingSample {
        self.accumulator.last_sample()
    }
}

impl Observer for WalkingProbe {
    fn observe(&mut self, time: f64, slaves: &mut [Box<dyn Slave>]) -> Result<Flow, SlaveError> {
        slaves[self.body].get_real(&self.body_refs, &mut self.body_values)?;
        slaves[self.controller].get_real(&self.torque_refs, &mut self.torque_values)?;
        let mut sample = WalkingSample {
            time,
            com_y: self.body_values[12],
            pelvis_x: self.body_values[13],
            ..WalkingSample::default()
        };
        sample.angles.copy_from_slice(&self.body_values[0..6]);
        sample.velocities.copy_from_slice(&self.body_values[6..12]);
        sample.torques.copy_from_slice(&self.torque_values);
        match self.rules.check(&sample) {
            None => {
                self.accumulator.add(&sample);
                Ok(Flow::Continue)
            }
            Some(reason) => {
                // A non-finite sample is not scored: the run counts up to the last finite one.
                if !matches!(reason, StopReason::NonFinite { .. }) {
                    self.accumulator.add(&sample);
                }
                self.stop = Some(reason);
                Ok(Flow::Stop)
            }
        }
    }
}

/// The result of one walking run.
#[derive(Debug, Clone, PartialEq)]
pub struct WalkingOutcome {
    pub metrics: RunMetrics,
    pub stop: StopReason,
    /// The configured fitness of `metrics`.
    pub fitness: f64,
    /// Communication steps taken.
    pub steps: usize,
}

/// One body + controller pair, reused across runs: what an optimiser worker owns.
pub struct WalkingEvaluator {
    master: Master,
    probe: WalkingProbe,
    pub fitness: Fitness,
    controller: usize,
    /// Value references of the optimised controller parameters, in flat order.
    parameter_refs: Vec<u32>,
    parameter_values: Vec<StartValue>,
}

impl WalkingEvaluator {
    /// Builds an evaluator over `slaves` (in `system` order). `parameter_names` are the
    /// controller parameters that [`WalkingEvaluator::evaluate`] sets, in flat order.
    pub fn new(
        system: &ResolvedSystem,
        slaves: Vec<Box<dyn Slave>>,
        parameter_names: &[String],
    ) -> Result<Self, SystemError> {
        let roles = system
            .walking
            .ok_or_else(|| SystemError::Invalid("not a walking system: add a [walking] table".into()))?;
        let probe = WalkingProbe::new(system, roles)?;
        let controller = &system.fmus[roles.controller];
        let mut parameter_refs = Vec::with_capacity(parameter_names.len());
        for name in parameter_names {
            let start = crate::system::start_value(&controller.name, &controller.interface, name, &toml::Value::Float(0.0))?;
            parameter_refs.push(start.value_reference);
        }
        Ok(WalkingEvaluator {
            master: Master::new(system, slaves)?,
            probe,
            fitness: Fitness::new(roles.fitness),
            controller: roles.controller,
            parameter_values: Vec::with_capacity(parameter_refs.len()),
            parameter_refs,
        })
    }

    /// The FMI path: loads the system's FMUs (each with its own extracted copy).
    pub fn from_fmus(system: &ResolvedSystem, parameter_names: &[String]) -> Result<Self, crate::Error> {
        let slaves = load_fmi_slaves(system)?;
        Ok(Self::new(system, slaves, parameter_names)?)
    }

    pub fn master_mut(&mut self) -> &mut Master {
        &mut self.master
    }

    pub fn probe(&self) -> &WalkingProbe {
        &self.probe
    }

    /// The probe, e.g. to change its stop rules.
    pub fn probe_mut(&mut self) -> &mut WalkingProbe {
        &mut self.probe
    }

    /// Runs once with the controller parameters `values` (flat order of the names given at
    /// construction), observing with `extra` as well (e.g. a recorder).
    pub fn run_with(&mut self, values: &[f64], extra: &mut dyn Observer) -> Result<WalkingOutcome, crate::Error> {
        self.run_with_end(values, extra).map(|(outcome, _)| outcome)
    }

    /// As [`WalkingEvaluator::run_with`], also returning how the master's loop ended.
    pub fn run_with_end(
        &mut self,
        values: &[f64],
        extra: &mut dyn Observer,
    ) -> Result<(WalkingOutcome, RunEnd), crate::Error> {
        if values.len() != self.parameter_refs.len() {
            return Err(crate::Error::Usage(format!(
                "{} controller parameter values given, {} expected",
                values.len(),
                self.parameter_refs.len()
            )));
        }
        if let Some(i) = values.iter().position(|v| !v.is_finite()) {
            return Err(crate::Error::Usage(format!("controller parameter {i} is not finite ({})", values[i])));
        }
        self.parameter_values.clear();
        self.parameter_values.extend(
            self.parameter_refs
                .iter()
                .zip(values)
                .map(|(&value_reference, &v)| StartValue {
                    value_reference,
                    value: Value::Real(v),
                }),
        );
        self.master.initialize(&[(self.controller, &self.parameter_values)])?;
        self.probe.clear();
        let end = {
            let mut observers = (&mut self.probe, extra);
            self.master.run(&mut observers)
        };
        Ok((self.outcome(&end), end))
    }

    /// Runs once with the controller parameters `values` and scores the run.
    pub fn evaluate(&mut self, values: &[f64]) -> Result<WalkingOutcome, crate::Error> {
        self.run_with(values, &mut NoObserver)
    }

    fn outcome(&self, end: &RunEnd) -> WalkingOutcome {
        let stop = match (&end.failure, self.probe.stop_reason()) {
            (_, Some(reason)) => reason.clone(),
            (Some(failure), None) => StopReason::SlaveFailed {
                message: failure.to_string(),
            },
            (None, None) => StopReason::Completed,
        };
        let metrics = self.probe.metrics();
        WalkingOutcome {
            fitness: self.fitness.score(&metrics),
            metrics,
            stop,
            steps: end.steps,
        }
    }
}
