//! `study --mpi`: whole runs spread over the ranks of an MPI job. Every rank runs one run at a
//! time on its own `--threads`, as `study` without MPI runs each (so each run's files are the
//! same bytes), and asks rank 0 for the next unfinished run when it is done
//! (`optim::mpi::Cluster::share_jobs`); rank 0 runs runs too, prepares the study directory
//! first, prints every start and end and keeps `study.csv` after every run, `study.png` at the
//! end. The study directory must be the same (shared) directory on every node, as must the
//! FMUs. Why whole runs and not each run's evaluations over every rank: docs/cluster.md.

#[cfg(feature = "mpi")]
use super::{finish, run_one, summary, what};
use super::StudyArgs;
use crate::commands::optimize::RunEnd;
use crate::error::Error;
use crate::study::Study;

/// `study --mpi` in a build without MPI: refused with what to build.
#[cfg(not(feature = "mpi"))]
pub(super) fn run(_args: &StudyArgs, _study: Study) -> Result<RunEnd, Error> {
    Err(crate::commands::optimize::mpi::not_built())
}

/// `study --mpi` on this rank.
#[cfg(feature = "mpi")]
pub(super) fn run(args: &StudyArgs, study: Study) -> Result<RunEnd, Error> {
    use optim::mpi::{Cluster, JobEnd, JobEvent, DEFAULT_TIMEOUT};
    let cluster = Cluster::init(DEFAULT_TIMEOUT).map_err(|e| Error::Usage(format!("--mpi: {e}")))?;
    let total = study.runs.len();
    // Rank 0 prepares the directory; then the runs still to do are every rank's jobs.
    let todo: Vec<usize> = if cluster.rank() == 0 {
        let prepared = study.prepare();
        let todo: Vec<usize> = (0..total).filter(|&k| study.runs[k].state() != crate::study::RunState::Finished).collect();
        let bytes: Vec<u8> = todo.iter().flat_map(|&k| (k as u64).to_le_bytes()).collect();
        cluster.send_setup(prepared.is_ok().then_some(&bytes[..]));
        prepared?;
        todo
    } else {
        // Rank 0 failed first and says why: nothing to do.
        let Some(bytes) = cluster.receive_setup() else { return Ok(RunEnd::Completed) };
        bytes.chunks_exact(8).map(|b| u64::from_le_bytes(b.try_into().unwrap_or_default()) as usize).collect()
    };
    if todo.iter().any(|&k| k >= total) {
        eprintln!("error: MPI rank {}: rank 0's study has other runs than this rank's (the same build and study file on every rank?)", cluster.rank());
        cluster.abort(1);
    }
    let job = |j: usize| {
        let run = &study.runs[todo[j]];
        match run_one(run, args.threads) {
            Ok(Ok(RunEnd::Completed)) => JobEnd::Done,
            Ok(Ok(RunEnd::Interrupted)) => JobEnd::Stopped,
            Ok(Err(error)) => JobEnd::Failed(error),
            Err(error) => JobEnd::Failed(error.to_string()),
        }
    };
    if cluster.rank() != 0 {
        // Quiet and status 0 (mpirun aborts the job on any other): rank 0 reports the runs'
        // failures; a rank that cannot go on ends the job.
        if let Err(e) = cluster.share_jobs(todo.len(), job, |_| {}) {
            eprintln!("error: MPI rank {}: {e}", cluster.rank());
            cluster.abort(1);
        }
        return Ok(RunEnd::Completed);
    }
    for (k, run) in study.runs.iter().enumerate() {
        if !todo.contains(&k) {
            println!("[{}/{total}] {}: finished before, skipped", k + 1, run.name);
        }
    }
    println!("MPI: {} ranks, each running whole runs on its own threads ({} runs to do)", cluster.size(), todo.len());
    // Before any run starts: a run's own start changes its state.
    let doing: Vec<&str> = todo.iter().map(|&k| what(study.runs[k].state())).collect();
    let mut failures: Vec<(String, String)> = Vec::new();
    let mut end = RunEnd::Completed;
    let mut table_error: Option<Error> = None;
    let shared = cluster.share_jobs(todo.len(), job, |event| match event {
        JobEvent::Started { job, rank } => {
            let (k, run) = (todo[job], &study.runs[todo[job]]);
            println!("[{}/{total}] {}: {} on rank {rank}", k + 1, run.name, doing[job]);
        }
        JobEvent::Ended { job, rank, end: how } => {
            let (k, run) = (todo[job], &study.runs[todo[job]]);
            match how {
                JobEnd::Done => println!("[{}/{total}] {}: done on rank {rank}", k + 1, run.name),
                JobEnd::Stopped => end = RunEnd::Interrupted,
                JobEnd::Failed(error) => {
                    if rank != 0 {
                        eprintln!("error: run {} (MPI rank {rank}): {error}", run.name);
                    }
                    eprintln!("MPI rank {rank} runs no further run of this study (a failing node would fail them all); the others take its share");
                    failures.push((run.name.clone(), error));
                }
            }
            // After every run, so that an interrupted study leaves its table.
            if let Err(e) = summary::rows(&study, &failures).and_then(|rows| summary::write_csv(&study, &rows)) {
                table_error.get_or_insert(e);
            }
        }
    });
    if let Err(e) = shared {
        eprintln!("error: study: {e}");
        cluster.abort(1);
    }
    if let Some(e) = table_error {
        return Err(e);
    }
    finish(&study, &failures, end)
}
