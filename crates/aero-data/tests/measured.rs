//! The embedded measured references (`aero_data::measured`): every file parses, every row says
//! where it was read, and the distributions are what a cylinder's mean pressure must be.
#![allow(clippy::unwrap_used, clippy::expect_used, clippy::panic)]

use aero_data::measured::{Quantity, cp_distributions, references, validation_targets};

#[test]
fn every_reference_has_its_provenance_and_a_consistent_band() {
    let rows = references().unwrap();
    assert!(rows.len() >= 10);
    for r in &rows {
        assert!(!r.source.is_empty() && !r.read_where.is_empty(), "{r:?}");
        assert!(r.value.is_finite(), "{r:?}");
        if let (Some(low), Some(high)) = (r.band_low, r.band_high) {
            assert!(low <= high, "{r:?}");
            assert!((low..=high).contains(&r.value), "{r:?}");
        }
    }
    let separation = rows
        .iter()
        .find(|r| r.quantity == Quantity::SeparationAngle)
        .unwrap();
    assert!((separation.value - 78f64.to_radians()).abs() < 1e-12);
}

/// A mean C_p at the front stagnation point of a low-Mach flow is 1 (1.016 at Stanton's M =
/// 0.255): the first point of each set, 9 degrees from the front or at it, lies in 0.9-1.05, and
/// the base pressure is suction. Stanton's stored values, on rho V^2, would read 0.51.
#[test]
fn every_distribution_starts_near_stagnation_and_ends_in_suction() {
    let points = cp_distributions().unwrap();
    let mut sets: Vec<&str> = points.iter().map(|p| p.set.as_str()).collect();
    sets.dedup();
    assert_eq!(sets.len(), 3, "{sets:?}");
    for set in sets {
        let members: Vec<_> = points.iter().filter(|p| p.set == set).collect();
        let (first, last) = (members[0], members[members.len() - 1]);
        assert!(first.angle < 10f64.to_radians(), "{set}");
        assert!(
            (0.9..1.05).contains(&first.pressure_coefficient),
            "{set}: {}",
            first.pressure_coefficient
        );
        assert!(last.angle > 179f64.to_radians(), "{set}");
        assert!((-1.3..-0.7).contains(&last.pressure_coefficient), "{set}");
        assert!(members.windows(2).all(|w| w[0].angle < w[1].angle), "{set}");
        assert!(members.iter().all(|p| !p.source.is_empty()), "{set}");
    }
}

#[test]
fn every_target_is_a_band_with_a_basis() {
    let targets = validation_targets().unwrap();
    assert_eq!(targets.len(), 8);
    for t in &targets {
        assert!(t.low < t.high, "{t:?}");
        assert!(!t.basis.is_empty(), "{t:?}");
    }
    let angle = targets
        .iter()
        .find(|t| t.quantity == Quantity::SeparationAngle)
        .unwrap();
    assert!((angle.low - 76f64.to_radians()).abs() < 1e-12);
}
