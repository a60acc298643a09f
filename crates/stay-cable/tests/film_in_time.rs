//! The film and the flow both ways in time on a fixed cylinder: the film's water is conserved
//! through every coupling, the body's rivulet is the film's at each interval's end, the run
//! starts from the one-way film, and bad studies are refused by name.
#![allow(clippy::unwrap_used, clippy::expect_used, clippy::panic)]

use stay_cable::experiments::film_in_time::{TwoWayStudy, two_way_fixed_cylinder};
use stay_cable::film::RainSupply;
use stay_cable::{Scenario, StayCableError};

/// 10 mm/h on a cable at 30 degrees, 100 m from its upper anchorage, at 10.5 m/s: a short
/// start-up and a few coupling intervals on a coarse film.
fn study() -> TwoWayStudy {
    let rain = RainSupply::new(10.0, 30f64.to_radians(), 100.0).unwrap();
    let mut study = TwoWayStudy::new(10.5, rain);
    study.startup = 0.3;
    study.duration = 0.1;
    study.coupling_interval = 0.01;
    study.pressure_points = 180;
    study.film.numerics.cells = 128;
    study
}

#[test]
fn the_water_is_conserved_and_the_body_carries_the_films_rivulet() {
    let scenario = Scenario::paper_light().unwrap();
    let run = two_way_fixed_cylinder(&scenario, &study()).unwrap();
    let start = run
        .start_rivulet
        .expect("the one-way film has an upper rivulet");
    assert!(
        (40f64.to_radians()..90f64.to_radians()).contains(&start.angle),
        "{start:?}"
    );
    assert_eq!(run.intervals.len(), 10);
    assert!(run.water_drift() < 1e-12, "{}", run.water_drift());
    let mut previous = run.coupled_from;
    for r in &run.intervals {
        assert!(r.time > previous, "{r:?}");
        previous = r.time;
        let rivulet = r.rivulet.expect("an upper rivulet at every interval's end");
        assert!((r.body_angle - rivulet.angle).abs() < 1e-12, "{r:?}");
    }
    // the coupled time's records follow the start-up's
    let coupled = run
        .records
        .iter()
        .filter(|r| r.time > run.coupled_from)
        .count();
    assert!(coupled > 0 && coupled < run.records.len());
}

#[test]
fn a_study_that_cannot_run_is_refused_by_name() {
    let scenario = Scenario::paper_light().unwrap();
    for (name, change) in [
        (
            "wind speed (m/s)",
            (|s: &mut TwoWayStudy| s.speed = 0.0) as fn(&mut TwoWayStudy),
        ),
        ("coupling interval (s)", |s| s.coupling_interval = f64::NAN),
        ("coupled duration (s)", |s| s.duration = -1.0),
    ] {
        let mut bad = study();
        change(&mut bad);
        match two_way_fixed_cylinder(&scenario, &bad) {
            Err(StayCableError::InvalidParameter { name: got, .. }) => assert_eq!(got, name),
            other => panic!("{name}: {other:?}"),
        }
    }
}
