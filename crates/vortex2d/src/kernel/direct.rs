//! The direct O(N M) Cauchy sum behind every velocity of the vortex model (eqs. 42-43, 45):
//!
//!   S(t) = sum_j g_j conj(t - z_j) / (|t - z_j|^2 + delta^2),
//!
//! which is sum_j g_j / (t - z_j) for delta = 0 (the singular kernel) and the Krasny blob of core
//! radius delta otherwise; or, with [`CoreModel::Rankine`], the denominator max(|t - z_j|^2,
//! delta^2) (solid-body rotation inside delta, exactly the point vortex outside it, so the fast
//! multipole method reproduces it to its tolerance). A term whose denominator is exactly zero is
//! dropped: that is the self term of a vortex evaluated at its own position, and a padding lane.
//!
//! Sources are held as a structure of arrays ([`Sources`]) so that the sum runs across sources in
//! SIMD lanes. [`Backend`] chooses the instruction set: AVX-512F (reciprocal plus two Newton steps,
//! no division), AVX2 + FMA, or a portable scalar loop written so the compiler can vectorise it;
//! [`Backend::Auto`] takes the best one the CPU has, detected at run time. [`reference_sum`] is
//! the straightforward complex-arithmetic loop the fast paths are tested against (1e-12).
//! Above [`PARALLEL_WORK`] interactions the targets are split across threads (rayon).

use num_complex::Complex64;
use rayon::prelude::*;
use serde::{Deserialize, Serialize};

pub use super::sources::{CoreModel, Kernel, SourceSlices, Sources};

/// Interactions (targets times sources) above which the targets are split across threads.
pub const PARALLEL_WORK: usize = 1 << 17;

/// Sources per cache block of the serial sum (2048 x 24 bytes: about the L1 data cache).
pub const SOURCE_BLOCK: usize = 2048;

/// Targets per parallel task.
const TARGET_CHUNK: usize = 32;

/// The instruction set the direct sum runs on.
#[derive(Debug, Clone, Copy, PartialEq, Eq, Default, Serialize, Deserialize)]
pub enum Backend {
    /// The best one this CPU has, detected at run time.
    #[default]
    Auto,
    /// The portable loop (any CPU).
    Scalar,
    /// AVX2 + FMA, four lanes (x86-64 only; falls back to `Scalar` elsewhere).
    Avx2,
    /// AVX-512F, eight lanes, division-free reciprocal (x86-64 only; falls back to the best
    /// available elsewhere).
    Avx512,
}

impl Backend {
    /// The backend [`Backend::Auto`] stands for on this CPU.
    pub fn detect() -> Self {
        #[cfg(target_arch = "x86_64")]
        {
            if super::simd::has_avx512() {
                return Self::Avx512;
            }
            if super::simd::has_avx2() {
                return Self::Avx2;
            }
        }
        Self::Scalar
    }

    /// True when this backend runs natively here (`Auto` and `Scalar` always do).
    pub fn is_available(self) -> bool {
        match self {
            Self::Auto | Self::Scalar => true,
            #[cfg(target_arch = "x86_64")]
            Self::Avx2 => super::simd::has_avx2(),
            #[cfg(target_arch = "x86_64")]
            Self::Avx512 => super::simd::has_avx512(),
            #[cfg(not(target_arch = "x86_64"))]
            Self::Avx2 | Self::Avx512 => false,
        }
    }

    /// A short name for reports ("avx512", "avx2", "scalar").
    pub fn name(self) -> &'static str {
        match self {
            Self::Auto => Self::detect().name(),
            Self::Scalar => "scalar",
            Self::Avx2 => "avx2",
            Self::Avx512 => "avx512",
        }
    }
}

/// The straightforward sum S(t) in complex arithmetic, one target: the reference.
pub fn reference_sum(sources: &Sources, target: Complex64, kernel: Kernel) -> Complex64 {
    let mut sum = Complex64::new(0.0, 0.0);
    for j in 0..sources.len() {
        let d = target - sources.position(j);
        let denominator = kernel.denominator(d.norm_sqr());
        if denominator > 0.0 {
            sum += d.conj() * (sources.strength(j) / denominator);
        }
    }
    sum
}

/// The portable loop: four independent lanes so the compiler can vectorise it. On the x86-64
/// baseline LLVM packs the differences, products and sums (SSE2 `subpd`, `mulpd`, `addpd`) but
/// keeps the division scalar (`divsd`; seen with objdump); its measured speed beside the SIMD
/// loops is in docs/vortex2d.md. It runs only where neither AVX2 nor AVX-512F is present, or when
/// asked for.
fn scalar_targets(
    src: SourceSlices<'_>,
    tx: &[f64],
    ty: &[f64],
    kernel: Kernel,
    out: &mut [[f64; 2]],
) {
    match kernel.model {
        CoreModel::Krasny => scalar_lanes::<false>(src, tx, ty, kernel.core2, out),
        CoreModel::Rankine => scalar_lanes::<true>(src, tx, ty, kernel.core2, out),
    }
}

/// The denominator of [`Kernel::denominator`] for a core model fixed at compile time.
#[inline(always)]
fn denominator<const RANKINE: bool>(r2: f64, core2: f64) -> f64 {
    if RANKINE { r2.max(core2) } else { r2 + core2 }
}

fn scalar_lanes<const RANKINE: bool>(
    src: SourceSlices<'_>,
    tx: &[f64],
    ty: &[f64],
    core2: f64,
    out: &mut [[f64; 2]],
) {
    let n = src.x.len().min(src.y.len()).min(src.g.len());
    let (xs, ys, gs) = (&src.x[..n], &src.y[..n], &src.g[..n]);
    let chunks = n / 4 * 4;
    for ((slot, &x), &y) in out.iter_mut().zip(tx).zip(ty) {
        let mut re = [0.0f64; 4];
        let mut im = [0.0f64; 4];
        for j in (0..chunks).step_by(4) {
            for k in 0..4 {
                let dx = x - xs[j + k];
                let dy = y - ys[j + k];
                let r2 = denominator::<RANKINE>(dx * dx + dy * dy, core2);
                // computed unconditionally (x / 0 is inf, masked next): no branch in the lanes
                let quotient = gs[j + k] / r2;
                let w = if r2 > 0.0 { quotient } else { 0.0 };
                re[k] += w * dx;
                im[k] += w * dy;
            }
        }
        for j in chunks..n {
            let dx = x - xs[j];
            let dy = y - ys[j];
            let r2 = denominator::<RANKINE>(dx * dx + dy * dy, core2);
            if r2 > 0.0 {
                let w = gs[j] / r2;
                re[0] += w * dx;
                im[0] += w * dy;
            }
        }
        slot[0] += (re[0] + re[1]) + (re[2] + re[3]);
        slot[1] -= (im[0] + im[1]) + (im[2] + im[3]);
    }
}

/// The derivative sum D(t) = sum_j g_j / (t - z_j)^2 (singular kernel) in complex arithmetic,
/// one target: the reference of [`derivative_sum`].
pub fn reference_derivative(sources: &Sources, target: Complex64) -> Complex64 {
    let mut sum = Complex64::new(0.0, 0.0);
    for j in 0..sources.len() {
        let d = target - sources.position(j);
        if d.norm_sqr() > 0.0 {
            sum += sources.strength(j) / (d * d);
        }
    }
    sum
}

/// D(t) at one target on `backend` (AVX-512F or AVX2 + FMA where asked for and present, else the
/// portable loop).
pub fn derivative_sum(sources: &Sources, target: Complex64, backend: Backend) -> Complex64 {
    let backend = if backend == Backend::Auto {
        Backend::detect()
    } else {
        backend
    };
    #[cfg(target_arch = "x86_64")]
    {
        let mut out = [[0.0; 2]];
        let (tx, ty) = ([target.re], [target.im]);
        if super::simd::derivative_simd(backend, sources.all(), &tx, &ty, &mut out).is_some() {
            return Complex64::new(out[0][0], out[0][1]);
        }
    }
    #[cfg(not(target_arch = "x86_64"))]
    let _ = backend;
    let (mut re, mut im) = (0.0, 0.0);
    for j in 0..sources.len() {
        let (dx, dy) = (target.re - sources.x[j], target.im - sources.y[j]);
        let r2 = dx * dx + dy * dy;
        if r2 > 0.0 {
            let w = sources.g[j] / (r2 * r2);
            re += w * (dx * dx - dy * dy);
            im -= w * 2.0 * dx * dy;
        }
    }
    Complex64::new(re, im)
}

/// S(t) at one target, singular or blob kernel, on `backend`, one thread.
pub fn sum_at(sources: &Sources, target: Complex64, kernel: Kernel, backend: Backend) -> Complex64 {
    let mut out = [[0.0; 2]];
    accumulate_serial(
        sources.all(),
        &[target.re],
        &[target.im],
        kernel,
        backend,
        &mut out,
    );
    Complex64::new(out[0][0], out[0][1])
}

/// Add S(t) for the targets (`tx`, `ty`) to `out` ([re, im] pairs), one thread, on `backend`.
/// The sources are taken in blocks of [`SOURCE_BLOCK`], each swept over all targets while it
/// sits in cache.
pub fn accumulate_serial(
    src: SourceSlices<'_>,
    tx: &[f64],
    ty: &[f64],
    kernel: Kernel,
    backend: Backend,
    out: &mut [[f64; 2]],
) {
    let backend = if backend == Backend::Auto {
        Backend::detect()
    } else {
        backend
    };
    let n = src.x.len().min(src.y.len()).min(src.g.len());
    for start in (0..n).step_by(SOURCE_BLOCK) {
        let end = (start + SOURCE_BLOCK).min(n);
        let block = SourceSlices {
            x: &src.x[start..end],
            y: &src.y[start..end],
            g: &src.g[start..end],
        };
        accumulate_block(block, tx, ty, kernel, backend, out);
    }
}

fn accumulate_block(
    src: SourceSlices<'_>,
    tx: &[f64],
    ty: &[f64],
    kernel: Kernel,
    backend: Backend,
    out: &mut [[f64; 2]],
) {
    #[cfg(target_arch = "x86_64")]
    {
        let done = match backend {
            Backend::Avx512 => super::simd::sum_avx512(src, tx, ty, kernel, out)
                .or_else(|| super::simd::sum_avx2(src, tx, ty, kernel, out)),
            Backend::Avx2 => super::simd::sum_avx2(src, tx, ty, kernel, out),
            Backend::Auto | Backend::Scalar => None,
        };
        if done.is_some() {
            return;
        }
    }
    #[cfg(not(target_arch = "x86_64"))]
    let _ = backend;
    scalar_targets(src, tx, ty, kernel, out);
}

/// S(t) at each target, into `out` (resized), on `backend`, in parallel above [`PARALLEL_WORK`].
pub fn cauchy_sum(
    sources: &Sources,
    targets: &[Complex64],
    kernel: Kernel,
    backend: Backend,
    out: &mut Vec<Complex64>,
) {
    let tx: Vec<f64> = targets.iter().map(|t| t.re).collect();
    let ty: Vec<f64> = targets.iter().map(|t| t.im).collect();
    let mut pairs = vec![[0.0; 2]; targets.len()];
    let src = sources.all();
    if targets.len() * sources.len() >= PARALLEL_WORK {
        pairs
            .par_chunks_mut(TARGET_CHUNK)
            .zip(tx.par_chunks(TARGET_CHUNK))
            .zip(ty.par_chunks(TARGET_CHUNK))
            .for_each(|((o, x), y)| accumulate_serial(src, x, y, kernel, backend, o));
    } else {
        accumulate_serial(src, &tx, &ty, kernel, backend, &mut pairs);
    }
    out.clear();
    out.extend(pairs.iter().map(|p| Complex64::new(p[0], p[1])));
}
