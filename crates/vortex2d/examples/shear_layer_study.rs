//! The plain cylinder under the shear-layer model ([`vortex2d::ShearLayer`]): one fixed-body run
//! per surviving fraction, with the mean surface pressure, printing every quantity the
//! validation compares with measurements (mean C_d, base pressure, minimum pressure, rms C_l,
//! Strouhal number, separation angle, the mean C_p and wall shear round the upper side) and the
//! circulation budget's cancelled flux:
//!
//! ```text
//! cargo run --release -p vortex2d --example shear_layer_study -- [seconds] [dT] [survival...]
//! ```
//!
//! defaults 5 s (1 s of it start-up), Delta T = 0.05 R/U, survival 1 0.8 0.6; U = 10.5 m/s,
//! R = 0.09 m (U D / nu = 1.3e5). The runs share the rayon pool.
#![allow(clippy::print_stdout)]

use rayon::prelude::*;
use vortex2d::pressure::fixed_body_with_pressure;
use vortex2d::{Averaging, Flow, MeanEstimate, RivuletMap, ShearLayer, VortexParams};

fn main() -> Result<(), vortex2d::VortexError> {
    let args: Vec<f64> = std::env::args()
        .skip(1)
        .filter_map(|s| s.parse().ok())
        .collect();
    let seconds = args.first().copied().unwrap_or(5.0);
    let factor = args.get(1).copied().unwrap_or(0.05);
    let fractions = if args.len() > 2 {
        args[2..].to_vec()
    } else {
        vec![1.0, 0.8, 0.6]
    };
    let map = RivuletMap::new(0.09, 0.0, 0.0)?;
    let started = std::time::Instant::now();
    let runs: Vec<_> = fractions
        .par_iter()
        .map(|&survival| {
            let layer = if survival >= 1.0 {
                ShearLayer::Lossless
            } else {
                ShearLayer::Survival { survival }
            };
            let params = VortexParams::plain_cylinder()
                .with_time_step(factor)
                .with_shear_layer(layer);
            fixed_body_with_pressure(
                map,
                params,
                Flow::new(1.293, 10.5),
                Averaging {
                    transient: 1.0,
                    average: seconds - 1.0,
                },
                72,
            )
            .map(|run| (survival, run))
        })
        .collect::<Result<_, _>>()?;
    let e = |m: &MeanEstimate| format!("{:.3} +- {:.3}", m.mean, m.ci95);
    println!(
        "{} runs of {seconds} s at dT = {factor} R/U in {:.0} s wall",
        runs.len(),
        started.elapsed().as_secs_f64()
    );
    println!(
        "survival | C_d (impulse) | C_d (pressure) | C_pb (180 deg) | min C_p (deg) | rms C_l | St peak / centroid | zeta (deg) | |u_s|/U | shed / cancelled per side (U^2)"
    );
    for (survival, (run, pressure)) in &runs {
        let base = pressure.base();
        let (min_angle, min) = pressure.upper_suction_peak();
        let d = &run.diagnostics;
        let st = run
            .strouhal
            .map(|s| format!("{:.3} / {:.3} +- {:.3}", s.peak, s.centroid, s.ci95))
            .unwrap_or_default();
        println!(
            "{survival:.2} | {} | {} | {} | {} ({:.0}) | {} | {st} | {:.1} | {:.3} | {:.3} / {:.3}",
            e(&run.drag),
            e(&pressure.pressure_drag),
            e(&base),
            e(&min),
            min_angle.to_degrees(),
            e(&run.lift_rms),
            0.5 * (d.zeta[0].mean + d.zeta[1].mean).to_degrees(),
            0.5 * (d.slip[0].mean + d.slip[1].mean),
            0.5 * (d.shed_rate[0] + d.shed_rate[1]),
            0.5 * (d.cancelled_rate[0] + d.cancelled_rate[1]),
        );
    }
    println!(
        "mean C_p and wall shear c_f sqrt(Re_D) on the upper side, every 10 degrees from 0 to 180:"
    );
    for (survival, (_, pressure)) in &runs {
        let every = pressure.angles.len() / 36;
        let row = |values: &[MeanEstimate]| {
            values
                .iter()
                .step_by(every)
                .take(19)
                .map(|m| format!("{:.2}", m.mean))
                .collect::<Vec<_>>()
                .join(" ")
        };
        println!("{survival:.2} C_p: {}", row(&pressure.pressure));
        println!("{survival:.2} shear: {}", row(&pressure.wall_shear));
    }
    Ok(())
}
