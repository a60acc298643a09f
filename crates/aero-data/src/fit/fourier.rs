//! Fourier series f(x) = a0 + sum_{k=1..n} (a_k cos k x + b_k sin k x), period 2 pi in x.
//!
//! For coefficient curves over the rivulet angle this is the natural basis: a cylinder's
//! coefficients are 2 pi periodic in the angle. The same type serves as an analytic coefficient
//! function for tests and examples (see [`crate::AnalyticCoefficients`]), and as the result of a
//! least-squares fit of chosen order.

use serde::{Deserialize, Serialize};

use super::{Derivatives, check_order, least_squares};
use crate::error::Result;

/// A truncated Fourier series in x (radians when x is an angle).
#[derive(Debug, Clone, PartialEq, Default, Serialize, Deserialize)]
pub struct FourierSeries {
    /// The mean a0.
    pub mean: f64,
    /// a_1 ... a_n, the cosine amplitudes.
    pub cos: Vec<f64>,
    /// b_1 ... b_n, the sine amplitudes (same length as `cos`).
    pub sin: Vec<f64>,
}

impl FourierSeries {
    /// A series from its mean and amplitudes; missing sine or cosine terms count as zero.
    pub fn new(mean: f64, cos: &[f64], sin: &[f64]) -> Self {
        let n = cos.len().max(sin.len());
        let pad = |v: &[f64]| (0..n).map(|k| v.get(k).copied().unwrap_or(0.0)).collect();
        Self {
            mean,
            cos: pad(cos),
            sin: pad(sin),
        }
    }

    /// The least-squares series with harmonics 1..=`order`.
    ///
    /// # Errors
    /// When `2 order + 1` exceeds the number of points or the system is singular (for instance when
    /// the points span too small an interval to separate the harmonics).
    pub fn fit(x: &[f64], y: &[f64], order: usize) -> Result<Self> {
        check_order("Fourier", order, 2 * order + 1, x.len())?;
        let basis = |i: usize, j: usize| match j {
            0 => 1.0,
            j if j % 2 == 1 => (x[i] * j.div_ceil(2) as f64).cos(),
            j => (x[i] * (j / 2) as f64).sin(),
        };
        let c = least_squares("Fourier", x.len(), 2 * order + 1, basis, y)?;
        let cos = (0..order).map(|k| c[2 * k + 1]).collect();
        let sin = (0..order).map(|k| c[2 * k + 2]).collect();
        Ok(Self {
            mean: c[0],
            cos,
            sin,
        })
    }

    /// Value and derivatives at `x`.
    pub fn eval(&self, x: f64) -> Derivatives {
        let mut d = Derivatives {
            value: self.mean,
            first: 0.0,
            second: 0.0,
        };
        for (k, (&a, &b)) in self.cos.iter().zip(&self.sin).enumerate() {
            let kf = (k + 1) as f64;
            let (s, c) = (kf * x).sin_cos();
            d.value += a * c + b * s;
            d.first += kf * (b * c - a * s);
            d.second -= kf * kf * (a * c + b * s);
        }
        d
    }
}
