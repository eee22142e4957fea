//! Passive moments against Table 1, stops, back servo, parameter validation.

use fmu_body::dynamics::{joint_torques, passive_torque, stop_torque, VectorQ};
use fmu_body::{BodyModel, BodyParams};

/// Eq. 1-2 written out with the Table 1 constants, independent of the crate's parameters.
fn table1_resisting_moment(joint: usize, theta: f64, omega: f64) -> f64 {
    let [m_min, m_max, p_min, p_max, b, t_min, t_max] = [
        [2.60, 8.70, 5.80, 1.30, 1.09, -0.38, 0.74],
        [3.10, 10.50, 5.90, 11.80, 3.17, -1.21, 0.10],
        [3.70, 9.30, 13.10, 15.40, 0.46, -0.84, 0.39],
    ][joint];
    -m_min * (-p_min * (theta - t_min)).exp() + m_max * (-p_max * (t_max - theta)).exp() + b * omega
}

#[test]
fn passive_torque_is_minus_table_1_moment() {
    let params = BodyParams::default();
    let model = BodyModel::new(params).unwrap();
    for joint in 0..3 {
        for theta in [-1.5, -1.0, -0.5, -0.2, 0.0, 0.2, 0.5] {
            for omega in [-2.0, 0.0, 3.0] {
                let expected = -table1_resisting_moment(joint, theta, omega);
                let scalar = passive_torque(params.passive.joint(joint), theta, omega);
                assert!((scalar - expected).abs() <= 1e-12 * expected.abs().max(1.0));
                // The vectorised path of the dynamics, on both legs.
                let mut q = VectorQ::zeros();
                let mut qd = VectorQ::zeros();
                q[3 + joint] = theta;
                q[6 + joint] = theta;
                qd[3 + joint] = omega;
                qd[6 + joint] = omega;
                let t = joint_torques(&model, &q, &qd);
                for j in [joint, joint + 3] {
                    assert!(
                        (t.passive[j] - expected).abs() <= 1e-12 * expected.abs().max(1.0),
                        "joint {j} θ {theta}"
                    );
                }
            }
        }
    }
}

#[test]
fn passive_torque_restores_toward_the_range_and_damps() {
    let p = BodyParams::default().passive;
    for joint in 0..3 {
        let c = p.joint(joint);
        // At θmin the applied torque pushes the joint back up (≈ +Mmin where the other
        // exponential has decayed: knee and ankle), at θmax back down.
        let low = passive_torque(c, c.theta_min, 0.0);
        let high = passive_torque(c, c.theta_max, 0.0);
        assert!(low > 0.0 && low <= c.m_min, "joint {joint}: {low}");
        assert!(high < 0.0 && high >= -c.m_max, "joint {joint}: {high}");
        if joint > 0 {
            assert!(
                (low - c.m_min).abs() < 0.05 * c.m_min && (high + c.m_max).abs() < 0.05 * c.m_max
            );
        }
        assert!(passive_torque(c, c.theta_min - 0.3, 0.0) > low);
        assert!(passive_torque(c, c.theta_max + 0.3, 0.0) < high);
        let mid = 0.5 * (c.theta_min + c.theta_max);
        assert!(passive_torque(c, mid, 1.0) < passive_torque(c, mid, 0.0));
    }
}

#[test]
fn stops_act_only_beyond_the_margin_and_never_pull() {
    let mut params = BodyParams::default();
    params.stops.enabled = true;
    let model = BodyModel::new(params).unwrap();
    let knee = params.passive.knee;
    let upper = knee.theta_max + params.stops.margin;
    let lower = knee.theta_min - params.stops.margin;
    assert_eq!(stop_torque(&model, &knee, upper - 1e-9, 5.0), 0.0);
    assert_eq!(stop_torque(&model, &knee, lower + 1e-9, -5.0), 0.0);
    // Continuous at the stop even when it is hit at speed.
    assert!(stop_torque(&model, &knee, upper + 1e-9, 5.0).abs() < 1e-4);
    let beyond = stop_torque(&model, &knee, upper + 0.05, 0.0);
    assert!((beyond + params.stops.stiffness * 0.05).abs() < 1e-9);
    assert!(stop_torque(&model, &knee, lower - 0.05, 0.0) > 0.0);
    // Leaving the stop fast: the damping may cancel the spring, never reverse it.
    assert_eq!(stop_torque(&model, &knee, upper + 0.05, -100.0), 0.0);
}

#[test]
fn back_servo_is_saturated() {
    let params = BodyParams::default();
    let model = BodyModel::new(params).unwrap();
    let mut q = VectorQ::zeros();
    q[2] = 1.0;
    let t = joint_torques(&model, &q, &VectorQ::zeros());
    assert_eq!(t.back, -params.back.max_torque);
    q[2] = 0.01;
    let t = joint_torques(&model, &q, &VectorQ::zeros());
    assert!((t.back + params.back.stiffness * 0.01).abs() < 1e-9);
}

#[test]
fn invalid_parameters_are_named() {
    let mut p = BodyParams::default();
    p.segments.thigh.mass = 0.0;
    assert_eq!(BodyModel::new(p).unwrap_err().name, "thigh.mass");
    let mut p = BodyParams::default();
    p.contact.restitution = 0.0;
    assert_eq!(BodyModel::new(p).unwrap_err().name, "contact.restitution");
    let mut p = BodyParams::default();
    p.passive.knee.theta_max = -2.0;
    assert_eq!(
        BodyModel::new(p).unwrap_err().name,
        "passive.knee.theta_max"
    );
    let mut p = BodyParams::default();
    p.solver.step = f64::NAN;
    assert_eq!(BodyModel::new(p).unwrap_err().name, "solver.step");
}
