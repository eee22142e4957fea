//! Profiling driver: `hot <steps> <euler|heun|rk4> <swing|standing> [baseline]` runs the core for
//! that many 1 ms steps (for `perf`/`callgrind`; the numbers that count come from the criterion
//! bench). `baseline` takes the SSE2 path without dispatch, for tools that do not decode every
//! AVX2 instruction (valgrind 3.19); `outputs` (after `baseline` or `dispatch`) also computes
//! every output after each step, as a master reading all of them makes the FMU do.
use fmu_body::{scenario, Body, BodyModel, Method};
fn main() {
    let mut args = std::env::args().skip(1);
    let n: u32 = args
        .next()
        .and_then(|a| a.parse().ok())
        .unwrap_or(1_000_000);
    let method = match args.next().as_deref() {
        Some("euler") => Method::SemiImplicitEuler,
        Some("rk4") => Method::Rk4,
        _ => Method::Heun,
    };
    let standing = args.next().as_deref() == Some("standing");
    let baseline = args.next().as_deref() == Some("baseline");
    let outputs = args.next().as_deref() == Some("outputs");
    let mut checksum = 0.0;
    let s = if standing {
        scenario::standing()
    } else {
        scenario::swing()
    };
    let mut p = s.params;
    p.solver.method = method;
    let Ok(model) = BodyModel::new(p) else { return };
    let mut b = Body::new(model, 0.0, s.q0, s.qd0);
    let target: [f64; 6] = std::array::from_fn(|j| s.q0[3 + j]);
    let t0 = std::time::Instant::now();
    for _ in 0..n {
        if standing {
            let a = std::array::from_fn(|j| b.state.q[3 + j]);
            let v = std::array::from_fn(|j| b.state.qd[3 + j]);
            b.torque = scenario::hold_posture(&a, &v, &target);
        }
        if baseline {
            b.substep_baseline(1e-3);
        } else if b.step(1e-3).is_err() {
            break;
        }
        if outputs {
            checksum += b.outputs().com[1];
        }
    }
    println!(
        "{:?} per step, hip_l = {}, output checksum {checksum}",
        t0.elapsed() / n,
        b.state.q[3]
    );
}
