//! Open-loop central pattern generator (SPEC 3.3, the report's Eq. 6-7).
//!
//! Two phase oscillators, one per leg, coupled so that their phase difference locks at π:
//!
//! ```text
//! φ̇_L = ω + K·sin(φ_R − φ_L − π),   φ̇_R = ω + K·sin(φ_L − φ_R + π),   ω = 2π·f
//! ```
//!
//! Each leg drives the same set of periodic curves (the right leg half a cycle later, by the
//! locking). Every curve value reaches its joint through the first-order filter of Eq. 6,
//!
//! ```text
//! ẏ = c·(curve(φ) − y) + curve′(φ)·φ̇
//! ```
//!
//! which starts `y` from its standing value and lets it converge on the curve.
//!
//! # Closed-form flow
//!
//! Both equations can be solved exactly, which is the default integrator
//! ([`Integrator::ExactFlow`]): exact for any step, with no step-size parameter to get wrong.
//!
//! * The sum `σ = φ_L + φ_R` obeys `σ̇ = 2ω`; the difference `ψ = φ_R − φ_L` obeys
//!   `ψ̇ = 2K·sin ψ`, whose solution is `tan(ψ(t)/2) = tan(ψ(0)/2)·e^{2Kt}`: for `K > 0`,
//!   `ψ = π` attracts every start except the unstable in-phase state `ψ = 0`. The CPG carries
//!   `cot(ψ/2)`, which the flow just scales by `e^{−2Kt}`, so a step costs one `atan` and the
//!   phase rates `ω ∓ K·sin ψ` follow from `sin ψ = 2q/(1 + q²)` without trigonometry.
//! * The filter error `e = y − curve(φ)` obeys `ė = −c·e`, so
//!   `y(t) = curve(φ(t)) + (y(0) − curve(φ(0)))·e^{−ct}`: the signal is the curve plus a
//!   decaying offset, whatever the curve's steepness.
//!
//! [`Integrator::Rk4`] integrates the same equations with the classical fourth-order
//! Runge-Kutta method at a fixed internal step, sub-stepping each communication step; it is
//! kept as the literal reading of the report and as a cross-check of the closed form.
//!
//! # Foot-load feedback (closed loop)
//!
//! With a [`LoadFeedback`] whose gains are not both zero ([`Cpg::with_feedback`]), the foot
//! loads given to [`Cpg::step_with_loads`] shape the oscillators: phase resetting at heel
//! strike and an adaptive frequency (Righetti, Buchli and Ijspeert 2006), specified in
//! `docs/closed-loop-cpg.md`. Both act through the same two flows above: a reset is a jump of
//! one leg's phase between steps (the signals `y` stay where they are, their offsets from the
//! curves absorb the jump), and the adaptive terms are rates held over a step (`ω` and a pull
//! common to both legs), so the closed form stays exact between events. Without feedback
//! (the default) none of it runs: the open-loop step is the same code as before.
//!
//! # Non-negativity of filtered gains
//!
//! The closed form shows that the filter does *not* preserve the sign of its inputs on its
//! own: with `y(0) = 0` and a curve that starts at 400 and falls to 0, the offset `−400·e^{−ct}`
//! drives `y` below zero. Callers that need `k, b ≥ 0` must clamp (the controller does).

use serde::{Deserialize, Serialize};
use std::f64::consts::{PI, TAU};

use crate::pchip::{wrap_phase, PeriodicPchip, WindowCoefficients};

/// One of the two legs. `Left` is index 0, `Right` index 1 in every per-leg array.
#[derive(Debug, Clone, Copy, PartialEq, Eq, Hash, Serialize, Deserialize)]
pub enum Leg {
    Left,
    Right,
}

impl Leg {
    pub const ALL: [Leg; 2] = [Leg::Left, Leg::Right];

    /// Index into per-leg arrays.
    pub const fn index(self) -> usize {
        match self {
            Leg::Left => 0,
            Leg::Right => 1,
        }
    }

    /// The suffix used in variable names (`l`, `r`).
    pub const fn suffix(self) -> &'static str {
        match self {
            Leg::Left => "l",
            Leg::Right => "r",
        }
    }
}

/// How [`Cpg::step`] advances the state.
#[derive(Debug, Clone, Copy, PartialEq, Default, Serialize, Deserialize)]
pub enum Integrator {
    /// The closed-form solution (see the module documentation); exact for any step.
    #[default]
    ExactFlow,
    /// Classical RK4 with internal steps of at most `max_step` seconds.
    Rk4 { max_step: f64 },
}

/// The two coupled leg oscillators.
#[derive(Debug, Clone, Copy, PartialEq, Serialize, Deserialize)]
pub struct PhaseOscillators {
    /// Intrinsic gait frequency f (Hz); ω = 2π·f.
    pub frequency_hz: f64,
    /// Coupling gain K (rad/s); K > 0 locks the legs in anti-phase, at rate 2K.
    pub coupling: f64,
}

impl PhaseOscillators {
    /// Intrinsic angular frequency ω (rad/s).
    pub fn angular_frequency(&self) -> f64 {
        TAU * self.frequency_hz
    }

    /// Phase rates `[φ̇_L, φ̇_R]` (rad/s) at phases `[φ_L, φ_R]`.
    #[inline]
    pub fn rates(&self, phases: [f64; 2]) -> [f64; 2] {
        self.rates_at(self.angular_frequency(), phases)
    }

    /// [`Self::rates`] with the common rate `omega` (rad/s) in place of `ω = 2π·f`: the
    /// closed loop's adapted frequency plus its pull.
    #[inline]
    pub fn rates_at(&self, omega: f64, phases: [f64; 2]) -> [f64; 2] {
        let [left, right] = phases;
        [
            omega + self.coupling * (right - left - PI).sin(),
            omega + self.coupling * (left - right + PI).sin(),
        ]
    }

    /// Exact phases after `dt` seconds from `phases` (not wrapped). Needs `coupling ≥ 0`.
    pub fn advance_exact(&self, phases: [f64; 2], dt: f64) -> [f64; 2] {
        let [left, right] = phases;
        let difference = wrap_phase(right - left, TAU);
        // ψ/2 ∈ [0, π): tan(ψ/2) grows by e^{2K·dt}. Written with the decaying factor so that
        // it underflows to 0 (ψ → π) rather than overflowing; ψ = 0 stays 0.
        let half = 0.5 * difference;
        let new_half = half
            .sin()
            .atan2(half.cos() * (-2.0 * self.coupling * dt).exp());
        let change = 2.0 * new_half - difference;
        let drift = self.angular_frequency() * dt;
        [left + drift - 0.5 * change, right + drift + 0.5 * change]
    }
}

/// Why a CPG could not be built.
#[derive(Debug, Clone, PartialEq, thiserror::Error)]
pub enum CpgError {
    #[error("the number of initial signal values ({initial}) differs from the number of curves ({curves})")]
    SignalCount { curves: usize, initial: usize },
    #[error("{name} = {value} is invalid: {reason}")]
    InvalidSetting {
        name: &'static str,
        value: f64,
        reason: &'static str,
    },
}

/// Why a closed-loop step could not run; it changed nothing.
#[derive(Debug, Clone, PartialEq, thiserror::Error)]
pub enum StepError {
    #[error("foot load `grf_{leg}.y` = {value} N is not finite")]
    NonFiniteLoad { leg: &'static str, value: f64 },
}

/// Foot-load feedback on the oscillators (`docs/closed-loop-cpg.md`): phase resetting at heel
/// strike and an adaptive frequency. With both gains zero ([`Self::is_active`] false) the CPG
/// is open loop, the other settings play no part.
#[derive(Debug, Clone, Copy, PartialEq, Serialize, Deserialize)]
pub struct LoadFeedback {
    /// Reset gain κ ∈ [0, 1]: at a heel strike the leg's phase moves by κ·wrap(φ* − φ), 1 a
    /// full reset onto φ*.
    pub reset_gain: f64,
    /// φ* (rad): the phase a leg's heel strike is meant to come at. 0 is heel strike in the
    /// curves' convention (Winter's cycle, 0 % = heel strike).
    pub reset_phase: f64,
    /// Adaptive-frequency gain ε ≥ 0 (1/s, Righetti et al.'s ε: rad/s of pull and rad/s² of
    /// frequency change per unit of the dimensionless teaching signal).
    pub adapt_gain: f64,
    /// φ_F (rad): the phase of a leg at which its share of the load is meant to peak; the pull
    /// vanishes on average when it does. Default 0.6π, mid-stance of a stance from 0 to 60 %.
    pub adapt_phase: f64,
    /// Bounds of the adapted frequency (Hz); the start frequency must lie within them.
    pub frequency_min_hz: f64,
    pub frequency_max_hz: f64,
    /// N_th (N): a foot with at least this vertical load is loaded; an upward crossing is a heel
    /// strike. It also floors the load sum the teaching signal is normalised by.
    pub load_threshold: f64,
}

/// [`LoadFeedback::adapt_phase`]'s default (rad): 30 % of the cycle, mid-stance.
pub const DEFAULT_ADAPT_PHASE: f64 = 0.6 * PI;

/// A leg's heel strike re-arms this fraction of a period (at the present ω) after its last
/// one, so that contact chatter does not count as strikes; half a cycle is shorter than any
/// stride and longer than any bounce of the foot.
pub const REFRACTORY_CYCLES: f64 = 0.5;

impl Default for LoadFeedback {
    /// Open loop: both gains zero; the others as documented, for when a gain is set.
    fn default() -> Self {
        Self {
            reset_gain: 0.0,
            reset_phase: 0.0,
            adapt_gain: 0.0,
            adapt_phase: DEFAULT_ADAPT_PHASE,
            frequency_min_hz: 0.5,
            frequency_max_hz: 1.3,
            load_threshold: 50.0,
        }
    }
}

impl LoadFeedback {
    /// Whether any feedback acts (a gain is not zero).
    pub fn is_active(&self) -> bool {
        self.reset_gain != 0.0 || self.adapt_gain != 0.0
    }
}

/// The settings every closed-loop step relies on (the controller's `validate` checks the same
/// with the FMU's names and ranges): gains finite, κ ∈ [0, 1], ε ≥ 0, finite phases, a positive
/// threshold, 0 < f_min ≤ f ≤ f_max finite.
fn check_feedback(feedback: &LoadFeedback, frequency_hz: f64) -> Result<(), CpgError> {
    let f = feedback;
    check("reset_gain", f.reset_gain, (0.0..=1.0).contains(&f.reset_gain), "must be in [0, 1]")?;
    check("adapt_gain", f.adapt_gain, f.adapt_gain.is_finite() && f.adapt_gain >= 0.0, "must be finite and ≥ 0")?;
    check("reset_phase", f.reset_phase, f.reset_phase.is_finite(), "must be finite")?;
    check("adapt_phase", f.adapt_phase, f.adapt_phase.is_finite(), "must be finite")?;
    check("load_threshold", f.load_threshold, f.load_threshold.is_finite() && f.load_threshold > 0.0, "must be finite and > 0")?;
    let (lo, hi) = (f.frequency_min_hz, f.frequency_max_hz);
    check("frequency_min", lo, lo.is_finite() && lo > 0.0, "must be finite and > 0")?;
    check("frequency_max", hi, hi.is_finite() && hi >= lo, "must be finite and ≥ frequency_min")?;
    check("frequency", frequency_hz, (lo..=hi).contains(&frequency_hz), "must lie within [frequency_min, frequency_max] with feedback on")
}

/// The closed loop's state besides the phases and signals (`docs/closed-loop-cpg.md`).
#[derive(Debug, Clone, Copy, PartialEq, Serialize, Deserialize)]
struct FeedbackState {
    settings: LoadFeedback,
    /// The adapted frequency f (Hz), ω = 2π·f, in `[f_min, f_max]`. Kept in Hz, as the open
    /// loop's `cpg.frequency`, so that an unadapted ω is the open loop's to the bit.
    frequency_hz: f64,
    /// The pull `p` (rad/s) of the last step, common to both legs.
    pull: f64,
    /// Per leg: seen unloaded since its last strike (a strike needs an upward crossing; both
    /// start disarmed, so the loads of the standing start are not strikes).
    armed: [bool; 2],
    /// Per leg: seconds left of the refractory period after its last strike.
    refractory: [f64; 2],
    /// Heel strikes counted (both legs), whether or not κ moved a phase.
    strikes: u64,
}

impl FeedbackState {
    fn new(settings: LoadFeedback, frequency_hz: f64) -> Self {
        Self { settings, frequency_hz, pull: 0.0, armed: [false; 2], refractory: [0.0; 2], strikes: 0 }
    }

    /// Refuses a state (read back) that no step can continue from.
    fn check(&self, frequency_hz: f64) -> Result<(), String> {
        check_feedback(&self.settings, frequency_hz).map_err(|e| e.to_string())?;
        let (lo, hi) = (self.settings.frequency_min_hz, self.settings.frequency_max_hz);
        let finite = self.pull.is_finite() && self.refractory.iter().all(|r| r.is_finite() && *r >= 0.0);
        if !((lo..=hi).contains(&self.frequency_hz) && finite) {
            return Err(format!(
                "feedback state: frequency {} Hz (bounds [{lo}, {hi}]), pull {} rad/s, refractory {:?} s must be finite, the frequency within its bounds",
                self.frequency_hz, self.pull, self.refractory
            ));
        }
        Ok(())
    }
}

/// `target − phase` wrapped into `[−π, π)` (rad): the shortest signed move onto `target`.
#[inline]
fn phase_error(target: f64, phase: f64) -> f64 {
    wrap_phase(target - phase + PI, TAU) - PI
}

/// The oscillators, the shared curves and each leg's filtered signals.
///
/// Read back from a serialized state through [`CpgFields`], which checks that the lanes fit
/// the curves.
#[derive(Debug, Clone, PartialEq, Serialize, Deserialize)]
#[serde(try_from = "CpgFields")]
pub struct Cpg {
    oscillators: PhaseOscillators,
    /// Filter convergence factor c (1/s).
    convergence: f64,
    integrator: Integrator,
    /// Curves of the phase, shared by both legs.
    curves: Vec<PeriodicPchip>,
    /// `[φ_L, φ_R]`, wrapped into `[0, 2π)` after every step.
    phases: [f64; 2],
    /// Each leg's filtered signal `y` of each curve, and each curve at the leg's present
    /// phase: evaluated once per step, then shared by the outputs and the next exact step.
    lanes: CurveLanes,
    /// Phase rates `[φ̇_L, φ̇_R]` (rad/s) at the present phases, computed once per step.
    rates_now: [f64; 2],
    /// `cot(ψ/2)` of the phase difference `ψ = φ_R − φ_L ∈ [0, 2π)`, the quantity the locking
    /// flow simply scales: `cot(ψ(t)/2) = cot(ψ(0)/2)·e^{−2Kt}` (+∞ at the in-phase state).
    /// Carried by the exact flow so that a step needs one `atan` and no other trigonometry.
    #[serde(with = "non_finite_as_text")]
    lock_cotangent: f64,
    /// The decay factors of the last few step sizes, reused while the master keeps its step.
    decay: DecayCache,
    /// The closed loop's state; `None`: open loop, the loads play no part.
    #[serde(default)]
    feedback: Option<FeedbackState>,
    /// RK4's stage buffers, kept between steps so that a step allocates nothing.
    #[serde(skip)]
    rk4_work: Rk4Scratch,
}

/// The fields of a serialized [`Cpg`], checked before they become one.
#[derive(Deserialize)]
struct CpgFields {
    oscillators: PhaseOscillators,
    convergence: f64,
    integrator: Integrator,
    curves: Vec<PeriodicPchip>,
    phases: [f64; 2],
    lanes: CurveLanes,
    rates_now: [f64; 2],
    #[serde(with = "non_finite_as_text")]
    lock_cotangent: f64,
    decay: DecayCache,
    #[serde(default)]
    feedback: Option<FeedbackState>,
}

impl TryFrom<CpgFields> for Cpg {
    type Error = String;

    /// Refuses settings a step cannot run with and lanes that do not fit the curves (every
    /// step indexes them by the curve count), and rebuilds what the lanes copy or derive from
    /// the curves and their shape (each lane's side and window coefficients, the padding, each
    /// leg's common window) rather than trust it: only the signals, the curve values and
    /// slopes at the present phases, and the window hints are state.
    fn try_from(f: CpgFields) -> Result<Self, String> {
        check_settings(&f.oscillators, f.convergence, f.integrator).map_err(|e| e.to_string())?;
        if let Some(feedback) = &f.feedback {
            feedback.check(f.oscillators.frequency_hz)?;
        }
        if !(f.phases.iter().chain(&f.rates_now).all(|x| x.is_finite()) && f.phases.iter().all(|p| (0.0..TAU).contains(p))) {
            return Err(format!("phases {:?} and rates {:?} must be finite, the phases in [0, 2π)", f.phases, f.rates_now));
        }
        let lanes = &f.lanes;
        if lanes.curves != f.curves.len() {
            return Err(format!("the lanes are for {} curves a leg, the CPG has {}", lanes.curves, f.curves.len()));
        }
        let n = (2 * lanes.curves).div_ceil(LANE_BLOCK) * LANE_BLOCK;
        if lanes.n != n || lanes.data.len() != Lane::COUNT * n {
            return Err(format!(
                "{} lanes with {} lane values do not fit {} curves a leg ({n} lanes, {} values)",
                lanes.n,
                lanes.data.len(),
                lanes.curves,
                Lane::COUNT * n
            ));
        }
        if lanes.hint.len() != 2 * lanes.curves {
            return Err(format!("{} window hints for {} curve lanes", lanes.hint.len(), 2 * lanes.curves));
        }
        let mut lanes = f.lanes;
        lanes.rebuild_copies(&f.curves);
        Ok(Cpg {
            oscillators: f.oscillators,
            convergence: f.convergence,
            integrator: f.integrator,
            curves: f.curves,
            phases: f.phases,
            lanes,
            rates_now: f.rates_now,
            lock_cotangent: f.lock_cotangent,
            decay: f.decay,
            feedback: f.feedback,
            rk4_work: Rk4Scratch::default(),
        })
    }
}

/// Serde for an `f64` that may be infinite (`cot(ψ/2)` at the in-phase state): JSON, which
/// FMU states are written in, has no number for ±∞ or NaN, and `serde_json` writes them as
/// `null`, which it then cannot read back. These are written as the strings `"inf"`, `"-inf"`
/// and `"NaN"` instead; finite values stay numbers.
mod non_finite_as_text {
    use serde::{Deserialize, Deserializer, Serializer};

    pub fn serialize<S: Serializer>(value: &f64, serializer: S) -> Result<S::Ok, S::Error> {
        match *value {
            v if v.is_finite() => serializer.serialize_f64(v),
            v if v.is_nan() => serializer.serialize_str("NaN"),
            v if v > 0.0 => serializer.serialize_str("inf"),
            _ => serializer.serialize_str("-inf"),
        }
    }

    #[derive(Deserialize)]
    #[serde(untagged)]
    enum NumberOrText {
        Number(f64),
        Text(String),
    }

    pub fn deserialize<'de, D: Deserializer<'de>>(deserializer: D) -> Result<f64, D::Error> {
        match NumberOrText::deserialize(deserializer)? {
            NumberOrText::Number(v) => Ok(v),
            NumberOrText::Text(text) => match text.as_str() {
                "inf" => Ok(f64::INFINITY),
                "-inf" => Ok(f64::NEG_INFINITY),
                "NaN" => Ok(f64::NAN),
                other => Err(serde::de::Error::custom(format!("`{other}` is not a number, \"inf\", \"-inf\" or \"NaN\""))),
            },
        }
    }
}

/// Scratch space of [`Cpg::step`] under RK4: the state being integrated (copied out of the
/// lanes and back once a communication step), the stage point and the four stage rates, built
/// on the first RK4 step. Not part of the state: every clone starts without it, it is never
/// serialized, and it never makes two CPGs unequal.
#[derive(Default)]
struct Rk4Scratch(Option<Box<[Rk4State; 6]>>);

impl Rk4Scratch {
    /// The buffers for `n` curves per leg, built if missing or sized for another count.
    fn take(&mut self, n: usize) -> Box<[Rk4State; 6]> {
        match self.0.take() {
            Some(work) if work[0].signals[0].len() == n => work,
            _ => {
                let scratch = Rk4State { phases: [0.0; 2], signals: [vec![0.0; n], vec![0.0; n]] };
                Box::new(std::array::from_fn(|_| scratch.clone()))
            }
        }
    }

    /// Keeps `work` for the next RK4 step.
    fn keep(&mut self, work: Box<[Rk4State; 6]>) {
        self.0 = Some(work);
    }
}

impl Clone for Rk4Scratch {
    fn clone(&self) -> Self {
        Rk4Scratch(None)
    }
}

impl PartialEq for Rk4Scratch {
    fn eq(&self, _: &Self) -> bool {
        true
    }
}

impl std::fmt::Debug for Rk4Scratch {
    fn fmt(&self, f: &mut std::fmt::Formatter<'_>) -> std::fmt::Result {
        f.write_str("Rk4Scratch")
    }
}

/// Every curve of both legs evaluated at its leg's phase, one lane per (leg, curve), as a
/// structure of arrays: the filtered signal, the curve's value and slope, the window the
/// phase was found in, and a copy of that window's coefficients. Lane `leg·curves + c` is
/// curve `c` of `leg`, so each leg's lanes are one run of every array.
///
/// The exact step advances all lanes of both legs in one loop without branches or lookups,
/// which the compiler vectorises. The lanes are padded to a whole number of [`LANE_BLOCK`]s,
/// so the loop runs whole vectors only: the controller's 18 lanes (9 curves a leg) are 5
/// blocks of 4, where one loop a leg ran two blocks and a scalar lane each, and paid its
/// set-up twice. A padding lane is all zeros and stays zero: the loop's update of a zero
/// cubic, clamp and signal is zero; nothing else reads it (the window checks and the search
/// run over the curve lanes only).
///
/// A lane keeps its window while its leg's phase stays inside it. Rather than test every
/// lane every step, each leg keeps the intersection of its lanes' windows ([`Self::holds`]):
/// `from_c ≤ φ < end_c` for every lane `c` exactly when `max from_c ≤ φ < min end_c`. When
/// the phase leaves it (it crossed a knot: a few per cent of steps), the lanes whose window
/// no longer holds the phase are moved to the one that does, by a search; their values at
/// the old phase stay, so the loop updates them with the rest. The loop evaluates a window's
/// cubic as [`PeriodicPchip::value_and_derivative`] does, bit for bit.
///
/// The arrays lie one after another in one buffer ([`Lane`] names them): one bounds check
/// and one pointer reach all of them, where separate vectors cost a check, a load and an
/// argument each, every step.
#[derive(Debug, Clone, PartialEq, Default, Serialize, Deserialize)]
struct CurveLanes {
    /// Curves per leg.
    curves: usize,
    /// Number of lanes: `2·curves` rounded up to a multiple of [`LANE_BLOCK`].
    n: usize,
    /// The [`Lane::COUNT`] arrays of `n` values, in [`Lane`] order.
    data: Vec<f64>,
    /// The window of each curve lane (`2·curves`, no padding) the phase was found in (see
    /// [`PeriodicPchip::value_and_derivative_near`]).
    hint: Vec<usize>,
    /// Per leg, the phases `[from, end)` inside every one of its lanes' windows.
    common_window: [(f64, f64); 2],
}

/// Lanes the exact step's loop handles at once (four `f64` in an AVX2 register).
const LANE_BLOCK: usize = 4;

/// The arrays of [`CurveLanes`]: the lane's leg, the filtered signal, curve value and phase
/// derivative, then the coefficients of the window `hint` ([`PeriodicPchip::window`]).
#[derive(Debug, Clone, Copy, PartialEq, Eq)]
enum Lane {
    /// 0 for the left leg's lanes, 1 for the right leg's and the padding: the loop picks
    /// each lane's phase by it.
    Side,
    Signal,
    Value,
    Slope,
    From,
    End,
    Origin,
    C0,
    C1,
    C2,
    C3,
    Lower,
    Upper,
}

impl Lane {
    const COUNT: usize = 13;
}

impl CurveLanes {
    /// Lanes for `curves` curves a leg, every signal at `initial_signals` (one per curve, the
    /// same for both legs), curve values zero until [`Self::evaluate`].
    fn new(curves: usize, initial_signals: &[f64]) -> Self {
        let n = (2 * curves).div_ceil(LANE_BLOCK) * LANE_BLOCK;
        let mut lanes = CurveLanes {
            curves,
            n,
            data: vec![0.0; Lane::COUNT * n],
            hint: vec![0; 2 * curves],
            common_window: [(0.0, 0.0); 2],
        };
        lanes.set_sides();
        for leg in 0..2 {
            lanes.leg_mut(Lane::Signal, leg).copy_from_slice(initial_signals);
        }
        lanes
    }

    /// Lane array `lane`, padding included.
    #[inline]
    fn lane(&self, lane: Lane) -> &[f64] {
        let start = lane as usize * self.n;
        &self.data[start..start + self.n]
    }

    /// `leg`'s run of lane array `lane`: one value per curve.
    #[inline]
    fn leg(&self, lane: Lane, leg: usize) -> &[f64] {
        let start = lane as usize * self.n + leg * self.curves;
        &self.data[start..start + self.curves]
    }

    #[inline]
    fn leg_mut(&mut self, lane: Lane, leg: usize) -> &mut [f64] {
        let start = lane as usize * self.n + leg * self.curves;
        &mut self.data[start..start + self.curves]
    }

    #[inline]
    fn set(&mut self, lane: Lane, index: usize, value: f64) {
        self.data[lane as usize * self.n + index] = value;
    }

    /// Sets [`Lane::Side`]: 0 for the left leg's lanes, 1 for the others.
    fn set_sides(&mut self) {
        for lane in 0..self.n {
            self.set(Lane::Side, lane, if lane < self.curves { 0.0 } else { 1.0 });
        }
    }

    /// Rebuilds everything the lanes copy from `curves` or derive from their shape (a state
    /// read back): each lane's side and window coefficients (from its hint), the padding
    /// (zero), each leg's common window. Leaves the signals, values, slopes and hints.
    fn rebuild_copies(&mut self, curves: &[PeriodicPchip]) {
        self.set_sides();
        for lane in 0..2 * self.curves {
            self.take_window(lane, &curves[lane % self.curves]);
        }
        for lane in 2 * self.curves..self.n {
            for array in (0..Lane::COUNT).filter(|&array| array != Lane::Side as usize) {
                self.data[array * self.n + lane] = 0.0;
            }
        }
        (0..2).for_each(|leg| self.refresh_common_window(leg));
    }

    /// Whether every lane's window holds its leg's phase in `phases`.
    #[inline]
    fn holds(&self, phases: [f64; 2]) -> bool {
        self.leg_holds(0, phases[0]) & self.leg_holds(1, phases[1])
    }

    /// Whether every window of `leg`'s lanes holds `phase`.
    #[inline]
    fn leg_holds(&self, leg: usize, phase: f64) -> bool {
        let (from, end) = self.common_window[leg];
        (from <= phase) & (phase < end)
    }

    /// Recomputes `leg`'s [`Self::common_window`] from its lanes' windows.
    fn refresh_common_window(&mut self, leg: usize) {
        let from = self.leg(Lane::From, leg).iter().fold(f64::MIN, |a, &b| a.max(b));
        let end = self.leg(Lane::End, leg).iter().fold(f64::MAX, |a, &b| a.min(b));
        self.common_window[leg] = (from, end);
    }

    /// Re-evaluates every curve lane at its leg's phase in `phases`, starting from its last
    /// window, with the coefficients of the window it is found in.
    fn evaluate(&mut self, curves: &[PeriodicPchip], phases: [f64; 2]) {
        for lane in 0..2 * self.curves {
            let curve = &curves[lane % self.curves];
            let phase = phases[lane / self.curves];
            let (value, slope) = curve.value_and_derivative_near(phase, &mut self.hint[lane]);
            self.set(Lane::Value, lane, value);
            self.set(Lane::Slope, lane, slope);
            self.take_window(lane, curve);
        }
        (0..2).for_each(|leg| self.refresh_common_window(leg));
    }

    /// Copies in the coefficients of `lane`'s window `hint[lane]`.
    #[inline]
    fn take_window(&mut self, lane: usize, curve: &PeriodicPchip) {
        let w: WindowCoefficients = curve.window(self.hint[lane]).unwrap_or_default();
        for (array, value) in [
            (Lane::From, w.from),
            (Lane::End, w.end),
            (Lane::Origin, w.origin),
            (Lane::C0, w.value),
            (Lane::C1, w.slope),
            (Lane::C2, w.c2),
            (Lane::C3, w.c3),
            (Lane::Lower, w.lower),
            (Lane::Upper, w.upper),
        ] {
            self.set(array, lane, value);
        }
    }

    /// Moves every lane whose window does not hold its leg's phase in `phases` to the one that
    /// does, leaving its value and slope (those at the last phase) for [`Self::advance`] to
    /// update (a phase that crossed a knot: usually one lane, a few per cent of steps).
    #[cold]
    #[inline(never)]
    fn relocate_outside(&mut self, curves: &[PeriodicPchip], phases: [f64; 2]) {
        for (leg, phase) in phases.into_iter().enumerate() {
            if self.leg_holds(leg, phase) {
                continue;
            }
            for (c, curve) in curves.iter().enumerate().take(self.curves) {
                let lane = leg * self.curves + c;
                if !(self.lane(Lane::From)[lane] <= phase && phase < self.lane(Lane::End)[lane]) {
                    self.hint[lane] = curve.window_at(phase);
                    self.take_window(lane, curve);
                }
            }
            self.refresh_common_window(leg);
        }
    }

    /// The exact flow's update of every lane to its leg's phase in `phases`, which its window
    /// must hold ([`Self::holds`]): each curve at the phase as
    /// [`PeriodicPchip::value_and_derivative_near`] computes it (same operations, same order;
    /// the clamp written as two selects), and each signal `y ← curve(φ') + (y − curve(φ))·decay`.
    #[inline]
    fn advance(&mut self, phases: [f64; 2], decay: f64) {
        let n = self.n;
        #[cfg(target_arch = "x86_64")]
        if std::arch::is_x86_feature_detected!("avx2") {
            // SAFETY: the CPU supports AVX2, checked just above.
            return unsafe { advance_lanes_avx2(phases, decay, n, &mut self.data) };
        }
        advance_lanes(phases, decay, n, &mut self.data)
    }
}

/// [`advance_lanes`] compiled with AVX2 (four lanes per instruction).
#[cfg(target_arch = "x86_64")]
#[target_feature(enable = "avx2")]
fn advance_lanes_avx2(phases: [f64; 2], decay: f64, n: usize, data: &mut [f64]) {
    advance_lanes(phases, decay, n, data)
}

/// The body of [`CurveLanes::advance`] on its buffer `data` of `n` lanes: the arrays split
/// apart, then [`advance_split_lanes`].
#[inline(always)]
fn advance_lanes(phases: [f64; 2], decay: f64, n: usize, data: &mut [f64]) {
    let data = &mut data[..Lane::COUNT * n];
    let (side, data) = data.split_at_mut(n);
    let (signal, data) = data.split_at_mut(n);
    let (value, data) = data.split_at_mut(n);
    let (slope, data) = data.split_at_mut(n);
    // The window bounds are for the search (`relocate_outside`), not for the loop.
    let (_from_end, data) = data.split_at(2 * n);
    let (origin, data) = data.split_at(n);
    let (c0, data) = data.split_at(n);
    let (c1, data) = data.split_at(n);
    let (c2, data) = data.split_at(n);
    let (c3, data) = data.split_at(n);
    let (lower, upper) = data.split_at(n);
    advance_split_lanes(phases, decay, side, value, slope, signal, origin, c0, c1, c2, c3, lower, &upper[..n]);
}

/// The update loop over the lane arrays as slices of one length: as parameters of a function
/// of their own, the compiler knows that they do not overlap (inlined, it keeps knowing),
/// which is what lets it vectorise the loop.
#[inline(always)]
#[allow(clippy::too_many_arguments)]
fn advance_split_lanes(
    [left, right]: [f64; 2],
    decay: f64,
    side: &[f64],
    value: &mut [f64],
    slope: &mut [f64],
    signals: &mut [f64],
    origin: &[f64],
    c0: &[f64],
    c1: &[f64],
    c2: &[f64],
    c3: &[f64],
    lower: &[f64],
    upper: &[f64],
) {
    let n = value.len();
    let (side, slope, signals, origin, c0) = (&side[..n], &mut slope[..n], &mut signals[..n], &origin[..n], &c0[..n]);
    let (c1, c2, c3, lower, upper) = (&c1[..n], &c2[..n], &c3[..n], &lower[..n], &upper[..n]);
    for c in 0..n {
        let phase = if side[c] == 0.0 { left } else { right };
        let t = phase - origin[c];
        let raw = c0[c] + t * (c1[c] + t * (c2[c] + t * c3[c]));
        let clamped = if raw < lower[c] { lower[c] } else { raw };
        let clamped = if clamped > upper[c] { upper[c] } else { clamped };
        let offset = settled(signals[c] - value[c]);
        value[c] = clamped;
        slope[c] = c1[c] + t * (2.0 * c2[c] + 3.0 * t * c3[c]);
        signals[c] = clamped + offset * decay;
    }
}

/// The two decay factors of one step size `dt` of the exact flow.
#[derive(Debug, Clone, Copy, PartialEq, Serialize, Deserialize)]
struct StepDecay {
    /// The step size (s) the factors belong to.
    dt: f64,
    /// Filter offset decay `e^{−c·dt}`.
    filter: f64,
    /// Locking decay `e^{−2K·dt}` of `cot(ψ/2)`.
    lock: f64,
}

impl StepDecay {
    fn new(oscillators: &PhaseOscillators, convergence: f64, dt: f64) -> Self {
        Self {
            dt,
            filter: (-convergence * dt).exp(),
            lock: (-2.0 * oscillators.coupling * dt).exp(),
        }
    }
}

/// The [`StepDecay`] of the last few distinct step sizes, keyed by their exact bits.
///
/// A master that computes its communication points as `t_k = t_0 + k·h` hands out steps
/// `t_{k+1} − t_k` that differ from `h` by rounding: a 10 s run at 1 ms has 13 distinct
/// values, two or three of them alternating at any time. One entry would recompute both
/// exponentials at almost every step; four keep them to a few per run, with the factors of
/// each exact `dt`, so results do not depend on the cache.
#[derive(Debug, Clone, Copy, PartialEq, Serialize, Deserialize)]
struct DecayCache {
    entries: [StepDecay; 4],
    /// The entry the next new step size replaces (round robin).
    next: usize,
}

impl DecayCache {
    fn new(oscillators: &PhaseOscillators, convergence: f64) -> Self {
        // dt = 0 leaves everything as it is: factors of exactly 1.
        let zero = StepDecay::new(oscillators, convergence, 0.0);
        Self { entries: [zero; 4], next: 0 }
    }

    /// The factors of step size `dt` (s).
    #[inline]
    fn get(&mut self, oscillators: &PhaseOscillators, convergence: f64, dt: f64) -> StepDecay {
        let bits = dt.to_bits();
        if let Some(hit) = self.entries.iter().find(|e| e.dt.to_bits() == bits) {
            return *hit;
        }
        let fresh = StepDecay::new(oscillators, convergence, dt);
        self.entries[self.next % self.entries.len()] = fresh;
        self.next = (self.next + 1) % self.entries.len();
        fresh
    }
}

/// Below this size (in its own unit) a quantity that the exact flow decays geometrically,
/// the lock's `cot(ψ/2)` or a filter offset `y − curve(φ)`, is taken as settled: zero.
///
/// Left alone, such a quantity decays into the subnormal range below 2.2e-308 and stays
/// there, since the smallest subnormals times a factor above one half round back to
/// themselves. Every multiply or divide with a subnormal operand or result then takes a
/// microcode assist of about a hundred cycles: a controller run long enough (a few minutes
/// of simulated time at the default coupling, a third of a second at the largest) became
/// twice as slow for the rest of its run. At 1e-200 the quantity is far below the rounding
/// of anything it feeds (ψ = π − 2·atan(q) is π to the last bit once |q| < 1e-16; a phase
/// rate ω ∓ 2Kq, K ≤ 1000, moves by 2e-197 rad/s at most), and its products with the
/// parameters stay clear of the subnormal range.
const SETTLED: f64 = 1e-200;

/// `x`, or zero once it has settled ([`SETTLED`]).
#[inline(always)]
fn settled(x: f64) -> f64 {
    if x.abs() < SETTLED {
        0.0
    } else {
        x
    }
}

/// `atan(x)`, without calling it where it is `x` itself: below 1e-8 the rest of its series,
/// `−x³/3 + …`, is less than half an ulp of `x`, so a correctly rounded `atan` returns `x`.
/// That is where a locked CPG spends its run (`cot(ψ/2)` decays from 6e-17 for the default
/// start half a cycle apart), and it saves the call: 42 of the step's instructions.
#[inline(always)]
fn atan_of_small(x: f64) -> f64 {
    if x.abs() < 1e-8 {
        x
    } else {
        x.atan()
    }
}

/// `cot(ψ/2)` of a phase difference `ψ ∈ [0, 2π)`: +∞ at ψ = 0, 0 at ψ = π.
fn half_cotangent(difference: f64) -> f64 {
    let half = 0.5 * difference;
    half.cos() / half.sin()
}

/// `sin ψ` from `q = cot(ψ/2)`: `2q/(1 + q²)`, written so that q = ±∞ and q = 0 give 0.
#[inline]
fn sine_from_half_cotangent(q: f64) -> f64 {
    2.0 / (q + q.recip())
}

/// One leg's filtered signals and its curves at the present phase ([`Cpg::leg_now`]).
#[derive(Debug, Clone, Copy)]
pub struct LegNow<'a> {
    signals: &'a [f64],
    values: &'a [f64],
    slopes: &'a [f64],
    convergence: f64,
    phase_rate: f64,
}

impl<'a> LegNow<'a> {
    /// The first `n` curves only: a caller that cuts to a constant count lets the compiler
    /// drop the bounds check of every read below it.
    #[inline]
    pub fn first(self, n: usize) -> LegNow<'a> {
        LegNow { signals: &self.signals[..n], values: &self.values[..n], slopes: &self.slopes[..n], ..self }
    }

    /// Filtered signal `y` of curve `index`.
    #[inline]
    pub fn signal(&self, index: usize) -> f64 {
        self.signals[index]
    }

    /// Signal `y` and its rate `ẏ = c·(curve(φ) − y) + curve′(φ)·φ̇` (Eq. 6) of curve `index`.
    #[inline]
    pub fn signal_and_rate(&self, index: usize) -> (f64, f64) {
        let y = self.signals[index];
        (y, self.convergence * (self.values[index] - y) + self.slopes[index] * self.phase_rate)
    }
}

/// `Err` naming `name` unless `ok`.
fn check(name: &'static str, value: f64, ok: bool, reason: &'static str) -> Result<(), CpgError> {
    if ok {
        Ok(())
    } else {
        Err(CpgError::InvalidSetting { name, value, reason })
    }
}

/// The settings every step relies on: finite frequency, coupling K ≥ 0 (the exact flow's
/// locking needs it), convergence c ≥ 0, and a positive RK4 step (a zero one would never end).
fn check_settings(oscillators: &PhaseOscillators, convergence: f64, integrator: Integrator) -> Result<(), CpgError> {
    let f = oscillators.frequency_hz;
    check("frequency", f, f.is_finite(), "must be finite")?;
    let k = oscillators.coupling;
    check("coupling", k, k.is_finite() && k >= 0.0, "must be finite and ≥ 0 (anti-phase locking)")?;
    check("convergence", convergence, convergence.is_finite() && convergence >= 0.0, "must be finite and ≥ 0")?;
    if let Integrator::Rk4 { max_step } = integrator {
        check("max_step", max_step, max_step.is_finite() && max_step > 0.0, "must be finite and > 0")?;
    }
    Ok(())
}

/// Scratch state of one RK4 evaluation: phases and per-leg signals.
#[derive(Clone)]
struct Rk4State {
    phases: [f64; 2],
    signals: [Vec<f64>; 2],
}

impl Cpg {
    /// A CPG at its initial state: phases `initial_phases` (rad, any real) and every signal at
    /// `initial_signals` (one value per curve, the same for both legs: the standing posture).
    pub fn new(
        oscillators: PhaseOscillators,
        convergence: f64,
        integrator: Integrator,
        curves: Vec<PeriodicPchip>,
        initial_phases: [f64; 2],
        initial_signals: &[f64],
    ) -> Result<Self, CpgError> {
        check_settings(&oscillators, convergence, integrator)?;
        for (name, phase) in [
            ("phase_l0", initial_phases[0]),
            ("phase_r0", initial_phases[1]),
        ] {
            check(name, phase, phase.is_finite(), "must be finite")?;
        }
        if let Some(&bad) = initial_signals.iter().find(|v| !v.is_finite()) {
            return Err(CpgError::InvalidSetting {
                name: "initial signal",
                value: bad,
                reason: "must be finite",
            });
        }
        if initial_signals.len() != curves.len() {
            return Err(CpgError::SignalCount {
                curves: curves.len(),
                initial: initial_signals.len(),
            });
        }
        let phases = initial_phases.map(|p| wrap_phase(p, TAU));
        let mut cpg = Self {
            oscillators,
            convergence,
            integrator,
            lanes: CurveLanes::new(curves.len(), initial_signals),
            curves,
            phases,
            rates_now: [0.0; 2],
            lock_cotangent: half_cotangent(wrap_phase(phases[1] - phases[0], TAU)),
            decay: DecayCache::new(&oscillators, convergence),
            feedback: None,
            rk4_work: Rk4Scratch::default(),
        };
        cpg.evaluate_curves();
        cpg.refresh_rates();
        Ok(cpg)
    }

    /// Refreshes [`Self::lanes`]' curves at the present phases.
    fn evaluate_curves(&mut self) {
        self.lanes.evaluate(&self.curves, self.phases);
    }

    /// Refreshes [`Self::rates_now`] at the present state: from `cot(ψ/2)` for the exact flow
    /// (no trigonometry), from the phases for RK4 (the same right-hand side it integrates).
    fn refresh_rates(&mut self) {
        self.rates_now = self.rates_at(self.oscillators.angular_frequency());
    }

    /// The phase rates at the present state with the common rate `omega` (rad/s).
    #[inline]
    fn rates_at(&self, omega: f64) -> [f64; 2] {
        match self.integrator {
            Integrator::ExactFlow => {
                // φ̇_L = ω + K·sin(ψ − π) = ω − K·sin ψ, φ̇_R = ω + K·sin ψ.
                let coupling_rate =
                    self.oscillators.coupling * sine_from_half_cotangent(self.lock_cotangent);
                [omega - coupling_rate, omega + coupling_rate]
            }
            Integrator::Rk4 { .. } => self.oscillators.rates_at(omega, self.phases),
        }
    }

    /// Adds foot-load feedback with `settings` (`docs/closed-loop-cpg.md`); settings with both
    /// gains zero leave the CPG open loop, as it was. The start frequency must lie within the
    /// settings' bounds.
    pub fn with_feedback(mut self, settings: LoadFeedback) -> Result<Self, CpgError> {
        if settings.is_active() {
            check_feedback(&settings, self.oscillators.frequency_hz)?;
            self.feedback = Some(FeedbackState::new(settings, self.oscillators.frequency_hz));
        } else {
            self.feedback = None;
        }
        Ok(self)
    }

    /// Whether foot-load feedback acts (see [`Self::with_feedback`]).
    pub fn has_feedback(&self) -> bool {
        self.feedback.is_some()
    }

    /// The present intrinsic frequency (Hz): the adapted one with feedback, else `cpg.frequency`.
    pub fn frequency_now(&self) -> f64 {
        match &self.feedback {
            Some(feedback) => feedback.frequency_hz,
            None => self.oscillators.frequency_hz,
        }
    }

    /// Heel strikes the feedback has counted, both legs (0 in open loop).
    pub fn heel_strikes(&self) -> u64 {
        self.feedback.as_ref().map_or(0, |feedback| feedback.strikes)
    }

    /// Number of curves each leg follows.
    pub fn curve_count(&self) -> usize {
        self.curves.len()
    }

    /// The shared curve `index`.
    pub fn curve(&self, index: usize) -> &PeriodicPchip {
        &self.curves[index]
    }

    /// Phase of `leg` in `[0, 2π)` (rad).
    pub fn phase(&self, leg: Leg) -> f64 {
        self.phases[leg.index()]
    }

    /// Both phases `[φ_L, φ_R]` (rad).
    pub fn phases(&self) -> [f64; 2] {
        self.phases
    }

    /// Phase rates `[φ̇_L, φ̇_R]` (rad/s) now.
    pub fn phase_rates(&self) -> [f64; 2] {
        self.rates_now
    }

    /// Filtered signal `y` of curve `index` for `leg` now.
    #[inline]
    pub fn signal(&self, leg: Leg, index: usize) -> f64 {
        self.lanes.leg(Lane::Signal, leg.index())[index]
    }

    /// Signal `y` and its rate `ẏ` (the right-hand side of Eq. 6) of curve `index` for `leg`.
    pub fn signal_and_rate(&self, leg: Leg, index: usize) -> (f64, f64) {
        self.leg_now(leg, self.rates_now[leg.index()]).signal_and_rate(index)
    }

    /// One leg's signals and curves now, with the leg's phase rate (rad/s) already at hand:
    /// for a caller that reads many curves of a leg (the controller's set-points).
    #[inline]
    pub fn leg_now(&self, leg: Leg, phase_rate: f64) -> LegNow<'_> {
        let leg = leg.index();
        LegNow {
            signals: self.lanes.leg(Lane::Signal, leg),
            values: self.lanes.leg(Lane::Value, leg),
            slopes: self.lanes.leg(Lane::Slope, leg),
            convergence: self.convergence,
            phase_rate,
        }
    }

    /// Whether the phases, their rates and every filtered signal are finite. The curves are
    /// evaluated at the phases, so with finite phases they are finite too: this covers
    /// everything the references are computed from.
    pub fn is_finite(&self) -> bool {
        let phases = self.phases[0] + self.phases[1] + self.rates_now[0] + self.rates_now[1];
        match self.integrator {
            // The closed-form flow maps finite signals to finite ones (y ← v + (y − v₀)·e^{−c·h},
            // v and v₀ curve values at finite phases, 0 < e^{−c·h} ≤ 1), and they start finite:
            // finite phases and rates are enough, and cost four adds instead of one a lane more.
            Integrator::ExactFlow => phases.is_finite(),
            // A NaN or an infinity makes the sum non-finite (∞ − ∞ is NaN), so one sum checks
            // them all with one add per value; a sum of finite values overflows only past
            // 1e308, which no valid signal reaches (and would be worth refusing).
            Integrator::Rk4 { .. } => (phases + self.lanes.lane(Lane::Signal).iter().sum::<f64>()).is_finite(),
        }
    }

    /// Advances phases and signals by `dt` seconds (`dt ≥ 0`; any size: RK4 sub-steps). With
    /// feedback, the feet are taken as unloaded: [`Self::step_with_loads`] with zero loads.
    pub fn step(&mut self, dt: f64) {
        if dt <= 0.0 {
            return;
        }
        if self.feedback.is_some() {
            return self.step_closed(dt, [0.0; 2]);
        }
        match self.integrator {
            Integrator::ExactFlow => self.step_exact(dt),
            Integrator::Rk4 { max_step } => self.step_rk4_sub_stepped(dt, max_step),
        }
    }

    /// Advances by `dt` seconds with the vertical foot loads `loads` (N, `[left, right]`) held
    /// over the step. Without feedback the loads play no part: [`Self::step`], to the bit.
    pub fn step_with_loads(&mut self, dt: f64, loads: [f64; 2]) -> Result<(), StepError> {
        if self.feedback.is_none() {
            self.step(dt);
            return Ok(());
        }
        for (leg, value) in Leg::ALL.into_iter().zip(loads) {
            if !value.is_finite() {
                return Err(StepError::NonFiniteLoad { leg: leg.suffix(), value });
            }
        }
        if dt > 0.0 {
            self.step_closed(dt, loads);
        }
        Ok(())
    }

    /// One closed-loop step (`docs/closed-loop-cpg.md`, "Discretisation"): the heel-strike
    /// rule on the loads at the step's start, the flow with `ω + p` held over the step, then
    /// `ω`'s Euler update. Needs the feedback state and finite loads.
    #[inline(never)]
    fn step_closed(&mut self, dt: f64, loads: [f64; 2]) {
        // A foot pulled off the ground (a negative reading) carries no load.
        let loads = loads.map(|g| g.max(0.0));
        self.heel_strike_rule(loads);
        let Some(mut feedback) = self.feedback else {
            return;
        };
        let settings = feedback.settings;
        let pull = if settings.adapt_gain > 0.0 {
            // Teaching signal: each leg's share of the load about one half, F_L = −F_R ∈ [−½, ½].
            let total = (loads[0] + loads[1]).max(settings.load_threshold);
            let share = (loads[0] - loads[1]) / (2.0 * total);
            let eps = settings.adapt_gain;
            let [left, right] = self.phases;
            let left = -eps * share * (left - settings.adapt_phase).sin();
            let right = eps * share * (right - settings.adapt_phase).sin();
            0.5 * (left + right)
        } else {
            0.0
        };
        let omega = TAU * feedback.frequency_hz + pull;
        match self.integrator {
            Integrator::ExactFlow => self.flow_exact(dt, omega),
            Integrator::Rk4 { max_step } => self.flow_rk4(dt, max_step, omega),
        }
        // ω̇ = p, in Hz; a zero pull leaves f as it is, to the bit.
        let adapted = feedback.frequency_hz + dt * pull / TAU;
        feedback.frequency_hz = adapted.clamp(settings.frequency_min_hz, settings.frequency_max_hz);
        feedback.pull = pull;
        feedback.refractory = feedback.refractory.map(|r| (r - dt).max(0.0));
        self.rates_now = self.rates_at(TAU * feedback.frequency_hz + pull);
        self.feedback = Some(feedback);
    }

    /// The heel-strike rule at the loads `loads` (N, ≥ 0) held over the coming step: a leg
    /// loaded to the threshold, armed (seen unloaded since its last strike) and out of its
    /// refractory period strikes; its phase jumps by κ·wrap(φ* − φ). The signals stay, so the
    /// set-points move continuously; `cot(ψ/2)` and the curves follow the new phases.
    fn heel_strike_rule(&mut self, loads: [f64; 2]) {
        let Some(mut feedback) = self.feedback else {
            return;
        };
        let settings = feedback.settings;
        let mut phases = self.phases;
        let mut jumped = false;
        for leg in 0..2 {
            if loads[leg] >= settings.load_threshold {
                if feedback.armed[leg] && feedback.refractory[leg] <= 0.0 {
                    feedback.strikes += 1;
                    feedback.refractory[leg] = REFRACTORY_CYCLES / feedback.frequency_hz;
                    if settings.reset_gain > 0.0 {
                        let error = phase_error(settings.reset_phase, phases[leg]);
                        phases[leg] = wrap_phase(phases[leg] + settings.reset_gain * error, TAU);
                        jumped = true;
                    }
                }
                // A strike needs the foot seen unloaded again first.
                feedback.armed[leg] = false;
            } else {
                feedback.armed[leg] = true;
            }
        }
        if jumped {
            self.phases = phases;
            self.lock_cotangent = half_cotangent(wrap_phase(phases[1] - phases[0], TAU));
            // The offsets from the curves at the new phases absorb the jump (then decay as
            // e^{−ct}): y itself does not move.
            self.evaluate_curves();
        }
        self.feedback = Some(feedback);
    }

    /// RK4 over `dt` in equal sub-steps of at most `max_step`. Kept out of [`Cpg::step`], so
    /// that the default exact flow's code stays as it is whatever RK4 needs.
    #[inline(never)]
    fn step_rk4_sub_stepped(&mut self, dt: f64, max_step: f64) {
        self.flow_rk4(dt, max_step, self.oscillators.angular_frequency());
        self.refresh_rates();
    }

    /// [`Self::step_rk4_sub_stepped`] with the common rate `omega` (rad/s), leaving the rates.
    fn flow_rk4(&mut self, dt: f64, max_step: f64, omega: f64) {
        // The small relative slack keeps e.g. 1e-3 / 1e-4 from becoming 11 sub-steps.
        let count = ((dt / max_step) * (1.0 - 1e-12)).ceil().max(1.0);
        let sub_step = dt / count;
        let mut work = self.rk4_work.take(self.curves.len());
        let [state, stages @ ..] = &mut *work;
        state.phases = self.phases;
        for (leg, signals) in state.signals.iter_mut().enumerate() {
            signals.copy_from_slice(self.lanes.leg(Lane::Signal, leg));
        }
        for _ in 0..count as u64 {
            self.step_rk4(sub_step, omega, state, stages);
        }
        for (leg, signals) in state.signals.iter().enumerate() {
            self.lanes.leg_mut(Lane::Signal, leg).copy_from_slice(signals);
        }
        self.phases = state.phases.map(|p| wrap_phase(p, TAU));
        self.rk4_work.keep(work);
        self.evaluate_curves();
    }

    /// The closed-form flow: phases exactly, then `y ← curve(φ') + (y − curve(φ))·e^{−c·dt}`.
    ///
    /// The phase difference follows from `cot(ψ/2)` scaled by `e^{−2K·dt}` (the same solution
    /// as [`PhaseOscillators::advance_exact`], which needs a sine, a cosine and an `atan2` per
    /// step instead of one `atan`); the decay factors are computed once per step size.
    fn step_exact(&mut self, dt: f64) {
        self.flow_exact(dt, self.oscillators.angular_frequency());
        self.refresh_rates();
    }

    /// [`Self::step_exact`] with the common rate `omega` (rad/s) in place of `ω = 2π·f`,
    /// leaving the rates: the mean phase advances by `omega·dt`, the rest is unchanged.
    #[inline(always)]
    fn flow_exact(&mut self, dt: f64, omega: f64) {
        let decay = self.decay.get(&self.oscillators, self.convergence, dt);
        // +∞ (in phase) stays +∞ also when the factor underflows to 0.
        if self.lock_cotangent.is_finite() {
            self.lock_cotangent = settled(self.lock_cotangent * decay.lock);
        }
        // ψ/2 = acot(q) = π/2 − atan(q) ∈ (0, π), so ψ = π − 2·atan(q).
        let new_difference = PI - 2.0 * atan_of_small(self.lock_cotangent);
        let [left, right] = self.phases;
        // The signed change of ψ, taken the short way round: the wrapped phases and
        // cot(ψ/2) may disagree by rounding about which side of ψ = 0 the difference lies.
        let change = wrap_phase(new_difference - wrap_phase(right - left, TAU) + PI, TAU) - PI;
        let drift = omega * dt;
        let new = [
            wrap_phase(left + drift - 0.5 * change, TAU),
            wrap_phase(right + drift + 0.5 * change, TAU),
        ];
        if !self.lanes.holds(new) {
            self.lanes.relocate_outside(&self.curves, new);
        }
        self.lanes.advance(new, decay.filter);
        self.phases = new;
    }

    /// Right-hand side of the joint ODE at `state` into `rate`.
    fn rk4_rate(&self, omega: f64, state: &Rk4State, rate: &mut Rk4State) {
        rate.phases = self.oscillators.rates_at(omega, state.phases);
        for leg in 0..2 {
            let (phase, phase_rate) = (state.phases[leg], rate.phases[leg]);
            for ((out, &y), curve) in rate.signals[leg]
                .iter_mut()
                .zip(&state.signals[leg])
                .zip(&self.curves)
            {
                let (target, slope) = curve.value_and_derivative(phase);
                *out = self.convergence * (target - y) + slope * phase_rate;
            }
        }
    }

    /// One classical RK4 step of the joint ODE (φ_L, φ_R, y_L…, y_R…) from `state`; `work` is
    /// scratch space: the stage point and the four stage rates.
    fn step_rk4(&self, dt: f64, omega: f64, state: &mut Rk4State, work: &mut [Rk4State; 5]) {
        let [point, k1, k2, k3, k4] = work;
        let base = &*state;
        let stage = |point: &mut Rk4State, rate: &Rk4State, scale: f64| {
            for leg in 0..2 {
                point.phases[leg] = base.phases[leg] + scale * rate.phases[leg];
                for ((p, &y), &r) in point.signals[leg]
                    .iter_mut()
                    .zip(&base.signals[leg])
                    .zip(&rate.signals[leg])
                {
                    *p = y + scale * r;
                }
            }
        };
        self.rk4_rate(omega, base, k1);
        stage(point, k1, 0.5 * dt);
        self.rk4_rate(omega, point, k2);
        stage(point, k2, 0.5 * dt);
        self.rk4_rate(omega, point, k3);
        stage(point, k3, dt);
        self.rk4_rate(omega, point, k4);
        let sixth = dt / 6.0;
        for (leg, leg_signals) in state.signals.iter_mut().enumerate() {
            state.phases[leg] += sixth
                    * (k1.phases[leg]
                        + 2.0 * k2.phases[leg]
                        + 2.0 * k3.phases[leg]
                        + k4.phases[leg]);
            for (i, y) in leg_signals.iter_mut().enumerate() {
                // A signal that decays onto a curve at zero (all of a curve's knots at 0)
                // would otherwise turn subnormal and slow every later step, as the exact
                // flow's offsets would (see `SETTLED`).
                *y = settled(
                    *y + sixth
                        * (k1.signals[leg][i]
                            + 2.0 * k2.signals[leg][i]
                            + 2.0 * k3.signals[leg][i]
                            + k4.signals[leg][i]),
                );
            }
        }
    }
}

#[cfg(test)]
mod tests {
    use super::*;

    fn test_curves() -> Vec<PeriodicPchip> {
        let knots = [
            vec![(0.3, 0.2), (1.8, -0.4), (3.5, 0.6), (5.0, 0.1)],
            vec![(0.0, 300.0), (0.4, 0.0), (3.0, 50.0), (4.0, 120.0)],
            vec![(1.0, 2.0), (2.0, 40.0), (2.001, 0.0), (6.0, 10.0)],
        ];
        knots
            .iter()
            .map(|k| PeriodicPchip::new(k, TAU, 1e-3))
            .collect::<Result<_, _>>()
            .unwrap()
    }

    fn cpg(integrator: Integrator, phases: [f64; 2]) -> Cpg {
        let oscillators = PhaseOscillators {
            frequency_hz: 1.0,
            coupling: 1.5,
        };
        Cpg::new(
            oscillators,
            3.0,
            integrator,
            test_curves(),
            phases,
            &[0.0, 100.0, 5.0],
        )
        .unwrap()
    }

    /// Phase difference φ_R − φ_L wrapped into (−π, π] distance from π.
    fn locking_error(phases: [f64; 2]) -> f64 {
        (wrap_phase(phases[1] - phases[0], TAU) - PI).abs()
    }

    /// The exact step's vectorised update of all curves (taken while every phase stays in
    /// its window) gives, bit for bit, what evaluating each curve on its own gives: the
    /// curves at the new phases and the Eq. 6 filter `y ← curve(φ') + (y − curve(φ))·e^{−c·dt}`,
    /// over many knot crossings and step sizes. The padding lanes stay zero.
    #[test]
    fn curve_lanes_match_curve_by_curve_evaluation_bit_for_bit() {
        let curves = test_curves();
        let mut cpg = cpg(Integrator::ExactFlow, [0.4, 2.0]);
        // 3 curves a leg: 6 lanes and 2 of padding.
        assert_eq!((cpg.lanes.n, cpg.lanes.hint.len()), (8, 6));
        let mut expected: Vec<Vec<f64>> = (0..2).map(|leg| cpg.lanes.leg(Lane::Signal, leg).to_vec()).collect();
        // Steps by the vectorised update alone (no window changed) and after a search.
        let (mut vectorised, mut searched) = (0, 0);
        for k in 0..6000 {
            let dt = if k % 7 == 3 { 2.5e-3 } else { 1e-3 };
            let before = cpg.phases;
            let hints_before = cpg.lanes.hint.clone();
            cpg.step(dt);
            if cpg.lanes.hint == hints_before {
                vectorised += 1;
            } else {
                searched += 1;
            }
            let decay = (-3.0 * dt).exp();
            for leg in 0..2 {
                for (c, curve) in curves.iter().enumerate() {
                    let (old, _) = curve.value_and_derivative(before[leg]);
                    let (value, slope) = curve.value_and_derivative(cpg.phases[leg]);
                    let lanes = &cpg.lanes;
                    assert_eq!(lanes.leg(Lane::Value, leg)[c].to_bits(), value.to_bits(), "step {k}, leg {leg}, curve {c}");
                    assert_eq!(lanes.leg(Lane::Slope, leg)[c].to_bits(), slope.to_bits(), "step {k}, leg {leg}, curve {c}");
                    expected[leg][c] = value + (expected[leg][c] - old) * decay;
                    let y = cpg.signal(Leg::ALL[leg], c);
                    assert_eq!(y.to_bits(), expected[leg][c].to_bits(), "step {k}, leg {leg}, curve {c}");
                }
            }
            for lane in [Lane::Signal, Lane::Value, Lane::Slope] {
                assert_eq!(cpg.lanes.lane(lane)[6..], [0.0; 2], "step {k}: padding of {lane:?}");
            }
        }
        assert!(vectorised > 10 * searched && searched > 50, "{vectorised} vectorised, {searched} searched");
    }

    /// The AVX2 and the baseline builds of the lane loop give the same bits (no FMA: the
    /// same IEEE operations in the same order), over awkward lane counts and clamped values.
    #[test]
    fn lane_loop_is_the_same_on_every_instruction_set() {
        #[cfg(target_arch = "x86_64")]
        if std::arch::is_x86_feature_detected!("avx2") {
            let mut seed = 0x9e37_79b9_7f4a_7c15_u64;
            let mut next = move || {
                seed ^= seed << 13;
                seed ^= seed >> 7;
                seed ^= seed << 17;
                (seed >> 11) as f64 / (1u64 << 53) as f64 - 0.5
            };
            for n in [1, 3, 4, 7, 9, 13, 20] {
                let mut inputs: Vec<Vec<f64>> = (0..7).map(|_| (0..n).map(|_| next()).collect()).collect();
                // Narrow clamp ranges so that both selects are taken.
                let (lower, upper): (Vec<f64>, Vec<f64>) = (0..n).map(|_| (-0.05, 0.05 + next().abs())).unzip();
                inputs.push(lower);
                inputs.push(upper);
                let [origin, c0, c1, c2, c3, value0, signal0, lower, upper] = &inputs[..] else { unreachable!() };
                // The buffer in `Lane` order: lanes of both legs, every window holding the phase.
                let side: Vec<f64> = (0..n).map(|lane| if 2 * lane < n { 0.0 } else { 1.0 }).collect();
                let (from, end) = (vec![-1.0; n], vec![1.0; n]);
                let slope0 = vec![0.0; n];
                let data: Vec<f64> =
                    [&side, signal0, value0, &slope0, &from, &end, origin, c0, c1, c2, c3, lower, upper].map(|v| v.as_slice()).concat();
                let (mut data_a, mut data_b) = (data.clone(), data);
                // SAFETY: the CPU supports AVX2, checked above.
                unsafe { advance_lanes_avx2([0.3, -0.2], 0.97, n, &mut data_a) };
                advance_lanes([0.3, -0.2], 0.97, n, &mut data_b);
                let bits = |v: &[f64]| v.iter().map(|x| x.to_bits()).collect::<Vec<_>>();
                assert_eq!(bits(&data_a), bits(&data_b), "signals, values and slopes, n = {n}");
                assert_ne!(bits(&data_a[n..2 * n]), bits(signal0), "n = {n}: the signals did not move");
            }
        }
    }

    #[test]
    fn phases_lock_in_anti_phase_from_arbitrary_starts() {
        // Includes starts near the unstable in-phase state and either side of it.
        for start in [
            [0.0, 0.01],
            [0.0, -0.01],
            [1.0, 5.0],
            [6.0, 0.5],
            [2.0, 2.0 + PI],
            [3.0, 0.2],
            [0.0, 3.2],
        ] {
            for integrator in [Integrator::ExactFlow, Integrator::Rk4 { max_step: 1e-3 }] {
                let mut cpg = cpg(integrator, start);
                for _ in 0..8000 {
                    cpg.step(1e-3);
                }
                assert!(
                    locking_error(cpg.phases()) < 1e-6,
                    "{start:?} {integrator:?} → {:?}",
                    cpg.phases()
                );
            }
        }
    }

    #[test]
    fn stepping_cot_half_difference_follows_the_closed_form_phases() {
        // The CPG carries cot(ψ/2) instead of re-deriving ψ from the phases each step; it
        // must still follow `advance_exact` from the start, whatever the step sizes.
        for start in [
            [0.4, 1.1],
            [6.0, 0.5],
            [0.0, 0.01],
            [0.0, -0.01],
            [2.0, 2.0 + PI],
        ] {
            let mut cpg = cpg(Integrator::ExactFlow, start);
            let oscillators = PhaseOscillators {
                frequency_hz: 1.0,
                coupling: 1.5,
            };
            let mut elapsed = 0.0;
            for (i, dt) in [1e-3, 0.25, 1e-3, 0.013, 2.0]
                .into_iter()
                .cycle()
                .take(300)
                .enumerate()
            {
                cpg.step(dt);
                elapsed += dt;
                let expected = oscillators.advance_exact(start, elapsed);
                for leg in Leg::ALL {
                    let error = wrap_phase(cpg.phase(leg) - expected[leg.index()] + PI, TAU) - PI;
                    assert!(
                        error.abs() < 1e-10,
                        "{start:?} step {i}: {leg:?} off by {error}"
                    );
                }
                let rates = cpg.phase_rates();
                let expected_rates = oscillators.rates(cpg.phases());
                for leg in 0..2 {
                    assert!((rates[leg] - expected_rates[leg]).abs() < 1e-12);
                }
            }
        }
    }

    /// A lock and filters far faster than the run (K and c at their largest bounds): what
    /// they decay ends at zero, never in the subnormal range (see [`SETTLED`]), and the
    /// settled lock is exactly anti-phase.
    #[test]
    fn settled_quantities_become_zero_instead_of_subnormal() {
        let normal_or_zero = |x: f64| x == 0.0 || x.abs() >= f64::MIN_POSITIVE;
        let zero_curve = PeriodicPchip::new(&[(0.0, 0.0), (1.0, 0.0), (3.0, 0.0), (5.0, 0.0)], TAU, 1e-3).unwrap();
        for frequency_hz in [0.0, 1.0] {
            let oscillators = PhaseOscillators { frequency_hz, coupling: 1000.0 };
            let mut curves = test_curves();
            curves.push(zero_curve.clone());
            let mut cpg =
                Cpg::new(oscillators, 1000.0, Integrator::ExactFlow, curves, [0.4, 1.1], &[0.0, 100.0, 5.0, 3.0]).unwrap();
            for step in 0..2000 {
                cpg.step(1e-3);
                let q = cpg.lock_cotangent;
                assert!(normal_or_zero(q), "f {frequency_hz}, step {step}: cot(ψ/2) = {q:e}");
                for leg in 0..2 {
                    for c in 0..cpg.curve_count() {
                        let (y, v) = (cpg.lanes.leg(Lane::Signal, leg)[c], cpg.lanes.leg(Lane::Value, leg)[c]);
                        assert!(
                            normal_or_zero(y) && normal_or_zero(y - v),
                            "f {frequency_hz}, step {step}, curve {c}: y {y:e}, curve {v:e}"
                        );
                    }
                }
            }
            assert_eq!(cpg.lock_cotangent, 0.0);
            assert_eq!(cpg.signal(Leg::Left, 3), 0.0);
            assert!(locking_error(cpg.phases()) < 1e-15, "f {frequency_hz}: {:?}", cpg.phases());
        }
    }

    /// The RK4 integrator's signals are the state itself: one decaying onto a curve at zero
    /// becomes zero, not subnormal.
    #[test]
    fn rk4_signals_on_a_zero_curve_become_zero_instead_of_subnormal() {
        let normal_or_zero = |x: f64| x == 0.0 || x.abs() >= f64::MIN_POSITIVE;
        let zero_curve = PeriodicPchip::new(&[(0.0, 0.0), (1.0, 0.0), (3.0, 0.0), (5.0, 0.0)], TAU, 1e-3).unwrap();
        let oscillators = PhaseOscillators { frequency_hz: 1.0, coupling: 10.0 };
        let mut cpg =
            Cpg::new(oscillators, 1000.0, Integrator::Rk4 { max_step: 1e-4 }, vec![zero_curve], [0.4, 1.1], &[50.0]).unwrap();
        // c·h = 0.1 a sub-step: the signal passes 1e-308 after about 7100 sub-steps (0.71 s).
        for step in 0..1000 {
            cpg.step(1e-3);
            for leg in Leg::ALL {
                let y = cpg.signal(leg, 0);
                assert!(normal_or_zero(y), "step {step}, {leg:?}: y {y:e}");
            }
        }
        assert_eq!([cpg.signal(Leg::Left, 0), cpg.signal(Leg::Right, 0)], [0.0, 0.0]);
    }

    /// A CPG survives a JSON round trip (an FMU state) bit for bit, also at the in-phase
    /// start, where `cot(ψ/2)` is +∞, which JSON has no number for.
    #[test]
    fn json_round_trip_keeps_every_state_including_the_in_phase_one() {
        for start in [[0.4, 2.0], [1.0, 1.0]] {
            let mut cpg = cpg(Integrator::ExactFlow, start);
            for _ in 0..3 {
                let json = serde_json::to_string(&cpg).unwrap();
                let back: Cpg = serde_json::from_str(&json).unwrap_or_else(|e| panic!("{start:?}: {e}\n{json}"));
                assert_eq!(back, cpg, "{start:?}");
                assert_eq!(back.lock_cotangent.to_bits(), cpg.lock_cotangent.to_bits());
                cpg.step(0.37);
            }
        }
    }

    /// A state whose lanes do not fit its curves, or whose settings no step can run with (a
    /// damaged or hand-edited FMU state), is refused when it is read, with the reason, instead
    /// of failing at the next step; what the lanes copy or derive is rebuilt.
    #[test]
    fn inconsistent_states_are_refused_when_read() {
        let cpg = cpg(Integrator::ExactFlow, [0.4, 2.0]);
        let json: serde_json::Value = serde_json::to_value(&cpg).unwrap();
        let read = |edit: &dyn Fn(&mut serde_json::Value)| {
            let mut edited = json.clone();
            edit(&mut edited);
            serde_json::from_value::<Cpg>(edited)
        };
        let refusal = |edit: &dyn Fn(&mut serde_json::Value)| read(edit).unwrap_err().to_string();
        let shorter = refusal(&|v| {
            v["lanes"]["data"].as_array_mut().unwrap().pop();
        });
        assert!(shorter.contains("lane values do not fit 3 curves a leg"), "{shorter}");
        let fewer_curves = refusal(&|v| {
            v["curves"].as_array_mut().unwrap().pop();
        });
        assert!(fewer_curves.contains("the lanes are for 3 curves a leg, the CPG has 2"), "{fewer_curves}");
        let hints = refusal(&|v| {
            v["lanes"]["hint"].as_array_mut().unwrap().push(0.into());
        });
        assert!(hints.contains("7 window hints for 6 curve lanes"), "{hints}");
        let endless = refusal(&|v| v["integrator"] = serde_json::json!({ "Rk4": { "max_step": 0.0 } }));
        assert!(endless.contains("max_step"), "{endless}");
        let repelling = refusal(&|v| v["oscillators"]["coupling"] = (-1.0).into());
        assert!(repelling.contains("coupling"), "{repelling}");
        let unwrapped = refusal(&|v| v["phases"][0] = 7.0.into());
        assert!(unwrapped.contains("phases"), "{unwrapped}");
        // What the lanes copy or derive (sides, window coefficients, padding, common windows)
        // is rebuilt, not trusted: lane 0's side, its C0 coefficient, a padding lane's signal.
        let n = cpg.lanes.n;
        let rebuilt = read(&|v| {
            v["lanes"]["common_window"] = serde_json::json!([[0.0, 7.0], [0.0, 7.0]]);
            v["lanes"]["data"][Lane::Side as usize * n] = 1.0.into();
            v["lanes"]["data"][Lane::C0 as usize * n] = 123.0.into();
            v["lanes"]["data"][Lane::Signal as usize * n + n - 1] = 5.0.into();
        })
        .unwrap();
        assert_eq!(rebuilt, cpg);
        assert_eq!(serde_json::from_value::<Cpg>(json).unwrap(), cpg);
    }

    #[test]
    fn in_phase_start_is_an_unstable_equilibrium() {
        let mut cpg = cpg(Integrator::ExactFlow, [1.0, 1.0]);
        cpg.step(5.0);
        assert!((wrap_phase(cpg.phase(Leg::Right) - cpg.phase(Leg::Left), TAU)).abs() < 1e-12);
    }

    #[test]
    fn mean_phase_advances_at_the_intrinsic_frequency() {
        let mut cpg = cpg(Integrator::ExactFlow, [0.5, 1.0]);
        let dt = 0.37;
        let [l0, r0] = cpg.phases();
        cpg.step(dt);
        let [l1, r1] = cpg.phases();
        let mean_advance = wrap_phase(0.5 * ((l1 - l0) + (r1 - r0)), PI);
        assert!(
            (mean_advance - wrap_phase(TAU * dt, PI)).abs() < 1e-12,
            "{mean_advance}"
        );
    }

    #[test]
    fn exact_flow_matches_fine_rk4_for_any_communication_step() {
        let start = [0.4, 1.1];
        let mut reference = cpg(Integrator::Rk4 { max_step: 1e-5 }, start);
        for _ in 0..2000 {
            reference.step(1e-3);
        }
        // Large and odd steps too: the exact flow does not care about the step size.
        for dt in [1e-3f64, 0.0125, 0.25, 2.0] {
            let mut exact = cpg(Integrator::ExactFlow, start);
            let steps = (2.0 / dt).round() as usize;
            for _ in 0..steps {
                exact.step(dt);
            }
            for leg in Leg::ALL {
                let phase_error =
                    wrap_phase(exact.phase(leg) - reference.phase(leg) + PI, TAU) - PI;
                assert!(
                    phase_error.abs() < 1e-9,
                    "dt {dt}: phase error {phase_error}"
                );
                for i in 0..3 {
                    let (a, b) = (exact.signal(leg, i), reference.signal(leg, i));
                    assert!(
                        (a - b).abs() < 1e-6 * (1.0 + b.abs()),
                        "dt {dt} leg {leg:?} curve {i}: {a} vs {b}"
                    );
                }
            }
        }
    }

    #[test]
    fn rk4_sub_steps_any_communication_step() {
        let start = [0.4, 1.1];
        let mut coarse = cpg(Integrator::Rk4 { max_step: 1e-4 }, start);
        coarse.step(0.5);
        let mut fine = cpg(Integrator::Rk4 { max_step: 1e-4 }, start);
        for _ in 0..5000 {
            fine.step(1e-4);
        }
        for i in 0..3 {
            assert!((coarse.signal(Leg::Left, i) - fine.signal(Leg::Left, i)).abs() < 1e-9);
        }
    }

    /// RK4's kept stage buffers are scratch, not state: a clone (which starts without them)
    /// and a CPG whose curve count differs from the buffers' continue bit for bit.
    #[test]
    fn rk4_scratch_is_not_state() {
        let mut original = cpg(Integrator::Rk4 { max_step: 1e-4 }, [0.4, 1.1]);
        for _ in 0..50 {
            original.step(1e-3);
        }
        let mut copy = original.clone();
        assert_eq!(copy, original);
        for _ in 0..50 {
            original.step(1e-3);
            copy.step(1e-3);
        }
        assert_eq!(copy.phases().map(f64::to_bits), original.phases().map(f64::to_bits));
        for c in 0..original.curve_count() {
            assert_eq!(copy.signal(Leg::Right, c).to_bits(), original.signal(Leg::Right, c).to_bits());
        }
        // Buffers sized for another curve count are rebuilt.
        let mut fewer = Cpg::new(
            PhaseOscillators { frequency_hz: 1.0, coupling: 10.0 },
            5.0,
            Integrator::Rk4 { max_step: 1e-4 },
            test_curves()[..1].to_vec(),
            [0.4, 1.1],
            &[0.0],
        )
        .unwrap();
        fewer.rk4_work.keep(original.rk4_work.take(original.curve_count()));
        fewer.step(1e-3);
        assert!(fewer.signal(Leg::Left, 0).is_finite());
        assert_eq!(fewer.rk4_work.0.as_ref().map(|w| w[0].signals[0].len()), Some(1));
    }

    #[test]
    fn signals_start_at_the_standing_values_and_leave_them_smoothly() {
        let standing = [0.0, 100.0, 5.0];
        for integrator in [Integrator::ExactFlow, Integrator::Rk4 { max_step: 1e-4 }] {
            let start = cpg(integrator, [0.0, PI]);
            for leg in Leg::ALL {
                for (i, &y0) in standing.iter().enumerate() {
                    assert_eq!(start.signal(leg, i), y0);
                }
            }
            // No jump: (y(dt) − y(0))/dt tends to the Eq. 6 rate at the start as dt → 0.
            for leg in Leg::ALL {
                for (i, &y0) in standing.iter().enumerate() {
                    let (_, rate0) = start.signal_and_rate(leg, i);
                    for dt in [1e-6, 1e-7] {
                        let mut moved = start.clone();
                        moved.step(dt);
                        let slope = (moved.signal(leg, i) - y0) / dt;
                        assert!(
                            (slope - rate0).abs() < 1e-3 * (1.0 + rate0.abs()),
                            "{integrator:?} {leg:?} {i}: {slope} vs {rate0}"
                        );
                    }
                }
            }
        }
    }

    /// The shortcut is the library's `atan`, bit for bit, over every scale up to its bound.
    #[test]
    fn atan_of_small_is_atan_bit_for_bit() {
        let mut seed = 0x2545_f491_4f6c_dd1d_u64;
        for exponent in -330..=-8 {
            for _ in 0..2000 {
                seed ^= seed << 13;
                seed ^= seed >> 7;
                seed ^= seed << 17;
                let mantissa = 1.0 + (seed >> 12) as f64 / (1u64 << 52) as f64;
                let sign = if seed & 1 == 0 { 1.0 } else { -1.0 };
                let x = sign * mantissa * 10f64.powi(exponent);
                assert_eq!(atan_of_small(x).to_bits(), x.atan().to_bits(), "x = {x:e}");
            }
        }
        for x in [0.0, -0.0, 1e-8, -1e-8, 1e-8f64.next_down(), 0.5, f64::INFINITY, f64::MIN_POSITIVE / 3.0] {
            assert_eq!(atan_of_small(x).to_bits(), x.atan().to_bits(), "x = {x:e}");
        }
    }

    #[test]
    fn decay_cache_gives_the_factors_of_each_exact_step() {
        let oscillators = PhaseOscillators { frequency_hz: 0.9, coupling: 2.5 };
        let mut cache = DecayCache::new(&oscillators, 3.0);
        // The steps of a master at t_k = k·1 ms: more distinct values than entries,
        // alternating, as in a real run.
        let steps: Vec<f64> = (0..3000).map(|k| (k + 1) as f64 * 1e-3 - k as f64 * 1e-3).collect();
        let distinct: std::collections::BTreeSet<u64> = steps.iter().map(|h| h.to_bits()).collect();
        assert!(distinct.len() > 4, "{} distinct steps", distinct.len());
        for &dt in steps.iter().chain([0.0, 2e-3, 1e-3, 5e-4, 1e-3, 7e-3, 2e-3].iter()) {
            assert_eq!(cache.get(&oscillators, 3.0, dt), StepDecay::new(&oscillators, 3.0, dt), "dt = {dt:e}");
        }
    }

    #[test]
    fn filter_follows_the_closed_form_offset_decay() {
        let mut cpg = cpg(Integrator::ExactFlow, [0.0, PI]);
        let offset0: Vec<f64> = (0..3)
            .map(|i| cpg.signal(Leg::Left, i) - cpg.curve(i).value(0.0))
            .collect();
        let t = 0.8;
        cpg.step(t);
        for (i, e0) in offset0.into_iter().enumerate() {
            let expected = cpg.curve(i).value(cpg.phase(Leg::Left)) + e0 * (-3.0 * t).exp();
            assert!((cpg.signal(Leg::Left, i) - expected).abs() < 1e-12);
        }
    }

    #[test]
    fn filter_alone_can_go_negative_from_non_negative_inputs() {
        // Why the controller clamps k and b: the curve starts at 300 (phase 0) and falls to 0
        // at phase 0.4 while y(0) = 0, so y ≈ curve − 300·e^{−ct} < 0 shortly after the start.
        let oscillators = PhaseOscillators {
            frequency_hz: 1.0,
            coupling: 1.5,
        };
        let mut cpg = Cpg::new(
            oscillators,
            3.0,
            Integrator::ExactFlow,
            test_curves(),
            [0.0, PI],
            &[0.0; 3],
        )
        .unwrap();
        assert!(cpg.curve(1).value_range().0 >= 0.0);
        let mut minimum = f64::INFINITY;
        for _ in 0..200 {
            cpg.step(1e-3);
            minimum = minimum.min(cpg.signal(Leg::Left, 1));
        }
        assert!(
            minimum < -100.0,
            "expected the unclamped filter to dip below zero, min {minimum}"
        );
    }

    #[test]
    fn invalid_settings_are_rejected_with_their_name() {
        let oscillators = PhaseOscillators {
            frequency_hz: 1.0,
            coupling: -1.0,
        };
        let err = Cpg::new(
            oscillators,
            3.0,
            Integrator::ExactFlow,
            test_curves(),
            [0.0, PI],
            &[0.0, 1.0, 2.0],
        )
        .unwrap_err();
        assert!(
            matches!(
                err,
                CpgError::InvalidSetting {
                    name: "coupling",
                    ..
                }
            ),
            "{err}"
        );
        let oscillators = PhaseOscillators {
            frequency_hz: 1.0,
            coupling: 1.0,
        };
        let err = Cpg::new(
            oscillators,
            3.0,
            Integrator::Rk4 { max_step: 0.0 },
            test_curves(),
            [0.0, PI],
            &[0.0, 1.0, 2.0],
        )
        .unwrap_err();
        assert!(
            matches!(
                err,
                CpgError::InvalidSetting {
                    name: "max_step",
                    ..
                }
            ),
            "{err}"
        );
        let err = Cpg::new(
            oscillators,
            3.0,
            Integrator::ExactFlow,
            test_curves(),
            [0.0, PI],
            &[0.0],
        )
        .unwrap_err();
        assert_eq!(
            err,
            CpgError::SignalCount {
                curves: 3,
                initial: 1
            }
        );
    }

    // ---- Foot-load feedback (docs/closed-loop-cpg.md)

    /// A deterministic pseudo-random number in [0, 1) (xorshift), for load signals.
    fn noise(seed: &mut u64) -> f64 {
        *seed ^= *seed << 13;
        *seed ^= *seed >> 7;
        *seed ^= *seed << 17;
        (*seed >> 11) as f64 / (1u64 << 53) as f64
    }

    fn with_feedback(integrator: Integrator, phases: [f64; 2], feedback: LoadFeedback) -> Cpg {
        cpg(integrator, phases).with_feedback(feedback).unwrap()
    }

    fn reset(gain: f64) -> LoadFeedback {
        LoadFeedback { reset_gain: gain, ..LoadFeedback::default() }
    }

    /// Every bit of the state the outputs are computed from.
    fn state_bits(cpg: &Cpg) -> Vec<u64> {
        let lanes = [Lane::Signal, Lane::Value, Lane::Slope].into_iter().flat_map(|lane| cpg.lanes.lane(lane).to_vec());
        cpg.phases.into_iter().chain(cpg.rates_now).chain([cpg.lock_cotangent]).chain(lanes).map(f64::to_bits).collect()
    }

    /// All gains zero: no feedback state, and any loads (here random, up to 2 kN, some
    /// negative) give the open-loop trajectory bit for bit, with either integrator.
    #[test]
    fn zero_gains_are_the_open_loop_bit_for_bit_whatever_the_loads() {
        let settings = LoadFeedback { reset_phase: 1.0, adapt_phase: 2.0, load_threshold: 10.0, ..LoadFeedback::default() };
        assert!(!settings.is_active());
        for integrator in [Integrator::ExactFlow, Integrator::Rk4 { max_step: 1e-4 }] {
            let mut open = cpg(integrator, [0.4, 2.0]);
            let mut fed = with_feedback(integrator, [0.4, 2.0], settings);
            assert!(!fed.has_feedback());
            let mut seed = 0x1234_5678_9abc_def1_u64;
            for k in 0..20_000 {
                let dt = if k % 5 == 2 { 2e-3 } else { 1e-3 };
                let loads = [2000.0 * noise(&mut seed) - 100.0, 2000.0 * noise(&mut seed) - 100.0];
                open.step(dt);
                fed.step_with_loads(dt, loads).unwrap();
                assert_eq!(state_bits(&fed), state_bits(&open), "{integrator:?} step {k}");
            }
            assert_eq!((fed.frequency_now(), fed.heel_strikes()), (1.0, 0));
        }
    }

    /// With gains set but no event and no pull (loads below the threshold; or equal on both
    /// feet, which teach nothing), the closed-loop path is the open-loop flow to the bit: the
    /// feedback adds nothing between its events. Strikes are still counted.
    #[test]
    fn closed_loop_between_events_is_the_open_loop_flow_bit_for_bit() {
        let cases = [
            (LoadFeedback { reset_gain: 1.0, ..LoadFeedback::default() }, false),
            (LoadFeedback { adapt_gain: 5.0, ..LoadFeedback::default() }, true),
        ];
        for integrator in [Integrator::ExactFlow, Integrator::Rk4 { max_step: 1e-4 }] {
            for (settings, equal_loads) in cases {
                let mut open = cpg(integrator, [0.4, 2.0]);
                let mut fed = with_feedback(integrator, [0.4, 2.0], settings);
                let mut seed = 0x0bad_cafe_u64;
                for k in 0..5000 {
                    let loads = if equal_loads {
                        // Steps of 0 and 800 N, on both feet at once: strikes without a pull.
                        [800.0 * ((k / 700) % 2) as f64; 2]
                    } else {
                        [49.0 * noise(&mut seed), 49.0 * noise(&mut seed)]
                    };
                    open.step(1e-3);
                    fed.step_with_loads(1e-3, loads).unwrap();
                    assert_eq!(state_bits(&fed), state_bits(&open), "{integrator:?} {settings:?} step {k}");
                }
                assert_eq!(fed.frequency_now(), 1.0);
                // Landings at 0.7, 2.1, 3.5 and 4.9 s, on both feet.
                assert_eq!(fed.heel_strikes(), if equal_loads { 2 * 4 } else { 0 }, "{settings:?}");
            }
        }
    }

    /// Runs `cpg` unloaded for `seconds` (which arms both legs).
    fn unloaded(cpg: &mut Cpg, seconds: f64) {
        for _ in 0..(seconds / 1e-3).round() as usize {
            cpg.step_with_loads(1e-3, [0.0; 2]).unwrap();
        }
    }

    /// A heel strike with gain 1 puts the striking leg's phase on the target to rounding, with
    /// gain 0.5 halfway there; the signals do not move (the offsets take the jump), the other
    /// leg is untouched at the strike, and `cot(ψ/2)` and the curves follow the new phases.
    #[test]
    fn phase_resetting_moves_the_striking_leg_by_the_gain_times_its_error() {
        for integrator in [Integrator::ExactFlow, Integrator::Rk4 { max_step: 1e-4 }] {
            for (gain, target) in [(1.0, 0.0), (0.5, 0.0), (1.0, 5.5), (0.25, 3.0)] {
                let settings = LoadFeedback { reset_gain: gain, reset_phase: target, ..LoadFeedback::default() };
                let mut cpg = with_feedback(integrator, [0.0, PI], settings);
                unloaded(&mut cpg, 1.3);
                let before = cpg.clone();
                let error_before = phase_error(target, before.phase(Leg::Left));
                assert!(error_before.abs() > 0.5, "a strike off target: {error_before}");
                cpg.heel_strike_rule([600.0, 0.0]);
                let error_after = phase_error(target, cpg.phase(Leg::Left));
                assert!(
                    (error_after - (1.0 - gain) * error_before).abs() < 1e-14,
                    "{integrator:?} gain {gain}: error {error_before} → {error_after}"
                );
                assert_eq!(cpg.phase(Leg::Right), before.phase(Leg::Right));
                assert_eq!(cpg.heel_strikes(), 1);
                for leg in Leg::ALL {
                    for c in 0..cpg.curve_count() {
                        assert_eq!(cpg.signal(leg, c), before.signal(leg, c), "y is continuous");
                        let (value, _) = cpg.curve(c).value_and_derivative(cpg.phase(leg));
                        assert_eq!(cpg.lanes.leg(Lane::Value, leg.index())[c], value);
                    }
                }
                let expected_lock = half_cotangent(wrap_phase(cpg.phase(Leg::Right) - cpg.phase(Leg::Left), TAU));
                assert_eq!(cpg.lock_cotangent, expected_lock);
            }
        }
    }

    /// Through `step_with_loads`: the strike's step ends one step's flow past the target, and
    /// the set-points stay continuous across it (no jump larger than a step's motion).
    #[test]
    fn a_strike_through_the_step_lands_on_the_target_and_keeps_the_signals_continuous() {
        let mut cpg = with_feedback(Integrator::ExactFlow, [0.0, PI], reset(1.0));
        unloaded(&mut cpg, 1.3);
        let before: Vec<f64> = (0..3).map(|c| cpg.signal(Leg::Left, c)).collect();
        let h = 1e-3;
        cpg.step_with_loads(h, [600.0, 0.0]).unwrap();
        // φ̇_L = ω − K·sin ψ: at most (2π + 1.5)·h past the target.
        let moved = phase_error(cpg.phase(Leg::Left), 0.0);
        assert!(moved > 0.0 && moved < (TAU + 1.5) * h, "{moved}");
        for (c, y0) in before.into_iter().enumerate() {
            // The curves' slopes times φ̇ plus the filter's pull c·(curve − y): well under 1 a step.
            let y = cpg.signal(Leg::Left, c);
            assert!((y - y0).abs() < 2.0, "curve {c}: {y0} → {y}");
        }
    }

    /// After a left leg's full reset the coupling restores the half-cycle lock: the right leg
    /// follows by half the jump and the left keeps the other half (the mean phase moves by
    /// κ·error/2), against an open-loop twin.
    #[test]
    fn the_other_leg_follows_a_reset_through_the_coupling() {
        let mut closed = with_feedback(Integrator::ExactFlow, [0.0, PI], reset(1.0));
        let mut open = cpg(Integrator::ExactFlow, [0.0, PI]);
        unloaded(&mut closed, 1.3);
        unloaded(&mut open, 1.3);
        let jump = phase_error(0.0, closed.phase(Leg::Left));
        // The left foot lands and stays loaded (one strike); K = 1.5: the lock error decays
        // as e^{−3t}.
        for _ in 0..6000 {
            closed.step_with_loads(1e-3, [600.0, 0.0]).unwrap();
            open.step(1e-3);
        }
        assert_eq!(closed.heel_strikes(), 1);
        assert!(locking_error(closed.phases()) < 1e-6, "{:?}", closed.phases());
        for leg in Leg::ALL {
            let shift = phase_error(closed.phase(leg), open.phase(leg));
            assert!((shift - 0.5 * jump).abs() < 1e-6, "{leg:?}: {shift} against half of {jump}");
        }
    }

    /// Contact chatter: a foot that bounces off and back within the refractory half cycle
    /// strikes once; after it, a new landing strikes again; a load held on through the end of
    /// the refractory period is no strike (the foot must be seen unloaded first); and the
    /// standing start, both feet loaded, is none either.
    #[test]
    fn chatter_within_the_refractory_period_does_not_re_trigger() {
        let mut cpg = with_feedback(Integrator::ExactFlow, [0.0, PI], reset(1.0));
        let run = |cpg: &mut Cpg, seconds: f64, loads: &dyn Fn(usize) -> [f64; 2]| {
            for k in 0..(seconds / 1e-3).round() as usize {
                cpg.step_with_loads(1e-3, loads(k)).unwrap();
            }
        };
        run(&mut cpg, 0.5, &|_| [400.0, 400.0]);
        assert_eq!(cpg.heel_strikes(), 0, "standing is no strike");
        run(&mut cpg, 0.2, &|_| [0.0, 400.0]);
        // Landing with bounces: 20 ms on, 10 ms off, for 0.3 s (within half a cycle at 1 Hz).
        run(&mut cpg, 0.3, &|k| [if k % 30 < 20 { 500.0 } else { 10.0 }, 400.0]);
        assert_eq!(cpg.heel_strikes(), 1);
        let after_first = cpg.phase(Leg::Left);
        // Held on past the refractory period: no strike.
        run(&mut cpg, 0.4, &|_| [500.0, 400.0]);
        assert_eq!(cpg.heel_strikes(), 1);
        assert_ne!(cpg.phase(Leg::Left), after_first);
        // Lifted and landed again: a strike.
        run(&mut cpg, 0.1, &|_| [0.0, 400.0]);
        run(&mut cpg, 1e-3, &|_| [500.0, 400.0]);
        assert_eq!(cpg.heel_strikes(), 2);
        assert!(phase_error(0.0, cpg.phase(Leg::Left)).abs() < (TAU + 1.5) * 1e-3, "{}", cpg.phase(Leg::Left));
    }

    /// Loads of a walker whose gait runs at `f_in` Hz: each foot's share of the weight W varies
    /// as `(1 ± cos(θ − φ_F))/2`, θ = 2π·f_in·t (the left foot's load share peaks at θ = φ_F).
    fn sinusoidal_loads(t: f64, f_in: f64) -> [f64; 2] {
        let weight = 700.0;
        let c = (TAU * f_in * t - DEFAULT_ADAPT_PHASE).cos();
        [0.5 * weight * (1.0 + c), 0.5 * weight * (1.0 - c)]
    }

    /// Loads of a stance of 60 % of the cycle on each foot, weight shared in double support
    /// (ramps of 10 % at either end), the left's heel strike at θ = 0.
    fn stance_loads(t: f64, f_in: f64) -> [f64; 2] {
        let weight = 700.0;
        let leg = |cycle: f64| -> f64 {
            let x = cycle.rem_euclid(1.0);
            if x < 0.1 { x / 0.1 } else if x < 0.5 { 1.0 } else if x < 0.6 { (0.6 - x) / 0.1 } else { 0.0 }
        };
        let cycle = f_in * t;
        [weight * leg(cycle), weight * leg(cycle + 0.5)].map(|g| g.min(weight))
    }

    /// Righetti, Buchli and Ijspeert's result: fed a periodic teaching signal, the adaptive
    /// oscillator's frequency converges to the signal's. From 1 Hz to inputs of 0.8 and 1.2 Hz
    /// (inside the bounds [0.5, 1.3]), with sinusoidal and with stance-shaped loads, ε = 2: the
    /// mean frequency over 60-80 s is within 0.001 Hz of the input's. It keeps a ripple at
    /// twice the gait frequency (the teaching product's second harmonic: ω̇ oscillates by ε/4
    /// rad/s² at 2ω, so f by ε/(32π²·f) Hz, 0.008 Hz at 0.8 Hz), within 0.02 Hz.
    #[test]
    fn adaptive_frequency_converges_to_the_frequency_of_the_loads() {
        let settings = LoadFeedback { adapt_gain: 2.0, ..LoadFeedback::default() };
        for f_in in [0.8, 1.2] {
            for (shape, loads) in [("sine", sinusoidal_loads as fn(f64, f64) -> [f64; 2]), ("stance", stance_loads)] {
                let mut cpg = with_feedback(Integrator::ExactFlow, [0.0, PI], settings);
                let h = 1e-3;
                let (mut worst, mut sum) = (0.0f64, 0.0);
                for k in 0..80_000 {
                    cpg.step_with_loads(h, loads(k as f64 * h, f_in)).unwrap();
                    if k >= 60_000 {
                        worst = worst.max((cpg.frequency_now() - f_in).abs());
                        sum += cpg.frequency_now();
                    }
                }
                let mean = sum / 20_000.0;
                assert!((mean - f_in).abs() < 1e-3, "{shape} at {f_in} Hz: mean {mean} Hz");
                assert!(worst < 0.02, "{shape} at {f_in} Hz: off by up to {worst} Hz");
            }
        }
    }

    /// Loads of a gait faster than the upper bound: the frequency climbs to it and stays
    /// within the bounds.
    #[test]
    fn adapted_frequency_stays_within_its_bounds() {
        let settings = LoadFeedback { adapt_gain: 5.0, frequency_max_hz: 1.1, ..LoadFeedback::default() };
        let mut cpg = with_feedback(Integrator::ExactFlow, [0.0, PI], settings);
        let (mut lowest, mut highest) = (f64::INFINITY, 0.0f64);
        for k in 0..40_000 {
            cpg.step_with_loads(1e-3, sinusoidal_loads(k as f64 * 1e-3, 1.25)).unwrap();
            lowest = lowest.min(cpg.frequency_now());
            highest = highest.max(cpg.frequency_now());
        }
        assert_eq!(highest, 1.1);
        assert!(lowest >= 0.5, "{lowest}");
        assert!(cpg.phase_rates().iter().all(|r| r.is_finite()));
    }

    /// A non-finite load is refused with its name and changes nothing; open loop it plays no
    /// part (as today's controller, which has no such input).
    #[test]
    fn non_finite_loads_are_refused_only_with_feedback() {
        let mut closed = with_feedback(Integrator::ExactFlow, [0.0, PI], reset(0.5));
        closed.step_with_loads(1e-3, [0.0, 0.0]).unwrap();
        let before = closed.clone();
        for (loads, leg) in [([f64::NAN, 0.0], "l"), ([0.0, f64::INFINITY], "r"), ([f64::NEG_INFINITY, f64::NAN], "l")] {
            let error = closed.step_with_loads(1e-3, loads).unwrap_err();
            let value = if leg == "l" { loads[0] } else { loads[1] };
            assert!(
                matches!(error, StepError::NonFiniteLoad { leg: l, value: v } if l == leg && v.to_bits() == value.to_bits()),
                "{error:?}"
            );
            assert!(error.to_string().contains(&format!("grf_{leg}.y")), "{error}");
            assert_eq!(closed, before);
        }
        let mut open = cpg(Integrator::ExactFlow, [0.0, PI]);
        let mut twin = open.clone();
        open.step_with_loads(1e-3, [f64::NAN, f64::INFINITY]).unwrap();
        twin.step(1e-3);
        assert_eq!(state_bits(&open), state_bits(&twin));
    }

    /// Bad feedback settings are refused by name when feedback is added (and when a state with
    /// them is read back); settings with zero gains are not checked by the CPG (the
    /// controller's validation checks every value).
    #[test]
    fn invalid_feedback_settings_are_refused_with_their_name() {
        let refused = |settings: LoadFeedback| match cpg(Integrator::ExactFlow, [0.0, PI]).with_feedback(settings) {
            Err(CpgError::InvalidSetting { name, .. }) => name,
            other => panic!("{settings:?} accepted: {other:?}"),
        };
        let on = reset(0.5);
        assert_eq!(refused(LoadFeedback { reset_gain: 1.5, ..on }), "reset_gain");
        assert_eq!(refused(LoadFeedback { reset_gain: f64::NAN, adapt_gain: 1.0, ..on }), "reset_gain");
        assert_eq!(refused(LoadFeedback { adapt_gain: -1.0, ..on }), "adapt_gain");
        assert_eq!(refused(LoadFeedback { adapt_gain: f64::INFINITY, ..on }), "adapt_gain");
        assert_eq!(refused(LoadFeedback { load_threshold: 0.0, ..on }), "load_threshold");
        assert_eq!(refused(LoadFeedback { reset_phase: f64::NAN, ..on }), "reset_phase");
        assert_eq!(refused(LoadFeedback { frequency_min_hz: 0.0, ..on }), "frequency_min");
        assert_eq!(refused(LoadFeedback { frequency_max_hz: 0.4, ..on }), "frequency_max");
        assert_eq!(refused(LoadFeedback { frequency_min_hz: 1.1, ..on }), "frequency");
        let off = cpg(Integrator::ExactFlow, [0.0, PI]).with_feedback(LoadFeedback { load_threshold: -1.0, ..LoadFeedback::default() });
        assert!(!off.unwrap().has_feedback());
    }

    /// The closed loop's state survives a JSON round trip (an FMU state) and continues bit for
    /// bit; a damaged one is refused when read.
    #[test]
    fn closed_loop_states_round_trip_and_damaged_ones_are_refused() {
        let settings = LoadFeedback { reset_gain: 0.7, adapt_gain: 3.0, ..LoadFeedback::default() };
        let mut cpg = with_feedback(Integrator::ExactFlow, [0.0, PI], settings);
        for k in 0..1700 {
            cpg.step_with_loads(1e-3, stance_loads(k as f64 * 1e-3, 1.1)).unwrap();
        }
        assert!(cpg.heel_strikes() >= 2 && cpg.frequency_now() != 1.0);
        let json = serde_json::to_value(&cpg).unwrap();
        let mut back: Cpg = serde_json::from_value(json.clone()).unwrap();
        assert_eq!(back, cpg);
        for k in 1700..3000 {
            let loads = stance_loads(k as f64 * 1e-3, 1.1);
            cpg.step_with_loads(1e-3, loads).unwrap();
            back.step_with_loads(1e-3, loads).unwrap();
        }
        assert_eq!(state_bits(&back), state_bits(&cpg));
        assert_eq!((back.frequency_now(), back.heel_strikes()), (cpg.frequency_now(), cpg.heel_strikes()));
        for (field, value) in [("frequency_hz", 2.0), ("refractory", -1.0), ("pull", f64::NAN)] {
            let mut edited = json.clone();
            edited["feedback"][field] = if field == "refractory" { serde_json::json!([value, 0.0]) } else { serde_json::json!(value) };
            assert!(serde_json::from_value::<Cpg>(edited).is_err(), "{field} = {value}");
        }
        let mut edited = json;
        edited["feedback"]["settings"]["reset_gain"] = 2.0.into();
        let error = serde_json::from_value::<Cpg>(edited).unwrap_err().to_string();
        assert!(error.contains("reset_gain"), "{error}");
    }

    /// RK4 integrates the same closed loop (the same events, the same held rates) and agrees
    /// with the exact flow to its accuracy.
    #[test]
    fn rk4_and_the_exact_flow_agree_in_closed_loop() {
        let settings = LoadFeedback { reset_gain: 0.8, adapt_gain: 3.0, ..LoadFeedback::default() };
        let mut exact = with_feedback(Integrator::ExactFlow, [0.3, 2.0], settings);
        let mut rk4 = with_feedback(Integrator::Rk4 { max_step: 1e-4 }, [0.3, 2.0], settings);
        for k in 0..5000 {
            let loads = stance_loads(k as f64 * 1e-3, 0.9);
            exact.step_with_loads(1e-3, loads).unwrap();
            rk4.step_with_loads(1e-3, loads).unwrap();
        }
        assert_eq!(exact.heel_strikes(), rk4.heel_strikes());
        assert!(exact.heel_strikes() >= 8, "{}", exact.heel_strikes());
        assert!((exact.frequency_now() - rk4.frequency_now()).abs() < 1e-9);
        for leg in Leg::ALL {
            assert!(phase_error(exact.phase(leg), rk4.phase(leg)).abs() < 1e-9);
            for c in 0..3 {
                let (a, b) = (exact.signal(leg, c), rk4.signal(leg, c));
                assert!((a - b).abs() < 1e-6 * (1.0 + b.abs()), "{leg:?} {c}: {a} vs {b}");
            }
        }
    }
}
