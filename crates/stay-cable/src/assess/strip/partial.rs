//! A rivulet over part of the span: how long must it be for a mode to go unstable?
//!
//! At one wind speed the strips are wetted only on a stretch of whole strips placed along the span
//! ([`WetPlacement`]); the rest is dry (a strip whose wind holds no rivulet stays dry inside the
//! stretch too). Lambda_n is computed for a stretch of 1, 2, ... N strips and the first length at
//! which mode n's Lambda_n is positive is the answer, to one strip's length (the strips'
//! resolution). Lambda_n need not grow with the length (a wet stretch can damp a mode), so every
//! length is computed until the first unstable one.

use serde::{Deserialize, Serialize};

use super::super::AssessParams;
use super::super::cable::Cable;
use super::{CableStrips, StripParams, speed_verdict};
use crate::Scenario;
use crate::error::{Result, require};
use cable_linear::StripModel;

/// Where along the span the wet stretch lies.
#[derive(Debug, Clone, Copy, PartialEq, Eq, Serialize, Deserialize)]
pub enum WetPlacement {
    /// From the lower anchorage up (the drainage film's water grows down the cable).
    FromLowerAnchorage,
    /// Centred on mid-span.
    Centred,
    /// From the upper anchorage down.
    FromUpperAnchorage,
}

impl WetPlacement {
    /// The stretch of length `wet` (m) on a cable of length `length` (m), as (from, to) in arc
    /// length from the upper anchorage.
    pub fn span(self, wet: f64, length: f64) -> (f64, f64) {
        match self {
            Self::FromLowerAnchorage => (length - wet, length),
            Self::Centred => (0.5 * (length - wet), 0.5 * (length + wet)),
            Self::FromUpperAnchorage => (0.0, wet),
        }
    }

    /// In words, for tables.
    pub fn name(self) -> &'static str {
        match self {
            Self::FromLowerAnchorage => "from the lower anchorage",
            Self::Centred => "centred",
            Self::FromUpperAnchorage => "from the upper anchorage",
        }
    }
}

/// The shortest wet stretch that makes a mode unstable.
#[derive(Debug, Clone, Copy, PartialEq, Serialize, Deserialize)]
pub struct CriticalWetLength {
    /// The stretch's length, m (to one strip's length).
    pub length: f64,
    /// As a share of the span.
    pub fraction: f64,
    /// Lambda_n with that stretch wet.
    pub stability_index: f64,
}

/// The shortest stretch placed by `placement` that makes mode `index` (in the order of the
/// cable's modes) unstable at the free-stream speed `wind_speed` (m/s); `None` if no stretch up
/// to the whole span does.
///
/// # Errors
/// As [`super::assess_cable_strips`]; a mode index out of range.
pub fn critical_wet_length(
    scenario: &Scenario,
    cable: &Cable,
    params: &AssessParams,
    strip: &StripParams,
    wind_speed: f64,
    index: usize,
    placement: WetPlacement,
) -> Result<Option<CriticalWetLength>> {
    require(
        "mode index",
        index as f64,
        index < cable.modes.len(),
        "below the number of assessed modes",
    )?;
    // the strips (a rain's films included) are built once; each stretch only wets some of them
    let at_speed = params.clone().with_wind_speeds(vec![wind_speed]);
    let built = CableStrips::new(scenario, cable, &at_speed, strip)?;
    let modes = built.modes();
    let width = cable.length / strip.strips as f64;
    let lambda = |strips_wet: usize| -> Result<f64> {
        let (from, to) = placement.span(strips_wet as f64 * width, cable.length);
        // the stretch takes in the stations of its strips (a hair inside their edges), within
        // the wet span the strip parameters allow
        let inside = (from + 0.25 * width)..=(to - 0.25 * width);
        let strips = built.linear_where(wind_speed, &|s| inside.contains(&s))?;
        let analysis = StripModel::new(strips, modes.to_vec())?.analyse()?;
        Ok(speed_verdict(wind_speed, modes, &analysis, f64::NAN).mode_indices[index])
    };
    for count in 1..=strip.strips {
        let value = lambda(count)?;
        if value > 0.0 {
            let wet = count as f64 * width;
            return Ok(Some(CriticalWetLength {
                length: wet,
                fraction: wet / cable.length,
                stability_index: value,
            }));
        }
    }
    Ok(None)
}
