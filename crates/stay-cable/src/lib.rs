//! # stay-cable
//!
//! The rain-wind stay-cable model of Burton, Cao, Tucker and Wang ("On the stability of stay
//! cables under light wind and rain conditions") as one library: add this crate alone and you have
//! the coefficient tables and fits ([`aero_data`]), the linear model of Sections 2-3
//! ([`cable_linear`]), the discrete-vortex method of Section 4 ([`vortex2d`]), the nonlinear
//! integrator ([`cable_coupled`]) and the water film round the section ([`film`]), plus:
//!
//! * a [`Scenario`]: one cable, one coefficient set, one phi0(U) rule, one vortex configuration,
//!   from which every experiment derives the vortex body, the air density and the equilibrium;
//! * [`experiments`]: every experiment of the paper and beyond it as a function returning a typed
//!   result (stability maps and boundaries, linear histories, fixed-rivulet averages with their
//!   intervals, coupled runs, limit cycles, the convergence study, the default coefficient set);
//! * [`assess`]: from a real cable (diameter, mass, length, tension or frequencies, inclination,
//!   yaw, damping) to the wind speeds and modes at risk, the damping that suppresses them, and
//!   the damper near an anchorage that gives it;
//! * [`sweep`]: linear sweeps over a grid described in TOML as long-format rows, split into
//!   deterministic shards (job arrays, Dask), and the strict batch analysis of many points;
//! * [`claims`]: each claim of the paper's text as a typed verdict (agrees, differs with the
//!   reason, or cannot be compared).
//!
//! Units are SI at every boundary; angles are radians unless a name ends in `_deg`.
//!
//! ```
//! use stay_cable::experiments::linear::analyse;
//! use stay_cable::{CableParams, CoefficientSet, Scenario};
//!
//! // The paper's lightly damped cable with the project's default coefficient set; phi0(U) is the
//! // frictionless rivulet equilibrium of that set.
//! let scenario = Scenario::new(CableParams::light(), CoefficientSet::project_default()?)?;
//! let analysis = analyse(&scenario, 10.5, 0.0)?;
//! println!(
//!     "U = 10.5 m/s: phi0 = {:.1} deg, Lambda = {:+.3e} ({})",
//!     analysis.system.operating_point.phi0.to_degrees(),
//!     analysis.stability_index(),
//!     if analysis.modes.is_stable() { "stable" } else { "unstable" },
//! );
//! # Ok::<(), stay_cable::StayCableError>(())
//! ```

pub mod assess;
pub mod claims;
pub mod error;
pub mod experiments;
pub mod grid;
pub mod scenario;
pub mod sweep;
pub mod text;
pub mod uncertainty;

pub use aero_data;
pub use cable_coupled;
pub use cable_linear;
pub use film;
pub use nalgebra;
pub use num_complex;
pub use vortex2d;

pub use aero_data::{
    AeroCoefficients, CoefficientTable, EquilibriumAngle, FitMethod, FittedCoefficients, Phi0Table,
};
pub use cable_coupled::{CableState, Trajectory};
pub use cable_linear::{Analysis, CableParams, Deviation, OperatingPoint, StabilityMap};
pub use claims::{Claim, Evidence, Outcome, Verdict};
pub use error::{Result, StayCableError};
pub use num_complex::Complex64;
pub use scenario::{CoefficientSet, Phi0Source, Preparation, Scenario, VortexConfig};
pub use vortex2d::VortexParams;
pub use vortex2d::driver::FixedBodyRun;
