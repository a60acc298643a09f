//! The vortices born in a step, and what the loads count of them: each birth from its separation
//! point z_s (docs/vortex2d.md, "Loads").
//!
//! A nascent vortex appears at z_b, h R off the wall, fed through a branch cut from z_s across
//! which its potential jumps by its circulation. The pressure jump rho Gamma' across that cut
//! pushes the fluid, not the body, with the cut force i rho Gamma' (f(z_b) - f(z_s)) in the
//! physical plane, whatever the cut's shape (the force the Brown-Michael
//! equation cancels), so the body's force is the impulse force less it. In the contour integrals
//! of the torque the birth is counted from z_s too: for a vortex and its image meeting at z_s the
//! integral of g V_v dz tends to -Gamma g(z_s) (Plemelj), g = i conj(f) for the force's potential
//! and |f|^2 / 2 for M_2's.

use num_complex::Complex64;
use serde::{Deserialize, Serialize};

use crate::loads::ContourIntegrals;
use crate::map::RivuletMap;

/// A vortex born in the last step: where it was born, the separation point it was fed from, and
/// its circulation. The detached vortices' decay and cancellation ([`crate::ShearLayer`]) are
/// recorded in the same form ([`crate::VortexSimulation::last_decays`]): the change of a
/// vortex's circulation at its position, fed through a cut from the wall point beneath it or
/// from a point in the fluid far downstream.
#[derive(Debug, Clone, Copy, PartialEq, Serialize, Deserialize)]
pub struct Birth {
    /// The birth point z_b (circle plane), m: `birth_offset` R off the wall along the normal at
    /// z_s (of the physical body with `MapTreatment::Exact`).
    pub point: Complex64,
    /// The separation point z_s = R e^{i theta_s} (circle plane), m: the cut's other end (for
    /// a cancellation, a point in the fluid far downstream).
    pub separation_point: Complex64,
    /// Its circulation, m^2/s.
    pub circulation: f64,
}

impl Birth {
    /// Whether the cut feeding it ends on the wall (|z_s| = R to 1e-9), as a nascent vortex's
    /// does, rather than in the fluid.
    pub fn cut_ends_on_wall(&self, radius: f64) -> bool {
        self.separation_point.norm() <= radius * (1.0 + 1e-9)
    }
}

/// What the loads of a step count of its births.
pub(super) struct BirthLoads {
    /// sum Gamma (z_b - R^2 / conj z_b): their impulse at their birth points, m^3/s.
    pub impulse: Complex64,
    /// sum Gamma (f(z_b) - f(z_s)), m^3/s: i rho times it over Delta T is the cut force (the
    /// cut runs between the physical points).
    pub cut_moment: Complex64,
    /// Their contour integrals counted from their separation points (the Plemelj limit).
    pub at_separation: ContourIntegrals,
}

/// The [`BirthLoads`] of `births` round the body `map`.
pub(super) fn birth_loads(map: &RivuletMap, births: &[Birth]) -> BirthLoads {
    let r2 = map.radius() * map.radius();
    let mut loads = BirthLoads {
        impulse: Complex64::new(0.0, 0.0),
        cut_moment: Complex64::new(0.0, 0.0),
        at_separation: ContourIntegrals::ZERO,
    };
    for b in births {
        loads.impulse += (b.point - r2 / b.point.conj()) * b.circulation;
        let f = map.f(b.separation_point);
        loads.cut_moment += (map.f(b.point) - f) * b.circulation;
        // a cut that ends in the fluid (the wake's cancellation) is not counted at the wall
        if b.cut_ends_on_wall(map.radius()) {
            add_wall_limit(
                &mut loads.at_separation,
                map,
                b.separation_point,
                b.circulation,
            );
        }
    }
    loads
}

/// Add to `integrals` the limit of a vortex of `circulation` and its image meeting at the wall
/// point `wall` (circle plane): the integral of g V_v dz tends to -Gamma g(wall) (Plemelj), for
/// g = i conj(f) (the force's potential) and |f|^2 / 2 (M_2's). A birth is counted from it, and a
/// vortex that ends a step inside the body is counted at the wall point it crossed, so that it
/// leaves the torque's derivative as a newborn enters it.
pub(super) fn add_wall_limit(
    integrals: &mut ContourIntegrals,
    map: &RivuletMap,
    wall: Complex64,
    circulation: f64,
) {
    let f = map.f(wall);
    integrals.force_potential -= Complex64::i() * f.conj() * circulation;
    integrals.m2_potential -= 0.5 * f.norm_sqr() * circulation;
}
