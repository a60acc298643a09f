//! The validation figure: the vortex method's plain cylinder against the measured sub-critical
//! flow (`stay_cable::experiments::validation`), written as its mean C_p over the measured
//! distributions, a table of the validated quantities with their verdicts, and the agreement of
//! the pressure's drag with the library's.

use std::path::Path;

use serde_json::json;
use stay_cable::aero_data::measured::Quantity;
use stay_cable::experiments::validation::{
    BandVerdict, DRAG_GAP_TOLERANCE, ValidationRow, band_verdict, validate_plain_cylinder,
};
use stay_cable::experiments::vortex::Averaging;

use super::schema;
use super::vortex::with_ci;
use super::{Table, sidecar};
use crate::ReportError;
use crate::reproduce::FigureOutcome;
use crate::reproduce::inputs::Inputs;

/// Pressure angles round the body (every 5 degrees).
const POINTS: usize = 72;

/// (start-up, averaging) in seconds: [`super::vortex::run_durations`] with 3 s averaged (about 40
/// shedding periods).
fn durations(inputs: &Inputs) -> Averaging {
    super::vortex::run_durations(inputs, 3.0)
}

fn verdict_name(v: BandVerdict) -> &'static str {
    match v {
        BandVerdict::Within => "within",
        BandVerdict::Below => "below",
        BandVerdict::Above => "above",
        BandVerdict::NotAvailable => "not_available",
    }
}

/// A value in the unit of the quantity's name (degrees for angles).
fn in_file_unit(quantity: Quantity, value: f64) -> f64 {
    if quantity.is_angle() {
        value.to_degrees()
    } else {
        value
    }
}

fn row_text(r: &ValidationRow) -> String {
    let q = r.quantity;
    let value = match r.model_ci95 {
        Some(ci) => format!(
            "{:.3} +- {:.3}",
            in_file_unit(q, r.model),
            in_file_unit(q, ci)
        ),
        None => format!("{:.3}", in_file_unit(q, r.model)),
    };
    format!(
        "{}: model {value}, band {:.3} to {:.3}: {} ({})",
        q.name(),
        in_file_unit(q, r.low),
        in_file_unit(q, r.high),
        verdict_name(r.verdict),
        r.basis
    )
}

/// Compute and write the figure.
pub fn validation(inputs: &Inputs, out: &Path) -> Result<FigureOutcome, ReportError> {
    let averaging = durations(inputs);
    let v = validate_plain_cylinder(&inputs.scenario, averaging, POINTS)?;
    let mut cp = Table::of(&schema::VALIDATION_CP);
    let reynolds = v.reynolds_number;
    let model = format!("vortex model (Re {reynolds:.2e})");
    for (phi, c) in v.pressure.upper_side() {
        cp.labelled_row(&[&model], &[phi.to_degrees(), c.mean, c.ci95, reynolds]);
    }
    for p in &v.measured {
        // the source's name as its file gives it (up to the first comma), readable in the key
        let name = p.source.split(", ").next().unwrap_or(&p.set);
        let label = format!("{name} (Re {:.0})", p.reynolds_number);
        cp.labelled_row(
            &[&label],
            &[
                p.angle.to_degrees(),
                p.pressure_coefficient,
                f64::NAN,
                p.reynolds_number,
            ],
        );
    }
    let mut table = Table::of(&schema::VALIDATION_TABLE);
    for r in &v.rows {
        let q = r.quantity;
        table.labelled_row(
            &[q.name(), verdict_name(r.verdict)],
            &[
                in_file_unit(q, r.model),
                r.model_ci95.map_or(f64::NAN, |c| in_file_unit(q, c)),
                in_file_unit(q, r.low),
                in_file_unit(q, r.high),
            ],
        );
    }
    let gap = v.pressure.drag_difference;
    let gap_verdict = band_verdict(gap.mean, gap.ci95, -DRAG_GAP_TOLERANCE, DRAG_GAP_TOLERANCE);
    table.labelled_row(
        &["pressure_minus_library_drag", verdict_name(gap_verdict)],
        &[gap.mean, gap.ci95, -DRAG_GAP_TOLERANCE, DRAG_GAP_TOLERANCE],
    );
    let mut files = vec![cp.write(out)?, table.write(out)?];
    files.push(sidecar(
        inputs,
        out,
        "validation",
        &files,
        &json!({ "vortex": inputs.scenario.vortex().params.with_plain_cylinder(),
        "averaging": averaging, "pressure_points": POINTS, "rows": v.rows,
        "drag": v.run.drag, "pressure_drag": v.pressure.pressure_drag,
        "drag_difference": gap, "strouhal": v.run.strouhal,
        "references": "crates/aero-data/data/measured/ (subcritical_references.csv, cp_distributions.csv, validation_targets.csv)" }),
    )?);
    let within = v
        .rows
        .iter()
        .filter(|r| r.verdict == BandVerdict::Within)
        .count();
    let mut findings = vec![format!(
        "plain cylinder at 10.5 m/s, {:.1} s averaged after {:.1} s: {within} of {} quantities within their measured bands (the bands rest on tagged secondary quotes and third-party digitisations, crates/aero-data/data/measured/; the C_p distributions are at Re 3900 and 2.2e4)",
        averaging.average,
        averaging.transient,
        v.rows.len()
    )];
    findings.extend(v.rows.iter().map(row_text));
    findings.push(format!(
        "pressure drag minus the library's, per step: {} (two routes to one force; tolerance +-{DRAG_GAP_TOLERANCE}): {}",
        with_ci(&gap, 3),
        verdict_name(gap_verdict)
    ));
    Ok(FigureOutcome::computed(files, findings))
}
