//! Deterministic point clouds shared by the kernel tests, the benchmarks and `cargo xtask bench`
//! (the reference problems of the summation paths):
//!
//! * [`uniform_square`]: N points uniform in the unit square, strengths uniform in [-1/2, 1/2];
//! * [`annulus_with_images`]: N vortices uniform in area in 1.2 R < |z| < 10 R and their N images
//!   R^2 / conj(z) with opposite strength (2N sources, the vortex positions as the N targets);
//!   the images crowd towards the centre, so the distribution is strongly non-uniform.
//!
//! A small linear congruential generator keeps them identical on every platform and needs no
//! dependency. [`max_relative_error`] is the error measure every comparison reports.

use num_complex::Complex64;

use super::sources::Sources;

/// A reproducible stream of uniform numbers in [0, 1) (Knuth's MMIX LCG, top 53 bits).
#[derive(Debug, Clone)]
pub struct Uniform(u64);

impl Uniform {
    /// A stream from `seed`.
    pub fn new(seed: u64) -> Self {
        Self(seed ^ 0x9e37_79b9_7f4a_7c15)
    }

    /// The next number in [0, 1).
    pub fn next_f64(&mut self) -> f64 {
        self.0 = self
            .0
            .wrapping_mul(6_364_136_223_846_793_005)
            .wrapping_add(1_442_695_040_888_963_407);
        (self.0 >> 11) as f64 / (1u64 << 53) as f64
    }
}

/// Sources and targets of one reference problem.
#[derive(Debug, Clone)]
pub struct Cloud {
    /// The sources.
    pub sources: Sources,
    /// The targets.
    pub targets: Vec<Complex64>,
}

/// N points uniform in the unit square with strengths in [-1/2, 1/2]; the targets are the sources.
pub fn uniform_square(n: usize, seed: u64) -> Cloud {
    let mut u = Uniform::new(seed);
    let mut sources = Sources::with_capacity(n);
    let mut targets = Vec::with_capacity(n);
    for _ in 0..n {
        let z = Complex64::new(u.next_f64(), u.next_f64());
        sources.push(z, u.next_f64() - 0.5);
        targets.push(z);
    }
    Cloud { sources, targets }
}

/// N vortices in 1.2 R < |z| < 10 R (uniform in area) with their images; R = `radius`.
pub fn annulus_with_images(n: usize, radius: f64, seed: u64) -> Cloud {
    let mut u = Uniform::new(seed);
    let (inner, outer) = (1.2 * radius, 10.0 * radius);
    let mut targets = Vec::with_capacity(n);
    let mut strengths = Vec::with_capacity(n);
    for _ in 0..n {
        let r = (inner * inner + (outer * outer - inner * inner) * u.next_f64()).sqrt();
        targets.push(Complex64::from_polar(
            r,
            std::f64::consts::TAU * u.next_f64(),
        ));
        strengths.push(u.next_f64() - 0.5);
    }
    let mut sources = Sources::with_capacity(2 * n);
    for (z, &g) in targets.iter().zip(&strengths) {
        sources.push(*z, g);
    }
    for (z, &g) in targets.iter().zip(&strengths) {
        sources.push(radius * radius / z.conj(), -g);
    }
    Cloud { sources, targets }
}

/// max_i |values_i - reference_i| / max_i |reference_i| (the absolute error when the reference is
/// all zero): the error measure of the kernel tests, benchmarks and comparisons.
pub fn max_relative_error(values: &[Complex64], reference: &[Complex64]) -> f64 {
    let scale = reference.iter().map(|v| v.norm()).fold(0.0, f64::max);
    let error = values
        .iter()
        .zip(reference)
        .map(|(a, b)| (a - b).norm())
        .fold(0.0, f64::max);
    if scale > 0.0 { error / scale } else { error }
}
