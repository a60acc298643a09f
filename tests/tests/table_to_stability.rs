//! From a data table to a stability verdict: tabulate the analytic test set, load it through the
//! CSV reader, fit it, and check the linear model gives what the closed form gives.
#![allow(clippy::unwrap_used, clippy::expect_used, clippy::panic)]

use aero_data::{
    AeroCoefficients, AnalyticCoefficients, AngleUnit, CoefficientTable, ConstantPhi0, FitMethod,
    Provenance,
};
use cable_linear::{
    CableParams, FrictionlessEquilibrium, OperatingPoint, StabilityProblem, sweep_speed_radius,
};

fn tabulated(points: usize) -> CoefficientTable {
    let exact = AnalyticCoefficients::test_set();
    let alpha: Vec<f64> = (0..points)
        .map(|i| (10.0 + 100.0 * i as f64 / (points - 1) as f64).to_radians())
        .collect();
    let s: Vec<_> = alpha.iter().map(|&a| exact.sample(a).unwrap()).collect();
    let table = CoefficientTable::new(
        Provenance::new("tabulated AnalyticCoefficients::test_set (not data)"),
        alpha,
        s.iter().map(|c| c.lift.value).collect(),
        s.iter().map(|c| c.drag.value).collect(),
        s.iter().map(|c| c.moment.value).collect(),
    )
    .unwrap();
    // through the file format and back, as a user's table would arrive
    CoefficientTable::from_csv_str(&table.to_csv_string(AngleUnit::Deg), "tabulated.csv").unwrap()
}

#[test]
fn fitted_table_reproduces_the_closed_form_stability_index() {
    let exact = AnalyticCoefficients::test_set();
    let params = CableParams::light();
    for method in [
        FitMethod::CubicSpline { smoothing: 0.0 },
        FitMethod::Fourier { order: 2 },
    ] {
        let fitted = tabulated(101).fit(method).unwrap();
        for rc in [0.0, 0.005, 0.01] {
            let op = OperatingPoint {
                wind_speed: 10.5,
                characteristic_radius: rc,
                phi0: 0.87,
            };
            let a = StabilityProblem::new(params, &exact).analyse(op).unwrap();
            let b = StabilityProblem::new(params, &fitted).analyse(op).unwrap();
            let (la, lb) = (a.stability_index(), b.stability_index());
            assert!(
                (la - lb).abs() < 1e-5 * (1.0 + la.abs()) + 1e-7,
                "{method:?} R_c {rc}: {la} vs {lb}"
            );
            assert!((a.mode_character() - b.mode_character()).abs() < 1e-4);
        }
    }
}

#[test]
fn sweep_with_frictionless_equilibrium_from_a_fitted_table() {
    let fitted = tabulated(61).fit(FitMethod::default()).unwrap();
    let rule = FrictionlessEquilibrium::new(&fitted, CableParams::light(), (0.3, 1.5)).unwrap();
    let problem = StabilityProblem::new(CableParams::light(), &fitted);
    let speeds = [9.0, 10.5, 12.0];
    let map = sweep_speed_radius(&problem, &rule, &speeds, &[0.0, 0.01]).unwrap();
    // with this test set the rivulet mode is destabilised by R_c (delta near 1)
    assert!(map.at(1, 0).is_stable());
    let r = map.at(1, 1).result.unwrap();
    assert!(r.stability_index > 0.0 && r.mode_character > 0.9);
    // a constant angle outside the table is an error, not an extrapolation
    let outside = ConstantPhi0(2.5);
    assert!(sweep_speed_radius(&problem, &outside, &speeds, &[0.0]).is_err());
    // speeds where the rivulet has no equilibrium are skipped, their points without a result
    let nowhere = FrictionlessEquilibrium::new(&fitted, CableParams::light(), (1.7, 1.9)).unwrap();
    let skipped = sweep_speed_radius(&problem, &nowhere, &speeds, &[0.0]).unwrap();
    assert_eq!(skipped.skipped.len(), 3);
    assert!(
        skipped.skipped[0].reason.contains("no root"),
        "{}",
        skipped.skipped[0].reason
    );
    assert!(skipped.points.iter().all(|p| p.result.is_none()));
}
