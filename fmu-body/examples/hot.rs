//! Profiling driver: `hot <steps> <euler|heun|rk4> <swing|standing>` runs the core for that many
//! 1 ms steps (for `perf`/`callgrind`; the numbers that count come from the criterion bench).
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
        if b.step(1e-3).is_err() {
            break;
        }
    }
    println!("{:?} per step, hip_l = {}", t0.elapsed() / n, b.state.q[3]);
}
