//! Beyond the paper: the convergence study of the vortex method (`conv`).
//!
//! The plain cylinder and the rivulet at 40 and 60 degrees against the time step Delta T
//! (0.4 ... 0.05 R/U, and 0.025 with `--long`) with the converged shedding rules; the plain
//! cylinder also with the original rules (which drift); with `--long` (and `--quick`) also
//! against surface points, the sheet formation time tau, the birth offset and the core radius; every mean with its 95 % interval and the shedding
//! diagnostics (separation angles, slip speeds, the circulation budget, cut frequency and impulse
//! jumps, the birth share of the drag). With `--long` (and `--quick`) an ensemble of independent
//! start-ups checks the batch-means interval: the spread of the ensemble's means must agree with
//! it.

use std::path::Path;

use serde_json::json;
use stay_cable::FixedBodyRun;
use stay_cable::experiments::convergence::{
    StudyCase, StudyLevel, StudyParameter, run_study, startup_study, study_bodies, study_cases,
};

use super::schema;
use super::vortex::{SPEED, strouhal_text, with_ci};
use super::{Table, sidecar};
use crate::ReportError;
use crate::reproduce::FigureOutcome;
use crate::reproduce::inputs::Inputs;

fn level(inputs: &Inputs) -> StudyLevel {
    if inputs.quick {
        StudyLevel::Quick
    } else if inputs.long {
        StudyLevel::Long
    } else {
        StudyLevel::Standard
    }
}

fn row(t: &mut Table, name: &str, case: &StudyCase, run: &FixedBodyRun, averaged: f64) {
    let d = &run.diagnostics;
    let p = &case.params;
    let st = run.strouhal;
    let nan = f64::NAN;
    t.labelled_row(
        &[name, case.parameter.label(), case.rules.label()],
        &[
            case.value,
            p.time_step_factor,
            p.surface_points as f64,
            p.birth_offset,
            p.core_radius,
            p.sheet_formation_time,
            averaged,
            run.drag.mean,
            run.drag.ci95,
            run.lift.mean,
            run.lift.ci95,
            run.moment.mean,
            run.moment.ci95,
            run.lift_rms.mean,
            run.lift_rms.ci95,
            st.map_or(nan, |s| s.centroid),
            st.map_or(nan, |s| s.ci95),
            st.map_or(nan, |s| s.peak),
            d.zeta[0].mean.to_degrees(),
            d.zeta[0].ci95.to_degrees(),
            d.zeta[1].mean.to_degrees(),
            d.zeta[1].ci95.to_degrees(),
            d.slip[0].mean,
            d.slip[1].mean,
            d.shed_rate[0],
            d.shed_rate[1],
            d.absorbed_rate,
            d.far_field_rate,
            d.lost_at_cuts_rate,
            d.merged_rate,
            d.cut_frequency,
            d.cut_jump_c_d,
            d.birth_c_d.mean,
            run.drag.autocorrelation_samples * run.time_step,
            d.separation_fallbacks as f64,
            d.budget.residual(),
            run.final_vortex_count as f64,
        ],
    );
}

/// "value at Delta T; ..." over the time-step cases of one body and one set of rules.
fn series(
    cases: &[StudyCase],
    runs: &[FixedBodyRun],
    body: usize,
    rules: &str,
    value: impl Fn(&FixedBodyRun) -> String,
) -> String {
    cases
        .iter()
        .zip(runs)
        .filter(|(c, _)| {
            c.body == body && c.rules.label() == rules && c.parameter == StudyParameter::TimeStep
        })
        .map(|(c, r)| format!("{} at {}", value(r), c.value))
        .collect::<Vec<_>>()
        .join("; ")
}

/// The study: every case in one parallel batch, one CSV row each.
pub fn convergence(inputs: &Inputs, out: &Path) -> Result<FigureOutcome, ReportError> {
    let scenario = &inputs.scenario;
    let level = level(inputs);
    let averaging = level.averaging();
    let bodies = study_bodies(scenario);
    let cases = study_cases(scenario, level);
    let runs = run_study(scenario, &cases, SPEED, averaging)?;
    let mut t = Table::of(&schema::CONVERGENCE);
    for (case, run) in cases.iter().zip(&runs) {
        row(&mut t, bodies[case.body].name, case, run, averaging.average);
    }
    let mut findings = Vec::new();
    for (body, b) in bodies.iter().enumerate() {
        let pick: fn(&FixedBodyRun) -> String = if b.rivulet_height == 0.0 {
            |r| {
                format!(
                    "C_d {}, rms C_l {}, St {}",
                    with_ci(&r.drag, 3),
                    with_ci(&r.lift_rms, 3),
                    strouhal_text(r.strouhal)
                )
            }
        } else {
            |r| {
                format!(
                    "C_l {}, C_d {}, C_m {}",
                    with_ci(&r.lift, 3),
                    with_ci(&r.drag, 3),
                    with_ci(&r.moment, 4)
                )
            }
        };
        findings.push(format!(
            "{}, converged rules, by Delta T (R/U): {}",
            b.name,
            series(&cases, &runs, body, "converged", pick)
        ));
    }
    findings.push(format!(
        "plain cylinder, original rules, by Delta T (R/U): {}",
        series(&cases, &runs, 0, "original", |r| format!(
            "C_d {}",
            with_ci(&r.drag, 3)
        ))
    ));
    let mut files = vec![t.write(out)?];
    if level != StudyLevel::Standard {
        let (ensemble_file, ensemble_finding) = ensemble(inputs, out, level)?;
        files.push(ensemble_file);
        findings.push(ensemble_finding);
    }
    files.push(sidecar(
        inputs,
        out,
        "conv",
        &files,
        &json!({ "U_mps": SPEED, "R_m": scenario.cable().radius(), "transient_s": averaging.transient, "average_s": averaging.average,
            "bodies": bodies.iter().map(|b| json!({"name": b.name, "h_r": b.rivulet_height, "phi_deg": b.phi_deg})).collect::<Vec<_>>(),
            "base_plain": scenario.vortex().params.with_plain_cylinder(), "base_rivulet": scenario.vortex().params }),
    )?);
    Ok(FigureOutcome::computed(files, findings))
}

/// Independent start-ups of the plain cylinder: does the spread of their means match the
/// batch-means standard error of one run?
fn ensemble(
    inputs: &Inputs,
    out: &Path,
    level: StudyLevel,
) -> Result<(String, String), ReportError> {
    let (members, dt) = if inputs.quick { (3, 0.2) } else { (8, 0.1) };
    let e = startup_study(&inputs.scenario, members, dt, SPEED, level.averaging())?;
    let mut t = Table::of(&schema::CONVERGENCE_ENSEMBLE);
    for (k, (p, r)) in e.members.iter().zip(&e.runs).enumerate() {
        t.row(&[
            k as f64,
            p.startup_angle.to_degrees(),
            r.drag.mean,
            r.drag.std_error,
            r.drag.ci95,
            r.lift_rms.mean,
            r.lift_rms.std_error,
        ]);
    }
    let (spread, error) = (e.drag_spread(), e.mean_standard_error());
    let finding = format!(
        "{members} independent start-ups of the plain cylinder at Delta T = {dt} R/U: the standard \
         deviation of their mean C_d is {spread:.4}, the mean batch-means standard error of one run \
         {error:.4} (ratio {:.2}; with {members} members the ratio itself is uncertain by about \
         +-{:.0} %)",
        e.spread_to_error_ratio(),
        100.0 * e.ratio_uncertainty()
    );
    Ok((t.write(out)?, finding))
}
