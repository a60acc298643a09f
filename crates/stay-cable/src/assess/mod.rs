//! From a real cable to a verdict: is a stay cable at risk of rain-wind vibration, at which wind
//! speeds and modes, and how much damping would suppress it?
//!
//! * [`cable`]: a [`Cable`] description, its modes (taut string, Irvine's sag correction, or
//!   measured frequencies) and the section model of each mode; the normal wind (independence
//!   principle);
//! * [`damping`]: the smallest structural damping ratio that makes a section stable at a speed;
//! * [`damper`]: the damping a viscous damper near an anchorage adds (Krenk's universal curve,
//!   checked against the exact complex frequency of the damped string) and the damper that meets
//!   the requirement;
//! * [`film_rule`]: a rivulet formed by rain: the steady film's upper rivulet at each speed
//!   ([`FilmRule`], [`CableFilm`]);
//! * [`inventory`]: a table of cables (CSV or TOML) read with errors naming row, column and value;
//! * [`shapes`] and [`strip`]: the whole cable from strips along the span, each its station's
//!   section (inclination with sag, wind with height, rivulet or none) projected on the modes;
//! * [`assess_cable`]: all of it for one cable over a range of free-stream wind speeds;
//!   [`assess_cable_with_ensemble`] adds the probability of instability over an ensemble of
//!   coefficient sets consistent with their intervals.
//!
//! The stability of each mode is the linear model of Sections 2-3 (eqs. 34-40) at the normal wind
//! speed U_N, with phi0 from the scenario's equilibrium rule for that mode's section. The
//! Scruton number is m zeta / (rho D^2), the form of FHWA-HRT-05-083 (its Sc >= 10 criterion for
//! rain-wind vibration); twice that is written elsewhere. The approximations (strip model of a
//! mode, independence principle, the section's horizontal wind) are in docs/assess.md.
//!
//! ```
//! use stay_cable::assess::{AssessParams, Cable, Damping, Frequencies, RivuletInput, assess_cable};
//! use stay_cable::Scenario;
//!
//! let cable = Cable {
//!     name: "example".into(),
//!     diameter: 0.16,
//!     mass: 60.0,
//!     length: 150.0,
//!     inclination: 30f64.to_radians(),
//!     wind_yaw: 60f64.to_radians(),
//!     frequencies: Frequencies::Fundamental { frequency: 0.8 },
//!     damping: Damping::both(0.002),
//!     rivulet: RivuletInput::Mass(0.2),
//!     modes: vec![1, 2],
//! };
//! let params = AssessParams::default().with_wind_speeds((10..=30).map(f64::from).collect());
//! let assessment = assess_cable(&Scenario::paper_light()?, &cable, &params)?;
//! for mode in &assessment.modes {
//!     println!("mode {}: at risk {}", mode.section.mode, mode.at_risk());
//! }
//! # Ok::<(), stay_cable::StayCableError>(())
//! ```

pub mod cable;
pub mod damper;
pub mod damping;
pub mod film_rule;
pub mod inventory;
pub mod shapes;
pub mod strip;

use cable_linear::{OperatingPoint, StabilityProblem};
use rayon::prelude::*;
use serde::{Deserialize, Serialize};

pub use cable::{
    Cable, Damping, Frequencies, ModeSection, NormalWind, RivuletInput, STANDARD_GRAVITY,
    paper_rivulet_damping_ratio,
};
pub use damper::{DampedString, DamperDesign, smallest_damper};
pub use damping::{DampingSearch, RequiredDamping, required_damping};
pub use film_rule::{CableFilm, FilmCoupling, FilmRule, film_speeds};
pub use shapes::ModeShape;
pub use strip::{
    CriticalWetLength, StripAssessment, StripParams, StripRunParams, StripSpeed, StripTimeRun,
    WetPlacement, WindProfile, assess_cable_strips, critical_wet_length, strip_run,
};

use film_rule::{RivuletRule, cable_film, rivulet_at};

use crate::error::{Result, require};
use crate::experiments::linear::RIVULET_MODE_CHARACTER;
use crate::experiments::probability::is_equilibrium_failure;
use crate::{Scenario, StayCableError};

/// The Scruton number of FHWA-HRT-05-083 at and above which rain-wind vibration of plain cables
/// is held suppressed (Sc = m zeta / (rho D^2) >= 10).
pub const SCRUTON_CRITERION: f64 = 10.0;

/// How a cable is assessed.
#[derive(Debug, Clone, PartialEq, Serialize, Deserialize)]
#[non_exhaustive]
pub struct AssessParams {
    /// Free-stream wind speeds U, m/s (the section sees U_N).
    pub wind_speeds: Vec<f64>,
    /// R_c of the rivulet's aerodynamic damping (Section 2), m.
    pub characteristic_radius: f64,
    /// Air density rho, kg/m^3.
    pub air_density: f64,
    /// Gravity g, m/s^2.
    pub gravity: f64,
    /// The required-damping search.
    pub damping_search: DampingSearch,
    /// The damper search tolerance in x_d / L.
    pub damper_tolerance: f64,
    /// How the film rule computes a rivulet formed by rain ([`RivuletInput::Rain`]).
    pub film: FilmRule,
}

impl Default for AssessParams {
    /// U = 0.1 to 30 m/s in steps of 0.1 m/s (300 speeds: the unstable bands of the linear
    /// model can be a few tenths of a m/s wide), R_c = 0, rho = 1.25 kg/m^3, g = 9.81 m/s^2, the
    /// default damping search, x_d / L to 1e-5.
    fn default() -> Self {
        Self {
            wind_speeds: speed_grid(0.1, 30.0),
            characteristic_radius: 0.0,
            air_density: 1.25,
            gravity: STANDARD_GRAVITY,
            damping_search: DampingSearch::default(),
            damper_tolerance: 1e-5,
            film: FilmRule::default(),
        }
    }
}

impl AssessParams {
    /// These parameters with free-stream speeds `wind_speeds` (m/s).
    #[must_use]
    pub fn with_wind_speeds(self, wind_speeds: Vec<f64>) -> Self {
        Self {
            wind_speeds,
            ..self
        }
    }

    /// These parameters with R_c = `characteristic_radius` (m).
    #[must_use]
    pub fn with_characteristic_radius(self, characteristic_radius: f64) -> Self {
        Self {
            characteristic_radius,
            ..self
        }
    }

    /// These parameters with air density `air_density` (kg/m^3).
    #[must_use]
    pub fn with_air_density(self, air_density: f64) -> Self {
        Self {
            air_density,
            ..self
        }
    }

    /// These parameters with the film rule's air load `load` (C_p and wall shear round the
    /// section; `experiments::film_load` names the sources) in place of the embedded vortex
    /// method's plain cylinder.
    #[must_use]
    pub fn with_mean_load(mut self, load: film::MeanLoad) -> Self {
        self.film.load = Some(load);
        self
    }

    /// These parameters with the film and the mean flow coupled as `coupling`.
    #[must_use]
    pub fn with_film_coupling(mut self, coupling: FilmCoupling) -> Self {
        self.film.coupling = coupling;
        self
    }

    fn validate(&self) -> Result<()> {
        require(
            "wind_speeds",
            self.wind_speeds.len() as f64,
            !self.wind_speeds.is_empty(),
            "at least one speed",
        )?;
        if let Some(&u) = self
            .wind_speeds
            .iter()
            .find(|u| !(u.is_finite() && **u > 0.0))
        {
            require("wind speed", u, false, "finite and > 0")?;
        }
        require(
            "characteristic_radius",
            self.characteristic_radius,
            self.characteristic_radius.is_finite() && self.characteristic_radius >= 0.0,
            "finite and >= 0",
        )?;
        require(
            "film speed step (m/s)",
            self.film.speed_step,
            self.film.speed_step.is_finite() && self.film.speed_step > 0.0,
            "finite and > 0",
        )?;
        require(
            "damper_tolerance",
            self.damper_tolerance,
            self.damper_tolerance > 0.0 && self.damper_tolerance < 0.1,
            "in (0, 0.1)",
        )
    }
}

/// The model's answer at one wind speed.
#[derive(Debug, Clone, Copy, PartialEq, Serialize, Deserialize)]
pub enum SpeedOutcome {
    /// The rivulet has no equilibrium position at this normal speed (the aerodynamic torque
    /// cannot hold it against gravity, or holds it only outside the coefficient table): the model
    /// has no rivulet to destabilise the cable.
    NoEquilibrium,
    /// The linear analysis at the rivulet's equilibrium.
    Analysed {
        /// phi0, radians.
        phi0: f64,
        /// m_r, kg/m: the cable's assumed one, or the film's upper rivulet.
        rivulet_mass: f64,
        /// Lambda with the cable's own damping (dimensionless, t = omega T).
        stability_index: f64,
        /// delta (> 0.9: a rivulet mode).
        mode_character: f64,
        /// The damping it needs.
        required: RequiredDamping,
    },
}

/// One wind speed of one mode.
#[derive(Debug, Clone, Copy, PartialEq, Serialize, Deserialize)]
pub struct SpeedVerdict {
    /// Free-stream speed U, m/s.
    pub wind_speed: f64,
    /// The normal component U_N, m/s.
    pub normal_wind_speed: f64,
    /// U / (f_x D) with the free-stream speed and the mode's out-of-plane frequency.
    pub reduced_velocity: f64,
    /// The model's answer.
    pub outcome: SpeedOutcome,
    /// The share of an ensemble of coefficient sets (`stay_cable::uncertainty`) for which the
    /// mode is unstable at this speed with the cable's own damping (a member without an
    /// equilibrium here counts as not unstable); `None` without an ensemble.
    pub probability_unstable: Option<f64>,
}

impl SpeedVerdict {
    /// Unstable with the cable's own damping.
    pub fn is_unstable(&self) -> bool {
        matches!(self.outcome, SpeedOutcome::Analysed { stability_index, .. } if stability_index > 0.0)
    }

    /// The required damping ratio (0 without an equilibrium).
    pub fn required_ratio(&self) -> f64 {
        match self.outcome {
            SpeedOutcome::NoEquilibrium => 0.0,
            SpeedOutcome::Analysed { required, .. } => required.ratio(),
        }
    }
}

/// One mode over the wind speeds.
#[derive(Debug, Clone, PartialEq, Serialize, Deserialize)]
pub struct ModeAssessment {
    /// The mode and its section.
    pub section: ModeSection,
    /// The speeds, in the order of [`AssessParams::wind_speeds`].
    pub speeds: Vec<SpeedVerdict>,
    /// The share of the ensemble's members for which the mode is unstable at some speed (at
    /// risk); `None` without an ensemble.
    pub probability_at_risk: Option<f64>,
}

impl ModeAssessment {
    /// Unstable at some speed with the cable's own damping.
    pub fn at_risk(&self) -> bool {
        self.speeds.iter().any(SpeedVerdict::is_unstable)
    }

    /// The unstable speed with the largest Lambda.
    pub fn worst(&self) -> Option<&SpeedVerdict> {
        let lambda = |v: &SpeedVerdict| match v.outcome {
            SpeedOutcome::Analysed {
                stability_index, ..
            } => stability_index,
            SpeedOutcome::NoEquilibrium => f64::NEG_INFINITY,
        };
        self.speeds
            .iter()
            .filter(|v| v.is_unstable())
            .max_by(|a, b| lambda(a).total_cmp(&lambda(b)))
    }

    /// The largest required damping ratio over the speeds (infinite if some speed cannot be
    /// stabilised by cable damping), and the speed where it is needed.
    pub fn required_damping(&self) -> (f64, Option<f64>) {
        self.speeds
            .iter()
            .map(|v| (v.required_ratio(), v.wind_speed))
            .filter(|(r, _)| *r > 0.0)
            .fold(
                (0.0, None),
                |best, (r, u)| {
                    if r > best.0 { (r, Some(u)) } else { best }
                },
            )
    }

    /// Whether some unstable speed is a rivulet mode (delta > 0.9).
    pub fn has_rivulet_mode(&self) -> bool {
        self.speeds.iter().any(|v| {
            v.is_unstable()
                && matches!(v.outcome, SpeedOutcome::Analysed { mode_character, .. }
                    if mode_character > RIVULET_MODE_CHARACTER)
        })
    }

    /// Whether at some speed a damping ratio below the required one was stable too (more damping
    /// destabilised the point: this is a coupled system).
    pub fn damping_non_monotone(&self) -> bool {
        self.speeds.iter().any(|v| {
            matches!(
                v.outcome,
                SpeedOutcome::Analysed {
                    required: RequiredDamping::Ratio {
                        also_stable_at: Some(_),
                        ..
                    },
                    ..
                }
            )
        })
    }

    /// The ranges [U_a, U_b] of consecutive unstable free-stream speeds, m/s.
    pub fn unstable_ranges(&self) -> Vec<(f64, f64)> {
        ranges_where(self.speeds.iter().map(|v| (v.wind_speed, v.is_unstable())))
    }
}

/// The ranges [U_a, U_b] of consecutive speeds (in the order given) at which the flag is set.
pub(crate) fn ranges_where(points: impl IntoIterator<Item = (f64, bool)>) -> Vec<(f64, f64)> {
    let mut ranges: Vec<(f64, f64)> = Vec::new();
    let mut open = false;
    for (speed, flagged) in points {
        match (flagged, open, ranges.last_mut()) {
            (true, true, Some(last)) => last.1 = speed,
            (true, _, _) => {
                ranges.push((speed, speed));
                open = true;
            }
            (false, _, _) => open = false,
        }
    }
    ranges
}

/// One cable: its modes, its Scruton number, and the damper that would suppress the risk.
#[derive(Debug, Clone, PartialEq, Serialize, Deserialize)]
pub struct CableAssessment {
    /// The cable.
    pub cable: Cable,
    /// The wind a section sees.
    pub normal_wind: NormalWind,
    /// Each assessed mode.
    pub modes: Vec<ModeAssessment>,
    /// Sc = m zeta / (rho D^2) with the smaller of the cable's two damping ratios.
    pub scruton_number: f64,
    /// The smallest damper (x_d / L, coefficient) meeting the required damping of every mode at
    /// risk; `None` when no mode is at risk, when some requirement is unreachable, or when even
    /// x_d / L = 0.5 does not suffice.
    pub damper: Option<DamperDesign>,
    /// The rain's film, for a rivulet formed by rain; `None` for an assumed mass.
    pub film: Option<CableFilm>,
}

/// Free-stream speeds step, 2 step, ..., up to `max` (m/s).
pub fn speed_grid(step: f64, max: f64) -> Vec<f64> {
    let count = if step > 0.0 && max >= step {
        (max / step + 1e-9).floor() as u32
    } else {
        0
    };
    (1..=count).map(|k| step * f64::from(k)).collect()
}

/// Sc = m zeta / (rho D^2).
pub fn scruton(cable: &Cable, ratio: f64, air_density: f64) -> f64 {
    cable.mass * ratio / (air_density * cable.diameter * cable.diameter)
}

/// Assess `cable` with the coefficient set and equilibrium rule of `scenario`.
///
/// # Errors
/// A cable field or assessment parameter out of range; a section the linear model refuses.
pub fn assess_cable(
    scenario: &Scenario,
    cable: &Cable,
    params: &AssessParams,
) -> Result<CableAssessment> {
    assess_cable_with_ensemble(scenario, &[], cable, params)
}

/// [`assess_cable`], and with the probability of instability at each speed and of each mode
/// being at risk over `members`, an ensemble of scenarios that differ in their coefficient set
/// ([`crate::uncertainty::ensemble`]); an empty `members` gives no probabilities.
///
/// # Errors
/// As [`assess_cable`].
pub fn assess_cable_with_ensemble(
    scenario: &Scenario,
    members: &[Scenario],
    cable: &Cable,
    params: &AssessParams,
) -> Result<CableAssessment> {
    params.validate()?;
    let normal_wind = cable.normal_wind();
    let sections = cable.mode_sections(params.air_density, params.gravity)?;
    let film = cable_film(cable, normal_wind, params)?;
    let rule = match &film {
        None => RivuletRule::Equilibrium,
        Some(f) => RivuletRule::Film(&f.rivulets),
    };
    let modes = sections
        .into_par_iter()
        .map(|section| assess_mode(scenario, members, cable, section, normal_wind, params, rule))
        .collect::<Result<Vec<_>>>()?;
    let own = cable.damping.out_of_plane.min(cable.damping.in_plane);
    let requirements: Vec<(u32, f64, f64)> = modes
        .iter()
        .filter(|m| m.at_risk())
        .map(|m| (m.section.mode, own, m.required_damping().0))
        .collect();
    let damper = if requirements.iter().all(|r| r.2.is_finite()) {
        smallest_damper(
            cable.tension(),
            cable.mass,
            cable.length,
            &requirements,
            params.damper_tolerance,
        )
    } else {
        None
    };
    Ok(CableAssessment {
        cable: cable.clone(),
        normal_wind,
        scruton_number: scruton(cable, own, params.air_density),
        modes,
        damper,
        film,
    })
}

/// `scenario` with the section of a mode as its cable (a refusal names the cable).
fn with_section(scenario: &Scenario, cable: &Cable, section: &ModeSection) -> Result<Scenario> {
    with_section_params(scenario, cable, section.section)
}

/// `scenario` with `section` as its cable (a refusal names the cable).
fn with_section_params(
    scenario: &Scenario,
    cable: &Cable,
    section: cable_linear::CableParams,
) -> Result<Scenario> {
    scenario.with_cable(section).map_err(|e| match e {
        StayCableError::Linear(source) => StayCableError::CableSection {
            cable: cable.name.clone(),
            source,
        },
        other => other,
    })
}

/// phi0 at the normal speed `normal`, `None` where the rivulet has no equilibrium.
fn equilibrium(scenario: &Scenario, normal: f64) -> Result<Option<f64>> {
    match scenario.phi0_rule().phi0(normal) {
        Ok(phi0) => Ok(Some(phi0)),
        Err(e) => {
            let e = StayCableError::from(e);
            if is_equilibrium_failure(&e) {
                Ok(None)
            } else {
                Err(e)
            }
        }
    }
}

/// For each member, whether the mode is unstable at each normal speed (own damping).
fn member_instability(
    members: &[Scenario],
    cable: &Cable,
    section: &ModeSection,
    normal_speeds: &[f64],
    params: &AssessParams,
    rule: RivuletRule<'_>,
) -> Result<Vec<Vec<bool>>> {
    members
        .par_iter()
        .map(|member| {
            let member = with_section(member, cable, section)?;
            normal_speeds
                .iter()
                .map(
                    |&normal| match rivulet_at(rule, &member, cable, section, normal, params)? {
                        None => Ok(false),
                        Some((phi0, carrying)) => {
                            let problem = StabilityProblem::new(carrying, member.coefficients());
                            Ok(!problem.is_stable(OperatingPoint {
                                wind_speed: normal,
                                characteristic_radius: params.characteristic_radius,
                                phi0,
                            })?)
                        }
                    },
                )
                .collect::<Result<Vec<bool>>>()
        })
        .collect()
}

fn assess_mode(
    scenario: &Scenario,
    members: &[Scenario],
    cable: &Cable,
    section: ModeSection,
    normal_wind: NormalWind,
    params: &AssessParams,
    rule: RivuletRule<'_>,
) -> Result<ModeAssessment> {
    let mode_scenario = with_section(scenario, cable, &section)?;
    let coefficients = mode_scenario.coefficients();
    let normal_speeds: Vec<f64> = params
        .wind_speeds
        .iter()
        .map(|u| u * normal_wind.speed_ratio)
        .collect();
    let unstable = member_instability(members, cable, &section, &normal_speeds, params, rule)?;
    let share = |count: usize| count as f64 / members.len() as f64;
    let speeds = params
        .wind_speeds
        .iter()
        .enumerate()
        .map(|(k, &wind_speed)| {
            let normal = normal_speeds[k];
            let verdict = |outcome| SpeedVerdict {
                wind_speed,
                normal_wind_speed: normal,
                reduced_velocity: wind_speed / (section.frequency_out_of_plane * cable.diameter),
                outcome,
                probability_unstable: (!members.is_empty())
                    .then(|| share(unstable.iter().filter(|m| m[k]).count())),
            };
            let Some((phi0, carrying)) =
                rivulet_at(rule, &mode_scenario, cable, &section, normal, params)?
            else {
                return Ok(verdict(SpeedOutcome::NoEquilibrium));
            };
            let point = OperatingPoint {
                wind_speed: normal,
                characteristic_radius: params.characteristic_radius,
                phi0,
            };
            let analysis = StabilityProblem::new(carrying, coefficients).analyse(point)?;
            let required = required_damping(&carrying, coefficients, point, params.damping_search)?;
            Ok(verdict(SpeedOutcome::Analysed {
                phi0,
                rivulet_mass: carrying.rivulet_mass,
                stability_index: analysis.stability_index(),
                mode_character: analysis.mode_character(),
                required,
            }))
        })
        .collect::<Result<Vec<_>>>()?;
    let probability_at_risk = (!members.is_empty())
        .then(|| share(unstable.iter().filter(|m| m.iter().any(|&u| u)).count()));
    Ok(ModeAssessment {
        section,
        speeds,
        probability_at_risk,
    })
}
