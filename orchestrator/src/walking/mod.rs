//! The walking evaluation: the lockstep master plus the stop rules and the fitness of
//! SPEC 4.2-4.3, over either FMUs or the in-process cores.
//!
//! [`WalkingEvaluator`] is what the optimiser calls once per particle. It owns one body and
//! one controller slave and reuses them between evaluations (`fmi2Reset`), so it must stay
//! on the thread that created it: create one per worker thread.

pub mod direct;
pub mod disturbance;
pub mod monolithic;
pub mod objective;
pub mod scoring;

use crate::error::{closest_name, ImportError, SlaveError, SystemError};
use crate::master::slave::{Slave, StartValue, Value};
use crate::master::{Exchange, ExchangeSlot, Flow, Master, NoObserver, Observer, RunEnd};
use crate::system::{ResolvedSystem, WalkingRoles};
use crate::walking::scoring::{Fitness, FitnessKind, MetricsAccumulator, RunMetrics, StopReason, StopRules, WalkingSample, JOINTS};

/// Loads every FMU of `system` (FMI 2.0 or 3.0, see [`crate::fmu::load`]), in system order.
pub fn load_fmi_slaves(system: &ResolvedSystem) -> Result<Vec<Box<dyn Slave>>, ImportError> {
    let mut slaves: Vec<Box<dyn Slave>> = Vec::with_capacity(system.fmus.len());
    for fmu in &system.fmus {
        slaves.push(crate::fmu::load(&fmu.path, &fmu.name)?);
    }
    Ok(slaves)
}

/// Number of values the probe reads per communication point: 6 angles, 6 velocities,
/// `com.y`, `pelvis.x`, `grf_l.y`, `grf_r.y`, 6 torques (in this order in [`WalkingProbe`]'s
/// buffer: the body's values one block, the controller's another).
const PROBE_VALUES: usize = 22;
const COM_Y: usize = 12;
const PELVIS_X: usize = 13;
const GRF_Y: usize = 14;
const TORQUES: usize = 16;

/// Values the probe reads from one slave itself (those the exchange does not carry).
#[derive(Debug, Clone)]
struct DirectRead {
    fmu: usize,
    refs: Vec<u32>,
    /// Where each value goes in the probe's buffer.
    targets: Vec<usize>,
    buffer: Vec<f64>,
}

/// Values of the probe's buffer from `target` on that lie one after another in one
/// exchange buffer from `slot` on: copied as one block at every communication point.
#[derive(Debug, Clone, Copy, PartialEq, Eq)]
struct ExchangedRun {
    target: usize,
    slot: ExchangeSlot,
    len: usize,
}

/// Where each of the probe's values comes from, bound to an exchange plan at the first
/// communication point of a run.
#[derive(Debug, Clone)]
struct ProbeSources {
    /// The values the exchange has already read, as runs (the walking system has two: the
    /// twelve joint states with `com.y` and `pelvis.x` from the body's get, and the six
    /// torques from the controller's).
    exchanged: Vec<ExchangedRun>,
    /// The rest, read with one `fmi2GetReal` per slave.
    direct: Vec<DirectRead>,
}

/// Reads what the stop rules and the score need at each communication point, applies the
/// stop rules and accumulates the metrics.
///
/// The joint angles and velocities (body → controller) and the torques (controller → body)
/// are connections of the walking system, so the probe takes them from the exchange buffers
/// ([`Exchange`]) instead of asking the slaves again; [`WalkingEvaluator`] has the master
/// read `com.y` and `pelvis.x` in the same call as the body's connected outputs
/// ([`Master::monitor`]). The values are the same either way (read at the same point, with
/// the same inputs set), so the scores do not change; under a master that does not read
/// some of them, the probe reads those itself.
#[derive(Debug, Clone)]
pub struct WalkingProbe {
    /// (slave index, value reference) of each value, in buffer order.
    sources: [(usize, u32); PROBE_VALUES],
    bound: Option<ProbeSources>,
    values: [f64; PROBE_VALUES],
    /// The body's `passive.{hip,knee,ankle}.theta_{min,max}` parameters (slave, value
    /// references), if it has them: the stop rules' joint ranges follow the body's own.
    range_parameters: Option<(usize, [u32; 6])>,
    /// The body's `mass.total` and `gravity` (slave, value references), if it has them:
    /// body weight for the force terms and the effort.
    weight_variables: Option<(usize, [u32; 2])>,
    /// `mass.total` and `gravity` read at the first communication point of the run.
    mass_and_gravity: Option<(f64, f64)>,
    /// Winter's cycle, when the score needs the strides' correlations with it.
    normative: Option<std::sync::Arc<crate::plots::NormativeCycle>>,
    /// The stop rules. With [`WalkingProbe::ranges_from_body`] their joint ranges are read
    /// from the body at the start of each run (Table 1 for a body without those parameters).
    pub rules: StopRules,
    /// Take the joint ranges from the body (default); false keeps `rules` as set.
    pub ranges_from_body: bool,
    accumulator: MetricsAccumulator,
    stop: Option<StopReason>,
}

impl WalkingProbe {
    /// Finds the body's `<joint>.angle`, `<joint>.velocity`, `com.y`, `pelvis.x`, `grf_l.y`,
    /// `grf_r.y` and the controller's `<joint>.torque` outputs.
    pub fn new(system: &ResolvedSystem, roles: WalkingRoles) -> Result<Self, SystemError> {
        let find = |fmu: usize, name: &str| -> Result<(usize, u32), SystemError> {
            let interface = &system.fmus[fmu].interface;
            interface
                .variable(name)
                .map(|v| (fmu, v.value_reference))
                .ok_or_else(|| SystemError::UnknownVariable {
                    instance: system.fmus[fmu].name.clone(),
                    variable: name.to_owned(),
                    context: "[walking] stop rules and fitness".into(),
                    closest: closest_name(name, interface.variables.iter().map(|v| v.name.as_str())),
                })
        };
        let mut sources = Vec::with_capacity(PROBE_VALUES);
        for suffix in ["angle", "velocity"] {
            for joint in JOINTS {
                sources.push(find(roles.body, &format!("{joint}.{suffix}"))?);
            }
        }
        sources.push(find(roles.body, "com.y")?);
        sources.push(find(roles.body, "pelvis.x")?);
        sources.push(find(roles.body, "grf_l.y")?);
        sources.push(find(roles.body, "grf_r.y")?);
        for joint in JOINTS {
            sources.push(find(roles.controller, &format!("{joint}.torque"))?);
        }
        let body = &system.fmus[roles.body].interface;
        let mut range_refs = Vec::with_capacity(6);
        for joint in ["hip", "knee", "ankle"] {
            for bound in ["theta_min", "theta_max"] {
                if let Some(v) = body.variable(&format!("passive.{joint}.{bound}")) {
                    range_refs.push(v.value_reference);
                }
            }
        }
        let range_parameters = <[u32; 6]>::try_from(range_refs).ok().map(|refs| (roles.body, refs));
        let weight_variables = match (body.variable("mass.total"), body.variable("gravity")) {
            (Some(mass), Some(gravity)) => Some((roles.body, [mass.value_reference, gravity.value_reference])),
            _ => None,
        };
        let sources: [(usize, u32); PROBE_VALUES] = sources
            .try_into()
            .map_err(|_| SystemError::Invalid("walking probe: wrong number of monitored variables".into()))?;
        Ok(WalkingProbe {
            sources,
            bound: None,
            values: [0.0; PROBE_VALUES],
            range_parameters,
            weight_variables,
            mass_and_gravity: None,
            normative: None,
            rules: StopRules::default(),
            ranges_from_body: true,
            accumulator: MetricsAccumulator::new(),
            stop: None,
        })
    }

    /// Keep every sample's vertical foot forces and right-leg angles, for
    /// [`WalkingProbe::metrics_with_forces`]; with `normative`, the strides' correlations with it.
    pub fn record(&mut self, normative: Option<std::sync::Arc<crate::plots::NormativeCycle>>) {
        self.accumulator = MetricsAccumulator::recording();
        self.normative = normative;
    }

    /// Whether the body reports `mass.total` and `gravity` (needed for body weights).
    pub fn knows_body_weight(&self) -> bool {
        self.weight_variables.is_some()
    }

    /// Forgets the previous run.
    pub fn clear(&mut self) {
        self.accumulator.clear();
        self.mass_and_gravity = None;
        self.stop = None;
        // The next run may come from another master: bind to its exchange plan again.
        self.bound = None;
    }

    pub fn metrics(&self) -> RunMetrics {
        self.accumulator.metrics()
    }

    /// [`WalkingProbe::metrics`] with the body mass and weight and, when recording, the force
    /// terms over the limit `limit_bw` (body weights) and the Winter correlations; `step` is
    /// the communication step.
    pub fn metrics_with_forces(&self, limit_bw: f64, step: f64) -> RunMetrics {
        let mut metrics = self.accumulator.metrics();
        if let Some((body_mass, gravity)) = self.mass_and_gravity {
            let terms = crate::walking::scoring::RecordedTerms {
                body_mass,
                gravity,
                limit_bw,
                normative: self.normative.as_deref(),
            };
            terms.apply(&mut metrics, &self.accumulator, step);
        }
        metrics
    }

    /// The stop rule that ended the run, if one did.
    pub fn stop_reason(&self) -> Option<&StopReason> {
        self.stop.as_ref()
    }

    /// The last sample that entered the metrics.
    pub fn last_sample(&self) -> &WalkingSample {
        self.accumulator.last_sample()
    }

    /// Sets the stop rules' joint ranges from the body's passive-range parameters (once per
    /// run, at its first communication point), so that a system that overrides them is judged
    /// by its own body. Refuses ranges that are not finite or empty.
    fn read_joint_ranges(&mut self, slaves: &mut [Box<dyn Slave>]) -> Result<(), SlaveError> {
        let Some((body, refs)) = self.range_parameters.filter(|_| self.ranges_from_body) else {
            return Ok(());
        };
        let mut values = [0.0; 6];
        slaves[body].get_real(&refs, &mut values)?;
        let ranges: [(f64, f64); 3] = std::array::from_fn(|j| (values[2 * j], values[2 * j + 1]));
        if let Some(j) = ranges.iter().position(|(lo, hi)| !(lo.is_finite() && hi.is_finite() && lo < hi)) {
            let (lo, hi) = ranges[j];
            return Err(SlaveError {
                instance: slaves[body].instance_name().to_owned(),
                call: "stop rules",
                status: format!(
                    "passive.{}.theta_min/theta_max = [{lo}, {hi}] rad is not a finite, non-empty range",
                    ["hip", "knee", "ankle"][j]
                ),
            });
        }
        // The run's terrain stays: it belongs to the run, not to the body's ranges.
        self.rules = StopRules {
            terrain: self.rules.terrain,
            ..StopRules::for_ranges(ranges)
        };
        Ok(())
    }

    /// How many of the monitored values come from the exchange buffers (after the first
    /// communication point of a run; 0 before).
    pub fn exchanged_count(&self) -> usize {
        self.bound.as_ref().map_or(0, |b| b.exchanged.iter().map(|run| run.len).sum())
    }

}

/// Finds each of `sources` (slave, value reference) in the exchange, or plans to read it.
fn bind(sources: &[(usize, u32)], exchange: &Exchange<'_>) -> ProbeSources {
    let mut exchanged: Vec<ExchangedRun> = Vec::new();
    let mut direct: Vec<DirectRead> = Vec::new();
    for (index, &(fmu, value_reference)) in sources.iter().enumerate() {
        match exchange.locate(fmu, value_reference) {
            Some(slot) => match exchanged.last_mut() {
                Some(run) if run.target + run.len == index && Exchange::after(run.slot, run.len) == slot => run.len += 1,
                _ => exchanged.push(ExchangedRun { target: index, slot, len: 1 }),
            },
            None => {
                let read = match direct.iter_mut().position(|d| d.fmu == fmu) {
                    Some(i) => &mut direct[i],
                    None => {
                        direct.push(DirectRead {
                            fmu,
                            refs: Vec::new(),
                            targets: Vec::new(),
                            buffer: Vec::new(),
                        });
                        let last = direct.len() - 1;
                        &mut direct[last]
                    }
                };
                read.refs.push(value_reference);
                read.targets.push(index);
                read.buffer.push(0.0);
            }
        }
    }
    ProbeSources { exchanged, direct }
}

impl Observer for WalkingProbe {
    fn observe(&mut self, time: f64, slaves: &mut [Box<dyn Slave>], exchange: &Exchange<'_>) -> Result<Flow, SlaveError> {
        if self.bound.is_none() {
            // The first communication point of a run.
            self.read_joint_ranges(slaves)?;
            if let Some((body, refs)) = self.weight_variables {
                let mut values = [0.0; 2];
                slaves[body].get_real(&refs, &mut values)?;
                self.mass_and_gravity = Some((values[0], values[1]));
            }
        }
        let bound = self.bound.get_or_insert_with(|| bind(&self.sources, exchange));
        for read in &mut bound.direct {
            slaves[read.fmu].get_real(&read.refs, &mut read.buffer)?;
            for (&target, &value) in read.targets.iter().zip(&read.buffer) {
                self.values[target] = value;
            }
        }
        for run in &bound.exchanged {
            // The runs were located on this plan; a plan without them would be a bug of
            // ours, reported as non-finite values by the stop rules.
            if run.len == 1 {
                self.values[run.target] = exchange.get(run.slot).unwrap_or(f64::NAN);
                continue;
            }
            let targets = &mut self.values[run.target..run.target + run.len];
            match exchange.get_run(run.slot, run.len) {
                Some(values) => targets.copy_from_slice(values),
                None => targets.fill(f64::NAN),
            }
        }
        let v = &self.values;
        let six = |from: usize| -> [f64; 6] { std::array::from_fn(|j| v[from + j]) };
        let sample = WalkingSample {
            time,
            angles: six(0),
            velocities: six(6),
            torques: six(TORQUES),
            com_y: v[COM_Y],
            pelvis_x: v[PELVIS_X],
            grf_y: [v[GRF_Y], v[GRF_Y + 1]],
        };
        match self.accumulator.add_checked(&self.rules, &sample) {
            None => Ok(Flow::Continue),
            Some(reason) => {
                self.stop = Some(reason);
                Ok(Flow::Stop)
            }
        }
    }
}

/// The fitness of a walking system's `[walking]` roles for runs of `stop_time` seconds, with its
/// requested speed; refuses a speed the model cannot walk and a run too short for the start-up.
pub fn walking_fitness(roles: WalkingRoles, stop_time: f64) -> Result<Fitness, SystemError> {
    let mut fitness = Fitness::for_runs_of(roles.fitness, stop_time);
    if let Some(speed) = roles.speed {
        if !(speed > 0.0 && speed <= crate::walking::scoring::MAX_TARGET_SPEED) {
            return Err(SystemError::Invalid(format!(
                "requested speed {speed} m/s: must lie in (0, {}] m/s (faster, people run; this walker cannot)",
                crate::walking::scoring::MAX_TARGET_SPEED
            )));
        }
        fitness.target_speed = speed;
    }
    if let Some(limit) = roles.grf_limit {
        if !(limit.is_finite() && limit > 0.0) {
            return Err(SystemError::Invalid(format!("force limit {limit} body weights: must be positive and finite")));
        }
        fitness.grf_limit = limit;
    }
    let needs_startup = matches!(roles.fitness, FitnessKind::SpeedTarget | FitnessKind::Effort);
    if needs_startup && stop_time <= fitness.startup_time {
        return Err(SystemError::Invalid(format!(
            "the {} fitness needs a stop time longer than its {} s start-up (got {} s)",
            roles.fitness, fitness.startup_time, stop_time
        )));
    }
    Ok(fitness)
}

/// The controller's load-feedback gains: non-zero makes the CPG closed loop.
const FEEDBACK_GAINS: [&str; 2] = ["cpg.reset.gain", "cpg.adapt.gain"];
/// The controller's load inputs, which a closed loop needs connected.
const LOAD_INPUTS: [&str; 2] = ["grf_l.y", "grf_r.y"];

/// Refuses, before anything runs, a walking system that would run something else than it
/// says: a closed-loop controller (a feedback gain set non-zero, or optimised) whose load
/// inputs are not connected (it would hear no heel strike and adapt to nothing), and a push
/// held by the system file at a non-zero value (a push is a disturbance over time, applied as
/// an input by `robustness` or a connection, not a constant force for the whole run).
fn check_walking_inputs(system: &ResolvedSystem, roles: WalkingRoles, parameter_names: &[String]) -> Result<(), SystemError> {
    let held = |fmu: usize, name: &str| -> Option<f64> {
        let v = system.fmus[fmu].interface.variable(name)?;
        system.fmus[fmu].start_values.iter().rev().find_map(|s| match s.value {
            Value::Real(x) if s.value_reference == v.value_reference => Some(x),
            _ => None,
        })
    };
    let controller = &system.fmus[roles.controller];
    let closed = FEEDBACK_GAINS
        .iter()
        .find(|&&gain| parameter_names.iter().any(|n| n == gain) || held(roles.controller, gain).is_some_and(|g| g != 0.0));
    if let Some(gain) = closed {
        for input in LOAD_INPUTS {
            let connected = controller.interface.variables.iter().position(|v| v.name == input).is_some_and(|variable| {
                system.connections.iter().any(|c| c.to.fmu == roles.controller && c.to.variable == variable)
            });
            if !connected {
                return Err(SystemError::Invalid(format!(
                    "{}.{gain} makes the CPG closed loop, but its load input {}.{input} is not connected: wire it from the body's {input} (by name, or a [[connection]])",
                    controller.name, controller.name
                )));
            }
        }
    }
    for push in ["push.x", "push.y"] {
        if let Some(force) = held(roles.body, push).filter(|&f| f != 0.0) {
            return Err(SystemError::Invalid(format!(
                "{}.{push} = {force} N: the push is an input over time, not a parameter; hold it at 0 and apply pushes with `orchestrator robustness` (or connect it to a signal)",
                system.fmus[roles.body].name
            )));
        }
    }
    Ok(())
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
    body: usize,
    /// What a disturbed run sets and reads.
    disturbance_targets: disturbance::DisturbanceTargets,
}

/// A disturbed run: its outcome and whether the walker survived the disturbance (see
/// [`disturbance`]).
#[derive(Debug, Clone, PartialEq)]
pub struct DisturbedOutcome {
    pub outcome: WalkingOutcome,
    pub survived: bool,
    /// The pelvis's forward position at the end of the run (m).
    pub final_x: f64,
    /// Where the pelvis had to get to (m); `None`: a push that never fired.
    pub finish_line: Option<f64>,
    /// When the push began (s), for a push.
    pub push_started: Option<f64>,
    /// The run's score for a robust objective: its fitness if survived, else
    /// [`Fitness::score_not_survived`].
    pub robust_fitness: f64,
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
        check_walking_inputs(system, roles, parameter_names)?;
        let probe = WalkingProbe::new(system, roles)?;
        let controller = &system.fmus[roles.controller];
        let mut parameter_refs = Vec::with_capacity(parameter_names.len());
        for name in parameter_names {
            parameter_refs.push(crate::system::settable_variable(&controller.name, &controller.interface, name)?.value_reference);
        }
        let fitness = walking_fitness(roles, system.stop_time)?;
        let mut probe = probe;
        if roles.fitness == FitnessKind::Effort {
            if !probe.knows_body_weight() {
                return Err(SystemError::Invalid(format!(
                    "the effort fitness needs the body's mass.total and gravity (body weight), which {} does not have",
                    system.fmus[roles.body].name
                )));
            }
            let normative = match fitness.winter_targets {
                Some(_) => Some(std::sync::Arc::new(
                    crate::plots::NormativeCycle::winter2009().map_err(|e| SystemError::Invalid(e.to_string()))?,
                )),
                None => None,
            };
            probe.record(normative);
        }
        let mut master = Master::new(system, slaves)?;
        // What the stop rules and the score need beyond the connections (com.y, pelvis.x) is
        // read within the exchange's calls: one fmi2GetReal per slave and step.
        for &(fmu, value_reference) in &probe.sources {
            master.monitor(fmu, &[value_reference])?;
        }
        Ok(WalkingEvaluator {
            master,
            probe,
            fitness,
            controller: roles.controller,
            parameter_values: Vec::with_capacity(parameter_refs.len()),
            parameter_refs,
            body: roles.body,
            disturbance_targets: disturbance::DisturbanceTargets::new(system, roles.body, roles.controller),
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
    pub fn run_with<O: Observer + ?Sized>(&mut self, values: &[f64], extra: &mut O) -> Result<WalkingOutcome, crate::Error> {
        self.run_with_end(values, extra).map(|(outcome, _)| outcome)
    }

    /// As [`WalkingEvaluator::run_with`], also returning how the master's loop ended.
    pub fn run_with_end<O: Observer + ?Sized>(
        &mut self,
        values: &[f64],
        extra: &mut O,
    ) -> Result<(WalkingOutcome, RunEnd), crate::Error> {
        self.run_inner(values, &[], extra)
    }

    /// Runs once with the controller parameters `values` under `disturbance` (its body values
    /// set, its push applied, the stop rules on its terrain), observing with `extra` as well,
    /// and judges whether the walker survived it. A disturbance this body cannot take (a
    /// missing variable, a bad magnitude) is an error before anything runs; a fall is an
    /// outcome.
    pub fn run_disturbed<O: Observer + ?Sized>(
        &mut self,
        values: &[f64],
        disturbance: &disturbance::Disturbance,
        extra: &mut O,
    ) -> Result<DisturbedOutcome, crate::Error> {
        let body_values = self
            .disturbance_targets
            .body_start_values(disturbance)
            .map_err(|e| crate::Error::Usage(e.to_string()))?;
        let mut push = self.disturbance_targets.push_observer(disturbance);
        self.probe.rules.terrain = disturbance.terrain();
        let result = match push.as_mut() {
            Some(push) => self.run_inner(values, &body_values, &mut (push, extra)),
            None => self.run_inner(values, &body_values, extra),
        };
        self.probe.rules.terrain = None;
        let (outcome, _) = result?;
        let final_x = self.probe.last_sample().pelvis_x;
        let start_x = final_x - outcome.metrics.distance;
        let after_push = push.as_ref().and_then(|p| p.ended_at_x);
        let finish_line = disturbance.finish_line(after_push, start_x);
        let survived = outcome.stop == StopReason::Completed && finish_line.is_some_and(|line| final_x >= line);
        let robust_fitness = if survived {
            outcome.fitness
        } else {
            // A push that never fired: short by the whole way after it.
            let shortfall = finish_line.map_or(disturbance::FORWARD_AFTER, |line| line - final_x);
            self.fitness.score_not_survived(&outcome.metrics, shortfall)
        };
        Ok(DisturbedOutcome {
            survived,
            robust_fitness,
            final_x,
            finish_line,
            push_started: push.and_then(|p| p.started),
            outcome,
        })
    }

    /// One run with `values` for the controller and `body_values` for the body.
    fn run_inner<O: Observer + ?Sized>(
        &mut self,
        values: &[f64],
        body_values: &[StartValue],
        extra: &mut O,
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
        self.master.initialize(&[(self.controller, &self.parameter_values), (self.body, body_values)])?;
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
        let metrics = self.probe.metrics_with_forces(self.fitness.grf_limit, self.master.step_size());
        WalkingOutcome {
            fitness: self.fitness.score_run(&metrics, stop == StopReason::Completed),
            metrics,
            stop,
            steps: end.steps,
        }
    }
}

#[cfg(test)]
mod tests {
    use super::*;
    use crate::system::{resolve, ConnectionEntry, SystemDescription};

    fn walking(edit: impl FnOnce(&mut SystemDescription)) -> ResolvedSystem {
        let mut description = SystemDescription::default_walking(std::path::Path::new("unused"));
        edit(&mut description);
        resolve(&description, monolithic::walking_interfaces()).expect("resolve against the cores")
    }

    fn refusal(system: &ResolvedSystem, names: &[String]) -> String {
        match WalkingEvaluator::new(system, monolithic::walking_slaves(), names) {
            Ok(_) => panic!("accepted"),
            Err(e) => e.to_string(),
        }
    }

    /// The walking system wired by explicit connections: every one by-name wiring makes, less
    /// the controller's load inputs.
    fn without_load_inputs(description: &mut SystemDescription) {
        let by_name = resolve(description, monolithic::walking_interfaces()).expect("resolve");
        description.connect_by_name = false;
        description.connection = by_name
            .connections
            .iter()
            .map(|c| (by_name.qualified_name(c.from), by_name.qualified_name(c.to)))
            .filter(|(_, to)| !LOAD_INPUTS.iter().any(|input| to.ends_with(input)))
            .map(|(from, to)| ConnectionEntry { from, to })
            .collect();
    }

    #[test]
    fn a_closed_loop_controller_needs_its_load_inputs_connected() {
        let open = walking(without_load_inputs);
        assert!(WalkingEvaluator::new(&open, monolithic::walking_slaves(), &[]).is_ok(), "open loop needs no loads");
        let message = refusal(
            &walking(|d| {
                without_load_inputs(d);
                d.fmu.get_mut("controller").expect("controller").parameters.insert("cpg.reset.gain".into(), toml::Value::Float(0.5));
            }),
            &[],
        );
        assert!(message.contains("controller.cpg.reset.gain makes the CPG closed loop") && message.contains("grf_l.y is not connected"), "{message}");
        // Optimising a gain counts as closing the loop, whatever its start value.
        let message = refusal(&open, &["cpg.adapt.gain".to_owned()]);
        assert!(message.contains("cpg.adapt.gain"), "{message}");
        // Wired by name (the default), the loop closes.
        let wired = walking(|d| {
            d.fmu.get_mut("controller").expect("controller").parameters.insert("cpg.reset.gain".into(), toml::Value::Float(0.5));
        });
        assert!(WalkingEvaluator::new(&wired, monolithic::walking_slaves(), &[]).is_ok());
    }

    #[test]
    fn a_push_held_as_a_constant_is_refused() {
        let message = refusal(
            &walking(|d| {
                d.fmu.get_mut("body").expect("body").parameters.insert("push.x".into(), toml::Value::Float(50.0));
            }),
            &[],
        );
        assert!(message.contains("body.push.x = 50 N: the push is an input over time"), "{message}");
    }
}
