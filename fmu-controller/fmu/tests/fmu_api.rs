//! The controller FMU driven through its exported C functions, as an FMI master would:
//! instantiate with the GUID, set the 72 knots, initialise, then set inputs, get outputs and
//! step. The expected values come from the plain-Rust core, which must agree bit for bit.

mod common;

use common::{integer_vr, per_joint, real_vr, Fmu};
use std::ptr;

use controller::{
    fmi2FreeFMUstate, fmi2GetFMUstate,
    fmi2SetFMUstate, fmi2SetInteger, ControllerFmu,
};
use fmi_export::types::fmi2Status::{fmi2Error, fmi2OK};
use fmi_export::types::*;
use fmu_controller::cpg::Leg;
use fmu_controller::params::{self, ControllerParams, PARAMETER_COUNT};
use fmi_export::{Accessor, Causality, FmuModel};
use fmu_controller::{Controller, ControllerConfig, LoadFeedback, JOINT_NAMES};
use rand::{RngExt, SeedableRng};
use rand_chacha::ChaCha8Rng;

fn random_params(rng: &mut ChaCha8Rng) -> ControllerParams {
    let flat: Vec<f64> = params::bounds()
        .iter()
        .map(|&(lo, hi)| rng.random_range(lo..=hi))
        .collect();
    ControllerParams::from_flat(&flat).unwrap()
}

fn knot_vrs() -> Vec<u32> {
    params::names().iter().map(|name| real_vr(name)).collect()
}

/// Plausible joint states around a walking pattern, different per step and joint.
fn inputs(n: usize) -> ([f64; 6], [f64; 6]) {
    let t = n as f64 * 1e-3;
    (
        std::array::from_fn(|j| 0.3 * (5.0 * t + j as f64).sin() - 0.2),
        std::array::from_fn(|j| 1.5 * (7.0 * t + 2.0 * j as f64).cos()),
    )
}

#[test]
fn stepping_through_the_c_api_matches_the_core_controller() {
    let mut rng = ChaCha8Rng::seed_from_u64(7);
    let params = random_params(&mut rng);
    let fmu = Fmu::new();
    assert_eq!(fmu.set(&knot_vrs(), params.as_flat()), fmi2OK);
    assert_eq!(
        fmu.set(
            &[real_vr("cpg.phase_l0"), real_vr("cpg.phase_r0")],
            &[1.0, 2.0]
        ),
        fmi2OK
    );
    assert_eq!(fmu.exit_initialization(), fmi2OK);

    let mut config = ControllerConfig {
        params,
        ..ControllerConfig::default()
    };
    config.cpg.phase_l0 = 1.0;
    config.cpg.phase_r0 = 2.0;
    let mut core = Controller::new(&config).unwrap();

    let (angle, velocity, torque) = (
        per_joint("angle"),
        per_joint("velocity"),
        per_joint("torque"),
    );
    let (theta_ref, theta_ref_rate) = (per_joint("theta_ref"), per_joint("theta_ref_rate"));
    let (stiffness, damping) = (per_joint("stiffness"), per_joint("damping"));
    let phases = [real_vr("phase_l"), real_vr("phase_r")];
    let h = 1e-3;
    for n in 0..2000 {
        let (angles, velocities) = inputs(n);
        assert_eq!(fmu.set(&angle, &angles), fmi2OK);
        assert_eq!(fmu.set(&velocity, &velocities), fmi2OK);
        let torques = fmu.get(&torque);
        assert_eq!(
            torques,
            core.torques(&angles, &velocities).to_vec(),
            "step {n}"
        );
        // The impedance law, from the FMU's own outputs.
        let (r, rr, k, b) = (
            fmu.get(&theta_ref),
            fmu.get(&theta_ref_rate),
            fmu.get(&stiffness),
            fmu.get(&damping),
        );
        for j in 0..6 {
            let expected = -(k[j] * (angles[j] - r[j]) + b[j] * (velocities[j] - rr[j]));
            assert_eq!(torques[j], expected);
            assert!(k[j] >= 0.0 && b[j] >= 0.0);
        }
        assert_eq!(
            fmu.get(&phases),
            vec![core.phase(Leg::Left), core.phase(Leg::Right)]
        );
        fmu.step(n as f64 * h, h);
        core.step(h);
    }
}

/// The step leaves the outputs to the next read (`OUTPUTS_UPDATED_ON_READ`): a read right
/// after a step, with no set in between, must still give the set-points of the new time and
/// the torques of the inputs held over the step.
#[test]
fn outputs_read_after_a_step_without_a_set_are_those_of_the_new_time() {
    let fmu = Fmu::initialised(controller::SOLVER_EXACT);
    let mut core = Controller::new(&ControllerConfig::default()).unwrap();
    let (angle, velocity, torque) = (per_joint("angle"), per_joint("velocity"), per_joint("torque"));
    let (stiffness, phases) = (per_joint("stiffness"), [real_vr("phase_l"), real_vr("phase_r")]);
    let (angles, velocities) = inputs(3);
    assert_eq!(fmu.set(&angle, &angles), fmi2OK);
    assert_eq!(fmu.set(&velocity, &velocities), fmi2OK);
    let h = 1e-3;
    for n in 0..300 {
        fmu.step(n as f64 * h, h);
        core.step(h);
        // Every other step reads the torques first, the others the set-points first.
        if n % 2 == 0 {
            assert_eq!(fmu.get(&torque), core.torques(&angles, &velocities).to_vec(), "step {n}");
        }
        let expected: Vec<f64> = core.references().iter().map(|r| r.stiffness).collect();
        assert_eq!(fmu.get(&stiffness), expected, "step {n}");
        assert_eq!(fmu.get(&phases), vec![core.phase(Leg::Left), core.phase(Leg::Right)]);
        assert_eq!(fmu.get(&torque), core.torques(&angles, &velocities).to_vec(), "step {n}");
    }
}

#[test]
fn torques_respond_to_inputs_without_a_step() {
    let fmu = Fmu::new();
    assert_eq!(fmu.exit_initialization(), fmi2OK);
    let knee = real_vr("knee_l.angle");
    let knee_torque = real_vr("knee_l.torque");
    let stiffness = fmu.get(&[real_vr("knee_l.stiffness")])[0];
    assert_eq!(fmu.set(&[knee], &[0.0]), fmi2OK);
    let at_zero = fmu.get(&[knee_torque])[0];
    assert_eq!(fmu.set(&[knee], &[-0.5]), fmi2OK);
    let bent = fmu.get(&[knee_torque])[0];
    // Direct feedthrough: τ changes by k·0.5 at once (bending the knee is resisted).
    assert!(
        (bent - at_zero - 0.5 * stiffness).abs() < 1e-12,
        "{at_zero} → {bent}, k = {stiffness}"
    );
    // The standing start: k = knee.stiffness0 = 100 N·m/rad.
    assert_eq!(stiffness, 100.0);
}

#[test]
fn outputs_start_at_the_standing_values_and_move_continuously() {
    let fmu = Fmu::new();
    let theta0 = [
        real_vr("hip.theta_ref0"),
        real_vr("knee.theta_ref0"),
        real_vr("ankle.theta_ref0"),
    ];
    assert_eq!(fmu.set(&theta0, &[0.1, -0.2, 0.05]), fmi2OK);
    assert_eq!(fmu.set(&[real_vr("ankle.damping0")], &[7.0]), fmi2OK);
    assert_eq!(fmu.exit_initialization(), fmi2OK);
    let theta_ref = per_joint("theta_ref");
    assert_eq!(fmu.get(&theta_ref), vec![0.1, -0.2, 0.05, 0.1, -0.2, 0.05]);
    assert_eq!(
        fmu.get(&[real_vr("ankle_l.damping"), real_vr("ankle_r.damping")]),
        vec![7.0, 7.0]
    );
    let mut previous = fmu.get(&theta_ref);
    let h = 1e-3;
    for n in 0..3000 {
        fmu.step(n as f64 * h, h);
        let now = fmu.get(&theta_ref);
        // |θ̇_ref| stays well below 20 rad/s for the default curves: no jumps.
        for j in 0..6 {
            assert!(
                (now[j] - previous[j]).abs() < 20.0 * h,
                "step {n} joint {j}: {} → {}",
                previous[j],
                now[j]
            );
        }
        previous = now;
    }
}

#[test]
fn random_parameter_sets_never_give_negative_gains() {
    let mut rng = ChaCha8Rng::seed_from_u64(2024);
    let gains = [per_joint("stiffness"), per_joint("damping")].concat();
    for _ in 0..6 {
        let fmu = Fmu::new();
        assert_eq!(
            fmu.set(&knot_vrs(), random_params(&mut rng).as_flat()),
            fmi2OK
        );
        let standing = [
            real_vr("hip.stiffness0"),
            real_vr("knee.damping0"),
            real_vr("cpg.convergence"),
        ];
        assert_eq!(
            fmu.set(
                &standing,
                &[
                    rng.random_range(0.0..400.0),
                    rng.random_range(0.0..40.0),
                    rng.random_range(0.5..20.0)
                ]
            ),
            fmi2OK
        );
        assert_eq!(fmu.exit_initialization(), fmi2OK);
        let h = 1e-3;
        for n in 0..3000 {
            fmu.step(n as f64 * h, h);
            assert!(
                fmu.get(&gains).iter().all(|&g| g >= 0.0),
                "negative gain at step {n}"
            );
        }
    }
}

#[test]
fn phases_lock_half_a_cycle_apart() {
    let fmu = Fmu::new();
    assert_eq!(
        fmu.set(
            &[
                real_vr("cpg.phase_l0"),
                real_vr("cpg.phase_r0"),
                real_vr("cpg.coupling")
            ],
            &[0.3, 0.6, 2.0]
        ),
        fmi2OK
    );
    assert_eq!(fmu.exit_initialization(), fmi2OK);
    let h = 1e-3;
    for n in 0..5000 {
        fmu.step(n as f64 * h, h);
    }
    let phases = fmu.get(&[real_vr("phase_l"), real_vr("phase_r")]);
    let difference = (phases[1] - phases[0]).rem_euclid(std::f64::consts::TAU);
    assert!(
        (difference - std::f64::consts::PI).abs() < 1e-6,
        "{phases:?}"
    );
}

#[test]
fn rk4_solver_agrees_with_the_exact_flow() {
    let run = |method: i32| {
        let fmu = Fmu::new();
        let vr = integer_vr("solver.method");
        assert_eq!(unsafe { fmi2SetInteger(fmu.c, &vr, 1, &method) }, fmi2OK);
        assert_eq!(fmu.exit_initialization(), fmi2OK);
        let h = 2e-3;
        for n in 0..1000 {
            fmu.step(n as f64 * h, h);
        }
        fmu.get(&[per_joint("theta_ref"), per_joint("stiffness")].concat())
    };
    let (exact, rk4) = (run(controller::SOLVER_EXACT), run(controller::SOLVER_RK4));
    for (a, b) in exact.iter().zip(&rk4) {
        assert!((a - b).abs() < 1e-6 * (1.0 + a.abs()), "{a} vs {b}");
    }
}

#[test]
fn invalid_parameters_are_refused() {
    // Out of the FMI range: refused by fmi2SetReal.
    let fmu = Fmu::new();
    assert_eq!(
        fmu.set(&[real_vr("knee.stiffness.value[2]")], &[-1.0]),
        fmi2Error
    );
    drop(fmu);
    // Within each range but together unstable for RK4: refused at initialisation.
    let fmu = Fmu::new();
    let vr = integer_vr("solver.method");
    assert_eq!(
        unsafe { fmi2SetInteger(fmu.c, &vr, 1, &controller::SOLVER_RK4) },
        fmi2OK
    );
    assert_eq!(
        fmu.set(
            &[real_vr("solver.step"), real_vr("cpg.convergence")],
            &[0.5, 100.0]
        ),
        fmi2OK
    );
    assert_eq!(fmu.exit_initialization(), fmi2Error);
}

#[test]
fn fmu_state_round_trip_repeats_a_step_exactly() {
    let fmu = Fmu::new();
    assert_eq!(fmu.exit_initialization(), fmi2OK);
    let h = 1e-3;
    for n in 0..100 {
        fmu.step(n as f64 * h, h);
    }
    let mut state: fmi2FMUstate = ptr::null_mut();
    assert_eq!(unsafe { fmi2GetFMUstate(fmu.c, &mut state) }, fmi2OK);
    let outputs = [
        per_joint("theta_ref"),
        per_joint("stiffness"),
        vec![real_vr("phase_l")],
    ]
    .concat();
    fmu.step(0.1, 0.05);
    let first = fmu.get(&outputs);
    assert_eq!(unsafe { fmi2SetFMUstate(fmu.c, state) }, fmi2OK);
    fmu.step(0.1, 0.05);
    assert_eq!(fmu.get(&outputs), first);
    assert_eq!(unsafe { fmi2FreeFMUstate(fmu.c, &mut state) }, fmi2OK);
}

/// The controller's state layout changed (its lanes in one buffer in layout 2, both legs' in
/// one in layout 3, the closed loop's state in layout 4): a state serialized by a build of an
/// older layout is refused, one of this build is read back.
#[test]
fn serialized_states_carry_the_controller_state_layout() {
    let fmu = Fmu::new();
    assert_eq!(fmu.exit_initialization(), fmi2OK);
    fmu.step(0.0, 1e-3);
    let bytes = fmu.serialized_state();
    assert!(bytes.contains("\"state_layout\":4"), "{}", &bytes[..bytes.len().min(200)]);
    assert_eq!(fmu.read_back(&bytes), fmi2OK);
    for older in ["\"state_layout\":1", "\"state_layout\":2", "\"state_layout\":3"] {
        assert_eq!(fmu.read_back(&bytes.replace("\"state_layout\":4", older)), fmi2Error, "{older}");
    }
}

/// Legs started in phase (the unstable equilibrium, `cot(ψ/2)` = +∞, which JSON has no
/// number for) give a state that reads back; a state whose curve lanes were cut short is
/// refused when it is read (an error, as FMI has the instance then in its Error state),
/// rather than accepted and failing at a later step.
#[test]
fn in_phase_states_read_back_and_damaged_ones_are_refused() {
    let fmu = Fmu::new();
    for phase in ["cpg.phase_l0", "cpg.phase_r0"] {
        assert_eq!(fmu.set(&[real_vr(phase)], &[1.0]), fmi2OK);
    }
    assert_eq!(fmu.exit_initialization(), fmi2OK);
    fmu.step(0.0, 1e-3);
    let phases = fmu.get(&[real_vr("phase_l"), real_vr("phase_r")]);
    assert_eq!(phases[0], phases[1], "in phase stays in phase");
    let bytes = fmu.serialized_state();
    assert_eq!(fmu.read_back(&bytes), fmi2OK, "{bytes}");
    let data = bytes.find("\"data\":[").expect("the lanes' buffer") + "\"data\":[".len();
    let first_value = bytes[data..].find(',').expect("more than one lane value") + data + 1;
    let damaged = format!("{}{}", &bytes[..data], &bytes[first_value..]);
    assert_eq!(fmu.read_back(&damaged), fmi2Error);
}

#[test]
fn model_description_lists_the_interface() {
    fmi_export::validate_table::<ControllerFmu>().unwrap();
    let xml = fmi_export::model_description::<ControllerFmu>();
    assert_eq!(params::names().len(), PARAMETER_COUNT);
    for name in params::names() {
        assert!(xml.contains(&format!("name=\"{name}\"")), "{name}");
    }
    for joint in JOINT_NAMES {
        for suffix in [
            "angle",
            "velocity",
            "torque",
            "theta_ref",
            "theta_ref_rate",
            "stiffness",
            "damping",
        ] {
            assert!(
                xml.contains(&format!("name=\"{joint}.{suffix}\"")),
                "{joint}.{suffix}"
            );
        }
    }
    for name in [
        "phase_l",
        "phase_r",
        "cpg.frequency",
        "cpg.coupling",
        "cpg.convergence",
        "cpg.phase_l0",
        "cpg.phase_r0",
        "knee.theta_ref0",
        "ankle.stiffness0",
        "hip.damping0",
        "solver.step",
        "solver.method",
    ] {
        assert!(xml.contains(&format!("name=\"{name}\"")), "{name}");
    }
    assert!(xml.contains("modelIdentifier=\"controller\""));
}

/// The closed loop's variables, in the table after every earlier one (no earlier value
/// reference moved: `phase_r` is still the last of those), with their causalities.
const CLOSED_LOOP: [(&str, Causality); 11] = [
    ("grf_l.y", Causality::Input),
    ("grf_r.y", Causality::Input),
    ("cpg.reset.gain", Causality::Parameter),
    ("cpg.reset.phase", Causality::Parameter),
    ("cpg.adapt.gain", Causality::Parameter),
    ("cpg.adapt.phase", Causality::Parameter),
    ("cpg.adapt.frequency_min", Causality::Parameter),
    ("cpg.adapt.frequency_max", Causality::Parameter),
    ("cpg.load_threshold", Causality::Parameter),
    ("cpg.frequency_now", Causality::Output),
    ("cpg.heel_strikes", Causality::Output),
];

#[test]
fn closed_loop_variables_come_last_with_their_causality() {
    let variables = ControllerFmu::variables();
    let reals = variables.iter().filter(|v| matches!(v.accessor, Accessor::Real(_))).count() as u32;
    assert_eq!(real_vr("phase_r"), reals - CLOSED_LOOP.len() as u32 - 1);
    for (k, (name, causality)) in CLOSED_LOOP.into_iter().enumerate() {
        assert_eq!(real_vr(name), real_vr("phase_r") + 1 + k as u32, "{name}");
        let variable = variables.iter().find(|v| v.name == name).unwrap();
        assert_eq!(variable.causality, causality, "{name}");
        // No output depends on the loads at the same instant.
        assert!(!variable.direct_feedthrough, "{name}");
    }
    let xml = fmi_export::model_description::<ControllerFmu>();
    for (name, causality) in [("grf_l.y", "input"), ("cpg.reset.gain", "parameter"), ("cpg.frequency_now", "output")] {
        let at = xml.find(&format!("name=\"{name}\"")).unwrap_or_else(|| panic!("{name} missing"));
        let element = &xml[at..at + xml[at..].find('>').unwrap()];
        assert!(element.contains(&format!("causality=\"{causality}\"")), "{element}");
    }
}

fn feedback_vrs() -> Vec<u32> {
    ["cpg.reset.gain", "cpg.adapt.gain"].map(real_vr).to_vec()
}

/// Loads of a walker at `f` Hz: each foot loaded with 700 N over 60 % of the cycle, the left
/// landing at the start of each cycle.
fn walker_loads(n: usize, h: f64, f: f64) -> [f64; 2] {
    let stance = |cycle: f64| if cycle.rem_euclid(1.0) < 0.6 { 700.0 } else { 0.0 };
    let cycle = f * n as f64 * h;
    [stance(cycle), stance(cycle + 0.5)]
}

/// Gains at zero (the default): loads set through the C API change no output, bit for bit,
/// against the core controller stepped open loop; the closed loop's outputs read the open
/// loop's frequency and no strikes.
#[test]
fn zero_feedback_gains_leave_the_outputs_unchanged() {
    let fmu = Fmu::initialised(controller::SOLVER_EXACT);
    let mut core = Controller::new(&ControllerConfig::default()).unwrap();
    let outputs = [
        per_joint("torque"),
        per_joint("theta_ref"),
        per_joint("theta_ref_rate"),
        per_joint("stiffness"),
        per_joint("damping"),
    ]
    .concat();
    let grf = [real_vr("grf_l.y"), real_vr("grf_r.y")];
    let mut rng = ChaCha8Rng::seed_from_u64(21);
    let h = 1e-3;
    for n in 0..3000 {
        let (angles, velocities) = inputs(n);
        let loads = [rng.random_range(-50.0..1500.0), rng.random_range(-50.0..1500.0)];
        assert_eq!(fmu.set(&per_joint("angle"), &angles), fmi2OK);
        assert_eq!(fmu.set(&per_joint("velocity"), &velocities), fmi2OK);
        assert_eq!(fmu.set(&grf, &loads), fmi2OK);
        let set_points = core.set_points();
        let expected = [core.torques(&angles, &velocities), set_points.theta_ref, set_points.theta_ref_rate, set_points.stiffness, set_points.damping]
            .concat();
        let bits = |v: &[f64]| v.iter().map(|x| x.to_bits()).collect::<Vec<_>>();
        assert_eq!(bits(&fmu.get(&outputs)), bits(&expected), "step {n}");
        assert_eq!(fmu.get(&[real_vr("phase_l"), real_vr("phase_r")]), vec![core.phase(Leg::Left), core.phase(Leg::Right)]);
        assert_eq!(fmu.get(&[real_vr("cpg.frequency_now"), real_vr("cpg.heel_strikes")]), vec![1.0, 0.0]);
        fmu.step(n as f64 * h, h);
        core.step(h);
    }
}

/// With gains set, the FMU is the core's closed loop bit for bit (loads held over each step),
/// counts the walker's strikes, adapts its frequency, and its state round trip repeats a step.
#[test]
fn closed_loop_fmu_matches_the_core_controller() {
    let fmu = Fmu::new();
    assert_eq!(fmu.set(&feedback_vrs(), &[0.6, 2.0]), fmi2OK);
    assert_eq!(fmu.exit_initialization(), fmi2OK);
    let config = ControllerConfig {
        feedback: LoadFeedback { reset_gain: 0.6, adapt_gain: 2.0, ..LoadFeedback::default() },
        ..ControllerConfig::default()
    };
    let mut core = Controller::new(&config).unwrap();
    assert!(core.has_feedback());
    let grf = [real_vr("grf_l.y"), real_vr("grf_r.y")];
    let watched = [per_joint("theta_ref"), per_joint("stiffness"), vec![real_vr("phase_l"), real_vr("phase_r")]].concat();
    let h = 1e-3;
    for n in 0..4000 {
        let loads = walker_loads(n, h, 0.9);
        assert_eq!(fmu.set(&grf, &loads), fmi2OK);
        let references = core.references();
        let mut expected: Vec<f64> = references.iter().map(|r| r.theta_ref).collect();
        expected.extend(references.iter().map(|r| r.stiffness));
        expected.extend([core.phase(Leg::Left), core.phase(Leg::Right)]);
        assert_eq!(fmu.get(&watched), expected, "step {n}");
        assert_eq!(
            fmu.get(&[real_vr("cpg.frequency_now"), real_vr("cpg.heel_strikes")]),
            vec![core.frequency_now(), core.heel_strikes() as f64],
            "step {n}"
        );
        fmu.step(n as f64 * h, h);
        core.step_with_loads(h, loads).unwrap();
    }
    assert!(core.heel_strikes() >= 6 && core.frequency_now() < 1.0, "{} strikes, {} Hz", core.heel_strikes(), core.frequency_now());
    let mut state: fmi2FMUstate = ptr::null_mut();
    assert_eq!(unsafe { fmi2GetFMUstate(fmu.c, &mut state) }, fmi2OK);
    let step = |n: usize| {
        assert_eq!(fmu.set(&grf, &walker_loads(n, h, 0.9)), fmi2OK);
        fmu.step(n as f64 * h, 0.05);
        fmu.get(&[watched.clone(), vec![real_vr("cpg.frequency_now")]].concat())
    };
    let first = step(4000);
    assert_eq!(unsafe { fmi2SetFMUstate(fmu.c, state) }, fmi2OK);
    assert_eq!(step(4000), first);
    assert_eq!(unsafe { fmi2FreeFMUstate(fmu.c, &mut state) }, fmi2OK);
}

/// Feedback settings out of their FMI range are refused by `fmi2SetReal`, inconsistent ones at
/// initialisation.
#[test]
fn invalid_feedback_settings_are_refused() {
    let fmu = Fmu::new();
    for (name, value) in [("cpg.reset.gain", 1.5), ("cpg.reset.gain", -0.1), ("cpg.adapt.gain", -1.0), ("cpg.load_threshold", -1.0)] {
        assert_eq!(fmu.set(&[real_vr(name)], &[value]), fmi2Error, "{name} = {value}");
    }
    assert_eq!(fmu.set(&[real_vr("cpg.adapt.gain")], &[f64::NAN]), fmi2Error);
    drop(fmu);
    for settings in [
        vec![("cpg.load_threshold", 0.0)],
        vec![("cpg.adapt.frequency_min", 1.2), ("cpg.adapt.frequency_max", 1.1)],
        vec![("cpg.reset.gain", 1.0), ("cpg.frequency", 1.5)],
    ] {
        let fmu = Fmu::new();
        for (name, value) in &settings {
            assert_eq!(fmu.set(&[real_vr(name)], &[*value]), fmi2OK, "{name}");
        }
        assert_eq!(fmu.exit_initialization(), fmi2Error, "{settings:?}");
    }
}
