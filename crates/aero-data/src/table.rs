//! Validated tables: aerodynamic coefficients over alpha, and rivulet equilibrium angles over U.
//!
//! Angles are stored in radians; files may give degrees or radians (the column name says which).
//! Validation guarantees what every fit relies on: finite values, strictly increasing abscissae
//! with no duplicate rows, and enough points. Failures name the source, line, column and value.

use serde::{Deserialize, Serialize};

use crate::coefficients::FittedCoefficients;
use crate::equilibrium::FittedPhi0;
use crate::error::{AeroError, Result};
use crate::fit::{FitMethod, FittedCurve};
use crate::provenance::Provenance;

/// The fewest points any table may hold (a cubic spline needs three).
pub const MIN_POINTS: usize = 3;

/// The data source label of tables built in code rather than read from a file.
pub const IN_MEMORY: &str = "<memory>";

/// C_l, C_d, C_m tabulated over the angle of attack alpha.
#[derive(Debug, Clone, PartialEq, Serialize, Deserialize)]
pub struct CoefficientTable {
    /// Where the numbers come from.
    pub provenance: Provenance,
    /// The file (or [`IN_MEMORY`]) the table was read from.
    pub data_source: String,
    alpha: Vec<f64>,
    lift: Vec<f64>,
    drag: Vec<f64>,
    moment: Vec<f64>,
    #[serde(default, skip_serializing_if = "Option::is_none")]
    intervals: Option<CoefficientIntervals>,
}

/// The uncertainty of a computed or measured table: the half-width of the 95 % interval of each
/// coefficient at each angle (columns `C_l_ci95`, `C_d_ci95`, `C_m_ci95` of a file).
#[derive(Debug, Clone, PartialEq, Serialize, Deserialize)]
pub struct CoefficientIntervals {
    /// Half-widths for C_l.
    pub lift: Vec<f64>,
    /// Half-widths for C_d.
    pub drag: Vec<f64>,
    /// Half-widths for C_m.
    pub moment: Vec<f64>,
}

/// The 97.5 % quantile of the standard normal distribution: a 95 % half-width over it is a
/// standard error.
pub const Z_95: f64 = 1.959_963_984_540_054;

/// The column names of the interval half-widths, in the order lift, drag, moment.
pub const INTERVAL_COLUMNS: [&str; 3] = ["C_l_ci95", "C_d_ci95", "C_m_ci95"];

/// The rivulet equilibrium angle phi0 tabulated over the wind speed U.
#[derive(Debug, Clone, PartialEq, Serialize, Deserialize)]
pub struct Phi0Table {
    /// Where the numbers come from.
    pub provenance: Provenance,
    /// The file (or [`IN_MEMORY`]) the table was read from.
    pub data_source: String,
    speed: Vec<f64>,
    phi0: Vec<f64>,
}

/// A column of a table being validated, with the file lines its values came from.
pub(crate) struct RawColumn<'a> {
    pub name: &'a str,
    pub values: &'a [f64],
}

/// Every angle of `column` (radians) within [-pi, pi].
pub(crate) fn check_angles(
    data_source: &str,
    column: &RawColumn<'_>,
    lines: Option<&[usize]>,
) -> Result<()> {
    let limit = std::f64::consts::PI * (1.0 + 1e-12);
    match column.values.iter().position(|v| v.abs() > limit) {
        Some(i) => Err(AeroError::AngleOutOfRange {
            data_source: data_source.to_owned(),
            line: lines.map_or(i + 1, |l| l[i]),
            column: column.name.to_owned(),
            value: column.values[i],
        }),
        None => Ok(()),
    }
}

/// Validate an abscissa and its ordinates: lengths, finiteness, strict increase, point count.
pub(crate) fn validate(
    data_source: &str,
    abscissa: &RawColumn<'_>,
    ordinates: &[RawColumn<'_>],
    lines: Option<&[usize]>,
) -> Result<()> {
    let n = abscissa.values.len();
    let line = |i: usize| lines.map_or(i + 1, |l| l[i]);
    for column in ordinates {
        if column.values.len() != n {
            return Err(AeroError::RaggedColumns {
                data_source: data_source.to_owned(),
                column: column.name.to_owned(),
                expected: n,
                found: column.values.len(),
            });
        }
    }
    for column in std::iter::once(abscissa).chain(ordinates) {
        if let Some(i) = column.values.iter().position(|v| !v.is_finite()) {
            return Err(AeroError::NonFinite {
                data_source: data_source.to_owned(),
                line: line(i),
                column: column.name.to_owned(),
                value: column.values[i],
            });
        }
    }
    for i in 1..n {
        let (previous, value) = (abscissa.values[i - 1], abscissa.values[i]);
        // An exact repeat is a duplicate row, whatever the tolerance of a later fit.
        #[allow(clippy::float_cmp)]
        if value == previous {
            return Err(AeroError::DuplicateRow {
                data_source: data_source.to_owned(),
                line: line(i),
                first_line: line(i - 1),
                column: abscissa.name.to_owned(),
                value,
            });
        }
        if value < previous {
            return Err(AeroError::NotIncreasing {
                data_source: data_source.to_owned(),
                line: line(i),
                column: abscissa.name.to_owned(),
                previous,
                value,
            });
        }
    }
    if n < MIN_POINTS {
        return Err(AeroError::TooFewPoints {
            data_source: data_source.to_owned(),
            needed: MIN_POINTS,
            found: n,
            purpose: "any fit".into(),
        });
    }
    Ok(())
}

impl CoefficientTable {
    /// Build and validate a table; `alpha` in radians.
    ///
    /// # Errors
    /// The validation errors of this module (see [`AeroError`]).
    pub fn new(
        provenance: Provenance,
        alpha: Vec<f64>,
        lift: Vec<f64>,
        drag: Vec<f64>,
        moment: Vec<f64>,
    ) -> Result<Self> {
        Self::with_source(
            provenance,
            IN_MEMORY.into(),
            None,
            alpha,
            lift,
            drag,
            moment,
        )
    }

    pub(crate) fn with_source(
        provenance: Provenance,
        data_source: String,
        lines: Option<&[usize]>,
        alpha: Vec<f64>,
        lift: Vec<f64>,
        drag: Vec<f64>,
        moment: Vec<f64>,
    ) -> Result<Self> {
        validate(
            &data_source,
            &RawColumn {
                name: "alpha",
                values: &alpha,
            },
            &[
                RawColumn {
                    name: "C_l",
                    values: &lift,
                },
                RawColumn {
                    name: "C_d",
                    values: &drag,
                },
                RawColumn {
                    name: "C_m",
                    values: &moment,
                },
            ],
            lines,
        )?;
        check_angles(
            &data_source,
            &RawColumn {
                name: "alpha",
                values: &alpha,
            },
            lines,
        )?;
        Ok(Self {
            provenance,
            data_source,
            alpha,
            lift,
            drag,
            moment,
            intervals: None,
        })
    }

    /// This table with 95 % interval half-widths for each coefficient.
    ///
    /// # Errors
    /// [`AeroError::RaggedColumns`] if a column's length differs from the table's,
    /// [`AeroError::NonFinite`] or [`AeroError::NegativeInterval`] for a bad value.
    pub fn with_intervals(self, intervals: CoefficientIntervals) -> Result<Self> {
        self.with_intervals_from(intervals, None)
    }

    pub(crate) fn with_intervals_from(
        mut self,
        intervals: CoefficientIntervals,
        lines: Option<&[usize]>,
    ) -> Result<Self> {
        let columns = [&intervals.lift, &intervals.drag, &intervals.moment];
        validate(
            &self.data_source,
            &RawColumn {
                name: "alpha",
                values: &self.alpha,
            },
            &INTERVAL_COLUMNS
                .iter()
                .zip(columns)
                .map(|(name, values)| RawColumn { name, values })
                .collect::<Vec<_>>(),
            lines,
        )?;
        for (name, values) in INTERVAL_COLUMNS.iter().zip(columns) {
            if let Some(i) = values.iter().position(|v| *v < 0.0) {
                return Err(AeroError::NegativeInterval {
                    data_source: self.data_source,
                    line: lines.map_or(i + 1, |l| l[i]),
                    column: (*name).to_owned(),
                    value: values[i],
                });
            }
        }
        self.intervals = Some(intervals);
        Ok(self)
    }

    /// The 95 % interval half-widths, if the table has them.
    pub fn intervals(&self) -> Option<&CoefficientIntervals> {
        self.intervals.as_ref()
    }

    /// The table extended to negative angles by the mirror symmetry of a single rivulet about
    /// the wind axis: reflecting the section in the wind direction maps the rivulet at alpha to
    /// -alpha and reverses lift and moment, so C_d(-alpha) = C_d(alpha), C_l(-alpha) = -C_l(alpha),
    /// C_m(-alpha) = -C_m(alpha), and each interval is its mirror image's. The table must start
    /// at alpha = 0 (the axis); there the symmetry makes C_l and C_m zero, and they are set so
    /// (the provenance records the tabulated values, and an interval that excludes zero is
    /// refused as data that contradict the symmetry). A table that ends at alpha = pi (the rivulet
    /// on the lee axis) meets the same symmetry there: C_l(pi) and C_m(pi) are set to zero on the
    /// same terms, and the mirrored table runs from -pi to pi and
    /// [covers the circle](Self::covers_circle).
    ///
    /// # Errors
    /// [`AeroError::InvalidParameter`] when the first angle is not 0, or when C_l or C_m lies
    /// outside its own interval of zero on an axis.
    pub fn mirrored(&self) -> Result<Self> {
        let first = self.alpha[0];
        if first.abs() > 1e-12 {
            return Err(AeroError::InvalidParameter {
                name: "alpha[0] (the mirror axis)",
                value: first,
                requirement: "0: the table must start on the wind axis",
            });
        }
        let n = self.alpha.len();
        let axis_rows = self.mirror_axis_rows();
        let on_lee_axis = axis_rows.contains(&(n - 1));
        if let Some(ci) = &self.intervals {
            for &i in &axis_rows {
                let (lift, moment) = if i == 0 {
                    ("C_l(0)", "C_m(0)")
                } else {
                    ("C_l(180 deg)", "C_m(180 deg)")
                };
                for (name, value, half) in [
                    (lift, self.lift[i], ci.lift[i]),
                    (moment, self.moment[i], ci.moment[i]),
                ] {
                    if value.abs() > half {
                        return Err(AeroError::InvalidParameter {
                            name,
                            value,
                            requirement: "zero within its 95 % interval (the mirror symmetry)",
                        });
                    }
                }
            }
        }
        let on_axis = |i: usize| axis_rows.contains(&i);
        let order: Vec<usize> = (1..n).rev().chain(0..n).collect();
        let mirror = |v: &[f64], odd: bool| -> Vec<f64> {
            order
                .iter()
                .enumerate()
                .map(|(k, &i)| match (odd, on_axis(i)) {
                    (true, true) => 0.0,
                    // the negative side
                    (true, false) if k < n - 1 => -v[i],
                    _ => v[i],
                })
                .collect()
        };
        let alpha = self.alpha[1..]
            .iter()
            .rev()
            .map(|a| -a)
            .chain(self.alpha.iter().copied())
            .collect();
        let mut provenance = self.provenance.clone();
        let mut text = format!(
            "extended to negative angles by C_d(-a) = C_d(a), C_l(-a) = -C_l(a), C_m(-a) = -C_m(a); \
             C_l(0), C_m(0) set to 0 (tabulated {:e}, {:e})",
            self.lift[0], self.moment[0]
        );
        if on_lee_axis {
            text.push_str(&format!(
                "; C_l(180 deg), C_m(180 deg) set to 0 (tabulated {:e}, {:e}); the table covers the circle",
                self.lift[n - 1],
                self.moment[n - 1]
            ));
        }
        provenance.set("mirrored", text);
        let table = Self::new(
            provenance,
            alpha,
            mirror(&self.lift, true),
            mirror(&self.drag, false),
            mirror(&self.moment, true),
        )?;
        match &self.intervals {
            Some(ci) => table.with_intervals(CoefficientIntervals {
                lift: mirror(&ci.lift, false),
                drag: mirror(&ci.drag, false),
                moment: mirror(&ci.moment, false),
            }),
            None => Ok(table),
        }
    }

    /// Angles of attack, radians.
    pub fn alpha(&self) -> &[f64] {
        &self.alpha
    }
    /// C_l at each angle.
    pub fn lift(&self) -> &[f64] {
        &self.lift
    }
    /// C_d at each angle.
    pub fn drag(&self) -> &[f64] {
        &self.drag
    }
    /// C_m at each angle.
    pub fn moment(&self) -> &[f64] {
        &self.moment
    }

    /// The rows on an axis of the single rivulet's mirror symmetry, where it makes C_l and C_m
    /// zero: the first row when it is alpha = 0 (the wind axis) and the last when it is alpha = pi
    /// (the lee axis). [`Self::mirrored`] sets their odd coefficients to zero; a resampled table
    /// keeps them.
    pub fn mirror_axis_rows(&self) -> Vec<usize> {
        let n = self.alpha.len();
        let mut rows = Vec::new();
        if self.alpha[0].abs() <= 1e-12 {
            rows.push(0);
        }
        if n > 1 && (self.alpha[n - 1] - std::f64::consts::PI).abs() <= 1e-9 {
            rows.push(n - 1);
        }
        rows
    }

    /// Whether the table covers the whole circle: its last angle is its first plus 2 pi (the same
    /// direction, tabulated at both ends, as [`Self::mirrored`] gives a table from 0 to 180
    /// degrees). Its fits are then periodic ([`FittedCurve::fit_periodic`]) and accept any angle.
    pub fn covers_circle(&self) -> bool {
        let n = self.alpha.len();
        (self.alpha[n - 1] - self.alpha[0] - std::f64::consts::TAU).abs() <= 1e-9
    }

    /// Fit all three coefficients with the same method; periodic when the table
    /// [covers the circle](Self::covers_circle). With interval columns, each value's
    /// standard error is its 95 % half-width / [`Z_95`] (a normal error model): the penalised
    /// spline weights by it and every fit reports chi^2 per degree of freedom against it.
    ///
    /// # Errors
    /// The fit errors of [`FittedCurve::fit_with_errors`].
    pub fn fit(&self, method: FitMethod) -> Result<FittedCoefficients> {
        let sigma = |ci: Option<&Vec<f64>>| -> Option<Vec<f64>> {
            ci.map(|c| c.iter().map(|h| h / Z_95).collect())
        };
        let intervals = self.intervals();
        let (sl, sd, sm) = (
            sigma(intervals.map(|c| &c.lift)),
            sigma(intervals.map(|c| &c.drag)),
            sigma(intervals.map(|c| &c.moment)),
        );
        let circle = self.covers_circle();
        let fit = |y: &[f64], s: &Option<Vec<f64>>| {
            if circle {
                FittedCurve::fit_periodic(&self.alpha, y, s.as_deref(), method)
            } else {
                FittedCurve::fit_with_errors(&self.alpha, y, s.as_deref(), method)
            }
        };
        Ok(FittedCoefficients {
            provenance: self.provenance.clone(),
            lift: fit(&self.lift, &sl)?,
            drag: fit(&self.drag, &sd)?,
            moment: fit(&self.moment, &sm)?,
        })
    }
}

impl Phi0Table {
    /// Build and validate a table; `speed` in m/s, `phi0` in radians.
    ///
    /// # Errors
    /// The validation errors of this module (see [`AeroError`]).
    pub fn new(provenance: Provenance, speed: Vec<f64>, phi0: Vec<f64>) -> Result<Self> {
        Self::with_source(provenance, IN_MEMORY.into(), None, speed, phi0)
    }

    pub(crate) fn with_source(
        provenance: Provenance,
        data_source: String,
        lines: Option<&[usize]>,
        speed: Vec<f64>,
        phi0: Vec<f64>,
    ) -> Result<Self> {
        validate(
            &data_source,
            &RawColumn {
                name: "U",
                values: &speed,
            },
            &[RawColumn {
                name: "phi0",
                values: &phi0,
            }],
            lines,
        )?;
        check_angles(
            &data_source,
            &RawColumn {
                name: "phi0",
                values: &phi0,
            },
            lines,
        )?;
        Ok(Self {
            provenance,
            data_source,
            speed,
            phi0,
        })
    }

    /// Wind speeds, m/s.
    pub fn speed(&self) -> &[f64] {
        &self.speed
    }
    /// Equilibrium angles, radians.
    pub fn phi0(&self) -> &[f64] {
        &self.phi0
    }

    /// Fit phi0(U).
    ///
    /// # Errors
    /// The fit errors of [`FittedCurve::fit`].
    pub fn fit(&self, method: FitMethod) -> Result<FittedPhi0> {
        Ok(FittedPhi0 {
            provenance: self.provenance.clone(),
            curve: FittedCurve::fit(&self.speed, &self.phi0, method)?,
        })
    }
}
