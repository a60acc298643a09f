//! Every experiment of the paper, and those beyond it, as a function of a [`crate::Scenario`]
//! returning a typed result: computation only; writing files is the caller's business.
//!
//! * [`linear`]: Figs 3-15 and the (U, phi0) map (eqs. 33-40);
//! * [`vortex`]: Figs 17-23 and the plain cylinder (Section 4, eqs. 41-47);
//! * [`coupled`]: Figs 24-25 and the quasi-steady limit cycles (eqs. 22-27);
//! * [`bifurcation`]: the limit-cycle branch against U, with its stable and unstable parts;
//! * [`convergence`]: the vortex method's convergence study;
//! * [`default_set`]: the default coefficient set with its intervals;
//! * [`mode_swap`]: jumps of delta over a map, told apart as swaps of two nearly equal modes;
//! * [`probability`]: the linear verdicts over an ensemble of plausible coefficient sets;
//! * [`mod@film`]: the rain's water film and its rivulets under the vortex method's mean load;
//! * [`rivulet_fixed_point`]: the self-consistent rivulet, the film under the load of the body
//!   whose rivulet it forms (the load atlas);
//! * [`rivulet_height`]: the film's rivulet height fed back into the body of the load it forms
//!   under;
//! * [`film_in_time`]: the film and the flow both ways in time on a fixed cylinder, the body's
//!   rivulet moved to where the film holds its water;
//! * [`film_on_cable`]: the film on the moving section, under the relative wind and the section's
//!   acceleration, driving the section through the quasi-steady loads at its rivulet;
//! * [`validation`]: the vortex method's plain cylinder against the measured sub-critical flow.

pub mod bifurcation;
pub mod convergence;
pub mod coupled;
pub mod default_set;
pub mod film;
pub mod film_in_time;
pub mod film_load;
pub mod film_on_cable;
pub mod linear;
pub mod mode_swap;
pub mod overlap;
pub mod probability;
pub mod rivulet_fixed_point;
pub mod rivulet_height;
pub mod validation;
pub mod vortex;
