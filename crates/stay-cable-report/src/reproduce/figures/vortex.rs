//! The vortex-method figures (17-23) and the plain cylinder: each calls its experiment in
//! `stay_cable::experiments::vortex` and writes the result.

use std::path::Path;

use serde_json::json;
use stay_cable::experiments::vortex::{
    self as experiment, AverageSeries, Averaging, SeriesSource, conformal_map_figure,
    fixed_body_runs, plain_cylinder, rivulet_at, torque_ratio,
};
use stay_cable::grid::stepped;
use stay_cable::{Evidence, FixedBodyRun};

use super::schema::{self, CsvSchema};
use super::{Table, sidecar};
use crate::ReportError;
use crate::reproduce::FigureOutcome;
use crate::reproduce::inputs::Inputs;
use stay_cable_plot::GuideKind;

pub(super) use stay_cable::experiments::vortex::PAPER_WIND_SPEED as SPEED;
/// phi* of the committed default set, degrees.
const DEFAULT_PHI_STAR: f64 = 35.0;

/// (transient, averaging interval) of a fixed-body run in seconds: 1 s of start-up (0.5 s is too
/// short for the plain cylinder at the converged step, docs/vortex2d.md) and `average` s
/// averaged, or 7 s with `--long` (0.05 and 0.1 s with `--quick`).
pub(super) fn run_durations(inputs: &Inputs, average: f64) -> Averaging {
    let (transient, average) = if inputs.quick {
        (0.05, 0.1)
    } else if inputs.long {
        (1.0, 7.0)
    } else {
        (1.0, average)
    };
    Averaging { transient, average }
}

/// The vortex figures' durations: 4 s averaged, about 58 shedding periods at St 0.25 (an average
/// needs at least 50).
fn durations(inputs: &Inputs) -> Averaging {
    run_durations(inputs, 4.0)
}

/// The history of a fixed-body run; `flow_time` = D / U (s) makes time dimensionless.
fn history_table(run: &FixedBodyRun, csv: &CsvSchema, flow_time: f64) -> Table {
    let mut t = Table::of(csv);
    for r in &run.records {
        t.row(&[
            r.time,
            r.time / flow_time,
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

/// The guides of a fixed-body history in t U / D (`flow_time` = D / U): its start-up window and
/// the means of C_l, C_d, C_m with their 95 % intervals.
fn history_guides(run: &FixedBodyRun, csv: &CsvSchema, flow_time: f64) -> Table {
    let mut t = Table::of(csv);
    t.labelled_row(
        &[
            GuideKind::StartUp.name(),
            "",
            "start-up (left out of the averages)",
        ],
        &[0.0, run.average_from / flow_time],
    );
    for (column, m) in [("C_l", run.lift), ("C_d", run.drag), ("C_m", run.moment)] {
        let label = format!("{column}: mean and 95 % interval");
        t.labelled_row(
            &[GuideKind::Mean.name(), column, &label],
            &[m.mean - m.ci95, m.mean + m.ci95],
        );
    }
    t
}

/// D / U of the fixed-body runs, s.
fn flow_time(inputs: &Inputs) -> f64 {
    inputs.scenario.cable().diameter / SPEED
}

/// "m +- ci" with the 95 % interval.
pub(super) fn with_ci(estimate: &stay_cable::vortex2d::MeanEstimate, digits: usize) -> String {
    format!("{:.digits$} +- {:.digits$}", estimate.mean, estimate.ci95)
}

/// The Strouhal number as "centroid +- ci (peak p)", or without the interval when the record
/// holds fewer than three spectral segments.
pub(super) fn strouhal_text(st: Option<stay_cable::vortex2d::StrouhalEstimate>) -> String {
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
pub fn fig17(inputs: &Inputs, out: &Path) -> Result<FigureOutcome, ReportError> {
    let figure = conformal_map_figure(
        &inputs.scenario,
        0.1,
        45f64.to_radians(),
        inputs.pick(720, 90),
    )?;
    let mut contour = Table::of(&schema::FIG17_CONTOUR);
    for z in &figure.contour {
        contour.row(&[z.re, z.im]);
    }
    let mut marks = Table::of(&schema::FIG17_POINTS);
    // the rivulet's crest: the contour's point farthest from the cable's centre
    if let Some(crest) = figure
        .contour
        .iter()
        .max_by(|a, b| a.norm().total_cmp(&b.norm()))
    {
        marks.labelled_row(&["rivulet"], &[crest.re, crest.im]);
    }
    marks.labelled_row(&["pole"], &[figure.map.pole().re, figure.map.pole().im]);
    for z in figure.map.critical_points() {
        marks.labelled_row(&["zero_of_derivative"], &[z.re, z.im]);
    }
    let mut files = vec![contour.write(out)?, marks.write(out)?];
    files.push(sidecar(
        inputs,
        out,
        "17",
        &files,
        &json!({ "R_m": inputs.scenario.cable().radius(), "h_r": 0.1, "phi_deg": 45, "a": 0.25, "b": 0.75 }),
    )?);
    let radii: Vec<String> = figure
        .critical_radii
        .iter()
        .map(|r| format!("{r:.4}"))
        .collect();
    Ok(FigureOutcome::computed(
        files,
        vec![format!(
            "pole at |z| = {:.2} R, zeros of f' at |z| = {} R: inside the circle, as in the paper",
            figure.pole_radius,
            radii.join(", ")
        )],
    ))
}

/// Fig. 19: the heuristic (46)-(47), zeta_- = min(pi/4 + |phi* - phi|, zeta_T), phi* = 35 deg.
pub fn fig19(inputs: &Inputs, out: &Path) -> Result<FigureOutcome, ReportError> {
    let mut t = Table::of(&schema::FIG19_HEURISTIC);
    let rows = experiment::separation_heuristic_table(
        DEFAULT_PHI_STAR,
        &stepped(0.0, 5.0, 21),
        &stepped(60.0, 5.0, 11),
    );
    for row in &rows {
        t.row(row);
    }
    let mut files = vec![t.write(out)?];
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
fn fixed_runs(inputs: &Inputs) -> Result<&'static [FixedBodyRun], ReportError> {
    static RUNS: std::sync::OnceLock<Vec<FixedBodyRun>> = std::sync::OnceLock::new();
    if let Some(runs) = RUNS.get() {
        return Ok(runs);
    }
    let scenario = &inputs.scenario;
    let mut bodies: Vec<_> = FIXED_ANGLES
        .iter()
        .map(|&phi| rivulet_at(scenario, phi))
        .collect();
    bodies.push(plain_cylinder(scenario));
    let computed = fixed_body_runs(scenario, &bodies, SPEED, durations(inputs))?;
    Ok(RUNS.get_or_init(|| computed))
}

/// The fixed rivulet at `FIXED_ANGLES[index]` (h_r = 0.2, phi* = 35 deg): histories and averages.
fn fixed_rivulet(
    inputs: &Inputs,
    out: &Path,
    id: &str,
    (csv, guides): (&CsvSchema, Option<&CsvSchema>),
    index: usize,
) -> Result<FigureOutcome, ReportError> {
    let averaging = durations(inputs);
    let phi_deg = FIXED_ANGLES[index];
    let run = &fixed_runs(inputs)?[index];
    let flow_time = flow_time(inputs);
    let mut files = vec![history_table(run, csv, flow_time).write(out)?];
    if let Some(guides) = guides {
        files.push(history_guides(run, guides, flow_time).write(out)?);
    }
    let vortex = inputs.scenario.vortex();
    let ratio = torque_ratio(run, averaging.transient);
    let findings = vec![
        format!(
            "phi = {phi_deg} deg, h_r = {}, U = {SPEED} m/s: {}",
            vortex.rivulet_height,
            summary(run)
        ),
        format!(
            "rms M_1 / rms M_2 = {:.2} +- {:.2} (95 %, batch means of the ratio estimator)",
            ratio.mean, ratio.ci95
        ),
    ];
    let parameters = json!({ "phi_deg": phi_deg, "h_r": vortex.rivulet_height, "U_mps": SPEED,
        "R_m": inputs.scenario.cable().radius(), "vortex": vortex.params,
        "transient_s": averaging.transient, "average_s": averaging.average,
        "drag": run.drag, "lift": run.lift, "moment": run.moment, "strouhal": run.strouhal });
    files.push(sidecar(inputs, out, id, &files, &parameters)?);
    Ok(
        FigureOutcome::computed(files, findings).with_evidence([Evidence::TorqueRatio {
            m1_over_m2: ratio.mean,
            ci95: ratio.ci95,
        }]),
    )
}

/// Fig. 18: torque components at 40 deg.
pub fn fig18(i: &Inputs, o: &Path) -> Result<FigureOutcome, ReportError> {
    let mut outcome = fixed_rivulet(i, o, "18", (&schema::FIG18_HISTORY, None), 0)?;
    // the start-up, in seconds (Fig. 18's axis), shaded as in Figs 20-22
    let run = &fixed_runs(i)?[0];
    let mut guides = Table::of(&schema::FIG18_GUIDES);
    guides.labelled_row(
        &[
            GuideKind::StartUp.name(),
            "",
            "start-up (left out of the ratio)",
        ],
        &[0.0, run.average_from],
    );
    outcome.files.push(guides.write(o)?);
    Ok(outcome)
}
/// Fig. 20: histories at 40 deg.
pub fn fig20(i: &Inputs, o: &Path) -> Result<FigureOutcome, ReportError> {
    let files = (&schema::FIG20_HISTORY, Some(&schema::FIG20_GUIDES));
    fixed_rivulet(i, o, "20", files, 0)
}
/// Fig. 21: histories at 50 deg.
pub fn fig21(i: &Inputs, o: &Path) -> Result<FigureOutcome, ReportError> {
    let files = (&schema::FIG21_HISTORY, Some(&schema::FIG21_GUIDES));
    fixed_rivulet(i, o, "21", files, 1)
}
/// Fig. 22: histories at 60 deg.
pub fn fig22(i: &Inputs, o: &Path) -> Result<FigureOutcome, ReportError> {
    let files = (&schema::FIG22_HISTORY, Some(&schema::FIG22_GUIDES));
    fixed_rivulet(i, o, "22", files, 2)
}

fn series_text(series: &AverageSeries, source: &str) -> String {
    let parts: Vec<String> = [40.0, 50.0, 60.0]
        .iter()
        .filter_map(|&d| {
            series.at(d).map(|p| {
                let (l, c, m) = (p.lift, p.drag, p.moment);
                format!(
                    "{d}: C_l {:.3} +- {:.3}, C_d {:.3} +- {:.3}, C_m {:.4} +- {:.4}",
                    l.mean, l.ci95, c.mean, c.ci95, m.mean, m.ci95
                )
            })
        })
        .collect();
    format!(
        "phi* = {} deg ({source}): {}",
        series.phi_star_deg,
        if parts.is_empty() {
            "-".into()
        } else {
            parts.join("; ")
        }
    )
}

/// Fig. 23: time averages versus phi for phi* = 30, 35, 40 deg, with their 95 % intervals.
pub fn fig23(inputs: &Inputs, out: &Path) -> Result<FigureOutcome, ReportError> {
    let averaging = durations(inputs);
    // phi* = 35 deg is the committed default set (the same model, 7 s averages with the GCI in
    // their intervals); phi* = 30 and 40 deg are runs of `average` s in 10-degree steps
    let step = if inputs.quick { 20.0 } else { 10.0 };
    let angles = stepped(20.0, step, (80.0_f64 / step).round() as usize + 1);
    let default_table = stay_cable::aero_data::defaults::vortex_default()?;
    let bar =
        indicatif::ProgressBar::new(2).with_message("fixed-rivulet sweeps, phi* = 30, 40 deg");
    bar.set_style(
        indicatif::ProgressStyle::with_template("      {msg} [{bar:40}] {pos}/{len} ({elapsed})")
            .unwrap_or_else(|_| indicatif::ProgressStyle::default_bar()),
    );
    let series = experiment::phi_star_study(
        &inputs.scenario,
        &[30.0, DEFAULT_PHI_STAR, 40.0],
        (&default_table, DEFAULT_PHI_STAR),
        &angles,
        SPEED,
        averaging,
    )?;
    bar.inc(2);
    bar.finish_and_clear();
    let mut t = Table::of(&schema::FIG23_AVERAGES);
    let mut findings = Vec::new();
    for s in &series {
        let source = match s.source {
            SeriesSource::CommittedTable => "committed default set",
            SeriesSource::Run => "run",
        };
        for p in &s.points {
            let (l, d, m) = (p.lift, p.drag, p.moment);
            t.labelled_row(
                &[source],
                &[
                    s.phi_star_deg,
                    p.phi_deg,
                    l.mean,
                    l.ci95,
                    d.mean,
                    d.ci95,
                    m.mean,
                    m.ci95,
                ],
            );
        }
        findings.push(series_text(s, source));
    }
    let mut files = vec![t.write(out)?];
    files.push(sidecar(inputs, out, "23", &files, &json!({ "h_r": inputs.scenario.vortex().rivulet_height, "U_mps": SPEED, "transient_s": averaging.transient, "average_s": averaging.average, "vortex": inputs.scenario.vortex().params }))?);
    let spread = experiment::lift_spread_at(&series, 40.0);
    Ok(
        FigureOutcome::computed(files, findings).with_evidence([Evidence::PhiStarSensitivity {
            lift_spread_at_40: spread,
        }]),
    )
}

/// Beyond the paper: the plain cylinder (h_r = 0), against C_d about 1.2 and St about 0.2.
pub fn plain(inputs: &Inputs, out: &Path) -> Result<FigureOutcome, ReportError> {
    let run = &fixed_runs(inputs)?[FIXED_ANGLES.len()];
    let flow_time = flow_time(inputs);
    let history = history_table(run, &schema::PLAIN_HISTORY, flow_time);
    let mut files = vec![history.write(out)?];
    files.push(history_guides(run, &schema::PLAIN_GUIDES, flow_time).write(out)?);
    files.push(sidecar(
        inputs,
        out,
        "plain",
        &files,
        &json!({ "vortex": inputs.scenario.vortex().params.with_plain_cylinder(), "U_mps": SPEED,
        "R_m": inputs.scenario.cable().radius(),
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
