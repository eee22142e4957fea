//! One co-simulation communication step through the FMU's C entry points, as the master does
//! it: set the six torques, `fmi2DoStep(1 ms)`, get the twelve joint angles and velocities.
//! 1 ms of simulated time per iteration, so the real-time factor is 1 ms / (time per iteration).
//! `standing_all_outputs` also reads every Real output each step, as a master that records
//! them does (it pays for the derived outputs: centre of mass, ground forces, energies…).
//!
//! `cargo bench -p body-fmu -- --warm-up-time 1 --measurement-time 3`

#[path = "../tests/common/mod.rs"]
mod common;

use std::hint::black_box;

use common::{state_vrs, torque_vrs, vr, Fmu};
use criterion::{criterion_group, criterion_main, Criterion};
use body::BodyFmu;
use fmi_export::types::fmi2Status;
use fmi_export::{Causality, FmiType, FmuModel};
use fmu_body::scenario;

fn communication_step(c: &mut Criterion) {
    let (torque_vrs, state_vrs) = (torque_vrs(), state_vrs());
    let output_vrs: Vec<u32> = BodyFmu::variables()
        .iter()
        .filter(|v| v.fmi_type() == FmiType::Real && v.causality == Causality::Output)
        .map(|v| vr(&v.name))
        .collect();
    let mut outputs = vec![0.0; output_vrs.len()];
    for (name, s, hold, read_all) in [
        ("swing", scenario::swing(), false, false),
        ("standing", scenario::standing(), true, false),
        ("standing_all_outputs", scenario::standing(), true, true),
    ] {
        let mut fmu = Fmu::started(&s);
        let target: [f64; 6] = std::array::from_fn(|j| s.q0[3 + j]);
        let mut state = [0.0; 12];
        fmu.get_real(&state_vrs, &mut state);
        c.bench_function(&format!("body_do_step_1ms/{name}"), |b| {
            b.iter(|| {
                // Zero torque for the passive swing; the posture-holding PD when standing.
                let torque = if hold {
                    let angle: [f64; 6] = std::array::from_fn(|j| state[j]);
                    let velocity: [f64; 6] = std::array::from_fn(|j| state[6 + j]);
                    scenario::hold_posture(&angle, &velocity, &target)
                } else {
                    [0.0; 6]
                };
                fmu.set_real(&torque_vrs, black_box(&torque));
                assert_eq!(fmu.step(1e-3), fmi2Status::fmi2OK);
                fmu.get_real(&state_vrs, &mut state);
                black_box(&state);
                if read_all {
                    fmu.get_real(&output_vrs, &mut outputs);
                    black_box(&outputs);
                }
            })
        });
        if hold {
            // Still standing after all those steps.
            assert!(
                fmu.get("grf_l.y") + fmu.get("grf_r.y") > 600.0,
                "the body fell during the benchmark"
            );
        }
    }
}

criterion_group!(benches, communication_step);
criterion_main!(benches);
