//! Linear time histories of eq. (38), w' = G w, in physical units (Figs 8-13 of the paper).
//!
//! The solution is exact: w(t_k) = E^k w(0) with E = exp(G omega dT), the matrix exponential
//! (nalgebra's scaling-and-squaring Pade approximant), so the only error is rounding. Initial
//! conditions and results are SI: X - X0 = D x~, dX/dT = D omega x~', phi - phi0 = phi~,
//! dphi/dT = omega phi~'.

use nalgebra::Vector6;
use serde::{Deserialize, Serialize};

use crate::analysis::Analysis;
use crate::error::{LinearError, Result};

/// Deviations from the equilibrium (X0, Y0, phi0), SI units.
#[derive(Debug, Clone, Copy, PartialEq, Default, Serialize, Deserialize)]
pub struct Deviation {
    /// X - X0, m.
    pub x: f64,
    /// Y - Y0, m.
    pub y: f64,
    /// phi - phi0, rad.
    pub phi: f64,
    /// dX/dT, m/s.
    pub x_rate: f64,
    /// dY/dT, m/s.
    pub y_rate: f64,
    /// dphi/dT, rad/s.
    pub phi_rate: f64,
}

/// A sampled history.
#[derive(Debug, Clone, PartialEq, Serialize, Deserialize)]
pub struct TimeHistory {
    /// Sample times T, s.
    pub time: Vec<f64>,
    /// The state at each time.
    pub states: Vec<Deviation>,
}

impl Deviation {
    /// The dimensionless state w = (z~, z~') for a cable of diameter `d`, frequency `omega`.
    pub fn to_dimensionless(&self, d: f64, omega: f64) -> Vector6<f64> {
        Vector6::new(
            self.x / d,
            self.y / d,
            self.phi,
            self.x_rate / (d * omega),
            self.y_rate / (d * omega),
            self.phi_rate / omega,
        )
    }

    /// The inverse of [`Self::to_dimensionless`].
    pub fn from_dimensionless(w: &Vector6<f64>, d: f64, omega: f64) -> Self {
        Self {
            x: w[0] * d,
            y: w[1] * d,
            phi: w[2],
            x_rate: w[3] * d * omega,
            y_rate: w[4] * d * omega,
            phi_rate: w[5] * omega,
        }
    }
}

/// The linear response from `initial` over `duration` seconds, sampled every `step` seconds.
///
/// `diameter` is D in m (from the cable parameters of the analysis).
///
/// # Errors
/// [`LinearError::InvalidParameter`] for a non-positive step or duration, or more than 10^7
/// samples.
pub fn linear_history(
    analysis: &Analysis,
    diameter: f64,
    initial: Deviation,
    duration: f64,
    step: f64,
) -> Result<TimeHistory> {
    let invalid = |name, value| LinearError::InvalidParameter {
        name,
        value,
        requirement: "finite and > 0, at most 1e7 samples",
    };
    if !(step.is_finite() && step > 0.0) {
        return Err(invalid("step (s)", step));
    }
    if !(duration.is_finite() && duration > 0.0) || duration / step > 1e7 {
        return Err(invalid("duration (s)", duration));
    }
    let omega = analysis.system.groups.omega;
    let propagator = (analysis.system_matrix * (omega * step)).exp();
    let samples = (duration / step).round() as usize + 1;
    let mut w = initial.to_dimensionless(diameter, omega);
    let mut time = Vec::with_capacity(samples);
    let mut states = Vec::with_capacity(samples);
    for k in 0..samples {
        time.push(k as f64 * step);
        states.push(Deviation::from_dimensionless(&w, diameter, omega));
        w = propagator * w;
    }
    Ok(TimeHistory { time, states })
}
