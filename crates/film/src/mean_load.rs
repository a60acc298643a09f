//! A mean surface load in coefficient form, and the loading it gives at any wind speed.
//!
//! The air's time-averaged load on a section, from a flow model or a measurement, is a table of
//! the pressure coefficient C_p(theta) = (p_a - p_inf) / q and the scaled laminar wall shear
//! c_f sqrt(Re_D)(theta), c_f = tau_a / q (positive towards increasing theta), with
//! q = 1/2 rho_a U^2 and Re_D = U D / nu_a. In this form a laminar boundary layer's table does
//! not depend on the speed or the diameter, so one table loads the film of any cable at any
//! speed:
//!
//! ```text
//!   p_a(theta) = q C_p(theta),   tau_a(theta) = q (c_f sqrt(Re_D))(theta) / sqrt(U D / nu_a).
//! ```
//!
//! The C_p of an inviscid separated-flow model (this project's vortex method) does not depend on
//! U either; a measured C_p belongs to its Reynolds number, which the table's provenance should
//! name. [`MeanLoad::loading`] fits the scaled table by a Fourier series ([`FourierLoading`]).

use serde::{Deserialize, Serialize};

use crate::error::{FilmError, Result, require_finite, require_positive};
use crate::loading::FourierLoading;

/// The air a load is scaled to: its density and kinematic viscosity.
#[derive(Debug, Clone, Copy, PartialEq, Serialize, Deserialize)]
pub struct Air {
    /// Density rho_a, kg/m^3.
    pub density: f64,
    /// Kinematic viscosity nu_a, m^2/s (the wall shear's Reynolds number).
    pub kinematic_viscosity: f64,
}

/// Kinematic viscosity of air at 20 degrees C, m^2/s.
pub const AIR_KINEMATIC_VISCOSITY: f64 = 1.5e-5;

impl Air {
    /// Air of density `density` (kg/m^3) at 20 degrees C (nu_a = 1.5e-5 m^2/s).
    pub fn with_density(density: f64) -> Self {
        Self {
            density,
            kinematic_viscosity: AIR_KINEMATIC_VISCOSITY,
        }
    }
}

/// A mean load table: C_p and c_f sqrt(Re_D) at angles round the section (module docs).
#[derive(Debug, Clone, PartialEq, Serialize, Deserialize)]
pub struct MeanLoad {
    angles: Vec<f64>,
    pressure_coefficient: Vec<f64>,
    scaled_wall_shear: Vec<f64>,
    provenance: String,
}

/// The columns of a mean-load CSV (`#` lines are provenance).
pub const MEAN_LOAD_COLUMNS: [&str; 3] = ["phi_deg", "C_p", "cf_sqrt_Re_D"];

impl MeanLoad {
    /// A table at `angles` (rad, the rivulet-angle convention) with C_p and c_f sqrt(Re_D) at
    /// each, and where it comes from.
    ///
    /// # Errors
    /// [`FilmError::ProfileLength`] for tables of different or zero length;
    /// [`FilmError::InvalidProfileValue`] for a value that is not finite.
    pub fn new(
        angles: Vec<f64>,
        pressure_coefficient: Vec<f64>,
        scaled_wall_shear: Vec<f64>,
        provenance: impl Into<String>,
    ) -> Result<Self> {
        for (what, values) in [
            ("mean load C_p", &pressure_coefficient),
            ("mean load cf sqrt(Re_D)", &scaled_wall_shear),
        ] {
            if values.len() != angles.len() || values.is_empty() {
                return Err(FilmError::ProfileLength {
                    what,
                    expected: "one value per angle, at least one angle",
                    found: values.len(),
                });
            }
            require_finite(what, values)?;
        }
        require_finite("mean load angles (rad)", &angles)?;
        Ok(Self {
            angles,
            pressure_coefficient,
            scaled_wall_shear,
            provenance: provenance.into(),
        })
    }

    /// Parse a CSV with the header columns [`MEAN_LOAD_COLUMNS`] (in any order, other columns
    /// ignored, angles in degrees); its `#` lines become the provenance. Without the
    /// `cf_sqrt_Re_D` column the table has no wall shear (a measured C_p alone), which its
    /// provenance then says.
    ///
    /// # Errors
    /// [`FilmError::MeanLoadColumn`] for a missing column; [`FilmError::MeanLoadCell`] for a cell
    /// that is not a number (1-based data row); then as [`MeanLoad::new`].
    pub fn from_csv(text: &str) -> Result<Self> {
        let provenance: Vec<&str> = text
            .lines()
            .filter_map(|l| l.strip_prefix('#'))
            .map(str::trim)
            .collect();
        let mut rows = text
            .lines()
            .filter(|l| !l.starts_with('#') && !l.trim().is_empty());
        let header: Vec<&str> = rows
            .next()
            .unwrap_or("")
            .split(',')
            .map(str::trim)
            .collect();
        let column = |name: &'static str| {
            header
                .iter()
                .position(|h| *h == name)
                .ok_or(FilmError::MeanLoadColumn { column: name })
        };
        // a table without a wall-shear column (a measured C_p) has no shear
        let shear_column = column("cf_sqrt_Re_D").ok();
        let index = [column("phi_deg")?, column("C_p")?];
        let mut columns: [Vec<f64>; 3] = Default::default();
        for (row, line) in rows.enumerate() {
            let cells: Vec<&str> = line.split(',').map(str::trim).collect();
            let read = |i: usize, name: &'static str| {
                let text = cells.get(i).copied().unwrap_or("");
                text.parse::<f64>().map_err(|_| FilmError::MeanLoadCell {
                    row: row + 1,
                    column: name,
                    text: text.to_owned(),
                })
            };
            for ((&i, values), name) in index.iter().zip(&mut columns).zip(MEAN_LOAD_COLUMNS) {
                values.push(read(i, name)?);
            }
            columns[2].push(match shear_column {
                Some(i) => read(i, MEAN_LOAD_COLUMNS[2])?,
                None => 0.0,
            });
        }
        let [degrees, pressure, shear] = columns;
        let angles = degrees.iter().map(|d| d.to_radians()).collect();
        let mut provenance = provenance.join(" ");
        if shear_column.is_none() {
            provenance.push_str(" [no cf_sqrt_Re_D column: no wall shear]");
        }
        Self::new(angles, pressure, shear, provenance.trim_start())
    }

    /// The angles, rad.
    pub fn angles(&self) -> &[f64] {
        &self.angles
    }

    /// C_p at each angle.
    pub fn pressure_coefficient(&self) -> &[f64] {
        &self.pressure_coefficient
    }

    /// c_f sqrt(Re_D) at each angle.
    pub fn scaled_wall_shear(&self) -> &[f64] {
        &self.scaled_wall_shear
    }

    /// Where the table comes from.
    pub fn provenance(&self) -> &str {
        &self.provenance
    }

    /// The loading at wind speed `speed` (m/s) on a section of diameter `diameter` (m) in `air`,
    /// fitted by `harmonics` Fourier harmonics; the wall shear only `with_shear`.
    ///
    /// # Errors
    /// [`FilmError::InvalidParameter`] for a speed, diameter, density or viscosity that is not
    /// finite and > 0; as [`FourierLoading::fit`] for too few angles.
    pub fn loading(
        &self,
        speed: f64,
        diameter: f64,
        air: Air,
        harmonics: usize,
        with_shear: bool,
    ) -> Result<FourierLoading> {
        require_positive(&[
            ("wind speed (m/s)", speed),
            ("diameter (m)", diameter),
            ("air density (kg/m^3)", air.density),
            ("air kinematic viscosity (m^2/s)", air.kinematic_viscosity),
        ])?;
        let reynolds = speed * diameter / air.kinematic_viscosity;
        let skin_friction: Vec<f64> = self
            .scaled_wall_shear
            .iter()
            .map(|s| s / reynolds.sqrt())
            .collect();
        let dynamic_pressure = 0.5 * air.density * speed * speed;
        FourierLoading::fit(
            &self.angles,
            &self.pressure_coefficient,
            with_shear.then_some(&skin_friction[..]),
            dynamic_pressure,
            harmonics,
        )
    }
}
