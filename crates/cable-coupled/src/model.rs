//! The nonlinear equations of motion of the section with a rivulet, eqs. (21)-(27), in SI units.
//!
//! With the spring origin at X^ = Y^ = 0, k_y = gamma^2 k_x and M = m + m_r:
//!
//! ```text
//! M X'' + m_r R phi'' sin phi + m_r R phi'^2 cos phi + c_x X' + k_x X = f_x
//! M Y'' + m_r R phi'' cos phi - m_r R phi'^2 sin phi + c_y Y' + k_y Y = f_y - M g
//! m_r X'' sin phi + m_r Y'' cos phi + m_r R phi''            = -F - M^/R - m_r g cos phi      (23)
//! F = F_0 + c_phi phi',   F_0 = -m_r g cos phi0 - rho_a D U^2 C_m(phi0)                      (26, 27)
//! N = m_r (g + Y'') sin phi - m_r X'' cos phi - m_r R phi'^2                                  (22)
//! ```
//!
//! (primes: d/dT). N is the net normal force the surface (contact, adhesion, normal pressure)
//! must exert on the rivulet along the outward normal to keep it on the circle; a rivulet on the
//! upper half at rest needs N = m_r g sin phi > 0. The loads f_x, f_y, M^ come from a
//! [`crate::ForceModel`]. The mechanical energy
//! E = 1/2 m |R_A'|^2 + 1/2 m_r |R_B'|^2 + 1/2 k_x X^2 + 1/2 k_y Y^2 + M g Y + m_r g R sin phi + F_0 R phi
//! is conserved without wind and damping.

use cable_linear::CableParams;
use nalgebra::{Matrix3, Vector3};
use serde::{Deserialize, Serialize};

use crate::error::{CoupledError, Result};

/// The state: absolute positions (spring origin at 0) and rates, SI.
#[derive(Debug, Clone, Copy, PartialEq, Default, Serialize, Deserialize)]
pub struct CableState {
    /// X, m.
    pub x: f64,
    /// Y, m.
    pub y: f64,
    /// phi, rad (clockwise from the wind).
    pub phi: f64,
    /// dX/dT, m/s.
    pub x_rate: f64,
    /// dY/dT, m/s.
    pub y_rate: f64,
    /// dphi/dT, rad/s.
    pub phi_rate: f64,
}

impl CableState {
    /// As an array [X, Y, phi, X', Y', phi'].
    pub fn to_array(&self) -> [f64; 6] {
        [
            self.x,
            self.y,
            self.phi,
            self.x_rate,
            self.y_rate,
            self.phi_rate,
        ]
    }
    /// From [X, Y, phi, X', Y', phi'].
    pub fn from_array(a: [f64; 6]) -> Self {
        Self {
            x: a[0],
            y: a[1],
            phi: a[2],
            x_rate: a[3],
            y_rate: a[4],
            phi_rate: a[5],
        }
    }
}

/// Aerodynamic loads on the section, SI: f_x, f_y in N/m, the counter-clockwise torque in N m/m.
#[derive(Debug, Clone, Copy, PartialEq, Default, Serialize, Deserialize)]
pub struct AeroLoads {
    /// f_x, N/m.
    pub force_x: f64,
    /// f_y, N/m.
    pub force_y: f64,
    /// M^, N m/m.
    pub moment: f64,
}

/// The cable, the wind speed and phi0 (which fix F_0 of eq. 27).
#[derive(Debug, Clone, Copy, PartialEq, Serialize, Deserialize)]
pub struct SectionModel {
    /// The cable.
    pub params: CableParams,
    /// The mean wind speed U, m/s (0 allowed: no wind).
    pub wind_speed: f64,
    /// The equilibrium angle phi0, rad.
    pub phi0: f64,
    /// F_0 of eq. (27), N/m.
    pub static_friction: f64,
}

impl SectionModel {
    /// The model; `moment_coefficient` is C_m(phi0) of the coefficient set in use.
    ///
    /// # Errors
    /// Invalid cable parameters, a negative or non-finite wind speed, a non-finite phi0.
    pub fn new(
        params: CableParams,
        wind_speed: f64,
        phi0: f64,
        moment_coefficient: f64,
    ) -> Result<Self> {
        params.validate()?;
        if !(wind_speed.is_finite() && wind_speed >= 0.0) {
            return Err(CoupledError::InvalidParameter {
                name: "U (wind_speed)",
                value: wind_speed,
                requirement: "finite and >= 0",
            });
        }
        if !(phi0.is_finite() && moment_coefficient.is_finite()) {
            return Err(CoupledError::InvalidParameter {
                name: "phi0",
                value: phi0,
                requirement: "finite, with finite C_m(phi0)",
            });
        }
        let static_friction = params.static_friction(wind_speed, phi0, moment_coefficient);
        Ok(Self {
            params,
            wind_speed,
            phi0,
            static_friction,
        })
    }

    /// k_x as the dimensionless equations use it: (m + m_r) omega^2 (equal to k_x unless omega is
    /// overridden).
    pub fn stiffness_x(&self) -> f64 {
        self.params.total_mass() * self.params.omega().powi(2)
    }

    /// k_y = gamma^2 k_x.
    pub fn stiffness_y(&self) -> f64 {
        self.params.frequency_ratio.powi(2) * self.stiffness_x()
    }

    /// The mass matrix of (23) at angle `phi`.
    pub fn mass_matrix(&self, phi: f64) -> Matrix3<f64> {
        let p = &self.params;
        let (s, c) = phi.sin_cos();
        let (m, mr, r) = (p.total_mass(), p.rivulet_mass, p.radius());
        Matrix3::new(
            m,
            0.0,
            mr * r * s,
            0.0,
            m,
            mr * r * c,
            mr * s,
            mr * c,
            mr * r,
        )
    }

    /// [X'', Y'', phi''] under `loads`.
    ///
    /// # Errors
    /// [`CoupledError::NonFiniteAccelerations`] (naming the state and the loads) if the state or
    /// loads are not finite.
    pub fn accelerations(&self, state: &CableState, loads: &AeroLoads) -> Result<Vector3<f64>> {
        let p = &self.params;
        let (s, c) = state.phi.sin_cos();
        let (m, mr, r, g) = (p.total_mass(), p.rivulet_mass, p.radius(), p.gravity);
        let w2 = state.phi_rate * state.phi_rate;
        let friction = self.static_friction + p.damping_rivulet * state.phi_rate;
        let rhs = Vector3::new(
            loads.force_x
                - mr * r * w2 * c
                - p.damping_x * state.x_rate
                - self.stiffness_x() * state.x,
            loads.force_y + mr * r * w2 * s
                - p.damping_y * state.y_rate
                - self.stiffness_y() * state.y
                - m * g,
            -friction - loads.moment / r - mr * g * c,
        );
        // det = m_r R M (M - m_r) > 0: the mass matrix is always invertible.
        let accel = self
            .mass_matrix(state.phi)
            .lu()
            .solve(&rhs)
            .unwrap_or_else(Vector3::zeros);
        if accel.iter().any(|a| !a.is_finite()) {
            return Err(CoupledError::NonFiniteAccelerations {
                state: state.to_array(),
                loads: [loads.force_x, loads.force_y, loads.moment],
            });
        }
        Ok(accel)
    }

    /// The normal force N of (22) for the state and its accelerations, N/m.
    pub fn normal_force(&self, state: &CableState, accel: &Vector3<f64>) -> f64 {
        let p = &self.params;
        let (s, c) = state.phi.sin_cos();
        p.rivulet_mass
            * ((p.gravity + accel[1]) * s - accel[0] * c - p.radius() * state.phi_rate.powi(2))
    }

    /// The mechanical energy (see the module documentation), J/m.
    pub fn energy(&self, state: &CableState) -> f64 {
        let p = &self.params;
        let (s, c) = state.phi.sin_cos();
        let r = p.radius();
        let rivulet_vx = state.x_rate + r * s * state.phi_rate;
        let rivulet_vy = state.y_rate + r * c * state.phi_rate;
        0.5 * p.mass * (state.x_rate.powi(2) + state.y_rate.powi(2))
            + 0.5 * p.rivulet_mass * (rivulet_vx.powi(2) + rivulet_vy.powi(2))
            + 0.5 * self.stiffness_x() * state.x.powi(2)
            + 0.5 * self.stiffness_y() * state.y.powi(2)
            + p.total_mass() * p.gravity * state.y
            + p.rivulet_mass * p.gravity * r * s
            + self.static_friction * r * state.phi
    }

    /// The static equilibrium under the steady loads `loads` at phi = phi0.
    pub fn equilibrium(&self, loads: &AeroLoads) -> CableState {
        CableState {
            x: loads.force_x / self.stiffness_x(),
            y: (loads.force_y - self.params.total_mass() * self.params.gravity)
                / self.stiffness_y(),
            phi: self.phi0,
            ..CableState::default()
        }
    }
}
