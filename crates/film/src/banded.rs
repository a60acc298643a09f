//! Linear systems A x = b with a periodic (cyclic) pentadiagonal matrix: the Jacobian of the
//! discretised film equation, whose fourth-order surface-tension term couples every cell to its
//! two neighbours on each side, round the circle.
//!
//! A = B + E, where B is the banded part (half bandwidth 2, no wrap) and E holds the four wrapped
//! corner entries of rows 0, 1, N-2 and N-1. B is factorised by Gaussian elimination with partial
//! pivoting in band storage (LAPACK's `gbtrf` layout: the fill of the pivoting widens the upper
//! band to 4), O(N); the corners enter by the Sherman-Morrison-Woodbury formula,
//!
//!   x = y - Z (I + C^T Z)^-1 C^T y,   B y = b,   B Z = U,   E = U C^T,
//!
//! with U the four unit columns of the corner rows: four extra solves and a 4x4 system. If B or
//! the capacitance matrix is singular to working precision, the system is solved by a dense LU
//! instead (O(N^3), a fallback that is never needed on the film's Jacobians in the tests).

use nalgebra::{DMatrix, DVector, Matrix4, Vector4};

/// Half bandwidth of the film's Jacobian.
pub(crate) const HALF_BAND: usize = 2;

/// A cyclic pentadiagonal matrix: `rows[i][k]` is A(i, (i + k - 2) mod N), k = 0..5.
#[derive(Debug, Clone)]
pub(crate) struct CyclicPentadiagonal {
    pub(crate) rows: Vec<[f64; 5]>,
}

impl CyclicPentadiagonal {
    /// The zero matrix of order `n` (n >= 5, so that no two band entries of a row wrap onto the
    /// same column).
    pub(crate) fn zeros(n: usize) -> Self {
        Self {
            rows: vec![[0.0; 5]; n],
        }
    }

    /// The order N.
    pub(crate) fn order(&self) -> usize {
        self.rows.len()
    }

    /// Add `value` to A(i, (i + offset) mod N), offset in -2..=2.
    pub(crate) fn add(&mut self, i: usize, offset: isize, value: f64) {
        let k = (offset + HALF_BAND as isize) as usize;
        self.rows[i][k] += value;
    }

    /// The column of band slot `k` of row `i`.
    fn column(&self, i: usize, k: usize) -> usize {
        let n = self.order() as isize;
        (i as isize + k as isize - HALF_BAND as isize).rem_euclid(n) as usize
    }

    /// A times `x` (the tests' residuals).
    #[cfg(test)]
    pub(crate) fn mul(&self, x: &[f64]) -> Vec<f64> {
        (0..self.order())
            .map(|i| (0..5).map(|k| self.rows[i][k] * x[self.column(i, k)]).sum())
            .collect()
    }

    /// The dense matrix (the fallback and the tests' oracle).
    pub(crate) fn to_dense(&self) -> DMatrix<f64> {
        let n = self.order();
        let mut a = DMatrix::zeros(n, n);
        for i in 0..n {
            for k in 0..5 {
                a[(i, self.column(i, k))] += self.rows[i][k];
            }
        }
        a
    }

    /// Solve A x = b; `None` when A is singular to working precision.
    pub(crate) fn solve(&self, b: &[f64]) -> Option<Vec<f64>> {
        let n = self.order();
        if n < 5 || b.len() != n {
            return None;
        }
        self.solve_woodbury(b).or_else(|| {
            let x = self.to_dense().lu().solve(&DVector::from_column_slice(b))?;
            x.iter()
                .all(|v| v.is_finite())
                .then(|| x.as_slice().to_vec())
        })
    }

    fn solve_woodbury(&self, b: &[f64]) -> Option<Vec<f64>> {
        let n = self.order();
        // the banded part B and the corner rows
        let mut band = BandLu::zeros(n);
        for i in 0..n {
            for k in 0..5 {
                let j = i as isize + k as isize - HALF_BAND as isize;
                if (0..n as isize).contains(&j) {
                    band.set(i, j as usize, self.rows[i][k]);
                }
            }
        }
        let corner_rows = [0, 1, n - 2, n - 1];
        // C^T: row m holds the wrapped entries of corner row corner_rows[m]
        let mut c_t = [[0.0; 4]; 4]; // against the corner columns, which are the same indices
        for (m, &i) in corner_rows.iter().enumerate() {
            for k in 0..5 {
                let j = i as isize + k as isize - HALF_BAND as isize;
                if !(0..n as isize).contains(&j) {
                    let col = self.column(i, k);
                    let slot = corner_rows.iter().position(|&c| c == col)?;
                    c_t[m][slot] += self.rows[i][k];
                }
            }
        }
        band.factorise()?;
        // b and the four corner columns of U, solved in one sweep
        let mut columns = vec![[0.0; 5]; n];
        for (i, row) in columns.iter_mut().enumerate() {
            row[0] = b[i];
        }
        for (m, &i) in corner_rows.iter().enumerate() {
            columns[i][m + 1] = 1.0;
        }
        band.solve_in_place(&mut columns);
        let y: Vec<f64> = columns.iter().map(|c| c[0]).collect();
        let z: Vec<Vec<f64>> = (1..5)
            .map(|m| columns.iter().map(|c| c[m]).collect())
            .collect();
        // capacitance I + C^T Z (C^T acts on the corner components only)
        let restrict =
            |v: &[f64], m: usize| -> f64 { (0..4).map(|s| c_t[m][s] * v[corner_rows[s]]).sum() };
        let mut cap = Matrix4::<f64>::identity();
        let mut rhs = Vector4::zeros();
        for m in 0..4 {
            for (col, zc) in z.iter().enumerate() {
                cap[(m, col)] += restrict(zc, m);
            }
            rhs[m] = restrict(&y, m);
        }
        let w = cap.lu().solve(&rhs)?;
        let x: Vec<f64> = (0..n)
            .map(|i| y[i] - (0..4).map(|col| z[col][i] * w[col]).sum::<f64>())
            .collect();
        x.iter().all(|v| v.is_finite()).then_some(x)
    }
}

/// A banded matrix with lower and upper half bandwidth 2, factorised in place with partial
/// pivoting. Position i stores the columns i-2 ..= i+4 (the upper band widened by the fill).
#[derive(Debug, Clone)]
struct BandLu {
    /// `a[i][j + 2 - i]` is entry (i, j) of the (permuted, eliminated) matrix.
    a: Vec<[f64; 7]>,
    /// `pivot[i]`: the row swapped with row i at step i.
    pivot: Vec<usize>,
}

const LOWER: usize = HALF_BAND;
const WIDTH: usize = 2 * HALF_BAND + HALF_BAND + 1;

impl BandLu {
    fn zeros(n: usize) -> Self {
        Self {
            a: vec![[0.0; WIDTH]; n],
            pivot: (0..n).collect(),
        }
    }

    fn slot(i: usize, j: usize) -> usize {
        j + LOWER - i
    }

    fn set(&mut self, i: usize, j: usize, value: f64) {
        self.a[i][Self::slot(i, j)] = value;
    }

    /// LU with partial pivoting; `None` on an exactly zero pivot column.
    fn factorise(&mut self) -> Option<()> {
        let n = self.a.len();
        let scale = self
            .a
            .iter()
            .flat_map(|r| r.iter())
            .fold(0.0_f64, |m, v| m.max(v.abs()));
        if !(scale.is_finite() && scale > 0.0) {
            return None;
        }
        for i in 0..n {
            let last_row = (i + LOWER).min(n - 1);
            // every (row, column) below lies inside the band's storage: rows i..=i+2 and
            // columns i..=i+4, so the slots are indexed directly
            let (p, big) = (i..=last_row)
                .map(|r| (r, self.a[r][Self::slot(r, i)].abs()))
                .fold((i, -1.0), |best, c| if c.1 > best.1 { c } else { best });
            if big <= scale * f64::EPSILON * 1e-3 {
                return None;
            }
            self.pivot[i] = p;
            let last_col = (i + WIDTH - 1 - LOWER).min(n - 1);
            if p != i {
                for j in i..=last_col {
                    let (si, sp) = (Self::slot(i, j), Self::slot(p, j));
                    let (vi, vp) = (self.a[i][si], self.a[p][sp]);
                    self.a[i][si] = vp;
                    self.a[p][sp] = vi;
                }
            }
            let pivot_row = self.a[i];
            let d = pivot_row[Self::slot(i, i)];
            for r in i + 1..=last_row {
                let row = &mut self.a[r];
                let factor = row[Self::slot(r, i)] / d;
                row[Self::slot(r, i)] = factor; // the multiplier, stored where the zero would be
                if factor != 0.0 {
                    for j in i + 1..=last_col {
                        row[Self::slot(r, j)] -= factor * pivot_row[Self::slot(i, j)];
                    }
                }
            }
        }
        Some(())
    }

    /// Solve with the factorisation for K right-hand sides at once, stored row by row in `x`
    /// (forward with the row swaps, then back); the solutions replace them.
    fn solve_in_place<const K: usize>(&self, x: &mut [[f64; K]]) {
        let n = self.a.len();
        for i in 0..n {
            x.swap(i, self.pivot[i]);
            let xi = x[i];
            let last_row = (i + LOWER).min(n - 1);
            for (r, row) in (i + 1..).zip(&mut x[i + 1..=last_row]) {
                let factor = self.a[r][Self::slot(r, i)];
                if factor != 0.0 {
                    for (v, w) in row.iter_mut().zip(&xi) {
                        *v -= factor * w;
                    }
                }
            }
        }
        for i in (0..n).rev() {
            let last_col = (i + WIDTH - 1 - LOWER).min(n - 1);
            let mut sum = [0.0; K];
            for (j, xj) in (i + 1..).zip(&x[i + 1..=last_col]) {
                let entry = self.a[i][Self::slot(i, j)];
                for (s, w) in sum.iter_mut().zip(xj) {
                    *s += entry * w;
                }
            }
            let diagonal = self.a[i][Self::slot(i, i)];
            for (v, s) in x[i].iter_mut().zip(&sum) {
                *v = (*v - s) / diagonal;
            }
        }
    }
}

#[cfg(test)]
mod tests {
    use super::*;
    use proptest::prelude::*;

    fn residual(a: &CyclicPentadiagonal, x: &[f64], b: &[f64]) -> f64 {
        let ax = a.mul(x);
        let scale = b.iter().fold(0.0_f64, |m, v| m.max(v.abs()));
        ax.iter()
            .zip(b)
            .fold(0.0_f64, |m, (p, q)| m.max((p - q).abs()))
            / scale
    }

    proptest! {
        #![proptest_config(ProptestConfig::with_cases(64))]

        /// Random cyclic pentadiagonal systems, from diagonally dominant to indefinite (pivoting
        /// needed): the solution satisfies the system and equals the dense LU's.
        #[test]
        fn solves_like_a_dense_lu(
            n in 5usize..40,
            entries in proptest::collection::vec(-1.0f64..1.0, 200),
            diagonal in -3.0f64..3.0,
        ) {
            let mut a = CyclicPentadiagonal::zeros(n);
            for i in 0..n {
                for k in 0..5 {
                    a.rows[i][k] = entries[(5 * i + k) % entries.len()];
                }
                a.rows[i][2] += diagonal;
            }
            let b: Vec<f64> = (0..n).map(|i| (i as f64 * 0.7).sin() + 0.1).collect();
            let dense = a.to_dense();
            let reference = dense.clone().lu().solve(&DVector::from_column_slice(&b));
            // only well-conditioned draws say something about the solver
            let condition = {
                let s = dense.singular_values();
                s.max() / s.min()
            };
            prop_assume!(reference.is_some() && condition < 1e8);
            let x = a.solve(&b).unwrap();
            prop_assert!(residual(&a, &x, &b) < 1e-9 * condition.max(1.0), "residual");
            let reference = reference.unwrap();
            let diff = x.iter().zip(reference.iter()).fold(0.0_f64, |m, (p, q)| m.max((p - q).abs()));
            let size = reference.iter().fold(0.0_f64, |m, v| m.max(v.abs()));
            prop_assert!(diff <= 1e-12 * condition * size, "{diff} against {size}");
        }
    }

    #[test]
    fn the_banded_part_alone_is_solved_without_the_fallback() {
        let n = 12;
        let mut a = CyclicPentadiagonal::zeros(n);
        for i in 0..n {
            a.rows[i] = [0.1, -1.0, 4.0, -1.0, 0.2];
        }
        let b: Vec<f64> = (0..n).map(|i| i as f64).collect();
        let x = a.solve_woodbury(&b).unwrap();
        assert!(residual(&a, &x, &b) < 1e-14);
    }
}
