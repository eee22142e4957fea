//! The body FMU through its exported C functions, against the core crate run directly.

mod common;

use common::{set_scenario, state_vrs, torque_vrs, vr, Fmu, JOINTS};
use fmi_export::types::fmi2Status;
use fmu_body::{scenario, Body, BodyModel, Outputs};

/// Every output of the FMU next to the core's value of it.
fn compare(fmu: &Fmu, o: &Outputs, tolerance: f64) {
    let mut pairs: Vec<(String, f64)> = Vec::new();
    for (j, joint) in JOINTS.iter().enumerate() {
        pairs.push((format!("{joint}.angle"), o.angle[j]));
        pairs.push((format!("{joint}.velocity"), o.velocity[j]));
        pairs.push((format!("{joint}.passive_torque"), o.passive_torque[j]));
    }
    for (leg, side) in ["l", "r"].iter().enumerate() {
        pairs.push((format!("grf_{side}.x"), o.grf[leg][0]));
        pairs.push((format!("grf_{side}.y"), o.grf[leg][1]));
        pairs.push((format!("grf_{side}.x_instant"), o.grf_instant[leg][0]));
        pairs.push((format!("grf_{side}.y_instant"), o.grf_instant[leg][1]));
        pairs.push((format!("heel_{side}.x"), o.heel[leg][0]));
        pairs.push((format!("heel_{side}.y"), o.heel[leg][1]));
        pairs.push((format!("toe_{side}.x"), o.toe[leg][0]));
        pairs.push((format!("toe_{side}.y"), o.toe[leg][1]));
        pairs.push((format!("heel_{side}.contact"), o.contact[2 * leg]));
        pairs.push((format!("toe_{side}.contact"), o.contact[2 * leg + 1]));
    }
    for (name, value) in [
        ("pelvis.x", o.pelvis[0]),
        ("pelvis.y", o.pelvis[1]),
        ("pelvis.vx", o.pelvis_velocity[0]),
        ("pelvis.vy", o.pelvis_velocity[1]),
        ("back.angle", o.back_angle),
        ("com.x", o.com[0]),
        ("com.y", o.com[1]),
        ("com.vx", o.com_velocity[0]),
        ("com.vy", o.com_velocity[1]),
        ("mass.total", o.total_mass),
        ("energy.kinetic", o.kinetic_energy),
        ("energy.potential", o.potential_energy),
    ] {
        pairs.push((name.to_string(), value));
    }
    for (name, expected) in pairs {
        let got = fmu.get(&name);
        assert!(
            (got - expected).abs() <= tolerance * expected.abs().max(1.0),
            "{name}: FMU {got}, core {expected}"
        );
    }
}

/// Sets a scenario's start values through the FMU's parameters.
#[test]
fn default_start_values_are_the_swing_and_match_the_core() {
    let s = scenario::swing();
    let mut fmu = Fmu::instantiate();
    fmu.enter_initialization();
    assert_eq!(fmu.exit_initialization(), fmi2Status::fmi2OK);
    let mut core = Body::new(BodyModel::new(s.params).unwrap(), 0.0, s.q0, s.qd0);
    compare(&fmu, &core.outputs(), 1e-12);
    for i in 0..2000 {
        assert_eq!(fmu.step(1e-3), fmi2Status::fmi2OK);
        core.step(1e-3).unwrap();
        if i % 100 == 99 {
            compare(&fmu, &core.outputs(), 1e-12);
        }
    }
    assert!((fmu.get("hip_l.angle") - core.state.q[3]).abs() < 1e-12);
}

#[test]
fn impact_scenario_set_through_parameters_matches_the_core() {
    let s = scenario::impact();
    let mut fmu = Fmu::instantiate();
    fmu.enter_initialization();
    set_scenario(&fmu, &s);
    assert_eq!(fmu.exit_initialization(), fmi2Status::fmi2OK);
    let mut core = Body::new(BodyModel::new(s.params).unwrap(), 0.0, s.q0, s.qd0);
    // Communication steps that are not multiples of the internal step, too.
    for h in [1e-3, 2.5e-3, 0.3e-3, 10e-3].iter().cycle().take(400) {
        assert_eq!(fmu.step(*h), fmi2Status::fmi2OK);
        core.step(*h).unwrap();
    }
    compare(&fmu, &core.outputs(), 1e-12);
    assert!(fmu.get("grf_l.y") > 10.0, "the feet rest on the ground");
}

#[test]
fn standing_with_torque_inputs_matches_the_core() {
    let s = scenario::standing();
    let mut fmu = Fmu::instantiate();
    fmu.enter_initialization();
    set_scenario(&fmu, &s);
    fmu.set_integer("solver.method", 2);
    assert_eq!(fmu.exit_initialization(), fmi2Status::fmi2OK);
    let mut params = s.params;
    params.solver.method = fmu_body::Method::Rk4;
    let mut core = Body::new(BodyModel::new(params).unwrap(), 0.0, s.q0, s.qd0);
    let target: [f64; 6] = std::array::from_fn(|j| s.q0[3 + j]);
    let (torque_vrs, state_vrs) = (torque_vrs(), state_vrs());
    let mut state = [0.0; 12];
    for _ in 0..1000 {
        assert_eq!(fmu.get_real(&state_vrs, &mut state), fmi2Status::fmi2OK);
        let angle: [f64; 6] = std::array::from_fn(|j| state[j]);
        let velocity: [f64; 6] = std::array::from_fn(|j| state[6 + j]);
        let torque = scenario::hold_posture(&angle, &velocity, &target);
        assert_eq!(fmu.set_real(&torque_vrs, &torque), fmi2Status::fmi2OK);
        assert_eq!(fmu.step(1e-3), fmi2Status::fmi2OK);
        core.torque = torque;
        core.step(1e-3).unwrap();
    }
    compare(&fmu, &core.outputs(), 1e-12);
    assert!((fmu.get("grf_l.y") + fmu.get("grf_r.y") - 75.0 * 9.81).abs() < 40.0);
}

#[test]
fn invalid_parameters_fail_initialisation() {
    for (name, value) in [
        ("thigh.mass", 0.0),
        ("contact.restitution", 0.0),
    ] {
        let fmu = Fmu::instantiate();
        fmu.enter_initialization();
        fmu.set(name, value);
        assert_eq!(
            fmu.exit_initialization(),
            fmi2Status::fmi2Error,
            "{name} = {value}"
        );
    }
    // Out of the declared range: refused already by the set.
    let fmu = Fmu::instantiate();
    fmu.enter_initialization();
    assert_eq!(
        fmu.set_real(&[vr("foot.mass")], &[-1.0]),
        fmi2Status::fmi2Error
    );
    // An internal step below 1e-7 s (a 1 ms step would take over 10,000 of them, a typo like
    // 1e-12 for 1e-3 tens of minutes) or of zero is outside the declared range.
    for step in [0.0, 1e-12, 2.0] {
        let fmu = Fmu::instantiate();
        fmu.enter_initialization();
        assert_eq!(fmu.set_real(&[vr("solver.step")], &[step]), fmi2Status::fmi2Error, "solver.step = {step}");
    }
    let xml = fmi_export::model_description::<body::BodyFmu>();
    let declaration = xml.split("name=\"solver.step\"").nth(1).and_then(|rest| rest.split("</ScalarVariable>").next());
    assert!(declaration.is_some_and(|d| d.contains("min=\"1e-7\"") && d.contains("max=\"1.0\"")), "{declaration:?}");
}

#[test]
fn fmu_state_restores_the_run() {
    let mut fmu = Fmu::instantiate();
    fmu.enter_initialization();
    set_scenario(&fmu, &scenario::slide());
    assert_eq!(fmu.exit_initialization(), fmi2Status::fmi2OK);
    for _ in 0..300 {
        fmu.step(1e-3);
    }
    let mut saved = std::ptr::null_mut();
    assert_eq!(
        unsafe { body::fmi2GetFMUstate(fmu.c, &mut saved) },
        fmi2Status::fmi2OK
    );
    let t_saved = fmu.time;
    let run = |fmu: &mut Fmu| {
        for _ in 0..300 {
            assert_eq!(fmu.step(1e-3), fmi2Status::fmi2OK);
        }
        ["hip_l.angle", "toe_l.x", "grf_l.x", "energy.potential"].map(|n| fmu.get(n))
    };
    let first = run(&mut fmu);
    assert_eq!(
        unsafe { body::fmi2SetFMUstate(fmu.c, saved) },
        fmi2Status::fmi2OK
    );
    fmu.time = t_saved;
    let second = run(&mut fmu);
    assert_eq!(first, second);
    assert_eq!(
        unsafe { body::fmi2FreeFMUstate(fmu.c, &mut saved) },
        fmi2Status::fmi2OK
    );
}

/// The ground forces are the last step's mean: an FMU state (in memory and serialized)
/// carries it, so that a restored instance reports, before any step, what it reported when the
/// state was taken (not the instantaneous force), and continues bit for bit.
#[test]
fn fmu_state_carries_the_step_mean_ground_force() {
    let names = ["grf_l.x", "grf_l.y", "grf_r.x", "grf_r.y", "grf_l.y_instant", "com.vy", "hip_l.angle"];
    let read = |fmu: &Fmu| names.map(|n| fmu.get(n).to_bits());
    let mut fmu = Fmu::started(&scenario::standing());
    // Before the first step there is no step to average over: the instantaneous force.
    assert_eq!(fmu.get("grf_l.y").to_bits(), fmu.get("grf_l.y_instant").to_bits());
    assert!(fmu.get("grf_l.y") > 100.0, "standing");
    for _ in 0..50 {
        assert_eq!(fmu.step(1e-3), fmi2Status::fmi2OK);
    }
    let at_save = read(&fmu);
    assert_ne!(at_save[1], at_save[4], "the mean is not the instantaneous force");
    let (saved, bytes) = saved_state(&fmu);
    let t_saved = fmu.time;
    let run = |fmu: &mut Fmu| {
        for _ in 0..30 {
            assert_eq!(fmu.step(1e-3), fmi2Status::fmi2OK);
        }
        read(fmu)
    };
    let first = run(&mut fmu);
    assert_eq!(unsafe { body::fmi2SetFMUstate(fmu.c, saved) }, fmi2Status::fmi2OK);
    fmu.time = t_saved;
    assert_eq!(read(&fmu), at_save, "restored in memory");
    assert_eq!(run(&mut fmu), first);
    // Into another instance, from the bytes.
    let mut other = Fmu::started(&scenario::standing());
    let mut from_bytes = std::ptr::null_mut();
    assert_eq!(
        unsafe { body::fmi2DeSerializeFMUstate(other.c, bytes.as_ptr().cast(), bytes.len(), &mut from_bytes) },
        fmi2Status::fmi2OK
    );
    assert_eq!(unsafe { body::fmi2SetFMUstate(other.c, from_bytes) }, fmi2Status::fmi2OK);
    other.time = t_saved;
    assert_eq!(read(&other), at_save, "restored from the serialized bytes");
    assert_eq!(run(&mut other), first);
    for (fmu, mut state) in [(&fmu, saved), (&other, from_bytes)] {
        assert_eq!(unsafe { body::fmi2FreeFMUstate(fmu.c, &mut state) }, fmi2Status::fmi2OK);
    }
}

#[test]
fn model_description_names_the_interface() {
    let xml = fmi_export::model_description::<body::BodyFmu>();
    for name in [
        "hip_l.torque",
        "ankle_r.angle",
        "knee_l.passive_torque",
        "pelvis.vy",
        "com.y",
        "grf_r.x",
        "grf_r.x_instant",
        "com.vy",
        "mass.total",
        "toe_l.y",
        "energy.potential",
        "trunk_fixed",
        "pelvis.y0",
        "stops.enabled",
        "contact.restitution",
        "passive.knee.theta_max",
        "foot.heel_x",
        "solver.method",
        "solver.step",
        "push.x",
        "push.y",
    ] {
        assert!(xml.contains(&format!("name=\"{name}\"")), "{name} missing");
    }
    assert!(xml.contains("stopTime=\"10"));
    fmi_export::validate_table::<body::BodyFmu>().unwrap();
}

/// `push.x`, `push.y`: inputs at the end of the table, held over the step as the torques
/// are, the same force the core applies.
#[test]
fn push_inputs_match_the_core() {
    let s = scenario::standing();
    let mut fmu = Fmu::started(&s);
    let mut core = Body::new(BodyModel::new(s.params).unwrap(), 0.0, s.q0, s.qd0);
    assert_eq!((fmu.get("push.x"), fmu.get("push.y")), (0.0, 0.0), "start 0");
    // After every earlier variable: no earlier value reference moved.
    let names: Vec<&str> = <body::BodyFmu as fmi_export::FmuModel>::variables().iter().map(|v| v.name.as_str()).collect();
    let after = names.iter().position(|&n| n == "mass.total").unwrap() + 1;
    assert_eq!(names[after..after + 2], ["push.x", "push.y"]);
    assert_eq!((vr("push.x"), vr("push.y")), (vr("mass.total") + 1, vr("mass.total") + 2));
    for i in 0..300 {
        let push = [100.0 * (i as f64 * 0.01).sin(), 50.0];
        fmu.set("push.x", push[0]);
        fmu.set("push.y", push[1]);
        core.push = push;
        assert_eq!(fmu.step(1e-3), fmi2Status::fmi2OK);
        core.step(1e-3).unwrap();
    }
    compare(&fmu, &core.outputs(), 0.0);
}

/// An FMU state taken while a push is applied carries the push: restored (in memory and
/// from the serialized bytes, into another instance) after the push was changed, it has the
/// saved push back and continues bit for bit.
#[test]
fn fmu_state_carries_the_push() {
    let names = ["hip_l.angle", "pelvis.x", "com.vx", "com.vy", "back.angle", "push.x", "push.y"];
    let read = |fmu: &Fmu| names.map(|n| fmu.get(n).to_bits());
    let mut fmu = Fmu::started(&scenario::standing());
    fmu.set("push.x", 100.0);
    fmu.set("push.y", 50.0);
    for _ in 0..100 {
        assert_eq!(fmu.step(1e-3), fmi2Status::fmi2OK);
    }
    let (saved, bytes) = saved_state(&fmu);
    let t_saved = fmu.time;
    let run = |fmu: &mut Fmu| {
        for _ in 0..100 {
            assert_eq!(fmu.step(1e-3), fmi2Status::fmi2OK);
        }
        read(fmu)
    };
    let first = run(&mut fmu);
    // A different push afterwards, which the restore must undo.
    fmu.set("push.x", -30.0);
    fmu.set("push.y", 0.0);
    assert_eq!(fmu.step(1e-3), fmi2Status::fmi2OK);
    assert_eq!(unsafe { body::fmi2SetFMUstate(fmu.c, saved) }, fmi2Status::fmi2OK);
    fmu.time = t_saved;
    assert_eq!((fmu.get("push.x"), fmu.get("push.y")), (100.0, 50.0), "the saved push");
    assert_eq!(run(&mut fmu), first, "restored in memory");
    let mut other = Fmu::started(&scenario::standing());
    let mut from_bytes = std::ptr::null_mut();
    assert_eq!(
        unsafe { body::fmi2DeSerializeFMUstate(other.c, bytes.as_ptr().cast(), bytes.len(), &mut from_bytes) },
        fmi2Status::fmi2OK
    );
    assert_eq!(unsafe { body::fmi2SetFMUstate(other.c, from_bytes) }, fmi2Status::fmi2OK);
    other.time = t_saved;
    assert_eq!(run(&mut other), first, "restored from the serialized bytes");
    for (fmu, mut state) in [(&fmu, saved), (&other, from_bytes)] {
        assert_eq!(unsafe { body::fmi2FreeFMUstate(fmu.c, &mut state) }, fmi2Status::fmi2OK);
    }
}

/// A non-finite push is refused by the set with an error status, as a non-finite torque
/// is, and no value is taken.
#[test]
fn a_non_finite_push_is_refused() {
    for bad in [f64::NAN, f64::INFINITY, f64::NEG_INFINITY] {
        for name in ["push.x", "push.y", "hip_l.torque"] {
            let fmu = Fmu::started(&scenario::standing());
            fmu.set(name, 20.0);
            assert_eq!(fmu.set_real(&[vr(name)], &[bad]), fmi2Status::fmi2Error, "{name} = {bad}");
            assert_eq!(fmu.get(name), 20.0, "{name}: the value before the refused set");
        }
    }
}

/// The ground geometry's parameters and the contact flags: last in the table (after the push,
/// so that no earlier value reference moved), and the core's run through the FMU, bit for bit.
#[test]
fn ground_geometry_and_contact_flags_match_the_core() {
    let names: Vec<&str> = <body::BodyFmu as fmi_export::FmuModel>::variables().iter().map(|v| v.name.as_str()).collect();
    let added = [
        "heel_l.contact",
        "toe_l.contact",
        "heel_r.contact",
        "toe_r.contact",
        "ground.slope",
        "ground.slope_x",
        "ground.step_x",
        "ground.step_height",
        "ground.patch_x0",
        "ground.patch_x1",
        "ground.patch_friction",
    ];
    // Right after push.y (later additions come after them).
    let start = names.iter().position(|&n| n == "push.y").unwrap() + 1;
    assert_eq!(names[start..start + added.len()], added);
    for (i, name) in added.iter().enumerate() {
        assert_eq!(vr(name), vr("push.y") + 1 + i as u32, "{name}");
    }
    assert_eq!((vr("hip_l.torque"), vr("mass.total"), vr("push.y")), (0, 124, 126), "the earlier references");
    // The slide (feet grazing the ground) on a downhill slope with a step down and a patch of
    // ice under the feet, through the parameters.
    let mut s = scenario::slide();
    let g = &mut s.params.ground;
    (g.slope, g.slope_x, g.step_x, g.step_height) = (-0.1, 0.0, 0.45, -0.05);
    (g.patch_x0, g.patch_x1, g.patch_friction) = (0.2, 0.3, 0.1);
    let g = s.params.ground;
    let mut fmu = Fmu::instantiate();
    fmu.enter_initialization();
    set_scenario(&fmu, &s);
    for (name, value) in [
        ("ground.slope", g.slope),
        ("ground.slope_x", g.slope_x),
        ("ground.step_x", g.step_x),
        ("ground.step_height", g.step_height),
        ("ground.patch_x0", g.patch_x0),
        ("ground.patch_x1", g.patch_x1),
        ("ground.patch_friction", g.patch_friction),
    ] {
        fmu.set(name, value);
        assert_eq!(fmu.get(name), value, "{name} reads back");
    }
    assert_eq!(fmu.exit_initialization(), fmi2Status::fmi2OK);
    let mut core = Body::new(BodyModel::new(s.params).unwrap(), 0.0, s.q0, s.qd0);
    let mut touched = [false; 4];
    for i in 0..1500 {
        assert_eq!(fmu.step(1e-3), fmi2Status::fmi2OK);
        core.step(1e-3).unwrap();
        if i % 50 == 49 {
            let o = core.outputs();
            compare(&fmu, &o, 0.0);
            for (t, c) in touched.iter_mut().zip(o.contact) {
                *t |= c == 1.0;
            }
        }
    }
    assert!(touched.iter().all(|&t| t), "every point touched the sloped ground: {touched:?}");
    // Standing: all four flags 1; the swing in the air: all 0.
    let mut standing = Fmu::started(&scenario::standing());
    assert_eq!(standing.step(1e-3), fmi2Status::fmi2OK);
    let swing = Fmu::started(&scenario::swing());
    for (i, point) in ["heel_l", "toe_l", "heel_r", "toe_r"].iter().enumerate() {
        let name = format!("{point}.contact");
        assert_eq!(standing.get(&name), 1.0, "{name} standing");
        assert_eq!(swing.get(&name), 0.0, "{name} in the swing");
        assert_eq!(core.outputs().contact[i], fmu.get(&name));
    }
}

/// Bad ground geometry set through `fmi2SetReal` is refused when initialisation builds the
/// model, with the core's message (the value and the limit it broke), not a crash; a NaN is
/// refused by the set itself, as for every Real parameter.
#[test]
fn invalid_ground_geometry_fails_initialisation_with_its_message() {
    use fmi_export::{Accessor, FmuModel, ModelError};
    let cases: [(&[(&str, f64)], &str); 5] = [
        (&[("ground.slope", 0.4)], "ground.slope = 0.4: must be within ±0.35 rad"),
        (&[("ground.slope", -0.36)], "ground.slope = -0.36: must be within ±0.35 rad"),
        (&[("ground.step_height", 0.45)], "ground.step_height = 0.45: is beyond ±0.441 m (thigh.length), the most a leg of this body can clear"),
        (&[("ground.patch_x0", 0.5), ("ground.patch_x1", 0.2)], "ground.patch_x1 = 0.2: must be finite and >= ground.patch_x0"),
        (&[("ground.patch_friction", -0.5)], "ground.patch_friction = -0.5: must be finite and >= 0"),
    ];
    for (values, message) in cases {
        let fmu = Fmu::instantiate();
        fmu.enter_initialization();
        for &(name, value) in values {
            fmu.set(name, value);
        }
        assert_eq!(fmu.exit_initialization(), fmi2Status::fmi2Error, "{values:?}");
        // The message the layer logs is the model's error: the same table, the same model.
        let mut model = <body::BodyFmu as FmuModel>::new();
        for &(name, value) in values {
            let variable = body::BodyFmu::variables().iter().find(|v| v.name == name).unwrap();
            let Accessor::Real(access) = &variable.accessor else { panic!("{name} is Real") };
            *access.get_mut(&mut model) = value;
        }
        match model.initialize(0.0) {
            Err(ModelError::InvalidParameter(text)) => assert!(text.starts_with(message), "{text}"),
            other => panic!("{values:?}: {other:?}"),
        }
    }
    for name in ["ground.slope", "ground.patch_friction", "ground.step_height"] {
        let fmu = Fmu::instantiate();
        fmu.enter_initialization();
        assert_eq!(fmu.set_real(&[vr(name)], &[f64::NAN]), fmi2Status::fmi2Error, "{name} = NaN");
    }
}

/// The FMU's state now: `fmi2GetFMUstate` and its serialised bytes.
fn saved_state(fmu: &Fmu) -> (*mut std::ffi::c_void, Vec<u8>) {
    let mut saved = std::ptr::null_mut();
    assert_eq!(unsafe { body::fmi2GetFMUstate(fmu.c, &mut saved) }, fmi2Status::fmi2OK);
    let mut size = 0;
    assert_eq!(unsafe { body::fmi2SerializedFMUstateSize(fmu.c, saved, &mut size) }, fmi2Status::fmi2OK);
    let mut bytes = vec![0u8; size];
    assert_eq!(
        unsafe { body::fmi2SerializeFMUstate(fmu.c, saved, bytes.as_mut_ptr().cast(), size) },
        fmi2Status::fmi2OK
    );
    (saved, bytes)
}
