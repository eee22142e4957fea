//! Normative healthy gait (Winter 2009), the source of the default reference-angle curves and a
//! yardstick for simulated gaits (the report compared with tracked healthy gait, SPEC 6).
//!
//! The data are `data/winter2009_gait_cycle.csv` (a copy of the project's `shared/data` file,
//! embedded at compile time): right hip flexion, knee flexion and ankle dorsiflexion in degrees
//! over one stride from heel strike (0 %) to the next heel strike (100 %), at 2 % steps,
//! derived from Winter's marker table A.1. Its README's conventions are converted to this
//! model's (SPEC 2.1): hip flexion positive (used as is: the CSV measures the thigh against the
//! trunk line, as the model's hip is measured against the pelvis that carries the trunk), knee
//! angle = −(knee flexion), ankle = +dorsiflexion; degrees → radians; then clamped into the
//! Table 1 range of the joint (a no-op for these data, kept so that other data stay valid
//! controller knots).
//!
//! The 100 % row is the next cycle's heel strike; the data are not exactly periodic (the hip
//! differs by 0.9° between 0 % and 100 %), so the periodic fits use the 50 samples 0…98 %.

use crate::params::{cycle_percent_to_phase, degrees, Joint};
use crate::pchip::PeriodicPchip;
use std::f64::consts::TAU;

/// The CSV text, embedded.
pub const WINTER2009_GAIT_CYCLE_CSV: &str = include_str!("../data/winter2009_gait_cycle.csv");

/// Knot merge tolerance used by the fit, the same as the controller's.
const FIT_MIN_GAP: f64 = crate::MIN_KNOT_GAP;

/// Why the gait table could not be read.
#[derive(Debug, Clone, PartialEq, thiserror::Error)]
pub enum NormativeError {
    #[error("gait table line {line}: {reason}")]
    Line { line: usize, reason: String },
    #[error("gait table has no samples")]
    Empty,
}

/// One stride of normative joint angles in this model's conventions.
#[derive(Debug, Clone, PartialEq)]
pub struct NormativeGait {
    /// Gait-cycle position of each sample (%, 0 = heel strike).
    pub cycle_percent: Vec<f64>,
    /// Angle (rad) per joint (hip, knee, ankle) at each sample.
    pub angles: [Vec<f64>; 3],
}

impl NormativeGait {
    /// The embedded Winter (2009) stride.
    pub fn winter2009() -> Result<Self, NormativeError> {
        Self::parse_csv(WINTER2009_GAIT_CYCLE_CSV)
    }

    /// Parses `gait_cycle_pct,hip_flex_deg,knee_flex_deg,ankle_dorsi_deg` rows; `#` lines and
    /// the header row are skipped.
    pub fn parse_csv(text: &str) -> Result<Self, NormativeError> {
        let mut gait = Self {
            cycle_percent: Vec::new(),
            angles: [Vec::new(), Vec::new(), Vec::new()],
        };
        for (number, line) in text.lines().enumerate() {
            let line = line.trim();
            if line.is_empty() || line.starts_with('#') || line.starts_with("gait_cycle_pct") {
                continue;
            }
            let error = |reason: String| NormativeError::Line {
                line: number + 1,
                reason,
            };
            let fields: Vec<f64> = line
                .split(',')
                .map(|f| {
                    f.trim()
                        .parse::<f64>()
                        .map_err(|e| error(format!("`{f}`: {e}")))
                })
                .collect::<Result<_, _>>()?;
            let [percent, hip, knee, ankle] = fields[..] else {
                return Err(error(format!("expected 4 columns, got {}", fields.len())));
            };
            if fields.iter().any(|v| !v.is_finite()) {
                return Err(error("non-finite value".into()));
            }
            gait.cycle_percent.push(percent);
            for (joint, angle) in
                Joint::ALL
                    .into_iter()
                    .zip([degrees(hip), -degrees(knee), degrees(ankle)])
            {
                let (min, max) = joint.angle_range();
                gait.angles[joint.index()].push(angle.clamp(min, max));
            }
        }
        if gait.cycle_percent.is_empty() {
            return Err(NormativeError::Empty);
        }
        Ok(gait)
    }

    /// The samples of one cycle (0 ≤ % < 100) of `joint` as (phase rad, angle rad).
    pub fn samples(&self, joint: Joint) -> impl Iterator<Item = (f64, f64)> + '_ {
        self.cycle_percent
            .iter()
            .zip(&self.angles[joint.index()])
            .filter(|(percent, _)| **percent < 100.0)
            .map(|(&percent, &angle)| (cycle_percent_to_phase(percent), angle))
    }

    /// The 4 samples of `joint` whose periodic pchip best reproduces all samples of the cycle
    /// (least sum of squared errors; exhaustive over all 4-subsets, ties to the first subset in
    /// sample order). Returned sorted by phase; `None` with fewer than 4 samples.
    pub fn best_fit_knots(&self, joint: Joint) -> Option<[(f64, f64); 4]> {
        let samples: Vec<(f64, f64)> = self.samples(joint).collect();
        let n = samples.len();
        if n < 4 {
            return None;
        }
        let squared_error = |knots: &[(f64, f64)]| -> f64 {
            match PeriodicPchip::new(knots, TAU, FIT_MIN_GAP) {
                Ok(curve) => samples
                    .iter()
                    .map(|&(phase, angle)| (curve.value(phase) - angle).powi(2))
                    .sum(),
                Err(_) => f64::INFINITY,
            }
        };
        let mut best = (f64::INFINITY, [0usize, 1, 2, 3]);
        for a in 0..n {
            for b in a + 1..n {
                for c in b + 1..n {
                    for d in c + 1..n {
                        let subset = [a, b, c, d];
                        let error = squared_error(&subset.map(|i| samples[i]));
                        if error < best.0 {
                            best = (error, subset);
                        }
                    }
                }
            }
        }
        Some(best.1.map(|i| samples[i]))
    }

    /// Root-mean-square error (rad) of a periodic curve against the cycle's samples of `joint`.
    pub fn rms_error(&self, joint: Joint, curve: &PeriodicPchip) -> f64 {
        let (sum, count) = self
            .samples(joint)
            .fold((0.0, 0usize), |(sum, count), (phase, angle)| {
                (sum + (curve.value(phase) - angle).powi(2), count + 1)
            });
        (sum / count.max(1) as f64).sqrt()
    }
}

#[cfg(test)]
mod tests {
    use super::*;

    #[test]
    fn parses_the_embedded_table_in_model_conventions() {
        let gait = NormativeGait::winter2009().unwrap();
        assert_eq!(gait.cycle_percent.len(), 51);
        assert_eq!(gait.samples(Joint::Hip).count(), 50);
        // 72 % row: knee flexion 59.79° → knee angle −1.0435 rad; 84 % hip 22.54° flexion.
        let row72 = gait.cycle_percent.iter().position(|&p| p == 72.0).unwrap();
        assert!((gait.angles[Joint::Knee.index()][row72] - -59.79f64.to_radians()).abs() < 1e-12);
        let row84 = gait.cycle_percent.iter().position(|&p| p == 84.0).unwrap();
        assert!((gait.angles[Joint::Hip.index()][row84] - 22.54f64.to_radians()).abs() < 1e-12);
        let row64 = gait.cycle_percent.iter().position(|&p| p == 64.0).unwrap();
        assert!((gait.angles[Joint::Ankle.index()][row64] - -25.08f64.to_radians()).abs() < 1e-12);
    }

    #[test]
    fn rejects_malformed_rows() {
        assert!(matches!(
            NormativeGait::parse_csv("1,2,3"),
            Err(NormativeError::Line { line: 1, .. })
        ));
        assert!(matches!(
            NormativeGait::parse_csv("0,1,x,3"),
            Err(NormativeError::Line { line: 1, .. })
        ));
        assert_eq!(
            NormativeGait::parse_csv("# nothing\n"),
            Err(NormativeError::Empty)
        );
    }

    #[test]
    fn clamps_into_the_joint_range() {
        let gait = NormativeGait::parse_csv("0,90,90,-90").unwrap();
        assert_eq!(gait.angles[0][0], 0.74);
        assert_eq!(gait.angles[1][0], -1.21);
        assert_eq!(gait.angles[2][0], -0.84);
    }
}
