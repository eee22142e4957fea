//! The impedance law (SPEC 3.1, the report's Eq. 5).
//!
//! The exoskeleton acts on a joint like a spring-damper pulling it toward a moving reference:
//!
//! ```text
//! τ = −[k·(θ − θ_ref) + b·(θ̇ − θ̇_ref)]
//! ```
//!
//! The bracket is a *resisting* moment, as for the passive joint torques (SPEC 2.2); the torque
//! applied to the joint is its negative. Stiffness and damping are clamped at zero here, so
//! that no caller can turn the exoskeleton into an energy source that pushes away from the
//! reference (the failure of the report's implementation).

use serde::{Deserialize, Serialize};

/// The set-point of one joint at one instant.
#[derive(Debug, Clone, Copy, PartialEq, Default, Serialize, Deserialize)]
pub struct JointReference {
    /// Reference angle θ_ref (rad).
    pub theta_ref: f64,
    /// Reference angular velocity θ̇_ref (rad/s).
    pub theta_ref_rate: f64,
    /// Stiffness k (N·m/rad), ≥ 0 once built through [`JointReference::new`].
    pub stiffness: f64,
    /// Damping b (N·m·s/rad), ≥ 0 once built through [`JointReference::new`].
    pub damping: f64,
}

impl JointReference {
    /// A reference whose stiffness and damping are clamped at zero from below.
    pub fn new(theta_ref: f64, theta_ref_rate: f64, stiffness: f64, damping: f64) -> Self {
        Self {
            theta_ref,
            theta_ref_rate,
            stiffness: stiffness.max(0.0),
            damping: damping.max(0.0),
        }
    }

    /// Exoskeleton torque (N·m) applied to a joint at `angle` (rad) moving at `velocity` (rad/s).
    #[inline]
    pub fn torque(&self, angle: f64, velocity: f64) -> f64 {
        -(self.stiffness * (angle - self.theta_ref)
            + self.damping * (velocity - self.theta_ref_rate))
    }
}

#[cfg(test)]
mod tests {
    use super::*;

    #[test]
    fn torque_follows_the_impedance_law() {
        let reference = JointReference::new(0.2, -1.0, 80.0, 4.0);
        // θ above the reference and moving faster than it: both terms push back (negative).
        let torque = reference.torque(0.3, 0.5);
        assert!((torque - -(80.0 * 0.1 + 4.0 * 1.5)).abs() < 1e-12);
        // At the reference, nothing.
        assert_eq!(reference.torque(0.2, -1.0), 0.0);
        // Below the reference and slower: pushes forward.
        assert!(reference.torque(0.1, -2.0) > 0.0);
    }

    #[test]
    fn negative_gains_are_clamped() {
        let reference = JointReference::new(0.0, 0.0, -5.0, -1e-12);
        assert_eq!(reference.stiffness, 0.0);
        assert_eq!(reference.damping, 0.0);
        assert_eq!(reference.torque(1.0, 1.0), 0.0);
    }
}
