//! The film's rivulet height fed back into the body (`stay_cable::experiments::rivulet_height`):
//! at each body angle, the film's upper rivulet under the load atlas (the body's rivulet
//! h_r = 0.2 R) and under the load of a body whose rivulet has the film's height, on the paper's
//! light cable.
//!
//! `cargo run --release -p stay-cable --example rivulet_height -- [U_MPS] [AVERAGE_S] [PHI_DEG
//! ...]` (defaults: 12 m/s, the atlas's 7 s, 40 60 80 100 degrees; 10 mm/h on a cable at 30
//! degrees, 100 m from its upper anchorage, 256 film cells, 24 harmonics).

#![allow(clippy::print_stdout)] // an example prints its results

mod common;

use stay_cable::Scenario;
use stay_cable::experiments::rivulet_height::{HeightFeedbackStudy, rivulet_height_feedback};
use stay_cable::film::{RainSupply, Rivulet};

fn main() -> Result<(), Box<dyn std::error::Error>> {
    let args = common::numbers()?;
    let speed = args.first().copied().unwrap_or(12.0);
    let angles = common::rest_or(&args, 2, &[40.0, 60.0, 80.0, 100.0]);
    let scenario = Scenario::paper_light()?;
    let rain = RainSupply::new(10.0, 30f64.to_radians(), 100.0)?;
    let mut study = HeightFeedbackStudy::new(speed, rain, angles);
    if let Some(&average) = args.get(1) {
        study.averaging.average = average;
    }
    let cell = 360.0 / study.steady.numerics.cells as f64;
    let started = std::time::Instant::now();
    let points = rivulet_height_feedback(&scenario, &study)?;
    println!(
        "U = {speed} m/s, flows averaged {} s after {} s; one film cell = {cell:.2} deg; {:.1} s wall",
        study.averaging.average,
        study.averaging.transient,
        started.elapsed().as_secs_f64()
    );
    println!(
        "phi (deg) | atlas body (h_r 0.2 R): phi' - phi (deg), m' (kg/m), h_f/R | own height: phi' - phi (deg), m' (kg/m) | C_m own height"
    );
    for p in &points {
        let film = |r: Option<Rivulet>| {
            r.map_or("none".to_owned(), |r| {
                format!(
                    "{:+.2}, {:.4}",
                    r.angle.to_degrees() - p.body_angle_deg,
                    r.mass_per_length
                )
            })
        };
        println!(
            "{} | {}, {} | {} | {}",
            p.body_angle_deg,
            film(p.atlas_film),
            p.film_height_over_radius
                .map_or("-".to_owned(), |h| format!("{h:.4}")),
            film(p.own_height_film),
            p.own_height_moment.map_or("-".to_owned(), |m| format!(
                "{:.4} +- {:.4}",
                m.mean, m.ci95
            ))
        );
    }
    Ok(())
}
