//! Library errors as Python exceptions: the class is chosen by [`ErrorKind`], the message is the
//! Rust error's, and a failed batch point carries its `index`. The classes themselves are
//! defined in Python (`stay_cable/errors.py`) so they can also derive from `ValueError`,
//! `OSError` or `ArithmeticError`.

use pyo3::prelude::*;
use stay_cable::StayCableError;
use stay_cable::error::ErrorKind;

/// The `stay_cable.errors` class of a kind.
fn class_name(kind: ErrorKind) -> &'static str {
    match kind {
        ErrorKind::InvalidParameter => "InvalidParameterError",
        ErrorKind::Data => "DataError",
        ErrorKind::File => "DataFileError",
        ErrorKind::OutOfRange => "OutOfRangeError",
        ErrorKind::NoEquilibrium => "NoEquilibriumError",
        ErrorKind::Numerical => "NumericalError",
    }
}

/// Raise `class` (a name in `stay_cable.errors`) with `message`, and `index` as an attribute.
pub(crate) fn raise(class: &str, message: String, index: Option<usize>) -> PyErr {
    Python::attach(|py| {
        let made = || -> PyResult<PyErr> {
            let exception = py
                .import("stay_cable.errors")?
                .getattr(class)?
                .call1((message,))?;
            if let Some(index) = index {
                exception.setattr("index", index)?;
            }
            Ok(PyErr::from_value(exception))
        };
        made().unwrap_or_else(|failure| failure)
    })
}

/// The Python exception of a library error.
pub(crate) fn to_py(error: StayCableError) -> PyErr {
    let index = match &error {
        StayCableError::BatchPoint { index, .. } => Some(*index),
        _ => None,
    };
    raise(class_name(error.kind()), error.to_string(), index)
}

/// An invalid argument (name, value, requirement) as `InvalidParameterError`.
pub(crate) fn invalid(name: &str, value: impl std::fmt::Display, requirement: &str) -> PyErr {
    raise(
        "InvalidParameterError",
        format!("{name} = {value}: must be {requirement}"),
        None,
    )
}

/// `Result` conversion for library calls.
pub(crate) trait IntoPy<T> {
    /// The library result as a Python result.
    fn py_err(self) -> PyResult<T>;
}

impl<T, E: Into<StayCableError>> IntoPy<T> for Result<T, E> {
    fn py_err(self) -> PyResult<T> {
        self.map_err(|e| to_py(e.into()))
    }
}
