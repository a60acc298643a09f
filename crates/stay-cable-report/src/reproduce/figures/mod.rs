//! The figures of the paper: the registry ([`registry`]), the CSV files ([`schema`]) and the
//! shared writers.

mod branch;
pub mod captions;
mod convergence;
mod coupled;
mod film;
mod film_cable;
mod linear;
mod linear_history;
mod plots;
mod probability;
mod registry;
mod rivulet;
pub mod schema;
mod strip;
mod validation;
mod vortex;

use std::path::Path;

use serde_json::json;

use super::inputs::Inputs;
use crate::ReportError;
use crate::output::write_atomic;

pub use registry::{FIGURES, Figure};

/// A CSV table being assembled: header names carry the units.
pub struct Table {
    schema: schema::CsvSchema,
    text: String,
}

impl Table {
    /// An empty table of `schema` (its header written).
    pub fn of(schema: &schema::CsvSchema) -> Self {
        Self {
            schema: *schema,
            text: schema.columns.join(",") + "\n",
        }
    }

    /// Append a row (same length as the header).
    pub fn row(&mut self, values: &[f64]) {
        debug_assert_eq!(values.len(), self.schema.columns.len());
        let cells: Vec<String> = values.iter().map(|v| format!("{v:.10e}")).collect();
        self.text.push_str(&cells.join(","));
        self.text.push('\n');
    }

    /// Append a row whose first cells are text, then numbers; together as long as the header.
    /// A label with a comma or a quote is quoted as CSV quotes it (RFC 4180), so no label can
    /// shift the columns.
    pub fn labelled_row(&mut self, labels: &[&str], values: &[f64]) {
        debug_assert_eq!(labels.len() + values.len(), self.schema.columns.len());
        let cells: Vec<String> = labels
            .iter()
            .map(|l| {
                if l.contains([',', '"', '\n']) {
                    format!("\"{}\"", l.replace('"', "\"\""))
                } else {
                    (*l).to_owned()
                }
            })
            .chain(values.iter().map(|v| format!("{v:.10e}")))
            .collect();
        self.text.push_str(&cells.join(","));
        self.text.push('\n');
    }

    /// Write it atomically as `out/<its file>`, returning the file name.
    pub fn write(&self, out: &Path) -> Result<String, ReportError> {
        write_atomic(&out.join(self.schema.file), self.text.as_bytes())?;
        Ok(self.schema.file.to_owned())
    }
}

/// The example inventory of the repository (examples/cables.csv), with its provenance column: the
/// field cables of the figures beyond the paper.
pub(super) const INVENTORY: &str = include_str!("../../../../../examples/cables.csv");

/// A guide table of `schema` holding the stability boundary Lambda = 0 (a Lambda plot's
/// threshold, always on its axis).
pub(super) fn stability_boundary_guides(schema: &schema::CsvSchema) -> Table {
    let mut guides = Table::of(schema);
    guides.labelled_row(
        &[
            stay_cable_plot::GuideKind::Threshold.name(),
            "",
            "Lambda = 0: stability boundary",
        ],
        &[0.0, 0.0],
    );
    guides
}

/// Speed ranges as "a-b m/s, c-d m/s", or `empty` when there are none.
pub fn speed_ranges_text(ranges: &[(f64, f64)], empty: &str) -> String {
    if ranges.is_empty() {
        return empty.to_owned();
    }
    ranges
        .iter()
        .map(|(a, b)| format!("{a:.3}-{b:.3} m/s"))
        .collect::<Vec<_>>()
        .join(", ")
}

/// Write the JSON sidecar of a figure: parameters, data sources, revision, files.
pub fn sidecar(
    inputs: &Inputs,
    out: &Path,
    id: &str,
    files: &[String],
    parameters: &serde_json::Value,
) -> Result<String, ReportError> {
    let name = format!("fig{id}.json");
    let value = json!({
        "figure": id,
        "files": files,
        "parameters": parameters,
        "coefficients": inputs.coefficient_origin,
        "phi0": inputs.phi0_text(),
        "quick": inputs.quick,
        "code_revision": inputs.revision,
        "command": crate::output::command_as_typed(),
    });
    let text = serde_json::to_string_pretty(&value)?;
    write_atomic(&out.join(&name), text.as_bytes())?;
    Ok(name)
}

#[cfg(test)]
mod tests {
    #[test]
    fn a_label_with_a_comma_or_a_quote_keeps_its_columns() {
        let mut t = super::Table::of(&super::schema::LIMIT_GUIDES_LIGHT);
        t.labelled_row(
            &["stability boundary", "", "boundary, R_c = 0 \"mm\""],
            &[8.5, 8.5],
        );
        let mut reader = csv::Reader::from_reader(t.text.as_bytes());
        let rows: Vec<csv::StringRecord> = reader.records().map(Result::unwrap).collect();
        assert_eq!(rows.len(), 1);
        assert_eq!(rows[0].len(), 5);
        assert_eq!(&rows[0][2], "boundary, R_c = 0 \"mm\"");
        assert_eq!(&rows[0][3], "8.5000000000e0");
    }
}
