//! `cargo xtask aero-from-vortex`: the project's default coefficient set, computed by the vortex
//! method for a fixed cylinder with a fixed rivulet (Section 4, h_r = 0.2, the paper's d/D = 0.1),
//! time-averaged at each rivulet angle, written as an `aero-data` CSV with its provenance
//! (command, parameters, code revision) and a JSON sidecar with the spread of the averages.
//!
//! alpha = phi: for a fixed rivulet in a wind along +x the angle of attack is the rivulet angle.

use std::path::{Path, PathBuf};

use aero_data::{AngleUnit, CoefficientTable, Provenance};
use rayon::prelude::*;
use serde::Serialize;
use vortex2d::driver::{FixedBodyRun, fixed_body};
use vortex2d::{RivuletMap, UpperSeparation, VortexParams};

use crate::XtaskError;
use crate::output::{revision, write_atomic};

/// The committed default coefficient file, relative to the workspace root.
pub const DEFAULT_FILE: &str = "crates/aero-data/data/vortex-hr0.2-phistar35.csv";

/// Arguments of `aero-from-vortex`.
#[derive(clap::Args, Clone)]
pub struct Args {
    /// Output CSV (default: the committed default set of aero-data).
    #[arg(long)]
    pub out: Option<PathBuf>,
    /// phi* of the upper-separation heuristic, degrees.
    #[arg(long, default_value_t = 35.0)]
    pub phi_star: f64,
    /// First rivulet angle, degrees (the paper's Fig. 23 starts at 20; the linear and coupled
    /// models need margin around phi0, so the default set starts at 0).
    #[arg(long, default_value_t = 0.0)]
    pub from: f64,
    /// Last rivulet angle, degrees (the paper's Fig. 23 ends at 100).
    #[arg(long, default_value_t = 120.0)]
    pub to: f64,
    /// Angle step, degrees.
    #[arg(long, default_value_t = 5.0)]
    pub step: f64,
    /// Start-up transient left out of the averages, s.
    #[arg(long, default_value_t = 0.5)]
    pub transient: f64,
    /// Averaging interval, s (the paper: about 1 s).
    #[arg(long, default_value_t = 1.0)]
    pub average: f64,
}

/// The set-up shared by every fixed-rivulet run: U = 10.5 m/s, R = 0.09 m, rho_a = 1.293.
pub const SPEED: f64 = 10.5;
/// Cable radius, m.
pub const RADIUS: f64 = 0.09;
/// Air density, kg/m^3.
pub const DENSITY: f64 = 1.293;
/// The relative rivulet height of the paper's runs.
pub const RIVULET_HEIGHT: f64 = 0.2;

/// The vortex parameters for phi* (degrees).
pub fn params_for(phi_star_deg: f64) -> VortexParams {
    VortexParams {
        upper_separation: UpperSeparation::RivuletHeuristic {
            phi_star: phi_star_deg.to_radians(),
        },
        ..VortexParams::default()
    }
}

/// One fixed-rivulet run at `phi_deg`.
pub fn run_at(
    phi_deg: f64,
    phi_star_deg: f64,
    transient: f64,
    average: f64,
) -> Result<FixedBodyRun, XtaskError> {
    let map = RivuletMap::new(RADIUS, RIVULET_HEIGHT, phi_deg.to_radians())?;
    fixed_body(
        map,
        params_for(phi_star_deg),
        DENSITY,
        SPEED,
        transient,
        average,
    )
    .map_err(|source| XtaskError::VortexRun { phi_deg, source })
}

/// The averaged set: angles (degrees) and the runs, computed in parallel.
pub fn sweep(args: &Args) -> Result<Vec<(f64, FixedBodyRun)>, XtaskError> {
    let n = ((args.to - args.from) / args.step).round() as usize + 1;
    let angles: Vec<f64> = (0..n).map(|k| args.from + args.step * k as f64).collect();
    angles
        .par_iter()
        .map(|&phi| {
            Ok((
                phi,
                run_at(phi, args.phi_star, args.transient, args.average)?,
            ))
        })
        .collect()
}

#[derive(Serialize)]
struct SpreadRow {
    phi_deg: f64,
    c_l: vortex2d::MeanEstimate,
    c_d: vortex2d::MeanEstimate,
    c_m: vortex2d::MeanEstimate,
    strouhal: Option<vortex2d::StrouhalEstimate>,
}

/// Build the table with provenance from a sweep.
pub fn table(args: &Args, runs: &[(f64, FixedBodyRun)]) -> Result<CoefficientTable, XtaskError> {
    let mut provenance = Provenance::new(
        "vortex2d: discrete-vortex model of Section 4, fixed cylinder with fixed rivulet",
    );
    provenance.method = format!(
        "computed; C_l, C_d, C_m time-averaged over {} s after a {} s transient at U = {SPEED} m/s",
        args.average, args.transient
    );
    provenance.angle_convention =
        "alpha = rivulet angle phi, clockwise from the upwind direction".into();
    provenance.units = "alpha in degrees; coefficients on 1/2 rho U^2 D (C_m on D^2)".into();
    let command: Vec<String> = std::env::args().skip(1).collect();
    provenance.set("command", format!("cargo xtask {}", command.join(" ")));
    provenance.set(
        "parameters",
        serde_json::to_string(&params_for(args.phi_star)).unwrap_or_default(),
    );
    provenance.set(
        "rivulet",
        format!("h_r = {RIVULET_HEIGHT}, R = {RADIUS} m, a = 0.25, b = 0.75"),
    );
    provenance.set("code_revision", revision());
    provenance.set("note", "the paper finds agreement with wind-tunnel data for 20-70 degrees (Fig. 23); not measured data");
    CoefficientTable::new(
        provenance,
        runs.iter().map(|(phi, _)| phi.to_radians()).collect(),
        runs.iter().map(|(_, r)| r.lift.mean).collect(),
        runs.iter().map(|(_, r)| r.drag.mean).collect(),
        runs.iter().map(|(_, r)| r.moment.mean).collect(),
    )
    .map_err(Into::into)
}

/// Run the command.
pub fn run(args: &Args) -> Result<(), XtaskError> {
    let root = Path::new(env!("CARGO_MANIFEST_DIR"))
        .parent()
        .map(Path::to_owned)
        .unwrap_or_default();
    let out = args.out.clone().unwrap_or_else(|| root.join(DEFAULT_FILE));
    let started = std::time::Instant::now();
    let runs = sweep(args)?;
    let table = table(args, &runs)?;
    write_atomic(&out, table.to_csv_string(AngleUnit::Deg).as_bytes())?;
    let spreads: Vec<SpreadRow> = runs
        .iter()
        .map(|(phi, r)| SpreadRow {
            phi_deg: *phi,
            c_l: r.lift,
            c_d: r.drag,
            c_m: r.moment,
            strouhal: r.strouhal,
        })
        .collect();
    let sidecar = out.with_extension("json");
    let text = serde_json::to_string_pretty(&spreads)?;
    write_atomic(&sidecar, text.as_bytes())?;
    eprintln!(
        "wrote {} and {} in {:.1} s",
        out.display(),
        sidecar.display(),
        started.elapsed().as_secs_f64()
    );
    Ok(())
}
