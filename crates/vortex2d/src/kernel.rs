//! The point-vortex velocity sum with the image system of the circle (eqs. 42-43).
//!
//! The conjugate velocity induced at t by vortices Gamma_j at z_j and their images -Gamma_j at
//! z_j* = R^2 / conj(z_j) is
//!
//!   V_v(t) = sum_j Gamma_j / (2 pi i) [ 1/(t - z_j) - 1/(t - z_j*) ].
//!
//! Two kernels: the singular one, used on the surface of the circle where it makes the normal
//! velocity vanish exactly; and a desingularised one for vortex-vortex convection,
//!
//!   1/d  ->  conj(d) / (|d|^2 + delta^2)   (d = t - z),
//!
//! a Krasny-type blob of core radius delta, which keeps close pairs from blowing up and tends to
//! the singular kernel for |d| >> delta. The sums are O(N M), allocation-free, and run in parallel
//! over targets (rayon) above [`PARALLEL_THRESHOLD`] targets.
//!
//! A vortex that leaves through the far field takes its image, which has moved to the centre, with
//! it only in part: its image's circulation stays on the body. [`VortexSet::central`] holds that
//! circulation as a vortex at the origin, so removing far vortices changes nothing near the body.

use num_complex::Complex64;
use rayon::prelude::*;

/// Targets below which the sums run serially (thread start-up outweighs the work).
pub const PARALLEL_THRESHOLD: usize = 256;

/// The vortices with their images, as flat arrays (structure of arrays).
#[derive(Debug, Clone, Default)]
pub struct VortexSet {
    /// Positions z_j in the circle plane, m.
    pub positions: Vec<Complex64>,
    /// Circulations Gamma_j, m^2/s (positive counter-clockwise).
    pub circulations: Vec<f64>,
    /// Image positions R^2 / conj(z_j).
    pub images: Vec<Complex64>,
    /// Circulation of a vortex at the origin: minus that of the vortices removed far away, m^2/s.
    pub central: f64,
}

impl VortexSet {
    /// Build the set and its images for a circle of radius `radius`.
    pub fn new(positions: Vec<Complex64>, circulations: Vec<f64>, radius: f64) -> Self {
        let r2 = radius * radius;
        let images = positions.iter().map(|z| r2 / z.conj()).collect();
        Self {
            positions,
            circulations,
            images,
            central: 0.0,
        }
    }

    /// Number of vortices.
    pub fn len(&self) -> usize {
        self.positions.len()
    }

    /// True when there are no vortices.
    pub fn is_empty(&self) -> bool {
        self.positions.is_empty()
    }

    /// The induced conjugate velocity at `target`, skipping vortex `skip` (its own image is kept),
    /// with core radius squared `core2` (0 for the singular kernel).
    #[inline]
    pub fn conj_velocity(&self, target: Complex64, skip: Option<usize>, core2: f64) -> Complex64 {
        let mut sum = Complex64::new(0.0, 0.0);
        for j in 0..self.positions.len() {
            let g = self.circulations[j];
            let di = target - self.images[j];
            let mut term = -di.conj() / (di.norm_sqr() + core2);
            if skip != Some(j) {
                let d = target - self.positions[j];
                term += d.conj() / (d.norm_sqr() + core2);
            }
            sum += term * g;
        }
        if self.central != 0.0 {
            sum += Complex64::new(self.central, 0.0) / target;
        }
        // 1/(2 pi i) = -i/(2 pi)
        sum * Complex64::new(0.0, -1.0 / std::f64::consts::TAU)
    }

    /// d/dz of the induced conjugate velocity at `target` (singular kernel), for surface gradients.
    pub fn conj_velocity_derivative(&self, target: Complex64) -> Complex64 {
        let mut sum = Complex64::new(0.0, 0.0);
        for j in 0..self.positions.len() {
            let d = target - self.positions[j];
            let di = target - self.images[j];
            sum += (Complex64::new(1.0, 0.0) / (di * di) - Complex64::new(1.0, 0.0) / (d * d))
                * self.circulations[j];
        }
        if self.central != 0.0 {
            sum -= Complex64::new(self.central, 0.0) / (target * target);
        }
        sum * Complex64::new(0.0, -1.0 / std::f64::consts::TAU)
    }

    /// The induced conjugate velocity at every vortex (self term excluded), core radius squared
    /// `core2`, written into `out` (resized to the vortex count).
    pub fn self_induced(&self, core2: f64, out: &mut Vec<Complex64>) {
        out.resize(self.len(), Complex64::new(0.0, 0.0));
        let each = |(j, slot): (usize, &mut Complex64)| {
            *slot = self.conj_velocity(self.positions[j], Some(j), core2);
        };
        if self.len() >= PARALLEL_THRESHOLD {
            out.par_iter_mut().enumerate().for_each(each);
        } else {
            out.iter_mut().enumerate().for_each(each);
        }
    }

    /// The induced conjugate velocity at each of `targets` (no skip), into `out`.
    pub fn at_points(&self, targets: &[Complex64], core2: f64, out: &mut Vec<Complex64>) {
        out.resize(targets.len(), Complex64::new(0.0, 0.0));
        let each =
            |(slot, t): (&mut Complex64, &Complex64)| *slot = self.conj_velocity(*t, None, core2);
        if targets.len() >= PARALLEL_THRESHOLD {
            out.par_iter_mut().zip(targets.par_iter()).for_each(each);
        } else {
            out.iter_mut().zip(targets.iter()).for_each(each);
        }
    }
}
