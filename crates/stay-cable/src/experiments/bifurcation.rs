//! The quasi-steady limit-cycle branch: the amplitude of X, Y and phi against U, as the
//! bifurcation diagram of galloping studies draws it.
//!
//! At each wind speed the equations of motion (22)-(27) with the quasi-steady loads (15)-(21),
//! not linearised, are integrated from the static equilibrium (X0, Y0, phi0) with the rivulet
//! displaced by each of several initial deviations phi(0) - phi0. Each run's **envelope** is, per
//! window of [`BranchParams::window`] seconds, the half-range (max - min) / 2 of X, Y and phi and
//! the mean of phi; the oscillation is measured about the window's own mean, so a rivulet that
//! migrates to another resting angle is told apart from one that oscillates about phi0. The last
//! two windows classify the run ([`CycleOutcome`]):
//!
//! ```text
//! phi's range in the last window above 2 pi     circulating: the rivulet runs round the cable
//! r = A_last / A_previous   (each of X, Y, phi; the largest departure from 1 decides)
//! |r - 1| <= tolerance                          saturated: a cycle of half-range A_last
//! r < 1 - tolerance                             decaying: the motion dies out
//! r > 1 + tolerance                             growing: not saturated yet
//! ```
//!
//! **What a window can resolve.** Near the stability boundary the linear response itself changes
//! by less than the tolerance over a window, |exp(Lambda omega W) - 1| <= tolerance, so a slow
//! decay or growth would pass for a cycle. There a run whose envelope settled within the
//! tolerance is `unresolved`, not saturated: no cycle is claimed (Lambda of the linear model at
//! the speed, omega the section's).
//!
//! A growing run is continued from where it ended, [`BranchParams::duration`] at a time, up to
//! [`BranchParams::longest`]. A run that stopped early (a non-finite state, the edge of a table
//! that does not cover the circle) is reported with its stop. Where the window's mean phi has left
//! phi0 ([`BranchRun::mean_phi_shift`]), the motion settled about another rivulet angle, not about
//! the equilibrium the linear model analyses. The linear model's Lambda at each speed marks the
//! stability boundary (Lambda = 0). **Stable and unstable parts of the branch**: a saturated run
//! about phi0 is a stable cycle (it attracts). Where, at one speed, a small start decays back to
//! phi0 and a larger one saturates about phi0, the equilibrium and a stable cycle coexist and an
//! unstable cycle separates their basins: its phi amplitude lies between the largest decaying
//! start and the smallest saturating one ([`SpeedBranch::unstable_cycle_between`]), the bracket
//! this study can give without continuation.

use cable_coupled::{CableState, QuasiSteady, RunParams, Stop, Trajectory, run};
use cable_linear::{CableParams, StabilityProblem};
use rayon::prelude::*;

use crate::error::Result;
use crate::experiments::coupled::{CoupledSetup, NormalForceSummary, coupled_setup};
use crate::scenario::Scenario;

/// How the branch is computed.
#[derive(Debug, Clone, PartialEq)]
pub struct BranchParams {
    /// Length of each run, s; a run still growing at its end is continued by as much again.
    pub duration: f64,
    /// The longest a growing run is continued to, s.
    pub longest: f64,
    /// Integration step, s.
    pub step: f64,
    /// The initial deviations phi(0) - phi0, radians, increasing.
    pub starts: Vec<f64>,
    /// The envelope's window, s (several periods of the slowest mode).
    pub window: f64,
    /// The largest relative change of the envelope between the last two windows of a saturated
    /// run.
    pub tolerance: f64,
}

impl Default for BranchParams {
    /// 300 s in steps of 5 ms (continued up to 1500 s while growing) from phi0 + 0.001, 0.05 and
    /// 0.3 rad; 20-s windows (about 15 periods of the 0.77 Hz in-plane mode); saturated within
    /// 2 % between the last two windows.
    fn default() -> Self {
        Self {
            duration: 300.0,
            longest: 1500.0,
            step: 5e-3,
            starts: vec![1e-3, 0.05, 0.3],
            window: 20.0,
            tolerance: 0.02,
        }
    }
}

/// One case of the study: a cable and the characteristic radius R_c of the rivulet's
/// aerodynamic damping.
#[derive(Debug, Clone, Copy, PartialEq)]
pub struct BranchCase {
    /// The cable (its damping names the case).
    pub cable: CableParams,
    /// R_c, m.
    pub characteristic_radius: f64,
}

/// How one run ended, read from its envelope.
#[derive(Debug, Clone, PartialEq)]
pub enum CycleOutcome {
    /// The envelope settled: a limit cycle with these half-ranges of X, Y (m) and phi (rad) over
    /// the last window.
    Saturated {
        /// Half-ranges of X, Y, phi over the last window.
        amplitudes: [f64; 3],
    },
    /// The envelope shrinks: the equilibrium attracts this start.
    Decaying {
        /// Half-ranges over the last window.
        amplitudes: [f64; 3],
    },
    /// The envelope still grows at the end of the run.
    Growing {
        /// Half-ranges over the last window.
        amplitudes: [f64; 3],
    },
    /// The envelope changed by less than the tolerance, but so would the linear response at this
    /// speed over a window (module docs): a slow decay or growth cannot be told from a cycle.
    Unresolved {
        /// Half-ranges over the last window.
        amplitudes: [f64; 3],
    },
    /// The rivulet runs round the cable (phi spans more than a turn in the last window).
    Circulating {
        /// Half-ranges over the last window.
        amplitudes: [f64; 3],
    },
    /// The run stopped before its end.
    Stopped {
        /// When, s.
        time: f64,
        /// Why, in words.
        reason: String,
    },
}

impl CycleOutcome {
    /// The label written in CSV files.
    pub fn label(&self) -> &'static str {
        match self {
            Self::Saturated { .. } => "saturated",
            Self::Decaying { .. } => "decaying",
            Self::Growing { .. } => "growing",
            Self::Unresolved { .. } => "unresolved",
            Self::Circulating { .. } => "circulating",
            Self::Stopped { .. } => "stopped",
        }
    }

    /// The last window's half-ranges of X, Y (m) and phi (rad), where the run reached its end.
    pub fn amplitudes(&self) -> Option<[f64; 3]> {
        match self {
            Self::Saturated { amplitudes }
            | Self::Decaying { amplitudes }
            | Self::Growing { amplitudes }
            | Self::Unresolved { amplitudes }
            | Self::Circulating { amplitudes } => Some(*amplitudes),
            Self::Stopped { .. } => None,
        }
    }
}

/// One run of the study.
#[derive(Debug, Clone, PartialEq)]
pub struct BranchRun {
    /// phi(0) - phi0, radians.
    pub start: f64,
    /// How it ended.
    pub outcome: CycleOutcome,
    /// The envelope, one entry per window in time order.
    pub envelope: Vec<Window>,
    /// The last window's mean phi minus phi0, radians, taken round the circle into [-pi, pi):
    /// near zero for motion about phi0.
    pub mean_phi_shift: f64,
    /// The run's length, s (longer than [`BranchParams::duration`] when it was continued).
    pub length: f64,
    /// When the normal force N first fell below zero (the paper's equations keep the rivulet
    /// bound whatever N), and its minimum.
    pub normal_force: NormalForceSummary,
}

impl BranchRun {
    /// Whether the run ended about phi0: its last window's mean phi within the half-range of phi
    /// plus [`ABOUT_EQUILIBRIUM`] of phi0 (a run that migrated or circulated did not).
    pub fn about_equilibrium(&self) -> bool {
        match self.outcome.amplitudes() {
            Some(a) if !matches!(self.outcome, CycleOutcome::Circulating { .. }) => {
                self.mean_phi_shift.abs() <= a[2] + ABOUT_EQUILIBRIUM
            }
            _ => false,
        }
    }
}

/// The runs at one speed of one case.
#[derive(Debug, Clone, PartialEq)]
pub struct SpeedBranch {
    /// U, m/s.
    pub wind_speed: f64,
    /// Lambda of the linear model at phi0 (None without an equilibrium).
    pub lambda: Option<f64>,
    /// One run per start (empty without an equilibrium).
    pub runs: Vec<BranchRun>,
}

impl SpeedBranch {
    /// The starts (phi(0) - phi0, radians) between which an unstable cycle lies: the largest
    /// start that decayed back to phi0 and the smallest larger start whose run reached its end
    /// and did not (it saturated on a cycle, migrated or circulated), when both exist and the
    /// equilibrium is linearly stable (Lambda < 0: an unstable equilibrium has no basin to bound;
    /// a run that decays towards a cycle from above is still settling). The unstable cycle bounds
    /// the equilibrium's basin.
    pub fn unstable_cycle_between(&self) -> Option<(f64, f64)> {
        if !self.lambda.is_some_and(|l| l < 0.0) {
            return None;
        }
        let returned = |r: &BranchRun| {
            matches!(r.outcome, CycleOutcome::Decaying { .. }) && r.about_equilibrium()
        };
        let decayed = self
            .runs
            .iter()
            .filter(|r| returned(r))
            .map(|r| r.start)
            .max_by(f64::total_cmp)?;
        let escaped = self
            .runs
            .iter()
            .filter(|r| {
                r.start > decayed
                    && !returned(r)
                    && !matches!(
                        r.outcome,
                        CycleOutcome::Stopped { .. }
                            | CycleOutcome::Growing { .. }
                            | CycleOutcome::Unresolved { .. }
                    )
            })
            .map(|r| r.start)
            .min_by(f64::total_cmp)?;
        Some((decayed, escaped))
    }

    /// The stable cycle about phi0: the half-ranges of the run from the smallest start that
    /// saturated about the equilibrium.
    pub fn stable_cycle(&self) -> Option<[f64; 3]> {
        self.runs.iter().find_map(|r| match r.outcome {
            CycleOutcome::Saturated { amplitudes } if r.about_equilibrium() => Some(amplitudes),
            _ => None,
        })
    }
}

/// The branch of one case over the speeds.
#[derive(Debug, Clone, PartialEq)]
pub struct CaseBranch {
    /// The case.
    pub case: BranchCase,
    /// One entry per speed.
    pub speeds: Vec<SpeedBranch>,
}

impl CaseBranch {
    /// The speeds (m/s) where Lambda changes sign between neighbours, by linear interpolation:
    /// the linear stability boundary.
    pub fn linear_boundaries(&self) -> Vec<f64> {
        self.speeds
            .windows(2)
            .filter_map(|w| match (w[0].lambda, w[1].lambda) {
                (Some(a), Some(b)) if (a > 0.0) != (b > 0.0) => {
                    Some(w[0].wind_speed + a / (a - b) * (w[1].wind_speed - w[0].wind_speed))
                }
                _ => None,
            })
            .collect()
    }
}

/// One window of a run's envelope.
#[derive(Debug, Clone, Copy, PartialEq)]
pub struct Window {
    /// (max - min) / 2 of X, Y (m) and phi (rad) over the window.
    pub half_range: [f64; 3],
    /// The mean of phi over the window, rad.
    pub mean_phi: f64,
}

/// How far (rad) the last window's mean phi may sit from phi0, beyond the half-range of phi, for
/// the motion to count as about the equilibrium.
pub const ABOUT_EQUILIBRIUM: f64 = 0.05;

/// The whole windows of `trajectory`, `window` s each from its first sample (a last partial
/// window is dropped; the final sample belongs to the window it closes).
pub fn windows(trajectory: &Trajectory, window: f64) -> Vec<Window> {
    let (Some(first), Some(last)) = (trajectory.samples.first(), trajectory.samples.last()) else {
        return Vec::new();
    };
    let count = ((last.time - first.time) / window + 1e-9).floor() as usize;
    if count == 0 {
        return Vec::new();
    }
    let mut low = vec![[f64::INFINITY; 3]; count];
    let mut high = vec![[f64::NEG_INFINITY; 3]; count];
    let mut sums = vec![(0.0, 0usize); count];
    for s in &trajectory.samples {
        let offset = s.time - first.time;
        if offset > count as f64 * window * (1.0 + 1e-12) {
            continue; // the partial window at the end
        }
        let k = ((offset / window) as usize).min(count - 1);
        let v = [s.state.x, s.state.y, s.state.phi];
        for c in 0..3 {
            low[k][c] = low[k][c].min(v[c]);
            high[k][c] = high[k][c].max(v[c]);
        }
        sums[k].0 += s.state.phi;
        sums[k].1 += 1;
    }
    (0..count)
        .map(|k| Window {
            half_range: [0, 1, 2].map(|c| 0.5 * (high[k][c] - low[k][c])),
            mean_phi: sums[k].0 / sums[k].1.max(1) as f64,
        })
        .collect()
}

/// The outcome of a run that reached its end, from its envelope: circulating, saturated,
/// decaying or growing (module docs).
pub fn classify(envelope: &[Window], tolerance: f64) -> CycleOutcome {
    let n = envelope.len();
    let amplitudes = envelope.last().map_or([0.0; 3], |w| w.half_range);
    if amplitudes[2] > std::f64::consts::PI {
        return CycleOutcome::Circulating { amplitudes };
    }
    if n < 2 {
        return CycleOutcome::Growing { amplitudes };
    }
    let (last, previous) = (envelope[n - 1].half_range, envelope[n - 2].half_range);
    // the ratio that departs most from 1 decides (a component at rest in both windows has none)
    let ratio = (0..3)
        .filter(|&k| previous[k] > 0.0)
        .map(|k| last[k] / previous[k])
        .fold(1.0f64, |worst, r| {
            if (r - 1.0).abs() > (worst - 1.0).abs() {
                r
            } else {
                worst
            }
        });
    if ratio < 1.0 - tolerance {
        CycleOutcome::Decaying { amplitudes }
    } else if ratio > 1.0 + tolerance {
        CycleOutcome::Growing { amplitudes }
    } else {
        CycleOutcome::Saturated { amplitudes }
    }
}

/// Why `trajectory` stopped, in words.
fn stop_reason(trajectory: &Trajectory) -> String {
    match (&trajectory.failure, trajectory.stop) {
        (Some(failure), _) => failure.clone(),
        (None, Stop::Detached { normal_force, .. }) => {
            format!("the rivulet detached (N = {normal_force:.3} N/m)")
        }
        (None, _) => "the run ended early".to_owned(),
    }
}

/// One quasi-steady run from `setup`'s equilibrium with the rivulet at phi0 + `start`, continued
/// while it grows.
/// `linear_change` is |exp(Lambda omega W) - 1|, the linear response's change over a window.
fn branch_run(
    scenario: &Scenario,
    setup: &CoupledSetup,
    characteristic_radius: f64,
    start: f64,
    params: &BranchParams,
    linear_change: f64,
) -> Result<BranchRun> {
    let mut forces = QuasiSteady {
        params: *scenario.cable(),
        coefficients: scenario.coefficients(),
        wind_speed: setup.wind_speed,
        characteristic_radius,
    };
    let mut state = CableState {
        phi: setup.phi0 + start,
        ..setup.rest
    };
    let mut envelope = Vec::new();
    let mut length = 0.0;
    let mut normal_force = NormalForceSummary {
        first_negative: None,
        minimum: f64::INFINITY,
    };
    let outcome = loop {
        let trajectory = run(
            &setup.model,
            &mut forces,
            state,
            RunParams::new(params.duration, params.step),
            |_| {},
        )?;
        envelope.extend(windows(&trajectory, params.window));
        let part = NormalForceSummary::of(&trajectory);
        normal_force = NormalForceSummary {
            first_negative: normal_force
                .first_negative
                .or(part.first_negative.map(|t| t + length)),
            minimum: normal_force.minimum.min(part.minimum),
        };
        if !trajectory.completed() {
            length += trajectory.end_time();
            break CycleOutcome::Stopped {
                time: length,
                reason: stop_reason(&trajectory),
            };
        }
        length += params.duration;
        let outcome = match classify(&envelope, params.tolerance) {
            CycleOutcome::Saturated { amplitudes } if linear_change <= params.tolerance => {
                CycleOutcome::Unresolved { amplitudes }
            }
            outcome => outcome,
        };
        let more = length + params.duration <= params.longest * (1.0 + 1e-12);
        match (&outcome, trajectory.samples.last()) {
            (CycleOutcome::Growing { .. }, Some(last)) if more => state = last.state,
            _ => break outcome,
        }
    };
    // the resting angle on the circle: a rivulet that ran round k times and settled rests where
    // it would have without the turns
    let mean_phi_shift = envelope.last().map_or(f64::NAN, |w| {
        use std::f64::consts::{PI, TAU};
        (w.mean_phi - setup.phi0 + PI).rem_euclid(TAU) - PI
    });
    Ok(BranchRun {
        start,
        outcome,
        envelope,
        mean_phi_shift,
        length,
        normal_force,
    })
}

/// The branch of each case at every speed of `speeds` (m/s): the linear Lambda there and one
/// quasi-steady run per start of `params` (in parallel over speeds and starts).
///
/// # Errors
/// A linear analysis or a run failing for a reason other than the model's own stop.
pub fn limit_cycle_branch(
    scenario: &Scenario,
    cases: &[BranchCase],
    speeds: &[f64],
    params: &BranchParams,
) -> Result<Vec<CaseBranch>> {
    cases
        .iter()
        .map(|case| {
            let scenario = scenario.with_cable(case.cable)?;
            let problem = StabilityProblem::new(*scenario.cable(), scenario.coefficients());
            let speeds = speeds
                .par_iter()
                .map(|&u| -> Result<SpeedBranch> {
                    let Ok(setup) = coupled_setup(&scenario, u)? else {
                        return Ok(SpeedBranch {
                            wind_speed: u,
                            lambda: None,
                            runs: Vec::new(),
                        });
                    };
                    let lambda = problem
                        .analyse_with(scenario.phi0_rule(), u, case.characteristic_radius)?
                        .stability_index();
                    let linear_change = (lambda * scenario.cable().omega() * params.window)
                        .exp_m1()
                        .abs();
                    let runs = params
                        .starts
                        .par_iter()
                        .map(|&s| {
                            branch_run(
                                &scenario,
                                &setup,
                                case.characteristic_radius,
                                s,
                                params,
                                linear_change,
                            )
                        })
                        .collect::<Result<Vec<_>>>()?;
                    Ok(SpeedBranch {
                        wind_speed: u,
                        lambda: Some(lambda),
                        runs,
                    })
                })
                .collect::<Result<Vec<_>>>()?;
            Ok(CaseBranch {
                case: *case,
                speeds,
            })
        })
        .collect()
}
