//! The constant model (MuJoCo's `mjModel`): the parameters plus every quantity the dynamics
//! needs that does not depend on the state, computed once by [`BodyModel::new`].

use crate::contact::{hunt_crossley_damping, Ground};
use serde::{Deserialize, Serialize};

use crate::exo::RigidBody;
use crate::params::{BodyParams, ParamError};

/// Number of generalised coordinates.
pub const NQ: usize = 9;
/// Number of actuated (and passive) leg joints.
pub const NJ: usize = 6;
/// Number of ground contact points (heel and toe of each foot).
pub const NC: usize = 4;

/// Index of each generalised coordinate in `q`.
pub mod dof {
    /// Pelvis forward position (m).
    pub const PELVIS_X: usize = 0;
    /// Pelvis height (m).
    pub const PELVIS_Y: usize = 1;
    /// Trunk pitch relative to the (non-rotating) pelvis (rad).
    pub const BACK: usize = 2;
    pub const HIP_L: usize = 3;
    pub const KNEE_L: usize = 4;
    pub const ANKLE_L: usize = 5;
    pub const HIP_R: usize = 6;
    pub const KNEE_R: usize = 7;
    pub const ANKLE_R: usize = 8;
    /// First coordinate of leg `leg` (0 left, 1 right): its hip; knee and ankle follow.
    pub const fn leg(leg: usize) -> usize {
        HIP_L + 3 * leg
    }
}

/// FMU names of the six leg joints, in the order of `q[3..9]` and of the torque inputs.
pub const JOINT_NAMES: [&str; NJ] = ["hip_l", "knee_l", "ankle_l", "hip_r", "knee_r", "ankle_r"];

/// Mass-distribution constants of one leg in absolute segment angles
/// (φ₁ thigh = hip, φ₂ shank = hip + knee, φ₃ foot = hip + knee + ankle).
#[derive(Debug, Clone, Copy, PartialEq, Serialize, Deserialize)]
pub struct LegConstants {
    /// Diagonal of the leg's 3×3 mass matrix: inertia of the thigh, shank and foot about their
    /// proximal joints with all distal mass lumped at the distal joint (kg·m²).
    pub diag: [f64; 3],
    /// First mass moment of all mass from the thigh down about the hip, along the thigh
    /// (`m₁d₁ + (m₂+m₃)L₁`, kg·m).
    pub thigh_moment: f64,
    /// Same for the shank about the knee (`m₂d₂ + m₃L₂`, kg·m).
    pub shank_moment: f64,
    /// The thigh's and the shank's first moments across the segment, along its frame's x
    /// (`m₁c₁ₓ`, `m₂c₂ₓ`, kg·m): 0 unless an exoskeleton part's centre of mass is off the axis.
    #[serde(default)]
    pub across_moments: [f64; 2],
    /// Whether `across_moments` is non-zero: only then do the kinematics rotate it (the
    /// on-axis legs keep their operations, and their trajectories, bit for bit).
    #[serde(default)]
    pub off_axis: bool,
    /// Foot mass times its centre of mass in the foot frame (kg·m).
    pub foot_moment: [f64; 2],
    pub thigh_length: f64,
    pub shank_length: f64,
    /// Heel and toe in the foot frame (m).
    pub contact_points: [[f64; 2]; 2],
}

/// Table 1 rearranged per leg joint (hip_l … ankle_r) for the vectorised passive moments:
/// the exponents are `slope·θ + offset`, `τ = m_min·e_low − m_max·e_high − b·θ̇`.
#[derive(Debug, Clone, Copy, PartialEq, Serialize, Deserialize)]
pub struct PassiveConstants {
    pub low_slope: [f64; NJ],
    pub low_offset: [f64; NJ],
    pub high_slope: [f64; NJ],
    pub high_offset: [f64; NJ],
    pub m_min: [f64; NJ],
    pub m_max: [f64; NJ],
    pub damping: [f64; NJ],
    /// Angles (rad) of the physical stops, `θmin − margin` and `θmax + margin`.
    pub stop_lower: [f64; NJ],
    pub stop_upper: [f64; NJ],
}

/// The constant model: parameters and derived constants.
///
/// Read back from a serialized state (an FMU state) through [`BodyModelFields`]: only the
/// parameters are read, validated and the constants derived again, so that an edited state
/// cannot carry parameters no step can run with (an internal step of 1e-300 s would never end).
#[derive(Debug, Clone, PartialEq, Serialize, Deserialize)]
#[serde(try_from = "BodyModelFields")]
pub struct BodyModel {
    pub params: BodyParams,
    /// Total mass (kg).
    pub total_mass: f64,
    /// Trunk inertia about the hip centre (kg·m²).
    pub trunk_inertia_hip: f64,
    /// Trunk mass times its centre-of-mass height above the hip (kg·m).
    pub trunk_moment: f64,
    /// The pelvis frame's exoskeleton mass times its centre of mass from the hip centre
    /// (kg·m, world x and y: the frame does not rotate); 0 without one.
    #[serde(default)]
    pub pelvis_moment: [f64; 2],
    pub leg: LegConstants,
    pub passive: PassiveConstants,
    /// Hunt-Crossley damping c derived from the restitution (s/m).
    pub contact_damping: f64,
    /// The ground's geometry; `ground.flat` chooses the flat ground's contact code.
    pub ground: Ground,
}

/// The part of a serialized [`BodyModel`] that is read: its parameters.
#[derive(Deserialize)]
struct BodyModelFields {
    params: BodyParams,
}

impl TryFrom<BodyModelFields> for BodyModel {
    type Error = ParamError;

    fn try_from(f: BodyModelFields) -> Result<Self, ParamError> {
        BodyModel::new(f.params)
    }
}

impl BodyModel {
    /// Validates the parameters and derives the constants.
    pub fn new(params: BodyParams) -> Result<BodyModel, ParamError> {
        params.validate()?;
        let s = &params.segments;
        let (l1, l2) = (s.thigh.length, s.shank.length);
        let foot = &s.foot;
        let contact_points = [[foot.heel_x, foot.heel_y], [foot.toe_x, foot.toe_y]];
        let leg = if params.exo.legs_are_massless() {
            // The human segments alone, in the operations (and roundings) of before #22.
            let (m1, m2, m3) = (s.thigh.mass, s.shank.mass, foot.mass);
            let (d1, d2) = (s.thigh.com, s.shank.com);
            LegConstants {
                diag: [
                    s.thigh.inertia + m1 * d1 * d1 + (m2 + m3) * l1 * l1,
                    s.shank.inertia + m2 * d2 * d2 + m3 * l2 * l2,
                    foot.inertia + m3 * (foot.com_x * foot.com_x + foot.com_y * foot.com_y),
                ],
                thigh_moment: m1 * d1 + (m2 + m3) * l1,
                shank_moment: m2 * d2 + m3 * l2,
                across_moments: [0.0; 2],
                off_axis: false,
                foot_moment: [m3 * foot.com_x, m3 * foot.com_y],
                thigh_length: l1,
                shank_length: l2,
                contact_points,
            }
        } else {
            // Each segment and its exoskeleton part as one rigid body; the limbs' centres of
            // mass in their frames (y up the segment), so `−c_y` is today's `d`.
            let exo = &params.exo;
            let limb = |l: &crate::params::LimbParams, part| {
                RigidBody { mass: l.mass, com: [0.0, -l.com], inertia: l.inertia }.combine(part)
            };
            let thigh = limb(&s.thigh, &exo.thigh);
            let shank = limb(&s.shank, &exo.shank);
            let f = RigidBody { mass: foot.mass, com: [foot.com_x, foot.com_y], inertia: foot.inertia }
                .combine(&exo.foot);
            let (m1, m2, m3) = (thigh.mass, shank.mass, f.mass);
            let norm2 = |c: [f64; 2]| c[0] * c[0] + c[1] * c[1];
            let across_moments = [m1 * thigh.com[0], m2 * shank.com[0]];
            LegConstants {
                // About the proximal joint: I + m|c|² + (distal mass)·L².
                diag: [
                    thigh.inertia + m1 * norm2(thigh.com) + (m2 + m3) * l1 * l1,
                    shank.inertia + m2 * norm2(shank.com) + m3 * l2 * l2,
                    f.inertia + m3 * norm2(f.com),
                ],
                thigh_moment: -m1 * thigh.com[1] + (m2 + m3) * l1,
                shank_moment: -m2 * shank.com[1] + m3 * l2,
                across_moments,
                off_axis: across_moments != [0.0; 2],
                foot_moment: [m3 * f.com[0], m3 * f.com[1]],
                thigh_length: l1,
                shank_length: l2,
                contact_points,
            }
        };
        let mut passive = PassiveConstants {
            low_slope: [0.0; NJ],
            low_offset: [0.0; NJ],
            high_slope: [0.0; NJ],
            high_offset: [0.0; NJ],
            m_min: [0.0; NJ],
            m_max: [0.0; NJ],
            damping: [0.0; NJ],
            stop_lower: [0.0; NJ],
            stop_upper: [0.0; NJ],
        };
        for j in 0..NJ {
            // −Pmin·(θ − θmin) and −Pmax·(θmax − θ).
            let p = params.passive.joint(j % 3);
            passive.low_slope[j] = -p.p_min;
            passive.low_offset[j] = p.p_min * p.theta_min;
            passive.high_slope[j] = p.p_max;
            passive.high_offset[j] = -p.p_max * p.theta_max;
            passive.m_min[j] = p.m_min;
            passive.m_max[j] = p.m_max;
            passive.damping[j] = p.damping;
            passive.stop_lower[j] = p.theta_min - params.stops.margin;
            passive.stop_upper[j] = p.theta_max + params.stops.margin;
        }
        let t = &s.trunk;
        let legs = s.thigh.mass + s.shank.mass + foot.mass;
        let exo = &params.exo;
        // The pelvis frame's part only translates: its mass adds to the sliders' and its
        // centre of mass to the body's (`pelvis_moment`); its inertia never acts.
        let total_mass = if exo.legs_are_massless() && exo.pelvis.mass == 0.0 {
            t.mass + 2.0 * legs
        } else {
            t.mass + exo.pelvis.mass + 2.0 * (legs + exo.thigh.mass + exo.shank.mass + exo.foot.mass)
        };
        Ok(BodyModel {
            passive,
            total_mass,
            pelvis_moment: [exo.pelvis.mass * exo.pelvis.com_x, exo.pelvis.mass * exo.pelvis.com_y],
            trunk_inertia_hip: t.inertia + t.mass * t.com_y * t.com_y,
            trunk_moment: t.mass * t.com_y,
            leg,
            contact_damping: hunt_crossley_damping(
                params.contact.restitution,
                params.contact.reference_velocity,
            ),
            ground: Ground::new(&params),
            params,
        })
    }
}

#[cfg(test)]
mod tests {
    use super::*;

    /// A model read back from JSON (an FMU state) is the model, its constants derived again;
    /// one whose parameters were edited into what no step can run with is refused.
    #[test]
    fn models_read_back_are_validated() {
        let model = BodyModel::new(BodyParams::default()).unwrap();
        let json = serde_json::to_value(&model).unwrap();
        assert_eq!(serde_json::from_value::<BodyModel>(json.clone()).unwrap(), model);
        let mut edited = json.clone();
        edited["total_mass"] = 1.0.into();
        assert_eq!(serde_json::from_value::<BodyModel>(edited).unwrap(), model, "derived again");
        let mut endless = json.clone();
        endless["params"]["solver"]["step"] = 1e-300.into();
        let error = serde_json::from_value::<BodyModel>(endless).unwrap_err().to_string();
        assert!(error.contains("solver.step"), "{error}");
        let mut massless = json;
        massless["params"]["segments"]["thigh"]["mass"] = 0.0.into();
        let error = serde_json::from_value::<BodyModel>(massless).unwrap_err().to_string();
        assert!(error.contains("thigh.mass"), "{error}");
    }
}
