//! The stability boundary Lambda(U) = 0 along the wind speed, located by root finding.
//!
//! A grid only brackets the boundary; statements such as "stable from 9.3 to 12.5 m/s" need the
//! crossing itself. Lambda(U) is continuous (a maximum of continuous real parts) though not smooth
//! where the leading eigenvalue changes, so the crossings are found by a sign-change scan refined
//! with Brent's method ([`aero_data::roots`]), which needs continuity only.

use aero_data::EquilibriumAngle;
use aero_data::roots::{RootScanParams, find_roots};
use serde::{Deserialize, Serialize};

use crate::analysis::StabilityProblem;
use crate::error::{LinearError, Result};

/// The crossings of Lambda = 0 on an interval of U and the stable sub-intervals between them.
#[derive(Debug, Clone, PartialEq, Serialize, Deserialize)]
pub struct StabilityIntervals {
    /// Speeds (m/s) where Lambda changes sign, increasing.
    pub boundaries: Vec<f64>,
    /// The maximal sub-intervals (m/s) on which Lambda < 0.
    pub stable: Vec<(f64, f64)>,
}

/// Locate Lambda(U) = 0 on [`u_min`, `u_max`] at fixed R_c, phi0 = `rule`(U).
///
/// # Errors
/// [`LinearError::InvalidParameter`] for a bad interval; the errors of the analysis at any speed.
pub fn stability_boundaries(
    problem: &StabilityProblem<'_>,
    rule: &dyn EquilibriumAngle,
    characteristic_radius: f64,
    (u_min, u_max): (f64, f64),
    scan: RootScanParams,
) -> Result<StabilityIntervals> {
    if !(u_min.is_finite() && u_max.is_finite() && 0.0 < u_min && u_min < u_max) {
        return Err(LinearError::InvalidParameter {
            name: "U interval",
            value: u_max,
            requirement: "0 < u_min < u_max, finite",
        });
    }
    let lambda = |u: f64| -> Result<f64> {
        Ok(problem
            .analyse_with(rule, u, characteristic_radius)?
            .stability_index())
    };
    let boundaries = find_roots(lambda, u_min, u_max, scan)?;
    let mut edges = vec![u_min];
    edges.extend(&boundaries);
    edges.push(u_max);
    let mut stable: Vec<(f64, f64)> = Vec::new();
    let mut previous_stable = false;
    for w in edges.windows(2) {
        let is_stable = w[1] > w[0] && lambda(0.5 * (w[0] + w[1]))? < 0.0;
        match stable.last_mut() {
            // a boundary where Lambda touches zero without changing sign joins two intervals
            Some(last) if is_stable && previous_stable => last.1 = w[1],
            _ if is_stable => stable.push((w[0], w[1])),
            _ => {}
        }
        previous_stable = is_stable;
    }
    Ok(StabilityIntervals { boundaries, stable })
}
