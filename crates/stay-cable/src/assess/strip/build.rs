//! The strips of a cable (the module docs of [`super`] give the rules): their fixed geometry, and
//! at a wind speed their rivulets and sections, as the linear model's strips
//! (`cable_linear::Strip`) or the time integrator's (`cable_coupled::DynamicStrip`).

use cable_coupled::DynamicStrip;
use cable_linear::{
    CableParams, LinearSystem, ModalPlane, OperatingPoint, SectionMatrices, Strip, StructuralMode,
};

use super::super::cable::Cable;
use super::super::shapes::ModeShape;
use super::super::{AssessParams, RivuletInput, equilibrium, with_section_params};
use super::StripParams;
use crate::error::Result;
use crate::{Scenario, StayCableError};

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
}

/// A cable cut into strips, with its modes.
pub(super) struct CableStrips {
    geometry: Vec<StripGeometry>,
    shapes: Vec<(ModeShape, ModeShape)>,
    modes: Vec<StructuralMode>,
    dry_drag: f64,
    /// The cable's own mass per length (a dry strip's), kg/m, and diameter, m.
    mass: f64,
    diameter: f64,
    air_density: f64,
    characteristic_radius: f64,
}

/// One strip at one wind speed: its normal speed and its rivulet's phi0 (`None`: dry).
struct StripAt<'a> {
    geometry: &'a StripGeometry,
    normal: f64,
    phi0: Option<f64>,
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
        let RivuletInput::Mass(rivulet_mass) = cable.rivulet else {
            return Err(StayCableError::StripRain {
                cable: cable.name.clone(),
            });
        };
        let sections = cable.mode_sections(params.air_density, params.gravity)?;
        let first = &sections[0];
        let width = cable.length / strip.strips as f64;
        let sag_slope = cable.mass * params.gravity * cable.inclination.cos() / cable.tension();
        let geometry = (0..strip.strips)
            .map(|j| {
                let station = (j as f64 + 0.5) * width;
                let inclination = if strip.sag {
                    cable.inclination + (sag_slope * (0.5 * cable.length - station)).atan()
                } else {
                    cable.inclination
                }
                .clamp(0.0, 0.5 * std::f64::consts::PI);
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
                })
            })
            .collect::<Result<Vec<_>>>()?;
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

    /// Each strip's normal speed and rivulet at the free-stream speed `wind_speed`.
    fn at(&self, wind_speed: f64) -> Result<Vec<StripAt<'_>>> {
        self.geometry
            .iter()
            .map(|g| {
                let normal = wind_speed * g.speed_ratio;
                let phi0 = if g.wet_possible {
                    equilibrium(&g.scenario, normal)?
                } else {
                    None
                };
                Ok(StripAt {
                    geometry: g,
                    normal,
                    phi0,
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
        self.at(wind_speed)?
            .into_iter()
            .map(|s| {
                let g = s.geometry;
                let loads = match s.phi0 {
                    Some(phi0) => {
                        let point = OperatingPoint {
                            wind_speed: s.normal,
                            characteristic_radius: self.characteristic_radius,
                            phi0,
                        };
                        let sample = g.scenario.coefficients().sample(phi0)?;
                        LinearSystem::new(&g.section, point, sample)?
                            .per_unit_length(&g.section)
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
                    has_rivulet: s.phi0.is_some(),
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
            .at(wind_speed)?
            .into_iter()
            .map(|s| {
                let (out_of_plane_shape, in_plane_shape) = self.shapes_at(s.geometry.station);
                DynamicStrip {
                    length: s.geometry.length,
                    section: s.geometry.section,
                    wind_speed: s.normal,
                    characteristic_radius: self.characteristic_radius,
                    rivulet_angle: s.phi0,
                    dry_drag_coefficient: self.dry_drag,
                    out_of_plane_shape,
                    in_plane_shape,
                }
            })
            .collect())
    }
}
