//! Profiling aid: the loop of `benches/do_step.rs` run a fixed number of times, so that an
//! instruction counter (`valgrind --tool=callgrind`) gives a cost per step:
//! `controller_step_loop <steps> [solver.method]`; compare two step counts and divide the difference.

#[path = "../tests/common/mod.rs"]
mod common;

use std::hint::black_box;

use common::{exchange_vrs, input_samples, Fmu, INPUT_SAMPLES};
use controller::{fmi2DoStep, fmi2GetReal, fmi2SetReal};
use fmi_export::types::*;

fn main() {
    let mut args = std::env::args().skip(1);
    let steps: u64 = args.next().and_then(|a| a.parse().ok()).unwrap_or(100_000);
    let method: i32 = args.next().and_then(|a| a.parse().ok()).unwrap_or(0);
    let (inputs, torques) = exchange_vrs();
    let fmu = Fmu::initialised(method);
    let h = 1e-3;
    // As in the benchmark: input samples computed beforehand, cycled through.
    let samples = input_samples(h);
    let mut out = [0.0f64; 6];
    let mut sum = 0.0;
    for step in 0..steps {
        let t = step as f64 * h;
        let values = &samples[(step % INPUT_SAMPLES as u64) as usize];
        unsafe {
            fmi2SetReal(fmu.c, inputs.as_ptr(), inputs.len(), values.as_ptr());
            fmi2GetReal(fmu.c, torques.as_ptr(), torques.len(), out.as_mut_ptr());
            fmi2DoStep(fmu.c, t, h, fmi2True);
        }
        sum += black_box(out[0]);
    }
    println!("{steps} steps, sum of hip_l torques {sum:.17e}");
}
