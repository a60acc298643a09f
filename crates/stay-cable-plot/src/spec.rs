//! The plots a figure declares: line plots, phase portraits, maps and multi-panel figures, with
//! their builders (the figure registry writes them as constants).

/// One CSV file a plot reads: its name in the data folder and its header (units in the names).
#[derive(Debug, Clone, Copy, PartialEq, Eq)]
pub struct CsvSchema {
    /// File name.
    pub file: &'static str,
    /// Column names, in order.
    pub columns: &'static [&'static str],
}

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
        /// Only these values of a numeric group column (every value when empty): a few of many
        /// speeds, so that each line keeps a colour of its own.
        group_values: &'static [f64],
        /// A text column that says what each group is, written after its value in the legend
        /// (Fig. 23's source: a run or the committed set).
        group_note: Option<&'static str>,
        /// Whether a grouped plot of one column keeps the column's own colour for every group
        /// (telling the groups apart by dashes and markers only), as a panel beside others that
        /// colour by quantity must (Fig. 23's C_m under C_l and C_d).
        colour_by_quantity: bool,
        /// The plot's own title, in place of the figure's (a figure with several plots).
        plot_title: Option<&'static str>,
        /// The y axis's title, in place of its columns' names (several quantities of one kind:
        /// `rivulet angle (deg)` over four angles' columns).
        y_title: Option<&'static str>,
        /// The groups' points spread this far apart in x about their common x (0: not at all), so
        /// that groups sharing every x show their error bars apart.
        group_offset: f64,
        /// The y axis.
        y_scale: YScale,
        /// Only the rows whose text columns hold these values (every row when empty): one study
        /// of the convergence file.
        rows_where: &'static [(&'static str, &'static str)],
        /// Only the rows with x up to this value (every row when `None`): the start of a history.
        until: Option<f64>,
        /// Only the rows with x from this value on (every row when `None`): a window of a range.
        from: Option<f64>,
        /// Only the rows whose x lies in this last fraction of its range: the end of a history,
        /// its cycles resolved.
        last_part: Option<f64>,
        /// A guides file: the start-up window, means with their intervals, marked frequencies
        /// (`plot::guides`), drawn when that file exists.
        guides: Option<CsvSchema>,
    },
    /// Phase portraits: for each (x, y) pair of columns, y against x in the order recorded.
    Phase {
        /// The CSV file.
        csv: CsvSchema,
        /// The (x, y) column pairs, one curve each.
        pairs: &'static [(&'static str, &'static str)],
        /// Only the last part of the record: the rows whose column (a time) lies in this
        /// fraction of its range at its end. The last cycles of a long record; drawn whole, it is
        /// a scribble.
        last_part: Option<(&'static str, f64)>,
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
        /// Contour lines of columns of the same file, drawn over the cells.
        contours: &'static [Contour],
        /// Whether the cells are coloured by `z` with a colour bar; without, the plot is a
        /// contour figure (lines only, cells without a value still shaded).
        fill: bool,
        /// Vertical lines at given x values (the paper's boundary speeds).
        marks: Option<Marks>,
    },
    /// A closed body contour at equal aspect, with named points marked (Fig. 17).
    Shape {
        /// The CSV file of the contour, in order round the body.
        csv: CsvSchema,
        /// The x column.
        x: &'static str,
        /// The y column.
        y: &'static str,
        /// The named points: their file and its name, x and y columns.
        points: Option<(CsvSchema, &'static [&'static str])>,
        /// The output stem.
        stem: &'static str,
        /// The plot's own title, in place of the figure's.
        plot_title: Option<&'static str>,
    },
    /// Several plots in one figure under one title, each panel with its own title and axes.
    Panels {
        /// The output stem.
        stem: &'static str,
        /// The figure's title in place of the registry's.
        plot_title: Option<&'static str>,
        /// The panels, row by row (none of them a panel figure itself).
        panels: &'static [Spec],
        /// Panels per row.
        columns: usize,
    },
}

/// A figure of `panels`, `columns` to a row, written as `stem`.
pub const fn panels(stem: &'static str, panels: &'static [Spec], columns: usize) -> Spec {
    Spec::Panels {
        stem,
        plot_title: None,
        panels,
        columns,
    }
}

/// Contour lines of one column of a map's file.
#[derive(Clone, Copy, Debug)]
pub struct Contour {
    /// The column.
    pub column: &'static str,
    /// Its levels.
    pub levels: Levels,
}

/// The levels of a contour.
#[derive(Clone, Copy, Debug)]
pub enum Levels {
    /// These values.
    At(&'static [f64]),
    /// Zero where the column changes sign and round values (1, 2, 5 x 10^k) on each side, chosen
    /// from the column's range.
    Signed,
}

/// Vertical lines of a map at `xs`, named `label` in the legend.
#[derive(Clone, Copy, Debug)]
pub struct Marks {
    /// Their x values.
    pub xs: &'static [f64],
    /// What they are.
    pub label: &'static str,
}

/// A line plot of the columns `ys` of `csv` against `x`, written as `stem`: linear axes, every
/// row, no overlay, group or guides (the builders add them).
pub const fn lines(
    csv: CsvSchema,
    x: &'static str,
    ys: &'static [&'static str],
    stem: &'static str,
) -> Spec {
    Spec::Lines {
        csv,
        x,
        ys,
        stem,
        overlay: None,
        group: None,
        group_values: &[],
        group_note: None,
        colour_by_quantity: false,
        plot_title: None,
        y_title: None,
        group_offset: 0.0,
        y_scale: YScale::Linear,
        rows_where: &[],
        until: None,
        from: None,
        last_part: None,
        guides: None,
    }
}

/// A map of `z` over (`x`, `y`) from `csv`, its cells coloured, without contours or marks.
pub const fn map(
    csv: CsvSchema,
    (x, y, z): (&'static str, &'static str, &'static str),
    stem: &'static str,
) -> Spec {
    Spec::Map {
        csv,
        x,
        y,
        z,
        stem,
        overlay: None,
        plot_title: None,
        contours: &[],
        fill: true,
        marks: None,
    }
}

/// The y axis of a line plot.
#[derive(Clone, Copy, Debug, PartialEq)]
pub enum YScale {
    /// Linear, over the values' range with 5 % margins.
    Linear,
    /// Linear over `lo` to `hi` only: values outside are not drawn (a line leaves the frame
    /// and comes back), so that a narrow spike does not flatten the rest; each point beyond is
    /// marked by an open chevron on the edge it left by, and the caption must say what lies
    /// outside.
    Clipped {
        /// The lowest value drawn.
        lo: f64,
        /// The highest value drawn.
        hi: f64,
    },
    /// Logarithmic, six decades below the largest value (spectra); smaller values end the line.
    Log,
    /// The magnitudes |y| on a logarithmic axis: a growing or decaying oscillation shows its
    /// envelope as a straight line whose slope is the rate (the linear histories).
    LogMagnitude,
}

/// An overlay: the schema and the columns read from it.
type Overlay = Option<(CsvSchema, &'static [&'static str])>;

impl Spec {
    /// The single plots it draws: its panels, or itself.
    pub fn parts(&self) -> &[Spec] {
        match self {
            Spec::Panels { panels, .. } => panels,
            _ => std::slice::from_ref(self),
        }
    }

    /// For each of its [`parts`](Self::parts): the file it reads, the columns it reads there
    /// (x first), and its overlay.
    pub fn reads(&self) -> Vec<(CsvSchema, Vec<&'static str>, Overlay)> {
        self.parts().iter().filter_map(Spec::part_reads).collect()
    }

    fn part_reads(&self) -> Option<(CsvSchema, Vec<&'static str>, Overlay)> {
        Some(match self {
            Spec::Panels { .. } => return None,
            Spec::Shape {
                csv, x, y, points, ..
            } => (*csv, vec![*x, *y], *points),
            Spec::Lines {
                csv,
                x,
                ys,
                overlay,
                group,
                group_note,
                ..
            } => (
                *csv,
                std::iter::once(*x)
                    .chain(ys.iter().copied())
                    .chain(*group)
                    .chain(*group_note)
                    .collect(),
                *overlay,
            ),
            Spec::Map {
                csv,
                x,
                y,
                z,
                overlay,
                contours,
                ..
            } => {
                let mut columns = vec![*x, *y, *z];
                for c in *contours {
                    if !columns.contains(&c.column) {
                        columns.push(c.column);
                    }
                }
                (*csv, columns, *overlay)
            }
            Spec::Phase { csv, pairs, .. } => (
                *csv,
                pairs.iter().flat_map(|(x, y)| [*x, *y]).collect(),
                None,
            ),
        })
    }

    /// This plot with its own title `plot_title` (after "Fig. N: ") in place of the figure's.
    pub const fn titled(mut self, plot_title: &'static str) -> Self {
        match &mut self {
            Spec::Lines { plot_title: s, .. }
            | Spec::Phase { plot_title: s, .. }
            | Spec::Map { plot_title: s, .. }
            | Spec::Shape { plot_title: s, .. }
            | Spec::Panels { plot_title: s, .. } => *s = Some(plot_title),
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

    /// This map with contour lines of `contours` (other plots are returned as they are).
    pub const fn with_contours(mut self, contours: &'static [Contour]) -> Self {
        if let Spec::Map { contours: c, .. } = &mut self {
            *c = contours;
        }
        self
    }

    /// This map as a contour figure: lines only, no colour fill (other plots are returned as they
    /// are).
    pub const fn lines_only(mut self) -> Self {
        if let Spec::Map { fill, .. } = &mut self {
            *fill = false;
        }
        self
    }

    /// This map with the vertical lines `marks` (other plots are returned as they are).
    pub const fn with_marks(mut self, marks: Marks) -> Self {
        if let Spec::Map { marks: m, .. } = &mut self {
            *m = Some(marks);
        }
        self
    }

    /// This map with the curve `overlay` drawn over it (other plots are returned as they are).
    pub const fn with_curve(mut self, overlay: (CsvSchema, &'static [&'static str])) -> Self {
        if let Spec::Map { overlay: o, .. } = &mut self {
            *o = Some(overlay);
        }
        self
    }

    /// This line plot with one series per value of the column `group` (other plots are returned
    /// as they are).
    pub const fn grouped_by(mut self, group: &'static str) -> Self {
        if let Spec::Lines { group: g, .. } = &mut self {
            *g = Some(group);
        }
        self
    }

    /// This grouped line plot with its groups' points `offset` apart in x about their common x.
    pub const fn with_group_offset(mut self, offset: f64) -> Self {
        if let Spec::Lines { group_offset, .. } = &mut self {
            *group_offset = offset;
        }
        self
    }

    /// A line plot with `title` on its y axis in place of its columns' names.
    pub const fn with_y_title(mut self, title: &'static str) -> Self {
        if let Spec::Lines { y_title, .. } = &mut self {
            *y_title = Some(title);
        }
        self
    }

    /// This grouped line plot in its columns' own colours, the groups told apart by dashes and
    /// markers (other plots are returned as they are).
    pub const fn coloured_by_quantity(mut self) -> Self {
        if let Spec::Lines {
            colour_by_quantity, ..
        } = &mut self
        {
            *colour_by_quantity = true;
        }
        self
    }

    /// This grouped line plot with each group's legend entry followed by its cell of the text
    /// column `note` (other plots are returned as they are).
    pub const fn noting_groups_by(mut self, note: &'static str) -> Self {
        if let Spec::Lines { group_note, .. } = &mut self {
            *group_note = Some(note);
        }
        self
    }

    /// This grouped line plot with only the groups whose value is one of `values` (other plots
    /// are returned as they are).
    pub const fn at_group_values(mut self, values: &'static [f64]) -> Self {
        if let Spec::Lines { group_values, .. } = &mut self {
            *group_values = values;
        }
        self
    }

    /// This line plot with only the rows whose x is at least `x` (other plots are returned as
    /// they are).
    pub const fn from(mut self, x: f64) -> Self {
        if let Spec::Lines { from, .. } = &mut self {
            *from = Some(x);
        }
        self
    }

    /// This line plot with only the rows whose x is at most `x` (other plots are returned as they
    /// are).
    pub const fn until(mut self, x: f64) -> Self {
        if let Spec::Lines { until, .. } = &mut self {
            *until = Some(x);
        }
        self
    }

    /// This line plot with only the rows whose text columns hold these values, or for a value
    /// written `!v` do not hold v (other plots are returned as they are).
    pub const fn where_rows(mut self, filter: &'static [(&'static str, &'static str)]) -> Self {
        if let Spec::Lines { rows_where, .. } = &mut self {
            *rows_where = filter;
        }
        self
    }

    /// This line plot with only the rows whose x lies in the last `fraction` of its range (other
    /// plots are returned as they are).
    pub const fn last_part(mut self, fraction: f64) -> Self {
        if let Spec::Lines { last_part, .. } = &mut self {
            *last_part = Some(fraction);
        }
        self
    }

    /// This line plot with the guides of the file `guides` (other plots are returned as they are).
    pub const fn with_guides(mut self, guides: CsvSchema) -> Self {
        if let Spec::Lines { guides: g, .. } = &mut self {
            *g = Some(guides);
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

    /// The output stem: the plot is written as `stem.svg` and `stem.png`.
    pub fn stem(&self) -> &'static str {
        match self {
            Spec::Lines { stem, .. }
            | Spec::Phase { stem, .. }
            | Spec::Map { stem, .. }
            | Spec::Shape { stem, .. }
            | Spec::Panels { stem, .. } => stem,
        }
    }

    /// The plot's own title, where it has one in place of its figure's.
    pub fn plot_title(&self) -> Option<&'static str> {
        match self {
            Spec::Lines { plot_title, .. }
            | Spec::Phase { plot_title, .. }
            | Spec::Map { plot_title, .. }
            | Spec::Shape { plot_title, .. }
            | Spec::Panels { plot_title, .. } => *plot_title,
        }
    }
}
