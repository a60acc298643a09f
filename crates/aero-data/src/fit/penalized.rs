//! A weighted, penalised cubic smoothing spline with optional slope breaks (kinks), its
//! smoothing chosen by generalised cross-validation (GCV).
//!
//! The curve g minimises
//!
//! ```text
//! sum_i w_i (y_i - g(x_i))^2 + lambda * integral g''(x)^2 dx,    w_i = 1 / sigma_i^2,
//! ```
//!
//! over continuous functions that are twice differentiable except at the kinks, where g' may
//! jump. sigma_i is the standard error of y_i (its 95 % half-width / 1.96) when the data carry
//! intervals, else 1. Between kinks the minimiser is a natural cubic spline with knots at the data
//! (Green and Silverman 1994, section 2.3): with g the values at the knots (the data abscissae and
//! the kinks), the penalty of a segment is g^T K g, K = Q R^-1 Q^T, and the values solve
//!
//! ```text
//! (W + lambda K) g = W y,       K = the sum of the segments' K, sharing the kinks' values,
//! ```
//!
//! a small definite system in the values themselves (well conditioned, unlike a truncated power
//! basis). The hat matrix is H = (W + lambda K)^-1 W. lambda is fixed or chosen by GCV (Craven and
//! Wahba 1979):
//!
//! ```text
//! V(lambda) = n RSS_w / (n - tr H)^2,   RSS_w = sum_i w_i (y_i - g(x_i))^2,
//! ```
//!
//! minimised on a logarithmic grid refined by golden-section search. The fit reports tr H (the
//! effective number of parameters) and chi^2 per degree of freedom, RSS_w / (n - tr H): near 1
//! when the residuals match the intervals, well above 1 when the curve cannot follow the data,
//! well below 1 when the intervals are wider than the scatter.

use serde::{Deserialize, Serialize};

use super::{CubicSpline, Derivatives};
use crate::error::{AeroError, Result};

/// How the smoothing weight of a [`PenalizedSpline`] is set.
#[derive(Debug, Clone, Copy, PartialEq, Serialize, Deserialize)]
#[serde(tag = "rule", rename_all = "snake_case")]
pub enum Smoothing {
    /// Chosen by generalised cross-validation.
    Gcv,
    /// This lambda, in (units of x)^3 times the weights' units.
    Fixed {
        /// lambda >= 0.
        lambda: f64,
    },
}

/// Where g' may jump.
#[derive(Debug, Clone, Copy, PartialEq, Serialize, Deserialize)]
#[serde(tag = "at", rename_all = "snake_case")]
pub enum Kinks {
    /// Nowhere: g is a smooth cubic spline.
    None,
    /// At one abscissa.
    One {
        /// The abscissa (same units as x).
        x: f64,
    },
    /// At +x and -x (a curve mirrored about zero).
    Symmetric {
        /// The positive abscissa.
        x: f64,
    },
}

impl Kinks {
    fn positions(self) -> Vec<f64> {
        match self {
            Self::None => Vec::new(),
            Self::One { x } => vec![x],
            Self::Symmetric { x } => vec![-x, x],
        }
    }
}

/// A fitted penalised spline: natural cubic pieces between kinks, with its selection diagnostics.
#[derive(Debug, Clone, PartialEq, Serialize, Deserialize)]
pub struct PenalizedSpline {
    /// The pieces, in order; consecutive pieces share their end knot (a kink).
    pub segments: Vec<CubicSpline>,
    /// The lambda used.
    pub lambda: f64,
    /// tr H, the effective number of parameters.
    pub effective_parameters: f64,
    /// RSS_w / (n - tr H).
    pub chi2_per_dof: f64,
    /// V(lambda).
    pub gcv: f64,
    /// Whether the data carried standard errors (else every weight was 1).
    pub weighted: bool,
}

/// The knots, the weights at them and the roughness matrix, assembled once.
struct Problem {
    /// Knot abscissae: the data and the kinks, increasing.
    nodes: Vec<f64>,
    /// The data value at each knot (0 at a kink without data).
    y: Vec<f64>,
    /// The weight at each knot (0 at a kink without data).
    w: Vec<f64>,
    /// Index ranges of the segments (inclusive ends shared at kinks).
    segments: Vec<(usize, usize)>,
    /// The roughness matrix K over all knots.
    k: nalgebra::DMatrix<f64>,
    /// Number of data points.
    points: usize,
}

/// Q (m x (m-2)) and R ((m-2) x (m-2)) of a natural spline on `x` (Green and Silverman, 2.3).
fn q_and_r(x: &[f64]) -> (nalgebra::DMatrix<f64>, nalgebra::DMatrix<f64>) {
    let m = x.len();
    let h: Vec<f64> = x.windows(2).map(|w| w[1] - w[0]).collect();
    let mut q = nalgebra::DMatrix::<f64>::zeros(m, m - 2);
    let mut r = nalgebra::DMatrix::<f64>::zeros(m - 2, m - 2);
    for j in 0..m - 2 {
        q[(j, j)] = 1.0 / h[j];
        q[(j + 1, j)] = -1.0 / h[j] - 1.0 / h[j + 1];
        q[(j + 2, j)] = 1.0 / h[j + 1];
        r[(j, j)] = (h[j] + h[j + 1]) / 3.0;
        if j + 1 < m - 2 {
            r[(j, j + 1)] = h[j + 1] / 6.0;
            r[(j + 1, j)] = h[j + 1] / 6.0;
        }
    }
    (q, r)
}

impl Problem {
    fn new(x: &[f64], y: &[f64], w: &[f64], kinks: &[f64]) -> Self {
        let mut nodes: Vec<(f64, Option<usize>)> =
            x.iter().enumerate().map(|(i, &xi)| (xi, Some(i))).collect();
        for &k in kinks {
            if !x
                .iter()
                .any(|&xi| (xi - k).abs() <= 1e-12 * (1.0 + k.abs()))
            {
                nodes.push((k, None));
            }
        }
        nodes.sort_by(|a, b| a.0.total_cmp(&b.0));
        let values: Vec<f64> = nodes.iter().map(|n| n.0).collect();
        let yy = nodes.iter().map(|n| n.1.map_or(0.0, |i| y[i])).collect();
        let ww = nodes.iter().map(|n| n.1.map_or(0.0, |i| w[i])).collect();
        let mut cuts = vec![0];
        for &k in kinks {
            if let Some(j) = values
                .iter()
                .position(|&v| (v - k).abs() <= 1e-12 * (1.0 + k.abs()))
            {
                cuts.push(j);
            }
        }
        cuts.push(values.len() - 1);
        cuts.sort_unstable();
        cuts.dedup();
        let segments: Vec<(usize, usize)> = cuts.windows(2).map(|c| (c[0], c[1])).collect();
        let n = values.len();
        let mut k = nalgebra::DMatrix::<f64>::zeros(n, n);
        for &(a, b) in &segments {
            if b - a < 2 {
                continue; // two knots: a straight piece, no curvature
            }
            let (q, r) = q_and_r(&values[a..=b]);
            let Some(r_inv) = r.cholesky().map(|c| c.inverse()) else {
                continue;
            };
            let ks = &q * r_inv * q.transpose();
            for i in 0..=b - a {
                for j in 0..=b - a {
                    k[(a + i, a + j)] += ks[(i, j)];
                }
            }
        }
        Self {
            nodes: values,
            y: yy,
            w: ww,
            segments,
            k,
            points: x.len(),
        }
    }

    /// The lambda scale at which the penalty and the data weigh alike.
    fn lambda_scale(&self) -> f64 {
        let tk: f64 = (0..self.k.nrows()).map(|i| self.k[(i, i)]).sum();
        self.w.iter().sum::<f64>() / tk.max(f64::MIN_POSITIVE)
    }

    /// The values at the knots, RSS_w and tr H at `lambda`.
    fn solve(&self, lambda: f64) -> Option<(Vec<f64>, f64, f64)> {
        let n = self.nodes.len();
        let mut m = &self.k * lambda;
        for i in 0..n {
            m[(i, i)] += self.w[i];
        }
        let chol = m.cholesky()?;
        let wy = nalgebra::DVector::from_fn(n, |i, _| self.w[i] * self.y[i]);
        let g = chol.solve(&wy);
        let rss = (0..n).map(|i| self.w[i] * (self.y[i] - g[i]).powi(2)).sum();
        let inverse = chol.inverse();
        let trace = (0..n).map(|i| inverse[(i, i)] * self.w[i]).sum();
        Some((g.iter().copied().collect(), rss, trace))
    }

    fn gcv(&self, lambda: f64) -> f64 {
        let n = self.points as f64;
        self.solve(lambda).map_or(f64::INFINITY, |(_, rss, trace)| {
            n * rss / (n - trace).max(1e-9).powi(2)
        })
    }

    /// The natural cubic pieces through the knot values `g`.
    fn pieces(&self, g: &[f64]) -> Vec<CubicSpline> {
        self.segments
            .iter()
            .map(|&(a, b)| {
                let knots = self.nodes[a..=b].to_vec();
                let values = g[a..=b].to_vec();
                let mut second_derivatives = vec![0.0; knots.len()];
                if knots.len() >= 3 {
                    let (q, r) = q_and_r(&knots);
                    let rhs = q.transpose() * nalgebra::DVector::from_column_slice(&values);
                    if let Some(c) = r.cholesky() {
                        let gamma = c.solve(&rhs);
                        second_derivatives[1..knots.len() - 1].copy_from_slice(gamma.as_slice());
                    }
                }
                CubicSpline {
                    knots,
                    values,
                    second_derivatives,
                }
            })
            .collect()
    }
}

impl PenalizedSpline {
    /// Fit `y(x)` with standard errors `sigma` (all 1 when `None`), slope breaks `kinks` and the
    /// smoothing rule `smoothing`.
    ///
    /// # Errors
    /// [`AeroError::FitOrderTooHigh`] with fewer than 4 points, [`AeroError::InvalidParameter`]
    /// for a non-positive or non-finite sigma, a negative lambda or a kink outside the data,
    /// [`AeroError::SingularFit`] when the system is not definite (lambda = 0 with a kink between
    /// data points).
    pub fn fit(
        x: &[f64],
        y: &[f64],
        sigma: Option<&[f64]>,
        smoothing: Smoothing,
        kinks: Kinks,
    ) -> Result<Self> {
        let n = x.len();
        if n < 4 {
            return Err(AeroError::FitOrderTooHigh {
                method: "penalised spline",
                order: 3,
                parameters: 4,
                points: n,
            });
        }
        let w: Vec<f64> = match sigma {
            Some(s) => s
                .iter()
                .map(|&s| {
                    if s.is_finite() && s > 0.0 {
                        Ok(1.0 / (s * s))
                    } else {
                        Err(AeroError::InvalidParameter {
                            name: "sigma",
                            value: s,
                            requirement: "finite and > 0",
                        })
                    }
                })
                .collect::<Result<_>>()?,
            None => vec![1.0; n],
        };
        let positions = kinks.positions();
        for &k in &positions {
            if !(k.is_finite() && k > x[0] && k < x[n - 1]) {
                return Err(AeroError::InvalidParameter {
                    name: "kink",
                    value: k,
                    requirement: "strictly inside the data interval",
                });
            }
        }
        let problem = Problem::new(x, y, &w, &positions);
        let lambda = match smoothing {
            Smoothing::Fixed { lambda } => {
                if !(lambda.is_finite() && lambda >= 0.0) {
                    return Err(AeroError::InvalidParameter {
                        name: "lambda",
                        value: lambda,
                        requirement: "finite and >= 0",
                    });
                }
                lambda
            }
            Smoothing::Gcv => select_by_gcv(&problem),
        };
        let (g, rss, trace) = problem.solve(lambda).ok_or(AeroError::SingularFit {
            method: "penalised spline",
        })?;
        let dof = (n as f64 - trace).max(1e-9);
        Ok(Self {
            segments: problem.pieces(&g),
            lambda,
            effective_parameters: trace,
            chi2_per_dof: rss / dof,
            gcv: n as f64 * rss / (dof * dof),
            weighted: sigma.is_some(),
        })
    }

    /// Value and derivatives at `x` (the piece that holds it; the end pieces continue outside).
    pub fn eval(&self, x: f64) -> Derivatives {
        let last = self.segments.len() - 1;
        let k = self
            .segments
            .iter()
            .position(|s| s.knots.last().is_some_and(|&end| x <= end))
            .unwrap_or(last);
        self.segments[k].eval(x)
    }
}

/// The lambda minimising V: a grid of 57 values a quarter decade apart over 1e-8 ... 1e6 times
/// the natural scale, then golden-section search in log lambda around the best grid point.
fn select_by_gcv(problem: &Problem) -> f64 {
    let scale = problem.lambda_scale();
    let grid: Vec<f64> = (0..=56).map(|k| -8.0 + 0.25 * k as f64).collect();
    let v = |log: f64| problem.gcv(scale * 10f64.powf(log));
    let (best, _) =
        grid.iter()
            .map(|&g| (g, v(g)))
            .fold((grid[0], f64::INFINITY), |acc, (g, value)| {
                if value < acc.1 { (g, value) } else { acc }
            });
    let (mut a, mut b) = (best - 0.25, best + 0.25);
    let ratio = 0.5 * (5f64.sqrt() - 1.0);
    for _ in 0..30 {
        let c = b - ratio * (b - a);
        let d = a + ratio * (b - a);
        if v(c) < v(d) {
            b = d;
        } else {
            a = c;
        }
    }
    scale * 10f64.powf(0.5 * (a + b))
}
