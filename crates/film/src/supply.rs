//! The water a cable section holds, from the rain: the axial (Nusselt) drainage film.
//!
//! The two-dimensional film of this crate conserves its water, so the water is an input. It comes
//! from the rain the cable catches above the section and carries down along its axis.
//!
//! **Catch.** A cable of diameter D inclined at alpha to the horizontal, in rain of intensity I
//! (the volume reaching unit horizontal area per unit time; I in mm/h is I / 3.6e6 m/s) falling
//! vertically, intercepts the rain crossing its horizontal projection, D cos(alpha) per unit
//! length of cable:
//!
//! ```text
//!   q_c = I D cos(alpha)                     (m^3/s per m of cable)
//! ```
//!
//! **Drainage.** In steady rain, with nothing dripping off, all the water caught between the upper
//! anchorage and the station s (arc length along the cable from its upper end) flows down past s:
//! Q(s) = q_c s. Gravity's axial component g sin(alpha) drives it against viscosity; a film of
//! thickness h << D on the wall, free of shear at its surface, flows with the half-parabola
//! u(y) = (g sin(alpha) / nu) (h y - y^2 / 2) and carries g sin(alpha) h^3 / (3 nu) per unit width
//! (Nusselt's film on an inclined plane; the wall's curvature across the thin film is neglected).
//! Spread evenly round the perimeter pi D it carries Q when
//!
//! ```text
//!   h = (3 nu Q / (pi D g sin(alpha)))^(1/3),   water per length m_w = rho_w pi D h,
//! ```
//!
//! so h does not depend on D (both the catch and the perimeter scale with it) and grows as
//! (I s)^(1/3). The formula assumes a smooth laminar film. The film's Reynolds number
//! 4 Q / (pi D nu) (four times the flux per unit width over nu) is reported so that its use can be
//! judged: 10 mm/h on the 100 m above a section of a cable at 30 degrees gives about 300, where
//! falling films are wavy and their mean thickness departs from Nusselt's by a fraction that this
//! crate does not model.
//!
//! **Limits, stated.** Rain falls vertically (wind-driven rain, also caught on the windward face,
//! adds to q_c); none drips off the underside or is blown off (both remove water, so m_w is an
//! upper bound in those respects); the film is uniform round the section while it drains (a
//! rivulet of thickness H carries more water per unit volume than the film, H^2 against h^2, so
//! once the water gathers the section holds less than m_w); the air's axial shear is left out
//! (the wind's component along an inclined cable drags the film too); the flow is steady (the
//! time to reach the station, s / u_mean, is minutes on a long cable). m_w is the water the
//! section's two-dimensional film starts from ([`FilmSupply::mean_thickness`] as the uniform h0).

use serde::{Deserialize, Serialize};

use crate::error::{FilmError, Result, require_positive};
use crate::params::{FilmParams, STANDARD_GRAVITY};

/// Millimetres per metre times seconds per hour: I [mm/h] / 3.6e6 = I [m/s].
const MM_PER_HOUR: f64 = 3.6e6;

/// The rain on a cable and where the section is along it, SI.
#[derive(Debug, Clone, Copy, PartialEq, Serialize, Deserialize)]
pub struct RainSupply {
    /// Rain intensity I, m/s (volume per unit horizontal area and time).
    pub intensity: f64,
    /// The cable's inclination to the horizontal alpha, rad (0 < alpha < pi/2).
    pub inclination: f64,
    /// Arc length from the cable's upper end to the section, m (>= 0).
    pub station: f64,
}

/// An intensity in mm/h, refused as given when negative or not finite.
fn check_intensity_mm_per_hour(value: f64) -> Result<()> {
    if value.is_finite() && value >= 0.0 {
        Ok(())
    } else {
        Err(FilmError::InvalidParameter {
            name: "rain intensity (mm/h)",
            value,
            expected: "finite and >= 0",
        })
    }
}

/// What the rain supplies to a section.
#[derive(Debug, Clone, Copy, PartialEq, Serialize, Deserialize)]
pub struct FilmSupply {
    /// Rain caught per unit length of cable, q_c, m^3/s per m.
    pub caught_per_length: f64,
    /// Water draining down the cable past the section, Q, m^3/s.
    pub axial_flux: f64,
    /// Thickness of the uniform Nusselt film carrying Q, h, m.
    pub mean_thickness: f64,
    /// Water per unit length of cable, rho_w pi D h, kg/m.
    pub water_per_length: f64,
    /// The film's Reynolds number 4 Q / (pi D nu).
    pub film_reynolds_number: f64,
}

impl RainSupply {
    /// Rain of `intensity_mm_per_hour` (mm/h, the unit rain gauges report) on a cable inclined
    /// at `inclination_rad`, at `station_m` metres along it from its upper end.
    ///
    /// # Errors
    /// [`FilmError::InvalidParameter`] for an intensity or a station that is negative or not
    /// finite, or an inclination outside (0, pi/2): a horizontal cable has no axial drainage, a
    /// vertical one no section film.
    ///
    /// A refusal names the value in the unit it was given: the intensity in mm/h.
    pub fn new(intensity_mm_per_hour: f64, inclination_rad: f64, station_m: f64) -> Result<Self> {
        check_intensity_mm_per_hour(intensity_mm_per_hour)?;
        let supply = Self {
            intensity: intensity_mm_per_hour / MM_PER_HOUR,
            inclination: inclination_rad,
            station: station_m,
        };
        supply.validate()?;
        Ok(supply)
    }

    /// [`RainSupply::new`] with the inclination in degrees (0 < alpha < 90), the units of a
    /// cable's drawings and of the Python package; a refusal names the intensity in mm/h and the
    /// inclination in degrees, as given.
    ///
    /// # Errors
    /// As [`RainSupply::new`].
    pub fn with_inclination_deg(
        intensity_mm_per_hour: f64,
        inclination_deg: f64,
        station_m: f64,
    ) -> Result<Self> {
        if !(inclination_deg.is_finite() && inclination_deg > 0.0 && inclination_deg < 90.0) {
            return Err(FilmError::InvalidParameter {
                name: "cable inclination (deg)",
                value: inclination_deg,
                expected: "between 0 and 90, exclusive",
            });
        }
        Self::new(
            intensity_mm_per_hour,
            inclination_deg.to_radians(),
            station_m,
        )
    }

    /// Check every value (see [`RainSupply::new`]).
    ///
    /// # Errors
    /// [`FilmError::InvalidParameter`] naming the first bad value.
    pub fn validate(&self) -> Result<()> {
        for (name, value) in [
            ("rain intensity (m/s)", self.intensity),
            ("station along the cable (m)", self.station),
        ] {
            if !(value.is_finite() && value >= 0.0) {
                return Err(FilmError::InvalidParameter {
                    name,
                    value,
                    expected: "finite and >= 0",
                });
            }
        }
        let alpha = self.inclination;
        if !(alpha.is_finite() && alpha > 0.0 && alpha < std::f64::consts::FRAC_PI_2) {
            return Err(FilmError::InvalidParameter {
                name: "cable inclination (rad)",
                value: alpha,
                expected: "between 0 and pi/2, exclusive",
            });
        }
        Ok(())
    }

    /// The rain intensity in mm/h.
    ///
    /// (The struct's own fields are SI: [`RainSupply::validate`] names them in m/s and rad.)
    pub fn intensity_mm_per_hour(&self) -> f64 {
        self.intensity * MM_PER_HOUR
    }

    /// The Nusselt film at the section of `water` (its radius is the cable's, its density and
    /// viscosity the water's; the axial drainage uses standard gravity times sin(alpha)).
    ///
    /// # Errors
    /// [`FilmError::InvalidParameter`] for bad supply or water parameters.
    pub fn film(&self, water: &FilmParams) -> Result<FilmSupply> {
        self.validate()?;
        require_positive(&[
            ("radius (m)", water.radius),
            ("water_density (kg/m^3)", water.water_density),
            ("viscosity (Pa s)", water.viscosity),
        ])?;
        let diameter = 2.0 * water.radius;
        let perimeter = std::f64::consts::PI * diameter;
        let kinematic = water.viscosity / water.water_density;
        let caught = self.intensity * diameter * self.inclination.cos();
        let flux = caught * self.station;
        let axial_gravity = STANDARD_GRAVITY * self.inclination.sin();
        let thickness = (3.0 * kinematic * flux / (perimeter * axial_gravity)).cbrt();
        Ok(FilmSupply {
            caught_per_length: caught,
            axial_flux: flux,
            mean_thickness: thickness,
            water_per_length: water.water_density * perimeter * thickness,
            film_reynolds_number: 4.0 * flux / (perimeter * kinematic),
        })
    }
}
