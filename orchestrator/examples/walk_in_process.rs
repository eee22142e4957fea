//! Runs the walking system in process (the `fmu-body` and `fmu-controller` cores, no FMUs)
//! with the default controller parameters, and writes the CSV and the walking plots.
//!
//! `cargo run --release -p orchestrator --example walk_in_process -- [OUT_DIR] [STOP_TIME_S]`

use std::path::{Path, PathBuf};

use orchestrator::master::simulate;
use orchestrator::plots;
use orchestrator::system::{resolve, SystemDescription};
use orchestrator::walking::monolithic;

fn main() -> Result<(), Box<dyn std::error::Error>> {
    let mut args = std::env::args().skip(1);
    let out_dir = PathBuf::from(args.next().unwrap_or_else(|| "walk-in-process".into()));
    let stop_time: f64 = args.next().map(|s| s.parse()).transpose()?.unwrap_or(10.0);
    std::fs::create_dir_all(&out_dir)?;

    let mut description = SystemDescription::default_walking(Path::new("unused"));
    description.stop_time = stop_time;
    let system = resolve(&description, monolithic::walking_interfaces())?;
    let simulation = simulate::simulate_with(&system, monolithic::walking_slaves())?;
    let recorder = &simulation.recorder;
    recorder.write_csv(&out_dir.join("walk.csv"))?;
    if let Some(outcome) = &simulation.walking {
        println!("{}: {:?}, fitness {}", outcome.stop, outcome.metrics, outcome.fitness);
    }

    let heel_strike = plots::first_heel_strike(recorder, 1.0, 50.0).unwrap_or(0.0);
    let overlay = plots::NormativeOverlay { cycle: plots::NormativeCycle::winter2009()?, period: 1.0, heel_strike };
    plots::joint_angles(&out_dir.join("walk_joint_angles.png"), "walking (in process)", recorder, Some(&overlay))?;
    plots::impedance(&out_dir.join("walk_impedance.png"), "θref, k, b", recorder, None)?;
    let poses = plots::poses(recorder, 0.1)?;
    plots::stick_figures(&out_dir.join("walk_stick_figures.png"), "every 0.1 s", &poses, 0.0)?;
    let summary = simulation.walking.as_ref().map(orchestrator::viewer::outcome_summary).transpose()?;
    orchestrator::viewer::write_recording(&out_dir.join("walk_viewer.html"), "walking (in process)", recorder, summary.as_ref())?;
    println!("wrote {}", out_dir.display());
    Ok(())
}
