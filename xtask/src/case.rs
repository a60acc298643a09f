//! The case file of `cargo xtask linear` (a contract: keys exactly as below, unknown keys rejected).
//!
//! ```toml
//! preset = "light"      # "light" or "heavy"; any key below overrides the preset
//! # D m m_r rho_a k_x gamma c_x c_y c_phi g omega   (SI; omega defaults to sqrt(k_x/(m+m_r)))
//! U = 10.5              # m/s
//! R_c = 0.005           # m
//! phi0_deg = 50.0
//! [coefficients]        # at phi0; derivatives per radian
//! C_l = 0.3
//! C_d = 1.0
//! C_m = -0.05
//! dC_l = -1.0
//! dC_d = 0.5
//! dC_m = 0.3
//! ```
//!
//! or `coefficients_file = "table.csv"` (relative to the case file) with an optional
//! `fit = { method = "cubic_spline", smoothing = 0.0 }` (default: interpolating spline).

use std::path::{Path, PathBuf};

use serde::Deserialize;
use stay_cable::aero_data::{
    AeroCoefficients, CoefficientSample, CoefficientTable, Derivatives, FitMethod,
};
use stay_cable::cable_linear::{CableParams, OperatingPoint};

/// A bad case file.
#[derive(Debug, thiserror::Error)]
pub enum CaseError {
    /// The case file cannot be read.
    #[error("cannot read case file {path}: {source}")]
    Read {
        /// The file.
        path: PathBuf,
        /// The error.
        source: std::io::Error,
    },
    /// The TOML is malformed, has unknown keys or lacks required ones.
    #[error("case file {path}: {source}")]
    Toml {
        /// The file.
        path: PathBuf,
        /// The parser's message, naming the key and position.
        source: toml::de::Error,
    },
    /// `preset` is not `light` or `heavy`.
    #[error("case file {path}: preset `{preset}` is not \"light\" or \"heavy\"")]
    Preset {
        /// The file.
        path: PathBuf,
        /// The value found.
        preset: String,
    },
    /// Neither or both of `[coefficients]` and `coefficients_file` are given.
    #[error("case file {path}: give exactly one of [coefficients] and coefficients_file")]
    Coefficients {
        /// The file.
        path: PathBuf,
    },
    /// A number is out of range.
    #[error("case file {path}: {source}")]
    Invalid {
        /// The file.
        path: PathBuf,
        /// What is wrong.
        source: stay_cable::cable_linear::LinearError,
    },
    /// `--fig` names a figure the paper does not have or that holds no results.
    #[error("unknown figure `{id}`; `cargo xtask reproduce --list` shows them")]
    UnknownFigure {
        /// The id given.
        id: String,
    },
    /// The coefficient table is bad or does not cover phi0.
    #[error("case file {path}: coefficients_file: {source}")]
    Table {
        /// The file.
        path: PathBuf,
        /// What is wrong.
        source: stay_cable::aero_data::AeroError,
    },
}

#[derive(Debug, Deserialize)]
#[serde(deny_unknown_fields)]
#[allow(non_snake_case)] // the keys are the paper's symbols
struct RawCase {
    preset: Option<String>,
    D: Option<f64>,
    m: Option<f64>,
    m_r: Option<f64>,
    rho_a: Option<f64>,
    k_x: Option<f64>,
    gamma: Option<f64>,
    c_x: Option<f64>,
    c_y: Option<f64>,
    c_phi: Option<f64>,
    g: Option<f64>,
    omega: Option<f64>,
    U: f64,
    R_c: f64,
    phi0_deg: f64,
    coefficients: Option<RawCoefficients>,
    coefficients_file: Option<PathBuf>,
    fit: Option<FitMethod>,
}

#[derive(Debug, Deserialize)]
#[serde(deny_unknown_fields)]
#[allow(non_snake_case)]
struct RawCoefficients {
    C_l: f64,
    C_d: f64,
    C_m: f64,
    dC_l: f64,
    dC_d: f64,
    dC_m: f64,
}

/// A parsed, validated case.
pub struct Case {
    /// The preset name.
    pub preset: String,
    /// The cable.
    pub params: CableParams,
    /// U, R_c, phi0.
    pub operating_point: OperatingPoint,
    /// The coefficients at phi0.
    pub coefficients: CoefficientSample,
    /// Where the coefficients came from.
    pub coefficient_source: String,
}

impl Case {
    /// Read and validate a case file.
    pub fn load(path: &Path) -> Result<Self, CaseError> {
        let text = std::fs::read_to_string(path).map_err(|source| CaseError::Read {
            path: path.to_owned(),
            source,
        })?;
        let raw: RawCase = toml::from_str(&text).map_err(|source| CaseError::Toml {
            path: path.to_owned(),
            source,
        })?;
        let preset = raw.preset.clone().unwrap_or_else(|| "light".into());
        let base = match preset.as_str() {
            "light" => CableParams::light(),
            "heavy" => CableParams::heavy(),
            _ => {
                return Err(CaseError::Preset {
                    path: path.to_owned(),
                    preset,
                });
            }
        };
        let params = base
            .with_diameter(raw.D.unwrap_or(base.diameter))
            .with_mass(raw.m.unwrap_or(base.mass))
            .with_rivulet_mass(raw.m_r.unwrap_or(base.rivulet_mass))
            .with_air_density(raw.rho_a.unwrap_or(base.air_density))
            .with_stiffness_x(raw.k_x.unwrap_or(base.stiffness_x))
            .with_frequency_ratio(raw.gamma.unwrap_or(base.frequency_ratio))
            .with_damping_x(raw.c_x.unwrap_or(base.damping_x))
            .with_damping_y(raw.c_y.unwrap_or(base.damping_y))
            .with_damping_rivulet(raw.c_phi.unwrap_or(base.damping_rivulet))
            .with_gravity(raw.g.unwrap_or(base.gravity))
            .with_omega_override(raw.omega.or(base.omega_override));
        let operating_point = OperatingPoint {
            wind_speed: raw.U,
            characteristic_radius: raw.R_c,
            phi0: raw.phi0_deg.to_radians(),
        };
        let invalid = |source| CaseError::Invalid {
            path: path.to_owned(),
            source,
        };
        params.validate().map_err(invalid)?;
        operating_point.validate(&params).map_err(invalid)?;
        let (coefficients, coefficient_source) = match (raw.coefficients, raw.coefficients_file) {
            (Some(c), None) => {
                let d = |value, first| Derivatives {
                    value,
                    first,
                    second: 0.0,
                };
                let sample = CoefficientSample {
                    alpha: operating_point.phi0,
                    lift: d(c.C_l, c.dC_l),
                    drag: d(c.C_d, c.dC_d),
                    moment: d(c.C_m, c.dC_m),
                };
                (sample, "[coefficients] of the case file".to_owned())
            }
            (None, Some(file)) => {
                let table_path = path.parent().unwrap_or(Path::new(".")).join(file);
                let table_error = |source| CaseError::Table {
                    path: path.to_owned(),
                    source,
                };
                let table = CoefficientTable::from_path(&table_path).map_err(table_error)?;
                let fitted = table
                    .fit(raw.fit.unwrap_or_default())
                    .map_err(table_error)?;
                let sample = fitted.sample(operating_point.phi0).map_err(table_error)?;
                (
                    sample,
                    format!(
                        "{} (source: {})",
                        table_path.display(),
                        table.provenance.source
                    ),
                )
            }
            _ => {
                return Err(CaseError::Coefficients {
                    path: path.to_owned(),
                });
            }
        };
        Ok(Self {
            preset,
            params,
            operating_point,
            coefficients,
            coefficient_source,
        })
    }
}
