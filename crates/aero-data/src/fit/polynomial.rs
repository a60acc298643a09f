//! Least-squares polynomial p(x) = sum_k c_k s^k in the scaled variable s = (x - center)/half_width.
//!
//! Scaling the abscissa to [-1, 1] keeps the normal equations well conditioned for the orders a
//! coefficient curve needs (up to about 12); the system is solved by SVD. Derivatives follow from
//! Horner's scheme, with ds/dx = 1/half_width.

use serde::{Deserialize, Serialize};

use super::{Derivatives, check_order, least_squares};
use crate::error::Result;

/// A polynomial in the scaled abscissa.
#[derive(Debug, Clone, PartialEq, Serialize, Deserialize)]
pub struct Polynomial {
    /// c_0 ... c_n, lowest power first.
    pub coefficients: Vec<f64>,
    /// The centre c of the scaling.
    pub center: f64,
    /// The half width h of the scaling.
    pub half_width: f64,
}

impl Polynomial {
    /// The least-squares polynomial of degree `order` through the points.
    ///
    /// # Errors
    /// When `order + 1` exceeds the number of points or the system is singular.
    pub fn fit(x: &[f64], y: &[f64], order: usize) -> Result<Self> {
        check_order("polynomial", order, order + 1, x.len())?;
        let center = 0.5 * (x[0] + x[x.len() - 1]);
        let half_width = (0.5 * (x[x.len() - 1] - x[0])).max(f64::MIN_POSITIVE);
        let basis = |i: usize, k: usize| ((x[i] - center) / half_width).powi(k as i32);
        let coefficients = least_squares("polynomial", x.len(), order + 1, basis, y)?;
        Ok(Self {
            coefficients,
            center,
            half_width,
        })
    }

    /// Value and derivatives at `x`.
    pub fn eval(&self, x: f64) -> Derivatives {
        let s = (x - self.center) / self.half_width;
        let (mut p, mut dp, mut ddp) = (0.0, 0.0, 0.0);
        for &c in self.coefficients.iter().rev() {
            ddp = ddp * s + 2.0 * dp;
            dp = dp * s + p;
            p = p * s + c;
        }
        let inv_h = 1.0 / self.half_width;
        Derivatives {
            value: p,
            first: dp * inv_h,
            second: ddp * inv_h * inv_h,
        }
    }
}
