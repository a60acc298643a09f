//! The rivulet and the flow both ways in time, on a fixed cylinder: the film stepped under the
//! vortex method's instantaneous surface load, the body's rivulet turned to where the film holds
//! its water (docs/film.md, "Both ways in time").
//!
//! Over each coupling interval [t_k, t_k + T_c] the film's lubrication equation (the `film`
//! crate) is loaded by the mean, over that interval's flow steps, of the vortex method's surface
//! pressure and Thwaites wall shear at the body's sample points (`vortex2d::pressure`), placed at
//! their polar angles theta on the body,
//!
//! ```text
//!   p_a(theta, t) = q C_p(theta, t),    tau_a(theta, t) = q (c_f sqrt(Re_D))(theta, t) / sqrt(Re_D),
//! ```
//!
//! q = rho_a U^2 / 2, fitted by a Fourier series (`film::MeanLoad::loading`). At the interval's
//! end the body's rivulet (the map (41), its height h_r fixed) is turned to the film's upper
//! rivulet, the one holding the most water on the upper side; the vortices stay where they are in
//! the physical plane (`VortexSimulation::set_rivulet_angle`). The start: the flow runs `startup`
//! seconds with the rivulet at `start_angle`; the film starts as the steady film under that
//! start-up's mean load, grown from the rain's drainage film (the one-way film of
//! [`super::film`]), and the body takes its upper rivulet before the coupled time begins.
//!
//! What it leaves out, stated where it is reported: the body's rivulet keeps the map's height
//! (the film's peak is recorded beside it); turning the rivulet is a rotation of a rigid shape,
//! with no added mass of the moving water; the film is the section's two-dimensional one, holding
//! the rain's drainage film, with no water entering or leaving during the run.

use film::{
    Air, FilmParams, FilmSolver, FilmState, MeanLoad, RainSupply, Rivulet, SteadyParams,
    film_rivulets, steady_film, upper_of,
};
use num_complex::Complex64;
use vortex2d::driver::{LoadRecord, record};
use vortex2d::pressure::{PressureSampler, surface_angles};
use vortex2d::statistics::{MeanEstimate, StrouhalEstimate, mean_estimate, rms_estimate};
use vortex2d::{Flow, RivuletMap, VortexSimulation};

use super::rivulet_fixed_point::LOAD_HARMONICS;
use crate::error::{Result, require_finite_positive};
use crate::scenario::Scenario;

/// The sampler reads the surface load every this many flow steps (as the load atlas does).
pub const LOAD_STRIDE: usize = 4;

/// A two-way run on a fixed cylinder: the wind, the rain, and how the two are coupled.
#[derive(Debug, Clone, PartialEq)]
pub struct TwoWayStudy {
    /// Wind speed U, m/s.
    pub speed: f64,
    /// The rain whose drainage film the section holds.
    pub rain: RainSupply,
    /// The body's rivulet angle during the start-up, rad (clockwise from the wind).
    pub start_angle: f64,
    /// Flow time before the coupling starts, s (its second half's mean load starts the film).
    pub startup: f64,
    /// Coupled flow time, s.
    pub duration: f64,
    /// The coupling interval T_c, s: the film's load is the flow's mean over it, and the body's
    /// rivulet moves at its end.
    pub coupling_interval: f64,
    /// Sample points of the surface load round the body (the rivulet's crest needs about 360).
    pub pressure_points: usize,
    /// The film's numerics, its load's harmonics and its rivulet rules.
    pub film: SteadyParams,
}

impl TwoWayStudy {
    /// At `speed` m/s in `rain`: the start-up with the rivulet at 60 degrees for 1 s, 10 s
    /// coupled, every 5 ms (about 14 per shedding period of the paper's section), 360 sample
    /// points, the film on 512 cells (256 pin the rivulet to its cell: docs/film.md) with the 24
    /// harmonics the rivulet body's load needs.
    pub fn new(speed: f64, rain: RainSupply) -> Self {
        let mut film = SteadyParams {
            harmonics: LOAD_HARMONICS,
            ..SteadyParams::default()
        };
        film.numerics.cells = 512;
        Self {
            speed,
            rain,
            start_angle: 60f64.to_radians(),
            startup: 1.0,
            duration: 10.0,
            coupling_interval: 0.005,
            pressure_points: 360,
            film,
        }
    }

    fn validate(&self) -> Result<()> {
        require_finite_positive(&[
            ("wind speed (m/s)", self.speed),
            ("start-up (s)", self.startup),
            ("coupled duration (s)", self.duration),
            ("coupling interval (s)", self.coupling_interval),
        ])
    }
}

/// One coupling interval's end.
#[derive(Debug, Clone, Copy, PartialEq)]
pub struct CouplingRecord {
    /// Time, s.
    pub time: f64,
    /// The body's rivulet angle over the next interval, rad.
    pub body_angle: f64,
    /// The film's upper rivulet, if it has one (then the body's angle is its angle).
    pub rivulet: Option<Rivulet>,
    /// The film's water per unit length of cable, kg/m (conserved).
    pub water_per_length: f64,
}

/// What a two-way run gives.
#[derive(Debug, Clone, PartialEq)]
pub struct TwoWayRun {
    /// The steady film's upper rivulet under the start-up's mean load (the one-way film).
    pub start_rivulet: Option<Rivulet>,
    /// Every coupling interval's end.
    pub intervals: Vec<CouplingRecord>,
    /// Every flow step's loads.
    pub records: Vec<LoadRecord>,
    /// When the coupled time began, s.
    pub coupled_from: f64,
    /// The film's water at the coupled time's start, kg/m.
    pub initial_water: f64,
    /// The flow's time step, s.
    pub time_step: f64,
    /// The section's diameter, m, and the wind speed, m/s (for the Strouhal numbers).
    pub diameter_and_speed: (f64, f64),
}

impl TwoWayRun {
    /// The largest |water - initial| / initial over the coupling intervals.
    pub fn water_drift(&self) -> f64 {
        self.intervals
            .iter()
            .map(|r| (r.water_per_length - self.initial_water).abs() / self.initial_water)
            .fold(0.0, f64::max)
    }

    /// The body's rivulet angle over the coupled time: its mean and its rms about the mean, rad,
    /// each with its 95 % interval.
    pub fn angle_statistics(&self) -> (MeanEstimate, MeanEstimate) {
        let angles: Vec<f64> = self.intervals.iter().map(|r| r.body_angle).collect();
        let mean = mean_estimate(&angles);
        let about: Vec<f64> = angles.iter().map(|a| a - mean.mean).collect();
        (mean, rms_estimate(&about))
    }

    /// The frequency of the largest peak of the rivulet angle's spectrum, Hz (None for too short
    /// a record).
    pub fn angle_peak_frequency(&self) -> Option<f64> {
        let angles: Vec<f64> = self.intervals.iter().map(|r| r.body_angle).collect();
        let dt = match self.intervals.as_slice() {
            [a, b, ..] => b.time - a.time,
            _ => return None,
        };
        vortex2d::statistics::spectral_peak(&angles, dt)
    }

    /// The lift coefficient's records over the coupled time.
    fn coupled_lift(&self) -> Vec<f64> {
        self.records
            .iter()
            .filter(|r| r.time > self.coupled_from)
            .map(|r| r.c_l)
            .collect()
    }

    /// rms C_l about its mean over the coupled time, with its 95 % interval.
    pub fn lift_rms(&self) -> MeanEstimate {
        let lift = self.coupled_lift();
        let mean = mean_estimate(&lift).mean;
        let about: Vec<f64> = lift.iter().map(|c| c - mean).collect();
        rms_estimate(&about)
    }

    /// The Strouhal number of the lift over the coupled time.
    pub fn strouhal(&self) -> Option<StrouhalEstimate> {
        let (diameter, speed) = self.diameter_and_speed;
        vortex2d::statistics::strouhal(&self.coupled_lift(), self.time_step, diameter, speed)
    }
}

/// Sums of the surface load over a coupling interval's samples.
struct LoadSums {
    sampler: PressureSampler,
    angles: Vec<f64>,
    pressure: Vec<f64>,
    shear: Vec<f64>,
    samples: usize,
    shear_samples: usize,
}

impl LoadSums {
    fn new(map: &RivuletMap, points: usize, speed: f64) -> Result<Self> {
        let sample_angles: Vec<f64> = (0..points)
            .map(|k| std::f64::consts::TAU * k as f64 / points as f64)
            .collect();
        Ok(Self {
            sampler: PressureSampler::new(map, points, speed)?,
            angles: surface_angles(map, &sample_angles),
            pressure: vec![0.0; points],
            shear: vec![0.0; points],
            samples: 0,
            shear_samples: 0,
        })
    }

    /// Add the load now (a step whose outer flow has no separation adds no shear).
    fn sample(&mut self, simulation: &VortexSimulation) {
        let (cp, _) = self.sampler.instantaneous(simulation);
        self.pressure.iter_mut().zip(&cp).for_each(|(s, c)| *s += c);
        self.samples += 1;
        if let Ok(shear) = self.sampler.wall_shear_now(simulation) {
            self.shear.iter_mut().zip(&shear).for_each(|(s, c)| *s += c);
            self.shear_samples += 1;
        }
    }

    /// The samples' mean load.
    fn mean(&self, what: &str) -> Result<MeanLoad> {
        let n = self.samples.max(1) as f64;
        let m = self.shear_samples.max(1) as f64;
        Ok(MeanLoad::new(
            self.angles.clone(),
            self.pressure.iter().map(|p| p / n).collect(),
            self.shear.iter().map(|s| s / m).collect(),
            format!("the vortex method's surface load, {what}"),
        )?)
    }
}

/// Run `study` on the scenario's section (its radius, air and vortex parameters; the rivulet's
/// height is the scenario's).
///
/// # Errors
/// [`InvalidParameter`](crate::StayCableError::InvalidParameter) for a speed or duration that is not finite and > 0; the
/// vortex method's, the film's and the map's errors.
pub fn two_way_fixed_cylinder(scenario: &Scenario, study: &TwoWayStudy) -> Result<TwoWayRun> {
    study.validate()?;
    let cable = scenario.cable();
    let (air, diameter) = (Air::with_density(cable.air_density), 2.0 * cable.radius());
    let water = FilmParams::on_cable(cable.radius(), study.rain.inclination);
    let h0 = study.rain.film(&water)?.mean_thickness;
    let wind = Complex64::new(study.speed, 0.0);
    let map = scenario.vortex_body(study.start_angle)?;
    let params = scenario.vortex().params;
    let mut sim = VortexSimulation::new(params, map, Flow::new(cable.air_density, study.speed))?;
    let dt = sim.time_step();
    let mut records = Vec::new();
    let step = |sim: &mut VortexSimulation, records: &mut Vec<LoadRecord>| -> Result<()> {
        let out = sim.step(wind)?;
        records.push(record(&out, wind, cable.air_density, diameter));
        Ok(())
    };
    // the start-up, its second half's mean load starting the film
    let startup_steps = (study.startup / dt).round().max(2.0) as usize;
    let mut sums = LoadSums::new(sim.map(), study.pressure_points, study.speed)?;
    for k in 0..startup_steps {
        step(&mut sim, &mut records)?;
        if k >= startup_steps / 2 && k % LOAD_STRIDE == 0 {
            sums.sample(&sim);
        }
    }
    let start = steady_film(
        &sums.mean("averaged over the start-up's second half")?,
        air,
        &water,
        h0,
        study.speed,
        &study.film,
    )?;
    let start_rivulet = start.upper_rivulet().copied();
    if let Some(r) = start_rivulet {
        sim.set_rivulet_angle(r.angle)?;
    }
    let mut state: FilmState = start.state;
    let initial_water = water_of(&water, &study.film, &state)?;
    let coupled_from = sim.time();
    let per_interval = (study.coupling_interval / dt).round().max(1.0) as usize;
    let intervals = (study.duration / (per_interval as f64 * dt))
        .round()
        .max(1.0) as usize;
    let mut coupling = Vec::with_capacity(intervals);
    for _ in 0..intervals {
        let mut sums = LoadSums::new(sim.map(), study.pressure_points, study.speed)?;
        for k in 0..per_interval {
            step(&mut sim, &mut records)?;
            if k % LOAD_STRIDE == 0 || k + 1 == per_interval {
                sums.sample(&sim);
            }
        }
        let loading = sums.mean("over one coupling interval")?.loading(
            study.speed,
            diameter,
            air,
            study.film.harmonics,
            study.film.with_shear,
        )?;
        let solver = FilmSolver::new(water, study.film.numerics, &loading)?;
        state = solver.run_for(state, per_interval as f64 * dt, |_, _| {})?;
        let rivulet = upper_of(&film_rivulets(&state, &water, &study.film, h0)).copied();
        if let Some(r) = rivulet {
            sim.set_rivulet_angle(r.angle)?;
        }
        coupling.push(CouplingRecord {
            time: sim.time(),
            body_angle: sim.map().rivulet_angle(),
            rivulet,
            water_per_length: solver.water_per_length(&state),
        });
    }
    Ok(TwoWayRun {
        start_rivulet,
        intervals: coupling,
        records,
        coupled_from,
        initial_water,
        time_step: dt,
        diameter_and_speed: (diameter, study.speed),
    })
}

/// The water of `state` on the section of `water`, kg/m (any loading: the water is the film's).
fn water_of(water: &FilmParams, film: &SteadyParams, state: &FilmState) -> Result<f64> {
    Ok(FilmSolver::new(*water, film.numerics, &film::StillAir)?.water_per_length(state))
}
