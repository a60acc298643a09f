//! The frictionless equilibrium m_r g cos(phi0) + rho_a D U^2 C_m(phi0) = 0 of a cable's rivulet.
#![allow(clippy::unwrap_used, clippy::expect_used, clippy::panic)]

use aero_data::fit::FourierSeries;
use aero_data::{AeroError, AnalyticCoefficients, EquilibriumAngle, Provenance};
use cable_linear::{CableParams, FrictionlessEquilibrium, LinearError, RootChoice};

/// C_m = c sin(alpha): the balance m_r g cos(phi) + rho D U^2 c sin(phi) = 0 has the closed-form
/// root tan(phi0) = -m_r g / (rho D U^2 c).
fn sine_moment(c: f64) -> AnalyticCoefficients {
    AnalyticCoefficients {
        provenance: Provenance::new("test: C_m = c sin(alpha)"),
        lift: FourierSeries::new(0.0, &[], &[]),
        drag: FourierSeries::new(1.0, &[], &[]),
        moment: FourierSeries::new(0.0, &[], &[c]),
        range: (-10.0, 10.0),
    }
}

#[test]
fn root_matches_the_closed_form() {
    let balance = CableParams::light();
    let c = -0.2;
    let solver = FrictionlessEquilibrium::new(sine_moment(c), balance, (0.0, 3.0)).unwrap();
    for u in [8.0, 10.5, 14.0] {
        let exact = (-balance.rivulet_mass * balance.gravity
            / (balance.air_density * balance.diameter * u * u * c))
            .atan();
        let phi0 = solver.phi0(u).unwrap();
        assert!((phi0 - exact).abs() < 1e-10, "U = {u}: {phi0} vs {exact}");
        assert!(solver.torque_balance(u, phi0).unwrap().abs() < 1e-9);
    }
}

#[test]
fn no_root_and_several_roots_are_errors() {
    let balance = CableParams::light();
    // positive c: the root lies in the second quadrant, none in (0.1, 1.5)
    let solver = FrictionlessEquilibrium::new(sine_moment(0.2), balance, (0.1, 1.5)).unwrap();
    assert!(matches!(solver.phi0(10.0), Err(AeroError::NoRoot { .. })));
    // over a full turn the balance changes sign twice
    let solver = FrictionlessEquilibrium::new(sine_moment(0.2), balance, (-3.0, 3.0)).unwrap();
    let roots = match solver.phi0(10.0) {
        Err(AeroError::MultipleRoots { roots, .. }) => roots,
        other => panic!("{other:?}"),
    };
    assert_eq!(roots.len(), 2);
    // exactly one of them has a positive stiffness dh/dphi0 > 0, and that one is chosen
    let stable = solver.with_choice(RootChoice::StaticallyStable);
    let chosen = stable.phi0(10.0).unwrap();
    assert!(roots.iter().any(|r| (r - chosen).abs() < 1e-12));
    assert!(stable.torque_balance_slope(10.0, chosen).unwrap() > 0.0);
    let other = roots.iter().find(|r| (*r - chosen).abs() > 1e-6).unwrap();
    assert!(stable.torque_balance_slope(10.0, *other).unwrap() < 0.0);
}

#[test]
fn slope_of_the_balance_matches_finite_differences() {
    let solver = FrictionlessEquilibrium::new(
        AnalyticCoefficients::test_set(),
        CableParams::light(),
        (0.0, 3.0),
    )
    .unwrap();
    for phi in [0.3, 0.9, 2.0] {
        let h = 1e-6;
        let fd = (solver.torque_balance(11.0, phi + h).unwrap()
            - solver.torque_balance(11.0, phi - h).unwrap())
            / (2.0 * h);
        let slope = solver.torque_balance_slope(11.0, phi).unwrap();
        assert!(
            (fd - slope).abs() < 1e-6 * (1.0 + slope.abs()),
            "{fd} vs {slope}"
        );
    }
}

#[test]
fn bad_constants_are_rejected() {
    let bad = CableParams::light().with_rivulet_mass(-1.0);
    assert!(matches!(
        FrictionlessEquilibrium::new(sine_moment(0.2), bad, (0.0, 1.0)),
        Err(LinearError::InvalidParameter {
            name: "m_r (rivulet_mass)",
            ..
        })
    ));
    assert!(
        FrictionlessEquilibrium::new(sine_moment(0.2), CableParams::light(), (1.0, 0.0)).is_err()
    );
}

#[test]
fn test_set_has_an_equilibrium_near_fifty_degrees_at_ten_and_a_half_metres_per_second() {
    let solver = FrictionlessEquilibrium::new(
        AnalyticCoefficients::test_set(),
        CableParams::light(),
        (20f64.to_radians(), 90f64.to_radians()),
    )
    .unwrap();
    let phi0 = solver.phi0(10.5).unwrap().to_degrees();
    assert!((40.0..60.0).contains(&phi0), "{phi0}");
}

#[test]
fn a_solver_for_another_cable_is_a_new_solver_to_the_bit() {
    let light = CableParams::light();
    let other = light.with_gravity(7.5).with_rivulet_mass(0.31);
    let first = FrictionlessEquilibrium::new(sine_moment(-0.2), light, (0.0, 3.0)).unwrap();
    let reused = first.for_cable(other).unwrap();
    let fresh = FrictionlessEquilibrium::new(sine_moment(-0.2), other, (0.0, 3.0)).unwrap();
    assert_eq!(reused, fresh);
    let mut found = 0;
    for u in [2.0, 6.0, 9.0, 12.5, 20.0] {
        match (reused.phi0(u), fresh.phi0(u)) {
            (Ok(a), Ok(b)) => {
                assert_eq!(a.to_bits(), b.to_bits());
                found += 1;
            }
            (a, b) => assert_eq!(format!("{a:?}"), format!("{b:?}")),
        }
    }
    assert!(found >= 2);
    assert!(first.for_cable(light.with_rivulet_mass(-1.0)).is_err());
}
