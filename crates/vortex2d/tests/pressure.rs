//! The mean surface pressure (`vortex2d::pressure`): the potential flow without vortices, and on
//! a shedding plain cylinder the symmetry of the mean flow.
#![allow(clippy::unwrap_used, clippy::expect_used, clippy::panic)]

mod common;

use common::Z_999;
use vortex2d::pressure::{
    PressureSampler, fixed_body_with_pressure, fixed_body_with_pressure_every,
};
use vortex2d::{Averaging, Flow, RivuletMap, VortexParams, VortexSimulation};

const DENSITY: f64 = 1.293;
const SPEED: f64 = 10.5;
const RADIUS: f64 = 0.09;

#[test]
fn without_vortices_the_pressure_is_the_potential_flows_and_exerts_no_force() {
    let circle = RivuletMap::new(RADIUS, 0.0, 0.0).unwrap();
    let simulation = VortexSimulation::new(
        VortexParams::plain_cylinder(),
        circle,
        Flow::new(DENSITY, SPEED),
    )
    .unwrap();
    let mut sampler = PressureSampler::new(&circle, 72, SPEED).unwrap();
    let (cp, force) = sampler.instantaneous(&simulation);
    for (k, c) in cp.iter().enumerate() {
        let phi = std::f64::consts::TAU * k as f64 / 72.0;
        assert!(
            (c - (1.0 - 4.0 * phi.sin().powi(2))).abs() < 1e-12,
            "phi = {phi}: {c}"
        );
    }
    assert!(force.norm() < 1e-12, "{force}");
    // the wall shear: towards the rear on both sides (positive phi on the upper side), mirror
    // images of each other, zero past Thwaites' separation at 103.1 degrees
    let shear = sampler.wall_shear_now(&simulation).unwrap();
    assert!(shear[0].abs() < 1e-12, "{}", shear[0]);
    for k in 1..36 {
        let degrees = 5 * k;
        let (upper, lower) = (shear[k], shear[72 - k]);
        assert!(
            (upper + lower).abs() <= 1e-9 * upper.abs(),
            "{degrees}: {upper} {lower}"
        );
        if degrees <= 100 {
            assert!(upper > 0.0, "{degrees}: {upper}");
        } else {
            assert!(upper.abs() < 1e-300, "{degrees}: {upper}");
        }
    }
    // the body with a rivulet: still no force without vortices (d'Alembert), and the
    // stagnation pressure upwind
    let body = RivuletMap::new(RADIUS, 0.2, 0.7).unwrap();
    let simulation =
        VortexSimulation::new(VortexParams::default(), body, Flow::new(DENSITY, SPEED)).unwrap();
    // the zeros of f' stand at 0.974 R under the rivulet, so |u|^2 peaks sharply there: the
    // trapezoidal rule needs about 2000 points for 1e-9 (256 give 6e-4)
    let mut sampler = PressureSampler::new(&body, 2048, SPEED).unwrap();
    let (cp, force) = sampler.instantaneous(&simulation);
    assert!(force.norm() < 1e-9, "{force}");
    assert!(cp.iter().all(|c| *c <= 1.0 + 1e-12));
}

/// What the test asserts is what the mean flow of a symmetric body must satisfy: upper and lower
/// halves mirror each other and the mean lift of the pressure vanishes. The pressure's drag and
/// torque against the library's are asserted in tests/load_consistency.rs.
#[test]
fn the_mean_pressure_of_a_shedding_cylinder_is_symmetric_and_lifts_nothing() {
    let circle = RivuletMap::new(RADIUS, 0.0, 0.0).unwrap();
    let (run, pressure) = fixed_body_with_pressure(
        circle,
        VortexParams::plain_cylinder().with_time_step(0.1),
        Flow::new(DENSITY, SPEED),
        Averaging {
            transient: 0.5,
            average: 1.5,
        },
        36,
    )
    .unwrap();
    eprintln!(
        "impulse C_d {:?}\npressure C_d {:?}\ndifference {:?}\nvortex force C_d {:?}",
        run.drag, pressure.pressure_drag, pressure.drag_difference, pressure.vortex_drag
    );
    let n = pressure.angles.len();
    for k in 1..n / 2 {
        let (a, b) = (&pressure.pressure[k], &pressure.pressure[n - k]);
        let bound = Z_999 * (a.std_error.powi(2) + b.std_error.powi(2)).sqrt();
        assert!(
            (a.mean - b.mean).abs() <= bound,
            "phi index {k}: {a:?} {b:?}"
        );
    }
    let lift = &pressure.pressure_lift;
    assert!(lift.mean.abs() <= Z_999 * lift.std_error, "{lift:?}");
    // the mean wall shear: every sampled step had its separation points, the two sides are
    // mirror images (opposite signs), and the layer runs rearwards from the front
    assert_eq!(pressure.wall_shear_failures, 0);
    for k in 1..n / 2 {
        let (a, b) = (&pressure.wall_shear[k], &pressure.wall_shear[n - k]);
        let bound = Z_999 * (a.std_error.powi(2) + b.std_error.powi(2)).sqrt();
        assert!(
            (a.mean + b.mean).abs() <= bound.max(1e-12),
            "wall shear, phi index {k}: {a:?} {b:?}"
        );
        if 10 * k <= 60 {
            assert!(a.mean > 0.0, "wall shear, phi index {k}: {a:?}");
        }
    }
    let row: Vec<String> = pressure
        .wall_shear
        .iter()
        .map(|m| format!("{:.2}", m.mean))
        .collect();
    eprintln!("mean c_f sqrt(Re_D) every 10 degrees: {}", row.join(" "));
    // the unsteady term makes the base pressure: without it C_p(180 deg) reads about +0.93
    let base = &pressure.pressure[n / 2];
    assert!(base.mean < -0.5, "{base:?}");
}

/// Sampling every k-th step changes nothing of the flow, pairs each sample with its own step's
/// library loads (the drag difference of a subsample is that of those steps), and keeps the mean
/// pressure within the intervals of every-step sampling.
#[test]
fn a_sampling_stride_keeps_the_flow_and_the_averages() {
    let circle = RivuletMap::new(RADIUS, 0.0, 0.0).unwrap();
    let params = VortexParams::plain_cylinder().with_time_step(0.1);
    let averaging = Averaging {
        transient: 0.3,
        average: 0.6,
    };
    let run = |stride| {
        fixed_body_with_pressure_every(
            circle,
            params,
            Flow::new(DENSITY, SPEED),
            averaging,
            36,
            stride,
        )
        .unwrap()
    };
    let (every_run, every) = run(1);
    let (strided_run, strided) = run(3);
    assert_eq!(
        every_run.drag.mean.to_bits(),
        strided_run.drag.mean.to_bits()
    );
    assert_eq!(
        every.pressure_drag.mean.to_bits(),
        fixed_body_with_pressure(circle, params, Flow::new(DENSITY, SPEED), averaging, 36)
            .unwrap()
            .1
            .pressure_drag
            .mean
            .to_bits()
    );
    assert!(
        strided
            .pressure
            .iter()
            .zip(&every.pressure)
            .all(|(s, e)| { (s.mean - e.mean).abs() <= Z_999 * s.std_error.hypot(e.std_error) })
    );
    // each sample is paired with its own step's library drag: the per-step difference of the
    // pressure and the impulse drag is small and smooth, while pairing with other steps would
    // carry the drag's own fluctuation into it
    // measured: 0.0015 and 0.0020 against the drag's own 0.016
    assert!(strided.drag_difference.std_error < 0.25 * every_run.drag.std_error);
    let gap = (strided.drag_difference.mean - every.drag_difference.mean).abs();
    assert!(
        gap <= Z_999
            * strided
                .drag_difference
                .std_error
                .hypot(every.drag_difference.std_error),
        "{:?} {:?}",
        strided.drag_difference,
        every.drag_difference
    );
    assert!(
        fixed_body_with_pressure_every(circle, params, Flow::new(DENSITY, SPEED), averaging, 36, 0)
            .is_err()
    );
}
