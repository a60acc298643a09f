//! A clipped y axis marks every point beyond its frame on the edge the line left by.
#![allow(clippy::unwrap_used, clippy::expect_used)]

use stay_cable_plot::{CsvSchema, Spec, YScale, lines, render};

const DATA: CsvSchema = CsvSchema {
    file: "spike.csv",
    columns: &["U_mps", "Lambda"],
};
const PLOT: Spec =
    lines(DATA, "U_mps", &["Lambda"], "spike").with_y_scale(YScale::Clipped { lo: -1.0, hi: 1.0 });

/// The SVG of the plot of `rows`, and its count of three-point open paths (the chevrons).
fn chevrons(name: &str, rows: &str) -> usize {
    let folder = std::env::temp_dir().join(format!(
        "stay-cable-plot-clipped-{name}-{}",
        std::process::id()
    ));
    std::fs::create_dir_all(&folder).unwrap();
    std::fs::write(folder.join("spike.csv"), format!("U_mps,Lambda\n{rows}")).unwrap();
    let files = render(&folder, &PLOT, "A spike").unwrap();
    std::fs::remove_dir_all(&folder).unwrap();
    let svg = String::from_utf8_lossy(&files[0].bytes).into_owned();
    svg.split("<polyline")
        .skip(1)
        .filter(|element| {
            let points = element.split("points=\"").nth(1).unwrap_or("");
            let points = points.split('"').next().unwrap_or("");
            points.split_whitespace().count() == 3
        })
        .count()
}

#[test]
fn each_point_beyond_a_clipped_frame_gets_a_chevron_on_its_edge() {
    let inside: String = (0..40)
        .map(|i| format!("{i},{:.2}\n", 0.01 * f64::from(i) - 0.2))
        .collect();
    let base = chevrons("inside", &inside);
    // two points above and one below the frame
    let spiked = inside
        .replace("10,-0.10\n", "10,5\n")
        .replace("11,-0.09\n", "11,30\n");
    let spiked = spiked.replace("30,0.10\n", "30,-4\n");
    assert_eq!(chevrons("spiked", &spiked), base + 3);
}
