//! The `limit` figure: the quasi-steady limit-cycle branch against U for light and heavy damping
//! and two characteristic radii, drawn as a bifurcation diagram
//! (`stay_cable::experiments::bifurcation`).

use std::path::Path;

use serde_json::json;
use stay_cable::experiments::bifurcation::{
    BranchCase, BranchParams, CaseBranch, CycleOutcome, limit_cycle_branch,
};
use stay_cable::grid::stepped;

use super::plots::lines;
use super::schema as s;
use super::{Table, sidecar};
use crate::ReportError;
use crate::reproduce::FigureOutcome;
use crate::reproduce::inputs::Inputs;
use stay_cable_plot::{CsvSchema, GuideKind, Spec};

/// The characteristic radii of the study, m: 0 and the largest of the paper's light-damping
/// sweep (Figs 5-6).
const RADII: [f64; 2] = [0.0, 0.012];

/// One bifurcation diagram of one damping, a series per R_c: the stable and unstable cycles'
/// amplitude, and the equilibrium (amplitude 0) where the linear model finds it stable and where
/// unstable, so that the linear stability boundary is where one line ends and the other starts.
/// The boundary is also drawn, from the guides file `guides`, where Lambda changes sign at R_c = 0.
const fn diagram(
    (rows_where, guides): (&'static [(&'static str, &'static str)], CsvSchema),
    stem: &'static str,
    ys: &'static [&'static str],
) -> Spec {
    lines(s::LIMIT_BRANCH, "U_mps", ys, stem)
        .grouped_by("R_c_mm")
        .where_rows(rows_where)
        .with_guides(guides)
}

const LIGHT: (&[(&str, &str)], CsvSchema) = (&[("damping", "light")], s::LIMIT_GUIDES_LIGHT);
const HEAVY: (&[(&str, &str)], CsvSchema) = (&[("damping", "heavy")], s::LIMIT_GUIDES_HEAVY);
const PHI: &[&str] = &[
    "stable_cycle_phi_rad",
    "unstable_cycle_phi_rad",
    "stable_equilibrium_rad",
    "unstable_equilibrium_rad",
];
const Y: &[&str] = &[
    "stable_cycle_Y_mm",
    "stable_equilibrium_mm",
    "unstable_equilibrium_mm",
];

/// The figure's plots (the registry lists them under `limit`).
pub(super) const PLOTS: &[Spec] = &[
    diagram(LIGHT, "limit_branch_light_phi", PHI)
        .titled("light damping: half-range of phi on the quasi-steady branch"),
    diagram(LIGHT, "limit_branch_light_Y", Y)
        .titled("light damping: half-range of Y on the quasi-steady branch"),
    diagram(HEAVY, "limit_branch_heavy_phi", PHI)
        .titled("heavy damping: half-range of phi on the quasi-steady branch"),
    diagram(HEAVY, "limit_branch_heavy_Y", Y)
        .titled("heavy damping: half-range of Y on the quasi-steady branch"),
];

/// The study's parameters (shorter runs and fewer speeds for `--quick`).
fn params(inputs: &Inputs) -> (Vec<f64>, BranchParams) {
    // the quick run samples the start of the full study's range, where the default set's light
    // cable is unstable (8.17-8.58 m/s), so that its diagrams show a branch
    let speeds = if inputs.quick {
        stepped(8.0, 0.25, 3)
    } else {
        stepped(8.0, 0.125, 49)
    };
    let mut params = BranchParams::default();
    if inputs.quick {
        params.duration = 10.0;
        params.window = 4.0;
    }
    (speeds, params)
}

/// Speeds as a short list with their unit ("no speed" for none).
fn speed_list(speeds: &[f64]) -> String {
    if speeds.is_empty() {
        return "no speed".to_owned();
    }
    let list: Vec<String> = speeds.iter().map(|u| format!("{u:.3}")).collect();
    format!("{} m/s", list.join(", "))
}

/// The words for one case's branch.
fn case_text(damping: &str, branch: &CaseBranch) -> String {
    let rc = branch.case.characteristic_radius * 1e3;
    let boundary: Vec<f64> = branch.linear_boundaries();
    let mut counts = std::collections::BTreeMap::<&str, usize>::new();
    let (mut stable, mut unstable, mut away, mut running, mut unsettled, mut detach) = (
        Vec::new(),
        Vec::new(),
        Vec::new(),
        Vec::new(),
        Vec::new(),
        Vec::new(),
    );
    for speed in &branch.speeds {
        let u = speed.wind_speed;
        for run in &speed.runs {
            *counts.entry(run.outcome.label()).or_default() += 1;
        }
        let any = |f: &dyn Fn(&stay_cable::experiments::bifurcation::BranchRun) -> bool| {
            speed.runs.iter().any(f)
        };
        if let Some(a) = speed.stable_cycle() {
            stable.push((u, a));
        }
        if let Some((lo, hi)) = speed.unstable_cycle_between() {
            unstable.push(format!("{u:.3} m/s (starts {lo} and {hi} rad)"));
        }
        if any(&|r| {
            !r.about_equilibrium()
                && matches!(
                    r.outcome,
                    CycleOutcome::Saturated { .. } | CycleOutcome::Decaying { .. }
                )
        }) {
            away.push(u);
        }
        if any(&|r| matches!(r.outcome, CycleOutcome::Circulating { .. })) {
            running.push(u);
        }
        if any(&|r| {
            matches!(
                r.outcome,
                CycleOutcome::Growing { .. } | CycleOutcome::Stopped { .. }
            )
        }) {
            unsettled.push(u);
        }
        if any(&|r| r.normal_force.first_negative.is_some()) {
            detach.push(u);
        }
    }
    let tally: Vec<String> = counts.iter().map(|(k, v)| format!("{v} {k}")).collect();
    let largest = stable
        .iter()
        .max_by(|a, b| a.1[1].total_cmp(&b.1[1]))
        .map_or("no stable cycle about phi0".to_owned(), |(u, a)| {
            format!(
                "stable cycles about phi0 at {}, the largest at {u:.3} m/s (Y {:.2} mm, phi {:.3} rad)",
                speed_list(&stable.iter().map(|s| s.0).collect::<Vec<_>>()),
                a[1] * 1e3,
                a[2]
            )
        });
    format!(
        "{damping} damping, R_c = {rc:.0} mm: Lambda = 0 at {}; runs: {}; {largest}; \
         unstable cycle bracketed at {}; settled about another rivulet angle at {}; \
         rivulet running round the cable at {}; not settled by the longest run at {}; \
         N < 0 at some time (without adhesion the rivulet would leave) at {}",
        speed_list(&boundary),
        tally.join(", "),
        if unstable.is_empty() {
            "no speed".to_owned()
        } else {
            unstable.join(", ")
        },
        speed_list(&away),
        speed_list(&running),
        speed_list(&unsettled),
        speed_list(&detach),
    )
}

/// Beyond the paper: the quasi-steady limit-cycle branch, light and heavy damping.
pub fn limit_branch_figure(inputs: &Inputs, out: &Path) -> Result<FigureOutcome, ReportError> {
    let (speeds, params) = params(inputs);
    let cables = [
        ("light", *inputs.scenario.cable()),
        ("heavy", *inputs.heavy()?.cable()),
    ];
    let cases: Vec<(&str, BranchCase)> = cables
        .iter()
        .flat_map(|&(name, cable)| {
            RADII.iter().map(move |&r| {
                (
                    name,
                    BranchCase {
                        cable,
                        characteristic_radius: r,
                    },
                )
            })
        })
        .collect();
    let only: Vec<BranchCase> = cases.iter().map(|c| c.1).collect();
    let branches = limit_cycle_branch(&inputs.scenario, &only, &speeds, &params)?;
    let mut runs = Table::of(&s::LIMIT_CYCLES);
    let mut branch = Table::of(&s::LIMIT_BRANCH);
    let mut findings = Vec::new();
    let mut guides = [
        ("light", Table::of(&s::LIMIT_GUIDES_LIGHT)),
        ("heavy", Table::of(&s::LIMIT_GUIDES_HEAVY)),
    ];
    let nan = f64::NAN;
    for ((damping, _), case) in cases.iter().zip(&branches) {
        let rc_mm = case.case.characteristic_radius * 1e3;
        for speed in &case.speeds {
            let u = speed.wind_speed;
            let lambda = speed.lambda.unwrap_or(nan);
            for run in &speed.runs {
                let a = run.outcome.amplitudes().unwrap_or([nan; 3]);
                runs.labelled_row(
                    &[damping, run.outcome.label()],
                    &[
                        rc_mm,
                        u,
                        lambda,
                        run.start,
                        run.length,
                        a[0] * 1e3,
                        a[1] * 1e3,
                        a[2],
                        run.mean_phi_shift,
                        run.normal_force.first_negative.unwrap_or(nan),
                        run.normal_force.minimum,
                    ],
                );
            }
            let stable = speed.stable_cycle().unwrap_or([nan; 3]);
            let (mid, half) = speed
                .unstable_cycle_between()
                .map_or((nan, nan), |(lo, hi)| (0.5 * (lo + hi), 0.5 * (hi - lo)));
            let (stable_equilibrium, unstable_equilibrium) = match speed.lambda {
                Some(l) if l > 0.0 => (nan, 0.0),
                Some(_) => (0.0, nan),
                None => (nan, nan),
            };
            branch.labelled_row(
                &[damping],
                &[
                    rc_mm,
                    u,
                    lambda,
                    stable[1] * 1e3,
                    stable[2],
                    mid,
                    half,
                    stable_equilibrium,
                    unstable_equilibrium,
                    stable_equilibrium,
                    unstable_equilibrium,
                ],
            );
        }
        findings.push(case_text(damping, case));
        let table = guides.iter_mut().find(|(d, _)| d == damping);
        let at_zero_radius = case.case.characteristic_radius.total_cmp(&0.0).is_eq();
        if let (Some((_, table)), true) = (table, at_zero_radius) {
            for u in case.linear_boundaries() {
                table.labelled_row(
                    &[
                        GuideKind::StabilityBoundary.name(),
                        "",
                        "linear stability boundary at R_c = 0 mm",
                    ],
                    &[u, u],
                );
            }
        }
    }
    let mut files = vec![runs.write(out)?, branch.write(out)?];
    for (_, table) in &guides {
        files.push(table.write(out)?);
    }
    files.push(sidecar(
        inputs,
        out,
        "limit",
        &files,
        &json!({
            "speeds_mps": speeds,
            "characteristic_radii_m": RADII,
            "duration_s": params.duration,
            "longest_s": params.longest,
            "step_s": params.step,
            "initial_phi_deviations_rad": params.starts,
            "envelope_window_s": params.window,
            "saturation_tolerance": params.tolerance,
        }),
    )?);
    Ok(FigureOutcome::computed(files, findings))
}
