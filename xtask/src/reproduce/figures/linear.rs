//! The linear-model figures (3-15) and the (U, phi0) stability map.

use std::path::Path;

use aero_data::AeroCoefficients;
use aero_data::roots::RootScanParams;
use cable_linear::{
    CableParams, Deviation, StabilityMap, StabilityProblem, linear_history, stability_boundaries,
    sweep_speed_angle, sweep_speed_radius,
};
use serde_json::json;

use super::{Table, sidecar};
use crate::XtaskError;
use crate::reproduce::FigureOutcome;
use crate::reproduce::inputs::Inputs;

/// The paper's speed range, m/s.
const SPEEDS: (f64, f64) = (9.0, 16.0);

fn linspace(lo: f64, hi: f64, n: usize) -> Vec<f64> {
    (0..n)
        .map(|i| lo + (hi - lo) * i as f64 / (n.max(2) - 1) as f64)
        .collect()
}

/// Fig. 3: the coefficient table in use and its fit with derivatives.
pub fn fig3(inputs: &Inputs, out: &Path) -> Result<FigureOutcome, XtaskError> {
    let (table, fit) = (&inputs.table, &inputs.coefficients);
    let mut points = Table::new(&["alpha_deg", "C_l", "C_d", "C_m"]);
    for i in 0..table.alpha().len() {
        points.row(&[
            table.alpha()[i].to_degrees(),
            table.lift()[i],
            table.drag()[i],
            table.moment()[i],
        ]);
    }
    let (lo, hi) = fit.alpha_range();
    let mut curve = Table::new(&[
        "alpha_deg",
        "C_l",
        "C_d",
        "C_m",
        "dC_l_per_rad",
        "dC_d_per_rad",
        "dC_m_per_rad",
    ]);
    for alpha in linspace(lo, hi, inputs.pick(501, 51)) {
        let s = fit.sample(alpha)?;
        curve.row(&[
            alpha.to_degrees(),
            s.lift.value,
            s.drag.value,
            s.moment.value,
            s.lift.first,
            s.drag.first,
            s.moment.first,
        ]);
    }
    let mut files = vec![
        points.write(out, "fig3_data.csv")?,
        curve.write(out, "fig3_fit.csv")?,
    ];
    let residual =
        &json!({ "C_l": fit.lift.report, "C_d": fit.drag.report, "C_m": fit.moment.report });
    files.push(sidecar(
        inputs,
        out,
        "3",
        &files,
        &json!({ "fit": format!("{:?}", inputs.fit), "residuals": residual }),
    )?);
    Ok(FigureOutcome::computed(
        files,
        vec![format!(
            "{} points from {:.1} to {:.1} deg, fitted by {:?}; rms residuals C_l {:.2e}, C_d {:.2e}, C_m {:.2e}",
            table.alpha().len(),
            lo.to_degrees(),
            hi.to_degrees(),
            inputs.fit,
            fit.lift.report.rms_residual,
            fit.drag.report.rms_residual,
            fit.moment.report.rms_residual
        )],
    ))
}

/// Fig. 4: phi0(U) in use.
pub fn fig4(inputs: &Inputs, out: &Path) -> Result<FigureOutcome, XtaskError> {
    let rule = &inputs.phi0;
    let mut curve = Table::new(&["U_mps", "phi0_deg"]);
    let mut failures = 0;
    for u in linspace(SPEEDS.0, SPEEDS.1, inputs.pick(141, 15)) {
        match rule.rule().phi0(u) {
            Ok(phi0) => curve.row(&[u, phi0.to_degrees()]),
            Err(_) => failures += 1,
        }
    }
    let mut files = vec![curve.write(out, "fig4_phi0.csv")?];
    if let Some(table) = &inputs.phi0_table {
        let mut points = Table::new(&["U_mps", "phi0_deg"]);
        for (u, p) in table.speed().iter().zip(table.phi0()) {
            points.row(&[*u, p.to_degrees()]);
        }
        files.push(points.write(out, "fig4_data.csv")?);
    }
    files.push(sidecar(
        inputs,
        out,
        "4",
        &files,
        &json!({ "speeds_mps": SPEEDS }),
    )?);
    let mut findings = vec![format!("phi0(U): {}", rule.rule().describe())];
    if failures > 0 {
        findings.push(format!(
            "{failures} speeds without a unique equilibrium are left out"
        ));
    }
    Ok(FigureOutcome::computed(files, findings))
}

fn write_map(map: &StabilityMap, out: &Path, name: &str) -> Result<String, XtaskError> {
    let mut t = Table::new(&["U_mps", "R_c_m", "phi0_deg", "Lambda", "delta"]);
    for p in &map.points {
        let op = p.operating_point;
        t.row(&[
            op.wind_speed,
            op.characteristic_radius,
            op.phi0.to_degrees(),
            p.stability_index,
            p.mode_character,
        ]);
    }
    t.write(out, name)
}

/// The maximal runs of grid speeds where the equilibrium rule gave an angle.
fn valid_ranges(map: &StabilityMap) -> Vec<(f64, f64)> {
    let mut ranges: Vec<(f64, f64)> = Vec::new();
    let mut open = false;
    for (i, &u) in map.speeds.iter().enumerate() {
        let valid = !map.at(i, 0).operating_point.phi0.is_nan();
        if valid && open {
            if let Some(last) = ranges.last_mut() {
                last.1 = u;
            }
        } else if valid {
            ranges.push((u, u));
        }
        open = valid;
    }
    ranges
}

fn intervals_text(intervals: &[(f64, f64)]) -> String {
    if intervals.is_empty() {
        return "no speed in 9-16 m/s".into();
    }
    intervals
        .iter()
        .map(|(a, b)| format!("{a:.3}-{b:.3} m/s"))
        .collect::<Vec<_>>()
        .join(", ")
}

/// The (U, R_c) sweep behind Figs 5, 6, 14 and 15, with boundaries at a few radii.
fn speed_radius(
    inputs: &Inputs,
    out: &Path,
    id: &str,
    params: CableParams,
    max_radius: f64,
) -> Result<FigureOutcome, XtaskError> {
    let coefficients = &inputs.coefficients;
    let rule = &inputs.phi0;
    let problem = StabilityProblem::new(params, coefficients);
    let speeds = linspace(SPEEDS.0, SPEEDS.1, inputs.pick(281, 15));
    let radii = linspace(0.0, max_radius, inputs.pick(49, 4));
    let map = sweep_speed_radius(&problem, rule.rule(), &speeds, &radii)?;
    let mut files = vec![write_map(&map, out, &format!("fig{id}_map.csv"))?];
    let scan = RootScanParams {
        samples: inputs.pick(280, 14),
        ..RootScanParams::default()
    };
    let mut findings = Vec::new();
    let ranges = valid_ranges(&map);
    if !map.skipped.is_empty() {
        findings.push(format!(
            "no rivulet equilibrium at {} of {} grid speeds; phi0 exists on {}",
            map.skipped.len(),
            map.speeds.len(),
            intervals_text(&ranges)
        ));
    }
    let mut metrics = std::collections::BTreeMap::new();
    let mut boundaries = Vec::new();
    for rc in [0.0, 0.5 * max_radius, max_radius] {
        let mut stable = Vec::new();
        for &range in ranges.iter().filter(|r| r.1 > r.0) {
            let b = stability_boundaries(&problem, rule.rule(), rc, range, scan)?;
            boundaries.push(json!({ "R_c_m": rc, "range_mps": range, "boundaries_mps": b.boundaries, "stable_mps": b.stable }));
            stable.extend(b.stable);
        }
        let length: f64 = stable.iter().map(|(a, b)| b - a).sum();
        let widest = stable
            .iter()
            .copied()
            .max_by(|x, y| (x.1 - x.0).total_cmp(&(y.1 - y.0)));
        if rc == 0.0 {
            metrics.insert("stable_length_rc0".into(), length);
            if let Some((a, b)) = widest {
                metrics.insert("widest_from_rc0".into(), a);
                metrics.insert("widest_to_rc0".into(), b);
            }
        } else if rc >= max_radius {
            metrics.insert("stable_length_rcmax".into(), length);
        }
        findings.push(format!(
            "R_c = {rc:.4} m: stable for {}",
            intervals_text(&stable)
        ));
    }
    let analysed: Vec<_> = map
        .points
        .iter()
        .filter(|p| !p.stability_index.is_nan())
        .collect();
    let unstable: Vec<_> = analysed
        .iter()
        .filter(|p| p.stability_index > 0.0)
        .collect();
    if !unstable.is_empty() {
        let rivulet = unstable.iter().filter(|p| p.mode_character > 0.9).count();
        metrics.insert(
            "rivulet_fraction".into(),
            rivulet as f64 / unstable.len() as f64,
        );
        findings.push(format!(
            "{} of {} analysed grid points unstable; delta > 0.9 at {:.1} % of them",
            unstable.len(),
            analysed.len(),
            100.0 * rivulet as f64 / unstable.len() as f64
        ));
    }
    let parameters = json!({ "cable": params, "speeds_mps": [SPEEDS.0, SPEEDS.1, speeds.len()],
        "radii_m": [0.0, max_radius, radii.len()], "boundaries": boundaries, "skipped_speeds": map.skipped });
    files.push(sidecar(inputs, out, id, &files, &parameters)?);
    Ok(FigureOutcome {
        metrics,
        ..FigureOutcome::computed(files, findings)
    })
}

/// Fig. 5: stability range, light damping.
pub fn fig5(inputs: &Inputs, out: &Path) -> Result<FigureOutcome, XtaskError> {
    speed_radius(inputs, out, "5", CableParams::light(), 0.012)
}

/// Fig. 6: Lambda and delta contours, light damping (the same sweep as Fig. 5).
pub fn fig6(inputs: &Inputs, out: &Path) -> Result<FigureOutcome, XtaskError> {
    speed_radius(inputs, out, "6", CableParams::light(), 0.012)
}

/// Fig. 14: stability range, heavy damping; the paper's R_c range is not stated, we use 0-0.03 m.
pub fn fig14(inputs: &Inputs, out: &Path) -> Result<FigureOutcome, XtaskError> {
    speed_radius(inputs, out, "14", CableParams::heavy(), 0.03)
}

/// Fig. 15: Lambda and delta contours, heavy damping.
pub fn fig15(inputs: &Inputs, out: &Path) -> Result<FigureOutcome, XtaskError> {
    speed_radius(inputs, out, "15", CableParams::heavy(), 0.03)
}

/// Fig. 7: the two narrow speed ranges where the paper finds Lambda > 0 with delta < 0.9.
pub fn fig7(inputs: &Inputs, out: &Path) -> Result<FigureOutcome, XtaskError> {
    let coefficients = &inputs.coefficients;
    let rule = &inputs.phi0;
    let problem = StabilityProblem::new(CableParams::light(), coefficients);
    let mut files = Vec::new();
    let mut findings = Vec::new();
    let mut flagged_total = 0.0;
    for (name, lo, hi) in [("a", 9.2, 9.3), ("b", 12.55, 12.70)] {
        let speeds = linspace(lo, hi, inputs.pick(201, 11));
        let radii = linspace(0.0, 0.012, inputs.pick(25, 3));
        let map = match sweep_speed_radius(&problem, rule.rule(), &speeds, &radii) {
            Ok(map) => map,
            Err(e) => {
                return Ok(FigureOutcome::not_computed(format!(
                    "the sweep failed: {e}"
                )));
            }
        };
        files.push(write_map(&map, out, &format!("fig7{name}_map.csv"))?);
        let flagged: Vec<f64> = (0..speeds.len())
            .filter(|&i| {
                let p = map.at(i, 0);
                p.stability_index > 0.0 && p.mode_character < 0.9
            })
            .map(|i| speeds[i])
            .collect();
        flagged_total += flagged.len() as f64;
        findings.push(match (flagged.first(), flagged.last()) {
            (Some(a), Some(b)) => format!("{lo}-{hi} m/s, R_c = 0: Lambda > 0 with delta < 0.9 for U in {a:.4}-{b:.4} m/s ({} grid points)", flagged.len()),
            _ => format!("{lo}-{hi} m/s, R_c = 0: no point with Lambda > 0 and delta < 0.9"),
        });
    }
    files.push(sidecar(
        inputs,
        out,
        "7",
        &files,
        &json!({ "cable": CableParams::light() }),
    )?);
    let metrics = [("flagged", flagged_total)];
    Ok(FigureOutcome::computed(files, findings).with_metrics(&metrics))
}

/// A linear history of Figs 8-13 (light damping).
fn history(
    inputs: &Inputs,
    out: &Path,
    id: &str,
    u: f64,
    rc: f64,
    initial: Deviation,
) -> Result<FigureOutcome, XtaskError> {
    let coefficients = &inputs.coefficients;
    let rule = &inputs.phi0;
    let params = CableParams::light();
    let problem = StabilityProblem::new(params, coefficients);
    let analysis = match problem.analyse_with(rule.rule(), u, rc) {
        Ok(a) => a,
        Err(e) => {
            return Ok(FigureOutcome::not_computed(format!(
                "no analysis at U = {u} m/s: {e}"
            )));
        }
    };
    let (duration, step) = if inputs.quick {
        (20.0, 0.05)
    } else {
        (100.0, 0.02)
    };
    let h = linear_history(&analysis, params.diameter, initial, duration, step)?;
    let mut t = Table::new(&[
        "time_s",
        "X_minus_X0_m",
        "Y_minus_Y0_m",
        "phi_minus_phi0_rad",
    ]);
    for (time, s) in h.time.iter().zip(&h.states) {
        t.row(&[*time, s.x, s.y, s.phi]);
    }
    let mut files = vec![t.write(out, &format!("fig{id}_history.csv"))?];
    let tail = h.states.len() - h.states.len() / 10;
    let peak = |f: fn(&Deviation) -> f64, range: std::ops::Range<usize>| {
        h.states[range]
            .iter()
            .map(|s| f(s).abs())
            .fold(0.0, f64::max)
    };
    let n = h.states.len();
    let findings = vec![
        format!(
            "phi0 = {:.3} deg, Lambda = {:+.4e} ({:+.4e} 1/s), delta = {:.3}: {}",
            analysis.system.operating_point.phi0.to_degrees(),
            analysis.stability_index(),
            analysis.stability_index() * params.omega(),
            analysis.mode_character(),
            if analysis.modes.is_stable() {
                "stable"
            } else {
                "unstable"
            }
        ),
        format!(
            "max abs(Y - Y0) {:.3e} m in the first tenth, {:.3e} m in the last tenth of {duration} s; max abs(phi - phi0) {:.3e} -> {:.3e} rad",
            peak(|s| s.y, 0..n / 10),
            peak(|s| s.y, tail..n),
            peak(|s| s.phi, 0..n / 10),
            peak(|s| s.phi, tail..n)
        ),
    ];
    let parameters = json!({ "cable": params, "U_mps": u, "R_c_m": rc, "initial": initial,
        "duration_s": duration, "step_s": step, "eigenvalues": analysis.modes.eigenvalues,
        "delta": analysis.modes.delta });
    files.push(sidecar(inputs, out, id, &files, &parameters)?);
    let leading = analysis.modes.eigenvalues[0];
    let oscillatory = if leading.im.abs() > 1e-9 { 1.0 } else { 0.0 };
    let metrics = [
        ("lambda", analysis.stability_index()),
        ("delta", analysis.mode_character()),
        ("oscillatory", oscillatory),
    ];
    Ok(FigureOutcome::computed(files, findings).with_metrics(&metrics))
}

const PHI_ONLY: Deviation = Deviation {
    x: 0.0,
    y: 0.0,
    phi: 0.1,
    x_rate: 0.0,
    y_rate: 0.0,
    phi_rate: 0.0,
};
/// The captions of Figs 11-13 give X - X0 = 0.0072 m, Y - Y0 = 0.009 m (the text says 0, 0).
const CAPTION_11_13: Deviation = Deviation {
    x: 0.0072,
    y: 0.009,
    ..PHI_ONLY
};

/// Fig. 8.
pub fn fig8(i: &Inputs, o: &Path) -> Result<FigureOutcome, XtaskError> {
    history(i, o, "8", 9.254, 0.0, PHI_ONLY)
}
/// Fig. 9.
pub fn fig9(i: &Inputs, o: &Path) -> Result<FigureOutcome, XtaskError> {
    history(i, o, "9", 12.605, 0.0, PHI_ONLY)
}
/// Fig. 10.
pub fn fig10(i: &Inputs, o: &Path) -> Result<FigureOutcome, XtaskError> {
    history(
        i,
        o,
        "10",
        12.68,
        0.0,
        Deviation {
            x: 0.009,
            y: 0.009,
            ..PHI_ONLY
        },
    )
}
/// Fig. 11.
pub fn fig11(i: &Inputs, o: &Path) -> Result<FigureOutcome, XtaskError> {
    history(i, o, "11", 10.5, 0.0, CAPTION_11_13)
}
/// Fig. 12.
pub fn fig12(i: &Inputs, o: &Path) -> Result<FigureOutcome, XtaskError> {
    history(i, o, "12", 10.5, 0.005, CAPTION_11_13)
}
/// Fig. 13.
pub fn fig13(i: &Inputs, o: &Path) -> Result<FigureOutcome, XtaskError> {
    history(i, o, "13", 10.5, 0.01, CAPTION_11_13)
}

/// Beyond the paper: Lambda and delta over (U, phi0), which needs no phi0(U); the curve in use is
/// written beside it for overlaying.
pub fn map(inputs: &Inputs, out: &Path) -> Result<FigureOutcome, XtaskError> {
    let coefficients = &inputs.coefficients;
    let problem = StabilityProblem::new(CableParams::light(), coefficients);
    let (lo, hi) = coefficients.alpha_range();
    let speeds = linspace(SPEEDS.0, SPEEDS.1, inputs.pick(141, 8));
    let angles = linspace(
        lo.max(0.0),
        hi.min(std::f64::consts::PI),
        inputs.pick(181, 10),
    );
    let mut files = Vec::new();
    let mut findings = Vec::new();
    for rc in [0.0, 0.01] {
        let m = sweep_speed_angle(&problem, rc, &speeds, &angles)?;
        let stable = m.points.iter().filter(|p| p.stability_index < 0.0).count();
        findings.push(format!(
            "R_c = {rc} m: {stable} of {} (U, phi0) points stable",
            m.points.len()
        ));
        files.push(write_map(
            &m,
            out,
            &format!("map_rc{}mm.csv", (rc * 1000.0).round()),
        )?);
    }
    files.push(sidecar(
        inputs,
        out,
        "map",
        &files,
        &json!({ "cable": CableParams::light() }),
    )?);
    Ok(FigureOutcome::computed(files, findings))
}
