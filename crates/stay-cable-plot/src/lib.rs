//! Plots of CSV data as SVG and PNG: the stay-cable project's plotting layer. A figure says what
//! to draw, as a [`Spec`] naming its CSV files and columns; this crate reads those files and
//! draws them with plotters and the embedded DejaVu Sans font
//! (`crates/stay-cable-plot/assets/DejaVuSans-LICENSE.txt`), so no system fontconfig is needed.
//!
//! Plots are rendered in memory ([`render`], [`render_chart`]) and returned as bytes: the caller
//! writes them, atomically, with the rest of its outputs; this crate writes no file.
//!
//! The kinds of plot: line plots of chosen columns against one column, with error bars from
//! `_ci95` columns, overlaid points and guides (start-up windows, means with their intervals,
//! marked frequencies and validity limits, read from a guides file with [`GUIDE_COLUMNS`]);
//! phase portraits; colour maps of one column over two others with contour lines and a colour
//! bar; closed shapes with named points; panels of any of these under one title; and a plain
//! chart of given runs of points with horizontal reference levels ([`Chart`]).
//!
//! ```
//! use stay_cable_plot::{CsvSchema, Spec, YScale, lines, render};
//!
//! const DATA: CsvSchema = CsvSchema { file: "decay.csv", columns: &["time_s", "X_mm"] };
//! const PLOT: Spec = lines(DATA, "time_s", &["X_mm"], "decay").with_y_scale(YScale::Log);
//! let folder = std::env::temp_dir().join(format!("stay-cable-plot-doc-{}", std::process::id()));
//! std::fs::create_dir_all(&folder)?;
//! std::fs::write(folder.join("decay.csv"), "time_s,X_mm\n0,1\n1,0.5\n2,0.25\n")?;
//! let files = render(&folder, &PLOT, "A decay")?;
//! assert_eq!(files[0].name, "decay.svg");
//! assert!(String::from_utf8_lossy(&files[0].bytes).contains("A decay"));
//! assert_eq!(&files[1].bytes[1..4], b"PNG");
//! # std::fs::remove_dir_all(&folder)?;
//! # Ok::<(), Box<dyn std::error::Error>>(())
//! ```

use std::path::{Path, PathBuf};
use std::sync::Once;

use plotters::prelude::*;

mod axes;
mod chart;
mod colour_bar;
mod contour;
mod guides;
mod key;
mod labels;
mod lines;
mod map;
mod markers;
mod phase;
mod rows;
mod shape;
mod spec;
mod style;

pub use chart::{Chart, ChartLevel, ChartSeries, LevelStyle, render_chart};
pub use guides::{GUIDE_COLUMNS, GuideKind};
use labels::axis_label;
use rows::Rows;
pub use spec::{Contour, CsvSchema, Levels, Marks, Spec, YScale, lines, map, panels};

/// Why a plot could not be drawn.
#[derive(Debug, thiserror::Error)]
pub enum PlotError {
    /// A file the plot reads is missing, unreadable, or lacks what the plot draws.
    #[error("{path}: {problem}")]
    Data {
        /// The file.
        path: PathBuf,
        /// What is wrong with it, in words.
        problem: String,
    },
    /// The drawing itself failed.
    #[error("plot {name}: {message}")]
    Draw {
        /// The plot's file name.
        name: String,
        /// The drawing backend's message.
        message: String,
    },
}

/// One rendered file: its name (the plot's stem with `.svg` or `.png`) and contents.
#[derive(Debug, Clone)]
pub struct RenderedFile {
    /// The file name.
    pub name: String,
    /// The file's bytes.
    pub bytes: Vec<u8>,
}

const FONT: &[u8] = include_bytes!("../assets/DejaVuSans.ttf");

/// Register the embedded font as "sans-serif" (once per process).
fn register_font() {
    static FONT_ONCE: Once = Once::new();
    FONT_ONCE.call_once(|| {
        let _ = plotters::style::register_font("sans-serif", FontStyle::Normal, FONT);
    });
}

/// The drawing backend's message (the caller names the plot).
fn drawing(e: impl std::fmt::Display) -> String {
    e.to_string()
}

/// Something drawn the same way on any backend: a plot spec with its data, or a chart.
trait Drawable {
    /// Draw on `root`.
    fn draw_on<DB: DrawingBackend>(
        &self,
        root: &DrawingArea<DB, plotters::coord::Shift>,
    ) -> Result<(), String>
    where
        DB::ErrorType: 'static;
}

/// `drawable` rendered as `stem.svg` and `stem.png` of `size` pixels.
fn render_both(
    stem: &str,
    size: (u32, u32),
    drawable: &impl Drawable,
) -> Result<Vec<RenderedFile>, PlotError> {
    register_font();
    let failed = |name: &str| {
        let name = name.to_owned();
        move |message| PlotError::Draw { name, message }
    };
    let svg_name = format!("{stem}.svg");
    let mut svg = String::new();
    {
        let root = SVGBackend::with_string(&mut svg, size).into_drawing_area();
        drawable.draw_on(&root).map_err(failed(&svg_name))?;
    }
    let png_name = format!("{stem}.png");
    let (width, height) = size;
    let mut pixels = vec![0_u8; 3 * width as usize * height as usize];
    {
        let root = BitMapBackend::with_buffer(&mut pixels, size).into_drawing_area();
        drawable.draw_on(&root).map_err(failed(&png_name))?;
    }
    let mut png = Vec::new();
    image::ImageEncoder::write_image(
        image::codecs::png::PngEncoder::new(&mut png),
        &pixels,
        width,
        height,
        image::ColorType::Rgb8,
    )
    .map_err(|e| failed(&png_name)(e.to_string()))?;
    Ok(vec![
        RenderedFile {
            name: svg_name,
            bytes: svg.into_bytes(),
        },
        RenderedFile {
            name: png_name,
            bytes: png,
        },
    ])
}

/// What one plot draws, read from its files.
struct Series {
    /// The numeric columns the spec reads, in its order (the group column left out).
    data: Vec<Vec<f64>>,
    /// The group column's cells, when the spec has one.
    groups: Option<Vec<String>>,
    /// The cells of the column that notes what each group is, when the spec has one.
    group_notes: Option<Vec<String>>,
    /// The 95 % half-widths of each y column, where the file has them.
    intervals: Vec<Option<Vec<f64>>>,
    /// The overlay's columns, when its file exists.
    overlay: Option<Vec<Vec<f64>>>,
    /// The 95 % half-widths of the overlay's y columns, where its file has them (`_ci95`).
    overlay_intervals: Vec<Option<Vec<f64>>>,
    /// The names of a shape's points (the first column of its points file).
    point_names: Option<Vec<String>>,
    /// A line plot's guides, when its guides file exists.
    guides: Vec<guides::Guide>,
}

/// Read what the single plot `spec` draws from its files in `out`.
fn load(out: &Path, spec: &Spec) -> Result<Series, PlotError> {
    let Some((csv, names, overlay)) = spec.reads().into_iter().next() else {
        return Err(incomplete_plot(out, spec));
    };
    let path = out.join(csv.file);
    let (filter, (group, group_values, group_note), (from, until), guides_file) = match spec {
        Spec::Lines {
            rows_where,
            group,
            group_values,
            group_note,
            from,
            until,
            guides,
            ..
        } => (
            *rows_where,
            (*group, *group_values, *group_note),
            (*from, *until),
            *guides,
        ),
        _ => (&[][..], (None, &[][..], None), (None, None), None),
    };
    let guides = match guides_file.map(|g| out.join(g.file)) {
        Some(path) if path.exists() => guides::read(&path)?,
        _ => Vec::new(),
    };
    let mut rows = Rows::read(&path, filter)?;
    if let (Some(group), false) = (group, group_values.is_empty()) {
        rows.keep_values(group, group_values)?;
    }
    if let (true, Some(x)) = (from.is_some() || until.is_some(), names.first()) {
        let window = (
            from.unwrap_or(f64::NEG_INFINITY),
            until.unwrap_or(f64::INFINITY),
        );
        rows.keep_within(x, window)?;
    }
    let last_part = match spec {
        Spec::Phase { last_part, .. } => *last_part,
        Spec::Lines {
            last_part: Some(fraction),
            x,
            ..
        } => Some((*x, *fraction)),
        _ => None,
    };
    if let Some((column, fraction)) = last_part {
        rows.keep_last_part(column, fraction)?;
    }
    // the group column is text (a body's name) or a number (phi*), named as written
    let numeric: Vec<&str> = names
        .into_iter()
        .filter(|n| Some(*n) != group && Some(*n) != group_note)
        .collect();
    let data = rows.numbers(&numeric)?;
    let groups = group.map(|g| rows.text(g)).transpose()?;
    let group_notes = group_note.map(|g| rows.text(g)).transpose()?;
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
        _ => Vec::new(),
    };
    // a shape's points file starts with the points' names
    let named = matches!(spec, Spec::Shape { .. });
    let mut point_names = None;
    let mut overlay_intervals = Vec::new();
    let overlay = overlay
        .filter(|(o, _)| out.join(o.file).exists())
        .map(|(o, names)| {
            let path = out.join(o.file);
            let rows = Rows::read(&path, &[])?;
            match (named, names.split_first()) {
                (true, Some((label, numbers))) => {
                    point_names = Some(rows.text(label)?);
                    rows.numbers(numbers)
                }
                _ => {
                    // the points' error bars, for each y column (after the x column)
                    for y in names.iter().skip(1) {
                        let bar = format!("{y}_ci95");
                        overlay_intervals.push(if rows.has(&bar) {
                            rows.numbers(&[bar.as_str()])?.pop()
                        } else {
                            None
                        });
                    }
                    rows.numbers(names)
                }
            }
        })
        .transpose()?;
    Ok(Series {
        data,
        groups,
        group_notes,
        intervals,
        overlay,
        overlay_intervals,
        point_names,
        guides,
    })
}

/// A panel figure nested in a panel figure (the registry's test keeps them out).
fn incomplete_plot(out: &Path, spec: &Spec) -> PlotError {
    PlotError::Data {
        path: out.join(spec.stem()),
        problem: "a single plot (a panel figure cannot be a panel)".to_owned(),
    }
}

/// Draw the single plot `spec` from `series` in `root`.
fn draw_part<DB: DrawingBackend>(
    root: &DrawingArea<DB, plotters::coord::Shift>,
    spec: &Spec,
    series: &Series,
    title: &str,
) -> Result<(), String>
where
    DB::ErrorType: 'static,
{
    let data = &series.data;
    match spec {
        Spec::Lines {
            x,
            ys,
            group,
            y_scale,
            colour_by_quantity,
            y_title,
            group_offset,
            ..
        } => {
            let plot = lines::LinePlot {
                x,
                ys,
                y_title: *y_title,
                group_offset: *group_offset,
                colour_by_quantity: *colour_by_quantity,
                group: group.zip(series.groups.as_deref()),
                group_notes: series.group_notes.as_deref(),
                data,
                intervals: &series.intervals,
                overlay: series.overlay.as_deref(),
                overlay_intervals: &series.overlay_intervals,
                y_scale: *y_scale,
                guides: &series.guides,
            };
            lines::draw_lines(root, &plot, title)
        }
        Spec::Phase { pairs, .. } => phase::draw_phase(root, pairs, data, title),
        Spec::Map {
            x,
            y,
            z,
            contours,
            fill,
            marks,
            ..
        } => {
            let plot = map::MapPlot {
                names: (x, y, z),
                data,
                contours,
                fill: *fill,
                marks: *marks,
                overlay: series.overlay.as_deref(),
            };
            map::draw_map(root, &plot, title)
        }
        Spec::Shape { x, y, .. } => {
            let plot = shape::ShapePlot {
                names: (x, y),
                contour: data,
                points: series.point_names.as_deref().zip(series.overlay.as_deref()),
            };
            shape::draw_shape(root, &plot, title)
        }
        Spec::Panels { .. } => Err("a panel figure cannot be a panel".to_owned()),
    }
}

/// The height of a panel figure's title strip, pixels.
const TITLE_STRIP: u32 = 34;

/// Draw `spec` (its parts read into `loaded`) with the caption `title`: a single plot fills
/// `root`; panels share it under one title, each titled with its own.
fn draw<DB: DrawingBackend>(
    root: &DrawingArea<DB, plotters::coord::Shift>,
    spec: &Spec,
    loaded: &[Series],
    title: &str,
) -> Result<(), String>
where
    DB::ErrorType: 'static,
{
    root.fill(&WHITE).map_err(drawing)?;
    match spec {
        Spec::Panels {
            panels, columns, ..
        } => {
            let (strip, body) = root.split_vertically(TITLE_STRIP);
            strip.titled(title, ("sans-serif", 20)).map_err(drawing)?;
            let columns = (*columns).max(1);
            let rows = panels.len().div_ceil(columns);
            let areas = body.split_evenly((rows, columns));
            for ((panel, series), area) in panels.iter().zip(loaded).zip(&areas) {
                draw_part(area, panel, series, panel.plot_title().unwrap_or(""))?;
            }
        }
        _ => {
            if let Some(series) = loaded.first() {
                draw_part(root, spec, series, title)?;
            }
        }
    }
    root.present().map_err(drawing)
}

/// The pixel size of a plot: a panel figure grows with its rows.
fn size(spec: &Spec) -> (u32, u32) {
    match spec {
        Spec::Panels {
            panels, columns, ..
        } => {
            let columns = (*columns).max(1);
            let rows = panels.len().div_ceil(columns) as u32;
            let width = if columns > 1 { 1400 } else { 900 };
            (width, TITLE_STRIP + rows * 380)
        }
        _ => (900, 560),
    }
}

/// A spec with its data read, ready to draw under its caption.
struct Loaded<'a> {
    spec: &'a Spec,
    parts: Vec<Series>,
    caption: &'a str,
}

impl Drawable for Loaded<'_> {
    fn draw_on<DB: DrawingBackend>(
        &self,
        root: &DrawingArea<DB, plotters::coord::Shift>,
    ) -> Result<(), String>
    where
        DB::ErrorType: 'static,
    {
        draw(root, self.spec, &self.parts, self.caption)
    }
}

/// Render the plot `spec` from its CSV files in `folder` under the title `caption`: its SVG and
/// its PNG, named by the spec's stem. A plotted file that is missing is an error; an overlay or
/// a guides file that is missing (the phi0 curve when Fig. 4 was not run) is left out.
///
/// # Errors
/// [`PlotError::Data`] naming a file the plot reads and what is wrong with it;
/// [`PlotError::Draw`] when the drawing fails.
pub fn render(folder: &Path, spec: &Spec, caption: &str) -> Result<Vec<RenderedFile>, PlotError> {
    let parts: Vec<Series> = spec
        .parts()
        .iter()
        .map(|part| load(folder, part))
        .collect::<Result<_, _>>()?;
    let loaded = Loaded {
        spec,
        parts,
        caption,
    };
    render_both(spec.stem(), size(spec), &loaded)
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

    #[test]
    fn statistics_of_one_quantity_are_titled_by_it_once() {
        use super::axes::common_title;
        assert_eq!(
            common_title(&["phi0_p05_deg", "phi0_median_deg", "phi0_p95_deg"]),
            axis_label("phi0_deg")
        );
        // different quantities keep their names
        assert_eq!(
            common_title(&["X_minus_X0_mm", "Y_minus_Y0_mm"]),
            "X - X0 (mm), Y - Y0 (mm)"
        );
    }
}
