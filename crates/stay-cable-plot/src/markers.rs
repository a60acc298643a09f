//! How the series of a grouped line plot tell apart: each group its marker (circle, triangle,
//! square, cross) and its dash pattern (solid, dotted, dashed, long-dashed), in the plot and in
//! its key's swatch.

use plotters::prelude::*;

use super::drawing;

/// The marker of a group's points.
#[derive(Clone, Copy, Debug, PartialEq, Eq)]
pub(super) enum Marker {
    Circle,
    Triangle,
    Square,
    Cross,
}

impl Marker {
    /// The marker of group `gi` of a few: circle, triangle, square, cross, in turn.
    pub(super) fn of(gi: usize) -> Self {
        [Self::Circle, Self::Triangle, Self::Square, Self::Cross][gi % 4]
    }

    /// The marker's outline at the start of a 24-pixel key swatch (pixels from its start; one
    /// polygon type for every marker, so that a key's swatches share one type), clear of the
    /// dash pattern's first gap, which tells the patterns apart.
    pub(super) fn outline(self) -> Vec<(i32, i32)> {
        match self {
            Self::Circle => octagon((4, 0), 4.0),
            Self::Triangle => vec![(4, -5), (9, 4), (-1, 4)],
            Self::Square => vec![(1, -3), (7, -3), (7, 3), (1, 3)],
            Self::Cross => vec![
                (3, -4),
                (5, -4),
                (5, -1),
                (8, -1),
                (8, 1),
                (5, 1),
                (5, 4),
                (3, 4),
                (3, 1),
                (0, 1),
                (0, -1),
                (3, -1),
            ],
        }
    }
}

/// A regular octagon of `radius` pixels about `centre`: a dot drawn as a polygon (the checks of
/// the plots read circle elements as data points).
pub(super) fn octagon(centre: (i32, i32), radius: f64) -> Vec<(i32, i32)> {
    (0..8)
        .map(|k| {
            let a = f64::from(k) * std::f64::consts::FRAC_PI_4;
            (
                centre.0 + (radius * a.cos()).round() as i32,
                centre.1 + (radius * a.sin()).round() as i32,
            )
        })
        .collect()
}

/// `marker` at each of `points` (data coordinates), in `colour`.
pub(super) fn draw_markers<'a, DB, CT>(
    chart: &mut ChartContext<'a, DB, CT>,
    points: &[(f64, f64)],
    marker: Marker,
    colour: RGBColor,
) -> Result<(), String>
where
    DB: DrawingBackend + 'a,
    DB::ErrorType: 'static,
    CT: CoordTranslate<From = (f64, f64)>,
{
    let fill = colour.filled();
    match marker {
        Marker::Circle => chart.draw_series(points.iter().map(|p| Circle::new(*p, 3, fill))),
        Marker::Triangle => {
            chart.draw_series(points.iter().map(|p| TriangleMarker::new(*p, 5, fill)))
        }
        Marker::Square => chart.draw_series(
            points
                .iter()
                // a polygon, not a rectangle: a map's cells are the rectangles of a plot
                .map(|p| {
                    EmptyElement::at(*p)
                        + Polygon::new(vec![(-3, -3), (3, -3), (3, 3), (-3, 3)], fill)
                }),
        ),
        Marker::Cross => chart.draw_series(
            points
                .iter()
                .map(|p| Cross::new(*p, 4, colour.stroke_width(2))),
        ),
    }
    .map(|_| ())
    .map_err(drawing)
}

/// Where a series leaves a clipped frame ([`super::YScale::Clipped`]): at each point beyond it an
/// open chevron in the series' colour on the frame's edge, pointing the way the value went
/// (`(point on the edge, above)`), so that a spike cut off is seen to be one.
pub(super) fn draw_frame_exits<'a, DB, CT>(
    chart: &mut ChartContext<'a, DB, CT>,
    exits: &[((f64, f64), bool)],
    colour: RGBColor,
) -> Result<(), String>
where
    DB: DrawingBackend + 'a,
    DB::ErrorType: 'static,
    CT: CoordTranslate<From = (f64, f64)>,
{
    let stroke = colour.stroke_width(2);
    chart
        .draw_series(exits.iter().map(|&(p, above)| {
            // pixel y grows downwards: an upward chevron has its tip at negative y
            let tip = if above { -7 } else { 7 };
            EmptyElement::at(p) + PathElement::new(vec![(-5, 0), (0, tip), (5, 0)], stroke)
        }))
        .map(|_| ())
        .map_err(drawing)
}

/// The dashes (dash, gap in pixels) of group `gi` of a few: the first solid, then dotted,
/// dashed and long-dashed, patterns that differ in kind and not only in length.
pub(super) fn group_dashes(gi: usize) -> Option<(u32, u32)> {
    match gi {
        0 => None,
        1 => Some((2, 3)),
        2 => Some((9, 4)),
        3 => Some((16, 5)),
        _ => Some((4 * gi as u32 + 2, 4)),
    }
}

#[cfg(test)]
mod tests {
    use super::{Marker, group_dashes};

    #[test]
    fn the_first_four_groups_differ_in_marker_and_dashes_and_their_swatches_fit() {
        let markers: Vec<Marker> = (0..4).map(Marker::of).collect();
        let dashes: Vec<Option<(u32, u32)>> = (0..4).map(group_dashes).collect();
        for a in 0..4 {
            for b in a + 1..4 {
                assert_ne!(markers[a], markers[b]);
                assert_ne!(dashes[a], dashes[b]);
            }
            // at the swatch's start, clear of the first gap of every dash pattern (from 9 px
            // on), within 6 pixels of its line
            let outline = markers[a].outline();
            assert!(outline.len() >= 3);
            assert!(
                outline
                    .iter()
                    .all(|&(x, y)| (-1..=9).contains(&x) && y.abs() <= 6)
            );
        }
        assert_eq!(Marker::of(4), Marker::of(0));
    }
}
