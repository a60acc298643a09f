//! Atomic output: every file is written to a temporary sibling and renamed into place, so an
//! interrupted run never leaves a truncated file behind ([`write_atomic`] for bytes at hand,
//! [`AtomicFile`] for a file streamed as it is computed).

use std::io::Write;
use std::path::{Path, PathBuf};

use crate::ReportError;

/// Write `contents` to `path` atomically, creating parent folders.
pub fn write_atomic(path: &Path, contents: &[u8]) -> Result<(), ReportError> {
    let fail = |source| ReportError::Write {
        path: path.to_owned(),
        source,
    };
    if let Some(parent) = path.parent() {
        std::fs::create_dir_all(parent).map_err(fail)?;
    }
    let temporary = temporary_sibling(path);
    std::fs::write(&temporary, contents).map_err(fail)?;
    std::fs::rename(&temporary, path).map_err(fail)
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
            Some(file) => file.write(buf),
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
