//! The rain's side of `assess`: every rivulet formed by a rain intensity given on the command
//! line, and how each cable's rivulet was given, in the tables and the report.

use std::fmt::Write as _;

use stay_cable::assess::inventory::InventoryEntry;
use stay_cable::assess::{CableAssessment, RivuletInput};

use crate::reproduce::figures::speed_ranges_text;

/// `entries` with every rivulet formed by rain of `intensity` (mm/h), if given.
pub(super) fn with_rain(
    mut entries: Vec<InventoryEntry>,
    intensity: Option<f64>,
) -> Vec<InventoryEntry> {
    if let Some(intensity_mm_per_hour) = intensity {
        for e in &mut entries {
            e.cable.rivulet = match e.cable.rivulet {
                RivuletInput::Rain { station, .. } => RivuletInput::Rain {
                    intensity_mm_per_hour,
                    station,
                },
                RivuletInput::Mass(_) => {
                    RivuletInput::rain_at_mid_length(intensity_mm_per_hour, e.cable.length)
                }
            };
        }
    }
    entries
}

/// How a cable's rivulet was given, in words (the CSV's `rivulet_source`).
pub(super) fn rivulet_source(a: &CableAssessment) -> &'static str {
    match a.cable.rivulet {
        RivuletInput::Mass(_) => "assumed mass",
        RivuletInput::Rain { .. } => "rain film",
    }
}

/// The rain intensity (mm/h) and station (m) of a cable whose rivulet the rain forms.
pub(super) fn rain(a: &CableAssessment) -> Option<(f64, f64)> {
    match a.cable.rivulet {
        RivuletInput::Mass(_) => None,
        RivuletInput::Rain {
            intensity_mm_per_hour,
            station,
        } => Some((intensity_mm_per_hour, station)),
    }
}

/// Which rivulet each cable was assessed with, and the films of those the rain forms.
pub(super) fn rivulet_text(assessments: &[CableAssessment]) -> String {
    let assumed: Vec<&str> = assessments
        .iter()
        .filter(|a| a.film.is_none())
        .map(|a| a.cable.name.as_str())
        .collect();
    let mut md = String::new();
    if !assumed.is_empty() {
        let _ = writeln!(
            md,
            "Rivulet: an assumed mass (`rivulet_mass_kg_per_m`) at the frictionless equilibrium of              the coefficient set for {}.\n",
            assumed.join(", ")
        );
    }
    let films: Vec<&CableAssessment> = assessments.iter().filter(|a| a.film.is_some()).collect();
    if films.is_empty() {
        return md;
    }
    let load = films
        .iter()
        .find_map(|a| a.film.as_ref().map(|f| f.load_provenance.clone()))
        .unwrap_or_default();
    let _ = writeln!(
        md,
        "Rivulet formed by rain (the film rule): at each normal wind speed, phi0 and m_r are \
         those of the upper rivulet of the steady water film (docs/film.md), under the air's mean \
         load named here, from the rain's drainage film at the station; no upper rivulet, no \
         rivulet instability. The film's water is an upper bound (no drips, no splashing, \
         vertical rain).\n\nMean load (`--mean-load`, `--film-coupling`): {}.\n",
        load.trim_end_matches('.')
    );
    md.push_str(
        "\
         | cable | rain (mm/h) | station (m) | film (mm) | water (kg/m) | film Re | upper rivulet \
         at U_N (m/s) | at every U_N from (m/s) | that is, free-stream U (m/s) | its m_r there \
         (kg/m) | phi0 there (deg) |\n\
         |---|---|---|---|---|---|---|---|---|---|---|\n",
    );
    for a in films {
        let Some(f) = &a.film else { continue };
        let onset = f.onset_normal_speed();
        let at_onset = onset.and_then(|u| f.rivulets.at(u).ok().flatten());
        let _ = writeln!(
            md,
            "| {} | {} | {:.1} | {:.3} | {:.4} | {:.0} | {} | {} | {} | {} | {} |",
            a.cable.name,
            f.rain.intensity_mm_per_hour(),
            f.rain.station,
            1e3 * f.supply.mean_thickness,
            f.supply.water_per_length,
            f.supply.film_reynolds_number,
            speed_ranges_text(&f.rivulets.ranges(), "none"),
            onset.map_or("none".to_owned(), |u| format!("{u:.1}")),
            onset.map_or("-".to_owned(), |u| format!(
                "{:.1}",
                u / a.normal_wind.speed_ratio
            )),
            at_onset.map_or("-".to_owned(), |r| format!("{:.4}", r.mass_per_length)),
            at_onset.map_or("-".to_owned(), |r| format!("{:.1}", r.angle.to_degrees())),
        );
    }
    md.push('\n');
    md
}
