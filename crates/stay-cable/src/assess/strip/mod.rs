//! A whole cable, not a section: the strip model along the span (`cable_linear::strip`).
//!
//! The cable is cut into N strips of equal length, their midpoints s_j (arc length from the upper
//! anchorage) the stations. Each strip is the section model of its station:
//!
//! * **its inclination** theta_j = theta + atan((m g cos(theta) / T)(L / 2 - s_j)): the slope of
//!   the parabolic sag m g cos(theta) s (L - s) / (2 T) below the chord (none with
//!   [`StripParams::sag`] off);
//! * **its wind**: the free-stream speed at its height z_j = z_deck + (L - s_j) sin(theta) (the
//!   chord's; the sag's few metres left out) from the [`WindProfile`], U(z) = U (z / z_ref)^a or
//!   U ln(z / z_0) / ln(z_ref / z_0) with U the speed at the reference height, and its normal
//!   component by the independence principle at theta_j (`Cable::normal_wind`);
//! * **its rivulet**: the cable's assumed mass m_r at the frictionless equilibrium phi0 of the
//!   strip's normal speed (the scenario's rule for the strip's section), or the rain's (below); a
//!   strip whose normal wind holds no rivulet (no equilibrium, no upper rivulet of the film), or
//!   that lies outside [`StripParams::wet_span`], is dry:
//!   the plain cylinder's drag (the set's C_d with the rivulet on the lee axis, 180 degrees),
//!   no lift, no rivulet coordinate.
//!
//! The modes are the cable's ([`super::shapes`]: strings, Irvine's symmetric in-plane modes with
//! sag) with the frequencies and damping ratios the section model uses. The strip model's
//! eigenvalues are in 1/s; each mode's index Lambda_n = Re(lambda) / omega_x,n is the section
//! model's Lambda in that mode's time, so the two can be set side by side.
//!
//! **One rivulet, one friction.** The section model gives each mode its own rivulet friction,
//! c_phi = 2 zeta_phi m_r R omega_x of that mode ([`super::Damping`]); the strips carry one
//! rivulet, so one c_phi, the lowest assessed mode's. With a single mode the strip model of a
//! uniform cable is the section model exactly (tests/strip.rs); with several, a higher mode's
//! rivulet is less damped here than in its section.
//!
//! A rivulet formed by rain ([`super::RivuletInput::Rain`]) is the film rule's upper rivulet at
//! each strip's normal speed, from the film at a few stations along the span (each with its own
//! drainage film, which grows down the cable), interpolated between them (`build.rs`); the film
//! rule's one-way or both-ways coupling applies at each station.

mod build;
mod partial;
mod run;

use cable_linear::{ModalPlane, StripModel, StructuralMode};
use rayon::prelude::*;
use serde::{Deserialize, Serialize};

use super::AssessParams;
use super::cable::Cable;
use super::damping::{RequiredDamping, search_ratio};
use crate::Scenario;
use crate::error::{Result, require};
use crate::experiments::linear::RIVULET_MODE_CHARACTER;
use build::CableStrips;

pub use partial::{CriticalWetLength, WetPlacement, critical_wet_length};
pub use run::{StripRunParams, StripTimeRun, strip_run};

/// The mean wind's variation with height.
#[derive(Debug, Clone, Copy, PartialEq, Serialize, Deserialize)]
pub enum WindProfile {
    /// The same speed at every height.
    Uniform,
    /// U(z) = U_ref (z / z_ref)^exponent.
    PowerLaw {
        /// The exponent a (0.10-0.16 over open water and country, 0.22-0.30 over towns).
        exponent: f64,
    },
    /// U(z) = U_ref ln(z / z_0) / ln(z_ref / z_0).
    Logarithmic {
        /// The roughness length z_0, m.
        roughness_length: f64,
    },
}

impl WindProfile {
    /// U(z) / U(z_ref) at height `height` (m) for reference height `reference` (m).
    pub fn ratio(&self, height: f64, reference: f64) -> f64 {
        match *self {
            Self::Uniform => 1.0,
            Self::PowerLaw { exponent } => (height / reference).powf(exponent),
            Self::Logarithmic { roughness_length } => {
                (height / roughness_length).ln() / (reference / roughness_length).ln()
            }
        }
    }
}

impl std::str::FromStr for WindProfile {
    type Err = crate::StayCableError;

    /// `uniform`, `power:A` (the exponent) or `log:Z0` (the roughness length, m); the numbers are
    /// checked when the strips are built ([`StripParams`]).
    fn from_str(text: &str) -> Result<Self> {
        let unknown = || crate::StayCableError::UnknownWindProfile {
            given: text.to_owned(),
        };
        let number = |value: &str| value.trim().parse::<f64>().map_err(|_| unknown());
        match text.trim().split_once(':') {
            None if text.trim() == "uniform" => Ok(Self::Uniform),
            Some(("power", a)) => Ok(Self::PowerLaw {
                exponent: number(a)?,
            }),
            Some(("log", z0)) => Ok(Self::Logarithmic {
                roughness_length: number(z0)?,
            }),
            _ => Err(unknown()),
        }
    }
}

/// How the strip model is built.
#[derive(Debug, Clone, Copy, PartialEq, Serialize, Deserialize)]
#[non_exhaustive]
pub struct StripParams {
    /// The number of strips N.
    pub strips: usize,
    /// The wind profile.
    pub profile: WindProfile,
    /// The height at which the assessed wind speeds are given, m.
    pub reference_height: f64,
    /// The height of the lower anchorage above the ground or water, m.
    pub deck_height: f64,
    /// Whether the sag changes the strips' inclination.
    pub sag: bool,
    /// The part of the span that can carry a rivulet, as (from, to) in arc length from the upper
    /// anchorage, m; `None`: all of it.
    pub wet_span: Option<(f64, f64)>,
    /// The plain cylinder's drag coefficient on a dry strip; `None`: the set's C_d at 180 degrees.
    pub dry_drag_coefficient: Option<f64>,
}

impl Default for StripParams {
    /// 40 strips (the convergence test's choice: Lambda within 1e-3 of its limit relative to the
    /// mode's frequency), a uniform wind given at 10 m, the lower anchorage at 10 m, with sag,
    /// wet over the whole span, the set's plain drag.
    fn default() -> Self {
        Self {
            strips: 40,
            profile: WindProfile::Uniform,
            reference_height: 10.0,
            deck_height: 10.0,
            sag: true,
            wet_span: None,
            dry_drag_coefficient: None,
        }
    }
}

impl StripParams {
    /// These parameters with `strips` strips.
    #[must_use]
    pub fn with_strips(self, strips: usize) -> Self {
        Self { strips, ..self }
    }

    /// These parameters with the wind profile `profile` given at `reference_height` (m) over a
    /// lower anchorage at `deck_height` (m).
    #[must_use]
    pub fn with_profile(
        self,
        profile: WindProfile,
        reference_height: f64,
        deck_height: f64,
    ) -> Self {
        Self {
            profile,
            reference_height,
            deck_height,
            ..self
        }
    }

    /// These parameters with a rivulet possible only on `from`-`to` (m from the upper anchorage).
    #[must_use]
    pub fn with_wet_span(self, from: f64, to: f64) -> Self {
        Self {
            wet_span: Some((from, to)),
            ..self
        }
    }

    /// These parameters with or without the sag's change of inclination.
    #[must_use]
    pub fn with_sag(self, sag: bool) -> Self {
        Self { sag, ..self }
    }

    fn validate(&self, cable: &Cable) -> Result<()> {
        // the midpoint sums of the modal projection are exact for products of shapes only while
        // every mode number is below N: mode N or higher aliases onto a lower one
        let highest = cable.modes.iter().copied().max().unwrap_or(1) as usize;
        require(
            "strips",
            self.strips as f64,
            self.strips > highest,
            "more than the highest mode assessed (fewer strips alias its shape onto a lower mode's)",
        )?;
        for (name, value) in [
            ("reference height (m)", self.reference_height),
            ("deck height (m)", self.deck_height),
        ] {
            require(
                name,
                value,
                value.is_finite() && value > 0.0,
                "finite and > 0",
            )?;
        }
        match self.profile {
            WindProfile::Uniform => {}
            WindProfile::PowerLaw { exponent } => require(
                "wind profile exponent",
                exponent,
                exponent.is_finite() && (0.0..=1.0).contains(&exponent),
                "in [0, 1]",
            )?,
            WindProfile::Logarithmic { roughness_length } => require(
                "roughness length (m)",
                roughness_length,
                roughness_length.is_finite()
                    && roughness_length > 0.0
                    && roughness_length < self.deck_height.min(self.reference_height),
                "finite, > 0 and below the deck and reference heights",
            )?,
        }
        if let Some((from, to)) = self.wet_span {
            require(
                "wet span start (m)",
                from,
                from.is_finite() && from >= 0.0 && from < cable.length,
                "from 0 to below the cable's length",
            )?;
            require(
                "wet span end (m)",
                to,
                to.is_finite() && to > from && to <= cable.length,
                "above its start, up to the cable's length",
            )?;
        }
        if let Some(cd) = self.dry_drag_coefficient {
            require(
                "dry drag coefficient",
                cd,
                cd.is_finite() && cd >= 0.0,
                "finite and >= 0",
            )?;
        }
        Ok(())
    }
}

/// The strip model's answer at one wind speed.
#[derive(Debug, Clone, PartialEq, Serialize, Deserialize)]
pub struct StripSpeed {
    /// U at the reference height, m/s.
    pub wind_speed: f64,
    /// max Re(lambda), 1/s.
    pub growth_rate: f64,
    /// The leading eigenvalue's structural mode (its number) and plane (0 out of plane, 1 in
    /// plane), by its largest share.
    pub leading_mode: (u32, usize),
    /// The leading eigenvalue's frequency Im(lambda) / 2 pi, Hz.
    pub leading_frequency: f64,
    /// The leading eigenvalue's rivulet share (> 0.9: a rivulet mode).
    pub leading_rivulet_share: f64,
    /// Lambda_n = Re(lambda) / omega_x,n of the most unstable eigenvalue led by each mode, in the
    /// order of the cable's modes (NaN only if the model has fewer pairs than modes).
    pub mode_indices: Vec<f64>,
    /// The share of the span that carries a rivulet.
    pub wet_fraction: f64,
    /// The leading eigenvalue's |phi| along the span (largest 1), one value per strip.
    pub rivulet_amplitude: Vec<f64>,
    /// The smallest damping ratio, the same for every mode in both planes, at which no mode leads
    /// a growing eigenvalue (the modal system's requirement; `None` where it is stable with the
    /// cable's own damping or with none).
    pub required_damping: RequiredDamping,
}

impl StripSpeed {
    /// Unstable: some eigenvalue grows.
    pub fn is_unstable(&self) -> bool {
        self.growth_rate > 0.0
    }

    /// Led by a rivulet mode.
    pub fn is_rivulet_mode(&self) -> bool {
        self.leading_rivulet_share > RIVULET_MODE_CHARACTER
    }
}

/// A cable assessed with strips.
#[derive(Debug, Clone, PartialEq, Serialize, Deserialize)]
pub struct StripAssessment {
    /// The cable's name.
    pub cable: String,
    /// The parameters.
    pub params: StripParams,
    /// The mode numbers, in order.
    pub modes: Vec<u32>,
    /// The stations s_j (m from the upper anchorage).
    pub stations: Vec<f64>,
    /// One entry per assessed wind speed.
    pub speeds: Vec<StripSpeed>,
}

impl StripAssessment {
    /// The ranges [U_a, U_b] of consecutive unstable speeds in which mode `index` (in the order of
    /// the modes) has Lambda_n > 0, m/s.
    pub fn unstable_ranges(&self, index: usize) -> Vec<(f64, f64)> {
        super::ranges_where(self.speeds.iter().map(|speed| {
            let unstable = speed.mode_indices.get(index).is_some_and(|&l| l > 0.0);
            (speed.wind_speed, unstable)
        }))
    }
}

/// Assess `cable` with the strip model over `params.wind_speeds` (free-stream speeds at the
/// reference height), with the coefficient set and equilibrium rule of `scenario`.
///
/// # Errors
/// A cable field, assessment or strip parameter out of range; a rain the film refuses; a strip
/// section the linear model refuses; a set without C_d at 180 degrees when no dry drag is given.
pub fn assess_cable_strips(
    scenario: &Scenario,
    cable: &Cable,
    params: &AssessParams,
    strip: &StripParams,
) -> Result<StripAssessment> {
    let built = CableStrips::new(scenario, cable, params, strip)?;
    let modes = built.modes().to_vec();
    let speeds = params
        .wind_speeds
        .par_iter()
        .map(|&wind_speed| {
            let strips = built.linear(wind_speed)?;
            // a fold: an empty f64 sum is -0
            let wet = strips
                .iter()
                .filter(|s| s.has_rivulet)
                .fold(0.0, |total, s| total + s.length);
            let model = StripModel::new(strips.clone(), modes.clone())?;
            let analysis = model.analyse()?;
            let mut verdict = speed_verdict(wind_speed, &modes, &analysis, wet / cable.length);
            if verdict.mode_indices.iter().any(|&l| l > 0.0) {
                verdict.required_damping = search_ratio(params.damping_search, |ratio| {
                    let damped = modes.iter().map(|m| with_damping(*m, ratio)).collect();
                    let analysis = StripModel::new(strips.clone(), damped)?.analyse()?;
                    Ok(led_stable(&analysis, modes.len()))
                })?;
            }
            Ok(verdict)
        })
        .collect::<Result<Vec<_>>>()?;
    Ok(StripAssessment {
        cable: cable.name.clone(),
        params: *strip,
        modes: cable.modes.clone(),
        stations: built.stations(),
        speeds,
    })
}

/// `mode` with the damping ratio `ratio` in both planes.
fn with_damping(mode: StructuralMode, ratio: f64) -> StructuralMode {
    let set = |plane: ModalPlane| ModalPlane {
        damping_ratio: ratio,
        ..plane
    };
    StructuralMode {
        out_of_plane: set(mode.out_of_plane),
        in_plane: set(mode.in_plane),
        ..mode
    }
}

/// No mode leads a growing eigenvalue (the still-cable rivulet, which no structural damping
/// reaches, is left out). The pairs are computed from the largest real part down until every mode
/// leads one, so a growing pair that was not computed is below a computed leader that grows.
fn led_stable(analysis: &cable_linear::StripAnalysis, modes: usize) -> bool {
    analysis
        .mode_leaders(modes)
        .iter()
        .all(|leader| leader.is_none_or(|c| c.eigenvalue.re < 0.0))
}

/// The verdict of one speed's analysis.
fn speed_verdict(
    wind_speed: f64,
    modes: &[StructuralMode],
    analysis: &cable_linear::StripAnalysis,
    wet_fraction: f64,
) -> StripSpeed {
    let mode_indices = analysis
        .mode_leaders(modes.len())
        .iter()
        .zip(modes)
        .map(|(leader, mode)| {
            leader.map_or(f64::NAN, |c| {
                c.eigenvalue.re / mode.out_of_plane.circular_frequency
            })
        })
        .collect();
    let leading = analysis.leading.first();
    let (index, plane) = leading.map_or((0, 0), cable_linear::ModeContent::dominant_mode);
    StripSpeed {
        wind_speed,
        growth_rate: analysis.growth_rate(),
        leading_mode: (modes[index].number, plane),
        leading_frequency: leading.map_or(f64::NAN, |c| c.eigenvalue.im / std::f64::consts::TAU),
        leading_rivulet_share: leading.map_or(f64::NAN, |c| c.rivulet_share),
        mode_indices,
        wet_fraction,
        rivulet_amplitude: leading
            .map(|c| c.rivulet_amplitude.clone())
            .unwrap_or_default(),
        required_damping: RequiredDamping::None,
    }
}
