//! The `film` figure: the rain's water film under the vortex method's mean load, its steady
//! profiles and rivulets against the wind speed (`stay_cable::experiments::film`).

use std::path::Path;

use serde_json::json;
use stay_cable::StayCableError;
use stay_cable::experiments::film::{
    FilmStudy, film_against_speed, is_upper, mean_load_of, stability_with_film_rivulet,
};
use stay_cable::experiments::vortex::Averaging;
use stay_cable::film::{Air, NumericsParams, rain_map};
use stay_cable::grid::linspace;

use super::plots::lines;
use super::schema as s;
use super::{Table, sidecar, stability_boundary_guides};
use crate::ReportError;
use crate::reproduce::FigureOutcome;
use crate::reproduce::inputs::Inputs;
use stay_cable_plot::{Spec, map};

/// The figure's plots (the registry lists them under `film`).
pub(super) const PLOTS: &[Spec] = &[
    lines(
        s::FILM_LOAD,
        "phi_deg",
        &["C_p", "cf_sqrt_Re_D"],
        "film_load",
    )
    .titled("the air's load on the film: mean C_p and wall shear round the plain cylinder"),
    // one series per wind speed, four of the eleven (the file has them all; the quick run's three are among them), so that each keeps
    // a colour of its own
    lines(
        s::FILM_PROFILES,
        "phi_deg",
        &["thickness_mm"],
        "film_profiles",
    )
    .grouped_by("U_mps")
    .at_group_values(&[6.0, 8.0, 12.0, 16.0])
    .titled("the steady film's thickness round the cable at 6, 8, 12 and 16 m/s"),
    lines(
        s::FILM_UPPER,
        "U_mps",
        &["upper_mass_kg_per_m"],
        "film_upper_mass",
    )
    .titled("water in the film's upper rivulet against U"),
    lines(
        s::FILM_UPPER,
        "U_mps",
        &["upper_phi_deg", "frictionless_phi0_deg"],
        "film_upper_angle",
    )
    .titled("the film's upper rivulet angle against U, beside the frictionless phi0"),
    lines(
        s::FILM_UPPER,
        "U_mps",
        &["stability_index_with_film_rivulet"],
        "film_stability_index",
    )
    .with_guides(s::FILM_GUIDES)
    .titled("Lambda of the linear model with the film's rivulet in place of the assumed one"),
    map(
        s::FILM_RAIN_MAP,
        ("U_mps", "rain_mm_per_h", "upper_mass_kg_per_m"),
        "film_rain_map_mass",
    )
    .titled("water in the upper rivulet over (U, rain) (grey: none)"),
    map(
        s::FILM_RAIN_MAP,
        ("U_mps", "rain_mm_per_h", "upper_phi_deg"),
        "film_rain_map_angle",
    )
    .titled("angle of the upper rivulet over (U, rain) (grey: none)"),
];

/// The rain of the figure: intensity (mm/h), cable inclination (degrees), station from the upper
/// anchorage (m).
pub(super) const RAIN: (f64, f64, f64) = (10.0, 30.0, 100.0);

/// Compute and write the figure.
pub fn film(inputs: &Inputs, out: &Path) -> Result<FigureOutcome, ReportError> {
    let (speeds, averaging, cells): (Vec<f64>, _, usize) = if inputs.quick {
        (
            vec![8.0, 12.0, 16.0],
            Averaging {
                transient: 0.05,
                average: 0.1,
            },
            96,
        )
    } else {
        (
            (0..11).map(|k| 6.0 + f64::from(k)).collect(),
            Averaging {
                transient: 0.5,
                average: 2.0,
            },
            256,
        )
    };
    let (intensity, inclination_deg, station) = RAIN;
    let mut study = FilmStudy::new(
        speeds,
        intensity,
        inclination_deg.to_radians(),
        station,
        averaging,
    )?;
    study.steady.numerics = NumericsParams {
        cells,
        ..NumericsParams::default()
    };
    let result = film_against_speed(&inputs.scenario, &study)?;
    let mut load = Table::of(&s::FILM_LOAD);
    for ((phi, cp), cf) in result
        .load
        .angles
        .iter()
        .zip(&result.load.pressure)
        .zip(&result.load.wall_shear)
    {
        load.row(&[phi.to_degrees(), cp.mean, cp.ci95, cf.mean, cf.ci95]);
    }
    let (mut profiles, mut rivulets, mut upper) = (
        Table::of(&s::FILM_PROFILES),
        Table::of(&s::FILM_RIVULETS),
        Table::of(&s::FILM_UPPER),
    );
    let mut summary = Vec::new();
    for f in &result.films {
        for (phi, h) in f.state.angles().iter().zip(&f.state.thickness) {
            profiles.row(&[f.speed, phi.to_degrees(), 1e3 * h]);
        }
        for r in &f.rivulets {
            let side = if is_upper(r) { "upper" } else { "lower" };
            rivulets.labelled_row(
                &[side],
                &[
                    f.speed,
                    f.froude,
                    r.angle.to_degrees(),
                    1e3 * r.peak_thickness,
                    r.width.to_degrees(),
                    r.mass_per_length,
                ],
            );
        }
        // no rivulet, no point (NaN): a zero joined to the first rivulet would draw an onset
        // between the speeds that the grid does not resolve
        let (angle, mass) = f.upper_rivulet().map_or((f64::NAN, f64::NAN), |r| {
            (r.angle.to_degrees(), r.mass_per_length)
        });
        let frictionless = inputs
            .scenario
            .phi0_rule()
            .phi0(f.speed)
            .map_or(f64::NAN, f64::to_degrees);
        let lambda = match f.upper_rivulet() {
            Some(r) => stability_with_film_rivulet(&inputs.scenario, &result.water, f.speed, r)?,
            None => f64::NAN,
        };
        upper.labelled_row(
            &[if f.steady { "steady" } else { "not steady" }],
            &[f.speed, f.froude, angle, frictionless, mass, lambda],
        );
        summary.push(match f.upper_rivulet() {
            Some(r) => format!(
                "{:.0} m/s: {:.1} deg, {:.4} kg/m",
                f.speed,
                r.angle.to_degrees(),
                r.mass_per_length
            ),
            None => format!("{:.0} m/s: none", f.speed),
        });
    }
    let (map_speeds, map_rain) = if inputs.quick {
        (linspace(8.0, 16.0, 5), linspace(10.0, 30.0, 3))
    } else {
        (linspace(6.0, 18.0, 49), linspace(2.0, 40.0, 20))
    };
    let map = rain_map(
        &mean_load_of(&result.load, "the figure's vortex run")?,
        Air::with_density(inputs.scenario.cable().air_density),
        &result.water,
        study.rain.inclination,
        study.rain.station,
        &map_speeds,
        &map_rain,
        &study.steady,
    )
    .map_err(StayCableError::from)?;
    let mut map_table = Table::of(&s::FILM_RAIN_MAP);
    for (i, rain) in map.intensities_mm_per_hour.iter().enumerate() {
        for (j, speed) in map.speeds.iter().enumerate() {
            let r = map.at(i, j).and_then(|p| p.rivulet);
            map_table.row(&[
                *speed,
                *rain,
                r.map_or(f64::NAN, |r| r.mass_per_length),
                r.map_or(f64::NAN, |r| r.angle.to_degrees()),
            ]);
        }
    }
    // per intensity, the lowest map speed from which every higher one holds an upper rivulet
    let onsets: Vec<f64> = (0..map.intensities_mm_per_hour.len())
        .map(|i| map.at_intensity(i).map(|curve| curve.onset_speed()))
        .collect::<Result<Vec<_>, _>>()
        .map_err(StayCableError::from)?
        .into_iter()
        .flatten()
        .collect();
    let map_text = match (
        onsets.iter().copied().reduce(f64::min),
        onsets.iter().copied().reduce(f64::max),
    ) {
        (Some(lo), Some(hi)) => format!(
            "over (U, rain) = ({:.0}-{:.0} m/s, {:.0}-{:.0} mm/h), film_rain_map: the upper rivulet holds at every speed from {} on ({} of {} intensities have an onset on the grid)",
            map_speeds[0],
            map_speeds[map_speeds.len() - 1],
            map_rain[0],
            map_rain[map_rain.len() - 1],
            if hi - lo < 1e-9 {
                format!("{lo:.2} m/s at every intensity")
            } else {
                format!("{lo:.2}-{hi:.2} m/s, depending on the rain")
            },
            onsets.len(),
            map_rain.len()
        ),
        _ => "over the (U, rain) map no intensity has an upper rivulet at the highest speed"
            .to_owned(),
    };
    // the map's points below their intensity's onset that hold an upper rivulet all the same
    let mut below = Vec::new();
    for (i, rain) in map.intensities_mm_per_hour.iter().enumerate() {
        let onset = map
            .at_intensity(i)
            .map_err(StayCableError::from)?
            .onset_speed()
            .unwrap_or(f64::INFINITY);
        for (j, speed) in map.speeds.iter().enumerate() {
            if *speed < onset && map.at(i, j).and_then(|p| p.rivulet).is_some() {
                below.push((*speed, *rain));
            }
        }
    }
    let range = |values: &mut dyn Iterator<Item = f64>| {
        values.fold((f64::INFINITY, f64::NEG_INFINITY), |(a, b), v| {
            (a.min(v), b.max(v))
        })
    };
    let map_text = if below.is_empty() {
        map_text + "; below the onsets no point holds one"
    } else {
        let (u_lo, u_hi) = range(&mut below.iter().map(|p| p.0));
        let (r_lo, r_hi) = range(&mut below.iter().map(|p| p.1));
        format!(
            "{map_text}; below the onsets {} points hold one too, at {u_lo:.2}-{u_hi:.2} m/s and \
             {r_lo:.0}-{r_hi:.0} mm/h (an island of the map, not explained)",
            below.len()
        )
    };
    // the stability-index plot's boundary, always on its axis
    let guides = stability_boundary_guides(&s::FILM_GUIDES);
    let mut files = vec![
        load.write(out)?,
        profiles.write(out)?,
        rivulets.write(out)?,
        upper.write(out)?,
        map_table.write(out)?,
        guides.write(out)?,
    ];
    files.push(sidecar(
        inputs,
        out,
        "film",
        &files,
        &json!({
            "rain_mm_per_h": intensity, "inclination_deg": inclination_deg,
            "station_m": station, "supply": result.supply, "water": result.water,
            "load_speed_mps": result.load_speed, "averaging": study.averaging,
            "load_points": study.load_points, "steady": study.steady,
            "air_kinematic_viscosity_m2_per_s": stay_cable::experiments::film::AIR_KINEMATIC_VISCOSITY,
            "pressure_drag": result.load.pressure_drag,
            "pressure_impulse_drag_difference": result.load.drag_difference,
        }),
    )?);
    let curve =
        stay_cable::film::UpperRivulets::from_films(&result.films).map_err(StayCableError::from)?;
    let onset = curve
        .onset_speed()
        .and_then(|u| curve.points().iter().find(|p| p.speed >= u));
    let onset = match onset {
        Some(p) => format!(
            "an upper rivulet at every computed speed from {:.1} m/s (Fr = {:.3}); the frictionless phi0(U) of the assumed mass beside it in film_upper_angle",
            p.speed, p.froude
        ),
        None => "no upper rivulet at the highest computed speed".to_owned(),
    };
    Ok(FigureOutcome::computed(
        files,
        vec![
            format!(
                "film of {intensity} mm/h ({:.3} mm, {:.3} kg/m): upper rivulet {} (the paper assumes 0.254 kg/m; docs/film.md)",
                1e3 * result.supply.mean_thickness,
                result.supply.water_per_length,
                summary.join("; ")
            ),
            onset,
            map_text,
        ],
    ))
}
