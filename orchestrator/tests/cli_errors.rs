//! Bad input gives a clear error and a non-zero exit status, never a panic. These tests need
//! no built FMUs: they use hand-made archives.

use std::io::Write;
use std::path::Path;
use std::process::Command;

use zip::write::SimpleFileOptions;

const MODEL_DESCRIPTION: &str = r#"<?xml version="1.0" encoding="UTF-8"?>
<fmiModelDescription fmiVersion="2.0" modelName="toy" guid="{0}">
  <CoSimulation modelIdentifier="toy"/>
  <ModelVariables>
    <ScalarVariable name="u" valueReference="0" causality="input"><Real start="0"/></ScalarVariable>
    <ScalarVariable name="y" valueReference="1" causality="output"><Real/></ScalarVariable>
    <ScalarVariable name="k" valueReference="2" causality="parameter" variability="fixed"><Real start="1"/></ScalarVariable>
  </ModelVariables>
  <ModelStructure><Outputs><Unknown index="2" dependencies=""/></Outputs></ModelStructure>
</fmiModelDescription>"#;

fn write_zip(path: &Path, entries: &[(&str, &[u8])]) {
    let file = std::fs::File::create(path).expect("create zip");
    let mut writer = zip::ZipWriter::new(file);
    for (name, data) in entries {
        writer.start_file(*name, SimpleFileOptions::default()).expect("entry");
        writer.write_all(data).expect("write");
    }
    writer.finish().expect("finish");
}

/// Runs the CLI; returns (exit code, stderr).
fn run(args: &[&str]) -> (Option<i32>, String) {
    let output = Command::new(env!("CARGO_BIN_EXE_orchestrator"))
        .args(args)
        .output()
        .expect("run orchestrator");
    let stderr = String::from_utf8_lossy(&output.stderr).into_owned();
    assert!(!stderr.contains("panicked"), "the CLI panicked: {stderr}");
    (output.status.code(), stderr)
}

fn assert_fails_with(args: &[&str], needles: &[&str]) {
    let (code, stderr) = run(args);
    assert_eq!(code, Some(1), "exit status for {args:?}; stderr: {stderr}");
    assert!(stderr.lines().any(|l| l.starts_with("error: ")), "{stderr}");
    for needle in needles {
        assert!(stderr.contains(needle), "{args:?}: expected {needle:?} in: {stderr}");
    }
}

#[test]
fn missing_fmu_file() {
    assert_fails_with(&["inspect", "/nonexistent/dir/model.fmu"], &["/nonexistent/dir/model.fmu", "cannot read"]);
}

#[test]
fn missing_system_file() {
    assert_fails_with(&["simulate", "--system", "/nonexistent/system.toml"], &["/nonexistent/system.toml"]);
}

#[test]
fn missing_fmu_referenced_by_the_system() {
    let dir = tempfile::tempdir().expect("tempdir");
    let system = dir.path().join("system.toml");
    std::fs::write(&system, "step = 0.001\nstop_time = 1.0\n[fmu.body]\npath = \"absent.fmu\"\n").expect("write");
    assert_fails_with(&["simulate", "--system", system.to_str().expect("utf8")], &["absent.fmu"]);
}

#[test]
fn corrupt_zip() {
    let dir = tempfile::tempdir().expect("tempdir");
    let fmu = dir.path().join("corrupt.fmu");
    std::fs::write(&fmu, b"PK\x03\x04 this is not really a zip archive").expect("write");
    assert_fails_with(&["inspect", fmu.to_str().expect("utf8")], &["corrupt.fmu", "not a valid FMU (zip) archive"]);
}

#[test]
fn path_traversal_entry() {
    let dir = tempfile::tempdir().expect("tempdir");
    let fmu = dir.path().join("evil.fmu");
    write_zip(
        &fmu,
        &[("modelDescription.xml", MODEL_DESCRIPTION.as_bytes()), ("../../escaped.txt", b"pwned")],
    );
    assert_fails_with(&["inspect", fmu.to_str().expect("utf8")], &["evil.fmu", "path traversal", "../../escaped.txt"]);
    assert!(!dir.path().join("../escaped.txt").exists());
}

fn toy_system(dir: &Path, extra: &str) -> std::path::PathBuf {
    write_zip(&dir.join("toy.fmu"), &[("modelDescription.xml", MODEL_DESCRIPTION.as_bytes())]);
    let system = dir.join("system.toml");
    std::fs::write(&system, format!("step = 0.01\nstop_time = 1.0\n{extra}\n[fmu.toy]\npath = \"toy.fmu\"\n")).expect("write");
    system
}

#[test]
fn system_naming_an_unknown_variable() {
    let dir = tempfile::tempdir().expect("tempdir");
    let system = toy_system(dir.path(), "record = [\"toy.nonexistent\"]");
    assert_fails_with(&["check", system.to_str().expect("utf8")], &["\"toy\"", "\"nonexistent\""]);
}

#[test]
fn a_mistyped_variable_is_named_with_the_closest_valid_one() {
    let dir = tempfile::tempdir().expect("tempdir");
    let system = toy_system(dir.path(), "");
    let text = std::fs::read_to_string(&system).expect("read");
    std::fs::write(&system, format!("{text}[fmu.toy.parameters]\nkk = 2.0\n")).expect("write");
    assert_fails_with(&["check", system.to_str().expect("utf8")], &["has no variable \"kk\"", "did you mean \"k\"?"]);
    // Nothing near enough: no guess.
    let system = toy_system(dir.path(), "record = [\"toy.velocity\"]");
    let (_, stderr) = run(&["check", system.to_str().expect("utf8")]);
    assert!(stderr.contains("\"velocity\"") && !stderr.contains("did you mean"), "{stderr}");
}

#[test]
fn fmus_not_built_yet_name_the_command_that_builds_them() {
    let dir = tempfile::tempdir().expect("tempdir");
    let (code, stderr) = run(&["simulate", "--fmu-dir", dir.path().to_str().expect("utf8"), "--stop-time", "0.01"]);
    assert_eq!(code, Some(1), "{stderr}");
    assert!(stderr.contains("body.fmu") && stderr.contains("cargo xtask fmu") && stderr.contains("ORCHESTRATOR_FMU_DIR"), "{stderr}");
}

#[test]
fn nan_parameter() {
    let dir = tempfile::tempdir().expect("tempdir");
    let system = toy_system(dir.path(), "[fmu.toy.parameters]\nk = nan");
    assert_fails_with(&["check", system.to_str().expect("utf8")], &["toy.k", "not a finite number"]);
}

#[test]
fn valid_toy_system_checks_with_a_warning() {
    let dir = tempfile::tempdir().expect("tempdir");
    let system = toy_system(dir.path(), "");
    let (code, stderr) = run(&["check", system.to_str().expect("utf8")]);
    assert_eq!(code, Some(0), "{stderr}");
    assert!(stderr.contains("warning: input toy.u is not connected"), "{stderr}");
}

#[test]
fn fmu_without_binary_for_this_platform() {
    let dir = tempfile::tempdir().expect("tempdir");
    let system = toy_system(dir.path(), "");
    assert_fails_with(&["simulate", "--system", system.to_str().expect("utf8")], &["toy.fmu", "binaries/"]);
}

/// A binary that is a shared library but no FMU (here the C maths library): the missing FMI
/// functions are named when the FMU is loaded (the `fmi` crate's own wrappers would panic at
/// the first call).
#[cfg(all(target_os = "linux", target_arch = "x86_64"))]
#[test]
fn fmu_whose_binary_exports_no_fmi_function() {
    let candidates = ["/lib/x86_64-linux-gnu/libm.so.6", "/usr/lib/x86_64-linux-gnu/libm.so.6", "/lib64/libm.so.6", "/usr/lib64/libm.so.6"];
    let Some(library) = candidates.iter().find_map(|p| std::fs::read(p).ok()) else {
        panic!("no libm.so.6 at any of {candidates:?}");
    };
    let dir = tempfile::tempdir().expect("tempdir");
    write_zip(
        &dir.path().join("toy.fmu"),
        &[("modelDescription.xml", MODEL_DESCRIPTION.as_bytes()), ("binaries/linux64/toy.so", &library)],
    );
    let system = dir.path().join("system.toml");
    std::fs::write(&system, "step = 0.01\nstop_time = 1.0\n[fmu.toy]\npath = \"toy.fmu\"\n").expect("write");
    assert_fails_with(
        &["simulate", "--system", system.to_str().expect("utf8")],
        &["toy.fmu", "does not export", "fmi2Instantiate", "fmi2DoStep"],
    );
}

#[test]
fn command_line_mistake_exits_2() {
    let (code, _) = run(&["simulate", "--step", "fast"]);
    assert_eq!(code, Some(2));
    for (fix, needle) in [("cpg.frequency", "expected NAME=VALUE"), ("cpg.coupling=strong", "\"strong\" is not a number")] {
        let (code, stderr) = run(&["optimize", "--fix", fix]);
        assert!(code == Some(2) && stderr.contains(needle), "--fix {fix}: {stderr}");
    }
}

/// A check-step ratio outside (0, 1) is refused before anything runs, and leaves no run
/// directory behind.
#[test]
fn bad_check_step_ratio() {
    let dir = tempfile::tempdir().expect("tempdir");
    for ratio in ["1.5", "0", "NaN"] {
        let run_dir = dir.path().join(format!("run-{ratio}"));
        let run_dir_arg = run_dir.to_string_lossy().into_owned();
        let args = ["optimize", "--in-process", "--quiet", "--particles", "4", "--iterations", "1"];
        let mut args: Vec<&str> = args.to_vec();
        args.extend(["--check-step", ratio, "--run-dir", &run_dir_arg]);
        assert_fails_with(&args, &["check step ratio", "(0, 1)"]);
        assert!(!run_dir.exists(), "{} was created", run_dir.display());
    }
}

/// `--raw-coordinates` shapes SPSO-2011's hypersphere; with the seed variant, which has none,
/// it is refused rather than ignored, before a run directory exists.
#[test]
fn raw_coordinates_without_spso2011() {
    let dir = tempfile::tempdir().expect("tempdir");
    let run_dir = dir.path().join("run");
    let run_dir_arg = run_dir.to_string_lossy().into_owned();
    let args = [
        "optimize", "--in-process", "--quiet", "--particles", "4", "--iterations", "1", "--pso", "seed",
        "--raw-coordinates", "--run-dir", &run_dir_arg,
    ];
    assert_fails_with(&args, &["--raw-coordinates", "spso2011"]);
    assert!(!run_dir.exists(), "{} was created", run_dir.display());
}

/// A speed the walker cannot be asked for, an empty CPG frequency range, a speed or force
/// limit given to a fitness that has none, and bad `--fix` values: clear errors before a run
/// directory exists.
#[test]
fn bad_gait_requests_are_refused_before_anything_is_written() {
    let dir = tempfile::tempdir().expect("tempdir");
    let cases: [(&[&str], &[&str]); 9] = [
        (&["--fitness", "effort", "--speed=-1"], &["requested speed -1", "(0, 3]"]),
        (&["--fitness", "effort", "--speed", "3.5"], &["requested speed 3.5", "(0, 3]"]),
        (&["--fitness", "effort", "--speed", "0"], &["requested speed 0"]),
        (&["--fitness", "effort", "--frequency-bounds", "1.3,0.5"], &["CPG frequency bounds [1.3, 0.5]", "non-empty"]),
        (&["--fitness", "effort", "--frequency-bounds", "0.8,0.8"], &["non-empty"]),
        (&["--fitness", "eq10", "--speed", "1.1"], &["--speed applies to --fitness effort"]),
        (&["--fitness", "eq10", "--grf-limit", "1.4"], &["--grf-limit applies to --fitness effort"]),
        (&["--fix", "cpg.coupling=2", "--fix", "cpg.coupling=3"], &["--fix cpg.coupling is given twice"]),
        (&["--fix", "hip.stifness.value[1]=100"], &["hip.stifness.value[1]", "hip.stiffness.value[1]"]),
    ];
    for (i, (extra, needles)) in cases.iter().enumerate() {
        let run_dir = dir.path().join(format!("run-{i}"));
        let run_dir_arg = run_dir.to_string_lossy().into_owned();
        let mut args: Vec<&str> = vec!["optimize", "--in-process", "--quiet", "--particles", "4", "--iterations", "1"];
        args.extend(extra.iter());
        args.extend(["--run-dir", &run_dir_arg]);
        assert_fails_with(&args, needles);
        assert!(!run_dir.exists(), "{} was created", run_dir.display());
    }
}
