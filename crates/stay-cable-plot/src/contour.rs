//! Contour lines of a gridded field by marching squares, and the levels of a contour figure.
//!
//! The field is known at the nodes (xs[i], ys[j]); in each grid cell whose four corners have
//! values, the line z = level crosses an edge where its two corners lie on opposite sides of the
//! level, at the linearly interpolated point. A cell crossed on all four edges (a saddle) is
//! resolved by the mean of its corners. Cells with a missing corner (no rivulet equilibrium) draw
//! nothing, so a line ends where the data end.

/// A line segment in data coordinates.
pub(super) type Segment = [(f64, f64); 2];

/// The segments of z = `level` over the grid `z[i][j]` at (`xs[i]`, `ys[j]`).
pub(super) fn iso_segments(xs: &[f64], ys: &[f64], z: &[Vec<f64>], level: f64) -> Vec<Segment> {
    let mut segments = Vec::new();
    for i in 0..xs.len().saturating_sub(1) {
        for j in 0..ys.len().saturating_sub(1) {
            // corners counter-clockwise from the lower left
            let corners = [
                (xs[i], ys[j], z[i][j]),
                (xs[i + 1], ys[j], z[i + 1][j]),
                (xs[i + 1], ys[j + 1], z[i + 1][j + 1]),
                (xs[i], ys[j + 1], z[i][j + 1]),
            ];
            if corners.iter().any(|c| !c.2.is_finite()) {
                continue;
            }
            let above = corners.map(|c| c.2 >= level);
            // the crossing on edge k (from corner k to corner k + 1), if it is crossed
            let crossing = |k: usize| {
                let (a, b) = (corners[k], corners[(k + 1) % 4]);
                (above[k] != above[(k + 1) % 4]).then(|| {
                    let t = (level - a.2) / (b.2 - a.2);
                    (a.0 + t * (b.0 - a.0), a.1 + t * (b.1 - a.1))
                })
            };
            let crossed: Vec<(usize, (f64, f64))> =
                (0..4).filter_map(|k| crossing(k).map(|p| (k, p))).collect();
            match crossed.as_slice() {
                [(_, p), (_, q)] => segments.push([*p, *q]),
                [a, b, c, d] => {
                    // a saddle: the mean decides which corners the level joins
                    let mean = corners.iter().map(|c| c.2).sum::<f64>() / 4.0;
                    if (mean >= level) == above[0] {
                        // corner 0's side is connected through the middle: cut off corners 1, 3
                        segments.push([a.1, b.1]);
                        segments.push([c.1, d.1]);
                    } else {
                        segments.push([d.1, a.1]);
                        segments.push([b.1, c.1]);
                    }
                }
                _ => {}
            }
        }
    }
    segments
}

/// The segments joined into polylines where they share an end point (within `tolerance` in each
/// coordinate): a closed contour comes back to its first point. Adjacent cells compute a shared
/// crossing from opposite corners, so their end points agree only to rounding.
pub(super) fn chain(segments: &[Segment], tolerance: f64) -> Vec<Vec<(f64, f64)>> {
    use std::collections::HashMap;
    let key = |p: (f64, f64)| {
        (
            (p.0 / tolerance).round() as i64,
            (p.1 / tolerance).round() as i64,
        )
    };
    // every end point's segments; a point near a bucket's edge is looked up in the neighbours too
    let mut at: HashMap<(i64, i64), Vec<usize>> = HashMap::new();
    for (k, s) in segments.iter().enumerate() {
        for p in s {
            at.entry(key(*p)).or_default().push(k);
        }
    }
    let near = |p: (f64, f64), used: &[bool]| -> Option<(usize, usize)> {
        let (i, j) = key(p);
        for di in -1..=1 {
            for dj in -1..=1 {
                for &k in at.get(&(i + di, j + dj)).into_iter().flatten() {
                    if used[k] {
                        continue;
                    }
                    for (end, q) in segments[k].iter().enumerate() {
                        if (q.0 - p.0).abs() <= tolerance && (q.1 - p.1).abs() <= tolerance {
                            return Some((k, end));
                        }
                    }
                }
            }
        }
        None
    };
    let mut used = vec![false; segments.len()];
    let mut lines = Vec::new();
    for start in 0..segments.len() {
        if used[start] {
            continue;
        }
        used[start] = true;
        let mut line = std::collections::VecDeque::from(segments[start].to_vec());
        // extend forwards from the last point, then backwards from the first
        for forwards in [true, false] {
            loop {
                let end = if forwards { line.back() } else { line.front() };
                let Some(&p) = end else { break };
                let Some((k, e)) = near(p, &used) else { break };
                used[k] = true;
                let other = segments[k][1 - e];
                if forwards {
                    line.push_back(other);
                } else {
                    line.push_front(other);
                }
            }
        }
        lines.push(line.into_iter().collect());
    }
    lines
}

/// Contour levels for a field with values in `lo..hi`: zero where the field changes sign, and on
/// each side the values 1, 2, 5 x 10^k between a twentieth of that side's largest magnitude and
/// the magnitude itself, at most `per_side` of them (the largest kept).
pub(super) fn signed_levels(lo: f64, hi: f64, per_side: usize) -> Vec<f64> {
    let side = |max: f64| -> Vec<f64> {
        if !(max.is_finite() && max > 0.0) {
            return Vec::new();
        }
        let top = max.log10().floor() as i32;
        let mut levels: Vec<f64> = (top - 2..=top)
            .flat_map(|k| [1.0, 2.0, 5.0].map(|m| m * 10f64.powi(k)))
            .filter(|v| *v <= max && *v >= max / 20.0)
            .collect();
        let skip = levels.len().saturating_sub(per_side);
        levels.drain(..skip);
        levels
    };
    let mut levels: Vec<f64> = side(-lo).into_iter().rev().map(|v| -v).collect();
    if lo < 0.0 && hi > 0.0 {
        levels.push(0.0);
    }
    levels.extend(side(hi));
    levels
}

#[cfg(test)]
mod tests {
    use super::{iso_segments, signed_levels};

    fn grid(n: usize, f: impl Fn(f64, f64) -> f64) -> (Vec<f64>, Vec<f64>, Vec<Vec<f64>>) {
        let axis: Vec<f64> = (0..n)
            .map(|k| -1.0 + 2.0 * k as f64 / (n - 1) as f64)
            .collect();
        let z = axis
            .iter()
            .map(|&x| axis.iter().map(|&y| f(x, y)).collect())
            .collect();
        (axis.clone(), axis, z)
    }

    #[test]
    fn a_circle_is_traced_on_its_radius_and_closes() {
        let (xs, ys, z) = grid(41, |x, y| x * x + y * y);
        // a level no node holds exactly (the nodes hold multiples of 0.0025)
        let (level, radius) = (0.2637, 0.2637f64.sqrt());
        let segments = iso_segments(&xs, &ys, &z, level);
        assert!(!segments.is_empty());
        // every end point lies near the circle (linear interpolation of r^2 between nodes 0.05
        // apart)
        for p in segments.iter().flatten() {
            let r = (p.0 * p.0 + p.1 * p.1).sqrt();
            assert!((r - radius).abs() < 2e-3, "{p:?} at r = {r}");
        }
        // closed: every end point is shared by exactly two segments
        let ends: Vec<(f64, f64)> = segments.iter().flatten().copied().collect();
        for p in &ends {
            let shared = ends
                .iter()
                .filter(|q| (q.0 - p.0).abs() < 1e-12 && (q.1 - p.1).abs() < 1e-12)
                .count();
            assert_eq!(shared, 2, "{p:?}");
        }
        // joined, it is one closed line
        let lines = super::chain(&segments, 1e-9);
        assert_eq!(lines.len(), 1);
        let (first, last) = (lines[0][0], lines[0][lines[0].len() - 1]);
        assert!((first.0 - last.0).abs() < 1e-9 && (first.1 - last.1).abs() < 1e-9);
        assert_eq!(lines[0].len(), segments.len() + 1);
        // its length is the circumference to the grid's accuracy
        let length: f64 = segments
            .iter()
            .map(|[a, b]| ((a.0 - b.0).powi(2) + (a.1 - b.1).powi(2)).sqrt())
            .sum();
        let circumference = 2.0 * std::f64::consts::PI * radius;
        assert!((length - circumference).abs() < 5e-3, "{length}");
    }

    #[test]
    fn a_line_is_exact_and_missing_cells_draw_nothing() {
        let (xs, ys, mut z) = grid(11, |x, _| x);
        let segments = iso_segments(&xs, &ys, &z, 0.1);
        assert_eq!(segments.len(), 10);
        assert!(segments.iter().flatten().all(|p| (p.0 - 0.1).abs() < 1e-12));
        for row in &mut z {
            row[5] = f64::NAN;
        }
        // the two cell rows touching the missing nodes are gone
        assert_eq!(iso_segments(&xs, &ys, &z, 0.1).len(), 8);
    }

    #[test]
    fn levels_are_round_and_include_zero_between_signs() {
        let levels = signed_levels(-0.0058, 0.042, 3);
        let expected = [-0.005, -0.002, -0.001, 0.0, 0.005, 0.01, 0.02];
        assert_eq!(levels.len(), expected.len(), "{levels:?}");
        for (l, e) in levels.iter().zip(expected) {
            assert!((l - e).abs() < 1e-15, "{levels:?}");
        }
        // one sign only: no zero level
        assert!(signed_levels(0.1, 0.9, 3).iter().all(|v| *v > 0.0));
    }
}
