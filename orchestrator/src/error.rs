//! Error types. Every error names the file, FMU instance or variable it is about, so that a
//! message printed by the CLI is enough to find the fault without a debugger.

use std::path::PathBuf;

/// Why an FMU archive could not be imported.
#[derive(Debug, thiserror::Error)]
pub enum ImportError {
    #[error("cannot read FMU file {path}: {source}{}", build_hint(source))]
    Io {
        path: PathBuf,
        #[source]
        source: std::io::Error,
    },
    #[error("{path} is not a valid FMU (zip) archive: {source}")]
    Zip {
        path: PathBuf,
        #[source]
        source: zip::result::ZipError,
    },
    #[error("{path}: archive entry {entry:?} would be extracted outside the directory it is unpacked into (path traversal); refusing to import")]
    PathTraversal { path: PathBuf, entry: String },
    #[error("{path}: archive entry {entry:?} is a symbolic link; FMUs must not contain links")]
    Symlink { path: PathBuf, entry: String },
    #[error("{path}: archive would unpack to more than {limit_bytes} bytes (entry {entry:?}); refusing to import")]
    TooLarge {
        path: PathBuf,
        entry: String,
        limit_bytes: u64,
    },
    #[error("{path}: archive has more than {limit} entries; refusing to import")]
    TooManyEntries { path: PathBuf, limit: usize },
    #[error("{path}: cannot extract into a temporary directory: {source}")]
    Extract {
        path: PathBuf,
        #[source]
        source: std::io::Error,
    },
    #[error("{path}: no modelDescription.xml at the archive root")]
    MissingModelDescription { path: PathBuf },
    #[error("{path}: modelDescription.xml is not a valid FMI model description: {message}")]
    ModelDescription { path: PathBuf, message: String },
    #[error("{path}: fmiVersion is {found:?}; only FMI 2.0 and FMI 3.0 are supported")]
    FmiVersion { path: PathBuf, found: String },
    /// `offers`: the interfaces it has instead, e.g. "Model Exchange only".
    #[error("{path}: the FMU does not support Co-Simulation (no <CoSimulation> element: {offers})")]
    NotCoSimulation { path: PathBuf, offers: String },
    /// An FMI 3.0 feature this master cannot drive (arrays, clocks, structural parameters...),
    /// refused when the model description is read, before anything runs.
    #[error("{path}: {feature} is not supported by this co-simulation master")]
    Unsupported { path: PathBuf, feature: String },
    #[error("{path}: variable {name:?}: {problem}")]
    Variable {
        path: PathBuf,
        name: String,
        problem: String,
    },
    #[error("{path}: no binary for this platform: expected {expected}")]
    MissingBinary { path: PathBuf, expected: String },
    #[error("{path}: {message}")]
    Fmi { path: PathBuf, message: String },
}

/// A call into an FMU instance (or an in-process model) failed.
#[derive(Debug, Clone, thiserror::Error)]
#[error("instance {instance:?}: {call} failed: {status}")]
pub struct SlaveError {
    pub instance: String,
    /// The FMI function (or its in-process equivalent), e.g. `fmi2DoStep`.
    pub call: &'static str,
    /// The status or message the slave returned.
    pub status: String,
}

/// A system description is unusable. Each variant names what is wrong and where.
#[derive(Debug, thiserror::Error)]
pub enum SystemError {
    #[error("cannot read system file {path}: {source}")]
    Io {
        path: PathBuf,
        #[source]
        source: std::io::Error,
    },
    #[error("system file {path}: {message}")]
    Parse { path: PathBuf, message: String },
    #[error("system: {0}")]
    Invalid(String),
    #[error("system: unknown FMU instance {instance:?} in {context} (known: {known})")]
    UnknownInstance {
        instance: String,
        context: String,
        known: String,
    },
    #[error("system: FMU {instance:?} has no variable {variable:?} (used in {context}){}", did_you_mean(.closest))]
    UnknownVariable {
        instance: String,
        variable: String,
        context: String,
        /// The FMU's variable whose name is nearest, when one is near enough to be the intent.
        closest: Option<String>,
    },
    #[error("system: {instance}.{variable} has causality {found}, but {context} needs {expected}")]
    Causality {
        instance: String,
        variable: String,
        found: String,
        expected: String,
        context: String,
    },
    #[error("system: connection {from} -> {to}: type mismatch ({from_type} vs {to_type})")]
    TypeMismatch {
        from: String,
        to: String,
        from_type: String,
        to_type: String,
    },
    #[error("system: input {input} is fed twice (by {first} and by {second})")]
    InputFedTwice {
        input: String,
        first: String,
        second: String,
    },
    #[error("system: value for {instance}.{variable} is unusable: {problem}")]
    BadValue {
        instance: String,
        variable: String,
        problem: String,
    },
    #[error("system: connection {from} -> {to}: {var_type} values cannot be exchanged (the master carries Real values only, FMI 3.0's Float64)")]
    UnsupportedConnection {
        from: String,
        to: String,
        var_type: String,
    },
    #[error("system: algebraic loop through direct-feedthrough outputs: {0}")]
    AlgebraicLoop(String),
    #[error(transparent)]
    Import(#[from] ImportError),
    #[error(transparent)]
    Ssp(#[from] SspError),
}

/// An SSP package or `SystemStructure.ssd` cannot be read, or a system cannot be exported as
/// one. Each variant names the file and the element (component, connector, connection).
#[derive(Debug, thiserror::Error)]
pub enum SspError {
    #[error("cannot read {path}: {source}")]
    Io {
        path: PathBuf,
        #[source]
        source: std::io::Error,
    },
    #[error("{path}: no SystemStructure.ssd at the root of the SSP package")]
    MissingSsd { path: PathBuf },
    #[error("{path}: malformed XML at byte {position}: {message}")]
    Xml {
        path: PathBuf,
        position: u64,
        message: String,
    },
    #[error("{path}: {element}: {problem}")]
    Element {
        path: PathBuf,
        /// The element, e.g. `<ssd:Component name="body">`.
        element: String,
        problem: String,
    },
    #[error("{path}: component {component:?}: FMU {fmu} does not exist (source {source_attribute:?})")]
    MissingFmu {
        path: PathBuf,
        component: String,
        source_attribute: String,
        fmu: PathBuf,
    },
    #[error("{path}: {context}: no component {component:?} (components: {known})")]
    UnknownComponent {
        path: PathBuf,
        component: String,
        context: String,
        known: String,
    },
    #[error("{path}: {context}: component {component:?} has no connector {connector:?}")]
    UnknownConnector {
        path: PathBuf,
        component: String,
        connector: String,
        context: String,
    },
    #[error("{path}: connector {component}.{connector}: the SSD declares it {declared}, but in {fmu} it is {found}")]
    ConnectorMismatch {
        path: PathBuf,
        component: String,
        connector: String,
        declared: String,
        found: String,
        fmu: PathBuf,
    },
    #[error("{path}: connection {from} -> {to}: type mismatch ({from_type} vs {to_type})")]
    ConnectionTypeMismatch {
        path: PathBuf,
        from: String,
        to: String,
        from_type: String,
        to_type: String,
    },
    #[error("{path} is not a valid SSP (zip) archive: {source}")]
    Zip {
        path: PathBuf,
        #[source]
        source: zip::result::ZipError,
    },
    /// Unpacking the package failed (path traversal, links, size limits, disk).
    #[error(transparent)]
    Archive(ImportError),
    /// A component's FMU is unusable.
    #[error("{path}: component {component:?}: {source}")]
    Fmu {
        path: PathBuf,
        component: String,
        #[source]
        source: ImportError,
    },
    #[error("SSP export: {0}")]
    Export(String),
    #[error("writing {path}: {message}")]
    Write { path: PathBuf, message: String },
}

/// Top-level error of the library and the CLI.
#[derive(Debug, thiserror::Error)]
pub enum Error {
    #[error(transparent)]
    Import(#[from] ImportError),
    #[error(transparent)]
    System(#[from] SystemError),
    #[error(transparent)]
    Slave(#[from] SlaveError),
    #[error("controller parameters {path}: {message}")]
    Parameters { path: PathBuf, message: String },
    #[error("{context}: {source}")]
    Io {
        context: String,
        #[source]
        source: std::io::Error,
    },
    #[error("plot {path}: {message}")]
    Plot { path: PathBuf, message: String },
    #[error("optimisation: {0}")]
    Optimize(String),
    #[error("battery {path}: {message}")]
    Battery { path: PathBuf, message: String },
    #[error("subject {path}: {message}")]
    Subject { path: PathBuf, message: String },
    #[error("study {path}: {message}")]
    Study { path: PathBuf, message: String },
    /// A recorded CSV read back (`orchestrator view`) is unusable; `line` is 1-based (the
    /// header is line 1), `None` when the fault is the file as a whole.
    #[error("walk CSV {path}{}: {message}", line.map(|l| format!(", line {l}")).unwrap_or_default())]
    Csv {
        path: PathBuf,
        line: Option<u64>,
        message: String,
    },
    #[error("{0}")]
    Usage(String),
}

impl Error {
    pub(crate) fn io(context: impl Into<String>, source: std::io::Error) -> Self {
        Error::Io {
            context: context.into(),
            source,
        }
    }
}

/// What a newcomer who has not built the FMUs yet should do next.
fn build_hint(source: &std::io::Error) -> &'static str {
    if source.kind() == std::io::ErrorKind::NotFound {
        " (build the FMUs with `cargo xtask fmu`, or point --fmu-dir or ORCHESTRATOR_FMU_DIR at a directory that holds them)"
    } else {
        ""
    }
}

fn did_you_mean(closest: &Option<String>) -> String {
    closest.as_ref().map(|name| format!("; did you mean {name:?}?")).unwrap_or_default()
}

/// The name among `candidates` nearest to `name` (Damerau-Levenshtein distance, the first of
/// equals), if it is near enough to be a typo: at most a third of the name's length, and at
/// least 1, edits away.
pub fn closest_name<'a>(name: &str, candidates: impl IntoIterator<Item = &'a str>) -> Option<String> {
    let limit = (name.chars().count() / 3).max(1);
    candidates
        .into_iter()
        .map(|candidate| (strsim::damerau_levenshtein(name, candidate), candidate))
        .filter(|&(distance, _)| distance <= limit)
        .min_by_key(|&(distance, _)| distance)
        .map(|(_, candidate)| candidate.to_owned())
}
