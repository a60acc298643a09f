//! The coupled nonlinear experiments (Figs 24-25); the limit-cycle branch is
//! [`crate::experiments::bifurcation`].
//!
//! The equations of motion (22)-(27) in SI units, integrated by `cable-coupled`, with the loads
//! of the quasi-steady model (eqs. 15-21 without linearisation) or of the vortex method driven by
//! the moving section. Every run starts from the static equilibrium (X0, Y0, phi0) under the
//! steady loads at phi0, displaced by a [`Deviation`]; the rivulet stays on the surface whatever
//! the normal force N (unlimited adhesion, as in the paper), and [`NormalForceSummary`] says
//! when N first fell below zero.

use cable_coupled::{
    AeroLoads, CableState, QuasiSteady, RunParams, Sample, SectionModel, Stop, Trajectory,
    VortexForces, run,
};
use cable_linear::quasi_steady::quasi_steady_loads;
use cable_linear::{
    Analysis, Deviation, OperatingPoint, StabilityProblem, TimeHistory, linear_history,
};
use vortex2d::{Flow, VortexParams, VortexSimulation};

use crate::error::Result;
use crate::scenario::{Scenario, VortexConfig};

/// The release of the paper's Fig. 24 runs: X - X0 = 20 mm, Y - Y0 = 30 mm, phi - phi0 =
/// 0.5 rad, at rest.
pub const FIG24_RELEASE: Deviation = Deviation {
    x: 0.02,
    y: 0.03,
    phi: 0.5,
    x_rate: 0.0,
    y_rate: 0.0,
    phi_rate: 0.0,
};

/// The vortex model of Fig. 24's coupled run: the converged shedding rules (docs/vortex2d.md)
/// at the paper's Delta T = 0.2 R/U, with phi* = 35 deg. At that step the fixed-rivulet C_m is
/// within 1 % of the converged value, C_d within 2-8 % and C_l within 11 % (the `conv`
/// figure); 60 s of coupled flow at the converged 0.05 R/U would take about ten times as long
/// (docs/coupled.md).
pub fn fig24_vortex_params() -> VortexParams {
    VortexConfig::params_for_phi_star(35.0)
        .with_time_step(VortexParams::paper_step().time_step_factor)
}

/// The set-up of coupled runs at one wind speed: phi0, the model and its static equilibrium.
#[derive(Debug, Clone)]
pub struct CoupledSetup {
    /// Wind speed U, m/s.
    pub wind_speed: f64,
    /// The equilibrium rivulet angle, radians.
    pub phi0: f64,
    /// The equations of motion.
    pub model: SectionModel,
    /// The static equilibrium (X0, Y0, phi0) under the steady loads at phi0.
    pub rest: CableState,
}

/// Why a coupled set-up has no equilibrium: the scenario's rule gave no phi0 at U.
#[derive(Debug, Clone, PartialEq)]
pub struct NoEquilibrium {
    /// Wind speed U, m/s.
    pub wind_speed: f64,
    /// The rule's message.
    pub reason: String,
}

impl std::fmt::Display for NoEquilibrium {
    fn fmt(&self, f: &mut std::fmt::Formatter<'_>) -> std::fmt::Result {
        write!(
            f,
            "no rivulet equilibrium at U = {} m/s: {}",
            self.wind_speed, self.reason
        )
    }
}

/// The set-up at `wind_speed` (m/s), or why phi0 does not exist there (the outer error is a
/// failure; the inner one a property of the scenario).
///
/// # Errors
/// Invalid cable parameters, or phi0 outside the coefficient set.
pub fn coupled_setup(
    scenario: &Scenario,
    wind_speed: f64,
) -> Result<std::result::Result<CoupledSetup, NoEquilibrium>> {
    let phi0 = match scenario.phi0_rule().phi0(wind_speed) {
        Ok(p) => p,
        Err(e) => {
            return Ok(Err(NoEquilibrium {
                wind_speed,
                reason: e.to_string(),
            }));
        }
    };
    let cable = scenario.cable();
    let moment = scenario.coefficients().sample(phi0)?.moment.value;
    let model = SectionModel::new(*cable, wind_speed, phi0, moment)?;
    let steady = quasi_steady_loads(
        cable,
        scenario.coefficients(),
        wind_speed,
        0.0,
        phi0,
        [0.0; 3],
    )?;
    let rest = model.equilibrium(&AeroLoads {
        force_x: steady.force_x,
        force_y: steady.force_y,
        moment: 0.0,
    });
    Ok(Ok(CoupledSetup {
        wind_speed,
        phi0,
        model,
        rest,
    }))
}

impl CoupledSetup {
    /// The state displaced from the equilibrium by `initial` (positions and rivulet angle; the
    /// rates of the equilibrium, zero).
    pub fn displaced(&self, initial: &Deviation) -> CableState {
        CableState {
            x: self.rest.x + initial.x,
            y: self.rest.y + initial.y,
            phi: self.phi0 + initial.phi,
            ..self.rest
        }
    }

    /// The deviation of `state` from the equilibrium: X - X0, Y - Y0, phi - phi0.
    pub fn deviation(&self, state: &CableState) -> [f64; 3] {
        [
            state.x - self.rest.x,
            state.y - self.rest.y,
            state.phi - self.phi0,
        ]
    }

    /// Peak |X - X0|, |Y - Y0|, |phi - phi0| over the last fifth of `trajectory`.
    pub fn late_peaks(&self, trajectory: &Trajectory) -> [f64; 3] {
        let n = trajectory.samples.len();
        trajectory.samples[n - n / 5..]
            .iter()
            .fold([0.0; 3], |p, s| {
                [
                    p[0].max((s.state.x - self.rest.x).abs()),
                    p[1].max((s.state.y - self.rest.y).abs()),
                    p[2].max((s.state.phi - self.rest.phi).abs()),
                ]
            })
    }
}

/// The vortex-driven run: the flow of `params` around the cable's section with its rivulet,
/// advanced with the structure at the flow's time step, from `start` for `duration` s;
/// `progress` receives the completed fraction.
///
/// # Errors
/// Invalid vortex parameters; a failed flow or structure step.
pub fn vortex_coupled_run(
    scenario: &Scenario,
    setup: &CoupledSetup,
    params: VortexParams,
    start: CableState,
    duration: f64,
    progress: impl FnMut(f64),
) -> Result<Trajectory> {
    let (trajectory, _) = vortex_run(scenario, setup, params, (start, duration), false, progress)?;
    Ok(trajectory)
}

/// [`vortex_coupled_run`] keeping every flow step's output (`vortex2d::StepOutput`: its
/// removals, cuts, separation points and loads), to trace a load's spike to the event behind it
/// (the example `coupled_spike_events`).
///
/// # Errors
/// As [`vortex_coupled_run`].
pub fn vortex_coupled_run_with_steps(
    scenario: &Scenario,
    setup: &CoupledSetup,
    params: VortexParams,
    start: CableState,
    duration: f64,
) -> Result<(Trajectory, Vec<vortex2d::StepOutput>)> {
    vortex_run(scenario, setup, params, (start, duration), true, |_| {})
}

/// The vortex-driven run, its flow steps kept when `keep_steps`.
fn vortex_run(
    scenario: &Scenario,
    setup: &CoupledSetup,
    params: VortexParams,
    (start, duration): (CableState, f64),
    keep_steps: bool,
    progress: impl FnMut(f64),
) -> Result<(Trajectory, Vec<vortex2d::StepOutput>)> {
    let map = scenario.vortex_body(start.phi)?;
    let simulation = VortexSimulation::new(
        params,
        map,
        Flow::new(scenario.cable().air_density, setup.wind_speed),
    )?;
    let mut forces = VortexForces::new(simulation, setup.wind_speed);
    if keep_steps {
        forces = forces.logging();
    }
    let settings = RunParams::following(&forces, duration, forces.time_step());
    let trajectory = run(&setup.model, &mut forces, start, settings, progress)?;
    Ok((trajectory, forces.take_log()))
}

/// The quasi-steady run (R_c = 0) from `start` for `duration` s in steps of `step` s. A step that
/// fails (the rivulet angle leaving the coefficient table, for one) ends the run with
/// `Stop::Failed`, its samples kept to there.
///
/// # Errors
/// A start the force model refuses (outside the coefficient table), invalid settings.
pub fn quasi_steady_run(
    scenario: &Scenario,
    setup: &CoupledSetup,
    step: f64,
    duration: f64,
    start: CableState,
) -> Result<Trajectory> {
    let mut forces = QuasiSteady {
        params: *scenario.cable(),
        coefficients: scenario.coefficients(),
        wind_speed: setup.wind_speed,
        characteristic_radius: 0.0,
    };
    Ok(run(
        &setup.model,
        &mut forces,
        start,
        RunParams::new(duration, step),
        |_| {},
    )?)
}

/// When the normal force N on the rivulet first fell below zero, and its minimum.
#[derive(Debug, Clone, Copy, PartialEq)]
pub struct NormalForceSummary {
    /// The first time (s) with N < 0, if any.
    pub first_negative: Option<f64>,
    /// The smallest N, N/m.
    pub minimum: f64,
}

impl NormalForceSummary {
    /// The summary of a trajectory.
    pub fn of(trajectory: &Trajectory) -> Self {
        Self {
            first_negative: trajectory
                .samples
                .iter()
                .find(|s| s.normal_force < 0.0)
                .map(|s| s.time),
            minimum: trajectory
                .samples
                .iter()
                .map(|s| s.normal_force)
                .fold(f64::INFINITY, f64::min),
        }
    }
}

/// Figs 24-25: the vortex-driven, quasi-steady and linear responses from one initial state.
#[derive(Debug)]
pub struct ModelComparison {
    /// The set-up.
    pub setup: CoupledSetup,
    /// The initial deviation.
    pub initial: Deviation,
    /// The vortex-driven run.
    pub vortex: Trajectory,
    /// The quasi-steady run on the vortex run's time grid (to where it stopped), or why it
    /// could not start.
    pub quasi: std::result::Result<Trajectory, String>,
    /// The linear analysis at phi0 (R_c = 0).
    pub analysis: Analysis,
    /// The exact linear history on the same grid.
    pub linear: TimeHistory,
    /// The time step of the records, s.
    pub time_step: f64,
}

impl ModelComparison {
    /// Run the three models: the vortex run first (its time grid sets the others').
    ///
    /// # Errors
    /// The vortex run failing is returned as the inner error (a finding, not a failure);
    /// the outer error is a failed analysis or linear history.
    pub fn run(
        scenario: &Scenario,
        setup: CoupledSetup,
        vortex_params: VortexParams,
        initial: Deviation,
        duration: f64,
        progress: impl FnMut(f64),
    ) -> Result<std::result::Result<Self, String>> {
        let start = setup.displaced(&initial);
        let vortex =
            match vortex_coupled_run(scenario, &setup, vortex_params, start, duration, progress) {
                Ok(t) if t.samples.len() >= 2 => t,
                Ok(_) => {
                    return Ok(Err(
                        "the vortex-driven run recorded fewer than two samples".into()
                    ));
                }
                Err(e) => return Ok(Err(e.to_string())),
            };
        let time_step = vortex.samples[1].time - vortex.samples[0].time;
        let length = vortex.samples.last().map_or(0.0, |x| x.time);
        let quasi =
            quasi_steady_run(scenario, &setup, time_step, length, start).map_err(|e| e.to_string());
        let op = OperatingPoint {
            wind_speed: setup.wind_speed,
            characteristic_radius: 0.0,
            phi0: setup.phi0,
        };
        let analysis =
            StabilityProblem::new(*scenario.cable(), scenario.coefficients()).analyse(op)?;
        let linear = linear_history(
            &analysis,
            scenario.cable().diameter,
            initial,
            length,
            time_step,
        )?;
        Ok(Ok(Self {
            setup,
            initial,
            vortex,
            quasi,
            analysis,
            linear,
            time_step,
        }))
    }

    /// Whether the quasi-steady run completed.
    pub fn quasi_completed(&self) -> bool {
        self.quasi.as_ref().is_ok_and(|q| q.stop == Stop::Completed)
    }

    /// Peak |deviations| of the linear history over its last fifth.
    pub fn linear_late_peaks(&self) -> [f64; 3] {
        let n = self.linear.states.len();
        self.linear.states[n - n / 5..]
            .iter()
            .fold([0.0f64; 3], |p, l| {
                [
                    p[0].max(l.x.abs()),
                    p[1].max(l.y.abs()),
                    p[2].max(l.phi.abs()),
                ]
            })
    }

    /// The mean rivulet angle phi (rad, from the wind) over the second half of the vortex-driven
    /// run and of the quasi-steady run (where that ran), beside phi0: where the rivulets sat
    /// while the spectra were taken, which the linear modes at phi0 do not describe once they
    /// have moved far from it.
    pub fn mean_rivulet_angles_second_half(&self) -> (f64, Option<f64>) {
        let mean = |t: &Trajectory| {
            let half = second_half(t);
            half.iter().map(|s| s.state.phi).sum::<f64>() / half.len().max(1) as f64
        };
        (mean(&self.vortex), self.quasi.as_ref().ok().map(mean))
    }

    /// The dominant frequencies (Hz) of X, Y and phi of the vortex run over its second half.
    pub fn vortex_frequencies(&self) -> [Option<f64>; 3] {
        let half = second_half(&self.vortex);
        COMPONENTS.map(|component| {
            let signal: Vec<f64> = half.iter().map(component).collect();
            vortex2d::statistics::spectral_peak(&signal, self.time_step)
        })
    }

    /// The frequencies (Hz) of the oscillatory modes of the linear model at phi0, each with its
    /// torsional content delta_j: Im(lambda_j) omega / (2 pi) of the eigenvalues with a positive
    /// imaginary part, in the order of decreasing real part.
    pub fn linear_mode_frequencies(&self) -> Vec<(f64, f64)> {
        let omega = self.analysis.system.groups.omega;
        let modes = &self.analysis.modes;
        modes
            .eigenvalues
            .iter()
            .zip(modes.delta)
            .filter(|(l, _)| l.im > 0.0)
            .map(|(l, delta)| (l.im * omega / std::f64::consts::TAU, delta))
            .collect()
    }

    /// The vortex-shedding frequency of the vortex-driven run, Hz: the Strouhal number of its
    /// across-wind force over the second half ([`vortex2d::statistics::strouhal`], the spectral
    /// centroid) times U / D. None when the half is too short for a spectrum.
    pub fn shedding_frequency(&self) -> Option<f64> {
        let half = second_half(&self.vortex);
        let lift: Vec<f64> = half.iter().map(|s| s.loads.force_y).collect();
        let (speed, diameter) = (self.setup.wind_speed, self.setup.model.params.diameter);
        vortex2d::statistics::strouhal(&lift, self.time_step, diameter, speed)
            .map(|st| st.centroid * speed / diameter)
    }

    /// The amplitude spectra (Hann window, [`vortex2d::statistics::amplitude_spectrum`]) of X, Y
    /// and phi over the second half of the vortex run, and of the quasi-steady run over the same
    /// samples where it ran to the end, up to `max_frequency_hz`. None when the half is too short
    /// for a spectrum.
    pub fn amplitude_spectra(&self, max_frequency_hz: f64) -> Option<CoupledSpectra> {
        let spectra = |t: &Trajectory| -> Option<(Vec<f64>, [Vec<f64>; 3])> {
            let half = second_half(t);
            let mut frequency = Vec::new();
            let mut out: [Vec<f64>; 3] = Default::default();
            for (slot, component) in out.iter_mut().zip(COMPONENTS) {
                let signal: Vec<f64> = half.iter().map(component).collect();
                let s = vortex2d::statistics::amplitude_spectrum(
                    &signal,
                    self.time_step,
                    max_frequency_hz,
                )?;
                (frequency, *slot) = (s.frequency_hz, s.amplitude);
            }
            Some((frequency, out))
        };
        let (frequency_hz, vortex) = spectra(&self.vortex)?;
        // on the vortex run's time grid, so the same frequencies when it ran as long
        let quasi = self
            .quasi
            .as_ref()
            .ok()
            .filter(|q| q.samples.len() == self.vortex.samples.len())
            .and_then(spectra)
            .map(|(_, amplitudes)| amplitudes);
        Some(CoupledSpectra {
            frequency_hz,
            vortex,
            quasi,
        })
    }
}

/// The state's X, Y and phi, in that order.
const COMPONENTS: [fn(&Sample) -> f64; 3] = [|s| s.state.x, |s| s.state.y, |s| s.state.phi];

/// The second half of a run's samples (the start-up transient left out).
fn second_half(t: &Trajectory) -> &[Sample] {
    &t.samples[t.samples.len() / 2..]
}

/// Amplitude spectra of the coupled runs on one frequency grid: X and Y in m, phi in rad.
#[derive(Debug, Clone, PartialEq)]
pub struct CoupledSpectra {
    /// Frequencies f_k = k / (n dt), Hz.
    pub frequency_hz: Vec<f64>,
    /// The vortex-driven run's X, Y, phi amplitudes.
    pub vortex: [Vec<f64>; 3],
    /// The quasi-steady run's, where it covered the same samples.
    pub quasi: Option<[Vec<f64>; 3]>,
}

/// Loads as coefficients on 1/2 rho U^2 D (C_m on D^2), along x and y.
#[derive(Debug, Clone, Copy, PartialEq)]
pub struct LoadCoefficients {
    /// C_x = f_x / (q D).
    pub c_x: f64,
    /// C_y = f_y / (q D).
    pub c_y: f64,
    /// C_m = M / (q D^2).
    pub c_m: f64,
}

/// `loads` as coefficients for the scenario's cable in a wind of `wind_speed` m/s.
pub fn load_coefficients(
    scenario: &Scenario,
    wind_speed: f64,
    loads: &AeroLoads,
) -> LoadCoefficients {
    let q = 0.5 * scenario.cable().air_density * wind_speed * wind_speed;
    let d = scenario.cable().diameter;
    LoadCoefficients {
        c_x: loads.force_x / (q * d),
        c_y: loads.force_y / (q * d),
        c_m: loads.moment / (q * d * d),
    }
}

/// The mean load coefficients over the second half of `trajectory`.
pub fn mean_load_coefficients(
    scenario: &Scenario,
    wind_speed: f64,
    trajectory: &Trajectory,
) -> LoadCoefficients {
    let n = trajectory.samples.len();
    let mean = |f: fn(&AeroLoads) -> f64| {
        trajectory.samples[n / 2..]
            .iter()
            .map(|v| f(&v.loads))
            .sum::<f64>()
            / (n - n / 2) as f64
    };
    load_coefficients(
        scenario,
        wind_speed,
        &AeroLoads {
            force_x: mean(|l| l.force_x),
            force_y: mean(|l| l.force_y),
            moment: mean(|l| l.moment),
        },
    )
}
