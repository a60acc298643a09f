//! Phase portraits: one column against another in the order the rows were recorded (Fig. 24's
//! Y - Y0 against phi - phi0), each curve's first point marked, a model in its colour.

use plotters::coord::Shift;
use plotters::prelude::*;

use super::axes::{
    along, common_title, emptiest_position, legend_at, linear_chart, padded, range, series_name,
};
use super::drawing;
use super::lines::runs;
use super::style::{colour_of, solid_line};

/// Phase portraits: for each pair (x, y) of columns, `data[2 k]` against `data[2 k + 1]` in the
/// order recorded, its first point marked with a circle.
pub(super) fn draw_phase<DB: DrawingBackend>(
    root: &DrawingArea<DB, Shift>,
    pairs: &[(&str, &str)],
    data: &[Vec<f64>],
    title: &str,
) -> Result<(), String>
where
    DB::ErrorType: 'static,
{
    let xs: Vec<&str> = pairs.iter().map(|p| p.0).collect();
    let ys: Vec<&str> = pairs.iter().map(|p| p.1).collect();
    let xr = padded(range(data.iter().step_by(2).flatten().copied()));
    let yr = padded(range(data.iter().skip(1).step_by(2).flatten().copied()));
    let titles = (common_title(&xs), common_title(&ys));
    let mut chart = linear_chart(root, title, (xr, yr), titles)?;
    let (mut drawn, mut labels): (Vec<(f64, f64)>, Vec<String>) = (Vec::new(), Vec::new());
    // each curve's start, drawn after every curve (a dense record hides a dot drawn with it) as
    // its colour ringed in white and black
    let mut starts: Vec<((f64, f64), RGBColor)> = Vec::new();
    for (k, (_, y)) in pairs.iter().enumerate() {
        let colour = colour_of(&ys, k);
        let style = colour.stroke_width(1);
        let name = series_name(y);
        let model = name.split_once(": ").map_or(name.as_str(), |(m, _)| m);
        for (i, run) in runs(&data[2 * k], &data[2 * k + 1], false)
            .into_iter()
            .enumerate()
        {
            let start = run[0];
            drawn.extend(along(&run));
            let series = chart
                .draw_series(solid_line(run, colour, 1))
                .map_err(drawing)?;
            if i == 0 {
                labels.push(model.to_owned());
                series
                    .label(model.to_owned())
                    .legend(move |(x, y)| PathElement::new(vec![(x, y), (x + 20, y)], style));
                starts.push((start, colour));
            }
        }
    }
    for (start, colour) in starts {
        chart
            .draw_series([
                Circle::new(start, 8, BLACK.filled()),
                Circle::new(start, 7, WHITE.filled()),
                Circle::new(start, 5, colour.filled()),
            ])
            .map_err(drawing)?;
    }
    let position = emptiest_position(&chart, &drawn, &labels);
    legend_at(&mut chart, position)
}
