//! `optimize --mpi`: rank 0 prepares and runs the optimisation as without MPI, the other ranks
//! build the same objective from rank 0's settings and evaluate what it hands out
//! (`optim::mpi`). Without the Cargo feature `mpi` the flag is refused with what to build.

use std::path::Path;

#[cfg(feature = "mpi")]
use super::{optimise, prepare};
use super::{OptimizeArgs, RunEnd};
use crate::error::Error;

/// The MPI job, or in a build without MPI a type with no value (so no caller can hold one).
#[cfg(feature = "mpi")]
pub(super) type Cluster = optim::mpi::Cluster;
#[cfg(not(feature = "mpi"))]
pub(super) enum Cluster {}

/// `optimize --mpi` on this rank.
#[cfg(not(feature = "mpi"))]
pub(super) fn run(_args: OptimizeArgs) -> Result<RunEnd, Error> {
    Err(not_built())
}

/// `--mpi` (of `optimize` or `study`) in a build without MPI: what to build.
#[cfg(not(feature = "mpi"))]
pub(crate) fn not_built() -> Error {
    Error::Usage(
        "--mpi: this orchestrator was built without MPI; build it with `cargo build --release -p orchestrator --features mpi` (needs an MPI library: on Debian `apt-get install openmpi-bin libopenmpi-dev`) and start it with `mpirun -n N`".into(),
    )
}

/// `optimize --mpi` on this rank.
#[cfg(feature = "mpi")]
pub(super) fn run(args: OptimizeArgs) -> Result<RunEnd, Error> {
    if !(args.mpi_timeout.is_finite() && args.mpi_timeout > 0.0) {
        return Err(Error::Usage(format!("--mpi-timeout {}: expected a positive number of seconds", args.mpi_timeout)));
    }
    let cluster = Cluster::init(std::time::Duration::from_secs_f64(args.mpi_timeout))
        .map_err(|e| Error::Usage(format!("--mpi: {e}")))?;
    if cluster.rank() == 0 {
        root(args, &cluster)
    } else {
        serve(args.threads, &cluster)
    }
}

/// Rank 0: the run as without MPI, its objective's settings sent to the other ranks first
/// (also a study's run on a group of ranks, `study --mpi --ranks-per-run K`, whose other ranks
/// [`serve`]).
#[cfg(feature = "mpi")]
pub(crate) fn root(args: OptimizeArgs, cluster: &Cluster) -> Result<RunEnd, Error> {
    let prepared = prepare(&args);
    // The settings as the run directory records them: the other ranks need no file of rank 0's
    // (subject and battery are in them), only the FMUs at the same path.
    let setup = prepared
        .as_ref()
        .ok()
        .and_then(|p| serde_json::to_vec(&p.objective.settings).ok());
    cluster.send_setup(setup.as_deref());
    let prepared = prepared?;
    if setup.is_none() {
        return Err(Error::Optimize("the objective settings cannot be written for the other ranks".into()));
    }
    termination_note(prepared.dir.path());
    if !args.quiet {
        println!("MPI: {} ranks, each evaluating on its own threads", cluster.size());
    }
    optimise(&args, prepared, Some(cluster))
}

/// Ranks other than 0: the same objective, evaluated until rank 0 ends the run. Quiet: rank 0
/// reports every error, a rank's own included (this rank's exit status stays 0, as `mpirun`
/// aborts the whole job on any other).
#[cfg(feature = "mpi")]
pub(crate) fn serve(threads: usize, cluster: &Cluster) -> Result<RunEnd, Error> {
    use crate::walking::objective::{ObjectiveSettings, WalkingObjective};
    let Some(setup) = cluster.receive_setup() else {
        return Ok(RunEnd::Completed); // rank 0 failed first and says why
    };
    let objective = serde_json::from_slice::<ObjectiveSettings>(&setup)
        .map_err(|e| format!("rank 0's objective settings cannot be read: {e}"))
        .and_then(|settings| WalkingObjective::new(settings).map_err(|e| e.to_string()));
    let served = match &objective {
        Ok(objective) => cluster.serve(objective, threads),
        Err(why) => cluster.decline(why),
    };
    if let Err(e) = served {
        // This rank cannot go on and rank 0 may not know: end the job.
        eprintln!("error: MPI rank {}: {e}", cluster.world_rank());
        cluster.abort(1);
    }
    Ok(RunEnd::Completed)
}

/// The runner of this process, evaluating on `cluster`'s ranks too.
pub(super) fn with_cluster<'a, O: optim::Objective>(runner: optim::Runner<'a, O>, cluster: Option<&'a Cluster>) -> optim::Runner<'a, O> {
    match cluster {
        #[cfg(feature = "mpi")]
        Some(cluster) => runner.mpi(cluster),
        #[cfg(not(feature = "mpi"))]
        Some(cluster) => match *cluster {},
        None => runner,
    }
}

/// Rank 0, once the run returned: ends the other ranks. A lost rank leaves nothing to
/// finalize with: the error (the run's own, if it ended on one) is printed and the job
/// aborted; the run directory holds the last checkpoint.
pub(super) fn finish(cluster: &Cluster, run_error: Option<&optim::OptimError>, run_dir: &Path) {
    #[cfg(feature = "mpi")]
    if let Err(lost) = cluster.finish() {
        eprintln!("error: optimisation: {}", run_error.unwrap_or(&lost));
        eprintln!(
            "the run directory {} keeps its last checkpoint: continue with `optimize --resume {}` (with or without MPI, any rank count)",
            run_dir.display(),
            run_dir.display()
        );
        cluster.abort(1);
    }
    #[cfg(not(feature = "mpi"))]
    {
        let _ = (run_error, run_dir);
        match *cluster {}
    }
}

/// Rank 0: when the launcher ends the job (OpenMPI's `mpirun` sends SIGTERM to every rank,
/// then SIGKILL, once a rank died; its own message names that rank), says where the run
/// stands before exiting. The checkpoint needs no saving: it is replaced atomically after
/// every iteration.
#[cfg(all(feature = "mpi", unix))]
fn termination_note(run_dir: &Path) {
    static NOTE: std::sync::OnceLock<Vec<u8>> = std::sync::OnceLock::new();
    extern "C" fn on_terminate(_: libc::c_int) {
        // Only async-signal-safe calls: write(2) of a prepared text, _exit(2).
        if let Some(note) = NOTE.get() {
            // SAFETY: the pointer and length are those of a live, never-mutated buffer.
            unsafe { libc::write(2, note.as_ptr().cast(), note.len()) };
        }
        // SAFETY: _exit ends the process without running anything else.
        unsafe { libc::_exit(143) }
    }
    let note = format!(
        "\norchestrator (MPI rank 0): the job was ended by the launcher (mpirun does so when a rank dies; its message names the rank); {} keeps its last checkpoint: continue with `optimize --resume {}` (with or without MPI, any rank count)\n",
        run_dir.display(),
        run_dir.display()
    );
    if NOTE.set(note.into_bytes()).is_ok() {
        // SAFETY: the handler calls only async-signal-safe functions.
        unsafe { libc::signal(libc::SIGTERM, on_terminate as extern "C" fn(libc::c_int) as libc::sighandler_t) };
    }
}

#[cfg(all(feature = "mpi", not(unix)))]
fn termination_note(_run_dir: &Path) {}
