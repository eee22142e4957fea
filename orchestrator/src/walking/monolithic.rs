//! The in-process ("monolithic") path: the `fmu-body` and `fmu-controller` cores called
//! directly, wrapped as [`Slave`]s under the FMUs' variable names (SPEC 7).
//!
//! The same [`crate::master::Master`], the same exchange plan, stop rules and scoring run
//! over these as over the FMUs, so the only difference between the two paths is the FMI
//! layer (C calls, state checks, value-reference dispatch inside the FMU). The benchmark
//! compares them to measure that overhead; the optimiser may use this path directly.
//!
//! Only the variables the master, the scenarios and the optimiser use are exposed (a subset
//! of the FMUs' interfaces). "Value references" are indices into the adapter's own table.

use fmu_body::subject::{Explicit, Subject};
use fmu_body::{dof, Body, BodyModel, BodyParams, OutputGroup, Outputs, NJ, NQ};
use fmu_controller::params::{self as controller_params, ControllerParams, Joint};
use fmu_controller::{Controller, ControllerConfig, JOINT_COUNT};

use crate::error::SlaveError;
use crate::fmu::description::{Causality, Dependencies, ModelInterface, VarType, Variability, VariableInfo};
use crate::master::slave::{Slave, StartValue, Value};
use crate::walking::scoring::JOINTS;

fn variable(name: String, causality: Causality, var_type: VarType, start: Option<String>) -> VariableInfo {
    let variability = match (causality, var_type) {
        (Causality::Parameter, _) => Variability::Fixed,
        (_, VarType::Real) => Variability::Continuous,
        _ => Variability::Discrete,
    };
    VariableInfo {
        name,
        value_reference: 0,
        causality,
        variability,
        var_type,
        start,
        description: None,
        min: None,
        max: None,
        output_dependencies: (causality == Causality::Output).then(|| Dependencies::Inputs(Vec::new())),
    }
}

/// A variable of the in-process body.
#[derive(Debug, Clone, Copy, PartialEq)]
enum BodyVar {
    Angle(usize),
    Velocity(usize),
    PassiveTorque(usize),
    PelvisX,
    PelvisY,
    PelvisVx,
    PelvisVy,
    BackAngle,
    ComX,
    ComY,
    /// The last step's mean ground force, (leg, axis); `GrfInstant` the one at the state.
    Grf(usize, usize),
    GrfInstant(usize, usize),
    ComVx,
    ComVy,
    MassTotal,
    Heel(usize, usize),
    Toe(usize, usize),
    KineticEnergy,
    PotentialEnergy,
    Torque(usize),
    /// External force at the trunk's centre of mass, axis 0 x (forward), 1 y (up) (N).
    Push(usize),
    /// Contact flag of heel_l, toe_l, heel_r, toe_r (1 touching, else 0).
    Contact(usize),
    /// Ground geometry parameter, [`GROUND_NAMES`] order.
    Ground(usize),
    /// `subject.height` (0) or `subject.mass` (1).
    Subject(usize),
    /// Exoskeleton parameter `exo.<part>.<field>`, (part, field) in [`fmu_body::exo::PARTS`] and
    /// [`fmu_body::exo::FIELDS`] order.
    Exo(usize, usize),
    /// Initial coordinate `q0[i]` (parameter).
    Q0(usize),
    /// Initial velocity `qd0[i]` (parameter).
    Qd0(usize),
    GroundHeight,
    Gravity,
    SolverStep,
    /// `trunk.mass` (kg): a payload adds to it.
    TrunkMass,
    TrunkFixed,
    StopsEnabled,
}

impl BodyVar {
    /// The derived-output group this variable needs computed (None: read from the state or
    /// the parameters directly).
    fn group(self) -> Option<OutputGroup> {
        match self {
            BodyVar::PassiveTorque(_)
            | BodyVar::ComX
            | BodyVar::ComY
            | BodyVar::Grf(..)
            | BodyVar::GrfInstant(..)
            | BodyVar::ComVx
            | BodyVar::ComVy
            | BodyVar::Heel(..)
            | BodyVar::Toe(..)
            | BodyVar::Contact(_) => Some(OutputGroup::Motion),
            BodyVar::KineticEnergy | BodyVar::PotentialEnergy => Some(OutputGroup::Energy),
            _ => None,
        }
    }
}

/// Which parts of [`BodyCore`]'s cached outputs belong to the present state: as the FMU
/// wrapper does, a get computes only the groups it reads (the master reads joint states,
/// `com.y` and `pelvis.x` every step, never the energies).
#[derive(Debug, Clone, Copy, Default)]
struct OutputsFresh {
    state: bool,
    motion: bool,
    energy: bool,
}

/// The body's ground geometry parameters (`ground.<name>`), as the FMU names them.
const GROUND_NAMES: [&str; 7] = ["slope", "slope_x", "step_x", "step_height", "patch_x0", "patch_x1", "patch_friction"];

/// Ground geometry parameter `i` of [`GROUND_NAMES`].
fn ground_field(params: &mut BodyParams, i: usize) -> Option<&mut f64> {
    let g = &mut params.ground;
    Some(match i {
        0 => &mut g.slope,
        1 => &mut g.slope_x,
        2 => &mut g.step_x,
        3 => &mut g.step_height,
        4 => &mut g.patch_x0,
        5 => &mut g.patch_x1,
        6 => &mut g.patch_friction,
        _ => return None,
    })
}

/// Index of `trunk.mass` in [`fmu_body::subject::DERIVED_NAMES`]: the one derived value the in-process body sets.
const TRUNK_MASS: usize = 0;

/// First value reference of the in-process body's torque inputs (six, [`JOINTS`] order).
const BODY_TORQUES: usize = 0;
/// First value reference of its joint angles (six), followed by the six joint velocities.
const BODY_ANGLES: usize = NJ;

/// The body core as a slave. Defaults: [`fmu_body::scenario::swing`], as the FMU's.
pub struct BodyCore {
    name: String,
    interface: ModelInterface,
    table: Vec<BodyVar>,
    default_params: BodyParams,
    default_q0: [f64; NQ],
    default_qd0: [f64; NQ],
    params: BodyParams,
    q0: [f64; NQ],
    qd0: [f64; NQ],
    torque: [f64; NJ],
    push: [f64; 2],
    /// `subject.height`, `subject.mass`: the body's segments and passive moments, as in the
    /// FMU, except the values set explicitly (here only `trunk.mass`, [`TRUNK_MASS`]).
    subject: Subject,
    explicit: Explicit,
    body: Option<Body>,
    outputs: Outputs,
    fresh: OutputsFresh,
}

impl BodyCore {
    pub fn new(instance_name: &str) -> Self {
        let scenario = fmu_body::scenario::swing();
        let mut table = Vec::new();
        let mut variables = Vec::new();
        let mut add = |name: String, var: BodyVar, causality: Causality, var_type: VarType| {
            table.push(var);
            variables.push(variable(name, causality, var_type, None));
        };
        use Causality::{Input, Output, Parameter};
        // In the order of the body FMU's table (all torques, all angles, all velocities, all
        // passive torques), so that both paths exchange the same requests: one run of six
        // torques, one of twelve joint states ([`BODY_TORQUES`], [`BODY_ANGLES`]).
        for (j, joint) in JOINTS.iter().enumerate() {
            add(format!("{joint}.torque"), BodyVar::Torque(j), Input, VarType::Real);
        }
        for (j, joint) in JOINTS.iter().enumerate() {
            add(format!("{joint}.angle"), BodyVar::Angle(j), Output, VarType::Real);
        }
        for (j, joint) in JOINTS.iter().enumerate() {
            add(format!("{joint}.velocity"), BodyVar::Velocity(j), Output, VarType::Real);
        }
        for (j, joint) in JOINTS.iter().enumerate() {
            add(format!("{joint}.passive_torque"), BodyVar::PassiveTorque(j), Output, VarType::Real);
        }
        add("pelvis.x".into(), BodyVar::PelvisX, Output, VarType::Real);
        add("pelvis.y".into(), BodyVar::PelvisY, Output, VarType::Real);
        add("pelvis.vx".into(), BodyVar::PelvisVx, Output, VarType::Real);
        add("pelvis.vy".into(), BodyVar::PelvisVy, Output, VarType::Real);
        add("back.angle".into(), BodyVar::BackAngle, Output, VarType::Real);
        add("com.x".into(), BodyVar::ComX, Output, VarType::Real);
        add("com.y".into(), BodyVar::ComY, Output, VarType::Real);
        for (leg, side) in ["l", "r"].iter().enumerate() {
            for (axis, a) in ["x", "y"].iter().enumerate() {
                add(format!("grf_{side}.{a}"), BodyVar::Grf(leg, axis), Output, VarType::Real);
                add(format!("grf_{side}.{a}_instant"), BodyVar::GrfInstant(leg, axis), Output, VarType::Real);
                add(format!("heel_{side}.{a}"), BodyVar::Heel(leg, axis), Output, VarType::Real);
                add(format!("toe_{side}.{a}"), BodyVar::Toe(leg, axis), Output, VarType::Real);
            }
        }
        add("com.vx".into(), BodyVar::ComVx, Output, VarType::Real);
        add("com.vy".into(), BodyVar::ComVy, Output, VarType::Real);
        add("mass.total".into(), BodyVar::MassTotal, Output, VarType::Real);
        add("energy.kinetic".into(), BodyVar::KineticEnergy, Output, VarType::Real);
        add("energy.potential".into(), BodyVar::PotentialEnergy, Output, VarType::Real);
        for (j, joint) in JOINTS.iter().enumerate() {
            add(format!("{joint}.angle0"), BodyVar::Q0(dof::HIP_L + j), Parameter, VarType::Real);
            add(format!("{joint}.velocity0"), BodyVar::Qd0(dof::HIP_L + j), Parameter, VarType::Real);
        }
        add("pelvis.x0".into(), BodyVar::Q0(dof::PELVIS_X), Parameter, VarType::Real);
        add("pelvis.y0".into(), BodyVar::Q0(dof::PELVIS_Y), Parameter, VarType::Real);
        add("back.angle0".into(), BodyVar::Q0(dof::BACK), Parameter, VarType::Real);
        add("ground.height".into(), BodyVar::GroundHeight, Parameter, VarType::Real);
        add("gravity".into(), BodyVar::Gravity, Parameter, VarType::Real);
        add("solver.step".into(), BodyVar::SolverStep, Parameter, VarType::Real);
        add("trunk.mass".into(), BodyVar::TrunkMass, Parameter, VarType::Real);
        // Reals before the Booleans: a Real's value reference is its table index.
        add("push.x".into(), BodyVar::Push(0), Input, VarType::Real);
        add("push.y".into(), BodyVar::Push(1), Input, VarType::Real);
        for (i, point) in ["heel_l", "toe_l", "heel_r", "toe_r"].iter().enumerate() {
            add(format!("{point}.contact"), BodyVar::Contact(i), Output, VarType::Real);
        }
        for (i, name) in GROUND_NAMES.iter().enumerate() {
            add(format!("ground.{name}"), BodyVar::Ground(i), Parameter, VarType::Real);
        }
        add("subject.height".into(), BodyVar::Subject(0), Parameter, VarType::Real);
        add("subject.mass".into(), BodyVar::Subject(1), Parameter, VarType::Real);
        for (part, part_name) in fmu_body::exo::PARTS.iter().enumerate() {
            for (field, field_name) in fmu_body::exo::FIELDS.iter().enumerate() {
                add(format!("exo.{part_name}.{field_name}"), BodyVar::Exo(part, field), Parameter, VarType::Real);
            }
        }
        add("trunk_fixed".into(), BodyVar::TrunkFixed, Parameter, VarType::Boolean);
        add("stops.enabled".into(), BodyVar::StopsEnabled, Parameter, VarType::Boolean);
        number_by_type(&mut variables);
        let interface = ModelInterface::from_variables("fmu-body (in process)", "body", variables)
            .unwrap_or_else(|e| unreachable!("the body table has unique names: {e}"));
        BodyCore {
            name: instance_name.to_owned(),
            interface,
            table,
            default_params: scenario.params,
            default_q0: scenario.q0,
            default_qd0: scenario.qd0,
            params: scenario.params,
            q0: scenario.q0,
            qd0: scenario.qd0,
            torque: [0.0; NJ],
            push: [0.0; 2],
            subject: Subject::default(),
            explicit: Explicit::default(),
            body: None,
            outputs: Outputs::default(),
            fresh: OutputsFresh::default(),
        }
    }

    fn error(&self, call: &'static str, status: impl std::fmt::Display) -> SlaveError {
        SlaveError {
            instance: self.name.clone(),
            call,
            status: status.to_string(),
        }
    }

    /// The running body (after [`Slave::initialize`]).
    pub fn body(&self) -> Option<&Body> {
        self.body.as_ref()
    }
}

/// Value references per FMI type, 0-based in table order (as `fmi-export` numbers them).
fn number_by_type(variables: &mut [VariableInfo]) {
    let mut counters = [0u32; 5];
    for v in variables {
        let slot = v.var_type as usize;
        v.value_reference = counters[slot];
        counters[slot] += 1;
    }
}

/// Maps (value reference, type) to a table index.
fn table_index(interface: &ModelInterface, var_type: VarType, value_reference: u32) -> Option<usize> {
    interface
        .variables
        .iter()
        .position(|v| v.var_type == var_type && v.value_reference == value_reference)
}

impl Slave for BodyCore {
    fn instance_name(&self) -> &str {
        &self.name
    }

    fn interface(&self) -> &ModelInterface {
        &self.interface
    }

    fn reset(&mut self) -> Result<(), SlaveError> {
        self.params = self.default_params;
        self.q0 = self.default_q0;
        self.qd0 = self.default_qd0;
        self.torque = [0.0; NJ];
        self.push = [0.0; 2];
        self.subject = Subject::default();
        self.explicit = Explicit::default();
        self.body = None;
        self.fresh = OutputsFresh::default();
        Ok(())
    }

    fn set_start_values(&mut self, values: &[StartValue]) -> Result<(), SlaveError> {
        for start in values {
            let index = table_index(&self.interface, start.value.var_type(), start.value_reference)
                .ok_or_else(|| self.error("set", format!("no {} variable with value reference {}", start.value.var_type(), start.value_reference)))?;
            match (self.table[index], start.value) {
                (BodyVar::Q0(i), Value::Real(v)) => self.q0[i] = v,
                (BodyVar::Qd0(i), Value::Real(v)) => self.qd0[i] = v,
                (BodyVar::GroundHeight, Value::Real(v)) => self.params.ground_height = v,
                (BodyVar::Gravity, Value::Real(v)) => self.params.gravity = v,
                (BodyVar::SolverStep, Value::Real(v)) => self.params.solver.step = v,
                (BodyVar::TrunkMass, Value::Real(v)) => {
                    self.params.segments.trunk.mass = v;
                    self.explicit.mark(TRUNK_MASS);
                }
                // As the FMU: every derived value not set explicitly follows the subject, so
                // the order of the start values does not matter. Checked at initialisation.
                (BodyVar::Subject(i), Value::Real(v)) => {
                    if i == 0 {
                        self.subject.height = v;
                    } else {
                        self.subject.mass = v;
                    }
                    let p = &mut self.params;
                    self.explicit.apply(&self.subject, &mut p.segments, &mut p.passive);
                }
                (BodyVar::Torque(j), Value::Real(v)) => self.torque[j] = v,
                (BodyVar::Push(axis), Value::Real(v)) if v.is_finite() => self.push[axis] = v,
                // Checked by `BodyModel::new` at initialisation, as in the FMU.
                (BodyVar::Ground(i), Value::Real(v)) => match ground_field(&mut self.params, i) {
                    Some(field) => *field = v,
                    None => return Err(self.error("set", format!("no ground parameter {i}"))),
                },
                (BodyVar::Exo(part, field), Value::Real(v)) => match self.params.exo.value_mut(part, field) {
                    Some(slot) => *slot = v,
                    None => return Err(self.error("set", format!("no exoskeleton parameter ({part}, {field})"))),
                },
                (BodyVar::TrunkFixed, Value::Boolean(b)) => self.params.trunk_fixed = b,
                (BodyVar::StopsEnabled, Value::Boolean(b)) => self.params.stops.enabled = b,
                (var, value) => return Err(self.error("set", format!("{var:?} cannot be set to {value:?}"))),
            }
        }
        Ok(())
    }

    fn initialize(&mut self, start_time: f64) -> Result<(), SlaveError> {
        self.subject.validate().map_err(|e| self.error("initialize", e))?;
        let model = BodyModel::new(self.params).map_err(|e| self.error("initialize", e))?;
        let mut body = Body::new(model, start_time, self.q0, self.qd0);
        body.torque = self.torque;
        body.push = self.push;
        self.body = Some(body);
        self.fresh = OutputsFresh::default();
        Ok(())
    }

    fn get_real(&mut self, value_references: &[u32], values: &mut [f64]) -> Result<(), SlaveError> {
        let Some(body) = self.body.as_mut() else {
            return Err(self.error("get", "not initialised"));
        };
        if !self.fresh.state {
            body.state_outputs(&mut self.outputs);
            self.fresh.state = true;
        }
        for (&vr, out) in value_references.iter().zip(values.iter_mut()) {
            // The joint states, which the master reads every step, straight from the state
            // outputs; any other variable through the table.
            let state = (vr as usize).wrapping_sub(BODY_ANGLES);
            if state < NJ {
                *out = self.outputs.angle[state];
                continue;
            }
            if let Some(&velocity) = self.outputs.velocity.get(state.wrapping_sub(NJ)) {
                *out = velocity;
                continue;
            }
            // Real value references are the first entries of the table (Booleans come last).
            let Some(&var) = self.table.get(vr as usize) else {
                return Err(SlaveError {
                    instance: self.name.clone(),
                    call: "get",
                    status: format!("no Real variable with value reference {vr}"),
                });
            };
            if let Some(group) = var.group() {
                let fresh = match group {
                    OutputGroup::Motion => &mut self.fresh.motion,
                    OutputGroup::Energy => &mut self.fresh.energy,
                };
                if !*fresh {
                    body.derived_outputs(group, &mut self.outputs);
                    *fresh = true;
                }
            }
            let o = &self.outputs;
            *out = match var {
                BodyVar::Angle(j) => o.angle[j],
                BodyVar::Velocity(j) => o.velocity[j],
                BodyVar::PassiveTorque(j) => o.passive_torque[j],
                BodyVar::PelvisX => o.pelvis[0],
                BodyVar::PelvisY => o.pelvis[1],
                BodyVar::PelvisVx => o.pelvis_velocity[0],
                BodyVar::PelvisVy => o.pelvis_velocity[1],
                BodyVar::BackAngle => o.back_angle,
                BodyVar::ComX => o.com[0],
                BodyVar::ComY => o.com[1],
                BodyVar::Grf(leg, axis) => o.grf[leg][axis],
                BodyVar::GrfInstant(leg, axis) => o.grf_instant[leg][axis],
                BodyVar::ComVx => o.com_velocity[0],
                BodyVar::ComVy => o.com_velocity[1],
                BodyVar::MassTotal => body.model().total_mass,
                BodyVar::Heel(leg, axis) => o.heel[leg][axis],
                BodyVar::Toe(leg, axis) => o.toe[leg][axis],
                BodyVar::KineticEnergy => o.kinetic_energy,
                BodyVar::PotentialEnergy => o.potential_energy,
                BodyVar::Torque(j) => body.torque[j],
                BodyVar::Push(axis) => body.push[axis],
                BodyVar::Contact(i) => o.contact[i],
                BodyVar::Ground(i) => {
                    let mut params = body.model().params;
                    ground_field(&mut params, i).map_or(f64::NAN, |v| *v)
                }
                BodyVar::Exo(part, field) => {
                    let mut params = body.model().params;
                    params.exo.value_mut(part, field).map_or(f64::NAN, |v| *v)
                }
                BodyVar::Q0(i) => self.q0[i],
                BodyVar::Qd0(i) => self.qd0[i],
                BodyVar::GroundHeight => body.model().params.ground_height,
                BodyVar::Gravity => body.model().params.gravity,
                BodyVar::SolverStep => body.model().params.solver.step,
                BodyVar::TrunkMass => body.model().params.segments.trunk.mass,
                BodyVar::Subject(0) => self.subject.height,
                BodyVar::Subject(_) => self.subject.mass,
                BodyVar::TrunkFixed | BodyVar::StopsEnabled => f64::NAN,
            };
        }
        Ok(())
    }

    fn set_real(&mut self, value_references: &[u32], values: &[f64]) -> Result<(), SlaveError> {
        let Some(body) = self.body.as_mut() else {
            return Err(self.error("set", "not initialised"));
        };
        for (&vr, &value) in value_references.iter().zip(values) {
            // The torques are the body's Real inputs, and the push.
            if let Some(torque) = body.torque.get_mut((vr as usize).wrapping_sub(BODY_TORQUES)) {
                *torque = value;
                continue;
            }
            match self.table.get(vr as usize) {
                // As the FMU, which refuses a non-finite value and takes none.
                Some(BodyVar::Push(_)) if !value.is_finite() => {
                    return Err(SlaveError {
                        instance: self.name.clone(),
                        call: "set",
                        status: format!("push value {value} is not finite; no value was taken"),
                    })
                }
                Some(&BodyVar::Push(axis)) => body.push[axis] = value,
                _ => {
                    return Err(SlaveError {
                        instance: self.name.clone(),
                        call: "set",
                        status: format!("Real value reference {vr} is not an input"),
                    })
                }
            }
        }
        Ok(())
    }

    fn do_step(&mut self, _time: f64, step: f64) -> Result<(), SlaveError> {
        let Some(body) = self.body.as_mut() else {
            return Err(self.error("do_step", "not initialised"));
        };
        self.fresh = OutputsFresh::default();
        body.step(step).map_err(|e| SlaveError {
            instance: self.name.clone(),
            call: "do_step",
            status: e.to_string(),
        })
    }

    fn terminate(&mut self) -> Result<(), SlaveError> {
        Ok(())
    }
}

/// A variable of the in-process controller.
#[derive(Debug, Clone, Copy, PartialEq)]
enum ControllerVar {
    Angle(usize),
    Velocity(usize),
    Torque(usize),
    Phase(usize),
    ThetaRef(usize),
    Stiffness(usize),
    Damping(usize),
    /// One of the 72 knot coordinates (flat index).
    Knot(usize),
    Frequency,
    Coupling,
    Convergence,
    PhaseL0,
    PhaseR0,
    ThetaRef0(usize),
    Stiffness0(usize),
    Damping0(usize),
    /// The closed loop's vertical foot loads (N, inputs), leg 0 left, 1 right.
    Grf(usize),
    ResetGain,
    ResetPhase,
    AdaptGain,
    AdaptPhase,
    FrequencyMin,
    FrequencyMax,
    LoadThreshold,
    FrequencyNow,
    HeelStrikes,
}

/// Value references of the in-process controller's first variables (its table order): the
/// joint angles (six), the joint velocities (six), then the torques (six).
const CONTROLLER_ANGLES: usize = 0;
const CONTROLLER_VELOCITIES: usize = JOINT_COUNT;
const CONTROLLER_TORQUES: usize = 2 * JOINT_COUNT;

/// The controller core as a slave. Defaults: [`ControllerConfig::default`], as the FMU's.
pub struct ControllerCore {
    name: String,
    interface: ModelInterface,
    table: Vec<ControllerVar>,
    config: ControllerConfig,
    controller: Option<Controller>,
    angles: [f64; JOINT_COUNT],
    velocities: [f64; JOINT_COUNT],
    /// `grf_l.y`, `grf_r.y` (N): held over the step, read by the closed-loop CPG only.
    loads: [f64; 2],
    torques: [f64; JOINT_COUNT],
    torques_current: bool,
}

impl ControllerCore {
    pub fn new(instance_name: &str) -> Self {
        let mut table = Vec::new();
        let mut variables = Vec::new();
        let mut add = |name: String, var: ControllerVar, causality: Causality| {
            table.push(var);
            variables.push(variable(name, causality, VarType::Real, None));
        };
        use Causality::{Input, Output, Parameter};
        // In the order of the controller FMU's table: all angles, all velocities, all torques,
        // then the set-points per joint.
        for (j, joint) in JOINTS.iter().enumerate() {
            add(format!("{joint}.angle"), ControllerVar::Angle(j), Input);
        }
        for (j, joint) in JOINTS.iter().enumerate() {
            add(format!("{joint}.velocity"), ControllerVar::Velocity(j), Input);
        }
        for (j, joint) in JOINTS.iter().enumerate() {
            add(format!("{joint}.torque"), ControllerVar::Torque(j), Output);
        }
        for (j, joint) in JOINTS.iter().enumerate() {
            add(format!("{joint}.theta_ref"), ControllerVar::ThetaRef(j), Output);
            add(format!("{joint}.stiffness"), ControllerVar::Stiffness(j), Output);
            add(format!("{joint}.damping"), ControllerVar::Damping(j), Output);
        }
        add("phase_l".into(), ControllerVar::Phase(0), Output);
        add("phase_r".into(), ControllerVar::Phase(1), Output);
        for (i, name) in controller_params::names().iter().enumerate() {
            add(name.clone(), ControllerVar::Knot(i), Parameter);
        }
        add("cpg.frequency".into(), ControllerVar::Frequency, Parameter);
        add("cpg.coupling".into(), ControllerVar::Coupling, Parameter);
        add("cpg.convergence".into(), ControllerVar::Convergence, Parameter);
        add("cpg.phase_l0".into(), ControllerVar::PhaseL0, Parameter);
        add("cpg.phase_r0".into(), ControllerVar::PhaseR0, Parameter);
        for joint in Joint::ALL {
            let j = joint.index();
            add(format!("{}.theta_ref0", joint.name()), ControllerVar::ThetaRef0(j), Parameter);
            add(format!("{}.stiffness0", joint.name()), ControllerVar::Stiffness0(j), Parameter);
            add(format!("{}.damping0", joint.name()), ControllerVar::Damping0(j), Parameter);
        }
        // The closed-loop CPG's variables, last as in the FMU (no earlier reference moves).
        add("grf_l.y".into(), ControllerVar::Grf(0), Input);
        add("grf_r.y".into(), ControllerVar::Grf(1), Input);
        add("cpg.reset.gain".into(), ControllerVar::ResetGain, Parameter);
        add("cpg.reset.phase".into(), ControllerVar::ResetPhase, Parameter);
        add("cpg.adapt.gain".into(), ControllerVar::AdaptGain, Parameter);
        add("cpg.adapt.phase".into(), ControllerVar::AdaptPhase, Parameter);
        add("cpg.adapt.frequency_min".into(), ControllerVar::FrequencyMin, Parameter);
        add("cpg.adapt.frequency_max".into(), ControllerVar::FrequencyMax, Parameter);
        add("cpg.load_threshold".into(), ControllerVar::LoadThreshold, Parameter);
        add("cpg.frequency_now".into(), ControllerVar::FrequencyNow, Output);
        add("cpg.heel_strikes".into(), ControllerVar::HeelStrikes, Output);
        number_by_type(&mut variables);
        // Each torque depends directly on its own joint's angle and velocity (variables j, 6 + j).
        for v in variables.iter_mut() {
            if let Some(j) = JOINTS.iter().position(|joint| v.name == format!("{joint}.torque")) {
                v.output_dependencies = Some(Dependencies::Inputs(vec![j, JOINT_COUNT + j]));
            }
        }
        let interface = ModelInterface::from_variables("fmu-controller (in process)", "controller", variables)
            .unwrap_or_else(|e| unreachable!("the controller table has unique names: {e}"));
        ControllerCore {
            name: instance_name.to_owned(),
            interface,
            table,
            config: ControllerConfig::default(),
            controller: None,
            angles: [0.0; JOINT_COUNT],
            velocities: [0.0; JOINT_COUNT],
            loads: [0.0; 2],
            torques: [0.0; JOINT_COUNT],
            torques_current: false,
        }
    }

    fn error(&self, call: &'static str, status: impl std::fmt::Display) -> SlaveError {
        SlaveError {
            instance: self.name.clone(),
            call,
            status: status.to_string(),
        }
    }
}

impl Slave for ControllerCore {
    fn instance_name(&self) -> &str {
        &self.name
    }

    fn interface(&self) -> &ModelInterface {
        &self.interface
    }

    fn reset(&mut self) -> Result<(), SlaveError> {
        self.config = ControllerConfig::default();
        self.controller = None;
        self.angles = [0.0; JOINT_COUNT];
        self.velocities = [0.0; JOINT_COUNT];
        self.loads = [0.0; 2];
        self.torques_current = false;
        Ok(())
    }

    fn set_start_values(&mut self, values: &[StartValue]) -> Result<(), SlaveError> {
        for start in values {
            let Value::Real(v) = start.value else {
                return Err(self.error("set", format!("{:?}: the controller has only Real variables", start.value)));
            };
            let Some(&var) = self.table.get(start.value_reference as usize) else {
                return Err(self.error("set", format!("no Real variable with value reference {}", start.value_reference)));
            };
            let c = &mut self.config;
            match var {
                ControllerVar::Knot(i) => *c.params.value_mut(i) = v,
                ControllerVar::Frequency => c.cpg.frequency_hz = v,
                ControllerVar::Coupling => c.cpg.coupling = v,
                ControllerVar::Convergence => c.cpg.convergence = v,
                ControllerVar::PhaseL0 => c.cpg.phase_l0 = v,
                ControllerVar::PhaseR0 => c.cpg.phase_r0 = v,
                ControllerVar::ThetaRef0(j) => c.standing.theta_ref[j] = v,
                ControllerVar::Stiffness0(j) => c.standing.stiffness[j] = v,
                ControllerVar::Damping0(j) => c.standing.damping[j] = v,
                ControllerVar::ResetGain => c.feedback.reset_gain = v,
                ControllerVar::ResetPhase => c.feedback.reset_phase = v,
                ControllerVar::AdaptGain => c.feedback.adapt_gain = v,
                ControllerVar::AdaptPhase => c.feedback.adapt_phase = v,
                ControllerVar::FrequencyMin => c.feedback.frequency_min_hz = v,
                ControllerVar::FrequencyMax => c.feedback.frequency_max_hz = v,
                ControllerVar::LoadThreshold => c.feedback.load_threshold = v,
                ControllerVar::Grf(leg) => self.loads[leg] = v,
                ControllerVar::Angle(j) => self.angles[j] = v,
                ControllerVar::Velocity(j) => self.velocities[j] = v,
                other => return Err(self.error("set", format!("{other:?} is an output"))),
            }
        }
        Ok(())
    }

    fn initialize(&mut self, _start_time: f64) -> Result<(), SlaveError> {
        let controller = Controller::new(&self.config).map_err(|e| self.error("initialize", e))?;
        self.controller = Some(controller);
        self.torques_current = false;
        Ok(())
    }

    fn get_real(&mut self, value_references: &[u32], values: &mut [f64]) -> Result<(), SlaveError> {
        let Some(controller) = self.controller.as_ref() else {
            return Err(self.error("get", "not initialised"));
        };
        if !self.torques_current {
            self.torques = controller.torques(&self.angles, &self.velocities);
            self.torques_current = true;
        }
        let mut references = None;
        for (&vr, out) in value_references.iter().zip(values.iter_mut()) {
            // The torques, which the master reads every step, at once; any other variable
            // through the table.
            if let Some(&torque) = self.torques.get((vr as usize).wrapping_sub(CONTROLLER_TORQUES)) {
                *out = torque;
                continue;
            }
            let Some(&var) = self.table.get(vr as usize) else {
                return Err(SlaveError {
                    instance: self.name.clone(),
                    call: "get",
                    status: format!("no Real variable with value reference {vr}"),
                });
            };
            *out = match var {
                ControllerVar::Angle(j) => self.angles[j],
                ControllerVar::Velocity(j) => self.velocities[j],
                ControllerVar::Torque(j) => self.torques[j],
                ControllerVar::Phase(leg) => controller.phase(fmu_controller::cpg::Leg::ALL[leg]),
                ControllerVar::ThetaRef(j) | ControllerVar::Stiffness(j) | ControllerVar::Damping(j) => {
                    let r = references.get_or_insert_with(|| controller.references())[j];
                    match var {
                        ControllerVar::ThetaRef(_) => r.theta_ref,
                        ControllerVar::Stiffness(_) => r.stiffness,
                        _ => r.damping,
                    }
                }
                ControllerVar::Knot(i) => self.config.params.as_flat()[i],
                ControllerVar::Frequency => self.config.cpg.frequency_hz,
                ControllerVar::Coupling => self.config.cpg.coupling,
                ControllerVar::Convergence => self.config.cpg.convergence,
                ControllerVar::PhaseL0 => self.config.cpg.phase_l0,
                ControllerVar::PhaseR0 => self.config.cpg.phase_r0,
                ControllerVar::ThetaRef0(j) => self.config.standing.theta_ref[j],
                ControllerVar::Stiffness0(j) => self.config.standing.stiffness[j],
                ControllerVar::Damping0(j) => self.config.standing.damping[j],
                ControllerVar::Grf(leg) => self.loads[leg],
                ControllerVar::ResetGain => self.config.feedback.reset_gain,
                ControllerVar::ResetPhase => self.config.feedback.reset_phase,
                ControllerVar::AdaptGain => self.config.feedback.adapt_gain,
                ControllerVar::AdaptPhase => self.config.feedback.adapt_phase,
                ControllerVar::FrequencyMin => self.config.feedback.frequency_min_hz,
                ControllerVar::FrequencyMax => self.config.feedback.frequency_max_hz,
                ControllerVar::LoadThreshold => self.config.feedback.load_threshold,
                ControllerVar::FrequencyNow => controller.frequency_now(),
                ControllerVar::HeelStrikes => controller.heel_strikes() as f64,
            };
        }
        Ok(())
    }

    fn set_real(&mut self, value_references: &[u32], values: &[f64]) -> Result<(), SlaveError> {
        for (&vr, &value) in value_references.iter().zip(values) {
            // The controller's inputs: the joint angles and velocities, and the foot loads.
            let angle = (vr as usize).wrapping_sub(CONTROLLER_ANGLES);
            let velocity = (vr as usize).wrapping_sub(CONTROLLER_VELOCITIES);
            if let Some(slot) = self.angles.get_mut(angle) {
                *slot = value;
            } else if let Some(slot) = self.velocities.get_mut(velocity) {
                *slot = value;
            } else if let Some(&ControllerVar::Grf(leg)) = self.table.get(vr as usize) {
                self.loads[leg] = value;
            } else {
                return Err(SlaveError {
                    instance: self.name.clone(),
                    call: "set",
                    status: format!("Real value reference {vr} is not an input"),
                });
            }
        }
        self.torques_current = false;
        Ok(())
    }

    fn do_step(&mut self, _time: f64, step: f64) -> Result<(), SlaveError> {
        let Some(controller) = self.controller.as_mut() else {
            return Err(self.error("do_step", "not initialised"));
        };
        let stepped = controller.step_with_loads(step, self.loads);
        self.torques_current = false;
        stepped.map_err(|e| self.error("do_step", e))
    }

    fn terminate(&mut self) -> Result<(), SlaveError> {
        Ok(())
    }
}

/// Names and bounds of the 72 optimised controller parameters, in flat order.
pub fn controller_parameter_names() -> &'static [String] {
    controller_params::names()
}

/// `(min, max)` of each optimised parameter, flat order.
pub fn controller_parameter_bounds() -> Vec<(f64, f64)> {
    controller_params::bounds().to_vec()
}

/// The default (Winter-derived) controller parameters, flat order.
pub fn default_controller_parameters() -> Vec<f64> {
    ControllerParams::default().as_flat().to_vec()
}

/// The in-process body and controller as slaves, in the order of a system whose instances
/// are named `body` and `controller` (sorted by name).
pub fn walking_slaves() -> Vec<Box<dyn Slave>> {
    vec![Box::new(BodyCore::new("body")), Box::new(ControllerCore::new("controller"))]
}

/// Their interfaces, for [`crate::system::resolve`].
pub fn walking_interfaces() -> Vec<ModelInterface> {
    vec![
        BodyCore::new("body").interface().clone(),
        ControllerCore::new("controller").interface().clone(),
    ]
}

#[cfg(test)]
mod tests {
    use super::*;

    /// `subject.height`/`subject.mass` in process, as in the FMU: the segments of that subject
    /// (total mass, read back), an explicit `trunk.mass` kept in either order of the start
    /// values, the default subject the default body bit for bit, and a subject outside the
    /// range refused at initialisation naming the value.
    #[test]
    fn a_subject_sets_the_in_process_body() {
        assert_eq!(fmu_body::subject::DERIVED_NAMES[TRUNK_MASS], "trunk.mass");
        let start = |body: &BodyCore, name: &str, v: f64| StartValue {
            value_reference: body.interface.variables.iter().find(|x| x.name == name).expect(name).value_reference,
            value: Value::Real(v),
        };
        let mass_total = |body: &mut BodyCore| {
            let vr = body.interface.variables.iter().find(|x| x.name == "mass.total").unwrap().value_reference;
            let mut v = [0.0];
            body.get_real(&[vr], &mut v).unwrap();
            v[0]
        };
        let mut body = BodyCore::new("body");
        let values = [start(&body, "subject.height", 2.0), start(&body, "subject.mass", 100.0)];
        body.set_start_values(&values).unwrap();
        body.initialize(0.0).unwrap();
        assert!((mass_total(&mut body) - 100.0).abs() < 1e-12);
        let expected = Subject::new(2.0, 100.0).unwrap().segments();
        assert_eq!(body.body().unwrap().model().params.segments, expected);
        // trunk.mass explicit, before and after the subject.
        for order in [["trunk.mass", "subject.height"], ["subject.height", "trunk.mass"]] {
            let mut body = BodyCore::new("body");
            let values: Vec<StartValue> =
                order.iter().map(|&n| start(&body, n, if n == "trunk.mass" { 60.0 } else { 2.0 })).collect();
            body.set_start_values(&values).unwrap();
            body.initialize(0.0).unwrap();
            let s = body.body().unwrap().model().params.segments;
            let derived = Subject::new(2.0, 75.0).unwrap().segments();
            assert_eq!((s.trunk.mass, s.thigh.length), (60.0, derived.thigh.length), "{order:?}");
        }
        let mut plain = BodyCore::new("body");
        plain.initialize(0.0).unwrap();
        let mut explicit = BodyCore::new("body");
        let values = [start(&explicit, "subject.height", 1.8), start(&explicit, "subject.mass", 75.0)];
        explicit.set_start_values(&values).unwrap();
        explicit.initialize(0.0).unwrap();
        assert_eq!(plain.body().unwrap().model(), explicit.body().unwrap().model());
        let mut bad = BodyCore::new("body");
        let values = [start(&bad, "subject.mass", 200.0)];
        bad.set_start_values(&values).unwrap();
        let error = bad.initialize(0.0).unwrap_err().to_string();
        assert!(error.contains("subject.mass = 200: must be in [35, 150] kg"), "{error}");
    }
    use crate::walking::scoring::StopReason;
    use crate::system::{resolve, SystemDescription};
    use crate::walking::WalkingEvaluator;

    fn walking_evaluator(stop_time: f64) -> WalkingEvaluator {
        let mut description = SystemDescription::default_walking(std::path::Path::new("unused"));
        description.stop_time = stop_time;
        let system = resolve(&description, walking_interfaces()).expect("resolve against the cores");
        assert!(system.warnings.is_empty(), "{:?}", system.warnings);
        WalkingEvaluator::new(&system, walking_slaves(), controller_parameter_names()).expect("evaluator")
    }

    #[test]
    fn default_gait_runs_and_is_scored() {
        let mut evaluator = walking_evaluator(1.0);
        let outcome = evaluator.evaluate(&default_controller_parameters()).expect("run");
        eprintln!("{outcome:?}");
        assert!(outcome.metrics.time > 0.0);
        assert!(outcome.metrics.torque_active > 0.0);
        assert_eq!(outcome.fitness, evaluator.fitness.score(&outcome.metrics));
        // Re-running with the same parameters gives the same result (reset restores everything).
        let again = evaluator.evaluate(&default_controller_parameters()).expect("run again");
        assert_eq!(outcome, again);
        if outcome.stop == StopReason::Completed {
            assert!((outcome.metrics.time - 1.0).abs() < 1e-12);
        }
    }

    /// The foot loads reach the in-process controller by name: feedback gains set as
    /// parameters at zero run the default walk bit for bit, a reset gain changes it and the
    /// controller counts the heel strikes it saw.
    #[test]
    fn foot_loads_reach_the_closed_loop_controller() {
        let mut description = SystemDescription::default_walking(std::path::Path::new("unused"));
        description.stop_time = 2.0;
        let system = resolve(&description, walking_interfaces()).expect("resolve against the cores");
        let mut names = controller_parameter_names().to_vec();
        names.extend(["cpg.reset.gain", "cpg.adapt.gain"].map(String::from));
        let mut evaluator = WalkingEvaluator::new(&system, walking_slaves(), &names).expect("evaluator");
        let mut open = WalkingEvaluator::new(&system, walking_slaves(), controller_parameter_names()).expect("evaluator");
        let knots = default_controller_parameters();
        let with_gains = |gains: [f64; 2]| [knots.clone(), gains.to_vec()].concat();
        let open_loop = open.evaluate(&knots).expect("open loop");
        assert_eq!(evaluator.evaluate(&with_gains([0.0, 0.0])).expect("zero gains"), open_loop);
        let closed = evaluator.evaluate(&with_gains([1.0, 0.0])).expect("closed loop");
        assert_ne!(closed.metrics, open_loop.metrics);
        let controller = system.fmu_index("controller").expect("controller");
        let strikes = system.fmus[controller].interface.variables.iter().find(|v| v.name == "cpg.heel_strikes").expect("output");
        let mut count = [f64::NAN];
        evaluator.master_mut().slaves_mut()[controller].get_real(&[strikes.value_reference], &mut count).expect("get");
        assert!(count[0] >= 1.0, "{count:?}");
    }

    /// Passes an empty exchange to the probe inside, so that it reads every value itself.
    struct WithoutExchange(crate::walking::WalkingProbe);

    impl crate::master::Observer for WithoutExchange {
        fn observe(
            &mut self,
            time: f64,
            slaves: &mut [Box<dyn Slave>],
            _exchange: &crate::master::Exchange<'_>,
        ) -> Result<crate::master::Flow, SlaveError> {
            self.0.observe(time, slaves, &crate::master::Exchange::empty())
        }
    }

    /// The probe takes the 12 joint states, 6 torques, com.y, pelvis.x and the two vertical
    /// foot forces (the last four monitored by the master) from the exchange buffers; a probe that reads them from the
    /// slaves instead sees the same values, so the score is the same bit for bit.
    #[test]
    fn probe_takes_exchanged_values_and_scores_identically() {
        let mut evaluator = walking_evaluator(0.5);
        let params = default_controller_parameters();
        let mut direct = WithoutExchange(evaluator.probe().clone());
        direct.0.clear();
        let outcome = evaluator.run_with(&params, &mut direct).expect("run");
        assert_eq!(evaluator.probe().exchanged_count(), 22);
        assert_eq!(direct.0.exchanged_count(), 0);
        assert!(outcome.metrics.torque_active > 0.0 && outcome.metrics.time > 0.0);
        let step = evaluator.master_mut().step_size();
        assert_eq!(direct.0.metrics_with_forces(evaluator.fitness.grf_limit, step), outcome.metrics);
        assert_eq!(direct.0.stop_reason(), evaluator.probe().stop_reason());
        assert_eq!(direct.0.last_sample(), evaluator.probe().last_sample());
    }

    /// The get and set fast paths address these blocks by value reference without the table.
    #[test]
    fn fast_paths_name_the_table_blocks() {
        let body = BodyCore::new("body");
        let real_vr = |interface: &ModelInterface, name: &str| {
            interface.variables.iter().find(|v| v.name == name && v.var_type == VarType::Real).map(|v| v.value_reference as usize)
        };
        for (j, joint) in JOINTS.iter().enumerate() {
            assert_eq!(body.table[BODY_TORQUES + j], BodyVar::Torque(j));
            assert_eq!(body.table[BODY_ANGLES + j], BodyVar::Angle(j));
            assert_eq!(body.table[BODY_ANGLES + NJ + j], BodyVar::Velocity(j));
            assert_eq!(real_vr(&body.interface, &format!("{joint}.torque")), Some(BODY_TORQUES + j));
            assert_eq!(real_vr(&body.interface, &format!("{joint}.velocity")), Some(BODY_ANGLES + NJ + j));
        }
        let controller = ControllerCore::new("controller");
        for (j, joint) in JOINTS.iter().enumerate() {
            assert_eq!(controller.table[CONTROLLER_ANGLES + j], ControllerVar::Angle(j));
            assert_eq!(controller.table[CONTROLLER_VELOCITIES + j], ControllerVar::Velocity(j));
            assert_eq!(controller.table[CONTROLLER_TORQUES + j], ControllerVar::Torque(j));
            assert_eq!(real_vr(&controller.interface, &format!("{joint}.torque")), Some(CONTROLLER_TORQUES + j));
        }
    }

    /// A request outside the fast paths' blocks still goes through the table, and a set of
    /// anything but an input is refused.
    #[test]
    fn reads_outside_the_state_blocks_and_refused_sets() {
        let mut body = BodyCore::new("body");
        body.initialize(0.0).expect("initialise");
        let com_y = body.interface.variables.iter().find(|v| v.name == "com.y").expect("com.y").value_reference;
        let angle = (BODY_ANGLES) as u32;
        let mut values = [0.0; 3];
        body.get_real(&[com_y, angle, angle + NJ as u32], &mut values).expect("get");
        let state = body.body().expect("body").state;
        assert_eq!(values[1], state.q[dof::HIP_L]);
        assert_eq!(values[2], state.qd[dof::HIP_L]);
        assert!(values[0] > 0.5, "com.y {}", values[0]);
        assert!(body.set_real(&[angle], &[0.1]).is_err(), "an angle is not an input");
        assert!(body.set_real(&[BODY_TORQUES as u32 + 5], &[0.1]).is_ok());
        assert!(body.get_real(&[9999], &mut values[..1]).is_err());
        let mut controller = ControllerCore::new("controller");
        controller.initialize(0.0).expect("initialise");
        assert!(controller.set_real(&[CONTROLLER_TORQUES as u32], &[1.0]).is_err(), "a torque is not an input");
        assert!(controller.set_real(&[CONTROLLER_VELOCITIES as u32 + 5], &[1.0]).is_ok());
        assert!(controller.get_real(&[9999], &mut values[..1]).is_err());
    }

    /// The exoskeleton's masses as start values, as the FMU's parameters: they reach the
    /// model (its total mass, read back), and a bad one fails initialisation naming it.
    #[test]
    fn exoskeleton_parameters_reach_the_body() {
        let start = |body: &BodyCore, name: &str, v: f64| StartValue {
            value_reference: body.interface.variables.iter().find(|x| x.name == name).expect(name).value_reference,
            value: Value::Real(v),
        };
        let mut body = BodyCore::new("body");
        let values = [start(&body, "exo.pelvis.mass", 9.0), start(&body, "exo.thigh.mass", 2.5), start(&body, "exo.thigh.com_x", 0.06), start(&body, "exo.foot.inertia", 0.004)];
        body.set_start_values(&values).expect("set");
        body.initialize(0.0).expect("initialise");
        let mut read = [0.0; 3];
        let refs = [values[0].value_reference, values[2].value_reference, body.interface.variables.iter().find(|x| x.name == "mass.total").expect("mass.total").value_reference];
        body.get_real(&refs, &mut read).expect("get");
        assert_eq!(read[..2], [9.0, 0.06]);
        assert!((read[2] - (75.0 + 9.0 + 5.0)).abs() < 1e-12, "mass.total {}", read[2]);
        let mut bad = BodyCore::new("body");
        bad.set_start_values(&[start(&bad, "exo.shank.mass", -1.0)]).expect("set");
        let error = bad.initialize(0.0).expect_err("a negative mass").to_string();
        assert!(error.contains("exo.shank.mass = -1"), "{error}");
    }

    #[test]
    fn exchange_plan_reads_body_then_controller() {
        let description = SystemDescription::default_walking(std::path::Path::new("unused"));
        let system = resolve(&description, walking_interfaces()).expect("resolve");
        let transfers = crate::master::plan_exchange(&system).expect("plan");
        assert_eq!(transfers.len(), 2);
        let (body, controller) = (system.fmu_index("body").expect("body"), system.fmu_index("controller").expect("controller"));
        // The 12 joint states and the two vertical foot loads (`grf_<side>.y`, wired by name).
        assert_eq!((transfers[0].from, transfers[0].to, transfers[0].from_refs.len()), (body, controller, 14));
        assert_eq!((transfers[1].from, transfers[1].to, transfers[1].from_refs.len()), (controller, body, 6));
    }
}
