//! The `rivulet` figure: the self-consistent rivulet, the film under the load of the body whose
//! rivulet it forms (`stay_cable::experiments::rivulet_fixed_point`), beside the one-way film
//! (under the plain section's load) and the frictionless phi0.

use std::path::Path;

use serde_json::json;
use stay_cable::experiments::film::{FilmRuleAt, film_rule};
use stay_cable::experiments::linear::analyse;
use stay_cable::experiments::rivulet_fixed_point::{
    FixedPointStudy, LOAD_HARMONICS, RivuletMap, self_consistent_rivulets,
};
use stay_cable::film::{RainSupply, SteadyParams};
use stay_cable_plot::{GuideKind, Spec, panels};

use super::film::RAIN;
use super::plots::lines;
use super::schema as s;
use super::{Figure, Table, sidecar, stability_boundary_guides};
use crate::ReportError;
use crate::reproduce::FigureOutcome;
use crate::reproduce::inputs::Inputs;

/// The speeds drawn of a map plot, m/s (the files have every speed; the quick run's two are among
/// them): four keep a colour each, and the lines of nine lie on one another.
const SPEEDS_DRAWN: &[f64] = &[8.0, 10.0, 12.0, 16.0];

/// The figure (in the registry).
pub(super) const FIGURE: Figure = Figure {
    id: "rivulet",
    title: "The self-consistent rivulet: the film under the load of the body whose rivulet it forms",
    compute: rivulet,
    csv: &[
        s::RIVULET_MAP,
        s::RIVULET_HELD,
        s::RIVULET_FIXED_POINTS,
        s::RIVULET_GUIDES,
        s::RIVULET_STATE_GUIDES,
    ],
    plots: PLOTS,
};

/// The body angles over which the state plot gives Lambda at the held angles, degrees (the
/// right panel of `rivulet_lambda`).
const HELD_LAMBDA_FROM_DEG: f64 = 40.0;
const HELD_LAMBDA_TO_DEG: f64 = 100.0;

/// The figure's plots.
pub(super) const PLOTS: &[Spec] = &[
    lines(
        s::RIVULET_MAP,
        "body_phi_deg",
        &["film_minus_body_deg"],
        "rivulet_move",
    )
    .grouped_by("U_mps")
    .at_group_values(SPEEDS_DRAWN)
    .with_guides(s::RIVULET_GUIDES)
    .titled("where the film puts the rivulet, against where the body has it: phi' - phi"),
    // the held angles' Lambda over the whole search and over 40-100 degrees, where neither the
    // first held angle's rivulet (at the coefficient set's slope break) nor a lone held angle
    // at the search's end sets the scale
    panels(
        "rivulet_lambda",
        &[
            held_lambda("over the searched angles").from(0.0),
            held_lambda("40 to 100 degrees").from(40.0).until(100.0),
        ],
        2,
    )
    .titled("Lambda with the film's rivulet where the body holds it"),
    lines(
        s::RIVULET_HELD,
        "U_mps",
        &[
            "held_from_deg",
            "held_to_deg",
            "one_way_film_phi_deg",
            "frictionless_phi0_deg",
        ],
        "rivulet_held",
    )
    .where_rows(&[("range", "widest")])
    .with_y_title("rivulet angle (deg)")
    .titled("the held range of rivulet angles against U, beside the one-way film and phi0"),
    panels(
        "rivulet_state",
        &[
            lines(
                s::RIVULET_HELD,
                "U_mps",
                &[
                    "stability_index_40_100_deg_min",
                    "stability_index_40_100_deg_max",
                    "one_way_film_stability_index",
                ],
                "rivulet_state",
            )
            .where_rows(&[("range", "widest")])
            .with_y_title("Lambda")
            .titled("Lambda with the film's rivulet: held, and one way"),
            lines(
                s::RIVULET_HELD,
                "U_mps",
                &["frictionless_stability_index"],
                "rivulet_state",
            )
            .where_rows(&[("range", "widest")])
            .with_guides(s::RIVULET_STATE_GUIDES)
            .with_y_title("Lambda")
            .titled("Lambda of the paper's model at phi0, assumed water"),
            lines(
                s::RIVULET_HELD,
                "U_mps",
                &[
                    "water_min_kg_per_m",
                    "water_max_kg_per_m",
                    "one_way_film_water_kg_per_m",
                ],
                "rivulet_state",
            )
            .where_rows(&[("range", "widest")])
            .with_y_title("the film's rivulet water m_r (kg/m)")
            .titled("the film's rivulet water: held, and one way"),
        ],
        3,
    )
    .titled("The self-consistent rivulet against U: Lambda and the rivulet's water"),
];

/// Lambda with the film's rivulet at the held angles against the body's angle, one line per
/// drawn speed, titled `title`.
const fn held_lambda(title: &'static str) -> Spec {
    lines(
        s::RIVULET_MAP,
        "body_phi_deg",
        &["stability_index_where_held"],
        "rivulet_lambda",
    )
    .grouped_by("U_mps")
    .at_group_values(SPEEDS_DRAWN)
    .titled(title)
}

/// Compute and write the figure.
pub fn rivulet(inputs: &Inputs, out: &Path) -> Result<FigureOutcome, ReportError> {
    let (speeds, cells): (Vec<f64>, usize) = if inputs.quick {
        (vec![10.0, 16.0], 96)
    } else {
        ((0..9).map(|k| 8.0 + f64::from(k)).collect(), 256)
    };
    let (intensity, inclination_deg, station) = RAIN;
    let rain = RainSupply::new(intensity, inclination_deg.to_radians(), station)
        .map_err(stay_cable::StayCableError::from)?;
    let mut study = FixedPointStudy::new(speeds.clone(), rain);
    study.steady.numerics.cells = cells;
    let maps = self_consistent_rivulets(&inputs.scenario, &study)?;
    // the one-way film: the same rain and cells under the plain section's load, at the film
    // rule's own harmonics
    let one_way_steady = SteadyParams {
        numerics: study.steady.numerics,
        ..SteadyParams::default()
    };
    let plain = stay_cable::film::reference::vortex_mean_load_table()
        .map_err(stay_cable::StayCableError::from)?;
    let (_, one_way) = film_rule(&inputs.scenario, &rain, &plain, &speeds, &one_way_steady)?;
    let mut map_table = Table::of(&s::RIVULET_MAP);
    let mut held_table = Table::of(&s::RIVULET_HELD);
    let mut fixed_table = Table::of(&s::RIVULET_FIXED_POINTS);
    let mut findings = Vec::new();
    for (map, one_way) in maps.iter().zip(&one_way) {
        write_map(map, inputs.scenario.cable().radius(), &mut map_table);
        let one_way_phi = one_way
            .film
            .rivulet
            .map_or(f64::NAN, |r| r.angle.to_degrees());
        let phi0 = inputs
            .scenario
            .phi0_rule()
            .phi0(map.speed)
            .map_or(f64::NAN, f64::to_degrees);
        // the paper's model at the frictionless phi0 with the assumed water; none without an
        // equilibrium
        let frictionless_lambda =
            analyse(&inputs.scenario, map.speed, 0.0).map_or(f64::NAN, |a| a.stability_index());
        let one_way_water = one_way.film.rivulet.map_or(f64::NAN, |r| r.mass_per_length);
        let one_way_lambda = one_way.stability_index.unwrap_or(f64::NAN);
        // Lambda at the held angles of 40-100 degrees: the first held angle (35 degrees) sits at
        // the coefficient set's slope break, where Lambda is 8-12 at 8-12 m/s
        let held_lambdas = map.points.iter().filter(|p| {
            p.is_held(map.resolution)
                && (HELD_LAMBDA_FROM_DEG..=HELD_LAMBDA_TO_DEG).contains(&p.body_angle.to_degrees())
        });
        let (lambda_lo, lambda_hi) = held_lambdas
            .filter_map(|p| p.stability_index)
            .fold((f64::NAN, f64::NAN), |(lo, hi), l| (lo.min(l), hi.max(l)));
        let widest = map
            .held
            .iter()
            .enumerate()
            .max_by(|a, b| (a.1.to - a.1.from).total_cmp(&(b.1.to - b.1.from)))
            .map(|(k, _)| k);
        for (k, h) in map.held.iter().enumerate() {
            let range = if Some(k) == widest { "widest" } else { "other" };
            held_table.labelled_row(
                &[range],
                &[
                    map.speed,
                    h.from.to_degrees(),
                    h.to.to_degrees(),
                    h.stability_index.0,
                    h.stability_index.1,
                    lambda_lo,
                    lambda_hi,
                    h.water.0,
                    h.water.1,
                    one_way_phi,
                    one_way_water,
                    one_way_lambda,
                    phi0,
                    frictionless_lambda,
                ],
            );
        }
        for f in &map.fixed_points {
            fixed_table.labelled_row(
                &[if f.is_stable() { "stable" } else { "unstable" }],
                &[
                    map.speed,
                    f.angle.to_degrees(),
                    f.mass_per_length,
                    f.height_over_radius,
                    f.slope,
                    f.stability_index,
                ],
            );
        }
        findings.push(speed_text(map, one_way));
    }
    let mut guides = Table::of(&s::RIVULET_GUIDES);
    // the film's cell, as the library reads the map with it
    let resolution = maps.first().map_or(f64::NAN, |m| m.resolution);
    for sign in [1.0, -1.0] {
        let level = sign * resolution.to_degrees();
        guides.labelled_row(
            &[GuideKind::Threshold.name(), "", "one film cell either side"],
            &[level, level],
        );
    }
    let state_guides = stability_boundary_guides(&s::RIVULET_STATE_GUIDES);
    let mut files = vec![
        map_table.write(out)?,
        held_table.write(out)?,
        fixed_table.write(out)?,
        guides.write(out)?,
        state_guides.write(out)?,
    ];
    files.push(sidecar(
        inputs,
        out,
        "rivulet",
        &files,
        &json!({
            "speeds_mps": speeds,
            "rain_mm_per_h": intensity,
            "inclination_deg": inclination_deg,
            "station_m": station,
            "film_cells": cells,
            "load_harmonics": LOAD_HARMONICS,
            "body_angles_deg": study.body_angles_deg,
        }),
    )?);
    findings.push(format!(
        "what this leaves out: the atlas's bodies carry the default set's rivulet (h_r = 0.2 of \
         the paper's map), not the film's (its height over R is in {}); phi* and the held ranges \
         are located to the atlas's 5-degree angles; the atlas's intervals are not carried in",
        s::RIVULET_MAP.file
    ));
    Ok(FigureOutcome::computed(files, findings))
}

/// One row per searched body angle of `map`, on a cable of `radius` (m).
fn write_map(map: &RivuletMap, radius: f64, table: &mut Table) {
    for p in &map.points {
        let state = match p.film {
            None => "none",
            Some(_) if p.is_held(map.resolution) => "held",
            Some(_) => "moved",
        };
        let film = |f: fn(&stay_cable::film::Rivulet) -> f64| p.film.as_ref().map_or(f64::NAN, f);
        table.labelled_row(
            &[state],
            &[
                map.speed,
                p.body_angle.to_degrees(),
                film(|r| r.angle.to_degrees()),
                p.moved_by().map_or(f64::NAN, f64::to_degrees),
                film(|r| r.mass_per_length),
                film(|r| r.peak_thickness - r.base_thickness) / radius,
                p.stability_index.unwrap_or(f64::NAN),
                match state {
                    "held" => p.stability_index.unwrap_or(f64::NAN),
                    _ => f64::NAN,
                },
            ],
        );
    }
}

/// The finding of one speed: the held ranges with their Lambda, the resolved fixed points, the
/// one-way film's rivulet and, where it lies in a held range, the water and Lambda the film
/// gives it with the body's rivulet there.
fn speed_text(map: &RivuletMap, one_way: &FilmRuleAt) -> String {
    let held: Vec<String> = map
        .held
        .iter()
        .map(|h| {
            format!(
                "{:.0}-{:.0} deg (Lambda {:+.4} to {:+.4})",
                h.from.to_degrees(),
                h.to.to_degrees(),
                h.stability_index.0,
                h.stability_index.1
            )
        })
        .collect();
    let fixed: Vec<String> = map
        .fixed_points
        .iter()
        .map(|f| {
            format!(
                "{:.1} deg ({}, slope {:+.2}, Lambda {:+.4})",
                f.angle.to_degrees(),
                if f.is_stable() { "stable" } else { "unstable" },
                f.slope,
                f.stability_index
            )
        })
        .collect();
    let one_way_text = match (one_way.film.rivulet, one_way.stability_index) {
        (Some(r), Some(lambda)) => {
            let coupled = match map.held_at(r.angle) {
                Some((mass, coupled_lambda)) => format!(
                    "held: with the body's rivulet there the film gathers {mass:.4} kg/m, \
                     Lambda {coupled_lambda:+.4}"
                ),
                None => "outside every held range".to_owned(),
            };
            format!(
                "at {:.1} deg with {:.4} kg/m, Lambda {lambda:+.4} ({coupled})",
                r.angle.to_degrees(),
                r.mass_per_length
            )
        }
        _ => "none".to_owned(),
    };
    format!(
        "{:.0} m/s: held {}; resolved fixed points {}; the one-way film's rivulet {}",
        map.speed,
        if held.is_empty() {
            "nowhere".to_owned()
        } else {
            held.join(", ")
        },
        if fixed.is_empty() {
            "none".to_owned()
        } else {
            fixed.join(", ")
        },
        one_way_text
    )
}
