//! # controller: the exoskeleton impedance controller as an FMI 2.0 Co-Simulation FMU
//!
//! A thin wrapper of [`fmu_controller`]: [`ControllerFmu`] holds the FMU's variables and a
//! [`Controller`] built from them at initialisation; [`fmi_export`] supplies the C API.
//!
//! # Interface (SPEC 7)
//!
//! Joints `hip_l, knee_l, ankle_l, hip_r, knee_r, ankle_r`.
//!
//! * Inputs: `<joint>.angle` (rad), `<joint>.velocity` (rad/s); `grf_l.y`, `grf_r.y` (N, the
//!   vertical foot loads, the body's outputs of the same names), read only by the closed-loop
//!   CPG.
//! * Outputs: `<joint>.torque` (N·m, exoskeleton torque, direct feedthrough from the inputs),
//!   `phase_l`, `phase_r` (rad, in `[0, 2π)`), `cpg.frequency_now` (Hz, the adapted frequency),
//!   `cpg.heel_strikes` (heel strikes the feedback counted), and per joint the impedance set-point
//!   `<joint>.theta_ref` (rad), `<joint>.theta_ref_rate` (rad/s), `<joint>.stiffness`
//!   (N·m/rad), `<joint>.damping` (N·m·s/rad), so that the torque can be recomputed from the
//!   outputs alone: `τ = −[k(θ − θ_ref) + b(θ̇ − θ̇_ref)]`.
//! * Fixed parameters: the 72 knots `<hip|knee|ankle>.<theta_ref|stiffness|damping>.phase[1..4]`
//!   and `.value[1..4]` (bounds as FMI min/max); `cpg.frequency` (Hz), `cpg.coupling`
//!   (rad/s), `cpg.convergence` (1/s), `cpg.phase_l0`, `cpg.phase_r0` (rad); the standing
//!   start values `<hip|knee|ankle>.theta_ref0`, `.stiffness0`, `.damping0`; `solver.method`
//!   (0 = closed-form flow, exact for any step; 1 = RK4) and `solver.step` (s, RK4's
//!   largest internal step); the closed loop's `cpg.reset.gain`, `cpg.reset.phase`,
//!   `cpg.adapt.gain`, `cpg.adapt.phase`, `cpg.adapt.frequency_min`, `cpg.adapt.frequency_max`
//!   and `cpg.load_threshold` (`docs/closed-loop-cpg.md`; both gains 0, the default, is open loop).
//!   The variables added for the closed loop come last, so that no earlier value reference moved.
//!
//! # Coupling
//!
//! The master sets the angles and velocities (and foot loads) at `t`, reads the torques at `t`
//! (computed from those inputs and the CPG state at `t`), then calls `fmi2DoStep(t, h)`, which
//! advances the CPG to `t + h`. Open loop the inputs do not influence the CPG, so holding them
//! over the step is exact; closed loop the foot loads at `t` are held over the step (they
//! reach no output at `t`: no direct feedthrough).

use std::sync::OnceLock;

use fmi_export::{field, Causality, DefaultExperiment, Field, FmuModel, ModelError, Variability, Variable};
use fmu_controller::cpg::{Integrator, Leg};
use fmu_controller::params::{self, ControllerParams, Joint, ParameterId, PARAMETER_COUNT};
use fmu_controller::{
    limits, Controller, ControllerConfig, CpgSettings, LoadFeedback, SetPoints, StandingPosture, JOINT_COUNT,
    JOINT_NAMES,
};
use serde::{Deserialize, Serialize};

/// `solver.method` value of the closed-form flow (default).
pub const SOLVER_EXACT: i32 = 0;
/// `solver.method` value of fixed-step RK4.
pub const SOLVER_RK4: i32 = 1;

/// The controller FMU's variables and, once initialised, its running controller.
///
/// `repr(C)` keeps the fields in this order in memory: the angles and velocities (inputs)
/// are one block of twelve values, as the value references list them, which the FMI layer
/// checks and writes in one go.
#[derive(Debug, Clone, Serialize, Deserialize)]
#[repr(C)]
pub struct ControllerFmu {
    params: ControllerParams,
    cpg: CpgSettings,
    standing: StandingPosture,
    /// [`SOLVER_EXACT`] or [`SOLVER_RK4`].
    solver_method: i32,
    /// Largest RK4 internal step (s).
    solver_step: f64,
    /// Joint angles (rad), input.
    angle: [f64; JOINT_COUNT],
    /// Joint angular velocities (rad/s), input.
    velocity: [f64; JOINT_COUNT],
    /// Exoskeleton torques (N·m), output.
    torque: [f64; JOINT_COUNT],
    /// `[phase_l, phase_r]` (rad), output.
    phase: [f64; 2],
    /// The joints' set-points (outputs), which the torques are computed from.
    set_points: SetPoints,
    /// Whether the set-point outputs and phases above hold the controller's present state.
    /// A step clears it and leaves them to the next read (`OUTPUTS_UPDATED_ON_READ`): the
    /// master sets new angles before it reads the torques, so outputs written by the step
    /// would be computed twice.
    references_current: bool,
    /// The closed loop's settings (`cpg.reset.*`, `cpg.adapt.*`, `cpg.load_threshold`).
    feedback: LoadFeedback,
    /// `[grf_l.y, grf_r.y]` (N), vertical foot loads, input.
    grf: [f64; 2],
    /// `cpg.frequency_now` (Hz), output.
    frequency_now: f64,
    /// `cpg.heel_strikes`, output (a count, as a Real: the interface's outputs are Reals).
    heel_strikes: f64,
    /// Built by `initialize`; `None` before.
    controller: Option<Controller>,
}

impl ControllerFmu {
    /// The core configuration described by the present parameter values.
    pub fn config(&self) -> ControllerConfig {
        let integrator = match self.solver_method {
            SOLVER_RK4 => Integrator::Rk4 {
                max_step: self.solver_step,
            },
            _ => Integrator::ExactFlow,
        };
        ControllerConfig {
            params: self.params.clone(),
            cpg: self.cpg,
            standing: self.standing,
            integrator,
            feedback: self.feedback,
        }
    }

    /// Validates the parameters and builds the controller; errors name the FMU variable.
    fn build(&self) -> Result<Controller, ModelError> {
        if !matches!(self.solver_method, SOLVER_EXACT | SOLVER_RK4) {
            return Err(ModelError::InvalidParameter(format!(
                "`solver.method` = {} is neither {SOLVER_EXACT} (exact flow) nor {SOLVER_RK4} (RK4)",
                self.solver_method
            )));
        }
        // The step bounds matter only for RK4, but a bad value is a mistake either way.
        if !(self.solver_step.is_finite()
            && (limits::SOLVER_STEP.0..=limits::SOLVER_STEP.1).contains(&self.solver_step))
        {
            return Err(ModelError::InvalidParameter(format!(
                "`solver.step` = {} is outside [{}, {}]",
                self.solver_step,
                limits::SOLVER_STEP.0,
                limits::SOLVER_STEP.1
            )));
        }
        Controller::new(&self.config())
            .map_err(|error| ModelError::InvalidParameter(error.to_string()))
    }

    /// Writes the set-point outputs and phases from `controller`, then the torques from the
    /// present inputs.
    fn write_outputs(&mut self, controller: &Controller) {
        controller.write_set_points(&mut self.set_points);
        self.phase = Leg::ALL.map(|leg| controller.phase(leg));
        self.write_feedback_outputs(controller);
        self.references_current = true;
        self.write_torques();
    }

    /// Recomputes the torques from the present inputs and the set-point outputs, which hold
    /// the controller's references at the present time (written by the first read after a
    /// step). This is all a change of inputs needs: the CPG does not depend on them. Bit for
    /// bit what [`Controller::torques`] gives: the same impedance law on the same set-points.
    fn write_torques(&mut self) {
        self.torque = self.set_points.torques(&self.angle, &self.velocity);
    }

    /// The closed loop's outputs: the present frequency and the heel-strike count.
    fn write_feedback_outputs(&mut self, controller: &Controller) {
        self.frequency_now = controller.frequency_now();
        self.heel_strikes = controller.heel_strikes() as f64;
    }
}

fn real_parameter(
    name: impl Into<String>,
    field: impl Fn(&mut ControllerFmu) -> &mut f64 + Send + Sync + 'static,
) -> Variable<ControllerFmu> {
    Variable::real(name, Causality::Parameter, Variability::Fixed, field)
}

/// An output: a plain field the model writes when it is read after a step or a set.
fn output(name: impl Into<String>, field: Field<ControllerFmu, f64>) -> Variable<ControllerFmu> {
    Variable::real_field(name, Causality::Output, Variability::Continuous, field)
}

fn knot_description(id: ParameterId) -> String {
    let what = match id.curve {
        params::Curve::ThetaRef => "reference angle",
        params::Curve::Stiffness => "stiffness",
        params::Curve::Damping => "damping",
    };
    match id.field {
        params::KnotField::Phase => format!(
            "gait phase of {} knot {} (0 = heel strike)",
            what,
            id.knot + 1
        ),
        params::KnotField::Value => format!("{} at knot {}", what, id.knot + 1),
    }
}

fn build_table() -> Vec<Variable<ControllerFmu>> {
    let mut table = Vec::new();
    for index in 0..PARAMETER_COUNT {
        let Some(id) = ParameterId::from_index(index) else {
            continue;
        };
        let (min, max) = id.bounds();
        table.push(
            real_parameter(id.name(), move |m| m.params.value_mut(index))
                .description(format!("{}: {}", id.joint.name(), knot_description(id)))
                .unit(id.unit())
                .range(min, max),
        );
    }
    table.extend([
        real_parameter("cpg.frequency", |m| &mut m.cpg.frequency_hz)
            .description("intrinsic gait frequency f of both leg oscillators (omega = 2 pi f)")
            .unit("Hz")
            .range(limits::FREQUENCY_HZ.0, limits::FREQUENCY_HZ.1),
        real_parameter("cpg.coupling", |m| &mut m.cpg.coupling)
            .description("coupling gain K locking the legs half a cycle apart (difference relaxes at rate 2K)")
            .unit("rad/s")
            .range(limits::COUPLING.0, limits::COUPLING.1),
        real_parameter("cpg.convergence", |m| &mut m.cpg.convergence)
            .description("convergence factor c of the reference filters (Eq. 6): start-up decays as exp(-c t)")
            .unit("1/s")
            .range(limits::CONVERGENCE.0, limits::CONVERGENCE.1),
        real_parameter("cpg.phase_l0", |m| &mut m.cpg.phase_l0)
            .description("initial gait phase of the left leg (0 = heel strike)")
            .unit("rad")
            .range(limits::PHASE.0, limits::PHASE.1),
        real_parameter("cpg.phase_r0", |m| &mut m.cpg.phase_r0)
            .description("initial gait phase of the right leg")
            .unit("rad")
            .range(limits::PHASE.0, limits::PHASE.1),
    ]);
    for joint in Joint::ALL {
        let j = joint.index();
        let (min, max) = joint.angle_range();
        let name = joint.name();
        table.extend([
            real_parameter(format!("{name}.theta_ref0"), move |m| {
                &mut m.standing.theta_ref[j]
            })
            .description(format!(
                "initial reference angle of both {name}s (standing posture)"
            ))
            .unit("rad")
            .range(min, max),
            real_parameter(format!("{name}.stiffness0"), move |m| {
                &mut m.standing.stiffness[j]
            })
            .description(format!("initial stiffness of both {name}s"))
            .unit("N.m/rad")
            .range(limits::STIFFNESS.0, limits::STIFFNESS.1),
            real_parameter(format!("{name}.damping0"), move |m| {
                &mut m.standing.damping[j]
            })
            .description(format!("initial damping of both {name}s"))
            .unit("N.m.s/rad")
            .range(limits::DAMPING.0, limits::DAMPING.1),
        ]);
    }
    table.push(
        Variable::integer(
            "solver.method",
            Causality::Parameter,
            Variability::Fixed,
            |m: &mut ControllerFmu| &mut m.solver_method,
        )
        .description(
            "0: closed-form flow of the CPG and filters (exact for any step); 1: fixed-step RK4",
        )
        .range(f64::from(SOLVER_EXACT), f64::from(SOLVER_RK4)),
    );
    table.push(
        real_parameter("solver.step", |m| &mut m.solver_step)
            .description("largest internal step of RK4 (solver.method = 1); communication steps are sub-stepped")
            .unit("s")
            .range(limits::SOLVER_STEP.0, limits::SOLVER_STEP.1),
    );
    // All angles, then all velocities, then all torques: a master's request for the six of a
    // kind names consecutive value references of adjacent fields, which the FMI layer copies as
    // one block.
    for (slot, joint) in JOINT_NAMES.iter().enumerate() {
        table.push(
            Variable::real_field(
                format!("{joint}.angle"),
                Causality::Input,
                Variability::Continuous,
                field!(ControllerFmu, angle[slot]),
            )
            .description("joint angle")
            .unit("rad"),
        );
    }
    for (slot, joint) in JOINT_NAMES.iter().enumerate() {
        table.push(
            Variable::real_field(
                format!("{joint}.velocity"),
                Causality::Input,
                Variability::Continuous,
                field!(ControllerFmu, velocity[slot]),
            )
            .description("joint angular velocity")
            .unit("rad/s"),
        );
    }
    for (slot, joint) in JOINT_NAMES.iter().enumerate() {
        table.push(
            output(format!("{joint}.torque"), field!(ControllerFmu, torque[slot]))
                .description(
                    "exoskeleton torque -[k (angle - theta_ref) + b (velocity - theta_ref_rate)]",
                )
                .unit("N.m")
                .direct_feedthrough(),
        );
    }
    for (slot, joint) in JOINT_NAMES.iter().enumerate() {
        table.extend([
            output(format!("{joint}.theta_ref"), field!(ControllerFmu, set_points.theta_ref[slot]))
            .description("filtered reference angle")
            .unit("rad"),
            output(format!("{joint}.theta_ref_rate"), field!(ControllerFmu, set_points.theta_ref_rate[slot]))
            .description("reference angular velocity (right-hand side of Eq. 6)")
            .unit("rad/s"),
            output(format!("{joint}.stiffness"), field!(ControllerFmu, set_points.stiffness[slot]))
            .description("filtered stiffness, never negative")
            .unit("N.m/rad"),
            output(format!("{joint}.damping"), field!(ControllerFmu, set_points.damping[slot]))
                .description("filtered damping, never negative")
                .unit("N.m.s/rad"),
        ]);
    }
    table.extend([
        output("phase_l", field!(ControllerFmu, phase[0]))
            .description("gait phase of the left leg in [0, 2 pi)")
            .unit("rad"),
        output("phase_r", field!(ControllerFmu, phase[1]))
            .description("gait phase of the right leg in [0, 2 pi)")
            .unit("rad"),
    ]);
    // ---- the closed-loop CPG (#21, docs/closed-loop-cpg.md), last so that no earlier value
    // reference moves
    for (leg, side) in ["left", "right"].into_iter().enumerate() {
        table.push(
            Variable::real_field(
                format!("grf_{}.y", &side[..1]),
                Causality::Input,
                Variability::Continuous,
                field!(ControllerFmu, grf[leg]),
            )
            .description(format!(
                "vertical load on the {side} foot (the body's output of the same name), held over the step; read only with a feedback gain set"
            ))
            .unit("N"),
        );
    }
    table.extend([
        real_parameter("cpg.reset.gain", |m| &mut m.feedback.reset_gain)
            .description("phase resetting: at a heel strike the leg's phase moves by gain * wrap(cpg.reset.phase - phase); 0 = off, 1 = full reset")
            .range(limits::RESET_GAIN.0, limits::RESET_GAIN.1),
        real_parameter("cpg.reset.phase", |m| &mut m.feedback.reset_phase)
            .description("the phase a leg's heel strike is meant to come at (0 = heel strike of the curves)")
            .unit("rad")
            .range(limits::PHASE.0, limits::PHASE.1),
        real_parameter("cpg.adapt.gain", |m| &mut m.feedback.adapt_gain)
            .description("adaptive frequency (Righetti et al. 2006): epsilon of dphi = omega - eps F sin(phi - cpg.adapt.phase), domega = -eps F sin(...), F the leg's load share minus 1/2; 0 = off")
            .unit("1/s")
            .range(limits::ADAPT_GAIN.0, limits::ADAPT_GAIN.1),
        real_parameter("cpg.adapt.phase", |m| &mut m.feedback.adapt_phase)
            .description("the phase of a leg at which its share of the load is meant to peak (mid-stance)")
            .unit("rad")
            .range(limits::PHASE.0, limits::PHASE.1),
        real_parameter("cpg.adapt.frequency_min", |m| &mut m.feedback.frequency_min_hz)
            .description("lower bound of the adapted frequency; with a feedback gain set cpg.frequency must lie within the bounds")
            .unit("Hz")
            .range(limits::ADAPT_FREQUENCY_HZ.0, limits::ADAPT_FREQUENCY_HZ.1),
        real_parameter("cpg.adapt.frequency_max", |m| &mut m.feedback.frequency_max_hz)
            .description("upper bound of the adapted frequency")
            .unit("Hz")
            .range(limits::ADAPT_FREQUENCY_HZ.0, limits::ADAPT_FREQUENCY_HZ.1),
        real_parameter("cpg.load_threshold", |m| &mut m.feedback.load_threshold)
            .description("a foot with at least this load is loaded, an upward crossing a heel strike (re-armed half a cycle later once unloaded); must be > 0")
            .unit("N")
            .range(limits::LOAD_THRESHOLD.0, limits::LOAD_THRESHOLD.1),
        output("cpg.frequency_now", field!(ControllerFmu, frequency_now))
            .description("the CPG's present intrinsic frequency: adapted with cpg.adapt.gain > 0, else cpg.frequency")
            .unit("Hz"),
        Variable::real_field("cpg.heel_strikes", Causality::Output, Variability::Discrete, field!(ControllerFmu, heel_strikes))
            .description("heel strikes the closed loop has counted, both legs (0 with both feedback gains 0)"),
    ]);
    table
}

impl FmuModel for ControllerFmu {
    const MODEL_IDENTIFIER: &'static str = "controller";
    const MODEL_NAME: &'static str = "Exoskeleton impedance controller";
    const DESCRIPTION: &'static str =
        "Phase-dependent impedance control of hips, knees and ankles: coupled leg oscillators, periodic monotone pchip curves, tau = -[k (theta - theta_ref) + b (dtheta - dtheta_ref)]";
    /// 4: the closed loop's settings, foot-load inputs and outputs, and the CPG's feedback state
    /// (`Cpg::feedback`: adapted frequency, pull, arming, refractory time, strike count).
    /// Layout 3 had both legs' curve lanes and their signals in one buffer (`CurveLanes {
    /// curves, n, data, hint, common_window }`) and the set-points as one struct
    /// (`SetPoints`); layout 2 one lane buffer a leg and the signals apart, layout 1 one
    /// vector per lane array.
    const STATE_LAYOUT: u32 = 4;

    fn variables() -> &'static [Variable<Self>] {
        static TABLE: OnceLock<Vec<Variable<ControllerFmu>>> = OnceLock::new();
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
        // No outputs yet: the layer starts them stale, so the first get (in Initialization
        // Mode or after) calls `update_outputs`. Building the curves here would be paid on
        // every `fmi2Reset`, which the optimiser calls before each evaluation.
        ControllerFmu {
            params: ControllerParams::default(),
            cpg: CpgSettings::default(),
            standing: StandingPosture::default(),
            solver_method: SOLVER_EXACT,
            solver_step: 1e-4,
            angle: [0.0; JOINT_COUNT],
            velocity: [0.0; JOINT_COUNT],
            torque: [0.0; JOINT_COUNT],
            phase: [0.0; 2],
            set_points: SetPoints::default(),
            references_current: false,
            feedback: LoadFeedback::default(),
            grf: [0.0; 2],
            frequency_now: 0.0,
            heel_strikes: 0.0,
            controller: None,
        }
    }

    fn initialize(&mut self, _start_time: f64) -> Result<(), ModelError> {
        let controller = self.build()?;
        self.write_outputs(&controller);
        self.controller = Some(controller);
        Ok(())
    }

    const OUTPUTS_UPDATED_ON_READ: bool = true;

    fn update_outputs(&mut self) {
        match &self.controller {
            // After a step: set-points, phases and torques (`write_outputs`, written out
            // here since it would borrow the controller beside the fields it writes).
            Some(controller) if !self.references_current => {
                controller.write_set_points(&mut self.set_points);
                self.phase = Leg::ALL.map(|leg| controller.phase(leg));
                self.frequency_now = controller.frequency_now();
                self.heel_strikes = controller.heel_strikes() as f64;
                self.references_current = true;
                self.write_torques();
            }
            // After a set: only the inputs can have changed (parameters are fixed).
            Some(_) => self.write_torques(),
            // Before initialisation (a get in Initialization Mode): the outputs the present
            // parameters would start from. Invalid parameters leave the outputs as they are;
            // `initialize` will report them.
            None => {
                if let Ok(controller) = self.build() {
                    self.write_outputs(&controller);
                }
            }
        }
    }

    fn do_step(&mut self, _current_time: f64, step_size: f64) -> Result<(), ModelError> {
        let Some(controller) = self.controller.as_mut() else {
            return Err(ModelError::StepFailed(
                "the controller was not initialised".into(),
            ));
        };
        // The layer refuses non-finite inputs, so the loads' check cannot fail here.
        controller
            .step_with_loads(step_size, self.grf)
            .map_err(|error| ModelError::StepFailed(error.to_string()))?;
        self.references_current = false;
        // Validated parameters keep the state finite (the flow is closed-form, RK4 is kept
        // inside its stability region); this only guards against a broken invariant.
        if !controller.is_finite() {
            return Err(ModelError::StepFailed(format!(
                "the controller state turned non-finite over a step of {step_size} s"
            )));
        }
        Ok(())
    }
}

fmi_export::export_fmi2!(ControllerFmu);
fmi_export::export_fmi3!(ControllerFmu);

#[cfg(test)]
mod tests {
    use super::*;

    fn initialize_error(edit: impl FnOnce(&mut ControllerFmu)) -> String {
        let mut fmu = ControllerFmu::new();
        edit(&mut fmu);
        match fmu.initialize(0.0) {
            Err(ModelError::InvalidParameter(message)) => message,
            other => panic!("expected InvalidParameter, got {other:?}"),
        }
    }

    #[test]
    fn initialize_names_the_invalid_variable() {
        assert!(initialize_error(|m| m.cpg.coupling = 2e3).contains("cpg.coupling"));
        assert!(initialize_error(|m| m.cpg.frequency_hz = f64::NAN).contains("cpg.frequency"));
        assert!(initialize_error(|m| m.standing.damping[2] = 41.0).contains("ankle.damping0"));
        assert!(initialize_error(|m| m.solver_method = 7).contains("solver.method"));
        assert!(initialize_error(|m| m.solver_step = 0.0).contains("solver.step"));
        assert!(initialize_error(|m| m.feedback.load_threshold = 0.0).contains("cpg.load_threshold"));
        assert!(initialize_error(|m| m.feedback.reset_gain = 2.0).contains("cpg.reset.gain"));
        let message = initialize_error(|m| *m.params.value_mut(5) = 2.0);
        assert!(message.contains("hip.theta_ref.value[2]"), "{message}");
    }

    #[test]
    fn outputs_before_initialization_reflect_the_parameters() {
        let mut fmu = ControllerFmu::new();
        // What the layer does before the first get (its outputs start stale).
        fmu.update_outputs();
        assert_eq!(fmu.set_points.stiffness, [100.0; JOINT_COUNT]);
        assert_eq!(fmu.phase, [0.0, std::f64::consts::PI]);
        fmu.standing.theta_ref[1] = -0.3;
        fmu.angle[1] = -0.5;
        fmu.update_outputs();
        assert_eq!(fmu.set_points.theta_ref[1], -0.3);
        assert_eq!(fmu.set_points.theta_ref[4], -0.3);
        assert!(fmu.controller.is_none());
        // Knee bent beyond its reference: the exoskeleton straightens it (positive torque).
        assert!(fmu.torque[1] > 0.0);
    }

    #[test]
    fn step_before_initialization_fails_cleanly() {
        let mut fmu = ControllerFmu::new();
        assert!(matches!(
            fmu.do_step(0.0, 1e-3),
            Err(ModelError::StepFailed(_))
        ));
    }
}
