//! Colour maps of one column over a regular grid of two others (the stability maps), with a
//! colour bar, the threshold contour drawn as a line along the cell edges where the value
//! crosses it, and a key for cells without a value (no rivulet equilibrium).
//!
//! Colours: Lambda on a diverging blue-white-red scale centred on 0, each side saturating at the
//! 95th percentile of its own magnitudes so a few large values do not wash out the structure near
//! the boundary (the colour bar shows both ends); delta and probabilities on a sequential
//! viridis-like scale over [0, 1]. Both are readable by the common colour-vision deficiencies
//! (blue-red diverging, viridis sequential).

use plotters::coord::Shift;
use plotters::prelude::*;

use super::axes::tick_label;
use super::{axis_label, drawing};

/// How a column is coloured and which level is contoured.
struct Scale {
    lo: f64,
    hi: f64,
    diverging: bool,
    contour: Option<f64>,
}

fn scale_for(z: &str, values: &[f64]) -> Scale {
    match z {
        "Lambda" => {
            // each side saturates at the 95th percentile of its own magnitudes
            let p95 = |mut m: Vec<f64>| {
                m.sort_by(f64::total_cmp);
                m.get((m.len() * 95 / 100).min(m.len().saturating_sub(1)))
                    .copied()
                    .filter(|v| *v > 0.0)
                    .unwrap_or(1.0)
            };
            let finite = values.iter().copied().filter(|v| v.is_finite());
            let negative = p95(finite.clone().filter(|v| *v < 0.0).map(f64::abs).collect());
            let positive = p95(finite.filter(|v| *v > 0.0).collect());
            Scale {
                lo: -negative,
                hi: positive,
                diverging: true,
                contour: Some(0.0),
            }
        }
        "delta" => Scale {
            lo: 0.0,
            hi: 1.0,
            diverging: false,
            contour: Some(0.9),
        },
        "P_unstable" | "P_equilibrium" => Scale {
            lo: 0.0,
            hi: 1.0,
            diverging: false,
            contour: Some(0.5),
        },
        _ => {
            let finite = values.iter().copied().filter(|v| v.is_finite());
            let (lo, hi) = finite.fold((f64::INFINITY, f64::NEG_INFINITY), |(a, b), v| {
                (a.min(v), b.max(v))
            });
            let (lo, hi) = if lo.is_finite() && hi > lo {
                (lo, hi)
            } else {
                (0.0, 1.0)
            };
            Scale {
                lo,
                hi,
                diverging: false,
                contour: None,
            }
        }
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

fn colour(scale: &Scale, v: f64) -> RGBColor {
    if !v.is_finite() {
        return NO_VALUE;
    }
    if scale.diverging {
        // blue (lo) - white (0) - red (hi), each side on its own scale
        let s = if v < 0.0 { v / -scale.lo } else { v / scale.hi }.clamp(-1.0, 1.0);
        let (blue, red) = ((33.0, 102.0, 172.0), (178.0, 24.0, 43.0));
        let (end, w) = if s < 0.0 { (blue, -s) } else { (red, s) };
        let mix = |e: f64| (255.0 + (e - 255.0) * w) as u8;
        return RGBColor(mix(end.0), mix(end.1), mix(end.2));
    }
    let t = ((v - scale.lo) / (scale.hi - scale.lo)).clamp(0.0, 1.0);
    let x = t * (VIRIDIS.len() - 1) as f64;
    let i = (x.floor() as usize).min(VIRIDIS.len() - 2);
    let f = x - i as f64;
    let (a, b) = (VIRIDIS[i], VIRIDIS[i + 1]);
    let lerp = |p: f64, q: f64| (p + (q - p) * f) as u8;
    RGBColor(lerp(a.0, b.0), lerp(a.1, b.1), lerp(a.2, b.2))
}

/// The colour of cells without a value (no rivulet equilibrium there).
const NO_VALUE: RGBColor = RGBColor(190, 190, 190);

/// Draw the map of `data` = [x, y, z] (one entry per grid cell) with its phi0 curve `overlay`.
pub(super) fn draw_map<DB: DrawingBackend>(
    root: &DrawingArea<DB, Shift>,
    names: (&str, &str, &str),
    data: &[Vec<f64>],
    overlay: Option<&[Vec<f64>]>,
    title: &str,
) -> Result<(), String>
where
    DB::ErrorType: 'static,
{
    let (x, y, z) = names;
    let unique = |v: &[f64]| {
        let mut u: Vec<f64> = v.iter().copied().filter(|a| a.is_finite()).collect();
        u.sort_by(f64::total_cmp);
        u.dedup();
        u
    };
    let (xs, ys) = (unique(&data[0]), unique(&data[1]));
    if xs.is_empty() || ys.is_empty() {
        return Err("no grid points".to_owned());
    }
    let step = |u: &[f64]| {
        if u.len() > 1 {
            (u[u.len() - 1] - u[0]) / (u.len() - 1) as f64
        } else {
            1.0
        }
    };
    let (dx, dy) = (step(&xs), step(&ys));
    let scale = scale_for(z, &data[2]);
    let (main, bar) = root.split_horizontally(root.dim_in_pixel().0 * 84 / 100);
    let mut chart = ChartBuilder::on(&main)
        .caption(title, ("sans-serif", 16))
        .margin(12)
        .x_label_area_size(40)
        .y_label_area_size(70)
        .build_cartesian_2d(
            xs[0] - dx / 2.0..xs[xs.len() - 1] + dx / 2.0,
            ys[0] - dy / 2.0..ys[ys.len() - 1] + dy / 2.0,
        )
        .map_err(drawing)?;
    // plain decimals on both axes (12, not 12.0), rounded far below the tick spacing
    let (x_span, y_span) = (xs[xs.len() - 1] - xs[0], ys[ys.len() - 1] - ys[0]);
    let x_tick = |v: &f64| tick_label(*v, x_span);
    let y_tick = |v: &f64| tick_label(*v, y_span);
    chart
        .configure_mesh()
        .x_desc(axis_label(x))
        .y_desc(axis_label(y))
        .x_label_formatter(&x_tick)
        .y_label_formatter(&y_tick)
        .label_style(("sans-serif", 14))
        .disable_mesh()
        .draw()
        .map_err(drawing)?;
    // the grid, indexed for the contour
    let index = |u: &[f64], v: f64| u.binary_search_by(|p| p.total_cmp(&v)).ok();
    let mut grid = vec![vec![f64::NAN; ys.len()]; xs.len()];
    for ((&cx, &cy), &v) in data[0].iter().zip(&data[1]).zip(&data[2]) {
        if let (Some(i), Some(j)) = (index(&xs, cx), index(&ys, cy)) {
            grid[i][j] = v;
        }
    }
    let cells = (0..xs.len()).flat_map(|i| (0..ys.len()).map(move |j| (i, j)));
    chart
        .draw_series(cells.map(|(i, j)| {
            let (cx, cy) = (xs[i], ys[j]);
            Rectangle::new(
                [
                    (cx - dx / 2.0, cy - dy / 2.0),
                    (cx + dx / 2.0, cy + dy / 2.0),
                ],
                colour(&scale, grid[i][j]).filled(),
            )
        }))
        .map_err(drawing)?;
    if let Some(level) = scale.contour {
        // cell edges between a value below the level and one at or above it
        let crosses =
            |a: f64, b: f64| a.is_finite() && b.is_finite() && ((a < level) != (b < level));
        let mut edges = Vec::new();
        for i in 0..xs.len() {
            for j in 0..ys.len() {
                let (cx, cy) = (xs[i], ys[j]);
                if i + 1 < xs.len() && crosses(grid[i][j], grid[i + 1][j]) {
                    let ex = cx + dx / 2.0;
                    edges.push(vec![(ex, cy - dy / 2.0), (ex, cy + dy / 2.0)]);
                }
                if j + 1 < ys.len() && crosses(grid[i][j], grid[i][j + 1]) {
                    let ey = cy + dy / 2.0;
                    edges.push(vec![(cx - dx / 2.0, ey), (cx + dx / 2.0, ey)]);
                }
            }
        }
        let style = BLACK.stroke_width(2);
        chart
            .draw_series(edges.into_iter().map(|e| PathElement::new(e, style)))
            .map_err(drawing)?
            .label(format!("{} = {level}", axis_label(z)))
            .legend(move |(x, y)| PathElement::new(vec![(x, y), (x + 20, y)], style));
    }
    if let Some(curve) = overlay {
        let line: Vec<(f64, f64)> = curve[0]
            .iter()
            .zip(&curve[1])
            .filter(|(a, b)| a.is_finite() && b.is_finite())
            .map(|(a, b)| (*a, *b))
            .collect();
        let style = RGBColor(255, 140, 0).stroke_width(3);
        chart
            .draw_series(super::solid_line(line, RGBColor(255, 140, 0), 3))
            .map_err(drawing)?
            .label("phi0(U) in use")
            .legend(move |(x, y)| PathElement::new(vec![(x, y), (x + 20, y)], style));
    }
    if data[2].iter().any(|v| !v.is_finite()) {
        chart
            .draw_series(std::iter::empty::<Rectangle<(f64, f64)>>())
            .map_err(drawing)?
            .label(if z.starts_with("upper_") {
                "no upper rivulet"
            } else {
                "no rivulet equilibrium"
            })
            .legend(|(x, y)| Rectangle::new([(x, y - 5), (x + 20, y + 5)], NO_VALUE.filled()));
    }
    super::legend(&mut chart)?;
    colour_bar(&bar, &scale, z)
}

/// A vertical colour bar with labelled ticks; values beyond the ends saturate. A diverging scale
/// gives each sign half the bar (its own range), so both sides can be read.
fn colour_bar<DB: DrawingBackend>(
    area: &DrawingArea<DB, Shift>,
    scale: &Scale,
    z: &str,
) -> Result<(), String>
where
    DB::ErrorType: 'static,
{
    // the bar's own coordinate s in [-1, 1] (diverging) or [0, 1], and the value at s
    let value = |s: f64| {
        if scale.diverging {
            if s < 0.0 { -s * scale.lo } else { s * scale.hi }
        } else {
            scale.lo + s * (scale.hi - scale.lo)
        }
    };
    let bottom = if scale.diverging { -1.0 } else { 0.0 };
    let mut chart = ChartBuilder::on(area)
        .margin_top(40)
        .margin_bottom(52)
        .margin_right(8)
        .y_label_area_size(62)
        .caption(axis_label(z), ("sans-serif", 14))
        .build_cartesian_2d(0.0..1.0, bottom..1.0)
        .map_err(drawing)?;
    let label = |s: &f64| format!("{:.2e}", value(*s));
    chart
        .configure_mesh()
        .disable_mesh()
        .disable_x_axis()
        .y_labels(5)
        .y_label_formatter(&label)
        .label_style(("sans-serif", 12))
        .draw()
        .map_err(drawing)?;
    let n = 100;
    let h = (1.0 - bottom) / f64::from(n);
    chart
        .draw_series((0..n).map(|k| {
            let s0 = bottom + h * f64::from(k);
            Rectangle::new(
                [(0.0, s0), (1.0, s0 + h)],
                colour(scale, value(s0 + h / 2.0)).filled(),
            )
        }))
        .map_err(drawing)?;
    Ok(())
}

#[cfg(test)]
mod tests {
    use super::{NO_VALUE, colour, scale_for};
    use plotters::style::RGBColor;

    #[test]
    fn the_stability_scale_is_centred_on_zero_with_a_side_per_sign() {
        let values = [-0.01, -0.002, 0.0, 0.5, 3.0, f64::NAN];
        let scale = scale_for("Lambda", &values);
        assert!(scale.lo < 0.0 && scale.hi > 0.0 && scale.diverging);
        assert_eq!(scale.contour, Some(0.0));
        assert_eq!(colour(&scale, 0.0), RGBColor(255, 255, 255));
        // the ends are the two hues, and each side saturates at its own end
        assert_eq!(colour(&scale, scale.lo), colour(&scale, 10.0 * scale.lo));
        assert_eq!(colour(&scale, scale.hi), colour(&scale, 10.0 * scale.hi));
        let (blue, red) = (colour(&scale, scale.lo), colour(&scale, scale.hi));
        assert!(blue.2 > blue.0 && red.0 > red.2);
        assert_eq!(colour(&scale, f64::NAN), NO_VALUE);
    }

    #[test]
    fn delta_is_contoured_at_the_rivulet_mode_threshold() {
        let scale = scale_for("delta", &[0.1, 0.95]);
        assert_eq!((scale.lo, scale.hi, scale.contour), (0.0, 1.0, Some(0.9)));
        assert!(!scale.diverging);
    }
}
