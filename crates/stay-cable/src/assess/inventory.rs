//! A table of cables: CSV with a header row, or TOML with one `[[cable]]` table per cable, the
//! same names either way (units in the names, angles in degrees):
//!
//! | column | meaning |
//! |---|---|
//! | `name` | the cable's name |
//! | `diameter_m`, `mass_kg_per_m`, `length_m` | D, m, chord length L |
//! | `inclination_deg`, `wind_yaw_deg` | theta above the horizontal; yaw beta of the wind from the cable's vertical plane |
//! | `tension_N` or `frequency_Hz` | exactly one: the tension, or a measured fundamental f_1 |
//! | `axial_stiffness_N` | EA (optional, with `tension_N`: Irvine's sag correction) |
//! | `damping_ratio_out_of_plane`, `damping_ratio_in_plane` | inherent damping, fraction of critical (the second defaults to the first) |
//! | `rivulet_mass_kg_per_m` or `rain_intensity_mm_per_h` | exactly one: an assumed rivulet mass m_r, or the rain whose film forms the rivulet ([`super::RivuletInput`]) |
//! | `rain_station_m` | with a rain: the section's arc length from the upper anchorage (optional; default L / 2) |
//! | `rivulet_damping_ratio` | zeta_phi = c_phi / (2 m_r R omega_x) (optional; default the paper's, [`super::cable::paper_rivulet_damping_ratio`], 0.0452) |
//! | `modes` | mode numbers separated by spaces or `;` (a TOML array too) |
//! | `source` | provenance, free text (optional) |
//!
//! Every refusal names the data row (1 = the first cable), the column and the value
//! ([`crate::StayCableError::Inventory`]); the cable's own checks ([`Cable::validate`]) follow.
//! A CSV header without the required columns (row 0) and a file with no cable are refused too,
//! so a file that is not an inventory never passes as an empty one.

use super::cable::{Cable, Damping, Frequencies, RivuletInput};
use crate::error::{InventoryProblem, Result, StayCableError};

/// One cable of an inventory and where its numbers come from.
#[derive(Debug, Clone, PartialEq)]
pub struct InventoryEntry {
    /// The cable.
    pub cable: Cable,
    /// The `source` column (empty if absent).
    pub source: String,
}

/// The columns an inventory must have (besides one frequency source and one rivulet source).
pub const REQUIRED_COLUMNS: [&str; 8] = [
    "name",
    "diameter_m",
    "mass_kg_per_m",
    "length_m",
    "inclination_deg",
    "wind_yaw_deg",
    "damping_ratio_out_of_plane",
    "modes",
];

/// One row as text by column name.
trait Row {
    fn text(&self, column: &str) -> Option<String>;
}

struct CsvRow<'a> {
    headers: &'a csv::StringRecord,
    record: &'a csv::StringRecord,
}

impl Row for CsvRow<'_> {
    fn text(&self, column: &str) -> Option<String> {
        let i = self.headers.iter().position(|h| h.trim() == column)?;
        let value = self.record.get(i)?.trim();
        (!value.is_empty()).then(|| value.to_owned())
    }
}

impl Row for toml::Table {
    fn text(&self, column: &str) -> Option<String> {
        let scalar = |v: &toml::Value| match v {
            toml::Value::String(s) => Some(s.trim().to_owned()),
            toml::Value::Integer(i) => Some(i.to_string()),
            toml::Value::Float(f) => Some(f.to_string()),
            _ => None,
        };
        match self.get(column)? {
            toml::Value::Array(items) => {
                let parts: Option<Vec<String>> = items.iter().map(scalar).collect();
                parts.map(|p| p.join(" "))
            }
            v => scalar(v).filter(|s| !s.is_empty()),
        }
    }
}

/// Read a CSV inventory.
///
/// # Errors
/// [`StayCableError::Inventory`] naming the row, column and value; the cable's own checks.
pub fn read_csv(text: &str) -> Result<Vec<InventoryEntry>> {
    let syntax = |row: usize, e: &csv::Error| StayCableError::Inventory {
        row,
        column: String::new(),
        problem: InventoryProblem::Syntax {
            format: "CSV",
            detail: e.to_string(),
        },
    };
    let mut reader = csv::ReaderBuilder::new()
        .comment(Some(b'#'))
        .trim(csv::Trim::All)
        .from_reader(text.as_bytes());
    let headers = reader.headers().map_err(|e| syntax(0, &e))?.clone();
    if headers.iter().all(|h| h.trim().is_empty()) {
        // an empty file, or comments only
        return at_least_one(Vec::new(), "CSV");
    }
    check_header(&headers)?;
    let entries = reader
        .records()
        .enumerate()
        .map(|(i, record)| {
            let record = record.map_err(|e| syntax(i + 1, &e))?;
            entry(
                i + 1,
                &CsvRow {
                    headers: &headers,
                    record: &record,
                },
            )
        })
        .collect::<Result<Vec<_>>>()?;
    at_least_one(entries, "CSV")
}

/// Refuse an empty inventory.
fn at_least_one(entries: Vec<InventoryEntry>, format: &'static str) -> Result<Vec<InventoryEntry>> {
    if entries.is_empty() {
        return Err(StayCableError::Inventory {
            row: 0,
            column: "file".to_owned(),
            problem: InventoryProblem::NoCables { format },
        });
    }
    Ok(entries)
}

/// Every required column, and one of the two frequency sources, in a CSV header.
fn check_header(headers: &csv::StringRecord) -> Result<()> {
    let has = |column: &str| headers.iter().any(|h| h.trim() == column);
    let mut missing: Vec<&'static str> = REQUIRED_COLUMNS
        .iter()
        .copied()
        .filter(|c| !has(c))
        .collect();
    if !has("tension_N") && !has("frequency_Hz") {
        missing.push("tension_N or frequency_Hz");
    }
    if !has("rivulet_mass_kg_per_m") && !has("rain_intensity_mm_per_h") {
        missing.push("rivulet_mass_kg_per_m or rain_intensity_mm_per_h");
    }
    if missing.is_empty() {
        return Ok(());
    }
    Err(StayCableError::Inventory {
        row: 0,
        column: "header".to_owned(),
        problem: InventoryProblem::MissingColumns {
            missing,
            found: headers.iter().take(12).map(str::to_owned).collect(),
        },
    })
}

/// Read a TOML inventory (`[[cable]]` tables).
///
/// # Errors
/// As [`read_csv`].
pub fn read_toml(text: &str) -> Result<Vec<InventoryEntry>> {
    let document: toml::Table =
        text.parse()
            .map_err(|e: toml::de::Error| StayCableError::Inventory {
                row: 0,
                column: String::new(),
                problem: InventoryProblem::Syntax {
                    format: "TOML",
                    detail: e.message().to_owned(),
                },
            })?;
    let Some(toml::Value::Array(cables)) = document.get("cable") else {
        return Err(StayCableError::Inventory {
            row: 0,
            column: "cable".to_owned(),
            problem: InventoryProblem::Missing,
        });
    };
    let entries = cables
        .iter()
        .enumerate()
        .map(|(i, value)| match value {
            toml::Value::Table(table) => entry(i + 1, table),
            _ => Err(StayCableError::Inventory {
                row: i + 1,
                column: "cable".to_owned(),
                problem: InventoryProblem::Missing,
            }),
        })
        .collect::<Result<Vec<_>>>()?;
    at_least_one(entries, "TOML")
}

fn entry(row: usize, data: &dyn Row) -> Result<InventoryEntry> {
    let fail = |column: &str, problem| StayCableError::Inventory {
        row,
        column: column.to_owned(),
        problem,
    };
    let optional = |column: &str| -> Result<Option<f64>> {
        data.text(column)
            .map(|t| {
                t.parse::<f64>()
                    .map_err(|_| fail(column, InventoryProblem::NotANumber { value: t }))
            })
            .transpose()
    };
    let number = |column: &str| -> Result<f64> {
        optional(column)?.ok_or_else(|| fail(column, InventoryProblem::Missing))
    };
    let name = data
        .text("name")
        .ok_or_else(|| fail("name", InventoryProblem::Missing))?;
    let frequencies = match (optional("tension_N")?, optional("frequency_Hz")?) {
        (Some(tension), None) => Frequencies::Tension {
            tension,
            axial_stiffness: optional("axial_stiffness_N")?,
        },
        (None, Some(frequency)) => Frequencies::Fundamental { frequency },
        (t, f) => {
            let found = usize::from(t.is_some()) + usize::from(f.is_some());
            return Err(fail(
                "tension_N / frequency_Hz",
                InventoryProblem::FrequencySource { found },
            ));
        }
    };
    let modes_text = data
        .text("modes")
        .ok_or_else(|| fail("modes", InventoryProblem::Missing))?;
    let modes = modes_text
        .split([' ', ';', ','])
        .filter(|s| !s.is_empty())
        .map(|s| {
            s.parse::<u32>().map_err(|_| {
                fail(
                    "modes",
                    InventoryProblem::NotANumber {
                        value: s.to_owned(),
                    },
                )
            })
        })
        .collect::<Result<Vec<u32>>>()?;
    let out_of_plane = number("damping_ratio_out_of_plane")?;
    let length = number("length_m")?;
    let rivulet = match (
        optional("rivulet_mass_kg_per_m")?,
        optional("rain_intensity_mm_per_h")?,
    ) {
        (Some(mass), None) => RivuletInput::Mass(mass),
        (None, Some(intensity_mm_per_hour)) => RivuletInput::Rain {
            intensity_mm_per_hour,
            station: optional("rain_station_m")?.unwrap_or(0.5 * length),
        },
        (m, r) => {
            let found = usize::from(m.is_some()) + usize::from(r.is_some());
            return Err(fail(
                "rivulet_mass_kg_per_m / rain_intensity_mm_per_h",
                InventoryProblem::RivuletSource { found },
            ));
        }
    };
    // the angles as the inventory gives them, for a refusal in its own degrees
    let (inclination_deg, wind_yaw_deg) = (number("inclination_deg")?, number("wind_yaw_deg")?);
    let cable = Cable {
        name,
        diameter: number("diameter_m")?,
        mass: number("mass_kg_per_m")?,
        length,
        inclination: inclination_deg.to_radians(),
        wind_yaw: wind_yaw_deg.to_radians(),
        frequencies,
        damping: Damping {
            out_of_plane,
            in_plane: optional("damping_ratio_in_plane")?.unwrap_or(out_of_plane),
            rivulet: optional("rivulet_damping_ratio")?
                .unwrap_or_else(super::cable::paper_rivulet_damping_ratio),
        },
        rivulet,
        modes,
    };
    cable.validate().map_err(|e| match e {
        StayCableError::InvalidCable {
            field,
            value,
            requirement,
            ..
        } => {
            // angles as the inventory's degrees gave them, not converted back
            let value = match field {
                crate::error::CableField::Inclination => inclination_deg,
                crate::error::CableField::WindYaw => wind_yaw_deg,
                _ => value,
            };
            fail(
                field.column(),
                InventoryProblem::OutOfRange { value, requirement },
            )
        }
        other => other,
    })?;
    Ok(InventoryEntry {
        cable,
        source: data.text("source").unwrap_or_default(),
    })
}

/// `count` illustrative cables (not real ones) spanning D 0.1-0.25 m, m 30-100 kg/m, L 50-250 m,
/// f_1 0.5-2 Hz, inclination 20-45 degrees, yaw 30-80 degrees, damping 0.1-0.4 %, modes 1-3: the
/// inventory of the benchmarks (benches/assess.rs, benches/strip.rs).
pub fn illustrative(count: u32) -> Vec<Cable> {
    let last = f64::from(count.max(2) - 1);
    (0..count)
        .map(|k| {
            let s = f64::from(k) / last;
            let diameter = 0.1 + 0.15 * s;
            Cable {
                name: format!("cable {k}"),
                diameter,
                mass: 30.0 + 70.0 * ((7.0 * s) % 1.0),
                length: 50.0 + 200.0 * ((3.0 * s) % 1.0),
                inclination: (20.0 + 25.0 * ((5.0 * s) % 1.0)).to_radians(),
                wind_yaw: (30.0 + 50.0 * ((11.0 * s) % 1.0)).to_radians(),
                frequencies: Frequencies::Fundamental {
                    frequency: 0.5 + 1.5 * ((13.0 * s) % 1.0),
                },
                damping: Damping::both(0.001 + 0.003 * s),
                rivulet: RivuletInput::Mass(0.254 * (diameter / 0.18).powi(2)),
                modes: vec![1, 2, 3],
            }
        })
        .collect()
}
