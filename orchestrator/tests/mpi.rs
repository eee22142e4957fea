//! `optimize --mpi` under OpenMPI's `mpirun` (the Cargo feature `mpi`; tests/run-all.sh builds
//! it and runs these): on 1, 2 and 3 ranks the same files as the threaded run, byte for byte,
//! with the swarm and with CMA-ES; a run stopped on 2 ranks resumes on 3 or without MPI with the
//! uninterrupted run's files; a rank killed with SIGKILL ends the job naming it, the checkpoint
//! intact, and the resume ends like the uninterrupted run; a stopped (silent) rank is given up
//! after `--mpi-timeout`, naming it; through the FMUs, the same files on 2 ranks, and a rank
//! without the FMUs named. Without the feature only the refusal of `--mpi` is tested.
#![cfg(unix)]

use std::process::Command;

#[cfg(feature = "mpi")]
mod common;

const EXE: &str = env!("CARGO_BIN_EXE_orchestrator");

/// Without the feature, `--mpi` says what to build, with no panic.
#[cfg(not(feature = "mpi"))]
#[test]
fn mpi_in_a_build_without_the_feature_says_what_to_build() {
    let dir = tempfile::tempdir().expect("tempdir");
    let output = Command::new(EXE)
        .args(["optimize", "--in-process", "--quiet", "--particles", "2", "--iterations", "1", "--mpi", "--run-dir"])
        .arg(dir.path().join("run"))
        .output()
        .expect("run orchestrator");
    let stderr = String::from_utf8_lossy(&output.stderr);
    assert_eq!(output.status.code(), Some(1), "{stderr}");
    assert!(stderr.contains("--features mpi") && !stderr.contains("panicked"), "{stderr}");
    assert!(!dir.path().join("run").exists(), "no run directory for a refused run");
}

/// Without the feature, `study --mpi` says what to build, before the study directory exists.
#[cfg(not(feature = "mpi"))]
#[test]
fn study_mpi_in_a_build_without_the_feature_says_what_to_build() {
    let dir = tempfile::tempdir().expect("tempdir");
    std::fs::write(dir.path().join("study.toml"), "[base]\nin-process = true\n[grid]\nseed = [1, 2]\n").expect("write");
    let output = Command::new(EXE)
        .args(["study", "study.toml", "--mpi", "--out-dir", "out"])
        .current_dir(dir.path())
        .output()
        .expect("run orchestrator");
    let stderr = String::from_utf8_lossy(&output.stderr);
    assert_eq!(output.status.code(), Some(1), "{stderr}");
    assert!(stderr.contains("--features mpi") && !stderr.contains("panicked"), "{stderr}");
    assert!(!dir.path().join("out").exists(), "no study directory for a refused study");
}

#[cfg(feature = "mpi")]
mod with_mpi {
    use super::*;
    use std::fs;
    use std::path::{Path, PathBuf};
    use std::process::{Child, Output, Stdio};
    use std::time::{Duration, Instant};

    fn check(output: &Output, what: &str) {
        assert!(
            output.status.success(),
            "{what}: {}\n{}",
            String::from_utf8_lossy(&output.stdout),
            String::from_utf8_lossy(&output.stderr)
        );
    }

    /// The small walking problem of every test: short runs, in process.
    const PROBLEM: [&str; 7] = ["optimize", "--in-process", "--quiet", "--stop-time", "1.5", "--seed", "5"];
    /// A swarm of 6 for 12 iterations.
    const PSO: [&str; 4] = ["--particles", "6", "--iterations", "12"];
    /// A longer swarm, for the runs stopped in the middle: long enough (a second or two here)
    /// that the signal, sent from this process after a checkpoint, lands well before the end on
    /// a loaded machine.
    const LONG: [&str; 4] = ["--particles", "6", "--iterations", "150"];
    /// CMA-ES: 12 generations of 6.
    const CMAES: [&str; 6] = ["--optimizer", "cmaes", "--population", "6", "--evaluations", "72"];
    /// The files a run leaves that must not depend on how it was evaluated.
    const FILES: [&str; 5] = ["history.csv", "best.json", "checkpoint.json", "best/params.json", "best/summary.json"];

    /// `orchestrator optimize` on threads, without MPI.
    fn threaded(run_dir: &Path, optimiser: &[&str], threads: &str) -> Command {
        let mut command = Command::new(EXE);
        command.args(PROBLEM).args(optimiser).args(["--threads", threads, "--run-dir"]).arg(run_dir);
        command
    }

    /// `mpirun -n ranks orchestrator … --mpi` with `args`.
    fn mpirun(ranks: usize, args: &[&str]) -> Command {
        assert!(
            std::env::split_paths(&std::env::var_os("PATH").unwrap_or_default()).any(|d| d.join("mpirun").is_file()),
            "mpirun is not on PATH: install OpenMPI (apt-get install openmpi-bin libopenmpi-dev), as tests/run-all.sh does"
        );
        let mut command = Command::new("mpirun");
        command
            .args(["--oversubscribe", "--allow-run-as-root", "-n", &ranks.to_string(), EXE])
            .args(args)
            .arg("--mpi")
            .stdin(Stdio::null());
        command
    }

    /// A fresh run of `optimiser` on `ranks` ranks of `threads` threads each.
    fn on_ranks(ranks: usize, run_dir: &Path, optimiser: &[&str], threads: &str) -> Command {
        let mut args: Vec<&str> = PROBLEM.to_vec();
        args.extend_from_slice(optimiser);
        args.extend_from_slice(&["--threads", threads, "--run-dir"]);
        let dir = run_dir.to_str().expect("a UTF-8 path");
        args.push(dir);
        mpirun(ranks, &args)
    }

    fn assert_same_files(reference: &Path, other: &Path, how: &str) {
        for file in FILES {
            let read = |dir: &Path| fs::read(dir.join(file)).unwrap_or_else(|e| panic!("{}: {e} ({how})", dir.join(file).display()));
            assert!(read(reference) == read(other), "{file} differs from the threaded run's ({how})");
        }
    }

    /// Completed iterations in the checkpoint (`None` while there is none; it is replaced
    /// atomically, so never seen half-written).
    fn checkpoint_iteration(dir: &Path) -> Option<u64> {
        let text = fs::read_to_string(dir.join("checkpoint.json")).ok()?;
        let value: serde_json::Value = serde_json::from_str(&text).ok()?;
        value["history"].as_array().map(|h| h.len() as u64)
    }

    /// Starts `command` (a run in `dir`) and returns it once `iterations` are checkpointed.
    fn start_and_wait_for_checkpoint(mut command: Command, dir: &Path, iterations: u64) -> Child {
        let mut child = command.stdout(Stdio::piped()).stderr(Stdio::piped()).spawn().expect("start mpirun");
        let deadline = Instant::now() + Duration::from_secs(120);
        loop {
            assert!(child.try_wait().expect("poll").is_none(), "the run finished before it could be stopped");
            assert!(Instant::now() < deadline, "the run made no progress");
            if checkpoint_iteration(dir).is_some_and(|done| done >= iterations) {
                return child;
            }
            std::thread::sleep(Duration::from_millis(2));
        }
    }

    /// The pid of MPI rank `rank` among mpirun's children (OpenMPI gives each its rank in
    /// `OMPI_COMM_WORLD_RANK`), if it is there.
    fn find_rank(mpirun: u32, rank: usize) -> Option<u32> {
        let wanted = format!("OMPI_COMM_WORLD_RANK={rank}");
        for entry in fs::read_dir("/proc").expect("/proc").flatten() {
            let Some(pid) = entry.file_name().to_str().and_then(|n| n.parse::<u32>().ok()) else { continue };
            let Ok(stat) = fs::read_to_string(format!("/proc/{pid}/stat")) else { continue };
            // "pid (comm) state ppid …": the fields after the last ')'.
            let ppid = stat.rsplit_once(')').and_then(|(_, rest)| rest.split_whitespace().nth(1)?.parse::<u32>().ok());
            if ppid != Some(mpirun) {
                continue;
            }
            let environ = fs::read(format!("/proc/{pid}/environ")).unwrap_or_default();
            if environ.split(|&b| b == 0).any(|v| v == wanted.as_bytes()) {
                return Some(pid);
            }
        }
        None
    }

    /// [`find_rank`], waiting for the rank to start.
    fn rank_pid(mpirun: u32, rank: usize) -> u32 {
        let deadline = Instant::now() + Duration::from_secs(30);
        loop {
            if let Some(pid) = find_rank(mpirun, rank) {
                return pid;
            }
            assert!(Instant::now() < deadline, "no process of rank {rank} under mpirun {mpirun}");
            std::thread::sleep(Duration::from_millis(10));
        }
    }

    fn signal(pid: u32, name: &str) {
        let sent = Command::new("kill").args([&format!("-{name}"), &pid.to_string()]).status().expect("kill");
        assert!(sent.success(), "kill -{name} {pid}");
    }

    /// Waits for `child` (mpirun) to end, at most `limit`: the job must never hang (if it does,
    /// its ranks are killed and the test fails with what it printed).
    fn wait_with_limit(mut child: Child, limit: Duration, what: &str) -> Output {
        let deadline = Instant::now() + limit;
        while child.try_wait().expect("poll").is_none() {
            if Instant::now() > deadline {
                for rank in 0..8 {
                    if let Some(pid) = find_rank(child.id(), rank) {
                        let _ = Command::new("kill").args(["-KILL", &pid.to_string()]).status();
                    }
                }
                let _ = child.kill();
                let output = child.wait_with_output().expect("output");
                panic!("{what}: the job still ran after {limit:?}; it printed:\n{}", String::from_utf8_lossy(&output.stderr));
            }
            std::thread::sleep(Duration::from_millis(20));
        }
        child.wait_with_output().expect("output")
    }

    /// Resumes the run in `dir` with `command` (its `--resume` given by the caller).
    fn resume(mut command: Command, how: &str) {
        check(&command.output().expect("resume"), how);
    }

    fn resume_args(dir: &Path) -> Vec<String> {
        ["optimize", "--quiet", "--threads", "1", "--resume"]
            .iter()
            .map(|s| s.to_string())
            .chain([dir.to_str().expect("a UTF-8 path").to_string()])
            .collect()
    }

    fn same_as_threaded(optimiser: &[&str]) {
        let tmp = tempfile::tempdir().expect("tempdir");
        let reference = tmp.path().join("threads");
        check(&threaded(&reference, optimiser, "2").output().expect("run"), "threaded run");
        // Rank counts and threads per rank: (ranks, threads).
        for (ranks, threads) in [(1, "2"), (2, "1"), (3, "2")] {
            let dir = tmp.path().join(format!("ranks-{ranks}"));
            check(&on_ranks(ranks, &dir, optimiser, threads).output().expect("mpirun"), &format!("{ranks} ranks"));
            assert_same_files(&reference, &dir, &format!("{ranks} ranks of {threads} threads"));
        }
    }

    #[test]
    fn pso_on_1_2_3_ranks_gives_the_threaded_runs_files() {
        same_as_threaded(&PSO);
    }

    #[test]
    fn cmaes_on_1_2_3_ranks_gives_the_threaded_runs_files() {
        same_as_threaded(&CMAES);
    }

    /// Started on 2 ranks and killed (SIGKILL to rank 0: mpirun ends the job) after two
    /// iterations, resumed on 3 ranks, and again without MPI: the uninterrupted run's files.
    #[test]
    fn a_run_stopped_on_2_ranks_resumes_on_3_ranks_or_without_mpi() {
        let tmp = tempfile::tempdir().expect("tempdir");
        let optimiser = LONG;
        let reference = tmp.path().join("threads");
        check(&threaded(&reference, &optimiser, "2").output().expect("run"), "threaded run");
        let total = checkpoint_iteration(&reference).expect("a checkpoint");
        for resumed_on in [Some(3), None] {
            let dir = tmp.path().join(format!("stopped-{resumed_on:?}"));
            let child = start_and_wait_for_checkpoint(on_ranks(2, &dir, &optimiser, "1"), &dir, 2);
            signal(rank_pid(child.id(), 0), "KILL");
            let output = wait_with_limit(child, Duration::from_secs(60), "rank 0 killed");
            assert!(!output.status.success(), "the killed job must fail");
            let at = checkpoint_iteration(&dir).expect("a checkpoint");
            assert!(at < total, "stopped after the last iteration ({at} of {total})");
            let args = resume_args(&dir);
            let args: Vec<&str> = args.iter().map(String::as_str).collect();
            let how = match resumed_on {
                Some(ranks) => {
                    resume(mpirun(ranks, &args), &format!("resumed on {ranks} ranks from iteration {at}"));
                    format!("stopped at {at} on 2 ranks, resumed on {ranks}")
                }
                None => {
                    let mut command = Command::new(EXE);
                    command.args(&args);
                    resume(command, &format!("resumed without MPI from iteration {at}"));
                    format!("stopped at {at} on 2 ranks, resumed without MPI")
                }
            };
            assert_same_files(&reference, &dir, &how);
        }
    }

    /// A CMA-ES run started without MPI and killed resumes on 2 ranks with the same result.
    #[test]
    fn a_threaded_cmaes_run_resumes_on_2_ranks() {
        let tmp = tempfile::tempdir().expect("tempdir");
        let optimiser = ["--optimizer", "cmaes", "--population", "6", "--evaluations", "240"];
        let reference = tmp.path().join("threads");
        check(&threaded(&reference, &optimiser, "2").output().expect("run"), "threaded run");
        let total = checkpoint_iteration(&reference).expect("a checkpoint");
        let dir = tmp.path().join("killed");
        let mut child = start_and_wait_for_checkpoint(threaded(&dir, &optimiser, "2"), &dir, 1);
        child.kill().expect("SIGKILL");
        child.wait().expect("reap");
        let at = checkpoint_iteration(&dir).expect("a checkpoint");
        assert!(at < total, "killed after the last generation ({at} of {total})");
        let args = resume_args(&dir);
        let args: Vec<&str> = args.iter().map(String::as_str).collect();
        resume(mpirun(2, &args), "resumed on 2 ranks");
        assert_same_files(&reference, &dir, &format!("CMA-ES killed at generation {at} without MPI, resumed on 2 ranks"));
    }

    /// A rank killed with SIGKILL mid-run: mpirun ends the job (within seconds, no hang) with a
    /// message naming the rank, rank 0 says where the run stands, the checkpoint is intact,
    /// and the resume (on 2 ranks) ends with the uninterrupted run's files.
    #[test]
    fn a_killed_rank_ends_the_run_naming_it_and_the_resume_completes_it() {
        let tmp = tempfile::tempdir().expect("tempdir");
        let optimiser = LONG;
        let reference = tmp.path().join("threads");
        check(&threaded(&reference, &optimiser, "2").output().expect("run"), "threaded run");
        let total = checkpoint_iteration(&reference).expect("a checkpoint");
        let dir = tmp.path().join("killed");
        let child = start_and_wait_for_checkpoint(on_ranks(3, &dir, &optimiser, "1"), &dir, 1);
        signal(rank_pid(child.id(), 2), "KILL");
        let output = wait_with_limit(child, Duration::from_secs(60), "rank 2 killed");
        let stderr = String::from_utf8_lossy(&output.stderr);
        assert!(!output.status.success(), "{stderr}");
        assert!(stderr.contains("rank 2") && stderr.contains("signal 9"), "the message must name the rank: {stderr}");
        assert!(stderr.contains("keeps its last checkpoint") && stderr.contains("--resume"), "rank 0's note: {stderr}");
        assert!(!stderr.contains("panicked"), "{stderr}");
        let at = checkpoint_iteration(&dir).expect("an intact checkpoint");
        assert!(at < total, "killed after the last iteration ({at} of {total})");
        assert!(!dir.join("best").exists(), "the killed run must not have finished");
        let args = resume_args(&dir);
        let args: Vec<&str> = args.iter().map(String::as_str).collect();
        resume(mpirun(2, &args), "resumed on 2 ranks");
        assert_same_files(&reference, &dir, &format!("rank 2 killed at iteration {at}, resumed on 2 ranks"));
    }

    /// A rank that stops answering (SIGSTOP: alive to mpirun, silent to rank 0) is given up after
    /// `--mpi-timeout`: rank 0 ends the run naming it and aborts the job; the checkpoint is intact.
    #[test]
    fn a_silent_rank_is_given_up_after_the_timeout_naming_it() {
        let tmp = tempfile::tempdir().expect("tempdir");
        let dir = tmp.path().join("silent");
        let mut args: Vec<&str> = PROBLEM.to_vec();
        // Never completed: the run waits for the stopped rank from the moment it stops.
        args.extend_from_slice(&["--particles", "6", "--iterations", "1000", "--threads", "1", "--mpi-timeout", "3", "--run-dir"]);
        args.push(dir.to_str().expect("a UTF-8 path"));
        let child = start_and_wait_for_checkpoint(mpirun(2, &args), &dir, 1);
        let silent = rank_pid(child.id(), 1);
        signal(silent, "STOP");
        let started = Instant::now();
        let output = wait_with_limit(child, Duration::from_secs(60), "rank 1 stopped");
        // mpirun's abort kills the stopped rank too; a leftover must not outlive the test.
        let _ = Command::new("kill").args(["-KILL", &silent.to_string()]).stderr(Stdio::null()).status();
        let stderr = String::from_utf8_lossy(&output.stderr);
        assert!(!output.status.success(), "{stderr}");
        // The seconds: the timeout, or a little more when the watchdog had to step in.
        assert!(stderr.contains("MPI rank 1") && stderr.contains("sent nothing for "), "{stderr}");
        assert!(stderr.contains("keeps its last checkpoint"), "{stderr}");
        assert!(started.elapsed() >= Duration::from_secs(3), "given up before the timeout");
        assert!(checkpoint_iteration(&dir).is_some(), "an intact checkpoint");
        assert!(!dir.join("best").exists(), "the run must not have finished");
    }

    /// Through the FMUs (each rank instantiates its own): 2 ranks give the threaded run's files.
    #[test]
    fn through_the_fmus_2_ranks_give_the_threaded_runs_files() {
        let fmus = common::fmu_dir();
        let fmus = fmus.to_str().expect("a UTF-8 path");
        let tmp = tempfile::tempdir().expect("tempdir");
        let run = |dir: &Path, mpi: bool| {
            let dir_arg = dir.to_str().expect("a UTF-8 path");
            let args = ["optimize", "--quiet", "--fmu-dir", fmus, "--stop-time", "0.3", "--seed", "3", "--particles", "4", "--iterations", "2", "--threads", "1", "--run-dir", dir_arg];
            let mut command = if mpi {
                mpirun(2, &args)
            } else {
                let mut command = Command::new(EXE);
                command.args(args);
                command
            };
            check(&command.output().expect("run"), if mpi { "2 ranks" } else { "threads" });
        };
        let (reference, ranks) = (tmp.path().join("threads"), tmp.path().join("ranks"));
        run(&reference, false);
        run(&ranks, true);
        assert_same_files(&reference, &ranks, "through the FMUs, 2 ranks");
    }

    /// A rank that cannot build its workers (here: the FMUs, given by a relative `--fmu-dir`,
    /// are not where it runs) ends the run with an error naming it, the other ranks shut down.
    #[test]
    fn a_rank_without_the_fmus_ends_the_run_naming_it() {
        let tmp = tempfile::tempdir().expect("tempdir");
        let (here, elsewhere) = (tmp.path().join("here"), tmp.path().join("elsewhere"));
        fs::create_dir_all(&here).expect("mkdir");
        fs::create_dir_all(&elsewhere).expect("mkdir");
        std::os::unix::fs::symlink(common::fmu_dir(), here.join("fmu")).expect("symlink");
        let run_dir = tmp.path().join("run");
        let run_dir = run_dir.to_str().expect("a UTF-8 path");
        let args = ["optimize", "--quiet", "--fmu-dir", "fmu", "--particles", "2", "--iterations", "1", "--stop-time", "0.3", "--mpi", "--run-dir", run_dir];
        // MPMD: rank 0 where the FMUs are, rank 1 where they are not.
        let output = Command::new("mpirun")
            .args(["--oversubscribe", "--allow-run-as-root", "-n", "1", "-wdir"])
            .arg(&here)
            .arg(EXE)
            .args(args)
            .args([":", "-n", "1", "-wdir"])
            .arg(&elsewhere)
            .arg(EXE)
            .args(args)
            .stdin(Stdio::null())
            .output()
            .expect("mpirun");
        let stderr = String::from_utf8_lossy(&output.stderr);
        assert!(!output.status.success(), "{stderr}");
        assert!(stderr.contains("MPI rank 1 cannot evaluate") && stderr.contains("fmu/body.fmu"), "{stderr}");
        assert!(!stderr.contains("panicked"), "{stderr}");
    }

    /// The study of tests/study.rs with twice the seeds and longer runs: eight runs of about a
    /// second here, so that the job can be ended with runs still to do.
    const STUDY: &str = "[base]\nparticles = 4\niterations = 40\nin-process = true\nstop-time = 1.5\n\n[grid]\nseed = [1, 2, 3, 4]\n\"body.exo.thigh.mass\" = [0, 2.5]\n";
    const STUDY_RUNS: [&str; 8] = [
        "body.exo.thigh.mass=0_seed=1",
        "body.exo.thigh.mass=0_seed=2",
        "body.exo.thigh.mass=0_seed=3",
        "body.exo.thigh.mass=0_seed=4",
        "body.exo.thigh.mass=2.5_seed=1",
        "body.exo.thigh.mass=2.5_seed=2",
        "body.exo.thigh.mass=2.5_seed=3",
        "body.exo.thigh.mass=2.5_seed=4",
    ];
    const STUDY_FILES: [&str; 4] = ["best.json", "history.csv", "checkpoint.json", "best/params.json"];

    /// `orchestrator study study.toml --threads 1 --out-dir OUT` in `dir`, on `ranks` ranks
    /// (`--mpi`) or without MPI.
    fn study(dir: &Path, out: &str, ranks: Option<usize>) -> Command {
        let args = ["study", "study.toml", "--threads", "1", "--out-dir", out];
        let mut command = match ranks {
            Some(ranks) => mpirun(ranks, &args),
            None => {
                let mut command = Command::new(EXE);
                command.args(args);
                command
            }
        };
        command.current_dir(dir);
        command
    }

    fn assert_same_study(dir: &Path, reference: &str, other: &str) {
        for run in STUDY_RUNS {
            for file in STUDY_FILES {
                let read = |out: &str| {
                    let path = dir.join(out).join("runs").join(run).join(file);
                    fs::read(&path).unwrap_or_else(|e| panic!("{}: {e}", path.display()))
                };
                assert!(read(reference) == read(other), "{run}/{file}: {other} differs from {reference}");
            }
        }
        let table = |out: &str| fs::read_to_string(dir.join(out).join("study.csv")).expect("study.csv");
        assert_eq!(table(reference), table(other));
    }

    /// A study on 2 ranks (whole runs on each) gives the plain study's files, byte for byte.
    #[test]
    fn a_study_on_2_ranks_gives_the_plain_studys_files() {
        let tmp = tempfile::tempdir().expect("tempdir");
        fs::write(tmp.path().join("study.toml"), STUDY).expect("write");
        check(&study(tmp.path(), "plain", None).output().expect("study"), "plain study");
        let output = study(tmp.path(), "ranks", Some(2)).output().expect("study --mpi");
        check(&output, "study on 2 ranks");
        let stdout = String::from_utf8_lossy(&output.stdout);
        assert!(stdout.contains("on rank 1") && stdout.contains("on rank 0"), "both ranks run runs: {stdout}");
        assert!(stdout.contains("8 of 8 runs finished"), "{stdout}");
        assert_same_study(tmp.path(), "plain", "ranks");
        assert!(fs::metadata(tmp.path().join("ranks/study.png")).expect("study.png").len() > 5_000);
    }

    /// A study on groups of ranks (`--ranks-per-run 2` on 4 ranks: rank 0 hands out the runs,
    /// ranks 1-2 and rank 3 run them, each run's evaluations over its group) gives the plain
    /// study's files, byte for byte.
    #[test]
    fn a_study_on_groups_of_ranks_gives_the_plain_studys_files() {
        let tmp = tempfile::tempdir().expect("tempdir");
        fs::write(tmp.path().join("study.toml"), STUDY).expect("write");
        check(&study(tmp.path(), "plain", None).output().expect("study"), "plain study");
        let mut command = study(tmp.path(), "groups", Some(4));
        command.args(["--ranks-per-run", "2"]);
        let output = command.output().expect("study --mpi --ranks-per-run 2");
        check(&output, "study on groups of 2 of 4 ranks");
        let stdout = String::from_utf8_lossy(&output.stdout);
        assert!(stdout.contains("2 groups of up to 2 ranks"), "{stdout}");
        assert!(stdout.contains("on ranks 1-2") && stdout.contains("on rank 3"), "both groups run runs: {stdout}");
        assert!(stdout.contains("8 of 8 runs finished"), "{stdout}");
        assert_same_study(tmp.path(), "plain", "groups");
    }

    /// A study on 2 ranks whose job is ended once a run has finished (the others unfinished or
    /// not started) completes when started again on 2 ranks, with the plain study's files.
    #[test]
    fn a_study_ended_half_way_on_2_ranks_completes_when_started_again() {
        let tmp = tempfile::tempdir().expect("tempdir");
        fs::write(tmp.path().join("study.toml"), STUDY).expect("write");
        check(&study(tmp.path(), "plain", None).output().expect("study"), "plain study");
        let mut command = study(tmp.path(), "cut", Some(2));
        let child = command.stdout(Stdio::piped()).stderr(Stdio::piped()).spawn().expect("start mpirun");
        let runs = tmp.path().join("cut/runs");
        let deadline = Instant::now() + Duration::from_secs(120);
        while !STUDY_RUNS.iter().any(|run| runs.join(run).join("best/summary.json").is_file()) {
            assert!(Instant::now() < deadline, "no run of the study finished");
            std::thread::sleep(Duration::from_millis(2));
        }
        // mpirun passes SIGTERM to the ranks and ends the job.
        signal(child.id(), "TERM");
        wait_with_limit(child, Duration::from_secs(60), "the study ended by SIGTERM");
        let finished = STUDY_RUNS.iter().filter(|run| runs.join(run).join("best/summary.json").is_file()).count();
        assert!(finished < STUDY_RUNS.len(), "the study ended before it could be cut");
        let output = study(tmp.path(), "cut", Some(2)).output().expect("study --mpi again");
        check(&output, "the study started again on 2 ranks");
        let stdout = String::from_utf8_lossy(&output.stdout);
        assert!(stdout.contains("finished before, skipped"), "{stdout}");
        assert_same_study(tmp.path(), "plain", "cut");
    }

    /// Two working directories with the same short study of 4 runs, whose `fmu-dir = "fmu"` is
    /// there in `here` and not in `elsewhere`: a rank started in `elsewhere` cannot evaluate.
    fn fmus_here_not_elsewhere() -> (tempfile::TempDir, PathBuf, PathBuf) {
        let tmp = tempfile::tempdir().expect("tempdir");
        let (here, elsewhere) = (tmp.path().join("here"), tmp.path().join("elsewhere"));
        let text = "[base]\nfmu-dir = \"fmu\"\nparticles = 2\niterations = 2\nstop-time = 0.3\n\n[grid]\nseed = [1, 2, 3, 4]\n";
        for dir in [&here, &elsewhere] {
            fs::create_dir_all(dir).expect("mkdir");
            fs::write(dir.join("study.toml"), text).expect("write");
        }
        std::os::unix::fs::symlink(common::fmu_dir(), here.join("fmu")).expect("symlink");
        (tmp, here, elsewhere)
    }

    /// A rank whose run fails (here: the FMUs, given by a relative `fmu-dir`, are not where it
    /// runs) runs no further run; the others take its share, the study names the failed run,
    /// and a start without MPI completes it.
    #[test]
    fn a_rank_whose_run_fails_runs_no_more_and_the_others_finish_the_study() {
        let (tmp, here, elsewhere) = fmus_here_not_elsewhere();
        let out = tmp.path().join("out");
        let out = out.to_str().expect("a UTF-8 path");
        let args = ["study", "study.toml", "--threads", "1", "--mpi", "--out-dir", out];
        // MPMD: rank 0 where the FMUs are, rank 1 where they are not.
        let output = Command::new("mpirun")
            .args(["--oversubscribe", "--allow-run-as-root", "-n", "1", "-wdir"])
            .arg(&here)
            .arg(EXE)
            .args(args)
            .args([":", "-n", "1", "-wdir"])
            .arg(&elsewhere)
            .arg(EXE)
            .args(args)
            .stdin(Stdio::null())
            .output()
            .expect("mpirun");
        let (stdout, stderr) = (String::from_utf8_lossy(&output.stdout), String::from_utf8_lossy(&output.stderr));
        assert!(!output.status.success(), "{stdout}\n{stderr}");
        assert!(stderr.contains("no further run of this study goes to MPI rank 1") && stderr.contains("1 of 4 runs failed"), "{stderr}");
        assert!(stdout.contains("3 of 4 runs finished"), "{stdout}");
        assert!(!stderr.contains("panicked"), "{stderr}");
        let again = Command::new(EXE).args(["study", "study.toml", "--threads", "1", "--out-dir", out]).current_dir(&here).output().expect("study");
        check(&again, "the study started again without MPI");
        assert!(String::from_utf8_lossy(&again.stdout).contains("4 of 4 runs finished"));
    }

    /// A rank that stops answering in the middle of a study's run (SIGSTOP) is given up after
    /// `--mpi-timeout`: its run stays unfinished, rank 0 finishes the others, the job ends with
    /// an error naming the rank; started again, the study ends as the plain one.
    #[test]
    fn a_silent_rank_in_a_study_is_given_up_and_the_restart_completes_it() {
        let tmp = tempfile::tempdir().expect("tempdir");
        fs::write(tmp.path().join("study.toml"), STUDY).expect("write");
        check(&study(tmp.path(), "plain", None).output().expect("study"), "plain study");
        let mut command = study(tmp.path(), "silent", Some(2));
        command.args(["--mpi-timeout", "3"]).stdout(Stdio::piped()).stderr(Stdio::piped());
        let child = command.spawn().expect("mpirun");
        // Both ranks hold a run once two runs have started.
        let deadline = Instant::now() + Duration::from_secs(60);
        let started = || STUDY_RUNS.iter().filter(|r| tmp.path().join("silent/runs").join(r).join("config.json").is_file()).count();
        while started() < 2 {
            assert!(Instant::now() < deadline, "two runs never started");
            std::thread::sleep(Duration::from_millis(5));
        }
        let silent = rank_pid(child.id(), 1);
        signal(silent, "STOP");
        let output = wait_with_limit(child, Duration::from_secs(120), "rank 1 stopped in a study");
        let _ = Command::new("kill").args(["-KILL", &silent.to_string()]).stderr(Stdio::null()).status();
        let stderr = String::from_utf8_lossy(&output.stderr);
        assert!(!output.status.success(), "{stderr}");
        assert!(stderr.contains("MPI rank 1 sent nothing for 3 s while running it"), "{stderr}");
        assert!(stderr.contains("start again to resume it") && !stderr.contains("panicked"), "{stderr}");
        let table = fs::read_to_string(tmp.path().join("silent/study.csv")).expect("study.csv");
        assert!(table.lines().filter(|l| l.contains(",finished,")).count() >= 6, "rank 0 finished the others: {table}");
        let again = study(tmp.path(), "silent", None).output().expect("study again");
        check(&again, "the study started again without MPI");
        assert_same_study(tmp.path(), "plain", "silent");
    }

    /// A group whose member cannot evaluate (the FMUs, given by a relative `fmu-dir`, are not
    /// where world rank 2 runs) fails its run naming that rank as mpirun numbers it, runs no
    /// further run, and the other group finishes the study.
    #[test]
    fn a_group_with_a_failing_rank_runs_no_more_and_the_other_group_finishes() {
        let (tmp, here, elsewhere) = fmus_here_not_elsewhere();
        let out = tmp.path().join("out");
        let out = out.to_str().expect("a UTF-8 path");
        let args = ["study", "study.toml", "--threads", "1", "--mpi", "--ranks-per-run", "2", "--out-dir", out];
        // MPMD: ranks 0, 1 and 3 where the FMUs are, rank 2 where they are not; groups 1-2 and 3.
        let mut command = Command::new("mpirun");
        command.args(["--oversubscribe", "--allow-run-as-root"]);
        for (count, dir) in [(2, &here), (1, &elsewhere), (1, &here)] {
            if count != 2 {
                command.arg(":");
            }
            command.args(["-n", &count.to_string(), "-wdir"]).arg(dir).arg(EXE).args(args);
        }
        let child = command.stdin(Stdio::null()).stdout(Stdio::piped()).stderr(Stdio::piped()).spawn().expect("mpirun");
        let output = wait_with_limit(child, Duration::from_secs(120), "the study with a failing group");
        let (stdout, stderr) = (String::from_utf8_lossy(&output.stdout), String::from_utf8_lossy(&output.stderr));
        assert!(!output.status.success(), "{stdout}\n{stderr}");
        assert!(stderr.contains("MPI rank 2") && stderr.contains("no further run of this study goes to MPI ranks 1-2"), "{stderr}");
        assert!(stderr.contains("1 of 4 runs failed") && stdout.contains("3 of 4 runs finished"), "{stdout}\n{stderr}");
        assert!(!stderr.contains("panicked"), "{stderr}");
    }

    /// `study --mpi` without a launcher is refused as `optimize --mpi` is, writing nothing.
    #[test]
    fn study_mpi_without_mpirun_says_how_to_start_it() {
        let dir = tempfile::tempdir().expect("tempdir");
        fs::write(dir.path().join("study.toml"), STUDY).expect("write");
        let mut command = Command::new(EXE);
        command.args(["study", "study.toml", "--mpi", "--out-dir", "out"]).current_dir(dir.path());
        for variable in ["OMPI_COMM_WORLD_SIZE", "PMIX_RANK", "PMI_RANK", "PMI_SIZE"] {
            command.env_remove(variable);
        }
        let output = command.output().expect("run orchestrator");
        let stderr = String::from_utf8_lossy(&output.stderr);
        assert_eq!(output.status.code(), Some(1), "{stderr}");
        assert!(stderr.contains("mpirun -n N") && !stderr.contains("panicked"), "{stderr}");
        assert!(!dir.path().join("out").exists(), "no study directory for a refused study");
        for (option, needle) in [("--ranks-per-run=0", "a run needs at least one rank"), ("--mpi-timeout=-1", "a positive number of seconds")] {
            let output = Command::new(EXE)
                .args(["study", "study.toml", "--mpi", option, "--out-dir", "out"])
                .current_dir(dir.path())
                .output()
                .expect("run orchestrator");
            let stderr = String::from_utf8_lossy(&output.stderr);
            assert!(output.status.code() == Some(1) && stderr.contains(needle), "{option}: {stderr}");
            assert!(!dir.path().join("out").exists(), "{option}: wrote something");
        }
    }

    /// `--mpi` without a launcher is refused with what to run, before any run directory exists.
    #[test]
    fn mpi_without_mpirun_says_how_to_start_it() {
        let dir = tempfile::tempdir().expect("tempdir");
        let mut command = Command::new(EXE);
        command.args(PROBLEM).args(PSO).arg("--mpi").arg("--run-dir").arg(dir.path().join("run"));
        for variable in ["OMPI_COMM_WORLD_SIZE", "PMIX_RANK", "PMI_RANK", "PMI_SIZE"] {
            command.env_remove(variable);
        }
        let output = command.output().expect("run orchestrator");
        let stderr = String::from_utf8_lossy(&output.stderr);
        assert_eq!(output.status.code(), Some(1), "{stderr}");
        assert!(stderr.contains("mpirun -n N") && !stderr.contains("panicked"), "{stderr}");
        assert!(!dir.path().join("run").exists(), "no run directory for a refused run");
    }
}
