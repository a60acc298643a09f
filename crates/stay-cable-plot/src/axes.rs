//! Axes of the line plots: ranges with margins, linear and logarithmic y axes (six decades for
//! spectra; for magnitudes down to a tenth of the record's quiet end), tick labels, axis titles
//! that name each quantity once, legend names with the model in words, and the legend box.

use plotters::coord::Shift;
use plotters::coord::ranged1d::{AsRangedCoord, ValueFormatter};
use plotters::coord::types::RangedCoordf64;
use plotters::prelude::*;

use super::{axis_label, drawing};

/// The smallest and largest finite values (a unit band around one value, (0, 1) without any).
pub(super) fn range(values: impl Iterator<Item = f64>) -> (f64, f64) {
    let (lo, hi) = values
        .filter(|v| v.is_finite())
        .fold((f64::INFINITY, f64::NEG_INFINITY), |(a, b), v| {
            (a.min(v), b.max(v))
        });
    if !lo.is_finite() {
        (0.0, 1.0)
    } else if hi - lo < 1e-12 * (1.0 + lo.abs()) {
        (lo - 0.5, hi + 0.5)
    } else {
        (lo, hi)
    }
}

/// The axis title of several columns: each quantity once, without the model the legend names
/// (`vortex: Y - Y0 (m)`, `quasi: Y - Y0 (m)` -> `Y - Y0 (m)`).
pub(super) fn common_title(columns: &[&str]) -> String {
    let mut titles: Vec<String> = Vec::new();
    for column in columns {
        let label = axis_label(column);
        let bare = label
            .split_once(": ")
            .map_or(label.as_str(), |(_, rest)| rest)
            .to_owned();
        if !titles.contains(&bare) {
            titles.push(bare);
        }
    }
    shared_quantity(&titles).unwrap_or_else(|| titles.join(", "))
}

/// Several statistics of one quantity in one unit (`phi0, 5 % quantile (deg)`, `phi0, median
/// (deg)`) titled by the quantity once (`phi0 (deg)`); `None` unless there are several titles
/// and all share the text before their first comma and the unit in parentheses at their end.
fn shared_quantity(titles: &[String]) -> Option<String> {
    if titles.len() < 2 {
        return None;
    }
    let parts = |t: &str| -> Option<(String, String)> {
        let (quantity, _) = t.split_once(", ")?;
        let unit = t.rfind(" (").map(|i| t[i..].to_owned())?;
        unit.ends_with(')').then(|| (quantity.to_owned(), unit))
    };
    let first = parts(&titles[0])?;
    titles[1..]
        .iter()
        .all(|t| parts(t).as_ref() == Some(&first))
        .then(|| format!("{}{}", first.0, first.1))
}

/// The legend's name of a column: the model in words where the column names one.
pub(super) fn series_name(column: &str) -> String {
    let label = axis_label(column);
    let model = |m: &str| match m {
        "vortex" => Some("vortex-driven"),
        "quasi" => Some("quasi-steady"),
        "linear" => Some("linearised"),
        _ => None,
    };
    match label.split_once(": ") {
        Some((m, rest)) => match model(m) {
            Some(words) => format!("{words}: {rest}"),
            None => label,
        },
        None => label,
    }
}

/// The range widened by 5 % of its span on each side, so marks at the extremes (a marker is up
/// to 5 pixels across) stand clear of the frame.
pub(super) fn padded((lo, hi): (f64, f64)) -> (f64, f64) {
    let pad = 0.05 * (hi - lo);
    (lo - pad, hi + pad)
}

/// A tick label of `v` on an axis spanning `span`: rounded far below the tick spacing, trailing
/// zeros dropped, and never "-0".
pub(super) fn tick_label(v: f64, span: f64) -> String {
    let decimals = (6.0 - span.abs().log10().floor()).clamp(0.0, 17.0) as usize;
    let text = format!("{v:.decimals$}");
    let text = if text.contains('.') {
        text.trim_end_matches('0').trim_end_matches('.')
    } else {
        &text
    };
    match text {
        "-0" => "0".to_owned(),
        t => t.to_owned(),
    }
}

/// The line charts' margin round the drawing area, and the x and y label areas, pixels.
pub(super) const MARGIN: u32 = 12;
pub(super) const X_LABEL_AREA: u32 = 40;
pub(super) const Y_LABEL_AREA: u32 = 84;
/// About the height of a 20-pixel caption with its gap, pixels.
pub(super) const CAPTION: u32 = 30;

/// A chart with linear x over `xr` and the y axis `y_axis` (a linear or a logarithmic range),
/// its mesh, axis titles and tick labels drawn.
pub(super) fn chart<'a, DB, Y>(
    root: &'a DrawingArea<DB, Shift>,
    title: &str,
    (xr, y_axis): ((f64, f64), Y),
    y_tick: &dyn Fn(&f64) -> String,
    (x_title, y_title): (String, String),
) -> Result<ChartContext<'a, DB, Cartesian2d<RangedCoordf64, Y::CoordDescType>>, String>
where
    DB: DrawingBackend + 'a,
    Y: AsRangedCoord<Value = f64>,
    Y::CoordDescType: Ranged<ValueType = f64> + ValueFormatter<f64>,
{
    let mut chart = ChartBuilder::on(root)
        .caption(title, ("sans-serif", 20))
        .margin(MARGIN)
        .x_label_area_size(X_LABEL_AREA)
        .y_label_area_size(Y_LABEL_AREA)
        .build_cartesian_2d(xr.0..xr.1, y_axis)
        .map_err(drawing)?;
    let x_tick = |v: &f64| tick_label(*v, xr.1 - xr.0);
    chart
        .configure_mesh()
        .x_desc(x_title)
        .y_desc(y_title)
        .x_label_formatter(&x_tick)
        .y_label_formatter(y_tick)
        .label_style(("sans-serif", 14))
        .draw()
        .map_err(drawing)?;
    Ok(chart)
}

/// A linear chart over `xr` x `yr`.
pub(super) fn linear_chart<'a, DB: DrawingBackend + 'a>(
    root: &'a DrawingArea<DB, Shift>,
    title: &str,
    (xr, yr): ((f64, f64), (f64, f64)),
    titles: (String, String),
) -> Result<ChartContext<'a, DB, Cartesian2d<RangedCoordf64, RangedCoordf64>>, String> {
    let y_tick = |v: &f64| tick_label(*v, yr.1 - yr.0);
    chart(root, title, (xr, yr.0..yr.1), &y_tick, titles)
}

/// The legend of a chart: its series' labels on a white, framed box at the middle right (every
/// plot uses this).
pub(crate) fn legend<'a, DB, CT>(chart: &mut ChartContext<'a, DB, CT>) -> Result<(), String>
where
    DB: DrawingBackend + 'a,
    DB::ErrorType: 'static,
    CT: CoordTranslate,
{
    legend_at(chart, SeriesLabelPosition::MiddleRight)
}

pub(super) fn legend_at<'a, DB, CT>(
    chart: &mut ChartContext<'a, DB, CT>,
    position: SeriesLabelPosition,
) -> Result<(), String>
where
    DB: DrawingBackend + 'a,
    DB::ErrorType: 'static,
    CT: CoordTranslate,
{
    chart
        .configure_series_labels()
        .position(position)
        .background_style(WHITE.mix(0.85))
        .border_style(BLACK)
        .label_font(("sans-serif", 14))
        .draw()
        .map_err(drawing)
}

/// The pixel size of the legend box of `labels`: plotters' box holds the 14-pixel text, a
/// 30-pixel sample and 10-pixel margins.
fn legend_box(labels: &[String]) -> (i32, i32) {
    // the text's width as the embedded font lays it out (as plotters sizes the box), or 0.6 of
    // the font size per character where the font cannot measure it
    let font = ("sans-serif", 14).into_font();
    let text_width = |l: &String| {
        font.box_size(l).map_or_else(
            |_| (l.chars().count() as f64 * 0.6 * 14.0) as i32,
            |(w, _)| i32::try_from(w).unwrap_or(i32::MAX / 2),
        )
    };
    let width = labels.iter().map(text_width).max().unwrap_or(0);
    (width + 50, 18 * labels.len() as i32 + 20)
}

/// The y range `yr` with room for the legend of `labels` above the data: where both upper
/// corners of the plotting area would cover a point of `points`, the top is raised just enough
/// that the box fits above the data in the corner that needs less (unless the box takes half the
/// plot). The plotting area is estimated from the drawing area's size `(width, height)` and the
/// margins of [`chart`].
pub(super) fn with_legend_room(
    (width, height): (u32, u32),
    (xr, yr): ((f64, f64), (f64, f64)),
    points: &[(f64, f64)],
    labels: &[String],
) -> (f64, f64) {
    let (w, h) = legend_box(labels);
    let (w, h) = (f64::from(w), f64::from(h));
    // the plotting area of `chart`: inside the margins, right of the y labels, below the caption
    // and above the x labels
    let (x0, x1) = (
        f64::from(MARGIN + Y_LABEL_AREA),
        f64::from(width) - f64::from(MARGIN),
    );
    let (y0, y1) = (
        f64::from(MARGIN + CAPTION),
        f64::from(height) - f64::from(MARGIN + X_LABEL_AREA),
    );
    if labels.is_empty() || x1 - x0 < w || y1 - y0 < 2.0 * h || xr.1 <= xr.0 || yr.1 <= yr.0 {
        return yr;
    }
    let column = |x: f64| x0 + (x - xr.0) / (xr.1 - xr.0) * (x1 - x0);
    // the highest point under the box's columns at the left and at the right: the box fits
    // above it if it maps at least h + 10 pixels below the frame's top
    let top_under = |left: f64| {
        points
            .iter()
            .filter(|(x, _)| (left..=left + w).contains(&column(*x)))
            .map(|p| p.1)
            .fold(f64::NEG_INFINITY, f64::max)
    };
    let room = (h + 10.0) / (y1 - y0);
    let needed = |top: f64| {
        if top.is_finite() {
            (top - room * yr.0) / (1.0 - room)
        } else {
            f64::NEG_INFINITY
        }
    };
    let hi = needed(top_under(x1 - w - 5.0)).min(needed(top_under(x0 + 5.0)));
    if hi <= yr.1 || room >= 0.5 {
        return yr;
    }
    (yr.0, hi)
}

/// The legend position, among the corners, the middles of the edges and six places a quarter and
/// three quarters of the way down the plotting area, whose box (estimated from the `labels`)
/// covers the fewest of the drawn `points`; ties go to the first in the order upper right, upper
/// left, lower right, lower left, the middles, the quarter places.
pub(super) fn emptiest_position<DB, CT>(
    chart: &ChartContext<'_, DB, CT>,
    points: &[(f64, f64)],
    labels: &[String],
) -> SeriesLabelPosition
where
    DB: DrawingBackend,
    CT: CoordTranslate<From = (f64, f64)>,
{
    use SeriesLabelPosition as P;
    let (xr, yr) = chart.plotting_area().get_pixel_range();
    let (w, h) = legend_box(labels);
    let pixels: Vec<(i32, i32)> = points
        .iter()
        .map(|p| chart.as_coord_spec().translate(p))
        .collect();
    let (left, middle, right) = (xr.start + 5, (xr.start + xr.end - w) / 2, xr.end - w - 5);
    let (top, bottom) = (yr.start + 5, yr.end - h - 5);
    let mut candidates = vec![
        (P::UpperRight, right, top),
        (P::UpperLeft, left, top),
        (P::LowerRight, right, bottom),
        (P::LowerLeft, left, bottom),
        (P::MiddleRight, right, (yr.start + yr.end - h) / 2),
        (P::UpperMiddle, middle, top),
        (P::LowerMiddle, middle, bottom),
        (P::MiddleLeft, left, (yr.start + yr.end - h) / 2),
    ];
    // then a quarter and three quarters of the way down, where data often leave a gap between
    // series (the offsets are from the plotting area's corner)
    for y0 in [top + (bottom - top) / 4, top + 3 * (bottom - top) / 4] {
        for x0 in [right, left, middle] {
            let at = P::Coordinate(x0 - xr.start, y0 - yr.start);
            candidates.push((at, x0, y0));
        }
    }
    let covered = |x0: i32, y0: i32| {
        pixels
            .iter()
            .filter(|(x, y)| *x >= x0 && *x <= x0 + w && *y >= y0 && *y <= y0 + h)
            .count()
    };
    let mut best = (P::UpperRight, usize::MAX);
    for (position, x0, y0) in candidates {
        let n = covered(x0, y0);
        if n < best.1 {
            best = (position, n);
        }
    }
    best.0
}

/// Points along a polyline: its vertices and, between two, enough more that no gap exceeds
/// a 64th of the segment (so a sparse line still counts where it crosses a legend box).
pub(super) fn along(run: &[(f64, f64)]) -> Vec<(f64, f64)> {
    if run.len() > 500 {
        return run.to_vec();
    }
    let mut points = Vec::with_capacity(run.len() * 64);
    for pair in run.windows(2) {
        let ((a, b), (c, d)) = (pair[0], pair[1]);
        for k in 0..64 {
            let t = f64::from(k) / 64.0;
            points.push((a + t * (c - a), b + t * (d - b)));
        }
    }
    points.extend(run.last());
    points
}

/// How many decades below its largest value a logarithmic axis reaches.
pub(super) const LOG_DECADES: f64 = 6.0;

/// The lower end of a magnitude axis: a tenth of the smallest, over the columns, of the column's
/// peak in its first or in its last twentieth, whichever is smaller (so a growing record shows
/// its start and a decaying one its end), and no more than 12 decades below `hi`.
pub(super) fn magnitude_floor(columns: &[Vec<f64>], hi: f64) -> f64 {
    let peak = |part: &[f64]| {
        part.iter()
            .filter(|v| v.is_finite())
            .fold(0.0f64, |m, v| m.max(*v))
    };
    let floor = columns
        .iter()
        .map(|c| {
            let n = (c.len() / 20).max(1).min(c.len());
            peak(&c[..n]).min(peak(&c[c.len() - n..]))
        })
        .filter(|p| *p > 0.0)
        .fold(f64::INFINITY, f64::min);
    let deepest = hi * 1e-12;
    if floor.is_finite() {
        (0.1 * floor).max(deepest)
    } else {
        hi * 10f64.powf(-LOG_DECADES)
    }
}

/// `X - X0 (m), phi - phi0 (rad)` -> `|X - X0| (m), |phi - phi0| (rad)`.
pub(super) fn magnitude_title(title: &str) -> String {
    title
        .split(", ")
        .map(|part| match part.rsplit_once(" (") {
            Some((name, unit)) => format!("|{name}| ({unit}"),
            None => format!("|{part}|"),
        })
        .collect::<Vec<_>>()
        .join(", ")
}

#[cfg(test)]
mod tests {
    #[test]
    fn tick_labels_are_short_and_never_negative_zero() {
        assert_eq!(super::tick_label(-1e-17, 1.2), "0");
        assert_eq!(super::tick_label(0.005, 0.045), "0.005");
        assert_eq!(super::tick_label(-0.015, 0.045), "-0.015");
        assert_eq!(super::tick_label(10.0, 60.0), "10");
        assert_eq!(super::tick_label(12_500.0, 2e4), "12500");
        assert_eq!(super::tick_label(2.5e-7, 1e-6), "0.00000025");
    }

    #[test]
    fn magnitudes_are_named_with_bars() {
        assert_eq!(
            super::magnitude_title("X - X0 (m), phi - phi0 (rad)"),
            "|X - X0| (m), |phi - phi0| (rad)"
        );
        assert_eq!(super::magnitude_title("C_l"), "|C_l|");
    }

    #[test]
    fn a_magnitude_axis_shows_the_start_of_a_growing_record_and_the_end_of_a_decaying_one() {
        let growing = vec![(0..100).map(|k| 1e-3 * 1.2f64.powi(k)).collect::<Vec<_>>()];
        let hi = 1e-3 * 1.2f64.powi(99);
        let floor = super::magnitude_floor(&growing, hi);
        assert!((floor - 1e-4 * 1.2f64.powi(4)).abs() < 1e-12, "{floor}");
        let decaying: Vec<Vec<f64>> = vec![growing[0].iter().rev().copied().collect()];
        assert!((super::magnitude_floor(&decaying, hi) - floor).abs() < 1e-15);
    }

    #[test]
    fn columns_of_one_quantity_share_an_axis_title_and_name_their_model_in_words() {
        let ys = ["vortex_Y_minus_Y0_m", "quasi_Y_minus_Y0_m"];
        assert_eq!(super::common_title(&ys), "Y - Y0 (m)");
        assert_eq!(super::common_title(&["C_l", "C_d"]), "C_l, C_d");
        let xy = [
            "vortex_X_minus_X0_m",
            "vortex_Y_minus_Y0_m",
            "quasi_X_minus_X0_m",
        ];
        assert_eq!(super::common_title(&xy), "X - X0 (m), Y - Y0 (m)");
        assert_eq!(super::series_name(ys[1]), "quasi-steady: Y - Y0 (m)");
        assert_eq!(
            super::series_name("linear_X_minus_X0_m"),
            "linearised: X - X0 (m)"
        );
        assert_eq!(super::series_name("C_m"), "C_m");
    }
}
