//! Two routes to each load: the library's force and torque ([`vortex2d::loads`]) against the
//! force and torque of the surface pressure ([`vortex2d::pressure`]), and the pieces they rest
//! on: the pressure torque against the closed-form Munk moment, and the limit at the separation
//! point from which both count a birth (docs/vortex2d.md, "Loads").
#![allow(clippy::unwrap_used, clippy::expect_used, clippy::panic)]

use num_complex::Complex64;
use vortex2d::kernel::VortexSet;
use vortex2d::loads::{contour_integrals, munk_moment};
use vortex2d::pressure::{PressureSampler, fixed_body_with_pressure};
use vortex2d::surface::{Quadrature, SurfaceFlow};
use vortex2d::{Averaging, Flow, RivuletMap, VortexParams, VortexSimulation};

const DENSITY: f64 = 1.293;
const SPEED: f64 = 10.5;
const RADIUS: f64 = 0.09;

#[test]
fn the_pressure_torque_of_the_potential_flow_is_the_munk_moment() {
    for phi in [0.3, 0.7, 1.2, 2.5] {
        let body = RivuletMap::new(RADIUS, 0.2, phi).unwrap();
        let simulation =
            VortexSimulation::new(VortexParams::default(), body, Flow::new(DENSITY, SPEED))
                .unwrap();
        let mut sampler = PressureSampler::new(&body, 2048, SPEED).unwrap();
        let (cp, _) = sampler.instantaneous(&simulation);
        let from_pressure = sampler.torque_of(&cp);
        let q = 0.5 * DENSITY * SPEED * SPEED * (2.0 * RADIUS).powi(2);
        let closed_form = munk_moment(&body, Complex64::new(SPEED, 0.0), DENSITY) / q;
        assert!(closed_form.abs() > 1e-3, "phi {phi}: {closed_form}");
        assert!(
            (from_pressure - closed_form).abs() < 1e-8,
            "phi {phi}: pressure {from_pressure}, Munk {closed_form}"
        );
    }
}

/// The library counts a birth from the separation point z_s with the limit -Gamma g(z_s) of the
/// contour integral of g V_v dz for a vortex and its image meeting at z_s (Plemelj); here that
/// limit is approached by a vortex at (1 + eps) z_s on a quadrature fine enough to resolve it.
#[test]
fn a_vortex_meeting_its_image_at_the_wall_has_the_plemelj_limit() {
    let body = RivuletMap::new(RADIUS, 0.2, 0.7).unwrap();
    let circulation = 0.37;
    let quadrature = Quadrature::new(RADIUS, 1 << 17);
    for theta in [2.0f64, 2.9, -1.1] {
        let zs = Complex64::from_polar(RADIUS, theta);
        let f = body.f(zs);
        let limit_m2 = -0.5 * f.norm_sqr() * circulation;
        let limit_force = -Complex64::i() * f.conj() * circulation;
        let mut errors = Vec::new();
        for eps in [4e-3, 2e-3, 1e-3] {
            let set = VortexSet::new(vec![zs * (1.0 + eps)], vec![circulation], RADIUS);
            let flow = SurfaceFlow {
                radius: RADIUS,
                incident: Complex64::new(0.0, 0.0),
                vortices: &set,
            };
            let integrals = contour_integrals(&body, &flow, &quadrature);
            errors.push((
                (integrals.m2_potential - limit_m2).abs() / limit_m2.abs(),
                (integrals.force_potential - limit_force).norm() / limit_force.norm(),
            ));
        }
        // first order in eps, and small
        for k in 1..errors.len() {
            let (m_ratio, f_ratio) = (errors[k].0 / errors[k - 1].0, errors[k].1 / errors[k - 1].1);
            assert!((0.4..0.6).contains(&m_ratio), "theta {theta}: {errors:?}");
            assert!((0.4..0.6).contains(&f_ratio), "theta {theta}: {errors:?}");
        }
        assert!(
            errors[2].0 < 2e-2 && errors[2].1 < 2e-2,
            "theta {theta}: {errors:?}"
        );
    }
}

/// On the rivulet at 40 and 60 degrees, the torque of the surface pressure and the library's C_m
/// agree per step (before births were counted from z_s they differed by 0.0085, 7 %, at 40), well
/// within the interval of the library's mean, and so do the drags, within the 0.01 asked for, at
/// the default step (at twice it the drags differ by 0.007 and 0.011: the difference is of first
/// order in Delta T); 1440 pressure points resolve the crest (|f'| = 0.2 there).
#[test]
fn the_library_torque_and_drag_are_those_of_the_surface_pressure_on_a_rivulet_at_40_degrees() {
    the_library_torque_and_drag_are_those_of_the_surface_pressure_on_a_rivulet(40.0);
}

#[test]
fn the_library_torque_and_drag_are_those_of_the_surface_pressure_on_a_rivulet_at_60_degrees() {
    the_library_torque_and_drag_are_those_of_the_surface_pressure_on_a_rivulet(60.0);
}

/// (one test per angle, so that the harness runs the angles side by side)
#[allow(clippy::print_stdout)]
fn the_library_torque_and_drag_are_those_of_the_surface_pressure_on_a_rivulet(degrees: f64) {
    let body = RivuletMap::new(RADIUS, 0.2, degrees.to_radians()).unwrap();
    let (run, pressure) = fixed_body_with_pressure(
        body,
        VortexParams::default(),
        Flow::new(DENSITY, SPEED),
        Averaging {
            transient: 0.3,
            average: 0.4,
        },
        1440,
    )
    .unwrap();
    println!(
        "{degrees} deg: C_m library {:?}, pressure {:?}, difference {:?}; drag difference {:?}",
        run.moment, pressure.pressure_torque, pressure.torque_difference, pressure.drag_difference
    );
    let torque = pressure.torque_difference;
    assert!(torque.mean.abs() < run.moment.ci95, "{degrees}: {torque:?}");
    assert!(
        torque.mean.abs() < 0.02 * run.moment.mean.abs(),
        "{degrees}: {torque:?}"
    );
    let drag = pressure.drag_difference;
    assert!(drag.mean.abs() < 0.01, "{degrees}: {drag:?}");
}

/// On the plain cylinder the pressure drag and the library's drag differ by a remainder of first
/// order in Delta T (0.011 at 0.1 R/U, 0.005 at 0.05 here; 0.011, 0.006, 0.002 at 0.1, 0.05,
/// 0.025 in 2-s averages): the pressure is sampled at the end of a step, the loads are the step's.
/// With the impulse route the gap was 0.027, 0.016, 0.011 (the force on the cores, about 0.003,
/// and a larger first-order part); before births were counted from z_s it was -0.148.
#[test]
fn the_drag_gap_of_the_plain_cylinder_is_small_and_shrinks_with_the_step() {
    let circle = RivuletMap::new(RADIUS, 0.0, 0.0).unwrap();
    let gap = |factor: f64| {
        let (_, pressure) = fixed_body_with_pressure(
            circle,
            VortexParams::plain_cylinder().with_time_step(factor),
            Flow::new(DENSITY, SPEED),
            Averaging {
                transient: 0.5,
                average: 1.0,
            },
            72,
        )
        .unwrap();
        pressure.drag_difference
    };
    let (coarse, fine) = (gap(0.1), gap(0.05));
    println!("pressure - library drag: {coarse:?} at 0.1 R/U, {fine:?} at 0.05 R/U");
    assert!(coarse.mean.abs() < 0.02, "{coarse:?}");
    assert!(fine.mean.abs() < 0.01, "{fine:?}");
    assert!(
        fine.mean.abs() < 0.8 * coarse.mean.abs(),
        "{coarse:?} {fine:?}"
    );
}

/// Free vortices near the wall of a circle and of a rivulet body, with cores of 0.05-0.4 R: the
/// library's force is the surface pressure's to O(Delta T) whatever the core, while the impulse
/// force exceeds it by the force on the desingularised cores, i Gamma (dz/dt - w) summed, which
/// reaches 0.2 in C_d at 0.4 R (so the impulse route would fail the first check).
#[test]
fn the_library_force_is_the_pressure_force_whatever_the_core() {
    for (relative_height, core) in [(0.0, 0.05), (0.0, 0.4), (0.2, 0.05), (0.2, 0.2), (0.2, 0.4)] {
        let body = RivuletMap::new(RADIUS, relative_height, 1.0).unwrap();
        let params = VortexParams::plain_cylinder()
            .with_shedding(false)
            .with_time_step(0.005)
            .with_core_radius(core)
            .with_startup_duration(0.0)
            .with_surface_points(1024);
        let mut sim = VortexSimulation::new(params, body, Flow::new(DENSITY, SPEED)).unwrap();
        sim.add_vortices([
            (Complex64::new(1.3 * RADIUS, 0.6 * RADIUS), -1.5),
            (Complex64::new(1.5 * RADIUS, -0.5 * RADIUS), 1.1),
            (Complex64::new(1.2 * RADIUS, -0.45 * RADIUS), 0.6),
        ]);
        let mut sampler = PressureSampler::new(&body, 2048, SPEED).unwrap();
        let q = 0.5 * DENSITY * SPEED * SPEED * 2.0 * RADIUS;
        let mut largest_core_force: f64 = 0.0;
        for _ in 0..20 {
            let out = sim.step(Complex64::new(SPEED, 0.0)).unwrap();
            let (_, pressure) = sampler.instantaneous(&sim);
            let (library, impulse) = (out.loads.force / q, out.loads.impulse_force / q);
            assert!(
                (library - pressure).norm() < 3e-3,
                "h_r {relative_height}, core {core}: library {library}, pressure {pressure}"
            );
            if relative_height == 0.0 {
                // the sampler's force on the cores is the circle plane's, exact on the circle
                let on_cores = sampler.vortex_force(&sim);
                assert!(
                    (impulse - pressure - on_cores).norm() < 3e-3,
                    "core {core}: impulse {impulse}, pressure {pressure}, on the cores {on_cores}"
                );
            }
            largest_core_force = largest_core_force.max((impulse - library).norm());
        }
        if core >= 0.4 {
            assert!(largest_core_force > 0.1, "{largest_core_force}");
        }
    }
}
