//! Fits: analytic derivatives against finite differences, reproduction of known functions,
//! residual reports and range checks.
#![allow(clippy::unwrap_used, clippy::expect_used, clippy::panic)]

use aero_data::fit::{CubicSpline, FourierSeries, Polynomial};
use aero_data::{
    AeroCoefficients, AeroError, CoefficientTable, FitMethod, FittedCurve, Phi0Table, Provenance,
};
use proptest::prelude::*;

fn grid(lo: f64, hi: f64, n: usize) -> Vec<f64> {
    (0..n)
        .map(|i| lo + (hi - lo) * i as f64 / (n - 1) as f64)
        .collect()
}

/// Central differences of value and first derivative of a fitted curve at x.
fn check_derivatives(curve: &FittedCurve, x: f64) {
    let h = 1e-5;
    let d = curve.curve.eval(x);
    let (p, m) = (curve.curve.eval(x + h), curve.curve.eval(x - h));
    let first = (p.value - m.value) / (2.0 * h);
    let second = (p.first - m.first) / (2.0 * h);
    let scale = 1.0 + d.first.abs() + d.second.abs();
    assert!(
        (first - d.first).abs() < 1e-6 * scale,
        "f' {first} vs {}",
        d.first
    );
    assert!(
        (second - d.second).abs() < 1e-5 * scale,
        "f'' {second} vs {}",
        d.second
    );
}

proptest! {
    #![proptest_config(ProptestConfig::with_cases(64))]

    /// Derivatives of every fit family agree with finite differences of the fit itself.
    #[test]
    fn derivatives_match_finite_differences(
        ys in proptest::collection::vec(-2.0f64..2.0, 12),
        where_ in 0.05f64..0.95,
        order in 1usize..5,
        smoothing in 0.0f64..1e-2,
    ) {
        let x = grid(0.2, 1.8, ys.len());
        // keep x + h away from spline knots so the second derivative is smooth there
        let xq = 0.2 + 1.6 * where_ + 1e-3;
        for method in [
            FitMethod::Polynomial { order },
            FitMethod::Fourier { order },
            FitMethod::CubicSpline { smoothing },
        ] {
            let curve = FittedCurve::fit(&x, &ys, method).unwrap();
            if x.iter().all(|k| (k - xq).abs() > 2e-5) {
                check_derivatives(&curve, xq.min(1.8 - 1e-4));
            }
        }
    }

    /// A Fourier fit of samples of a trigonometric polynomial reproduces it and its derivatives.
    #[test]
    fn fourier_fit_recovers_a_trigonometric_polynomial(
        a0 in -1.0f64..1.0, a in proptest::collection::vec(-1.0f64..1.0, 3),
        b in proptest::collection::vec(-1.0f64..1.0, 3), at in 0.3f64..2.5,
    ) {
        let truth = FourierSeries::new(a0, &a, &b);
        let x = grid(0.2, 2.6, 15);
        let y: Vec<f64> = x.iter().map(|&xi| truth.eval(xi).value).collect();
        let fit = FourierSeries::fit(&x, &y, 3).unwrap();
        let (t, f) = (truth.eval(at), fit.eval(at));
        prop_assert!((t.value - f.value).abs() < 1e-8);
        prop_assert!((t.first - f.first).abs() < 1e-7);
        prop_assert!((t.second - f.second).abs() < 1e-6);
    }

    /// A polynomial fit of samples of a cubic reproduces it exactly.
    #[test]
    fn polynomial_fit_recovers_a_cubic(c in proptest::collection::vec(-3.0f64..3.0, 4), at in -1.0f64..2.0) {
        let f = |x: f64| c[0] + c[1] * x + c[2] * x * x + c[3] * x * x * x;
        let x = grid(-1.0, 2.0, 9);
        let y: Vec<f64> = x.iter().map(|&xi| f(xi)).collect();
        let p = Polynomial::fit(&x, &y, 3).unwrap().eval(at);
        prop_assert!((p.value - f(at)).abs() < 1e-9);
        prop_assert!((p.first - (c[1] + 2.0 * c[2] * at + 3.0 * c[3] * at * at)).abs() < 1e-8);
        prop_assert!((p.second - (2.0 * c[2] + 6.0 * c[3] * at)).abs() < 1e-7);
    }
}

#[test]
fn interpolating_spline_converges_to_a_smooth_function() {
    // sin on [0.3, 2.8]: fourth-order convergence of the value, at least second of f' and f''
    // (away from the natural end conditions).
    let error = |n: usize| {
        let x = grid(0.3, 2.8, n);
        let y: Vec<f64> = x.iter().map(|v| v.sin()).collect();
        let s = CubicSpline::fit(&x, &y, 0.0).unwrap();
        grid(1.0, 2.0, 37).iter().fold([0.0f64; 3], |e, &q| {
            let d = s.eval(q);
            [
                e[0].max((d.value - q.sin()).abs()),
                e[1].max((d.first - q.cos()).abs()),
                e[2].max((d.second + q.sin()).abs()),
            ]
        })
    };
    let (coarse, fine) = (error(41), error(81));
    assert!(
        fine[0] < 1e-5 && fine[1] < 1e-4 && fine[2] < 1e-2,
        "{fine:?}"
    );
    assert!(
        coarse[0] / fine[0] > 3.5,
        "value order: {coarse:?} -> {fine:?}"
    );
    assert!(
        coarse[1] / fine[1] > 3.0,
        "slope order: {coarse:?} -> {fine:?}"
    );
}

#[test]
fn interpolating_spline_passes_through_the_data_and_reports_zero_residual() {
    let x = grid(0.0, 1.0, 7);
    let y = [0.0, 0.3, -0.2, 0.5, 0.1, 0.9, 0.4];
    let fit = FittedCurve::fit(&x, &y, FitMethod::default()).unwrap();
    assert!(fit.report.max_abs_residual < 1e-13, "{:?}", fit.report);
    assert_eq!(fit.report.points, 7);
}

#[test]
fn heavy_smoothing_tends_to_the_least_squares_line() {
    let x = grid(0.0, 1.0, 9);
    let y: Vec<f64> = x
        .iter()
        .enumerate()
        .map(|(i, v)| 2.0 * v + if i % 2 == 0 { 0.1 } else { -0.1 })
        .collect();
    let spline = FittedCurve::fit(&x, &y, FitMethod::CubicSpline { smoothing: 1e9 }).unwrap();
    let line = FittedCurve::fit(&x, &y, FitMethod::Polynomial { order: 1 }).unwrap();
    for q in grid(0.0, 1.0, 11) {
        assert!((spline.curve.eval(q).value - line.curve.eval(q).value).abs() < 1e-6);
    }
    assert!((spline.report.rms_residual - line.report.rms_residual).abs() < 1e-6);
    assert!(spline.report.rms_residual > 0.09);
}

#[test]
fn fits_reject_bad_settings() {
    let x = grid(0.0, 1.0, 5);
    let y = [0.0; 5];
    assert!(matches!(
        FittedCurve::fit(&x, &y, FitMethod::Polynomial { order: 5 }),
        Err(AeroError::FitOrderTooHigh {
            parameters: 6,
            points: 5,
            ..
        })
    ));
    assert!(matches!(
        FittedCurve::fit(&x, &y, FitMethod::Fourier { order: 3 }),
        Err(AeroError::FitOrderTooHigh { parameters: 7, .. })
    ));
    assert!(matches!(
        FittedCurve::fit(&x, &y, FitMethod::CubicSpline { smoothing: -1.0 }),
        Err(AeroError::InvalidParameter {
            name: "smoothing",
            ..
        })
    ));
}

#[test]
fn queries_outside_the_data_are_errors_not_extrapolations() {
    let alpha: Vec<f64> = grid(20.0, 70.0, 6).iter().map(|d| d.to_radians()).collect();
    let t = CoefficientTable::new(
        Provenance::new("test"),
        alpha.clone(),
        vec![0.1; 6],
        vec![1.0; 6],
        vec![0.0; 6],
    )
    .unwrap();
    let fitted = t.fit(FitMethod::Polynomial { order: 2 }).unwrap();
    assert!(fitted.sample(alpha[0]).is_ok() && fitted.sample(alpha[5]).is_ok());
    match fitted.sample(75f64.to_radians()) {
        Err(AeroError::OutOfRange { value, max, .. }) => {
            assert!((value - 75f64.to_radians()).abs() < 1e-15 && (max - alpha[5]).abs() < 1e-15);
        }
        other => panic!("{other:?}"),
    }
    let phi = Phi0Table::new(
        Provenance::new("t"),
        vec![9.0, 10.0, 11.0],
        vec![1.0, 0.9, 0.8],
    )
    .unwrap()
    .fit(FitMethod::default())
    .unwrap();
    use aero_data::EquilibriumAngle;
    assert!((phi.phi0(10.5).unwrap() - 0.85).abs() < 0.01);
    assert!(matches!(phi.phi0(12.0), Err(AeroError::OutOfRange { .. })));
}

/// An out-of-range message rounds its numbers to seven significant digits (the fields keep them
/// exact): the quasi-steady run's stop read "-2.0949623346839608 ... [-2.0943951023931953, ...]".
#[test]
fn an_out_of_range_message_is_readable() {
    let error = AeroError::OutOfRange {
        quantity: "alpha (rad)",
        value: -2.094_962_334_683_960_8,
        min: -2.094_395_102_393_195_3,
        max: 2.094_395_102_393_195_3,
    };
    assert_eq!(
        error.to_string(),
        "alpha (rad) = -2.094962 lies outside the data range [-2.094395, 2.094395]"
    );
    assert_eq!(aero_data::error::readable(12.0), "12");
    assert_eq!(aero_data::error::readable(0.000_123_456_78), "0.0001234568");
    assert_eq!(aero_data::error::readable(1e-9), "1.000000e-9");
}
