//! `study --mpi`: whole runs spread over the ranks of an MPI job. Every rank runs one run at a
//! time on its own `--threads`, as `study` without MPI runs each (so each run's files are the
//! same bytes), and asks rank 0 for the next unfinished run when it is done
//! (`optim::mpi::Cluster::share_jobs`); rank 0 runs runs too, prepares the study directory
//! first, prints every start and end and keeps `study.csv` after every run, `study.png` at the
//! end. With `--ranks-per-run K` the ranks after 0 form groups of K, each running one run at a
//! time over its ranks as `optimize --mpi` does (`Cluster::share_group_jobs`), and rank 0 only
//! hands out the runs. The study directory must be the same (shared) directory on every node, as must the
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
    use optim::mpi::{Cluster, JobEnd, JobEvent};
    if !(args.mpi_timeout.is_finite() && args.mpi_timeout > 0.0) {
        return Err(Error::Usage(format!("--mpi-timeout {}: expected a positive number of seconds", args.mpi_timeout)));
    }
    if args.ranks_per_run == 0 {
        return Err(Error::Usage("--ranks-per-run 0: a run needs at least one rank".into()));
    }
    let cluster = Cluster::init(std::time::Duration::from_secs_f64(args.mpi_timeout)).map_err(|e| Error::Usage(format!("--mpi: {e}")))?;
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
    let job_end = |ended: Result<Result<RunEnd, String>, Error>| match ended {
        Ok(Ok(RunEnd::Completed)) => JobEnd::Done,
        Ok(Ok(RunEnd::Interrupted)) => JobEnd::Stopped,
        Ok(Err(error)) => JobEnd::Failed(error),
        Err(error) => JobEnd::Failed(error.to_string()),
    };
    let groups = args.ranks_per_run > 1;
    let job = |j: usize| job_end(run_one(&study.runs[todo[j]], args.threads, crate::commands::optimize::run));
    // A group's run: its leader runs it over the group's ranks, the others serve it.
    let lead = |j: usize, group: &Cluster| {
        job_end(run_one(&study.runs[todo[j]], args.threads, |optimize| crate::commands::optimize::mpi::root(optimize, group)))
    };
    let member = |group: &Cluster| {
        // A failure is the leader's to report (its run ends naming this rank).
        let _ = crate::commands::optimize::mpi::serve(args.threads, group);
    };
    let share = |events: &mut dyn FnMut(JobEvent)| {
        if groups {
            cluster.share_group_jobs(todo.len(), args.ranks_per_run, lead, member, events)
        } else {
            cluster.share_jobs(todo.len(), job, events)
        }
    };
    if cluster.rank() != 0 {
        // Quiet and status 0 (mpirun aborts the job on any other): rank 0 reports the runs'
        // failures; a rank that cannot go on ends the job.
        if let Err(e) = share(&mut |_| {}) {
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
    let size = cluster.size();
    if groups {
        let count = (size - 1).div_ceil(args.ranks_per_run);
        println!(
            "MPI: {size} ranks: rank 0 hands out the runs, {count} groups of up to {} ranks each run one at a time ({} runs to do)",
            args.ranks_per_run,
            todo.len()
        );
    } else {
        println!("MPI: {size} ranks, each running whole runs on its own threads ({} runs to do)", todo.len());
    }
    // Where a run went: its rank, or its group's ranks.
    let ranks = |rank: usize| {
        let last = (rank + args.ranks_per_run).min(size) - 1;
        if last > rank { format!("ranks {rank}-{last}") } else { format!("rank {rank}") }
    };
    // Before any run starts: a run's own start changes its state.
    let doing: Vec<&str> = todo.iter().map(|&k| what(study.runs[k].state())).collect();
    let mut failures: Vec<(String, String)> = Vec::new();
    let mut end = RunEnd::Completed;
    let mut table_error: Option<Error> = None;
    let shared = share(&mut |event| match event {
        JobEvent::Started { job, rank } => {
            let (k, run) = (todo[job], &study.runs[todo[job]]);
            println!("[{}/{total}] {}: {} on {}", k + 1, run.name, doing[job], ranks(rank));
        }
        JobEvent::Ended { job, rank, end: how } => {
            let (k, run) = (todo[job], &study.runs[todo[job]]);
            match how {
                JobEnd::Done => println!("[{}/{total}] {}: done on {}", k + 1, run.name, ranks(rank)),
                JobEnd::Stopped => end = RunEnd::Interrupted,
                JobEnd::Failed(error) => {
                    if rank != 0 {
                        eprintln!("error: run {} (MPI {}): {error}", run.name, ranks(rank));
                    }
                    eprintln!("no further run of this study goes to MPI {} (a failing node would fail them all); the others take its share", ranks(rank));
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
        // The table is current (rewritten after every run); the plot too, before the job ends.
        let _ = summary::rows(&study, &failures).and_then(|rows| summary::plot(&study, &rows));
        eprintln!("error: study: {e}");
        cluster.abort(1);
    }
    if let Some(e) = table_error {
        return Err(e);
    }
    finish(&study, &failures, end)
}
