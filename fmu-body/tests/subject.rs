//! Subjects of other sizes (`fmu_body::subject`): with Winter's proportions a leg of height h
//! is the default leg with lengths × h/1.80 m, masses × m/75 kg and inertias × m·L², a compound
//! pendulum whose motion is the default one on a time axis stretched by √(h / 1.80 m), whatever
//! the mass. So, released from the same angles with the trunk fixed, contact and stops off, the
//! subject's joint angles at t·√(h/1.80) are the default subject's at t. With the integrator
//! step stretched the same way the two discrete runs are the same map in exact arithmetic, so
//! they differ by rounding only.

use fmu_body::subject::Subject;
use fmu_body::{dof, scenario, Body, BodyModel, NJ};

/// The subjects compared with the default one: the extremes of the range and two between.
const SUBJECTS: [(f64, f64); 4] = [(1.55, 50.0), (2.00, 110.0), (1.40, 150.0), (2.10, 35.0)];

/// Joint angles and velocities of the swing of `subject` released from ±45°, trunk fixed, stops
/// and contact off, passive moments `passive` (scaled to the subject), every `step · √(h/1.8)`
/// for `steps` steps.
fn swing(subject: Subject, passive: bool, step: f64, steps: usize) -> Vec<([f64; NJ], [f64; NJ])> {
    let s = scenario::swing();
    let mut params = s.params;
    let derived = subject.derived();
    params.segments = derived.segments;
    params.passive = derived.passive;
    params.passive.enabled = passive;
    params.stops.enabled = false;
    params.contact.stiffness = 0.0;
    params.ground_height = -100.0;
    assert!(params.trunk_fixed);
    let h = step * subject.time_ratio();
    params.solver.step = h;
    let mut body = Body::new(BodyModel::new(params).expect("valid parameters"), 0.0, s.q0, s.qd0);
    (0..steps)
        .map(|_| {
            body.step(h).expect("a regular step");
            assert_eq!(body.state.q[dof::BACK], 0.0, "the upright trunk stays");
            (
                std::array::from_fn(|j| body.state.q[dof::HIP_L + j]),
                std::array::from_fn(|j| body.state.qd[dof::HIP_L + j]),
            )
        })
        .collect()
}

/// Largest angle difference (rad) and largest relative velocity difference (velocities × the
/// time ratio) between `subject`'s stretched swing and the default one.
fn stretch_error(subject: Subject, passive: bool, seconds: f64) -> (f64, f64) {
    let step = 1e-3;
    let steps = (seconds / step) as usize;
    let reference = swing(Subject::default(), passive, step, steps);
    let scaled = swing(subject, passive, step, steps);
    let ratio = subject.time_ratio();
    let (mut angle, mut velocity) = (0.0_f64, 0.0_f64);
    for ((q0, v0), (q, v)) in reference.iter().zip(&scaled) {
        for j in 0..NJ {
            angle = angle.max((q[j] - q0[j]).abs());
            velocity = velocity.max((v[j] * ratio - v0[j]).abs());
        }
    }
    (angle, velocity)
}

/// The passive swing (passive moments, stops and contact off) of every subject is the default
/// subject's on a time axis stretched by √(h / 1.80 m), to 1e-6 rad over 3 s (measured: about
/// 1e-12 rad, rounding grown by the undamped triple pendulum).
#[test]
fn a_subjects_free_swing_is_the_default_one_stretched_in_time() {
    for (h, m) in SUBJECTS {
        let (angle, velocity) = stretch_error(Subject::new(h, m).unwrap(), false, 3.0);
        eprintln!("free swing, {h} m, {m} kg: angle {angle:.2e} rad, velocity × √(h/1.8) {velocity:.2e} rad/s");
        assert!(angle < 1e-6, "{h} m, {m} kg: {angle} rad");
        assert!(velocity < 1e-5, "{h} m, {m} kg: {velocity} rad/s");
    }
}

/// The passive moments scaled by the documented rule (moments × m·L, damping × m·L^1.5, the
/// angles and exponents as they are) keep the similarity: with them on, the swing is the
/// default one stretched in time too. A moment scaled otherwise (here: left at Table 1's values
/// for a heavier, taller subject) does not.
#[test]
fn the_passive_moment_rule_keeps_the_swing_similar() {
    for (h, m) in SUBJECTS {
        let (angle, _) = stretch_error(Subject::new(h, m).unwrap(), true, 5.0);
        eprintln!("damped swing, {h} m, {m} kg: angle {angle:.2e} rad");
        assert!(angle < 1e-6, "{h} m, {m} kg: {angle} rad");
    }
    // The control: Table 1 unscaled on a 2 m, 110 kg subject is a different swing.
    let subject = Subject::new(2.0, 110.0).unwrap();
    let s = scenario::swing();
    let mut params = s.params;
    params.segments = subject.segments();
    params.stops.enabled = false;
    let h = 1e-3 * subject.time_ratio();
    params.solver.step = h;
    let mut body = Body::new(BodyModel::new(params).unwrap(), 0.0, s.q0, s.qd0);
    let reference = swing(Subject::default(), true, 1e-3, 2000);
    let mut worst = 0.0_f64;
    for (q0, _) in &reference {
        body.step(h).unwrap();
        worst = worst.max((body.state.q[dof::HIP_L] - q0[0]).abs());
    }
    assert!(worst > 1e-2, "unscaled passive moments change the swing: {worst} rad");
}

/// The default subject set explicitly is the default body, bit for bit, and so is its
/// standing start.
#[test]
fn the_default_subject_changes_nothing() {
    let explicit = Subject::new(1.80, 75.0).unwrap();
    let derived = explicit.derived();
    let defaults = fmu_body::BodyParams::default();
    assert_eq!((derived.segments, derived.passive), (defaults.segments, defaults.passive));
    let (a, b) = (scenario::standing(), scenario::standing_subject(explicit));
    assert_eq!((a.params, a.q0, a.qd0), (b.params, b.q0, b.qd0));
    assert_eq!(a.q0[dof::PELVIS_Y].to_bits(), b.q0[dof::PELVIS_Y].to_bits());
}

/// The standing start of every subject has both feet flat with heel and toe at the contact
/// depth that carries its weight, so its pelvis height scales with its legs.
#[test]
fn a_subjects_standing_start_puts_the_feet_flat_on_the_ground() {
    for (h, m) in SUBJECTS.into_iter().chain([(1.80, 75.0)]) {
        let subject = Subject::new(h, m).unwrap();
        let s = scenario::standing_subject(subject);
        let p = s.params;
        let seg = p.segments;
        let weight = p.gravity * (seg.trunk.mass + 2.0 * (seg.thigh.mass + seg.shank.mass + seg.foot.mass));
        let depth = (weight / 4.0 / p.contact.stiffness).cbrt();
        let mut body = Body::new(BodyModel::new(p).unwrap(), 0.0, s.q0, s.qd0);
        let o = body.outputs();
        for leg in 0..2 {
            for point in [o.heel[leg], o.toe[leg]] {
                assert!((point[1] - (p.ground_height - depth)).abs() < 1e-12, "{h} m: {point:?}");
            }
        }
        // Leg length × cos 0.06 plus the ankle height above the sole.
        let expected = (seg.thigh.length + seg.shank.length) * 0.06_f64.cos() - seg.foot.heel_y - depth;
        assert!((s.q0[dof::PELVIS_Y] - expected).abs() < 1e-12);
        let default_legs = scenario::standing().params.segments;
        let ratio = (seg.thigh.length + seg.shank.length) / (default_legs.thigh.length + default_legs.shank.length);
        assert!((ratio - h / 1.8).abs() < 1e-12, "legs scale with height");
    }
}

/// A height or mass outside the adult range is refused, naming the value; nothing is built.
#[test]
fn a_subject_outside_the_range_is_refused() {
    for (h, m, text) in [
        (1.2, 75.0, "subject.height = 1.2: must be in [1.4, 2.1] m"),
        (2.3, 75.0, "subject.height = 2.3: must be in [1.4, 2.1] m"),
        (1.8, 20.0, "subject.mass = 20: must be in [35, 150] kg"),
        (1.8, 200.0, "subject.mass = 200: must be in [35, 150] kg"),
    ] {
        let error = Subject::new(h, m).unwrap_err().to_string();
        assert!(error.starts_with(text), "{error}");
    }
}
