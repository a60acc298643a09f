//! `SweepGrid`: a linear sweep grid (`stay_cable::sweep`) whose index ranges can be evaluated
//! anywhere: whole, by shard, or in chunks on Dask workers, always giving the same numbers for
//! the same point.

use numpy::PyArray1;
use pyo3::prelude::*;
use pyo3::types::{PyDict, PyList, PyTuple};
use stay_cable::sweep::{SweepGrid, SweepSpec};

use crate::arrays::compute;
use crate::errors::IntoPy;
use crate::scenario::PyScenario;

/// A sweep grid on a scenario, described by TOML (see `stay_cable::sweep::SweepSpec`).
#[pyclass(frozen, module = "stay_cable._stay_cable", name = "SweepGrid")]
pub struct PySweepGrid {
    grid: SweepGrid,
    scenario: Py<PyScenario>,
    spec_toml: String,
}

fn with_nan(v: Vec<Option<f64>>) -> Vec<f64> {
    v.into_iter().map(|x| x.unwrap_or(f64::NAN)).collect()
}

#[pymethods]
impl PySweepGrid {
    #[new]
    fn new(py: Python<'_>, scenario: Py<PyScenario>, spec_toml: &str) -> PyResult<Self> {
        let spec = SweepSpec::from_toml_str(spec_toml).py_err()?;
        let inner = &scenario.bind(py).get().inner;
        let grid = compute(py, None, || SweepGrid::new(inner, &spec))?.py_err()?;
        Ok(Self {
            grid,
            scenario,
            spec_toml: spec_toml.to_owned(),
        })
    }

    fn __len__(&self) -> usize {
        self.grid.len()
    }

    /// Axis lengths: (damping scales, speeds, radii, angles; 1 when phi0 follows the rule).
    #[getter]
    fn shape(&self) -> (usize, usize, usize, usize) {
        let [a, b, c, d] = self.grid.shape();
        (a, b, c, d)
    }

    /// The description as canonical TOML.
    #[getter]
    fn spec(&self) -> String {
        self.grid.spec().to_toml_string()
    }

    /// (start, stop) of shard `index` of `count` (0-based).
    fn shard(&self, index: usize, count: usize) -> PyResult<(usize, usize)> {
        let r = self.grid.shard(index, count).py_err()?;
        Ok((r.start, r.end))
    }

    /// The points start..stop as columns: NumPy arrays (NaN where an outcome is
    /// `no_equilibrium`) and `outcome`, a list of words.
    #[pyo3(signature = (start, stop, threads = None))]
    fn evaluate<'py>(
        &self,
        py: Python<'py>,
        start: usize,
        stop: usize,
        threads: Option<usize>,
    ) -> PyResult<Bound<'py, PyDict>> {
        let rows = compute(py, threads, || self.grid.evaluate(start..stop))?.py_err()?;
        let d = PyDict::new(py);
        d.set_item("index", PyArray1::from_vec(py, rows.index))?;
        d.set_item(
            "structural_damping_scale",
            PyArray1::from_vec(py, rows.structural_damping_scale),
        )?;
        d.set_item(
            "wind_speed_mps",
            PyArray1::from_vec(py, rows.wind_speed_mps),
        )?;
        d.set_item(
            "characteristic_radius_m",
            PyArray1::from_vec(py, rows.characteristic_radius_m),
        )?;
        d.set_item("phi0_deg", PyArray1::from_vec(py, with_nan(rows.phi0_deg)))?;
        d.set_item(
            "stability_index",
            PyArray1::from_vec(py, with_nan(rows.stability_index)),
        )?;
        d.set_item(
            "growth_rate_per_s",
            PyArray1::from_vec(py, with_nan(rows.growth_rate_per_s)),
        )?;
        d.set_item(
            "mode_character",
            PyArray1::from_vec(py, with_nan(rows.mode_character)),
        )?;
        let words: Vec<&str> = rows.outcome.iter().map(|o| o.as_str()).collect();
        d.set_item("outcome", PyList::new(py, words)?)?;
        Ok(d)
    }

    /// Key-value provenance, equal for every shard of one grid.
    fn provenance<'py>(&self, py: Python<'py>) -> PyResult<Bound<'py, PyDict>> {
        let d = PyDict::new(py);
        for (k, v) in self.grid.provenance() {
            d.set_item(k, v)?;
        }
        Ok(d)
    }

    fn __reduce__<'py>(
        slf: &Bound<'py, Self>,
    ) -> PyResult<(Bound<'py, PyAny>, Bound<'py, PyTuple>)> {
        let me = slf.get();
        let args = (me.scenario.clone_ref(slf.py()), me.spec_toml.clone());
        Ok((slf.get_type().into_any(), args.into_pyobject(slf.py())?))
    }

    fn __repr__(&self) -> String {
        format!(
            "SweepGrid({} points, shape {:?})",
            self.grid.len(),
            self.grid.shape()
        )
    }
}
