//! The mirror extension of a single-rivulet table: C_d even, C_l and C_m odd in alpha, intervals
//! even, and a symmetric fit of the mirrored table is itself symmetric.
#![allow(clippy::unwrap_used, clippy::expect_used, clippy::panic)]

use aero_data::defaults::{VORTEX_DEFAULT_FIT, vortex_default, vortex_default_mirrored};
use aero_data::{AeroCoefficients, AeroError, CoefficientTable, Provenance};

#[test]
fn the_mirrored_default_set_is_even_in_drag_and_odd_in_lift_and_moment() {
    let table = vortex_default().unwrap();
    let mirrored = vortex_default_mirrored().unwrap();
    let n = table.alpha().len();
    assert_eq!(mirrored.alpha().len(), 2 * n - 1);
    let ci = mirrored.intervals().unwrap();
    for k in 0..n {
        let (plus, minus) = (n - 1 + k, n - 1 - k);
        assert!((mirrored.alpha()[plus] + mirrored.alpha()[minus]).abs() < 1e-15);
        assert_eq!(
            mirrored.drag()[plus].to_bits(),
            mirrored.drag()[minus].to_bits()
        );
        assert!((mirrored.lift()[plus] + mirrored.lift()[minus]).abs() < 1e-15);
        assert!((mirrored.moment()[plus] + mirrored.moment()[minus]).abs() < 1e-15);
        assert_eq!(ci.moment[plus].to_bits(), ci.moment[minus].to_bits());
        if k > 0 && k < n - 1 {
            // the positive half is the table itself, off the two axes
            assert_eq!(mirrored.lift()[plus].to_bits(), table.lift()[k].to_bits());
        }
    }
    // on the wind axis and the lee axis the odd coefficients vanish, as the symmetry requires
    for i in [0, n - 1, 2 * n - 2] {
        assert!(
            mirrored.lift()[i] == 0.0 && mirrored.moment()[i] == 0.0,
            "{i}"
        );
    }
    // the default set runs to the lee axis, so mirrored it covers the circle
    assert!(mirrored.covers_circle());
    assert!(mirrored.provenance.extra.contains_key("mirrored"));
}

#[test]
fn the_symmetric_fit_of_the_mirrored_set_is_symmetric() {
    let fitted = vortex_default_mirrored()
        .unwrap()
        .fit(VORTEX_DEFAULT_FIT)
        .unwrap();
    for deg in [1.0f64, 12.0, 35.0, 47.5, 80.0, 119.0] {
        let a = deg.to_radians();
        let (p, m) = (fitted.sample(a).unwrap(), fitted.sample(-a).unwrap());
        let tol = 1e-8;
        assert!((p.drag.value - m.drag.value).abs() < tol, "C_d at {deg}");
        assert!((p.lift.value + m.lift.value).abs() < tol, "C_l at {deg}");
        assert!(
            (p.moment.value + m.moment.value).abs() < tol,
            "C_m at {deg}: {} {}",
            p.moment.value,
            m.moment.value
        );
        // derivatives: odd functions have even slopes (at the kink itself the slope is one-sided)
        if (deg - 35.0).abs() > 1e-9 {
            assert!(
                (p.moment.first - m.moment.first).abs() < 1e-6,
                "C_m' at {deg}"
            );
        }
    }
}

#[test]
fn a_table_that_does_not_start_on_the_axis_or_contradicts_the_symmetry_is_refused() {
    let alpha: Vec<f64> = [10.0f64, 20.0, 30.0]
        .iter()
        .map(|d| d.to_radians())
        .collect();
    let t = CoefficientTable::new(
        Provenance::new("test"),
        alpha,
        vec![0.1, 0.2, 0.3],
        vec![1.0, 1.0, 1.0],
        vec![0.0, 0.0, 0.0],
    )
    .unwrap();
    assert!(matches!(
        t.mirrored(),
        Err(AeroError::InvalidParameter { .. })
    ));
    let on_axis = CoefficientTable::new(
        Provenance::new("test"),
        vec![0.0, 0.2, 0.4],
        vec![0.5, 0.2, 0.3],
        vec![1.0, 1.0, 1.0],
        vec![0.0, 0.0, 0.0],
    )
    .unwrap()
    .with_intervals(aero_data::CoefficientIntervals {
        lift: vec![0.1, 0.1, 0.1],
        drag: vec![0.1, 0.1, 0.1],
        moment: vec![0.1, 0.1, 0.1],
    })
    .unwrap();
    // C_l(0) = 0.5 lies outside 0 +- 0.1
    assert!(matches!(
        on_axis.mirrored(),
        Err(AeroError::InvalidParameter { name: "C_l(0)", .. })
    ));
}
