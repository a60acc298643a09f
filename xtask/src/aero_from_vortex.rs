//! `cargo xtask aero-from-vortex`: the project's default coefficient set, computed by the vortex
//! method for a fixed cylinder with a fixed rivulet (Section 4, h_r = 0.2, the paper's d/D = 0.1),
//! time-averaged at each rivulet angle, written as an `aero-data` CSV with interval columns and
//! its provenance (command, parameters, run lengths, interval rule, code revision), and a JSON
//! sidecar with every estimate behind it.
//!
//! alpha = phi: for a fixed rivulet in a wind along +x the angle of attack is the rivulet angle.
//!
//! **The interval of each value** (docs/vortex2d.md, "The default coefficient set") combines the
//! statistical and the discretisation error. At each angle the flow is run at the converged
//! Delta T (0.05 R/U, the value tabulated) and at twice that step. The statistical part is the
//! batch-means 95 % half-width of the fine run; the discretisation part is Roache's grid
//! convergence index for two solutions, GCI = F_s |f_fine - f_coarse| / (r^p - 1) with the
//! two-grid safety factor F_s = 3, r = 2 and p = 1 (the order observed in the convergence study),
//! i.e. 3 |f_fine - f_coarse|. They are independent, so the half-width written is
//! sqrt(ci_stat^2 + GCI^2).

use std::path::{Path, PathBuf};

use aero_data::{AngleUnit, CoefficientIntervals, CoefficientTable, Provenance};
use rayon::prelude::*;
use serde::Serialize;
use vortex2d::driver::{FixedBodyRun, fixed_body};
use vortex2d::{MeanEstimate, RivuletMap, UpperSeparation, VortexParams};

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
    /// Averaging interval, s (7 s: about 100 shedding periods).
    #[arg(long, default_value_t = 7.0)]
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
/// Roache's safety factor for a two-solution grid convergence index.
pub const GCI_SAFETY: f64 = 3.0;
/// The order of convergence in Delta T assumed by the GCI (observed in the convergence study).
pub const GCI_ORDER: f64 = 1.0;

/// The vortex parameters for phi* (degrees): the converged defaults with the rivulet heuristic.
pub fn params_for(phi_star_deg: f64) -> VortexParams {
    VortexParams {
        upper_separation: UpperSeparation::RivuletHeuristic {
            phi_star: phi_star_deg.to_radians(),
        },
        ..VortexParams::default()
    }
}

/// One fixed-rivulet run at `phi_deg` with `params`.
pub fn run_with(
    phi_deg: f64,
    params: VortexParams,
    transient: f64,
    average: f64,
) -> Result<FixedBodyRun, XtaskError> {
    let map = RivuletMap::new(RADIUS, RIVULET_HEIGHT, phi_deg.to_radians())?;
    fixed_body(map, params, DENSITY, SPEED, transient, average)
        .map_err(|source| XtaskError::VortexRun { phi_deg, source })
}

/// One fixed-rivulet run at `phi_deg` with the default parameters for `phi_star_deg`.
pub fn run_at(
    phi_deg: f64,
    phi_star_deg: f64,
    transient: f64,
    average: f64,
) -> Result<FixedBodyRun, XtaskError> {
    run_with(phi_deg, params_for(phi_star_deg), transient, average)
}

/// The angles of a sweep, degrees.
fn angles(args: &Args) -> Vec<f64> {
    let n = ((args.to - args.from) / args.step).round() as usize + 1;
    (0..n).map(|k| args.from + args.step * k as f64).collect()
}

/// One tabulated value: the fine-step estimate, the coarse-step mean and the interval parts.
#[derive(Debug, Clone, Copy, Serialize)]
pub struct TabulatedValue {
    /// At the converged Delta T.
    pub fine: MeanEstimate,
    /// The mean at twice that step.
    pub coarse_mean: f64,
    /// Roache's GCI of the fine value.
    pub gci: f64,
    /// sqrt(fine.ci95^2 + gci^2): the half-width written to the table.
    pub ci95: f64,
}

impl TabulatedValue {
    fn new(fine: MeanEstimate, coarse: &MeanEstimate) -> Self {
        let gci = GCI_SAFETY * (fine.mean - coarse.mean).abs() / (2f64.powf(GCI_ORDER) - 1.0);
        Self {
            fine,
            coarse_mean: coarse.mean,
            gci,
            ci95: fine.ci95.hypot(gci),
        }
    }
}

/// What the sidecar records at one angle.
#[derive(Serialize)]
struct AngleRecord {
    phi_deg: f64,
    c_l: TabulatedValue,
    c_d: TabulatedValue,
    c_m: TabulatedValue,
    strouhal: Option<vortex2d::StrouhalEstimate>,
    diagnostics: vortex2d::driver::RunDiagnostics,
}

/// Build the table with provenance and intervals from the fine and coarse sweeps.
fn table(
    args: &Args,
    records: &[AngleRecord],
    fine: &VortexParams,
) -> Result<CoefficientTable, XtaskError> {
    let mut provenance = Provenance::new(
        "vortex2d: discrete-vortex model of Section 4, fixed cylinder with fixed rivulet",
    );
    provenance.method = format!(
        "computed; C_l, C_d, C_m time-averaged over {} s (about {:.0} shedding periods) after a \
         {} s transient at U = {SPEED} m/s, one start-up per angle; 95 % half-widths combine the \
         batch-means interval and Roache's GCI from Delta T = {} and {} R/U (F_s = {GCI_SAFETY}, \
         p = {GCI_ORDER}) in quadrature",
        args.average,
        args.average * 0.25 * SPEED / (2.0 * RADIUS),
        args.transient,
        fine.time_step_factor,
        2.0 * fine.time_step_factor
    );
    provenance.angle_convention =
        "alpha = rivulet angle phi, clockwise from the upwind direction".into();
    provenance.units = "alpha in degrees; coefficients on 1/2 rho U^2 D (C_m on D^2)".into();
    let command: Vec<String> = std::env::args().skip(1).collect();
    provenance.set("command", format!("cargo xtask {}", command.join(" ")));
    provenance.set(
        "parameters",
        serde_json::to_string(fine).unwrap_or_default(),
    );
    provenance.set(
        "rivulet",
        format!("h_r = {RIVULET_HEIGHT}, R = {RADIUS} m, a = 0.25, b = 0.75"),
    );
    provenance.set("code_revision", revision());
    provenance.set("note", "the paper finds agreement with wind-tunnel data for 20-70 degrees (Fig. 23); not measured data");
    let pick = |f: fn(&AngleRecord) -> &TabulatedValue| -> (Vec<f64>, Vec<f64>) {
        records.iter().map(|r| (f(r).fine.mean, f(r).ci95)).unzip()
    };
    let (lift, lift_ci) = pick(|r| &r.c_l);
    let (drag, drag_ci) = pick(|r| &r.c_d);
    let (moment, moment_ci) = pick(|r| &r.c_m);
    let table = CoefficientTable::new(
        provenance,
        records.iter().map(|r| r.phi_deg.to_radians()).collect(),
        lift,
        drag,
        moment,
    )?;
    Ok(table.with_intervals(CoefficientIntervals {
        lift: lift_ci,
        drag: drag_ci,
        moment: moment_ci,
    })?)
}

/// Run the command.
pub fn run(args: &Args) -> Result<(), XtaskError> {
    let root = Path::new(env!("CARGO_MANIFEST_DIR"))
        .parent()
        .map(Path::to_owned)
        .unwrap_or_default();
    let out = args.out.clone().unwrap_or_else(|| root.join(DEFAULT_FILE));
    let started = std::time::Instant::now();
    let fine = params_for(args.phi_star);
    let coarse = fine.with_time_step(2.0 * fine.time_step_factor);
    let jobs: Vec<(f64, VortexParams)> = angles(args)
        .into_iter()
        .flat_map(|phi| [(phi, fine), (phi, coarse)])
        .collect();
    let runs: Vec<FixedBodyRun> = jobs
        .par_iter()
        .map(|(phi, p)| run_with(*phi, *p, args.transient, args.average))
        .collect::<Result<_, _>>()?;
    let records: Vec<AngleRecord> = runs
        .chunks_exact(2)
        .zip(jobs.iter().step_by(2))
        .map(|(pair, (phi, _))| AngleRecord {
            phi_deg: *phi,
            c_l: TabulatedValue::new(pair[0].lift, &pair[1].lift),
            c_d: TabulatedValue::new(pair[0].drag, &pair[1].drag),
            c_m: TabulatedValue::new(pair[0].moment, &pair[1].moment),
            strouhal: pair[0].strouhal,
            diagnostics: pair[0].diagnostics,
        })
        .collect();
    let table = table(args, &records, &fine)?;
    write_atomic(&out, table.to_csv_string(AngleUnit::Deg).as_bytes())?;
    let sidecar = out.with_extension("json");
    let text = serde_json::to_string_pretty(&records)?;
    write_atomic(&sidecar, text.as_bytes())?;
    eprintln!(
        "wrote {} and {} in {:.1} s",
        out.display(),
        sidecar.display(),
        started.elapsed().as_secs_f64()
    );
    Ok(())
}
