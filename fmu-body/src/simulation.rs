//! The mutable simulation data (MuJoCo's `mjData`) and the fixed-step integrator.

use nalgebra::{Vector2, Vector3};
use serde::{Deserialize, Serialize};

use crate::dynamics::{
    acceleration_from, back_energy, forward, kinematics, mass_matrix, state_forces, stop_energy,
    ContactForce, Evaluation, Kinematics, MassMatrix, StateForces, VectorQ,
};
use crate::model::{dof, BodyModel, NC, NJ, NQ};
use crate::fastmath::exp_n;
use crate::params::{Method, PassiveParams};

/// Why a step was refused. The body keeps the state it had before the step.
#[derive(Debug, Clone, PartialEq, thiserror::Error)]
pub enum StepError {
    #[error("step size {0} s is not finite and positive")]
    InvalidStepSize(f64),
    #[error("the state became non-finite or the mass matrix singular at t = {time} s")]
    NonFinite { time: f64 },
}

/// The integrated state: everything needed to continue a run (and so the FMU state).
#[derive(Debug, Clone, Copy, PartialEq, Serialize, Deserialize)]
pub struct BodyState {
    /// Simulation time (s).
    pub time: f64,
    /// Generalised coordinates, see [`crate::model::dof`] (m, rad).
    pub q: [f64; NQ],
    /// Generalised velocities (m/s, rad/s).
    pub qd: [f64; NQ],
    /// Friction anchor positions of heel_l, toe_l, heel_r, toe_r on the ground (m): x on flat
    /// ground, else the surface coordinate (distance along the ground's profile, see
    /// [`crate::contact::Ground`]).
    pub anchors: [f64; NC],
}

/// Values the FMU publishes, computed from the state by [`Body::outputs`].
///
/// `repr(C)` keeps the fields in this order in memory, so the angles and then the velocities
/// are one block of twelve values, which the FMI layer copies in one go for a master that
/// asks for them in that order.
#[derive(Debug, Clone, Copy, PartialEq, Default, Serialize, Deserialize)]
#[repr(C)]
pub struct Outputs {
    /// Leg joint angles (rad) and velocities (rad/s), hip_l … ankle_r.
    pub angle: [f64; NJ],
    pub velocity: [f64; NJ],
    /// Passive tissue torque per leg joint (N·m), the −T of SPEC 2.2.
    pub passive_torque: [f64; NJ],
    /// Pelvis (hip centre) position (m) and velocity (m/s).
    pub pelvis: [f64; 2],
    pub pelvis_velocity: [f64; 2],
    /// Back angle (rad).
    pub back_angle: f64,
    /// Whole-body centre of mass (m).
    pub com: [f64; 2],
    /// Ground reaction force on the left and right foot, (x, y) (N), as the mean over the last
    /// step: the impulse the integrator applied divided by the step's length, so that it obeys
    /// the momentum balance the trajectory does. Before the first step, [`Outputs::grf_instant`].
    pub grf: [[f64; 2]; 2],
    /// Heel and toe positions of the left and right foot (m).
    pub heel: [[f64; 2]; 2],
    pub toe: [[f64; 2]; 2],
    /// Kinetic energy (J).
    pub kinetic_energy: f64,
    /// Potential energy (J): gravity plus the elastic parts of the passive tissues, stops,
    /// back spring, ground springs (k·δ⁴/4) and friction bristles (½k_t·s²), each counted
    /// only while that element is enabled. Total energy never increases without input torque.
    pub potential_energy: f64,
    /// Ground reaction force on the left and right foot at the present state, (x, y) (N).
    pub grf_instant: [[f64; 2]; 2],
    /// Whole-body centre-of-mass velocity (m/s): the linear momentum over the total mass.
    pub com_velocity: [f64; 2],
    /// Total mass the dynamics carry (kg), the sum of the segment masses.
    pub total_mass: f64,
    /// Contact flags of heel_l, toe_l, heel_r, toe_r at the present state: 1 while the point's
    /// normal force is > 0, else 0 (Reals, so that a master exchanging Reals can wire them).
    pub contact: [f64; NC],
}

/// The derived outputs in two groups that need different parts of the dynamics pipeline
/// (see [`Body::derived_outputs`]); the plain state values are [`Body::state_outputs`].
#[derive(Debug, Clone, Copy, PartialEq, Eq)]
pub enum OutputGroup {
    /// Kinematics, joint and contact forces: centre of mass (position and velocity), heel and
    /// toe positions, ground reaction forces (step mean and instantaneous), contact flags,
    /// passive joint torques, total mass.
    Motion,
    /// Kinematics and mass matrix: kinetic and potential energy.
    Energy,
}

/// [`crate::dynamics::passive_energy`] of the six leg joints at `q`, with the twelve exponentials in one
/// vectorised batch ([`exp_n`], within 2 ulp of `f64::exp`).
fn passive_energies(passive: &PassiveParams, q: &[f64; NQ]) -> [f64; NJ] {
    let theta = |j: usize| q[dof::HIP_L + j];
    let mut args = [0.0; 2 * NJ];
    for j in 0..NJ {
        let c = passive.joint(j % 3);
        args[j] = -c.p_min * (theta(j) - c.theta_min);
        args[NJ + j] = -c.p_max * (c.theta_max - theta(j));
    }
    let e = exp_n(args);
    std::array::from_fn(|j| {
        let c = passive.joint(j % 3);
        let low = if c.p_min > 0.0 {
            c.m_min / c.p_min * e[j]
        } else {
            -c.m_min * (theta(j) - c.theta_min)
        };
        let high = if c.p_max > 0.0 {
            c.m_max / c.p_max * e[NJ + j]
        } else {
            c.m_max * (theta(j) - c.theta_max)
        };
        low + high
    })
}

/// The ground force on each foot (heel plus toe), (x, y) left then right (N).
#[inline(always)]
fn foot_forces(contacts: &[ContactForce; NC]) -> [f64; 4] {
    let [hl, tl, hr, tr] = contacts;
    [
        hl.tangential + tl.tangential,
        hl.normal + tl.normal,
        hr.tangential + tr.tangential,
        hr.normal + tr.normal,
    ]
}

/// `sum += add`, element-wise.
#[inline(always)]
fn add_to(sum: &mut [f64; 4], add: [f64; 4]) {
    for (s, a) in sum.iter_mut().zip(add) {
        *s += a;
    }
}

/// Whether every element is finite, without early exit so that the check vectorises (it runs
/// once per communication step over the whole state).
#[inline(always)]
fn all_finite<const N: usize>(values: &[f64; N]) -> bool {
    values.iter().fold(true, |finite, v| finite & v.is_finite())
}

/// Whether [`Body::substep`] takes the AVX2 path: when the CPU has it, unless the environment
/// variable `FMU_BODY_BASELINE` is set (for instruction counters such as valgrind 3.19, which
/// do not decode every AVX instruction; both paths give the same results).
#[cfg(target_arch = "x86_64")]
fn use_avx2() -> bool {
    static AVX2: std::sync::OnceLock<bool> = std::sync::OnceLock::new();
    *AVX2.get_or_init(|| {
        std::arch::is_x86_feature_detected!("avx2") && std::env::var_os("FMU_BODY_BASELINE").is_none()
    })
}

/// The body: constant model, integrated state and the exoskeleton torques held over a step.
#[derive(Debug, Clone, PartialEq, Serialize, Deserialize)]
pub struct Body {
    model: BodyModel,
    pub state: BodyState,
    /// Exoskeleton torque per leg joint (N·m), hip_l … ankle_r, held constant over a step.
    pub torque: [f64; NJ],
    /// External force at the trunk's centre of mass (N), world x forward and y up, held
    /// constant over a step; see [`crate::dynamics::generalized_forces`].
    pub push: [f64; 2],
    /// Mean ground force per foot over the last successful [`Body::step`], (x, y) (N): the
    /// stage forces weighted as the method weights the accelerations, summed over the
    /// sub-steps and divided by the step length. `None` before the first step. Part of the
    /// saved state, so that a restored body reports what it reported when saved.
    grf_step_mean: Option<[[f64; 2]; 2]>,
    /// The torque-independent part of the next step's first stage, kept when outputs were
    /// computed at the present state (not part of the body's value: not compared, not saved).
    #[serde(skip)]
    stage_one: StageOneCache,
}

/// [`StateForces`] at one state, keyed by the exact bits of that state (with the anchors
/// already slid), so that it is used only where it equals what the step would compute. The
/// forces have a place of their own and are computed where they stay: moving their ~500 bytes
/// into an `Option` cost three copies per read.
#[derive(Debug, Clone, Default)]
struct StageOneCache {
    /// The state `forces` were computed at; `None`: nothing kept.
    key: Option<BodyState>,
    forces: StateForces,
}

impl PartialEq for StageOneCache {
    /// A cache is not part of the value it speeds up.
    fn eq(&self, _: &Self) -> bool {
        true
    }
}

/// Whether two states have the same coordinates, velocities and anchors, bit for bit (so
/// that −0.0 and 0.0 differ, as they may in a sine).
fn same_bits(a: &BodyState, b: &BodyState) -> bool {
    let same = |x: &[f64], y: &[f64]| x.iter().zip(y).fold(true, |same, (u, v)| same & (u.to_bits() == v.to_bits()));
    same(&a.q, &b.q) & same(&a.qd, &b.qd) & same(&a.anchors, &b.anchors)
}

/// [`state_forces`] at `state` with the anchors slid (they are part of the state), written
/// into `forces`, on the same code path as [`Body::substep`] so that what is kept is exactly
/// what the step would compute.
fn slid_state_forces(model: &BodyModel, state: &mut BodyState, forces: &mut StateForces) {
    #[cfg(target_arch = "x86_64")]
    if use_avx2() {
        // SAFETY: the CPU supports AVX2, checked just above.
        return unsafe { slid_state_forces_avx2(model, state, forces) };
    }
    slid_state_forces_portable(model, state, forces)
}

#[cfg(target_arch = "x86_64")]
#[target_feature(enable = "avx2")]
fn slid_state_forces_avx2(model: &BodyModel, state: &mut BodyState, forces: &mut StateForces) {
    slid_state_forces_portable(model, state, forces)
}

#[inline(always)]
fn slid_state_forces_portable(model: &BodyModel, state: &mut BodyState, forces: &mut StateForces) {
    let q = VectorQ::from(state.q);
    let qd = VectorQ::from(state.qd);
    *forces = state_forces(model, &q, &qd, &mut state.anchors, true);
}

impl StageOneCache {
    /// The forces, if they were computed at `state`.
    fn at(&self, state: &BodyState) -> Option<&StateForces> {
        self.key.as_ref().filter(|key| same_bits(key, state)).map(|_| &self.forces)
    }
}

impl Body {
    /// A body at rest or moving at `qd`, at time `time`. With `trunk_fixed` the pelvis velocity
    /// is zeroed (the sliders are locked). Friction anchors start under their points.
    pub fn new(model: BodyModel, time: f64, q: [f64; NQ], mut qd: [f64; NQ]) -> Body {
        if model.params.trunk_fixed {
            qd[dof::PELVIS_X] = 0.0;
            qd[dof::PELVIS_Y] = 0.0;
        }
        let kin = kinematics(&model, &VectorQ::from(q), &VectorQ::from(qd));
        let mut anchors = [0.0; NC];
        for (i, a) in anchors.iter_mut().enumerate() {
            let p = kin.contact_position(i / 2, i % 2);
            *a = if model.ground.flat { p.x } else { model.ground.locate([p.x, p.y]).coordinate };
        }
        Body {
            model,
            state: BodyState {
                time,
                q,
                qd,
                anchors,
            },
            torque: [0.0; NJ],
            push: [0.0; 2],
            grf_step_mean: None,
            stage_one: StageOneCache::default(),
        }
    }

    /// The constant model.
    pub fn model(&self) -> &BodyModel {
        &self.model
    }

    /// Moves the ground to `height` (m), e.g. between steps (`ground.height` is tunable); a
    /// slope and a step move with it (the anchors' surface coordinates stay valid: a vertical
    /// shift changes no distance along the profile).
    pub fn set_ground_height(&mut self, height: f64) {
        if height.to_bits() != self.model.params.ground_height.to_bits() {
            self.model.params.ground_height = height;
            if !self.model.ground.flat {
                self.model.ground = crate::contact::Ground::new(&self.model.params);
            }
            self.stage_one = StageOneCache::default();
        }
    }

    /// Advances by a communication step `h` (s) of any size: whole internal steps of
    /// `solver.step` and, if `h` is not a multiple, one last shorter step. On failure the state
    /// before the call is kept.
    pub fn step(&mut self, h: f64) -> Result<(), StepError> {
        // `h·0 = 0` exactly when h is finite, and a NaN fails `> 0`: cheaper than
        // `is_finite` or `h < ∞`, which compile to an integer classification of the bits.
        if !((h > 0.0) & (h * 0.0 == 0.0)) {
            return Err(StepError::InvalidStepSize(h));
        }
        let saved = self.state;
        let dt = self.model.params.solver.step;
        // Whole steps, tolerant of h/dt landing a rounding error below an integer. The ratio
        // is positive, so truncation is the floor (without a libm call on the baseline path).
        let ratio = h / dt;
        let count = (ratio + 1e-9) as u64;
        let whole = count as f64;
        let rest = h - whole * dt;
        // The first stage may start from the forces kept when outputs were read at this state.
        let mut kept = self.stage_one.at(&self.state).is_some();
        let mut impulse = [0.0; 4];
        for _ in 0..count {
            add_to(&mut impulse, self.substep(dt, std::mem::take(&mut kept)));
        }
        if rest > 1e-9 * dt {
            add_to(&mut impulse, self.substep(rest, kept));
        }
        self.stage_one.key = None;
        self.state.time = saved.time + h;
        let s = &self.state;
        if all_finite(&s.q) & all_finite(&s.qd) & all_finite(&s.anchors) {
            let [lx, ly, rx, ry] = impulse.map(|i| i / h);
            self.grf_step_mean = Some([[lx, ly], [rx, ry]]);
            Ok(())
        } else {
            let time = self.state.time;
            self.state = saved;
            Err(StepError::NonFinite { time })
        }
    }

    /// One internal step of length `dt`, on the widest vector unit the CPU offers.
    ///
    /// The dynamics are compiled twice: for the x86-64 baseline (SSE2) and with AVX2, chosen at
    /// run time. AVX2 without FMA performs the same IEEE operations in the same order, only
    /// more of them per instruction (and without SSE's register copies), so both paths give
    /// bit-identical results (tested); the AVX2 one is faster.
    /// `kept`: start from the forces in `stage_one` (checked by the caller to be at this state).
    /// Returns the ground impulse of the step, see [`Body::substep_portable`].
    fn substep(&mut self, dt: f64, kept: bool) -> [f64; 4] {
        #[cfg(target_arch = "x86_64")]
        if use_avx2() {
            // SAFETY: the CPU supports AVX2, checked just above.
            return unsafe { self.substep_avx2(dt, kept) };
        }
        self.substep_portable(dt, kept)
    }

    /// [`Body::substep`] compiled with AVX2 enabled.
    #[cfg(target_arch = "x86_64")]
    #[target_feature(enable = "avx2")]
    fn substep_avx2(&mut self, dt: f64, kept: bool) -> [f64; 4] {
        self.substep_portable(dt, kept)
    }

    /// One internal step on the baseline instruction set, whatever the CPU (also the
    /// reference the AVX2 path is tested against).
    /// Returns the ground impulse per foot, (x, y) left then right (N·s).
    pub fn substep_baseline(&mut self, dt: f64) -> [f64; 4] {
        self.substep_portable(dt, false)
    }

    /// The integrator proper. The friction anchors slide at the start of the step (stage one)
    /// and are held through the stages, so the derivative is a smooth function of (q, q̇)
    /// within the step. A singular mass matrix yields NaN, caught by [`Body::step`].
    /// With `kept`, stage one starts from [`Body::stage_one`]: [`state_forces`] at the present
    /// state with the anchors slid, exactly what it would compute, so the result is the same
    /// bit for bit.
    ///
    /// Returns the ground impulse of the step per foot, (x, y) left then right (N·s): each
    /// stage's foot forces with the weight and length the method gives that stage's
    /// acceleration, so that it is the impulse the velocity update applied.
    #[inline(always)]
    fn substep_portable(&mut self, dt: f64, kept: bool) -> [f64; 4] {
        let stage_one = if kept { Some(&self.stage_one.forces) } else { None };
        let model = &self.model;
        let exo = &self.torque;
        let push = &self.push;
        let s = &mut self.state;
        let q = VectorQ::from(s.q);
        let qd = VectorQ::from(s.qd);
        // The derivative and the stage's foot forces: `acceleration` with the forces kept.
        #[inline(always)]
        fn derivative(
            model: &BodyModel,
            exo: &[f64; NJ],
            push: &[f64; 2],
            q: &VectorQ,
            qd: &VectorQ,
            anchors: &mut [f64; NC],
            slide: bool,
        ) -> (VectorQ, [f64; 4]) {
            let forces = state_forces(model, q, qd, anchors, slide);
            let a = acceleration_from(model, &forces, exo, push).unwrap_or(VectorQ::repeat(f64::NAN));
            (a, foot_forces(&forces.contacts))
        }
        // Stage one: slides the anchors (once per step) and evaluates at the present state.
        // A function, not a closure: a closure is compiled on its own without the AVX2
        // target feature of `substep_avx2` (as one, it ran on the baseline path: half the step).
        #[inline(always)]
        fn first_stage(
            model: &BodyModel,
            exo: &[f64; NJ],
            push: &[f64; 2],
            kept: Option<&StateForces>,
            q: &VectorQ,
            qd: &VectorQ,
            anchors: &mut [f64; NC],
        ) -> (VectorQ, [f64; 4]) {
            match kept {
                Some(forces) => (
                    acceleration_from(model, forces, exo, push).unwrap_or(VectorQ::repeat(f64::NAN)),
                    foot_forces(&forces.contacts),
                ),
                None => derivative(model, exo, push, q, qd, anchors, true),
            }
        }
        // Foot forces `f` weighted by `w` (stage weight times step length), summed.
        let weighted = |stages: &[([f64; 4], f64)]| -> [f64; 4] {
            std::array::from_fn(|i| stages.iter().map(|(f, w)| f[i] * w).sum())
        };
        let (q_new, qd_new, impulse) = match model.params.solver.method {
            Method::SemiImplicitEuler => {
                let (a, f) = first_stage(model, exo, push, stage_one, &q, &qd, &mut s.anchors);
                let qd1 = qd + a * dt;
                (q + qd1 * dt, qd1, weighted(&[(f, dt)]))
            }
            Method::Heun => {
                let (a1, f1) = first_stage(model, exo, push, stage_one, &q, &qd, &mut s.anchors);
                let (q2, qd2) = (q + qd * dt, qd + a1 * dt);
                let (a2, f2) = derivative(model, exo, push, &q2, &qd2, &mut s.anchors, false);
                let half = 0.5 * dt;
                (q + (qd + qd2) * half, qd + (a1 + a2) * half, weighted(&[(f1, half), (f2, half)]))
            }
            Method::Rk4 => {
                let half = 0.5 * dt;
                let (a1, f1) = first_stage(model, exo, push, stage_one, &q, &qd, &mut s.anchors);
                let (q2, qd2) = (q + qd * half, qd + a1 * half);
                let (a2, f2) = derivative(model, exo, push, &q2, &qd2, &mut s.anchors, false);
                let (q3, qd3) = (q + qd2 * half, qd + a2 * half);
                let (a3, f3) = derivative(model, exo, push, &q3, &qd3, &mut s.anchors, false);
                let (q4, qd4) = (q + qd3 * dt, qd + a3 * dt);
                let (a4, f4) = derivative(model, exo, push, &q4, &qd4, &mut s.anchors, false);
                let sixth = dt / 6.0;
                let third = 2.0 * sixth;
                (
                    q + (qd + (qd2 + qd3) * 2.0 + qd4) * sixth,
                    qd + (a1 + (a2 + a3) * 2.0 + a4) * sixth,
                    weighted(&[(f1, sixth), (f2, third), (f3, third), (f4, sixth)]),
                )
            }
        };
        s.q = q_new.into();
        s.qd = qd_new.into();
        s.time += dt;
        impulse
    }

    /// One pass of the pipeline at the present state (anchors slid to the friction limit, which
    /// is idempotent and what the next step would do first).
    pub fn evaluate(&mut self) -> Evaluation {
        let q = VectorQ::from(self.state.q);
        let qd = VectorQ::from(self.state.qd);
        forward(
            &self.model,
            &q,
            &qd,
            &self.torque,
            &self.push,
            &mut self.state.anchors,
            true,
        )
    }

    /// Kinetic energy `½ żᵀ M_z ż` (J).
    pub fn kinetic_energy(&self, eval: &Evaluation) -> f64 {
        self.kinetic_energy_of(&eval.mass_matrix)
    }

    /// `½ żᵀ M_z ż` over the arrow-shaped blocks of `mass_matrix` (no 9×9 product): pelvis
    /// `m|v|²`, trunk `I_t ω_t² + 2 ω_t M_Pt·v`, and per leg `ωᵀ D ω + 2 v·(M_Pφ ω)` with `ω`
    /// the absolute segment velocities `ż = T q̇`.
    fn kinetic_energy_of(&self, mass_matrix: &MassMatrix) -> f64 {
        let qd = &self.state.qd;
        let v = Vector2::new(qd[dof::PELVIS_X], qd[dof::PELVIS_Y]);
        let trunk_omega = qd[dof::BACK];
        let mut twice = mass_matrix.total_mass * v.norm_squared()
            + trunk_omega * (mass_matrix.trunk_inertia * trunk_omega + 2.0 * mass_matrix.trunk_coupling.dot(&v));
        for leg in 0..2 {
            let b = dof::leg(leg);
            let w1 = qd[b];
            let w2 = w1 + qd[b + 1];
            let omega = Vector3::new(w1, w2, w2 + qd[b + 2]);
            twice += omega.dot(&(mass_matrix.legs[leg] * omega))
                + 2.0 * v.dot(&(mass_matrix.leg_coupling[leg] * omega));
        }
        0.5 * twice
    }

    /// Potential energy (J), see [`Outputs::potential_energy`].
    pub fn potential_energy(&self, eval: &Evaluation) -> f64 {
        self.potential_energy_of(&eval.kinematics)
    }

    fn potential_energy_of(&self, kin: &Kinematics) -> f64 {
        let m = &self.model;
        let p = &m.params;
        let mut energy = p.gravity * m.total_mass * kin.center_of_mass(m).y;
        energy += back_energy(m, self.state.q[dof::BACK]);
        let passive = if p.passive.enabled {
            passive_energies(&p.passive, &self.state.q)
        } else {
            [0.0; NJ]
        };
        for (j, passive) in passive.iter().enumerate() {
            let constants = p.passive.joint(j % 3);
            let theta = self.state.q[dof::HIP_L + j];
            if p.passive.enabled {
                energy += passive;
            }
            if p.stops.enabled {
                energy += stop_energy(m, constants, theta);
            }
        }
        let c = &p.contact;
        for i in 0..NC {
            let pos = kin.contact_position(i / 2, i % 2);
            // The depth and surface coordinate the contact forces use.
            let (depth, coordinate) = if m.ground.flat {
                (p.ground_height - pos.y, pos.x)
            } else {
                let at = m.ground.locate([pos.x, pos.y]);
                (at.depth, at.coordinate)
            };
            if depth > 0.0 {
                let stretch = coordinate - self.state.anchors[i];
                energy += 0.25 * c.stiffness * depth.powi(4)
                    + 0.5 * c.tangential_stiffness * stretch * stretch;
            }
        }
        energy
    }

    /// Kinematics, joint and ground forces at the present state, with the friction anchors
    /// slid to the friction limit (idempotent, and what the next step does first) so that the
    /// ground forces and the friction springs' energy read from them are the ones the next
    /// step starts from. Kept in [`Body::stage_one`] for the next step's first stage (and further reads).
    fn keep_state_forces(&mut self) {
        if self.stage_one.at(&self.state).is_none() {
            let Body { model, state, stage_one, .. } = self;
            slid_state_forces(model, state, &mut stage_one.forces);
            stage_one.key = Some(*state);
        }
    }

    /// Copies the outputs that are plain state values (joint angles and velocities, pelvis,
    /// back) into `out`.
    pub fn state_outputs(&self, out: &mut Outputs) {
        let s = &self.state;
        out.angle.copy_from_slice(&s.q[dof::HIP_L..]);
        out.velocity.copy_from_slice(&s.qd[dof::HIP_L..]);
        out.pelvis = [s.q[dof::PELVIS_X], s.q[dof::PELVIS_Y]];
        out.pelvis_velocity = [s.qd[dof::PELVIS_X], s.qd[dof::PELVIS_Y]];
        out.back_angle = s.q[dof::BACK];
    }

    /// Computes one group of derived outputs into `out`, leaving the others untouched. Both
    /// groups start from the state-only stages (kinematics, joint and ground forces), which the
    /// next step's first stage reuses, so reading them costs little more than the group's own
    /// arithmetic (the energies add the mass matrix); none runs the solve. The values are
    /// bit-identical to those of [`Body::outputs`].
    pub fn derived_outputs(&mut self, group: OutputGroup, out: &mut Outputs) {
        self.keep_state_forces();
        self.derived_outputs_at(group, &self.stage_one.forces, out);
    }

    /// [`Body::derived_outputs`] from the kinematics and ground forces at the present state.
    fn derived_outputs_at(&self, group: OutputGroup, forces: &StateForces, out: &mut Outputs) {
        let (kin, contacts) = (&forces.kinematics, &forces.contacts);
        match group {
            OutputGroup::Motion => {
                out.passive_torque = forces.joints.passive;
                let com = kin.center_of_mass(&self.model);
                out.com = [com.x, com.y];
                for leg in 0..2 {
                    let heel = kin.contact_position(leg, 0);
                    let toe = kin.contact_position(leg, 1);
                    out.heel[leg] = [heel.x, heel.y];
                    out.toe[leg] = [toe.x, toe.y];
                }
                let [lx, ly, rx, ry] = foot_forces(contacts);
                out.grf_instant = [[lx, ly], [rx, ry]];
                out.contact = contacts.map(|c| if c.normal_force > 0.0 { 1.0 } else { 0.0 });
                out.grf = self.grf_step_mean.unwrap_or(out.grf_instant);
                let v = kin.momentum(&self.model) / self.model.total_mass;
                out.com_velocity = [v.x, v.y];
                out.total_mass = self.model.total_mass;
            }
            OutputGroup::Energy => {
                out.kinetic_energy = self.kinetic_energy_of(&mass_matrix(&self.model, kin));
                out.potential_energy = self.potential_energy_of(kin);
            }
        }
    }

    /// Every published value at the present state.
    pub fn outputs(&mut self) -> Outputs {
        let mut out = Outputs::default();
        self.state_outputs(&mut out);
        self.keep_state_forces();
        for group in [OutputGroup::Motion, OutputGroup::Energy] {
            self.derived_outputs_at(group, &self.stage_one.forces, &mut out);
        }
        out
    }
}
