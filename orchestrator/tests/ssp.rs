//! SSP 1.0 packages and the Jacobi coupling, through the CLI and the real FMUs
//! (`target/fmu/body.fmu` and `controller.fmu`, built by `cargo xtask fmu`; the tests fail
//! saying so when they are missing). The type-mismatch case uses hand-made FMUs (model
//! descriptions only: `check` loads no binary).

use std::io::{Read, Write};
use std::path::{Path, PathBuf};
use std::process::Command;

use orchestrator::master::Coupling;
use orchestrator::master::simulate::{controller_parameters_from_json, simulate};
use orchestrator::system::{load_and_resolve, SystemDescription};
use zip::write::SimpleFileOptions;

mod common;
use common::fmu_dir;

fn gait() -> PathBuf {
    Path::new(env!("CARGO_MANIFEST_DIR")).join("gaits").join("eq10-seed1.json")
}

fn text(path: &Path) -> &str {
    path.to_str().expect("a UTF-8 path")
}

/// Runs the CLI; returns (exit code, stdout, stderr). A panic fails the test.
fn run(args: &[&str]) -> (Option<i32>, String, String) {
    let output = Command::new(env!("CARGO_BIN_EXE_orchestrator"))
        .args(args)
        .env("ORCHESTRATOR_FMU_DIR", fmu_dir())
        .output()
        .expect("run orchestrator");
    let stderr = String::from_utf8_lossy(&output.stderr).into_owned();
    assert!(!stderr.contains("panicked"), "the CLI panicked: {stderr}");
    (output.status.code(), String::from_utf8_lossy(&output.stdout).into_owned(), stderr)
}

fn run_ok(args: &[&str]) -> String {
    let (code, stdout, stderr) = run(args);
    assert_eq!(code, Some(0), "{args:?}: {stderr}");
    stdout
}

fn assert_fails_with(args: &[&str], needles: &[&str]) {
    let (code, _, stderr) = run(args);
    assert_eq!(code, Some(1), "exit status for {args:?}; stderr: {stderr}");
    assert!(stderr.lines().any(|l| l.starts_with("error: ")), "{stderr}");
    for needle in needles {
        assert!(stderr.contains(needle), "{args:?}: expected {needle:?} in: {stderr}");
    }
}

/// `export-ssp` of the walking system with the example gait, 2 s; returns the package path.
fn export(dir: &Path) -> PathBuf {
    let package = dir.join("walk.ssp");
    run_ok(&["export-ssp", "--params", text(&gait()), "--stop-time", "2", "-o", text(&package)]);
    package
}

/// The entries of a zip file, in order.
fn entries(path: &Path) -> Vec<(String, Vec<u8>)> {
    let mut archive = zip::ZipArchive::new(std::fs::File::open(path).expect("open")).expect("zip");
    (0..archive.len())
        .map(|i| {
            let mut entry = archive.by_index(i).expect("entry");
            let mut data = Vec::new();
            entry.read_to_end(&mut data).expect("read");
            (String::from_utf8_lossy(entry.name_raw()).into_owned(), data)
        })
        .collect()
}

fn write_zip(path: &Path, entries: &[(String, Vec<u8>)]) {
    let mut writer = zip::ZipWriter::new(std::fs::File::create(path).expect("create"));
    for (name, data) in entries {
        writer.start_file(name.as_str(), SimpleFileOptions::default()).expect("entry");
        writer.write_all(data).expect("write");
    }
    writer.finish().expect("finish");
}

fn ssd_of(package: &Path) -> String {
    let (_, data) = entries(package).into_iter().find(|(n, _)| n == "SystemStructure.ssd").expect("an SSD");
    String::from_utf8(data).expect("UTF-8")
}

/// A copy of `package` (as `name`) whose SSD is `edit` of the original.
fn variant(package: &Path, name: &str, edit: impl Fn(&str) -> String) -> PathBuf {
    let out = package.with_file_name(name);
    let changed: Vec<(String, Vec<u8>)> = entries(package)
        .into_iter()
        .map(|(n, data)| {
            if n == "SystemStructure.ssd" {
                let ssd = String::from_utf8(data).expect("UTF-8");
                let edited = edit(&ssd);
                assert_ne!(edited, ssd, "{name}: the edit changed nothing");
                (n, edited.into_bytes())
            } else {
                (n, data)
            }
        })
        .collect();
    write_zip(&out, &changed);
    out
}

#[test]
fn exported_package_has_the_ssp_layout() {
    let dir = tempfile::tempdir().expect("tempdir");
    let package = export(dir.path());
    let names: Vec<String> = entries(&package).into_iter().map(|(n, _)| n).collect();
    assert_eq!(names, ["SystemStructure.ssd", "resources/body.fmu", "resources/controller.fmu"]);
    let ssd = ssd_of(&package);
    for needle in [
        r#"xmlns:ssd="http://ssp-standard.org/SSP1/SystemStructureDescription""#,
        r#"xmlns:ssc="http://ssp-standard.org/SSP1/SystemStructureCommon""#,
        r#"xmlns:ssv="http://ssp-standard.org/SSP1/SystemStructureParameterValues""#,
        r#"<ssd:Component name="body" source="resources/body.fmu" type="application/x-fmu-sharedlibrary">"#,
        r#"<ssd:Connector name="hip_l.torque" kind="input">"#,
        r#"<ssd:Connection startElement="body" startConnector="hip_l.angle" endElement="controller" endConnector="hip_l.angle"/>"#,
        r#"<ssv:Parameter name="stops.enabled">"#,
        r#"<ssv:Boolean value="true"/>"#,
        r#"<ssd:DefaultExperiment startTime="0.0" stopTime="2.0">"#,
        r#"<osp:FixedStepAlgorithm baseStepSize="0.001"/>"#,
    ] {
        assert!(ssd.contains(needle), "the SSD lacks {needle}");
    }
    // Every one of the controller's 72 gait values, plus the body's start posture and its
    // push held at zero.
    assert_eq!(ssd.matches("<ssv:Parameter ").count(), 72 + 10 + 2, "{ssd}");
    // 12 joint states, 6 torques and the 2 vertical foot loads of the closed-loop CPG.
    assert_eq!(ssd.matches("<ssd:Connection ").count(), 20);
}

/// export-ssp then simulate --system walk.ssp: the trajectory of the TOML walking path, bit for bit.
#[test]
fn round_trip_gives_the_walking_trajectory_bit_for_bit() {
    let dir = tempfile::tempdir().expect("tempdir");
    let package = export(dir.path());
    let (from_ssp, from_walk) = (dir.path().join("ssp.csv"), dir.path().join("walk.csv"));
    let summary = run_ok(&["simulate", "--system", text(&package), "-o", text(&from_ssp)]);
    assert!(summary.contains("fitness:"), "the package keeps the walking roles: {summary}");
    run_ok(&["simulate", "--params", text(&gait()), "--stop-time", "2", "-o", text(&from_walk)]);
    let (a, b) = (std::fs::read(&from_ssp).expect("csv"), std::fs::read(&from_walk).expect("csv"));
    assert!(a.len() > 100_000, "{} bytes", a.len());
    assert!(a == b, "the SSP run and the walking run differ");
    // A bare SystemStructure.ssd beside its FMUs reads the same.
    let unpacked = dir.path().join("unpacked");
    for (name, data) in entries(&package) {
        let path = unpacked.join(&name);
        std::fs::create_dir_all(path.parent().expect("parent")).expect("mkdir");
        std::fs::write(path, data).expect("write");
    }
    let from_ssd = dir.path().join("ssd.csv");
    let ssd = unpacked.join("SystemStructure.ssd");
    run_ok(&["simulate", "--system", text(&ssd), "-o", text(&from_ssd)]);
    assert!(std::fs::read(&from_ssd).expect("csv") == b);
    let checked = run_ok(&["check", "--system", text(&ssd)]);
    assert!(checked.contains("2 FMUs, 20 connections") && checked.contains("OK"), "{checked}");
}

/// A parameter binding may name a parameter file (`.ssv`) beside the SSD instead of holding
/// its values inline: the body's start posture moved into `body.ssv` runs the same.
#[test]
fn parameter_file_beside_the_ssd() {
    let dir = tempfile::tempdir().expect("tempdir");
    let package = export(dir.path());
    let ssd = ssd_of(&package);
    let (start, end) = ("<ssd:ParameterBinding>", "</ssd:ParameterBinding>");
    let (from, to) = (ssd.find(start).expect("a binding"), ssd.find(end).expect("its end") + end.len());
    let inline = &ssd[from..to];
    let set_from = inline.find("<ssv:ParameterSet").expect("a set");
    let set_to = inline.find("</ssv:ParameterSet>").expect("its end") + "</ssv:ParameterSet>".len();
    let set = inline[set_from..set_to].replacen(
        "<ssv:ParameterSet",
        r#"<ssv:ParameterSet xmlns:ssv="http://ssp-standard.org/SSP1/SystemStructureParameterValues""#,
        1,
    );
    assert!(set.contains(r#"name="pelvis.y0""#), "the first binding is the body's");
    let edited = format!("{}<ssd:ParameterBinding source=\"body.ssv\"/>{}", &ssd[..from], &ssd[to..]);
    let mut files: Vec<(String, Vec<u8>)> = entries(&package)
        .into_iter()
        .map(|(n, data)| if n == "SystemStructure.ssd" { (n, edited.clone().into_bytes()) } else { (n, data) })
        .collect();
    files.push(("body.ssv".into(), format!("<?xml version=\"1.0\"?>\n{set}\n").into_bytes()));
    let external = dir.path().join("external.ssp");
    write_zip(&external, &files);
    let (a, b) = (dir.path().join("a.csv"), dir.path().join("b.csv"));
    run_ok(&["simulate", "--system", text(&package), "--stop-time", "0.5", "-o", text(&a)]);
    run_ok(&["simulate", "--system", text(&external), "--stop-time", "0.5", "-o", text(&b)]);
    assert!(std::fs::read(&a).expect("csv") == std::fs::read(&b).expect("csv"));
    // A missing parameter file is named.
    files.retain(|(n, _)| n != "body.ssv");
    write_zip(&external, &files);
    assert_fails_with(&["check", "--system", text(&external)], &["external.ssp/body.ssv", "cannot read"]);
}

/// `--fmi 3` packages the FMI 3.0 FMUs of target/fmu/fmi3 (checked against their own model
/// descriptions): the package walks as the FMI 2.0 one does, byte for byte.
#[test]
fn fmi3_package_walks_as_the_fmi2_one() {
    let fmi3 = fmu_dir().join("fmi3");
    assert!(fmi3.join("body.fmu").is_file(), "{} is missing: build the FMUs with `cargo xtask fmu`", fmi3.display());
    let dir = tempfile::tempdir().expect("tempdir");
    let package = dir.path().join("walk3.ssp");
    run_ok(&["export-ssp", "--fmi", "3", "--params", text(&gait()), "--stop-time", "1", "-o", text(&package)]);
    let files = entries(&package);
    let body = &files.iter().find(|(n, _)| n == "resources/body.fmu").expect("the body FMU").1;
    let mut fmu = zip::ZipArchive::new(std::io::Cursor::new(body)).expect("an FMU");
    let mut description = String::new();
    fmu.by_name("modelDescription.xml").expect("md").read_to_string(&mut description).expect("read");
    assert!(description.contains(r#"fmiVersion="3.0""#));
    // The same connectors as FMI 2.0's: Float64 is ssc:Real (82 outputs, the body's four
    // contact flags among them, and 20 inputs), and the controller's closed-loop CPG's two
    // foot-load inputs and two outputs.
    let reals = |ssd: String| ssd.matches("<ssc:Real/>").count();
    assert_eq!(reals(ssd_of(&package)), 102 + 4);
    assert_eq!(reals(ssd_of(&export(dir.path()))), 102 + 4);
    let (three, two) = (dir.path().join("three.csv"), dir.path().join("two.csv"));
    run_ok(&["simulate", "--system", text(&package), "-o", text(&three)]);
    run_ok(&["simulate", "--params", text(&gait()), "--stop-time", "1", "-o", text(&two)]);
    assert!(std::fs::read(&three).expect("csv") == std::fs::read(&two).expect("csv"));
}

#[test]
fn fmi3_export_without_fmi3_fmus_is_a_clear_error() {
    let dir = tempfile::tempdir().expect("tempdir");
    let empty = dir.path().join("fmus");
    std::fs::create_dir_all(&empty).expect("mkdir");
    for name in ["body.fmu", "controller.fmu"] {
        std::fs::copy(fmu_dir().join(name), empty.join(name)).expect("copy");
    }
    let out = dir.path().join("walk3.ssp");
    assert_fails_with(
        &["export-ssp", "--fmi", "3", "--fmu-dir", text(&empty), "-o", text(&out)],
        &["--fmi 3", "fmi3/body.fmu", "does not exist"],
    );
    assert!(!out.exists());
}

#[test]
fn bad_packages_are_refused_naming_the_element() {
    let dir = tempfile::tempdir().expect("tempdir");
    let package = export(dir.path());
    let check = |path: &Path, needles: &[&str]| {
        assert_fails_with(&["check", "--system", text(path)], needles);
        assert_fails_with(&["simulate", "--system", text(path), "-o", text(&dir.path().join("never.csv"))], needles);
    };

    // (package name, text replaced once in the SSD, its replacement, what the error must say)
    let torque_connector = "<ssd:Connector name=\"hip_l.torque\" kind=\"input\">";
    let cases: [(&str, &str, String, &[&str]); 14] = [
        ("missing_fmu", "resources/controller.fmu", "resources/absent.fmu".into(), &["component \"controller\"", "resources/absent.fmu", "does not exist"]),
        (
            "unknown_connector",
            r#"endConnector="hip_l.angle""#,
            r#"endConnector="hip_l.angel""#.into(),
            &["<ssd:Connection> body.hip_l.angle -> controller.hip_l.angel", "no connector \"hip_l.angel\""],
        ),
        ("unknown_component", r#"startElement="body""#, r#"startElement="bdy""#.into(), &["no component \"bdy\"", "body, controller"]),
        (
            "connector_not_in_fmu",
            torque_connector,
            torque_connector.replace("hip_l.torque", "hip_l.torq"),
            &["<ssd:Connector name=\"hip_l.torq\"> of component \"body\"", "no such variable"],
        ),
        (
            "connector_wrong_type",
            "kind=\"input\">\n            <ssc:Real/>",
            "kind=\"input\">\n            <ssc:Integer/>".into(),
            &["connector body.hip_l.torque", "declares it input Integer", "input Real"],
        ),
        ("connector_wrong_kind", torque_connector, torque_connector.replace("input", "output"), &["connector body.hip_l.torque", "declares it output Real"]),
        (
            "out_of_range",
            "<ssv:Parameter name=\"pelvis.y0\">",
            "<ssv:Parameter name=\"solver.step\"><ssv:Real value=\"1e-12\"/></ssv:Parameter><ssv:Parameter name=\"pelvis.y0\">".into(),
            &["body.solver.step", "1e-12", "outside the FMU's range [1e-7, 1.0]"],
        ),
        ("unknown_parameter", r#"name="pelvis.y0""#, r#"name="pelvis.why0""#.into(), &["\"body\" has no variable \"pelvis.why0\""]),
        ("bad_number", r#"<ssv:Real value="0."#, r#"<ssv:Real value="zero."#.into(), &["<ssv:Parameter name=", "is not a number"]),
        ("bad_boolean", r#"<ssv:Boolean value="true"/>"#, r#"<ssv:Boolean value="yes"/>"#.into(), &["<ssv:Parameter name=\"stops.enabled\">", "true or false"]),
        ("malformed", "</ssd:Connections>", "</ssd:Connection>".into(), &["malformed.ssp/SystemStructure.ssd", "malformed XML at byte"]),
        ("no_step", "<osp:FixedStepAlgorithm baseStepSize=\"0.001\"/>", String::new(), &["<ssd:DefaultExperiment>", "no communication step"]),
        ("no_stop_time", r#" stopTime="2.0""#, String::new(), &["<ssd:DefaultExperiment>", "has no stopTime"]),
        (
            "wrong_namespace",
            "http://ssp-standard.org/SSP1/SystemStructureDescription",
            "http://example.com/ssd".into(),
            &["SSP 1.0", "http://example.com/ssd"],
        ),
    ];
    for (name, from, to, needles) in cases {
        let p = variant(&package, &format!("{name}.ssp"), |s| s.replacen(from, &to, 1));
        check(&p, needles);
    }

    let p = variant(&package, "truncated.ssp", |s| s[..s.len() / 2].to_owned());
    check(&p, &["malformed XML"]);

    // Zip-slip: an entry climbing out of the directory, an absolute entry.
    for (name, entry) in [("slip.ssp", "../escaped.txt"), ("absolute.ssp", "/tmp/orchestrator-ssp-absolute.txt")] {
        let mut files = entries(&package);
        files.push((entry.to_owned(), b"pwned".to_vec()));
        let p = dir.path().join(name);
        write_zip(&p, &files);
        check(&p, &["path traversal", entry]);
    }
    assert!(!dir.path().join("escaped.txt").exists());

    let p = dir.path().join("no_ssd.ssp");
    write_zip(&p, &entries(&package).into_iter().filter(|(n, _)| n != "SystemStructure.ssd").collect::<Vec<_>>());
    check(&p, &["no SystemStructure.ssd"]);

    let p = dir.path().join("not_a_zip.ssp");
    std::fs::write(&p, b"PK\x03\x04 not a zip").expect("write");
    check(&p, &["not_a_zip.ssp", "not a valid SSP (zip) archive"]);

    check(&dir.path().join("absent.ssp"), &["absent.ssp", "cannot read"]);
}

const TOY: &str = r#"<?xml version="1.0" encoding="UTF-8"?>
<fmiModelDescription fmiVersion="2.0" modelName="toy" guid="{0}">
  <CoSimulation modelIdentifier="toy"/>
  <ModelVariables>
    <ScalarVariable name="u" valueReference="0" causality="input"><Real start="0"/></ScalarVariable>
    <ScalarVariable name="y" valueReference="1" causality="output"><Real/></ScalarVariable>
    <ScalarVariable name="flag" valueReference="0" causality="output" variability="discrete"><Boolean/></ScalarVariable>
  </ModelVariables>
  <ModelStructure><Outputs><Unknown index="2" dependencies=""/><Unknown index="3" dependencies=""/></Outputs></ModelStructure>
</fmiModelDescription>"#;

/// A connection between connectors of different types (a Boolean output into a Real input).
#[test]
fn connection_between_mismatched_types() {
    let dir = tempfile::tempdir().expect("tempdir");
    write_zip(&dir.path().join("toy.fmu"), &[("modelDescription.xml".into(), TOY.as_bytes().to_vec())]);
    let ssd = |connection: &str| {
        format!(
            r#"<?xml version="1.0"?>
<ssd:SystemStructureDescription xmlns:ssd="http://ssp-standard.org/SSP1/SystemStructureDescription" xmlns:ssc="http://ssp-standard.org/SSP1/SystemStructureCommon" xmlns:osp="http://opensimulationplatform.com/SSP/OSPAnnotations" version="1.0" name="toys">
  <ssd:System name="toys">
    <ssd:Elements>
      <ssd:Component name="a" source="toy.fmu"><ssd:Connectors>
        <ssd:Connector name="u" kind="input"><ssc:Real/></ssd:Connector>
        <ssd:Connector name="flag" kind="output"><ssc:Boolean/></ssd:Connector>
      </ssd:Connectors></ssd:Component>
      <ssd:Component name="b" source="./toy.fmu"><ssd:Connectors>
        <ssd:Connector name="y" kind="output"><ssc:Real/></ssd:Connector>
        <ssd:Connector name="u" kind="input"><ssc:Real/></ssd:Connector>
      </ssd:Connectors></ssd:Component>
    </ssd:Elements>
    <ssd:Connections>{connection}</ssd:Connections>
  </ssd:System>
  <ssd:DefaultExperiment stopTime="1"><ssd:Annotations><ssc:Annotation type="com.opensimulationplatform"><osp:Algorithm><osp:FixedStepAlgorithm baseStepSize="0.01"/></osp:Algorithm></ssc:Annotation></ssd:Annotations></ssd:DefaultExperiment>
</ssd:SystemStructureDescription>"#
        )
    };
    let path = dir.path().join("SystemStructure.ssd");
    std::fs::write(&path, ssd(r#"<ssd:Connection startElement="a" startConnector="flag" endElement="b" endConnector="u"/>"#)).expect("write");
    assert_fails_with(&["check", "--system", text(&path)], &["connection a.flag -> b.u", "type mismatch (Boolean vs Real)"]);
    // Wired the right way round it checks (a.u left unconnected: a warning).
    std::fs::write(&path, ssd(r#"<ssd:Connection startElement="b" startConnector="y" endElement="a" endConnector="u"/>"#)).expect("write");
    let (code, stdout, stderr) = run(&["check", text(&path)]);
    assert_eq!(code, Some(0), "{stderr}");
    assert!(stdout.contains("b.y -> a.u") && stderr.contains("input b.u is not connected"), "{stdout}{stderr}");
    // From an input: refused naming the connection.
    std::fs::write(&path, ssd(r#"<ssd:Connection startElement="a" startConnector="u" endElement="b" endConnector="u"/>"#)).expect("write");
    assert_fails_with(&["check", text(&path)], &["<ssd:Connection> a.u -> b.u", "start connector u is of kind input"]);
    // A source outside the package's directory.
    std::fs::write(&path, ssd("").replace(r#"source="./toy.fmu""#, r#"source="../toy.fmu""#)).expect("write");
    assert_fails_with(&["check", text(&path)], &["<ssd:Component name=\"b\">", "\"../toy.fmu\"", "relative path inside the package"]);
}

/// The joint angles of the walking system (example gait) over `stop` s at step `h` (s).
fn walk_angles(h: f64, stop: f64, coupling: Coupling) -> Vec<Vec<f64>> {
    let mut description = SystemDescription::default_walking(&fmu_dir());
    description.step = h;
    description.stop_time = stop;
    description.coupling = coupling;
    let mut system = load_and_resolve(&description).expect("resolve");
    let controller = system.walking.expect("walking").controller;
    let values = controller_parameters_from_json(&gait(), &system, controller).expect("gait");
    system.fmus[controller].start_values.extend(values);
    let simulation = simulate(&system).expect("run");
    if let Some(failure) = simulation.failure() {
        panic!("{coupling} at h = {h} s: {failure}");
    }
    orchestrator::walking::scoring::JOINTS
        .iter()
        .map(|j| simulation.recorder.series(&format!("{j}.angle")).expect("recorded"))
        .collect()
}

/// Jacobi against Gauss-Seidel on the walking system: a one-step torque delay, O(h) (halving
/// with h), and each scheme bit-for-bit repeatable. (At h = 4 ms the delayed stiff joint
/// torques of the example gait make the Jacobi run blow up within 0.25 s: the body's
/// fmi2DoStep fails; hence 2, 1, 0.5 ms.)
#[test]
fn jacobi_differs_from_gauss_seidel_by_order_h_and_repeats_exactly() {
    let stop = 1.0;
    let mut differences = Vec::new();
    for h in [2e-3, 1e-3, 0.5e-3] {
        let gauss_seidel = walk_angles(h, stop, Coupling::GaussSeidel);
        let jacobi = walk_angles(h, stop, Coupling::Jacobi);
        let difference = gauss_seidel
            .iter()
            .zip(&jacobi)
            .flat_map(|(a, b)| a.iter().zip(b).map(|(x, y)| (x - y).abs()))
            .fold(0.0, f64::max);
        eprintln!("h = {h} s: max |Jacobi - Gauss-Seidel| over the joint angles, {stop} s: {difference:.3e} rad");
        differences.push(difference);
    }
    assert!(differences[2] > 1e-5 && differences[2] < 0.02, "{differences:?}");
    for pair in differences.windows(2) {
        let ratio = pair[1] / pair[0];
        assert!((0.35..0.65).contains(&ratio), "not halving with h: {differences:?}");
    }
    let again = walk_angles(1e-3, 0.5, Coupling::Jacobi);
    let first = walk_angles(1e-3, 0.5, Coupling::Jacobi);
    let bits = |runs: &Vec<Vec<f64>>| runs.iter().flatten().map(|x| x.to_bits()).collect::<Vec<_>>();
    assert_eq!(bits(&again), bits(&first));
}

/// `--coupling jacobi` on the command line and `coupling = "jacobi"` in a TOML system agree.
#[test]
fn coupling_option_and_toml_key() {
    let dir = tempfile::tempdir().expect("tempdir");
    let package = export(dir.path());
    let (cli, gs) = (dir.path().join("jacobi.csv"), dir.path().join("gs.csv"));
    run_ok(&["simulate", "--system", text(&package), "--coupling", "jacobi", "--stop-time", "0.3", "-o", text(&cli)]);
    run_ok(&["simulate", "--system", text(&package), "--stop-time", "0.3", "-o", text(&gs)]);
    let toml = dir.path().join("walk.toml");
    let body = fmu_dir().join("body.fmu");
    let controller = fmu_dir().join("controller.fmu");
    std::fs::write(
        &toml,
        format!("step = 0.001\nstop_time = 0.3\ncoupling = \"jacobi\"\n[fmu.body]\npath = {:?}\n[fmu.controller]\npath = {:?}\n", body, controller),
    )
    .expect("write");
    let checked = run_ok(&["check", text(&toml)]);
    assert!(checked.contains("jacobi coupling"), "{checked}");
    let from_toml = dir.path().join("toml.csv");
    run_ok(&["simulate", "--system", text(&toml), "-o", text(&from_toml)]);
    let csv = |p: &Path| std::fs::read(p).expect("csv");
    assert!(csv(&cli) != csv(&gs), "Jacobi and Gauss-Seidel gave the same run");
    // The command line wins over the file's key.
    let overridden = dir.path().join("toml_gs.csv");
    run_ok(&["simulate", "--system", text(&toml), "--coupling", "gauss-seidel", "-o", text(&overridden)]);
    assert!(csv(&from_toml) != csv(&overridden), "--coupling gauss-seidel did not override the file's jacobi");
    let (code, _, stderr) = run(&["simulate", "--system", text(&toml), "--coupling", "sideways", "-o", "x.csv"]);
    assert_eq!(code, Some(2), "a usage error: {stderr}");
}
