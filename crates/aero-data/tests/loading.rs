//! Loading and validation: every bad input gives the typed error naming source, line and value.
#![allow(clippy::unwrap_used, clippy::expect_used, clippy::panic)]

use aero_data::{AeroError, AngleUnit, CoefficientTable, Phi0Table, Provenance};

const GOOD: &str = "# source: unit test\n# method: typed in\n# digitiser: nobody\n\
                    alpha_deg,C_l,C_d,C_m\n10,0.1,1.0,-0.01\n20,0.2,1.1,0.0\n30,0.25,1.2,0.01\n\
                    40,0.2,1.3,0.02\n";

#[test]
fn csv_in_degrees_is_stored_in_radians_with_provenance() {
    let t = CoefficientTable::from_csv_str(GOOD, "good.csv").unwrap();
    assert_eq!(t.alpha().len(), 4);
    assert!((t.alpha()[1] - 20f64.to_radians()).abs() < 1e-15);
    assert_eq!(t.provenance.source, "unit test");
    assert_eq!(t.provenance.method, "typed in");
    assert_eq!(t.provenance.extra["digitiser"], "nobody");
    assert_eq!(t.data_source, "good.csv");
}

#[test]
fn csv_and_json_round_trip() {
    let t = CoefficientTable::from_csv_str(GOOD, "good.csv").unwrap();
    for unit in [AngleUnit::Deg, AngleUnit::Rad] {
        let back = CoefficientTable::from_csv_str(&t.to_csv_string(unit), "good.csv").unwrap();
        assert_eq!(back.provenance, t.provenance);
        for (a, b) in back.alpha().iter().zip(t.alpha()) {
            assert!((a - b).abs() < 1e-14);
        }
        let json = CoefficientTable::from_json_str(&t.to_json_string(unit), "good.json").unwrap();
        assert_eq!(json.drag(), t.drag());
        assert_eq!(json.provenance, t.provenance);
    }
    let p = Phi0Table::new(
        Provenance::new("x"),
        vec![9.0, 10.0, 11.0],
        vec![0.8, 0.9, 1.0],
    )
    .unwrap();
    let back = Phi0Table::from_json_str(&p.to_json_string(AngleUnit::Deg), "p.json").unwrap();
    assert!((back.phi0()[2] - 1.0).abs() < 1e-14);
    let back = Phi0Table::from_csv_str(&p.to_csv_string(AngleUnit::Rad), "p.csv").unwrap();
    assert_eq!(back.speed(), p.speed());
}

fn load_err(text: &str) -> AeroError {
    CoefficientTable::from_csv_str(text, "bad.csv").unwrap_err()
}

#[test]
fn missing_source_is_rejected() {
    let e = load_err("alpha_deg,C_l,C_d,C_m\n1,0,1,0\n2,0,1,0\n3,0,1,0\n");
    assert!(matches!(e, AeroError::Metadata { line: 0, .. }), "{e}");
}

#[test]
fn unknown_and_missing_columns_are_named() {
    let e = load_err("# source: t\nalpha_deg,C_l,C_d,C_x\n1,0,1,0\n");
    assert!(
        matches!(&e, AeroError::UnknownColumn { column, .. } if column == "C_x"),
        "{e}"
    );
    let e = load_err("# source: t\nalpha_deg,C_l,C_d\n1,0,1\n");
    assert!(
        matches!(&e, AeroError::MissingColumn { column, .. } if column == "C_m"),
        "{e}"
    );
}

#[test]
fn bad_number_names_line_column_and_text() {
    let e = load_err("# source: t\nalpha_deg,C_l,C_d,C_m\n1,0,1,0\n2,0,abc,0\n3,0,1,0\n");
    match e {
        AeroError::ParseNumber {
            line,
            column,
            text,
            data_source,
        } => {
            assert_eq!((line, column.as_str(), text.as_str()), (4, "C_d", "abc"));
            assert_eq!(data_source, "bad.csv");
        }
        other => panic!("{other}"),
    }
}

#[test]
fn non_finite_values_are_rejected() {
    let e = load_err("# source: t\nalpha_deg,C_l,C_d,C_m\n1,0,1,0\n2,NaN,1,0\n3,0,1,0\n");
    assert!(
        matches!(&e, AeroError::NonFinite { line: 4, column, .. } if column == "C_l"),
        "{e}"
    );
    let e = load_err("# source: t\nalpha_deg,C_l,C_d,C_m\n1,0,1,0\n2,0,inf,0\n3,0,1,0\n");
    assert!(matches!(&e, AeroError::NonFinite { line: 4, .. }), "{e}");
}

#[test]
fn ordering_duplicates_and_count_are_checked() {
    let e = load_err("# source: t\nalpha_deg,C_l,C_d,C_m\n1,0,1,0\n3,0,1,0\n2,0,1,0\n");
    assert!(matches!(e, AeroError::NotIncreasing { line: 5, .. }), "{e}");
    let e = load_err("# source: t\nalpha_deg,C_l,C_d,C_m\n1,0,1,0\n2,0,1,0\n2,0,1,0\n");
    assert!(
        matches!(
            e,
            AeroError::DuplicateRow {
                line: 5,
                first_line: 4,
                ..
            }
        ),
        "{e}"
    );
    let e = load_err("# source: t\nalpha_deg,C_l,C_d,C_m\n1,0,1,0\n2,0,1,0\n");
    assert!(
        matches!(
            e,
            AeroError::TooFewPoints {
                found: 2,
                needed: 3,
                ..
            }
        ),
        "{e}"
    );
}

#[test]
fn json_errors_are_typed() {
    let ragged = r#"{"provenance": {"source": "t"}, "angle_unit": "deg",
        "alpha": [1, 2, 3], "C_l": [0, 0], "C_d": [1, 1, 1], "C_m": [0, 0, 0]}"#;
    let e = CoefficientTable::from_json_str(ragged, "r.json").unwrap_err();
    assert!(matches!(&e, AeroError::RaggedColumns { column, found: 2, .. } if column == "C_l"));
    let unit = ragged
        .replace("\"deg\"", "\"grad\"")
        .replace("[0, 0]", "[0, 0, 0]");
    let e = CoefficientTable::from_json_str(&unit, "r.json").unwrap_err();
    assert!(
        matches!(&e, AeroError::AngleUnit { unit, .. } if unit == "grad"),
        "{e}"
    );
    let e = CoefficientTable::from_json_str("{", "r.json").unwrap_err();
    assert!(matches!(e, AeroError::Json { .. }));
}

#[test]
fn files_are_read_by_extension() {
    let dir = std::env::temp_dir().join(format!("aero-data-test-{}", std::process::id()));
    std::fs::create_dir_all(&dir).unwrap();
    let csv = dir.join("t.csv");
    std::fs::write(&csv, GOOD).unwrap();
    assert_eq!(
        CoefficientTable::from_path(&csv).unwrap().data_source,
        csv.display().to_string()
    );
    let txt = dir.join("t.txt");
    std::fs::write(&txt, GOOD).unwrap();
    assert!(matches!(
        CoefficientTable::from_path(&txt),
        Err(AeroError::UnknownFormat { .. })
    ));
    let missing = dir.join("missing.csv");
    assert!(matches!(
        CoefficientTable::from_path(&missing),
        Err(AeroError::Io { .. })
    ));
    let phi = dir.join("p.csv");
    std::fs::write(&phi, "# source: t\nU_mps,phi0_deg\n9,60\n10,55\n11,50\n").unwrap();
    let p = Phi0Table::from_path(&phi).unwrap();
    assert!((p.phi0()[0] - 60f64.to_radians()).abs() < 1e-15);
    std::fs::remove_dir_all(&dir).unwrap();
}

#[test]
fn the_embedded_default_set_loads_and_says_where_it_comes_from() {
    let t = aero_data::defaults::vortex_default().unwrap();
    assert!(t.provenance.source.contains("vortex2d"));
    assert!(t.provenance.extra.contains_key("code_revision"));
    assert!(t.provenance.extra.contains_key("command"));
    assert!(t.alpha().len() >= 10);
    // the default fit belongs to the mirrored table (its kinks at +-phi*)
    let fitted = aero_data::defaults::vortex_default_mirrored()
        .unwrap()
        .fit(aero_data::defaults::VORTEX_DEFAULT_FIT)
        .unwrap();
    for report in [fitted.lift.report, fitted.drag.report, fitted.moment.report] {
        assert!(report.rms_residual < 0.1, "{report:?}");
        // weighted by the intervals, the fit follows the data within them, and it smooths:
        // a fit with intervals that interpolates (tr H -> n, as GCV did for C_l and C_m of the
        // set of e11883f: 72.0 of 73) follows the noise the intervals describe
        let chi2 = report
            .chi2_per_dof
            .expect("a smoothing fit leaves degrees of freedom");
        assert!(chi2 < 2.0, "{report:?}");
        let p = report.effective_parameters.unwrap();
        assert!(
            p <= 2.0 * report.points as f64 / 3.0,
            "{p} effective parameters of {} points: the fit interpolates",
            report.points
        );
    }
}

#[test]
fn the_shipped_sets_fits_smooth_rather_than_interpolate() {
    // the previous set too, which a user can name with --aero
    let text = include_str!("../data/vortex-hr0.2-phistar35-765afeb.csv");
    let table = CoefficientTable::from_csv_str(text, "765afeb set")
        .unwrap()
        .mirrored()
        .unwrap();
    let fitted = table.fit(aero_data::defaults::VORTEX_DEFAULT_FIT).unwrap();
    for report in [fitted.lift.report, fitted.drag.report, fitted.moment.report] {
        let p = report.effective_parameters.unwrap();
        assert!(p <= 2.0 * report.points as f64 / 3.0, "{report:?}");
        assert!(report.chi2_per_dof.is_some(), "{report:?}");
    }
}

#[test]
fn angles_outside_a_half_turn_are_refused_where_they_enter() {
    let csv =
        "# source: t\nalpha_deg,C_l,C_d,C_m\n10,0.1,1.0,0.0\n20,0.1,1.0,0.0\n500,0.1,1.0,0.0\n";
    match CoefficientTable::from_csv_str(csv, "t.csv") {
        Err(AeroError::AngleOutOfRange { line, column, .. }) => {
            assert_eq!(line, 5);
            assert_eq!(column, "alpha");
        }
        other => panic!("{other:?}"),
    }
    // degrees given in a radian column are caught the same way
    let rad =
        "# source: t\nalpha_rad,C_l,C_d,C_m\n10,0.1,1.0,0.0\n20,0.1,1.0,0.0\n30,0.1,1.0,0.0\n";
    assert!(matches!(
        CoefficientTable::from_csv_str(rad, "t.csv"),
        Err(AeroError::AngleOutOfRange { .. })
    ));
    let phi0 = "# source: t\nU_mps,phi0_deg\n8,50\n10,400\n12,58\n";
    let err = Phi0Table::from_csv_str(phi0, "p.csv").unwrap_err();
    assert!(err.to_string().contains("p.csv, line 4"), "{err}");
}
