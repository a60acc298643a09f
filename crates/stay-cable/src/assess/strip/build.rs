//! The strips of a cable (the module docs of [`super`] give the rules): their fixed geometry, and
//! at a wind speed their rivulets and sections, as the linear model's strips
//! (`cable_linear::Strip`) or the time integrator's (`cable_coupled::DynamicStrip`).
//!
//! A rivulet formed by rain comes from the film rule (`super::super::film_rule`) at
//! [`FILM_STATIONS`] stations along the span, each with its own drainage film (the water grows
//! down the cable) and inclination; a strip takes the upper rivulet interpolated linearly in the
//! station between the two film stations about it (the nearest beyond the first and the last) at
//! its own normal speed, and none where either has none.

use cable_coupled::DynamicStrip;
use cable_linear::{
    CableParams, LinearSystem, ModalPlane, OperatingPoint, SectionMatrices, Strip, StructuralMode,
};

use super::super::cable::{Cable, Damping};
use super::super::film_rule::cable_film;
use super::super::shapes::ModeShape;
use super::super::{AssessParams, RivuletInput, equilibrium, with_section_params};
use super::StripParams;
use crate::error::Result;
use crate::{Scenario, StayCableError};

/// The stations at which a rain's film is computed: the midpoints of this many equal parts of the
/// span.
pub const FILM_STATIONS: usize = 5;

/// Where the strips' rivulets come from.
enum Rivulets {
    /// The cable's assumed mass at each strip's frictionless equilibrium.
    Assumed,
    /// The rain's film at each film station: (station, its upper rivulet per normal speed).
    Rain(Vec<(f64, film::UpperRivulets)>),
}

/// One strip's fixed geometry: station, length, its section's scenario and its normal-wind ratio.
struct StripGeometry {
    station: f64,
    length: f64,
    /// U_N / U at the strip (profile and independence principle).
    speed_ratio: f64,
    /// The strip's section (its inclination's gravity) and scenario, with the rivulet.
    scenario: Scenario,
    section: CableParams,
    wet_possible: bool,
    /// The cable with the strip's inclination (a rain's rivulet rebuilds its section).
    local: Cable,
}

/// A cable cut into strips, with its modes.
pub(super) struct CableStrips {
    geometry: Vec<StripGeometry>,
    rivulets: Rivulets,
    /// The section's frequencies (the first mode's, Hz), damping, air density and gravity, for
    /// the sections a rain's rivulet rebuilds.
    section_inputs: (f64, f64, Damping, f64, f64),
    shapes: Vec<(ModeShape, ModeShape)>,
    modes: Vec<StructuralMode>,
    dry_drag: f64,
    /// The cable's own mass per length (a dry strip's), kg/m, and diameter, m.
    mass: f64,
    diameter: f64,
    air_density: f64,
    characteristic_radius: f64,
}

/// One strip at one wind speed: its normal speed and its rivulet's phi0 with the section that
/// carries it (`None`: dry).
struct StripAt<'a> {
    geometry: &'a StripGeometry,
    normal: f64,
    rivulet: Option<(f64, CableParams)>,
}

impl CableStrips {
    /// The strips of `cable`.
    ///
    /// # Errors
    /// As [`super::assess_cable_strips`].
    pub(super) fn new(
        scenario: &Scenario,
        cable: &Cable,
        params: &AssessParams,
        strip: &StripParams,
    ) -> Result<Self> {
        cable.validate()?;
        strip.validate(cable)?;
        let rivulet_mass = cable.nominal_rivulet_mass()?;
        let sections = cable.mode_sections(params.air_density, params.gravity)?;
        let first = &sections[0];
        let width = cable.length / strip.strips as f64;
        let sag_slope = cable.mass * params.gravity * cable.inclination.cos() / cable.tension();
        let geometry = (0..strip.strips)
            .map(|j| {
                let station = (j as f64 + 0.5) * width;
                let inclination = inclination_at(cable, sag_slope, strip.sag, station);
                let local = Cable {
                    inclination,
                    ..cable.clone()
                };
                let height = strip.deck_height + (cable.length - station) * cable.inclination.sin();
                let section = local.section(
                    first.frequency_out_of_plane,
                    first.frequency_in_plane,
                    cable.damping,
                    params.air_density,
                    params.gravity,
                    rivulet_mass,
                )?;
                Ok(StripGeometry {
                    station,
                    length: width,
                    speed_ratio: strip.profile.ratio(height, strip.reference_height)
                        * local.normal_wind().speed_ratio,
                    scenario: with_section_params(scenario, cable, section)?,
                    section,
                    wet_possible: strip
                        .wet_span
                        .is_none_or(|(from, to)| (from..=to).contains(&station)),
                    local,
                })
            })
            .collect::<Result<Vec<_>>>()?;
        let rivulets = match cable.rivulet {
            RivuletInput::Mass(_) => Rivulets::Assumed,
            RivuletInput::Rain {
                intensity_mm_per_hour,
                ..
            } => Rivulets::Rain(rain_films(
                cable,
                params,
                &geometry,
                intensity_mm_per_hour,
                sag_slope,
                strip.sag,
            )?),
        };
        let dry_drag = match strip.dry_drag_coefficient {
            Some(cd) => cd,
            None => {
                scenario
                    .coefficients()
                    .sample(std::f64::consts::PI)
                    .map_err(StayCableError::Aero)?
                    .drag
                    .value
            }
        };
        let modes = sections
            .iter()
            .map(|s| StructuralMode {
                number: s.mode,
                out_of_plane: ModalPlane {
                    circular_frequency: std::f64::consts::TAU * s.frequency_out_of_plane,
                    damping_ratio: cable.damping.out_of_plane,
                },
                in_plane: ModalPlane {
                    circular_frequency: std::f64::consts::TAU * s.frequency_in_plane,
                    damping_ratio: cable.damping.in_plane,
                },
            })
            .collect();
        Ok(Self {
            geometry,
            rivulets,
            section_inputs: (
                first.frequency_out_of_plane,
                first.frequency_in_plane,
                cable.damping,
                params.air_density,
                params.gravity,
            ),
            shapes: cable
                .modes
                .iter()
                .map(|&n| cable.mode_shapes(n, params.gravity))
                .collect(),
            modes,
            dry_drag,
            mass: cable.mass,
            diameter: cable.diameter,
            air_density: params.air_density,
            characteristic_radius: params.characteristic_radius,
        })
    }

    /// The modes, with the cable's own damping.
    pub(super) fn modes(&self) -> &[StructuralMode] {
        &self.modes
    }

    /// The stations s_j, m from the upper anchorage.
    pub(super) fn stations(&self) -> Vec<f64> {
        self.geometry.iter().map(|g| g.station).collect()
    }

    /// Each strip's normal speed and rivulet at the free-stream speed `wind_speed`, a rivulet only
    /// on the strips whose station `wet` takes.
    fn at(&self, wind_speed: f64, wet: &dyn Fn(f64) -> bool) -> Result<Vec<StripAt<'_>>> {
        self.geometry
            .iter()
            .map(|g| {
                let normal = wind_speed * g.speed_ratio;
                let rivulet = match (&self.rivulets, g.wet_possible && wet(g.station)) {
                    (_, false) => None,
                    (Rivulets::Assumed, true) => {
                        equilibrium(&g.scenario, normal)?.map(|phi0| (phi0, g.section))
                    }
                    (Rivulets::Rain(films), true) => {
                        match film_rivulet(films, g.station, normal)? {
                            Some((phi0, mass)) => {
                                let (fx, fy, damping, air, gravity) = self.section_inputs;
                                Some((phi0, g.local.section(fx, fy, damping, air, gravity, mass)?))
                            }
                            None => None,
                        }
                    }
                };
                Ok(StripAt {
                    geometry: g,
                    normal,
                    rivulet,
                })
            })
            .collect()
    }

    /// The shapes at a station: (out of plane, in plane), one value per mode.
    fn shapes_at(&self, station: f64) -> (Vec<f64>, Vec<f64>) {
        self.shapes
            .iter()
            .map(|(x, y)| (x.at(station), y.at(station)))
            .unzip()
    }

    /// The linear model's strips at `wind_speed`.
    ///
    /// # Errors
    /// A strip section or phi0 the linear model refuses.
    pub(super) fn linear(&self, wind_speed: f64) -> Result<Vec<Strip>> {
        self.linear_where(wind_speed, &|_| true)
    }

    /// The linear model's strips at `wind_speed` with a rivulet only on the strips whose station
    /// `wet` takes (the rest dry).
    ///
    /// # Errors
    /// As [`Self::linear`].
    pub(super) fn linear_where(
        &self,
        wind_speed: f64,
        wet: &dyn Fn(f64) -> bool,
    ) -> Result<Vec<Strip>> {
        self.at(wind_speed, wet)?
            .into_iter()
            .map(|s| {
                let g = s.geometry;
                let loads = match s.rivulet {
                    Some((phi0, section)) => {
                        let point = OperatingPoint {
                            wind_speed: s.normal,
                            characteristic_radius: self.characteristic_radius,
                            phi0,
                        };
                        let sample = g.scenario.coefficients().sample(phi0)?;
                        LinearSystem::new(&section, point, sample)?
                            .per_unit_length(&section)
                            .loads
                    }
                    None => SectionMatrices::dry(
                        self.mass,
                        self.diameter,
                        s.normal,
                        self.air_density,
                        self.dry_drag,
                    ),
                };
                let (out_of_plane_shape, in_plane_shape) = self.shapes_at(g.station);
                Ok(Strip {
                    length: g.length,
                    diameter: self.diameter,
                    loads,
                    has_rivulet: s.rivulet.is_some(),
                    out_of_plane_shape,
                    in_plane_shape,
                })
            })
            .collect()
    }

    /// The time integrator's strips at `wind_speed`.
    ///
    /// # Errors
    /// A phi0 rule that fails for another reason than no equilibrium.
    pub(super) fn dynamic(&self, wind_speed: f64) -> Result<Vec<DynamicStrip>> {
        Ok(self
            .at(wind_speed, &|_| true)?
            .into_iter()
            .map(|s| {
                let (out_of_plane_shape, in_plane_shape) = self.shapes_at(s.geometry.station);
                DynamicStrip {
                    length: s.geometry.length,
                    section: s.rivulet.map_or(s.geometry.section, |r| r.1),
                    wind_speed: s.normal,
                    characteristic_radius: self.characteristic_radius,
                    rivulet_angle: s.rivulet.map(|r| r.0),
                    dry_drag_coefficient: self.dry_drag,
                    out_of_plane_shape,
                    in_plane_shape,
                }
            })
            .collect())
    }
}

/// The inclination at `station` (m from the upper anchorage): the chord's, plus the slope of the
/// parabolic sag (`sag_slope` = m g cos(theta) / T) when `sag`.
fn inclination_at(cable: &Cable, sag_slope: f64, sag: bool, station: f64) -> f64 {
    let with_sag = if sag {
        cable.inclination + (sag_slope * (0.5 * cable.length - station)).atan()
    } else {
        cable.inclination
    };
    with_sag.clamp(0.0, 0.5 * std::f64::consts::PI)
}

/// The rain's film at each film station: its supply there, the station's inclination (with sag),
/// over the normal speeds every strip can see at the assessed speeds.
fn rain_films(
    cable: &Cable,
    params: &AssessParams,
    geometry: &[StripGeometry],
    intensity_mm_per_hour: f64,
    sag_slope: f64,
    sag: bool,
) -> Result<Vec<(f64, film::UpperRivulets)>> {
    let (ratio_lo, ratio_hi) = geometry.iter().fold((f64::INFINITY, 0.0f64), |(a, b), g| {
        (a.min(g.speed_ratio), b.max(g.speed_ratio))
    });
    let (lowest, highest) = params
        .wind_speeds
        .iter()
        .fold((f64::INFINITY, 0.0f64), |(a, b), &u| (a.min(u), b.max(u)));
    // the normal speeds themselves: the film rule multiplies by a ratio of one
    let normal = params
        .clone()
        .with_wind_speeds(vec![lowest * ratio_lo, highest * ratio_hi]);
    let unit = super::super::NormalWind {
        speed_ratio: 1.0,
        ..cable.normal_wind()
    };
    (0..FILM_STATIONS)
        .map(|k| {
            let station = (k as f64 + 0.5) * cable.length / FILM_STATIONS as f64;
            // the rain's film needs an inclination strictly between 0 and 90 degrees
            let inclination = inclination_at(cable, sag_slope, sag, station)
                .clamp(1e-6, 0.5 * std::f64::consts::PI - 1e-6);
            let at_station = Cable {
                inclination,
                rivulet: RivuletInput::Rain {
                    intensity_mm_per_hour,
                    station,
                },
                ..cable.clone()
            };
            let film = cable_film(&at_station, unit, &normal)?.ok_or(
                StayCableError::InvalidParameter {
                    name: "rain intensity (mm/h)",
                    value: intensity_mm_per_hour,
                    requirement: "a rain that supplies a film",
                },
            )?;
            Ok((station, film.rivulets))
        })
        .collect()
}

/// The upper rivulet (phi0, m_r) at `station` and normal speed `normal` from the film stations,
/// interpolated linearly between the two about it; none where either has none.
fn film_rivulet(
    films: &[(f64, film::UpperRivulets)],
    station: f64,
    normal: f64,
) -> Result<Option<(f64, f64)>> {
    let at = |k: usize| -> Result<Option<film::RivuletAt>> { Ok(films[k].1.at(normal)?) };
    let last = films.len() - 1;
    if station <= films[0].0 {
        return Ok(at(0)?.map(|r| (r.angle, r.mass_per_length)));
    }
    if station >= films[last].0 {
        return Ok(at(last)?.map(|r| (r.angle, r.mass_per_length)));
    }
    let k = films
        .iter()
        .rposition(|(s, _)| *s <= station)
        .unwrap_or(0)
        .min(last - 1);
    let (s0, s1) = (films[k].0, films[k + 1].0);
    let w = (station - s0) / (s1 - s0);
    Ok(match (at(k)?, at(k + 1)?) {
        (Some(a), Some(b)) => Some((
            a.angle + w * (b.angle - a.angle),
            a.mass_per_length + w * (b.mass_per_length - a.mass_per_length),
        )),
        _ => None,
    })
}
