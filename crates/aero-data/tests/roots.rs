//! The root scan: every root of known functions, and the scan from given samples equal to the
//! scan that samples itself.
#![allow(clippy::unwrap_used, clippy::expect_used, clippy::panic)]

use aero_data::roots::{RootScanParams, find_roots, find_roots_from_samples, scan_points};
use proptest::prelude::*;

type Never = std::convert::Infallible;

#[test]
fn the_roots_of_a_sine_are_found() {
    let f = |x: f64| -> Result<f64, Never> { Ok((3.0 * x).sin()) };
    let roots = find_roots(f, 0.1, 3.0, RootScanParams::default()).unwrap();
    let want: Vec<f64> = (1..=2)
        .map(|k| f64::from(k) * std::f64::consts::PI / 3.0)
        .collect();
    assert_eq!(roots.len(), want.len());
    for (r, w) in roots.iter().zip(&want) {
        assert!((r - w).abs() < 1e-11, "{r} against {w}");
    }
}

proptest! {
    /// Given the same sample values, the scan finds the same roots to the bit.
    #[test]
    fn given_samples_give_the_same_roots(a in 0.5..8.0f64, b in -1.0..1.0f64, c in -0.9..0.9f64) {
        let f = |x: f64| -> Result<f64, Never> { Ok((a * x + b).sin() + c) };
        let params = RootScanParams { samples: 97, ..RootScanParams::default() };
        let (lo, hi) = (-2.0, 3.0);
        let samples: Vec<f64> = scan_points(lo, hi, params).map(|x| f(x).unwrap()).collect();
        prop_assert_eq!(samples.len(), 98);
        let direct = find_roots(f, lo, hi, params).unwrap();
        let given = find_roots_from_samples(f, lo, hi, params, &samples).unwrap();
        prop_assert_eq!(direct, given);
    }
}

#[test]
fn the_wrong_number_of_samples_falls_back_to_sampling() {
    let f = |x: f64| -> Result<f64, Never> { Ok(x - 0.3) };
    let params = RootScanParams::default();
    let roots = find_roots_from_samples(f, 0.0, 1.0, params, &[1.0, 2.0]).unwrap();
    assert_eq!(roots.len(), 1);
    assert!((roots[0] - 0.3).abs() < 1e-12);
}
