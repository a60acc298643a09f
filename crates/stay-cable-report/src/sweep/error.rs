//! What can go wrong in `stay-cable sweep`: the shard asked for, the grid file, the shards of a
//! merge, and the writing of the table. Everything but [`SweepError::Write`] is bad input (exit
//! code 2); every message names the value, the file or the metadata key at fault.

use std::path::PathBuf;

use super::table::TableError;

/// An error of `stay-cable sweep`.
#[derive(Debug, thiserror::Error)]
pub enum SweepError {
    /// `--shard` is not of the form K/N.
    #[error("--shard {text:?} is not K/N (0-based K, 0 <= K < N; e.g. --shard 3/16)")]
    ShardText {
        /// The text given.
        text: String,
    },
    /// A shard index that is not below the shard count.
    #[error(
        "{origin}: shard {index} of {count} does not exist (0-based K must satisfy 0 <= K < N)"
    )]
    ShardRange {
        /// K.
        index: usize,
        /// N.
        count: usize,
        /// Where K and N came from (`--shard 4/4`, or the Slurm variables and their values).
        origin: String,
    },
    /// A Slurm job-array variable that is not a non-negative integer.
    #[error("environment variable {name}={value:?} is not a non-negative integer")]
    SlurmVariable {
        /// The variable.
        name: &'static str,
        /// Its value.
        value: String,
    },
    /// A Slurm array task ID below the array's first or between its steps.
    #[error(
        "SLURM_ARRAY_TASK_ID={id} is not SLURM_ARRAY_TASK_MIN={min} plus a multiple of \
         SLURM_ARRAY_TASK_STEP={step}: pass --shard K/N"
    )]
    SlurmOffArray {
        /// The task ID.
        id: usize,
        /// The array's first ID.
        min: usize,
        /// Its step.
        step: usize,
    },
    /// One of `SLURM_ARRAY_TASK_ID` and `SLURM_ARRAY_TASK_COUNT` is set, the other not.
    #[error(
        "{present} is set but {absent} is not: pass --shard K/N to say which part of the grid \
         this task computes"
    )]
    SlurmIncomplete {
        /// The variable that is set.
        present: &'static str,
        /// The one that is missing.
        absent: &'static str,
    },
    /// Neither `--grid` nor `--merge` was given.
    #[error("give --grid FILE.toml (compute a sweep) or --merge DIR (merge its shards)")]
    NothingToDo,
    /// The grid file is not a valid sweep description.
    #[error("grid {path}: {source}")]
    Grid {
        /// The grid file.
        path: PathBuf,
        /// What the library refused, with the key.
        source: Box<stay_cable::StayCableError>,
    },
    /// A merge found no shard files.
    #[error("{dir}: no shard files sweep-shard-K-of-N.parquet to merge")]
    NoShards {
        /// The folder.
        dir: PathBuf,
    },
    /// A shard file of a merge is unusable.
    #[error("{file}: {problem}")]
    Shard {
        /// The shard file.
        file: PathBuf,
        /// What is wrong with it.
        problem: Box<ShardProblem>,
    },
    /// A merge lacks a shard.
    #[error("{dir}: shard {index} of {count} (sweep-shard-{index}-of-{count}.parquet) is missing")]
    MissingShard {
        /// The folder.
        dir: PathBuf,
        /// The missing K.
        index: usize,
        /// N.
        count: usize,
    },
    /// The shards of a merge end before the grid does.
    #[error("{dir}: the shards cover grid indices 0..{end}, but the grid has {points} points")]
    Uncovered {
        /// The folder.
        dir: PathBuf,
        /// The end of the last shard.
        end: u64,
        /// The grid's `grid_points`.
        points: u64,
    },
    /// Writing the table failed midway (exit code 1).
    #[error("cannot write {path}: {source}")]
    Write {
        /// The file.
        path: PathBuf,
        /// The error.
        source: TableError,
    },
}

impl SweepError {
    /// Bad input (exit code 2), not a failure of ours.
    pub fn is_bad_input(&self) -> bool {
        !matches!(self, Self::Write { .. })
    }
}

/// What is wrong with one shard file of a merge.
#[derive(Debug, thiserror::Error)]
pub enum ShardProblem {
    /// The name is `sweep-shard-*-of-*.parquet` without two integers.
    #[error("not named sweep-shard-K-of-N.parquet with integers K < N")]
    Name,
    /// The file cannot be read as a sweep table.
    #[error("{0}")]
    Unreadable(TableError),
    /// Its N differs from another shard's.
    #[error("a shard of {count}, but {other} is a shard of {other_count}")]
    CountDisagrees {
        /// N of this file.
        count: usize,
        /// The other file.
        other: String,
        /// Its N.
        other_count: usize,
    },
    /// Two files claim the same K.
    #[error("shard {index} again: {other} is shard {index} too")]
    Duplicate {
        /// K.
        index: usize,
        /// The other file.
        other: String,
    },
    /// A key every sweep file has is missing.
    #[error("metadata key {key} is missing")]
    MissingKey {
        /// The key.
        key: String,
    },
    /// A shard key whose value is not what the file name or the format says.
    #[error("metadata key {key} = {value:?}, expected {expected}")]
    BadValue {
        /// The key.
        key: String,
        /// Its value.
        value: String,
        /// What it should be.
        expected: String,
    },
    /// A provenance key that differs from shard 0's: another grid, coefficient set or code.
    #[error(
        "metadata key {key} is {value:?} here but {reference_value:?} in {reference}: \
         the shards are not of one grid and one code"
    )]
    Provenance {
        /// The key.
        key: String,
        /// Its value here (`None`: absent).
        value: Option<String>,
        /// The reference shard file.
        reference: String,
        /// Its value there (`None`: absent).
        reference_value: Option<String>,
    },
    /// A shard that does not start where the previous one ended.
    #[error("starts at grid index {start}, but the shards before it end at {expected}")]
    NotContiguous {
        /// Its `index_start`.
        start: u64,
        /// The previous shard's `index_end` (0 for the first).
        expected: u64,
    },
    /// A row count that is not `index_end - index_start`.
    #[error("holds {rows} rows, but its metadata says grid indices {start}..{end}")]
    Rows {
        /// Rows in the file.
        rows: u64,
        /// `index_start`.
        start: u64,
        /// `index_end`.
        end: u64,
    },
    /// An `index` column that is not the shard's range in order.
    #[error("row {row} has index {found}, expected {expected}")]
    Index {
        /// The row in the file.
        row: u64,
        /// Its index.
        found: u64,
        /// The index it should have.
        expected: u64,
    },
}
