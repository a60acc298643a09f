//! The frictionless rivulet equilibrium: with F_0 = 0 in eq. (27) the aerodynamic torque balances
//! the rivulet's weight,
//!
//! ```text
//! h(phi0) = m_r g cos(phi0) + rho_a D U^2 C_m(phi0) = 0,
//! ```
//!
//! solved in a given bracket ([`CableParams::rivulet_torque_balance`] is h); no root or several
//! roots there are typed errors. Optionally only the statically stable roots count
//! ([`RootChoice::StaticallyStable`]): those with dh/dphi0 = -m_r g sin(phi0) + rho_a D U^2
//! C_m'(phi0) > 0, which is exactly a positive rivulet stiffness `G_k[3,3]` =
//! (dh/dphi0) / (m_r R omega^2) of the linear model (eq. 34).
//!
//! It lives with the cable, not with the coefficient data, because it needs the cable's m_r, D,
//! rho_a and g; it implements `aero_data::EquilibriumAngle` like the table and constant rules.

use aero_data::roots::{RootScanParams, find_roots};
use aero_data::{AeroCoefficients, AeroError, EquilibriumAngle};
use serde::{Deserialize, Serialize};

use crate::error::{LinearError, Result};
use crate::params::CableParams;

/// Which roots of h(phi0) count as the equilibrium.
#[derive(Debug, Clone, Copy, PartialEq, Eq, Default, Serialize, Deserialize)]
pub enum RootChoice {
    /// Every root counts; exactly one may lie in the bracket.
    #[default]
    Unique,
    /// Only roots with dh/dphi0 > 0 (positive rivulet stiffness) count; exactly one may remain.
    StaticallyStable,
}

/// The frictionless equilibrium of a cable's rivulet: the unique root of h(phi0) in a bracket.
#[derive(Debug, Clone, PartialEq)]
pub struct FrictionlessEquilibrium<C> {
    /// The coefficient set giving C_m.
    pub coefficients: C,
    /// The cable (its m_r, D, rho_a and g enter h).
    pub cable: CableParams,
    /// The bracket (radians) in which the root must be unique.
    pub bracket: (f64, f64),
    /// How the bracket is scanned.
    pub scan: RootScanParams,
    /// Which roots count.
    pub choice: RootChoice,
}

impl<C: AeroCoefficients> FrictionlessEquilibrium<C> {
    /// A solver for `cable` over `bracket` (radians) with the default scan.
    ///
    /// # Errors
    /// [`LinearError::InvalidParameter`] for invalid cable parameters or an empty bracket.
    pub fn new(coefficients: C, cable: CableParams, bracket: (f64, f64)) -> Result<Self> {
        cable.validate()?;
        if !(bracket.0.is_finite() && bracket.1.is_finite() && bracket.0 < bracket.1) {
            return Err(LinearError::InvalidParameter {
                name: "bracket.1",
                value: bracket.1,
                requirement: "finite bracket with bracket.0 < bracket.1",
            });
        }
        Ok(Self {
            coefficients,
            cable,
            bracket,
            scan: RootScanParams::default(),
            choice: RootChoice::Unique,
        })
    }

    /// The same solver counting only the roots chosen by `choice`.
    pub fn with_choice(self, choice: RootChoice) -> Self {
        Self { choice, ..self }
    }

    /// h(phi0) of the cable, N/m.
    ///
    /// # Errors
    /// [`AeroError::OutOfRange`] when `phi0` is outside the coefficient set.
    pub fn torque_balance(&self, wind_speed: f64, phi0: f64) -> aero_data::Result<f64> {
        let c_m = self.coefficients.sample(phi0)?.moment.value;
        Ok(self.cable.rivulet_torque_balance(wind_speed, phi0, c_m))
    }

    /// dh/dphi0, N/m per radian.
    ///
    /// # Errors
    /// [`AeroError::OutOfRange`] when `phi0` is outside the coefficient set.
    pub fn torque_balance_slope(&self, wind_speed: f64, phi0: f64) -> aero_data::Result<f64> {
        let dc_m = self.coefficients.sample(phi0)?.moment.first;
        Ok(self
            .cable
            .rivulet_torque_balance_slope(wind_speed, phi0, dc_m))
    }
}

impl<C: AeroCoefficients> EquilibriumAngle for FrictionlessEquilibrium<C> {
    fn phi0(&self, wind_speed: f64) -> aero_data::Result<f64> {
        let (lo, hi) = self.bracket;
        let mut roots = find_roots(
            |phi| self.torque_balance(wind_speed, phi),
            lo,
            hi,
            self.scan,
        )?;
        if self.choice == RootChoice::StaticallyStable {
            let mut kept = Vec::with_capacity(roots.len());
            for root in roots {
                if self.torque_balance_slope(wind_speed, root)? > 0.0 {
                    kept.push(root);
                }
            }
            roots = kept;
        }
        const FUNCTION: &str = "m_r g cos(phi0) + rho_a D U^2 C_m(phi0)";
        match roots.as_slice() {
            [] => Err(AeroError::NoRoot {
                function: FUNCTION,
                lo,
                hi,
            }),
            [root] => Ok(*root),
            _ => Err(AeroError::MultipleRoots {
                function: FUNCTION,
                lo,
                hi,
                roots,
            }),
        }
    }
    fn describe(&self) -> String {
        format!(
            "frictionless equilibrium m_r g cos(phi0) + rho_a D U^2 C_m(phi0) = 0 in [{:.1}, {:.1}] deg{}, C_m from {}",
            self.bracket.0.to_degrees(),
            self.bracket.1.to_degrees(),
            match self.choice {
                RootChoice::Unique => "",
                RootChoice::StaticallyStable => " (statically stable root)",
            },
            self.coefficients.provenance().source
        )
    }
}
