//! The self-consistent rivulet on the paper's light cable: the film under the load atlas, the
//! map phi -> phi'(phi) and its fixed points (`stay_cable::experiments::rivulet_fixed_point`).
//!
//! `cargo run --release -p stay-cable --example self_consistent_rivulet -- [RAIN_MM_PER_H]
//! [U_MPS ...]` (defaults: 10 mm/h, 8 10 12 14 16 m/s; the cable at 30 degrees, 100 m from its
//! upper anchorage). The environment variables `FILM_CELLS` and `FILM_HARMONICS` set the film's
//! cells and the load's Fourier harmonics (defaults 256 and 24), for their convergence.

#![allow(clippy::print_stdout)] // an example prints its results

mod common;

use stay_cable::Scenario;
use stay_cable::experiments::rivulet_fixed_point::{FixedPointStudy, self_consistent_rivulets};
use stay_cable::film::RainSupply;

fn main() -> Result<(), Box<dyn std::error::Error>> {
    let args = common::numbers()?;
    let rain_mm_per_h = args.first().copied().unwrap_or(10.0);
    let speeds = common::rest_or(&args, 1, &[8.0, 10.0, 12.0, 14.0, 16.0]);
    let scenario = Scenario::paper_light()?;
    let rain = RainSupply::new(rain_mm_per_h, 30f64.to_radians(), 100.0)?;
    let started = std::time::Instant::now();
    let mut study = FixedPointStudy::new(speeds, rain);
    let setting = |name: &str| {
        std::env::var(name)
            .ok()
            .and_then(|v| v.parse::<usize>().ok())
    };
    if let Some(cells) = setting("FILM_CELLS") {
        study.steady.numerics.cells = cells;
    }
    if let Some(harmonics) = setting("FILM_HARMONICS") {
        study.steady.harmonics = harmonics;
    }
    let maps = self_consistent_rivulets(&scenario, &study)?;
    println!(
        "{rain_mm_per_h} mm/h, {:.1} s",
        started.elapsed().as_secs_f64()
    );
    for map in &maps {
        println!("U = {} m/s", map.speed);
        for p in &map.points {
            match p.film {
                Some(r) => println!(
                    "  body {:6.1} deg -> film {:6.2} deg, {:.4} kg/m",
                    p.body_angle.to_degrees(),
                    r.angle.to_degrees(),
                    r.mass_per_length
                ),
                None => println!(
                    "  body {:6.1} deg -> no upper rivulet",
                    p.body_angle.to_degrees()
                ),
            }
        }
        for h in &map.held {
            println!(
                "  held {:.0}-{:.0} deg (within {:.2} deg), Lambda {:+.5} to {:+.5}",
                h.from.to_degrees(),
                h.to.to_degrees(),
                map.resolution.to_degrees(),
                h.stability_index.0,
                h.stability_index.1
            );
        }
        for f in &map.fixed_points {
            println!(
                "  fixed point {:.2} deg, {:.4} kg/m, height {:.4} R, slope {:+.3} ({}), Lambda {:+.5}",
                f.angle.to_degrees(),
                f.mass_per_length,
                f.height_over_radius,
                f.slope,
                if f.is_stable() { "stable" } else { "unstable" },
                f.stability_index
            );
        }
    }
    Ok(())
}
