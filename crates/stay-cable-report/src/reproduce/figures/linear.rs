//! The linear-model figures (3-15) and the (U, phi0) stability map: each calls its experiment in
//! `stay_cable::experiments::linear` and writes the result.

use std::path::Path;
use std::sync::OnceLock;

use serde_json::json;
use stay_cable::aero_data::roots::RootScanParams;
use stay_cable::cable_linear::{PointResult, StabilityMap};
use stay_cable::experiments::linear::{
    self as experiment, RIVULET_MODE_CHARACTER, RadiusBoundaries, SpeedRadiusStudy,
};
use stay_cable::experiments::mode_swap::{DELTA_JUMP, JumpSummary, delta_jumps};
use stay_cable::grid::{MAP_SPEED_RANGE as SPEEDS, PAPER_SPEED_RANGE, linspace};
use stay_cable::{AeroCoefficients, Evidence};

use super::schema::{self, CsvSchema};
use super::{Table, sidecar, speed_ranges_text};
use crate::ReportError;
use crate::reproduce::FigureOutcome;
use crate::reproduce::inputs::{Inputs, fit_in_words};
use stay_cable_plot::GuideKind;

/// What an empty list of speed ranges says.
const NO_SPEED: &str = "no speed in 6-18 m/s";

/// Fig. 3: the coefficient table in use and its fit with derivatives.
pub fn fig3(inputs: &Inputs, out: &Path) -> Result<FigureOutcome, ReportError> {
    let set = inputs.scenario.coefficient_set();
    let (table, fit) = (set.table(), set.fitted_curves());
    let mut points = Table::of(&schema::FIG3_DATA);
    // each value's 95 % half-width (NaN where the table has no intervals: nothing is drawn)
    let half_width = |pick: fn(&stay_cable::aero_data::CoefficientIntervals) -> &Vec<f64>, i| {
        table.intervals().map_or(f64::NAN, |ci| pick(ci)[i])
    };
    for i in 0..table.alpha().len() {
        points.row(&[
            table.alpha()[i].to_degrees(),
            table.lift()[i],
            table.drag()[i],
            table.moment()[i],
            half_width(|c| &c.lift, i),
            half_width(|c| &c.drag, i),
            half_width(|c| &c.moment, i),
        ]);
    }
    let (lo, hi) = fit.alpha_range();
    let mut curve = Table::of(&schema::FIG3_FIT);
    let alphas = linspace(lo, hi, inputs.pick(501, 51));
    for (alpha, s) in experiment::coefficient_curve(&inputs.scenario, &alphas)? {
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
    let mut files = vec![points.write(out)?, curve.write(out)?];
    let residual =
        &json!({ "C_l": fit.lift.report, "C_d": fit.drag.report, "C_m": fit.moment.report });
    files.push(sidecar(
        inputs,
        out,
        "3",
        &files,
        &json!({ "fit": inputs.fit(), "residuals": residual }),
    )?);
    let mut findings = vec![format!(
        "{} points from {:.1} to {:.1} deg, fitted by {}; rms residuals C_l {:.2e}, C_d {:.2e}, C_m {:.2e}",
        table.alpha().len(),
        lo.to_degrees(),
        hi.to_degrees(),
        fit_in_words(&inputs.fit()),
        fit.lift.report.rms_residual,
        fit.drag.report.rms_residual,
        fit.moment.report.rms_residual
    )];
    let selection: Vec<String> = [
        ("C_l", &fit.lift.report),
        ("C_d", &fit.drag.report),
        ("C_m", &fit.moment.report),
    ]
    .iter()
    .filter_map(|(name, r)| {
        let lambda = r
            .lambda
            .map_or(String::new(), |l| format!(", lambda {l:.3e}"));
        let p = r.effective_parameters?;
        Some(match r.chi2_per_dof {
            Some(chi2) => format!(
                "{name}: chi^2/dof {chi2:.3} against the intervals, {p:.1} effective parameters{lambda}"
            ),
            None => format!(
                "{name}: interpolates ({p:.1} effective parameters of {} points: no degree of freedom left for chi^2){lambda}",
                r.points
            ),
        })
    })
    .collect();
    if table.intervals().is_none() {
        findings.push("the table has no intervals: no chi^2 against them".into());
    } else if !selection.is_empty() {
        findings.push(selection.join("; "));
    }
    Ok(FigureOutcome::computed(files, findings))
}

/// Fig. 4: phi0(U) in use.
pub fn fig4(inputs: &Inputs, out: &Path) -> Result<FigureOutcome, ReportError> {
    let mut curve = Table::of(&schema::FIG4_PHI0);
    let speeds = linspace(SPEEDS.0, SPEEDS.1, inputs.pick(241, 25));
    let points = experiment::phi0_curve(&inputs.scenario, &speeds);
    // every speed of the scan, NaN where there is no unique equilibrium: the plot's axis then
    // spans the scan and shows where the curve is missing
    for (u, phi0) in &points {
        curve.row(&[*u, phi0.map_or(f64::NAN, f64::to_degrees)]);
    }
    let failures = points.iter().filter(|(_, p)| p.is_none()).count();
    let mut files = vec![curve.write(out)?];
    if let Some(table) = &inputs.phi0_table {
        let mut points = Table::of(&schema::FIG4_DATA);
        for (u, p) in table.speed().iter().zip(table.phi0()) {
            points.row(&[*u, p.to_degrees()]);
        }
        files.push(points.write(out)?);
    }
    files.push(sidecar(
        inputs,
        out,
        "4",
        &files,
        &json!({ "speeds_mps": SPEEDS }),
    )?);
    let mut findings = vec![format!("phi0(U): {}", inputs.phi0_text())];
    if failures > 0 {
        findings.push(format!(
            "{failures} speeds without a unique equilibrium are written as NaN (no curve there)"
        ));
    }
    Ok(FigureOutcome::computed(files, findings))
}

fn write_map(map: &StabilityMap, out: &Path, csv: &CsvSchema) -> Result<String, ReportError> {
    let mut t = Table::of(csv);
    for p in &map.points {
        // a point without an equilibrium is written as NaN: the maps show where none exists
        let value = |f: fn(&PointResult) -> f64| p.result.as_ref().map_or(f64::NAN, f);
        t.row(&[
            p.wind_speed,
            p.characteristic_radius * 1e3,
            value(|r| r.phi0).to_degrees(),
            value(|r| r.stability_index),
            value(|r| r.mode_character),
            value(|r| r.runner_up.stability_index),
            value(|r| r.runner_up.mode_character),
        ]);
    }
    t.write(out)
}

/// The jumps of delta on a map in words: how many, and how many are swaps of two nearly equal
/// modes.
fn delta_jumps_text(map: &StabilityMap) -> String {
    let jumps = delta_jumps(map);
    let summary = JumpSummary::of(map, &jumps);
    let mut words = format!(
        "delta jumps by more than {DELTA_JUMP} between neighbouring grid points at {} places",
        summary.jumps
    );
    if let (Some(largest), Some(median)) =
        (summary.largest_gap_at_swaps, summary.median_gap_at_swaps)
    {
        words.push_str(&format!(
            "; at {} of them the leading mode swaps with the runner-up, whose real part is within {largest:.1e} of Lambda (median {median:.1e}; |Lambda| reaches {:.1e}): a step of delta on the map marks which of two nearly equal modes leads, not a change of one mode (Lambda_runner_up and delta_runner_up in the CSV)",
            summary.swaps, summary.largest_lambda
        ));
    }
    if summary.jumps > summary.swaps {
        words.push_str(&format!(
            "; {} jumps are not swaps (one mode's make-up changes)",
            summary.jumps - summary.swaps
        ));
    }
    words
}

fn boundaries_json(b: &RadiusBoundaries) -> Vec<serde_json::Value> {
    b.ranges
        .iter()
        .map(|r| {
            json!({ "R_c_m": b.characteristic_radius, "range_mps": r.range,
            "boundaries_mps": r.intervals.boundaries, "stable_mps": r.intervals.stable })
        })
        .collect()
}

/// The damping of a (U, R_c) study.
#[derive(Clone, Copy)]
enum Damping {
    /// Figs 5-6.
    Light,
    /// Figs 14-15.
    Heavy,
}

/// The (U, R_c) study of `damping`, computed once per process: Figs 5 and 6 (14 and 15) show
/// the same sweep.
fn study(inputs: &Inputs, damping: Damping) -> Result<&'static SpeedRadiusStudy, ReportError> {
    static LIGHT: OnceLock<SpeedRadiusStudy> = OnceLock::new();
    static HEAVY: OnceLock<SpeedRadiusStudy> = OnceLock::new();
    let (cell, max_radius) = match damping {
        Damping::Light => (&LIGHT, LIGHT_MAX_RADIUS),
        Damping::Heavy => (&HEAVY, HEAVY_MAX_RADIUS),
    };
    if let Some(done) = cell.get() {
        return Ok(done);
    }
    let scenario = match damping {
        Damping::Light => inputs.scenario.clone(),
        Damping::Heavy => inputs.heavy()?,
    };
    let speeds = linspace(SPEEDS.0, SPEEDS.1, inputs.pick(481, 25));
    let radii = linspace(0.0, max_radius, inputs.pick(49, 4));
    let boundary_radii = linspace(0.0, max_radius, 3);
    let scan = RootScanParams {
        samples: inputs.pick(480, 24),
        ..RootScanParams::default()
    };
    let computed =
        experiment::speed_radius_study(&scenario, &speeds, &radii, &boundary_radii, scan)?;
    Ok(cell.get_or_init(|| computed))
}

/// Lambda and delta against U at R_c = 0, half the largest and the largest radius of the
/// sweep, and how far R_c moves Lambda in words.
fn radius_cuts(
    study: &SpeedRadiusStudy,
    out: &Path,
    csv: &CsvSchema,
) -> Result<(String, String), ReportError> {
    let map = &study.map;
    let last = map.second.len() - 1;
    let mut t = Table::of(csv);
    for j in [0, last / 2, last] {
        for i in 0..map.speeds.len() {
            let r = map.at(i, j).result;
            let at_zero = map.at(i, 0).result;
            t.row(&[
                map.speeds[i],
                map.second[j] * 1e3,
                r.map_or(f64::NAN, |r| r.stability_index),
                r.map_or(f64::NAN, |r| r.mode_character),
                match (r, at_zero) {
                    (Some(r), Some(z)) => r.stability_index - z.stability_index,
                    _ => f64::NAN,
                },
            ]);
        }
    }
    // the largest change of Lambda from R_c = 0 to the largest R_c, against its largest size
    let (mut change, mut size) = (0.0f64, 0.0f64);
    for i in 0..map.speeds.len() {
        if let (Some(a), Some(b)) = (map.at(i, 0).result, map.at(i, last).result) {
            change = change.max((b.stability_index - a.stability_index).abs());
            size = size.max(a.stability_index.abs());
        }
    }
    let words = format!(
        "R_c from 0 to {:.0} mm changes Lambda by at most {change:.2e} ({:.1} % of its largest magnitude, {size:.2e}): invisible on the map; {} plots Lambda(U) at three radii",
        map.second[last] * 1e3,
        100.0 * change / size.max(f64::MIN_POSITIVE),
        csv.file
    );
    Ok((t.write(out)?, words))
}

/// Figs 5, 6, 14 and 15: the (U, R_c) study of `damping` with boundaries at a few radii and,
/// with `cuts`, Lambda and delta at three radii (Figs 5, 14); the claims are judged on the
/// paper's 9-16 m/s, the maps show 6-18 m/s.
fn speed_radius(
    inputs: &Inputs,
    out: &Path,
    id: &str,
    (csv, cuts): (&CsvSchema, Option<&CsvSchema>),
    damping: Damping,
) -> Result<FigureOutcome, ReportError> {
    let study = study(inputs, damping)?;
    let scenario = match damping {
        Damping::Light => inputs.scenario.clone(),
        Damping::Heavy => inputs.heavy()?,
    };
    let max_radius = match damping {
        Damping::Light => LIGHT_MAX_RADIUS,
        Damping::Heavy => HEAVY_MAX_RADIUS,
    };
    let speeds = &study.map.speeds;
    let radii = &study.map.second;
    let map = &study.map;
    let mut files = vec![write_map(map, out, csv)?];
    let mut findings = Vec::new();
    match cuts {
        Some(cuts) => {
            let (file, words) = radius_cuts(study, out, cuts)?;
            files.push(file);
            findings.push(words);
        }
        // the figures that show delta say what its steps are
        None => findings.push(delta_jumps_text(map)),
    }
    if !map.skipped.is_empty() {
        findings.push(format!(
            "no rivulet equilibrium at {} of {} grid speeds; phi0 exists on {}",
            map.skipped.len(),
            map.speeds.len(),
            speed_ranges_text(&study.equilibrium_ranges, NO_SPEED)
        ));
    }
    for b in &study.boundaries {
        findings.push(format!(
            "R_c = {:.1} mm: stable for {}",
            b.characteristic_radius * 1e3,
            speed_ranges_text(&b.stable(), NO_SPEED)
        ));
    }
    let boundaries: Vec<_> = study.boundaries.iter().flat_map(boundaries_json).collect();
    let parameters = json!({ "cable": scenario.cable(), "speeds_mps": [SPEEDS.0, SPEEDS.1, speeds.len()],
        "radii_m": [0.0, max_radius, radii.len()], "boundaries": boundaries, "skipped_speeds": map.skipped });
    files.push(sidecar(inputs, out, id, &files, &parameters)?);
    let paper = study.within(PAPER_SPEED_RANGE);
    let (lo, hi) = PAPER_SPEED_RANGE;
    if let Some(zero) = paper.boundaries.first() {
        findings.push(format!(
            "on the paper's {lo}-{hi} m/s, where the claims are judged: R_c = 0 stable for {}",
            speed_ranges_text(&zero.stable(), "no speed")
        ));
    }
    if let Some(fraction) = paper.rivulet_mode_fraction() {
        findings.push(format!(
            "on {lo}-{hi} m/s: {} of {} analysed grid points unstable; delta > 0.9 at {:.1} % of them",
            paper.unstable_points(),
            paper.analysed_points(),
            100.0 * fraction
        ));
    }
    // the paper's statement covers its figures' range; the whole map is given beside it
    if let Some(fraction) = study.rivulet_mode_fraction() {
        findings.push(format!(
            "on the whole {}-{} m/s: {} of {} analysed grid points unstable; delta > 0.9 at {:.1} % of them",
            SPEEDS.0,
            SPEEDS.1,
            study.unstable_points(),
            study.analysed_points(),
            100.0 * fraction
        ));
    }
    Ok(FigureOutcome::computed(files, findings).with_evidence(Evidence::of_speed_radius(&paper)))
}

/// The largest R_c of the light-damping sweeps (the paper's Figs 5-6), m.
const LIGHT_MAX_RADIUS: f64 = 0.012;
/// The largest R_c of the heavy-damping sweeps: the paper's range is not stated, we use 0.03 m.
const HEAVY_MAX_RADIUS: f64 = 0.03;

/// Fig. 5: stability range, light damping.
pub fn fig5(inputs: &Inputs, out: &Path) -> Result<FigureOutcome, ReportError> {
    speed_radius(
        inputs,
        out,
        "5",
        (&schema::FIG5_MAP, Some(&schema::FIG5_CUTS)),
        Damping::Light,
    )
}

/// Fig. 6: Lambda and delta contours, light damping (the same sweep as Fig. 5).
pub fn fig6(inputs: &Inputs, out: &Path) -> Result<FigureOutcome, ReportError> {
    speed_radius(inputs, out, "6", (&schema::FIG6_MAP, None), Damping::Light)
}

/// Fig. 14: stability range, heavy damping.
pub fn fig14(inputs: &Inputs, out: &Path) -> Result<FigureOutcome, ReportError> {
    speed_radius(
        inputs,
        out,
        "14",
        (&schema::FIG14_MAP, Some(&schema::FIG14_CUTS)),
        Damping::Heavy,
    )
}

/// Fig. 15: Lambda and delta contours, heavy damping.
pub fn fig15(inputs: &Inputs, out: &Path) -> Result<FigureOutcome, ReportError> {
    speed_radius(
        inputs,
        out,
        "15",
        (&schema::FIG15_MAP, None),
        Damping::Heavy,
    )
}

/// Fig. 7: the two narrow speed ranges where the paper finds Lambda > 0 with delta < 0.9.
pub fn fig7(inputs: &Inputs, out: &Path) -> Result<FigureOutcome, ReportError> {
    let mut files = Vec::new();
    let mut findings = Vec::new();
    let mut flagged_total = 0;
    for (csv, lo, hi) in [
        (&schema::FIG7A_MAP, 9.2, 9.3),
        (&schema::FIG7B_MAP, 12.55, 12.70),
    ] {
        let speeds = linspace(lo, hi, inputs.pick(201, 11));
        // R_c changes nothing visible here (the cuts of Fig. 5): three radii, one line each
        let radii = linspace(0.0, LIGHT_MAX_RADIUS, 3);
        let range = match experiment::narrow_range(&inputs.scenario, &speeds, &radii) {
            Ok(range) => range,
            Err(e) => {
                return Ok(FigureOutcome::not_computed(format!(
                    "the sweep failed: {e}"
                )));
            }
        };
        files.push(write_map(&range.map, out, csv)?);
        let flagged = &range.cable_mode_speeds;
        flagged_total += flagged.len();
        findings.push(match (flagged.first(), flagged.last()) {
            (Some(a), Some(b)) => format!("{lo}-{hi} m/s, R_c = 0: Lambda > 0 with delta < 0.9 for U in {a:.4}-{b:.4} m/s ({} grid points)", flagged.len()),
            _ => format!("{lo}-{hi} m/s, R_c = 0: no point with Lambda > 0 and delta < 0.9"),
        });
    }
    // the thresholds the panels are read against, always on their axes
    for (schema, label, level) in [
        (
            &schema::FIG7_LAMBDA_GUIDES,
            "Lambda = 0: stability boundary",
            0.0,
        ),
        (
            &schema::FIG7_DELTA_GUIDES,
            "delta = 0.9: rivulet mode above; cable mode below",
            RIVULET_MODE_CHARACTER,
        ),
    ] {
        let mut t = Table::of(schema);
        t.labelled_row(&[GuideKind::Threshold.name(), "", label], &[level, level]);
        files.push(t.write(out)?);
    }
    // the claim covers the whole unstable region: its bands are sought over the map's speeds
    let speeds = linspace(SPEEDS.0, SPEEDS.1, inputs.pick(4801, 241));
    let bands = match experiment::cable_mode_bands(&inputs.scenario, &speeds, 0.0) {
        Ok(bands) => bands,
        Err(e) => {
            return Ok(FigureOutcome::not_computed(format!(
                "the search for cable-mode bands failed: {e}"
            )));
        }
    };
    let listed: Vec<String> = bands
        .bands
        .iter()
        .map(|(a, b)| format!("{a:.4}-{b:.4}"))
        .collect();
    findings.push(format!(
        "over {}-{} m/s at R_c = 0 (step {:.4} m/s), Lambda > 0 with delta < 0.9 in {} band(s){}{}",
        SPEEDS.0,
        SPEEDS.1,
        bands.step,
        bands.bands.len(),
        if listed.is_empty() { "" } else { ": " },
        listed.join(", ")
    ));
    files.push(sidecar(
        inputs,
        out,
        "7",
        &files,
        &json!({ "cable": inputs.scenario.cable(), "cable_mode_bands_mps": bands.bands,
            "band_search_step_mps": bands.step, "cable_mode_points_in_paper_ranges": flagged_total }),
    )?);
    Ok(FigureOutcome::computed(files, findings)
        .with_evidence([Evidence::of_cable_mode_bands(&bands)]))
}

/// Beyond the paper: Lambda and delta over (U, phi0), which needs no phi0(U); the curve in use is
/// written beside it for overlaying.
pub fn map(inputs: &Inputs, out: &Path) -> Result<FigureOutcome, ReportError> {
    let scenario = &inputs.scenario;
    let (lo, hi) = experiment::equilibrium_bracket(scenario);
    let speeds = linspace(SPEEDS.0, SPEEDS.1, inputs.pick(241, 13));
    let angles = linspace(lo, hi, inputs.pick(181, 10));
    let mut files = Vec::new();
    let mut findings = Vec::new();
    for (rc, csv) in [(0.0, &schema::MAP_RC0), (0.01, &schema::MAP_RC10)] {
        let m = experiment::speed_angle_map(scenario, rc, &speeds, &angles)?;
        let stable = m.points.iter().filter(|p| p.is_stable()).count();
        findings.push(format!(
            "R_c = {:.0} mm: {stable} of {} (U, phi0) points stable",
            rc * 1e3,
            m.points.len()
        ));
        files.push(write_map(&m, out, csv)?);
    }
    files.push(sidecar(
        inputs,
        out,
        "map",
        &files,
        &json!({ "cable": scenario.cable() }),
    )?);
    Ok(FigureOutcome::computed(files, findings))
}
