//! `stay-cable sweep --grid FILE.toml [--aero FILE] [--phi0 FILE] [--out DIR] [--shard K/N]
//! [--format parquet|csv] [--threads N]`: a linear stability sweep ([`stay_cable::sweep`]) as
//! one long table, whole or in shards for plain job arrays; `stay-cable sweep --merge DIR
//! [--out DIR]` joins the shards (`merge`).
//!
//! * The whole grid writes `sweep.parquet` in `--out` (default `target/sweep`); `--shard K/N`
//!   (0-based, 0 <= K < N) writes `sweep-shard-K-of-N.parquet`, the contiguous index range
//!   `SweepGrid::shard(K, N)`. Without `--shard`, a Slurm array task (`SLURM_ARRAY_TASK_ID`,
//!   `SLURM_ARRAY_TASK_COUNT`) computes shard (ID - MIN) / STEP of COUNT ([`shard`]).
//! * Columns and encodings: [`table`]. The file's key-value metadata holds every pair of
//!   `SweepGrid::provenance`, `code_revision`, and the shard keys `shard_index`, `shard_count`,
//!   `index_start`, `index_end` (end exclusive); a whole run has `0`, `1`, `0`, the grid size.
//! * `--format csv` writes the same columns as `sweep.csv` (or `sweep-shard-K-of-N.csv`) with the
//!   metadata beside it as a JSON object (`sweep.json`); only Parquet shards are merged.
//!
//! A bad grid file, shard or table is refused with exit code 2 before anything is computed;
//! the table is streamed to a temporary file and renamed into place when complete.

pub mod error;
mod merge;
pub mod shard;
pub mod table;

use std::num::NonZeroUsize;
use std::ops::Range;
use std::path::{Path, PathBuf};
use std::time::Instant;

use stay_cable::sweep::{PointOutcome, SweepGrid, SweepRows, SweepSpec};

use crate::ReportError;
use crate::case::CaseError;
use crate::output::prepare_output_folder;
use crate::output::{AtomicFile, revision, write_atomic};
use crate::reproduce::inputs::load_scenario;

pub use error::SweepError;
use shard::Shard;
use table::{CsvWriter, ParquetWriter};

/// The metadata keys that differ between the shards of one grid.
pub const SHARD_KEYS: [&str; 4] = ["shard_index", "shard_count", "index_start", "index_end"];

/// Points evaluated between two progress updates (and two pushes to the writer).
const CHUNK: usize = 1 << 16;

/// The table format.
#[derive(Clone, Copy, PartialEq, Eq, clap::ValueEnum)]
pub enum Format {
    /// Apache Parquet (typed columns, the provenance as key-value metadata).
    Parquet,
    /// CSV with a header row, and the metadata in a JSON file beside it.
    Csv,
}

impl Format {
    fn extension(self) -> &'static str {
        match self {
            Self::Parquet => "parquet",
            Self::Csv => "csv",
        }
    }
}

/// Arguments of `sweep`.
#[derive(clap::Args)]
pub struct Args {
    /// The grid description (TOML: cable, structural_damping_scale, wind_speed_mps,
    /// characteristic_radius_m, phi0_deg; see examples/sweep-light.toml).
    #[arg(long, value_name = "FILE.toml", conflicts_with = "merge")]
    grid: Option<PathBuf>,
    /// A coefficient table (CSV or JSON) replacing the default set.
    #[arg(long, conflicts_with = "merge")]
    aero: Option<PathBuf>,
    /// A phi0(U) table (CSV or JSON) replacing the frictionless equilibrium.
    #[arg(long, conflicts_with = "merge")]
    phi0: Option<PathBuf>,
    /// Output folder [default: target/sweep; with --merge, the folder of the shards].
    #[arg(long, value_name = "DIR")]
    out: Option<PathBuf>,
    /// Compute only shard K of N (0-based, 0 <= K < N) and write sweep-shard-K-of-N.parquet;
    /// without it, a Slurm array task computes its own shard, anything else the whole grid.
    #[arg(long, value_name = "K/N", conflicts_with = "merge")]
    shard: Option<String>,
    /// Table format.
    #[arg(long, value_enum, default_value_t = Format::Parquet, conflicts_with = "merge")]
    format: Format,
    /// Worker threads [default: one per core].
    #[arg(long, value_name = "N")]
    threads: Option<NonZeroUsize>,
    /// Merge the files sweep-shard-K-of-N.parquet of DIR into DIR/sweep.parquet (the rows and
    /// metadata of a whole run) instead of computing.
    #[arg(long, value_name = "DIR")]
    merge: Option<PathBuf>,
}

/// Run the command.
pub fn run(args: &Args) -> Result<(), ReportError> {
    if let Some(dir) = &args.merge {
        return merge::run(dir, args.out.as_deref().unwrap_or(dir));
    }
    let Some(grid_path) = &args.grid else {
        return Err(SweepError::NothingToDo.into());
    };
    let shard = shard::choose(args.shard.as_deref(), |name| std::env::var(name).ok())?;
    let text = std::fs::read_to_string(grid_path).map_err(|source| ReportError::InputFile {
        path: grid_path.clone(),
        source,
    })?;
    let grid_error = |source| SweepError::Grid {
        path: grid_path.clone(),
        source: Box::new(source),
    };
    let spec = SweepSpec::from_toml_str(&text).map_err(grid_error)?;
    let (scenario, _) = load_scenario(args.aero.as_deref(), args.phi0.as_deref())?;
    let mut pool = rayon::ThreadPoolBuilder::new();
    if let Some(n) = args.threads {
        pool = pool.num_threads(n.get());
    }
    let pool = pool.build()?;
    pool.install(|| {
        let grid = SweepGrid::new(&scenario, &spec).map_err(grid_error)?;
        let shard = shard.unwrap_or(Shard { index: 0, count: 1 });
        let range = grid.shard(shard.index, shard.count)?;
        let mut metadata = grid.provenance();
        metadata.push(("code_revision".into(), revision()));
        let metadata = with_shard_keys(metadata, shard, &range);
        let out = args.out.as_deref().unwrap_or(Path::new("target/sweep"));
        let name = if shard.count == 1 {
            format!("sweep.{}", args.format.extension())
        } else {
            shard.file_name(args.format.extension())
        };
        let path = out.join(&name);
        let file = open_output(out, &path)?;
        let started = Instant::now();
        let tally = compute(&grid, range.clone(), args.format, &metadata, file, &path)?;
        if args.format == Format::Csv {
            let object: serde_json::Map<String, serde_json::Value> = metadata
                .iter()
                .map(|(k, v)| (k.clone(), serde_json::Value::String(v.clone())))
                .collect();
            let sidecar = path.with_extension("json");
            write_atomic(&sidecar, &serde_json::to_vec_pretty(&object)?)?;
        }
        let part = if shard.count == 1 {
            "the whole grid".to_owned()
        } else {
            format!("shard {} of {}", shard.index, shard.count)
        };
        #[allow(clippy::print_stdout)] // the command's output
        {
            println!(
                "sweep: {} points ({part}: grid indices {}..{} of {}) in {:.2} s on {} threads: \
                 {} stable, {} unstable, {} without equilibrium; wrote {}",
                range.len(),
                range.start,
                range.end,
                grid.len(),
                started.elapsed().as_secs_f64(),
                rayon::current_num_threads(),
                tally[0],
                tally[1],
                tally[2],
                path.display()
            );
        }
        Ok(())
    })
}

/// The provenance with the shard keys of `shard`, grid indices `range`, at the end (replacing any
/// already there): the same pairs in the same order for a whole run and a merge.
pub fn with_shard_keys(
    mut metadata: Vec<(String, String)>,
    shard: Shard,
    range: &Range<usize>,
) -> Vec<(String, String)> {
    metadata.retain(|(k, _)| !SHARD_KEYS.contains(&k.as_str()));
    metadata.extend(
        SHARD_KEYS
            .into_iter()
            .zip([shard.index, shard.count, range.start, range.end])
            .map(|(k, v)| (k.to_owned(), v.to_string())),
    );
    metadata
}

/// Make the output folder and the temporary file of `path`: bad input if either fails.
pub(crate) fn open_output(out: &Path, path: &Path) -> Result<AtomicFile, ReportError> {
    prepare_output_folder(out)?;
    AtomicFile::create(path).map_err(|source| {
        CaseError::OutputNotWritable {
            path: out.to_owned(),
            source,
        }
        .into()
    })
}

/// The writer of either format, fed in grid order.
enum Sink<'a> {
    Parquet(ParquetWriter<&'a mut AtomicFile>),
    Csv(CsvWriter<&'a mut AtomicFile>),
}

/// Evaluate `range` chunk by chunk into `file`, commit it, and count the outcomes (stable,
/// unstable, no equilibrium).
fn compute(
    grid: &SweepGrid,
    range: Range<usize>,
    format: Format,
    metadata: &[(String, String)],
    mut file: AtomicFile,
    path: &Path,
) -> Result<[usize; 3], ReportError> {
    let write_error = |source| SweepError::Write {
        path: path.to_owned(),
        source,
    };
    let progress = indicatif::ProgressBar::new(range.len() as u64).with_message("sweep");
    progress.set_style(
        indicatif::ProgressStyle::with_template("{msg} [{bar:40}] {pos}/{len} points ({eta})")
            .unwrap_or_else(|_| indicatif::ProgressStyle::default_bar()),
    );
    let mut tally = [0; 3];
    {
        let mut sink = match format {
            Format::Parquet => {
                Sink::Parquet(ParquetWriter::new(&mut file, metadata).map_err(write_error)?)
            }
            Format::Csv => Sink::Csv(CsvWriter::new(&mut file).map_err(write_error)?),
        };
        for start in range.clone().step_by(CHUNK) {
            let rows: SweepRows = grid.evaluate(start..range.end.min(start + CHUNK))?;
            for outcome in &rows.outcome {
                tally[match outcome {
                    PointOutcome::Stable => 0,
                    PointOutcome::Unstable => 1,
                    PointOutcome::NoEquilibrium => 2,
                }] += 1;
            }
            progress.inc(rows.len() as u64);
            match &mut sink {
                Sink::Parquet(w) => w.push(rows),
                Sink::Csv(w) => w.push(&rows),
            }
            .map_err(write_error)?;
        }
        match sink {
            Sink::Parquet(w) => w.finish().map(drop),
            Sink::Csv(w) => w.finish().map(drop),
        }
        .map_err(write_error)?;
    }
    progress.finish_and_clear();
    file.commit()?;
    Ok(tally)
}
