//! The film on the moving cable: the water is conserved through every coupling and the
//! rivulet follows the section's motion; with the rivulet held, the section's motion grows or
//! decays at the rate of the eigenvalue of the linearised quasi-steady section (an independent
//! route: the loads' derivatives by finite differences, the 4 x 4 system by nalgebra); bad
//! studies are refused by name; a run's readings (amplitude, growth rate, the rivulet's response)
//! on a record constructed with known values.
#![allow(clippy::unwrap_used, clippy::expect_used, clippy::panic)]

use stay_cable::cable_linear::quasi_steady::quasi_steady_loads;
use stay_cable::experiments::film_load::mean_load;
use stay_cable::experiments::film_on_cable::{
    CableFilmRecord, MovingCableRun, MovingCableStudy, RivuletMotion, RunEnd, film_on_moving_cable,
};
use stay_cable::film::{FilmParams, RainSupply};
use stay_cable::nalgebra::Matrix4;
use stay_cable::{Scenario, StayCableError};

/// 10 mm/h on a cable at 30 degrees, 100 m from its upper anchorage, at 12 m/s.
fn study(duration: f64, rivulet: RivuletMotion) -> MovingCableStudy {
    let rain = RainSupply::new(10.0, 30f64.to_radians(), 100.0).unwrap();
    let mut study = MovingCableStudy::new(12.0, rain);
    study.duration = duration;
    study.rivulet = rivulet;
    study.film.numerics.cells = 256;
    study
}

#[test]
fn the_water_is_conserved_and_the_rivulet_moves_with_the_section() {
    let scenario = Scenario::paper_light().unwrap();
    let load = mean_load("vortex").unwrap();
    let run = film_on_moving_cable(&scenario, &load, &study(1.0, RivuletMotion::Film)).unwrap();
    assert_eq!(run.end, RunEnd::Completed);
    assert_eq!(run.records.len(), 200);
    assert!(run.water_drift() < 1e-12, "{}", run.water_drift());
    assert!(run.share_without_rivulet() < 1e-12);
    let start = run.start_rivulet.unwrap();
    // the relative wind and the acceleration move the rivulet, by a fraction of a degree per
    // centimetre of motion (the 10 mm start)
    let angles: Vec<f64> = run.records.iter().map(|r| r.rivulet_angle).collect();
    let spread = angles.iter().fold(f64::NEG_INFINITY, |m: f64, a| m.max(*a))
        - angles.iter().fold(f64::INFINITY, |m: f64, a| m.min(*a));
    assert!(
        spread > 0.05f64.to_radians() && spread < 5f64.to_radians(),
        "{} deg",
        spread.to_degrees()
    );
    assert!((angles[0] - start.angle).abs() < 2f64.to_radians());
    // the section's velocity is the relative wind's beta
    for r in &run.records {
        assert!((r.beta - r.velocity[1].atan2(12.0 - r.velocity[0])).abs() < 0.05);
    }
}

#[test]
fn with_the_rivulet_held_the_motion_grows_at_the_linearised_sections_rate() {
    let scenario = Scenario::paper_light().unwrap();
    let load = mean_load("vortex").unwrap();
    let study = study(30.0, RivuletMotion::Held);
    let run = film_on_moving_cable(&scenario, &load, &study).unwrap();
    let rivulet = run.start_rivulet.unwrap();
    assert!(
        run.records
            .iter()
            .all(|r| (r.rivulet_angle - rivulet.angle).abs() < 1e-15)
    );
    // the linearised section: f = f_0 + J v, J by central differences of eq. (28)
    let water = FilmParams::on_cable(scenario.cable().radius(), study.rain.inclination);
    let section = scenario
        .cable()
        .with_rivulet_mass(rivulet.mass_per_length)
        .with_gravity(water.gravity);
    let force = |v: [f64; 2]| {
        let l = quasi_steady_loads(
            &section,
            scenario.coefficients(),
            study.speed,
            0.0,
            rivulet.angle,
            [v[0], v[1], 0.0],
        )
        .unwrap();
        [l.force_x, l.force_y]
    };
    let h = 1e-4;
    let column = |k: usize| {
        let (mut plus, mut minus) = ([0.0; 2], [0.0; 2]);
        plus[k] = h;
        minus[k] = -h;
        let (a, b) = (force(plus), force(minus));
        [(a[0] - b[0]) / (2.0 * h), (a[1] - b[1]) / (2.0 * h)]
    };
    let (jx, jy) = (column(0), column(1));
    let mass = section.total_mass();
    let k_x = mass * section.omega().powi(2);
    let k_y = section.frequency_ratio.powi(2) * k_x;
    let system = Matrix4::new(
        0.0,
        0.0,
        1.0,
        0.0,
        0.0,
        0.0,
        0.0,
        1.0,
        -k_x / mass,
        0.0,
        (jx[0] - section.damping_x) / mass,
        jy[0] / mass,
        0.0,
        -k_y / mass,
        jx[1] / mass,
        (jy[1] - section.damping_y) / mass,
    );
    let across = std::f64::consts::TAU * run.natural_frequencies[1];
    let expected = system
        .complex_eigenvalues()
        .iter()
        .min_by(|a, b| (a.im - across).abs().total_cmp(&(b.im - across).abs()))
        .unwrap()
        .re;
    // whole periods across the wind in each window
    let window = (5.0 * run.natural_frequencies[1]).floor() / run.natural_frequencies[1];
    let measured = run.growth_rate(window).unwrap()[1];
    assert!(
        (measured - expected).abs() < 0.02 * expected.abs() + 1e-4,
        "measured {measured} 1/s, linearised {expected} 1/s"
    );
}

#[test]
fn bad_studies_are_refused_by_name() {
    let scenario = Scenario::paper_light().unwrap();
    let load = mean_load("vortex").unwrap();
    let mut bad = study(1.0, RivuletMotion::Film);
    bad.coupling_interval = 0.0;
    match film_on_moving_cable(&scenario, &load, &bad) {
        Err(StayCableError::InvalidParameter { name, .. }) => {
            assert!(name.contains("coupling interval"), "{name}");
        }
        other => panic!("{other:?}"),
    }
    let mut bad = study(1.0, RivuletMotion::Film);
    bad.initial_offset = [f64::NAN, 0.0];
    assert!(matches!(
        film_on_moving_cable(&scenario, &load, &bad),
        Err(StayCableError::InvalidParameter { .. })
    ));
}

/// A record of Y = A e^(rate t) sin(2 pi f t) and a rivulet angle phi = a sin(2 pi f t + lead),
/// every 5 ms for 20 s, f = 1.5 Hz across the wind.
fn constructed_run(amplitude: f64, rate: f64, rivulet: f64, lead: f64) -> MovingCableRun {
    let f = 1.5;
    let records = (1..=4000)
        .map(|k| {
            let t = 0.005 * f64::from(k);
            let w = std::f64::consts::TAU * f * t;
            CableFilmRecord {
                time: t,
                displacement: [0.0, amplitude * (rate * t).exp() * w.sin()],
                velocity: [0.0; 2],
                acceleration: [0.0; 2],
                beta: 0.0,
                rivulet_angle: 1.0 + rivulet * (w + lead).sin(),
                rivulet_mass: 0.03,
                rivulet_found: true,
                water_per_length: 0.2,
            }
        })
        .collect();
    MovingCableRun {
        start_rivulet: None,
        linear_stability_index: Some(-0.01),
        natural_frequencies: [0.75, f],
        records,
        initial_water: 0.2,
        end: RunEnd::Completed,
    }
}

#[test]
fn a_runs_readings_recover_a_constructed_record() {
    let run = constructed_run(0.01, 0.0, 0.002, 0.7);
    // the amplitude over one period, away from the ends; none within half a period of them
    for t in [1.0, 7.3, 19.0] {
        let a = run.amplitude_across(t).unwrap();
        assert!((a - 0.01).abs() < 1e-4, "amplitude {a} at {t} s");
    }
    assert!(run.amplitude_across(0.2).is_none() && run.amplitude_across(19.9).is_none());
    // the rivulet's response: amplitude per metre of Y and its lead
    let response = run.rivulet_response(10.0, 20.0, 1.5).unwrap();
    assert!((response.per_displacement() - 0.2).abs() < 2e-3);
    assert!((response.phase_ahead_of_y - 0.7).abs() < 1e-2);
    // Lambda omega_x with omega_x = 2 pi 0.75 Hz
    let expected = -0.01 * std::f64::consts::TAU * 0.75;
    assert!((run.linear_rate().unwrap() - expected).abs() < 1e-15);
    assert!(run.water_drift() < 1e-15);
    // a decaying record's growth rate over whole periods
    let decaying = constructed_run(0.01, -0.03, 0.0, 0.0);
    let window = decaying.standard_window();
    assert!((window * 1.5 - (window * 1.5).round()).abs() < 1e-9 && window <= 10.0);
    let rate = decaying.growth_rate(window).unwrap()[1];
    assert!((rate + 0.03).abs() < 1e-3, "growth rate {rate}");
}
