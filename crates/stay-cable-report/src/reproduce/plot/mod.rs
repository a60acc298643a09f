//! Plots of the figures' CSV data as SVG and PNG (plotters, with the embedded DejaVu Sans font,
//! `crates/stay-cable-report/assets/DejaVuSans-LICENSE.txt`, so no system fontconfig is needed).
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

mod axes;
mod lines;
mod map;

pub(crate) use axes::legend;
pub(crate) use lines::{COLOURS, solid_line};

use super::figures::Figure;
use super::figures::schema::CsvSchema;
use crate::ReportError;

const FONT: &[u8] = include_bytes!("../../../assets/DejaVuSans.ttf");

/// One plot of a figure, naming the CSV schema it reads.
#[derive(Clone, Copy)]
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
        /// A column whose values (numbers such as Fig. 23's phi*, or text such as a body's name)
        /// name separate series: each value gets its own line style and legend entry.
        group: Option<&'static str>,
        /// The plot's own title, in place of the figure's (a figure with several plots).
        plot_title: Option<&'static str>,
        /// The y axis.
        y_scale: YScale,
        /// Only the rows whose text columns hold these values (every row when empty): one study
        /// of the convergence file.
        rows_where: &'static [(&'static str, &'static str)],
    },
    /// Phase portraits: for each (x, y) pair of columns, y against x in the order recorded.
    Phase {
        /// The CSV file.
        csv: CsvSchema,
        /// The (x, y) column pairs, one curve each.
        pairs: &'static [(&'static str, &'static str)],
        /// The output stem.
        stem: &'static str,
        /// The plot's own title, in place of the figure's (a figure with several plots).
        plot_title: Option<&'static str>,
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
        /// The plot's own title, in place of the figure's (a figure with several plots).
        plot_title: Option<&'static str>,
    },
}

/// The y axis of a line plot.
#[derive(Clone, Copy, Debug, PartialEq, Eq)]
pub enum YScale {
    /// Linear, over the values' range with 3 % margins.
    Linear,
    /// Logarithmic, six decades below the largest value (spectra); smaller values end the line.
    Log,
    /// The magnitudes |y| on a logarithmic axis: a growing or decaying oscillation shows its
    /// envelope as a straight line whose slope is the rate (the linear histories).
    LogMagnitude,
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
            Spec::Phase { csv, pairs, .. } => (
                *csv,
                pairs.iter().flat_map(|(x, y)| [*x, *y]).collect(),
                None,
            ),
        }
    }

    /// This plot with its own title `plot_title` (after "Fig. N: ") in place of the figure's.
    pub const fn titled(mut self, plot_title: &'static str) -> Self {
        match &mut self {
            Spec::Lines { plot_title: s, .. }
            | Spec::Phase { plot_title: s, .. }
            | Spec::Map { plot_title: s, .. } => *s = Some(plot_title),
        }
        self
    }

    /// This line plot with `overlay`'s points drawn over it (other plots are returned as they
    /// are).
    pub const fn with_overlay(mut self, overlay: (CsvSchema, &'static [&'static str])) -> Self {
        if let Spec::Lines { overlay: o, .. } = &mut self {
            *o = Some(overlay);
        }
        self
    }

    /// This line plot with the y axis `scale` (other plots are returned as they are).
    pub const fn with_y_scale(mut self, scale: YScale) -> Self {
        if let Spec::Lines { y_scale, .. } = &mut self {
            *y_scale = scale;
        }
        self
    }

    fn stem(&self) -> &'static str {
        match self {
            Spec::Lines { stem, .. } | Spec::Phase { stem, .. } | Spec::Map { stem, .. } => stem,
        }
    }

    fn plot_title(&self) -> Option<&'static str> {
        match self {
            Spec::Lines { plot_title, .. }
            | Spec::Phase { plot_title, .. }
            | Spec::Map { plot_title, .. } => *plot_title,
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
) -> Result<(), ReportError> {
    drawn.map_err(|message| ReportError::Plot {
        path: path.to_owned(),
        message,
    })?;
    std::fs::rename(tmp, path).map_err(|source| ReportError::Write {
        path: path.to_owned(),
        source,
    })
}

/// The drawing backend's message (the caller names the plot file).
pub(crate) fn drawing(e: impl std::fmt::Display) -> String {
    e.to_string()
}

/// The rows of a CSV written by the figures whose text columns equal the given values (every row
/// without a filter), read with the `csv` crate. A missing column or a cell that is not a number
/// where one is asked for (NaN, written for points without a value, is a number) is an error
/// naming the file, the row and the column.
struct Rows<'a> {
    path: &'a Path,
    header: csv::StringRecord,
    /// The kept rows with their line numbers in the file.
    records: Vec<(usize, csv::StringRecord)>,
}

impl<'a> Rows<'a> {
    fn read(path: &'a Path, filter: &[(&str, &str)]) -> Result<Self, ReportError> {
        let mut reader =
            csv::Reader::from_path(path).map_err(|e| incomplete(path, e.to_string()))?;
        let header = reader
            .headers()
            .map_err(|e| incomplete(path, e.to_string()))?
            .clone();
        let mut rows = Self {
            path,
            header,
            records: Vec::new(),
        };
        let filter: Vec<(usize, &str)> = filter
            .iter()
            .map(|(column, value)| rows.index(column).map(|i| (i, *value)))
            .collect::<Result<_, _>>()?;
        for (row, record) in reader.records().enumerate() {
            let record = record.map_err(|e| incomplete(path, e.to_string()))?;
            if filter
                .iter()
                .all(|(i, value)| record.get(*i) == Some(*value))
            {
                rows.records.push((row + 2, record));
            }
        }
        Ok(rows)
    }

    fn index(&self, name: &str) -> Result<usize, ReportError> {
        self.header
            .iter()
            .position(|h| h == name)
            .ok_or_else(|| incomplete(self.path, format!("no column {name}")))
    }

    /// The cells of the columns `names` as numbers.
    fn numbers(&self, names: &[&str]) -> Result<Vec<Vec<f64>>, ReportError> {
        names
            .iter()
            .map(|name| {
                let i = self.index(name)?;
                self.records
                    .iter()
                    .map(|(line, record)| {
                        let cell = record.get(i).unwrap_or("");
                        cell.parse().map_err(|_| {
                            incomplete(
                                self.path,
                                format!("row {line} column {name}: {cell:?} is not a number"),
                            )
                        })
                    })
                    .collect()
            })
            .collect()
    }

    /// The cells of the column `name` as text.
    fn text(&self, name: &str) -> Result<Vec<String>, ReportError> {
        let i = self.index(name)?;
        Ok(self
            .records
            .iter()
            .map(|(_, record)| record.get(i).unwrap_or("").to_owned())
            .collect())
    }
}

fn incomplete(path: &Path, missing: String) -> ReportError {
    ReportError::Incomplete {
        path: path.to_owned(),
        missing,
    }
}

/// An axis title with symbol and unit for a CSV column: `U_mps` -> `U (m/s)`,
/// `vortex_Y_minus_Y0_m` -> `vortex: Y - Y0 (m)`; a name without a unit suffix is kept.
fn axis_label(column: &str) -> String {
    match column {
        "U_mps" => return "U (m/s)".into(),
        "time_step_R_over_U" => return "Delta T (R/U)".into(),
        "shedding_rules" => return "shedding rules".into(),
        "P_unstable" => return "P(unstable)".into(),
        "P_equilibrium" => return "P(equilibrium exists)".into(),
        "cf_sqrt_Re_D" => return "c_f sqrt(Re_D)".into(),
        "thickness_mm" => return "film thickness (mm)".into(),
        "upper_phi_deg" => return "upper rivulet angle (deg)".into(),
        "upper_mass_kg_per_m" => return "upper rivulet water (kg/m)".into(),
        "frictionless_phi0_deg" => return "frictionless phi0 (deg)".into(),
        "rain_mm_per_h" => return "rain intensity (mm/h)".into(),
        "phi0_p05_deg" => return "phi0, 5 % quantile (deg)".into(),
        "phi0_median_deg" => return "phi0, median (deg)".into(),
        "phi0_p95_deg" => return "phi0, 95 % quantile (deg)".into(),
        "stability_index_with_film_rivulet" => return "Lambda with the film's rivulet".into(),
        "stable_cycle_phi_rad" => return "stable cycle: half-range (rad)".into(),
        "unstable_cycle_phi_rad" => return "unstable cycle, bracketed: half-range (rad)".into(),
        "stable_equilibrium_rad" => return "equilibrium, linearly stable: half-range (rad)".into(),
        "unstable_equilibrium_rad" => {
            return "equilibrium, linearly unstable: half-range (rad)".into();
        }
        "stable_cycle_Y_mm" => return "stable cycle: half-range (mm)".into(),
        "stable_equilibrium_mm" => return "equilibrium, linearly stable: half-range (mm)".into(),
        "unstable_equilibrium_mm" => {
            return "equilibrium, linearly unstable: half-range (mm)".into();
        }
        // a moment coefficient, not a length in metres
        c if c == "C_m" || c.ends_with("_C_m") => {
            return c.replace("_C_m", ": C_m").replace("_minus_", " - ");
        }
        _ => {}
    }
    const UNITS: [(&str, &str); 10] = [
        ("_Hz", "Hz"),
        ("_kg_per_m", "kg/m"),
        ("_mm", "mm"),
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
    let stem = stem
        .replace("_minus_", " - ")
        .replace("_amplitude", " amplitude");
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

/// What one plot draws, read from its files.
struct Series<'a> {
    /// The numeric columns the spec reads, in its order (the group column left out).
    data: &'a [Vec<f64>],
    /// The group column's cells, when the spec has one.
    groups: Option<&'a [String]>,
    /// The 95 % half-widths of each y column, where the file has them.
    intervals: &'a [Option<Vec<f64>>],
    /// The overlay's columns, when its file exists.
    overlay: Option<&'a [Vec<f64>]>,
}

fn draw<DB: DrawingBackend>(
    root: &DrawingArea<DB, plotters::coord::Shift>,
    spec: &Spec,
    series: &Series<'_>,
    title: &str,
) -> Result<(), String>
where
    DB::ErrorType: 'static,
{
    root.fill(&WHITE).map_err(drawing)?;
    let data = series.data;
    match spec {
        Spec::Lines {
            x,
            ys,
            group,
            y_scale,
            ..
        } => {
            let plot = lines::LinePlot {
                x,
                ys,
                group: group.zip(series.groups),
                data,
                intervals: series.intervals,
                overlay: series.overlay,
                y_scale: *y_scale,
            };
            lines::draw_lines(root, &plot, title)?;
        }
        Spec::Phase { pairs, .. } => lines::draw_phase(root, pairs, data, title)?,
        Spec::Map { x, y, z, .. } => {
            map::draw_map(root, (x, y, z), data, series.overlay, title)?;
        }
    }
    root.present().map_err(drawing)
}

/// Draw every plot of `figure` from its CSVs in `out`; returns the files written. A plotted
/// file that is missing is an error; an overlay whose file is missing (the phi0 curve when Fig. 4
/// was not run) is left out.
pub fn plot_figure(out: &Path, figure: &Figure) -> Result<Vec<String>, ReportError> {
    register_font();
    let (id, title) = (figure.id, figure.title);
    let mut files = Vec::new();
    for spec in figure.plots {
        let (csv, names, overlay) = spec.reads();
        let path = out.join(csv.file);
        let (filter, group) = match spec {
            Spec::Lines {
                rows_where, group, ..
            } => (*rows_where, *group),
            Spec::Phase { .. } | Spec::Map { .. } => (&[][..], None),
        };
        let rows = Rows::read(&path, filter)?;
        // the group column is text (a body's name) or a number (phi*), named as written
        let numeric: Vec<&str> = names.into_iter().filter(|n| Some(*n) != group).collect();
        let data = rows.numbers(&numeric)?;
        let groups = group.map(|g| rows.text(g)).transpose()?;
        // the error bars of the plotted y columns, where the file has them: a 95 % half-width
        // (`_ci95`) or the half-width of a bracket (`_bracket_half`)
        let intervals: Vec<Option<Vec<f64>>> = match spec {
            Spec::Lines { ys, .. } => ys
                .iter()
                .map(|y| {
                    let bar = [format!("{y}_ci95"), format!("{y}_bracket_half")]
                        .into_iter()
                        .find(|c| csv.columns.contains(&c.as_str()));
                    bar.map(|c| rows.numbers(&[c.as_str()]))
                        .transpose()
                        .map(|c| c.and_then(|mut c| c.pop()))
                })
                .collect::<Result<_, _>>()?,
            Spec::Phase { .. } | Spec::Map { .. } => Vec::new(),
        };
        let overlay = overlay
            .filter(|(o, _)| out.join(o.file).exists())
            .map(|(o, names)| {
                let path = out.join(o.file);
                Rows::read(&path, &[])?.numbers(names)
            })
            .transpose()?;
        let series = Series {
            data: &data,
            groups: groups.as_deref(),
            intervals: &intervals,
            overlay: overlay.as_deref(),
        };
        let caption = match (id, spec.plot_title()) {
            ("3" | "4" | "map", _) => {
                format!("Fig. {id}: {title} [our data, not the paper's]")
            }
            (_, Some(plot_title)) => format!("Fig. {id}: {plot_title}"),
            (_, None) => format!("Fig. {id}: {title}"),
        };
        let stem = spec.stem();
        let svg_name = format!("{stem}.svg");
        let svg_tmp = out.join(format!(".{svg_name}.tmp"));
        let svg = SVGBackend::new(&svg_tmp, (900, 560)).into_drawing_area();
        let drawn = draw(&svg, spec, &series, &caption);
        drop(svg);
        publish(drawn, &svg_tmp, &out.join(&svg_name))?;
        let png_name = format!("{stem}.png");
        let png_tmp = out.join(format!(".{stem}.tmp.png"));
        let png = BitMapBackend::new(&png_tmp, (900, 560)).into_drawing_area();
        let drawn = draw(&png, spec, &series, &caption);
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
        assert_eq!(axis_label("frequency_Hz"), "frequency (Hz)");
        assert_eq!(axis_label("time_step_R_over_U"), "Delta T (R/U)");
        assert_eq!(
            axis_label("vortex_Y_amplitude_m"),
            "vortex: Y amplitude (m)"
        );
    }
}
