//! A weighted, penalised cubic smoothing spline with optional slope breaks (kinks), its
//! smoothing chosen by the unbiased risk estimate (UBRE) when the data carry intervals and by
//! generalised cross-validation (GCV) when they do not.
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
//! basis), solved once in its Demmler-Reinsch eigenbasis so that each trial lambda costs O(n)
//! (`spectral`). The hat matrix is H = (W + lambda K)^-1 W. lambda is fixed or chosen by GCV (Craven and
//! Wahba 1979):
//!
//! ```text
//! V(lambda) = n RSS_w / (n - tr H)^2,   RSS_w = sum_i w_i (y_i - g(x_i))^2,
//! ```
//!
//! which estimates the noise from the residuals, so on smooth data with small noise it can
//! choose to interpolate. When the data carry standard errors the noise is known, and the
//! unbiased risk estimate (Craven and Wahba 1979; Mallows' C_L) uses it:
//!
//! ```text
//! U(lambda) = RSS_w / n - 1 + 2 tr H / n,
//! ```
//!
//! the expected mean square error at the data in units of the noise ([`Smoothing::Ubre`];
//! [`Smoothing::Auto`] picks U with intervals and V without). Either is minimised on a
//! logarithmic grid refined by golden-section search. The fit reports tr H (the
//! effective number of parameters) and chi^2 per degree of freedom, RSS_w / (n - tr H): near 1
//! when the residuals match the intervals, well above 1 when the curve cannot follow the data,
//! well below 1 when the intervals are wider than the scatter.
//!
//! **On the circle** ([`PenalizedSpline::fit_periodic`]): when the data cover one whole period P
//! (the last abscissa is the first plus P, both the same point of the circle), the integral runs
//! round the circle and g, g' and g'' are continuous across the seam. The two end observations
//! become one knot (weight w_0 + w_n, their weighted mean as its value; RSS_w keeps the constant
//! w_0 w_n (y_0 - y_n)^2 / (w_0 + w_n) of their disagreement). Between consecutive kinks round the
//! circle the pieces are natural splines as on an interval (the last one wraps through the seam);
//! without kinks the one piece is a periodic cubic spline, whose Q and R are cyclic:
//!
//! ```text
//! Q_(j-1,j) = 1/h_(j-1),  Q_(j,j) = -1/h_(j-1) - 1/h_j,  Q_(j+1,j) = 1/h_j,
//! R_(j,j) = (h_(j-1) + h_j)/3,  R_(j,j+1) = R_(j+1,j) = h_j/6,   indices mod m, h_(m-1) = x_0 + P - x_(m-1).
//! ```

use serde::{Deserialize, Serialize};

use super::{CubicSpline, Derivatives};
use crate::error::{AeroError, Result};

mod spectral;

/// How the smoothing weight of a [`PenalizedSpline`] is set.
#[derive(Debug, Clone, Copy, PartialEq, Serialize, Deserialize)]
#[serde(tag = "rule", rename_all = "snake_case")]
pub enum Smoothing {
    /// Chosen by generalised cross-validation (the noise level estimated from the data).
    Gcv,
    /// Chosen by the unbiased risk estimate with the standard errors given as the noise
    /// (Craven and Wahba 1979; Mallows' C_L): needs the data's intervals.
    Ubre,
    /// [`Smoothing::Ubre`] when the data carry intervals, [`Smoothing::Gcv`] when they do not.
    Auto,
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
    /// The period, when the curve is periodic ([`Self::fit_periodic`]).
    #[serde(default)]
    pub period: Option<f64>,
}

/// One piece of the curve: the knots it runs through, in order.
struct Segment {
    /// Indices of its knots into [`Problem::nodes`] (a wrapped piece restarts at 0).
    nodes: Vec<usize>,
    /// Their abscissae, increasing (a wrapped piece adds the period past the seam).
    x: Vec<f64>,
    /// A periodic piece without ends (the whole circle, no kink).
    cyclic: bool,
}

/// The knots, the weights at them and the roughness matrix, assembled once.
struct Problem {
    /// Knot abscissae: the data and the kinks, increasing (on a circle without the seam's copy).
    nodes: Vec<f64>,
    /// The weight at each knot (0 at a kink without data).
    w: Vec<f64>,
    /// The pieces (consecutive pieces share their end knot, a kink).
    segments: Vec<Segment>,
    /// The roughness matrix K over all knots.
    k: nalgebra::DMatrix<f64>,
    /// Number of data points (on a circle the seam's two rows count once).
    points: usize,
    /// The period, on a circle.
    period: Option<f64>,
    /// The system in its eigenbasis (`None`: singular where the kinks carry no data).
    spectral: Option<spectral::Spectral>,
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

/// The cyclic Q and R (m x m) of a periodic spline on the knots `x` of period `period`.
fn cyclic_q_and_r(x: &[f64], period: f64) -> (nalgebra::DMatrix<f64>, nalgebra::DMatrix<f64>) {
    let m = x.len();
    let h: Vec<f64> = (0..m)
        .map(|j| {
            if j + 1 < m {
                x[j + 1] - x[j]
            } else {
                x[0] + period - x[j]
            }
        })
        .collect();
    let mut q = nalgebra::DMatrix::<f64>::zeros(m, m);
    let mut r = nalgebra::DMatrix::<f64>::zeros(m, m);
    for j in 0..m {
        let (before, after) = ((j + m - 1) % m, (j + 1) % m);
        q[(before, j)] += 1.0 / h[before];
        q[(j, j)] += -1.0 / h[before] - 1.0 / h[j];
        q[(after, j)] += 1.0 / h[j];
        r[(j, j)] += (h[before] + h[j]) / 3.0;
        r[(j, after)] += h[j] / 6.0;
        r[(after, j)] += h[j] / 6.0;
    }
    (q, r)
}

/// Whether `a` and `b` are the same abscissa (to rounding).
fn same(a: f64, b: f64) -> bool {
    (a - b).abs() <= 1e-12 * (1.0 + a.abs().max(b.abs()))
}

impl Problem {
    /// `period`: the data cover one period (the last point is the first's copy on the circle).
    fn new(x: &[f64], y: &[f64], w: &[f64], kinks: &[f64], period: Option<f64>) -> Self {
        let n = x.len();
        // on the circle the last observation is the first knot seen again: merge them
        let data: Vec<(f64, f64, f64)> = match period {
            Some(_) => {
                let (w0, w1) = (w[0], w[n - 1]);
                let merged_y = (w0 * y[0] + w1 * y[n - 1]) / (w0 + w1);
                let mut data: Vec<_> = (0..n - 1).map(|i| (x[i], y[i], w[i])).collect();
                data[0] = (x[0], merged_y, 0.5 * (w0 + w1));
                data
            }
            None => (0..n).map(|i| (x[i], y[i], w[i])).collect(),
        };
        let points = data.len();
        let mut nodes: Vec<(f64, f64, f64)> = data.clone();
        for &k in kinks {
            if !data.iter().any(|d| same(d.0, k)) {
                nodes.push((k, 0.0, 0.0));
            }
        }
        nodes.sort_by(|a, b| a.0.total_cmp(&b.0));
        let values: Vec<f64> = nodes.iter().map(|n| n.0).collect();
        let mut cuts: Vec<usize> = kinks
            .iter()
            .filter_map(|&k| values.iter().position(|&v| same(v, k)))
            .collect();
        cuts.sort_unstable();
        cuts.dedup();
        let segments = Self::segments(&values, &cuts, period);
        let count = values.len();
        let mut k = nalgebra::DMatrix::<f64>::zeros(count, count);
        for segment in &segments {
            let m = segment.nodes.len();
            let (q, r) = match (segment.cyclic, period) {
                (true, Some(p)) => cyclic_q_and_r(&segment.x, p),
                _ if m >= 3 => q_and_r(&segment.x),
                _ => continue, // two knots: a straight piece, no curvature
            };
            let Some(r_inv) = r.cholesky().map(|c| c.inverse()) else {
                continue;
            };
            let ks = &q * r_inv * q.transpose();
            for (i, &gi) in segment.nodes.iter().enumerate() {
                for (j, &gj) in segment.nodes.iter().enumerate() {
                    k[(gi, gj)] += ks[(i, j)];
                }
            }
        }
        let y: Vec<f64> = nodes.iter().map(|n| n.1).collect();
        let w: Vec<f64> = nodes.iter().map(|n| n.2).collect();
        Self {
            spectral: spectral::Spectral::new(&k, &w, &y),
            nodes: values,
            w,
            segments,
            k,
            points,
            period,
        }
    }

    /// The pieces between the knots `cuts` (the kinks): on an interval from the first knot to the
    /// last; on a circle from kink to kink, the last one wrapping through the seam, or one cyclic
    /// piece when there is no kink.
    fn segments(values: &[f64], cuts: &[usize], period: Option<f64>) -> Vec<Segment> {
        let count = values.len();
        let piece = |range: std::ops::RangeInclusive<usize>| Segment {
            nodes: range.clone().collect(),
            x: values[range].to_vec(),
            cyclic: false,
        };
        match period {
            None => {
                let mut ends = vec![0];
                ends.extend(cuts.iter().copied().filter(|&c| c != 0 && c != count - 1));
                ends.push(count - 1);
                ends.windows(2).map(|e| piece(e[0]..=e[1])).collect()
            }
            Some(_) if cuts.is_empty() => vec![Segment {
                nodes: (0..count).collect(),
                x: values.to_vec(),
                cyclic: true,
            }],
            Some(p) => {
                let mut segments: Vec<Segment> =
                    cuts.windows(2).map(|c| piece(c[0]..=c[1])).collect();
                let (last, first) = (cuts[cuts.len() - 1], cuts[0]);
                let mut wrap = piece(last..=count - 1);
                wrap.nodes.extend(0..=first);
                wrap.x.extend(values[0..=first].iter().map(|v| v + p));
                segments.push(wrap);
                segments
            }
        }
    }

    /// The lambda scale at which the penalty and the data weigh alike.
    fn lambda_scale(&self) -> f64 {
        let tk: f64 = (0..self.k.nrows()).map(|i| self.k[(i, i)]).sum();
        self.w.iter().sum::<f64>() / tk.max(f64::MIN_POSITIVE)
    }

    /// The values at the knots, RSS_w and tr H at `lambda`.
    fn solve(&self, lambda: f64) -> Option<(Vec<f64>, f64, f64)> {
        let spectral = self.spectral.as_ref()?;
        let (rss, trace) = spectral.residual_and_trace(lambda);
        Some((spectral.values(lambda, self.nodes.len()), rss, trace))
    }

    /// RSS_w and tr H at `lambda` (what the criteria need), in O(n).
    fn residual_and_trace(&self, lambda: f64) -> Option<(f64, f64)> {
        Some(self.spectral.as_ref()?.residual_and_trace(lambda))
    }

    /// U(lambda) = RSS_w / n - 1 + 2 tr H / n: the expected mean square error of the fit at the
    /// data, in units of the noise, when the weights are the inverse variances.
    fn ubre(&self, lambda: f64) -> f64 {
        let n = self.points as f64;
        self.residual_and_trace(lambda)
            .map_or(f64::INFINITY, |(rss, trace)| {
                rss / n - 1.0 + 2.0 * trace / n
            })
    }

    fn gcv(&self, lambda: f64) -> f64 {
        let n = self.points as f64;
        self.residual_and_trace(lambda)
            .map_or(f64::INFINITY, |(rss, trace)| {
                n * rss / (n - trace).max(1e-9).powi(2)
            })
    }

    /// The cubic pieces through the knot values `g`: natural between kinks, periodic without.
    fn pieces(&self, g: &[f64]) -> Vec<CubicSpline> {
        self.segments
            .iter()
            .map(|segment| {
                let mut knots = segment.x.clone();
                let mut values: Vec<f64> = segment.nodes.iter().map(|&i| g[i]).collect();
                let m = knots.len();
                let mut second_derivatives = vec![0.0; m];
                let solved = |(q, r): (nalgebra::DMatrix<f64>, nalgebra::DMatrix<f64>)| {
                    let rhs = q.transpose() * nalgebra::DVector::from_column_slice(&values);
                    r.cholesky().map(|c| c.solve(&rhs))
                };
                match (segment.cyclic, self.period) {
                    (true, Some(p)) => {
                        if let Some(gamma) = solved(cyclic_q_and_r(&knots, p)) {
                            second_derivatives.copy_from_slice(gamma.as_slice());
                        }
                        // close the circle: the first knot again, one period on
                        knots.push(knots[0] + p);
                        values.push(values[0]);
                        second_derivatives.push(second_derivatives[0]);
                    }
                    _ if m >= 3 => {
                        if let Some(gamma) = solved(q_and_r(&knots)) {
                            second_derivatives[1..m - 1].copy_from_slice(gamma.as_slice());
                        }
                    }
                    _ => {}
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
        Self::fit_on(x, y, sigma, smoothing, kinks, None)
    }

    /// As [`Self::fit`], for data that cover one period: `x[n-1] = x[0] + period`, the same point
    /// of the circle tabulated twice. The curve is periodic (continuous with two continuous
    /// derivatives across the seam, except at kinks) and is evaluated at any abscissa.
    ///
    /// # Errors
    /// Those of [`Self::fit`], and [`AeroError::InvalidParameter`] when the data do not span one
    /// period.
    pub fn fit_periodic(
        x: &[f64],
        y: &[f64],
        sigma: Option<&[f64]>,
        smoothing: Smoothing,
        kinks: Kinks,
    ) -> Result<Self> {
        let span = x.last().zip(x.first()).map_or(0.0, |(b, a)| b - a);
        if !(span.is_finite() && span > 0.0) {
            return Err(AeroError::InvalidParameter {
                name: "the data's span (one period)",
                value: span,
                requirement: "finite and > 0",
            });
        }
        Self::fit_on(x, y, sigma, smoothing, kinks, Some(span))
    }

    fn fit_on(
        x: &[f64],
        y: &[f64],
        sigma: Option<&[f64]>,
        smoothing: Smoothing,
        kinks: Kinks,
        period: Option<f64>,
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
        let problem = Problem::new(x, y, &w, &positions, period);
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
            Smoothing::Gcv => select_by(&problem, Problem::gcv),
            Smoothing::Ubre if sigma.is_none() => {
                return Err(AeroError::IntervalsRequired {
                    method: "penalised spline",
                    rule: "the unbiased risk estimate",
                });
            }
            Smoothing::Ubre => select_by(&problem, Problem::ubre),
            Smoothing::Auto if sigma.is_some() => select_by(&problem, Problem::ubre),
            Smoothing::Auto => select_by(&problem, Problem::gcv),
        };
        let (g, rss, trace) = problem.solve(lambda).ok_or(AeroError::SingularFit {
            method: "penalised spline",
        })?;
        let points = problem.points as f64;
        let dof = (points - trace).max(1e-9);
        Ok(Self {
            segments: problem.pieces(&g),
            lambda,
            effective_parameters: trace,
            chi2_per_dof: rss / dof,
            gcv: points * rss / (dof * dof),
            weighted: sigma.is_some(),
            period,
        })
    }

    /// Value and derivatives at `x` (the piece that holds it; the end pieces continue outside,
    /// and a periodic curve is taken round the circle first).
    pub fn eval(&self, x: f64) -> Derivatives {
        let last = self.segments.len() - 1;
        let x = match self.period {
            Some(p) => {
                let start = self.segments[0].knots[0];
                start + (x - start).rem_euclid(p)
            }
            None => x,
        };
        let k = self
            .segments
            .iter()
            .position(|s| s.knots.last().is_some_and(|&end| x <= end))
            .unwrap_or(last);
        self.segments[k].eval(x)
    }
}

/// The lambda minimising `criterion` (V or U): a grid of 57 values a quarter decade apart over
/// 1e-8 ... 1e6 times the natural scale, then golden-section search in log lambda around the best
/// grid point.
fn select_by(problem: &Problem, criterion: fn(&Problem, f64) -> f64) -> f64 {
    let scale = problem.lambda_scale();
    let grid: Vec<f64> = (0..=56).map(|k| -8.0 + 0.25 * k as f64).collect();
    let v = |log: f64| criterion(problem, scale * 10f64.powf(log));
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
