//! `orchestrator simulate`: run a system (default: the walking system of target/fmu) and write
//! its CSV.

use std::path::{Path, PathBuf};

use clap::Args;

use super::{hint_when_defaults_fall, print_warnings};
use crate::error::Error;
use crate::locate;
use crate::master::simulate::{controller_parameters_from_json, simulate, Simulation};
use crate::system::{load_and_resolve, ResolvedSystem, SystemDescription};
use crate::walking::scoring::FitnessKind;

#[derive(Args)]
pub struct SimulateArgs {
    /// System description (TOML, .ssp package or SystemStructure.ssd); default: the walking
    /// system of target/fmu.
    #[arg(long)]
    pub system: Option<PathBuf>,
    /// Coupling scheme: gauss-seidel (default: outputs handed over in feedthrough order at
    /// each point) or jacobi (every FMU steps on the others' outputs of the previous step).
    #[arg(long, value_enum)]
    pub coupling: Option<crate::master::Coupling>,
    /// Directory with body.fmu and controller.fmu for the default system.
    #[arg(long)]
    pub fmu_dir: Option<PathBuf>,
    /// Controller parameters: JSON object keyed by controller parameter names.
    #[arg(long)]
    pub params: Option<PathBuf>,
    /// Output CSV (time + recorded variables).
    #[arg(long, short, default_value = "simulation.csv")]
    pub output: PathBuf,
    /// Communication step (s), overriding the system's.
    #[arg(long)]
    pub step: Option<f64>,
    /// Stop time (s), overriding the system's.
    #[arg(long)]
    pub stop_time: Option<f64>,
    /// Fitness function for walking systems: eq10, torque-power, speed-target, effort.
    #[arg(long)]
    pub fitness: Option<FitnessKind>,
    /// Requested speed (m/s) of the effort and speed-target fitness functions (default 1.33).
    #[arg(long)]
    pub speed: Option<f64>,
    /// Who walks, in which exoskeleton: a subject file (height, mass, exoskeleton preset, body
    /// values) applied to the system's body [default: the body's own values].
    #[arg(long)]
    pub subject: Option<PathBuf>,
    /// Also write the gait viewer page beside the CSV, <stem>_viewer.html (a walking system's
    /// run; docs/viewer.md).
    #[arg(long)]
    pub html: bool,
}

/// Runs the system, writes its CSV and prints the run's summary (and the walking score).
pub fn run(args: SimulateArgs) -> Result<(), Error> {
    let mut description = match &args.system {
        Some(path) => SystemDescription::from_file(path)?,
        None => SystemDescription::default_walking(&args.fmu_dir.clone().unwrap_or_else(locate::default_fmu_dir)),
    };
    if let Some(step) = args.step {
        description.step = step;
    }
    if let Some(stop) = args.stop_time {
        description.stop_time = stop;
    }
    if let Some(coupling) = args.coupling {
        description.coupling = coupling;
    }
    if let (Some(kind), Some(walking)) = (args.fitness, description.walking.as_mut()) {
        walking.fitness = kind;
    }
    if let Some(speed) = args.speed {
        match description.walking.as_mut() {
            Some(walking) => walking.speed = Some(speed),
            None => return Err(Error::Usage("--speed needs a walking system (a [walking] table)".into())),
        }
    }
    if let Some(path) = &args.subject {
        crate::subject::Subject::from_file(path)?.apply(&mut description)?;
    }
    let mut system = load_and_resolve(&description)?;
    print_warnings(&system);
    if let Some(path) = &args.params {
        add_controller_parameters(&mut system, path)?;
    }
    let simulation = simulate(&system)?;
    simulation
        .recorder
        .write_csv(&args.output)
        .map_err(|e| Error::Io {
            context: format!("writing {}", args.output.display()),
            source: e,
        })?;
    print_summary(&simulation, &args.output);
    if args.html && simulation.recorder.is_empty() {
        eprintln!("note: no row was recorded, so no viewer page was written");
    } else if args.html {
        // Written for a fall too: the page shows how it fell.
        let page = viewer_path(&args.output);
        let summary = simulation.walking.as_ref().map(crate::viewer::outcome_summary).transpose()?;
        crate::viewer::write_recording(&page, &args.output.display().to_string(), &simulation.recorder, summary.as_ref())?;
        println!("wrote {}", page.display());
    }
    if let (None, None, None, Some(outcome)) = (&args.system, &args.params, &args.step, &simulation.walking) {
        hint_when_defaults_fall(outcome);
    }
    match simulation.failure() {
        Some(error) => Err(error),
        None => Ok(()),
    }
}

/// `<dir>/<stem>_viewer.html` for the CSV `<dir>/<stem>.csv`.
fn viewer_path(csv: &Path) -> PathBuf {
    let stem = csv.file_stem().map_or_else(|| "simulation".into(), |s| s.to_string_lossy());
    csv.with_file_name(format!("{stem}_viewer.html"))
}

/// Adds the controller parameters of the JSON file `path` to the system's controller.
pub(crate) fn add_controller_parameters(system: &mut ResolvedSystem, path: &Path) -> Result<(), Error> {
    let controller = system
        .walking
        .map(|roles| roles.controller)
        .or_else(|| system.fmu_index("controller"))
        .ok_or_else(|| Error::Usage("--params needs a system with a controller ([walking] table or an instance named \"controller\")".into()))?;
    let values = controller_parameters_from_json(path, system, controller)?;
    system.fmus[controller].start_values.extend(values);
    Ok(())
}

fn print_summary(simulation: &Simulation, csv: &Path) {
    println!("wrote {} ({} rows)", csv.display(), simulation.recorder.len());
    println!("time simulated: {:.4} s", simulation.end.end_time);
    match &simulation.walking {
        Some(outcome) => {
            let m = &outcome.metrics;
            println!("stop reason:    {}", outcome.stop);
            println!("distance:       {:.4} m", m.distance);
            println!("active torque:  {:.4} N·m·s", m.torque_active);
            println!("mean speed:     {:.4} m/s", m.mean_speed());
            println!("positive work:  {:.4} J", m.positive_work);
            println!("∫Στ² dt:        {:.1} N²·m²·s", m.torque_squared);
            println!("steady speed:   {:.4} m/s (after the {} s start-up)", m.steady_speed(), crate::walking::scoring::STARTUP_TIME);
            if m.peak_grf_bw > 0.0 {
                println!("peak force:     {:.3} body weights (filtered, after the start-up)", m.peak_grf_bw);
            }
            println!("fitness:        {:.6}", outcome.fitness);
        }
        None => {
            let reason = match &simulation.end.failure {
                Some(failure) => format!("failure: {failure}"),
                None => "completed".to_owned(),
            };
            println!("stop reason:    {reason}");
        }
    }
}
