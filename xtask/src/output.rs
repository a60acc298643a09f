//! Atomic output: every file is written to a temporary sibling and renamed into place, so an
//! interrupted run never leaves a truncated file behind.

use std::path::Path;

use crate::XtaskError;

/// Write `contents` to `path` atomically, creating parent folders.
pub fn write_atomic(path: &Path, contents: &[u8]) -> Result<(), XtaskError> {
    let fail = |source| XtaskError::Write {
        path: path.to_owned(),
        source,
    };
    if let Some(parent) = path.parent() {
        std::fs::create_dir_all(parent).map_err(fail)?;
    }
    let name = path
        .file_name()
        .map(|n| n.to_string_lossy().into_owned())
        .unwrap_or_default();
    let temporary = path.with_file_name(format!(".{name}.{}.tmp", std::process::id()));
    std::fs::write(&temporary, contents).map_err(fail)?;
    std::fs::rename(&temporary, path).map_err(fail)
}

/// The code revision: `git rev-parse --short=12 HEAD`, with `-dirty` for local changes, or
/// "unknown" outside a git checkout; the environment variable `XTASK_REVISION` overrides it.
pub fn revision() -> String {
    if let Ok(forced) = std::env::var("XTASK_REVISION") {
        return forced;
    }
    let run = |args: &[&str]| {
        std::process::Command::new("git")
            .args(args)
            .output()
            .ok()
            .filter(|o| o.status.success())
            .map(|o| String::from_utf8_lossy(&o.stdout).trim().to_owned())
    };
    match run(&["rev-parse", "--short=12", "HEAD"]) {
        Some(head) => {
            // generated data files do not make the code dirty (they record this revision themselves)
            let dirty = run(&[
                "status",
                "--porcelain",
                "--",
                ".",
                ":!crates/aero-data/data",
            ])
            .is_some_and(|s| !s.is_empty());
            if dirty { format!("{head}-dirty") } else { head }
        }
        None => "unknown".into(),
    }
}
