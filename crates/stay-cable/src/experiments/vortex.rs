//! The vortex-method experiments of Section 4 (Figs 17-23) and the plain cylinder.
//!
//! A fixed section in a steady wind U: the conformal map (41) of the cable with its rivulet,
//! point vortices shed at the separation points (Thwaites, or the heuristic (46)-(47) for the
//! upper side), loads from the impulse and the contour integrals (45), averaged after a transient
//! with 95 % intervals (`vortex2d::statistics`).

use aero_data::CoefficientTable;
use num_complex::Complex64;
use rayon::prelude::*;
pub use vortex2d::Averaging;
use vortex2d::driver::{FixedBodyRun, fixed_body};
use vortex2d::pressure::{SurfacePressure, fixed_body_with_pressure_every};
use vortex2d::{Flow, RivuletMap, UpperSeparation, VortexParams};

use crate::error::{Result, StayCableError};
use crate::scenario::Scenario;

/// The wind speed of the paper's fixed-rivulet and coupled runs (Section 4), m/s.
pub const PAPER_WIND_SPEED: f64 = 10.5;

/// A fixed body to run.
#[derive(Debug, Clone, Copy, PartialEq)]
pub enum FixedBody {
    /// The scenario's rivulet at phi (degrees), with these parameters.
    Rivulet {
        /// Rivulet angle, degrees clockwise from the wind.
        phi_deg: f64,
        /// The vortex parameters.
        params: VortexParams,
    },
    /// The plain cylinder of the cable's section (Thwaites on both sides).
    Plain {
        /// The vortex parameters.
        params: VortexParams,
    },
}

/// One fixed-body run in a wind of `wind_speed` m/s.
///
/// # Errors
/// Invalid parameters or a failed step ([`StayCableError::VortexRun`] names the rivulet angle).
pub fn fixed_body_run(
    scenario: &Scenario,
    body: FixedBody,
    wind_speed: f64,
    averaging: Averaging,
) -> Result<FixedBodyRun> {
    run_body(scenario, body, |map, params| {
        fixed_body(map, params, flow_at(scenario, wind_speed), averaging)
    })
}

/// One fixed-body run that also averages the surface pressure and the wall shear at `points`
/// angles every `stride`-th step (`vortex2d::pressure::fixed_body_with_pressure_every`): the same
/// flow as [`fixed_body_run`] step for step (the sampler only reads it), so its loads are the
/// same.
///
/// # Errors
/// As [`fixed_body_run`], and the sampler's for fewer than 8 points.
pub fn fixed_body_run_with_pressure(
    scenario: &Scenario,
    body: FixedBody,
    wind_speed: f64,
    averaging: Averaging,
    (points, stride): (usize, usize),
) -> Result<(FixedBodyRun, SurfacePressure)> {
    run_body(scenario, body, |map, params| {
        let flow = flow_at(scenario, wind_speed);
        fixed_body_with_pressure_every(map, params, flow, averaging, points, stride)
    })
}

/// The scenario's air at `wind_speed` m/s.
fn flow_at(scenario: &Scenario, wind_speed: f64) -> Flow {
    Flow::new(scenario.cable().air_density, wind_speed)
}

/// `run` on the body's map with its parameters, a failure naming the rivulet angle.
fn run_body<T>(
    scenario: &Scenario,
    body: FixedBody,
    run: impl FnOnce(RivuletMap, VortexParams) -> vortex2d::Result<T>,
) -> Result<T> {
    match body {
        FixedBody::Rivulet { phi_deg, params } => {
            let map = scenario.vortex_body(phi_deg.to_radians())?;
            run(map, params).map_err(|source| StayCableError::VortexRun { phi_deg, source })
        }
        FixedBody::Plain { params } => Ok(run(scenario.plain_body()?, params)?),
    }
}

/// Several fixed-body runs in parallel (rayon), in the order given.
///
/// # Errors
/// The first failed run.
pub fn fixed_body_runs(
    scenario: &Scenario,
    bodies: &[FixedBody],
    wind_speed: f64,
    averaging: Averaging,
) -> Result<Vec<FixedBodyRun>> {
    bodies
        .par_iter()
        .map(|b| fixed_body_run(scenario, *b, wind_speed, averaging))
        .collect()
}

/// The scenario's rivulet at `phi_deg` with its own vortex parameters.
pub fn rivulet_at(scenario: &Scenario, phi_deg: f64) -> FixedBody {
    FixedBody::Rivulet {
        phi_deg,
        params: scenario.vortex().params,
    }
}

/// The plain cylinder with the scenario's vortex parameters and Thwaites on both sides.
pub fn plain_cylinder(scenario: &Scenario) -> FixedBody {
    FixedBody::Plain {
        params: scenario.vortex().params.with_plain_cylinder(),
    }
}

/// rms M_1 / rms M_2 over the records from `from` s (Fig. 18: which torque term dominates), the
/// rms about zero (the torque terms' own sizes), with its 95 % interval: R^2 = <M_1^2> / <M_2^2>
/// is a ratio estimator, whose error is that of the mean of z = M_1^2 - R^2 M_2^2 (zero at the
/// true R^2, the two records' covariance included) over <M_2^2>, from batch means of z
/// (`vortex2d::statistics::mean_estimate`), carried to R to first order. The estimate's `mean`
/// holds R.
pub fn torque_ratio(run: &FixedBodyRun, from: f64) -> vortex2d::statistics::MeanEstimate {
    let kept: Vec<_> = run.records.iter().filter(|r| r.time >= from).collect();
    let count = kept.len().max(1) as f64;
    let m1 = kept.iter().map(|r| r.m1 * r.m1).sum::<f64>() / count;
    let m2 = (kept.iter().map(|r| r.m2 * r.m2).sum::<f64>() / count).max(f64::MIN_POSITIVE);
    let squared = m1 / m2;
    let z: Vec<f64> = kept
        .iter()
        .map(|r| r.m1 * r.m1 - squared * r.m2 * r.m2)
        .collect();
    let spread = vortex2d::statistics::mean_estimate(&z);
    let ratio = squared.sqrt();
    let scale = 1.0 / (m2 * 2.0 * ratio);
    vortex2d::statistics::MeanEstimate {
        mean: ratio,
        std_error: spread.std_error * scale,
        ci95: spread.ci95 * scale,
        ..spread
    }
}

/// Fig. 17: the body contour of a map, its pole and the zeros of f'.
#[derive(Debug, Clone)]
pub struct ConformalMapFigure {
    /// The map.
    pub map: RivuletMap,
    /// `points` points of the contour f(C), m.
    pub contour: Vec<Complex64>,
    /// |pole| / R.
    pub pole_radius: f64,
    /// |zero of f'| / R for each zero.
    pub critical_radii: Vec<f64>,
}

/// The map (41) of the cable's section with a rivulet of height `relative_height` at `phi`
/// (radians), sampled at `points` contour points.
///
/// # Errors
/// A height or angle the map does not accept.
pub fn conformal_map_figure(
    scenario: &Scenario,
    relative_height: f64,
    phi: f64,
    points: usize,
) -> Result<ConformalMapFigure> {
    let radius = scenario.cable().radius();
    let map = RivuletMap::new(radius, relative_height, phi)?;
    Ok(ConformalMapFigure {
        contour: map.contour(points),
        pole_radius: map.pole().norm() / radius,
        critical_radii: map
            .critical_points()
            .iter()
            .map(|z| z.norm() / radius)
            .collect(),
        map,
    })
}

/// Fig. 19: zeta_- of the heuristic (46)-(47) for each (phi, zeta_T) pair, all in degrees:
/// `(phi, zeta_T, zeta_-)` rows, phi outer.
pub fn separation_heuristic_table(
    phi_star_deg: f64,
    phis_deg: &[f64],
    zeta_thwaites_deg: &[f64],
) -> Vec<[f64; 3]> {
    let rule = UpperSeparation::RivuletHeuristic {
        phi_star: phi_star_deg.to_radians(),
    };
    phis_deg
        .iter()
        .flat_map(|&phi| {
            zeta_thwaites_deg.iter().map(move |&zeta_t| {
                let zeta = rule.zeta_minus(phi.to_radians(), zeta_t.to_radians());
                [phi, zeta_t, zeta.to_degrees()]
            })
        })
        .collect()
}

/// A time average with its 95 % half-width.
#[derive(Debug, Clone, Copy, PartialEq, serde::Serialize)]
pub struct Averaged {
    /// The mean.
    pub mean: f64,
    /// The 95 % half-width (NaN when the source gives none).
    pub ci95: f64,
}

impl From<&vortex2d::MeanEstimate> for Averaged {
    fn from(m: &vortex2d::MeanEstimate) -> Self {
        Self {
            mean: m.mean,
            ci95: m.ci95,
        }
    }
}

/// The averaged coefficients at one rivulet angle.
#[derive(Debug, Clone, Copy, PartialEq, serde::Serialize)]
pub struct AveragePoint {
    /// Rivulet angle, degrees.
    pub phi_deg: f64,
    /// C_l.
    pub lift: Averaged,
    /// C_d.
    pub drag: Averaged,
    /// C_m.
    pub moment: Averaged,
}

/// Where a series of averages comes from.
#[derive(Debug, Clone, Copy, PartialEq, Eq)]
pub enum SeriesSource {
    /// The committed coefficient table (its values and interval columns).
    CommittedTable,
    /// Runs of this experiment.
    Run,
}

/// The averages versus rivulet angle at one phi*.
#[derive(Debug, Clone)]
pub struct AverageSeries {
    /// phi* of the heuristic, degrees.
    pub phi_star_deg: f64,
    /// Where the values come from.
    pub source: SeriesSource,
    /// The points, by angle.
    pub points: Vec<AveragePoint>,
}

impl AverageSeries {
    /// The point at `phi_deg` (to 1e-9 deg), if any.
    pub fn at(&self, phi_deg: f64) -> Option<&AveragePoint> {
        self.points
            .iter()
            .find(|p| (p.phi_deg - phi_deg).abs() < 1e-9)
    }
}

/// The values of a coefficient table, with its interval columns, between `from_deg` and
/// `to_deg` (angles rounded to whole degrees).
pub fn tabulated_averages(
    table: &CoefficientTable,
    from_deg: f64,
    to_deg: f64,
) -> Vec<AveragePoint> {
    let ci = table.intervals();
    let half = |column: Option<&Vec<f64>>, k: usize| column.map_or(f64::NAN, |c| c[k]);
    table
        .alpha()
        .iter()
        .enumerate()
        .map(|(k, a)| (a.to_degrees(), k))
        .filter(|(deg, _)| (from_deg - 1e-9..=to_deg + 1e-9).contains(deg))
        .map(|(deg, k)| {
            let value = |v: &[f64], c: Option<&Vec<f64>>| Averaged {
                mean: v[k],
                ci95: half(c, k),
            };
            AveragePoint {
                phi_deg: deg.round(),
                lift: value(table.lift(), ci.map(|c| &c.lift)),
                drag: value(table.drag(), ci.map(|c| &c.drag)),
                moment: value(table.moment(), ci.map(|c| &c.moment)),
            }
        })
        .collect()
}

/// Fig. 23: averages versus rivulet angle for several phi*: the value of `tabulated` (the
/// committed set, computed with phi* = `tabulated_phi_star_deg`) for that phi*, runs of
/// `averaging` at each of `angles_deg` for the others, all runs in one parallel batch.
///
/// # Errors
/// The first failed run.
pub fn phi_star_study(
    scenario: &Scenario,
    phi_stars_deg: &[f64],
    tabulated: (&CoefficientTable, f64),
    angles_deg: &[f64],
    wind_speed: f64,
    averaging: Averaging,
) -> Result<Vec<AverageSeries>> {
    let (table, tabulated_star) = tabulated;
    let is_tabulated = |star: f64| (star - tabulated_star).abs() < 1e-9;
    let jobs: Vec<(f64, f64)> = phi_stars_deg
        .iter()
        .copied()
        .filter(|&s| !is_tabulated(s))
        .flat_map(|star| angles_deg.iter().map(move |&phi| (star, phi)))
        .collect();
    let bodies: Vec<FixedBody> = jobs
        .iter()
        .map(|&(star, phi_deg)| FixedBody::Rivulet {
            phi_deg,
            params: scenario.vortex().with_phi_star(star).params,
        })
        .collect();
    let runs = fixed_body_runs(scenario, &bodies, wind_speed, averaging)?;
    let (from, to) = angles_deg
        .iter()
        .fold((f64::INFINITY, f64::NEG_INFINITY), |(a, b), &x| {
            (a.min(x), b.max(x))
        });
    Ok(phi_stars_deg
        .iter()
        .map(|&star| {
            if is_tabulated(star) {
                AverageSeries {
                    phi_star_deg: star,
                    source: SeriesSource::CommittedTable,
                    points: tabulated_averages(table, from, to),
                }
            } else {
                let points = jobs
                    .iter()
                    .zip(&runs)
                    .filter(|((s, _), _)| (s - star).abs() < 1e-9)
                    .map(|((_, phi), r)| AveragePoint {
                        phi_deg: *phi,
                        lift: (&r.lift).into(),
                        drag: (&r.drag).into(),
                        moment: (&r.moment).into(),
                    })
                    .collect();
                AverageSeries {
                    phi_star_deg: star,
                    source: SeriesSource::Run,
                    points,
                }
            }
        })
        .collect())
}

/// The spread (max - min) of mean C_l at `phi_deg` over the series that have that angle
/// (Fig. 23: how much phi* moves the lift); `None` when fewer than two series have it.
pub fn lift_spread_at(series: &[AverageSeries], phi_deg: f64) -> Option<f64> {
    let values: Vec<f64> = series
        .iter()
        .filter_map(|s| s.at(phi_deg).map(|p| p.lift.mean))
        .collect();
    (values.len() >= 2).then(|| {
        values.iter().copied().fold(f64::NEG_INFINITY, f64::max)
            - values.iter().copied().fold(f64::INFINITY, f64::min)
    })
}
