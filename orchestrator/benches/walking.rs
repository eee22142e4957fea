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

/// Wall time (s) of one evaluation.
fn time_one(evaluator: &mut WalkingEvaluator, params: &[f64]) -> f64 {
    let start = Instant::now();
    let outcome = evaluator.evaluate(params).expect("run");
    std::hint::black_box(outcome);
    start.elapsed().as_secs_f64()
}

fn median(mut values: Vec<f64>) -> f64 {
    values.sort_by(f64::total_cmp);
    values[values.len() / 2]
}

/// Number of interleaved (in process, FMI) pairs in the summary: 200 take 0.4 s for the
/// default parameters and 2 s for the walking gait, and make the median ratio repeatable to
/// about a percent on this machine (40 pairs spread it over several).
const PAIRS: usize = 200;

/// The summary: the two paths timed in interleaved pairs, alternating which goes first, so that a change of the machine's
/// speed (this one is a shared virtual machine whose speed drifts by tens of percent within
/// seconds) hits both alike. Reports the fastest and the median evaluation of each path, and
/// the overhead as the median of the per-pair ratios.
fn summary() {
    let mut core = in_process_evaluator();
    let mut fmi = fmi_evaluator();
    for (label, params) in cases() {
        let simulated = core.evaluate(&params).expect("run").metrics.time;
        println!("\nsummary ({PAIRS} interleaved pairs, one core): {label}, {simulated:.3} s of the 10 s run simulated");
        let report = |path: &str, times: &[f64]| {
            let (best, typical) = (times.iter().copied().fold(f64::INFINITY, f64::min), median(times.to_vec()));
            println!(
                "  {path}: fastest {:.3} ms ({:.0}x real time), median {:.3} ms ({:.0}x)",
                best * 1e3,
                simulated / best,
                typical * 1e3,
                simulated / typical
            );
        };
        match fmi.as_mut() {
            Some(fmi) => {
                let (mut core_times, mut fmi_times) = (Vec::new(), Vec::new());
                // Which path goes first alternates from pair to pair, so that whatever the
                // first or the second run of a pair gains or loses (caches and predictors
                // warmed by the other path's code) falls on both paths alike.
                for pair in 0..PAIRS {
                    if pair % 2 == 0 {
                        core_times.push(time_one(&mut core, &params));
                        fmi_times.push(time_one(fmi, &params));
                    } else {
                        fmi_times.push(time_one(fmi, &params));
                        core_times.push(time_one(&mut core, &params));
                    }
                }
                report("in process ", &core_times);
                report("through FMI", &fmi_times);
                let ratios: Vec<f64> = fmi_times.iter().zip(&core_times).map(|(f, c)| f / c).collect();
                let fastest_ratio = fmi_times.iter().copied().fold(f64::INFINITY, f64::min)
                    / core_times.iter().copied().fold(f64::INFINITY, f64::min);
                println!(
                    "  FMI overhead: {:+.1} % (median of pair ratios), {:+.1} % (fastest against fastest)",
                    (median(ratios) - 1.0) * 100.0,
                    (fastest_ratio - 1.0) * 100.0
                );
            }
            None => {
                let times: Vec<f64> = (0..PAIRS).map(|_| time_one(&mut core, &params)).collect();
                report("in process ", &times);
            }
        }
    }
}

criterion_group!(benches, bench);

fn main() {
    benches();
    Criterion::default().configure_from_args().final_summary();
    summary();
}
