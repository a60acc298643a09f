//! The figures' CSV files read back for plotting.

use std::path::Path;

use crate::PlotError;

/// The rows of a CSV written by the figures whose text columns equal the given values (or, for a
/// value written `!v`, do not hold v; every row without a filter), read with the `csv` crate. A missing column or a cell that is not a number
/// where one is asked for (NaN, written for points without a value, is a number) is an error
/// naming the file, the row and the column.
pub(super) struct Rows<'a> {
    path: &'a Path,
    header: csv::StringRecord,
    /// The kept rows with their line numbers in the file.
    records: Vec<(usize, csv::StringRecord)>,
}

impl<'a> Rows<'a> {
    pub(super) fn read(path: &'a Path, filter: &[(&str, &str)]) -> Result<Self, PlotError> {
        let mut reader =
            csv::Reader::from_path(path).map_err(|e| incomplete(path, e.to_string()))?;
        let header = reader
            .headers()
            .map_err(|e| incomplete(path, e.to_string()))?
            .clone();
        let mut rows = Self {
            path,
            header,
            records: Vec::new(),
        };
        let filter: Vec<(usize, &str)> = filter
            .iter()
            .map(|(column, value)| rows.index(column).map(|i| (i, *value)))
            .collect::<Result<_, _>>()?;
        for (row, record) in reader.records().enumerate() {
            let record = record.map_err(|e| incomplete(path, e.to_string()))?;
            // a value written `!v` keeps the rows that do not hold v
            let kept = |(i, value): &(usize, &str)| match value.strip_prefix('!') {
                Some(excluded) => record.get(*i) != Some(excluded),
                None => record.get(*i) == Some(*value),
            };
            if filter.iter().all(kept) {
                rows.records.push((row + 2, record));
            }
        }
        Ok(rows)
    }

    /// Whether the file has the column `name`.
    pub(super) fn has(&self, name: &str) -> bool {
        self.header.iter().any(|h| h == name)
    }

    fn index(&self, name: &str) -> Result<usize, PlotError> {
        self.header
            .iter()
            .position(|h| h == name)
            .ok_or_else(|| incomplete(self.path, format!("no column {name}")))
    }

    /// The cells of the columns `names` as numbers.
    pub(super) fn numbers(&self, names: &[&str]) -> Result<Vec<Vec<f64>>, PlotError> {
        names
            .iter()
            .map(|name| {
                let i = self.index(name)?;
                self.records
                    .iter()
                    .map(|(line, record)| {
                        let cell = record.get(i).unwrap_or("");
                        cell.parse().map_err(|_| {
                            incomplete(
                                self.path,
                                format!("row {line} column {name}: {cell:?} is not a number"),
                            )
                        })
                    })
                    .collect()
            })
            .collect()
    }

    /// Keep only the rows whose column `name` lies in `lo..=hi` (a cell that is not a number is
    /// an error, as in [`Self::numbers`]).
    pub(super) fn keep_within(
        &mut self,
        name: &str,
        (lo, hi): (f64, f64),
    ) -> Result<(), PlotError> {
        let values = self.numbers(&[name])?.pop().unwrap_or_default();
        let records = std::mem::take(&mut self.records);
        self.records = records
            .into_iter()
            .zip(values)
            .filter(|(_, v)| (lo..=hi).contains(v))
            .map(|(record, _)| record)
            .collect();
        Ok(())
    }

    /// Keep only the rows whose column `name` holds one of `values` (to a relative 1e-9: the
    /// file's numbers are written to 11 significant digits).
    pub(super) fn keep_values(&mut self, name: &str, values: &[f64]) -> Result<(), PlotError> {
        let cells = self.numbers(&[name])?.pop().unwrap_or_default();
        let records = std::mem::take(&mut self.records);
        self.records = records
            .into_iter()
            .zip(cells)
            .filter(|(_, v)| {
                values
                    .iter()
                    .any(|w| (v - w).abs() <= 1e-9 * w.abs().max(f64::MIN_POSITIVE))
            })
            .map(|(record, _)| record)
            .collect();
        Ok(())
    }

    /// Keep only the rows whose column `name` lies in the last `fraction` of its range of finite
    /// values.
    pub(super) fn keep_last_part(&mut self, name: &str, fraction: f64) -> Result<(), PlotError> {
        let (lo, hi) = self
            .numbers(&[name])?
            .iter()
            .flatten()
            .filter(|v| v.is_finite())
            .fold((f64::INFINITY, f64::NEG_INFINITY), |(lo, hi), &v| {
                (lo.min(v), hi.max(v))
            });
        self.keep_within(name, (hi - fraction * (hi - lo), f64::INFINITY))
    }

    /// The cells of the column `name` as text.
    pub(super) fn text(&self, name: &str) -> Result<Vec<String>, PlotError> {
        let i = self.index(name)?;
        Ok(self
            .records
            .iter()
            .map(|(_, record)| record.get(i).unwrap_or("").to_owned())
            .collect())
    }
}

fn incomplete(path: &Path, problem: String) -> PlotError {
    PlotError::Data {
        path: path.to_owned(),
        problem,
    }
}

#[cfg(test)]
mod tests {
    use super::Rows;

    #[test]
    fn a_filter_keeps_the_rows_holding_a_value_or_not_holding_one() {
        let dir = std::env::temp_dir().join(format!("rows_filter_{}", std::process::id()));
        std::fs::create_dir_all(&dir).unwrap_or_default();
        let path = dir.join("rows.csv");
        std::fs::write(&path, "body,x\nplain,1\nrivulet,2\nrivulet,3\n").unwrap_or_default();
        let kept = |filter: &[(&str, &str)]| Rows::read(&path, filter).map(|r| r.records.len());
        assert_eq!(kept(&[("body", "rivulet")]).ok(), Some(2));
        assert_eq!(kept(&[("body", "!rivulet")]).ok(), Some(1));
        assert_eq!(kept(&[("body", "!nothing")]).ok(), Some(3));
        let _ = std::fs::remove_dir_all(&dir);
    }
}
