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
    let mut csv = String::from(
        "run,total_mass_kg,speed_after_startup_mps,effort_Nms,joint,peak_abs_torque_Nm,mean_abs_torque_Nm,rms_torque_Nm,peak_speed_rad_per_s,p99_abs_torque_Nm,p99_speed_rad_per_s,peak_power_W,peak_braking_power_W,braking_fraction\n",
    );
    println!(
        "{:<24} {:>8} {:>7} {:>7}  {:<6} {:>6} {:>6} {:>6} {:>7} {:>6} {:>7} {:>6} {:>7}",
        "run", "mass kg", "v m/s", "E N·m·s", "joint", "peak", "mean", "RMS", "ω rad/s", "p99 τ", "p99 ω", "P W", "brake W"
    );
    for run in &runs {
        let m = &run.summary.metrics;
        let effort = m.effort();
        for t in &run.summary.gait.torque_speed {
            println!(
                "{:<24} {:>8.1} {:>7.3} {:>7.2}  {:<6} {:>6.0} {:>6.0} {:>6.0} {:>7.1} {:>6.0} {:>7.1} {:>6.0} {:>7.0}",
                run.label,
                m.body_mass,
                run.summary.gait.speed_after_startup_mps,
                effort,
                t.joint,
                t.peak_abs_torque_nm,
                t.mean_abs_torque_nm,
                t.rms_torque_nm,
                t.peak_speed_rad_per_s,
                t.p99_abs_torque_nm,
                t.p99_speed_rad_per_s,
                t.peak_power_w,
                t.peak_braking_power_w
            );
            csv.push_str(&format!(
                "{},{},{},{},{},{},{},{},{},{},{},{},{},{}\n",
                csv_field(&run.label),
                m.body_mass,
                run.summary.gait.speed_after_startup_mps,
                effort,
                t.joint,
                t.peak_abs_torque_nm,
                t.mean_abs_torque_nm,
                t.rms_torque_nm,
                t.peak_speed_rad_per_s,
                t.p99_abs_torque_nm,
                t.p99_speed_rad_per_s,
                t.peak_power_w,
                t.peak_braking_power_w,
                t.braking_fraction
            ));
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
