//! Parameters, presets, sweeps, boundaries and time histories.
#![allow(clippy::unwrap_used, clippy::expect_used, clippy::panic)]

use aero_data::roots::RootScanParams;
use aero_data::{AnalyticCoefficients, ConstantPhi0};
use cable_linear::{
    CableParams, Deviation, FrictionlessEquilibrium, LinearError, OperatingPoint, StabilityProblem,
    linear_history, stability_boundaries, sweep_speed_angle, sweep_speed_radius,
};
use nalgebra::Vector6;

#[test]
fn omega_is_computed_and_can_be_overridden() {
    let p = CableParams::light();
    assert!((p.omega() - 4.8417).abs() < 5e-5, "{}", p.omega());
    let printed = p.with_omega_override(Some(4.833));
    assert!((printed.omega() - 4.833).abs() < 1e-15);
    let h = CableParams::heavy();
    assert!((h.damping_y - 4.80 * 2.2).abs() < 1e-12 && (h.damping_rivulet - 0.05).abs() < 1e-15);
}

#[test]
fn invalid_parameters_are_named() {
    let bad = CableParams::light().with_mass(-1.0);
    assert!(matches!(
        bad.validate(),
        Err(LinearError::InvalidParameter {
            name: "m (mass)",
            ..
        })
    ));
    let bad = CableParams::light().with_damping_x(f64::NAN);
    assert!(matches!(
        bad.validate(),
        Err(LinearError::InvalidParameter {
            name: "c_x (damping_x)",
            ..
        })
    ));
    let c = AnalyticCoefficients::test_set();
    let problem = StabilityProblem::new(CableParams::light(), &c);
    let too_big = OperatingPoint {
        wind_speed: 10.0,
        characteristic_radius: 0.1,
        phi0: 0.8,
    };
    match problem.analyse(too_big) {
        Err(LinearError::InvalidParameter { name, value, .. }) => {
            assert_eq!(name, "R_c (characteristic_radius)");
            assert!((value - 0.1).abs() < 1e-15);
        }
        other => panic!("{other:?}"),
    }
}

#[test]
fn sweeps_match_pointwise_analysis() {
    let c = AnalyticCoefficients::test_set();
    let problem = StabilityProblem::new(CableParams::light(), &c);
    let speeds = [9.0, 10.5, 12.0, 16.0];
    let radii = [0.0, 0.006, 0.012];
    let rule = ConstantPhi0(0.87);
    let map = sweep_speed_radius(&problem, &rule, &speeds, &radii).unwrap();
    for (i, &u) in speeds.iter().enumerate() {
        for (j, &rc) in radii.iter().enumerate() {
            let a = problem.analyse_with(&rule, u, rc).unwrap();
            let p = map.at(i, j);
            let lambda = p.stability_index().unwrap();
            assert_eq!(lambda.to_bits(), a.stability_index().to_bits());
            assert!((p.characteristic_radius - rc).abs() < 1e-15);
            assert!((p.wind_speed - u).abs() < 1e-15);
        }
    }
    let angles = [0.6, 0.9, 1.2];
    let map = sweep_speed_angle(&problem, 0.005, &speeds, &angles).unwrap();
    let a = problem
        .analyse(OperatingPoint {
            wind_speed: 12.0,
            characteristic_radius: 0.005,
            phi0: 1.2,
        })
        .unwrap();
    let r = map.at(2, 2).result.unwrap();
    assert!((r.mode_character - a.mode_character()).abs() < 1e-15);
    assert!((r.phi0 - 1.2).abs() < 1e-15);
    assert!(matches!(
        sweep_speed_angle(&problem, 0.0, &[], &angles),
        Err(LinearError::InvalidGrid { axis: "U", .. })
    ));
}

#[test]
fn boundaries_are_zeros_of_the_stability_index() {
    let c = AnalyticCoefficients::test_set();
    let problem = StabilityProblem::new(CableParams::light(), &c);
    let rule = FrictionlessEquilibrium::new(c.clone(), CableParams::light(), (0.2, 1.5)).unwrap();
    let scan = RootScanParams {
        samples: 60,
        ..RootScanParams::default()
    };
    let rc = 0.01;
    let result = stability_boundaries(&problem, &rule, rc, (6.0, 18.0), scan).unwrap();
    assert!(
        !result.boundaries.is_empty(),
        "the test set should cross Lambda = 0 here"
    );
    for &u in &result.boundaries {
        let lambda = |u: f64| {
            problem
                .analyse_with(&rule, u, rc)
                .unwrap()
                .stability_index()
        };
        assert!(lambda(u).abs() < 1e-9, "Lambda({u}) = {}", lambda(u));
        assert!(
            lambda(u - 1e-3) * lambda(u + 1e-3) < 0.0,
            "no sign change at {u}"
        );
    }
    for (a, b) in &result.stable {
        let mid = 0.5 * (a + b);
        assert!(
            problem
                .analyse_with(&rule, mid, rc)
                .unwrap()
                .stability_index()
                < 0.0
        );
    }
}

#[test]
fn linear_history_matches_an_independent_integrator() {
    let c = AnalyticCoefficients::test_set();
    let params = CableParams::light();
    let problem = StabilityProblem::new(params, &c);
    let rule = ConstantPhi0(0.87);
    let analysis = problem.analyse_with(&rule, 10.5, 0.01).unwrap();
    let initial = Deviation {
        x: 0.0072,
        y: 0.009,
        phi: 0.1,
        ..Deviation::default()
    };
    let (duration, step) = (20.0, 0.05);
    let history = linear_history(&analysis, params.diameter, initial, duration, step).unwrap();
    assert_eq!(history.time.len(), 401);
    // Classical RK4 on w' = G w in dimensionless time: its error against the exact history must
    // fall at fourth order as the step halves, so the matrix exponential is RK4's limit.
    let g = analysis.system_matrix;
    let omega = params.omega();
    let rk4_error = |substeps: usize| -> f64 {
        let h = omega * step / substeps as f64;
        let mut w = initial.to_dimensionless(params.diameter, omega);
        let mut max_err: f64 = 0.0;
        for state in &history.states {
            let exact = state.to_dimensionless(params.diameter, omega);
            max_err = max_err.max((exact - w).norm() / (1.0 + w.norm()));
            for _ in 0..substeps {
                let k1: Vector6<f64> = g * w;
                let k2 = g * (w + k1 * (h / 2.0));
                let k3 = g * (w + k2 * (h / 2.0));
                let k4 = g * (w + k3 * h);
                w += (k1 + k2 * 2.0 + k3 * 2.0 + k4) * (h / 6.0);
            }
        }
        max_err
    };
    let (coarse, fine) = (rk4_error(40), rk4_error(80));
    assert!(fine < 1e-5, "RK4 (80 substeps) differs by {fine:e}");
    let order = (coarse / fine).log2();
    assert!(
        (3.7..4.3).contains(&order),
        "observed order {order} ({coarse:e} -> {fine:e})"
    );
    assert!((history.states[0].y - 0.009).abs() < 1e-15);
}

#[test]
fn stable_history_decays_and_unstable_grows_at_the_stability_index() {
    let c = AnalyticCoefficients::test_set();
    let params = CableParams::light();
    let problem = StabilityProblem::new(params, &c);
    let rule = ConstantPhi0(0.87);
    let initial = Deviation {
        phi: 0.1,
        ..Deviation::default()
    };
    for rc in [0.0, 0.005, 0.01] {
        let a = problem.analyse_with(&rule, 10.5, rc).unwrap();
        let h = linear_history(&a, params.diameter, initial, 600.0, 0.5).unwrap();
        let norm = |d: &Deviation| d.to_dimensionless(params.diameter, params.omega()).norm();
        // envelope growth between two disjoint 50 s windows, after the other modes have faded
        let envelope =
            |range: std::ops::Range<usize>| h.states[range].iter().map(norm).fold(0.0, f64::max);
        let measured = (envelope(1100..1200) / envelope(1000..1100)).ln();
        let predicted = a.stability_index() * params.omega() * 50.0;
        assert!(
            (measured - predicted).abs() < 0.05 * predicted.abs() + 0.02,
            "R_c = {rc}: log growth over 50 s {measured}, Lambda predicts {predicted}"
        );
    }
}
