//! The colour scales of the maps and their colour bar.
//!
//! Lambda is drawn on a logarithmic scale of each sign, blue (stable) - white (0) - red
//! (unstable): the position of a value v is sign(v) ln(1 + |v|/c) / ln(1 + M/c), with M its
//! sign's 95th percentile of magnitude (so a few large values do not wash out the structure near
//! the boundary) and c = M/1000 (three decades of each sign are coloured). Each sign has its own M because the two differ by orders of
//! magnitude on a stability map (the stable side's -0.009 against the unstable side's 4.8 on
//! `map_rc0mm`): on one scale for both, the stable region was drawn white. The bar's ends are
//! labelled with each sign's M, where its colour saturates, and its other ticks are the decades. delta and probabilities use a
//! sequential viridis-like scale over [0, 1]. Both are readable by the common colour-vision
//! deficiencies. The bar's ticks are plain decimals (decades on the logarithmic scale).

use plotters::coord::Shift;
use plotters::prelude::*;
use plotters::style::text_anchor::{HPos, Pos, VPos};

use super::axes::tick_label;
use super::{axis_label, drawing};

/// How a column is coloured.
#[derive(Clone, Copy, Debug, PartialEq)]
pub(super) enum Scale {
    /// Logarithmic in each sign over -`negative`..`positive`, linear within a thousandth of a
    /// sign's end near zero.
    SymLog {
        /// The magnitude where the negative side's colour saturates.
        negative: f64,
        /// Where the positive side's colour saturates.
        positive: f64,
    },
    /// `lo`..`hi` onto the sequential colours.
    Sequential {
        /// The first colour's value.
        lo: f64,
        /// The last colour's value.
        hi: f64,
    },
}

/// The 95th percentile of `magnitudes` (`None` without a positive one).
fn p95(mut magnitudes: Vec<f64>) -> Option<f64> {
    magnitudes.sort_by(f64::total_cmp);
    magnitudes
        .get((magnitudes.len() * 95 / 100).min(magnitudes.len().saturating_sub(1)))
        .copied()
        .filter(|v| *v > 0.0)
}

/// The scale of column `z` with these values.
pub(super) fn scale_for(z: &str, values: &[f64]) -> Scale {
    let finite = values.iter().copied().filter(|v| v.is_finite());
    match z {
        "Lambda" => {
            let negative = p95(finite.clone().filter(|v| *v < 0.0).map(f64::abs).collect());
            let positive = p95(finite.filter(|v| *v > 0.0).collect());
            // a sign without values takes the other's end (1 without either)
            let (negative, positive) = match (negative, positive) {
                (Some(n), Some(p)) => (n, p),
                (Some(n), None) => (n, n),
                (None, Some(p)) => (p, p),
                (None, None) => (1.0, 1.0),
            };
            Scale::SymLog { negative, positive }
        }
        "delta" | "P_unstable" | "P_unstable_where_equilibrium" | "P_equilibrium" => {
            Scale::Sequential { lo: 0.0, hi: 1.0 }
        }
        _ => {
            let (lo, hi) = finite.fold((f64::INFINITY, f64::NEG_INFINITY), |(a, b), v| {
                (a.min(v), b.max(v))
            });
            if lo.is_finite() && hi > lo {
                Scale::Sequential { lo, hi }
            } else {
                Scale::Sequential { lo: 0.0, hi: 1.0 }
            }
        }
    }
}

impl Scale {
    /// The position of `v` on the bar: -1..1 (symmetric) or 0..1, saturating at the ends.
    pub(super) fn position(&self, v: f64) -> f64 {
        match *self {
            Self::SymLog { .. } => {
                let max = self.side(v);
                let s = (1.0 + v.abs() / (max / DECADES)).ln() / (1.0 + DECADES).ln();
                (v.signum() * s).clamp(-1.0, 1.0)
            }
            Self::Sequential { lo, hi } => ((v - lo) / (hi - lo)).clamp(0.0, 1.0),
        }
    }

    /// The value at position `s` (the inverse of [`Self::position`] within the bar).
    fn value(&self, s: f64) -> f64 {
        match *self {
            Self::SymLog { .. } => {
                let max = self.side(s);
                let magnitude = max / DECADES * ((1.0 + DECADES).powf(s.abs()) - 1.0);
                s.signum() * magnitude
            }
            Self::Sequential { lo, hi } => lo + s * (hi - lo),
        }
    }

    /// The bar's ends where they saturate a sign (the logarithmic scale's -M and +M).
    pub(super) fn ends(&self) -> Option<(f64, f64)> {
        match *self {
            Self::SymLog { negative, positive } => Some((-negative, positive)),
            Self::Sequential { .. } => None,
        }
    }

    /// The saturating magnitude of the side of the logarithmic scale that `v` (or a position)
    /// lies on (1 on a sequential scale, which has no sides).
    fn side(&self, v: f64) -> f64 {
        match *self {
            Self::SymLog { negative, .. } if v < 0.0 => negative,
            Self::SymLog { positive, .. } => positive,
            Self::Sequential { .. } => 1.0,
        }
    }

    /// The bar's lowest position.
    fn bottom(&self) -> f64 {
        match self {
            Self::SymLog { .. } => -1.0,
            Self::Sequential { .. } => 0.0,
        }
    }

    /// The labelled values: zero and the decades of each sign (logarithmic), or the multiples of
    /// a round step.
    pub(super) fn ticks(&self) -> Vec<f64> {
        match *self {
            Self::SymLog { negative, positive } => {
                // the decades inside the bar, less those too near an end to label beside it
                let decades = |max: f64| {
                    let first = (max / DECADES).log10().ceil() as i32;
                    (first..=max.log10().floor() as i32)
                        .map(|k| 10f64.powi(k))
                        .filter(move |d| (max / d).log10() > 0.15)
                };
                let mut ticks: Vec<f64> = decades(negative).rev().map(|d| -d).collect();
                ticks.push(0.0);
                ticks.extend(decades(positive));
                ticks
            }
            Self::Sequential { lo, hi } => {
                // the multiples of a round step (1, 2, 2.5 or 5 x 10^k, the smallest at least a
                // quarter of the span) inside the range: 0, 0.25, ..., 1 for delta, 60, 80, 100
                // for 45-110 degrees
                let quarter = (hi - lo) / 4.0;
                let decade = 10f64.powi(quarter.log10().floor() as i32);
                let step = [1.0, 2.0, 2.5, 5.0, 10.0]
                    .iter()
                    .map(|m| m * decade)
                    .find(|s| *s >= quarter * (1.0 - 1e-9))
                    .unwrap_or(10.0 * decade);
                let first = (lo / step - 1e-9).ceil() as i64;
                let last = (hi / step + 1e-9).floor() as i64;
                (first..=last).map(|k| k as f64 * step).collect()
            }
        }
    }

    /// The colour of `v` (grey without a value).
    pub(super) fn colour(&self, v: f64) -> RGBColor {
        if !v.is_finite() {
            return NO_VALUE;
        }
        let s = self.position(v);
        if let Self::SymLog { .. } = self {
            let (blue, red) = ((33.0, 102.0, 172.0), (178.0, 24.0, 43.0));
            let (end, w) = if s < 0.0 { (blue, -s) } else { (red, s) };
            let mix = |e: f64| (255.0 + (e - 255.0) * w) as u8;
            return RGBColor(mix(end.0), mix(end.1), mix(end.2));
        }
        let x = s * (VIRIDIS.len() - 1) as f64;
        let i = (x.floor() as usize).min(VIRIDIS.len() - 2);
        let f = x - i as f64;
        let (a, b) = (VIRIDIS[i], VIRIDIS[i + 1]);
        let lerp = |p: f64, q: f64| (p + (q - p) * f) as u8;
        RGBColor(lerp(a.0, b.0), lerp(a.1, b.1), lerp(a.2, b.2))
    }
}

/// Viridis anchors (matplotlib's, every quarter).
const VIRIDIS: [(f64, f64, f64); 5] = [
    (68.0, 1.0, 84.0),
    (59.0, 82.0, 139.0),
    (33.0, 145.0, 140.0),
    (94.0, 201.0, 98.0),
    (253.0, 231.0, 37.0),
];

/// The ratio of a logarithmic side's end to its linear width near zero.
const DECADES: f64 = 1000.0;

/// `v` to two significant digits in plain decimals (a bar's end: -0.0088, 4.8).
fn two_digits(v: f64) -> String {
    let decimals = (1 - v.abs().log10().floor() as i32).max(0) as usize;
    format!("{v:.decimals$}")
}

/// The colour of cells without a value (no rivulet equilibrium there).
pub(super) const NO_VALUE: RGBColor = RGBColor(190, 190, 190);

/// A vertical colour bar of `scale` titled with `z`, its ticks labelled in plain decimals;
/// values beyond the ends saturate.
pub(super) fn colour_bar<DB: DrawingBackend>(
    area: &DrawingArea<DB, Shift>,
    scale: &Scale,
    z: &str,
) -> Result<(), String>
where
    DB::ErrorType: 'static,
{
    let bottom = scale.bottom();
    // the bar over x in 0..1, its tick labels to the right of it
    let mut chart = ChartBuilder::on(area)
        .margin_top(40)
        .margin_bottom(52)
        .margin_right(4)
        .caption(axis_label(z), ("sans-serif", 14))
        .build_cartesian_2d(0.0..2.6, bottom..1.0)
        .map_err(drawing)?;
    let n = 200;
    let h = (1.0 - bottom) / f64::from(n);
    chart
        .draw_series((0..n).map(|k| {
            let s0 = bottom + h * f64::from(k);
            Rectangle::new(
                [(0.0, s0), (1.0, s0 + h)],
                scale.colour(scale.value(s0 + h / 2.0)).filled(),
            )
        }))
        .map_err(drawing)?;
    let ticks = scale.ticks();
    let span = ticks
        .iter()
        .fold(0.0f64, |m, v| m.max(v.abs()))
        .max(f64::MIN_POSITIVE);
    let font =
        TextStyle::from(("sans-serif", 12).into_font()).pos(Pos::new(HPos::Left, VPos::Center));
    chart
        .draw_series(ticks.iter().map(|&v| {
            let s = scale.position(v);
            PathElement::new(vec![(1.0, s), (1.25, s)], BLACK.stroke_width(1))
        }))
        .map_err(drawing)?;
    chart
        .draw_series(ticks.iter().map(|&v| {
            let s = scale.position(v);
            Text::new(tick_label(v, span), (1.35, s), font.clone())
        }))
        .map_err(drawing)?;
    // each saturating end labelled with its value, where the last colour begins
    if let Some((lo, hi)) = scale.ends() {
        let ends = [(lo, -1.0), (hi, 1.0)];
        chart
            .draw_series(ends.iter().map(|&(_, s)| {
                // an axis tick's black pixel line, as the checks of the plots know ticks
                PathElement::new(vec![(1.0, s), (1.25, s)], BLACK.stroke_width(1))
            }))
            .map_err(drawing)?;
        chart
            .draw_series(
                ends.iter()
                    .map(|&(v, s)| Text::new(two_digits(v), (1.35, s), font.clone())),
            )
            .map_err(drawing)?;
    }
    Ok(())
}

#[cfg(test)]
mod tests {
    use super::{NO_VALUE, Scale, scale_for};
    use plotters::style::RGBColor;

    #[test]
    fn lambda_has_a_logarithmic_scale_of_each_sign() {
        let values = [-0.0058, -0.002, 0.0, 0.01, 0.042, 4.2, f64::NAN];
        let scale = scale_for("Lambda", &values);
        assert_eq!(
            scale,
            Scale::SymLog {
                negative: 0.0058,
                positive: 4.2
            }
        );
        assert_eq!(scale.colour(0.0), RGBColor(255, 255, 255));
        // each side inverts, and a side's value of a hundredth of its end sits at ln 2 / ln 101
        for v in [1e-4, 3e-3, -1e-4, -3e-3, 0.02, 2.0] {
            assert!((scale.value(scale.position(v)) - v).abs() < 1e-12 * v.abs().max(1.0));
        }
        let at_thousandth = 2f64.ln() / 1001f64.ln();
        assert!((scale.position(-0.0000058) + at_thousandth).abs() < 1e-12);
        assert!((scale.position(0.0042) - at_thousandth).abs() < 1e-12);
        // the small stable side is well coloured beside a large unstable one: -0.002 lies beyond
        // four fifths of its half of the bar, and a small unstable 0.07 beyond a third of its own
        assert!(scale.position(-0.002) < -0.8);
        assert!(scale.position(0.07) > 0.33);
        assert_eq!(scale.ends(), Some((-0.0058, 4.2)));
        // saturation at both ends, and the ends are the two hues
        assert_eq!(scale.colour(4.2), scale.colour(100.0));
        let (blue, red) = (scale.colour(-0.0058), scale.colour(4.2));
        assert!(blue.2 > blue.0 && red.0 > red.2);
        assert_eq!(scale.colour(f64::NAN), NO_VALUE);
        // decade ticks on both sides of zero, in plain decimals, each side its own decades (none
        // too near an end to label: -0.0058 is 0.24 decades from -0.001)
        assert_eq!(
            scale.ticks(),
            vec![-0.001, -0.0001, -0.00001, 0.0, 0.01, 0.1, 1.0]
        );
        assert_eq!(super::two_digits(-0.0087642), "-0.0088");
        assert_eq!(super::two_digits(4.75007), "4.8");
        assert_eq!(super::two_digits(42.0), "42");
        // one sign only: the other side mirrors it
        assert_eq!(
            scale_for("Lambda", &[0.5, 0.2]),
            Scale::SymLog {
                negative: 0.5,
                positive: 0.5
            }
        );
    }

    #[test]
    fn delta_and_probabilities_are_sequential_over_the_unit_interval() {
        let scale = scale_for("delta", &[0.1, 0.95]);
        assert_eq!(scale, Scale::Sequential { lo: 0.0, hi: 1.0 });
        assert_eq!(scale.ticks(), vec![0.0, 0.25, 0.5, 0.75, 1.0]);
    }

    #[test]
    fn other_sequential_scales_tick_at_round_values() {
        let scale = scale_for("zeta_minus_deg", &[45.0, 110.0]);
        assert_eq!(scale.ticks(), vec![60.0, 80.0, 100.0]);
        let scale = scale_for("upper_mass_kg_per_m", &[0.0012, 0.0093]);
        // a quarter of the span is 0.002025, so the step is 0.0025
        let ticks = scale.ticks();
        assert_eq!(ticks.len(), 3, "{ticks:?}");
        assert!((ticks[0] - 0.0025).abs() < 1e-12 && (ticks[2] - 0.0075).abs() < 1e-12);
    }
}
