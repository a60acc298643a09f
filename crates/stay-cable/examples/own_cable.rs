//! Stability of your own cable with your own coefficient table.
//!
//! ```sh
//! cargo run -p stay-cable --example own_cable                 # a stand-in table (see below)
//! cargo run -p stay-cable --example own_cable -- my-table.csv # your table (aero-data CSV format)
//! ```
//!
//! Without a file the table is the closed-form test set of `aero-data` sampled every 5 degrees:
//! a stand-in chosen to meet stable and unstable cases, not data. The cable is the paper's
//! light-damping section with a heavier rivulet and 0.3 % damping, to show that every field is
//! yours to set. phi0(U) is the frictionless rivulet equilibrium of this cable and table.

#![allow(clippy::print_stdout)] // an example prints its results

use stay_cable::aero_data::roots::RootScanParams;
use stay_cable::aero_data::{AnalyticCoefficients, Provenance};
use stay_cable::experiments::linear::{analyse, speed_radius_study};
use stay_cable::grid::linspace;
use stay_cable::{AeroCoefficients, CableParams, CoefficientSet, CoefficientTable, Scenario};

fn stand_in_table() -> stay_cable::Result<CoefficientTable> {
    let set = AnalyticCoefficients::test_set();
    let alpha = linspace(0.0, 120f64.to_radians(), 25);
    let mut lift = Vec::new();
    let mut drag = Vec::new();
    let mut moment = Vec::new();
    for &a in &alpha {
        let s = set.sample(a)?;
        lift.push(s.lift.value);
        drag.push(s.drag.value);
        moment.push(s.moment.value);
    }
    let provenance = Provenance::new("aero-data closed-form test set (a stand-in, not data)");
    Ok(CoefficientTable::new(
        provenance, alpha, lift, drag, moment,
    )?)
}

fn main() -> Result<(), Box<dyn std::error::Error>> {
    let table = match std::env::args().nth(1) {
        Some(path) => CoefficientTable::from_path(path)?,
        None => stand_in_table()?,
    };
    let light = CableParams::light();
    let cable = light
        .with_rivulet_mass(0.3)
        .with_damping_x(2.0 * light.damping_x)
        .with_damping_y(2.0 * light.damping_y);
    let scenario = Scenario::new(cable, CoefficientSet::from_table(table)?)?;
    println!("phi0(U): {}", scenario.phi0_rule().describe());
    for u in [9.0, 10.5, 12.0, 14.0] {
        match analyse(&scenario, u, 0.005) {
            Ok(a) => println!(
                "U = {u:5.2} m/s, R_c = 5 mm: phi0 = {:6.2} deg, Lambda = {:+.3e}, delta = {:.3} ({})",
                a.system.operating_point.phi0.to_degrees(),
                a.stability_index(),
                a.mode_character(),
                if a.modes.is_stable() {
                    "stable"
                } else {
                    "unstable"
                }
            ),
            Err(e) => println!("U = {u:5.2} m/s: no analysis ({e})"),
        }
    }
    let speeds = linspace(9.0, 16.0, 57);
    let radii = linspace(0.0, 0.01, 5);
    let study = speed_radius_study(
        &scenario,
        &speeds,
        &radii,
        &[0.0, 0.01],
        RootScanParams::default(),
    )?;
    for b in &study.boundaries {
        println!(
            "R_c = {:.3} m: stable on {:?} m/s (total {:.2} m/s)",
            b.characteristic_radius,
            b.stable(),
            b.stable_length()
        );
    }
    Ok(())
}
