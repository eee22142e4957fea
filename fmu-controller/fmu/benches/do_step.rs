//! Cost of one 1 ms co-simulation step of the controller FMU, through the exported C functions:
//!
//! * as a master pays it: set the 12 joint inputs, get the 6 torques, `fmi2DoStep(t, 1e-3)`
//!   (for both integrators);
//! * `fmi2DoStep` alone (exact flow): the CPG's advance, the figure the issue names;
//! * the set and get alone, with the phases held: the exchange and the torques it recomputes.
//!
//! Every case runs millions of steps, far longer than a walking evaluation, so it also shows
//! that a settled CPG stays as fast as a fresh one (see `cpg::SETTLED` in `fmu-controller`).
//!
//! `cargo bench -p controller-fmu -- --warm-up-time 1 --measurement-time 3`

#[path = "../tests/common/mod.rs"]
mod common;

use std::hint::black_box;

use common::{exchange_vrs, input_samples, Fmu, INPUT_SAMPLES};
use controller::{fmi2DoStep, fmi2GetReal, fmi2SetReal};
use criterion::{criterion_group, criterion_main, Criterion};
use fmi_export::types::*;

const H: f64 = 1e-3;

fn bench_do_step(criterion: &mut Criterion) {
    let (inputs, torques) = exchange_vrs();
    let samples = input_samples(H);
    let mut out = [0.0f64; 6];
    for (label, method) in [
        ("exact flow", controller::SOLVER_EXACT),
        ("rk4 0.1 ms", controller::SOLVER_RK4),
    ] {
        let fmu = Fmu::initialised(method);
        let c = fmu.c;
        let mut step = 0u64;
        criterion.bench_function(
            &format!("controller set 12 + get 6 + fmi2DoStep 1 ms ({label})"),
            |b| {
                b.iter(|| {
                    let t = step as f64 * H;
                    let values = &samples[(step % INPUT_SAMPLES as u64) as usize];
                    unsafe {
                        fmi2SetReal(c, inputs.as_ptr(), inputs.len(), values.as_ptr());
                        fmi2GetReal(c, torques.as_ptr(), torques.len(), out.as_mut_ptr());
                        fmi2DoStep(c, t, H, fmi2True);
                    }
                    step += 1;
                    black_box(out[0])
                })
            },
        );
    }

    let fmu = Fmu::initialised(controller::SOLVER_EXACT);
    let c = fmu.c;
    let mut step = 0u64;
    criterion.bench_function("controller fmi2DoStep 1 ms alone (exact flow)", |b| {
        b.iter(|| {
            let t = step as f64 * H;
            step += 1;
            black_box(unsafe { fmi2DoStep(c, t, H, fmi2True) })
        })
    });

    let fmu = Fmu::initialised(controller::SOLVER_EXACT);
    let c = fmu.c;
    let mut step = 0u64;
    criterion.bench_function("controller set 12 + get 6 alone (phases held)", |b| {
        b.iter(|| {
            let values = &samples[(step % INPUT_SAMPLES as u64) as usize];
            unsafe {
                fmi2SetReal(c, inputs.as_ptr(), inputs.len(), values.as_ptr());
                fmi2GetReal(c, torques.as_ptr(), torques.len(), out.as_mut_ptr());
            }
            step += 1;
            black_box(out[0])
        })
    });
}

criterion_group!(benches, bench_do_step);
criterion_main!(benches);
