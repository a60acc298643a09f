//! Aerodynamic coefficient sets: C_l, C_d, C_m as smooth functions of the angle of attack.
//!
//! The loads of eq. (15) of the paper are
//!   f_d = 1/2 rho_a D U^2 C_d(alpha),  f_l = 1/2 rho_a D U^2 C_l(alpha),  M = 1/2 rho_a D^2 U^2 C_m(alpha),
//! with alpha the angle from the incident wind to the rivulet, measured clockwise (the paper's phi
//! convention, docs/model.md), in radians; drag along the wind, lift along k x wind
//! (upward for wind along +x), and M the counter-clockwise (k) component of the torque about the
//! cable centre. Derivatives are per radian.
//!
//! [`AeroCoefficients`] is the interface every model above this crate consumes; implementations
//! are the fitted tables ([`FittedCoefficients`]) and closed-form sets ([`AnalyticCoefficients`])
//! used by tests, examples and anyone with their own formulas.

use serde::{Deserialize, Serialize};

use crate::error::{AeroError, Result};
use crate::fit::{Derivatives, FittedCurve, FourierSeries};
use crate::provenance::Provenance;

/// C_l, C_d, C_m and their first two derivatives at one angle of attack.
#[derive(Debug, Clone, Copy, PartialEq, Default, Serialize, Deserialize)]
pub struct CoefficientSample {
    /// The angle of attack, radians.
    pub alpha: f64,
    /// Lift coefficient C_l and its derivatives per radian.
    pub lift: Derivatives,
    /// Drag coefficient C_d and its derivatives per radian.
    pub drag: Derivatives,
    /// Moment coefficient C_m and its derivatives per radian.
    pub moment: Derivatives,
}

/// A coefficient set usable by the cable models.
pub trait AeroCoefficients: Send + Sync {
    /// The coefficients and their derivatives at `alpha` (radians).
    ///
    /// # Errors
    /// [`AeroError::OutOfRange`] when `alpha` lies outside [`Self::alpha_range`].
    fn sample(&self, alpha: f64) -> Result<CoefficientSample>;

    /// The interval of angles (radians) on which the set is defined.
    fn alpha_range(&self) -> (f64, f64);

    /// Where the set comes from.
    fn provenance(&self) -> &Provenance;
}

/// A coefficient set given in closed form, each coefficient a Fourier series in alpha.
///
/// This is how tests and examples get coefficients without inventing data tables: the functions
/// are chosen for their analytic properties, and their provenance says so.
#[derive(Debug, Clone, PartialEq, Serialize, Deserialize)]
pub struct AnalyticCoefficients {
    /// What the set is and why it was chosen.
    pub provenance: Provenance,
    /// C_l(alpha).
    pub lift: FourierSeries,
    /// C_d(alpha).
    pub drag: FourierSeries,
    /// C_m(alpha).
    pub moment: FourierSeries,
    /// Where the set may be evaluated (radians).
    pub range: (f64, f64),
}

impl AnalyticCoefficients {
    /// The analytic test set of this project, defined on all angles:
    ///
    ///   C_d = 1.0 + 0.2 cos(2 alpha),   C_l = 0.3 sin(2 alpha) - 0.1 sin(alpha),
    ///   C_m = -0.06 + 0.55 sin(2 (alpha - 50 deg)).
    ///
    /// It has the shape of a cylinder with a small protuberance (drag near 1, lift changing sign
    /// with the rivulet side) and was chosen so that the paper's cable meets both outcomes with it:
    /// at 50 degrees C_m = -0.06 (the frictionless rivulet rests near 50 degrees at 10.5 m/s) and
    /// the torque slope C_m' = 1.1 per radian is large enough for the rivulet's aerodynamic
    /// damping to turn negative as R_c grows. It is **not data**: use it for tests and examples.
    pub fn test_set() -> Self {
        let mut provenance = Provenance::new("aero-data AnalyticCoefficients::test_set");
        provenance.method = "closed-form functions chosen for testing; not measured data".into();
        provenance.angle_convention =
            "alpha clockwise from the wind to the rivulet, radians".into();
        provenance.units = "dimensionless coefficients".into();
        Self {
            provenance,
            lift: FourierSeries::new(0.0, &[], &[-0.1, 0.3]),
            drag: FourierSeries::new(1.0, &[0.0, 0.2], &[]),
            moment: FourierSeries::new(
                -0.06,
                &[0.0, -0.55 * 100f64.to_radians().sin()],
                &[0.0, 0.55 * 100f64.to_radians().cos()],
            ),
            range: (f64::NEG_INFINITY, f64::INFINITY),
        }
    }
}

impl AeroCoefficients for AnalyticCoefficients {
    fn sample(&self, alpha: f64) -> Result<CoefficientSample> {
        let (min, max) = self.range;
        if alpha.is_nan() || alpha < min || alpha > max {
            return Err(AeroError::OutOfRange {
                quantity: "alpha (rad)",
                value: alpha,
                min,
                max,
            });
        }
        Ok(CoefficientSample {
            alpha,
            lift: self.lift.eval(alpha),
            drag: self.drag.eval(alpha),
            moment: self.moment.eval(alpha),
        })
    }

    fn alpha_range(&self) -> (f64, f64) {
        self.range
    }

    fn provenance(&self) -> &Provenance {
        &self.provenance
    }
}

/// A coefficient table fitted by [`crate::CoefficientTable::fit`].
#[derive(Debug, Clone, PartialEq, Serialize, Deserialize)]
pub struct FittedCoefficients {
    /// The provenance of the table fitted.
    pub provenance: Provenance,
    /// The fit of C_l.
    pub lift: FittedCurve,
    /// The fit of C_d.
    pub drag: FittedCurve,
    /// The fit of C_m.
    pub moment: FittedCurve,
}

impl AeroCoefficients for FittedCoefficients {
    fn sample(&self, alpha: f64) -> Result<CoefficientSample> {
        const Q: &str = "alpha (rad)";
        Ok(CoefficientSample {
            alpha,
            lift: self.lift.eval(alpha, Q)?,
            drag: self.drag.eval(alpha, Q)?,
            moment: self.moment.eval(alpha, Q)?,
        })
    }

    fn alpha_range(&self) -> (f64, f64) {
        self.lift.domain
    }

    fn provenance(&self) -> &Provenance {
        &self.provenance
    }
}

impl<T: AeroCoefficients + ?Sized> AeroCoefficients for &T {
    fn sample(&self, alpha: f64) -> Result<CoefficientSample> {
        (**self).sample(alpha)
    }
    fn alpha_range(&self) -> (f64, f64) {
        (**self).alpha_range()
    }
    fn provenance(&self) -> &Provenance {
        (**self).provenance()
    }
}
