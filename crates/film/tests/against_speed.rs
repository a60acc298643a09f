//! The film against the wind speed: the steady film of `against_speed` is the solver's, the upper
//! rivulet between computed speeds follows its stated rule, and a mean-load table is read with
//! errors that name what is wrong.
#![allow(clippy::float_cmp)] // a neighbour's state is passed through unchanged: equal to the bit

use std::f64::consts::PI;

use film::reference::{AIR_DENSITY, inclined_section, rain_film_thickness, vortex_mean_load};
use film::{
    AIR_KINEMATIC_VISCOSITY, Air, FilmAtSpeed, FilmError, FilmSolver, FilmState, MeanLoad, Rivulet,
    SteadyParams, UpperRivulets, rivulets, steady_film,
};
use proptest::prelude::*;

fn reference_air() -> Air {
    Air {
        density: AIR_DENSITY,
        kinematic_viscosity: AIR_KINEMATIC_VISCOSITY,
    }
}

/// `steady_film` at 12 m/s on the reference problem is the solver run by hand on the reference
/// loading: the same steady state, to the bit, and the rivulets read off it.
#[test]
fn a_steady_film_is_the_solver_run_to_its_steady_state() {
    let water = inclined_section();
    let h0 = rain_film_thickness().unwrap();
    let table = film::reference::vortex_mean_load_table().unwrap();
    let params = SteadyParams::default();
    let film = steady_film(&table, reference_air(), &water, h0, 12.0, &params).unwrap();

    let loading = vortex_mean_load(12.0).unwrap();
    let solver = FilmSolver::new(water, params.numerics, &loading).unwrap();
    let (state, steady) = solver
        .run_to_steady(solver.uniform(h0).unwrap(), 1e-4, 1200.0)
        .unwrap();
    assert!(steady && film.steady);
    assert_eq!(film.state, state);
    // its rivulets: twice their base and at least as thick as the rain's film
    let found = rivulets(&state, water.water_density, water.radius, 2.0);
    let thick: Vec<_> = found
        .iter()
        .copied()
        .filter(|r| r.peak_thickness >= h0)
        .collect();
    assert_eq!(film.rivulets, thick);
    assert!(!thick.is_empty());
    let upper = film.upper_rivulet().unwrap();
    assert!(upper.angle > 0.0 && upper.angle < PI);
    let froude = AIR_DENSITY * 144.0 / (water.water_density * water.gravity * water.radius);
    assert!((film.froude - froude).abs() < 1e-15 * froude);
}

fn rivulet(angle_deg: f64, mass: f64) -> Rivulet {
    Rivulet {
        angle: angle_deg.to_radians(),
        peak_thickness: 1e-3,
        base_thickness: 1e-6,
        width: 0.1,
        mass_per_length: mass,
    }
}

/// A film at `speed` holding `upper` on the upper side and always a pendant rivulet below.
fn film_at(speed: f64, upper: Option<Rivulet>) -> FilmAtSpeed {
    FilmAtSpeed {
        speed,
        froude: speed * speed * 1e-3,
        state: FilmState {
            time: 0.0,
            thickness: vec![1e-4; 16],
        },
        steady: true,
        rivulets: upper
            .into_iter()
            .chain(std::iter::once(rivulet(270.0, 0.2)))
            .collect(),
    }
}

#[test]
fn between_computed_speeds_the_upper_rivulet_follows_the_stated_rule() {
    let films = [
        film_at(5.0, None),
        film_at(6.0, Some(rivulet(80.0, 0.01))),
        film_at(7.0, Some(rivulet(90.0, 0.03))),
        film_at(8.0, None),
    ];
    let curve = UpperRivulets::from_films(&films).unwrap();
    let at = |u: f64| curve.at(u).unwrap();
    // none where neither neighbour has one, the nearer neighbour's where one has (a tie to the
    // rivulet), linear where both have
    assert_eq!(at(5.0), None);
    assert_eq!(at(5.49), None);
    let first = at(5.5).unwrap();
    assert_eq!(first.angle, 80f64.to_radians());
    assert_eq!(first.mass_per_length, 0.01);
    let mid = at(6.25).unwrap();
    assert!((mid.angle - 82.5f64.to_radians()).abs() < 1e-15);
    assert!((mid.mass_per_length - 0.015).abs() < 1e-15);
    assert_eq!(at(7.0).unwrap().angle, 90f64.to_radians());
    assert_eq!(at(7.5).unwrap().mass_per_length, 0.03);
    assert_eq!(at(7.51), None);
    assert_eq!(at(8.0), None);
    // the pendant rivulet below is never the upper one
    assert_eq!(curve.ranges(), vec![(6.0, 7.0)]);
    // the highest speed has none, so no onset holds to the top of the range
    assert_eq!(curve.onset_speed(), None);
    // no extrapolation
    for u in [4.99, 8.01, f64::NAN] {
        assert!(matches!(
            curve.at(u),
            Err(FilmError::SpeedOutsideCurve {
                lowest: 5.0,
                highest: 8.0,
                ..
            })
        ));
    }

    let rising = [
        film_at(5.0, Some(rivulet(60.0, 0.001))),
        film_at(6.0, None),
        film_at(7.0, Some(rivulet(88.0, 0.02))),
        film_at(8.0, Some(rivulet(89.0, 0.03))),
    ];
    let curve = UpperRivulets::from_films(&rising).unwrap();
    assert_eq!(curve.onset_speed(), Some(7.0));
    assert_eq!(curve.ranges(), vec![(5.0, 5.0), (7.0, 8.0)]);
    let single = UpperRivulets::from_films(&rising[3..]).unwrap();
    assert_eq!(single.at(8.0).unwrap().unwrap().mass_per_length, 0.03);
    assert_eq!(single.onset_speed(), Some(8.0));
}

#[test]
fn a_rivulet_curve_needs_increasing_speeds() {
    let films = [film_at(6.0, None), film_at(6.0, None)];
    assert!(matches!(
        UpperRivulets::from_films(&films),
        Err(FilmError::SpeedGrid { index: 1, .. })
    ));
    assert!(matches!(
        UpperRivulets::from_films(&[]),
        Err(FilmError::SpeedGrid { index: 0, .. })
    ));
}

proptest! {
    #![proptest_config(ProptestConfig::with_cases(64))]
    /// Whatever the pattern of rivulets, the rivulet at a speed between two computed ones is
    /// none, or lies between its neighbours' (angle and water).
    #[test]
    fn the_rivulet_between_two_speeds_lies_between_theirs(
        pattern in proptest::collection::vec(
            proptest::option::of((10.0..170.0f64, 1e-4..0.1f64)), 2..8),
        fraction in 0.0..1.0f64,
        segment in 0usize..7,
    ) {
        let films: Vec<FilmAtSpeed> = pattern
            .iter()
            .enumerate()
            .map(|(k, r)| film_at(4.0 + k as f64, r.map(|(a, m)| rivulet(a, m))))
            .collect();
        let curve = UpperRivulets::from_films(&films).unwrap();
        let k = segment % (films.len() - 1);
        let speed = 4.0 + k as f64 + fraction;
        let neighbours: Vec<Rivulet> = [k, k + 1]
            .iter()
            .filter_map(|&i| films[i].upper_rivulet().copied())
            .collect();
        if let Some(r) = curve.at(speed).unwrap() {
            let within = |value: f64, of: fn(&Rivulet) -> f64| {
                let lo = neighbours.iter().map(of).fold(f64::INFINITY, f64::min);
                let hi = neighbours.iter().map(of).fold(f64::NEG_INFINITY, f64::max);
                value >= lo - 1e-12 && value <= hi + 1e-12
            };
            prop_assert!(within(r.angle, |n| n.angle));
            prop_assert!(within(r.mass_per_length, |n| n.mass_per_length));
        } else {
            // none only where a neighbour has none
            prop_assert!(neighbours.len() < 2);
        }
    }
}

#[test]
fn a_mean_load_table_is_read_by_its_column_names() {
    let text = "# a test table\n# second line\nC_p,phi_deg,extra,cf_sqrt_Re_D\n1.0,0,x,0.0\n-1.0,90,y,2.5\n";
    let load = MeanLoad::from_csv(text).unwrap();
    assert_eq!(load.angles(), &[0.0, 90f64.to_radians()]);
    assert_eq!(load.pressure_coefficient(), &[1.0, -1.0]);
    assert_eq!(load.scaled_wall_shear(), &[0.0, 2.5]);
    assert_eq!(load.provenance(), "a test table second line");

    // a table without the shear column has no shear, and says so; one without C_p is refused
    let no_shear = MeanLoad::from_csv("phi_deg,C_p\n0,1\n").unwrap();
    assert_eq!(no_shear.scaled_wall_shear(), &[0.0]);
    assert!(no_shear.provenance().contains("no wall shear"));
    let missing = MeanLoad::from_csv("phi_deg,cf_sqrt_Re_D\n0,1\n").unwrap_err();
    assert_eq!(missing, FilmError::MeanLoadColumn { column: "C_p" });
    assert!(missing.to_string().contains("C_p"), "{missing}");
    let bad = MeanLoad::from_csv("phi_deg,C_p,cf_sqrt_Re_D\n0,1,0\n5,abc,0\n").unwrap_err();
    assert_eq!(
        bad,
        FilmError::MeanLoadCell {
            row: 2,
            column: "C_p",
            text: "abc".into()
        }
    );
    let short = MeanLoad::from_csv("phi_deg,C_p,cf_sqrt_Re_D\n0,1\n").unwrap_err();
    assert!(matches!(
        short,
        FilmError::MeanLoadCell {
            row: 1,
            column: "cf_sqrt_Re_D",
            ..
        }
    ));
    assert!(matches!(
        MeanLoad::new(vec![0.0], vec![f64::NAN], vec![0.0], ""),
        Err(FilmError::InvalidProfileValue { index: 0, .. })
    ));
    let table = film::reference::vortex_mean_load_table().unwrap();
    assert_eq!(table.angles().len(), 72);
    assert!(table.provenance().contains("vortex2d"));
    for bad_speed in [0.0, -1.0, f64::INFINITY] {
        assert!(matches!(
            table.loading(bad_speed, 0.18, reference_air(), 12, true),
            Err(FilmError::InvalidParameter {
                name: "wind speed (m/s)",
                ..
            })
        ));
    }
}

/// Each point of a (U, rain) map is the steady film of its intensity's drainage film at its speed.
#[test]
fn a_rain_map_point_is_the_steady_film_of_its_rain() {
    let water = inclined_section();
    let table = film::reference::vortex_mean_load_table().unwrap();
    let params = SteadyParams {
        numerics: film::NumericsParams {
            cells: 64,
            ..film::NumericsParams::default()
        },
        ..SteadyParams::default()
    };
    let (inclination, station) = (30f64.to_radians(), 100.0);
    let map = film::rain_map(
        &table,
        reference_air(),
        &water,
        inclination,
        station,
        &[8.0, 12.0],
        &[2.0, 10.0, 20.0],
        &params,
    )
    .unwrap();
    assert_eq!(map.points.len(), 6);
    for (i, intensity) in [2.0, 10.0, 20.0].into_iter().enumerate() {
        let h0 = film::RainSupply::new(intensity, inclination, station)
            .unwrap()
            .film(&water)
            .unwrap()
            .mean_thickness;
        for (j, speed) in [8.0, 12.0].into_iter().enumerate() {
            let by_hand = steady_film(&table, reference_air(), &water, h0, speed, &params).unwrap();
            assert_eq!(
                *map.at(i, j).unwrap(),
                film::UpperRivuletPoint::of(&by_hand)
            );
        }
    }
    assert!(map.at(3, 0).is_none() && map.at(0, 2).is_none());
    assert!(matches!(
        film::rain_map(
            &table,
            reference_air(),
            &water,
            inclination,
            station,
            &[8.0],
            &[-1.0],
            &params
        ),
        Err(FilmError::InvalidParameter { .. })
    ));
}

/// At 3 m/s on a 79 mm cable (Fr = 0.01) the 0.29 mm rain film drains to the precursor on the
/// upper side but for a trace bump at about 68 degrees (measured: 0.08 mm on a 0.006 mm base):
/// twice its base, yet thinner than the film the rain laid down, so it is not a rivulet.
#[test]
fn a_trace_bump_on_the_drained_film_is_not_a_rivulet() {
    let water = film::FilmParams::on_cable(0.0395, 29.8f64.to_radians());
    let h0 = film::RainSupply::new(10.0, 29.8f64.to_radians(), 49.15)
        .unwrap()
        .film(&water)
        .unwrap()
        .mean_thickness;
    let table = film::reference::vortex_mean_load_table().unwrap();
    let params = SteadyParams::default();
    let film = steady_film(&table, Air::with_density(1.25), &water, h0, 3.0, &params).unwrap();
    let bumps = rivulets(&film.state, water.water_density, water.radius, 2.0);
    let trace = bumps.iter().find(|r| film::is_upper(r)).unwrap();
    assert!(trace.peak_thickness < h0 && trace.peak_thickness > 2.0 * trace.base_thickness);
    assert!(film.upper_rivulet().is_none());
    // the pendant rivulet underneath is one
    assert!(film.rivulets.iter().any(|r| !film::is_upper(r)));
}

/// A map's row at one intensity is the curve of that intensity's points.
#[test]
fn a_rain_map_row_is_the_curve_of_its_intensity() {
    let point = |speed: f64, upper: Option<Rivulet>| film::UpperRivuletPoint {
        speed,
        froude: 0.0,
        steady: true,
        rivulet: upper,
    };
    let map = film::RainMap {
        speeds: vec![8.0, 9.0, 10.0],
        intensities_mm_per_hour: vec![5.0, 10.0],
        points: vec![
            point(8.0, None),
            point(9.0, Some(rivulet(85.0, 0.01))),
            point(10.0, Some(rivulet(86.0, 0.02))),
            point(8.0, None),
            point(9.0, None),
            point(10.0, Some(rivulet(87.0, 0.03))),
        ],
    };
    assert_eq!(map.at_intensity(0).unwrap().onset_speed(), Some(9.0));
    assert_eq!(map.at_intensity(1).unwrap().onset_speed(), Some(10.0));
    assert!(matches!(
        map.at_intensity(2),
        Err(FilmError::SpeedGrid { index: 0, .. })
    ));
}
