//! The rivulet and the cable both ways: the rain's film on the moving section, loaded by the
//! relative wind and by the section's acceleration, and the section driven by the quasi-steady
//! loads at the film's rivulet (docs/film.md, "On the moving cable").
//!
//! The section moves in its plane (X downwind, Y up) on the springs and dampers of eqs. (21)-(22),
//! the rivulet's own equation (23) replaced by the film:
//!
//! ```text
//!   M X'' + c_x X' + k_x X = f_x,        M Y'' + c_y Y' + k_y Y = f_y - M g,
//!   (f_x, f_y) = eq. (28) at alpha^ = phi_f(t) - beta,   R_c = 0,
//! ```
//!
//! phi_f(t) the film's upper rivulet (the one holding the most water on the upper side), M, k_x,
//! k_y, c_x, c_y the scenario's cable with the film's rivulet mass and in-plane gravity (as the
//! linear model's Lambda with the film's rivulet, [`super::film::stability_with_film_rivulet`]).
//! Over each coupling interval [t_k, t_k + T_c] the section takes one classical Runge-Kutta step
//! with phi_f held; the film then takes the interval under
//!
//! * the air's load of the relative wind: the mean load at |U_r| turned by beta (eq. 18, the
//!   stagnation point moving with the relative wind, `film::Rotated`), U_r from the section's
//!   mean velocity over the interval;
//! * the section's mean acceleration over the interval, (v(t_k + T_c) - v(t_k)) / T_c, which in
//!   the section's frame acts on the water as gravity does (`film::FilmSolver::in_moving_frame`).
//!
//! The start: the section at rest at its static equilibrium under the steady loads with the
//! steady film's rivulet (the one-way film under the mean load at U), displaced by
//! `initial_offset`; the film is that steady film.
//!
//! What it leaves out, stated where it is reported: the rivulet's inertia terms of (21)-(22)
//! (m_r R phi'' and m_r R phi'^2, a few 1e-4 of the section's inertia with the film's few
//! hundredths of a kilogram per metre), the film's own inertia (the lubrication equation), the
//! loads' dependence on the rivulet's size (the coefficient set's rivulet), and the vortex
//! method's unsteady load (the film sees the mean flow's).

use cable_coupled::SectionModel;
use cable_linear::quasi_steady::{quasi_steady_loads, relative_wind};
use film::{
    Air, FilmParams, FilmSolver, FilmState, MeanLoad, RainSupply, Rivulet, Rotated, SteadyParams,
    film_rivulets, steady_film, upper_of,
};

use super::film::stability_with_film_rivulet;
use crate::error::{Result, StayCableError, require_finite_positive};
use crate::scenario::Scenario;

/// How the rivulet moves in a run.
#[derive(Debug, Clone, Copy, PartialEq, Eq)]
pub enum RivuletMotion {
    /// Where the film on the moving section puts it (the coupled run).
    Film,
    /// Held at the steady film's angle (the comparison run: the section's quasi-steady galloping
    /// with a fixed rivulet; the film is not stepped).
    Held,
}

/// A run of the film on the moving cable.
#[derive(Debug, Clone, PartialEq)]
pub struct MovingCableStudy {
    /// Wind speed U, m/s.
    pub speed: f64,
    /// The rain whose drainage film the section holds.
    pub rain: RainSupply,
    /// Simulated time, s.
    pub duration: f64,
    /// The coupling interval T_c, s.
    pub coupling_interval: f64,
    /// The section's start off its static equilibrium, (X - X_0, Y - Y_0), m.
    pub initial_offset: [f64; 2],
    /// How the rivulet moves.
    pub rivulet: RivuletMotion,
    /// The film's numerics, its load's harmonics and its rivulet rules.
    pub film: SteadyParams,
}

impl MovingCableStudy {
    /// At `speed` m/s in `rain`: 60 s every 5 ms, the section started 10 mm above its
    /// equilibrium, the film on 512 cells (256 pin a rivulet to its cell, docs/film.md) with the
    /// film rule's 12 harmonics of its load (a plain section's mean load, measured or computed),
    /// the rivulet the film's.
    pub fn new(speed: f64, rain: RainSupply) -> Self {
        let mut film = SteadyParams::default();
        film.numerics.cells = 512;
        Self {
            speed,
            rain,
            duration: 60.0,
            coupling_interval: 0.005,
            initial_offset: [0.0, 0.01],
            rivulet: RivuletMotion::Film,
            film,
        }
    }

    fn validate(&self) -> Result<()> {
        require_finite_positive(&[
            ("wind speed (m/s)", self.speed),
            ("duration (s)", self.duration),
            ("coupling interval (s)", self.coupling_interval),
        ])?;
        for value in self.initial_offset {
            if !value.is_finite() {
                return Err(StayCableError::InvalidParameter {
                    name: "initial offset (m)",
                    value,
                    requirement: "finite",
                });
            }
        }
        Ok(())
    }
}

/// The state at one coupling interval's end.
#[derive(Debug, Clone, Copy, PartialEq)]
pub struct CableFilmRecord {
    /// Time, s.
    pub time: f64,
    /// X - X_0 and Y - Y_0, m.
    pub displacement: [f64; 2],
    /// X' and Y', m/s.
    pub velocity: [f64; 2],
    /// The section's mean acceleration over the interval, m/s^2 (what the film felt).
    pub acceleration: [f64; 2],
    /// beta of the relative wind over the interval, rad.
    pub beta: f64,
    /// The rivulet's angle over the next interval, rad (clockwise from the wind).
    pub rivulet_angle: f64,
    /// The water of the rivulet, kg/m (the held run's: the start's).
    pub rivulet_mass: f64,
    /// Whether the film showed its upper rivulet at this interval's end (else the angle and
    /// water are the last ones it showed).
    pub rivulet_found: bool,
    /// The film's water per unit length of cable, kg/m (conserved).
    pub water_per_length: f64,
}

/// How long the film may show no upper rivulet (none standing out by the film rule's criteria)
/// before a run stops, s: about one period across the wind of the paper's cable. Meanwhile the
/// section keeps the last rivulet's angle (a rivulet flattening for a moment is not a rivulet
/// gone).
pub const LOST_AFTER: f64 = 0.5;

/// How a run ended.
#[derive(Debug, Clone, Copy, PartialEq)]
pub enum RunEnd {
    /// It ran its whole duration.
    Completed,
    /// The film had no upper rivulet at the start (below the onset speed): nothing was run.
    NoRivuletAtStart,
    /// The film had had no upper rivulet for [`LOST_AFTER`] seconds at this time, s: the run
    /// stopped there.
    RivuletLost {
        /// When, s.
        time: f64,
    },
}

/// What a run gives.
#[derive(Debug, Clone, PartialEq)]
pub struct MovingCableRun {
    /// The steady film's upper rivulet at the start.
    pub start_rivulet: Option<Rivulet>,
    /// Lambda of the linear model (eqs. 29-40) with that rivulet held by friction, R_c = 0.
    pub linear_stability_index: Option<f64>,
    /// The section's natural frequencies along (X) and across (Y) the wind, Hz.
    pub natural_frequencies: [f64; 2],
    /// Every coupling interval's end.
    pub records: Vec<CableFilmRecord>,
    /// The film's water at the start, kg/m.
    pub initial_water: f64,
    /// How it ended.
    pub end: RunEnd,
}

impl MovingCableRun {
    /// The share of the intervals at whose end the film showed no upper rivulet.
    pub fn share_without_rivulet(&self) -> f64 {
        let without = self.records.iter().filter(|r| !r.rivulet_found).count();
        without as f64 / self.records.len().max(1) as f64
    }

    /// The largest |water - initial| / initial over the run.
    pub fn water_drift(&self) -> f64 {
        self.records
            .iter()
            .map(|r| (r.water_per_length - self.initial_water).abs() / self.initial_water)
            .fold(0.0, f64::max)
    }

    fn window(&self, from: f64, to: f64) -> impl Iterator<Item = &CableFilmRecord> {
        self.records
            .iter()
            .filter(move |r| r.time >= from && r.time < to)
    }

    /// The rms of X - X_0 and Y - Y_0 over [from, to), m.
    pub fn rms_displacement(&self, from: f64, to: f64) -> [f64; 2] {
        let (mut sum, mut count) = ([0.0; 2], 0usize);
        for r in self.window(from, to) {
            sum[0] += r.displacement[0].powi(2);
            sum[1] += r.displacement[1].powi(2);
            count += 1;
        }
        let n = count.max(1) as f64;
        [(sum[0] / n).sqrt(), (sum[1] / n).sqrt()]
    }

    /// The rate the linear model predicts with the start's rivulet held by friction, 1/s:
    /// Lambda times the section's angular frequency along the wind (Lambda's time unit).
    pub fn linear_rate(&self) -> Option<f64> {
        self.linear_stability_index
            .map(|lambda| lambda * std::f64::consts::TAU * self.natural_frequencies[0])
    }

    /// The amplitude of Y - Y_0 at `time`, m: sqrt(2) times its rms over the period across the
    /// wind centred there (`None` within half a period of either end of the record).
    pub fn amplitude_across(&self, time: f64) -> Option<f64> {
        let half = 0.5 / self.natural_frequencies[1];
        let (first, last) = (self.records.first()?.time, self.records.last()?.time);
        (time - half >= first && time + half <= last)
            .then(|| std::f64::consts::SQRT_2 * self.rms_displacement(time - half, time + half)[1])
    }

    /// The window the run's growth rate and rivulet response are read over, s: whole periods
    /// across the wind, about a sixth of the record and at most 10 s (at least one period).
    pub fn standard_window(&self) -> f64 {
        let end = self.records.last().map_or(0.0, |r| r.time);
        let f_across = self.natural_frequencies[1];
        ((end / 6.0).min(10.0) * f_across).floor().max(1.0) / f_across
    }

    /// The growth rate of the rms displacement along (X) and across (Y) the wind between the first and
    /// the last `window` seconds of the record, 1/s: ln(rms_last / rms_first) over the time
    /// between the windows' middles (negative: decaying).
    pub fn growth_rate(&self, window: f64) -> Option<[f64; 2]> {
        let end = self.records.last()?.time;
        let start = self.records.first()?.time;
        if end - start < 2.0 * window {
            return None;
        }
        let first = self.rms_displacement(start, start + window);
        let last = self.rms_displacement(end - window, end + 1e-9);
        let span = end - start - window;
        Some([0, 1].map(|k| (last[k] / first[k]).ln() / span))
    }

    /// The rivulet's motion at `frequency` Hz (the cable's across the wind) over the whole
    /// periods of it that fit in [from, to): its amplitude (rad) and its phase ahead of Y (rad),
    /// from the two signals' Fourier coefficients at the frequency; and the rms of the angle
    /// about its mean over those periods.
    pub fn rivulet_response(&self, from: f64, to: f64, frequency: f64) -> Option<RivuletResponse> {
        let periods = ((to - from) * frequency).floor();
        if periods.is_nan() || periods < 1.0 {
            return None;
        }
        let records: Vec<&CableFilmRecord> =
            self.window(from, from + periods / frequency).collect();
        if records.len() < 4 {
            return None;
        }
        let n = records.len() as f64;
        let mean = records.iter().map(|r| r.rivulet_angle).sum::<f64>() / n;
        let omega = std::f64::consts::TAU * frequency;
        let coefficient = |value: &dyn Fn(&CableFilmRecord) -> f64| {
            records
                .iter()
                .fold(num_complex::Complex64::new(0.0, 0.0), |sum, r| {
                    sum + num_complex::Complex64::from_polar(2.0 * value(r) / n, -omega * r.time)
                })
        };
        let angle = coefficient(&|r| r.rivulet_angle - mean);
        let across = coefficient(&|r| r.displacement[1]);
        let rms = (records
            .iter()
            .map(|r| (r.rivulet_angle - mean).powi(2))
            .sum::<f64>()
            / n)
            .sqrt();
        Some(RivuletResponse {
            mean_angle: mean,
            rms_about_mean: rms,
            amplitude: angle.norm(),
            displacement_amplitude: across.norm(),
            phase_ahead_of_y: (angle / across).arg(),
        })
    }
}

/// The rivulet's motion against the section's over a window.
#[derive(Debug, Clone, Copy, PartialEq)]
pub struct RivuletResponse {
    /// The mean angle, rad.
    pub mean_angle: f64,
    /// The rms about it, rad.
    pub rms_about_mean: f64,
    /// The amplitude of the angle's component at the frequency, rad.
    pub amplitude: f64,
    /// The amplitude of Y - Y_0 at the frequency, m.
    pub displacement_amplitude: f64,
    /// The phase of the angle's component ahead of Y's, rad, in (-pi, pi].
    pub phase_ahead_of_y: f64,
}

impl RivuletResponse {
    /// The rivulet's amplitude per unit amplitude of Y, rad/m.
    pub fn per_displacement(&self) -> f64 {
        self.amplitude / self.displacement_amplitude
    }
}

/// The section's state, [X, Y, X', Y'].
type Motion = [f64; 4];

/// Run `study` on the scenario's cable section (its mass, frequencies, damping, diameter and
/// coefficient set) with the film under `load` (the mean surface load of the wind, as
/// [`super::film_load::mean_load`] names it).
///
/// # Errors
/// [`StayCableError::InvalidParameter`] for a bad study; the film's errors; the quasi-steady
/// model's for a rivulet angle outside the coefficient set.
pub fn film_on_moving_cable(
    scenario: &Scenario,
    load: &MeanLoad,
    study: &MovingCableStudy,
) -> Result<MovingCableRun> {
    study.validate()?;
    let cable = scenario.cable();
    let (air, diameter) = (Air::with_density(cable.air_density), cable.diameter);
    let water = FilmParams::on_cable(cable.radius(), study.rain.inclination);
    let h0 = study.rain.film(&water)?.mean_thickness;
    let start = steady_film(load, air, &water, h0, study.speed, &study.film)?;
    let start_rivulet = start.upper_rivulet().copied();
    let omega = cable.omega();
    let gamma = cable.frequency_ratio;
    // k_y = gamma^2 k_x: along the wind omega, across it gamma omega
    let natural_frequencies = [omega, gamma * omega].map(|w| w / std::f64::consts::TAU);
    let Some(rivulet) = start_rivulet else {
        return Ok(MovingCableRun {
            start_rivulet,
            linear_stability_index: None,
            natural_frequencies,
            records: Vec::new(),
            initial_water: 0.0,
            end: RunEnd::NoRivuletAtStart,
        });
    };
    let linear_stability_index = Some(stability_with_film_rivulet(
        scenario,
        &water,
        study.speed,
        &rivulet,
    )?);
    let section = cable
        .with_rivulet_mass(rivulet.mass_per_length)
        .with_gravity(water.gravity);
    let coefficients = scenario.coefficients();
    let moment = coefficients.sample(rivulet.angle)?.moment.value;
    let model = SectionModel::new(section, study.speed, rivulet.angle, moment)?;
    let (k_x, k_y, mass) = (
        model.stiffness_x(),
        model.stiffness_y(),
        section.total_mass(),
    );
    let forces = |phi: f64, motion: &Motion| -> Result<[f64; 2]> {
        let loads = quasi_steady_loads(
            &section,
            coefficients,
            study.speed,
            0.0,
            phi,
            [motion[2], motion[3], 0.0],
        )?;
        Ok([loads.force_x, loads.force_y])
    };
    let rate = |phi: f64, m: &Motion| -> Result<Motion> {
        let [f_x, f_y] = forces(phi, m)?;
        Ok([
            m[2],
            m[3],
            (f_x - section.damping_x * m[2] - k_x * m[0]) / mass,
            (f_y - section.damping_y * m[3] - k_y * m[1] - mass * section.gravity) / mass,
        ])
    };
    let [f_x0, f_y0] = forces(rivulet.angle, &[0.0; 4])?;
    let equilibrium = [f_x0 / k_x, (f_y0 - mass * section.gravity) / k_y];
    let mut motion: Motion = [
        equilibrium[0] + study.initial_offset[0],
        equilibrium[1] + study.initial_offset[1],
        0.0,
        0.0,
    ];
    let mut film: FilmState = start.state;
    let still = FilmSolver::new(water, study.film.numerics, &film::StillAir)?;
    let initial_water = still.water_per_length(&film);
    let dt = study.coupling_interval;
    let intervals = (study.duration / dt).round().max(1.0) as usize;
    let mut phi = rivulet.angle;
    let mut rivulet_mass = rivulet.mass_per_length;
    let mut records = Vec::with_capacity(intervals);
    let mut end = RunEnd::Completed;
    let mut lost_since: Option<f64> = None;
    for k in 0..intervals {
        let before = motion;
        motion = runge_kutta(&rate, phi, &motion, dt)?;
        let acceleration = [(motion[2] - before[2]) / dt, (motion[3] - before[3]) / dt];
        let mean_velocity = [0.5 * (motion[2] + before[2]), 0.5 * (motion[3] + before[3])];
        let wind = relative_wind(
            study.speed,
            0.0,
            phi,
            [mean_velocity[0], mean_velocity[1], 0.0],
        );
        let time = (k + 1) as f64 * dt;
        if study.rivulet == RivuletMotion::Film {
            let loading = Rotated {
                loading: load.loading(
                    wind.speed,
                    diameter,
                    air,
                    study.film.harmonics,
                    study.film.with_shear,
                )?,
                angle: wind.beta,
            };
            let solver =
                FilmSolver::in_moving_frame(water, study.film.numerics, &loading, acceleration)?;
            film = solver.run_for(film, dt, |_, _| {})?;
            match upper_of(&film_rivulets(&film, &water, &study.film, h0)) {
                Some(r) => {
                    phi = r.angle;
                    rivulet_mass = r.mass_per_length;
                    lost_since = None;
                }
                None => {
                    let since = *lost_since.get_or_insert(time - dt);
                    if time - since >= LOST_AFTER - 1e-9 {
                        end = RunEnd::RivuletLost { time };
                    }
                }
            }
        }
        records.push(CableFilmRecord {
            time,
            displacement: [motion[0] - equilibrium[0], motion[1] - equilibrium[1]],
            velocity: [motion[2], motion[3]],
            acceleration,
            beta: wind.beta,
            rivulet_angle: phi,
            rivulet_mass,
            rivulet_found: lost_since.is_none(),
            water_per_length: still.water_per_length(&film),
        });
        if end != RunEnd::Completed {
            break;
        }
    }
    Ok(MovingCableRun {
        start_rivulet,
        linear_stability_index,
        natural_frequencies,
        records,
        initial_water,
        end,
    })
}

/// One classical fourth-order Runge-Kutta step of `dt` with the rivulet at `phi`.
fn runge_kutta(
    rate: &dyn Fn(f64, &Motion) -> Result<Motion>,
    phi: f64,
    m: &Motion,
    dt: f64,
) -> Result<Motion> {
    let along =
        |base: &Motion, k: &Motion, h: f64| -> Motion { [0, 1, 2, 3].map(|i| base[i] + h * k[i]) };
    let k1 = rate(phi, m)?;
    let k2 = rate(phi, &along(m, &k1, 0.5 * dt))?;
    let k3 = rate(phi, &along(m, &k2, 0.5 * dt))?;
    let k4 = rate(phi, &along(m, &k3, dt))?;
    Ok([0, 1, 2, 3].map(|i| m[i] + dt / 6.0 * (k1[i] + 2.0 * k2[i] + 2.0 * k3[i] + k4[i])))
}
