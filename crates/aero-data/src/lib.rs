//! # aero-data
//!
//! Aerodynamic coefficient curves C_l, C_d, C_m(alpha) of a cable section with a rivulet, and
//! rivulet equilibrium curves phi0(U), as used by the stay-cable rain-wind model of Burton, Cao,
//! Tucker and Wang, "On the stability of stay cables under light wind and rain conditions"
//! (eqs. (15), (27) and Figs 3-4 of the paper).
//!
//! * [`CoefficientTable`], [`Phi0Table`]: validated tables with [`Provenance`], read from CSV or
//!   JSON ([`io`]), angles in radians inside (degrees accepted in files).
//! * [`fit`]: least-squares polynomial and Fourier fits and the cubic smoothing spline, with
//!   analytic first and second derivatives and a residual report.
//! * [`AeroCoefficients`]: the interface the cable models consume; [`FittedCoefficients`] and
//!   [`AnalyticCoefficients`] implement it.
//! * [`EquilibriumAngle`]: phi0(U) from a table or a constant (the frictionless equilibrium of a
//!   cable, m_r g cos(phi0) + rho_a D U^2 C_m(phi0) = 0, is `cable_linear::equilibrium`: this
//!   crate knows no cable).
//!
//! * [`defaults`]: the embedded default set, computed by this project's vortex method (the
//!   paper's wind-tunnel data are not available).
//! * [`measured`]: measured values of the sub-critical smooth cylinder with their provenance, and
//!   the bands the vortex method is validated against.
//!
//! Queries outside the data range are errors ([`AeroError::OutOfRange`]), never extrapolations.
//!
//! ```
//! use aero_data::{AeroCoefficients, CoefficientTable, FitMethod};
//!
//! let csv = "# source: example in the crate docs (made-up numbers)\n\
//!            alpha_deg,C_l,C_d,C_m\n\
//!            20,0.10,1.00,-0.02\n30,0.15,1.02,-0.01\n40,0.18,1.05,0.00\n\
//!            50,0.17,1.07,0.01\n60,0.12,1.08,0.02\n";
//! let table = CoefficientTable::from_csv_str(csv, "example.csv")?;
//! let fitted = table.fit(FitMethod::CubicSpline { smoothing: 0.0 })?;
//! let at_45 = fitted.sample(45f64.to_radians())?;
//! assert!((at_45.moment.first - 0.0573).abs() < 0.01); // dC_m/dalpha per radian
//! assert!(fitted.sample(80f64.to_radians()).is_err()); // no extrapolation
//! # Ok::<(), aero_data::AeroError>(())
//! ```

pub mod coefficients;
pub mod defaults;
pub mod equilibrium;
pub mod error;
pub mod fit;
pub mod io;
pub mod measured;
pub mod provenance;
pub mod roots;
pub mod table;

pub use coefficients::{
    AeroCoefficients, AnalyticCoefficients, CoefficientSample, FittedCoefficients,
};
pub use equilibrium::{ConstantPhi0, EquilibriumAngle, FittedPhi0};
pub use error::{AeroError, Result};
pub use fit::{Derivatives, FitMethod, FitReport, FittedCurve, Kinks, Smoothing};
pub use io::AngleUnit;
pub use provenance::Provenance;
pub use table::{CoefficientIntervals, CoefficientTable, INTERVAL_COLUMNS, Phi0Table, Z_95};
