//! # fmu-body: a 2D human wearing an exoskeleton, 9 degrees of freedom
//!
//! The physics core of `body.fmu` (SPEC 2), in plain Rust; it knows nothing of FMI.
//!
//! * Coordinates `q` ([`model::dof`]): pelvis x and y on two sliders (the pelvis is a frame
//!   that cannot rotate, massless but for an exoskeleton part), back (trunk pitch), and hip,
//!   knee, ankle of the left and right leg. x forward, y up, angles counter-clockwise seen from
//!   the subject's right: hip flexion (thigh forward) positive, knee flexion negative, ankle
//!   dorsiflexion positive; at all-zero angles the trunk is upright, the legs hang straight and
//!   the feet point forward.
//! * Forces: gravity, passive joint tissues (report Eq. 1-2, Table 1, applied as `−T`),
//!   switchable joint stops, the back's saturated PD servo, Hunt-Crossley ground contact at the
//!   heel and toe of each foot with elasto-plastic (stick-slip) friction (on flat ground or one
//!   with a slope, a step and a friction patch, [`contact::Ground`]), the exoskeleton's
//!   joint torques and an external push at the trunk's centre of mass. The exoskeleton's own
//!   masses ([`exo`], default 0) merge into the segments they are strapped to. Every force is a
//!   continuous function of the state: no impulses, no events.
//! * Split as in MuJoCo: the constant [`BodyModel`] (parameters and derived constants) and the
//!   mutable [`Body`] state; [`dynamics`] is the pipeline kinematics → mass matrix → forces →
//!   solve, [`Body::step`] the fixed-step integrator with sub-stepping.
//!
//! ```
//! use fmu_body::{scenario, Body, BodyModel};
//! let s = scenario::swing();
//! let model = BodyModel::new(s.params).unwrap();
//! let mut body = Body::new(model, 0.0, s.q0, s.qd0);
//! for _ in 0..100 {
//!     body.step(1e-3).unwrap();
//! }
//! assert!(body.state.q[3] > -std::f64::consts::FRAC_PI_4); // the left leg swings forward
//! ```

pub mod contact;
pub mod dynamics;
pub mod exo;
pub mod fastmath;
pub mod model;
pub mod params;
pub mod scenario;
pub mod simulation;
pub mod subject;

pub use model::{dof, BodyModel, JOINT_NAMES, NC, NJ, NQ};
pub use params::{BodyParams, Method, ParamError};
pub use simulation::{Body, BodyState, OutputGroup, Outputs, StepError};
