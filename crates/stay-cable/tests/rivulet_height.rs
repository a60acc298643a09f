//! The film's rivulet height fed back into the body: the second flow's rivulet is the film's
//! height, its film forms a rivulet near a held angle, and bad studies are refused by name.
#![allow(clippy::unwrap_used, clippy::expect_used, clippy::panic)]

use stay_cable::experiments::rivulet_height::{HeightFeedbackStudy, rivulet_height_feedback};
use stay_cable::film::RainSupply;
use stay_cable::{Scenario, StayCableError};

fn study(speed: f64, angles: Vec<f64>) -> HeightFeedbackStudy {
    let rain = RainSupply::new(10.0, 30f64.to_radians(), 100.0).unwrap();
    let mut study = HeightFeedbackStudy::new(speed, rain, angles);
    // a short flow: the test checks the route, not the converged load
    study.averaging.transient = 0.1;
    study.averaging.average = 0.3;
    study
}

#[test]
fn the_second_body_carries_the_films_height_and_its_film_a_rivulet() {
    let scenario = Scenario::paper_light().unwrap();
    let points = rivulet_height_feedback(&scenario, &study(12.0, vec![60.0])).unwrap();
    let p = &points[0];
    let atlas = p
        .atlas_film
        .expect("the atlas body's film has an upper rivulet at 60 deg");
    let radius = scenario.cable().radius();
    let height = p.film_height_over_radius.unwrap();
    assert!((height - (atlas.peak_thickness - atlas.base_thickness) / radius).abs() < 1e-15);
    // the film's rivulet is a few hundredths of the radius high, well under the set's 0.2
    assert!(height > 0.01 && height < 0.15, "h_f / R = {height}");
    // the atlas body holds its rivulet at 60 degrees (docs/film.md); the lower body's film too,
    // within a few cells
    assert!((atlas.angle.to_degrees() - 60.0).abs() < 1.5);
    let own = p
        .own_height_film
        .expect("the film's own height body's film has a rivulet");
    assert!(
        (own.angle.to_degrees() - 60.0).abs() < 5.0,
        "{}",
        own.angle.to_degrees()
    );
    assert!(p.own_height_moment.unwrap().mean.is_finite());
}

#[test]
fn bad_studies_are_refused_by_name() {
    let scenario = Scenario::paper_light().unwrap();
    let name_of = |s: &HeightFeedbackStudy| match rivulet_height_feedback(&scenario, s) {
        Err(StayCableError::InvalidParameter { name, .. }) => name.to_owned(),
        Err(StayCableError::UnknownAtlasAngle { given, .. }) => format!("atlas angle {given}"),
        other => panic!("not refused: {other:?}"),
    };
    assert_eq!(name_of(&study(-1.0, vec![60.0])), "wind speed (m/s)");
    assert_eq!(name_of(&study(12.0, vec![])), "number of body angles");
    assert_eq!(name_of(&study(12.0, vec![62.5])), "atlas angle 62.5");
}
