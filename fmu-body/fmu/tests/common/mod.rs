//! A minimal FMI 2.0 importer over the `fmi2…` functions that `export_fmi2!` put in the `body`
//! rlib: what the tests and the benchmark call, exactly as a master would.

#![allow(dead_code)]

use std::ffi::CString;
use std::ptr;

use body::BodyFmu;
use fmi_export::types::{
    fmi2CallbackFunctions, fmi2Component, fmi2False, fmi2Status, fmi2True, fmi2Type,
};
use fmi_export::{Accessor, FmuModel};

/// Value reference of the variable called `name` (its index among variables of its type).
pub fn vr(name: &str) -> u32 {
    let mut counts = [0u32; 3];
    for v in BodyFmu::variables() {
        let kind = match v.accessor {
            Accessor::Real(_) => 0,
            Accessor::Integer(_) => 1,
            Accessor::Boolean(_) => 2,
        };
        if v.name == name {
            return counts[kind];
        }
        counts[kind] += 1;
    }
    panic!("no variable {name}")
}

pub const JOINTS: [&str; 6] = ["hip_l", "knee_l", "ankle_l", "hip_r", "knee_r", "ankle_r"];

/// Value references of the six torque inputs, hip_l … ankle_r.
pub fn torque_vrs() -> Vec<u32> {
    JOINTS.iter().map(|j| vr(&format!("{j}.torque"))).collect()
}

/// Value references of the six joint angles, then the six joint velocities.
pub fn state_vrs() -> Vec<u32> {
    JOINTS
        .iter()
        .map(|j| vr(&format!("{j}.angle")))
        .chain(JOINTS.iter().map(|j| vr(&format!("{j}.velocity"))))
        .collect()
}

/// Sets the start values and switches of scenario `s` (in Initialization Mode).
pub fn set_scenario(fmu: &Fmu, s: &fmu_body::scenario::Scenario) {
    for (j, joint) in JOINTS.iter().enumerate() {
        fmu.set(&format!("{joint}.angle0"), s.q0[3 + j]);
        fmu.set(&format!("{joint}.velocity0"), s.qd0[3 + j]);
    }
    fmu.set("pelvis.x0", s.q0[0]);
    fmu.set("pelvis.y0", s.q0[1]);
    fmu.set("back.angle0", s.q0[2]);
    fmu.set("ground.height", s.params.ground_height);
    fmu.set_bool("trunk_fixed", s.params.trunk_fixed);
    fmu.set_bool("stops.enabled", s.params.stops.enabled);
}

/// An instance of the body FMU.
pub struct Fmu {
    pub c: fmi2Component,
    pub time: f64,
}

impl Fmu {
    /// An instance initialised with the start values of scenario `s`.
    pub fn started(s: &fmu_body::scenario::Scenario) -> Fmu {
        let fmu = Fmu::instantiate();
        fmu.enter_initialization();
        set_scenario(&fmu, s);
        assert_eq!(fmu.exit_initialization(), fmi2Status::fmi2OK);
        fmu
    }

    pub fn instantiate() -> Fmu {
        let name = CString::new("body-test").unwrap();
        let guid = CString::new(fmi_export::guid::<BodyFmu>()).unwrap();
        let functions = fmi2CallbackFunctions {
            logger: None,
            allocateMemory: None,
            freeMemory: None,
            stepFinished: None,
            componentEnvironment: ptr::null_mut(),
        };
        let c = unsafe {
            body::fmi2Instantiate(
                name.as_ptr(),
                fmi2Type::fmi2CoSimulation,
                guid.as_ptr(),
                ptr::null(),
                &functions,
                fmi2False,
                fmi2False,
            )
        };
        assert!(!c.is_null(), "fmi2Instantiate refused");
        Fmu { c, time: 0.0 }
    }

    /// Setup and Initialization Mode, where the start values are set.
    pub fn enter_initialization(&self) {
        unsafe {
            assert_eq!(
                body::fmi2SetupExperiment(self.c, fmi2False, 0.0, 0.0, fmi2False, 0.0),
                fmi2Status::fmi2OK
            );
            assert_eq!(
                body::fmi2EnterInitializationMode(self.c),
                fmi2Status::fmi2OK
            );
        }
    }

    pub fn exit_initialization(&self) -> fmi2Status {
        unsafe { body::fmi2ExitInitializationMode(self.c) }
    }

    pub fn set_real(&self, vrs: &[u32], values: &[f64]) -> fmi2Status {
        unsafe { body::fmi2SetReal(self.c, vrs.as_ptr(), vrs.len(), values.as_ptr()) }
    }

    pub fn set(&self, name: &str, value: f64) {
        assert_eq!(
            self.set_real(&[vr(name)], &[value]),
            fmi2Status::fmi2OK,
            "set {name}"
        );
    }

    pub fn set_bool(&self, name: &str, value: bool) {
        let v = if value { fmi2True } else { fmi2False };
        assert_eq!(
            unsafe { body::fmi2SetBoolean(self.c, [vr(name)].as_ptr(), 1, [v].as_ptr()) },
            fmi2Status::fmi2OK
        );
    }

    pub fn set_integer(&self, name: &str, value: i32) {
        assert_eq!(
            unsafe { body::fmi2SetInteger(self.c, [vr(name)].as_ptr(), 1, [value].as_ptr()) },
            fmi2Status::fmi2OK
        );
    }

    pub fn get_real(&self, vrs: &[u32], values: &mut [f64]) -> fmi2Status {
        unsafe { body::fmi2GetReal(self.c, vrs.as_ptr(), vrs.len(), values.as_mut_ptr()) }
    }

    pub fn get(&self, name: &str) -> f64 {
        let mut v = [0.0];
        assert_eq!(self.get_real(&[vr(name)], &mut v), fmi2Status::fmi2OK);
        v[0]
    }

    pub fn step(&mut self, h: f64) -> fmi2Status {
        let status = unsafe { body::fmi2DoStep(self.c, self.time, h, fmi2True) };
        if status == fmi2Status::fmi2OK {
            self.time += h;
        }
        status
    }
}

impl Drop for Fmu {
    fn drop(&mut self) {
        unsafe { body::fmi2FreeInstance(self.c) };
    }
}
