//! Natural cubic smoothing spline (Reinsch), which interpolates when the smoothing weight is zero.
//!
//! The spline g minimises sum_i (y_i - g(x_i))^2 + lambda * integral g''(x)^2 dx over natural cubic
//! splines with knots at the data abscissae. In the formulation of Green and Silverman
//! ("Nonparametric Regression and Generalized Linear Models", 1994, section 2.3), with
//! h_i = x_{i+1} - x_i, the tridiagonal matrices Q (n x (n-2)) and R ((n-2) x (n-2)), the second
//! derivatives gamma at the interior knots solve
//!
//!   (R + lambda Q^T Q) gamma = Q^T y,        and the knot values are g = y - lambda Q gamma.
//!
//! With lambda = 0 this is the usual interpolating natural spline. The system is banded
//! (pentadiagonal) and symmetric positive definite; it is solved by Cholesky factorisation.

use serde::{Deserialize, Serialize};

use super::Derivatives;
use crate::error::{AeroError, Result};

/// A natural cubic spline given by its knots, knot values and knot second derivatives.
#[derive(Debug, Clone, PartialEq, Serialize, Deserialize)]
pub struct CubicSpline {
    /// Knot abscissae, strictly increasing.
    pub knots: Vec<f64>,
    /// g(x_i).
    pub values: Vec<f64>,
    /// g''(x_i); zero at both ends (natural spline).
    pub second_derivatives: Vec<f64>,
}

impl CubicSpline {
    /// Fit the smoothing spline with weight `smoothing` (0 interpolates).
    ///
    /// # Errors
    /// [`AeroError::FitOrderTooHigh`] with fewer than 3 points, [`AeroError::InvalidParameter`]
    /// for a negative or non-finite weight, [`AeroError::SingularFit`] if Cholesky fails.
    pub fn fit(x: &[f64], y: &[f64], smoothing: f64) -> Result<Self> {
        let n = x.len();
        if n < 3 {
            return Err(AeroError::FitOrderTooHigh {
                method: "cubic spline",
                order: 3,
                parameters: 3,
                points: n,
            });
        }
        if !(smoothing.is_finite() && smoothing >= 0.0) {
            return Err(AeroError::InvalidParameter {
                name: "smoothing",
                value: smoothing,
                requirement: "finite and >= 0",
            });
        }
        let h: Vec<f64> = x.windows(2).map(|w| w[1] - w[0]).collect();
        let m = n - 2;
        // Q[i][j] for j = interior knot index 1..=n-2 (column j-1), nonzero for i = j-1, j, j+1.
        let q = |i: usize, j: usize| -> f64 {
            let k = j + 1; // the knot this column belongs to
            if i + 1 == k {
                1.0 / h[k - 1]
            } else if i == k {
                -1.0 / h[k - 1] - 1.0 / h[k]
            } else if i == k + 1 {
                1.0 / h[k]
            } else {
                0.0
            }
        };
        let mut a = nalgebra::DMatrix::<f64>::zeros(m, m);
        for j in 0..m {
            let k = j + 1;
            a[(j, j)] = (h[k - 1] + h[k]) / 3.0;
            if j + 1 < m {
                a[(j, j + 1)] = h[k] / 6.0;
                a[(j + 1, j)] = h[k] / 6.0;
            }
        }
        if smoothing > 0.0 {
            for r in 0..m {
                for c in r.saturating_sub(2)..(r + 3).min(m) {
                    let s: f64 = (r..(r + 3).min(n)).map(|i| q(i, r) * q(i, c)).sum();
                    a[(r, c)] += smoothing * s;
                }
            }
        }
        let rhs = nalgebra::DVector::from_fn(m, |j, _| (j..j + 3).map(|i| q(i, j) * y[i]).sum());
        let gamma = a
            .cholesky()
            .ok_or(AeroError::SingularFit {
                method: "cubic spline",
            })?
            .solve(&rhs);
        let values = (0..n)
            .map(|i| {
                let lo = i.saturating_sub(2);
                let correction: f64 = (lo..i.min(m - 1) + 1).map(|j| q(i, j) * gamma[j]).sum();
                y[i] - smoothing * correction
            })
            .collect();
        let mut second_derivatives = vec![0.0; n];
        second_derivatives[1..n - 1].copy_from_slice(gamma.as_slice());
        Ok(Self {
            knots: x.to_vec(),
            values,
            second_derivatives,
        })
    }

    /// Value and derivatives at `x`; outside the knots the end cubic pieces continue.
    pub fn eval(&self, x: f64) -> Derivatives {
        let n = self.knots.len();
        let i = self.knots.partition_point(|&k| k <= x).clamp(1, n - 1) - 1;
        let (x0, x1) = (self.knots[i], self.knots[i + 1]);
        let h = x1 - x0;
        let (g0, g1) = (self.values[i], self.values[i + 1]);
        let (m0, m1) = (self.second_derivatives[i], self.second_derivatives[i + 1]);
        let a = (x1 - x) / h;
        let b = (x - x0) / h;
        let value = a * g0 + b * g1 + ((a * a * a - a) * m0 + (b * b * b - b) * m1) * h * h / 6.0;
        let first = (g1 - g0) / h + ((1.0 - 3.0 * a * a) * m0 + (3.0 * b * b - 1.0) * m1) * h / 6.0;
        let second = a * m0 + b * m1;
        Derivatives {
            value,
            first,
            second,
        }
    }
}
