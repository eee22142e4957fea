//! The exoskeleton's masses (`exo.*`, #22) through the body FMU: after every earlier variable,
//! the core's run with them through the parameters bit for bit, bad values refused at
//! initialisation with the core's message.

mod common;

use common::{set_scenario, vr, Fmu};
use fmi_export::types::fmi2Status;
use fmu_body::exo::{ExoParams, ExoSegment};
use fmu_body::{scenario, Body, BodyModel};

const PARTS: [&str; 4] = ["pelvis", "thigh", "shank", "foot"];
const FIELDS: [&str; 4] = ["mass", "com_x", "com_y", "inertia"];

fn heavy() -> ExoParams {
    let part = |mass, com_x, com_y, inertia| ExoSegment { mass, com_x, com_y, inertia };
    ExoParams {
        pelvis: part(9.0, -0.15, 0.25, 0.5),
        thigh: part(2.5, 0.06, -0.2, 0.04),
        shank: part(1.8, -0.04, -0.22, 0.03),
        foot: part(0.9, 0.05, -0.03, 0.004),
    }
}

fn values(e: &ExoSegment) -> [f64; 4] {
    [e.mass, e.com_x, e.com_y, e.inertia]
}

/// The sixteen names, parts in [`PARTS`] order, each with [`FIELDS`].
fn names() -> Vec<String> {
    PARTS.iter().flat_map(|p| FIELDS.iter().map(move |f| format!("exo.{p}.{f}"))).collect()
}

#[test]
fn exoskeleton_parameters_follow_every_earlier_variable() {
    let table: Vec<&str> = <body::BodyFmu as fmi_export::FmuModel>::variables().iter().map(|v| v.name.as_str()).collect();
    let names = names();
    let start = table.iter().position(|&n| n == "exo.pelvis.mass").expect("exo.pelvis.mass");
    assert_eq!(table[start..start + 16], names.iter().map(String::as_str).collect::<Vec<_>>()[..]);
    let first = vr("exo.pelvis.mass");
    assert!(first > vr("ground.patch_friction"), "after the ground parameters");
    for (i, name) in names.iter().enumerate() {
        assert_eq!(vr(name), first + i as u32, "{name}");
    }
    assert_eq!((vr("hip_l.torque"), vr("mass.total"), vr("push.y"), vr("ground.patch_friction")), (0, 124, 126, 137), "the earlier references");
    // Start 0: the massless exoskeleton.
    let fmu = Fmu::instantiate();
    fmu.enter_initialization();
    for name in &names {
        assert_eq!(fmu.get(name), 0.0, "{name}");
    }
}

/// The standing posture released (it falls) with the heavy exoskeleton set through the
/// parameters: the FMU's run is the core's, bit for bit, outputs with the masses included.
#[test]
fn heavy_exoskeleton_through_the_parameters_is_the_core() {
    let mut s = scenario::standing();
    s.params.exo = heavy();
    let e = s.params.exo;
    let mut fmu = Fmu::instantiate();
    fmu.enter_initialization();
    set_scenario(&fmu, &s);
    for (name, value) in names().iter().zip([e.pelvis, e.thigh, e.shank, e.foot].iter().flat_map(values)) {
        fmu.set(name, value);
        assert_eq!(fmu.get(name), value, "{name} reads back");
    }
    assert_eq!(fmu.exit_initialization(), fmi2Status::fmi2OK);
    let mut core = Body::new(BodyModel::new(s.params).unwrap(), 0.0, s.q0, s.qd0);
    for i in 0..600 {
        assert_eq!(fmu.step(1e-3), fmi2Status::fmi2OK);
        core.step(1e-3).unwrap();
        if i % 100 == 99 {
            let o = core.outputs();
            for (name, value) in [
                ("hip_l.angle", o.angle[0]),
                ("knee_r.velocity", o.velocity[4]),
                ("pelvis.y", o.pelvis[1]),
                ("com.x", o.com[0]),
                ("com.y", o.com[1]),
                ("com.vy", o.com_velocity[1]),
                ("grf_l.y", o.grf[0][1]),
                ("energy.kinetic", o.kinetic_energy),
                ("energy.potential", o.potential_energy),
            ] {
                assert_eq!(fmu.get(name).to_bits(), value.to_bits(), "{name} at step {i}");
            }
        }
    }
    let total = fmu.get("mass.total");
    assert!((total - (75.0 + 9.0 + 2.0 * (2.5 + 1.8 + 0.9))).abs() < 1e-12, "mass.total {total}");
}

/// A negative mass or inertia is refused by the set (FMI min 0); a centre of mass too far from
/// its segment by initialisation, with the core's message; nothing runs.
#[test]
fn bad_exoskeleton_values_fail_initialisation() {
    use fmi_export::{Accessor, FmuModel, ModelError};
    for name in ["exo.thigh.mass", "exo.foot.inertia"] {
        let fmu = Fmu::instantiate();
        fmu.enter_initialization();
        let refused = fmu.set_real(&[vr(name)], &[-1.0]) != fmi2Status::fmi2OK
            || fmu.exit_initialization() == fmi2Status::fmi2Error;
        assert!(refused, "{name} = -1");
    }
    let (name, value) = ("exo.shank.com_x", 0.6);
    let fmu = Fmu::instantiate();
    fmu.enter_initialization();
    fmu.set(name, value);
    assert_eq!(fmu.exit_initialization(), fmi2Status::fmi2Error);
    let mut model = <body::BodyFmu as FmuModel>::new();
    let variable = body::BodyFmu::variables().iter().find(|v| v.name == name).unwrap();
    let Accessor::Real(access) = &variable.accessor else { panic!("{name} is Real") };
    *access.get_mut(&mut model) = value;
    match model.initialize(0.0) {
        Err(ModelError::InvalidParameter(text)) => {
            assert!(text.starts_with("exo.shank.com_x = 0.6: puts the centre of mass 0.6 m from the shank"), "{text}")
        }
        other => panic!("{other:?}"),
    }
}
