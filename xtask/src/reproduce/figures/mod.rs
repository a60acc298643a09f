//! The figures of the paper: a registry and the shared writers.

mod convergence;
mod coupled;
mod linear;
mod vortex;

use std::path::Path;

use serde_json::json;

use super::FigureOutcome;
use super::inputs::Inputs;
use crate::XtaskError;
use crate::output::write_atomic;

/// One figure: its id, title and how to compute it.
pub struct Figure {
    /// The paper's figure number, or a name for results beyond the paper.
    pub id: &'static str,
    /// What it shows.
    pub title: &'static str,
    /// Compute and write it.
    pub compute: fn(&Inputs, &Path) -> Result<FigureOutcome, XtaskError>,
}

/// Every result figure of the paper (1, 2 and 16 are sketches), then our additions.
pub const FIGURES: &[Figure] = &[
    Figure {
        id: "3",
        title: "Aerodynamic coefficients C_l, C_d, C_m versus alpha",
        compute: linear::fig3,
    },
    Figure {
        id: "4",
        title: "Equilibrium rivulet angle phi0 versus U",
        compute: linear::fig4,
    },
    Figure {
        id: "5",
        title: "Stability range Lambda(U, R_c) < 0, light damping",
        compute: linear::fig5,
    },
    Figure {
        id: "6",
        title: "Contours of Lambda and delta over (U, R_c), light damping",
        compute: linear::fig6,
    },
    Figure {
        id: "7",
        title: "Lambda and delta near U = 9.25 and 12.6 m/s, light damping",
        compute: linear::fig7,
    },
    Figure {
        id: "8",
        title: "Linear history, U = 9.254 m/s, R_c = 0",
        compute: linear::fig8,
    },
    Figure {
        id: "9",
        title: "Linear history, U = 12.605 m/s, R_c = 0",
        compute: linear::fig9,
    },
    Figure {
        id: "10",
        title: "Linear history, U = 12.68 m/s, R_c = 0",
        compute: linear::fig10,
    },
    Figure {
        id: "11",
        title: "Linear history, U = 10.5 m/s, R_c = 0",
        compute: linear::fig11,
    },
    Figure {
        id: "12",
        title: "Linear history, U = 10.5 m/s, R_c = 0.005 m",
        compute: linear::fig12,
    },
    Figure {
        id: "13",
        title: "Linear history, U = 10.5 m/s, R_c = 0.01 m",
        compute: linear::fig13,
    },
    Figure {
        id: "14",
        title: "Stability range Lambda(U, R_c) < 0, heavy damping",
        compute: linear::fig14,
    },
    Figure {
        id: "15",
        title: "Contours of Lambda and delta over (U, R_c), heavy damping",
        compute: linear::fig15,
    },
    Figure {
        id: "17",
        title: "Conformal map of the cable with rivulet",
        compute: vortex::fig17,
    },
    Figure {
        id: "18",
        title: "Torque components M_1, M_2, fixed rivulet at 40 deg",
        compute: vortex::fig18,
    },
    Figure {
        id: "19",
        title: "Upper separation point zeta_- versus zeta_T and phi",
        compute: vortex::fig19,
    },
    Figure {
        id: "20",
        title: "C_d, C_l, C_m histories, fixed rivulet at 40 deg",
        compute: vortex::fig20,
    },
    Figure {
        id: "21",
        title: "C_d, C_l, C_m histories, fixed rivulet at 50 deg",
        compute: vortex::fig21,
    },
    Figure {
        id: "22",
        title: "C_d, C_l, C_m histories, fixed rivulet at 60 deg",
        compute: vortex::fig22,
    },
    Figure {
        id: "23",
        title: "Time-averaged C_l, C_d, C_m versus rivulet angle",
        compute: vortex::fig23,
    },
    Figure {
        id: "24",
        title: "Coupled nonlinear displacement histories, U = 10.5 m/s",
        compute: coupled::fig24,
    },
    Figure {
        id: "25",
        title: "Coupled nonlinear lift, drag and torque, U = 10.5 m/s",
        compute: coupled::fig25,
    },
    Figure {
        id: "plain",
        title: "Plain cylinder: C_d, C_l histories, mean C_d, rms C_l, Strouhal number",
        compute: vortex::plain,
    },
    Figure {
        id: "conv",
        title: "Vortex method: convergence in time step, surface points, sheet formation time and birth offset, with intervals and shedding diagnostics",
        compute: convergence::convergence,
    },
    Figure {
        id: "limit",
        title: "Quasi-steady limit-cycle amplitudes over the linearly unstable speeds",
        compute: coupled::limit_cycles_figure,
    },
    Figure {
        id: "map",
        title: "Stability over (U, phi0) with the phi0(U) curve in use",
        compute: linear::map,
    },
];

/// A CSV table being assembled: header names carry the units.
pub struct Table {
    header: Vec<&'static str>,
    text: String,
}

impl Table {
    /// A table with these column names.
    pub fn new(header: &[&'static str]) -> Self {
        Self {
            header: header.to_vec(),
            text: header.join(",") + "\n",
        }
    }

    /// Append a row (same length as the header).
    pub fn row(&mut self, values: &[f64]) {
        debug_assert_eq!(values.len(), self.header.len());
        let cells: Vec<String> = values.iter().map(|v| format!("{v:.10e}")).collect();
        self.text.push_str(&cells.join(","));
        self.text.push('\n');
    }

    /// Append a row whose first cells are text (labels without commas), then numbers; together
    /// as long as the header.
    pub fn labelled_row(&mut self, labels: &[&str], values: &[f64]) {
        debug_assert_eq!(labels.len() + values.len(), self.header.len());
        debug_assert!(labels.iter().all(|l| !l.contains(',')));
        let cells: Vec<String> = labels
            .iter()
            .map(|l| (*l).to_owned())
            .chain(values.iter().map(|v| format!("{v:.10e}")))
            .collect();
        self.text.push_str(&cells.join(","));
        self.text.push('\n');
    }

    /// Write it atomically as `out/name`, returning the name.
    pub fn write(&self, out: &Path, name: &str) -> Result<String, XtaskError> {
        write_atomic(&out.join(name), self.text.as_bytes())?;
        Ok(name.to_owned())
    }
}

/// Write the JSON sidecar of a figure: parameters, data sources, revision, files.
pub fn sidecar(
    inputs: &Inputs,
    out: &Path,
    id: &str,
    files: &[String],
    parameters: &serde_json::Value,
) -> Result<String, XtaskError> {
    let name = format!("fig{id}.json");
    let value = json!({
        "figure": id,
        "files": files,
        "parameters": parameters,
        "coefficients": inputs.coefficient_origin,
        "phi0": inputs.phi0_text(),
        "quick": inputs.quick,
        "code_revision": inputs.revision,
        "command": std::env::args().collect::<Vec<_>>().join(" "),
    });
    let text = serde_json::to_string_pretty(&value)?;
    write_atomic(&out.join(&name), text.as_bytes())?;
    Ok(name)
}
