//! The validation against the measured sub-critical cylinder (`experiments::validation`): the
//! verdict of a value against a band, and a short run judged on every target.
#![allow(clippy::unwrap_used, clippy::expect_used, clippy::panic)]

use stay_cable::Scenario;
use stay_cable::aero_data::measured::{Quantity, validation_targets};
use stay_cable::experiments::validation::{BandVerdict, band_verdict, validate_plain_cylinder};
use stay_cable::experiments::vortex::Averaging;

#[test]
fn a_value_is_within_a_band_when_its_interval_meets_it() {
    assert_eq!(band_verdict(1.0, 0.0, 1.05, 1.22), BandVerdict::Below);
    assert_eq!(band_verdict(1.0, 0.06, 1.05, 1.22), BandVerdict::Within);
    assert_eq!(band_verdict(1.3, 0.05, 1.05, 1.22), BandVerdict::Above);
    assert_eq!(band_verdict(1.25, 0.05, 1.05, 1.22), BandVerdict::Within);
    assert_eq!(band_verdict(-1.9, 0.1, -1.35, -1.0), BandVerdict::Below);
    assert_eq!(
        band_verdict(f64::NAN, 0.0, 0.0, 1.0),
        BandVerdict::NotAvailable
    );
}

/// A short run (0.1 s start-up, 0.3 s averaged at 0.1 R/U): one row per target, in their
/// order, the separation angle where Thwaites puts it on a shedding cylinder and the suction
/// peak on the upper side.
#[test]
fn a_short_plain_run_is_judged_on_every_target() {
    let light = Scenario::paper_light().unwrap();
    let mut vortex = *light.vortex();
    vortex.params = vortex.params.with_time_step(0.1);
    let scenario = light.with_vortex(vortex).unwrap();
    let v = validate_plain_cylinder(
        &scenario,
        Averaging {
            transient: 0.1,
            average: 0.3,
        },
        72,
    )
    .unwrap();
    let targets = validation_targets().unwrap();
    assert_eq!(v.rows.len(), targets.len());
    for (row, target) in v.rows.iter().zip(&targets) {
        assert_eq!(row.quantity, target.quantity);
        assert!(row.model.is_finite() || row.verdict == BandVerdict::NotAvailable);
    }
    let value = |q: Quantity| v.rows.iter().find(|r| r.quantity == q).unwrap().model;
    let separation = value(Quantity::SeparationAngle).to_degrees();
    assert!((60.0..105.0).contains(&separation), "{separation}");
    let peak = value(Quantity::SuctionPeakAngle).to_degrees();
    assert!((30.0..=180.0).contains(&peak), "{peak}");
    assert!(value(Quantity::SuctionPeakCoefficient) < -0.5);
    assert!(value(Quantity::BasePlateauDeviation) >= 0.0);
    assert!(
        (1.2e5..1.35e5).contains(&v.reynolds_number),
        "{}",
        v.reynolds_number
    );
    assert_eq!(v.measured.len(), 18 + 18 + 18);
}
