//! The vortex-method figures (17-23), the plain cylinder, and the convergence study.

use std::f64::consts::FRAC_PI_4;
use std::path::Path;

use rayon::prelude::*;
use serde_json::json;
use vortex2d::driver::{FixedBodyRun, fixed_body};
use vortex2d::{RivuletMap, VortexParams};

use super::{Table, sidecar};
use crate::XtaskError;
use crate::aero_from_vortex::{self as afv, DENSITY, RADIUS, RIVULET_HEIGHT, SPEED};
use crate::reproduce::FigureOutcome;
use crate::reproduce::inputs::Inputs;

/// (transient, averaging interval) in seconds.
fn durations(inputs: &Inputs) -> (f64, f64) {
    if inputs.quick {
        (0.05, 0.1)
    } else {
        (0.5, 1.0)
    }
}

fn history_table(run: &FixedBodyRun) -> Table {
    let mut t = Table::new(&[
        "time_s",
        "C_d",
        "C_l",
        "C_m",
        "M1_Nm_per_m",
        "M2_Nm_per_m",
        "vortices",
    ]);
    for r in &run.records {
        t.row(&[
            r.time,
            r.c_d,
            r.c_l,
            r.c_m,
            r.m1,
            r.m2,
            r.vortex_count as f64,
        ]);
    }
    t
}

/// "m +- ci" with the 95 % interval.
pub(super) fn with_ci(estimate: &vortex2d::MeanEstimate, digits: usize) -> String {
    format!("{:.digits$} +- {:.digits$}", estimate.mean, estimate.ci95)
}

/// The Strouhal number as "centroid +- ci (peak p)", or without the interval when the record
/// holds fewer than three spectral segments.
pub(super) fn strouhal_text(st: Option<vortex2d::StrouhalEstimate>) -> String {
    match st {
        None => "- (record shorter than one spectral segment)".into(),
        Some(s) if s.ci95.is_finite() => {
            format!("{:.3} +- {:.3} (peak {:.3})", s.centroid, s.ci95, s.peak)
        }
        Some(s) => format!(
            "{:.3} (peak {:.3}; no interval: fewer than 3 spectral segments)",
            s.centroid, s.peak
        ),
    }
}

fn summary(run: &FixedBodyRun) -> String {
    format!(
        "after {:.2} s: C_d = {}, C_l = {} (rms {}), C_m = {} (95 % intervals), St = {}, {} vortices at the end",
        run.average_from,
        with_ci(&run.drag, 3),
        with_ci(&run.lift, 3),
        with_ci(&run.lift_rms, 3),
        with_ci(&run.moment, 4),
        strouhal_text(run.strouhal),
        run.final_vortex_count
    )
}

/// Fig. 17: the body contour f(C) at phi = 45 deg, h_r = 0.1, with the pole and the zeros of f'.
pub fn fig17(inputs: &Inputs, out: &Path) -> Result<FigureOutcome, XtaskError> {
    let map = RivuletMap::new(RADIUS, 0.1, 45f64.to_radians())?;
    let mut contour = Table::new(&["x_m", "y_m"]);
    for z in map.contour(inputs.pick(720, 90)) {
        contour.row(&[z.re, z.im]);
    }
    let mut marks = Table::new(&["x_m", "y_m", "kind_0pole_1zero"]);
    marks.row(&[map.pole().re, map.pole().im, 0.0]);
    for z in map.critical_points() {
        marks.row(&[z.re, z.im, 1.0]);
    }
    let mut files = vec![
        contour.write(out, "fig17_contour.csv")?,
        marks.write(out, "fig17_points.csv")?,
    ];
    files.push(sidecar(
        inputs,
        out,
        "17",
        &files,
        &json!({ "R_m": RADIUS, "h_r": 0.1, "phi_deg": 45, "a": 0.25, "b": 0.75 }),
    )?);
    let radii: Vec<String> = map
        .critical_points()
        .iter()
        .map(|z| format!("{:.4}", z.norm() / RADIUS))
        .collect();
    Ok(FigureOutcome::computed(
        files,
        vec![format!(
            "pole at |z| = {:.2} R, zeros of f' at |z| = {} R: inside the circle, as in the paper",
            map.pole().norm() / RADIUS,
            radii.join(", ")
        )],
    ))
}

/// Fig. 19: the heuristic (46)-(47), zeta_- = min(pi/4 + |phi* - phi|, zeta_T), phi* = 35 deg.
pub fn fig19(inputs: &Inputs, out: &Path) -> Result<FigureOutcome, XtaskError> {
    let phi_star = 35f64.to_radians();
    let mut t = Table::new(&["phi_deg", "zeta_T_deg", "zeta_minus_deg"]);
    for phi in (0..=20).map(|k| 5.0 * k as f64) {
        for zeta_t in (0..=10).map(|k| 60.0 + 5.0 * k as f64) {
            let zeta_0 = FRAC_PI_4 + (phi_star - phi.to_radians()).abs();
            t.row(&[phi, zeta_t, zeta_0.min(zeta_t.to_radians()).to_degrees()]);
        }
    }
    let mut files = vec![t.write(out, "fig19_heuristic.csv")?];
    files.push(sidecar(
        inputs,
        out,
        "19",
        &files,
        &json!({ "phi_star_deg": 35 }),
    )?);
    Ok(FigureOutcome::computed(
        files,
        vec!["the formula of eqs. (46)-(47) tabulated; zeta_- = 45 deg at phi = phi*".into()],
    ))
}

/// The rivulet angles of Figs 18 and 20-22, degrees.
const FIXED_ANGLES: [f64; 3] = [40.0, 50.0, 60.0];

/// The fixed-body runs of Figs 18, 20-22 and `plain`: the rivulet at each of [`FIXED_ANGLES`]
/// (phi* = 35 deg), then the plain cylinder, computed once per process, in parallel, the first
/// time one of those figures asks (Figs 18 and 20 share the 40-degree run).
fn fixed_body_runs(inputs: &Inputs) -> Result<&'static [FixedBodyRun], XtaskError> {
    static RUNS: std::sync::OnceLock<Vec<FixedBodyRun>> = std::sync::OnceLock::new();
    if let Some(runs) = RUNS.get() {
        return Ok(runs);
    }
    let (transient, average) = durations(inputs);
    let plain = FIXED_ANGLES.len();
    let computed = (0..=plain)
        .into_par_iter()
        .map(|k| {
            if k == plain {
                let map = RivuletMap::new(RADIUS, 0.0, 0.0)?;
                fixed_body(
                    map,
                    VortexParams::plain_cylinder(),
                    DENSITY,
                    SPEED,
                    transient,
                    average,
                )
                .map_err(XtaskError::from)
            } else {
                afv::run_at(FIXED_ANGLES[k], 35.0, transient, average)
            }
        })
        .collect::<Result<Vec<_>, _>>()?;
    Ok(RUNS.get_or_init(|| computed))
}

/// The fixed-rivulet run at `phi_deg` (one of [`FIXED_ANGLES`]).
fn fixed_rivulet_run(inputs: &Inputs, phi_deg: f64) -> Result<&'static FixedBodyRun, XtaskError> {
    let index = FIXED_ANGLES
        .iter()
        .position(|a| (a - phi_deg).abs() < 1e-9)
        .unwrap_or(0);
    Ok(&fixed_body_runs(inputs)?[index])
}

/// One point of a Fig. 23 sweep: phi in degrees, and the (mean, 95 % half-width) of C_l, C_d, C_m.
type SweepRow = (f64, [(f64, f64); 3]);

/// The committed default set (phi* = 35 deg) from 20 to 100 degrees.
fn default_set_rows() -> Result<Vec<SweepRow>, XtaskError> {
    let table = aero_data::defaults::vortex_default()?;
    let ci = table.intervals();
    let half = |column: Option<&Vec<f64>>, k: usize| column.map_or(f64::NAN, |c| c[k]);
    Ok(table
        .alpha()
        .iter()
        .enumerate()
        .map(|(k, a)| (a.to_degrees(), k))
        .filter(|(deg, _)| (20.0 - 1e-9..=100.0 + 1e-9).contains(deg))
        .map(|(deg, k)| {
            (
                deg.round(),
                [
                    (table.lift()[k], half(ci.map(|c| &c.lift), k)),
                    (table.drag()[k], half(ci.map(|c| &c.drag), k)),
                    (table.moment()[k], half(ci.map(|c| &c.moment), k)),
                ],
            )
        })
        .collect())
}

/// A fixed rivulet at `phi_deg` (h_r = 0.2, phi* = 35 deg): histories and averages.
fn fixed_rivulet(
    inputs: &Inputs,
    out: &Path,
    id: &str,
    phi_deg: f64,
) -> Result<FigureOutcome, XtaskError> {
    let (transient, average) = durations(inputs);
    let run = fixed_rivulet_run(inputs, phi_deg)?;
    let mut files = vec![history_table(run).write(out, &format!("fig{id}_history.csv"))?];
    let m1: f64 = run
        .records
        .iter()
        .filter(|r| r.time >= transient)
        .map(|r| r.m1 * r.m1)
        .sum::<f64>();
    let m2: f64 = run
        .records
        .iter()
        .filter(|r| r.time >= transient)
        .map(|r| r.m2 * r.m2)
        .sum::<f64>();
    let mut findings = vec![format!(
        "phi = {phi_deg} deg, h_r = {RIVULET_HEIGHT}, U = {SPEED} m/s: {}",
        summary(run)
    )];
    findings.push(format!(
        "rms M_1 / rms M_2 = {:.2}",
        (m1 / m2.max(f64::MIN_POSITIVE)).sqrt()
    ));
    let parameters = json!({ "phi_deg": phi_deg, "h_r": RIVULET_HEIGHT, "U_mps": SPEED, "R_m": RADIUS,
        "vortex": afv::params_for(35.0), "transient_s": transient, "average_s": average,
        "drag": run.drag, "lift": run.lift, "moment": run.moment, "strouhal": run.strouhal });
    files.push(sidecar(inputs, out, id, &files, &parameters)?);
    let metrics = [("m1_over_m2", (m1 / m2.max(f64::MIN_POSITIVE)).sqrt())];
    Ok(FigureOutcome::computed(files, findings).with_metrics(&metrics))
}

/// Fig. 18: torque components at 40 deg.
pub fn fig18(i: &Inputs, o: &Path) -> Result<FigureOutcome, XtaskError> {
    fixed_rivulet(i, o, "18", 40.0)
}
/// Fig. 20: histories at 40 deg.
pub fn fig20(i: &Inputs, o: &Path) -> Result<FigureOutcome, XtaskError> {
    fixed_rivulet(i, o, "20", 40.0)
}
/// Fig. 21: histories at 50 deg.
pub fn fig21(i: &Inputs, o: &Path) -> Result<FigureOutcome, XtaskError> {
    fixed_rivulet(i, o, "21", 50.0)
}
/// Fig. 22: histories at 60 deg.
pub fn fig22(i: &Inputs, o: &Path) -> Result<FigureOutcome, XtaskError> {
    fixed_rivulet(i, o, "22", 60.0)
}

/// Fig. 23: time averages versus phi for phi* = 30, 35, 40 deg, with their 95 % intervals.
pub fn fig23(inputs: &Inputs, out: &Path) -> Result<FigureOutcome, XtaskError> {
    let (transient, average) = durations(inputs);
    // phi* = 35 deg is the committed default set (the same model, 7 s averages with the GCI in
    // their intervals); phi* = 30 and 40 deg are runs of `average` s in 10-degree steps
    let step = if inputs.quick { 20.0 } else { 10.0 };
    let mut t = Table::new(&[
        "source",
        "phi_star_deg",
        "phi_deg",
        "C_l",
        "C_l_ci95",
        "C_d",
        "C_d_ci95",
        "C_m",
        "C_m_ci95",
    ]);
    let mut findings = Vec::new();
    let bar =
        indicatif::ProgressBar::new(2).with_message("fixed-rivulet sweeps, phi* = 30, 40 deg");
    bar.set_style(
        indicatif::ProgressStyle::with_template("      {msg} [{bar:40}] {pos}/{len} ({elapsed})")
            .unwrap_or_else(|_| indicatif::ProgressStyle::default_bar()),
    );
    // both sweeps as one parallel batch
    let n = (80.0_f64 / step).round() as usize + 1;
    let jobs: Vec<(f64, f64)> = [30.0, 40.0]
        .into_iter()
        .flat_map(|star| (0..n).map(move |k| (star, 20.0 + step * k as f64)))
        .collect();
    let swept = jobs
        .par_iter()
        .map(|&(star, phi)| Ok((star, phi, afv::run_at(phi, star, transient, average)?)))
        .collect::<Result<Vec<_>, XtaskError>>()?;
    bar.inc(2);
    let mut lift_at_40 = Vec::new();
    for phi_star in [30.0, 35.0, 40.0] {
        let from_default_set = (phi_star - 35.0_f64).abs() < 1e-9;
        let rows: Vec<SweepRow> = if from_default_set {
            default_set_rows()?
        } else {
            swept
                .iter()
                .filter(|(star, _, _)| (star - phi_star).abs() < 1e-9)
                .map(|(_, phi, r)| {
                    let e = |m: &vortex2d::MeanEstimate| (m.mean, m.ci95);
                    (*phi, [e(&r.lift), e(&r.drag), e(&r.moment)])
                })
                .collect()
        };
        let source = if from_default_set {
            "committed default set"
        } else {
            "run"
        };
        for (phi, [l, d, m]) in &rows {
            t.labelled_row(&[source], &[phi_star, *phi, l.0, l.1, d.0, d.1, m.0, m.1]);
        }
        let at = |deg: f64| {
            rows.iter()
                .find(|(p, _)| (p - deg).abs() < 1e-9)
                .map(|(_, r)| r)
        };
        if let Some(r) = at(40.0) {
            lift_at_40.push(r[0].0);
        }
        let parts: Vec<String> = [40.0, 50.0, 60.0]
            .iter()
            .filter_map(|&d| {
                at(d).map(|[l, c, m]| {
                    format!(
                        "{d}: C_l {:.3} +- {:.3}, C_d {:.3} +- {:.3}, C_m {:.4} +- {:.4}",
                        l.0, l.1, c.0, c.1, m.0, m.1
                    )
                })
            })
            .collect();
        findings.push(format!(
            "phi* = {phi_star} deg ({source}): {}",
            if parts.is_empty() {
                "-".into()
            } else {
                parts.join("; ")
            }
        ));
    }
    bar.finish_and_clear();
    let mut files = vec![t.write(out, "fig23_averages.csv")?];
    files.push(sidecar(inputs, out, "23", &files, &json!({ "h_r": RIVULET_HEIGHT, "U_mps": SPEED, "transient_s": transient, "average_s": average, "vortex": afv::params_for(35.0) }))?);
    let spread = lift_at_40.iter().copied().fold(f64::NEG_INFINITY, f64::max)
        - lift_at_40.iter().copied().fold(f64::INFINITY, f64::min);
    let metrics = [("lift_spread_40", spread)];
    Ok(FigureOutcome::computed(files, findings).with_metrics(&metrics))
}

/// Beyond the paper: the plain cylinder (h_r = 0), against C_d about 1.2 and St about 0.2.
pub fn plain(inputs: &Inputs, out: &Path) -> Result<FigureOutcome, XtaskError> {
    let run = &fixed_body_runs(inputs)?[FIXED_ANGLES.len()];
    let mut files = vec![history_table(run).write(out, "plain_history.csv")?];
    files.push(sidecar(
        inputs,
        out,
        "plain",
        &files,
        &json!({ "vortex": VortexParams::plain_cylinder(), "U_mps": SPEED, "R_m": RADIUS,
        "drag": run.drag, "lift": run.lift, "lift_rms": run.lift_rms, "strouhal": run.strouhal,
        "diagnostics": run.diagnostics }),
    )?);
    Ok(FigureOutcome::computed(
        files,
        vec![format!(
            "plain cylinder {} (sub-critical experiments: C_d about 1.2, St about 0.2; docs/vortex2d.md)",
            summary(run)
        )],
    ))
}
