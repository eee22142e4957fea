//! Studies (#23): a grid of optimisations from one file, each a normal run directory, restartable.
//!
//! ```toml
//! # study.toml
//! [base]                  # optimize's options shared by every run (long names without --)
//! fitness = "effort"
//! evaluations = 18000
//! in-process = true       # a flag: true gives it, false leaves it out
//! init = "orchestrator/gaits/effort-1.33-seed7.json"   # paths are relative to this file
//!
//! [grid]                  # the axes: every combination of their values is one run
//! seed = [1, 2, 3]
//! speed = [1.1, 1.33]
//! subject = ["default", "subjects/small.toml"]   # "default": no --subject
//! "body.exo.thigh.mass" = [0, 3]                  # any body parameter (a subject file's [body])
//! exoskeleton = ["indego", "rewalk"]              # as are height, mass, exoskeleton_mass
//! "controller.cpg.frequency" = [0.8, 0.9]         # any controller parameter, held (--fix)
//! ```
//!
//! Every axis is an option of `orchestrator optimize`, `subject` (a subject file or `default`),
//! a subject file's `height`, `mass`, `exoskeleton` or `exoskeleton_mass`, `body.<parameter>`,
//! or `controller.<parameter>` (held at the value in every run: `optimize --fix`, so left out
//! of the search if it would tune it). A run is named by its axis values (`seed=1_speed=1.1_…`) and lives in
//! `<out>/runs/<name>/`. Starting the study again skips a finished run (its `best/summary.json`
//! exists), resumes an unfinished one (`--resume`) and starts the others; `study.json` records
//! the study's axes so that a different study in the same directory is refused. At the end (and
//! after every run) `study.csv` holds each run's axis values, state and best scores and
//! `study.png` plots them per condition (the axes other than `seed`).
//!
//! Every run's options are checked (by the same parser as `orchestrator optimize`'s) and its
//! subject files read before anything runs.

pub mod summary;

use std::collections::BTreeMap;
use std::path::{Path, PathBuf};

use serde::{Deserialize, Serialize};

use crate::error::Error;

/// Options the study sets itself for every run.
const RESERVED: [&str; 5] = ["run-dir", "resume", "threads", "quiet", "mpi"];

/// The most runs one study may expand to.
const MAX_RUNS: usize = 100_000;

/// Options whose values are paths, resolved relative to the study file.
const PATH_OPTIONS: [&str; 5] = ["init", "robust", "subject", "fmu-dir", "data-dir"];

/// Keys of a subject file that may be axes or [base] values themselves: written, over the run's
/// subject file, into the subject file the study generates for the run.
const SUBJECT_KEYS: [&str; 4] = ["height", "mass", "exoskeleton", "exoskeleton_mass"];

/// The study file as written.
#[derive(Debug, Clone, PartialEq, Serialize, Deserialize)]
#[serde(deny_unknown_fields)]
struct StudyFile {
    #[serde(default)]
    base: BTreeMap<String, toml::Value>,
    grid: BTreeMap<String, Vec<toml::Value>>,
}

/// One value of one axis, as it names a run and as it goes on the command line.
#[derive(Debug, Clone, PartialEq)]
pub struct AxisValue {
    pub axis: String,
    /// The value as written (for `study.csv`).
    pub text: String,
    /// Its part of the run's name.
    pub label: String,
}

/// One run of the study.
#[derive(Debug, Clone, PartialEq)]
pub struct PlannedRun {
    /// `seed=1_speed=1.1`: its directory's name under `<out>/runs/`.
    pub name: String,
    pub values: Vec<AxisValue>,
    /// `optimize`'s options for a fresh start (without `--run-dir`, `--threads`, `--quiet`).
    pub options: Vec<String>,
    pub dir: PathBuf,
    /// The subject file the study writes for this run (its `body.*` values over its subject),
    /// and its text.
    pub generated_subject: GeneratedSubject,
}

/// A study read and expanded.
#[derive(Debug, Clone)]
pub struct Study {
    pub path: PathBuf,
    pub out_dir: PathBuf,
    /// The axes, in the order of run names (sorted by name).
    pub axes: Vec<String>,
    pub runs: Vec<PlannedRun>,
    /// What `study.json` records.
    record: serde_json::Value,
}

/// Where a run stands.
#[derive(Debug, Clone, Copy, PartialEq, Eq)]
pub enum RunState {
    /// `best/summary.json` exists.
    Finished,
    /// Its run directory holds a configuration: `--resume` continues it.
    Unfinished,
    NotStarted,
}

impl PlannedRun {
    pub fn state(&self) -> RunState {
        if self.dir.join("best/summary.json").is_file() {
            RunState::Finished
        } else if self.dir.join(optim::RunDir::CONFIG).is_file() {
            RunState::Unfinished
        } else {
            RunState::NotStarted
        }
    }

    /// `optimize`'s arguments for this run now: a fresh start, or a resume.
    pub fn arguments(&self, threads: usize) -> Vec<String> {
        let mut args = match self.state() {
            RunState::Unfinished => vec!["--resume".to_owned(), self.dir.display().to_string()],
            _ => {
                let mut args = self.options.clone();
                args.extend(["--run-dir".to_owned(), self.dir.display().to_string()]);
                args
            }
        };
        args.extend(["--quiet".to_owned(), "--threads".to_owned(), threads.to_string()]);
        args
    }
}

/// `optimize`'s options parsed as its command line is (`orchestrator optimize ARGS`).
pub fn parse_optimize(args: &[String]) -> Result<crate::commands::optimize::OptimizeArgs, String> {
    use clap::Parser;
    #[derive(Parser)]
    #[command(name = "orchestrator optimize", no_binary_name = true)]
    struct Cli {
        #[command(flatten)]
        args: crate::commands::optimize::OptimizeArgs,
    }
    Cli::try_parse_from(args).map(|cli| cli.args).map_err(|e| e.render().to_string().trim().to_owned())
}

impl Study {
    /// Reads `path`, expands its grid into runs under `out_dir` and checks every run's options,
    /// writing nothing.
    pub fn read(path: &Path, out_dir: &Path) -> Result<Self, Error> {
        let bad = |message: String| Error::Study {
            path: path.to_owned(),
            message,
        };
        let text = std::fs::read_to_string(path).map_err(|e| Error::io(format!("reading study {}", path.display()), e))?;
        let file: StudyFile = toml::from_str(&text).map_err(|e| bad(e.to_string()))?;
        let base_dir = path.parent().unwrap_or(Path::new("."));
        if file.grid.is_empty() {
            return Err(bad("[grid] has no axis: a study needs at least one axis with values".into()));
        }
        for (axis, values) in &file.grid {
            if values.is_empty() {
                return Err(bad(format!("axis {axis:?} has no values: an empty grid has no runs")));
            }
            if file.base.contains_key(axis) {
                return Err(bad(format!("{axis:?} is both in [base] and an axis of [grid]: give it in one of them")));
            }
        }
        for key in file.base.keys().chain(file.grid.keys()) {
            if RESERVED.contains(&key.as_str()) {
                return Err(bad(format!("{key:?}: the study sets --{key} itself for every run")));
            }
        }
        let axes: Vec<String> = file.grid.keys().cloned().collect();
        let mut runs = Vec::new();
        // The cartesian product, the last axis varying fastest.
        let counts: Vec<usize> = file.grid.values().map(Vec::len).collect();
        let total = counts.iter().try_fold(1usize, |n, &c| n.checked_mul(c).filter(|&n| n <= MAX_RUNS));
        let Some(total) = total else {
            return Err(bad(format!("the grid has more than {MAX_RUNS} runs ({counts:?} values per axis): split the study")));
        };
        for index in 0..total {
            let mut rest = index;
            let mut choice = vec![0; counts.len()];
            for (slot, &count) in choice.iter_mut().zip(&counts).rev() {
                *slot = rest % count;
                rest /= count;
            }
            let mut options: Vec<(String, toml::Value)> = file.base.iter().map(|(k, v)| (k.clone(), v.clone())).collect();
            let mut values = Vec::new();
            for ((axis, axis_values), &c) in file.grid.iter().zip(&choice) {
                let value = &axis_values[c];
                values.push(AxisValue {
                    axis: axis.clone(),
                    text: value_text(value),
                    label: label(axis, value),
                });
                options.push((axis.clone(), value.clone()));
            }
            let name = values.iter().map(|v| format!("{}={}", axis_label(&v.axis), v.label)).collect::<Vec<_>>().join("_");
            let dir = out_dir.join("runs").join(&name);
            let generated = out_dir.join("subjects").join(format!("{name}.toml"));
            let (options, generated_subject) = command_line(&options, base_dir, &generated).map_err(|m| bad(format!("run {name}: {m}")))?;
            runs.push(PlannedRun { name, values, options, dir, generated_subject });
        }
        let mut names: Vec<&str> = runs.iter().map(|r| r.name.as_str()).collect();
        names.sort_unstable();
        if let Some(pair) = names.windows(2).find(|w| w[0] == w[1]) {
            return Err(bad(format!("two runs would share the name {:?}: give the values of an axis distinct names", pair[0])));
        }
        // Checked as optimize will check them, before anything runs.
        for run in &runs {
            let mut args = run.options.clone();
            args.extend(["--run-dir".to_owned(), run.dir.display().to_string()]);
            parse_optimize(&args).map_err(|m| bad(format!("run {}: {m}", run.name)))?;
        }
        let record = serde_json::json!({ "study": path.display().to_string(), "base": file.base, "grid": file.grid });
        Ok(Study {
            path: path.to_owned(),
            out_dir: out_dir.to_owned(),
            axes,
            runs,
            record,
        })
    }

    /// Creates the study directory and its `study.json`, or checks that the one there records
    /// this study; writes the runs' generated subject files.
    pub fn prepare(&self) -> Result<(), Error> {
        let record_path = self.out_dir.join("study.json");
        if record_path.is_file() {
            let text = std::fs::read_to_string(&record_path).map_err(|e| Error::io(format!("reading {}", record_path.display()), e))?;
            let existing: serde_json::Value =
                serde_json::from_str(&text).map_err(|e| Error::Usage(format!("{}: {e}", record_path.display())))?;
            if existing["base"] != self.record["base"] || existing["grid"] != self.record["grid"] {
                return Err(Error::Study {
                    path: self.path.clone(),
                    message: format!(
                        "{} holds a different study (its study.json has other [base] or [grid] values): give another --out-dir, or remove that directory",
                        self.out_dir.display()
                    ),
                });
            }
        } else if self.out_dir.join("runs").exists() {
            return Err(Error::Study {
                path: self.path.clone(),
                message: format!("{} has runs but no study.json: not a study directory", self.out_dir.display()),
            });
        }
        std::fs::create_dir_all(self.out_dir.join("runs")).map_err(|e| Error::io(format!("creating {}", self.out_dir.display()), e))?;
        let text = serde_json::to_string_pretty(&self.record).map_err(|e| Error::Usage(e.to_string()))?;
        std::fs::write(&record_path, text).map_err(|e| Error::io(format!("writing {}", record_path.display()), e))?;
        for (path, text) in self.runs.iter().filter_map(|r| r.generated_subject.as_ref()) {
            std::fs::create_dir_all(self.out_dir.join("subjects")).map_err(|e| Error::io("creating the study's subjects folder", e))?;
            std::fs::write(path, text).map_err(|e| Error::io(format!("writing {}", path.display()), e))?;
        }
        Ok(())
    }
}

/// A value as written in the file (strings without quotes).
fn value_text(value: &toml::Value) -> String {
    match value {
        toml::Value::String(s) => s.clone(),
        other => other.to_string(),
    }
}

/// A value's part of a run's name: a path's file stem, other values as written, with anything
/// but letters, digits, `.`, `-` and `+` replaced by `-`.
fn label(axis: &str, value: &toml::Value) -> String {
    let text = value_text(value);
    let text = if PATH_OPTIONS.contains(&axis) || axis == "exoskeleton" {
        Path::new(&text).file_stem().map_or(text.clone(), |s| s.to_string_lossy().into_owned())
    } else {
        text
    };
    text.chars().map(|c| if c.is_ascii_alphanumeric() || ".-+".contains(c) { c } else { '-' }).collect()
}

/// An axis's part of a run's name: the axis with anything but letters, digits, `.`, `-`, `+`
/// and `_` replaced by `-` (`controller.knee.stiffness.value[2]` has brackets, which shells
/// take for patterns).
fn axis_label(axis: &str) -> String {
    axis.chars().map(|c| if c.is_ascii_alphanumeric() || ".-+_".contains(c) { c } else { '-' }).collect()
}

/// A run's generated subject file: its path and text.
type GeneratedSubject = Option<(PathBuf, String)>;

/// `optimize`'s options for `options` (option name → value): paths resolved against
/// `base_dir`, subject keys and `body.*` values folded into a subject file to be written at
/// `generated` (over the run's own subject file's keys), checked as a subject.
fn command_line(options: &[(String, toml::Value)], base_dir: &Path, generated: &Path) -> Result<(Vec<String>, GeneratedSubject), String> {
    let resolve = |text: &str| -> PathBuf {
        let path = Path::new(text);
        if path.is_absolute() { path.to_owned() } else { base_dir.join(path) }
    };
    let mut args = Vec::new();
    let mut subject: Option<PathBuf> = None;
    let mut body = toml::Table::new();
    let mut top = toml::Table::new();
    for (key, value) in options {
        if SUBJECT_KEYS.contains(&key.as_str()) {
            let value = match (key.as_str(), value) {
                // A preset file is relative to the study file, not to the generated subject.
                ("exoskeleton", toml::Value::String(s)) if s.ends_with(".toml") => toml::Value::String(resolve(s).display().to_string()),
                ("exoskeleton", toml::Value::String(_)) => value.clone(),
                (_, toml::Value::Float(_)) => value.clone(),
                (_, toml::Value::Integer(i)) => toml::Value::Float(*i as f64),
                (_, other) => return Err(format!("{key} = {other}: a subject's {key} is {}", if key == "exoskeleton" { "a preset's name or file" } else { "a number" })),
            };
            top.insert(key.clone(), value);
            continue;
        }
        if let Some(parameter) = key.strip_prefix("body.") {
            let number = match value {
                toml::Value::Float(x) => *x,
                toml::Value::Integer(i) => *i as f64,
                other => return Err(format!("{key} = {other}: a body parameter is a number")),
            };
            body.insert(parameter.to_owned(), toml::Value::Float(number));
            continue;
        }
        if let Some(parameter) = key.strip_prefix("controller.") {
            let number = match value {
                toml::Value::Float(x) => *x,
                toml::Value::Integer(i) => *i as f64,
                other => return Err(format!("{key} = {other}: a controller parameter is a number")),
            };
            // An unknown name or a value out of range fails before anything runs.
            crate::walking::objective::check_fixed(parameter, number, None)?;
            args.extend(["--fix".to_owned(), format!("{parameter}={number}")]);
            continue;
        }
        if key == "subject" {
            match value {
                toml::Value::String(s) if s == "default" => {}
                toml::Value::String(s) => subject = Some(resolve(s)),
                other => return Err(format!("subject = {other}: a subject file's path or \"default\"")),
            }
            continue;
        }
        match value {
            toml::Value::Boolean(true) => args.push(format!("--{key}")),
            toml::Value::Boolean(false) => {}
            toml::Value::String(s) if PATH_OPTIONS.contains(&key.as_str()) => {
                args.extend([format!("--{key}"), resolve(s).display().to_string()]);
            }
            toml::Value::String(_) | toml::Value::Integer(_) | toml::Value::Float(_) => {
                args.extend([format!("--{key}"), value_text(value)]);
            }
            other => return Err(format!("{key} = {other}: an option takes a string, a number or true/false")),
        }
    }
    if body.is_empty() && top.is_empty() {
        if let Some(path) = &subject {
            // Read now: a bad subject file fails before anything runs.
            crate::subject::Subject::from_file(path).map_err(|e| e.to_string())?;
            args.extend(["--subject".to_owned(), path.display().to_string()]);
        }
        return Ok((args, None));
    }
    // The run's subject file with the study's subject keys and body values over its own.
    let mut table = match &subject {
        Some(path) => {
            let text = std::fs::read_to_string(path).map_err(|e| format!("subject {}: {e}", path.display()))?;
            text.parse::<toml::Table>().map_err(|e| format!("subject {}: {e}", path.display()))?
        }
        None => toml::Table::new(),
    };
    // A preset given as a file is relative to the subject file, which is not where the
    // generated one lies.
    if let (Some(path), Some(toml::Value::String(preset))) = (&subject, table.get_mut("exoskeleton")) {
        if preset.ends_with(".toml") && Path::new(preset.as_str()).is_relative() {
            *preset = path.parent().unwrap_or(Path::new(".")).join(preset.as_str()).display().to_string();
        }
    }
    table.extend(top);
    if !body.is_empty() {
        let entry = table.entry("body").or_insert_with(|| toml::Value::Table(toml::Table::new()));
        let Some(own) = entry.as_table_mut() else {
            return Err("the subject's [body] is not a table".into());
        };
        own.extend(body);
    }
    let text = format!(
        "# Written by orchestrator study: {} with the study's values.\n{}",
        subject.as_ref().map_or_else(|| "the default subject".to_owned(), |p| p.display().to_string()),
        toml::to_string(&table).map_err(|e| e.to_string())?
    );
    crate::subject::Subject::parse(&text, generated).map_err(|e| e.to_string())?;
    args.extend(["--subject".to_owned(), generated.display().to_string()]);
    Ok((args, Some((generated.to_owned(), text))))
}

#[cfg(test)]
mod tests {
    use super::*;

    fn expand(text: &str) -> Result<Study, String> {
        let dir = tempfile::tempdir().expect("tempdir");
        let path = dir.path().join("s.toml");
        std::fs::write(&path, text).expect("write");
        Study::read(&path, &dir.path().join("out")).map_err(|e| e.to_string())
    }

    #[test]
    fn subject_keys_as_axes_give_each_run_its_subject_file() {
        let study = expand("[base]\nmass = 60\n[grid]\nexoskeleton = [\"indego\", \"rewalk\"]\nheight = [1.6, 1.9]\n").expect("valid");
        assert_eq!(study.runs.len(), 4);
        assert_eq!(study.runs[1].name, "exoskeleton=indego_height=1.9");
        let (path, text) = study.runs[1].generated_subject.clone().expect("a generated subject");
        let subject = crate::subject::Subject::parse(&text, &path).expect("parses");
        assert_eq!(subject.exoskeleton.as_deref(), Some("Indego"));
        assert_eq!((subject.body["subject.height"], subject.body["subject.mass"]), (1.9, 60.0));
        assert!(study.runs[1].options.ends_with(&["--subject".to_owned(), path.display().to_string()]));
        let message = expand("[grid]\nexoskeleton = [\"rewolk\"]\n").expect_err("unknown preset");
        assert!(message.contains("did you mean rewalk"), "{message}");
        let message = expand("[grid]\nheight = [\"tall\"]\n").expect_err("not a number");
        assert!(message.contains("height = \"tall\": a subject's height is a number"), "{message}");
    }
}
