//! `orchestrator robustness --params gait.json`: the disturbance battery on one gait (#21): a
//! table, `robustness.json` and `survival_map.png`; `--plot-case` also plots one disturbed run.

use std::path::PathBuf;

use clap::Args;

use crate::error::Error;
use crate::locate;
use crate::robustness::battery::Battery;
use crate::robustness::{plot_case, scan, ScanSettings};
use crate::walking::disturbance::{Disturbance, DisturbanceKind};
use crate::walking::objective::ObjectiveSettings;
use crate::walking::scoring::FitnessKind;

/// `orchestrator robustness`.
#[derive(Debug, Args)]
pub struct RobustnessArgs {
    /// The gait: controller parameters (JSON keyed by controller parameter names, e.g. a run's
    /// best/params.json) [default: the controller's own defaults].
    #[arg(long)]
    pub params: Option<PathBuf>,
    /// Battery file with the scans ([scan.<kind>] grid = [...]) [default: the standard battery
    /// of every kind].
    #[arg(long)]
    pub battery: Option<PathBuf>,
    /// Directory for robustness.json, survival_map.png and the --plot-case files.
    #[arg(long, default_value = "robustness")]
    pub out_dir: PathBuf,
    /// Also record and plot one disturbed run: KIND:MAGNITUDE[:PHASE], e.g.
    /// push-forward:20:0.25 or step-down:3.
    #[arg(long, value_parser = parse_case)]
    pub plot_case: Option<Disturbance>,
    /// Worker threads (0: all cores).
    #[arg(long, default_value_t = 0)]
    pub threads: usize,
    /// Run the cores in process instead of the FMUs (same scheme, same results).
    #[arg(long)]
    pub in_process: bool,
    /// Directory with body.fmu and controller.fmu (default: <workspace>/target/fmu).
    #[arg(long)]
    pub fmu_dir: Option<PathBuf>,
    /// Who walks, in which exoskeleton: a subject file (height, mass, exoskeleton preset, body
    /// values; see orchestrator/src/subject.rs) [default: 1.80 m, 75 kg, no exoskeleton mass].
    #[arg(long)]
    pub subject: Option<PathBuf>,
    /// Communication step (s).
    #[arg(long, default_value_t = 1e-3)]
    pub step: f64,
    /// Length of each run (s).
    #[arg(long, default_value_t = crate::walking::scoring::MAX_RUN_TIME)]
    pub stop_time: f64,
}

/// `KIND:MAGNITUDE[:PHASE]`, checked as a disturbance.
fn parse_case(text: &str) -> Result<Disturbance, String> {
    let parts: Vec<&str> = text.split(':').map(str::trim).collect();
    let (kind, magnitude, phase) = match parts.as_slice() {
        [kind, magnitude] => (*kind, *magnitude, None),
        [kind, magnitude, phase] => (*kind, *magnitude, Some(*phase)),
        _ => return Err(format!("{text:?}: expected KIND:MAGNITUDE[:PHASE], e.g. push-forward:20:0.25")),
    };
    let names: Vec<&str> = DisturbanceKind::ALL.iter().map(|k| k.name()).collect();
    let kind = DisturbanceKind::from_name(kind).ok_or_else(|| format!("unknown kind {kind:?}; the kinds are {}", names.join(", ")))?;
    let number = |s: &str| s.parse::<f64>().map_err(|_| format!("{s:?} is not a number"));
    let disturbance = Disturbance {
        kind,
        magnitude: number(magnitude)?,
        phase: phase.map(number).transpose()?,
    };
    disturbance.validate().map_err(|e| e.to_string())?;
    Ok(disturbance)
}

pub fn run(args: RobustnessArgs) -> Result<(), Error> {
    let battery = match &args.battery {
        Some(path) => {
            let battery = Battery::from_file(path)?;
            if battery.scans.is_empty() {
                return Err(Error::Battery {
                    path: path.clone(),
                    message: "no [scan.<kind>]: nothing to scan".into(),
                });
            }
            battery
        }
        None => Battery::standard(),
    };
    let objective = ObjectiveSettings {
        // The effort fitness reads the body weight, which the effort per metre needs.
        fitness: FitnessKind::Effort,
        in_process: args.in_process,
        fmu_dir: args.fmu_dir.clone().unwrap_or_else(locate::default_fmu_dir),
        step: args.step,
        stop_time: args.stop_time,
        check_step_ratio: None,
        speed: None,
        frequency_bounds: None,
        grf_limit: None,
        robust: None,
        closed_loop: false,
        fixed: Default::default(),
        subject: args.subject.as_deref().map(crate::subject::Subject::from_file).transpose()?,
    };
    let mut system = objective.system()?;
    super::print_warnings(&system);
    if let Some(path) = &args.params {
        super::simulate::add_controller_parameters(&mut system, path)?;
    }
    let settings = ScanSettings {
        system,
        in_process: args.in_process,
        threads: if args.threads == 0 {
            std::thread::available_parallelism().map_or(1, |n| n.get())
        } else {
            args.threads
        },
        params: args.params.clone(),
    };
    let started = std::time::Instant::now();
    let report = scan(&settings, &battery)?;
    print!("{}", report.table());
    println!(
        "{} runs in {:.1} s on {} threads",
        report.cases.len(),
        started.elapsed().as_secs_f64(),
        settings.threads
    );
    report.write(&args.out_dir)?;
    println!("wrote {} and {}", args.out_dir.join("robustness.json").display(), args.out_dir.join("survival_map.png").display());
    if let Some(case) = &args.plot_case {
        let outcome = plot_case(&settings, case, &args.out_dir)?;
        println!(
            "{}: {} ({}, {:.2} s, pelvis at {:.2} m)",
            case.label(),
            if outcome.survived { "survived" } else { "not survived" },
            outcome.outcome.stop,
            outcome.outcome.metrics.time,
            outcome.final_x
        );
    }
    Ok(())
}

#[cfg(test)]
mod tests {
    use super::*;

    #[test]
    fn cases_parse_and_bad_ones_say_why() {
        let push = parse_case("push-forward:20:0.25").expect("valid");
        assert_eq!((push.kind, push.magnitude, push.phase), (DisturbanceKind::PushForward, 20.0, Some(0.25)));
        assert_eq!(parse_case("step-down:3").expect("valid").phase, None);
        for (bad, needle) in [
            ("push-forward:20", "needs a phase"),
            ("kerb:3", "unknown kind"),
            ("step-up:high", "not a number"),
            ("step-up", "KIND:MAGNITUDE"),
        ] {
            let message = parse_case(bad).expect_err(bad);
            assert!(message.contains(needle), "{bad}: {message}");
        }
    }
}
