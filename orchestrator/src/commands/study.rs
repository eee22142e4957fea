//! `orchestrator study study.toml`: a grid of optimisations, each a normal run directory, a
//! finished run skipped and an unfinished one resumed when the study starts again (#23); the
//! study file and its outputs are described in `crate::study`.

use std::path::PathBuf;

use clap::Args;

use super::optimize::RunEnd;
use crate::error::Error;
use crate::study::{parse_optimize, summary, RunState, Study};

/// `orchestrator study`.
#[derive(Debug, Args)]
pub struct StudyArgs {
    /// The study file (TOML: [base] options of optimize, [grid] axes).
    pub file: PathBuf,
    /// The study's directory [default: studies/<the file's stem>].
    #[arg(long)]
    pub out_dir: Option<PathBuf>,
    /// Worker threads of each run (0: all cores).
    #[arg(long, default_value_t = 0)]
    pub threads: usize,
    /// List the runs and what a start would do with each; run nothing, write nothing.
    #[arg(long)]
    pub dry_run: bool,
}

/// Runs the study's runs in order, then writes `study.csv` and `study.png`.
pub fn run(args: StudyArgs) -> Result<RunEnd, Error> {
    let out_dir = args.out_dir.clone().unwrap_or_else(|| {
        PathBuf::from("studies").join(args.file.file_stem().map_or_else(|| "study".into(), |s| s.to_string_lossy().into_owned()))
    });
    let study = Study::read(&args.file, &out_dir)?;
    let total = study.runs.len();
    if args.dry_run {
        for (k, run) in study.runs.iter().enumerate() {
            let what = match run.state() {
                RunState::Finished => "finished: skipped".to_owned(),
                RunState::Unfinished => "unfinished: resumed".to_owned(),
                RunState::NotStarted => format!("optimize {}", run.options.join(" ")),
            };
            println!("[{}/{total}] {}: {what}", k + 1, run.name);
        }
        return Ok(RunEnd::Completed);
    }
    study.prepare()?;
    let mut failures: Vec<(String, String)> = Vec::new();
    let mut end = RunEnd::Completed;
    for (k, run) in study.runs.iter().enumerate() {
        let state = run.state();
        if state == RunState::Finished {
            println!("[{}/{total}] {}: finished before, skipped", k + 1, run.name);
            continue;
        }
        println!("[{}/{total}] {}: {}", k + 1, run.name, if state == RunState::Unfinished { "resuming" } else { "optimising" });
        // Checked when the study was read; a resume's arguments are the study's own.
        let optimize_args = parse_optimize(&run.arguments(args.threads)).map_err(Error::Usage)?;
        match super::optimize::run(optimize_args) {
            Ok(RunEnd::Completed) => {}
            Ok(RunEnd::Interrupted) => {
                end = RunEnd::Interrupted;
                break;
            }
            // One run's failure (an FMU error, a full disk) is reported and the others go on;
            // the next start tries it again.
            Err(error) => {
                eprintln!("error: run {}: {error}", run.name);
                failures.push((run.name.clone(), error.to_string()));
            }
        }
        // After every run, so that an interrupted study leaves its table.
        let rows = summary::rows(&study, &failures)?;
        summary::write_csv(&study, &rows)?;
    }
    let rows = summary::rows(&study, &failures)?;
    summary::write_csv(&study, &rows)?;
    summary::plot(&study, &rows)?;
    let finished = rows.iter().filter(|r| r.state == "finished").count();
    println!(
        "study {}: {finished} of {total} runs finished; wrote {} and {}",
        study.out_dir.display(),
        study.out_dir.join("study.csv").display(),
        study.out_dir.join("study.png").display()
    );
    if !failures.is_empty() {
        return Err(Error::Study {
            path: study.path.clone(),
            message: format!(
                "{} of {total} runs failed ({}); start the study again to retry them",
                failures.len(),
                failures.iter().map(|(n, _)| n.as_str()).collect::<Vec<_>>().join(", ")
            ),
        });
    }
    Ok(end)
}
