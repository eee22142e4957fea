//! Subjects of other sizes (issue #22): every segment value from the subject's height and mass
//! by Winter's anthropometric proportions, and the passive joint moments of Table 1 scaled by
//! dynamic similarity.
//!
//! Winter's table (Biomechanics and Motor Control of Human Movement, 4th ed. 2009, table 4.1;
//! Dempster's cadaver data with Drillis & Contini's segment lengths) gives every segment length
//! as a fraction of the height H, every mass as a fraction of the body mass M, every centre of
//! mass and radius of gyration as a fraction of the segment's length. The defaults
//! ([`crate::params::SegmentParams::default`]) are that table at 75 kg and 1.80 m (thigh 0.245 H,
//! 0.100 M, ...), so a subject's values are the default ones times `h / 1.80 m` (lengths,
//! centres of mass, foot contact points), `m / 75 kg` (masses) and `(m / 75 kg)·(h / 1.80 m)²`
//! (inertias: mass × (radius of gyration ∝ length)²). At 1.80 m and 75 kg both ratios are
//! exactly 1, so the default subject's values are today's bit for bit.
//!
//! Passive moments: no source of Table 1 (Riener & Edrich 1999 and the report) gives how they
//! change with body size, so they follow the rule that makes a subject of another size a
//! dynamically similar copy of the default one (Hof 1996, "Scaling gait data to body size",
//! Gait & Posture 4:222): moments ∝ m·g·L, so `Mmin`, `Mmax` × `(m/75)·(h/1.80)`; the damping
//! b (moment × time, time ∝ √(L/g)) × `(m/75)·(h/1.80)^1.5`; the angles θmin, θmax and the
//! exponents Pmin, Pmax (1/rad) are dimensionless and stay. The stops (a numerical penalty at
//! Table 1's angles) and the back servo stay as set.

use std::borrow::Cow;

use serde::{Deserialize, Serialize};

use crate::params::{PassiveJointParams, PassiveParams, ParamError, SegmentParams};

/// Height (m) of the subject the default segment values describe.
pub const REFERENCE_HEIGHT: f64 = 1.80;
/// Mass (kg) of the subject the default segment values describe.
pub const REFERENCE_MASS: f64 = 75.0;

/// Heights (m) the proportions are used for: adults. Winter's fractions are adult averages
/// (children's proportions differ: a larger head and trunk, shorter legs); 1.40-2.10 m spans
/// adult statures from about the 0.1st percentile of women to beyond the 99.9th of men.
pub const HEIGHT_RANGE: (f64, f64) = (1.40, 2.10);
/// Masses (kg) the proportions are used for: adults from underweight to obese (Dempster's
/// mass fractions come from lean men; far outside this they are extrapolation).
pub const MASS_RANGE: (f64, f64) = (35.0, 150.0);

/// A subject's height and mass (the FMU's `subject.height`, `subject.mass`).
#[derive(Debug, Clone, Copy, PartialEq, Serialize, Deserialize)]
pub struct Subject {
    /// m.
    pub height: f64,
    /// kg.
    pub mass: f64,
}

impl Default for Subject {
    /// The subject of the default segment values: 1.80 m, 75 kg.
    fn default() -> Self {
        Subject {
            height: REFERENCE_HEIGHT,
            mass: REFERENCE_MASS,
        }
    }
}

/// The FMU names of the values derived from the subject, in [`Subject::derived_field`] order:
/// the 19 segment values, then the scaled passive constants (Mmin, Mmax, b of each joint).
pub const DERIVED_NAMES: [&str; 28] = [
    "trunk.mass",
    "trunk.inertia",
    "trunk.com_y",
    "thigh.mass",
    "thigh.length",
    "thigh.inertia",
    "thigh.com",
    "shank.mass",
    "shank.length",
    "shank.inertia",
    "shank.com",
    "foot.mass",
    "foot.inertia",
    "foot.com_x",
    "foot.com_y",
    "foot.heel_x",
    "foot.heel_y",
    "foot.toe_x",
    "foot.toe_y",
    "passive.hip.m_min",
    "passive.hip.m_max",
    "passive.hip.damping",
    "passive.knee.m_min",
    "passive.knee.m_max",
    "passive.knee.damping",
    "passive.ankle.m_min",
    "passive.ankle.m_max",
    "passive.ankle.damping",
];

/// How a derived value scales: the power of the length ratio and whether it is a mass.
#[derive(Debug, Clone, Copy, PartialEq)]
enum Scaling {
    /// × h/1.80.
    Length,
    /// × m/75.
    Mass,
    /// × (m/75)·(h/1.80)².
    Inertia,
    /// × (m/75)·(h/1.80) (a moment, m·g·L).
    Moment,
    /// × (m/75)·(h/1.80)^1.5 (a moment × time, time ∝ √L).
    Damping,
}

/// The scaling of each of [`DERIVED_NAMES`].
const SCALING: [Scaling; 28] = {
    use Scaling::*;
    [
        Mass, Inertia, Length, // trunk
        Mass, Length, Inertia, Length, // thigh
        Mass, Length, Inertia, Length, // shank
        Mass, Inertia, Length, Length, Length, Length, Length, Length, // foot
        Moment, Moment, Damping, Moment, Moment, Damping, Moment, Moment, Damping, // passive
    ]
};

/// The segments and passive moments a subject sets: [`Subject::derived`]'s values.
#[derive(Debug, Clone, Copy, PartialEq, Serialize, Deserialize)]
pub struct Derived {
    pub segments: SegmentParams,
    pub passive: PassiveParams,
}

impl Derived {
    /// Value `i` of [`DERIVED_NAMES`], `None` past the end.
    pub fn field(&mut self, i: usize) -> Option<&mut f64> {
        Subject::derived_field(&mut self.segments, &mut self.passive, i)
    }
}

impl Subject {
    /// A subject, checked against [`HEIGHT_RANGE`] and [`MASS_RANGE`].
    pub fn new(height: f64, mass: f64) -> Result<Subject, ParamError> {
        let subject = Subject { height, mass };
        subject.validate()?;
        Ok(subject)
    }

    /// Refuses a height or mass outside the range the proportions are used for (or not a
    /// number), naming the value.
    pub fn validate(&self) -> Result<(), ParamError> {
        for (name, value, (lo, hi), unit) in [
            ("subject.height", self.height, HEIGHT_RANGE, "m"),
            ("subject.mass", self.mass, MASS_RANGE, "kg"),
        ] {
            // `contains` is false for NaN too.
            if !(lo..=hi).contains(&value) {
                return Err(ParamError {
                    name: name.to_owned(),
                    value,
                    reason: Cow::Owned(format!(
                        "must be in [{lo}, {hi}] {unit}, the adult range Winter's proportions are used for"
                    )),
                });
            }
        }
        Ok(())
    }

    /// Lengths of this subject over the default subject's: `h / 1.80 m` (1 exactly at 1.80).
    pub fn length_ratio(&self) -> f64 {
        self.height / REFERENCE_HEIGHT
    }

    /// Masses of this subject over the default subject's: `m / 75 kg`.
    pub fn mass_ratio(&self) -> f64 {
        self.mass / REFERENCE_MASS
    }

    /// How much slower a pendulum of this subject swings than the default subject's:
    /// `√(h / 1.80 m)` (a compound pendulum's period ∝ √(I / (m·g·d)) ∝ √L).
    pub fn time_ratio(&self) -> f64 {
        self.length_ratio().sqrt()
    }

    fn factor(&self, scaling: Scaling) -> f64 {
        let (l, m) = (self.length_ratio(), self.mass_ratio());
        match scaling {
            Scaling::Length => l,
            Scaling::Mass => m,
            Scaling::Inertia => m * l * l,
            Scaling::Moment => m * l,
            Scaling::Damping => m * l * l.sqrt(),
        }
    }

    /// Every segment value and the scaled passive constants of this subject: the defaults
    /// times the subject's ratios (the rest of the passive constants are the defaults).
    pub fn derived(&self) -> Derived {
        let mut derived = Derived {
            segments: SegmentParams::default(),
            passive: PassiveParams::default(),
        };
        for (i, &scaling) in SCALING.iter().enumerate() {
            let factor = self.factor(scaling);
            if let Some(v) = derived.field(i) {
                *v *= factor;
            }
        }
        derived
    }

    /// The segment values of this subject.
    pub fn segments(&self) -> SegmentParams {
        self.derived().segments
    }

    /// Table 1 scaled to this subject (the `enabled` flag is the default's).
    pub fn passive(&self) -> PassiveParams {
        self.derived().passive
    }

    /// Derived value `i` of [`DERIVED_NAMES`] inside `segments` and `passive`.
    pub fn derived_field<'a>(
        segments: &'a mut SegmentParams,
        passive: &'a mut PassiveParams,
        i: usize,
    ) -> Option<&'a mut f64> {
        let (t, th, sh, f) = (&mut segments.trunk, &mut segments.thigh, &mut segments.shank, &mut segments.foot);
        fn joint(p: &mut PassiveJointParams, k: usize) -> &mut f64 {
            match k {
                0 => &mut p.m_min,
                1 => &mut p.m_max,
                _ => &mut p.damping,
            }
        }
        Some(match i {
            0 => &mut t.mass,
            1 => &mut t.inertia,
            2 => &mut t.com_y,
            3 => &mut th.mass,
            4 => &mut th.length,
            5 => &mut th.inertia,
            6 => &mut th.com,
            7 => &mut sh.mass,
            8 => &mut sh.length,
            9 => &mut sh.inertia,
            10 => &mut sh.com,
            11 => &mut f.mass,
            12 => &mut f.inertia,
            13 => &mut f.com_x,
            14 => &mut f.com_y,
            15 => &mut f.heel_x,
            16 => &mut f.heel_y,
            17 => &mut f.toe_x,
            18 => &mut f.toe_y,
            19..=21 => joint(&mut passive.hip, i - 19),
            22..=24 => joint(&mut passive.knee, i - 22),
            25..=27 => joint(&mut passive.ankle, i - 25),
            _ => return None,
        })
    }
}

/// Which of [`DERIVED_NAMES`] a user gave explicitly (bit `i`): those keep their value when
/// the subject changes, every other one is the subject's derived value. A set, not a sequence,
/// so the order in which the subject and the explicit values were given does not matter.
#[derive(Debug, Clone, Copy, Default, PartialEq, Eq, Serialize, Deserialize)]
pub struct Explicit(pub u32);

impl Explicit {
    /// Notes that value `i` was given.
    pub fn mark(&mut self, i: usize) {
        if i < DERIVED_NAMES.len() {
            self.0 |= 1 << i;
        }
    }

    pub fn contains(&self, i: usize) -> bool {
        i < DERIVED_NAMES.len() && self.0 & (1 << i) != 0
    }

    /// Writes `subject`'s derived values into `segments` and `passive`, except the explicit ones.
    pub fn apply(&self, subject: &Subject, segments: &mut SegmentParams, passive: &mut PassiveParams) {
        let mut derived = subject.derived();
        for i in 0..DERIVED_NAMES.len() {
            if self.contains(i) {
                continue;
            }
            if let (Some(to), Some(from)) = (Subject::derived_field(segments, passive, i), derived.field(i)) {
                *to = *from;
            }
        }
    }
}

#[cfg(test)]
mod tests {
    use super::*;

    /// The default subject's derived values are the defaults, bit for bit.
    #[test]
    fn the_default_subject_is_the_default_body() {
        let derived = Subject::default().derived();
        assert_eq!(derived.segments, SegmentParams::default());
        assert_eq!(derived.passive, PassiveParams::default());
        let explicit = Subject::new(1.80, 75.0).unwrap().derived();
        assert_eq!(explicit, derived);
    }

    /// The proportions are Winter's fractions: thigh 0.245 H and 0.100 M, shank 0.246 H and
    /// 0.0465 M, foot 0.0145 M, head-arms-trunk 0.678 M (to the table's digits).
    #[test]
    fn the_defaults_are_winters_fractions() {
        let s = SegmentParams::default();
        let close = |a: f64, b: f64| (a - b).abs() < 5e-4 * b;
        assert!(close(s.thigh.length / REFERENCE_HEIGHT, 0.245));
        assert!(close(s.shank.length / REFERENCE_HEIGHT, 0.246));
        assert!(close(s.thigh.mass / REFERENCE_MASS, 0.100));
        assert!(close(s.shank.mass / REFERENCE_MASS, 0.0465));
        assert!(close(s.foot.mass / REFERENCE_MASS, 0.0145));
        assert!(close(s.trunk.mass / REFERENCE_MASS, 0.678));
        // Thigh radius of gyration about its centre of mass: 0.323 of its length.
        assert!(close((s.thigh.inertia / s.thigh.mass).sqrt() / s.thigh.length, 0.323));
    }

    #[test]
    fn a_subject_scales_lengths_masses_and_inertias() {
        let (d, s) = (SegmentParams::default(), Subject::new(2.0, 100.0).unwrap().segments());
        let (l, m) = (2.0 / 1.8, 100.0 / 75.0);
        let close = |a: f64, b: f64| (a - b).abs() <= 1e-12 * b.abs();
        assert!(close(s.thigh.length, d.thigh.length * l));
        assert!(close(s.foot.toe_x, d.foot.toe_x * l));
        assert!(close(s.shank.mass, d.shank.mass * m));
        assert!(close(s.trunk.inertia, d.trunk.inertia * m * l * l));
        let p = Subject::new(2.0, 100.0).unwrap().passive();
        let q = PassiveParams::default();
        assert!(close(p.knee.m_max, q.knee.m_max * m * l));
        assert!(close(p.knee.damping, q.knee.damping * m * l.powf(1.5)));
        assert_eq!((p.knee.theta_min, p.knee.p_min), (q.knee.theta_min, q.knee.p_min));
    }

    #[test]
    fn heights_and_masses_outside_the_range_are_refused_by_name() {
        for (h, m, name) in [
            (1.39, 75.0, "subject.height"),
            (2.11, 75.0, "subject.height"),
            (f64::NAN, 75.0, "subject.height"),
            (1.8, 34.9, "subject.mass"),
            (1.8, 150.5, "subject.mass"),
            (1.8, f64::INFINITY, "subject.mass"),
        ] {
            let e = Subject::new(h, m).unwrap_err();
            assert_eq!(e.name, name);
            let text = e.to_string();
            assert!(text.starts_with(name) && text.contains("must be in ["), "{text}");
        }
        assert!(Subject::new(1.40, 35.0).is_ok() && Subject::new(2.10, 150.0).is_ok());
    }

    /// Explicit values stay, the others follow the subject, whatever the order.
    #[test]
    fn explicit_values_override_the_derived_ones() {
        let subject = Subject::new(2.0, 90.0).unwrap();
        let (mut segments, mut passive) = (SegmentParams::default(), PassiveParams::default());
        segments.thigh.length = 0.5;
        let mut explicit = Explicit::default();
        explicit.mark(4);
        explicit.apply(&subject, &mut segments, &mut passive);
        assert_eq!(segments.thigh.length, 0.5);
        assert_eq!(segments.shank.length, subject.segments().shank.length);
        assert_eq!(passive, subject.passive());
    }
}
