//! The run driver of either optimiser: parallel evaluation, run directory, stop flag, progress.

use std::sync::atomic::{AtomicBool, Ordering};
use std::time::{Duration, Instant};

use crate::error::{OptimError, Result};
use crate::evaluator::{BatchOutcome, Evaluator};
use crate::objective::{Objective, ProblemSignature};
use crate::optimizer::{GlobalBest, IterationRecord, Optimizer, OptimizerConfig};
use crate::recorder::{Record, Recorder};
use crate::run_dir::{
    BestRecord, Checkpoint, HistoryWriter, RunConfig, RunDir, FORMAT_VERSION,
};

/// Reported to the progress callback after every iteration.
#[derive(Debug, Clone, PartialEq)]
pub struct Progress {
    /// Completed iterations (CMA-ES: generations; 1-based count).
    pub iteration: usize,
    /// Completed evaluations.
    pub evaluations: u64,
    /// The most evaluations of the whole run ([`OptimizerConfig::evaluation_budget`]).
    pub evaluation_budget: u64,
    /// Best fitness so far.
    pub best_fitness: f64,
    /// Mean fitness of this iteration (finite values only).
    pub mean_fitness: f64,
    /// Evaluations per second of wall time in this iteration's batch.
    pub evaluations_per_second: f64,
    /// Whether the global best improved in this iteration.
    pub improved: bool,
}

/// How a run ended.
#[derive(Debug, Clone, Copy, PartialEq, Eq)]
pub enum RunStatus {
    /// All configured iterations are done (CMA-ES: the budget is spent, or a run met a
    /// termination criterion with no restart left).
    Completed,
    /// The stop flag was raised; the state was checkpointed and can be resumed.
    Interrupted,
}

/// Where the time of a run went (this session only; not part of the
/// deterministic record).
#[derive(Debug, Clone, Copy, Default, PartialEq)]
pub struct RunTiming {
    /// Total wall time of [`Runner::run`].
    pub wall: Duration,
    /// Waiting for batches of evaluations.
    pub evaluation: Duration,
    /// The optimiser's own arithmetic: moves or samples (`ask`) and updates (`tell`).
    pub optimizer_update: Duration,
    /// Writing history, best record and checkpoints: the time the optimiser waited for it
    /// (checkpoints and best records are written by a thread of their own while the next
    /// batch is evaluated; this counts handing them over and the wait for the last ones).
    pub recording: Duration,
    /// Evaluations performed in this session.
    pub evaluations: u64,
}

/// Result of [`Runner::run`].
#[derive(Debug, Clone)]
pub struct RunOutcome {
    /// Completed or interrupted.
    pub status: RunStatus,
    /// Final state and full history (what `checkpoint.json` holds).
    pub checkpoint: Checkpoint,
    /// Time accounting of this session.
    pub timing: RunTiming,
}

impl RunOutcome {
    /// Best so far.
    pub fn best(&self) -> Option<&GlobalBest> {
        self.checkpoint.state.best()
    }

    /// One record per completed iteration.
    pub fn history(&self) -> &[IterationRecord] {
        &self.checkpoint.history
    }
}

enum Output {
    Fresh {
        dir: RunDir,
        objective_info: serde_json::Value,
    },
    Resumed {
        dir: RunDir,
    },
}

impl Output {
    fn dir(&self) -> &RunDir {
        match self {
            Output::Fresh { dir, .. } | Output::Resumed { dir } => dir,
        }
    }
}

type ProgressHook<'a> = Box<dyn FnMut(&Progress) + 'a>;
type ParameterHook<'a> = Box<dyn Fn(&[f64]) -> serde_json::Value + 'a>;

/// A configured optimisation run, of a swarm ([`crate::PsoConfig`]) or a CMA-ES
/// ([`crate::CmaesConfig`]).
///
/// ```no_run
/// use std::sync::atomic::AtomicBool;
/// use optim::{testfns::{TestFunction, TestObjective}, CmaesConfig, Runner, RunDir};
///
/// # fn main() -> Result<(), optim::OptimError> {
/// static STOP: AtomicBool = AtomicBool::new(false);
/// let objective = TestObjective::new(TestFunction::Sphere, 30);
/// let outcome = Runner::new(&objective, CmaesConfig::new(100_000, 1))?
///     .threads(4)
///     .stop_flag(&STOP)
///     .on_progress(|p| eprintln!("{} {:e}", p.iteration, p.best_fitness))
///     .run_dir(RunDir::create("runs/sphere")?, serde_json::json!({"function": "sphere"}))
///     .run()?;
/// println!("best {:?}", outcome.best().map(|b| b.fitness));
/// # Ok(()) }
/// ```
pub struct Runner<'a, O: Objective> {
    objective: &'a O,
    optimizer: Optimizer,
    history: Vec<IterationRecord>,
    threads: usize,
    checkpoint_every: usize,
    stop: Option<&'a AtomicBool>,
    progress: Option<ProgressHook<'a>>,
    parameters: Option<ParameterHook<'a>>,
    output: Option<Output>,
    #[cfg(feature = "mpi")]
    cluster: Option<&'a crate::mpi::Cluster>,
}

impl<'a, O: Objective> Runner<'a, O> {
    /// A fresh run of `objective` (1 thread, no run directory, checkpoint every iteration).
    pub fn new(objective: &'a O, config: impl Into<OptimizerConfig>) -> Result<Self> {
        let problem = ProblemSignature::of(objective)?;
        let optimizer = Optimizer::new(config.into(), problem)?;
        Ok(Self::with_optimizer(objective, optimizer, Vec::new()))
    }

    /// Continues from an in-memory checkpoint (e.g. [`RunOutcome::checkpoint`]
    /// of an interrupted run). The objective must have the checkpoint's signature.
    pub fn from_checkpoint(objective: &'a O, checkpoint: Checkpoint) -> Result<Self> {
        let problem = ProblemSignature::of(objective)?;
        if problem != checkpoint.problem {
            return Err(OptimError::CheckpointMismatch(format!(
                "objective is {problem:?}, checkpoint was taken for {:?}",
                checkpoint.problem
            )));
        }
        if checkpoint.history.len() != checkpoint.state.iteration() {
            return Err(OptimError::CheckpointMismatch(format!(
                "{} history records for {} iterations",
                checkpoint.history.len(),
                checkpoint.state.iteration()
            )));
        }
        let metrics = problem.metric_names.len();
        let search = checkpoint.config.search_columns().len();
        if checkpoint
            .history
            .iter()
            .any(|r| r.metric_max.len() != metrics || r.metric_mean.len() != metrics || r.search.len() != search)
        {
            return Err(OptimError::CheckpointMismatch(format!(
                "history records do not have {metrics} metrics and {search} {} values",
                checkpoint.config.name()
            )));
        }
        let optimizer = Optimizer::from_state(checkpoint.config, problem, checkpoint.state)?;
        Ok(Self::with_optimizer(objective, optimizer, checkpoint.history))
    }

    /// Continues the run recorded in `dir` from its last checkpoint (or from
    /// the start if it was stopped before the first one). The result is
    /// bit-identical to an uninterrupted run. `objective` must match the run's
    /// recorded signature; rebuild it from [`RunDir::read_config`]'s
    /// `objective` description.
    pub fn resume(objective: &'a O, dir: RunDir) -> Result<Self> {
        let config = dir.read_config()?;
        let problem = ProblemSignature::of(objective)?;
        if problem != config.problem {
            return Err(OptimError::CheckpointMismatch(format!(
                "objective is {problem:?}, the run in {} was made for {:?}",
                dir.path().display(),
                config.problem
            )));
        }
        let mut pso = match dir.read_checkpoint()? {
            Some(checkpoint) => {
                if checkpoint.config != config.optimizer || checkpoint.problem != config.problem {
                    return Err(OptimError::CheckpointMismatch(format!(
                        "{} and {} describe different runs",
                        RunDir::CHECKPOINT,
                        RunDir::CONFIG
                    )));
                }
                Self::from_checkpoint(objective, checkpoint)?
            }
            None => Self::new(objective, config.optimizer)?,
        };
        pso.output = Some(Output::Resumed { dir });
        Ok(pso)
    }

    fn with_optimizer(objective: &'a O, optimizer: Optimizer, history: Vec<IterationRecord>) -> Self {
        Runner {
            objective,
            optimizer,
            history,
            threads: 1,
            checkpoint_every: 1,
            stop: None,
            progress: None,
            parameters: None,
            output: None,
            #[cfg(feature = "mpi")]
            cluster: None,
        }
    }

    /// Number of worker threads (default 1; 0 = all available cores). Does not
    /// change the result.
    pub fn threads(mut self, threads: usize) -> Self {
        self.threads = if threads == 0 {
            std::thread::available_parallelism().map_or(1, |n| n.get())
        } else {
            threads
        };
        self
    }

    /// Evaluates on every rank of `cluster` as well (this must be rank 0; the others run
    /// [`crate::mpi::Cluster::serve`]), each with its own threads; this rank keeps `threads`
    /// of its own (at least one). Does not change the result.
    #[cfg(feature = "mpi")]
    pub fn mpi(mut self, cluster: &'a crate::mpi::Cluster) -> Self {
        self.cluster = Some(cluster);
        self
    }

    /// Write `checkpoint.json` after every `n`-th iteration of this session
    /// (default 1, i.e. after every iteration), and always at the end and on
    /// interruption. Does not change the result, only how much work a crash
    /// can lose.
    pub fn checkpoint_every(mut self, n: usize) -> Self {
        self.checkpoint_every = n.max(1);
        self
    }

    /// Flag polled between evaluations and iterations (wire Ctrl-C to it). When
    /// raised, the run checkpoints and returns [`RunStatus::Interrupted`]; a
    /// partially evaluated iteration is discarded and redone on resume.
    pub fn stop_flag(mut self, stop: &'a AtomicBool) -> Self {
        self.stop = Some(stop);
        self
    }

    /// Called after every iteration (on the calling thread).
    pub fn on_progress(mut self, callback: impl FnMut(&Progress) + 'a) -> Self {
        self.progress = Some(Box::new(callback));
        self
    }

    /// Maps a position to named parameters for `best.json` (e.g. the controller's
    /// knot angles, stiffnesses and dampings).
    pub fn parameters(mut self, hook: impl Fn(&[f64]) -> serde_json::Value + 'a) -> Self {
        self.parameters = Some(Box::new(hook));
        self
    }

    /// Records a fresh run in `dir` (`config.json` with `objective_info`,
    /// checkpoints, `history.csv`, `best.json`). For a resumed run the
    /// directory is already set and this replaces it.
    pub fn run_dir(mut self, dir: RunDir, objective_info: serde_json::Value) -> Self {
        self.output = Some(Output::Fresh {
            dir,
            objective_info,
        });
        self
    }

    /// The optimiser in its current state.
    pub fn optimizer(&self) -> &Optimizer {
        &self.optimizer
    }

    /// Runs until all iterations are done or the stop flag is raised.
    pub fn run(mut self) -> Result<RunOutcome> {
        let started = Instant::now();
        let mut timing = RunTiming::default();
        let metric_names = self.optimizer.problem().metric_names.clone();
        let search_columns = self.optimizer.config().search_columns();

        let mut history_writer = match &self.output {
            Some(Output::Fresh {
                dir,
                objective_info,
            }) => {
                dir.write_config(&RunConfig {
                    format_version: FORMAT_VERSION,
                    optimizer: self.optimizer.config(),
                    problem: self.optimizer.problem().clone(),
                    objective: objective_info.clone(),
                })?;
                let writer = dir.restart_history(search_columns, &metric_names, &self.history)?;
                self.write_checkpoint()?;
                Some(writer)
            }
            Some(Output::Resumed { dir }) => {
                Some(dir.restart_history(search_columns, &metric_names, &self.history)?)
            }
            None => None,
        };
        timing.recording += started.elapsed();

        let status = if self.optimizer.is_finished() {
            RunStatus::Completed
        } else {
            let objective = self.objective;
            let threads = self.threads;
            let stop = self.stop;
            #[cfg(feature = "mpi")]
            let cluster = self.cluster;
            std::thread::scope(|scope| -> Result<RunStatus> {
                #[cfg(feature = "mpi")]
                let mut evaluator = match cluster {
                    Some(cluster) => Evaluator::start_mpi(scope, objective, threads, stop, cluster)?,
                    None => Evaluator::start(scope, objective, threads, stop)?,
                };
                #[cfg(not(feature = "mpi"))]
                let mut evaluator = Evaluator::start(scope, objective, threads, stop)?;
                let mut recorder = self
                    .output
                    .as_ref()
                    .map(|output| Recorder::start(scope, output.dir().clone()));
                let status = self.drive(
                    &mut evaluator,
                    recorder.as_mut(),
                    history_writer.as_mut(),
                    &metric_names,
                    &mut timing,
                );
                // Every record handed over is on disk before the run returns, also after an
                // error (whose report comes first).
                let t = Instant::now();
                let written = recorder.as_mut().map_or(Ok(()), Recorder::finish);
                timing.recording += t.elapsed();
                let status = status?;
                written?;
                Ok(status)
            })?
        };

        timing.wall = started.elapsed();
        Ok(RunOutcome {
            status,
            checkpoint: Checkpoint {
                format_version: FORMAT_VERSION,
                config: self.optimizer.config(),
                problem: self.optimizer.problem().clone(),
                state: self.optimizer.state(),
                history: self.history,
            },
            timing,
        })
    }

    fn stop_requested(&self) -> bool {
        self.stop.is_some_and(|s| s.load(Ordering::Relaxed))
    }

    fn drive(
        &mut self,
        evaluator: &mut Evaluator<'_, O>,
        mut recorder: Option<&mut Recorder<'_>>,
        mut history_writer: Option<&mut HistoryWriter>,
        metric_names: &[String],
        timing: &mut RunTiming,
    ) -> Result<RunStatus> {
        let evaluation_budget = self.optimizer.config().evaluation_budget();
        let mut since_checkpoint = 0usize;
        loop {
            // Finished first: a stop asked for after the last iteration's checkpoint does not
            // turn a complete run into an interrupted one.
            if self.optimizer.is_finished() {
                return Ok(RunStatus::Completed);
            }
            if self.stop_requested() {
                self.record_checkpoint(recorder.as_deref_mut())?;
                return Ok(RunStatus::Interrupted);
            }

            let t = Instant::now();
            self.optimizer.ask();
            let incumbents = self.optimizer.incumbents();
            timing.optimizer_update += t.elapsed();

            let t = Instant::now();
            let outcome = evaluator.evaluate(self.optimizer.ask(), &incumbents)?;
            let batch_time = t.elapsed();
            timing.evaluation += batch_time;
            let evaluations = match outcome {
                BatchOutcome::Done(e) => e,
                BatchOutcome::Stopped => {
                    // The moved positions are saved as awaiting evaluation.
                    self.record_checkpoint(recorder.as_deref_mut())?;
                    return Ok(RunStatus::Interrupted);
                }
            };
            timing.evaluations += evaluations.len() as u64;

            let t = Instant::now();
            let told = self.optimizer.tell(&evaluations)?;
            timing.optimizer_update += t.elapsed();

            let t = Instant::now();
            if let Some(writer) = history_writer.as_deref_mut() {
                writer.append(&told.record)?;
            }
            self.history.push(told.record.clone());
            let iteration = self.optimizer.iteration();
            since_checkpoint += 1;
            if let Some(recorder) = recorder.as_deref_mut() {
                let mut record = Record::default();
                if told.improved {
                    if let Some(best) = self.optimizer.best() {
                        let parameters = self.parameters.as_ref().map(|hook| hook(&best.position));
                        record.best = Some(Box::new(BestRecord::new(best, metric_names, parameters)));
                    }
                }
                if since_checkpoint >= self.checkpoint_every || self.optimizer.is_finished() {
                    record.checkpoint = Some(self.checkpoint());
                    since_checkpoint = 0;
                }
                if record.best.is_some() || record.checkpoint.is_some() {
                    recorder.submit(record)?;
                }
            }
            timing.recording += t.elapsed();

            if let Some(progress) = self.progress.as_mut() {
                let seconds = batch_time.as_secs_f64();
                progress(&Progress {
                    iteration,
                    evaluations: self.optimizer.evaluations(),
                    evaluation_budget,
                    best_fitness: told.record.best_fitness,
                    mean_fitness: told.record.mean_fitness,
                    evaluations_per_second: if seconds > 0.0 {
                        evaluations.len() as f64 / seconds
                    } else {
                        f64::INFINITY
                    },
                    improved: told.improved,
                });
            }
        }
    }

    /// Hands the present state to the writer thread.
    fn record_checkpoint(&self, recorder: Option<&mut Recorder<'_>>) -> Result<()> {
        let Some(recorder) = recorder else {
            return Ok(());
        };
        recorder.submit(Record {
            best: None,
            checkpoint: Some(self.checkpoint()),
        })
    }

    /// The present state as a checkpoint (a copy: the optimiser moves on while it is written).
    fn checkpoint(&self) -> Box<Checkpoint> {
        Box::new(Checkpoint {
            format_version: FORMAT_VERSION,
            config: self.optimizer.config(),
            problem: self.optimizer.problem().clone(),
            state: self.optimizer.state(),
            history: self.history.clone(),
        })
    }

    /// Writes the present state at once (before the run's threads start).
    fn write_checkpoint(&self) -> Result<()> {
        let Some(output) = &self.output else {
            return Ok(());
        };
        output.dir().write_checkpoint(&self.checkpoint())
    }
}
