//! Validation of the vortex method (Section 4, eqs. 41-47) against the sub-critical smooth
//! cylinder: the plain section's mean C_d, Strouhal number (the spectral peak of the lift, the
//! estimator experiments quote), base pressure, rms lift, separation angle, suction peak and base
//! plateau, each against its band in [`aero_data::measured::validation_targets`] (every band
//! resting on tagged secondary quotes or third-party digitisations, docs/vortex2d.md "Against
//! measurements"), and the agreement of the two routes to the drag, the surface pressure's and the
//! library's.
//!
//! A quantity agrees when its 95 % interval meets the band; where it has no interval (the peak's
//! St, the angle of the suction peak, the plateau's deviation) the value itself must lie in it.

use aero_data::measured::{CpPoint, Quantity, ValidationTarget, cp_distributions};
use serde::Serialize;
use vortex2d::pressure::{SurfacePressure, fixed_body_with_pressure};
use vortex2d::{Averaging, Flow, MeanEstimate};

use super::vortex::PAPER_WIND_SPEED;
use crate::error::Result;
use crate::{FixedBodyRun, Scenario};

/// How a model value stands against its band.
#[derive(Debug, Clone, Copy, PartialEq, Eq, Serialize)]
#[serde(rename_all = "snake_case")]
pub enum BandVerdict {
    /// Its interval (or the value, without one) meets the band.
    Within,
    /// Wholly below the band.
    Below,
    /// Wholly above it.
    Above,
    /// The run gave no value (a record too short for a spectrum).
    NotAvailable,
}

/// The verdict of a value `model` with 95 % half-width `ci95` (0 for none) against [low, high].
pub fn band_verdict(model: f64, ci95: f64, low: f64, high: f64) -> BandVerdict {
    if !model.is_finite() {
        BandVerdict::NotAvailable
    } else if model + ci95 < low {
        BandVerdict::Below
    } else if model - ci95 > high {
        BandVerdict::Above
    } else {
        BandVerdict::Within
    }
}

/// One validated quantity.
#[derive(Debug, Clone, PartialEq, Serialize)]
pub struct ValidationRow {
    /// The quantity (angles in radians).
    pub quantity: Quantity,
    /// The model's value.
    pub model: f64,
    /// Its 95 % half-width, where it has one.
    pub model_ci95: Option<f64>,
    /// The band.
    pub low: f64,
    /// See `low`.
    pub high: f64,
    /// What the band rests on.
    pub basis: String,
    /// The verdict.
    pub verdict: BandVerdict,
}

/// The plain cylinder's run, its mean surface pressure, the validated quantities and the
/// measured distributions they are drawn against.
#[derive(Debug, Clone)]
pub struct Validation {
    /// The fixed-body run.
    pub run: FixedBodyRun,
    /// Its mean surface pressure and wall shear.
    pub pressure: SurfacePressure,
    /// One row per band of the targets, in their order.
    pub rows: Vec<ValidationRow>,
    /// The measured mean C_p distributions.
    pub measured: Vec<CpPoint>,
    /// U D / nu of the run (air at 20 degrees C).
    pub reynolds_number: f64,
}

/// The two routes to the drag must agree to this (pressure drag minus the library's, per step).
pub const DRAG_GAP_TOLERANCE: f64 = 0.01;

/// The largest |C_p - C_pb| on the upper side from `separation` (rad) to the base.
fn plateau_deviation(pressure: &SurfacePressure, separation: f64) -> f64 {
    let base = pressure.base().mean;
    pressure
        .upper_side()
        .filter(|(phi, _)| *phi >= separation)
        .map(|(_, cp)| (cp.mean - base).abs())
        .fold(0.0, f64::max)
}

/// The model's value and interval of `quantity`.
fn model_value(
    quantity: Quantity,
    run: &FixedBodyRun,
    pressure: &SurfacePressure,
) -> (f64, Option<f64>) {
    let with_ci = |m: MeanEstimate| (m.mean, Some(m.ci95));
    let [upper, lower] = run.diagnostics.zeta;
    let separation = 0.5 * (upper.mean + lower.mean);
    match quantity {
        Quantity::MeanDragCoefficient => with_ci(run.drag),
        Quantity::StrouhalNumber => (run.strouhal.map_or(f64::NAN, |s| s.peak), None),
        Quantity::BasePressureCoefficient => with_ci(pressure.base()),
        Quantity::RmsLiftCoefficient => with_ci(run.lift_rms),
        // the two sides' mean; its half-width the mean of theirs (they are not independent)
        Quantity::SeparationAngle => (separation, Some(0.5 * (upper.ci95 + lower.ci95))),
        Quantity::SuctionPeakCoefficient => with_ci(pressure.upper_suction_peak().1),
        Quantity::SuctionPeakAngle => (pressure.upper_suction_peak().0, None),
        Quantity::BasePlateauDeviation => (plateau_deviation(pressure, separation), None),
    }
}

/// The rows of `run` and `pressure` against `targets`.
pub fn validation_rows(
    run: &FixedBodyRun,
    pressure: &SurfacePressure,
    targets: &[ValidationTarget],
) -> Vec<ValidationRow> {
    targets
        .iter()
        .map(|t| {
            let (model, ci95) = model_value(t.quantity, run, pressure);
            ValidationRow {
                quantity: t.quantity,
                model,
                model_ci95: ci95,
                low: t.low,
                high: t.high,
                basis: t.basis.clone(),
                verdict: band_verdict(model, ci95.unwrap_or(0.0), t.low, t.high),
            }
        })
        .collect()
}

/// Run the scenario's plain section (its vortex parameters, Thwaites on both sides) at the
/// paper's 10.5 m/s for `averaging`, sample the surface pressure at `points` angles, and judge it.
///
/// # Errors
/// The vortex run's errors; [`crate::StayCableError::Aero`] if the embedded references do not
/// parse.
pub fn validate_plain_cylinder(
    scenario: &Scenario,
    averaging: Averaging,
    points: usize,
) -> Result<Validation> {
    let flow = Flow::new(scenario.cable().air_density, PAPER_WIND_SPEED);
    let params = scenario.vortex().params.with_plain_cylinder();
    let (run, pressure) =
        fixed_body_with_pressure(scenario.plain_body()?, params, flow, averaging, points)?;
    let targets = aero_data::measured::validation_targets()?;
    let rows = validation_rows(&run, &pressure, &targets);
    Ok(Validation {
        run,
        pressure,
        rows,
        measured: cp_distributions()?,
        reynolds_number: PAPER_WIND_SPEED * scenario.cable().diameter
            / film::mean_load::AIR_KINEMATIC_VISCOSITY,
    })
}
