//! Build helper for the workspace (the `cargo xtask` convention).
//!
//! * `cargo xtask fmu` builds the two FMU cdylibs in release mode for every shipped platform
//!   (the host, x86_64 Windows and aarch64 Linux, cross compiled with Debian's mingw-w64 and
//!   aarch64 gcc, see `.cargo/config.toml`), writes their model descriptions (generated from
//!   the same variable tables the code uses) to `modelDescription/` (FMI 3.0:
//!   `modelDescription/fmi3/`), and packages `target/fmu/body.fmu` and
//!   `target/fmu/controller.fmu` (FMI 2.0: `linux64`, `win64`) and `target/fmu/fmi3/*.fmu`
//!   (FMI 3.0, the description binaries' `--fmi 3`: `x86_64-linux`, `x86_64-windows`,
//!   `aarch64-linux`). One library per platform serves both FMI versions.
//!   `--host-only` builds the host's platform only.
//! * `cargo xtask optimize [ARGS]` packages the host platform, builds the orchestrator and
//!   runs `orchestrator optimize ARGS` (the project's main job, defaults when no ARGS).
//! * `cargo xtask check-model-descriptions` fails when `modelDescription/**.xml` differ from
//!   what the code generates (used by the test script so the committed files cannot drift).
//! * `cargo xtask deps [--tests] [--mpi] [--host-only]` finds or installs what the builds (and
//!   with `--tests` the cross-run test and the viewer test's headless Chromium, with `--mpi`
//!   OpenMPI for the orchestrator's feature `mpi`) need; `fmu` and `optimize` call the same
//!   code first. See `deps.rs`.

use std::collections::hash_map::{Entry, HashMap};
use std::fs;
use std::io::Write;
use std::path::{Path, PathBuf};
use std::process::{Command, ExitCode};

mod deps;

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

/// Where a Rust target's binaries run.
#[derive(Clone, Copy, PartialEq, Eq)]
enum Os {
    Linux,
    Windows,
    Mac,
}

/// A Rust target an FMU library can be built for.
struct Target {
    triple: &'static str,
    os: Os,
    /// Prefix of its binutils (`<prefix>strip`, `<prefix>objdump`) when it is not the host.
    tools: &'static str,
    /// Built by every `cargo xtask fmu` (cross compiled from Linux); the others only on their
    /// own host.
    shipped: bool,
}

const TARGETS: [Target; 5] = [
    Target { triple: "x86_64-unknown-linux-gnu", os: Os::Linux, tools: "x86_64-linux-gnu-", shipped: true },
    Target { triple: "x86_64-pc-windows-gnu", os: Os::Windows, tools: "x86_64-w64-mingw32-", shipped: true },
    Target { triple: "aarch64-unknown-linux-gnu", os: Os::Linux, tools: "aarch64-linux-gnu-", shipped: true },
    Target { triple: "x86_64-apple-darwin", os: Os::Mac, tools: "", shipped: false },
    Target { triple: "aarch64-apple-darwin", os: Os::Mac, tools: "", shipped: false },
];

/// One FMI version the FMUs are packaged for: how its model description is printed, where its
/// files go, and which `binaries/<folder>/` holds which Rust target's library. The same
/// library serves every version (it exports the `fmi2*` and the `fmi3*` functions).
struct FmiVersion {
    name: &'static str,
    /// Arguments of the description binaries for this version.
    description_args: &'static [&'static str],
    /// The `fmiVersion` attribute the printed description must carry.
    fmi_version_attribute: &'static str,
    /// Sub-folder of `target/fmu/` and of `modelDescription/` ("" = directly there).
    subfolder: &'static str,
    /// (platform folder, Rust target)
    platforms: &'static [(&'static str, &'static str)],
}

const FMI_VERSIONS: [FmiVersion; 2] = [
    FmiVersion {
        name: "2.0",
        description_args: &[],
        fmi_version_attribute: "fmiVersion=\"2.0\"",
        subfolder: "",
        // FMI 2.0 names no aarch64 platform, so its FMUs carry none.
        platforms: &[
            ("linux64", "x86_64-unknown-linux-gnu"),
            ("win64", "x86_64-pc-windows-gnu"),
            ("darwin64", "x86_64-apple-darwin"),
        ],
    },
    FmiVersion {
        name: "3.0",
        description_args: &["--fmi", "3"],
        fmi_version_attribute: "fmiVersion=\"3.0\"",
        subfolder: "fmi3",
        platforms: &[
            ("x86_64-linux", "x86_64-unknown-linux-gnu"),
            ("x86_64-windows", "x86_64-pc-windows-gnu"),
            ("aarch64-linux", "aarch64-unknown-linux-gnu"),
            ("x86_64-darwin", "x86_64-apple-darwin"),
            ("aarch64-darwin", "aarch64-apple-darwin"),
        ],
    },
];

/// DLLs the Windows library may import: system DLLs of every Windows 10+. Built with Rust 1.95
/// for x86_64-pc-windows-gnu, both FMU libraries import KERNEL32, ntdll, bcryptprimitives
/// (`ProcessPrng`, Windows 10+), msvcrt (the mingw C runtime), USERENV, WS2_32 and
/// api-ms-win-core-synch-l1-2-0 (`WaitOnAddress`); advapi32 (older std) and the other
/// api-ms-win-core-* API sets are allowed too. A mingw runtime DLL (libgcc_s, libwinpthread)
/// or anything else fails the build.
const ALLOWED_WINDOWS_IMPORTS: [&str; 7] =
    ["kernel32.dll", "ntdll.dll", "bcryptprimitives.dll", "msvcrt.dll", "ws2_32.dll", "userenv.dll", "advapi32.dll"];

fn allowed_windows_import(dll: &str) -> bool {
    let dll = dll.to_ascii_lowercase();
    ALLOWED_WINDOWS_IMPORTS.contains(&dll.as_str()) || dll.starts_with("api-ms-win-core-")
}

fn target(triple: &str) -> Result<&'static Target, String> {
    TARGETS.iter().find(|t| t.triple == triple).ok_or_else(|| format!("no FMU platform for the Rust target {triple}"))
}

/// (file cargo writes, name the FMI standard wants inside binaries/<platform>/)
fn shared_library_name(os: Os, model_identifier: &str) -> (String, String) {
    match os {
        Os::Windows => (format!("{model_identifier}.dll"), format!("{model_identifier}.dll")),
        Os::Mac => (format!("lib{model_identifier}.dylib"), format!("{model_identifier}.dylib")),
        Os::Linux => (format!("lib{model_identifier}.so"), format!("{model_identifier}.so")),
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

/// The FMU crates' packages.
fn fmu_packages() -> Vec<&'static str> {
    FMUS.iter().map(|f| f.package).collect()
}

fn build_release(root: &Path, packages: &[&str]) -> Result<(), String> {
    let mut command = cargo();
    command.current_dir(root).args(["build", "--release"]);
    for package in packages {
        command.args(["-p", package]);
    }
    run(command)
}

/// The FMU libraries (no binaries) for foreign targets, in one cargo run so its jobs share the cores.
fn build_foreign_libraries(root: &Path, triples: &[&str]) -> Result<(), String> {
    if triples.is_empty() {
        return Ok(());
    }
    let mut command = cargo();
    command.current_dir(root).args(["build", "--release", "--lib"]);
    for package in fmu_packages() {
        command.args(["-p", package]);
    }
    for triple in triples {
        command.args(["--target", triple]);
    }
    run(command)
}

/// Runs the package's description binary for `version` and returns the XML it prints.
fn generated_model_description(target: &Path, fmu: &FmuPackage, version: &FmiVersion) -> Result<String, String> {
    let bin = target.join("release").join(format!("{}{}", fmu.description_bin, std::env::consts::EXE_SUFFIX));
    let output = Command::new(&bin)
        .args(version.description_args)
        .output()
        .map_err(|e| format!("cannot run {}: {e}", bin.display()))?;
    let shown = format!("{} {}", bin.display(), version.description_args.join(" "));
    if !output.status.success() {
        return Err(format!("{shown} failed: {}", String::from_utf8_lossy(&output.stderr)));
    }
    let xml = String::from_utf8(output.stdout).map_err(|e| format!("{shown} printed non-UTF-8: {e}"))?;
    let root_element = xml.split('>').find(|part| part.contains("<fmiModelDescription")).unwrap_or("");
    if !root_element.contains(version.fmi_version_attribute) {
        return Err(format!("{shown} printed no FMI {} model description ({})", version.name, version.fmi_version_attribute));
    }
    Ok(xml)
}

/// Each FMI version with each FMU's model description, in `FMUS` order.
fn all_descriptions(target: &Path) -> Result<Vec<(&'static FmiVersion, Vec<String>)>, String> {
    FMI_VERSIONS
        .iter()
        .map(|version| {
            let xmls = FMUS.iter().map(|fmu| generated_model_description(target, fmu, version)).collect::<Result<_, _>>()?;
            Ok((version, xmls))
        })
        .collect()
}

fn committed_description_path(root: &Path, fmu: &FmuPackage, version: &FmiVersion) -> PathBuf {
    root.join("modelDescription").join(version.subfolder).join(format!("{}.xml", fmu.model_identifier))
}

/// The Rust targets a build makes: the host's, and unless `host_only` every shipped one.
fn triples_to_build(host: &str, host_only: bool) -> Vec<&'static str> {
    TARGETS
        .iter()
        .filter(|t| t.triple == host || (t.shipped && !host_only))
        .map(|t| t.triple)
        .collect()
}

fn library_path(target_dir: &Path, host: &str, triple: &str, built_name: &str) -> PathBuf {
    let dir = if triple == host { target_dir.join("release") } else { target_dir.join(triple).join("release") };
    dir.join(built_name)
}

fn package_fmus(root: &Path, host_only: bool) -> Result<Vec<PathBuf>, String> {
    let host = deps::host_triple()?;
    let triples = triples_to_build(&host, host_only);
    let foreign: Vec<&str> = triples.iter().copied().filter(|t| *t != host).collect();
    if !foreign.is_empty() {
        // Before anything long starts: a missing linker fails here, naming its package.
        deps::ensure(&[deps::Group::Cross])?;
    }
    build_release(root, &fmu_packages())?;
    build_foreign_libraries(root, &foreign)?;
    let target_dir = target_dir(root);
    let descriptions = all_descriptions(&target_dir)?;
    // The shipped (stripped) library of each (FMU, Rust target), shared by the FMI versions.
    let mut libraries: HashMap<(usize, &str), Vec<u8>> = HashMap::new();
    let mut written = Vec::new();
    for (version, xmls) in &descriptions {
        let out_dir = target_dir.join("fmu").join(version.subfolder);
        fs::create_dir_all(&out_dir).map_err(|e| format!("cannot create {}: {e}", out_dir.display()))?;
        let platforms: Vec<(&str, &str)> =
            version.platforms.iter().copied().filter(|(_, triple)| triples.contains(triple)).collect();
        if platforms.is_empty() {
            return Err(format!("FMI {} has no platform folder for this host ({host})", version.name));
        }
        for (index, (fmu, xml)) in FMUS.iter().zip(xmls).enumerate() {
            let committed = committed_description_path(root, fmu, version);
            if fs::read_to_string(&committed).ok().as_deref() != Some(xml.as_str()) {
                if let Some(parent) = committed.parent() {
                    fs::create_dir_all(parent).map_err(|e| format!("cannot create {}: {e}", parent.display()))?;
                }
                fs::write(&committed, xml).map_err(|e| format!("cannot write {}: {e}", committed.display()))?;
                eprintln!("xtask: updated {} (commit it)", committed.display());
            }
            let mut entries: Vec<(String, Vec<u8>)> = Vec::new();
            for (folder, triple) in &platforms {
                let platform = target(triple)?;
                let (built_name, fmi_name) = shared_library_name(platform.os, fmu.model_identifier);
                let library = match libraries.entry((index, *triple)) {
                    Entry::Occupied(known) => known.into_mut(),
                    Entry::Vacant(slot) => {
                        let path = library_path(&target_dir, &host, triple, &built_name);
                        let tools = if *triple == host { "" } else { platform.tools };
                        if platform.os == Os::Windows {
                            check_windows_imports(&path, tools)?;
                        }
                        slot.insert(shipped_library(&path, &out_dir, tools)?)
                    }
                };
                entries.push((format!("binaries/{folder}/{fmi_name}"), library.clone()));
            }
            let fmu_path = out_dir.join(format!("{}.fmu", fmu.model_identifier));
            write_fmu_archive(&fmu_path, xml, &entries)?;
            let folders: Vec<&str> = platforms.iter().map(|(folder, _)| *folder).collect();
            println!("{} (FMI {}: {})", fmu_path.display(), version.name, folders.join(", "));
            written.push(fmu_path);
        }
    }
    Ok(written)
}

/// Fails unless the Windows library imports only DLLs every Windows 10+ system has
/// ([`ALLOWED_WINDOWS_IMPORTS`]); the import table is read with `<tools>objdump -p`.
fn check_windows_imports(library_path: &Path, tools: &str) -> Result<(), String> {
    let objdump = format!("{tools}objdump");
    let output = Command::new(&objdump)
        .arg("-p")
        .arg(library_path)
        .output()
        .map_err(|e| format!("cannot run {objdump} (needed to check {}'s imports): {e}", library_path.display()))?;
    if !output.status.success() {
        return Err(format!("{objdump} -p {} failed: {}", library_path.display(), String::from_utf8_lossy(&output.stderr)));
    }
    let imports: Vec<String> = String::from_utf8_lossy(&output.stdout)
        .lines()
        .filter_map(|line| line.trim().strip_prefix("DLL Name:").map(|name| name.trim().to_string()))
        .collect();
    let foreign: Vec<&str> = imports.iter().map(String::as_str).filter(|dll| !allowed_windows_import(dll)).collect();
    let name = library_path.file_name().map(|n| n.to_string_lossy().into_owned()).unwrap_or_default();
    if imports.is_empty() {
        return Err(format!("{objdump} -p found no imported DLL in {name} (not a PE library?)"));
    }
    if !foreign.is_empty() {
        return Err(format!(
            "{name} imports {} beyond the DLLs every Windows 10+ has ({} and api-ms-win-core-*)",
            foreign.join(", "),
            ALLOWED_WINDOWS_IMPORTS.join(", ")
        ));
    }
    eprintln!("xtask: {name} imports {}", imports.join(", "));
    Ok(())
}

/// The library as the FMU ships it: without its debug information (`strip --strip-debug`,
/// which keeps the symbol table, so profilers still name functions; `<tools>strip` for a
/// foreign target). The release profile builds with line tables for the instruction counters;
/// in the FMU they were 85 % of the binary (6.8 of 8.0 MB) and most of the time every importer
/// spent inflating it. `XTASK_KEEP_DEBUG=1` keeps them; without a `strip` program the library
/// ships as built.
fn shipped_library(library_path: &Path, scratch_dir: &Path, tools: &str) -> Result<Vec<u8>, String> {
    let read = |path: &Path| fs::read(path).map_err(|e| format!("cannot read {}: {e}", path.display()));
    if std::env::var_os("XTASK_KEEP_DEBUG").is_some_and(|v| v == "1") || !library_path.is_file() {
        // Kept as built; a missing library gets its "cannot read" error here.
        return read(library_path);
    }
    let file_name = library_path.file_name().map(|n| n.to_string_lossy().into_owned()).unwrap_or_default();
    let strip = format!("{tools}strip");
    let stripped = scratch_dir.join(format!(".{file_name}.stripped"));
    let status = Command::new(&strip).arg("--strip-debug").arg("-o").arg(&stripped).arg(library_path).status();
    let library = match status {
        Ok(s) if s.success() => read(&stripped),
        Ok(s) => {
            eprintln!("xtask: `{strip} --strip-debug` failed ({s}): {} ships with its debug information", file_name);
            read(library_path)
        }
        Err(e) => {
            eprintln!("xtask: no `{strip}` program ({e}): {} ships with its debug information", file_name);
            read(library_path)
        }
    };
    let _ = fs::remove_file(&stripped);
    library
}

/// Writes the zip atomically (temporary file, then rename) so a reader never sees half an FMU.
fn write_fmu_archive(path: &Path, model_description: &str, libraries: &[(String, Vec<u8>)]) -> Result<(), String> {
    let temporary = path.with_extension("fmu.tmp");
    let file = fs::File::create(&temporary).map_err(|e| format!("cannot create {}: {e}", temporary.display()))?;
    let mut zip = zip::ZipWriter::new(file);
    let options = zip::write::SimpleFileOptions::default().compression_method(zip::CompressionMethod::Deflated);
    let zip_error = |e: zip::result::ZipError| format!("writing {}: {e}", temporary.display());
    let io_error = |e: std::io::Error| format!("writing {}: {e}", temporary.display());
    zip.start_file("modelDescription.xml", options).map_err(zip_error)?;
    zip.write_all(model_description.as_bytes()).map_err(io_error)?;
    for (entry, library) in libraries {
        zip.start_file(entry.as_str(), options).map_err(zip_error)?;
        zip.write_all(library).map_err(io_error)?;
    }
    zip.finish().map_err(zip_error)?;
    fs::rename(&temporary, path).map_err(|e| format!("cannot move {} to {}: {e}", temporary.display(), path.display()))
}

fn check_model_descriptions(root: &Path) -> Result<(), String> {
    build_release(root, &fmu_packages())?;
    let target = target_dir(root);
    let mut stale = Vec::new();
    for (version, xmls) in all_descriptions(&target)? {
        for (fmu, xml) in FMUS.iter().zip(&xmls) {
            let committed = committed_description_path(root, fmu, version);
            if fs::read_to_string(&committed).ok().as_deref() != Some(xml.as_str()) {
                stale.push(committed.display().to_string());
            }
        }
    }
    let versions: Vec<&str> = FMI_VERSIONS.iter().map(|v| v.name).collect();
    if stale.is_empty() {
        println!("model descriptions match the code (FMI {})", versions.join(", FMI "));
        Ok(())
    } else {
        Err(format!("stale model descriptions (run `cargo xtask fmu` and commit): {}", stale.join(", ")))
    }
}

fn optimize(root: &Path, args: &[String]) -> Result<(), String> {
    deps::ensure(&[deps::Group::Orchestrator])?;
    // The optimization runs the FMUs here: only the host's library is needed.
    eprintln!("xtask: optimize packages the host platform only (`cargo xtask fmu` packages every platform)");
    package_fmus(root, true)?;
    build_release(root, &["orchestrator"])?;
    let bin = target_dir(root).join("release").join(format!("orchestrator{}", std::env::consts::EXE_SUFFIX));
    let mut command = Command::new(bin);
    command.current_dir(root).arg("optimize").args(args);
    run(command)
}

const USAGE: &str = "usage: cargo xtask <fmu [--host-only] | optimize [ARGS...] | check-model-descriptions | deps [--tests] [--mpi] [--host-only]>";

fn main() -> ExitCode {
    let root = workspace_root();
    let args: Vec<String> = std::env::args().skip(1).collect();
    let result = match args.first().map(String::as_str) {
        Some("fmu") => match &args[1..] {
            [] => package_fmus(&root, false).map(|_| ()),
            [flag] if flag == "--host-only" => package_fmus(&root, true).map(|_| ()),
            _ => Err(USAGE.to_string()),
        },
        Some("optimize") => optimize(&root, &args[1..]),
        Some("check-model-descriptions") => check_model_descriptions(&root),
        Some("deps") => deps::groups_for(&args[1..]).and_then(|groups| deps::ensure(&groups)).map(|()| {
            println!("xtask deps: everything needed is installed");
        }),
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

#[cfg(test)]
mod tests {
    use super::*;

    #[test]
    fn windows_imports() {
        for dll in ["KERNEL32.dll", "ntdll.dll", "bcryptprimitives.dll", "msvcrt.dll", "USERENV.dll", "WS2_32.dll"] {
            assert!(allowed_windows_import(dll), "{dll}");
        }
        assert!(allowed_windows_import("api-ms-win-core-synch-l1-2-0.dll"));
        for dll in ["libgcc_s_seh-1.dll", "libwinpthread-1.dll", "VCRUNTIME140.dll", "ucrtbase.dll", "api-ms-win-crt-runtime-l1-1-0.dll"] {
            assert!(!allowed_windows_import(dll), "{dll}");
        }
    }

    #[test]
    fn platforms() {
        let host = "x86_64-unknown-linux-gnu";
        assert_eq!(triples_to_build(host, true), [host]);
        assert_eq!(triples_to_build(host, false), [host, "x86_64-pc-windows-gnu", "aarch64-unknown-linux-gnu"]);
        // Every platform folder names a known target; FMI 2.0 has no aarch64 Linux folder.
        for version in &FMI_VERSIONS {
            for (_, triple) in version.platforms {
                assert!(target(triple).is_ok(), "{triple}");
            }
        }
        assert!(!FMI_VERSIONS[0].platforms.iter().any(|(_, t)| *t == "aarch64-unknown-linux-gnu"));
        assert_eq!(shared_library_name(Os::Windows, "body"), ("body.dll".to_string(), "body.dll".to_string()));
        assert_eq!(shared_library_name(Os::Linux, "body"), ("libbody.so".to_string(), "body.so".to_string()));
    }
}
