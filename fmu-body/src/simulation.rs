//! The mutable simulation data (MuJoCo's `mjData`) and the fixed-step integrator.

use serde::{Deserialize, Serialize};

use crate::dynamics::{
    acceleration, back_energy, forward, kinematics, passive_energy, stop_energy, Evaluation,
    VectorQ,
};
use crate::model::{dof, BodyModel, NC, NJ, NQ};
use crate::params::Method;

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
    /// Friction anchor x positions of heel_l, toe_l, heel_r, toe_r on the ground (m).
    pub anchors: [f64; NC],
}

/// Values the FMU publishes, computed from the state by [`Body::outputs`].
#[derive(Debug, Clone, Copy, PartialEq, Default, Serialize, Deserialize)]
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
    /// Ground reaction force on the left and right foot, (x, y) (N).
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
}

/// The body: constant model, integrated state and the exoskeleton torques held over a step.
#[derive(Debug, Clone, PartialEq, Serialize, Deserialize)]
pub struct Body {
    pub model: BodyModel,
    pub state: BodyState,
    /// Exoskeleton torque per leg joint (N·m), hip_l … ankle_r, held constant over a step.
    pub torque: [f64; NJ],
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
            *a = kin.contact_position(i / 2, i % 2).x;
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
        }
    }

    /// Advances by a communication step `h` (s) of any size: whole internal steps of
    /// `solver.step` and, if `h` is not a multiple, one last shorter step. On failure the state
    /// before the call is kept.
    pub fn step(&mut self, h: f64) -> Result<(), StepError> {
        if !(h.is_finite() && h > 0.0) {
            return Err(StepError::InvalidStepSize(h));
        }
        let saved = self.state;
        let dt = self.model.params.solver.step;
        // Whole steps, tolerant of h/dt landing a rounding error below an integer.
        let ratio = h / dt;
        let whole = (ratio + 1e-9).floor();
        let rest = h - whole * dt;
        let count = whole as u64;
        for _ in 0..count {
            self.substep(dt);
        }
        if rest > 1e-9 * dt {
            self.substep(rest);
        }
        self.state.time = saved.time + h;
        if self
            .state
            .q
            .iter()
            .chain(self.state.qd.iter())
            .chain(self.state.anchors.iter())
            .all(|v| v.is_finite())
        {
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
    fn substep(&mut self, dt: f64) {
        #[cfg(target_arch = "x86_64")]
        if std::arch::is_x86_feature_detected!("avx2") {
            // SAFETY: the CPU supports AVX2, checked just above.
            unsafe { self.substep_avx2(dt) };
            return;
        }
        self.substep_portable(dt);
    }

    /// [`Body::substep`] compiled with AVX2 enabled.
    #[cfg(target_arch = "x86_64")]
    #[target_feature(enable = "avx2")]
    fn substep_avx2(&mut self, dt: f64) {
        self.substep_portable(dt);
    }

    /// One internal step on the baseline instruction set, whatever the CPU (also the
    /// reference the AVX2 path is tested against).
    pub fn substep_baseline(&mut self, dt: f64) {
        self.substep_portable(dt);
    }

    /// The integrator proper. The friction anchors slide at the start of the step (stage one)
    /// and are held through the stages, so the derivative is a smooth function of (q, q̇)
    /// within the step. A singular mass matrix yields NaN, caught by [`Body::step`].
    #[inline(always)]
    fn substep_portable(&mut self, dt: f64) {
        let model = &self.model;
        let exo = &self.torque;
        let s = &mut self.state;
        let q = VectorQ::from(s.q);
        let qd = VectorQ::from(s.qd);
        #[inline(always)]
        fn derivative(
            model: &BodyModel,
            exo: &[f64; NJ],
            q: &VectorQ,
            qd: &VectorQ,
            anchors: &mut [f64; NC],
            slide: bool,
        ) -> VectorQ {
            acceleration(model, q, qd, exo, anchors, slide).unwrap_or(VectorQ::repeat(f64::NAN))
        }
        let (q_new, qd_new) = match model.params.solver.method {
            Method::SemiImplicitEuler => {
                let a = derivative(model, exo, &q, &qd, &mut s.anchors, true);
                let qd1 = qd + a * dt;
                (q + qd1 * dt, qd1)
            }
            Method::Heun => {
                let a1 = derivative(model, exo, &q, &qd, &mut s.anchors, true);
                let (q2, qd2) = (q + qd * dt, qd + a1 * dt);
                let a2 = derivative(model, exo, &q2, &qd2, &mut s.anchors, false);
                (q + (qd + qd2) * (0.5 * dt), qd + (a1 + a2) * (0.5 * dt))
            }
            Method::Rk4 => {
                let half = 0.5 * dt;
                let a1 = derivative(model, exo, &q, &qd, &mut s.anchors, true);
                let (q2, qd2) = (q + qd * half, qd + a1 * half);
                let a2 = derivative(model, exo, &q2, &qd2, &mut s.anchors, false);
                let (q3, qd3) = (q + qd2 * half, qd + a2 * half);
                let a3 = derivative(model, exo, &q3, &qd3, &mut s.anchors, false);
                let (q4, qd4) = (q + qd3 * dt, qd + a3 * dt);
                let a4 = derivative(model, exo, &q4, &qd4, &mut s.anchors, false);
                let sixth = dt / 6.0;
                (
                    q + (qd + (qd2 + qd3) * 2.0 + qd4) * sixth,
                    qd + (a1 + (a2 + a3) * 2.0 + a4) * sixth,
                )
            }
        };
        s.q = q_new.into();
        s.qd = qd_new.into();
        s.time += dt;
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
            &mut self.state.anchors,
            true,
        )
    }

    /// Kinetic energy `½ żᵀ M_z ż` (J).
    pub fn kinetic_energy(&self, eval: &Evaluation) -> f64 {
        let t = crate::dynamics::absolute_from_joint();
        let zd = t * VectorQ::from(self.state.qd);
        0.5 * zd.dot(&(eval.mass_matrix.absolute() * zd))
    }

    /// Potential energy (J), see [`Outputs::potential_energy`].
    pub fn potential_energy(&self, eval: &Evaluation) -> f64 {
        let m = &self.model;
        let p = &m.params;
        let kin = &eval.kinematics;
        let mut energy = p.gravity * m.total_mass * kin.center_of_mass(m).y;
        energy += back_energy(m, self.state.q[dof::BACK]);
        for j in 0..NJ {
            let constants = p.passive.joint(j % 3);
            let theta = self.state.q[dof::HIP_L + j];
            if p.passive.enabled {
                energy += passive_energy(constants, theta);
            }
            if p.stops.enabled {
                energy += stop_energy(m, constants, theta);
            }
        }
        let c = &p.contact;
        for i in 0..NC {
            let pos = kin.contact_position(i / 2, i % 2);
            let depth = p.ground_height - pos.y;
            if depth > 0.0 {
                let stretch = pos.x - self.state.anchors[i];
                energy += 0.25 * c.stiffness * depth.powi(4)
                    + 0.5 * c.tangential_stiffness * stretch * stretch;
            }
        }
        energy
    }

    /// Every published value at the present state.
    pub fn outputs(&mut self) -> Outputs {
        let eval = self.evaluate();
        let kin = &eval.kinematics;
        let s = &self.state;
        let mut out = Outputs {
            pelvis: [s.q[dof::PELVIS_X], s.q[dof::PELVIS_Y]],
            pelvis_velocity: [s.qd[dof::PELVIS_X], s.qd[dof::PELVIS_Y]],
            back_angle: s.q[dof::BACK],
            passive_torque: eval.joints.passive,
            ..Default::default()
        };
        out.angle.copy_from_slice(&s.q[dof::HIP_L..]);
        out.velocity.copy_from_slice(&s.qd[dof::HIP_L..]);
        let com = kin.center_of_mass(&self.model);
        out.com = [com.x, com.y];
        for leg in 0..2 {
            let heel = kin.contact_position(leg, 0);
            let toe = kin.contact_position(leg, 1);
            out.heel[leg] = [heel.x, heel.y];
            out.toe[leg] = [toe.x, toe.y];
            let (a, b) = (&eval.contacts[2 * leg], &eval.contacts[2 * leg + 1]);
            out.grf[leg] = [a.tangential + b.tangential, a.normal + b.normal];
        }
        out.kinetic_energy = self.kinetic_energy(&eval);
        out.potential_energy = self.potential_energy(&eval);
        out
    }
}
