//! The project's default coefficient set: fixed-rivulet averages over the rivulet angle, each with
//! an interval that combines the statistical and the discretisation error.
//!
//! At each angle the flow runs at the scenario's Delta T (the value tabulated) and at twice that
//! step. The statistical part of the interval is the batch-means 95 % half-width of the fine run;
//! the discretisation part is Roache's grid convergence index for two solutions,
//!
//! ```text
//! GCI = F_s |f_fine - f_coarse| / (r^p - 1),   F_s = 3, r = 2, p = 1  (so GCI = 3 |f_fine - f_coarse|),
//! ```
//!
//! with p the order observed in the convergence study. They are independent, so the half-width
//! tabulated is sqrt(ci_stat^2 + GCI^2). alpha = phi: for a fixed rivulet in a wind along +x the
//! angle of attack is the rivulet angle.

use aero_data::{CoefficientIntervals, CoefficientTable, Provenance};
use serde::Serialize;
use vortex2d::driver::RunDiagnostics;
use vortex2d::{MeanEstimate, StrouhalEstimate};

use rayon::prelude::*;
use vortex2d::pressure::SurfacePressure;

use super::vortex::{Averaging, FixedBody, fixed_body_run, fixed_body_run_with_pressure};
use crate::error::Result;
use crate::scenario::Scenario;

/// Roache's safety factor for a two-solution grid convergence index.
pub const GCI_SAFETY: f64 = 3.0;
/// The order of convergence in Delta T assumed by the GCI (observed in the convergence study).
pub const GCI_ORDER: f64 = 1.0;

/// One tabulated value: the fine-step estimate, the coarse-step mean and the interval parts.
#[derive(Debug, Clone, Copy, Serialize)]
pub struct TabulatedValue {
    /// At the scenario's Delta T.
    pub fine: MeanEstimate,
    /// The mean at twice that step.
    pub coarse_mean: f64,
    /// Roache's GCI of the fine value.
    pub gci: f64,
    /// sqrt(fine.ci95^2 + gci^2): the half-width tabulated.
    pub ci95: f64,
}

impl TabulatedValue {
    /// Combine the fine estimate with the coarse one.
    pub fn new(fine: MeanEstimate, coarse: &MeanEstimate) -> Self {
        let gci = GCI_SAFETY * (fine.mean - coarse.mean).abs() / (2f64.powf(GCI_ORDER) - 1.0);
        Self {
            fine,
            coarse_mean: coarse.mean,
            gci,
            ci95: fine.ci95.hypot(gci),
        }
    }
}

/// Everything behind one angle of the set.
#[derive(Debug, Clone, Serialize)]
pub struct AngleRecord {
    /// Rivulet angle, degrees.
    pub phi_deg: f64,
    /// C_l.
    pub c_l: TabulatedValue,
    /// C_d.
    pub c_d: TabulatedValue,
    /// C_m.
    pub c_m: TabulatedValue,
    /// The Strouhal number of the fine run.
    pub strouhal: Option<StrouhalEstimate>,
    /// The shedding diagnostics of the fine run.
    pub diagnostics: RunDiagnostics,
}

/// The mean surface load of one angle's fine run, with the rivulet on the body: C_p and the
/// wall shear c_f sqrt(Re_D) at the sampler's angles (`vortex2d::pressure`, circle-plane angles
/// in the rivulet convention) with their 95 % intervals, and where each sample point lies on
/// the physical body.
#[derive(Debug, Clone)]
pub struct AtlasAngle {
    /// Rivulet angle, degrees.
    pub phi_deg: f64,
    /// The averaged surface load.
    pub surface: SurfacePressure,
    /// The polar angle of each sample point f(z) on the body, rad, in the same convention (from
    /// the wind, clockwise): the circle plane's angle moved by the map near the rivulet.
    pub surface_angles: Vec<f64>,
}

/// The runs behind the set: one record per angle, and the load atlas of the fine runs when one
/// was asked for.
#[derive(Debug, Clone)]
pub struct DefaultSetRuns {
    /// The coefficients with their interval parts.
    pub records: Vec<AngleRecord>,
    /// The mean surface load at every angle (empty without an atlas).
    pub atlas: Vec<AtlasAngle>,
}

/// The sample angles of the load atlas: every 5 degrees round the body.
pub const ATLAS_POINTS: usize = 72;
/// The atlas samples every 4th step (40 samples per shedding period at 0.05 R/U): sampling
/// every step doubled the set's 411 s to 939 s on 2 cores.
pub const ATLAS_STRIDE: usize = 4;

/// Run the fine and coarse flows at every angle of `angles_deg` (all in one parallel batch).
///
/// # Errors
/// The first failed run (naming its angle).
pub fn default_set_records(
    scenario: &Scenario,
    angles_deg: &[f64],
    wind_speed: f64,
    averaging: Averaging,
) -> Result<Vec<AngleRecord>> {
    Ok(default_set_runs(scenario, angles_deg, wind_speed, averaging, None)?.records)
}

/// [`default_set_records`], the fine runs also averaging their surface load at `atlas_points`
/// angles where asked ([`ATLAS_POINTS`] for the committed atlas): the same flows step for step,
/// so the same records.
///
/// # Errors
/// The first failed run (naming its angle); too few atlas points.
pub fn default_set_runs(
    scenario: &Scenario,
    angles_deg: &[f64],
    wind_speed: f64,
    averaging: Averaging,
    atlas_points: Option<usize>,
) -> Result<DefaultSetRuns> {
    let fine = scenario.vortex().params;
    let coarse = fine.with_time_step(2.0 * fine.time_step_factor);
    let jobs: Vec<(f64, bool)> = angles_deg
        .iter()
        .flat_map(|&phi_deg| [(phi_deg, true), (phi_deg, false)])
        .collect();
    let runs = jobs
        .par_iter()
        .map(|&(phi_deg, is_fine)| {
            let params = if is_fine { fine } else { coarse };
            let body = FixedBody::Rivulet { phi_deg, params };
            match (is_fine, atlas_points) {
                (true, Some(points)) => {
                    let (run, surface) = fixed_body_run_with_pressure(
                        scenario,
                        body,
                        wind_speed,
                        averaging,
                        (points, ATLAS_STRIDE),
                    )?;
                    Ok((run, Some(surface)))
                }
                _ => Ok((fixed_body_run(scenario, body, wind_speed, averaging)?, None)),
            }
        })
        .collect::<Result<Vec<_>>>()?;
    let mut records = Vec::with_capacity(angles_deg.len());
    let mut atlas = Vec::new();
    for (pair, &phi_deg) in runs.chunks_exact(2).zip(angles_deg) {
        let ((fine_run, surface), (coarse_run, _)) = (&pair[0], &pair[1]);
        records.push(AngleRecord {
            phi_deg,
            c_l: TabulatedValue::new(fine_run.lift, &coarse_run.lift),
            c_d: TabulatedValue::new(fine_run.drag, &coarse_run.drag),
            c_m: TabulatedValue::new(fine_run.moment, &coarse_run.moment),
            strouhal: fine_run.strouhal,
            diagnostics: fine_run.diagnostics,
        });
        if let Some(surface) = surface {
            let map = scenario.vortex_body(phi_deg.to_radians())?;
            let surface_angles = vortex2d::pressure::surface_angles(&map, &surface.angles);
            atlas.push(AtlasAngle {
                phi_deg,
                surface: surface.clone(),
                surface_angles,
            });
        }
    }
    Ok(DefaultSetRuns { records, atlas })
}

/// The method line of the set's provenance: what was averaged, how long, and the interval rule.
pub fn method_text(scenario: &Scenario, wind_speed: f64, averaging: Averaging) -> String {
    let fine = scenario.vortex().params;
    format!(
        "computed; C_l, C_d, C_m time-averaged over {} s (about {:.0} shedding periods) after a \
         {} s transient at U = {wind_speed} m/s, one start-up per angle; 95 % half-widths combine the \
         batch-means interval and Roache's GCI from Delta T = {} and {} R/U (F_s = {GCI_SAFETY}, \
         p = {GCI_ORDER}) in quadrature",
        averaging.average,
        averaging.average * 0.25 * wind_speed / scenario.cable().diameter,
        averaging.transient,
        fine.time_step_factor,
        2.0 * fine.time_step_factor
    )
}

/// The coefficient table of `records` with `provenance` and the interval columns.
///
/// # Errors
/// A table `aero-data` refuses (too few angles, non-increasing angles).
pub fn default_set_table(
    records: &[AngleRecord],
    provenance: Provenance,
) -> Result<CoefficientTable> {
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
