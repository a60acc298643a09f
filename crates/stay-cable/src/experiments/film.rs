//! The water film the rain puts on the cable, under the air's mean load from the vortex method:
//! where its rivulets gather and how much water they hold, against the wind speed.
//!
//! One fixed-body run of the scenario's plain section at the paper's wind speed gives the mean
//! surface pressure C_p(phi) and the laminar wall shear c_f sqrt(Re_D)(phi) with their intervals
//! (`vortex2d::pressure`, `vortex2d::boundary_layer`). At each wind speed U they load the film as
//! p_a = q C_p (the inviscid model's C_p does not depend on U) and tau_a = q c_f sqrt(Re_D) /
//! sqrt(U D / nu_air), q = 1/2 rho_a U^2, fitted by Fourier series (`film::FourierLoading`). The
//! film starts uniform with the water of the rain supply (`film::supply`: the Nusselt drainage
//! film of a rain intensity at a station of the inclined cable) and runs to its steady state;
//! its rivulets are read off the profile (`film::rivulets`).

use film::{
    FilmParams, FilmSolver, FilmState, FourierLoading, NumericsParams, RainSupply, Rivulet,
};
use rayon::prelude::*;
use vortex2d::pressure::{SurfacePressure, fixed_body_with_pressure};
use vortex2d::{Averaging, Flow};

use crate::error::{Result, StayCableError};
use crate::experiments::vortex::PAPER_WIND_SPEED;
use crate::scenario::Scenario;

/// Kinematic viscosity of air at 20 degrees C, m^2/s (the wall shear's Reynolds number).
pub const AIR_KINEMATIC_VISCOSITY: f64 = 1.5e-5;

/// What to compute.
#[derive(Debug, Clone, PartialEq)]
pub struct FilmStudy {
    /// Wind speeds, m/s.
    pub speeds: Vec<f64>,
    /// The rain and the section's place on the cable.
    pub rain: RainSupply,
    /// The vortex run that gives the mean load.
    pub averaging: Averaging,
    /// Angles of the mean load round the section.
    pub load_points: usize,
    /// Fourier harmonics of the fitted load.
    pub harmonics: usize,
    /// The film's numerics (cells, precursor, steps).
    pub numerics: NumericsParams,
    /// The relative rate of change below which a film is steady, 1/s.
    pub steady_tolerance: f64,
    /// The longest film time run before giving up on a steady state, s.
    pub max_time: f64,
}

impl FilmStudy {
    /// Rain of `intensity_mm_per_hour` at `station_m` along a cable inclined at
    /// `inclination_rad`, at `speeds` m/s, with the given vortex averaging and 256 film cells.
    ///
    /// # Errors
    /// [`StayCableError::Film`] for a bad rain, inclination or station.
    pub fn new(
        speeds: Vec<f64>,
        intensity_mm_per_hour: f64,
        inclination_rad: f64,
        station_m: f64,
        averaging: Averaging,
    ) -> Result<Self> {
        let rain = RainSupply::new(intensity_mm_per_hour, inclination_rad, station_m)?;
        Ok(Self {
            speeds,
            rain,
            averaging,
            load_points: 72,
            harmonics: 12,
            numerics: NumericsParams::default(),
            steady_tolerance: 1e-4,
            max_time: 1200.0,
        })
    }
}

/// The film at one wind speed.
#[derive(Debug, Clone, PartialEq)]
pub struct FilmAtSpeed {
    /// Wind speed, m/s.
    pub speed: f64,
    /// The Froude number rho_a U^2 / (rho_w g_n R), g_n the in-plane gravity.
    pub froude: f64,
    /// The steady (or last) film.
    pub state: FilmState,
    /// Whether it reached the steady tolerance within the longest time.
    pub steady: bool,
    /// Its rivulets (peaks at least twice their base).
    pub rivulets: Vec<Rivulet>,
}

/// Whether a rivulet stands on the upper side of the section (0 < phi < 180 degrees).
pub fn is_upper(rivulet: &Rivulet) -> bool {
    rivulet.angle > 0.0 && rivulet.angle < std::f64::consts::PI
}

impl FilmAtSpeed {
    /// The rivulet on the upper side (0 < phi < 180 degrees) holding the most water, if any.
    pub fn upper_rivulet(&self) -> Option<&Rivulet> {
        self.rivulets
            .iter()
            .filter(|r| is_upper(r))
            .max_by(|a, b| a.mass_per_length.total_cmp(&b.mass_per_length))
    }
}

/// The study's result.
#[derive(Debug, Clone, PartialEq)]
pub struct FilmStudyResult {
    /// The mean load of the vortex run (C_p and c_f sqrt(Re_D) with intervals).
    pub load: SurfacePressure,
    /// The wind speed of the vortex run, m/s.
    pub load_speed: f64,
    /// The water the rain supplies to the section.
    pub supply: film::FilmSupply,
    /// The film's water and section.
    pub water: FilmParams,
    /// One film per wind speed, in the order asked.
    pub films: Vec<FilmAtSpeed>,
}

/// A mean load of the vortex method scaled to a wind speed (module docs).
#[derive(Debug, Clone, Copy, PartialEq)]
pub struct MeanLoadAt {
    /// Wind speed U, m/s.
    pub speed: f64,
    /// Section diameter D, m (the shear's Reynolds number U D / nu_air).
    pub diameter: f64,
    /// Air density, kg/m^3.
    pub air_density: f64,
    /// Fourier harmonics of the fit.
    pub harmonics: usize,
    /// Whether the wall shear loads the film too (else the pressure alone).
    pub with_shear: bool,
}

impl MeanLoadAt {
    /// The loading of `load` at this speed: p_a = q C_p, tau_a = q c_f sqrt(Re_D) / sqrt(Re_D).
    ///
    /// # Errors
    /// [`StayCableError::Film`] as `film::FourierLoading::fit`.
    pub fn loading(&self, load: &SurfacePressure) -> Result<FourierLoading> {
        let q = 0.5 * self.air_density * self.speed * self.speed;
        let reynolds = self.speed * self.diameter / AIR_KINEMATIC_VISCOSITY;
        let cp: Vec<f64> = load.pressure.iter().map(|m| m.mean).collect();
        let cf: Vec<f64> = load
            .wall_shear
            .iter()
            .map(|m| m.mean / reynolds.sqrt())
            .collect();
        let shear = self.with_shear.then_some(&cf[..]);
        Ok(FourierLoading::fit(
            &load.angles,
            &cp,
            shear,
            q,
            self.harmonics,
        )?)
    }
}

/// Run the study on the scenario's plain section (its radius and air density; the inclination
/// is the rain supply's).
///
/// # Errors
/// The vortex run's errors, [`StayCableError::Film`] for the film's, and
/// [`StayCableError::InvalidParameter`] for a speed that is not positive.
pub fn film_against_speed(scenario: &Scenario, study: &FilmStudy) -> Result<FilmStudyResult> {
    if let Some(&bad) = study.speeds.iter().find(|u| !(u.is_finite() && **u > 0.0)) {
        return Err(StayCableError::InvalidParameter {
            name: "film study wind speed (m/s)",
            value: bad,
            requirement: "finite and > 0",
        });
    }
    let cable = scenario.cable();
    let radius = cable.radius();
    let density = cable.air_density;
    let params = scenario.vortex().params.with_plain_cylinder();
    let (_, load) = fixed_body_with_pressure(
        scenario.plain_body()?,
        params,
        Flow::new(density, PAPER_WIND_SPEED),
        study.averaging,
        study.load_points,
    )?;
    let water = FilmParams {
        radius,
        ..FilmParams::default()
    }
    .inclined(study.rain.inclination);
    let supply = study.rain.film(&water)?;
    let films = study
        .speeds
        .par_iter()
        .map(|&speed| {
            let air = MeanLoadAt {
                speed,
                diameter: 2.0 * radius,
                air_density: density,
                harmonics: study.harmonics,
                with_shear: true,
            };
            let loading = air.loading(&load)?;
            let solver = FilmSolver::new(water, study.numerics, &loading)?;
            let start = solver.uniform(supply.mean_thickness.max(study.numerics.precursor))?;
            let (state, steady) =
                solver.run_to_steady(start, study.steady_tolerance, study.max_time)?;
            let rivulets = film::rivulets(&state, water.water_density, radius, 2.0);
            Ok(FilmAtSpeed {
                speed,
                froude: density * speed * speed / (water.water_density * water.gravity * radius),
                state,
                steady,
                rivulets,
            })
        })
        .collect::<Result<Vec<_>>>()?;
    Ok(FilmStudyResult {
        load,
        load_speed: PAPER_WIND_SPEED,
        supply,
        water,
        films,
    })
}
