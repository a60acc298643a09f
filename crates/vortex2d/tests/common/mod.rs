//! Helpers shared by the statistical tests.
#![allow(clippy::panic, dead_code)]

use vortex2d::MeanEstimate;

/// The two-sided 99.9 % normal quantile.
pub const Z_999: f64 = 3.290_526_731;

/// Assert that two means agree at the 99.9 % level, |m_a - m_b| <= 3.29 sqrt(se_a^2 + se_b^2)
/// (batch-means standard errors).
pub fn agree(name: &str, a: &MeanEstimate, b: &MeanEstimate) {
    let bound = Z_999 * (a.std_error.powi(2) + b.std_error.powi(2)).sqrt();
    assert!(bound.is_finite() && bound > 0.0, "{name}: no interval");
    assert!(
        (a.mean - b.mean).abs() <= bound,
        "{name}: {} +- {} against {} +- {}",
        a.mean,
        a.std_error,
        b.mean,
        b.std_error
    );
}
