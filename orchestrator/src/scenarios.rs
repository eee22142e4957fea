//! The validation scenarios of SPEC 5, each a system description plus its plots.
//!
//! * `swing`, `impact`, `slide`: the body FMU alone (no controller, torque inputs left at
//!   0), trunk fixed, start values from `fmu_body::scenario` (the body helper's source of
//!   truth, also written to notes/body-scenarios.md), 10 s; plot: joint angles (Figs 3-5).
//! * `walk`: the default walking system, optionally with controller parameters; plots:
//!   joint angles with Winter's normative curves, θref/k/b per joint (whole run and first
//!   2 s, Figs 9-10), stick figures every 0.1 s (Fig 8), the filtered vertical ground force
//!   per foot over the steady strides (`walk_grf.png`), `walk_summary.json` (the run's
//!   metrics, the gait analysis (`gait`) and re-runs at half and a quarter of the
//!   communication step) and the gait viewer page `walk_viewer.html` ([`crate::viewer`]).

use std::path::{Path, PathBuf};

use crate::error::Error;
use crate::master::simulate::{controller_parameters_from_json, simulate, Simulation};
use crate::master::slave::Value;
use crate::plots;
use crate::system::{load_and_resolve, FmuEntry, ResolvedSystem, SystemDescription};

/// Which scenario.
#[derive(Debug, Clone, Copy, PartialEq, Eq, clap::ValueEnum)]
pub enum ScenarioKind {
    /// SPEC 5.1 passive swing.
    Swing,
    /// SPEC 5.2 ground impact.
    Impact,
    /// SPEC 5.3 ground sliding.
    Slide,
    /// SPEC 5.4 walking with the controller.
    Walk,
}

impl ScenarioKind {
    pub fn name(self) -> &'static str {
        match self {
            ScenarioKind::Swing => "swing",
            ScenarioKind::Impact => "impact",
            ScenarioKind::Slide => "slide",
            ScenarioKind::Walk => "walk",
        }
    }

    fn title(self) -> &'static str {
        match self {
            ScenarioKind::Swing => "passive swing (trunk fixed, no ground contact)",
            ScenarioKind::Impact => "ground impact (trunk fixed, hips +π/4)",
            ScenarioKind::Slide => "ground sliding (trunk fixed, lower ground)",
            ScenarioKind::Walk => "walking with the impedance controller",
        }
    }
}

/// The system of a passive scenario: the body FMU alone with the scenario's start values.
pub fn passive_description(kind: ScenarioKind, fmu_dir: &Path) -> SystemDescription {
    let scenario = match kind {
        ScenarioKind::Swing | ScenarioKind::Walk => fmu_body::scenario::swing(),
        ScenarioKind::Impact => fmu_body::scenario::impact(),
        ScenarioKind::Slide => fmu_body::scenario::slide(),
    };
    let mut parameters = toml::Table::new();
    parameters.insert("trunk_fixed".into(), toml::Value::Boolean(scenario.params.trunk_fixed));
    parameters.insert("stops.enabled".into(), toml::Value::Boolean(scenario.params.stops.enabled));
    parameters.insert("ground.height".into(), toml::Value::Float(scenario.params.ground_height));
    parameters.insert("pelvis.y0".into(), toml::Value::Float(scenario.q0[fmu_body::dof::PELVIS_Y]));
    for (j, joint) in crate::walking::scoring::JOINTS.iter().enumerate() {
        parameters.insert(format!("{joint}.angle0"), toml::Value::Float(scenario.q0[fmu_body::dof::HIP_L + j]));
    }
    let mut fmu = std::collections::BTreeMap::new();
    fmu.insert(
        "body".to_owned(),
        FmuEntry {
            path: fmu_dir.join("body.fmu"),
            parameters,
        },
    );
    SystemDescription {
        step: 1e-3,
        stop_time: 10.0,
        start_time: 0.0,
        fmu,
        connect_by_name: false,
        connection: Vec::new(),
        record: None,
        walking: None,
        coupling: crate::system::Coupling::default(),
        package: None,
    }
}

/// Options of a scenario run.
#[derive(Debug, Clone)]
pub struct ScenarioOptions {
    pub fmu_dir: PathBuf,
    /// Winter's normative cycle, overlaid on the walking joint angles.
    pub normative: plots::NormativeCycle,
    pub out_dir: PathBuf,
    /// Controller parameter JSON (walk only).
    pub params: Option<PathBuf>,
    pub step: Option<f64>,
    pub stop_time: Option<f64>,
    /// Who walks (or swings), in which exoskeleton.
    pub subject: Option<crate::subject::Subject>,
}

/// What a scenario run produced.
pub struct ScenarioReport {
    pub simulation: Simulation,
    pub files: Vec<PathBuf>,
    pub warnings: Vec<String>,
    /// The walk's gait analysis and step re-runs (walk only).
    pub walk: Option<WalkSummary>,
}

/// `walk_summary.json`: what a walk achieved, its gait, and whether it survives a smaller
/// communication step.
#[derive(Debug, serde::Serialize)]
pub struct WalkSummary {
    pub fitness: f64,
    pub stop: crate::walking::scoring::StopReason,
    pub completed: bool,
    pub mean_speed_mps: f64,
    /// The run's metrics as a whole.
    pub metrics: crate::walking::scoring::RunMetrics,
    pub gait: crate::gait::GaitSummary,
    /// The same walk at h/2 and h/4 (the body sub-steps within each communication step, so
    /// its integration step shrinks with it).
    pub half_step: crate::report::StepCheck,
    pub quarter_step: crate::report::StepCheck,
}

/// Runs a scenario, writes `<out_dir>/<name>.csv` and its plots.
pub fn run(kind: ScenarioKind, options: &ScenarioOptions) -> Result<ScenarioReport, Error> {
    let mut description = match kind {
        ScenarioKind::Walk => SystemDescription::default_walking(&options.fmu_dir),
        passive => passive_description(passive, &options.fmu_dir),
    };
    if let Some(step) = options.step {
        description.step = step;
    }
    if let Some(stop) = options.stop_time {
        description.stop_time = stop;
    }
    if let Some(subject) = &options.subject {
        subject.apply(&mut description)?;
    }
    let mut system = load_and_resolve(&description)?;
    // The passive scenarios leave the torque inputs unconnected on purpose.
    let mut warnings: Vec<String> = system
        .warnings
        .iter()
        .filter(|w| kind == ScenarioKind::Walk || !w.contains(".torque"))
        .cloned()
        .collect();
    if let (ScenarioKind::Walk, Some(path)) = (kind, &options.params) {
        let controller = system.walking.map(|r| r.controller).unwrap_or(1);
        let values = controller_parameters_from_json(path, &system, controller)?;
        system.fmus[controller].start_values.extend(values);
    } else if options.params.is_some() {
        return Err(Error::Usage("--params applies to the walk scenario only".into()));
    }
    std::fs::create_dir_all(&options.out_dir)
        .map_err(|e| Error::io(format!("creating {}", options.out_dir.display()), e))?;

    let simulation = simulate(&system)?;
    let name = kind.name();
    let mut files = Vec::new();
    let csv = options.out_dir.join(format!("{name}.csv"));
    simulation
        .recorder
        .write_csv(&csv)
        .map_err(|e| Error::io(format!("writing {}", csv.display()), e))?;
    files.push(csv);

    let recorder = &simulation.recorder;
    let title = format!("{name}: {}", kind.title());
    let mut walk = None;
    match kind {
        ScenarioKind::Walk => {
            let gait = crate::gait::analyse(recorder, &options.normative, &crate::gait::GaitOptions::default())?;
            if gait.cycle.is_none() && plots::first_heel_strike(recorder, 1.0, 50.0).is_none() {
                warnings.push("no right heel strike found after 1 s: Winter's curves start at t = 0".into());
            }
            let overlay = plots::NormativeOverlay::aligned(options.normative.clone(), &gait, recorder, 1.0 / gait_frequency(&system));
            let path = options.out_dir.join("walk_joint_angles.png");
            plots::joint_angles(&path, &title, recorder, Some(&overlay))?;
            files.push(path);
            let path = options.out_dir.join("walk_impedance.png");
            plots::impedance(&path, "θref, stiffness and damping per joint", recorder, None)?;
            files.push(path);
            let path = options.out_dir.join("walk_impedance_start.png");
            plots::impedance(&path, "start of the run: θref, stiffness and damping", recorder, Some((0.0, 2.0)))?;
            files.push(path);
            let poses = plots::poses(recorder, 0.1)?;
            let ground = ground_height(&system);
            let path = options.out_dir.join("walk_stick_figures.png");
            plots::stick_figures(&path, "snapshots every 0.1 s", &poses, ground)?;
            files.push(path);
            let forces = crate::gait::filtered_forces(recorder)?;
            let path = options.out_dir.join("walk_grf.png");
            plots::ground_force(&path, "vertical ground force per foot, filtered", &forces, &gait.ground_force)?;
            files.push(path);
            let path = options.out_dir.join("walk_torque_speed.png");
            plots::torque_speed(&path, crate::report::TORQUE_SPEED_TITLE, recorder, &gait.torque_speed)?;
            files.push(path);
            let viewer_page = options.out_dir.join("walk_viewer.html");
            let summary = match &simulation.walking {
                Some(outcome) => {
                    let summary = walk_summary(&system, outcome, gait.clone())?;
                    let path = options.out_dir.join("walk_summary.json");
                    let text = serde_json::to_string_pretty(&summary).map_err(|e| Error::Usage(format!("walk summary: {e}")))?;
                    std::fs::write(&path, text).map_err(|e| Error::io(format!("writing {}", path.display()), e))?;
                    files.push(path);
                    let value = serde_json::to_value(&summary).map_err(|e| Error::Usage(format!("walk summary: {e}")))?;
                    walk = Some(summary);
                    Some(value)
                }
                None => None,
            };
            crate::viewer::write_run(&viewer_page, &title, recorder, &gait, &overlay, summary.as_ref())?;
            files.push(viewer_page);
        }
        _ => {
            let path = options.out_dir.join(format!("{name}_joint_angles.png"));
            plots::joint_angles(&path, &title, recorder, None)?;
            files.push(path);
        }
    }
    Ok(ScenarioReport {
        simulation,
        files,
        warnings,
        walk,
    })
}

/// The walk's summary: `outcome` and `gait` of the run at the system's step, and the same
/// system re-run at half and a quarter of it.
fn walk_summary(system: &ResolvedSystem, outcome: &crate::walking::WalkingOutcome, gait: crate::gait::GaitSummary) -> Result<WalkSummary, Error> {
    let completed = outcome.stop == crate::walking::scoring::StopReason::Completed;
    let check = |divisor: f64| -> Result<crate::report::StepCheck, Error> {
        let mut smaller = system.clone();
        smaller.step = system.step / divisor;
        // Only the score is needed: record nothing.
        smaller.record.clear();
        let run = simulate(&smaller)?;
        let re_run = run.walking.ok_or_else(|| Error::Usage("the walking system lost its walking roles".into()))?;
        Ok(crate::report::StepCheck::from_outcome(smaller.step, &re_run, completed))
    };
    Ok(WalkSummary {
        fitness: outcome.fitness,
        stop: outcome.stop.clone(),
        completed,
        mean_speed_mps: outcome.metrics.mean_speed(),
        metrics: outcome.metrics,
        gait,
        half_step: check(2.0)?,
        quarter_step: check(4.0)?,
    })
}

/// A Real start value of `instance.variable`: the system's value if set, else the model
/// description's start, else `fallback`.
fn real_start(system: &ResolvedSystem, instance: &str, variable: &str, fallback: f64) -> f64 {
    let Some(index) = system.fmu_index(instance) else { return fallback };
    let fmu = &system.fmus[index];
    let Some(v) = fmu.interface.variable(variable) else { return fallback };
    let set = fmu
        .start_values
        .iter()
        .rev()
        .find(|s| s.value_reference == v.value_reference && s.value.var_type() == v.var_type);
    match set {
        Some(s) => match s.value {
            Value::Real(x) => x,
            _ => fallback,
        },
        None => v.start.as_deref().and_then(|s| s.parse().ok()).unwrap_or(fallback),
    }
}

fn gait_frequency(system: &ResolvedSystem) -> f64 {
    let instance = system
        .walking
        .map(|r| system.fmus[r.controller].name.clone())
        .unwrap_or_else(|| "controller".into());
    let f = real_start(system, &instance, "cpg.frequency", 1.0);
    if f > 0.0 {
        f
    } else {
        1.0
    }
}

fn ground_height(system: &ResolvedSystem) -> f64 {
    let instance = system
        .walking
        .map(|r| system.fmus[r.body].name.clone())
        .unwrap_or_else(|| "body".into());
    real_start(system, &instance, "ground.height", 0.0)
}

#[cfg(test)]
mod tests {
    use super::*;
    use crate::walking::monolithic;
    use crate::master::simulate::simulate_with;
    use crate::system::resolve;

    /// The walking plots from an in-process run (no FMUs needed).
    #[test]
    fn walking_plots_from_an_in_process_run() {
        let mut description = SystemDescription::default_walking(Path::new("unused"));
        description.stop_time = 1.2;
        let system = resolve(&description, monolithic::walking_interfaces()).expect("resolve");
        let simulation = simulate_with(&system, monolithic::walking_slaves()).expect("run");
        let recorder = &simulation.recorder;
        assert_eq!(recorder.len(), 1201);
        let dir = tempfile::tempdir().expect("tempdir");
        let cycle = plots::NormativeCycle::winter2009().expect("Winter data");
        let overlay = plots::NormativeOverlay { cycle, period: 1.0, heel_strike: 0.0 };
        let out = |name: &str| dir.path().join(name);
        plots::joint_angles(&out("angles.png"), "walk", recorder, Some(&overlay)).expect("angles");
        plots::impedance(&out("impedance.png"), "impedance", recorder, Some((0.0, 1.0))).expect("impedance");
        let poses = plots::poses(recorder, 0.1).expect("poses");
        assert_eq!(poses.len(), 13);
        plots::stick_figures(&out("sticks.png"), "sticks", &poses, 0.0).expect("sticks");
        // The viewer page, at 100 frames a second (its contents: viewer's tests).
        crate::viewer::write_recording(&out("walk_viewer.html"), "walk", recorder, None).expect("viewer");
        assert!(std::fs::metadata(out("walk_viewer.html")).map(|m| m.len()).unwrap_or(0) > 20_000);
        for name in ["angles.png", "impedance.png", "sticks.png"] {
            let size = std::fs::metadata(out(name)).map(|m| m.len()).unwrap_or(0);
            assert!(size > 1000, "{name}: {size} bytes");
        }
        // The stick figure's heel matches the body's own heel output at t = 0.
        let heel_x = recorder.series("heel_l.x").expect("heel");
        assert!((poses[0].legs[0][2].0 - heel_x[0]).abs() < 1e-9);
    }

    #[test]
    fn normative_overlay_wraps_and_negates_knee() {
        let cycle = plots::NormativeCycle::winter2009().expect("the built-in cycle");
        let overlay = plots::NormativeOverlay { cycle, period: 2.0, heel_strike: 0.5 };
        let at = |joint, t| overlay.curve(joint, &[t])[0];
        // One period later is the same point of the cycle.
        assert!((at(0, 0.7) - at(0, 2.7)).abs() < 1e-12);
        // At heel strike the hip is flexed (12.25°) and the knee nearly straight (−2.72°).
        assert!((at(0, 0.5) - 12.25f64.to_radians()).abs() < 1e-9);
        assert!((at(1, 0.5) + 2.72f64.to_radians()).abs() < 1e-9);
        // Mid-swing the knee is flexed: negative in our convention.
        assert!(at(1, 0.5 + 0.72 * 2.0) < -0.5);
    }
}
