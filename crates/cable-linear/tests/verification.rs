//! Independent cross-checks of the linear model: eigen residuals, Routh-Hurwitz against the sign
//! of Lambda, and G_k, G_d, G rebuilt by numerical differentiation of the nonlinear equations.
#![allow(clippy::unwrap_used, clippy::expect_used, clippy::panic)]

use aero_data::{AnalyticCoefficients, CoefficientSample, Derivatives};
use cable_linear::hurwitz::{characteristic_polynomial, is_hurwitz, is_stable_sign_only};
use cable_linear::{
    Analysis, CableParams, LinearSystem, ModalAnalysis, OperatingPoint, QuasiSteadyModel,
    StabilityProblem,
};
use nalgebra::{Matrix3, Matrix6, Vector3, Vector6};
use proptest::prelude::*;

/// The same coefficients at every angle (the random cases draw C and C' directly).
struct FixedSample(CoefficientSample, aero_data::Provenance);

impl aero_data::AeroCoefficients for FixedSample {
    fn sample(&self, alpha: f64) -> aero_data::Result<CoefficientSample> {
        Ok(CoefficientSample { alpha, ..self.0 })
    }
    fn alpha_range(&self) -> (f64, f64) {
        (-10.0, 10.0)
    }
    fn provenance(&self) -> &aero_data::Provenance {
        &self.1
    }
}

fn sample(cl: f64, cd: f64, cm: f64, dcl: f64, dcd: f64, dcm: f64) -> CoefficientSample {
    let d = |value, first| Derivatives {
        value,
        first,
        second: 0.0,
    };
    CoefficientSample {
        alpha: 0.0,
        lift: d(cl, dcl),
        drag: d(cd, dcd),
        moment: d(cm, dcm),
    }
}

prop_compose! {
    fn random_case()(
        mass in 5.0f64..200.0, rivulet in 0.01f64..2.0, c_x in 0.0f64..10.0, c_y in 0.0f64..20.0,
        c_phi in 0.0f64..0.2, gamma in 0.5f64..3.0, u in 1.0f64..25.0, rc in 0.0f64..0.09,
        phi0 in 0.0f64..3.0, cl in -1.0f64..1.0, cd in 0.3f64..1.5, cm in -0.2f64..0.2,
        dcl in -2.0f64..2.0, dcd in -1.0f64..1.0, dcm in -1.0f64..1.0,
    ) -> (CableParams, OperatingPoint, CoefficientSample) {
        let params = CableParams::light().with_mass(mass).with_rivulet_mass(rivulet).with_damping_x(c_x).with_damping_y(c_y).with_damping_rivulet(c_phi).with_frequency_ratio(gamma);
        let op = OperatingPoint { wind_speed: u, characteristic_radius: rc, phi0 };
        (params, op, sample(cl, cd, cm, dcl, dcd, dcm))
    }
}

proptest! {
    #![proptest_config(ProptestConfig::with_cases(300))]

    /// |G v - lambda v| / |G| is at rounding level for every mode.
    #[test]
    fn eigen_residual_is_small((params, op, s) in random_case()) {
        let analysis = Analysis::of(LinearSystem::new(&params, op, s).unwrap()).unwrap();
        let r = analysis.modes.relative_residual(&analysis.system_matrix);
        prop_assert!(r < 1e-10, "residual {r}");
        for d in analysis.modes.delta {
            prop_assert!((0.0..=1.0 + 1e-12).contains(&d));
        }
    }

    /// The Routh-Hurwitz criterion agrees with the sign of Lambda (away from marginal cases).
    #[test]
    fn routh_hurwitz_agrees_with_eigenvalues((params, op, s) in random_case()) {
        let analysis = Analysis::of(LinearSystem::new(&params, op, s).unwrap()).unwrap();
        let lambda = analysis.stability_index();
        let scale = analysis.modes.eigenvalues.iter().map(|e| e.norm()).fold(1.0, f64::max);
        prop_assume!(lambda.abs() > 1e-6 * scale);
        prop_assert_eq!(is_hurwitz(&analysis.system_matrix), lambda < 0.0, "Lambda = {}", lambda);
        // the allocation-free sign-only decision the ensemble sweeps use
        prop_assert_eq!(is_stable_sign_only(&analysis.system_matrix), lambda < 0.0, "Lambda = {}", lambda);
        let fixed = FixedSample(s, aero_data::Provenance::new("test"));
        let problem = StabilityProblem::new(params, &fixed);
        prop_assert_eq!(problem.is_stable(op).unwrap(), lambda < 0.0);
    }
}

#[test]
fn characteristic_polynomial_has_the_eigenvalues_as_roots() {
    let coefficients = AnalyticCoefficients::test_set();
    let problem = StabilityProblem::new(CableParams::light(), &coefficients);
    let analysis = problem
        .analyse(OperatingPoint {
            wind_speed: 11.0,
            characteristic_radius: 0.004,
            phi0: 0.9,
        })
        .unwrap();
    let c = characteristic_polynomial(&analysis.system_matrix);
    for lambda in analysis.modes.eigenvalues {
        let p = c
            .iter()
            .rev()
            .fold(num_complex::Complex64::new(0.0, 0.0), |acc, &ck| {
                acc * lambda + ck
            });
        let scale: f64 = c
            .iter()
            .enumerate()
            .map(|(k, ck)| ck.abs() * lambda.norm().powi(k as i32))
            .sum();
        assert!(p.norm() < 1e-10 * scale, "p({lambda}) = {p}");
    }
}

#[test]
fn diagonal_matrix_modes_are_exact() {
    // A known spectrum: G = diag(-1, -2, ..., -6) shifted, one positive entry.
    let g = Matrix6::from_diagonal(&Vector6::new(-1.0, -2.0, 0.5, -4.0, -5.0, -6.0));
    let modes = ModalAnalysis::of(&g).unwrap();
    assert!((modes.stability_index() - 0.5).abs() < 1e-14);
    assert!((modes.mode_character() - 1.0).abs() < 1e-14); // the phi component (index 2)
    assert!(!modes.is_stable() && !is_hurwitz(&g));
    let stable = Matrix6::from_diagonal(&Vector6::new(-1.0, -2.0, -0.5, -4.0, -5.0, -6.0));
    assert!(ModalAnalysis::of(&stable).unwrap().is_stable() && is_hurwitz(&stable));
}

#[test]
fn runner_up_is_the_next_mode_not_the_conjugate_of_the_leader() {
    // real spectrum: the leader 0.5 (the phi axis), the runner-up -1 (the X axis, delta 0)
    let g = Matrix6::from_diagonal(&Vector6::new(-1.0, -2.0, 0.5, -4.0, -5.0, -6.0));
    let second = ModalAnalysis::of(&g).unwrap().runner_up();
    assert!((second.stability_index + 1.0).abs() < 1e-14);
    assert!(second.mode_character.abs() < 1e-14);
    // a complex pair -0.1 +- 2i in the (X, Y) block leads; the pair -0.3 +- i in the (phi, phi')
    // block is the runner-up, with delta 1, not the leader's conjugate
    let mut g = Matrix6::<f64>::zeros();
    g[(0, 0)] = -0.1;
    g[(0, 1)] = 2.0;
    g[(1, 0)] = -2.0;
    g[(1, 1)] = -0.1;
    g[(2, 2)] = -0.3;
    g[(2, 5)] = 1.0;
    g[(5, 2)] = -1.0;
    g[(5, 5)] = -0.3;
    g[(3, 3)] = -4.0;
    g[(4, 4)] = -5.0;
    let modes = ModalAnalysis::of(&g).unwrap();
    assert!((modes.stability_index() + 0.1).abs() < 1e-12);
    assert!(modes.mode_character() < 1e-12);
    let second = modes.runner_up();
    assert!((second.stability_index + 0.3).abs() < 1e-12);
    assert!((second.mode_character - 1.0).abs() < 1e-12);
}

/// Central-difference Jacobian of Q(z, z') at the equilibrium, split into -G_k and -G_d.
fn numerical_stiffness_damping(
    model: &QuasiSteadyModel<'_>,
    z0: Vector3<f64>,
) -> (Matrix3<f64>, Matrix3<f64>) {
    let h = 1e-6;
    let mut k = Matrix3::zeros();
    let mut d = Matrix3::zeros();
    for j in 0..3 {
        let e = Vector3::ith(j, h);
        let q = |z: Vector3<f64>, v: Vector3<f64>| model.generalized_force(&z, &v).unwrap();
        let dk = (q(z0 + e, Vector3::zeros()) - q(z0 - e, Vector3::zeros())) / (2.0 * h);
        let dd = (q(z0, e) - q(z0, -e)) / (2.0 * h);
        k.set_column(j, &(-dk));
        d.set_column(j, &(-dd));
    }
    (k, d)
}

#[test]
fn finite_difference_jacobian_reproduces_the_linear_matrices() {
    let coefficients = AnalyticCoefficients::test_set();
    let cases = [
        (CableParams::light(), 10.5, 0.0, 50.0),
        (CableParams::light(), 10.5, 0.01, 50.0),
        (CableParams::light(), 9.2, 0.005, 35.0),
        (CableParams::heavy(), 14.0, 0.03, 70.0),
        (CableParams::heavy(), 12.0, 0.09, 120.0),
    ];
    for (params, u, rc, phi0_deg) in cases {
        let op = OperatingPoint {
            wind_speed: u,
            characteristic_radius: rc,
            phi0: f64::to_radians(phi0_deg),
        };
        let model = QuasiSteadyModel::new(params, op, &coefficients).unwrap();
        let system =
            LinearSystem::new(&params, op, coefficients_at(&coefficients, op.phi0)).unwrap();
        // z0 is an equilibrium of the nonlinear equations (this pins down F_0 of eq. 27).
        let q0 = model
            .generalized_force(&system.equilibrium, &Vector3::zeros())
            .unwrap();
        assert!(q0.norm() < 1e-12, "residual force at z0: {q0}");
        let (k, d) = numerical_stiffness_damping(&model, system.equilibrium);
        let scale = system.stiffness.norm() + system.damping.norm();
        let (ek, ed) = (
            (k - system.stiffness).norm() / scale,
            (d - system.damping).norm() / scale,
        );
        assert!(
            ek < 1e-8,
            "G_k mismatch {ek:e} at {op:?}\nfd {k}\nanalytic {}",
            system.stiffness
        );
        assert!(
            ed < 1e-8,
            "G_d mismatch {ed:e} at {op:?}\nfd {d}\nanalytic {}",
            system.damping
        );
        // And the full 6x6 Jacobian of the state derivative equals G of (39).
        let g = system.system_matrix().unwrap();
        let w0 = Vector6::new(
            system.equilibrium[0],
            system.equilibrium[1],
            0.0,
            0.0,
            0.0,
            0.0,
        );
        let mut jac = Matrix6::zeros();
        for j in 0..6 {
            let e = Vector6::ith(j, 1e-6);
            let col = (model.state_derivative(&(w0 + e)).unwrap()
                - model.state_derivative(&(w0 - e)).unwrap())
                / 2e-6;
            jac.set_column(j, &col);
        }
        let eg = (jac - g).norm() / g.norm();
        assert!(eg < 1e-8, "G mismatch {eg:e}");
    }
}

fn coefficients_at(c: &AnalyticCoefficients, phi0: f64) -> CoefficientSample {
    use aero_data::AeroCoefficients;
    c.sample(phi0).unwrap()
}

#[test]
fn printed_sign_of_eq_31_would_fail_the_jacobian_check() {
    // The paper's eq. (31) is the expansion of -M^. Flipping the moment terms of G_k and G_d as
    // (31) would imply gives matrices the nonlinear model does not have: the check can fail.
    let coefficients = AnalyticCoefficients::test_set();
    let params = CableParams::light();
    let op = OperatingPoint {
        wind_speed: 10.5,
        characteristic_radius: 0.01,
        phi0: 0.9,
    };
    let model = QuasiSteadyModel::new(params, op, &coefficients).unwrap();
    let system = LinearSystem::new(&params, op, coefficients_at(&coefficients, op.phi0)).unwrap();
    let (k, _) = numerical_stiffness_damping(&model, system.equilibrium);
    let g = system.groups;
    let printed = -g.mu4 * g.mu6 * system.coefficients.moment.first - g.mu2 * op.phi0.sin();
    assert!(
        (k[(2, 2)] - printed).abs() > 1.0,
        "{} vs {printed}",
        k[(2, 2)]
    );
}
