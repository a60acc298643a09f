//! Maps of one column over a regular grid of two others (the stability maps): the cells
//! coloured on the scales of [`super::colour_bar`] with a colour bar, contour lines of chosen
//! columns drawn over them by marching squares ([`super::contour`]), vertical marks (the paper's
//! boundary speeds), a curve (phi0(U) in use), and a key below the plot for every line and for
//! cells without a value (no rivulet equilibrium). Without fill the map is a contour figure:
//! lines only, the cells without a value still shaded.
//!
//! Line styles: Lambda = 0 (the stability boundary) solid black; other Lambda levels thin, blue
//! below zero and red above; delta dashed green (0.9 bold, other levels thin and lighter);
//! P(unstable) = 0.5 solid black, its outer levels thin dashed black; any other contour solid
//! black.

use plotters::coord::Shift;
use plotters::element::DashedPathElement;
use plotters::prelude::*;

use super::axes::tick_label;
use super::colour_bar::{NO_VALUE, colour_bar, scale_for};
use super::contour::{Segment, chain, iso_segments, signed_levels};
use super::key::{self, Entry, Swatch};
use super::{Contour, Levels, Marks, axis_label, drawing};

/// What a map draws.
pub(super) struct MapPlot<'a> {
    /// The x, y and coloured columns.
    pub names: (&'a str, &'a str, &'a str),
    /// The columns read: x, y, z, then the contour columns not among them, in order.
    pub data: &'a [Vec<f64>],
    /// The contour lines.
    pub contours: &'a [Contour],
    /// Whether the cells are coloured.
    pub fill: bool,
    /// Vertical marks.
    pub marks: Option<Marks>,
    /// A curve (x, y columns), when its file exists.
    pub overlay: Option<&'a [Vec<f64>]>,
}

impl MapPlot<'_> {
    /// The values of `column` (x, y, z or a contour column).
    fn column(&self, column: &str) -> Option<&[f64]> {
        let (x, y, z) = self.names;
        let mut names = vec![x, y, z];
        for c in self.contours {
            if !names.contains(&c.column) {
                names.push(c.column);
            }
        }
        let k = names.iter().position(|n| *n == column)?;
        self.data.get(k).map(Vec::as_slice)
    }
}

/// The sorted distinct finite values of a grid axis.
fn axis(values: &[f64]) -> Vec<f64> {
    let mut u: Vec<f64> = values.iter().copied().filter(|a| a.is_finite()).collect();
    u.sort_by(f64::total_cmp);
    u.dedup();
    u
}

/// The style of one contour level of `column`, `rank` its place by distance from zero among
/// the levels of its sign.
fn line_style(column: &str, level: f64, rank: u32) -> Swatch {
    let (colour, width, dashed) = match column {
        "Lambda" if level == 0.0 => (BLACK, 3, false),
        // each signed level its own width, thicker further from zero (`rank` among the levels
        // of its sign), so that the levels of a sign tell apart in the key as on the map
        "Lambda" if level < 0.0 => (RGBColor(33, 102, 172), 1 + 2 * rank.min(3), false),
        "Lambda" => (RGBColor(178, 24, 43), 1 + 2 * rank.min(3), false),
        // the rivulet-mode threshold bold, other delta levels thin and lighter
        "delta" if level >= 0.9 => (RGBColor(0, 128, 64), 2, true),
        "delta" => (RGBColor(102, 189, 99), 2, true),
        // a probability's middle line bold, its outer lines (a band's edges) dashed
        "P_unstable" | "P_unstable_where_equilibrium" if (level - 0.5).abs() < 1e-12 => {
            (BLACK, 3, false)
        }
        // the lower edge grey, the upper black, so that a band's two edges tell apart
        "P_unstable" | "P_unstable_where_equilibrium" if level < 0.5 => {
            (RGBColor(140, 140, 140), 2, true)
        }
        "P_unstable" | "P_unstable_where_equilibrium" => (BLACK, 1, true),
        _ => (BLACK, 2, false),
    };
    Swatch::Line {
        colour,
        width,
        dashed,
    }
}

/// The key's text for the levels of `column` that share a style.
fn level_label(column: &str, levels: &[f64]) -> String {
    let name = axis_label(column);
    let span = levels.iter().fold(0.0f64, |m, v| m.max(v.abs()));
    let values: Vec<String> = levels.iter().map(|v| tick_label(*v, span)).collect();
    match (column, levels) {
        ("Lambda", [l]) if *l == 0.0 => "Lambda = 0 (stability boundary)".to_owned(),
        _ => format!("{name} = {}", values.join(", ")),
    }
}

/// The levels a contour draws over `values`.
fn levels_of(contour: &Contour, values: &[f64]) -> Vec<f64> {
    match contour.levels {
        Levels::At(levels) => levels.to_vec(),
        Levels::Signed => {
            let finite = values.iter().copied().filter(|v| v.is_finite());
            let (lo, hi) = finite.fold((f64::INFINITY, f64::NEG_INFINITY), |(a, b), v| {
                (a.min(v), b.max(v))
            });
            signed_levels(lo, hi, 3)
        }
    }
}

/// The largest magnitude among `levels` (the precision of their labels).
fn levels_span(levels: &[f64]) -> f64 {
    levels.iter().fold(0.0f64, |m, v| m.max(v.abs()))
}

/// The text written on a contour line: its level, with the quantity's name where the map draws
/// more than one (delta beside Lambda).
fn inline_label(column: &str, level: f64, span: f64) -> String {
    let value = tick_label(level, span);
    match column {
        "Lambda" => value,
        other => format!("{} {value}", axis_label(other)),
    }
}

/// `segments` joined into polylines (as they are drawn).
fn polylines_of(segments: &[Segment]) -> Vec<Vec<(f64, f64)>> {
    let scale = segments
        .iter()
        .flatten()
        .fold(0.0f64, |m, p| m.max(p.0.abs()).max(p.1.abs()));
    chain(segments, 1e-9 * scale.max(f64::MIN_POSITIVE))
}

/// Draw `plot` with `title`.
pub(super) fn draw_map<DB: DrawingBackend>(
    root: &DrawingArea<DB, Shift>,
    plot: &MapPlot<'_>,
    title: &str,
) -> Result<(), String>
where
    DB::ErrorType: 'static,
{
    let (x, y, z) = plot.names;
    let data = plot.data;
    let (xs, ys) = (axis(&data[0]), axis(&data[1]));
    if xs.is_empty() || ys.is_empty() {
        return Err("no grid points".to_owned());
    }
    let step = |u: &[f64]| {
        if u.len() > 1 {
            (u[u.len() - 1] - u[0]) / (u.len() - 1) as f64
        } else {
            1.0
        }
    };
    let (dx, dy) = (step(&xs), step(&ys));
    let index = |u: &[f64], v: f64| u.binary_search_by(|p| p.total_cmp(&v)).ok();
    // a column on the grid, NaN where it has no value
    let gridded = |values: &[f64]| {
        let mut grid = vec![vec![f64::NAN; ys.len()]; xs.len()];
        for ((&cx, &cy), &v) in data[0].iter().zip(&data[1]).zip(values) {
            if let (Some(i), Some(j)) = (index(&xs, cx), index(&ys, cy)) {
                grid[i][j] = v;
            }
        }
        grid
    };
    let grid = gridded(&data[2]);
    let scale = scale_for(z, &data[2]);

    // the contour lines, grouped into key entries by style
    let mut lines: Vec<(Swatch, Vec<Segment>, String)> = Vec::new();
    let mut entries: Vec<Entry> = Vec::new();
    for contour in plot.contours {
        let Some(values) = plot.column(contour.column) else {
            return Err(format!("no column {}", contour.column));
        };
        let levels = levels_of(contour, values);
        let span = levels_span(&levels);
        let field = gridded(values);
        // a level the field never crosses draws nothing and gets no key entry
        let drawn: Vec<(f64, Vec<Segment>)> = levels
            .iter()
            .map(|&level| (level, iso_segments(&xs, &ys, &field, level)))
            .filter(|(_, segments)| !segments.is_empty())
            .collect();
        let mut shared: Vec<(Swatch, Vec<f64>)> = Vec::new();
        for (level, segments) in &drawn {
            let level = *level;
            // its rank by distance from zero among the drawn levels of its sign
            let rank = drawn
                .iter()
                .filter(|(l, _)| l.signum() == level.signum() && l.abs() < level.abs())
                .count() as u32;
            let swatch = line_style(contour.column, level, rank);
            lines.push((
                swatch,
                segments.clone(),
                inline_label(contour.column, level, span),
            ));
            match shared.iter_mut().find(|(s, _)| *s == swatch) {
                Some((_, ls)) => ls.push(level),
                None => shared.push((swatch, vec![level])),
            }
        }
        entries.extend(shared.into_iter().map(|(swatch, levels)| Entry {
            swatch,
            label: level_label(contour.column, &levels),
        }));
    }
    if let Some(marks) = plot.marks {
        entries.push(Entry {
            swatch: MARK,
            label: marks.label.to_owned(),
        });
    }
    if plot.overlay.is_some() {
        entries.push(Entry {
            swatch: CURVE,
            label: "phi0(U) in use".to_owned(),
        });
    }
    if data[2].iter().any(|v| !v.is_finite()) {
        entries.push(Entry {
            swatch: Swatch::Patch(NO_VALUE),
            label: if z.starts_with("upper_") {
                "no upper rivulet".to_owned()
            } else {
                "no rivulet equilibrium".to_owned()
            },
        });
    }

    // the layout: the chart over its key, the colour bar to the right
    let (width, height) = root.dim_in_pixel();
    let (main, bar) = if plot.fill {
        let (m, b) = root.split_horizontally(width * 84 / 100);
        (m, Some(b))
    } else {
        (root.clone(), None)
    };
    let key_height = key::height(&entries, main.dim_in_pixel().0 - 82);
    let (chart_area, key_area) = main.split_vertically(height - key_height);
    let mut chart = ChartBuilder::on(&chart_area)
        .caption(title, ("sans-serif", 16))
        .margin(12)
        .x_label_area_size(40)
        .y_label_area_size(70)
        .build_cartesian_2d(
            xs[0] - dx / 2.0..xs[xs.len() - 1] + dx / 2.0,
            ys[0] - dy / 2.0..ys[ys.len() - 1] + dy / 2.0,
        )
        .map_err(drawing)?;
    // plain decimals on both axes (12, not 12.0), rounded far below the tick spacing
    let (x_span, y_span) = (xs[xs.len() - 1] - xs[0], ys[ys.len() - 1] - ys[0]);
    let x_tick = |v: &f64| tick_label(*v, x_span);
    let y_tick = |v: &f64| tick_label(*v, y_span);
    chart
        .configure_mesh()
        .x_desc(axis_label(x))
        .y_desc(axis_label(y))
        .x_label_formatter(&x_tick)
        .y_label_formatter(&y_tick)
        .label_style(("sans-serif", 14))
        .disable_mesh()
        .draw()
        .map_err(drawing)?;
    let cells = (0..xs.len()).flat_map(|i| (0..ys.len()).map(move |j| (i, j)));
    let cell_colour = |v: f64| {
        if plot.fill || !v.is_finite() {
            scale.colour(v)
        } else {
            WHITE
        }
    };
    chart
        .draw_series(cells.map(|(i, j)| {
            let (cx, cy) = (xs[i], ys[j]);
            Rectangle::new(
                [
                    (cx - dx / 2.0, cy - dy / 2.0),
                    (cx + dx / 2.0, cy + dy / 2.0),
                ],
                cell_colour(grid[i][j]).filled(),
            )
        }))
        .map_err(drawing)?;
    for (swatch, segments, _) in &lines {
        draw_segments(&mut chart, *swatch, segments)?;
    }
    // every long line labelled with its level on a translucent white box (0.75, not the 0.85 of
    // a legend, which must cover no data), at the first place along it (staggered from line to
    // line, so that neighbouring parallel lines do not put their labels side by side) where the
    // box overlaps no label already placed and lies inside the frame; a line with no such place
    // goes unlabelled (the key names every level); short pieces (a level's islands) are not
    let polylines: Vec<(Vec<(f64, f64)>, &String)> = lines
        .iter()
        .flat_map(|(_, segments, label)| {
            polylines_of(segments).into_iter().map(move |p| (p, label))
        })
        .collect();
    let longest = polylines.iter().map(|(p, _)| p.len()).max().unwrap_or(0);
    // every line's points in pixels, and the overlaid curve's: a label's box may cover none but
    // its own line's (a box over a neighbour could be read as that neighbour's label)
    let pixels: Vec<Vec<(i32, i32)>> = polylines
        .iter()
        .map(|(p, _)| p.iter().map(|q| chart.backend_coord(q)).collect())
        .collect();
    let curve_pixels: Vec<(i32, i32)> = plot
        .overlay
        .map(|c| {
            c[0].iter()
                .zip(&c[1])
                .filter(|(a, b)| a.is_finite() && b.is_finite())
                .map(|(a, b)| chart.backend_coord(&(*a, *b)))
                .collect()
        })
        .unwrap_or_default();
    let labelled = polylines
        .iter()
        .enumerate()
        .filter(|(_, (p, _))| 4 * p.len() >= longest && p.len() > 1);
    let frame = (
        chart.backend_coord(&(xs[0] - dx / 2.0, ys[ys.len() - 1] + dy / 2.0)),
        chart.backend_coord(&(xs[xs.len() - 1] + dx / 2.0, ys[0] - dy / 2.0)),
    );
    let mut placed: Vec<LabelBox> = Vec::new();
    for (k, (own, (line, label))) in labelled.enumerate() {
        let width = 7 * label.chars().count() as i32 + 4;
        let covers_another = |b: &LabelBox| {
            let inside = |&(x, y): &(i32, i32)| x >= b.0 && x <= b.2 && y >= b.1 && y <= b.3;
            pixels
                .iter()
                .enumerate()
                .any(|(j, p)| j != own && p.iter().any(inside))
                || curve_pixels.iter().any(inside)
        };
        let spot_free = |b: &LabelBox| !covers_another(b);
        let Some((at, spot, upright)) =
            label_place(line, k, (width, frame), (&placed, &spot_free), |p| {
                chart.backend_coord(p)
            })
        else {
            continue;
        };
        placed.push(spot);
        let font = ("sans-serif", 12).into_font().color(&BLACK);
        let element = if upright {
            // read from below, as a y axis's title
            EmptyElement::at(at)
                + Rectangle::new([(-8, -width / 2), (8, width / 2)], WHITE.mix(0.75).filled())
                + Text::new(
                    (*label).clone(),
                    (-4, width / 2 - 2),
                    font.transform(FontTransform::Rotate270),
                )
        } else {
            EmptyElement::at(at)
                + Rectangle::new([(-width / 2, -8), (width / 2, 8)], WHITE.mix(0.75).filled())
                + Text::new((*label).clone(), (-width / 2 + 2, -7), font)
        };
        chart
            .draw_series(std::iter::once(element))
            .map_err(drawing)?;
    }
    if let Some(marks) = plot.marks {
        // at the frame's top and bottom only, pointed at by a triangle each, so that a mark
        // among the contour lines is not taken for one of them
        let (lo, hi) = (ys[0] - dy / 2.0, ys[ys.len() - 1] + dy / 2.0);
        let stub = 0.12 * (hi - lo);
        let segments: Vec<Segment> = marks
            .xs
            .iter()
            .flat_map(|&m| [[(m, hi - stub), (m, hi)], [(m, lo), (m, lo + stub)]])
            .collect();
        draw_segments(&mut chart, MARK, &segments)?;
        if let Swatch::Line { colour, .. } = MARK {
            chart
                .draw_series(marks.xs.iter().flat_map(|&m| {
                    [
                        TriangleMarker::new((m, hi - stub), 7, colour.filled()),
                        TriangleMarker::new((m, lo + stub), 7, colour.filled()),
                    ]
                }))
                .map_err(drawing)?;
        }
    }
    if let Some(curve) = plot.overlay {
        let line: Vec<(f64, f64)> = curve[0]
            .iter()
            .zip(&curve[1])
            .filter(|(a, b)| a.is_finite() && b.is_finite())
            .map(|(a, b)| (*a, *b))
            // the part over the map's grid
            .filter(|(a, b)| {
                (xs[0]..=xs[xs.len() - 1]).contains(a) && (ys[0]..=ys[ys.len() - 1]).contains(b)
            })
            .collect();
        chart
            .draw_series(super::style::solid_line(line, CURVE_COLOUR, 3))
            .map_err(drawing)?;
    }
    key::draw(&key_area, &entries, 82)?;
    match bar {
        Some(bar) => colour_bar(&bar, &scale, z),
        None => Ok(()),
    }
}

/// The paper's boundary speeds: dashed purple.
const MARK: Swatch = Swatch::Line {
    colour: RGBColor(148, 103, 189),
    width: 2,
    dashed: true,
};
const CURVE_COLOUR: RGBColor = RGBColor(255, 140, 0);
const CURVE: Swatch = Swatch::Line {
    colour: CURVE_COLOUR,
    width: 3,
    dashed: false,
};

/// A placed label's box in pixels: left, top, right, bottom.
type LabelBox = (i32, i32, i32, i32);
/// A label's width in pixels and the frame it must lie in (top-left, bottom-right pixels).
type LabelRoom = (i32, ((i32, i32), (i32, i32)));
/// The labels already placed and the test a new box must pass.
type LabelRules<'a> = (&'a [LabelBox], &'a dyn Fn(&LabelBox) -> bool);

/// Where on `line` (data coordinates; `to_pixel` maps them) the `k`-th labelled line puts its
/// label `width` pixels wide: the first of its staggered candidate places whose box lies inside
/// `frame` (top-left and bottom-right pixels), overlaps none of `placed` (with a 3-pixel margin)
/// and passes `free` (it covers no other line), and whether the label stands upright there (the
/// line steeper than 45 degrees). `None` when no place is free.
fn label_place(
    line: &[(f64, f64)],
    k: usize,
    (width, frame): LabelRoom,
    (placed, free): LabelRules<'_>,
    to_pixel: impl Fn(&(f64, f64)) -> (i32, i32),
) -> Option<((f64, f64), LabelBox, bool)> {
    const FRACTIONS: [f64; 9] = [0.2, 0.5, 0.8, 0.35, 0.65, 0.1, 0.9, 0.05, 0.95];
    let margin = 3;
    (0..FRACTIONS.len()).find_map(|i| {
        let fraction = FRACTIONS[(k + i) % FRACTIONS.len()];
        let index = ((line.len() - 1) as f64 * fraction).round() as usize;
        let at = line[index];
        let (px, py) = to_pixel(&at);
        // along a steep line the label stands upright, its box no wider than the line's
        // neighbours leave room for
        let (a, b) = (
            to_pixel(&line[index.saturating_sub(2)]),
            to_pixel(&line[(index + 2).min(line.len() - 1)]),
        );
        let upright = (b.1 - a.1).abs() > (b.0 - a.0).abs();
        let (half_width, half_height) = if upright {
            (8, width / 2)
        } else {
            (width / 2, 8)
        };
        let spot = (
            px - half_width,
            py - half_height,
            px + half_width,
            py + half_height,
        );
        let inside = spot.0 >= frame.0.0
            && spot.2 <= frame.1.0
            && spot.1 >= frame.0.1
            && spot.3 <= frame.1.1;
        let clear = placed.iter().all(|b| {
            spot.2 + margin < b.0
                || b.2 + margin < spot.0
                || spot.3 + margin < b.1
                || b.3 + margin < spot.1
        });
        (inside && clear && free(&spot)).then_some((at, spot, upright))
    })
}

/// Draw `segments` in the style `swatch`.
fn draw_segments<DB, CT>(
    chart: &mut ChartContext<'_, DB, CT>,
    swatch: Swatch,
    segments: &[Segment],
) -> Result<(), String>
where
    DB: DrawingBackend,
    DB::ErrorType: 'static,
    CT: CoordTranslate<From = (f64, f64)>,
{
    let Swatch::Line {
        colour,
        width,
        dashed,
    } = swatch
    else {
        return Ok(());
    };
    let style = colour.stroke_width(width);
    // joined into polylines, so a dashed line keeps its rhythm across the cells
    for line in polylines_of(segments) {
        if dashed {
            chart
                .draw_series(std::iter::once(DashedPathElement::new(line, 6, 4, style)))
                .map_err(drawing)?;
        } else {
            // segments without joins: the bitmap backend's wide polylines throw miter spikes
            chart
                .draw_series(line.windows(2).map(|w| PathElement::new(w.to_vec(), style)))
                .map_err(drawing)?;
        }
    }
    Ok(())
}

#[cfg(test)]
mod tests {
    use super::label_place;

    /// Pixels are the data coordinates themselves.
    fn identity(p: &(f64, f64)) -> (i32, i32) {
        (p.0 as i32, p.1 as i32)
    }

    #[test]
    fn a_label_moves_along_its_line_off_a_label_already_placed_and_is_dropped_without_room() {
        let frame = ((0, 0), (1000, 1000));
        let line: Vec<(f64, f64)> = (0..=100).map(|i| (500.0, f64::from(i) * 10.0)).collect();
        let anywhere = |_: &(i32, i32, i32, i32)| true;
        let (at, first, upright) =
            label_place(&line, 0, (40, frame), (&[], &anywhere), identity).expect("room");
        // the line is vertical: the label stands upright, its box 16 pixels wide
        assert!(upright && first.2 - first.0 == 16 && first.3 - first.1 == 40);
        assert_eq!(at, (500.0, 200.0));
        // the same line again, as its neighbour would be: its first choice is taken, so the
        // label goes to the next free place
        let (next, second, _) =
            label_place(&line, 0, (40, frame), (&[first], &anywhere), identity).expect("room");
        assert_ne!(next, at);
        assert!(second.1 > first.3 || second.3 < first.1);
        // a frame that holds no box
        let tiny = ((0, 0), (10, 10));
        assert!(label_place(&line, 0, (40, tiny), (&[], &anywhere), identity).is_none());
        // a box that would cover another line is refused everywhere: no label
        let nowhere = |_: &(i32, i32, i32, i32)| false;
        assert!(label_place(&line, 0, (40, frame), (&[], &nowhere), identity).is_none());
    }
}
