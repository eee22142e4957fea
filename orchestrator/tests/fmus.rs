//! Tests through the real FMUs. They need `target/fmu/body.fmu` and `controller.fmu`
//! (built by `cargo xtask fmu`, which CI runs before `cargo test`) and fail with a message
//! saying so when those are missing.


use orchestrator::master::record::Recorder;
use orchestrator::system::{load_and_resolve, resolve, ResolvedSystem, SystemDescription};
use orchestrator::walking::monolithic;
use orchestrator::walking::scoring::StopReason;
use orchestrator::walking::{load_fmi_slaves, WalkingEvaluator};

mod common;
use common::{cli, cli_in, fmu_dir};

fn walking_description(stop_time: f64) -> SystemDescription {
    let mut description = SystemDescription::default_walking(&fmu_dir());
    description.stop_time = stop_time;
    description
}

fn walking_system(stop_time: f64) -> ResolvedSystem {
    let system = load_and_resolve(&walking_description(stop_time)).expect("the walking system resolves against the FMUs");
    assert!(system.warnings.is_empty(), "unexpected warnings: {:?}", system.warnings);
    system
}

/// Records the walking run at communication step `step` (s) with the body's internal step
/// fixed at `solver_step`, so that only the coupling changes between runs.
fn recorded_walk(step: f64, solver_step: f64, stop_time: f64) -> (Recorder, StopReason) {
    let mut description = walking_description(stop_time);
    description.step = step;
    if let Some(body) = description.fmu.get_mut("body") {
        body.parameters.insert("solver.step".into(), toml::Value::Float(solver_step));
    }
    let system = load_and_resolve(&description).expect("resolve");
    let slaves = load_fmi_slaves(&system).expect("load FMUs");
    let (names, values) = example_gait();
    let mut evaluator = WalkingEvaluator::new(&system, slaves, &names).expect("evaluator");
    let mut recorder = Recorder::new(&system, &system.record);
    let outcome = evaluator.run_with(&values, &mut recorder).expect("run");
    (recorder, outcome.stop)
}

/// The committed example gait (`gaits/eq10-seed1.json`, found by the default optimisation):
/// its parameter names and values.
fn example_gait() -> (Vec<String>, Vec<f64>) {
    let text = std::fs::read_to_string(concat!(env!("CARGO_MANIFEST_DIR"), "/gaits/eq10-seed1.json")).expect("gait");
    let map: serde_json::Map<String, serde_json::Value> = serde_json::from_str(&text).expect("a JSON object");
    map.into_iter().map(|(name, value)| (name, value.as_f64().expect("a number"))).unzip()
}

/// Reference communication step and body step (s) of the convergence test.
const REFERENCE_STEP: f64 = 0.0625e-3;

/// As the communication step shrinks, 4 s of the example gait's walk (start-up and three
/// strides, with the body's step fixed at the reference's) converges to the 0.0625 ms
/// reference at the first order of the zero-order hold. (This gait also walks the 10 s at
/// h = 4 ms; the previous example, tuned with checks at 0.9·h only, fell after 0.44 s there.)
#[test]
fn coupled_walk_converges_as_the_step_shrinks() {
    let stop_time = 4.0;
    let solver_step = REFERENCE_STEP;
    let (reference, reference_stop) = recorded_walk(REFERENCE_STEP, solver_step, stop_time);
    assert_eq!(reference_stop, StopReason::Completed);
    let reference_time = reference.times();
    let columns: Vec<String> = orchestrator::walking::scoring::JOINTS.iter().map(|j| format!("{j}.angle")).collect();
    let reference_series: Vec<Vec<f64>> = columns.iter().map(|c| reference.series(c).expect("column")).collect();
    let mut errors = Vec::new();
    for step in [1e-3, 0.5e-3, 0.25e-3] {
        let (run, stop) = recorded_walk(step, solver_step, stop_time);
        assert_eq!(stop, StopReason::Completed, "the example gait must walk the 4 s at h = {step}");
        let time = run.times();
        let end = time.last().copied().unwrap_or(0.0).min(*reference_time.last().unwrap_or(&0.0));
        assert!(end >= stop_time - 1e-9, "the run at h = {step} ended at {end} s");
        let mut max_error: f64 = 0.0;
        for (c, column) in columns.iter().enumerate() {
            let values = run.series(column).expect("column");
            for (i, &t) in time.iter().enumerate() {
                if t > end {
                    break;
                }
                // Communication points of the coarse run are points of the reference run.
                let k = (t / REFERENCE_STEP).round() as usize;
                assert!((reference_time[k] - t).abs() < 1e-9);
                max_error = max_error.max((values[i] - reference_series[c][k]).abs());
            }
        }
        errors.push(max_error);
    }
    let order_coarse = (errors[0] / errors[1]).log2();
    let order_fine = (errors[1] / errors[2]).log2();
    eprintln!("max joint-angle error vs h = {REFERENCE_STEP} s: {errors:?}; observed orders {order_coarse:.2}, {order_fine:.2}");
    assert!(errors[0] > errors[1] && errors[1] > errors[2], "errors must shrink with h: {errors:?}");
    assert!(errors[0] < 0.01, "h = 1 ms is within 0.01 rad of the reference: {errors:?}");
    // zero-order hold: first order (measured 1.08 and 1.23)
    for order in [order_coarse, order_fine] {
        assert!((0.8..1.6).contains(&order), "observed orders {order_coarse:.2}, {order_fine:.2} (expected about 1)");
    }
}

/// The FMI path and the in-process path run the same scheme over the same cores: they agree.
#[test]
fn fmi_and_in_process_paths_agree() {
    let stop_time = 1.0;
    let system = walking_system(stop_time);
    let names = monolithic::controller_parameter_names();
    let params = monolithic::default_controller_parameters();
    let mut fmi = WalkingEvaluator::from_fmus(&system, names).expect("FMI evaluator");
    let through_fmi = fmi.evaluate(&params).expect("FMI run");

    let description = walking_description(stop_time);
    let core_system = resolve(&description, monolithic::walking_interfaces()).expect("resolve against cores");
    let mut core = WalkingEvaluator::new(&core_system, monolithic::walking_slaves(), names).expect("core evaluator");
    let in_process = core.evaluate(&params).expect("in-process run");

    // Same cores, same defaults, same master: the results are identical, bit for bit.
    assert_eq!(through_fmi, in_process);
}

/// One evaluator is reused across runs (fmi2Reset): a run does not depend on the previous.
#[test]
fn evaluator_reuse_is_pure() {
    let system = walking_system(0.5);
    let names = monolithic::controller_parameter_names();
    let mut evaluator = WalkingEvaluator::from_fmus(&system, names).expect("evaluator");
    let defaults = monolithic::default_controller_parameters();
    let mut other = defaults.clone();
    for (value, (lo, hi)) in other.iter_mut().zip(monolithic::controller_parameter_bounds()) {
        *value = lo + 0.37 * (hi - lo);
    }
    let first = evaluator.evaluate(&defaults).expect("first");
    let _ = evaluator.evaluate(&other).expect("other");
    let again = evaluator.evaluate(&defaults).expect("again");
    assert_eq!(first, again);
}

/// Evaluators on several threads at once (each with its own FMU copies) agree with a serial run.
#[test]
fn evaluators_on_parallel_threads() {
    let system = walking_system(0.3);
    let names = monolithic::controller_parameter_names();
    let defaults = monolithic::default_controller_parameters();
    let serial = WalkingEvaluator::from_fmus(&system, names)
        .expect("evaluator")
        .evaluate(&defaults)
        .expect("run");
    std::thread::scope(|scope| {
        let handles: Vec<_> = (0..3)
            .map(|_| {
                scope.spawn(|| {
                    let mut evaluator = WalkingEvaluator::from_fmus(&system, names).expect("evaluator");
                    evaluator.evaluate(&defaults).expect("run")
                })
            })
            .collect();
        for handle in handles {
            assert_eq!(handle.join().expect("thread"), serial);
        }
    });
}

#[test]
fn simulate_writes_full_precision_csv_and_summary() {
    let dir = tempfile::tempdir().expect("tempdir");
    let csv = dir.path().join("walk.csv");
    let output = cli(&["simulate", "--stop-time", "0.5", "--output", csv.to_str().expect("utf8")]);
    let stdout = String::from_utf8_lossy(&output.stdout);
    assert!(output.status.success(), "{stdout}\n{}", String::from_utf8_lossy(&output.stderr));
    for key in ["time simulated", "stop reason", "distance", "active torque", "mean speed", "fitness"] {
        assert!(stdout.contains(key), "summary lacks {key}: {stdout}");
    }
    let text = std::fs::read_to_string(&csv).expect("csv");
    let mut lines = text.lines();
    let header: Vec<&str> = lines.next().expect("header").split(',').collect();
    assert_eq!(header[0], "time");
    assert!(header.contains(&"hip_l.angle") && header.contains(&"hip_l.torque"), "{header:?}");
    let rows: Vec<Vec<f64>> = lines
        .map(|l| l.split(',').map(|v| v.parse::<f64>().expect("number")).collect())
        .collect();
    assert_eq!(rows.len(), 501);
    assert!(rows.iter().all(|r| r.len() == header.len()));
    assert_eq!(rows[500][0], 0.5);
}

#[test]
fn simulate_with_bad_controller_parameters_fails_clearly() {
    let dir = tempfile::tempdir().expect("tempdir");
    let params = dir.path().join("params.json");
    let csv = dir.path().join("out.csv");
    let cases = [
        ("{\"hip.theta_ref.value[1]\": NaN}", "not valid JSON"),
        ("{\"hip.theta_ref.value[9]\": 0.1}", "hip.theta_ref.value[9]"),
        ("{\"hip.theta_ref.value[1]\": \"high\"}", "expected a number"),
        ("[1, 2]", "expected a JSON object"),
    ];
    for (json, needle) in cases {
        std::fs::write(&params, json).expect("write");
        let output = cli(&[
            "simulate",
            "--stop-time",
            "0.1",
            "--params",
            params.to_str().expect("utf8"),
            "--output",
            csv.to_str().expect("utf8"),
        ]);
        let stderr = String::from_utf8_lossy(&output.stderr);
        assert_eq!(output.status.code(), Some(1), "{json}: {stderr}");
        assert!(stderr.contains(needle) && stderr.contains("params.json"), "{json}: {stderr}");
    }
}

#[test]
fn passive_swing_scenario_writes_csv_and_plot() {
    let dir = tempfile::tempdir().expect("tempdir");
    let output = cli(&["scenario", "swing", "--stop-time", "1", "--out-dir", dir.path().to_str().expect("utf8")]);
    assert!(output.status.success(), "{}", String::from_utf8_lossy(&output.stderr));
    assert!(dir.path().join("swing.csv").is_file());
    let png = std::fs::metadata(dir.path().join("swing_joint_angles.png")).expect("png");
    assert!(png.len() > 1000);
}

#[test]
fn walk_scenario_writes_all_plots() {
    let dir = tempfile::tempdir().expect("tempdir");
    let output = cli(&["scenario", "walk", "--stop-time", "1.5", "--out-dir", dir.path().to_str().expect("utf8")]);
    assert!(output.status.success(), "{}", String::from_utf8_lossy(&output.stderr));
    for file in [
        "walk.csv",
        "walk_joint_angles.png",
        "walk_impedance.png",
        "walk_impedance_start.png",
        "walk_stick_figures.png",
        "walk_viewer.html",
        "walk_summary.json",
    ] {
        assert!(dir.path().join(file).is_file(), "{file} missing");
    }
}

/// Winter's cycle is built in: the walk of the example gait, run from a temporary directory,
/// is compared with it (the old lookup of `../shared/data` also searched from the crate's
/// source directory, so this half passed before too; the unit tests cover the built-in cycle);
/// and a `--data-dir` without the file is an error.
#[test]
fn walk_scenario_compares_with_winter_from_any_directory() {
    let dir = tempfile::tempdir().expect("tempdir");
    let gait = concat!(env!("CARGO_MANIFEST_DIR"), "/gaits/eq10-seed1.json");
    let output = cli_in(dir.path(), &["scenario", "walk", "--stop-time", "4", "--out-dir", "out", "--params", gait]);
    let (stdout, stderr) = (String::from_utf8_lossy(&output.stdout), String::from_utf8_lossy(&output.stderr));
    assert!(output.status.success(), "{stderr}");
    let line = stdout.lines().find(|l| l.starts_with("correlation with Winter: hip r = ")).unwrap_or_else(|| panic!("no correlation in:\n{stdout}"));
    let hip: f64 = line["correlation with Winter: hip r = ".len()..].split(',').next().and_then(|r| r.trim().parse().ok()).expect("hip r");
    // The example gait's hip follows Winter's closely (measured 0.917 over its steady stride).
    assert!(hip > 0.9, "{line}");
    assert!(dir.path().join("out/walk_joint_angles.png").is_file());
    // A --data-dir without the file is an error, not a plot quietly without Winter's curves.
    let missing = cli_in(dir.path(), &["scenario", "walk", "--stop-time", "0.1", "--out-dir", "out2", "--data-dir", "nowhere"]);
    let stderr = String::from_utf8_lossy(&missing.stderr);
    assert!(!missing.status.success() && stderr.contains("winter2009_gait_cycle.csv"), "{stderr}");
}

/// Through the real FMUs (each worker thread loads its own copies), 1, 2 and 4 threads give
/// the same run bit for bit: history, best and checkpoint.
#[test]
fn optimize_through_fmus_is_thread_count_independent() {
    let dir = tempfile::tempdir().expect("tempdir");
    let run = |threads: &str| {
        let path = dir.path().join(format!("threads-{threads}"));
        let output = cli(&[
            "optimize", "--quiet", "--particles", "8", "--iterations", "3", "--stop-time", "0.5", "--seed", "5",
            "--threads", threads, "--run-dir", path.to_str().expect("utf8"),
        ]);
        assert!(output.status.success(), "{threads} threads: {}", String::from_utf8_lossy(&output.stderr));
        path
    };
    let one = run("1");
    let read = |path: &std::path::Path| std::fs::read_to_string(path).expect("read");
    for threads in ["2", "4"] {
        let other = run(threads);
        for file in ["history.csv", "best.json", "checkpoint.json"] {
            assert_eq!(read(&one.join(file)), read(&other.join(file)), "{file}: 1 against {threads} threads");
        }
    }
}

/// The controller's defaults fall after 2.16 s; the CLI then says how to see a tuned gait,
/// and says nothing when one is given.
#[test]
fn default_walk_that_falls_points_to_the_example_gait() {
    let dir = tempfile::tempdir().expect("tempdir");
    let csv = dir.path().join("walk.csv");
    let csv = csv.to_str().expect("utf8");
    let fallen = cli(&["simulate", "--stop-time", "3", "-o", csv]);
    let stderr = String::from_utf8_lossy(&fallen.stderr);
    assert!(stderr.contains("note:") && stderr.contains("eq10-seed1.json"), "{stderr}");
    let gait = concat!(env!("CARGO_MANIFEST_DIR"), "/gaits/eq10-seed1.json");
    let walking = cli(&["simulate", "--stop-time", "3", "--params", gait, "-o", csv]);
    assert!(walking.status.success());
    assert!(!String::from_utf8_lossy(&walking.stderr).contains("note:"));
}

/// The speed-target fitness aims at 1.33 m/s after a 1 s start-up: a run no longer than the
/// start-up has no target and is refused, not silently scored by Eq. 10.
#[test]
fn speed_target_needs_a_run_longer_than_the_start_up() {
    let dir = tempfile::tempdir().expect("tempdir");
    let csv = dir.path().join("short.csv");
    let output = cli(&["simulate", "--fitness", "speed-target", "--stop-time", "0.5", "-o", csv.to_str().expect("utf8")]);
    let stderr = String::from_utf8_lossy(&output.stderr);
    assert!(!output.status.success() && stderr.contains("speed-target") && stderr.contains("start-up"), "{stderr}");
}

/// A few particles and iterations through the real FMUs, on two worker threads.
#[test]
fn optimize_smoke_through_fmus() {
    let dir = tempfile::tempdir().expect("tempdir");
    let run = dir.path().join("run");
    let output = cli(&[
        "optimize", "--quiet", "--particles", "4", "--iterations", "2", "--stop-time", "0.3", "--threads", "2",
        "--run-dir", run.to_str().expect("utf8"),
    ]);
    assert!(output.status.success(), "{}", String::from_utf8_lossy(&output.stderr));
    for file in ["history.csv", "best.json", "best/params.json", "best/walk.csv"] {
        assert!(run.join(file).is_file(), "{file} missing");
    }
    // The best gait's analysis against Winter's cycle is always there (the cycle is built in).
    let summary: serde_json::Value =
        serde_json::from_str(&std::fs::read_to_string(run.join("best/summary.json")).expect("summary")).expect("json");
    assert!(summary["gait"]["heel_strikes_left"].is_array(), "{summary}");
    // The best parameters replay through `simulate --params`.
    let csv = dir.path().join("replay.csv");
    let replay = cli(&[
        "simulate", "--stop-time", "0.3", "--params", run.join("best/params.json").to_str().expect("utf8"),
        "--output", csv.to_str().expect("utf8"),
    ]);
    assert!(replay.status.success(), "{}", String::from_utf8_lossy(&replay.stderr));
    assert_eq!(
        std::fs::read_to_string(&csv).expect("replay csv"),
        std::fs::read_to_string(run.join("best/walk.csv")).expect("best csv")
    );
}

/// The stop rules judge the body by its own passive ranges: a system that narrows the hip's
/// range (here so that the standing posture, hip at 0 rad, lies outside θmax + 0.2) stops at
/// once for the hip, where the default body walks on.
#[test]
fn stop_rules_follow_the_bodys_passive_ranges() {
    let mut description = walking_description(0.2);
    if let Some(body) = description.fmu.get_mut("body") {
        body.parameters.insert("passive.hip.theta_max".into(), toml::Value::Float(-0.3));
    }
    let system = load_and_resolve(&description).expect("resolve");
    let names = monolithic::controller_parameter_names();
    let params = monolithic::default_controller_parameters();
    let mut narrowed = WalkingEvaluator::from_fmus(&system, names).expect("evaluator");
    let outcome = narrowed.evaluate(&params).expect("run");
    match &outcome.stop {
        StopReason::JointOutOfRange { joint, angle } => {
            assert!(joint.starts_with("hip"), "stopped for {joint}");
            assert!(*angle > -0.1, "hip angle {angle} is inside the narrowed range");
        }
        other => panic!("expected a hip out of range, got {other:?}"),
    }
    assert!(outcome.metrics.time < 0.01, "ran {} s", outcome.metrics.time);

    let mut default = WalkingEvaluator::from_fmus(&walking_system(0.2), names).expect("evaluator");
    let outcome = default.evaluate(&params).expect("run");
    assert!(!matches!(outcome.stop, StopReason::JointOutOfRange { .. }), "{:?}", outcome.stop);
}
