//! Cost of one 1 ms co-simulation step of the controller FMU as a master pays it: set the 12
//! joint inputs, get the 6 torques, `fmi2DoStep(t, 1e-3)`; through the exported C functions.

use std::ffi::CString;
use std::hint::black_box;
use std::ptr;

use controller::{
    fmi2DoStep, fmi2EnterInitializationMode, fmi2ExitInitializationMode, fmi2FreeInstance,
    fmi2GetReal, fmi2Instantiate, fmi2SetInteger, fmi2SetReal, fmi2SetupExperiment, ControllerFmu,
};
use criterion::{criterion_group, criterion_main, Criterion};
use fmi_export::types::fmi2Status::fmi2OK;
use fmi_export::types::*;
use fmi_export::{Accessor, FmuModel};
use fmu_controller::JOINT_NAMES;

fn real_vr(name: &str) -> u32 {
    let reals = ControllerFmu::variables()
        .iter()
        .filter(|v| matches!(v.accessor, Accessor::Real(_)));
    reals
        .enumerate()
        .find(|(_, v)| v.name == name)
        .map_or(u32::MAX, |(i, _)| i as u32)
}

fn instance(solver_method: i32) -> fmi2Component {
    let name = CString::new("bench").unwrap_or_default();
    let guid = CString::new(fmi_export::guid::<ControllerFmu>()).unwrap_or_default();
    let functions = fmi2CallbackFunctions {
        logger: None,
        allocateMemory: None,
        freeMemory: None,
        stepFinished: None,
        componentEnvironment: ptr::null_mut(),
    };
    unsafe {
        let c = fmi2Instantiate(
            name.as_ptr(),
            fmi2Type::fmi2CoSimulation,
            guid.as_ptr(),
            ptr::null(),
            &functions,
            fmi2False,
            fmi2False,
        );
        assert!(!c.is_null());
        assert_eq!(
            fmi2SetupExperiment(c, fmi2False, 0.0, 0.0, fmi2False, 0.0),
            fmi2OK
        );
        assert_eq!(fmi2EnterInitializationMode(c), fmi2OK);
        let method_vr = 0; // the only Integer variable
        assert_eq!(fmi2SetInteger(c, &method_vr, 1, &solver_method), fmi2OK);
        assert_eq!(fmi2ExitInitializationMode(c), fmi2OK);
        c
    }
}

/// Distinct input sets the benchmark cycles through (one per 1 ms step).
const INPUT_SAMPLES: usize = 1000;

fn bench_do_step(criterion: &mut Criterion) {
    let inputs: Vec<u32> = JOINT_NAMES
        .iter()
        .flat_map(|j| {
            [
                real_vr(&format!("{j}.angle")),
                real_vr(&format!("{j}.velocity")),
            ]
        })
        .collect();
    let torques: Vec<u32> = JOINT_NAMES
        .iter()
        .map(|j| real_vr(&format!("{j}.torque")))
        .collect();
    for (label, method) in [
        ("exact flow", controller::SOLVER_EXACT),
        ("rk4 0.1 ms", controller::SOLVER_RK4),
    ] {
        let c = instance(method);
        let h = 1e-3;
        let mut step = 0u64;
        // Input samples computed beforehand: 12 `sin` calls per iteration would cost more
        // than the step being measured.
        let samples: Vec<[f64; 12]> = (0..INPUT_SAMPLES)
            .map(|n| std::array::from_fn(|i| 0.1 * (n as f64 * h + i as f64).sin()))
            .collect();
        let mut out = [0.0f64; 6];
        criterion.bench_function(
            &format!("controller set 12 + get 6 + fmi2DoStep 1 ms ({label})"),
            |b| {
                b.iter(|| {
                    let t = step as f64 * h;
                    let values = &samples[(step % INPUT_SAMPLES as u64) as usize];
                    unsafe {
                        fmi2SetReal(c, inputs.as_ptr(), inputs.len(), values.as_ptr());
                        fmi2GetReal(c, torques.as_ptr(), torques.len(), out.as_mut_ptr());
                        fmi2DoStep(c, t, h, fmi2True);
                    }
                    step += 1;
                    black_box(out[0])
                })
            },
        );
        unsafe { fmi2FreeInstance(c) };
    }
}

criterion_group!(benches, bench_do_step);
criterion_main!(benches);
