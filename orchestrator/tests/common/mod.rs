//! What the test files that run the real FMUs share (`mod common;` in each).

// Each test file compiles its own copy and uses only part of it.
#![allow(dead_code)]

use std::path::{Path, PathBuf};
use std::process::{Command, Output};

/// Panics, naming the command that builds them, unless `dir` holds body.fmu and controller.fmu.
pub fn assert_built(dir: &Path) {
    for name in ["body.fmu", "controller.fmu"] {
        assert!(
            dir.join(name).is_file(),
            "{} is missing: build the FMUs first with `cargo xtask fmu` (or set ORCHESTRATOR_FMU_DIR)",
            dir.join(name).display()
        );
    }
}

/// The FMI 2.0 FMUs' folder (`target/fmu` or `ORCHESTRATOR_FMU_DIR`), built.
pub fn fmu_dir() -> PathBuf {
    let dir = orchestrator::locate::default_fmu_dir();
    assert_built(&dir);
    dir
}

/// Runs `orchestrator` with `args`, failing the test if it panicked (every failure must be an
/// `error:` line, never a panic).
pub fn cli(args: &[&str]) -> Output {
    checked(Command::new(env!("CARGO_BIN_EXE_orchestrator")).args(args))
}

/// [`cli`] run from `dir`, with `ORCHESTRATOR_FMU_DIR` at the built FMUs.
pub fn cli_in(dir: &Path, args: &[&str]) -> Output {
    checked(Command::new(env!("CARGO_BIN_EXE_orchestrator")).args(args).current_dir(dir).env("ORCHESTRATOR_FMU_DIR", fmu_dir()))
}

fn checked(command: &mut Command) -> Output {
    let output = command.output().expect("run orchestrator");
    let stderr = String::from_utf8_lossy(&output.stderr);
    assert!(!stderr.contains("panicked"), "the CLI panicked: {stderr}");
    output
}
