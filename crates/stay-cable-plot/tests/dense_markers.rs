//! A grouped series is told by its markers: at each point of a short one, along a long one (a
//! history) at about 40, so that its line shows.
#![allow(clippy::unwrap_used, clippy::expect_used)]

use stay_cable_plot::{CsvSchema, Spec, lines, render};

const DATA: CsvSchema = CsvSchema {
    file: "history.csv",
    columns: &["motion", "time_s", "Y_mm"],
};
const PLOT: Spec = lines(DATA, "time_s", &["Y_mm"], "history").grouped_by("motion");

/// The number of circles (group one's markers) in the SVG of one group of `points` points
/// beside a second group.
fn circles(points: usize) -> usize {
    let folder = std::env::temp_dir().join(format!(
        "stay-cable-plot-dense-{points}-{}",
        std::process::id()
    ));
    std::fs::create_dir_all(&folder).unwrap();
    let mut rows = String::from("motion,time_s,Y_mm\n");
    for group in ["film", "held"] {
        for i in 0..points {
            let t = i as f64 / points as f64;
            rows.push_str(&format!("{group},{t},{}\n", (20.0 * t).sin()));
        }
    }
    std::fs::write(folder.join("history.csv"), rows).unwrap();
    let files = render(&folder, &PLOT, "A history").unwrap();
    std::fs::remove_dir_all(&folder).unwrap();
    String::from_utf8_lossy(&files[0].bytes)
        .matches("<circle")
        .count()
}

#[test]
fn a_short_grouped_series_has_a_marker_at_each_point_and_a_long_one_along_it() {
    assert!(circles(150) >= 150, "{}", circles(150));
    let long = circles(3000);
    assert!((30..=50).contains(&long), "{long} circles on 3000 points");
}
