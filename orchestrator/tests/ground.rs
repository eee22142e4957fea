//! The body's ground geometry (`ground.*`) and contact flags (`<point>.contact`) in the walking
//! system: set as body parameters in the system description, the FMI path and the in-process
//! path walk the same, bit for bit, and the flags follow the gait.

use orchestrator::master::record::Recorder;
use orchestrator::system::{load_and_resolve, resolve, SystemDescription};
use orchestrator::walking::{load_fmi_slaves, monolithic, WalkingEvaluator, WalkingOutcome};

mod common;
use common::fmu_dir;

/// The committed example gait's parameter names and values.
fn example_gait() -> (Vec<String>, Vec<f64>) {
    let text = std::fs::read_to_string(concat!(env!("CARGO_MANIFEST_DIR"), "/gaits/eq10-seed1.json")).expect("gait");
    let map: serde_json::Map<String, serde_json::Value> = serde_json::from_str(&text).expect("a JSON object");
    map.into_iter().map(|(name, value)| (name, value.as_f64().expect("a number"))).unzip()
}

/// The walking system for 3 s with the body's `ground` parameters set.
fn description(ground: &[(&str, f64)]) -> SystemDescription {
    let mut description = SystemDescription::default_walking(&fmu_dir());
    description.stop_time = 3.0;
    let body = description.fmu.get_mut("body").expect("the walking system has a body");
    for (name, value) in ground {
        body.parameters.insert((*name).into(), toml::Value::Float(*value));
    }
    description
}

const WATCHED: [&str; 7] = ["pelvis.x", "pelvis.y", "hip_l.angle", "heel_l.contact", "toe_l.contact", "heel_r.contact", "toe_r.contact"];

/// The example gait's walk through the FMUs or the cores: the outcome and the watched series.
fn walk(description: &SystemDescription, in_process: bool) -> (WalkingOutcome, Vec<Vec<f64>>) {
    let (names, values) = example_gait();
    let (system, slaves) = if in_process {
        (resolve(description, monolithic::walking_interfaces()).expect("resolve against the cores"), monolithic::walking_slaves())
    } else {
        let system = load_and_resolve(description).expect("resolve against the FMUs");
        let slaves = load_fmi_slaves(&system).expect("load the FMUs");
        (system, slaves)
    };
    let mut evaluator = WalkingEvaluator::new(&system, slaves, &names).expect("evaluator");
    let mut recorder = Recorder::new(&system, &system.record);
    let outcome = evaluator.run_with(&values, &mut recorder).expect("run");
    let series = WATCHED.map(|name| recorder.series(name).unwrap_or_else(|| panic!("{name} is recorded")));
    (outcome, series.to_vec())
}

#[test]
fn ground_geometry_walks_the_same_through_the_fmus_and_in_process() {
    // A gentle slope up from 0.3 m, a 1 cm step at 1.2 m, a patch of μ = 0.8 over [0.6, 0.9).
    let shaped = description(&[
        ("ground.slope", 0.02),
        ("ground.slope_x", 0.3),
        ("ground.step_x", 1.2),
        ("ground.step_height", 0.01),
        ("ground.patch_x0", 0.6),
        ("ground.patch_x1", 0.9),
        ("ground.patch_friction", 0.8),
    ]);
    let (fmi, fmi_series) = walk(&shaped, false);
    let (in_process, in_process_series) = walk(&shaped, true);
    assert_eq!(fmi, in_process, "the outcomes");
    assert!(fmi.metrics.time > 1.0, "walked only {} s", fmi.metrics.time);
    for (name, (a, b)) in WATCHED.iter().zip(fmi_series.iter().zip(&in_process_series)) {
        let bits = |s: &[f64]| s.iter().map(|v| v.to_bits()).collect::<Vec<_>>();
        assert_eq!(bits(a), bits(b), "{name}: the FMI and in-process runs differ");
    }
    // The flags are 0/1 and both occur on each point (stance and swing).
    for (name, series) in WATCHED.iter().zip(&fmi_series).skip(3) {
        assert!(series.iter().all(|&f| f == 0.0 || f == 1.0), "{name}");
        assert!(series.contains(&0.0) && series.contains(&1.0), "{name}: never in stance or never in swing");
    }
    // The geometry is felt: the flat ground's walk is another.
    let (_, flat_series) = walk(&description(&[]), true);
    assert_ne!(flat_series[0], in_process_series[0], "pelvis.x on the shaped ground");
}

/// A bad value set in the system description is refused when the body is initialised, on both
/// paths (in process with the core's message; the FMU logs it through its logger).
#[test]
fn bad_ground_geometry_is_refused_on_both_paths() {
    let (names, values) = example_gait();
    let bad = description(&[("ground.step_height", 0.6)]);
    for in_process in [false, true] {
        let (system, slaves) = if in_process {
            (resolve(&bad, monolithic::walking_interfaces()).expect("resolve"), monolithic::walking_slaves())
        } else {
            let system = load_and_resolve(&bad).expect("resolve");
            let slaves = load_fmi_slaves(&system).expect("load");
            (system, slaves)
        };
        let mut evaluator = WalkingEvaluator::new(&system, slaves, &names).expect("evaluator");
        let error = evaluator.evaluate(&values).expect_err("refused").to_string();
        let expected = if in_process { "ground.step_height = 0.6: is beyond ±0.441 m" } else { "fmi2ExitInitializationMode failed" };
        assert!(error.contains(expected), "in process {in_process}: {error}");
    }
}
