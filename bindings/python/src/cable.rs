//! `CableParams`: the section model's parameters (Section 2 of the paper; SI units), validated
//! when made, immutable, picklable.

use pyo3::prelude::*;
use pyo3::types::{PyDict, PyTuple};
use stay_cable::CableParams;

use crate::errors::IntoPy;

/// Parameters of the cable section and rivulet, SI units (defaults: the paper's lightly damped
/// cable of Section 3).
#[pyclass(
    frozen,
    eq,
    from_py_object,
    module = "stay_cable._stay_cable",
    name = "CableParams"
)]
#[derive(Clone, PartialEq)]
pub struct PyCableParams {
    pub(crate) inner: CableParams,
}

const FIELDS: [&str; 11] = [
    "diameter",
    "mass",
    "rivulet_mass",
    "air_density",
    "stiffness_x",
    "frequency_ratio",
    "damping_x",
    "damping_y",
    "damping_rivulet",
    "gravity",
    "omega_override",
];

impl PyCableParams {
    pub(crate) fn checked(inner: CableParams) -> PyResult<Self> {
        inner.validate().py_err()?;
        Ok(Self { inner })
    }
}

#[pymethods]
impl PyCableParams {
    #[new]
    #[pyo3(signature = (
        diameter = None, mass = None, rivulet_mass = None, air_density = None,
        stiffness_x = None, frequency_ratio = None, damping_x = None, damping_y = None,
        damping_rivulet = None, gravity = None, omega_override = None
    ))]
    #[allow(clippy::too_many_arguments)]
    fn new(
        diameter: Option<f64>,
        mass: Option<f64>,
        rivulet_mass: Option<f64>,
        air_density: Option<f64>,
        stiffness_x: Option<f64>,
        frequency_ratio: Option<f64>,
        damping_x: Option<f64>,
        damping_y: Option<f64>,
        damping_rivulet: Option<f64>,
        gravity: Option<f64>,
        omega_override: Option<f64>,
    ) -> PyResult<Self> {
        let given = [
            diameter,
            mass,
            rivulet_mass,
            air_density,
            stiffness_x,
            frequency_ratio,
            damping_x,
            damping_y,
            damping_rivulet,
            gravity,
        ];
        let mut p = CableParams::light().with_omega_override(omega_override);
        for (name, value) in FIELDS.iter().zip(given) {
            if let Some(value) = value {
                p = with_field(p, name, value)?;
            }
        }
        Self::checked(p)
    }

    /// Section 3, light damping (0.15 % of critical; Figs 5-13).
    #[staticmethod]
    fn light() -> Self {
        Self {
            inner: CableParams::light(),
        }
    }

    /// Section 3, heavy damping (Figs 14, 15, 24, 25).
    #[staticmethod]
    fn heavy() -> Self {
        Self {
            inner: CableParams::heavy(),
        }
    }

    /// Cable diameter D, m.
    #[getter]
    fn diameter(&self) -> f64 {
        self.inner.diameter
    }
    /// Cable mass per unit length m, kg/m.
    #[getter]
    fn mass(&self) -> f64 {
        self.inner.mass
    }
    /// Rivulet mass per unit length m_r, kg/m.
    #[getter]
    fn rivulet_mass(&self) -> f64 {
        self.inner.rivulet_mass
    }
    /// Air density rho_a, kg/m^3.
    #[getter]
    fn air_density(&self) -> f64 {
        self.inner.air_density
    }
    /// Horizontal stiffness per unit length k_x, N/m^2.
    #[getter]
    fn stiffness_x(&self) -> f64 {
        self.inner.stiffness_x
    }
    /// Frequency ratio gamma = sqrt(k_y / k_x).
    #[getter]
    fn frequency_ratio(&self) -> f64 {
        self.inner.frequency_ratio
    }
    /// Horizontal damping c_x, N s/m^2.
    #[getter]
    fn damping_x(&self) -> f64 {
        self.inner.damping_x
    }
    /// Vertical damping c_y, N s/m^2.
    #[getter]
    fn damping_y(&self) -> f64 {
        self.inner.damping_y
    }
    /// Rivulet friction c_phi of eq. (26), N s/m.
    #[getter]
    fn damping_rivulet(&self) -> f64 {
        self.inner.damping_rivulet
    }
    /// Gravitational acceleration g, m/s^2.
    #[getter]
    fn gravity(&self) -> f64 {
        self.inner.gravity
    }
    /// omega replacing sqrt(k_x / (m + m_r)), rad/s, or None.
    #[getter]
    fn omega_override(&self) -> Option<f64> {
        self.inner.omega_override
    }
    /// The natural frequency omega used to scale time, rad/s.
    #[getter]
    fn omega(&self) -> f64 {
        self.inner.omega()
    }
    /// The radius R = D/2, m.
    #[getter]
    fn radius(&self) -> f64 {
        self.inner.radius()
    }

    /// Every field as a dict (the constructor's keywords).
    fn to_dict<'py>(&self, py: Python<'py>) -> PyResult<Bound<'py, PyDict>> {
        let dict = PyDict::new(py);
        for (name, value) in FIELDS.iter().zip(self.values()) {
            dict.set_item(name, value)?;
        }
        dict.set_item("omega_override", self.inner.omega_override)?;
        Ok(dict)
    }

    /// A copy with some fields changed, validated.
    #[pyo3(signature = (**changes))]
    fn replace(&self, changes: Option<&Bound<'_, PyDict>>) -> PyResult<Self> {
        let mut p = self.inner;
        if let Some(changes) = changes {
            for (key, value) in changes.iter() {
                let key: String = key.extract()?;
                if key == "omega_override" {
                    p = p.with_omega_override(value.extract()?);
                    continue;
                }
                p = with_field(p, &key, value.extract()?)?;
            }
        }
        Self::checked(p)
    }

    fn __reduce__<'py>(
        slf: &Bound<'py, Self>,
    ) -> PyResult<(Bound<'py, PyAny>, Bound<'py, PyTuple>)> {
        let me = slf.get();
        let mut args: Vec<Bound<'py, PyAny>> = Vec::new();
        for v in me.values() {
            args.push(v.into_pyobject(slf.py())?.into_any());
        }
        args.push(me.inner.omega_override.into_pyobject(slf.py())?.into_any());
        Ok((slf.get_type().into_any(), PyTuple::new(slf.py(), args)?))
    }

    fn __repr__(&self) -> String {
        let fields: Vec<String> = FIELDS
            .iter()
            .zip(self.values())
            .map(|(n, v)| format!("{n}={v:?}"))
            .collect();
        format!(
            "CableParams({}, omega_override={:?})",
            fields.join(", "),
            self.inner.omega_override
        )
    }
}

impl PyCableParams {
    /// The ten float fields, in [`FIELDS`] order.
    fn values(&self) -> [f64; 10] {
        let p = &self.inner;
        [
            p.diameter,
            p.mass,
            p.rivulet_mass,
            p.air_density,
            p.stiffness_x,
            p.frequency_ratio,
            p.damping_x,
            p.damping_y,
            p.damping_rivulet,
            p.gravity,
        ]
    }
}

/// `p` with the float field `name` set to `value`.
fn with_field(p: CableParams, name: &str, value: f64) -> PyResult<CableParams> {
    Ok(match name {
        "diameter" => p.with_diameter(value),
        "mass" => p.with_mass(value),
        "rivulet_mass" => p.with_rivulet_mass(value),
        "air_density" => p.with_air_density(value),
        "stiffness_x" => p.with_stiffness_x(value),
        "frequency_ratio" => p.with_frequency_ratio(value),
        "damping_x" => p.with_damping_x(value),
        "damping_y" => p.with_damping_y(value),
        "damping_rivulet" => p.with_damping_rivulet(value),
        "gravity" => p.with_gravity(value),
        _ => {
            return Err(crate::errors::invalid(
                "field",
                format!("{name:?}"),
                &format!("one of {}", FIELDS.join(", ")),
            ));
        }
    })
}
