//! Interval columns: the 95 % half-widths of a computed or measured table are read, kept, written
//! and validated (all three or none, finite, not negative).
#![allow(clippy::unwrap_used, clippy::expect_used, clippy::panic)]

use aero_data::{AeroError, AngleUnit, CoefficientTable};

const WITH: &str = "# source: unit test\n\
                    alpha_deg,C_l,C_d,C_m,C_l_ci95,C_d_ci95,C_m_ci95\n\
                    10,0.1,1.0,-0.01,0.02,0.03,0.001\n20,0.2,1.1,0.0,0.02,0.04,0.002\n\
                    30,0.25,1.2,0.01,0.01,0.05,0.003\n";

#[test]
fn intervals_are_read_and_survive_csv_and_json_round_trips() {
    let t = CoefficientTable::from_csv_str(WITH, "with.csv").unwrap();
    let ci = t.intervals().unwrap();
    assert_eq!(ci.drag, vec![0.03, 0.04, 0.05]);
    assert_eq!(ci.moment, vec![0.001, 0.002, 0.003]);
    let csv = CoefficientTable::from_csv_str(&t.to_csv_string(AngleUnit::Deg), "x.csv").unwrap();
    assert_eq!(csv.intervals(), t.intervals());
    let json =
        CoefficientTable::from_json_str(&t.to_json_string(AngleUnit::Rad), "x.json").unwrap();
    assert_eq!(json.intervals(), t.intervals());
}

#[test]
fn a_table_without_intervals_writes_none() {
    let plain = WITH.replace(",C_l_ci95,C_d_ci95,C_m_ci95", "").replace(
        "\n10,0.1,1.0,-0.01,0.02,0.03,0.001\n20,0.2,1.1,0.0,0.02,0.04,0.002\n30,0.25,1.2,0.01,0.01,0.05,0.003\n",
        "\n10,0.1,1.0,-0.01\n20,0.2,1.1,0.0\n30,0.25,1.2,0.01\n",
    );
    let t = CoefficientTable::from_csv_str(&plain, "plain.csv").unwrap();
    assert!(t.intervals().is_none());
    assert!(!t.to_csv_string(AngleUnit::Deg).contains("ci95"));
    assert!(!t.to_json_string(AngleUnit::Deg).contains("ci95"));
}

#[test]
fn some_interval_columns_without_the_others_are_refused() {
    let partial = "# source: t\nalpha_deg,C_l,C_d,C_m,C_l_ci95,C_m_ci95\n\
                   10,0.1,1.0,-0.01,0.02,0.001\n20,0.2,1.1,0.0,0.02,0.002\n30,0.25,1.2,0.01,0.01,0.003\n";
    match CoefficientTable::from_csv_str(partial, "partial.csv") {
        Err(AeroError::MissingColumn { column, .. }) => assert_eq!(column, "C_d_ci95"),
        other => panic!("{other:?}"),
    }
}

#[test]
fn negative_or_non_finite_intervals_are_refused_with_their_line() {
    let negative = WITH.replace("0.04,0.002", "-0.04,0.002");
    match CoefficientTable::from_csv_str(&negative, "neg.csv") {
        Err(AeroError::NegativeInterval {
            line,
            column,
            value,
            ..
        }) => {
            assert_eq!((line, column.as_str()), (4, "C_d_ci95"));
            assert!((value + 0.04).abs() < 1e-15);
        }
        other => panic!("{other:?}"),
    }
    let infinite = WITH.replace("0.003\n", "inf\n");
    match CoefficientTable::from_csv_str(&infinite, "inf.csv") {
        Err(AeroError::NonFinite { line, column, .. }) => {
            assert_eq!((line, column.as_str()), (5, "C_m_ci95"));
        }
        other => panic!("{other:?}"),
    }
}
