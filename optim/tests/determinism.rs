//! Same seed → bit-identical results for any thread count, and workers that
//! live on their own thread for the whole run.

use std::cell::Cell;
use std::collections::HashSet;
use std::sync::atomic::{AtomicUsize, Ordering};
use std::sync::Mutex;
use std::thread::ThreadId;
use std::time::Duration;

use optim::testfns::TestFunction;
use optim::{CmaesConfig, Evaluation, Objective, OptimError, OptimizerConfig, PsoConfig, Runner, SeedParams, Variant};

/// Rastrigin with metrics, a per-evaluation sleep that varies with the
/// position (so threads finish out of order), and bookkeeping of the workers.
struct Shuffled {
    dim: usize,
    workers_created: AtomicUsize,
    worker_threads: Mutex<HashSet<ThreadId>>,
}

/// Deliberately `!Send` (holds a `Cell` and a thread id checked on every use),
/// like an FMU instance.
struct PinnedWorker {
    thread: ThreadId,
    evaluations: Cell<u64>,
    _not_send: std::marker::PhantomData<*const ()>,
}

impl Objective for Shuffled {
    type Worker = PinnedWorker;
    type Error = std::convert::Infallible;

    fn bounds(&self) -> Vec<(f64, f64)> {
        vec![(-5.12, 5.12); self.dim]
    }
    fn metric_names(&self) -> Vec<String> {
        vec!["value".into(), "first_coordinate".into()]
    }
    fn goal(&self) -> optim::Goal {
        optim::Goal::Minimize
    }
    fn new_worker(&self) -> Result<PinnedWorker, Self::Error> {
        self.workers_created.fetch_add(1, Ordering::SeqCst);
        let thread = std::thread::current().id();
        self.worker_threads.lock().unwrap().insert(thread);
        Ok(PinnedWorker {
            thread,
            evaluations: Cell::new(0),
            _not_send: std::marker::PhantomData,
        })
    }
    fn evaluate(&self, worker: &mut PinnedWorker, x: &[f64]) -> Evaluation {
        assert_eq!(
            worker.thread,
            std::thread::current().id(),
            "worker moved between threads"
        );
        worker.evaluations.set(worker.evaluations.get() + 1);
        let jitter_us = (x[0].abs() * 1000.0) as u64 % 200;
        std::thread::sleep(Duration::from_micros(jitter_us));
        let value = TestFunction::Rastrigin.value(x);
        // A NaN now and then exercises the "non-finite is worst" path in every thread.
        let fitness = if x[1] > 4.5 { f64::NAN } else { value };
        Evaluation::new(fitness, vec![value, x[0]])
    }
}

fn shuffled() -> Shuffled {
    Shuffled {
        dim: 6,
        workers_created: AtomicUsize::new(0),
        worker_threads: Mutex::new(HashSet::new()),
    }
}

fn final_state_json(variant: Variant, threads: usize) -> String {
    final_state_json_of(PsoConfig::new(24, 30, 77).with_variant(variant).into(), threads)
}

fn final_state_json_of(config: OptimizerConfig, threads: usize) -> String {
    let objective = shuffled();
    let outcome = Runner::new(&objective, config)
        .unwrap()
        .threads(threads)
        .run()
        .unwrap();
    assert_eq!(
        objective.workers_created.load(Ordering::SeqCst),
        threads,
        "one worker per thread per run"
    );
    let caller = std::thread::current().id();
    let threads_used = objective.worker_threads.lock().unwrap();
    assert_eq!(threads_used.len(), threads);
    assert_eq!(
        threads_used.contains(&caller),
        threads == 1,
        "1 thread evaluates inline"
    );
    serde_json::to_string(&outcome.checkpoint).unwrap()
}

#[test]
fn spso2011_is_bit_identical_for_1_2_4_threads() {
    let one = final_state_json(Variant::default(), 1);
    assert_eq!(one, final_state_json(Variant::default(), 2));
    assert_eq!(one, final_state_json(Variant::default(), 4));
}

#[test]
fn seed_variant_is_bit_identical_for_1_2_4_threads() {
    let v = Variant::Seed(SeedParams::default());
    let one = final_state_json(v.clone(), 1);
    assert_eq!(one, final_state_json(v.clone(), 2));
    assert_eq!(one, final_state_json(v, 4));
}

/// CMA-ES with restarts (the flat NaN region of `Shuffled` and Rastrigin's minima end runs):
/// the same bits on 1, 2 and 4 threads.
#[test]
fn cmaes_is_bit_identical_for_1_2_4_threads() {
    let config: OptimizerConfig = CmaesConfig::new(6000, 77).with_restarts(3).into();
    let one = final_state_json_of(config.clone(), 1);
    assert_eq!(one, final_state_json_of(config.clone(), 2));
    assert_eq!(one, final_state_json_of(config, 4));
    let checkpoint: serde_json::Value = serde_json::from_str(&one).unwrap();
    assert!(checkpoint["state"]["cmaes"]["restart"].as_u64().unwrap() >= 1, "no restart: {}", checkpoint["state"]["cmaes"]["ends"]);
}

#[test]
fn different_seeds_give_different_runs() {
    let objective = shuffled();
    let run = |seed| {
        let outcome = Runner::new(&objective, PsoConfig::new(8, 3, seed))
            .unwrap()
            .run()
            .unwrap();
        serde_json::to_string(&outcome.checkpoint.state).unwrap()
    };
    assert_ne!(run(1), run(2));
}

/// An objective whose workers cannot be created (e.g. a missing FMU).
struct Unavailable;

#[derive(Debug, thiserror::Error)]
#[error("body.fmu not found")]
struct Missing;

impl Objective for Unavailable {
    type Worker = ();
    type Error = Missing;
    fn bounds(&self) -> Vec<(f64, f64)> {
        vec![(0.0, 1.0)]
    }
    fn new_worker(&self) -> Result<(), Missing> {
        Err(Missing)
    }
    fn evaluate(&self, _: &mut (), _: &[f64]) -> Evaluation {
        Evaluation::fitness_only(0.0)
    }
}

/// An objective that panics on part of the box.
struct Panicky;

impl Objective for Panicky {
    type Worker = ();
    type Error = std::convert::Infallible;
    fn bounds(&self) -> Vec<(f64, f64)> {
        vec![(0.0, 1.0)]
    }
    fn new_worker(&self) -> Result<(), Self::Error> {
        Ok(())
    }
    fn evaluate(&self, _: &mut (), x: &[f64]) -> Evaluation {
        if x[0] > 0.5 {
            panic!("simulation bug at {}", x[0]);
        }
        Evaluation::fitness_only(x[0])
    }
}

#[test]
fn worker_creation_failure_and_panics_are_errors_not_hangs() {
    for threads in [1, 3] {
        let err = Runner::new(&Unavailable, PsoConfig::new(4, 2, 1))
            .unwrap()
            .threads(threads)
            .run()
            .unwrap_err();
        assert!(matches!(err, OptimError::Worker { .. }), "{err}");
        assert!(err.to_string().contains("body.fmu not found"), "{err}");

        let err = Runner::new(&Panicky, PsoConfig::new(16, 2, 1))
            .unwrap()
            .threads(threads)
            .run()
            .unwrap_err();
        match err {
            OptimError::EvaluationPanicked { message, .. } => {
                assert!(message.contains("simulation bug"), "{message}")
            }
            other => panic!("unexpected {other}"),
        }
    }
}

/// The interleaved speed-up measurement runs the ordinary swarm: its best is the best of an
/// ordinary run with the same seed, its iterations all done, its times positive.
#[test]
fn interleaved_speedup_runs_the_same_swarm_as_an_ordinary_run() {
    let objective = shuffled();
    let config = PsoConfig::new(12, 8, 5);
    let ordinary = Runner::new(&objective, config.clone()).unwrap().threads(2).run().unwrap();
    let measured = optim::interleaved_speedup(&objective, config, 2, None).unwrap();
    assert_eq!(measured.iterations, 8);
    let cmaes = CmaesConfig::new(100, 5);
    let ordinary_cmaes = Runner::new(&objective, cmaes.clone()).unwrap().threads(2).run().unwrap();
    let measured_cmaes = optim::interleaved_speedup(&objective, cmaes, 2, None).unwrap();
    assert_eq!(measured_cmaes.best_fitness.map(f64::to_bits), ordinary_cmaes.best().map(|b| b.fitness.to_bits()));
    assert_eq!(measured.threads, 2);
    assert_eq!(measured.best_fitness.map(f64::to_bits), ordinary.best().map(|b| b.fitness.to_bits()));
    assert!(measured.one_thread > Duration::ZERO && measured.many_threads > Duration::ZERO);
    assert!(measured.speedup().is_finite() && measured.speedup() > 0.0);
    // The workers' evaluating time fits in their wall time.
    assert!(measured.many_threads_busy > Duration::ZERO);
    assert!(measured.utilisation() > 0.0 && measured.utilisation() <= 1.0, "{measured:?}");
    assert!(measured.slowdown() > 0.0, "{measured:?}");
}

/// Scores that depend on the worker (here: on which worker it is, numbered as created) differ
/// between the 1-thread and the many-thread evaluation of a batch: an error, not a number.
/// (Counting each worker's evaluations instead could not fail when one of the two workers
/// happens to take the whole batch in order, as it did on a loaded CI machine.)
#[derive(Default)]
struct WorkerDependent {
    workers_created: std::sync::atomic::AtomicU64,
}

impl Objective for WorkerDependent {
    type Worker = u64;
    type Error = std::convert::Infallible;
    fn bounds(&self) -> Vec<(f64, f64)> {
        vec![(-1.0, 1.0); 2]
    }
    fn new_worker(&self) -> Result<u64, Self::Error> {
        Ok(self.workers_created.fetch_add(1, std::sync::atomic::Ordering::SeqCst))
    }
    fn evaluate(&self, worker: &mut u64, x: &[f64]) -> Evaluation {
        Evaluation::new(x[0] * x[0] + *worker as f64, Vec::new())
    }
}

#[test]
fn interleaved_speedup_refuses_a_non_deterministic_objective() {
    let error = optim::interleaved_speedup(&WorkerDependent::default(), PsoConfig::new(6, 3, 1), 2, None).unwrap_err();
    assert!(error.to_string().contains("not deterministic"), "{error}");
}
