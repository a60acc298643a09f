//! Atomic output: every file is written to a temporary sibling and renamed into place, so an
//! interrupted run never leaves a truncated file behind ([`write_atomic`] for bytes at hand,
//! [`AtomicFile`] for a file streamed as it is computed). A write or a rename that fails removes
//! its temporary file, so a full disk leaves neither a truncated output nor a temporary one; the
//! error names the file and the cause in words. [`prepare_output_folder`] refuses an output
//! folder that cannot be created or written before any work starts.
//!
//! **Fault injection (tests only):** with the environment variable
//! `STAY_CABLE_FAULT_AFTER_BYTES=N`, every write of this module counts its bytes against a budget
//! of N for the whole process and fails, like a full disk, once it is spent (the bytes that fit
//! are written first, so the temporary file is truncated as on a real disk). The command tests run
//! every command with a budget to check its clean end (`crates/stay-cable-cli/tests/disk_faults.rs`).

use std::io::Write;
use std::path::{Path, PathBuf};
use std::sync::OnceLock;
use std::sync::atomic::{AtomicU64, Ordering};

use crate::ReportError;
use crate::case::CaseError;

/// The environment variable of the fault injection.
pub const FAULT_AFTER_BYTES: &str = "STAY_CABLE_FAULT_AFTER_BYTES";

/// The bytes left before the injected fault, if one is set.
fn fault_budget() -> Option<&'static AtomicU64> {
    static BUDGET: OnceLock<Option<AtomicU64>> = OnceLock::new();
    BUDGET
        .get_or_init(|| {
            std::env::var(FAULT_AFTER_BYTES)
                .ok()
                .and_then(|v| v.trim().parse::<u64>().ok())
                .map(AtomicU64::new)
        })
        .as_ref()
}

/// Write all of `bytes` to `file`, counted against the injected budget where one is set.
fn write_counted(file: &mut impl Write, bytes: &[u8]) -> std::io::Result<()> {
    let Some(budget) = fault_budget() else {
        return file.write_all(bytes);
    };
    let wanted = bytes.len() as u64;
    let before = budget
        .fetch_update(Ordering::SeqCst, Ordering::SeqCst, |left| {
            Some(left.saturating_sub(wanted))
        })
        .unwrap_or(0);
    if before >= wanted {
        return file.write_all(bytes);
    }
    // what fits is written, as on a disk that fills up
    file.write_all(&bytes[..before as usize])?;
    Err(std::io::Error::new(
        std::io::ErrorKind::StorageFull,
        format!("no space left on device (injected by {FAULT_AFTER_BYTES})"),
    ))
}

/// Write `contents` to `path` atomically, creating parent folders; a failed write or rename
/// removes the temporary file.
///
/// # Errors
/// [`ReportError::Write`] naming `path` and the cause.
pub fn write_atomic(path: &Path, contents: &[u8]) -> Result<(), ReportError> {
    let fail = |source| ReportError::Write {
        path: path.to_owned(),
        source,
    };
    if let Some(parent) = path.parent() {
        std::fs::create_dir_all(parent).map_err(fail)?;
    }
    let temporary = temporary_sibling(path);
    let written = std::fs::File::create(&temporary)
        .and_then(|mut file| write_counted(&mut file, contents))
        .and_then(|()| std::fs::rename(&temporary, path));
    if written.is_err() {
        let _ = std::fs::remove_file(&temporary);
    }
    written.map_err(fail)
}

/// Check that `out` is a folder or can be made one, make it, and check that a file can be
/// written there (a probe file, removed at once): an output folder that cannot be used is
/// refused before any work starts.
///
/// # Errors
/// [`CaseError::OutputNotFolder`], [`CaseError::OutputNotWritable`] (bad input, exit code 2).
pub fn prepare_output_folder(out: &Path) -> Result<(), CaseError> {
    if out.exists() && !out.is_dir() {
        return Err(CaseError::OutputNotFolder {
            path: out.to_owned(),
        });
    }
    let not_writable = |source| CaseError::OutputNotWritable {
        path: out.to_owned(),
        source,
    };
    std::fs::create_dir_all(out).map_err(not_writable)?;
    let probe = out.join(format!(".write-probe.{}.tmp", std::process::id()));
    std::fs::File::create(&probe).map_err(not_writable)?;
    std::fs::remove_file(&probe).map_err(not_writable)
}

/// `.NAME.PID.tmp` beside `path`.
fn temporary_sibling(path: &Path) -> PathBuf {
    let name = path
        .file_name()
        .map(|n| n.to_string_lossy().into_owned())
        .unwrap_or_default();
    path.with_file_name(format!(".{name}.{}.tmp", std::process::id()))
}

/// A file written under a temporary sibling name and renamed to its own name by
/// [`AtomicFile::commit`]; dropped without a commit, the temporary file is removed.
pub struct AtomicFile {
    path: PathBuf,
    temporary: PathBuf,
    file: Option<std::fs::File>,
}

impl AtomicFile {
    /// Create the temporary file of `path` (its folder must exist).
    ///
    /// # Errors
    /// The I/O error of creating it.
    pub fn create(path: &Path) -> std::io::Result<Self> {
        let temporary = temporary_sibling(path);
        let file = std::fs::File::create(&temporary)?;
        Ok(Self {
            path: path.to_owned(),
            temporary,
            file: Some(file),
        })
    }

    /// Close the file and rename it into place.
    ///
    /// # Errors
    /// [`ReportError::Write`] naming the file.
    pub fn commit(mut self) -> Result<(), ReportError> {
        let done = match self.file.take() {
            Some(mut file) => file.flush().and_then(|()| {
                drop(file);
                std::fs::rename(&self.temporary, &self.path)
            }),
            None => Err(std::io::ErrorKind::NotConnected.into()),
        };
        if done.is_err() {
            let _ = std::fs::remove_file(&self.temporary);
        }
        done.map_err(|source| ReportError::Write {
            path: self.path.clone(),
            source,
        })
    }
}

impl Write for AtomicFile {
    fn write(&mut self, buf: &[u8]) -> std::io::Result<usize> {
        match &mut self.file {
            Some(file) => write_counted(file, buf).map(|()| buf.len()),
            None => Err(std::io::ErrorKind::NotConnected.into()),
        }
    }

    fn flush(&mut self) -> std::io::Result<()> {
        self.file.as_mut().map_or(Ok(()), Write::flush)
    }
}

impl Drop for AtomicFile {
    fn drop(&mut self) {
        if self.file.take().is_some() {
            let _ = std::fs::remove_file(&self.temporary);
        }
    }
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

/// The command line of this process as a user types it: the program by its name (`cargo xtask`
/// for the xtask binary, else the binary's file name, e.g. `stay-cable`), not the path of a build
/// folder, then the arguments.
pub fn command_as_typed() -> String {
    let mut args = std::env::args();
    let program = args
        .next()
        .map(|p| {
            Path::new(&p)
                .file_stem()
                .map_or(p.clone(), |s| s.to_string_lossy().into_owned())
        })
        .unwrap_or_default();
    let program = if program == "xtask" {
        "cargo xtask".to_owned()
    } else {
        program
    };
    std::iter::once(program)
        .chain(args)
        .collect::<Vec<_>>()
        .join(" ")
}
