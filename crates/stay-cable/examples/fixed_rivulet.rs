//! A fixed-rivulet vortex run: the time-averaged coefficients with their 95 % intervals.
//!
//! ```sh
//! cargo run --release -p stay-cable --example fixed_rivulet -- 50 1.5   # phi (deg), average (s)
//! ```
//!
//! The cable's section (R = 0.09 m) with a rivulet of height h_r = 0.2 at phi, in a wind of
//! 10.5 m/s, at the converged time step; 0.5 s of start-up are left out. A 1.5-s average spans
//! about 20 shedding periods; the default coefficient set uses 7 s.

#![allow(clippy::print_stdout)] // an example prints its results

use stay_cable::Scenario;
use stay_cable::experiments::vortex::{
    Averaging, PAPER_WIND_SPEED, fixed_body_run, rivulet_at, torque_ratio,
};
use stay_cable::vortex2d::MeanEstimate;

fn main() -> Result<(), Box<dyn std::error::Error>> {
    let mut args = std::env::args().skip(1);
    let phi_deg: f64 = args.next().map_or(Ok(50.0), |a| a.parse())?;
    let average: f64 = args.next().map_or(Ok(1.5), |a| a.parse())?;
    let scenario = Scenario::paper_light()?;
    let averaging = Averaging {
        transient: 0.5,
        average,
    };
    let run = fixed_body_run(
        &scenario,
        rivulet_at(&scenario, phi_deg),
        PAPER_WIND_SPEED,
        averaging,
    )?;
    let show = |name: &str, m: &MeanEstimate| {
        println!(
            "{name} = {:+.4} +- {:.4} (95 %, {} samples, {} batches)",
            m.mean, m.ci95, m.samples, m.batches
        );
    };
    println!(
        "phi = {phi_deg} deg, U = {PAPER_WIND_SPEED} m/s, Delta T = {:.2e} s, averaged over {average} s:",
        run.time_step
    );
    show("C_l", &run.lift);
    show("C_d", &run.drag);
    show("C_m", &run.moment);
    match run.strouhal {
        Some(st) if st.ci95.is_finite() => println!("St = {:.3} +- {:.3}", st.centroid, st.ci95),
        Some(st) => println!(
            "St = {:.3} (no interval: the record holds fewer than 3 spectral segments)",
            st.centroid
        ),
        None => println!("St: the record is shorter than one spectral segment"),
    }
    let ratio = torque_ratio(&run, averaging.transient);
    println!(
        "rms M_1 / rms M_2 = {:.2} +- {:.2}; {} vortices at the end",
        ratio.mean, ratio.ci95, run.final_vortex_count
    );
    Ok(())
}
