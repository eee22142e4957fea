//! Build helper for the workspace (the `cargo xtask` convention).
//!
//! * `cargo xtask fmu` builds the two FMU cdylibs in release mode, writes their model
//!   descriptions (generated from the same variable tables the code uses) to
//!   `modelDescription/`, and packages `target/fmu/body.fmu` and `target/fmu/controller.fmu`.
//! * `cargo xtask optimize [ARGS]` does the above, builds the orchestrator and runs
//!   `orchestrator optimize ARGS` (the project's main job, defaults when no ARGS).
//! * `cargo xtask check-model-descriptions` fails when `modelDescription/*.xml` differ from
//!   what the code generates (used by the test script so the committed files cannot drift).

use std::fs;
use std::io::Write;
use std::path::{Path, PathBuf};
use std::process::{Command, ExitCode};

/// One FMU of the workspace: its cargo package, its modelIdentifier (= library name) and the
/// binary that prints its model description.
struct FmuPackage {
    package: &'static str,
    model_identifier: &'static str,
    description_bin: &'static str,
}

const FMUS: [FmuPackage; 2] = [
    FmuPackage { package: "body-fmu", model_identifier: "body", description_bin: "body-model-description" },
    FmuPackage {
        package: "controller-fmu",
        model_identifier: "controller",
        description_bin: "controller-model-description",
    },
];

/// The FMI 2.0 platform folder for the machine we build on.
fn platform_folder() -> Result<&'static str, String> {
    match (std::env::consts::OS, std::env::consts::ARCH) {
        ("linux", "x86_64") => Ok("linux64"),
        ("linux", "x86") => Ok("linux32"),
        ("windows", "x86_64") => Ok("win64"),
        ("macos", _) => Ok("darwin64"),
        (os, arch) => Err(format!("no FMI 2.0 platform folder for {os}/{arch}")),
    }
}

fn shared_library_name(model_identifier: &str) -> (String, String) {
    // (file cargo writes, name the FMI standard wants inside binaries/<platform>/)
    match std::env::consts::OS {
        "windows" => (format!("{model_identifier}.dll"), format!("{model_identifier}.dll")),
        "macos" => (format!("lib{model_identifier}.dylib"), format!("{model_identifier}.dylib")),
        _ => (format!("lib{model_identifier}.so"), format!("{model_identifier}.so")),
    }
}

fn workspace_root() -> PathBuf {
    // xtask lives in <root>/xtask
    Path::new(env!("CARGO_MANIFEST_DIR")).parent().map(Path::to_path_buf).unwrap_or_else(|| PathBuf::from("."))
}

fn target_dir(root: &Path) -> PathBuf {
    std::env::var_os("CARGO_TARGET_DIR").map(PathBuf::from).unwrap_or_else(|| root.join("target"))
}

fn cargo() -> Command {
    Command::new(std::env::var_os("CARGO").unwrap_or_else(|| "cargo".into()))
}

fn run(mut command: Command) -> Result<(), String> {
    let status = command.status().map_err(|e| format!("cannot run {command:?}: {e}"))?;
    if status.success() {
        Ok(())
    } else {
        Err(format!("{command:?} failed with {status}"))
    }
}

fn build_release(root: &Path, packages: &[&str]) -> Result<(), String> {
    let mut command = cargo();
    command.current_dir(root).args(["build", "--release"]);
    for package in packages {
        command.args(["-p", package]);
    }
    run(command)
}

/// Runs the package's description binary and returns the XML it prints.
fn generated_model_description(target: &Path, fmu: &FmuPackage) -> Result<String, String> {
    let bin = target.join("release").join(format!("{}{}", fmu.description_bin, std::env::consts::EXE_SUFFIX));
    let output = Command::new(&bin).output().map_err(|e| format!("cannot run {}: {e}", bin.display()))?;
    if !output.status.success() {
        return Err(format!(
            "{} failed: {}",
            bin.display(),
            String::from_utf8_lossy(&output.stderr)
        ));
    }
    String::from_utf8(output.stdout).map_err(|e| format!("{} printed non-UTF-8: {e}", bin.display()))
}

fn committed_description_path(root: &Path, fmu: &FmuPackage) -> PathBuf {
    root.join("modelDescription").join(format!("{}.xml", fmu.model_identifier))
}

fn package_fmus(root: &Path) -> Result<Vec<PathBuf>, String> {
    let packages: Vec<&str> = FMUS.iter().map(|f| f.package).collect();
    build_release(root, &packages)?;
    let target = target_dir(root);
    let out_dir = target.join("fmu");
    fs::create_dir_all(&out_dir).map_err(|e| format!("cannot create {}: {e}", out_dir.display()))?;
    let platform = platform_folder()?;
    let mut written = Vec::new();
    for fmu in &FMUS {
        let xml = generated_model_description(&target, fmu)?;
        let committed = committed_description_path(root, fmu);
        if fs::read_to_string(&committed).ok().as_deref() != Some(xml.as_str()) {
            fs::write(&committed, &xml).map_err(|e| format!("cannot write {}: {e}", committed.display()))?;
            eprintln!("xtask: updated {} (commit it)", committed.display());
        }
        let (built_name, fmi_name) = shared_library_name(fmu.model_identifier);
        let library_path = target.join("release").join(&built_name);
        let library = shipped_library(&library_path, &out_dir)?;
        let fmu_path = out_dir.join(format!("{}.fmu", fmu.model_identifier));
        write_fmu_archive(&fmu_path, &xml, &format!("binaries/{platform}/{fmi_name}"), &library)?;
        println!("{}", fmu_path.display());
        written.push(fmu_path);
    }
    Ok(written)
}

/// The library as the FMU ships it: without its debug information (`strip --strip-debug`,
/// which keeps the symbol table, so profilers still name functions). The release profile
/// builds with line tables for the instruction counters; in the FMU they were 85 % of the
/// binary (6.8 of 8.0 MB) and most of the time every importer spent inflating it.
/// `XTASK_KEEP_DEBUG=1` keeps them; without a `strip` program the library ships as built.
fn shipped_library(library_path: &Path, scratch_dir: &Path) -> Result<Vec<u8>, String> {
    let read = |path: &Path| fs::read(path).map_err(|e| format!("cannot read {}: {e}", path.display()));
    if std::env::var_os("XTASK_KEEP_DEBUG").is_some_and(|v| v == "1") || !library_path.is_file() {
        // Kept as built; a missing library gets its "cannot read" error here.
        return read(library_path);
    }
    let file_name = library_path.file_name().map(|n| n.to_string_lossy().into_owned()).unwrap_or_default();
    let stripped = scratch_dir.join(format!(".{file_name}.stripped"));
    let status = Command::new("strip").arg("--strip-debug").arg("-o").arg(&stripped).arg(library_path).status();
    let library = match status {
        Ok(s) if s.success() => read(&stripped),
        Ok(s) => {
            eprintln!("xtask: `strip --strip-debug` failed ({s}): {} ships with its debug information", file_name);
            read(library_path)
        }
        Err(e) => {
            eprintln!("xtask: no `strip` program ({e}): {} ships with its debug information", file_name);
            read(library_path)
        }
    };
    let _ = fs::remove_file(&stripped);
    library
}

/// Writes the zip atomically (temporary file, then rename) so a reader never sees half an FMU.
fn write_fmu_archive(path: &Path, model_description: &str, library_entry: &str, library: &[u8]) -> Result<(), String> {
    let temporary = path.with_extension("fmu.tmp");
    let file = fs::File::create(&temporary).map_err(|e| format!("cannot create {}: {e}", temporary.display()))?;
    let mut zip = zip::ZipWriter::new(file);
    let options = zip::write::SimpleFileOptions::default().compression_method(zip::CompressionMethod::Deflated);
    let zip_error = |e: zip::result::ZipError| format!("writing {}: {e}", temporary.display());
    let io_error = |e: std::io::Error| format!("writing {}: {e}", temporary.display());
    zip.start_file("modelDescription.xml", options).map_err(zip_error)?;
    zip.write_all(model_description.as_bytes()).map_err(io_error)?;
    zip.start_file(library_entry, options).map_err(zip_error)?;
    zip.write_all(library).map_err(io_error)?;
    zip.finish().map_err(zip_error)?;
    fs::rename(&temporary, path).map_err(|e| format!("cannot move {} to {}: {e}", temporary.display(), path.display()))
}

fn check_model_descriptions(root: &Path) -> Result<(), String> {
    let packages: Vec<&str> = FMUS.iter().map(|f| f.package).collect();
    build_release(root, &packages)?;
    let target = target_dir(root);
    let mut stale = Vec::new();
    for fmu in &FMUS {
        let xml = generated_model_description(&target, fmu)?;
        let committed = committed_description_path(root, fmu);
        if fs::read_to_string(&committed).ok().as_deref() != Some(xml.as_str()) {
            stale.push(committed.display().to_string());
        }
    }
    if stale.is_empty() {
        println!("model descriptions match the code");
        Ok(())
    } else {
        Err(format!("stale model descriptions (run `cargo xtask fmu` and commit): {}", stale.join(", ")))
    }
}

fn optimize(root: &Path, args: &[String]) -> Result<(), String> {
    package_fmus(root)?;
    build_release(root, &["orchestrator"])?;
    let bin = target_dir(root).join("release").join(format!("orchestrator{}", std::env::consts::EXE_SUFFIX));
    let mut command = Command::new(bin);
    command.current_dir(root).arg("optimize").args(args);
    run(command)
}

const USAGE: &str = "usage: cargo xtask <fmu | optimize [ARGS...] | check-model-descriptions>";

fn main() -> ExitCode {
    let root = workspace_root();
    let args: Vec<String> = std::env::args().skip(1).collect();
    let result = match args.first().map(String::as_str) {
        Some("fmu") => package_fmus(&root).map(|_| ()),
        Some("optimize") => optimize(&root, &args[1..]),
        Some("check-model-descriptions") => check_model_descriptions(&root),
        Some("-h" | "--help") => {
            println!("{USAGE}");
            Ok(())
        }
        _ => Err(USAGE.to_string()),
    };
    match result {
        Ok(()) => ExitCode::SUCCESS,
        Err(message) => {
            eprintln!("xtask: {message}");
            ExitCode::FAILURE
        }
    }
}
