//! The structural damping a section needs to be stable at one wind speed.
//!
//! The required damping is the smallest ratio zeta, applied to both directions (c_x = 2 (m + m_r)
//! zeta omega_x, c_y = 2 (m + m_r) zeta omega_y), above which the linear model of eqs. (34)-(40)
//! is stable, Lambda(zeta) < 0. Stability is decided by the Routh criterion on the characteristic
//! polynomial (sign only, no eigen-decomposition). Lambda need not fall monotonically with zeta in
//! a coupled system, so the search first scans zeta on a geometric grid from `max_ratio` down by
//! halvings, takes the largest unstable grid point, and bisects the bracket above it to
//! `tolerance`; a stable grid point below that bracket is reported (damping that first stabilises
//! and then destabilises) instead of being hidden.

use cable_linear::{CableParams, OperatingPoint, StabilityProblem};
use serde::{Deserialize, Serialize};

use crate::AeroCoefficients;
use crate::error::{Result, require};

/// The search of [`required_damping`].
#[derive(Debug, Clone, Copy, PartialEq, Serialize, Deserialize)]
#[non_exhaustive]
pub struct DampingSearch {
    /// The largest ratio tried; unstable there means cable damping cannot stabilise the point.
    pub max_ratio: f64,
    /// Halvings of `max_ratio` in the scan (the smallest non-zero ratio scanned is
    /// max_ratio / 2^halvings).
    pub halvings: u32,
    /// The bracket width at which the bisection stops (absolute, in zeta).
    pub tolerance: f64,
}

impl Default for DampingSearch {
    /// Up to 20 % of critical, 20 halvings (to 1.9e-7), bisection to 1e-6.
    fn default() -> Self {
        Self {
            max_ratio: 0.2,
            halvings: 20,
            tolerance: 1e-6,
        }
    }
}

impl DampingSearch {
    /// This search with the bisection tolerance `tolerance`.
    #[must_use]
    pub fn with_tolerance(self, tolerance: f64) -> Self {
        Self { tolerance, ..self }
    }

    /// This search up to the ratio `max_ratio`.
    #[must_use]
    pub fn with_max_ratio(self, max_ratio: f64) -> Self {
        Self { max_ratio, ..self }
    }

    fn validate(&self) -> Result<()> {
        require(
            "max_ratio",
            self.max_ratio,
            self.max_ratio > 0.0 && self.max_ratio < 1.0,
            "in (0, 1)",
        )?;
        require(
            "halvings",
            f64::from(self.halvings),
            (1..=60).contains(&self.halvings),
            "1 to 60",
        )?;
        require(
            "tolerance",
            self.tolerance,
            self.tolerance > 0.0 && self.tolerance < self.max_ratio,
            "in (0, max_ratio)",
        )
    }
}

/// What damping a point needs.
#[derive(Debug, Clone, Copy, PartialEq, Serialize, Deserialize)]
pub enum RequiredDamping {
    /// Stable with no structural damping at all.
    None,
    /// Stable for every ratio at or above `ratio` on the scan (the bisection's upper end).
    Ratio {
        /// The required ratio zeta.
        ratio: f64,
        /// A smaller scanned ratio at which the point was stable too, if any (non-monotone).
        also_stable_at: Option<f64>,
    },
    /// Unstable even at the search's `max_ratio`: cable damping alone does not stabilise it
    /// (typically an instability of the rivulet mode).
    Unreachable {
        /// The largest ratio tried.
        max_ratio: f64,
    },
}

impl RequiredDamping {
    /// The kind as a word for tables: `none`, `ratio` or `unreachable`.
    pub fn status(&self) -> &'static str {
        match self {
            Self::None => "none",
            Self::Ratio { .. } => "ratio",
            Self::Unreachable { .. } => "unreachable",
        }
    }

    /// The ratio as a number: 0, the ratio, or infinity when unreachable.
    pub fn ratio(&self) -> f64 {
        match *self {
            Self::None => 0.0,
            Self::Ratio { ratio, .. } => ratio,
            Self::Unreachable { .. } => f64::INFINITY,
        }
    }
}

/// `section` with the damping ratio `ratio` in both directions.
pub fn with_damping_ratio(section: &CableParams, ratio: f64) -> CableParams {
    let total = section.total_mass();
    let omega_x = section.omega();
    let omega_y = omega_x * section.frequency_ratio;
    section
        .with_damping_x(2.0 * total * ratio * omega_x)
        .with_damping_y(2.0 * total * ratio * omega_y)
}

/// The smallest damping ratio (both directions) making `section` stable at `point`.
///
/// # Errors
/// A bad search, or an operating point the linear model refuses.
pub fn required_damping(
    section: &CableParams,
    coefficients: &dyn AeroCoefficients,
    point: OperatingPoint,
    search: DampingSearch,
) -> Result<RequiredDamping> {
    let stable = |ratio: f64| -> Result<bool> {
        let problem = StabilityProblem::new(with_damping_ratio(section, ratio), coefficients);
        Ok(problem.is_stable(point)?)
    };
    search_ratio(search, stable)
}

/// The search of [`required_damping`] for any system: `stable(zeta)` says whether it is stable
/// with the damping ratio zeta.
///
/// # Errors
/// A bad search, or the first error of `stable`.
pub(crate) fn search_ratio(
    search: DampingSearch,
    stable: impl Fn(f64) -> Result<bool>,
) -> Result<RequiredDamping> {
    search.validate()?;
    // ratios 0, max / 2^h, ..., max / 2, max
    let grid: Vec<f64> = std::iter::once(0.0)
        .chain(
            (0..=search.halvings)
                .rev()
                .map(|h| search.max_ratio / 2f64.powi(i32::try_from(h).unwrap_or(i32::MAX))),
        )
        .collect();
    let verdicts = grid
        .iter()
        .map(|&r| stable(r))
        .collect::<Result<Vec<bool>>>()?;
    let Some(last_unstable) = verdicts.iter().rposition(|s| !s) else {
        return Ok(RequiredDamping::None);
    };
    if last_unstable + 1 == grid.len() {
        return Ok(RequiredDamping::Unreachable {
            max_ratio: search.max_ratio,
        });
    }
    let also_stable_at = verdicts[..last_unstable]
        .iter()
        .position(|&s| s)
        .map(|k| grid[k]);
    let (mut lo, mut hi) = (grid[last_unstable], grid[last_unstable + 1]);
    while hi - lo > search.tolerance {
        let mid = 0.5 * (lo + hi);
        if stable(mid)? {
            hi = mid;
        } else {
            lo = mid;
        }
    }
    Ok(RequiredDamping::Ratio {
        ratio: hi,
        also_stable_at,
    })
}
