//! The runs behind the default set: the load atlas comes from the same flows, step for step, so
//! asking for it changes no coefficient; its sample points lie on the body.
#![allow(
    clippy::unwrap_used,
    clippy::expect_used,
    clippy::panic,
    clippy::float_cmp
)]

use std::f64::consts::TAU;

use stay_cable::Scenario;
use stay_cable::experiments::default_set::{ATLAS_POINTS, default_set_records, default_set_runs};
use stay_cable::experiments::vortex::Averaging;

#[test]
fn the_atlas_comes_from_the_same_flows_and_its_points_lie_on_the_body() {
    let scenario = Scenario::paper_light().unwrap();
    let averaging = Averaging {
        transient: 0.05,
        average: 0.1,
    };
    let angles = [0.0, 60.0];
    let plain = default_set_records(&scenario, &angles, 10.5, averaging).unwrap();
    let with_atlas =
        default_set_runs(&scenario, &angles, 10.5, averaging, Some(ATLAS_POINTS)).unwrap();
    // bit for bit: the sampler only reads the flow
    for (a, b) in plain.iter().zip(&with_atlas.records) {
        for (x, y) in [(&a.c_l, &b.c_l), (&a.c_d, &b.c_d), (&a.c_m, &b.c_m)] {
            assert_eq!(x.fine.mean, y.fine.mean, "{}", a.phi_deg);
            assert_eq!(x.ci95, y.ci95);
        }
    }
    assert_eq!(with_atlas.atlas.len(), angles.len());
    for (angle, &phi_deg) in with_atlas.atlas.iter().zip(&angles) {
        assert_eq!(angle.phi_deg, phi_deg);
        let s = &angle.surface;
        assert_eq!(s.angles.len(), ATLAS_POINTS);
        assert_eq!(angle.surface_angles.len(), ATLAS_POINTS);
        for ((a, b), p) in s.angles.iter().zip(&angle.surface_angles).zip(&s.pressure) {
            assert!((0.0..TAU).contains(b));
            assert!(p.mean.is_finite() && p.ci95.is_finite(), "{p:?}");
            // the map moves points near the rivulet only: half a turn away, the circle's angle
            let from_rivulet = (a - phi_deg.to_radians()).rem_euclid(TAU);
            if (from_rivulet - TAU / 2.0).abs() < 0.5 {
                let moved = (b - a + TAU / 2.0).rem_euclid(TAU) - TAU / 2.0;
                assert!(moved.abs() < 0.05, "{phi_deg}: {a} -> {b}");
            }
        }
    }
    // without an atlas, none
    assert!(
        default_set_runs(&scenario, &angles[..1], 10.5, averaging, None)
            .unwrap()
            .atlas
            .is_empty()
    );
}
