//! `Scenario`: one cable, one coefficient set with its fit, one phi0(U) rule and one vortex
//! configuration (`stay_cable::Scenario`), and what can be computed from it: batch linear
//! analysis (eqs. 33-40), the equilibrium phi0(U), the fitted coefficients, fixed-rivulet vortex
//! runs (Section 4) and coupled runs. Flat arrays here; `stay_cable/__init__.py` broadcasts.

use numpy::ndarray::Array2;
use numpy::{IntoPyArray, PyArray1, PyReadonlyArray1};
use pyo3::prelude::*;
use pyo3::types::{PyDict, PyTuple};
use stay_cable::aero_data::{Derivatives, FitMethod};
use stay_cable::experiments::coupled::{coupled_setup, quasi_steady_run, vortex_coupled_run};
use stay_cable::experiments::film::{FilmRuleAt, film_rule};
use stay_cable::experiments::film_on_cable::{
    CableFilmRecord, MovingCableStudy, RivuletMotion, RunEnd, film_on_moving_cable,
};
use stay_cable::experiments::vortex::{Averaging, FixedBody, fixed_body_run};
use stay_cable::scenario::{CoefficientSet, Phi0Source};
use stay_cable::sweep::analyse_batch;
use stay_cable::{Deviation, Scenario};

use crate::arrays::{compute, finite_values};
use crate::cable::PyCableParams;
use crate::errors::{IntoPy, invalid, raise};
use crate::runs::{fixed_run_dict, trajectory_dict};
use crate::tables::{PyCoefficientTable, PyPhi0Table};

/// The rain of `rain_mm_per_h` on a cable at `inclination_deg`, `station_m` below its upper
/// anchorage, and the film's air load named `mean_load`; refused in the units given (mm/h and
/// degrees).
fn rain_and_load(
    rain_mm_per_h: f64,
    inclination_deg: f64,
    station_m: f64,
    mean_load: &str,
) -> PyResult<(stay_cable::film::RainSupply, stay_cable::film::MeanLoad)> {
    let rain = stay_cable::film::RainSupply::with_inclination_deg(
        rain_mm_per_h,
        inclination_deg,
        station_m,
    )
    .py_err()?;
    let load = stay_cable::experiments::film_load::mean_load(mean_load).py_err()?;
    Ok((rain, load))
}

/// A cable with a coefficient set, a phi0(U) rule and a vortex configuration.
#[pyclass(frozen, module = "stay_cable._stay_cable", name = "Scenario")]
pub struct PyScenario {
    pub(crate) inner: Scenario,
    cable: PyCableParams,
    coefficients: Option<PyCoefficientTable>,
    phi0: Option<PyPhi0Table>,
    fit: String,
    phi_star_deg: f64,
}

/// A fit named in text: `auto`, `interpolating_spline`, `smoothing_spline:LAMBDA`,
/// `polynomial:ORDER`, `fourier:ORDER`.
fn parse_fit(text: &str) -> PyResult<Option<FitMethod>> {
    let bad = || {
        invalid(
            "fit",
            format!("{text:?}"),
            "auto, interpolating_spline, smoothing_spline:LAMBDA, polynomial:ORDER or fourier:ORDER",
        )
    };
    let (name, arg) = text.split_once(':').unwrap_or((text, ""));
    let order = || arg.parse::<usize>().map_err(|_| bad());
    Ok(Some(match name {
        "auto" if arg.is_empty() => return Ok(None),
        "interpolating_spline" if arg.is_empty() => FitMethod::CubicSpline { smoothing: 0.0 },
        "smoothing_spline" => FitMethod::CubicSpline {
            smoothing: arg.parse::<f64>().map_err(|_| bad())?,
        },
        "polynomial" => FitMethod::Polynomial { order: order()? },
        "fourier" => FitMethod::Fourier { order: order()? },
        _ => return Err(bad()),
    }))
}

fn degrees<'py>(py: Python<'py>, radians: &[f64]) -> Bound<'py, PyArray1<f64>> {
    PyArray1::from_vec(py, radians.iter().map(|a| a.to_degrees()).collect())
}

#[pymethods]
impl PyScenario {
    #[new]
    #[pyo3(signature = (cable = None, coefficients = None, phi0 = None, *, fit = "auto", phi_star_deg = 35.0))]
    fn new(
        cable: Option<PyCableParams>,
        coefficients: Option<PyCoefficientTable>,
        phi0: Option<PyPhi0Table>,
        fit: &str,
        phi_star_deg: f64,
    ) -> PyResult<Self> {
        let cable = cable.unwrap_or_else(|| PyCableParams {
            inner: stay_cable::CableParams::light(),
        });
        if !phi_star_deg.is_finite() {
            return Err(invalid("phi_star_deg", phi_star_deg, "finite"));
        }
        let method = parse_fit(fit)?;
        let set = match (&coefficients, method) {
            (None, None) => CoefficientSet::project_default(),
            (Some(t), None) if t.is_project_default => CoefficientSet::project_default(),
            (Some(t), None) => CoefficientSet::from_table(t.inner.clone()),
            (None, Some(m)) => CoefficientSet::project_default()
                .and_then(|d| CoefficientSet::fitted(d.table().clone(), m)),
            (Some(t), Some(m)) => CoefficientSet::fitted(t.inner.clone(), m),
        }
        .py_err()?;
        let mut inner = Scenario::new(cable.inner, set).py_err()?;
        if let Some(p) = &phi0 {
            inner = inner
                .with_phi0(Phi0Source::Table(p.inner.clone()))
                .py_err()?;
        }
        let vortex = inner.vortex().with_phi_star(phi_star_deg);
        inner = inner.with_vortex(vortex).py_err()?;
        Ok(Self {
            inner,
            cable,
            coefficients,
            phi0,
            fit: fit.to_owned(),
            phi_star_deg,
        })
    }

    /// The cable.
    #[getter]
    fn cable(&self) -> PyCableParams {
        self.cable.clone()
    }

    /// The phi0(U) rule in words.
    #[getter]
    fn phi0_rule(&self) -> String {
        self.inner.phi0_rule().describe()
    }

    /// The vortex method's time step Delta T in units of R/U.
    #[getter]
    fn time_step_factor(&self) -> f64 {
        self.inner.vortex().params.time_step_factor
    }

    /// The coefficient set's source.
    #[getter]
    fn coefficients_source(&self) -> String {
        self.inner
            .coefficient_set()
            .table()
            .provenance
            .source
            .clone()
    }

    /// Batch analysis of flat, equal-length arrays (use `stay_cable.analyse`, which broadcasts).
    #[pyo3(signature = (U_mps, R_c_m, phi0_deg = None, threads = None))]
    #[allow(non_snake_case)]
    fn _analyse<'py>(
        &self,
        py: Python<'py>,
        U_mps: PyReadonlyArray1<'py, f64>,
        R_c_m: PyReadonlyArray1<'py, f64>,
        phi0_deg: Option<PyReadonlyArray1<'py, f64>>,
        threads: Option<usize>,
    ) -> PyResult<Bound<'py, PyDict>> {
        let speeds = finite_values("U_mps", &U_mps, false)?;
        let radii = finite_values("R_c_m", &R_c_m, false)?;
        let phi0: Option<Vec<f64>> = match &phi0_deg {
            Some(p) => Some(
                finite_values("phi0_deg", p, false)?
                    .iter()
                    .map(|d| d.to_radians())
                    .collect(),
            ),
            None => None,
        };
        let batch = compute(py, threads, || {
            analyse_batch(&self.inner, &speeds, &radii, phi0.as_deref())
        })?
        .py_err()?;
        let n = batch.stability_index.len();
        let flat: Vec<_> = batch.eigenvalues.iter().flatten().copied().collect();
        let eigenvalues = Array2::from_shape_vec((n, 6), flat)
            .map_err(|e| invalid("eigenvalues", e, "an n x 6 array"))?;
        let d = PyDict::new(py);
        d.set_item("phi0_deg", degrees(py, &batch.phi0))?;
        d.set_item("eigenvalues", eigenvalues.into_pyarray(py))?;
        d.set_item(
            "stability_index",
            PyArray1::from_vec(py, batch.stability_index),
        )?;
        d.set_item(
            "growth_rate_per_s",
            PyArray1::from_vec(py, batch.growth_rate),
        )?;
        d.set_item(
            "mode_character",
            PyArray1::from_vec(py, batch.mode_character),
        )?;
        Ok(d)
    }

    /// phi0(U) of the scenario's rule at each speed: `phi0_deg` (NaN where there is none) and
    /// `has_equilibrium` (False there), and the reason of each missing one in `reasons`.
    #[pyo3(signature = (U_mps, threads = None))]
    #[allow(non_snake_case)]
    fn _equilibrium<'py>(
        &self,
        py: Python<'py>,
        U_mps: PyReadonlyArray1<'py, f64>,
        threads: Option<usize>,
    ) -> PyResult<Bound<'py, PyDict>> {
        use rayon::prelude::*;
        let speeds = finite_values("U_mps", &U_mps, false)?;
        let rule = self.inner.phi0_rule();
        let found: Vec<Result<f64, String>> = compute(py, threads, || {
            speeds
                .par_iter()
                .map(|&u| rule.phi0(u).map_err(|e| e.to_string()))
                .collect()
        })?;
        let d = PyDict::new(py);
        let phi0: Vec<f64> = found
            .iter()
            .map(|r| r.as_ref().map_or(f64::NAN, |p| p.to_degrees()))
            .collect();
        let has: Vec<bool> = found.iter().map(Result::is_ok).collect();
        let reasons = PyDict::new(py);
        for (u, r) in speeds.iter().zip(&found) {
            if let Err(reason) = r {
                reasons.set_item(*u, reason)?;
            }
        }
        d.set_item("phi0_deg", PyArray1::from_vec(py, phi0))?;
        d.set_item("has_equilibrium", PyArray1::from_vec(py, has))?;
        d.set_item("reasons", reasons)?;
        Ok(d)
    }

    /// The fitted C_l, C_d, C_m and their first derivatives (per radian) at `alpha_deg`.
    fn coefficients<'py>(
        &self,
        py: Python<'py>,
        alpha_deg: PyReadonlyArray1<'py, f64>,
    ) -> PyResult<Bound<'py, PyDict>> {
        let alpha = finite_values("alpha_deg", &alpha_deg, false)?;
        let mut columns: [Vec<f64>; 6] = Default::default();
        for a in &alpha {
            let s = self.inner.coefficients().sample(a.to_radians()).py_err()?;
            let parts: [&Derivatives; 3] = [&s.lift, &s.drag, &s.moment];
            for (k, p) in parts.iter().enumerate() {
                columns[k].push(p.value);
                columns[k + 3].push(p.first);
            }
        }
        let d = PyDict::new(py);
        let names = [
            "C_l",
            "C_d",
            "C_m",
            "dC_l_dalpha_per_rad",
            "dC_d_dalpha_per_rad",
            "dC_m_dalpha_per_rad",
        ];
        for (name, column) in names.iter().zip(columns) {
            d.set_item(name, PyArray1::from_vec(py, column))?;
        }
        Ok(d)
    }

    /// One fixed-rivulet vortex run (Section 4): the rivulet at `phi_deg` (None: the plain
    /// cylinder) in a steady wind, averaged over `average_s` after `transient_s`.
    #[pyo3(signature = (
        phi_deg, *, U_mps = 10.5, time_step_factor = None, transient_s = 0.5, average_s = 1.0,
        history = true, threads = None
    ))]
    #[allow(non_snake_case, clippy::too_many_arguments)]
    fn fixed_rivulet_run<'py>(
        &self,
        py: Python<'py>,
        phi_deg: Option<f64>,
        U_mps: f64,
        time_step_factor: Option<f64>,
        transient_s: f64,
        average_s: f64,
        history: bool,
        threads: Option<usize>,
    ) -> PyResult<Bound<'py, PyDict>> {
        let mut params = self.inner.vortex().params;
        if let Some(f) = time_step_factor {
            params = params.with_time_step(f);
        }
        let body = match phi_deg {
            Some(phi_deg) => FixedBody::Rivulet { phi_deg, params },
            None => FixedBody::Plain { params },
        };
        let averaging = Averaging {
            transient: transient_s,
            average: average_s,
        };
        let run = compute(py, threads, || {
            fixed_body_run(&self.inner, body, U_mps, averaging)
        })?
        .py_err()?;
        fixed_run_dict(py, &run, history)
    }

    /// The film rule on the scenario's section: rain of `rain_mm_per_h` on a cable inclined at
    /// `inclination_deg`, the section `station_m` below the upper anchorage; at each speed the
    /// steady water film under the vortex method's mean load (embedded), its upper rivulet
    /// (`upper_phi_deg` NaN and `upper_mass_kg_per_m` 0 where there is none) and Lambda with it
    /// (NaN without a rivulet); the water supplied in `film_thickness_m` and
    /// `water_kg_per_m`. `mean_load` names the air's load on the film: `"vortex"` (the default,
    /// the vortex method's plain cylinder), `"measured:SET"` (a measured C_p set with the vortex
    /// method's wall shear, e.g. `"measured:norberg1994_mesnardo"`), `"atlas:PHI"` (the vortex
    /// method's load with the rivulet on the body at PHI degrees) or the path of a CSV with
    /// phi_deg, C_p and (optional) cf_sqrt_Re_D; the dict's `mean_load` says which was used.
    #[pyo3(signature = (U_mps, rain_mm_per_h, *, inclination_deg = 30.0, station_m = 100.0, mean_load = "vortex", threads = None))]
    #[allow(clippy::too_many_arguments)] // the Python keywords are its parameters
    #[allow(non_snake_case)]
    fn film_rule<'py>(
        &self,
        py: Python<'py>,
        U_mps: PyReadonlyArray1<'py, f64>,
        rain_mm_per_h: f64,
        inclination_deg: f64,
        station_m: f64,
        mean_load: &str,
        threads: Option<usize>,
    ) -> PyResult<Bound<'py, PyDict>> {
        let speeds = finite_values("U_mps", &U_mps, false)?;
        let (rain, load) = rain_and_load(rain_mm_per_h, inclination_deg, station_m, mean_load)?;
        let (supply, points) = compute(py, threads, || {
            film_rule(
                &self.inner,
                &rain,
                &load,
                &speeds,
                &stay_cable::film::SteadyParams::default(),
            )
        })?
        .py_err()?;
        let column =
            |f: &dyn Fn(&FilmRuleAt) -> f64| PyArray1::from_vec(py, points.iter().map(f).collect());
        let d = PyDict::new(py);
        d.set_item("mean_load", load.provenance())?;
        d.set_item("U_mps", column(&|p| p.film.speed))?;
        d.set_item("froude_number", column(&|p| p.film.froude))?;
        d.set_item(
            "upper_phi_deg",
            column(&|p| p.film.rivulet.map_or(f64::NAN, |r| r.angle.to_degrees())),
        )?;
        d.set_item(
            "upper_mass_kg_per_m",
            column(&|p| p.film.rivulet.map_or(0.0, |r| r.mass_per_length)),
        )?;
        d.set_item(
            "stability_index",
            column(&|p| p.stability_index.unwrap_or(f64::NAN)),
        )?;
        d.set_item(
            "steady",
            PyArray1::from_vec(py, points.iter().map(|p| p.film.steady).collect()),
        )?;
        d.set_item("film_thickness_m", supply.mean_thickness)?;
        d.set_item("water_kg_per_m", supply.water_per_length)?;
        Ok(d)
    }

    /// The rain's film on the moving section, both ways (`experiments::film_on_cable`): the
    /// section under the quasi-steady loads at the film's rivulet, the film under the relative
    /// wind's `mean_load` (named as for `film_rule`) and the section's acceleration, coupled
    /// every `coupling_interval_s`; `rivulet` = "film" (the coupled run) or "held" (the rivulet
    /// fixed at the steady film's angle). Started `initial` (X - X0, Y - Y0 in m) off the static
    /// equilibrium. Returns every interval's end as NumPy columns, the start's rivulet, the
    /// linear model's Lambda with it, the natural frequencies and how the run ended.
    #[pyo3(signature = (U_mps, rain_mm_per_h, *, duration_s = 60.0, coupling_interval_s = 0.005, rivulet = "film", inclination_deg = 30.0, station_m = 100.0, mean_load = "vortex", film_cells = 512, initial = (0.0, 0.01), threads = None))]
    #[allow(non_snake_case, clippy::too_many_arguments)]
    fn film_on_moving_cable<'py>(
        &self,
        py: Python<'py>,
        U_mps: f64,
        rain_mm_per_h: f64,
        duration_s: f64,
        coupling_interval_s: f64,
        rivulet: &str,
        inclination_deg: f64,
        station_m: f64,
        mean_load: &str,
        film_cells: usize,
        initial: (f64, f64),
        threads: Option<usize>,
    ) -> PyResult<Bound<'py, PyDict>> {
        let motion = match rivulet {
            "film" => RivuletMotion::Film,
            "held" => RivuletMotion::Held,
            _ => {
                return Err(invalid(
                    "rivulet",
                    format!("{rivulet:?}"),
                    "\"film\" or \"held\"",
                ));
            }
        };
        let (rain, load) = rain_and_load(rain_mm_per_h, inclination_deg, station_m, mean_load)?;
        let mut study = MovingCableStudy::new(U_mps, rain);
        study.duration = duration_s;
        study.coupling_interval = coupling_interval_s;
        study.rivulet = motion;
        study.initial_offset = [initial.0, initial.1];
        study.film.numerics.cells = film_cells;
        let run = compute(py, threads, || {
            film_on_moving_cable(&self.inner, &load, &study)
        })?
        .py_err()?;
        let column = |f: &dyn Fn(&CableFilmRecord) -> f64| {
            PyArray1::from_vec(py, run.records.iter().map(f).collect())
        };
        let d = PyDict::new(py);
        d.set_item("mean_load", load.provenance())?;
        d.set_item("time_s", column(&|r| r.time))?;
        d.set_item("X_minus_X0_m", column(&|r| r.displacement[0]))?;
        d.set_item("Y_minus_Y0_m", column(&|r| r.displacement[1]))?;
        d.set_item("rivulet_phi_deg", column(&|r| r.rivulet_angle.to_degrees()))?;
        d.set_item("rivulet_mass_kg_per_m", column(&|r| r.rivulet_mass))?;
        d.set_item("beta_deg", column(&|r| r.beta.to_degrees()))?;
        d.set_item("water_kg_per_m", column(&|r| r.water_per_length))?;
        d.set_item(
            "upper_rivulet_found",
            PyArray1::from_vec(py, run.records.iter().map(|r| r.rivulet_found).collect()),
        )?;
        let start = run.start_rivulet;
        d.set_item(
            "start_phi_deg",
            start.map_or(f64::NAN, |r| r.angle.to_degrees()),
        )?;
        d.set_item(
            "start_mass_kg_per_m",
            start.map_or(0.0, |r| r.mass_per_length),
        )?;
        d.set_item(
            "stability_index",
            run.linear_stability_index.unwrap_or(f64::NAN),
        )?;
        d.set_item("frequency_along_hz", run.natural_frequencies[0])?;
        d.set_item("frequency_across_hz", run.natural_frequencies[1])?;
        d.set_item("initial_water_kg_per_m", run.initial_water)?;
        let (end, end_time) = match run.end {
            RunEnd::Completed => ("completed", f64::NAN),
            RunEnd::NoRivuletAtStart => ("no_rivulet_at_start", f64::NAN),
            RunEnd::RivuletLost { time } => ("rivulet_lost", time),
        };
        d.set_item("run_end", end)?;
        d.set_item("rivulet_lost_at_s", end_time)?;
        Ok(d)
    }

    /// A coupled run from the static equilibrium at `U_mps` displaced by `initial` (X - X0 in m,
    /// Y - Y0 in m, phi - phi0 in rad): `forces` = "quasi_steady" (R_c = 0, steps of `step_s`)
    /// or "vortex" (the flow's own step).
    #[pyo3(signature = (U_mps, duration_s, *, forces = "quasi_steady", initial = (0.0, 0.01, 0.0), step_s = 0.001, threads = None))]
    #[allow(non_snake_case, clippy::too_many_arguments)]
    fn coupled_run<'py>(
        &self,
        py: Python<'py>,
        U_mps: f64,
        duration_s: f64,
        forces: &str,
        initial: (f64, f64, f64),
        step_s: f64,
        threads: Option<usize>,
    ) -> PyResult<Bound<'py, PyDict>> {
        if !matches!(forces, "quasi_steady" | "vortex") {
            return Err(invalid(
                "forces",
                format!("{forces:?}"),
                "\"quasi_steady\" or \"vortex\"",
            ));
        }
        let setup = match coupled_setup(&self.inner, U_mps).py_err()? {
            Ok(setup) => setup,
            Err(none) => return Err(raise("NoEquilibriumError", none.to_string(), None)),
        };
        let deviation = Deviation {
            x: initial.0,
            y: initial.1,
            phi: initial.2,
            ..Deviation::default()
        };
        let start = setup.displaced(&deviation);
        let params = self.inner.vortex().params;
        let trajectory = compute(py, threads, || {
            if forces == "vortex" {
                vortex_coupled_run(&self.inner, &setup, params, start, duration_s, |_| {})
            } else {
                quasi_steady_run(&self.inner, &setup, step_s, duration_s, start)
            }
        })?
        .py_err()?;
        let rest = [setup.rest.x, setup.rest.y, setup.phi0];
        let d = trajectory_dict(py, &trajectory, rest)?;
        d.set_item("phi0_deg", setup.phi0.to_degrees())?;
        Ok(d)
    }

    fn __reduce__<'py>(
        slf: &Bound<'py, Self>,
    ) -> PyResult<(Bound<'py, PyAny>, Bound<'py, PyTuple>)> {
        let py = slf.py();
        let me = slf.get();
        let coefficients = me
            .coefficients
            .clone()
            .map(|t| Py::new(py, t))
            .transpose()?;
        let phi0 = me.phi0.clone().map(|t| Py::new(py, t)).transpose()?;
        let rebuild = py.get_type::<Self>().getattr("_rebuild")?;
        let args = (
            Py::new(py, me.cable.clone())?,
            coefficients,
            phi0,
            me.fit.clone(),
            me.phi_star_deg,
        );
        Ok((rebuild, args.into_pyobject(py)?))
    }

    /// Rebuild a pickled scenario.
    #[staticmethod]
    fn _rebuild(
        cable: PyCableParams,
        coefficients: Option<PyCoefficientTable>,
        phi0: Option<PyPhi0Table>,
        fit: &str,
        phi_star_deg: f64,
    ) -> PyResult<Self> {
        Self::new(Some(cable), coefficients, phi0, fit, phi_star_deg)
    }

    fn __repr__(&self) -> String {
        format!(
            "Scenario(coefficients={:?}, phi0={:?}, fit={:?}, phi_star_deg={})",
            self.coefficients_source(),
            self.phi0_rule(),
            self.fit,
            self.phi_star_deg
        )
    }
}
