//! Beyond the paper: the linear verdicts with their probability (`prob`), from an ensemble of
//! coefficient sets consistent with the intervals of the table (`stay_cable::uncertainty`), each
//! with its own frictionless phi0(U): P(unstable) maps over (U, R_c) and (U, phi0), the 90 % band
//! of the stability boundary, the probability that an equilibrium exists, and each linear claim's
//! share of agreeing members.

use std::path::Path;

use serde_json::json;
use stay_cable::experiments::probability::{
    ClaimGrid, ProbabilityMap, claim_tallies, equilibrium_band, growth_rate_percentiles,
    speed_angle_probability, speed_radius_probability,
};
use stay_cable::grid::{MAP_SPEED_RANGE as SPEEDS, linspace};
use stay_cable::uncertainty::{EnsembleParams, ensemble};
use stay_cable::{CableParams, Scenario};

use super::schema;
use super::{Table, sidecar, speed_ranges_text};
use crate::ReportError;
use crate::reproduce::FigureOutcome;
use crate::reproduce::inputs::{Inputs, fit_in_words};

/// The 90 % band of phi0 in words: its widest and narrowest width over the speeds where at least
/// 95 % of the sets have an equilibrium (elsewhere the quantiles rest on a fraction of the
/// ensemble), degrees.
fn phi0_band_text(band: &stay_cable::experiments::probability::EquilibriumBand) -> String {
    let widths: Vec<(f64, f64)> = band
        .speeds
        .iter()
        .zip(&band.quantiles)
        .zip(&band.exists)
        .filter(|(_, exists)| **exists >= 0.95)
        .filter_map(|((u, q), _)| q.map(|q| (*u, (q[2] - q[0]).to_degrees())))
        .collect();
    let widest = widths.iter().copied().max_by(|a, b| a.1.total_cmp(&b.1));
    let narrowest = widths.iter().copied().min_by(|a, b| a.1.total_cmp(&b.1));
    match (widest, narrowest) {
        (Some(w), Some(n)) => format!(
            "{:.2} deg wide at its widest ({:.2} m/s) and {:.2} deg at its narrowest ({:.2} m/s)",
            w.1, w.0, n.1, n.0
        ),
        _ => "empty (at no speed do 95 % of the sets have an equilibrium)".to_owned(),
    }
}

/// Where the default set sits in its ensemble at R_c = 0 (light damping): its stability
/// boundary against the speeds where 25-75 % of the sets are unstable, and the share of sets
/// whose growth rate lies below its own.
fn centrality_text(
    default: &Scenario,
    members: &[Scenario],
    rc: &ProbabilityMap,
) -> Result<String, ReportError> {
    let speeds = &rc.speeds;
    let percentiles = growth_rate_percentiles(default, members, speeds, 0.0)?;
    let own = speed_radius_probability(std::slice::from_ref(default), speeds, &[0.0])?;
    // the default's boundary: where its own verdict changes between neighbouring grid speeds
    let boundaries: Vec<f64> = (1..speeds.len())
        .filter(|&i| {
            let (a, b) = (own.unstable_at(i - 1, 0), own.unstable_at(i, 0));
            (a - b).abs() > 0.5 && own.no_equilibrium[i - 1] == 0.0 && own.no_equilibrium[i] == 0.0
        })
        .map(|i| 0.5 * (speeds[i - 1] + speeds[i]))
        .collect();
    let middle = rc.uncertain_ranges(0, 0.25, 0.75);
    let within = |u: f64| {
        let step = speeds[1] - speeds[0];
        // the band is listed at grid speeds; a boundary between two is within it when it lies
        // within half a step of one
        middle
            .iter()
            .any(|&(a, b)| u >= a - 0.5 * step - 1e-9 && u <= b + 0.5 * step + 1e-9)
    };
    let step = speeds[1] - speeds[0];
    let boundary_text = if boundaries.is_empty() {
        "no stability boundary on the speed grid".to_owned()
    } else {
        let listed = boundaries
            .iter()
            .map(|&u| {
                format!(
                    "{u:.3} m/s ({})",
                    if within(u) {
                        "within half a grid step of the ensemble's 25-75 % band"
                    } else {
                        "farther than half a grid step from the ensemble's 25-75 % band"
                    }
                )
            })
            .collect::<Vec<_>>()
            .join(", ");
        format!(
            "{listed} (midpoints of this map's {step:.3} m/s grid; the boundaries of the fine \
             speed scans are in the findings of Figs 5 and 6)"
        )
    };
    let mut known: Vec<f64> = percentiles.iter().flatten().copied().collect();
    if known.is_empty() {
        return Ok(format!(
            "the default set in its ensemble (R_c = 0, light damping): its stability boundary at {boundary_text}; no speed where it and a set have an equilibrium"
        ));
    }
    known.sort_by(f64::total_cmp);
    let share = |q: f64| stay_cable::experiments::probability::quantile(&known, q) * 100.0;
    Ok(format!(
        "the default set in its ensemble (R_c = 0, light damping): its stability boundary at {boundary_text}; the ensemble's 25-75 % band (0.25 < P(unstable) < 0.75): {}; the share of sets less unstable than the default (Lambda below its own), over {} speeds: median {:.0} %, 10-90 % of speeds {:.0}-{:.0} %",
        speed_ranges_text(&middle, "none"),
        known.len(),
        share(0.5),
        share(0.1),
        share(0.9)
    ))
}

/// The ensemble figure.
pub fn probability(inputs: &Inputs, out: &Path) -> Result<FigureOutcome, ReportError> {
    let params = EnsembleParams {
        members: inputs.pick(200, 12),
        ..EnsembleParams::default()
    };
    let Some(light) = ensemble(&inputs.scenario, params)? else {
        return Ok(FigureOutcome::not_computed(
            "the coefficient table has no interval columns, so there is no uncertainty to carry: \
             every verdict of this report is deterministic",
        ));
    };
    let heavy: Vec<Scenario> = light
        .iter()
        .map(|m| m.with_cable(CableParams::heavy()))
        .collect::<Result<_, _>>()?;
    let speeds = linspace(SPEEDS.0, SPEEDS.1, inputs.pick(97, 13));
    let radii = linspace(0.0, 0.012, inputs.pick(13, 3));
    let rc = speed_radius_probability(&light, &speeds, &radii)?;
    let mut t = Table::of(&schema::PROB_SPEED_RADIUS);
    for (i, &u) in rc.speeds.iter().enumerate() {
        for (j, &r) in rc.second.iter().enumerate() {
            let k = i * rc.second.len() + j;
            // no set with an equilibrium: nothing can be unstable, and the map leaves it blank
            let shown = if rc.no_equilibrium[k] >= 1.0 {
                f64::NAN
            } else {
                rc.unstable[k]
            };
            t.row(&[
                u,
                r * 1e3,
                rc.unstable[k],
                rc.stable[k],
                rc.no_equilibrium[k],
                shown,
            ]);
        }
    }
    let mut files = vec![t.write(out)?];
    let mut t = Table::of(&schema::PROB_BOUNDARY);
    for (j, &r) in rc.second.iter().enumerate() {
        for (from, to) in rc.uncertain_ranges(j, 0.05, 0.95) {
            t.row(&[r * 1e3, from, to]);
        }
    }
    files.push(t.write(out)?);
    let (lo, hi) = stay_cable::experiments::linear::equilibrium_bracket(&inputs.scenario);
    let angles = linspace(lo, hi, inputs.pick(49, 7));
    let phi = speed_angle_probability(&light, 0.0, &speeds, &angles)?;
    let mut t = Table::of(&schema::PROB_SPEED_ANGLE);
    for (i, &u) in phi.speeds.iter().enumerate() {
        for (j, &a) in phi.second.iter().enumerate() {
            let k = i * phi.second.len() + j;
            t.row(&[u, a.to_degrees(), phi.unstable[k], phi.stable[k]]);
        }
    }
    files.push(t.write(out)?);
    let band = equilibrium_band(&light, &speeds);
    let mut t = Table::of(&schema::PROB_EQUILIBRIUM);
    for (k, &u) in band.speeds.iter().enumerate() {
        let q = band.quantiles[k].map_or([f64::NAN; 3], |q| q.map(f64::to_degrees));
        t.row(&[u, band.exists[k], q[0], q[1], q[2]]);
    }
    files.push(t.write(out)?);
    let grid = if inputs.quick {
        ClaimGrid {
            speeds: 15,
            radii: 3,
            band_speeds: 121,
        }
    } else {
        ClaimGrid::default()
    };
    let tallies = claim_tallies(&light, &heavy, grid)?;
    let mut t = Table::of(&schema::PROB_CLAIMS);
    for tally in &tallies {
        t.labelled_row(
            &[tally.claim.figure()],
            &[
                tally.probability(),
                tally.agrees as f64,
                tally.differs as f64,
                tally.no_evidence as f64,
            ],
        );
    }
    files.push(t.write(out)?);
    let centrality = centrality_text(&inputs.scenario, &light, &rc)?;
    let last = rc.second.len() - 1;
    let sure: Vec<String> = band
        .speeds
        .iter()
        .zip(&band.exists)
        .filter(|(_, p)| **p >= 0.95)
        .map(|(u, _)| format!("{u:.3}"))
        .collect();
    let findings = vec![
        format!(
            "{} coefficient sets (parametric bootstrap of the table's points within their intervals, seed {}), each refitted by {} with its own frictionless phi0(U)",
            params.members,
            params.seed,
            fit_in_words(&inputs.fit())
        ),
        format!(
            "90 % band of the stability boundary (0.05 < P(unstable) < 0.95), light damping: R_c = 0: {}; R_c = {:.1} mm: {}",
            speed_ranges_text(&rc.uncertain_ranges(0, 0.05, 0.95), "none"),
            rc.second[last] * 1e3,
            speed_ranges_text(&rc.uncertain_ranges(last, 0.05, 0.95), "none")
        ),
        format!(
            "an equilibrium exists in at least 95 % of the sets at {} of {} grid speeds{}; where it does, the 90 % band of phi0 (prob_phi0_band; at the other speeds its quantiles rest on the sets that have one, prob_equilibrium.csv's P_equilibrium) is {}",
            sure.len(),
            band.speeds.len(),
            sure.first()
                .map_or(String::new(), |first| format!(" (from {first} m/s)")),
            phi0_band_text(&band)
        ),
        centrality,
    ];
    files.push(sidecar(
        inputs,
        out,
        "prob",
        &files,
        &json!({ "ensemble": params, "speeds_mps": [SPEEDS.0, SPEEDS.1, speeds.len()],
            "radii_m": [0.0, 0.012, radii.len()], "angles": angles.len(),
            "claim_grid": { "speeds": grid.speeds, "radii": grid.radii, "band_speeds": grid.band_speeds } }),
    )?);
    let mut outcome = FigureOutcome::computed(files, findings);
    outcome.claim_tallies = tallies;
    Ok(outcome)
}
