//! The one error type of `vortex2d`.

/// Everything that can go wrong in the vortex model.
///
/// How to handle them: `InvalidParameter` and `InvalidMap` mean the configuration must change
/// (the message names the value); `NoStagnationPoint` and `NoSeparation` mean the instantaneous
/// surface flow has no point where the boundary-layer model applies, which points to a
/// configuration far outside the model's range (reverse flow everywhere, no incident wind);
/// `NonFinite` means the simulation blew up, usually a time step far too large.
#[derive(Debug, thiserror::Error)]
#[non_exhaustive]
pub enum VortexError {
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
    /// The conformal map is singular on or outside the circle (Fig. 17 of the paper requires its
    /// pole and the zeros of f' inside).
    #[error(
        "map with h_r = {relative_height}, a = {a}, b = {b}: {what} at |z|/R = {radius_ratio:.4} \
         is not inside the circle (need b + sqrt(a h_r) < 1)"
    )]
    InvalidMap {
        /// h_r.
        relative_height: f64,
        /// a of eq. (41).
        a: f64,
        /// b of eq. (41).
        b: f64,
        /// "the pole of f" or "a zero of f'".
        what: &'static str,
        /// Its distance from the centre in units of R.
        radius_ratio: f64,
    },
    /// The surface velocity has no front stagnation point.
    #[error("no front stagnation point on the surface at time {time} s")]
    NoStagnationPoint {
        /// Simulation time, s.
        time: f64,
    },
    /// Thwaites' march found no separation on one side.
    #[error("no separation found on the {side} side at time {time} s")]
    NoSeparation {
        /// "upper" or "lower".
        side: &'static str,
        /// Simulation time, s.
        time: f64,
    },
    /// A vortex position or strength became NaN or infinite.
    #[error("non-finite vortex state at step {step}")]
    NonFinite {
        /// The step at which it was detected.
        step: u64,
    },
}

/// Shorthand for results of this crate.
pub type Result<T, E = VortexError> = std::result::Result<T, E>;

/// Check a finite, strictly positive parameter.
pub(crate) fn positive(name: &'static str, value: f64) -> Result<f64> {
    if value.is_finite() && value > 0.0 {
        Ok(value)
    } else {
        Err(VortexError::InvalidParameter {
            name,
            value,
            requirement: "finite and > 0",
        })
    }
}
