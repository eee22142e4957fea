//! Battery files: the disturbances of a robustness scan (a grid per kind) and of a robust
//! optimisation (a list of cases), in TOML:
//!
//! ```toml
//! # orchestrator robustness --battery battery.toml: each kind scanned from easy to hard
//! [scan.push-forward]
//! grid = [5, 10, 15, 20]          # N·s
//! phases = [0.0, 0.25, 0.5, 0.75] # fractions of the stride (pushes only)
//! [scan.step-down]
//! grid = [1, 2, 3, 4, 5]          # cm
//! [scan.friction]
//! grid = [0.6, 0.4, 0.3, 0.2]     # μ: from high to low
//!
//! # orchestrator optimize --robust battery.toml: each candidate also meets these
//! combine = "survive"             # (default) the nominal score while every case is survived;
//!                                 # "worst" or "mean": of the nominal run's and the cases' scores
//! [[case]]
//! kind = "push-forward"
//! magnitude = 15
//! phase = 0.25
//! [[case]]
//! kind = "step-down"
//! magnitude = 3
//! ```
//!
//! Kinds: see [`DisturbanceKind`]. Everything is checked before anything runs: unknown kinds
//! (with the closest name), empty or unsorted grids, magnitudes the body cannot take.

use std::collections::BTreeMap;
use std::path::{Path, PathBuf};

use serde::{Deserialize, Serialize};

use crate::error::{closest_name, Error};
use crate::walking::disturbance::{Disturbance, DisturbanceKind};

/// The stride phases at which a push is tried by default: four, a quarter apart.
pub const DEFAULT_PHASES: [f64; 4] = [0.0, 0.25, 0.5, 0.75];

/// How a robust optimisation combines the nominal run's score with its cases' scores.
#[derive(Debug, Clone, Copy, Default, PartialEq, Eq, Serialize, Deserialize)]
#[serde(rename_all = "kebab-case")]
pub enum Combine {
    /// The nominal run's score, as long as every case is survived; a case not survived scores
    /// as a fall (the worst of those counts). The gait is tuned on its nominal run under the
    /// constraint that it survive the cases: a slower walk up a ramp or under a load is no
    /// worse a gait.
    #[default]
    Survive,
    /// The worst score of the nominal run and the cases, each by the objective's fitness (on a
    /// ramp or under a load the speed penalty counts, too).
    Worst,
    /// The mean score over the nominal run and the cases.
    Mean,
}

/// One kind's scan: magnitudes from easy to hard, and for pushes the phases.
#[derive(Debug, Clone, PartialEq, Serialize, Deserialize)]
#[serde(deny_unknown_fields)]
pub struct Scan {
    pub grid: Vec<f64>,
    #[serde(default, skip_serializing_if = "Option::is_none")]
    pub phases: Option<Vec<f64>>,
}

impl Scan {
    /// The phases this scan runs `kind` at: its own or [`DEFAULT_PHASES`] for a push, one
    /// `None` for the other kinds.
    pub fn phases(&self, kind: DisturbanceKind) -> Vec<Option<f64>> {
        match (&self.phases, kind.is_push()) {
            (Some(phases), true) => phases.iter().copied().map(Some).collect(),
            (None, true) => DEFAULT_PHASES.iter().copied().map(Some).collect(),
            (_, false) => vec![None],
        }
    }
}

/// The file as written.
#[derive(Debug, Clone, Default, Deserialize)]
#[serde(deny_unknown_fields)]
struct BatteryFile {
    #[serde(default)]
    scan: BTreeMap<String, Scan>,
    #[serde(default)]
    combine: Combine,
    #[serde(default)]
    case: Vec<Disturbance>,
}

/// A checked battery.
#[derive(Debug, Clone, PartialEq)]
pub struct Battery {
    /// The scans, in [`DisturbanceKind::ALL`] order.
    pub scans: Vec<(DisturbanceKind, Scan)>,
    pub combine: Combine,
    pub cases: Vec<Disturbance>,
}

/// The robust optimisation's disturbances, as recorded in a run's `config.json`.
#[derive(Debug, Clone, PartialEq, Serialize, Deserialize)]
pub struct RobustSettings {
    pub combine: Combine,
    pub cases: Vec<Disturbance>,
}

impl Battery {
    /// The standard battery: every kind on a grid from small to large (pushes at
    /// [`DEFAULT_PHASES`]).
    pub fn standard() -> Self {
        let range = |from: f64, step: f64, count: usize| (0..count).map(|i| from + step * i as f64).collect::<Vec<_>>();
        let scan = |kind: DisturbanceKind| -> Scan {
            let grid = match kind {
                // 5-150 N·s: up to 2 m/s of the 75 kg body's momentum.
                DisturbanceKind::PushForward | DisturbanceKind::PushBackward => {
                    [range(5.0, 5.0, 10), range(60.0, 10.0, 10)].concat()
                }
                // Up to a stair's 20 cm, then to 30 cm (the body allows ±thigh.length, 44 cm).
                DisturbanceKind::StepUp | DisturbanceKind::StepDown => [range(1.0, 1.0, 20), range(22.0, 2.0, 5)].concat(),
                // Up to the body's limit, 0.35 rad = 20.05°.
                DisturbanceKind::SlopeUp | DisturbanceKind::SlopeDown => range(1.0, 1.0, 20),
                DisturbanceKind::Payload => range(5.0, 5.0, 12),
                // The floor's μ is 2 (contact.friction); a wet floor is about 0.1-0.3, ice 0.02-0.05.
                DisturbanceKind::Friction => vec![1.0, 0.8, 0.6, 0.5, 0.4, 0.3, 0.25, 0.2, 0.15, 0.1, 0.07, 0.05, 0.03, 0.02],
            };
            Scan {
                grid,
                phases: kind.is_push().then(|| DEFAULT_PHASES.to_vec()),
            }
        };
        Battery {
            scans: DisturbanceKind::ALL.into_iter().map(|k| (k, scan(k))).collect(),
            combine: Combine::Worst,
            cases: Vec::new(),
        }
    }

    /// Reads and checks a battery file.
    pub fn from_file(path: &Path) -> Result<Self, Error> {
        let text = std::fs::read_to_string(path).map_err(|e| Error::io(format!("reading battery {}", path.display()), e))?;
        Self::parse(&text, path)
    }

    /// Parses and checks battery text (`path` names it in errors).
    pub fn parse(text: &str, path: &Path) -> Result<Self, Error> {
        let error = |message: String| Error::Battery {
            path: PathBuf::from(path),
            message,
        };
        let file: BatteryFile = toml::from_str(text).map_err(|e| error(e.to_string()))?;
        let mut scans = Vec::with_capacity(file.scan.len());
        for (name, scan) in file.scan {
            let kind = DisturbanceKind::from_name(&name).ok_or_else(|| {
                let hint = closest_name(&name, DisturbanceKind::ALL.iter().map(|k| k.name()))
                    .map_or_else(String::new, |c| format!(" (did you mean {c}?)"));
                let kinds: Vec<&str> = DisturbanceKind::ALL.iter().map(|k| k.name()).collect();
                error(format!("unknown kind [scan.{name}]{hint}; the kinds are {}", kinds.join(", ")))
            })?;
            check_scan(kind, &scan).map_err(|m| error(format!("[scan.{name}]: {m}")))?;
            scans.push((kind, scan));
        }
        scans.sort_by_key(|(kind, _)| *kind);
        for (i, case) in file.case.iter().enumerate() {
            case.validate().map_err(|e| error(format!("[[case]] {}: {e}", i + 1)))?;
        }
        Ok(Battery {
            scans,
            combine: file.combine,
            cases: file.case,
        })
    }

    /// The robust optimisation's settings, or why this battery has none.
    pub fn robust_settings(&self, path: &Path) -> Result<RobustSettings, Error> {
        if self.cases.is_empty() {
            return Err(Error::Battery {
                path: path.to_owned(),
                message: "no [[case]]: a robust optimisation needs the disturbances each candidate must meet".into(),
            });
        }
        Ok(RobustSettings {
            combine: self.combine,
            cases: self.cases.clone(),
        })
    }
}

/// A scan's grid: not empty, every value a disturbance the body can take, strictly from easy
/// to hard; phases (pushes only) in [0, 1), not empty, no repeats.
fn check_scan(kind: DisturbanceKind, scan: &Scan) -> Result<(), String> {
    if scan.grid.is_empty() {
        return Err("the grid is empty".into());
    }
    match (&scan.phases, kind.is_push()) {
        (Some(phases), true) if phases.is_empty() => return Err("phases is empty".into()),
        (Some(_), false) => return Err("only pushes have phases".into()),
        _ => {}
    }
    let phases = scan.phases(kind);
    for (i, p) in phases.iter().enumerate() {
        if let Some(p) = p.filter(|p| phases[..i].contains(&Some(*p))) {
            return Err(format!("phase {p} is given twice"));
        }
    }
    for &magnitude in &scan.grid {
        for &phase in &phases {
            Disturbance { kind, magnitude, phase }
                .validate()
                .map_err(|e| format!("{magnitude} {}: {}", kind.unit(), e.message))?;
        }
    }
    let easy_to_hard = scan.grid.windows(2).all(|w| if kind.larger_is_harder() { w[0] < w[1] } else { w[0] > w[1] });
    if !easy_to_hard {
        return Err(format!(
            "the grid must go from easy to hard without repeats: {} (got {:?})",
            if kind.larger_is_harder() { "increasing" } else { "decreasing (lower friction is harder)" },
            scan.grid
        ));
    }
    Ok(())
}

#[cfg(test)]
mod tests {
    use super::*;

    fn parse(text: &str) -> Result<Battery, String> {
        Battery::parse(text, Path::new("b.toml")).map_err(|e| e.to_string())
    }

    #[test]
    fn the_standard_battery_scans_every_kind_with_valid_grids() {
        let battery = Battery::standard();
        assert_eq!(battery.scans.len(), DisturbanceKind::ALL.len());
        for (kind, scan) in &battery.scans {
            check_scan(*kind, scan).unwrap_or_else(|e| panic!("{kind}: {e}"));
        }
    }

    #[test]
    fn a_file_is_read_with_its_cases_and_scans() {
        let battery = parse(
            "combine = \"mean\"\n[scan.friction]\ngrid = [0.5, 0.2]\n[scan.push-forward]\ngrid = [5, 10]\nphases = [0.5]\n[[case]]\nkind = \"step-down\"\nmagnitude = 3\n",
        )
        .expect("valid");
        assert_eq!(battery.combine, Combine::Mean);
        assert_eq!(battery.scans[0].0, DisturbanceKind::PushForward, "sorted by kind");
        assert_eq!(battery.cases.len(), 1);
        assert!(battery.robust_settings(Path::new("b.toml")).is_ok());
        let no_cases = parse("[scan.payload]\ngrid = [5]\n").expect("valid");
        assert!(no_cases.robust_settings(Path::new("b.toml")).expect_err("no cases").to_string().contains("no [[case]]"));
    }

    #[test]
    fn bad_batteries_are_refused_naming_the_problem() {
        for (text, needle) in [
            ("[scan.push-foward]\ngrid = [5]\n", "unknown kind [scan.push-foward] (did you mean push-forward?)"),
            ("[scan.payload]\ngrid = []\n", "the grid is empty"),
            ("[scan.payload]\ngrid = [10, 5]\n", "increasing"),
            ("[scan.friction]\ngrid = [0.2, 0.5]\n", "decreasing"),
            ("[scan.slope-up]\ngrid = [5, 30]\n", "30 deg"),
            ("[scan.step-up]\ngrid = [5]\nphases = [0.5]\n", "only pushes"),
            ("[scan.push-backward]\ngrid = [5]\nphases = []\n", "phases is empty"),
            ("[scan.push-backward]\ngrid = [5]\nphases = [1.5]\n", "[0, 1)"),
            ("[[case]]\nkind = \"push-forward\"\nmagnitude = 5\n", "needs a phase"),
            ("[[case]]\nkind = \"earthquake\"\nmagnitude = 5\n", "unknown variant"),
            ("grid = [1]\n", "unknown field"),
        ] {
            let message = parse(text).expect_err(text);
            assert!(message.contains(needle), "{text}: {message}");
        }
    }
}
