//! Smoke tests of `orchestrator optimize` on the in-process cores (no FMUs needed), with the
//! swarm and with CMA-ES; the swarm's FMU variant is in tests/fmus.rs, CMA-ES's is here.

use std::process::Command;

mod common;

fn optimize(run_dir: &std::path::Path, threads: &str) -> std::process::Output {
    optimize_with(run_dir, threads, &[])
}

/// [`optimize`] with `extra` options.
fn optimize_with(run_dir: &std::path::Path, threads: &str, extra: &[&str]) -> std::process::Output {
    Command::new(env!("CARGO_BIN_EXE_orchestrator"))
        .args([
            "optimize", "--in-process", "--quiet", "--particles", "4", "--iterations", "2", "--stop-time", "0.3",
            "--seed", "7", "--threads", threads,
        ])
        .args(extra)
        .arg("--run-dir")
        .arg(run_dir)
        .output()
        .expect("run orchestrator")
}

#[test]
fn optimize_writes_a_run_directory_and_is_thread_count_independent() {
    let dir = tempfile::tempdir().expect("tempdir");
    let one = dir.path().join("one");
    let two = dir.path().join("two");
    let four = dir.path().join("four");
    for (path, threads) in [(&one, "1"), (&two, "2"), (&four, "4")] {
        let output = optimize(path, threads);
        assert!(output.status.success(), "{}", String::from_utf8_lossy(&output.stderr));
    }
    for file in ["config.json", "checkpoint.json", "history.csv", "best.json", "fitness.png", "best/params.json", "best/walk.csv", "best/walk_joint_angles.png"] {
        assert!(one.join(file).is_file(), "{file} missing");
    }
    let read = |p: &std::path::Path| std::fs::read_to_string(p).expect("read");
    for other in [&two, &four] {
        for file in ["history.csv", "best.json", "checkpoint.json"] {
            assert_eq!(read(&one.join(file)), read(&other.join(file)), "{file}: 1 thread against {}", other.display());
        }
    }
    // best/params.json is keyed by the controller's parameter names.
    let params: serde_json::Value = serde_json::from_str(&read(&one.join("best/params.json"))).expect("json");
    let object = params.as_object().expect("object");
    assert_eq!(object.len(), 72);
    assert!(object.contains_key("knee.stiffness.value[2]"));
}

#[test]
fn optimize_refuses_an_existing_run_directory() {
    let dir = tempfile::tempdir().expect("tempdir");
    let run = dir.path().join("run");
    assert!(optimize(&run, "1").status.success());
    let again = optimize(&run, "1");
    assert_eq!(again.status.code(), Some(1));
    let stderr = String::from_utf8_lossy(&again.stderr);
    assert!(stderr.contains("error:") && !stderr.contains("panicked"), "{stderr}");
}

#[test]
fn the_swarm_coordinates_are_recorded_in_the_run_and_change_the_moves() {
    let dir = tempfile::tempdir().expect("tempdir");
    let (scaled, raw) = (dir.path().join("scaled"), dir.path().join("raw"));
    assert!(optimize(&scaled, "1").status.success());
    let output = optimize_with(&raw, "1", &["--raw-coordinates"]);
    assert!(output.status.success(), "{}", String::from_utf8_lossy(&output.stderr));
    let config = |dir: &std::path::Path| -> serde_json::Value {
        serde_json::from_str(&std::fs::read_to_string(dir.join("config.json")).expect("config.json")).expect("json")
    };
    // Part of the result-determining configuration, so a resume keeps it.
    let variant = |dir: &std::path::Path| config(dir)["optimizer"]["pso"]["variant"].clone();
    assert_eq!(variant(&scaled)["normalise"], serde_json::Value::Bool(true), "{}", config(&scaled));
    assert_eq!(variant(&raw)["normalise"], serde_json::Value::Bool(false), "{}", config(&raw));
    // The same seed draws the same first swarm; the second iteration's moves differ.
    let history = |dir: &std::path::Path| std::fs::read_to_string(dir.join("history.csv")).expect("history");
    let (a, b) = (history(&scaled), history(&raw));
    assert_eq!(a.lines().nth(1), b.lines().nth(1), "iteration 1 is the initial swarm");
    assert_ne!(a.lines().nth(2), b.lines().nth(2), "iteration 2 must move differently");
}

/// `bench-optimize` end to end on a tiny swarm: the full run, the parallel ceiling, the
/// speed-up pair and the interleaved measurement, all as long as the full run unless told
/// otherwise, giving the same history (and best) on 1 and on 2 threads.
#[test]
fn bench_optimize_times_a_full_run_and_a_speed_up_pair_of_the_same_length() {
    let dir = tempfile::tempdir().expect("tempdir");
    let out = dir.path().join("bench");
    let output = Command::new(env!("CARGO_BIN_EXE_orchestrator"))
        .args(["bench-optimize", "--particles", "4", "--iterations", "3", "--ceiling-positions", "2", "--out-dir"])
        .arg(&out)
        .output()
        .expect("run orchestrator");
    assert!(output.status.success(), "{}", String::from_utf8_lossy(&output.stderr));
    let text = std::fs::read_to_string(out.join("bench.json")).expect("bench.json");
    let report: serde_json::Value = serde_json::from_str(&text).expect("json");
    assert_eq!(report["full"]["iterations"], 3, "{text}");
    let runs = report["speedup_runs"].as_array().expect("speed-up runs");
    let threads: Vec<_> = runs.iter().map(|r| (r["iterations"].as_u64(), r["threads"].as_u64())).collect();
    assert_eq!(threads, [(Some(3), Some(1)), (Some(3), Some(2))], "{text}");
    assert_eq!(report["speedup_runs_identical"], true, "{text}");
    assert!(report["speedup"].as_f64().is_some_and(|s| s > 0.0), "{text}");
    assert!(report["parallel_ceiling"]["ceiling"].as_f64().is_some_and(|c| c > 0.0), "{text}");
    // The interleaved measurement runs the same swarm: the same best as the full run.
    assert_eq!(report["interleaved"]["iterations"], 3, "{text}");
    assert_eq!(report["interleaved"]["best_fitness"], report["full"]["best_fitness"], "{text}");
    assert!(report["interleaved"]["speedup"].as_f64().is_some_and(|s| s > 0.0), "{text}");
}

/// `optimize --optimizer cmaes` with a CMA-ES of `extra` options, in process.
fn cmaes(run_dir: &std::path::Path, threads: &str, extra: &[&str]) -> std::process::Output {
    Command::new(env!("CARGO_BIN_EXE_orchestrator"))
        .args(["optimize", "--in-process", "--quiet", "--optimizer", "cmaes", "--stop-time", "0.3", "--seed", "7"])
        .args(["--threads", threads])
        .args(extra)
        .arg("--run-dir")
        .arg(run_dir)
        .output()
        .expect("run orchestrator")
}

/// CMA-ES in process: the same run directory as the swarm's, the same bits on 1, 2 and 4
/// threads, its configuration and its own history columns recorded.
#[test]
fn optimize_with_cmaes_writes_a_run_directory_and_is_thread_count_independent() {
    let dir = tempfile::tempdir().expect("tempdir");
    let runs: Vec<_> = ["1", "2", "4"]
        .into_iter()
        .map(|threads| {
            let path = dir.path().join(format!("threads-{threads}"));
            // 40 evaluations: generations of 16, 16 and a last one cut to 8.
            let output = cmaes(&path, threads, &["--evaluations", "40"]);
            assert!(output.status.success(), "{}", String::from_utf8_lossy(&output.stderr));
            path
        })
        .collect();
    let one = &runs[0];
    for file in ["config.json", "checkpoint.json", "history.csv", "best.json", "fitness.png", "best/params.json", "best/walk.csv"] {
        assert!(one.join(file).is_file(), "{file} missing");
    }
    let read = |p: &std::path::Path| std::fs::read_to_string(p).expect("read");
    for other in &runs[1..] {
        for file in ["history.csv", "best.json", "checkpoint.json"] {
            assert_eq!(read(&one.join(file)), read(&other.join(file)), "{file}: 1 thread against {}", other.display());
        }
    }
    let config: serde_json::Value = serde_json::from_str(&read(&one.join("config.json"))).expect("json");
    let cmaes = &config["optimizer"]["cmaes"];
    assert_eq!((cmaes["evaluations"].as_u64(), cmaes["sigma0"].as_f64()), (Some(40), Some(0.3)), "{config}");
    let history = read(&one.join("history.csv"));
    let mut lines = history.lines();
    let header = lines.next().expect("header");
    assert!(header.starts_with("iteration,evaluations,best_fitness,iteration_best_fitness,mean_fitness,sigma,condition,population,restart,"), "{header}");
    let evaluations: Vec<&str> = lines.map(|l| l.split(',').nth(1).expect("evaluations")).collect();
    assert_eq!(evaluations, ["16", "32", "40"]);
    let params: serde_json::Value = serde_json::from_str(&read(&one.join("best/params.json"))).expect("json");
    assert_eq!(params.as_object().map(|o| o.len()), Some(72));
}

/// Options of one optimiser given to the other, and a resume as the other optimiser, are
/// refused before anything is written.
#[test]
fn optimiser_options_of_the_other_optimiser_are_refused() {
    let dir = tempfile::tempdir().expect("tempdir");
    let refused = |args: &[&str], needles: &[&str]| {
        let run = dir.path().join("never");
        let output = Command::new(env!("CARGO_BIN_EXE_orchestrator"))
            .args(["optimize", "--in-process", "--quiet", "--stop-time", "0.3"])
            .args(args)
            .arg("--run-dir")
            .arg(&run)
            .output()
            .expect("run orchestrator");
        let stderr = String::from_utf8_lossy(&output.stderr);
        assert_eq!(output.status.code(), Some(1), "{args:?}: {stderr}");
        for needle in needles {
            assert!(stderr.contains(needle), "{args:?}: expected {needle:?} in {stderr}");
        }
        assert!(!run.exists(), "{args:?} left a run directory");
    };
    refused(&["--optimizer", "cmaes", "--pso", "seed"], &["--pso", "--optimizer pso"]);
    refused(&["--optimizer", "cmaes", "--raw-coordinates"], &["--raw-coordinates"]);
    refused(&["--optimizer", "cmaes", "--particles", "8"], &["--particles"]);
    refused(&["--optimizer", "pso", "--sigma0", "0.2"], &["--sigma0", "--optimizer cmaes"]);
    refused(&["--optimizer", "pso", "--evaluations", "100"], &["--evaluations"]);
    // Without --optimizer the options choose it: the swarm's and CMA-ES's together are refused.
    refused(&["--particles", "8", "--restarts", "2"], &["--restarts"]);
    refused(&["--optimizer", "cmaes", "--sigma0", "0"], &["sigma0"]);

    // A finished CMA-ES run resumed as a swarm, and a swarm run as CMA-ES: refused, the run's
    // files untouched.
    let (cmaes_run, swarm_run) = (dir.path().join("cmaes"), dir.path().join("swarm"));
    assert!(cmaes(&cmaes_run, "1", &["--evaluations", "16"]).status.success());
    assert!(optimize(&swarm_run, "1").status.success());
    for (run, args, needle) in [
        (&cmaes_run, vec!["--optimizer", "pso"], "--optimizer pso cannot resume it"),
        (&cmaes_run, vec!["--pso", "spso2011"], "--pso is an option of --optimizer pso"),
        (&swarm_run, vec!["--optimizer", "cmaes"], "--optimizer cmaes cannot resume it"),
        (&swarm_run, vec!["--restarts", "1"], "--restarts is an option of --optimizer cmaes"),
    ] {
        let before = std::fs::read(run.join("history.csv")).expect("history");
        let output = Command::new(env!("CARGO_BIN_EXE_orchestrator"))
            .args(["optimize", "--quiet"])
            .args(&args)
            .arg("--resume")
            .arg(run)
            .output()
            .expect("run orchestrator");
        let stderr = String::from_utf8_lossy(&output.stderr);
        assert_eq!(output.status.code(), Some(1), "{args:?}: {stderr}");
        assert!(stderr.contains(needle) && stderr.contains(run.to_str().expect("utf8")), "{args:?}: {stderr}");
        assert_eq!(std::fs::read(run.join("history.csv")).expect("history"), before, "{args:?} touched the run");
    }
}

/// `bench-optimize --compare-optimizers` on a tiny budget: both optimisers per seed, the
/// table and the JSON with the walkers at h, h/2, h/4 and the first walker's evaluation.
#[test]
fn bench_optimize_compares_the_swarm_with_cmaes() {
    let dir = tempfile::tempdir().expect("tempdir");
    let out = dir.path().join("compare");
    let output = Command::new(env!("CARGO_BIN_EXE_orchestrator"))
        .args(["bench-optimize", "--compare-optimizers", "--seeds", "2", "--evaluations", "24", "--particles", "8"])
        .args(["--population", "6", "--out-dir"])
        .arg(&out)
        .output()
        .expect("run orchestrator");
    assert!(output.status.success(), "{}", String::from_utf8_lossy(&output.stderr));
    let report: serde_json::Value =
        serde_json::from_str(&std::fs::read_to_string(out.join("compare.json")).expect("compare.json")).expect("json");
    let runs = report["runs"].as_array().expect("runs");
    let names: Vec<_> = runs.iter().map(|r| (r["optimizer"].as_str(), r["seed"].as_u64(), r["evaluations"].as_u64())).collect();
    assert_eq!(
        names,
        [(Some("pso"), Some(1), Some(24)), (Some("cmaes"), Some(1), Some(24)), (Some("pso"), Some(2), Some(24)), (Some("cmaes"), Some(2), Some(24))]
    );
    for o in report["optimizers"].as_array().expect("optimizers") {
        assert_eq!(o["runs"], 2, "{o}");
        assert!(o["walkers_at_quarter_h"].as_u64().is_some_and(|w| w <= 2), "{o}");
    }
    let table = std::fs::read_to_string(out.join("compare.md")).expect("compare.md");
    assert!(table.contains("| pso |") && table.contains("| cmaes |"), "{table}");
    // Each run is a run directory of its own, resumable and plotted like any other.
    assert!(out.join("cmaes-seed-2/history.csv").is_file());

    let refused = Command::new(env!("CARGO_BIN_EXE_orchestrator"))
        .args(["bench-optimize", "--sigma0", "0.2", "--iterations", "0"])
        .output()
        .expect("run orchestrator");
    let stderr = String::from_utf8_lossy(&refused.stderr);
    assert!(refused.status.code() == Some(1) && stderr.contains("--compare-optimizers"), "{stderr}");
}

/// CMA-ES through the real FMUs (built by `cargo xtask fmu`, as for tests/fmus.rs): a few
/// generations on two threads, its best replayed.
#[test]
fn optimize_with_cmaes_through_fmus() {
    common::fmu_dir();
    let dir = tempfile::tempdir().expect("tempdir");
    let run = dir.path().join("run");
    let output = Command::new(env!("CARGO_BIN_EXE_orchestrator"))
        .args(["optimize", "--quiet", "--optimizer", "cmaes", "--evaluations", "24", "--population", "8"])
        .args(["--stop-time", "0.3", "--threads", "2", "--run-dir"])
        .arg(&run)
        .output()
        .expect("run orchestrator");
    assert!(output.status.success(), "{}", String::from_utf8_lossy(&output.stderr));
    for file in ["history.csv", "best.json", "best/params.json", "best/walk.csv", "best/summary.json"] {
        assert!(run.join(file).is_file(), "{file} missing");
    }
    let config = std::fs::read_to_string(run.join("config.json")).expect("config.json");
    assert!(config.contains("\"cmaes\"") && config.contains("\"in_process\": false"), "{config}");
}

/// The effort fitness at a requested speed through the real FMUs, with each optimiser: the CPG
/// frequency joins the 72 knots as a 73rd parameter within its default bounds, the run records
/// the effort metrics, and its best gait carries `cpg.frequency` and the force analysis.
#[test]
fn effort_at_a_speed_through_fmus_with_each_optimiser() {
    common::fmu_dir();
    let dir = tempfile::tempdir().expect("tempdir");
    for (optimiser, budget) in [("pso", ["--particles", "6", "--iterations", "2"]), ("cmaes", ["--population", "6", "--evaluations", "12"])] {
        let run = dir.path().join(optimiser);
        let output = Command::new(env!("CARGO_BIN_EXE_orchestrator"))
            .args(["optimize", "--quiet", "--fitness", "effort", "--speed", "1.1", "--optimizer", optimiser])
            .args(budget)
            .args(["--stop-time", "1.5", "--threads", "2", "--run-dir"])
            .arg(&run)
            .output()
            .expect("run orchestrator");
        assert!(output.status.success(), "{optimiser}: {}", String::from_utf8_lossy(&output.stderr));
        let config: serde_json::Value =
            serde_json::from_str(&std::fs::read_to_string(run.join("config.json")).expect("config.json")).expect("json");
        let objective = &config["objective"];
        assert_eq!(objective["fitness"], "effort", "{config}");
        assert_eq!(objective["speed"], 1.1, "{config}");
        assert_eq!(objective["frequency_bounds"], serde_json::json!([0.5, 1.3]), "{config}");
        assert_eq!(config["problem"]["bounds"].as_array().map(Vec::len), Some(73), "{optimiser}: 73 parameters");
        let history = std::fs::read_to_string(run.join("history.csv")).expect("history.csv");
        for column in ["effort_Nms_max", "steady_speed_mps_mean", "torque_squared_N2m2s_max", "peak_grf_bw_max"] {
            assert!(history.lines().next().is_some_and(|h| h.contains(column)), "{optimiser}: no {column} in history.csv");
        }
        let params: serde_json::Value =
            serde_json::from_str(&std::fs::read_to_string(run.join("best/params.json")).expect("params.json")).expect("json");
        let frequency = params["cpg.frequency"].as_f64().expect("cpg.frequency in best/params.json");
        assert!((0.5..=1.3).contains(&frequency), "{frequency}");
        let summary: serde_json::Value =
            serde_json::from_str(&std::fs::read_to_string(run.join("best/summary.json")).expect("summary.json")).expect("json");
        assert!(summary["metrics"]["body_mass"].as_f64().is_some_and(|m| (m - 75.0).abs() < 1e-9), "{summary}");
        assert!(run.join("best/walk_grf.png").is_file(), "{optimiser}: no walk_grf.png");
        assert!(run.join("best/walk_torque_speed.png").is_file(), "{optimiser}: no walk_torque_speed.png");
        // The viewer page, with best/summary.json's outcome in its summary panel.
        let page = std::fs::read_to_string(run.join("best/walk_viewer.html")).expect("best/walk_viewer.html");
        assert!(page.contains("[\"active torque\",\"") && !page.contains("[\"fitness\",\"—\"]"), "{optimiser}: no outcome in the page's summary");
        assert_eq!(summary["gait"]["torque_speed"].as_array().map(Vec::len), Some(3), "{optimiser}: hip, knee, ankle envelopes");
    }
}

/// Without `--optimizer`, the effort fitness runs CMA-ES (the better of the two on it in the
/// comparison of docs/gaits.md), Eq. 10 the swarm; the options of one optimiser choose it.
#[test]
fn the_default_optimiser_follows_the_fitness_and_the_options_given() {
    let dir = tempfile::tempdir().expect("tempdir");
    for (i, (args, expected)) in [
        (&["--fitness", "effort", "--evaluations", "8"][..], "cmaes"),
        (&["--fitness", "effort", "--particles", "4", "--iterations", "1"][..], "pso"),
        (&["--fitness", "eq10", "--particles", "4", "--iterations", "1"][..], "pso"),
        (&["--fitness", "eq10", "--evaluations", "8"][..], "cmaes"),
    ]
    .into_iter()
    .enumerate()
    {
        let run = dir.path().join(format!("run-{i}"));
        let output = Command::new(env!("CARGO_BIN_EXE_orchestrator"))
            .args(["optimize", "--in-process", "--quiet", "--stop-time", "1.5", "--threads", "1"])
            .args(args)
            .arg("--run-dir")
            .arg(&run)
            .output()
            .expect("run orchestrator");
        assert!(output.status.success(), "{args:?}: {}", String::from_utf8_lossy(&output.stderr));
        let config: serde_json::Value =
            serde_json::from_str(&std::fs::read_to_string(run.join("config.json")).expect("config.json")).expect("json");
        let kind = config["optimizer"].as_object().and_then(|o| o.keys().next().cloned()).unwrap_or_default();
        assert_eq!(kind, expected, "{args:?}: {}", config["optimizer"]);
    }
}
