//! Where the film's air load comes from: the vortex method's plain cylinder (embedded, the
//! default), a measured mean C_p distribution with or without a wall shear, or a user's table.
//!
//! The film is loaded by p_a = q C_p(phi) and tau_a = q (c_f sqrt(Re_D))(phi) / sqrt(U D / nu_a)
//! (`film::mean_load`). A measured distribution gives C_p only, from the front stagnation point
//! over one side (`aero_data::measured::cp_distributions`, every set tagged with its source and
//! how it was read); the mean flow past a plain cylinder is symmetric, so the other side is its
//! mirror, C_p(2 pi - theta) = C_p(theta). Its wall shear is taken from another table where one is
//! given (the vortex method's Thwaites shear: without a shear no upper rivulet forms under
//! either measured distribution, docs/film.md), or is zero.
//!
//! The load atlas of the default set (`aero_data::defaults::VORTEX_DEFAULT_LOAD_ATLAS_CSV`) gives
//! the vortex method's mean C_p and wall shear with the rivulet on the body at each of its angles
//! ([`atlas_load`]), at the polar angles of the body's surface points.
//!
//! A load is named in one word for the command line and Python ([`named_mean_load`]):
//! `vortex`, `measured:SET` (the set's C_p with the vortex method's shear), or `atlas:PHI` (the
//! atlas at the rivulet angle PHI, degrees); anything else is a file in the format of
//! `film::MeanLoad::from_csv`, which [`mean_load`] reads.

use std::f64::consts::TAU;

use film::MeanLoad;

use crate::error::{Result, StayCableError};

/// The name of the embedded load of the vortex method's plain cylinder.
pub const VORTEX_LOAD: &str = "vortex";
/// The prefix of a measured set's name: `measured:norberg1994_mesnardo`.
pub const MEASURED_PREFIX: &str = "measured:";
/// The prefix of an atlas angle's name: `atlas:60`.
pub const ATLAS_PREFIX: &str = "atlas:";

/// The load `name` names: `vortex`, `measured:SET`, or else a mean-load CSV file of that path
/// (`film::MeanLoad::from_csv`: phi_deg, C_p and, optionally, cf_sqrt_Re_D; `#` lines its
/// provenance).
///
/// # Errors
/// [`StayCableError::MeanLoadFile`] for a file that cannot be read,
/// [`StayCableError::MeanLoadTable`] for one that does not parse, and as [`named_mean_load`].
pub fn mean_load(name: &str) -> Result<MeanLoad> {
    if let Some(load) = named_mean_load(name)? {
        return Ok(load);
    }
    let text = std::fs::read_to_string(name).map_err(|source| StayCableError::MeanLoadFile {
        path: name.into(),
        source,
    })?;
    MeanLoad::from_csv(&text).map_err(|source| StayCableError::MeanLoadTable {
        path: name.into(),
        source,
    })
}

/// The load named `name`: `vortex` or `measured:SET`; `None` for any other name (a file path,
/// which [`mean_load`] reads).
///
/// # Errors
/// [`StayCableError::UnknownMeasuredSet`] for a set the measured data do not hold; the embedded
/// tables failing to parse (a build defect).
pub fn named_mean_load(name: &str) -> Result<Option<MeanLoad>> {
    if name == VORTEX_LOAD {
        return Ok(Some(film::reference::vortex_mean_load_table()?));
    }
    if let Some(set) = name.strip_prefix(MEASURED_PREFIX) {
        let shear = film::reference::vortex_mean_load_table()?;
        return measured_pressure_load(set, Some(&shear)).map(Some);
    }
    match name.strip_prefix(ATLAS_PREFIX) {
        Some(angle) => {
            let phi_deg =
                angle
                    .trim()
                    .parse::<f64>()
                    .map_err(|_| StayCableError::UnknownAtlasAngle {
                        given: angle.to_owned(),
                        known: atlas_angles_text(),
                    })?;
            atlas_load(phi_deg).map(Some)
        }
        None => Ok(None),
    }
}

/// One row of the atlas: rivulet angle, surface angle (deg), C_p, c_f sqrt(Re_D).
fn atlas_rows() -> Vec<[f64; 4]> {
    let text = aero_data::defaults::VORTEX_DEFAULT_LOAD_ATLAS_CSV;
    let mut lines = text.lines().filter(|l| !l.starts_with('#'));
    let header: Vec<&str> = lines.next().unwrap_or("").split(',').collect();
    let column = |name: &str| header.iter().position(|h| *h == name);
    let index = [
        column("rivulet_phi_deg"),
        column("surface_angle_deg"),
        column("C_p"),
        column("cf_sqrt_Re_D"),
    ];
    lines
        .filter_map(|line| {
            let cells: Vec<&str> = line.split(',').collect();
            let mut row = [0.0; 4];
            for (slot, i) in row.iter_mut().zip(index) {
                *slot = cells.get(i?)?.parse().ok()?;
            }
            Some(row)
        })
        .collect()
}

/// The atlas's rivulet angles, degrees, in increasing order.
pub fn atlas_angles_deg() -> Vec<f64> {
    let mut angles: Vec<f64> = atlas_rows().iter().map(|r| r[0]).collect();
    angles.sort_by(f64::total_cmp);
    angles.dedup();
    angles
}

/// The atlas's rivulet angles in words.
fn atlas_angles_text() -> String {
    let angles = atlas_angles_deg();
    match (angles.first(), angles.last()) {
        (Some(a), Some(b)) => format!("{a} to {b} degrees in steps of the default set"),
        _ => "none".to_owned(),
    }
}

/// The atlas's mean load at the rivulet angle `phi_deg` (one of its angles), at the polar
/// angles of the body's surface points.
///
/// # Errors
/// [`StayCableError::UnknownAtlasAngle`] for an angle the atlas does not hold.
pub fn atlas_load(phi_deg: f64) -> Result<MeanLoad> {
    let rows: Vec<[f64; 4]> = atlas_rows()
        .into_iter()
        .filter(|r| (r[0] - phi_deg).abs() < 1e-9)
        .collect();
    if rows.is_empty() {
        return Err(StayCableError::UnknownAtlasAngle {
            given: phi_deg.to_string(),
            known: atlas_angles_text(),
        });
    }
    Ok(MeanLoad::new(
        rows.iter().map(|r| r[1].to_radians()).collect(),
        rows.iter().map(|r| r[2]).collect(),
        rows.iter().map(|r| r[3]).collect(),
        format!(
            "the default set's load atlas (vortex method, rivulet on the body at {phi_deg} \
             degrees; crates/aero-data/data/vortex-hr0.2-phistar35-load-atlas.csv)"
        ),
    )?)
}

/// The measured set `set`'s mean C_p, mirrored onto the other side, with the wall shear of
/// `shear` interpolated at its angles (linearly, round the circle) or none.
///
/// # Errors
/// [`StayCableError::UnknownMeasuredSet`]; the measured data failing to parse (a build defect).
pub fn measured_pressure_load(set: &str, shear: Option<&MeanLoad>) -> Result<MeanLoad> {
    let points: Vec<_> = aero_data::measured::cp_distributions()?
        .into_iter()
        .filter(|p| p.set == set)
        .collect();
    let Some(first) = points.first() else {
        let mut known: Vec<String> = aero_data::measured::cp_distributions()?
            .into_iter()
            .map(|p| p.set)
            .collect();
        known.dedup();
        return Err(StayCableError::UnknownMeasuredSet {
            set: set.to_owned(),
            known: known.join(", "),
        });
    };
    // one side as measured, the other its mirror (an angle on the axis once)
    let mut one_side: Vec<(f64, f64)> = points
        .iter()
        .map(|p| (p.angle, p.pressure_coefficient))
        .collect();
    one_side.sort_by(|a, b| a.0.total_cmp(&b.0));
    let on_axis = |phi: f64| phi.abs() < 1e-9 || (phi - TAU / 2.0).abs() < 1e-9;
    let mirrored = one_side
        .iter()
        .rev()
        .filter(|(phi, _)| !on_axis(*phi))
        .map(|&(phi, cp)| (TAU - phi, cp));
    let table: Vec<(f64, f64)> = one_side.iter().copied().chain(mirrored).collect();
    let angles: Vec<f64> = table.iter().map(|p| p.0).collect();
    let pressure: Vec<f64> = table.iter().map(|p| p.1).collect();
    let (wall_shear, shear_words) = match shear {
        Some(s) => (
            angles
                .iter()
                .map(|&phi| periodic_interpolation(s, phi))
                .collect(),
            format!("wall shear interpolated from: {}", s.provenance()),
        ),
        None => (vec![0.0; angles.len()], "no wall shear".to_owned()),
    };
    let provenance = format!(
        "measured mean C_p, set {set}: {} at Re = {}, read at {} ({}), mirrored onto the other \
         side; {shear_words}",
        first.source,
        first.reynolds_number,
        first.read_where,
        first.how_read.words(),
    );
    Ok(MeanLoad::new(angles, pressure, wall_shear, provenance)?)
}

/// The scaled wall shear of `load` at `phi` (rad), linear between its angles round the circle.
fn periodic_interpolation(load: &MeanLoad, phi: f64) -> f64 {
    let (angles, values) = (load.angles(), load.scaled_wall_shear());
    let mut order: Vec<usize> = (0..angles.len()).collect();
    order.sort_by(|&a, &b| {
        angles[a]
            .rem_euclid(TAU)
            .total_cmp(&angles[b].rem_euclid(TAU))
    });
    let at = |k: usize| (angles[order[k]].rem_euclid(TAU), values[order[k]]);
    let phi = phi.rem_euclid(TAU);
    let n = order.len();
    for k in 0..n {
        let (a, va) = at(k);
        let (b, vb) = if k + 1 < n {
            at(k + 1)
        } else {
            let (b, vb) = at(0);
            (b + TAU, vb)
        };
        // phi in [a, b], or past the last angle towards the first one round the circle
        for p in [phi, phi + TAU] {
            if p >= a && p <= b {
                let w = if b > a { (p - a) / (b - a) } else { 0.0 };
                return va + w * (vb - va);
            }
        }
    }
    values.first().copied().unwrap_or(0.0)
}
