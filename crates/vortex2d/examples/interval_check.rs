//! Are a single run's batch-means intervals honest? Independent start-ups of the same fixed
//! rivulet flow (the start-up angle spread over 2-8 degrees, [`vortex2d::driver::startup_ensemble`])
//! give the scatter of the mean directly; this prints, per coefficient, the members' standard
//! deviation of the mean beside the mean batch-means standard error of one run, and their ratio
//! with its 95 % range from the members' count (a sample standard deviation of n values has a
//! relative standard error of about 1 / sqrt(2 (n - 1))):
//!
//! ```text
//! cargo run --release -p vortex2d --example interval_check -- MEMBERS SECONDS TRANSIENT DEG...
//! ```
//!
//! The default set's runs: h_r = 0.2, phi* = 35 degrees, U = 10.5 m/s, R = 0.09 m, 0.05 R/U,
//! 0.5 s start-up and 7 s averaged (`8 7.5 0.5 40 65`).
#![allow(clippy::print_stdout)]

use vortex2d::driver::{FixedBodyRun, fixed_body_all, startup_ensemble};
use vortex2d::{Averaging, Flow, MeanEstimate, RivuletMap, VortexParams};

/// One coefficient's estimate of a run.
type Pick = fn(&FixedBodyRun) -> &MeanEstimate;

fn main() -> Result<(), vortex2d::VortexError> {
    let args: Vec<String> = std::env::args().skip(1).collect();
    let number =
        |k: usize, default: f64| args.get(k).and_then(|s| s.parse().ok()).unwrap_or(default);
    let members = number(0, 8.0) as usize;
    let seconds = number(1, 7.5);
    let transient = number(2, 0.5);
    let angles: Vec<f64> = if args.len() > 3 {
        args[3..].iter().filter_map(|s| s.parse().ok()).collect()
    } else {
        vec![40.0, 65.0]
    };
    let started = std::time::Instant::now();
    println!(
        "{members} start-ups per angle, {transient} s start-up, {} s averaged, 0.05 R/U",
        seconds - transient
    );
    println!(
        "| phi (deg) | coefficient | mean of the members | sd of the members' means | mean batch-means se | ratio (95 % range) |"
    );
    println!("|---|---|---|---|---|---|");
    for phi in angles {
        let map = RivuletMap::new(0.09, 0.2, phi.to_radians())?;
        let runs = fixed_body_all(
            map,
            &startup_ensemble(VortexParams::default(), members),
            Flow::new(1.293, 10.5),
            Averaging {
                transient,
                average: seconds - transient,
            },
        )?;
        let n = runs.len() as f64;
        let spread = 1.0 / (2.0 * (n - 1.0)).sqrt();
        let pick: [(&str, Pick); 3] = [
            ("C_l", |r| &r.lift),
            ("C_d", |r| &r.drag),
            ("C_m", |r| &r.moment),
        ];
        for (name, get) in pick {
            let means: Vec<f64> = runs.iter().map(|r| get(r).mean).collect();
            let mean = means.iter().sum::<f64>() / n;
            let sd = (means.iter().map(|m| (m - mean).powi(2)).sum::<f64>() / (n - 1.0)).sqrt();
            let se = runs.iter().map(|r| get(r).std_error).sum::<f64>() / n;
            let ratio = sd / se;
            println!(
                "| {phi} | {name} | {mean:.4} | {sd:.4} | {se:.4} | {ratio:.2} ({:.2}-{:.2}) |",
                ratio * (1.0 - 1.96 * spread).max(0.0),
                ratio * (1.0 + 1.96 * spread)
            );
        }
    }
    println!("{:.0} s wall", started.elapsed().as_secs_f64());
    Ok(())
}
