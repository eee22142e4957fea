//! What a study leaves to read: `study.csv` (a row per run: its axis values, its state, its
//! best fitness and the gait's speed, effort and peak torques) and `study.png` (those per
//! condition, every seed a point).

use std::path::Path;

use super::{RunState, Study};
use crate::error::Error;

/// One run's row.
#[derive(Debug, Clone, PartialEq)]
pub struct Row {
    pub name: String,
    pub values: Vec<String>,
    /// `finished`, `unfinished`, `not started`, or `failed: <error>`.
    pub state: String,
    pub scores: Option<Scores>,
}

/// A finished run's figures, from its `best.json` (the fitness) and `best/summary.json`.
#[derive(Debug, Clone, Copy, PartialEq)]
pub struct Scores {
    pub fitness: f64,
    pub completed: bool,
    pub speed_after_startup_mps: f64,
    pub effort_nms: f64,
    pub total_mass_kg: f64,
    /// Hip, knee, ankle (both legs, after start-up).
    pub peak_torque_nm: [f64; 3],
}

/// The figures of the run directory `dir`, if it finished.
pub fn scores(dir: &Path) -> Result<Option<Scores>, Error> {
    let path = dir.join("best/summary.json");
    if !path.is_file() {
        return Ok(None);
    }
    let text = std::fs::read_to_string(&path).map_err(|e| Error::io(format!("reading {}", path.display()), e))?;
    let value: serde_json::Value = serde_json::from_str(&text).map_err(|e| Error::Usage(format!("{}: {e}", path.display())))?;
    let metrics: crate::walking::scoring::RunMetrics = serde_json::from_value(value["metrics"].clone())
        .map_err(|e| Error::Usage(format!("{}: metrics: {e}", path.display())))?;
    let number = |v: &serde_json::Value| v.as_f64().unwrap_or(f64::NAN);
    // The optimiser's best (confirmed at the check step), not the replay's score at h alone.
    let best_path = dir.join(optim::RunDir::BEST);
    let best: serde_json::Value = std::fs::read_to_string(&best_path)
        .ok()
        .and_then(|text| serde_json::from_str(&text).ok())
        .unwrap_or(serde_json::Value::Null);
    let mut peak_torque_nm = [f64::NAN; 3];
    for (slot, joint) in peak_torque_nm.iter_mut().zip(crate::gait::torque_speed::JOINT_TYPES) {
        if let Some(t) = value["gait"]["torque_speed"].as_array().and_then(|a| a.iter().find(|t| t["joint"] == joint)) {
            *slot = number(&t["peak_abs_torque_Nm"]);
        }
    }
    Ok(Some(Scores {
        fitness: number(&best["fitness"]),
        completed: value["completed"].as_bool().unwrap_or(false),
        speed_after_startup_mps: number(&value["gait"]["speed_after_startup_mps"]),
        effort_nms: metrics.effort(),
        total_mass_kg: metrics.body_mass,
        peak_torque_nm,
    }))
}

/// The rows of every run of `study`; `failures` holds the errors of runs that failed now.
pub fn rows(study: &Study, failures: &[(String, String)]) -> Result<Vec<Row>, Error> {
    study
        .runs
        .iter()
        .map(|run| {
            let state = match failures.iter().find(|(name, _)| *name == run.name) {
                Some((_, error)) => format!("failed: {error}"),
                None => match run.state() {
                    RunState::Finished => "finished".to_owned(),
                    RunState::Unfinished => "unfinished".to_owned(),
                    RunState::NotStarted => "not started".to_owned(),
                },
            };
            Ok(Row {
                name: run.name.clone(),
                values: run.values.iter().map(|v| v.text.clone()).collect(),
                state,
                scores: scores(&run.dir)?,
            })
        })
        .collect()
}

/// Writes `study.csv` into the study's directory.
pub fn write_csv(study: &Study, rows: &[Row]) -> Result<(), Error> {
    let path = study.out_dir.join("study.csv");
    let to_error = |e: csv::Error| Error::Usage(format!("writing {}: {e}", path.display()));
    let mut writer = csv::Writer::from_path(&path).map_err(to_error)?;
    let mut header = vec!["run".to_owned()];
    header.extend(study.axes.iter().cloned());
    header.extend(
        [
            "state",
            "best_fitness",
            "completed",
            "speed_after_startup_mps",
            "effort_Nms",
            "total_mass_kg",
            "peak_hip_torque_Nm",
            "peak_knee_torque_Nm",
            "peak_ankle_torque_Nm",
        ]
        .map(str::to_owned),
    );
    writer.write_record(&header).map_err(to_error)?;
    for row in rows {
        let mut record = vec![row.name.clone()];
        record.extend(row.values.iter().cloned());
        record.push(row.state.clone());
        match &row.scores {
            Some(s) => {
                record.extend([s.fitness.to_string(), s.completed.to_string()]);
                record.extend([s.speed_after_startup_mps, s.effort_nms, s.total_mass_kg].map(|x| x.to_string()));
                record.extend(s.peak_torque_nm.map(|x| x.to_string()));
            }
            None => record.extend(std::iter::repeat_n(String::new(), 8)),
        }
        writer.write_record(&record).map_err(to_error)?;
    }
    writer.flush().map_err(|e| Error::io(format!("writing {}", path.display()), e))
}

/// The conditions of `rows` (their values of every axis but `seed`, joined) and, per
/// condition, the finished runs' scores.
pub fn by_condition<'a>(study: &Study, rows: &'a [Row]) -> Vec<(String, Vec<&'a Scores>)> {
    let mut conditions: Vec<(String, Vec<&Scores>)> = Vec::new();
    for row in rows {
        let label: Vec<String> = study
            .axes
            .iter()
            .zip(&row.values)
            .filter(|(axis, _)| axis.as_str() != "seed")
            .map(|(axis, value)| format!("{axis}={}", super::label(axis, &toml::Value::String(value.clone()))))
            .collect();
        let label = if label.is_empty() { "all".to_owned() } else { label.join(", ") };
        let slot = match conditions.iter().position(|(l, _)| *l == label) {
            Some(i) => i,
            None => {
                conditions.push((label, Vec::new()));
                conditions.len() - 1
            }
        };
        if let Some(scores) = &row.scores {
            conditions[slot].1.push(scores);
        }
    }
    conditions
}

/// Writes `study.png`: best fitness, speed after start-up and effort per condition.
pub fn plot(study: &Study, rows: &[Row]) -> Result<(), Error> {
    let conditions = by_condition(study, rows);
    let labels: Vec<String> = conditions.iter().map(|(l, _)| l.clone()).collect();
    type Quantity = (&'static str, fn(&Scores) -> f64);
    let quantities: [Quantity; 3] = [
        ("best fitness", |s| s.fitness),
        ("speed after start-up (m/s)", |s| s.speed_after_startup_mps),
        ("effort E (N·m·s)", |s| s.effort_nms),
    ];
    let panels: Vec<(String, Vec<Vec<f64>>)> = quantities
        .iter()
        .map(|(name, f)| ((*name).to_owned(), conditions.iter().map(|(_, scores)| scores.iter().map(|s| f(s)).collect()).collect()))
        .collect();
    crate::plots::study_summary(&study.out_dir.join("study.png"), &format!("study {}", study.path.display()), &labels, &panels)
}
