//! Helpers shared by the command-line tests.
#![allow(clippy::unwrap_used, dead_code)]

use std::path::PathBuf;
use std::process::Command;

/// Run the built `stay-cable` binary with `args`.
pub fn stay_cable_command(args: &[&str]) -> std::process::Output {
    Command::new(env!("CARGO_BIN_EXE_stay-cable"))
        .args(args)
        .output()
        .unwrap()
}

/// An empty scratch folder for the test `name` of the command `command`.
pub fn scratch(command: &str, name: &str) -> PathBuf {
    let dir = std::env::temp_dir().join(format!(
        "stay-cable-{command}-{}-{name}",
        std::process::id()
    ));
    let _ = std::fs::remove_dir_all(&dir);
    std::fs::create_dir_all(&dir).unwrap();
    dir
}

/// The example inventory of the repository.
pub fn example_inventory() -> PathBuf {
    std::path::Path::new(env!("CARGO_MANIFEST_DIR")).join("../../examples/cables.csv")
}

/// The header and the first `cables` cables of the example inventory, in `dir/first.csv` (the
/// folder made if need be).
pub fn first_cables(dir: &std::path::Path, cables: usize) -> PathBuf {
    let text = std::fs::read_to_string(example_inventory()).unwrap();
    let kept: Vec<&str> = text
        .lines()
        .filter(|l| !l.starts_with('#'))
        .take(cables + 1)
        .collect();
    std::fs::create_dir_all(dir).unwrap();
    let path = dir.join("first.csv");
    std::fs::write(&path, kept.join("\n")).unwrap();
    path
}

/// Proptest cases: `FUZZ_CASES` (`cargo xtask long-tests` sets 20,000), else `default`.
pub fn fuzz_cases(default: u32) -> u32 {
    std::env::var("FUZZ_CASES")
        .ok()
        .and_then(|v| v.parse().ok())
        .unwrap_or(default)
}

/// What a command may do with input it did not expect: succeed (exit 0) or refuse it (exit 2)
/// with a message, never panic, abort or fail otherwise.
pub fn refused_or_done(out: &std::process::Output) -> Result<bool, String> {
    let stderr = String::from_utf8_lossy(&out.stderr);
    if stderr.contains("panicked") {
        return Err(format!("panicked: {stderr}"));
    }
    match out.status.code() {
        Some(0) => Ok(true),
        Some(2) if stderr.contains("error") => Ok(false),
        code => Err(format!("exit {code:?}: {stderr}")),
    }
}
