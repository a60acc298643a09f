//! The torque (`-M_1 + M_2`, docs/vortex2d.md "Loads") is a time derivative at constant
//! circulation; these tests hold the two properties that definition must have.
//!
//! * On a circle the pressure passes through the centre: with shedding, M_1 vanishes at every
//!   step to rounding, and so does M_2 whenever no vortex is swept within 0.05 R of the wall
//!   (closer, the quadrature error of its two contour integrals shows; it nearly telescopes, so
//!   the mean of M_2 over the run is 1e-6 of the torque scale). Taking the creation of circulation into the derivative
//!   would give M_2 = -(rho R^2 / 2) d(sum Gamma)/dT instead.
//! * The mean torque of the rivulet body converges in the time step. Leaving out the first move
//!   of each newborn vortex (O(Delta T) circulation moving O(Delta T), 2 / Delta T of them per
//!   unit time) made C_m first order in Delta T: -0.0957 against -0.1057 at 40 degrees and
//!   -0.0376 against -0.0470 at 60 degrees for Delta T = 0.2 and 0.1 R/U, ten times the interval.
//!   Counted from their birth points the two steps agree within their intervals; the comparison is
//!   at 99.9 % per angle (family-wise 0.2 %), chosen before the runs.
#![allow(clippy::unwrap_used, clippy::expect_used, clippy::panic)]

mod common;

use common::agree;
use num_complex::Complex64;
use vortex2d::{Averaging, Flow, RivuletMap, VortexParams, VortexSimulation, driver};

const DENSITY: f64 = 1.293;
const SPEED: f64 = 10.5;
const RADIUS: f64 = 0.09;
/// The trapezoidal error of the contour integrals falls like exp(-N d / R) for a vortex d R off
/// the wall; the simulation refines its 720-point grid up to 128 times for the nearest vortex
/// (N d >= 36), so a vortex this far from the wall (in R) keeps the per-step M_2, a difference
/// of two such integrals, at rounding. (Without the refinement the limit was 0.05 R.)
const CLEAR_OF_THE_WALL: f64 = 36.0 / (720.0 * 128.0);

/// The smallest distance of a vortex from the wall, in R.
fn closest_to_the_wall(sim: &VortexSimulation) -> f64 {
    sim.vortices()
        .iter()
        .map(|v| v.position.norm() / RADIUS - 1.0)
        .fold(f64::INFINITY, f64::min)
}

#[test]
fn shedding_from_a_circle_gives_no_torque() {
    let map = RivuletMap::new(RADIUS, 0.0, 0.0).unwrap();
    let params = VortexParams::plain_cylinder().with_time_step(0.2);
    let mut sim = VortexSimulation::new(params, map, Flow::new(DENSITY, SPEED)).unwrap();
    let scale = 0.5 * DENSITY * SPEED * SPEED * (2.0 * RADIUS).powi(2);
    let (mut largest_drag, mut m2_sum, mut clear_steps) = (0.0_f64, 0.0, 0);
    let steps = 400;
    for _ in 0..steps {
        let clear_before = closest_to_the_wall(&sim) >= CLEAR_OF_THE_WALL;
        let out = sim.step(Complex64::new(SPEED, 0.0)).unwrap();
        largest_drag = largest_drag.max(out.loads.force.re.abs());
        m2_sum += out.loads.m2;
        assert!(
            out.loads.m1.abs() < 1e-10 * scale,
            "M_1 = {} N m/m at t = {} s",
            out.loads.m1,
            out.time
        );
        // a vortex that ends the step inside the body is counted at the wall point it crossed,
        // so a removal step is no exception
        let clear_after =
            sim.vortices().is_empty() || closest_to_the_wall(&sim) >= CLEAR_OF_THE_WALL;
        if clear_before && clear_after {
            clear_steps += 1;
            assert!(
                out.loads.m2.abs() < 1e-10 * scale,
                "M_2 = {} N m/m at t = {} s",
                out.loads.m2,
                out.time
            );
        }
    }
    // the run did shed, and most steps had no vortex near the wall
    assert!(largest_drag > 0.1 * scale / (2.0 * RADIUS));
    assert!(clear_steps > steps * 9 / 10, "{clear_steps} clear steps");
    // Over the run the quadrature errors of the differenced integral nearly telescope (an event
    // restarts the difference): the mean must stay far below the smallest C_m interval of the
    // convergence study (about 1e-3), here by a factor 100.
    let mean_m2 = m2_sum / f64::from(steps);
    assert!(mean_m2.abs() < 1e-5 * scale, "mean M_2 = {mean_m2} N m/m");
}

/// The averaging window of the convergence comparison, s (about 350 convective times R/U). A
/// 1-s window made its batch-means intervals too short to hold a chaotic wake: on an AVX2 machine
/// (the AVX-512 kernel rounds differently, so the wake differs) C_m at 40 degrees came out
/// -0.1142 +- 0.0007 against -0.1180 +- 0.0009, 1.04 times the 99.9 % bound; over 3 s the same
/// machine gives -0.1148 +- 0.0005 against -0.1166 +- 0.0005 (0.8 of the bound).
const AVERAGE_S: f64 = 3.0;

#[test]
fn the_rivulet_torque_converges_in_the_time_step_at_40_degrees() {
    the_rivulet_torque_converges_in_the_time_step(40.0);
}

#[test]
fn the_rivulet_torque_converges_in_the_time_step_at_60_degrees() {
    the_rivulet_torque_converges_in_the_time_step(60.0);
}

/// (one test per angle, so that the harness runs the angles side by side)
fn the_rivulet_torque_converges_in_the_time_step(rivulet_angle_deg: f64) {
    let map = RivuletMap::new(RADIUS, 0.2, rivulet_angle_deg.to_radians()).unwrap();
    let run = |factor: f64| {
        driver::fixed_body(
            map,
            VortexParams::default().with_time_step(factor),
            Flow::new(DENSITY, SPEED),
            Averaging {
                transient: 0.5,
                average: AVERAGE_S,
            },
        )
        .unwrap()
    };
    let (coarse, fine) = std::thread::scope(|scope| {
        let coarse = scope.spawn(|| run(0.2));
        let fine = run(0.1);
        (coarse.join().unwrap(), fine)
    });
    agree(
        &format!("C_m at {rivulet_angle_deg} degrees, Delta T = 0.2 against 0.1 R/U"),
        &coarse.moment,
        &fine.moment,
    );
}

/// The robust spread of `values`: 1.4826 times the median absolute deviation from the median.
fn robust_spread(values: &[f64]) -> f64 {
    let median = |v: &mut Vec<f64>| {
        v.sort_by(f64::total_cmp);
        v[v.len() / 2]
    };
    let centre = median(&mut values.to_vec());
    1.4826 * median(&mut values.iter().map(|v| (v - centre).abs()).collect())
}

#[test]
fn the_rivulet_torque_has_no_one_step_spikes() {
    // At 40 degrees this run's torque had a one-step spike of C_m -0.564 at t = 2.124 s (102
    // robust deviations): a vortex absorbed by the body, its pole crossing the contour of the
    // integrals; at 60 degrees vortices grazing the wall (0.002 R) gave spikes of 11-19
    // deviations. With the wall point counted for an absorbed vortex and the grid refined for a
    // grazing one, no step jumps off its neighbours by 4 deviations
    // (crates/vortex2d/examples/spike_events.rs).
    let map = RivuletMap::new(RADIUS, 0.2, 40f64.to_radians()).unwrap();
    let mut sim =
        VortexSimulation::new(VortexParams::default(), map, Flow::new(DENSITY, SPEED)).unwrap();
    let scale = 0.5 * DENSITY * SPEED * SPEED * (2.0 * RADIUS).powi(2);
    let steps = (2.3 / sim.time_step()).round() as usize;
    let mut c_m = Vec::with_capacity(steps);
    let mut times = Vec::with_capacity(steps);
    for _ in 0..steps {
        let out = sim.step(Complex64::new(SPEED, 0.0)).unwrap();
        c_m.push(out.loads.torque / scale);
        times.push(out.time);
    }
    let from = times.iter().position(|&t| t > 1.0).unwrap();
    let spread = robust_spread(&c_m[from..]);
    for k in from..c_m.len() - 1 {
        let jump = c_m[k] - 0.5 * (c_m[k - 1] + c_m[k + 1]);
        assert!(
            jump.abs() < 4.0 * spread,
            "t = {} s: C_m {} jumps {} off its neighbours ({} robust deviations)",
            times[k],
            c_m[k],
            jump,
            jump / spread
        );
    }
}
