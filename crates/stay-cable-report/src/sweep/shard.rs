//! Which part of the grid a run computes: `--shard K/N` (0-based K), else the task of a Slurm
//! job array (`SLURM_ARRAY_TASK_ID`, `SLURM_ARRAY_TASK_MIN`, `SLURM_ARRAY_TASK_STEP`,
//! `SLURM_ARRAY_TASK_COUNT`), else the whole grid. Checked before anything is computed.

use super::error::SweepError;

/// Shard `index` of `count`, 0-based.
#[derive(Debug, Clone, Copy, PartialEq, Eq)]
pub struct Shard {
    /// K.
    pub index: usize,
    /// N.
    pub count: usize,
}

impl Shard {
    /// The file name of the shard's table: `sweep-shard-K-of-N.EXT`.
    pub fn file_name(self, extension: &str) -> String {
        format!("sweep-shard-{}-of-{}.{extension}", self.index, self.count)
    }

    /// K and N parsed from a file name: `None` for a name not of the form
    /// `sweep-shard-*-of-*.EXT`, `Some(None)` for one without integers K < N.
    pub fn from_file_name(name: &str, extension: &str) -> Option<Option<Self>> {
        let middle = name
            .strip_prefix("sweep-shard-")?
            .strip_suffix(extension)?
            .strip_suffix('.')?;
        let parsed = middle.split_once("-of-").and_then(|(k, n)| {
            Some(Self {
                index: integer(k)?,
                count: integer(n)?,
            })
        });
        Some(parsed.filter(|s| s.index < s.count))
    }
}

/// Digits only: no sign, no blanks, no leading `+`.
fn integer(text: &str) -> Option<usize> {
    if text.is_empty() || !text.bytes().all(|b| b.is_ascii_digit()) {
        return None;
    }
    text.parse().ok()
}

fn checked(
    index: usize,
    count: usize,
    origin: impl FnOnce() -> String,
) -> Result<Shard, SweepError> {
    if index < count {
        Ok(Shard { index, count })
    } else {
        Err(SweepError::ShardRange {
            index,
            count,
            origin: origin(),
        })
    }
}

/// Parse `--shard K/N`.
///
/// # Errors
/// [`SweepError::ShardText`] for text that is not two integers around a `/`;
/// [`SweepError::ShardRange`] unless K < N.
pub fn parse(text: &str) -> Result<Shard, SweepError> {
    let bad = || SweepError::ShardText {
        text: text.to_owned(),
    };
    let (k, n) = text.trim().split_once('/').ok_or_else(bad)?;
    let (k, n) = (integer(k).ok_or_else(bad)?, integer(n).ok_or_else(bad)?);
    checked(k, n, || format!("--shard {text}"))
}

/// The shard of a Slurm array task, read through `var` (the environment): K = (ID - MIN) / STEP
/// (MIN defaults to 0 and STEP to 1), N = COUNT; `None` outside a job array.
///
/// # Errors
/// [`SweepError::SlurmVariable`] for a value that is not a non-negative integer;
/// [`SweepError::SlurmIncomplete`] when only one of ID and COUNT is set;
/// [`SweepError::SlurmOffArray`] for an ID below MIN or off the step;
/// [`SweepError::ShardRange`] for K >= N.
pub fn from_slurm(var: impl Fn(&str) -> Option<String>) -> Result<Option<Shard>, SweepError> {
    const ID: &str = "SLURM_ARRAY_TASK_ID";
    const COUNT: &str = "SLURM_ARRAY_TASK_COUNT";
    const MIN: &str = "SLURM_ARRAY_TASK_MIN";
    const STEP: &str = "SLURM_ARRAY_TASK_STEP";
    let read = |name: &'static str| -> Result<Option<usize>, SweepError> {
        var(name)
            .map(|value| integer(value.trim()).ok_or(SweepError::SlurmVariable { name, value }))
            .transpose()
    };
    let (id, count) = match (read(ID)?, read(COUNT)?) {
        (None, None) => return Ok(None),
        (Some(_), None) => {
            return Err(SweepError::SlurmIncomplete {
                present: ID,
                absent: COUNT,
            });
        }
        (None, Some(_)) => {
            return Err(SweepError::SlurmIncomplete {
                present: COUNT,
                absent: ID,
            });
        }
        (Some(id), Some(count)) => (id, count),
    };
    let min = read(MIN)?.unwrap_or(0);
    let step = read(STEP)?.filter(|&s| s > 0).unwrap_or(1);
    let origin = || {
        format!("{ID}={id}, {MIN}={min}, {STEP}={step}, {COUNT}={count} (K = (ID - MIN) / STEP)")
    };
    match id.checked_sub(min).filter(|o| o % step == 0) {
        Some(offset) => checked(offset / step, count, origin).map(Some),
        None => Err(SweepError::SlurmOffArray { id, min, step }),
    }
}

/// The shard of this run: `--shard` if given, else the Slurm array task, else `None` (the
/// whole grid).
///
/// # Errors
/// As [`parse`] and [`from_slurm`].
pub fn choose(
    flag: Option<&str>,
    var: impl Fn(&str) -> Option<String>,
) -> Result<Option<Shard>, SweepError> {
    match flag {
        Some(text) => parse(text).map(Some),
        None => from_slurm(var),
    }
}

#[cfg(test)]
mod tests {
    use super::*;

    fn env<'a>(pairs: &'a [(&'a str, &'a str)]) -> impl Fn(&str) -> Option<String> + 'a {
        move |name| {
            pairs
                .iter()
                .find(|(k, _)| *k == name)
                .map(|(_, v)| (*v).to_owned())
        }
    }

    #[test]
    fn shard_text_is_k_slash_n_with_k_below_n() {
        assert_eq!(
            parse("3/16").ok(),
            Some(Shard {
                index: 3,
                count: 16
            })
        );
        assert_eq!(parse("0/1").ok(), Some(Shard { index: 0, count: 1 }));
        for bad in ["3", "3/", "/4", "-1/4", "a/4", "3/4/5", "+1/4", "1.0/4", ""] {
            assert!(
                matches!(parse(bad), Err(SweepError::ShardText { .. })),
                "{bad}"
            );
        }
        for bad in ["4/4", "0/0", "7/3"] {
            assert!(
                matches!(parse(bad), Err(SweepError::ShardRange { .. })),
                "{bad}"
            );
        }
    }

    #[test]
    fn the_slurm_task_gives_k_from_id_min_and_step() {
        let shard = |pairs: &[(&str, &str)]| from_slurm(env(pairs));
        assert_eq!(shard(&[]).ok(), Some(None));
        let array = [
            ("SLURM_ARRAY_TASK_ID", "5"),
            ("SLURM_ARRAY_TASK_COUNT", "16"),
        ];
        assert_eq!(
            shard(&array).ok(),
            Some(Some(Shard {
                index: 5,
                count: 16
            }))
        );
        let based = [
            ("SLURM_ARRAY_TASK_ID", "5"),
            ("SLURM_ARRAY_TASK_MIN", "1"),
            ("SLURM_ARRAY_TASK_COUNT", "16"),
        ];
        assert_eq!(
            shard(&based).ok(),
            Some(Some(Shard {
                index: 4,
                count: 16
            }))
        );
        let stepped = [
            ("SLURM_ARRAY_TASK_ID", "6"),
            ("SLURM_ARRAY_TASK_STEP", "2"),
            ("SLURM_ARRAY_TASK_COUNT", "8"),
        ];
        assert_eq!(
            shard(&stepped).ok(),
            Some(Some(Shard { index: 3, count: 8 }))
        );
        let beyond = [
            ("SLURM_ARRAY_TASK_ID", "16"),
            ("SLURM_ARRAY_TASK_COUNT", "16"),
        ];
        assert!(matches!(shard(&beyond), Err(SweepError::ShardRange { .. })));
        let below = [
            ("SLURM_ARRAY_TASK_ID", "0"),
            ("SLURM_ARRAY_TASK_MIN", "1"),
            ("SLURM_ARRAY_TASK_COUNT", "4"),
        ];
        assert!(matches!(
            shard(&below),
            Err(SweepError::SlurmOffArray { .. })
        ));
        let garbled = [
            ("SLURM_ARRAY_TASK_ID", "x"),
            ("SLURM_ARRAY_TASK_COUNT", "4"),
        ];
        assert!(matches!(
            shard(&garbled),
            Err(SweepError::SlurmVariable {
                name: "SLURM_ARRAY_TASK_ID",
                ..
            })
        ));
        let half = [("SLURM_ARRAY_TASK_ID", "1")];
        assert!(matches!(
            shard(&half),
            Err(SweepError::SlurmIncomplete { .. })
        ));
        // the flag wins over the environment
        assert_eq!(
            choose(Some("1/2"), env(&beyond)).ok(),
            Some(Some(Shard { index: 1, count: 2 }))
        );
    }

    #[test]
    fn shard_file_names_round_trip() {
        let shard = Shard {
            index: 3,
            count: 16,
        };
        let name = shard.file_name("parquet");
        assert_eq!(name, "sweep-shard-3-of-16.parquet");
        assert_eq!(Shard::from_file_name(&name, "parquet"), Some(Some(shard)));
        assert_eq!(Shard::from_file_name("sweep.parquet", "parquet"), None);
        assert_eq!(
            Shard::from_file_name("sweep-shard-3-of-16.csv", "parquet"),
            None
        );
        assert_eq!(
            Shard::from_file_name("sweep-shard-x-of-16.parquet", "parquet"),
            Some(None)
        );
        assert_eq!(
            Shard::from_file_name("sweep-shard-16-of-16.parquet", "parquet"),
            Some(None)
        );
    }
}
