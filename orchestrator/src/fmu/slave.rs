//! One FMI 2.0 Co-Simulation FMU as a [`Slave`]: imported and loaded with the `fmi` crate,
//! called through [`CsInstance`].
//!
//! Threads: the instance holds a raw component pointer and is not `Send`, so an
//! [`FmiSlave`] lives and dies on the thread that created it. Each optimiser worker thread
//! therefore creates its own slaves (see [`crate::walking::FmiWalkingEvaluator`]). Each
//! [`FmiSlave::load`] extracts the archive into its own directory, so every instance also gets
//! its own copy of the shared library: FMUs with process-global state cannot interfere across
//! threads.

use std::path::Path;

use fmi::fmi2::import::Fmi2Import;
use fmi::traits::FmiImport;

use crate::error::{ImportError, SlaveError};
use crate::fmu::description::ModelInterface;
use crate::fmu::instance::CsInstance;
use crate::fmu::{extract, platform_folder};
use crate::slave::{Slave, StartValue, Value};

/// An instantiated FMI 2.0 CS FMU.
pub struct FmiSlave {
    name: String,
    interface: ModelInterface,
    // Field order matters: the instance (and its loaded library) must be dropped before the
    // import, whose drop deletes the extracted directory.
    instance: CsInstance,
    _import: Fmi2Import,
    // Scratch buffers for typed sets, reused to avoid allocation.
    real_refs: Vec<u32>,
    real_values: Vec<f64>,
    int_refs: Vec<u32>,
    int_values: Vec<i32>,
    bool_refs: Vec<u32>,
    bool_values: Vec<i32>,
}

impl std::fmt::Debug for FmiSlave {
    fn fmt(&self, f: &mut std::fmt::Formatter<'_>) -> std::fmt::Result {
        f.debug_struct("FmiSlave")
            .field("name", &self.name)
            .field("source", &self.interface.source)
            .finish_non_exhaustive()
    }
}

fn status_text(error: impl std::fmt::Display) -> String {
    error.to_string()
}

impl FmiSlave {
    /// Extracts `path` (safely), checks its description, loads the library and instantiates
    /// it as `instance_name`.
    pub fn load(path: &Path, instance_name: &str) -> Result<Self, ImportError> {
        let extracted = extract(path)?;
        let interface = ModelInterface::parse(path, &extracted.model_description_xml)?;
        let folder = platform_folder().ok_or_else(|| ImportError::MissingBinary {
            path: path.to_owned(),
            expected: format!("a binary for {}/{}, which FMI 2.0 has no folder for", std::env::consts::OS, std::env::consts::ARCH),
        })?;
        let library = Path::new("binaries")
            .join(folder)
            .join(format!("{}{}", interface.model_identifier, std::env::consts::DLL_SUFFIX));
        if !extracted.dir.path().join(&library).is_file() {
            return Err(ImportError::MissingBinary {
                path: path.to_owned(),
                expected: library.display().to_string(),
            });
        }
        let fmi_error = |message: String| ImportError::Fmi {
            path: path.to_owned(),
            message,
        };
        let import = Fmi2Import::new(extracted.dir, &extracted.model_description_xml)
            .map_err(|e| fmi_error(format!("the fmi crate cannot read the model description: {e}")))?;
        let instance = CsInstance::new(&import, &interface.model_identifier, instance_name)
            .map_err(|e| fmi_error(format!("{}: {e}", library.display())))?;
        Ok(FmiSlave {
            name: instance_name.to_owned(),
            interface,
            instance,
            _import: import,
            real_refs: Vec::new(),
            real_values: Vec::new(),
            int_refs: Vec::new(),
            int_values: Vec::new(),
            bool_refs: Vec::new(),
            bool_values: Vec::new(),
        })
    }

    fn error(&self, call: &'static str, status: impl std::fmt::Display) -> SlaveError {
        SlaveError {
            instance: self.name.clone(),
            call,
            status: status_text(status),
        }
    }
}

impl Slave for FmiSlave {
    fn instance_name(&self) -> &str {
        &self.name
    }

    fn interface(&self) -> &ModelInterface {
        &self.interface
    }

    fn reset(&mut self) -> Result<(), SlaveError> {
        self.instance.reset().map_err(|e| self.error("fmi2Reset", e))?;
        Ok(())
    }

    fn set_start_values(&mut self, values: &[StartValue]) -> Result<(), SlaveError> {
        self.real_refs.clear();
        self.real_values.clear();
        self.int_refs.clear();
        self.int_values.clear();
        self.bool_refs.clear();
        self.bool_values.clear();
        for start in values {
            match start.value {
                Value::Real(v) => {
                    self.real_refs.push(start.value_reference);
                    self.real_values.push(v);
                }
                Value::Integer(v) => {
                    self.int_refs.push(start.value_reference);
                    self.int_values.push(v);
                }
                Value::Boolean(v) => {
                    self.bool_refs.push(start.value_reference);
                    self.bool_values.push(i32::from(v));
                }
            }
        }
        if !self.real_refs.is_empty() {
            let result = self.instance.set_real(&self.real_refs, &self.real_values);
            result.map_err(|e| self.error("fmi2SetReal", e))?;
        }
        if !self.int_refs.is_empty() {
            let result = self.instance.set_integer(&self.int_refs, &self.int_values);
            result.map_err(|e| self.error("fmi2SetInteger", e))?;
        }
        if !self.bool_refs.is_empty() {
            let result = self.instance.set_boolean(&self.bool_refs, &self.bool_values);
            result.map_err(|e| self.error("fmi2SetBoolean", e))?;
        }
        Ok(())
    }

    fn initialize(&mut self, start_time: f64) -> Result<(), SlaveError> {
        // No stop time is declared: the last communication step ends at the stop time up to
        // rounding, and an FMU that checks stopTime strictly would refuse it.
        self.instance
            .enter_initialization_mode(start_time)
            .map_err(|e| self.error("fmi2SetupExperiment/fmi2EnterInitializationMode", e))?;
        self.instance
            .exit_initialization_mode()
            .map_err(|e| self.error("fmi2ExitInitializationMode", e))?;
        Ok(())
    }

    #[inline]
    fn get_real(&mut self, value_references: &[u32], values: &mut [f64]) -> Result<(), SlaveError> {
        match self.instance.get_real(value_references, values) {
            Ok(()) => Ok(()),
            Err(e) => Err(self.error("fmi2GetReal", e)),
        }
    }

    #[inline]
    fn set_real(&mut self, value_references: &[u32], values: &[f64]) -> Result<(), SlaveError> {
        match self.instance.set_real(value_references, values) {
            Ok(()) => Ok(()),
            Err(e) => Err(self.error("fmi2SetReal", e)),
        }
    }

    #[inline]
    fn do_step(&mut self, time: f64, step: f64) -> Result<(), SlaveError> {
        match self.instance.do_step(time, step) {
            Ok(()) => Ok(()),
            Err(e) => Err(self.error("fmi2DoStep", e)),
        }
    }

    fn terminate(&mut self) -> Result<(), SlaveError> {
        self.instance.terminate().map_err(|e| self.error("fmi2Terminate", e))?;
        Ok(())
    }
}
