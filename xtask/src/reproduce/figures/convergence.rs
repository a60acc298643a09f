//! Beyond the paper: the convergence study of the vortex method (`conv`).
//!
//! The plain cylinder and the rivulet at 40 and 60 degrees against the time step Delta T
//! (0.4 ... 0.05 R/U, and 0.025 with `--long`) with the converged shedding rules; the plain
//! cylinder also with the original rules (which drift); with `--long` (and `--quick`) also
//! against surface points, the sheet formation time tau and the birth offset; every mean with its 95 % interval and the shedding
//! diagnostics (separation angles, slip speeds, the circulation budget, cut frequency and impulse
//! jumps, the birth share of the drag). With `--long` (and `--quick`) an ensemble of independent
//! start-ups checks the batch-means interval: the spread of the ensemble's means must agree with
//! it.

use std::path::Path;

use rayon::prelude::*;
use serde_json::json;
use vortex2d::driver::{FixedBodyRun, fixed_body, fixed_body_all, startup_ensemble};
use vortex2d::{RivuletMap, VortexParams};

use super::vortex::{strouhal_text, with_ci};
use super::{Table, sidecar};
use crate::XtaskError;
use crate::aero_from_vortex::{self as afv, DENSITY, RADIUS, RIVULET_HEIGHT, SPEED};
use crate::reproduce::FigureOutcome;
use crate::reproduce::inputs::Inputs;

/// A body of the study: its name, h_r and rivulet angle (degrees).
const BODIES: [(&str, f64, f64); 3] = [
    ("plain cylinder", 0.0, 0.0),
    ("rivulet at 40 deg", RIVULET_HEIGHT, 40.0),
    ("rivulet at 60 deg", RIVULET_HEIGHT, 60.0),
];

struct Case {
    body: usize,
    parameter: &'static str,
    value: f64,
    rules: &'static str,
    params: VortexParams,
}

fn base(body: usize) -> VortexParams {
    if BODIES[body].1 == 0.0 {
        VortexParams::plain_cylinder()
    } else {
        afv::params_for(35.0)
    }
}

/// The study's runs for the chosen resolution.
fn cases(inputs: &Inputs) -> Vec<Case> {
    let steps: &[f64] = if inputs.quick {
        &[0.2, 0.1]
    } else if inputs.long {
        &[0.4, 0.2, 0.1, 0.05, 0.025]
    } else {
        &[0.4, 0.2, 0.1, 0.05]
    };
    let fine = if inputs.quick { 0.1 } else { 0.05 };
    let mut cases = Vec::new();
    for body in 0..BODIES.len() {
        for &dt in steps {
            cases.push(Case {
                body,
                parameter: "time_step_R_over_U",
                value: dt,
                rules: "converged",
                params: base(body).with_time_step(dt),
            });
        }
    }
    for &dt in steps.iter().filter(|&&dt| (0.05..=0.2).contains(&dt)) {
        cases.push(Case {
            body: 0,
            parameter: "time_step_R_over_U",
            value: dt,
            rules: "original",
            params: VortexParams::original()
                .with_plain_cylinder()
                .with_time_step(dt),
        });
    }
    if !inputs.long && !inputs.quick {
        // the sensitivity rows cost 8 runs at the finest step: in the long study only
        return cases;
    }
    let at_fine = |body: usize| base(body).with_time_step(fine);
    for body in [0, 1] {
        for n in [360usize, 1440] {
            cases.push(Case {
                body,
                parameter: "surface_points",
                value: n as f64,
                rules: "converged",
                params: VortexParams {
                    surface_points: n,
                    ..at_fine(body)
                },
            });
        }
    }
    for tau in [0.1, 0.4] {
        cases.push(Case {
            body: 0,
            parameter: "sheet_formation_time_R_over_U",
            value: tau,
            rules: "converged",
            params: VortexParams {
                sheet_formation_time: tau,
                ..at_fine(0)
            },
        });
    }
    for h in [0.05, 0.2] {
        cases.push(Case {
            body: 0,
            parameter: "birth_offset_R",
            value: h,
            rules: "converged",
            params: VortexParams {
                birth_offset: h,
                ..at_fine(0)
            },
        });
    }
    cases
}

/// (transient, averaging interval) in seconds: about 3, 15 and 100 shedding periods averaged.
fn durations(inputs: &Inputs) -> (f64, f64) {
    if inputs.quick {
        (0.05, 0.2)
    } else if inputs.long {
        (1.0, 7.0)
    } else {
        (0.5, 1.0)
    }
}

fn map_of(body: usize) -> Result<RivuletMap, XtaskError> {
    let (_, h_r, phi) = BODIES[body];
    Ok(RivuletMap::new(RADIUS, h_r, phi.to_radians())?)
}

const HEADER: &[&str] = &[
    "body",
    "parameter",
    "shedding_rules",
    "value",
    "time_step_R_over_U",
    "surface_points",
    "birth_offset_R",
    "sheet_formation_time_R_over_U",
    "averaged_s",
    "C_d",
    "C_d_ci95",
    "C_l",
    "C_l_ci95",
    "C_m",
    "C_m_ci95",
    "C_l_rms",
    "C_l_rms_ci95",
    "St_centroid",
    "St_centroid_ci95",
    "St_peak",
    "zeta_upper_deg",
    "zeta_upper_ci95_deg",
    "zeta_lower_deg",
    "zeta_lower_ci95_deg",
    "slip_upper_over_U",
    "slip_lower_over_U",
    "shed_rate_upper_over_U2",
    "shed_rate_lower_over_U2",
    "absorbed_rate_over_U2",
    "far_field_rate_over_U2",
    "lost_at_cuts_rate_over_U2",
    "merged_rate_over_U2",
    "cut_frequency_Hz",
    "cut_jump_C_d",
    "birth_C_d",
    "C_d_autocorrelation_time_s",
    "separation_fallbacks",
    "budget_residual_m2_per_s",
    "final_vortices",
];

fn row(t: &mut Table, case: &Case, run: &FixedBodyRun, averaged: f64) {
    let d = &run.diagnostics;
    let p = &case.params;
    let st = run.strouhal;
    let nan = f64::NAN;
    t.labelled_row(
        &[BODIES[case.body].0, case.parameter, case.rules],
        &[
            case.value,
            p.time_step_factor,
            p.surface_points as f64,
            p.birth_offset,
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

/// "a / b / c" of the estimates picked by `value` for the time-step series of `body`.
fn series(
    cases: &[Case],
    runs: &[FixedBodyRun],
    body: usize,
    rules: &str,
    value: impl Fn(&FixedBodyRun) -> String,
) -> String {
    cases
        .iter()
        .zip(runs)
        .filter(|(c, _)| c.body == body && c.rules == rules && c.parameter == "time_step_R_over_U")
        .map(|(c, r)| format!("{} at {}", value(r), c.value))
        .collect::<Vec<_>>()
        .join("; ")
}

/// The `conv` figure.
pub fn convergence(inputs: &Inputs, out: &Path) -> Result<FigureOutcome, XtaskError> {
    let (transient, average) = durations(inputs);
    let cases = cases(inputs);
    let runs: Vec<FixedBodyRun> = cases
        .par_iter()
        .map(|c| {
            fixed_body(
                map_of(c.body)?,
                c.params,
                DENSITY,
                SPEED,
                transient,
                average,
            )
            .map_err(XtaskError::from)
        })
        .collect::<Result<_, _>>()?;
    let mut t = Table::new(HEADER);
    for (case, run) in cases.iter().zip(&runs) {
        row(&mut t, case, run, average);
    }
    let mut findings = Vec::new();
    for (body, (name, h_r, _)) in BODIES.iter().enumerate() {
        let pick: fn(&FixedBodyRun) -> String = if *h_r == 0.0 {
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
            "{name}, converged rules, by Delta T (R/U): {}",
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
    let mut files = vec![t.write(out, "convergence.csv")?];
    // the start-up ensemble needs long records to say anything: with --long (and --quick, to
    // keep it tested), not in the default run
    if inputs.long || inputs.quick {
        let (ensemble_file, ensemble_finding) = ensemble(inputs, out, transient, average)?;
        files.push(ensemble_file);
        findings.push(ensemble_finding);
    }
    files.push(sidecar(
        inputs,
        out,
        "conv",
        &files,
        &json!({ "U_mps": SPEED, "R_m": RADIUS, "transient_s": transient, "average_s": average,
            "bodies": BODIES.iter().map(|b| json!({"name": b.0, "h_r": b.1, "phi_deg": b.2})).collect::<Vec<_>>(),
            "base_plain": VortexParams::plain_cylinder(), "base_rivulet": afv::params_for(35.0) }),
    )?);
    Ok(FigureOutcome::computed(files, findings))
}

/// Independent start-ups of the plain cylinder: the spread of their mean C_d against the
/// batch-means standard error of one run.
fn ensemble(
    inputs: &Inputs,
    out: &Path,
    transient: f64,
    average: f64,
) -> Result<(String, String), XtaskError> {
    let (members, dt) = if inputs.quick { (3, 0.2) } else { (8, 0.1) };
    let params = startup_ensemble(VortexParams::plain_cylinder().with_time_step(dt), members);
    let runs = fixed_body_all(map_of(0)?, &params, DENSITY, SPEED, transient, average)?;
    let mut t = Table::new(&[
        "member",
        "startup_angle_deg",
        "C_d",
        "C_d_std_error",
        "C_d_ci95",
        "C_l_rms",
        "C_l_rms_std_error",
    ]);
    for (k, (p, r)) in params.iter().zip(&runs).enumerate() {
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
    let means: Vec<f64> = runs.iter().map(|r| r.drag.mean).collect();
    let n = means.len() as f64;
    let mean = means.iter().sum::<f64>() / n;
    let spread = (means.iter().map(|m| (m - mean).powi(2)).sum::<f64>() / (n - 1.0)).sqrt();
    let error = runs.iter().map(|r| r.drag.std_error).sum::<f64>() / n;
    let finding = format!(
        "{members} independent start-ups of the plain cylinder at Delta T = {dt} R/U: the standard \
         deviation of their mean C_d is {spread:.4}, the mean batch-means standard error of one run \
         {error:.4} (ratio {:.2}; with {members} members the ratio itself is uncertain by about \
         +-{:.0} %)",
        spread / error,
        100.0 / (2.0 * (n - 1.0)).sqrt()
    );
    Ok((t.write(out, "convergence_ensemble.csv")?, finding))
}
