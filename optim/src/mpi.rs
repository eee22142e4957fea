//! Evaluation over MPI ranks (Cargo feature `mpi`, the `mpi` crate over the system's MPI).
//!
//! Rank 0 runs the optimiser ([`crate::Runner::mpi`]); every other rank runs
//! [`Cluster::serve`], a pool of its own worker threads, each with its own
//! [`Objective::Worker`] (FMU instances are not `Send`, so nothing but positions and
//! evaluations crosses a process). A batch is claimed from one counter in longest-first order
//! (see [`crate::evaluator`]) by rank 0's threads and, through rank 0's calling thread, by the
//! other ranks, which hold at most one candidate per thread; a rank gets the next candidate
//! when it returns one. Results are placed by particle index, so the run is bit for bit the
//! threaded run's, for any rank and thread count.
//!
//! Only the thread that initialised MPI calls it (`MPI_THREAD_FUNNELED`); it polls
//! (`MPI_Improbe`) with short sleeps instead of blocking in MPI, whose blocking calls spin a
//! core that the evaluations need, and sends buffered (`MPI_Bsend`), so that no send waits
//! for its receiver.
//!
//! A dead rank: OpenMPI's `mpirun` aborts the whole job when a rank dies (tested: a rank
//! killed with SIGKILL, then SIGTERM to the others within a second, SIGKILL after); its
//! message names the rank. The run directory's files are replaced atomically, so the last
//! checkpoint is intact and `--resume` continues from it. Where the launcher does not abort,
//! rank 0 finds the rank silent: a rank that holds candidates sends a heartbeat every
//! [`HEARTBEAT`], and one not heard from for the cluster's timeout ends the run with
//! [`OptimError::MpiRank`] naming it; the caller must then [`Cluster::abort`] (a finalize
//! would wait for the lost rank). A call into MPI itself may not return while a rank is stuck
//! half-way through a message (shared memory); a watchdog thread on rank 0 then ends the
//! process after the same timeout, naming the rank silent longest.
//!
//! Messages (tags below) are byte strings: integers and `f64` bit patterns, little endian.

use std::cell::{Cell, RefCell};
use std::collections::VecDeque;
use std::sync::atomic::{AtomicBool, Ordering};
use std::sync::mpsc::{self, RecvTimeoutError, TryRecvError};
use std::sync::{Arc, Mutex, PoisonError};
use std::time::{Duration, Instant};

use mpi::point_to_point::MatchedReceiveVec;
use mpi::topology::SimpleCommunicator;
use mpi::traits::*;
use mpi::Tag;

use crate::error::{OptimError, Result};
use crate::evaluator::{create_worker, panic_message, Batch, BatchOutcome, Collector, Reply, Schedule, ThreadPool};
use crate::objective::{Evaluation, Objective};

/// How often a rank holding candidates reports that it is alive.
pub const HEARTBEAT: Duration = Duration::from_secs(1);

/// The default of how long rank 0 waits for a word from a rank that holds candidates.
pub const DEFAULT_TIMEOUT: Duration = Duration::from_secs(60);

/// Environment variables by which a process knows it was started by an MPI launcher:
/// OpenMPI's mpirun, PMIx (OpenMPI, Slurm), PMI (MPICH's Hydra, Slurm's srun).
const LAUNCHER_VARIABLES: [&str; 4] = ["OMPI_COMM_WORLD_SIZE", "PMIX_RANK", "PMI_RANK", "PMI_SIZE"];

/// Worker → rank 0: the rank's workers exist (or why not).
const READY: Tag = 1;
/// Rank 0 → worker: evaluate one candidate.
const TASK: Tag = 2;
/// Worker → rank 0: one evaluation.
const RESULT: Tag = 3;
/// Worker → rank 0: an evaluation panicked.
const PANIC: Tag = 4;
/// Worker → rank 0: still evaluating.
const ALIVE: Tag = 5;
/// Rank 0 → worker: no more candidates; end once the evaluations under way are done.
const SHUTDOWN: Tag = 6;
/// Worker → rank 0: the last message of the rank.
const BYE: Tag = 7;
/// Rank → rank 0 ([`Cluster::share_jobs`]): the next job, please (with the previous job's end).
const JOB_REQUEST: Tag = 8;
/// Rank 0 → rank: run this job.
const JOB: Tag = 9;
/// Rank 0 → rank: no more jobs.
const NO_JOB: Tag = 10;

/// The buffer of the buffered sends. A rank has at most one candidate per thread, one result
/// per thread and a heartbeat a second under way, so 16 MiB holds some 20,000 messages of a
/// 72-parameter problem (a message: 8 bytes a value, MPI's overhead of about 100 bytes).
const SEND_BUFFER: usize = 16 << 20;

/// The shortest and longest sleep of a polling loop with nothing to do: short while messages
/// come (an evaluation takes milliseconds at least), longer when idle (a poll costs a few µs).
const POLL_MIN: Duration = Duration::from_micros(20);
const POLL_MAX: Duration = Duration::from_millis(1);

/// MPI's world as this process sees it: initialised on creation, finalised on drop.
pub struct Cluster {
    world: SimpleCommunicator,
    timeout: Duration,
    /// When each rank was last heard from, for rank 0's MPI thread and its watchdog.
    watch: Arc<Watch>,
    /// Rank 0's view of each rank (index = rank; entry 0 unused).
    ranks: RefCell<Vec<RankState>>,
    /// Rank 0 has shut the other ranks down.
    finished: Cell<bool>,
    stats: Cell<MasterStats>,
    /// The world rank of this cluster's rank 0 (a group's ranks are consecutive world ranks),
    /// so that messages name ranks as `mpirun` numbers them.
    first_rank: usize,
    /// Rank 0 has handed out the objective's setup (or said it has none): a group's job that
    /// did not is closed with none ([`Cluster::share_group_jobs`]).
    setup_sent: Cell<bool>,
    // Last: MPI_Finalize after everything else is dropped; `None` for a group's cluster
    // (a communicator within the world's, [`Cluster::share_group_jobs`]).
    _universe: Option<mpi::environment::Universe>,
}

/// What rank 0's MPI thread spent on the other ranks' candidates (this process's threads
/// aside): [`Cluster::master_stats`].
#[derive(Debug, Clone, Copy, Default, PartialEq)]
pub struct MasterStats {
    /// Candidates handed to other ranks.
    pub hand_outs: u64,
    /// Time spent handing them out: claiming, encoding, sending.
    pub hand_out_time: Duration,
    /// Evaluations received from other ranks.
    pub results: u64,
    /// Time spent on them: receiving, decoding, placing (the next hand-out not included).
    pub result_time: Duration,
}

#[derive(Default)]
struct RankState {
    ready: Option<Ready>,
    /// Candidates handed to the rank and not returned yet (of any batch).
    in_flight: usize,
    /// Why the rank cannot be used: it declined, or fell silent.
    failed: Option<String>,
    said_bye: bool,
}

struct Ready {
    threads: usize,
    host: String,
    pid: u32,
}

impl Cluster {
    /// Initialises MPI. Refused when no MPI launcher started this process (`mpirun`, `srun`):
    /// MPI would run it as a singleton, which is never what `--mpi` means. `timeout`: how long
    /// rank 0 waits for a word from a rank that holds candidates before it gives the rank up.
    pub fn init(timeout: Duration) -> Result<Cluster> {
        if !LAUNCHER_VARIABLES.iter().any(|v| std::env::var_os(v).is_some()) {
            return Err(OptimError::MpiLaunch(format!(
                "this process was not started by an MPI launcher (none of {} is set): run it as `mpirun -n N …` (or under srun)",
                LAUNCHER_VARIABLES.join(", ")
            )));
        }
        let Some((mut universe, threading)) = mpi::initialize_with_threading(mpi::Threading::Funneled) else {
            return Err(OptimError::MpiLaunch("MPI is already initialised in this process".into()));
        };
        if threading == mpi::Threading::Single {
            return Err(OptimError::MpiLaunch(
                "this MPI library offers no thread support (MPI_THREAD_FUNNELED is needed: the evaluations run on threads)".into(),
            ));
        }
        universe.set_buffer_size(SEND_BUFFER);
        let world = universe.world();
        Ok(Self::over(world, 0, timeout, Some(universe)))
    }

    /// A cluster of the ranks of `world` (MPI's world, or a group's communicator).
    fn over(world: SimpleCommunicator, first_rank: usize, timeout: Duration, universe: Option<mpi::environment::Universe>) -> Cluster {
        let size = world.size() as usize;
        let ranks = (0..size).map(|_| RankState::default()).collect();
        let watch = Arc::new(Watch {
            state: Mutex::new(WatchState {
                armed: false,
                polled: Instant::now(),
                heard: vec![Some(Instant::now()); size],
            }),
        });
        if world.rank() == 0 && size > 1 {
            let watch = Arc::clone(&watch);
            let spawned = std::thread::Builder::new().name("mpi-watchdog".into()).spawn(move || watchdog(watch, first_rank, timeout));
            if let Err(e) = spawned {
                // The MPI thread's own silence checks remain; only a call into MPI that never
                // returns goes unwatched.
                eprintln!("warning: MPI rank 0: no watchdog thread ({e})");
            }
        }
        Cluster {
            world,
            timeout,
            watch,
            ranks: RefCell::new(ranks),
            finished: Cell::new(false),
            stats: Cell::new(MasterStats::default()),
            setup_sent: Cell::new(false),
            first_rank,
            _universe: universe,
        }
    }

    /// Rank 0: the cost of the other ranks' candidates so far.
    pub fn master_stats(&self) -> MasterStats {
        self.stats.get()
    }

    /// This process's rank (0 runs the optimiser).
    pub fn rank(&self) -> usize {
        self.world.rank() as usize
    }

    /// This process's rank in MPI's world (its [`Cluster::rank`] but in a group's cluster).
    pub fn world_rank(&self) -> usize {
        self.first_rank + self.rank()
    }

    /// The number of ranks.
    pub fn size(&self) -> usize {
        self.world.size() as usize
    }

    /// Rank 0: hands `setup` (what the other ranks build their objective from) to every rank,
    /// or `None` when rank 0 failed before it had one (it reports the error itself). A
    /// collective call: every other rank must call [`Cluster::receive_setup`].
    pub fn send_setup(&self, setup: Option<&[u8]>) {
        self.setup_sent.set(true);
        let root = self.world.process_at_rank(0);
        let mut length: i64 = setup.map_or(-1, |s| s.len() as i64);
        root.broadcast_into(&mut length);
        match setup {
            Some(setup) => {
                let mut bytes = setup.to_vec();
                root.broadcast_into(&mut bytes[..]);
            }
            // The other ranks end on their own: nothing to shut down.
            None => self.finished.set(true),
        }
    }

    /// Ranks other than 0: rank 0's setup, `None` when rank 0 failed first (this rank then has
    /// nothing to do and ends quietly).
    pub fn receive_setup(&self) -> Option<Vec<u8>> {
        let root = self.world.process_at_rank(0);
        let mut length: i64 = 0;
        root.broadcast_into(&mut length);
        let length = usize::try_from(length).ok()?;
        let mut bytes = vec![0u8; length];
        root.broadcast_into(&mut bytes[..]);
        Some(bytes)
    }

    /// Ends the job at once: every rank, with `code` (for a lost rank, which a finalize would
    /// wait for).
    pub fn abort(&self, code: i32) -> ! {
        self.world.abort(code)
    }

    /// Buffered (`MPI_Bsend`): returns once the message is copied. A standard send of a
    /// candidate (600 bytes) waited here until the receiver polled, milliseconds on a loaded
    /// machine, for every hand-out (measured: docs/mpi.md).
    fn send(&self, rank: usize, tag: Tag, bytes: &[u8]) {
        self.world.process_at_rank(rank as i32).buffered_send_with_tag(bytes, tag);
    }

    // ---- ranks other than 0 -------------------------------------------------------------

    /// Ranks other than 0: evaluates what rank 0 hands out, on `threads` worker threads (0:
    /// every core), until rank 0 ends the run. Each thread creates its own worker of
    /// `objective`; a failure is reported to rank 0, which ends the run naming this rank.
    pub fn serve<O: Objective>(&self, objective: &O, threads: usize) -> Result<()> {
        let threads = if threads == 0 {
            std::thread::available_parallelism().map_or(1, |n| n.get())
        } else {
            threads
        };
        std::thread::scope(|scope| -> Result<()> {
            let (done_tx, done) = mpsc::channel::<Done>();
            let (ready_tx, ready) = mpsc::channel::<Result<()>>();
            let mut inboxes = Vec::with_capacity(threads);
            for index in 0..threads {
                let (task_tx, tasks) = mpsc::channel::<Task>();
                inboxes.push(task_tx);
                let (done_tx, ready_tx) = (done_tx.clone(), ready_tx.clone());
                std::thread::Builder::new()
                    .name(format!("mpi-worker-{index}"))
                    .spawn_scoped(scope, move || rank_worker(objective, index, tasks, done_tx, ready_tx))
                    .map_err(|e| OptimError::io(format!("<thread mpi-worker-{index}>"), e))?;
            }
            drop((done_tx, ready_tx));

            // Waiting for the workers (FMUs are unpacked and loaded) is being alive.
            let mut failure: Option<String> = None;
            let mut started = 0;
            while started < threads {
                match ready.recv_timeout(HEARTBEAT) {
                    Ok(report) => {
                        started += 1;
                        if let Err(e) = report {
                            failure.get_or_insert_with(|| e.to_string());
                        }
                    }
                    Err(RecvTimeoutError::Timeout) => self.send(0, ALIVE, &[]),
                    Err(RecvTimeoutError::Disconnected) => {
                        failure.get_or_insert_with(|| "a worker thread ended during start-up".into());
                        break;
                    }
                }
            }
            match &failure {
                None => self.send(0, READY, &encode_ready(threads)),
                Some(why) => {
                    let mut bytes = vec![1u8];
                    bytes.extend_from_slice(why.as_bytes());
                    self.send(0, READY, &bytes);
                }
            }
            let mut free: Vec<usize> = if failure.is_none() { (0..threads).rev().collect() } else { Vec::new() };
            let in_flight = self.serve_loop(&mut free, &inboxes, &done)?;
            // Rank 0 waits for the bye; the evaluations under way end first (their results
            // are dropped), with heartbeats meanwhile.
            let mut left = in_flight;
            while left > 0 {
                match done.recv_timeout(HEARTBEAT) {
                    Ok(_) => left -= 1,
                    Err(RecvTimeoutError::Timeout) => self.send(0, ALIVE, &[]),
                    Err(RecvTimeoutError::Disconnected) => break,
                }
            }
            drop(inboxes);
            Ok(())
        })?;
        self.send(0, BYE, &[]);
        Ok(())
    }

    /// Ranks other than 0 that cannot evaluate (their objective failed to build): reports
    /// `reason` to rank 0, which ends the run naming this rank, and waits for the end.
    pub fn decline(&self, reason: &str) -> Result<()> {
        let mut bytes = vec![1u8];
        bytes.extend_from_slice(reason.as_bytes());
        self.send(0, READY, &bytes);
        let (done_tx, done) = mpsc::channel::<Done>();
        let in_flight = self.serve_loop(&mut Vec::new(), &[], &done)?;
        drop(done_tx);
        debug_assert_eq!(in_flight, 0);
        self.send(0, BYE, &[]);
        Ok(())
    }

    /// Hands rank 0's candidates to free threads and their evaluations back until rank 0 says
    /// the run is over; returns the evaluations still under way.
    fn serve_loop(&self, free: &mut Vec<usize>, inboxes: &[mpsc::Sender<Task>], done: &mpsc::Receiver<Done>) -> Result<usize> {
        let root = self.world.process_at_rank(0);
        let mut backlog: VecDeque<Task> = VecDeque::new();
        let mut in_flight = 0usize;
        let mut last_sent = Instant::now();
        let mut poll = POLL_MIN;
        loop {
            let mut active = false;
            while let Some(probed) = root.immediate_matched_probe() {
                active = true;
                let (bytes, status) = probed.matched_receive_vec::<u8>();
                match status.tag() {
                    TASK => backlog.push_back(decode_task(&bytes).ok_or_else(|| malformed(self.first_rank, "task"))?),
                    SHUTDOWN => return Ok(in_flight),
                    tag => return Err(malformed(self.first_rank, &format!("message of tag {tag}"))),
                }
            }
            // Rank 0 hands a rank at most one candidate per thread, so one is free.
            while !backlog.is_empty() {
                let Some(thread) = free.pop() else { break };
                let Some(task) = backlog.pop_front() else { break };
                inboxes[thread]
                    .send(task)
                    .map_err(|_| OptimError::EvaluationPanicked { particle: usize::MAX, message: "a worker thread has exited".into() })?;
                in_flight += 1;
            }
            let mut finished: Vec<Done> = done.try_iter().collect();
            if active || !finished.is_empty() {
                poll = POLL_MIN;
            } else {
                match done.recv_timeout(poll) {
                    Ok(f) => finished.push(f),
                    Err(RecvTimeoutError::Timeout) => {}
                    // No worker thread left (a rank that declined): nothing will come.
                    Err(RecvTimeoutError::Disconnected) => std::thread::sleep(poll),
                }
                poll = (poll * 2).min(POLL_MAX);
            }
            for f in finished {
                let (tag, bytes) = encode_done(&f);
                self.send(0, tag, &bytes);
                free.push(f.thread);
                in_flight -= 1;
                last_sent = Instant::now();
            }
            if in_flight > 0 && last_sent.elapsed() >= HEARTBEAT {
                self.send(0, ALIVE, &[]);
                last_sent = Instant::now();
            }
        }
    }

    // ---- rank 0 ---------------------------------------------------------------------------

    /// Rank 0: waits until every other rank has created its workers; a rank that could not is
    /// the error.
    pub(crate) fn await_ready(&self) -> Result<()> {
        let _armed = self.watch.arm();
        let mut poll = POLL_MIN;
        loop {
            self.watch.polled();
            let waiting = {
                let ranks = self.ranks.borrow();
                if let Some((rank, why)) = ranks.iter().enumerate().skip(1).find_map(|(r, s)| s.failed.as_ref().map(|w| (r, w))) {
                    return Err(OptimError::MpiRank { rank: self.first_rank + rank, message: why.clone() });
                }
                ranks.iter().skip(1).any(|s| s.ready.is_none())
            };
            if !waiting {
                return Ok(());
            }
            if self.receive_any(None, None, None, None)? {
                poll = POLL_MIN;
            } else {
                self.check_alive(true)?;
                std::thread::sleep(poll);
                poll = (poll * 2).min(POLL_MAX);
            }
        }
    }

    /// Rank 0: evaluates `batch` on this rank's `pool` and on every other rank.
    pub(crate) fn evaluate(
        &self,
        batch: &Arc<Batch>,
        pool: &ThreadPool,
        schedule: &mut Schedule,
        stop: Option<&AtomicBool>,
        busy: &mut Duration,
    ) -> Result<BatchOutcome> {
        // From the first hand-out: a send to a stuck rank may not return either.
        let _armed = self.watch.arm();
        pool.submit(batch)?;
        let mut collector = Collector::new(batch);
        // Every rank's free threads, one candidate per rank in turn: the longest spread out.
        loop {
            let mut handed = false;
            for rank in 1..self.size() {
                handed |= self.hand_out(rank, batch, 1)?;
            }
            if !handed {
                break;
            }
        }
        let mut poll = POLL_MIN;
        while !collector.done() {
            self.watch.polled();
            if stop.is_some_and(|s| s.load(Ordering::Relaxed)) {
                batch.abandon.store(true, Ordering::Relaxed);
                return Ok(BatchOutcome::Stopped);
            }
            let mut active = false;
            loop {
                match pool.replies.try_recv() {
                    Ok(reply) => {
                        active = true;
                        collector.take(reply, None, schedule, busy)?;
                    }
                    Err(TryRecvError::Empty) => break,
                    Err(TryRecvError::Disconnected) => return Err(threads_gone()),
                }
            }
            active |= self.receive_any(Some(batch), Some(&mut collector), Some(schedule), Some(busy))?;
            self.check_alive(false)?;
            if active {
                poll = POLL_MIN;
            } else {
                match pool.replies.recv_timeout(poll) {
                    Ok(reply) => collector.take(reply, None, schedule, busy)?,
                    Err(RecvTimeoutError::Timeout) => {}
                    Err(RecvTimeoutError::Disconnected) => return Err(threads_gone()),
                }
                poll = (poll * 2).min(POLL_MAX);
            }
        }
        Ok(BatchOutcome::Done(collector.into_evaluations()))
    }

    /// Hands `rank` up to `most` candidates of `batch`, as many as it has free threads;
    /// whether it handed any.
    fn hand_out(&self, rank: usize, batch: &Batch, most: usize) -> Result<bool> {
        let mut handed = 0;
        while handed < most {
            let free = {
                let ranks = self.ranks.borrow();
                let state = &ranks[rank];
                state.failed.is_none() && state.ready.as_ref().is_some_and(|r| state.in_flight < r.threads)
            };
            if !free || batch.abandon.load(Ordering::Relaxed) {
                break;
            }
            let started = Instant::now();
            let Some(particle) = batch.claim() else { break };
            self.send(rank, TASK, &encode_task(batch, particle));
            let mut ranks = self.ranks.borrow_mut();
            let state = &mut ranks[rank];
            if state.in_flight == 0 {
                // Idle until now: its silence counts from this hand-out.
                self.watch.set(rank, Some(Instant::now()));
            }
            state.in_flight += 1;
            handed += 1;
            drop(ranks);
            let mut stats = self.stats.get();
            stats.hand_outs += 1;
            stats.hand_out_time += started.elapsed();
            self.stats.set(stats);
        }
        Ok(handed > 0)
    }

    /// Receives every message waiting from the other ranks; an evaluation of `batch` goes to
    /// `collector` and frees a thread of its rank for the next candidate. Whether there was any.
    fn receive_any(
        &self,
        batch: Option<&Batch>,
        mut collector: Option<&mut Collector>,
        mut schedule: Option<&mut Schedule>,
        mut busy: Option<&mut Duration>,
    ) -> Result<bool> {
        let mut any = false;
        while let Some(probed) = self.world.any_process().immediate_matched_probe() {
            any = true;
            let started = Instant::now();
            let (bytes, status) = probed.matched_receive_vec::<u8>();
            let rank = status.source_rank() as usize;
            let tag = status.tag();
            {
                let mut ranks = self.ranks.borrow_mut();
                let Some(state) = ranks.get_mut(rank) else { continue };
                self.watch.set(rank, Some(Instant::now()));
                match tag {
                    READY => match decode_ready(&bytes) {
                        Some(Ok(ready)) => state.ready = Some(ready),
                        Some(Err(why)) => state.failed = Some(format!("cannot evaluate: {why}")),
                        None => return Err(malformed(self.first_rank + rank, "ready message")),
                    },
                    RESULT | PANIC => state.in_flight = state.in_flight.saturating_sub(1),
                    ALIVE => {}
                    BYE => state.said_bye = true,
                    _ => return Err(malformed(self.first_rank + rank, &format!("message of tag {tag}"))),
                }
            }
            if tag == RESULT || tag == PANIC {
                let reply = decode_reply(tag, &bytes).ok_or_else(|| malformed(self.first_rank + rank, "evaluation"))?;
                if let (Some(batch), Some(collector), Some(schedule), Some(busy)) =
                    (batch, collector.as_deref_mut(), schedule.as_deref_mut(), busy.as_deref_mut())
                {
                    collector.take(reply, Some(rank), schedule, busy)?;
                    let mut stats = self.stats.get();
                    stats.results += 1;
                    stats.result_time += started.elapsed();
                    self.stats.set(stats);
                    self.hand_out(rank, batch, 1)?;
                }
            }
        }
        Ok(any)
    }

    /// A rank that holds candidates (or, while `starting`, has not reported) and has not been
    /// heard from for the timeout is given up: the error names it.
    fn check_alive(&self, starting: bool) -> Result<()> {
        let mut ranks = self.ranks.borrow_mut();
        for (rank, state) in ranks.iter_mut().enumerate().skip(1) {
            let waiting = state.in_flight > 0 || (starting && state.ready.is_none() && state.failed.is_none());
            let silent = self.watch.last(rank).map_or(Duration::ZERO, |t| t.elapsed());
            if waiting && state.failed.is_none() && silent > self.timeout {
                let whom = state.ready.as_ref().map_or_else(String::new, |r| format!(" ({}, pid {})", r.host, r.pid));
                let doing = if state.in_flight > 0 {
                    format!("while evaluating {} candidate(s)", state.in_flight)
                } else {
                    "while starting".to_string()
                };
                let message = format!(
                    "{whom} sent nothing for {:.0} s {doing}: it died, hangs or cannot be reached; the run stops at its last checkpoint",
                    silent.as_secs_f64()
                );
                state.failed = Some(message.clone());
                self.watch.set(rank, None);
                return Err(OptimError::MpiRank { rank: self.first_rank + rank, message: message.trim_start().to_string() });
            }
        }
        Ok(())
    }

    /// Rank 0: tells every other rank that the run is over and waits for each to confirm (its
    /// evaluations under way finish first). Call it once the run returns (the drop does it
    /// otherwise). An error names a rank that is lost: then [`Cluster::abort`], as a finalize
    /// would wait for it.
    pub fn finish(&self) -> Result<()> {
        if self.rank() != 0 || self.finished.replace(true) {
            return Ok(());
        }
        let _armed = self.watch.arm();
        let live: Vec<usize> = (1..self.size()).filter(|&r| self.watch.last(r).is_some()).collect();
        for &rank in &live {
            // Silence counts from the shutdown: the rank may have been idle for long.
            self.watch.set(rank, Some(Instant::now()));
            self.send(rank, SHUTDOWN, &[]);
        }
        let mut poll = POLL_MIN;
        loop {
            self.watch.polled();
            let lost = (1..self.size()).find(|&r| self.watch.last(r).is_none());
            let pending: Vec<usize> = {
                let ranks = self.ranks.borrow();
                live.iter().copied().filter(|&r| !ranks[r].said_bye && self.watch.last(r).is_some()).collect()
            };
            if pending.is_empty() {
                return match lost {
                    None => Ok(()),
                    Some(rank) => Err(OptimError::MpiRank {
                        rank: self.first_rank + rank,
                        message: self.ranks.borrow()[rank].failed.clone().unwrap_or_else(|| "lost".into()),
                    }),
                };
            }
            if self.receive_any(None, None, None, None)? {
                poll = POLL_MIN;
                continue;
            }
            for rank in pending {
                let mut ranks = self.ranks.borrow_mut();
                let state = &mut ranks[rank];
                if self.watch.last(rank).is_some_and(|t| t.elapsed() > self.timeout) {
                    state.failed = Some(format!("sent nothing for {:.0} s after the end of the run", self.timeout.as_secs_f64()));
                    self.watch.set(rank, None);
                }
            }
            std::thread::sleep(poll);
            poll = (poll * 2).min(POLL_MAX);
        }
    }
}

/// How one job of [`Cluster::share_jobs`] ended.
#[derive(Debug, Clone, PartialEq, Eq)]
pub enum JobEnd {
    Done,
    /// The job failed (the others go on).
    Failed(String),
    /// The job was interrupted: no further job is started.
    Stopped,
}

/// What [`Cluster::share_jobs`] tells rank 0's caller, on rank 0's calling thread.
#[derive(Debug, Clone, PartialEq, Eq)]
pub enum JobEvent {
    Started { job: usize, rank: usize },
    Ended { job: usize, rank: usize, end: JobEnd },
}

/// Rank 0's queue of jobs, claimed in order by its own job thread and for the other ranks.
struct JobQueue {
    next: usize,
    jobs: usize,
    stopped: bool,
}

impl JobQueue {
    fn claim(&mut self) -> Option<usize> {
        (!self.stopped && self.next < self.jobs).then(|| {
            self.next += 1;
            self.next - 1
        })
    }
}

impl Cluster {
    /// Runs the jobs `0..jobs` over every rank, whole jobs (e.g. the runs of a study), each
    /// rank one at a time in the order they are claimed: a rank asks rank 0 for the next once
    /// its job is done. Rank 0 runs jobs too, on a thread of its own, while its calling thread
    /// serves the other ranks and reports every start and end to `events` (rank 0 only). A
    /// collective call: every rank calls it with the same `jobs`; `run` must not call MPI.
    /// A job that ends [`JobEnd::Stopped`] starts no further job anywhere; a rank whose job
    /// ended [`JobEnd::Failed`] is given no further job (a node without the FMUs or with a
    /// full disk would otherwise fail every job in turn, quickly), and the jobs left go to the
    /// other ranks (with no rank left, they stay undone). Returns once every
    /// rank is told there is nothing left and rank 0's own job returned; after it, the other
    /// ranks have nothing more to do (rank 0 has no evaluation ranks to shut down).
    ///
    /// A rank that dies ends the MPI job through the launcher, and the jobs' own files tell
    /// where they stand; a rank that falls silent (its job thread runs while its MPI thread
    /// reports every [`HEARTBEAT`]) is given up after the cluster's timeout, its job failed,
    /// and the call returns [`OptimError::MpiRank`] naming it once the others are done.
    pub fn share_jobs<F>(&self, jobs: usize, run: F, mut events: impl FnMut(JobEvent)) -> Result<()>
    where
        F: Fn(usize) -> JobEnd + Sync,
    {
        if self.rank() != 0 {
            // The job on a thread of its own, so that this (MPI) thread can report meanwhile.
            return self.job_loop(|job| self.run_reporting(&run, job));
        }
        let queue = Mutex::new(JobQueue { next: 0, jobs, stopped: false });
        let result = std::thread::scope(|scope| -> Result<()> {
            let (tx, local) = mpsc::channel::<JobEvent>();
            let (run, queue) = (&run, &queue);
            std::thread::Builder::new()
                .name("mpi-job".into())
                .spawn_scoped(scope, move || {
                    loop {
                        let claimed = queue.lock().unwrap_or_else(PoisonError::into_inner).claim();
                        let Some(job) = claimed else { break };
                        if tx.send(JobEvent::Started { job, rank: 0 }).is_err() {
                            break;
                        }
                        let end = run(job);
                        if end == JobEnd::Stopped {
                            queue.lock().unwrap_or_else(PoisonError::into_inner).stopped = true;
                        }
                        let failed = matches!(end, JobEnd::Failed(_));
                        if tx.send(JobEvent::Ended { job, rank: 0, end }).is_err() || failed {
                            break;
                        }
                    }
                })
                .map_err(|e| OptimError::io("<thread mpi-job>", e))?;
            self.job_server(queue, self.size() - 1, Some(&local), true, &mut events)
        });
        // Every other rank was told there are no more jobs: nothing to shut down.
        self.finished.set(true);
        result
    }

    /// As [`Cluster::share_jobs`], but each job runs on a group of up to `group_size` ranks:
    /// rank 0 hands out the jobs and reports them (it runs none), the other ranks form groups
    /// of `group_size` consecutive ranks (the last may be smaller). A group's first rank, its
    /// leader, asks rank 0 for jobs and runs each as `lead(job, cluster)` with rank 0 of
    /// `cluster` (a fresh cluster of the group's ranks for every job) itself, while the
    /// group's other ranks run `member(cluster)` on the same cluster (e.g. `serve` what the
    /// leader hands out), which begins with [`Cluster::receive_setup`]: a `lead` that returns
    /// without sending a setup is closed with none. Both run on the calling thread (MPI is
    /// called from it alone). A collective call; `events` name a job's leader as its rank.
    /// Needs 2 ranks at least.
    pub fn share_group_jobs<L, M>(
        &self,
        jobs: usize,
        group_size: usize,
        lead: L,
        member: M,
        mut events: impl FnMut(JobEvent),
    ) -> Result<()>
    where
        L: Fn(usize, &Cluster) -> JobEnd,
        M: Fn(&Cluster),
    {
        let size = self.size();
        if group_size == 0 || size < 2 {
            return Err(OptimError::MpiLaunch(format!(
                "groups of {group_size} ranks over {size} ranks: rank 0 hands out the jobs, so a job needs at least 2 ranks and a group 1 rank"
            )));
        }
        let rank = self.rank();
        // Rank 0 is in no group (MPI_UNDEFINED); every other rank's group is its index.
        let color = if rank == 0 { mpi::topology::Color::undefined() } else { mpi::topology::Color::with_value(((rank - 1) / group_size) as i32) };
        let group = self.world.split_by_color(color);
        let Some(group) = group else {
            let queue = Mutex::new(JobQueue { next: 0, jobs, stopped: false });
            // The leaders call MPI while they run (their group's evaluations) and so cannot
            // report in between: not watched for silence (a member's silence ends its run).
            let result = self.job_server(&queue, (size - 1).div_ceil(group_size), None, false, &mut events);
            self.finished.set(true);
            return result;
        };
        // The next job (or none, `u64::MAX`), leader to members: sent, and polled for with
        // sleeps (a blocking receive would spin a core while the leader replays its best gait).
        if group.rank() == 0 {
            let announce = |job: u64| {
                for member in 1..group.size() {
                    group.process_at_rank(member).buffered_send_with_tag(&job.to_le_bytes()[..], JOB);
                }
            };
            let served = self.job_loop(|job| {
                announce(job as u64);
                let cluster = Cluster::over(group.duplicate(), rank, self.timeout, None);
                let end = lead(job, &cluster);
                if !cluster.setup_sent.get() {
                    // The members wait for a setup: a run that failed before it had one
                    // (its arguments, its directory) sends none, and they end the job's turn.
                    cluster.send_setup(None);
                }
                Ok(end)
            });
            announce(u64::MAX);
            return served;
        }
        let leader = group.process_at_rank(0);
        loop {
            let mut poll = POLL_MIN;
            let (bytes, status) = loop {
                if let Some(probed) = leader.immediate_matched_probe() {
                    break probed.matched_receive_vec::<u8>();
                }
                std::thread::sleep(poll);
                poll = (poll * 2).min(JOB_POLL_MAX);
            };
            let job = bytes.first_chunk::<8>().map(|b| u64::from_le_bytes(*b));
            match (status.tag(), job) {
                (JOB, Some(u64::MAX)) => return Ok(()),
                (JOB, Some(_)) => member(&Cluster::over(group.duplicate(), rank - group.rank() as usize, self.timeout, None)),
                _ => return Err(malformed(rank - group.rank() as usize, "job announcement")),
            }
        }
    }

    /// Rank 0: answers the job requests of `open_ranks` ranks (and reports the events of its
    /// own job thread, `local`) until every one was told there is no job left and the local
    /// thread has ended. With `watch`, a rank running a job reports every [`HEARTBEAT`]; one
    /// not heard from for the cluster's timeout is given up: its job ends
    /// [`JobEnd::Failed`], the others go on, and the call returns [`OptimError::MpiRank`]
    /// naming it once they are done (the caller must then [`Cluster::abort`]: a finalize
    /// would wait for it).
    fn job_server(
        &self,
        queue: &Mutex<JobQueue>,
        mut open_ranks: usize,
        local: Option<&mpsc::Receiver<JobEvent>>,
        watch: bool,
        events: &mut impl FnMut(JobEvent),
    ) -> Result<()> {
        let lock = || queue.lock().unwrap_or_else(PoisonError::into_inner);
        let mut local_done = local.is_none();
        let mut poll = POLL_MIN;
        // Per rank: the job it runs and when it was last heard from.
        let mut holding: Vec<Option<(usize, Instant)>> = vec![None; self.size()];
        let mut lost: Vec<usize> = Vec::new();
        while open_ranks > 0 || !local_done {
            let mut active = false;
            while let Some(probed) = self.world.any_process().immediate_matched_probe() {
                active = true;
                let (bytes, status) = probed.matched_receive_vec::<u8>();
                let rank = status.source_rank() as usize;
                if lost.contains(&rank) {
                    continue; // given up: whatever it sends now comes too late
                }
                if status.tag() == ALIVE {
                    if let Some((_, heard)) = holding.get_mut(rank).and_then(Option::as_mut) {
                        *heard = Instant::now();
                    }
                    continue;
                }
                if status.tag() != JOB_REQUEST {
                    return Err(malformed(rank, &format!("message of tag {} during the jobs", status.tag())));
                }
                holding[rank] = None;
                let mut failed = false;
                if let Some((job, end)) = decode_job_end(&bytes).ok_or_else(|| malformed(rank, "job request"))? {
                    if end == JobEnd::Stopped {
                        lock().stopped = true;
                    }
                    failed = matches!(end, JobEnd::Failed(_));
                    events(JobEvent::Ended { job, rank, end });
                }
                let claimed = if failed { None } else { lock().claim() };
                match claimed {
                    Some(job) => {
                        self.send(rank, JOB, &(job as u64).to_le_bytes());
                        holding[rank] = Some((job, Instant::now()));
                        events(JobEvent::Started { job, rank });
                    }
                    None => {
                        self.send(rank, NO_JOB, &[]);
                        open_ranks -= 1;
                    }
                }
            }
            if watch {
                for (rank, held) in holding.iter_mut().enumerate() {
                    let Some((job, heard)) = *held else { continue };
                    if heard.elapsed() > self.timeout {
                        let why = format!("MPI rank {rank} sent nothing for {:.0} s while running it (stopped or lost)", self.timeout.as_secs_f64());
                        *held = None;
                        lost.push(rank);
                        open_ranks -= 1;
                        events(JobEvent::Ended { job, rank, end: JobEnd::Failed(why) });
                    }
                }
            }
            while let Some(local) = local {
                match local.try_recv() {
                    Ok(event) => {
                        active = true;
                        events(event);
                    }
                    Err(TryRecvError::Empty) => break,
                    Err(TryRecvError::Disconnected) => {
                        local_done = true;
                        break;
                    }
                }
            }
            if active {
                poll = POLL_MIN;
            } else {
                std::thread::sleep(poll);
                poll = (poll * 2).min(JOB_POLL_MAX);
            }
        }
        match lost.first() {
            None => Ok(()),
            Some(&rank) => Err(OptimError::MpiRank {
                rank,
                message: format!("sent nothing for {:.0} s while running a job; that job is unfinished (start again to resume it)", self.timeout.as_secs_f64()),
            }),
        }
    }

    /// Ranks other than 0: asks rank 0 for job after job until it has none.
    fn job_loop(&self, mut run: impl FnMut(usize) -> Result<JobEnd>) -> Result<()> {
        let root = self.world.process_at_rank(0);
        let mut ended: Option<(usize, JobEnd)> = None;
        loop {
            self.send(0, JOB_REQUEST, &encode_job_end(ended.as_ref()));
            let mut poll = POLL_MIN;
            let (bytes, status) = loop {
                if let Some(probed) = root.immediate_matched_probe() {
                    break probed.matched_receive_vec::<u8>();
                }
                std::thread::sleep(poll);
                poll = (poll * 2).min(JOB_POLL_MAX);
            };
            match status.tag() {
                JOB => {
                    let job = bytes.first_chunk::<8>().map(|b| u64::from_le_bytes(*b) as usize).ok_or_else(|| malformed(0, "job"))?;
                    ended = Some((job, run(job)?));
                }
                NO_JOB => return Ok(()),
                tag => return Err(malformed(0, &format!("message of tag {tag} during the jobs"))),
            }
        }
    }
}

impl Cluster {
    /// `run(job)` on a thread of its own, reporting to rank 0 every [`HEARTBEAT`] meanwhile.
    fn run_reporting<F: Fn(usize) -> JobEnd + Sync>(&self, run: &F, job: usize) -> Result<JobEnd> {
        std::thread::scope(|scope| {
            let handle = std::thread::Builder::new()
                .name("mpi-job".into())
                .spawn_scoped(scope, move || run(job))
                .map_err(|e| OptimError::io("<thread mpi-job>", e))?;
            let mut last = Instant::now();
            while !handle.is_finished() {
                std::thread::sleep(JOB_POLL_MAX);
                if last.elapsed() >= HEARTBEAT {
                    self.send(0, ALIVE, &[]);
                    last = Instant::now();
                }
            }
            Ok(handle.join().unwrap_or_else(|payload| JobEnd::Failed(format!("the job panicked: {}", panic_message(&*payload)))))
        })
    }
}

/// The longest sleep of the job loops' polling: a job lasts seconds to hours.
const JOB_POLL_MAX: Duration = Duration::from_millis(10);

fn encode_job_end(ended: Option<&(usize, JobEnd)>) -> Vec<u8> {
    let Some((job, end)) = ended else { return Vec::new() };
    let mut bytes = Vec::new();
    put_u64(&mut bytes, *job as u64);
    match end {
        JobEnd::Done => bytes.push(0),
        JobEnd::Stopped => bytes.push(2),
        JobEnd::Failed(why) => {
            bytes.push(1);
            bytes.extend_from_slice(why.as_bytes());
        }
    }
    bytes
}

/// `None` inside: the rank's first request. `None` outside: malformed.
#[allow(clippy::option_option)]
fn decode_job_end(bytes: &[u8]) -> Option<Option<(usize, JobEnd)>> {
    if bytes.is_empty() {
        return Some(None);
    }
    let mut reader = Reader(bytes);
    let job = usize::try_from(reader.u64()?).ok()?;
    let (&kind, rest) = reader.0.split_first()?;
    let end = match kind {
        0 => JobEnd::Done,
        1 => JobEnd::Failed(String::from_utf8_lossy(rest).into_owned()),
        2 => JobEnd::Stopped,
        _ => return None,
    };
    Some(Some((job, end)))
}

impl Drop for Cluster {
    /// Rank 0 shuts the other ranks down before MPI is finalised; with a rank lost, the job is
    /// aborted instead (a finalize would wait for it forever).
    fn drop(&mut self) {
        if self.rank() == 0 && !self.finished.get() && self.finish().is_err() {
            self.abort(1);
        }
    }
}

/// Rank 0's MPI thread as its watchdog sees it. A call into MPI may not return while a rank
/// on the same node is stopped half-way through a message (a shared-memory queue's reader waits
/// for the writer: seen here under load with a rank sent SIGSTOP), and then the MPI thread's own
/// silence check never runs; the watchdog, a thread that never calls MPI, ends the job instead.
struct Watch {
    state: Mutex<WatchState>,
}

struct WatchState {
    /// The MPI thread waits on the other ranks (a batch, the start, the end).
    armed: bool,
    /// The MPI thread's last turn of its polling loop.
    polled: Instant,
    /// When each rank was last heard from (or handed work while idle); `None`: given up.
    heard: Vec<Option<Instant>>,
}

/// Disarms the watchdog when the wait ends, however it ends.
struct Armed<'w>(&'w Watch);

impl Drop for Armed<'_> {
    fn drop(&mut self) {
        self.0.lock().armed = false;
    }
}

impl Watch {
    fn lock(&self) -> std::sync::MutexGuard<'_, WatchState> {
        // A panic elsewhere leaves the plain values usable.
        self.state.lock().unwrap_or_else(PoisonError::into_inner)
    }

    fn arm(&self) -> Armed<'_> {
        let mut state = self.lock();
        state.armed = true;
        state.polled = Instant::now();
        Armed(self)
    }

    fn polled(&self) {
        self.lock().polled = Instant::now();
    }

    fn last(&self, rank: usize) -> Option<Instant> {
        self.lock().heard.get(rank).copied().flatten()
    }

    fn set(&self, rank: usize, heard: Option<Instant>) {
        if let Some(slot) = self.lock().heard.get_mut(rank) {
            *slot = heard;
        }
    }
}

/// Rank 0's watchdog: once the armed MPI thread has been stuck for `timeout`, prints which rank
/// has been silent longest and ends the process (without MPI: `mpirun` then ends the job).
fn watchdog(watch: Arc<Watch>, first_rank: usize, timeout: Duration) {
    loop {
        std::thread::sleep(HEARTBEAT);
        // The cluster is gone (a group's cluster lasts one run).
        if Arc::strong_count(&watch) == 1 {
            return;
        }
        let state = watch.lock();
        let stuck = state.polled.elapsed();
        if !(state.armed && stuck > timeout) {
            continue;
        }
        let silent = state
            .heard
            .iter()
            .enumerate()
            .skip(1)
            .filter_map(|(rank, heard)| heard.map(|t| (rank, t.elapsed())))
            .max_by_key(|&(_, silent)| silent);
        let whom = match silent {
            Some((rank, silent)) => format!("MPI rank {} sent nothing for {:.0} s", first_rank + rank, silent.as_secs_f64()),
            None => "a rank was given up".into(),
        };
        eprintln!(
            "error: optimisation: {whom} and rank 0's calls into MPI have not returned for {:.0} s (a rank stopped or lost in the middle of a message): ending the job; the run directory keeps its last checkpoint (continue with --resume)",
            stuck.as_secs_f64()
        );
        // SAFETY: _exit ends the process at once; nothing of this process is needed any more,
        // and MPI cannot be finalised (exit's handlers might call into it).
        #[cfg(unix)]
        unsafe {
            libc::_exit(1)
        }
        #[cfg(not(unix))]
        std::process::exit(1);
    }
}

fn threads_gone() -> OptimError {
    OptimError::EvaluationPanicked {
        particle: usize::MAX,
        message: "all worker threads have exited".into(),
    }
}

fn malformed(rank: usize, what: &str) -> OptimError {
    OptimError::MpiRank {
        rank,
        message: format!("sent a malformed {what} (are all ranks the same build?)"),
    }
}

/// One candidate on a worker rank.
struct Task {
    batch: u64,
    particle: usize,
    incumbent: f64,
    position: Vec<f64>,
}

/// One evaluation on a worker rank, with the thread that is free again.
struct Done {
    thread: usize,
    batch: u64,
    particle: usize,
    evaluation: std::result::Result<Evaluation, String>,
    elapsed: Duration,
}

/// A worker thread of a rank other than 0: its own worker, one candidate at a time.
fn rank_worker<O: Objective>(
    objective: &O,
    index: usize,
    tasks: mpsc::Receiver<Task>,
    done: mpsc::Sender<Done>,
    ready: mpsc::Sender<Result<()>>,
) {
    let mut worker = match create_worker(objective, index) {
        Ok(worker) => {
            let _ = ready.send(Ok(()));
            worker
        }
        Err(e) => {
            let _ = ready.send(Err(e));
            return;
        }
    };
    drop(ready);
    while let Ok(task) = tasks.recv() {
        let started = Instant::now();
        let evaluation = std::panic::catch_unwind(std::panic::AssertUnwindSafe(|| {
            objective.evaluate_against(&mut worker, &task.position, task.incumbent)
        }))
        .map_err(|payload| panic_message(payload.as_ref()));
        let finished = Done {
            thread: index,
            batch: task.batch,
            particle: task.particle,
            evaluation,
            elapsed: started.elapsed(),
        };
        if done.send(finished).is_err() {
            return;
        }
    }
}

// ---- encoding -------------------------------------------------------------------------------

fn put_u64(bytes: &mut Vec<u8>, v: u64) {
    bytes.extend_from_slice(&v.to_le_bytes());
}

fn put_f64(bytes: &mut Vec<u8>, v: f64) {
    put_u64(bytes, v.to_bits());
}

/// Reads what `put_*` wrote; `None` past the end.
struct Reader<'b>(&'b [u8]);

impl Reader<'_> {
    fn u64(&mut self) -> Option<u64> {
        let (head, rest) = self.0.split_first_chunk::<8>()?;
        self.0 = rest;
        Some(u64::from_le_bytes(*head))
    }

    fn f64(&mut self) -> Option<f64> {
        self.u64().map(f64::from_bits)
    }

    fn f64s(&mut self) -> Option<Vec<f64>> {
        if self.0.len() % 8 != 0 {
            return None;
        }
        let mut out = Vec::with_capacity(self.0.len() / 8);
        while !self.0.is_empty() {
            out.push(self.f64()?);
        }
        Some(out)
    }
}

fn encode_ready(threads: usize) -> Vec<u8> {
    let mut bytes = vec![0u8];
    put_u64(&mut bytes, threads as u64);
    put_u64(&mut bytes, u64::from(std::process::id()));
    bytes.extend_from_slice(host_name().as_bytes());
    bytes
}

fn decode_ready(bytes: &[u8]) -> Option<std::result::Result<Ready, String>> {
    let (&status, rest) = bytes.split_first()?;
    if status != 0 {
        return Some(Err(String::from_utf8_lossy(rest).into_owned()));
    }
    let mut reader = Reader(rest);
    let threads = usize::try_from(reader.u64()?).ok().filter(|&t| t > 0)?;
    let pid = u32::try_from(reader.u64()?).ok()?;
    let host = String::from_utf8_lossy(reader.0).into_owned();
    Some(Ok(Ready { threads, host, pid }))
}

fn encode_task(batch: &Batch, particle: usize) -> Vec<u8> {
    let position = &batch.positions[particle];
    let mut bytes = Vec::with_capacity(24 + 8 * position.len());
    put_u64(&mut bytes, batch.id);
    put_u64(&mut bytes, particle as u64);
    put_f64(&mut bytes, batch.incumbents[particle]);
    for &x in position {
        put_f64(&mut bytes, x);
    }
    bytes
}

fn decode_task(bytes: &[u8]) -> Option<Task> {
    let mut reader = Reader(bytes);
    Some(Task {
        batch: reader.u64()?,
        particle: usize::try_from(reader.u64()?).ok()?,
        incumbent: reader.f64()?,
        position: reader.f64s()?,
    })
}

fn encode_done(done: &Done) -> (Tag, Vec<u8>) {
    let mut bytes = Vec::new();
    put_u64(&mut bytes, done.batch);
    put_u64(&mut bytes, done.particle as u64);
    put_u64(&mut bytes, u64::try_from(done.elapsed.as_nanos()).unwrap_or(u64::MAX));
    match &done.evaluation {
        Ok(e) => {
            put_f64(&mut bytes, e.fitness);
            for &m in &e.metrics {
                put_f64(&mut bytes, m);
            }
            (RESULT, bytes)
        }
        Err(message) => {
            bytes.extend_from_slice(message.as_bytes());
            (PANIC, bytes)
        }
    }
}

fn decode_reply(tag: Tag, bytes: &[u8]) -> Option<Reply> {
    let mut reader = Reader(bytes);
    let batch = reader.u64()?;
    let particle = usize::try_from(reader.u64()?).ok()?;
    let elapsed = Duration::from_nanos(reader.u64()?);
    let evaluation = if tag == RESULT {
        let fitness = reader.f64()?;
        Ok(Evaluation::new(fitness, reader.f64s()?))
    } else {
        Err(String::from_utf8_lossy(reader.0).into_owned())
    };
    Some(Reply { batch, particle, evaluation, elapsed })
}

/// This machine's name, for messages about a rank (`/proc`, else `HOSTNAME`, else unknown).
fn host_name() -> String {
    std::fs::read_to_string("/proc/sys/kernel/hostname")
        .map(|s| s.trim().to_string())
        .ok()
        .or_else(|| std::env::var("HOSTNAME").ok())
        .unwrap_or_else(|| "unknown host".into())
}

#[cfg(test)]
mod tests {
    use super::*;

    #[test]
    fn messages_round_trip_bit_for_bit() {
        let batch = Batch::for_test(7, vec![vec![0.1, f64::NAN, -0.0], vec![1e-300, 2.5, f64::INFINITY]], vec![f64::NEG_INFINITY, 3.25]);
        let task = decode_task(&encode_task(&batch, 1)).expect("task");
        assert_eq!((task.batch, task.particle, task.incumbent), (7, 1, 3.25));
        assert_eq!(task.position.iter().map(|x| x.to_bits()).collect::<Vec<_>>(), batch.positions[1].iter().map(|x| x.to_bits()).collect::<Vec<_>>());
        let done = Done {
            thread: 3,
            batch: 7,
            particle: 1,
            evaluation: Ok(Evaluation::new(f64::NAN, vec![1.5, -0.0])),
            elapsed: Duration::from_micros(1234),
        };
        let (tag, bytes) = encode_done(&done);
        let reply = decode_reply(tag, &bytes).expect("reply");
        assert_eq!((reply.batch, reply.particle, reply.elapsed), (7, 1, Duration::from_micros(1234)));
        let e = reply.evaluation.expect("an evaluation");
        assert!(e.fitness.is_nan());
        assert_eq!(e.metrics.iter().map(|m| m.to_bits()).collect::<Vec<_>>(), vec![1.5f64.to_bits(), (-0.0f64).to_bits()]);
        let (tag, bytes) = encode_done(&Done { evaluation: Err("boom".into()), ..done });
        assert_eq!(decode_reply(tag, &bytes).expect("reply").evaluation, Err("boom".to_string()));
        assert!(decode_task(&[1, 2, 3]).is_none());
        let ready = decode_ready(&encode_ready(4)).expect("ready").expect("ok");
        assert_eq!((ready.threads, ready.pid), (4, std::process::id()));
        assert_eq!(decode_ready(b"\x01no FMUs").expect("ready").err(), Some("no FMUs".to_string()));
        for end in [JobEnd::Done, JobEnd::Stopped, JobEnd::Failed("no FMU".into())] {
            assert_eq!(decode_job_end(&encode_job_end(Some(&(5, end.clone())))), Some(Some((5, end))));
        }
        assert_eq!(decode_job_end(&encode_job_end(None)), Some(None));
        assert_eq!(decode_job_end(&[1, 2, 3]), None);
    }
}
