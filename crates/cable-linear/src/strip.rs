//! A whole cable from strips: the section model of [`crate::per_length`] at N stations along the
//! span, projected on the cable's modes (the strip model).
//!
//! The cable's out-of-plane and in-plane displacements are expanded on M structural modes each,
//! X(s, T) = sum_n psi^x_n(s) a_n(T), Y(s, T) = sum_n psi^y_n(s) b_n(T), and the rivulet angle of
//! every strip j that carries one is its own coordinate phi_j(T). Strip j (length w_j, at station
//! s_j) maps the coordinates g = (a, b, phi) to its section's q_j = (X, Y, phi) = Phi_j g, and the
//! Galerkin projection of the strips' equations gives
//!
//! ```text
//! (sum_j w_j Phi_j^T M_j Phi_j + 0) g_TT + (sum_j w_j Phi_j^T C_j Phi_j + C_s) g_T
//!     + (sum_j w_j Phi_j^T K_j Phi_j + K_s) g = 0,
//! ```
//!
//! with M_j, C_j, K_j the strip's loads per unit length (inertia, air, the rivulet's weight and
//! friction; [`crate::per_length::PerLengthMatrices::loads`]) and the modes' own stiffness and
//! damping on the diagonal,
//!
//! ```text
//! K_s = diag(omega_n^2 m_n),   C_s = diag(2 zeta_n omega_n m_n),   m_n = sum_j w_j (m + m_r)_j psi_n(s_j)^2,
//! ```
//!
//! per mode and plane: the section model's convention (a mode's frequency is that of the cable
//! with its rivulet, k_x = (m + m_r) omega_x^2). Coupling between modes comes through the strips
//! (a wind or rivulet that is not uniform along the span) and through the rivulets.
//!
//! **Reduction to the section model.** With one mode, uniform strips and shapes whose samples are
//! orthogonal, the subspace phi_j = psi(s_j) phi_q is invariant and on it the equations are the
//! section's times sum_j w_j psi_j^2: the section's six eigenvalues are eigenvalues of the strip
//! model, and the others are the rivulet's on a cable held still (tests/strip.rs checks both to
//! rounding).
//!
//! The eigenvalues come from the real Schur form of the first-order system (as in
//! [`crate::modal`]), in physical time (1/s). Eigenvectors, found by inverse iteration on
//! Q(lambda) = lambda^2 M + lambda C + K, are computed for the leading pairs only
//! ([`StripModel::analyse`]).

use nalgebra::{DMatrix, DVector};
use num_complex::Complex64;
use serde::{Deserialize, Serialize};

use crate::error::{LinearError, Result};
use crate::per_length::SectionMatrices;

/// One strip of the cable.
#[derive(Debug, Clone, PartialEq, Serialize, Deserialize)]
pub struct Strip {
    /// The length of cable it stands for (its quadrature weight), m.
    pub length: f64,
    /// Its diameter D, m (the shares of [`ModeContent`] are in X / D, Y / D).
    pub diameter: f64,
    /// Its loads per unit length without springs ([`crate::per_length::PerLengthMatrices::loads`]
    /// or [`SectionMatrices::dry`]).
    pub loads: SectionMatrices,
    /// Whether it carries a rivulet, whose angle is then a coordinate of the model.
    pub has_rivulet: bool,
    /// Each mode's out-of-plane shape psi^x_n at the strip, in the order of the modes.
    pub out_of_plane_shape: Vec<f64>,
    /// Each mode's in-plane shape psi^y_n at the strip.
    pub in_plane_shape: Vec<f64>,
}

/// A structural mode's frequency and damping in one plane.
#[derive(Debug, Clone, Copy, PartialEq, Serialize, Deserialize)]
pub struct ModalPlane {
    /// Circular frequency omega_n, rad/s.
    pub circular_frequency: f64,
    /// Damping ratio zeta_n (fraction of critical).
    pub damping_ratio: f64,
}

/// One structural mode of the cable in its two planes.
#[derive(Debug, Clone, Copy, PartialEq, Serialize, Deserialize)]
pub struct StructuralMode {
    /// The mode number n (a label for the results).
    pub number: u32,
    /// Out of plane (the section's x).
    pub out_of_plane: ModalPlane,
    /// In plane (the section's y).
    pub in_plane: ModalPlane,
}

/// The strips and modes of a cable, checked.
#[derive(Debug, Clone, PartialEq, Serialize, Deserialize)]
pub struct StripModel {
    strips: Vec<Strip>,
    modes: Vec<StructuralMode>,
}

/// What an eigenvector holds, as shares of integral (|X/D|^2 + |Y/D|^2 + |phi|^2) ds.
#[derive(Debug, Clone, PartialEq, Serialize, Deserialize)]
pub struct ModeContent {
    /// The eigenvalue, 1/s.
    pub eigenvalue: Complex64,
    /// The rivulets' share delta (the section model's delta of eq. 40 when the cable is uniform).
    pub rivulet_share: f64,
    /// Each structural mode's share of the cable's motion (out of plane, in plane), in the order
    /// of the modes, summing to 1 over modes and planes.
    pub mode_shares: Vec<[f64; 2]>,
    /// |phi_j| along the span, largest 1 (0 on a strip without a rivulet).
    pub rivulet_amplitude: Vec<f64>,
    /// |Q(lambda) v| / (|lambda|^2 |M| + |lambda| |C| + |K|) for the unit eigenvector v
    /// (Frobenius norms): rounding level for an accurate pair.
    pub relative_residual: f64,
}

impl ModeContent {
    /// The index (in the order of the modes) of the structural mode that leads this pair, `None`
    /// for the rivulet on a cable held still ([`STILL_CABLE_RIVULET_SHARE`]).
    pub fn structural_mode(&self) -> Option<usize> {
        (self.rivulet_share <= STILL_CABLE_RIVULET_SHARE).then(|| self.dominant_mode().0)
    }

    /// The index (in the order of the modes) and plane (0 out of plane, 1 in plane) of the
    /// structural mode with the largest share.
    pub fn dominant_mode(&self) -> (usize, usize) {
        let mut best = (0, 0, f64::NEG_INFINITY);
        for (index, shares) in self.mode_shares.iter().enumerate() {
            for (plane, &share) in shares.iter().enumerate() {
                if share > best.2 {
                    best = (index, plane, share);
                }
            }
        }
        (best.0, best.1)
    }
}

/// The eigen-analysis of a strip model.
#[derive(Debug, Clone, PartialEq, Serialize, Deserialize)]
pub struct StripAnalysis {
    /// Every eigenvalue, 1/s, by decreasing real part (then decreasing imaginary part).
    pub eigenvalues: Vec<Complex64>,
    /// The content of the leading pairs (one per complex pair, the one with Im >= 0), in the
    /// order of their eigenvalues, the first the leading mode: at least a few, and as many as it
    /// takes for every structural mode to lead one.
    pub leading: Vec<ModeContent>,
}

impl StripAnalysis {
    /// max Re(lambda), 1/s.
    pub fn growth_rate(&self) -> f64 {
        self.eigenvalues.first().map_or(f64::NAN, |l| l.re)
    }

    /// For each structural mode (in order), the pair with the largest real part that it leads
    /// (`None` if it leads none: only when the model has fewer pairs than modes).
    pub fn mode_leaders(&self, mode_count: usize) -> Vec<Option<&ModeContent>> {
        let mut leaders = vec![None; mode_count];
        for content in &self.leading {
            if let Some(index) = content.structural_mode()
                && let Some(slot @ None) = leaders.get_mut(index)
            {
                *slot = Some(content);
            }
        }
        leaders
    }
}

/// How many pairs at least get their eigenvector.
const EXTRA_PAIRS: usize = 4;

/// Above this rivulet share an eigenvector is the rivulet on a cable held still: its structural
/// part is rounding, and no mode leads it.
pub const STILL_CABLE_RIVULET_SHARE: f64 = 1.0 - 1e-9;

/// QR sweeps allowed per eigenvalue in the Schur decomposition.
const SCHUR_SWEEPS_PER_EIGENVALUE: usize = 30;

/// The deflation tolerances tried in turn. nalgebra's Francis iteration can stall at machine
/// precision on a cable whose strips are identical (the still-cable rivulet's eigenvalue is then
/// repeated once per strip: a uniform cable of four strips with an overdamped rivulet does not
/// converge at f64::EPSILON but does at 1e-13); a looser deflation moves an eigenvalue by about
/// the tolerance times the matrix's norm, far below what the results use, and every returned
/// eigenvector's residual is reported ([`ModeContent::relative_residual`]).
const SCHUR_TOLERANCES: [f64; 4] = [f64::EPSILON, 1e-14, 1e-13, 1e-12];

impl StripModel {
    /// The model of `strips` and `modes`.
    ///
    /// # Errors
    /// [`LinearError::InvalidParameter`] for no strips or modes, a strip length or diameter that
    /// is not finite and positive, shape lists of the wrong length, a non-finite shape, matrix
    /// entry, frequency or damping ratio.
    pub fn new(strips: Vec<Strip>, modes: Vec<StructuralMode>) -> Result<Self> {
        let bad = |name: &'static str, value: f64, requirement: &'static str| {
            Err(LinearError::InvalidParameter {
                name,
                value,
                requirement,
            })
        };
        if strips.is_empty() {
            return bad("strips", 0.0, "at least one strip");
        }
        if modes.is_empty() {
            return bad("modes", 0.0, "at least one mode");
        }
        for strip in &strips {
            for (name, value) in [
                ("strip length", strip.length),
                ("strip diameter", strip.diameter),
            ] {
                if !(value.is_finite() && value > 0.0) {
                    return bad(name, value, "finite and > 0");
                }
            }
            for shape in [&strip.out_of_plane_shape, &strip.in_plane_shape] {
                if shape.len() != modes.len() {
                    return bad("strip shape values", shape.len() as f64, "one per mode");
                }
                if let Some(&v) = shape.iter().find(|v| !v.is_finite()) {
                    return bad("mode shape value", v, "finite");
                }
            }
            let entries = strip.loads.mass.iter().chain(strip.loads.damping.iter());
            if let Some(&v) = entries
                .chain(strip.loads.stiffness.iter())
                .find(|v| !v.is_finite())
            {
                return bad("strip matrix entry", v, "finite");
            }
        }
        for mode in &modes {
            for plane in [mode.out_of_plane, mode.in_plane] {
                if !(plane.circular_frequency.is_finite() && plane.circular_frequency > 0.0) {
                    return bad(
                        "mode circular frequency (rad/s)",
                        plane.circular_frequency,
                        "finite and > 0",
                    );
                }
                if !(plane.damping_ratio.is_finite() && plane.damping_ratio >= 0.0) {
                    return bad("mode damping ratio", plane.damping_ratio, "finite and >= 0");
                }
            }
        }
        Ok(Self { strips, modes })
    }

    /// The strips.
    pub fn strips(&self) -> &[Strip] {
        &self.strips
    }

    /// The modes.
    pub fn modes(&self) -> &[StructuralMode] {
        &self.modes
    }

    /// The number of coordinates: 2 M structural ones, then one per strip with a rivulet.
    pub fn coordinate_count(&self) -> usize {
        2 * self.modes.len() + self.strips.iter().filter(|s| s.has_rivulet).count()
    }

    /// Each strip's rivulet coordinate (`None` for a dry strip).
    fn rivulet_columns(&self) -> Vec<Option<usize>> {
        let mut next = 2 * self.modes.len();
        self.strips
            .iter()
            .map(|s| {
                s.has_rivulet.then(|| {
                    next += 1;
                    next - 1
                })
            })
            .collect()
    }

    /// The assembled (M, C, K) of the module's equation, in the coordinates
    /// (a_1..a_M, b_1..b_M, phi of each strip with a rivulet).
    pub fn matrices(&self) -> [DMatrix<f64>; 3] {
        let n = self.coordinate_count();
        let m = self.modes.len();
        let mut assembled = [
            DMatrix::zeros(n, n),
            DMatrix::zeros(n, n),
            DMatrix::zeros(n, n),
        ];
        let mut modal_mass = vec![[0.0; 2]; m];
        for (strip, column) in self.strips.iter().zip(self.rivulet_columns()) {
            // Phi_j as a list of (row of q_j, coordinate, value)
            let mut map: Vec<(usize, usize, f64)> = Vec::with_capacity(2 * m + 1);
            let shapes = strip.out_of_plane_shape.iter().zip(&strip.in_plane_shape);
            for (k, (modal, (&x, &y))) in modal_mass.iter_mut().zip(shapes).enumerate() {
                map.push((0, k, x));
                map.push((1, m + k, y));
                modal[0] += strip.length * strip.loads.mass[(0, 0)] * x * x;
                modal[1] += strip.length * strip.loads.mass[(1, 1)] * y * y;
            }
            if let Some(c) = column {
                map.push((2, c, 1.0));
            }
            let blocks = [
                &strip.loads.mass,
                &strip.loads.damping,
                &strip.loads.stiffness,
            ];
            for (target, block) in assembled.iter_mut().zip(blocks) {
                for &(r, i, vi) in &map {
                    for &(c, k, vk) in &map {
                        target[(i, k)] += strip.length * vi * block[(r, c)] * vk;
                    }
                }
            }
        }
        for (k, mode) in self.modes.iter().enumerate() {
            for (plane, (index, modal)) in [mode.out_of_plane, mode.in_plane]
                .into_iter()
                .zip([(k, modal_mass[k][0]), (m + k, modal_mass[k][1])])
            {
                let omega = plane.circular_frequency;
                assembled[1][(index, index)] += 2.0 * plane.damping_ratio * omega * modal;
                assembled[2][(index, index)] += omega * omega * modal;
            }
        }
        assembled
    }

    /// Eigenvalues (1/s) of the strip model, and the content of its leading pairs: as many as
    /// there are structural coordinates, and a few more.
    ///
    /// # Errors
    /// [`LinearError::NonFiniteMatrix`] if the mass matrix is singular (a strip without mass),
    /// [`LinearError::EigenNoConvergence`] if the QR iteration or an inverse iteration fails.
    pub fn analyse(&self) -> Result<StripAnalysis> {
        let [mass, damping, stiffness] = self.matrices();
        let n = mass.nrows();
        // M is singular only when a strip has no mass: then no first-order system exists
        let singular = || LinearError::NonFiniteMatrix {
            row: 0,
            col: 0,
            value: f64::NAN,
        };
        let lu = mass.clone().lu();
        let inv_k = lu.solve(&stiffness).ok_or_else(singular)?;
        let inv_c = lu.solve(&damping).ok_or_else(singular)?;
        let mut system = DMatrix::zeros(2 * n, 2 * n);
        system.view_mut((0, n), (n, n)).fill_with_identity();
        system.view_mut((n, 0), (n, n)).copy_from(&(-inv_k));
        system.view_mut((n, n), (n, n)).copy_from(&(-inv_c));
        if let Some((index, value)) = system.iter().enumerate().find(|(_, v)| !v.is_finite()) {
            return Err(LinearError::NonFiniteMatrix {
                row: index % (2 * n),
                col: index / (2 * n),
                value: *value,
            });
        }
        let schur = SCHUR_TOLERANCES
            .iter()
            .find_map(|&tolerance| {
                nalgebra::linalg::Schur::try_new(
                    system.clone(),
                    tolerance,
                    SCHUR_SWEEPS_PER_EIGENVALUE * 2 * n,
                )
            })
            .ok_or(LinearError::EigenNoConvergence)?;
        let mut eigenvalues: Vec<Complex64> = schur.complex_eigenvalues().iter().copied().collect();
        eigenvalues.sort_by(|a, b| b.re.total_cmp(&a.re).then(b.im.total_cmp(&a.im)));
        // eigenvectors pair by pair, from the largest real part, until every mode leads one
        let mut leading = Vec::new();
        let mut led = vec![false; self.modes.len()];
        for &lambda in eigenvalues.iter().filter(|l| l.im >= 0.0) {
            if leading.len() > EXTRA_PAIRS && led.iter().all(|&l| l) {
                break;
            }
            let vector = null_vector(&mass, &damping, &stiffness, lambda)
                .ok_or(LinearError::EigenNoConvergence)?;
            let content = ModeContent {
                relative_residual: quadratic_residual(&mass, &damping, &stiffness, lambda, &vector),
                ..self.content(lambda, &vector)
            };
            if let Some(index) = content.structural_mode() {
                led[index] = true;
            }
            leading.push(content);
        }
        Ok(StripAnalysis {
            eigenvalues,
            leading,
        })
    }

    /// The shares of an eigenvector.
    fn content(&self, eigenvalue: Complex64, vector: &DVector<Complex64>) -> ModeContent {
        let m = self.modes.len();
        let mut mode_shares = vec![[0.0; 2]; m];
        let mut rivulet = 0.0;
        let mut amplitude = Vec::with_capacity(self.strips.len());
        for (strip, column) in self.strips.iter().zip(self.rivulet_columns()) {
            let scale = strip.length / (strip.diameter * strip.diameter);
            for k in 0..m {
                mode_shares[k][0] +=
                    scale * (strip.out_of_plane_shape[k] * vector[k].norm()).powi(2);
                mode_shares[k][1] +=
                    scale * (strip.in_plane_shape[k] * vector[m + k].norm()).powi(2);
            }
            let phi = column.map_or(0.0, |c| vector[c].norm());
            rivulet += strip.length * phi * phi;
            amplitude.push(phi);
        }
        let structural: f64 = mode_shares.iter().map(|s| s[0] + s[1]).sum();
        // the motion's norm: the modes' parts (cross terms of non-orthogonal shapes left out)
        let total = structural + rivulet;
        for shares in &mut mode_shares {
            for share in shares.iter_mut() {
                *share = if structural > 0.0 {
                    *share / structural
                } else {
                    0.0
                };
            }
        }
        let largest = amplitude.iter().copied().fold(0.0, f64::max);
        if largest > 0.0 {
            amplitude.iter_mut().for_each(|a| *a /= largest);
        }
        ModeContent {
            eigenvalue,
            rivulet_share: if total > 0.0 { rivulet / total } else { 0.0 },
            mode_shares,
            rivulet_amplitude: amplitude,
            relative_residual: f64::NAN,
        }
    }
}

/// Q(lambda) = lambda^2 M + lambda C + K.
fn quadratic(
    mass: &DMatrix<f64>,
    damping: &DMatrix<f64>,
    stiffness: &DMatrix<f64>,
    lambda: Complex64,
) -> DMatrix<Complex64> {
    DMatrix::from_fn(mass.nrows(), mass.ncols(), |i, k| {
        lambda * lambda * mass[(i, k)] + lambda * damping[(i, k)] + stiffness[(i, k)]
    })
}

/// |Q(lambda) v| / (|lambda|^2 |M| + |lambda| |C| + |K|).
fn quadratic_residual(
    mass: &DMatrix<f64>,
    damping: &DMatrix<f64>,
    stiffness: &DMatrix<f64>,
    lambda: Complex64,
    vector: &DVector<Complex64>,
) -> f64 {
    let scale = lambda.norm_sqr() * mass.norm() + lambda.norm() * damping.norm() + stiffness.norm();
    (quadratic(mass, damping, stiffness, lambda) * vector).norm() / scale
}

/// A unit null vector of Q(lambda) = lambda^2 M + lambda C + K by inverse iteration (the
/// section's, [`crate::modal`]); `None` if an iterate is not finite.
fn null_vector(
    mass: &DMatrix<f64>,
    damping: &DMatrix<f64>,
    stiffness: &DMatrix<f64>,
    lambda: Complex64,
) -> Option<DVector<Complex64>> {
    let n = mass.nrows();
    let q = quadratic(mass, damping, stiffness, lambda);
    let scale = q.norm().max(f64::MIN_POSITIVE);
    let mut lu = q.clone().lu();
    if !lu.is_invertible() {
        let nudge = Complex64::new(scale * 2f64.powi(-40), 0.0);
        lu = (q + DMatrix::identity(n, n) * nudge).lu();
    }
    crate::modal::normalised_inverse_iterates(&lu, nalgebra::Dyn(n))
}
