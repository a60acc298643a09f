//! The events behind the spikes of Fig. 25's loads: the vortex-driven coupled run of Figs 24-25
//! (the heavily damped cable at 10.5 m/s, released from X - X0 = 20 mm, Y - Y0 = 30 mm,
//! phi - phi0 = 0.5 rad), every flow step kept (`vortex_coupled_run_with_steps`), and each
//! one-step change of C_x, C_y or C_m larger than THRESHOLD robust deviations (1.4826 times the
//! median absolute one-step change) listed with what the flow did in the steps around it:
//! vortices removed inside the body or in the far field, sheets cut, the separation search's
//! fallback, the separation points.
//!
//! ```sh
//! cargo run --release -p stay-cable --example coupled_spike_events -- 60 8   # seconds, threshold
//! ```

#![allow(clippy::print_stdout)] // an example prints its results

use stay_cable::cable_coupled::AeroLoads;
use stay_cable::experiments::coupled::{
    FIG24_RELEASE, coupled_setup, fig24_vortex_params, load_coefficients,
    vortex_coupled_run_with_steps,
};
use stay_cable::vortex2d::StepOutput;
use stay_cable::{CableParams, Scenario};

fn main() -> Result<(), Box<dyn std::error::Error>> {
    let mut args = std::env::args().skip(1);
    let duration: f64 = args.next().map_or(Ok(60.0), |a| a.parse())?;
    let threshold: f64 = args.next().map_or(Ok(8.0), |a| a.parse())?;
    let scenario = Scenario::paper_light()?.with_cable(CableParams::heavy())?;
    let setup = match coupled_setup(&scenario, 10.5)? {
        Ok(setup) => setup,
        Err(no_equilibrium) => return Err(no_equilibrium.to_string().into()),
    };
    let (initial, params) = (FIG24_RELEASE, fig24_vortex_params());
    let started = std::time::Instant::now();
    let (trajectory, steps) = vortex_coupled_run_with_steps(
        &scenario,
        &setup,
        params,
        setup.displaced(&initial),
        duration,
    )?;
    println!(
        "{} flow steps over {:.1} s ({:?}), {:.0} s wall",
        steps.len(),
        trajectory.end_time(),
        trajectory.stop,
        started.elapsed().as_secs_f64()
    );
    // the library's coefficients (contour integrals) and, beside them, the impulse formula's
    // C_x and C_y at the same steps: whether a spike is the flow's or one route's
    let coefficients_of = |force: fn(&StepOutput) -> (f64, f64)| -> Vec<[f64; 3]> {
        steps
            .iter()
            .map(|s| {
                let (force_x, force_y) = force(s);
                let loads = AeroLoads {
                    force_x,
                    force_y,
                    moment: s.loads.torque,
                };
                let k = load_coefficients(&scenario, setup.wind_speed, &loads);
                [k.c_x, k.c_y, k.c_m]
            })
            .collect()
    };
    let coefficients = coefficients_of(|s| (s.loads.force.re, s.loads.force.im));
    let impulse = coefficients_of(|s| (s.loads.impulse_force.re, s.loads.impulse_force.im));
    let names = ["C_x", "C_y", "C_m"];
    // the start-up's first second is left out of the statistics and of the search
    let first = steps.iter().position(|s| s.time > 1.0).unwrap_or(0);
    let mut spikes: Vec<(usize, usize, f64)> = Vec::new();
    for (c, name) in names.iter().enumerate() {
        let jumps: Vec<f64> = (first + 1..steps.len())
            .map(|k| coefficients[k][c] - coefficients[k - 1][c])
            .collect();
        let mut magnitudes: Vec<f64> = jumps.iter().map(|j| j.abs()).collect();
        magnitudes.sort_by(f64::total_cmp);
        let deviation = 1.4826 * magnitudes[magnitudes.len() / 2];
        let found: Vec<(usize, usize, f64)> = jumps
            .iter()
            .enumerate()
            .filter(|(_, j)| j.abs() > threshold * deviation)
            .map(|(k, j)| (first + 1 + k, c, j / deviation))
            .collect();
        println!(
            "{name}: robust deviation of a one-step change {deviation:.4}; {} changes beyond {threshold}",
            found.len()
        );
        spikes.extend(found);
    }
    spikes.sort_by_key(|s| s.0);
    // the events of the flow's steps around each spike, and how often each happens anyway
    let around = 2;
    let rate = |f: &dyn Fn(&StepOutput) -> bool| {
        let n = steps[first..].iter().filter(|s| f(s)).count();
        n as f64 / (steps.len() - first) as f64
    };
    println!(
        "per step over the run: removal inside {:.4}, far {:.4}, cut {:.4}, fallback {:.4}",
        rate(&|s| s.removed_inside > 0),
        rate(&|s| s.removed_far > 0),
        rate(&|s| s.cuts > 0),
        rate(&|s| s.separation_fallback)
    );
    for (k, c, size) in &spikes {
        let window = k.saturating_sub(around)..=(k + around).min(steps.len() - 1);
        let events: Vec<String> = window
            .clone()
            .map(|j| {
                let s = &steps[j];
                format!(
                    "[{:+}: in {} far {} cuts {}{} upper {:.1} lower {:.1} deg, {} vortices]",
                    j as i64 - *k as i64,
                    s.removed_inside,
                    s.removed_far,
                    s.cuts,
                    if s.separation_fallback {
                        " fallback"
                    } else {
                        ""
                    },
                    s.separation.zeta_minus.to_degrees(),
                    s.separation.zeta_plus.to_degrees(),
                    s.vortex_count
                )
            })
            .collect();
        let by_impulse = if *c < 2 {
            format!(
                " (impulse route {:.3} -> {:.3})",
                impulse[k - 1][*c],
                impulse[*k][*c]
            )
        } else {
            String::new()
        };
        println!(
            "t = {:.4} s {}: change {:+.1} deviations ({:.3} -> {:.3}){by_impulse} {}",
            steps[*k].time,
            names[*c],
            size,
            coefficients[k - 1][*c],
            coefficients[*k][*c],
            events.join(" ")
        );
    }
    Ok(())
}
