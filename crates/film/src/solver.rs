//! Time integration of the discrete film equation: the one implicit step (`FilmSolver::step`)
//! and the loops that drive it (`run_for`, `run_to_steady`).
//!
//! The step is backward Euler, h^{n+1} = h^n + Delta t rate(h^{n+1}), solved by Newton's method
//! with the exact Jacobian (a cyclic pentadiagonal matrix, `banded.rs`). It is unconditionally
//! stable for the stiff fourth-order capillary term, whose explicit limit is
//! Delta t < d^4 3 mu R^4 / (8 sigma h^3) (about 1e-4 s for a 1 mm film on 256 cells).
//!
//! * Water: every Newton iterate conserves sum_i h_i exactly (the Jacobian's columns sum to the
//!   diagonal), so the water content changes only by rounding.
//! * Positivity: the precursor film's disjoining pressure (`discrete.rs`) holds the film near
//!   `NumericsParams::precursor` where it would drain; and a step whose result has any h <= 0, or
//!   whose Newton iteration does not reach its tolerance, is rejected and retried at half the
//!   step, so no negative thickness is ever returned. A uniform film thinner than the precursor
//!   is refused.
//! * Step size: `run_*` grow the step by 1.5 after a step that needed at most three Newton
//!   iterations, up to `max_step`; the steady state, reached over many such steps, does not depend
//!   on them (backward Euler's steady states are those of the discrete equation).

use serde::{Deserialize, Serialize};

use crate::discrete::{Faces, cell_centre};
use crate::error::{FilmError, Result, require_finite, require_positive};
use crate::loading::AirLoading;
use crate::params::{FilmParams, NumericsParams};

/// The film at one instant.
#[derive(Debug, Clone, PartialEq, Serialize, Deserialize)]
pub struct FilmState {
    /// Time, s.
    pub time: f64,
    /// Thickness h_i of each cell, m (cell i centred at theta = (i + 1/2) 2 pi / N).
    pub thickness: Vec<f64>,
}

impl FilmState {
    /// The angle of each cell centre, rad.
    pub fn angles(&self) -> Vec<f64> {
        let n = self.thickness.len();
        (0..n).map(|i| cell_centre(i, n)).collect()
    }
}

/// What one accepted step did.
#[derive(Debug, Clone, Copy, PartialEq)]
pub struct StepReport {
    /// The step taken, s.
    pub step: f64,
    /// Newton iterations.
    pub iterations: usize,
    /// max |h^{n+1} - h^n| / (Delta t max h), 1/s: the relative rate of change.
    pub relative_rate: f64,
}

/// A film on one section under one loading.
pub struct FilmSolver {
    params: FilmParams,
    numerics: NumericsParams,
    faces: Faces,
}

impl std::fmt::Debug for FilmSolver {
    fn fmt(&self, f: &mut std::fmt::Formatter<'_>) -> std::fmt::Result {
        f.debug_struct("FilmSolver")
            .field("params", &self.params)
            .field("numerics", &self.numerics)
            .finish_non_exhaustive()
    }
}

impl FilmSolver {
    /// A solver for `params` under `loading`, sampled once at the cell faces, on a fixed
    /// section.
    ///
    /// # Errors
    /// [`FilmError::InvalidParameter`] for a bad parameter, or a loading that is not finite at
    /// some face ([`FilmError::InvalidProfileValue`]).
    pub fn new(
        params: FilmParams,
        numerics: NumericsParams,
        loading: &dyn AirLoading,
    ) -> Result<Self> {
        Self::in_moving_frame(params, numerics, loading, [0.0; 2])
    }

    /// A solver on a section accelerating at `acceleration` = (a_x, a_y) m/s^2 (x downwind, y
    /// up, in the plane of the section): in the section's frame the water feels the gravity
    /// (-a_x, -g - a_y) (`discrete.rs`). The film has no inertia of its own (the lubrication
    /// equation), so a section whose acceleration changes is followed by one solver per interval
    /// over which it is held.
    ///
    /// # Errors
    /// As [`FilmSolver::new`], and [`FilmError::InvalidParameter`] for an acceleration that is
    /// not finite.
    pub fn in_moving_frame(
        params: FilmParams,
        numerics: NumericsParams,
        loading: &dyn AirLoading,
        acceleration: [f64; 2],
    ) -> Result<Self> {
        params.validate()?;
        numerics.validate()?;
        for (name, value) in [
            ("section acceleration a_x (m/s^2)", acceleration[0]),
            ("section acceleration a_y (m/s^2)", acceleration[1]),
        ] {
            if !value.is_finite() {
                return Err(FilmError::InvalidParameter {
                    name,
                    value,
                    expected: "finite",
                });
            }
        }
        let faces = Faces::new(
            &params,
            loading,
            acceleration,
            numerics.cells,
            numerics.precursor,
        );
        require_finite("air pressure gradient at the faces", &faces.body)?;
        require_finite("wall shear at the faces", &faces.shear)?;
        Ok(Self {
            params,
            numerics,
            faces,
        })
    }

    /// The physical parameters.
    pub fn params(&self) -> &FilmParams {
        &self.params
    }

    /// The numerical parameters.
    pub fn numerics(&self) -> &NumericsParams {
        &self.numerics
    }

    /// A uniform film of thickness `h0` at t = 0.
    ///
    /// # Errors
    /// [`FilmError::InvalidParameter`] unless precursor <= h0 < R / 10 (a thin film).
    pub fn uniform(&self, h0: f64) -> Result<FilmState> {
        if !(h0.is_finite() && h0 >= self.numerics.precursor && h0 < 0.1 * self.params.radius) {
            return Err(FilmError::InvalidParameter {
                name: "uniform thickness h0 (m)",
                value: h0,
                expected: ">= the precursor thickness and < R / 10",
            });
        }
        Ok(FilmState {
            time: 0.0,
            thickness: vec![h0; self.numerics.cells],
        })
    }

    /// A film of the given thickness per cell at t = 0.
    ///
    /// # Errors
    /// [`FilmError::ProfileLength`] unless there is one value per cell,
    /// [`FilmError::InvalidProfileValue`] for a value that is not finite and positive.
    pub fn state(&self, thickness: Vec<f64>) -> Result<FilmState> {
        if thickness.len() != self.numerics.cells {
            return Err(FilmError::ProfileLength {
                what: "initial thickness",
                expected: "one value per cell (NumericsParams::cells)",
                found: thickness.len(),
            });
        }
        if let Some((index, &value)) = thickness
            .iter()
            .enumerate()
            .find(|(_, v)| !(v.is_finite() && **v > 0.0))
        {
            return Err(FilmError::InvalidProfileValue {
                what: "initial thickness (m)",
                index,
                value,
                expected: "finite and > 0",
            });
        }
        Ok(FilmState {
            time: 0.0,
            thickness,
        })
    }

    /// dh/dt of every cell at `state`, m/s (the discrete right-hand side).
    pub fn rate(&self, state: &FilmState) -> Vec<f64> {
        self.faces.rate(&state.thickness)
    }

    /// The water per unit length of cable, kg/m: rho_w R sum_i h_i d (to leading order in h/R).
    pub fn water_per_length(&self, state: &FilmState) -> f64 {
        let n = state.thickness.len() as f64;
        self.params.water_density
            * self.params.radius
            * std::f64::consts::TAU
            * (state.thickness.iter().sum::<f64>() / n)
    }

    /// One backward-Euler step of `step` seconds from `state`, or `None` when it must be retried
    /// smaller (Newton did not converge, or the result would not be positive).
    pub fn try_step(&self, state: &FilmState, step: f64) -> Option<(FilmState, StepReport)> {
        let old = &state.thickness;
        let mut h = old.clone();
        let scale = old.iter().fold(0.0_f64, |m, v| m.max(*v));
        for iteration in 1..=self.numerics.newton_iterations {
            let rate = self.faces.rate(&h);
            let residual: Vec<f64> = (0..h.len())
                .map(|i| -(h[i] - old[i] - step * rate[i]))
                .collect();
            let matrix = self.faces.step_matrix(&h, step, 1.0);
            let update = matrix.solve(&residual)?;
            let size = update.iter().fold(0.0_f64, |m, v| m.max(v.abs()));
            for (hi, ui) in h.iter_mut().zip(&update) {
                *hi += ui;
            }
            if !size.is_finite() || h.iter().any(|v| v.is_nan() || *v <= 0.0) {
                return None;
            }
            if size <= self.numerics.newton_tolerance * scale {
                let change = h
                    .iter()
                    .zip(old)
                    .fold(0.0_f64, |m, (a, b)| m.max((a - b).abs()));
                let report = StepReport {
                    step,
                    iterations: iteration,
                    relative_rate: change / (step * scale),
                };
                let next = FilmState {
                    time: state.time + step,
                    thickness: h,
                };
                return Some((next, report));
            }
        }
        None
    }

    /// One step of at most `step` seconds: halved until it is accepted.
    ///
    /// # Errors
    /// [`FilmError::NoConvergence`] when the step falls below `NumericsParams::min_step`.
    pub fn step(&self, state: &FilmState, step: f64) -> Result<(FilmState, StepReport)> {
        let mut dt = step;
        loop {
            if let Some(done) = self.try_step(state, dt) {
                return Ok(done);
            }
            dt *= 0.5;
            if dt < self.numerics.min_step {
                return Err(FilmError::NoConvergence {
                    time_s: state.time,
                    step_s: dt,
                });
            }
        }
    }

    /// Advance `state` by `duration` seconds with adaptive steps; `record` sees every accepted
    /// state.
    ///
    /// # Errors
    /// [`FilmError::NoConvergence`] as [`FilmSolver::step`].
    pub fn run_for(
        &self,
        state: FilmState,
        duration: f64,
        mut record: impl FnMut(&FilmState, &StepReport),
    ) -> Result<FilmState> {
        let end = state.time + duration;
        let mut state = state;
        let mut dt = self.numerics.initial_step;
        while state.time < end * (1.0 - 1e-15) {
            let (next, report) = self.step(&state, dt.min(end - state.time))?;
            record(&next, &report);
            dt = grown(report, self.numerics.max_step);
            state = next;
        }
        Ok(state)
    }

    /// Advance `state` until the relative rate of change max|dh/dt| / max h falls below
    /// `tolerance` (1/s), or `max_time` seconds pass. Returns the state and whether it is steady.
    ///
    /// # Errors
    /// [`FilmError::NoConvergence`] as [`FilmSolver::step`]; [`FilmError::InvalidParameter`] for
    /// a tolerance or time that is not positive.
    pub fn run_to_steady(
        &self,
        state: FilmState,
        tolerance: f64,
        max_time: f64,
    ) -> Result<(FilmState, bool)> {
        require_positive(&[
            ("steady tolerance (1/s)", tolerance),
            ("max_time (s)", max_time),
        ])?;
        let end = state.time + max_time;
        let mut state = state;
        let mut dt = self.numerics.initial_step;
        while state.time < end {
            let (next, report) = self.step(&state, dt.min(end - state.time))?;
            state = next;
            if report.relative_rate < tolerance {
                return Ok((state, true));
            }
            dt = grown(report, self.numerics.max_step);
        }
        Ok((state, false))
    }
}

/// The next step after `report`: 1.5 times longer after an easy Newton solve.
fn grown(report: StepReport, max_step: f64) -> f64 {
    if report.iterations <= 3 {
        (report.step * 1.5).min(max_step)
    } else {
        report.step
    }
}
