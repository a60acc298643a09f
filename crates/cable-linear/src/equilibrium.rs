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

use aero_data::roots::{RootScanParams, find_roots, find_roots_from_samples, scan_points};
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
///
/// C_m at the scan's sample points does not depend on U, so it is evaluated once, when the solver
/// is built; each [`EquilibriumAngle::phi0`] then scans h = m_r g cos(phi0) + rho_a D U^2 C_m
/// from those values (the same numbers the scan would compute) and refines only the brackets.
#[derive(Debug, Clone, PartialEq)]
pub struct FrictionlessEquilibrium<C> {
    coefficients: C,
    cable: CableParams,
    bracket: (f64, f64),
    scan: RootScanParams,
    choice: RootChoice,
    /// cos(phi) and C_m at the scan's sample points; `None` if a sample lies outside the
    /// coefficient set (then the scan evaluates C_m itself and reports that error).
    scan_moments: Option<(Vec<f64>, Vec<f64>)>,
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
        let scan = RootScanParams::default();
        let scan_moments = scan_moments(&coefficients, bracket, scan);
        Ok(Self {
            coefficients,
            cable,
            bracket,
            scan,
            choice: RootChoice::Unique,
            scan_moments,
        })
    }

    /// The same solver for another cable: the C_m samples of the scan are the coefficient set's,
    /// so they are kept, and the result is the one [`Self::new`] would give, to the bit.
    ///
    /// # Errors
    /// [`LinearError::InvalidParameter`] for invalid cable parameters.
    pub fn for_cable(&self, cable: CableParams) -> Result<Self>
    where
        C: Clone,
    {
        cable.validate()?;
        Ok(Self {
            cable,
            ..self.clone()
        })
    }

    /// The same solver counting only the roots chosen by `choice`.
    pub fn with_choice(self, choice: RootChoice) -> Self {
        Self { choice, ..self }
    }

    /// The same solver scanning with `scan`.
    pub fn with_scan(self, scan: RootScanParams) -> Self {
        let scan_moments = scan_moments(&self.coefficients, self.bracket, scan);
        Self {
            scan,
            scan_moments,
            ..self
        }
    }

    /// The coefficient set giving C_m.
    pub fn coefficients(&self) -> &C {
        &self.coefficients
    }

    /// The cable (its m_r, D, rho_a and g enter h).
    pub fn cable(&self) -> &CableParams {
        &self.cable
    }

    /// The bracket (radians) in which the root must be unique.
    pub fn bracket(&self) -> (f64, f64) {
        self.bracket
    }

    /// Which roots count.
    pub fn choice(&self) -> RootChoice {
        self.choice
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

/// The scan's sample points over `bracket` ([`scan_points`]), their cosines and C_m there.
fn scan_moments<C: AeroCoefficients>(
    coefficients: &C,
    bracket: (f64, f64),
    scan: RootScanParams,
) -> Option<(Vec<f64>, Vec<f64>)> {
    let points: Vec<f64> = scan_points(bracket.0, bracket.1, scan).collect();
    let moments = points
        .iter()
        .map(|&phi| coefficients.sample(phi).ok().map(|s| s.moment.value))
        .collect::<Option<Vec<f64>>>()?;
    Some((points.iter().map(|phi| phi.cos()).collect(), moments))
}

impl<C: AeroCoefficients> EquilibriumAngle for FrictionlessEquilibrium<C> {
    fn phi0(&self, wind_speed: f64) -> aero_data::Result<f64> {
        let (lo, hi) = self.bracket;
        let exact = |phi: f64| self.torque_balance(wind_speed, phi);
        let mut roots = match &self.scan_moments {
            Some((cosines, moments)) => {
                // the scan from the cached cos(phi) and C_m, the refinement from the set
                let samples: Vec<f64> = cosines
                    .iter()
                    .zip(moments)
                    .map(|(&cos, &c_m)| {
                        self.cable
                            .rivulet_torque_balance_from_cos(wind_speed, cos, c_m)
                    })
                    .collect();
                find_roots_from_samples(exact, lo, hi, self.scan, &samples)?
            }
            None => find_roots(exact, lo, hi, self.scan)?,
        };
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
