//! `stay_cable._stay_cable`: the compiled core of the Python package `stay_cable`.
//!
//! A thin layer over the `stay-cable` Rust library: every computation is the library's, run with
//! the GIL released (`Python::detach`) on a rayon pool of the size the caller asks for; NumPy
//! arrays in and out; each library error raised as the `stay_cable.errors` class of its kind.
//! Broadcasting, dtype checks, pandas and xarray live in the pure-Python half
//! (`python/stay_cable/`), so this file stays a list of the bound types.

use pyo3::prelude::*;

mod arrays;
mod assess;
mod cable;
mod errors;
mod runs;
mod scenario;
mod sweep;
mod tables;

/// The compiled module.
#[pymodule]
fn _stay_cable(m: &Bound<'_, PyModule>) -> PyResult<()> {
    m.add("__version__", env!("CARGO_PKG_VERSION"))?;
    m.add_class::<cable::PyCableParams>()?;
    m.add_class::<tables::PyCoefficientTable>()?;
    m.add_class::<tables::PyPhi0Table>()?;
    m.add_class::<scenario::PyScenario>()?;
    m.add_class::<sweep::PySweepGrid>()?;
    m.add_function(wrap_pyfunction!(runs::tabulate, m)?)?;
    m.add_function(wrap_pyfunction!(assess::assess_strips, m)?)?;
    Ok(())
}
