//! The dynamics pipeline, in named stages as in MuJoCo's `mj_forward`:
//! [`kinematics`] → [`mass_matrix`] → forces ([`joint_torques`], [`contact_forces`],
//! [`generalized_forces`], which also subtracts the velocity-product terms) → [`solve`].
//!
//! ## Formulation
//! The pelvis is a frame on two sliders that cannot rotate (massless but for an exoskeleton
//! part, whose mass only adds to `m`), so every segment's
//! orientation is an *absolute* angle that is a sum of joint angles: trunk `φ_t = back`, and per
//! leg thigh `φ₁ = hip`, shank `φ₂ = hip + knee`, foot `φ₃ = hip + knee + ankle`. The
//! dynamics are derived in the absolute coordinates `z = (x, y, φ_t, φ₁ᴸ, φ₂ᴸ, φ₃ᴸ, φ₁ᴿ, φ₂ᴿ, φ₃ᴿ)`
//! with `z = T·q` for a constant lower-triangular `T`, by the principle of virtual work
//! (Kane's equations, equivalent to Lagrange's):
//!
//! `Σ_b m_b J_bᵀ (J_b z̈ + a_b) + I_b φ̈_b e_b = Q  ⇒  M_z(z) z̈ = Q − c(z, ż)`,
//!
//! with `J_b` the Jacobian of body b's centre of mass. A point at `P + Σ_i R(φ_i) r_i` has
//! `∂p/∂φ_i = perp(R(φ_i) r_i)`, and its velocity-product ("bias") acceleration is
//! `a = −Σ_i φ̇_i² R(φ_i) r_i`. Summing masses along each chain turns everything into three
//! first mass moments per leg, `G₁ = (m₁d₁ + (m₂+m₃)L₁)·e(φ₁)`, `G₂ = (m₂d₂ + m₃L₂)·e(φ₂)`,
//! `G₃ = m₃·R(φ₃)·c_foot` (e(φ) the unit vector down the segment), plus `G_t` for the trunk.
//! With an exoskeleton (`crate::exo`) each `m_i`, `I_i` is the segment and its part combined,
//! and a centre of mass off the thigh's or shank's axis adds `m_i c_iₓ·perp(e(φ_i))` to `G_i`
//! (`perp(e)` the frame's x axis): every term below holds for any vector `G_i`, only the
//! constant diagonals take `|c_i|²` for `d_i²`.
//!
//! * `M_PP = m·I₂`, `M_Pφi = perp(G_i)` (a column), `M_tt = I_t + m_t d_t²`,
//!   `M₁₂ = W_knee·G₂`, `M₁₃ = W_knee·G₃`, `M₂₃ = W_ankle·G₃` (W the hip→knee and knee→ankle
//!   vectors), constant diagonals, and no trunk-leg or leg-leg terms: an arrow-shaped matrix.
//! * `c_P = −Σ_i φ̇_i² G_i`; `c₁ = −(φ̇₂² W_knee×G₂ + φ̇₃² W_knee×G₃)`,
//!   `c₂ = −(φ̇₁² G₂×W_knee + φ̇₃² W_ankle×G₃)`, `c₃ = −(φ̇₁² G₃×W_knee + φ̇₂² G₃×W_ankle)`.
//! * Gravity `Q_P = (0, −m g)`, `Q_φi = −g·G_i.x`; a point force F at p adds F to `Q_P` and
//!   `(p − joint_i) × F` to each `Q_φi` up the chain; joint torques τ (hip, knee, ankle) add
//!   `T⁻ᵀτ = (τ_h − τ_k, τ_k − τ_a, τ_a)` (the reaction on the pelvis goes into the sliders).
//! * The external push F at the trunk's centre of mass `P + r_t` (`r_t = G_t / m_t`) is the
//!   same kind of point force on the trunk's chain: `Jᵀ F` adds F to `Q_P` and `r_t × F` to
//!   `Q_φt`. With `trunk_fixed` the locked sliders take the F part, so only its moment about
//!   the hip acts (on the trunk, against the back servo).
//!
//! The solve exploits the arrow shape: the 1×1 trunk block and the two 3×3 leg blocks are
//! inverted (closed-form 3×3 inverse), the pelvis acceleration follows from their 2×2 Schur
//! complement, then each block's angular accelerations: O(n), no 9×9 factorisation. With
//! `trunk_fixed` the pelvis coordinates are removed from the solve (`ẍ = ÿ = 0`) and each
//! block is solved on its own. Finally `q̈ = T⁻¹ z̈`.
//!
//! [`mass_matrix_q`] assembles the full 9×9 `M_q = Tᵀ M_z T` for analysis and tests.

use nalgebra::{Matrix2, Matrix2x3, Matrix3, SMatrix, SVector, Vector2, Vector3};

use crate::contact::{friction_force, normal_force, slide_anchor};
use crate::fastmath::{exp_n, sin_cos_n};
use crate::model::{dof, BodyModel, NC, NJ, NQ};
use crate::params::{PassiveJointParams, StopParams};

/// A vector of generalised coordinates, velocities, accelerations or forces.
pub type VectorQ = SVector<f64, NQ>;
/// A 9×9 matrix over the generalised coordinates.
pub type MatrixQ = SMatrix<f64, NQ, NQ>;

/// 2D cross product `a × b` (the z component): the moment of `b` applied at lever `a`.
#[inline(always)]
fn cross(a: &Vector2<f64>, b: &Vector2<f64>) -> f64 {
    a.x * b.y - a.y * b.x
}

/// `a` rotated by +90°: the velocity of the tip of `a` per unit angular velocity.
#[inline(always)]
fn perp(a: &Vector2<f64>) -> Vector2<f64> {
    Vector2::new(-a.y, a.x)
}

/// Positions and mass moments of one leg.
#[derive(Debug, Clone, Copy, PartialEq, Default)]
pub struct LegKinematics {
    /// Absolute angular velocities of thigh, shank, foot (rad/s).
    pub omega: Vector3<f64>,
    /// Hip → knee (m).
    pub knee: Vector2<f64>,
    /// Knee → ankle (m).
    pub ankle: Vector2<f64>,
    /// First mass moments `G₁, G₂, G₃` (kg·m), see the module docs.
    pub moments: [Vector2<f64>; 3],
    /// Ankle → heel and ankle → toe (m).
    pub contact_offsets: [Vector2<f64>; 2],
}

/// Stage 1 output: the configuration-dependent geometry.
#[derive(Debug, Clone, Copy, PartialEq, Default)]
pub struct Kinematics {
    /// Hip centre (m).
    pub pelvis: Vector2<f64>,
    /// Hip centre velocity (m/s).
    pub pelvis_velocity: Vector2<f64>,
    /// Trunk absolute angular velocity (rad/s).
    pub trunk_omega: f64,
    /// Trunk mass moment about the hip centre (kg·m).
    pub trunk_moment: Vector2<f64>,
    pub legs: [LegKinematics; 2],
}

impl Kinematics {
    /// Ankle position of `leg` (m).
    pub fn ankle(&self, leg: usize) -> Vector2<f64> {
        self.pelvis + self.legs[leg].knee + self.legs[leg].ankle
    }

    /// Position (m) of contact point `point` (0 heel, 1 toe) of `leg`.
    pub fn contact_position(&self, leg: usize, point: usize) -> Vector2<f64> {
        self.ankle(leg) + self.legs[leg].contact_offsets[point]
    }

    /// Velocity (m/s) of contact point `point` of `leg`.
    pub fn contact_velocity(&self, leg: usize, point: usize) -> Vector2<f64> {
        let l = &self.legs[leg];
        self.pelvis_velocity
            + perp(&l.knee) * l.omega.x
            + perp(&l.ankle) * l.omega.y
            + perp(&l.contact_offsets[point]) * l.omega.z
    }

    /// Whole-body centre of mass (m): `P + (G_t + G_p + Σ G_i)/m`, `G_p` the pelvis frame's
    /// constant exoskeleton moment.
    pub fn center_of_mass(&self, model: &BodyModel) -> Vector2<f64> {
        let mut moment = self.trunk_moment;
        for leg in &self.legs {
            moment += leg.moments[0] + leg.moments[1] + leg.moments[2];
        }
        // Only with a pelvis part: adding 0 could turn a −0.0 into +0.0.
        if model.pelvis_moment != [0.0; 2] {
            moment += Vector2::from(model.pelvis_moment);
        }
        self.pelvis + moment / model.total_mass
    }

    /// Whole-body linear momentum (kg·m/s): `m·v_P + perp(G_t)·φ̇_t + Σ perp(G_i)·φ̇_i`, the
    /// time derivative of `m` times [`Kinematics::center_of_mass`] (each moment turns with its
    /// segment), and the pelvis row of `M_z ż`.
    pub fn momentum(&self, model: &BodyModel) -> Vector2<f64> {
        let mut p = self.pelvis_velocity * model.total_mass + perp(&self.trunk_moment) * self.trunk_omega;
        for leg in &self.legs {
            let [g1, g2, g3] = &leg.moments;
            p += perp(g1) * leg.omega.x + perp(g2) * leg.omega.y + perp(g3) * leg.omega.z;
        }
        p
    }
}

/// Stage 1: kinematics from the joint coordinates and velocities.
#[inline(always)]
pub fn kinematics(model: &BodyModel, q: &VectorQ, qd: &VectorQ) -> Kinematics {
    let c = &model.leg;
    // Absolute angles: trunk, then thigh, shank, foot of each leg.
    let (hl, hr) = (q[dof::HIP_L], q[dof::HIP_R]);
    let (sl, sr) = (hl + q[dof::KNEE_L], hr + q[dof::KNEE_R]);
    // Padded to eight, a multiple of the vector width.
    let (sin, cos) = sin_cos_n([
        q[dof::BACK],
        hl,
        sl,
        sl + q[dof::ANKLE_L],
        hr,
        sr,
        sr + q[dof::ANKLE_R],
        0.0,
    ]);
    let leg = |leg: usize| {
        let (base, a) = (dof::leg(leg), 1 + 3 * leg);
        let e1 = Vector2::new(sin[a], -cos[a]);
        let e2 = Vector2::new(sin[a + 1], -cos[a + 1]);
        let (s3, c3) = (sin[a + 2], cos[a + 2]);
        let rotate = |p: [f64; 2]| Vector2::new(c3 * p[0] - s3 * p[1], s3 * p[0] + c3 * p[1]);
        let w1 = qd[base];
        let w2 = w1 + qd[base + 1];
        let w3 = w2 + qd[base + 2];
        let (g1, g2) = if c.off_axis {
            // `perp(e)` is the segment frame's x axis: the moment across the segment.
            let [a1, a2] = c.across_moments;
            (e1 * c.thigh_moment + perp(&e1) * a1, e2 * c.shank_moment + perp(&e2) * a2)
        } else {
            (e1 * c.thigh_moment, e2 * c.shank_moment)
        };
        LegKinematics {
            omega: Vector3::new(w1, w2, w3),
            knee: e1 * c.thigh_length,
            ankle: e2 * c.shank_length,
            moments: [g1, g2, rotate(c.foot_moment)],
            contact_offsets: [rotate(c.contact_points[0]), rotate(c.contact_points[1])],
        }
    };
    Kinematics {
        pelvis: Vector2::new(q[dof::PELVIS_X], q[dof::PELVIS_Y]),
        pelvis_velocity: Vector2::new(qd[dof::PELVIS_X], qd[dof::PELVIS_Y]),
        trunk_omega: qd[dof::BACK],
        trunk_moment: Vector2::new(-sin[0], cos[0]) * model.trunk_moment,
        legs: [leg(0), leg(1)],
    }
}

/// Stage 2 output: the arrow-shaped mass matrix in absolute coordinates.
#[derive(Debug, Clone, Copy, PartialEq)]
pub struct MassMatrix {
    /// `M_PP = m·I₂` (kg).
    pub total_mass: f64,
    /// `M_tt`, trunk inertia about the hip (kg·m²).
    pub trunk_inertia: f64,
    /// `M_Pt`, pelvis-trunk coupling column (kg·m).
    pub trunk_coupling: Vector2<f64>,
    /// 3×3 blocks of the legs in (φ₁, φ₂, φ₃) (kg·m²).
    pub legs: [Matrix3<f64>; 2],
    /// `M_Pφ` pelvis-leg coupling blocks (kg·m).
    pub leg_coupling: [Matrix2x3<f64>; 2],
}

impl MassMatrix {
    /// The full 9×9 `M_z` in absolute coordinates.
    pub fn absolute(&self) -> MatrixQ {
        let mut m = MatrixQ::zeros();
        m[(0, 0)] = self.total_mass;
        m[(1, 1)] = self.total_mass;
        m[(2, 2)] = self.trunk_inertia;
        for r in 0..2 {
            m[(r, 2)] = self.trunk_coupling[r];
            m[(2, r)] = self.trunk_coupling[r];
        }
        for leg in 0..2 {
            let b = dof::leg(leg);
            for i in 0..3 {
                for j in 0..3 {
                    m[(b + i, b + j)] = self.legs[leg][(i, j)];
                }
                for r in 0..2 {
                    m[(r, b + i)] = self.leg_coupling[leg][(r, i)];
                    m[(b + i, r)] = self.leg_coupling[leg][(r, i)];
                }
            }
        }
        m
    }
}

/// Stage 2: the mass matrix.
#[inline(always)]
pub fn mass_matrix(model: &BodyModel, kin: &Kinematics) -> MassMatrix {
    let d = &model.leg.diag;
    let leg_block = |l: &LegKinematics| {
        let [_, g2, g3] = &l.moments;
        let m12 = l.knee.dot(g2);
        let m13 = l.knee.dot(g3);
        let m23 = l.ankle.dot(g3);
        Matrix3::new(d[0], m12, m13, m12, d[1], m23, m13, m23, d[2])
    };
    let coupling = |l: &LegKinematics| {
        let [g1, g2, g3] = &l.moments;
        Matrix2x3::from_columns(&[perp(g1), perp(g2), perp(g3)])
    };
    MassMatrix {
        total_mass: model.total_mass,
        trunk_inertia: model.trunk_inertia_hip,
        trunk_coupling: perp(&kin.trunk_moment),
        legs: [leg_block(&kin.legs[0]), leg_block(&kin.legs[1])],
        leg_coupling: [coupling(&kin.legs[0]), coupling(&kin.legs[1])],
    }
}

/// The torque (N·m) the passive tissues apply to a joint at angle `theta` (rad) and velocity
/// `omega` (rad/s): `−T(θ, θ̇)` of report Eq. 1-2 (SPEC 2.2). Near θmin it is ≈ +Mmin (pushes
/// the joint back up), near θmax ≈ −Mmax, and the damping term opposes the motion.
#[inline(always)]
pub fn passive_torque(p: &PassiveJointParams, theta: f64, omega: f64) -> f64 {
    let resisting = -p.m_min * (-p.p_min * (theta - p.theta_min)).exp()
        + p.m_max * (-p.p_max * (p.theta_max - theta)).exp()
        + p.damping * omega;
    -resisting
}

/// Potential energy (J) of the elastic part of [`passive_torque`]: `V` with `−V'(θ) = τ`
/// at zero velocity.
pub fn passive_energy(p: &PassiveJointParams, theta: f64) -> f64 {
    let low = if p.p_min > 0.0 {
        p.m_min / p.p_min * (-p.p_min * (theta - p.theta_min)).exp()
    } else {
        -p.m_min * (theta - p.theta_min)
    };
    let high = if p.p_max > 0.0 {
        p.m_max / p.p_max * (-p.p_max * (p.theta_max - theta)).exp()
    } else {
        p.m_max * (theta - p.theta_max)
    };
    low + high
}

/// Excursion (rad, ≥ 0) of a joint past its stop and the stop's outward direction (+1 past the
/// upper stop, −1 past the lower, 0 inside).
#[inline(always)]
fn stop_excursion(model: &BodyModel, p: &PassiveJointParams, theta: f64) -> (f64, f64) {
    let margin = model.params.stops.margin;
    excursion_between(p.theta_min - margin, p.theta_max + margin, theta)
}

/// [`stop_excursion`] for stops at `lower` and `upper` (rad).
#[inline(always)]
fn excursion_between(lower: f64, upper: f64, theta: f64) -> (f64, f64) {
    if theta > upper {
        (theta - upper, 1.0)
    } else if theta < lower {
        (lower - theta, -1.0)
    } else {
        (0.0, 0.0)
    }
}

/// Torque (N·m) of the physical stop of a joint: `−sign·max(0, k·e·(1 + c·ė))` beyond a stop.
#[inline(always)]
pub fn stop_torque(model: &BodyModel, p: &PassiveJointParams, theta: f64, omega: f64) -> f64 {
    stop_torque_of(&model.params.stops, stop_excursion(model, p, theta), omega)
}

/// [`stop_torque`] from the joint's `(excursion, side)`.
#[inline(always)]
fn stop_torque_of(s: &StopParams, (excursion, side): (f64, f64), omega: f64) -> f64 {
    if side == 0.0 {
        return 0.0;
    }
    -side * (s.stiffness * excursion * (1.0 + s.damping * side * omega)).max(0.0)
}

/// Elastic energy (J) stored in a joint stop.
pub fn stop_energy(model: &BodyModel, p: &PassiveJointParams, theta: f64) -> f64 {
    let (excursion, _) = stop_excursion(model, p, theta);
    0.5 * model.params.stops.stiffness * excursion * excursion
}

/// Torque (N·m) of the back servo: `clamp(−k·θ − b·θ̇, ±τ_max)`.
#[inline(always)]
pub fn back_torque(model: &BodyModel, theta: f64, omega: f64) -> f64 {
    let b = &model.params.back;
    (-b.stiffness * theta - b.damping * omega).clamp(-b.max_torque, b.max_torque)
}

/// Potential (J) of the saturated back spring: `½kθ²` up to the torque limit, then linear,
/// so that `V' = clamp(kθ, ±τ_max)` and the saturated servo never creates energy.
pub fn back_energy(model: &BodyModel, theta: f64) -> f64 {
    let b = &model.params.back;
    if b.stiffness * theta.abs() <= b.max_torque {
        0.5 * b.stiffness * theta * theta
    } else {
        b.max_torque * theta.abs() - b.max_torque * b.max_torque / (2.0 * b.stiffness)
    }
}

/// Torques at the six leg joints and the back, split by origin (N·m).
#[derive(Debug, Clone, Copy, PartialEq, Default)]
pub struct JointTorques {
    /// Passive tissue torque per leg joint (0 when `passive.enabled` is false).
    pub passive: [f64; NJ],
    /// Stop torque per leg joint (0 when `stops.enabled` is false).
    pub stop: [f64; NJ],
    /// Back servo torque.
    pub back: f64,
}

/// Stage 3a: joint-space forces of the passive tissues, the stops and the back servo.
#[inline(always)]
pub fn joint_torques(model: &BodyModel, q: &VectorQ, qd: &VectorQ) -> JointTorques {
    let p = &model.params;
    let mut out = JointTorques {
        back: back_torque(model, q[dof::BACK], qd[dof::BACK]),
        ..Default::default()
    };
    let theta = |j: usize| q[dof::HIP_L + j];
    if p.passive.enabled {
        // The twelve exponentials of Eq. 2 in one vectorised batch: [low₀..low₅, high₀..high₅].
        let c = &model.passive;
        let mut args = [0.0; 2 * NJ];
        for j in 0..NJ {
            args[j] = c.low_slope[j] * theta(j) + c.low_offset[j];
            args[NJ + j] = c.high_slope[j] * theta(j) + c.high_offset[j];
        }
        let e = exp_n(args);
        for j in 0..NJ {
            out.passive[j] =
                c.m_min[j] * e[j] - c.m_max[j] * e[NJ + j] - c.damping[j] * qd[dof::HIP_L + j];
        }
    }
    if p.stops.enabled {
        // `stop_torque` with the stop angles precomputed in the model.
        let c = &model.passive;
        for j in 0..NJ {
            let excursion = excursion_between(c.stop_lower[j], c.stop_upper[j], theta(j));
            out.stop[j] = stop_torque_of(&p.stops, excursion, qd[dof::HIP_L + j]);
        }
    }
    out
}

/// The ground's force on one contact point.
#[derive(Debug, Clone, Copy, PartialEq, Default)]
pub struct ContactForce {
    /// World x component, +x forward (N): on flat ground the tangential (friction) force.
    pub tangential: f64,
    /// World y component, +y up (N): on flat ground the normal force, ≥ 0.
    pub normal: f64,
    /// Magnitude of the force along the surface normal, ≥ 0 (N): `normal` on flat ground; > 0
    /// exactly when the point presses on the ground.
    pub normal_force: f64,
}

/// Stage 3b: ground forces at heel and toe of each foot, in the order
/// (heel_l, toe_l, heel_r, toe_r), against the friction `anchors` (m; surface coordinates,
/// x on flat ground). With `slide` the anchors are first moved to respect the friction limit
/// at this state (done once per integration step, at its start; idempotent). A ground with a
/// slope, a step or a friction patch takes [`contact_forces_shaped`].
#[inline(always)]
pub fn contact_forces(
    model: &BodyModel,
    kin: &Kinematics,
    anchors: &mut [f64; NC],
    slide: bool,
) -> [ContactForce; NC] {
    if !model.ground.flat {
        return contact_forces_shaped(model, kin, anchors, slide);
    }
    let c = &model.params.contact;
    let ground = model.params.ground_height;
    // The four points as lanes: positions and velocities first, then the contact laws of
    // `crate::contact` for every point, with no early exit per point (the laws are written
    // without branches the compiler cannot turn into selects), so that the four points run
    // side by side. A point above the ground gets no force and, with `slide`, its anchor
    // right under it.
    let mut px = [0.0; NC];
    let mut py = [0.0; NC];
    let mut vx = [0.0; NC];
    let mut vy = [0.0; NC];
    for i in 0..NC {
        let (leg, point) = (i / 2, i % 2);
        let p = kin.contact_position(leg, point);
        let v = kin.contact_velocity(leg, point);
        (px[i], py[i], vx[i], vy[i]) = (p.x, p.y, v.x, v.y);
    }
    let mut out = [ContactForce::default(); NC];
    // In the air (the swing, a flight phase): no force, anchors under the points.
    if py.iter().all(|&y| ground - y <= 0.0) {
        if slide {
            *anchors = px;
        }
        return out;
    }
    let (k, damping, mu) = (c.stiffness, model.contact_damping, c.friction);
    let (kt, ct) = (c.tangential_stiffness, c.tangential_damping);
    for i in 0..NC {
        let depth = ground - py[i];
        // Not `depth > 0`: a NaN depth goes on (to a NaN force the step refuses), as
        // `normal_force` lets it.
        let touching = depth.is_nan() || depth > 0.0;
        let normal = normal_force(k, damping, depth, -vy[i]);
        let limit = mu * normal;
        if slide {
            let slid = slide_anchor(kt, px[i], anchors[i], limit);
            anchors[i] = if touching { slid } else { px[i] };
        }
        let tangential = friction_force(kt, ct, px[i], vx[i], anchors[i], limit);
        out[i] = ContactForce {
            tangential: if touching { tangential } else { 0.0 },
            normal,
            normal_force: normal,
        };
    }
    out
}

/// [`contact_forces`] on a ground with a slope, a step or a friction patch
/// ([`crate::contact::Ground`]): the same laws with the depth, its rate and the normal force
/// along the surface normal at the nearest point of the surface, the bristle along the
/// tangent in surface coordinates, and μ of the point's x. Not inlined: the flat ground's
/// loop stays as it was.
#[inline(never)]
pub fn contact_forces_shaped(
    model: &BodyModel,
    kin: &Kinematics,
    anchors: &mut [f64; NC],
    slide: bool,
) -> [ContactForce; NC] {
    let c = &model.params.contact;
    let (k, damping) = (c.stiffness, model.contact_damping);
    let (kt, ct) = (c.tangential_stiffness, c.tangential_damping);
    let mut out = [ContactForce::default(); NC];
    for (i, force) in out.iter_mut().enumerate() {
        let (leg, point) = (i / 2, i % 2);
        let p = kin.contact_position(leg, point);
        let v = kin.contact_velocity(leg, point);
        let at = model.ground.locate([p.x, p.y]);
        let (n, t) = (Vector2::from(at.normal), Vector2::from(at.tangent));
        let touching = at.depth.is_nan() || at.depth > 0.0;
        let pressed = normal_force(k, damping, at.depth, -v.dot(&n));
        let limit = at.friction * pressed;
        if slide {
            let slid = slide_anchor(kt, at.coordinate, anchors[i], limit);
            anchors[i] = if touching { slid } else { at.coordinate };
        }
        let friction = friction_force(kt, ct, at.coordinate, v.dot(&t), anchors[i], limit);
        let friction = if touching { friction } else { 0.0 };
        let world = n * pressed + t * friction;
        *force = ContactForce { tangential: world.x, normal: world.y, normal_force: pressed };
    }
    out
}

/// Stage 3c: the right-hand side `Q − c` in absolute coordinates: gravity, velocity-product
/// terms, joint torques (`exo` from the exoskeleton plus [`JointTorques`]), contact forces
/// and the external `push` (N, world x forward, y up) at the trunk's centre of mass.
#[inline(always)]
pub fn generalized_forces(
    model: &BodyModel,
    kin: &Kinematics,
    joints: &JointTorques,
    exo: &[f64; NJ],
    push: &[f64; 2],
    contacts: &[ContactForce; NC],
) -> VectorQ {
    let g = model.params.gravity;
    let mut f = VectorQ::zeros();
    // Pelvis: gravity on the whole body, minus the bias term c_P = −Σ φ̇² G.
    let mut pelvis = Vector2::new(0.0, -g * model.total_mass)
        + kin.trunk_moment * (kin.trunk_omega * kin.trunk_omega);
    f[dof::BACK] = -g * kin.trunk_moment.x + joints.back;
    for (leg, l) in kin.legs.iter().enumerate() {
        let b = dof::leg(leg);
        let [g1, g2, g3] = &l.moments;
        let w2 = l.omega.component_mul(&l.omega);
        pelvis += g1 * w2.x + g2 * w2.y + g3 * w2.z;
        let tau =
            |j: usize| exo[3 * leg + j] + joints.passive[3 * leg + j] + joints.stop[3 * leg + j];
        let (th, tk, ta) = (tau(0), tau(1), tau(2));
        let mut q1 = -g * g1.x + th - tk + w2.y * cross(&l.knee, g2) + w2.z * cross(&l.knee, g3);
        let mut q2 = -g * g2.x + tk - ta + w2.x * cross(g2, &l.knee) + w2.z * cross(&l.ankle, g3);
        let mut q3 = -g * g3.x + ta + w2.x * cross(g3, &l.knee) + w2.y * cross(g3, &l.ankle);
        for point in 0..2 {
            let c = &contacts[2 * leg + point];
            let force = Vector2::new(c.tangential, c.normal);
            pelvis += force;
            q1 += cross(&l.knee, &force);
            q2 += cross(&l.ankle, &force);
            q3 += cross(&l.contact_offsets[point], &force);
        }
        f[b] = q1;
        f[b + 1] = q2;
        f[b + 2] = q3;
    }
    // Only a non-zero push is added: adding +0.0 would turn a −0.0 into +0.0, and a zero
    // push must leave the trajectories bit for bit what they were without the input.
    if (push[0] != 0.0) | (push[1] != 0.0) {
        let force = Vector2::new(push[0], push[1]);
        // Jᵀ F of the trunk centre P + G_t/m_t: F on the sliders, r_t × F on the trunk.
        let lever = kin.trunk_moment / model.params.segments.trunk.mass;
        pelvis += force;
        f[dof::BACK] += cross(&lever, &force);
    }
    f[dof::PELVIS_X] = pelvis.x;
    f[dof::PELVIS_Y] = pelvis.y;
    f
}

/// Inverse of a symmetric positive definite 3×3 matrix by cofactors (one division; the leg
/// blocks are well conditioned, their diagonal dominates), or `None` if it is singular.
#[inline(always)]
fn inverse_spd3(m: &Matrix3<f64>) -> Option<Matrix3<f64>> {
    let (a, b, c) = (m[(0, 0)], m[(0, 1)], m[(0, 2)]);
    let (d, e, f) = (m[(1, 1)], m[(1, 2)], m[(2, 2)]);
    let c00 = d * f - e * e;
    let c01 = c * e - b * f;
    let c02 = b * e - c * d;
    let det = a * c00 + b * c01 + c * c02;
    if det.is_nan() || det <= 0.0 {
        return None;
    }
    let inv = 1.0 / det;
    let c11 = a * f - c * c;
    let c12 = b * c - a * e;
    let c22 = a * d - b * b;
    Some(Matrix3::new(c00, c01, c02, c01, c11, c12, c02, c12, c22) * inv)
}

/// Stage 4: solves `M_z z̈ = f` exploiting the arrow structure (see the module docs) and
/// returns `q̈ = T⁻¹ z̈`, or `None` if a block is singular (a non-physical state).
#[inline(always)]
pub fn solve(mm: &MassMatrix, f: &VectorQ, trunk_fixed: bool) -> Option<VectorQ> {
    let inv_l = inverse_spd3(&mm.legs[0])?;
    let inv_r = inverse_spd3(&mm.legs[1])?;
    let f_l = Vector3::new(f[3], f[4], f[5]);
    let f_r = Vector3::new(f[6], f[7], f[8]);
    let (zdd_l, zdd_r, pelvis_acc, trunk_acc) = if trunk_fixed {
        (
            inv_l * f_l,
            inv_r * f_r,
            Vector2::zeros(),
            f[dof::BACK] / mm.trunk_inertia,
        )
    } else {
        // Eliminate the angular blocks: (m·I − Σ B D⁻¹ Bᵀ) p̈ = f_P − Σ B D⁻¹ f_a.
        let bt = &mm.trunk_coupling;
        let (b_l, b_r) = (&mm.leg_coupling[0], &mm.leg_coupling[1]);
        let y_l = inv_l * f_l;
        let y_r = inv_r * f_r;
        let x_l = inv_l * b_l.transpose();
        let x_r = inv_r * b_r.transpose();
        let schur = Matrix2::identity() * mm.total_mass
            - bt * bt.transpose() / mm.trunk_inertia
            - b_l * x_l
            - b_r * x_r;
        let rhs = Vector2::new(f[0], f[1])
            - bt * (f[dof::BACK] / mm.trunk_inertia)
            - b_l * y_l
            - b_r * y_r;
        let p = schur.try_inverse()? * rhs;
        (
            y_l - x_l * p,
            y_r - x_r * p,
            p,
            (f[dof::BACK] - bt.dot(&p)) / mm.trunk_inertia,
        )
    };
    let mut qdd = VectorQ::zeros();
    qdd[dof::PELVIS_X] = pelvis_acc.x;
    qdd[dof::PELVIS_Y] = pelvis_acc.y;
    qdd[dof::BACK] = trunk_acc;
    for (b, z) in [(dof::HIP_L, zdd_l), (dof::HIP_R, zdd_r)] {
        qdd[b] = z.x;
        qdd[b + 1] = z.y - z.x;
        qdd[b + 2] = z.z - z.y;
    }
    Some(qdd)
}

/// The constant map `z = T q` from joint to absolute coordinates.
pub fn absolute_from_joint() -> MatrixQ {
    let mut t = MatrixQ::identity();
    for b in [dof::HIP_L, dof::HIP_R] {
        t[(b + 1, b)] = 1.0;
        t[(b + 2, b)] = 1.0;
        t[(b + 2, b + 1)] = 1.0;
    }
    t
}

/// The full joint-space mass matrix `M_q = Tᵀ M_z T` (kg, kg·m, kg·m²) at `q`.
pub fn mass_matrix_q(model: &BodyModel, q: &VectorQ) -> MatrixQ {
    let kin = kinematics(model, q, &VectorQ::zeros());
    let t = absolute_from_joint();
    t.transpose() * mass_matrix(model, &kin).absolute() * t
}

/// Everything one pass of the pipeline computes at a state.
#[derive(Debug, Clone, Copy, PartialEq)]
pub struct Evaluation {
    pub kinematics: Kinematics,
    pub mass_matrix: MassMatrix,
    pub joints: JointTorques,
    pub contacts: [ContactForce; NC],
    /// Generalised accelerations (m/s², rad/s²); `None` if the mass matrix was singular.
    pub qdd: Option<VectorQ>,
}

/// One full pass of the pipeline (MuJoCo's `mj_forward`).
#[inline]
pub fn forward(
    model: &BodyModel,
    q: &VectorQ,
    qd: &VectorQ,
    exo: &[f64; NJ],
    push: &[f64; 2],
    anchors: &mut [f64; NC],
    slide: bool,
) -> Evaluation {
    let kin = kinematics(model, q, qd);
    let mm = mass_matrix(model, &kin);
    let joints = joint_torques(model, q, qd);
    let contacts = contact_forces(model, &kin, anchors, slide);
    let f = generalized_forces(model, &kin, &joints, exo, push, &contacts);
    let qdd = solve(&mm, &f, model.params.trunk_fixed);
    Evaluation {
        kinematics: kin,
        mass_matrix: mm,
        joints,
        contacts,
        qdd,
    }
}

/// The stages of the pipeline that depend on the state alone, not on the exoskeleton torque:
/// kinematics, joint torques (passive, stops, back) and ground forces. The body computes them
/// early when a master reads outputs between steps, and the next step's first stage starts
/// from them ([`acceleration_from`]) instead of computing them again.
#[derive(Debug, Clone, Copy, PartialEq, Default)]
pub struct StateForces {
    pub kinematics: Kinematics,
    pub joints: JointTorques,
    pub contacts: [ContactForce; NC],
}

/// Stages 1, 3a and 3b at a state, sliding the friction anchors first if `slide`.
#[inline(always)]
pub fn state_forces(
    model: &BodyModel,
    q: &VectorQ,
    qd: &VectorQ,
    anchors: &mut [f64; NC],
    slide: bool,
) -> StateForces {
    let kinematics = kinematics(model, q, qd);
    let joints = joint_torques(model, q, qd);
    let contacts = contact_forces(model, &kinematics, anchors, slide);
    StateForces { kinematics, joints, contacts }
}

/// The rest of the pipeline from [`StateForces`]: mass matrix, generalised forces with the
/// exoskeleton torques `exo` and the trunk `push`, solve.
#[inline(always)]
pub fn acceleration_from(
    model: &BodyModel,
    forces: &StateForces,
    exo: &[f64; NJ],
    push: &[f64; 2],
) -> Option<VectorQ> {
    let kin = &forces.kinematics;
    let mm = mass_matrix(model, kin);
    let f = generalized_forces(model, kin, &forces.joints, exo, push, &forces.contacts);
    solve(&mm, &f, model.params.trunk_fixed)
}

/// The same pipeline as [`forward`] returning only the accelerations: the integrator's
/// derivative, with no bookkeeping kept.
#[inline(always)]
pub fn acceleration(
    model: &BodyModel,
    q: &VectorQ,
    qd: &VectorQ,
    exo: &[f64; NJ],
    push: &[f64; 2],
    anchors: &mut [f64; NC],
    slide: bool,
) -> Option<VectorQ> {
    acceleration_from(model, &state_forces(model, q, qd, anchors, slide), exo, push)
}
