//! The 72 optimised controller parameters (SPEC 3.4): for each joint (hip, knee, ankle) and
//! each curve (reference angle, stiffness, damping), 4 knots of (phase, value).
//!
//! # Names and flat order
//!
//! Each parameter has an FMI structured name, `<joint>.<curve>.phase[i]` or
//! `<joint>.<curve>.value[i]` with `i = 1…4`, e.g. `hip.theta_ref.phase[1]`,
//! `ankle.damping.value[4]`. The flat vector (the optimiser's particle position) lists them
//! joint-major, then curve, then the 4 phases, then the 4 values:
//!
//! ```text
//! index = (joint·3 + curve)·8 + (0 for phase | 4 for value) + (i − 1)
//! joint: hip 0, knee 1, ankle 2;  curve: theta_ref 0, stiffness 1, damping 2
//! ```
//!
//! so `[0..8)` is the hip reference-angle curve, `[8..16)` the hip stiffness, …, `[64..72)`
//! the ankle damping. [`names`] and [`bounds`] follow the same order.
//!
//! # Bounds
//!
//! Reference angles within `[θmin, θmax]` of Table 1, stiffness in `[0, 400]` N·m/rad,
//! damping in `[0, 40]` N·m·s/rad, phases in `[0, 2π]` rad. The phase interval is closed
//! because a bound-clamping optimiser may land exactly on `2π`, which the periodic curve
//! treats as `0`.
//!
//! # JSON
//!
//! A parameter set is a JSON object keyed by the names. [`ControllerParams::from_json_str`]
//! (and serde deserialisation) is strict: every one of the 72 names must be present, no
//! other key is accepted, and every value must be a finite number within its bounds; the
//! error names the offending key. [`ControllerParams::update_from_json_str`] applies a
//! partial object over an existing set (keys not given keep their values), with the same
//! checks on the keys that are given.

use serde::{Deserialize, Deserializer, Serialize, Serializer};
use std::f64::consts::{PI, TAU};
use std::sync::OnceLock;

/// Number of optimised parameters.
pub const PARAMETER_COUNT: usize = 72;
/// Knots per curve.
pub const KNOTS_PER_CURVE: usize = 4;

/// A joint type; each exists in both legs, which share its curves.
#[derive(Debug, Clone, Copy, PartialEq, Eq, Hash, Serialize, Deserialize)]
pub enum Joint {
    Hip,
    Knee,
    Ankle,
}

impl Joint {
    pub const ALL: [Joint; 3] = [Joint::Hip, Joint::Knee, Joint::Ankle];

    pub const fn index(self) -> usize {
        self as usize
    }

    /// The name used in variable names (`hip`, `knee`, `ankle`).
    pub const fn name(self) -> &'static str {
        match self {
            Joint::Hip => "hip",
            Joint::Knee => "knee",
            Joint::Ankle => "ankle",
        }
    }

    /// Joint range `[θmin, θmax]` (rad) of Table 1 (SPEC 2.2); bounds the reference-angle knots.
    pub const fn angle_range(self) -> (f64, f64) {
        match self {
            Joint::Hip => (-0.38, 0.74),
            Joint::Knee => (-1.21, 0.10),
            Joint::Ankle => (-0.84, 0.39),
        }
    }
}

/// One of the three phase-dependent curves of a joint.
#[derive(Debug, Clone, Copy, PartialEq, Eq, Hash, Serialize, Deserialize)]
pub enum Curve {
    /// Reference angle θ_ref (rad).
    ThetaRef,
    /// Stiffness k (N·m/rad).
    Stiffness,
    /// Damping b (N·m·s/rad).
    Damping,
}

impl Curve {
    pub const ALL: [Curve; 3] = [Curve::ThetaRef, Curve::Stiffness, Curve::Damping];

    pub const fn index(self) -> usize {
        self as usize
    }

    /// The name used in variable names (`theta_ref`, `stiffness`, `damping`).
    pub const fn name(self) -> &'static str {
        match self {
            Curve::ThetaRef => "theta_ref",
            Curve::Stiffness => "stiffness",
            Curve::Damping => "damping",
        }
    }

    /// SI unit of the curve's values.
    pub const fn unit(self) -> &'static str {
        match self {
            Curve::ThetaRef => "rad",
            Curve::Stiffness => "N.m/rad",
            Curve::Damping => "N.m.s/rad",
        }
    }

    /// Allowed range of the curve's knot values at `joint`.
    pub const fn value_range(self, joint: Joint) -> (f64, f64) {
        match self {
            Curve::ThetaRef => joint.angle_range(),
            Curve::Stiffness => (0.0, MAX_STIFFNESS),
            Curve::Damping => (0.0, MAX_DAMPING),
        }
    }
}

/// Largest stiffness knot value (N·m/rad).
pub const MAX_STIFFNESS: f64 = 400.0;
/// Largest damping knot value (N·m·s/rad).
pub const MAX_DAMPING: f64 = 40.0;

/// Which half of a knot a parameter is.
#[derive(Debug, Clone, Copy, PartialEq, Eq, Hash)]
pub enum KnotField {
    /// Gait phase of the knot (rad).
    Phase,
    /// Curve value at the knot.
    Value,
}

/// What a flat index stands for.
#[derive(Debug, Clone, Copy, PartialEq, Eq, Hash)]
pub struct ParameterId {
    pub joint: Joint,
    pub curve: Curve,
    pub field: KnotField,
    /// Knot index, 0-based (the name shows it 1-based).
    pub knot: usize,
}

impl ParameterId {
    /// Position in the flat vector.
    pub const fn index(self) -> usize {
        let field = match self.field {
            KnotField::Phase => 0,
            KnotField::Value => KNOTS_PER_CURVE,
        };
        (self.joint.index() * 3 + self.curve.index()) * 2 * KNOTS_PER_CURVE + field + self.knot
    }

    /// The parameter at flat position `index` (< 72).
    pub fn from_index(index: usize) -> Option<Self> {
        if index >= PARAMETER_COUNT {
            return None;
        }
        let curve_block = index / (2 * KNOTS_PER_CURVE);
        let within = index % (2 * KNOTS_PER_CURVE);
        Some(Self {
            joint: Joint::ALL[curve_block / 3],
            curve: Curve::ALL[curve_block % 3],
            field: if within < KNOTS_PER_CURVE {
                KnotField::Phase
            } else {
                KnotField::Value
            },
            knot: within % KNOTS_PER_CURVE,
        })
    }

    /// FMI structured name, e.g. `knee.stiffness.value[2]`.
    pub fn name(self) -> String {
        let field = match self.field {
            KnotField::Phase => "phase",
            KnotField::Value => "value",
        };
        format!(
            "{}.{}.{}[{}]",
            self.joint.name(),
            self.curve.name(),
            field,
            self.knot + 1
        )
    }

    /// Closed interval `[min, max]` the parameter must lie in.
    pub const fn bounds(self) -> (f64, f64) {
        match self.field {
            KnotField::Phase => (0.0, TAU),
            KnotField::Value => self.curve.value_range(self.joint),
        }
    }

    /// SI unit.
    pub const fn unit(self) -> &'static str {
        match self.field {
            KnotField::Phase => "rad",
            KnotField::Value => self.curve.unit(),
        }
    }
}

/// The 72 names in flat order.
pub fn names() -> &'static [String] {
    static NAMES: OnceLock<Vec<String>> = OnceLock::new();
    NAMES.get_or_init(|| {
        (0..PARAMETER_COUNT)
            .filter_map(ParameterId::from_index)
            .map(ParameterId::name)
            .collect()
    })
}

/// `(min, max)` of each parameter in flat order.
pub fn bounds() -> [(f64, f64); PARAMETER_COUNT] {
    std::array::from_fn(|i| {
        ParameterId::from_index(i).map_or((f64::NAN, f64::NAN), ParameterId::bounds)
    })
}

/// The flat index of a parameter name, if it is one of the 72.
pub fn index_of(name: &str) -> Option<usize> {
    names().iter().position(|n| n == name)
}

/// Why a parameter set was refused.
#[derive(Debug, thiserror::Error)]
pub enum ParamError {
    #[error("unknown controller parameter `{0}`")]
    Unknown(String),
    #[error("controller parameter `{0}` is missing")]
    Missing(String),
    #[error("controller parameter `{0}` is not a number")]
    NotANumber(String),
    #[error("controller parameter `{name}` = {value} is not finite")]
    NotFinite { name: String, value: f64 },
    #[error("controller parameter `{name}` = {value} is outside [{min}, {max}]")]
    OutOfBounds {
        name: String,
        value: f64,
        min: f64,
        max: f64,
    },
    #[error("a controller parameter vector has {PARAMETER_COUNT} entries, got {0}")]
    WrongLength(usize),
    #[error("controller parameters must be a JSON object: {0}")]
    Json(#[from] serde_json::Error),
}

/// Checks one value against the bounds of flat position `index`.
fn check_value(index: usize, value: f64) -> Result<(), ParamError> {
    let name = || names()[index].clone();
    if !value.is_finite() {
        return Err(ParamError::NotFinite {
            name: name(),
            value,
        });
    }
    // This parameter's bounds alone: `bounds()[index]` built all 72 for every value checked.
    let (min, max) = ParameterId::from_index(index).map_or((f64::NAN, f64::NAN), ParameterId::bounds);
    if !(min..=max).contains(&value) {
        return Err(ParamError::OutOfBounds {
            name: name(),
            value,
            min,
            max,
        });
    }
    Ok(())
}

/// The 72 knot coordinates of the controller's curves, in flat order (see the module docs).
#[derive(Debug, Clone, PartialEq)]
pub struct ControllerParams {
    values: [f64; PARAMETER_COUNT],
}

impl Default for ControllerParams {
    /// A gait-like pattern: Winter's normative joint angles and moderate gains (see [`DEFAULT_VALUES`]).
    fn default() -> Self {
        Self {
            values: DEFAULT_VALUES,
        }
    }
}

impl ControllerParams {
    /// From a flat vector (e.g. a particle position), checking every value.
    pub fn from_flat(values: &[f64]) -> Result<Self, ParamError> {
        let values: [f64; PARAMETER_COUNT] = values
            .try_into()
            .map_err(|_| ParamError::WrongLength(values.len()))?;
        let params = Self { values };
        params.validate()?;
        Ok(params)
    }

    /// The flat vector.
    pub fn as_flat(&self) -> &[f64; PARAMETER_COUNT] {
        &self.values
    }

    /// Mutable access to flat position `index` (< 72), unchecked: for tables of accessors,
    /// such as the FMU's, that validate once before use with [`Self::validate`].
    pub fn value_mut(&mut self, index: usize) -> &mut f64 {
        &mut self.values[index]
    }

    /// The value of a named parameter.
    pub fn get(&self, name: &str) -> Option<f64> {
        index_of(name).map(|i| self.values[i])
    }

    /// Sets a named parameter, checking name, finiteness and bounds.
    pub fn set(&mut self, name: &str, value: f64) -> Result<(), ParamError> {
        let index = index_of(name).ok_or_else(|| ParamError::Unknown(name.to_owned()))?;
        check_value(index, value)?;
        self.values[index] = value;
        Ok(())
    }

    /// Checks every value for finiteness and bounds; the error names the first offender.
    pub fn validate(&self) -> Result<(), ParamError> {
        self.values
            .iter()
            .enumerate()
            .try_for_each(|(i, &v)| check_value(i, v))
    }

    /// The 4 knots (phase rad, value) of `curve` at `joint`.
    pub fn knots(&self, joint: Joint, curve: Curve) -> [(f64, f64); KNOTS_PER_CURVE] {
        std::array::from_fn(|knot| {
            let phase = ParameterId {
                joint,
                curve,
                field: KnotField::Phase,
                knot,
            }
            .index();
            let value = ParameterId {
                joint,
                curve,
                field: KnotField::Value,
                knot,
            }
            .index();
            (self.values[phase], self.values[value])
        })
    }

    /// Parses a complete parameter set (all 72 names, nothing else) from JSON.
    pub fn from_json_str(json: &str) -> Result<Self, ParamError> {
        let object: serde_json::Map<String, serde_json::Value> = serde_json::from_str(json)?;
        Self::from_json_object(&object)
    }

    /// Applies a partial JSON object over `self`; on error `self` is unchanged.
    pub fn update_from_json_str(&mut self, json: &str) -> Result<(), ParamError> {
        let object: serde_json::Map<String, serde_json::Value> = serde_json::from_str(json)?;
        let mut updated = self.clone();
        for (name, value) in &object {
            let number = value
                .as_f64()
                .ok_or_else(|| ParamError::NotANumber(name.clone()))?;
            updated.set(name, number)?;
        }
        *self = updated;
        Ok(())
    }

    fn from_json_object(
        object: &serde_json::Map<String, serde_json::Value>,
    ) -> Result<Self, ParamError> {
        let mut params = Self::default();
        params.update_from_entries(
            object
                .iter()
                .map(|(k, v)| (k.as_str(), v.as_f64().ok_or(k))),
        )?;
        Ok(params)
    }

    /// Strict fill from (name, value-or-not-a-number) entries: every name exactly once.
    fn update_from_entries<'a>(
        &mut self,
        entries: impl Iterator<Item = (&'a str, Result<f64, &'a String>)>,
    ) -> Result<(), ParamError> {
        let mut seen = [false; PARAMETER_COUNT];
        for (name, value) in entries {
            let value = value.map_err(|_| ParamError::NotANumber(name.to_owned()))?;
            self.set(name, value)?;
            if let Some(i) = index_of(name) {
                seen[i] = true;
            }
        }
        match seen.iter().position(|s| !s) {
            Some(missing) => Err(ParamError::Missing(names()[missing].clone())),
            None => Ok(()),
        }
    }

    /// The set as a JSON object in flat order, pretty-printed.
    pub fn to_json_string_pretty(&self) -> Result<String, ParamError> {
        Ok(serde_json::to_string_pretty(self)?)
    }
}

impl Serialize for ControllerParams {
    fn serialize<S: Serializer>(&self, serializer: S) -> Result<S::Ok, S::Error> {
        use serde::ser::SerializeMap;
        let mut map = serializer.serialize_map(Some(PARAMETER_COUNT))?;
        for (name, value) in names().iter().zip(self.values.iter()) {
            map.serialize_entry(name, value)?;
        }
        map.end()
    }
}

impl<'de> Deserialize<'de> for ControllerParams {
    /// Strict, as [`ControllerParams::from_json_str`].
    fn deserialize<D: Deserializer<'de>>(deserializer: D) -> Result<Self, D::Error> {
        let object = serde_json::Map::<String, serde_json::Value>::deserialize(deserializer)?;
        Self::from_json_object(&object).map_err(serde::de::Error::custom)
    }
}

/// Gait phase (rad) of a point of the gait cycle given in percent (0 % = heel strike).
pub const fn cycle_percent_to_phase(percent: f64) -> f64 {
    percent * TAU / 100.0
}

/// Degrees to radians.
pub const fn degrees(angle: f64) -> f64 {
    angle * PI / 180.0
}

const fn knot_block(knots: [(f64, f64); 4]) -> [f64; 8] {
    [
        knots[0].0, knots[1].0, knots[2].0, knots[3].0, knots[0].1, knots[1].1, knots[2].1,
        knots[3].1,
    ]
}

const fn concat(blocks: [[f64; 8]; 9]) -> [f64; PARAMETER_COUNT] {
    let mut out = [0.0; PARAMETER_COUNT];
    let mut i = 0;
    while i < PARAMETER_COUNT {
        out[i] = blocks[i / 8][i % 8];
        i += 1;
    }
    out
}

const fn pct(percent: f64) -> f64 {
    cycle_percent_to_phase(percent)
}

/// Reference-angle knots of the default pattern: for each joint, the 4 samples of Winter's
/// normative gait cycle (`winter2009_gait_cycle.csv`, in this model's conventions: hip
/// flexion +, knee flexion −, ankle dorsiflexion +) whose periodic pchip reproduces the
/// 50 samples of the cycle with least squared error, found by exhaustive search
/// ([`crate::normative::NormativeGait::best_fit_knots`]; a test recomputes them from the CSV).
///
/// Written as (gait-cycle %, CSV angle in degrees), converted by [`cycle_percent_to_phase`]
/// and [`degrees`]; the knee's CSV column is flexion, hence the sign flip. RMS errors of the
/// resulting curves against the 50 samples: hip 0.80°, knee 1.39°, ankle 1.93°.
pub const DEFAULT_THETA_REF_KNOTS: [[(f64, f64); 4]; 3] = [
    [
        (pct(6.0), degrees(11.33)),
        (pct(54.0), degrees(-6.19)),
        (pct(56.0), degrees(-5.85)),
        (pct(80.0), degrees(21.86)),
    ],
    [
        (pct(10.0), knee_flexion(14.54)),
        (pct(42.0), knee_flexion(7.64)),
        (pct(72.0), knee_flexion(59.79)),
        (pct(98.0), knee_flexion(-0.85)),
    ],
    [
        (pct(2.0), degrees(-3.92)),
        (pct(46.0), degrees(7.73)),
        (pct(62.0), degrees(-24.43)),
        (pct(94.0), degrees(2.90)),
    ],
];

/// Knee angle (rad) of a knee flexion given in degrees (the model's knee is negative in flexion).
const fn knee_flexion(flexion_degrees: f64) -> f64 {
    -degrees(flexion_degrees)
}

/// Stiffness knots of the default pattern (N·m/rad), per joint: stiffer around heel strike
/// and in stance (0-30 %), softer from toe-off through swing (60 %), stiffening again for
/// the next heel strike (85 %): the pattern the report expected (its Section 3.2.3).
pub const DEFAULT_STIFFNESS_KNOTS: [[(f64, f64); 4]; 3] = [
    [
        (pct(0.0), 120.0),
        (pct(30.0), 100.0),
        (pct(60.0), 60.0),
        (pct(85.0), 100.0),
    ],
    [
        (pct(0.0), 150.0),
        (pct(30.0), 100.0),
        (pct(60.0), 40.0),
        (pct(85.0), 80.0),
    ],
    [
        (pct(0.0), 120.0),
        (pct(30.0), 150.0),
        (pct(60.0), 50.0),
        (pct(85.0), 80.0),
    ],
];

/// Damping knots of the default pattern (N·m·s/rad), at the same phases as the stiffness.
pub const DEFAULT_DAMPING_KNOTS: [[(f64, f64); 4]; 3] = [
    [
        (pct(0.0), 5.0),
        (pct(30.0), 4.0),
        (pct(60.0), 3.0),
        (pct(85.0), 5.0),
    ],
    [
        (pct(0.0), 6.0),
        (pct(30.0), 4.0),
        (pct(60.0), 2.0),
        (pct(85.0), 5.0),
    ],
    [
        (pct(0.0), 4.0),
        (pct(30.0), 4.0),
        (pct(60.0), 2.0),
        (pct(85.0), 3.0),
    ],
];

/// The default flat vector, assembled from the three tables above.
pub const DEFAULT_VALUES: [f64; PARAMETER_COUNT] = concat([
    knot_block(DEFAULT_THETA_REF_KNOTS[0]),
    knot_block(DEFAULT_STIFFNESS_KNOTS[0]),
    knot_block(DEFAULT_DAMPING_KNOTS[0]),
    knot_block(DEFAULT_THETA_REF_KNOTS[1]),
    knot_block(DEFAULT_STIFFNESS_KNOTS[1]),
    knot_block(DEFAULT_DAMPING_KNOTS[1]),
    knot_block(DEFAULT_THETA_REF_KNOTS[2]),
    knot_block(DEFAULT_STIFFNESS_KNOTS[2]),
    knot_block(DEFAULT_DAMPING_KNOTS[2]),
]);

#[cfg(test)]
mod tests {
    use super::*;
    use crate::normative::NormativeGait;

    #[test]
    fn names_follow_the_documented_flat_order() {
        let names = names();
        assert_eq!(names.len(), PARAMETER_COUNT);
        assert_eq!(names[0], "hip.theta_ref.phase[1]");
        assert_eq!(names[4], "hip.theta_ref.value[1]");
        assert_eq!(names[11], "hip.stiffness.phase[4]");
        assert_eq!(names[23], "hip.damping.value[4]");
        assert_eq!(names[24], "knee.theta_ref.phase[1]");
        assert_eq!(names[71], "ankle.damping.value[4]");
        let unique: std::collections::HashSet<&String> = names.iter().collect();
        assert_eq!(unique.len(), PARAMETER_COUNT);
        for (i, name) in names.iter().enumerate() {
            assert_eq!(ParameterId::from_index(i).map(ParameterId::index), Some(i));
            assert_eq!(index_of(name), Some(i));
        }
    }

    #[test]
    fn bounds_match_table_1_and_the_gain_limits() {
        let b = bounds();
        assert_eq!(b[0], (0.0, TAU));
        assert_eq!(b[4], (-0.38, 0.74));
        assert_eq!(
            b[index_of("knee.theta_ref.value[3]").unwrap()],
            (-1.21, 0.10)
        );
        assert_eq!(
            b[index_of("ankle.theta_ref.value[1]").unwrap()],
            (-0.84, 0.39)
        );
        assert_eq!(
            b[index_of("knee.stiffness.value[2]").unwrap()],
            (0.0, 400.0)
        );
        assert_eq!(b[index_of("ankle.damping.value[4]").unwrap()], (0.0, 40.0));
        assert_eq!(b[index_of("ankle.damping.phase[4]").unwrap()], (0.0, TAU));
    }

    #[test]
    fn defaults_are_valid_and_gait_like() {
        let params = ControllerParams::default();
        params.validate().unwrap();
        for joint in Joint::ALL {
            for (_, k) in params.knots(joint, Curve::Stiffness) {
                assert!((40.0..=150.0).contains(&k));
            }
            for (_, b) in params.knots(joint, Curve::Damping) {
                assert!((2.0..=8.0).contains(&b));
            }
        }
        // Knee flexes most in swing: its smallest (most flexed) reference knot is below −0.9 rad.
        let knee_min = params
            .knots(Joint::Knee, Curve::ThetaRef)
            .iter()
            .map(|k| k.1)
            .fold(f64::INFINITY, f64::min);
        assert!(knee_min < -0.9, "{knee_min}");
    }

    #[test]
    fn default_reference_knots_are_the_best_fit_to_the_csv() {
        let gait = NormativeGait::winter2009().unwrap();
        for joint in Joint::ALL {
            let fitted = gait.best_fit_knots(joint).unwrap();
            assert_eq!(
                fitted,
                DEFAULT_THETA_REF_KNOTS[joint.index()],
                "{joint:?}: the CSV fit moved, update DEFAULT_THETA_REF_KNOTS"
            );
        }
    }

    #[test]
    fn default_reference_knots_are_samples_of_the_csv() {
        // The fast half of the drift check (also in debug): every default knot is a sample of
        // the normative curve, at its phase, in model conventions.
        let gait = NormativeGait::winter2009().unwrap();
        for joint in Joint::ALL {
            for (phase, value) in DEFAULT_THETA_REF_KNOTS[joint.index()] {
                let sample = gait.samples(joint).find(|s| s.0 == phase);
                assert_eq!(sample, Some((phase, value)), "{joint:?} knot at {phase}");
            }
        }
    }

    #[test]
    fn default_reference_curves_reproduce_the_normative_gait() {
        let gait = NormativeGait::winter2009().unwrap();
        let params = ControllerParams::default();
        for (joint, max_rms_degrees) in [(Joint::Hip, 0.9), (Joint::Knee, 1.5), (Joint::Ankle, 2.0)]
        {
            let knots = params.knots(joint, Curve::ThetaRef);
            let curve = crate::pchip::PeriodicPchip::new(&knots, TAU, crate::MIN_KNOT_GAP).unwrap();
            let rms = gait.rms_error(joint, &curve).to_degrees();
            assert!(rms < max_rms_degrees, "{joint:?}: RMS {rms}°");
        }
    }

    #[test]
    fn json_round_trip_is_exact() {
        let mut params = ControllerParams::default();
        params
            .set("knee.stiffness.value[2]", 123.456789012345)
            .unwrap();
        let json = params.to_json_string_pretty().unwrap();
        assert!(json.find("hip.theta_ref.phase[1]") < json.find("ankle.damping.value[4]"));
        let back = ControllerParams::from_json_str(&json).unwrap();
        assert_eq!(back, params);
        let via_serde: ControllerParams = serde_json::from_str(&json).unwrap();
        assert_eq!(via_serde, params);
    }

    #[test]
    fn json_errors_name_the_key() {
        let full: serde_json::Value = serde_json::to_value(ControllerParams::default()).unwrap();
        let with = |edit: &dyn Fn(&mut serde_json::Map<String, serde_json::Value>)| {
            let mut object = full.as_object().unwrap().clone();
            edit(&mut object);
            ControllerParams::from_json_str(&serde_json::Value::Object(object).to_string())
        };
        let err = with(&|o| {
            o.insert("hip.theta_ref.phase[5]".into(), 1.0.into());
        })
        .unwrap_err();
        assert!(
            matches!(&err, ParamError::Unknown(n) if n == "hip.theta_ref.phase[5]"),
            "{err}"
        );
        let err = with(&|o| {
            o.remove("knee.damping.value[3]");
        })
        .unwrap_err();
        assert!(
            matches!(&err, ParamError::Missing(n) if n == "knee.damping.value[3]"),
            "{err}"
        );
        let err = with(&|o| {
            o.insert("ankle.stiffness.value[1]".into(), (-1.0).into());
        })
        .unwrap_err();
        assert!(
            matches!(&err, ParamError::OutOfBounds { name, .. } if name == "ankle.stiffness.value[1]"),
            "{err}"
        );
        let err = with(&|o| {
            o.insert("hip.damping.phase[2]".into(), serde_json::Value::Null);
        })
        .unwrap_err();
        assert!(
            matches!(&err, ParamError::NotANumber(n) if n == "hip.damping.phase[2]"),
            "{err}"
        );
        // JSON has no NaN literal: a NaN in a file is a syntax error.
        let mut object = full.as_object().unwrap().clone();
        object.insert("hip.theta_ref.phase[1]".into(), "__nan__".into());
        let nan = serde_json::Value::Object(object)
            .to_string()
            .replace("\"__nan__\"", "NaN");
        assert!(nan.contains(":NaN"));
        assert!(matches!(
            ControllerParams::from_json_str(&nan),
            Err(ParamError::Json(_))
        ));
        let serde_err = serde_json::from_str::<ControllerParams>("{\"bogus\": 1}").unwrap_err();
        assert!(serde_err.to_string().contains("bogus"), "{serde_err}");
    }

    #[test]
    fn partial_update_keeps_other_values_and_is_atomic() {
        let mut params = ControllerParams::default();
        params
            .update_from_json_str(r#"{"hip.stiffness.value[1]": 42.0}"#)
            .unwrap();
        assert_eq!(params.get("hip.stiffness.value[1]"), Some(42.0));
        assert_eq!(
            params.get("knee.stiffness.value[1]"),
            ControllerParams::default().get("knee.stiffness.value[1]")
        );
        let before = params.clone();
        let err = params.update_from_json_str(
            r#"{"hip.stiffness.value[2]": 1.0, "hip.stiffness.value[3]": 1e9}"#,
        );
        assert!(err.is_err());
        assert_eq!(params, before);
    }

    #[test]
    fn flat_vector_checks_length_and_values() {
        assert!(matches!(
            ControllerParams::from_flat(&[0.0; 71]),
            Err(ParamError::WrongLength(71))
        ));
        let mut flat = DEFAULT_VALUES;
        flat[30] = f64::NAN;
        let err = ControllerParams::from_flat(&flat).unwrap_err();
        assert!(
            matches!(&err, ParamError::NotFinite { name, .. } if *name == names()[30]),
            "{err}"
        );
        let params = ControllerParams::from_flat(&DEFAULT_VALUES).unwrap();
        assert_eq!(params.as_flat(), &DEFAULT_VALUES);
    }
}
