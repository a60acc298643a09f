//! Sweeps of the stability index Lambda and mode character delta over parameter grids
//! (Figs 5-7 and 14-15 of the paper), computed in parallel over grid points with rayon.
//!
//! * [`sweep_speed_radius`]: over (U, R_c) with phi0 = phi0(U) from an [`EquilibriumAngle`];
//! * [`sweep_speed_angle`]: over (U, phi0) at fixed R_c, which needs no phi0(U) at all, so any
//!   measured equilibrium curve can be overlaid on it afterwards.

use aero_data::EquilibriumAngle;
use rayon::prelude::*;
use serde::{Deserialize, Serialize};

use crate::analysis::StabilityProblem;
use crate::error::{LinearError, Result};
use crate::modal::RunnerUp;
use crate::params::OperatingPoint;

/// What the analysis gave at one grid point.
#[derive(Debug, Clone, Copy, PartialEq, Serialize, Deserialize)]
pub struct PointResult {
    /// phi0 of the point, radians.
    pub phi0: f64,
    /// Lambda, dimensionless time.
    pub stability_index: f64,
    /// delta.
    pub mode_character: f64,
    /// The mode that leads after the leading one, to tell a swap of two nearly equal modes
    /// from a change of one mode's character.
    pub runner_up: RunnerUp,
}

/// One point of a sweep: where it is and, if the rivulet has an equilibrium there, what the
/// analysis gave.
#[derive(Debug, Clone, Copy, PartialEq, Serialize, Deserialize)]
pub struct SweepPoint {
    /// U, m/s.
    pub wind_speed: f64,
    /// R_c, m.
    pub characteristic_radius: f64,
    /// The analysis, or `None` where the equilibrium rule gave no phi0 (the reason is in
    /// [`StabilityMap::skipped`]).
    pub result: Option<PointResult>,
}

impl SweepPoint {
    /// Lambda, if analysed.
    pub fn stability_index(&self) -> Option<f64> {
        self.result.map(|r| r.stability_index)
    }

    /// Analysed and Lambda > 0.
    pub fn is_unstable(&self) -> bool {
        self.result.is_some_and(|r| r.stability_index > 0.0)
    }

    /// Analysed and Lambda < 0.
    pub fn is_stable(&self) -> bool {
        self.result.is_some_and(|r| r.stability_index < 0.0)
    }
}

/// A speed at which the equilibrium rule gave no phi0, and its message.
#[derive(Debug, Clone, PartialEq, Serialize, Deserialize)]
pub struct NoEquilibrium {
    /// U, m/s.
    pub wind_speed: f64,
    /// Why (no root, several roots, outside the rule's range).
    pub reason: String,
}

/// A sweep over a rectangular grid, row-major: `points[i * second.len() + j]` is at
/// (`speeds[i]`, `second[j]`).
#[derive(Debug, Clone, PartialEq, Serialize, Deserialize)]
pub struct StabilityMap {
    /// The wind speeds U, m/s.
    pub speeds: Vec<f64>,
    /// The second axis: R_c in m, or phi0 in radians.
    pub second: Vec<f64>,
    /// The grid points.
    pub points: Vec<SweepPoint>,
    /// Speeds at which the equilibrium rule gave no angle; their points have no result.
    pub skipped: Vec<NoEquilibrium>,
}

impl StabilityMap {
    /// The point at (`speeds[i]`, `second[j]`).
    pub fn at(&self, i: usize, j: usize) -> &SweepPoint {
        &self.points[i * self.second.len() + j]
    }
}

fn check_axis(axis: &'static str, values: &[f64]) -> Result<()> {
    if values.is_empty() {
        return Err(LinearError::InvalidGrid {
            axis,
            problem: "no values",
        });
    }
    if values.iter().any(|v| !v.is_finite()) {
        return Err(LinearError::InvalidGrid {
            axis,
            problem: "non-finite value",
        });
    }
    Ok(())
}

fn sweep(
    speeds: &[f64],
    second: &[f64],
    point: impl Fn(usize, usize) -> Result<SweepPoint> + Sync,
) -> Result<StabilityMap> {
    let n = second.len();
    let points = (0..speeds.len() * n)
        .into_par_iter()
        .map(|k| point(k / n, k % n))
        .collect::<Result<Vec<_>>>()?;
    Ok(StabilityMap {
        speeds: speeds.to_vec(),
        second: second.to_vec(),
        points,
        skipped: Vec::new(),
    })
}

/// Lambda and delta over (U, R_c), phi0 = `rule`(U) (Figs 5-7, 14-15).
///
/// Speeds where `rule` has no equilibrium (no root, several roots, out of its range) are listed
/// in [`StabilityMap::skipped`] and their points have no result, so a map can show where a
/// rivulet cannot rest at all.
///
/// # Errors
/// [`LinearError::InvalidGrid`] for empty or non-finite axes; otherwise the first error of any
/// analysed point (invalid R_c, phi0 outside the coefficient data).
pub fn sweep_speed_radius(
    problem: &StabilityProblem<'_>,
    rule: &dyn EquilibriumAngle,
    speeds: &[f64],
    radii: &[f64],
) -> Result<StabilityMap> {
    check_axis("U", speeds)?;
    check_axis("R_c", radii)?;
    let phi0: Vec<std::result::Result<f64, String>> = speeds
        .iter()
        .map(|&u| rule.phi0(u).map_err(|e| e.to_string()))
        .collect();
    let mut map = sweep(speeds, radii, |i, j| {
        let (wind_speed, characteristic_radius) = (speeds[i], radii[j]);
        match &phi0[i] {
            Ok(phi0) => point(
                problem,
                OperatingPoint {
                    wind_speed,
                    characteristic_radius,
                    phi0: *phi0,
                },
            ),
            Err(_) => Ok(SweepPoint {
                wind_speed,
                characteristic_radius,
                result: None,
            }),
        }
    })?;
    map.skipped = speeds
        .iter()
        .zip(phi0)
        .filter_map(|(&wind_speed, p)| p.err().map(|reason| NoEquilibrium { wind_speed, reason }))
        .collect();
    Ok(map)
}

/// Lambda and delta over (U, phi0) at fixed R_c.
///
/// # Errors
/// [`LinearError::InvalidGrid`] for empty or non-finite axes; otherwise the first error of any
/// point (phi0 outside the coefficient set, invalid R_c).
pub fn sweep_speed_angle(
    problem: &StabilityProblem<'_>,
    characteristic_radius: f64,
    speeds: &[f64],
    angles: &[f64],
) -> Result<StabilityMap> {
    check_axis("U", speeds)?;
    check_axis("phi0", angles)?;
    sweep(speeds, angles, |i, j| {
        let (wind_speed, phi0) = (speeds[i], angles[j]);
        point(
            problem,
            OperatingPoint {
                wind_speed,
                characteristic_radius,
                phi0,
            },
        )
    })
}

fn point(problem: &StabilityProblem<'_>, operating_point: OperatingPoint) -> Result<SweepPoint> {
    let analysis = problem.analyse(operating_point)?;
    Ok(SweepPoint {
        wind_speed: operating_point.wind_speed,
        characteristic_radius: operating_point.characteristic_radius,
        result: Some(PointResult {
            phi0: operating_point.phi0,
            stability_index: analysis.stability_index(),
            mode_character: analysis.mode_character(),
            runner_up: analysis.modes.runner_up(),
        }),
    })
}
