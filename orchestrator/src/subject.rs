//! Subjects: who walks in the exoskeleton, and which exoskeleton (#22). A subject file
//! (`--subject subject.toml` for `simulate`, `scenario`, `optimize` and `robustness`):
//!
//! ```toml
//! height = 1.55           # m: the body's subject.height (segments from Winter's proportions)
//! mass = 50               # kg: subject.mass
//! exoskeleton = "indego"  # a preset of orchestrator/exo/ (indego, rewalk, ekso) or a path to one
//! exoskeleton_mass = 25   # kg: the preset's layout, every part's mass and inertia scaled to this total
//! [body]                  # any body parameter, over the derived and the preset's values
//! "exo.thigh.mass" = 3.5
//! ```
//!
//! Every key is optional; the result is a set of the body FMU's parameters, checked against the
//! body like any system file's, plus the standing start's pelvis height for this body.

use std::collections::BTreeMap;
use std::path::{Path, PathBuf};

use serde::{Deserialize, Serialize};

use crate::error::Error;

/// The exoskeleton presets shipped with the orchestrator (`orchestrator/exo/*.toml`), built in so
/// that they work outside the checkout.
pub const PRESETS: [(&str, &str); 3] = [
    ("indego", include_str!("../exo/indego.toml")),
    ("rewalk", include_str!("../exo/rewalk.toml")),
    ("ekso", include_str!("../exo/ekso.toml")),
];

/// A subject file, as written.
#[derive(Debug, Clone, Default, PartialEq, Deserialize)]
#[serde(deny_unknown_fields)]
struct SubjectFile {
    height: Option<f64>,
    mass: Option<f64>,
    exoskeleton: Option<String>,
    exoskeleton_mass: Option<f64>,
    #[serde(default)]
    body: BTreeMap<String, f64>,
}

/// An exoskeleton preset file.
#[derive(Debug, Clone, PartialEq, Deserialize)]
#[serde(deny_unknown_fields)]
struct PresetFile {
    name: String,
    total_mass: f64,
    body: BTreeMap<String, f64>,
}

/// A subject, resolved: the body parameters it sets, in a fixed order. Recorded in a run
/// directory's `config.json` (`ObjectiveSettings::subject`).
#[derive(Debug, Clone, PartialEq, Serialize, Deserialize)]
pub struct Subject {
    /// Where it came from (for messages and the record).
    pub source: String,
    /// The exoskeleton preset's name, if any.
    #[serde(default, skip_serializing_if = "Option::is_none")]
    pub exoskeleton: Option<String>,
    /// Body parameters by FMI name: `subject.height`, `subject.mass`, the preset's and the
    /// file's `[body]` values (later ones win).
    pub body: BTreeMap<String, f64>,
}

impl Subject {
    /// Reads a subject file; a relative preset path is relative to the file.
    pub fn from_file(path: &Path) -> Result<Self, Error> {
        let text = std::fs::read_to_string(path).map_err(|e| Error::io(format!("reading subject {}", path.display()), e))?;
        Self::parse(&text, path)
    }

    /// Parses subject text; `path` names it in messages and anchors a relative preset path.
    pub fn parse(text: &str, path: &Path) -> Result<Self, Error> {
        let bad = |message: String| Error::Subject {
            path: path.to_owned(),
            message,
        };
        let file: SubjectFile = toml::from_str(text).map_err(|e| bad(e.to_string()))?;
        let mut body = BTreeMap::new();
        for (key, value) in [("subject.height", file.height), ("subject.mass", file.mass)] {
            if let Some(value) = value {
                // The body checks the range the proportions hold for; here only what is no number.
                if !(value.is_finite() && value > 0.0) {
                    return Err(bad(format!("{key} = {value}: must be a positive number")));
                }
                body.insert(key.to_owned(), value);
            }
        }
        let exoskeleton = match (&file.exoskeleton, file.exoskeleton_mass) {
            (None, None) => None,
            (None, Some(total)) => {
                return Err(bad(format!(
                    "exoskeleton_mass = {total} needs an exoskeleton (a preset) whose layout it scales"
                )))
            }
            (Some(name), total) => {
                let mut preset = preset(name, path.parent().unwrap_or(Path::new("."))).map_err(bad)?;
                if let Some(total) = total {
                    if !(total.is_finite() && total > 0.0) {
                        return Err(bad(format!("exoskeleton_mass = {total}: must be a positive number (kg)")));
                    }
                    preset = preset.scaled_to(total);
                }
                body.extend(preset.body);
                Some(preset.name)
            }
        };
        for (key, value) in file.body {
            if !value.is_finite() {
                return Err(bad(format!("[body] {key} = {value}: not a finite number")));
            }
            body.insert(key, value);
        }
        let subject = Subject {
            source: path.display().to_string(),
            exoskeleton,
            body,
        };
        // The body's own checks of the segments and exoskeleton parts this subject gives, now
        // rather than when a run initialises the body.
        if let Some(params) = subject.body_params().map_err(bad)? {
            params.validate().map_err(|e| bad(e.to_string()))?;
        }
        Ok(subject)
    }

    /// Sets this subject's body parameters on `description`'s body: the walking system's
    /// `[walking] body`, else the instance named `body`.
    pub fn apply(&self, description: &mut crate::system::SystemDescription) -> Result<(), Error> {
        let name = description.walking.as_ref().map_or_else(|| "body".to_owned(), |w| w.body.clone());
        let body = description.fmu.get_mut(&name).ok_or_else(|| Error::Subject {
            path: PathBuf::from(&self.source),
            message: format!("the system has no body instance {name:?} to apply the subject to"),
        })?;
        for (key, value) in self.body_values() {
            body.parameters.insert(key, value);
        }
        // The walking system starts standing: its pelvis height follows this subject's legs.
        if description.walking.is_some() && !self.body.contains_key("pelvis.y0") {
            if let Some(params) = self.body_params().map_err(|message| Error::Subject {
                path: PathBuf::from(&self.source),
                message,
            })? {
                let standing = fmu_body::scenario::standing_body(params);
                body.parameters
                    .insert("pelvis.y0".into(), toml::Value::Float(standing.q0[fmu_body::dof::PELVIS_Y]));
            }
        }
        Ok(())
    }

    /// The segments and exoskeleton parts of this subject as the body derives them
    /// (`subject.height`/`mass` through Winter's proportions, then every segment value and
    /// `exo.*` value the subject sets explicitly), or `None` when it changes none of them (the
    /// default body). Its standing depth carries the exoskeleton's weight too.
    pub fn body_params(&self) -> Result<Option<fmu_body::BodyParams>, String> {
        use fmu_body::subject::{Subject as Size, DERIVED_NAMES, REFERENCE_HEIGHT, REFERENCE_MASS};
        let sets = |name: &str| self.body.contains_key(name);
        let mut exo = fmu_body::exo::ExoParams::default();
        let mut sets_exo = false;
        for (p, part) in fmu_body::exo::PARTS.iter().enumerate() {
            for (f, field) in fmu_body::exo::FIELDS.iter().enumerate() {
                if let (Some(&value), Some(slot)) = (self.body.get(&format!("exo.{part}.{field}")), exo.value_mut(p, f)) {
                    *slot = value;
                    sets_exo = true;
                }
            }
        }
        if !(sets("subject.height") || sets("subject.mass") || sets_exo || DERIVED_NAMES.iter().any(|n| sets(n))) {
            return Ok(None);
        }
        let height = self.body.get("subject.height").copied().unwrap_or(REFERENCE_HEIGHT);
        let mass = self.body.get("subject.mass").copied().unwrap_or(REFERENCE_MASS);
        let mut derived = Size::new(height, mass).map_err(|e| e.to_string())?.derived();
        for (i, name) in DERIVED_NAMES.iter().enumerate() {
            if let (Some(&value), Some(field)) = (self.body.get(*name), derived.field(i)) {
                *field = value;
            }
        }
        Ok(Some(fmu_body::BodyParams {
            segments: derived.segments,
            passive: derived.passive,
            exo,
            ..fmu_body::BodyParams::default()
        }))
    }

    /// The body parameters as system-file values.
    pub fn body_values(&self) -> impl Iterator<Item = (String, toml::Value)> + '_ {
        self.body.iter().map(|(k, &v)| (k.clone(), toml::Value::Float(v)))
    }
}

impl PresetFile {
    /// The same layout at `total` kg: every part's mass and inertia times total / total_mass,
    /// its centres of mass kept (the same device, built heavier or lighter).
    fn scaled_to(mut self, total: f64) -> Self {
        let factor = total / self.total_mass;
        for (key, value) in self.body.iter_mut() {
            if key.ends_with(".mass") || key.ends_with(".inertia") {
                *value *= factor;
            }
        }
        self.name = format!("{} scaled to {total} kg", self.name);
        self.total_mass = total;
        self
    }
}

/// The preset `name` (built in) or the preset file at `name` (relative to `base`), checked:
/// its exoskeleton masses add up to its stated total.
fn preset(name: &str, base: &Path) -> Result<PresetFile, String> {
    let (text, source) = match PRESETS.iter().find(|(n, _)| *n == name) {
        Some((n, text)) => ((*text).to_owned(), format!("preset {n}")),
        None if name.ends_with(".toml") => {
            let path: PathBuf = base.join(name);
            let text = std::fs::read_to_string(&path).map_err(|e| format!("exoskeleton {}: {e}", path.display()))?;
            (text, path.display().to_string())
        }
        None => {
            let names: Vec<&str> = PRESETS.iter().map(|(n, _)| *n).collect();
            let hint = crate::error::closest_name(name, names.iter().copied()).map_or_else(String::new, |c| format!(" (did you mean {c}?)"));
            return Err(format!("unknown exoskeleton {name:?}{hint}: the presets are {} (or give a .toml file)", names.join(", ")));
        }
    };
    let preset: PresetFile = toml::from_str(&text).map_err(|e| format!("{source}: {e}"))?;
    for (key, value) in &preset.body {
        if !key.starts_with("exo.") || !value.is_finite() {
            return Err(format!("{source}: {key} = {value}: a preset sets finite exo.* values only"));
        }
    }
    // Both legs carry the thigh, shank and foot parts.
    let sum: f64 = preset
        .body
        .iter()
        .filter(|(k, _)| k.ends_with(".mass"))
        .map(|(k, v)| if k.starts_with("exo.pelvis") { *v } else { 2.0 * v })
        .sum();
    if (sum - preset.total_mass).abs() > 1e-9 * preset.total_mass.max(1.0) {
        return Err(format!("{source}: its masses add up to {sum} kg, not its total_mass {} kg", preset.total_mass));
    }
    Ok(preset)
}

#[cfg(test)]
mod tests {
    use super::*;

    fn parse(text: &str) -> Result<Subject, String> {
        Subject::parse(text, Path::new("s.toml")).map_err(|e| e.to_string())
    }

    #[test]
    fn every_preset_adds_up_to_its_published_total() {
        for (name, _) in PRESETS {
            let preset = preset(name, Path::new(".")).unwrap_or_else(|e| panic!("{e}"));
            assert!(preset.total_mass >= 12.0 && preset.total_mass <= 25.0, "{name}: {}", preset.total_mass);
        }
    }

    #[test]
    fn a_subject_sets_height_mass_preset_and_overrides_in_that_order() {
        let subject = parse("height = 1.55\nmass = 50\nexoskeleton = \"indego\"\n[body]\n\"exo.thigh.mass\" = 3.5\n").expect("valid");
        assert_eq!(subject.exoskeleton.as_deref(), Some("Indego"));
        assert_eq!(subject.body["subject.height"], 1.55);
        assert_eq!(subject.body["exo.pelvis.mass"], 3.0);
        assert_eq!(subject.body["exo.thigh.mass"], 3.5, "the file's [body] wins over the preset");
        assert!(parse("").expect("empty").body.is_empty());
    }

    #[test]
    fn an_exoskeleton_mass_scales_the_presets_layout() {
        let rewalk = parse("exoskeleton = \"rewalk\"\n").expect("valid");
        let heavy = parse("exoskeleton = \"rewalk\"\nexoskeleton_mass = 25\n").expect("valid");
        assert_eq!(heavy.exoskeleton.as_deref(), Some("ReWalk scaled to 25 kg"));
        let factor = 25.0 / 23.3;
        for (key, value) in &rewalk.body {
            let expected = if key.ends_with(".mass") || key.ends_with(".inertia") { value * factor } else { *value };
            assert!((heavy.body[key] - expected).abs() < 1e-12, "{key}: {} vs {expected}", heavy.body[key]);
        }
        let total: f64 = heavy.body.iter().filter(|(k, _)| k.ends_with(".mass")).map(|(k, v)| if k.starts_with("exo.pelvis") { *v } else { 2.0 * v }).sum();
        assert!((total - 25.0).abs() < 1e-9, "{total}");
    }

    #[test]
    fn a_subject_is_applied_to_the_walking_body() {
        let subject = parse("mass = 60\nexoskeleton = \"ekso\"\n").expect("valid");
        let mut description = crate::system::SystemDescription::default_walking(Path::new("unused"));
        subject.apply(&mut description).expect("applied");
        let body = &description.fmu["body"].parameters;
        assert_eq!(body["subject.mass"].as_float(), Some(60.0));
        assert_eq!(body["exo.foot.mass"].as_float(), Some(1.0));
        assert!(!description.fmu["controller"].parameters.contains_key("subject.mass"));
        description.walking.as_mut().expect("walking").body = "nobody".into();
        assert!(subject.apply(&mut description).expect_err("no such body").to_string().contains("\"nobody\""));
    }

    /// A taller subject stands with its pelvis higher by its longer legs; an exoskeleton alone
    /// sinks the feet by the extra contact depth its weight gives, k·δ³ = m·g/4.
    #[test]
    fn the_walking_start_stands_on_the_subjects_legs() {
        let standing = |text: &str| {
            let mut description = crate::system::SystemDescription::default_walking(Path::new("unused"));
            let default = description.fmu["body"].parameters["pelvis.y0"].as_float().expect("y0");
            parse(text).expect("valid").apply(&mut description).expect("applied");
            (default, description.fmu["body"].parameters["pelvis.y0"].as_float().expect("y0"))
        };
        let (default, same) = standing("height = 1.8\nmass = 75\n");
        assert_eq!(same.to_bits(), default.to_bits(), "the default subject stands as before, bit for bit");
        let (_, exo_only) = standing("exoskeleton = \"indego\"\n");
        let p = fmu_body::BodyParams::default();
        let depth = |extra: f64| (p.gravity * (75.0 + extra) / 4.0 / p.contact.stiffness).cbrt();
        let sink = depth(12.0) - depth(0.0);
        assert!(sink > 1e-5 && sink < 1e-3, "a fraction of a millimetre: {sink}");
        assert!((default - exo_only - sink).abs() < 1e-12, "{exo_only} vs {default} - {sink}");
        let (_, tall) = standing("height = 1.98\n");
        // Same mass, same contact depth: the legs and the heel below the ankle 10 % longer.
        let s = fmu_body::BodyParams::default().segments;
        let rise = 0.1 * ((s.thigh.length + s.shank.length) * 0.06_f64.cos() - s.foot.heel_y);
        assert!((tall - default - rise).abs() < 1e-12, "{tall} vs {default} + {rise}");
    }

    #[test]
    fn bad_subjects_are_refused_naming_the_value() {
        for (text, needle) in [
            ("height = -1.7\n", "subject.height = -1.7"),
            ("mass = 0\n", "subject.mass = 0"),
            ("exoskeleton = \"rewolk\"\n", "unknown exoskeleton \"rewolk\" (did you mean rewalk?)"),
            ("exoskeleton = \"missing.toml\"\n", "missing.toml"),
            ("weight = 70\n", "unknown field"),
            ("exoskeleton_mass = 25\n", "exoskeleton_mass = 25 needs an exoskeleton"),
            ("[body]\n\"exo.shank.mass\" = -2\n", "exo.shank.mass"),
            ("height = 1.2\n", "subject.height"),
            ("exoskeleton = \"ekso\"\nexoskeleton_mass = -3\n", "exoskeleton_mass = -3: must be a positive number"),
        ] {
            let message = parse(text).expect_err(text);
            assert!(message.contains(needle), "{text}: {message}");
        }
    }
}
