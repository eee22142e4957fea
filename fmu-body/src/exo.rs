//! The exoskeleton's own mass (issue #22): a mass, centre of mass and inertia strapped to the
//! pelvis frame, each thigh, each shank and each foot (the same on both legs).
//!
//! [`crate::BodyModel::new`] merges each human segment with its exoskeleton part into one rigid
//! body ([`RigidBody::combine`]), so the dynamics see one rigid body per segment; an off-axis
//! centre of mass (`com_x ≠ 0` on thigh or shank) gives that body's first mass moment a
//! component across the segment, which [`crate::model::LegConstants`] carries. All zero (the
//! default) is the massless exoskeleton, and the model's constants and trajectories are then
//! bit for bit those from before these parameters existed.

use serde::{Deserialize, Serialize};

use crate::params::{ParamError, SegmentParams};

/// One exoskeleton part in the frame of the segment it moves with. A mass of 0 is no part.
#[derive(Debug, Clone, Copy, PartialEq, Default, Serialize, Deserialize)]
pub struct ExoSegment {
    /// Mass (kg, ≥ 0).
    pub mass: f64,
    /// Centre of mass, x of the segment's frame (m).
    pub com_x: f64,
    /// Centre of mass, y of the segment's frame (m).
    pub com_y: f64,
    /// Moment of inertia about its own centre of mass (kg·m², ≥ 0).
    pub inertia: f64,
}

/// The parts by their FMU names (`exo.<part>.*`), in [`ExoParams::part_mut`]'s order.
pub const PARTS: [&str; 4] = ["pelvis", "thigh", "shank", "foot"];

/// A part's fields by their FMU names (`exo.<part>.<field>`), in [`ExoSegment::field_mut`]'s order.
pub const FIELDS: [&str; 4] = ["mass", "com_x", "com_y", "inertia"];

impl ExoSegment {
    /// Field `i` of [`FIELDS`], `None` past the end.
    pub fn field_mut(&mut self, i: usize) -> Option<&mut f64> {
        match i {
            0 => Some(&mut self.mass),
            1 => Some(&mut self.com_x),
            2 => Some(&mut self.com_y),
            3 => Some(&mut self.inertia),
            _ => None,
        }
    }

    /// Whether the part has neither mass nor inertia (its centre of mass then means nothing).
    pub fn is_none(&self) -> bool {
        self.mass == 0.0 && self.inertia == 0.0
    }
}

/// The exoskeleton's parts. Frames: the pelvis frame at the hip centre, x forward, y up (it
/// translates with the pelvis and never rotates); thigh and shank as
/// [`crate::params::LimbParams`] (origin at the proximal joint, y pointing proximally along the
/// segment, x perpendicular: forward when the segment hangs straight); the foot as
/// [`crate::params::FootParams`] (origin at the ankle, x toward the toes, y up when flat).
#[derive(Debug, Clone, Copy, PartialEq, Default, Serialize, Deserialize)]
pub struct ExoParams {
    /// Hip frame and backpack (`exo.pelvis.*`): adds to the translational mass of the sliders.
    pub pelvis: ExoSegment,
    pub thigh: ExoSegment,
    pub shank: ExoSegment,
    pub foot: ExoSegment,
}

impl ExoParams {
    /// Part `i` of [`PARTS`], `None` past the end.
    pub fn part_mut(&mut self, i: usize) -> Option<&mut ExoSegment> {
        match i {
            0 => Some(&mut self.pelvis),
            1 => Some(&mut self.thigh),
            2 => Some(&mut self.shank),
            3 => Some(&mut self.foot),
            _ => None,
        }
    }

    /// The value `exo.<part>.<field>` by ([`PARTS`], [`FIELDS`]) index.
    pub fn value_mut(&mut self, part: usize, field: usize) -> Option<&mut f64> {
        self.part_mut(part)?.field_mut(field)
    }

    /// The whole exoskeleton's mass (kg): the pelvis part and both legs' parts.
    pub fn total_mass(&self) -> f64 {
        self.pelvis.mass + 2.0 * (self.thigh.mass + self.shank.mass + self.foot.mass)
    }

    /// Whether no leg part has mass or inertia: the leg constants then stay today's.
    pub fn legs_are_massless(&self) -> bool {
        self.thigh.is_none() && self.shank.is_none() && self.foot.is_none()
    }

    /// Checks every value against the human segments it is strapped to; the error names the
    /// FMU variable (`exo.thigh.com_x`, ...).
    pub fn validate(&self, s: &SegmentParams) -> Result<(), ParamError> {
        let (l1, l2) = (s.thigh.length, s.shank.length);
        let foot_length = (s.foot.toe_x - s.foot.heel_x).hypot(s.foot.toe_y - s.foot.heel_y);
        // How far each centre of mass may lie from its segment, and that segment as a line
        // from the frame's origin to `end`: a limb its length from its own axis, the foot its
        // heel-to-toe length from the ankle, the pelvis frame (no segment of its own) the
        // leg's length from the hip centre, the reach of anything strapped to hip and back.
        let parts: [(&str, &ExoSegment, f64, [f64; 2], &str); 4] = [
            ("pelvis", &self.pelvis, l1 + l2, [0.0, 0.0], "thigh.length + shank.length"),
            ("thigh", &self.thigh, l1, [0.0, -l1], "thigh.length"),
            ("shank", &self.shank, l2, [0.0, -l2], "shank.length"),
            ("foot", &self.foot, foot_length, [0.0, 0.0], "the heel-to-toe distance"),
        ];
        for (part, e, reach, end, limit) in parts {
            let error = |field: &str, value: f64, reason: String| ParamError {
                name: format!("exo.{part}.{field}"),
                value,
                reason: reason.into(),
            };
            for (field, value, lowest) in [
                ("mass", e.mass, Some(0.0)),
                ("inertia", e.inertia, Some(0.0)),
                ("com_x", e.com_x, None),
                ("com_y", e.com_y, None),
            ] {
                let low = lowest.is_some_and(|low| value < low);
                if !value.is_finite() || low {
                    let reason = if lowest.is_some() { "must be finite and >= 0 (0: none)" } else { "must be finite" };
                    return Err(error(field, value, reason.to_string()));
                }
            }
            let (dx, dy) = distance_to_segment([e.com_x, e.com_y], end);
            if dx.hypot(dy) > reach {
                let (field, value) = if dx.abs() >= dy.abs() { ("com_x", e.com_x) } else { ("com_y", e.com_y) };
                let away = dx.hypot(dy);
                return Err(error(
                    field,
                    value,
                    format!("puts the centre of mass {away} m from the {part}, more than {reach} m ({limit})"),
                ));
            }
        }
        Ok(())
    }
}

/// Offset (x, y) of `p` from the nearest point of the line segment from the origin to `end`.
fn distance_to_segment(p: [f64; 2], end: [f64; 2]) -> (f64, f64) {
    let length2 = end[0] * end[0] + end[1] * end[1];
    let t = if length2 > 0.0 { ((p[0] * end[0] + p[1] * end[1]) / length2).clamp(0.0, 1.0) } else { 0.0 };
    (p[0] - t * end[0], p[1] - t * end[1])
}

/// A planar rigid body in a segment's frame.
#[derive(Debug, Clone, Copy, PartialEq)]
pub struct RigidBody {
    /// Mass (kg).
    pub mass: f64,
    /// Centre of mass (m).
    pub com: [f64; 2],
    /// Moment of inertia about the centre of mass (kg·m²).
    pub inertia: f64,
}

impl RigidBody {
    /// `self` and `part` fixed together: total mass `m = m_a + m_b`, centre of mass
    /// `c = (m_a c_a + m_b c_b)/m` and inertia about it by the parallel-axis theorem,
    /// `I = I_a + m_a|c_a − c|² + I_b + m_b|c_b − c|²`. A part with neither mass nor inertia
    /// returns `self` unchanged, bit for bit.
    pub fn combine(self, part: &ExoSegment) -> RigidBody {
        if part.is_none() {
            return self;
        }
        let mass = self.mass + part.mass;
        let com = [
            (self.mass * self.com[0] + part.mass * part.com_x) / mass,
            (self.mass * self.com[1] + part.mass * part.com_y) / mass,
        ];
        let squared = |c: [f64; 2]| (c[0] - com[0]).powi(2) + (c[1] - com[1]).powi(2);
        let inertia = self.inertia
            + self.mass * squared(self.com)
            + part.inertia
            + part.mass * squared([part.com_x, part.com_y]);
        RigidBody { mass, com, inertia }
    }
}

#[cfg(test)]
mod tests {
    use super::*;

    /// Combining keeps the inertia about any fixed point the sum of the parts' inertias about
    /// it (here the origin), and the first moment the sum of the parts' first moments.
    #[test]
    fn combined_body_has_the_parts_moments() {
        let a = RigidBody { mass: 7.5, com: [0.0, -0.191], inertia: 0.1522 };
        let part = ExoSegment { mass: 2.0, com_x: 0.05, com_y: -0.25, inertia: 0.03 };
        let c = a.combine(&part);
        assert_eq!(c.mass, 9.5);
        for axis in 0..2 {
            let part_com = [part.com_x, part.com_y][axis];
            assert!((c.mass * c.com[axis] - (a.mass * a.com[axis] + part.mass * part_com)).abs() < 1e-15);
        }
        let about_origin = |m: f64, com: [f64; 2], i: f64| i + m * (com[0] * com[0] + com[1] * com[1]);
        let expected = about_origin(a.mass, a.com, a.inertia) + about_origin(part.mass, [part.com_x, part.com_y], part.inertia);
        assert!((about_origin(c.mass, c.com, c.inertia) - expected).abs() < 1e-14, "{c:?}");
        assert_eq!(a.combine(&ExoSegment::default()), a, "no part: unchanged");
    }

    #[test]
    fn bad_exoskeleton_values_are_named() {
        let s = SegmentParams::default();
        let message = |exo: ExoParams| exo.validate(&s).unwrap_err().to_string();
        let with = |f: fn(&mut ExoParams)| {
            let mut e = ExoParams::default();
            f(&mut e);
            e
        };
        assert!(ExoParams::default().validate(&s).is_ok());
        assert!(message(with(|e| e.thigh.mass = -1.0)).starts_with("exo.thigh.mass = -1"));
        assert!(message(with(|e| e.foot.inertia = -0.1)).starts_with("exo.foot.inertia = -0.1"));
        assert!(message(with(|e| e.shank.com_y = f64::NAN)).starts_with("exo.shank.com_y = NaN"));
        assert!(message(with(|e| e.pelvis.mass = f64::INFINITY)).starts_with("exo.pelvis.mass = inf"));
        // A centre of mass along the thigh is inside up to its length past either end.
        let inside = with(|e| {
            e.thigh.com_y = -0.8;
            e.shank.com_x = 0.4;
            e.foot.com_x = 0.2;
        });
        assert!(inside.validate(&s).is_ok());
        let far = message(with(|e| e.thigh.com_x = 0.5));
        assert!(far.starts_with("exo.thigh.com_x = 0.5: puts the centre of mass 0.5 m from the thigh"), "{far}");
        assert!(far.contains("thigh.length"), "{far}");
        let below = message(with(|e| e.shank.com_y = -0.9));
        assert!(below.starts_with("exo.shank.com_y = -0.9"), "{below}");
        assert!(message(with(|e| e.foot.com_y = -0.3)).starts_with("exo.foot.com_y = -0.3"));
        assert!(message(with(|e| e.pelvis.com_y = 0.9)).starts_with("exo.pelvis.com_y = 0.9"));
    }
}
