//! `--subject` (#22): a subject file reaches the body FMU through `simulate`, `scenario`,
//! `optimize` (recorded in the run) and `robustness`; a bad one is refused before anything runs.

use std::path::{Path, PathBuf};

mod common;
use common::cli;

fn text(path: &Path) -> &str {
    path.to_str().expect("a UTF-8 path")
}

fn write(dir: &Path, name: &str, contents: &str) -> PathBuf {
    let path = dir.join(name);
    std::fs::write(&path, contents).expect("write");
    path
}

/// The last value of `column` in the CSV at `path`.
fn last(path: &Path, column: &str) -> f64 {
    let text = std::fs::read_to_string(path).expect("csv");
    let mut lines = text.lines();
    let header: Vec<&str> = lines.next().expect("header").split(',').collect();
    let i = header.iter().position(|h| *h == column).unwrap_or_else(|| panic!("no {column} in {header:?}"));
    lines.last().expect("a row").split(',').nth(i).expect("value").parse().expect("number")
}

#[test]
fn a_subject_in_an_exoskeleton_reaches_the_body_fmu() {
    let fmu_dir = common::fmu_dir();
    let dir = tempfile::tempdir().expect("tempdir");
    let subject = write(dir.path(), "s.toml", "height = 1.65\nmass = 60\nexoskeleton = \"indego\"\n");
    let csv = dir.path().join("walk.csv");
    let output = cli(&["simulate", "--fmu-dir", text(&fmu_dir), "--subject", text(&subject), "--stop-time", "0.5", "-o", text(&csv)]);
    assert!(output.status.success(), "{}", String::from_utf8_lossy(&output.stderr));
    // 60 kg of subject and the Indego's 12 kg.
    assert!((last(&csv, "mass.total") - 72.0).abs() < 1e-9, "{}", last(&csv, "mass.total"));
    let scenario = cli(&["scenario", "swing", "--fmu-dir", text(&fmu_dir), "--subject", text(&subject), "--stop-time", "0.2", "--out-dir", text(&dir.path().join("sc"))]);
    assert!(scenario.status.success(), "{}", String::from_utf8_lossy(&scenario.stderr));
    assert!((last(&dir.path().join("sc/swing.csv"), "mass.total") - 72.0).abs() < 1e-9);
    let run = dir.path().join("run");
    let optimize = cli(&[
        "optimize", "--in-process", "--quiet", "--particles", "4", "--iterations", "1", "--stop-time", "0.3", "--subject", text(&subject),
        "--run-dir", text(&run),
    ]);
    assert!(optimize.status.success(), "{}", String::from_utf8_lossy(&optimize.stderr));
    let config: serde_json::Value = serde_json::from_str(&std::fs::read_to_string(run.join("config.json")).expect("config")).expect("json");
    let recorded = &config["objective"]["subject"];
    assert_eq!(recorded["exoskeleton"], "Indego", "{config}");
    assert_eq!(recorded["body"]["subject.mass"], 60.0);
    assert!((last(&run.join("best/walk.csv"), "mass.total") - 72.0).abs() < 1e-9);
    let resumed = cli(&["optimize", "--resume", text(&run), "--subject", text(&subject)]);
    assert!(String::from_utf8_lossy(&resumed.stderr).contains("--subject cannot change a resumed run"));
}

#[test]
fn bad_subjects_are_refused_before_anything_runs() {
    let dir = tempfile::tempdir().expect("tempdir");
    for (contents, needle) in [
        ("height = 2.5\n", "subject.height"),
        ("exoskeleton = \"exo9000\"\n", "unknown exoskeleton \"exo9000\""),
        ("[body]\n\"exo.thigh.mass\" = -3\n", "exo.thigh.mass"),
        ("mass = \"heavy\"\n", "invalid type"),
    ] {
        let subject = write(dir.path(), "bad.toml", contents);
        let out = dir.path().join("out.csv");
        let output = cli(&["simulate", "--subject", text(&subject), "--stop-time", "0.1", "-o", text(&out)]);
        let stderr = String::from_utf8_lossy(&output.stderr);
        assert_eq!(output.status.code(), Some(1), "{contents}: {stderr}");
        assert!(stderr.contains(needle), "{contents}: {stderr}");
        assert!(!out.exists(), "{contents}: nothing runs");
    }
}
