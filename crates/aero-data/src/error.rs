//! The one error type of `aero-data`.
//!
//! Every variant carries the values a user needs to find and fix the problem: the data source
//! (a file path, or `<memory>` for tables built in code), the 1-based line of the file, the column
//! and the offending value. None of them is a catch-all.

use std::path::PathBuf;

/// Everything that can go wrong when loading, validating, fitting or querying aerodynamic data.
///
/// How to handle them: the load and validation variants (`Io` to `Metadata`) mean the input file
/// must be corrected; `OutOfRange` means a query left the range the data covers (extend the data,
/// or restrict the sweep); the fit variants mean the fit settings do not suit the data; the root
/// variants mean the equilibrium angle is not unique in the bracket given.
#[derive(Debug, thiserror::Error)]
#[non_exhaustive]
pub enum AeroError {
    /// The file could not be read.
    #[error("cannot read {path}: {source}")]
    Io {
        /// The file.
        path: PathBuf,
        /// The operating-system error.
        source: std::io::Error,
    },
    /// The file name has an extension this crate does not read.
    #[error("{path}: unknown table format `{extension}` (use .csv or .json)")]
    UnknownFormat {
        /// The file.
        path: PathBuf,
        /// Its extension (empty when it has none).
        extension: String,
    },
    /// The CSV reader failed (bad quoting, ragged rows, invalid UTF-8).
    #[error("{data_source}: malformed CSV: {source}")]
    Csv {
        /// The data source.
        data_source: String,
        /// The reader's error, which carries the position.
        source: csv::Error,
    },
    /// The JSON document is malformed or lacks a field.
    #[error("{data_source}: malformed JSON: {source}")]
    Json {
        /// The data source.
        data_source: String,
        /// The parser's error, which carries line and column.
        source: serde_json::Error,
    },
    /// A required column is absent from the header.
    #[error("{data_source}: missing column `{column}` (expected one of: {expected})")]
    MissingColumn {
        /// The data source.
        data_source: String,
        /// The column looked for.
        column: String,
        /// The accepted header names.
        expected: String,
    },
    /// A header names a column this format does not know.
    #[error("{data_source}: unknown column `{column}` (known: {known})")]
    UnknownColumn {
        /// The data source.
        data_source: String,
        /// The offending header name.
        column: String,
        /// The accepted header names.
        known: String,
    },
    /// A cell is not a number.
    #[error("{data_source}, line {line}, column `{column}`: `{text}` is not a number")]
    ParseNumber {
        /// The data source.
        data_source: String,
        /// 1-based line in the file (for JSON: 1-based index in the array).
        line: usize,
        /// The column.
        column: String,
        /// The text found.
        text: String,
    },
    /// A value is NaN or infinite.
    #[error("{data_source}, line {line}, column `{column}`: value {value} is not finite")]
    NonFinite {
        /// The data source.
        data_source: String,
        /// 1-based line in the file (for JSON: 1-based index in the array).
        line: usize,
        /// The column.
        column: String,
        /// The value found.
        value: f64,
    },
    /// An angle lies outside [-180, 180] degrees (a file in the wrong unit, or a typing error).
    #[error(
        "{data_source}, line {line}, column `{column}`: angle {value} rad ({} deg) is outside \
         [-180, 180] deg; angles are degrees in `_deg` columns and radians in `_rad` columns",
        value.to_degrees()
    )]
    AngleOutOfRange {
        /// The data source.
        data_source: String,
        /// 1-based line in the file (for JSON: 1-based index in the array).
        line: usize,
        /// The column.
        column: String,
        /// The value found, radians.
        value: f64,
    },
    /// The abscissa (angle or speed) decreases.
    #[error(
        "{data_source}, line {line}, column `{column}`: {value} is smaller than the previous \
         value {previous}; values must increase strictly"
    )]
    NotIncreasing {
        /// The data source.
        data_source: String,
        /// 1-based line in the file (for JSON: 1-based index in the array).
        line: usize,
        /// The column.
        column: String,
        /// The value on the previous row.
        previous: f64,
        /// The value found.
        value: f64,
    },
    /// An interval (uncertainty) column holds a negative half-width.
    #[error(
        "{data_source}, line {line}, column `{column}`: interval half-width {value} is negative"
    )]
    NegativeInterval {
        /// The data source.
        data_source: String,
        /// 1-based line in the file (for JSON and tables built in code: 1-based row).
        line: usize,
        /// The column.
        column: String,
        /// The value found.
        value: f64,
    },
    /// Two rows share the same abscissa.
    #[error(
        "{data_source}, line {line}, column `{column}`: value {value} repeats line {first_line} \
         (duplicate row)"
    )]
    DuplicateRow {
        /// The data source.
        data_source: String,
        /// 1-based line of the repeat.
        line: usize,
        /// 1-based line of the first occurrence.
        first_line: usize,
        /// The column.
        column: String,
        /// The repeated value.
        value: f64,
    },
    /// Columns of a JSON table differ in length.
    #[error("{data_source}: column `{column}` has {found} values, expected {expected}")]
    RaggedColumns {
        /// The data source.
        data_source: String,
        /// The short or long column.
        column: String,
        /// Length of the abscissa column.
        expected: usize,
        /// Length found.
        found: usize,
    },
    /// Too few points for the requested fit (or for any fit).
    #[error("{data_source}: {found} points, but at least {needed} are needed ({purpose})")]
    TooFewPoints {
        /// The data source.
        data_source: String,
        /// Minimum number of points.
        needed: usize,
        /// Number of points present.
        found: usize,
        /// What needs them.
        purpose: String,
    },
    /// A provenance comment line is malformed or a required key is missing.
    #[error("{data_source}, line {line}: provenance: {problem}")]
    Metadata {
        /// The data source.
        data_source: String,
        /// 1-based line (0 when a key is missing altogether).
        line: usize,
        /// What is wrong.
        problem: String,
    },
    /// The angle unit of a JSON table is neither `deg` nor `rad`.
    #[error("{data_source}: angle unit `{unit}` is not `deg` or `rad`")]
    AngleUnit {
        /// The data source.
        data_source: String,
        /// The unit found.
        unit: String,
    },
    /// A query lies outside the range covered by the data: no silent extrapolation.
    #[error(
        "{quantity} = {} lies outside the data range [{}, {}]",
        readable(*value),
        readable(*min),
        readable(*max)
    )]
    OutOfRange {
        /// The queried quantity, with its unit.
        quantity: &'static str,
        /// The value queried.
        value: f64,
        /// Lower end of the data range.
        min: f64,
        /// Upper end of the data range.
        max: f64,
    },
    /// A fit has more free parameters than there are points.
    #[error("{method} fit of order {order} has {parameters} parameters but only {points} points")]
    FitOrderTooHigh {
        /// The fit family.
        method: &'static str,
        /// The order asked for.
        order: usize,
        /// Number of free parameters it implies.
        parameters: usize,
        /// Number of data points.
        points: usize,
    },
    /// A parameter is outside its admissible range.
    #[error("parameter `{name}` = {value} is invalid: {requirement}")]
    InvalidParameter {
        /// The parameter.
        name: &'static str,
        /// Its value.
        value: f64,
        /// What it must satisfy.
        requirement: &'static str,
    },
    /// A smoothing rule that needs the data's intervals was given data without them.
    #[error("{method} fit: smoothing by {rule} needs the data's intervals, and none were given")]
    IntervalsRequired {
        /// The fit.
        method: &'static str,
        /// The smoothing rule.
        rule: &'static str,
    },
    /// The least-squares or spline system could not be solved.
    #[error("{method} fit: the linear system is singular")]
    SingularFit {
        /// The fit family.
        method: &'static str,
    },
    /// No root of the equilibrium function lies in the bracket.
    #[error("no root of {function} in [{lo}, {hi}]")]
    NoRoot {
        /// The function whose root was sought.
        function: &'static str,
        /// Lower end of the bracket.
        lo: f64,
        /// Upper end of the bracket.
        hi: f64,
    },
    /// Several roots lie in the bracket, so the equilibrium is not unique there.
    #[error("{} roots of {function} in [{lo}, {hi}]: {roots:?}; narrow the bracket", roots.len())]
    MultipleRoots {
        /// The function whose root was sought.
        function: &'static str,
        /// Lower end of the bracket.
        lo: f64,
        /// Upper end of the bracket.
        hi: f64,
        /// The roots found.
        roots: Vec<f64>,
    },
}

/// Shorthand for results of this crate.
pub type Result<T, E = AeroError> = std::result::Result<T, E>;

/// A number for a message: seven significant digits in plain decimals (no exponent for the
/// magnitudes a query has), trailing zeros dropped; the exact value stays in the error's fields.
pub fn readable(x: f64) -> String {
    if !x.is_finite() || x == 0.0 {
        return format!("{x}");
    }
    let magnitude = x.abs().log10().floor();
    if !(-4.0..=9.0).contains(&magnitude) {
        return format!("{x:.6e}");
    }
    let decimals = (6.0 - magnitude).max(0.0) as usize;
    let text = format!("{x:.decimals$}");
    if text.contains('.') {
        text.trim_end_matches('0').trim_end_matches('.').to_owned()
    } else {
        text
    }
}
