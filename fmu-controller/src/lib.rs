//! # fmu-controller: the exoskeleton's impedance controller, in plain Rust
//!
//! The controller of SPEC section 3 (the report's Section 3.1), without any FMI: the crate
//! `controller-fmu` wraps it as an FMI 2.0 Co-Simulation FMU.
//!
//! * [`pchip`]: periodic monotone cubic Hermite curves of the gait phase (no overshoot, C1
//!   across φ = 0), one per joint type and quantity: reference angle, stiffness, damping.
//! * [`cpg`]: the two coupled leg oscillators (phase locking at π) and the first-order
//!   filters (Eq. 6) that carry each curve to its joint, starting from the standing posture;
//!   optionally closed by the foot loads (phase resetting, adaptive frequency:
//!   `docs/closed-loop-cpg.md`).
//! * [`impedance`]: the torque law τ = −[k(θ − θ_ref) + b(θ̇ − θ̇_ref)] with k, b ≥ 0.
//! * [`params`]: the 72 optimised knot coordinates, their names, bounds, defaults and JSON form.
//! * [`normative`]: Winter's normative gait, source of the default reference curves.
//!
//! [`Controller`] puts them together: build it from a [`ControllerConfig`], read
//! [`Controller::torques`] for the present joint angles and velocities, advance it with
//! [`Controller::step`].

pub mod cpg;
pub mod impedance;
pub mod normative;
pub mod params;
pub mod pchip;

use std::f64::consts::{PI, TAU};

use serde::{Deserialize, Serialize};

use cpg::{Cpg, Integrator, Leg, PhaseOscillators};
pub use cpg::{LoadFeedback, StepError};
use impedance::JointReference;
use params::{ControllerParams, Curve, Joint, ParamError, MAX_DAMPING, MAX_STIFFNESS};
use pchip::{PchipError, PeriodicPchip};

/// Knots of one curve closer in phase than this (rad) are merged (see [`pchip`]). At 1 Hz it
/// is 0.16 ms of gait, less than one 1 ms communication step: a coupled simulation cannot
/// tell such knots apart, and merging them bounds every curve slope by 3·range/1e-3.
pub const MIN_KNOT_GAP: f64 = 1e-3;

/// Number of actuated joints (3 per leg).
pub const JOINT_COUNT: usize = 6;

/// The actuated joints in interface order (SPEC 7): slot `leg·3 + joint`.
pub const JOINT_NAMES: [&str; JOINT_COUNT] =
    ["hip_l", "knee_l", "ankle_l", "hip_r", "knee_r", "ankle_r"];

/// Position of (`leg`, `joint`) in the per-joint arrays ([`JOINT_NAMES`] order).
pub const fn joint_slot(leg: Leg, joint: Joint) -> usize {
    leg.index() * 3 + joint.index()
}

/// Allowed ranges of the settings besides the 72 knots; shared with the FMU's min/max.
pub mod limits {
    use std::f64::consts::TAU;
    /// CPG intrinsic frequency f (Hz).
    pub const FREQUENCY_HZ: (f64, f64) = (0.0, 10.0);
    /// Coupling gain K (rad/s): ≥ 0 for anti-phase locking.
    pub const COUPLING: (f64, f64) = (0.0, 1000.0);
    /// Filter convergence factor c (1/s).
    pub const CONVERGENCE: (f64, f64) = (0.0, 1000.0);
    /// Initial phases (rad).
    pub const PHASE: (f64, f64) = (0.0, TAU);
    /// Initial stiffness (N·m/rad).
    pub const STIFFNESS: (f64, f64) = (0.0, super::MAX_STIFFNESS);
    /// Initial damping (N·m·s/rad).
    pub const DAMPING: (f64, f64) = (0.0, super::MAX_DAMPING);
    /// RK4 internal step (s).
    pub const SOLVER_STEP: (f64, f64) = (1e-7, 1.0);
    /// Phase-reset gain κ (1 = full reset).
    pub const RESET_GAIN: (f64, f64) = (0.0, 1.0);
    /// Adaptive-frequency gain ε (1/s); the explicit update of ω stays far inside its
    /// stability limit (ε·h ≪ 1) at any communication step up to 10 ms.
    pub const ADAPT_GAIN: (f64, f64) = (0.0, 100.0);
    /// Bounds of the adapted frequency (Hz): above zero, so that the refractory half period
    /// stays finite.
    pub const ADAPT_FREQUENCY_HZ: (f64, f64) = (0.1, 10.0);
    /// Heel-strike load threshold (N); must also be > 0.
    pub const LOAD_THRESHOLD: (f64, f64) = (0.0, 1e4);
}

/// Settings of the oscillators and filters (SPEC 3.3).
#[derive(Debug, Clone, Copy, PartialEq, Serialize, Deserialize)]
pub struct CpgSettings {
    /// Intrinsic gait frequency f (Hz); the report uses 1 Hz.
    pub frequency_hz: f64,
    /// Coupling gain K (rad/s): the phase difference relaxes to π at rate 2K.
    pub coupling: f64,
    /// Filter convergence factor c (1/s): the start-up transient decays as e^{−ct}. The
    /// default 3 s⁻¹ leaves 5 % after one 1 s cycle, the report's "steady after about one
    /// gait cycle".
    pub convergence: f64,
    /// Initial phase of the left leg (rad); 0 = heel strike.
    pub phase_l0: f64,
    /// Initial phase of the right leg (rad); π = half a cycle after the left.
    pub phase_r0: f64,
}

impl Default for CpgSettings {
    fn default() -> Self {
        Self {
            frequency_hz: 1.0,
            coupling: 1.0,
            convergence: 3.0,
            phase_l0: 0.0,
            phase_r0: PI,
        }
    }
}

/// Initial values y(0) of the filtered signals, per joint type (both legs): the standing posture.
#[derive(Debug, Clone, Copy, PartialEq, Serialize, Deserialize)]
pub struct StandingPosture {
    /// Initial reference angle (rad) of hip, knee, ankle.
    pub theta_ref: [f64; 3],
    /// Initial stiffness (N·m/rad) of hip, knee, ankle.
    pub stiffness: [f64; 3],
    /// Initial damping (N·m·s/rad) of hip, knee, ankle.
    pub damping: [f64; 3],
}

impl Default for StandingPosture {
    /// Upright (all angles 0) with the middle of the default gains.
    fn default() -> Self {
        Self {
            theta_ref: [0.0; 3],
            stiffness: [100.0; 3],
            damping: [5.0; 3],
        }
    }
}

impl StandingPosture {
    /// The initial value of `curve` at `joint`.
    pub fn value(&self, joint: Joint, curve: Curve) -> f64 {
        let table = match curve {
            Curve::ThetaRef => &self.theta_ref,
            Curve::Stiffness => &self.stiffness,
            Curve::Damping => &self.damping,
        };
        table[joint.index()]
    }
}

/// Everything a [`Controller`] is built from.
#[derive(Debug, Clone, PartialEq, Default, Serialize, Deserialize)]
pub struct ControllerConfig {
    pub params: ControllerParams,
    pub cpg: CpgSettings,
    pub standing: StandingPosture,
    pub integrator: Integrator,
    /// Foot-load feedback; the default (gains zero) is open loop. Absent from older files.
    #[serde(default)]
    pub feedback: LoadFeedback,
}

/// Why a controller could not be built. Setting names are the FMU's variable names.
#[derive(Debug, thiserror::Error)]
pub enum ConfigError {
    #[error(transparent)]
    Params(#[from] ParamError),
    #[error("`{name}` = {value} is outside [{min}, {max}]")]
    OutOfRange {
        name: String,
        value: f64,
        min: f64,
        max: f64,
    },
    #[error("curve {joint:?}.{curve:?}: {source}")]
    Curve {
        joint: Joint,
        curve: Curve,
        source: PchipError,
    },
    #[error("`{name}` = {value} must be > 0")]
    NotPositive { name: String, value: f64 },
    #[error("`cpg.adapt.frequency_min` = {min} Hz exceeds `cpg.adapt.frequency_max` = {max} Hz")]
    FrequencyBounds { min: f64, max: f64 },
    #[error(
        "`cpg.frequency` = {frequency} Hz lies outside [`cpg.adapt.frequency_min`, `cpg.adapt.frequency_max`] = [{min}, {max}] Hz, which bound the adapted frequency once a feedback gain is set"
    )]
    FrequencyOutsideAdaptation { frequency: f64, min: f64, max: f64 },
    /// Not reached after [`ControllerConfig::validate`], which checks the same settings.
    #[error(transparent)]
    Cpg(#[from] cpg::CpgError),
}

fn check_range(name: &str, value: f64, (min, max): (f64, f64)) -> Result<(), ConfigError> {
    if value.is_finite() && (min..=max).contains(&value) {
        Ok(())
    } else {
        Err(ConfigError::OutOfRange {
            name: name.to_owned(),
            value,
            min,
            max,
        })
    }
}

impl ControllerConfig {
    /// Checks every value; the error names the variable.
    pub fn validate(&self) -> Result<(), ConfigError> {
        self.params.validate()?;
        let cpg = &self.cpg;
        check_range("cpg.frequency", cpg.frequency_hz, limits::FREQUENCY_HZ)?;
        check_range("cpg.coupling", cpg.coupling, limits::COUPLING)?;
        check_range("cpg.convergence", cpg.convergence, limits::CONVERGENCE)?;
        check_range("cpg.phase_l0", cpg.phase_l0, limits::PHASE)?;
        check_range("cpg.phase_r0", cpg.phase_r0, limits::PHASE)?;
        for joint in Joint::ALL {
            let name = joint.name();
            check_range(
                &format!("{name}.theta_ref0"),
                self.standing.theta_ref[joint.index()],
                joint.angle_range(),
            )?;
            check_range(
                &format!("{name}.stiffness0"),
                self.standing.stiffness[joint.index()],
                limits::STIFFNESS,
            )?;
            check_range(
                &format!("{name}.damping0"),
                self.standing.damping[joint.index()],
                limits::DAMPING,
            )?;
        }
        self.validate_feedback()?;
        if let Integrator::Rk4 { max_step } = self.integrator {
            // Keep RK4 inside its stability region on the real axis (|λ·h| < 2.78) for the
            // filter (λ = −c) and the phase locking (λ = −2K), with margin.
            let fastest_rate = cpg.convergence.max(2.0 * cpg.coupling);
            let stable_step = if fastest_rate > 0.0 {
                RK4_STABLE_RATE_STEP / fastest_rate
            } else {
                f64::INFINITY
            };
            check_range(
                "solver.step",
                max_step,
                (
                    limits::SOLVER_STEP.0,
                    limits::SOLVER_STEP.1.min(stable_step),
                ),
            )?;
        }
        Ok(())
    }
}

impl ControllerConfig {
    /// The feedback settings, checked whether or not a gain is set (a bad value is a mistake
    /// either way); `cpg.frequency` must lie within the adaptation bounds only once one is.
    fn validate_feedback(&self) -> Result<(), ConfigError> {
        let f = &self.feedback;
        check_range("cpg.reset.gain", f.reset_gain, limits::RESET_GAIN)?;
        check_range("cpg.reset.phase", f.reset_phase, limits::PHASE)?;
        check_range("cpg.adapt.gain", f.adapt_gain, limits::ADAPT_GAIN)?;
        check_range("cpg.adapt.phase", f.adapt_phase, limits::PHASE)?;
        check_range("cpg.adapt.frequency_min", f.frequency_min_hz, limits::ADAPT_FREQUENCY_HZ)?;
        check_range("cpg.adapt.frequency_max", f.frequency_max_hz, limits::ADAPT_FREQUENCY_HZ)?;
        check_range("cpg.load_threshold", f.load_threshold, limits::LOAD_THRESHOLD)?;
        if f.load_threshold <= 0.0 {
            return Err(ConfigError::NotPositive { name: "cpg.load_threshold".into(), value: f.load_threshold });
        }
        let (min, max) = (f.frequency_min_hz, f.frequency_max_hz);
        if min > max {
            return Err(ConfigError::FrequencyBounds { min, max });
        }
        let frequency = self.cpg.frequency_hz;
        if f.is_active() && !(min..=max).contains(&frequency) {
            return Err(ConfigError::FrequencyOutsideAdaptation { frequency, min, max });
        }
        Ok(())
    }
}

/// Largest `rate × step` accepted for RK4 (its real-axis stability limit is about 2.785).
pub const RK4_STABLE_RATE_STEP: f64 = 2.0;

/// Curves each leg follows: reference angle, stiffness and damping of each joint.
const CURVE_COUNT: usize = Joint::ALL.len() * 3;

/// Index of the curve of (`joint`, `curve`) inside the CPG.
///
/// By joint, then by quantity. Ordered by quantity instead, each quantity's three joints
/// would be neighbouring lanes, read in pairs by [`Controller::write_set_points`]; but some
/// pairs then straddle two of the 4-lane blocks the step has just stored, which a CPU cannot
/// forward from its store buffer (the likely cause): the exchange (set, get, step) took
/// 112-116 ns against 89 ns in this order, with 14 instructions fewer (Zen 2, 2026-12-18).
const fn curve_index(joint: Joint, curve: Curve) -> usize {
    joint.index() * 3 + curve.index()
}

/// The set-points of all six joints, one array a quantity in [`JOINT_NAMES`] order, with the
/// gains clamped at zero: what the torques are computed from, laid out as the controller
/// FMU's set-point outputs (`repr(C)`), so that it writes them in place.
#[derive(Debug, Clone, Copy, PartialEq, Default, Serialize, Deserialize)]
#[repr(C)]
pub struct SetPoints {
    /// Reference angles θ_ref (rad).
    pub theta_ref: [f64; JOINT_COUNT],
    /// Reference angular velocities θ̇_ref (rad/s).
    pub theta_ref_rate: [f64; JOINT_COUNT],
    /// Stiffnesses k ≥ 0 (N·m/rad).
    pub stiffness: [f64; JOINT_COUNT],
    /// Dampings b ≥ 0 (N·m·s/rad).
    pub damping: [f64; JOINT_COUNT],
}

impl SetPoints {
    /// The set-point of the joint in `slot` ([`JOINT_NAMES`] order).
    #[inline]
    pub fn joint(&self, slot: usize) -> JointReference {
        JointReference {
            theta_ref: self.theta_ref[slot],
            theta_ref_rate: self.theta_ref_rate[slot],
            stiffness: self.stiffness[slot],
            damping: self.damping[slot],
        }
    }

    /// Exoskeleton torques (N·m) for joint `angles` (rad) and `velocities` (rad/s), all in
    /// [`JOINT_NAMES`] order: the impedance law of each joint's set-point.
    #[inline]
    pub fn torques(&self, angles: &[f64; JOINT_COUNT], velocities: &[f64; JOINT_COUNT]) -> [f64; JOINT_COUNT] {
        std::array::from_fn(|slot| self.joint(slot).torque(angles[slot], velocities[slot]))
    }
}

/// The running controller: CPG state and precomputed curves.
///
/// Read back from a serialized state through [`ControllerFields`], which checks the curve
/// count that the set-points index by.
#[derive(Debug, Clone, PartialEq, Serialize, Deserialize)]
#[serde(try_from = "ControllerFields")]
pub struct Controller {
    cpg: Cpg,
}

/// The fields of a serialized [`Controller`].
#[derive(Deserialize)]
struct ControllerFields {
    cpg: Cpg,
}

impl TryFrom<ControllerFields> for Controller {
    type Error = String;

    fn try_from(f: ControllerFields) -> Result<Self, String> {
        if f.cpg.curve_count() != CURVE_COUNT {
            return Err(format!("the controller follows {CURVE_COUNT} curves a leg, the state has {}", f.cpg.curve_count()));
        }
        Ok(Controller { cpg: f.cpg })
    }
}

impl Controller {
    /// Validates `config`, builds the 9 curves and starts the CPG at its initial state.
    pub fn new(config: &ControllerConfig) -> Result<Self, ConfigError> {
        config.validate()?;
        let mut curves = Vec::with_capacity(9);
        let mut initial = Vec::with_capacity(9);
        for joint in Joint::ALL {
            for curve in Curve::ALL {
                let knots = config.params.knots(joint, curve);
                let pchip = PeriodicPchip::new(&knots, TAU, MIN_KNOT_GAP).map_err(|source| {
                    ConfigError::Curve {
                        joint,
                        curve,
                        source,
                    }
                })?;
                debug_assert_eq!(curves.len(), curve_index(joint, curve));
                curves.push(pchip);
                initial.push(config.standing.value(joint, curve));
            }
        }
        let oscillators = PhaseOscillators {
            frequency_hz: config.cpg.frequency_hz,
            coupling: config.cpg.coupling,
        };
        let cpg = Cpg::new(
            oscillators,
            config.cpg.convergence,
            config.integrator,
            curves,
            [config.cpg.phase_l0, config.cpg.phase_r0],
            &initial,
        )?
        .with_feedback(config.feedback)?;
        Ok(Self { cpg })
    }

    /// Advances the CPG by `dt` seconds. Open loop the inputs play no part; with feedback the
    /// feet count as unloaded ([`Self::step_with_loads`] with zero loads).
    pub fn step(&mut self, dt: f64) {
        self.cpg.step(dt);
    }

    /// Advances the CPG by `dt` seconds with the vertical foot loads `loads` (N, `[left,
    /// right]`: the body's `grf_l.y`, `grf_r.y`) held over the step. Open loop (all feedback
    /// gains zero) the loads play no part: [`Self::step`], bit for bit. With feedback a
    /// non-finite load is refused and the step not taken.
    pub fn step_with_loads(&mut self, dt: f64, loads: [f64; 2]) -> Result<(), StepError> {
        self.cpg.step_with_loads(dt, loads)
    }

    /// Whether foot-load feedback acts (a feedback gain is set).
    pub fn has_feedback(&self) -> bool {
        self.cpg.has_feedback()
    }

    /// The CPG's present intrinsic frequency (Hz): adapted with feedback, else `cpg.frequency`.
    pub fn frequency_now(&self) -> f64 {
        self.cpg.frequency_now()
    }

    /// Heel strikes counted by the feedback, both legs (0 in open loop).
    pub fn heel_strikes(&self) -> u64 {
        self.cpg.heel_strikes()
    }

    /// Whether the CPG state (phases, rates, filtered signals) is finite.
    pub fn is_finite(&self) -> bool {
        self.cpg.is_finite()
    }

    /// Gait phase of `leg` in `[0, 2π)` (rad).
    pub fn phase(&self, leg: Leg) -> f64 {
        self.cpg.phase(leg)
    }

    /// The curve of (`joint`, `curve`), shared by both legs.
    pub fn curve(&self, joint: Joint, curve: Curve) -> &PeriodicPchip {
        self.cpg.curve(curve_index(joint, curve))
    }

    /// The present set-points of all six joints, gains clamped at 0.
    pub fn set_points(&self) -> SetPoints {
        let mut set_points = SetPoints::default();
        self.write_set_points(&mut set_points);
        set_points
    }

    /// Writes the present set-points into `out`: [`Self::set_points`] for a caller that keeps
    /// them in place (the FMU's outputs).
    #[inline]
    pub fn write_set_points(&self, out: &mut SetPoints) {
        let rates = self.cpg.phase_rates();
        for leg in Leg::ALL {
            // Cut to the curve count, so that the reads below need no bounds check each.
            let now = self.cpg.leg_now(leg, rates[leg.index()]).first(CURVE_COUNT);
            for joint in Joint::ALL {
                let slot = joint_slot(leg, joint);
                let (theta_ref, theta_ref_rate) = now.signal_and_rate(curve_index(joint, Curve::ThetaRef));
                let gains = JointReference::new(
                    theta_ref,
                    theta_ref_rate,
                    now.signal(curve_index(joint, Curve::Stiffness)),
                    now.signal(curve_index(joint, Curve::Damping)),
                );
                out.theta_ref[slot] = gains.theta_ref;
                out.theta_ref_rate[slot] = gains.theta_ref_rate;
                out.stiffness[slot] = gains.stiffness;
                out.damping[slot] = gains.damping;
            }
        }
    }

    /// The present set-points of all six joints ([`JOINT_NAMES`] order), gains clamped at 0.
    pub fn references(&self) -> [JointReference; JOINT_COUNT] {
        let set_points = self.set_points();
        std::array::from_fn(|slot| set_points.joint(slot))
    }

    /// Exoskeleton torques (N·m) for joint `angles` (rad) and `velocities` (rad/s), all in
    /// [`JOINT_NAMES`] order.
    pub fn torques(
        &self,
        angles: &[f64; JOINT_COUNT],
        velocities: &[f64; JOINT_COUNT],
    ) -> [f64; JOINT_COUNT] {
        self.set_points().torques(angles, velocities)
    }
}

#[cfg(test)]
mod tests {
    use super::*;
    use proptest::prelude::*;

    fn run(controller: &mut Controller, seconds: f64, dt: f64, mut each: impl FnMut(&Controller)) {
        let steps = (seconds / dt).round() as usize;
        for _ in 0..steps {
            controller.step(dt);
            each(controller);
        }
    }

    #[test]
    fn default_controller_starts_standing_and_settles_on_the_curves_half_a_cycle_apart() {
        let config = ControllerConfig::default();
        let mut controller = Controller::new(&config).unwrap();
        for (slot, reference) in controller.references().iter().enumerate() {
            let joint = Joint::ALL[slot % 3];
            assert_eq!(
                reference.theta_ref,
                config.standing.value(joint, Curve::ThetaRef)
            );
            assert_eq!(
                reference.stiffness,
                config.standing.value(joint, Curve::Stiffness)
            );
            assert_eq!(
                reference.damping,
                config.standing.value(joint, Curve::Damping)
            );
        }
        run(&mut controller, 5.0, 1e-3, |_| {});
        // e^{−3·5} ≈ 3e-7 of the start-up offset is left.
        let [left, right] = [controller.phase(Leg::Left), controller.phase(Leg::Right)];
        assert!((pchip::wrap_phase(right - left, TAU) - PI).abs() < 1e-9);
        let references = controller.references();
        for leg in Leg::ALL {
            for joint in Joint::ALL {
                let reference = references[joint_slot(leg, joint)];
                let phase = controller.phase(leg);
                let theta = controller.curve(joint, Curve::ThetaRef).value(phase);
                let k = controller.curve(joint, Curve::Stiffness).value(phase);
                assert!(
                    (reference.theta_ref - theta).abs() < 1e-5,
                    "{leg:?} {joint:?}"
                );
                assert!((reference.stiffness - k).abs() < 1e-3, "{leg:?} {joint:?}");
            }
        }
    }

    #[test]
    fn torques_follow_the_impedance_law_of_the_references() {
        let mut controller = Controller::new(&ControllerConfig::default()).unwrap();
        controller.step(0.37);
        let angles = [0.1, -0.3, 0.05, -0.2, -0.6, -0.1];
        let velocities = [1.0, -2.0, 0.5, -1.0, 3.0, 0.0];
        let torques = controller.torques(&angles, &velocities);
        for (slot, r) in controller.references().iter().enumerate() {
            let expected = -(r.stiffness * (angles[slot] - r.theta_ref)
                + r.damping * (velocities[slot] - r.theta_ref_rate));
            assert_eq!(torques[slot], expected);
            assert!(r.stiffness > 0.0 && r.damping > 0.0);
        }
    }

    /// A state of a CPG with another curve count than the controller's (its set-points read
    /// 9 a leg) is refused when it is read.
    #[test]
    fn controller_states_with_another_curve_count_are_refused() {
        let controller = Controller::new(&ControllerConfig::default()).unwrap();
        let json = serde_json::to_value(&controller).unwrap();
        assert_eq!(serde_json::from_value::<Controller>(json.clone()).unwrap(), controller);
        let oscillators = cpg::PhaseOscillators { frequency_hz: 1.0, coupling: 1.0 };
        let curve = PeriodicPchip::new(&[(0.0, 1.0), (2.0, 3.0)], TAU, MIN_KNOT_GAP).unwrap();
        let smaller = Cpg::new(oscillators, 3.0, Integrator::ExactFlow, vec![curve], [0.0, PI], &[1.0]).unwrap();
        let mut edited = json;
        edited["cpg"] = serde_json::to_value(&smaller).unwrap();
        let error = serde_json::from_value::<Controller>(edited).unwrap_err().to_string();
        assert!(error.contains("9 curves a leg, the state has 1"), "{error}");
    }

    #[test]
    fn invalid_settings_are_reported_by_their_fmu_name() {
        let mut config = ControllerConfig::default();
        config.cpg.coupling = -1.0;
        let error = Controller::new(&config).unwrap_err();
        assert!(error.to_string().contains("cpg.coupling"), "{error}");

        let mut config = ControllerConfig::default();
        config.standing.theta_ref[Joint::Knee.index()] = 0.5;
        let error = Controller::new(&config).unwrap_err();
        assert!(error.to_string().contains("knee.theta_ref0"), "{error}");

        let mut config = ControllerConfig::default();
        *config.params.value_mut(40) = 1e3;
        let error = Controller::new(&config).unwrap_err();
        assert!(error.to_string().contains(&params::names()[40]), "{error}");

        // RK4 outside its stability region for c = 3 1/s: a 1 s internal step.
        let mut config = ControllerConfig {
            integrator: Integrator::Rk4 { max_step: 1.0 },
            ..ControllerConfig::default()
        };
        let error = Controller::new(&config).unwrap_err();
        assert!(error.to_string().contains("solver.step"), "{error}");
        config.integrator = Integrator::Rk4 { max_step: 1e-3 };
        assert!(Controller::new(&config).is_ok());
    }

    /// All feedback gains zero (the default), whatever the other feedback settings: the
    /// controller fed loads (random, up to 3 kN, some negative or non-finite) gives the
    /// open-loop set-points and phases bit for bit over a 20 s run.
    #[test]
    fn zero_feedback_gains_reproduce_the_open_loop_controller_bit_for_bit() {
        let feedback = LoadFeedback { load_threshold: 5.0, reset_phase: 2.0, frequency_max_hz: 9.0, ..LoadFeedback::default() };
        let config = ControllerConfig { feedback, ..ControllerConfig::default() };
        let mut open = Controller::new(&ControllerConfig::default()).unwrap();
        let mut fed = Controller::new(&config).unwrap();
        assert!(!fed.has_feedback());
        let bits = |c: &Controller| {
            let s = c.set_points();
            let values = [s.theta_ref, s.theta_ref_rate, s.stiffness, s.damping].concat();
            values.into_iter().chain(Leg::ALL.map(|leg| c.phase(leg))).map(f64::to_bits).collect::<Vec<_>>()
        };
        let mut seed = 0x5eed_u64;
        for k in 0..20_000 {
            seed ^= seed << 13;
            seed ^= seed >> 7;
            seed ^= seed << 17;
            let load = |shift: u32| ((seed >> shift) % 3000) as f64 - 100.0;
            let loads = if k % 997 == 0 { [f64::NAN, f64::INFINITY] } else { [load(3), load(23)] };
            open.step(1e-3);
            fed.step_with_loads(1e-3, loads).unwrap();
            assert_eq!(bits(&fed), bits(&open), "step {k}");
        }
        assert_eq!((fed.frequency_now(), fed.heel_strikes()), (config.cpg.frequency_hz, 0));
    }

    /// With a reset gain, a walker's loads (left heel strike 0.3 rad of phase late, each cycle)
    /// are struck on: the set-points stay finite and the gains non-negative, and the left leg's
    /// phase at each strike tends to the target.
    #[test]
    fn phase_resetting_aligns_the_strikes_of_a_steady_gait() {
        let feedback = LoadFeedback { reset_gain: 0.5, ..LoadFeedback::default() };
        let mut controller = Controller::new(&ControllerConfig { feedback, ..ControllerConfig::default() }).unwrap();
        let h = 1e-3;
        // The walker's heel strikes lag the CPG's phase 0 by 0.3 rad at 1 Hz.
        let lag = 0.3 / TAU;
        let mut errors = Vec::new();
        let mut left_before = 0.0;
        for k in 0..10_000 {
            let t = k as f64 * h;
            let stance = |cycle: f64| if (cycle - lag).rem_euclid(1.0) < 0.6 { 700.0 } else { 0.0 };
            let loads = [stance(t), stance(t + 0.5)];
            let phase_before = controller.phase(Leg::Left);
            controller.step_with_loads(h, loads).unwrap();
            if loads[0] > left_before {
                // The left heel strike: the phase it came at, off the target 0.
                errors.push(pchip::wrap_phase(phase_before + PI, TAU) - PI);
            }
            left_before = loads[0];
            assert!(controller.references().iter().all(|r| r.stiffness >= 0.0 && r.damping >= 0.0 && r.theta_ref.is_finite()));
        }
        // The first strike (after 0.3 rad) is the walker's own; κ = 0.5 halves the lag at
        // every strike, less what the coupling gives back to the other leg.
        assert!(controller.heel_strikes() >= 18 && errors.len() >= 9, "{} strikes, {errors:?}", controller.heel_strikes());
        // Each cycle's lag about 0.53 of the last: (1 − κ) and what the other leg's strike adds.
        assert!((errors[0] - 0.3).abs() < 0.01, "{errors:?}");
        assert!(errors.windows(2).all(|pair| pair[1] > 0.0 && pair[1] < 0.6 * pair[0]), "{errors:?}");
        assert!(errors[errors.len() - 1] < 0.002, "{errors:?}");
    }

    #[test]
    fn invalid_feedback_settings_are_reported_by_their_fmu_name() {
        let error = |edit: &dyn Fn(&mut ControllerConfig)| {
            let mut config = ControllerConfig::default();
            edit(&mut config);
            Controller::new(&config).unwrap_err().to_string()
        };
        for (edit, name) in [
            (&(|c: &mut ControllerConfig| c.feedback.reset_gain = -0.1) as &dyn Fn(&mut ControllerConfig), "cpg.reset.gain"),
            (&|c| c.feedback.reset_gain = 1.5, "cpg.reset.gain"),
            (&|c| c.feedback.reset_gain = f64::NAN, "cpg.reset.gain"),
            (&|c| c.feedback.adapt_gain = -1.0, "cpg.adapt.gain"),
            (&|c| c.feedback.adapt_gain = f64::NAN, "cpg.adapt.gain"),
            (&|c| c.feedback.reset_phase = 7.0, "cpg.reset.phase"),
            (&|c| c.feedback.adapt_phase = -1.0, "cpg.adapt.phase"),
            (&|c| c.feedback.load_threshold = 0.0, "cpg.load_threshold"),
            (&|c| c.feedback.load_threshold = -5.0, "cpg.load_threshold"),
            (&|c| c.feedback.frequency_min_hz = 0.0, "cpg.adapt.frequency_min"),
            (&|c| c.feedback.frequency_max_hz = f64::INFINITY, "cpg.adapt.frequency_max"),
            (&|c| c.feedback.frequency_min_hz = 1.5, "cpg.adapt.frequency_max"),
        ] {
            let message = error(edit);
            assert!(message.contains(name), "{name}: {message}");
        }
        assert!(error(&|c| c.feedback.load_threshold = 0.0).contains("must be > 0"));
        // A frequency outside the adaptation bounds is fine open loop, refused with feedback.
        let fast = |c: &mut ControllerConfig| c.cpg.frequency_hz = 2.0;
        let mut config = ControllerConfig::default();
        fast(&mut config);
        assert!(Controller::new(&config).is_ok());
        let message = error(&|c| {
            fast(c);
            c.feedback.adapt_gain = 1.0;
        });
        assert!(message.contains("cpg.frequency") && message.contains("cpg.adapt.frequency_max"), "{message}");
    }

    /// Any parameter set within the bounds, any standing values and CPG settings in a wide
    /// band: the controller's gains never go negative (the raw filter can: see the cpg tests).
    fn configs() -> impl Strategy<Value = ControllerConfig> {
        let flat = params::bounds().map(|(lo, hi)| lo..=hi).to_vec();
        (
            flat,
            prop::array::uniform3(0.0..=MAX_STIFFNESS),
            prop::array::uniform3(0.0..=MAX_DAMPING),
            (0.2..3.0f64, 0.0..10.0f64, 0.0..50.0f64, 0.0..TAU, 0.0..TAU),
        )
            .prop_map(
                |(
                    flat,
                    stiffness,
                    damping,
                    (frequency_hz, coupling, convergence, phase_l0, phase_r0),
                )| {
                    ControllerConfig {
                        params: ControllerParams::from_flat(&flat).unwrap_or_default(),
                        cpg: CpgSettings {
                            frequency_hz,
                            coupling,
                            convergence,
                            phase_l0,
                            phase_r0,
                        },
                        standing: StandingPosture {
                            theta_ref: [0.0; 3],
                            stiffness,
                            damping,
                        },
                        integrator: Integrator::ExactFlow,
                        feedback: LoadFeedback::default(),
                    }
                },
            )
    }

    proptest! {
        #![proptest_config(ProptestConfig { cases: 48, ..ProptestConfig::default() })]

        #[test]
        fn gains_are_never_negative_and_signals_stay_finite(config in configs()) {
            prop_assert!(config.params.validate().is_ok());
            let mut controller = Controller::new(&config).unwrap();
            let mut worst = f64::INFINITY;
            run(&mut controller, 3.0, 1e-3, |c| {
                for r in c.references() {
                    worst = worst.min(r.stiffness).min(r.damping);
                    assert!(r.theta_ref.is_finite() && r.theta_ref_rate.is_finite());
                }
            });
            prop_assert!(worst >= 0.0, "negative gain {}", worst);
        }
    }
}
