//! Every plot of the quick run, read back from its SVG and its PNG: no data point drawn outside
//! the plotting areas, a colour bar beside every map, every line of a key drawn, no raw CSV
//! column name left in any text, no tick label in exponent form but powers of ten, no two plots
//! drawing the same, no legend over a data line or marked frequency, and Fig. 17's contour
//! closed.
//!
//! The facts come from the SVG that plotters writes: an axis is a black polyline of width 1
//! (the frame is the leftmost vertical one and the longest horizontal one), data and contours
//! are the other polylines and the circles, map cells and colour-bar steps are filled rects. The
//! PNG, drawn by another backend with the same layout, must have no pixel of a series colour
//! outside that frame (wide bitmap lines can throw spikes; plotters issue 549).
#![allow(clippy::unwrap_used, clippy::expect_used, clippy::panic)]

mod common;

use std::path::Path;

/// The value of attribute `name` in the element `tag`.
fn attr<'a>(tag: &'a str, name: &str) -> Option<&'a str> {
    let key = format!(" {name}=\"");
    let start = tag.find(&key)? + key.len();
    let len = tag[start..].find('"')?;
    Some(&tag[start..start + len])
}

fn number(tag: &str, name: &str) -> f64 {
    attr(tag, name)
        .and_then(|v| v.parse().ok())
        .unwrap_or_else(|| panic!("no number {name} in {tag}"))
}

/// The elements `<kind .../>` of an SVG document, as their text.
fn elements<'a>(svg: &'a str, kind: &str) -> Vec<&'a str> {
    let open = format!("<{kind} ");
    svg.match_indices(&open)
        .map(|(i, _)| {
            let end = svg[i..].find('>').unwrap();
            &svg[i..=i + end]
        })
        .collect()
}

fn points(polyline: &str) -> Vec<(f64, f64)> {
    attr(polyline, "points")
        .unwrap()
        .split_whitespace()
        .map(|p| {
            let (x, y) = p.split_once(',').unwrap();
            (x.parse().unwrap(), y.parse().unwrap())
        })
        .collect()
}

/// An axis or a tick: black, one pixel wide.
fn is_axis(polyline: &str) -> bool {
    attr(polyline, "stroke") == Some("#000000") && attr(polyline, "stroke-width") == Some("1")
}

/// A plotting area (x0, x1, y0, y1) in pixels.
type Area = (f64, f64, f64, f64);

/// The plotting areas: each x axis (a horizontal axis line over 100 pixels) with the y axis that
/// starts at its left end (a panel figure has several).
fn plotting_areas(svg: &str) -> Vec<Area> {
    let axes: Vec<Vec<(f64, f64)>> = elements(svg, "polyline")
        .into_iter()
        .filter(|p| is_axis(p))
        .map(points)
        .filter(|p| p.len() == 2)
        .collect();
    let mut areas = Vec::new();
    for x_axis in axes
        .iter()
        .filter(|p| (p[0].1 - p[1].1).abs() < 0.5 && (p[1].0 - p[0].0).abs() > 100.0)
    {
        let (x0, x1) = (x_axis[0].0.min(x_axis[1].0), x_axis[0].0.max(x_axis[1].0));
        let y = x_axis[0].1;
        let y_axis = axes.iter().find(|p| {
            (p[0].0 - p[1].0).abs() < 0.5
                && (p[0].0 - x0).abs() < 1.5
                && (p[1].1 - p[0].1).abs() > 100.0
                && (p[0].1.max(p[1].1) - y).abs() < 1.5
        });
        if let Some(y_axis) = y_axis {
            areas.push((x0, x1, y_axis[0].1.min(y_axis[1].1), y));
        }
    }
    assert!(!areas.is_empty(), "no plotting area");
    areas
}

/// Whether `p` lies in `area` with `slack` pixels to spare.
fn within((x, y): (f64, f64), (x0, x1, y0, y1): Area, slack: f64) -> bool {
    x >= x0 - slack && x <= x1 + slack && y >= y0 - slack && y <= y1 + slack
}

/// The top of the key strip below the plots (below the lowest x axis and its labels): what is
/// drawn there is a key's sample, not data.
fn key_top(areas: &[Area]) -> f64 {
    areas.iter().map(|a| a.3).fold(0.0, f64::max) + 44.0
}

/// The maps of the quick run (a colour scale with its bar).
const MAPS: &[&str] = &[
    "fig5",
    "fig6_delta",
    "fig14",
    "fig15_delta",
    "fig19",
    "map_rc0mm",
    "prob_map_rc",
    "prob_map_phi0",
    "film_rain_map_mass",
    "film_rain_map_angle",
];

/// The contour figures: lines over the grid, cells shaded only where there is no value.
const CONTOUR_FIGURES: &[&str] = &["fig6", "fig15"];

/// Filled rects drawn inside the area (map cells) and right of it (colour-bar steps).
fn filled_rects(svg: &str, area: Area) -> (usize, Vec<String>) {
    let mut cells = 0;
    let mut bar = Vec::new();
    for r in elements(svg, "rect") {
        let fill = attr(r, "fill").unwrap_or("none");
        if fill == "none" || attr(r, "opacity") != Some("1") || fill == "#FFFFFF" {
            continue;
        }
        let x = number(r, "x");
        if x >= area.0 && x < area.1 {
            cells += 1;
        } else if x > area.1 {
            bar.push(fill.to_owned());
        }
    }
    (cells, bar)
}

/// The colours of series, curves and markers: the report's palette, its lighter shades (a second
/// quantity of one model) and the phi0 curve's orange.
fn series_colours() -> Vec<[u8; 3]> {
    let palette = [
        [31, 119, 180],
        [214, 39, 40],
        [44, 160, 44],
        [148, 103, 189],
    ];
    let lighter = |c: [u8; 3]| c.map(|v| ((u16::from(v) + 255) / 2) as u8);
    palette
        .into_iter()
        .chain(palette.map(lighter))
        .chain([[255, 140, 0]])
        .collect()
}

/// The pixels of a series colour outside the frame of the PNG beside `svg` (two pixels of slack
/// for the backends' rounding), and the PNG's size.
fn stray_pixels(svg: &Path, areas: &[Area]) -> (usize, (u32, u32)) {
    let file = std::fs::File::open(svg.with_extension("png")).unwrap();
    let mut reader = png::Decoder::new(file).read_info().unwrap();
    let mut buffer = vec![0; reader.output_buffer_size()];
    let info = reader.next_frame(&mut buffer).unwrap();
    let channels = match info.color_type {
        png::ColorType::Rgb => 3,
        png::ColorType::Rgba => 4,
        other => panic!("{}: colour type {other:?}", svg.display()),
    };
    let colours = series_colours();
    let key = key_top(areas);
    let mut stray = 0;
    for (i, pixel) in buffer[..info.buffer_size()].chunks(channels).enumerate() {
        let (x, y) = (
            (i as u32 % info.width) as f64,
            (i as u32 / info.width) as f64,
        );
        let outside = y < key && !areas.iter().any(|a| within((x, y), *a, 2.0));
        if outside && colours.iter().any(|c| pixel[..3] == c[..]) {
            stray += 1;
        }
    }
    (stray, (info.width, info.height))
}

/// Whether a tick or key text is a number in exponent form other than a power of ten ("1e-3"
/// labels a logarithmic axis; "4.17e-2" or "1.00e0" should be a plain decimal).
fn needless_exponent(text: &str) -> bool {
    let Some((mantissa, exponent)) = text.split_once('e') else {
        return false;
    };
    mantissa.parse::<f64>().is_ok() && exponent.parse::<i32>().is_ok() && mantissa != "1"
}

/// The text of each `<text>` element.
fn texts(svg: &str) -> Vec<&str> {
    svg.match_indices("<text ")
        .filter_map(|(i, _)| {
            let open = svg[i..].find('>')? + i + 1;
            let close = svg[open..].find("</text>")? + open;
            Some(svg[open..close].trim())
        })
        .collect()
}

/// The SVG without its texts: what a plot draws, whatever it is called.
fn drawing_only(svg: &str) -> String {
    let mut out = String::with_capacity(svg.len());
    let mut rest = svg;
    while let Some(i) = rest.find("<text ") {
        out.push_str(&rest[..i]);
        rest = rest[i..]
            .find("</text>")
            .map_or("", |j| &rest[i + j + "</text>".len()..]);
    }
    out.push_str(rest);
    out
}

fn check(path: &Path, problems: &mut Vec<String>) {
    let name = path.file_stem().unwrap().to_str().unwrap().to_owned();
    let svg = std::fs::read_to_string(path).unwrap();
    let areas = plotting_areas(&svg);
    let key = key_top(&areas);
    // one pixel for rounding and the stroke
    let inside = |p: (f64, f64)| areas.iter().any(|a| within(p, *a, 1.0));
    let mut data_points = 0;
    let mut data_strokes = Vec::new();
    let mut key_strokes = Vec::new();
    for p in elements(&svg, "polyline")
        .into_iter()
        .filter(|p| !is_axis(p))
    {
        let line = points(p);
        let stroke = attr(p, "stroke").unwrap_or("none").to_owned();
        if line.iter().all(|q| q.1 > key) {
            key_strokes.push(stroke);
            continue;
        }
        data_strokes.push(stroke);
        for point in line {
            data_points += 1;
            if !inside(point) {
                problems.push(format!(
                    "{name}: polyline point {point:?} outside {areas:?}"
                ));
                break;
            }
        }
    }
    // every line of the key is drawn in the plot
    for stroke in &key_strokes {
        if !data_strokes.contains(stroke) {
            problems.push(format!("{name}: the key's line {stroke} is not drawn"));
        }
    }
    for c in elements(&svg, "circle") {
        let centre = (number(c, "cx"), number(c, "cy"));
        let r = number(c, "r");
        let (a, b) = ((centre.0 - r, centre.1 - r), (centre.0 + r, centre.1 + r));
        if !inside(a) || !inside(b) {
            problems.push(format!(
                "{name}: circle at {centre:?} crosses the frame {areas:?}"
            ));
        }
    }
    let (cells, bar) = filled_rects(&svg, areas[0]);
    let is_map = MAPS.contains(&name.as_str());
    if is_map {
        let mut shades = bar.clone();
        shades.sort();
        shades.dedup();
        if bar.len() < 50 || shades.len() < 10 {
            problems.push(format!(
                "{name}: a map without a colour bar ({} steps, {} shades)",
                bar.len(),
                shades.len()
            ));
        }
        if cells == 0 {
            problems.push(format!("{name}: a map without cells"));
        }
    } else if CONTOUR_FIGURES.contains(&name.as_str()) {
        if data_strokes.len() < 3 {
            problems.push(format!(
                "{name}: a contour figure with {} lines",
                data_strokes.len()
            ));
        }
    } else {
        if cells > 20 {
            problems.push(format!(
                "{name}: {cells} filled cells, but not listed as a map"
            ));
        }
        if data_points == 0 && elements(&svg, "circle").is_empty() {
            problems.push(format!("{name}: nothing plotted"));
        }
    }
    let (stray, size) = stray_pixels(path, &areas);
    if stray > 0 {
        problems.push(format!(
            "{name}.png: {stray} pixels of a series colour outside the frame"
        ));
    }
    let panels = areas.len() > 1;
    if !panels && size != (900, 560) {
        problems.push(format!("{name}.png: {size:?} pixels"));
    }
    for raw in [
        "_minus_", "_mps", "_deg", "_rad", "_Hz", "_N_per_m", "_ci95",
    ] {
        if svg.contains(raw) {
            problems.push(format!("{name}: raw column name ({raw}) in a text"));
        }
    }
    let covered = covered_by_legends(&svg);
    if let Some(first) = covered.first() {
        problems.push(format!(
            "{name}: a legend covers {} sampled points of the data, the first at {first:?}",
            covered.len()
        ));
    }
    for text in texts(&svg) {
        if needless_exponent(text) {
            problems.push(format!("{name}: the label {text:?} in exponent form"));
        }
    }
}

/// The legend boxes of a plot (plotters draws them as white rects at opacity 0.85), in pixels.
fn legend_boxes(svg: &str) -> Vec<Area> {
    elements(svg, "rect")
        .into_iter()
        .filter(|r| attr(r, "opacity") == Some("0.85") && attr(r, "fill") == Some("#FFFFFF"))
        .map(|r| {
            let (x, y) = (number(r, "x"), number(r, "y"));
            (x, x + number(r, "width"), y, y + number(r, "height"))
        })
        .collect()
}

/// The points of a data line or guide that a legend box covers: the line sampled every 2
/// pixels, against the box shrunk by 2 pixels for the stroke (a legend's own sample lines, wholly
/// inside their box, are not data).
fn covered_by_legends(svg: &str) -> Vec<(f64, f64)> {
    let boxes = legend_boxes(svg);
    let inside = |p: (f64, f64), b: Area, margin: f64| {
        p.0 > b.0 + margin && p.0 < b.1 - margin && p.1 > b.2 + margin && p.1 < b.3 - margin
    };
    let mut covered = Vec::new();
    for line in elements(svg, "polyline")
        .into_iter()
        .filter(|p| !is_axis(p))
        .map(points)
    {
        if line
            .iter()
            .all(|p| boxes.iter().any(|b| inside(*p, *b, -1.0)))
        {
            continue;
        }
        for pair in line.windows(2) {
            let ((x0, y0), (x1, y1)) = (pair[0], pair[1]);
            let n = ((x1 - x0).hypot(y1 - y0) / 2.0).ceil().max(1.0) as usize;
            for k in 0..=n {
                let t = k as f64 / n as f64;
                let p = (x0 + t * (x1 - x0), y0 + t * (y1 - y0));
                if boxes.iter().any(|b| inside(p, *b, 2.0)) {
                    covered.push(p);
                }
            }
        }
    }
    covered
}

/// Fig. 17's contour is closed: its longest line (the mapped contour) ends where it starts.
fn check_closed_contour(path: &Path, problems: &mut Vec<String>) {
    let svg = std::fs::read_to_string(path).unwrap();
    let longest = elements(&svg, "polyline")
        .into_iter()
        .filter(|p| !is_axis(p))
        .map(points)
        .max_by_key(Vec::len)
        .unwrap_or_default();
    let (first, last) = (longest.first(), longest.last());
    match (first, last) {
        (Some(a), Some(b)) if longest.len() > 50 && (a.0 - b.0).hypot(a.1 - b.1) < 0.5 => {}
        _ => problems.push(format!(
            "fig17: the contour ({} points) is not closed: {first:?} to {last:?}",
            longest.len()
        )),
    }
}

#[test]
fn every_plot_of_the_quick_run_stays_in_its_frame_and_every_map_has_a_colour_bar() {
    // PLOTS_DIR=DIR checks the plots of another run (a full one) instead of a fresh quick run
    let given = std::env::var_os("PLOTS_DIR").map(std::path::PathBuf::from);
    let out = match &given {
        Some(dir) => dir.clone(),
        None => {
            let out = common::scratch("plots", "svg");
            let run = common::stay_cable_command(&[
                "reproduce",
                "--quick",
                "--out",
                out.to_str().unwrap(),
            ]);
            assert!(
                run.status.success(),
                "{}",
                String::from_utf8_lossy(&run.stderr)
            );
            out
        }
    };
    let mut svgs: Vec<_> = std::fs::read_dir(&out)
        .unwrap()
        .map(|e| e.unwrap().path())
        .filter(|p| p.extension().is_some_and(|e| e == "svg"))
        .collect();
    svgs.sort();
    let mut problems = Vec::new();
    for svg in &svgs {
        check(svg, &mut problems);
    }
    // no two plots draw the same (the texts aside)
    let drawings: Vec<String> = svgs
        .iter()
        .map(|p| drawing_only(&std::fs::read_to_string(p).unwrap()))
        .collect();
    for (i, a) in drawings.iter().enumerate() {
        for (j, b) in drawings.iter().enumerate().skip(i + 1) {
            if a == b {
                problems.push(format!(
                    "{} and {} draw the same",
                    svgs[i].display(),
                    svgs[j].display()
                ));
            }
        }
    }
    check_closed_contour(&out.join("fig17.svg"), &mut problems);
    let names: Vec<String> = svgs
        .iter()
        .map(|p| p.file_stem().unwrap().to_string_lossy().into_owned())
        .collect();
    for map in MAPS {
        assert!(names.iter().any(|n| n == map), "map {map} not drawn");
    }
    for plot in [
        "fig6",
        "fig7",
        "fig8",
        "fig17",
        "fig24_phase",
        "fig24_spectra",
        "fig23",
        "fig3",
        "conv_time_step_C_d",
        "conv_rules_C_d",
    ] {
        assert!(names.iter().any(|n| n == plot), "{plot} not drawn");
    }
    assert!(svgs.len() >= 35, "{} plots", svgs.len());
    // the legend check has legends to check
    let with_legends = svgs
        .iter()
        .filter(|p| !legend_boxes(&std::fs::read_to_string(p).unwrap()).is_empty())
        .count();
    assert!(with_legends >= 20, "{with_legends} plots with a legend");
    assert!(problems.is_empty(), "{}", problems.join("\n"));
    if given.is_none() {
        let _ = std::fs::remove_dir_all(&out);
    }
}
