//! The linearised section per unit length, in SI units: the equations (33)-(35) before they are
//! made dimensionless, split into the section's springs and dampers and everything else.
//!
//! With q = (X, Y, phi~) (m, m, rad) in physical time T, the section's equations of motion about
//! z0 are M q_TT + C q_T + K q = 0 with, from the dimensionless G_m, G_d, G_k of
//! [`crate::LinearSystem`],
//!
//! ```text
//! M = S G_m P^-1 / omega^2,   C = S G_d P^-1 / omega,   K = S G_k P^-1,
//! P = diag(D, D, 1),          S = diag((m + m_r) D omega^2, (m + m_r) D omega^2, m_r R^2 omega^2),
//! ```
//!
//! so the first two rows are forces per unit length (N/m) and the third the rivulet's torque per
//! unit length (N m/m). The section's springs and structural dampers,
//!
//! ```text
//! K_s = diag(k_x, gamma^2 k_x, 0),   C_s = diag(c_x, c_y, 0),   k_x = (m + m_r) omega^2,
//! ```
//!
//! are [`PerLengthMatrices::structural`]; what is left, the inertia of cable and rivulet, the
//! quasi-steady air loads, the rivulet's weight and its own friction c_phi, does not depend on
//! omega ([`PerLengthMatrices::loads`]). A cable assembled from strips (crate module
//! [`crate::strip`]) takes the loads of each strip and the springs from its modes.

use nalgebra::Matrix3;
use serde::{Deserialize, Serialize};

use crate::matrices::LinearSystem;
use crate::params::CableParams;

/// Mass, damping and stiffness matrices of the section per unit length, SI (rows: N/m, N/m,
/// N m/m; columns: X in m, Y in m, phi~ in rad).
#[derive(Debug, Clone, Copy, PartialEq, Serialize, Deserialize)]
pub struct SectionMatrices {
    /// M, acting on q_TT.
    pub mass: Matrix3<f64>,
    /// C, acting on q_T.
    pub damping: Matrix3<f64>,
    /// K, acting on q.
    pub stiffness: Matrix3<f64>,
}

/// The whole section per unit length and its two parts.
#[derive(Debug, Clone, Copy, PartialEq, Serialize, Deserialize)]
pub struct PerLengthMatrices {
    /// Everything: M q_TT + C q_T + K q = 0 is the section model in physical time.
    pub total: SectionMatrices,
    /// The section's springs and structural dampers (zero mass).
    pub structural: SectionMatrices,
    /// total - structural: inertia, air loads, the rivulet's weight and friction.
    pub loads: SectionMatrices,
}

impl LinearSystem {
    /// This system per unit length in SI units; `params` must be the cable it was built from.
    pub fn per_unit_length(&self, params: &CableParams) -> PerLengthMatrices {
        let g = &self.groups;
        let omega = g.omega;
        let total_mass = params.total_mass();
        let d = params.diameter;
        let r = params.radius();
        let force_row = total_mass * d * omega * omega;
        let torque_row = params.rivulet_mass * r * r * omega * omega;
        let rows =
            Matrix3::from_diagonal(&nalgebra::Vector3::new(force_row, force_row, torque_row));
        let columns = Matrix3::from_diagonal(&nalgebra::Vector3::new(1.0 / d, 1.0 / d, 1.0));
        let total = SectionMatrices {
            mass: rows * self.mass * columns / (omega * omega),
            damping: rows * self.damping * columns / omega,
            stiffness: rows * self.stiffness * columns,
        };
        let stiffness_x = total_mass * omega * omega;
        let structural = SectionMatrices {
            mass: Matrix3::zeros(),
            damping: Matrix3::from_diagonal(&nalgebra::Vector3::new(
                2.0 * g.xi_x * total_mass * omega,
                2.0 * g.xi_y * g.gamma * total_mass * omega,
                0.0,
            )),
            stiffness: Matrix3::from_diagonal(&nalgebra::Vector3::new(
                stiffness_x,
                g.gamma * g.gamma * stiffness_x,
                0.0,
            )),
        };
        let loads = SectionMatrices {
            mass: total.mass,
            damping: total.damping - structural.damping,
            stiffness: total.stiffness - structural.stiffness,
        };
        PerLengthMatrices {
            total,
            structural,
            loads,
        }
    }
}

impl SectionMatrices {
    /// A dry section (no rivulet) of mass `mass` (kg/m) and diameter `diameter` (m) in a normal
    /// wind `wind_speed` (m/s) of density `air_density` (kg/m^3), with the plain cylinder's drag
    /// coefficient `drag_coefficient` and no lift: the quasi-steady loads linearised about rest
    /// give the aerodynamic damping rho D U C_d along the wind and rho D U C_d / 2 across it (the
    /// X-Y block of G_d with C_l = C_l' = C_d' = 0); the rivulet's row and column are zero.
    pub fn dry(
        mass: f64,
        diameter: f64,
        wind_speed: f64,
        air_density: f64,
        drag_coefficient: f64,
    ) -> Self {
        let along = air_density * diameter * wind_speed * drag_coefficient;
        Self {
            mass: Matrix3::from_diagonal(&nalgebra::Vector3::new(mass, mass, 0.0)),
            damping: Matrix3::from_diagonal(&nalgebra::Vector3::new(along, 0.5 * along, 0.0)),
            stiffness: Matrix3::zeros(),
        }
    }
}
