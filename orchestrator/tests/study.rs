//! `orchestrator study` (#23): a grid of short optimisations, killed half-way and started
//! again, ends with the same runs, bit for bit, as one never interrupted; bad study files are
//! refused before anything runs. Needs the FMUs of `cargo xtask fmu`.

use std::path::Path;
use std::process::{Command, Stdio};
use std::time::{Duration, Instant};

mod common;
use common::{cli_in, fmu_dir};

const STUDY: &str = r#"
[base]
particles = 4
iterations = 20
in-process = true
stop-time = 1.5

[grid]
seed = [1, 2]
"body.exo.thigh.mass" = [0, 2.5]
"#;

const RUNS: [&str; 4] = [
    "body.exo.thigh.mass=0_seed=1",
    "body.exo.thigh.mass=0_seed=2",
    "body.exo.thigh.mass=2.5_seed=1",
    "body.exo.thigh.mass=2.5_seed=2",
];

fn study(dir: &Path, out: &str) -> std::process::Output {
    cli_in(dir, &["study", "study.toml", "--threads", "1", "--out-dir", out])
}

fn read(path: &Path) -> Vec<u8> {
    std::fs::read(path).unwrap_or_else(|e| panic!("{}: {e}", path.display()))
}

#[test]
fn a_study_killed_half_way_and_started_again_ends_as_an_uninterrupted_one() {
    let dir = tempfile::tempdir().expect("tempdir");
    std::fs::write(dir.path().join("study.toml"), STUDY).expect("write");
    let whole = study(dir.path(), "whole");
    assert!(whole.status.success(), "{}", String::from_utf8_lossy(&whole.stderr));
    // One Ctrl-C handler serves every run of the study (a second installation was refused).
    assert!(!String::from_utf8_lossy(&whole.stderr).contains("Ctrl-C will not checkpoint"), "{}", String::from_utf8_lossy(&whole.stderr));

    // Killed (SIGKILL) once the second run has started: the first finished, the second not.
    let mut child = Command::new(env!("CARGO_BIN_EXE_orchestrator"))
        .args(["study", "study.toml", "--threads", "1", "--out-dir", "cut"])
        .current_dir(dir.path())
        .env("ORCHESTRATOR_FMU_DIR", fmu_dir())
        .stdout(Stdio::null())
        .stderr(Stdio::null())
        .spawn()
        .expect("spawn");
    let second = dir.path().join("cut/runs").join(RUNS[1]);
    let start = Instant::now();
    while !second.join("config.json").is_file() {
        assert!(start.elapsed() < Duration::from_secs(60), "the second run never started");
        std::thread::sleep(Duration::from_millis(2));
    }
    child.kill().expect("kill");
    child.wait().expect("wait");
    assert!(dir.path().join("cut/runs").join(RUNS[0]).join("best/summary.json").is_file());
    assert!(!second.join("best/summary.json").is_file(), "killed before the second run finished");

    let again = study(dir.path(), "cut");
    let stdout = String::from_utf8_lossy(&again.stdout);
    assert!(again.status.success(), "{stdout}\n{}", String::from_utf8_lossy(&again.stderr));
    assert!(stdout.contains(&format!("[1/4] {}: finished before, skipped", RUNS[0])), "{stdout}");
    assert!(stdout.contains(&format!("[2/4] {}: resuming", RUNS[1])), "{stdout}");
    assert!(stdout.contains(&format!("[3/4] {}: optimising", RUNS[2])), "{stdout}");
    for run in RUNS {
        for file in ["best.json", "history.csv", "best/params.json"] {
            let (a, b) = (dir.path().join("whole/runs").join(run).join(file), dir.path().join("cut/runs").join(run).join(file));
            assert!(read(&a) == read(&b), "{run}/{file} differs from the uninterrupted study's");
        }
    }
    // The same table, but for the directories named in it.
    let table = |name: &str| String::from_utf8(read(&dir.path().join(name).join("study.csv"))).expect("utf-8");
    assert_eq!(table("whole"), table("cut"));
    let rows: Vec<String> = table("whole").lines().map(str::to_owned).collect();
    assert_eq!(rows.len(), 5, "{rows:?}");
    assert!(rows[0].starts_with("run,body.exo.thigh.mass,seed,state,best_fitness,completed,"), "{}", rows[0]);
    assert!(rows[3].starts_with(&format!("{},2.5,1,finished,", RUNS[2])), "{}", rows[3]);
    // The exoskeleton's thighs weigh in: 75 kg + 2 × 2.5 kg.
    let mass = |row: &str| row.split(',').nth(8).and_then(|m| m.parse::<f64>().ok()).expect("total_mass_kg");
    assert_eq!((mass(&rows[1]), mass(&rows[3])), (75.0, 80.0));
    assert!(std::fs::metadata(dir.path().join("whole/study.png")).expect("study.png").len() > 5_000);

    // The same directory with another study: refused, nothing touched.
    std::fs::write(dir.path().join("study.toml"), STUDY.replace("iterations = 20", "iterations = 21")).expect("write");
    let clash = study(dir.path(), "whole");
    let stderr = String::from_utf8_lossy(&clash.stderr);
    assert!(!clash.status.success() && stderr.contains("holds a different study"), "{stderr}");
}

#[test]
fn bad_study_files_are_refused_before_anything_runs() {
    let dir = tempfile::tempdir().expect("tempdir");
    for (text, needle) in [
        ("[grid]\nsed = [1, 2]\n", "unexpected argument '--sed'"),
        ("[grid]\nseed = []\n", "axis \"seed\" has no values"),
        ("[grid]\n", "[grid] has no axis"),
        ("[base]\nseed = 1\n[grid]\nseed = [1]\n", "both in [base] and an axis of [grid]"),
        ("[grid]\nthreads = [1, 2]\n", "the study sets --threads itself"),
        ("[grid]\nsubject = [\"missing.toml\"]\n", "missing.toml"),
        ("[grid]\n\"body.exo.thigh.mass\" = [-1]\n", "exo.thigh.mass"),
        ("[grid]\n\"controller.cpg.frequncy\" = [1]\n", "cpg.frequency"),
        ("[grid]\n\"controller.knee.stiffness.value[2]\" = [1e6]\n", "outside the range"),
        ("[grid]\n\"controller.cpg.coupling\" = [\"strong\"]\n", "a controller parameter is a number"),
        ("[grid]\nseed = [1, \"1\"]\n", "share the name"),
        ("[grid]\nfitness = [\"eq11\"]\n", "eq11"),
        ("[gird]\nseed = [1]\n", "unknown field"),
    ] {
        std::fs::write(dir.path().join("study.toml"), text).expect("write");
        let output = study(dir.path(), "out");
        let stderr = String::from_utf8_lossy(&output.stderr);
        assert!(!output.status.success() && stderr.contains(needle), "{text}: {stderr}");
        assert!(!dir.path().join("out").exists(), "{text}: wrote something");
    }
}

/// A controller parameter as an axis: each run holds it (`optimize --fix`), the search leaves
/// it out (the effort fitness would tune `cpg.frequency`), config.json records it and
/// best/params.json replays it.
#[test]
fn a_controller_parameter_axis_holds_it_in_each_run() {
    let dir = tempfile::tempdir().expect("tempdir");
    let text = "[base]\nfitness = \"effort\"\nparticles = 4\niterations = 3\nin-process = true\nstop-time = 1.5\n\
                [grid]\n\"controller.cpg.frequency\" = [0.8, 1.1]\n";
    std::fs::write(dir.path().join("study.toml"), text).expect("write");
    let output = study(dir.path(), "out");
    assert!(output.status.success(), "{}", String::from_utf8_lossy(&output.stderr));
    for frequency in [0.8, 1.1] {
        let run = dir.path().join(format!("out/runs/controller.cpg.frequency={frequency}"));
        let json = |file: &str| -> serde_json::Value { serde_json::from_slice(&read(&run.join(file))).expect("json") };
        assert_eq!(json("config.json")["objective"]["fixed"]["cpg.frequency"], frequency);
        assert_eq!(json("best/params.json")["cpg.frequency"], frequency);
        let best = json("best.json");
        let position = best["position"].as_array().expect("the best position");
        assert_eq!(position.len(), 72, "the knots alone are searched");
    }
}
