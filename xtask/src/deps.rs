//! What the builds and the tests need from the system, found or installed in one place.
//!
//! `cargo xtask fmu`, `cargo xtask optimize` and the test script (`cargo xtask deps --tests`)
//! all go through [`ensure`]: each [`Requirement`] says how to detect it and which Debian
//! package (or rustup target) provides it. Whatever is missing is installed in one go
//! (`apt-get update` once, then one `apt-get install`) when this user may (root, or
//! password-less `sudo -n`); otherwise the build stops before it starts, with one line naming
//! the packages to install.

use std::path::Path;
use std::process::{Command, Stdio};

/// Why something is needed; each command asks for the groups it uses.
#[derive(Clone, Copy, PartialEq, Eq, Debug)]
pub enum Group {
    /// libclang, for the `fmi` crate's bindgen (the orchestrator and the Rust tests).
    Orchestrator,
    /// The cross linkers, strip programs and Rust targets for the Windows and aarch64 FMU binaries.
    Cross,
    /// What the cross-run test needs: Wine for the Windows binary, qemu-user for the aarch64 one.
    CrossRun,
    /// Headless Chromium, for the test that opens the gait viewer's pages
    /// (tests/python/test_viewer.py): `deps --tests`.
    Viewer,
    /// OpenMPI, for the orchestrator's Cargo feature `mpi` (the `mpi` crate finds it through
    /// `mpicc`) and its tests (`mpirun`): `deps --mpi`.
    Mpi,
}

/// How a requirement is detected.
enum Check {
    /// A shared library known to the dynamic linker (`ldconfig -p`): `lib<name>.so` or
    /// `lib<name>-<version>.so`; `LIBCLANG_PATH` (clang-sys's own override) is accepted too.
    SharedLibrary(&'static str),
    /// A program on `PATH`.
    Program(&'static str),
    /// A file that must exist (e.g. a cross C library).
    File(&'static str),
    /// A program on `PATH` or at a fixed place (Debian's wine64 installs no `PATH` entry).
    ProgramOrFile(&'static str, &'static str),
    /// A Rust target's standard library for the active toolchain.
    RustTarget(&'static str),
}

/// Where a requirement comes from.
enum Source {
    Apt(&'static str),
    Rustup(&'static str),
}

struct Requirement {
    group: Group,
    what: &'static str,
    check: Check,
    source: Source,
}

const REQUIREMENTS: &[Requirement] = &[
    Requirement {
        group: Group::Orchestrator,
        what: "libclang (the fmi crate's bindgen)",
        check: Check::SharedLibrary("clang"),
        source: Source::Apt("libclang-dev"),
    },
    Requirement {
        group: Group::Cross,
        what: "x86_64-w64-mingw32-gcc (Windows linker)",
        check: Check::Program("x86_64-w64-mingw32-gcc"),
        source: Source::Apt("gcc-mingw-w64-x86-64"),
    },
    Requirement {
        group: Group::Cross,
        what: "x86_64-w64-mingw32-strip / -objdump",
        check: Check::Program("x86_64-w64-mingw32-objdump"),
        source: Source::Apt("binutils-mingw-w64-x86-64"),
    },
    Requirement {
        group: Group::Cross,
        what: "aarch64-linux-gnu-gcc (aarch64 linker)",
        check: Check::Program("aarch64-linux-gnu-gcc"),
        source: Source::Apt("gcc-aarch64-linux-gnu"),
    },
    Requirement {
        group: Group::Cross,
        what: "aarch64-linux-gnu-strip",
        check: Check::Program("aarch64-linux-gnu-strip"),
        source: Source::Apt("binutils-aarch64-linux-gnu"),
    },
    Requirement {
        group: Group::Cross,
        what: "the aarch64 C library (libc6-dev-arm64-cross)",
        check: Check::File("/usr/aarch64-linux-gnu/lib/crt1.o"),
        source: Source::Apt("libc6-dev-arm64-cross"),
    },
    Requirement {
        group: Group::Cross,
        what: "Rust target x86_64-pc-windows-gnu",
        check: Check::RustTarget("x86_64-pc-windows-gnu"),
        source: Source::Rustup("x86_64-pc-windows-gnu"),
    },
    Requirement {
        group: Group::Cross,
        what: "Rust target aarch64-unknown-linux-gnu",
        check: Check::RustTarget("aarch64-unknown-linux-gnu"),
        source: Source::Rustup("aarch64-unknown-linux-gnu"),
    },
    Requirement {
        group: Group::CrossRun,
        what: "gcc (the native test importer)",
        check: Check::Program("gcc"),
        source: Source::Apt("gcc"),
    },
    Requirement {
        group: Group::CrossRun,
        what: "wine64 (runs the Windows binary)",
        check: Check::ProgramOrFile("wine64", "/usr/lib/wine/wine64"),
        source: Source::Apt("wine64"),
    },
    Requirement {
        group: Group::CrossRun,
        what: "qemu-aarch64 (runs the aarch64 binary)",
        check: Check::Program("qemu-aarch64"),
        source: Source::Apt("qemu-user"),
    },
    Requirement {
        group: Group::Viewer,
        what: "chromium (opens the gait viewer's pages headless)",
        check: Check::Program("chromium"),
        source: Source::Apt("chromium"),
    },
    Requirement {
        group: Group::Mpi,
        what: "mpicc (OpenMPI's headers and libraries, for the mpi crate)",
        check: Check::Program("mpicc"),
        source: Source::Apt("libopenmpi-dev"),
    },
    Requirement {
        group: Group::Mpi,
        what: "mpirun (OpenMPI's launcher)",
        check: Check::Program("mpirun"),
        source: Source::Apt("openmpi-bin"),
    },
];

fn on_path(program: &str) -> bool {
    std::env::var_os("PATH")
        .is_some_and(|path| std::env::split_paths(&path).any(|dir| dir.join(program).is_file()))
}

/// `lib<name>.so…` or `lib<name>-<digits and dots>.so…`.
fn is_library_file(file: &str, name: &str) -> bool {
    let Some(rest) = file.strip_prefix("lib").and_then(|r| r.strip_prefix(name)) else {
        return false;
    };
    match rest.strip_prefix('-') {
        // "libclang-14.so.1": the version's digits and dots, then "so" (its dot went with them).
        Some(versioned) => {
            let after = versioned.trim_start_matches(|c: char| c.is_ascii_digit() || c == '.');
            after.len() < versioned.len() && versioned.as_bytes()[0].is_ascii_digit() && after.starts_with("so")
        }
        None => rest.starts_with(".so"),
    }
}

fn shared_library_present(name: &str) -> bool {
    if let Some(dir) = std::env::var_os("LIBCLANG_PATH").filter(|_| name == "clang") {
        let found = std::fs::read_dir(Path::new(&dir))
            .map(|entries| entries.flatten().any(|e| is_library_file(&e.file_name().to_string_lossy(), name)))
            .unwrap_or(false);
        if found {
            return true;
        }
    }
    // ldconfig is in /sbin, which a normal user's PATH may lack.
    for ldconfig in ["ldconfig", "/sbin/ldconfig", "/usr/sbin/ldconfig"] {
        if let Ok(output) = Command::new(ldconfig).arg("-p").stderr(Stdio::null()).output() {
            if output.status.success() {
                return String::from_utf8_lossy(&output.stdout)
                    .lines()
                    .filter_map(|line| line.split_whitespace().next())
                    .any(|file| is_library_file(file, name));
            }
        }
    }
    false
}

fn rustc() -> Command {
    Command::new(std::env::var_os("RUSTC").unwrap_or_else(|| "rustc".into()))
}

fn rust_target_present(triple: &str) -> bool {
    let Ok(output) = rustc().args(["--print", "target-libdir", "--target", triple]).output() else {
        return false;
    };
    let dir = String::from_utf8_lossy(&output.stdout).trim().to_string();
    output.status.success()
        && std::fs::read_dir(&dir)
            .map(|entries| entries.flatten().any(|e| e.file_name().to_string_lossy().starts_with("libstd-")))
            .unwrap_or(false)
}

fn present(check: &Check) -> bool {
    match check {
        Check::SharedLibrary(name) => shared_library_present(name),
        Check::Program(program) => on_path(program),
        Check::File(path) => Path::new(path).exists(),
        Check::ProgramOrFile(program, path) => on_path(program) || Path::new(path).exists(),
        Check::RustTarget(triple) => rust_target_present(triple),
    }
}

/// The host's Rust target triple (`rustc -vV`).
pub fn host_triple() -> Result<String, String> {
    let output = rustc().arg("-vV").output().map_err(|e| format!("cannot run rustc -vV: {e}"))?;
    String::from_utf8_lossy(&output.stdout)
        .lines()
        .find_map(|line| line.strip_prefix("host: "))
        .map(str::to_string)
        .ok_or_else(|| "rustc -vV printed no host line".to_string())
}

fn is_root() -> bool {
    // /proc/self/status "Uid:\t<real>\t<effective>…"; without /proc, ask `id -u`.
    if let Ok(status) = std::fs::read_to_string("/proc/self/status") {
        if let Some(line) = status.lines().find(|l| l.starts_with("Uid:")) {
            return line.split_whitespace().nth(2) == Some("0");
        }
    }
    Command::new("id").arg("-u").output().is_ok_and(|o| String::from_utf8_lossy(&o.stdout).trim() == "0")
}

fn sudo_works() -> bool {
    on_path("sudo")
        && Command::new("sudo")
            .args(["-n", "true"])
            .stdin(Stdio::null())
            .stdout(Stdio::null())
            .stderr(Stdio::null())
            .status()
            .is_ok_and(|s| s.success())
}

fn run_quiet(mut command: Command) -> Result<(), String> {
    let shown = format!("{command:?}");
    let output = command.stdin(Stdio::null()).output().map_err(|e| format!("cannot run {shown}: {e}"))?;
    if output.status.success() {
        Ok(())
    } else {
        let stderr = String::from_utf8_lossy(&output.stderr);
        let last = stderr.lines().rfind(|l| !l.trim().is_empty()).unwrap_or("").to_string();
        Err(format!("{shown} failed ({}): {last}", output.status))
    }
}

/// Finds what `groups` need and installs what is missing, or fails with one line naming it.
pub fn ensure(groups: &[Group]) -> Result<(), String> {
    let wanted: Vec<&Requirement> = REQUIREMENTS.iter().filter(|r| groups.contains(&r.group)).collect();
    let missing: Vec<&Requirement> = wanted.iter().copied().filter(|r| !present(&r.check)).collect();
    if missing.is_empty() {
        return Ok(());
    }
    let mut packages: Vec<&str> = Vec::new();
    let mut targets: Vec<&str> = Vec::new();
    for requirement in &missing {
        match requirement.source {
            Source::Apt(package) if !packages.contains(&package) => packages.push(package),
            Source::Rustup(target) if !targets.contains(&target) => targets.push(target),
            _ => {}
        }
    }
    let what = missing.iter().map(|r| r.what).collect::<Vec<_>>().join(", ");
    // Everything that cannot be done is said in one line, before anything is installed.
    let rustup_command = format!("rustup target add {}", targets.join(" "));
    let and_rustup = if targets.is_empty() { String::new() } else { format!(" && {rustup_command}") };
    if !targets.is_empty() && !on_path("rustup") {
        return Err(format!("missing {what}; no rustup to add the Rust targets: install them for this toolchain ({rustup_command})"));
    }
    let mut use_sudo = false;
    if !packages.is_empty() {
        let install = format!("apt-get install {}", packages.join(" "));
        if !on_path("apt-get") {
            return Err(format!("missing {what}; no apt-get here: install the equivalents of the Debian packages ({install}){and_rustup}"));
        }
        if !is_root() {
            if !sudo_works() {
                return Err(format!(
                    "missing {what}; this user cannot install packages (not root, no password-less sudo): sudo {install}{and_rustup}"
                ));
            }
            use_sudo = true;
        }
    }
    if !targets.is_empty() {
        eprintln!("xtask: {rustup_command}");
        let mut command = Command::new("rustup");
        command.args(["target", "add"]).args(&targets);
        run_quiet(command)?;
    }
    if !packages.is_empty() {
        let apt = |args: &[&str]| {
            let mut command = if use_sudo {
                // sudo drops the environment: DEBIAN_FRONTEND goes through env.
                let mut sudo = Command::new("sudo");
                sudo.args(["-n", "env", "DEBIAN_FRONTEND=noninteractive", "apt-get"]);
                sudo
            } else {
                let mut apt_get = Command::new("apt-get");
                apt_get.env("DEBIAN_FRONTEND", "noninteractive");
                apt_get
            };
            command.args(args);
            command
        };
        eprintln!("xtask: apt-get update && apt-get install {} (for {what})", packages.join(" "));
        run_quiet(apt(&["update", "-qq"]))?;
        let mut install = vec!["install", "-y", "-qq", "--no-install-recommends"];
        install.extend(&packages);
        run_quiet(apt(&install))?;
    }
    let still: Vec<&str> = missing.iter().filter(|r| !present(&r.check)).map(|r| r.what).collect();
    if still.is_empty() {
        Ok(())
    } else {
        Err(format!("still missing after installing: {}", still.join(", ")))
    }
}

/// The groups a command line of `cargo xtask deps` asks for.
pub fn groups_for(args: &[String]) -> Result<Vec<Group>, String> {
    let mut groups = vec![Group::Orchestrator, Group::Cross];
    for arg in args {
        match arg.as_str() {
            "--tests" => groups.extend([Group::CrossRun, Group::Viewer]),
            "--mpi" => groups.push(Group::Mpi),
            "--host-only" => groups.retain(|g| *g != Group::Cross),
            other => return Err(format!("deps: unknown argument {other} (--tests, --mpi, --host-only)")),
        }
    }
    Ok(groups)
}

#[cfg(test)]
mod tests {
    use super::{groups_for, is_library_file, Group};

    #[test]
    fn mpi_is_a_group_of_its_own() {
        let groups = groups_for(&["--host-only".into(), "--mpi".into()]).expect("known arguments");
        assert_eq!(groups, vec![Group::Orchestrator, Group::Mpi]);
        assert!(!groups_for(&[]).expect("no arguments").contains(&Group::Mpi));
    }

    #[test]
    fn the_tests_need_the_browser() {
        let groups = groups_for(&["--tests".into()]).expect("known arguments");
        assert!(groups.contains(&Group::Viewer) && groups.contains(&Group::CrossRun), "{groups:?}");
        assert!(!groups_for(&[]).expect("no arguments").contains(&Group::Viewer));
    }

    #[test]
    fn library_names() {
        assert!(is_library_file("libclang.so", "clang"));
        assert!(is_library_file("libclang.so.1", "clang"));
        assert!(is_library_file("libclang-14.so.1", "clang"));
        assert!(is_library_file("libclang-14.0.6.so", "clang"));
        assert!(!is_library_file("libclang-cpp.so.14", "clang"));
        assert!(!is_library_file("libclangBasic.a", "clang"));
        assert!(!is_library_file("libclangsoup.so", "clang"));
    }
}
