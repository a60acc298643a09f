//! # cable-linear
//!
//! The linearised cable-rivulet model of Sections 2 and 3 of Burton, Cao, Tucker and Wang, "On the
//! stability of stay cables under light wind and rain conditions": a cable section on springs
//! with a rivulet free to move on its surface, in a steady wind, with quasi-steady aerodynamic
//! loads from coefficient curves C_l, C_d, C_m(alpha) (crate `aero-data`).
//!
//! * [`CableParams`] (SI, with the paper's [`CableParams::light`] and [`CableParams::heavy`]
//!   presets) and [`OperatingPoint`] (U, R_c, phi0);
//! * [`DimensionlessGroups`] of eqs. (24), (32);
//! * [`LinearSystem`]: G_m, G_d, G_k, b, z0 of (34)-(36) and G of (39);
//! * [`ModalAnalysis`]: eigenvalues, eigenvectors, delta_j, the stability index Lambda and the
//!   mode character delta of (40); [`hurwitz`] checks stability independently;
//! * [`sweep`]: Lambda and delta over (U, R_c) and (U, phi0) grids, in parallel;
//! * [`boundary`]: the crossings Lambda(U) = 0 by root finding;
//! * [`history`]: exact linear time histories in physical units;
//! * [`quasi_steady`]: the nonlinear right-hand side of (25) that the model linearises;
//! * [`per_length`]: the section per unit length in SI units, its springs apart from its loads;
//! * [`strip`]: a whole cable from strips along the span projected on its modes.
//!
//! Eigenvalues and Lambda are in the paper's dimensionless time t = omega T.
//!
//! ```
//! use aero_data::AnalyticCoefficients;
//! use cable_linear::{CableParams, OperatingPoint, StabilityProblem};
//!
//! let coefficients = AnalyticCoefficients::test_set(); // closed-form, not measured data
//! let problem = StabilityProblem::new(CableParams::light(), &coefficients);
//! let point = OperatingPoint { wind_speed: 10.5, characteristic_radius: 0.0, phi0: 50f64.to_radians() };
//! let analysis = problem.analyse(point)?;
//! println!("Lambda = {:.3e}, delta = {:.3}", analysis.stability_index(), analysis.mode_character());
//! assert!(analysis.modes.relative_residual(&analysis.system_matrix) < 1e-12);
//! # Ok::<(), cable_linear::LinearError>(())
//! ```

pub mod analysis;
pub mod boundary;
pub mod equilibrium;
pub mod error;
pub mod groups;
pub mod history;
pub mod hurwitz;
pub mod matrices;
pub mod modal;
pub mod params;
pub mod per_length;
pub mod quasi_steady;
pub mod strip;
pub mod sweep;

pub use analysis::{Analysis, StabilityProblem};
pub use boundary::{StabilityIntervals, stability_boundaries};
pub use equilibrium::{FrictionlessEquilibrium, RootChoice};
pub use error::{LinearError, Result};
pub use groups::DimensionlessGroups;
pub use history::{Deviation, TimeHistory, linear_history};
pub use matrices::LinearSystem;
pub use modal::{ModalAnalysis, RunnerUp};
pub use params::{CableParams, OperatingPoint};
pub use per_length::{PerLengthMatrices, SectionMatrices};
pub use quasi_steady::QuasiSteadyModel;
pub use strip::{ModalPlane, ModeContent, Strip, StripAnalysis, StripModel, StructuralMode};
pub use sweep::{
    NoEquilibrium, PointResult, StabilityMap, SweepPoint, sweep_speed_angle, sweep_speed_radius,
};
