//! The flow on the circle |z| = R: the full conjugate velocity (42), the tangential slip velocity
//! and its gradient, and trapezoidal quadrature of contour integrals.
//!
//!   V(z) = conj(U) - U R^2 / z^2 + V_v(z)        (eq. 42, conjugate velocity; U the relative wind)
//!   u_theta(theta) = Re( V(R e^{i theta}) i e^{i theta} )    (counter-clockwise slip velocity)
//!   du_theta/dtheta = Re( -V'(z) R e^{2 i theta} - V(z) e^{i theta} )
//!
//! For uniform flow along +x, u_theta = -2 U sin(theta). The trapezoidal rule on N equally spaced
//! points is spectrally accurate for the smooth periodic integrands of the load formulas, as long
//! as no vortex sits closer to the surface than a few panel lengths 2 pi R / N.

use num_complex::Complex64;

use crate::kernel::{Kernel, VortexSet};

/// The relative wind and the vortices: everything that fixes the velocity on the circle.
#[derive(Debug, Clone, Copy)]
pub struct SurfaceFlow<'a> {
    /// R, m.
    pub radius: f64,
    /// The relative incident wind (complex velocity u + i v), m/s.
    pub incident: Complex64,
    /// The vortices and their images.
    pub vortices: &'a VortexSet,
}

impl SurfaceFlow<'_> {
    /// The conjugate velocity V(z) of eq. (42), singular vortex kernel.
    pub fn conj_velocity(&self, z: Complex64) -> Complex64 {
        let r2 = self.radius * self.radius;
        self.incident.conj() - self.incident * r2 / (z * z)
            + self.vortices.conj_velocity(z, None, Kernel::SINGULAR)
    }

    /// The vortex-induced part V_v(z) only.
    pub fn vortex_conj_velocity(&self, z: Complex64) -> Complex64 {
        self.vortices.conj_velocity(z, None, Kernel::SINGULAR)
    }

    /// u_theta alone at the surface angle `theta`: the same value as the first of
    /// [`Self::tangential`], without the derivative sum its gradient costs (the stagnation search
    /// and the shedding flux need only the speed).
    pub fn slip_velocity(&self, theta: f64) -> f64 {
        let e = Complex64::from_polar(1.0, theta);
        (self.conj_velocity(e * self.radius) * Complex64::i() * e).re
    }

    /// u_theta and du_theta/dtheta at the surface angle `theta`.
    pub fn tangential(&self, theta: f64) -> (f64, f64) {
        let e = Complex64::from_polar(1.0, theta);
        let z = e * self.radius;
        let r2 = self.radius * self.radius;
        let v = self.conj_velocity(z);
        let dv = 2.0 * self.incident * r2 / (z * z * z) + self.vortices.conj_velocity_derivative(z);
        let u = (v * Complex64::i() * e).re;
        let du = (-dv * self.radius * e * e - v * e).re;
        (u, du)
    }
}

/// Points and weights of the trapezoidal rule for counter-clockwise contour integrals on |z| = R.
#[derive(Debug, Clone)]
pub struct Quadrature {
    /// z_k = R e^{i 2 pi k / N}.
    pub points: Vec<Complex64>,
    /// dz_k = i z_k 2 pi / N.
    pub weights: Vec<Complex64>,
}

impl Quadrature {
    /// `n` points on the circle of radius `radius`.
    pub fn new(radius: f64, n: usize) -> Self {
        let h = std::f64::consts::TAU / n as f64;
        let points: Vec<Complex64> = (0..n)
            .map(|k| Complex64::from_polar(radius, h * k as f64))
            .collect();
        let weights = points.iter().map(|z| Complex64::i() * z * h).collect();
        Self { points, weights }
    }

    /// The integral of g(z) dz, given the values g(z_k).
    pub fn integrate(&self, values: impl Iterator<Item = Complex64>) -> Complex64 {
        values.zip(&self.weights).map(|(g, w)| g * w).sum()
    }
}
