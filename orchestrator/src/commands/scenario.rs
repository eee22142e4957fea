//! `orchestrator scenario <swing|impact|slide|walk>`: one of SPEC 5's validation scenarios,
//! run and plotted.

use std::path::PathBuf;

use clap::Args;

use super::{hint_when_defaults_fall, print_gait};
use crate::error::Error;
use crate::locate;
use crate::scenarios::{self, ScenarioKind, ScenarioOptions};

/// `orchestrator scenario <swing|impact|slide|walk>`.
#[derive(Debug, Args)]
pub struct ScenarioArgs {
    /// Which scenario of SPEC 5.
    #[arg(value_enum)]
    pub scenario: ScenarioKind,
    /// Directory for the CSV and the plots.
    #[arg(long, default_value = "scenarios")]
    pub out_dir: PathBuf,
    /// Directory with body.fmu and controller.fmu (default: <workspace>/target/fmu).
    #[arg(long)]
    pub fmu_dir: Option<PathBuf>,
    /// Directory with another winter2009_gait_cycle.csv (default: the built-in copy of Winter's cycle).
    #[arg(long)]
    pub data_dir: Option<PathBuf>,
    /// Controller parameters (JSON keyed by controller parameter names), walk only.
    #[arg(long)]
    pub params: Option<PathBuf>,
    /// Communication step (s).
    #[arg(long)]
    pub step: Option<f64>,
    /// Stop time (s).
    #[arg(long)]
    pub stop_time: Option<f64>,
    /// Who walks (or swings), in which exoskeleton: a subject file (height, mass, exoskeleton
    /// preset, body values) [default: 1.80 m, 75 kg, no exoskeleton mass].
    #[arg(long)]
    pub subject: Option<PathBuf>,
}

/// Runs the scenario, prints what it found (and for the walk the gait analysis and the re-runs
/// at h/2 and h/4) and writes its CSV, plots and, for the walk, `walk_summary.json`.
pub fn run(args: ScenarioArgs) -> Result<(), Error> {
    let walk = args.scenario == ScenarioKind::Walk;
    // The gait the hint names was tuned at the default step.
    let default_parameters = args.params.is_none() && args.step.is_none();
    let options = ScenarioOptions {
        fmu_dir: args.fmu_dir.unwrap_or_else(locate::default_fmu_dir),
        // Winter's cycle serves the walk only: a --data-dir is not read for the other scenarios.
        normative: crate::plots::NormativeCycle::from_dir_or_builtin(args.data_dir.as_deref().filter(|_| walk))?,
        out_dir: args.out_dir,
        params: args.params,
        step: args.step,
        stop_time: args.stop_time,
        subject: args.subject.as_deref().map(crate::subject::Subject::from_file).transpose()?,
    };
    let report = scenarios::run(args.scenario, &options)?;
    for warning in &report.warnings {
        eprintln!("warning: {warning}");
    }
    let simulation = &report.simulation;
    println!("{}: simulated {:.3} s", args.scenario.name(), simulation.end.end_time);
    if let Some(outcome) = &simulation.walking {
        let m = &outcome.metrics;
        println!(
            "stop: {}; distance {:.3} m, active torque {:.1} N·m·s, speed {:.3} m/s, fitness {:.6}",
            outcome.stop,
            m.distance,
            m.torque_active,
            m.mean_speed(),
            outcome.fitness
        );
        if default_parameters {
            hint_when_defaults_fall(outcome);
        }
    }
    // Heel strikes, the steady stride against Winter's and healthy adults, the filtered ground
    // force, effort (see `gait`), and the re-runs at smaller steps.
    if let Some(summary) = &report.walk {
        print_gait(&summary.gait);
        summary.half_step.print("half the step");
        summary.quarter_step.print("a quarter of the step");
    }
    for file in &report.files {
        println!("wrote {}", file.display());
    }
    match simulation.failure() {
        Some(e) => Err(e),
        None => Ok(()),
    }
}
