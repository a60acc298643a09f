//! The nonlinear quasi-steady equations of motion (25) that the linear model linearises.
//!
//! In dimensionless time t = omega T, with z = (x, y, phi~) (x = X/D, y = Y/D, phi = phi0 + phi~):
//!
//! ```text
//! G_m(phi) z'' = Q(z, z'),   G_m(phi) = [[1, 0, mu1 sin phi], [0, 1, mu1 cos phi], [2 sin phi, 2 cos phi, 1]]
//! Q_1 = x^ - mu1 phi'^2 cos phi - 2 xi_x x' - x + f_x / ((m + m_r) D omega^2)
//! Q_2 = g^2 y^ + mu1 phi'^2 sin phi - 2 xi_y g y' - g^2 y + f_y / ((m + m_r) D omega^2) - mu2 / 2
//! Q_3 = -(R F + M^) / (m_r R^2 omega^2) - mu2 cos phi
//! ```
//!
//! with the relative wind of (17)-(18) at the characteristic point C, alpha^ = phi - beta (19),
//! f_x, f_y of (28), M^ = +1/2 rho_a D^2 U_r^2 C_m(alpha^) (eq. 15 as printed; sign conventions in
//! docs/model.md), friction F = F_0 + c_phi omega phi~' (26) and F_0 = -m_r g cos phi0 - rho_a D U^2
//! C_m(phi0) (27), which makes z0 of (36) an equilibrium. Nothing here is linearised: the
//! `cable-coupled` crate integrates it in time, and the tests differentiate it numerically to
//! rebuild G_k and G_d of [`crate::LinearSystem`].

use aero_data::AeroCoefficients;
use nalgebra::{Matrix3, Vector3, Vector6};

use crate::error::Result;
use crate::groups::DimensionlessGroups;
use crate::params::{CableParams, OperatingPoint};

/// The quasi-steady section model at one wind speed, characteristic radius and phi0.
pub struct QuasiSteadyModel<'a> {
    /// The cable.
    pub params: CableParams,
    /// U, R_c and phi0 (phi0 only fixes F_0 and the angle origin).
    pub operating_point: OperatingPoint,
    /// C_l, C_d, C_m over alpha.
    pub coefficients: &'a dyn AeroCoefficients,
    groups: DimensionlessGroups,
    static_friction: f64,
}

/// The relative wind at the characteristic point C, eqs. (17)-(19).
#[derive(Debug, Clone, Copy, PartialEq)]
pub struct RelativeWind {
    /// |U_r|, m/s.
    pub speed: f64,
    /// beta, radians: the angle from U (along +i) to U_r, positive clockwise (eq. 18).
    pub beta: f64,
    /// alpha^ = phi - beta, radians.
    pub alpha: f64,
}

/// The relative wind at C for wind speed U (m/s), characteristic radius R_c (m), rivulet angle
/// phi (rad) and the physical rates [dX/dT, dY/dT, dphi/dT] (m/s, m/s, rad/s): eqs. (17)-(19).
pub fn relative_wind(
    wind_speed: f64,
    characteristic_radius: f64,
    phi: f64,
    rates: [f64; 3],
) -> RelativeWind {
    let (s, c) = phi.sin_cos();
    let along = wind_speed - rates[0] - characteristic_radius * rates[2] * s;
    let across = rates[1] + characteristic_radius * rates[2] * c;
    let beta = across.atan2(along);
    RelativeWind {
        speed: along.hypot(across),
        beta,
        alpha: phi - beta,
    }
}

/// The quasi-steady aerodynamic loads on the section, SI units.
#[derive(Debug, Clone, Copy, PartialEq)]
pub struct QuasiSteadyLoads {
    /// f_x of eq. (28), N/m.
    pub force_x: f64,
    /// f_y of eq. (28), N/m.
    pub force_y: f64,
    /// M^ = 1/2 rho_a D^2 U_r^2 C_m(alpha^) (eq. 15, counter-clockwise), N m/m.
    pub moment: f64,
    /// The relative wind used.
    pub wind: RelativeWind,
}

/// Eqs. (15), (17)-(19) and (28) without linearisation: the loads for the state given by the
/// rivulet angle `phi` (rad) and the physical rates [dX/dT, dY/dT, dphi/dT].
///
/// # Errors
/// [`crate::LinearError::Aero`] when alpha^ leaves the coefficient set's range.
pub fn quasi_steady_loads(
    params: &CableParams,
    coefficients: &dyn AeroCoefficients,
    wind_speed: f64,
    characteristic_radius: f64,
    phi: f64,
    rates: [f64; 3],
) -> Result<QuasiSteadyLoads> {
    let wind = relative_wind(wind_speed, characteristic_radius, phi, rates);
    let sample = coefficients.sample(wind.alpha)?;
    let (cl, cd, cm) = (sample.lift.value, sample.drag.value, sample.moment.value);
    let (sb, cb) = wind.beta.sin_cos();
    let q = 0.5 * params.air_density * wind.speed * wind.speed;
    let d = params.diameter;
    Ok(QuasiSteadyLoads {
        force_x: q * d * (cl * sb + cd * cb),
        force_y: q * d * (cl * cb - cd * sb),
        moment: q * d * d * cm,
        wind,
    })
}

impl<'a> QuasiSteadyModel<'a> {
    /// The model; validates parameters and operating point and evaluates F_0 of (27).
    ///
    /// # Errors
    /// Invalid parameters, or phi0 outside the coefficient set.
    pub fn new(
        params: CableParams,
        operating_point: OperatingPoint,
        coefficients: &'a dyn AeroCoefficients,
    ) -> Result<Self> {
        params.validate()?;
        operating_point.validate(&params)?;
        let groups = DimensionlessGroups::new(&params, &operating_point);
        let u = operating_point.wind_speed;
        let cm0 = coefficients.sample(operating_point.phi0)?.moment.value;
        let static_friction = params.static_friction(u, operating_point.phi0, cm0);
        Ok(Self {
            params,
            operating_point,
            coefficients,
            groups,
            static_friction,
        })
    }

    /// The dimensionless groups in use.
    pub fn groups(&self) -> &DimensionlessGroups {
        &self.groups
    }

    /// F_0 of eq. (27), N/m.
    pub fn static_friction(&self) -> f64 {
        self.static_friction
    }

    /// The relative wind for rivulet angle `phi` (absolute, radians) and dimensionless rates.
    pub fn relative_wind(&self, phi: f64, rates: &Vector3<f64>) -> RelativeWind {
        let (omega, d) = (self.groups.omega, self.params.diameter);
        relative_wind(
            self.operating_point.wind_speed,
            self.operating_point.characteristic_radius,
            phi,
            [omega * d * rates[0], omega * d * rates[1], omega * rates[2]],
        )
    }

    /// G_m(phi) of (25) at the absolute angle `phi`.
    pub fn mass_matrix(&self, phi: f64) -> Matrix3<f64> {
        let (s, c) = phi.sin_cos();
        let mu1 = self.groups.mu1;
        Matrix3::new(1.0, 0.0, mu1 * s, 0.0, 1.0, mu1 * c, 2.0 * s, 2.0 * c, 1.0)
    }

    /// Q(z, z') of (25): everything but the inertia terms, dimensionless.
    ///
    /// # Errors
    /// [`crate::LinearError::Aero`] when alpha^ leaves the coefficient set's range.
    pub fn generalized_force(
        &self,
        z: &Vector3<f64>,
        rates: &Vector3<f64>,
    ) -> Result<Vector3<f64>> {
        let p = &self.params;
        let g = &self.groups;
        let phi = self.operating_point.phi0 + z[2];
        let (s, c) = phi.sin_cos();
        let (omega, d) = (g.omega, p.diameter);
        let loads = quasi_steady_loads(
            p,
            self.coefficients,
            self.operating_point.wind_speed,
            self.operating_point.characteristic_radius,
            phi,
            [omega * d * rates[0], omega * d * rates[1], omega * rates[2]],
        )?;
        let (f_x, f_y, moment) = (loads.force_x, loads.force_y, loads.moment);
        let friction = self.static_friction + p.damping_rivulet * g.omega * rates[2];
        let force_scale = 1.0 / (p.total_mass() * p.diameter * g.omega * g.omega);
        let r = p.radius();
        let gamma2 = g.gamma * g.gamma;
        let phi_dot2 = rates[2] * rates[2];
        Ok(Vector3::new(
            -g.mu1 * phi_dot2 * c - 2.0 * g.xi_x * rates[0] - z[0] + f_x * force_scale,
            g.mu1 * phi_dot2 * s - 2.0 * g.xi_y * g.gamma * rates[1] - gamma2 * z[1]
                + f_y * force_scale
                - 0.5 * g.mu2,
            -(r * friction + moment) / (p.rivulet_mass * r * r * g.omega * g.omega) - g.mu2 * c,
        ))
    }

    /// dw/dt for the state w = (z, z'), dimensionless.
    ///
    /// # Errors
    /// As [`Self::generalized_force`].
    pub fn state_derivative(&self, w: &Vector6<f64>) -> Result<Vector6<f64>> {
        let z = w.fixed_rows::<3>(0).into_owned();
        let rates = w.fixed_rows::<3>(3).into_owned();
        let q = self.generalized_force(&z, &rates)?;
        let mass = self.mass_matrix(self.operating_point.phi0 + z[2]);
        // det G_m = 1 - 2 mu1 > 0 for every phi.
        let accel = mass.lu().solve(&q).unwrap_or_else(Vector3::zeros);
        Ok(Vector6::new(
            rates[0], rates[1], rates[2], accel[0], accel[1], accel[2],
        ))
    }
}
