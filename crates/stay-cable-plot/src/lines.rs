//! Line plots: columns against one column (histories, coefficients against the angle), with 95 %
//! error bars where the file has them (the phase portraits are in `phase.rs`).
//!
//! Separate series are never joined: a line of a plot against x ends where x falls back or a
//! value is missing, and a group column (Fig. 23's phi*) splits the rows into named series. The
//! axis ranges hold every drawn point and error bar, so nothing is drawn outside the frame. A
//! logarithmic y axis (the spectra) reaches [`LOG_DECADES`] below the largest value, one of
//! magnitudes |y| (the linear histories, whose envelope then is a line of slope Lambda omega) down
//! to a tenth of the record's quiet end; smaller values end the line like missing ones.

use plotters::coord::Shift;
use plotters::element::DashedPathElement;
use plotters::prelude::*;

use super::axes::{
    LOG_DECADES, along, chart, common_title, emptiest_position, legend_at, linear_chart,
    magnitude_floor, magnitude_title, padded, range, series_name, with_legend_room,
};
use super::guides::{self, Guide, GuideKind};
use super::markers::{Marker, draw_frame_exits, draw_markers, group_dashes};
use super::style::{
    COLOURS, DENSE, GROUP_COLOURS, colour_of, model_dashes, sequential_colour, solid_line,
};
use super::{YScale, axis_label, drawing};

/// The row indices of each value of the group column, in order of first appearance (one group of
/// all rows, value `None`, without a column).
fn group_members(column: Option<&[String]>, rows: usize) -> Vec<(Option<&str>, Vec<usize>)> {
    let Some(values) = column else {
        return vec![(None, (0..rows).collect())];
    };
    let mut groups: Vec<(Option<&str>, Vec<usize>)> = Vec::new();
    for (i, v) in values.iter().enumerate() {
        match groups.iter_mut().find(|(g, _)| *g == Some(v.as_str())) {
            Some((_, members)) => members.push(i),
            None => groups.push((Some(v.as_str()), vec![i])),
        }
    }
    groups
}

/// Whether `v` (positive) is 1, 2 or 5 times a power of ten, to rounding.
fn is_one_two_or_five(v: f64) -> bool {
    let mantissa = v / 10f64.powf(v.log10().floor());
    [1.0, 2.0, 5.0, 10.0]
        .iter()
        .any(|m| (mantissa - m).abs() < 1e-6 * m)
}

/// The legend label of column `name`'s series: with the group column's value where the rows are
/// grouped (the value alone where the plot's one quantity is named on its y axis), as a
/// magnitude where the plot draws magnitudes.
fn series_label(
    name: &str,
    group: Option<&str>,
    (value, note): (Option<&str>, Option<&str>),
    (magnitudes, quantity_on_axis): (bool, bool),
) -> String {
    match (group, value) {
        (Some(g), Some(v)) => {
            let group = group_label(g, v);
            let named = if quantity_on_axis {
                group
            } else {
                format!("{}, {group}", series_name(name))
            };
            match note {
                Some(note) => format!("{named} ({note})"),
                None => named,
            }
        }
        _ if magnitudes => magnitude_title(&series_name(name)),
        _ => series_name(name),
    }
}

/// `phi* = 30 deg` for the column `phi_star_deg` and the cell `3.0000000000e1`: the column's
/// title with the value before its unit.
fn group_label(column: &str, cell: &str) -> String {
    let title = axis_label(column).replace("_star", "*");
    let value = group_value(cell);
    match title.strip_suffix(')').and_then(|t| t.rsplit_once(" (")) {
        Some((name, unit)) => format!("{name} = {value} {unit}"),
        None => format!("{title} = {value}"),
    }
}

/// A group's value for the legend: a number as the shortest decimal that reads back the same
/// (`3.0000000000e1` -> `30`), text as written.
fn group_value(cell: &str) -> String {
    cell.parse::<f64>()
        .map_or_else(|_| cell.to_owned(), |v| v.to_string())
}

/// The points (x, y) in runs, a run ending where a value is missing (not finite) and, when
/// `increasing`, where x falls back.
pub(super) fn runs(x: &[f64], y: &[f64], increasing: bool) -> Vec<Vec<(f64, f64)>> {
    let mut runs: Vec<Vec<(f64, f64)>> = vec![Vec::new()];
    for (&a, &b) in x.iter().zip(y) {
        let finite = a.is_finite() && b.is_finite();
        let falls_back = increasing
            && runs
                .last()
                .and_then(|r| r.last())
                .is_some_and(|&(prev, _)| a < prev);
        if (!finite || falls_back) && runs.last().is_some_and(|r| !r.is_empty()) {
            runs.push(Vec::new());
        }
        if let (true, Some(run)) = (finite, runs.last_mut()) {
            run.push((a, b));
        }
    }
    runs.retain(|r| !r.is_empty());
    runs
}

/// The columns `ys` of `data` (x first, then the ys) against x.
pub(super) struct LinePlot<'a> {
    pub x: &'a str,
    pub ys: &'a [&'static str],
    /// The y axis's title in place of the columns' names.
    pub y_title: Option<&'static str>,
    /// The groups' spread in x about their common x (0: none).
    pub group_offset: f64,
    /// The group column's name and cells: each value is a series of its own, drawn in order of
    /// x with a marker at each point.
    pub group: Option<(&'a str, &'a [String])>,
    /// Whether every group keeps its column's colour (the groups told apart by dashes and
    /// markers).
    pub colour_by_quantity: bool,
    /// The cells of a text column that says what each group is (Fig. 23's source: a run or the
    /// committed set), its first member's cell written after the group's value in the legend.
    pub group_notes: Option<&'a [String]>,
    /// The x column, then the y columns.
    pub data: &'a [Vec<f64>],
    /// The 95 % half-widths of each y column, where the file has them.
    pub intervals: &'a [Option<Vec<f64>>],
    /// Points drawn over the lines: x, then one column per line.
    pub overlay: Option<&'a [Vec<f64>]>,
    /// The 95 % half-widths of the overlay's points, per line, where known.
    pub overlay_intervals: &'a [Option<Vec<f64>>],
    /// The y axis: linear, logarithmic (spectra) or the magnitudes on a logarithmic axis
    /// (growing histories).
    pub y_scale: YScale,
    /// The start-up window, means and frequencies drawn with the lines.
    pub guides: &'a [Guide],
}

pub(super) fn draw_lines<DB: DrawingBackend>(
    root: &DrawingArea<DB, Shift>,
    plot: &LinePlot<'_>,
    title: &str,
) -> Result<(), String>
where
    DB::ErrorType: 'static,
{
    if plot.y_scale == YScale::LogMagnitude {
        // |y| on a logarithmic axis: x as it is, the y columns as magnitudes
        let magnitudes: Vec<Vec<f64>> = plot
            .data
            .iter()
            .enumerate()
            .map(|(k, column)| match k {
                0 => column.clone(),
                _ => column.iter().map(|v| v.abs()).collect(),
            })
            .collect();
        let of_magnitudes = LinePlot {
            data: &magnitudes,
            y_scale: YScale::Log,
            ..*plot
        };
        return draw_log_or_linear(root, &of_magnitudes, title, true);
    }
    draw_log_or_linear(root, plot, title, false)
}

/// A line plot on a linear or logarithmic y axis; `magnitudes`: its y columns are |y|.
fn draw_log_or_linear<DB: DrawingBackend>(
    root: &DrawingArea<DB, Shift>,
    plot: &LinePlot<'_>,
    title: &str,
    magnitudes: bool,
) -> Result<(), String>
where
    DB::ErrorType: 'static,
{
    let LinePlot {
        x,
        ys,
        data,
        intervals,
        overlay,
        ..
    } = *plot;
    // the ranges hold the error bars and the overlaid points too, so nothing is drawn outside
    // the frame; with points drawn as markers (overlays, grouped or sparse series) x is padded
    // like y, and the groups' spread about their x is inside it
    let marks = overlay.unwrap_or(&[]);
    let xr = range(
        data[0]
            .iter()
            .chain(marks.first().into_iter().flatten())
            .copied(),
    );
    let groups = group_members(plot.group.map(|g| g.1), data[0].len()).len();
    let spread = 0.5 * plot.group_offset * groups.saturating_sub(1) as f64;
    let xr = (xr.0 - spread, xr.1 + spread);
    let sparse = plot.group.is_none()
        && data[1..]
            .iter()
            .any(|y| y.iter().filter(|v| v.is_finite()).count() <= SPARSE);
    let xr = if marks.is_empty() && plot.group.is_none() && !sparse {
        xr
    } else {
        padded(xr)
    };
    let bar_ends = intervals
        .iter()
        .enumerate()
        .filter_map(|(k, ci)| ci.as_ref().map(|ci| (k, ci)))
        .flat_map(|(k, ci)| data[k + 1].iter().zip(ci).flat_map(|(y, c)| [y - c, y + c]));
    let marked = marks.iter().skip(1).flatten().copied();
    let mark_bar_ends = plot
        .overlay_intervals
        .iter()
        .enumerate()
        .filter_map(|(k, ci)| ci.as_ref().zip(marks.get(k + 1)))
        .flat_map(|(ci, y)| y.iter().zip(ci).flat_map(|(y, c)| [y - c, y + c]));
    // a threshold the quantity is judged against is always in the frame
    let thresholds = plot
        .guides
        .iter()
        .filter(|g| g.kind == GuideKind::Threshold)
        .map(|g| g.from);
    let ys_drawn = data[1..=ys.len()]
        .iter()
        .flatten()
        .copied()
        .chain(bar_ends)
        .chain(marked)
        .chain(mark_bar_ends)
        .chain(thresholds);
    let y_title = plot.y_title.map_or_else(|| common_title(ys), str::to_owned);
    let y_title = if magnitudes {
        magnitude_title(&y_title)
    } else {
        y_title
    };
    let titles = (axis_label(x), y_title);
    if plot.y_scale == YScale::Log {
        // LOG_DECADES below the largest positive value, with a margin of a fifth of a decade;
        // smaller values are not drawn (a line ends there)
        let hi = ys_drawn
            .filter(|v| v.is_finite() && *v > 0.0)
            .fold(f64::NAN, f64::max);
        let hi = if hi.is_finite() { hi } else { 1.0 };
        let lo = if magnitudes {
            magnitude_floor(&data[1..=ys.len()], hi)
        } else {
            hi * 10f64.powf(-LOG_DECADES)
        };
        // the frame: a fifth of a decade beyond the drawn values, raised in decades where the
        // legend needs room above the data
        let (points, labels) = legend_contents(plot, magnitudes);
        let logged: Vec<(f64, f64)> = points
            .iter()
            .filter(|p| p.1 >= lo && p.1 <= hi)
            .map(|&(x, y)| (x, y.log10()))
            .collect();
        let decades = (lo.log10() - 0.2, hi.log10() + 0.2);
        let decades = with_legend_room(root.dim_in_pixel(), (xr, decades), &logged, &labels);
        let span = (10f64.powf(decades.0), 10f64.powf(decades.1));
        let y_axis = (span.0..span.1).log_scale();
        // plain decimals where the axis spans few decades of moderate values, powers of ten
        // otherwise
        let plain = hi / lo < 1e5 && lo >= 1e-4 && hi < 1e5;
        // over more than a decade only 1, 2 and 5 times a power of ten are labelled: the axis
        // places a tick at every multiple, and 0.06 to 0.09 run into one another
        let sparse = decades.1 - decades.0 > 1.0;
        let y_tick = |v: &f64| {
            if sparse && !is_one_two_or_five(*v) {
                String::new()
            } else if plain {
                super::axes::tick_label(*v, *v)
            } else {
                format!("{v:.0e}")
            }
        };
        let mut chart = chart(root, title, (xr, y_axis), &y_tick, titles)?;
        let frame = (xr, span);
        draw_series(
            &mut chart,
            plot,
            (&|y| y >= lo && y <= hi, frame),
            magnitudes,
        )
    } else {
        let (yr, inside): ((f64, f64), (f64, f64)) = match plot.y_scale {
            YScale::Clipped { lo, hi } => (padded((lo, hi)), (lo, hi)),
            _ => (padded(range(ys_drawn)), (f64::NEG_INFINITY, f64::INFINITY)),
        };
        let (points, labels) = legend_contents(plot, magnitudes);
        let yr = with_legend_room(root.dim_in_pixel(), (xr, yr), &points, &labels);
        let mut chart = linear_chart(root, title, (xr, yr), titles)?;
        let drawable = |y: f64| y >= inside.0 && y <= inside.1;
        draw_series(&mut chart, plot, (&drawable, (xr, yr)), magnitudes)
    }
}

/// What a line plot's legend must not cover and what it names, before the chart exists: the
/// points of its lines (along them where sparse) and error bars, and one label per series and
/// guide (the labels' text as drawn only where it sets the box's width).
fn legend_contents(plot: &LinePlot<'_>, magnitudes: bool) -> (Vec<(f64, f64)>, Vec<String>) {
    let LinePlot {
        ys,
        group,
        group_notes,
        data,
        intervals,
        guides,
        ..
    } = *plot;
    let mut points = Vec::new();
    for k in 0..ys.len() {
        for run in runs(&data[0], &data[k + 1], group.is_none()) {
            points.extend(along(&run));
        }
        if let Some(Some(ci)) = intervals.get(k) {
            for ((x, y), c) in data[0].iter().zip(&data[k + 1]).zip(ci) {
                points.extend(along(&[(*x, y - c), (*x, y + c)]));
            }
        }
    }
    // nor a threshold's line
    let (x_lo, x_hi) = range(data[0].iter().copied());
    for g in guides.iter().filter(|g| g.kind == GuideKind::Threshold) {
        points.extend(along(&[(x_lo, g.from), (x_hi, g.from)]));
    }
    let groups = group_members(group.map(|g| g.1), data[0].len());
    let on_axis = plot.y_title.is_some() && ys.len() == 1;
    let mut labels: Vec<String> = ys
        .iter()
        .flat_map(|y| {
            groups.iter().map(move |(value, members)| {
                let note = group_notes.map(|n| n[members[0]].as_str());
                series_label(y, group.map(|g| g.0), (*value, note), (magnitudes, on_axis))
            })
        })
        .collect();
    labels.extend(guides.iter().map(|g| g.label.clone()));
    (points, labels)
}

/// An ungrouped series of at most this many points has a marker at each.
const SPARSE: usize = 24;
/// A grouped series of more than this many points has markers along it, not at each point.
const HISTORY_POINTS: usize = 200;
/// About this many markers along a dense grouped series.
const HISTORY_MARKERS: usize = 40;

/// A chart's frame: its x range and its y range.
type Frame = ((f64, f64), (f64, f64));

/// The lines, error bars, overlaid points, guides and legend of `plot` on `chart`, whose frame is
/// (x range, y range); a y value that fails `drawable` is left out like a missing one.
fn draw_series<'a, DB, CT>(
    chart: &mut ChartContext<'a, DB, CT>,
    plot: &LinePlot<'_>,
    (drawable, (xr, yr)): (&dyn Fn(f64) -> bool, Frame),
    magnitudes: bool,
) -> Result<(), String>
where
    DB: DrawingBackend + 'a,
    DB::ErrorType: 'static,
    CT: CoordTranslate<From = (f64, f64)>,
{
    let LinePlot {
        ys,
        group,
        group_notes,
        data,
        intervals,
        overlay,
        overlay_intervals,
        ..
    } = *plot;
    // what is drawn and named, for the legend's place
    let (mut drawn, mut labels): (Vec<(f64, f64)>, Vec<String>) = (Vec::new(), Vec::new());
    // the guides inside the frame: the start-up window under the lines, the rest over them
    let inside = |g: &&Guide| !g.kind.is_vertical_line() || (xr.0..=xr.1).contains(&g.from);
    let shown: Vec<Guide> = plot.guides.iter().filter(inside).cloned().collect();
    guides::draw_spans(chart, &shown, yr)?;
    labels.extend(
        shown
            .iter()
            .filter(|g| g.kind == GuideKind::StartUp)
            .map(|g| g.label.clone()),
    );
    let on_axis = plot.y_title.is_some() && ys.len() == 1;
    for (k, name) in ys.iter().enumerate() {
        let colour = colour_of(ys, k);
        // one line per group value (all one group without a group column), and within it one
        // per run of increasing x: separate series and gaps are never joined
        let groups = group_members(group.map(|g| g.1), data[0].len());
        // more groups than colours (film_profiles' speeds): each its own shade of one sequential
        // scale in the groups' order, all solid, so that no two series share a colour
        let sequential = groups.len() > GROUP_COLOURS.len();
        let group_count = groups.len();
        for (gi, (value, mut members)) in groups.into_iter().enumerate() {
            // one column in several series: a colour per series, the quantity is on the axis
            let by_group = ys.len() == 1 && group.is_some() && !plot.colour_by_quantity;
            let colour = match (by_group, sequential) {
                (true, true) => sequential_colour(gi, group_count),
                (true, false) => GROUP_COLOURS[gi % GROUP_COLOURS.len()],
                _ => colour,
            };
            if group.is_some() {
                members.sort_by(|&a, &b| data[0][a].total_cmp(&data[0][b]));
            }
            // groups sharing every x are spread about it so that their bars stand apart
            let shift = plot.group_offset * (gi as f64 - 0.5 * (group_count as f64 - 1.0));
            let xs: Vec<f64> = members.iter().map(|&i| data[0][i] + shift).collect();
            let yv: Vec<f64> = members
                .iter()
                .map(|&i| data[k + 1][i])
                .map(|y| if drawable(y) { y } else { f64::NAN })
                .collect();
            if let YScale::Clipped { lo, hi } = plot.y_scale {
                let exits: Vec<((f64, f64), bool)> = members
                    .iter()
                    .zip(&xs)
                    .map(|(&i, &x)| (x, data[k + 1][i]))
                    .filter(|(x, y)| x.is_finite() && y.is_finite() && (*y > hi || *y < lo))
                    .map(|(x, y)| ((x, y.clamp(lo, hi)), y > hi))
                    .collect();
                drawn.extend(exits.iter().map(|e| e.0));
                draw_frame_exits(chart, &exits, colour)?;
            }
            let note = group_notes.map(|n| n[members[0]].as_str());
            let label = series_label(
                name,
                group.map(|g| g.0),
                (value, note),
                (magnitudes, on_axis),
            );
            // a group's points by a marker of its own (a lone point has no line to tell it by),
            // and a sparse series' points by its column's, so that a line between two samples
            // does not read as computed
            let finite = yv.iter().filter(|y| y.is_finite()).count();
            let marker = match group {
                Some(_) if sequential => Some(Marker::Circle),
                Some(_) => Some(Marker::of(gi)),
                None => (finite <= SPARSE).then_some(Marker::of(k)),
            };
            if let Some(marker) = marker {
                // a dense series (a history) is told by its markers, not read from them: about
                // HISTORY_MARKERS along it, so that the line stays visible under them
                let stride = finite.div_ceil(HISTORY_MARKERS).max(1);
                let stride = if finite > HISTORY_POINTS { stride } else { 1 };
                let points: Vec<(f64, f64)> = xs
                    .iter()
                    .zip(&yv)
                    .filter(|(a, b)| a.is_finite() && b.is_finite())
                    .map(|(a, b)| (*a, *b))
                    .step_by(stride)
                    .collect();
                draw_markers(chart, &points, marker, colour)?;
            }
            // a group's series, or a coupled model, by its dashes
            let dashes = match group {
                Some(_) if sequential => None,
                Some(_) => group_dashes(gi),
                None => model_dashes(name),
            };
            // one width for the whole series (a dense one at one pixel): runs of one series
            // drawn at two widths would read as two series
            let width = if xs.len() > DENSE { 1 } else { 2 };
            for (i, run) in runs(&xs, &yv, true).into_iter().enumerate() {
                drawn.extend(along(&run));
                let style = colour.stroke_width(2);
                let series = match dashes {
                    None => chart.draw_series(solid_line(run, colour, width)),
                    Some((dash, gap)) => {
                        let line = colour.stroke_width(width);
                        chart.draw_series(DashedLineSeries::new(run, dash, gap, line))
                    }
                }
                .map_err(drawing)?;
                if i == 0 {
                    labels.push(label.clone());
                    series
                        .label(label.clone())
                        // the key's swatch repeats the dash pattern over its 24 pixels, so that
                        // two patterns tell apart there as they do on the plot
                        .legend(move |(x, y)| {
                            let (dash, gap) = dashes.map_or((24, 0), |(d, g)| (d as i32, g as i32));
                            let outline = marker.map_or_else(|| vec![(12, 0)], Marker::outline);
                            EmptyElement::at((x, y))
                                + DashedPathElement::new(vec![(0, 0), (24, 0)], dash, gap, style)
                                + Polygon::new(outline, colour.filled())
                        });
                }
            }
            if let Some(Some(ci)) = intervals.get(k) {
                // the error bars of this series' points, in its colour
                let bars: Vec<Vec<(f64, f64)>> = members
                    .iter()
                    .map(|&i| (data[0][i] + shift, data[k + 1][i], ci[i]))
                    .filter(|(a, b, c)| {
                        a.is_finite() && b.is_finite() && c.is_finite() && drawable(b - c)
                    })
                    .map(|(a, b, c)| vec![(a, b - c), (a, b + c)])
                    .collect();
                // a legend must not cover an error bar either
                drawn.extend(bars.iter().flat_map(|bar| along(bar)));
                let bars = bars
                    .into_iter()
                    .map(|bar| PathElement::new(bar, colour.stroke_width(1)));
                chart.draw_series(bars).map_err(drawing)?;
            }
        }
    }
    if let Some(points) = overlay {
        // the tabulated values the curves were fitted to, in their curves' colours (the
        // overlay's columns after x are the curves' in order)
        for k in 1..points.len() {
            let colour = if k - 1 < ys.len() {
                colour_of(ys, k - 1)
            } else {
                COLOURS[(k - 1) % COLOURS.len()]
            };
            let marks = points[0]
                .iter()
                .zip(&points[k])
                .filter(|(a, b)| a.is_finite() && b.is_finite() && drawable(**b))
                .map(|(a, b)| (*a, *b));
            drawn.extend(marks.clone());
            chart
                .draw_series(marks.map(|p| Circle::new(p, 4, colour.filled())))
                .map_err(drawing)?;
            if let Some(Some(ci)) = overlay_intervals.get(k - 1) {
                // each point's 95 % interval, in its colour
                let bars: Vec<Vec<(f64, f64)>> = points[0]
                    .iter()
                    .zip(&points[k])
                    .zip(ci)
                    .filter(|((a, b), c)| {
                        a.is_finite() && b.is_finite() && c.is_finite() && drawable(**b - **c)
                    })
                    .map(|((a, b), c)| vec![(*a, b - c), (*a, b + c)])
                    .collect();
                drawn.extend(bars.iter().flat_map(|bar| along(bar)));
                chart
                    .draw_series(
                        bars.into_iter()
                            .map(|bar| PathElement::new(bar, colour.stroke_width(1))),
                    )
                    .map_err(drawing)?;
            }
        }
    }
    labels.extend(guides::draw_marks(
        chart,
        &shown,
        (ys, &|k| colour_of(ys, k)),
        (xr, yr),
    )?);
    // nor may it cover a marked frequency
    for g in shown.iter().filter(|g| g.kind.is_vertical_line()) {
        drawn.extend(along(&[(g.from, yr.0), (g.from, yr.1)]));
    }
    let position = emptiest_position(chart, &drawn, &labels);
    legend_at(chart, position)
}

#[cfg(test)]
#[path = "lines_tests.rs"]
mod tests;
