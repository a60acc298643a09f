//! Vortex dynamics and loads: Foppl equilibrium, the impulse formula against the contour
//! formula, M_1 = 0 on a circle, Kelvin and the circulation budget through shedding.
#![allow(clippy::unwrap_used, clippy::expect_used, clippy::panic)]

use num_complex::Complex64;
use proptest::prelude::*;
use vortex2d::kernel::fmm::FmmParams;
use vortex2d::kernel::{Backend, CoreModel, Kernel, Summation, VortexSet};
use vortex2d::loads::contour_integrals;
use vortex2d::surface::{Quadrature, SurfaceFlow};
use vortex2d::{Flow, RivuletMap, VortexParams, VortexSimulation, driver};

const R: f64 = 0.09;
const RHO: f64 = 1.293;

/// Foppl's symmetric pair behind a cylinder: y = (r^2 - R^2)/(2 r), Gamma = 4 pi U y (1 - R^4/r^4).
fn foppl_pair(u: f64, r: f64) -> [(Complex64, f64); 2] {
    let y = (r * r - R * R) / (2.0 * r);
    let x = (r * r - y * y).sqrt();
    let gamma = 4.0 * std::f64::consts::PI * u * y * (1.0 - R.powi(4) / r.powi(4));
    [
        (Complex64::new(x, y), -gamma),
        (Complex64::new(x, -y), gamma),
    ]
}

fn velocity_of(pair: &[(Complex64, f64)], u: f64, j: usize) -> Complex64 {
    let set = VortexSet::new(
        pair.iter().map(|p| p.0).collect(),
        pair.iter().map(|p| p.1).collect(),
        R,
    );
    let z = pair[j].0;
    (Complex64::new(u, 0.0) - u * R * R / (z * z) + set.conj_velocity(z, Some(j), Kernel::SINGULAR))
        .conj()
}

#[test]
fn foppl_pair_stays_put_and_moves_off_when_displaced() {
    let u = 10.0;
    for r in [1.5 * R, 2.0 * R, 3.0 * R] {
        let pair = foppl_pair(u, r);
        for j in 0..2 {
            let v = velocity_of(&pair, u, j);
            assert!(v.norm() < 1e-12 * u, "r = {r}: velocity {v}");
        }
        let mut displaced = pair;
        displaced[0].0 += Complex64::new(0.05 * R, 0.0);
        displaced[1].0 += Complex64::new(0.05 * R, 0.0);
        assert!(velocity_of(&displaced, u, 0).norm() > 1e-3 * u);
    }
}

fn free_vortex_run(h_r: f64, steps: usize) -> (Vec<(Complex64, Complex64)>, VortexSimulation) {
    let map = RivuletMap::new(R, h_r, 0.7).unwrap();
    let params = VortexParams::plain_cylinder()
        .with_shedding(false)
        .with_time_step(0.005)
        .with_startup_duration(0.0)
        .with_surface_points(1024);
    let mut sim = VortexSimulation::new(params, map, Flow::new(RHO, 10.0)).unwrap();
    sim.add_vortices([
        (Complex64::new(2.0 * R, 1.2 * R), -1.5),
        (Complex64::new(2.5 * R, -0.9 * R), 1.1),
    ]);
    let mut out = Vec::new();
    for _ in 0..steps {
        let o = sim.step(Complex64::new(10.0, 0.0)).unwrap();
        out.push((o.loads.impulse_force, o.loads.force));
        assert!(
            o.loads.m1.abs() < 1e-9 || h_r > 0.0,
            "M_1 on a circle: {}",
            o.loads.m1
        );
        if h_r == 0.0 {
            assert!(o.loads.m2.abs() < 1e-8, "M_2 on a circle: {}", o.loads.m2);
        }
    }
    (out, sim)
}

#[test]
fn impulse_force_equals_the_contour_force_for_free_vortices_on_a_circle() {
    let (forces, _) = free_vortex_run(0.0, 40);
    for (impulse, contour) in forces {
        let scale = 0.5 * RHO * 100.0 * 2.0 * R;
        assert!(
            (impulse - contour).norm() < 1e-4 * scale,
            "{impulse} vs {contour}"
        );
    }
}

#[test]
fn vortex_first_moment_in_the_physical_plane_is_the_circle_plane_impulse() {
    // The generalisation of the impulse formula: the 1/z^2 coefficient of the vortex velocity in
    // the physical plane, measured on a large contour, equals sum Gamma (z - R^2/conj z) / (2 pi i).
    let map = RivuletMap::new(R, 0.2, 0.9).unwrap();
    let set = VortexSet::new(
        vec![Complex64::new(0.2, 0.05), Complex64::new(0.15, -0.12)],
        vec![-1.3, 0.8],
        R,
    );
    let expected: Complex64 = (0..2)
        .map(|j| (set.positions()[j] - set.images()[j]) * set.circulations()[j])
        .sum();
    // integrate zhat * dw/dzhat dzhat = z^ V(z) dz over |z| = 40 R (circle-plane parametrisation)
    let big = Quadrature::new(40.0 * R, 4096);
    let integral = big.integrate(
        big.points
            .iter()
            .map(|&z| map.f(z) * set.conj_velocity(z, None, Kernel::SINGULAR)),
    );
    let measured = integral; // = 2 pi i * A = first moment
    assert!(
        (measured - expected).norm() < 1e-9 * expected.norm(),
        "{measured} vs {expected}"
    );
}

proptest! {
    #![proptest_config(ProptestConfig::with_cases(32))]
    /// On a circle the pressure passes through the centre: M_1 = 0 for any vortices and wind.
    #[test]
    fn m1_vanishes_on_a_circle(
        r1 in 1.2f64..4.0, a1 in 0.0f64..std::f64::consts::TAU, g1 in -2.0f64..2.0,
        r2 in 1.2f64..4.0, a2 in 0.0f64..std::f64::consts::TAU, g2 in -2.0f64..2.0, wind_angle in -0.5f64..0.5,
    ) {
        let map = RivuletMap::new(R, 0.0, 0.0).unwrap();
        let set = VortexSet::new(vec![Complex64::from_polar(r1 * R, a1), Complex64::from_polar(r2 * R, a2)], vec![g1, g2], R);
        let flow = SurfaceFlow { radius: R, incident: Complex64::from_polar(9.0, wind_angle), vortices: &set };
        let c = contour_integrals(&map, &flow, &Quadrature::new(R, 1024));
        prop_assert!(c.m1.abs() < 1e-9, "M_1 = {}", c.m1);
        prop_assert!((c.bound_circulation + g1 + g2).abs() < 1e-9);
    }
}

#[test]
fn kelvin_and_the_circulation_budget_hold_through_shedding_removal_and_coalescence() {
    let map = RivuletMap::new(R, 0.2, 50f64.to_radians()).unwrap();
    let mut sim =
        VortexSimulation::new(VortexParams::paper_step(), map, Flow::new(RHO, 10.5)).unwrap();
    let (mut cuts, mut far, mut residual_steps) = (0, 0, 0);
    let records = driver::run_fixed(&mut sim, Complex64::new(10.5, 0.0), RHO, 1500, |o| {
        cuts += o.cuts;
        far += o.removed_far;
        if o.kelvin_residual.abs() > 1e-6 {
            residual_steps += 1;
        }
    })
    .unwrap();
    assert_eq!(records.len(), 1500);
    assert!(cuts > 20, "sheets must be cut and coalesced: {cuts} cuts");
    // free vortices + images + the centre carry zero circulation; the budget closes exactly:
    // shed = in wake + absorbed + far field + lost at cuts
    let budget = sim.circulation_budget();
    let alive: f64 = sim.vortices().iter().map(|v| v.circulation).sum();
    assert!((budget.in_wake - alive).abs() < 1e-12);
    assert!((budget.far_field + sim.central_circulation()).abs() < 1e-12);
    assert!(
        budget.residual().abs() < 1e-9 * budget.shed.abs().max(1.0),
        "{budget:?}"
    );
    // the quadrature sees the bound circulation (Kelvin) except when a vortex grazes the wall
    assert!(
        residual_steps < 1500 / 20,
        "{residual_steps} steps with a Kelvin residual above 1e-6"
    );
    // coalescence keeps the count bounded
    assert!(
        sim.vortices().len() < 400,
        "{} vortices",
        sim.vortices().len()
    );
}

/// The shear-layer model sheds the surviving fraction of the flux 1/2 u |u| Delta T and books
/// the rest as cancelled: per step and side, shed = s (shed + cancelled); the budget still closes;
/// a surviving fraction of 1 is the lossless model bit for bit; bad fractions are refused.
#[test]
fn the_shear_layer_model_sheds_its_surviving_fraction_and_books_the_rest() {
    use vortex2d::ShearLayer;
    let map = RivuletMap::new(R, 0.0, 0.0).unwrap();
    let wind = Complex64::new(10.5, 0.0);
    let run = |layer: ShearLayer| {
        let params = VortexParams::paper_step()
            .with_plain_cylinder()
            .with_shear_layer(layer);
        let mut sim = VortexSimulation::new(params, map, Flow::new(RHO, 10.5)).unwrap();
        let mut steps = Vec::new();
        driver::run_fixed(&mut sim, wind, RHO, 400, |o| steps.push(*o)).unwrap();
        (steps, sim.circulation_budget())
    };
    let survival = 0.6;
    let (steps, budget) = run(ShearLayer::Survival { survival });
    for o in &steps {
        for side in 0..2 {
            let (shed, cancelled) = (o.shed[side], o.budget.cancelled[side]);
            let discharged = 0.5 * o.slip[side] * o.slip[side].abs() * 0.2 * R / 10.5;
            assert!((shed + cancelled - discharged).abs() <= 1e-12 * discharged.abs());
            assert!((shed - survival * discharged).abs() <= 1e-12 * discharged.abs());
        }
    }
    let booked: f64 = steps
        .iter()
        .map(|o| o.budget.cancelled.iter().sum::<f64>())
        .sum();
    assert!((budget.cancelled - booked).abs() <= 1e-12 * booked.abs().max(1e-3));
    assert!(
        budget.residual().abs() < 1e-9 * budget.shed.abs().max(1.0),
        "{budget:?}"
    );
    // survival 1 is the lossless model, step for step
    let (lossless, _) = run(ShearLayer::Lossless);
    let (unit, unit_budget) = run(ShearLayer::Survival { survival: 1.0 });
    assert_eq!(lossless, unit);
    assert_eq!(unit_budget.cancelled.to_bits(), 0.0f64.to_bits());
    for bad in [0.0, -0.1, 1.5, f64::NAN] {
        let params =
            VortexParams::default().with_shear_layer(ShearLayer::Survival { survival: bad });
        assert!(
            matches!(
                VortexSimulation::new(params, map, Flow::new(RHO, 10.5)),
                Err(vortex2d::VortexError::InvalidParameter { .. })
            ),
            "survival {bad} accepted"
        );
    }
}

#[test]
fn a_rankine_core_run_is_the_same_on_the_direct_sum_and_the_fmm() {
    // the paper's shedding with a Rankine core; forcing the FMM (tolerance 1e-10) must track the
    // direct sum. The wake is chaotic: rounding-level differences grow about tenfold every ten
    // steps (1e-17 m at step 5, 3e-12 m at 50, 1e-6 m at 110), so the run is 60 steps long.
    let run = |summation: Summation| {
        let params = VortexParams::plain_cylinder()
            .with_core_model(CoreModel::Rankine)
            .with_summation(summation);
        let mut sim = VortexSimulation::new(
            params,
            RivuletMap::new(R, 0.0, 0.0).unwrap(),
            Flow::new(RHO, 10.5),
        )
        .unwrap();
        for _ in 0..60 {
            sim.step(Complex64::new(10.5, 0.0)).unwrap();
        }
        sim.vortices()
            .iter()
            .map(|v| v.position)
            .collect::<Vec<_>>()
    };
    let direct = run(Summation::Direct(Backend::Auto));
    let fast = run(Summation::Fmm(
        FmmParams::default()
            .with_tolerance(1e-10)
            .with_leaf_size(16),
    ));
    assert_eq!(direct.len(), fast.len());
    assert!(direct.len() > 50, "{} vortices", direct.len());
    let worst = direct
        .iter()
        .zip(&fast)
        .map(|(a, b)| (a - b).norm())
        .fold(0.0, f64::max);
    assert!(worst < 1e-8 * R, "largest position difference {worst:e} m");
}
