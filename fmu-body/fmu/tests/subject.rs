//! `subject.height` and `subject.mass` through the FMI 2.0 functions: appended after every
//! earlier variable, the default subject changes nothing, a segment value given explicitly
//! stays whatever the order of the sets, and a subject outside the adult range is refused.

mod common;

use common::{set_scenario, Fmu, JOINTS};
use fmi_export::types::fmi2Status;
use fmi_export::{Accessor, FmuModel, ModelError};
use fmu_body::subject::{Subject, DERIVED_NAMES};
use fmu_body::{scenario, Body, BodyModel};

/// Joint angles of 1500 steps of 1 ms of the swing, after `setup` in Initialization Mode.
fn run(setup: impl Fn(&Fmu)) -> Vec<f64> {
    let mut fmu = Fmu::instantiate();
    fmu.enter_initialization();
    set_scenario(&fmu, &scenario::swing());
    setup(&fmu);
    assert_eq!(fmu.exit_initialization(), fmi2Status::fmi2OK);
    let mut angles = Vec::new();
    for _ in 0..1500 {
        assert_eq!(fmu.step(1e-3), fmi2Status::fmi2OK);
        angles.extend(JOINTS.iter().map(|j| fmu.get(&format!("{j}.angle"))));
    }
    angles
}

#[test]
fn the_subject_parameters_follow_the_ground_and_move_no_reference() {
    let names: Vec<&str> = body::BodyFmu::variables().iter().map(|v| v.name.as_str()).collect();
    let at = |n: &str| names.iter().position(|&v| v == n).unwrap();
    assert_eq!(at("subject.height"), at("ground.patch_friction") + 1);
    assert_eq!(at("subject.mass"), at("subject.height") + 1);
    assert_eq!((common::vr("ground.patch_friction"), common::vr("subject.height"), common::vr("subject.mass")), (137, 138, 139));
    let xml = fmi_export::model_description::<body::BodyFmu>();
    for (name, min, max, start) in [("subject.height", "1.4", "2.1", "1.8"), ("subject.mass", "35.0", "150.0", "75.0")] {
        let declaration = xml.split(&format!("name=\"{name}\"")).nth(1).and_then(|rest| rest.split("</ScalarVariable>").next()).unwrap();
        for attribute in [format!("min=\"{min}\""), format!("max=\"{max}\""), format!("start=\"{start}\"")] {
            assert!(declaration.contains(&attribute), "{name}: {attribute} in {declaration}");
        }
    }
}

/// 1.80 m and 75 kg set explicitly: the unset run, bit for bit, and every derived value reads
/// back as the default.
#[test]
fn the_default_subject_set_explicitly_changes_nothing() {
    let unset = run(|_| {});
    let set = run(|fmu| {
        fmu.set("subject.height", 1.80);
        fmu.set("subject.mass", 75.0);
        let fresh = Fmu::instantiate();
        fresh.enter_initialization();
        for name in DERIVED_NAMES {
            assert_eq!(fmu.get(name).to_bits(), fresh.get(name).to_bits(), "{name}");
        }
    });
    assert!(unset.iter().zip(&set).all(|(a, b)| a.to_bits() == b.to_bits()));
}

/// thigh.length set explicitly (even to its default value) and subject.height, in either
/// order: the thigh keeps its value, the shank and everything else follow the height; the run
/// is the core's with those segments.
#[test]
fn an_explicit_segment_value_overrides_the_subject_in_any_order() {
    let subject = Subject::new(2.0, 90.0).unwrap();
    let derived = subject.derived();
    for thigh in [0.5, 0.441] {
        let check = |fmu: &Fmu| {
            assert_eq!(fmu.get("thigh.length"), thigh);
            assert_eq!(fmu.get("shank.length"), derived.segments.shank.length);
            assert_eq!(fmu.get("thigh.mass"), derived.segments.thigh.mass);
            assert_eq!(fmu.get("passive.knee.m_max"), derived.passive.knee.m_max);
        };
        let thigh_first = run(|fmu| {
            fmu.set("thigh.length", thigh);
            fmu.set("subject.height", 2.0);
            fmu.set("subject.mass", 90.0);
            check(fmu);
        });
        let subject_first = run(|fmu| {
            fmu.set("subject.mass", 90.0);
            fmu.set("subject.height", 2.0);
            fmu.set("thigh.length", thigh);
            check(fmu);
        });
        // One call naming all three, in yet another order.
        let one_call = run(|fmu| {
            let vrs = [common::vr("subject.height"), common::vr("thigh.length"), common::vr("subject.mass")];
            assert_eq!(fmu.set_real(&vrs, &[2.0, thigh, 90.0]), fmi2Status::fmi2OK);
            check(fmu);
        });
        assert_eq!(thigh_first, subject_first, "thigh.length = {thigh}");
        assert_eq!(thigh_first, one_call, "thigh.length = {thigh}");
        let s = scenario::swing();
        let mut params = s.params;
        (params.segments, params.passive) = (derived.segments, derived.passive);
        params.segments.thigh.length = thigh;
        let mut core = Body::new(BodyModel::new(params).unwrap(), 0.0, s.q0, s.qd0);
        for (i, chunk) in thigh_first.chunks(6).enumerate() {
            core.step(1e-3).unwrap();
            assert_eq!(chunk, &core.state.q[3..], "step {i}");
        }
    }
}

/// A height or mass outside the range is refused by the set (the declared min/max), and, where
/// the value got in without the layer's check (the native runner's set), by initialisation,
/// naming the value and the range.
#[test]
fn a_subject_outside_the_range_is_refused() {
    for (name, value) in [("subject.height", 1.2), ("subject.height", 2.5), ("subject.mass", 30.0), ("subject.mass", 151.0), ("subject.mass", f64::NAN)] {
        let fmu = Fmu::instantiate();
        fmu.enter_initialization();
        assert_eq!(fmu.set_real(&[common::vr(name)], &[value]), fmi2Status::fmi2Error, "{name} = {value}");
        assert_eq!(fmu.get(name), if name == "subject.height" { 1.8 } else { 75.0 }, "no value was taken");
    }
    for (name, value, message) in [
        ("subject.height", 2.5, "subject.height = 2.5: must be in [1.4, 2.1] m"),
        ("subject.mass", 30.0, "subject.mass = 30: must be in [35, 150] kg"),
    ] {
        let mut run = fmi_export::native::NativeRun::<body::BodyFmu>::new(&[(name.to_owned(), value)]).expect("the native set takes it");
        match run.initialize() {
            Err(e) => assert!(e.to_string().contains(message), "{e}"),
            Ok(()) => panic!("{name} = {value} initialised"),
        }
        let mut model = <body::BodyFmu as FmuModel>::new();
        let variable = body::BodyFmu::variables().iter().find(|v| v.name == name).unwrap();
        let Accessor::Real(access) = &variable.accessor else { panic!("{name} is Real") };
        *access.get_mut(&mut model) = value;
        match model.initialize(0.0) {
            Err(ModelError::InvalidParameter(text)) => assert!(text.starts_with(message), "{text}"),
            other => panic!("{name}: {other:?}"),
        }
    }
}
