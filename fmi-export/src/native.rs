//! Runs a model natively, through the [`FmuModel`] trait and its variable table but without
//! the C ABI: the reference that the fmpy cross-checks compare the packaged FMU against
//! (same start values, same communication steps, so the trajectories must agree to
//! round-off).
//!
//! Each FMU crate has a two-line binary `<model>-native` calling [`cli_main`]:
//!
//! ```text
//! body-native --set hip_l.angle0=0.3 --step 1e-3 --stop 5 --output hip_l.angle,knee_l.angle
//! ```
//!
//! prints a CSV (`time,<outputs>`) with one row at the start time and one after each step,
//! every number in shortest round-trip form.

use crate::{Accessor, Causality, FmuModel, ModelError, Variability};
use std::fmt::Write as _;

/// Why a native run could not be set up or completed.
#[derive(Debug, thiserror::Error)]
pub enum NativeError {
    #[error("unknown variable `{0}`")]
    UnknownVariable(String),
    #[error("variable `{0}` cannot be set (only parameters and inputs can)")]
    NotSettable(String),
    #[error("value {value} for `{name}` is not finite")]
    NotFinite { name: String, value: f64 },
    #[error("bad argument: {0}")]
    BadArgument(String),
    #[error(transparent)]
    Model(#[from] ModelError),
}

/// A model instance driven natively from start time 0.
pub struct NativeRun<M: FmuModel> {
    model: M,
    time: f64,
    /// As the layer's `outputs_stale`: set by a set (and by a step of a model with
    /// `OUTPUTS_UPDATED_ON_READ`), cleared by the `update_outputs` of the next get.
    outputs_stale: bool,
}

impl<M: FmuModel> NativeRun<M> {
    /// A fresh model with `start_values` (name, value) applied; not yet initialised.
    pub fn new(start_values: &[(String, f64)]) -> Result<Self, NativeError> {
        let mut model = M::new();
        for (name, value) in start_values {
            set_by_name(&mut model, name, *value)?;
        }
        Ok(NativeRun { model, time: 0.0, outputs_stale: true })
    }

    /// `fmi2ExitInitializationMode` equivalent.
    pub fn initialize(&mut self) -> Result<(), NativeError> {
        self.model.initialize(self.time)?;
        self.outputs_stale = true;
        Ok(())
    }

    /// One communication step of `step_size` seconds from `current_time` (the caller owns the
    /// clock, as an FMI master does: FMPy passes `start + n·h`, not a running sum).
    pub fn step(&mut self, current_time: f64, step_size: f64) -> Result<(), NativeError> {
        self.model.do_step(current_time, step_size)?;
        self.outputs_stale = M::OUTPUTS_UPDATED_ON_READ;
        self.time = current_time + step_size;
        Ok(())
    }

    /// Sets an input between steps.
    pub fn set(&mut self, name: &str, value: f64) -> Result<(), NativeError> {
        set_by_name(&mut self.model, name, value)?;
        self.outputs_stale = true;
        Ok(())
    }

    /// The present value of a variable by name (Integer and Boolean as f64), with the outputs
    /// brought up to date first, as the layer's get does.
    pub fn get(&mut self, name: &str) -> Result<f64, NativeError> {
        if self.outputs_stale {
            self.model.update_outputs();
            self.outputs_stale = false;
        }
        let variable = M::variables()
            .iter()
            .find(|v| v.name == name)
            .ok_or_else(|| NativeError::UnknownVariable(name.to_string()))?;
        Ok(match &variable.accessor {
            Accessor::Real(field) => *field.get_mut(&mut self.model),
            Accessor::Integer(field) => f64::from(*field.get_mut(&mut self.model)),
            Accessor::Boolean(field) => f64::from(u8::from(*field.get_mut(&mut self.model))),
        })
    }

    pub fn time(&self) -> f64 {
        self.time
    }
}

pub(crate) fn set_by_name<M: FmuModel>(model: &mut M, name: &str, value: f64) -> Result<(), NativeError> {
    let variable = M::variables()
        .iter()
        .find(|v| v.name == name)
        .ok_or_else(|| NativeError::UnknownVariable(name.to_string()))?;
    let settable = matches!(variable.causality, Causality::Parameter | Causality::Input)
        && variable.variability != Variability::Constant;
    if !settable {
        return Err(NativeError::NotSettable(name.to_string()));
    }
    if !value.is_finite() {
        return Err(NativeError::NotFinite { name: name.to_string(), value });
    }
    match &variable.accessor {
        Accessor::Real(field) => *field.get_mut(model) = value,
        Accessor::Integer(field) => {
            if value.fract() != 0.0 || value < f64::from(i32::MIN) || value > f64::from(i32::MAX) {
                return Err(NativeError::BadArgument(format!("`{name}` is an Integer, got {value}")));
            }
            *field.get_mut(model) = value as i32
        }
        Accessor::Boolean(field) => *field.get_mut(model) = value != 0.0,
    }
    if let Some(hook) = &variable.on_set {
        hook(model);
    }
    Ok(())
}

/// Runs `stop / step` communication steps and returns the CSV text (`time,<outputs>`).
pub fn simulate_csv<M: FmuModel>(
    start_values: &[(String, f64)],
    step_size: f64,
    stop_time: f64,
    outputs: &[String],
) -> Result<String, NativeError> {
    if !(step_size.is_finite() && step_size > 0.0 && stop_time.is_finite() && stop_time >= 0.0) {
        return Err(NativeError::BadArgument(format!("step {step_size} / stop {stop_time}")));
    }
    let mut run = NativeRun::<M>::new(start_values)?;
    run.initialize()?;
    let steps = (stop_time / step_size).round() as u64;
    let mut csv = String::from("time");
    for name in outputs {
        csv.push(',');
        csv.push_str(name);
    }
    csv.push('\n');
    let row = |run: &mut NativeRun<M>, time: f64, csv: &mut String| -> Result<(), NativeError> {
        let _ = write!(csv, "{time:?}");
        for name in outputs {
            let value = run.get(name)?;
            let _ = write!(csv, ",{value:?}");
        }
        csv.push('\n');
        Ok(())
    };
    row(&mut run, 0.0, &mut csv)?;
    for i in 1..=steps {
        // communication points start + n·h and step sizes t_{n+1} − t_n, as FMPy computes them
        // (so the step size varies by round-off, exactly as in the importer)
        let (now, next) = ((i - 1) as f64 * step_size, i as f64 * step_size);
        run.step(now, next - now)?;
        row(&mut run, i as f64 * step_size, &mut csv)?;
    }
    Ok(csv)
}

/// The `<model>-native` command line: `--set NAME=VALUE` (repeatable), `--step H`,
/// `--stop T`, `--output A,B,...`. Prints the CSV to stdout; errors to stderr with exit 1.
pub fn cli_main<M: FmuModel>() -> std::process::ExitCode {
    match parse_and_run::<M>(std::env::args().skip(1).collect()) {
        Ok(csv) => {
            print!("{csv}");
            std::process::ExitCode::SUCCESS
        }
        Err(error) => {
            eprintln!("{}-native: {error}", M::MODEL_IDENTIFIER);
            std::process::ExitCode::FAILURE
        }
    }
}

fn parse_and_run<M: FmuModel>(args: Vec<String>) -> Result<String, NativeError> {
    let mut start_values = Vec::new();
    let mut step_size = 1e-3;
    let mut stop_time = M::default_experiment().map_or(1.0, |e| e.stop_time);
    let mut outputs: Vec<String> = M::variables()
        .iter()
        .filter(|v| v.causality == Causality::Output)
        .map(|v| v.name.clone())
        .collect();
    let number = |flag: &str, text: Option<&String>| -> Result<f64, NativeError> {
        let text = text.ok_or_else(|| NativeError::BadArgument(format!("{flag} needs a value")))?;
        text.parse().map_err(|_| NativeError::BadArgument(format!("{flag} {text}: not a number")))
    };
    let mut args = args.iter();
    while let Some(flag) = args.next() {
        match flag.as_str() {
            "--set" => {
                let pair = args.next().ok_or_else(|| NativeError::BadArgument("--set needs NAME=VALUE".into()))?;
                let (name, value) = pair
                    .split_once('=')
                    .ok_or_else(|| NativeError::BadArgument(format!("--set {pair}: expected NAME=VALUE")))?;
                let value = match value {
                    "true" => 1.0,
                    "false" => 0.0,
                    v => v.parse().map_err(|_| NativeError::BadArgument(format!("--set {pair}: not a number")))?,
                };
                start_values.push((name.to_string(), value));
            }
            "--step" => step_size = number("--step", args.next())?,
            "--stop" => stop_time = number("--stop", args.next())?,
            "--output" => {
                let list = args.next().ok_or_else(|| NativeError::BadArgument("--output needs names".into()))?;
                outputs = list.split(',').map(str::to_string).collect();
            }
            other => return Err(NativeError::BadArgument(format!("unknown flag {other}"))),
        }
    }
    simulate_csv::<M>(&start_values, step_size, stop_time, &outputs)
}
