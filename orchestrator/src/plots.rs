//! PNG plots (plotters) of recorded runs (the interactive page is [`crate::viewer`]'s): joint
//! angles (report Figs 3-5), joint angles against Winter's normative gait, θref/k/b per joint
//! (Figs 9-10), stick-figure snapshots (Fig 8), fitness curves (Fig 7) and the filtered
//! vertical ground force over the steady strides (`walk_grf.png`).

use std::path::{Path, PathBuf};

use plotters::coord::Shift;
use plotters::prelude::*;

use crate::error::Error;
use crate::master::record::Recorder;
use crate::walking::scoring::JOINTS;

const LEFT_COLOR: RGBColor = RGBColor(31, 119, 180);
const RIGHT_COLOR: RGBColor = RGBColor(214, 39, 40);
const REFERENCE_COLOR: RGBColor = RGBColor(90, 90, 90);

fn plot_error(path: &Path) -> impl Fn(String) -> Error + '_ {
    move |message| Error::Plot {
        path: path.to_owned(),
        message,
    }
}

/// One line of a panel.
pub struct Line<'a> {
    pub label: String,
    pub x: &'a [f64],
    pub y: Vec<f64>,
    pub color: RGBColor,
    pub dashed: bool,
}

/// One panel of a figure.
pub struct Panel<'a> {
    pub title: String,
    pub x_label: String,
    pub y_label: String,
    pub lines: Vec<Line<'a>>,
}

fn range_of<'a>(values: impl Iterator<Item = &'a f64>) -> (f64, f64) {
    let (mut lo, mut hi) = (f64::INFINITY, f64::NEG_INFINITY);
    for &v in values {
        if v.is_finite() {
            lo = lo.min(v);
            hi = hi.max(v);
        }
    }
    if !lo.is_finite() {
        return (0.0, 1.0);
    }
    if hi - lo < 1e-9 {
        return (lo - 0.5, hi + 0.5);
    }
    let pad = 0.05 * (hi - lo);
    (lo - pad, hi + pad)
}

/// The series' legend, in the upper right corner of every figure.
fn draw_legend<'a, 'b: 'a>(chart: &mut ChartContext<'a, BitMapBackend<'b>, Cartesian2d<plotters::coord::types::RangedCoordf64, plotters::coord::types::RangedCoordf64>>) -> Result<(), String> {
    chart
        .configure_series_labels()
        .background_style(WHITE.mix(0.85))
        .border_style(BLACK)
        .position(SeriesLabelPosition::UpperRight)
        .draw()
        .map_err(|e| e.to_string())
}

fn draw_panel(area: &DrawingArea<BitMapBackend<'_>, Shift>, panel: &Panel<'_>) -> Result<(), String> {
    let (x0, x1) = range_of(panel.lines.iter().flat_map(|l| l.x.iter()));
    let (y0, y1) = range_of(panel.lines.iter().flat_map(|l| l.y.iter()));
    let mut chart = ChartBuilder::on(area)
        .caption(&panel.title, ("sans-serif", 18))
        .margin(8)
        .x_label_area_size(32)
        .y_label_area_size(56)
        .build_cartesian_2d(x0..x1, y0..y1)
        .map_err(|e| e.to_string())?;
    chart
        .configure_mesh()
        .x_desc(&panel.x_label)
        .y_desc(&panel.y_label)
        .light_line_style(WHITE)
        .draw()
        .map_err(|e| e.to_string())?;
    for line in &panel.lines {
        let points: Vec<(f64, f64)> = line
            .x
            .iter()
            .zip(&line.y)
            .filter(|(x, y)| x.is_finite() && y.is_finite())
            .map(|(&x, &y)| (x, y))
            .collect();
        let color = line.color;
        let style = ShapeStyle::from(&color).stroke_width(2);
        let series = if line.dashed {
            // Draw every other short segment: a dashed reference curve.
            let dashes: Vec<Vec<(f64, f64)>> = points.chunks(4).step_by(2).map(<[(f64, f64)]>::to_vec).collect();
            chart
                .draw_series(dashes.into_iter().map(move |d| PathElement::new(d, style)))
                .map_err(|e| e.to_string())?
        } else {
            chart
                .draw_series(std::iter::once(PathElement::new(points, style)))
                .map_err(|e| e.to_string())?
        };
        series
            .label(line.label.clone())
            .legend(move |(x, y)| PathElement::new(vec![(x, y), (x + 18, y)], ShapeStyle::from(&color).stroke_width(2)));
    }
    draw_legend(&mut chart)?;
    Ok(())
}

/// Draws `panels` in a grid of `rows` × `columns` into a PNG.
pub fn draw_figure(path: &Path, title: &str, rows: usize, columns: usize, panels: &[Panel<'_>]) -> Result<(), Error> {
    let to_error = plot_error(path);
    let size = (520 * columns as u32, 300 * rows as u32 + 40);
    let root = BitMapBackend::new(path, size).into_drawing_area();
    root.fill(&WHITE).map_err(|e| to_error(e.to_string()))?;
    let root = root
        .titled(title, ("sans-serif", 24))
        .map_err(|e| to_error(e.to_string()))?;
    let areas = root.split_evenly((rows, columns));
    for (area, panel) in areas.iter().zip(panels) {
        draw_panel(area, panel).map_err(&to_error)?;
    }
    root.present().map_err(|e| to_error(e.to_string()))?;
    Ok(())
}

fn series(recorder: &Recorder, column: &str) -> Result<Vec<f64>, Error> {
    recorder
        .series(column)
        .ok_or_else(|| Error::Usage(format!("the recording has no column {column:?} (needed for the plots)")))
}

/// Joint angles of both legs over time, one panel per joint type (report Figs 3-5).
pub fn joint_angles(path: &Path, title: &str, recorder: &Recorder, normative: Option<&NormativeOverlay>) -> Result<(), Error> {
    let time = recorder.times();
    let mut panels = Vec::new();
    for (j, joint) in ["hip", "knee", "ankle"].iter().enumerate() {
        let mut lines = vec![
            Line {
                label: "left".into(),
                x: &time,
                y: series(recorder, &format!("{joint}_l.angle"))?,
                color: LEFT_COLOR,
                dashed: false,
            },
            Line {
                label: "right".into(),
                x: &time,
                y: series(recorder, &format!("{joint}_r.angle"))?,
                color: RIGHT_COLOR,
                dashed: false,
            },
        ];
        if let Some(overlay) = normative {
            lines.push(Line {
                label: "Winter (right)".into(),
                x: &time,
                y: overlay.curve(j, &time),
                color: REFERENCE_COLOR,
                dashed: true,
            });
        }
        panels.push(Panel {
            title: format!("{joint} angle"),
            x_label: "time (s)".into(),
            y_label: "angle (rad)".into(),
            lines,
        });
    }
    draw_figure(path, title, 3, 1, &panels)
}

/// θref, stiffness and damping of each joint over time, both legs (report Figs 9-10).
pub fn impedance(path: &Path, title: &str, recorder: &Recorder, time_window: Option<(f64, f64)>) -> Result<(), Error> {
    let all_times = recorder.times();
    let keep: Vec<usize> = (0..all_times.len())
        .filter(|&i| time_window.is_none_or(|(a, b)| all_times[i] >= a && all_times[i] <= b))
        .collect();
    let time: Vec<f64> = keep.iter().map(|&i| all_times[i]).collect();
    let pick = |values: Vec<f64>| keep.iter().map(|&i| values[i]).collect::<Vec<f64>>();
    let mut panels = Vec::new();
    for joint in ["hip", "knee", "ankle"] {
        for (quantity, label) in [
            ("theta_ref", "θref (rad)"),
            ("stiffness", "k (N·m/rad)"),
            ("damping", "b (N·m·s/rad)"),
        ] {
            let mut lines = Vec::new();
            for (side, color) in [("l", LEFT_COLOR), ("r", RIGHT_COLOR)] {
                lines.push(Line {
                    label: if side == "l" { "left".into() } else { "right".into() },
                    x: &time,
                    y: pick(series(recorder, &format!("{joint}_{side}.{quantity}"))?),
                    color,
                    dashed: false,
                });
            }
            if quantity == "theta_ref" {
                lines.push(Line {
                    label: "right angle".into(),
                    x: &time,
                    y: pick(series(recorder, &format!("{joint}_r.angle"))?),
                    color: REFERENCE_COLOR,
                    dashed: true,
                });
            }
            panels.push(Panel {
                title: format!("{joint} {quantity}"),
                x_label: "time (s)".into(),
                y_label: label.into(),
                lines,
            });
        }
    }
    draw_figure(path, title, 3, 3, &panels)
}

/// One panel of [`fitness_curves`]: a quantity's maximum and mean over each iteration's
/// evaluations and, optionally, the best found so far.
pub struct IterationCurves {
    pub name: String,
    pub max: Vec<f64>,
    pub mean: Vec<f64>,
    pub best_so_far: Option<Vec<f64>>,
}

/// The optimisation history, one panel per quantity (the report's Fig. 7).
pub fn fitness_curves(path: &Path, iterations: &[f64], curves: &[IterationCurves]) -> Result<(), Error> {
    let panels: Vec<Panel<'_>> = curves
        .iter()
        .map(|c| {
            // The best so far first, so that the iteration's max is drawn over it where equal.
            let mut lines: Vec<Line<'_>> = c
                .best_so_far
                .iter()
                .map(|best| Line { label: "best so far".into(), x: iterations, y: best.clone(), color: REFERENCE_COLOR, dashed: false })
                .collect();
            lines.push(Line { label: "max of the iteration".into(), x: iterations, y: c.max.clone(), color: RIGHT_COLOR, dashed: false });
            lines.push(Line { label: "mean of the iteration".into(), x: iterations, y: c.mean.clone(), color: LEFT_COLOR, dashed: false });
            Panel { title: c.name.clone(), x_label: "iteration".into(), y_label: c.name.clone(), lines }
        })
        .collect();
    let columns = panels.len().clamp(1, 2);
    let rows = panels.len().div_ceil(columns).max(1);
    draw_figure(path, "fitness over iterations", rows, columns, &panels)
}

/// The filtered vertical ground force of each foot (body weights) over its steady strides,
/// overlaid from its contact (0 %) to its next contact (100 %), one panel per foot, with each
/// stance's first peak (loading response, ▲), mid-stance valley (×) and second peak (push-off,
/// ●) marked, and the 1.0 and 1.5 body-weight lines the targets are read against.
pub fn ground_force(path: &Path, title: &str, forces: &crate::gait::FilteredForces, grf: &crate::gait::GroundForce) -> Result<(), Error> {
    let to_error = plot_error(path);
    let root = BitMapBackend::new(path, (900, 760)).into_drawing_area();
    root.fill(&WHITE).map_err(|e| to_error(e.to_string()))?;
    let root = root.titled(title, ("sans-serif", 22)).map_err(|e| to_error(e.to_string()))?;
    let areas = root.split_evenly((2, 1));
    let (_, limit) = crate::gait::GRF_PEAK_RANGE_BW;
    for (foot, (area, (name, summary, color))) in areas
        .iter()
        .zip([("left", &grf.left, LEFT_COLOR), ("right", &grf.right, RIGHT_COLOR)])
        .enumerate()
    {
        let force = &forces.feet_bw[foot];
        // Each stride as (% of the stride, force) from its contact to the next.
        let strides: Vec<Vec<(f64, f64)>> = summary
            .stances
            .iter()
            .filter_map(|s| {
                let next = s.next_start_s?;
                let points: Vec<(f64, f64)> = forces
                    .time
                    .iter()
                    .zip(force)
                    .filter(|(t, f)| **t >= s.start_s && **t <= next && f.is_finite())
                    .map(|(t, f)| (100.0 * (t - s.start_s) / (next - s.start_s), *f))
                    .collect();
                Some(points)
            })
            .collect();
        let top = strides.iter().flatten().map(|p| p.1).fold(limit, f64::max) + 0.15;
        let bottom = strides.iter().flatten().map(|p| p.1).fold(0.0, f64::min) - 0.05;
        let caption = format!(
            "{name} foot: {} strides; peaks {:.2} / {:.2} BW, valley {:.2} BW, max {:.2} BW{}",
            strides.len(),
            summary.first_peak_bw,
            summary.second_peak_bw,
            summary.valley_bw,
            summary.max_filtered_bw,
            if summary.meets_targets { "" } else { " (targets not met)" }
        );
        let mut chart = ChartBuilder::on(area)
            .caption(caption, ("sans-serif", 17))
            .margin(10)
            .x_label_area_size(34)
            .y_label_area_size(56)
            .build_cartesian_2d(0.0..100.0, bottom..top)
            .map_err(|e| to_error(e.to_string()))?;
        chart
            .configure_mesh()
            .x_desc("% of the foot's stride (0 = its contact)")
            .y_desc("vertical force (body weights)")
            .light_line_style(WHITE)
            .draw()
            .map_err(|e| to_error(e.to_string()))?;
        let dashed = |y: f64, color: RGBColor| {
            (0..50).map(move |k| PathElement::new(vec![(2.0 * k as f64, y), (2.0 * k as f64 + 1.2, y)], ShapeStyle::from(&color).stroke_width(2)))
        };
        chart
            .draw_series(dashed(limit, BLACK))
            .map_err(|e| to_error(e.to_string()))?
            .label(format!("{limit} BW limit"))
            .legend(|(x, y)| PathElement::new(vec![(x, y), (x + 18, y)], ShapeStyle::from(&BLACK).stroke_width(2)));
        chart
            .draw_series(dashed(1.0, REFERENCE_COLOR))
            .map_err(|e| to_error(e.to_string()))?
            .label("1.0 BW")
            .legend(|(x, y)| PathElement::new(vec![(x, y), (x + 18, y)], ShapeStyle::from(&REFERENCE_COLOR).stroke_width(2)));
        for (k, stride) in strides.into_iter().enumerate() {
            let series = chart
                .draw_series(std::iter::once(PathElement::new(stride, ShapeStyle::from(&color.mix(0.6)).stroke_width(2))))
                .map_err(|e| to_error(e.to_string()))?;
            if k == 0 {
                series
                    .label(format!("{name} foot, filtered ({} Hz)", forces.filter.cutoff_hz))
                    .legend(move |(x, y)| PathElement::new(vec![(x, y), (x + 18, y)], ShapeStyle::from(&color).stroke_width(2)));
            }
        }
        // The markers at each stance's extremes, placed on the stride's own % axis.
        let at = |s: &crate::gait::StanceForce, p: &crate::gait::ForcePoint| {
            s.next_start_s.map(|next| (100.0 * (p.time_s - s.start_s) / (next - s.start_s), p.force_bw))
        };
        let firsts: Vec<(f64, f64)> = summary.stances.iter().filter_map(|s| at(s, &s.first_peak)).collect();
        let valleys: Vec<(f64, f64)> = summary.stances.iter().filter_map(|s| at(s, &s.valley)).collect();
        let seconds: Vec<(f64, f64)> = summary.stances.iter().filter_map(|s| at(s, &s.second_peak)).collect();
        chart
            .draw_series(firsts.into_iter().map(|p| TriangleMarker::new(p, 7, BLACK.filled())))
            .map_err(|e| to_error(e.to_string()))?
            .label("first peak (loading)")
            .legend(|(x, y)| TriangleMarker::new((x + 9, y), 6, BLACK.filled()));
        chart
            .draw_series(valleys.into_iter().map(|p| Cross::new(p, 6, ShapeStyle::from(&BLACK).stroke_width(2))))
            .map_err(|e| to_error(e.to_string()))?
            .label("mid-stance valley")
            .legend(|(x, y)| Cross::new((x + 9, y), 5, ShapeStyle::from(&BLACK).stroke_width(2)));
        chart
            .draw_series(seconds.into_iter().map(|p| Circle::new(p, 5, BLACK.filled())))
            .map_err(|e| to_error(e.to_string()))?
            .label("second peak (push-off)")
            .legend(|(x, y)| Circle::new((x + 9, y), 4, BLACK.filled()));
        draw_legend(&mut chart).map_err(&to_error)?;
    }
    root.present().map_err(|e| to_error(e.to_string()))?;
    Ok(())
}

/// Winter's normative gait cycle (right leg, one stride from heel strike), in this model's
/// conventions: hip flexion +, knee negative in flexion, ankle dorsiflexion + (rad).
#[derive(Debug, Clone, PartialEq)]
pub struct NormativeCycle {
    /// Gait cycle fraction in [0, 1] of each sample.
    cycle: Vec<f64>,
    /// Hip, knee, ankle angles (rad) at each sample.
    angles: [Vec<f64>; 3],
}

impl NormativeCycle {
    /// Winter's cycle as built into the controller crate
    /// ([`fmu_controller::normative::WINTER2009_GAIT_CYCLE_CSV`], a copy of the project's
    /// `shared/data/winter2009_gait_cycle.csv`), so that plots and gait analysis have it in
    /// any checkout.
    pub fn winter2009() -> Result<Self, Error> {
        Self::parse(fmu_controller::normative::WINTER2009_GAIT_CYCLE_CSV, "the built-in winter2009_gait_cycle.csv")
    }

    /// `<data_dir>/winter2009_gait_cycle.csv` when a directory is given (an error if it cannot
    /// be read: the user asked for it), else the built-in [`NormativeCycle::winter2009`].
    pub fn from_dir_or_builtin(data_dir: Option<&Path>) -> Result<Self, Error> {
        match data_dir {
            Some(dir) => Self::load(dir),
            None => Self::winter2009(),
        }
    }

    /// Reads `<data_dir>/winter2009_gait_cycle.csv`.
    pub fn load(data_dir: &Path) -> Result<Self, Error> {
        let path = data_dir.join("winter2009_gait_cycle.csv");
        let text = std::fs::read_to_string(&path).map_err(|e| Error::io(format!("reading {}", path.display()), e))?;
        Self::parse(&text, &path.display().to_string())
    }

    /// Parses `gait_cycle_pct,hip_flex_deg,knee_flex_deg,ankle_dorsi_deg` rows with the
    /// controller's parser (one reading of the file's conventions: knee flexion negated into
    /// our knee angle, degrees to radians, non-finite values refused). `source` names the text
    /// in errors.
    pub fn parse(text: &str, source: &str) -> Result<Self, Error> {
        let gait = fmu_controller::normative::NormativeGait::parse_csv(text)
            .map_err(|e| Error::Usage(format!("{source}: {e}")))?;
        if gait.cycle_percent.len() < 2 {
            return Err(Error::Usage(format!("{source}: fewer than two rows")));
        }
        let cycle = gait.cycle_percent.iter().map(|percent| percent / 100.0).collect();
        Ok(NormativeCycle { cycle, angles: gait.angles })
    }

    /// Cycle fraction (0 = heel strike, 1 = next heel strike) of each sample.
    pub fn cycle_fractions(&self) -> &[f64] {
        &self.cycle
    }

    /// Angles (rad) of joint type `joint` (0 hip, 1 knee, 2 ankle) at the samples.
    pub fn angles(&self, joint: usize) -> &[f64] {
        &self.angles[joint]
    }
}

/// Winter's normative right-leg gait cycle, repeated at the simulated gait period and
/// aligned on the simulated right heel strike.
pub struct NormativeOverlay {
    pub cycle: NormativeCycle,
    /// Gait period of the simulation (s).
    pub period: f64,
    /// Time of a right heel strike (s): cycle fraction 0.
    pub heel_strike: f64,
}

impl NormativeOverlay {
    /// Winter's cycle aligned on the steady cycle's right heel strike, at its stride time; a
    /// walk without a steady cycle, on its first right heel strike after 1 s (else t = 0) at
    /// `fallback_period` (the CPG's period).
    pub fn aligned(cycle: NormativeCycle, gait: &crate::gait::GaitSummary, recorder: &Recorder, fallback_period: f64) -> Self {
        let (period, heel_strike) = match gait.cycle.as_ref() {
            Some(c) => (c.duration_s, c.start_s),
            None => (fallback_period, first_heel_strike(recorder, 1.0, 50.0).unwrap_or(0.0)),
        };
        NormativeOverlay { cycle, period, heel_strike }
    }

    /// The normative angle of joint type `joint` (0 hip, 1 knee, 2 ankle) at `times`.
    pub fn curve(&self, joint: usize, times: &[f64]) -> Vec<f64> {
        times
            .iter()
            .map(|&t| {
                let fraction = ((t - self.heel_strike) / self.period).rem_euclid(1.0);
                crate::gait::interpolate(&self.cycle.cycle, &self.cycle.angles[joint], fraction)
            })
            .collect()
    }
}

/// The first time after `after` (s) when the right foot's vertical ground force rises
/// through `threshold` (N): a right heel strike.
pub fn first_heel_strike(recorder: &Recorder, after: f64, threshold: f64) -> Option<f64> {
    let time = recorder.times();
    let force = recorder.series("grf_r.y")?;
    (1..time.len()).find(|&i| time[i] > after && force[i - 1] < threshold && force[i] >= threshold).map(|i| time[i])
}

/// Segment end points of one stick figure (m): trunk top, hip, and per leg knee, ankle,
/// heel, toe.
#[derive(Debug, Clone, Copy)]
pub struct Pose {
    pub time: f64,
    pub head: (f64, f64),
    pub hip: (f64, f64),
    /// Per leg (left, right): knee, ankle, heel, toe.
    pub legs: [[(f64, f64); 4]; 2],
}

/// Poses at every `interval` seconds, by forward kinematics of `fmu-body`'s core (default
/// segment lengths) from the recorded pelvis position, back angle and joint angles.
pub fn poses(recorder: &Recorder, interval: f64) -> Result<Vec<Pose>, Error> {
    poses_at(recorder, &sample_indices(&recorder.times(), interval))
}

/// The rows of `times` at every `interval` seconds from the first (the first row at or after
/// each multiple, within rounding).
pub fn sample_indices(times: &[f64], interval: f64) -> Vec<usize> {
    let mut indices = Vec::new();
    let mut next = times.first().copied().unwrap_or(0.0);
    for (i, &t) in times.iter().enumerate() {
        if t + 1e-9 >= next {
            indices.push(i);
            next += interval;
        }
    }
    indices
}

/// The poses of rows `rows` (see [`poses`]), up to the first row with a non-finite
/// coordinate: a diverged run's figure ends there.
pub fn poses_at(recorder: &Recorder, rows: &[usize]) -> Result<Vec<Pose>, Error> {
    let time = recorder.times();
    let mut columns = vec![series(recorder, "pelvis.x")?, series(recorder, "pelvis.y")?, series(recorder, "back.angle")?];
    for joint in JOINTS {
        columns.push(series(recorder, &format!("{joint}.angle"))?);
    }
    let model = fmu_body::BodyModel::new(fmu_body::BodyParams::default())
        .map_err(|e| Error::Usage(format!("default body parameters refused: {e}")))?;
    let trunk_length = 2.0 * model.params.segments.trunk.com_y;
    let mut poses = Vec::new();
    for &i in rows {
        let t = time[i];
        let q: [f64; fmu_body::NQ] = std::array::from_fn(|k| columns[k][i]);
        if q.iter().any(|v| !v.is_finite()) {
            break;
        }
        let kin = fmu_body::dynamics::kinematics(&model, &q.into(), &[0.0; fmu_body::NQ].into());
        let hip = (kin.pelvis.x, kin.pelvis.y);
        let back = q[fmu_body::dof::BACK];
        let head = (hip.0 - trunk_length * back.sin(), hip.1 + trunk_length * back.cos());
        let legs = std::array::from_fn(|leg| {
            // `LegKinematics::knee` is the hip → knee vector, not a position.
            let knee = kin.pelvis + kin.legs[leg].knee;
            let ankle = kin.ankle(leg);
            let heel = kin.contact_position(leg, 0);
            let toe = kin.contact_position(leg, 1);
            [(knee.x, knee.y), (ankle.x, ankle.y), (heel.x, heel.y), (toe.x, toe.y)]
        });
        poses.push(Pose { time: t, head, hip, legs });
    }
    Ok(poses)
}

fn pose_segments(pose: &Pose) -> Vec<(usize, Vec<(f64, f64)>)> {
    let mut segments = vec![(2, vec![pose.hip, pose.head])];
    for (leg, points) in pose.legs.iter().enumerate() {
        let [knee, ankle, heel, toe] = *points;
        segments.push((leg, vec![pose.hip, knee, ankle, heel, toe, ankle]));
    }
    segments
}

/// `poses` with pose `i` moved forward by `i · spread` (m): snapshots that would overlap
/// at walking speed drawn side by side, each over its own stretch of ground.
pub fn spread_poses(poses: &[Pose], spread: f64) -> Vec<Pose> {
    poses
        .iter()
        .enumerate()
        .map(|(i, pose)| {
            let dx = i as f64 * spread;
            let shift = |p: (f64, f64)| (p.0 + dx, p.1);
            Pose {
                time: pose.time,
                head: shift(pose.head),
                hip: shift(pose.hip),
                legs: pose.legs.map(|leg| leg.map(shift)),
            }
        })
        .collect()
}

/// Stick-figure snapshots (report Fig 8) side by side along the walking direction.
pub fn stick_figures(path: &Path, title: &str, poses: &[Pose], ground_height: f64) -> Result<(), Error> {
    stick_figures_over(path, title, poses, &[(f64::NEG_INFINITY, ground_height), (f64::INFINITY, ground_height)])
}

/// [`stick_figures`] over a floor that is not flat: `floor` is its profile, (x, y) points in
/// order of x (the ends may be infinite: they are cut at the plot's edges).
pub fn stick_figures_over(path: &Path, title: &str, poses: &[Pose], floor: &[(f64, f64)]) -> Result<(), Error> {
    let to_error = plot_error(path);
    let xs = poses.iter().flat_map(|p| p.legs.iter().flatten().map(|q| q.0).chain([p.head.0, p.hip.0]));
    let (x0, x1) = range_of(xs.collect::<Vec<_>>().iter());
    let floor: Vec<(f64, f64)> = floor.iter().map(|&(x, y)| (x.clamp(x0, x1), y)).collect();
    let ground_low = floor.iter().map(|p| p.1).fold(f64::INFINITY, f64::min);
    let ground_low = if ground_low.is_finite() { ground_low } else { 0.0 };
    let (y0, y1) = (ground_low - 0.1, poses.iter().map(|p| p.head.1).fold(ground_low + 1.0, f64::max) + 0.1);
    // Equal scales on both axes.
    let height_px = 420u32;
    let width_px = ((x1 - x0) / (y1 - y0) * f64::from(height_px)).clamp(400.0, 6000.0) as u32;
    let root = BitMapBackend::new(path, (width_px + 80, height_px + 80)).into_drawing_area();
    root.fill(&WHITE).map_err(|e| to_error(e.to_string()))?;
    let mut chart = ChartBuilder::on(&root)
        .caption(title, ("sans-serif", 20))
        .margin(10)
        .x_label_area_size(30)
        .y_label_area_size(40)
        .build_cartesian_2d(x0..x1, y0..y1)
        .map_err(|e| to_error(e.to_string()))?;
    chart
        .configure_mesh()
        .x_desc("x (m)")
        .y_desc("y (m)")
        .disable_mesh()
        .draw()
        .map_err(|e| to_error(e.to_string()))?;
    chart
        .draw_series(std::iter::once(PathElement::new(floor, BLACK)))
        .map_err(|e| to_error(e.to_string()))?;
    let colors = [LEFT_COLOR, RIGHT_COLOR, REFERENCE_COLOR];
    for pose in poses {
        for (which, points) in pose_segments(pose) {
            chart
                .draw_series(std::iter::once(PathElement::new(points, ShapeStyle::from(&colors[which]).stroke_width(2))))
                .map_err(|e| to_error(e.to_string()))?;
        }
    }
    root.present().map_err(|e| to_error(e.to_string()))?;
    Ok(())
}

/// `dir/name`, for the plot file names.
pub fn output_path(dir: &Path, name: &str) -> PathBuf {
    dir.join(name)
}

/// The torque-speed plane of each joint type (`walk_torque_speed.png`): every sample of both
/// legs in the envelopes' window (θ̇, τ signed: motoring in the first and third quadrants,
/// braking in the second and fourth) and each envelope's staircase mirrored into the four
/// quadrants: the curve a drive must enclose.
pub fn torque_speed(path: &Path, title: &str, recorder: &Recorder, envelopes: &[crate::gait::torque_speed::TorqueSpeed]) -> Result<(), Error> {
    let to_error = plot_error(path);
    let time = recorder.times();
    let root = BitMapBackend::new(path, (520 * envelopes.len().max(1) as u32, 460)).into_drawing_area();
    root.fill(&WHITE).map_err(|e| to_error(e.to_string()))?;
    let root = root.titled(title, ("sans-serif", 22)).map_err(|e| to_error(e.to_string()))?;
    for (area, envelope) in root.split_evenly((1, envelopes.len().max(1))).iter().zip(envelopes) {
        let joint = &envelope.joint;
        let mut legs = Vec::new();
        for (side, color) in [("l", LEFT_COLOR), ("r", RIGHT_COLOR)] {
            let tau = series(recorder, &format!("{joint}_{side}.torque"))?;
            let speed = series(recorder, &format!("{joint}_{side}.velocity"))?;
            let points: Vec<(f64, f64)> = (0..time.len().min(tau.len()).min(speed.len()))
                .filter(|&k| time[k] >= envelope.from_s && speed[k].is_finite() && tau[k].is_finite())
                .map(|k| (speed[k], tau[k]))
                .collect();
            legs.push((side, color, points));
        }
        let speed_max = 1.08 * envelope.peak_speed_rad_per_s.max(1e-3);
        let torque_max = 1.08 * envelope.peak_abs_torque_nm.max(1e-3);
        let mut chart = ChartBuilder::on(area)
            .caption(
                format!(
                    "{joint}: peak {:.0} N·m, RMS {:.0} N·m, {:.1} rad/s, {:.0} W",
                    envelope.peak_abs_torque_nm, envelope.rms_torque_nm, envelope.peak_speed_rad_per_s, envelope.peak_power_w
                ),
                ("sans-serif", 16),
            )
            .margin(8)
            .x_label_area_size(32)
            .y_label_area_size(56)
            .build_cartesian_2d(-speed_max..speed_max, -torque_max..torque_max)
            .map_err(|e| to_error(e.to_string()))?;
        chart
            .configure_mesh()
            .x_desc("joint speed dθ/dt (rad/s)")
            .y_desc("exoskeleton torque τ (N·m)")
            .light_line_style(WHITE)
            .draw()
            .map_err(|e| to_error(e.to_string()))?;
        for (side, color, points) in legs {
            chart
                .draw_series(points.into_iter().map(|p| Pixel::new(p, color.mix(0.5))))
                .map_err(|e| to_error(e.to_string()))?
                .label(if side == "l" { "left" } else { "right" })
                .legend(move |(x, y)| Circle::new((x + 9, y), 3, color.filled()));
        }
        let stairs = envelope.staircase();
        for (i, (sx, sy)) in [(1.0, 1.0), (-1.0, 1.0), (-1.0, -1.0), (1.0, -1.0)].into_iter().enumerate() {
            let quadrant: Vec<(f64, f64)> = stairs.iter().map(|&(w, t)| (sx * w, sy * t)).collect();
            let series = chart
                .draw_series(std::iter::once(PathElement::new(quadrant, BLACK.stroke_width(2))))
                .map_err(|e| to_error(e.to_string()))?;
            if i == 0 {
                series
                    .label("envelope")
                    .legend(|(x, y)| PathElement::new(vec![(x, y), (x + 18, y)], BLACK.stroke_width(2)));
            }
        }
        draw_legend(&mut chart).map_err(&to_error)?;
    }
    root.present().map_err(|e| to_error(e.to_string()))?;
    Ok(())
}

/// Several runs' envelopes per joint type, one staircase each (|θ̇|, |τ|): the comparison of
/// `orchestrator torque-speed`. `runs` are (label, envelopes in [`crate::gait::torque_speed::JOINT_TYPES`] order).
pub fn torque_speed_comparison(path: &Path, title: &str, runs: &[(String, Vec<crate::gait::torque_speed::TorqueSpeed>)]) -> Result<(), Error> {
    const PALETTE: [RGBColor; 8] = [
        RGBColor(31, 119, 180),
        RGBColor(214, 39, 40),
        RGBColor(44, 160, 44),
        RGBColor(255, 127, 14),
        RGBColor(148, 103, 189),
        RGBColor(140, 86, 75),
        RGBColor(227, 119, 194),
        RGBColor(23, 190, 207),
    ];
    let joints = crate::gait::torque_speed::JOINT_TYPES;
    // Owned coordinates first: the panels' lines borrow their x values.
    let stairs: Vec<Vec<Vec<(f64, f64)>>> = joints
        .iter()
        .map(|joint| {
            runs.iter()
                .map(|(_, envelopes)| envelopes.iter().find(|e| e.joint == *joint).map(|e| e.staircase()).unwrap_or_default())
                .collect()
        })
        .collect();
    let xs: Vec<Vec<Vec<f64>>> = stairs.iter().map(|per_run| per_run.iter().map(|s| s.iter().map(|p| p.0).collect()).collect()).collect();
    let panels: Vec<Panel<'_>> = joints
        .iter()
        .enumerate()
        .map(|(j, joint)| Panel {
            title: format!("{joint}: torque needed at each speed"),
            x_label: "|dθ/dt| (rad/s)".into(),
            y_label: "|τ| (N·m)".into(),
            lines: runs
                .iter()
                .enumerate()
                .map(|(r, (label, _))| Line {
                    label: label.clone(),
                    x: &xs[j][r],
                    y: stairs[j][r].iter().map(|p| p.1).collect(),
                    color: PALETTE[r % PALETTE.len()],
                    dashed: r >= PALETTE.len(),
                })
                .collect(),
        })
        .collect();
    draw_figure(path, title, 1, joints.len(), &panels)
}

/// A study's figures per condition (`study.png`): one panel per quantity, side by side, the
/// conditions down the y axis (labelled at the left of the first panel), every finished run of
/// a condition a point (its seeds) and their mean a bar. `panels` are (quantity, per condition
/// its runs' values).
pub fn study_summary(path: &Path, title: &str, conditions: &[String], panels: &[(String, Vec<Vec<f64>>)]) -> Result<(), Error> {
    let to_error = plot_error(path);
    let label_room = (7 * conditions.iter().map(|l| l.chars().count()).max().unwrap_or(4)).clamp(40, 500) as u32;
    let n = conditions.len().max(1);
    let height = 120 + 26 * n as u32;
    let width = label_room + 380 * panels.len().max(1) as u32;
    let root = BitMapBackend::new(path, (width, height + 40)).into_drawing_area();
    root.fill(&WHITE).map_err(|e| to_error(e.to_string()))?;
    let root = root.titled(title, ("sans-serif", 20)).map_err(|e| to_error(e.to_string()))?;
    let (first, rest) = root.split_horizontally(label_room + 380);
    let mut areas = vec![first];
    areas.extend(rest.split_evenly((1, panels.len().saturating_sub(1).max(1))));
    for (k, (area, (quantity, values))) in areas.iter().zip(panels).enumerate() {
        let (x0, x1) = range_of(values.iter().flatten());
        let mut chart = ChartBuilder::on(area)
            .margin(10)
            .x_label_area_size(40)
            .y_label_area_size(if k == 0 { label_room } else { 10 })
            .build_cartesian_2d(x0..x1, -0.5..n as f64 - 0.5)
            .map_err(|e| to_error(e.to_string()))?;
        chart
            .configure_mesh()
            .x_desc(quantity.as_str())
            .y_labels(n)
            .y_label_formatter(&|y| {
                let i = y.round();
                if k == 0 && (y - i).abs() < 1e-6 && i >= 0.0 {
                    // Top to bottom in the study's order.
                    conditions.get(n - 1 - i as usize).cloned().unwrap_or_default()
                } else {
                    String::new()
                }
            })
            .light_line_style(WHITE)
            .draw()
            .map_err(|e| to_error(e.to_string()))?;
        for (i, runs) in values.iter().enumerate() {
            let y = (n - 1 - i) as f64;
            let finite: Vec<f64> = runs.iter().copied().filter(|v| v.is_finite()).collect();
            chart
                .draw_series(finite.iter().map(|&v| Circle::new((v, y), 4, LEFT_COLOR.filled())))
                .map_err(|e| to_error(e.to_string()))?;
            if !finite.is_empty() {
                let mean = finite.iter().sum::<f64>() / finite.len() as f64;
                chart
                    .draw_series(std::iter::once(PathElement::new(vec![(mean, y - 0.3), (mean, y + 0.3)], RIGHT_COLOR.stroke_width(2))))
                    .map_err(|e| to_error(e.to_string()))?;
            }
        }
    }
    root.present().map_err(|e| to_error(e.to_string()))?;
    Ok(())
}
