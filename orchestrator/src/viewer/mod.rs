//! The gait viewer: one self-contained HTML page per run (`walk_viewer.html`), or two runs
//! side by side (`orchestrator view`). This module builds what a page shows from a recording
//! and its summary: the stick figure's poses, the centre of mass, the ground reaction force
//! at each foot, the floor (and pushes, where a run has them), the plotted series and the
//! summary's rows. [`csv`] reads a walk CSV back, [`source`] finds a run's files, [`html`]
//! writes the page (the JavaScript and CSS are files under `viewer/assets/`).

pub mod csv;
pub mod html;
pub mod source;

use std::collections::BTreeMap;

use serde::Serialize;
use serde_json::Value;

use crate::error::Error;
use crate::gait::torque_speed::JOINT_TYPES;
use crate::master::record::Recorder;
use crate::plots::NormativeOverlay;
use crate::walking::scoring::JOINTS;

/// The display rate's finest interval (s): 100 frames a second, smooth enough to scrub and a
/// tenth of the CSV's rows at the default 1 ms step.
pub const FRAME_INTERVAL: f64 = 0.01;
/// At most this many frames per run: a long run is shown coarser, so that a page stays small.
pub const MAX_FRAMES: usize = 2000;

/// The columns a walk must have to be shown: the figure's coordinates (pelvis, back, joint
/// angles) and what the gait analysis reads (forces, body mass, feet, torques, velocities).
pub fn required_columns() -> Vec<String> {
    let mut columns: Vec<String> = ["pelvis.x", "pelvis.y", "back.angle", "grf_l.y", "grf_r.y", "mass.total", "heel_l.y", "toe_l.y", "heel_r.y", "toe_r.y"]
        .into_iter()
        .map(String::from)
        .collect();
    for quantity in ["angle", "torque", "velocity"] {
        columns.extend(JOINTS.iter().map(|joint| format!("{joint}.{quantity}")));
    }
    columns
}

/// The required columns that `recorder` lacks.
pub fn missing_columns(recorder: &Recorder) -> Vec<String> {
    required_columns().into_iter().filter(|c| !recorder.columns().contains(c)).collect()
}

/// An error naming `what` and the columns it lacks, unless `recorder` has them all.
fn require_walk(recorder: &Recorder, what: &str) -> Result<(), Error> {
    let missing = missing_columns(recorder);
    if missing.is_empty() {
        return Ok(());
    }
    Err(Error::Usage(format!("{what}: the recording has no column {} (the viewer needs a walk of the walking system)", missing.join(", "))))
}

/// A push drawn as an arrow at the trunk while it acts.
#[derive(Debug, Clone, Copy, PartialEq, Serialize)]
pub struct Push {
    /// When it begins and ends (s).
    pub from_s: f64,
    pub to_s: f64,
    /// World-frame force (N).
    pub force_n: [f64; 2],
}

/// One run as a page shows it. Every per-frame array has one entry per time of `t`.
#[derive(Debug, Clone, Serialize)]
pub struct Run {
    pub label: String,
    /// Frame times (s).
    pub t: Vec<f64>,
    /// Per frame: head, hip, then per leg (left, right) knee, ankle, heel, toe; (x, y) in m.
    pub pose: Vec<[f64; 20]>,
    /// Per frame the centre of mass (m), when recorded.
    pub com: Option<Vec<[f64; 2]>>,
    /// Per frame and foot (left, right): force (x, y) in body weights and the point it acts
    /// at (m; null off the ground): the middle of the foot's points in contact.
    pub grf: Vec<[f64; 8]>,
    /// The floor's profile, (x, y) points in order of x: flat unless set ([`Run::set_floor`]).
    pub floor: Vec<[f64; 2]>,
    pub pushes: Vec<Push>,
    /// Plotted series per frame: `<joint>_<side>.angle` and `.theta_ref` (degrees),
    /// `.stiffness`, `.damping`, `grf_l.bw`/`grf_r.bw` (filtered, body weights), and Winter's
    /// right-leg curves `winter.<joint type>` (degrees).
    pub series: BTreeMap<String, Vec<f64>>,
    /// The summary panel: (what, value) rows.
    pub summary: Vec<[String; 2]>,
}

/// `x` rounded to `digits` decimals: the page's numbers are read, not computed with.
fn round(x: f64, digits: i32) -> f64 {
    let scale = 10f64.powi(digits);
    (x * scale).round() / scale
}

fn point(p: (f64, f64)) -> [f64; 2] {
    [round(p.0, 3), round(p.1, 3)]
}

impl Run {
    /// The page's view of `recorder` (which must have [`required_columns`]): `gait` is its
    /// analysis, `overlay` Winter's cycle aligned on it, `summary` the run's `summary.json`
    /// (or the same shape built in memory; `None`: the rows come from `gait` and the recording
    /// alone).
    pub fn new(label: &str, recorder: &Recorder, gait: &crate::gait::GaitSummary, overlay: &NormativeOverlay, summary: Option<&Value>) -> Result<Self, Error> {
        require_walk(recorder, label)?;
        let times = recorder.times();
        let duration = times.last().copied().unwrap_or(0.0) - times.first().copied().unwrap_or(0.0);
        let interval = FRAME_INTERVAL.max(duration / MAX_FRAMES as f64);
        let mut rows = crate::plots::sample_indices(&times, interval);
        let poses = crate::plots::poses_at(recorder, &rows)?;
        if poses.is_empty() {
            return Err(Error::Usage(format!("{label}: the recording has no row with finite coordinates to draw")));
        }
        // A diverged run's frames end with its last finite pose.
        rows.truncate(poses.len());
        let t: Vec<f64> = rows.iter().map(|&i| round(times[i], 4)).collect();
        let pose = poses
            .iter()
            .map(|p| {
                let mut flat = [0.0; 20];
                let points = [p.head, p.hip].into_iter().chain(p.legs.iter().flatten().copied());
                for (k, q) in points.enumerate() {
                    [flat[2 * k], flat[2 * k + 1]] = point(q);
                }
                flat
            })
            .collect();
        let column = |name: &str| recorder.series(name).map(|v| rows.iter().map(|&i| v[i]).collect::<Vec<f64>>());
        let com = column("com.x").zip(column("com.y")).map(|(x, y)| x.into_iter().zip(y).map(point).collect());
        let forces = crate::gait::filtered_forces(recorder)?;
        let weight = forces.body_mass_kg * crate::gait::GRAVITY;
        let grf = ground_forces(recorder, &rows, &poses, weight);
        let mut series = BTreeMap::new();
        let degrees = |v: Vec<f64>| v.into_iter().map(|x| round(x.to_degrees(), 1)).collect::<Vec<f64>>();
        for joint in JOINTS {
            for (quantity, digits) in [("angle", None), ("theta_ref", None), ("stiffness", Some(1)), ("damping", Some(2))] {
                let name = format!("{joint}.{quantity}");
                if let Some(values) = column(&name) {
                    let shown = match digits {
                        None => degrees(values),
                        Some(d) => values.into_iter().map(|x| round(x, d)).collect(),
                    };
                    series.insert(name, shown);
                }
            }
        }
        for (foot, name) in ["grf_l.bw", "grf_r.bw"].into_iter().enumerate() {
            series.insert(name.to_owned(), rows.iter().map(|&i| round(forces.feet_bw[foot][i], 3)).collect());
        }
        let frame_times: Vec<f64> = rows.iter().map(|&i| times[i]).collect();
        for (j, joint) in JOINT_TYPES.iter().enumerate() {
            series.insert(format!("winter.{joint}"), degrees(overlay.curve(j, &frame_times)));
        }
        // Flat at 0, the body's default `ground.height`, 2 m beyond the feet (the page draws a
        // profile flat beyond its ends); a disturbed run sets its own ([`Run::set_floor`]).
        let xs = poses.iter().flat_map(|p| p.legs.iter().flatten().map(|q| q.0));
        let (lo, hi) = xs.fold((f64::INFINITY, f64::NEG_INFINITY), |(lo, hi), x| (lo.min(x), hi.max(x)));
        let floor = vec![point((lo - 2.0, 0.0)), point((hi + 2.0, 0.0))];
        let pushes = recorded_pushes(recorder, &times);
        Ok(Run {
            label: label.to_owned(),
            t,
            pose,
            com,
            grf,
            floor,
            pushes,
            series,
            summary: summary_rows(summary, gait, recorder),
        })
    }

    /// [`Run::new`] of a recording without its gait analysis at hand: analysed here against
    /// `normative`, Winter's cycle aligned with the recorded CPG period as the fallback.
    pub fn analysed(label: &str, recorder: &Recorder, normative: &crate::plots::NormativeCycle, summary: Option<&Value>) -> Result<Self, Error> {
        // Before the gait analysis, which would name only the first column missing.
        require_walk(recorder, label)?;
        let gait = crate::gait::analyse(recorder, normative, &crate::gait::GaitOptions::default())?;
        let overlay = NormativeOverlay::aligned(normative.clone(), &gait, recorder, recorded_period(recorder));
        Run::new(label, recorder, &gait, &overlay, summary)
    }

    /// A floor that is not flat (a disturbed run's terrain): (x, y) points in order of x.
    pub fn set_floor(&mut self, profile: &[(f64, f64)]) {
        self.floor = profile.iter().map(|&p| point(p)).collect();
    }

    /// A push the recording does not hold (the robustness battery applies it through the
    /// body's inputs, which the walking system does not record).
    pub fn add_push(&mut self, push: Push) {
        self.pushes.push(Push {
            from_s: round(push.from_s, 4),
            to_s: round(push.to_s, 4),
            force_n: push.force_n.map(|f| round(f, 1)),
        });
    }
}

/// Per frame and foot the recorded ground force (body weights) and where it acts: the middle
/// of the foot's points in contact (`heel_*.contact`, `toe_*.contact`; without those columns
/// the middle of the foot while the force is above zero).
fn ground_forces(recorder: &Recorder, rows: &[usize], poses: &[crate::plots::Pose], weight: f64) -> Vec<[f64; 8]> {
    let get = |name: &str| recorder.series(name);
    let feet = [("l", 0), ("r", 1)].map(|(side, leg)| {
        let fy = get(&format!("grf_{side}.y")).unwrap_or_default();
        let fx = get(&format!("grf_{side}.x")).unwrap_or_else(|| vec![0.0; fy.len()]);
        let heel = get(&format!("heel_{side}.contact"));
        let toe = get(&format!("toe_{side}.contact"));
        (leg, fx, fy, heel, toe)
    });
    rows.iter()
        .zip(poses)
        .map(|(&i, pose)| {
            let mut frame = [0.0; 8];
            for (leg, fx, fy, heel, toe) in &feet {
                let [_, _, heel_at, toe_at] = pose.legs[*leg];
                let on = |flag: &Option<Vec<f64>>| flag.as_ref().map(|v| v[i] > 0.5);
                let touching: Vec<(f64, f64)> = match (on(heel), on(toe)) {
                    (Some(h), Some(t)) => [(h, heel_at), (t, toe_at)].into_iter().filter(|(c, _)| *c).map(|(_, p)| p).collect(),
                    _ if fy[i] > 0.0 => vec![heel_at, toe_at],
                    _ => Vec::new(),
                };
                let at = if touching.is_empty() {
                    [f64::NAN, f64::NAN]
                } else {
                    let n = touching.len() as f64;
                    point((touching.iter().map(|p| p.0).sum::<f64>() / n, touching.iter().map(|p| p.1).sum::<f64>() / n))
                };
                let k = 4 * *leg;
                frame[k..k + 4].copy_from_slice(&[round(fx[i] / weight, 3), round(fy[i] / weight, 3), at[0], at[1]]);
            }
            frame
        })
        .collect()
}

/// Pushes held in the recording (`push.x`, `push.y`: the body's inputs, when a system records
/// them): each stretch of non-zero force, at its first sample's force.
fn recorded_pushes(recorder: &Recorder, times: &[f64]) -> Vec<Push> {
    let (Some(x), Some(y)) = (recorder.series("push.x"), recorder.series("push.y")) else {
        return Vec::new();
    };
    let mut pushes: Vec<Push> = Vec::new();
    let mut open = false;
    for (i, &t) in times.iter().enumerate() {
        let on = x[i] != 0.0 || y[i] != 0.0;
        match (on, open, pushes.last_mut()) {
            (true, false, _) => pushes.push(Push { from_s: round(t, 4), to_s: round(t, 4), force_n: [round(x[i], 1), round(y[i], 1)] }),
            (true, true, Some(last)) => last.to_s = round(t, 4),
            _ => {}
        }
        open = on;
    }
    pushes
}

/// The summary panel's rows: the run's outcome from `summary` (a `summary.json`'s shape:
/// `stop`, `metrics`, `fitness`, ...; what it lacks, from the recording), the gait from
/// `gait` (the same analysis `summary.json` holds, recomputed from the same recording).
fn summary_rows(summary: Option<&Value>, gait: &crate::gait::GaitSummary, recorder: &Recorder) -> Vec<[String; 2]> {
    let s = summary.unwrap_or(&Value::Null);
    let number = |pointer: &str| s.pointer(pointer).and_then(Value::as_f64);
    let duration = number("/time_s").or_else(|| number("/metrics/time")).or_else(|| recorder.times().last().copied());
    let distance = number("/metrics/distance").or_else(|| {
        let x = recorder.series("pelvis.x")?;
        Some(x.last()? - x.first()?)
    });
    let fixed = |v: Option<f64>, digits: usize, unit: &str| v.filter(|x| x.is_finite()).map(|x| format!("{x:.digits$}{unit}"));
    let stop = match s.get("stop") {
        Some(stop) => serde_json::from_value::<crate::walking::scoring::StopReason>(stop.clone())
            .map(|r| r.to_string())
            .unwrap_or_else(|_| stop.to_string()),
        None => "not recorded (read from the CSV alone)".to_owned(),
    };
    let cycle = gait.cycle.as_ref();
    let per_joint = |j: &crate::gait::PerJoint, digits: usize| format!("{:.digits$} / {:.digits$} / {:.digits$}", j.hip, j.knee, j.ankle);
    let peak_torques = gait.joint_effort.iter().map(|j| format!("{} {:.0}", j.joint, j.peak_abs_torque_nm)).collect::<Vec<_>>().join(", ");
    let grf = |f: &crate::gait::FootForce| {
        (!f.stances.is_empty()).then(|| format!("{:.2} / {:.2} / {:.2}", f.first_peak_bw, f.valley_bw, f.second_peak_bw))
    };
    let rows: Vec<(&str, Option<String>)> = vec![
        ("stop", Some(stop)),
        ("time simulated", fixed(duration, 2, " s")),
        ("distance", fixed(distance, 2, " m")),
        ("mean speed", fixed(number("/mean_speed_mps").or_else(|| Some(distance? / duration?)), 3, " m/s")),
        ("speed after start-up", fixed(Some(gait.speed_after_startup_mps), 3, " m/s")),
        ("stride (steady cycle)", cycle.map(|c| format!("{:.3} m in {:.3} s", c.stride_length_m, c.duration_s))),
        ("cadence", gait.spatiotemporal.as_ref().map(|t| format!("{:.1} steps/min", t.cadence_steps_per_min))),
        ("stance / double support", cycle.map(|c| format!("{:.0} % / {:.0} %", 100.0 * c.stance_fraction, 100.0 * c.double_support_fraction))),
        ("Winter r hip / knee / ankle", cycle.map(|c| per_joint(&c.correlation, 3))),
        ("Winter RMS (°) hip / knee / ankle", cycle.map(|c| per_joint(&c.rms_difference_deg, 1))),
        ("active torque", fixed(number("/metrics/torque_active"), 0, " N·m·s")),
        ("positive work", fixed(number("/metrics/positive_work"), 0, " J")),
        ("peak |τ| (N·m)", Some(peak_torques).filter(|t| !t.is_empty())),
        ("GRF left peak / valley / peak (BW)", grf(&gait.ground_force.left)),
        ("GRF right peak / valley / peak (BW)", grf(&gait.ground_force.right)),
        ("fitness", fixed(number("/fitness"), 4, "")),
    ];
    rows.into_iter().map(|(what, value)| [what.to_owned(), value.unwrap_or_else(|| "—".to_owned())]).collect()
}

/// What one page shows: a title and one or two runs.
#[derive(Debug, Clone, Serialize)]
pub struct Page {
    pub title: String,
    pub runs: Vec<Run>,
}

/// The viewer page of one run with its gait analysis: Winter's cycle aligned as in
/// [`NormativeOverlay::aligned`], written to `path`. The common case of `scenario`,
/// `simulate --html` and the optimiser's `best/`.
pub fn write_run(path: &std::path::Path, title: &str, recorder: &Recorder, gait: &crate::gait::GaitSummary, overlay: &NormativeOverlay, summary: Option<&Value>) -> Result<(), Error> {
    let run = Run::new(title, recorder, gait, overlay, summary)?;
    html::write(path, &Page { title: title.to_owned(), runs: vec![run] })
}

/// The CPG's period (s) as recorded (`cpg.frequency_now`, its mean), else the controller's
/// default 1 s: the fallback alignment of Winter's cycle for a walk without a steady cycle.
fn recorded_period(recorder: &Recorder) -> f64 {
    let frequencies: Vec<f64> = recorder.series("cpg.frequency_now").unwrap_or_default().into_iter().filter(|f| f.is_finite() && *f > 0.0).collect();
    if frequencies.is_empty() {
        1.0
    } else {
        frequencies.len() as f64 / frequencies.iter().sum::<f64>()
    }
}

/// A walk's outcome in the shape of a `summary.json` (`stop`, `completed`, `fitness`,
/// `time_s`, `mean_speed_mps`, `metrics`), for a page of a run that wrote no summary.
pub fn outcome_summary(outcome: &crate::walking::WalkingOutcome) -> Result<Value, Error> {
    #[derive(Serialize)]
    struct Outcome<'a> {
        stop: &'a crate::walking::scoring::StopReason,
        completed: bool,
        fitness: f64,
        time_s: f64,
        mean_speed_mps: f64,
        metrics: &'a crate::walking::scoring::RunMetrics,
    }
    let m = &outcome.metrics;
    serde_json::to_value(Outcome {
        stop: &outcome.stop,
        completed: outcome.stop == crate::walking::scoring::StopReason::Completed,
        fitness: outcome.fitness,
        time_s: m.time,
        mean_speed_mps: m.mean_speed(),
        metrics: m,
    })
    .map_err(|e| Error::Usage(format!("viewer summary: {e}")))
}

/// The page of a recording without its gait analysis at hand ([`Run::analysed`] against
/// Winter's built-in cycle), written to `path`.
pub fn write_recording(path: &std::path::Path, title: &str, recorder: &Recorder, summary: Option<&Value>) -> Result<(), Error> {
    let run = Run::analysed(title, recorder, &crate::plots::NormativeCycle::winter2009()?, summary)?;
    html::write(path, &Page { title: title.to_owned(), runs: vec![run] })
}

#[cfg(test)]
mod tests {
    use super::*;
    use crate::master::simulate::simulate_with;
    use crate::system::{resolve, SystemDescription};
    use crate::walking::monolithic;

    /// An in-process walk of the default system (no FMUs needed).
    fn walk(stop_time: f64) -> crate::master::simulate::Simulation {
        let mut description = SystemDescription::default_walking(std::path::Path::new("unused"));
        description.stop_time = stop_time;
        let system = resolve(&description, monolithic::walking_interfaces()).expect("resolve");
        simulate_with(&system, monolithic::walking_slaves()).expect("run")
    }

    #[test]
    fn a_page_holds_the_run_decimated_with_its_summary() {
        let simulation = walk(2.0);
        let recorder = &simulation.recorder;
        let summary = outcome_summary(simulation.walking.as_ref().expect("a walk")).expect("summary");
        let dir = tempfile::tempdir().expect("tempdir");
        let path = dir.path().join("walk_viewer.html");
        write_recording(&path, "walk </script> & co", recorder, Some(&summary)).expect("page");
        let html = std::fs::read_to_string(&path).expect("read");
        // The label cannot end the data's <script> element, and the title is escaped.
        assert!(html.contains("<title>walk &lt;/script&gt; &amp; co</title>"), "title");
        let opening = "<script type=\"application/json\" id=\"data\">";
        let start = html.find(opening).expect("data") + opening.len();
        let end = start + html[start..].find("</script>").expect("end of data");
        let page: Value = serde_json::from_str(&html[start..end]).expect("the data is JSON");
        let run = &page["runs"][0];
        assert_eq!(run["label"], "walk </script> & co");
        // 2 s at 100 frames a second, from a 1 ms recording.
        let frames = run["t"].as_array().expect("t").len();
        assert_eq!(frames, 201);
        assert_eq!(run["pose"].as_array().expect("pose").len(), frames);
        assert_eq!(run["grf"].as_array().expect("grf").len(), frames);
        for series in ["hip_l.angle", "knee_r.theta_ref", "ankle_l.stiffness", "hip_r.damping", "grf_l.bw", "winter.knee"] {
            assert_eq!(run["series"][series].as_array().map(Vec::len), Some(frames), "{series}");
        }
        assert_eq!(run["summary"][0], serde_json::json!(["stop", simulation.walking.as_ref().expect("walk").stop.to_string()]));
        // No push in the recording, a flat floor.
        assert_eq!(run["pushes"], serde_json::json!([]));
        assert!(run["floor"].as_array().expect("floor").iter().all(|p| p[1] == 0.0));
        // The standing start: both feet carry the body, about one body weight between them.
        let g = &run["grf"][0];
        let total = g[1].as_f64().expect("left") + g[5].as_f64().expect("right");
        assert!((0.5..1.5).contains(&total), "{g}");
    }

    #[test]
    fn pushes_come_from_the_recorded_push_inputs() {
        let columns = vec!["push.x".to_owned(), "push.y".to_owned()];
        let rows = [(0.0, 0.0), (0.0, 0.0), (500.0, 0.0), (500.0, 0.0), (0.0, 0.0)]
            .iter()
            .enumerate()
            .flat_map(|(i, &(x, y))| [i as f64 * 0.1, x, y])
            .collect();
        let recorder = Recorder::from_rows(columns, rows);
        let pushes = recorded_pushes(&recorder, &recorder.times());
        assert_eq!(pushes, [Push { from_s: 0.2, to_s: 0.3, force_n: [500.0, 0.0] }]);
    }

    #[test]
    fn a_recording_without_the_walk_is_refused_by_name() {
        let recorder = Recorder::from_rows(vec!["x".into()], vec![0.0, 1.0]);
        let error = write_recording(std::path::Path::new("out.html"), "oscillator", &recorder, None).expect_err("refused");
        assert!(error.to_string().contains("no column pelvis.x, pelvis.y"), "{error}");
    }
}
