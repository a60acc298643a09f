//! The error of the library: the model crates' errors, and what an experiment itself refuses.

use thiserror::Error;

use crate::text::as_given;

/// Everything an experiment can fail with. Each model crate's error passes through unchanged, so
/// a caller can match on the layer that failed; the variants of this crate name the value refused.
#[derive(Debug, Error)]
#[non_exhaustive]
pub enum StayCableError {
    /// A coefficient or phi0 table, a fit or an equilibrium failed (bad data, a query outside
    /// the data range, no unique root).
    #[error(transparent)]
    Aero(#[from] aero_data::AeroError),
    /// The linear model refused a parameter or an analysis failed.
    #[error(transparent)]
    Linear(#[from] cable_linear::LinearError),
    /// The vortex method refused a parameter or a simulation failed.
    #[error(transparent)]
    Vortex(#[from] vortex2d::VortexError),
    /// A fixed-rivulet vortex run at one rivulet angle failed.
    #[error("vortex run at phi = {phi_deg} deg: {source}")]
    VortexRun {
        /// The rivulet angle, degrees.
        phi_deg: f64,
        /// What failed.
        source: vortex2d::VortexError,
    },
    /// The nonlinear integrator refused its set-up or failed.
    #[error(transparent)]
    Coupled(#[from] cable_coupled::CoupledError),
    /// A film computation refused its input or did not converge.
    #[error(transparent)]
    Film(#[from] film::FilmError),
    /// An experiment's own parameter is outside its range (an empty grid, a negative duration).
    #[error("{name} = {}: must be {requirement}", as_given(*value))]
    InvalidParameter {
        /// The parameter.
        name: &'static str,
        /// The value given.
        value: f64,
        /// What it must satisfy.
        requirement: &'static str,
    },
    /// A field of a cable description is outside its range.
    #[error("cable {cable}: {field} = {}: must be {requirement}", as_given(*value))]
    InvalidCable {
        /// The cable's name.
        cable: String,
        /// The field.
        field: CableField,
        /// The value given, in the unit its field is named in (degrees for the angles; a count
        /// for list fields).
        value: f64,
        /// What it must satisfy.
        requirement: &'static str,
    },
    /// The section model of a cable's mode was refused.
    #[error("cable {cable}: its section model was refused: {source}")]
    CableSection {
        /// The cable's name.
        cable: String,
        /// Why.
        source: cable_linear::LinearError,
    },
    /// A wind profile that is not `uniform`, `power:A` or `log:Z0` with a number.
    #[error("wind profile `{given}`: expected `uniform`, `power:A` or `log:Z0` (A and Z0 numbers)")]
    UnknownWindProfile {
        /// The text given.
        given: String,
    },
    /// A cable inventory could not be read.
    #[error("cable inventory, row {row}: {column}: {problem}")]
    Inventory {
        /// The data row (1 = the first row after the header).
        row: usize,
        /// The column or key.
        column: String,
        /// What is wrong, with the value.
        problem: InventoryProblem,
    },
    /// A sweep description is not a valid grid.
    #[error("sweep description: {key}: {problem}")]
    Sweep {
        /// The key (axis or field) at fault.
        key: String,
        /// What is wrong.
        problem: SweepProblem,
    },
    /// A shard that is not part of a split.
    #[error("shard {index} of {count}: must satisfy 0 <= index < count")]
    Shard {
        /// The shard asked for (0-based).
        index: usize,
        /// The number of shards.
        count: usize,
    },
    /// Arrays of a batch that are not the same length.
    #[error("{name} has {len} values, expected {expected} (one per point)")]
    LengthMismatch {
        /// The array.
        name: &'static str,
        /// Its length.
        len: usize,
        /// The number of points.
        expected: usize,
    },
    /// A measured C_p set that the measured data do not hold.
    #[error("no measured C_p set `{set}` (known: {known})")]
    UnknownMeasuredSet {
        /// The set asked for.
        set: String,
        /// The sets there are.
        known: String,
    },
    /// A rivulet angle that the load atlas does not hold.
    #[error("the load atlas has no rivulet angle `{given}` (it has {known})")]
    UnknownAtlasAngle {
        /// The angle as given.
        given: String,
        /// The angles there are.
        known: String,
    },
    /// A mean-load file that cannot be read.
    #[error("cannot read the mean load {path}: {source}")]
    MeanLoadFile {
        /// The file.
        path: std::path::PathBuf,
        /// Why.
        source: std::io::Error,
    },
    /// A mean-load file that does not parse.
    #[error("mean load {path}: {source}")]
    MeanLoadTable {
        /// The file.
        path: std::path::PathBuf,
        /// Why.
        source: film::FilmError,
    },
    /// One point of a batch failed.
    #[error("point {index}: {source}")]
    BatchPoint {
        /// Its index in the batch.
        index: usize,
        /// Why.
        source: Box<StayCableError>,
    },
}

/// The fields of a cable description, named as the inventory columns are.
#[derive(Debug, Clone, Copy, PartialEq, Eq)]
pub enum CableField {
    /// `diameter_m`.
    Diameter,
    /// `mass_kg_per_m`.
    Mass,
    /// `length_m`.
    Length,
    /// `inclination_deg`.
    Inclination,
    /// `wind_yaw_deg`.
    WindYaw,
    /// `tension_N`.
    Tension,
    /// `axial_stiffness_N`.
    AxialStiffness,
    /// `frequency_Hz` (a fundamental or a measured modal frequency).
    Frequency,
    /// `damping_ratio_out_of_plane` (or the logarithmic decrement behind it).
    DampingOutOfPlane,
    /// `damping_ratio_in_plane`.
    DampingInPlane,
    /// `rivulet_damping_ratio`.
    DampingRivulet,
    /// `rivulet_mass_kg_per_m`.
    RivuletMass,
    /// `rain_intensity_mm_per_h`.
    RainIntensity,
    /// `rain_station_m`.
    RainStation,
    /// `modes`.
    Modes,
}

impl CableField {
    /// The inventory column of the field.
    pub fn column(self) -> &'static str {
        match self {
            Self::Diameter => "diameter_m",
            Self::Mass => "mass_kg_per_m",
            Self::Length => "length_m",
            Self::Inclination => "inclination_deg",
            Self::WindYaw => "wind_yaw_deg",
            Self::Tension => "tension_N",
            Self::AxialStiffness => "axial_stiffness_N",
            Self::Frequency => "frequency_Hz",
            Self::DampingOutOfPlane => "damping_ratio_out_of_plane",
            Self::DampingInPlane => "damping_ratio_in_plane",
            Self::DampingRivulet => "rivulet_damping_ratio",
            Self::RivuletMass => "rivulet_mass_kg_per_m",
            Self::RainIntensity => "rain_intensity_mm_per_h",
            Self::RainStation => "rain_station_m",
            Self::Modes => "modes",
        }
    }
}

impl std::fmt::Display for CableField {
    fn fmt(&self, f: &mut std::fmt::Formatter<'_>) -> std::fmt::Result {
        f.write_str(self.column())
    }
}

/// What is wrong with an inventory entry.
#[derive(Debug, Clone, PartialEq, Error)]
pub enum InventoryProblem {
    /// A required column or key is absent or empty.
    #[error("missing")]
    Missing,
    /// A value that is not a number.
    #[error("{value:?} is not a number")]
    NotANumber {
        /// The text found.
        value: String,
    },
    /// A value outside its range, with the field's requirement.
    #[error("{} is out of range: must be {requirement}", as_given(*value))]
    OutOfRange {
        /// The value (in the column's units).
        value: f64,
        /// What it must satisfy.
        requirement: &'static str,
    },
    /// The file is not valid CSV or TOML.
    #[error("not a valid {format} file: {detail}")]
    Syntax {
        /// `CSV` or `TOML`.
        format: &'static str,
        /// The parser's message.
        detail: String,
    },
    /// The header lacks required columns (a CSV inventory; row 0). A file that is not an
    /// inventory at all (another table, a binary file) is refused here.
    #[error("the header lacks the columns {missing:?} (found {found:?})")]
    MissingColumns {
        /// The required columns not in the header.
        missing: Vec<&'static str>,
        /// The header's columns (the first 12).
        found: Vec<String>,
    },
    /// The file holds no cable: empty, comments only, a header without rows, or a TOML file
    /// without `[[cable]]` tables.
    #[error("no cable in the {format} file")]
    NoCables {
        /// `CSV` or `TOML`.
        format: &'static str,
    },
    /// Both a rivulet mass and a rain intensity in one row, or neither.
    #[error(
        "give exactly one of rivulet_mass_kg_per_m and rain_intensity_mm_per_h (found {found})"
    )]
    RivuletSource {
        /// How many were given.
        found: usize,
    },
    /// Two ways of giving the frequencies (tension, fundamental) in one row, or neither.
    #[error("give exactly one of tension_N and frequency_Hz (found {found})")]
    FrequencySource {
        /// How many were given.
        found: usize,
    },
}

/// `Result` with [`StayCableError`].
pub type Result<T> = std::result::Result<T, StayCableError>;

/// `Ok(())` if `ok`, else [`StayCableError::InvalidParameter`].
pub(crate) fn require(
    name: &'static str,
    value: f64,
    ok: bool,
    requirement: &'static str,
) -> Result<()> {
    if ok {
        Ok(())
    } else {
        Err(StayCableError::InvalidParameter {
            name,
            value,
            requirement,
        })
    }
}

/// `Ok(())` if every value is finite and > 0, else [`StayCableError::InvalidParameter`] naming
/// the first that is not.
pub(crate) fn require_finite_positive(values: &[(&'static str, f64)]) -> Result<()> {
    values.iter().try_for_each(|&(name, value)| {
        require(
            name,
            value,
            value.is_finite() && value > 0.0,
            "finite and > 0",
        )
    })
}

/// What kind of failure an error is, for callers that react by kind rather than by layer (the
/// Python package maps each kind to one exception class).
#[derive(Debug, Clone, Copy, PartialEq, Eq, Hash)]
pub enum ErrorKind {
    /// A parameter, argument or grid outside its range.
    InvalidParameter,
    /// Data that cannot be used: a malformed or too small table, a fit that fails on it.
    Data,
    /// A file that cannot be read.
    File,
    /// A query outside the range of the data (an angle beyond the coefficient table).
    OutOfRange,
    /// The rivulet has no unique equilibrium where one was asked for.
    NoEquilibrium,
    /// A computation that failed numerically (non-finite values, no eigen convergence, a
    /// vortex step that found no stagnation or separation point).
    Numerical,
}

impl StayCableError {
    /// The kind of this error, looking through the layers (a failed batch point has the kind of
    /// its cause).
    pub fn kind(&self) -> ErrorKind {
        match self {
            Self::Aero(e) => aero_kind(e),
            Self::Linear(e) => linear_kind(e),
            Self::Vortex(e) | Self::VortexRun { source: e, .. } => vortex_kind(e),
            Self::Coupled(e) => match e {
                cable_coupled::CoupledError::Linear(e) => linear_kind(e),
                cable_coupled::CoupledError::Vortex(e) => vortex_kind(e),
                cable_coupled::CoupledError::InvalidParameter { .. } => ErrorKind::InvalidParameter,
                _ => ErrorKind::Numerical,
            },
            Self::Film(e) => match e {
                film::FilmError::NoConvergence { .. } => ErrorKind::Numerical,
                _ => ErrorKind::InvalidParameter,
            },
            Self::Inventory { .. } => ErrorKind::Data,
            Self::BatchPoint { source, .. } => source.kind(),
            Self::InvalidParameter { .. }
            | Self::InvalidCable { .. }
            | Self::CableSection { .. }
            | Self::UnknownWindProfile { .. }
            | Self::Sweep { .. }
            | Self::Shard { .. }
            | Self::LengthMismatch { .. }
            | Self::UnknownMeasuredSet { .. }
            | Self::UnknownAtlasAngle { .. } => ErrorKind::InvalidParameter,
            Self::MeanLoadFile { .. } => ErrorKind::File,
            Self::MeanLoadTable { .. } => ErrorKind::Data,
        }
    }
}

fn aero_kind(e: &aero_data::AeroError) -> ErrorKind {
    use aero_data::AeroError as E;
    match e {
        E::Io { .. } => ErrorKind::File,
        E::OutOfRange { .. } => ErrorKind::OutOfRange,
        E::InvalidParameter { .. } => ErrorKind::InvalidParameter,
        E::NoRoot { .. } | E::MultipleRoots { .. } => ErrorKind::NoEquilibrium,
        _ => ErrorKind::Data,
    }
}

fn linear_kind(e: &cable_linear::LinearError) -> ErrorKind {
    use cable_linear::LinearError as E;
    match e {
        E::Aero(e) => aero_kind(e),
        E::InvalidParameter { .. } | E::InvalidGrid { .. } => ErrorKind::InvalidParameter,
        _ => ErrorKind::Numerical,
    }
}

fn vortex_kind(e: &vortex2d::VortexError) -> ErrorKind {
    use vortex2d::VortexError as E;
    match e {
        E::InvalidParameter { .. } | E::InvalidMap { .. } => ErrorKind::InvalidParameter,
        _ => ErrorKind::Numerical,
    }
}

/// What is wrong with a sweep description.
#[derive(Debug, Clone, PartialEq, Error)]
pub enum SweepProblem {
    /// Not valid TOML, or not the fields of a sweep.
    #[error("not a sweep description: {detail}")]
    Syntax {
        /// The parser's message.
        detail: String,
    },
    /// An axis without values.
    #[error("the axis has no values")]
    Empty,
    /// A value that is NaN or infinite.
    #[error("{} is not finite", as_given(*value))]
    NotFinite {
        /// The value.
        value: f64,
    },
    /// A value outside the axis's range.
    #[error("{} is out of range: must be {requirement}", as_given(*value))]
    OutOfRange {
        /// The value.
        value: f64,
        /// What it must satisfy.
        requirement: &'static str,
    },
    /// An axis of more values than a sweep can hold in memory (each axis is built as a list;
    /// the grid itself is streamed): refused before allocating.
    #[error("{count} values would need {bytes} bytes; an axis holds at most {max} values")]
    TooManyValues {
        /// The values asked for.
        count: usize,
        /// The memory they would need, bytes.
        bytes: u128,
        /// The largest axis accepted.
        max: usize,
    },
    /// A grid of more points than its 64-bit point index can number.
    #[error("the grid has {points} points, more than the 2^64 its point index can number")]
    TooManyPoints {
        /// The product of the axis lengths.
        points: u128,
    },
    /// A word that is not one of the accepted ones.
    #[error("{word:?} is not understood: expected {expected}")]
    UnknownWord {
        /// The word found.
        word: String,
        /// What is accepted.
        expected: &'static str,
    },
}
