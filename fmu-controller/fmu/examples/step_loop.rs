//! Profiling aid: the loop of `benches/do_step.rs` run a fixed number of times, so that an
//! instruction counter (`valgrind --tool=callgrind`) gives a cost per step:
//! `step_loop <steps> [solver.method]`; compare two step counts and divide the difference.

use std::ffi::CString;
use std::hint::black_box;
use std::ptr;

use controller::{
    fmi2DoStep, fmi2EnterInitializationMode, fmi2ExitInitializationMode, fmi2FreeInstance,
    fmi2GetReal, fmi2Instantiate, fmi2SetInteger, fmi2SetReal, fmi2SetupExperiment, ControllerFmu,
};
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

fn main() {
    let mut args = std::env::args().skip(1);
    let steps: u64 = args.next().and_then(|a| a.parse().ok()).unwrap_or(100_000);
    let method: i32 = args.next().and_then(|a| a.parse().ok()).unwrap_or(0);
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
    let name = CString::new("loop").unwrap_or_default();
    let guid = CString::new(fmi_export::guid::<ControllerFmu>()).unwrap_or_default();
    let functions = fmi2CallbackFunctions {
        logger: None,
        allocateMemory: None,
        freeMemory: None,
        stepFinished: None,
        componentEnvironment: ptr::null_mut(),
    };
    // As in the benchmark: input samples computed beforehand, cycled through.
    let samples: Vec<[f64; 12]> = (0..1000)
        .map(|n| std::array::from_fn(|i| 0.1 * (n as f64 * 1e-3 + i as f64).sin()))
        .collect();
    let mut out = [0.0f64; 6];
    let mut sum = 0.0;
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
        fmi2SetupExperiment(c, fmi2False, 0.0, 0.0, fmi2False, 0.0);
        fmi2EnterInitializationMode(c);
        let method_vr = 0;
        fmi2SetInteger(c, &method_vr, 1, &method);
        fmi2ExitInitializationMode(c);
        let h = 1e-3;
        for step in 0..steps {
            let t = step as f64 * h;
            let values = &samples[(step % 1000) as usize];
            fmi2SetReal(c, inputs.as_ptr(), inputs.len(), values.as_ptr());
            fmi2GetReal(c, torques.as_ptr(), torques.len(), out.as_mut_ptr());
            fmi2DoStep(c, t, h, fmi2True);
            sum += black_box(out[0]);
        }
        fmi2FreeInstance(c);
    }
    println!("{steps} steps, sum of hip_l torques {sum:.17e}");
}
