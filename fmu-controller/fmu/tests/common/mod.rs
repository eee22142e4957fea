//! A minimal FMI 2.0 importer over the `fmi2…` functions that `export_fmi2!` put in the
//! `controller` rlib: what the tests, the benchmark and the profiling loop call, as a master
//! would.

#![allow(dead_code)]

use std::ffi::CString;
use std::ptr;

use controller::{
    fmi2DeSerializeFMUstate, fmi2DoStep, fmi2EnterInitializationMode, fmi2ExitInitializationMode,
    fmi2FreeFMUstate, fmi2FreeInstance, fmi2GetFMUstate, fmi2GetReal, fmi2Instantiate,
    fmi2SerializeFMUstate, fmi2SerializedFMUstateSize, fmi2SetInteger, fmi2SetReal,
    fmi2SetupExperiment, ControllerFmu,
};
use fmi_export::types::fmi2Status::fmi2OK;
use fmi_export::types::*;
use fmi_export::{Accessor, FmuModel};
use fmu_controller::JOINT_NAMES;

/// Value reference of a Real variable: its index among the Real variables of the table.
pub fn real_vr(name: &str) -> u32 {
    let reals = ControllerFmu::variables()
        .iter()
        .filter(|v| matches!(v.accessor, Accessor::Real(_)));
    let index = reals
        .enumerate()
        .find(|(_, v)| v.name == name)
        .map(|(i, _)| i);
    u32::try_from(index.unwrap_or_else(|| panic!("no Real variable {name}"))).unwrap()
}

pub fn integer_vr(name: &str) -> u32 {
    let integers = ControllerFmu::variables()
        .iter()
        .filter(|v| matches!(v.accessor, Accessor::Integer(_)));
    let index = integers
        .enumerate()
        .find(|(_, v)| v.name == name)
        .map(|(i, _)| i);
    u32::try_from(index.unwrap_or_else(|| panic!("no Integer variable {name}"))).unwrap()
}

pub fn per_joint(suffix: &str) -> Vec<u32> {
    JOINT_NAMES
        .iter()
        .map(|joint| real_vr(&format!("{joint}.{suffix}")))
        .collect()
}

/// The master's exchange with the controller, in the order `orchestrator`'s master uses: the 12
/// inputs (the six angles, then the six velocities) and the 6 torque outputs.
pub fn exchange_vrs() -> (Vec<u32>, Vec<u32>) {
    let inputs = per_joint("angle").into_iter().chain(per_joint("velocity")).collect();
    (inputs, per_joint("torque"))
}

/// Distinct input sets the benchmark and the profiling loop cycle through (one per step).
pub const INPUT_SAMPLES: usize = 1000;

/// Joint inputs computed beforehand (12 `sin` calls per step would cost more than the step
/// being measured), for steps of `h` seconds.
pub fn input_samples(h: f64) -> Vec<[f64; 12]> {
    (0..INPUT_SAMPLES)
        .map(|n| std::array::from_fn(|i| 0.1 * (n as f64 * h + i as f64).sin()))
        .collect()
}

/// One instance, freed on drop.
pub struct Fmu {
    pub c: fmi2Component,
}

impl Fmu {
    /// An instance in Initialization Mode.
    pub fn new() -> Fmu {
        let name = CString::new("controller-test").unwrap();
        let guid = CString::new(fmi_export::guid::<ControllerFmu>()).unwrap();
        let functions = fmi2CallbackFunctions {
            logger: None,
            allocateMemory: None,
            freeMemory: None,
            stepFinished: None,
            componentEnvironment: ptr::null_mut(),
        };
        let c = unsafe {
            fmi2Instantiate(
                name.as_ptr(),
                fmi2Type::fmi2CoSimulation,
                guid.as_ptr(),
                ptr::null(),
                &functions,
                fmi2False,
                fmi2False,
            )
        };
        assert!(!c.is_null(), "fmi2Instantiate refused the controller");
        let fmu = Fmu { c };
        unsafe {
            assert_eq!(
                fmi2SetupExperiment(fmu.c, fmi2False, 0.0, 0.0, fmi2False, 0.0),
                fmi2OK
            );
            assert_eq!(fmi2EnterInitializationMode(fmu.c), fmi2OK);
        }
        fmu
    }

    pub fn set(&self, vrs: &[u32], values: &[f64]) -> fmi2Status {
        assert_eq!(vrs.len(), values.len());
        unsafe { fmi2SetReal(self.c, vrs.as_ptr(), vrs.len(), values.as_ptr()) }
    }

    pub fn get(&self, vrs: &[u32]) -> Vec<f64> {
        let mut values = vec![f64::NAN; vrs.len()];
        assert_eq!(
            unsafe { fmi2GetReal(self.c, vrs.as_ptr(), vrs.len(), values.as_mut_ptr()) },
            fmi2OK
        );
        values
    }

    /// An instance initialised with `solver.method` = `solver_method` and the defaults.
    pub fn initialised(solver_method: i32) -> Fmu {
        let fmu = Fmu::new();
        assert_eq!(fmu.set_integer("solver.method", solver_method), fmi2OK);
        assert_eq!(fmu.exit_initialization(), fmi2OK);
        fmu
    }

    pub fn set_integer(&self, name: &str, value: i32) -> fmi2Status {
        unsafe { fmi2SetInteger(self.c, &integer_vr(name), 1, &value) }
    }

    pub fn exit_initialization(&self) -> fmi2Status {
        unsafe { fmi2ExitInitializationMode(self.c) }
    }

    pub fn step(&self, t: f64, h: f64) {
        assert_eq!(unsafe { fmi2DoStep(self.c, t, h, fmi2True) }, fmi2OK);
    }

    /// The present FMU state, serialized: JSON after an ASCII prefix.
    pub fn serialized_state(&self) -> String {
        let mut state: fmi2FMUstate = ptr::null_mut();
        let mut size = 0usize;
        unsafe {
            assert_eq!(fmi2GetFMUstate(self.c, &mut state), fmi2OK);
            assert_eq!(fmi2SerializedFMUstateSize(self.c, state, &mut size), fmi2OK);
            let mut bytes = vec![0u8; size];
            assert_eq!(fmi2SerializeFMUstate(self.c, state, bytes.as_mut_ptr() as *mut fmi2Byte, size), fmi2OK);
            assert_eq!(fmi2FreeFMUstate(self.c, &mut state), fmi2OK);
            String::from_utf8(bytes).expect("a serialized state is JSON after an ASCII prefix")
        }
    }

    /// `fmi2DeSerializeFMUstate` of `bytes`; the state it made, if any, is freed again.
    pub fn read_back(&self, bytes: &str) -> fmi2Status {
        let mut restored: fmi2FMUstate = ptr::null_mut();
        let status =
            unsafe { fmi2DeSerializeFMUstate(self.c, bytes.as_ptr() as *const fmi2Byte, bytes.len(), &mut restored) };
        if !restored.is_null() {
            assert_eq!(unsafe { fmi2FreeFMUstate(self.c, &mut restored) }, fmi2OK);
        }
        status
    }
}

impl Drop for Fmu {
    fn drop(&mut self) {
        unsafe { fmi2FreeInstance(self.c) };
    }
}

