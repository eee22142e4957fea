//! # fmu-controller: the exoskeleton's impedance controller, in plain Rust
//!
//! The controller of SPEC section 3 (the report's Section 3.1), without any FMI: the crate
//! `controller-fmu` wraps it as an FMI 2.0 Co-Simulation FMU.
//!
//! * [`pchip`]: periodic monotone cubic Hermite curves of the gait phase (no overshoot, C1
//!   across φ = 0), one per joint type and quantity: reference angle, stiffness, damping.
//! * [`cpg`]: the two coupled leg oscillators (phase locking at π) and the first-order
//!   filters (Eq. 6) that carry each curve to its joint, starting from the standing posture.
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
        )?;
        Ok(Self { cpg })
    }

    /// Advances the CPG by `dt` seconds (inputs play no part: the CPG is open loop).
    pub fn step(&mut self, dt: f64) {
        self.cpg.step(dt);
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
