//! The scenario derives what the experiments need from one cable, and the experiments give the
//! numbers the model crates give when called directly.
#![allow(clippy::unwrap_used, clippy::expect_used, clippy::panic)]

use stay_cable::aero_data::roots::RootScanParams;
use stay_cable::aero_data::{AnalyticCoefficients, Provenance};
use stay_cable::cable_linear::StabilityProblem;
use stay_cable::experiments::coupled::coupled_setup;
use stay_cable::experiments::linear::{
    RIVULET_MODE_CHARACTER, analyse, cable_mode_bands, equilibrium_bracket, linear_history_of,
    speed_radius_study,
};
use stay_cable::grid::linspace;
use stay_cable::{
    AeroCoefficients, CableParams, CoefficientSet, CoefficientTable, Phi0Source, Phi0Table,
    Scenario, StayCableError,
};

fn test_table() -> CoefficientTable {
    let set = AnalyticCoefficients::test_set();
    let alpha = linspace(0.0, 120f64.to_radians(), 49);
    let s: Vec<_> = alpha.iter().map(|&a| set.sample(a).unwrap()).collect();
    CoefficientTable::new(
        Provenance::new("test set"),
        alpha,
        s.iter().map(|x| x.lift.value).collect(),
        s.iter().map(|x| x.drag.value).collect(),
        s.iter().map(|x| x.moment.value).collect(),
    )
    .unwrap()
}

fn scenario(cable: CableParams) -> Scenario {
    Scenario::new(cable, CoefficientSet::from_table(test_table()).unwrap()).unwrap()
}

#[test]
fn the_vortex_body_is_the_cables_own_section() {
    let mut cable = CableParams::light();
    cable.diameter = 0.2;
    let s = scenario(cable);
    let map = s.vortex_body(0.7).unwrap();
    assert!((map.radius() - 0.1).abs() < 1e-15);
    assert!((s.plain_body().unwrap().radius() - 0.1).abs() < 1e-15);
}

#[test]
fn the_frictionless_phi0_balances_the_cables_own_rivulet() {
    for mass in [0.254, 0.6] {
        let cable = CableParams::light().with_rivulet_mass(mass);
        let s = scenario(cable);
        let (lo, hi) = equilibrium_bracket(&s);
        let mut found = 0;
        for u in [9.0, 10.5, 12.0, 14.0] {
            let Ok(phi0) = s.phi0_rule().phi0(u) else {
                continue;
            };
            found += 1;
            assert!((lo..=hi).contains(&phi0));
            let c_m = s.coefficients().sample(phi0).unwrap().moment.value;
            let h = mass * cable.gravity * phi0.cos()
                + cable.air_density * cable.diameter * u * u * c_m;
            assert!(h.abs() < 1e-8, "U = {u}: residual {h}");
        }
        assert!(found > 0, "no equilibrium for m_r = {mass}");
    }
}

#[test]
fn another_cable_moves_the_frictionless_phi0() {
    let light = scenario(CableParams::light());
    let heavier = light
        .with_cable(CableParams::light().with_rivulet_mass(0.5))
        .unwrap();
    let u = 12.0;
    let (a, b) = (
        light.phi0_rule().phi0(u).unwrap(),
        heavier.phi0_rule().phi0(u).unwrap(),
    );
    assert!((a - b).abs() > 1e-6, "{a} vs {b}");
}

#[test]
fn a_phi0_table_replaces_the_equilibrium() {
    let table = Phi0Table::new(
        Provenance::new("test"),
        vec![8.0, 12.0, 16.0],
        vec![0.8, 0.9, 1.0],
    )
    .unwrap();
    let s = scenario(CableParams::light())
        .with_phi0(Phi0Source::Table(table))
        .unwrap();
    assert!((s.phi0_rule().phi0(12.0).unwrap() - 0.9).abs() < 1e-9);
}

#[test]
fn invalid_input_is_a_typed_error() {
    let bad = CableParams::light().with_mass(-1.0);
    let err = Scenario::new(bad, CoefficientSet::from_table(test_table()).unwrap()).unwrap_err();
    assert!(matches!(err, StayCableError::Linear(_)), "{err:?}");
    let s = scenario(CableParams::light());
    let mut vortex = *s.vortex();
    vortex.rivulet_height = f64::NAN;
    let err = s.with_vortex(vortex).unwrap_err();
    assert!(
        matches!(
            err,
            StayCableError::InvalidParameter {
                name: "rivulet_height",
                ..
            }
        ),
        "{err:?}"
    );
}

#[test]
fn the_linear_experiment_is_the_linear_crate() {
    let s = scenario(CableParams::light());
    let via_library = analyse(&s, 10.5, 0.005).unwrap();
    let problem = StabilityProblem::new(CableParams::light(), s.coefficients());
    let direct = problem.analyse_with(s.phi0_rule(), 10.5, 0.005).unwrap();
    // the same computation, so the same bits
    assert_eq!(
        via_library.stability_index().to_bits(),
        direct.stability_index().to_bits()
    );
    assert_eq!(
        via_library.mode_character().to_bits(),
        direct.mode_character().to_bits()
    );
}

#[test]
fn the_speed_radius_study_is_consistent_with_its_map() {
    let s = scenario(CableParams::light());
    let speeds = linspace(9.0, 16.0, 29);
    let radii = linspace(0.0, 0.012, 4);
    let study = speed_radius_study(&s, &speeds, &radii, &[0.0, 0.012], Default::default()).unwrap();
    let unstable = study.unstable_points();
    assert!(unstable <= study.analysed_points());
    assert!(study.rivulet_mode_points() <= unstable);
    for b in &study.boundaries {
        let stable = b.stable();
        assert!(stable.iter().all(|(a, c)| a < c));
        let length: f64 = stable.iter().map(|(a, c)| c - a).sum();
        assert!((length - b.stable_length()).abs() < 1e-12);
        if let Some((a, c)) = b.widest_stable() {
            assert!(stable.iter().all(|(x, y)| y - x <= c - a));
        }
        // every analysed grid speed inside a stable interval has Lambda <= 0 (within the
        // boundary's root tolerance)
        let k = radii
            .iter()
            .position(|r| (r - b.characteristic_radius).abs() < 1e-15)
            .unwrap();
        for (i, &u) in speeds.iter().enumerate() {
            let p = study.map.at(i, k);
            if stable.iter().any(|(a, c)| u > a + 1e-6 && u < c - 1e-6) {
                let lambda = p.stability_index().unwrap();
                assert!(lambda <= 0.0, "U = {u}: {lambda}");
            }
        }
    }
}

#[test]
fn the_coupled_equilibrium_balances_the_steady_loads() {
    let s = scenario(CableParams::heavy());
    let setup = coupled_setup(&s, 10.5).unwrap().unwrap();
    let cable = s.cable();
    let sample = s.coefficients().sample(setup.phi0).unwrap();
    let q = 0.5 * cable.air_density * 10.5 * 10.5 * cable.diameter;
    assert!((setup.rest.x * cable.stiffness_x - q * sample.drag.value).abs() < 1e-9);
    let k_y = cable.stiffness_x * cable.frequency_ratio.powi(2);
    let weight = cable.total_mass() * cable.gravity;
    assert!((setup.rest.y * k_y - (q * sample.lift.value - weight)).abs() < 1e-9);
    // no equilibrium is a finding, not a failure
    let none = coupled_setup(&s, 0.5).unwrap();
    assert!(none.is_err());
}

#[test]
fn a_wider_study_restricted_to_a_window_agrees_with_the_study_of_the_window() {
    // 6-18 m/s in steps of 0.25 m/s contains the 9-16 m/s grid of the same step
    let s = scenario(CableParams::light());
    let radii = [0.0, 0.012];
    let scan = RootScanParams {
        samples: 96,
        ..RootScanParams::default()
    };
    let wide = speed_radius_study(&s, &linspace(6.0, 18.0, 49), &radii, &radii, scan).unwrap();
    let narrow_scan = RootScanParams {
        samples: 56,
        ..RootScanParams::default()
    };
    let narrow =
        speed_radius_study(&s, &linspace(9.0, 16.0, 29), &radii, &radii, narrow_scan).unwrap();
    let cut = wide.within((9.0, 16.0));
    assert_eq!(cut.map.speeds.len(), narrow.map.speeds.len());
    for (a, b) in cut.map.speeds.iter().zip(&narrow.map.speeds) {
        assert!((a - b).abs() < 1e-12, "{a} against {b}");
    }
    assert_eq!(cut.analysed_points(), narrow.analysed_points());
    assert_eq!(cut.unstable_points(), narrow.unstable_points());
    assert_eq!(cut.rivulet_mode_points(), narrow.rivulet_mode_points());
    assert!(cut.boundaries.iter().any(|b| !b.stable().is_empty()));
    assert!(wide.map.speeds.len() > cut.map.speeds.len());
    for (c, n) in cut.boundaries.iter().zip(&narrow.boundaries) {
        let (cs, ns) = (c.stable(), n.stable());
        assert_eq!(cs.len(), ns.len(), "{cs:?} against {ns:?}");
        for ((a, b), (p, q)) in cs.iter().zip(&ns) {
            // the same roots, found from different scan points
            assert!(
                (a - p).abs() < 1e-6 && (b - q).abs() < 1e-6,
                "{cs:?} against {ns:?}"
            );
        }
        assert!(c.stable().iter().all(|(a, b)| *a >= 9.0 && *b <= 16.0));
    }
    // the cut keeps nothing outside the window, and the whole window where the wide study has it
    assert!(
        cut.map
            .skipped
            .iter()
            .all(|k| (9.0..=16.0).contains(&k.wind_speed))
    );
    assert!(
        cut.equilibrium_ranges
            .iter()
            .all(|(a, b)| *a >= 9.0 && *b <= 16.0 && a <= b)
    );
}

#[test]
fn the_growth_envelope_bounds_the_record_and_touches_it_at_the_fitted_rate() {
    let s = scenario(CableParams::light());
    let analysis = analyse(&s, 10.5, 0.0).unwrap();
    let initial = stay_cable::Deviation {
        phi: 0.1,
        ..stay_cable::Deviation::default()
    };
    let run = linear_history_of(&s, analysis, initial, 40.0, 0.02).unwrap();
    let envelope = run.growth_envelope(|d| d.phi);
    let record: Vec<f64> = run.history.states.iter().map(|d| d.phi.abs()).collect();
    // above the record everywhere, on it somewhere
    assert!(
        record
            .iter()
            .zip(&envelope)
            .all(|(r, e)| *r <= e * (1.0 + 1e-12))
    );
    assert!(
        record
            .iter()
            .zip(&envelope)
            .any(|(r, e)| (e - r).abs() <= 1e-12 * e)
    );
    // a straight line on a log axis with the slope of the fitted rate
    let dt = run.history.time[1] - run.history.time[0];
    for w in envelope.windows(2) {
        let slope = (w[1] / w[0]).ln() / dt;
        assert!((slope - run.growth_rate).abs() < 1e-9 * run.growth_rate.abs().max(1.0));
    }
}

#[test]
fn cable_mode_bands_are_the_runs_of_flagged_grid_speeds() {
    // the embedded default set: the test set has no cable-mode band
    let s = Scenario::paper_light().unwrap();
    let speeds = linspace(6.0, 18.0, 241);
    let found = cable_mode_bands(&s, &speeds, 0.0).unwrap();
    assert!(!found.bands.is_empty(), "the test set has cable-mode bands");
    assert!((found.step - 0.05).abs() < 1e-12);
    assert_eq!(found.range, (6.0, 18.0));
    // each grid speed is flagged (a cable mode grows there) exactly when it lies in a band,
    // and the speeds between two bands include an unflagged one
    let flagged = |u: f64| {
        analyse(&s, u, 0.0)
            .is_ok_and(|a| a.stability_index() > 0.0 && a.mode_character() < RIVULET_MODE_CHARACTER)
    };
    for &u in &speeds {
        let inside = found
            .bands
            .iter()
            .any(|&(a, b)| u >= a - 1e-9 && u <= b + 1e-9);
        assert_eq!(inside, flagged(u), "U = {u}");
    }
    for pair in found.bands.windows(2) {
        assert!(pair[1].0 - pair[0].1 > 1.5 * found.step);
    }
    if let Some(((a, b), width)) = found.widest() {
        assert!((width - (b - a + found.step)).abs() < 1e-12);
    }
    assert!(cable_mode_bands(&s, &speeds[..1], 0.0).is_err());
}
