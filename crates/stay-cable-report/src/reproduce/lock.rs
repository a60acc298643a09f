//! The output folder of a reproduction: checked before any computation (it exists or can be
//! created, is a folder, is writable), and locked for the run (`.lock` holds the process id), so
//! two runs cannot write into the same folder at once. A lock whose process has died is stale: it
//! is recovered with a message.

use std::io::Write;
use std::path::{Path, PathBuf};

use crate::case::CaseError;
use crate::output::prepare_output_folder;

const LOCK: &str = ".lock";

/// The lock of an output folder, released when dropped.
pub struct OutputLock {
    path: PathBuf,
}

impl Drop for OutputLock {
    fn drop(&mut self) {
        let _ = std::fs::remove_file(&self.path);
    }
}

/// Whether process `pid` is alive (Linux: /proc; elsewhere a lock is never taken for stale).
fn alive(pid: u32) -> bool {
    if cfg!(target_os = "linux") {
        Path::new("/proc").join(pid.to_string()).exists()
    } else {
        true
    }
}

/// Check `out` and lock it.
///
/// # Errors
/// [`CaseError::OutputNotFolder`], [`CaseError::OutputNotWritable`], [`CaseError::OutputLocked`]
/// (all bad input, exit code 2).
pub fn prepare(out: &Path) -> Result<OutputLock, CaseError> {
    prepare_output_folder(out)?;
    let not_writable = |source| CaseError::OutputNotWritable {
        path: out.to_owned(),
        source,
    };
    let path = out.join(LOCK);
    for _ in 0..2 {
        match std::fs::OpenOptions::new()
            .write(true)
            .create_new(true)
            .open(&path)
        {
            Ok(mut file) => {
                write!(file, "{}", std::process::id()).map_err(not_writable)?;
                return Ok(OutputLock { path });
            }
            Err(e) if e.kind() == std::io::ErrorKind::AlreadyExists => {
                let holder = std::fs::read_to_string(&path)
                    .ok()
                    .and_then(|t| t.trim().parse::<u32>().ok());
                match holder {
                    Some(pid) if alive(pid) => {
                        return Err(CaseError::OutputLocked {
                            path: out.to_owned(),
                            pid,
                        });
                    }
                    _ => {
                        eprintln!(
                            "note: {} held a stale lock ({}); recovered",
                            out.display(),
                            holder.map_or("unreadable".to_owned(), |p| format!(
                                "process {p} is gone"
                            ))
                        );
                        std::fs::remove_file(&path).map_err(not_writable)?;
                    }
                }
            }
            Err(e) => return Err(not_writable(e)),
        }
    }
    Err(CaseError::OutputLocked {
        path: out.to_owned(),
        pid: 0,
    })
}
