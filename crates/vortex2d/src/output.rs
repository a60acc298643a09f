//! What a step reports: the loads, the separation, and the diagnostics that judge the shedding
//! model against Delta T (the circulation budget, the impulse jumps at cuts, the birth term of
//! the force, the slip speeds).
//!
//! **Circulation budget.** Every circulation shed is, at any time, in one of five places: in the
//! wake (the free vortices), absorbed by the body (vortices that stepped inside |z| < R), gone
//! through the far field (kept as the central circulation, see [`crate::kernel`]), or lost at a
//! cut (a detached locus with no net circulation, or whose centroid is inside the body), or lost
//! by the detached vortices' decay ([`crate::params::ShearLayer::Decay`]):
//!
//!   shed = in wake + absorbed + far field + lost at cuts + decayed,
//!
//! which [`CirculationBudget::residual`] checks to rounding. What the boundary layers discharged
//! is what was shed and what the shear-layer model cancelled before shedding
//! ([`crate::params::ShearLayer`]): discharged = shed + cancelled.

use num_complex::Complex64;
use serde::{Deserialize, Serialize};

use crate::separation::Separation;

/// The loads over one step (SI, per unit length).
#[derive(Debug, Clone, Copy, PartialEq, Serialize, Deserialize)]
pub struct StepLoads {
    /// F = X + i Y on the body, N/m: the contour integrals of the flow on the body (the Blasius
    /// term and the rate of the force potential, each birth counted from its separation point;
    /// [`crate::loads`]), the force of the surface pressure.
    pub force: Complex64,
    /// The impulse formula less `cut_force`, N/m (a diagnostic): `force` plus the force on the
    /// vortices' desingularised cores, which do not move with the flow at their centres.
    pub impulse_force: Complex64,
    /// The impulse the nascent vortices bring at their birth points,
    /// i rho sum Gamma_new (z_b - R^2 / conj z_b) / Delta T, N/m (the image part of it,
    /// i rho sum Gamma_new (z_s - R^2 / conj z_b) / Delta T, is in `impulse_force`).
    pub birth_force: Complex64,
    /// The force on the nascent vortices' branch cuts, i rho sum Gamma_new (z_b - z_s) / Delta T,
    /// N/m: it acts on the fluid, not on the body, and is not in `impulse_force`.
    pub cut_force: Complex64,
    /// k.M = -M_1 + M_2, N m/m.
    pub torque: f64,
    /// M_1, N m/m (mean of the start and end of the step).
    pub m1: f64,
    /// M_2, N m/m.
    pub m2: f64,
}

/// The circulation that changed place in one step, m^2/s (signed sums unless named absolute).
#[derive(Debug, Clone, Copy, PartialEq, Default, Serialize, Deserialize)]
pub struct StepBudget {
    /// Shed at the upper and lower separation points.
    pub shed: [f64; 2],
    /// Discharged by the boundary layer but cancelled by the shear-layer model, per side.
    pub cancelled: [f64; 2],
    /// Absorbed by the body (vortices inside |z| < R, removed with their images).
    pub absorbed: f64,
    /// The same, sum of |Gamma|.
    pub absorbed_absolute: f64,
    /// Removed through the far field (kept as central circulation).
    pub far_field: f64,
    /// The same, sum of |Gamma|.
    pub far_field_absolute: f64,
    /// Lost at cuts (detached loci with no net circulation or a centroid inside the body).
    pub lost_at_cuts: f64,
    /// Sum of |Gamma| of the vortices merged at cuts.
    pub merged_absolute: f64,
    /// Lost by the detached vortices' decay ([`crate::params::ShearLayer::Decay`]).
    pub decayed: f64,
}

/// What the cuts of one step did.
#[derive(Debug, Clone, Copy, PartialEq, Default)]
pub(crate) struct CutEvents {
    pub cuts: usize,
    pub lost: f64,
    pub merged_absolute: f64,
    pub impulse_jump: Complex64,
}

/// What happened in one step.
#[derive(Debug, Clone, Copy, PartialEq, Serialize, Deserialize)]
pub struct StepOutput {
    /// Mid-step time T + Delta T / 2, s (the loads' time).
    pub time: f64,
    /// The relative wind used, m/s.
    pub incident: Complex64,
    /// The loads.
    pub loads: StepLoads,
    /// The separation points at the start of the step.
    pub separation: Separation,
    /// Whether the separation search on the flow without the young sheet failed and the full
    /// flow was used instead (see `VortexParams::sheet_formation_time`).
    pub separation_fallback: bool,
    /// The slip velocity u_theta at the upper and lower separation points (the flux of eq. 44 is
    /// 1/2 u |u|), m/s.
    pub slip: [f64; 2],
    /// Circulation shed at the upper and lower points, m^2/s.
    pub shed: [f64; 2],
    /// Where circulation went this step.
    pub budget: StepBudget,
    /// The jump in sum Gamma (z - R^2/conj z) made by the merges at cuts this step, m^3/s
    /// (outside the force window; i rho jump / Delta T would be its spurious force).
    pub cut_impulse_jump: Complex64,
    /// Vortices alive after the step.
    pub vortex_count: usize,
    /// Vortices removed inside the body / in the far field, and sheets cut, this step.
    pub removed_inside: usize,
    /// See `removed_inside`.
    pub removed_far: usize,
    /// Number of sheet cuts this step.
    pub cuts: usize,
    /// Re ∮ V dz + sum Gamma at the start of the step: the quadrature's Kelvin residual, m^2/s.
    pub kelvin_residual: f64,
}

/// Where the circulation shed since the start went, m^2/s (signed totals).
#[derive(Debug, Clone, Copy, PartialEq, Default, Serialize, Deserialize)]
pub struct CirculationBudget {
    /// Shed at both separation points.
    pub shed: f64,
    /// Cancelled before shedding by the shear-layer model (not in `shed`).
    pub cancelled: f64,
    /// In the free vortices now.
    pub in_wake: f64,
    /// Absorbed by the body.
    pub absorbed: f64,
    /// Gone through the far field.
    pub far_field: f64,
    /// Lost at cuts.
    pub lost_at_cuts: f64,
    /// Lost by the detached vortices' decay ([`crate::params::ShearLayer::Decay`]).
    pub decayed: f64,
}

impl CirculationBudget {
    /// shed - (in wake + absorbed + far field + lost at cuts + decayed): zero to rounding.
    pub fn residual(&self) -> f64 {
        self.shed
            - (self.in_wake + self.absorbed + self.far_field + self.lost_at_cuts + self.decayed)
    }
}
