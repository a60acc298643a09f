//! The film and the flow both ways in time on the paper's fixed section
//! (`stay_cable::experiments::film_in_time`): the rain's film stepped under the vortex method's
//! surface load, the body's rivulet turned to the film's upper rivulet every coupling interval.
//! Prints the rivulet's mean angle and its oscillation (rms, spectral peak against the shedding
//! frequency), the film's water drift, and the flow's rms C_l and St beside those of a run with
//! the rivulet held fixed at the coupled run's mean angle, and of the plain cylinder.
//!
//! `cargo run --release -p stay-cable --example film_two_way -- [U_mps] [rain_mm_per_h]
//! [coupled_s] [coupling_interval_ms] [film_cells]` (defaults 10.5, 10, 10, 5, 512)
#![allow(clippy::unwrap_used, clippy::print_stdout)]

use stay_cable::Scenario;
use stay_cable::experiments::film_in_time::{TwoWayStudy, two_way_fixed_cylinder};
use stay_cable::experiments::vortex::{Averaging, fixed_body_run, plain_cylinder, rivulet_at};
use stay_cable::film::RainSupply;
use stay_cable::vortex2d::StrouhalEstimate;

fn main() {
    let args: Vec<f64> = std::env::args()
        .skip(1)
        .filter_map(|a| a.parse().ok())
        .collect();
    let at = |k: usize, default: f64| args.get(k).copied().unwrap_or(default);
    let (speed, rain, coupled, interval_ms) = (at(0, 10.5), at(1, 10.0), at(2, 10.0), at(3, 5.0));
    let scenario = Scenario::paper_light().unwrap();
    // the paper's cable inclination is not needed by the section; the film's drainage is that
    // of 100 m of a cable inclined at 30 degrees, as in the film examples
    let supply = RainSupply::new(rain, 30f64.to_radians(), 100.0).unwrap();
    let mut study = TwoWayStudy::new(speed, supply);
    study.duration = coupled;
    study.coupling_interval = interval_ms / 1000.0;
    study.film.numerics.cells = at(4, study.film.numerics.cells as f64) as usize;
    let clock = std::time::Instant::now();
    let run = two_way_fixed_cylinder(&scenario, &study).unwrap();
    let wall = clock.elapsed().as_secs_f64();
    let (mean, rms) = run.angle_statistics();
    let st = |s: Option<StrouhalEstimate>| {
        s.map_or_else(
            || "-".to_owned(),
            |s| format!("{:.3} (peak {:.3})", s.centroid, s.peak),
        )
    };
    let (diameter, _) = run.diameter_and_speed;
    println!(
        "U = {speed} m/s, {rain} mm/h, {coupled} s coupled every {interval_ms} ms after {} s of start-up, {} film cells: {wall:.0} s wall",
        study.startup, study.film.numerics.cells
    );
    match run.start_rivulet {
        Some(r) => println!(
            "  one-way film under the start-up's mean load (rivulet at {:.0} deg): upper rivulet at {:.2} deg, {:.4} kg/m, peak {:.3} mm",
            study.start_angle.to_degrees(),
            r.angle.to_degrees(),
            r.mass_per_length,
            1e3 * r.peak_thickness
        ),
        None => println!("  one-way film: no upper rivulet"),
    }
    let held = run.intervals.iter().filter(|r| r.rivulet.is_some()).count();
    println!(
        "  coupled: rivulet angle {:.3} +- {:.3} deg, rms {:.4} +- {:.4} deg about it; spectral peak {}; an upper rivulet at {held} of {} interval ends",
        mean.mean.to_degrees(),
        mean.ci95.to_degrees(),
        rms.mean.to_degrees(),
        rms.ci95.to_degrees(),
        run.angle_peak_frequency()
            .map_or_else(|| "-".to_owned(), |f| format!("{f:.2} Hz")),
        run.intervals.len()
    );
    let quarters: Vec<String> = (0..=4)
        .map(|q| {
            let k = (q * (run.intervals.len() - 1)) / 4;
            let r = &run.intervals[k];
            format!(
                "{:.2} s: {:.1}",
                r.time - run.coupled_from,
                r.body_angle.to_degrees()
            )
        })
        .collect();
    let angles = run.intervals.iter().map(|r| r.body_angle.to_degrees());
    let (lo, hi) = angles.fold((f64::INFINITY, f64::NEG_INFINITY), |(a, b), v| {
        (a.min(v), b.max(v))
    });
    println!(
        "  the rivulet's angle (deg) through the coupled time: {}; range {lo:.1}-{hi:.1}",
        quarters.join(", ")
    );
    let masses: Vec<f64> = run
        .intervals
        .iter()
        .filter_map(|r| r.rivulet.map(|r| r.mass_per_length))
        .collect();
    if !masses.is_empty() {
        let m = masses.iter().sum::<f64>() / masses.len() as f64;
        println!(
            "  rivulet water {m:.4} kg/m on average ({:.4}-{:.4}); the film's water drifts by {:.1e} of {:.4} kg/m",
            masses.iter().copied().fold(f64::INFINITY, f64::min),
            masses.iter().copied().fold(0.0, f64::max),
            run.water_drift(),
            run.initial_water
        );
    }
    let lift = run.lift_rms();
    println!(
        "  flow: rms C_l {:.3} +- {:.3}, St {}; shedding frequency {}",
        lift.mean,
        lift.ci95,
        st(run.strouhal()),
        run.strouhal().map_or_else(
            || "-".to_owned(),
            |s| format!("{:.2} Hz", s.peak * speed / diameter)
        )
    );
    let averaging = Averaging {
        transient: study.startup,
        average: coupled,
    };
    for (name, body) in [
        (
            format!("rivulet held at {:.1} deg", mean.mean.to_degrees()),
            rivulet_at(&scenario, mean.mean.to_degrees()),
        ),
        ("plain cylinder".to_owned(), plain_cylinder(&scenario)),
    ] {
        let fixed = fixed_body_run(&scenario, body, speed, averaging).unwrap();
        println!(
            "  {name}: rms C_l {:.3} +- {:.3}, St {}",
            fixed.lift_rms.mean,
            fixed.lift_rms.ci95,
            st(fixed.strouhal)
        );
    }
}
