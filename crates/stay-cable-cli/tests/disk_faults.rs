//! A disk that fails mid-run: every command's output path under the fault injection of
//! `stay_cable_report::output` (`STAY_CABLE_FAULT_AFTER_BYTES=N`: writes fail like a full disk
//! once N bytes are written). For budgets from none to most of what a clean run writes, the
//! command must either finish (exit 0) or stop with exit code 3 and a message in words naming the
//! file; it must leave no temporary file, and every output it leaves must be the clean run's file,
//! whole. An output folder that cannot be created or written is refused (exit 2) before any work.
#![allow(clippy::unwrap_used, clippy::expect_used, clippy::panic)]

mod common;

use std::collections::BTreeMap;
use std::path::Path;
use std::process::Command;

use common::scratch;
use stay_cable_report::EXIT_WRITE_FAILED;
use stay_cable_report::output::FAULT_AFTER_BYTES;

/// Run `stay-cable` with `args`, the output folder `out` appended as `--out`, and the budget.
fn run(args: &[&str], out: &Path, budget: Option<u64>) -> std::process::Output {
    let mut command = Command::new(env!("CARGO_BIN_EXE_stay-cable"));
    command.args(args).arg("--out").arg(out);
    if let Some(bytes) = budget {
        command.env(FAULT_AFTER_BYTES, bytes.to_string());
    }
    command.output().unwrap()
}

/// Every file under `dir` (relative path -> contents), with the text of `dir` itself (which the
/// sidecars record in the command line) replaced by `OUT`.
fn files(dir: &Path) -> BTreeMap<String, Vec<u8>> {
    let folder = dir.display().to_string();
    raw_files(dir)
        .into_iter()
        .map(|(name, bytes)| {
            let bytes = match String::from_utf8(bytes) {
                Ok(text) => text.replace(&folder, "OUT").into_bytes(),
                Err(binary) => binary.into_bytes(),
            };
            (name, bytes)
        })
        .collect()
}

/// Every file under `dir` as it is.
fn raw_files(dir: &Path) -> BTreeMap<String, Vec<u8>> {
    fn walk(root: &Path, dir: &Path, out: &mut BTreeMap<String, Vec<u8>>) {
        for entry in std::fs::read_dir(dir).unwrap() {
            let path = entry.unwrap().path();
            if path.is_dir() {
                walk(root, &path, out);
            } else {
                let name = path.strip_prefix(root).unwrap().display().to_string();
                out.insert(name, std::fs::read(&path).unwrap());
            }
        }
    }
    let mut out = BTreeMap::new();
    if dir.exists() {
        walk(dir, dir, &mut out);
    }
    out
}

/// Files whose contents legitimately differ between two clean runs (the resume records hold
/// each figure's wall time): checked for presence and temporary names, not for their bytes.
fn timed(name: &str) -> bool {
    name.starts_with(".done/")
}

/// The clean run's files of `args` and their total size, then the same command under budgets of
/// 0 % to 90 % of that size: a clean end each time.
fn check_command(name: &str, args: &[&str], prepare: &dyn Fn(&Path)) {
    let dir = scratch("faults", name);
    let clean_out = dir.join("clean");
    prepare(&clean_out);
    let clean = run(args, &clean_out, None);
    assert_eq!(
        clean.status.code(),
        Some(0),
        "{name}: {}",
        String::from_utf8_lossy(&clean.stderr)
    );
    let reference = files(&clean_out);
    let total: u64 = reference.values().map(|f| f.len() as u64).sum();
    assert!(total > 1000, "{name} writes {total} bytes");
    let mut failed_runs = 0;
    for percent in [0, 1, 10, 35, 60, 90] {
        let out = dir.join(format!("budget{percent}"));
        prepare(&out);
        let budget = total * percent / 100;
        let result = run(args, &out, Some(budget));
        let stderr = String::from_utf8_lossy(&result.stderr);
        let context = format!("{name}, budget {budget} of {total} bytes: {stderr}");
        match result.status.code() {
            Some(0) => {}
            Some(code) => {
                assert_eq!(code, i32::from(EXIT_WRITE_FAILED), "{context}");
                failed_runs += 1;
                assert!(stderr.contains("cannot write"), "{context}");
                assert!(stderr.contains("no space left on device"), "{context}");
                // words, not a library's Debug text
                for debug in ["Custom {", "kind:", "Os {", "IoError(", "External("] {
                    assert!(!stderr.contains(debug), "{context}");
                }
            }
            None => panic!("{context}: killed"),
        }
        assert!(!stderr.contains("panicked"), "{context}");
        for (file, bytes) in files(&out) {
            assert!(
                !file.ends_with(".tmp") && !file.contains(".tmp."),
                "{context}: temporary file {file} left"
            );
            assert!(!file.ends_with(".lock"), "{context}: lock {file} left");
            let Some(whole) = reference.get(&file) else {
                panic!("{context}: {file} is not an output of the clean run");
            };
            if !timed(&file) {
                assert!(
                    &bytes == whole,
                    "{context}: {file} is not the clean run's file"
                );
            }
        }
    }
    // the small budgets cannot hold the outputs: the fault was met
    assert!(failed_runs >= 2, "{name}: {failed_runs} runs met the fault");
    std::fs::remove_dir_all(&dir).unwrap();
}

fn no_preparation(_: &Path) {}

#[test]
fn a_full_disk_leaves_no_temporary_and_no_truncated_file_in_reproduce() {
    check_command(
        "reproduce",
        &["reproduce", "--quick", "--fig", "3", "--fig", "4"],
        &no_preparation,
    );
}

#[test]
fn a_full_disk_leaves_no_temporary_and_no_truncated_file_in_assess() {
    let cables = concat!(env!("CARGO_MANIFEST_DIR"), "/../../examples/cables.csv");
    check_command(
        "assess",
        &[
            "assess",
            "--cables",
            cables,
            "--members",
            "0",
            "--speed-step",
            "0.5",
        ],
        &no_preparation,
    );
}

#[test]
fn a_full_disk_leaves_no_temporary_and_no_truncated_file_in_a_sweep_and_its_shards() {
    let grid = concat!(
        env!("CARGO_MANIFEST_DIR"),
        "/../../examples/sweep-light.toml"
    );
    check_command("sweep", &["sweep", "--grid", grid], &no_preparation);
    check_command(
        "sweep-shard",
        &["sweep", "--grid", grid, "--shard", "1/3"],
        &no_preparation,
    );
}

#[test]
fn a_full_disk_leaves_no_temporary_file_in_a_merge_and_no_half_written_shard_is_merged() {
    let grid = concat!(
        env!("CARGO_MANIFEST_DIR"),
        "/../../examples/sweep-light.toml"
    );
    // the merge's input: the three shards, computed cleanly once
    let shards = scratch("faults", "shards");
    for k in 0..3 {
        let shard = format!("{k}/3");
        let done = run(&["sweep", "--grid", grid, "--shard", &shard], &shards, None);
        assert_eq!(done.status.code(), Some(0));
    }
    // each budget's output folder starts as a copy of the shards; the merge writes beside them
    let copy_shards = |out: &Path| {
        std::fs::create_dir_all(out).unwrap();
        for (name, bytes) in raw_files(&shards) {
            std::fs::write(out.join(name), bytes).unwrap();
        }
    };
    let merge = shards.display().to_string();
    check_command("merge", &["sweep", "--merge", &merge], &copy_shards);
    // a shard truncated by a failed disk (as a run killed mid-write cannot clean up) is refused,
    // not merged
    let broken = scratch("faults", "broken");
    copy_shards(&broken);
    let name = "sweep-shard-1-of-3.parquet";
    let bytes = std::fs::read(broken.join(name)).unwrap();
    std::fs::write(broken.join(name), &bytes[..bytes.len() / 2]).unwrap();
    let out = broken.join("merged");
    let refused = run(
        &["sweep", "--merge", &broken.display().to_string()],
        &out,
        None,
    );
    let stderr = String::from_utf8_lossy(&refused.stderr);
    assert_eq!(refused.status.code(), Some(2), "{stderr}");
    assert!(stderr.contains(name), "{stderr}");
    assert!(files(&out).is_empty(), "{:?}", files(&out).keys());
    std::fs::remove_dir_all(&shards).unwrap();
    std::fs::remove_dir_all(&broken).unwrap();
}

#[test]
fn an_output_folder_that_cannot_be_written_is_refused_before_any_work() {
    let cables = concat!(env!("CARGO_MANIFEST_DIR"), "/../../examples/cables.csv");
    let grid = concat!(
        env!("CARGO_MANIFEST_DIR"),
        "/../../examples/sweep-light.toml"
    );
    // /proc/self is a folder no one can write in, root included; below it none can be made
    for out in ["/proc/self", "/proc/self/stay-cable-out"] {
        for args in [
            &["reproduce", "--quick", "--fig", "3"][..],
            &["assess", "--cables", cables, "--members", "0"][..],
            &["sweep", "--grid", grid][..],
        ] {
            let started = std::time::Instant::now();
            let result = run(args, Path::new(out), None);
            let stderr = String::from_utf8_lossy(&result.stderr);
            assert_eq!(result.status.code(), Some(2), "{args:?} {out}: {stderr}");
            assert!(stderr.contains(out), "{stderr}");
            assert!(stderr.contains("cannot be created or written"), "{stderr}");
            assert!(started.elapsed().as_secs_f64() < 30.0);
        }
    }
    // aero-from-vortex names a file: its folder is checked before minutes of vortex runs
    let result = Command::new(env!("CARGO_BIN_EXE_stay-cable"))
        .args(["aero-from-vortex", "--out", "/proc/self/set.csv"])
        .output()
        .unwrap();
    let stderr = String::from_utf8_lossy(&result.stderr);
    assert_eq!(result.status.code(), Some(2), "{stderr}");
    assert!(stderr.contains("/proc/self"), "{stderr}");
}
