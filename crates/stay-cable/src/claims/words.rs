//! The verdicts' arithmetic and words: trends judged by their size, bands by their width, modes
//! by their character (the claims of Figs 5, 7-13 and 14).

use super::{MATERIAL_EFFECT, NARROW_BAND};
use crate::experiments::linear::RIVULET_MODE_CHARACTER;
use crate::text::signed;

/// A trend in R_c judged by its size: (agrees, words). The stable length must shrink by more
/// than [`MATERIAL_EFFECT`] of its value at R_c = 0.
pub(super) fn shrink_verdict(at_zero_radius: f64, at_largest_radius: f64) -> (bool, String) {
    let shrink = (at_zero_radius - at_largest_radius) / at_zero_radius;
    (
        at_zero_radius > 0.0 && shrink > MATERIAL_EFFECT,
        format!(
            "stable length {at_zero_radius:.3} m/s at R_c = 0, {at_largest_radius:.3} m/s at the largest R_c: {} by {:.1} % (material above {:.0} %)",
            if shrink > 0.0 { "shrinks" } else { "grows" },
            100.0 * shrink.abs(),
            100.0 * MATERIAL_EFFECT
        ),
    )
}

/// Claim 7: every cable-mode band is narrow and there are at most two of them, over the whole
/// range searched: (agrees, words).
pub(super) fn narrow_bands_verdict(
    count: usize,
    widest: Option<((f64, f64), f64)>,
    step: f64,
    (lo, hi): (f64, f64),
) -> (bool, String) {
    let searched = format!("{lo}-{hi} m/s at R_c = 0 in steps of {step:.4} m/s");
    match widest {
        Some(((a, b), width)) => (
            (1..=2).contains(&count) && width <= NARROW_BAND,
            format!(
                "{count} band(s) of Lambda > 0 with delta < 0.9 on {searched}; the widest {a:.4}-{b:.4} m/s, {width:.3} m/s wide (narrow up to {NARROW_BAND} m/s; the paper's two are 0.01 and 0.04 m/s)"
            ),
        ),
        None => (
            false,
            format!("no speed with Lambda > 0 and delta < 0.9 on {searched}"),
        ),
    }
}

/// Claim 13's second half: the cable's peak motion over 25-50 s is not materially above that over
/// 0-25 s (at most [`MATERIAL_EFFECT`] more): (agrees, words).
pub(super) fn cable_trend_verdict(first_half: f64, second_half: f64) -> (bool, String) {
    let change = (second_half - first_half) / first_half.max(f64::MIN_POSITIVE);
    (
        change <= MATERIAL_EFFECT,
        format!(
            "peak cable displacement {:.3} mm over 0-25 s, {:.3} mm over 25-50 s ({}{:.1} %; non-increasing up to +{:.0} %)",
            first_half * 1e3,
            second_half * 1e3,
            if change >= 0.0 { "+" } else { "-" },
            100.0 * change.abs(),
            100.0 * MATERIAL_EFFECT
        ),
    )
}

/// The growing mode in words: a cable mode or a rivulet mode (delta against 0.9), or none.
pub(super) fn mode_words(lambda: f64, delta: f64) -> &'static str {
    match (lambda > 0.0, delta > RIVULET_MODE_CHARACTER) {
        (false, _) => "no mode grows",
        (true, true) => "a rivulet mode grows",
        (true, false) => "a cable mode grows",
    }
}

/// Lambda and delta of the leading mode with those of the runner-up, so that a delta decided by
/// two nearly equal modes reads as such.
pub(super) fn growth_text(
    (lambda, delta): (f64, f64),
    (runner_lambda, runner_delta): (f64, f64),
) -> String {
    format!(
        "Lambda = {}, delta = {delta:.3}; runner-up mode Lambda = {}, delta = {runner_delta:.3} (gap {:.1} % of |Lambda|)",
        signed(lambda),
        signed(runner_lambda),
        100.0 * (lambda - runner_lambda) / lambda.abs().max(f64::MIN_POSITIVE)
    )
}
