//! `orchestrator robustness` and `optimize --robust` (#21): a short scan through the FMUs and on
//! the in-process cores, their agreement, the survival rule, a robust optimisation, bad input.

use std::path::{Path, PathBuf};

mod common;

fn text(path: &Path) -> &str {
    path.to_str().expect("a UTF-8 path")
}

fn gait() -> PathBuf {
    Path::new(env!("CARGO_MANIFEST_DIR")).join("gaits/effort-1.33.json")
}

fn write(dir: &Path, name: &str, contents: &str) -> PathBuf {
    let path = dir.join(name);
    std::fs::write(&path, contents).expect("write");
    path
}

fn report(dir: &Path) -> serde_json::Value {
    serde_json::from_str(&std::fs::read_to_string(dir.join("robustness.json")).expect("robustness.json")).expect("json")
}

/// A small battery: a push small and one far too large for the gait, at one phase, and a payload.
const SMALL: &str = "[scan.push-forward]\ngrid = [10, 150]\nphases = [0.25]\n[scan.payload]\ngrid = [5]\n";

#[test]
fn a_short_scan_through_the_fmus_matches_the_cores_and_scores_a_fall() {
    let fmu_dir = common::fmu_dir();
    let dir = tempfile::tempdir().expect("tempdir");
    let battery = write(dir.path(), "battery.toml", SMALL);
    let (fmi, cores) = (dir.path().join("fmi"), dir.path().join("cores"));
    let gait = gait();
    for (out, extra) in [(&fmi, None), (&cores, Some("--in-process"))] {
        let mut args = vec![
            "robustness", "--params", text(&gait), "--battery", text(&battery), "--out-dir", text(out), "--threads", "2",
            "--fmu-dir", text(&fmu_dir), "--plot-case", "push-forward:150:0.25",
        ];
        args.extend(extra);
        let output = common::cli(&args);
        let stdout = String::from_utf8_lossy(&output.stdout);
        assert!(output.status.success(), "{stdout}\n{}", String::from_utf8_lossy(&output.stderr));
        assert!(stdout.contains("push-forward") && stdout.contains("payload"), "{stdout}");
        for file in ["robustness.json", "survival_map.png", "case_push-forward_150_at_25.csv", "case_push-forward_150_at_25_stick_figures.png"] {
            assert!(out.join(file).is_file(), "{file} missing in {}", out.display());
        }
        // The viewer page draws the push (1500 N forward for 0.1 s), which the CSV does not hold.
        let page = std::fs::read_to_string(out.join("case_push-forward_150_at_25_viewer.html")).expect("the viewer page");
        assert!(page.contains("\"pushes\":[{\"from_s\":") && page.contains("\"force_n\":[1500.0,0.0]"), "no push in the page");
    }
    let (a, b) = (report(&fmi), report(&cores));
    assert_eq!(a["cases"], b["cases"], "the FMUs and the cores give the same runs");
    let kinds = a["kinds"].as_array().expect("kinds");
    let push = &kinds[0];
    assert_eq!(push["kind"], "push-forward");
    // 150 N·s (2 m/s of the body's momentum in 0.1 s) fells the walker; 10 N·s does not.
    assert_eq!(push["survived"], serde_json::json!([[true, false]]));
    assert_eq!(push["limit"], 10.0);
    let fall = &a["cases"][2];
    assert_eq!(fall["survived"], false);
    assert_ne!(fall["stop"], "completed", "{fall}");
    assert!(fall["push_started_s"].as_f64().expect("pushed") >= 4.0);
    assert_eq!(a["nominal"]["survived"], true);
    assert_eq!(kinds[1]["limit"], 5.0);
}

#[test]
fn bad_batteries_and_cases_are_refused_before_anything_runs() {
    let dir = tempfile::tempdir().expect("tempdir");
    for (contents, needle) in [
        ("[scan.kerb]\ngrid = [1]\n", "unknown kind [scan.kerb]"),
        ("[scan.step-up]\ngrid = []\n", "the grid is empty"),
        ("combine = \"worst\"\n", "nothing to scan"),
    ] {
        let battery = write(dir.path(), "bad.toml", contents);
        let out = dir.path().join("out");
        let output = common::cli(&["robustness", "--in-process", "--battery", text(&battery), "--out-dir", text(&out)]);
        let stderr = String::from_utf8_lossy(&output.stderr);
        assert_eq!(output.status.code(), Some(1), "{contents}: {stderr}");
        assert!(stderr.contains(needle), "{contents}: {stderr}");
        assert!(!out.exists(), "nothing is written for a refused battery");
    }
    let output = common::cli(&["robustness", "--in-process", "--stop-time", "2", "--battery", text(&write(dir.path(), "p.toml", SMALL))]);
    assert!(String::from_utf8_lossy(&output.stderr).contains("a push waits 4 s"), "{}", String::from_utf8_lossy(&output.stderr));
    let output = common::cli(&["robustness", "--in-process", "--plot-case", "push-forward:10"]);
    assert_eq!(output.status.code(), Some(2), "a malformed --plot-case is a usage error");
}

/// The robust optimisation: every candidate is scored on the nominal run and its cases, through
/// the FMUs, the same for any thread count; the cases are recorded and a resume cannot change them.
#[test]
fn a_short_robust_optimisation_through_the_fmus() {
    let fmu_dir = common::fmu_dir();
    let dir = tempfile::tempdir().expect("tempdir");
    let battery = write(
        dir.path(),
        "robust.toml",
        "combine = \"worst\"\n[[case]]\nkind = \"push-backward\"\nmagnitude = 20\nphase = 0.5\n[[case]]\nkind = \"payload\"\nmagnitude = 10\n",
    );
    let run = |name: &str, threads: &str| {
        let run_dir = dir.path().join(name);
        let output = common::cli(&[
            "optimize", "--quiet", "--fitness", "effort", "--optimizer", "cmaes", "--evaluations", "8", "--population", "4",
            "--init", text(&gait()), "--sigma0", "0.02", "--stop-time", "8.5", "--seed", "3", "--threads", threads,
            "--fmu-dir", text(&fmu_dir), "--robust", text(&battery), "--run-dir", text(&run_dir),
        ]);
        assert!(output.status.success(), "{}", String::from_utf8_lossy(&output.stderr));
        run_dir
    };
    let (one, two) = (run("one", "1"), run("two", "2"));
    let read = |p: PathBuf| std::fs::read_to_string(p).expect("read");
    assert_eq!(read(one.join("history.csv")), read(two.join("history.csv")));
    let history = read(one.join("history.csv"));
    assert!(history.lines().next().expect("header").contains("cases_survived"), "{history}");
    let config: serde_json::Value = serde_json::from_str(&read(one.join("config.json"))).expect("json");
    assert_eq!(config["objective"]["robust"]["cases"].as_array().map(Vec::len), Some(2), "{config}");
    let resumed = common::cli(&["optimize", "--resume", text(&one), "--robust", text(&battery)]);
    assert!(String::from_utf8_lossy(&resumed.stderr).contains("--robust cannot change a resumed run"));
    // A battery without cases, or with a push the runs end before, is refused.
    let empty = write(dir.path(), "empty.toml", "[scan.payload]\ngrid = [5]\n");
    let refused = common::cli(&["optimize", "--in-process", "--robust", text(&empty), "--run-dir", text(&dir.path().join("x"))]);
    assert!(String::from_utf8_lossy(&refused.stderr).contains("no [[case]]"));
    let short = common::cli(&[
        "optimize", "--in-process", "--stop-time", "1", "--robust", text(&battery), "--run-dir", text(&dir.path().join("y")),
    ]);
    assert!(String::from_utf8_lossy(&short.stderr).contains("a push waits"), "{}", String::from_utf8_lossy(&short.stderr));
    assert!(!dir.path().join("x").exists() && !dir.path().join("y").exists());
}
