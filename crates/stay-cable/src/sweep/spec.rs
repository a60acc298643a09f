//! The description of a sweep grid, as written in TOML:
//!
//! ```toml
//! cable = "light"                        # "light", "heavy" (Section 3) or "scenario"
//! structural_damping_scale = [1.0, 2.0]  # factors on c_x and c_y (default [1.0])
//! wind_speed_mps = { start = 5.0, stop = 16.0, count = 221 }
//! characteristic_radius_m = { start = 0.0, stop = 0.08, count = 81 }   # default [0.0]
//! phi0_deg = "equilibrium"               # phi0(U) from the rule (default), or an axis
//! ```
//!
//! Every axis is a list of values or `{ start, stop, count }` (evenly spaced, both ends
//! included).

use serde::{Deserialize, Serialize};

use cable_linear::CableParams;

use crate::error::{Result, StayCableError};
use crate::grid::linspace;

/// The most values one axis may have (80 MB of f64; a sweep of this many speeds is already far
/// finer than any stability map needs). Larger `count`s are refused before anything is allocated.
pub const MAX_AXIS_VALUES: usize = 10_000_000;

/// One axis of the grid.
#[derive(Debug, Clone, PartialEq, Serialize, Deserialize)]
#[serde(untagged)]
pub enum Axis {
    /// These values, in this order.
    Values(Vec<f64>),
    /// `count` evenly spaced values from `start` to `stop`, both included.
    Range {
        /// First value.
        start: f64,
        /// Last value.
        stop: f64,
        /// How many.
        count: usize,
    },
}

impl Axis {
    /// The values of the axis.
    ///
    /// # Errors
    /// [`StayCableError::Sweep`] naming `key` for an empty axis, a non-finite value or more
    /// than [`MAX_AXIS_VALUES`] values.
    pub fn values(&self, key: &str) -> Result<Vec<f64>> {
        let values = match self {
            Self::Values(v) => v.clone(),
            Self::Range { start, stop, count } => {
                for v in [*start, *stop] {
                    if !v.is_finite() {
                        return Err(sweep_error(key, SweepProblem::NotFinite { value: v }));
                    }
                }
                if *count > MAX_AXIS_VALUES {
                    return Err(sweep_error(
                        key,
                        SweepProblem::TooManyValues {
                            count: *count,
                            bytes: *count as u128 * size_of::<f64>() as u128,
                            max: MAX_AXIS_VALUES,
                        },
                    ));
                }
                linspace(*start, *stop, *count)
            }
        };
        if values.is_empty() {
            return Err(sweep_error(key, SweepProblem::Empty));
        }
        if let Some(&value) = values.iter().find(|v| !v.is_finite()) {
            return Err(sweep_error(key, SweepProblem::NotFinite { value }));
        }
        Ok(values)
    }
}

/// Where the cable of a sweep comes from.
#[derive(Debug, Clone, Copy, PartialEq, Eq, Serialize, Deserialize)]
#[serde(rename_all = "snake_case")]
pub enum CableChoice {
    /// [`CableParams::light`].
    Light,
    /// [`CableParams::heavy`].
    Heavy,
    /// The cable of the scenario the grid is built on.
    Scenario,
}

impl CableChoice {
    /// The cable parameters: a preset, or `scenario`'s.
    pub fn params(self, scenario: &CableParams) -> CableParams {
        match self {
            Self::Light => CableParams::light(),
            Self::Heavy => CableParams::heavy(),
            Self::Scenario => *scenario,
        }
    }
}

/// The phi0 of the grid's points.
#[derive(Debug, Clone, PartialEq, Serialize, Deserialize)]
#[serde(try_from = "Phi0Repr", into = "Phi0Repr")]
pub enum Phi0Axis {
    /// phi0(U) from the scenario's rule; speeds without an equilibrium are kept as
    /// `no_equilibrium` rows.
    Equilibrium,
    /// An axis of phi0 values, degrees.
    Values(Axis),
}

#[derive(Serialize, Deserialize)]
#[serde(untagged)]
enum Phi0Repr {
    Word(String),
    Axis(Axis),
}

impl TryFrom<Phi0Repr> for Phi0Axis {
    type Error = SweepProblem;

    fn try_from(repr: Phi0Repr) -> std::result::Result<Self, SweepProblem> {
        match repr {
            Phi0Repr::Word(word) if word == "equilibrium" => Ok(Self::Equilibrium),
            Phi0Repr::Word(word) => Err(SweepProblem::UnknownWord {
                word,
                expected: "\"equilibrium\" or an axis of angles in degrees",
            }),
            Phi0Repr::Axis(axis) => Ok(Self::Values(axis)),
        }
    }
}

impl From<Phi0Axis> for Phi0Repr {
    fn from(axis: Phi0Axis) -> Self {
        match axis {
            Phi0Axis::Equilibrium => Self::Word("equilibrium".into()),
            Phi0Axis::Values(axis) => Self::Axis(axis),
        }
    }
}

fn default_scale() -> Axis {
    Axis::Values(vec![1.0])
}

fn default_radius() -> Axis {
    Axis::Values(vec![0.0])
}

fn default_phi0() -> Phi0Axis {
    Phi0Axis::Equilibrium
}

/// A sweep grid as described in TOML (see the module docs).
#[derive(Debug, Clone, PartialEq, Serialize, Deserialize)]
#[serde(deny_unknown_fields)]
pub struct SweepSpec {
    /// The cable.
    pub cable: CableChoice,
    /// Factors s on c_x and c_y.
    #[serde(default = "default_scale")]
    pub structural_damping_scale: Axis,
    /// U, m/s.
    pub wind_speed_mps: Axis,
    /// R_c, m.
    #[serde(default = "default_radius")]
    pub characteristic_radius_m: Axis,
    /// phi0: the rule, or degrees.
    #[serde(default = "default_phi0")]
    pub phi0_deg: Phi0Axis,
}

impl SweepSpec {
    /// A grid over `speeds` (m/s) and `radii` (m) on `cable`, phi0 from the rule, no damping
    /// scaling.
    pub fn new(cable: CableChoice, speeds: Vec<f64>, radii: Vec<f64>) -> Self {
        Self {
            cable,
            structural_damping_scale: default_scale(),
            wind_speed_mps: Axis::Values(speeds),
            characteristic_radius_m: Axis::Values(radii),
            phi0_deg: Phi0Axis::Equilibrium,
        }
    }

    /// Read a description from TOML text.
    ///
    /// # Errors
    /// [`StayCableError::Sweep`] with the parser's message.
    pub fn from_toml_str(text: &str) -> Result<Self> {
        toml::from_str(text).map_err(|e| {
            sweep_error(
                "(file)",
                SweepProblem::Syntax {
                    detail: e.to_string().trim().to_owned(),
                },
            )
        })
    }

    /// The description as TOML, the same text for equal descriptions (provenance).
    pub fn to_toml_string(&self) -> String {
        toml::to_string(self).unwrap_or_else(|e| format!("unserialisable grid: {e}"))
    }
}

pub use crate::error::SweepProblem;

pub(crate) fn sweep_error(key: &str, problem: SweepProblem) -> StayCableError {
    StayCableError::Sweep {
        key: key.to_owned(),
        problem,
    }
}

/// `Ok` if every value satisfies `ok`, else the first that does not.
pub(crate) fn check_all(
    values: &[f64],
    key: &str,
    ok: impl Fn(f64) -> bool,
    requirement: &'static str,
) -> Result<()> {
    match values.iter().find(|&&v| !ok(v)) {
        None => Ok(()),
        Some(&value) => Err(sweep_error(
            key,
            SweepProblem::OutOfRange { value, requirement },
        )),
    }
}

#[cfg(test)]
mod tests {
    use super::*;

    #[test]
    fn a_description_round_trips_through_toml() -> Result<()> {
        let text = r#"
            cable = "heavy"
            structural_damping_scale = [1.0, 2.5]
            wind_speed_mps = { start = 5.0, stop = 16.0, count = 12 }
            phi0_deg = [40.0, 50.0]
        "#;
        let spec = SweepSpec::from_toml_str(text)?;
        assert_eq!(spec.cable, CableChoice::Heavy);
        assert_eq!(spec.characteristic_radius_m, Axis::Values(vec![0.0]));
        assert_eq!(SweepSpec::from_toml_str(&spec.to_toml_string())?, spec);
        Ok(())
    }

    #[test]
    fn bad_descriptions_are_refused_naming_the_key() {
        let bad = |text: &str| {
            SweepSpec::from_toml_str(text).map(|s| s.wind_speed_mps.values("wind_speed_mps"))
        };
        assert!(matches!(
            bad("cable = \"light\""),
            Err(StayCableError::Sweep { .. })
        ));
        assert!(matches!(
            bad("cable = \"light\"\nwind_speed_mps = []"),
            Ok(Err(StayCableError::Sweep { ref key, problem: SweepProblem::Empty })) if key == "wind_speed_mps"
        ));
        assert!(bad("cable = \"light\"\nwind_speed_mps = [1.0]\nphi0_deg = \"fixed\"").is_err());
        assert!(bad("cable = \"light\"\nwind_speed_mps = [1.0]\nspeed = 3").is_err());
    }
}
