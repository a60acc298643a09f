//! Fits on the circle: a table that covers one turn gives a curve continuous with its first two
//! derivatives across +-180 degrees, equal to the limit of the interval spline fitted to many
//! turns, evaluated at any angle; the mirror of a 0-180 degree table covers the circle.
#![allow(clippy::unwrap_used, clippy::expect_used, clippy::panic)]

use std::f64::consts::{PI, TAU};

use aero_data::fit::{FitMethod, Kinks, PenalizedSpline, Smoothing};
use aero_data::{
    AeroCoefficients, AeroError, CoefficientIntervals, CoefficientTable, FittedCurve, Provenance,
};
use proptest::prelude::*;

fn truth(x: f64) -> f64 {
    x.sin() + 0.3 * (2.0 * x).cos() + 0.1 * (3.0 * x - 0.4).sin()
}

/// One turn in `n` equal steps, both ends tabulated.
fn turn(n: usize) -> Vec<f64> {
    (0..=n).map(|i| -PI + TAU * i as f64 / n as f64).collect()
}

/// The seam's two one-sided limits of value, slope and curvature.
fn seam_jumps(f: impl Fn(f64) -> aero_data::fit::Derivatives) -> [f64; 3] {
    let (below, above) = (f(PI - 1e-9), f(-PI + 1e-9));
    [
        (below.value - above.value).abs(),
        (below.first - above.first).abs(),
        (below.second - above.second).abs(),
    ]
}

#[test]
fn the_periodic_interpolant_is_the_interval_spline_of_endless_turns() {
    // independent construction: the natural interpolating spline through five turns of the same
    // data; far from its ends it converges to the periodic spline (the end effect decays by
    // 2 - sqrt 3 per knot, about 1e-20 after two turns of 36 knots)
    let x = turn(36);
    let y: Vec<f64> = x.iter().map(|&v| truth(v)).collect();
    let periodic =
        PenalizedSpline::fit_periodic(&x, &y, None, Smoothing::Fixed { lambda: 0.0 }, Kinks::None)
            .unwrap();
    let (mut xs, mut ys) = (Vec::new(), Vec::new());
    for k in -2..=2 {
        for i in 0..36 {
            xs.push(x[i] + TAU * f64::from(k));
            ys.push(y[i]);
        }
    }
    let endless = aero_data::fit::CubicSpline::fit(&xs, &ys, 0.0).unwrap();
    for i in 0..=200 {
        let a = -PI + TAU * f64::from(i) / 200.0;
        let (p, e) = (periodic.eval(a), endless.eval(a));
        assert!((p.value - e.value).abs() < 1e-12, "value at {a}");
        assert!((p.first - e.first).abs() < 1e-10, "slope at {a}");
        assert!((p.second - e.second).abs() < 1e-9, "curvature at {a}");
    }
    // it interpolates, and it is smooth across the seam
    for (&xi, &yi) in x.iter().zip(&y) {
        assert!((periodic.eval(xi).value - yi).abs() < 1e-12);
    }
    let jumps = seam_jumps(|a| periodic.eval(a));
    assert!(
        jumps[0] < 1e-8 && jumps[1] < 1e-7 && jumps[2] < 1e-6,
        "{jumps:?}"
    );
}

#[test]
fn a_periodic_fit_with_kinks_is_smooth_across_the_seam_and_breaks_only_at_the_kinks() {
    let x = turn(72);
    let kink = 35f64.to_radians();
    // |sin((alpha - kink) / 2)| is periodic with one slope break, of 1, at the kink
    let y: Vec<f64> = x
        .iter()
        .map(|&v| truth(v) + (0.5 * (v - kink)).sin().abs())
        .collect();
    let s = PenalizedSpline::fit_periodic(&x, &y, None, Smoothing::Gcv, Kinks::One { x: kink })
        .unwrap();
    let jumps = seam_jumps(|a| s.eval(a));
    assert!(jumps[0] < 1e-8 && jumps[1] < 1e-7, "{jumps:?}");
    let (left, right) = (s.eval(kink - 1e-9), s.eval(kink + 1e-9));
    assert!((left.value - right.value).abs() < 1e-8);
    assert!(
        right.first - left.first > 0.9,
        "the slope jumps by about 1 at the kink: {} -> {}",
        left.first,
        right.first
    );
}

#[test]
fn a_fitted_curve_on_the_circle_takes_any_angle_round_it() {
    let x = turn(24);
    let y: Vec<f64> = x.iter().map(|&v| truth(v)).collect();
    for method in [
        FitMethod::CubicSpline { smoothing: 0.0 },
        FitMethod::Fourier { order: 3 },
        FitMethod::PenalizedSpline {
            smoothing: Smoothing::Gcv,
            kinks: Kinks::Symmetric { x: 0.6 },
        },
    ] {
        let curve = FittedCurve::fit_periodic(&x, &y, None, method).unwrap();
        assert_eq!(curve.period, Some(TAU));
        for a in [0.3, -2.9, 3.1] {
            let here = curve.eval(a, "alpha").unwrap().value;
            for turns in [-3.0, 1.0, 5.0] {
                let there = curve.eval(a + TAU * turns, "alpha").unwrap().value;
                assert!(
                    (here - there).abs() < 1e-9,
                    "{method:?} at {a} + {turns} turns"
                );
            }
        }
        assert!(matches!(
            curve.eval(f64::NAN, "alpha"),
            Err(AeroError::OutOfRange { .. })
        ));
    }
    // a polynomial cannot be periodic: it keeps its interval
    let poly = FittedCurve::fit_periodic(&x, &y, None, FitMethod::Polynomial { order: 5 }).unwrap();
    assert_eq!(poly.period, None);
    assert!(poly.eval(PI + 0.1, "alpha").is_err());
    // data that do not span one turn are refused by name
    assert!(matches!(
        FittedCurve::fit_periodic(&x[..20], &y[..20], None, FitMethod::default()),
        Err(AeroError::InvalidParameter { .. })
    ));
}

/// A 0-180 degree table of a single rivulet (odd lift and moment, even drag) with intervals.
fn half_turn(lift_at_lee: f64) -> CoefficientTable {
    let alpha: Vec<f64> = (0..=18).map(|i| f64::from(10 * i).to_radians()).collect();
    let lift: Vec<f64> = alpha.iter().map(|a| 0.4 * (2.0 * a).sin()).collect();
    let mut lift = lift;
    lift[18] = lift_at_lee;
    let drag: Vec<f64> = alpha.iter().map(|a| 1.0 + 0.1 * a.cos()).collect();
    let moment: Vec<f64> = alpha.iter().map(|a| -0.05 * a.sin()).collect();
    let ci = vec![0.02; alpha.len()];
    CoefficientTable::new(Provenance::new("test"), alpha, lift, drag, moment)
        .unwrap()
        .with_intervals(CoefficientIntervals {
            lift: ci.clone(),
            drag: ci.clone(),
            moment: ci,
        })
        .unwrap()
}

#[test]
fn the_mirror_of_a_half_turn_covers_the_circle_and_its_fit_runs_round_it() {
    let table = half_turn(0.01);
    assert!(!table.covers_circle());
    let mirrored = table.mirrored().unwrap();
    assert!(mirrored.covers_circle());
    let n = mirrored.alpha().len();
    assert_eq!(n, 37);
    // on the lee axis the odd coefficients vanish, as on the wind axis
    for i in [0, 18, 36] {
        assert!(
            mirrored.lift()[i] == 0.0 && mirrored.moment()[i] == 0.0,
            "{i}"
        );
    }
    assert!(mirrored.provenance.extra["mirrored"].contains("covers the circle"));
    let fitted = mirrored
        .fit(FitMethod::PenalizedSpline {
            smoothing: Smoothing::Gcv,
            kinks: Kinks::None,
        })
        .unwrap();
    // past the seam the rivulet is on the other side, not outside the data
    let past = fitted.sample(-PI - 0.2).unwrap();
    let same = fitted.sample(PI - 0.2).unwrap();
    assert!((past.lift.value - same.lift.value).abs() < 1e-12);
    assert!((past.moment.first - same.moment.first).abs() < 1e-12);
    let jumps = seam_jumps(|a| fitted.sample(a).unwrap().moment);
    assert!(jumps[0] < 1e-8 && jumps[1] < 1e-7, "{jumps:?}");
}

#[test]
fn a_half_turn_whose_lee_lift_contradicts_the_symmetry_is_refused() {
    assert!(matches!(
        half_turn(0.05).mirrored(),
        Err(AeroError::InvalidParameter {
            name: "C_l(180 deg)",
            ..
        })
    ));
}

proptest! {
    /// Any data on a turn, any smoothing: the periodic spline is continuous with its slope across
    /// the seam, and the two end observations count as one point of the circle.
    #[test]
    fn periodic_splines_are_continuous_across_the_seam(
        values in proptest::collection::vec(-2.0f64..2.0, 6..30),
        log_lambda in -6.0f64..2.0,
    ) {
        let n = values.len();
        let x = turn(n);
        let mut y = values.clone();
        y.push(values[0]);
        let s = PenalizedSpline::fit_periodic(
            &x, &y, None, Smoothing::Fixed { lambda: 10f64.powf(log_lambda) }, Kinks::None,
        ).unwrap();
        let jumps = seam_jumps(|a| s.eval(a));
        prop_assert!(jumps[0] < 1e-7 && jumps[1] < 1e-5, "{:?}", jumps);
        prop_assert!(s.effective_parameters <= n as f64 + 1e-9);
        // the fit of the data shifted round by one knot is the same curve, shifted
        let mut rolled: Vec<f64> = values[1..].to_vec();
        rolled.push(values[0]);
        rolled.push(values[1]);
        let t = PenalizedSpline::fit_periodic(
            &x, &rolled, None, Smoothing::Fixed { lambda: 10f64.powf(log_lambda) }, Kinks::None,
        ).unwrap();
        let step = TAU / n as f64;
        for i in 0..n {
            let a = -PI + step * (i as f64 + 0.37);
            prop_assert!((t.eval(a).value - s.eval(a + step).value).abs() < 1e-8);
        }
    }
}
