//! `cargo xtask bench`: run the criterion benchmarks and print analyses per second and vortex
//! interactions per second.
//!
//! Criterion writes its estimates to `target/criterion/<group>/<name>/new/estimates.json`; this
//! command reads the mean time per iteration from there, so the printed rates are exactly
//! criterion's measurement of this run.

use std::path::{Path, PathBuf};
use std::process::Command;

use crate::XtaskError;

/// Arguments of `bench`.
#[derive(clap::Args)]
pub struct Args {
    /// Skip running criterion; only summarise the last results.
    #[arg(long)]
    no_run: bool,
}

fn workspace_root() -> PathBuf {
    Path::new(env!("CARGO_MANIFEST_DIR"))
        .parent()
        .map(Path::to_owned)
        .unwrap_or_default()
}

/// Mean time per iteration in seconds from a criterion estimates file.
fn mean_seconds(target: &Path, group: &str, name: &str) -> Result<f64, XtaskError> {
    let path = target
        .join("criterion")
        .join(group)
        .join(name)
        .join("new/estimates.json");
    let text = std::fs::read_to_string(&path)
        .map_err(|e| XtaskError::Failed(format!("cannot read {}: {e}", path.display())))?;
    let json: serde_json::Value =
        serde_json::from_str(&text).map_err(|e| XtaskError::Failed(e.to_string()))?;
    json["mean"]["point_estimate"]
        .as_f64()
        .map(|ns| ns * 1e-9)
        .ok_or_else(|| XtaskError::Failed(format!("{}: no mean estimate", path.display())))
}

/// Run the command.
pub fn run(args: &Args) -> Result<(), XtaskError> {
    let root = workspace_root();
    if !args.no_run {
        let cargo = std::env::var("CARGO").unwrap_or_else(|_| "cargo".into());
        for (package, bench) in [("cable-linear", "analysis"), ("vortex2d", "kernel")] {
            let status = Command::new(&cargo)
                .current_dir(&root)
                .args(["bench", "-p", package, "--bench", bench])
                .status()
                .map_err(|e| XtaskError::Failed(format!("cannot run cargo bench: {e}")))?;
            if !status.success() {
                return Err(XtaskError::Failed(format!(
                    "cargo bench -p {package} failed: {status}"
                )));
            }
        }
    }
    let target =
        std::env::var_os("CARGO_TARGET_DIR").map_or_else(|| root.join("target"), PathBuf::from);
    let single = mean_seconds(&target, "linear", "analysis")?;
    let sweep = mean_seconds(&target, "linear", "sweep_200x200")?;
    let threads = std::thread::available_parallelism().map_or(1, |n| n.get());
    let sweep_rate = 40_000.0 / sweep;
    let kernel: Vec<(usize, f64)> = [100usize, 1000, 4000, 10_000]
        .iter()
        .map(|&n| mean_seconds(&target, "vortex_kernel", &n.to_string()).map(|t| (n, t)))
        .collect::<Result<_, _>>()?;
    let vortex_step = mean_seconds(&target, "vortex_step", "developed_wake")?;
    #[allow(clippy::print_stdout)] // the command's output
    {
        for (n, t) in &kernel {
            let interactions = 2.0 * (*n as f64).powi(2);
            println!(
                "vortex kernel, N = {n:>5} (+ images): {t:.3e} s => {:.3e} interactions/s on {threads} threads",
                interactions / t
            );
        }
        println!(
            "one vortex step (developed wake, h_r = 0.2): {:.3} ms",
            vortex_step * 1e3
        );
        println!(
            "one full analysis (build G, eigen-decompose, delta): {:.3} us",
            single * 1e6
        );
        println!("  => {:.3e} analyses per second on one core", 1.0 / single);
        println!(
            "200 x 200 (U, R_c) sweep: {:.4} s on {threads} threads",
            sweep
        );
        println!(
            "  => {:.3e} analyses per second; {:.2} x the single-core rate (same run)",
            sweep_rate,
            sweep_rate * single
        );
    }
    Ok(())
}
