//! Smooth fits of tabulated curves, with analytic first and second derivatives.
//!
//! The paper fits the wind-tunnel curves of its Fig. 3 "to express the coefficients as functions of
//! the attack angle alpha and then to obtain the derivatives of different orders". The linear
//! model needs C(alpha) and C'(alpha) at the equilibrium angle; the nonlinear model needs C(alpha)
//! along a trajectory. Three families are offered, all evaluated with exact derivatives:
//!
//! * [`Polynomial`]: least squares in the scaled variable s = (x - c)/h on [-1, 1];
//! * [`FourierSeries`]: least squares in a0 + sum_k (a_k cos k x + b_k sin k x), natural for angles;
//! * [`CubicSpline`]: the natural cubic smoothing spline minimising
//!   sum_i (y_i - g(x_i))^2 + lambda * integral g''(x)^2 dx, which interpolates for lambda = 0;
//! * [`PenalizedSpline`]: the same criterion weighted by the data's standard errors, with slope
//!   breaks where the data have kinks, and lambda chosen by generalised cross-validation.
//!
//! Every fit reports its residual at the data points ([`FitReport`]) and, when the data carry
//! standard errors, chi^2 per degree of freedom.

mod fourier;
mod penalized;
mod polynomial;
mod spline;

pub use fourier::FourierSeries;
pub use penalized::{Kinks, PenalizedSpline, Smoothing};
pub use polynomial::Polynomial;
pub use spline::CubicSpline;

use serde::{Deserialize, Serialize};

use std::f64::consts::TAU;

use crate::error::{AeroError, Result};

/// A value with its first and second derivatives with respect to the abscissa.
#[derive(Debug, Clone, Copy, PartialEq, Default, Serialize, Deserialize)]
pub struct Derivatives {
    /// f(x).
    pub value: f64,
    /// f'(x).
    pub first: f64,
    /// f''(x).
    pub second: f64,
}

/// How to fit a tabulated curve.
#[derive(Debug, Clone, Copy, PartialEq, Serialize, Deserialize)]
#[serde(tag = "method", rename_all = "snake_case")]
pub enum FitMethod {
    /// Least-squares polynomial of this order (degree).
    Polynomial {
        /// The degree.
        order: usize,
    },
    /// Least-squares Fourier series with harmonics 1..=order (period 2 pi in the abscissa).
    Fourier {
        /// The highest harmonic.
        order: usize,
    },
    /// Natural cubic smoothing spline; `smoothing = 0` interpolates.
    CubicSpline {
        /// The weight lambda of the roughness penalty, in (units of y)^2 (units of x)^3.
        smoothing: f64,
    },
    /// Penalised cubic spline weighted by the data's standard errors, with slope breaks at
    /// `kinks` and the smoothing chosen by `smoothing` (see [`PenalizedSpline`]).
    PenalizedSpline {
        /// How lambda is chosen.
        smoothing: Smoothing,
        /// Where the slope may jump.
        kinks: Kinks,
    },
}

impl Default for FitMethod {
    /// The interpolating cubic spline: it reproduces the data exactly and assumes nothing.
    fn default() -> Self {
        Self::CubicSpline { smoothing: 0.0 }
    }
}

/// How well a fit reproduces its data.
#[derive(Debug, Clone, Copy, PartialEq, Serialize, Deserialize)]
pub struct FitReport {
    /// Number of data points.
    pub points: usize,
    /// Root-mean-square residual y_i - f(x_i).
    pub rms_residual: f64,
    /// Largest absolute residual.
    pub max_abs_residual: f64,
    /// sum_i ((y_i - f(x_i)) / sigma_i)^2 / (n - p) with p the (effective) number of
    /// parameters, when the data carry standard errors and n > p.
    #[serde(default)]
    pub chi2_per_dof: Option<f64>,
    /// The effective number of parameters p (tr H for a penalised spline).
    #[serde(default)]
    pub effective_parameters: Option<f64>,
    /// The smoothing weight chosen, for a penalised spline.
    #[serde(default)]
    pub lambda: Option<f64>,
}

/// A fitted curve of any family, defined on the interval of its data, or on the whole circle
/// when it was fitted periodic ([`FittedCurve::fit_periodic`]).
#[derive(Debug, Clone, PartialEq, Serialize, Deserialize)]
pub struct FittedCurve {
    /// The curve itself.
    pub curve: Curve,
    /// The data interval: queries outside it are errors, unless the curve is periodic.
    pub domain: (f64, f64),
    /// The residual at the data points.
    pub report: FitReport,
    /// The period (the domain's length) of a periodic curve: it is evaluated at any abscissa.
    #[serde(default)]
    pub period: Option<f64>,
}

/// The curve families.
#[derive(Debug, Clone, PartialEq, Serialize, Deserialize)]
#[serde(tag = "family", rename_all = "snake_case")]
pub enum Curve {
    /// See [`Polynomial`].
    Polynomial(Polynomial),
    /// See [`FourierSeries`].
    Fourier(FourierSeries),
    /// See [`CubicSpline`].
    Spline(CubicSpline),
    /// See [`PenalizedSpline`].
    Penalized(PenalizedSpline),
}

impl Curve {
    /// Value and derivatives at `x`, with no range check.
    pub fn eval(&self, x: f64) -> Derivatives {
        match self {
            Self::Polynomial(p) => p.eval(x),
            Self::Fourier(f) => f.eval(x),
            Self::Spline(s) => s.eval(x),
            Self::Penalized(s) => s.eval(x),
        }
    }
}

impl FittedCurve {
    /// Fit `y(x)`; `x` must be strictly increasing and finite (the table types guarantee it).
    ///
    /// # Errors
    /// [`AeroError::FitOrderTooHigh`] when the fit has more parameters than points,
    /// [`AeroError::InvalidParameter`] for a negative smoothing weight,
    /// [`AeroError::SingularFit`] when the least-squares system is singular.
    pub fn fit(x: &[f64], y: &[f64], method: FitMethod) -> Result<Self> {
        Self::fit_with_errors(x, y, None, method)
    }

    /// Fit `y(x)` whose values have standard errors `sigma`: the penalised spline weights by
    /// them; every method reports chi^2 per degree of freedom against them.
    ///
    /// # Errors
    /// Those of [`Self::fit`], and [`AeroError::InvalidParameter`] for a non-positive sigma.
    pub fn fit_with_errors(
        x: &[f64],
        y: &[f64],
        sigma: Option<&[f64]>,
        method: FitMethod,
    ) -> Result<Self> {
        let n = x.len();
        let (curve, parameters, lambda) = match method {
            FitMethod::Polynomial { order } => (
                Curve::Polynomial(Polynomial::fit(x, y, order)?),
                Some((order + 1) as f64),
                None,
            ),
            FitMethod::Fourier { order } => (
                Curve::Fourier(FourierSeries::fit(x, y, order)?),
                Some((2 * order + 1) as f64),
                None,
            ),
            FitMethod::CubicSpline { smoothing } => (
                Curve::Spline(CubicSpline::fit(x, y, smoothing)?),
                (smoothing == 0.0).then_some(n as f64),
                None,
            ),
            FitMethod::PenalizedSpline { smoothing, kinks } => {
                let s = PenalizedSpline::fit(x, y, sigma, smoothing, kinks)?;
                let (p, l) = (s.effective_parameters, s.lambda);
                (Curve::Penalized(s), Some(p), Some(l))
            }
        };
        Ok(Self::assess(x, y, sigma, curve, parameters, lambda, None))
    }

    /// Fit `y(x)` on the circle: `x` covers one period of 2 pi (radians), its last abscissa the
    /// first one again (`x[n-1] = x[0] + 2 pi`), and the curve is continuous round the circle and
    /// evaluated at any angle. The Fourier series is periodic by construction; the splines are
    /// fitted periodic ([`PenalizedSpline::fit_periodic`]; the smoothing spline of
    /// [`FitMethod::CubicSpline`] is the same criterion with unit weights, so it is fitted that
    /// way and reported as a penalised spline). A polynomial cannot be periodic: it keeps the
    /// interval of its data, as [`Self::fit_with_errors`] gives it.
    ///
    /// # Errors
    /// Those of [`Self::fit_with_errors`], and [`AeroError::InvalidParameter`] when `x` does not
    /// span 2 pi.
    pub fn fit_periodic(
        x: &[f64],
        y: &[f64],
        sigma: Option<&[f64]>,
        method: FitMethod,
    ) -> Result<Self> {
        let span = x.last().zip(x.first()).map_or(0.0, |(b, a)| b - a);
        if (span - TAU).abs() > 1e-9 {
            return Err(AeroError::InvalidParameter {
                name: "the angles' span (one turn, rad)",
                value: span,
                requirement: "2 pi: the first and the last angle the same direction",
            });
        }
        let penalized = |smoothing, kinks, sigma| -> Result<_> {
            let s = PenalizedSpline::fit_periodic(x, y, sigma, smoothing, kinks)?;
            let (p, l) = (s.effective_parameters, s.lambda);
            Ok((Curve::Penalized(s), Some(p), Some(l)))
        };
        let (curve, parameters, lambda) = match method {
            FitMethod::Polynomial { .. } => return Self::fit_with_errors(x, y, sigma, method),
            FitMethod::Fourier { order } => (
                Curve::Fourier(FourierSeries::fit(x, y, order)?),
                Some((2 * order + 1) as f64),
                None,
            ),
            FitMethod::CubicSpline { smoothing } => {
                penalized(Smoothing::Fixed { lambda: smoothing }, Kinks::None, None)?
            }
            FitMethod::PenalizedSpline { smoothing, kinks } => penalized(smoothing, kinks, sigma)?,
        };
        Ok(Self::assess(
            x,
            y,
            sigma,
            curve,
            parameters,
            lambda,
            Some(TAU),
        ))
    }

    /// The fit's report at its data, and the curve on its domain.
    fn assess(
        x: &[f64],
        y: &[f64],
        sigma: Option<&[f64]>,
        curve: Curve,
        parameters: Option<f64>,
        lambda: Option<f64>,
        period: Option<f64>,
    ) -> Self {
        let n = x.len();
        let mut report = residual_report(x, y, |xi| curve.eval(xi).value);
        report.effective_parameters = parameters;
        report.lambda = lambda;
        // on the circle the last row is the first point again: one observation
        let points = if period.is_some() { n - 1 } else { n };
        if let (Some(sigma), Some(p)) = (sigma, parameters) {
            // with less than half a degree of freedom left the fit interpolates, and chi^2 per
            // degree of freedom means nothing
            let dof = points as f64 - p;
            if dof >= 0.5 && sigma.len() == n {
                let chi2: f64 = x[..points]
                    .iter()
                    .zip(y)
                    .zip(sigma)
                    .map(|((&xi, &yi), &si)| ((yi - curve.eval(xi).value) / si).powi(2))
                    .sum();
                report.chi2_per_dof = Some(chi2 / dof);
            }
        }
        Self {
            curve,
            domain: (x[0], x[n - 1]),
            report,
            period,
        }
    }

    /// Value and derivatives at `x`.
    ///
    /// # Errors
    /// [`AeroError::OutOfRange`] when `x` lies outside the data interval (a periodic curve takes
    /// any finite `x` round the circle); `quantity` names it.
    pub fn eval(&self, x: f64, quantity: &'static str) -> Result<Derivatives> {
        let (min, max) = self.domain;
        if let Some(period) = self.period {
            if !x.is_finite() {
                return Err(AeroError::OutOfRange {
                    quantity,
                    value: x,
                    min: f64::NEG_INFINITY,
                    max: f64::INFINITY,
                });
            }
            return Ok(self.curve.eval(min + (x - min).rem_euclid(period)));
        }
        // A relative slack of a few ulps lets the end points themselves through after unit
        // conversions (degrees to radians) without admitting any real extrapolation.
        let slack = 4.0 * f64::EPSILON * min.abs().max(max.abs()).max(1.0);
        if x.is_nan() || x < min - slack || x > max + slack {
            return Err(AeroError::OutOfRange {
                quantity,
                value: x,
                min,
                max,
            });
        }
        Ok(self.curve.eval(x.clamp(min, max)))
    }
}

/// Residual statistics of `f` at the data points.
pub(crate) fn residual_report(x: &[f64], y: &[f64], f: impl Fn(f64) -> f64) -> FitReport {
    let mut sum_sq = 0.0;
    let mut max_abs: f64 = 0.0;
    for (&xi, &yi) in x.iter().zip(y) {
        let r = yi - f(xi);
        sum_sq += r * r;
        max_abs = max_abs.max(r.abs());
    }
    FitReport {
        points: x.len(),
        rms_residual: (sum_sq / x.len().max(1) as f64).sqrt(),
        max_abs_residual: max_abs,
        chi2_per_dof: None,
        effective_parameters: None,
        lambda: None,
    }
}

/// Solve the least-squares problem `min |A c - y|` by SVD; used by the polynomial and Fourier fits.
pub(crate) fn least_squares(
    method: &'static str,
    rows: usize,
    cols: usize,
    basis: impl Fn(usize, usize) -> f64,
    y: &[f64],
) -> Result<Vec<f64>> {
    let a = nalgebra::DMatrix::from_fn(rows, cols, basis);
    let b = nalgebra::DVector::from_column_slice(y);
    let svd = a.svd(true, true);
    let largest = svd.singular_values.max();
    let smallest = svd.singular_values.min();
    if largest.is_nan() || largest <= 0.0 || smallest <= largest * 1e-13 {
        return Err(AeroError::SingularFit { method });
    }
    let solution = svd
        .solve(&b, largest * 1e-14)
        .map_err(|_| AeroError::SingularFit { method })?;
    Ok(solution.iter().copied().collect())
}

/// Check a fit has no more parameters than points.
pub(crate) fn check_order(
    method: &'static str,
    order: usize,
    parameters: usize,
    points: usize,
) -> Result<()> {
    if parameters > points {
        Err(AeroError::FitOrderTooHigh {
            method,
            order,
            parameters,
            points,
        })
    } else {
        Ok(())
    }
}
