//! Parameters of the body model: everything a user may set before a run.
//!
//! The defaults are Winter's segment values for a 75 kg, 1.80 m subject (the same as van den
//! Bogert's gait2d; `data/anthropometry_75kg_180cm.csv`, a copy of the project's `shared/data`
//! file, which a test checks them against), the report's passive joint constants (Table 1) and
//! a ground contact calibrated to the report's `bounce = 0.1`, `μ = 2`.
//! [`BodyParams::validate`] rejects values that would make the model meaningless (a negative
//! mass, a restitution outside (0, 1], ...) and names the offending parameter the way the FMU
//! does, so that the FMI layer can pass the name straight through.

use std::borrow::Cow;

use serde::{Deserialize, Serialize};

pub use crate::exo::ExoParams;

/// A parameter that cannot be used, named by its FMU variable name (e.g. `thigh.mass`).
#[derive(Debug, Clone, PartialEq, thiserror::Error)]
#[error("{name} = {value}: {reason}")]
pub struct ParamError {
    /// FMU variable name of the parameter.
    pub name: String,
    /// The rejected value.
    pub value: f64,
    /// Why it was rejected (owned where it names a limit that depends on other parameters).
    pub reason: Cow<'static, str>,
}

/// Head-arms-trunk segment, pivoting about the hip centre through the back joint.
#[derive(Debug, Clone, Copy, PartialEq, Serialize, Deserialize)]
pub struct TrunkParams {
    /// Mass (kg).
    pub mass: f64,
    /// Moment of inertia about the centre of mass (kg·m²).
    pub inertia: f64,
    /// Centre of mass above the hip centre along the trunk (m).
    pub com_y: f64,
}

/// A long leg segment (thigh or shank): its frame has y pointing proximally along the segment.
#[derive(Debug, Clone, Copy, PartialEq, Serialize, Deserialize)]
pub struct LimbParams {
    /// Mass (kg).
    pub mass: f64,
    /// Proximal-to-distal joint distance (m).
    pub length: f64,
    /// Moment of inertia about the centre of mass (kg·m²).
    pub inertia: f64,
    /// Distance of the centre of mass from the proximal joint, along the segment (m, positive;
    /// the CSV's `com_y` is its negative because the segment's y points up).
    pub com: f64,
}

/// The foot, in a frame at the ankle with x forward (toes) and y up when the foot is flat.
#[derive(Debug, Clone, Copy, PartialEq, Serialize, Deserialize)]
pub struct FootParams {
    /// Mass (kg).
    pub mass: f64,
    /// Moment of inertia about the centre of mass (kg·m²).
    pub inertia: f64,
    /// Centre of mass, forward of the ankle (m).
    pub com_x: f64,
    /// Centre of mass, above the ankle (m, negative: below).
    pub com_y: f64,
    /// Heel contact point, forward of the ankle (m).
    pub heel_x: f64,
    /// Heel contact point, above the ankle (m).
    pub heel_y: f64,
    /// Toe contact point, forward of the ankle (m).
    pub toe_x: f64,
    /// Toe contact point, above the ankle (m).
    pub toe_y: f64,
}

/// Segment values of the whole body; the two legs are identical.
#[derive(Debug, Clone, Copy, PartialEq, Serialize, Deserialize)]
pub struct SegmentParams {
    pub trunk: TrunkParams,
    pub thigh: LimbParams,
    pub shank: LimbParams,
    pub foot: FootParams,
}

impl Default for SegmentParams {
    /// Winter / gait2d values for 75 kg, 1.80 m (`anthropometry_75kg_180cm.csv`).
    fn default() -> Self {
        SegmentParams {
            trunk: TrunkParams {
                mass: 50.85,
                inertia: 3.1777,
                com_y: 0.3155,
            },
            thigh: LimbParams {
                mass: 7.5,
                length: 0.4410,
                inertia: 0.1522,
                com: 0.1910,
            },
            shank: LimbParams {
                mass: 3.4875,
                length: 0.4428,
                inertia: 0.0624,
                com: 0.1917,
            },
            foot: FootParams {
                mass: 1.0875,
                inertia: 0.0184,
                com_x: 0.0768,
                com_y: -0.0351,
                heel_x: -0.06,
                heel_y: -0.07,
                toe_x: 0.15,
                toe_y: -0.07,
            },
        }
    }
}

/// Passive joint moment constants of one joint (report Eq. 1-2, Table 1).
///
/// The report's `T(θ, θ̇) = −Mmin·exp(−Pmin·(θ − θmin)) + Mmax·exp(−Pmax·(θmax − θ)) + b·θ̇`
/// is a *resisting* moment; the torque applied to the joint is `−T` (SPEC 2.2).
#[derive(Debug, Clone, Copy, PartialEq, Serialize, Deserialize)]
pub struct PassiveJointParams {
    /// Mmin (N·m).
    pub m_min: f64,
    /// Mmax (N·m).
    pub m_max: f64,
    /// Pmin (1/rad).
    pub p_min: f64,
    /// Pmax (1/rad).
    pub p_max: f64,
    /// b (N·m·s/rad).
    pub damping: f64,
    /// θmin (rad).
    pub theta_min: f64,
    /// θmax (rad).
    pub theta_max: f64,
}

/// Passive moments of the three leg joints (the same on both legs).
#[derive(Debug, Clone, Copy, PartialEq, Serialize, Deserialize)]
pub struct PassiveParams {
    pub enabled: bool,
    pub hip: PassiveJointParams,
    pub knee: PassiveJointParams,
    pub ankle: PassiveJointParams,
}

impl PassiveParams {
    /// Constants of joint kind `j` (0 hip, 1 knee, 2 ankle).
    pub fn joint(&self, j: usize) -> &PassiveJointParams {
        match j {
            0 => &self.hip,
            1 => &self.knee,
            _ => &self.ankle,
        }
    }
}

impl Default for PassiveParams {
    /// Table 1 of the report.
    fn default() -> Self {
        PassiveParams {
            enabled: true,
            hip: PassiveJointParams {
                m_min: 2.60,
                m_max: 8.70,
                p_min: 5.80,
                p_max: 1.30,
                damping: 1.09,
                theta_min: -0.38,
                theta_max: 0.74,
            },
            knee: PassiveJointParams {
                m_min: 3.10,
                m_max: 10.50,
                p_min: 5.90,
                p_max: 11.80,
                damping: 3.17,
                theta_min: -1.21,
                theta_max: 0.10,
            },
            ankle: PassiveJointParams {
                m_min: 3.70,
                m_max: 9.30,
                p_min: 13.10,
                p_max: 15.40,
                damping: 0.46,
                theta_min: -0.84,
                theta_max: 0.39,
            },
        }
    }
}

/// Physical joint stops (SPEC 2.3): a one-sided Hunt-Crossley spring-damper beyond
/// `θmin − margin` and `θmax + margin` of Table 1, `τ = −max(0, k·e·(1 + c·ė))` for an
/// excursion `e` past the limit. The damping scales with the excursion, so the torque is
/// continuous when the joint reaches the limit at speed.
#[derive(Debug, Clone, Copy, PartialEq, Serialize, Deserialize)]
pub struct StopParams {
    pub enabled: bool,
    /// k (N·m/rad).
    pub stiffness: f64,
    /// c (s/rad): relative damping per unit excursion speed.
    pub damping: f64,
    /// Distance of the stops beyond Table 1's θmin/θmax (rad); SPEC 2.3 says 0.1.
    pub margin: f64,
}

impl Default for StopParams {
    fn default() -> Self {
        StopParams {
            enabled: false,
            stiffness: 2000.0,
            damping: 1.0,
            margin: 0.1,
        }
    }
}

/// The back joint: a stiff PD position servo toward 0 whose torque is saturated, which makes
/// the trunk "a little flexible" as in the report.
#[derive(Debug, Clone, Copy, PartialEq, Serialize, Deserialize)]
pub struct BackParams {
    /// N·m/rad.
    pub stiffness: f64,
    /// N·m·s/rad.
    pub damping: f64,
    /// Torque limit (N·m).
    pub max_torque: f64,
}

impl Default for BackParams {
    fn default() -> Self {
        BackParams {
            stiffness: 2000.0,
            damping: 200.0,
            max_torque: 250.0,
        }
    }
}

/// Ground contact at the heel and toe of each foot (SPEC 2.4).
///
/// Normal: `F_n = max(0, k·δ³·(1 + c·δ̇))` (gait2d's Hunt-Crossley form), `δ` the depth below
/// the ground, `δ̇ > 0` while sinking. The damping `c` is derived from the restitution `e` at
/// the impact speed `reference_velocity` with the exact relation for this model, see
/// [`crate::contact::hunt_crossley_damping`].
///
/// Tangential: an elasto-plastic bristle (stick-slip anchor): each point is tied to an anchor on
/// the ground by a spring-damper `F_t = −k_t·(x − a) − b_t·ẋ`, limited to `|F_t| ≤ μ·F_n`. When
/// the spring alone would exceed the limit the anchor slides with the point (Coulomb sliding);
/// below it the anchor stays put, so a loaded foot stands still with no creep.
#[derive(Debug, Clone, Copy, PartialEq, Serialize, Deserialize)]
pub struct ContactParams {
    /// k (N/m³).
    pub stiffness: f64,
    /// Coefficient of restitution e ∈ (0, 1] at `reference_velocity` (the report's `bounce`).
    pub restitution: f64,
    /// Impact speed at which a point mass rebounds with exactly `restitution` (m/s).
    pub reference_velocity: f64,
    /// Coulomb coefficient μ.
    pub friction: f64,
    /// Bristle stiffness k_t (N/m).
    pub tangential_stiffness: f64,
    /// Bristle damping b_t (N·s/m).
    pub tangential_damping: f64,
}

impl Default for ContactParams {
    fn default() -> Self {
        ContactParams {
            stiffness: 5e7,
            restitution: 0.1,
            reference_velocity: 2.0,
            friction: 2.0,
            tangential_stiffness: 2e4,
            tangential_damping: 200.0,
        }
    }
}

/// Ground geometry beyond the flat ground at [`BodyParams::ground_height`] `H` (issue #21):
/// the surface height is
///
/// `h(x) = H + tan(slope)·max(0, x − slope_x) + step_height·[x > step_x]`,
///
/// a slope (uphill positive) from `slope_x` on and a step (up, or down when negative) at
/// `step_x`, whose riser is a vertical face: the ground is the solid below `h`, and a contact
/// point inside it is pushed out along the shortest way (see [`crate::contact::Ground`]).
/// Points with x in `[patch_x0, patch_x1)` use `patch_friction` instead of
/// [`ContactParams::friction`]. The defaults (slope 0, step 0, empty patch) are the flat ground,
/// which keeps the flat ground's code and its trajectories bit for bit.
#[derive(Debug, Clone, Copy, PartialEq, Serialize, Deserialize)]
pub struct GroundParams {
    /// Slope angle (rad, uphill positive), |slope| ≤ [`MAX_SLOPE`].
    pub slope: f64,
    /// Where the slope starts (m).
    pub slope_x: f64,
    /// Where the step is (m).
    pub step_x: f64,
    /// Height of the surface beyond `step_x` over the surface before it (m, negative: a step
    /// down), at most the thigh length either way (see [`BodyParams::max_step_height`]).
    pub step_height: f64,
    /// Start of the patch of other friction (m).
    pub patch_x0: f64,
    /// End of the patch (m, excluded), ≥ `patch_x0`; equal: no patch.
    pub patch_x1: f64,
    /// Coulomb coefficient μ on the patch.
    pub patch_friction: f64,
}

/// The steepest allowed ground slope (rad, either way): 0.35 rad is 20°, steeper than any
/// ramp a walking aid is used on (building codes allow about 5°).
pub const MAX_SLOPE: f64 = 0.35;

impl Default for GroundParams {
    fn default() -> Self {
        GroundParams {
            slope: 0.0,
            slope_x: 0.0,
            step_x: 0.0,
            step_height: 0.0,
            patch_x0: 0.0,
            patch_x1: 0.0,
            patch_friction: ContactParams::default().friction,
        }
    }
}

impl GroundParams {
    /// Whether this is the flat ground of [`BodyParams::ground_height`] alone: no slope, no
    /// step, no patch (the contact then runs the flat ground's code).
    pub fn is_flat(&self) -> bool {
        self.slope == 0.0 && self.step_height == 0.0 && self.patch_x1 <= self.patch_x0
    }
}

/// Fixed-step integration method.
#[derive(Debug, Clone, Copy, PartialEq, Eq, Serialize, Deserialize)]
pub enum Method {
    /// Semi-implicit (symplectic) Euler: first order, one evaluation per step.
    SemiImplicitEuler,
    /// Heun's method (explicit trapezoidal RK2): second order, two evaluations.
    Heun,
    /// Classical Runge-Kutta: fourth order, four evaluations.
    Rk4,
}

impl Method {
    /// The FMU's `solver.method` code.
    pub fn code(self) -> i32 {
        match self {
            Method::SemiImplicitEuler => 0,
            Method::Heun => 1,
            Method::Rk4 => 2,
        }
    }

    /// From the FMU's `solver.method` code.
    pub fn from_code(code: i32) -> Option<Method> {
        match code {
            0 => Some(Method::SemiImplicitEuler),
            1 => Some(Method::Heun),
            2 => Some(Method::Rk4),
            _ => None,
        }
    }
}

/// Integration settings.
#[derive(Debug, Clone, Copy, PartialEq, Serialize, Deserialize)]
pub struct SolverParams {
    pub method: Method,
    /// Largest internal step (s); a communication step is cut into steps of this size and a
    /// last, shorter one if needed.
    pub step: f64,
}

/// The allowed internal step (s). Below 0.1 µs a 1 ms communication step would take more
/// than 10,000 internal steps, and a mistyped value (1e-12 for 1e-3) tens of minutes: not a
/// simulation anyone means, so it is refused instead of running as good as forever.
pub const SOLVER_STEP_RANGE: (f64, f64) = (1e-7, 1.0);

impl Default for SolverParams {
    fn default() -> Self {
        SolverParams {
            method: Method::Heun,
            step: 1e-3,
        }
    }
}

/// Every parameter of the model.
#[derive(Debug, Clone, Copy, PartialEq, Serialize, Deserialize)]
pub struct BodyParams {
    pub segments: SegmentParams,
    pub passive: PassiveParams,
    pub stops: StopParams,
    pub back: BackParams,
    pub contact: ContactParams,
    pub solver: SolverParams,
    /// Pelvis held at its initial position (the x and y sliders are locked).
    pub trunk_fixed: bool,
    /// Height of the flat ground (m); with [`BodyParams::ground`], of the ground left of its
    /// slope and step.
    pub ground_height: f64,
    /// Slope, step and friction patch of the ground; the default is flat.
    #[serde(default)]
    pub ground: GroundParams,
    /// Gravitational acceleration, pointing down −y (m/s²).
    pub gravity: f64,
    /// The exoskeleton's own mass per segment; the default is massless.
    #[serde(default)]
    pub exo: ExoParams,
}

impl Default for BodyParams {
    fn default() -> Self {
        BodyParams {
            segments: SegmentParams::default(),
            passive: PassiveParams::default(),
            stops: StopParams::default(),
            back: BackParams::default(),
            contact: ContactParams::default(),
            solver: SolverParams::default(),
            trunk_fixed: true,
            ground_height: 0.0,
            ground: GroundParams::default(),
            gravity: 9.81,
            exo: ExoParams::default(),
        }
    }
}

fn check(name: &str, value: f64, ok: bool, reason: impl Into<Cow<'static, str>>) -> Result<(), ParamError> {
    if ok && value.is_finite() {
        Ok(())
    } else {
        Err(ParamError {
            name: name.to_string(),
            value,
            reason: reason.into(),
        })
    }
}

fn positive(name: &str, value: f64) -> Result<(), ParamError> {
    check(name, value, value > 0.0, "must be finite and > 0")
}

fn non_negative(name: &str, value: f64) -> Result<(), ParamError> {
    check(name, value, value >= 0.0, "must be finite and >= 0")
}

fn finite(name: &str, value: f64) -> Result<(), ParamError> {
    check(name, value, true, "must be finite")
}

impl BodyParams {
    /// The highest step up or down the ground may have (m): the thigh length, which is how
    /// far the foot rises when the hip flexes to 90° with the shank vertical (0.441 m for the
    /// default body, more than a stair's 0.15-0.20 m).
    pub fn max_step_height(&self) -> f64 {
        self.segments.thigh.length
    }

    /// Checks every value; the error names the FMU variable.
    pub fn validate(&self) -> Result<(), ParamError> {
        let s = &self.segments;
        positive("trunk.mass", s.trunk.mass)?;
        positive("trunk.inertia", s.trunk.inertia)?;
        finite("trunk.com_y", s.trunk.com_y)?;
        for (seg, limb) in [("thigh", &s.thigh), ("shank", &s.shank)] {
            positive(&format!("{seg}.mass"), limb.mass)?;
            positive(&format!("{seg}.length"), limb.length)?;
            positive(&format!("{seg}.inertia"), limb.inertia)?;
            finite(&format!("{seg}.com"), limb.com)?;
        }
        let f = &s.foot;
        positive("foot.mass", f.mass)?;
        positive("foot.inertia", f.inertia)?;
        for (name, v) in [
            ("foot.com_x", f.com_x),
            ("foot.com_y", f.com_y),
            ("foot.heel_x", f.heel_x),
            ("foot.heel_y", f.heel_y),
            ("foot.toe_x", f.toe_x),
            ("foot.toe_y", f.toe_y),
        ] {
            finite(name, v)?;
        }
        for (joint, p) in [
            ("hip", &self.passive.hip),
            ("knee", &self.passive.knee),
            ("ankle", &self.passive.ankle),
        ] {
            non_negative(&format!("passive.{joint}.m_min"), p.m_min)?;
            non_negative(&format!("passive.{joint}.m_max"), p.m_max)?;
            non_negative(&format!("passive.{joint}.p_min"), p.p_min)?;
            non_negative(&format!("passive.{joint}.p_max"), p.p_max)?;
            non_negative(&format!("passive.{joint}.damping"), p.damping)?;
            finite(&format!("passive.{joint}.theta_min"), p.theta_min)?;
            check(
                &format!("passive.{joint}.theta_max"),
                p.theta_max,
                p.theta_max > p.theta_min,
                "must be finite and > theta_min",
            )?;
        }
        non_negative("stops.stiffness", self.stops.stiffness)?;
        non_negative("stops.damping", self.stops.damping)?;
        non_negative("stops.margin", self.stops.margin)?;
        non_negative("back.stiffness", self.back.stiffness)?;
        non_negative("back.damping", self.back.damping)?;
        non_negative("back.max_torque", self.back.max_torque)?;
        let c = &self.contact;
        non_negative("contact.stiffness", c.stiffness)?;
        check(
            "contact.restitution",
            c.restitution,
            c.restitution > 0.0 && c.restitution <= 1.0,
            "must be in (0, 1]",
        )?;
        positive("contact.reference_velocity", c.reference_velocity)?;
        non_negative("contact.friction", c.friction)?;
        non_negative("contact.tangential_stiffness", c.tangential_stiffness)?;
        non_negative("contact.tangential_damping", c.tangential_damping)?;
        let (shortest, longest) = SOLVER_STEP_RANGE;
        check(
            "solver.step",
            self.solver.step,
            (shortest..=longest).contains(&self.solver.step),
            "must be in [1e-7, 1] s",
        )?;
        finite("ground.height", self.ground_height)?;
        let g = &self.ground;
        check(
            "ground.slope",
            g.slope,
            g.slope.abs() <= MAX_SLOPE,
            "must be within ±0.35 rad (20°), the steepest ground the model allows",
        )?;
        finite("ground.slope_x", g.slope_x)?;
        finite("ground.step_x", g.step_x)?;
        let step = self.max_step_height();
        check(
            "ground.step_height",
            g.step_height,
            g.step_height.abs() <= step,
            format!("is beyond ±{step} m (thigh.length), the most a leg of this body can clear"),
        )?;
        finite("ground.patch_x0", g.patch_x0)?;
        check("ground.patch_x1", g.patch_x1, g.patch_x1 >= g.patch_x0, "must be finite and >= ground.patch_x0")?;
        non_negative("ground.patch_friction", g.patch_friction)?;
        finite("gravity", self.gravity)?;
        self.exo.validate(&self.segments)?;
        Ok(())
    }
}

#[cfg(test)]
mod tests {
    use super::*;

    /// `data/anthropometry_75kg_180cm.csv` (a copy of the project's `shared/data` file).
    const ANTHROPOMETRY_CSV: &str = include_str!("../data/anthropometry_75kg_180cm.csv");

    /// The default segments are the table's values, digit for digit: the CSV's rows
    /// (mass, length, com_x, com_y, inertia; thigh and shank com_y negative, down the
    /// segment) and its contact-point line.
    #[test]
    fn default_segments_are_the_anthropometric_table() {
        let row = |name: &str| -> Vec<f64> {
            let line = ANTHROPOMETRY_CSV
                .lines()
                .find(|l| l.starts_with(&format!("{name},")))
                .unwrap_or_else(|| panic!("no {name} row"));
            line.split(',').skip(1).map(|v| v.trim().parse().expect("a number")).collect()
        };
        let s = SegmentParams::default();
        let trunk = row("trunk");
        assert_eq!((s.trunk.mass, s.trunk.com_y, s.trunk.inertia), (trunk[0], trunk[3], trunk[4]));
        for (limb, name) in [(&s.thigh, "thigh"), (&s.shank, "shank")] {
            let r = row(name);
            assert_eq!((limb.mass, limb.length, -limb.com, limb.inertia), (r[0], r[1], r[3], r[4]), "{name}");
        }
        let foot = row("foot");
        assert_eq!((s.foot.mass, s.foot.com_x, s.foot.com_y, s.foot.inertia), (foot[0], foot[2], foot[3], foot[4]));
        // "# Foot contact points relative to the ankle joint (m): heel (-0.06, -0.07), toe (0.15, -0.07)."
        let contacts = ANTHROPOMETRY_CSV.lines().find(|l| l.contains("contact points")).expect("contact line");
        let numbers: Vec<f64> = contacts
            .split(|c: char| !(c.is_ascii_digit() || c == '.' || c == '-'))
            .filter_map(|t| t.parse().ok())
            .collect();
        assert_eq!(numbers, [s.foot.heel_x, s.foot.heel_y, s.foot.toe_x, s.foot.toe_y]);
    }
}
