//! The penalised spline's system in its Demmler-Reinsch basis: one symmetric eigendecomposition,
//! after which every lambda costs O(n).
//!
//! The knots split into the data knots a (w > 0) and the knots without data b (the kinks, w = 0).
//! The values at b carry no data, so they minimise the penalty given the values at a:
//! g_b = -K_bb^-1 K_ba g_a, and the penalty on a is the Schur complement
//! K' = K_aa - K_ab K_bb^-1 K_ba. With W = diag(w_a), the scaled penalty
//! W^-1/2 K' W^-1/2 = U D U^T (D >= 0, the Demmler-Reinsch eigenvalues) diagonalises the system
//! (W + lambda K') g_a = W y_a (Green and Silverman 1994, section 3.2.2; Demmler and Reinsch 1975):
//!
//! ```text
//! g_a = W^-1/2 U (I + lambda D)^-1 c,        c = U^T W^1/2 y_a,
//! tr H = sum_i 1 / (1 + lambda d_i),
//! RSS_w = sum_i (lambda d_i c_i / (1 + lambda d_i))^2,
//! ```
//!
//! the same fit, hat trace and residual as the dense system, to rounding.

use nalgebra::{DMatrix, DVector};

/// The eigenbasis of one penalised-spline problem (its knots, weights and data fixed).
pub(super) struct Spectral {
    /// Indices of the knots with data (w > 0).
    data_knots: Vec<usize>,
    /// Indices of the knots without data (w = 0).
    free_knots: Vec<usize>,
    /// sqrt(w) at the data knots.
    sqrt_w: Vec<f64>,
    /// U, the eigenvectors (columns).
    basis: DMatrix<f64>,
    /// d_i >= 0.
    eigenvalues: Vec<f64>,
    /// c = U^T W^1/2 y_a.
    coordinates: Vec<f64>,
    /// -K_bb^-1 K_ba: the free knots' values from the data knots'.
    extension: DMatrix<f64>,
}

impl Spectral {
    /// The basis of the system with roughness matrix `k` over all knots, weights `w` and data
    /// `y` at them; `None` when the free knots' block of `k` is singular.
    pub(super) fn new(k: &DMatrix<f64>, w: &[f64], y: &[f64]) -> Option<Self> {
        let (data_knots, free_knots): (Vec<usize>, Vec<usize>) =
            (0..w.len()).partition(|&i| w[i] > 0.0);
        let block = |rows: &[usize], cols: &[usize]| {
            DMatrix::from_fn(rows.len(), cols.len(), |i, j| k[(rows[i], cols[j])])
        };
        let k_aa = block(&data_knots, &data_knots);
        let (penalty, extension) = if free_knots.is_empty() {
            (k_aa, DMatrix::zeros(0, data_knots.len()))
        } else {
            let k_ba = block(&free_knots, &data_knots);
            let extension = -block(&free_knots, &free_knots).cholesky()?.solve(&k_ba);
            (k_aa + k_ba.transpose() * &extension, extension)
        };
        let sqrt_w: Vec<f64> = data_knots.iter().map(|&i| w[i].sqrt()).collect();
        let n = data_knots.len();
        let scaled = DMatrix::from_fn(n, n, |i, j| {
            0.5 * (penalty[(i, j)] + penalty[(j, i)]) / (sqrt_w[i] * sqrt_w[j])
        });
        let eigen = scaled.symmetric_eigen();
        let weighted_y = DVector::from_fn(n, |i, _| sqrt_w[i] * y[data_knots[i]]);
        let coordinates = (eigen.eigenvectors.transpose() * weighted_y)
            .iter()
            .copied()
            .collect();
        // the penalty's null space (the straight lines) is exact: an eigenvalue within rounding
        // of zero (n eps of the largest, the numerical-rank rule) is zero, not a stiff lambda's
        // leak into the line's two parameters
        let largest = eigen.eigenvalues.iter().fold(0.0f64, |m, d| m.max(d.abs()));
        let rounding = n as f64 * f64::EPSILON * largest;
        let eigenvalues = eigen
            .eigenvalues
            .iter()
            .map(|&d| if d > rounding { d } else { 0.0 })
            .collect();
        Some(Self {
            data_knots,
            free_knots,
            sqrt_w,
            eigenvalues,
            basis: eigen.eigenvectors,
            coordinates,
            extension,
        })
    }

    /// (RSS_w, tr H) at `lambda`, in O(n).
    pub(super) fn residual_and_trace(&self, lambda: f64) -> (f64, f64) {
        self.eigenvalues
            .iter()
            .zip(&self.coordinates)
            .fold((0.0, 0.0), |(rss, trace), (&d, &c)| {
                let shrink = 1.0 / (1.0 + lambda * d);
                (rss + (lambda * d * c * shrink).powi(2), trace + shrink)
            })
    }

    /// The fitted values at every knot (`count` of them) at `lambda`.
    pub(super) fn values(&self, lambda: f64, count: usize) -> Vec<f64> {
        let z = DVector::from_fn(self.coordinates.len(), |i, _| {
            self.coordinates[i] / (1.0 + lambda * self.eigenvalues[i])
        });
        let scaled = &self.basis * z;
        let data: DVector<f64> =
            DVector::from_fn(self.data_knots.len(), |i, _| scaled[i] / self.sqrt_w[i]);
        let free = &self.extension * &data;
        let mut g = vec![0.0; count];
        for (i, &knot) in self.data_knots.iter().enumerate() {
            g[knot] = data[i];
        }
        for (i, &knot) in self.free_knots.iter().enumerate() {
            g[knot] = free[i];
        }
        g
    }
}

#[cfg(test)]
mod tests {
    use super::super::Problem;
    use nalgebra::{DMatrix, DVector};

    /// The dense route: (W + lambda K) g = W y by Cholesky, tr H from the inverse.
    fn dense(problem: &Problem, y: &[f64], lambda: f64) -> (Vec<f64>, f64) {
        let n = problem.nodes.len();
        let mut m = &problem.k * lambda;
        for i in 0..n {
            m[(i, i)] += problem.w[i];
        }
        let chol = m.cholesky().unwrap();
        let g = chol.solve(&DVector::from_fn(n, |i, _| problem.w[i] * y[i]));
        let inverse: DMatrix<f64> = chol.inverse();
        let trace = (0..n).map(|i| inverse[(i, i)] * problem.w[i]).sum();
        (g.iter().copied().collect(), trace)
    }

    #[test]
    fn the_eigenbasis_gives_the_dense_systems_fit_and_trace_with_and_without_kinks() {
        let x: Vec<f64> = (0..31).map(|i| -1.5 + 0.1 * i as f64).collect();
        let y: Vec<f64> = x.iter().map(|&v| (2.0 * v).sin() + 0.3 * v.abs()).collect();
        let w: Vec<f64> = (0..x.len()).map(|i| 1.0 + (i % 4) as f64).collect();
        // kinks off the data (free knots) and on the data
        for kinks in [vec![], vec![-0.55, 0.55], vec![0.0]] {
            let problem = Problem::new(&x, &y, &w, &kinks, None);
            let knot_y: Vec<f64> = problem
                .nodes
                .iter()
                .map(|&v| {
                    x.iter()
                        .position(|&d| (d - v).abs() < 1e-12)
                        .map_or(0.0, |i| y[i])
                })
                .collect();
            for lambda in [1e-6, 1e-3, 1.0, 1e3] {
                let (g, rss, trace) = problem.solve(lambda).unwrap();
                let (g_dense, trace_dense) = dense(&problem, &knot_y, lambda);
                let rss_dense: f64 = (0..g.len())
                    .map(|i| problem.w[i] * (knot_y[i] - g_dense[i]).powi(2))
                    .sum();
                for (a, b) in g.iter().zip(&g_dense) {
                    assert!((a - b).abs() < 1e-9, "{kinks:?} {lambda}: {a} vs {b}");
                }
                assert!(
                    (trace - trace_dense).abs() < 1e-9,
                    "{trace} vs {trace_dense}"
                );
                assert!((rss - rss_dense).abs() < 1e-9 * (1.0 + rss_dense));
            }
        }
    }
}
