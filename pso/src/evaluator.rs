//! Parallel evaluation of one batch (swarm iteration) at a time.
//!
//! `threads` worker threads are started once per run inside a
//! `std::thread::scope`. Each creates its [`Objective::Worker`] on itself and
//! keeps it until the run ends, so workers may hold `!Send` resources. For a
//! batch, every thread receives the same shared batch and claims particle
//! indices from an atomic counter until none are left; results go back over a
//! channel tagged with their particle index and are placed by index, so the
//! outcome does not depend on which thread evaluated what.
//!
//! With `threads == 1` the worker lives on the calling thread and no thread is
//! started.

use std::panic::{catch_unwind, AssertUnwindSafe};
use std::sync::atomic::{AtomicBool, AtomicUsize, Ordering};
use std::sync::mpsc::{self, Receiver, RecvTimeoutError, Sender};
use std::sync::Arc;
use std::thread::Scope;
use std::time::Duration;

use crate::error::{PsoError, Result};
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

struct Batch {
    id: u64,
    positions: Vec<Vec<f64>>,
    next: AtomicUsize,
    abandon: AtomicBool,
}

/// (batch id, particle, evaluation or panic message)
type Reply = (u64, usize, std::result::Result<Evaluation, String>);

type StartReport = std::result::Result<(), PsoError>;

pub(crate) struct Evaluator<'a, O: Objective> {
    mode: Mode<'a, O>,
    stop: Option<&'a AtomicBool>,
}

enum Mode<'a, O: Objective> {
    Inline {
        objective: &'a O,
        worker: O::Worker,
    },
    Threads {
        batches: Vec<Sender<Arc<Batch>>>,
        replies: Receiver<Reply>,
        next_id: u64,
    },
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
        if threads <= 1 {
            let worker = create_worker(objective, 0)?;
            return Ok(Evaluator {
                mode: Mode::Inline { objective, worker },
                stop,
            });
        }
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
                .map_err(|e| PsoError::io(format!("<thread pso-worker-{index}>"), e))?;
        }
        drop(ready_tx);
        for _ in 0..threads {
            match ready_rx.recv() {
                Ok(Ok(())) => {}
                Ok(Err(e)) => return Err(e),
                Err(_) => {
                    return Err(PsoError::EvaluationPanicked {
                        particle: usize::MAX,
                        message: "a worker thread exited during start-up".into(),
                    })
                }
            }
        }
        Ok(Evaluator {
            mode: Mode::Threads {
                batches,
                replies,
                next_id: 0,
            },
            stop,
        })
    }

    fn stop_requested(&self) -> bool {
        self.stop.is_some_and(|s| s.load(Ordering::Relaxed))
    }

    /// Evaluates every position; returns early with [`BatchOutcome::Stopped`]
    /// when the stop flag is raised (evaluations already running finish in
    /// the background and are discarded).
    pub(crate) fn evaluate(&mut self, positions: &[Vec<f64>]) -> Result<BatchOutcome> {
        let stop_requested = self.stop_requested();
        let stop = self.stop;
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
                    let e = catch_unwind(AssertUnwindSafe(|| objective.evaluate(worker, x)))
                        .map_err(|payload| PsoError::EvaluationPanicked {
                            particle,
                            message: panic_message(payload.as_ref()),
                        })?;
                    out.push(e);
                }
                Ok(BatchOutcome::Done(out))
            }
            Mode::Threads {
                batches,
                replies,
                next_id,
            } => {
                *next_id += 1;
                let batch = Arc::new(Batch {
                    id: *next_id,
                    positions: positions.to_vec(),
                    next: AtomicUsize::new(0),
                    abandon: AtomicBool::new(false),
                });
                for tx in batches.iter() {
                    tx.send(Arc::clone(&batch))
                        .map_err(|_| PsoError::EvaluationPanicked {
                            particle: usize::MAX,
                            message: "a worker thread has exited".into(),
                        })?;
                }
                let mut results: Vec<Option<Evaluation>> = vec![None; positions.len()];
                let mut remaining = positions.len();
                while remaining > 0 {
                    if stop.is_some_and(|s| s.load(Ordering::Relaxed)) {
                        batch.abandon.store(true, Ordering::Relaxed);
                        return Ok(BatchOutcome::Stopped);
                    }
                    match replies.recv_timeout(STOP_POLL) {
                        Ok((id, particle, reply)) if id == batch.id => match reply {
                            Ok(e) => {
                                if results[particle].replace(e).is_none() {
                                    remaining -= 1;
                                }
                            }
                            Err(message) => {
                                batch.abandon.store(true, Ordering::Relaxed);
                                return Err(PsoError::EvaluationPanicked { particle, message });
                            }
                        },
                        Ok(_) => {} // a late reply from an abandoned batch
                        Err(RecvTimeoutError::Timeout) => {}
                        Err(RecvTimeoutError::Disconnected) => {
                            return Err(PsoError::EvaluationPanicked {
                                particle: usize::MAX,
                                message: "all worker threads have exited".into(),
                            })
                        }
                    }
                }
                Ok(BatchOutcome::Done(results.into_iter().flatten().collect()))
            }
        }
    }
}

fn create_worker<O: Objective>(objective: &O, index: usize) -> Result<O::Worker> {
    match catch_unwind(AssertUnwindSafe(|| objective.new_worker())) {
        Ok(Ok(worker)) => Ok(worker),
        Ok(Err(e)) => Err(PsoError::Worker {
            worker: index,
            source: Box::new(e),
        }),
        Err(payload) => Err(PsoError::EvaluationPanicked {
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
            let particle = batch.next.fetch_add(1, Ordering::Relaxed);
            let Some(x) = batch.positions.get(particle) else {
                break;
            };
            let reply = catch_unwind(AssertUnwindSafe(|| objective.evaluate(&mut worker, x)))
                .map_err(|payload| panic_message(payload.as_ref()));
            if replies.send((batch.id, particle, reply)).is_err() {
                return;
            }
        }
    }
}

fn panic_message(payload: &(dyn std::any::Any + Send)) -> String {
    if let Some(s) = payload.downcast_ref::<&str>() {
        (*s).to_string()
    } else if let Some(s) = payload.downcast_ref::<String>() {
        s.clone()
    } else {
        "non-string panic payload".to_string()
    }
}
