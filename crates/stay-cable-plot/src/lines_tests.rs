//! Tests of the line plots' labels, groups and runs.
#[test]
fn a_group_column_splits_the_rows_by_value_in_order_of_appearance() {
    let g: Vec<String> = ["3e1", "3e1", "plain cylinder", "3.5e1", "plain cylinder"]
        .map(String::from)
        .to_vec();
    let groups = super::group_members(Some(&g), 5);
    assert_eq!(
        groups,
        vec![
            (Some("3e1"), vec![0, 1]),
            (Some("plain cylinder"), vec![2, 4]),
            (Some("3.5e1"), vec![3])
        ]
    );
    assert_eq!(super::group_members(None, 3), vec![(None, vec![0, 1, 2])]);
    assert_eq!(super::group_value("3.0000000000e1"), "30");
    assert_eq!(super::group_value("rivulet at 40 deg"), "rivulet at 40 deg");
    assert_eq!(
        super::group_label("phi_star_deg", "3.0000000000e1"),
        "phi* = 30 deg"
    );
    assert_eq!(
        super::group_label("body", "plain cylinder"),
        "body = plain cylinder"
    );
    // the group alone where the one quantity is named on the y axis
    let label =
        |on_axis| super::series_label("C_m", Some("mode"), (Some("1"), None), (false, on_axis));
    assert_eq!(
        (label(true).as_str(), label(false).as_str()),
        ("mode = 1", "C_m, mode = 1")
    );
}

#[test]
fn a_long_log_axis_labels_one_two_and_five_only() {
    assert!(
        [1e-3, 0.002, 0.05, 0.1, 1.0, 2.0, 50.0, 0.05].map(super::is_one_two_or_five) == [true; 8]
    );
    assert!(
        [0.03, 0.06, 0.07, 0.08, 0.09, 3.0, 400.0].map(super::is_one_two_or_five) == [false; 7]
    );
}

#[test]
fn separate_series_and_gaps_are_not_joined() {
    let x = [1.0, 2.0, 3.0, 1.0, 2.0, f64::NAN, 3.0];
    let y = [0.0; 7];
    let xs = |increasing| -> Vec<Vec<f64>> {
        super::runs(&x, &y, increasing)
            .iter()
            .map(|r| r.iter().map(|p| p.0).collect())
            .collect()
    };
    assert_eq!(
        xs(true),
        vec![vec![1.0, 2.0, 3.0], vec![1.0, 2.0], vec![3.0]]
    );
    // a trajectory keeps its recorded order, and ends only at a gap
    assert_eq!(xs(false), vec![vec![1.0, 2.0, 3.0, 1.0, 2.0], vec![3.0]]);
}
