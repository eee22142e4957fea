//! Black-box optimisation for tuning the exoskeleton controller: particle swarms and CMA-ES.
//!
//! Two swarm update rules ([`Variant`]):
//! * [`Variant::Seed`] — the report's Eq. 8-9 exactly as written (no inertia
//!   weight, global best), with a documented optional velocity clamp and bound
//!   handling; unclamped it diverges.
//! * [`Variant::Spso2011`] — Clerc's Standard PSO 2011 (default), optionally with its
//!   hypersphere drawn in coordinates scaled to the box ([`Spso2011Params::normalise`]).
//!
//! And [`Cmaes`], Hansen's CMA-ES with the tutorial's defaults, in coordinates scaled to the
//! box, with pycma's bound transform, Hansen's termination criteria and optional IPOP
//! restarts ([`CmaesConfig`]; its module documentation says why not the `cmaes` crate).
//!
//! Guarantees:
//! * **Deterministic across thread counts.** Iterations (generations) are synchronous; each
//!   particle draws from its own ChaCha8 stream (key from the run seed, stream =
//!   particle index), the topology from [`TOPOLOGY_STREAM`], CMA-ES from [`CMAES_STREAM`];
//!   bests are updated serially in order, ties to the lowest index. Same seed → the same
//!   bits with 1 or 16 threads, provided [`Objective::evaluate`] is a pure
//!   function of its input.
//! * **Resumable.** With a [`RunDir`], a complete checkpoint is replaced
//!   atomically after every iteration; [`Runner::resume`] continues bit-identically
//!   after a stop flag, Ctrl-C or `kill -9`.
//! * **Fitness convention.** [`Objective::goal`] says whether larger (default,
//!   the report's Eq. 10) or smaller (test functions) is better; non-finite
//!   fitness ranks worst and never aborts a run.
//!
//! Layers: [`Objective`] (what to optimise, with per-thread workers) →
//! [`Swarm`] or [`Cmaes`] (pure ask/tell state machines, behind [`Optimizer`]) → [`Runner`]
//! (parallel evaluation, run directory, stop flag, progress). With the Cargo feature `mpi`,
//! [`mpi::Cluster`] spreads the evaluations over MPI ranks ([`Runner::mpi`]), bit for bit as
//! on threads.
//!
//! # Example: an objective with a per-thread, `!Send` worker
//!
//! ```
//! use std::rc::Rc;
//! use optim::{Evaluation, Goal, Objective, Runner, PsoConfig, RunStatus};
//!
//! /// Stand-in for a co-simulation: the worker would hold FMU instances.
//! struct Walk;
//! struct Simulator { _fmu: Rc<()> } // Rc: not Send, like an FMU handle
//!
//! #[derive(Debug, thiserror::Error)]
//! #[error("could not instantiate the FMUs")]
//! struct InstantiateError;
//!
//! impl Objective for Walk {
//!     type Worker = Simulator;
//!     type Error = InstantiateError;
//!     fn bounds(&self) -> Vec<(f64, f64)> { vec![(0.0, 400.0), (0.0, 40.0)] } // N·m/rad, N·m·s/rad
//!     fn goal(&self) -> Goal { Goal::Maximize }
//!     fn metric_names(&self) -> Vec<String> { vec!["time".into(), "distance".into()] }
//!     fn new_worker(&self) -> Result<Simulator, InstantiateError> { Ok(Simulator { _fmu: Rc::new(()) }) }
//!     fn evaluate(&self, _sim: &mut Simulator, x: &[f64]) -> Evaluation {
//!         let (time, distance) = (10.0, x[0] / 40.0 - (x[1] - 20.0).abs() / 10.0);
//!         Evaluation::new(time * distance, vec![time, distance])
//!     }
//! }
//!
//! let outcome = Runner::new(&Walk, PsoConfig::new(20, 50, 7))?.threads(2).run()?;
//! assert_eq!(outcome.status, RunStatus::Completed);
//! let best = outcome.best().unwrap();
//! assert!(best.position[0] > 390.0 && (best.position[1] - 20.0).abs() < 1.0);
//! # Ok::<(), optim::OptimError>(())
//! ```

mod cmaes;
mod config;
mod error;
mod evaluator;
pub mod json_f64;
#[cfg(feature = "mpi")]
pub mod mpi;
mod objective;
mod optimizer;
mod recorder;
mod rng;
mod run_dir;
mod runner;
mod speedup;
mod swarm;
pub mod testfns;

pub use cmaes::{
    bound_transform, Cmaes, CmaesConfig, CmaesState, RunEnd, Termination, BOUND_ZONE, CMAES_STREAM,
    MAX_CONDITION, TOL_FUN, TOL_UP_SIGMA, TOL_X_FACTOR,
};
pub use config::{BoundHandling, PsoConfig, SeedParams, Spso2011Params, Variant};
pub use error::{OptimError, Result};
pub use evaluator::evaluate_batch;
pub use objective::{Evaluation, Goal, Objective, ProblemSignature};
pub use rng::{RngState, TOPOLOGY_STREAM};
pub use run_dir::{
    format_float, BestRecord, Checkpoint, NamedValues, RunConfig, RunDir, FORMAT_VERSION,
    HISTORY_FIXED_COLUMNS,
};
pub use optimizer::{GlobalBest, IterationRecord, Optimizer, OptimizerConfig, OptimizerState, Told};
pub use runner::{Progress, RunOutcome, RunStatus, RunTiming, Runner};
pub use speedup::{interleaved_speedup, InterleavedSpeedup};
pub use swarm::{ParticleState, Swarm, SwarmState};
