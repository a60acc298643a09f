//! The dimensionless groups of eqs. (24) and (32).
//!
//!   mu_1 = m_r / (2 (m + m_r)),          xi_x = c_x / (2 (m + m_r) omega),
//!   xi_y = c_y / (2 (m + m_r) gamma omega), xi_phi = c_phi / (2 m_r R omega),
//!   mu_2 = g / (R omega^2),              mu_3 = rho_a D U / (2 (m + m_r) omega),
//!   mu_4 = 2 rho_a D U / (m_r omega),    mu_5 = R_c / D,   mu_6 = U / (omega D).

use serde::{Deserialize, Serialize};

use crate::params::{CableParams, OperatingPoint};

/// The groups of eqs. (24) and (32) for one cable and operating point.
#[derive(Debug, Clone, Copy, PartialEq, Serialize, Deserialize)]
#[allow(missing_docs)] // each field is the paper's symbol, defined in the module documentation
pub struct DimensionlessGroups {
    pub omega: f64,
    pub gamma: f64,
    pub mu1: f64,
    pub mu2: f64,
    pub mu3: f64,
    pub mu4: f64,
    pub mu5: f64,
    pub mu6: f64,
    pub xi_x: f64,
    pub xi_y: f64,
    pub xi_phi: f64,
}

impl DimensionlessGroups {
    /// The groups; the inputs are assumed validated.
    pub fn new(p: &CableParams, op: &OperatingPoint) -> Self {
        let omega = p.omega();
        let total = p.total_mass();
        let (d, r, u) = (p.diameter, p.radius(), op.wind_speed);
        Self {
            omega,
            gamma: p.frequency_ratio,
            mu1: p.rivulet_mass / (2.0 * total),
            mu2: p.gravity / (r * omega * omega),
            mu3: p.air_density * d * u / (2.0 * total * omega),
            mu4: 2.0 * p.air_density * d * u / (p.rivulet_mass * omega),
            mu5: op.characteristic_radius / d,
            mu6: u / (omega * d),
            xi_x: p.damping_x / (2.0 * total * omega),
            xi_y: p.damping_y / (2.0 * total * p.frequency_ratio * omega),
            xi_phi: p.damping_rivulet / (2.0 * p.rivulet_mass * r * omega),
        }
    }
}
