//! The rivulet's equilibrium angle phi0 as a function of the wind speed U.
//!
//! Eq. (27) of the paper fixes the static friction F_0 so that any phi0 is an equilibrium. The
//! paper takes phi0(U) from rain-wind tunnel tests (its Fig. 4, Hikami and Shiraishi 1988), which
//! are not available as numbers (docs/model.md). Three sources are offered:
//!
//! * a measured table, fitted ([`FittedPhi0`], from [`crate::Phi0Table::fit`]);
//! * a constant angle ([`ConstantPhi0`]), for sweeps over (U, phi0);
//! * the frictionless equilibrium ([`FrictionlessEquilibrium`]): with F_0 = 0 in (27) the
//!   aerodynamic torque balances gravity,
//!
//!   h(phi0) = m_r g cos(phi0) + rho_a D U^2 C_m(phi0) = 0,
//!
//!   solved in a given bracket; no root or several roots there are typed errors. Optionally only
//!   the statically stable roots count ([`RootChoice::StaticallyStable`]): those with
//!   dh/dphi0 = -m_r g sin(phi0) + rho_a D U^2 C_m'(phi0) > 0, which is exactly a positive
//!   rivulet stiffness `G_k[3,3]` = (dh/dphi0) / (m_r R omega^2) of the linear model (eq. 34).

use serde::{Deserialize, Serialize};

use crate::coefficients::AeroCoefficients;
use crate::error::{AeroError, Result, require_positive};
use crate::fit::FittedCurve;
use crate::provenance::Provenance;
use crate::roots::{RootScanParams, find_roots};

/// A rule giving the rivulet's equilibrium angle phi0 (radians) for a wind speed U (m/s).
pub trait EquilibriumAngle: Send + Sync {
    /// phi0 at `wind_speed`.
    ///
    /// # Errors
    /// [`AeroError::OutOfRange`] outside the speeds covered, or the root errors of the
    /// frictionless equilibrium.
    fn phi0(&self, wind_speed: f64) -> Result<f64>;

    /// A one-line description for reports.
    fn describe(&self) -> String;
}

/// The same angle at every speed.
#[derive(Debug, Clone, Copy, PartialEq, Serialize, Deserialize)]
pub struct ConstantPhi0(pub f64);

impl EquilibriumAngle for ConstantPhi0 {
    fn phi0(&self, _wind_speed: f64) -> Result<f64> {
        Ok(self.0)
    }
    fn describe(&self) -> String {
        format!("constant phi0 = {:.4} deg", self.0.to_degrees())
    }
}

/// A fitted phi0(U) table.
#[derive(Debug, Clone, PartialEq, Serialize, Deserialize)]
pub struct FittedPhi0 {
    /// The provenance of the table fitted.
    pub provenance: Provenance,
    /// The fit, abscissa in m/s, ordinate in radians.
    pub curve: FittedCurve,
}

impl EquilibriumAngle for FittedPhi0 {
    fn phi0(&self, wind_speed: f64) -> Result<f64> {
        Ok(self.curve.eval(wind_speed, "U (m/s)")?.value)
    }
    fn describe(&self) -> String {
        format!("phi0(U) fitted to a table from {}", self.provenance.source)
    }
}

/// The physical constants of the rivulet torque balance (SI units).
#[derive(Debug, Clone, Copy, PartialEq, Serialize, Deserialize)]
pub struct RivuletBalance {
    /// Rivulet mass per unit length m_r, kg/m.
    pub rivulet_mass: f64,
    /// Air density rho_a, kg/m^3.
    pub air_density: f64,
    /// Cable diameter D, m.
    pub diameter: f64,
    /// Gravitational acceleration g, m/s^2.
    pub gravity: f64,
}

impl Default for RivuletBalance {
    /// The paper's Section 3 values: m_r = 0.254 kg/m, rho_a = 1.293 kg/m^3, D = 0.18 m, g = 9.81.
    fn default() -> Self {
        Self {
            rivulet_mass: 0.254,
            air_density: 1.293,
            diameter: 0.18,
            gravity: 9.81,
        }
    }
}

/// Which roots of h(phi0) count as the equilibrium.
#[derive(Debug, Clone, Copy, PartialEq, Eq, Default, Serialize, Deserialize)]
pub enum RootChoice {
    /// Every root counts; exactly one may lie in the bracket.
    #[default]
    Unique,
    /// Only roots with dh/dphi0 > 0 (positive rivulet stiffness) count; exactly one may remain.
    StaticallyStable,
}

/// The frictionless equilibrium: the unique root of h(phi0) in a bracket.
#[derive(Debug, Clone, PartialEq)]
pub struct FrictionlessEquilibrium<C> {
    /// The coefficient set giving C_m.
    pub coefficients: C,
    /// The constants of the balance.
    pub balance: RivuletBalance,
    /// The bracket (radians) in which the root must be unique.
    pub bracket: (f64, f64),
    /// How the bracket is scanned.
    pub scan: RootScanParams,
    /// Which roots count.
    pub choice: RootChoice,
}

impl<C: AeroCoefficients> FrictionlessEquilibrium<C> {
    /// A solver over `bracket` (radians) with the default scan.
    ///
    /// # Errors
    /// [`AeroError::InvalidParameter`] for non-positive constants or an empty bracket.
    pub fn new(coefficients: C, balance: RivuletBalance, bracket: (f64, f64)) -> Result<Self> {
        require_positive("rivulet_mass", balance.rivulet_mass)?;
        require_positive("air_density", balance.air_density)?;
        require_positive("diameter", balance.diameter)?;
        require_positive("gravity", balance.gravity)?;
        if !(bracket.0.is_finite() && bracket.1.is_finite() && bracket.0 < bracket.1) {
            return Err(AeroError::InvalidParameter {
                name: "bracket.1",
                value: bracket.1,
                requirement: "finite bracket with bracket.0 < bracket.1",
            });
        }
        Ok(Self {
            coefficients,
            balance,
            bracket,
            scan: RootScanParams::default(),
            choice: RootChoice::Unique,
        })
    }

    /// The same solver counting only the roots chosen by `choice`.
    pub fn with_choice(self, choice: RootChoice) -> Self {
        Self { choice, ..self }
    }

    /// dh/dphi0 = -m_r g sin(phi0) + rho_a D U^2 C_m'(phi0), in N/m per radian.
    ///
    /// # Errors
    /// [`AeroError::OutOfRange`] when `phi0` is outside the coefficient set.
    pub fn torque_balance_slope(&self, wind_speed: f64, phi0: f64) -> Result<f64> {
        let b = &self.balance;
        let dc_m = self.coefficients.sample(phi0)?.moment.first;
        Ok(-b.rivulet_mass * b.gravity * phi0.sin()
            + b.air_density * b.diameter * wind_speed * wind_speed * dc_m)
    }

    /// h(phi0) = m_r g cos(phi0) + rho_a D U^2 C_m(phi0), in N/m.
    ///
    /// # Errors
    /// [`AeroError::OutOfRange`] when `phi0` is outside the coefficient set.
    pub fn torque_balance(&self, wind_speed: f64, phi0: f64) -> Result<f64> {
        let b = &self.balance;
        let c_m = self.coefficients.sample(phi0)?.moment.value;
        Ok(b.rivulet_mass * b.gravity * phi0.cos()
            + b.air_density * b.diameter * wind_speed * wind_speed * c_m)
    }
}

impl<C: AeroCoefficients> EquilibriumAngle for FrictionlessEquilibrium<C> {
    fn phi0(&self, wind_speed: f64) -> Result<f64> {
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
