//! Eigen-analysis of the system matrix G: eigenvalues, eigenvectors, the torsional content
//! delta_j of each mode, the stability index Lambda and the mode character delta of eq. (40).
//!
//!   delta_j = (|psi_j3|^2 + |psi_j6|^2) / (psi_j^H psi_j),
//!
//! the share of the rivulet angle and its rate in eigenvector psi_j (1-based components 3 and 6).
//! Lambda = max_j Re(lambda_j) and delta = delta_m of the mode m attaining it. Eigenvalues are in
//! the paper's dimensionless time t = omega T: multiply by omega for 1/s.
//!
//! The eigenvalues are those of nalgebra's real Schur decomposition (Francis double-shift QR,
//! complex pairs from its 2x2 blocks, so they come in exact conjugate pairs). nalgebra gives no
//! eigenvectors of a non-symmetric matrix, so each is found by inverse iteration, the method
//! LAPACK's `hsein` uses: three solves of (G - lambda_j I) x = b with the complex LU of the
//! shifted matrix, normalised each time, from a start vector with a component along every axis.
//! The computed lambda_j is within rounding of an eigenvalue, so one solve already amplifies the
//! eigenvector by 1/(distance to lambda_j) over every other direction; an exactly singular shift is
//! moved by 2^-40 |G|_F. The relative residual |G v - lambda v| / |G|_F of every mode is checked in
//! the tests (rounding level over random cases). A 6x6 problem needs no dense-LAPACK library: this
//! replaced faer, whose matrix-multiplication kernels were a quarter of the workspace's build.

use nalgebra::Matrix6;
use num_complex::Complex64;
use serde::{Deserialize, Serialize};

use crate::error::{LinearError, Result};

/// The eigen-decomposition of G with the quantities of eq. (40).
#[derive(Debug, Clone, PartialEq, Serialize, Deserialize)]
pub struct ModalAnalysis {
    /// Eigenvalues, sorted by decreasing real part (then decreasing imaginary part).
    pub eigenvalues: [Complex64; 6],
    /// Eigenvectors, `eigenvectors[j]` belonging to `eigenvalues[j]`, unit Euclidean norm.
    pub eigenvectors: [[Complex64; 6]; 6],
    /// Torsional content delta_j of each mode, same order.
    pub delta: [f64; 6],
}

/// The mode that leads after the leading one ([`ModalAnalysis::runner_up`]).
#[derive(Debug, Clone, Copy, PartialEq, Serialize, Deserialize)]
pub struct RunnerUp {
    /// Its real part, dimensionless time (at most Lambda).
    pub stability_index: f64,
    /// Its torsional content delta_j.
    pub mode_character: f64,
}

impl ModalAnalysis {
    /// Eigen-decompose `g`.
    ///
    /// # Errors
    /// [`LinearError::NonFiniteMatrix`] for non-finite entries, [`LinearError::EigenNoConvergence`]
    /// if the QR iteration fails.
    pub fn of(g: &Matrix6<f64>) -> Result<Self> {
        if let Some((index, value)) = g.iter().enumerate().find(|(_, v)| !v.is_finite()) {
            return Err(LinearError::NonFiniteMatrix {
                row: index % 6,
                col: index / 6,
                value: *value,
            });
        }
        let schur = nalgebra::linalg::Schur::try_new(*g, f64::EPSILON, SCHUR_MAX_ITERATIONS)
            .ok_or(LinearError::EigenNoConvergence)?;
        let values = schur.complex_eigenvalues();
        let mut order: [usize; 6] = [0, 1, 2, 3, 4, 5];
        order.sort_by(|&a, &b| {
            let (la, lb) = (values[a], values[b]);
            lb.re.total_cmp(&la.re).then(lb.im.total_cmp(&la.im))
        });
        let mut eigenvalues = [Complex64::new(0.0, 0.0); 6];
        let mut eigenvectors = [[Complex64::new(0.0, 0.0); 6]; 6];
        let mut delta = [0.0; 6];
        for (slot, &j) in order.iter().enumerate() {
            let lambda = values[j];
            let v = inverse_iteration(g, lambda).ok_or(LinearError::EigenNoConvergence)?;
            eigenvalues[slot] = lambda;
            delta[slot] = v[2].norm_sqr() + v[5].norm_sqr();
            eigenvectors[slot] = v;
        }
        Ok(Self {
            eigenvalues,
            eigenvectors,
            delta,
        })
    }

    /// The stability index Lambda = max Re(lambda), dimensionless time.
    pub fn stability_index(&self) -> f64 {
        self.eigenvalues[0].re
    }

    /// The mode character delta of the mode attaining Lambda.
    pub fn mode_character(&self) -> f64 {
        self.delta[0]
    }

    /// The runner-up: the leading mode once the leading one (and its complex conjugate, the same
    /// mode) is set aside. A small gap between its real part and Lambda means two modes nearly
    /// tie, and a jump of delta over a parameter grid is then a change of which mode leads.
    pub fn runner_up(&self) -> RunnerUp {
        let leading = self.eigenvalues[0];
        let j = if leading.im != 0.0 && self.eigenvalues[1] == leading.conj() {
            2
        } else {
            1
        };
        RunnerUp {
            stability_index: self.eigenvalues[j].re,
            mode_character: self.delta[j],
        }
    }

    /// Linearly stable: every eigenvalue has a negative real part.
    pub fn is_stable(&self) -> bool {
        self.stability_index() < 0.0
    }

    /// max_j |G v_j - lambda_j v_j| / |G|_F: the relative eigen residual.
    pub fn relative_residual(&self, g: &Matrix6<f64>) -> f64 {
        let g_norm = g.norm();
        (0..6)
            .map(|j| {
                let v = &self.eigenvectors[j];
                (0..6)
                    .map(|i| {
                        let gv: Complex64 = (0..6).map(|k| v[k] * g[(i, k)]).sum();
                        (gv - self.eigenvalues[j] * v[i]).norm_sqr()
                    })
                    .sum::<f64>()
                    .sqrt()
            })
            .fold(0.0, f64::max)
            / g_norm
    }
}

/// QR sweeps allowed to the Schur decomposition of a 6x6 matrix (it needs a few per eigenvalue).
const SCHUR_MAX_ITERATIONS: usize = 600;

/// Inverse-iteration solves per eigenvector.
const INVERSE_ITERATIONS: usize = 3;

/// The unit eigenvector of `g` for its eigenvalue `lambda` by inverse iteration; `None` when the
/// shifted matrix stays singular after the shift is moved or the iterate is not finite.
fn inverse_iteration(g: &Matrix6<f64>, lambda: Complex64) -> Option<[Complex64; 6]> {
    let g_complex: Matrix6<Complex64> = g.map(|x| Complex64::new(x, 0.0));
    let identity = Matrix6::<Complex64>::identity();
    let nudge = g.norm().max(f64::MIN_POSITIVE) * 2f64.powi(-40);
    let lu = (g_complex - identity * lambda).lu();
    let lu = if lu.is_invertible() {
        lu
    } else {
        (g_complex - identity * (lambda + Complex64::new(nudge, nudge))).lu()
    };
    let x = normalised_inverse_iterates(&lu, nalgebra::Const::<6>)?;
    Some([x[0], x[1], x[2], x[3], x[4], x[5]])
}

/// [`INVERSE_ITERATIONS`] solves with the LU of a shifted matrix of dimension `dim`, normalised
/// each time, from a start vector with a component along every axis and no symmetry; `None` if an
/// iterate is not finite. The 6x6 section and the strip model (`crate::strip`) share it.
pub(crate) fn normalised_inverse_iterates<D>(
    lu: &nalgebra::linalg::LU<Complex64, D, D>,
    dim: D,
) -> Option<nalgebra::OVector<Complex64, D>>
where
    D: nalgebra::DimMin<D, Output = D>,
    nalgebra::DefaultAllocator:
        nalgebra::allocator::Allocator<D, D> + nalgebra::allocator::Allocator<D>,
{
    let mut x =
        nalgebra::OVector::<Complex64, D>::from_fn_generic(dim, nalgebra::Const::<1>, |i, _| {
            let k = i as f64;
            Complex64::new(1.0 + 0.1 * k, 0.3 - 0.05 * (k % 7.0) * k)
        });
    for _ in 0..INVERSE_ITERATIONS {
        let y = lu.solve(&x)?;
        let norm = y.norm();
        if !(norm.is_finite() && norm > 0.0) {
            return None;
        }
        x = y.unscale(norm);
    }
    Some(x)
}
