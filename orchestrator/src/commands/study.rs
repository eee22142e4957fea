//! `orchestrator study study.toml`: a grid of optimisations, each a normal run directory, a
//! finished run skipped and an unfinished one resumed when the study starts again (#23); the
//! study file and its outputs are described in `crate::study`.

use std::path::PathBuf;

use clap::Args;

use super::optimize::RunEnd;
use crate::error::Error;
use crate::study::{parse_optimize, summary, RunState, Study};

mod mpi;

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
    /// Spread the runs over the ranks of an MPI job (`mpirun -n N orchestrator study --mpi …`;
    /// a build with the Cargo feature `mpi`): each rank runs whole runs, one at a time on its
    /// `--threads`, taking the next unfinished one when its run ends; rank 0 also keeps the
    /// study's table. The same runs, bit for bit, as without MPI (docs/cluster.md).
    #[arg(long, conflicts_with = "dry_run")]
    pub mpi: bool,
    /// With --mpi: run each run on a group of this many ranks (its evaluations spread over
    /// them, as `optimize --mpi` does); rank 0 then only hands out the runs and keeps the
    /// table, the other ranks form the groups (consecutive ranks; the last group may be
    /// smaller). 1: whole runs per rank, rank 0 running runs too. Pays on many ranks with few
    /// runs left (docs/cluster.md).
    #[arg(long, default_value_t = 1, requires = "mpi")]
    pub ranks_per_run: usize,
    /// With --mpi: how long (s) rank 0 waits for a word from a rank running a run (it reports
    /// every second) before it gives the rank up: that run is left unfinished, the others go
    /// on, and the study ends with an error naming the rank; a group's own ranks are watched as
    /// in `optimize --mpi`.
    #[arg(long, default_value_t = 60.0, requires = "mpi")]
    pub mpi_timeout: f64,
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
    if args.mpi {
        return mpi::run(&args, study);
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
        println!("[{}/{total}] {}: {}", k + 1, run.name, what(state));
        match run_one(run, args.threads, super::optimize::run)? {
            Ok(RunEnd::Completed) => {}
            Ok(RunEnd::Interrupted) => {
                end = RunEnd::Interrupted;
                break;
            }
            Err(error) => failures.push((run.name.clone(), error)),
        }
        // After every run, so that an interrupted study leaves its table.
        let rows = summary::rows(&study, &failures)?;
        summary::write_csv(&study, &rows)?;
    }
    finish(&study, &failures, end)
}

/// What a start does with a run in `state` (not finished).
fn what(state: RunState) -> &'static str {
    if state == RunState::Unfinished { "resuming" } else { "optimising" }
}

/// One run of the study on this process's `threads`, fresh or resumed, by `optimize` (the
/// command's own entry, or a group of MPI ranks'). The outer error is the study's (its
/// arguments do not parse); the inner one the run's own failure (an FMU error, a full disk),
/// reported here and recorded: the other runs go on and the next start tries it again.
fn run_one(
    run: &crate::study::PlannedRun,
    threads: usize,
    optimize: impl FnOnce(super::optimize::OptimizeArgs) -> Result<RunEnd, Error>,
) -> Result<Result<RunEnd, String>, Error> {
    // Checked when the study was read; a resume's arguments are the study's own.
    let optimize_args = parse_optimize(&run.arguments(threads)).map_err(Error::Usage)?;
    Ok(optimize(optimize_args).map_err(|error| {
        eprintln!("error: run {}: {error}", run.name);
        error.to_string()
    }))
}

/// The study's table and plot once its runs have returned; the failures are the error.
fn finish(study: &Study, failures: &[(String, String)], end: RunEnd) -> Result<RunEnd, Error> {
    let total = study.runs.len();
    let rows = summary::rows(study, failures)?;
    summary::write_csv(study, &rows)?;
    summary::plot(study, &rows)?;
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
