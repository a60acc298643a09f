//! The penalised spline: GCV and the unbiased risk estimate recover the smoothing an oracle
//! would choose, the risk estimate needs intervals and uses them, a kink is kept,
//! weights act as standard errors, and the limits of lambda are the interpolant and the line.
#![allow(clippy::unwrap_used, clippy::expect_used, clippy::panic)]

use aero_data::FittedCurve;
use aero_data::fit::{FitMethod, Kinks, PenalizedSpline, Smoothing};

/// A deterministic standard normal sequence (SplitMix64 and Box-Muller), so the tests never flake.
fn normals(seed: u64, n: usize) -> Vec<f64> {
    let mut state = seed;
    let mut uniform = || {
        state = state.wrapping_add(0x9E37_79B9_7F4A_7C15);
        let mut z = state;
        z = (z ^ (z >> 30)).wrapping_mul(0xBF58_476D_1CE4_E5B9);
        z = (z ^ (z >> 27)).wrapping_mul(0x94D0_49BB_1331_11EB);
        z ^= z >> 31;
        ((z >> 11) as f64 + 0.5) / (1u64 << 53) as f64
    };
    (0..n)
        .map(|_| {
            let (u, v) = (uniform(), uniform());
            (-2.0 * u.ln()).sqrt() * (std::f64::consts::TAU * v).cos()
        })
        .collect()
}

fn truth(x: f64) -> f64 {
    x.sin() + 0.3 * (2.0 * x).cos()
}

fn rms_error(s: &PenalizedSpline, x: &[f64]) -> f64 {
    let sum: f64 = x
        .iter()
        .map(|&xi| (s.eval(xi).value - truth(xi)).powi(2))
        .sum();
    (sum / x.len() as f64).sqrt()
}

/// The noisy samples of `truth` both smoothing criteria are tried on: 40 points on [0, 2.5]
/// with standard error `SIGMA` and the seed's noise, their sigmas, and a dense grid to judge on.
const SIGMA: f64 = 0.05;
fn noisy_truth(seed: u64) -> (Vec<f64>, Vec<f64>, Vec<f64>, Vec<f64>) {
    let n = 40;
    let x: Vec<f64> = (0..n).map(|i| 2.5 * i as f64 / (n - 1) as f64).collect();
    let dense: Vec<f64> = (0..400).map(|i| 2.5 * i as f64 / 399.0).collect();
    let y: Vec<f64> = x
        .iter()
        .zip(&normals(seed, n))
        .map(|(&xi, e)| truth(xi) + SIGMA * e)
        .collect();
    (x, y, vec![SIGMA; n], dense)
}

#[test]
fn gcv_recovers_the_smoothing_an_oracle_would_choose() {
    let sigma = SIGMA;
    for seed in [1u64, 2, 3] {
        let (x, y, s, dense) = noisy_truth(seed);
        let gcv = PenalizedSpline::fit(&x, &y, Some(&s), Smoothing::Gcv, Kinks::None).unwrap();
        // the oracle: the lambda with the smallest true error on a fine log grid
        let (oracle_error, oracle_lambda) = (0..=80)
            .map(|k| gcv.lambda * 10f64.powf(-4.0 + 0.1 * k as f64))
            .map(|lambda| {
                let f = PenalizedSpline::fit(
                    &x,
                    &y,
                    Some(&s),
                    Smoothing::Fixed { lambda },
                    Kinks::None,
                )
                .unwrap();
                (rms_error(&f, &dense), lambda)
            })
            .fold((f64::INFINITY, 0.0), |a, b| if b.0 < a.0 { b } else { a });
        let error = rms_error(&gcv, &dense);
        assert!(
            error < 1.6 * oracle_error,
            "seed {seed}: {error} vs oracle {oracle_error}"
        );
        assert!(
            error < sigma,
            "seed {seed}: the fit is closer to the truth than the noise"
        );
        let ratio = gcv.lambda / oracle_lambda;
        assert!(
            (1e-2..1e2).contains(&ratio),
            "seed {seed}: lambda ratio {ratio}"
        );
        // the residuals match the errors they were drawn with
        assert!(
            (0.5..1.6).contains(&gcv.chi2_per_dof),
            "{}",
            gcv.chi2_per_dof
        );
        assert!(gcv.effective_parameters > 3.0 && gcv.effective_parameters < 20.0);
    }
}

#[test]
fn a_kink_is_kept_where_a_smooth_spline_smears_it() {
    let n = 41;
    let kink = 0.6;
    let x: Vec<f64> = (0..n).map(|i| 1.2 * i as f64 / (n - 1) as f64).collect();
    let f = |x: f64| (x - kink).abs() + 0.2 * x * x;
    let noise = normals(7, n);
    let sigma = 0.005;
    let y: Vec<f64> = x
        .iter()
        .zip(&noise)
        .map(|(&xi, e)| f(xi) + sigma * e)
        .collect();
    let s = vec![sigma; n];
    let kinked =
        PenalizedSpline::fit(&x, &y, Some(&s), Smoothing::Gcv, Kinks::One { x: kink }).unwrap();
    let smooth = PenalizedSpline::fit(&x, &y, Some(&s), Smoothing::Gcv, Kinks::None).unwrap();
    let jump = |sp: &PenalizedSpline| sp.eval(kink + 0.02).first - sp.eval(kink - 0.02).first;
    // the exact slopes either side: -1 + 0.4 x and 1 + 0.4 x, a jump of 2
    assert!(
        (jump(&kinked) - 2.0).abs() < 0.15,
        "kinked jump {}",
        jump(&kinked)
    );
    assert!(jump(&smooth) < jump(&kinked));
    let slope_error = |sp: &PenalizedSpline, at: f64| {
        let exact = (at - kink).signum() + 0.4 * at;
        (sp.eval(at).first - exact).abs()
    };
    for at in [kink - 0.05, kink + 0.05] {
        assert!(
            slope_error(&kinked, at) < 0.1,
            "at {at}: {}",
            slope_error(&kinked, at)
        );
        assert!(slope_error(&smooth, at) > slope_error(&kinked, at));
    }
    // the kink must lie inside the data
    assert!(PenalizedSpline::fit(&x, &y, None, Smoothing::Gcv, Kinks::One { x: 2.0 }).is_err());
}

#[test]
fn weights_are_standard_errors() {
    let n = 30;
    let x: Vec<f64> = (0..n).map(|i| i as f64 / (n - 1) as f64).collect();
    let mut y: Vec<f64> = x.iter().map(|&xi| truth(xi)).collect();
    let mut sigma = vec![0.01; n];
    // an outlier with a huge error bar barely moves the fit; with a small one it pulls it
    y[15] += 1.0;
    sigma[15] = 100.0;
    let lambda = Smoothing::Fixed { lambda: 1e-4 };
    let ignored = PenalizedSpline::fit(&x, &y, Some(&sigma), lambda, Kinks::None).unwrap();
    assert!((ignored.eval(x[15]).value - truth(x[15])).abs() < 0.01);
    sigma[15] = 0.01;
    let pulled = PenalizedSpline::fit(&x, &y, Some(&sigma), lambda, Kinks::None).unwrap();
    assert!((pulled.eval(x[15]).value - truth(x[15])).abs() > 0.1);
    sigma[15] = -1.0;
    assert!(PenalizedSpline::fit(&x, &y, Some(&sigma), lambda, Kinks::None).is_err());
}

#[test]
fn the_limits_of_lambda_are_the_interpolant_and_the_least_squares_line() {
    let x: Vec<f64> = (0..12).map(|i| 0.1 * i as f64).collect();
    let y: Vec<f64> = x.iter().map(|&xi| truth(xi)).collect();
    let tight = PenalizedSpline::fit(
        &x,
        &y,
        None,
        Smoothing::Fixed { lambda: 1e-12 },
        Kinks::None,
    )
    .unwrap();
    for (&xi, &yi) in x.iter().zip(&y) {
        assert!((tight.eval(xi).value - yi).abs() < 1e-6);
    }
    let stiff =
        PenalizedSpline::fit(&x, &y, None, Smoothing::Fixed { lambda: 1e9 }, Kinks::None).unwrap();
    assert!(
        stiff.eval(0.5).second.abs() < 1e-4,
        "a line has no curvature"
    );
    assert!(
        (stiff.effective_parameters - 2.0).abs() < 1e-3,
        "{}",
        stiff.effective_parameters
    );
    // derivatives agree with finite differences
    let s = PenalizedSpline::fit(&x, &y, None, Smoothing::Gcv, Kinks::None).unwrap();
    let h = 1e-6;
    let fd = (s.eval(0.55 + h).value - s.eval(0.55 - h).value) / (2.0 * h);
    assert!((fd - s.eval(0.55).first).abs() < 1e-6);
    // through FittedCurve the report carries the selection
    let method = FitMethod::PenalizedSpline {
        smoothing: Smoothing::Gcv,
        kinks: Kinks::None,
    };
    let sigma = vec![0.01; x.len()];
    let noisy: Vec<f64> = y
        .iter()
        .zip(normals(5, y.len()))
        .map(|(v, e)| v + 0.01 * e)
        .collect();
    let curve = FittedCurve::fit_with_errors(&x, &noisy, Some(&sigma), method).unwrap();
    assert!(curve.report.chi2_per_dof.is_some() && curve.report.lambda.is_some());
}

#[test]
fn the_unbiased_risk_estimate_uses_the_intervals_it_is_given() {
    let sigma = SIGMA;
    for seed in [1u64, 2, 3] {
        let (x, y, s, dense) = noisy_truth(seed);
        let ubre = PenalizedSpline::fit(&x, &y, Some(&s), Smoothing::Ubre, Kinks::None).unwrap();
        assert!(
            rms_error(&ubre, &dense) < sigma,
            "seed {seed}: closer to the truth than the noise"
        );
        assert!(
            (0.5..1.6).contains(&ubre.chi2_per_dof),
            "{}",
            ubre.chi2_per_dof
        );
        assert!(ubre.effective_parameters > 3.0 && ubre.effective_parameters < 20.0);
        // Auto is the risk estimate when there are intervals
        let auto = PenalizedSpline::fit(&x, &y, Some(&s), Smoothing::Auto, Kinks::None).unwrap();
        assert_eq!(auto.lambda.to_bits(), ubre.lambda.to_bits());
        // intervals stated four times too small: the risk estimate believes them and smooths
        // less (GCV, which estimates the noise itself, does not change: the weights' scale
        // cancels in V)
        let tight: Vec<f64> = s.iter().map(|v| v / 4.0).collect();
        let believed =
            PenalizedSpline::fit(&x, &y, Some(&tight), Smoothing::Ubre, Kinks::None).unwrap();
        assert!(believed.effective_parameters > ubre.effective_parameters + 2.0);
        let gcv = PenalizedSpline::fit(&x, &y, Some(&s), Smoothing::Gcv, Kinks::None).unwrap();
        let gcv_tight =
            PenalizedSpline::fit(&x, &y, Some(&tight), Smoothing::Gcv, Kinks::None).unwrap();
        assert!((gcv.effective_parameters - gcv_tight.effective_parameters).abs() < 1e-6);
    }
}

#[test]
fn the_unbiased_risk_estimate_without_intervals_is_refused() {
    let x: Vec<f64> = (0..10).map(f64::from).collect();
    let y: Vec<f64> = x.iter().map(|v| v.sin()).collect();
    let err = PenalizedSpline::fit(&x, &y, None, Smoothing::Ubre, Kinks::None).unwrap_err();
    assert!(
        matches!(err, aero_data::AeroError::IntervalsRequired { .. }),
        "{err}"
    );
    // Auto without intervals is GCV
    let auto = PenalizedSpline::fit(&x, &y, None, Smoothing::Auto, Kinks::None).unwrap();
    let gcv = PenalizedSpline::fit(&x, &y, None, Smoothing::Gcv, Kinks::None).unwrap();
    assert_eq!(auto.lambda.to_bits(), gcv.lambda.to_bits());
}
