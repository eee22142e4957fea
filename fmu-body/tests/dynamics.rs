//! The equations of motion against independent computations: the mass matrix is symmetric
//! positive definite, and ½q̇ᵀMq̇ equals the segments' kinetic energies computed from a
//! separate forward kinematics by finite differences, with and without the exoskeleton's
//! own masses (each part a body of its own there, not merged into its segment).

use fmu_body::dynamics::mass_matrix_q;
use fmu_body::dynamics::VectorQ;
use fmu_body::exo::{ExoParams, ExoSegment};
use fmu_body::{BodyModel, BodyParams};
use rand::{RngExt, SeedableRng};
use rand_chacha::ChaCha8Rng;

/// Centre of mass (x, y) and absolute angle of the seven segments, written out from the
/// geometry of SPEC 2.1 without the crate's kinematics: trunk, then thigh, shank, foot of the
/// left and right leg; then the exoskeleton's parts: pelvis frame, then thigh, shank, foot of
/// each leg.
fn segment_poses(p: &BodyParams, q: &[f64; 9]) -> Vec<(f64, f64, f64)> {
    let s = &p.segments;
    let e = &p.exo;
    let (x, y) = (q[0], q[1]);
    let down = |angle: f64, d: f64| (d * angle.sin(), -d * angle.cos());
    // A point (px, py) of a segment's frame turned by the segment's angle.
    let turned = |angle: f64, px: f64, py: f64| (px * angle.cos() - py * angle.sin(), px * angle.sin() + py * angle.cos());
    let mut poses = vec![(
        x - s.trunk.com_y * q[2].sin(),
        y + s.trunk.com_y * q[2].cos(),
        q[2],
    )];
    let mut exo = vec![(x + e.pelvis.com_x, y + e.pelvis.com_y, 0.0)];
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
        let c = turned(thigh, e.thigh.com_x, e.thigh.com_y);
        exo.push((x + c.0, y + c.1, thigh));
        let c = turned(shank, e.shank.com_x, e.shank.com_y);
        exo.push((x + k.0 + c.0, y + k.1 + c.1, shank));
        let c = turned(foot, e.foot.com_x, e.foot.com_y);
        exo.push((x + k.0 + a.0 + c.0, y + k.1 + a.1 + c.1, foot));
    }
    poses.extend(exo);
    poses
}

/// (mass, inertia about the centre of mass) of each body of [`segment_poses`].
fn segment_masses(p: &BodyParams) -> Vec<(f64, f64)> {
    let s = &p.segments;
    let e = &p.exo;
    let leg = [(s.thigh.mass, s.thigh.inertia), (s.shank.mass, s.shank.inertia), (s.foot.mass, s.foot.inertia)];
    let exo_leg = [(e.thigh.mass, e.thigh.inertia), (e.shank.mass, e.shank.inertia), (e.foot.mass, e.foot.inertia)];
    let mut masses = vec![(s.trunk.mass, s.trunk.inertia)];
    masses.extend(leg.iter().chain(&leg));
    masses.push((e.pelvis.mass, e.pelvis.inertia));
    masses.extend(exo_leg.iter().chain(&exo_leg));
    masses
}

/// An exoskeleton with every part heavy and off its segment's axis: a backpack behind and
/// above the hip, thigh and shank cuffs forward of and behind the bones, a foot plate.
fn heavy_exo() -> BodyParams {
    let mut p = BodyParams::default();
    let part = |mass, com_x, com_y, inertia| ExoSegment { mass, com_x, com_y, inertia };
    p.exo = ExoParams {
        pelvis: part(9.0, -0.15, 0.25, 0.5),
        thigh: part(2.5, 0.06, -0.2, 0.04),
        shank: part(1.8, -0.04, -0.22, 0.03),
        foot: part(0.9, 0.05, -0.03, 0.004),
    };
    p
}

fn segment_kinetic_energy(p: &BodyParams, q: &[f64; 9], qd: &[f64; 9]) -> f64 {
    let inertia = segment_masses(p);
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
    for params in [BodyParams::default(), heavy_exo()] {
        mass_matrix_is_spd(params);
    }
}

fn mass_matrix_is_spd(params: BodyParams) {
    let model = BodyModel::new(params).unwrap();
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
    for params in [BodyParams::default(), heavy_exo()] {
        kinetic_energy_is_segment_energies(params);
    }
}

fn kinetic_energy_is_segment_energies(params: BodyParams) {
    let model = BodyModel::new(params).unwrap();
    let mut rng = ChaCha8Rng::seed_from_u64(11);
    let mut worst = 0.0_f64;
    for _ in 0..200 {
        let (q, qd) = random_state(&mut rng);
        let m = mass_matrix_q(&model, &VectorQ::from(q));
        let qd_v = VectorQ::from(qd);
        let from_matrix = 0.5 * qd_v.dot(&(m * qd_v));
        let from_segments = segment_kinetic_energy(&params, &q, &qd);
        let error = (from_matrix - from_segments).abs();
        worst = worst.max(error / from_segments.max(1.0));
        assert!(
            error < 1e-6 * from_segments.max(1.0),
            "{from_matrix} vs {from_segments} at {q:?}, {qd:?}"
        );
    }
    eprintln!("exoskeleton mass {}: ½q̇ᵀMq̇ vs the segments, worst relative error {worst:.1e}", params.exo.pelvis.mass);
}

#[test]
fn kinetic_energy_output_matches_the_mass_matrix() {
    let mut rng = ChaCha8Rng::seed_from_u64(3);
    for exo in [ExoParams::default(), heavy_exo().exo] {
        kinetic_energy_output_is_the_segments(BodyParams {
            ground_height: -10.0,
            trunk_fixed: false,
            exo,
            ..BodyParams::default()
        }, &mut rng);
    }
}

/// The kinetic energy, the centre of mass, its velocity and the total mass the body reports,
/// against the segments (the exoskeleton's parts among them) of [`segment_poses`].
fn kinetic_energy_output_is_the_segments(params: BodyParams, rng: &mut ChaCha8Rng) {
    let masses = segment_masses(&params);
    let total: f64 = masses.iter().map(|(m, _)| m).sum();
    let com = |q: &[f64; 9]| {
        let poses = segment_poses(&params, q);
        let moment = |axis: usize| -> f64 {
            masses.iter().zip(&poses).map(|((m, _), p)| m * [p.0, p.1][axis]).sum()
        };
        [moment(0) / total, moment(1) / total]
    };
    for _ in 0..20 {
        let (q, qd) = random_state(rng);
        let mut body = fmu_body::Body::new(BodyModel::new(params).unwrap(), 0.0, q, qd);
        let expected = segment_kinetic_energy(&params, &q, &qd);
        let o = body.outputs();
        let got = o.kinetic_energy;
        assert!(
            (got - expected).abs() < 1e-6 * expected.max(1.0),
            "{got} vs {expected}"
        );
        assert!((o.total_mass - total).abs() < 1e-12, "mass.total {} vs {total}", o.total_mass);
        let c = com(&q);
        let eps = 1e-6;
        let ahead = com(&std::array::from_fn(|i| q[i] + eps * qd[i]));
        let behind = com(&std::array::from_fn(|i| q[i] - eps * qd[i]));
        for axis in 0..2 {
            assert!((o.com[axis] - c[axis]).abs() < 1e-12, "com {:?} vs {c:?}", o.com);
            let v = (ahead[axis] - behind[axis]) / (2.0 * eps);
            assert!((o.com_velocity[axis] - v).abs() < 1e-6, "com velocity {:?} vs {v}", o.com_velocity);
        }
    }
}
