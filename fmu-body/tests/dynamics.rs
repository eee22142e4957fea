//! The equations of motion against independent computations: the mass matrix is symmetric
//! positive definite, and ½q̇ᵀMq̇ equals the segments' kinetic energies computed from a
//! separate forward kinematics by finite differences.

use fmu_body::dynamics::mass_matrix_q;
use fmu_body::dynamics::VectorQ;
use fmu_body::{BodyModel, BodyParams};
use rand::{RngExt, SeedableRng};
use rand_chacha::ChaCha8Rng;

/// Centre of mass (x, y) and absolute angle of the seven segments, written out from the
/// geometry of SPEC 2.1 without the crate's kinematics: trunk, then thigh, shank, foot of the
/// left and right leg.
fn segment_poses(p: &BodyParams, q: &[f64; 9]) -> Vec<(f64, f64, f64)> {
    let s = &p.segments;
    let (x, y) = (q[0], q[1]);
    let down = |angle: f64, d: f64| (d * angle.sin(), -d * angle.cos());
    let mut poses = vec![(
        x - s.trunk.com_y * q[2].sin(),
        y + s.trunk.com_y * q[2].cos(),
        q[2],
    )];
    for leg in 0..2 {
        let (hip, knee, ankle) = (q[3 + 3 * leg], q[4 + 3 * leg], q[5 + 3 * leg]);
        let (thigh, shank, foot) = (hip, hip + knee, hip + knee + ankle);
        let c1 = down(thigh, s.thigh.com);
        poses.push((x + c1.0, y + c1.1, thigh));
        let k = down(thigh, s.thigh.length);
        let c2 = down(shank, s.shank.com);
        poses.push((x + k.0 + c2.0, y + k.1 + c2.1, shank));
        let a = down(shank, s.shank.length);
        let (fx, fy) = (s.foot.com_x, s.foot.com_y);
        poses.push((
            x + k.0 + a.0 + fx * foot.cos() - fy * foot.sin(),
            y + k.1 + a.1 + fx * foot.sin() + fy * foot.cos(),
            foot,
        ));
    }
    poses
}

fn segment_kinetic_energy(p: &BodyParams, q: &[f64; 9], qd: &[f64; 9]) -> f64 {
    let s = &p.segments;
    let inertia = [
        (s.trunk.mass, s.trunk.inertia),
        (s.thigh.mass, s.thigh.inertia),
        (s.shank.mass, s.shank.inertia),
        (s.foot.mass, s.foot.inertia),
        (s.thigh.mass, s.thigh.inertia),
        (s.shank.mass, s.shank.inertia),
        (s.foot.mass, s.foot.inertia),
    ];
    // Central differences along the velocity: d/dt pose(q + t·q̇) at t = 0.
    let eps = 1e-6;
    let shifted = |sign: f64| -> [f64; 9] { std::array::from_fn(|i| q[i] + sign * eps * qd[i]) };
    let ahead = segment_poses(p, &shifted(1.0));
    let behind = segment_poses(p, &shifted(-1.0));
    let mut energy = 0.0;
    for (i, (m, j)) in inertia.iter().enumerate() {
        let vx = (ahead[i].0 - behind[i].0) / (2.0 * eps);
        let vy = (ahead[i].1 - behind[i].1) / (2.0 * eps);
        let w = (ahead[i].2 - behind[i].2) / (2.0 * eps);
        energy += 0.5 * m * (vx * vx + vy * vy) + 0.5 * j * w * w;
    }
    energy
}

fn random_state(rng: &mut ChaCha8Rng) -> ([f64; 9], [f64; 9]) {
    let q = std::array::from_fn(|i| {
        if i < 2 {
            rng.random_range(-1.0..1.0)
        } else {
            rng.random_range(-3.2..3.2)
        }
    });
    let qd = std::array::from_fn(|_| rng.random_range(-5.0..5.0));
    (q, qd)
}

#[test]
fn mass_matrix_is_symmetric_positive_definite() {
    let model = BodyModel::new(BodyParams::default()).unwrap();
    let mut rng = ChaCha8Rng::seed_from_u64(7);
    for _ in 0..500 {
        let (q, _) = random_state(&mut rng);
        let m = mass_matrix_q(&model, &VectorQ::from(q));
        let asymmetry = (m - m.transpose()).abs().max();
        assert!(
            asymmetry < 1e-12 * m.abs().max(),
            "asymmetric by {asymmetry} at {q:?}"
        );
        let eigen = m.symmetric_eigen();
        let smallest = eigen.eigenvalues.min();
        assert!(smallest > 1e-4, "smallest eigenvalue {smallest} at {q:?}");
        assert!(m.cholesky().is_some());
    }
}

#[test]
fn kinetic_energy_equals_sum_of_segment_energies() {
    let params = BodyParams::default();
    let model = BodyModel::new(params).unwrap();
    let mut rng = ChaCha8Rng::seed_from_u64(11);
    for _ in 0..200 {
        let (q, qd) = random_state(&mut rng);
        let m = mass_matrix_q(&model, &VectorQ::from(q));
        let qd_v = VectorQ::from(qd);
        let from_matrix = 0.5 * qd_v.dot(&(m * qd_v));
        let from_segments = segment_kinetic_energy(&params, &q, &qd);
        let error = (from_matrix - from_segments).abs();
        assert!(
            error < 1e-6 * from_segments.max(1.0),
            "{from_matrix} vs {from_segments} at {q:?}, {qd:?}"
        );
    }
}

#[test]
fn kinetic_energy_output_matches_the_mass_matrix() {
    let mut rng = ChaCha8Rng::seed_from_u64(3);
    let params = BodyParams {
        ground_height: -10.0,
        trunk_fixed: false,
        ..BodyParams::default()
    };
    for _ in 0..20 {
        let (q, qd) = random_state(&mut rng);
        let mut body = fmu_body::Body::new(BodyModel::new(params).unwrap(), 0.0, q, qd);
        let expected = segment_kinetic_energy(&params, &q, &qd);
        let got = body.outputs().kinetic_energy;
        assert!(
            (got - expected).abs() < 1e-6 * expected.max(1.0),
            "{got} vs {expected}"
        );
    }
}
