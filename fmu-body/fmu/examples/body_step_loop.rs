//! Profiling aid: the `standing` loop of `benches/do_step.rs` (set 6 torques, 1 ms
//! `fmi2DoStep`, get 12 outputs) run a fixed number of times, so that an instruction counter
//! gives a repeatable cost per step where wall-clock timings on a shared machine are not:
//!
//! `valgrind --tool=callgrind target/release/examples/body_step_loop <steps> [swing|standing]`;
//! compare two step counts and divide the difference by the extra steps.

#[path = "../tests/common/mod.rs"]
mod common;

use std::hint::black_box;

use common::{state_vrs, torque_vrs, Fmu};
use fmi_export::types::fmi2Status;
use fmu_body::scenario;

fn main() {
    let mut args = std::env::args().skip(1);
    let steps: u64 = args.next().and_then(|a| a.parse().ok()).unwrap_or(100_000);
    let standing = args.next().as_deref() != Some("swing");
    let s = if standing { scenario::standing() } else { scenario::swing() };
    let mut fmu = Fmu::started(&s);
    let (torque_vrs, state_vrs) = (torque_vrs(), state_vrs());
    let target: [f64; 6] = std::array::from_fn(|j| s.q0[3 + j]);
    let mut state = [0.0; 12];
    fmu.get_real(&state_vrs, &mut state);
    for _ in 0..steps {
        let torque = if standing {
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
    }
    println!("{steps} steps, hip_l {:.6} rad", state[0]);
}
