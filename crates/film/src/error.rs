//! `FilmError`: every way a film computation can refuse its input or fail.

/// Errors of the film crate.
#[derive(Debug, Clone, PartialEq, thiserror::Error)]
pub enum FilmError {
    /// A physical or numerical parameter is not finite or outside its valid range. Fix the input.
    #[error("film parameter {name} = {value} is invalid: {expected}")]
    InvalidParameter {
        /// The parameter's name, with its unit.
        name: &'static str,
        /// The value given.
        value: f64,
        /// What a valid value is.
        expected: &'static str,
    },
    /// A profile (a loading table, an initial thickness) has the wrong number of points.
    #[error("{what} has {found} points; expected {expected}")]
    ProfileLength {
        /// Which profile.
        what: &'static str,
        /// The number of points needed.
        expected: &'static str,
        /// The number given.
        found: usize,
    },
    /// A profile holds a value that is not finite, or a thickness that is not positive.
    #[error("{what}[{index}] = {value} is invalid: {expected}")]
    InvalidProfileValue {
        /// Which profile.
        what: &'static str,
        /// The index of the value.
        index: usize,
        /// The value.
        value: f64,
        /// What a valid value is.
        expected: &'static str,
    },
    /// A mean-load CSV lacks one of its columns.
    #[error(
        "mean load table: missing column `{column}` (needs phi_deg and C_p; cf_sqrt_Re_D optional)"
    )]
    MeanLoadColumn {
        /// The column looked for.
        column: &'static str,
    },
    /// A mean-load CSV cell is not a number.
    #[error("mean load table, data row {row}, column `{column}`: `{text}` is not a number")]
    MeanLoadCell {
        /// 1-based data row.
        row: usize,
        /// The column.
        column: &'static str,
        /// The cell's text.
        text: String,
    },
    /// The speeds of a rivulet curve are not a grid.
    #[error("speed grid, entry {index}: {speed} m/s; expected {expected}")]
    SpeedGrid {
        /// The 0-based entry.
        index: usize,
        /// Its speed, m/s.
        speed: f64,
        /// What a grid is.
        expected: &'static str,
    },
    /// A rivulet curve was asked outside the speeds it was computed at (no extrapolation).
    #[error("wind speed {speed} m/s is outside the film's computed speeds {lowest}-{highest} m/s")]
    SpeedOutsideCurve {
        /// The speed asked, m/s.
        speed: f64,
        /// The lowest computed speed, m/s.
        lowest: f64,
        /// The highest computed speed, m/s.
        highest: f64,
    },
    /// The Newton iteration of an implicit step did not converge even at the smallest step
    /// allowed: the film's state is too far from any the model resolves (a film thinner than the
    /// precursor, or a loading that tears it). Reduce the loading or refine the grid.
    #[error("no convergence at t = {time_s} s with a step of {step_s} s")]
    NoConvergence {
        /// The simulated time reached, s.
        time_s: f64,
        /// The smallest step tried, s.
        step_s: f64,
    },
}

/// Results of the film crate.
pub type Result<T> = std::result::Result<T, FilmError>;

/// `Ok` if every value is finite and > 0, else [`FilmError::InvalidParameter`] naming the first
/// that is not.
pub(crate) fn require_positive(values: &[(&'static str, f64)]) -> Result<()> {
    match values.iter().find(|(_, v)| !(v.is_finite() && *v > 0.0)) {
        Some(&(name, value)) => Err(FilmError::InvalidParameter {
            name,
            value,
            expected: "finite and > 0",
        }),
        None => Ok(()),
    }
}

/// `Ok` if every value of the profile `what` is finite, else
/// [`FilmError::InvalidProfileValue`] naming the first that is not.
pub(crate) fn require_finite(what: &'static str, values: &[f64]) -> Result<()> {
    match values.iter().enumerate().find(|(_, v)| !v.is_finite()) {
        Some((index, &value)) => Err(FilmError::InvalidProfileValue {
            what,
            index,
            value,
            expected: "finite",
        }),
        None => Ok(()),
    }
}
