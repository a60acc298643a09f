//! `stay-cable sweep --merge DIR [--out DIR]`: join the shards `sweep-shard-K-of-N.parquet` of
//! a job array into `sweep.parquet`, the rows and the metadata a whole run writes.
//!
//! Before anything is written, every check is made on the files' footers: all shards name the
//! same N, each K in 0..N is there exactly once, the shard keys of each file match its name,
//! every other metadata pair (the grid, the coefficient set, the phi0 rule, the code revision)
//! equals shard 0's, shard K starts where shard K-1 ends, each holds `index_end - index_start`
//! rows, and the last ends at `grid_points`. The rows are then streamed shard by shard, each
//! row's `index` checked, through the writer of a whole run ([`super::table`]), with the shard
//! keys of a whole run (`shard_index` 0, `shard_count` 1, `index_start` 0, `index_end` the grid
//! size): the merged file is byte for byte the file of a whole run of the same grid and code.

use std::collections::BTreeMap;
use std::path::{Path, PathBuf};

use super::error::{ShardProblem, SweepError};
use super::shard::Shard;
use super::table::{ParquetReader, ParquetWriter};
use super::{SHARD_KEYS, open_output, with_shard_keys};
use crate::ReportError;

/// One shard file, opened, with its range checked.
struct Part {
    path: PathBuf,
    reader: ParquetReader,
    start: u64,
}

fn problem(path: &Path, problem: ShardProblem) -> SweepError {
    SweepError::Shard {
        file: path.to_owned(),
        problem: Box::new(problem),
    }
}

/// Shard 0: its name, its metadata pairs in file order, and its provenance (all but the shard
/// keys) that every other shard must equal.
struct Reference {
    name: String,
    pairs: Vec<(String, String)>,
    provenance: BTreeMap<String, String>,
}

/// The opened shards and the merged file's metadata.
type Checked = (Vec<Part>, Vec<(String, String)>);

fn file_name(path: &Path) -> String {
    path.file_name()
        .map(|n| n.to_string_lossy().into_owned())
        .unwrap_or_default()
}

/// The value of `key` in `metadata` as an integer.
fn integer_key(
    path: &Path,
    metadata: &BTreeMap<String, String>,
    key: &str,
) -> Result<u64, SweepError> {
    let value = metadata.get(key).ok_or_else(|| {
        problem(
            path,
            ShardProblem::MissingKey {
                key: key.to_owned(),
            },
        )
    })?;
    value.parse().map_err(|_| {
        problem(
            path,
            ShardProblem::BadValue {
                key: key.to_owned(),
                value: value.clone(),
                expected: "an integer".into(),
            },
        )
    })
}

/// The shard files of `dir`, sorted by K, with their N checked, duplicates and gaps refused.
fn shard_files(dir: &Path) -> Result<(usize, Vec<PathBuf>), ReportError> {
    let unreadable = |source| ReportError::InputFile {
        path: dir.to_owned(),
        source,
    };
    let mut found: Vec<(Shard, PathBuf)> = Vec::new();
    for entry in std::fs::read_dir(dir).map_err(unreadable)? {
        let path = entry.map_err(unreadable)?.path();
        match Shard::from_file_name(&file_name(&path), "parquet") {
            None => {}
            Some(None) => return Err(problem(&path, ShardProblem::Name).into()),
            Some(Some(shard)) => found.push((shard, path)),
        }
    }
    found.sort_by(|a, b| (a.0.index, &a.1).cmp(&(b.0.index, &b.1)));
    let Some((first, first_path)) = found.first().cloned() else {
        return Err(SweepError::NoShards {
            dir: dir.to_owned(),
        }
        .into());
    };
    for (shard, path) in &found {
        if shard.count != first.count {
            let mismatch = ShardProblem::CountDisagrees {
                count: shard.count,
                other: file_name(&first_path),
                other_count: first.count,
            };
            return Err(problem(path, mismatch).into());
        }
    }
    for pair in found.windows(2) {
        if pair[0].0.index == pair[1].0.index {
            let duplicate = ShardProblem::Duplicate {
                index: pair[1].0.index,
                other: file_name(&pair[0].1),
            };
            return Err(problem(&pair[1].1, duplicate).into());
        }
    }
    // K < N for each, no two alike: a gap exactly when there are fewer than N
    if let Some(index) = (0..first.count).find(|&k| found.get(k).is_none_or(|f| f.0.index != k)) {
        return Err(SweepError::MissingShard {
            dir: dir.to_owned(),
            index,
            count: first.count,
        }
        .into());
    }
    Ok((first.count, found.into_iter().map(|(_, p)| p).collect()))
}

/// Open every shard and check its metadata against its name and shard 0's; return the parts
/// and the merged file's metadata.
fn check(dir: &Path, count: usize, paths: Vec<PathBuf>) -> Result<Checked, ReportError> {
    let mut parts = Vec::new();
    let mut reference: Option<Reference> = None;
    let mut next = 0;
    for (index, path) in paths.into_iter().enumerate() {
        let file = std::fs::File::open(&path).map_err(|source| ReportError::InputFile {
            path: path.clone(),
            source,
        })?;
        let reader =
            ParquetReader::open(file).map_err(|e| problem(&path, ShardProblem::Unreadable(e)))?;
        let pairs = reader.metadata();
        let metadata: BTreeMap<String, String> = pairs.iter().cloned().collect();
        // the grid first: a shard of another grid is that, whatever its range
        let provenance: BTreeMap<String, String> = metadata
            .iter()
            .map(|(k, v)| (k.clone(), v.clone()))
            .filter(|(k, _)| !SHARD_KEYS.contains(&k.as_str()))
            .collect();
        match &reference {
            None => {
                reference = Some(Reference {
                    name: file_name(&path),
                    pairs,
                    provenance,
                });
            }
            Some(Reference {
                name,
                provenance: expected,
                ..
            }) => {
                let keys = expected.keys().chain(provenance.keys());
                if let Some(key) = keys
                    .into_iter()
                    .find(|k| expected.get(*k) != provenance.get(*k))
                {
                    let differs = ShardProblem::Provenance {
                        key: key.clone(),
                        value: provenance.get(key).cloned(),
                        reference: name.clone(),
                        reference_value: expected.get(key).cloned(),
                    };
                    return Err(problem(&path, differs).into());
                }
            }
        }
        for (key, expected) in [("shard_index", index), ("shard_count", count)] {
            if integer_key(&path, &metadata, key)? != expected as u64 {
                let value = metadata.get(key).cloned().unwrap_or_default();
                let expected = format!("{expected} (from the file name)");
                let bad = ShardProblem::BadValue {
                    key: key.into(),
                    value,
                    expected,
                };
                return Err(problem(&path, bad).into());
            }
        }
        let (start, end) = (
            integer_key(&path, &metadata, "index_start")?,
            integer_key(&path, &metadata, "index_end")?,
        );
        if start != next {
            let gap = ShardProblem::NotContiguous {
                start,
                expected: next,
            };
            return Err(problem(&path, gap).into());
        }
        let rows = reader.rows();
        if end < start || rows != end - start {
            return Err(problem(&path, ShardProblem::Rows { rows, start, end }).into());
        }
        next = end;
        parts.push(Part {
            path,
            reader,
            start,
        });
    }
    let Some(Reference {
        name: first,
        pairs,
        provenance,
    }) = reference
    else {
        return Err(SweepError::NoShards {
            dir: dir.to_owned(),
        }
        .into());
    };
    let points = integer_key(&dir.join(&first), &provenance, "grid_points")?;
    if next != points {
        return Err(SweepError::Uncovered {
            dir: dir.to_owned(),
            end: next,
            points,
        }
        .into());
    }
    let whole = Shard { index: 0, count: 1 };
    let metadata = with_shard_keys(pairs, whole, &(0..points as usize));
    Ok((parts, metadata))
}

/// Merge the shards of `dir` into `out/sweep.parquet`.
pub fn run(dir: &Path, out: &Path) -> Result<(), ReportError> {
    let started = std::time::Instant::now();
    let (count, paths) = shard_files(dir)?;
    let (parts, metadata) = check(dir, count, paths)?;
    let path = out.join("sweep.parquet");
    let mut file = open_output(out, &path)?;
    let write_error = |source| SweepError::Write {
        path: path.clone(),
        source,
    };
    let mut writer = ParquetWriter::new(&mut file, &metadata).map_err(write_error)?;
    let mut rows_written = 0;
    for part in &parts {
        let mut expected = part.start;
        for group in 0..part.reader.row_groups() {
            let rows = part
                .reader
                .read_group(group)
                .map_err(|e| problem(&part.path, ShardProblem::Unreadable(e)))?;
            for &found in &rows.index {
                if found != expected {
                    let row = expected - part.start;
                    let wrong = ShardProblem::Index {
                        row,
                        found,
                        expected,
                    };
                    return Err(problem(&part.path, wrong).into());
                }
                expected += 1;
            }
            rows_written += rows.len();
            writer.push(rows).map_err(write_error)?;
        }
    }
    writer.finish().map_err(write_error)?;
    file.commit()?;
    #[allow(clippy::print_stdout)] // the command's output
    {
        println!(
            "sweep: merged {count} shards ({rows_written} points) in {:.2} s; wrote {}",
            started.elapsed().as_secs_f64(),
            path.display()
        );
    }
    Ok(())
}
