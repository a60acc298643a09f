//! Assess a table of cables from the library, as `cargo xtask assess` does: the modes at risk of
//! rain-wind vibration, their probability over the coefficient sets consistent with the default
//! set's intervals, and the damping each needs (docs/assess.md).
//!
//! ```sh
//! cargo run --release -p stay-cable --example assess_inventory -- examples/cables.csv
//! ```

#![allow(clippy::print_stdout)] // an example prints its results

use stay_cable::Scenario;
use stay_cable::assess::{AssessParams, assess_cable_with_ensemble, inventory};
use stay_cable::uncertainty::{EnsembleParams, ensemble};

fn main() -> Result<(), Box<dyn std::error::Error>> {
    let path = std::env::args()
        .nth(1)
        .unwrap_or_else(|| "examples/cables.csv".to_owned());
    let scenario = Scenario::paper_light()?; // the project's default coefficient set
    let members = ensemble(&scenario, EnsembleParams::default())?.unwrap_or_default();
    let params = AssessParams::default(); // U = 0.1-30 m/s, R_c = 0, rho = 1.25 kg/m^3
    for entry in inventory::read_csv(&std::fs::read_to_string(&path)?)? {
        let a = assess_cable_with_ensemble(&scenario, &members, &entry.cable, &params)?;
        for mode in &a.modes {
            let (zeta, at) = mode.required_damping();
            println!(
                "{} mode {}: at risk {} (P = {:.2}), needs zeta = {:.4} (at U = {} m/s); own Sc {:.2}",
                a.cable.name,
                mode.section.mode,
                mode.at_risk(),
                mode.probability_at_risk.unwrap_or(f64::NAN),
                zeta,
                at.map_or("-".to_owned(), |u| format!("{u:.1}")),
                a.scruton_number,
            );
        }
    }
    Ok(())
}
