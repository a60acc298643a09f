//! The film's load from any source: the embedded vortex table, a measured C_p set mirrored onto
//! the other side with another table's wall shear (or none), a user's CSV; bad names and files
//! refused with the name or the path.
#![allow(
    clippy::unwrap_used,
    clippy::expect_used,
    clippy::panic,
    clippy::float_cmp
)]

use std::f64::consts::TAU;

use stay_cable::StayCableError;
use stay_cable::aero_data;
use stay_cable::experiments::film_load::{mean_load, measured_pressure_load, named_mean_load};
use stay_cable::film::{self, MeanLoad};

#[test]
fn vortex_names_the_embedded_table_and_a_path_is_not_a_name() {
    let named = named_mean_load("vortex").unwrap().unwrap();
    assert_eq!(named, film::reference::vortex_mean_load_table().unwrap());
    assert!(named_mean_load("some/file.csv").unwrap().is_none());
}

#[test]
fn a_measured_set_is_mirrored_and_takes_the_wall_shear_it_is_given() {
    let measured = aero_data_points("norberg1994_mesnardo");
    // a synthetic shear table, linear in the angle between its points: interpolation is exact
    let angles: Vec<f64> = (0..=6).map(f64::from).collect();
    let shear = MeanLoad::new(angles.clone(), vec![0.0; 7], angles, "linear shear").unwrap();
    let load = measured_pressure_load("norberg1994_mesnardo", Some(&shear)).unwrap();
    // every measured point and its mirror, none on the axis
    assert_eq!(load.angles().len(), 2 * measured.len());
    for (phi, cp) in &measured {
        let at = |target: f64| {
            load.angles()
                .iter()
                .position(|a| (a - target).abs() < 1e-12)
                .unwrap_or_else(|| panic!("no point at {target}"))
        };
        let (k, mirror) = (at(*phi), at(TAU - phi));
        assert_eq!(load.pressure_coefficient()[k], *cp);
        assert_eq!(load.pressure_coefficient()[mirror], *cp);
    }
    for (phi, s) in load.angles().iter().zip(load.scaled_wall_shear()) {
        let expected = if *phi <= 6.0 {
            *phi
        } else {
            // between the last point (6 rad, shear 6) and the first round the circle (0)
            6.0 * (1.0 - (phi - 6.0) / (TAU - 6.0))
        };
        assert!(
            (s - expected).abs() < 1e-12,
            "{phi}: {s} against {expected}"
        );
    }
    let provenance = load.provenance();
    for words in [
        "norberg1994_mesnardo",
        "Norberg (1994)",
        "3900",
        "digitised by a third party",
        "mirrored",
        "linear shear",
    ] {
        assert!(provenance.contains(words), "{words}: {provenance}");
    }
    // without a shear table, no shear, and the provenance says so
    let bare = measured_pressure_load("norberg1994_mesnardo", None).unwrap();
    assert!(bare.scaled_wall_shear().iter().all(|s| *s == 0.0));
    assert!(bare.provenance().contains("no wall shear"));
    // the name takes the vortex method's shear
    let named = named_mean_load("measured:norberg1994_mesnardo")
        .unwrap()
        .unwrap();
    assert!(named.provenance().contains("vortex method"));
}

/// The measured (theta, C_p) of one set.
fn aero_data_points(set: &str) -> Vec<(f64, f64)> {
    aero_data::measured::cp_distributions()
        .unwrap()
        .into_iter()
        .filter(|p| p.set == set)
        .map(|p| (p.angle, p.pressure_coefficient))
        .collect()
}

#[test]
fn a_file_is_read_and_bad_names_and_files_are_refused_by_name() {
    let dir = std::env::temp_dir().join(format!("stay-cable-film-load-{}", std::process::id()));
    std::fs::create_dir_all(&dir).unwrap();
    let file = dir.join("load.csv");
    std::fs::write(
        &file,
        "# a test table\nphi_deg,C_p\n0,1\n90,-1\n180,-0.5\n270,-1\n",
    )
    .unwrap();
    let read = mean_load(file.to_str().unwrap()).unwrap();
    assert_eq!(read.pressure_coefficient(), &[1.0, -1.0, -0.5, -1.0]);
    assert!(read.scaled_wall_shear().iter().all(|s| *s == 0.0));
    assert!(read.provenance().contains("a test table"));
    assert!(read.provenance().contains("no wall shear"));
    match mean_load("measured:nobody") {
        Err(e @ StayCableError::UnknownMeasuredSet { .. }) => {
            let text = e.to_string();
            assert!(
                text.contains("nobody") && text.contains("norberg1994_mesnardo"),
                "{text}"
            );
        }
        other => panic!("{other:?}"),
    }
    let missing = dir.join("none.csv");
    match mean_load(missing.to_str().unwrap()) {
        Err(e @ StayCableError::MeanLoadFile { .. }) => {
            assert!(e.to_string().contains("none.csv"), "{e}");
        }
        other => panic!("{other:?}"),
    }
    std::fs::write(&file, "phi_deg,pressure\n0,1\n").unwrap();
    match mean_load(file.to_str().unwrap()) {
        Err(e @ StayCableError::MeanLoadTable { .. }) => {
            let text = e.to_string();
            assert!(text.contains("load.csv") && text.contains("C_p"), "{text}");
        }
        other => panic!("{other:?}"),
    }
    std::fs::remove_dir_all(&dir).unwrap();
}

#[test]
fn the_atlas_gives_the_load_with_the_rivulet_on_the_body_at_each_of_its_angles() {
    let load = named_mean_load("atlas:60").unwrap().unwrap();
    assert_eq!(load.angles().len(), 72);
    assert!(
        load.provenance().contains("60 degrees"),
        "{}",
        load.provenance()
    );
    assert!(load.angles().iter().all(|a| (0.0..TAU).contains(a)));
    // the rivulet's crest, at 60 degrees on the body, carries the atlas's deepest suction
    let deepest = load
        .pressure_coefficient()
        .iter()
        .zip(load.angles())
        .min_by(|a, b| a.0.total_cmp(b.0))
        .unwrap();
    assert!((deepest.1.to_degrees() - 60.0).abs() < 1e-6, "{deepest:?}");
    for bad in ["atlas:61", "atlas:sixty"] {
        match named_mean_load(bad) {
            Err(e @ StayCableError::UnknownAtlasAngle { .. }) => {
                assert!(e.to_string().contains("0 to 180"), "{e}");
            }
            other => panic!("{bad}: {other:?}"),
        }
    }
}
