//! A run's report published into a folder that is kept under version control
//! (`docs/reproduction`): the two reports, every PNG plot, and the data files the reports link.
//!
//! The reports link a data file (CSV, JSON sidecar, SVG plot) only when it is at most
//! [`LINKED_FILE_LIMIT`] bytes; publishing copies exactly those, so every link of the published
//! reports resolves in the published folder, and the large files (the long histories and the
//! fine maps, tens of megabytes) stay in the run's folder, named in the reports without a link.
//! Files of those kinds left in the folder by an earlier publication are removed first.

use std::path::Path;

use super::FigureOutcome;
use crate::ReportError;
use crate::output::write_atomic;

/// The largest data file the reports link and publishing copies, bytes.
pub const LINKED_FILE_LIMIT: u64 = 256 * 1024;

/// The kinds of file a publication holds besides the two reports.
const KINDS: [&str; 4] = ["png", "csv", "json", "svg"];

/// Whether the reports link `file` of the run in `out`: a data file of at most
/// [`LINKED_FILE_LIMIT`] bytes.
pub(crate) fn linked(out: &Path, file: &str) -> bool {
    let data = [".csv", ".json", ".svg"].iter().any(|e| file.ends_with(e));
    data && std::fs::metadata(out.join(file)).is_ok_and(|m| m.len() <= LINKED_FILE_LIMIT)
}

/// Copy the reports of the run in `out`, its PNG plots and the files they link into `dest`.
///
/// # Errors
/// [`ReportError::Write`] naming the file that could not be read, removed or written.
pub fn publish(out: &Path, outcomes: &[FigureOutcome], dest: &Path) -> Result<(), ReportError> {
    let fail = |path: &Path| {
        let path = path.to_owned();
        move |source| ReportError::Write { path, source }
    };
    std::fs::create_dir_all(dest).map_err(fail(dest))?;
    for entry in std::fs::read_dir(dest).map_err(fail(dest))? {
        let path = entry.map_err(fail(dest))?.path();
        let stale = path
            .extension()
            .and_then(|e| e.to_str())
            .is_some_and(|e| KINDS.contains(&e));
        if stale {
            std::fs::remove_file(&path).map_err(fail(&path))?;
        }
    }
    let files = outcomes.iter().flat_map(|o| o.files.iter());
    let published = files
        .filter(|f| f.ends_with(".png") || linked(out, f))
        .map(String::as_str)
        .chain(["report.md", "report.html"]);
    for file in published {
        let from = out.join(file);
        let bytes = std::fs::read(&from).map_err(fail(&from))?;
        write_atomic(&dest.join(file), &bytes)?;
    }
    Ok(())
}

#[cfg(test)]
mod tests {
    use super::{FigureOutcome, LINKED_FILE_LIMIT, linked, publish};

    #[test]
    fn a_publication_holds_the_plots_and_exactly_the_linked_files() {
        let root = std::env::temp_dir().join(format!("stay-cable-publish-{}", std::process::id()));
        let (out, dest) = (root.join("run"), root.join("docs"));
        std::fs::create_dir_all(&out).unwrap();
        std::fs::create_dir_all(&dest).unwrap();
        let big = vec![b'1'; LINKED_FILE_LIMIT as usize + 1];
        for (name, bytes) in [
            ("small.csv", &b"a,b\n1,2\n"[..]),
            ("big.csv", &big[..]),
            ("plot.png", &big[..]),
            ("fig.json", &b"{}"[..]),
            ("report.md", &b"# r"[..]),
            ("report.html", &b"<html>"[..]),
        ] {
            std::fs::write(out.join(name), bytes).unwrap();
        }
        std::fs::write(dest.join("stale.png"), b"old").unwrap();
        std::fs::write(dest.join("README.md"), b"kept").unwrap();
        let outcome = FigureOutcome {
            files: ["small.csv", "big.csv", "plot.png", "fig.json"]
                .map(String::from)
                .to_vec(),
            ..FigureOutcome::default()
        };
        assert!(linked(&out, "small.csv") && !linked(&out, "big.csv"));
        assert!(!linked(&out, "plot.png") && !linked(&out, "missing.csv"));
        publish(&out, &[outcome], &dest).unwrap();
        let mut names: Vec<String> = std::fs::read_dir(&dest)
            .unwrap()
            .map(|e| e.unwrap().file_name().to_string_lossy().into_owned())
            .collect();
        names.sort();
        assert_eq!(
            names,
            [
                "README.md",
                "fig.json",
                "plot.png",
                "report.html",
                "report.md",
                "small.csv"
            ]
        );
        let _ = std::fs::remove_dir_all(&root);
    }
}
