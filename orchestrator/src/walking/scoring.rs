//! Stop ("explode") rules (SPEC 4.2) and fitness functions (SPEC 4.3) of a walking run.
//!
//! These are plain functions of the sampled run, shared by the FMI path, the in-process
//! (monolithic) path and the optimiser, so every score is computed by the same code.

use serde::{Deserialize, Serialize};

/// The six actuated leg joints, in the order used everywhere (SPEC 7).
pub const JOINTS: [&str; 6] = ["hip_l", "knee_l", "ankle_l", "hip_r", "knee_r", "ankle_r"];

/// Longest walking run (s).
pub const MAX_RUN_TIME: f64 = 10.0;

/// Table 1 joint range [θmin, θmax] (rad) for hip, knee, ankle.
pub const TABLE1_RANGE: [(f64, f64); 3] = [(-0.38, 0.74), (-1.21, 0.10), (-0.84, 0.39)];

/// How far (rad) past its Table 1 range a joint may go before the run is stopped.
pub const EXPLODE_MARGIN: f64 = 0.2;

/// Allowed centre-of-mass height (m), exclusive bounds.
pub const COM_HEIGHT_RANGE: (f64, f64) = (0.4, 1.5);

/// Why a walking run ended.
#[derive(Debug, Clone, PartialEq, Serialize, Deserialize)]
#[serde(tag = "reason", rename_all = "snake_case")]
pub enum StopReason {
    /// Reached the stop time.
    Completed,
    /// A leg joint left [θmin − 0.2, θmax + 0.2].
    JointOutOfRange { joint: String, angle: f64 },
    /// The centre of mass left (0.4, 1.5) m.
    ComHeight { height: f64 },
    /// A monitored value was NaN or infinite.
    NonFinite { variable: String },
    /// An FMU call failed (e.g. the body's solver refused a step).
    SlaveFailed { message: String },
}

impl std::fmt::Display for StopReason {
    fn fmt(&self, f: &mut std::fmt::Formatter<'_>) -> std::fmt::Result {
        match self {
            StopReason::Completed => write!(f, "completed"),
            StopReason::JointOutOfRange { joint, angle } => {
                write!(f, "{joint} out of range ({angle:.3} rad)")
            }
            StopReason::ComHeight { height } => write!(f, "centre of mass height {height:.3} m out of (0.4, 1.5)"),
            StopReason::NonFinite { variable } => write!(f, "non-finite {variable}"),
            StopReason::SlaveFailed { message } => write!(f, "FMU failure: {message}"),
        }
    }
}

/// One communication point of a walking run: what the stop rules and the score need.
#[derive(Debug, Clone, Copy, Default, PartialEq)]
pub struct WalkingSample {
    /// s
    pub time: f64,
    /// Leg joint angles (rad), [`JOINTS`] order.
    pub angles: [f64; 6],
    /// Leg joint velocities (rad/s), [`JOINTS`] order.
    pub velocities: [f64; 6],
    /// Exoskeleton torques applied over the next step (N·m), [`JOINTS`] order.
    pub torques: [f64; 6],
    /// Centre-of-mass height (m).
    pub com_y: f64,
    /// Pelvis forward position (m).
    pub pelvis_x: f64,
    /// Vertical ground reaction force of the left and right foot (N), each the mean over the
    /// step that ended here (the body's `grf_<side>.y`).
    pub grf_y: [f64; 2],
}

/// The stop rules of SPEC 4.2.
#[derive(Debug, Clone, Copy, PartialEq)]
pub struct StopRules {
    /// Allowed angle range (rad) per joint, [`JOINTS`] order.
    pub joint_ranges: [(f64, f64); 6],
    /// Allowed centre-of-mass height (m), exclusive.
    pub com_height: (f64, f64),
    /// A floor that is not flat (a disturbance's step or slope): the centre-of-mass height is
    /// then measured from the surface under the pelvis. `None`: from the flat floor.
    pub terrain: Option<crate::walking::disturbance::Terrain>,
}

impl Default for StopRules {
    /// Table 1 ranges widened by 0.2 rad; centre of mass within (0.4, 1.5) m.
    fn default() -> Self {
        StopRules::for_ranges(TABLE1_RANGE)
    }
}

impl StopRules {
    /// The rules for a body whose hip, knee and ankle (both legs) have the passive ranges
    /// `[θmin, θmax]` (rad) of `ranges`, widened by [`EXPLODE_MARGIN`].
    pub fn for_ranges(ranges: [(f64, f64); 3]) -> Self {
        let mut joint_ranges = [(0.0, 0.0); 6];
        for (i, range) in joint_ranges.iter_mut().enumerate() {
            let (lo, hi) = ranges[i % 3];
            *range = (lo - EXPLODE_MARGIN, hi + EXPLODE_MARGIN);
        }
        StopRules {
            joint_ranges,
            com_height: COM_HEIGHT_RANGE,
            terrain: None,
        }
    }
}

impl StopRules {
    /// The first rule `sample` breaks, if any. Non-finite values are checked first (a NaN
    /// compares false with every bound and would otherwise slip through).
    #[inline]
    pub fn check(&self, sample: &WalkingSample) -> Option<StopReason> {
        // Every communication point passes through here and almost all pass: one branch-free
        // test first, then the rules one by one (in their order of precedence) for a sample
        // that breaks one.
        // The sum of the values is finite if they all are (it may overflow for huge finite
        // values: then the rules below find nothing broken and the sample passes after all).
        let mut sum = [sample.com_y, sample.pelvis_x];
        for j in 0..6 {
            sum[j % 2] += sample.angles[j] + sample.velocities[j] + sample.torques[j];
        }
        let mut pass = (sum[0] + sum[1]).abs() < f64::INFINITY;
        for j in 0..6 {
            let (lo, hi) = self.joint_ranges[j];
            pass &= (sample.angles[j] >= lo) & (sample.angles[j] <= hi);
        }
        let (lo, hi) = self.com_height;
        let com_y = self.com_above_floor(sample);
        pass &= (com_y > lo) & (com_y < hi);
        if pass {
            None
        } else {
            self.broken_rule(sample)
        }
    }

    /// [`StopRules::check`] for a sample that failed its combined test.
    #[cold]
    #[inline(never)]
    fn broken_rule(&self, sample: &WalkingSample) -> Option<StopReason> {
        for (i, joint) in JOINTS.iter().enumerate() {
            for (value, what) in [
                (sample.angles[i], "angle"),
                (sample.velocities[i], "velocity"),
                (sample.torques[i], "torque"),
            ] {
                if !value.is_finite() {
                    return Some(StopReason::NonFinite {
                        variable: format!("{joint}.{what}"),
                    });
                }
            }
        }
        for (value, name) in [(sample.com_y, "com.y"), (sample.pelvis_x, "pelvis.x")] {
            if !value.is_finite() {
                return Some(StopReason::NonFinite { variable: name.into() });
            }
        }
        for (i, joint) in JOINTS.iter().enumerate() {
            let (lo, hi) = self.joint_ranges[i];
            let angle = sample.angles[i];
            if angle < lo || angle > hi {
                return Some(StopReason::JointOutOfRange {
                    joint: (*joint).into(),
                    angle,
                });
            }
        }
        let (lo, hi) = self.com_height;
        let com_y = self.com_above_floor(sample);
        if com_y <= lo || com_y >= hi {
            return Some(StopReason::ComHeight { height: com_y });
        }
        None
    }

    /// The centre of mass's height above the floor under the pelvis (the flat floor's
    /// height is part of the rules' range, as before terrain existed).
    #[inline(always)]
    fn com_above_floor(&self, sample: &WalkingSample) -> f64 {
        match &self.terrain {
            None => sample.com_y,
            Some(terrain) => sample.com_y - terrain.height_at(sample.pelvis_x),
        }
    }
}

/// What a run achieved: the terms of the fitness functions.
#[derive(Debug, Clone, Copy, Default, PartialEq, Serialize, Deserialize)]
pub struct RunMetrics {
    /// Seconds simulated (≤ 10): the report's Time.
    pub time: f64,
    /// ∫ Σ_joints |τ_exo| dt (N·m·s): the report's Torque_active. Torques are held over each
    /// communication step, so the integral is the exact sum h·Σ|τ(t_k)|.
    pub torque_active: f64,
    /// ∫ Σ_joints max(τ_exo · θ̇, 0) dt (J): positive mechanical work of the exoskeleton
    /// (reported, not used by the fitness functions), θ̇ sampled at the start of each step.
    pub positive_work: f64,
    /// Forward displacement of the pelvis (m), signed: the report's Distance.
    pub distance: f64,
    /// ∫ Σ_joints τ_exo² dt (N²·m²·s), exact for the held torques: the effort of
    /// [`FitnessKind::Effort`].
    #[serde(default)]
    pub torque_squared: f64,
    /// Seconds simulated after the start-up ([`STARTUP_TIME`]); 0 for a shorter run.
    #[serde(default)]
    pub steady_time: f64,
    /// Forward displacement of the pelvis over [`RunMetrics::steady_time`] (m).
    #[serde(default)]
    pub steady_distance: f64,
    /// Body mass (kg), the body's `mass.total`; 0 when the body does not report it.
    #[serde(default)]
    pub body_mass: f64,
    /// Body weight (N): [`RunMetrics::body_mass`] times the body's `gravity`.
    #[serde(default)]
    pub body_weight: f64,
    /// Largest vertical ground reaction force of either foot after the start-up, force-plate
    /// filtered ([`crate::gait::zero_lag_lowpass`] at [`crate::gait::FORCE_PLATE_CUTOFF_HZ`]), in
    /// body weights; 0 when not measured.
    #[serde(default)]
    pub peak_grf_bw: f64,
    /// ∫ Σ_feet max(F̃_y / BW − limit, 0) dt after the start-up (BW·s), F̃ filtered as for
    /// [`RunMetrics::peak_grf_bw`], the limit [`Fitness::grf_limit`]; 0 when not measured.
    #[serde(default)]
    pub grf_excess: f64,
    /// Mean Pearson correlation of the right hip, knee and ankle angles with Winter's cycle
    /// over the strides after the start-up; 0 when not measured.
    #[serde(default)]
    pub winter_correlation: [f64; 3],
}

impl RunMetrics {
    /// Mean forward speed (m/s) over the run.
    pub fn mean_speed(&self) -> f64 {
        if self.time > 0.0 {
            self.distance / self.time
        } else {
            0.0
        }
    }

    /// Mean forward speed (m/s) after the start-up; 0 for a run that ended before it.
    pub fn steady_speed(&self) -> f64 {
        if self.steady_time > 0.0 {
            self.steady_distance / self.steady_time
        } else {
            0.0
        }
    }

    /// The squared-torque cost of transport E = ∫Στ² dt / (m·g·max(D, 1 m)) (N·m·s), m the
    /// total mass, exoskeleton included; infinite or NaN without a body weight.
    pub fn effort(&self) -> f64 {
        self.torque_squared / (self.body_weight * self.distance.max(1.0))
    }

    /// Mean of Σ_joints |τ| over the run (N·m).
    pub fn mean_abs_torque(&self) -> f64 {
        if self.time > 0.0 {
            self.torque_active / self.time
        } else {
            0.0
        }
    }
}

/// The start-up excluded from the steady speed and the force limit (s): the walker starts
/// from standing and needs about a stride to reach its gait.
pub const STARTUP_TIME: f64 = 1.0;

/// Accumulates [`RunMetrics`] from samples.
#[derive(Debug, Clone, Default)]
pub struct MetricsAccumulator {
    start: Option<WalkingSample>,
    /// The first sample at or after the start-up.
    steady_start: Option<WalkingSample>,
    last: WalkingSample,
    torque_active: f64,
    torque_squared: f64,
    positive_work: f64,
    /// Keep the feet's vertical forces and the right leg's angles of every sample (for the
    /// force and gait-likeness terms of the effort).
    record: bool,
    forces: Vec<[f64; 2]>,
    right_angles: Vec<[f64; 3]>,
}

impl MetricsAccumulator {
    pub fn new() -> Self {
        Self::default()
    }

    /// An accumulator that also keeps every sample's vertical foot forces
    /// ([`MetricsAccumulator::forces`]) and right-leg angles
    /// ([`MetricsAccumulator::right_angles`]).
    pub fn recording() -> Self {
        MetricsAccumulator { record: true, ..Self::default() }
    }

    /// Forgets the run, keeping the buffers' memory (one run per evaluation).
    pub fn clear(&mut self) {
        let mut forces = std::mem::take(&mut self.forces);
        let mut right_angles = std::mem::take(&mut self.right_angles);
        forces.clear();
        right_angles.clear();
        *self = MetricsAccumulator { record: self.record, forces, right_angles, ..Self::default() };
    }

    /// Adds the communication point `sample`. The torque integral gains the step from the
    /// previous sample to this one, with the previous sample's (held) torques.
    #[inline]
    pub fn add(&mut self, sample: &WalkingSample) {
        match self.start {
            None => self.start = Some(*sample),
            Some(start) => {
                let h = sample.time - self.last.time;
                let mut abs_sum = 0.0;
                let mut square_sum = 0.0;
                let mut power = 0.0;
                for i in 0..6 {
                    let torque = self.last.torques[i];
                    abs_sum += torque.abs();
                    square_sum += torque * torque;
                    power += (torque * self.last.velocities[i]).max(0.0);
                }
                self.torque_active += h * abs_sum;
                self.torque_squared += h * square_sum;
                self.positive_work += h * power;
                if self.steady_start.is_none() && sample.time - start.time >= STARTUP_TIME - STEADY_TOLERANCE {
                    self.steady_start = Some(*sample);
                }
            }
        }
        if self.record {
            self.forces.push(sample.grf_y);
            self.right_angles.push([sample.angles[3], sample.angles[4], sample.angles[5]]);
        }
        self.last = *sample;
    }

    /// Applies the stop `rules` to `sample` and adds it: a sample that breaks a rule still
    /// counts (the run is scored up to it), except a non-finite one (the run counts up to the
    /// last finite sample). Returns the broken rule, which ends the run. (Always inlined: as a
    /// function of its own, called once per communication point, it cost 17 instructions a
    /// step more than the probe's inline code it replaced.)
    #[inline(always)]
    pub fn add_checked(&mut self, rules: &StopRules, sample: &WalkingSample) -> Option<StopReason> {
        match rules.check(sample) {
            None => {
                self.add(sample);
                None
            }
            Some(reason) => {
                if !matches!(reason, StopReason::NonFinite { .. }) {
                    self.add(sample);
                }
                Some(reason)
            }
        }
    }

    /// The metrics up to the last sample added (the recorded terms stay 0: see
    /// [`RecordedTerms::apply`]).
    pub fn metrics(&self) -> RunMetrics {
        match &self.start {
            None => RunMetrics::default(),
            Some(start) => {
                let (steady_time, steady_distance) = match &self.steady_start {
                    Some(s) => (self.last.time - s.time, self.last.pelvis_x - s.pelvis_x),
                    None => (0.0, 0.0),
                };
                RunMetrics {
                    time: self.last.time - start.time,
                    torque_active: self.torque_active,
                    positive_work: self.positive_work,
                    distance: self.last.pelvis_x - start.pelvis_x,
                    torque_squared: self.torque_squared,
                    steady_time,
                    steady_distance,
                    ..RunMetrics::default()
                }
            }
        }
    }

    pub fn last_sample(&self) -> &WalkingSample {
        &self.last
    }

    /// The vertical foot forces (N, left and right) of every sample added, when recording.
    pub fn forces(&self) -> &[[f64; 2]] {
        &self.forces
    }

    /// The right hip, knee and ankle angles (rad) of every sample added, when recording.
    pub fn right_angles(&self) -> &[[f64; 3]] {
        &self.right_angles
    }

    /// Time of the first sample (s).
    pub fn start_time(&self) -> Option<f64> {
        self.start.map(|s| s.time)
    }
}

/// Sample times are sums of communication steps: the start-up ends at the first sample within
/// this much (s) of [`STARTUP_TIME`] after the start.
const STEADY_TOLERANCE: f64 = 1e-9;

/// The terms of [`RunMetrics`] read from a run's recorded samples
/// ([`MetricsAccumulator::recording`]): body weight, forces and gait likeness.
#[derive(Debug, Clone, Copy)]
pub struct RecordedTerms<'a> {
    /// Body mass (kg).
    pub body_mass: f64,
    /// Gravitational acceleration (m/s²): body weight is `body_mass · gravity`.
    pub gravity: f64,
    /// Force limit (body weights).
    pub limit_bw: f64,
    /// Winter's cycle for [`RunMetrics::winter_correlation`]; `None` leaves it 0.
    pub normative: Option<&'a crate::plots::NormativeCycle>,
}

impl RecordedTerms<'_> {
    /// Sets `metrics`' body mass and weight and, from `accumulator`'s recorded samples (one
    /// per communication point, `step` s apart), the force terms and Winter correlations, all
    /// counted after the start-up only (the first stance from standing is not the gait). The
    /// forces are filtered as force-plate data are.
    pub fn apply(&self, metrics: &mut RunMetrics, accumulator: &MetricsAccumulator, step: f64) {
        metrics.body_mass = self.body_mass;
        let weight = self.body_mass * self.gravity;
        metrics.body_weight = weight;
        let forces = accumulator.forces();
        if !(weight > 0.0 && step > 0.0) || forces.is_empty() {
            return;
        }
        let first = ((STARTUP_TIME / step) - STEADY_TOLERANCE).ceil().max(0.0) as usize;
        let mut peak: f64 = 0.0;
        let mut excess = 0.0;
        for foot in 0..2 {
            let series: Vec<f64> = forces.iter().map(|f| f[foot] / weight).collect();
            // A step too coarse for the filter (its Nyquist frequency below the cutoff) holds
            // nothing the filter would remove: the samples are used as they are.
            let filtered = crate::gait::zero_lag_lowpass(&series, 1.0 / step, crate::gait::FORCE_PLATE_CUTOFF_HZ)
                .unwrap_or(series);
            for &f in filtered.iter().skip(first) {
                if !f.is_finite() {
                    // A force the body could not compute: no limit was kept (`max` would drop it).
                    peak = f64::INFINITY;
                    excess = f64::INFINITY;
                    break;
                }
                peak = peak.max(f);
                excess += (f - self.limit_bw).max(0.0) * step;
            }
        }
        metrics.peak_grf_bw = peak;
        metrics.grf_excess = excess;
        if let Some(normative) = self.normative {
            metrics.winter_correlation = winter_correlation(accumulator, step, normative);
        }
    }
}

/// The mean over the strides after the start-up (right heel strike to right heel strike) of
/// the Pearson correlation of the right hip, knee and ankle angles with Winter's cycle; 0 for
/// a joint without a whole stride (and for a stride whose angle stands still).
fn winter_correlation(accumulator: &MetricsAccumulator, step: f64, normative: &crate::plots::NormativeCycle) -> [f64; 3] {
    let start = accumulator.start_time().unwrap_or(0.0);
    let times: Vec<f64> = (0..accumulator.forces().len()).map(|k| start + k as f64 * step).collect();
    let right: Vec<f64> = accumulator.forces().iter().map(|f| f[1]).collect();
    let options = crate::gait::GaitOptions::default();
    let strikes = crate::gait::heel_strikes(&times, &right, &options, start + STARTUP_TIME);
    let angles = accumulator.right_angles();
    let last = angles.len().saturating_sub(1);
    // Linear interpolation between the communication points around the instant.
    let angle_at = |joint: usize, t: f64| {
        let position = ((t - start) / step).max(0.0);
        let k = (position.floor() as usize).min(last.saturating_sub(1));
        let w = (position - k as f64).clamp(0.0, 1.0);
        angles[k][joint] * (1.0 - w) + angles[(k + 1).min(last)][joint] * w
    };
    let mut sums = [0.0; 3];
    let strides = strikes.len().saturating_sub(1);
    for pair in strikes.windows(2) {
        let samples = crate::gait::stride_samples(normative, pair[0], pair[1], angle_at);
        for (sum, r) in sums.iter_mut().zip(crate::gait::stride_correlation(normative, &samples)) {
            *sum += if r.is_finite() { r } else { 0.0 };
        }
    }
    if strides == 0 {
        return [0.0; 3];
    }
    sums.map(|s| s / strides as f64)
}

/// The fitness functions (all maximised).
///
/// With T = [`RunMetrics::time`] (s), A = max([`RunMetrics::torque_active`], A_floor) (N·m·s,
/// A_floor = 1 N·m·s keeps a run without torque from dividing by zero) and
/// D = [`RunMetrics::distance`] (m):
///
/// * `Eq10` — the report's Eq. 10: F = T / A · D (1/N).
/// * `TorquePower` — the report's first proposed improvement, a higher power of the torque
///   term: F = T / A^p · D with p = [`Fitness::torque_exponent`] (default 2), so that
///   saving torque pays more than it does in Eq. 10.
/// * `SpeedTarget` — the report's second proposal (its Fig. 11): the distance term is
///   replaced by g(D) = D · exp(1 − D / D*), with D* = v* · (T_max − t_start-up)
///   (v* = 1.33 m/s preferred human speed, T_max = 10 s, start-up 1 s: D* = 11.97 m, the
///   report's "about 12 m"). g rises with slope e at D = 0, peaks at g(D*) = D*, then falls
///   towards 0 for faster gaits; it is negative (and steeper) for walking backwards, and
///   smooth everywhere. F = T / A · g(D).
/// * `Effort` — effort at a requested speed V ([`Fitness::target_speed`]), F = −J (see
///   [`Fitness::effort_cost`]):
///   - a run that ends before T_max scores −(J_fall + T_max − T), J_fall = 10⁶: worse than any
///     completed run (whose J is capped below J_fall), and the longer it lasted the better;
///   - a completed run scores J = E + E_0 · (P_v + w_F · X + P_K), where
///     E = ∫Στ² dt / (m·g·max(D, 1 m)) (N·m·s) is the squared-torque cost of transport and
///     E_0 = 10 N·m·s the penalties' unit (about the effort of a gait: 13.2 for the example
///     gait `eq10-seed1`, 12.7 for the best of 18,000 effort-only evaluations at 1.33 m/s);
///     P_v = (max(|v̄/V − 1| − 0.05, 0) / 0.05)² is zero inside the ±5 % band around V and
///     grows smoothly outside (v̄: mean speed after the 1 s start-up; 10 % off costs E_0);
///     X = [`RunMetrics::grf_excess`] / (T − 1 s) (BW) is the mean excess of the filtered
///     vertical foot forces over 1.5 body weights, weighted by w_F = 100 (a heel strike 1 BW
///     above the limit for 1 % of the time costs E_0); and
///     P_K = Σ_joints (max(r*_j − r_j, 0) / 0.05)² asks for a human-like gait: r_j is the mean
///     correlation of the right hip, knee and ankle with Winter's cycle over the strides after
///     the start-up ([`RunMetrics::winter_correlation`]), r* = (0.92, 0.92, 0.85)
///     ([`Fitness::winter_targets`]), a little above the targets 0.9, 0.9, 0.8 that one steady
///     stride must meet. Without it the effort alone finds gaits at the speed with human
///     forces but not human kinematics (r = 0.73, 0.38, 0.52 for the best of 18,000
///     evaluations at 1.33 m/s): the paralysed legs have no muscles whose cost would shape
///     them, and the exoskeleton's torque is cheapest in postures no person walks in.
///
///   The penalties are added in a fixed unit, not multiplied by E: as factors of E they
///   vanish with it, and CMA-ES found exactly that, a walker that stands still for 10 s with
///   almost no torque (J = 58, against 173 for the swarm's best walker at the speed).
///
///   Why squared torque: the exoskeleton's motors spend their electrical energy mostly as
///   Joule heat, R·I² ∝ τ² (Seok et al. 2015, "Design principles for energy-efficient legged
///   locomotion and implementation on the MIT Cheetah robot", IEEE/ASME Trans. Mechatronics
///   20(3)), also while they hold a joint still; ∫τ² dt / K_m² is that heat (K_m the motor
///   constant, N·m/√W), so E / K_m² is a dimensionless cost of transport. Positive mechanical
///   work would price a stiff stance, torque at no speed, at zero, and |τ| (Eq. 10's term)
///   spends torque on the joint that needs least as readily as on the one that needs most,
///   where τ² shares the load. All three are recorded for every run
///   ([`RunMetrics::torque_active`], [`RunMetrics::torque_squared`],
///   [`RunMetrics::positive_work`]).
#[derive(Debug, Clone, Copy, Default, PartialEq, Eq, Serialize, Deserialize)]
#[serde(rename_all = "kebab-case")]
pub enum FitnessKind {
    #[default]
    Eq10,
    TorquePower,
    SpeedTarget,
    Effort,
}

impl FitnessKind {
    /// Whether the fitness asks for a speed (then the CPG frequency is optimised by default,
    /// so that speed can come from cadence as well as stride length).
    pub fn asks_for_speed(self) -> bool {
        matches!(self, FitnessKind::Effort)
    }
}

impl std::str::FromStr for FitnessKind {
    type Err = String;
    fn from_str(s: &str) -> Result<Self, Self::Err> {
        match s {
            "eq10" => Ok(FitnessKind::Eq10),
            "torque-power" => Ok(FitnessKind::TorquePower),
            "speed-target" => Ok(FitnessKind::SpeedTarget),
            "effort" => Ok(FitnessKind::Effort),
            other => Err(format!(
                "unknown fitness {other:?} (expected eq10, torque-power, speed-target or effort)"
            )),
        }
    }
}

impl std::fmt::Display for FitnessKind {
    fn fmt(&self, f: &mut std::fmt::Formatter<'_>) -> std::fmt::Result {
        f.write_str(match self {
            FitnessKind::Eq10 => "eq10",
            FitnessKind::TorquePower => "torque-power",
            FitnessKind::SpeedTarget => "speed-target",
            FitnessKind::Effort => "effort",
        })
    }
}

/// The default requested speed of `Effort` and `SpeedTarget` (m/s): the preferred walking
/// speed of healthy adults the report aims at.
pub const DEFAULT_TARGET_SPEED: f64 = 1.33;

/// The fastest speed (m/s) `Effort` may be asked for: beyond it people run, and the model
/// (no flight phase in its gait, a paralysed walker) cannot.
pub const MAX_TARGET_SPEED: f64 = 3.0;

/// The default force limit of `Effort` (body weights): people walking at 0.8-1.6 m/s stay
/// near 1.1-1.4 BW.
pub const DEFAULT_GRF_LIMIT: f64 = 1.5;

/// r* of `Effort`'s gait-likeness term (hip, knee, ankle).
pub const DEFAULT_WINTER_TARGETS: [f64; 3] = [0.92, 0.92, 0.85];

/// E_0 of `Effort` (N·m·s): the unit of its penalties.
pub const EFFORT_PENALTY_UNIT: f64 = 10.0;

/// The correlation shortfall (below r*) that costs `Effort` one [`EFFORT_PENALTY_UNIT`].
const WINTER_SCALE: f64 = 0.05;

/// J_fall of `Effort`: the cost of a run that falls at its very end.
const FALL_COST: f64 = 1e6;

/// A fitness function with its constants (see [`FitnessKind`]).
#[derive(Debug, Clone, Copy, PartialEq, Serialize, Deserialize)]
pub struct Fitness {
    pub kind: FitnessKind,
    /// p of `TorquePower`.
    pub torque_exponent: f64,
    /// v* of `SpeedTarget`, V of `Effort` (m/s).
    pub target_speed: f64,
    /// Start-up time excluded from the target distance (s).
    pub startup_time: f64,
    /// Longest run T_max (s): the system's stop time, so that D* is the distance of walking at
    /// v* after start-up for as long as the run may last.
    pub max_time: f64,
    /// Smallest torque integral used in the division (N·m·s).
    pub torque_floor: f64,
    /// Half-width of `Effort`'s speed band, relative to V.
    pub speed_band: f64,
    /// `Effort`'s limit on the filtered vertical foot forces (body weights).
    pub grf_limit: f64,
    /// w_F of `Effort`: the weight of the mean force excess.
    pub grf_weight: f64,
    /// r* of `Effort`'s gait-likeness term (hip, knee, ankle); `None` drops the term.
    pub winter_targets: Option<[f64; 3]>,
}

impl Fitness {
    pub fn new(kind: FitnessKind) -> Self {
        Fitness {
            kind,
            torque_exponent: 2.0,
            target_speed: DEFAULT_TARGET_SPEED,
            startup_time: STARTUP_TIME,
            max_time: MAX_RUN_TIME,
            torque_floor: 1.0,
            speed_band: 0.05,
            grf_limit: DEFAULT_GRF_LIMIT,
            grf_weight: 100.0,
            winter_targets: Some(DEFAULT_WINTER_TARGETS),
        }
    }

    /// [`Fitness::new`] for runs of at most `stop_time` seconds (D* of `SpeedTarget` scales with it).
    pub fn for_runs_of(kind: FitnessKind, stop_time: f64) -> Self {
        Fitness { max_time: stop_time, ..Fitness::new(kind) }
    }

    /// D* of `SpeedTarget` (m): `v*·(T_max − start-up)`.
    pub fn target_distance(&self) -> f64 {
        self.target_speed * (self.max_time - self.startup_time).max(0.0)
    }

    /// The shaped distance g(D) of `SpeedTarget` (m).
    pub fn speed_target_distance(&self, distance: f64) -> f64 {
        let target = self.target_distance();
        if target <= 0.0 {
            return distance;
        }
        distance * (1.0 - distance / target).exp()
    }

    /// Whether a run of `time` seconds lasted the stop time (sample times are sums of steps).
    pub fn lasted(&self, time: f64) -> bool {
        time >= self.max_time - 1e-6
    }

    /// The squared-torque cost of transport E of `Effort` (N·m·s); infinite or NaN without a
    /// body weight.
    pub fn effort(&self, metrics: &RunMetrics) -> f64 {
        metrics.effort()
    }

    /// P_v of `Effort`: 0 inside the speed band, quadratic outside.
    pub fn speed_penalty(&self, speed: f64) -> f64 {
        if !speed.is_finite() {
            return f64::INFINITY;
        }
        let off = ((speed / self.target_speed - 1.0).abs() - self.speed_band).max(0.0) / self.speed_band;
        off * off
    }

    /// P_K of `Effort`: 0 when every correlation reaches its r*, quadratic below.
    pub fn likeness_penalty(&self, metrics: &RunMetrics) -> f64 {
        let Some(targets) = self.winter_targets else { return 0.0 };
        (0..3)
            .map(|j| {
                let short = (targets[j] - metrics.winter_correlation[j]).max(0.0) / WINTER_SCALE;
                short * short
            })
            .sum()
    }

    /// J of `Effort` (smaller is better; the fitness is −J).
    pub fn effort_cost(&self, metrics: &RunMetrics) -> f64 {
        self.effort_cost_of(metrics, self.lasted(metrics.time))
    }

    /// [`Fitness::effort_cost`] of a run that `completed` (reached the stop time with no stop
    /// rule) or not: a stop rule that fires at the last sample is a fall too.
    fn effort_cost_of(&self, metrics: &RunMetrics, completed: bool) -> f64 {
        if !completed {
            return FALL_COST + (self.max_time - metrics.time).max(0.0);
        }
        let steady = (metrics.time - self.startup_time).max(f64::MIN_POSITIVE);
        let excess = metrics.grf_excess / steady;
        let penalties = self.speed_penalty(metrics.steady_speed()) + self.grf_weight * excess + self.likeness_penalty(metrics);
        let cost = self.effort(metrics) + EFFORT_PENALTY_UNIT * penalties;
        if cost.is_finite() {
            cost.min(FALL_COST * (1.0 - 1e-12))
        } else {
            // No body weight, or a force or speed that is not a number: [`Fitness::score`] makes it the worst.
            f64::INFINITY
        }
    }

    /// The fitness of a run (larger is better), judging from its time whether it completed.
    pub fn score(&self, metrics: &RunMetrics) -> f64 {
        self.score_run(metrics, self.lasted(metrics.time))
    }

    /// The fitness of a disturbed run the walker did not survive, `shortfall` metres short of
    /// its finish line (a fall, or no progress past the disturbance), for every fitness: the
    /// effort fitness's fall, −(10⁶ + time left), less one per metre short. Below any run that
    /// survives for every fitness function (the report's stay far above −10⁶), so that an
    /// optimiser is not rewarded for a gait that never reaches the step, and it still sees which
    /// candidate lasted longer and got closer.
    pub fn score_not_survived(&self, metrics: &RunMetrics, shortfall: f64) -> f64 {
        -(FALL_COST + (self.max_time - metrics.time).max(0.0) + shortfall.max(0.0))
    }

    /// The fitness of a run that `completed` (reached the stop time with no stop rule) or not;
    /// only the effort fitness asks (the report's score a run by its metrics alone).
    pub fn score_run(&self, metrics: &RunMetrics, completed: bool) -> f64 {
        let completed = completed && self.lasted(metrics.time);
        let torque = metrics.torque_active.max(self.torque_floor);
        let value = match self.kind {
            FitnessKind::Eq10 => metrics.time / torque * metrics.distance,
            FitnessKind::TorquePower => metrics.time / torque.powf(self.torque_exponent) * metrics.distance,
            FitnessKind::SpeedTarget => metrics.time / torque * self.speed_target_distance(metrics.distance),
            FitnessKind::Effort => -self.effort_cost_of(metrics, completed),
        };
        if value.is_finite() {
            value
        } else {
            f64::NEG_INFINITY
        }
    }
}

impl Default for Fitness {
    fn default() -> Self {
        Fitness::new(FitnessKind::Eq10)
    }
}

#[cfg(test)]
mod tests {
    use super::*;

    fn standing() -> WalkingSample {
        WalkingSample {
            com_y: 1.0,
            ..Default::default()
        }
    }

    #[test]
    fn report_best_run_scores_0_166() {
        // The report's best run: 10 s, 1041 N·m·s, 17.32 m → 0.166 1/N.
        let metrics = RunMetrics {
            time: 10.0,
            torque_active: 1041.0,
            positive_work: 0.0,
            distance: 17.32,
            ..RunMetrics::default()
        };
        let f = Fitness::new(FitnessKind::Eq10).score(&metrics);
        assert!((f - 0.1664).abs() < 5e-4, "{f}");
    }

    #[test]
    fn torque_power_penalises_torque_more() {
        let low = RunMetrics { time: 10.0, torque_active: 500.0, positive_work: 0.0, distance: 10.0, ..RunMetrics::default() };
        let high = RunMetrics { torque_active: 1000.0, distance: 25.0, ..low };
        let eq10 = Fitness::new(FitnessKind::Eq10);
        let power = Fitness::new(FitnessKind::TorquePower);
        // Eq. 10 prefers the faster, costlier gait; the squared torque term prefers the thrifty one.
        assert!(eq10.score(&high) > eq10.score(&low));
        assert!(power.score(&low) > power.score(&high));
        assert!((power.score(&low) - 10.0 / 250_000.0 * 10.0).abs() < 1e-15);
    }

    #[test]
    fn speed_target_peaks_at_target_and_is_negative_backwards() {
        let f = Fitness::new(FitnessKind::SpeedTarget);
        let target = f.target_distance();
        assert!((target - 11.97).abs() < 1e-12);
        let g = |d: f64| f.speed_target_distance(d);
        assert!((g(target) - target).abs() < 1e-12);
        assert!(g(target) > g(target - 1.0) && g(target) > g(target + 1.0));
        assert!(g(17.32) < g(12.0));
        assert!(g(-1.0) < 0.0 && g(-2.0) < g(-1.0));
        assert_eq!(g(0.0), 0.0);
        // Slope at the peak is zero (numerically).
        let slope = (g(target + 1e-6) - g(target - 1e-6)) / 2e-6;
        assert!(slope.abs() < 1e-6, "{slope}");
        // A shorter run aims at the same speed, so at a shorter distance: 1.33 m/s for 4 s.
        let short = Fitness::for_runs_of(FitnessKind::SpeedTarget, 5.0);
        assert!((short.target_distance() - 1.33 * 4.0).abs() < 1e-12);
    }

    #[test]
    fn zero_torque_is_floored() {
        let metrics = RunMetrics { time: 1.0, torque_active: 0.0, positive_work: 0.0, distance: 0.5, ..RunMetrics::default() };
        assert_eq!(Fitness::default().score(&metrics), 0.5);
    }

    #[test]
    fn stop_rules_fire_at_the_bounds() {
        let rules = StopRules::default();
        assert_eq!(rules.check(&standing()), None);
        let mut s = standing();
        s.angles[1] = -1.21 - 0.2 - 1e-9; // knee_l below θmin − 0.2
        assert!(matches!(rules.check(&s), Some(StopReason::JointOutOfRange { ref joint, .. }) if joint == "knee_l"));
        let mut s = standing();
        s.angles[3] = 0.74 + 0.2 - 1e-9; // hip_r just inside
        assert_eq!(rules.check(&s), None);
        let mut s = standing();
        s.com_y = 0.4;
        assert!(matches!(rules.check(&s), Some(StopReason::ComHeight { .. })));
        let mut s = standing();
        s.com_y = 1.5;
        assert!(matches!(rules.check(&s), Some(StopReason::ComHeight { .. })));
        let mut s = standing();
        s.velocities[5] = f64::NAN;
        assert!(matches!(rules.check(&s), Some(StopReason::NonFinite { ref variable }) if variable == "ankle_r.velocity"));
        let mut s = standing();
        s.com_y = f64::NAN;
        assert!(matches!(rules.check(&s), Some(StopReason::NonFinite { .. })));
    }

    #[test]
    fn accumulator_integrates_held_torque() {
        let mut acc = MetricsAccumulator::new();
        for k in 0..=10 {
            let mut s = standing();
            s.time = k as f64 * 0.1;
            s.pelvis_x = 2.0 + 0.05 * k as f64;
            s.torques = [1.0, -2.0, 0.0, 0.0, 0.0, 3.0];
            s.velocities = [1.0; 6];
            acc.add(&s);
        }
        let m = acc.metrics();
        assert!((m.time - 1.0).abs() < 1e-12);
        assert!((m.torque_active - 6.0).abs() < 1e-12, "{}", m.torque_active);
        assert!((m.positive_work - 4.0).abs() < 1e-12, "{}", m.positive_work);
        assert!((m.distance - 0.5).abs() < 1e-12);
        assert!((m.mean_speed() - 0.5).abs() < 1e-12);
    }

    /// A completed 10 s run at `speed` m/s after start-up with ∫Στ² dt = `squared`, a 75 kg
    /// walker and no force over the limit.
    fn walked(speed: f64, squared: f64) -> RunMetrics {
        RunMetrics {
            time: 10.0,
            torque_active: 1000.0,
            distance: 1.0 + 9.0 * speed,
            torque_squared: squared,
            steady_time: 9.0,
            steady_distance: 9.0 * speed,
            body_mass: 75.0,
            body_weight: 75.0 * 9.81,
            winter_correlation: [0.95, 0.95, 0.9],
            ..RunMetrics::default()
        }
    }

    #[test]
    fn effort_ranks_falls_below_every_completed_run_and_later_falls_above_earlier() {
        let f = Fitness::new(FitnessKind::Effort);
        // The worst completed run imaginable: standing still with enormous torques and forces.
        let mut awful = walked(0.0, 1e12);
        awful.grf_excess = 1e3;
        let mut late_fall = walked(1.33, 1.0);
        late_fall.time = 9.99;
        let mut early_fall = late_fall;
        early_fall.time = 2.0;
        assert!(f.score(&awful).is_finite());
        assert!(f.score(&awful) > f.score(&late_fall), "{} vs {}", f.score(&awful), f.score(&late_fall));
        assert!(f.score(&late_fall) > f.score(&early_fall));
        // Falling by the time left: 8 s left cost 8 more than 0.01 s left, less the 0.01.
        assert!((f.score(&late_fall) - f.score(&early_fall) - 7.99).abs() < 1e-6);
    }

    /// A disturbed run not survived scores as the effort's fall, less its shortfall, for every
    /// fitness.
    #[test]
    fn a_disturbance_not_survived_scores_as_a_fall_less_its_shortfall() {
        let effort = Fitness::new(FitnessKind::Effort);
        let stuck = walked(0.1, 10.0);
        assert_eq!(effort.score_not_survived(&stuck, 2.5), -(FALL_COST + 2.5));
        assert_eq!(effort.score_not_survived(&stuck, -1.0), -FALL_COST, "no reward for passing it");
        assert!(effort.score_not_survived(&stuck, 0.5) > effort.score_not_survived(&stuck, 1.5));
        let eq10 = Fitness::new(FitnessKind::Eq10);
        assert_eq!(eq10.score_not_survived(&stuck, 2.5), -(FALL_COST + 2.5), "for every fitness");
        assert!(eq10.score_not_survived(&stuck, 0.0) < eq10.score(&stuck));
    }

    /// A stop rule that fires at the very last sample ends a run of the full time: that run
    /// fell, and scores as one.
    #[test]
    fn effort_counts_a_stop_rule_at_the_last_sample_as_a_fall() {
        let f = Fitness::new(FitnessKind::Effort);
        let run = walked(1.33, 50_000.0);
        assert!(f.score_run(&run, true) > -FALL_COST);
        assert_eq!(f.score_run(&run, false), -FALL_COST);
        assert_eq!(f.score(&run), f.score_run(&run, true));
        let mut short = run;
        short.time = 5.0;
        assert_eq!(f.score_run(&short, true), -(FALL_COST + 5.0), "a run that stopped early never completed");
    }

    #[test]
    fn effort_inside_the_band_prefers_less_effort_and_ignores_the_speed() {
        let f = Fitness::new(FitnessKind::Effort);
        let thrifty = walked(1.33 * 0.96, 50_000.0);
        let costly = walked(1.33, 60_000.0);
        assert!(f.score(&thrifty) > f.score(&costly));
        assert_eq!(f.speed_penalty(1.33 * 0.951), 0.0);
        assert_eq!(f.speed_penalty(1.33 * 1.049), 0.0);
        // Inside the band the score is −E exactly: ∫τ² / (m·g·D).
        let e = 60_000.0 / (75.0 * 9.81 * (1.0 + 9.0 * 1.33));
        assert!((f.score(&costly) + e).abs() < 1e-12 * e, "{} vs {}", f.score(&costly), -e);
    }

    #[test]
    fn effort_outside_the_band_prefers_the_speed_closer_to_the_target() {
        let f = Fitness::new(FitnessKind::Effort);
        for (near, far) in [(1.2, 1.0), (1.5, 1.7), (1.2, 1.6), (1.0, 0.2)] {
            // The same effort per metre: only the speed differs.
            let a = walked(near, 50_000.0 * (1.0 + 9.0 * near));
            let b = walked(far, 50_000.0 * (1.0 + 9.0 * far));
            assert!(f.score(&a) > f.score(&b), "{near} should beat {far}");
        }
        // 10 % off costs one penalty unit; the penalty is continuous at the band's edge.
        assert!((f.speed_penalty(1.33 * 1.1) - 1.0).abs() < 1e-9);
        assert!(f.speed_penalty(1.33 * 1.0501) < 1e-4);
        // Walking backwards is outside the band too.
        let back = walked(-0.5, 1000.0);
        assert!(f.score(&back) < f.score(&walked(0.5, 1000.0)));
    }

    #[test]
    fn effort_penalises_forces_over_the_limit_and_needs_a_body_weight() {
        let f = Fitness::new(FitnessKind::Effort);
        let clean = walked(1.33, 50_000.0);
        let mut stamping = clean;
        stamping.grf_excess = 0.09; // 0.01 BW·s a second over 9 s: 100 · 0.01 = one penalty unit
        assert!((f.score(&clean) - f.score(&stamping) - EFFORT_PENALTY_UNIT).abs() < 1e-9);
        // Standing still with no torque at all is no escape: the speed penalty stays.
        let mut standing = walked(0.0, 0.0);
        standing.winter_correlation = [0.0; 3];
        assert!(f.score(&standing) < f.score(&stamping));
        let mut weightless = clean;
        weightless.body_weight = 0.0;
        assert_eq!(f.score(&weightless), f64::NEG_INFINITY);
        // A force or a speed that is not a number charges the worst, not nothing.
        let mut unknown_force = clean;
        unknown_force.grf_excess = f64::INFINITY;
        assert_eq!(f.score(&unknown_force), f64::NEG_INFINITY);
        let mut unknown_speed = clean;
        unknown_speed.steady_distance = f64::NAN;
        assert_eq!(f.score(&unknown_speed), f64::NEG_INFINITY);
    }

    #[test]
    fn force_terms_filter_and_count_after_the_start_up_only() {
        let (mass, gravity, step) = (75.0, 9.81, 1e-3);
        let weight = mass * gravity;
        // One body weight on each foot throughout, a 3 BW spike on the left at 0.5 s (start-up)
        // and a 2 BW plateau of 0.2 s on the right from 5 s.
        let forces: Vec<[f64; 2]> = (0..=10_000)
            .map(|k| {
                let t = k as f64 * step;
                let left = if (0.5..0.51).contains(&t) { 3.0 } else { 1.0 };
                let right = if (5.0..5.2).contains(&t) { 2.0 } else { 1.0 };
                [left * weight, right * weight]
            })
            .collect();
        let mut acc = MetricsAccumulator::recording();
        for (k, f) in forces.iter().enumerate() {
            acc.add(&WalkingSample { time: k as f64 * step, com_y: 1.0, grf_y: *f, ..Default::default() });
        }
        let mut metrics = acc.metrics();
        RecordedTerms { body_mass: mass, gravity, limit_bw: 1.5, normative: None }.apply(&mut metrics, &acc, step);
        assert_eq!((metrics.body_mass, metrics.body_weight), (mass, weight));
        // The plateau, filtered, reaches 2 BW (with the 4th-order filter's few per cent of
        // overshoot); the start-up spike does not count.
        assert!((metrics.peak_grf_bw - 2.0).abs() < 0.05, "{}", metrics.peak_grf_bw);
        // 0.5 BW over the limit for about 0.2 s.
        assert!((metrics.grf_excess - 0.1).abs() < 0.01, "{}", metrics.grf_excess);
    }

    #[test]
    fn accumulator_measures_the_speed_after_the_start_up_and_the_squared_torque() {
        let mut acc = MetricsAccumulator::recording();
        for k in 0..=300 {
            let mut s = standing();
            s.time = k as f64 * 0.01;
            // 0.2 m/s during the first second, 1.0 m/s after it.
            s.pelvis_x = if s.time <= 1.0 { 0.2 * s.time } else { 0.2 + (s.time - 1.0) };
            s.torques = [2.0, 0.0, 0.0, 0.0, 0.0, -1.0];
            s.grf_y = [k as f64, 0.0];
            acc.add(&s);
        }
        let m = acc.metrics();
        assert!((m.steady_time - 2.0).abs() < 1e-9, "{}", m.steady_time);
        assert!((m.steady_speed() - 1.0).abs() < 1e-9, "{}", m.steady_speed());
        assert!((m.torque_squared - 3.0 * 5.0).abs() < 1e-9, "{}", m.torque_squared);
        assert!((m.mean_abs_torque() - 3.0).abs() < 1e-9);
        assert_eq!(acc.forces().len(), 301);
        assert_eq!(acc.forces()[7], [7.0, 0.0]);
        acc.clear();
        assert!(acc.forces().is_empty() && acc.metrics().time == 0.0);
    }
    /// A walk whose right leg follows Winter's cycle exactly, stride after stride, correlates
    /// at r = 1 with it; the same walk with the knee held still has no knee correlation, and
    /// the likeness penalty charges exactly the shortfall.
    #[test]
    fn stride_correlations_of_a_walk_on_winters_cycle() {
        let normative = crate::plots::NormativeCycle::winter2009().expect("Winter's cycle");
        let (step, period, offset) = (1e-3, 0.9, 0.05);
        let angle = |joint: usize, t: f64| {
            let fraction = ((t - offset) / period).rem_euclid(1.0);
            crate::gait::interpolate(normative.cycle_fractions(), normative.angles(joint), fraction)
        };
        for still_knee in [false, true] {
            let mut acc = MetricsAccumulator::recording();
            for k in 0..=5000 {
                let t = k as f64 * step;
                let fraction = ((t - offset) / period).rem_euclid(1.0);
                let mut s = WalkingSample { time: t, com_y: 1.0, ..Default::default() };
                // The right foot is down for the first 60 % of each cycle from its heel strike.
                s.grf_y = [0.0, if fraction < 0.6 { 700.0 } else { 0.0 }];
                s.angles[3] = angle(0, t);
                s.angles[4] = if still_knee { -0.3 } else { angle(1, t) };
                s.angles[5] = angle(2, t);
                acc.add(&s);
            }
            let r = winter_correlation(&acc, step, &normative);
            assert!((r[0] - 1.0).abs() < 1e-3 && (r[2] - 1.0).abs() < 1e-3, "{r:?}");
            if still_knee {
                assert!(r[1].abs() < 1e-6, "a knee that stands still has no correlation: {r:?}");
                let metrics = RunMetrics { winter_correlation: r, ..RunMetrics::default() };
                let expected = ((DEFAULT_WINTER_TARGETS[1] - r[1]) / WINTER_SCALE).powi(2);
                assert!((Fitness::new(FitnessKind::Effort).likeness_penalty(&metrics) - expected).abs() < 1e-6);
            } else {
                assert!((r[1] - 1.0).abs() < 1e-3, "{r:?}");
            }
        }
    }
}
