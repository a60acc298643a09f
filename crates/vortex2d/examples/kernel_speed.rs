//! Quick timing and errors of the summation paths on a reference cloud (use one thread with
//! RAYON_NUM_THREADS=1):
//!
//! ```text
//! cargo run --release -p vortex2d --example kernel_speed -- N [square|annulus] [leaf] [theta]
//! ```
//!
//! Prints the direct-sum rate, the FMM time and error at three tolerances (singular kernel), the
//! difference of the FMM from the all-blob direct sum for a Krasny core 0.05 (far pairs become
//! point vortices) and the FMM error for a Rankine core 0.05 (exact beyond the core).
#![allow(clippy::print_stdout, clippy::unwrap_used)]

use std::time::Instant;

use vortex2d::kernel::clouds::{self, max_relative_error};
use vortex2d::kernel::direct::{self, Backend, CoreModel, Kernel};
use vortex2d::kernel::fmm::{self, FmmParams};

fn main() {
    let args: Vec<String> = std::env::args().collect();
    let n: usize = args.get(1).and_then(|s| s.parse().ok()).unwrap_or(4000);
    let cloud = match args.get(2).map(String::as_str) {
        Some("annulus") => clouds::annulus_with_images(n, 1.0, 1),
        _ => clouds::uniform_square(n, 1),
    };
    let defaults = FmmParams::default();
    let leaf_size = args
        .get(3)
        .and_then(|s| s.parse().ok())
        .unwrap_or(defaults.leaf_size);
    let theta = args
        .get(4)
        .and_then(|s| s.parse().ok())
        .unwrap_or(defaults.theta);
    // errors on (at most) the first 2000 targets
    let checked = cloud.targets.len().min(2000);
    let direct_on_checked = |kernel: Kernel| {
        let mut out = Vec::new();
        direct::cauchy_sum(
            &cloud.sources,
            &cloud.targets[..checked],
            kernel,
            Backend::Auto,
            &mut out,
        );
        out
    };
    let fmm_timed = |kernel: Kernel, tolerance: f64| {
        let params = defaults
            .with_tolerance(tolerance)
            .with_leaf_size(leaf_size)
            .with_theta(theta);
        let mut out = Vec::new();
        let start = Instant::now();
        fmm::cauchy_sum(&cloud.sources, &cloud.targets, kernel, &params, &mut out);
        (
            start.elapsed().as_secs_f64(),
            out[..checked].to_vec(),
            params.order(),
        )
    };
    let start = Instant::now();
    let reference = direct_on_checked(Kernel::SINGULAR);
    let t = start.elapsed().as_secs_f64();
    let pairs = (cloud.sources.len() * checked) as f64;
    println!(
        "direct {:8} {t:.3e} s for {checked} targets: {:.3e} interactions/s",
        Backend::Auto.name(),
        pairs / t
    );
    for tolerance in [1e-3, 1e-6, 1e-9] {
        let (t, values, order) = fmm_timed(Kernel::SINGULAR, tolerance);
        println!(
            "fmm tolerance {tolerance:.0e} p {order:2} {t:.3e} s  max error {:.2e}",
            max_relative_error(&values, &reference)
        );
    }
    for model in [CoreModel::Krasny, CoreModel::Rankine] {
        let kernel = Kernel::new(model, 0.05);
        let (t, values, _) = fmm_timed(kernel, defaults.tolerance);
        println!(
            "fmm with a {model:?} core 0.05: {t:.3e} s, max difference from the direct sum {:.2e}",
            max_relative_error(&values, &direct_on_checked(kernel))
        );
    }
}
