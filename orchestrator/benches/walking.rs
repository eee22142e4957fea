//! Speed of the walking evaluation (10 s at h = 1 ms; the default controller parameters, which
//! fall after 2.16 s, and the gait of `gaits/eq10-seed1.json`, which walks 10 s), through
//! the FMUs and in process (the cores called directly through the same master, exchange
//! plan, stop rules and scoring). Their ratio is the FMI overhead.
//!
//! `cargo bench -p orchestrator` (the FMI case needs target/fmu/*.fmu; it is skipped with a
//! note otherwise). After criterion's report, a summary prints the real-time factors
//! (simulated time / wall time, one core) and the overhead.

use std::path::Path;
use std::time::Instant;

use criterion::{criterion_group, Criterion};

use orchestrator::system::{load_and_resolve, resolve, SystemDescription};
use orchestrator::walking::WalkingEvaluator;
use orchestrator::{locate, monolithic};

fn in_process_evaluator() -> WalkingEvaluator {
    let description = SystemDescription::default_walking(Path::new("unused"));
    let system = resolve(&description, monolithic::walking_interfaces()).expect("resolve against the cores");
    WalkingEvaluator::new(&system, monolithic::walking_slaves(), monolithic::controller_parameter_names())
        .expect("in-process evaluator")
}

fn fmi_evaluator() -> Option<WalkingEvaluator> {
    let dir = locate::default_fmu_dir();
    if !dir.join("body.fmu").is_file() || !dir.join("controller.fmu").is_file() {
        eprintln!("note: {} has no body.fmu/controller.fmu (run `cargo xtask fmu`): FMI case skipped", dir.display());
        return None;
    }
    let system = load_and_resolve(&SystemDescription::default_walking(&dir)).expect("resolve the walking system");
    Some(WalkingEvaluator::from_fmus(&system, monolithic::controller_parameter_names()).expect("FMI evaluator"))
}

/// The gait the default optimisation found (`gaits/eq10-seed1.json`): it walks the whole
/// 10 s, the case the optimiser spends its time on.
fn example_gait() -> Vec<f64> {
    let path = concat!(env!("CARGO_MANIFEST_DIR"), "/gaits/eq10-seed1.json");
    let text = std::fs::read_to_string(path).expect("read the example gait");
    let map: serde_json::Map<String, serde_json::Value> = serde_json::from_str(&text).expect("a JSON object");
    monolithic::controller_parameter_names()
        .iter()
        .map(|name| map.get(name).and_then(|v| v.as_f64()).expect("every controller parameter"))
        .collect()
}

/// The two parameter sets of the benchmark: (label, parameters).
fn cases() -> [(&'static str, Vec<f64>); 2] {
    [
        ("default parameters", monolithic::default_controller_parameters()),
        ("walking gait", example_gait()),
    ]
}

fn bench(c: &mut Criterion) {
    let mut group = c.benchmark_group("walking evaluation");
    group.sample_size(20);
    let mut core = in_process_evaluator();
    let mut fmi = fmi_evaluator();
    for (label, params) in cases() {
        group.bench_function(format!("{label}, in process"), |b| b.iter(|| core.evaluate(&params).expect("run")));
        if let Some(fmi) = fmi.as_mut() {
            group.bench_function(format!("{label}, through FMI"), |b| b.iter(|| fmi.evaluate(&params).expect("run")));
        }
    }
    group.finish();
}

/// Median wall time (s) of `runs` evaluations, and the simulated time (s) of one.
fn timing(evaluator: &mut WalkingEvaluator, params: &[f64], runs: usize) -> (f64, f64) {
    let simulated = evaluator.evaluate(params).expect("run").metrics.time;
    let mut times: Vec<f64> = (0..runs)
        .map(|_| {
            let start = Instant::now();
            let outcome = evaluator.evaluate(params).expect("run");
            std::hint::black_box(outcome);
            start.elapsed().as_secs_f64()
        })
        .collect();
    times.sort_by(f64::total_cmp);
    (times[runs / 2], simulated)
}

fn summary() {
    let mut core = in_process_evaluator();
    let mut fmi = fmi_evaluator();
    for (label, params) in cases() {
        let (core_wall, simulated) = timing(&mut core, &params, 15);
        println!("\nsummary (median of 15, one core): {label}, {simulated:.3} s of the 10 s run simulated");
        println!("  in process:  {:.3} ms per evaluation, real-time factor {:.0}x", core_wall * 1e3, simulated / core_wall);
        if let Some(fmi) = fmi.as_mut() {
            let (fmi_wall, fmi_simulated) = timing(fmi, &params, 15);
            println!("  through FMI: {:.3} ms per evaluation, real-time factor {:.0}x", fmi_wall * 1e3, fmi_simulated / fmi_wall);
            println!("  FMI overhead: {:+.1} %", (fmi_wall / core_wall - 1.0) * 100.0);
        }
    }
}

criterion_group!(benches, bench);

fn main() {
    benches();
    Criterion::default().configure_from_args().final_summary();
    summary();
}
