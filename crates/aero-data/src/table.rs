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

    /// Fit all three coefficients with the same method.
    ///
    /// # Errors
    /// The fit errors of [`FittedCurve::fit`].
    pub fn fit(&self, method: FitMethod) -> Result<FittedCoefficients> {
        Ok(FittedCoefficients {
            provenance: self.provenance.clone(),
            lift: FittedCurve::fit(&self.alpha, &self.lift, method)?,
            drag: FittedCurve::fit(&self.alpha, &self.drag, method)?,
            moment: FittedCurve::fit(&self.alpha, &self.moment, method)?,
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
