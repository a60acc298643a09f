//! The film on an accelerating section (`FilmSolver::in_moving_frame`) against cases whose answer
//! is known without it: a steady sideways acceleration tilts gravity, so the film is the fixed
//! section's film turned by the tilt (with the wind's load turned with it, `Rotated`); an upward
//! acceleration adds to gravity; a section in free fall leaves a uniform film uniform.
#![allow(clippy::unwrap_used, clippy::expect_used, clippy::panic)]

use std::f64::consts::TAU;

use film::{
    Combined, FilmError, FilmParams, FilmSolver, FilmState, NumericsParams, PotentialFlow, Rotated,
    SineShear, StillAir,
};

const CELLS: usize = 128;

fn numerics() -> NumericsParams {
    NumericsParams {
        cells: CELLS,
        ..NumericsParams::default()
    }
}

/// 40 fixed steps of 0.05 s from a uniform 0.2 mm film.
fn march(solver: &FilmSolver) -> FilmState {
    let mut state = solver.uniform(2e-4).unwrap();
    for _ in 0..40 {
        state = solver.step(&state, 0.05).unwrap().0;
    }
    state
}

fn largest_difference(a: &[f64], b: &[f64]) -> f64 {
    a.iter()
        .zip(b)
        .map(|(x, y)| (x - y).abs())
        .fold(0.0, f64::max)
}

#[test]
fn a_sideways_acceleration_turns_the_film_by_the_tilt_of_gravity() {
    // g_eff = (-a_x, -g'): with g' = G cos(D), a_x = G sin(D) it is gravity G turned by D
    // towards increasing theta, so the film is the one under G at theta - D (D a whole number
    // of cells, so the turned grid is the grid)
    let wind = Combined(
        PotentialFlow {
            air_density: 1.25,
            wind_speed: 9.0,
        },
        SineShear { amplitude: 0.4 },
    );
    let gravity = 9.81 * 30f64.to_radians().cos();
    let upright = FilmParams {
        gravity,
        ..FilmParams::default()
    };
    let reference = march(&FilmSolver::new(upright, numerics(), &wind).unwrap());
    let max_h = reference.thickness.iter().fold(0.0, |m: f64, v| m.max(*v));
    for shift in [5usize, 20, 31] {
        let tilt = TAU * shift as f64 / CELLS as f64;
        let tilted = FilmParams {
            gravity: gravity * tilt.cos(),
            ..upright
        };
        let turned_wind = Rotated {
            loading: wind,
            angle: tilt,
        };
        let solver = FilmSolver::in_moving_frame(
            tilted,
            numerics(),
            &turned_wind,
            [gravity * tilt.sin(), 0.0],
        )
        .unwrap();
        let moved = march(&solver);
        let expected: Vec<f64> = (0..CELLS)
            .map(|i| reference.thickness[(i + CELLS - shift) % CELLS])
            .collect();
        let error = largest_difference(&moved.thickness, &expected) / max_h;
        assert!(error < 1e-9, "shift {shift}: {error}");
        // and the film did move: the turn is not the identity
        assert!(largest_difference(&moved.thickness, &reference.thickness) / max_h > 1e-2);
    }
}

#[test]
fn an_upward_acceleration_adds_to_gravity_and_free_fall_removes_it() {
    let params = FilmParams::default();
    let heavier = FilmParams {
        gravity: params.gravity + 3.0,
        ..params
    };
    let accelerated =
        FilmSolver::in_moving_frame(params, numerics(), &StillAir, [0.0, 3.0]).unwrap();
    let error = largest_difference(
        &march(&accelerated).thickness,
        &march(&FilmSolver::new(heavier, numerics(), &StillAir).unwrap()).thickness,
    );
    assert!(error < 1e-15, "{error}");
    // free fall: no body force, a uniform film stays uniform; at rest it drains from the top
    let falling =
        FilmSolver::in_moving_frame(params, numerics(), &StillAir, [0.0, -params.gravity]).unwrap();
    let film = march(&falling);
    assert!(largest_difference(&film.thickness, &[2e-4; CELLS]) < 1e-15);
    let resting = march(&FilmSolver::new(params, numerics(), &StillAir).unwrap());
    assert!(largest_difference(&resting.thickness, &[2e-4; CELLS]) > 1e-5);
}

#[test]
fn an_acceleration_that_is_not_finite_is_refused_by_name() {
    for a in [[f64::NAN, 0.0], [0.0, f64::INFINITY]] {
        match FilmSolver::in_moving_frame(FilmParams::default(), numerics(), &StillAir, a) {
            Err(FilmError::InvalidParameter { name, .. }) => {
                assert!(name.contains("section acceleration"), "{name}");
            }
            other => panic!("{other:?}"),
        }
    }
}
