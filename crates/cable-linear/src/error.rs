//! The one error type of `cable-linear`.

use aero_data::AeroError;

/// Everything that can go wrong in the linear model.
///
/// How to handle them: `InvalidParameter` and `InvalidGrid` mean the input must be corrected (the
/// message names the parameter and its value); `Aero` passes through a data problem, typically a
/// rivulet angle outside the range of the coefficient table; `EigenNoConvergence` and
/// `NonFiniteMatrix` mean the system matrix is not usable, which with valid parameters points to
/// non-finite coefficients.
#[derive(Debug, thiserror::Error)]
#[non_exhaustive]
pub enum LinearError {
    /// A physical parameter is outside its admissible range.
    #[error("parameter `{name}` = {value} is invalid: {requirement}")]
    InvalidParameter {
        /// The parameter, with its symbol.
        name: &'static str,
        /// Its value (SI units).
        value: f64,
        /// What it must satisfy.
        requirement: &'static str,
    },
    /// The aerodynamic data could not provide what was asked.
    #[error(transparent)]
    Aero(#[from] AeroError),
    /// The system matrix holds NaN or infinite entries.
    #[error("system matrix G has a non-finite entry at ({row}, {col}): {value}")]
    NonFiniteMatrix {
        /// Row (0-based).
        row: usize,
        /// Column (0-based).
        col: usize,
        /// The entry.
        value: f64,
    },
    /// The eigenvalue iteration did not converge.
    #[error("the eigen-decomposition of G did not converge")]
    EigenNoConvergence,
    /// A sweep axis is empty or holds non-finite values.
    #[error("sweep axis `{axis}` is invalid: {problem}")]
    InvalidGrid {
        /// The axis.
        axis: &'static str,
        /// What is wrong with it.
        problem: &'static str,
    },
}

/// Shorthand for results of this crate.
pub type Result<T, E = LinearError> = std::result::Result<T, E>;
