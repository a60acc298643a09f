//! The linearised equations (33)-(39): G_m z'' + G_d z' + G_k z = b, and the system matrix G.
//!
//! With s = sin(phi0), c = cos(phi0) and the coefficients and their derivatives (per radian) at
//! alpha = phi0:
//!
//! ```text
//! G_m = [ 1      0      mu1 s ]     G_k = [ 1  0    -mu3 mu6 C_d'               ]
//!       [ 0      1      mu1 c ]           [ 0  g^2  -mu3 mu6 C_l'               ]
//!       [ 2 s    2 c    1     ]           [ 0  0     mu4 mu6 C_m' - mu2 s       ]
//!
//! G_d = [ 2 xi_x + 2 mu3 C_d   mu3 (C_d' - C_l)               mu3 mu5 (2 C_d s + (C_d' - C_l) c)  ]
//!       [ 2 mu3 C_l            2 xi_y g + mu3 (C_d + C_l')    mu3 mu5 (2 C_l s + (C_d + C_l') c)  ]
//!       [ -2 mu4 C_m           -mu4 C_m'                      2 xi_phi - mu4 mu5 (2 C_m s + C_m' c)]
//!
//! b = [ x^ + mu3 mu6 C_d,  g^2 y^ + mu3 mu6 C_l - mu2/2,  0 ],   z0 = G_k^-1 b  (eq. 36),
//! G = [ 0  I ; -G_m^-1 G_k  -G_m^-1 G_d ]                                       (eq. 39)
//! ```
//!
//! (g = gamma.) These are the paper's (34)-(35) as printed; they follow from (25) with the
//! corrected sign of eq. (31) (docs/model.md), which the tests confirm by differentiating the
//! nonlinear right-hand side of [`crate::quasi_steady`] numerically. The spring origin is taken at
//! x^ = y^ = 0, so z0 is the static deflection under the mean wind load and gravity.

use aero_data::CoefficientSample;
use nalgebra::{Matrix3, Matrix6, Vector3};
use serde::{Deserialize, Serialize};

use crate::error::{LinearError, Result};
use crate::groups::DimensionlessGroups;
use crate::params::{CableParams, OperatingPoint};

/// The linearised system at one operating point.
#[derive(Debug, Clone, Copy, PartialEq, Serialize, Deserialize)]
pub struct LinearSystem {
    /// The operating point.
    pub operating_point: OperatingPoint,
    /// The coefficients and their derivatives at alpha = phi0.
    pub coefficients: CoefficientSample,
    /// The dimensionless groups.
    pub groups: DimensionlessGroups,
    /// Mass matrix G_m of (34).
    pub mass: Matrix3<f64>,
    /// Damping matrix G_d of (35).
    pub damping: Matrix3<f64>,
    /// Stiffness matrix G_k of (34).
    pub stiffness: Matrix3<f64>,
    /// Load vector b of (34).
    pub load: Vector3<f64>,
    /// Equilibrium z0 = (x0, y0, 0) of (36), dimensionless (X0 = D x0, Y0 = D y0).
    pub equilibrium: Vector3<f64>,
}

impl LinearSystem {
    /// Build the matrices from validated parameters and the coefficients at phi0.
    ///
    /// # Errors
    /// [`LinearError::InvalidParameter`] for invalid parameters or operating point.
    pub fn new(
        params: &CableParams,
        operating_point: OperatingPoint,
        coefficients: CoefficientSample,
    ) -> Result<Self> {
        params.validate()?;
        operating_point.validate(params)?;
        let g = DimensionlessGroups::new(params, &operating_point);
        let (s, c) = operating_point.phi0.sin_cos();
        let (cl, dcl) = (coefficients.lift.value, coefficients.lift.first);
        let (cd, dcd) = (coefficients.drag.value, coefficients.drag.first);
        let (cm, dcm) = (coefficients.moment.value, coefficients.moment.first);
        let gamma2 = g.gamma * g.gamma;
        let mass = Matrix3::new(
            1.0,
            0.0,
            g.mu1 * s,
            0.0,
            1.0,
            g.mu1 * c,
            2.0 * s,
            2.0 * c,
            1.0,
        );
        let stiffness = Matrix3::new(
            1.0,
            0.0,
            -g.mu3 * g.mu6 * dcd,
            0.0,
            gamma2,
            -g.mu3 * g.mu6 * dcl,
            0.0,
            0.0,
            g.mu4 * g.mu6 * dcm - g.mu2 * s,
        );
        let damping = Matrix3::new(
            2.0 * g.xi_x + 2.0 * g.mu3 * cd,
            g.mu3 * (dcd - cl),
            g.mu3 * g.mu5 * (2.0 * cd * s + (dcd - cl) * c),
            2.0 * g.mu3 * cl,
            2.0 * g.xi_y * g.gamma + g.mu3 * (cd + dcl),
            g.mu3 * g.mu5 * (2.0 * cl * s + (cd + dcl) * c),
            -2.0 * g.mu4 * cm,
            -g.mu4 * dcm,
            2.0 * g.xi_phi - g.mu4 * g.mu5 * (2.0 * cm * s + dcm * c),
        );
        let load = Vector3::new(g.mu3 * g.mu6 * cd, g.mu3 * g.mu6 * cl - 0.5 * g.mu2, 0.0);
        let equilibrium = Vector3::new(
            g.mu3 * g.mu6 * cd,
            (2.0 * g.mu3 * g.mu6 * cl - g.mu2) / (2.0 * gamma2),
            0.0,
        );
        Ok(Self {
            operating_point,
            coefficients,
            groups: g,
            mass,
            damping,
            stiffness,
            load,
            equilibrium,
        })
    }

    /// The 6x6 system matrix G of (39), acting on w = (z~, z~') in dimensionless time.
    ///
    /// # Errors
    /// [`LinearError::NonFiniteMatrix`] if an entry is not finite (non-finite coefficients).
    pub fn system_matrix(&self) -> Result<Matrix6<f64>> {
        // det G_m = 1 - 2 mu1 = M / (M + m_r) > 0, so the inverse always exists.
        let inv = self.mass.try_inverse().unwrap_or_else(Matrix3::zeros);
        let k = -inv * self.stiffness;
        let d = -inv * self.damping;
        let mut g = Matrix6::zeros();
        g.fixed_view_mut::<3, 3>(0, 3)
            .copy_from(&Matrix3::identity());
        g.fixed_view_mut::<3, 3>(3, 0).copy_from(&k);
        g.fixed_view_mut::<3, 3>(3, 3).copy_from(&d);
        if let Some((index, value)) = g.iter().enumerate().find(|(_, v)| !v.is_finite()) {
            return Err(LinearError::NonFiniteMatrix {
                row: index % 6,
                col: index / 6,
                value: *value,
            });
        }
        Ok(g)
    }
}
