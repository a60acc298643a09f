//! Helpers shared by the command-line tests.
#![allow(clippy::unwrap_used, dead_code)]

use std::path::PathBuf;
use std::process::Command;

/// Run the built `xtask` binary with `args`.
pub fn xtask(args: &[&str]) -> std::process::Output {
    Command::new(env!("CARGO_BIN_EXE_stay-cable"))
        .args(args)
        .output()
        .unwrap()
}

/// An empty scratch folder for the test `name` of the command `command`.
pub fn scratch(command: &str, name: &str) -> PathBuf {
    let dir = std::env::temp_dir().join(format!("xtask-{command}-{}-{name}", std::process::id()));
    let _ = std::fs::remove_dir_all(&dir);
    std::fs::create_dir_all(&dir).unwrap();
    dir
}
