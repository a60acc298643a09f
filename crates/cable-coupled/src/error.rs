//! The one error type of `cable-coupled`.

use cable_linear::LinearError;
use vortex2d::VortexError;

/// Everything that can stop a coupled run with an error.
///
/// How to handle them: `InvalidParameter` means the run's settings must change; `Linear` passes
/// through a cable-parameter or coefficient-range problem (a rivulet angle that leaves the
/// coefficient table stops the run: widen the table or shorten the run); `Vortex` passes through a
/// flow-model failure; `NonFinite` means the integration blew up (time step far too large).
#[derive(Debug, thiserror::Error)]
#[non_exhaustive]
pub enum CoupledError {
    /// A parameter is outside its admissible range.
    #[error("parameter `{name}` = {value} is invalid: {requirement}")]
    InvalidParameter {
        /// The parameter.
        name: &'static str,
        /// Its value.
        value: f64,
        /// What it must satisfy.
        requirement: &'static str,
    },
    /// The cable model or the coefficient data failed.
    #[error(transparent)]
    Linear(#[from] LinearError),
    /// The vortex model failed.
    #[error(transparent)]
    Vortex(#[from] VortexError),
    /// The state became NaN or infinite.
    #[error("non-finite state at T = {time} s")]
    NonFinite {
        /// The time, s.
        time: f64,
    },
    /// The accelerations of a state under its loads are not finite (a non-finite state or load).
    #[error(
        "non-finite accelerations for the state [X, Y, phi, X', Y', phi'] = {state:?} under the loads [f_x, f_y, M] = {loads:?}"
    )]
    NonFiniteAccelerations {
        /// The state.
        state: [f64; 6],
        /// The loads, N/m and N m/m.
        loads: [f64; 3],
    },
}

/// Shorthand for results of this crate.
pub type Result<T, E = CoupledError> = std::result::Result<T, E>;
