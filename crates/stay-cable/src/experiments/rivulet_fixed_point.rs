//! The self-consistent rivulet: the film under the mean flow of the body whose rivulet it forms,
//! coupled both ways through the load atlas.
//!
//! With the rivulet on the body at the angle phi, the vortex method's mean surface pressure and
//! wall shear are the atlas's load at phi (`aero_data::defaults::VORTEX_DEFAULT_LOAD_ATLAS_CSV`,
//! [`super::film_load::atlas_load`]). Under that load, at the wind speed U and in the rain's
//! supply, the steady film forms its upper rivulet at phi'(phi) holding m'(phi) (the same solver
//! as [`super::film`]: `film::steady_film`, the rivulet holding the most water on the upper side).
//! A rivulet that sits where it forms is a fixed point of that map,
//!
//! ```text
//!     phi* = phi'(phi*),
//! ```
//!
//! found between two neighbouring atlas angles phi_k < phi_(k+1) where g = phi' - phi changes
//! sign, at the zero of the straight line through (phi_k, g_k) and (phi_(k+1), g_(k+1)). It is
//! stable (the iteration phi -> phi' returns to it) when the map's slope there,
//! s = (phi'_(k+1) - phi'_k) / (phi_(k+1) - phi_k), has |s| < 1. Its water m* is interpolated
//! on the same line; Lambda with it is the linear model's at phi0 = phi*, m_r = m*
//! ([`super::film::stability_with_film_rivulet`]).
//!
//! Where the film's rivulet stands on the body's to within one of its cells (|phi' - phi| at
//! most 2 pi / cells), the map is neutral to the film's resolution: the angle is *held*, and a
//! run of two or more held atlas angles is a held range, every angle of which is
//! self-consistent. A sign
//! change of g inside a held range is below the resolution and is not reported as a fixed
//! point; one with a bracketing |g| above it is.
//!
//! The load of a body with a rivulet has a narrow suction well at the rivulet's crest; the film
//! sees it through a Fourier series of the load, so the study uses 24 harmonics (the plain
//! cylinder's 12 smooth that well away; the atlas's 72 angles carry up to 36).
//!
//! What this leaves out, stated where the result is reported: the atlas was computed with the
//! default set's rivulet (height h_r = 0.2 R of the paper's map), not with the film's (its peak
//! height over the radius is reported beside it); phi* is located to the resolution of the
//! atlas's angles (5 degrees) by linear interpolation; the atlas's intervals are not carried into
//! phi*.

use film::{Air, FilmParams, Rivulet, SteadyParams, films_against_speed};
use rayon::prelude::*;

use super::film::stability_with_film_rivulet;
use super::film_load::{atlas_angles_deg, atlas_load};
use crate::error::{Result, StayCableError};
use crate::scenario::Scenario;
use film::RainSupply;

/// What to compute.
#[derive(Debug, Clone, PartialEq)]
pub struct FixedPointStudy {
    /// Wind speeds, m/s.
    pub speeds: Vec<f64>,
    /// The rain and the section's place on the cable.
    pub rain: RainSupply,
    /// The atlas angles searched, degrees, in increasing order (each one the atlas holds).
    pub body_angles_deg: Vec<f64>,
    /// How each steady film is computed.
    pub steady: SteadyParams,
}

/// The atlas angles over which an upper rivulet can stand and act as the paper's: 20 to 120
/// degrees from the wind (the default set's range of phi0 and beyond both of its ends).
pub const SEARCHED_ANGLES_DEG: (f64, f64) = (20.0, 120.0);

/// The Fourier harmonics of the atlas's loads (module docs).
pub const LOAD_HARMONICS: usize = 24;

impl FixedPointStudy {
    /// `rain` at `speeds` m/s, over the atlas's angles in [`SEARCHED_ANGLES_DEG`], with the
    /// default steady films but [`LOAD_HARMONICS`] harmonics of the load.
    pub fn new(speeds: Vec<f64>, rain: RainSupply) -> Self {
        let (lo, hi) = SEARCHED_ANGLES_DEG;
        Self {
            speeds,
            rain,
            body_angles_deg: atlas_angles_deg()
                .into_iter()
                .filter(|a| (lo..=hi).contains(a))
                .collect(),
            steady: SteadyParams {
                harmonics: LOAD_HARMONICS,
                ..SteadyParams::default()
            },
        }
    }
}

/// The film under the body's rivulet at one atlas angle.
#[derive(Debug, Clone, Copy, PartialEq)]
pub struct MapPoint {
    /// The body's rivulet angle phi, rad.
    pub body_angle: f64,
    /// The film's upper rivulet under the load of that body; `None` where the film forms none.
    pub film: Option<Rivulet>,
    /// Lambda of the linear model with the film's rivulet (its angle and water) at R_c = 0.
    pub stability_index: Option<f64>,
}

impl MapPoint {
    /// phi' - phi, rad, where the film forms a rivulet.
    pub fn moved_by(&self) -> Option<f64> {
        self.film.map(|f| f.angle - self.body_angle)
    }

    /// Whether the film's rivulet stands on the body's within `resolution` (rad).
    pub fn is_held(&self, resolution: f64) -> bool {
        self.moved_by().is_some_and(|g| g.abs() <= resolution)
    }
}

/// A run of at least two neighbouring atlas angles that all hold the rivulet (a single held
/// angle between moved ones is a sign change of g, reported as a fixed point where it is one).
#[derive(Debug, Clone, Copy, PartialEq)]
pub struct HeldRange {
    /// Its first angle, rad.
    pub from: f64,
    /// Its last angle, rad.
    pub to: f64,
    /// The smallest and largest Lambda with the film's rivulet over it.
    pub stability_index: (f64, f64),
    /// The least and most water of the film's rivulet over it, kg/m.
    pub water: (f64, f64),
}

/// A rivulet that sits where it forms.
#[derive(Debug, Clone, Copy, PartialEq)]
pub struct FixedPoint {
    /// phi*, rad.
    pub angle: f64,
    /// The film's water in the rivulet there, kg/m.
    pub mass_per_length: f64,
    /// The film rivulet's peak height above its base film over the cable radius there.
    pub height_over_radius: f64,
    /// d phi' / d phi across the two atlas angles that bracket it.
    pub slope: f64,
    /// Lambda of the linear model with this rivulet at R_c = 0.
    pub stability_index: f64,
}

impl FixedPoint {
    /// Whether the iteration phi -> phi'(phi) returns to it (|slope| < 1).
    pub fn is_stable(&self) -> bool {
        self.slope.abs() < 1.0
    }
}

/// The map phi -> phi'(phi) at one wind speed, its held ranges and its resolved fixed points.
#[derive(Debug, Clone, PartialEq)]
pub struct RivuletMap {
    /// Wind speed U, m/s.
    pub speed: f64,
    /// The film's angular resolution (one cell), rad.
    pub resolution: f64,
    /// One point per atlas angle searched, in increasing angle.
    pub points: Vec<MapPoint>,
    /// The runs of held angles, in increasing angle.
    pub held: Vec<HeldRange>,
    /// The fixed points resolved outside the held ranges, in increasing angle.
    pub fixed_points: Vec<FixedPoint>,
}

impl RivuletMap {
    /// The held range that contains `phi` (rad), if any.
    pub fn held_range_at(&self, phi: f64) -> Option<&HeldRange> {
        self.held.iter().find(|h| (h.from..=h.to).contains(&phi))
    }

    /// The film's water (kg/m) and Lambda with its rivulet at the body angle `phi` (rad) of a
    /// held range, linear between the two atlas angles that bracket it; `None` outside the held
    /// ranges.
    pub fn held_at(&self, phi: f64) -> Option<(f64, f64)> {
        self.held_range_at(phi)?;
        let pair = self
            .points
            .windows(2)
            .find(|w| (w[0].body_angle..=w[1].body_angle).contains(&phi))?;
        let (a, b) = (&pair[0], &pair[1]);
        let (fa, fb) = (a.film?, b.film?);
        let w = (phi - a.body_angle) / (b.body_angle - a.body_angle);
        let (la, lb) = (a.stability_index?, b.stability_index?);
        Some((between(&fa, &fb, w).mass_per_length, la + w * (lb - la)))
    }
}

/// The film's rivulet map at every speed of `study` on the scenario's section (its radius and
/// air density; the inclination is the rain's), and its fixed points.
///
/// # Errors
/// [`StayCableError::InvalidParameter`] for a speed that is not positive or no atlas angle to
/// search; [`StayCableError::UnknownAtlasAngle`] for an angle the atlas does not hold; the film's
/// and the linear model's errors.
pub fn self_consistent_rivulets(
    scenario: &Scenario,
    study: &FixedPointStudy,
) -> Result<Vec<RivuletMap>> {
    if let Some(&bad) = study.speeds.iter().find(|u| !(u.is_finite() && **u > 0.0)) {
        return Err(StayCableError::InvalidParameter {
            name: "fixed-point study wind speed (m/s)",
            value: bad,
            requirement: "finite and > 0",
        });
    }
    if study.body_angles_deg.len() < 2 {
        return Err(StayCableError::InvalidParameter {
            name: "number of atlas angles searched",
            value: study.body_angles_deg.len() as f64,
            requirement: "at least 2",
        });
    }
    let cable = scenario.cable();
    let water = FilmParams::on_cable(cable.radius(), study.rain.inclination);
    let supply = study.rain.film(&water)?;
    let air = Air::with_density(cable.air_density);
    // one film per (angle, speed): the angles in parallel, and the speeds of an angle
    let by_angle: Vec<(f64, Vec<film::FilmAtSpeed>)> = study
        .body_angles_deg
        .par_iter()
        .map(|&phi_deg| {
            let load = atlas_load(phi_deg)?;
            let films = films_against_speed(
                &load,
                air,
                &water,
                supply.mean_thickness,
                &study.speeds,
                &study.steady,
            )?;
            Ok((phi_deg.to_radians(), films))
        })
        .collect::<Result<_>>()?;
    let resolution = std::f64::consts::TAU / study.steady.numerics.cells as f64;
    let lambda = |speed: f64, rivulet: &Rivulet| {
        stability_with_film_rivulet(scenario, &water, speed, rivulet)
    };
    study
        .speeds
        .iter()
        .enumerate()
        .map(|(j, &speed)| {
            let points: Vec<MapPoint> = by_angle
                .iter()
                .map(|(phi, films)| {
                    let film = films[j].upper_rivulet().copied();
                    Ok(MapPoint {
                        body_angle: *phi,
                        film,
                        stability_index: film.map(|f| lambda(speed, &f)).transpose()?,
                    })
                })
                .collect::<Result<_>>()?;
            let fixed_points = fixed_points(&points, resolution)
                .into_iter()
                .map(|(rivulet, slope)| {
                    Ok(FixedPoint {
                        angle: rivulet.angle,
                        mass_per_length: rivulet.mass_per_length,
                        height_over_radius: (rivulet.peak_thickness - rivulet.base_thickness)
                            / cable.radius(),
                        slope,
                        stability_index: lambda(speed, &rivulet)?,
                    })
                })
                .collect::<Result<Vec<_>>>()?;
            Ok(RivuletMap {
                speed,
                resolution,
                held: held_ranges(&points, resolution),
                points,
                fixed_points,
            })
        })
        .collect()
}

/// The maximal runs of two or more neighbouring points of `points` that hold the rivulet within
/// `resolution`, with the range of Lambda over each.
fn held_ranges(points: &[MapPoint], resolution: f64) -> Vec<HeldRange> {
    let mut ranges: Vec<HeldRange> = Vec::new();
    let mut open = false;
    for p in points {
        if !p.is_held(resolution) {
            open = false;
            continue;
        }
        let lambda = p.stability_index.unwrap_or(f64::NAN);
        let water = p.film.map_or(f64::NAN, |f| f.mass_per_length);
        match ranges.last_mut() {
            Some(r) if open => {
                r.to = p.body_angle;
                r.stability_index = (
                    r.stability_index.0.min(lambda),
                    r.stability_index.1.max(lambda),
                );
                r.water = (r.water.0.min(water), r.water.1.max(water));
            }
            _ => ranges.push(HeldRange {
                from: p.body_angle,
                to: p.body_angle,
                stability_index: (lambda, lambda),
                water: (water, water),
            }),
        }
        open = true;
    }
    ranges.retain(|r| r.to > r.from);
    ranges
}

/// The rivulet a fraction `w` of the way from `a` to `b`, every field linear.
fn between(a: &Rivulet, b: &Rivulet, w: f64) -> Rivulet {
    let lerp = |p: f64, q: f64| p + w * (q - p);
    Rivulet {
        angle: lerp(a.angle, b.angle),
        peak_thickness: lerp(a.peak_thickness, b.peak_thickness),
        base_thickness: lerp(a.base_thickness, b.base_thickness),
        width: lerp(a.width, b.width),
        mass_per_length: lerp(a.mass_per_length, b.mass_per_length),
    }
}

/// The resolved fixed points of the map `points` (increasing body angle): the film's rivulet
/// there (its angle phi*, where the line of g = phi' - phi through the two neighbours is zero)
/// and the map's slope, where g changes sign, or is zero, between two neighbours that both have
/// a film rivulet and do not both hold it within `resolution`.
fn fixed_points(points: &[MapPoint], resolution: f64) -> Vec<(Rivulet, f64)> {
    let mut found = Vec::new();
    for pair in points.windows(2) {
        let (a, b) = (&pair[0], &pair[1]);
        let (Some(fa), Some(fb)) = (a.film, b.film) else {
            continue;
        };
        if a.is_held(resolution) && b.is_held(resolution) {
            continue;
        }
        let (ga, gb) = (fa.angle - a.body_angle, fb.angle - b.body_angle);
        // a zero at the left end counts once: with the pair it opens, not the one it closes
        let crosses = ga == 0.0 || ((ga < 0.0) != (gb < 0.0) && gb != 0.0);
        if !crosses {
            continue;
        }
        let denominator = ga - gb;
        let w = if denominator.abs() > 0.0 {
            ga / denominator
        } else {
            0.0
        };
        // at the zero of g the film's angle is the body's
        found.push((
            between(&fa, &fb, w),
            (fb.angle - fa.angle) / (b.body_angle - a.body_angle),
        ));
    }
    found
}

/// The film on one section at one speed: its water, air, starting thickness and steady films.
#[derive(Debug, Clone, Copy)]
pub struct SectionFilm<'a> {
    /// The section's water (radius, in-plane gravity).
    pub water: &'a FilmParams,
    /// The air.
    pub air: Air,
    /// The uniform film it starts from, m (the rain's drainage film).
    pub thickness: f64,
    /// How each steady film is computed (the load's harmonics: [`LOAD_HARMONICS`]).
    pub steady: &'a SteadyParams,
}

/// A rivulet carried to where the film under the load of its own body holds it.
#[derive(Debug, Clone, Copy, PartialEq)]
pub struct SettledRivulet {
    /// The film's rivulet there (angle, water, peak and base, width: linear between the atlas
    /// angles that bracket it).
    pub rivulet: Rivulet,
    /// How many times the map moved it before it held (0: held where it started).
    pub moves: usize,
    /// Whether it held within one film cell; `false`: the map left the atlas's angles, formed no
    /// rivulet, or had not settled after [`MAX_MOVES`] moves (the last position is returned).
    pub held: bool,
}

/// The most moves [`settle_rivulet`] makes.
pub const MAX_MOVES: usize = 8;

/// The rivulet that starts at `start` (rad; the one-way film's, say) carried by the map
/// phi -> phi'(phi) at `speed` (m/s) on `film`'s section, phi' interpolated between the two
/// atlas angles that bracket phi (each film computed once), until it holds within one film cell
/// (module docs). `None` where the film under the bracketing bodies forms no upper rivulet.
///
/// # Errors
/// The film's errors; an atlas that fails to parse (a build defect).
pub fn settle_rivulet(
    film: SectionFilm<'_>,
    speed: f64,
    start: f64,
) -> Result<Option<SettledRivulet>> {
    let angles: Vec<f64> = atlas_angles_deg().iter().map(|a| a.to_radians()).collect();
    let resolution = std::f64::consts::TAU / film.steady.numerics.cells as f64;
    let mut computed: Vec<Option<Option<Rivulet>>> = vec![None; angles.len()];
    let mut at = |k: usize| -> Result<Option<Rivulet>> {
        if let Some(done) = computed[k] {
            return Ok(done);
        }
        let load = atlas_load(angles[k].to_degrees())?;
        let steady = film::steady_film(
            &load,
            film.air,
            film.water,
            film.thickness,
            speed,
            film.steady,
        )?;
        let rivulet = steady.upper_rivulet().copied();
        computed[k] = Some(rivulet);
        Ok(rivulet)
    };
    let mut phi = start;
    let mut last = None;
    for moves in 0..=MAX_MOVES {
        let Some(k) = angles.windows(2).position(|w| (w[0]..=w[1]).contains(&phi)) else {
            break;
        };
        let (Some(a), Some(b)) = (at(k)?, at(k + 1)?) else {
            break;
        };
        let rivulet = between(&a, &b, (phi - angles[k]) / (angles[k + 1] - angles[k]));
        let held = (rivulet.angle - phi).abs() <= resolution;
        last = Some(SettledRivulet {
            rivulet,
            moves,
            held,
        });
        if held {
            break;
        }
        phi = rivulet.angle;
    }
    Ok(last)
}

#[cfg(test)]
mod tests {
    use super::{MapPoint, fixed_points, held_ranges};
    use film::Rivulet;

    /// Below any residual of the tests' maps.
    const FINE: f64 = 1e-6;

    fn point(body_deg: f64, film_deg: Option<f64>) -> MapPoint {
        MapPoint {
            body_angle: body_deg.to_radians(),
            film: film_deg.map(|f| Rivulet {
                angle: f.to_radians(),
                peak_thickness: 2e-3,
                base_thickness: 1e-3,
                width: 0.1,
                mass_per_length: f / 1000.0,
            }),
            stability_index: film_deg.map(|f| f / 100.0 - 0.7),
        }
    }

    #[test]
    fn a_contracting_map_has_one_stable_fixed_point_on_its_line() {
        // phi' = 40 + phi / 2 (degrees): phi* = 80, slope 1/2
        let points: Vec<MapPoint> = (0..9)
            .map(|k| {
                let phi = 40.0 + 10.0 * f64::from(k);
                point(phi, Some(40.0 + phi / 2.0))
            })
            .collect();
        let found = fixed_points(&points, FINE);
        assert_eq!(found.len(), 1);
        let (rivulet, slope) = found[0];
        let (angle, mass) = (rivulet.angle, rivulet.mass_per_length);
        let height = (rivulet.peak_thickness - rivulet.base_thickness) / 0.1;
        assert!((angle.to_degrees() - 80.0).abs() < 1e-9);
        assert!((mass - 0.08).abs() < 1e-12);
        assert!((height - 0.01).abs() < 1e-12);
        assert!((slope - 0.5).abs() < 1e-12);
        // held only at phi* itself (a grid angle here): a single angle is no range
        assert!(points[4].is_held(FINE));
        assert!(held_ranges(&points, FINE).is_empty());
    }

    #[test]
    fn an_expanding_map_has_an_unstable_fixed_point_and_gaps_are_not_bridged() {
        // phi' = 2 phi - 70: phi* = 70, slope 2; no film rivulet at 90 and 100
        let film = |phi: f64| (phi < 85.0).then_some(2.0 * phi - 70.0);
        let points: Vec<MapPoint> = [50.0, 60.0, 70.0, 80.0, 90.0, 100.0]
            .into_iter()
            .map(|phi| point(phi, film(phi)))
            .collect();
        let found = fixed_points(&points, FINE);
        assert_eq!(found.len(), 1, "{found:?}");
        assert!((found[0].0.angle.to_degrees() - 70.0).abs() < 1e-9);
        assert!((found[0].1 - 2.0).abs() < 1e-12);
        // a sign change across a missing rivulet is no fixed point
        let points = [
            point(50.0, Some(60.0)),
            point(60.0, None),
            point(70.0, Some(65.0)),
        ];
        assert!(fixed_points(&points, FINE).is_empty());
    }

    #[test]
    fn a_neutral_stretch_is_one_held_range_and_its_sub_resolution_crossings_are_not_fixed_points() {
        // the film within +-0.3 degrees of the body from 40 to 80 degrees, alternating in sign,
        // and moved in from outside it
        let residual = [0.2, -0.3, 0.1, -0.2, 0.3];
        let mut points = vec![point(30.0, Some(45.0))];
        for (k, g) in residual.iter().enumerate() {
            let phi = 40.0 + 10.0 * k as f64;
            points.push(point(phi, Some(phi + g)));
        }
        points.push(point(90.0, Some(70.0)));
        let resolution = 1.4f64.to_radians();
        let held = held_ranges(&points, resolution);
        assert_eq!(held.len(), 1, "{held:?}");
        assert!((held[0].from.to_degrees() - 40.0).abs() < 1e-9);
        assert!((held[0].to.to_degrees() - 80.0).abs() < 1e-9);
        // Lambda over the range: the film's angles 40.2 ... 80.3 through f / 100 - 0.7
        let (lo, hi) = held[0].stability_index;
        assert!(
            (lo - (40.2 / 100.0 - 0.7)).abs() < 1e-12 && (hi - (80.3 / 100.0 - 0.7)).abs() < 1e-12
        );
        // the crossings inside are below the resolution; the map crosses nowhere else resolved
        // (30 -> 45 and 80 -> 80.3 do not change sign against 90 -> 70 ... except at the edge)
        let found = fixed_points(&points, resolution);
        for f in &found {
            let deg = f.0.angle.to_degrees();
            assert!(
                !(40.0..80.0).contains(&deg),
                "a sub-resolution crossing at {deg}"
            );
        }
        // with no resolution every sign change counts
        assert!(fixed_points(&points, FINE).len() >= 4);
    }
}
