//! The ground's geometry (issue #21): a slope, a step with a vertical riser and a patch of
//! other friction; the flat ground they default to is the flat ground of before, bit for bit;
//! and the contact flags.

use fmu_body::contact::Ground;
use fmu_body::params::{GroundParams, MAX_SLOPE};
use fmu_body::{dof, scenario, Body, BodyModel, BodyParams, Method, NQ};

fn body(params: BodyParams, q0: [f64; NQ]) -> Body {
    Body::new(BodyModel::new(params).expect("valid parameters"), 0.0, q0, [0.0; NQ])
}

/// Steps `body` for `steps` ms, holding the posture `q0` by the PD law when `hold`, calling
/// `each` after every step.
fn run(body: &mut Body, q0: &[f64; NQ], hold: bool, steps: usize, mut each: impl FnMut(usize, &mut Body)) {
    let target: [f64; 6] = std::array::from_fn(|j| q0[3 + j]);
    for i in 0..steps {
        if hold {
            let angle: [f64; 6] = std::array::from_fn(|j| body.state.q[3 + j]);
            let velocity: [f64; 6] = std::array::from_fn(|j| body.state.qd[3 + j]);
            body.torque = scenario::hold_posture(&angle, &velocity, &target);
        }
        body.step(1e-3).expect("a regular step");
        each(i, body);
    }
}

/// Heel and toe positions (m) of both feet: heel_l, toe_l, heel_r, toe_r.
fn points(body: &mut Body) -> [[f64; 2]; 4] {
    let o = body.outputs();
    [o.heel[0], o.toe[0], o.heel[1], o.toe[1]]
}

/// The static penetration of one point carrying the whole body weight (m): `(m·g/k)^(1/3)`,
/// more than any point sinks while standing.
fn deepest_static(p: &BodyParams) -> f64 {
    let s = &p.segments;
    let weight = p.gravity * (s.trunk.mass + 2.0 * (s.thigh.mass + s.shank.mass + s.foot.mass));
    (weight / p.contact.stiffness).cbrt()
}

/// The runs of the fingerprint tests: `s` for 2 s (the standing posture held for 1 s, then
/// released), every state's bits collected.
fn trajectory(params: BodyParams, s: &scenario::Scenario) -> Vec<u64> {
    let mut b = body(params, s.q0);
    let mut bits = Vec::new();
    run(&mut b, &s.q0, !s.params.trunk_fixed, 2000, |i, b| {
        if i == 1000 {
            b.torque = [0.0; 6];
        }
        bits.extend(b.state.q.iter().chain(&b.state.qd).chain(&b.state.anchors).map(|v| v.to_bits()));
    });
    bits
}

/// Slope 0, step 0 and an empty patch, however their positions and the patch's μ are set,
/// are the flat ground: its own code, the same trajectories bit for bit.
#[test]
fn flat_geometry_set_explicitly_is_the_default_bit_for_bit() {
    let flat = GroundParams {
        slope: 0.0,
        slope_x: 0.3,
        step_x: -0.2,
        step_height: 0.0,
        patch_x0: 0.1,
        patch_x1: 0.1,
        patch_friction: 0.05,
    };
    for (s, method) in [
        (scenario::standing(), Method::Heun),
        (scenario::standing(), Method::Rk4),
        (scenario::impact(), Method::Heun),
        (scenario::slide(), Method::SemiImplicitEuler),
    ] {
        let mut params = s.params;
        params.solver.method = method;
        let default = trajectory(params, &s);
        params.ground = flat;
        assert!(BodyModel::new(params).unwrap().ground.flat);
        assert_eq!(trajectory(params, &s), default, "{method:?}");
        // −0.0 is 0 too.
        params.ground.slope = -0.0;
        params.ground.step_height = -0.0;
        assert_eq!(trajectory(params, &s), default, "{method:?}, -0.0");
    }
}

/// The general contact code on a flat profile (a patch far away from the feet) is the flat
/// ground's physics: the same trajectory to rounding.
#[test]
fn the_shaped_ground_code_on_a_flat_profile_is_the_flat_ground() {
    for s in [scenario::standing(), scenario::impact(), scenario::slide()] {
        let flat = trajectory(s.params, &s);
        let mut params = s.params;
        params.ground.patch_x0 = 50.0;
        params.ground.patch_x1 = 51.0;
        assert!(!BodyModel::new(params).unwrap().ground.flat);
        let shaped = trajectory(params, &s);
        let worst = flat
            .iter()
            .zip(&shaped)
            .map(|(a, b)| (f64::from_bits(*a) - f64::from_bits(*b)).abs())
            .fold(0.0, f64::max);
        // Measured: 0, bit for bit (the shaped code's extra terms are exact zeros and ones).
        assert!(worst < 1e-12, "the shaped code departs from the flat one by {worst}");
    }
}

/// The geometry itself: depth along the normal on a slope, the shallower way out at the step's
/// edge, the riser's normal, the patch's half-open interval.
#[test]
fn ground_geometry_at_known_points() {
    let mut p = BodyParams { ground_height: 0.1, ..BodyParams::default() };
    (p.ground.slope, p.ground.slope_x) = (0.3, 1.0);
    let g = Ground::new(&p);
    assert!(!g.flat);
    // On the flat part, and 1 cm below the slope's surface at x = 2.
    let at = g.locate([0.0, 0.09]);
    assert!((at.depth - 0.01).abs() < 1e-15 && at.normal == [0.0, 1.0], "{at:?}");
    assert!((g.height_at(2.0) - (0.1 + 0.3f64.tan())).abs() < 1e-15);
    let at = g.locate([2.0, g.height_at(2.0) - 0.01]);
    assert!((at.depth - 0.01 * 0.3f64.cos()).abs() < 1e-12, "{at:?}");
    assert!((at.normal[0] + 0.3f64.sin()).abs() < 1e-15 && (at.normal[1] - 0.3f64.cos()).abs() < 1e-15);
    assert_eq!(at.tangent, [at.normal[1], -at.normal[0]]);
    // The surface coordinate is the distance along the profile: x on the flat part, then
    // 1 m + the length up the slope.
    assert_eq!(g.locate([0.5, 0.05]).coordinate, 0.5);
    let along = g.locate([2.0, g.height_at(2.0)]).coordinate;
    assert!((along - (1.0 + 1.0 / 0.3f64.cos())).abs() < 1e-12, "{along}");
    // Above the ground: negative depth.
    assert!(g.locate([0.0, 0.2]).depth < 0.0);

    // A step up of 0.1 m at x = 0.5.
    let mut p = BodyParams::default();
    p.ground.step_x = 0.5;
    p.ground.step_height = 0.1;
    let g = Ground::new(&p);
    assert_eq!((g.height_at(0.4), g.height_at(0.6)), (0.0, 0.1));
    // 2 mm past the riser, 5 cm below the top: out through the riser, backward.
    let at = g.locate([0.502, 0.05]);
    assert!((at.depth - 0.002).abs() < 1e-12 && at.normal == [-1.0, 0.0], "{at:?}");
    // 3 cm past the riser, 1 mm below the top: out through the top.
    let at = g.locate([0.53, 0.099]);
    assert!((at.depth - 0.001).abs() < 1e-12 && at.normal == [0.0, 1.0], "{at:?}");
    // Left of the riser on the lower level.
    let at = g.locate([0.45, -0.003]);
    assert!((at.depth - 0.003).abs() < 1e-12 && at.normal == [0.0, 1.0], "{at:?}");
    assert!(g.locate([0.45, 0.05]).depth < 0.0, "in front of the riser, in the air");
    // A step down: the riser faces forward.
    p.ground.step_height = -0.1;
    let g = Ground::new(&p);
    let at = g.locate([0.498, -0.05]);
    assert!((at.depth - 0.002).abs() < 1e-12 && at.normal == [1.0, 0.0], "{at:?}");

    // The patch: [x0, x1).
    let mut p = BodyParams::default();
    (p.ground.patch_x0, p.ground.patch_x1, p.ground.patch_friction) = (0.2, 0.4, 0.1);
    let g = Ground::new(&p);
    let mu = |x: f64| g.friction_at(x);
    assert_eq!([mu(0.199999), mu(0.2), mu(0.3), mu(0.399999), mu(0.4)], [2.0, 0.1, 0.1, 0.1, 2.0]);
    assert_eq!(g.locate([0.3, -0.001]).friction, 0.1);
}

/// The standing body on a uniform slope `slope` (from x = −2 m on, the surface at 0 under
/// the pelvis), legs straight and side by side, feet flat on the surface, friction `mu`.
fn on_slope(slope: f64, mu: f64) -> (BodyParams, [f64; NQ]) {
    let mut params = scenario::standing().params;
    params.contact.friction = mu;
    params.ground.slope = slope;
    params.ground.slope_x = -2.0;
    params.ground_height = -2.0 * slope.tan();
    let s = &params.segments;
    let f = &s.foot;
    let mut q0 = [0.0; NQ];
    q0[dof::ANKLE_L] = slope;
    q0[dof::ANKLE_R] = slope;
    // The heel, turned with the foot, at the depth where four points carry the weight's
    // normal part, measured along the normal.
    let (sin, cos) = slope.sin_cos();
    let heel = [cos * f.heel_x - sin * f.heel_y, sin * f.heel_x + cos * f.heel_y];
    let weight = params.gravity * (s.trunk.mass + 2.0 * (s.thigh.mass + s.shank.mass + s.foot.mass));
    let depth = (weight * cos / 4.0 / params.contact.stiffness).cbrt();
    let ankle_y = heel[0] * slope.tan() - heel[1] - depth / cos;
    q0[dof::PELVIS_Y] = ankle_y + s.thigh.length + s.shank.length;
    (params, q0)
}

/// Largest distance (m) any contact point moved between `from` and `to`.
fn moved(from: &[[f64; 2]; 4], to: &[[f64; 2]; 4]) -> f64 {
    from.iter().zip(to).map(|(a, b)| (a[0] - b[0]).hypot(a[1] - b[1])).fold(0.0, f64::max)
}

/// On a slope with tan(slope) < μ the loaded feet stick (the bristles take the downhill pull
/// of gravity, the anchors stay put); with tan(slope) > μ they slide down it.
#[test]
fn feet_stand_on_a_gentle_slope_and_slide_down_a_steep_one() {
    let slope = 0.3; // tan = 0.309
    for (mu, sticks) in [(0.5, true), (0.2, false)] {
        let (params, q0) = on_slope(slope, mu);
        let mut b = body(params, q0);
        let (mut start, mut anchors) = (None, [0.0; 4]);
        let (mut drift, mut slip, mut downhill) = (0.0_f64, 0.0_f64, 0.0_f64);
        let mut flags = [0.0; 4];
        // From 1 s on, once the body has settled onto its feet.
        run(&mut b, &q0, true, 3000, |i, b| {
            let now = points(b);
            // Along the surface: each point's surface coordinate.
            let along = now.map(|p| b.model().ground.locate(p).coordinate);
            if i == 999 {
                (start, anchors) = (Some((now, along)), b.state.anchors);
            }
            if let Some((p0, along0)) = start {
                for (s, s0) in along.iter().zip(&along0) {
                    drift = drift.max((s - s0).abs());
                }
                downhill = downhill.max(p0[0][0] - now[0][0]);
                for (a, a0) in b.state.anchors.iter().zip(&anchors) {
                    slip = slip.max((a - a0).abs());
                }
            }
            flags = b.outputs().contact;
        });
        eprintln!("slope {slope}, μ {mu}: points moved {drift:.3e} m along the surface, anchors {slip:.3e} m, downhill {downhill:.3} m, flags {flags:?}");
        if sticks {
            // The points move along the surface only as far as the bristles stretch while the
            // body sways on its feet (measured 1.4e-4 m), the anchors not at all.
            assert!(drift < 3e-4, "μ {mu}: the feet moved {drift} m along the slope in 2 s");
            assert_eq!(slip, 0.0, "μ {mu}: the anchors slid {slip} m");
            assert_eq!(flags, [1.0; 4], "standing on all four points");
        } else {
            // g·(sin − μ·cos) = 1.0 m/s² down the slope: ≈ 2 m in 2 s.
            assert!(downhill > 0.5, "μ {mu}: the feet slid only {downhill} m downhill in 2 s");
        }
    }
}

/// A body standing across a step, the left foot on it and the right one below: each foot's
/// points settle at their level, within the contact's static penetration.
#[test]
fn a_foot_on_the_step_stands_at_its_height() {
    let (height, edge) = (0.1, 0.1);
    let mut params = scenario::standing().params;
    params.ground.step_x = edge;
    params.ground.step_height = height;
    let s = &params.segments;
    let (thigh, shank) = (s.thigh.length, s.shank.length);
    // The right leg straight and a little behind, the left one's ankle 0.2 m ahead and `height`
    // higher (hip and knee flexed, by the law of cosines), both feet flat.
    let (rear, ahead, depth) = (-0.1_f64, 0.2_f64, 0.01);
    let reach = (thigh + shank) * rear.cos();
    let below = -(reach - height);
    let r = ahead.hypot(below);
    let bend = ((r * r - thigh * thigh - shank * shank) / (2.0 * thigh * shank)).acos();
    let hip = ahead.atan2(-below) + (shank * bend.sin()).atan2(thigh + shank * bend.cos());
    let mut q0 = [0.0; NQ];
    (q0[dof::HIP_L], q0[dof::KNEE_L], q0[dof::ANKLE_L]) = (hip, -bend, bend - hip);
    (q0[dof::HIP_R], q0[dof::ANKLE_R]) = (rear, -rear);
    q0[dof::PELVIS_Y] = params.ground_height - depth - s.foot.heel_y + reach;
    let deepest = deepest_static(&params);
    let mut b = body(params, q0);
    let start = points(&mut b);
    assert!(start[3][0] < edge && start[0][0] > edge, "right toe {:?}, left heel {:?}", start[3], start[0]);
    run(&mut b, &q0, true, 2000, |_, _| {});
    let p = points(&mut b);
    let flags = b.outputs().contact;
    eprintln!("across the step: {p:?}, flags {flags:?}");
    for (i, point) in p.iter().enumerate() {
        let (level, side) = if i < 2 { (height, "left, on the step") } else { (0.0, "right, below") };
        assert!(
            point[1] < level && point[1] > level - deepest,
            "point {i} ({side}) at {point:?}, the level {level} m"
        );
        assert_eq!(point[0] > edge, i < 2, "point {i} at {point:?} on its side of the edge");
    }
    assert!(moved(&start, &p) < 0.01, "the feet stayed where they were put: {start:?} -> {p:?}");
    assert_eq!(flags, [1.0; 4]);
}

/// The riser is a vertical face: a toe swinging into it is pushed straight back (frictionless
/// here, so the force is the normal force alone: along −x, no vertical part).
#[test]
fn a_riser_pushes_a_toe_back() {
    let mut s = scenario::swing();
    // Both legs swing forward from behind, the feet low enough to hit the riser's face.
    s.q0[dof::HIP_R] = s.q0[dof::HIP_L];
    s.params.ground_height = 0.3;
    s.params.ground.step_x = 0.25;
    s.params.ground.step_height = 0.4;
    s.params.contact.friction = 0.0;
    let mut b = body(s.params, s.q0);
    let (mut strongest, mut furthest, mut hits) = (0.0_f64, f64::NEG_INFINITY, 0);
    let mut reversed = false;
    run(&mut b, &s.q0, false, 1500, |_, b| {
        let eval = b.evaluate();
        for (i, c) in eval.contacts.iter().enumerate() {
            let p = eval.kinematics.contact_position(i / 2, i % 2);
            furthest = furthest.max(p.x);
            if c.normal_force > 0.0 {
                hits += 1;
                assert!(p.y > 0.3 && p.y < 0.7, "point {i} touches at {p:?}, on the riser's face");
                assert!(c.tangential < 0.0 && c.normal == 0.0, "point {i}: force {c:?} is not along -x");
                assert_eq!(c.tangential, -c.normal_force);
                strongest = strongest.max(c.normal_force);
            }
        }
        if hits > 0 && b.state.qd[dof::HIP_L] < 0.0 {
            reversed = true;
        }
    });
    eprintln!("riser: {hits} contacts, strongest {strongest:.1} N, furthest {furthest:.4} m");
    assert!(hits > 0 && strongest > 10.0, "the toes must strike the riser ({hits}, {strongest} N)");
    assert!(furthest < 0.25 + 0.02, "a point went {furthest} m, through the riser");
    assert!(reversed, "the legs must be pushed back");
}

/// Friction μ = 0 on the patch, the default μ elsewhere: on the slide (feet grazing the ground)
/// no point inside [x0, x1) has a tangential force, points outside it do.
#[test]
fn a_patch_changes_friction_only_inside_it() {
    let mut s = scenario::slide();
    (s.params.ground.patch_x0, s.params.ground.patch_x1, s.params.ground.patch_friction) = (0.3, 0.5, 0.0);
    let mut b = body(s.params, s.q0);
    let (mut inside, mut outside, mut outside_friction) = (0, 0, 0.0_f64);
    let mut xs = (f64::INFINITY, f64::NEG_INFINITY);
    run(&mut b, &s.q0, false, 3000, |_, b| {
        let eval = b.evaluate();
        for (i, c) in eval.contacts.iter().enumerate() {
            let p = eval.kinematics.contact_position(i / 2, i % 2);
            if c.normal_force > 0.0 {
                xs = (xs.0.min(p.x), xs.1.max(p.x));
                assert!(c.tangential.abs() <= 2.0 * c.normal_force * (1.0 + 1e-12), "{c:?}");
                if (0.3..0.5).contains(&p.x) {
                    inside += 1;
                    assert_eq!(c.tangential, 0.0, "point {i} at {p:?} on the ice has friction {c:?}");
                } else {
                    outside += 1;
                    outside_friction = outside_friction.max(c.tangential.abs());
                }
            }
        }
    });
    eprintln!("patch: touching x in {xs:?}, {inside} inside, {outside} outside, friction outside up to {outside_friction:.1} N");
    assert!(inside > 50 && outside > 50, "the points must touch inside ({inside}) and outside ({outside}) the patch");
    assert!(outside_friction > 10.0, "friction outside the patch: {outside_friction} N");
}

fn total_energy(b: &mut Body) -> f64 {
    let o = b.outputs();
    o.kinetic_energy + o.potential_energy
}

/// The energy counts the same depth and bristle stretch the forces use: on a slope it never
/// rises (impact and slide with contact damping and friction).
#[test]
fn energy_never_increases_on_a_slope() {
    for mut s in [scenario::impact(), scenario::slide()] {
        s.params.stops.enabled = true;
        s.params.ground.slope = -0.2;
        s.params.ground.slope_x = -1.0;
        s.params.ground_height += 0.2f64.tan(); // the surface at x = 0 as before
        let mut b = body(s.params, s.q0);
        let start = total_energy(&mut b);
        let scale = start.abs().max(1.0);
        let mut previous = start;
        let mut touched = false;
        run(&mut b, &s.q0, false, 5000, |i, b| {
            let e = total_energy(b);
            assert!(e <= previous + 1e-11 * scale, "energy rose from {previous} to {e} J at step {i}");
            previous = e;
            touched |= b.outputs().contact.iter().any(|&c| c > 0.0);
        });
        assert!(touched, "the feet must reach the slope");
        assert!(previous < start - 1.0, "contact and friction dissipate: {start} -> {previous} J");
    }
}

/// Contact flags: 1 at every point of a standing body, 0 throughout the swing in the air.
#[test]
fn contact_flags_are_one_standing_and_zero_in_the_air() {
    let s = scenario::standing();
    let mut b = body(s.params, s.q0);
    run(&mut b, &s.q0, true, 500, |i, b| {
        if i > 100 {
            assert_eq!(b.outputs().contact, [1.0; 4], "standing, step {i}");
        }
    });
    let s = scenario::swing();
    let mut b = body(s.params, s.q0);
    assert_eq!(b.outputs().contact, [0.0; 4]);
    run(&mut b, &s.q0, false, 2000, |i, b| assert_eq!(b.outputs().contact, [0.0; 4], "swing, step {i}"));
    // On the impact the feet land: the flags follow the normal force.
    let s = scenario::impact();
    let mut b = body(s.params, s.q0);
    let mut landed = false;
    run(&mut b, &s.q0, false, 1000, |_, b| {
        let eval = b.evaluate();
        let flags = b.outputs().contact;
        for (flag, c) in flags.iter().zip(&eval.contacts) {
            assert_eq!(*flag, if c.normal > 0.0 { 1.0 } else { 0.0 });
        }
        landed |= flags.contains(&1.0);
    });
    assert!(landed);
}

/// Each bad value is named, with the limit it broke.
#[test]
fn invalid_ground_parameters_are_named() {
    let error = |edit: fn(&mut GroundParams)| {
        let mut p = BodyParams::default();
        edit(&mut p.ground);
        BodyModel::new(p).expect_err("refused").to_string()
    };
    let e = error(|g| g.slope = 0.36);
    assert!(e.starts_with("ground.slope = 0.36") && e.contains("±0.35 rad"), "{e}");
    assert!(error(|g| g.slope = -0.4).starts_with("ground.slope = -0.4"));
    assert!(error(|g| g.slope = f64::NAN).starts_with("ground.slope = NaN"));
    let e = error(|g| g.step_height = 0.5);
    assert_eq!(e, "ground.step_height = 0.5: is beyond ±0.441 m (thigh.length), the most a leg of this body can clear");
    assert!(error(|g| g.step_height = -0.45).starts_with("ground.step_height = -0.45"));
    let e = error(|g| (g.patch_x0, g.patch_x1) = (0.5, 0.2));
    assert!(e.starts_with("ground.patch_x1 = 0.2") && e.contains("ground.patch_x0"), "{e}");
    assert!(error(|g| g.patch_friction = -0.1).starts_with("ground.patch_friction = -0.1"));
    assert!(error(|g| g.patch_friction = f64::NAN).starts_with("ground.patch_friction = NaN"));
    assert!(error(|g| g.step_x = f64::INFINITY).starts_with("ground.step_x = inf"));
    assert!(error(|g| g.slope_x = f64::NAN).starts_with("ground.slope_x"));
    assert!(error(|g| g.patch_x0 = f64::NAN).starts_with("ground.patch_x0"));
    // The limits themselves are allowed; a taller thigh clears a higher step.
    let mut p = BodyParams::default();
    (p.ground.slope, p.ground.step_height) = (-MAX_SLOPE, -0.441);
    assert!(BodyModel::new(p).is_ok());
    p.ground.step_height = 0.5;
    p.segments.thigh.length = 0.5;
    assert!(BodyModel::new(p).is_ok());
}
