//! # body: the FMI 2.0 Co-Simulation FMU of the human wearing the exoskeleton
//!
//! A thin wrapper of the [`fmu_body`] core: [`BodyFmu`] holds the FMU-facing values (every
//! parameter of SPEC 7, the six torque inputs and the trunk push, the outputs) and a
//! [`fmu_body::Body`] once initialised; `fmi_export` turns it into the C API.
//!
//! * Start values are the passive swing of SPEC 5.1, so `fmpy simulate body.fmu` shows it.
//! * Outputs read straight from the state (joint angles and velocities, pelvis, back) are copied
//!   after every step; the derived ones need part of another pass of the dynamics, so they are
//!   computed when first read after a step and cached, per [`OutputGroup`]: centre of mass,
//!   heel and toe, ground forces and passive torques (kinematics and contact) apart from the
//!   energies (mass matrix). A master that reads only the joint states pays for neither, one
//!   that reads the ground forces does not pay for the energies. None depends directly on the
//!   inputs.
//! * `ground.height` is tunable (it can change between steps); every other parameter is fixed,
//!   the ground's slope, step and friction patch (`ground.*`) among them.

use std::sync::OnceLock;

use fmi_export::{field, Causality, DefaultExperiment, Field, FmuModel, ModelError, Variability, Variable};
use fmu_body::subject::{Explicit, Subject, DERIVED_NAMES, HEIGHT_RANGE, MASS_RANGE};
use fmu_body::{
    dof, scenario, Body, BodyModel, BodyParams, Method, OutputGroup, Outputs, JOINT_NAMES, NJ, NQ,
};
use serde::{Deserialize, Serialize};

fmi_export::export_fmi2!(BodyFmu);
fmi_export::export_fmi3!(BodyFmu);

/// The FMU model: parameters, start values, inputs, outputs and the running body.
#[derive(Debug, Clone, Serialize, Deserialize)]
pub struct BodyFmu {
    /// Every physical parameter (segments, passive moments, stops, back, contact, solver step).
    pub params: BodyParams,
    /// `solver.method`: 0 semi-implicit Euler, 1 Heun (RK2), 2 RK4.
    pub solver_method: i32,
    /// Start coordinates (pelvis x, y, back, hip_l … ankle_r).
    pub q0: [f64; NQ],
    /// Start velocities.
    pub qd0: [f64; NQ],
    /// Exoskeleton torque inputs, hip_l … ankle_r (N·m).
    pub torque: [f64; NJ],
    /// `push.x`, `push.y`: external force at the trunk's centre of mass (N), world frame.
    pub push: [f64; 2],
    pub outputs: Outputs,
    /// `subject.height`, `subject.mass`: the segment values and passive moments not given
    /// explicitly are derived from them ([`fmu_body::subject`]).
    pub subject: Subject,
    /// Which of the derived values were set explicitly (by a set, in any order): those stay.
    pub explicit: Explicit,
    /// The running body, `None` until `initialize`.
    body: Option<Body>,
    /// Bits of the [`OutputGroup`]s whose outputs are older than the state.
    derived_stale: u8,
}

/// The bit of `group` in [`BodyFmu::derived_stale`].
const fn stale_bit(group: OutputGroup) -> u8 {
    match group {
        OutputGroup::Motion => 1,
        OutputGroup::Energy => 2,
    }
}

/// Every group stale.
const ALL_STALE: u8 = stale_bit(OutputGroup::Motion) | stale_bit(OutputGroup::Energy);

impl BodyFmu {
    /// A body built from the present parameters and start values.
    fn build_body(&self, start_time: f64) -> Result<Body, ModelError> {
        let method = Method::from_code(self.solver_method).ok_or_else(|| {
            ModelError::InvalidParameter(format!(
                "solver.method = {}: must be 0, 1 or 2",
                self.solver_method
            ))
        })?;
        self.subject
            .validate()
            .map_err(|e| ModelError::InvalidParameter(e.to_string()))?;
        let mut params = self.params;
        params.solver.method = method;
        let model =
            BodyModel::new(params).map_err(|e| ModelError::InvalidParameter(e.to_string()))?;
        for (i, v) in self.q0.iter().chain(self.qd0.iter()).enumerate() {
            if !v.is_finite() {
                return Err(ModelError::InvalidParameter(format!(
                    "start value {i} of the state is not finite"
                )));
            }
        }
        Ok(Body::new(model, start_time, self.q0, self.qd0))
    }

    /// Copies the outputs that are plain state values.
    fn copy_state_outputs(&mut self) {
        let (q, qd) = match &self.body {
            Some(body) => (&body.state.q, &body.state.qd),
            None => (&self.q0, &self.qd0),
        };
        let o = &mut self.outputs;
        o.angle.copy_from_slice(&q[dof::HIP_L..]);
        o.velocity.copy_from_slice(&qd[dof::HIP_L..]);
        o.pelvis = [q[dof::PELVIS_X], q[dof::PELVIS_Y]];
        o.pelvis_velocity = [qd[dof::PELVIS_X], qd[dof::PELVIS_Y]];
        o.back_angle = q[dof::BACK];
        self.derived_stale = ALL_STALE;
    }

    /// Computes the outputs of `group` if they are stale. Before `initialize` they describe the
    /// start values (all zero if the parameters are invalid).
    #[inline]
    fn refresh_derived(&mut self, group: OutputGroup) {
        let bit = stale_bit(group);
        if self.derived_stale & bit == 0 {
            return;
        }
        self.derived_stale &= !bit;
        match &mut self.body {
            Some(body) => body.derived_outputs(group, &mut self.outputs),
            None => self.derived_before_initialization(group),
        }
    }

    /// The rare read of a derived output in Initialization Mode: from a body built from the
    /// start values, which is then dropped.
    #[cold]
    fn derived_before_initialization(&mut self, group: OutputGroup) {
        match self.build_body(0.0) {
            Ok(mut body) => body.derived_outputs(group, &mut self.outputs),
            Err(_) => copy_group(group, &Outputs::default(), &mut self.outputs),
        }
    }
}

/// Copies the outputs of `group` from `from` to `to`.
fn copy_group(group: OutputGroup, from: &Outputs, to: &mut Outputs) {
    match group {
        OutputGroup::Motion => {
            to.passive_torque = from.passive_torque;
            to.com = from.com;
            to.grf = from.grf;
            to.heel = from.heel;
            to.toe = from.toe;
            to.grf_instant = from.grf_instant;
            to.com_velocity = from.com_velocity;
            to.total_mass = from.total_mass;
            to.contact = from.contact;
        }
        OutputGroup::Energy => {
            to.kinetic_energy = from.kinetic_energy;
            to.potential_energy = from.potential_energy;
        }
    }
}

type Table = Vec<Variable<BodyFmu>>;

/// Where a Real parameter lives in the model.
type RealField = fn(&mut BodyFmu) -> &mut f64;

/// Exoskeleton part `i`: 0 pelvis frame, 1 thigh, 2 shank, 3 foot.
fn exo_part(m: &mut BodyFmu, i: usize) -> &mut fmu_body::exo::ExoSegment {
    let e = &mut m.params.exo;
    match i {
        0 => &mut e.pelvis,
        1 => &mut e.thigh,
        2 => &mut e.shank,
        _ => &mut e.foot,
    }
}

/// Adds a fixed Real parameter.
fn parameter(
    table: &mut Table,
    name: &str,
    unit: &str,
    description: &str,
    field: impl Fn(&mut BodyFmu) -> &mut f64 + Send + Sync + 'static,
) -> usize {
    let mut v = Variable::real(name, Causality::Parameter, Variability::Fixed, field)
        .description(description);
    if !unit.is_empty() {
        v = v.unit(unit);
    }
    table.push(v);
    table.len() - 1
}

/// Adds a Real output that is a copy of the state (written after each step): a plain field.
fn state_output(table: &mut Table, name: &str, unit: &str, description: &str, field: Field<BodyFmu, f64>) {
    let v = Variable::real_field(name, Causality::Output, Variability::Continuous, field);
    table.push(v.unit(unit).description(description));
}

/// Adds a derived Real output of `group`, computed on demand when first read after a step.
fn output(
    table: &mut Table,
    name: &str,
    unit: &str,
    description: &str,
    group: OutputGroup,
    field: impl Fn(&mut Outputs) -> &mut f64 + Send + Sync + 'static,
) {
    let v = Variable::real(name, Causality::Output, Variability::Continuous, move |m: &mut BodyFmu| {
        m.refresh_derived(group);
        field(&mut m.outputs)
    });
    table.push(v.unit(unit).description(description));
}

fn build_table() -> Table {
    let mut t: Table = Vec::new();
    // ---- inputs
    for (j, joint) in JOINT_NAMES.iter().enumerate() {
        t.push(
            Variable::real_field(
                format!("{joint}.torque"),
                Causality::Input,
                Variability::Continuous,
                field!(BodyFmu, torque[j]),
            )
            .unit("N.m")
            .description("exoskeleton torque on the joint (positive: toward positive angle)"),
        );
    }
    // ---- outputs: all angles, then all velocities (a master's request for them names
    // consecutive value references of adjacent fields, which the FMI layer copies as blocks)
    for (j, joint) in JOINT_NAMES.iter().enumerate() {
        let angle = field!(BodyFmu, outputs.angle[j]);
        state_output(&mut t, &format!("{joint}.angle"), "rad", "joint angle", angle);
    }
    for (j, joint) in JOINT_NAMES.iter().enumerate() {
        let velocity = field!(BodyFmu, outputs.velocity[j]);
        state_output(&mut t, &format!("{joint}.velocity"), "rad/s", "joint angular velocity", velocity);
    }
    for (j, joint) in JOINT_NAMES.iter().enumerate() {
        output(
            &mut t,
            &format!("{joint}.passive_torque"),
            "N.m",
            "passive tissue torque applied to the joint (-T of Eq. 1)",
            OutputGroup::Motion,
            move |o| &mut o.passive_torque[j],
        );
    }
    state_output(&mut t, "pelvis.x", "m", "hip centre, forward", field!(BodyFmu, outputs.pelvis[0]));
    state_output(&mut t, "pelvis.y", "m", "hip centre, height", field!(BodyFmu, outputs.pelvis[1]));
    let vx = field!(BodyFmu, outputs.pelvis_velocity[0]);
    state_output(&mut t, "pelvis.vx", "m/s", "hip centre forward velocity", vx);
    let vy = field!(BodyFmu, outputs.pelvis_velocity[1]);
    state_output(&mut t, "pelvis.vy", "m/s", "hip centre vertical velocity", vy);
    let back = field!(BodyFmu, outputs.back_angle);
    state_output(&mut t, "back.angle", "rad", "trunk pitch relative to the pelvis", back);
    output(
        &mut t,
        "com.x",
        "m",
        "whole-body centre of mass, forward",
        OutputGroup::Motion,
        |o| &mut o.com[0],
    );
    output(
        &mut t,
        "com.y",
        "m",
        "whole-body centre of mass, height",
        OutputGroup::Motion,
        |o| &mut o.com[1],
    );
    for (leg, side) in ["l", "r"].iter().enumerate() {
        output(
            &mut t,
            &format!("grf_{side}.x"),
            "N",
            GRF_MEAN_FORWARD,
            OutputGroup::Motion,
            move |o| &mut o.grf[leg][0],
        );
        output(
            &mut t,
            &format!("grf_{side}.y"),
            "N",
            GRF_MEAN_UP,
            OutputGroup::Motion,
            move |o| &mut o.grf[leg][1],
        );
    }
    for (leg, side) in ["l", "r"].iter().enumerate() {
        output(
            &mut t,
            &format!("heel_{side}.x"),
            "m",
            "heel contact point",
            OutputGroup::Motion,
            move |o| &mut o.heel[leg][0],
        );
        output(
            &mut t,
            &format!("heel_{side}.y"),
            "m",
            "heel contact point",
            OutputGroup::Motion,
            move |o| &mut o.heel[leg][1],
        );
        output(
            &mut t,
            &format!("toe_{side}.x"),
            "m",
            "toe contact point",
            OutputGroup::Motion,
            move |o| &mut o.toe[leg][0],
        );
        output(
            &mut t,
            &format!("toe_{side}.y"),
            "m",
            "toe contact point",
            OutputGroup::Motion,
            move |o| &mut o.toe[leg][1],
        );
    }
    output(&mut t, "energy.kinetic", "J", "kinetic energy", OutputGroup::Energy, |o| {
        &mut o.kinetic_energy
    });
    output(
        &mut t,
        "energy.potential",
        "J",
        "gravity + elastic energy of the enabled passive tissues, stops, back spring, ground and friction springs",
        OutputGroup::Energy,
        |o| &mut o.potential_energy,
    );
    // Outputs added after the first release come after every other variable (below), so
    // that the value references of the earlier ones stay what they were.
    // ---- start values
    for (j, joint) in JOINT_NAMES.iter().enumerate() {
        let i = dof::HIP_L + j;
        parameter(
            &mut t,
            &format!("{joint}.angle0"),
            "rad",
            "initial joint angle",
            move |m| &mut m.q0[i],
        );
        parameter(
            &mut t,
            &format!("{joint}.velocity0"),
            "rad/s",
            "initial joint velocity",
            move |m| &mut m.qd0[i],
        );
    }
    parameter(
        &mut t,
        "pelvis.x0",
        "m",
        "initial (or held) hip centre, forward",
        |m| &mut m.q0[dof::PELVIS_X],
    );
    parameter(
        &mut t,
        "pelvis.y0",
        "m",
        "initial (or held) hip centre height",
        |m| &mut m.q0[dof::PELVIS_Y],
    );
    parameter(
        &mut t,
        "pelvis.vx0",
        "m/s",
        "initial pelvis forward velocity (ignored if trunk_fixed)",
        |m| &mut m.qd0[dof::PELVIS_X],
    );
    parameter(
        &mut t,
        "pelvis.vy0",
        "m/s",
        "initial pelvis vertical velocity (ignored if trunk_fixed)",
        |m| &mut m.qd0[dof::PELVIS_Y],
    );
    parameter(&mut t, "back.angle0", "rad", "initial back angle", |m| {
        &mut m.q0[dof::BACK]
    });
    parameter(
        &mut t,
        "back.velocity0",
        "rad/s",
        "initial back angular velocity",
        |m| &mut m.qd0[dof::BACK],
    );
    // ---- modes
    t.push(
        Variable::boolean(
            "trunk_fixed",
            Causality::Parameter,
            Variability::Fixed,
            |m: &mut BodyFmu| &mut m.params.trunk_fixed,
        )
        .description("pelvis held at (pelvis.x0, pelvis.y0): the two sliders are locked"),
    );
    t.push(
        Variable::real(
            "ground.height",
            Causality::Parameter,
            Variability::Tunable,
            |m: &mut BodyFmu| &mut m.params.ground_height,
        )
        .unit("m")
        .description("height of the flat ground (tunable between steps)"),
    );
    parameter(
        &mut t,
        "gravity",
        "m/s2",
        "gravitational acceleration (down)",
        |m| &mut m.params.gravity,
    );
    t.push(
        Variable::boolean(
            "passive.enabled",
            Causality::Parameter,
            Variability::Fixed,
            |m: &mut BodyFmu| &mut m.params.passive.enabled,
        )
        .description("passive joint moments of Table 1 on"),
    );
    t.push(
        Variable::boolean(
            "stops.enabled",
            Causality::Parameter,
            Variability::Fixed,
            |m: &mut BodyFmu| &mut m.params.stops.enabled,
        )
        .description("physical joint stops on"),
    );
    // ---- passive moments (Table 1)
    type PassiveField = fn(&mut fmu_body::params::PassiveJointParams) -> &mut f64;
    let passive_fields: [(&str, &str, &str, f64, PassiveField); 7] = [
        ("m_min", "N.m", "Mmin", 0.0, |p| &mut p.m_min),
        ("m_max", "N.m", "Mmax", 0.0, |p| &mut p.m_max),
        ("p_min", "1/rad", "Pmin", 0.0, |p| &mut p.p_min),
        ("p_max", "1/rad", "Pmax", 0.0, |p| &mut p.p_max),
        ("damping", "N.m.s/rad", "b", 0.0, |p| &mut p.damping),
        ("theta_min", "rad", "θmin", f64::NEG_INFINITY, |p| {
            &mut p.theta_min
        }),
        ("theta_max", "rad", "θmax", f64::NEG_INFINITY, |p| {
            &mut p.theta_max
        }),
    ];
    for (k, joint) in ["hip", "knee", "ankle"].iter().enumerate() {
        for (name, unit, symbol, min, field) in passive_fields {
            let i = parameter(
                &mut t,
                &format!("passive.{joint}.{name}"),
                unit,
                &format!("{symbol} of Table 1"),
                move |m| {
                    let p = &mut m.params.passive;
                    field(match k {
                        0 => &mut p.hip,
                        1 => &mut p.knee,
                        _ => &mut p.ankle,
                    })
                },
            );
            if min.is_finite() {
                t[i].min = Some(min);
            }
        }
    }
    // ---- stops, back, contact, solver
    let i = parameter(
        &mut t,
        "stops.stiffness",
        "N.m/rad",
        "stop spring beyond theta_min/max -/+ stops.margin",
        |m| &mut m.params.stops.stiffness,
    );
    t[i].min = Some(0.0);
    let i = parameter(
        &mut t,
        "stops.damping",
        "s/rad",
        "stop damping per unit excursion rate: k·e·(1 + c·ė)",
        |m| &mut m.params.stops.damping,
    );
    t[i].min = Some(0.0);
    let i = parameter(
        &mut t,
        "stops.margin",
        "rad",
        "stops sit this far beyond Table 1's theta_min/theta_max",
        |m| &mut m.params.stops.margin,
    );
    t[i].min = Some(0.0);
    let i = parameter(
        &mut t,
        "back.stiffness",
        "N.m/rad",
        "back servo stiffness toward 0",
        |m| &mut m.params.back.stiffness,
    );
    t[i].min = Some(0.0);
    let i = parameter(
        &mut t,
        "back.damping",
        "N.m.s/rad",
        "back servo damping",
        |m| &mut m.params.back.damping,
    );
    t[i].min = Some(0.0);
    let i = parameter(
        &mut t,
        "back.max_torque",
        "N.m",
        "back servo torque limit",
        |m| &mut m.params.back.max_torque,
    );
    t[i].min = Some(0.0);
    let contact: [(&str, &str, &str, RealField, f64, f64); 6] = [
        ("contact.stiffness", "N/m3", "k of F_n = k·δ³·(1 + c·δ̇)", |m| &mut m.params.contact.stiffness, 0.0, f64::INFINITY),
        ("contact.restitution", "1", "coefficient of restitution (the report's bounce) at contact.reference_velocity; gives c", |m| &mut m.params.contact.restitution, 0.0, 1.0),
        ("contact.reference_velocity", "m/s", "impact speed at which a point mass rebounds with exactly contact.restitution", |m| &mut m.params.contact.reference_velocity, 0.0, f64::INFINITY),
        ("contact.friction", "1", "Coulomb coefficient μ", |m| &mut m.params.contact.friction, 0.0, f64::INFINITY),
        ("contact.tangential_stiffness", "N/m", "stick-slip bristle stiffness per contact point", |m| &mut m.params.contact.tangential_stiffness, 0.0, f64::INFINITY),
        ("contact.tangential_damping", "N.s/m", "stick-slip bristle damping per contact point", |m| &mut m.params.contact.tangential_damping, 0.0, f64::INFINITY),
    ];
    for (name, unit, description, field, min, max) in contact {
        let i = parameter(&mut t, name, unit, description, field);
        t[i].min = Some(min);
        if max.is_finite() {
            t[i].max = Some(max);
        }
    }
    // ---- segments
    let segment: [(&str, &str, &str, RealField, bool); 19] = [
        (
            "trunk.mass",
            "kg",
            "head-arms-trunk mass",
            |m| &mut m.params.segments.trunk.mass,
            true,
        ),
        (
            "trunk.inertia",
            "kg.m2",
            "trunk inertia about its centre of mass",
            |m| &mut m.params.segments.trunk.inertia,
            true,
        ),
        (
            "trunk.com_y",
            "m",
            "trunk centre of mass above the hip centre",
            |m| &mut m.params.segments.trunk.com_y,
            false,
        ),
        (
            "thigh.mass",
            "kg",
            "thigh mass",
            |m| &mut m.params.segments.thigh.mass,
            true,
        ),
        (
            "thigh.length",
            "m",
            "hip to knee",
            |m| &mut m.params.segments.thigh.length,
            true,
        ),
        (
            "thigh.inertia",
            "kg.m2",
            "thigh inertia about its centre of mass",
            |m| &mut m.params.segments.thigh.inertia,
            true,
        ),
        (
            "thigh.com",
            "m",
            "thigh centre of mass below the hip, along the thigh",
            |m| &mut m.params.segments.thigh.com,
            false,
        ),
        (
            "shank.mass",
            "kg",
            "shank mass",
            |m| &mut m.params.segments.shank.mass,
            true,
        ),
        (
            "shank.length",
            "m",
            "knee to ankle",
            |m| &mut m.params.segments.shank.length,
            true,
        ),
        (
            "shank.inertia",
            "kg.m2",
            "shank inertia about its centre of mass",
            |m| &mut m.params.segments.shank.inertia,
            true,
        ),
        (
            "shank.com",
            "m",
            "shank centre of mass below the knee, along the shank",
            |m| &mut m.params.segments.shank.com,
            false,
        ),
        (
            "foot.mass",
            "kg",
            "foot mass",
            |m| &mut m.params.segments.foot.mass,
            true,
        ),
        (
            "foot.inertia",
            "kg.m2",
            "foot inertia about its centre of mass",
            |m| &mut m.params.segments.foot.inertia,
            true,
        ),
        (
            "foot.com_x",
            "m",
            "foot centre of mass forward of the ankle (foot frame)",
            |m| &mut m.params.segments.foot.com_x,
            false,
        ),
        (
            "foot.com_y",
            "m",
            "foot centre of mass above the ankle (foot frame)",
            |m| &mut m.params.segments.foot.com_y,
            false,
        ),
        (
            "foot.heel_x",
            "m",
            "heel contact point forward of the ankle",
            |m| &mut m.params.segments.foot.heel_x,
            false,
        ),
        (
            "foot.heel_y",
            "m",
            "heel contact point above the ankle",
            |m| &mut m.params.segments.foot.heel_y,
            false,
        ),
        (
            "foot.toe_x",
            "m",
            "toe contact point forward of the ankle",
            |m| &mut m.params.segments.foot.toe_x,
            false,
        ),
        (
            "foot.toe_y",
            "m",
            "toe contact point above the ankle",
            |m| &mut m.params.segments.foot.toe_y,
            false,
        ),
    ];
    for (name, unit, description, field, positive) in segment {
        let i = parameter(&mut t, name, unit, description, field);
        if positive {
            t[i].min = Some(0.0);
        }
    }
    let i = parameter(&mut t, "solver.step", "s", "largest internal integration step", |m| &mut m.params.solver.step);
    let (shortest, longest) = fmu_body::params::SOLVER_STEP_RANGE;
    (t[i].min, t[i].max) = (Some(shortest), Some(longest));
    t.push(
        Variable::integer(
            "solver.method",
            Causality::Parameter,
            Variability::Fixed,
            |m: &mut BodyFmu| &mut m.solver_method,
        )
        .range(0.0, 2.0)
        .description("0 semi-implicit Euler, 1 Heun (RK2), 2 classical RK4"),
    );
    // ---- outputs added later (their value references follow every earlier Real's)
    for (leg, side) in ["l", "r"].iter().enumerate() {
        for (axis, (a, direction)) in [("x", "forward"), ("y", "up")].into_iter().enumerate() {
            output(
                &mut t,
                &format!("grf_{side}.{a}_instant"),
                "N",
                &format!("ground reaction force on the foot at the communication point, {direction}"),
                OutputGroup::Motion,
                move |o| &mut o.grf_instant[leg][axis],
            );
        }
    }
    for (axis, (a, direction)) in [("x", "forward"), ("y", "vertical")].into_iter().enumerate() {
        output(
            &mut t,
            &format!("com.v{a}"),
            "m/s",
            &format!("whole-body centre of mass {direction} velocity (linear momentum / mass.total)"),
            OutputGroup::Motion,
            move |o| &mut o.com_velocity[axis],
        );
    }
    output(
        &mut t,
        "mass.total",
        "kg",
        "total mass of the body's segments (trunk + 2 x (thigh + shank + foot)), constant during a run",
        OutputGroup::Motion,
        |o| &mut o.total_mass,
    );
    // ---- inputs added later, last so that no earlier value reference moves
    for (axis, (a, direction)) in [("x", "forward"), ("y", "up")].into_iter().enumerate() {
        t.push(
            Variable::real_field(
                format!("push.{a}"),
                Causality::Input,
                Variability::Continuous,
                field!(BodyFmu, push[axis]),
            )
            .unit("N")
            .description(format!(
                "external force at the trunk's centre of mass, {direction} (world frame), held over the step; with trunk_fixed only its moment about the hip acts"
            )),
        );
    }
    // ---- contact flags and ground geometry, added later still (#21)
    for (i, point) in ["heel_l", "toe_l", "heel_r", "toe_r"].into_iter().enumerate() {
        // Real, not Boolean: the walking system's masters exchange Reals only.
        output(
            &mut t,
            &format!("{point}.contact"),
            "1",
            "1 while the point touches the ground (its normal force > 0) at the communication point, else 0",
            OutputGroup::Motion,
            move |o| &mut o.contact[i],
        );
    }
    // No FMI min/max: the core checks them (its limits depend on other parameters, e.g. the
    // step on thigh.length) and initialisation fails naming the value and the limit.
    let ground: [(&str, &str, &str, RealField); 7] = [
        ("ground.slope", "rad", "slope angle of the ground beyond ground.slope_x, uphill positive, within ±0.35 rad: h(x) rises by (x - slope_x)·tan(slope)", |m| &mut m.params.ground.slope),
        ("ground.slope_x", "m", "where the slope starts", |m| &mut m.params.ground.slope_x),
        ("ground.step_x", "m", "where the step is: a vertical riser, the ground beyond it ground.step_height higher", |m| &mut m.params.ground.step_x),
        ("ground.step_height", "m", "height of the step (negative: a step down), at most thigh.length either way", |m| &mut m.params.ground.step_height),
        ("ground.patch_x0", "m", "start of the patch of other friction", |m| &mut m.params.ground.patch_x0),
        ("ground.patch_x1", "m", "end of the patch (excluded), >= ground.patch_x0; equal: no patch", |m| &mut m.params.ground.patch_x1),
        ("ground.patch_friction", "1", "Coulomb coefficient μ of contact points with x in [ground.patch_x0, ground.patch_x1)", |m| &mut m.params.ground.patch_friction),
    ];
    for (name, unit, description, field) in ground {
        parameter(&mut t, name, unit, description, field);
    }
    // ---- the subject (#22), last so that no earlier value reference moves
    type Ranged = (&'static str, &'static str, &'static str, RealField, (f64, f64));
    let subject: [Ranged; 2] = [
        ("subject.height", "m", "body height: every segment length, centre of mass, inertia and contact point not set explicitly follows Winter's proportions of it (1.40-2.10 m)", |m| &mut m.subject.height, HEIGHT_RANGE),
        ("subject.mass", "kg", "body mass: every segment mass and inertia not set explicitly follows Winter's proportions of it, the passive moments m·g·L (35-150 kg)", |m| &mut m.subject.mass, MASS_RANGE),
    ];
    for (name, unit, description, field, (min, max)) in subject {
        let i = parameter(&mut t, name, unit, description, field);
        (t[i].min, t[i].max) = (Some(min), Some(max));
        t[i].on_set = Some(Box::new(|m: &mut BodyFmu| m.derive_from_subject()));
    }
    // A derived value written by a user is explicit from then on: it keeps its value
    // whatever subject is set before or after it.
    for v in t.iter_mut() {
        if let Some(k) = DERIVED_NAMES.iter().position(|&n| n == v.name) {
            v.on_set = Some(Box::new(move |m: &mut BodyFmu| m.explicit.mark(k)));
        }
    }
    // ---- the exoskeleton's own masses (#22), after every earlier variable so that no value
    // reference moves. Limits beyond min 0 (a centre of mass within a segment length of its
    // segment) depend on other parameters: the core checks them and initialisation fails
    // naming the value.
    let frames = [
        ("pelvis", "the pelvis frame (hip frame, backpack): it moves with the pelvis sliders and adds to their mass", "forward of the hip centre", "above the hip centre", "no effect: the pelvis frame translates and never rotates (the trunk pitches about the hip on its own)"),
        ("thigh", "each thigh, merged with the thigh into one rigid body", "across the thigh, the thigh frame's x: forward when it hangs straight", "along the thigh, the thigh frame's y (origin at the hip, y up the segment: negative below the hip)", "about its own centre of mass"),
        ("shank", "each shank, merged with the shank into one rigid body", "across the shank, the shank frame's x: forward when it hangs straight", "along the shank, the shank frame's y (origin at the knee, y up the segment: negative below the knee)", "about its own centre of mass"),
        ("foot", "each foot, merged with the foot into one rigid body", "forward of the ankle, the foot frame's x (toward the toes)", "above the ankle, the foot frame's y (up when the foot is flat)", "about its own centre of mass"),
    ];
    for (i, (part, mass, com_x, com_y, inertia)) in frames.into_iter().enumerate() {
        let k = parameter(&mut t, &format!("exo.{part}.mass"), "kg", &format!("exoskeleton mass on {mass}; 0: none"), move |m| &mut exo_part(m, i).mass);
        t[k].min = Some(0.0);
        parameter(&mut t, &format!("exo.{part}.com_x"), "m", &format!("centre of mass of that part, {com_x}"), move |m| &mut exo_part(m, i).com_x);
        parameter(&mut t, &format!("exo.{part}.com_y"), "m", &format!("centre of mass of that part, {com_y}"), move |m| &mut exo_part(m, i).com_y);
        let k = parameter(&mut t, &format!("exo.{part}.inertia"), "kg.m2", &format!("inertia of that part, {inertia}"), move |m| &mut exo_part(m, i).inertia);
        t[k].min = Some(0.0);
    }
    t
}

impl BodyFmu {
    /// Writes the subject's derived values into every segment and passive value that was not
    /// set explicitly.
    fn derive_from_subject(&mut self) {
        let p = &mut self.params;
        self.explicit.apply(&self.subject, &mut p.segments, &mut p.passive);
    }
}

/// Descriptions of `grf_<side>.x` and `.y`: the step mean, and what it is before a step.
const GRF_MEAN_FORWARD: &str = "ground reaction force on the foot, forward: mean over the last communication step (the impulse the integrator applied / the step size); before the first step, the instantaneous force";
const GRF_MEAN_UP: &str = "ground reaction force on the foot, up: mean over the last communication step (the impulse the integrator applied / the step size); before the first step, the instantaneous force";

impl FmuModel for BodyFmu {
    const MODEL_IDENTIFIER: &'static str = "body";
    /// 2: the body keeps the last step's mean ground force, the outputs the new fields.
    /// 3: the body keeps its push input (`fmu_body::Body::push`).
    /// 4: the parameters carry the ground geometry, the outputs the contact flags.
    /// 5: the subject and the set of explicitly given segment values.
    /// 6: the parameters carry the exoskeleton's masses (`exo.*`).
    const STATE_LAYOUT: u32 = 6;
    const MODEL_NAME: &'static str = "body";
    const DESCRIPTION: &'static str =
        "2D human (9 DOF: pelvis sliders, back, hip/knee/ankle x2) wearing an exoskeleton (its segment masses default to 0), with passive joints, stops and ground contact";

    fn variables() -> &'static [Variable<Self>] {
        static TABLE: OnceLock<Table> = OnceLock::new();
        TABLE.get_or_init(build_table)
    }

    fn default_experiment() -> Option<DefaultExperiment> {
        Some(DefaultExperiment {
            start_time: 0.0,
            stop_time: 10.0,
            tolerance: None,
            step_size: Some(1e-3),
        })
    }

    fn new() -> Self {
        let swing = scenario::swing();
        let mut fmu = BodyFmu {
            params: swing.params,
            solver_method: swing.params.solver.method.code(),
            q0: swing.q0,
            qd0: swing.qd0,
            torque: [0.0; NJ],
            push: [0.0; 2],
            outputs: Outputs::default(),
            subject: Subject::default(),
            explicit: Explicit::default(),
            body: None,
            derived_stale: ALL_STALE,
        };
        fmu.copy_state_outputs();
        fmu
    }

    fn initialize(&mut self, start_time: f64) -> Result<(), ModelError> {
        self.body = Some(self.build_body(start_time)?);
        self.copy_state_outputs();
        Ok(())
    }

    fn update_outputs(&mut self) {
        self.copy_state_outputs();
    }

    fn do_step(&mut self, _current_time: f64, step_size: f64) -> Result<(), ModelError> {
        let body = self
            .body
            .as_mut()
            .ok_or_else(|| ModelError::StepFailed("the FMU is not initialised".into()))?;
        body.torque = self.torque;
        body.push = self.push;
        body.set_ground_height(self.params.ground_height);
        let result = body
            .step(step_size)
            .map_err(|e| ModelError::StepFailed(e.to_string()));
        self.copy_state_outputs();
        result
    }
}
