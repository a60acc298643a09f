//! `cargo xtask bench --fmm2d`: our FMM and Flatiron's fmm2d (PyPI `fmm2dpy`) on the same cloud in
//! one run, one thread each, and the error of both against the direct sum.
//!
//! The cloud is `stay_cable::vortex2d::kernel::clouds::annulus_with_images` (N vortices plus N images as
//! sources, the vortices as targets). It is written as raw little-endian f64 to
//! `target/fmm2d-compare/`, `xtask/scripts/fmm2d_compare.py` times `cfmm2d` there with
//! OMP_NUM_THREADS=1 and writes its values back. `--install-fmm2d` makes the virtual environment
//! `target/fmm2d-venv` with `numpy<2` (fmm2dpy is built against the 1.x ABI) and fmm2dpy.

use std::path::{Path, PathBuf};
use std::process::Command;
use std::time::Instant;

use stay_cable::num_complex::Complex64;
use stay_cable::vortex2d::kernel::clouds::{self, max_relative_error};
use stay_cable::vortex2d::kernel::direct::{self, Backend, Kernel};
use stay_cable::vortex2d::kernel::fmm::{self, FmmParams};

use super::run_tool;
use stay_cable_report::ReportError;

/// Targets on which both results are checked against the direct sum.
const CHECKED_TARGETS: usize = 2000;

/// Where the sum is evaluated.
#[derive(Debug, Clone, Copy, PartialEq, Eq)]
pub enum Points {
    /// At the N vortices (the velocities a step needs; fmm2d's `pgt=2`).
    Vortices,
    /// At all 2N sources, vortices and images (fmm2d's `pg=2`).
    AllSources,
}

impl Points {
    fn mode(self) -> &'static str {
        match self {
            Self::Vortices => "targets",
            Self::AllSources => "sources",
        }
    }

    /// How the report names it.
    pub fn describe(self) -> &'static str {
        match self {
            Self::Vortices => "at the N vortices",
            Self::AllSources => "at all 2N vortices and images",
        }
    }
}

/// What one comparison measured.
#[derive(Debug, Clone)]
pub struct Comparison {
    /// Vortices (sources are twice as many, with the images).
    pub vortices: usize,
    /// Where the sum was evaluated.
    pub points: Points,
    /// Requested tolerance of both.
    pub tolerance: f64,
    /// Our best time of three, s.
    pub ours_seconds: f64,
    /// fmm2d's best time of three, s.
    pub theirs_seconds: f64,
    /// Our max error over the checked points, relative to the largest |S| there.
    pub ours_error: f64,
    /// fmm2d's error, the same way.
    pub theirs_error: f64,
    /// The fmm2dpy version.
    pub version: String,
}

fn venv(target: &Path) -> PathBuf {
    target.join("fmm2d-venv")
}

fn python(target: &Path) -> PathBuf {
    venv(target).join("bin").join("python")
}

/// Make the virtual environment with fmm2dpy (needs python3 and the package index).
///
/// # Errors
/// When python3, venv or pip fail.
pub fn install(target: &Path) -> Result<(), ReportError> {
    run_tool(
        Command::new("python3")
            .arg("-m")
            .arg("venv")
            .arg(venv(target)),
    )?;
    run_tool(
        Command::new(python(target))
            .args(["-m", "pip", "install", "--quiet", "numpy<2", "fmm2dpy"]),
    )
}

fn write_f64(path: &Path, values: impl Iterator<Item = f64>) -> Result<(), ReportError> {
    let bytes: Vec<u8> = values.flat_map(f64::to_le_bytes).collect();
    stay_cable_report::output::write_atomic(path, &bytes)
}

fn read_f64(path: &Path) -> Result<Vec<f64>, ReportError> {
    let bytes = std::fs::read(path).map_err(|source| ReportError::Read {
        path: path.to_owned(),
        source,
    })?;
    Ok(bytes
        .chunks_exact(8)
        .map(|c| f64::from_le_bytes([c[0], c[1], c[2], c[3], c[4], c[5], c[6], c[7]]))
        .collect())
}

/// Compare at `vortices` with `tolerance`, for each of `points`; `None` when the virtual
/// environment is missing.
///
/// # Errors
/// When the script fails or its output cannot be read.
pub fn compare(
    root: &Path,
    target: &Path,
    vortices: usize,
    tolerance: f64,
    points: &[Points],
) -> Result<Option<Vec<Comparison>>, ReportError> {
    if !python(target).exists() {
        return Ok(None);
    }
    let cloud = clouds::annulus_with_images(vortices, 0.09, 7);
    let folder = target.join("fmm2d-compare");
    std::fs::create_dir_all(&folder).map_err(|source| ReportError::Write {
        path: folder.clone(),
        source,
    })?;
    let sources = cloud.sources.all();
    write_f64(
        &folder.join("sources.f64"),
        (0..sources.g.len()).flat_map(|j| [sources.x[j], sources.y[j], sources.g[j]]),
    )?;
    write_f64(
        &folder.join("targets.f64"),
        cloud.targets.iter().flat_map(|t| [t.re, t.im]),
    )?;
    let all_sources: Vec<Complex64> = (0..cloud.sources.len())
        .map(|j| cloud.sources.position(j))
        .collect();
    let single = rayon::ThreadPoolBuilder::new().num_threads(1).build()?;
    let params = FmmParams::default().with_tolerance(tolerance);
    let mut out = Vec::new();
    for &kind in points {
        let at: &[Complex64] = match kind {
            Points::Vortices => &cloud.targets,
            Points::AllSources => &all_sources,
        };
        let mut ours = Vec::new();
        let mut ours_seconds = f64::INFINITY;
        for _ in 0..3 {
            let start = Instant::now();
            single.install(|| {
                fmm::cauchy_sum(&cloud.sources, at, Kernel::SINGULAR, &params, &mut ours);
            });
            ours_seconds = ours_seconds.min(start.elapsed().as_secs_f64());
        }
        run_tool(
            Command::new(python(target))
                .env("OMP_NUM_THREADS", "1")
                .arg(root.join("xtask/scripts/fmm2d_compare.py"))
                .arg(&folder)
                .arg(tolerance.to_string())
                .arg("3")
                .arg(kind.mode()),
        )?;
        let json_path = folder.join(format!("fmm2d-{}.json", kind.mode()));
        let text = std::fs::read_to_string(&json_path).map_err(|source| ReportError::Read {
            path: json_path.clone(),
            source,
        })?;
        let json: serde_json::Value = serde_json::from_str(&text)?;
        let theirs_seconds = json["seconds"]
            .as_f64()
            .ok_or_else(|| ReportError::Incomplete {
                path: json_path.clone(),
                missing: "no \"seconds\"".into(),
            })?;
        let values_path = folder.join(format!("fmm2d-{}.f64", kind.mode()));
        let theirs: Vec<Complex64> = read_f64(&values_path)?
            .chunks_exact(2)
            .map(|c| Complex64::new(c[0], c[1]))
            .collect();
        if theirs.len() != at.len() {
            return Err(ReportError::Incomplete {
                path: values_path,
                missing: format!("{} values for {} points", theirs.len(), at.len()),
            });
        }
        let stride = (at.len() / CHECKED_TARGETS).max(1);
        let checked: Vec<usize> = (0..at.len()).step_by(stride).collect();
        let check_points: Vec<Complex64> = checked.iter().map(|&i| at[i]).collect();
        let mut exact = Vec::new();
        direct::cauchy_sum(
            &cloud.sources,
            &check_points,
            Kernel::SINGULAR,
            Backend::Auto,
            &mut exact,
        );
        let pick = |values: &[Complex64]| checked.iter().map(|&i| values[i]).collect::<Vec<_>>();
        out.push(Comparison {
            vortices,
            points: kind,
            tolerance,
            ours_seconds,
            theirs_seconds,
            ours_error: max_relative_error(&pick(&ours), &exact),
            theirs_error: max_relative_error(&pick(&theirs), &exact),
            version: json["version"].as_str().unwrap_or("unknown").to_owned(),
        });
    }
    Ok(Some(out))
}
