//! Physical parameters of the section model (SI units) and the paper's two presets.
//!
//! Section 2 of the paper: a rigid cable section of mass m per unit length on springs k_x,
//! k_y = gamma^2 k_x and dampers c_x, c_y; a rivulet of mass m_r on its surface at radius
//! R = D/2 with viscous friction c_phi (eq. 26). Section 3 gives the values of [`CableParams::light`]
//! and, for Figs 14, 15, 24 and 25, [`CableParams::heavy`].
//!
//! The natural frequency omega = sqrt(k_x / (m + m_r)) sets the dimensionless time t = omega T.
//! The paper prints omega = 4.833 rad/s where the formula gives 4.8417 rad/s; `omega_override`
//! reproduces the printed value. An override means k_x = (m + m_r) omega^2 in the dimensionless
//! equations, exactly as the paper's matrices (34), whose x stiffness is 1, assume.

use serde::{Deserialize, Serialize};

use crate::error::{LinearError, Result};

/// Parameters of the cable section and rivulet, SI units.
#[derive(Debug, Clone, Copy, PartialEq, Serialize, Deserialize)]
#[non_exhaustive]
pub struct CableParams {
    /// Cable diameter D, m.
    pub diameter: f64,
    /// Cable mass per unit length m, kg/m.
    pub mass: f64,
    /// Rivulet mass per unit length m_r, kg/m.
    pub rivulet_mass: f64,
    /// Air density rho_a, kg/m^3.
    pub air_density: f64,
    /// Horizontal stiffness per unit length k_x, N/m^2.
    pub stiffness_x: f64,
    /// Frequency ratio gamma = sqrt(k_y / k_x).
    pub frequency_ratio: f64,
    /// Horizontal damping c_x, N s/m^2.
    pub damping_x: f64,
    /// Vertical damping c_y, N s/m^2.
    pub damping_y: f64,
    /// Rivulet friction coefficient c_phi of eq. (26), N s/m.
    pub damping_rivulet: f64,
    /// Gravitational acceleration g, m/s^2.
    pub gravity: f64,
    /// Natural frequency omega, rad/s, replacing sqrt(k_x / (m + m_r)) when set.
    pub omega_override: Option<f64>,
}

impl CableParams {
    /// Section 3, light damping (0.15 % of critical): c_x = 0.96, c_y = 0.96 gamma N s/m^2,
    /// c_phi = 0.01 N s/m (Figs 5-13).
    pub fn light() -> Self {
        let frequency_ratio = 2.2;
        Self {
            diameter: 0.18,
            mass: 68.0,
            rivulet_mass: 0.254,
            air_density: 1.293,
            stiffness_x: 1600.0,
            frequency_ratio,
            damping_x: 0.96,
            damping_y: 0.96 * frequency_ratio,
            damping_rivulet: 0.01,
            gravity: 9.81,
            omega_override: None,
        }
    }

    /// Section 3, heavy damping: c_x = 4.80, c_y = 4.80 gamma N s/m^2, c_phi = 0.05 N s/m
    /// (Figs 14, 15, 24, 25).
    pub fn heavy() -> Self {
        let light = Self::light();
        Self {
            damping_x: 4.80,
            damping_y: 4.80 * light.frequency_ratio,
            damping_rivulet: 0.05,
            ..light
        }
    }

    /// These parameters with D = `diameter` (m).
    #[must_use]
    pub fn with_diameter(self, diameter: f64) -> Self {
        Self { diameter, ..self }
    }

    /// These parameters with m = `mass` (kg/m).
    #[must_use]
    pub fn with_mass(self, mass: f64) -> Self {
        Self { mass, ..self }
    }

    /// These parameters with m_r = `rivulet_mass` (kg/m).
    #[must_use]
    pub fn with_rivulet_mass(self, rivulet_mass: f64) -> Self {
        Self {
            rivulet_mass,
            ..self
        }
    }

    /// These parameters with rho_a = `air_density` (kg/m^3).
    #[must_use]
    pub fn with_air_density(self, air_density: f64) -> Self {
        Self {
            air_density,
            ..self
        }
    }

    /// These parameters with k_x = `stiffness_x` (N/m^2).
    #[must_use]
    pub fn with_stiffness_x(self, stiffness_x: f64) -> Self {
        Self {
            stiffness_x,
            ..self
        }
    }

    /// These parameters with gamma = `frequency_ratio`.
    #[must_use]
    pub fn with_frequency_ratio(self, frequency_ratio: f64) -> Self {
        Self {
            frequency_ratio,
            ..self
        }
    }

    /// These parameters with c_x = `damping_x` (N s/m^2).
    #[must_use]
    pub fn with_damping_x(self, damping_x: f64) -> Self {
        Self { damping_x, ..self }
    }

    /// These parameters with c_y = `damping_y` (N s/m^2).
    #[must_use]
    pub fn with_damping_y(self, damping_y: f64) -> Self {
        Self { damping_y, ..self }
    }

    /// These parameters with c_phi = `damping_rivulet` (N s/m).
    #[must_use]
    pub fn with_damping_rivulet(self, damping_rivulet: f64) -> Self {
        Self {
            damping_rivulet,
            ..self
        }
    }

    /// These parameters with g = `gravity` (m/s^2).
    #[must_use]
    pub fn with_gravity(self, gravity: f64) -> Self {
        Self { gravity, ..self }
    }

    /// These parameters with omega = `omega_override` (rad/s) in place of sqrt(k_x / (m + m_r)),
    /// or the formula again for `None`.
    #[must_use]
    pub fn with_omega_override(self, omega_override: Option<f64>) -> Self {
        Self {
            omega_override,
            ..self
        }
    }

    /// The radius R = D/2, m.
    pub fn radius(&self) -> f64 {
        0.5 * self.diameter
    }

    /// The natural frequency omega used for t = omega T, rad/s.
    pub fn omega(&self) -> f64 {
        self.omega_override
            .unwrap_or_else(|| (self.stiffness_x / self.total_mass()).sqrt())
    }

    /// m + m_r, kg/m.
    pub fn total_mass(&self) -> f64 {
        self.mass + self.rivulet_mass
    }

    /// The rivulet's torque balance without friction, N/m: its weight against the aerodynamic
    /// torque at phi0 in a wind U,
    ///
    /// h(phi0) = m_r g cos(phi0) + rho_a D U^2 C_m(phi0),
    ///
    /// with `moment_coefficient` = C_m(phi0). It vanishes at the frictionless equilibrium
    /// ([`crate::equilibrium::FrictionlessEquilibrium`]); otherwise the static friction of
    /// eq. (27) holds the rivulet there: F_0 = -h ([`Self::static_friction`]).
    pub fn rivulet_torque_balance(
        &self,
        wind_speed: f64,
        phi0: f64,
        moment_coefficient: f64,
    ) -> f64 {
        self.rivulet_torque_balance_from_cos(wind_speed, phi0.cos(), moment_coefficient)
    }

    /// [`Self::rivulet_torque_balance`] given cos(phi0) instead of phi0 (for scans that reuse the
    /// cosines), N/m.
    pub fn rivulet_torque_balance_from_cos(
        &self,
        wind_speed: f64,
        cos_phi0: f64,
        moment_coefficient: f64,
    ) -> f64 {
        self.rivulet_mass * self.gravity * cos_phi0
            + self.air_density * self.diameter * wind_speed * wind_speed * moment_coefficient
    }

    /// d h / d phi0 = -m_r g sin(phi0) + rho_a D U^2 C_m'(phi0), N/m per radian, with
    /// `moment_slope` = C_m'(phi0) per radian: positive where the rivulet is statically stable
    /// (a positive rivulet stiffness `G_k[3,3]` of eq. 34).
    pub fn rivulet_torque_balance_slope(
        &self,
        wind_speed: f64,
        phi0: f64,
        moment_slope: f64,
    ) -> f64 {
        -self.rivulet_mass * self.gravity * phi0.sin()
            + self.air_density * self.diameter * wind_speed * wind_speed * moment_slope
    }

    /// F_0 of eq. (27), N/m: the static friction that makes phi0 an equilibrium,
    /// F_0 = -m_r g cos(phi0) - rho_a D U^2 C_m(phi0).
    pub fn static_friction(&self, wind_speed: f64, phi0: f64, moment_coefficient: f64) -> f64 {
        -self.rivulet_torque_balance(wind_speed, phi0, moment_coefficient)
    }

    /// Check every parameter: positive masses, stiffness, diameter, density, gravity and
    /// frequency ratio; non-negative damping; finite everything.
    ///
    /// # Errors
    /// [`LinearError::InvalidParameter`] naming the first offending parameter.
    pub fn validate(&self) -> Result<()> {
        let positive = [
            ("D (diameter)", self.diameter),
            ("m (mass)", self.mass),
            ("m_r (rivulet_mass)", self.rivulet_mass),
            ("rho_a (air_density)", self.air_density),
            ("k_x (stiffness_x)", self.stiffness_x),
            ("gamma (frequency_ratio)", self.frequency_ratio),
            ("g (gravity)", self.gravity),
        ];
        for (name, value) in positive {
            require(
                name,
                value,
                value.is_finite() && value > 0.0,
                "finite and > 0",
            )?;
        }
        let non_negative = [
            ("c_x (damping_x)", self.damping_x),
            ("c_y (damping_y)", self.damping_y),
            ("c_phi (damping_rivulet)", self.damping_rivulet),
        ];
        for (name, value) in non_negative {
            require(
                name,
                value,
                value.is_finite() && value >= 0.0,
                "finite and >= 0",
            )?;
        }
        if let Some(omega) = self.omega_override {
            require(
                "omega (omega_override)",
                omega,
                omega.is_finite() && omega > 0.0,
                "finite and > 0",
            )?;
        }
        Ok(())
    }
}

/// Where the linearisation is made: wind speed, characteristic radius and equilibrium angle.
#[derive(Debug, Clone, Copy, PartialEq, Serialize, Deserialize)]
pub struct OperatingPoint {
    /// Mean wind speed U, m/s (> 0).
    pub wind_speed: f64,
    /// Characteristic radius R_c = |AC| of eq. (16), m, with 0 <= R_c <= R.
    pub characteristic_radius: f64,
    /// Equilibrium rivulet angle phi0, radians, clockwise from the wind.
    pub phi0: f64,
}

impl OperatingPoint {
    /// Check U > 0, 0 <= R_c <= R (R from `params`), phi0 finite.
    ///
    /// # Errors
    /// [`LinearError::InvalidParameter`] naming the offending value.
    pub fn validate(&self, params: &CableParams) -> Result<()> {
        let u = self.wind_speed;
        require(
            "U (wind_speed)",
            u,
            u.is_finite() && u > 0.0,
            "finite and > 0",
        )?;
        let rc = self.characteristic_radius;
        require(
            "R_c (characteristic_radius)",
            rc,
            rc.is_finite() && (0.0..=params.radius()).contains(&rc),
            "0 <= R_c <= R = D/2",
        )?;
        require("phi0", self.phi0, self.phi0.is_finite(), "finite")
    }
}

fn require(name: &'static str, value: f64, ok: bool, requirement: &'static str) -> Result<()> {
    if ok {
        Ok(())
    } else {
        Err(LinearError::InvalidParameter {
            name,
            value,
            requirement,
        })
    }
}
