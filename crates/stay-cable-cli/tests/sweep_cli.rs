//! The `stay-cable sweep` contract: a grid run whole and run in 4 shards then merged gives the
//! same rows, the same metadata and the same bytes; a Slurm array task computes its own shard;
//! the CSV form holds the same numbers; a merge refuses a missing shard or shards of another
//! grid, and a bad grid or shard is refused, all with exit code 2 and the key or file named.
#![allow(clippy::unwrap_used, clippy::expect_used, clippy::panic)]

mod common;

use std::fs::File;
use std::path::{Path, PathBuf};
use std::process::{Command, Output};

use parquet::file::reader::{FileReader, SerializedFileReader};
use parquet::record::{Field, Row};

/// 45 speeds x 9 radii = 405 points, phi0 from the equilibrium: the low speeds have none.
const GRID: &str = r#"
cable = "light"
wind_speed_mps = { start = 5.0, stop = 16.0, count = 45 }
characteristic_radius_m = { start = 0.0, stop = 0.08, count = 9 }
"#;

fn scratch(name: &str) -> PathBuf {
    common::scratch("sweep", name)
}

/// Run `stay-cable sweep ARGS` outside any job array, with a fixed code revision, plus `env`.
fn sweep(args: &[&str], env: &[(&str, &str)]) -> Output {
    let mut command = Command::new(env!("CARGO_BIN_EXE_stay-cable"));
    command
        .arg("sweep")
        .args(args)
        .env("XTASK_REVISION", "test");
    for name in [
        "SLURM_ARRAY_TASK_ID",
        "SLURM_ARRAY_TASK_COUNT",
        "SLURM_ARRAY_TASK_MIN",
        "SLURM_ARRAY_TASK_STEP",
    ] {
        command.env_remove(name);
    }
    command.envs(env.iter().copied()).output().unwrap()
}

fn succeeded(out: &Output) {
    assert!(
        out.status.success(),
        "{}",
        String::from_utf8_lossy(&out.stderr)
    );
}

fn grid_file(dir: &Path, text: &str) -> String {
    let path = dir.join("grid.toml");
    std::fs::write(&path, text).unwrap();
    path.to_str().unwrap().to_owned()
}

/// Rows (with the parquet crate's record API) and key-value metadata of a file.
fn read(path: &Path) -> (Vec<Row>, Vec<(String, String)>) {
    let reader = SerializedFileReader::new(File::open(path).unwrap()).unwrap();
    let metadata = reader
        .metadata()
        .file_metadata()
        .key_value_metadata()
        .unwrap()
        .iter()
        .map(|kv| (kv.key.clone(), kv.value.clone().unwrap()))
        .collect();
    let rows = reader
        .get_row_iter(None)
        .unwrap()
        .collect::<Result<_, _>>()
        .unwrap();
    (rows, metadata)
}

fn field<'a>(row: &'a Row, name: &str) -> &'a Field {
    row.get_column_iter().find(|(n, _)| *n == name).unwrap().1
}

#[test]
fn shards_merged_equal_the_whole_run_row_for_row_and_byte_for_byte() {
    let dir = scratch("shards");
    let grid = grid_file(&dir, GRID);
    let (whole, shards) = (dir.join("whole"), dir.join("shards"));
    succeeded(&sweep(
        &["--grid", &grid, "--out", whole.to_str().unwrap()],
        &[],
    ));
    for k in 0..4 {
        let shard = format!("{k}/4");
        let args = [
            "--grid",
            &grid,
            "--out",
            shards.to_str().unwrap(),
            "--shard",
            &shard,
        ];
        succeeded(&sweep(&args, &[]));
        assert!(
            shards
                .join(format!("sweep-shard-{k}-of-4.parquet"))
                .exists()
        );
    }
    succeeded(&sweep(&["--merge", shards.to_str().unwrap()], &[]));
    let (rows, metadata) = read(&whole.join("sweep.parquet"));
    let (merged_rows, merged_metadata) = read(&shards.join("sweep.parquet"));
    assert_eq!(rows.len(), 405);
    assert_eq!(merged_rows, rows);
    assert_eq!(merged_metadata, metadata);
    let value = |key: &str| metadata.iter().find(|(k, _)| k == key).unwrap().1.clone();
    assert_eq!(value("grid_points"), "405");
    assert_eq!(value("shard_count"), "1");
    assert_eq!(value("index_end"), "405");
    assert_eq!(value("code_revision"), "test");
    assert_eq!(
        std::fs::read(whole.join("sweep.parquet")).unwrap(),
        std::fs::read(shards.join("sweep.parquet")).unwrap(),
        "the merged file is not the whole run's byte for byte"
    );
    // the shards are contiguous pieces of the whole, with their own shard keys
    let (third, third_metadata) = read(&shards.join("sweep-shard-2-of-4.parquet"));
    let start = match field(&third[0], "index") {
        Field::Long(k) => *k as usize,
        other => panic!("index is {other:?}"),
    };
    assert_eq!(third[..], rows[start..start + third.len()]);
    assert!(third_metadata.contains(&("index_start".into(), start.to_string())));
    // some speeds have no equilibrium: null results; the others are analysed
    let outcome = |row: &Row| match field(row, "outcome") {
        Field::Str(s) => s.clone(),
        other => panic!("outcome is {other:?}"),
    };
    let none: Vec<&Row> = rows
        .iter()
        .filter(|r| outcome(r) == "no_equilibrium")
        .collect();
    assert!(!none.is_empty() && none.len() < rows.len());
    assert!(
        none.iter()
            .all(|r| matches!(field(r, "stability_index"), Field::Null))
    );
    assert!(rows.iter().all(
        |r| outcome(r) == "no_equilibrium" || matches!(field(r, "phi0_deg"), Field::Double(_))
    ));
}

#[test]
fn a_slurm_array_task_computes_its_shard_and_csv_holds_the_same_numbers() {
    let dir = scratch("slurm");
    let grid = grid_file(&dir, GRID);
    let (flag, array) = (dir.join("flag"), dir.join("array"));
    succeeded(&sweep(
        &[
            "--grid",
            &grid,
            "--out",
            flag.to_str().unwrap(),
            "--shard",
            "1/4",
        ],
        &[],
    ));
    let task = [
        ("SLURM_ARRAY_TASK_ID", "2"),
        ("SLURM_ARRAY_TASK_MIN", "1"),
        ("SLURM_ARRAY_TASK_COUNT", "4"),
    ];
    succeeded(&sweep(
        &["--grid", &grid, "--out", array.to_str().unwrap()],
        &task,
    ));
    let name = "sweep-shard-1-of-4.parquet";
    assert_eq!(
        std::fs::read(flag.join(name)).unwrap(),
        std::fs::read(array.join(name)).unwrap()
    );
    // the CSV form: the same columns, the same f64 values, empty fields for nulls
    succeeded(&sweep(
        &[
            "--grid",
            &grid,
            "--out",
            flag.to_str().unwrap(),
            "--shard",
            "1/4",
            "--format",
            "csv",
        ],
        &[],
    ));
    let (rows, _) = read(&flag.join(name));
    let mut csv = csv::Reader::from_path(flag.join("sweep-shard-1-of-4.csv")).unwrap();
    let header: Vec<String> = csv.headers().unwrap().iter().map(str::to_owned).collect();
    let records: Vec<csv::StringRecord> = csv.records().map(Result::unwrap).collect();
    assert_eq!(records.len(), rows.len());
    for (row, record) in rows.iter().zip(&records) {
        let columns: Vec<_> = row.get_column_iter().collect();
        assert_eq!(
            columns.iter().map(|(n, _)| n.as_str()).collect::<Vec<_>>(),
            header
        );
        for ((_, value), text) in columns.iter().zip(record) {
            match value {
                Field::Long(k) => assert_eq!(text.parse::<i64>().unwrap(), *k),
                Field::Double(x) => assert_eq!(text.parse::<f64>().unwrap().to_bits(), x.to_bits()),
                Field::Null => assert_eq!(text, ""),
                Field::Str(s) => assert_eq!(text, s),
                other => panic!("unexpected field {other:?}"),
            }
        }
    }
    let sidecar = std::fs::read_to_string(flag.join("sweep-shard-1-of-4.json")).unwrap();
    assert!(sidecar.contains("\"index_start\"") && sidecar.contains("\"grid\""));
}

fn refused(out: &Output, needles: &[&str]) {
    assert_eq!(
        out.status.code(),
        Some(2),
        "{}",
        String::from_utf8_lossy(&out.stderr)
    );
    let message = String::from_utf8_lossy(&out.stderr);
    for needle in needles {
        assert!(message.contains(needle), "{needle:?} not in: {message}");
    }
}

#[test]
fn a_merge_refuses_a_missing_shard_and_shards_of_another_grid() {
    let dir = scratch("merge");
    let grid = grid_file(&dir, GRID);
    let shards = dir.join("shards");
    let out = shards.to_str().unwrap();
    for k in [0, 1, 3] {
        let shard = format!("{k}/4");
        succeeded(&sweep(
            &["--grid", &grid, "--out", out, "--shard", &shard],
            &[],
        ));
    }
    refused(&sweep(&["--merge", out], &[]), &["shard 2 of 4", "missing"]);
    assert!(!shards.join("sweep.parquet").exists());
    // shard 2 of a grid with one more speed: same N, another grid
    let other = grid_file(&dir, &GRID.replace("count = 45", "count = 46"));
    succeeded(&sweep(
        &["--grid", &other, "--out", out, "--shard", "2/4"],
        &[],
    ));
    refused(
        &sweep(&["--merge", out], &[]),
        &[
            "sweep-shard-2-of-4.parquet",
            "metadata key grid",
            "not of one grid",
        ],
    );
    // a shard of another split
    std::fs::remove_file(shards.join("sweep-shard-2-of-4.parquet")).unwrap();
    succeeded(&sweep(
        &["--grid", &grid, "--out", out, "--shard", "2/5"],
        &[],
    ));
    refused(
        &sweep(&["--merge", out], &[]),
        &["sweep-shard-2-of-5.parquet", "a shard of 5"],
    );
    refused(
        &sweep(&["--merge", dir.join("nothing").to_str().unwrap()], &[]),
        &["nothing"],
    );
    assert!(!shards.join("sweep.parquet").exists());
}

#[test]
fn a_bad_grid_or_shard_is_refused_with_exit_code_2_naming_it() {
    let dir = scratch("bad");
    for (text, needles) in [
        (
            GRID.replace("count = 45 }", "count = 0 }"),
            &["wind_speed_mps", "no values"][..],
        ),
        (
            format!("{GRID}speed = 3\n"),
            &["unknown field", "speed"][..],
        ),
        (
            GRID.replace("stop = 0.08", "stop = 0.5"),
            &["characteristic_radius_m", "out of range", "radius"][..],
        ),
        (
            GRID.replace("\"light\"", "\"medium\""),
            &["cable", "medium"][..],
        ),
    ] {
        let grid = grid_file(&dir, &text);
        let out = dir.join("out");
        refused(
            &sweep(&["--grid", &grid, "--out", out.to_str().unwrap()], &[]),
            needles,
        );
        assert!(!out.exists(), "a refused grid wrote {}", out.display());
    }
    let grid = grid_file(&dir, GRID);
    refused(
        &sweep(&["--grid", &grid, "--shard", "4/4"], &[]),
        &["--shard 4/4", "0 <= K < N"],
    );
    refused(
        &sweep(&["--grid", &grid, "--shard", "two/4"], &[]),
        &["\"two/4\""],
    );
    refused(
        &sweep(
            &["--grid", &grid],
            &[
                ("SLURM_ARRAY_TASK_ID", "7"),
                ("SLURM_ARRAY_TASK_COUNT", "4"),
            ],
        ),
        &["SLURM_ARRAY_TASK_ID=7", "shard 7 of 4"],
    );
    refused(
        &sweep(&["--grid", dir.join("absent.toml").to_str().unwrap()], &[]),
        &["absent.toml"],
    );
}

#[test]
fn a_grid_too_large_for_memory_is_refused_before_allocating() {
    let dir = scratch("huge");
    let huge =
        "cable = \"light\"\nwind_speed_mps = { start = 5.0, stop = 16.0, count = 100000000000 }\n";
    let out = sweep(
        &[
            "--grid",
            &grid_file(&dir, huge),
            "--out",
            dir.to_str().unwrap(),
        ],
        &[],
    );
    let message = String::from_utf8_lossy(&out.stderr);
    assert_eq!(out.status.code(), Some(2), "{message}");
    assert!(
        message.contains("wind_speed_mps") && message.contains("800000000000 bytes"),
        "{message}"
    );
}

/// Sweep a grid file holding `bytes`: it must be swept (its table written) or refused with exit
/// code 2 and a message, nothing else.
fn sweep_bytes(name: &str, bytes: &[u8]) -> Result<(), proptest::test_runner::TestCaseError> {
    let dir = scratch(name);
    let grid = dir.join("grid.toml");
    std::fs::write(&grid, bytes).unwrap();
    let out_dir = dir.join("out");
    let out = sweep(
        &[
            "--grid",
            grid.to_str().unwrap(),
            "--out",
            out_dir.to_str().unwrap(),
        ],
        &[],
    );
    let done = common::refused_or_done(&out).map_err(proptest::test_runner::TestCaseError::fail)?;
    proptest::prop_assert_eq!(done, out_dir.join("sweep.parquet").exists());
    Ok(())
}

proptest::proptest! {
    #![proptest_config(proptest::test_runner::Config {
        cases: common::fuzz_cases(12),
        ..proptest::test_runner::Config::default()
    })]

    /// Random bytes as a grid file: refused with exit code 2 and a message (or, should the bytes
    /// ever form a grid, swept), never a panic or an abort.
    #[test]
    fn garbage_grids_never_crash_the_command(bytes in proptest::collection::vec(proptest::num::u8::ANY, 0..400)) {
        sweep_bytes("garbage", &bytes)?;
    }

    /// The example grid with one byte replaced: swept when it is still a grid, refused with exit
    /// code 2 and a message when not, never a panic or an abort.
    #[test]
    fn mutated_grids_never_crash_the_command(position in 0..GRID.len(), byte in proptest::num::u8::ANY) {
        let mut bytes = GRID.as_bytes().to_vec();
        bytes[position] = byte;
        sweep_bytes("mutated", &bytes)?;
    }
}
