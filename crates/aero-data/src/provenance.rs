//! Where a data set came from: source, how it was obtained, angle convention and units.
//!
//! The paper's Figs 3 and 4 are not available as numbers (docs/model.md), so every
//! table in this project says plainly what it is. Provenance travels with the data through fits
//! into results, so a report can name the source of every curve it used.

use std::collections::BTreeMap;

use serde::{Deserialize, Serialize};

/// The provenance of a coefficient table or an equilibrium-angle table.
#[derive(Debug, Clone, PartialEq, Eq, Default, Serialize, Deserialize)]
pub struct Provenance {
    /// Who or what produced the numbers: a publication, a wind tunnel, a command.
    pub source: String,
    /// How they were obtained: measured, digitised from a figure (and by whom), computed.
    #[serde(default)]
    pub method: String,
    /// The angle convention, e.g. "alpha measured clockwise from the wind to the rivulet".
    #[serde(default)]
    pub angle_convention: String,
    /// Units of every column.
    #[serde(default)]
    pub units: String,
    /// Anything else recorded with the data (code revision, parameters, notes).
    #[serde(default)]
    pub extra: BTreeMap<String, String>,
}

impl Provenance {
    /// A provenance with only its source set.
    pub fn new(source: impl Into<String>) -> Self {
        Self {
            source: source.into(),
            ..Self::default()
        }
    }

    /// Set one key: the four named fields by name, anything else into `extra`.
    pub fn set(&mut self, key: &str, value: impl Into<String>) {
        let value = value.into();
        match key {
            "source" => self.source = value,
            "method" => self.method = value,
            "angle_convention" => self.angle_convention = value,
            "units" => self.units = value,
            other => {
                self.extra.insert(other.to_owned(), value);
            }
        }
    }

    /// The provenance as `# key: value` comment lines, the header of this crate's CSV files.
    pub fn to_comment_lines(&self) -> String {
        let mut out = String::new();
        let mut line = |key: &str, value: &str| {
            if !value.is_empty() {
                out.push_str(&format!("# {key}: {}\n", value.replace('\n', " ")));
            }
        };
        line("source", &self.source);
        line("method", &self.method);
        line("angle_convention", &self.angle_convention);
        line("units", &self.units);
        for (key, value) in &self.extra {
            line(key, value);
        }
        out
    }
}
