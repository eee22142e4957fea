//! Finding the built FMUs without being told.

use std::path::{Path, PathBuf};

/// Ancestors of the working directory, then of this crate's source directory (so that the
/// binary works from anywhere inside the workspace, and tests work from the crate directory).
fn search_roots() -> Vec<PathBuf> {
    let mut roots = Vec::new();
    if let Ok(cwd) = std::env::current_dir() {
        roots.extend(cwd.ancestors().map(Path::to_path_buf));
    }
    roots.extend(Path::new(env!("CARGO_MANIFEST_DIR")).ancestors().map(Path::to_path_buf));
    roots
}

/// The workspace root: the nearest ancestor whose `Cargo.toml` has a `[workspace]` table.
pub fn workspace_root() -> Option<PathBuf> {
    search_roots().into_iter().find(|dir| {
        std::fs::read_to_string(dir.join("Cargo.toml"))
            .map(|text| text.lines().any(|l| l.trim() == "[workspace]"))
            .unwrap_or(false)
    })
}

/// The example gait of this checkout (`orchestrator/gaits/eq10-seed1.json`, the best of the
/// default optimisation), if it is there.
pub fn example_gait() -> Option<PathBuf> {
    let path = Path::new(env!("CARGO_MANIFEST_DIR")).join("gaits").join("eq10-seed1.json");
    path.is_file().then_some(path)
}

/// Where `cargo xtask fmu` puts `body.fmu` and `controller.fmu`: `$ORCHESTRATOR_FMU_DIR` if
/// set, else `<workspace root>/target/fmu`, else `target/fmu` under the working directory.
pub fn default_fmu_dir() -> PathBuf {
    if let Some(dir) = std::env::var_os("ORCHESTRATOR_FMU_DIR") {
        return PathBuf::from(dir);
    }
    if let Some(root) = workspace_root() {
        return root.join("target").join("fmu");
    }
    PathBuf::from("target").join("fmu")
}
