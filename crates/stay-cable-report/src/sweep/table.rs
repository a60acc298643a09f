//! The sweep table on disk: Parquet (long format, one row per point, typed columns, the grid's
//! provenance as file key-value metadata) and CSV (the same columns, an empty field for a null).
//!
//! Parquet columns, in order: `index` INT64, `structural_damping_scale`, `wind_speed_mps`,
//! `characteristic_radius_m` DOUBLE (required), `phi0_deg`, `stability_index`,
//! `growth_rate_per_s`, `mode_character` DOUBLE (optional: null on `no_equilibrium` rows) and
//! `outcome` UTF8 (`stable`, `unstable`, `no_equilibrium`). Encodings: delta for the index,
//! dictionary for the axes and the outcome, byte-stream-split for the results; Snappy pages.
//! Row groups hold [`ROW_GROUP_ROWS`] rows, the last fewer, and the writer keeps no clock or
//! random state: equal rows and metadata give equal bytes, however the rows were pushed.
//!
//! `benches/sweep_write.rs` times the two writers (`cargo xtask bench`).

use std::io::Write;
use std::sync::Arc;

use parquet::basic::{Compression, Encoding};
use parquet::column::reader::ColumnReader;
use parquet::data_type::{ByteArray, ByteArrayType, DataType, DoubleType, Int64Type};
use parquet::errors::ParquetError;
use parquet::file::metadata::KeyValue;
use parquet::file::properties::WriterProperties;
use parquet::file::reader::{FileReader, SerializedFileReader};
use parquet::file::writer::SerializedFileWriter;
use parquet::schema::parser::parse_message_type;
use parquet::schema::types::{ColumnPath, SchemaDescriptor};
use stay_cable::sweep::{PointOutcome, SweepRows};

/// The column names, in file order.
pub const COLUMNS: [&str; 9] = [
    "index",
    "structural_damping_scale",
    "wind_speed_mps",
    "characteristic_radius_m",
    "phi0_deg",
    "stability_index",
    "growth_rate_per_s",
    "mode_character",
    "outcome",
];

/// The Parquet schema of a sweep table.
const SCHEMA: &str = "message sweep {
    REQUIRED INT64 index;
    REQUIRED DOUBLE structural_damping_scale;
    REQUIRED DOUBLE wind_speed_mps;
    REQUIRED DOUBLE characteristic_radius_m;
    OPTIONAL DOUBLE phi0_deg;
    OPTIONAL DOUBLE stability_index;
    OPTIONAL DOUBLE growth_rate_per_s;
    OPTIONAL DOUBLE mode_character;
    REQUIRED BYTE_ARRAY outcome (UTF8);
}";

/// Rows per row group (the last group of a file holds the rest).
pub const ROW_GROUP_ROWS: usize = 1 << 20;

/// The results: unique values, stored byte-stream-split rather than in a dictionary.
const RESULT_COLUMNS: [&str; 3] = ["stability_index", "growth_rate_per_s", "mode_character"];

/// The outcomes in the order of their words.
const OUTCOMES: [PointOutcome; 3] = [
    PointOutcome::Stable,
    PointOutcome::Unstable,
    PointOutcome::NoEquilibrium,
];

/// A failure to write or read a sweep table.
#[derive(Debug, thiserror::Error)]
pub enum TableError {
    /// The Parquet library failed (a corrupt or truncated file).
    #[error("parquet: {0}")]
    Parquet(ParquetError),
    /// Reading or writing the file failed (a full disk): the cause in words.
    #[error("{0}")]
    Io(std::io::Error),
    /// Writing CSV failed.
    #[error("csv: {0}")]
    Csv(#[from] csv::Error),
    /// A readable Parquet file that is not a sweep table (other columns, types, values).
    #[error("not a sweep table: {detail}")]
    NotSweep {
        /// What differs.
        detail: String,
    },
}

impl From<ParquetError> for TableError {
    /// An I/O error the Parquet library passes on is the I/O error, said as such.
    fn from(e: ParquetError) -> Self {
        match e {
            ParquetError::External(inner) => match inner.downcast::<std::io::Error>() {
                Ok(io) => Self::Io(*io),
                Err(other) => Self::Parquet(ParquetError::External(other)),
            },
            other => Self::Parquet(other),
        }
    }
}

fn not_sweep(detail: impl Into<String>) -> TableError {
    TableError::NotSweep {
        detail: detail.into(),
    }
}

fn schema() -> Result<SchemaDescriptor, TableError> {
    Ok(SchemaDescriptor::new(Arc::new(parse_message_type(SCHEMA)?)))
}

fn properties(metadata: &[(String, String)]) -> WriterProperties {
    let pairs = metadata
        .iter()
        .map(|(k, v)| KeyValue::new(k.clone(), v.clone()))
        .collect();
    let mut builder = WriterProperties::builder()
        .set_compression(Compression::SNAPPY)
        .set_key_value_metadata(Some(pairs))
        .set_column_dictionary_enabled(ColumnPath::from("index"), false)
        .set_column_encoding(ColumnPath::from("index"), Encoding::DELTA_BINARY_PACKED);
    for name in RESULT_COLUMNS {
        builder = builder
            .set_column_dictionary_enabled(ColumnPath::from(name), false)
            .set_column_encoding(ColumnPath::from(name), Encoding::BYTE_STREAM_SPLIT);
    }
    builder.build()
}

/// The present values and the definition levels (1 present, 0 null) of an optional column.
fn split_optional(column: &[Option<f64>]) -> (Vec<f64>, Vec<i16>) {
    let values = column.iter().flatten().copied().collect();
    let levels = column.iter().map(|v| i16::from(v.is_some())).collect();
    (values, levels)
}

/// Move the rows from `at` on out of `rows`, returning them.
fn split_rows(rows: &mut SweepRows, at: usize) -> SweepRows {
    SweepRows {
        index: rows.index.split_off(at),
        structural_damping_scale: rows.structural_damping_scale.split_off(at),
        wind_speed_mps: rows.wind_speed_mps.split_off(at),
        characteristic_radius_m: rows.characteristic_radius_m.split_off(at),
        phi0_deg: rows.phi0_deg.split_off(at),
        stability_index: rows.stability_index.split_off(at),
        growth_rate_per_s: rows.growth_rate_per_s.split_off(at),
        mode_character: rows.mode_character.split_off(at),
        outcome: rows.outcome.split_off(at),
    }
}

/// A Parquet sweep table being written: rows are pushed in grid order, in any batches.
pub struct ParquetWriter<W: Write + Send> {
    writer: SerializedFileWriter<W>,
    pending: SweepRows,
    words: [ByteArray; 3],
}

impl<W: Write + Send> ParquetWriter<W> {
    /// Start a table on `sink` with the key-value `metadata`.
    ///
    /// # Errors
    /// [`TableError::Parquet`] when the header cannot be written.
    pub fn new(sink: W, metadata: &[(String, String)]) -> Result<Self, TableError> {
        let schema = schema()?.root_schema_ptr();
        let writer = SerializedFileWriter::new(sink, schema, Arc::new(properties(metadata)))?;
        Ok(Self {
            writer,
            pending: SweepRows::default(),
            words: OUTCOMES.map(|o| ByteArray::from(o.as_str())),
        })
    }

    /// Append `rows`, writing every full row group.
    ///
    /// # Errors
    /// [`TableError::Parquet`] when writing fails.
    pub fn push(&mut self, rows: SweepRows) -> Result<(), TableError> {
        self.pending.extend(rows);
        while self.pending.len() >= ROW_GROUP_ROWS {
            let rest = split_rows(&mut self.pending, ROW_GROUP_ROWS);
            let group = std::mem::replace(&mut self.pending, rest);
            self.write_group(&group)?;
        }
        Ok(())
    }

    /// Write the last row group and the footer; return the sink.
    ///
    /// # Errors
    /// [`TableError::Parquet`] when writing fails.
    pub fn finish(mut self) -> Result<W, TableError> {
        if !self.pending.is_empty() {
            let group = std::mem::take(&mut self.pending);
            self.write_group(&group)?;
        }
        Ok(self.writer.into_inner()?)
    }

    fn write_group(&mut self, rows: &SweepRows) -> Result<(), TableError> {
        let mut group = self.writer.next_row_group()?;
        let mut column = |values: Column<'_>| -> Result<(), TableError> {
            let mut writer = group
                .next_column()?
                .ok_or_else(|| not_sweep("more columns written than the schema has"))?;
            match values {
                Column::Int64(v) => write_values::<Int64Type>(writer.untyped(), v, None)?,
                Column::Double(v, levels) => {
                    write_values::<DoubleType>(writer.untyped(), v, levels)?;
                }
                Column::Bytes(v) => write_values::<ByteArrayType>(writer.untyped(), v, None)?,
            }
            writer.close()?;
            Ok(())
        };
        // grid indices are below 2^63 (a grid that large could not be held)
        let index: Vec<i64> = rows.index.iter().map(|&k| k as i64).collect();
        column(Column::Int64(&index))?;
        column(Column::Double(&rows.structural_damping_scale, None))?;
        column(Column::Double(&rows.wind_speed_mps, None))?;
        column(Column::Double(&rows.characteristic_radius_m, None))?;
        for optional in [
            &rows.phi0_deg,
            &rows.stability_index,
            &rows.growth_rate_per_s,
            &rows.mode_character,
        ] {
            let (values, levels) = split_optional(optional);
            column(Column::Double(&values, Some(&levels)))?;
        }
        let words: Vec<ByteArray> = rows
            .outcome
            .iter()
            .map(|o| {
                self.words[match o {
                    PointOutcome::Stable => 0,
                    PointOutcome::Unstable => 1,
                    PointOutcome::NoEquilibrium => 2,
                }]
                .clone()
            })
            .collect();
        column(Column::Bytes(&words))?;
        group.close()?;
        Ok(())
    }
}

/// The values of one column of a row group.
enum Column<'a> {
    Int64(&'a [i64]),
    Double(&'a [f64], Option<&'a [i16]>),
    Bytes(&'a [ByteArray]),
}

fn write_values<T: DataType>(
    writer: &mut parquet::column::writer::ColumnWriter<'_>,
    values: &[T::T],
    levels: Option<&[i16]>,
) -> Result<(), TableError> {
    T::get_column_writer_mut(writer)
        .ok_or_else(|| not_sweep("a column written with the wrong type"))?
        .write_batch(values, levels, None)?;
    Ok(())
}

/// Write `rows` as CSV on `sink`: a header with [`COLUMNS`], numbers in Rust's shortest
/// round-trip form (the same `f64` values as the Parquet file), an empty field for a null.
pub struct CsvWriter<W: Write> {
    writer: csv::Writer<W>,
}

impl<W: Write> CsvWriter<W> {
    /// Start a table with its header row.
    ///
    /// # Errors
    /// [`TableError::Csv`] when writing fails.
    pub fn new(sink: W) -> Result<Self, TableError> {
        let mut writer = csv::Writer::from_writer(sink);
        writer.write_record(COLUMNS)?;
        Ok(Self { writer })
    }

    /// Append `rows`.
    ///
    /// # Errors
    /// [`TableError::Csv`] when writing fails.
    pub fn push(&mut self, rows: &SweepRows) -> Result<(), TableError> {
        let optional = |v: Option<f64>| v.map_or(String::new(), |x| x.to_string());
        for i in 0..rows.len() {
            self.writer.write_record([
                rows.index[i].to_string(),
                rows.structural_damping_scale[i].to_string(),
                rows.wind_speed_mps[i].to_string(),
                rows.characteristic_radius_m[i].to_string(),
                optional(rows.phi0_deg[i]),
                optional(rows.stability_index[i]),
                optional(rows.growth_rate_per_s[i]),
                optional(rows.mode_character[i]),
                rows.outcome[i].as_str().to_owned(),
            ])?;
        }
        Ok(())
    }

    /// Flush and return the sink.
    ///
    /// # Errors
    /// [`TableError::Csv`] when flushing fails.
    pub fn finish(self) -> Result<W, TableError> {
        self.writer
            .into_inner()
            .map_err(|e| TableError::Csv(csv::Error::from(e.into_error())))
    }
}

/// A Parquet sweep table opened for reading (its footer read, its schema checked).
pub struct ParquetReader {
    reader: SerializedFileReader<std::fs::File>,
}

impl ParquetReader {
    /// Open `file`.
    ///
    /// # Errors
    /// [`TableError::Parquet`] for a file that is not Parquet; [`TableError::NotSweep`] for
    /// other columns.
    pub fn open(file: std::fs::File) -> Result<Self, TableError> {
        let reader = SerializedFileReader::new(file)?;
        let expected = schema()?;
        let found = reader.metadata().file_metadata().schema_descr();
        let describe = |s: &SchemaDescriptor| -> Vec<String> {
            s.columns()
                .iter()
                .map(|c| {
                    format!(
                        "{} {} (def {}, rep {})",
                        c.name(),
                        c.physical_type(),
                        c.max_def_level(),
                        c.max_rep_level()
                    )
                })
                .collect()
        };
        let (want, got) = (describe(&expected), describe(found));
        if want != got {
            return Err(not_sweep(format!(
                "columns [{}], expected [{}]",
                got.join(", "),
                want.join(", ")
            )));
        }
        Ok(Self { reader })
    }

    /// The file's key-value metadata, in file order (a key without a value reads as "").
    pub fn metadata(&self) -> Vec<(String, String)> {
        self.reader
            .metadata()
            .file_metadata()
            .key_value_metadata()
            .map(|kv| {
                kv.iter()
                    .map(|p| (p.key.clone(), p.value.clone().unwrap_or_default()))
                    .collect()
            })
            .unwrap_or_default()
    }

    /// Rows in the file.
    pub fn rows(&self) -> u64 {
        u64::try_from(self.reader.metadata().file_metadata().num_rows()).unwrap_or(0)
    }

    /// Row groups in the file.
    pub fn row_groups(&self) -> usize {
        self.reader.num_row_groups()
    }

    /// The rows of row group `i`.
    ///
    /// # Errors
    /// [`TableError::Parquet`] for a corrupt page; [`TableError::NotSweep`] for a value that no
    /// sweep writes (a negative index, an unknown outcome word).
    pub fn read_group(&self, i: usize) -> Result<SweepRows, TableError> {
        let group = self.reader.get_row_group(i)?;
        let n = usize::try_from(group.metadata().num_rows())
            .map_err(|_| not_sweep(format!("row group {i} has a negative row count")))?;
        let column = |j: usize| group.get_column_reader(j);
        let required = |j: usize| read_values::<DoubleType>(column(j)?, n, false).map(|v| v.0);
        let optional = |j: usize| -> Result<Vec<Option<f64>>, TableError> {
            let (values, levels) = read_values::<DoubleType>(column(j)?, n, true)?;
            let mut values = values.into_iter();
            Ok(levels
                .iter()
                .map(|&l| if l > 0 { values.next() } else { None })
                .collect())
        };
        let index = read_values::<Int64Type>(column(0)?, n, false)?.0;
        let words = read_values::<ByteArrayType>(column(8)?, n, false)?.0;
        Ok(SweepRows {
            index: index
                .into_iter()
                .map(|k| u64::try_from(k).map_err(|_| not_sweep(format!("index {k}"))))
                .collect::<Result<_, _>>()?,
            structural_damping_scale: required(1)?,
            wind_speed_mps: required(2)?,
            characteristic_radius_m: required(3)?,
            phi0_deg: optional(4)?,
            stability_index: optional(5)?,
            growth_rate_per_s: optional(6)?,
            mode_character: optional(7)?,
            outcome: words
                .iter()
                .map(|w| {
                    OUTCOMES
                        .into_iter()
                        .find(|o| o.as_str().as_bytes() == w.data())
                        .ok_or_else(|| {
                            not_sweep(format!("outcome {:?}", String::from_utf8_lossy(w.data())))
                        })
                })
                .collect::<Result<_, _>>()?,
        })
    }
}

/// Read `n` records of a column: its non-null values and, if `optional`, its definition levels.
fn read_values<T: DataType>(
    reader: ColumnReader,
    n: usize,
    optional: bool,
) -> Result<(Vec<T::T>, Vec<i16>), TableError> {
    let mut reader =
        T::get_column_reader(reader).ok_or_else(|| not_sweep("a column of the wrong type"))?;
    let (mut values, mut levels) = (Vec::with_capacity(n), Vec::with_capacity(n));
    let mut records = 0;
    while records < n {
        let (read, _, _) = reader.read_records(
            n - records,
            optional.then_some(&mut levels),
            None,
            &mut values,
        )?;
        if read == 0 {
            return Err(not_sweep(format!(
                "a column ends after {records} of {n} rows"
            )));
        }
        records += read;
    }
    Ok((values, levels))
}

#[cfg(test)]
mod tests {
    use super::*;

    /// `n` rows of made-up values with every kind of outcome and null.
    fn rows(n: usize) -> SweepRows {
        let mut rows = SweepRows::default();
        for k in 0..n {
            let x = k as f64;
            let analysed = k % 5 != 0;
            rows.index.push(k as u64);
            rows.structural_damping_scale.push(1.0);
            rows.wind_speed_mps.push((k % 1000) as f64);
            rows.characteristic_radius_m.push((k % 7) as f64 * 0.01);
            rows.phi0_deg
                .push(analysed.then_some(40.0 + (k % 1000) as f64 * 1e-2));
            rows.stability_index
                .push(analysed.then_some(x * 1e-7 - 0.05));
            rows.growth_rate_per_s
                .push(analysed.then_some(x * 5e-7 - 0.25));
            rows.mode_character
                .push(analysed.then_some((k % 997) as f64 / 997.0));
            rows.outcome.push(match (analysed, k % 2) {
                (false, _) => PointOutcome::NoEquilibrium,
                (true, 0) => PointOutcome::Stable,
                _ => PointOutcome::Unstable,
            });
        }
        rows
    }

    fn parquet(batches: &[SweepRows]) -> Vec<u8> {
        let metadata = [("grid".to_owned(), "test".to_owned())];
        let mut writer = ParquetWriter::new(Vec::new(), &metadata).unwrap();
        for batch in batches {
            writer.push(batch.clone()).unwrap();
        }
        writer.finish().unwrap()
    }

    #[test]
    fn row_groups_and_bytes_do_not_depend_on_the_batches_and_read_back_equal() {
        let all = rows(ROW_GROUP_ROWS + 12_345);
        let mut rest = all.clone();
        let mut tail = split_rows(&mut rest, 1000);
        let last = split_rows(&mut tail, 700_000);
        let whole = parquet(std::slice::from_ref(&all));
        assert_eq!(parquet(&[rest, tail, last]), whole);
        let path = std::env::temp_dir().join(format!("xtask-table-{}.parquet", std::process::id()));
        std::fs::write(&path, &whole).unwrap();
        let reader = ParquetReader::open(std::fs::File::open(&path).unwrap()).unwrap();
        assert_eq!(reader.row_groups(), 2);
        assert_eq!(reader.rows(), all.len() as u64);
        assert_eq!(reader.metadata(), [("grid".to_owned(), "test".to_owned())]);
        let mut read = reader.read_group(0).unwrap();
        assert_eq!(read.len(), ROW_GROUP_ROWS);
        read.extend(reader.read_group(1).unwrap());
        assert_eq!(read, all);
        let _ = std::fs::remove_file(&path);
    }

    #[test]
    fn a_file_of_other_columns_is_not_a_sweep_table() {
        let schema = Arc::new(parse_message_type("message m { REQUIRED INT64 index; }").unwrap());
        let path = std::env::temp_dir().join(format!("xtask-other-{}.parquet", std::process::id()));
        let file = std::fs::File::create(&path).unwrap();
        SerializedFileWriter::new(file, schema, Default::default())
            .unwrap()
            .close()
            .unwrap();
        let opened = ParquetReader::open(std::fs::File::open(&path).unwrap());
        assert!(matches!(opened, Err(TableError::NotSweep { .. })));
        let _ = std::fs::remove_file(&path);
    }
}
