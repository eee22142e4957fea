//! System descriptions: which FMUs, how they are wired, their parameters, the experiment.
//!
//! A system is written in TOML, or comes from an SSP package ([`crate::ssp`]) read into the
//! same [`SystemDescription`]:
//!
//! ```toml
//! step = 0.001          # communication step h (s)
//! stop_time = 10.0      # s
//! start_time = 0.0      # s (optional)
//!
//! [fmu.body]            # instance name "body" (no dots)
//! path = "../target/fmu/body.fmu"    # relative to this file
//! [fmu.body.parameters]               # parameters and start values
//! "stops.enabled" = true              # quoted: the FMI name itself
//! hip_l.angle0 = 0.1                  # dotted keys are joined back into "hip_l.angle0"
//!
//! [fmu.controller]
//! path = "../target/fmu/controller.fmu"
//!
//! connect_by_name = true   # (default) each input is fed by the same-named output of another FMU
//!
//! [[connection]]           # explicit connections (take precedence over by-name wiring)
//! from = "body.hip_l.angle"          # "<instance>.<output>"
//! to = "controller.hip_l.angle"      # "<instance>.<input>"
//!
//! record = ["body.hip_l.angle", "controller.hip_l.torque"]  # default: every Real output
//!
//! coupling = "gauss-seidel" # or "jacobi" (see `master`); `simulate --coupling` overrides it
//!
//! [walking]                # optional: apply the stop rules and score the run (SPEC 4.2-4.3)
//! body = "body"
//! controller = "controller"
//! fitness = "eq10"         # or "torque-power", "speed-target", "effort"
//! speed = 1.33             # effort and speed-target: the requested speed (m/s)
//! grf_limit = 1.5          # effort: the force limit (body weights)
//! ```
//!
//! [`resolve`] checks everything before anything runs: unknown instances and variables,
//! causality and type mismatches, inputs fed twice, non-finite or mistyped values (errors) and
//! unconnected inputs (warnings).

use std::collections::{BTreeMap, HashMap};
use std::path::{Path, PathBuf};

use serde::{Deserialize, Serialize};

use crate::error::{closest_name, SystemError};
use crate::fmu::description::{Causality, ModelInterface, VarType, Variability, VariableInfo};
pub use crate::master::Coupling;
use crate::master::slave::{StartValue, Value};
use crate::walking::scoring::FitnessKind;

fn yes() -> bool {
    true
}

/// The TOML file, as written.
#[derive(Debug, Clone, Serialize, Deserialize)]
#[serde(deny_unknown_fields)]
pub struct SystemDescription {
    /// Communication step h (s).
    pub step: f64,
    /// End of the run (s).
    pub stop_time: f64,
    #[serde(default)]
    pub start_time: f64,
    /// FMUs by instance name.
    pub fmu: BTreeMap<String, FmuEntry>,
    #[serde(default = "yes")]
    pub connect_by_name: bool,
    #[serde(default)]
    pub connection: Vec<ConnectionEntry>,
    /// `<instance>.<variable>` names to record; `None`: every Real output.
    #[serde(default)]
    pub record: Option<Vec<String>>,
    #[serde(default)]
    pub walking: Option<WalkingEntry>,
    /// How the master couples the FMUs at a communication point (default: Gauss-Seidel).
    #[serde(default)]
    pub coupling: Coupling,
    /// The unpacked SSP package the FMU paths point into (none for a TOML file): kept alive
    /// as long as the description or a system resolved from it, then deleted.
    #[serde(skip)]
    pub package: Option<std::sync::Arc<tempfile::TempDir>>,
}

/// One FMU of a system.
#[derive(Debug, Clone, Serialize, Deserialize)]
#[serde(deny_unknown_fields)]
pub struct FmuEntry {
    /// Path to the `.fmu`, relative to the system file's directory.
    pub path: PathBuf,
    /// Parameter and start values by FMI variable name (nested tables are joined with dots).
    #[serde(default)]
    pub parameters: toml::Table,
}

/// An explicit connection `from` (an output) → `to` (an input).
#[derive(Debug, Clone, Serialize, Deserialize)]
#[serde(deny_unknown_fields)]
pub struct ConnectionEntry {
    pub from: String,
    pub to: String,
}

/// Marks a system as the walking system: stop rules and fitness apply.
#[derive(Debug, Clone, Serialize, Deserialize)]
#[serde(deny_unknown_fields)]
pub struct WalkingEntry {
    pub body: String,
    pub controller: String,
    #[serde(default)]
    pub fitness: FitnessKind,
    /// The requested speed (m/s) of the `effort` and `speed-target` fitness functions
    /// (default 1.33).
    #[serde(default, skip_serializing_if = "Option::is_none")]
    pub speed: Option<f64>,
    /// The `effort` fitness's limit on the filtered vertical foot forces (body weights,
    /// default 1.5).
    #[serde(default, skip_serializing_if = "Option::is_none")]
    pub grf_limit: Option<f64>,
}

impl SystemDescription {
    /// Reads a system file: an SSP package (`.ssp`) or a bare `SystemStructure.ssd` beside
    /// its FMUs (see [`crate::ssp`]), else TOML. Relative FMU paths are made relative to the
    /// file's directory.
    pub fn from_file(path: &Path) -> Result<Self, SystemError> {
        if crate::ssp::is_ssp_path(path) {
            return Ok(crate::ssp::read(path)?);
        }
        let text = std::fs::read_to_string(path).map_err(|source| SystemError::Io {
            path: path.to_owned(),
            source,
        })?;
        let mut description: SystemDescription = toml::from_str(&text).map_err(|e| SystemError::Parse {
            path: path.to_owned(),
            message: e.to_string(),
        })?;
        let base = path.parent().unwrap_or(Path::new("."));
        for entry in description.fmu.values_mut() {
            if entry.path.is_relative() {
                entry.path = base.join(&entry.path);
            }
        }
        Ok(description)
    }

    /// The default walking system (SPEC 5.4): body and controller wired by name, stops on,
    /// free pelvis, 1 ms communication step, 10 s.
    pub fn default_walking(fmu_dir: &Path) -> Self {
        let mut body_parameters = toml::Table::new();
        for (name, value) in walking_body_start_values() {
            body_parameters.insert(name, value);
        }
        let mut fmu = BTreeMap::new();
        fmu.insert(
            "body".to_owned(),
            FmuEntry {
                path: fmu_dir.join("body.fmu"),
                parameters: body_parameters,
            },
        );
        fmu.insert(
            "controller".to_owned(),
            FmuEntry {
                path: fmu_dir.join("controller.fmu"),
                parameters: toml::Table::new(),
            },
        );
        SystemDescription {
            step: 1e-3,
            stop_time: crate::walking::scoring::MAX_RUN_TIME,
            start_time: 0.0,
            fmu,
            connect_by_name: true,
            connection: Vec::new(),
            record: None,
            walking: Some(WalkingEntry {
                body: "body".into(),
                controller: "controller".into(),
                fitness: FitnessKind::default(),
                speed: None,
                grf_limit: None,
            }),
            coupling: Coupling::default(),
            package: None,
        }
    }
}

/// The body the walking system starts: the body FMU's defaults ([`fmu_body::scenario::swing`])
/// with the posture of [`fmu_body::scenario::standing`] (free pelvis, feet flat on the ground,
/// one foot 0.1 m ahead) and the physical stops on (SPEC 5.4). The system file sets it through
/// [`walking_body_start_values`]; [`crate::walking::direct`] builds it directly.
pub fn walking_body() -> fmu_body::scenario::Scenario {
    let (mut body, standing) = (fmu_body::scenario::swing(), fmu_body::scenario::standing());
    body.params.trunk_fixed = standing.params.trunk_fixed;
    body.params.stops.enabled = true;
    body.params.ground_height = standing.params.ground_height;
    body.q0[fmu_body::dof::PELVIS_Y] = standing.q0[fmu_body::dof::PELVIS_Y];
    body.q0[fmu_body::dof::HIP_L..].copy_from_slice(&standing.q0[fmu_body::dof::HIP_L..]);
    body
}

/// The start values that make the body FMU [`walking_body`], as FMU parameter names. A subject
/// of another size stands on its own legs through [`crate::subject::Subject::apply`].
pub fn walking_body_start_values() -> Vec<(String, toml::Value)> {
    let body = walking_body();
    let mut values = vec![
        ("trunk_fixed".to_owned(), toml::Value::Boolean(body.params.trunk_fixed)),
        ("stops.enabled".to_owned(), toml::Value::Boolean(body.params.stops.enabled)),
        ("ground.height".to_owned(), toml::Value::Float(body.params.ground_height)),
        ("pelvis.y0".to_owned(), toml::Value::Float(body.q0[fmu_body::dof::PELVIS_Y])),
        // No push in the nominal run: the disturbance input is held at zero on purpose.
        ("push.x".to_owned(), toml::Value::Float(0.0)),
        ("push.y".to_owned(), toml::Value::Float(0.0)),
    ];
    for (j, joint) in crate::walking::scoring::JOINTS.iter().enumerate() {
        values.push((format!("{joint}.angle0"), toml::Value::Float(body.q0[fmu_body::dof::HIP_L + j])));
    }
    values
}

/// A variable of one FMU of a resolved system.
#[derive(Debug, Clone, Copy, PartialEq, Eq, Hash)]
pub struct Endpoint {
    /// Index into [`ResolvedSystem::fmus`].
    pub fmu: usize,
    /// Index into that FMU's [`ModelInterface::variables`].
    pub variable: usize,
}

/// One FMU, checked.
#[derive(Debug, Clone)]
pub struct ResolvedFmu {
    pub name: String,
    pub path: PathBuf,
    pub interface: ModelInterface,
    pub start_values: Vec<StartValue>,
}

/// An output → input connection, checked.
#[derive(Debug, Clone, Copy, PartialEq, Eq)]
pub struct Connection {
    pub from: Endpoint,
    pub to: Endpoint,
}

/// Which instances play body and controller in a walking system.
#[derive(Debug, Clone, Copy, PartialEq)]
pub struct WalkingRoles {
    pub body: usize,
    pub controller: usize,
    pub fitness: FitnessKind,
    /// [`WalkingEntry::speed`].
    pub speed: Option<f64>,
    /// [`WalkingEntry::grf_limit`].
    pub grf_limit: Option<f64>,
}

/// A system whose every name has been checked against the FMUs' model descriptions.
#[derive(Debug, Clone)]
pub struct ResolvedSystem {
    pub fmus: Vec<ResolvedFmu>,
    pub connections: Vec<Connection>,
    pub record: Vec<Endpoint>,
    pub step: f64,
    pub start_time: f64,
    pub stop_time: f64,
    pub walking: Option<WalkingRoles>,
    pub coupling: Coupling,
    /// Things that are allowed but probably unintended (e.g. an unconnected input).
    pub warnings: Vec<String>,
    /// See [`SystemDescription::package`].
    pub package: Option<std::sync::Arc<tempfile::TempDir>>,
}

impl ResolvedSystem {
    /// `<instance>.<variable>` of an endpoint.
    pub fn qualified_name(&self, endpoint: Endpoint) -> String {
        let fmu = &self.fmus[endpoint.fmu];
        format!("{}.{}", fmu.name, fmu.interface.variables[endpoint.variable].name)
    }

    pub fn fmu_index(&self, name: &str) -> Option<usize> {
        self.fmus.iter().position(|f| f.name == name)
    }

    /// Finds `variable` of instance `fmu`.
    pub fn endpoint(&self, fmu: usize, variable: &str) -> Option<Endpoint> {
        self.fmus[fmu]
            .interface
            .index_of(variable)
            .map(|variable| Endpoint { fmu, variable })
    }
}

/// Extracts each FMU's model description (without loading binaries) and resolves the system.
pub fn load_and_resolve(description: &SystemDescription) -> Result<ResolvedSystem, SystemError> {
    let mut interfaces = Vec::with_capacity(description.fmu.len());
    for entry in description.fmu.values() {
        let (_extracted, interface) = crate::fmu::inspect(&entry.path)?;
        interfaces.push(interface);
    }
    resolve(description, interfaces)
}

/// Checks a description against the FMUs' interfaces (given in the order of
/// `description.fmu`, i.e. sorted by instance name).
pub fn resolve(description: &SystemDescription, interfaces: Vec<ModelInterface>) -> Result<ResolvedSystem, SystemError> {
    check_experiment(description)?;
    if description.fmu.is_empty() {
        return Err(SystemError::Invalid("no FMUs: add at least one [fmu.<name>] table".into()));
    }
    if interfaces.len() != description.fmu.len() {
        return Err(SystemError::Invalid(format!(
            "{} FMUs described but {} model descriptions given",
            description.fmu.len(),
            interfaces.len()
        )));
    }

    let mut fmus = Vec::with_capacity(interfaces.len());
    for ((name, entry), interface) in description.fmu.iter().zip(interfaces) {
        if name.is_empty() || name.contains('.') {
            return Err(SystemError::Invalid(format!(
                "instance name {name:?} must be non-empty and contain no dot"
            )));
        }
        let mut parameters = Vec::new();
        flatten_table("", &entry.parameters, &mut parameters);
        let mut start_values = Vec::with_capacity(parameters.len());
        for (variable, value) in &parameters {
            start_values.push(start_value(name, &interface, variable, value)?);
        }
        fmus.push(ResolvedFmu {
            name: name.clone(),
            path: entry.path.clone(),
            interface,
            start_values,
        });
    }

    let names: Vec<&str> = fmus.iter().map(|f| f.name.as_str()).collect();
    let lookup = |qualified: &str, context: &str| -> Result<Endpoint, SystemError> {
        let (instance, variable) = qualified.split_once('.').ok_or_else(|| {
            SystemError::Invalid(format!("{context}: {qualified:?} is not of the form <instance>.<variable>"))
        })?;
        let fmu = names.iter().position(|n| *n == instance).ok_or_else(|| SystemError::UnknownInstance {
            instance: instance.to_owned(),
            context: context.to_owned(),
            known: names.join(", "),
        })?;
        let variable_index = fmus[fmu].interface.index_of(variable).ok_or_else(|| SystemError::UnknownVariable {
            instance: instance.to_owned(),
            variable: variable.to_owned(),
            context: context.to_owned(),
            closest: closest_name(variable, fmus[fmu].interface.variables.iter().map(|v| v.name.as_str())),
        })?;
        Ok(Endpoint {
            fmu,
            variable: variable_index,
        })
    };
    let qualified = |e: Endpoint| format!("{}.{}", fmus[e.fmu].name, fmus[e.fmu].interface.variables[e.variable].name);
    let variable = |e: Endpoint| &fmus[e.fmu].interface.variables[e.variable];

    // Explicit connections first.
    let mut fed_by: HashMap<Endpoint, Endpoint> = HashMap::new();
    let mut connections = Vec::new();
    for entry in &description.connection {
        let context = format!("connection {} -> {}", entry.from, entry.to);
        let from = lookup(&entry.from, &context)?;
        let to = lookup(&entry.to, &context)?;
        for (endpoint, expected) in [(from, Causality::Output), (to, Causality::Input)] {
            let v = variable(endpoint);
            if v.causality != expected {
                return Err(SystemError::Causality {
                    instance: fmus[endpoint.fmu].name.clone(),
                    variable: v.name.clone(),
                    found: v.causality.to_string(),
                    expected: expected.to_string(),
                    context: context.clone(),
                });
            }
        }
        if variable(from).var_type != variable(to).var_type {
            return Err(SystemError::TypeMismatch {
                from: qualified(from),
                to: qualified(to),
                from_type: variable(from).var_type.to_string(),
                to_type: variable(to).var_type.to_string(),
            });
        }
        if let Some(first) = fed_by.insert(to, from) {
            return Err(SystemError::InputFedTwice {
                input: qualified(to),
                first: qualified(first),
                second: qualified(from),
            });
        }
        connections.push(Connection { from, to });
    }

    // Same-name wiring for the inputs not connected explicitly.
    if description.connect_by_name {
        for (fmu_index, fmu) in fmus.iter().enumerate() {
            for (variable_index, input) in fmu.interface.variables.iter().enumerate() {
                let to = Endpoint {
                    fmu: fmu_index,
                    variable: variable_index,
                };
                if input.causality != Causality::Input || fed_by.contains_key(&to) {
                    continue;
                }
                let mut source: Option<Endpoint> = None;
                for (other_index, other) in fmus.iter().enumerate() {
                    if other_index == fmu_index {
                        continue;
                    }
                    let Some(output_index) = other.interface.index_of(&input.name) else { continue };
                    let output = &other.interface.variables[output_index];
                    if output.causality != Causality::Output || output.var_type != input.var_type {
                        continue;
                    }
                    let from = Endpoint {
                        fmu: other_index,
                        variable: output_index,
                    };
                    if let Some(first) = source {
                        return Err(SystemError::InputFedTwice {
                            input: qualified(to),
                            first: qualified(first),
                            second: format!(
                                "{} (same-name wiring is ambiguous: add an explicit [[connection]])",
                                qualified(from)
                            ),
                        });
                    }
                    source = Some(from);
                }
                if let Some(from) = source {
                    fed_by.insert(to, from);
                    connections.push(Connection { from, to });
                }
            }
        }
    }

    let mut warnings = Vec::new();
    for (fmu_index, fmu) in fmus.iter().enumerate() {
        for (variable_index, v) in fmu.interface.variables.iter().enumerate() {
            let endpoint = Endpoint {
                fmu: fmu_index,
                variable: variable_index,
            };
            // An input the system file gives a value is held there on purpose (the body's
            // push, which the master or a disturbance drives); only a forgotten one warns.
            let set_here = fmu
                .start_values
                .iter()
                .any(|s| s.value_reference == v.value_reference && s.value.var_type() == v.var_type);
            if v.causality == Causality::Input && !fed_by.contains_key(&endpoint) && !set_here {
                warnings.push(format!(
                    "input {}.{} is not connected; it keeps its start value (set it in the system file to hold a value on purpose)",
                    fmu.name, v.name
                ));
            }
        }
    }

    let record = match &description.record {
        Some(names) => {
            let mut record = Vec::with_capacity(names.len());
            for name in names {
                let endpoint = lookup(name, "record")?;
                let v = variable(endpoint);
                if v.var_type != VarType::Real {
                    return Err(SystemError::Invalid(format!(
                        "record: {name} is {}; only Real variables can be recorded",
                        v.var_type
                    )));
                }
                record.push(endpoint);
            }
            record
        }
        None => fmus
            .iter()
            .enumerate()
            .flat_map(|(fmu_index, fmu)| {
                fmu.interface.variables.iter().enumerate().filter_map(move |(variable_index, v)| {
                    (v.causality == Causality::Output && v.var_type == VarType::Real).then_some(Endpoint {
                        fmu: fmu_index,
                        variable: variable_index,
                    })
                })
            })
            .collect(),
    };

    let walking = match &description.walking {
        None => None,
        Some(entry) => {
            let find = |instance: &str| {
                names.iter().position(|n| *n == instance).ok_or_else(|| SystemError::UnknownInstance {
                    instance: instance.to_owned(),
                    context: "[walking]".into(),
                    known: names.join(", "),
                })
            };
            Some(WalkingRoles {
                body: find(&entry.body)?,
                controller: find(&entry.controller)?,
                fitness: entry.fitness,
                speed: entry.speed,
                grf_limit: entry.grf_limit,
            })
        }
    };

    Ok(ResolvedSystem {
        fmus,
        connections,
        record,
        step: description.step,
        start_time: description.start_time,
        stop_time: description.stop_time,
        walking,
        coupling: description.coupling,
        warnings,
        package: description.package.clone(),
    })
}

fn check_experiment(description: &SystemDescription) -> Result<(), SystemError> {
    let SystemDescription {
        step,
        start_time,
        stop_time,
        ..
    } = *description;
    if !(step.is_finite() && step > 0.0) {
        return Err(SystemError::Invalid(format!("step must be a positive number of seconds, got {step}")));
    }
    if !(start_time.is_finite() && stop_time.is_finite() && stop_time > start_time) {
        return Err(SystemError::Invalid(format!(
            "stop_time ({stop_time}) must be finite and after start_time ({start_time})"
        )));
    }
    if (stop_time - start_time) / step > 1e9 {
        return Err(SystemError::Invalid(format!(
            "{} communication steps requested; refusing more than 1e9",
            ((stop_time - start_time) / step).round()
        )));
    }
    Ok(())
}

/// Joins nested TOML tables into dotted FMI names: `{hip_l = {angle0 = 1}}` → `hip_l.angle0`.
fn flatten_table(prefix: &str, table: &toml::Table, out: &mut Vec<(String, toml::Value)>) {
    for (key, value) in table {
        let name = if prefix.is_empty() {
            key.clone()
        } else {
            format!("{prefix}.{key}")
        };
        match value {
            toml::Value::Table(inner) => flatten_table(&name, inner, out),
            other => out.push((name, other.clone())),
        }
    }
}

/// The variable `variable` of `instance` if a start value may be given to it (a parameter or
/// an input that is not a constant), else why not, naming the closest name for a typo.
pub fn settable_variable<'a>(instance: &str, interface: &'a ModelInterface, variable: &str) -> Result<&'a VariableInfo, SystemError> {
    let v = interface.variable(variable).ok_or_else(|| SystemError::UnknownVariable {
        instance: instance.to_owned(),
        variable: variable.to_owned(),
        context: "parameters".into(),
        closest: closest_name(variable, interface.variables.iter().map(|v| v.name.as_str())),
    })?;
    let settable = matches!(v.causality, Causality::Parameter | Causality::Input) && v.variability != Variability::Constant;
    if !settable {
        return Err(SystemError::Causality {
            instance: instance.to_owned(),
            variable: variable.to_owned(),
            found: v.causality.to_string(),
            expected: "parameter or input".into(),
            context: "parameters".into(),
        });
    }
    Ok(v)
}

/// Checks and converts one parameter value. Public so that other front ends (the controller
/// parameter JSON) apply the same rules.
pub fn start_value(
    instance: &str,
    interface: &ModelInterface,
    variable: &str,
    value: &toml::Value,
) -> Result<StartValue, SystemError> {
    let v = settable_variable(instance, interface, variable)?;
    let bad = |problem: String| SystemError::BadValue {
        instance: instance.to_owned(),
        variable: variable.to_owned(),
        problem,
    };
    if !v.var_type.is_settable() {
        return Err(bad(format!(
            "it is a {} variable, and the master sets Real (Float64), Integer (Int32) and Boolean values only",
            v.var_type
        )));
    }
    let converted = match (v.var_type, value) {
        (VarType::Real, toml::Value::Float(x)) => Value::Real(*x),
        (VarType::Real, toml::Value::Integer(i)) => Value::Real(*i as f64),
        (VarType::Integer, toml::Value::Integer(i)) => {
            Value::Integer(i32::try_from(*i).map_err(|_| bad(format!("{i} does not fit a 32-bit Integer")))?)
        }
        (VarType::Boolean, toml::Value::Boolean(b)) => Value::Boolean(*b),
        (var_type, other) => {
            return Err(bad(format!(
                "{var_type} variable given a {} ({other})",
                other.type_str()
            )))
        }
    };
    if let Value::Real(x) = converted {
        if !x.is_finite() {
            return Err(bad(format!("{x} is not a finite number")));
        }
    }
    // The FMU's declared range: a value outside it would only be refused by the FMU's
    // fmi2SetReal once the run starts (or, worse, accepted and run with).
    let number = match converted {
        Value::Real(x) => Some(x),
        Value::Integer(i) => Some(f64::from(i)),
        Value::Boolean(_) => None,
    };
    if let Some(x) = number {
        if v.min.is_some_and(|min| x < min) || v.max.is_some_and(|max| x > max) {
            let show = |bound: Option<f64>| bound.map_or_else(|| "-".to_owned(), |b| format!("{b:?}"));
            return Err(bad(format!(
                "{x:?} is outside the FMU's range [{}, {}] (min, max of its model description)",
                show(v.min),
                show(v.max)
            )));
        }
    }
    Ok(StartValue {
        value_reference: v.value_reference,
        value: converted,
    })
}

#[cfg(test)]
mod tests {
    use super::*;
    use crate::fmu::description::VariableInfo;

    fn var(name: &str, vr: u32, causality: Causality, var_type: VarType) -> VariableInfo {
        VariableInfo {
            name: name.into(),
            value_reference: vr,
            causality,
            variability: if causality == Causality::Parameter {
                Variability::Fixed
            } else {
                Variability::Continuous
            },
            var_type,
            start: None,
            description: None,
            min: None,
            max: None,
            output_dependencies: None,
        }
    }

    /// "body": outputs a.angle, x; input a.torque; parameter m.
    /// "ctrl": input a.angle; output a.torque; parameter k, flag (Boolean).
    fn interfaces() -> Vec<ModelInterface> {
        let body = ModelInterface::from_variables(
            "body.fmu",
            "body",
            vec![
                var("a.angle", 0, Causality::Output, VarType::Real),
                var("x", 1, Causality::Output, VarType::Real),
                var("a.torque", 2, Causality::Input, VarType::Real),
                var("m", 3, Causality::Parameter, VarType::Real),
                var("contact", 0, Causality::Output, VarType::Boolean),
            ],
        )
        .expect("body");
        let ctrl = ModelInterface::from_variables(
            "ctrl.fmu",
            "ctrl",
            vec![
                var("a.angle", 0, Causality::Input, VarType::Real),
                var("a.torque", 1, Causality::Output, VarType::Real),
                var("k", 2, Causality::Parameter, VarType::Real),
                var("flag", 0, Causality::Parameter, VarType::Boolean),
            ],
        )
        .expect("ctrl");
        vec![body, ctrl] // sorted by instance name: body < ctrl
    }

    fn description(extra: &str) -> SystemDescription {
        let text = format!(
            "step = 0.001\nstop_time = 1.0\n{extra}\n[fmu.body]\npath = \"body.fmu\"\n[fmu.ctrl]\npath = \"ctrl.fmu\"\n"
        );
        toml::from_str(&text).expect("toml")
    }

    #[test]
    fn wires_by_name() {
        let system = resolve(&description(""), interfaces()).expect("resolve");
        assert_eq!(system.connections.len(), 2);
        let names: Vec<(String, String)> = system
            .connections
            .iter()
            .map(|c| (system.qualified_name(c.from), system.qualified_name(c.to)))
            .collect();
        assert!(names.contains(&("body.a.angle".into(), "ctrl.a.angle".into())));
        assert!(names.contains(&("ctrl.a.torque".into(), "body.a.torque".into())));
        assert!(system.warnings.is_empty(), "{:?}", system.warnings);
        // Default record: every Real output.
        assert_eq!(system.record.len(), 3);
    }

    #[test]
    fn unconnected_input_is_a_warning() {
        let system = resolve(&description("connect_by_name = false"), interfaces()).expect("resolve");
        assert!(system.connections.is_empty());
        assert_eq!(system.warnings.len(), 2, "{:?}", system.warnings);
        assert!(system.warnings.iter().any(|w| w.contains("body.a.torque")));
        // An input given a value in the system file is held on purpose: no warning.
        let held = resolve(&description("connect_by_name = false\n[fmu.body.parameters]\n\"a.torque\" = 0.0"), interfaces()).expect("resolve");
        assert_eq!(held.warnings.len(), 1, "{:?}", held.warnings);
        assert!(!held.warnings.iter().any(|w| w.contains("body.a.torque")));
    }

    #[test]
    fn parameters_are_typed_and_nested_keys_joined() {
        let d = description("[fmu.ctrl.parameters]\nk = 3\nflag = true\n[fmu.body.parameters]\nm = 2.5");
        let system = resolve(&d, interfaces()).expect("resolve");
        let ctrl = &system.fmus[1];
        assert!(ctrl.start_values.contains(&StartValue {
            value_reference: 2,
            value: Value::Real(3.0)
        }));
        assert!(ctrl.start_values.contains(&StartValue {
            value_reference: 0,
            value: Value::Boolean(true)
        }));
        let d = description("[fmu.body.parameters]\na.torque = 1.5");
        let system = resolve(&d, interfaces()).expect("dotted key joined into a.torque");
        assert_eq!(system.fmus[0].start_values[0].value_reference, 2);
    }

    #[test]
    fn unknown_variable_is_named() {
        let d = description("[[connection]]\nfrom = \"body.nope\"\nto = \"ctrl.a.angle\"");
        let err = resolve(&d, interfaces()).expect_err("unknown");
        let text = err.to_string();
        assert!(matches!(err, SystemError::UnknownVariable { .. }), "{text}");
        assert!(text.contains("\"nope\"") && text.contains("\"body\""), "{text}");
    }

    #[test]
    fn unknown_instance_is_named() {
        let d = description("record = [\"legs.a.angle\"]");
        let err = resolve(&d, interfaces()).expect_err("unknown instance");
        assert!(err.to_string().contains("\"legs\""), "{err}");
    }

    #[test]
    fn causality_mismatch() {
        let d = description("[[connection]]\nfrom = \"body.a.torque\"\nto = \"ctrl.a.angle\"");
        let err = resolve(&d, interfaces()).expect_err("input used as source");
        assert!(matches!(err, SystemError::Causality { .. }), "{err}");
        let d = description("[fmu.body.parameters]\nx = 1.0");
        let err = resolve(&d, interfaces()).expect_err("output given a value");
        assert!(matches!(err, SystemError::Causality { .. }), "{err}");
    }

    #[test]
    fn type_mismatch() {
        let d = description("[[connection]]\nfrom = \"body.contact\"\nto = \"ctrl.a.angle\"");
        let err = resolve(&d, interfaces()).expect_err("Boolean into Real");
        assert!(matches!(err, SystemError::TypeMismatch { .. }), "{err}");
        let text = err.to_string();
        assert!(text.contains("body.contact") && text.contains("ctrl.a.angle"), "{text}");
    }

    #[test]
    fn input_fed_twice() {
        let d = description(
            "[[connection]]\nfrom = \"body.a.angle\"\nto = \"ctrl.a.angle\"\n[[connection]]\nfrom = \"body.x\"\nto = \"ctrl.a.angle\"",
        );
        let err = resolve(&d, interfaces()).expect_err("twice");
        assert!(matches!(err, SystemError::InputFedTwice { .. }), "{err}");
    }

    #[test]
    fn explicit_connection_overrides_by_name() {
        let d = description("[[connection]]\nfrom = \"body.x\"\nto = \"ctrl.a.angle\"");
        let system = resolve(&d, interfaces()).expect("resolve");
        let feeding: Vec<String> = system
            .connections
            .iter()
            .filter(|c| system.qualified_name(c.to) == "ctrl.a.angle")
            .map(|c| system.qualified_name(c.from))
            .collect();
        assert_eq!(feeding, vec!["body.x".to_string()]);
    }

    #[test]
    fn bad_values() {
        for (text, needle) in [
            ("m = nan", "finite"),
            ("m = inf", "finite"),
            ("m = true", "boolean"),
            ("m = \"heavy\"", "string"),
        ] {
            let d = description(&format!("[fmu.body.parameters]\n{text}"));
            let err = resolve(&d, interfaces()).expect_err(text);
            assert!(matches!(err, SystemError::BadValue { .. }), "{text}: {err}");
            assert!(err.to_string().contains(needle), "{text}: {err}");
        }
    }

    #[test]
    fn bad_experiment() {
        let mut d = description("");
        d.step = 0.0;
        assert!(resolve(&d, interfaces()).is_err());
        let mut d = description("");
        d.stop_time = -1.0;
        assert!(resolve(&d, interfaces()).is_err());
        let mut d = description("");
        d.step = f64::NAN;
        assert!(resolve(&d, interfaces()).is_err());
    }

    #[test]
    fn unknown_toml_key_is_rejected() {
        let text = "step = 0.001\nstop_time = 1.0\nstpo = 3\n[fmu.body]\npath = \"b.fmu\"";
        assert!(toml::from_str::<SystemDescription>(text).is_err());
    }
}
