//! Reading and writing tables as CSV and JSON.
//!
//! CSV: optional provenance lines `# key: value` before the header (`source` is required; the
//! keys `method`, `angle_convention`, `units` have their own fields, any other key is kept), then
//! a header and one row per point:
//!
//! ```text
//! # source: Yamaguchi (1990), Fig. 3, digitised by ...
//! # method: digitised from a printed figure
//! alpha_deg,C_l,C_d,C_m
//! 20,0.12,1.05,-0.021
//! ```
//!
//! A coefficient table may add the half-widths of the 95 % intervals of its values as the columns
//! `C_l_ci95,C_d_ci95,C_m_ci95` (all three or none; finite and >= 0).
//!
//! The angle column is `alpha_deg` or `alpha_rad`; for phi0 tables the columns are `U_mps` (m/s)
//! and `phi0_deg` or `phi0_rad`. JSON holds the same as arrays:
//! `{"provenance": {"source": ...}, "angle_unit": "deg", "alpha": [...], "C_l": [...], ...}` and
//! `{"provenance": {...}, "angle_unit": "deg", "U": [...], "phi0": [...]}`.

use std::path::Path;

use serde::{Deserialize, Serialize};

use crate::error::{AeroError, Result};
use crate::provenance::Provenance;
use crate::table::{CoefficientIntervals, CoefficientTable, INTERVAL_COLUMNS, Phi0Table};

/// The unit of angles in a file.
#[derive(Debug, Clone, Copy, PartialEq, Eq, Serialize, Deserialize)]
#[serde(rename_all = "lowercase")]
pub enum AngleUnit {
    /// Degrees.
    Deg,
    /// Radians.
    Rad,
}

impl AngleUnit {
    fn to_radians(self) -> f64 {
        match self {
            Self::Deg => std::f64::consts::PI / 180.0,
            Self::Rad => 1.0,
        }
    }
    fn suffix(self) -> &'static str {
        match self {
            Self::Deg => "deg",
            Self::Rad => "rad",
        }
    }
}

/// One column of a CSV format: its accepted header names with the factor to SI / radians, and
/// whether a file must have it.
struct ColumnSpec {
    names: &'static [(&'static str, f64)],
    required: bool,
}

const DEG: f64 = std::f64::consts::PI / 180.0;
const COEFFICIENT_COLUMNS: [ColumnSpec; 7] = [
    ColumnSpec {
        names: &[("alpha_deg", DEG), ("alpha_rad", 1.0)],
        required: true,
    },
    ColumnSpec {
        names: &[("C_l", 1.0)],
        required: true,
    },
    ColumnSpec {
        names: &[("C_d", 1.0)],
        required: true,
    },
    ColumnSpec {
        names: &[("C_m", 1.0)],
        required: true,
    },
    // the 95 % interval half-widths: all three or none
    ColumnSpec {
        names: &[("C_l_ci95", 1.0)],
        required: false,
    },
    ColumnSpec {
        names: &[("C_d_ci95", 1.0)],
        required: false,
    },
    ColumnSpec {
        names: &[("C_m_ci95", 1.0)],
        required: false,
    },
];
const PHI0_COLUMNS: [ColumnSpec; 2] = [
    ColumnSpec {
        names: &[("U_mps", 1.0)],
        required: true,
    },
    ColumnSpec {
        names: &[("phi0_deg", DEG), ("phi0_rad", 1.0)],
        required: true,
    },
];

fn read_file(path: &Path) -> Result<String> {
    std::fs::read_to_string(path).map_err(|source| AeroError::Io {
        path: path.to_owned(),
        source,
    })
}

/// Read a file and parse it by its extension.
fn load<T>(
    path: &Path,
    csv: impl FnOnce(&str, &str) -> Result<T>,
    json: impl FnOnce(&str, &str) -> Result<T>,
) -> Result<T> {
    let extension = path
        .extension()
        .and_then(|e| e.to_str())
        .unwrap_or("")
        .to_ascii_lowercase();
    let parse = match extension.as_str() {
        "csv" => csv,
        "json" => return json(&read_file(path)?, &path.display().to_string()),
        _ => {
            return Err(AeroError::UnknownFormat {
                path: path.to_owned(),
                extension,
            });
        }
    };
    parse(&read_file(path)?, &path.display().to_string())
}

/// Parse the leading `# key: value` lines.
fn parse_provenance(text: &str, data_source: &str) -> Result<Provenance> {
    let mut provenance = Provenance::default();
    for (index, line) in text.lines().enumerate() {
        let trimmed = line.trim();
        if trimmed.is_empty() {
            continue;
        }
        let Some(comment) = trimmed.strip_prefix('#') else {
            break;
        };
        if let Some((key, value)) = comment.split_once(':') {
            let key = key.trim();
            if key.is_empty() || key.contains(char::is_whitespace) {
                return Err(AeroError::Metadata {
                    data_source: data_source.to_owned(),
                    line: index + 1,
                    problem: format!("`{}` is not a `# key: value` line", trimmed),
                });
            }
            provenance.set(key, value.trim());
        }
    }
    if provenance.source.is_empty() {
        return Err(AeroError::Metadata {
            data_source: data_source.to_owned(),
            line: 0,
            problem: "no `# source: ...` line: say where the numbers come from".into(),
        });
    }
    Ok(provenance)
}

/// Parsed CSV: provenance, the file line of each row, and each column converted to SI / radians.
struct CsvColumns {
    provenance: Provenance,
    lines: Vec<usize>,
    /// One per spec, empty for an optional column the file does not have.
    columns: Vec<Vec<f64>>,
    /// Whether the file has each spec's column.
    present: Vec<bool>,
}

fn read_csv(text: &str, data_source: &str, specs: &[ColumnSpec]) -> Result<CsvColumns> {
    let provenance = parse_provenance(text, data_source)?;
    let csv_error = |source| AeroError::Csv {
        data_source: data_source.to_owned(),
        source,
    };
    let mut reader = csv::ReaderBuilder::new()
        .comment(Some(b'#'))
        .trim(csv::Trim::All)
        .from_reader(text.as_bytes());
    let headers = reader.headers().map_err(csv_error)?.clone();
    let known = || {
        specs
            .iter()
            .flat_map(|s| s.names.iter().map(|(n, _)| *n))
            .collect::<Vec<_>>()
            .join(", ")
    };
    if let Some(unknown) = headers
        .iter()
        .find(|h| !specs.iter().any(|s| s.names.iter().any(|(n, _)| n == h)))
    {
        return Err(AeroError::UnknownColumn {
            data_source: data_source.to_owned(),
            column: unknown.to_owned(),
            known: known(),
        });
    }
    let mut positions = Vec::with_capacity(specs.len());
    for spec in specs {
        let found = spec.names.iter().find_map(|(name, scale)| {
            headers
                .iter()
                .position(|h| h == *name)
                .map(|p| (p, *name, *scale))
        });
        let Some(found) = found else {
            if !spec.required {
                positions.push(None);
                continue;
            }
            return Err(AeroError::MissingColumn {
                data_source: data_source.to_owned(),
                column: spec.names[0].0.to_owned(),
                expected: spec
                    .names
                    .iter()
                    .map(|(n, _)| *n)
                    .collect::<Vec<_>>()
                    .join(" or "),
            });
        };
        positions.push(Some(found));
    }
    let mut lines = Vec::new();
    let mut columns = vec![Vec::new(); specs.len()];
    for record in reader.records() {
        let record = record.map_err(csv_error)?;
        let line = record.position().map_or(0, |p| p.line() as usize);
        let present = columns.iter_mut().zip(&positions);
        for (column, &(position, name, scale)) in
            present.filter_map(|(c, p)| p.as_ref().map(|p| (c, p)))
        {
            let text = record.get(position).unwrap_or("");
            let value: f64 = text.parse().map_err(|_| AeroError::ParseNumber {
                data_source: data_source.to_owned(),
                line,
                column: name.to_owned(),
                text: text.to_owned(),
            })?;
            column.push(value * scale);
        }
        lines.push(line);
    }
    Ok(CsvColumns {
        provenance,
        lines,
        columns,
        present: positions.iter().map(Option::is_some).collect(),
    })
}

#[derive(Serialize, Deserialize)]
#[serde(deny_unknown_fields)]
struct CoefficientJson {
    provenance: Provenance,
    angle_unit: String,
    alpha: Vec<f64>,
    #[serde(rename = "C_l")]
    lift: Vec<f64>,
    #[serde(rename = "C_d")]
    drag: Vec<f64>,
    #[serde(rename = "C_m")]
    moment: Vec<f64>,
    #[serde(rename = "C_l_ci95", default, skip_serializing_if = "Option::is_none")]
    lift_ci95: Option<Vec<f64>>,
    #[serde(rename = "C_d_ci95", default, skip_serializing_if = "Option::is_none")]
    drag_ci95: Option<Vec<f64>>,
    #[serde(rename = "C_m_ci95", default, skip_serializing_if = "Option::is_none")]
    moment_ci95: Option<Vec<f64>>,
}

#[derive(Serialize, Deserialize)]
#[serde(deny_unknown_fields)]
struct Phi0Json {
    provenance: Provenance,
    angle_unit: String,
    #[serde(rename = "U")]
    speed: Vec<f64>,
    phi0: Vec<f64>,
}

fn json_angle_unit(unit: &str, data_source: &str) -> Result<AngleUnit> {
    match unit {
        "deg" => Ok(AngleUnit::Deg),
        "rad" => Ok(AngleUnit::Rad),
        other => Err(AeroError::AngleUnit {
            data_source: data_source.to_owned(),
            unit: other.to_owned(),
        }),
    }
}

fn scaled(values: &[f64], factor: f64) -> Vec<f64> {
    values.iter().map(|v| v * factor).collect()
}

/// An angle converted for writing: degrees are rounded to 1e-9 so that 30 degrees written from
/// radians reads 30, not 29.999999999999996.
fn angle_out(radians: f64, unit: AngleUnit) -> f64 {
    match unit {
        AngleUnit::Deg => (radians.to_degrees() * 1e9).round() / 1e9,
        AngleUnit::Rad => radians,
    }
}

fn to_json<T: Serialize>(value: &T) -> String {
    // Serialising plain structs of strings and finite numbers cannot fail.
    serde_json::to_string_pretty(value).unwrap_or_default()
}

impl CoefficientTable {
    /// Read a `.csv` or `.json` file.
    ///
    /// # Errors
    /// [`AeroError::Io`], [`AeroError::UnknownFormat`], and every parse and validation error.
    pub fn from_path(path: impl AsRef<Path>) -> Result<Self> {
        load(path.as_ref(), Self::from_csv_str, Self::from_json_str)
    }

    /// Parse CSV text; `data_source` names it in errors.
    ///
    /// # Errors
    /// Every parse and validation error.
    pub fn from_csv_str(text: &str, data_source: &str) -> Result<Self> {
        let CsvColumns {
            provenance,
            lines,
            columns,
            present,
        } = read_csv(text, data_source, &COEFFICIENT_COLUMNS)?;
        let [alpha, lift, drag, moment, lift_ci, drag_ci, moment_ci]: [Vec<f64>; 7] = columns
            .try_into()
            .unwrap_or_else(|_| unreachable!("seven column specs"));
        let table = Self::with_source(
            provenance,
            data_source.into(),
            Some(&lines),
            alpha,
            lift,
            drag,
            moment,
        )?;
        let intervals = &present[4..];
        if intervals.iter().all(|p| !p) {
            return Ok(table);
        }
        if let Some(missing) = intervals.iter().position(|p| !p) {
            return Err(AeroError::MissingColumn {
                data_source: data_source.to_owned(),
                column: INTERVAL_COLUMNS[missing].to_owned(),
                expected: format!("all of {} or none", INTERVAL_COLUMNS.join(", ")),
            });
        }
        table.with_intervals_from(
            CoefficientIntervals {
                lift: lift_ci,
                drag: drag_ci,
                moment: moment_ci,
            },
            Some(&lines),
        )
    }

    /// Parse JSON text; `data_source` names it in errors.
    ///
    /// # Errors
    /// Every parse and validation error.
    pub fn from_json_str(text: &str, data_source: &str) -> Result<Self> {
        let json: CoefficientJson =
            serde_json::from_str(text).map_err(|source| AeroError::Json {
                data_source: data_source.to_owned(),
                source,
            })?;
        let factor = json_angle_unit(&json.angle_unit, data_source)?.to_radians();
        let table = Self::with_source(
            json.provenance,
            data_source.into(),
            None,
            scaled(&json.alpha, factor),
            json.lift,
            json.drag,
            json.moment,
        )?;
        match (json.lift_ci95, json.drag_ci95, json.moment_ci95) {
            (None, None, None) => Ok(table),
            (Some(lift), Some(drag), Some(moment)) => {
                table.with_intervals(CoefficientIntervals { lift, drag, moment })
            }
            (lift, drag, _) => Err(AeroError::MissingColumn {
                data_source: data_source.to_owned(),
                column: INTERVAL_COLUMNS[if lift.is_none() {
                    0
                } else if drag.is_none() {
                    1
                } else {
                    2
                }]
                .to_owned(),
                expected: format!("all of {} or none", INTERVAL_COLUMNS.join(", ")),
            }),
        }
    }

    /// The table as CSV with provenance comment lines, angles in `unit`.
    pub fn to_csv_string(&self, unit: AngleUnit) -> String {
        let mut out = self.provenance.to_comment_lines();
        out.push_str(&format!("alpha_{},C_l,C_d,C_m", unit.suffix()));
        if self.intervals().is_some() {
            out.push_str(&format!(",{}", INTERVAL_COLUMNS.join(",")));
        }
        out.push('\n');
        for i in 0..self.alpha().len() {
            out.push_str(&format!(
                "{},{},{},{}",
                angle_out(self.alpha()[i], unit),
                self.lift()[i],
                self.drag()[i],
                self.moment()[i]
            ));
            if let Some(ci) = self.intervals() {
                out.push_str(&format!(",{},{},{}", ci.lift[i], ci.drag[i], ci.moment[i]));
            }
            out.push('\n');
        }
        out
    }

    /// The table as JSON, angles in `unit`.
    pub fn to_json_string(&self, unit: AngleUnit) -> String {
        to_json(&CoefficientJson {
            provenance: self.provenance.clone(),
            angle_unit: unit.suffix().into(),
            alpha: scaled(self.alpha(), 1.0 / unit.to_radians()),
            lift: self.lift().to_vec(),
            drag: self.drag().to_vec(),
            moment: self.moment().to_vec(),
            lift_ci95: self.intervals().map(|c| c.lift.clone()),
            drag_ci95: self.intervals().map(|c| c.drag.clone()),
            moment_ci95: self.intervals().map(|c| c.moment.clone()),
        })
    }
}

impl Phi0Table {
    /// Read a `.csv` or `.json` file.
    ///
    /// # Errors
    /// [`AeroError::Io`], [`AeroError::UnknownFormat`], and every parse and validation error.
    pub fn from_path(path: impl AsRef<Path>) -> Result<Self> {
        load(path.as_ref(), Self::from_csv_str, Self::from_json_str)
    }

    /// Parse CSV text; `data_source` names it in errors.
    ///
    /// # Errors
    /// Every parse and validation error.
    pub fn from_csv_str(text: &str, data_source: &str) -> Result<Self> {
        let CsvColumns {
            provenance,
            lines,
            columns,
            ..
        } = read_csv(text, data_source, &PHI0_COLUMNS)?;
        let [speed, phi0]: [Vec<f64>; 2] = columns
            .try_into()
            .unwrap_or_else(|_| unreachable!("two column specs"));
        Self::with_source(provenance, data_source.into(), Some(&lines), speed, phi0)
    }

    /// Parse JSON text; `data_source` names it in errors.
    ///
    /// # Errors
    /// Every parse and validation error.
    pub fn from_json_str(text: &str, data_source: &str) -> Result<Self> {
        let json: Phi0Json = serde_json::from_str(text).map_err(|source| AeroError::Json {
            data_source: data_source.to_owned(),
            source,
        })?;
        let factor = json_angle_unit(&json.angle_unit, data_source)?.to_radians();
        Self::with_source(
            json.provenance,
            data_source.into(),
            None,
            json.speed,
            scaled(&json.phi0, factor),
        )
    }

    /// The table as CSV with provenance comment lines, angles in `unit`.
    pub fn to_csv_string(&self, unit: AngleUnit) -> String {
        let mut out = self.provenance.to_comment_lines();
        out.push_str(&format!("U_mps,phi0_{}\n", unit.suffix()));
        for (u, phi) in self.speed().iter().zip(self.phi0()) {
            out.push_str(&format!("{u},{}\n", angle_out(*phi, unit)));
        }
        out
    }

    /// The table as JSON, angles in `unit`.
    pub fn to_json_string(&self, unit: AngleUnit) -> String {
        to_json(&Phi0Json {
            provenance: self.provenance.clone(),
            angle_unit: unit.suffix().into(),
            speed: self.speed().to_vec(),
            phi0: scaled(self.phi0(), 1.0 / unit.to_radians()),
        })
    }
}
