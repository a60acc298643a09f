//! The strip model of whole cables from an inventory file: `assess_strips(scenario, path, U_mps)`.

use numpy::{PyArray1, PyArray2, PyReadonlyArray1};
use pyo3::prelude::*;
use pyo3::types::PyDict;
use rayon::prelude::*;
use stay_cable::StayCableError;
use stay_cable::assess::inventory::{read_csv, read_toml};
use stay_cable::assess::{AssessParams, StripParams, WindProfile, assess_cable_strips};

use crate::arrays::{compute, finite_values};
use crate::errors::{IntoPy, invalid, raise};
use crate::scenario::PyScenario;

/// Every cable of the inventory at `path` (CSV or TOML, by extension, as `stay-cable assess`
/// reads it; an assumed rivulet mass per cable) assessed as a whole cable from `strips` strips at
/// the free-stream speeds `U_mps` (m/s, at `reference_height_m`), with the scenario's coefficient
/// set: one dict per cable with `cable`, `modes`, `U_mps`, `strip_Lambda` (speeds x modes:
/// Re(lambda) / omega_x,n of the largest eigenvalue each mode leads), `growth_rate_per_s`,
/// `leading_mode`, `leading_rivulet_share`, `wet_fraction` and `required_damping_ratio` (inf where
/// cable damping cannot reach it). `wind_profile`: `"uniform"`, `"power:A"` or `"log:Z0"` (Z0 in
/// m) over a lower anchorage at `deck_height_m`.
#[pyfunction]
#[pyo3(signature = (scenario, path, U_mps, *, strips = 40, wind_profile = "uniform", reference_height_m = 10.0, deck_height_m = 10.0, threads = None))]
#[allow(clippy::too_many_arguments)] // the Python keywords are its parameters
#[allow(non_snake_case)]
pub(crate) fn assess_strips<'py>(
    py: Python<'py>,
    scenario: &PyScenario,
    path: &str,
    U_mps: PyReadonlyArray1<'py, f64>,
    strips: usize,
    wind_profile: &str,
    reference_height_m: f64,
    deck_height_m: f64,
    threads: Option<usize>,
) -> PyResult<Vec<Bound<'py, PyDict>>> {
    let speeds = finite_values("U_mps", &U_mps, false)?;
    let profile: WindProfile = wind_profile.parse().py_err()?;
    let text = std::fs::read_to_string(path).map_err(|source| {
        raise(
            "DataFileError",
            format!("cannot read the cable inventory {path}: {source}"),
            None,
        )
    })?;
    let entries = if path.ends_with(".toml") {
        read_toml(&text)
    } else {
        read_csv(&text)
    }
    .py_err()?;
    let params = AssessParams::default().with_wind_speeds(speeds);
    let strip = StripParams::default().with_strips(strips).with_profile(
        profile,
        reference_height_m,
        deck_height_m,
    );
    let assessments = compute(py, threads, || {
        entries
            .par_iter()
            .map(|e| assess_cable_strips(&scenario.inner, &e.cable, &params, &strip))
            .collect::<Result<Vec<_>, StayCableError>>()
    })?
    .py_err()?;
    assessments
        .iter()
        .map(|a| {
            let d = PyDict::new(py);
            let column = |f: &dyn Fn(&stay_cable::assess::StripSpeed) -> f64| {
                PyArray1::from_vec(py, a.speeds.iter().map(f).collect())
            };
            let lambda: Vec<Vec<f64>> = a.speeds.iter().map(|s| s.mode_indices.clone()).collect();
            d.set_item("cable", &a.cable)?;
            d.set_item("modes", a.modes.clone())?;
            d.set_item("U_mps", column(&|s| s.wind_speed))?;
            d.set_item(
                "strip_Lambda",
                PyArray2::from_vec2(py, &lambda)
                    .map_err(|e| invalid("strip_Lambda", e, "a table"))?,
            )?;
            d.set_item("growth_rate_per_s", column(&|s| s.growth_rate))?;
            d.set_item("leading_mode", column(&|s| f64::from(s.leading_mode.0)))?;
            d.set_item(
                "leading_rivulet_share",
                column(&|s| s.leading_rivulet_share),
            )?;
            d.set_item("wet_fraction", column(&|s| s.wet_fraction))?;
            d.set_item(
                "required_damping_ratio",
                column(&|s| s.required_damping.ratio()),
            )?;
            Ok(d)
        })
        .collect()
}
