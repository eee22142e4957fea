//! Error type of the crate.

use std::path::PathBuf;

/// Everything that can go wrong when configuring, running, checkpointing or
/// resuming an optimisation (a swarm or a CMA-ES).
///
/// A bad fitness value is *not* an error: a non-finite fitness is ranked as the
/// worst possible value (see [`crate::Goal::worst`]).
#[derive(Debug, thiserror::Error)]
pub enum OptimError {
    /// A configuration value is out of range (particle count, coefficients, …).
    #[error("invalid optimiser configuration: {0}")]
    InvalidConfig(String),

    /// The objective's search box is unusable.
    #[error(
        "invalid bounds for dimension {dimension}: [{lower}, {upper}] (need finite lower < upper)"
    )]
    InvalidBounds {
        /// Index of the offending dimension.
        dimension: usize,
        /// Lower bound as reported by the objective.
        lower: f64,
        /// Upper bound as reported by the objective.
        upper: f64,
    },

    /// `Objective::dim()` disagrees with `Objective::bounds().len()`, or is zero.
    #[error(
        "objective reports dimension {dim} but {bounds} bounds (need dim == bounds.len() >= 1)"
    )]
    DimensionMismatch {
        /// Value of `Objective::dim()`.
        dim: usize,
        /// Number of bounds returned by `Objective::bounds()`.
        bounds: usize,
    },

    /// An evaluation carried a different number of metrics than `metric_names()`.
    #[error(
        "objective returned {got} metrics for particle {particle}, expected {expected} ({names:?})"
    )]
    MetricCount {
        /// Particle whose evaluation was malformed.
        particle: usize,
        /// Number of metrics declared by `Objective::metric_names()`.
        expected: usize,
        /// Number of metrics in the evaluation.
        got: usize,
        /// Declared metric names, to help locate the mistake.
        names: Vec<String>,
    },

    /// The number of evaluations handed to `tell` is not the number of positions asked for.
    #[error("expected {expected} evaluations (one per position asked for), got {got}")]
    EvaluationCount {
        /// Positions asked for.
        expected: usize,
        /// Number of evaluations received.
        got: usize,
    },

    /// `tell` was called without a preceding `ask`.
    #[error("tell() called twice without ask() in between")]
    TellWithoutAsk,

    /// `Objective::new_worker` failed (e.g. an FMU could not be instantiated).
    #[error("could not create evaluation worker {worker}: {source}")]
    Worker {
        /// Index of the worker thread (0-based).
        worker: usize,
        /// The objective's own error.
        source: Box<dyn std::error::Error + Send + Sync + 'static>,
    },

    /// `Objective::evaluate` (or `new_worker`) panicked. The run is aborted; the
    /// last checkpoint on disk stays valid.
    #[error("evaluation of particle {particle} panicked: {message}")]
    EvaluationPanicked {
        /// Particle being evaluated (`usize::MAX` when the panic came from `new_worker`).
        particle: usize,
        /// Panic payload when it was a string.
        message: String,
    },

    /// A file in the run directory could not be read or written.
    #[error("I/O error on {path}: {source}")]
    Io {
        /// File or directory concerned.
        path: PathBuf,
        /// Underlying error.
        source: std::io::Error,
    },

    /// A JSON file in the run directory could not be parsed.
    #[error("malformed {what} {path}: {source}")]
    Malformed {
        /// Which file it is ("checkpoint", "run config").
        what: &'static str,
        /// Path of the file.
        path: PathBuf,
        /// Parser error with line and column.
        source: serde_json::Error,
    },

    /// Writing `history.csv` failed.
    #[error("could not write {path}: {source}")]
    Csv {
        /// Path of the CSV file.
        path: PathBuf,
        /// Underlying error.
        source: csv::Error,
    },

    /// A fresh run was asked to use a directory that already holds a run.
    #[error(
        "run directory {0} already holds a run ({1} exists); resume it or choose another directory"
    )]
    RunDirInUse(PathBuf, &'static str),

    /// `resume` was asked for a directory without a checkpoint.
    #[error("{0} holds no checkpoint.json; nothing to resume")]
    NoCheckpoint(PathBuf),

    /// The checkpoint was written by an incompatible version of this crate.
    #[error("{path}: unsupported format version {found} (this build reads versions 2 to {supported})")]
    FormatVersion {
        /// File concerned.
        path: PathBuf,
        /// Version found in the file.
        found: u32,
        /// Version this build writes and reads.
        supported: u32,
    },

    /// The checkpoint parsed but is inconsistent (with itself, the run config or the objective).
    #[error("checkpoint does not match: {0}")]
    CheckpointMismatch(String),

    /// MPI cannot be used here (not started by a launcher, no thread support; feature `mpi`).
    #[error("MPI: {0}")]
    MpiLaunch(String),

    /// An MPI rank cannot evaluate, sent nonsense or fell silent (feature `mpi`). The run ends;
    /// its last checkpoint stays valid.
    #[error("MPI rank {rank} {message}")]
    MpiRank {
        /// The rank.
        rank: usize,
        /// What happened to it.
        message: String,
    },
}

/// Shorthand used throughout the crate.
pub type Result<T, E = OptimError> = std::result::Result<T, E>;

impl OptimError {
    pub(crate) fn io(path: impl Into<PathBuf>, source: std::io::Error) -> Self {
        OptimError::Io {
            path: path.into(),
            source,
        }
    }
}
