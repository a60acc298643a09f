//! A closed body contour at equal aspect (Fig. 17): the contour joined back to its first point,
//! the circle of the plain cable's radius dashed for reference, and named points (the rivulet's
//! crest, the map's pole, the zeros of its derivative) marked and keyed below the plot.

use plotters::coord::Shift;
use plotters::element::DashedPathElement;
use plotters::prelude::*;

use super::axes::{CAPTION, MARGIN, X_LABEL_AREA, Y_LABEL_AREA, linear_chart};
use super::key::{self, Entry, Swatch};
use super::style::COLOURS;
use super::{axis_label, drawing};

/// What a shape plot draws.
pub(super) struct ShapePlot<'a> {
    /// The x and y columns.
    pub names: (&'a str, &'a str),
    /// The contour's x and y, in order round the body.
    pub contour: &'a [Vec<f64>],
    /// The named points: their names, x and y.
    pub points: Option<(&'a [String], &'a [Vec<f64>])>,
}

/// The style of a named point: its colour, and how the key names it.
fn point_style(name: &str) -> (RGBColor, String) {
    match name {
        "rivulet" => (COLOURS[2], "rivulet crest".to_owned()),
        "pole" => (COLOURS[1], "pole of the map".to_owned()),
        "zero_of_derivative" => (COLOURS[3], "zeros of the map's derivative".to_owned()),
        other => (BLACK, other.replace('_', " ")),
    }
}

/// Draw `plot` titled `title` in `root`.
pub(super) fn draw_shape<DB: DrawingBackend>(
    root: &DrawingArea<DB, Shift>,
    plot: &ShapePlot<'_>,
    title: &str,
) -> Result<(), String>
where
    DB::ErrorType: 'static,
{
    let (x, y) = plot.names;
    let mut outline: Vec<(f64, f64)> = plot.contour[0]
        .iter()
        .zip(&plot.contour[1])
        .filter(|(a, b)| a.is_finite() && b.is_finite())
        .map(|(a, b)| (*a, *b))
        .collect();
    let Some(&first) = outline.first() else {
        return Err("no contour points".to_owned());
    };
    // closed: back to the first point
    if outline.last() != Some(&first) {
        outline.push(first);
    }
    // the reference circle: the median distance from the origin, the plain cable's radius
    // wherever the rivulet does not raise the contour
    let mut distances: Vec<f64> = outline.iter().map(|(a, b)| a.hypot(*b)).collect();
    distances.sort_by(f64::total_cmp);
    let radius = distances[distances.len() / 2];
    let circle: Vec<(f64, f64)> = (0..=360)
        .map(|k| f64::from(k).to_radians())
        .map(|t| (radius * t.cos(), radius * t.sin()))
        .collect();

    let mut entries = vec![
        Entry {
            swatch: Swatch::Line {
                colour: COLOURS[0],
                width: 2,
                dashed: false,
            },
            label: "the mapped contour f(C)".to_owned(),
        },
        Entry {
            swatch: Swatch::Line {
                colour: RGBColor(120, 120, 120),
                width: 1,
                dashed: true,
            },
            label: {
                // in the axes' unit, to four decimals (the radius is read off the contour)
                let unit = axis_label(x)
                    .rsplit_once(" (")
                    .map(|(_, u)| format!(" {}", u.trim_end_matches(')')))
                    .unwrap_or_default();
                format!("the plain cable, |z| = {radius:.4}{unit}")
            },
        },
        Entry {
            swatch: Swatch::Line {
                colour: BLACK,
                width: 2,
                dashed: false,
            },
            label: "wind direction (arrow, along +x)".to_owned(),
        },
    ];
    let mut named: Vec<(RGBColor, (f64, f64))> = Vec::new();
    if let Some((names, xy)) = plot.points {
        for (k, name) in names.iter().enumerate() {
            let (colour, label) = point_style(name);
            named.push((colour, (xy[0][k], xy[1][k])));
            if !entries.iter().any(|e| e.label == label) {
                entries.push(Entry {
                    swatch: Swatch::Dot(colour),
                    label,
                });
            }
        }
    }

    // equal aspect: the data ranges in the proportion of the plotting area's pixels
    let (width, height) = root.dim_in_pixel();
    // (the chart's own margin, label areas and caption, as linear_chart lays them out)
    let key_height = key::height(&entries, width - Y_LABEL_AREA - MARGIN);
    let plot_w = f64::from(width - 2 * MARGIN - Y_LABEL_AREA);
    let plot_h = f64::from(height - key_height - CAPTION - 2 * MARGIN - X_LABEL_AREA);
    let all = outline.iter().chain(named.iter().map(|(_, p)| p));
    let (mut x0, mut x1, mut y0, mut y1) = (
        f64::INFINITY,
        f64::NEG_INFINITY,
        f64::INFINITY,
        f64::NEG_INFINITY,
    );
    for (a, b) in all {
        (x0, x1, y0, y1) = (x0.min(*a), x1.max(*a), y0.min(*b), y1.max(*b));
    }
    let (cx, cy) = ((x0 + x1) / 2.0, (y0 + y1) / 2.0);
    let per_pixel = ((x1 - x0) / plot_w).max((y1 - y0) / plot_h) * 1.08;
    let (hx, hy) = (per_pixel * plot_w / 2.0, per_pixel * plot_h / 2.0);

    let (chart_area, key_area) = root.split_vertically(height - key_height);
    let ranges = ((cx - hx, cx + hx), (cy - hy, cy + hy));
    let mut chart = linear_chart(&chart_area, title, ranges, (axis_label(x), axis_label(y)))?;
    chart
        .draw_series(std::iter::once(DashedPathElement::new(
            circle,
            5,
            4,
            RGBColor(120, 120, 120).stroke_width(1),
        )))
        .map_err(drawing)?;
    chart
        .draw_series(std::iter::once(PathElement::new(
            outline,
            COLOURS[0].stroke_width(2),
        )))
        .map_err(drawing)?;
    chart
        .draw_series(
            named
                .iter()
                .map(|(colour, p)| Circle::new(*p, 5, colour.filled())),
        )
        .map_err(drawing)?;
    // the wind, along +x, in the space left of the body
    let (left, gap) = (cx - hx, x0 - (cx - hx));
    let (tail, head) = ((left + 0.15 * gap, cy), (x0 - 0.15 * gap, cy));
    let barb = 0.25 * (head.0 - tail.0).min(0.1 * hy);
    chart
        .draw_series([
            PathElement::new(vec![tail, head], BLACK.stroke_width(2)),
            PathElement::new(
                vec![
                    (head.0 - barb, cy + 0.6 * barb),
                    head,
                    (head.0 - barb, cy - 0.6 * barb),
                ],
                BLACK.stroke_width(2),
            ),
        ])
        .map_err(drawing)?;
    key::draw(&key_area, &entries, Y_LABEL_AREA as i32)
}
