//! Gait analysis of a recorded walking run: heel strikes, one steady gait cycle, and its
//! joint angles compared with Winter's normative cycle (`winter2009_gait_cycle.csv`).
//!
//! # Method
//!
//! * A **heel strike** of a leg is a rising crossing of its foot's vertical ground force
//!   (`grf_<side>.y`) through [`GaitOptions::contact_threshold`] (50 N, about 7 % of body
//!   weight) that stays above it for at least [`GaitOptions::min_contact_time`] (a toe that
//!   scuffs the ground in swing is not a step); crossings less than
//!   [`GaitOptions::min_step_interval`] after the previous one of the same foot are contact
//!   chatter, not new steps.
//! * The **steady cycle** is the last complete right stride: from the second-to-last to the
//!   last right heel strike after [`GaitOptions::startup_time`] (the start from standing).
//! * Its hip, knee and ankle angles of the right leg are resampled (linear interpolation in
//!   time) at the normative cycle's percentages (0 % = heel strike) and compared with
//!   Winter's curves in the usual clinical signs: hip flexion +, knee flexion + (minus our
//!   knee angle), ankle dorsiflexion +. The comparison gives Pearson's r (shape, independent
//!   of offset and scale) and the RMS difference (degrees) per joint.
//! * **Alternation**: left and right heel strikes interleave (L R L R …) after start-up; a
//!   hop (both feet together) or a shuffle on one foot breaks it.
//! * **Ground force** ([`GroundForce`]): `grf_l.y` and `grf_r.y` are filtered as force-plate
//!   data are, by [`zero_lag_lowpass`] at [`FORCE_PLATE_CUTOFF_HZ`] (a 2nd-order Butterworth
//!   run forward and backward: 4th order, no phase lag), then divided by the body weight
//!   (`mass.total` · 9.81 m/s²). A stance is a run of the filtered force above the contact
//!   threshold; in each steady stance (after start-up, complete) the first peak (loading
//!   response) is the maximum of its first half, the second peak (push-off) the maximum of its
//!   second half, the valley (mid-stance) the minimum between the two. The targets judged:
//!   both peaks within [1.0, 1.5] body weights, the valley below 0.9, no filtered sample above
//!   1.5 ([`GRF_PEAK_RANGE_BW`], [`GRF_VALLEY_MAX_BW`]).
//! * **Stride and cadence** ([`Spatiotemporal`]): over the strides after start-up (heel strike
//!   to heel strike of the same foot, both feet), against the stride length a healthy adult of
//!   the same hip height takes at that speed, by Alexander's relation (see
//!   [`alexander1976_stride_length`]).
//! * **Effort per joint** ([`JointEffort`]): from the recorded exoskeleton torques and joint
//!   velocities over the whole run.
//! * **Torque-speed envelopes** ([`torque_speed`]): per joint type, both legs pooled, after
//!   start-up: the figures a motor is sized from.

pub mod torque_speed;

use std::f64::consts::{PI, SQRT_2};

use serde::Serialize;

use crate::error::Error;
use crate::master::record::Recorder;
use crate::plots::NormativeCycle;

/// Thresholds of the analysis.
#[derive(Debug, Clone, Copy, PartialEq)]
pub struct GaitOptions {
    /// Vertical ground force (N) above which a foot is on the ground.
    pub contact_threshold: f64,
    /// Shortest time (s) between two heel strikes of the same foot.
    pub min_step_interval: f64,
    /// Shortest contact (s) that counts as a foot placement.
    pub min_contact_time: f64,
    /// Time (s) from the start ignored as the start from standing.
    pub startup_time: f64,
}

impl Default for GaitOptions {
    fn default() -> Self {
        GaitOptions {
            contact_threshold: 50.0,
            min_step_interval: 0.3,
            min_contact_time: 0.1,
            startup_time: 1.0,
        }
    }
}

/// Pearson's r or an RMS difference per joint type.
#[derive(Debug, Clone, Copy, PartialEq, Serialize)]
pub struct PerJoint {
    pub hip: f64,
    pub knee: f64,
    pub ankle: f64,
}

/// One steady gait cycle compared with Winter's.
#[derive(Debug, Clone, PartialEq, Serialize)]
pub struct CycleComparison {
    /// Right heel strike that starts the cycle (s).
    pub start_s: f64,
    /// Stride time (s).
    pub duration_s: f64,
    /// Pelvis forward travel over the stride (m).
    pub stride_length_m: f64,
    /// stride length / stride time (m/s).
    pub speed_mps: f64,
    /// Fraction of the stride with the right foot's filtered force above the contact threshold
    /// (Winter: about 0.6).
    pub stance_fraction: f64,
    /// Fraction of the stride with both filtered forces above it (Winter: about 0.2).
    pub double_support_fraction: f64,
    /// Pearson's r with Winter's curves (right leg; hip flexion, knee flexion, ankle dorsiflexion).
    pub correlation: PerJoint,
    /// RMS difference from Winter's curves (degrees).
    pub rms_difference_deg: PerJoint,
    /// Range of motion over the stride (degrees), to tell a small shuffle from a stride.
    pub range_of_motion_deg: PerJoint,
}

/// What [`analyse`] found.
#[derive(Debug, Clone, PartialEq, Serialize)]
pub struct GaitSummary {
    /// Heel strikes of the left and right foot (s).
    pub heel_strikes_left: Vec<f64>,
    pub heel_strikes_right: Vec<f64>,
    /// Left and right heel strikes interleave after start-up (at least two of each).
    pub alternating: bool,
    /// Mean pelvis speed after start-up (m/s): the report's "speed after switching from
    /// stance to walking".
    pub speed_after_startup_mps: f64,
    /// The last complete right stride, if there are two right heel strikes after start-up.
    pub cycle: Option<CycleComparison>,
    /// Speed, stride and cadence after start-up against healthy adults (`None` without a
    /// complete stride).
    pub spatiotemporal: Option<Spatiotemporal>,
    /// The filtered vertical ground force in body weights: peaks, valley, stance and double
    /// support.
    pub ground_force: GroundForce,
    /// Per joint, [`crate::walking::scoring::JOINTS`] order.
    pub joint_effort: Vec<JointEffort>,
    /// Per joint type (hip, knee, ankle), both legs, after start-up.
    pub torque_speed: Vec<torque_speed::TorqueSpeed>,
}

/// Heel strikes in `force` (N) sampled at `times` (s), after `after` (s): rising crossings
/// of `threshold` that stay above it for `options.min_contact_time` and come at least
/// `options.min_step_interval` after the previous strike.
pub fn heel_strikes(times: &[f64], force: &[f64], options: &GaitOptions, after: f64) -> Vec<f64> {
    let n = times.len().min(force.len());
    let threshold = options.contact_threshold;
    let mut strikes: Vec<f64> = Vec::new();
    for i in 1..n {
        if !(times[i] > after && force[i - 1] < threshold && force[i] >= threshold) {
            continue;
        }
        if strikes.last().is_some_and(|&last| times[i] - last < options.min_step_interval) {
            continue;
        }
        let lasts = (i..n)
            .take_while(|&j| times[j] - times[i] < options.min_contact_time)
            .all(|j| force[j] >= threshold);
        let long_enough = times[n - 1] - times[i] >= options.min_contact_time;
        if lasts && long_enough {
            strikes.push(times[i]);
        }
    }
    strikes
}

/// Pearson's correlation coefficient of `a` and `b` (NaN if either is constant).
pub fn pearson(a: &[f64], b: &[f64]) -> f64 {
    let n = a.len().min(b.len());
    if n < 2 {
        return f64::NAN;
    }
    let mean = |x: &[f64]| x[..n].iter().sum::<f64>() / n as f64;
    let (ma, mb) = (mean(a), mean(b));
    let (mut sab, mut saa, mut sbb) = (0.0, 0.0, 0.0);
    for i in 0..n {
        let (da, db) = (a[i] - ma, b[i] - mb);
        sab += da * db;
        saa += da * da;
        sbb += db * db;
    }
    if saa == 0.0 || sbb == 0.0 {
        return f64::NAN;
    }
    sab / (saa * sbb).sqrt()
}

/// Linear interpolation of (`xs`, `ys`) at `x` (`xs` increasing; clamped at the ends; NaN for
/// an empty series, the one value for a single sample).
pub(crate) fn interpolate(xs: &[f64], ys: &[f64], x: f64) -> f64 {
    let n = xs.len().min(ys.len());
    if n < 2 {
        return ys.first().copied().unwrap_or(f64::NAN);
    }
    let i = xs[..n].partition_point(|&v| v <= x).clamp(1, n - 1);
    let (x0, x1, y0, y1) = (xs[i - 1], xs[i], ys[i - 1], ys[i]);
    if x1 > x0 {
        y0 + (y1 - y0) * ((x - x0) / (x1 - x0)).clamp(0.0, 1.0)
    } else {
        y0
    }
}

/// True when the merged, time-sorted strikes alternate between the feet.
fn strikes_alternate(left: &[f64], right: &[f64]) -> bool {
    if left.len() < 2 || right.len() < 2 {
        return false;
    }
    let mut all: Vec<(f64, bool)> = left.iter().map(|&t| (t, false)).chain(right.iter().map(|&t| (t, true))).collect();
    all.sort_by(|a, b| a.0.total_cmp(&b.0));
    all.windows(2).all(|w| w[0].1 != w[1].1)
}

/// The recorded columns the analysis reads.
struct Columns {
    time: Vec<f64>,
    grf_l: Vec<f64>,
    grf_r: Vec<f64>,
    pelvis_x: Vec<f64>,
    angles: [Vec<f64>; 3],
    /// The body's `mass.total` (kg).
    mass: f64,
    /// Standing hip height (m), see [`Spatiotemporal::hip_height_m`].
    hip_height: f64,
    /// Exoskeleton torques and joint velocities, [`crate::walking::scoring::JOINTS`] order.
    torques: [Vec<f64>; 6],
    velocities: [Vec<f64>; 6],
}

impl Columns {
    fn from_recorder(recorder: &Recorder) -> Result<Self, Error> {
        let get = |name: &str| {
            recorder
                .series(name)
                .ok_or_else(|| Error::Usage(format!("the recording has no column {name:?} (needed for the gait analysis)")))
        };
        // The body weight the forces are read in: a body without the output (an FMU built
        // before it) cannot be judged in body weights, so say which output is missing.
        let mass_series = recorder.series("mass.total").ok_or_else(|| {
            Error::Usage(
                "the recording has no column \"mass.total\": the body FMU must output its total mass (kg) for the ground forces in body weights (rebuild it with `cargo xtask fmu`)".into(),
            )
        })?;
        let mass = mass_series.first().copied().unwrap_or(f64::NAN);
        if !(mass.is_finite() && mass > 0.0) {
            return Err(Error::Usage(format!("the body's mass.total is {mass} kg: not a positive mass")));
        }
        let first = |name: &str| get(name).map(|v| v.first().copied().unwrap_or(f64::NAN));
        let mut lowest_foot = f64::INFINITY;
        for point in ["heel_l.y", "toe_l.y", "heel_r.y", "toe_r.y"] {
            lowest_foot = lowest_foot.min(first(point)?);
        }
        let joints = crate::walking::scoring::JOINTS;
        let mut torques: [Vec<f64>; 6] = Default::default();
        let mut velocities: [Vec<f64>; 6] = Default::default();
        for (j, joint) in joints.iter().enumerate() {
            torques[j] = get(&format!("{joint}.torque"))?;
            velocities[j] = get(&format!("{joint}.velocity"))?;
        }
        Ok(Columns {
            time: recorder.times(),
            grf_l: get("grf_l.y")?,
            grf_r: get("grf_r.y")?,
            pelvis_x: get("pelvis.x")?,
            angles: [get("hip_r.angle")?, get("knee_r.angle")?, get("ankle_r.angle")?],
            mass,
            hip_height: first("pelvis.y")? - lowest_foot,
            torques,
            velocities,
        })
    }
}

/// Analyses a recorded walking run (needs `grf_l.y`, `grf_r.y`, `mass.total`, `pelvis.x`,
/// `pelvis.y`, the heel and toe heights, the right leg's joint angles and every joint's
/// torque and velocity) against `normative`.
pub fn analyse(recorder: &Recorder, normative: &NormativeCycle, options: &GaitOptions) -> Result<GaitSummary, Error> {
    let c = Columns::from_recorder(recorder)?;
    Ok(analyse_columns(&c, normative, options))
}

fn analyse_columns(c: &Columns, normative: &NormativeCycle, options: &GaitOptions) -> GaitSummary {
    let strikes = |force: &[f64]| heel_strikes(&c.time, force, options, options.startup_time);
    let left = strikes(&c.grf_l);
    let right = strikes(&c.grf_r);
    let speed_after_startup_mps = match (c.time.last(), c.pelvis_x.last()) {
        (Some(&end), Some(&x_end)) if end > options.startup_time => {
            let x_start = interpolate(&c.time, &c.pelvis_x, options.startup_time);
            (x_end - x_start) / (end - options.startup_time)
        }
        _ => f64::NAN,
    };
    let forces = filter_forces(&c.time, [&c.grf_l, &c.grf_r], c.mass);
    let cycle = (right.len() >= 2).then(|| {
        let (start, end) = (right[right.len() - 2], right[right.len() - 1]);
        compare_cycle(c, &forces, normative, options, start, end)
    });
    GaitSummary {
        alternating: strikes_alternate(&left, &right),
        spatiotemporal: spatiotemporal(c, &left, &right),
        ground_force: ground_force(&forces, options),
        joint_effort: joint_effort(&c.time, &c.torques, &c.velocities),
        torque_speed: torque_speed::torque_speed(&c.time, &c.torques, &c.velocities, options.startup_time),
        heel_strikes_left: left,
        heel_strikes_right: right,
        speed_after_startup_mps,
        cycle,
    }
}

/// Cutoff (Hz) of the force-plate filter. Gait laboratories low-pass the force plates of
/// walking trials with a zero-lag Butterworth filter at a few tens of hertz (the walking force
/// carries little above 20 Hz beyond the heel-strike transient, Antonsson & Mann 1985,
/// J Biomech 18(1):39-47); 50 Hz is the upper end of that practice and keeps the loading
/// peak's height while removing the contact model's stiff-impact ringing.
pub const FORCE_PLATE_CUTOFF_HZ: f64 = 50.0;

/// Gravity (m/s²) by which `mass.total` becomes the body weight: the body's default.
pub const GRAVITY: f64 = 9.81;

/// Where each of the two peaks of a healthy vertical ground force lies (body weights).
pub const GRF_PEAK_RANGE_BW: (f64, f64) = (1.0, 1.5);

/// The mid-stance valley of a healthy vertical ground force lies below this (body weights).
pub const GRF_VALLEY_MAX_BW: f64 = 0.9;

/// Why [`zero_lag_lowpass`] cannot filter.
#[derive(Debug, Clone, Copy, PartialEq, thiserror::Error)]
pub enum FilterError {
    #[error("sample rate {0} Hz is not a positive finite frequency")]
    SampleRate(f64),
    #[error("cutoff {0} Hz is not a positive finite frequency")]
    Cutoff(f64),
    #[error("cutoff {cutoff_hz} Hz is not below the Nyquist frequency {nyquist_hz} Hz of the samples")]
    AboveNyquist { cutoff_hz: f64, nyquist_hz: f64 },
}

/// One second-order Butterworth low-pass section by the bilinear transform, as
/// `y[n] = b0 x[n] + b1 x[n-1] + b2 x[n-2] - a1 y[n-1] - a2 y[n-2]`. Written out rather than
/// taken from a crate: the zero-lag design needs the prewarped frequency itself (for the
/// double-pass correction) and a start from the signal's own steady state.
#[derive(Debug, Clone, Copy)]
struct Biquad {
    b: [f64; 3],
    a: [f64; 2],
}

impl Biquad {
    /// The section whose analog prototype has its -3 dB point at `warped` = tan(π f / fs).
    fn butterworth_lowpass(warped: f64) -> Self {
        let (k, k2) = (warped, warped * warped);
        let norm = 1.0 / (1.0 + SQRT_2 * k + k2);
        let b0 = k2 * norm;
        Biquad {
            b: [b0, 2.0 * b0, b0],
            a: [2.0 * (k2 - 1.0) * norm, (1.0 - SQRT_2 * k + k2) * norm],
        }
    }

    /// Filters `x` in place, from the steady state of its first value (the gain at DC is 1,
    /// so the past inputs and outputs all equal it): no start-up transient.
    fn run(&self, x: &mut [f64]) {
        let Some(&first) = x.first() else { return };
        let (mut x1, mut x2, mut y1, mut y2) = (first, first, first, first);
        for v in x.iter_mut() {
            let x0 = *v;
            let y0 = self.b[0] * x0 + self.b[1] * x1 + self.b[2] * x2 - self.a[0] * y1 - self.a[1] * y2;
            (x2, x1, y2, y1) = (x1, x0, y1, y0);
            *v = y0;
        }
    }
}

/// The force-plate filter: a 2nd-order Butterworth low-pass run forward then backward over
/// `x` (sampled at `sample_rate_hz`), which cancels its phase (zero lag: a symmetric pulse
/// keeps its peak time) and squares its magnitude (4th order). The single pass is designed
/// at the prewarped cutoff divided by C = (√2 − 1)^(1/4) ≈ 0.802, so that the two passes
/// together are −3 dB, half the power, at `cutoff_hz` (Winter 2009, Biomechanics and Motor
/// Control of Human Movement, 4th ed., §3.4.4; Robertson & Dowling 2003, J Electromyogr
/// Kinesiol 13(6):569-573). The ends are padded by odd reflection (as MATLAB's and SciPy's
/// `filtfilt` do) over three cutoff periods so that they start settled.
pub fn zero_lag_lowpass(x: &[f64], sample_rate_hz: f64, cutoff_hz: f64) -> Result<Vec<f64>, FilterError> {
    if !(sample_rate_hz.is_finite() && sample_rate_hz > 0.0) {
        return Err(FilterError::SampleRate(sample_rate_hz));
    }
    if !(cutoff_hz.is_finite() && cutoff_hz > 0.0) {
        return Err(FilterError::Cutoff(cutoff_hz));
    }
    let nyquist_hz = 0.5 * sample_rate_hz;
    if cutoff_hz >= nyquist_hz {
        return Err(FilterError::AboveNyquist { cutoff_hz, nyquist_hz });
    }
    let n = x.len();
    if n < 2 {
        return Ok(x.to_vec());
    }
    let correction = (SQRT_2 - 1.0).powf(0.25);
    let section = Biquad::butterworth_lowpass((PI * cutoff_hz / sample_rate_hz).tan() / correction);
    let pad = ((3.0 * sample_rate_hz / cutoff_hz).ceil() as usize).min(n - 1);
    let mut y = Vec::with_capacity(n + 2 * pad);
    y.extend((1..=pad).rev().map(|i| 2.0 * x[0] - x[i]));
    y.extend_from_slice(x);
    y.extend((1..=pad).map(|i| 2.0 * x[n - 1] - x[n - 1 - i]));
    section.run(&mut y);
    y.reverse();
    section.run(&mut y);
    y.reverse();
    Ok(y[pad..pad + n].to_vec())
}

/// How the vertical forces were filtered.
#[derive(Debug, Clone, PartialEq, Serialize)]
pub struct FilterInfo {
    /// The filter, in words.
    pub filter: &'static str,
    pub cutoff_hz: f64,
    /// Of the recording (1 / communication step).
    pub sample_rate_hz: f64,
    /// False when the recording is too coarse to hold the cutoff (cutoff ≥ Nyquist): then it
    /// holds nothing above it and is read as it is.
    pub applied: bool,
}

const FILTER_WORDS: &str = "Butterworth low-pass, 2nd order run forward and backward (4th order, zero lag), -3 dB at the cutoff (Winter 2009 §3.4.4)";

/// One point of a ground-force curve.
#[derive(Debug, Clone, Copy, PartialEq, Serialize)]
pub struct ForcePoint {
    pub time_s: f64,
    /// Filtered vertical force in body weights.
    #[serde(rename = "force_BW")]
    pub force_bw: f64,
    /// Its place in the stance (0 contact, 1 lift-off).
    pub stance_fraction: f64,
}

/// One steady stance of a foot: a run of its filtered force above the contact threshold.
#[derive(Debug, Clone, PartialEq, Serialize)]
pub struct StanceForce {
    pub start_s: f64,
    pub end_s: f64,
    /// The foot's next contact (the end of its stride), if recorded.
    pub next_start_s: Option<f64>,
    /// Loading response: the maximum of the stance's first half.
    pub first_peak: ForcePoint,
    /// Mid-stance: the minimum between the two peaks.
    pub valley: ForcePoint,
    /// Push-off: the maximum of the stance's second half.
    pub second_peak: ForcePoint,
    /// Both peaks within [`GRF_PEAK_RANGE_BW`], the valley below [`GRF_VALLEY_MAX_BW`] and
    /// below both, no sample above the range's top.
    pub meets_targets: bool,
}

/// The filtered vertical force of one foot over the steady stances.
#[derive(Debug, Clone, PartialEq, Serialize)]
pub struct FootForce {
    pub stances: Vec<StanceForce>,
    /// Means over [`FootForce::stances`] (NaN without one).
    #[serde(rename = "first_peak_BW")]
    pub first_peak_bw: f64,
    #[serde(rename = "valley_BW")]
    pub valley_bw: f64,
    #[serde(rename = "second_peak_BW")]
    pub second_peak_bw: f64,
    /// The largest filtered sample after start-up (body weights).
    #[serde(rename = "max_filtered_BW")]
    pub max_filtered_bw: f64,
    /// Mean stance time / stride time over the stances with a next contact (Winter: about 0.6).
    pub stance_fraction: f64,
    /// Every stance has both peaks within [1.0, 1.5] body weights.
    pub peaks_within_1_0_to_1_5_bw: bool,
    /// Every stance has its valley below 0.9 body weights, below both peaks.
    pub valley_below_0_9_bw: bool,
    /// No filtered sample after start-up above 1.5 body weights.
    pub no_sample_above_1_5_bw: bool,
    /// All three, over at least one stance.
    pub meets_targets: bool,
}

/// The vertical ground force of both feet, filtered and in body weights.
#[derive(Debug, Clone, PartialEq, Serialize)]
pub struct GroundForce {
    pub filter: FilterInfo,
    /// The body's `mass.total` output.
    pub body_mass_kg: f64,
    #[serde(rename = "body_weight_N")]
    pub body_weight_n: f64,
    pub left: FootForce,
    pub right: FootForce,
    /// Mean fraction of the right strides after start-up with both filtered forces above the
    /// contact threshold (Winter: about 0.2 at a natural cadence).
    pub double_support_fraction: f64,
    /// Both feet meet the targets.
    pub meets_targets: bool,
}

/// Stride length (m) a healthy adult of hip height `hip_height` (m) takes at speed `speed`
/// (m/s), by Alexander's relation between relative stride length and Froude number,
/// λ/h = 2.3 (v²/(g h))^0.3 (Alexander R McN 1976, "Estimates of speeds of dinosaurs",
/// Nature 261:129-130; fitted to humans and other animals walking and running; also in
/// Alexander 1984, Int J Robot Res 3(2):49-59). Scaled by hip height, so it holds for this
/// body's proportions; NaN for a non-positive speed or height.
pub fn alexander1976_stride_length(speed: f64, hip_height: f64) -> f64 {
    if !(speed > 0.0 && hip_height > 0.0) {
        return f64::NAN;
    }
    hip_height * 2.3 * (speed * speed / (GRAVITY * hip_height)).powf(0.3)
}

/// Speed, stride and cadence over the strides after start-up, against healthy adults.
#[derive(Debug, Clone, PartialEq, Serialize)]
pub struct Spatiotemporal {
    /// Strides (heel strike to heel strike of one foot, both feet) after start-up.
    pub strides: usize,
    pub stride_time_s: f64,
    pub stride_length_m: f64,
    /// Σ stride length / Σ stride time (m/s).
    pub speed_mps: f64,
    /// Steps per minute (two steps a stride).
    pub cadence_steps_per_min: f64,
    /// Standing hip height (m): pelvis height over the lowest foot point at the first sample.
    pub hip_height_m: f64,
    /// The relation the prediction uses, in words.
    pub healthy_relation: &'static str,
    /// [`alexander1976_stride_length`] at [`Spatiotemporal::speed_mps`].
    pub predicted_stride_length_alexander1976_m: f64,
    /// The cadence that predicted stride gives at the same speed.
    pub predicted_cadence_alexander1976_steps_per_min: f64,
    /// Actual / predicted.
    pub stride_length_ratio: f64,
    pub cadence_ratio: f64,
}

const HEALTHY_RELATION: &str =
    "stride/hip height = 2.3 (v^2/(g hip height))^0.3 (Alexander 1976, Nature 261:129-130)";

/// Effort of one joint over the whole recorded run.
#[derive(Debug, Clone, PartialEq, Serialize)]
pub struct JointEffort {
    pub joint: String,
    /// max |τ| (N·m) of the exoskeleton torque.
    #[serde(rename = "peak_abs_torque_Nm")]
    pub peak_abs_torque_nm: f64,
    /// ∫|τ| dt / T (N·m).
    #[serde(rename = "mean_abs_torque_Nm")]
    pub mean_abs_torque_nm: f64,
    /// ∫τ² dt (N²·m²·s): the copper losses' measure.
    #[serde(rename = "integral_torque_squared_N2m2s")]
    pub integral_torque_squared: f64,
    /// ∫max(τ θ̇, 0) dt (J).
    #[serde(rename = "positive_work_J")]
    pub positive_work_j: f64,
    /// max |θ̇| (rad/s).
    pub peak_speed_rad_per_s: f64,
}

/// Effort per joint of `torques` and `velocities` ([`crate::walking::scoring::JOINTS`]
/// order) sampled at `time`. Each torque is held over the step after its sample (the master's
/// zero-order hold), so the integrals are sums of τ(t_k)·(t_{k+1} − t_k), as in `RunMetrics`.
fn joint_effort(time: &[f64], torques: &[Vec<f64>; 6], velocities: &[Vec<f64>; 6]) -> Vec<JointEffort> {
    let duration = match (time.first(), time.last()) {
        (Some(a), Some(b)) if b > a => b - a,
        _ => f64::NAN,
    };
    crate::walking::scoring::JOINTS
        .iter()
        .enumerate()
        .map(|(j, joint)| {
            let (tau, speed) = (&torques[j], &velocities[j]);
            let (mut abs, mut squared, mut work) = (0.0, 0.0, 0.0);
            for k in 0..time.len().saturating_sub(1).min(tau.len()).min(speed.len()) {
                let dt = time[k + 1] - time[k];
                abs += tau[k].abs() * dt;
                squared += tau[k] * tau[k] * dt;
                work += (tau[k] * speed[k]).max(0.0) * dt;
            }
            let peak = |v: &[f64]| v.iter().fold(0.0f64, |m, x| m.max(x.abs()));
            JointEffort {
                joint: (*joint).to_owned(),
                peak_abs_torque_nm: peak(tau),
                mean_abs_torque_nm: abs / duration,
                integral_torque_squared: squared,
                positive_work_j: work,
                peak_speed_rad_per_s: peak(speed),
            }
        })
        .collect()
}

/// The vertical forces of both feet filtered as force-plate data and in body weights.
#[derive(Debug, Clone, PartialEq)]
pub struct FilteredForces {
    pub time: Vec<f64>,
    /// Left, right (body weights).
    pub feet_bw: [Vec<f64>; 2],
    pub filter: FilterInfo,
    pub body_mass_kg: f64,
}

fn filter_forces(time: &[f64], raw: [&[f64]; 2], body_mass_kg: f64) -> FilteredForces {
    let n = time.len();
    let sample_rate_hz = if n >= 2 { (n - 1) as f64 / (time[n - 1] - time[0]) } else { f64::NAN };
    let weight = body_mass_kg * GRAVITY;
    let mut applied = true;
    let feet_bw = raw.map(|force| {
        let filtered = zero_lag_lowpass(force, sample_rate_hz, FORCE_PLATE_CUTOFF_HZ).unwrap_or_else(|_| {
            // Too coarse a recording for the cutoff (or too short to have a rate): it holds
            // nothing above the cutoff to remove.
            applied = false;
            force.to_vec()
        });
        filtered.into_iter().map(|f| f / weight).collect()
    });
    FilteredForces {
        time: time.to_vec(),
        feet_bw,
        filter: FilterInfo {
            filter: FILTER_WORDS,
            cutoff_hz: FORCE_PLATE_CUTOFF_HZ,
            sample_rate_hz,
            applied,
        },
        body_mass_kg,
    }
}

/// Reads `grf_l.y`, `grf_r.y` and `mass.total` from `recorder` and filters the forces.
pub fn filtered_forces(recorder: &Recorder) -> Result<FilteredForces, Error> {
    let c = Columns::from_recorder(recorder)?;
    Ok(filter_forces(&c.time, [&c.grf_l, &c.grf_r], c.mass))
}

/// Runs of `above` (sample indices, end exclusive) lasting at least `min_contact` s, with
/// gaps shorter than that closed (a bounce at heel strike is not a lift-off).
fn contact_runs(time: &[f64], above: impl Fn(usize) -> bool, min_contact: f64) -> Vec<(usize, usize)> {
    let mut runs: Vec<(usize, usize)> = Vec::new();
    let mut i = 0;
    while i < time.len() {
        if !above(i) {
            i += 1;
            continue;
        }
        let start = i;
        while i < time.len() && above(i) {
            i += 1;
        }
        match runs.last_mut() {
            Some(last) if time[start] - time[last.1 - 1] < min_contact => last.1 = i,
            _ => runs.push((start, i)),
        }
    }
    runs.retain(|&(a, b)| time[b - 1] - time[a] >= min_contact);
    runs
}

/// The peaks and valley of the stance over samples `a..b` of `force` (body weights).
fn stance_force(time: &[f64], force: &[f64], (a, b): (usize, usize), next_start_s: Option<f64>) -> StanceForce {
    let (start, end) = (time[a], time[b - 1]);
    let point = |i: usize| ForcePoint {
        time_s: time[i],
        force_bw: force[i],
        stance_fraction: if end > start { (time[i] - start) / (end - start) } else { 0.0 },
    };
    let middle = a + (a..b).take_while(|&i| time[i] < 0.5 * (start + end)).count().max(1);
    let arg = |range: std::ops::Range<usize>, better: fn(f64, f64) -> bool| {
        range.clone().fold(range.start, |best, i| if better(force[i], force[best]) { i } else { best })
    };
    let first = arg(a..middle, |x, y| x > y);
    let second = arg(middle.min(b - 1)..b, |x, y| x > y);
    let valley = arg(first..second + 1, |x, y| x < y);
    let (lo, hi) = GRF_PEAK_RANGE_BW;
    let in_range = |i: usize| (lo..=hi).contains(&force[i]);
    let max = force[a..b].iter().fold(f64::NEG_INFINITY, |m, &v| m.max(v));
    let meets_targets = in_range(first)
        && in_range(second)
        && force[valley] < GRF_VALLEY_MAX_BW
        && force[valley] < force[first].min(force[second])
        && max <= hi;
    StanceForce {
        start_s: start,
        end_s: end,
        next_start_s,
        first_peak: point(first),
        valley: point(valley),
        second_peak: point(second),
        meets_targets,
    }
}

fn mean(values: impl Iterator<Item = f64>) -> f64 {
    let (sum, count) = values.fold((0.0, 0usize), |(s, n), v| (s + v, n + 1));
    if count > 0 {
        sum / count as f64
    } else {
        f64::NAN
    }
}

/// The steady stances of one foot: contacts of the filtered force that start after
/// start-up and end before the recording does.
fn foot_force(forces: &FilteredForces, foot: usize, weight_n: f64, options: &GaitOptions) -> (FootForce, Vec<(usize, usize)>) {
    let (time, force) = (&forces.time, &forces.feet_bw[foot]);
    let threshold = options.contact_threshold / weight_n;
    let runs = contact_runs(time, |i| force[i] >= threshold, options.min_contact_time);
    let steady: Vec<(usize, usize)> = runs
        .iter()
        .copied()
        .filter(|&(a, b)| time[a] > options.startup_time && a > 0 && b < time.len())
        .collect();
    let stances: Vec<StanceForce> = steady
        .iter()
        .map(|&(a, b)| {
            let next = runs.iter().find(|&&(c, _)| c > a).map(|&(c, _)| time[c]);
            stance_force(time, force, (a, b), next)
        })
        .collect();
    let (lo, hi) = GRF_PEAK_RANGE_BW;
    let max_filtered_bw = time
        .iter()
        .zip(force)
        .filter(|(t, _)| **t > options.startup_time)
        .fold(f64::NEG_INFINITY, |m, (_, &f)| m.max(f));
    let peaks_within = stances.iter().all(|s| (lo..=hi).contains(&s.first_peak.force_bw) && (lo..=hi).contains(&s.second_peak.force_bw));
    let valley_below = stances
        .iter()
        .all(|s| s.valley.force_bw < GRF_VALLEY_MAX_BW && s.valley.force_bw < s.first_peak.force_bw.min(s.second_peak.force_bw));
    let no_sample_above = max_filtered_bw <= hi;
    let summary = FootForce {
        first_peak_bw: mean(stances.iter().map(|s| s.first_peak.force_bw)),
        valley_bw: mean(stances.iter().map(|s| s.valley.force_bw)),
        second_peak_bw: mean(stances.iter().map(|s| s.second_peak.force_bw)),
        max_filtered_bw,
        stance_fraction: mean(stances.iter().filter_map(|s| s.next_start_s.map(|next| (s.end_s - s.start_s) / (next - s.start_s)))),
        peaks_within_1_0_to_1_5_bw: peaks_within,
        valley_below_0_9_bw: valley_below,
        no_sample_above_1_5_bw: no_sample_above,
        meets_targets: !stances.is_empty() && peaks_within && valley_below && no_sample_above,
        stances,
    };
    (summary, runs)
}

fn ground_force(forces: &FilteredForces, options: &GaitOptions) -> GroundForce {
    let body_weight_n = forces.body_mass_kg * GRAVITY;
    let (left, _) = foot_force(forces, 0, body_weight_n, options);
    let (right, _) = foot_force(forces, 1, body_weight_n, options);
    let threshold = options.contact_threshold / body_weight_n;
    let time = &forces.time;
    // Double support over each right stride (contact to next contact).
    let double_support_fraction = mean(right.stances.iter().filter_map(|s| {
        let next = s.next_start_s?;
        let (mut both, mut samples) = (0usize, 0usize);
        for (i, &t) in time.iter().enumerate() {
            if t >= s.start_s && t < next {
                samples += 1;
                both += usize::from(forces.feet_bw[0][i] >= threshold && forces.feet_bw[1][i] >= threshold);
            }
        }
        (samples > 0).then(|| both as f64 / samples as f64)
    }));
    GroundForce {
        filter: forces.filter.clone(),
        body_mass_kg: forces.body_mass_kg,
        body_weight_n,
        meets_targets: left.meets_targets && right.meets_targets,
        left,
        right,
        double_support_fraction,
    }
}

fn spatiotemporal(c: &Columns, left: &[f64], right: &[f64]) -> Option<Spatiotemporal> {
    let (mut strides, mut total_time, mut total_length) = (0usize, 0.0, 0.0);
    for strikes in [left, right] {
        for w in strikes.windows(2) {
            strides += 1;
            total_time += w[1] - w[0];
            total_length += interpolate(&c.time, &c.pelvis_x, w[1]) - interpolate(&c.time, &c.pelvis_x, w[0]);
        }
    }
    if strides == 0 || total_time <= 0.0 {
        return None;
    }
    let stride_time_s = total_time / strides as f64;
    let stride_length_m = total_length / strides as f64;
    let speed_mps = total_length / total_time;
    let cadence = 120.0 / stride_time_s;
    let predicted = alexander1976_stride_length(speed_mps, c.hip_height);
    let predicted_cadence = 120.0 * speed_mps / predicted;
    Some(Spatiotemporal {
        strides,
        stride_time_s,
        stride_length_m,
        speed_mps,
        cadence_steps_per_min: cadence,
        hip_height_m: c.hip_height,
        healthy_relation: HEALTHY_RELATION,
        predicted_stride_length_alexander1976_m: predicted,
        predicted_cadence_alexander1976_steps_per_min: predicted_cadence,
        stride_length_ratio: stride_length_m / predicted,
        cadence_ratio: cadence / predicted_cadence,
    })
}

/// Each joint type's (hip, knee, ankle) angle at every one of `normative`'s cycle fractions of
/// the stride from `start` to `end` (s), read by `angle_at(joint, t)`: the samples that are
/// compared with Winter's cycle, here and by the effort fitness.
pub fn stride_samples(normative: &NormativeCycle, start: f64, end: f64, angle_at: impl Fn(usize, f64) -> f64) -> [Vec<f64>; 3] {
    std::array::from_fn(|joint| {
        normative.cycle_fractions().iter().map(|&f| angle_at(joint, start + f * (end - start))).collect()
    })
}

/// Pearson's r of each joint type's [`stride_samples`] with `normative`'s angles.
pub fn stride_correlation(normative: &NormativeCycle, samples: &[Vec<f64>; 3]) -> [f64; 3] {
    std::array::from_fn(|joint| pearson(&samples[joint], normative.angles(joint)))
}

fn compare_cycle(c: &Columns, forces: &FilteredForces, normative: &NormativeCycle, options: &GaitOptions, start: f64, end: f64) -> CycleComparison {
    let duration = end - start;
    let samples = stride_samples(normative, start, end, |joint, t| interpolate(&c.time, &c.angles[joint], t));
    // Correlation, RMS difference and range do not depend on the sign convention (the clinical
    // one flips our knee), so they are taken in the model's, in degrees.
    let correlation = stride_correlation(normative, &samples);
    let mut rms = [0.0; 3];
    let mut range = [0.0; 3];
    for joint in 0..3 {
        let simulated: Vec<f64> = samples[joint].iter().map(|a| a.to_degrees()).collect();
        let reference: Vec<f64> = normative.angles(joint).iter().map(|a| a.to_degrees()).collect();
        let n = simulated.len().min(reference.len()).max(1);
        rms[joint] = (simulated.iter().zip(&reference).map(|(s, r)| (s - r).powi(2)).sum::<f64>() / n as f64).sqrt();
        let (lo, hi) = simulated.iter().fold((f64::INFINITY, f64::NEG_INFINITY), |(lo, hi), &v| (lo.min(v), hi.max(v)));
        range[joint] = hi - lo;
    }
    let stride = interpolate(&c.time, &c.pelvis_x, end) - interpolate(&c.time, &c.pelvis_x, start);
    // Contact from the filtered force, as the ground-force analysis reads it.
    let threshold = options.contact_threshold / (c.mass * GRAVITY);
    let (mut right_down, mut both_down, mut samples) = (0usize, 0usize, 0usize);
    for i in 0..c.time.len() {
        if c.time[i] >= start && c.time[i] < end {
            samples += 1;
            let r = forces.feet_bw[1][i] >= threshold;
            let l = forces.feet_bw[0][i] >= threshold;
            right_down += usize::from(r);
            both_down += usize::from(r && l);
        }
    }
    let fraction = |count: usize| if samples > 0 { count as f64 / samples as f64 } else { f64::NAN };
    let per_joint = |v: [f64; 3]| PerJoint {
        hip: v[0],
        knee: v[1],
        ankle: v[2],
    };
    CycleComparison {
        start_s: start,
        duration_s: duration,
        stride_length_m: stride,
        speed_mps: if duration > 0.0 { stride / duration } else { f64::NAN },
        stance_fraction: fraction(right_down),
        double_support_fraction: fraction(both_down),
        correlation: per_joint(correlation),
        rms_difference_deg: per_joint(rms),
        range_of_motion_deg: per_joint(range),
    }
}

#[cfg(test)]
mod tests {
    use super::*;

    fn winter() -> NormativeCycle {
        NormativeCycle::winter2009().expect("the built-in cycle")
    }

    #[test]
    fn pearson_of_known_series() {
        let a = [1.0, 2.0, 3.0, 4.0];
        assert!((pearson(&a, &[2.0, 4.0, 6.0, 8.0]) - 1.0).abs() < 1e-12);
        assert!((pearson(&a, &[8.0, 6.0, 4.0, 2.0]) + 1.0).abs() < 1e-12);
        assert!(pearson(&a, &[1.0, 1.0, 1.0, 1.0]).is_nan());
        let r = pearson(&a, &[1.0, 3.0, 2.0, 4.0]);
        assert!((r - 0.8).abs() < 1e-12, "{r}");
    }

    #[test]
    fn heel_strikes_skip_chatter_and_scuffs() {
        let times: Vec<f64> = (0..1000).map(|i| i as f64 * 0.01).collect();
        // Contact from 2.0 s with a bounce at 2.15 s, lift-off at 2.5 s, a 30 ms toe scuff at
        // 2.7 s, next contact at 3.0 s; a touch at 1.5 s that is before `after`.
        let on = |t: f64| {
            ((2.0..2.5).contains(&t) && !(2.15..2.17).contains(&t))
                || (2.7..2.73).contains(&t)
                || (1.5..1.7).contains(&t)
                || t >= 3.0
        };
        let force: Vec<f64> = times.iter().map(|&t| if on(t) { 500.0 } else { 0.0 }).collect();
        let strikes = heel_strikes(&times, &force, &GaitOptions::default(), 1.8);
        assert_eq!(strikes.len(), 2, "{strikes:?}");
        assert!((strikes[0] - 2.0).abs() < 1e-9 && (strikes[1] - 3.0).abs() < 1e-9, "{strikes:?}");
    }

    /// A synthetic gait that plays Winter's cycle at 1 s per stride (right leg; left half a
    /// cycle later) correlates perfectly, whatever the speed, and its strides are found.
    #[test]
    fn a_gait_that_replays_winter_correlates_fully() {
        let normative = winter();
        let h = 1e-3;
        let time: Vec<f64> = (0..=10_000).map(|i| i as f64 * h).collect();
        let phase = |t: f64, offset: f64| (t + offset).rem_euclid(1.0);
        let stance = |p: f64| if p < 0.6 { 600.0 } else { 0.0 };
        let columns = Columns {
            grf_r: time.iter().map(|&t| stance(phase(t, 0.0))).collect(),
            grf_l: time.iter().map(|&t| stance(phase(t, 0.5))).collect(),
            pelvis_x: time.iter().map(|&t| 1.3 * t).collect(),
            angles: std::array::from_fn(|j| {
                time.iter()
                    .map(|&t| interpolate(normative.cycle_fractions(), normative.angles(j), phase(t, 0.0)))
                    .collect()
            }),
            mass: 75.0,
            hip_height: 0.9,
            torques: Default::default(),
            velocities: Default::default(),
            time,
        };
        let summary = analyse_columns(&columns, &normative, &GaitOptions::default());
        assert!(summary.alternating, "{summary:?}");
        // Strikes at 2, 3, …, 9 s (the one at 1.0 s is not after start-up; a contact that
        // starts at the last sample, 10 s, is too short to count).
        assert_eq!(summary.heel_strikes_right.len(), 8, "{:?}", summary.heel_strikes_right);
        for (k, t) in summary.heel_strikes_right.iter().enumerate() {
            assert!((t - (k as f64 + 2.0)).abs() < 2e-3, "{:?}", summary.heel_strikes_right);
        }
        let cycle = summary.cycle.expect("a cycle");
        assert!((cycle.duration_s - 1.0).abs() < 2e-3, "{cycle:?}");
        assert!((cycle.speed_mps - 1.3).abs() < 1e-2);
        assert!((summary.speed_after_startup_mps - 1.3).abs() < 1e-9);
        // Contact is read on the filtered force, whose zero-lag response spreads a square
        // edge by a few milliseconds each way (measured: stance 0.609, double support 0.218).
        assert!((cycle.stance_fraction - 0.6).abs() < 0.015, "{cycle:?}");
        assert!((cycle.double_support_fraction - 0.2).abs() < 0.025, "{cycle:?}");
        // The same from the filtered stances of both feet, over every steady stride.
        let grf = &summary.ground_force;
        for foot in [&grf.left, &grf.right] {
            assert!((foot.stance_fraction - 0.6).abs() < 0.015, "{:?}", foot.stance_fraction);
        }
        assert!((grf.double_support_fraction - 0.2).abs() < 0.025, "{}", grf.double_support_fraction);
        let st = summary.spatiotemporal.as_ref().expect("strides");
        assert!((st.stride_time_s - 1.0).abs() < 2e-3 && (st.cadence_steps_per_min - 120.0).abs() < 0.3, "{st:?}");
        assert!((st.stride_length_m - 1.3).abs() < 1e-2 && (st.speed_mps - 1.3).abs() < 1e-2, "{st:?}");
        for r in [cycle.correlation.hip, cycle.correlation.knee, cycle.correlation.ankle] {
            assert!(r > 0.99, "{cycle:?}");
        }
        // Half a cycle out of phase, the hip (a near-sinusoid) anticorrelates.
        let mut shifted = columns;
        let n = shifted.time.len();
        shifted.angles[0] = (0..n).map(|i| shifted.angles[0][(i + 500) % n]).collect();
        let cycle = analyse_columns(&shifted, &normative, &GaitOptions::default()).cycle.expect("cycle");
        assert!(cycle.correlation.hip < -0.8, "{cycle:?}");
    }

    #[test]
    fn one_footed_shuffle_does_not_alternate() {
        assert!(!strikes_alternate(&[1.0, 2.0, 3.0], &[1.5, 1.6, 3.5]));
        assert!(strikes_alternate(&[1.0, 2.0, 3.0], &[1.5, 2.5, 3.5]));
        assert!(!strikes_alternate(&[1.0], &[1.5]));
    }
    /// A sampled sinusoid's power after `zero_lag_lowpass` over its power before, away from
    /// the ends.
    fn power_gain(frequency: f64, sample_rate: f64, cutoff: f64) -> f64 {
        let x: Vec<f64> = (0..4000).map(|i| (2.0 * PI * frequency * i as f64 / sample_rate).sin()).collect();
        let y = zero_lag_lowpass(&x, sample_rate, cutoff).expect("filter");
        let power = |v: &[f64]| v[1000..3000].iter().map(|a| a * a).sum::<f64>();
        power(&y) / power(&x)
    }

    #[test]
    fn force_plate_filter_passes_dc_halves_the_power_at_the_cutoff_and_stops_above() {
        let constant = zero_lag_lowpass(&[700.0; 500], 1000.0, 50.0).expect("filter");
        assert!(constant.iter().all(|v| (v - 700.0).abs() < 1e-9), "{:?}", &constant[..5]);
        // Half the power at the cutoff, at both recording rates of the walks (h = 1 and 4 ms).
        for rate in [1000.0, 250.0] {
            let at_cutoff = power_gain(50.0, rate, 50.0);
            assert!((at_cutoff - 0.5).abs() < 0.01, "{rate} Hz: {at_cutoff}");
        }
        assert!(power_gain(5.0, 1000.0, 50.0) > 0.999);
        // Two passes of a 2nd-order section fall 24 dB an octave: about 3e-5 at 4x the cutoff.
        assert!(power_gain(200.0, 1000.0, 50.0) < 1e-4);
        assert!(matches!(zero_lag_lowpass(&[1.0; 10], 100.0, 50.0), Err(FilterError::AboveNyquist { .. })));
        assert!(matches!(zero_lag_lowpass(&[1.0; 10], 1000.0, -5.0), Err(FilterError::Cutoff(_))));
    }

    /// A symmetric pulse keeps its peak time through the zero-lag filter (a single forward
    /// pass would delay it by several samples).
    #[test]
    fn force_plate_filter_has_no_lag() {
        let rate = 1000.0;
        let pulse: Vec<f64> = (0..1000).map(|i| (-((i as f64 - 400.0) / 15.0).powi(2)).exp()).collect();
        let argmax = |v: &[f64]| (0..v.len()).fold(0, |b, i| if v[i] > v[b] { i } else { b });
        let y = zero_lag_lowpass(&pulse, rate, 20.0).expect("filter");
        assert_eq!(argmax(&y), 400);
        assert!(y[400] < 0.99, "the 20 Hz filter should flatten a 15 ms pulse: {}", y[400]);
        let mut forward = pulse.clone();
        Biquad::butterworth_lowpass((PI * 20.0 / rate).tan()).run(&mut forward);
        assert!(argmax(&forward) > 405, "{}", argmax(&forward));
    }

    /// A double hump with its peaks at 25 % and 75 % of the stance and its valley at mid-stance.
    fn double_hump(fraction: f64, peak: f64, valley: f64) -> f64 {
        let shape = |f: f64| 0.5 * (PI * f).sin() + (-((f - 0.25) / 0.12f64).powi(2)).exp() + (-((f - 0.75) / 0.12f64).powi(2)).exp();
        // Scaled so that 25 % of the stance reaches `peak` and mid-stance `valley`.
        let (p, v) = (shape(0.25), shape(0.5));
        valley + (shape(fraction) - v) * (peak - valley) / (p - v)
    }

    /// Synthetic contacts: each foot on the ground 0.6 s of every 1 s stride (the left half
    /// a stride later), a double hump in each stance; 75 kg.
    fn synthetic_forces(peak: f64, valley: f64) -> FilteredForces {
        let time: Vec<f64> = (0..=8000).map(|i| i as f64 * 1e-3).collect();
        let weight = 75.0 * GRAVITY;
        let foot = |offset: f64| -> Vec<f64> {
            time.iter()
                .map(|&t| {
                    let p = (t + offset).rem_euclid(1.0);
                    if p < 0.6 {
                        weight * double_hump(p / 0.6, peak, valley).max(0.0)
                    } else {
                        0.0
                    }
                })
                .collect()
        };
        let (left, right) = (foot(0.5), foot(0.0));
        filter_forces(&time, [&left, &right], 75.0)
    }

    #[test]
    fn peaks_and_valley_of_a_double_hump() {
        let forces = synthetic_forces(1.2, 0.7);
        assert!(forces.filter.applied && (forces.filter.sample_rate_hz - 1000.0).abs() < 1e-6);
        let grf = ground_force(&forces, &GaitOptions::default());
        for foot in [&grf.left, &grf.right] {
            // Stances from 1.5 (left) or 2 (right) to 7.x s, the last one complete.
            assert!((5..=6).contains(&foot.stances.len()), "{}", foot.stances.len());
            for s in &foot.stances {
                assert!((s.first_peak.force_bw - 1.2).abs() < 0.02, "{s:?}");
                assert!((s.second_peak.force_bw - 1.2).abs() < 0.02, "{s:?}");
                assert!((s.valley.force_bw - 0.7).abs() < 0.02, "{s:?}");
                assert!((s.first_peak.stance_fraction - 0.25).abs() < 0.03, "{s:?}");
                assert!((s.valley.stance_fraction - 0.5).abs() < 0.03, "{s:?}");
                assert!((s.second_peak.stance_fraction - 0.75).abs() < 0.03, "{s:?}");
                assert!(s.meets_targets);
            }
            assert!(foot.peaks_within_1_0_to_1_5_bw && foot.valley_below_0_9_bw && foot.no_sample_above_1_5_bw);
            assert!((foot.max_filtered_bw - 1.2).abs() < 0.02);
            assert!((foot.stance_fraction - 0.6).abs() < 0.01, "{}", foot.stance_fraction);
        }
        assert!(grf.meets_targets);
        // The filter spreads the contact edges by a few milliseconds (measured 0.212).
        assert!((grf.double_support_fraction - 0.2).abs() < 0.02, "{}", grf.double_support_fraction);
        // Peaks of 1.7 body weights break the range and the 1.5 limit; a shallow valley of
        // 0.95 breaks the valley target alone.
        let high = ground_force(&synthetic_forces(1.7, 0.7), &GaitOptions::default());
        assert!(!high.left.peaks_within_1_0_to_1_5_bw && !high.left.no_sample_above_1_5_bw && high.left.valley_below_0_9_bw);
        assert!(!high.meets_targets);
        let flat = ground_force(&synthetic_forces(1.1, 0.95), &GaitOptions::default());
        assert!(flat.right.peaks_within_1_0_to_1_5_bw && !flat.right.valley_below_0_9_bw && !flat.right.meets_targets);
    }

    /// Contacts of 0.7 s of every 1 s stride on the right and 0.5 s on the left, both from
    /// the same instant: stance 0.7 and 0.5, double support 0.5 of the right stride; a 20 ms
    /// bounce at heel strike does not split a stance.
    #[test]
    fn stance_and_double_support_of_synthetic_contacts() {
        let time: Vec<f64> = (0..=6000).map(|i| i as f64 * 1e-3).collect();
        let weight = 80.0 * GRAVITY;
        let contact = |length: f64, bounce: bool| -> Vec<f64> {
            time.iter()
                .map(|&t| {
                    let p = t.rem_euclid(1.0);
                    let bounced = bounce && (0.03..0.05).contains(&p);
                    if p < length && !bounced {
                        weight
                    } else {
                        0.0
                    }
                })
                .collect()
        };
        let forces = filter_forces(&time, [&contact(0.5, false), &contact(0.7, true)], 80.0);
        let grf = ground_force(&forces, &GaitOptions::default());
        assert!((grf.right.stance_fraction - 0.7).abs() < 0.01, "{}", grf.right.stance_fraction);
        assert!((grf.left.stance_fraction - 0.5).abs() < 0.01, "{}", grf.left.stance_fraction);
        assert!((grf.double_support_fraction - 0.5).abs() < 0.01, "{}", grf.double_support_fraction);
        // Stances starting at 2, 3, 4 s (1 s is start-up; the one at 5 s is complete too).
        assert_eq!(grf.right.stances.len(), 4, "{:?}", grf.right.stances);
    }

    /// Alexander's relation: 2.3 hip heights at a Froude number of 1; the 1.2 m/s of a
    /// healthy adult with a 0.9 m hip height gives a 1.2 m stride.
    #[test]
    fn alexander_stride_length() {
        let h = 0.9;
        assert!((alexander1976_stride_length((GRAVITY * h).sqrt(), h) - 2.3 * h).abs() < 1e-12);
        let stride = alexander1976_stride_length(1.2, h);
        assert!((stride - 1.20).abs() < 0.01, "{stride}");
        assert!(alexander1976_stride_length(0.0, h).is_nan());
    }

    #[test]
    fn joint_effort_of_a_held_torque() {
        // 10 N·m on hip_l for 2 s at 1 rad/s, then -10 N·m at 1 rad/s (negative work).
        let time: Vec<f64> = (0..=400).map(|i| i as f64 * 0.01).collect();
        let mut torques: [Vec<f64>; 6] = std::array::from_fn(|_| vec![0.0; time.len()]);
        let mut velocities: [Vec<f64>; 6] = std::array::from_fn(|_| vec![0.0; time.len()]);
        for (k, &t) in time.iter().enumerate() {
            torques[0][k] = if t < 2.0 - 1e-9 { 10.0 } else { -10.0 };
            velocities[0][k] = 1.0;
        }
        velocities[0][7] = -3.0;
        let effort = joint_effort(&time, &torques, &velocities);
        let hip = &effort[0];
        assert_eq!(hip.joint, "hip_l");
        assert_eq!(hip.peak_abs_torque_nm, 10.0);
        assert!((hip.mean_abs_torque_nm - 10.0).abs() < 1e-9);
        assert!((hip.integral_torque_squared - 400.0).abs() < 1e-9);
        // 2 s of 10 W less the one step at -3 rad/s.
        assert!((hip.positive_work_j - (20.0 - 0.1)).abs() < 1e-9, "{}", hip.positive_work_j);
        assert_eq!(hip.peak_speed_rad_per_s, 3.0);
        assert_eq!(effort[1].peak_abs_torque_nm, 0.0);
    }
}
