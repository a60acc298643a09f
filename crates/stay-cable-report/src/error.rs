//! `ReportError`: every way a command of the report library fails, and the exit code it maps to (0 success, 2 bad input:
//! unreadable or invalid files, unknown options; 1 any other failure).

/// Errors of the commands, split by exit code.
#[derive(Debug, thiserror::Error)]
pub enum ReportError {
    /// Bad input: exit code 2.
    #[error(transparent)]
    Input(Box<crate::case::CaseError>),
    /// Bad data files: exit code 2.
    #[error(transparent)]
    Data(Box<stay_cable::aero_data::AeroError>),
    /// An experiment of the library failed: exit code 2 for bad data (an `aero-data` error, a
    /// refused cable or inventory row), else 1.
    #[error(transparent)]
    Model(Box<stay_cable::StayCableError>),
    /// A vortex simulation failed: exit code 1.
    #[error(transparent)]
    Vortex(#[from] stay_cable::vortex2d::VortexError),
    /// The vortex run of one rivulet angle failed: exit code 1.
    #[error("vortex run at phi = {phi_deg} deg: {source}")]
    VortexRun {
        /// The rivulet angle, degrees.
        phi_deg: f64,
        /// The error.
        source: stay_cable::vortex2d::VortexError,
    },
    /// A coupled run failed: exit code 1.
    #[error(transparent)]
    Coupled(Box<stay_cable::cable_coupled::CoupledError>),
    /// JSON (de)serialisation failed: exit code 1.
    #[error(transparent)]
    Json(#[from] serde_json::Error),
    /// An input file named on the command line cannot be read: exit code 2.
    #[error("cannot read {path}: {source}")]
    InputFile {
        /// The file.
        path: std::path::PathBuf,
        /// The error.
        source: std::io::Error,
    },
    /// Reading a file failed: exit code 1.
    #[error("cannot read {path}: {source}")]
    Read {
        /// The file.
        path: std::path::PathBuf,
        /// The error.
        source: std::io::Error,
    },
    /// A file read back (criterion estimates, fmm2d output, a CSV to plot) lacks what the command
    /// needs: exit code 1.
    #[error("{path}: {missing}")]
    Incomplete {
        /// The file.
        path: std::path::PathBuf,
        /// What is missing.
        missing: String,
    },
    /// An external program (cargo, python, pip) could not start: exit code 1.
    #[error("cannot run {program}: {source}")]
    Spawn {
        /// The command line.
        program: String,
        /// The error.
        source: std::io::Error,
    },
    /// An external program exited with failure: exit code 1.
    #[error("{program} failed: {status}")]
    Tool {
        /// The command line.
        program: String,
        /// Its exit status.
        status: std::process::ExitStatus,
    },
    /// A plot's data could not be read back or its drawing failed: exit code 1.
    #[error(transparent)]
    Plot(#[from] stay_cable_plot::PlotError),
    /// A thread pool could not be built: exit code 1.
    #[error(transparent)]
    ThreadPool(#[from] rayon::ThreadPoolBuildError),
    /// An analysis failed: exit code 1.
    #[error(transparent)]
    Linear(Box<stay_cable::cable_linear::LinearError>),
    /// A sweep's grid, shard or shards are bad (exit code 2), or writing its table failed (1).
    #[error(transparent)]
    Sweep(Box<crate::sweep::SweepError>),
    /// Writing output failed: exit code 1.
    #[error("cannot write {path}: {source}")]
    Write {
        /// The file.
        path: std::path::PathBuf,
        /// The error.
        source: std::io::Error,
    },
}

impl From<crate::sweep::SweepError> for ReportError {
    fn from(e: crate::sweep::SweepError) -> Self {
        Self::Sweep(Box::new(e))
    }
}

impl From<crate::case::CaseError> for ReportError {
    fn from(e: crate::case::CaseError) -> Self {
        Self::Input(Box::new(e))
    }
}

impl From<stay_cable::aero_data::AeroError> for ReportError {
    fn from(e: stay_cable::aero_data::AeroError) -> Self {
        Self::Data(Box::new(e))
    }
}

impl From<stay_cable::StayCableError> for ReportError {
    fn from(e: stay_cable::StayCableError) -> Self {
        Self::Model(Box::new(e))
    }
}

impl From<stay_cable::cable_coupled::CoupledError> for ReportError {
    fn from(e: stay_cable::cable_coupled::CoupledError) -> Self {
        Self::Coupled(Box::new(e))
    }
}

impl From<stay_cable::cable_linear::LinearError> for ReportError {
    fn from(e: stay_cable::cable_linear::LinearError) -> Self {
        Self::Linear(Box::new(e))
    }
}

/// The exit code of bad input: a file or value refused, an output folder that cannot be used.
pub const EXIT_BAD_INPUT: u8 = 2;
/// The exit code of an output that could not be written once the run had started.
pub const EXIT_WRITE_FAILED: u8 = 3;
/// The exit code of any other failure (a computation that broke down).
pub const EXIT_FAILURE: u8 = 1;

impl ReportError {
    /// The process exit code of this error: [`EXIT_BAD_INPUT`] (2) for bad input,
    /// [`EXIT_WRITE_FAILED`] (3) for an output that could not be written (a full disk, an I/O
    /// error midway), [`EXIT_FAILURE`] (1) for any other failure.
    pub fn exit_code(&self) -> u8 {
        match self {
            ReportError::Write { .. } => EXIT_WRITE_FAILED,
            ReportError::Sweep(e) if matches!(**e, crate::sweep::SweepError::Write { .. }) => {
                EXIT_WRITE_FAILED
            }
            ReportError::Input(_) | ReportError::Data(_) | ReportError::InputFile { .. } => {
                EXIT_BAD_INPUT
            }
            ReportError::Model(e)
                if matches!(
                    **e,
                    stay_cable::StayCableError::Aero(_)
                        | stay_cable::StayCableError::Inventory { .. }
                        | stay_cable::StayCableError::InvalidCable { .. }
                        | stay_cable::StayCableError::InvalidParameter { .. }
                        | stay_cable::StayCableError::UnknownWindProfile { .. }
                        | stay_cable::StayCableError::UnknownMeasuredSet { .. }
                        | stay_cable::StayCableError::UnknownAtlasAngle { .. }
                        | stay_cable::StayCableError::MeanLoadFile { .. }
                        | stay_cable::StayCableError::MeanLoadTable { .. }
                        | stay_cable::StayCableError::Sweep { .. }
                        | stay_cable::StayCableError::Shard { .. }
                ) =>
            {
                EXIT_BAD_INPUT
            }
            ReportError::Sweep(e) if e.is_bad_input() => EXIT_BAD_INPUT,
            _ => EXIT_FAILURE,
        }
    }
}

#[cfg(test)]
mod tests {
    /// The large library errors are boxed, so a `Result` of the commands stays small
    /// (clippy's `result_large_err` threshold is 128 bytes).
    #[test]
    fn the_error_stays_small() {
        assert!(size_of::<super::ReportError>() <= 72);
    }
}
