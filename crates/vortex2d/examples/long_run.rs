//! A long fixed-body run from the command line, printing the averages with their 95 % intervals,
//! the Strouhal number and the shedding diagnostics:
//!
//! ```text
//! cargo run --release -p vortex2d --example long_run -- [h_r] [phi_deg] [dT] [seconds] [original]
//! ```
//!
//! defaults 0 (plain cylinder), 0, Delta T = 0.05 R/U, 8 s (1 s of it start-up transient);
//! `original` runs the shedding rules of the original model. U = 10.5 m/s, R = 0.09 m.
#![allow(clippy::print_stdout)]

use vortex2d::{RivuletMap, VortexParams, driver};

fn arg(k: usize, default: f64) -> f64 {
    std::env::args()
        .nth(k)
        .and_then(|s| s.parse().ok())
        .unwrap_or(default)
}

fn main() -> Result<(), vortex2d::VortexError> {
    let (h_r, phi, factor, seconds) = (arg(1, 0.0), arg(2, 0.0), arg(3, 0.05), arg(4, 8.0));
    let original = std::env::args().nth(5).is_some_and(|a| a == "original");
    let map = RivuletMap::new(0.09, h_r, phi.to_radians())?;
    let mut params = if original {
        VortexParams::original()
    } else {
        VortexParams::default()
    };
    if h_r == 0.0 {
        params = params.with_plain_cylinder();
    }
    let params = params.with_time_step(factor);
    let started = std::time::Instant::now();
    let run = driver::fixed_body(
        map,
        params,
        vortex2d::Flow::new(1.293, 10.5),
        vortex2d::Averaging {
            transient: 1.0,
            average: seconds - 1.0,
        },
    )?;
    let d = &run.diagnostics;
    let e = |m: &vortex2d::MeanEstimate| format!("{:.4} +- {:.4}", m.mean, m.ci95);
    println!(
        "h_r {h_r}, phi {phi} deg, dT {factor} R/U: {} steps in {:.1} s wall ({:.3} ms/step), {} vortices at the end",
        run.records.len(),
        started.elapsed().as_secs_f64(),
        1e3 * started.elapsed().as_secs_f64() / run.records.len() as f64,
        run.final_vortex_count
    );
    println!(
        "C_d {}  C_l {}  C_m {}  rms C_l {}  (tau_int of C_d {:.1} steps)",
        e(&run.drag),
        e(&run.lift),
        e(&run.moment),
        e(&run.lift_rms),
        run.drag.autocorrelation_samples
    );
    if let Some(st) = run.strouhal {
        println!(
            "St centroid {:.4} +- {:.4}, peak {:.4} (resolution {:.4})",
            st.centroid, st.ci95, st.peak, st.resolution
        );
    }
    println!(
        "zeta upper {:.2} lower {:.2} deg; |u_s|/U {:.4} / {:.4}; shed {:.4} / {:.4} U^2; absorbed {:.2e}, far {:.4}, lost {:.2e}, merged {:.4} U^2; cuts {:.1}/s; cut-jump C_d {:.4}; birth C_d {}; fallbacks {}; budget residual {:.1e}",
        d.zeta[0].mean.to_degrees(),
        d.zeta[1].mean.to_degrees(),
        d.slip[0].mean,
        d.slip[1].mean,
        d.shed_rate[0],
        d.shed_rate[1],
        d.absorbed_rate,
        d.far_field_rate,
        d.lost_at_cuts_rate,
        d.merged_rate,
        d.cut_frequency,
        d.cut_jump_c_d,
        e(&d.birth_c_d),
        d.separation_fallbacks,
        d.budget.residual()
    );
    Ok(())
}
