//! Cost of one 1 ms co-simulation step of the controller FMU as a master pays it: set the 12
//! joint inputs, get the 6 torques, `fmi2DoStep(t, 1e-3)`; through the exported C functions.

#[path = "../tests/common/mod.rs"]
mod common;

use std::hint::black_box;

use common::{exchange_vrs, input_samples, Fmu, INPUT_SAMPLES};
use controller::{fmi2DoStep, fmi2GetReal, fmi2SetReal};
use criterion::{criterion_group, criterion_main, Criterion};
use fmi_export::types::*;

fn bench_do_step(criterion: &mut Criterion) {
    let (inputs, torques) = exchange_vrs();
    for (label, method) in [
        ("exact flow", controller::SOLVER_EXACT),
        ("rk4 0.1 ms", controller::SOLVER_RK4),
    ] {
        let fmu = Fmu::initialised(method);
        let c = fmu.c;
        let h = 1e-3;
        let mut step = 0u64;
        let samples = input_samples(h);
        let mut out = [0.0f64; 6];
        criterion.bench_function(
            &format!("controller set 12 + get 6 + fmi2DoStep 1 ms ({label})"),
            |b| {
                b.iter(|| {
                    let t = step as f64 * h;
                    let values = &samples[(step % INPUT_SAMPLES as u64) as usize];
                    unsafe {
                        fmi2SetReal(c, inputs.as_ptr(), inputs.len(), values.as_ptr());
                        fmi2GetReal(c, torques.as_ptr(), torques.len(), out.as_mut_ptr());
                        fmi2DoStep(c, t, h, fmi2True);
                    }
                    step += 1;
                    black_box(out[0])
                })
            },
        );
    }
}

criterion_group!(benches, bench_do_step);
criterion_main!(benches);
