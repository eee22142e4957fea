//! The exoskeleton's own masses (`BodyParams::exo`, issue #22): at zero the trajectories are
//! bit for bit those from before the parameters existed; with masses on, off-axis centres of
//! mass included, the derived dynamics conserve energy and momentum; bad values are refused
//! with the value named.

use fmu_body::exo::{ExoParams, ExoSegment};
use fmu_body::{dof, scenario, Body, BodyModel, BodyParams, Method};

/// FNV-1a over the bits of `values`: a fingerprint of a trajectory.
fn fingerprint(hash: &mut u64, values: &[f64]) {
    for v in values {
        for byte in v.to_bits().to_le_bytes() {
            *hash ^= u64::from(byte);
            *hash = hash.wrapping_mul(0x100000001b3);
        }
    }
}

/// The loop of `tests/push.rs`: 3 s in 1 ms steps, the state fingerprinted every 100 steps,
/// the standing posture held by the PD law for 1.5 s, then released.
fn trajectory(s: &scenario::Scenario, params: BodyParams) -> u64 {
    let mut body = Body::new(BodyModel::new(params).expect("valid parameters"), 0.0, s.q0, s.qd0);
    let target: [f64; 6] = std::array::from_fn(|j| s.q0[3 + j]);
    let mut hash = 0xcbf29ce484222325;
    for i in 0..3000 {
        body.torque = if !params.trunk_fixed && i < 1500 {
            let angle: [f64; 6] = std::array::from_fn(|j| body.state.q[3 + j]);
            let velocity: [f64; 6] = std::array::from_fn(|j| body.state.qd[3 + j]);
            scenario::hold_posture(&angle, &velocity, &target)
        } else {
            [0.0; 6]
        };
        body.step(1e-3).expect("a regular step");
        if i % 100 == 99 {
            fingerprint(&mut hash, &body.state.q);
            fingerprint(&mut hash, &body.state.qd);
        }
    }
    hash
}

fn part(mass: f64, com_x: f64, com_y: f64, inertia: f64) -> ExoSegment {
    ExoSegment { mass, com_x, com_y, inertia }
}

/// Every part heavy and off its segment's axis (backpack behind and above the hip).
fn heavy() -> ExoParams {
    ExoParams {
        pelvis: part(9.0, -0.15, 0.25, 0.5),
        thigh: part(2.5, 0.06, -0.2, 0.04),
        shank: part(1.8, -0.04, -0.22, 0.03),
        foot: part(0.9, 0.05, -0.03, 0.004),
    }
}

/// The fingerprints of `tests/push.rs` (taken at commit ba198e6, before the exoskeleton had
/// a mass): the default, and zero masses with centres of mass set, or as −0.0, change no bit.
#[test]
fn zero_exoskeleton_masses_leave_the_trajectories_as_they_were() {
    let cases = [
        (scenario::standing(), Method::Heun, 0x591a72d84d2c7a03_u64),
        (scenario::standing(), Method::Rk4, 0x1bca7757a1c2c85a),
        (scenario::impact(), Method::Heun, 0x1a466092fea4b905),
        (scenario::slide(), Method::Rk4, 0xf290c8214622e5f9),
    ];
    let placed = part(0.0, 0.05, -0.1, 0.0);
    let negative = part(-0.0, 0.0, 0.0, -0.0);
    for (s, method, before) in cases {
        let mut params = s.params;
        params.solver.method = method;
        assert_eq!(trajectory(&s, params), before, "{method:?}: default exoskeleton");
        for zero in [placed, negative] {
            params.exo = ExoParams { pelvis: zero, thigh: zero, shank: zero, foot: zero };
            assert_eq!(trajectory(&s, params), before, "{method:?}: {zero:?}");
        }
    }
    // And the fingerprint sees a part: 1 kg on the thighs is not the same run.
    let s = scenario::standing();
    let mut params = s.params;
    params.exo.thigh = part(1.0, 0.0, -0.2, 0.0);
    assert_ne!(trajectory(&s, params), cases[0].2);
}

/// Total energy (kinetic + potential, the back spring's included) of a body in free flight.
fn total_energy(b: &mut Body) -> f64 {
    let o = b.outputs();
    o.kinetic_energy + o.potential_energy
}

/// In flight with every dissipative element off, the heavy exoskeleton on, the pelvis free and
/// every joint swinging: energy is conserved (gravity and the velocity-product terms of the
/// off-axis moments are consistent with the mass matrix), and without gravity so is the linear
/// momentum (with gravity it falls by m·g·t, m including every exoskeleton part).
#[test]
fn heavy_exoskeleton_conserves_energy_and_momentum_in_flight() {
    let s = scenario::swing();
    let mut p = s.params;
    p.exo = heavy();
    p.passive.enabled = false;
    p.stops.enabled = false;
    p.ground_height = -100.0;
    p.back.damping = 0.0;
    p.back.max_torque = 1e9;
    p.trunk_fixed = false;
    p.solver.method = Method::Rk4;
    p.solver.step = 2.5e-4;
    let qd0 = [0.3, 1.0, 0.5, 2.0, -1.0, 1.0, -2.0, 0.5, -1.0];
    for gravity in [9.81, 0.0] {
        p.gravity = gravity;
        let model = BodyModel::new(p).unwrap();
        let m = model.total_mass;
        assert!((m - (75.0 + 9.0 + 2.0 * (2.5 + 1.8 + 0.9))).abs() < 1e-9, "total mass {m}");
        let mut b = Body::new(model, 0.0, s.q0, qd0);
        let e0 = total_energy(&mut b);
        let momentum = |b: &mut Body| b.outputs().com_velocity.map(|v| v * m);
        let p0 = momentum(&mut b);
        let (mut drift, mut max_kinetic, mut momentum_error) = (0.0_f64, 0.0_f64, 0.0_f64);
        let h = 1e-3;
        for i in 1..=2000 {
            b.step(h).unwrap();
            let e = total_energy(&mut b);
            drift = drift.max((e - e0).abs());
            max_kinetic = max_kinetic.max(b.outputs().kinetic_energy);
            let p = momentum(&mut b);
            let fall = m * gravity * h * f64::from(i);
            momentum_error = momentum_error.max((p[0] - p0[0]).abs()).max((p[1] - (p0[1] - fall)).abs());
        }
        let relative = drift / max_kinetic;
        eprintln!("heavy exoskeleton, g = {gravity}, RK4 0.25 ms, 2 s: relative energy drift {relative:.1e}, momentum error {momentum_error:.1e} kg·m/s");
        assert!(relative < 1e-6, "relative energy drift {relative:e}");
        assert!(momentum_error < 1e-6, "momentum error {momentum_error:e}");
    }
}

/// The heavier body stands on the ground as before, deeper by the extra weight: a run that
/// would fail with the pelvis part's weight left out of the sliders' gravity.
#[test]
fn the_pelvis_part_weighs_on_the_ground() {
    let s = scenario::standing();
    let mut p = s.params;
    p.exo.pelvis = part(20.0, -0.1, 0.2, 0.4);
    let mut b = Body::new(BodyModel::new(p).unwrap(), 0.0, s.q0, s.qd0);
    b.torque = [0.0; 6];
    // Trunk held up by the back servo, legs held by the posture law: after 1 s at rest the
    // ground carries the whole weight, 95 kg.
    let target: [f64; 6] = std::array::from_fn(|j| s.q0[3 + j]);
    for _ in 0..1000 {
        let angle: [f64; 6] = std::array::from_fn(|j| b.state.q[3 + j]);
        let velocity: [f64; 6] = std::array::from_fn(|j| b.state.qd[3 + j]);
        b.torque = scenario::hold_posture(&angle, &velocity, &target);
        b.step(1e-3).unwrap();
    }
    let o = b.outputs();
    let carried = (o.grf[0][1] + o.grf[1][1]) / p.gravity;
    assert!((carried - 95.0).abs() < 0.5, "the ground carries {carried} kg of 95");
    assert!((b.state.qd[dof::PELVIS_Y]).abs() < 1e-2, "at rest: {}", b.state.qd[dof::PELVIS_Y]);
}

/// Bad values fail the model with the parameter named; nothing runs.
#[test]
fn bad_exoskeleton_values_are_refused_by_name() {
    let refused = |f: fn(&mut ExoParams)| {
        let mut p = BodyParams::default();
        f(&mut p.exo);
        BodyModel::new(p).unwrap_err().to_string()
    };
    assert!(refused(|e| e.shank.mass = -2.0).starts_with("exo.shank.mass = -2"));
    assert!(refused(|e| e.pelvis.inertia = -1.0).starts_with("exo.pelvis.inertia = -1"));
    assert!(refused(|e| e.thigh.com_x = f64::NAN).starts_with("exo.thigh.com_x = NaN"));
    let far = refused(|e| e.foot.com_x = 1.0);
    assert!(far.starts_with("exo.foot.com_x = 1: puts the centre of mass"), "{far}");
}
