//! The linear histories of Figs 8-13 (light damping): the linearised motion from the paper's
//! initial deviations, with the growth envelope at the rate Lambda omega and the time past which
//! the rivulet has left phi0 by more than 1 rad, where the linear model stops being valid.

use std::path::Path;

use serde_json::json;
use stay_cable::claims::CABLE_TREND_SPAN;
use stay_cable::experiments::linear::{
    FIGS_11_13_START, RIVULET_START, analyse, linear_history_of,
};
use stay_cable::text::{signed, significant};
use stay_cable::{Deviation, Evidence};

use super::schema::{self, CsvSchema};
use super::{Table, sidecar};
use crate::ReportError;
use crate::reproduce::FigureOutcome;
use crate::reproduce::inputs::Inputs;
use stay_cable_plot::GuideKind;

/// A linear history of Figs 8-13 (light damping).
fn history(
    inputs: &Inputs,
    out: &Path,
    id: &str,
    (csv, guides): (&CsvSchema, &CsvSchema),
    u: f64,
    rc: f64,
    initial: Deviation,
) -> Result<FigureOutcome, ReportError> {
    let scenario = &inputs.scenario;
    let analysis = match analyse(scenario, u, rc) {
        Ok(a) => a,
        Err(e) => {
            return Ok(FigureOutcome::not_computed(format!(
                "no analysis at U = {u} m/s: {e}"
            )));
        }
    };
    // the quick run still covers the 50 s of claim 13's cable-motion trend
    let (duration, step) = if inputs.quick {
        (CABLE_TREND_SPAN, 0.05)
    } else {
        (100.0, 0.02)
    };
    let run = linear_history_of(scenario, analysis, initial, duration, step)?;
    let (h, analysis) = (&run.history, &run.analysis);
    let (envelope_y, envelope_phi) = (run.growth_envelope(|s| s.y), run.growth_envelope(|s| s.phi));
    let mut t = Table::of(csv);
    for (k, (time, s)) in h.time.iter().zip(&h.states).enumerate() {
        t.row(&[
            *time,
            s.x * 1e3,
            s.y * 1e3,
            s.phi,
            envelope_y[k] * 1e3,
            envelope_phi[k],
        ]);
    }
    let mut files = vec![t.write(out)?];
    // the linear model holds while the rivulet stays near phi0: past |phi - phi0| = 1 rad its
    // amplitudes are those of a linearisation, not of a motion
    let limit = h
        .time
        .iter()
        .zip(&h.states)
        .find(|(_, s)| s.phi.abs() > LINEAR_VALIDITY_RAD)
        .map(|(time, _)| *time);
    let mut g = Table::of(guides);
    if let Some(time) = limit {
        g.labelled_row(
            &[
                GuideKind::ValidityLimit.name(),
                "",
                "|phi - phi0| passes 1 rad: the linear model's limit",
            ],
            &[time, time],
        );
    }
    files.push(g.write(out)?);
    let (y, phi) = (run.transverse_peaks(), run.rivulet_peaks());
    let mm = |m: f64| significant(m * 1e3);
    let validity = match limit {
        Some(time) => format!(
            "|phi - phi0| passes {LINEAR_VALIDITY_RAD} rad at t = {time:.2} s (the black line): later amplitudes are those of the linearisation, not of a motion"
        ),
        None => format!(
            "|phi - phi0| stays below {LINEAR_VALIDITY_RAD} rad: the linear model holds over the whole record"
        ),
    };
    let findings = vec![
        format!(
            "phi0 = {:.2} deg, Lambda = {} ({} 1/s), delta = {:.3}: {}",
            analysis.system.operating_point.phi0.to_degrees(),
            signed(analysis.stability_index()),
            signed(run.growth_rate),
            analysis.mode_character(),
            if analysis.modes.is_stable() {
                "stable"
            } else {
                "unstable"
            }
        ),
        format!(
            "max abs(Y - Y0) {} mm in the first tenth, {} mm in the last tenth of {duration} s; max abs(phi - phi0) {} rad in the first tenth, {} rad in the last",
            mm(y.early),
            mm(y.late),
            significant(phi.early),
            significant(phi.late)
        ),
        validity,
    ];
    let parameters = json!({ "cable": scenario.cable(), "U_mps": u, "R_c_m": rc, "initial": initial,
        "duration_s": duration, "step_s": step, "eigenvalues": analysis.modes.eigenvalues,
        "delta": analysis.modes.delta });
    files.push(sidecar(inputs, out, id, &files, &parameters)?);
    Ok(FigureOutcome::computed(files, findings).with_evidence(
        std::iter::once(Evidence::of_history(&run)).chain(Evidence::of_cable_motion(&run)),
    ))
}

/// The rivulet's departure from phi0 (rad) past which a linear history is marked as outside the
/// linear model's validity.
const LINEAR_VALIDITY_RAD: f64 = 1.0;

/// Fig. 8.
pub fn fig8(i: &Inputs, o: &Path) -> Result<FigureOutcome, ReportError> {
    history(
        i,
        o,
        "8",
        (&schema::FIG8_HISTORY, &schema::FIG8_GUIDES),
        9.254,
        0.0,
        RIVULET_START,
    )
}
/// Fig. 9.
pub fn fig9(i: &Inputs, o: &Path) -> Result<FigureOutcome, ReportError> {
    history(
        i,
        o,
        "9",
        (&schema::FIG9_HISTORY, &schema::FIG9_GUIDES),
        12.605,
        0.0,
        RIVULET_START,
    )
}
/// Fig. 10.
pub fn fig10(i: &Inputs, o: &Path) -> Result<FigureOutcome, ReportError> {
    history(
        i,
        o,
        "10",
        (&schema::FIG10_HISTORY, &schema::FIG10_GUIDES),
        12.68,
        0.0,
        Deviation {
            x: 0.009,
            y: 0.009,
            ..RIVULET_START
        },
    )
}
/// Fig. 11.
pub fn fig11(i: &Inputs, o: &Path) -> Result<FigureOutcome, ReportError> {
    history(
        i,
        o,
        "11",
        (&schema::FIG11_HISTORY, &schema::FIG11_GUIDES),
        10.5,
        0.0,
        FIGS_11_13_START,
    )
}
/// Fig. 12.
pub fn fig12(i: &Inputs, o: &Path) -> Result<FigureOutcome, ReportError> {
    history(
        i,
        o,
        "12",
        (&schema::FIG12_HISTORY, &schema::FIG12_GUIDES),
        10.5,
        0.005,
        FIGS_11_13_START,
    )
}
/// Fig. 13.
pub fn fig13(i: &Inputs, o: &Path) -> Result<FigureOutcome, ReportError> {
    history(
        i,
        o,
        "13",
        (&schema::FIG13_HISTORY, &schema::FIG13_GUIDES),
        10.5,
        0.01,
        FIGS_11_13_START,
    )
}
