//! The film solver against what is known exactly: water conservation, the capillary decay rate
//! of a small mode, the gravity-driven thinning at the top of the cylinder, the potential-flow
//! balance that holds a rivulet at the top, mirror symmetry and positivity.
#![allow(clippy::unwrap_used, clippy::expect_used, clippy::panic)]

use std::f64::consts::{FRAC_PI_2, PI, TAU};

use film::{
    AirLoading, Combined, FilmParams, FilmSolver, FilmState, Mirrored, NumericsParams,
    PotentialFlow, SineShear, StillAir, rivulets,
};
use proptest::prelude::*;

fn numerics(cells: usize) -> NumericsParams {
    NumericsParams {
        cells,
        ..NumericsParams::default()
    }
}

/// Fixed steps of `dt` seconds up to `end`.
fn march(solver: &FilmSolver, mut state: FilmState, dt: f64, end: f64) -> FilmState {
    let steps = (end / dt).round() as usize;
    for _ in 0..steps {
        state = solver.step(&state, dt).unwrap().0;
    }
    state
}

#[test]
fn water_is_conserved_to_rounding_under_every_term() {
    let loading = Combined(
        PotentialFlow {
            air_density: 1.293,
            wind_speed: 12.0,
        },
        SineShear { amplitude: 0.8 },
    );
    let solver = FilmSolver::new(FilmParams::default(), numerics(128), &loading).unwrap();
    let start = solver.uniform(2e-4).unwrap();
    let water = solver.water_per_length(&start);
    let mut worst = 0.0_f64;
    let end = solver
        .run_for(start, 20.0, |state, _| {
            worst = worst.max((solver.water_per_length(state) - water).abs() / water);
        })
        .unwrap();
    assert!(worst < 1e-12, "relative water change {worst:e}");
    // and the film did move: it is far from uniform
    let (lo, hi) = end
        .thickness
        .iter()
        .fold((f64::MAX, 0.0_f64), |(a, b), &v| (a.min(v), b.max(v)));
    assert!(hi > 3.0 * lo, "{lo} .. {hi}");
}

/// Amplitude of cos(n theta) in h.
fn mode_amplitude(state: &FilmState, n: f64) -> f64 {
    let count = state.thickness.len() as f64;
    state
        .angles()
        .iter()
        .zip(&state.thickness)
        .map(|(theta, h)| h * (n * theta).cos())
        .sum::<f64>()
        * 2.0
        / count
}

#[test]
fn a_small_mode_decays_at_the_capillary_rate() {
    let params = FilmParams {
        gravity: 0.0,
        ..FilmParams::default()
    };
    let h0: f64 = 5e-4;
    let solver = FilmSolver::new(params, numerics(256), &StillAir).unwrap();
    let coefficient =
        params.surface_tension * h0.powi(3) / (3.0 * params.viscosity * params.radius.powi(4));
    for n in [1.0_f64, 3.0, 4.0] {
        let start = solver.uniform(h0).unwrap();
        let angles = start.angles();
        let thickness = angles
            .iter()
            .map(|t| h0 * (1.0 + 1e-4 * (n * t).cos()))
            .collect();
        let start = solver.state(thickness).unwrap();
        let analytic = coefficient * n * n * (n * n - 1.0);
        // backward Euler over 1/rate in 2000 steps (mode 1: the rate of mode 3, for scale)
        let scale = if n > 1.0 {
            analytic
        } else {
            coefficient * 72.0
        };
        let end_time = 1.0 / scale;
        let dt = end_time / 2000.0;
        let end = march(&solver, start.clone(), dt, end_time);
        let (a0, a1) = (mode_amplitude(&start, n), mode_amplitude(&end, n));
        let measured = (a0 / a1).ln() / end_time;
        if n > 1.0 {
            let error = (measured - analytic).abs() / analytic;
            assert!(error < 0.01, "mode {n}: {measured} against {analytic} 1/s");
        } else {
            assert!(
                measured.abs() < 1e-6 * scale,
                "mode 1 decays at {measured} 1/s"
            );
        }
    }
}

#[test]
fn the_film_at_the_top_thins_as_the_gravity_solution_says() {
    // At the top (theta = pi/2, h_theta = 0 by symmetry) dh/dt = -(K / R) h^3 with K = rho g /
    // (3 mu), so h_top = h0 / sqrt(1 + 2 K h0^2 t / R) exactly, without surface tension.
    let params = FilmParams {
        surface_tension: 0.0,
        ..FilmParams::default()
    };
    let h0 = 1e-4;
    let k = params.water_density * params.gravity / (3.0 * params.viscosity);
    let t_star = params.radius / (k * h0 * h0);
    let cells = 130; // cell 32 is centred on the top
    let top = 32;
    let solver = FilmSolver::new(params, numerics(cells), &StillAir).unwrap();
    assert!((solver.uniform(h0).unwrap().angles()[top] - FRAC_PI_2).abs() < 1e-12);
    let end_time = 3.0 * t_star;
    let exact = h0 / (1.0 + 2.0 * k * h0 * h0 * end_time / params.radius).sqrt();
    let error = |steps: f64| {
        let end = march(
            &solver,
            solver.uniform(h0).unwrap(),
            end_time / steps,
            end_time,
        );
        (end.thickness[top] - exact) / exact
    };
    let (coarse, fine) = (error(500.0), error(1000.0));
    // first order in time: halving the step halves the error
    assert!(fine.abs() < 2e-3, "{coarse:e} {fine:e}");
    let ratio = coarse / fine;
    assert!(
        (1.8..2.2).contains(&ratio),
        "error ratio {ratio} ({coarse:e}, {fine:e})"
    );
}

#[test]
fn the_initial_drainage_rate_is_the_analytic_one_to_second_order() {
    // uniform film: dh/dt = -(rho g h0^3 / (3 mu R)) sin(theta) exactly; the finite volumes give
    // it times sin(d/2) / (d/2)
    let params = FilmParams::default();
    let h0 = 2e-4;
    for cells in [64usize, 128] {
        let solver = FilmSolver::new(params, numerics(cells), &StillAir).unwrap();
        let state = solver.uniform(h0).unwrap();
        let rate = solver.rate(&state);
        let amplitude = params.water_density * params.gravity * h0.powi(3)
            / (3.0 * params.viscosity * params.radius);
        let d = TAU / cells as f64;
        let worst = state
            .angles()
            .iter()
            .zip(&rate)
            .map(|(t, r)| (r + amplitude * t.sin()).abs() / amplitude)
            .fold(0.0_f64, f64::max);
        assert!(worst < d * d / 20.0, "{cells} cells: {worst:e}");
        assert!(
            worst > d * d / 30.0,
            "{cells} cells: {worst:e} (the expected O(d^2) error)"
        );
    }
}

/// The Froude number rho_a U^2 / (rho_w g R) of a wind speed.
fn froude(params: &FilmParams, air_density: f64, speed: f64) -> f64 {
    air_density * speed * speed / (params.water_density * params.gravity * params.radius)
}

#[test]
fn the_potential_flow_holds_a_rivulet_at_the_top_above_a_froude_number_of_a_quarter() {
    // body force -rho_w g cos(theta) + (2 rho_a U^2 / R) sin(2 theta) = cos(theta) (4 rho_a U^2
    // sin(theta) / R - rho_w g): at the top it gathers water when 4 Fr > 1, else drains it.
    let params = FilmParams::default();
    let air_density = 1.293;
    let onset_speed =
        (0.25 * params.water_density * params.gravity * params.radius / air_density).sqrt();
    for (factor, held) in [(1.3_f64, true), (0.8, false)] {
        let speed = factor * onset_speed;
        let loading = PotentialFlow {
            air_density,
            wind_speed: speed,
        };
        let solver = FilmSolver::new(params, numerics(128), &loading).unwrap();
        let state = solver
            .run_for(solver.uniform(1e-4).unwrap(), 60.0, |_, _| {})
            .unwrap();
        let found = rivulets(&state, params.water_density, params.radius, 2.0);
        let at_top = found.iter().find(|r| (r.angle - FRAC_PI_2).abs() < 0.1);
        assert_eq!(
            at_top.is_some(),
            held,
            "U = {speed} m/s, Fr = {}: {found:?}",
            froude(&params, air_density, speed)
        );
        // the bottom always gathers water
        assert!(
            found.iter().any(|r| (r.angle - 1.5 * PI).abs() < 0.1),
            "{found:?}"
        );
    }
}

fn mirrored_index(i: usize, n: usize) -> usize {
    // theta_i = (i + 1/2) d -> pi - theta_i = (n/2 - 1 - i + 1/2) d
    (n / 2 + n - 1 - i) % n
}

fn run_steps(solver: &FilmSolver, h0: f64, steps: usize) -> FilmState {
    let mut state = solver.uniform(h0).unwrap();
    let mut dt = 1e-3;
    for _ in 0..steps {
        let (next, report) = solver.step(&state, dt).unwrap();
        dt = report.step * 1.5;
        state = next;
    }
    state
}

proptest! {
    #![proptest_config(ProptestConfig::with_cases(24))]

    /// The wind from the other side gives the mirror image of the film, and no loading makes a
    /// thickness negative.
    #[test]
    fn mirrored_loading_mirrors_the_film_and_the_film_stays_positive(
        speed in 0.0f64..20.0,
        shear in -1.5f64..1.5,
        h0 in 2e-5f64..5e-4,
        inclination in 0.0f64..1.2,
    ) {
        let params = FilmParams::default().inclined(inclination);
        let loading = Combined(PotentialFlow { air_density: 1.293, wind_speed: speed }, SineShear { amplitude: shear });
        let cells = 64;
        let direct = FilmSolver::new(params, numerics(cells), &loading).unwrap();
        let mirror = FilmSolver::new(params, numerics(cells), &Mirrored(loading)).unwrap();
        let (a, b) = (run_steps(&direct, h0, 30), run_steps(&mirror, h0, 30));
        prop_assert!(a.thickness.iter().chain(&b.thickness).all(|h| *h > 0.0));
        let scale = a.thickness.iter().fold(0.0_f64, |m, v| m.max(*v));
        for i in 0..cells {
            let (p, q) = (a.thickness[i], b.thickness[mirrored_index(i, cells)]);
            prop_assert!((p - q).abs() <= 1e-9 * scale, "cell {}: {} against {}", i, p, q);
        }
    }
}

#[test]
fn bad_input_is_refused_with_the_value() {
    let bad = FilmParams {
        viscosity: -1.0,
        ..FilmParams::default()
    };
    let error = FilmSolver::new(bad, NumericsParams::default(), &StillAir).unwrap_err();
    assert!(error.to_string().contains("viscosity"), "{error}");
    let solver = FilmSolver::new(FilmParams::default(), numerics(32), &StillAir).unwrap();
    assert!(solver.uniform(0.0).is_err());
    assert!(solver.state(vec![1e-4; 31]).is_err());
    let mut holes = vec![1e-4; 32];
    holes[7] = f64::NAN;
    assert!(solver.state(holes).unwrap_err().to_string().contains("[7]"));
    struct Broken;
    impl AirLoading for Broken {
        fn pressure_gradient(&self, _: f64) -> f64 {
            f64::INFINITY
        }
        fn wall_shear(&self, _: f64) -> f64 {
            0.0
        }
    }
    assert!(FilmSolver::new(FilmParams::default(), numerics(32), &Broken).is_err());
}

#[test]
fn a_fitted_pressure_table_loads_the_film_as_its_analytic_flow() {
    // C_p = 1 - 4 sin^2 = -1 + 2 cos(2 theta) sampled at 72 angles, fitted with 4 harmonics
    let (air_density, speed) = (1.293, 11.0);
    let q = 0.5 * air_density * speed * speed;
    let angles: Vec<f64> = (0..72).map(|k| TAU * f64::from(k) / 72.0).collect();
    let cp: Vec<f64> = angles.iter().map(|t| 1.0 - 4.0 * t.sin().powi(2)).collect();
    let fitted = film::FourierLoading::fit(&angles, &cp, None, q, 4).unwrap();
    let exact = PotentialFlow {
        air_density,
        wind_speed: speed,
    };
    for k in 0..50 {
        let theta = 0.123 * f64::from(k);
        let (a, b) = (
            fitted.pressure_gradient(theta),
            exact.pressure_gradient(theta),
        );
        assert!((a - b).abs() < 1e-10 * q, "theta {theta}: {a} against {b}");
        assert!(fitted.wall_shear(theta).abs() < f64::MIN_POSITIVE);
    }
    // too few points for the harmonics, or a bad value, is refused
    assert!(film::FourierLoading::fit(&angles[..8], &cp[..8], None, q, 4).is_err());
    let mut holes = cp;
    holes[3] = f64::NAN;
    assert!(film::FourierLoading::fit(&angles, &holes, None, q, 4).is_err());
}

/// The rain supply: the Nusselt film carries exactly the rain caught upstream (its flux computed
/// here independently, by integrating the velocity profile across the film with Gauss-Legendre
/// quadrature), scales as (I s)^(1/3) and not with D, and bad input is refused with its value.
#[test]
fn the_rain_supplys_film_carries_the_rain_caught_upstream() {
    use film::RainSupply;
    let water = FilmParams::default();
    let alpha = 30f64.to_radians();
    let supply = RainSupply::new(10.0, alpha, 100.0).unwrap();
    let film = supply.film(&water).unwrap();
    // 10 mm/h on 100 m of a 0.18 m cable at 30 degrees
    let caught = 10.0 / 3.6e6 * 0.18 * alpha.cos();
    assert!((film.caught_per_length - caught).abs() <= 1e-15 * caught);
    assert!((film.axial_flux - 100.0 * caught).abs() <= 1e-15 * film.axial_flux);
    // the film's flux from its velocity profile u(y) = (g sin(alpha) / nu) (h y - y^2 / 2),
    // three-point Gauss-Legendre (exact for the quadratic), times the perimeter pi D
    let h = film.mean_thickness;
    let nu = water.viscosity / water.water_density;
    let g = film::STANDARD_GRAVITY * alpha.sin();
    let u = |y: f64| g / nu * (h * y - 0.5 * y * y);
    let (a, w) = ((0.6f64).sqrt(), [5.0 / 9.0, 8.0 / 9.0, 5.0 / 9.0]);
    let per_width: f64 = [-a, 0.0, a]
        .iter()
        .zip(w)
        .map(|(x, w)| w * u(0.5 * h * (1.0 + x)))
        .sum::<f64>()
        * 0.5
        * h;
    let carried = per_width * PI * 2.0 * water.radius;
    assert!(
        (carried - film.axial_flux).abs() <= 1e-12 * film.axial_flux,
        "{carried} vs {}",
        film.axial_flux
    );
    assert!((film.water_per_length - water.water_density * PI * 0.18 * h).abs() < 1e-15);
    // a third of a millimetre, 0.2 kg/m; the film Reynolds number 4 Q / (pi D nu), about 305
    assert!(h > 3e-4 && h < 4e-4, "{h}");
    let reynolds = 4.0 * film.axial_flux / (PI * 0.18 * nu);
    assert!((film.film_reynolds_number - reynolds).abs() <= 1e-12 * reynolds);
    // eight times the rain or the station: twice the thickness; another diameter: the same
    for other in [
        RainSupply::new(80.0, alpha, 100.0).unwrap(),
        RainSupply::new(10.0, alpha, 800.0).unwrap(),
    ] {
        let doubled = other.film(&water).unwrap().mean_thickness;
        assert!((doubled / h - 2.0).abs() < 1e-12, "{}", doubled / h);
    }
    let wide = FilmParams {
        radius: 0.16,
        ..water
    };
    let same = supply.film(&wide).unwrap();
    assert!((same.mean_thickness / h - 1.0).abs() < 1e-12);
    assert!(
        RainSupply::new(0.0, alpha, 100.0)
            .unwrap()
            .film(&water)
            .unwrap()
            .water_per_length
            == 0.0
    );
    for (intensity, inclination, station, name) in [
        (-1.0, alpha, 10.0, "rain intensity"),
        (f64::NAN, alpha, 10.0, "rain intensity"),
        (5.0, 0.0, 10.0, "inclination"),
        (5.0, FRAC_PI_2, 10.0, "inclination"),
        (5.0, alpha, -3.0, "station"),
    ] {
        let error = RainSupply::new(intensity, inclination, station).unwrap_err();
        assert!(error.to_string().contains(name), "{error}");
    }
    // a refusal names the value in the unit it was given: mm/h, and degrees where given so
    let error = RainSupply::new(-1.0, alpha, 10.0).unwrap_err().to_string();
    assert!(error.contains("rain intensity (mm/h) = -1 "), "{error}");
    let error = RainSupply::with_inclination_deg(10.0, 90.0, 10.0)
        .unwrap_err()
        .to_string();
    assert!(error.contains("cable inclination (deg) = 90 "), "{error}");
    let by_degrees = RainSupply::with_inclination_deg(10.0, 30.0, 100.0).unwrap();
    assert_eq!(
        by_degrees,
        RainSupply::new(10.0, 30f64.to_radians(), 100.0).unwrap()
    );
}

/// Under the vortex method's mean pressure and shear at 12 m/s, the rain's film (10 mm/h on the
/// 100 m above a section of a cable at 30 degrees) gathers an upper rivulet whose angle and water
/// converge in the grid: within 0.5 degree and 2 % between the two finest grids (measured:
/// 88.16 / 88.06 / 88.04 degrees and 0.0444 / 0.0483 / 0.0484 kg/m on 128 / 256 / 512 cells).
#[test]
fn the_upper_rivulet_under_the_vortex_load_converges_in_the_grid() {
    let water = film::reference::inclined_section();
    let h0 = film::reference::rain_film_thickness().unwrap();
    let loading = film::reference::vortex_mean_load(12.0).unwrap();
    let upper = |cells: usize| {
        let solver = FilmSolver::new(water, numerics(cells), &loading).unwrap();
        let (state, steady) = solver
            .run_to_steady(solver.uniform(h0).unwrap(), 1e-4, 1200.0)
            .unwrap();
        assert!(steady, "{cells} cells: not steady at {} s", state.time);
        let rivulet = rivulets(&state, water.water_density, water.radius, 2.0)
            .into_iter()
            .filter(|r| r.angle > 0.0 && r.angle < PI)
            .max_by(|a, b| a.mass_per_length.total_cmp(&b.mass_per_length))
            .unwrap();
        eprintln!(
            "{cells} cells: upper rivulet at {:.3} deg, {:.5} kg/m, peak {:.3} mm ({:.0} s)",
            rivulet.angle.to_degrees(),
            rivulet.mass_per_length,
            1e3 * rivulet.peak_thickness,
            state.time
        );
        rivulet
    };
    let (coarse, medium, fine) = (upper(128), upper(256), upper(512));
    // and the difference shrinks with the grid (the peak thickness itself converges slowly,
    // first-order upwinding smears a convergent point: docs/film.md)
    assert!(
        (fine.mass_per_length - medium.mass_per_length).abs()
            < (medium.mass_per_length - coarse.mass_per_length).abs()
    );
    assert!(
        (fine.angle - medium.angle).to_degrees().abs() < 0.5,
        "{} vs {}",
        medium.angle.to_degrees(),
        fine.angle.to_degrees()
    );
    assert!(
        (fine.mass_per_length / medium.mass_per_length - 1.0).abs() < 0.02,
        "{} vs {}",
        medium.mass_per_length,
        fine.mass_per_length
    );
}
