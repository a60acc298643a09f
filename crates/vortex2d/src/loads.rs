//! Forces and torque on the body: the contour integrals printed after eq. (45), evaluated by
//! quadrature on the circle, used for the loads; the impulse formula beside them as a check.
//!
//! **Contour integrals (eq. 45 ff., with dz in the second force integral, docs/vortex2d.md):
//! used for the force and the torque.**
//!
//!   conj(F) = rho ∮ i V^2 / (2 f') dz - rho d/dT ∮ i conj(f) V_v dz,
//!   k.M     = -M_1 + M_2,  M_1 = rho Re ∮ (f / 2f') V^2 dz,  M_2 = rho d/dT Re ∮ (f conj(f)/2) V_v dz.
//!
//! They integrate the unsteady Bernoulli pressure over the body, so they need nothing of the
//! vortices but the flow they make on the wall. The derivation behind them assumes constant
//! circulation. Their d/dT terms are therefore taken over the vortices present during a step,
//! with their strengths, at its start and its end, and a vortex born in the step counted from its
//! separation point z_s, where the pressure's potential appears with it: for a vortex and its
//! image meeting at z_s the integral of g V_v dz tends to -Gamma g(z_s) (Plemelj), so the births
//! subtract -Gamma i conj(f(z_s)) and -Gamma |f(z_s)|^2 / 2 (tested against a vortex at
//! (1 + eps) z_s). Then force and torque are those of the surface pressure
//! (tests/load_consistency.rs), and for h_r = 0, M_1 = 0 and M_2 = 0, as the pressure on a circle
//! passes through its centre. With no vortices, -M_1 is the Munk moment of the mapped body.
//! Counting a birth from its birth point z_b instead (as this library did before) leaves out the
//! torque of its cut, about 7 % of C_m on the rivulet at 40 degrees.
//!
//! **The impulse formula (a check, `StepLoads::impulse_force`).** For a body at rest in a steady
//! stream, the force is minus the rate of change of the fluid impulse, i.e. of the first moment of
//! all vorticity, free and bound (Wu 1981):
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
//! with the rate taken over a whole step, births included, removals and merges excluded
//! (docs/vortex2d.md, "Loads"), less the cut force i rho sum Gamma' (z_b - z_s): a nascent vortex
//! appears at z_b, h R off the wall, fed from z_s through a branch cut across which the potential
//! jumps by its circulation, and the pressure jump rho Gamma' across that cut pushes the fluid, not
//! the body (the force the Brown-Michael equation cancels by moving the vortex). The identity holds
//! only if every vortex is force-free, and a desingularised one is not: it moves with the
//! regularised velocity, not with the flow at its centre, and the impulse counts the force
//! i rho Gamma (dz/dt - w) that would take to hold it there. That is why the library reports the
//! contour force: with cores of 0.05-0.4 R near the wall the impulse force exceeds the surface
//! pressure's by exactly that force (up to 0.2 in C_d) while the contour force stays within
//! O(Delta T) of it (tests/load_consistency.rs). The acceleration (added-mass) part from a changing
//! relative wind is in neither, as in the paper.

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
    pub(crate) const ZERO: Self = Self {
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
