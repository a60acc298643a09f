//! # vortex2d
//!
//! The sub-critical discrete-vortex model of Section 4 of Burton, Cao, Tucker and Wang, "On the
//! stability of stay cables under light wind and rain conditions": the flow round a circular
//! cylinder with a rivulet, represented by the conformal map of eq. (41), with point vortices and
//! their images (eqs. 42-43), boundary-layer separation by Thwaites' method and the rivulet
//! heuristic (46)-(47), nascent vortices of strength (44), convection by (45), sheet cutting and
//! coalescence (Fig. 16), and the loads.
//!
//! * [`RivuletMap`]: the map f, its validity check and the body contour;
//! * [`kernel`]: the velocity sums (singular on the surface, desingularised for convection):
//!   a SIMD direct sum with runtime CPU detection and a fast multipole method;
//! * [`separation`]: stagnation point, Thwaites, the upper-point heuristic;
//! * [`boundary_layer`]: Thwaites' momentum thickness and wall shear upstream of separation;
//! * [`loads`]: the impulse force, the contour integrals M_1, M_2, the Munk moment;
//! * [`pressure`]: the time-averaged surface pressure C_p(phi) and wall shear with intervals, and
//!   the force of the pressure;
//! * [`VortexSimulation::step`]: one step, separate from the [`driver`] that runs and averages.
//!
//! Everything is SI: R in m, velocities in m/s, time in s, loads per unit length.
//!
//! ```
//! use num_complex::Complex64;
//! use vortex2d::{Flow, RivuletMap, VortexParams, VortexSimulation, driver};
//!
//! let map = RivuletMap::new(0.09, 0.0, 0.0)?; // the plain cylinder, R = 0.09 m
//! let mut sim = VortexSimulation::new(VortexParams::plain_cylinder(), map, Flow::new(1.293, 10.5))?;
//! let records = driver::run_fixed(&mut sim, Complex64::new(10.5, 0.0), 1.293, 50, |_| {})?;
//! assert_eq!(records.len(), 50);
//! assert!(sim.vortices().len() > 50); // two nascent vortices a step, few removed so early
//! # Ok::<(), vortex2d::VortexError>(())
//! ```

/// `with_<field>` setters for a `#[non_exhaustive]` parameter struct, so code outside the crate
/// builds variants of the defaults (`VortexParams::default().with_surface_points(1440)`).
macro_rules! setters {
    ($ty:ty { $($field:ident: $t:ty => $setter:ident),* $(,)? }) => {
        impl $ty {
            $(
                #[doc = concat!("These parameters with `", stringify!($field), "` = `", stringify!($field), "`.")]
                #[must_use]
                pub fn $setter(self, $field: $t) -> Self {
                    Self { $field, ..self }
                }
            )*
        }
    };
}

pub mod boundary_layer;
pub mod driver;
pub mod error;
pub mod kernel;
pub mod loads;
pub mod map;
pub mod output;
pub mod params;
pub mod pressure;
pub mod separation;
pub mod simulation;
pub mod statistics;
pub mod surface;

pub use driver::Averaging;
pub use error::{Result, VortexError};
pub use map::{RivuletAngle, RivuletMap};
pub use output::{CirculationBudget, StepBudget, StepLoads, StepOutput};
pub use params::{Flow, MapTreatment, NewbornStep, ShearLayer, ShedFlux, VortexParams};
pub use separation::{Separation, UpperSeparation};
pub use simulation::{Birth, Side, Vortex, VortexKind, VortexSimulation};
pub use statistics::{AmplitudeSpectrum, MeanEstimate, StrouhalEstimate};
