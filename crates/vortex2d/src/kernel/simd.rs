//! x86-64 SIMD implementations of the Cauchy sum of [`super::direct`]:
//!
//!   S(t) = sum_j g_j conj(t - z_j) / (|t - z_j|^2 + delta^2),
//!
//! with a term dropped where its denominator is zero (the self term of the singular kernel).
//!
//! * AVX-512F, eight sources a lane group: the reciprocal of the denominator from `vrcp14pd`
//!   (relative error below 2^-14) refined by two Newton steps, y <- y (2 - r y), to below 2^-53
//!   relative, so no division is issued;
//! * AVX2 + FMA, four sources a lane group, with a true division.
//!
//! The derivative sum D(t) = sum_j g_j / (t - z_j)^2 of the surface gradient (the separation
//! search) has both paths too.
//!
//! Architecture invariant: this is the only module of the workspace that may use `unsafe`, and
//! only for two things: calling a `#[target_feature]` function after the feature was detected at
//! run time, and unaligned loads from slices whose length was checked just before.
#![allow(unsafe_code)]

use std::arch::x86_64::{
    __m256d, __m512d, _CMP_GT_OQ, _mm256_add_pd, _mm256_and_pd, _mm256_cmp_pd, _mm256_div_pd,
    _mm256_fmadd_pd, _mm256_fnmadd_pd, _mm256_loadu_pd, _mm256_max_pd, _mm256_mul_pd,
    _mm256_set1_pd, _mm256_setzero_pd, _mm256_storeu_pd, _mm256_sub_pd, _mm512_add_pd,
    _mm512_cmp_pd_mask, _mm512_fmadd_pd, _mm512_fnmadd_pd, _mm512_loadu_pd, _mm512_mask_blend_pd,
    _mm512_maskz_loadu_pd, _mm512_maskz_mul_pd, _mm512_max_pd, _mm512_mul_pd, _mm512_rcp14_pd,
    _mm512_reduce_add_pd, _mm512_set1_pd, _mm512_setzero_pd, _mm512_sub_pd,
};

use super::direct::Backend;
use super::sources::{CoreModel, Kernel, SourceSlices};

/// True when the AVX-512F path can run on this CPU.
pub fn has_avx512() -> bool {
    std::arch::is_x86_feature_detected!("avx512f")
}

/// True when the AVX2 + FMA path can run on this CPU.
pub fn has_avx2() -> bool {
    std::arch::is_x86_feature_detected!("avx2") && std::arch::is_x86_feature_detected!("fma")
}

/// The sum at each target with AVX-512F, or `None` when the CPU lacks it.
pub fn sum_avx512(
    src: SourceSlices<'_>,
    tx: &[f64],
    ty: &[f64],
    kernel: Kernel,
    out: &mut [[f64; 2]],
) -> Option<()> {
    if !has_avx512() {
        return None;
    }
    // SAFETY: avx512f was detected on this CPU just above.
    unsafe {
        match kernel.model {
            CoreModel::Krasny => avx512_targets::<false>(src, tx, ty, kernel.core2, out),
            CoreModel::Rankine => avx512_targets::<true>(src, tx, ty, kernel.core2, out),
        }
    };
    Some(())
}

/// The sum at each target with AVX2 + FMA, or `None` when the CPU lacks them.
pub fn sum_avx2(
    src: SourceSlices<'_>,
    tx: &[f64],
    ty: &[f64],
    kernel: Kernel,
    out: &mut [[f64; 2]],
) -> Option<()> {
    if !has_avx2() {
        return None;
    }
    // SAFETY: avx2 and fma were detected on this CPU just above.
    unsafe {
        match kernel.model {
            CoreModel::Krasny => avx2_targets::<false>(src, tx, ty, kernel.core2, out),
            CoreModel::Rankine => avx2_targets::<true>(src, tx, ty, kernel.core2, out),
        }
    };
    Some(())
}

/// Eight lanes of x, y and g from index `j`.
///
/// # Safety
/// `j + 8` must not exceed the length of any of the three slices, and the CPU must have
/// AVX-512F.
#[target_feature(enable = "avx512f")]
#[inline]
unsafe fn load8(xs: &[f64], ys: &[f64], gs: &[f64], j: usize) -> [__m512d; 3] {
    // SAFETY: the caller keeps j + 8 within every slice.
    unsafe {
        [
            _mm512_loadu_pd(xs.as_ptr().add(j)),
            _mm512_loadu_pd(ys.as_ptr().add(j)),
            _mm512_loadu_pd(gs.as_ptr().add(j)),
        ]
    }
}

/// Four lanes of x, y and g from index `j`.
///
/// # Safety
/// `j + 4` must not exceed the length of any of the three slices, and the CPU must have AVX.
#[target_feature(enable = "avx2,fma")]
#[inline]
unsafe fn load4(xs: &[f64], ys: &[f64], gs: &[f64], j: usize) -> [__m256d; 3] {
    // SAFETY: the caller keeps j + 4 within every slice.
    unsafe {
        [
            _mm256_loadu_pd(xs.as_ptr().add(j)),
            _mm256_loadu_pd(ys.as_ptr().add(j)),
            _mm256_loadu_pd(gs.as_ptr().add(j)),
        ]
    }
}

#[target_feature(enable = "avx512f")]
fn avx512_targets<const RANKINE: bool>(
    src: SourceSlices<'_>,
    tx: &[f64],
    ty: &[f64],
    core2: f64,
    out: &mut [[f64; 2]],
) {
    for ((slot, &x), &y) in out.iter_mut().zip(tx).zip(ty) {
        let s = avx512_one::<RANKINE>(src, x, y, core2);
        slot[0] += s[0];
        slot[1] += s[1];
    }
}

/// One lane group of eight sources onto the target (`t`), accumulated into `acc`.
#[target_feature(enable = "avx512f")]
#[inline]
fn avx512_lanes<const RANKINE: bool>(
    t: [__m512d; 2],
    s: [__m512d; 3],
    core2: __m512d,
    acc: &mut [__m512d; 2],
) {
    let one = _mm512_set1_pd(1.0);
    let dx = _mm512_sub_pd(t[0], s[0]);
    let dy = _mm512_sub_pd(t[1], s[1]);
    // Krasny: |d|^2 + delta^2; Rankine: max(|d|^2, delta^2)
    let r2 = if RANKINE {
        _mm512_max_pd(_mm512_fmadd_pd(dy, dy, _mm512_mul_pd(dx, dx)), core2)
    } else {
        _mm512_fmadd_pd(dy, dy, _mm512_fmadd_pd(dx, dx, core2))
    };
    let nonzero = _mm512_cmp_pd_mask::<_CMP_GT_OQ>(r2, _mm512_setzero_pd());
    let mut inv = _mm512_rcp14_pd(r2);
    inv = _mm512_fmadd_pd(inv, _mm512_fnmadd_pd(r2, inv, one), inv);
    inv = _mm512_fmadd_pd(inv, _mm512_fnmadd_pd(r2, inv, one), inv);
    let w = _mm512_maskz_mul_pd(nonzero, s[2], inv);
    acc[0] = _mm512_fmadd_pd(w, dx, acc[0]);
    acc[1] = _mm512_fmadd_pd(w, dy, acc[1]);
}

#[target_feature(enable = "avx512f")]
fn avx512_one<const RANKINE: bool>(src: SourceSlices<'_>, x: f64, y: f64, core2: f64) -> [f64; 2] {
    let t = [_mm512_set1_pd(x), _mm512_set1_pd(y)];
    let c2 = _mm512_set1_pd(core2);
    let zero = _mm512_setzero_pd();
    let mut a = [zero, zero];
    let mut b = [zero, zero];
    let n = src.x.len().min(src.y.len()).min(src.g.len());
    let (xs, ys, gs) = (&src.x[..n], &src.y[..n], &src.g[..n]);
    let mut j = 0;
    while j + 16 <= n {
        // SAFETY: j + 16 <= n, the common length of the three slices, so both groups of eight
        // lanes lie inside them.
        let (s0, s1) = unsafe { (load8(xs, ys, gs, j), load8(xs, ys, gs, j + 8)) };
        avx512_lanes::<RANKINE>(t, s0, c2, &mut a);
        avx512_lanes::<RANKINE>(t, s1, c2, &mut b);
        j += 16;
    }
    while j < n {
        let left = (n - j).min(8);
        let mask: u8 = if left == 8 { 0xff } else { (1u8 << left) - 1 };
        // SAFETY: masked loads touch only the `left` lanes with j + left <= n; the other lanes
        // are zero and not read from memory (AVX-512 fault suppression).
        let s = unsafe {
            [
                _mm512_maskz_loadu_pd(mask, xs.as_ptr().add(j)),
                _mm512_maskz_loadu_pd(mask, ys.as_ptr().add(j)),
                _mm512_maskz_loadu_pd(mask, gs.as_ptr().add(j)),
            ]
        };
        // the empty lanes have g = 0 but may sit at the target: give them a unit denominator
        let s = [
            _mm512_mask_blend_pd(mask, t[0], s[0]),
            _mm512_mask_blend_pd(mask, _mm512_add_pd(t[1], _mm512_set1_pd(1.0)), s[1]),
            s[2],
        ];
        avx512_lanes::<RANKINE>(t, s, c2, &mut a);
        j += left;
    }
    let re = _mm512_reduce_add_pd(_mm512_add_pd(a[0], b[0]));
    let im = _mm512_reduce_add_pd(_mm512_add_pd(a[1], b[1]));
    // conj(t - z) = (dx, -dy)
    [re, -im]
}

#[target_feature(enable = "avx2,fma")]
fn avx2_targets<const RANKINE: bool>(
    src: SourceSlices<'_>,
    tx: &[f64],
    ty: &[f64],
    core2: f64,
    out: &mut [[f64; 2]],
) {
    for ((slot, &x), &y) in out.iter_mut().zip(tx).zip(ty) {
        let s = avx2_one::<RANKINE>(src, x, y, core2);
        slot[0] += s[0];
        slot[1] += s[1];
    }
}

#[target_feature(enable = "avx2,fma")]
#[inline]
fn avx2_lanes<const RANKINE: bool>(
    t: [__m256d; 2],
    s: [__m256d; 3],
    core2: __m256d,
    acc: &mut [__m256d; 2],
) {
    let dx = _mm256_sub_pd(t[0], s[0]);
    let dy = _mm256_sub_pd(t[1], s[1]);
    let r2 = if RANKINE {
        _mm256_max_pd(_mm256_fmadd_pd(dy, dy, _mm256_mul_pd(dx, dx)), core2)
    } else {
        _mm256_fmadd_pd(dy, dy, _mm256_fmadd_pd(dx, dx, core2))
    };
    let nonzero = _mm256_cmp_pd::<_CMP_GT_OQ>(r2, _mm256_setzero_pd());
    let w = _mm256_and_pd(nonzero, _mm256_div_pd(s[2], r2));
    acc[0] = _mm256_fmadd_pd(w, dx, acc[0]);
    acc[1] = _mm256_fmadd_pd(w, dy, acc[1]);
}

/// The real and imaginary sums of two accumulator pairs, their lanes added pairwise.
#[target_feature(enable = "avx2,fma")]
#[inline]
fn avx2_reduce(a: [__m256d; 2], b: [__m256d; 2]) -> [f64; 2] {
    let mut lanes = [[0.0; 4]; 2];
    // SAFETY: each store writes exactly four f64 into a [f64; 4].
    unsafe {
        _mm256_storeu_pd(lanes[0].as_mut_ptr(), _mm256_add_pd(a[0], b[0]));
        _mm256_storeu_pd(lanes[1].as_mut_ptr(), _mm256_add_pd(a[1], b[1]));
    }
    [
        (lanes[0][0] + lanes[0][1]) + (lanes[0][2] + lanes[0][3]),
        (lanes[1][0] + lanes[1][1]) + (lanes[1][2] + lanes[1][3]),
    ]
}

#[target_feature(enable = "avx2,fma")]
fn avx2_one<const RANKINE: bool>(src: SourceSlices<'_>, x: f64, y: f64, core2: f64) -> [f64; 2] {
    let t = [_mm256_set1_pd(x), _mm256_set1_pd(y)];
    let c2 = _mm256_set1_pd(core2);
    let zero = _mm256_setzero_pd();
    let mut a = [zero, zero];
    let mut b = [zero, zero];
    let n = src.x.len().min(src.y.len()).min(src.g.len());
    let (xs, ys, gs) = (&src.x[..n], &src.y[..n], &src.g[..n]);
    let mut j = 0;
    while j + 8 <= n {
        // SAFETY: j + 8 <= n, the common length of the three slices.
        let (s0, s1) = unsafe { (load4(xs, ys, gs, j), load4(xs, ys, gs, j + 4)) };
        avx2_lanes::<RANKINE>(t, s0, c2, &mut a);
        avx2_lanes::<RANKINE>(t, s1, c2, &mut b);
        j += 8;
    }
    let [mut re, mut im] = avx2_reduce(a, b);
    for k in j..n {
        let (dx, dy) = (x - xs[k], y - ys[k]);
        let r2 = if RANKINE {
            dx.mul_add(dx, dy * dy).max(core2)
        } else {
            dx.mul_add(dx, dy.mul_add(dy, core2))
        };
        if r2 > 0.0 {
            let w = gs[k] / r2;
            re += w * dx;
            im += w * dy;
        }
    }
    [re, -im]
}

/// The derivative sum D(t) = sum_j g_j conj(d)^2 / |d|^4 = sum_j g_j / d^2 (d = t - z_j, singular,
/// zero denominators dropped) at each target, added into `out`: with AVX-512F (eight sources a
/// lane group, the refined reciprocal) for [`Backend::Avx512`], with AVX2 + FMA (four a group, two
/// groups in flight, a true division) for [`Backend::Avx2`], or `None` when the CPU lacks the
/// backend's features (or for any other backend).
pub fn derivative_simd(
    backend: Backend,
    src: SourceSlices<'_>,
    tx: &[f64],
    ty: &[f64],
    out: &mut [[f64; 2]],
) -> Option<()> {
    match backend {
        // SAFETY: avx512f was detected on this CPU in the guard.
        Backend::Avx512 if has_avx512() => unsafe { avx512_derivative_targets(src, tx, ty, out) },
        // SAFETY: avx2 and fma were detected on this CPU in the guard.
        Backend::Avx2 if has_avx2() => unsafe { avx2_derivative_targets(src, tx, ty, out) },
        _ => return None,
    }
    Some(())
}

#[target_feature(enable = "avx512f")]
fn avx512_derivative_targets(src: SourceSlices<'_>, tx: &[f64], ty: &[f64], out: &mut [[f64; 2]]) {
    let one = _mm512_set1_pd(1.0);
    let n = src.x.len().min(src.y.len()).min(src.g.len());
    let (xs, ys, gs) = (&src.x[..n], &src.y[..n], &src.g[..n]);
    for ((slot, &x), &y) in out.iter_mut().zip(tx).zip(ty) {
        let t = [_mm512_set1_pd(x), _mm512_set1_pd(y)];
        let mut acc = [_mm512_setzero_pd(), _mm512_setzero_pd()];
        let mut j = 0;
        while j < n {
            let left = (n - j).min(8);
            let mask: u8 = if left == 8 { 0xff } else { (1u8 << left) - 1 };
            // SAFETY: masked loads touch only the `left` lanes with j + left <= n.
            let s = unsafe {
                [
                    _mm512_maskz_loadu_pd(mask, xs.as_ptr().add(j)),
                    _mm512_maskz_loadu_pd(mask, ys.as_ptr().add(j)),
                    _mm512_maskz_loadu_pd(mask, gs.as_ptr().add(j)),
                ]
            };
            let dx = _mm512_sub_pd(t[0], _mm512_mask_blend_pd(mask, t[0], s[0]));
            let dy = _mm512_sub_pd(
                t[1],
                _mm512_mask_blend_pd(mask, _mm512_add_pd(t[1], one), s[1]),
            );
            let r2 = _mm512_fmadd_pd(dy, dy, _mm512_mul_pd(dx, dx));
            let nonzero = _mm512_cmp_pd_mask::<_CMP_GT_OQ>(r2, _mm512_setzero_pd());
            let mut inv = _mm512_rcp14_pd(r2);
            inv = _mm512_fmadd_pd(inv, _mm512_fnmadd_pd(r2, inv, one), inv);
            inv = _mm512_fmadd_pd(inv, _mm512_fnmadd_pd(r2, inv, one), inv);
            let w = _mm512_maskz_mul_pd(nonzero, s[2], _mm512_mul_pd(inv, inv));
            // conj(d)^2 = (dx^2 - dy^2, -2 dx dy)
            let re = _mm512_fnmadd_pd(dy, dy, _mm512_mul_pd(dx, dx));
            let im = _mm512_mul_pd(_mm512_add_pd(dx, dx), dy);
            acc[0] = _mm512_fmadd_pd(w, re, acc[0]);
            acc[1] = _mm512_fmadd_pd(w, im, acc[1]);
            j += left;
        }
        slot[0] += _mm512_reduce_add_pd(acc[0]);
        slot[1] -= _mm512_reduce_add_pd(acc[1]);
    }
}

/// One lane group of four sources of the derivative sum onto the target `t`, into `acc`.
#[target_feature(enable = "avx2,fma")]
#[inline]
fn avx2_derivative_lanes(t: [__m256d; 2], s: [__m256d; 3], acc: &mut [__m256d; 2]) {
    let dx = _mm256_sub_pd(t[0], s[0]);
    let dy = _mm256_sub_pd(t[1], s[1]);
    let r2 = _mm256_fmadd_pd(dy, dy, _mm256_mul_pd(dx, dx));
    let nonzero = _mm256_cmp_pd::<_CMP_GT_OQ>(r2, _mm256_setzero_pd());
    let w = _mm256_and_pd(nonzero, _mm256_div_pd(s[2], _mm256_mul_pd(r2, r2)));
    // conj(d)^2 = (dx^2 - dy^2, -2 dx dy)
    let re = _mm256_fnmadd_pd(dy, dy, _mm256_mul_pd(dx, dx));
    let im = _mm256_mul_pd(_mm256_add_pd(dx, dx), dy);
    acc[0] = _mm256_fmadd_pd(w, re, acc[0]);
    acc[1] = _mm256_fmadd_pd(w, im, acc[1]);
}

#[target_feature(enable = "avx2,fma")]
fn avx2_derivative_targets(src: SourceSlices<'_>, tx: &[f64], ty: &[f64], out: &mut [[f64; 2]]) {
    let n = src.x.len().min(src.y.len()).min(src.g.len());
    let (xs, ys, gs) = (&src.x[..n], &src.y[..n], &src.g[..n]);
    for ((slot, &x), &y) in out.iter_mut().zip(tx).zip(ty) {
        let t = [_mm256_set1_pd(x), _mm256_set1_pd(y)];
        let zero = _mm256_setzero_pd();
        let (mut a, mut b) = ([zero, zero], [zero, zero]);
        let mut j = 0;
        while j + 8 <= n {
            // SAFETY: j + 8 <= n, the common length of the three slices.
            let (s0, s1) = unsafe { (load4(xs, ys, gs, j), load4(xs, ys, gs, j + 4)) };
            avx2_derivative_lanes(t, s0, &mut a);
            avx2_derivative_lanes(t, s1, &mut b);
            j += 8;
        }
        let [mut re, mut im] = avx2_reduce(a, b);
        for k in j..n {
            let (dx, dy) = (x - xs[k], y - ys[k]);
            let r2 = dx * dx + dy * dy;
            if r2 > 0.0 {
                let w = gs[k] / (r2 * r2);
                re += w * (dx * dx - dy * dy);
                im += w * 2.0 * dx * dy;
            }
        }
        slot[0] += re;
        slot[1] -= im;
    }
}
