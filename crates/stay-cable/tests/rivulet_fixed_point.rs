//! The self-consistent rivulet: under the load of a body with its rivulet at phi, the steady
//! film forms its upper rivulet at phi'(phi); the map holds the body's rivulet in mid-range and
//! moves it in from outside; bad studies are refused.
#![allow(
    clippy::unwrap_used,
    clippy::expect_used,
    clippy::panic,
    clippy::float_cmp
)]

use stay_cable::experiments::rivulet_fixed_point::{
    FixedPointStudy, SectionFilm, self_consistent_rivulets, settle_rivulet,
};
use stay_cable::film::RainSupply;
use stay_cable::film::{Air, FilmParams};
use stay_cable::{Scenario, StayCableError};

/// 10 mm/h on a cable at 30 degrees, 100 m from its upper anchorage, at 12 m/s, over a few
/// atlas angles, on a coarse film.
fn study(angles_deg: &[f64]) -> FixedPointStudy {
    let rain = RainSupply::new(10.0, 30f64.to_radians(), 100.0).unwrap();
    let mut study = FixedPointStudy::new(vec![12.0], rain);
    study.body_angles_deg = angles_deg.to_vec();
    study.steady.numerics.cells = 128;
    study
}

#[test]
fn the_film_holds_a_mid_range_rivulet_where_the_body_has_it_and_moves_a_leading_one_aft() {
    let scenario = Scenario::paper_light().unwrap();
    let maps =
        self_consistent_rivulets(&scenario, &study(&[20.0, 50.0, 55.0, 60.0, 65.0, 70.0])).unwrap();
    assert_eq!(maps.len(), 1);
    let map = &maps[0];
    assert!((map.resolution - std::f64::consts::TAU / 128.0).abs() < 1e-15);
    // 50-70 degrees: the film's rivulet stands on the body's within one film cell
    for p in &map.points[1..] {
        assert!(p.is_held(map.resolution), "{p:?}");
        let lambda = p.stability_index.expect("a rivulet has its Lambda");
        assert!(lambda.is_finite());
    }
    assert_eq!(map.held.len(), 1);
    assert!((map.held[0].from.to_degrees() - 50.0).abs() < 1e-9);
    assert!((map.held[0].to.to_degrees() - 70.0).abs() < 1e-9);
    // at 20 degrees the film moves the rivulet aft by more than ten cells (into the held range:
    // the resolved crossing between 20 and 50 degrees is a fixed point)
    let moved = map.points[0].moved_by().expect("a rivulet forms");
    assert!(moved > 10.0 * map.resolution, "moved by {moved}");
    // the water and Lambda inside the range interpolate the map's points
    let (mass, _) = map
        .held_at(62.5f64.to_radians())
        .expect("inside the held range");
    let water = |k: usize| map.points[k].film.unwrap().mass_per_length;
    assert!(mass >= water(3).min(water(4)) && mass <= water(3).max(water(4)));
    assert!(map.held_at(30f64.to_radians()).is_none());
}

#[test]
fn a_bad_study_is_refused_with_its_value() {
    let scenario = Scenario::paper_light().unwrap();
    let mut bad_speed = study(&[50.0, 55.0]);
    bad_speed.speeds = vec![12.0, -1.0];
    assert!(matches!(
        self_consistent_rivulets(&scenario, &bad_speed),
        Err(StayCableError::InvalidParameter { value, .. }) if value == -1.0
    ));
    assert!(matches!(
        self_consistent_rivulets(&scenario, &study(&[50.0])),
        Err(StayCableError::InvalidParameter { value, .. }) if value == 1.0
    ));
    assert!(matches!(
        self_consistent_rivulets(&scenario, &study(&[50.0, 52.5])),
        Err(StayCableError::UnknownAtlasAngle { given, .. }) if given == "52.5"
    ));
}

#[test]
fn a_rivulet_settles_where_its_own_body_holds_it() {
    let scenario = Scenario::paper_light().unwrap();
    let study = study(&[50.0, 55.0]);
    let cable = scenario.cable();
    let water = FilmParams::on_cable(cable.radius(), study.rain.inclination);
    let supply = study.rain.film(&water).unwrap();
    let film = SectionFilm {
        water: &water,
        air: Air::with_density(cable.air_density),
        thickness: supply.mean_thickness,
        steady: &study.steady,
    };
    let cell = std::f64::consts::TAU / 128.0;
    // mid-range: held where it starts
    let held = settle_rivulet(film, 12.0, 62f64.to_radians())
        .unwrap()
        .expect("a rivulet forms");
    assert!(held.held && held.moves == 0, "{held:?}");
    assert!((held.rivulet.angle - 62f64.to_radians()).abs() <= cell);
    // far forward: carried aft into the held range, then held
    let carried = settle_rivulet(film, 12.0, 20f64.to_radians())
        .unwrap()
        .expect("a rivulet forms");
    assert!(carried.held && carried.moves >= 1, "{carried:?}");
    let degrees = carried.rivulet.angle.to_degrees();
    assert!((35.0..100.0).contains(&degrees), "{degrees}");
    assert!(carried.rivulet.mass_per_length > 0.0);
    // outside the atlas's angles: nothing to settle on
    assert!(settle_rivulet(film, 12.0, -0.5).unwrap().is_none());
}
