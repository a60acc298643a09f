//! The film's rivulet height fed back into the body: the self-consistent rivulet's map
//! phi'(phi) ([`super::rivulet_fixed_point`]) under the load of a body whose rivulet has the
//! film's own height, not the default set's h_r = 0.2 R (docs/film.md, "The film's height fed
//! back").
//!
//! At a body angle phi and wind speed U:
//!
//! 1. the steady film under the load atlas at phi (the body's rivulet h_r = 0.2 R of the map
//!    (41)) forms its upper rivulet at phi'_0 with peak height h_f above its base film;
//! 2. the vortex method runs the body with its rivulet at phi and height h_f / R, averaging its
//!    surface pressure and Thwaites wall shear as the atlas does (72 points, every 4th step);
//! 3. the film under that load forms its upper rivulet at phi'_1.
//!
//! If |phi'_1 - phi| stays within one film cell where |phi'_0 - phi| did, the atlas body's
//! height does not decide the held range at phi. The flow is run at the atlas's wind speed (the
//! coefficients are those of one Reynolds number, as the default set's), the film at U.

use film::{Air, FilmParams, Rivulet, SteadyParams, films_against_speed};
use rayon::prelude::*;
use vortex2d::pressure::surface_angles;
use vortex2d::statistics::MeanEstimate;

use super::default_set::{ATLAS_POINTS, ATLAS_STRIDE};
use super::film::mean_load_of;
use super::film_load::atlas_load;
use super::rivulet_fixed_point::LOAD_HARMONICS;
use super::vortex::{Averaging, FixedBody, PAPER_WIND_SPEED, fixed_body_run_with_pressure};
use crate::error::{Result, StayCableError, require_finite_positive};
use crate::scenario::Scenario;
use film::RainSupply;

/// What to compute.
#[derive(Debug, Clone, PartialEq)]
pub struct HeightFeedbackStudy {
    /// The film's wind speed U, m/s.
    pub speed: f64,
    /// The rain and the section's place on the cable.
    pub rain: RainSupply,
    /// The body angles phi, degrees (each one the load atlas holds).
    pub body_angles_deg: Vec<f64>,
    /// The vortex runs' start-up and averaging (the atlas's: 0.5 s and 7 s).
    pub averaging: Averaging,
    /// How each steady film is computed (the self-consistent rivulet's: 24 harmonics).
    pub steady: SteadyParams,
}

impl HeightFeedbackStudy {
    /// `rain` at `speed` m/s at the body angles `body_angles_deg`, the atlas's averaging and the
    /// self-consistent rivulet's films.
    pub fn new(speed: f64, rain: RainSupply, body_angles_deg: Vec<f64>) -> Self {
        Self {
            speed,
            rain,
            body_angles_deg,
            averaging: Averaging {
                transient: 0.5,
                average: 7.0,
            },
            steady: SteadyParams {
                harmonics: LOAD_HARMONICS,
                ..SteadyParams::default()
            },
        }
    }
}

/// The film at one body angle under the atlas body's load and under its own height's.
#[derive(Debug, Clone, PartialEq)]
pub struct HeightFeedbackPoint {
    /// The body's rivulet angle phi, degrees.
    pub body_angle_deg: f64,
    /// The film's upper rivulet under the atlas's load (h_r = 0.2 R); `None` where it forms none.
    pub atlas_film: Option<Rivulet>,
    /// The height of that rivulet above its base film over the radius, h_f / R: the body's
    /// rivulet height of the second flow.
    pub film_height_over_radius: Option<f64>,
    /// The film's upper rivulet under the load of the body with the film's height.
    pub own_height_film: Option<Rivulet>,
    /// C_m of the body with the film's height (the atlas body's is the default set's).
    pub own_height_moment: Option<MeanEstimate>,
}

/// Run `study` on the scenario's section (its radius, air and vortex parameters; the rivulet's
/// height of the second flow is the film's).
///
/// # Errors
/// [`StayCableError::InvalidParameter`] for a speed that is not finite and > 0 or no angle;
/// [`StayCableError::UnknownAtlasAngle`]; the vortex method's, the map's and the film's errors.
pub fn rivulet_height_feedback(
    scenario: &Scenario,
    study: &HeightFeedbackStudy,
) -> Result<Vec<HeightFeedbackPoint>> {
    require_finite_positive(&[("wind speed (m/s)", study.speed)])?;
    if study.body_angles_deg.is_empty() {
        return Err(StayCableError::InvalidParameter {
            name: "number of body angles",
            value: 0.0,
            requirement: "at least 1",
        });
    }
    let cable = scenario.cable();
    let water = FilmParams::on_cable(cable.radius(), study.rain.inclination);
    let thickness = study.rain.film(&water)?.mean_thickness;
    let air = Air::with_density(cable.air_density);
    let film_under = |load: &film::MeanLoad| -> Result<Option<Rivulet>> {
        let films =
            films_against_speed(load, air, &water, thickness, &[study.speed], &study.steady)?;
        Ok(films.first().and_then(|f| f.upper_rivulet().copied()))
    };
    let atlas_films: Vec<(f64, Option<Rivulet>)> = study
        .body_angles_deg
        .iter()
        .map(|&phi_deg| Ok((phi_deg, film_under(&atlas_load(phi_deg)?)?)))
        .collect::<Result<_>>()?;
    atlas_films
        .par_iter()
        .map(|&(phi_deg, atlas_film)| {
            let height = atlas_film.map(|r| (r.peak_thickness - r.base_thickness) / cable.radius());
            let Some(height) = height else {
                return Ok(HeightFeedbackPoint {
                    body_angle_deg: phi_deg,
                    atlas_film,
                    film_height_over_radius: None,
                    own_height_film: None,
                    own_height_moment: None,
                });
            };
            let mut vortex = *scenario.vortex();
            vortex.rivulet_height = height;
            let own = scenario.with_vortex(vortex)?;
            let body = FixedBody::Rivulet {
                phi_deg,
                params: own.vortex().params,
            };
            let (run, surface) = fixed_body_run_with_pressure(
                &own,
                body,
                PAPER_WIND_SPEED,
                study.averaging,
                (ATLAS_POINTS, ATLAS_STRIDE),
            )?;
            let map = own.vortex_body(phi_deg.to_radians())?;
            let mut at_body = surface.clone();
            at_body.angles = surface_angles(&map, &surface.angles);
            let load = mean_load_of(
                &at_body,
                format!(
                    "the vortex method's mean surface load with the rivulet at {phi_deg} degrees \
                     and h_r = {height:.4} R (the film's)"
                ),
            )?;
            Ok(HeightFeedbackPoint {
                body_angle_deg: phi_deg,
                atlas_film,
                film_height_over_radius: Some(height),
                own_height_film: film_under(&load)?,
                own_height_moment: Some(run.moment),
            })
        })
        .collect()
}
