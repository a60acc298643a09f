//! The strip model against the section model: a uniform cable reduces to the section projected on
//! its mode (the section's eigenvalues are the strip model's, the rest are the rivulet's on a
//! cable held still), for one mode and for two; the per-unit-length matrices against the
//! dimensionless ones; a dry strip against the section's X-Y block.
#![allow(clippy::unwrap_used, clippy::expect_used, clippy::panic)]

use aero_data::{AnalyticCoefficients, CoefficientSample, Derivatives};
use cable_linear::{
    Analysis, CableParams, LinearSystem, ModalPlane, OperatingPoint, SectionMatrices,
    StabilityProblem, Strip, StripModel, StructuralMode,
};
use num_complex::Complex64;
use proptest::prelude::*;

const LENGTH: f64 = 120.0;

fn section_analysis(params: &CableParams, point: OperatingPoint) -> Analysis {
    StabilityProblem::new(*params, &AnalyticCoefficients::test_set())
        .analyse(point)
        .unwrap()
}

/// Uniform strips at the midpoints of N equal parts, string shapes of the given mode numbers.
fn uniform_cable(
    system: &LinearSystem,
    params: &CableParams,
    count: usize,
    numbers: &[u32],
    frequency_scale: &[f64],
) -> StripModel {
    let loads = system.per_unit_length(params).loads;
    let width = LENGTH / count as f64;
    let shape = |n: u32, s: f64| (f64::from(n) * std::f64::consts::PI * s / LENGTH).sin();
    let strips = (0..count)
        .map(|j| {
            let s = (j as f64 + 0.5) * width;
            Strip {
                length: width,
                diameter: params.diameter,
                loads,
                has_rivulet: true,
                out_of_plane_shape: numbers.iter().map(|&n| shape(n, s)).collect(),
                in_plane_shape: numbers.iter().map(|&n| shape(n, s)).collect(),
            }
        })
        .collect();
    let g = system.groups;
    let modes = numbers
        .iter()
        .zip(frequency_scale)
        .map(|(&number, &scale)| StructuralMode {
            number,
            out_of_plane: ModalPlane {
                circular_frequency: scale * g.omega,
                damping_ratio: g.xi_x,
            },
            in_plane: ModalPlane {
                circular_frequency: scale * g.gamma * g.omega,
                damping_ratio: g.xi_y,
            },
        })
        .collect();
    StripModel::new(strips, modes).unwrap()
}

/// Remove from `pool` the eigenvalue nearest `target`, returning the distance relative to
/// max(|target|, 1).
fn take_nearest(pool: &mut Vec<Complex64>, target: Complex64) -> f64 {
    let (index, distance) = pool
        .iter()
        .enumerate()
        .map(|(i, l)| (i, (l - target).norm()))
        .min_by(|a, b| a.1.total_cmp(&b.1))
        .unwrap();
    pool.swap_remove(index);
    distance / target.norm().max(1.0)
}

/// The two roots of m lambda^2 + c lambda + k (the rivulet on a still cable).
fn rivulet_alone(loads: &SectionMatrices) -> [Complex64; 2] {
    let (m, c, k) = (
        loads.mass[(2, 2)],
        loads.damping[(2, 2)],
        loads.stiffness[(2, 2)],
    );
    let root = Complex64::new(c * c - 4.0 * m * k, 0.0).sqrt();
    [(-c + root) / (2.0 * m), (-c - root) / (2.0 * m)]
}

/// The strip model's eigenvalues are the section's of every mode (scaled to its frequency) and
/// the still-cable rivulet's for the rest; returns the largest relative mismatch.
fn reduction_mismatch(
    params: &CableParams,
    point: OperatingPoint,
    count: usize,
    numbers: &[u32],
    scales: &[f64],
) -> f64 {
    let mut worst: f64 = 0.0;
    let mut pool = Vec::new();
    let mut system = None;
    for (k, &scale) in scales.iter().enumerate() {
        // the section of mode k: the same cable with its frequency scaled
        let omega = params.omega() * scale;
        let section = params
            .with_stiffness_x(params.total_mass() * omega * omega)
            .with_damping_x(params.damping_x * scale)
            .with_damping_y(params.damping_y * scale);
        let analysis = section_analysis(&section, point);
        if k == 0 {
            system = Some(analysis.system);
            let model = uniform_cable(&analysis.system, params, count, numbers, scales);
            pool = model.analyse().unwrap().eigenvalues;
        }
        for lambda in analysis.modes.eigenvalues {
            worst = worst.max(take_nearest(&mut pool, lambda * omega));
        }
    }
    let loads = system.unwrap().per_unit_length(params).loads;
    for _ in 0..(count - numbers.len()) {
        for root in rivulet_alone(&loads) {
            worst = worst.max(take_nearest(&mut pool, root));
        }
    }
    assert!(pool.is_empty());
    worst
}

fn paper_point() -> OperatingPoint {
    OperatingPoint {
        wind_speed: 10.5,
        characteristic_radius: 0.0,
        phi0: 50f64.to_radians(),
    }
}

#[test]
fn a_uniform_cable_with_one_mode_is_the_section_model() {
    let mismatch = reduction_mismatch(&CableParams::light(), paper_point(), 24, &[2], &[1.0]);
    assert!(mismatch < 1e-9, "relative mismatch {mismatch:e}");
}

#[test]
fn a_uniform_cable_with_two_modes_is_two_section_models() {
    // mode 1 at the section's frequency, mode 3 at three times it: the samples of sin(pi s / L)
    // and sin(3 pi s / L) at the midpoints are orthogonal, so the modes do not couple
    let point = OperatingPoint {
        characteristic_radius: 0.012,
        ..paper_point()
    };
    let mismatch = reduction_mismatch(&CableParams::heavy(), point, 16, &[1, 3], &[1.0, 3.0]);
    assert!(mismatch < 1e-9, "relative mismatch {mismatch:e}");
}

#[test]
fn the_leading_mode_of_a_uniform_cable_has_the_sections_mode_character() {
    let params = CableParams::light();
    let analysis = section_analysis(&params, paper_point());
    let model = uniform_cable(&analysis.system, &params, 20, &[1], &[1.0]);
    let strips = model.analyse().unwrap();
    let leading = &strips.leading[0];
    let omega = analysis.system.groups.omega;
    let section_leading = analysis.modes.eigenvalues[0] * omega;
    // the section's leading mode leads the strip model too (the still-cable rivulet is damped)
    assert!((leading.eigenvalue - section_leading).norm() < 1e-9 * section_leading.norm());
    assert!(
        (leading.rivulet_share - analysis.mode_character()).abs() < 1e-8,
        "{} against {}",
        leading.rivulet_share,
        analysis.mode_character()
    );
    for content in &strips.leading {
        assert!(
            content.relative_residual < 1e-12,
            "{:e}",
            content.relative_residual
        );
    }
    let shares = &leading.mode_shares[0];
    assert!((shares[0] + shares[1] - 1.0).abs() < 1e-12);
}

#[test]
fn the_per_length_matrices_are_the_dimensionless_ones_in_physical_time() {
    let params = CableParams::light();
    let analysis = section_analysis(&params, paper_point());
    let per_length = analysis.system.per_unit_length(&params);
    let dry_strip = |m: &SectionMatrices| {
        let model = StripModel::new(
            vec![Strip {
                length: 1.0,
                diameter: params.diameter,
                loads: *m,
                has_rivulet: true,
                out_of_plane_shape: vec![1.0],
                in_plane_shape: vec![1.0],
            }],
            vec![StructuralMode {
                number: 1,
                out_of_plane: ModalPlane {
                    circular_frequency: analysis.system.groups.omega,
                    damping_ratio: analysis.system.groups.xi_x,
                },
                in_plane: ModalPlane {
                    circular_frequency: analysis.system.groups.gamma * analysis.system.groups.omega,
                    damping_ratio: analysis.system.groups.xi_y,
                },
            }],
        )
        .unwrap();
        model.analyse().unwrap().eigenvalues
    };
    // one strip of unit length with a unit shape is the section itself
    let mut pool = dry_strip(&per_length.loads);
    for lambda in analysis.modes.eigenvalues {
        let mismatch = take_nearest(&mut pool, lambda * analysis.system.groups.omega);
        assert!(mismatch < 1e-10, "{mismatch:e}");
    }
    // the springs are the section's: k_x = (m + m_r) omega^2
    let k_x = per_length.structural.stiffness[(0, 0)];
    assert!((k_x - params.stiffness_x).abs() < 1e-9 * params.stiffness_x);
    assert!((per_length.structural.damping[(0, 0)] - params.damping_x).abs() < 1e-12);
    assert!((per_length.structural.damping[(1, 1)] - params.damping_y).abs() < 1e-12);
    // the mass matrix is symmetric: M_13 = M_31 = m_r R sin(phi0)
    let m = per_length.total.mass;
    assert!((m[(0, 2)] - m[(2, 0)]).abs() < 1e-14);
    let expected = params.rivulet_mass * params.radius() * paper_point().phi0.sin();
    assert!((m[(0, 2)] - expected).abs() < 1e-14);
}

#[test]
fn a_dry_strip_is_the_sections_wind_block_without_lift() {
    let params = CableParams::light();
    let point = paper_point();
    let d = |value| Derivatives {
        value,
        first: 0.0,
        second: 0.0,
    };
    let plain = CoefficientSample {
        alpha: point.phi0,
        lift: d(0.0),
        drag: d(1.1),
        moment: d(0.0),
    };
    let loads = LinearSystem::new(&params, point, plain)
        .unwrap()
        .per_unit_length(&params)
        .loads;
    let dry = SectionMatrices::dry(
        params.total_mass(),
        params.diameter,
        point.wind_speed,
        params.air_density,
        1.1,
    );
    for (a, b) in [
        (loads.mass, dry.mass),
        (loads.damping, dry.damping),
        (loads.stiffness, dry.stiffness),
    ] {
        for r in 0..2 {
            for c in 0..2 {
                assert!(
                    (a[(r, c)] - b[(r, c)]).abs() < 1e-9 * (1.0 + a[(r, c)].abs()),
                    "({r}, {c}): {} against {}",
                    a[(r, c)],
                    b[(r, c)]
                );
            }
        }
    }
}

proptest! {
    #![proptest_config(ProptestConfig::with_cases(40))]

    /// The reduction holds for any section and operating point the linear model accepts.
    #[test]
    fn any_uniform_cable_reduces_to_its_section(
        mass in 5.0f64..200.0, rivulet in 0.01f64..2.0, c_x in 0.0f64..10.0, c_y in 0.0f64..20.0,
        c_phi in 0.0f64..0.2, gamma in 0.5f64..3.0, u in 1.0f64..25.0, rc in 0.0f64..0.09,
        phi0 in 0.2f64..1.4, count in 2usize..12,
    ) {
        let params = CableParams::light().with_mass(mass).with_rivulet_mass(rivulet).with_damping_x(c_x).with_damping_y(c_y).with_damping_rivulet(c_phi).with_frequency_ratio(gamma);
        let point = OperatingPoint { wind_speed: u, characteristic_radius: rc, phi0 };
        let mismatch = reduction_mismatch(&params, point, count, &[1], &[1.0]);
        prop_assert!(mismatch < 1e-8, "relative mismatch {mismatch:e}");
    }
}
