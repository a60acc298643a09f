//! The Routh-Hurwitz criterion: stability from the characteristic polynomial, without eigenvalues.
//!
//! The paper notes that linear stability "can be determined by the Hurwitz criterion without
//! actually solving the full eigenvalue problem". The characteristic polynomial
//! det(lambda I - G) = sum_k c_k lambda^k is built by the Faddeev-LeVerrier recursion
//! (M_1 = I, c_{n-k} = -tr(G M_k)/k, M_{k+1} = G M_k + c_{n-k} I), and the polynomial is Hurwitz
//! (all roots in the open left half plane) exactly when the first column of its Routh array has
//! no sign change and no zero. This is an independent check of the eigen-solver's verdict.

use nalgebra::{DMatrix, Matrix6};

/// Coefficients c_0 ... c_6 of det(lambda I - G), lowest power first (c_6 = 1).
pub fn characteristic_polynomial(g: &Matrix6<f64>) -> [f64; 7] {
    let n = 6;
    let mut c = [0.0; 7];
    c[n] = 1.0;
    let mut m = Matrix6::<f64>::identity();
    for k in 1..=n {
        let gm = g * m;
        c[n - k] = -gm.trace() / k as f64;
        m = gm + Matrix6::identity() * c[n - k];
    }
    c
}

/// The first column of the Routh array of the polynomial with coefficients `c` (lowest first).
pub fn routh_first_column(c: &[f64]) -> Vec<f64> {
    let degree = c.len() - 1;
    let width = degree / 2 + 1;
    let rows = degree + 1;
    let mut table = DMatrix::<f64>::zeros(rows, width);
    for j in 0..width {
        table[(0, j)] = c[degree - 2 * j];
        if degree > 2 * j {
            table[(1, j)] = c[degree - 2 * j - 1];
        }
    }
    for i in 2..rows {
        let pivot = table[(i - 1, 0)];
        for j in 0..width - 1 {
            table[(i, j)] =
                (pivot * table[(i - 2, j + 1)] - table[(i - 2, 0)] * table[(i - 1, j + 1)]) / pivot;
        }
    }
    (0..rows).map(|i| table[(i, 0)]).collect()
}

/// Whether G is Hurwitz (linearly stable) by the Routh criterion: a first column of one strict sign.
pub fn is_hurwitz(g: &Matrix6<f64>) -> bool {
    let column = routh_first_column(&characteristic_polynomial(g));
    column.iter().all(|&v| v > 0.0) || column.iter().all(|&v| v < 0.0)
}

/// The sign-only stability decision for the sweeps that need only the verdict: the same Routh
/// criterion on the characteristic polynomial of the 6x6 G, with fixed-size arrays and no
/// allocation. `true` exactly when every eigenvalue has a negative real part (Lambda < 0); a zero
/// in the Routh column (a root on the imaginary axis, Lambda = 0) counts as not stable.
pub fn is_stable_sign_only(g: &Matrix6<f64>) -> bool {
    let c = characteristic_polynomial(g);
    // Routh array of a degree-6 monic polynomial: rows of width 4
    let mut prev = [c[6], c[4], c[2], c[0]];
    let mut row = [c[5], c[3], c[1], 0.0];
    // NaN compares false, so a non-finite column is never stable
    let positive = |v: f64| v > 0.0;
    if !(positive(prev[0]) && positive(row[0])) {
        return false;
    }
    for _ in 2..7 {
        let pivot = row[0];
        let mut next = [0.0; 4];
        for j in 0..3 {
            next[j] = (pivot * prev[j + 1] - prev[0] * row[j + 1]) / pivot;
        }
        if !positive(next[0]) {
            return false;
        }
        prev = row;
        row = next;
    }
    true
}
