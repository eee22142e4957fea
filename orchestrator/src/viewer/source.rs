//! Which files `orchestrator view RUN` reads: RUN is a walk CSV, a directory holding
//! `walk.csv` (an optimisation's `best/`, a `scenario walk` output directory), or an
//! optimisation's run directory (its `best/walk.csv`). The summary beside the CSV is read
//! when there is one: `summary.json` (best/) or `<stem>_summary.json` (`walk_summary.json`
//! of a scenario).

use std::path::{Path, PathBuf};

use serde_json::Value;

use crate::error::Error;
use crate::master::record::Recorder;

/// A run read from disk.
pub struct Source {
    pub csv: PathBuf,
    pub summary_path: Option<PathBuf>,
    pub recorder: Recorder,
    pub summary: Option<Value>,
}

/// The walk CSV that `run` names (see the module documentation).
pub fn csv_of(run: &Path) -> Result<PathBuf, Error> {
    if run.is_file() {
        return Ok(run.to_owned());
    }
    if !run.is_dir() {
        return Err(Error::Usage(format!("{}: no such file or directory (a run directory, its best/, a scenario output directory or a walk CSV)", run.display())));
    }
    let candidates = [run.join("walk.csv"), run.join("best").join("walk.csv")];
    candidates.iter().find(|p| p.is_file()).cloned().ok_or_else(|| {
        Error::Usage(format!(
            "{}: a directory without {} or {}: not a run directory, best/ or scenario output (run `orchestrator optimize` or `orchestrator scenario walk`, or name a walk CSV)",
            run.display(),
            candidates[0].display(),
            candidates[1].display()
        ))
    })
}

/// The summary written beside `csv`, if any.
pub fn summary_of(csv: &Path) -> Option<PathBuf> {
    let dir = csv.parent()?;
    let stem = csv.file_stem()?.to_string_lossy();
    let own = dir.join(format!("{stem}_summary.json"));
    // `summary.json` belongs to best/'s walk.csv only: another CSV in a directory with one is
    // not the run it summarises.
    let best = (stem == "walk").then(|| dir.join("summary.json"));
    std::iter::once(own).chain(best).find(|p| p.is_file())
}

/// Reads the run `run` names: its CSV (errors name the file and line) and its summary.
pub fn read(run: &Path) -> Result<Source, Error> {
    let csv = csv_of(run)?;
    let recorder = super::csv::read(&csv)?;
    let summary_path = summary_of(&csv);
    let summary = match &summary_path {
        Some(path) => {
            let text = std::fs::read_to_string(path).map_err(|e| Error::io(format!("reading {}", path.display()), e))?;
            Some(serde_json::from_str(&text).map_err(|e| Error::Usage(format!("{}: not a valid summary (JSON): {e}", path.display())))?)
        }
        None => None,
    };
    Ok(Source { csv, summary_path, recorder, summary })
}
