//! `cargo xtask bench`: run the criterion benchmarks and print analyses per second, the time and
//! size of a 1e6-point sweep table as Parquet and as CSV, the strip model's and the rain's both-ways runs' times, vortex
//! interactions per second by instruction set and path, the speed-ups over the scalar loop and
//! the crossover of the direct sum and the FMM, all from this one run; with `--fmm2d`, also our FMM against Flatiron's fmm2d
//! ([`fmm2d`]).
//!
//! Criterion writes its estimates to `target/criterion/<group>/<name>/new/estimates.json`; this
//! command reads the mean time per iteration from there, so the printed rates are exactly
//! criterion's measurement of this run.

pub mod fmm2d;

use std::path::{Path, PathBuf};
use std::process::Command;

use stay_cable_report::ReportError;

/// Vortex counts of the `direct` and `fmm` groups (as in crates/vortex2d/benches/kernel.rs).
const SIZES: [usize; 12] = [
    100, 300, 1000, 2000, 3000, 4000, 5000, 7000, 10_000, 100_000, 300_000, 1_000_000,
];

/// Targets summed by the `direct` group above 1e4 vortices.
const DIRECT_TARGET_CAP: usize = 2048;

/// Arguments of `bench`.
#[derive(clap::Args)]
pub struct Args {
    /// Skip running criterion; only summarise the last results.
    #[arg(long)]
    no_run: bool,
    /// Compare our FMM with fmm2d (needs the virtual environment of `--install-fmm2d`).
    #[arg(long)]
    fmm2d: bool,
    /// Make the fmm2d virtual environment (target/fmm2d-venv) first; implies `--fmm2d`.
    #[arg(long)]
    install_fmm2d: bool,
    /// Vortex count of the fmm2d comparison.
    #[arg(long, default_value_t = 100_000)]
    fmm2d_vortices: usize,
    /// Only the vortex-kernel benchmarks (not the linear analyses).
    #[arg(long)]
    kernel_only: bool,
}

pub(crate) fn workspace_root() -> PathBuf {
    Path::new(env!("CARGO_MANIFEST_DIR"))
        .parent()
        .map(Path::to_owned)
        .unwrap_or_default()
}

/// Mean time per iteration in seconds from a criterion estimates file.
fn mean_seconds(target: &Path, group: &str, name: &str) -> Result<f64, ReportError> {
    let path = target
        .join("criterion")
        .join(group)
        .join(name)
        .join("new/estimates.json");
    let text = std::fs::read_to_string(&path).map_err(|source| ReportError::Read {
        path: path.clone(),
        source,
    })?;
    let json: serde_json::Value = serde_json::from_str(&text)?;
    json["mean"]["point_estimate"]
        .as_f64()
        .map(|ns| ns * 1e-9)
        .ok_or(ReportError::Incomplete {
            path,
            missing: "no mean estimate".into(),
        })
}

/// Run `command`, failing with its command line when it cannot start or exits with failure.
pub(crate) fn run_tool(command: &mut Command) -> Result<(), ReportError> {
    let program = format!("{command:?}");
    let status = command.status().map_err(|source| ReportError::Spawn {
        program: program.clone(),
        source,
    })?;
    if status.success() {
        Ok(())
    } else {
        Err(ReportError::Tool { program, status })
    }
}

fn run_criterion(root: &Path, package: &str, bench: &str) -> Result<(), ReportError> {
    let cargo = std::env::var("CARGO").unwrap_or_else(|_| "cargo".into());
    run_tool(
        Command::new(&cargo)
            .current_dir(root)
            .args(["bench", "-p", package, "--bench", bench]),
    )
}

/// Run the command.
pub fn run(args: &Args) -> Result<(), ReportError> {
    let root = workspace_root();
    let target =
        std::env::var_os("CARGO_TARGET_DIR").map_or_else(|| root.join("target"), PathBuf::from);
    if args.install_fmm2d {
        fmm2d::install(&target)?;
    }
    if !args.no_run {
        if !args.kernel_only {
            run_criterion(&root, "cable-linear", "analysis")?;
            run_criterion(&root, "stay-cable", "assess")?;
            run_criterion(&root, "stay-cable", "strip")?;
            run_criterion(&root, "stay-cable", "rain")?;
            run_criterion(&root, "stay-cable-report", "sweep_write")?;
            run_criterion(&root, "film", "steady")?;
        }
        run_criterion(&root, "vortex2d", "kernel")?;
    }
    if !args.kernel_only {
        print_linear(&target)?;
        let inventory = mean_seconds(&target, "assess", "inventory_200x3x60")?;
        print_line(&format!(
            "cable assessment, 200 cables x 3 modes x 60 speeds with the damping search: {inventory:.3} s on {} threads",
            std::thread::available_parallelism().map_or(1, |n| n.get())
        ));
        let strip_speed = mean_seconds(&target, "strip", "one_speed_50x5")?;
        let strip_tenth = mean_seconds(&target, "strip", "inventory_20x3x60")?;
        let strip_run = mean_seconds(&target, "strip", "run_60s_50x5")?;
        print_line(&format!(
            "strip model: one speed of 50 strips x 5 modes {:.2} ms (target < 10 ms); a 60-s quasi-steady run of it {strip_run:.2} s (target < 10 s); 20 cables x 3 modes x 60 speeds with 40 strips {strip_tenth:.2} s on {} threads, so the 200-cable inventory in about {:.0} s (target < 60 s on 2 cores)",
            1e3 * strip_speed,
            std::thread::available_parallelism().map_or(1, |n| n.get()),
            10.0 * strip_tenth
        ));
        let fixed_point = mean_seconds(&target, "rain", "self_consistent_one_speed")?;
        let fixed_cylinder = mean_seconds(&target, "rain", "fixed_cylinder_1s")?;
        let moving = mean_seconds(&target, "rain", "moving_cable_6s")?;
        print_line(&format!(
            "rain both ways: the self-consistent rivulet at one speed {fixed_point:.2} s (target < 2 s); the film and the flow on a fixed cylinder, 1 s after 0.5 s of start-up {fixed_cylinder:.1} s (the 10-s run's target < 300 s); the film on the moving cable, 6 s {moving:.1} s (the 60-s run's target < 600 s)"
        ));
        print_sweep_write(&target)?;
        let film = mean_seconds(&target, "film", "steady_256")?;
        let slice = mean_seconds(&target, "film", "rain_map_5x20")?;
        print_line(&format!(
            "steady film (reference problem, 256 cells, one core): {film:.3} s (target < 1 s); (U, rain) map: a tenth (5 x 20) in {slice:.2} s on {} threads, so the 50 x 20 map in about {:.0} s (target < 60 s on 2 cores)",
            std::thread::available_parallelism().map_or(1, |n| n.get()),
            10.0 * slice
        ));
    }
    print_kernel(&target)?;
    if args.fmm2d || args.install_fmm2d {
        match fmm2d::compare(
            &root,
            &target,
            args.fmm2d_vortices,
            1e-6,
            &[fmm2d::Points::Vortices, fmm2d::Points::AllSources],
        )? {
            Some(rows) => {
                for c in rows {
                    print_line(&format!(
                        "FMM vs fmm2dpy {} (N = {} vortices + images, sum {}, tolerance {:e}, one thread each, same run):\n  ours {:.3} s (max error {:.2e}), fmm2d {:.3} s (max error {:.2e}) => ours is {:.2} x faster",
                        c.version,
                        c.vortices,
                        c.points.describe(),
                        c.tolerance,
                        c.ours_seconds,
                        c.ours_error,
                        c.theirs_seconds,
                        c.theirs_error,
                        c.theirs_seconds / c.ours_seconds
                    ));
                }
            }
            None => print_line(
                "fmm2d comparison: not available (run `cargo xtask bench --install-fmm2d` once)",
            ),
        }
    }
    Ok(())
}

/// The sweep table writers (crates/stay-cable-report/benches/sweep_write.rs): time per write, sizes, their ratio.
fn print_sweep_write(target: &Path) -> Result<(), ReportError> {
    let parquet = mean_seconds(target, "sweep_write", "parquet_1e6")?;
    let csv = mean_seconds(target, "sweep_write", "csv_1e6")?;
    let size = |name: &str| -> Result<f64, ReportError> {
        let path = target.join("tmp/sweep-bench").join(name);
        std::fs::metadata(&path)
            .map(|m| m.len() as f64)
            .map_err(|source| ReportError::Read { path, source })
    };
    let (parquet_size, csv_size) = (size("sweep-1e6.parquet")?, size("sweep-1e6.csv")?);
    print_line(&format!(
        "sweep table of 1e6 points: Parquet {parquet:.3} s per write, {:.1} MB; CSV {csv:.3} s, {:.1} MB\n  => the Parquet file is {:.2} x smaller (target: under 1 s, at least 3 x)",
        parquet_size * 1e-6,
        csv_size * 1e-6,
        csv_size / parquet_size
    ));
    Ok(())
}

#[allow(clippy::print_stdout)] // the command's output
fn print_line(line: &str) {
    println!("{line}");
}

fn print_linear(target: &Path) -> Result<(), ReportError> {
    let single = mean_seconds(target, "linear", "analysis")?;
    let sweep = mean_seconds(target, "linear", "sweep_200x200")?;
    let threads = std::thread::available_parallelism().map_or(1, |n| n.get());
    let sweep_rate = 40_000.0 / sweep;
    print_line(&format!(
        "one full analysis (build G, eigen-decompose, delta): {:.3} us\n  => {:.3e} analyses per second on one core",
        single * 1e6,
        1.0 / single
    ));
    let sign = mean_seconds(target, "linear", "sign_only")?;
    print_line(&format!(
        "one sign-only decision (build G, Routh criterion): {:.3} us\n  => {:.3e} per second on one core, {:.1} x the full analysis (same run)",
        sign * 1e6,
        1.0 / sign,
        single / sign
    ));
    print_line(&format!(
        "200 x 200 (U, R_c) sweep: {sweep:.4} s on {threads} threads\n  => {sweep_rate:.3e} analyses per second; {:.2} x the single-core rate (same run)",
        sweep_rate * single
    ));
    Ok(())
}

/// Full-sum time of the direct path at `n` (the capped sizes scaled by N / targets).
fn direct_full_seconds(target: &Path, n: usize) -> Result<f64, ReportError> {
    let t = mean_seconds(target, "direct", &n.to_string())?;
    Ok(if n > 10_000 {
        t * n as f64 / DIRECT_TARGET_CAP as f64
    } else {
        t
    })
}

/// The vortex count where the FMM becomes faster, interpolated in log-log between the sizes.
fn crossover(direct: &[(usize, f64)], fmm: &[(usize, f64)]) -> Option<f64> {
    let ratio: Vec<(f64, f64)> = direct
        .iter()
        .zip(fmm)
        .map(|(&(n, d), &(_, f))| ((n as f64).ln(), (f / d).ln()))
        .collect();
    ratio
        .windows(2)
        .find(|w| w[0].1 >= 0.0 && w[1].1 < 0.0)
        .map(|w| (w[0].0 + (w[1].0 - w[0].0) * w[0].1 / (w[0].1 - w[1].1)).exp())
}

fn print_kernel(target: &Path) -> Result<(), ReportError> {
    let n = 4000.0f64;
    let pairs = 2.0 * n * n;
    let scalar = mean_seconds(target, "direct_backends", "scalar")?;
    print_line(&format!(
        "direct sum, N = 4000 vortices + images, one thread ({:.1e} interactions):",
        pairs
    ));
    for backend in ["scalar", "avx2", "avx512"] {
        if let Ok(t) = mean_seconds(target, "direct_backends", backend) {
            print_line(&format!(
                "  {backend:>6}: {:.3e} interactions/s, {:.2} x the scalar loop",
                pairs / t,
                scalar / t
            ));
        }
    }
    let best = ["avx512", "avx2", "scalar"]
        .iter()
        .find_map(|b| mean_seconds(target, "direct_backends", b).ok())
        .unwrap_or(scalar);
    let threads = std::thread::available_parallelism().map_or(1, |n| n.get());
    let parallel = mean_seconds(target, "direct_threads", "4000")?;
    print_line(&format!(
        "  best backend on {threads} threads: {:.3e} interactions/s, {:.2} x one thread",
        pairs / parallel,
        best / parallel
    ));
    let direct: Vec<(usize, f64)> = SIZES
        .iter()
        .map(|&n| direct_full_seconds(target, n).map(|t| (n, t)))
        .collect::<Result<_, _>>()?;
    let fmm: Vec<(usize, f64)> = SIZES
        .iter()
        .map(|&n| mean_seconds(target, "fmm", &n.to_string()).map(|t| (n, t)))
        .collect::<Result<_, _>>()?;
    print_line(
        "direct sum and FMM (tolerance 1e-6), one thread, N vortices + N images onto the N vortices:",
    );
    print_line("        N    direct s   direct int/s       fmm s     fmm/direct");
    for (&(n, d), &(_, f)) in direct.iter().zip(&fmm) {
        let note = if n > 10_000 {
            " (direct from 2048 targets)"
        } else {
            ""
        };
        print_line(&format!(
            "  {n:>7}  {d:>10.3e}  {:>13.3e}  {f:>10.3e}  {:>9.3}{note}",
            2.0 * (n as f64).powi(2) / d,
            f / d
        ));
    }
    match crossover(&direct, &fmm) {
        Some(n) => print_line(&format!(
            "  crossover: the FMM is faster from N = {n:.0} vortices"
        )),
        None => print_line("  crossover: not found in the measured range"),
    }
    let fmm_one = mean_seconds(target, "fmm", "100000")?;
    let fmm_all = mean_seconds(target, "fmm_threads", "100000")?;
    print_line(&format!(
        "  FMM at N = 100000 on {threads} threads: {fmm_all:.3e} s, {:.2} x one thread",
        fmm_one / fmm_all
    ));
    let step = mean_seconds(target, "vortex_step", "developed_wake")?;
    print_line(&format!(
        "one vortex step (developed wake, h_r = 0.2): {:.3} ms",
        step * 1e3
    ));
    Ok(())
}
