//! Eigen-analysis of the system matrix G: eigenvalues, eigenvectors, the torsional content
//! delta_j of each mode, the stability index Lambda and the mode character delta of eq. (40).
//!
//!   delta_j = (|psi_j3|^2 + |psi_j6|^2) / (psi_j^H psi_j),
//!
//! the share of the rivulet angle and its rate in eigenvector psi_j (1-based components 3 and 6).
//! Lambda = max_j Re(lambda_j) and delta = delta_m of the mode m attaining it. Eigenvalues are in
//! the paper's dimensionless time t = omega T: multiply by omega for 1/s.
//!
//! The eigen-solver is faer's general (non-symmetric) eigen-decomposition; nalgebra gives no
//! eigenvectors of non-symmetric matrices.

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
        let m = faer::Mat::<f64>::from_fn(6, 6, |i, j| g[(i, j)]);
        let evd = m.eigen().map_err(|_| LinearError::EigenNoConvergence)?;
        let s = evd.S().column_vector();
        let u = evd.U();
        let mut order: [usize; 6] = [0, 1, 2, 3, 4, 5];
        order.sort_by(|&a, &b| {
            let (la, lb) = (s[a], s[b]);
            lb.re.total_cmp(&la.re).then(lb.im.total_cmp(&la.im))
        });
        let mut eigenvalues = [Complex64::new(0.0, 0.0); 6];
        let mut eigenvectors = [[Complex64::new(0.0, 0.0); 6]; 6];
        let mut delta = [0.0; 6];
        for (slot, &j) in order.iter().enumerate() {
            eigenvalues[slot] = s[j];
            let norm_sq: f64 = (0..6).map(|k| u[(k, j)].norm_sqr()).sum();
            let scale = 1.0 / norm_sq.sqrt();
            for k in 0..6 {
                eigenvectors[slot][k] = u[(k, j)] * scale;
            }
            delta[slot] = (u[(2, j)].norm_sqr() + u[(5, j)].norm_sqr()) / norm_sq;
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
