//! The ground forces the body reports (`Outputs::grf`, the mean over the last step) obey the
//! momentum balance of the trajectory: over a step, mean force × h = Δp + m·g·h, with p the
//! whole-body linear momentum (`Outputs::com_velocity` × `Outputs::total_mass`).

use fmu_body::{dof, scenario, Body, BodyModel, Method};

/// The standing posture released 2 cm above the ground, no exoskeleton torque: it falls for
/// about 60 ms, lands and bounces.
fn dropped(method: Method, solver_step: f64) -> Body {
    let s = scenario::standing();
    let mut params = s.params;
    params.solver.method = method;
    params.solver.step = solver_step;
    let mut q0 = s.q0;
    q0[dof::PELVIS_Y] += 0.02;
    Body::new(BodyModel::new(params).expect("valid parameters"), 0.0, q0, s.qd0)
}

fn momentum(body: &mut Body) -> [f64; 2] {
    let o = body.outputs();
    o.com_velocity.map(|v| v * o.total_mass)
}

/// For each communication step of `h` over the landing: the largest momentum defect
/// |F·h − (Δp + m g h)| over the steps, in units of the weight's impulse m g h, of the
/// reported step mean and of the force sampled at the step's start; and the largest step
/// mean (in body weights).
fn landing_defects(method: Method, solver_step: f64) -> (f64, f64, f64) {
    let h = 10e-3;
    let mut body = dropped(method, solver_step);
    let (m, g) = (body.model().total_mass, body.model().params.gravity);
    let (mut mean_defect, mut sampled_defect, mut peak) = (0.0_f64, 0.0_f64, 0.0_f64);
    for _ in 0..10 {
        let before = momentum(&mut body);
        let sampled = body.outputs().grf_instant;
        body.step(h).expect("the landing is a regular step");
        let after = momentum(&mut body);
        let mean = body.outputs().grf;
        for axis in 0..2 {
            let gravity = if axis == 1 { m * g * h } else { 0.0 };
            let change = after[axis] - before[axis] + gravity;
            let defect = |force: [[f64; 2]; 2]| ((force[0][axis] + force[1][axis]) * h - change).abs() / (m * g * h);
            mean_defect = mean_defect.max(defect(mean));
            sampled_defect = sampled_defect.max(defect(sampled));
        }
        peak = peak.max((mean[0][1] + mean[1][1]) / (m * g));
    }
    (mean_defect, sampled_defect, peak)
}

/// The step mean is the impulse of the integrator's own stages: its defect against the
/// momentum change is the method's truncation of p(q, q̇), which shrinks at the method's
/// order as the internal step halves (a stage weighted other than the velocity update
/// weights it would leave a first-order defect), down to 1e-12 of the weight's impulse for
/// RK4 at 0.125 ms. The
/// force sampled at the step's start misses by half the weight's impulse.
#[test]
fn step_mean_force_is_the_momentum_change_over_the_step() {
    // (method, smallest ratio of the defects at dt and dt/2, largest defect at 1 ms).
    // Measured: Euler 2.0 and 6.8e-5, Heun 4.2 and 3.6e-8, RK4 14.7 and 3.7e-9.
    for (method, ratio, coarse) in [(Method::SemiImplicitEuler, 1.8, 1e-4), (Method::Heun, 3.5, 1e-7), (Method::Rk4, 12.0, 1e-8)] {
        let defects: Vec<(f64, f64, f64)> = [1e-3, 0.5e-3, 0.25e-3, 0.125e-3].iter().map(|&dt| landing_defects(method, dt)).collect();
        eprintln!("{method:?}: (step-mean defect, sampled defect, peak force in body weights) at dt = 1, 0.5, 0.25, 0.125 ms: {defects:?}");
        for &(mean, sampled, peak) in &defects {
            assert!(peak > 2.0, "{method:?}: the landing loads the feet ({peak} body weights)");
            assert!(sampled > 0.2, "{method:?}: the sampled force misses ({sampled})");
            assert!(mean < 1e-3 * sampled, "{method:?}: {defects:?}");
        }
        assert!(defects[0].0 < coarse, "{method:?}: {defects:?}");
        for pair in defects.windows(2) {
            let observed = pair[0].0 / pair[1].0;
            assert!(observed > ratio, "{method:?}: defect ratio {observed} (expected over {ratio}): {defects:?}");
        }
    }
    let (rk4_fine, _, _) = landing_defects(Method::Rk4, 0.125e-3);
    // Measured 1.1e-12: still RK4's truncation, a few hundred times rounding.
    assert!(rk4_fine < 3e-12, "RK4 at 0.125 ms: {rk4_fine:e} of the weight's impulse");
}

/// A communication step of several sub-steps and a last partial one: the mean is over the
/// whole step (the impulse over h), not the last sub-step's.
#[test]
fn step_mean_covers_every_sub_step_of_a_long_step() {
    let h = 7.5e-3; // seven whole 1 ms sub-steps and a half one
    let mut long = dropped(Method::Heun, 1e-3);
    for _ in 0..8 {
        long.step(h).expect("step");
    }
    let mut short = long.clone();
    let (before, m, g) = (momentum(&mut long), long.model().total_mass, long.model().params.gravity);
    long.step(h).expect("step");
    let after = momentum(&mut long);
    let mean = long.outputs().grf;
    let weight = (mean[0][1] + mean[1][1]) / (m * g);
    assert!(weight > 1.5, "landing: {weight} body weights");
    let defect = ((mean[0][1] + mean[1][1]) * h - (after[1] - before[1] + m * g * h)).abs() / (m * g * h);
    assert!(defect < 1e-7, "{defect:e}");
    // The same interval in 1 ms steps and a 0.5 ms one: their means, weighted by length, are
    // the long step's mean, and the trajectory is the same.
    let mut impulse = [0.0; 2];
    for step in [1e-3; 7].iter().chain(&[0.5e-3]) {
        short.step(*step).expect("step");
        let o = short.outputs();
        for (sum, force) in impulse.iter_mut().zip(&o.grf) {
            *sum += force[1] * step;
        }
    }
    for leg in 0..2 {
        let relative = (impulse[leg] / h - mean[leg][1]).abs() / (m * g);
        assert!(relative < 1e-9, "leg {leg}: {relative:e}");
    }
}

/// Before the first step there is no step to average over: the reported force is the
/// instantaneous one. A failed step keeps the state and the mean of the last good step.
#[test]
fn before_the_first_step_the_mean_is_the_instantaneous_force() {
    let s = scenario::standing();
    let mut body = Body::new(BodyModel::new(s.params).expect("valid"), 0.0, s.q0, s.qd0);
    let first = body.outputs();
    assert_eq!(first.grf, first.grf_instant);
    assert!(first.grf[0][1] + first.grf[1][1] > 100.0, "standing on the ground");
    body.step(1e-3).expect("step");
    let after = body.outputs();
    assert_ne!(after.grf, after.grf_instant, "the mean of the step is not the end point's force");
    let good = body.clone();
    body.torque[0] = f64::NAN;
    assert!(body.step(1e-3).is_err());
    body.torque = good.torque;
    assert_eq!(body, good, "the failed step changed nothing");
    assert_eq!(body.outputs().grf, after.grf);
    // A copy (an FMU state is one) reports the same mean and continues bit for bit; a copy
    // without the mean would report the instantaneous force.
    let mut restored = good.clone();
    assert_eq!(restored.outputs(), body.outputs());
    restored.step(1e-3).expect("step");
    body.step(1e-3).expect("step");
    assert_eq!(restored, body);
    assert_eq!(restored.outputs(), body.outputs());
}

/// `com_velocity` is the time derivative of `com`: against a central difference of the
/// positions along a fine RK4 run of a body falling with its joints moving (error O(h²)).
#[test]
fn centre_of_mass_velocity_is_the_derivative_of_its_position() {
    let mut body = dropped(Method::Rk4, 1e-5);
    body.state.q[dof::PELVIS_Y] += 0.3; // in the air all the way
    for (j, w) in [1.0, -2.0, 1.5, -0.5, 2.5, -1.0].iter().enumerate() {
        body.state.qd[dof::HIP_L + j] = *w;
    }
    body.state.qd[dof::BACK] = 0.7;
    body.state.qd[dof::PELVIS_X] = 0.4;
    let h = 1e-4;
    let mut com = Vec::new();
    let mut velocity = Vec::new();
    for _ in 0..200 {
        let o = body.outputs();
        assert_eq!(o.grf_instant, [[0.0; 2]; 2], "in the air");
        com.push(o.com);
        velocity.push(o.com_velocity);
        body.step(h).expect("step");
    }
    let mut worst = 0.0_f64;
    for k in 1..com.len() - 1 {
        for axis in 0..2 {
            let difference = (com[k + 1][axis] - com[k - 1][axis]) / (2.0 * h);
            worst = worst.max((difference - velocity[k][axis]).abs());
        }
    }
    let speed = velocity.iter().map(|v| v[0].hypot(v[1])).fold(0.0, f64::max);
    assert!(speed > 0.3, "{speed}");
    assert!(worst < 1e-6, "largest difference {worst:e} m/s");
}
