//! The strip model of a cable in time at one wind speed: the nonlinear quasi-steady equations of
//! every strip projected on the modes (`cable_coupled::strips`), from the static equilibrium with
//! a small start in one mode, with the energy balance of the run.

use cable_coupled::{StripDynamics, run_strips};
use cable_linear::StripModel;
use serde::{Deserialize, Serialize};

use super::super::AssessParams;
use super::super::cable::Cable;
use super::{CableStrips, StripParams};
use crate::Scenario;
use crate::error::{Result, require};

/// How a run is made.
#[derive(Debug, Clone, Copy, PartialEq, Serialize, Deserialize)]
#[non_exhaustive]
pub struct StripRunParams {
    /// Duration, s.
    pub duration: f64,
    /// The time step, s; `None`: a fortieth of the period of the fastest eigenvalue of the
    /// linear strip model at the speed.
    pub step: Option<f64>,
    /// The start: this displacement, m, of the first mode in plane on top of the static
    /// equilibrium.
    pub start: f64,
    /// Record every this many steps.
    pub record_every: usize,
}

impl Default for StripRunParams {
    /// 60 s, the automatic step, a start of 1 mm, every 10th step recorded.
    fn default() -> Self {
        Self {
            duration: 60.0,
            step: None,
            start: 1e-3,
            record_every: 10,
        }
    }
}

impl StripRunParams {
    /// These parameters for `duration` s.
    #[must_use]
    pub fn with_duration(self, duration: f64) -> Self {
        Self { duration, ..self }
    }

    /// These parameters with the time step `step` s.
    #[must_use]
    pub fn with_step(self, step: f64) -> Self {
        Self {
            step: Some(step),
            ..self
        }
    }
}

/// A run of the strip model.
#[derive(Debug, Clone, PartialEq, Serialize, Deserialize)]
pub struct StripTimeRun {
    /// The free-stream speed, m/s.
    pub wind_speed: f64,
    /// The mode numbers.
    pub modes: Vec<u32>,
    /// The step used, s.
    pub step: f64,
    /// The recorded times, s.
    pub times: Vec<f64>,
    /// Each mode's out-of-plane amplitude a_n at each recorded time, m (mode-major).
    pub out_of_plane: Vec<Vec<f64>>,
    /// Each mode's in-plane amplitude b_n, m.
    pub in_plane: Vec<Vec<f64>>,
    /// The static equilibrium's a_n then b_n, m (the run starts from it, with the first in-plane
    /// mode displaced by the start).
    pub equilibrium: Vec<f64>,
    /// The share of the span that carries a rivulet.
    pub wet_fraction: f64,
    /// max |E(T) - E(0) - W(T)| relative to the largest energy change or work of the run.
    pub energy_residual: f64,
    /// The leading eigenvalue's real part of the linear strip model at this speed, 1/s.
    pub linear_growth_rate: f64,
}

impl StripTimeRun {
    /// The modal amplitudes' distance from the static equilibrium at each recorded time, m
    /// (the Euclidean norm over modes and planes).
    pub fn deviation(&self) -> Vec<f64> {
        (0..self.times.len())
            .map(|k| {
                self.out_of_plane
                    .iter()
                    .chain(&self.in_plane)
                    .zip(&self.equilibrium)
                    .map(|(a, rest)| (a[k] - rest).powi(2))
                    .sum::<f64>()
                    .sqrt()
            })
            .collect()
    }

    /// The growth rate of the deviation's envelope between the recorded times `from` and `to`
    /// (s): ln(peak over the last tenth of the window / peak over its first tenth) over the time
    /// between, 1/s.
    pub fn envelope_growth(&self, from: f64, to: f64) -> f64 {
        let deviation = self.deviation();
        let tenth = 0.1 * (to - from);
        let peak = |a: f64, b: f64| {
            self.times
                .iter()
                .zip(&deviation)
                .filter(|(t, _)| (a..=b).contains(*t))
                .map(|(_, d)| *d)
                .fold(0.0, f64::max)
        };
        (peak(to - tenth, to) / peak(from, from + tenth)).ln() / (to - from - tenth)
    }
}

/// Run the strip model of `cable` in time at the free-stream speed `wind_speed` (m/s).
///
/// # Errors
/// As [`super::assess_cable_strips`]; a run parameter out of range; a state that leaves the
/// coefficient set or blows up.
pub fn strip_run(
    scenario: &Scenario,
    cable: &Cable,
    params: &AssessParams,
    strip: &StripParams,
    wind_speed: f64,
    run: &StripRunParams,
) -> Result<StripTimeRun> {
    require(
        "wind speed",
        wind_speed,
        wind_speed.is_finite() && wind_speed > 0.0,
        "finite and > 0",
    )?;
    require(
        "run duration (s)",
        run.duration,
        run.duration.is_finite() && run.duration > 0.0,
        "finite and > 0",
    )?;
    require("run start (m)", run.start, run.start.is_finite(), "finite")?;
    // the strips at this one speed (a rain's film is computed over the speeds assessed)
    let params = params.clone().with_wind_speeds(vec![wind_speed]);
    let built = CableStrips::new(scenario, cable, &params, strip)?;
    let modes = built.modes().to_vec();
    let linear = StripModel::new(built.linear(wind_speed)?, modes.clone())?.analyse()?;
    let fastest = linear
        .eigenvalues
        .iter()
        .map(|l| l.norm())
        .fold(0.0, f64::max);
    let step = run
        .step
        .unwrap_or(std::f64::consts::TAU / (40.0 * fastest.max(f64::MIN_POSITIVE)));
    let strips = built.dynamic(wind_speed)?;
    let wet = strips
        .iter()
        .filter(|s| s.rivulet_angle.is_some())
        .fold(0.0, |total, s| total + s.length);
    let dynamics = StripDynamics::new(strips, modes.clone(), scenario.coefficients())?;
    let rest = dynamics.equilibrium()?;
    let m = modes.len();
    let mut start = rest.clone();
    start[m] += run.start;
    let result = run_strips(
        &dynamics,
        start,
        run.duration,
        step,
        run.record_every.max(1),
    )?;
    let column = |k: usize| -> Vec<f64> { result.states.iter().map(|s| s[k]).collect() };
    Ok(StripTimeRun {
        wind_speed,
        modes: modes.iter().map(|m| m.number).collect(),
        step,
        out_of_plane: (0..m).map(column).collect(),
        in_plane: (m..2 * m).map(column).collect(),
        equilibrium: rest.rows(0, 2 * m).iter().copied().collect(),
        wet_fraction: wet / cable.length,
        energy_residual: result.energy_residual(),
        linear_growth_rate: linear.growth_rate(),
        times: result.times,
    })
}
