//! The coefficient ensemble: its random numbers, the resampled tables, a known distribution
//! reproduced, and the probability maps' invariants.
#![allow(clippy::unwrap_used, clippy::expect_used, clippy::panic)]

use stay_cable::aero_data::{CoefficientIntervals, Provenance};
use stay_cable::experiments::probability::{
    quantile, speed_angle_probability, speed_radius_probability,
};
use stay_cable::grid::linspace;
use stay_cable::uncertainty::{EnsembleParams, Normals, ensemble, resample_table};
use stay_cable::{CableParams, CoefficientSet, CoefficientTable, FitMethod, Scenario};

fn stats(v: &[f64]) -> (f64, f64) {
    let n = v.len() as f64;
    let mean = v.iter().sum::<f64>() / n;
    let var = v.iter().map(|x| (x - mean).powi(2)).sum::<f64>() / (n - 1.0);
    (mean, var.sqrt())
}

/// A table with a sloped C_m (so a frictionless equilibrium exists) and constant half-widths.
fn table(half: f64) -> CoefficientTable {
    let alpha = linspace(0.0, 120f64.to_radians(), 25);
    let moment = alpha.iter().map(|a| -0.12 + 0.2 * (a - 0.4)).collect();
    let n = alpha.len();
    CoefficientTable::new(
        Provenance::new("synthetic"),
        alpha,
        vec![0.1; n],
        vec![1.0; n],
        moment,
    )
    .unwrap()
    .with_intervals(CoefficientIntervals {
        lift: vec![half; n],
        drag: vec![half; n],
        moment: vec![half; n],
    })
    .unwrap()
}

#[test]
fn the_normals_are_standard_and_reproducible() {
    let draw = |seed| {
        let mut n = Normals::new(seed);
        (0..20_000).map(|_| n.next_normal()).collect::<Vec<f64>>()
    };
    let v = draw(11);
    let (mean, sd) = stats(&v);
    assert!(mean.abs() < 4.0 / (v.len() as f64).sqrt(), "{mean}");
    assert!((sd - 1.0).abs() < 0.03, "{sd}");
    assert_eq!(v, draw(11));
    assert_ne!(v[..10], draw(12)[..10]);
}

#[test]
fn a_resampled_table_moves_each_point_by_its_standard_error_independently() {
    let t = table(0.0196);
    let sigma = 0.0196 / 1.959_963_984_540_054;
    let mut normals = Normals::new(3);
    let draws: Vec<CoefficientTable> = (0..2000)
        .map(|_| resample_table(&t, &mut normals, true).unwrap().unwrap())
        .collect();
    for k in [1usize, 12, 24] {
        let v: Vec<f64> = draws.iter().map(|d| d.moment()[k]).collect();
        let (mean, sd) = stats(&v);
        assert!((mean - t.moment()[k]).abs() < 4.0 * sigma / (v.len() as f64).sqrt());
        assert!(
            (sd / sigma - 1.0).abs() < 0.06,
            "point {k}: {sd} vs {sigma}"
        );
    }
    // neighbouring points are uncorrelated
    let a: Vec<f64> = draws
        .iter()
        .map(|d| d.moment()[5] - t.moment()[5])
        .collect();
    let b: Vec<f64> = draws
        .iter()
        .map(|d| d.moment()[6] - t.moment()[6])
        .collect();
    let r = a.iter().zip(&b).map(|(x, y)| x * y).sum::<f64>()
        / (a.iter().map(|x| x * x).sum::<f64>() * b.iter().map(|y| y * y).sum::<f64>()).sqrt();
    assert!(r.abs() < 0.1, "correlation {r}");
    // the odd coefficients on the mirror axis stay where the symmetry puts them
    assert!(
        draws
            .iter()
            .all(|d| d.moment()[0].to_bits() == t.moment()[0].to_bits())
    );
    assert!(
        draws
            .iter()
            .any(|d| d.drag()[0].to_bits() != t.drag()[0].to_bits())
    );
    // a table without intervals has nothing to resample
    let plain = CoefficientTable::new(
        Provenance::new("plain"),
        t.alpha().to_vec(),
        t.lift().to_vec(),
        t.drag().to_vec(),
        t.moment().to_vec(),
    )
    .unwrap();
    assert!(
        resample_table(&plain, &mut normals, false)
            .unwrap()
            .is_none()
    );
}

#[test]
fn the_ensemble_reproduces_the_spread_of_a_least_squares_line() {
    // fitted by a straight line, the value at x0 has the textbook variance
    // sigma^2 (1/n + (x0 - mean x)^2 / S_xx) across resampled tables
    let half = 0.0196;
    let sigma = half / 1.959_963_984_540_054;
    let t = table(half);
    let set = CoefficientSet::fitted(t.clone(), FitMethod::Polynomial { order: 1 }).unwrap();
    let scenario = Scenario::new(CableParams::light(), set).unwrap();
    let members = ensemble(
        &scenario,
        EnsembleParams {
            members: 400,
            seed: 7,
        },
    )
    .unwrap()
    .unwrap();
    let x = t.alpha();
    let n = x.len() as f64;
    let mean_x = x.iter().sum::<f64>() / n;
    let sxx: f64 = x.iter().map(|a| (a - mean_x).powi(2)).sum();
    for x0 in [0.2, 1.0, 1.9] {
        let values: Vec<f64> = members
            .iter()
            .map(|m| m.coefficients().sample(x0).unwrap().moment.value)
            .collect();
        let (mean, sd) = stats(&values);
        let expected = sigma * (1.0 / n + (x0 - mean_x).powi(2) / sxx).sqrt();
        let exact = scenario.coefficients().sample(x0).unwrap().moment.value;
        assert!(
            (mean - exact).abs() < 4.0 * expected / 20.0,
            "x0 {x0}: mean {mean} vs {exact}"
        );
        assert!(
            (sd / expected - 1.0).abs() < 0.12,
            "x0 {x0}: sd {sd} vs {expected}"
        );
    }
    // reproducible from the seed, and each member has its own equilibrium
    let again = ensemble(
        &scenario,
        EnsembleParams {
            members: 3,
            seed: 7,
        },
    )
    .unwrap()
    .unwrap();
    let phi = |s: &Scenario| s.phi0_rule().phi0(10.5).unwrap();
    assert_eq!(phi(&again[0]).to_bits(), phi(&members[0]).to_bits());
    assert_ne!(phi(&members[0]).to_bits(), phi(&members[1]).to_bits());
    let mut phis: Vec<f64> = members.iter().map(phi).collect();
    phis.sort_by(f64::total_cmp);
    assert!((quantile(&phis, 0.5) - phi(&scenario)).abs() < 0.02);
}

#[test]
fn the_probability_maps_are_shares_that_add_up() {
    let set = CoefficientSet::from_table(table(0.01)).unwrap();
    let scenario = Scenario::new(CableParams::light(), set).unwrap();
    let members = ensemble(
        &scenario,
        EnsembleParams {
            members: 8,
            seed: 1,
        },
    )
    .unwrap()
    .unwrap();
    let speeds = linspace(9.0, 16.0, 5);
    let radii = linspace(0.0, 0.012, 3);
    let map = speed_radius_probability(&members, &speeds, &radii).unwrap();
    for k in 0..map.unstable.len() {
        let total = map.unstable[k] + map.stable[k] + map.no_equilibrium[k];
        assert!((total - 1.0).abs() < 1e-12);
        // shares of 8 members
        assert!((map.unstable[k] * 8.0 - (map.unstable[k] * 8.0).round()).abs() < 1e-9);
    }
    let angles = linspace(0.5, 1.5, 4);
    let phi = speed_angle_probability(&members, 0.0, &speeds, &angles).unwrap();
    assert!(phi.no_equilibrium.iter().all(|&p| p == 0.0));
    assert!(
        ensemble(
            &scenario,
            EnsembleParams {
                members: 1,
                seed: 0
            }
        )
        .is_err()
    );
}

#[test]
fn the_boundary_band_is_where_the_verdict_is_uncertain() {
    use stay_cable::experiments::probability::ProbabilityMap;
    let speeds = vec![9.0, 9.5, 10.0, 10.5, 11.0, 11.5];
    // one column: sure, uncertain, uncertain, sure, uncertain, sure
    let unstable = vec![1.0, 0.5, 0.2, 0.0, 0.06, 0.97];
    let map = ProbabilityMap {
        speeds,
        second: vec![0.0],
        stable: unstable.iter().map(|p| 1.0 - p).collect(),
        no_equilibrium: vec![0.0; 6],
        unstable,
        members: 100,
    };
    assert_eq!(
        map.uncertain_ranges(0, 0.05, 0.95),
        vec![(9.5, 10.0), (11.0, 11.0)]
    );
    assert!(map.uncertain_ranges(0, 0.0, 0.01).is_empty());
}
