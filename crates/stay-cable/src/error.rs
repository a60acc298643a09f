//! The error of the library: the model crates' errors, and what an experiment itself refuses.

use thiserror::Error;

/// Everything an experiment can fail with. Each model crate's error passes through unchanged, so
/// a caller can match on the layer that failed; the variants of this crate name the value refused.
#[derive(Debug, Error)]
#[non_exhaustive]
pub enum StayCableError {
    /// A coefficient or phi0 table, a fit or an equilibrium failed (bad data, a query outside
    /// the data range, no unique root).
    #[error(transparent)]
    Aero(#[from] aero_data::AeroError),
    /// The linear model refused a parameter or an analysis failed.
    #[error(transparent)]
    Linear(#[from] cable_linear::LinearError),
    /// The vortex method refused a parameter or a simulation failed.
    #[error(transparent)]
    Vortex(#[from] vortex2d::VortexError),
    /// A fixed-rivulet vortex run at one rivulet angle failed.
    #[error("vortex run at phi = {phi_deg} deg: {source}")]
    VortexRun {
        /// The rivulet angle, degrees.
        phi_deg: f64,
        /// What failed.
        source: vortex2d::VortexError,
    },
    /// The nonlinear integrator refused its set-up or failed.
    #[error(transparent)]
    Coupled(#[from] cable_coupled::CoupledError),
    /// An experiment's own parameter is outside its range (an empty grid, a negative duration).
    #[error("{name} = {value}: must be {requirement}")]
    InvalidParameter {
        /// The parameter.
        name: &'static str,
        /// The value given.
        value: f64,
        /// What it must satisfy.
        requirement: &'static str,
    },
}

/// `Result` with [`StayCableError`].
pub type Result<T> = std::result::Result<T, StayCableError>;

/// `Ok(())` if `ok`, else [`StayCableError::InvalidParameter`].
pub(crate) fn require(
    name: &'static str,
    value: f64,
    ok: bool,
    requirement: &'static str,
) -> Result<()> {
    if ok {
        Ok(())
    } else {
        Err(StayCableError::InvalidParameter {
            name,
            value,
            requirement,
        })
    }
}
