//! `orchestrator robustness`: how large a disturbance a gait survives, kind by kind (#21).
//!
//! Each kind of the battery ([`battery`]) is scanned on its grid from easy to hard (pushes at
//! each of their stride phases) and reported as its *limit*: the hardest magnitude such that it
//! and every easier one survived. Survival is not monotone (a gait may fall at a 3 cm drop and
//! survive a 5 cm one), hence "every easier one"; the whole map is kept as well. A push kind's
//! limit is its worst phase's. What "survived" means: [`crate::walking::disturbance`].
//!
//! The runs are independent: they go through the optimiser's evaluator
//! ([`optim::evaluate_batch`]), one walking evaluator (FMUs or in-process cores) per thread.

pub mod battery;
pub mod plot;

use std::path::{Path, PathBuf};

use serde::{Deserialize, Serialize};

use crate::error::Error;
use crate::system::ResolvedSystem;
use crate::walking::disturbance::{Disturbance, DisturbanceKind, DisturbanceTargets};
use crate::walking::objective::WorkerError;
use crate::walking::scoring::StopReason;
use crate::walking::{monolithic, DisturbedOutcome, WalkingEvaluator};
use battery::Battery;

/// One run of the scan.
#[derive(Debug, Clone, PartialEq, Serialize, Deserialize)]
pub struct CaseResult {
    /// `None`: the nominal, undisturbed run.
    pub disturbance: Option<Disturbance>,
    pub survived: bool,
    /// How the run ended (`completed`, or the stop rule).
    pub stop: String,
    pub time_s: f64,
    /// The pelvis's forward position at the end (m).
    pub final_x_m: f64,
    /// Where the pelvis had to get to (m); `None` for the nominal run or a push never applied.
    pub finish_line_m: Option<f64>,
    /// When the push began (s).
    pub push_started_s: Option<f64>,
    /// The run's effort E (N·m·s, `docs/gaits.md`): ∫Στ² dt / (m·g·distance).
    pub effort: f64,
    /// Mean speed after the start-up (m/s).
    pub steady_speed_mps: f64,
}

/// One kind's scan.
#[derive(Debug, Clone, PartialEq, Serialize, Deserialize)]
pub struct KindResult {
    pub kind: DisturbanceKind,
    pub unit: String,
    pub grid: Vec<f64>,
    /// The pushes' stride phases (one `None` for the other kinds).
    pub phases: Vec<Option<f64>>,
    /// Per phase, per grid value.
    pub survived: Vec<Vec<bool>>,
    /// Per phase: how many grid values from the easiest on survived, each with all easier ones.
    pub survived_in_a_row: Vec<usize>,
    /// The kind's limit: the hardest magnitude survived with every easier one, at every phase;
    /// `None`: the easiest already fell.
    pub limit: Option<f64>,
    /// Every grid value survived at every phase: the true limit lies beyond the grid.
    pub beyond_grid: bool,
}

impl KindResult {
    /// The kind's count of easiest grid values survived in a row (its worst phase's).
    pub fn level(&self) -> usize {
        self.survived_in_a_row.iter().copied().min().unwrap_or(0)
    }
}

/// What a scan found.
#[derive(Debug, Clone, PartialEq, Serialize, Deserialize)]
pub struct RobustnessReport {
    pub params: Option<PathBuf>,
    pub in_process: bool,
    pub step_s: f64,
    pub stop_time_s: f64,
    pub nominal: CaseResult,
    pub kinds: Vec<KindResult>,
    /// Every run, nominal first.
    pub cases: Vec<CaseResult>,
}

/// How a scan runs.
#[derive(Debug, Clone)]
pub struct ScanSettings {
    /// The walking system, its controller parameters already set (start values).
    pub system: ResolvedSystem,
    pub in_process: bool,
    pub threads: usize,
    pub params: Option<PathBuf>,
}

/// The walking evaluator of a scan's system on this thread, with no optimised parameters (the
/// gait is in the system's start values).
pub fn evaluator(system: &ResolvedSystem, in_process: bool) -> Result<WalkingEvaluator, Error> {
    if in_process {
        Ok(WalkingEvaluator::new(system, monolithic::walking_slaves(), &[])?)
    } else {
        WalkingEvaluator::from_fmus(system, &[])
    }
}

/// The scan's runs as an [`optim::Objective`] over their index, so that the optimiser's evaluator
/// runs them in parallel.
struct Runs<'a> {
    settings: &'a ScanSettings,
    runs: &'a [Option<Disturbance>],
}

/// The metrics of one run, in the order [`case_from`] reads them.
const RUN_METRICS: [&str; 8] = ["survived", "time_s", "final_x_m", "finish_line_m", "push_started_s", "stop", "effort", "steady_speed_mps"];

/// The stop rules as numbers (the evaluator carries numbers only).
const STOPS: [&str; 5] = ["completed", "joint out of range", "centre of mass height", "non-finite value", "FMU failure"];

fn stop_code(stop: &StopReason) -> f64 {
    f64::from(match stop {
        StopReason::Completed => 0u8,
        StopReason::JointOutOfRange { .. } => 1,
        StopReason::ComHeight { .. } => 2,
        StopReason::NonFinite { .. } => 3,
        StopReason::SlaveFailed { .. } => 4,
    })
}

impl optim::Objective for Runs<'_> {
    type Worker = WalkingEvaluator;
    type Error = WorkerError;

    fn bounds(&self) -> Vec<(f64, f64)> {
        vec![(0.0, self.runs.len() as f64)]
    }

    fn metric_names(&self) -> Vec<String> {
        RUN_METRICS.iter().map(|s| (*s).to_owned()).collect()
    }

    fn new_worker(&self) -> Result<WalkingEvaluator, WorkerError> {
        evaluator(&self.settings.system, self.settings.in_process).map_err(|e| WorkerError(e.to_string()))
    }

    fn evaluate(&self, worker: &mut WalkingEvaluator, x: &[f64]) -> optim::Evaluation {
        let nan = || optim::Evaluation::new(f64::NAN, vec![f64::NAN; RUN_METRICS.len()]);
        let Some(run) = x.first().and_then(|&i| self.runs.get(i as usize)) else {
            return nan();
        };
        let outcome = match run {
            Some(disturbance) => worker.run_disturbed(&[], disturbance, &mut crate::master::NoObserver),
            None => worker.evaluate(&[]).map(|outcome| DisturbedOutcome {
                survived: outcome.stop == StopReason::Completed,
                final_x: worker.probe().last_sample().pelvis_x,
                finish_line: None,
                push_started: None,
                robust_fitness: outcome.fitness,
                outcome,
            }),
        };
        let Ok(d) = outcome else {
            return nan();
        };
        let m = &d.outcome.metrics;
        let survived = f64::from(u8::from(d.survived));
        optim::Evaluation::new(
            survived,
            vec![
                survived,
                m.time,
                d.final_x,
                d.finish_line.unwrap_or(f64::NAN),
                d.push_started.unwrap_or(f64::NAN),
                stop_code(&d.outcome.stop),
                worker.fitness.effort(m),
                m.steady_speed(),
            ],
        )
    }
}

fn case_from(disturbance: Option<Disturbance>, e: &optim::Evaluation) -> CaseResult {
    let v = |i: usize| e.metrics.get(i).copied().unwrap_or(f64::NAN);
    let finite = |x: f64| x.is_finite().then_some(x);
    CaseResult {
        disturbance,
        survived: v(0) == 1.0,
        stop: STOPS.get(v(5) as usize).filter(|_| v(5).is_finite()).unwrap_or(&"not run (refused)").to_string(),
        time_s: v(1),
        final_x_m: v(2),
        finish_line_m: finite(v(3)),
        push_started_s: finite(v(4)),
        effort: v(6),
        steady_speed_mps: v(7),
    }
}

/// Every run of `battery`'s scans: for each kind, each phase (pushes), each grid value.
fn scan_runs(battery: &Battery) -> Vec<Disturbance> {
    let mut runs = Vec::new();
    for (kind, scan) in &battery.scans {
        for phase in scan.phases(*kind) {
            for &magnitude in &scan.grid {
                runs.push(Disturbance {
                    kind: *kind,
                    magnitude,
                    phase,
                });
            }
        }
    }
    runs
}

/// Scans `battery` (every kind, phase and magnitude, plus the nominal run) and reports.
pub fn scan(settings: &ScanSettings, battery: &Battery) -> Result<RobustnessReport, Error> {
    let disturbed = scan_runs(battery);
    // Refuse what this body cannot take before anything runs.
    let roles = settings
        .system
        .walking
        .ok_or_else(|| Error::Usage("a robustness scan needs a walking system (a [walking] table)".into()))?;
    let targets = DisturbanceTargets::new(&settings.system, roles.body, roles.controller);
    for d in &disturbed {
        targets.check(d, settings.system.start_time, settings.system.stop_time).map_err(|e| Error::Usage(e.to_string()))?;
    }
    let runs: Vec<Option<Disturbance>> = std::iter::once(None).chain(disturbed.iter().copied().map(Some)).collect();
    let positions: Vec<Vec<f64>> = (0..runs.len()).map(|i| vec![i as f64]).collect();
    let objective = Runs {
        settings,
        runs: &runs,
    };
    let evaluations = optim::evaluate_batch(&objective, &positions, settings.threads, None)
        .map_err(|e| Error::Optimize(e.to_string()))?
        .ok_or_else(|| Error::Optimize("the scan was stopped".into()))?;
    let cases: Vec<CaseResult> = runs.iter().zip(&evaluations).map(|(run, e)| case_from(*run, e)).collect();
    let mut kinds = Vec::new();
    let mut next = 1;
    for (kind, scan) in &battery.scans {
        let phases = scan.phases(*kind);
        let mut survived = Vec::with_capacity(phases.len());
        for _ in &phases {
            survived.push(cases[next..next + scan.grid.len()].iter().map(|c| c.survived).collect::<Vec<bool>>());
            next += scan.grid.len();
        }
        let survived_in_a_row: Vec<usize> = survived.iter().map(|row| row.iter().take_while(|&&s| s).count()).collect();
        let level = survived_in_a_row.iter().copied().min().unwrap_or(0);
        kinds.push(KindResult {
            kind: *kind,
            unit: kind.unit().to_owned(),
            grid: scan.grid.clone(),
            phases,
            survived,
            survived_in_a_row,
            limit: level.checked_sub(1).map(|i| scan.grid[i]),
            beyond_grid: level == scan.grid.len(),
        });
    }
    Ok(RobustnessReport {
        params: settings.params.clone(),
        in_process: settings.in_process,
        step_s: settings.system.step,
        stop_time_s: settings.system.stop_time,
        nominal: cases[0].clone(),
        kinds,
        cases,
    })
}

impl RobustnessReport {
    /// The table printed by `orchestrator robustness`: one row per kind.
    pub fn table(&self) -> String {
        let mut out = String::new();
        let n = &self.nominal;
        out.push_str(&format!(
            "nominal: {} after {:.2} s, {:.2} m, {:.3} m/s after the start-up, effort {:.3} N·m·s\n",
            n.stop, n.time_s, n.final_x_m, n.steady_speed_mps, n.effort
        ));
        out.push_str(&format!("{:<14} {:>10} {:>6}  {:<}\n", "kind", "limit", "unit", "survived per grid value (phases: rows)"));
        for k in &self.kinds {
            let beyond = if k.beyond_grid { "≥ " } else { "" };
            let limit = k.limit.map_or_else(|| "none".to_owned(), |l| format!("{beyond}{l}"));
            for (row, (phase, survived)) in k.phases.iter().zip(&k.survived).enumerate() {
                let marks: String = survived.iter().map(|&s| if s { '+' } else { '.' }).collect();
                let phase = phase.map_or_else(String::new, |p| format!(" at {:>3.0} %", 100.0 * p));
                if row == 0 {
                    out.push_str(&format!("{:<14} {:>10} {:>6}  {marks}{phase}\n", k.kind.name(), limit, k.unit));
                } else {
                    out.push_str(&format!("{:<14} {:>10} {:>6}  {marks}{phase}\n", "", "", ""));
                }
            }
        }
        out
    }

    /// Writes `robustness.json` and `survival_map.png` into `dir`.
    pub fn write(&self, dir: &Path) -> Result<(), Error> {
        std::fs::create_dir_all(dir).map_err(|e| Error::io(format!("creating {}", dir.display()), e))?;
        let path = dir.join("robustness.json");
        let text = serde_json::to_string_pretty(self).map_err(|e| Error::Optimize(e.to_string()))?;
        std::fs::write(&path, text).map_err(|e| Error::io(format!("writing {}", path.display()), e))?;
        plot::survival_map(&dir.join("survival_map.png"), self)
    }
}

/// Runs one disturbed case with a recorder and writes its CSV, stick figures (on the terrain),
/// joint angles and viewer page (terrain and push drawn) into `dir`.
pub fn plot_case(settings: &ScanSettings, disturbance: &Disturbance, dir: &Path) -> Result<DisturbedOutcome, Error> {
    let roles = settings.system.walking.ok_or_else(|| Error::Usage("--plot-case needs a walking system".into()))?;
    DisturbanceTargets::new(&settings.system, roles.body, roles.controller)
        .check(disturbance, settings.system.start_time, settings.system.stop_time)
        .map_err(|e| Error::Usage(e.to_string()))?;
    std::fs::create_dir_all(dir).map_err(|e| Error::io(format!("creating {}", dir.display()), e))?;
    let mut evaluator = evaluator(&settings.system, settings.in_process)?;
    let system = &settings.system;
    let mut recorder = crate::master::record::Recorder::new(system, &system.record);
    let outcome = evaluator.run_disturbed(&[], disturbance, &mut recorder)?;
    let phase = disturbance.phase.map_or_else(String::new, |p| format!("_at_{:.0}", 100.0 * p));
    let stem = format!("case_{}_{}{phase}", disturbance.kind, disturbance.magnitude).replace('.', "_");
    let csv = dir.join(format!("{stem}.csv"));
    recorder.write_csv(&csv).map_err(|e| Error::io(format!("writing {}", csv.display()), e))?;
    let title = format!("{}: {}", disturbance.label(), if outcome.survived { "survived" } else { "not survived" });
    crate::plots::joint_angles(&dir.join(format!("{stem}_joint_angles.png")), &title, &recorder, None)?;
    let poses = crate::plots::poses(&recorder, 0.1)?;
    let floor = floor_profile(disturbance, &poses);
    crate::plots::stick_figures_over(&dir.join(format!("{stem}_stick_figures.png")), &title, &poses, &floor)?;
    // The viewer page, on the terrain and with the push: neither is in the recording (the
    // terrain is the body's parameters, the push its inputs, which the system does not record).
    let summary = crate::viewer::outcome_summary(&outcome.outcome)?;
    let mut run = crate::viewer::Run::analysed(&title, &recorder, &crate::plots::NormativeCycle::winter2009()?, Some(&summary))?;
    run.set_floor(&floor);
    if let (Some(from_s), Some(force_n)) = (outcome.push_started, disturbance.push_force()) {
        run.add_push(crate::viewer::Push { from_s, to_s: from_s + crate::walking::disturbance::PUSH_DURATION, force_n });
    }
    let page = crate::viewer::Page { title: title.clone(), runs: vec![run] };
    crate::viewer::html::write(&dir.join(format!("{stem}_viewer.html")), &page)?;
    Ok(outcome)
}

/// The floor under the stick figures: the terrain of `disturbance` over the figures' span.
fn floor_profile(disturbance: &Disturbance, poses: &[crate::plots::Pose]) -> Vec<(f64, f64)> {
    let xs = poses.iter().flat_map(|p| p.legs.iter().flatten().map(|q| q.0));
    let (lo, hi) = xs.fold((0.0_f64, 1.0_f64), |(lo, hi), x| (lo.min(x), hi.max(x)));
    match disturbance.terrain() {
        None => vec![(lo - 0.2, 0.0), (hi + 0.2, 0.0)],
        Some(t) => {
            let n = 400;
            let (a, b) = (lo - 0.2, hi + 0.2);
            let mut points: Vec<(f64, f64)> = (0..=n).map(|i| a + (b - a) * i as f64 / n as f64).map(|x| (x, t.height_at(x))).collect();
            // The step's riser, vertical.
            if t.step_height != 0.0 && (a..b).contains(&t.step_x) {
                points.push((t.step_x, 0.0));
                points.push((t.step_x, t.step_height + t.height_at(t.step_x)));
                points.sort_by(|p, q| p.0.total_cmp(&q.0));
            }
            points
        }
    }
}
