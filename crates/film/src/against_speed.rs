//! The steady film of a section against the wind speed, and its upper rivulet as the rivulet of
//! the linear model: phi0(U) and m_r(U) from the rain instead of an assumption.
//!
//! At each speed U the mean load ([`MeanLoad`]) is scaled to U, the film starts uniform with the
//! rain's water (h0 from [`crate::supply`]) and runs to its steady state; its rivulets are read
//! off the profile ([`mod@crate::rivulets`]). The Froude number of a speed is
//!
//! ```text
//!   Fr = rho_a U^2 / (rho_w g R),   g the gravity in the section's plane.
//! ```
//!
//! [`UpperRivulets`] keeps, per speed, the upper rivulet (0 < phi < pi) holding the most water
//! and gives it between the computed speeds: linearly interpolated where both neighbours hold an
//! upper rivulet, none where neither does, and where only one does, the nearer neighbour's state
//! (a tie goes to the one with the rivulet). So an onset is resolved to half the speed step,
//! with the rivulet's side of the step counted as formed.

use rayon::prelude::*;
use serde::{Deserialize, Serialize};

use crate::error::{FilmError, Result};
use crate::mean_load::{Air, MeanLoad};
use crate::params::{FilmParams, NumericsParams};
use crate::rivulets::{Rivulet, rivulets};
use crate::solver::{FilmSolver, FilmState};
use crate::supply::RainSupply;

/// How each steady film is computed and read.
#[derive(Debug, Clone, Copy, PartialEq, Serialize, Deserialize)]
pub struct SteadyParams {
    /// The solver's numerics (cells, precursor, steps).
    pub numerics: NumericsParams,
    /// Fourier harmonics of the fitted load.
    pub harmonics: usize,
    /// The relative rate of change max|dh/dt| / max h below which a film is steady, 1/s.
    pub steady_tolerance: f64,
    /// The longest film time run before giving up on a steady state, s.
    pub max_time: f64,
    /// A rivulet's peak stands at least this many times above its base film.
    pub prominence: f64,
    /// And at least this many times the uniform film it formed from (the rain's h0): water
    /// gathered thicker than the rain laid it down, not a trace bump on the drained precursor.
    pub min_peak_to_film: f64,
    /// Whether the wall shear loads the film (else the pressure alone).
    pub with_shear: bool,
}

impl Default for SteadyParams {
    /// 256 cells, 12 harmonics, steady at 1e-4 1/s within 1200 s, rivulets at least twice their
    /// base and at least as thick as the starting film, pressure and shear.
    fn default() -> Self {
        Self {
            numerics: NumericsParams::default(),
            harmonics: 12,
            steady_tolerance: 1e-4,
            max_time: 1200.0,
            prominence: 2.0,
            min_peak_to_film: 1.0,
            with_shear: true,
        }
    }
}

/// The film at one wind speed.
#[derive(Debug, Clone, PartialEq, Serialize, Deserialize)]
pub struct FilmAtSpeed {
    /// Wind speed U, m/s.
    pub speed: f64,
    /// The Froude number rho_a U^2 / (rho_w g R), g the in-plane gravity.
    pub froude: f64,
    /// The steady (or last) film.
    pub state: FilmState,
    /// Whether it reached the steady tolerance within the longest time.
    pub steady: bool,
    /// Its rivulets ([`SteadyParams::prominence`], [`SteadyParams::min_peak_to_film`]), in order
    /// of angle.
    pub rivulets: Vec<Rivulet>,
}

/// Whether a rivulet stands on the upper side of the section (0 < phi < pi).
pub fn is_upper(rivulet: &Rivulet) -> bool {
    rivulet.angle > 0.0 && rivulet.angle < std::f64::consts::PI
}

impl FilmAtSpeed {
    /// The rivulet on the upper side holding the most water, if any.
    pub fn upper_rivulet(&self) -> Option<&Rivulet> {
        upper_of(&self.rivulets)
    }
}

/// Of `rivulets`, the one on the upper side holding the most water, if any.
pub fn upper_of(rivulets: &[Rivulet]) -> Option<&Rivulet> {
    rivulets
        .iter()
        .filter(|r| is_upper(r))
        .max_by(|a, b| a.mass_per_length.total_cmp(&b.mass_per_length))
}

/// The rivulets of `state` on the section of `water` by the rules of `params`: standing
/// [`SteadyParams::prominence`] times above their base and [`SteadyParams::min_peak_to_film`]
/// times above the uniform film `h0` (m) the water formed from, in order of angle.
pub fn film_rivulets(
    state: &FilmState,
    water: &FilmParams,
    params: &SteadyParams,
    h0: f64,
) -> Vec<Rivulet> {
    rivulets(state, water.water_density, water.radius, params.prominence)
        .into_iter()
        .filter(|r| r.peak_thickness >= params.min_peak_to_film * h0)
        .collect()
}

/// The steady film at `speed` (m/s) on the section of `water` (its radius and in-plane
/// gravity), started uniform at `thickness` (m, raised to the precursor if thinner), under
/// `load` in `air`.
///
/// # Errors
/// [`FilmError::InvalidParameter`] for a bad speed or parameter; [`FilmError::NoConvergence`]
/// from the solver.
pub fn steady_film(
    load: &MeanLoad,
    air: Air,
    water: &FilmParams,
    thickness: f64,
    speed: f64,
    params: &SteadyParams,
) -> Result<FilmAtSpeed> {
    let loading = load.loading(
        speed,
        2.0 * water.radius,
        air,
        params.harmonics,
        params.with_shear,
    )?;
    let solver = FilmSolver::new(*water, params.numerics, &loading)?;
    let h0 = thickness.max(params.numerics.precursor);
    let start = solver.uniform(h0)?;
    let (state, steady) = solver.run_to_steady(start, params.steady_tolerance, params.max_time)?;
    let found = film_rivulets(&state, water, params, h0);
    Ok(FilmAtSpeed {
        speed,
        froude: air.density * speed * speed / (water.water_density * water.gravity * water.radius),
        state,
        steady,
        rivulets: found,
    })
}

/// [`steady_film`] at each of `speeds`, in parallel, in the order given.
///
/// # Errors
/// As [`steady_film`], the first failing speed's.
pub fn films_against_speed(
    load: &MeanLoad,
    air: Air,
    water: &FilmParams,
    thickness: f64,
    speeds: &[f64],
    params: &SteadyParams,
) -> Result<Vec<FilmAtSpeed>> {
    speeds
        .par_iter()
        .map(|&speed| steady_film(load, air, water, thickness, speed, params))
        .collect()
}

/// The upper rivulet at one computed speed.
#[derive(Debug, Clone, Copy, PartialEq, Serialize, Deserialize)]
pub struct UpperRivuletPoint {
    /// Wind speed U, m/s.
    pub speed: f64,
    /// The Froude number at U.
    pub froude: f64,
    /// Whether the film was steady.
    pub steady: bool,
    /// The upper rivulet holding the most water, if any.
    pub rivulet: Option<Rivulet>,
}

impl UpperRivuletPoint {
    /// The upper rivulet of `film`.
    pub fn of(film: &FilmAtSpeed) -> Self {
        Self {
            speed: film.speed,
            froude: film.froude,
            steady: film.steady,
            rivulet: film.upper_rivulet().copied(),
        }
    }
}

/// The rivulet the linear model takes at a speed: its angle and its water.
#[derive(Debug, Clone, Copy, PartialEq, Serialize, Deserialize)]
pub struct RivuletAt {
    /// phi0, rad (0 < phi0 < pi).
    pub angle: f64,
    /// m_r, kg/m.
    pub mass_per_length: f64,
}

impl From<&Rivulet> for RivuletAt {
    fn from(r: &Rivulet) -> Self {
        Self {
            angle: r.angle,
            mass_per_length: r.mass_per_length,
        }
    }
}

/// The upper rivulet against the wind speed (module docs for the rule between speeds).
#[derive(Debug, Clone, PartialEq, Serialize, Deserialize)]
pub struct UpperRivulets {
    points: Vec<UpperRivuletPoint>,
}

impl UpperRivulets {
    /// The upper rivulets of `films`.
    ///
    /// # Errors
    /// [`FilmError::SpeedGrid`] unless the speeds increase strictly and there is at least one.
    pub fn from_films(films: &[FilmAtSpeed]) -> Result<Self> {
        Self::from_points(films.iter().map(UpperRivuletPoint::of).collect())
    }

    /// The curve of computed `points`.
    ///
    /// # Errors
    /// [`FilmError::SpeedGrid`] unless the speeds increase strictly and there is at least one.
    pub fn from_points(points: Vec<UpperRivuletPoint>) -> Result<Self> {
        if let Some(i) = (1..points.len()).find(|&i| points[i].speed <= points[i - 1].speed) {
            return Err(FilmError::SpeedGrid {
                index: i,
                speed: points[i].speed,
                expected: "speeds increasing strictly",
            });
        }
        if points.is_empty() {
            return Err(FilmError::SpeedGrid {
                index: 0,
                speed: f64::NAN,
                expected: "at least one speed",
            });
        }
        Ok(Self { points })
    }

    /// The computed speeds and their rivulets, in order of speed.
    pub fn points(&self) -> &[UpperRivuletPoint] {
        &self.points
    }

    /// The speeds computed, m/s: (lowest, highest).
    pub fn speed_range(&self) -> (f64, f64) {
        (
            self.points[0].speed,
            self.points[self.points.len() - 1].speed,
        )
    }

    /// The upper rivulet at `speed` (m/s), `None` where the film has none.
    ///
    /// # Errors
    /// [`FilmError::SpeedOutsideCurve`] outside the computed speeds.
    pub fn at(&self, speed: f64) -> Result<Option<RivuletAt>> {
        let (lo, hi) = self.speed_range();
        if !(speed >= lo && speed <= hi) {
            return Err(FilmError::SpeedOutsideCurve {
                speed,
                lowest: lo,
                highest: hi,
            });
        }
        if self.points.len() == 1 {
            return Ok(self.points[0].rivulet.as_ref().map(RivuletAt::from));
        }
        // the first point at or above the speed (at least the second: lo <= speed <= hi)
        let upper = self.points.partition_point(|p| p.speed < speed).max(1);
        let right = &self.points[upper];
        let left = &self.points[upper - 1];
        let t = (speed - left.speed) / (right.speed - left.speed);
        Ok(match (&left.rivulet, &right.rivulet) {
            (Some(a), Some(b)) => Some(RivuletAt {
                angle: a.angle + t * (b.angle - a.angle),
                mass_per_length: a.mass_per_length + t * (b.mass_per_length - a.mass_per_length),
            }),
            (None, None) => None,
            (Some(a), None) => (t <= 0.5).then(|| RivuletAt::from(a)),
            (None, Some(b)) => (t >= 0.5).then(|| RivuletAt::from(b)),
        })
    }

    /// The ranges [U_a, U_b] of consecutive computed speeds holding an upper rivulet, m/s.
    pub fn ranges(&self) -> Vec<(f64, f64)> {
        let mut ranges: Vec<(f64, f64)> = Vec::new();
        let mut open = false;
        for p in &self.points {
            match (p.rivulet.is_some(), open, ranges.last_mut()) {
                (true, true, Some(last)) => last.1 = p.speed,
                (true, _, _) => {
                    ranges.push((p.speed, p.speed));
                    open = true;
                }
                (false, _, _) => open = false,
            }
        }
        ranges
    }

    /// The lowest computed speed from which every higher computed speed holds an upper rivulet
    /// (`None` if the highest does not), m/s.
    pub fn onset_speed(&self) -> Option<f64> {
        let last_without = self.points.iter().rposition(|p| p.rivulet.is_none());
        match last_without {
            None => Some(self.points[0].speed),
            Some(i) => self.points.get(i + 1).map(|p| p.speed),
        }
    }
}

/// The upper rivulet over a grid of wind speeds and rain intensities (one section, one station).
#[derive(Debug, Clone, PartialEq, Serialize, Deserialize)]
pub struct RainMap {
    /// Wind speeds, m/s.
    pub speeds: Vec<f64>,
    /// Rain intensities, mm/h.
    pub intensities_mm_per_hour: Vec<f64>,
    /// The upper rivulet at each (intensity, speed), intensity-major:
    /// `points[i * speeds.len() + j]` is intensity i at speed j.
    pub points: Vec<UpperRivuletPoint>,
}

impl RainMap {
    /// The upper rivulet against the speed at intensity index `i`.
    ///
    /// # Errors
    /// [`FilmError::SpeedGrid`] for an index past the intensities or a speed grid that does not
    /// increase.
    pub fn at_intensity(&self, i: usize) -> Result<UpperRivulets> {
        let n = self.speeds.len();
        let row = self.points.get(i * n..(i + 1) * n).unwrap_or(&[]);
        UpperRivulets::from_points(row.to_vec())
    }

    /// The point at intensity index `i` and speed index `j`.
    pub fn at(&self, i: usize, j: usize) -> Option<&UpperRivuletPoint> {
        (j < self.speeds.len())
            .then(|| self.points.get(i * self.speeds.len() + j))
            .flatten()
    }
}

/// The steady film's upper rivulet at every (rain intensity, wind speed) of the grid, on the
/// section of `water` at `station` (m) along a cable inclined at `inclination` (rad), all
/// points in parallel.
///
/// # Errors
/// As [`RainSupply::new`] for an intensity, station or inclination, and as [`steady_film`].
#[allow(clippy::too_many_arguments)]
pub fn rain_map(
    load: &MeanLoad,
    air: Air,
    water: &FilmParams,
    inclination: f64,
    station: f64,
    speeds: &[f64],
    intensities_mm_per_hour: &[f64],
    params: &SteadyParams,
) -> Result<RainMap> {
    let thicknesses = intensities_mm_per_hour
        .iter()
        .map(|&i| {
            Ok(RainSupply::new(i, inclination, station)?
                .film(water)?
                .mean_thickness)
        })
        .collect::<Result<Vec<f64>>>()?;
    let cells: Vec<(f64, f64)> = thicknesses
        .iter()
        .flat_map(|&h| speeds.iter().map(move |&u| (h, u)))
        .collect();
    let points = cells
        .par_iter()
        .map(|&(h, u)| {
            Ok(UpperRivuletPoint::of(&steady_film(
                load, air, water, h, u, params,
            )?))
        })
        .collect::<Result<Vec<_>>>()?;
    Ok(RainMap {
        speeds: speeds.to_vec(),
        intensities_mm_per_hour: intensities_mm_per_hour.to_vec(),
        points,
    })
}
