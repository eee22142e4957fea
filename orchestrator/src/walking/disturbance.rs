//! Disturbances of a walking run (#21): a push at the trunk, a step, a slope, a slippery patch,
//! a payload. Each is one [`Disturbance`], applied to a run through FMI variables only (the body's
//! `push.x`/`push.y` inputs and `ground.*`/`trunk.mass` parameters), so it works the same on the
//! FMUs and on the in-process cores, and any other master could apply it.
//!
//! Where and when (fixed, so that every gait meets the same world):
//! * terrain (step, slope, patch) begins [`TERRAIN_X`] m ahead of the start, reached after the
//!   start-up at any walking speed; a slope goes on to the end, a patch is [`PATCH_LENGTH`] long;
//! * a push lasts [`PUSH_DURATION`] and starts, after [`PUSH_AFTER`] s of steady walking, when
//!   the left leg's CPG phase reaches the requested fraction of its cycle;
//! * a payload rides at the trunk's centre of mass from the start.
//!
//! A disturbed run survives ([`Disturbance::survived`]) when it reaches the stop time without a
//! stop rule and the walker still moves forward afterwards: the pelvis ends at least
//! [`FORWARD_AFTER`] m beyond where it was when the push ended, or beyond the end of the terrain
//! feature (a walker that never reaches a step has not survived it).

use std::f64::consts::{PI, TAU};

use serde::{Deserialize, Serialize};

use crate::error::SlaveError;
use crate::master::slave::{Slave, StartValue, Value};
use crate::master::{Exchange, Flow, Observer};
use crate::system::ResolvedSystem;

/// Where the terrain features begin (m from the start; the pelvis starts near 0).
pub const TERRAIN_X: f64 = 3.0;
/// Length of the patch of other friction (m).
pub const PATCH_LENGTH: f64 = 1.0;
/// Duration of a push (s).
pub const PUSH_DURATION: f64 = 0.1;
/// A push waits for this much walking (s): past the start-up, in the steady gait.
pub const PUSH_AFTER: f64 = 4.0;
/// How far the pelvis must go on after the disturbance (m) for the run to count as survived.
pub const FORWARD_AFTER: f64 = 1.0;
/// The longest stride a push may wait for its phase (s): the CPG's lowest frequency, 0.5 Hz.
pub const LONGEST_STRIDE: f64 = 2.0;
/// The shortest run a push can be judged in (s): the wait, a stride, the push, and two seconds
/// to walk on (a metre at 0.5 m/s).
pub const PUSH_RUN_TIME: f64 = PUSH_AFTER + LONGEST_STRIDE + PUSH_DURATION + 2.0;

/// The kinds of the standard battery.
#[derive(Debug, Clone, Copy, PartialEq, Eq, Hash, PartialOrd, Ord, Serialize, Deserialize, clap::ValueEnum)]
#[serde(rename_all = "kebab-case")]
pub enum DisturbanceKind {
    /// A forward push at the trunk's centre of mass, magnitude its impulse (N·s).
    PushForward,
    /// A backward push, magnitude its impulse (N·s).
    PushBackward,
    /// A step up of the floor, magnitude its height (cm).
    StepUp,
    /// A step down, magnitude its depth (cm).
    StepDown,
    /// An uphill slope, magnitude its angle (degrees).
    SlopeUp,
    /// A downhill slope, magnitude its angle (degrees).
    SlopeDown,
    /// A payload at the trunk's centre of mass (kg).
    Payload,
    /// A 1 m patch of floor with this friction coefficient μ (lower is harder).
    Friction,
}

impl DisturbanceKind {
    pub const ALL: [DisturbanceKind; 8] = [
        DisturbanceKind::PushForward,
        DisturbanceKind::PushBackward,
        DisturbanceKind::StepUp,
        DisturbanceKind::StepDown,
        DisturbanceKind::SlopeUp,
        DisturbanceKind::SlopeDown,
        DisturbanceKind::Payload,
        DisturbanceKind::Friction,
    ];

    /// The kebab-case name used in files and on the command line.
    pub fn name(self) -> &'static str {
        match self {
            DisturbanceKind::PushForward => "push-forward",
            DisturbanceKind::PushBackward => "push-backward",
            DisturbanceKind::StepUp => "step-up",
            DisturbanceKind::StepDown => "step-down",
            DisturbanceKind::SlopeUp => "slope-up",
            DisturbanceKind::SlopeDown => "slope-down",
            DisturbanceKind::Payload => "payload",
            DisturbanceKind::Friction => "friction",
        }
    }

    pub fn from_name(name: &str) -> Option<Self> {
        Self::ALL.into_iter().find(|k| k.name() == name)
    }

    /// The unit of the magnitude.
    pub fn unit(self) -> &'static str {
        match self {
            DisturbanceKind::PushForward | DisturbanceKind::PushBackward => "N·s",
            DisturbanceKind::StepUp | DisturbanceKind::StepDown => "cm",
            DisturbanceKind::SlopeUp | DisturbanceKind::SlopeDown => "deg",
            DisturbanceKind::Payload => "kg",
            DisturbanceKind::Friction => "μ",
        }
    }

    /// Whether a larger magnitude is a harder disturbance (all but friction).
    pub fn larger_is_harder(self) -> bool {
        self != DisturbanceKind::Friction
    }

    pub fn is_push(self) -> bool {
        matches!(self, DisturbanceKind::PushForward | DisturbanceKind::PushBackward)
    }

    /// The largest magnitude the body accepts: the body's own limits where it has them
    /// (|slope| ≤ 0.35 rad), else a bound well beyond any walker's (a push of 200 N·s moves
    /// the whole 75 kg body by 2.7 m/s).
    pub fn max_magnitude(self) -> f64 {
        match self {
            DisturbanceKind::PushForward | DisturbanceKind::PushBackward => 200.0,
            DisturbanceKind::StepUp | DisturbanceKind::StepDown => 50.0,
            DisturbanceKind::SlopeUp | DisturbanceKind::SlopeDown => 0.35_f64.to_degrees(),
            DisturbanceKind::Payload => 100.0,
            DisturbanceKind::Friction => 2.0,
        }
    }
}

impl std::fmt::Display for DisturbanceKind {
    fn fmt(&self, f: &mut std::fmt::Formatter<'_>) -> std::fmt::Result {
        f.write_str(self.name())
    }
}

/// One disturbance of a walking run.
#[derive(Debug, Clone, Copy, PartialEq, Serialize, Deserialize)]
#[serde(deny_unknown_fields)]
pub struct Disturbance {
    pub kind: DisturbanceKind,
    /// In the kind's unit ([`DisturbanceKind::unit`]).
    pub magnitude: f64,
    /// Pushes: when in the stride, as a fraction of the left leg's CPG cycle in [0, 1).
    #[serde(default, skip_serializing_if = "Option::is_none")]
    pub phase: Option<f64>,
}

/// A disturbance the battery cannot apply.
#[derive(Debug, Clone, PartialEq, thiserror::Error)]
#[error("disturbance {kind} {magnitude}: {message}")]
pub struct DisturbanceError {
    pub kind: DisturbanceKind,
    pub magnitude: f64,
    pub message: String,
}

/// The floor under a disturbed run, as the stop rules need it: the height of the surface
/// above the flat floor at a forward position (the body's `ground.*` geometry: a slope rising
/// by `(x − slope_x)·tan(slope)` beyond `slope_x`, a step of `step_height` beyond `step_x`).
#[derive(Debug, Clone, Copy, PartialEq)]
pub struct Terrain {
    pub slope: f64,
    pub slope_x: f64,
    pub step_x: f64,
    pub step_height: f64,
}

impl Terrain {
    /// Height of the surface above the flat floor at `x` (m).
    pub fn height_at(&self, x: f64) -> f64 {
        let slope = if x > self.slope_x { (x - self.slope_x) * self.slope.tan() } else { 0.0 };
        let step = if x > self.step_x { self.step_height } else { 0.0 };
        slope + step
    }
}

impl Disturbance {
    /// Checks the magnitude (finite, positive, within [`DisturbanceKind::max_magnitude`]) and
    /// the phase of a push (required, in [0, 1)).
    pub fn validate(&self) -> Result<(), DisturbanceError> {
        let error = |message: String| DisturbanceError {
            kind: self.kind,
            magnitude: self.magnitude,
            message,
        };
        let max = self.kind.max_magnitude();
        if !(self.magnitude.is_finite() && self.magnitude >= 0.0 && self.magnitude <= max) {
            // Rounded down, so that the bound printed is accepted.
            let shown = (max * 1000.0).floor() / 1000.0;
            return Err(error(format!("the magnitude must lie in [0, {shown}] {}", self.kind.unit())));
        }
        match (self.kind.is_push(), self.phase) {
            (true, None) => Err(error("a push needs a phase (a fraction of the stride in [0, 1))".into())),
            (true, Some(p)) if !(p.is_finite() && (0.0..1.0).contains(&p)) => {
                Err(error(format!("phase {p}: must lie in [0, 1) (a fraction of the stride)")))
            }
            (false, Some(_)) => Err(error("only a push has a phase".into())),
            _ => Ok(()),
        }
    }

    /// The push force (N, world frame) while it acts.
    pub fn push_force(&self) -> Option<[f64; 2]> {
        let force = self.magnitude / PUSH_DURATION;
        match self.kind {
            DisturbanceKind::PushForward => Some([force, 0.0]),
            DisturbanceKind::PushBackward => Some([-force, 0.0]),
            _ => None,
        }
    }

    /// The body parameters this disturbance sets, by FMI name; `trunk_mass` is the body's own
    /// trunk mass (kg), which a payload adds to.
    pub fn body_values(&self, trunk_mass: f64) -> Vec<(&'static str, f64)> {
        let m = self.magnitude;
        match self.kind {
            DisturbanceKind::PushForward | DisturbanceKind::PushBackward => Vec::new(),
            DisturbanceKind::StepUp | DisturbanceKind::StepDown => {
                let sign = if self.kind == DisturbanceKind::StepUp { 1.0 } else { -1.0 };
                vec![("ground.step_x", TERRAIN_X), ("ground.step_height", sign * m / 100.0)]
            }
            DisturbanceKind::SlopeUp | DisturbanceKind::SlopeDown => {
                let sign = if self.kind == DisturbanceKind::SlopeUp { 1.0 } else { -1.0 };
                vec![("ground.slope_x", TERRAIN_X), ("ground.slope", sign * m.to_radians())]
            }
            DisturbanceKind::Payload => vec![("trunk.mass", trunk_mass + m)],
            DisturbanceKind::Friction => vec![
                ("ground.patch_x0", TERRAIN_X),
                ("ground.patch_x1", TERRAIN_X + PATCH_LENGTH),
                ("ground.patch_friction", m),
            ],
        }
    }

    /// The floor's shape for the stop rules, if it is not flat.
    pub fn terrain(&self) -> Option<Terrain> {
        let flat = Terrain {
            slope: 0.0,
            slope_x: TERRAIN_X,
            step_x: TERRAIN_X,
            step_height: 0.0,
        };
        match self.kind {
            DisturbanceKind::StepUp => Some(Terrain { step_height: self.magnitude / 100.0, ..flat }),
            DisturbanceKind::StepDown => Some(Terrain { step_height: -self.magnitude / 100.0, ..flat }),
            DisturbanceKind::SlopeUp => Some(Terrain { slope: self.magnitude.to_radians(), ..flat }),
            DisturbanceKind::SlopeDown => Some(Terrain { slope: -self.magnitude.to_radians(), ..flat }),
            _ => None,
        }
    }

    /// Where the walker must get to (pelvis x, m) to have survived, given where the pelvis was
    /// when the push ended (`after_push`; `None` for the other kinds or a push never applied).
    pub fn finish_line(&self, after_push: Option<f64>, start_x: f64) -> Option<f64> {
        match self.kind {
            DisturbanceKind::PushForward | DisturbanceKind::PushBackward => after_push.map(|x| x + FORWARD_AFTER),
            DisturbanceKind::StepUp | DisturbanceKind::StepDown | DisturbanceKind::SlopeUp | DisturbanceKind::SlopeDown => {
                Some(TERRAIN_X + FORWARD_AFTER)
            }
            DisturbanceKind::Friction => Some(TERRAIN_X + PATCH_LENGTH + FORWARD_AFTER),
            DisturbanceKind::Payload => Some(start_x + FORWARD_AFTER),
        }
    }

    /// A short label, e.g. `push-forward 20 N·s at 25 %`.
    pub fn label(&self) -> String {
        match self.phase {
            Some(p) => format!("{} {} {} at {:.0} %", self.kind, self.magnitude, self.kind.unit(), 100.0 * p),
            None => format!("{} {} {}", self.kind, self.magnitude, self.kind.unit()),
        }
    }
}

/// The variables a disturbance needs, found once per walking system.
#[derive(Debug, Clone)]
pub struct DisturbanceTargets {
    body: usize,
    controller: usize,
    body_name: String,
    /// `push.x`, `push.y`.
    push: Option<[u32; 2]>,
    /// The controller's `phase_l` output.
    phase_l: Option<u32>,
    pelvis_x: Option<u32>,
    /// The body's parameters by name (Real ones only).
    parameters: Vec<(String, u32)>,
    /// The body's trunk mass (kg): the system's value, else the system's subject's, else the
    /// FMU's start value, else the core's default.
    trunk_mass: Option<f64>,
    /// The body's thigh length (m), found as the trunk mass: the highest step it can clear.
    thigh_length: Option<f64>,
}

impl DisturbanceTargets {
    pub fn new(system: &ResolvedSystem, body: usize, controller: usize) -> Self {
        let fmu = &system.fmus[body];
        let interface = &fmu.interface;
        let reference = |name: &str| interface.variable(name).map(|v| v.value_reference);
        let push = match (reference("push.x"), reference("push.y")) {
            (Some(x), Some(y)) => Some([x, y]),
            _ => None,
        };
        let parameters = interface
            .variables
            .iter()
            .filter(|v| v.var_type == crate::fmu::description::VarType::Real)
            .filter(|v| v.name.starts_with("ground.") || v.name == "trunk.mass")
            .map(|v| (v.name.clone(), v.value_reference))
            .collect();
        let set = |name: &str| {
            let v = interface.variable(name)?;
            fmu.start_values.iter().rev().find_map(|s| match s.value {
                Value::Real(m) if s.value_reference == v.value_reference => Some(m),
                _ => None,
            })
        };
        // A subject set in the system derives every segment value it does not set itself.
        let subject = match (set("subject.height"), set("subject.mass")) {
            (None, None) => None,
            (height, mass) => Some(fmu_body::subject::Subject {
                height: height.unwrap_or(fmu_body::subject::REFERENCE_HEIGHT),
                mass: mass.unwrap_or(fmu_body::subject::REFERENCE_MASS),
            }),
        };
        let defaults = subject.map_or_else(|| fmu_body::BodyParams::default().segments, |s| s.segments());
        let value = |name: &str, default: f64| {
            interface.variable(name).and_then(|v| {
                // The in-process cores declare no start values: theirs is the core's default.
                let start = || v.start.as_deref().and_then(|s| s.trim().parse().ok()).filter(|_| subject.is_none());
                set(name).or_else(start).or(Some(default))
            })
        };
        let trunk_mass = value("trunk.mass", defaults.trunk.mass);
        let thigh_length = value("thigh.length", defaults.thigh.length);
        DisturbanceTargets {
            body,
            controller,
            body_name: fmu.name.clone(),
            push,
            phase_l: system.fmus[controller].interface.variable("phase_l").map(|v| v.value_reference),
            pelvis_x: reference("pelvis.x"),
            parameters,
            trunk_mass,
            thigh_length,
        }
    }

    /// [`DisturbanceTargets::body_start_values`], also refusing a step the body's leg cannot
    /// clear (the body refuses it too, but only when a run starts) and a push that runs from
    /// `start_time` to `stop_time` would end before or too soon after.
    pub fn check(&self, disturbance: &Disturbance, start_time: f64, stop_time: f64) -> Result<(), DisturbanceError> {
        self.body_start_values(disturbance)?;
        let error = |message: String| DisturbanceError {
            kind: disturbance.kind,
            magnitude: disturbance.magnitude,
            message,
        };
        if let (DisturbanceKind::StepUp | DisturbanceKind::StepDown, Some(limit)) = (disturbance.kind, self.thigh_length) {
            if disturbance.magnitude / 100.0 > limit {
                return Err(error(format!(
                    "a step beyond ±{:.1} cm (thigh.length), the most a leg of this body can clear",
                    100.0 * limit
                )));
            }
        }
        if disturbance.kind.is_push() && stop_time - start_time < PUSH_RUN_TIME {
            return Err(error(format!(
                "a push waits {PUSH_AFTER} s for the steady gait and up to a stride ({LONGEST_STRIDE} s at the CPG's lowest 0.5 Hz) for its phase, lasts {PUSH_DURATION} s and needs time to walk on: runs of {} s are too short (at least {PUSH_RUN_TIME} s)",
                stop_time - start_time
            )));
        }
        Ok(())
    }

    /// The body's start values for `disturbance`, or why this body cannot take it.
    pub fn body_start_values(&self, disturbance: &Disturbance) -> Result<Vec<StartValue>, DisturbanceError> {
        disturbance.validate()?;
        let error = |message: String| DisturbanceError {
            kind: disturbance.kind,
            magnitude: disturbance.magnitude,
            message,
        };
        if disturbance.kind.is_push() && (self.push.is_none() || self.phase_l.is_none() || self.pelvis_x.is_none()) {
            return Err(error(format!(
                "needs the body's push.x/push.y inputs and pelvis.x and the controller's phase_l output, which {} or its controller lacks (rebuild the FMUs: cargo xtask fmu)",
                self.body_name
            )));
        }
        let trunk_mass = match (disturbance.kind, self.trunk_mass) {
            (DisturbanceKind::Payload, None) => return Err(error(format!("{} has no trunk.mass parameter", self.body_name))),
            (_, mass) => mass.unwrap_or(0.0),
        };
        disturbance
            .body_values(trunk_mass)
            .into_iter()
            .map(|(name, value)| {
                let value_reference = self
                    .parameters
                    .iter()
                    .find(|(n, _)| n == name)
                    .map(|&(_, r)| r)
                    .ok_or_else(|| error(format!("{} has no {name} parameter (rebuild the FMUs: cargo xtask fmu)", self.body_name)))?;
                Ok(StartValue {
                    value_reference,
                    value: Value::Real(value),
                })
            })
            .collect()
    }

    /// The observer that applies `disturbance`'s push during a run (none for other kinds).
    pub fn push_observer(&self, disturbance: &Disturbance) -> Option<PushObserver> {
        let force = disturbance.push_force()?;
        Some(PushObserver {
            body: self.body,
            controller: self.controller,
            push: self.push?,
            phase_l: self.phase_l?,
            pelvis_x: self.pelvis_x?,
            force,
            target: TAU * disturbance.phase.unwrap_or(0.0),
            previous_phase: None,
            started: None,
            ended_at_x: None,
        })
    }
}

/// Applies a push: waits for [`PUSH_AFTER`], then for the left leg's phase to reach the target,
/// sets the body's push inputs for [`PUSH_DURATION`], then back to zero, and notes where the
/// pelvis was when it ended.
#[derive(Debug, Clone)]
pub struct PushObserver {
    body: usize,
    controller: usize,
    push: [u32; 2],
    phase_l: u32,
    pelvis_x: u32,
    force: [f64; 2],
    /// rad, in [0, 2π).
    target: f64,
    previous_phase: Option<f64>,
    /// When the push began (s).
    pub started: Option<f64>,
    /// The pelvis's forward position when the push ended (m).
    pub ended_at_x: Option<f64>,
}

impl PushObserver {
    /// Whether the phase passed the target between two readings. The step is taken as the
    /// signed difference nearest zero: forward across the wrap at 2π, and backward when a
    /// closed-loop CPG's heel-strike reset pulls the phase back (which passes no target).
    fn crossed(&self, previous: f64, now: f64) -> bool {
        let step = (now - previous + PI).rem_euclid(TAU) - PI;
        let ahead = (self.target - previous).rem_euclid(TAU);
        step > 0.0 && ahead > 0.0 && ahead <= step
    }
}

impl Observer for PushObserver {
    fn observe(&mut self, time: f64, slaves: &mut [Box<dyn Slave>], _exchange: &Exchange<'_>) -> Result<Flow, SlaveError> {
        match (self.started, self.ended_at_x) {
            (None, _) => {
                if time < PUSH_AFTER {
                    return Ok(Flow::Continue);
                }
                let mut phase = [0.0];
                slaves[self.controller].get_real(&[self.phase_l], &mut phase)?;
                let fire = self.previous_phase.is_some_and(|previous| self.crossed(previous, phase[0]));
                self.previous_phase = Some(phase[0]);
                if fire {
                    // Held from this communication point over the next steps.
                    slaves[self.body].set_real(&self.push, &self.force)?;
                    self.started = Some(time);
                }
            }
            (Some(started), None) => {
                // Within a rounding of the duration: exactly PUSH_DURATION / h steps.
                if time - started >= PUSH_DURATION * (1.0 - 1e-9) {
                    slaves[self.body].set_real(&self.push, &[0.0, 0.0])?;
                    let mut x = [0.0];
                    slaves[self.body].get_real(&[self.pelvis_x], &mut x)?;
                    self.ended_at_x = Some(x[0]);
                }
            }
            (Some(_), Some(_)) => {}
        }
        Ok(Flow::Continue)
    }
}

#[cfg(test)]
mod tests {
    use super::*;

    #[test]
    fn kinds_round_trip_by_name_and_know_their_direction() {
        for kind in DisturbanceKind::ALL {
            assert_eq!(DisturbanceKind::from_name(kind.name()), Some(kind));
        }
        assert_eq!(DisturbanceKind::from_name("earthquake"), None);
        assert!(!DisturbanceKind::Friction.larger_is_harder());
        assert!(DisturbanceKind::StepDown.larger_is_harder());
    }

    #[test]
    fn bad_disturbances_are_refused_with_the_reason() {
        let d = |kind, magnitude, phase| Disturbance { kind, magnitude, phase };
        for (bad, needle) in [
            (d(DisturbanceKind::PushForward, 10.0, None), "needs a phase"),
            (d(DisturbanceKind::PushForward, 10.0, Some(1.0)), "[0, 1)"),
            (d(DisturbanceKind::StepUp, 10.0, Some(0.5)), "only a push"),
            (d(DisturbanceKind::SlopeUp, 25.0, None), "[0, 20.053]"),
            (d(DisturbanceKind::Payload, f64::NAN, None), "magnitude"),
            (d(DisturbanceKind::Friction, -0.1, None), "magnitude"),
        ] {
            let message = bad.validate().expect_err("refused").to_string();
            assert!(message.contains(needle), "{message}");
        }
        assert!(d(DisturbanceKind::PushBackward, 30.0, Some(0.75)).validate().is_ok());
    }

    #[test]
    fn body_values_place_the_terrain_ahead_and_the_push_as_a_force() {
        let step = Disturbance {
            kind: DisturbanceKind::StepDown,
            magnitude: 4.0,
            phase: None,
        };
        assert_eq!(step.body_values(30.0), vec![("ground.step_x", TERRAIN_X), ("ground.step_height", -0.04)]);
        let terrain = step.terrain().expect("a step");
        assert_eq!(terrain.height_at(TERRAIN_X - 0.01), 0.0);
        assert_eq!(terrain.height_at(TERRAIN_X + 0.01), -0.04);
        let slope = Disturbance {
            kind: DisturbanceKind::SlopeUp,
            magnitude: 5.0,
            phase: None,
        };
        let rise = slope.terrain().expect("a slope").height_at(TERRAIN_X + 2.0);
        assert!((rise - 2.0 * 5f64.to_radians().tan()).abs() < 1e-15);
        let payload = Disturbance {
            kind: DisturbanceKind::Payload,
            magnitude: 10.0,
            phase: None,
        };
        assert_eq!(payload.body_values(30.0), vec![("trunk.mass", 40.0)]);
        let push = Disturbance {
            kind: DisturbanceKind::PushBackward,
            magnitude: 20.0,
            phase: Some(0.5),
        };
        assert_eq!(push.push_force(), Some([-200.0, 0.0]));
        assert_eq!(push.finish_line(Some(5.0), 0.0), Some(5.0 + FORWARD_AFTER));
        assert_eq!(push.finish_line(None, 0.0), None);
    }

    #[test]
    fn the_push_fires_when_the_phase_passes_its_target_also_across_the_wrap() {
        let observer = |fraction: f64| PushObserver {
            body: 0,
            controller: 1,
            push: [0, 1],
            phase_l: 0,
            pelvis_x: 0,
            force: [1.0, 0.0],
            target: TAU * fraction,
            previous_phase: None,
            started: None,
            ended_at_x: None,
        };
        let o = observer(0.25);
        assert!(o.crossed(1.5, 1.6));
        assert!(!o.crossed(1.6, 1.7));
        assert!(!o.crossed(6.2, 0.1));
        let zero = observer(0.0);
        assert!(zero.crossed(6.2, 0.1), "phase 0 is reached on the wrap");
        assert!(!zero.crossed(0.1, 0.2));
        let late = observer(0.99);
        assert!(late.crossed(6.2, 0.1));
        // A reset that pulls the phase back passes no target, whichever.
        for fraction in [0.0, 0.25, 0.5, 0.75] {
            assert!(!observer(fraction).crossed(0.97, 0.83), "{fraction}");
            assert!(!observer(fraction).crossed(0.1, 6.2), "{fraction}: back across the wrap");
        }
        // A reset that jumps forward over the target passes it.
        assert!(o.crossed(1.2, 1.8));
    }
}
