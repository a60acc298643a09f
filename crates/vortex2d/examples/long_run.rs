//! A long fixed-body run from the command line, printing averages, the Strouhal number, the
//! vortex count and the Kelvin residual:
//!
//! ```text
//! cargo run --release -p vortex2d --example long_run -- [h_r] [phi_deg] [steps] [birth_offset_R]
//! ```
//!
//! defaults 0 (plain cylinder), 0, 2000 steps, 0.1 R. U = 10.5 m/s, R = 0.09 m; averages over the
//! last two thirds of the run.
#![allow(clippy::print_stdout)]

use num_complex::Complex64;
use vortex2d::{RivuletMap, VortexParams, VortexSimulation, driver};

fn arg(k: usize, default: f64) -> f64 {
    std::env::args()
        .nth(k)
        .and_then(|s| s.parse().ok())
        .unwrap_or(default)
}

fn main() -> Result<(), vortex2d::VortexError> {
    let (h_r, phi, steps, offset) = (
        arg(1, 0.0),
        arg(2, 0.0).to_radians(),
        arg(3, 2000.0) as usize,
        arg(4, 0.1),
    );
    let u = 10.5;
    let map = RivuletMap::new(0.09, h_r, phi)?;
    let base = if h_r == 0.0 {
        VortexParams::plain_cylinder()
    } else {
        VortexParams::default()
    };
    let mut sim = VortexSimulation::new(
        VortexParams {
            birth_offset: offset,
            ..base
        },
        map,
        1.293,
        u,
    )?;
    let started = std::time::Instant::now();
    let (mut cuts, mut kelvin) = (0, 0.0f64);
    let records = driver::run_fixed(&mut sim, Complex64::new(u, 0.0), 1.293, steps, |o| {
        cuts += o.cuts;
        kelvin = kelvin.max(o.kelvin_residual.abs());
    })?;
    let from = records[records.len() / 3].time;
    let cd = driver::average(&records, from, 5, |r| r.c_d);
    let cl = driver::average(&records, from, 5, |r| r.c_l);
    let cm = driver::average(&records, from, 5, |r| r.c_m);
    let lift: Vec<f64> = records
        .iter()
        .filter(|r| r.time >= from)
        .map(|r| r.c_l)
        .collect();
    let st = driver::strouhal(&lift, sim.time_step(), 0.18, u);
    println!(
        "h_r {h_r}, phi {:.1} deg, {steps} steps of {:.3e} s in {:.1} s wall: {} vortices, {cuts} cuts, max Kelvin residual {kelvin:.2e} m^2/s",
        phi.to_degrees(),
        sim.time_step(),
        started.elapsed().as_secs_f64(),
        sim.vortices().len()
    );
    println!(
        "C_d {:.3} +- {:.3}, C_l {:.3} (rms {:.3}), C_m {:.4}, St {}",
        cd.mean,
        cd.window_spread,
        cl.mean,
        cl.rms,
        cm.mean,
        st.map_or("-".into(), |s| format!("{s:.3}"))
    );
    Ok(())
}
