//! The rivulet's equilibrium angle phi0 as a function of the wind speed U.
//!
//! Eq. (27) of the paper fixes the static friction F_0 so that any phi0 is an equilibrium. The
//! paper takes phi0(U) from rain-wind tunnel tests (its Fig. 4, Hikami and Shiraishi 1988), which
//! are not available as numbers (docs/paper-notes.md). This crate knows no cable, so it offers the
//! rules that need none:
//!
//! * a measured table, fitted ([`FittedPhi0`], from [`crate::Phi0Table::fit`]);
//! * a constant angle ([`ConstantPhi0`]), for sweeps over (U, phi0).
//!
//! The frictionless equilibrium, which balances the cable's rivulet weight against the
//! aerodynamic torque, lives with the cable (`cable_linear::equilibrium`) and implements
//! [`EquilibriumAngle`] too.

use serde::{Deserialize, Serialize};

use crate::error::Result;
use crate::fit::FittedCurve;
use crate::provenance::Provenance;

/// A rule giving the rivulet's equilibrium angle phi0 (radians) for a wind speed U (m/s).
pub trait EquilibriumAngle: Send + Sync {
    /// phi0 at `wind_speed`.
    ///
    /// # Errors
    /// [`crate::AeroError::OutOfRange`] outside the speeds covered, or the root errors of the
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
