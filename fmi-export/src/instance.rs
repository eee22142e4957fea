//! One FMU instance: the model, the Co-Simulation state machine around it, the importer's
//! logger, and the per-type lookup tables that make get/set O(1).
//!
//! This is the core shared by the two C surfaces, [`crate::fmi2`] and [`crate::fmi3`] (as
//! Reference-FMUs' `cosimulation.c` under `fmi2Functions.c` and `fmi3Functions.c`). It speaks
//! in `fmi2Status`, whose first five values FMI 3.0's `fmi3Status` repeats; what differs
//! between the versions is held in [`Api`]: the names its messages use, how value references
//! number the variables, and the logger's calling convention.

use std::ffi::{CStr, CString};

use serde::{Deserialize, Serialize};

use crate::model_description::LOG_CATEGORIES;
use crate::types::*;
use crate::variables::{Access, Accessor, Causality, Initial, Variability, Variable};
use crate::{FmuModel, ModelError};
use crate::runs;

/// The states of the FMI 2.0 Co-Simulation state machine (FMI 2.0 section 4.2.4) that this
/// synchronous slave can reach, as bits so that each function's allowed states are one mask.
/// `stepInProgress` and `stepCanceled` are never reached: `fmi2DoStep` never returns
/// `fmi2Pending`.
#[derive(Debug, Clone, Copy, PartialEq, Eq, Serialize, Deserialize)]
#[repr(u32)]
pub enum SlaveState {
    Instantiated = 1 << 0,
    InitializationMode = 1 << 1,
    StepComplete = 1 << 2,
    StepFailed = 1 << 3,
    Terminated = 1 << 4,
    Error = 1 << 5,
    Fatal = 1 << 6,
}

impl SlaveState {
    const ALL: [SlaveState; 7] = [
        SlaveState::Instantiated,
        SlaveState::InitializationMode,
        SlaveState::StepComplete,
        SlaveState::StepFailed,
        SlaveState::Terminated,
        SlaveState::Error,
        SlaveState::Fatal,
    ];

    /// The state's bit.
    pub const fn bit(self) -> u32 {
        self as u32
    }

    /// The names of the states in `mask`, for error messages.
    pub fn names(mask: u32) -> String {
        let names: Vec<String> =
            Self::ALL.iter().filter(|s| mask & s.bit() != 0).map(|s| format!("{s:?}")).collect();
        if names.is_empty() {
            "no state".to_string()
        } else {
            names.join(", ")
        }
    }
}

/// Allowed-state masks, one per function (FMI 2.0 section 4.2.4, table of the CS state
/// machine). Functions missing here are allowed in every state.
pub mod mask {
    use super::SlaveState::*;

    const fn bits(states: &[super::SlaveState]) -> u32 {
        let mut mask = 0;
        let mut i = 0;
        while i < states.len() {
            mask |= states[i].bit();
            i += 1;
        }
        mask
    }

    /// Every state but Fatal (after a fatal error only fmi2FreeInstance is sensible).
    pub const NOT_FATAL: u32 = bits(&[Instantiated, InitializationMode, StepComplete, StepFailed, Terminated, Error]);
    pub const SET_DEBUG_LOGGING: u32 = NOT_FATAL;
    pub const SETUP_EXPERIMENT: u32 = bits(&[Instantiated]);
    pub const ENTER_INITIALIZATION_MODE: u32 = bits(&[Instantiated]);
    pub const EXIT_INITIALIZATION_MODE: u32 = bits(&[InitializationMode]);
    pub const TERMINATE: u32 = bits(&[StepComplete, StepFailed]);
    pub const RESET: u32 = NOT_FATAL;
    pub const GET: u32 = bits(&[InitializationMode, StepComplete, StepFailed, Terminated, Error]);
    /// The function-level mask of fmi2Set*; each variable narrows it further
    /// (see [`super::settable_states`]).
    pub const SET: u32 = bits(&[Instantiated, InitializationMode, StepComplete]);
    pub const FMU_STATE: u32 = NOT_FATAL;
    pub const DIRECTIONAL_DERIVATIVE: u32 = bits(&[InitializationMode, StepComplete, StepFailed, Terminated, Error]);
    pub const SET_REAL_INPUT_DERIVATIVES: u32 = bits(&[Instantiated, InitializationMode, StepComplete]);
    pub const GET_REAL_OUTPUT_DERIVATIVES: u32 = bits(&[StepComplete, StepFailed, Terminated, Error]);
    pub const DO_STEP: u32 = bits(&[StepComplete]);
    /// Only `stepInProgress`, which this synchronous slave never enters.
    pub const CANCEL_STEP: u32 = 0;
    pub const GET_STATUS: u32 = bits(&[StepComplete, StepFailed, Terminated]);
}

/// Allowed-state masks of the FMI 3.0 functions that differ from FMI 2.0's (FMI 3.0 section
/// 4.3.1, the Co-Simulation state machine without Event Mode, which this FMU does not have:
/// `hasEventMode="false"`). StepComplete is FMI 3.0's Step Mode and StepFailed the state after
/// a discarded step (Reference-FMUs' StepDiscarded). The rest ([`mask::SET_DEBUG_LOGGING`],
/// [`mask::RESET`], [`mask::SET`], [`mask::FMU_STATE`], [`mask::DO_STEP`], …) are the same.
pub mod mask3 {
    use super::mask;
    use super::SlaveState::*;

    /// `fmi3EnterInitializationMode` (which takes `fmi2SetupExperiment`'s arguments).
    pub const ENTER_INITIALIZATION_MODE: u32 = mask::ENTER_INITIALIZATION_MODE;
    /// FMI 3.0 also reads values in Instantiated (the start values), as Reference-FMUs do.
    pub const GET: u32 = mask::GET | Instantiated.bit();
    /// `fmi3GetOutputDerivatives`.
    pub const GET_OUTPUT_DERIVATIVES: u32 = mask::GET_REAL_OUTPUT_DERIVATIVES;
    /// `fmi3GetDirectionalDerivative` and `fmi3GetAdjointDerivative`.
    pub const DERIVATIVES: u32 = mask::DIRECTIONAL_DERIVATIVE;
}

/// The states in which `fmi2Set*` may write `variable` (FMI 2.0 section 4.2.4, the set
/// footnotes): inputs and tunable parameters up to and including StepComplete; fixed
/// parameters and other `initial="exact"` variables only before the end of initialisation;
/// `initial="approx"` locals only in Instantiated; outputs, calculated parameters, the
/// independent variable and constants never.
pub fn settable_states<M>(variable: &Variable<M>) -> u32 {
    use SlaveState::*;
    let before_run = Instantiated.bit() | InitializationMode.bit();
    match (variable.causality, variable.variability) {
        (_, Variability::Constant) => 0,
        (Causality::Input, _) => before_run | StepComplete.bit(),
        (Causality::Parameter, Variability::Tunable) => before_run | StepComplete.bit(),
        (Causality::Parameter, _) => before_run,
        (Causality::Local, _) => match variable.effective_initial() {
            Some(Initial::Exact) => before_run,
            Some(Initial::Approx) => Instantiated.bit(),
            _ => 0,
        },
        (Causality::Output | Causality::CalculatedParameter | Causality::Independent, _) => 0,
    }
}

/// Debug categories switched by `fmi2SetDebugLogging` (status messages are always reported).
#[derive(Debug, Clone, Copy, PartialEq, Eq)]
pub(crate) enum Category {
    Events,
    Calls,
    Warning,
    Discard,
    Error,
    Fatal,
}

impl Category {
    fn c_name(self) -> &'static CStr {
        match self {
            Category::Events => c"logEvents",
            Category::Calls => c"logCalls",
            Category::Warning => c"logStatusWarning",
            Category::Discard => c"logStatusDiscard",
            Category::Error => c"logStatusError",
            Category::Fatal => c"logStatusFatal",
        }
    }

    fn bit(self) -> u8 {
        1 << (self as u8)
    }

    fn for_status(status: fmi2Status) -> Category {
        match status {
            fmi2Status::fmi2OK | fmi2Status::fmi2Pending => Category::Events,
            fmi2Status::fmi2Warning => Category::Warning,
            fmi2Status::fmi2Discard => Category::Discard,
            fmi2Status::fmi2Error => Category::Error,
            fmi2Status::fmi2Fatal => Category::Fatal,
        }
    }
}

/// Bits of the debug categories `logAll` switches.
const DEBUG_CATEGORIES: u8 = (1 << Category::Events as u8) | (1 << Category::Calls as u8);

/// The outcome of the last `fmi2DoStep`, reported by `fmi2GetStatus(fmi2DoStepStatus)`.
#[derive(Debug, Clone, Copy, PartialEq, Eq, Serialize, Deserialize)]
pub enum StepOutcome {
    Ok,
    Discard,
    Error,
}

/// The layer's own part of an FMU state (what a snapshot holds besides the model).
#[derive(Debug, Clone, Copy, PartialEq, Serialize, Deserialize)]
pub struct LayerState {
    pub state: SlaveState,
    /// Current communication point, s.
    pub time: f64,
    /// From `fmi2SetupExperiment`, s.
    pub start_time: f64,
    pub stop_time: Option<f64>,
    pub tolerance: Option<f64>,
    /// End of the last completed step (`fmi2LastSuccessfulTime`), s.
    pub last_successful_time: f64,
    pub last_step: StepOutcome,
    /// Set by every fmi2Set* (and by every step of a model with
    /// `FmuModel::OUTPUTS_UPDATED_ON_READ`): the next fmi2Get* first calls `M::update_outputs`.
    pub outputs_stale: bool,
}

impl LayerState {
    fn fresh() -> Self {
        LayerState {
            state: SlaveState::Instantiated,
            time: 0.0,
            start_time: 0.0,
            stop_time: None,
            tolerance: None,
            last_successful_time: 0.0,
            last_step: StepOutcome::Ok,
            outputs_stale: true,
        }
    }
}

/// One Real variable as the hot path sees it: where it lives and the checks, no lookup.
pub(crate) struct RealSlot<M: 'static> {
    pub place: &'static Access<M, f64>,
    /// The accepted range `[lo, hi]`: the variable's `min`/`max` narrowed to finite values, so
    /// that one pair of comparisons refuses out-of-range, infinite and NaN values alike.
    pub lo: f64,
    pub hi: f64,
    pub settable: u32,
    pub variable: &'static Variable<M>,
    /// Byte offset of the value in the model, where it is a plain field (`get_run > 0`).
    pub offset: usize,
    /// How many Real variables from this one on (value references `vr`, `vr + 1`, …) are
    /// plain fields lying one after another in the model: a request naming them in that order
    /// (a master's usual request, e.g. six joint angles) is copied as one block instead of
    /// value by value. 0 for a computed value.
    pub get_run: u32,
    /// As `get_run`, further requiring the same settable states and range along the run, so
    /// that one state check and one range loop cover the block.
    pub set_run: u32,
}

pub(crate) struct IntegerSlot<M: 'static> {
    pub place: &'static Access<M, i32>,
    pub min: f64,
    pub max: f64,
    pub settable: u32,
    pub variable: &'static Variable<M>,
}

pub(crate) struct BooleanSlot<M: 'static> {
    pub place: &'static Access<M, bool>,
    pub settable: u32,
    pub variable: &'static Variable<M>,
}

/// Per-type lookup vectors: `reals[vr]` is the Real variable with value reference `vr`.
/// Built once per instance at `fmi2Instantiate` (a few hundred bytes; there is no generic
/// static per model type in Rust, and this keeps the hot path free of any lock).
pub(crate) struct Layout<M: 'static> {
    pub reals: Vec<RealSlot<M>>,
    pub integers: Vec<IntegerSlot<M>>,
    pub booleans: Vec<BooleanSlot<M>>,
}

impl<M: FmuModel> Layout<M> {
    pub fn build() -> Self {
        let mut layout = Layout { reals: Vec::new(), integers: Vec::new(), booleans: Vec::new() };
        for variable in M::variables() {
            let settable = settable_states(variable);
            let min = variable.min.unwrap_or(f64::NEG_INFINITY);
            let max = variable.max.unwrap_or(f64::INFINITY);
            match &variable.accessor {
                Accessor::Real(access) => layout.reals.push(RealSlot {
                    place: access,
                    lo: min.max(f64::MIN),
                    hi: max.min(f64::MAX),
                    settable,
                    variable,
                    offset: match access {
                        Access::Field(field) => field.offset(),
                        Access::Computed(_) => 0,
                    },
                    get_run: 0,
                    set_run: 0,
                }),
                Accessor::Integer(access) => {
                    layout.integers.push(IntegerSlot { place: access, min, max, settable, variable })
                }
                Accessor::Boolean(access) => {
                    layout.booleans.push(BooleanSlot { place: access, settable, variable })
                }
            }
        }
        // Runs, from the last variable back: a field extends the run of the next one when
        // that one lies right after it.
        for vr in (0..layout.reals.len()).rev() {
            let (get_run, set_run) = {
                let slot = &layout.reals[vr];
                if !matches!(slot.place, Access::Field(_)) {
                    (0, 0)
                } else {
                    match layout.reals.get(vr + 1) {
                        Some(next) if next.get_run > 0 && next.offset == slot.offset + std::mem::size_of::<f64>() => {
                            let same_checks = next.settable == slot.settable && next.lo == slot.lo && next.hi == slot.hi;
                            (next.get_run + 1, if same_checks { next.set_run + 1 } else { 1 })
                        }
                        _ => (1, 1),
                    }
                }
            };
            layout.reals[vr].get_run = get_run;
            // A variable with a set hook is read in blocks but written value by value, so
            // that its hook runs (a run ending before it is 0 + 1 long, ending at the one before).
            let hooked = layout.reals[vr].variable.on_set.is_some();
            layout.reals[vr].set_run = if hooked { 0 } else { set_run };
        }
        layout
    }
}

/// How many references from `vrs[i]` on are consecutive (`vrs[i]`, `vrs[i] + 1`, …), at most
/// `run` (the run of `vrs[i]`'s slot) and at least 1.
#[inline(always)]
fn matched_run(vrs: &[fmi2ValueReference], i: usize, run: u32) -> usize {
    let limit = (run as usize).min(vrs.len() - i);
    // A request that is not in order costs one comparison per value here.
    if limit < 2 || vrs[i + 1] != vrs[i].wrapping_add(1) {
        return 1;
    }
    let stretch = &vrs[i..i + limit];
    // The usual request covers the whole run, or ends inside it.
    if runs::is_consecutive(stretch) {
        return limit;
    }
    let first = stretch[0];
    stretch.iter().enumerate().skip(1).position(|(k, &vr)| vr != first.wrapping_add(k as u32)).map_or(limit, |p| p + 1)
}

/// The names one C surface gives the core's operations, for messages.
#[derive(Debug)]
pub(crate) struct Names {
    pub set_debug_logging: &'static str,
    /// Where the start and stop time come from (FMI 3.0 has no `fmi2SetupExperiment`).
    pub setup_experiment: &'static str,
    pub enter_initialization_mode: &'static str,
    pub exit_initialization_mode: &'static str,
    pub terminate: &'static str,
    pub reset: &'static str,
    pub do_step: &'static str,
    pub get_real: &'static str,
    pub get_integer: &'static str,
    pub get_boolean: &'static str,
    pub set_real: &'static str,
    pub set_integer: &'static str,
    pub set_boolean: &'static str,
    /// The type names of Real, Integer and Boolean variables.
    pub real: &'static str,
    pub integer: &'static str,
    pub boolean: &'static str,
}

pub(crate) const FMI2_NAMES: Names = Names {
    set_debug_logging: "fmi2SetDebugLogging",
    setup_experiment: "fmi2SetupExperiment",
    enter_initialization_mode: "fmi2EnterInitializationMode",
    exit_initialization_mode: "fmi2ExitInitializationMode",
    terminate: "fmi2Terminate",
    reset: "fmi2Reset",
    do_step: "fmi2DoStep",
    get_real: "fmi2GetReal",
    get_integer: "fmi2GetInteger",
    get_boolean: "fmi2GetBoolean",
    set_real: "fmi2SetReal",
    set_integer: "fmi2SetInteger",
    set_boolean: "fmi2SetBoolean",
    real: "Real",
    integer: "Integer",
    boolean: "Boolean",
};

pub(crate) const FMI3_NAMES: Names = Names {
    set_debug_logging: "fmi3SetDebugLogging",
    setup_experiment: "fmi3EnterInitializationMode",
    enter_initialization_mode: "fmi3EnterInitializationMode",
    exit_initialization_mode: "fmi3ExitInitializationMode",
    terminate: "fmi3Terminate",
    reset: "fmi3Reset",
    do_step: "fmi3DoStep",
    get_real: "fmi3GetFloat64",
    get_integer: "fmi3GetInt32",
    get_boolean: "fmi3GetBoolean",
    set_real: "fmi3SetFloat64",
    set_integer: "fmi3SetInt32",
    set_boolean: "fmi3SetBoolean",
    real: "Float64",
    integer: "Int32",
    boolean: "Boolean",
};

/// How a version's value references number the table (see
/// [`crate::model_description::Numbering`]) and the names of its functions.
#[derive(Debug, Clone, Copy)]
pub(crate) struct Api {
    pub names: &'static Names,
    pub numbering: crate::model_description::Numbering,
}

/// The importer's logger, in the calling convention of the surface that instantiated.
#[derive(Clone, Copy)]
pub(crate) enum Logger {
    None,
    /// FMI 2.0: variadic, printf-style; always called with `"%s"`.
    Fmi2 { logger: fmi2CallbackLogger, environment: fmi2ComponentEnvironment },
    /// FMI 3.0: the finished message, no instance name.
    Fmi3 { log: fmi3LogMessageCallback, environment: fmi3InstanceEnvironment },
}

/// What `fmi2Instantiate` and `fmi3InstantiateCoSimulation` hand out as `fmi2Component` /
/// `fmi3Instance` (boxed; the address is stable).
pub struct Instance<M: FmuModel> {
    pub(crate) model: M,
    pub(crate) layer: LayerState,
    pub(crate) layout: Layout<M>,
    /// Computed once at instantiation; written into serialized FMU states.
    pub(crate) guid: String,
    instance_name: CString,
    logger: Logger,
    pub(crate) api: Api,
    /// Bits of [`Category`] enabled for debug messages (0: debug logging off).
    debug_categories: u8,
}

/// Turn arbitrary text into a C string (interior NULs, which C cannot carry, become '?').
pub(crate) fn c_text(text: &str) -> CString {
    CString::new(text.replace('\0', "?")).unwrap_or_default()
}

impl<M: FmuModel> Instance<M> {
    pub(crate) fn new(
        instance_name: &str,
        guid: String,
        logger: Logger,
        api: Api,
        logging_on: bool,
    ) -> Self {
        Instance {
            model: M::new(),
            layer: LayerState::fresh(),
            layout: Layout::build(),
            guid,
            instance_name: c_text(instance_name),
            logger,
            api,
            debug_categories: if logging_on { DEBUG_CATEGORIES } else { 0 },
        }
    }

    pub fn model(&self) -> &M {
        &self.model
    }

    pub fn state(&self) -> SlaveState {
        self.layer.state
    }

    pub fn time(&self) -> f64 {
        self.layer.time
    }

    /// Whether debug messages of `category` are wanted (one branch on the hot path).
    #[inline]
    pub(crate) fn debug(&self, category: Category) -> bool {
        self.debug_categories & category.bit() != 0
    }

    /// Pass one message to the importer's logger, with a non-null category (FMI 2.0's always
    /// as `("%s", message)`). Debug messages (status OK) only go out when their category is on.
    pub(crate) fn log(&self, status: fmi2Status, category: Category, message: &str) {
        if matches!(self.logger, Logger::None) || (status == fmi2Status::fmi2OK && !self.debug(category)) {
            return;
        }
        let message = c_text(message);
        // SAFETY: every pointer is a valid NUL-terminated string for the duration of the
        // call; FMI 2.0's format "%s" consumes exactly the one variadic argument passed.
        unsafe {
            match self.logger {
                Logger::None => {}
                Logger::Fmi2 { logger, environment } => logger(
                    environment,
                    self.instance_name.as_ptr(),
                    status,
                    category.c_name().as_ptr(),
                    c"%s".as_ptr(),
                    message.as_ptr(),
                ),
                Logger::Fmi3 { log, environment } => log(environment, status.into(), category.c_name().as_ptr(), message.as_ptr()),
            }
        }
    }

    /// Report a failure with the status' own category and return the status.
    #[cold]
    pub(crate) fn fail(&self, status: fmi2Status, function: &str, message: &str) -> fmi2Status {
        self.log(status, Category::for_status(status), &format!("{function}: {message}"));
        status
    }

    /// The state machine after a call: fmi2Error leaves the instance in Error, fmi2Fatal in
    /// Fatal (FMI 2.0 section 2.1.3).
    #[inline]
    pub(crate) fn settle(&mut self, status: fmi2Status) -> fmi2Status {
        match status {
            fmi2Status::fmi2Error if self.layer.state != SlaveState::Fatal => self.layer.state = SlaveState::Error,
            fmi2Status::fmi2Fatal => self.layer.state = SlaveState::Fatal,
            _ => {}
        }
        status
    }

    #[inline]
    pub(crate) fn allows(&self, mask: u32) -> bool {
        self.layer.state.bit() & mask != 0
    }

    #[cold]
    pub(crate) fn wrong_state(&self, function: &str, mask: u32) -> fmi2Status {
        self.fail(
            fmi2Status::fmi2Error,
            function,
            &format!(
                "not allowed in state {:?} (allowed in: {})",
                self.layer.state,
                SlaveState::names(mask)
            ),
        )
    }

    pub(crate) fn event(&self, message: impl FnOnce() -> String) {
        if self.debug(Category::Events) {
            self.log(fmi2Status::fmi2OK, Category::Events, &message());
        }
    }

    // ---- life cycle --------------------------------------------------------------------

    pub(crate) fn set_debug_logging(&mut self, logging_on: bool, categories: &[&str]) -> fmi2Status {
        let mut bits = 0u8;
        for &name in categories {
            bits |= match name {
                "logAll" => DEBUG_CATEGORIES,
                "logEvents" => Category::Events.bit(),
                "logCalls" => Category::Calls.bit(),
                // Status categories are accepted (they are declared) but always reported.
                "logStatusWarning" | "logStatusDiscard" | "logStatusError" | "logStatusFatal" => 0,
                unknown => {
                    let known: Vec<&str> = LOG_CATEGORIES.iter().map(|(n, _)| *n).collect();
                    return self.fail(
                        fmi2Status::fmi2Error,
                        self.api.names.set_debug_logging,
                        &format!("unknown log category {unknown:?} (known: {})", known.join(", ")),
                    );
                }
            };
        }
        if categories.is_empty() {
            bits = DEBUG_CATEGORIES;
        }
        if logging_on {
            self.debug_categories |= bits;
        } else {
            self.debug_categories &= !bits;
        }
        fmi2Status::fmi2OK
    }

    pub(crate) fn setup_experiment(&mut self, tolerance: Option<f64>, start_time: f64, stop_time: Option<f64>) -> fmi2Status {
        let f = self.api.names.setup_experiment;
        if let Some(tolerance) = tolerance {
            if !(tolerance.is_finite() && tolerance > 0.0) {
                return self.fail(fmi2Status::fmi2Error, f, &format!("tolerance must be positive and finite, got {tolerance}"));
            }
        }
        if !start_time.is_finite() {
            return self.fail(fmi2Status::fmi2Error, f, &format!("startTime must be finite, got {start_time}"));
        }
        if let Some(stop) = stop_time {
            if !(stop.is_finite() && stop >= start_time) {
                return self.fail(
                    fmi2Status::fmi2Error,
                    f,
                    &format!("stopTime must be finite and >= startTime {start_time}, got {stop}"),
                );
            }
        }
        self.layer.tolerance = tolerance;
        self.layer.start_time = start_time;
        self.layer.stop_time = stop_time;
        self.layer.time = start_time;
        self.layer.last_successful_time = start_time;
        self.event(|| format!("{f}: startTime={start_time}, stopTime={stop_time:?}, tolerance={tolerance:?}"));
        fmi2Status::fmi2OK
    }

    pub(crate) fn enter_initialization_mode(&mut self) -> fmi2Status {
        self.layer.state = SlaveState::InitializationMode;
        self.event(|| self.api.names.enter_initialization_mode.to_string());
        fmi2Status::fmi2OK
    }

    pub(crate) fn exit_initialization_mode(&mut self) -> fmi2Status {
        let f = self.api.names.exit_initialization_mode;
        match self.model.initialize(self.layer.start_time) {
            Ok(()) => {
                self.layer.state = SlaveState::StepComplete;
                self.layer.outputs_stale = false;
                self.layer.time = self.layer.start_time;
                self.layer.last_successful_time = self.layer.start_time;
                self.event(|| format!("{f}: initialised at t = {} s", self.layer.start_time));
                fmi2Status::fmi2OK
            }
            // A refused initialisation is an error whatever the model called it: FMI 2.0
            // has no "discarded initialisation".
            Err(error) => self.fail(fmi2Status::fmi2Error, f, &error.to_string()),
        }
    }

    pub(crate) fn terminate(&mut self) -> fmi2Status {
        self.layer.state = SlaveState::Terminated;
        self.event(|| format!("{} at t = {} s", self.api.names.terminate, self.layer.time));
        fmi2Status::fmi2OK
    }

    /// Back to Instantiated with every start value of `M::new()`; callbacks and debug
    /// settings are kept.
    pub(crate) fn reset(&mut self) -> fmi2Status {
        self.model = M::new();
        self.layer = LayerState::fresh();
        self.event(|| self.api.names.reset.to_string());
        fmi2Status::fmi2OK
    }

    // ---- stepping ----------------------------------------------------------------------

    /// Relative tolerance on `currentCommunicationPoint` against the instance's own time:
    /// |t_master - t_slave| <= 1e-9 * max(1, |t_slave|). A master that accumulates `t += h`
    /// differs from one that computes `t = n h` by a few ulps; anything larger is a real
    /// mismatch (a skipped or repeated step) and is refused.
    pub const COMMUNICATION_POINT_TOLERANCE: f64 = 1e-9;

    // `inline(always)` here and on `get_real`/`set_real`: with two surfaces calling them the
    // compiler stopped inlining them into `fmi2DoStep`/`fmi2GetReal`/`fmi2SetReal` (50 more
    // instructions per exchange of the controller), so each surface gets its own copy.
    #[inline(always)]
    pub(crate) fn do_step(&mut self, current_time: f64, step_size: f64) -> fmi2Status {
        let f = self.api.names.do_step;
        // `h·0 = 0` exactly when h is finite (∞·0 and NaN·0 are NaN), and a NaN fails
        // `> 0`: a multiply and two comparisons, where `is_finite` or `h < ∞` compiled to
        // an integer classification of the bits (17 instructions).
        if !((step_size > 0.0) & (step_size * 0.0 == 0.0)) {
            return self.fail(
                fmi2Status::fmi2Error,
                f,
                &format!("communicationStepSize must be positive and finite, got {step_size}"),
            );
        }
        let time = self.layer.time;
        let mismatch = (current_time - time).abs();
        if mismatch.is_nan() || mismatch > Self::COMMUNICATION_POINT_TOLERANCE * time.abs().max(1.0) {
            return self.fail(
                fmi2Status::fmi2Error,
                f,
                &format!("currentCommunicationPoint {current_time} s differs from the FMU's time {time} s"),
            );
        }
        if let Some(stop) = self.layer.stop_time {
            let end = current_time + step_size;
            if end > stop + Self::COMMUNICATION_POINT_TOLERANCE * stop.abs().max(1.0) {
                return self.fail(
                    fmi2Status::fmi2Error,
                    f,
                    &format!("step to {end} s would pass the stopTime {stop} s set in {}", self.api.names.setup_experiment),
                );
            }
        }
        if self.debug(Category::Calls) {
            self.log(fmi2Status::fmi2OK, Category::Calls, &format!("{f}: t = {current_time} s, h = {step_size} s"));
        }
        // The master's clock is taken as the truth (within the tolerance), so the two
        // clocks never drift apart by accumulation.
        match self.model.do_step(current_time, step_size) {
            Ok(()) => {
                self.layer.time = current_time + step_size;
                self.layer.last_successful_time = self.layer.time;
                self.layer.last_step = StepOutcome::Ok;
                self.layer.outputs_stale = M::OUTPUTS_UPDATED_ON_READ;
                fmi2Status::fmi2OK
            }
            Err(ModelError::Discard(reason)) => {
                // The model kept its last good state at `current_time`; the master may
                // restore an FMU state, reset, read values or terminate.
                self.layer.state = SlaveState::StepFailed;
                self.layer.last_step = StepOutcome::Discard;
                self.layer.last_successful_time = time;
                self.layer.outputs_stale = true;
                self.fail(fmi2Status::fmi2Discard, f, &format!("step from {current_time} s discarded: {reason}"))
            }
            Err(error) => {
                self.layer.last_step = StepOutcome::Error;
                self.layer.outputs_stale = true;
                self.fail(fmi2Status::fmi2Error, f, &format!("step from {current_time} s failed: {error}"))
            }
        }
    }

    // ---- get / set -------------------------------------------------------------------------

    #[inline]
    fn refresh_outputs(&mut self) {
        if self.layer.outputs_stale {
            self.model.update_outputs();
            self.layer.outputs_stale = false;
        }
    }

    #[cold]
    fn unknown_vr(&self, function: &str, type_name: &str, vr: fmi2ValueReference, base: u32, count: usize) -> fmi2Status {
        let end = base as usize + count;
        self.fail(
            fmi2Status::fmi2Error,
            function,
            &format!("unknown {type_name} value reference {vr} (this FMU has {count} {type_name} variables, {base}..{end})"),
        )
    }

    #[cold]
    fn not_settable<V>(&self, function: &str, variable: &Variable<V>, settable: u32) -> fmi2Status {
        let when = if settable == 0 {
            "it is never settable".to_string()
        } else {
            format!("it is settable only in: {}", SlaveState::names(settable))
        };
        self.fail(
            fmi2Status::fmi2Error,
            function,
            &format!(
                "cannot set {:?} (causality {}, variability {}) in state {:?}: {when}",
                variable.name,
                variable.causality.xml_name(),
                variable.variability.xml_name(),
                self.layer.state
            ),
        )
    }

    #[cold]
    fn rejected_value(&self, function: &str, name: &str, value: f64, min: f64, max: f64) -> fmi2Status {
        let why = if value.is_finite() {
            format!("is outside [{min}, {max}]")
        } else {
            "is not finite".to_string()
        };
        self.fail(fmi2Status::fmi2Error, function, &format!("value {value} for {name:?} {why}; no value was taken"))
    }

    #[inline(always)]
    pub(crate) fn get_real(&mut self, vrs: &[fmi2ValueReference], values: &mut [fmi2Real]) -> fmi2Status {
        self.refresh_outputs();
        // The table and the model as locals: disjoint borrows, so the loop keeps the table's
        // address and length in registers instead of reloading them after every value.
        let (reals, model) = (&self.layout.reals[..], &mut self.model);
        let n = vrs.len().min(values.len());
        let (vrs, values) = (&vrs[..n], &mut values[..n]);
        let mut unknown = None;
        let mut i = 0;
        while i < n {
            let Some(slot) = reals.get(vrs[i] as usize) else {
                // FMI 3.0's independent variable, which the layer adds to the table (read
                // here, off the path of the table's own variables).
                if Some(vrs[i]) == self.api.numbering.time {
                    values[i] = self.layer.time;
                    i += 1;
                    continue;
                }
                unknown = Some(vrs[i]);
                break;
            };
            let k = matched_run(vrs, i, slot.get_run);
            if k > 1 {
                let base = (&mut *model as *mut M).cast::<u8>().cast_const();
                // SAFETY: `get_run` counts fields of type f64 at `offset`, `offset + 8`, …
                // inside M (built from their `Field` offsets, see `Layout::build`), so these
                // `k` values are fields of `model`, which is borrowed for the read.
                let block = unsafe { std::slice::from_raw_parts(base.add(slot.offset).cast::<f64>(), k) };
                runs::copy(&mut values[i..i + k], block);
            } else {
                values[i] = *slot.place.get_mut(model);
            }
            i += k;
        }
        match unknown {
            None => fmi2Status::fmi2OK,
            Some(vr) => self.unknown_vr(self.api.names.get_real, self.api.names.real, vr, 0, self.layout.reals.len()),
        }
    }

    pub(crate) fn get_integer(&mut self, vrs: &[fmi2ValueReference], values: &mut [fmi2Integer]) -> fmi2Status {
        self.refresh_outputs();
        let base = self.api.numbering.integer_base;
        for (&vr, value) in vrs.iter().zip(values.iter_mut()) {
            match self.layout.integers.get(vr.wrapping_sub(base) as usize) {
                Some(slot) => *value = *slot.place.get_mut(&mut self.model),
                None => {
                    let names = self.api.names;
                    return self.unknown_vr(names.get_integer, names.integer, vr, base, self.layout.integers.len());
                }
            }
        }
        fmi2Status::fmi2OK
    }

    /// Booleans in each surface's C type `B` (`int` in FMI 2.0, one byte in FMI 3.0), made
    /// from `bool` by `c_boolean`.
    pub(crate) fn get_boolean<B>(&mut self, vrs: &[fmi2ValueReference], values: &mut [B], c_boolean: impl Fn(bool) -> B) -> fmi2Status {
        self.refresh_outputs();
        let base = self.api.numbering.boolean_base;
        for (&vr, value) in vrs.iter().zip(values.iter_mut()) {
            match self.layout.booleans.get(vr.wrapping_sub(base) as usize) {
                Some(slot) => *value = c_boolean(*slot.place.get_mut(&mut self.model)),
                None => {
                    let names = self.api.names;
                    return self.unknown_vr(names.get_boolean, names.boolean, vr, base, self.layout.booleans.len());
                }
            }
        }
        fmi2Status::fmi2OK
    }

    /// All values are checked before any is written, so a refused call changes nothing.
    #[inline(always)]
    pub(crate) fn set_real(&mut self, vrs: &[fmi2ValueReference], values: &[fmi2Real]) -> fmi2Status {
        let state = self.layer.state.bit();
        let (reals, model) = (&self.layout.reals[..], &mut self.model);
        let n = vrs.len().min(values.len());
        let (vrs, values) = (&vrs[..n], &values[..n]);
        // The usual request of a master names one run of consecutive references (e.g. six
        // joint torques): checked with one slot's checks and written as one block.
        if let Some(slot) = vrs.first().and_then(|&vr| reals.get(vr as usize)) {
            if n >= 2 && slot.set_run as usize >= n && runs::is_consecutive(vrs) {
                let in_range = runs::all_in_range(values, slot.lo, slot.hi);
                if !(in_range & (slot.settable & state != 0)) {
                    return self.refused_real(vrs, values);
                }
                let base = (&mut *model as *mut M).cast::<u8>();
                // SAFETY: `set_run` (≤ `get_run`) counts fields of type f64 at `offset`,
                // `offset + 8`, … inside M (see `Layout::build`), so these `n` values are
                // fields of `model`, which is borrowed mutably for the write.
                let block = unsafe { std::slice::from_raw_parts_mut(base.add(slot.offset).cast::<f64>(), n) };
                runs::copy(block, values);
                self.layer.outputs_stale = true;
                return fmi2Status::fmi2OK;
            }
        }
        // Any other request, value by value. One branch per value on the common path: every
        // refusal is sorted out in the cold `refused_real`, which repeats the checks to name
        // the first failing value.
        let mut ok = true;
        for (&vr, &value) in vrs.iter().zip(values) {
            ok &= match reals.get(vr as usize) {
                Some(slot) => (slot.settable & state != 0) & (value >= slot.lo) & (value <= slot.hi),
                None => false,
            };
        }
        if !ok {
            return self.refused_real(vrs, values);
        }
        for (&vr, &value) in vrs.iter().zip(values) {
            // Every `vr` was found in the table by the loop above.
            if let Some(slot) = reals.get(vr as usize) {
                *slot.place.get_mut(model) = value;
                if let Some(hook) = &slot.variable.on_set {
                    hook(model);
                }
            }
        }
        self.layer.outputs_stale = true;
        fmi2Status::fmi2OK
    }

    /// The error of a refused `fmi2SetReal` / `fmi3SetFloat64`: the first unknown, unsettable or
    /// rejected value.
    #[cold]
    #[inline(never)]
    fn refused_real(&self, vrs: &[fmi2ValueReference], values: &[fmi2Real]) -> fmi2Status {
        let function = self.api.names.set_real;
        let state = self.layer.state.bit();
        for (&vr, &value) in vrs.iter().zip(values) {
            let Some(slot) = self.layout.reals.get(vr as usize) else {
                if Some(vr) == self.api.numbering.time {
                    let message = format!("cannot set \"time\" (value reference {vr}, causality independent): it is never settable");
                    return self.fail(fmi2Status::fmi2Error, function, &message);
                }
                return self.unknown_vr(function, self.api.names.real, vr, 0, self.layout.reals.len());
            };
            if slot.settable & state == 0 {
                return self.not_settable(function, slot.variable, slot.settable);
            }
            if !(value >= slot.lo && value <= slot.hi) {
                let min = slot.variable.min.unwrap_or(f64::NEG_INFINITY);
                let max = slot.variable.max.unwrap_or(f64::INFINITY);
                return self.rejected_value(function, &slot.variable.name, value, min, max);
            }
        }
        // Unreachable when called after a failed check; report it rather than panic.
        self.fail(fmi2Status::fmi2Error, function, "internal error: refused values passed every check")
    }

    pub(crate) fn set_integer(&mut self, vrs: &[fmi2ValueReference], values: &[fmi2Integer]) -> fmi2Status {
        let (f, base) = (self.api.names.set_integer, self.api.numbering.integer_base);
        let state = self.layer.state.bit();
        for (&vr, &value) in vrs.iter().zip(values) {
            let Some(slot) = self.layout.integers.get(vr.wrapping_sub(base) as usize) else {
                return self.unknown_vr(f, self.api.names.integer, vr, base, self.layout.integers.len());
            };
            if slot.settable & state == 0 {
                return self.not_settable(f, slot.variable, slot.settable);
            }
            let as_real = f64::from(value);
            if !(as_real >= slot.min && as_real <= slot.max) {
                return self.rejected_value(f, &slot.variable.name, as_real, slot.min, slot.max);
            }
        }
        for (&vr, &value) in vrs.iter().zip(values) {
            // Every `vr` was found in the table by the loop above.
            if let Some(slot) = self.layout.integers.get(vr.wrapping_sub(base) as usize) {
                *slot.place.get_mut(&mut self.model) = value;
                if let Some(hook) = &slot.variable.on_set {
                    hook(&mut self.model);
                }
            }
        }
        self.layer.outputs_stale = true;
        fmi2Status::fmi2OK
    }

    /// Booleans in each surface's C type `B`, read by `truth` (any non-zero value is true,
    /// as C would read it).
    pub(crate) fn set_boolean<B: Copy>(&mut self, vrs: &[fmi2ValueReference], values: &[B], truth: impl Fn(B) -> bool) -> fmi2Status {
        let (f, base) = (self.api.names.set_boolean, self.api.numbering.boolean_base);
        let state = self.layer.state.bit();
        for &vr in vrs {
            let Some(slot) = self.layout.booleans.get(vr.wrapping_sub(base) as usize) else {
                return self.unknown_vr(f, self.api.names.boolean, vr, base, self.layout.booleans.len());
            };
            if slot.settable & state == 0 {
                return self.not_settable(f, slot.variable, slot.settable);
            }
        }
        for (&vr, &value) in vrs.iter().zip(values) {
            // Every `vr` was found in the table by the loop above.
            if let Some(slot) = self.layout.booleans.get(vr.wrapping_sub(base) as usize) {
                *slot.place.get_mut(&mut self.model) = truth(value);
                if let Some(hook) = &slot.variable.on_set {
                    hook(&mut self.model);
                }
            }
        }
        self.layer.outputs_stale = true;
        fmi2Status::fmi2OK
    }
}

#[cfg(test)]
mod tests {
    //! The block copies of `fmi2GetReal`/`fmi2SetReal` against a value-by-value reference,
    //! over random requests: runs, partial runs, runs broken by a range, a computed value or
    //! a type of variable that cannot be set, repeated and reversed references.

    use super::*;
    use crate::field;
    use crate::variables::Causality::*;
    use crate::variables::Variability::*;
    use std::sync::OnceLock;

    /// `repr(C)`: the fields lie in this order, so every run is known exactly.
    #[derive(Debug, Clone, PartialEq, Serialize, Deserialize)]
    #[repr(C)]
    struct Blocks {
        input: [f64; 5],
        sum: f64,
        output: [f64; 4],
        gain: f64,
    }

    const REALS: usize = 11;
    const LIMITED: usize = 3;

    impl FmuModel for Blocks {
        const MODEL_IDENTIFIER: &'static str = "blocks";
        const MODEL_NAME: &'static str = "blocks";
        const DESCRIPTION: &'static str = "test model of the layer's block copies";

        fn variables() -> &'static [Variable<Self>] {
            static TABLE: OnceLock<Vec<Variable<Blocks>>> = OnceLock::new();
            TABLE.get_or_init(|| {
                let mut table: Vec<Variable<Blocks>> = (0..5)
                    .map(|i| {
                        let v = Variable::real_field(format!("input{i}"), Input, Continuous, field!(Blocks, input[i]));
                        // The range of input 3 breaks the run for sets only.
                        if i == LIMITED { v.range(-1.0, 1.0) } else { v }
                    })
                    .collect();
                table.push(Variable::real("sum", Output, Continuous, |m: &mut Blocks| &mut m.sum));
                table.extend((0..4).map(|i| Variable::real_field(format!("output{i}"), Output, Continuous, field!(Blocks, output[i]))));
                table.push(Variable::real_field("gain", Parameter, Fixed, field!(Blocks, gain)));
                assert_eq!(table.len(), REALS);
                table
            })
        }

        fn new() -> Self {
            Blocks { input: [0.0; 5], sum: 0.0, output: [10.0, 11.0, 12.0, 13.0], gain: 1.0 }
        }

        fn initialize(&mut self, _start_time: f64) -> Result<(), ModelError> {
            Ok(())
        }

        fn update_outputs(&mut self) {
            self.sum = self.input.iter().sum();
            self.output = std::array::from_fn(|i| self.gain * self.input[i] + i as f64);
        }

        fn do_step(&mut self, _current_time: f64, _step_size: f64) -> Result<(), ModelError> {
            Ok(())
        }
    }

    fn instance() -> Instance<Blocks> {
        let api = Api { names: &FMI2_NAMES, numbering: crate::model_description::Numbering::FMI2 };
        Instance::new("blocks", crate::guid::<Blocks>(), Logger::None, api, false)
    }

    /// A small deterministic generator (xorshift), enough to draw requests.
    struct Draw(u64);

    impl Draw {
        fn below(&mut self, n: usize) -> usize {
            self.0 ^= self.0 << 13;
            self.0 ^= self.0 >> 7;
            self.0 ^= self.0 << 17;
            (self.0 % n as u64) as usize
        }
    }

    /// A request of up to 12 references, mostly made of consecutive stretches.
    fn request(draw: &mut Draw) -> Vec<u32> {
        let mut vrs = Vec::new();
        let length = draw.below(13);
        while vrs.len() < length {
            let start = draw.below(REALS + 1); // REALS itself is unknown
            let stretch = 1 + draw.below(6);
            for k in 0..stretch {
                match draw.below(8) {
                    0 => vrs.push(start.saturating_sub(k) as u32), // descending
                    1 => vrs.push(start as u32),                  // repeated
                    _ => vrs.push((start + k) as u32),
                }
            }
        }
        vrs.truncate(length);
        vrs
    }

    #[test]
    fn runs_follow_adjacent_fields_and_stop_at_a_change_of_checks() {
        let layout = Layout::<Blocks>::build();
        let get: Vec<u32> = layout.reals.iter().map(|s| s.get_run).collect();
        let set: Vec<u32> = layout.reals.iter().map(|s| s.set_run).collect();
        // Inputs 0-4 are adjacent (the run stops at the computed sum); input 3's range
        // breaks the run for sets only.
        assert_eq!(get[..5], [5, 4, 3, 2, 1]);
        assert_eq!(set[..5], [3, 2, 1, 1, 1]);
        assert_eq!((get[5], set[5]), (0, 0));
        // The outputs run on into the parameter `gain`, which lies after them, for gets; a set
        // run stops where the settable states change.
        assert_eq!(get[6..], [5, 4, 3, 2, 1]);
        assert_eq!(set[6..], [4, 3, 2, 1, 1]);
    }

    #[test]
    fn block_gets_equal_value_by_value_reads() {
        let mut draw = Draw(0x9e37_79b9_7f4a_7c15);
        let mut fmu = instance();
        fmu.model.input = [1.0, -2.0, 3.0, 0.5, 5.0];
        for _ in 0..20_000 {
            let vrs = request(&mut draw);
            let mut values = vec![f64::NAN; vrs.len()];
            let status = fmu.get_real(&vrs, &mut values);
            let mut reference = fmu.model.clone();
            let table = Blocks::variables();
            match vrs.iter().position(|&vr| vr as usize >= REALS) {
                Some(bad) => {
                    assert_eq!(status, fmi2Status::fmi2Error, "{vrs:?}");
                    // Values before the unknown reference were read.
                    for (i, &vr) in vrs[..bad].iter().enumerate() {
                        let Accessor::Real(access) = &table[vr as usize].accessor else { unreachable!() };
                        assert_eq!(values[i].to_bits(), access.get_mut(&mut reference).to_bits(), "{vrs:?}");
                    }
                }
                None => {
                    assert_eq!(status, fmi2Status::fmi2OK, "{vrs:?}");
                    for (i, &vr) in vrs.iter().enumerate() {
                        let Accessor::Real(access) = &table[vr as usize].accessor else { unreachable!() };
                        assert_eq!(values[i].to_bits(), access.get_mut(&mut reference).to_bits(), "{vrs:?}");
                    }
                }
            }
        }
    }

    #[test]
    fn block_sets_equal_value_by_value_writes_or_change_nothing() {
        let mut draw = Draw(0x2545_f491_4f6c_dd1d);
        let mut fmu = instance();
        let table = Blocks::variables();
        let mut refused = 0;
        for round in 0..20_000 {
            let vrs = request(&mut draw);
            let values: Vec<f64> = (0..vrs.len())
                .map(|_| match draw.below(40) {
                    0 => f64::NAN,
                    1 => f64::INFINITY,
                    2 => 7.5, // outside input 3's range
                    _ => draw.below(1000) as f64 / 1000.0 - 0.5 + round as f64,
                })
                .collect();
            let before = fmu.model.clone();
            let status = fmu.set_real(&vrs, &values);
            let acceptable = vrs.iter().zip(&values).all(|(&vr, &value)| {
                let vr = vr as usize;
                let in_range = if vr == LIMITED { (-1.0..=1.0).contains(&value) } else { value.is_finite() };
                // Instantiated: inputs and the parameter are settable, outputs are not.
                (vr < 5 || vr == 10) && in_range
            });
            if acceptable {
                assert_eq!(status, fmi2Status::fmi2OK, "{vrs:?} {values:?}");
                let mut expected = before;
                for (&vr, &value) in vrs.iter().zip(&values) {
                    let Accessor::Real(access) = &table[vr as usize].accessor else { unreachable!() };
                    *access.get_mut(&mut expected) = value;
                }
                assert_eq!(fmu.model, expected, "{vrs:?} {values:?}");
            } else {
                refused += 1;
                assert_eq!(status, fmi2Status::fmi2Error, "{vrs:?} {values:?}");
                assert_eq!(fmu.model, before, "a refused set wrote something: {vrs:?} {values:?}");
            }
        }
        assert!(refused > 1000 && refused < 19_000, "both outcomes drawn often: {refused} refused");
    }
}

#[cfg(test)]
mod set_hook_tests {
    //! [`Variable::on_set`]: the hook runs after every accepted write of its variable, with the
    //! new value in place, inside and outside a block of adjacent fields; never on a refused
    //! set, never for other variables.

    use super::*;
    use crate::field;
    use crate::variables::Causality::*;
    use crate::variables::Variability::*;
    use std::sync::OnceLock;

    #[derive(Debug, Clone, PartialEq, Serialize, Deserialize)]
    #[repr(C)]
    struct Hooked {
        /// Adjacent fields a, b, c: a block set of all three covers b's hook.
        abc: [f64; 3],
        count: i32,
        /// What the hooks saw: the value of b (or of `count`) when they ran.
        seen: Vec<f64>,
    }

    impl FmuModel for Hooked {
        const MODEL_IDENTIFIER: &'static str = "hooked";
        const MODEL_NAME: &'static str = "hooked";
        const DESCRIPTION: &'static str = "test model of the set hook";

        fn variables() -> &'static [Variable<Self>] {
            static TABLE: OnceLock<Vec<Variable<Hooked>>> = OnceLock::new();
            TABLE.get_or_init(|| {
                vec![
                    Variable::real_field("a", Parameter, Fixed, field!(Hooked, abc[0])),
                    Variable::real_field("b", Parameter, Fixed, field!(Hooked, abc[1])).range(-10.0, 10.0).on_set(|m: &mut Hooked| {
                        let b = m.abc[1];
                        m.seen.push(b)
                    }),
                    Variable::real_field("c", Parameter, Fixed, field!(Hooked, abc[2])),
                    Variable::integer("count", Parameter, Fixed, |m: &mut Hooked| &mut m.count).on_set(|m: &mut Hooked| {
                        let count = f64::from(m.count);
                        m.seen.push(1000.0 + count)
                    }),
                ]
            })
        }

        fn new() -> Self {
            Hooked { abc: [0.0; 3], count: 0, seen: Vec::new() }
        }

        fn initialize(&mut self, _start_time: f64) -> Result<(), ModelError> {
            Ok(())
        }

        fn update_outputs(&mut self) {}

        fn do_step(&mut self, _current_time: f64, _step_size: f64) -> Result<(), ModelError> {
            Ok(())
        }
    }

    fn instance() -> Instance<Hooked> {
        let api = Api { names: &FMI2_NAMES, numbering: crate::model_description::Numbering::FMI2 };
        Instance::new("hooked", crate::guid::<Hooked>(), Logger::None, api, false)
    }

    #[test]
    fn the_hook_runs_after_each_accepted_write_of_its_variable_only() {
        let mut fmu = instance();
        // A block of a, b, c: b's hook runs once, after b holds its new value.
        assert_eq!(fmu.set_real(&[0, 1, 2], &[1.0, 2.0, 3.0]), fmi2Status::fmi2OK);
        assert_eq!((fmu.model.abc, fmu.model.seen.clone()), ([1.0, 2.0, 3.0], vec![2.0]));
        // Other variables alone: no hook.
        assert_eq!(fmu.set_real(&[0, 2], &[4.0, 5.0]), fmi2Status::fmi2OK);
        assert_eq!(fmu.model.seen, vec![2.0]);
        // b twice in one call: twice, each with its own value.
        assert_eq!(fmu.set_real(&[1, 1], &[6.0, 7.0]), fmi2Status::fmi2OK);
        assert_eq!(fmu.model.seen, vec![2.0, 6.0, 7.0]);
        // Refused (out of b's range, or with an unknown reference): nothing written, no hook.
        let before = fmu.model.clone();
        assert_eq!(fmu.set_real(&[0, 1], &[8.0, 11.0]), fmi2Status::fmi2Error);
        assert_eq!(fmu.set_real(&[1, 9], &[1.0, 1.0]), fmi2Status::fmi2Error);
        assert_eq!(fmu.model, before);
        // An Integer's hook, through fmi2SetInteger.
        assert_eq!(fmu.set_integer(&[0], &[3]), fmi2Status::fmi2OK);
        assert_eq!(fmu.model.seen, vec![2.0, 6.0, 7.0, 1003.0]);
    }

    #[test]
    fn the_native_runner_runs_the_hook_too() {
        let mut model = Hooked::new();
        crate::native::set_by_name(&mut model, "b", 4.5).expect("set");
        crate::native::set_by_name(&mut model, "a", 1.0).expect("set");
        assert_eq!(model.seen, vec![4.5]);
    }
}
