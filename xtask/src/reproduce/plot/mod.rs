//! Plots of the figures' CSV data as SVG and PNG (plotters, with the embedded DejaVu Sans font,
//! `xtask/assets/DejaVuSans-LICENSE.txt`, so no system fontconfig is needed).
//!
//! Each figure's plots are described in the figure registry ([`Spec`]): line plots of chosen columns against one
//! column, or a colour map of one column over two others (the stability maps). Fig. 3 shows the
//! tabulated averages as points on the fitted curves the linear model uses; the (U, phi0) map
//! carries the phi0(U) curve in use; Figs 3, 4 and the map say in their titles that the data are
//! ours, not the paper's. Files are written
//! to temporary names and renamed, like every output.

use std::path::Path;
use std::sync::Once;

use plotters::prelude::*;

mod map;

use super::figures::Figure;
use super::figures::schema::CsvSchema;
use crate::XtaskError;

const FONT: &[u8] = include_bytes!("../../../assets/DejaVuSans.ttf");

/// One plot of a figure, naming the CSV schema it reads.
pub enum Spec {
    /// y columns against an x column, one line each.
    Lines {
        /// The CSV file.
        csv: CsvSchema,
        /// The x column.
        x: &'static str,
        /// The y columns.
        ys: &'static [&'static str],
        /// The output stem.
        stem: &'static str,
        /// Points drawn over the lines (x column, then one column per line), when that file
        /// exists.
        overlay: Option<(CsvSchema, &'static [&'static str])>,
        /// A numeric column whose values name separate series (Fig. 23's phi*): each value gets
        /// its own line style and legend entry.
        group: Option<&'static str>,
    },
    /// A colour map of `z` over (`x`, `y`).
    Map {
        /// The CSV file.
        csv: CsvSchema,
        /// The x column.
        x: &'static str,
        /// The y column.
        y: &'static str,
        /// The coloured column.
        z: &'static str,
        /// The output stem.
        stem: &'static str,
        /// A curve drawn over the map (x, y columns), when that file exists.
        overlay: Option<(CsvSchema, &'static [&'static str])>,
    },
}

/// An overlay: the schema and the columns read from it.
type Overlay = Option<(CsvSchema, &'static [&'static str])>;

impl Spec {
    /// The file it reads, the columns it reads there (x first), and its overlay.
    pub fn reads(&self) -> (CsvSchema, Vec<&'static str>, Overlay) {
        match self {
            Spec::Lines {
                csv,
                x,
                ys,
                overlay,
                group,
                ..
            } => (
                *csv,
                std::iter::once(*x)
                    .chain(ys.iter().copied())
                    .chain(*group)
                    .collect(),
                *overlay,
            ),
            Spec::Map {
                csv,
                x,
                y,
                z,
                overlay,
                ..
            } => (*csv, vec![*x, *y, *z], *overlay),
        }
    }

    fn stem(&self) -> &'static str {
        match self {
            Spec::Lines { stem, .. } | Spec::Map { stem, .. } => stem,
        }
    }
}

/// Register the embedded font as "sans-serif" (once per process).
pub(crate) fn register_font() {
    static FONT_ONCE: Once = Once::new();
    FONT_ONCE.call_once(|| {
        let _ = plotters::style::register_font("sans-serif", FontStyle::Normal, FONT);
    });
}

/// Move a drawn plot from its temporary file to `path`, or report the drawing error for it.
pub(crate) fn publish(
    drawn: Result<(), String>,
    tmp: &Path,
    path: &Path,
) -> Result<(), XtaskError> {
    drawn.map_err(|message| XtaskError::Plot {
        path: path.to_owned(),
        message,
    })?;
    std::fs::rename(tmp, path).map_err(|source| XtaskError::Write {
        path: path.to_owned(),
        source,
    })
}

/// The drawing backend's message (the caller names the plot file).
pub(crate) fn drawing(e: impl std::fmt::Display) -> String {
    e.to_string()
}

/// Columns of a CSV written by the figures, read with the `csv` crate: a missing column or a
/// cell that is not a number (NaN, written for points without a value, is a number) is an error
/// naming the file, the row and the column.
fn columns(path: &Path, names: &[&str]) -> Result<Vec<Vec<f64>>, XtaskError> {
    let incomplete = |missing: String| XtaskError::Incomplete {
        path: path.to_owned(),
        missing,
    };
    let mut reader = csv::Reader::from_path(path).map_err(|e| incomplete(e.to_string()))?;
    let header = reader
        .headers()
        .map_err(|e| incomplete(e.to_string()))?
        .clone();
    let index: Vec<usize> = names
        .iter()
        .map(|n| {
            header
                .iter()
                .position(|h| h == *n)
                .ok_or_else(|| incomplete(format!("no column {n}")))
        })
        .collect::<Result<_, _>>()?;
    let mut out = vec![Vec::new(); names.len()];
    for (row, record) in reader.records().enumerate() {
        let record = record.map_err(|e| incomplete(e.to_string()))?;
        for ((column, &i), name) in out.iter_mut().zip(&index).zip(names) {
            let cell = record.get(i).unwrap_or("");
            let value = cell.parse().map_err(|_| {
                incomplete(format!(
                    "row {} column {name}: {cell:?} is not a number",
                    row + 2
                ))
            })?;
            column.push(value);
        }
    }
    Ok(out)
}

/// An axis title with symbol and unit for a CSV column: `U_mps` -> `U (m/s)`,
/// `vortex_Y_minus_Y0_m` -> `vortex: Y - Y0 (m)`; a name without a unit suffix is kept.
fn axis_label(column: &str) -> String {
    match column {
        "U_mps" => return "U (m/s)".into(),
        "P_unstable" => return "P(unstable)".into(),
        "P_equilibrium" => return "P(equilibrium exists)".into(),
        // a moment coefficient, not a length in metres
        c if c == "C_m" || c.ends_with("_C_m") => {
            return c.replace("_C_m", ": C_m").replace("_minus_", " - ");
        }
        _ => {}
    }
    const UNITS: [(&str, &str); 7] = [
        ("_Nm_per_m", "N m/m"),
        ("_N_per_m", "N/m"),
        ("_mps", "m/s"),
        ("_deg", "deg"),
        ("_rad", "rad"),
        ("_m", "m"),
        ("_s", "s"),
    ];
    let (stem, unit) = UNITS
        .iter()
        .find_map(|(suffix, unit)| column.strip_suffix(suffix).map(|stem| (stem, Some(*unit))))
        .unwrap_or((column, None));
    let stem = stem.replace("_minus_", " - ");
    let stem = ["vortex_", "quasi_", "linear_"]
        .iter()
        .find_map(|model| {
            stem.strip_prefix(model)
                .map(|rest| format!("{}: {rest}", model.trim_end_matches('_')))
        })
        .unwrap_or(stem);
    match unit {
        Some(unit) => format!("{stem} ({unit})"),
        None => stem,
    }
}

fn range(values: impl Iterator<Item = f64>) -> (f64, f64) {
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

pub(crate) const COLOURS: [RGBColor; 4] = [
    RGBColor(31, 119, 180),
    RGBColor(214, 39, 40),
    RGBColor(44, 160, 44),
    RGBColor(148, 103, 189),
];

/// The row indices of each value of the group column, in order of first appearance (one group of
/// all rows, value `None`, without a column).
fn group_members(column: Option<&Vec<f64>>, rows: usize) -> Vec<(Option<f64>, Vec<usize>)> {
    let Some(values) = column else {
        return vec![(None, (0..rows).collect())];
    };
    let mut groups: Vec<(Option<f64>, Vec<usize>)> = Vec::new();
    for (i, &v) in values.iter().enumerate() {
        match groups
            .iter_mut()
            .find(|(g, _)| g.is_some_and(|g| g.to_bits() == v.to_bits()))
        {
            Some((_, members)) => members.push(i),
            None => groups.push((Some(v), vec![i])),
        }
    }
    groups
}

/// The points (x, y) in runs of increasing x, a run ending where x falls back or a value is
/// missing (not finite).
fn increasing_runs(x: &[f64], y: &[f64]) -> Vec<Vec<(f64, f64)>> {
    let mut runs: Vec<Vec<(f64, f64)>> = vec![Vec::new()];
    for (&a, &b) in x.iter().zip(y) {
        let finite = a.is_finite() && b.is_finite();
        let falls_back = runs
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

fn draw<DB: DrawingBackend>(
    root: &DrawingArea<DB, plotters::coord::Shift>,
    spec: &Spec,
    data: &[Vec<f64>],
    intervals: &[Option<Vec<f64>>],
    overlay: Option<&[Vec<f64>]>,
    title: &str,
) -> Result<(), String>
where
    DB::ErrorType: 'static,
{
    root.fill(&WHITE).map_err(drawing)?;
    match spec {
        Spec::Lines { x, ys, group, .. } => {
            let xr = range(data[0].iter().copied());
            // the range holds the error bars too, so nothing is drawn outside the frame
            let bar_ends = intervals
                .iter()
                .enumerate()
                .filter_map(|(k, ci)| ci.as_ref().map(|ci| (k, ci)))
                .flat_map(|(k, ci)| data[k + 1].iter().zip(ci).flat_map(|(y, c)| [y - c, y + c]));
            let yr = range(data[1..=ys.len()].iter().flatten().copied().chain(bar_ends));
            let mut chart = ChartBuilder::on(root)
                .caption(title, ("sans-serif", 20))
                .margin(12)
                .x_label_area_size(40)
                .y_label_area_size(70)
                .build_cartesian_2d(xr.0..xr.1, yr.0..yr.1)
                .map_err(drawing)?;
            chart
                .configure_mesh()
                .x_desc(axis_label(x))
                .y_desc(
                    ys.iter()
                        .map(|y| axis_label(y))
                        .collect::<Vec<_>>()
                        .join(", "),
                )
                .label_style(("sans-serif", 14))
                .draw()
                .map_err(drawing)?;
            for (k, name) in ys.iter().enumerate() {
                let colour = COLOURS[k % COLOURS.len()];
                // one line per group value (all one group without a group column), and within
                // it one per run of increasing x: separate series and gaps are never joined
                let groups = group_members(group.map(|_| &data[ys.len() + 1]), data[0].len());
                for (gi, (value, members)) in groups.iter().enumerate() {
                    let xs: Vec<f64> = members.iter().map(|&i| data[0][i]).collect();
                    let yv: Vec<f64> = members.iter().map(|&i| data[k + 1][i]).collect();
                    let label = match (group, value) {
                        (Some(g), Some(v)) => {
                            format!("{}, {} = {v}", axis_label(name), axis_label(g))
                        }
                        _ => axis_label(name),
                    };
                    for (i, run) in increasing_runs(&xs, &yv).into_iter().enumerate() {
                        let style = colour.stroke_width(2);
                        let series = if gi == 0 {
                            chart.draw_series(LineSeries::new(run, style))
                        } else {
                            chart.draw_series(DashedLineSeries::new(
                                run,
                                4 * gi as u32 + 2,
                                4,
                                style,
                            ))
                        }
                        .map_err(drawing)?;
                        if i == 0 {
                            let dash = gi;
                            series.label(label.clone()).legend(move |(x, y)| {
                                if dash == 0 {
                                    PathElement::new(vec![(x, y), (x + 20, y)], style)
                                } else {
                                    PathElement::new(vec![(x, y), (x + 8, y)], style)
                                }
                            });
                        }
                    }
                }
                if let Some(Some(ci)) = intervals.get(k) {
                    let bars = data[0]
                        .iter()
                        .zip(&data[k + 1])
                        .zip(ci)
                        .filter(|((a, b), c)| a.is_finite() && b.is_finite() && c.is_finite())
                        .map(|((a, b), c)| {
                            PathElement::new(vec![(*a, b - c), (*a, b + c)], colour.stroke_width(1))
                        });
                    chart.draw_series(bars).map_err(drawing)?;
                }
            }
            if let Some(points) = overlay {
                // the tabulated values the curves were fitted to, same colours
                for k in 1..points.len() {
                    let colour = COLOURS[(k - 1) % COLOURS.len()];
                    let marks = points[0]
                        .iter()
                        .zip(&points[k])
                        .filter(|(a, b)| a.is_finite() && b.is_finite())
                        .map(|(a, b)| Circle::new((*a, *b), 4, colour.filled()));
                    chart.draw_series(marks).map_err(drawing)?;
                }
            }
            chart
                .configure_series_labels()
                .background_style(WHITE.mix(0.8))
                .border_style(BLACK)
                .label_font(("sans-serif", 14))
                .draw()
                .map_err(drawing)?;
        }
        Spec::Map { x, y, z, .. } => {
            map::draw_map(root, (x, y, z), data, overlay, title)?;
        }
    }
    root.present().map_err(drawing)
}

/// Draw every plot of `figure` from its CSVs in `out`; returns the files written. A plotted
/// file that is missing is an error; an overlay whose file is missing (the phi0 curve when Fig. 4
/// was not run) is left out.
pub fn plot_figure(out: &Path, figure: &Figure) -> Result<Vec<String>, XtaskError> {
    register_font();
    let (id, title) = (figure.id, figure.title);
    let mut files = Vec::new();
    for spec in figure.plots {
        let (csv, names, overlay) = spec.reads();
        let data = columns(&out.join(csv.file), &names)?;
        // the 95 % half-widths of the plotted y columns, where the file has them
        let intervals: Vec<Option<Vec<f64>>> = match spec {
            Spec::Lines { ys, .. } => ys
                .iter()
                .map(|y| {
                    let ci = format!("{y}_ci95");
                    csv.columns
                        .contains(&ci.as_str())
                        .then(|| columns(&out.join(csv.file), &[ci.as_str()]))
                        .transpose()
                        .map(|c| c.and_then(|mut c| c.pop()))
                })
                .collect::<Result<_, _>>()?,
            Spec::Map { .. } => Vec::new(),
        };
        let overlay = overlay
            .filter(|(o, _)| out.join(o.file).exists())
            .map(|(o, names)| columns(&out.join(o.file), names))
            .transpose()?;
        let caption = match id {
            "3" | "4" | "map" => {
                format!("Fig. {id}: {title} [our data, not the paper's]")
            }
            _ => format!("Fig. {id}: {title}"),
        };
        let stem = spec.stem();
        let svg_name = format!("{stem}.svg");
        let svg_tmp = out.join(format!(".{svg_name}.tmp"));
        let svg = SVGBackend::new(&svg_tmp, (900, 560)).into_drawing_area();
        let drawn = draw(&svg, spec, &data, &intervals, overlay.as_deref(), &caption);
        drop(svg);
        publish(drawn, &svg_tmp, &out.join(&svg_name))?;
        let png_name = format!("{stem}.png");
        let png_tmp = out.join(format!(".{stem}.tmp.png"));
        let png = BitMapBackend::new(&png_tmp, (900, 560)).into_drawing_area();
        let drawn = draw(&png, spec, &data, &intervals, overlay.as_deref(), &caption);
        drop(png);
        publish(drawn, &png_tmp, &out.join(&png_name))?;
        files.push(svg_name);
        files.push(png_name);
    }
    Ok(files)
}

#[cfg(test)]
mod tests {
    use super::axis_label;

    #[test]
    fn a_group_column_splits_the_rows_by_value_in_order_of_appearance() {
        let g = vec![30.0, 30.0, 40.0, 35.0, 40.0];
        let groups = super::group_members(Some(&g), 5);
        let got: Vec<(Option<f64>, Vec<usize>)> = groups;
        assert_eq!(
            got,
            vec![
                (Some(30.0), vec![0, 1]),
                (Some(40.0), vec![2, 4]),
                (Some(35.0), vec![3])
            ]
        );
        assert_eq!(super::group_members(None, 3), vec![(None, vec![0, 1, 2])]);
    }

    #[test]
    fn separate_series_and_gaps_are_not_joined() {
        let x = [1.0, 2.0, 3.0, 1.0, 2.0, f64::NAN, 3.0];
        let y = [0.0; 7];
        let runs = super::increasing_runs(&x, &y);
        let xs: Vec<Vec<f64>> = runs
            .iter()
            .map(|r| r.iter().map(|p| p.0).collect())
            .collect();
        assert_eq!(xs, vec![vec![1.0, 2.0, 3.0], vec![1.0, 2.0], vec![3.0]]);
    }

    #[test]
    fn axis_titles_carry_symbol_and_unit() {
        assert_eq!(axis_label("U_mps"), "U (m/s)");
        assert_eq!(axis_label("R_c_m"), "R_c (m)");
        assert_eq!(axis_label("C_m"), "C_m");
        assert_eq!(axis_label("vortex_C_m"), "vortex: C_m");
        assert_eq!(axis_label("phi0_deg"), "phi0 (deg)");
        assert_eq!(axis_label("vortex_Y_minus_Y0_m"), "vortex: Y - Y0 (m)");
        assert_eq!(axis_label("phi_minus_phi0_rad"), "phi - phi0 (rad)");
        assert_eq!(axis_label("M1_Nm_per_m"), "M1 (N m/m)");
        assert_eq!(axis_label("time_s"), "time (s)");
        assert_eq!(axis_label("C_d"), "C_d");
        assert_eq!(axis_label("Lambda"), "Lambda");
    }
}
