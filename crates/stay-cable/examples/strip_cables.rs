//! The strip model beside the section model on a table of cables: each mode's unstable speed
//! ranges, from strips along the span and from the section at mid-length, and the time each takes
//! (docs/assess.md, "The strip model").
//!
//! ```sh
//! cargo run --release -p stay-cable --example strip_cables -- examples/cables.csv [STRIPS] [EXPONENT] [nosag]
//! ```
//!
//! EXPONENT: a power-law wind profile U (z / 10 m)^a over a lower anchorage at 10 m (0: uniform
//! wind, the default); `nosag`: every strip at the chord's inclination.

#![allow(clippy::print_stdout)] // an example prints its results

use std::time::Instant;

use stay_cable::Scenario;
use stay_cable::assess::{
    AssessParams, StripParams, WindProfile, assess_cable, assess_cable_strips, inventory,
};

fn ranges(list: &[(f64, f64)]) -> String {
    if list.is_empty() {
        return "stable".to_owned();
    }
    list.iter()
        .map(|(a, b)| format!("{a:.1}-{b:.1}"))
        .collect::<Vec<_>>()
        .join(", ")
}

fn main() -> Result<(), Box<dyn std::error::Error>> {
    let mut args = std::env::args().skip(1);
    let path = args
        .next()
        .unwrap_or_else(|| "examples/cables.csv".to_owned());
    let strips: usize = args.next().map_or(Ok(40), |s| s.parse())?;
    let mut strip = StripParams::default().with_strips(strips);
    if let Some(exponent) = args.next() {
        let exponent: f64 = exponent.parse()?;
        if exponent > 0.0 {
            strip = strip.with_profile(WindProfile::PowerLaw { exponent }, 10.0, 10.0);
        }
    }
    if args.next().as_deref() == Some("nosag") {
        strip = strip.with_sag(false);
    }
    let scenario = Scenario::paper_light()?;
    let params = AssessParams::default();
    for entry in inventory::read_csv(&std::fs::read_to_string(&path)?)? {
        let clock = Instant::now();
        let section = assess_cable(&scenario, &entry.cable, &params)?;
        let section_time = clock.elapsed().as_secs_f64();
        let clock = Instant::now();
        let strips = match assess_cable_strips(&scenario, &entry.cable, &params, &strip) {
            Ok(s) => s,
            Err(e) => {
                println!("{}: {e}", entry.cable.name);
                continue;
            }
        };
        let strip_time = clock.elapsed().as_secs_f64();
        println!(
            "{} ({} speeds; section {section_time:.2} s, {} strips {strip_time:.2} s)",
            entry.cable.name,
            params.wind_speeds.len(),
            strips.params.strips,
        );
        for (index, mode) in section.modes.iter().enumerate() {
            let worst = strips
                .speeds
                .iter()
                .map(|s| s.mode_indices[index])
                .filter(|l| l.is_finite())
                .fold(f64::NEG_INFINITY, f64::max);
            println!(
                "  mode {}: section {} | strips {} (largest Lambda_n {worst:.2e})",
                mode.section.mode,
                ranges(&mode.unstable_ranges()),
                ranges(&strips.unstable_ranges(index)),
            );
        }
        let unstable: Vec<_> = strips.speeds.iter().filter(|s| s.is_unstable()).collect();
        if let Some(worst) = unstable
            .iter()
            .max_by(|a, b| a.growth_rate.total_cmp(&b.growth_rate))
        {
            println!(
                "  strips' worst: U {:.1} m/s, growth {:.2e} 1/s, mode {} plane {}, {:.3} Hz, rivulet share {:.3}, wet {:.2}",
                worst.wind_speed,
                worst.growth_rate,
                worst.leading_mode.0,
                if worst.leading_mode.1 == 0 {
                    "out"
                } else {
                    "in"
                },
                worst.leading_frequency,
                worst.leading_rivulet_share,
                worst.wet_fraction,
            );
        }
    }
    Ok(())
}
