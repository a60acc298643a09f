//! The point-vortex velocity sum with the image system of the circle (eqs. 42-43).
//!
//! The conjugate velocity induced at t by vortices Gamma_j at z_j and their images -Gamma_j at
//! z_j* = R^2 / conj(z_j) is
//!
//!   V_v(t) = sum_j Gamma_j / (2 pi i) [ 1/(t - z_j) - 1/(t - z_j*) ].
//!
//! Kernels ([`Kernel`]): the singular one, used on the surface of the circle where it makes the
//! normal velocity vanish exactly; and a desingularised one for vortex-vortex convection,
//!
//!   1/d  ->  conj(d) / (|d|^2 + delta^2)     (Krasny's blob, the default), or
//!   1/d  ->  conj(d) / max(|d|^2, delta^2)   (a Rankine core, [`CoreModel::Rankine`]),
//!
//! with d = t - z and core radius delta; both keep close pairs from blowing up, the blob tends to
//! the singular kernel for |d| >> delta and the Rankine core equals it beyond delta.
//!
//! [`VortexSet::conj_velocity`] sums at one point on the SIMD direct kernel (the surface points);
//! [`VortexSet::conj_velocity_reference`] is the plain complex loop the fast paths are tested
//! against; [`VortexSet::self_induced`] and [`VortexSet::at_points_with`] sum many targets at once
//! through a [`Summation`]: the SIMD direct sum of [`direct`] or, for large vortex counts and a
//! kernel it reproduces, the fast multipole method of [`fmm`]; [`Summation::Auto`] picks.
//!
//! A vortex that leaves through the far field takes its image, which has moved to the centre, with
//! it only in part: its image's circulation stays on the body. [`VortexSet::central`] holds that
//! circulation as a vortex at the origin, so removing far vortices changes nothing near the body.

pub mod clouds;
pub mod direct;
pub mod fmm;
#[cfg(target_arch = "x86_64")]
mod simd;
pub mod sources;

use num_complex::Complex64;
use serde::{Deserialize, Serialize};

pub use direct::{Backend, CoreModel, Kernel, Sources};
pub use fmm::FmmParams;

/// Vortex count from which [`Summation::Auto`] uses the fast multipole method (measured crossover
/// of the two paths on one core, `cargo xtask bench`; see docs/vortex2d.md).
pub const FMM_CROSSOVER: usize = 2000;

/// How the many-target velocity sums are evaluated.
#[derive(Debug, Clone, Copy, PartialEq, Default, Serialize, Deserialize)]
pub enum Summation {
    /// Direct below [`FMM_CROSSOVER`] vortices, the FMM with default parameters above, where the
    /// kernel is exactly the point vortex beyond some radius (singular, Rankine core); a Krasny
    /// blob is always summed directly (the FMM would replace its far field by point vortices).
    #[default]
    Auto,
    /// The direct sum on the given instruction set.
    Direct(Backend),
    /// The fast multipole method (singular kernel outside neighbouring cells, see [`fmm`]).
    Fmm(FmmParams),
}

/// The vortices with their images, and the same as SIMD-ready [`Sources`] (vortices with g_j,
/// images with -g_j), built once in [`VortexSet::new`]; the positions are read-only after that.
#[derive(Debug, Clone, Default)]
pub struct VortexSet {
    positions: Vec<Complex64>,
    circulations: Vec<f64>,
    images: Vec<Complex64>,
    sources: Sources,
    /// Circulation of a vortex at the origin: minus that of the vortices removed far away, m^2/s.
    pub central: f64,
    /// The instruction set of the one-target sums ([`VortexSet::conj_velocity`] and its
    /// derivative; `Auto` detects the CPU).
    pub backend: Backend,
}

/// 1/(2 pi i) = -i/(2 pi): the factor between the Cauchy sum and the conjugate velocity.
const FACTOR: Complex64 = Complex64::new(0.0, -1.0 / std::f64::consts::TAU);

impl VortexSet {
    /// Build the set and its images for a circle of radius `radius` (positions in m, circulations
    /// in m^2/s; the shorter length is used).
    pub fn new(mut positions: Vec<Complex64>, mut circulations: Vec<f64>, radius: f64) -> Self {
        let n = positions.len().min(circulations.len());
        positions.truncate(n);
        circulations.truncate(n);
        let r2 = radius * radius;
        let images: Vec<Complex64> = positions.iter().map(|z| r2 / z.conj()).collect();
        let mut sources = Sources::with_capacity(2 * n);
        for (z, &g) in positions.iter().zip(&circulations) {
            sources.push(*z, g);
        }
        for (z, &g) in images.iter().zip(&circulations) {
            sources.push(*z, -g);
        }
        Self {
            positions,
            circulations,
            images,
            sources,
            central: 0.0,
            backend: Backend::Auto,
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

    /// Positions z_j in the circle plane, m.
    pub fn positions(&self) -> &[Complex64] {
        &self.positions
    }

    /// Circulations Gamma_j, m^2/s (positive counter-clockwise).
    pub fn circulations(&self) -> &[f64] {
        &self.circulations
    }

    /// Image positions R^2 / conj(z_j), m.
    pub fn images(&self) -> &[Complex64] {
        &self.images
    }

    /// Vortices (g_j) and images (-g_j) as the sources of the Cauchy sum.
    pub fn sources(&self) -> &Sources {
        &self.sources
    }

    /// The induced conjugate velocity at `target`, skipping vortex `skip` (its own image is kept),
    /// with `kernel`. Without a skip this runs on
    /// the SIMD direct sum; with one, on [`VortexSet::conj_velocity_reference`].
    #[inline]
    pub fn conj_velocity(
        &self,
        target: Complex64,
        skip: Option<usize>,
        kernel: Kernel,
    ) -> Complex64 {
        if skip.is_some() {
            return self.conj_velocity_reference(target, skip, kernel);
        }
        (direct::sum_at(&self.sources, target, kernel, self.backend) + self.central_term(target))
            * FACTOR
    }

    /// [`VortexSet::conj_velocity`] without a skip at each of `targets`, into `out`: the same
    /// values, target by target, computed together on the direct sum (in parallel above
    /// [`direct::PARALLEL_WORK`] interactions; never the FMM, whose values differ).
    pub fn conj_velocities(&self, targets: &[Complex64], kernel: Kernel, out: &mut Vec<Complex64>) {
        direct::cauchy_sum(&self.sources, targets, kernel, self.backend, out);
        for (v, t) in out.iter_mut().zip(targets) {
            *v = (*v + self.central_term(*t)) * FACTOR;
        }
    }

    /// The plain complex loop of [`VortexSet::conj_velocity`]: the reference the fast paths are
    /// tested against.
    pub fn conj_velocity_reference(
        &self,
        target: Complex64,
        skip: Option<usize>,
        kernel: Kernel,
    ) -> Complex64 {
        let mut sum = Complex64::new(0.0, 0.0);
        for j in 0..self.positions.len() {
            let g = self.circulations[j];
            let di = target - self.images[j];
            let mut term = -di.conj() / kernel.denominator(di.norm_sqr());
            if skip != Some(j) {
                let d = target - self.positions[j];
                term += d.conj() / kernel.denominator(d.norm_sqr());
            }
            sum += term * g;
        }
        (sum + self.central_term(target)) * FACTOR
    }

    fn central_term(&self, target: Complex64) -> Complex64 {
        if self.central != 0.0 {
            Complex64::new(self.central, 0.0) / target
        } else {
            Complex64::new(0.0, 0.0)
        }
    }

    /// d/dz of the induced conjugate velocity at `target` (singular kernel), for surface gradients.
    pub fn conj_velocity_derivative(&self, target: Complex64) -> Complex64 {
        let central = if self.central != 0.0 {
            self.central / (target * target)
        } else {
            Complex64::new(0.0, 0.0)
        };
        -(direct::derivative_sum(&self.sources, target, self.backend) + central) * FACTOR
    }

    /// The plain complex loop of [`VortexSet::conj_velocity_derivative`] (the reference).
    pub fn conj_velocity_derivative_reference(&self, target: Complex64) -> Complex64 {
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
        sum * FACTOR
    }

    /// The induced conjugate velocity at every vortex (self term excluded), core radius squared
    /// `kernel`, written into `out` (resized to the vortex count), with [`Summation::Auto`].
    pub fn self_induced(&self, kernel: Kernel, out: &mut Vec<Complex64>) {
        self.at_points_with(self.positions(), kernel, Summation::Auto, out);
    }

    /// The induced conjugate velocity at each of `targets` (no skip), into `out`, with
    /// [`Summation::Auto`].
    pub fn at_points(&self, targets: &[Complex64], kernel: Kernel, out: &mut Vec<Complex64>) {
        self.at_points_with(targets, kernel, Summation::Auto, out);
    }

    /// The induced conjugate velocity at each of `targets`, into `out`, by `summation`. A vortex
    /// sitting exactly at a target is skipped (its image is kept): at its own position that is
    /// the self term.
    pub fn at_points_with(
        &self,
        targets: &[Complex64],
        kernel: Kernel,
        summation: Summation,
        out: &mut Vec<Complex64>,
    ) {
        let sources = &self.sources;
        let summation = match summation {
            // the FMM only where it reproduces the kernel to its tolerance (not a Krasny blob)
            Summation::Auto if self.len() >= FMM_CROSSOVER && kernel.exact_beyond().is_some() => {
                Summation::Fmm(FmmParams::default())
            }
            Summation::Auto => Summation::Direct(Backend::Auto),
            other => other,
        };
        match summation {
            Summation::Fmm(params) => fmm::cauchy_sum(sources, targets, kernel, &params, out),
            Summation::Direct(backend) => {
                direct::cauchy_sum(sources, targets, kernel, backend, out);
            }
            Summation::Auto => direct::cauchy_sum(sources, targets, kernel, Backend::Auto, out),
        }
        // the central vortex with the singular kernel
        for (v, t) in out.iter_mut().zip(targets) {
            *v = (*v + self.central_term(*t)) * FACTOR;
        }
    }
}
