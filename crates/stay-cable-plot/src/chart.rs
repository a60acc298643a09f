//! A chart of given data: runs of (x, y) points per series with horizontal reference levels, for
//! a caller whose data are not a CSV file (the cable assessment's required damping against U).
//! A series may have gaps: each run is drawn as its own line, never joined to the next.

use plotters::prelude::*;

use crate::axes::legend;
use crate::style::{COLOURS, solid_line};
use crate::{Drawable, PlotError, RenderedFile, drawing, render_both};

/// One series: its legend label and its runs of points (a gap between runs is not joined).
#[derive(Debug, Clone, PartialEq)]
pub struct ChartSeries {
    /// The legend label.
    pub label: String,
    /// The runs of (x, y) points.
    pub runs: Vec<Vec<(f64, f64)>>,
}

/// How a reference level is drawn.
#[derive(Debug, Clone, Copy, PartialEq, Eq)]
pub enum LevelStyle {
    /// A black dashed line: the quantity's own value.
    Own,
    /// A grey dashed line: a criterion.
    Criterion,
}

/// A horizontal reference level across the chart.
#[derive(Debug, Clone, PartialEq)]
pub struct ChartLevel {
    /// The y value.
    pub value: f64,
    /// The legend label.
    pub label: String,
    /// How it is drawn.
    pub style: LevelStyle,
}

/// A chart: title, axis titles, ranges, series (coloured in order) and levels.
#[derive(Debug, Clone, PartialEq)]
pub struct Chart {
    /// The output stem (`stem.svg`, `stem.png`).
    pub stem: String,
    /// The title.
    pub title: String,
    /// The x axis title, with its unit.
    pub x_title: String,
    /// The y axis title, with its unit.
    pub y_title: String,
    /// The x range drawn.
    pub x_range: (f64, f64),
    /// The y range drawn.
    pub y_range: (f64, f64),
    /// The series.
    pub series: Vec<ChartSeries>,
    /// The reference levels.
    pub levels: Vec<ChartLevel>,
}

impl Drawable for Chart {
    fn draw_on<DB: DrawingBackend>(
        &self,
        root: &DrawingArea<DB, plotters::coord::Shift>,
    ) -> Result<(), String>
    where
        DB::ErrorType: 'static,
    {
        root.fill(&WHITE).map_err(drawing)?;
        let (x_lo, x_hi) = self.x_range;
        let (y_lo, y_hi) = self.y_range;
        let mut chart = ChartBuilder::on(root)
            .caption(&self.title, ("sans-serif", 20))
            .margin(12)
            .x_label_area_size(40)
            .y_label_area_size(70)
            .build_cartesian_2d(x_lo..x_hi, y_lo..y_hi)
            .map_err(drawing)?;
        chart
            .configure_mesh()
            .x_desc(self.x_title.as_str())
            .y_desc(self.y_title.as_str())
            .label_style(("sans-serif", 14))
            .draw()
            .map_err(drawing)?;
        for (k, series) in self.series.iter().enumerate() {
            let colour = COLOURS[k % COLOURS.len()];
            let runs = series.runs.iter().filter(|run| !run.is_empty());
            for (i, run) in runs.enumerate() {
                let drawn = chart
                    .draw_series(solid_line(run.clone(), colour, 2))
                    .map_err(drawing)?;
                if i == 0 {
                    drawn.label(series.label.as_str()).legend(move |(x, y)| {
                        PathElement::new(vec![(x, y), (x + 20, y)], colour.stroke_width(2))
                    });
                }
            }
        }
        for level in &self.levels {
            let colour = match level.style {
                LevelStyle::Own => BLACK,
                LevelStyle::Criterion => RGBColor(127, 127, 127),
            };
            chart
                .draw_series(DashedLineSeries::new(
                    [(x_lo, level.value), (x_hi, level.value)],
                    6,
                    4,
                    colour.stroke_width(1),
                ))
                .map_err(drawing)?
                .label(level.label.as_str())
                .legend(move |(x, y)| {
                    PathElement::new(vec![(x, y), (x + 20, y)], colour.stroke_width(1))
                });
        }
        legend(&mut chart)?;
        root.present().map_err(drawing)
    }
}

/// Render `chart` as `stem.svg` and `stem.png` (900 x 520 pixels).
///
/// # Errors
/// [`PlotError::Draw`] when a range is empty or not finite, or the drawing fails.
pub fn render_chart(chart: &Chart) -> Result<Vec<RenderedFile>, PlotError> {
    let ranges = [chart.x_range, chart.y_range];
    if ranges
        .iter()
        .any(|(lo, hi)| !(lo.is_finite() && hi.is_finite() && lo < hi))
    {
        return Err(PlotError::Draw {
            name: format!("{}.svg", chart.stem),
            message: format!(
                "the ranges x {} to {} and y {} to {} must be finite and increasing",
                chart.x_range.0, chart.x_range.1, chart.y_range.0, chart.y_range.1
            ),
        });
    }
    render_both(&chart.stem, (900, 520), chart)
}
