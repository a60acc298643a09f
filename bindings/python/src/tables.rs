//! `CoefficientTable` and `Phi0Table`: C_l, C_d, C_m(alpha) and phi0(U) data from files, text or
//! arrays, validated by `aero-data` (angles given in degrees here, radians inside), immutable,
//! picklable (through their JSON form, validated again when unpickled).

use numpy::PyArray1;
use pyo3::prelude::*;
use pyo3::types::{PyDict, PyTuple};
use stay_cable::aero_data::{AngleUnit, CoefficientIntervals, Provenance};
use stay_cable::{CoefficientTable, Phi0Table};

use crate::arrays::array_like;
use crate::errors::IntoPy;

/// C_l, C_d, C_m against the rivulet angle alpha, with provenance and optional 95 % intervals.
#[pyclass(
    frozen,
    from_py_object,
    module = "stay_cable._stay_cable",
    name = "CoefficientTable"
)]
#[derive(Clone)]
pub struct PyCoefficientTable {
    pub(crate) inner: CoefficientTable,
    /// The project's default set (mirrored and fitted its own way by a scenario).
    pub(crate) is_project_default: bool,
}

fn provenance(source: &str, method: &str, angle_convention: &str) -> Provenance {
    let mut p = Provenance::new(source);
    p.method = method.to_owned();
    p.angle_convention = angle_convention.to_owned();
    p
}

fn provenance_dict<'py>(py: Python<'py>, p: &Provenance) -> PyResult<Bound<'py, PyDict>> {
    let d = PyDict::new(py);
    d.set_item("source", &p.source)?;
    d.set_item("method", &p.method)?;
    d.set_item("angle_convention", &p.angle_convention)?;
    d.set_item("units", &p.units)?;
    for (k, v) in &p.extra {
        d.set_item(k, v)?;
    }
    Ok(d)
}

fn degrees<'py>(py: Python<'py>, radians: &[f64]) -> Bound<'py, PyArray1<f64>> {
    PyArray1::from_vec(py, radians.iter().map(|a| a.to_degrees()).collect())
}

#[pymethods]
impl PyCoefficientTable {
    /// Read a `.csv` or `.json` table (the format of `crates/aero-data/data/`).
    #[staticmethod]
    fn from_file(path: std::path::PathBuf) -> PyResult<Self> {
        Ok(Self {
            inner: CoefficientTable::from_path(path).py_err()?,
            is_project_default: false,
        })
    }

    /// Parse CSV text; `name` identifies it in error messages.
    #[staticmethod]
    #[pyo3(signature = (text, name = "<text>"))]
    fn from_csv_text(text: &str, name: &str) -> PyResult<Self> {
        Ok(Self {
            inner: CoefficientTable::from_csv_str(text, name).py_err()?,
            is_project_default: false,
        })
    }

    /// A table from arrays: alpha in degrees, increasing; optional 95 % half-widths (all three or
    /// none).
    #[staticmethod]
    #[pyo3(signature = (
        alpha_deg, C_l, C_d, C_m, *, C_l_ci95 = None, C_d_ci95 = None, C_m_ci95 = None,
        source, method = "", angle_convention = ""
    ))]
    #[allow(non_snake_case, clippy::too_many_arguments)]
    fn from_arrays(
        alpha_deg: Bound<'_, PyAny>,
        C_l: Bound<'_, PyAny>,
        C_d: Bound<'_, PyAny>,
        C_m: Bound<'_, PyAny>,
        C_l_ci95: Option<Bound<'_, PyAny>>,
        C_d_ci95: Option<Bound<'_, PyAny>>,
        C_m_ci95: Option<Bound<'_, PyAny>>,
        source: &str,
        method: &str,
        angle_convention: &str,
    ) -> PyResult<Self> {
        let alpha: Vec<f64> = array_like("alpha_deg", &alpha_deg)?
            .iter()
            .map(|a| a.to_radians())
            .collect();
        let table = CoefficientTable::new(
            provenance(source, method, angle_convention),
            alpha,
            array_like("C_l", &C_l)?,
            array_like("C_d", &C_d)?,
            array_like("C_m", &C_m)?,
        )
        .py_err()?;
        let inner = match (C_l_ci95, C_d_ci95, C_m_ci95) {
            (None, None, None) => table,
            (Some(l), Some(d), Some(m)) => table
                .with_intervals(CoefficientIntervals {
                    lift: array_like("C_l_ci95", &l)?,
                    drag: array_like("C_d_ci95", &d)?,
                    moment: array_like("C_m_ci95", &m)?,
                })
                .py_err()?,
            _ => {
                return Err(crate::errors::invalid(
                    "C_l_ci95, C_d_ci95, C_m_ci95",
                    "some but not all",
                    "all three or none",
                ));
            }
        };
        Ok(Self {
            inner,
            is_project_default: false,
        })
    }

    /// The project's default set: computed by its own vortex method, with 95 % intervals.
    #[staticmethod]
    fn project_default() -> PyResult<Self> {
        Ok(Self {
            inner: stay_cable::aero_data::defaults::vortex_default().py_err()?,
            is_project_default: true,
        })
    }

    /// Rivulet angles alpha, degrees.
    #[getter]
    fn alpha_deg<'py>(&self, py: Python<'py>) -> Bound<'py, PyArray1<f64>> {
        degrees(py, self.inner.alpha())
    }
    /// Lift coefficients.
    #[getter]
    #[allow(non_snake_case)]
    fn C_l<'py>(&self, py: Python<'py>) -> Bound<'py, PyArray1<f64>> {
        PyArray1::from_slice(py, self.inner.lift())
    }
    /// Drag coefficients.
    #[getter]
    #[allow(non_snake_case)]
    fn C_d<'py>(&self, py: Python<'py>) -> Bound<'py, PyArray1<f64>> {
        PyArray1::from_slice(py, self.inner.drag())
    }
    /// Moment coefficients.
    #[getter]
    #[allow(non_snake_case)]
    fn C_m<'py>(&self, py: Python<'py>) -> Bound<'py, PyArray1<f64>> {
        PyArray1::from_slice(py, self.inner.moment())
    }
    /// The 95 % half-widths as a dict of arrays (`C_l_ci95`, `C_d_ci95`, `C_m_ci95`), or None.
    #[getter]
    fn intervals<'py>(&self, py: Python<'py>) -> PyResult<Option<Bound<'py, PyDict>>> {
        let Some(i) = self.inner.intervals() else {
            return Ok(None);
        };
        let d = PyDict::new(py);
        d.set_item("C_l_ci95", PyArray1::from_slice(py, &i.lift))?;
        d.set_item("C_d_ci95", PyArray1::from_slice(py, &i.drag))?;
        d.set_item("C_m_ci95", PyArray1::from_slice(py, &i.moment))?;
        Ok(Some(d))
    }
    /// Where the numbers come from.
    #[getter]
    fn provenance<'py>(&self, py: Python<'py>) -> PyResult<Bound<'py, PyDict>> {
        provenance_dict(py, &self.inner.provenance)
    }
    /// The table as CSV text with its provenance lines, angles in degrees.
    fn to_csv(&self) -> String {
        self.inner.to_csv_string(AngleUnit::Deg)
    }
    fn __len__(&self) -> usize {
        self.inner.alpha().len()
    }
    fn __repr__(&self) -> String {
        format!(
            "CoefficientTable({} angles, source={:?})",
            self.inner.alpha().len(),
            self.inner.provenance.source
        )
    }
    fn __reduce__<'py>(
        slf: &Bound<'py, Self>,
    ) -> PyResult<(Bound<'py, PyAny>, Bound<'py, PyTuple>)> {
        let me = slf.get();
        let rebuild = slf.py().get_type::<Self>().getattr("_from_json")?;
        let args = (
            me.inner.to_json_string(AngleUnit::Rad),
            me.is_project_default,
        );
        Ok((rebuild, args.into_pyobject(slf.py())?))
    }
    /// Rebuild a pickled table (validated again).
    #[staticmethod]
    fn _from_json(text: &str, is_project_default: bool) -> PyResult<Self> {
        Ok(Self {
            inner: CoefficientTable::from_json_str(text, "<pickle>").py_err()?,
            is_project_default,
        })
    }
}

/// A measured equilibrium angle phi0 against the wind speed U.
#[pyclass(
    frozen,
    from_py_object,
    module = "stay_cable._stay_cable",
    name = "Phi0Table"
)]
#[derive(Clone)]
pub struct PyPhi0Table {
    pub(crate) inner: Phi0Table,
}

#[pymethods]
impl PyPhi0Table {
    /// Read a `.csv` or `.json` phi0(U) table.
    #[staticmethod]
    fn from_file(path: std::path::PathBuf) -> PyResult<Self> {
        Ok(Self {
            inner: Phi0Table::from_path(path).py_err()?,
        })
    }

    /// A table from arrays: U in m/s, increasing; phi0 in degrees.
    #[staticmethod]
    #[pyo3(signature = (U_mps, phi0_deg, *, source, method = ""))]
    #[allow(non_snake_case)]
    fn from_arrays(
        U_mps: Bound<'_, PyAny>,
        phi0_deg: Bound<'_, PyAny>,
        source: &str,
        method: &str,
    ) -> PyResult<Self> {
        let phi0 = array_like("phi0_deg", &phi0_deg)?
            .iter()
            .map(|a| a.to_radians())
            .collect();
        Ok(Self {
            inner: Phi0Table::new(
                provenance(source, method, ""),
                array_like("U_mps", &U_mps)?,
                phi0,
            )
            .py_err()?,
        })
    }

    /// Wind speeds U, m/s.
    #[getter]
    #[allow(non_snake_case)]
    fn U_mps<'py>(&self, py: Python<'py>) -> Bound<'py, PyArray1<f64>> {
        PyArray1::from_slice(py, self.inner.speed())
    }
    /// Equilibrium angles phi0, degrees.
    #[getter]
    fn phi0_deg<'py>(&self, py: Python<'py>) -> Bound<'py, PyArray1<f64>> {
        degrees(py, self.inner.phi0())
    }
    /// Where the numbers come from.
    #[getter]
    fn provenance<'py>(&self, py: Python<'py>) -> PyResult<Bound<'py, PyDict>> {
        provenance_dict(py, &self.inner.provenance)
    }
    fn __len__(&self) -> usize {
        self.inner.speed().len()
    }
    fn __repr__(&self) -> String {
        format!(
            "Phi0Table({} speeds, source={:?})",
            self.inner.speed().len(),
            self.inner.provenance.source
        )
    }
    fn __reduce__<'py>(
        slf: &Bound<'py, Self>,
    ) -> PyResult<(Bound<'py, PyAny>, Bound<'py, PyTuple>)> {
        let rebuild = slf.py().get_type::<Self>().getattr("_from_json")?;
        let args = (slf.get().inner.to_json_string(AngleUnit::Rad),);
        Ok((rebuild, args.into_pyobject(slf.py())?))
    }
    /// Rebuild a pickled table (validated again).
    #[staticmethod]
    fn _from_json(text: &str) -> PyResult<Self> {
        Ok(Self {
            inner: Phi0Table::from_json_str(text, "<pickle>").py_err()?,
        })
    }
}
