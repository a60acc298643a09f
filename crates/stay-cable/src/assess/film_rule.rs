//! The film rule: a cable whose rivulet the rain forms ([`super::RivuletInput::Rain`]) is analysed at
//! each normal wind speed U_N with the upper rivulet of the steady water film of its section
//! (crate `film`): phi0 = the rivulet's angle, m_r = its water, the section's k_x, c_x, c_y and
//! c_phi rebuilt for that m_r (docs/film.md). The rivulet is held at phi0 by the static friction
//! of eq. (27), F_0 = -m_r g cos(phi0) - rho_a D U_N^2 C_m(phi0), as with a measured phi0(U)
//! table. No upper rivulet, no rivulet: the speed is `SpeedOutcome::NoEquilibrium`.

use serde::{Deserialize, Serialize};

use super::cable::{Cable, ModeSection, NormalWind};
use super::{AssessParams, equilibrium};
use crate::Scenario;
use crate::error::Result;
use crate::experiments::rivulet_fixed_point::{LOAD_HARMONICS, SectionFilm, settle_rivulet};

/// How a rivulet formed by rain is computed: the steady film at normal wind speeds `speed_step`
/// apart (from the lowest to the highest normal speed assessed), its upper rivulet in between
/// by [`film::UpperRivulets::at`] (interpolated; an onset to half a step).
#[derive(Debug, Clone, PartialEq, Serialize, Deserialize)]
pub struct FilmRule {
    /// Normal-speed step of the computed films, m/s.
    pub speed_step: f64,
    /// The steady films (cells, harmonics, tolerance, prominence, shear).
    pub steady: film::SteadyParams,
    /// The air's mean load, C_p and c_f sqrt(Re_D); `None`: the vortex method's plain cylinder
    /// embedded in crate `film` (`film::reference::vortex_mean_load_table`).
    pub load: Option<film::MeanLoad>,
    /// Whether the film's rivulet changes the load it forms under (one way when absent, as in
    /// parameters written before it existed).
    #[serde(default)]
    pub coupling: FilmCoupling,
}

/// How the film and the mean flow are coupled.
#[derive(Debug, Clone, Copy, PartialEq, Eq, Default, Serialize, Deserialize)]
pub enum FilmCoupling {
    /// The film under the load alone (the plain section's, or the one given).
    #[default]
    OneWay,
    /// Then the rivulet carried to where the film under the load of its own body holds it (the
    /// default set's load atlas; `experiments::rivulet_fixed_point::settle_rivulet`).
    BothWays,
}

impl Default for FilmRule {
    /// Films every 0.5 m/s of normal speed, the default steady films, the embedded load, one
    /// way.
    fn default() -> Self {
        Self {
            speed_step: 0.5,
            steady: film::SteadyParams::default(),
            load: None,
            coupling: FilmCoupling::OneWay,
        }
    }
}

/// The film of a cable whose rivulet the rain forms: its water and its upper rivulet per speed.
#[derive(Debug, Clone, PartialEq, Serialize, Deserialize)]
pub struct CableFilm {
    /// The rain and the section's station.
    pub rain: film::RainSupply,
    /// The drainage film it supplies (thickness, water per length, film Reynolds number).
    pub supply: film::FilmSupply,
    /// Where the mean load comes from.
    pub load_provenance: String,
    /// The upper rivulet at each computed normal speed.
    pub rivulets: film::UpperRivulets,
}

impl CableFilm {
    /// The lowest computed normal speed from which an upper rivulet holds at every higher one,
    /// m/s.
    pub fn onset_normal_speed(&self) -> Option<f64> {
        self.rivulets.onset_speed()
    }
}

/// The normal speeds of the film rule: the lowest and highest assessed, and the multiples of
/// `step` between them, m/s.
pub fn film_speeds(lowest: f64, highest: f64, step: f64) -> Vec<f64> {
    let mut speeds = vec![lowest];
    let first = (lowest / step).floor() as i64 + 1;
    speeds.extend(
        (first..)
            .map(|k| k as f64 * step)
            .take_while(|&u| u < highest * (1.0 - 1e-12)),
    );
    if highest > lowest {
        speeds.push(highest);
    }
    speeds
}

/// The film of a cable whose rivulet the rain forms, over its assessed normal speeds.
pub(super) fn cable_film(
    cable: &Cable,
    normal_wind: NormalWind,
    params: &AssessParams,
) -> Result<Option<CableFilm>> {
    let Some((rain, supply)) = cable.rain_supply()? else {
        return Ok(None);
    };
    let normal = |u: f64| u * normal_wind.speed_ratio;
    let lowest = params
        .wind_speeds
        .iter()
        .copied()
        .fold(f64::INFINITY, f64::min);
    let highest = params.wind_speeds.iter().copied().fold(0.0, f64::max);
    let speeds = film_speeds(normal(lowest), normal(highest), params.film.speed_step);
    let load = match &params.film.load {
        Some(load) => load.clone(),
        None => film::reference::vortex_mean_load_table()?,
    };
    let films = film::films_against_speed(
        &load,
        film::Air::with_density(params.air_density),
        &cable.film_section(),
        supply.mean_thickness,
        &speeds,
        &params.film.steady,
    )?;
    let mut points: Vec<film::UpperRivuletPoint> =
        films.iter().map(film::UpperRivuletPoint::of).collect();
    let mut load_provenance = load.provenance().to_owned();
    if params.film.coupling == FilmCoupling::BothWays {
        let section = cable.film_section();
        let steady = film::SteadyParams {
            harmonics: LOAD_HARMONICS,
            ..params.film.steady
        };
        let film = SectionFilm {
            water: &section,
            air: film::Air::with_density(params.air_density),
            thickness: supply.mean_thickness,
            steady: &steady,
        };
        for point in &mut points {
            if let Some(one_way) = point.rivulet {
                point.rivulet = settle_rivulet(film, point.speed, one_way.angle)?
                    .filter(|s| s.held)
                    .map(|s| s.rivulet);
            }
        }
        load_provenance.push_str(
            "; then coupled both ways: each rivulet carried to where the film under the load of \
             its own body (the default set's load atlas) holds it, none where it does not settle",
        );
    }
    Ok(Some(CableFilm {
        rain,
        supply,
        load_provenance,
        rivulets: film::UpperRivulets::from_points(points)?,
    }))
}

/// Where a mode's rivulet comes from at each speed.
#[derive(Clone, Copy)]
pub(super) enum RivuletRule<'a> {
    /// The scenario's phi0 rule with the cable's assumed mass.
    Equilibrium,
    /// The film's upper rivulet.
    Film(&'a film::UpperRivulets),
}

/// The rivulet at normal speed `normal` and the section that carries it: phi0 and the section
/// with its m_r; `None` where there is no rivulet.
pub(super) fn rivulet_at(
    rule: RivuletRule<'_>,
    scenario: &Scenario,
    cable: &Cable,
    section: &ModeSection,
    normal: f64,
    params: &AssessParams,
) -> Result<Option<(f64, cable_linear::CableParams)>> {
    match rule {
        RivuletRule::Equilibrium => {
            Ok(equilibrium(scenario, normal)?.map(|phi0| (phi0, section.section)))
        }
        RivuletRule::Film(curve) => curve
            .at(normal)?
            .map(|r| {
                let carrying = cable.section(
                    section.frequency_out_of_plane,
                    section.frequency_in_plane,
                    cable.damping,
                    params.air_density,
                    params.gravity,
                    r.mass_per_length,
                )?;
                Ok((r.angle, carrying))
            })
            .transpose(),
    }
}
