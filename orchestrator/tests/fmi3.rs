//! FMI 3.0 import through the real FMUs: `target/fmu/fmi3/body.fmu` and `controller.fmu`
//! (built by `cargo xtask fmu` beside the FMI 2.0 ones, from the same libraries) walk as the
//! FMI 2.0 FMUs do, bit for bit, alone and mixed with FMI 2.0 FMUs; and FMI 3.0 features the
//! master cannot drive are refused by `check` before anything runs.
//!
//! `cargo test --release -p orchestrator --test fmi3`; the timing of the FMI 3.0 against the
//! FMI 2.0 walking evaluation is `-- --ignored --nocapture fmi3_against_fmi2_timing`.

use std::io::Write;
use std::path::{Path, PathBuf};
use std::process::Command;
use std::time::Instant;

use orchestrator::fmu::FmiVersion;
use orchestrator::system::{load_and_resolve, SystemDescription};
use orchestrator::walking::WalkingEvaluator;
use orchestrator::walking::monolithic;

mod common;
use common::cli;

/// The FMI 2.0 and the FMI 3.0 FMU folders.
fn fmu_dirs() -> (PathBuf, PathBuf) {
    let v2 = orchestrator::locate::default_fmu_dir();
    let v3 = v2.join("fmi3");
    for dir in [&v2, &v3] {
        common::assert_built(dir);
    }
    (v2, v3)
}

const GAIT: &str = concat!(env!("CARGO_MANIFEST_DIR"), "/gaits/eq10-seed1.json");

/// The committed example gait's values, in the controller's parameter order.
fn example_gait() -> Vec<f64> {
    let text = std::fs::read_to_string(GAIT).expect("gait");
    let map: serde_json::Map<String, serde_json::Value> = serde_json::from_str(&text).expect("a JSON object");
    monolithic::controller_parameter_names()
        .iter()
        .map(|name| map.get(name).and_then(|v| v.as_f64()).expect("every controller parameter"))
        .collect()
}

/// The walking system with the body and the controller from the given archives.
fn walking(body: &Path, controller: &Path) -> SystemDescription {
    let mut description = SystemDescription::default_walking(Path::new("unused"));
    for (name, path) in [("body", body), ("controller", controller)] {
        description.fmu.get_mut(name).expect("walking FMU").path = path.to_owned();
    }
    description
}

fn utf8(path: &Path) -> &str {
    path.to_str().expect("a UTF-8 path")
}

/// `orchestrator simulate` on TOML system files: the FMI 3.0 walking system, and both mixed
/// ones, write the FMI 2.0 system's CSV byte for byte (every output at every step, printed
/// to full precision) and the same summary.
#[test]
fn fmi3_and_mixed_systems_simulate_bit_for_bit() {
    let (v2, v3) = fmu_dirs();
    let dir = tempfile::tempdir().expect("tempdir");
    let mut runs = Vec::new();
    for (label, body, controller) in [
        ("2.0 + 2.0", &v2, &v2),
        ("3.0 + 3.0", &v3, &v3),
        ("2.0 body + 3.0 controller", &v2, &v3),
        ("3.0 body + 2.0 controller", &v3, &v2),
    ] {
        let description = walking(&body.join("body.fmu"), &controller.join("controller.fmu"));
        let system_file = dir.path().join(format!("system-{}.toml", runs.len()));
        std::fs::write(&system_file, toml::to_string(&description).expect("toml")).expect("write system");
        let check = cli(&["check", "--system", utf8(&system_file)]);
        assert!(check.status.success(), "{label}: check: {}", String::from_utf8_lossy(&check.stderr));
        let csv = dir.path().join(format!("walk-{}.csv", runs.len()));
        let output = cli(&[
            "simulate", "--system", utf8(&system_file), "--params", GAIT, "--stop-time", "2", "-o", utf8(&csv),
        ]);
        assert!(output.status.success(), "{label}: {}", String::from_utf8_lossy(&output.stderr));
        let stdout = String::from_utf8_lossy(&output.stdout).replace(utf8(&csv), "walk.csv");
        runs.push((label, std::fs::read(&csv).expect("csv"), stdout));
    }
    let (_, reference_csv, reference_summary) = &runs[0];
    assert!(reference_csv.len() > 100_000, "a CSV of 2 s of walking");
    for (label, csv, summary) in &runs[1..] {
        assert!(csv == reference_csv, "{label}: the CSV differs from the FMI 2.0 system's");
        assert_eq!(summary, reference_summary, "{label}");
    }
}

/// `simulate --fmu-dir target/fmu/fmi3`: the default walking system built from the FMI 3.0
/// FMUs, the directory the walking evaluation, `scenario` and `optimize` take too.
#[test]
fn default_system_from_the_fmi3_directory() {
    let (v2, v3) = fmu_dirs();
    let dir = tempfile::tempdir().expect("tempdir");
    let csv = |name: &str| dir.path().join(name);
    for (fmu_dir, name) in [(&v2, "v2.csv"), (&v3, "v3.csv")] {
        let output = cli(&["simulate", "--fmu-dir", utf8(fmu_dir), "--stop-time", "0.5", "-o", utf8(&csv(name))]);
        assert!(output.status.success(), "{}: {}", fmu_dir.display(), String::from_utf8_lossy(&output.stderr));
    }
    assert!(std::fs::read(csv("v2.csv")).expect("v2") == std::fs::read(csv("v3.csv")).expect("v3"));
}

/// The walking evaluation the optimiser runs (10 s, stop rules, fitness) through the FMI 3.0
/// FMUs and the mixed pairs gives the FMI 2.0 result bit for bit, for the example gait (walks
/// 10 s) and the controller's defaults (fall at 2.16 s); the evaluator reused (fmi3Reset)
/// gives the same result again.
#[test]
fn walking_evaluation_through_fmi3_matches_fmi2() {
    let (v2, v3) = fmu_dirs();
    let names = monolithic::controller_parameter_names();
    let evaluator = |body: &Path, controller: &Path| {
        let system = load_and_resolve(&walking(&body.join("body.fmu"), &controller.join("controller.fmu")))
            .expect("the walking system resolves");
        WalkingEvaluator::from_fmus(&system, names).expect("evaluator")
    };
    let system3 = load_and_resolve(&walking(&v3.join("body.fmu"), &v3.join("controller.fmu"))).expect("resolve");
    assert!(system3.fmus.iter().all(|f| f.interface.fmi_version == FmiVersion::V3));
    assert!(system3.warnings.is_empty(), "{:?}", system3.warnings);
    let mut reference = evaluator(&v2, &v2);
    let mut others = [("3.0 + 3.0", evaluator(&v3, &v3)), ("2.0 + 3.0", evaluator(&v2, &v3)), ("3.0 + 2.0", evaluator(&v3, &v2))];
    for params in [example_gait(), monolithic::default_controller_parameters()] {
        let expected = reference.evaluate(&params).expect("FMI 2.0 run");
        for (label, other) in &mut others {
            for run in ["first", "reused"] {
                let outcome = other.evaluate(&params).expect("run");
                assert_eq!(outcome, expected, "{label}, {run} run");
                assert_eq!(outcome.fitness.to_bits(), expected.fitness.to_bits(), "{label}, {run} run");
            }
        }
    }
}

/// A step the FMU fails (the body given a torque of 1e300 N·m, its state turns non-finite)
/// ends the FMI 3.0 run where the FMI 2.0 run ends, with the same CSV, the failure named by
/// its FMI 3.0 call and status.
#[test]
fn failed_fmi3_step_ends_the_run_as_fmi2_does() {
    let (v2, v3) = fmu_dirs();
    let dir = tempfile::tempdir().expect("tempdir");
    let mut outputs = Vec::new();
    for (fmu_dir, version) in [(&v2, "2"), (&v3, "3")] {
        let system = dir.path().join(format!("failing-{version}.toml"));
        let text = format!(
            "step = 0.001\nstop_time = 0.5\n[fmu.body]\npath = {:?}\n[fmu.body.parameters]\n\"hip_l.torque\" = 1e300\n",
            utf8(&fmu_dir.join("body.fmu"))
        );
        std::fs::write(&system, text).expect("write");
        let csv = dir.path().join(format!("failing-{version}.csv"));
        let output = cli(&["simulate", "--system", utf8(&system), "-o", utf8(&csv)]);
        let stderr = String::from_utf8_lossy(&output.stderr);
        assert!(!output.status.success(), "FMI {version}: the run did not fail");
        let expected = format!("instance \"body\": fmi{version}DoStep failed: fmi{version}Error");
        assert!(stderr.contains(&expected), "FMI {version}: {stderr}");
        outputs.push(std::fs::read(&csv).expect("csv"));
    }
    assert!(outputs[0] == outputs[1], "the failed runs' CSVs differ");
}

/// Writes an FMU archive with the given model description and (name, contents) entries.
fn fmu_with(description: &str, entries: &[(&str, &[u8])]) -> tempfile::NamedTempFile {
    let mut file = tempfile::Builder::new().suffix(".fmu").tempfile().expect("temp file");
    {
        let mut writer = zip::ZipWriter::new(&mut file);
        let options = zip::write::SimpleFileOptions::default();
        writer.start_file("modelDescription.xml", options).expect("entry");
        writer.write_all(description.as_bytes()).expect("write");
        for (name, data) in entries {
            writer.start_file(*name, options).expect("entry");
            writer.write_all(data).expect("write");
        }
        writer.finish().expect("finish zip");
    }
    file
}

/// A hand-written FMI 3.0 description with `variables` (no binary: `check` never loads one).
fn description3(variables: &str) -> String {
    format!(
        r#"<?xml version="1.0" encoding="UTF-8"?>
<fmiModelDescription fmiVersion="3.0" modelName="odd" instantiationToken="{{1}}">
  <CoSimulation modelIdentifier="odd" hasEventMode="true"/>
  <ModelVariables>
    <Float64 name="u" valueReference="1" causality="input" start="0"/>
    {variables}
  </ModelVariables>
  <ModelStructure/>
</fmiModelDescription>"#
    )
}

/// `check` on a system with an FMI 3.0 FMU that has a feature the master cannot drive fails
/// before anything runs, naming the feature, the variable and the FMU.
#[test]
fn check_refuses_unsupported_fmi3_features_by_name() {
    let (v2, _) = fmu_dirs();
    let dir = tempfile::tempdir().expect("tempdir");
    for (variables, needles) in [
        (r#"<Float64 name="a" valueReference="2" causality="output"><Dimension start="3"/></Float64>"#, &["array variable", "\"a\""][..]),
        (r#"<Clock name="tick" valueReference="2" causality="input" intervalVariability="triggered"/>"#, &["clock variable", "\"tick\"", "Event Mode"]),
        (r#"<Float64 name="y" valueReference="2" causality="output" variability="discrete" clocks="3"/>"#, &["clocked variable", "\"y\""]),
        (r#"<UInt64 name="n" valueReference="2" causality="structuralParameter" variability="fixed" start="3"/>"#, &["structural parameter", "\"n\""]),
    ] {
        let fmu = fmu_with(&description3(variables), &[]);
        let system = format!(
            "step = 0.001\nstop_time = 0.01\n[fmu.odd]\npath = {:?}\n[fmu.body]\npath = {:?}\n",
            utf8(fmu.path()),
            utf8(&v2.join("body.fmu"))
        );
        let system_file = dir.path().join("odd.toml");
        std::fs::write(&system_file, system).expect("write");
        let output = cli(&["check", "--system", utf8(&system_file)]);
        let stderr = String::from_utf8_lossy(&output.stderr);
        assert!(!output.status.success(), "{variables}: accepted");
        for needle in needles.iter().chain(&["not supported", utf8(fmu.path())]) {
            assert!(stderr.contains(needle), "{variables}: {stderr:?} lacks {needle:?}");
        }
    }
}

/// A connected variable of a type the master does not carry (here an FMI 3.0 UInt64 output
/// into a UInt64 input) is refused by `check`; so is a parameter of such a type given a value.
#[test]
fn check_refuses_connections_and_values_of_types_the_master_does_not_handle() {
    let dir = tempfile::tempdir().expect("tempdir");
    let source = fmu_with(
        &description3(r#"<UInt64 name="count" valueReference="2" causality="output"/>"#).replace("odd", "source"),
        &[],
    );
    let sink = fmu_with(
        &description3(r#"<UInt64 name="count" valueReference="2" causality="input" start="0"/>
    <Float32 name="gain" valueReference="3" causality="parameter" variability="fixed" start="1"/>"#)
        .replace("odd", "sink"),
        &[],
    );
    let write = |extra: &str| {
        let file = dir.path().join("system.toml");
        let text = format!(
            "step = 0.001\nstop_time = 0.01\nconnect_by_name = false\n[[connection]]\nfrom = \"source.count\"\nto = \"sink.count\"\n[fmu.source]\npath = {:?}\n[fmu.sink]\npath = {:?}\n{extra}",
            utf8(source.path()),
            utf8(sink.path())
        );
        std::fs::write(&file, text).expect("write");
        file
    };
    let output = cli(&["check", "--system", utf8(&write(""))]);
    let stderr = String::from_utf8_lossy(&output.stderr);
    assert!(!output.status.success() && stderr.contains("source.count -> sink.count") && stderr.contains("UInt64"), "{stderr}");
    let output = cli(&["check", "--system", utf8(&write("[fmu.sink.parameters]\ngain = 2.0\n"))]);
    let stderr = String::from_utf8_lossy(&output.stderr);
    assert!(!output.status.success() && stderr.contains("gain") && stderr.contains("Float32"), "{stderr}");
    assert!(stderr.contains("it is a Float32 variable, and the master sets Real (Float64), Integer (Int32) and Boolean values only"), "{stderr}");
}

/// The library is looked up under FMI 3.0's platform folder (`x86_64-linux` here): the same
/// FMI 3.0 body with its library under FMI 2.0's `linux64` is refused, naming the path.
#[cfg(all(target_os = "linux", target_arch = "x86_64"))]
#[test]
fn fmi3_binary_is_looked_up_under_the_fmi3_platform_folder() {
    let (_, v3) = fmu_dirs();
    let extracted = orchestrator::fmu::extract(&v3.join("body.fmu")).expect("extract");
    let library = std::fs::read(extracted.dir.path().join("binaries/x86_64-linux/body.so")).expect("library");
    let misplaced = fmu_with(&extracted.model_description_xml, &[("binaries/linux64/body.so", &library)]);
    let Err(err) = orchestrator::fmu::load(misplaced.path(), "body") else { panic!("loaded without an x86_64-linux binary") };
    assert!(err.to_string().contains("binaries/x86_64-linux/body.so"), "{err}");
    let placed = fmu_with(&extracted.model_description_xml, &[("binaries/x86_64-linux/body.so", &library)]);
    let slave = orchestrator::fmu::load(placed.path(), "body").expect("loads");
    assert_eq!(slave.interface().fmi_version, FmiVersion::V3);
}

/// The figure of the brief: the walking evaluation (example gait, 10 s at h = 1 ms) through
/// the FMI 3.0 FMUs against the FMI 2.0 FMUs, timed in interleaved rounds in one process
/// (which one goes first alternates), reported as the median of the per-round ratios.
#[test]
#[ignore = "a timing, not a check: run with --ignored --nocapture"]
fn fmi3_against_fmi2_timing() {
    let (v2, v3) = fmu_dirs();
    let names = monolithic::controller_parameter_names();
    let evaluator = |dir: &Path| {
        let system = load_and_resolve(&SystemDescription::default_walking(dir)).expect("resolve");
        WalkingEvaluator::from_fmus(&system, names).expect("evaluator")
    };
    let (mut fmi2, mut fmi3) = (evaluator(&v2), evaluator(&v3));
    let rounds: usize = std::env::var("FMI3_TIMING_ROUNDS").ok().and_then(|s| s.parse().ok()).unwrap_or(40);
    for (label, params) in [("walking gait", example_gait()), ("default parameters", monolithic::default_controller_parameters())] {
        let expected = fmi2.evaluate(&params).expect("warm-up");
        assert_eq!(fmi3.evaluate(&params).expect("warm-up"), expected);
        let time = |evaluator: &mut WalkingEvaluator| {
            let start = Instant::now();
            std::hint::black_box(evaluator.evaluate(&params).expect("run"));
            start.elapsed().as_secs_f64()
        };
        let (mut t2, mut t3) = (Vec::with_capacity(rounds), Vec::with_capacity(rounds));
        for round in 0..rounds {
            if round % 2 == 0 {
                t2.push(time(&mut fmi2));
                t3.push(time(&mut fmi3));
            } else {
                t3.push(time(&mut fmi3));
                t2.push(time(&mut fmi2));
            }
        }
        let median = |mut v: Vec<f64>| {
            v.sort_by(f64::total_cmp);
            v[v.len() / 2]
        };
        let fastest = |v: &[f64]| v.iter().copied().fold(f64::INFINITY, f64::min);
        let ratio = median(t3.iter().zip(&t2).map(|(a, b)| a / b).collect());
        println!(
            "{label} ({:.2} s simulated, {rounds} interleaved rounds): FMI 2.0 median {:.3} ms, fastest {:.3} ms; FMI 3.0 median {:.3} ms, fastest {:.3} ms; FMI 3.0 / FMI 2.0: {:+.1} % (median of round ratios), {:+.1} % (fastest against fastest)",
            expected.metrics.time,
            median(t2.clone()) * 1e3,
            fastest(&t2) * 1e3,
            median(t3.clone()) * 1e3,
            fastest(&t3) * 1e3,
            (ratio - 1.0) * 100.0,
            (fastest(&t3) / fastest(&t2) - 1.0) * 100.0
        );
    }
}

/// `inspect` names the FMI version, and a reader that goes away (as `| head -1` does) ends it
/// quietly instead of making println! panic: the pipe is closed before the FMU is even
/// extracted, so every line it prints meets a pipe with no reader.
#[test]
fn inspect_names_the_version_and_survives_a_closed_pipe() {
    let (v2, v3) = fmu_dirs();
    for (dir, version) in [(&v2, "FMI 2.0"), (&v3, "FMI 3.0")] {
        let output = cli(&["inspect", utf8(&dir.join("body.fmu"))]);
        let stdout = String::from_utf8_lossy(&output.stdout);
        assert!(output.status.success() && stdout.lines().next().is_some_and(|l| l.contains(&format!("{version} Co-Simulation"))), "{stdout}");
    }
    let mut child = Command::new(env!("CARGO_BIN_EXE_orchestrator"))
        .args(["inspect", utf8(&v3.join("body.fmu"))])
        .stdout(std::process::Stdio::piped())
        .stderr(std::process::Stdio::piped())
        .spawn()
        .expect("run orchestrator");
    drop(child.stdout.take());
    let output = child.wait_with_output().expect("wait");
    let stderr = String::from_utf8_lossy(&output.stderr);
    assert!(!stderr.contains("panicked"), "a closed pipe made the CLI panic: {stderr}");
}
