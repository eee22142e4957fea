//! Integrator and energy behaviour: conservation without dissipative elements, monotone decay
//! with them, the accuracy target of SPEC 2.7 and the convergence order of each method, and
//! sub-stepping.

use fmu_body::{scenario, Body, BodyModel, BodyParams, Method};

fn body(params: BodyParams, s: &scenario::Scenario) -> Body {
    Body::new(BodyModel::new(params).unwrap(), 0.0, s.q0, s.qd0)
}

fn total_energy(b: &mut Body) -> f64 {
    let o = b.outputs();
    o.kinetic_energy + o.potential_energy
}

/// Passive moments, stops, contact and every damper off; the back spring stays (conservative,
/// its energy is counted) with a limit it never reaches.
fn conservative(mut p: BodyParams) -> BodyParams {
    p.passive.enabled = false;
    p.stops.enabled = false;
    p.ground_height = -100.0;
    p.back.damping = 0.0;
    p.back.max_torque = 1e9;
    p
}

/// Relative energy drift: the largest |E(t) − E(0)| over the run, relative to the largest
/// kinetic energy reached (the energy that actually moves between forms).
fn energy_drift(mut b: Body, h: f64, duration: f64) -> f64 {
    let e0 = total_energy(&mut b);
    let (mut worst, mut max_kinetic) = (0.0_f64, 0.0_f64);
    for _ in 0..(duration / h).round() as usize {
        b.step(h).unwrap();
        let o = b.outputs();
        worst = worst.max((o.kinetic_energy + o.potential_energy - e0).abs());
        max_kinetic = max_kinetic.max(o.kinetic_energy);
    }
    worst / max_kinetic
}

#[test]
fn energy_is_conserved_without_dissipation_trunk_fixed() {
    // The swing with everything dissipative off: a chaotic double-double pendulum for 10 s.
    let s = scenario::swing();
    let mut p = conservative(s.params);
    p.solver = fmu_body::params::SolverParams {
        method: Method::Rk4,
        step: 2.5e-4,
    };
    let drift = energy_drift(body(p, &s), 1e-3, 10.0);
    eprintln!("trunk fixed, RK4 0.25 ms, 10 s: relative energy drift {drift:.2e}");
    assert!(
        drift < 1e-6,
        "relative drift {drift:e} over 10 s with RK4 at 0.25 ms"
    );
}

#[test]
fn energy_is_conserved_without_dissipation_free_pelvis() {
    // Free fall with the legs and the trunk swinging: checks the pelvis coupling terms.
    let mut s = scenario::swing();
    s.qd0 = [0.3, 1.0, 0.5, 2.0, -1.0, 1.0, -2.0, 0.5, -1.0];
    let mut p = conservative(s.params);
    p.trunk_fixed = false;
    p.solver = fmu_body::params::SolverParams {
        method: Method::Rk4,
        step: 2.5e-4,
    };
    let drift = energy_drift(body(p, &s), 1e-3, 2.0);
    eprintln!("free pelvis, RK4 0.25 ms, 2 s: relative energy drift {drift:.2e}");
    assert!(drift < 1e-6, "relative drift {drift:e} over 2 s");
    // Over 10 s the fall's kinetic energy (350 kJ) would swamp the measure; without gravity
    // the body floats, the swinging limbs push the pelvis about, and the energy that moves
    // is the limbs' own (measured drift 3e-13).
    p.gravity = 0.0;
    let drift = energy_drift(body(p, &s), 1e-3, 10.0);
    eprintln!("free pelvis, no gravity, RK4 0.25 ms, 10 s: relative energy drift {drift:.2e}");
    assert!(drift < 1e-6, "relative drift {drift:e} over 10 s without gravity");
}

#[test]
fn energy_drift_converges_at_the_order_of_each_method() {
    let s = scenario::swing();
    for (method, order, h) in [(Method::Heun, 2.0, 2e-3), (Method::Rk4, 4.0, 8e-3)] {
        let run = |step: f64| {
            let mut p = conservative(s.params);
            p.solver = fmu_body::params::SolverParams { method, step };
            energy_drift(body(p, &s), 8e-3, 2.0)
        };
        let ratio = run(h) / run(h / 2.0);
        eprintln!(
            "{method:?}: drift at {h} s / drift at {} s = {ratio:.2}",
            h / 2.0
        );
        let expected = 2f64.powf(order);
        assert!(
            ratio > 0.6 * expected && ratio < 1.6 * expected,
            "{method:?}: halving the step divides the drift by {ratio}, expected ≈ {expected}"
        );
    }
}

#[test]
fn energy_never_increases_with_dissipation() {
    // Swing (passive damping), impact and slide (contact damping, friction), with stops on.
    for mut s in [scenario::swing(), scenario::impact(), scenario::slide()] {
        s.params.stops.enabled = true;
        let mut b = body(s.params, &s);
        let start = total_energy(&mut b);
        let (mut previous, mut total_rise) = (start, 0.0);
        let scale = start.abs().max(1.0);
        for i in 0..10_000 {
            b.step(1e-3).unwrap();
            let e = total_energy(&mut b);
            // Rounding only: the energy is a sum of terms of ~1 kJ, so a few ulps (2.3e-13 J
            // each) may appear as a rise. Measured: at most 1.4e-12 J in a step, 2e-10 J in all.
            assert!(
                e <= previous + 1e-12 * scale,
                "energy rose from {previous} to {e} J at step {i}"
            );
            total_rise += (e - previous).max(0.0);
            previous = e;
        }
        assert!(total_rise < 1e-9 * scale, "the rises add up to {total_rise} J");
        assert!(previous < start - 1.0, "10 s of damping must dissipate energy: {start} -> {previous} J");
    }
}

/// Joint angles every 10 ms over 5 s of the passive swing.
fn swing_angles(method: Method, step: f64) -> Vec<[f64; 7]> {
    let s = scenario::swing();
    let mut p = s.params;
    p.solver = fmu_body::params::SolverParams { method, step };
    let mut b = body(p, &s);
    (0..500)
        .map(|_| {
            b.step(1e-2).unwrap();
            std::array::from_fn(|j| b.state.q[2 + j])
        })
        .collect()
}

fn max_difference(a: &[[f64; 7]], b: &[[f64; 7]]) -> f64 {
    a.iter()
        .zip(b)
        .flat_map(|(x, y)| x.iter().zip(y).map(|(u, v)| (u - v).abs()))
        .fold(0.0, f64::max)
}

#[test]
fn default_solver_meets_the_swing_accuracy_target() {
    // SPEC 2.7: within 1e-3 rad of a converged reference over 5 s.
    let defaults = BodyParams::default().solver;
    let reference = swing_angles(Method::Rk4, 1e-4);
    // The reference itself is converged: halving its step changes nothing visible.
    let finer = swing_angles(Method::Rk4, 5e-5);
    assert!(max_difference(&reference, &finer) < 1e-9);
    let error = max_difference(&swing_angles(defaults.method, defaults.step), &reference);
    eprintln!(
        "swing, 5 s: default {:?} at {} s is within {error:.2e} rad of RK4 at 0.1 ms",
        defaults.method, defaults.step
    );
    assert!(error < 1e-3, "default solver error {error} rad");
    // Measured 1.55e-5 rad (Heun at 1 ms): a regression of ten times would still pass the
    // SPEC target, so hold the margin the README quotes.
    assert!(error < 1e-4, "default solver error {error} rad (was 1.55e-5)");
    // Semi-implicit Euler at 1 ms does not meet it: the default is not chosen by accident.
    let euler = max_difference(&swing_angles(Method::SemiImplicitEuler, 1e-3), &reference);
    assert!(euler > 1e-3, "semi-implicit Euler error {euler}");
}

#[test]
fn one_long_step_equals_many_short_ones() {
    for method in [Method::SemiImplicitEuler, Method::Heun, Method::Rk4] {
        let mut s = scenario::impact();
        s.params.solver.method = method;
        let mut long = body(s.params, &s);
        let mut short = body(s.params, &s);
        for _ in 0..50 {
            long.step(1e-2).unwrap();
            for _ in 0..10 {
                short.step(1e-3).unwrap();
            }
        }
        for i in 0..9 {
            assert!(
                (long.state.q[i] - short.state.q[i]).abs() < 1e-12,
                "{method:?} q[{i}]"
            );
            assert!(
                (long.state.qd[i] - short.state.qd[i]).abs() < 1e-12,
                "{method:?} qd[{i}]"
            );
        }
        assert!((long.state.time - short.state.time).abs() < 1e-12);
    }
}

#[test]
fn a_step_that_is_not_a_multiple_ends_with_a_partial_sub_step() {
    let s = scenario::swing();
    let mut whole = body(s.params, &s);
    let mut pieces = body(s.params, &s);
    whole.step(2.5e-3).unwrap();
    for h in [1e-3, 1e-3, 0.5e-3] {
        pieces.step(h).unwrap();
    }
    assert_eq!(whole.state.q, pieces.state.q);
    assert_eq!(whole.state.qd, pieces.state.qd);
    assert!((whole.state.time - 2.5e-3).abs() < 1e-15);
}

#[test]
fn a_non_finite_state_fails_the_step_and_keeps_the_last_good_state() {
    let s = scenario::swing();
    let mut b = body(s.params, &s);
    b.step(1e-3).unwrap();
    let good = b.state;
    b.torque[0] = f64::NAN;
    assert!(matches!(
        b.step(1e-3),
        Err(fmu_body::StepError::NonFinite { .. })
    ));
    assert_eq!(b.state, good);
    assert!(b.step(-1.0).is_err());
}

#[test]
fn the_vectorised_path_is_bit_identical_to_the_baseline() {
    for s in [scenario::impact(), scenario::standing()] {
        for method in [Method::Heun, Method::Rk4] {
            let mut p = s.params;
            p.solver.method = method;
            let mut dispatched = body(p, &s);
            let mut baseline = body(p, &s);
            for _ in 0..500 {
                dispatched.step(1e-3).unwrap();
                baseline.substep_baseline(1e-3);
            }
            assert_eq!(dispatched.state.q, baseline.state.q, "{method:?}");
            assert_eq!(dispatched.state.qd, baseline.state.qd, "{method:?}");
            assert_eq!(
                dispatched.state.anchors, baseline.state.anchors,
                "{method:?}"
            );
        }
    }
}

/// Reading outputs between steps keeps the state-only forces for the next step's first stage
/// (`Body::derived_outputs`); the trajectory must be the same, bit for bit, as without reads,
/// also with a torque that changes every step (it is not part of what is kept), a moved
/// ground, and steps of more than one sub-step.
#[test]
fn reading_outputs_between_steps_does_not_change_the_trajectory() {
    for s in [scenario::impact(), scenario::standing(), scenario::slide()] {
        for method in [Method::SemiImplicitEuler, Method::Heun, Method::Rk4] {
            let mut p = s.params;
            p.solver.method = method;
            let mut reading = body(p, &s);
            let mut silent = body(p, &s);
            let target: [f64; 6] = std::array::from_fn(|j| s.q0[3 + j]);
            for n in 0..600 {
                let out = reading.outputs();
                let torque = scenario::hold_posture(&out.angle, &out.velocity, &target);
                reading.torque = torque;
                silent.torque = torque;
                if n == 300 {
                    reading.set_ground_height(p.ground_height + 0.002);
                    silent.set_ground_height(p.ground_height + 0.002);
                }
                let h = if n % 7 == 0 { 2.5e-3 } else { 1e-3 };
                let (a, b) = (reading.step(h), silent.step(h));
                assert_eq!(a, b, "{method:?}, step {n}");
                if a.is_err() {
                    // Semi-implicit Euler with this PD diverges; a failed step restores the
                    // state before it, whose anchors the read had already slid.
                    break;
                }
                assert_eq!(reading.state, silent.state, "{method:?}, step {n}");
            }
        }
    }
}
