//! The validation scenarios of SPEC 5 (and a standing posture) as start values, shared by the
//! tests, the benches and `notes/body-scenarios.md`, so that they cannot drift apart.

use std::f64::consts::FRAC_PI_4;

use crate::model::{dof, NJ, NQ};
use crate::params::BodyParams;
use crate::subject::Subject;

/// Parameters and start values of a run.
#[derive(Debug, Clone, Copy, PartialEq)]
pub struct Scenario {
    pub params: BodyParams,
    /// Initial coordinates (pelvis x, y, back, hip_l, knee_l, ankle_l, hip_r, knee_r, ankle_r).
    pub q0: [f64; NQ],
    /// Initial velocities.
    pub qd0: [f64; NQ],
}

/// Pelvis height of the trunk-fixed scenarios (m) above the default ground at 0.
pub const FIXED_PELVIS_HEIGHT: f64 = 1.5;

fn trunk_fixed_at(hip_l: f64, hip_r: f64) -> Scenario {
    let mut q0 = [0.0; NQ];
    q0[dof::PELVIS_Y] = FIXED_PELVIS_HEIGHT;
    q0[dof::HIP_L] = hip_l;
    q0[dof::HIP_R] = hip_r;
    Scenario {
        params: BodyParams {
            trunk_fixed: true,
            ..BodyParams::default()
        },
        q0,
        qd0: [0.0; NQ],
    }
}

/// SPEC 5.1: trunk fixed high above the ground, left hip −π/4, right hip +π/4, released at
/// rest, no torque, no stops. These are the FMU's default start values.
pub fn swing() -> Scenario {
    let mut s = trunk_fixed_at(-FRAC_PI_4, FRAC_PI_4);
    s.params.stops.enabled = false;
    s
}

/// SPEC 5.2: trunk fixed, both hips +π/4; the ground 0.80 m below the hip centre (the
/// straight leg reaches 0.954 m to the heel), so the legs swing down into it and stop.
pub fn impact() -> Scenario {
    let mut s = trunk_fixed_at(FRAC_PI_4, FRAC_PI_4);
    s.params.ground_height = FIXED_PELVIS_HEIGHT - 0.80;
    s
}

/// SPEC 5.3: as [`impact`] with the ground lower (0.93 m below the hip centre), so that the
/// feet graze it and slide over it.
pub fn slide() -> Scenario {
    let mut s = trunk_fixed_at(FRAC_PI_4, FRAC_PI_4);
    s.params.ground_height = FIXED_PELVIS_HEIGHT - 0.93;
    s
}

/// Standing: pelvis free on its sliders, stops on, feet flat on the ground at 0 with one
/// foot 0.1 m ahead of the other (hip ±0.06 rad), settled at the contact depth of body weight.
/// Without an exoskeleton torque the passive knees slowly buckle; the tests and benches hold
/// the posture with a joint PD law applied through the torque inputs.
pub fn standing() -> Scenario {
    standing_body(BodyParams {
        trunk_fixed: false,
        ..BodyParams::default()
    })
}

/// [`standing`] for a subject of another height and mass: its segments and passive moments
/// ([`Subject::derived`]); the angles are the same, so the stance scales with the legs.
pub fn standing_subject(subject: Subject) -> Scenario {
    let derived = subject.derived();
    standing_body(BodyParams {
        trunk_fixed: false,
        segments: derived.segments,
        passive: derived.passive,
        ..BodyParams::default()
    })
}

/// The standing posture of [`standing`] for the body `params` (any segments): the pelvis
/// height puts the feet flat on the ground at its contact depth under the body's weight.
pub fn standing_body(params: BodyParams) -> Scenario {
    let hip = 0.06_f64;
    let mut q0 = [0.0; NQ];
    q0[dof::HIP_L] = hip;
    q0[dof::ANKLE_L] = -hip;
    q0[dof::HIP_R] = -hip;
    q0[dof::ANKLE_R] = hip;
    q0[dof::PELVIS_Y] = standing_pelvis_height(&params, hip);
    Scenario {
        params,
        q0,
        qd0: [0.0; NQ],
    }
}

/// Hip-centre height (m) at which both feet, flat (ankle = −hip), have their sole at the depth
/// where four points carry the weight, `k·δ³ = m·g/4` (m the body's and the exoskeleton's
/// mass), with both hips at ±`hip` and the knees straight:
/// `ground − δ − heel_y + (thigh + shank)·cos(hip)`.
pub fn standing_pelvis_height(params: &BodyParams, hip: f64) -> f64 {
    let s = &params.segments;
    // A massless exoskeleton adds 0.0: the same weight, bit for bit.
    let weight = params.gravity
        * (s.trunk.mass + 2.0 * (s.thigh.mass + s.shank.mass + s.foot.mass) + params.exo.total_mass());
    let depth = (weight / 4.0 / params.contact.stiffness).cbrt();
    params.ground_height - depth - s.foot.heel_y + (s.thigh.length + s.shank.length) * hip.cos()
}

/// Joint PD gains of [`hold_posture`]: stiffness (N·m/rad) and damping (N·m·s/rad).
pub const HOLD_STIFFNESS: f64 = 400.0;
pub const HOLD_DAMPING: f64 = 40.0;

/// Exoskeleton torques of a joint PD law holding the leg joints at `target`: the stand-in
/// controller of the standing tests and benchmarks, `τ = −k·(θ − θ_target) − b·θ̇`.
pub fn hold_posture(angle: &[f64; NJ], velocity: &[f64; NJ], target: &[f64; NJ]) -> [f64; NJ] {
    std::array::from_fn(|j| -HOLD_STIFFNESS * (angle[j] - target[j]) - HOLD_DAMPING * velocity[j])
}
