//! The case file of `stay-cable linear` (a contract: keys exactly as below, unknown keys rejected).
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
    /// A command-line value is outside its range.
    #[error("--{flag} = {}: must be {requirement}", stay_cable::text::as_given(*value))]
    InvalidFlag {
        /// The flag, without dashes.
        flag: &'static str,
        /// The value given.
        value: f64,
        /// What it must satisfy.
        requirement: &'static str,
    },
    /// The output path exists and is not a folder.
    #[error("output {path} exists and is not a folder")]
    OutputNotFolder {
        /// The path given.
        path: PathBuf,
    },
    /// The output folder cannot be created or written.
    #[error("output folder {path} cannot be created or written: {source}")]
    OutputNotWritable {
        /// The folder.
        path: PathBuf,
        /// The error.
        source: std::io::Error,
    },
    /// Another run holds the output folder.
    #[error(
        "output folder {path} is in use by process {pid} (its .lock); wait for it or choose another --out"
    )]
    OutputLocked {
        /// The folder.
        path: PathBuf,
        /// The process holding it.
        pid: u32,
    },
    /// `--fig` names a figure the paper does not have or that holds no results.
    #[error("unknown figure `{id}`; `cargo xtask reproduce --list` shows them")]
    UnknownFigure {
        /// The id given.
        id: String,
    },
    /// A number is not finite (TOML allows `nan` and `inf`).
    #[error("case file {path}: `{key}` = {value} is not a finite number")]
    NonFinite {
        /// The file.
        path: PathBuf,
        /// The key.
        key: &'static str,
        /// The value found.
        value: f64,
    },
    /// An angle is outside its documented range.
    #[error("case file {path}: `{key}` = {value} is outside {range} (angles in degrees)")]
    AngleOutOfRange {
        /// The file.
        path: PathBuf,
        /// The key.
        key: &'static str,
        /// The value found.
        value: f64,
        /// The documented range.
        range: &'static str,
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

impl RawCase {
    /// Every number finite, the angle in its range: checked where the file enters, so the error
    /// names the key rather than a matrix entry later.
    fn check_numbers(&self, path: &Path) -> Result<(), CaseError> {
        let optional = [
            ("D", self.D),
            ("m", self.m),
            ("m_r", self.m_r),
            ("rho_a", self.rho_a),
            ("k_x", self.k_x),
            ("gamma", self.gamma),
            ("c_x", self.c_x),
            ("c_y", self.c_y),
            ("c_phi", self.c_phi),
            ("g", self.g),
            ("omega", self.omega),
        ];
        let mut all: Vec<(&'static str, f64)> = optional
            .iter()
            .filter_map(|(k, v)| v.map(|v| (*k, v)))
            .collect();
        all.extend([
            ("U", self.U),
            ("R_c", self.R_c),
            ("phi0_deg", self.phi0_deg),
        ]);
        if let Some(c) = &self.coefficients {
            all.extend([
                ("coefficients.C_l", c.C_l),
                ("coefficients.C_d", c.C_d),
                ("coefficients.C_m", c.C_m),
                ("coefficients.dC_l", c.dC_l),
                ("coefficients.dC_d", c.dC_d),
                ("coefficients.dC_m", c.dC_m),
            ]);
        }
        if let Some((key, value)) = all.into_iter().find(|(_, v)| !v.is_finite()) {
            return Err(CaseError::NonFinite {
                path: path.to_owned(),
                key,
                value,
            });
        }
        if !(-180.0..=180.0).contains(&self.phi0_deg) {
            return Err(CaseError::AngleOutOfRange {
                path: path.to_owned(),
                key: "phi0_deg",
                value: self.phi0_deg,
                range: "[-180, 180]",
            });
        }
        Ok(())
    }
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
        Self::parse(&text, path)
    }

    /// Validate the text of a case file; `path` names it in errors and anchors
    /// `coefficients_file`.
    pub fn parse(text: &str, path: &Path) -> Result<Self, CaseError> {
        let raw: RawCase = toml::from_str(text).map_err(|source| CaseError::Toml {
            path: path.to_owned(),
            source,
        })?;
        raw.check_numbers(path)?;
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

#[cfg(test)]
mod tests {
    use super::*;
    use proptest::prelude::*;

    const VALID: &str = "preset = \"light\"\nU = 10.5\nR_c = 0.005\nphi0_deg = 50.0\n\
        [coefficients]\nC_l = 0.3\nC_d = 1.0\nC_m = -0.05\ndC_l = -1.0\ndC_d = 0.5\ndC_m = 0.3\n";

    fn parse(text: &str) -> Result<Case, CaseError> {
        Case::parse(text, Path::new("fuzz.toml"))
    }

    #[test]
    fn non_finite_numbers_and_angles_out_of_range_name_their_key() {
        assert!(parse(VALID).is_ok());
        let nan = VALID.replace("C_m = -0.05", "C_m = nan");
        assert!(
            matches!(
                parse(&nan),
                Err(CaseError::NonFinite {
                    key: "coefficients.C_m",
                    ..
                })
            ),
            "{:?}",
            parse(&nan).err()
        );
        let inf = VALID.replace("U = 10.5", "U = inf");
        assert!(matches!(
            parse(&inf),
            Err(CaseError::NonFinite { key: "U", .. })
        ));
        let far = VALID.replace("phi0_deg = 50.0", "phi0_deg = 5000.0");
        assert!(matches!(
            parse(&far),
            Err(CaseError::AngleOutOfRange {
                key: "phi0_deg",
                ..
            })
        ));
    }

    fn cases() -> u32 {
        std::env::var("FUZZ_CASES")
            .ok()
            .and_then(|v| v.parse().ok())
            .unwrap_or(64)
    }

    proptest! {
        #![proptest_config(ProptestConfig::with_cases(cases()))]

        /// Arbitrary text: a case or a typed error, never a panic.
        #[test]
        fn arbitrary_text_never_panics_the_case_parser(text in "[ -~\n]{0,300}") {
            let _ = parse(&text);
        }

        /// A valid case with one value replaced by an extreme number.
        #[test]
        fn extreme_values_never_panic_the_case_parser(
            key in 0usize..10,
            value in prop_oneof![
                Just("nan".to_owned()), Just("inf".to_owned()), Just("-inf".to_owned()),
                Just("1e308".to_owned()), Just("-1e308".to_owned()), Just("0".to_owned()),
                Just("-0.0".to_owned()), Just("1e-320".to_owned()), any::<f64>().prop_map(|v| format!("{v:?}")),
            ],
        ) {
            let keys = ["U", "R_c", "phi0_deg", "C_l", "C_d", "C_m", "dC_l", "dC_d", "dC_m", "preset"];
            let text: String = VALID
                .lines()
                .map(|line| {
                    if line.starts_with(&format!("{} =", keys[key])) {
                        format!("{} = {value}", keys[key])
                    } else {
                        line.to_owned()
                    }
                })
                .collect::<Vec<_>>()
                .join("\n");
            if let Ok(case) = parse(&text) {
                // what parses analyses or fails with a typed error
                let system = stay_cable::cable_linear::LinearSystem::new(
                    &case.params,
                    case.operating_point,
                    case.coefficients,
                );
                if let Ok(system) = system {
                    let _ = stay_cable::cable_linear::Analysis::of(system);
                }
            }
        }
    }
}
