//! The strip model in time against the linear strip model and against its own energy: the
//! Jacobian of the nonlinear equations at the static equilibrium has the linear model's
//! eigenvalues, and E(T) - E(0) equals the work of the non-conservative loads, converging at
//! fourth order in the step.
#![allow(clippy::unwrap_used, clippy::expect_used, clippy::panic)]

use aero_data::AnalyticCoefficients;
use cable_coupled::{DynamicStrip, StripDynamics, run_strips};
use cable_linear::{
    CableParams, LinearSystem, ModalPlane, OperatingPoint, SectionMatrices, Strip, StripModel,
    StructuralMode,
};
use nalgebra::DMatrix;
use num_complex::Complex64;

const LENGTH: f64 = 100.0;
const COUNT: usize = 8;
const DRY_DRAG: f64 = 0.9;

fn modes() -> Vec<StructuralMode> {
    (1..=2)
        .map(|n| StructuralMode {
            number: n,
            out_of_plane: ModalPlane {
                circular_frequency: 5.0 * f64::from(n),
                damping_ratio: 0.003,
            },
            in_plane: ModalPlane {
                circular_frequency: 5.3 * f64::from(n),
                damping_ratio: 0.002,
            },
        })
        .collect()
}

/// Eight strips in a sheared wind (8.5 to 12 m/s), the last one dry, phi0 varying along the span.
fn strips() -> Vec<DynamicStrip> {
    let width = LENGTH / COUNT as f64;
    (0..COUNT)
        .map(|j| {
            let s = (j as f64 + 0.5) * width;
            let shape = |n: f64| (n * std::f64::consts::PI * s / LENGTH).sin();
            DynamicStrip {
                length: width,
                section: CableParams::light().with_damping_rivulet(0.02),
                wind_speed: 8.5 + 0.5 * j as f64,
                characteristic_radius: 0.01,
                rivulet_angle: (j + 1 < COUNT).then(|| (45.0 + 2.0 * j as f64).to_radians()),
                dry_drag_coefficient: DRY_DRAG,
                out_of_plane_shape: vec![shape(1.0), shape(2.0)],
                in_plane_shape: vec![shape(1.0), shape(2.0)],
            }
        })
        .collect()
}

/// The linear strip model of the same strips.
fn linear_model(coefficients: &AnalyticCoefficients) -> StripModel {
    let linear = strips()
        .into_iter()
        .map(|d| {
            let loads = match d.rivulet_angle {
                Some(phi0) => {
                    let point = OperatingPoint {
                        wind_speed: d.wind_speed,
                        characteristic_radius: d.characteristic_radius,
                        phi0,
                    };
                    let sample = aero_data::AeroCoefficients::sample(coefficients, phi0).unwrap();
                    LinearSystem::new(&d.section, point, sample)
                        .unwrap()
                        .per_unit_length(&d.section)
                        .loads
                }
                None => SectionMatrices::dry(
                    d.section.mass,
                    d.section.diameter,
                    d.wind_speed,
                    d.section.air_density,
                    DRY_DRAG,
                ),
            };
            Strip {
                length: d.length,
                diameter: d.section.diameter,
                loads,
                has_rivulet: d.rivulet_angle.is_some(),
                out_of_plane_shape: d.out_of_plane_shape,
                in_plane_shape: d.in_plane_shape,
            }
        })
        .collect();
    StripModel::new(linear, modes()).unwrap()
}

#[test]
fn the_jacobian_at_equilibrium_has_the_linear_strip_models_eigenvalues() {
    let coefficients = AnalyticCoefficients::test_set();
    let model = StripDynamics::new(strips(), modes(), &coefficients).unwrap();
    let rest = model.equilibrium().unwrap();
    // at the equilibrium nothing moves
    let (rate, _) = model.derivative(&rest).unwrap();
    assert!(rate.amax() < 1e-9, "rate at equilibrium {}", rate.amax());
    let size = rest.len();
    let jacobian = DMatrix::from_fn(size, size, |i, k| {
        let h = 1e-5 * rest[k].abs().max(1e-2);
        let (mut up, mut down) = (rest.clone(), rest.clone());
        up[k] += h;
        down[k] -= h;
        (model.derivative(&up).unwrap().0[i] - model.derivative(&down).unwrap().0[i]) / (2.0 * h)
    });
    let mut nonlinear: Vec<Complex64> = jacobian.complex_eigenvalues().iter().copied().collect();
    let linear = linear_model(&coefficients).analyse().unwrap().eigenvalues;
    assert_eq!(linear.len(), nonlinear.len());
    for lambda in linear {
        let (index, distance) = nonlinear
            .iter()
            .enumerate()
            .map(|(i, l)| (i, (l - lambda).norm()))
            .min_by(|a, b| a.1.total_cmp(&b.1))
            .unwrap();
        assert!(
            distance < 1e-7 * lambda.norm().max(1.0),
            "linear {lambda}, nearest nonlinear {} ({distance:e})",
            nonlinear[index]
        );
        nonlinear.swap_remove(index);
    }
}

#[test]
fn the_energy_balance_closes_at_fourth_order_in_the_step() {
    let coefficients = AnalyticCoefficients::test_set();
    let model = StripDynamics::new(strips(), modes(), &coefficients).unwrap();
    let mut start = model.equilibrium().unwrap();
    start[0] += 0.05; // mode 1 out of plane, m
    start[3] += 0.02; // mode 2 in plane
    let residual = |step: f64| {
        let run = run_strips(&model, start.clone(), 4.0, step, 10).unwrap();
        let swing = run
            .energy
            .iter()
            .fold(0.0f64, |a, e| a.max((e - run.energy[0]).abs()));
        assert!(swing > 1.0, "the run should exchange energy: {swing} J");
        run.energy_residual()
    };
    let (coarse, fine) = (residual(4e-3), residual(2e-3));
    // measured: 4.7e-8 and 1.1e-9 (a ratio of 41)
    assert!(fine < 1e-8, "residual {fine:e} at 2 ms");
    assert!(
        coarse / fine > 12.0,
        "residuals {coarse:e} and {fine:e}: not fourth order"
    );
}

#[test]
fn bad_runs_are_refused_by_name() {
    let coefficients = AnalyticCoefficients::test_set();
    let model = StripDynamics::new(strips(), modes(), &coefficients).unwrap();
    let start = model.equilibrium().unwrap();
    let message = run_strips(&model, start.clone(), 1.0, 0.0, 1)
        .unwrap_err()
        .to_string();
    assert!(message.contains("step (s)"), "{message}");
    let message = run_strips(&model, start, -1.0, 1e-3, 1)
        .unwrap_err()
        .to_string();
    assert!(message.contains("duration (s)"), "{message}");
    assert!(StripDynamics::new(Vec::new(), modes(), &coefficients).is_err());
}
