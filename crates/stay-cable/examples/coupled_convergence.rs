//! Is the vortex-driven coupled run of Figs 24-25 converged in its time step? The run of the
//! report (heavy damping, U = 10.5 m/s, from X - X0 = 0.02 m, Y - Y0 = 0.03 m, phi - phi0 =
//! 0.5 rad, the converged shedding rules with the heuristic at phi* = 35 degrees) at each Delta T
//! given (in R/U), for `duration` simulated seconds; per run, over its second half: the mean
//! rivulet angle phi (with its batch-means 95 % interval), the rms of Y - Y0 and of phi - phi0
//! about their means (with intervals), the dominant frequencies of Y and phi, the largest
//! |phi - phi0| reached and when N first fell below zero; and the wall time.
//!
//! ```sh
//! cargo run --release -p stay-cable --example coupled_convergence -- 20 0.2 0.1 0.05
//! cargo run --release -p stay-cable --example coupled_convergence -- 60 0.05 --startups 3
//! ```
//!
//! With `--startups N` every step is run N times, the vortex flow's start-up angle spread evenly
//! over 2-8 degrees (`vortex2d::driver::startup_ensemble`: independent start-ups of the same
//! flow), in parallel, and the spread of the members' mean angles follows their rows.

#![allow(clippy::print_stdout)] // an example prints its results

use rayon::prelude::*;
use stay_cable::experiments::coupled::{
    CoupledSetup, FIG24_RELEASE, NormalForceSummary, coupled_setup, vortex_coupled_run,
};
use stay_cable::vortex2d::driver::startup_ensemble;
use stay_cable::vortex2d::statistics::{mean_estimate, rms_estimate, spectral_peak};
use stay_cable::{CableParams, Scenario, Trajectory, VortexConfig};

fn main() -> Result<(), Box<dyn std::error::Error>> {
    let mut words: Vec<String> = std::env::args().skip(1).collect();
    let startups = match words.iter().position(|w| w == "--startups") {
        Some(i) => {
            let n: usize = words
                .get(i + 1)
                .ok_or("--startups needs a count")?
                .parse()?;
            words.drain(i..=i + 1);
            n.max(1)
        }
        None => 1,
    };
    let args: Vec<f64> = words.iter().map(|a| a.parse()).collect::<Result<_, _>>()?;
    let duration = args.first().copied().unwrap_or(20.0);
    let factors = if args.len() > 1 {
        args[1..].to_vec()
    } else {
        vec![0.2, 0.1, 0.05]
    };
    let scenario = Scenario::paper_light()?.with_cable(CableParams::heavy())?;
    let setup = match coupled_setup(&scenario, 10.5)? {
        Ok(setup) => setup,
        Err(no_equilibrium) => return Err(no_equilibrium.to_string().into()),
    };
    let initial = FIG24_RELEASE;
    println!(
        "phi0 = {:.2} deg; {duration} s from (0.02 m, 0.03 m, 0.5 rad)",
        setup.phi0.to_degrees()
    );
    println!(
        "Delta T (R/U) | start-up (deg) | steps | mean phi (rad) | rms Y (m) | rms phi (rad) | f_Y (Hz) | f_phi (Hz) | max |phi - phi0| (rad) | first N < 0 (s) | wall (s)"
    );
    for factor in factors {
        let base = VortexConfig::params_for_phi_star(35.0).with_time_step(factor);
        let members = if startups > 1 {
            startup_ensemble(base, startups)
        } else {
            vec![base]
        };
        let rows = members
            .par_iter()
            .map(|&params| -> Result<(f64, String), String> {
                let clock = std::time::Instant::now();
                let run = vortex_coupled_run(
                    &scenario,
                    &setup,
                    params,
                    setup.displaced(&initial),
                    duration,
                    |_| {},
                )
                .map_err(|e| e.to_string())?;
                let wall = clock.elapsed().as_secs_f64();
                Ok(row(&setup, &run, factor, params.startup_angle, wall))
            })
            .collect::<Result<Vec<_>, _>>()?;
        for (_, text) in &rows {
            println!("{text}");
        }
        if rows.len() > 1 {
            let means: Vec<f64> = rows.iter().map(|r| r.0).collect();
            let (lo, hi) = means
                .iter()
                .fold((f64::INFINITY, f64::NEG_INFINITY), |(a, b), &m| {
                    (a.min(m), b.max(m))
                });
            println!(
                "{factor} | {} start-ups: mean phi from {lo:.3} to {hi:.3} rad (spread {:.3})",
                rows.len(),
                hi - lo
            );
        }
    }
    Ok(())
}

/// One member's row: its second-half mean phi, and the printed line.
fn row(
    setup: &CoupledSetup,
    run: &Trajectory,
    factor: f64,
    startup_angle: f64,
    wall: f64,
) -> (f64, String) {
    let dt = run.samples[1].time - run.samples[0].time;
    let half = &run.samples[run.samples.len() / 2..];
    let series =
        |k: usize| -> Vec<f64> { half.iter().map(|s| setup.deviation(&s.state)[k]).collect() };
    let phi: Vec<f64> = half.iter().map(|s| s.state.phi).collect();
    let (y, dphi) = (series(1), series(2));
    let mean = mean_estimate(&phi);
    let (rms_y, rms_phi) = (rms_estimate(&y), rms_estimate(&dphi));
    let hz = |f: Option<f64>| f.map_or("-".to_owned(), |f| format!("{f:.3}"));
    let max_dphi = run
        .samples
        .iter()
        .map(|s| setup.deviation(&s.state)[2].abs())
        .fold(0.0, f64::max);
    let normal = NormalForceSummary::of(run);
    let text = format!(
        "{factor} | {:.1} | {} | {:.3} +- {:.3} | {:.2e} +- {:.1e} | {:.3} +- {:.3} | {} | {} | {:.2} | {} | {wall:.1} ({})",
        startup_angle.to_degrees(),
        run.samples.len() - 1,
        mean.mean,
        mean.ci95,
        rms_y.mean,
        rms_y.ci95,
        rms_phi.mean,
        rms_phi.ci95,
        hz(spectral_peak(&y, dt)),
        hz(spectral_peak(&dphi, dt)),
        max_dphi,
        normal
            .first_negative
            .map_or("-".to_owned(), |t| format!("{t:.3}")),
        if run.completed() {
            "completed"
        } else {
            "stopped"
        },
    );
    (mean.mean, text)
}
