//! `orchestrator torque-speed RUN...`: the drive requirements of one or more walks side by
//! side (#22): per joint type the peak and RMS torque, the peak and 99th-percentile speed, the
//! peak power, and their torque-speed envelopes in one plot. Reads what `optimize` (a run
//! directory's `best/summary.json`) and `scenario walk` (`walk_summary.json`) wrote.

use std::path::{Path, PathBuf};

use clap::Args;
use serde::Deserialize;

use crate::error::Error;
use crate::gait::torque_speed::{TorqueSpeed, JOINT_TYPES};
use crate::walking::scoring::RunMetrics;

/// `orchestrator torque-speed`.
#[derive(Debug, Args)]
pub struct TorqueSpeedArgs {
    /// Run directories (their best/summary.json), scenario output directories
    /// (walk_summary.json) or summary JSON files.
    #[arg(required = true)]
    pub runs: Vec<PathBuf>,
    /// A label per run, in order [default: each run's directory name].
    #[arg(long)]
    pub label: Vec<String>,
    /// The envelopes' plot; the figures go to the same name with .csv.
    #[arg(long, short, default_value = "torque_speed.png")]
    pub output: PathBuf,
}

/// The parts of a summary this command reads.
#[derive(Debug, Deserialize)]
struct Summary {
    metrics: RunMetrics,
    gait: GaitPart,
}

#[derive(Debug, Deserialize)]
struct GaitPart {
    speed_after_startup_mps: f64,
    #[serde(default)]
    torque_speed: Vec<TorqueSpeed>,
}

/// One run as read.
struct Run {
    label: String,
    summary: Summary,
}

/// The summary file of `path`: itself if a file, else the first of `best/summary.json`,
/// `summary.json`, `walk_summary.json` in it.
fn summary_path(path: &Path) -> Result<PathBuf, Error> {
    if path.is_file() {
        return Ok(path.to_owned());
    }
    if !path.is_dir() {
        return Err(Error::Usage(format!("{}: no such run directory or summary file", path.display())));
    }
    ["best/summary.json", "summary.json", "walk_summary.json"]
        .iter()
        .map(|name| path.join(name))
        .find(|p| p.is_file())
        .ok_or_else(|| {
            Error::Usage(format!(
                "{}: neither best/summary.json (an optimize run), summary.json nor walk_summary.json (scenario walk) is in it",
                path.display()
            ))
        })
}

fn read_run(path: &Path, label: Option<&String>) -> Result<Run, Error> {
    let file = summary_path(path)?;
    let text = std::fs::read_to_string(&file).map_err(|e| Error::io(format!("reading {}", file.display()), e))?;
    let summary: Summary = serde_json::from_str(&text).map_err(|e| {
        Error::Usage(format!(
            "{}: not a walk summary of this orchestrator ({e}); replay the gait with `orchestrator scenario walk --params <its params.json>`",
            file.display()
        ))
    })?;
    if summary.gait.torque_speed.len() != JOINT_TYPES.len() {
        return Err(Error::Usage(format!(
            "{}: no torque-speed envelopes (written by an older orchestrator): replay the gait with `orchestrator scenario walk --params <its params.json>`",
            file.display()
        )));
    }
    let label = match label {
        Some(label) => label.clone(),
        // The run directory's name: `runs/tall/best/summary.json` is "tall".
        None => {
            let dir = if path.is_dir() { path } else { path.parent().unwrap_or(path) };
            let dir = if dir.file_name().is_some_and(|n| n == "best") { dir.parent().unwrap_or(dir) } else { dir };
            dir.canonicalize().ok().and_then(|d| d.file_name().map(|n| n.to_string_lossy().into_owned())).unwrap_or_else(|| path.display().to_string())
        }
    };
    Ok(Run { label, summary })
}

/// Reads the runs, prints the table, writes the plot and the CSV.
pub fn run(args: TorqueSpeedArgs) -> Result<(), Error> {
    if !args.label.is_empty() && args.label.len() != args.runs.len() {
        return Err(Error::Usage(format!("{} labels for {} runs: give one per run, or none", args.label.len(), args.runs.len())));
    }
    let runs: Vec<Run> = args.runs.iter().enumerate().map(|(i, path)| read_run(path, args.label.get(i))).collect::<Result<_, _>>()?;
    // The table shows each figure under a short name, the CSV under its full one.
    let short = ["peak", "mean", "RMS", "ω rad/s", "p99 τ", "p99 ω", "P W", "brake W", "braking"];
    let mut csv = String::from("run,total_mass_kg,speed_after_startup_mps,effort_Nms,joint");
    let width = runs.iter().map(|r| r.label.chars().count()).fold(12, usize::max);
    let mut header = format!("{:<width$} {:>8} {:>7} {:>7}  {:<6}", "run", "mass kg", "v m/s", "E N·m·s", "joint");
    if let Some(first) = runs.first().and_then(|r| r.summary.gait.torque_speed.first()) {
        for ((name, _), short) in first.figures().iter().zip(short) {
            csv.push_str(&format!(",{name}"));
            header.push_str(&format!(" {short:>7}"));
        }
    }
    csv.push('\n');
    println!("{header}");
    for run in &runs {
        let m = &run.summary.metrics;
        let (mass, speed, effort) = (m.body_mass, run.summary.gait.speed_after_startup_mps, m.effort());
        for t in &run.summary.gait.torque_speed {
            let mut line = format!("{:<width$} {mass:>8.1} {speed:>7.3} {effort:>7.2}  {:<6}", run.label, t.joint);
            csv.push_str(&format!("{},{mass},{speed},{effort},{}", csv_field(&run.label), t.joint));
            for (name, value) in t.figures() {
                // Torques, powers to the unit; speeds to 0.1 rad/s; the braking share to 0.01.
                let digits = if name.contains("speed") { 1 } else if name == "braking_fraction" { 2 } else { 0 };
                line.push_str(&format!(" {value:>7.digits$}"));
                csv.push_str(&format!(",{value}"));
            }
            println!("{line}");
            csv.push('\n');
        }
    }
    let labelled: Vec<(String, Vec<TorqueSpeed>)> = runs.iter().map(|r| (r.label.clone(), r.summary.gait.torque_speed.clone())).collect();
    crate::plots::torque_speed_comparison(&args.output, "torque-speed envelopes: the torque each drive needs at each speed", &labelled)?;
    let csv_path = args.output.with_extension("csv");
    std::fs::write(&csv_path, csv).map_err(|e| Error::io(format!("writing {}", csv_path.display()), e))?;
    println!("wrote {} and {}", args.output.display(), csv_path.display());
    Ok(())
}

/// A label as one CSV field (quoted when it holds a comma or a quote).
fn csv_field(text: &str) -> String {
    if text.contains([',', '"', '\n']) {
        format!("\"{}\"", text.replace('"', "\"\""))
    } else {
        text.to_owned()
    }
}
