//! Guides of a line plot, read from a figure's guides file: the start-up window shaded (left out
//! of every average), a series' mean with its 95 % interval drawn as a band over the averaging
//! window, and frequencies marked as vertical lines (the cable's and the rivulet's modes, vortex
//! shedding). Each row of the file names its kind in words (`guide`), the y column it belongs to
//! (`column`, empty for the whole plot), its legend text (`label`) and its values (`from`, `to`,
//! in the unit of the axis it lies on).

use std::path::Path;

use plotters::element::DashedPathElement;
use plotters::prelude::*;

use super::drawing;
use super::rows::Rows;
use crate::PlotError;

/// The kind of a guide, as the guides file names it (its `guide` column).
#[derive(Clone, Copy, Debug, PartialEq)]
pub enum GuideKind {
    /// x from `from` to `to` shaded: the start-up window.
    StartUp,
    /// The mean of `column` over the averaging window, `from` to `to` its 95 % interval.
    Mean,
    /// A vertical line at x = `from`.
    Frequency,
    /// A vertical line at x = `from` past which the plotted model is no longer valid (a linear
    /// history whose rivulet has moved more than 1 rad: amplitudes of a linearisation, not a
    /// motion).
    ValidityLimit,
    /// A vertical line at x = `from` where the linear model's stability changes (Lambda = 0):
    /// the boundary a bifurcation diagram's branches start from.
    StabilityBoundary,
    /// A horizontal line at y = `from` across the plot: a threshold the plotted quantity is
    /// judged against (Lambda = 0, delta = 0.9). The y axis always reaches it.
    Threshold,
}

impl GuideKind {
    /// The words the guides file uses.
    pub const fn name(self) -> &'static str {
        match self {
            Self::StartUp => "start-up",
            Self::Mean => "mean with 95 % interval",
            Self::Frequency => "frequency",
            Self::ValidityLimit => "validity limit",
            Self::StabilityBoundary => "stability boundary",
            Self::Threshold => "threshold",
        }
    }

    /// Whether the guide is a vertical line at x = `from`.
    pub(crate) const fn is_vertical_line(self) -> bool {
        matches!(
            self,
            Self::Frequency | Self::ValidityLimit | Self::StabilityBoundary
        )
    }

    fn parse(text: &str) -> Option<Self> {
        [
            Self::StartUp,
            Self::Mean,
            Self::Frequency,
            Self::ValidityLimit,
            Self::StabilityBoundary,
            Self::Threshold,
        ]
        .into_iter()
        .find(|k| k.name() == text)
    }
}

/// One guide of a plot.
#[derive(Clone, Debug, PartialEq)]
pub(crate) struct Guide {
    pub kind: GuideKind,
    /// The y column it belongs to, or empty for the whole plot.
    pub column: String,
    pub label: String,
    pub from: f64,
    pub to: f64,
}

/// The columns of a guides file.
pub const GUIDE_COLUMNS: &[&str] = &["guide", "column", "label", "from", "to"];

/// The guides of the file at `path`; an unknown kind is an incomplete file.
pub(super) fn read(path: &Path) -> Result<Vec<Guide>, PlotError> {
    let rows = Rows::read(path, &[])?;
    let kinds = rows.text("guide")?;
    let columns = rows.text("column")?;
    let labels = rows.text("label")?;
    let values = rows.numbers(&["from", "to"])?;
    kinds
        .iter()
        .zip(columns)
        .zip(labels)
        .enumerate()
        .map(|(i, ((kind, column), label))| {
            let kind = GuideKind::parse(kind).ok_or_else(|| PlotError::Data {
                path: path.to_owned(),
                problem: format!("a known guide kind in row {} (read {kind:?})", i + 1),
            })?;
            Ok(Guide {
                kind,
                column,
                label,
                from: values[0][i],
                to: values[1][i],
            })
        })
        .collect()
}

/// The grey of the start-up window and the colours of the marked frequencies, by position:
/// black, orange, pink and olive, apart from one another and from the series' blue, red,
/// green and purple (two marks of one kind, such as two cable modes, must not share a hue).
const SHADE: RGBColor = RGBColor(225, 225, 225);
const MARK_COLOURS: [RGBColor; 4] = [
    RGBColor(0, 0, 0),
    RGBColor(230, 159, 0),
    RGBColor(227, 119, 194),
    RGBColor(188, 189, 34),
];

/// The start-up windows, shaded over the y span `ys` (drawn before the lines).
pub(super) fn draw_spans<'a, DB, CT>(
    chart: &mut ChartContext<'a, DB, CT>,
    guides: &[Guide],
    (lo, hi): (f64, f64),
) -> Result<(), String>
where
    DB: DrawingBackend + 'a,
    DB::ErrorType: 'static,
    CT: CoordTranslate<From = (f64, f64)>,
{
    for g in guides.iter().filter(|g| g.kind == GuideKind::StartUp) {
        chart
            .draw_series(std::iter::once(Rectangle::new(
                [(g.from, lo), (g.to, hi)],
                SHADE.filled(),
            )))
            .map_err(drawing)?
            .label(g.label.clone())
            .legend(|(x, y)| Rectangle::new([(x, y - 5), (x + 20, y + 5)], SHADE.filled()));
    }
    Ok(())
}

/// The means of the plotted columns `ys` (in `colour(k)` of column k) across the averaging window
/// (from the end of the start-up, or the frame's left edge without one, to its right edge), and
/// the frequencies over the y span: drawn over the lines. Returns the labels it put in the legend.
pub(super) fn draw_marks<'a, DB, CT>(
    chart: &mut ChartContext<'a, DB, CT>,
    guides: &[Guide],
    (ys, colour): (&[&str], &dyn Fn(usize) -> RGBColor),
    ((x_start, x_end), (lo, hi)): ((f64, f64), (f64, f64)),
) -> Result<Vec<String>, String>
where
    DB: DrawingBackend + 'a,
    DB::ErrorType: 'static,
    CT: CoordTranslate<From = (f64, f64)>,
{
    let mut labels = Vec::new();
    let averaged_from = guides
        .iter()
        .filter(|g| g.kind == GuideKind::StartUp)
        .map(|g| g.to)
        .fold(f64::NEG_INFINITY, f64::max);
    for g in guides.iter().filter(|g| g.kind == GuideKind::Mean) {
        let Some(k) = ys.iter().position(|y| *y == g.column) else {
            continue;
        };
        let c = colour(k);
        let x0 = if averaged_from.is_finite() {
            averaged_from
        } else {
            x_start
        };
        let middle = 0.5 * (g.from + g.to);
        chart
            .draw_series(std::iter::once(Rectangle::new(
                [(x0, g.from), (x_end, g.to)],
                c.mix(0.45).filled(),
            )))
            .map_err(drawing)?;
        // the mean in a dark shade of its series' colour, two pixels wide: each mean its own
        // colour, and visible over the record it averages
        let dark = super::style::darker(c);
        let line = dark.stroke_width(2);
        chart
            .draw_series(DashedLineSeries::new(
                [(x0, middle), (x_end, middle)],
                6,
                3,
                line,
            ))
            .map_err(drawing)?
            .label(g.label.clone())
            // the key's swatch is what the plot draws: the band with the dashed mean through it
            .legend(move |(x, y)| {
                EmptyElement::at((x, y))
                    + Rectangle::new([(0, -5), (24, 5)], c.mix(0.45).filled())
                    + DashedPathElement::new(vec![(0, 0), (24, 0)], 6, 3, dark.stroke_width(2))
            });
        labels.push(g.label.clone());
    }
    let frequencies = guides.iter().filter(|g| g.kind == GuideKind::Frequency);
    for (i, g) in frequencies.enumerate() {
        // one pixel wide, so that the peak a mark names still shows under it
        let c = MARK_COLOURS[i % MARK_COLOURS.len()];
        let style = c.stroke_width(1);
        chart
            .draw_series(DashedLineSeries::new(
                [(g.from, lo), (g.from, hi)],
                6,
                3,
                style,
            ))
            .map_err(drawing)?
            .label(g.label.clone())
            .legend(move |(x, y)| dashed_swatch((x, y), (6, 3), c.stroke_width(2)));
        labels.push(g.label.clone());
    }
    for g in guides.iter().filter(|g| g.kind == GuideKind::ValidityLimit) {
        let style = BLACK.stroke_width(2);
        chart
            .draw_series(std::iter::once(PathElement::new(
                vec![(g.from, lo), (g.from, hi)],
                style,
            )))
            .map_err(drawing)?
            .label(g.label.clone())
            .legend(move |(x, y)| PathElement::new(vec![(x, y), (x + 20, y)], style));
        labels.push(g.label.clone());
    }
    // thresholds: one key entry per label (a band's two edges share one)
    let mut threshold_labels: Vec<&str> = Vec::new();
    for g in guides.iter().filter(|g| g.kind == GuideKind::Threshold) {
        let style = BLACK.stroke_width(2);
        let drawn = chart
            .draw_series(DashedLineSeries::new(
                [(x_start, g.from), (x_end, g.from)],
                10,
                4,
                style,
            ))
            .map_err(drawing)?;
        if !threshold_labels.contains(&g.label.as_str()) {
            threshold_labels.push(&g.label);
            drawn
                .label(g.label.clone())
                .legend(move |(x, y)| dashed_swatch((x, y), (10, 4), style));
            labels.push(g.label.clone());
        }
    }
    // the boundaries: grey dotted lines, one key entry per label
    let mut boundary_labels: Vec<&str> = Vec::new();
    for g in guides
        .iter()
        .filter(|g| g.kind == GuideKind::StabilityBoundary)
    {
        let style = RGBColor(110, 110, 110).stroke_width(2);
        let drawn = chart
            .draw_series(DashedLineSeries::new(
                [(g.from, lo), (g.from, hi)],
                3,
                5,
                style,
            ))
            .map_err(drawing)?;
        if !boundary_labels.contains(&g.label.as_str()) {
            boundary_labels.push(&g.label);
            drawn
                .label(g.label.clone())
                .legend(move |(x, y)| dashed_swatch((x, y), (3, 5), style));
            labels.push(g.label.clone());
        }
    }
    Ok(labels)
}

/// A key's swatch of a dashed line: the pattern (dash, gap in pixels) over 24 pixels from
/// `at`, as the plot draws it.
fn dashed_swatch(
    at: (i32, i32),
    (dash, gap): (i32, i32),
    style: ShapeStyle,
) -> DashedPathElement<std::vec::IntoIter<(i32, i32)>, i32> {
    DashedPathElement::new(vec![at, (at.0 + 24, at.1)], dash, gap, style)
}

#[cfg(test)]
mod tests {
    use super::GuideKind;

    #[test]
    fn every_kind_reads_back_from_its_name() {
        for kind in [
            GuideKind::StartUp,
            GuideKind::Mean,
            GuideKind::Frequency,
            GuideKind::ValidityLimit,
            GuideKind::StabilityBoundary,
            GuideKind::Threshold,
        ] {
            assert_eq!(GuideKind::parse(kind.name()), Some(kind));
        }
        assert_eq!(GuideKind::parse("mean"), None);
    }
}
