//! Parallel evaluation of one batch (swarm iteration) at a time.
//!
//! `threads` worker threads are started once per run inside a
//! `std::thread::scope`. Each creates its [`Objective::Worker`] on itself and
//! keeps it until the run ends, so workers may hold `!Send` resources. For a
//! batch, every thread receives the same shared batch and claims particles
//! from an atomic counter over the batch's hand-out order until none are left;
//! results go back over a channel tagged with their particle index and are
//! placed by index, so the outcome does not depend on which thread evaluated
//! what, nor in which order.
//!
//! # Longest first
//!
//! Iterations are synchronous: the swarm update waits for the slowest thread
//! of the batch, and evaluations differ widely in cost (a gait that falls
//! after 0.5 s against one that walks the full 10 s). Handed out in index
//! order, a long evaluation claimed last leaves the other cores idle until it
//! ends. The batch is therefore handed out longest first (LPT, Graham's
//! list-scheduling rule for exactly this problem: with exact costs its
//! makespan is within 4/3 of the optimum), the expected cost of a particle
//! being the wall time of its previous evaluation. A particle moves between
//! iterations but mostly keeps its kind of gait, so the previous time is a
//! cheap, usually good, estimate. The first batch, and any batch after a
//! change of swarm size, goes in index order. The order affects only timing,
//! never results.
//!
//! With `threads == 1` the worker lives on the calling thread, evaluates in
//! index order and no thread is started (there is no barrier to balance).
//!
//! Under MPI (feature `mpi`, [`crate::mpi`]) the same batch is claimed from the same counter
//! by this process's threads and, through the calling thread, by the other ranks: the order
//! of hand-out is the same, results are placed by index just the same.

use std::panic::{catch_unwind, AssertUnwindSafe};
use std::sync::atomic::{AtomicBool, AtomicUsize, Ordering};
use std::sync::mpsc::{self, Receiver, RecvTimeoutError, Sender};
use std::sync::Arc;
use std::thread::Scope;
use std::time::{Duration, Instant};

use crate::error::{OptimError, Result};
use crate::objective::{Evaluation, Objective};

/// How often the collecting thread looks at the stop flag while waiting.
const STOP_POLL: Duration = Duration::from_millis(20);

/// Result of evaluating a batch.
pub(crate) enum BatchOutcome {
    /// One evaluation per particle, in particle order.
    Done(Vec<Evaluation>),
    /// The stop flag was raised; the partial batch was abandoned.
    Stopped,
}

pub(crate) struct Batch {
    pub(crate) id: u64,
    pub(crate) positions: Vec<Vec<f64>>,
    /// Each particle's personal best fitness ([`Objective::evaluate_against`]).
    pub(crate) incumbents: Vec<f64>,
    /// Particle indices in hand-out order (longest expected evaluation first).
    order: Vec<usize>,
    /// Next slot of `order` to claim.
    next: AtomicUsize,
    pub(crate) abandon: AtomicBool,
}

impl Batch {
    /// Claims the next particle in hand-out order (for this process's threads or, under MPI,
    /// for another rank), `None` once every particle is claimed.
    pub(crate) fn claim(&self) -> Option<usize> {
        let slot = self.next.fetch_add(1, Ordering::Relaxed);
        self.order.get(slot).copied()
    }

    pub(crate) fn len(&self) -> usize {
        self.positions.len()
    }

    /// A batch in index order.
    #[cfg(all(test, feature = "mpi"))]
    pub(crate) fn for_test(id: u64, positions: Vec<Vec<f64>>, incumbents: Vec<f64>) -> Self {
        Batch {
            id,
            order: (0..positions.len()).collect(),
            positions,
            incumbents,
            next: AtomicUsize::new(0),
            abandon: AtomicBool::new(false),
        }
    }
}

/// One evaluated particle, sent back by a worker thread (or, under MPI, by another rank).
pub(crate) struct Reply {
    pub(crate) batch: u64,
    pub(crate) particle: usize,
    /// The evaluation, or the panic message of `Objective::evaluate`.
    pub(crate) evaluation: std::result::Result<Evaluation, String>,
    /// Wall time of the evaluation on the worker: the particle's expected cost
    /// in the next batch.
    pub(crate) elapsed: Duration,
}

type StartReport = std::result::Result<(), OptimError>;

pub(crate) struct Evaluator<'a, O: Objective> {
    mode: Mode<'a, O>,
    stop: Option<&'a AtomicBool>,
    /// Summed wall time of the evaluations themselves, over all workers and batches (the
    /// batches' wall time times the thread count, less this, is the time workers waited).
    pub(crate) busy: Duration,
    /// The objective's worst fitness, the incumbent of a particle given none.
    worst: f64,
}

enum Mode<'a, O: Objective> {
    Inline {
        objective: &'a O,
        worker: O::Worker,
    },
    Threads {
        pool: ThreadPool,
        schedule: Schedule,
    },
    /// This process's threads and the other MPI ranks, all claiming from one batch.
    #[cfg(feature = "mpi")]
    Mpi {
        pool: ThreadPool,
        schedule: Schedule,
        cluster: &'a crate::mpi::Cluster,
    },
}

/// The worker threads of this process, each holding its own `Objective::Worker`.
pub(crate) struct ThreadPool {
    batches: Vec<Sender<Arc<Batch>>>,
    pub(crate) replies: Receiver<Reply>,
}

impl ThreadPool {
    /// Starts `threads` workers and waits until each has created its `Worker`.
    pub(crate) fn start<'scope, 'a: 'scope, O: Objective>(
        scope: &'scope Scope<'scope, '_>,
        objective: &'a O,
        threads: usize,
        stop: Option<&'a AtomicBool>,
    ) -> Result<Self> {
        let (reply_tx, replies) = mpsc::channel::<Reply>();
        let (ready_tx, ready_rx) = mpsc::channel::<StartReport>();
        let mut batches = Vec::with_capacity(threads);
        for index in 0..threads {
            let (batch_tx, batch_rx) = mpsc::channel::<Arc<Batch>>();
            batches.push(batch_tx);
            let reply_tx = reply_tx.clone();
            let ready_tx = ready_tx.clone();
            std::thread::Builder::new()
                .name(format!("pso-worker-{index}"))
                .spawn_scoped(scope, move || {
                    worker_loop(objective, index, stop, batch_rx, reply_tx, ready_tx)
                })
                .map_err(|e| OptimError::io(format!("<thread pso-worker-{index}>"), e))?;
        }
        drop(ready_tx);
        for _ in 0..threads {
            match ready_rx.recv() {
                Ok(Ok(())) => {}
                Ok(Err(e)) => return Err(e),
                Err(_) => {
                    return Err(OptimError::EvaluationPanicked {
                        particle: usize::MAX,
                        message: "a worker thread exited during start-up".into(),
                    })
                }
            }
        }
        Ok(ThreadPool { batches, replies })
    }

    /// Hands `batch` to every thread; they claim its particles until none are left.
    pub(crate) fn submit(&self, batch: &Arc<Batch>) -> Result<()> {
        for tx in &self.batches {
            tx.send(Arc::clone(batch)).map_err(|_| OptimError::EvaluationPanicked {
                particle: usize::MAX,
                message: "a worker thread has exited".into(),
            })?;
        }
        Ok(())
    }
}

/// What the hand-out order is made from: batch ids and each particle's last evaluation time.
#[derive(Default)]
pub(crate) struct Schedule {
    next_id: u64,
    /// Wall time of each particle's last evaluation (zero: not measured yet).
    last_cost: Vec<Duration>,
}

impl Schedule {
    /// The next batch, its particles in longest-first order.
    pub(crate) fn batch(&mut self, positions: &[Vec<f64>], incumbents: Vec<f64>) -> Arc<Batch> {
        self.next_id += 1;
        if self.last_cost.len() != positions.len() {
            self.last_cost = vec![Duration::ZERO; positions.len()];
        }
        Arc::new(Batch {
            id: self.next_id,
            positions: positions.to_vec(),
            incumbents,
            order: longest_first(&self.last_cost),
            next: AtomicUsize::new(0),
            abandon: AtomicBool::new(false),
        })
    }
}

/// One batch's evaluations, placed by particle index as they arrive in any order.
pub(crate) struct Collector {
    batch: Arc<Batch>,
    results: Vec<Option<Evaluation>>,
    remaining: usize,
}

impl Collector {
    pub(crate) fn new(batch: &Arc<Batch>) -> Self {
        Collector {
            batch: Arc::clone(batch),
            results: vec![None; batch.len()],
            remaining: batch.len(),
        }
    }

    pub(crate) fn done(&self) -> bool {
        self.remaining == 0
    }

    /// Places `reply` (a late one of an abandoned batch is dropped); a panic abandons the
    /// batch and is the error. `rank` names another MPI rank's reply in the panic message.
    pub(crate) fn take(&mut self, reply: Reply, rank: Option<usize>, schedule: &mut Schedule, busy: &mut Duration) -> Result<()> {
        if reply.batch != self.batch.id {
            return Ok(());
        }
        let particle = reply.particle;
        match reply.evaluation {
            Ok(e) if particle < self.results.len() => {
                schedule.last_cost[particle] = reply.elapsed;
                *busy += reply.elapsed;
                if self.results[particle].replace(e).is_none() {
                    self.remaining -= 1;
                }
                Ok(())
            }
            Ok(_) => Err(OptimError::EvaluationPanicked {
                particle,
                message: format!("a reply for particle {particle} of a batch of {}", self.results.len()),
            }),
            Err(message) => {
                self.batch.abandon.store(true, Ordering::Relaxed);
                let message = match rank {
                    Some(rank) => format!("on MPI rank {rank}: {message}"),
                    None => message,
                };
                Err(OptimError::EvaluationPanicked { particle, message })
            }
        }
    }

    pub(crate) fn into_evaluations(self) -> Vec<Evaluation> {
        self.results.into_iter().flatten().collect()
    }
}

impl<'a, O: Objective> Evaluator<'a, O> {
    /// Starts the workers and waits until each has created its `Worker`.
    pub(crate) fn start<'scope>(
        scope: &'scope Scope<'scope, '_>,
        objective: &'a O,
        threads: usize,
        stop: Option<&'a AtomicBool>,
    ) -> Result<Self>
    where
        'a: 'scope,
    {
        let mode = if threads <= 1 {
            Mode::Inline {
                objective,
                worker: create_worker(objective, 0)?,
            }
        } else {
            Mode::Threads {
                pool: ThreadPool::start(scope, objective, threads, stop)?,
                schedule: Schedule::default(),
            }
        };
        Ok(Evaluator {
            mode,
            stop,
            busy: Duration::ZERO,
            worst: objective.goal().worst(),
        })
    }

    /// Starts this rank's `threads` workers (at least one: the calling thread serves the
    /// other ranks) and waits until every other rank of `cluster` has created its own.
    #[cfg(feature = "mpi")]
    pub(crate) fn start_mpi<'scope>(
        scope: &'scope Scope<'scope, '_>,
        objective: &'a O,
        threads: usize,
        stop: Option<&'a AtomicBool>,
        cluster: &'a crate::mpi::Cluster,
    ) -> Result<Self>
    where
        'a: 'scope,
    {
        let pool = ThreadPool::start(scope, objective, threads.max(1), stop)?;
        cluster.await_ready()?;
        Ok(Evaluator {
            mode: Mode::Mpi {
                pool,
                schedule: Schedule::default(),
                cluster,
            },
            stop,
            busy: Duration::ZERO,
            worst: objective.goal().worst(),
        })
    }

    fn stop_requested(&self) -> bool {
        self.stop.is_some_and(|s| s.load(Ordering::Relaxed))
    }

    /// Evaluates every position; returns early with [`BatchOutcome::Stopped`]
    /// when the stop flag is raised (evaluations already running finish in
    /// the background and are discarded).
    /// `incumbents[i]` is particle i's personal best fitness.
    pub(crate) fn evaluate(&mut self, positions: &[Vec<f64>], incumbents: &[f64]) -> Result<BatchOutcome> {
        // A particle without an incumbent gets the worst fitness: every score counts.
        let worst = self.worst;
        let incumbent = |particle: usize| incumbents.get(particle).copied().unwrap_or(worst);
        let stop_requested = self.stop_requested();
        let stop = self.stop;
        let busy = &mut self.busy;
        match &mut self.mode {
            Mode::Inline { objective, worker } => {
                if stop_requested {
                    return Ok(BatchOutcome::Stopped);
                }
                let mut out = Vec::with_capacity(positions.len());
                for (particle, x) in positions.iter().enumerate() {
                    if stop.is_some_and(|s| s.load(Ordering::Relaxed)) {
                        return Ok(BatchOutcome::Stopped);
                    }
                    let started = Instant::now();
                    let e = catch_unwind(AssertUnwindSafe(|| objective.evaluate_against(worker, x, incumbent(particle))))
                        .map_err(|payload| OptimError::EvaluationPanicked {
                            particle,
                            message: panic_message(payload.as_ref()),
                        })?;
                    *busy += started.elapsed();
                    out.push(e);
                }
                Ok(BatchOutcome::Done(out))
            }
            Mode::Threads { pool, schedule } => {
                let batch = schedule.batch(positions, (0..positions.len()).map(incumbent).collect());
                pool.submit(&batch)?;
                let mut collector = Collector::new(&batch);
                while !collector.done() {
                    if stop.is_some_and(|s| s.load(Ordering::Relaxed)) {
                        batch.abandon.store(true, Ordering::Relaxed);
                        return Ok(BatchOutcome::Stopped);
                    }
                    match pool.replies.recv_timeout(STOP_POLL) {
                        Ok(reply) => collector.take(reply, None, schedule, busy)?,
                        Err(RecvTimeoutError::Timeout) => {}
                        Err(RecvTimeoutError::Disconnected) => {
                            return Err(OptimError::EvaluationPanicked {
                                particle: usize::MAX,
                                message: "all worker threads have exited".into(),
                            })
                        }
                    }
                }
                Ok(BatchOutcome::Done(collector.into_evaluations()))
            }
            #[cfg(feature = "mpi")]
            Mode::Mpi { pool, schedule, cluster } => {
                let batch = schedule.batch(positions, (0..positions.len()).map(incumbent).collect());
                cluster.evaluate(&batch, pool, schedule, stop, busy)
            }
        }
    }
}

/// Particle indices by decreasing expected cost; equal costs (e.g. all zero
/// before the first batch) keep index order, as the sort is stable.
fn longest_first(cost: &[Duration]) -> Vec<usize> {
    let mut order: Vec<usize> = (0..cost.len()).collect();
    order.sort_by(|&a, &b| cost[b].cmp(&cost[a]));
    order
}

pub(crate) fn create_worker<O: Objective>(objective: &O, index: usize) -> Result<O::Worker> {
    match catch_unwind(AssertUnwindSafe(|| objective.new_worker())) {
        Ok(Ok(worker)) => Ok(worker),
        Ok(Err(e)) => Err(OptimError::Worker {
            worker: index,
            source: Box::new(e),
        }),
        Err(payload) => Err(OptimError::EvaluationPanicked {
            particle: usize::MAX,
            message: format!(
                "new_worker of worker {index} panicked: {}",
                panic_message(payload.as_ref())
            ),
        }),
    }
}

fn worker_loop<O: Objective>(
    objective: &O,
    index: usize,
    stop: Option<&AtomicBool>,
    batches: Receiver<Arc<Batch>>,
    replies: Sender<Reply>,
    ready: Sender<StartReport>,
) {
    let mut worker = match create_worker(objective, index) {
        Ok(w) => {
            let _ = ready.send(Ok(()));
            w
        }
        Err(e) => {
            let _ = ready.send(Err(e));
            return;
        }
    };
    drop(ready);
    // The loop ends when the evaluator is dropped (end of run or error).
    while let Ok(batch) = batches.recv() {
        loop {
            if batch.abandon.load(Ordering::Relaxed)
                || stop.is_some_and(|s| s.load(Ordering::Relaxed))
            {
                break;
            }
            let Some(particle) = batch.claim() else {
                break;
            };
            // `order` is a permutation of the batch's particle indices.
            let (x, incumbent) = (&batch.positions[particle], batch.incumbents[particle]);
            let started = Instant::now();
            let evaluation = catch_unwind(AssertUnwindSafe(|| objective.evaluate_against(&mut worker, x, incumbent)))
                .map_err(|payload| panic_message(payload.as_ref()));
            let reply = Reply {
                batch: batch.id,
                particle,
                evaluation,
                elapsed: started.elapsed(),
            };
            if replies.send(reply).is_err() {
                return;
            }
        }
    }
}

/// Evaluates `positions` once each on `threads` workers of `objective` (the optimiser's own
/// evaluator: one worker per thread, created on it; hand-out in index order) and returns the
/// evaluations in the order of `positions`, or `None` when `stop` was raised first. For work
/// that is not an optimisation but wants the same workers, e.g. a robustness scan.
pub fn evaluate_batch<O: Objective>(
    objective: &O,
    positions: &[Vec<f64>],
    threads: usize,
    stop: Option<&AtomicBool>,
) -> Result<Option<Vec<Evaluation>>> {
    std::thread::scope(|scope| {
        let mut evaluator = Evaluator::start(scope, objective, threads.min(positions.len()).max(1), stop)?;
        Ok(match evaluator.evaluate(positions, &[])? {
            BatchOutcome::Done(evaluations) => Some(evaluations),
            BatchOutcome::Stopped => None,
        })
    })
}

pub(crate) fn panic_message(payload: &(dyn std::any::Any + Send)) -> String {
    if let Some(s) = payload.downcast_ref::<&str>() {
        (*s).to_string()
    } else if let Some(s) = payload.downcast_ref::<String>() {
        s.clone()
    } else {
        "non-string panic payload".to_string()
    }
}

#[cfg(test)]
mod tests {
    use super::*;
    use std::convert::Infallible;
    use std::sync::Mutex;

    #[test]
    fn longest_first_sorts_by_decreasing_cost_and_keeps_ties_in_index_order() {
        let ms = Duration::from_millis;
        assert_eq!(longest_first(&[ms(0); 4]), vec![0, 1, 2, 3]);
        assert_eq!(
            longest_first(&[ms(1), ms(5), ms(1), ms(9), ms(5)]),
            vec![3, 1, 4, 0, 2]
        );
        assert!(longest_first(&[]).is_empty());
    }

    /// Sleeps `COST_MS[x[0]]` ms and records which particle started when.
    struct Timed {
        started: Mutex<Vec<usize>>,
    }

    /// Evaluation cost (ms) of each particle: two long ones among cheap ones.
    const COST_MS: [u64; 6] = [1, 1, 60, 1, 40, 1];

    impl Objective for Timed {
        type Worker = ();
        type Error = Infallible;
        fn bounds(&self) -> Vec<(f64, f64)> {
            vec![(0.0, COST_MS.len() as f64)]
        }
        fn new_worker(&self) -> std::result::Result<(), Infallible> {
            Ok(())
        }
        fn evaluate(&self, _: &mut (), x: &[f64]) -> Evaluation {
            let particle = x[0] as usize;
            self.started.lock().unwrap().push(particle);
            std::thread::sleep(Duration::from_millis(COST_MS[particle]));
            Evaluation::fitness_only(x[0] * 2.0)
        }
    }

    fn batch_results(outcome: BatchOutcome) -> Vec<f64> {
        match outcome {
            BatchOutcome::Done(e) => e.iter().map(|e| e.fitness).collect(),
            BatchOutcome::Stopped => panic!("no stop flag was given"),
        }
    }

    /// One batch through `evaluate_batch` gives every evaluation in position order, for one
    /// thread (inline) and for more threads than positions; a raised stop flag gives `None`.
    #[test]
    fn evaluate_batch_returns_the_evaluations_in_order() {
        let objective = Timed {
            started: Mutex::new(Vec::new()),
        };
        let positions: Vec<Vec<f64>> = (0..COST_MS.len()).map(|i| vec![i as f64]).collect();
        let expected: Vec<f64> = (0..COST_MS.len()).map(|i| i as f64 * 2.0).collect();
        for threads in [1, 3, 16] {
            let evaluations = evaluate_batch(&objective, &positions, threads, None).unwrap().expect("not stopped");
            assert_eq!(evaluations.iter().map(|e| e.fitness).collect::<Vec<_>>(), expected, "{threads} threads");
        }
        let stop = AtomicBool::new(true);
        assert!(evaluate_batch(&objective, &positions, 2, Some(&stop)).unwrap().is_none());
    }

    #[test]
    fn second_batch_starts_with_the_particles_that_took_longest() {
        let objective = Timed {
            started: Mutex::new(Vec::new()),
        };
        let positions: Vec<Vec<f64>> = (0..COST_MS.len()).map(|i| vec![i as f64]).collect();
        let expected: Vec<f64> = (0..COST_MS.len()).map(|i| i as f64 * 2.0).collect();
        std::thread::scope(|scope| {
            let mut evaluator = Evaluator::start(scope, &objective, 2, None).unwrap();
            // Nothing measured yet: index order, which starts the long particles late.
            assert_eq!(
                batch_results(evaluator.evaluate(&positions, &[]).unwrap()),
                expected
            );
            objective.started.lock().unwrap().clear();

            assert_eq!(
                batch_results(evaluator.evaluate(&positions, &[]).unwrap()),
                expected
            );
            // The two long particles (2: 60 ms, 4: 40 ms) are claimed before any
            // cheap one; results stay in particle order.
            let mut first: Vec<usize> = objective.started.lock().unwrap().drain(..).collect();
            first.truncate(2);
            first.sort_unstable();
            assert_eq!(first, vec![2, 4]);
        });
    }
}
