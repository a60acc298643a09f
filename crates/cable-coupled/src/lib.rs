//! # cable-coupled
//!
//! The nonlinear equations of motion of the stay-cable section with a moving rivulet (eqs.
//! (21)-(27) of Burton, Cao, Tucker and Wang, with the sign of eq. (31) corrected as in
//! `docs/model.md`), integrated in time with interchangeable aerodynamic force models:
//! quasi-steady loads from coefficient curves (`aero-data`) or the vortex method (`vortex2d`).
//!
//! * [`SectionModel`]: the equations (23) in SI units, the normal force (22), the energy;
//! * [`ForceModel`] with [`NoWind`], [`QuasiSteady`], [`VortexForces`];
//! * [`step`] (one step) and [`run`] (the driver: records, stops on detachment, reports progress);
//! * [`strips`]: a whole cable from strips in time ([`StripDynamics`], [`run_strips`]), with its
//!   energy balance.
//!
//! Without wind, a rivulet held at phi0 = 1 rad by its static friction alone is unstable
//! (gravity destabilises a rivulet on the upper half): nudged by the cable it rolls over the top
//! until the surface would have to pull it, and the run stops with a typed event.
//!
//! ```
//! use cable_coupled::{CableState, NoWind, RunParams, SectionModel, Stop, run};
//! use cable_linear::CableParams;
//!
//! let model = SectionModel::new(CableParams::light(), 0.0, 1.0, 0.0)?; // no wind, phi0 = 1 rad
//! let rest = model.equilibrium(&Default::default());
//! let initial = CableState { x: rest.x + 0.01, ..rest };
//! let settings = RunParams::new(2.0, 1e-3).with_record_every(100).with_adhesion(0.0);
//! let trajectory = run(&model, &mut NoWind, initial, settings, |_| {})?;
//! assert!(matches!(trajectory.stop, Stop::Detached { .. }));
//! # Ok::<(), cable_coupled::CoupledError>(())
//! ```

pub mod error;
pub mod forces;
pub mod integrate;
pub mod model;
pub mod strips;

pub use error::{CoupledError, Result};
pub use forces::{Coupling, ForceModel, NoWind, QuasiSteady, VortexForces};
pub use integrate::{RunParams, Sample, Stop, StopCause, Trajectory, run, step};
pub use model::{AeroLoads, CableState, SectionModel};
pub use strips::{DynamicStrip, StripDynamics, StripRun, StripState, run_strips};
