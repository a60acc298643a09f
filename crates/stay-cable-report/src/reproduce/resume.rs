//! Resuming an interrupted reproduction: after each figure a marker
//! `.done/fig<ID>.json` records its outcome and the inputs it was computed from (code revision,
//! coefficient set, phi0 rule, quick, full or long). A later run with the same key and all the files
//! still present keeps the figure instead of recomputing it. A revision with local changes
//! (`-dirty`) never matches, so edited code is always rerun.

use std::path::Path;

use super::FigureOutcome;
use super::inputs::Inputs;
use crate::ReportError;
use crate::output::write_atomic;

/// The inputs a figure depends on, as one string.
pub fn key(inputs: &Inputs) -> String {
    format!(
        "revision={}; coefficients={}; phi0={}; quick={}; long={}",
        inputs.revision,
        inputs.coefficient_origin,
        inputs.phi0_text(),
        inputs.quick,
        inputs.long
    )
}

fn marker(out: &Path, id: &str) -> std::path::PathBuf {
    out.join(".done").join(format!("fig{id}.json"))
}

/// The outcome of figure `id` if an earlier run finished it with the same `key`.
pub fn finished(out: &Path, id: &str, key: &str) -> Option<FigureOutcome> {
    if key.contains("-dirty") || key.contains("revision=unknown") {
        return None;
    }
    let text = std::fs::read_to_string(marker(out, id)).ok()?;
    let (stored_key, outcome): (String, FigureOutcome) = serde_json::from_str(&text).ok()?;
    let complete = outcome.files.iter().all(|f| out.join(f).exists());
    (stored_key == key && complete).then_some(outcome)
}

/// Record that figure `outcome.id` is finished.
pub fn record(out: &Path, key: &str, outcome: &FigureOutcome) -> Result<(), ReportError> {
    let text = serde_json::to_string(&(key, outcome))?;
    write_atomic(&marker(out, outcome.id), text.as_bytes())
}
