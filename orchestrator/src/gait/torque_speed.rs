//! Torque-speed envelopes: what each joint's motor must deliver (#22).
//!
//! A joint actuator (motor and gearbox) is chosen from a few figures of the joint-side load:
//! the peak torque and speed, the RMS torque (against the continuous, thermal rating), the
//! peak power, and the operating points (|θ̇|, |τ|) the drive's torque-speed curve must
//! enclose. From a
//! recorded walk, per joint type (hip, knee, ankle: one design serves both legs, so the samples
//! of both are pooled), over the samples after the start-up from standing:
//!
//! * **envelope**: the operating points that no other sample exceeds in both speed and torque
//!   (the Pareto front of (|θ̇|, |τ|)), in increasing speed and so decreasing torque. The torque
//!   needed at speed w or faster is the torque of the first corner at or above w: a motor
//!   whose curve lies on or above this staircase covers every sample;
//! * peak |τ|, mean |τ|, RMS τ, peak |θ̇|, peak mechanical power max τ·θ̇ (motoring) and min τ·θ̇
//!   (braking: the joint drives the motor);
//! * the 99th percentiles of |τ| and |θ̇| over time: the same figures without the brief
//!   transients (a foot slap at heel strike turns the ankle at tens of rad/s for milliseconds,
//!   which a motor may meet backdriven rather than by its rated speed), and the share of the
//!   time spent braking.
//!
//! Every sample weighs the time to the next one (the master's zero-order hold).

use serde::{Deserialize, Serialize};

/// Joint types, in [`crate::walking::scoring::JOINTS`] order of their left joint.
pub const JOINT_TYPES: [&str; 3] = ["hip", "knee", "ankle"];

/// One corner of an [`TorqueSpeed::envelope`].
#[derive(Debug, Clone, Copy, PartialEq, Serialize, Deserialize)]
pub struct OperatingPoint {
    pub speed_rad_per_s: f64,
    #[serde(rename = "torque_Nm")]
    pub torque_nm: f64,
}

/// The load on one joint type's actuator, both legs pooled.
#[derive(Debug, Clone, PartialEq, Serialize, Deserialize)]
pub struct TorqueSpeed {
    /// `hip`, `knee` or `ankle`.
    pub joint: String,
    /// The time window (s) the samples come from.
    pub from_s: f64,
    pub to_s: f64,
    #[serde(rename = "peak_abs_torque_Nm")]
    pub peak_abs_torque_nm: f64,
    /// ∫|τ| dt / T over both legs.
    #[serde(rename = "mean_abs_torque_Nm")]
    pub mean_abs_torque_nm: f64,
    /// √(∫τ² dt / T) over both legs.
    #[serde(rename = "rms_torque_Nm")]
    pub rms_torque_nm: f64,
    pub peak_speed_rad_per_s: f64,
    /// max τ·θ̇ (W).
    #[serde(rename = "peak_power_W")]
    pub peak_power_w: f64,
    /// min τ·θ̇ (W), ≤ 0: the joint driving the motor.
    #[serde(rename = "peak_braking_power_W")]
    pub peak_braking_power_w: f64,
    /// |τ| and |θ̇| exceeded for 1 % of the time.
    #[serde(rename = "p99_abs_torque_Nm")]
    pub p99_abs_torque_nm: f64,
    pub p99_speed_rad_per_s: f64,
    /// Share of the time with τ·θ̇ < 0.
    pub braking_fraction: f64,
    /// The Pareto front of (|θ̇|, |τ|), increasing speed.
    pub envelope: Vec<OperatingPoint>,
}

impl TorqueSpeed {
    /// The scalar figures by their JSON (and CSV) names.
    pub fn figures(&self) -> [(&'static str, f64); 9] {
        [
            ("peak_abs_torque_Nm", self.peak_abs_torque_nm),
            ("mean_abs_torque_Nm", self.mean_abs_torque_nm),
            ("rms_torque_Nm", self.rms_torque_nm),
            ("peak_speed_rad_per_s", self.peak_speed_rad_per_s),
            ("p99_abs_torque_Nm", self.p99_abs_torque_nm),
            ("p99_speed_rad_per_s", self.p99_speed_rad_per_s),
            ("peak_power_W", self.peak_power_w),
            ("peak_braking_power_W", self.peak_braking_power_w),
            ("braking_fraction", self.braking_fraction),
        ]
    }

    /// The torque (N·m) needed at speed `speed` or faster: the envelope's staircase.
    pub fn torque_needed_at(&self, speed: f64) -> f64 {
        self.envelope.iter().find(|p| p.speed_rad_per_s >= speed).map_or(0.0, |p| p.torque_nm)
    }

    /// The envelope as a closed staircase from (0, peak torque) to (peak speed, 0), for plots.
    pub fn staircase(&self) -> Vec<(f64, f64)> {
        let mut points = Vec::with_capacity(2 * self.envelope.len() + 1);
        let mut speed = 0.0;
        for p in &self.envelope {
            points.push((speed, p.torque_nm));
            points.push((p.speed_rad_per_s, p.torque_nm));
            speed = p.speed_rad_per_s;
        }
        points.push((speed, 0.0));
        points
    }
}

/// The envelopes of [`JOINT_TYPES`] from `torques` and `velocities` ([`crate::walking::scoring::JOINTS`]
/// order) sampled at `time`, over the samples at or after `from` (s).
pub fn torque_speed(time: &[f64], torques: &[Vec<f64>; 6], velocities: &[Vec<f64>; 6], from: f64) -> Vec<TorqueSpeed> {
    let n = torques.iter().chain(velocities).map(Vec::len).fold(time.len(), usize::min);
    // Sample k holds until k + 1: the last sample weighs nothing.
    let weights: Vec<f64> = (0..n)
        .map(|k| if k + 1 < n && time[k] >= from { time[k + 1] - time[k] } else { 0.0 })
        .collect();
    let to = if n > 0 { time[n - 1] } else { f64::NAN };
    JOINT_TYPES
        .iter()
        .enumerate()
        .map(|(j, joint)| {
            // Samples (weight, τ, θ̇) of the left (j) and right (j + 3) joint.
            let weights = &weights;
            let samples: Vec<(f64, f64, f64)> = [j, j + 3]
                .iter()
                .flat_map(|&side| (0..n).map(move |k| (weights[k], torques[side][k], velocities[side][k])))
                .filter(|&(w, tau, speed)| w > 0.0 && tau.is_finite() && speed.is_finite())
                .collect();
            let total: f64 = samples.iter().map(|s| s.0).sum();
            let fold = |f: fn(f64, f64) -> f64, start: f64, value: fn(&(f64, f64, f64)) -> f64| {
                samples.iter().map(value).fold(start, f)
            };
            let absolute: f64 = samples.iter().map(|&(w, tau, _)| w * tau.abs()).sum();
            let squared: f64 = samples.iter().map(|&(w, tau, _)| w * tau * tau).sum();
            let braking: f64 = samples.iter().filter(|s| s.1 * s.2 < 0.0).map(|s| s.0).sum();
            let points: Vec<(f64, f64, f64)> = samples.iter().map(|&(w, tau, speed)| (w, speed.abs(), tau.abs())).collect();
            TorqueSpeed {
                joint: (*joint).to_owned(),
                from_s: from,
                to_s: to,
                peak_abs_torque_nm: fold(f64::max, 0.0, |s| s.1.abs()),
                mean_abs_torque_nm: absolute / total,
                rms_torque_nm: (squared / total).sqrt(),
                peak_speed_rad_per_s: fold(f64::max, 0.0, |s| s.2.abs()),
                peak_power_w: fold(f64::max, 0.0, |s| s.1 * s.2),
                peak_braking_power_w: fold(f64::min, 0.0, |s| s.1 * s.2),
                p99_abs_torque_nm: weighted_quantile(points.iter().map(|p| (p.0, p.2)), 0.99),
                p99_speed_rad_per_s: weighted_quantile(points.iter().map(|p| (p.0, p.1)), 0.99),
                braking_fraction: braking / total,
                envelope: pareto_front(points.iter().map(|p| (p.1, p.2))),
            }
        })
        .collect()
}

/// The smallest value whose cumulative weight reaches `q` of the total (NaN without weight).
fn weighted_quantile(samples: impl Iterator<Item = (f64, f64)>, q: f64) -> f64 {
    let mut samples: Vec<(f64, f64)> = samples.collect();
    samples.sort_by(|a, b| a.1.total_cmp(&b.1));
    let total: f64 = samples.iter().map(|s| s.0).sum();
    let mut cumulative = 0.0;
    for (w, value) in &samples {
        cumulative += w;
        if cumulative >= q * total {
            return *value;
        }
    }
    f64::NAN
}

/// The points (speed, torque) that no other exceeds in both, by increasing speed.
fn pareto_front(points: impl Iterator<Item = (f64, f64)>) -> Vec<OperatingPoint> {
    let mut points: Vec<(f64, f64)> = points.collect();
    // Fastest first; of equal speeds the strongest first, so that only it can enter the front.
    points.sort_by(|a, b| b.0.total_cmp(&a.0).then(b.1.total_cmp(&a.1)));
    let mut front = Vec::new();
    let mut strongest = f64::NEG_INFINITY;
    for (speed, torque) in points {
        if torque > strongest {
            strongest = torque;
            front.push(OperatingPoint {
                speed_rad_per_s: speed,
                torque_nm: torque,
            });
        }
    }
    front.reverse();
    front
}

#[cfg(test)]
mod tests {
    use super::*;

    fn columns(n: usize, dt: f64, tau: impl Fn(usize, f64) -> f64, speed: impl Fn(usize, f64) -> f64) -> (Vec<f64>, [Vec<f64>; 6], [Vec<f64>; 6]) {
        let time: Vec<f64> = (0..n).map(|k| k as f64 * dt).collect();
        let torques = std::array::from_fn(|j| time.iter().map(|&t| tau(j, t)).collect());
        let speeds = std::array::from_fn(|j| time.iter().map(|&t| speed(j, t)).collect());
        (time, torques, speeds)
    }

    #[test]
    fn a_sinusoidal_load_gives_its_textbook_figures() {
        // τ = A sin ωt, θ̇ = V cos ωt on every joint: RMS A/√2, peak power A·V/2, braking half
        // the time, and the envelope is the quarter ellipse (τ/A)² + (θ̇/V)² = 1.
        let (a, v, omega) = (40.0, 3.0, 2.0 * std::f64::consts::PI);
        let (time, tau, speed) = columns(20_001, 1e-4, |_, t| a * (omega * t).sin(), |_, t| v * (omega * t).cos());
        let result = torque_speed(&time, &tau, &speed, 0.0);
        assert_eq!(result.len(), 3);
        for r in &result {
            assert!((r.peak_abs_torque_nm - a).abs() < 1e-6, "{r:?}");
            assert!((r.rms_torque_nm - a / 2f64.sqrt()).abs() < 1e-3, "{r:?}");
            assert!((r.mean_abs_torque_nm - 2.0 * a / std::f64::consts::PI).abs() < 1e-3, "{r:?}");
            assert!((r.peak_speed_rad_per_s - v).abs() < 1e-6);
            assert!((r.peak_power_w - a * v / 2.0).abs() < 1e-3);
            assert!((r.peak_braking_power_w + a * v / 2.0).abs() < 1e-3);
            assert!((r.braking_fraction - 0.5).abs() < 1e-3);
            // 99 % of the time |sin| is below sin(0.99 · π/2).
            assert!((r.p99_abs_torque_nm - a * (0.99 * std::f64::consts::FRAC_PI_2).sin()).abs() < 1e-2, "{}", r.p99_abs_torque_nm);
            assert!(r.envelope.len() > 100);
            for p in &r.envelope {
                let on_ellipse = (p.torque_nm / a).powi(2) + (p.speed_rad_per_s / v).powi(2);
                assert!((on_ellipse - 1.0).abs() < 1e-6, "{p:?}");
            }
            assert!(r.envelope.windows(2).all(|w| w[0].speed_rad_per_s < w[1].speed_rad_per_s && w[0].torque_nm > w[1].torque_nm));
        }
    }

    #[test]
    fn the_envelope_covers_every_sample_and_no_corner_is_dominated() {
        // A deterministic scatter; the left and right legs differ.
        let (time, tau, speed) = columns(
            5_000,
            1e-3,
            |j, t| 30.0 * (7.3 * t + j as f64).sin() * (1.1 * t).cos() + if j >= 3 { 5.0 } else { 0.0 },
            |j, t| 4.0 * (3.1 * t * (1 + j) as f64).cos() * (0.7 * t).sin(),
        );
        let result = torque_speed(&time, &tau, &speed, 1.0);
        for (j, r) in result.iter().enumerate() {
            for side in [j, j + 3] {
                for k in 0..time.len() - 1 {
                    if time[k] >= 1.0 {
                        assert!(r.torque_needed_at(speed[side][k].abs()) >= tau[side][k].abs(), "sample {k} of joint {side}");
                    }
                }
            }
            for p in &r.envelope {
                let dominated = [j, j + 3].iter().any(|&side| {
                    (0..time.len() - 1).any(|k| time[k] >= 1.0 && speed[side][k].abs() > p.speed_rad_per_s && tau[side][k].abs() > p.torque_nm)
                });
                assert!(!dominated, "{p:?}");
            }
            let stairs = r.staircase();
            assert_eq!(stairs.first().map(|p| p.1), Some(r.peak_abs_torque_nm));
            assert_eq!(stairs.last(), Some(&(r.peak_speed_rad_per_s, 0.0)));
        }
    }

    #[test]
    fn samples_before_the_window_and_the_last_sample_do_not_count() {
        // A huge torque before 1 s and at the very last sample: neither is in the figures.
        let n = 3_001;
        let (time, tau, speed) = columns(n, 1e-3, |_, t| if (1.0..=2.9995).contains(&t) { 10.0 } else { 1e6 }, |_, _| 1.0);
        let r = &torque_speed(&time, &tau, &speed, 1.0)[1];
        assert_eq!(r.peak_abs_torque_nm, 10.0);
        assert!((r.rms_torque_nm - 10.0).abs() < 1e-9 && (r.mean_abs_torque_nm - 10.0).abs() < 1e-9);
        assert_eq!(r.envelope, vec![OperatingPoint { speed_rad_per_s: 1.0, torque_nm: 10.0 }]);
        assert_eq!(r.braking_fraction, 0.0);
        assert_eq!((r.from_s, r.to_s), (1.0, 3.0));
    }
}
