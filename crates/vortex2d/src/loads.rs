//! Forces and torque on the body: the impulse formula used for the loads, and the contour
//! integrals printed after eq. (45), evaluated by quadrature on the circle.
//!
//! **Force (used).** For a body at rest in a steady stream, the force is minus the rate of change
//! of the fluid impulse, i.e. of the first moment of all vorticity, free and bound (Wu 1981):
//!
//!   F = X + i Y = i rho_a d/dT integral omega z^ dA,
//!
//! which requires zero total circulation (Kelvin, which holds by construction). The vortex part of
//! the physical-plane velocity behaves at infinity as dw_v/dz^ ~ A / z^2 with A the same as in the
//! circle plane, because f(z) = z + O(1/z) (see docs/vortex2d.md). So the first moment is
//! 2 pi i A = sum_j Gamma_j (z_j - R^2 / conj z_j) for the mapped body as for the circle, and
//!
//!   F = i rho_a d/dT sum_j Gamma_j (z_j - R^2 / conj z_j)              ([`impulse`])
//!
//! plus -i rho Gamma_c U for the circulation Gamma_c kept at the centre when vortices leave through
//! the far field (they would go on carrying their impulse downstream at the relative wind U),
//! with the rate taken over a whole step, births included (the impulse of a vortex born at the
//! surface is part of the shedding), removals and merges excluded (docs/vortex2d.md, "Loads"). The
//! acceleration (added-mass) part from a changing relative wind is not included, as in the paper.
//!
//! **Contour integrals (eq. 45 ff., with dz in the second force integral, docs/vortex2d.md).**
//!
//!   conj(F) = rho ∮ i V^2 / (2 f') dz - rho d/dT ∮ i conj(f) V_v dz,
//!   k.M     = -M_1 + M_2,  M_1 = rho Re ∮ (f / 2f') V^2 dz,  M_2 = rho d/dT Re ∮ (f conj(f)/2) V_v dz.
//!
//! The derivation behind them assumes constant circulation. Their d/dT terms are therefore taken
//! at constant circulation: over the vortices present during a step, with their strengths, at
//! its start and its end, a vortex born in the step counted from its birth point (the creation
//! of circulation and removals excluded). For h_r = 0 this makes M_1 = 0 and M_2 = 0, as the
//! pressure on a circle passes through its centre; taken instead with the circulation fed in,
//! M_2 would be -(rho R^2 / 2) d(sum Gamma)/dT, which no pressure on a circle can produce. With
//! no vortices, -M_1 is the Munk moment of the mapped body.
//!
//! Why the newborns count from their birth points: every step sheds 2 vortices of strength
//! O(Delta T) that move O(Delta T) in their birth step. Leaving that first move out of the
//! difference loses O(Delta T^2) per vortex and 2 / Delta T vortices per unit time, a torque
//! error of first order in Delta T (docs/vortex2d.md, "Loads").

use num_complex::Complex64;

use crate::kernel::{Kernel, VortexSet};
use crate::map::RivuletMap;
use crate::surface::{Quadrature, SurfaceFlow};

/// sum_j Gamma_j (z_j - R^2 / conj z_j): the first moment of free plus bound vorticity, m^3/s.
pub fn impulse(set: &VortexSet) -> Complex64 {
    impulse_of(set, 0..set.positions().len())
}

/// [`impulse`] over the vortices `range` of `set` only.
pub fn impulse_of(set: &VortexSet, range: std::ops::Range<usize>) -> Complex64 {
    set.positions()[range.clone()]
        .iter()
        .zip(&set.images()[range.clone()])
        .zip(&set.circulations()[range])
        .map(|((z, zi), g)| (z - zi) * *g)
        .sum()
}

/// The contour integrals at one instant (without the density and the time derivatives).
#[derive(Debug, Clone, Copy, PartialEq)]
pub struct ContourIntegrals {
    /// ∮ i V^2 / (2 f') dz: the steady (Blasius) part of conj(F) / rho.
    pub blasius: Complex64,
    /// ∮ i conj(f) V_v dz: differentiated in time for the unsteady part of conj(F) / rho.
    pub force_potential: Complex64,
    /// Re ∮ (f / 2 f') V^2 dz = M_1 / rho.
    pub m1: f64,
    /// Re ∮ (f conj(f) / 2) V_v dz: differentiated in time for M_2 / rho.
    pub m2_potential: f64,
    /// Re ∮ V dz: the circulation round the body (bound), m^2/s.
    pub bound_circulation: f64,
}

/// Evaluate the contour integrals by the trapezoidal rule on `quadrature`.
pub fn contour_integrals(
    map: &RivuletMap,
    flow: &SurfaceFlow<'_>,
    quadrature: &Quadrature,
) -> ContourIntegrals {
    // the vortex velocity at every quadrature point in one parallel sum (the same values as
    // point by point)
    let mut vortex_velocity = Vec::with_capacity(quadrature.points.len());
    flow.vortices
        .conj_velocities(&quadrature.points, Kernel::SINGULAR, &mut vortex_velocity);
    let mut out = ContourIntegrals::ZERO;
    for ((&z, &dz), &vv) in quadrature
        .points
        .iter()
        .zip(&quadrature.weights)
        .zip(&vortex_velocity)
    {
        out.add(map, flow, z, dz, vv);
    }
    out
}

impl ContourIntegrals {
    const ZERO: Self = Self {
        blasius: Complex64::new(0.0, 0.0),
        force_potential: Complex64::new(0.0, 0.0),
        m1: 0.0,
        m2_potential: 0.0,
        bound_circulation: 0.0,
    };

    /// Add the trapezoidal term at `z` (weight `dz`) with vortex velocity `vv`.
    fn add(
        &mut self,
        map: &RivuletMap,
        flow: &SurfaceFlow<'_>,
        z: Complex64,
        dz: Complex64,
        vv: Complex64,
    ) {
        let r2 = flow.radius * flow.radius;
        let v = flow.incident.conj() - flow.incident * r2 / (z * z) + vv;
        let f = map.f(z);
        let df = map.df(z);
        let v2 = v * v;
        self.blasius += Complex64::i() * v2 / (2.0 * df) * dz;
        self.force_potential += Complex64::i() * f.conj() * vv * dz;
        self.m1 += (f / (2.0 * df) * v2 * dz).re;
        self.m2_potential += (0.5 * f * f.conj() * vv * dz).re;
        self.bound_circulation += (v * dz).re;
    }
}

/// The closed-form Munk moment of the mapped body in uniform flow with no vortices, N/m * m:
/// k.M = -M_1 = 2 pi rho Im(c conj(U)^2), c = a h_r R^2 e^{2i(pi - phi)} (residue at infinity).
pub fn munk_moment(map: &RivuletMap, incident: Complex64, density: f64) -> f64 {
    let u_bar = incident.conj();
    std::f64::consts::TAU * density * (map.strength() * u_bar * u_bar).im
}
