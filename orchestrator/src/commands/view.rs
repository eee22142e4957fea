//! `orchestrator view RUN [RUN_B]`: the gait viewer page of a run, or of two side by side.

use std::path::PathBuf;

use clap::Args;

use crate::error::Error;
use crate::viewer::{self, source, Page, Run};

/// `orchestrator view`.
#[derive(Debug, Args)]
#[command(after_help = "RUN is resolved in this order: a file is read as a walk CSV; a directory with walk.csv is an \
optimisation's best/ or a `scenario walk` output directory; a directory with best/walk.csv is an optimisation's run \
directory. The summary beside the CSV is shown when there is one (best/summary.json, or <stem>_summary.json such as \
walk_summary.json); without one, the gait analysis is recomputed from the CSV.")]
pub struct ViewArgs {
    /// The run to show: a run directory, its best/, a scenario output directory or a walk CSV.
    pub run: PathBuf,
    /// A second run, drawn beside the first and dashed over it in the plots.
    pub compare: Option<PathBuf>,
    /// The page to write.
    #[arg(long, short, default_value = "walk_viewer.html")]
    pub output: PathBuf,
    /// A run's name on the page (give it once per run, in order) [default: the path given].
    #[arg(long)]
    pub label: Vec<String>,
    /// Directory with another winter2009_gait_cycle.csv (default: the built-in copy of Winter's cycle).
    #[arg(long)]
    pub data_dir: Option<PathBuf>,
}

/// Reads the run(s), writes the page and prints where.
pub fn run(args: ViewArgs) -> Result<(), Error> {
    let paths: Vec<PathBuf> = std::iter::once(args.run).chain(args.compare).collect();
    if args.label.len() > paths.len() {
        return Err(Error::Usage(format!("{} --label values for {} run(s)", args.label.len(), paths.len())));
    }
    let normative = crate::plots::NormativeCycle::from_dir_or_builtin(args.data_dir.as_deref())?;
    let mut runs = Vec::new();
    for (k, path) in paths.iter().enumerate() {
        let source = source::read(path)?;
        let label = args.label.get(k).cloned().unwrap_or_else(|| path.display().to_string());
        let recorder = &source.recorder;
        let run = Run::analysed(&label, recorder, &normative, source.summary.as_ref())?;
        let summary = source.summary_path.map_or_else(|| "no summary: recomputed from the CSV".to_owned(), |p| format!("summary {}", p.display()));
        println!("{label}: {} ({} rows; {} frames shown), {summary}", source.csv.display(), recorder.len(), run.t.len());
        runs.push(run);
    }
    let title = runs.iter().map(|r| r.label.as_str()).collect::<Vec<_>>().join(" vs ");
    viewer::html::write(&args.output, &Page { title, runs })?;
    let size = std::fs::metadata(&args.output).map(|m| m.len()).unwrap_or(0);
    println!("wrote {} ({:.0} kB)", args.output.display(), size as f64 / 1000.0);
    Ok(())
}
