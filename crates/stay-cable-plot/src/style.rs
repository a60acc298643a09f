//! The line plots' styles: the series colours by quantity, model and category, the dashes of the
//! coupled models, the sequential shades of many groups, and lines drawn without joins.

use plotters::prelude::*;

/// The series colours (colour-blind safe, Tableau 10's first four), by position in a plot's list;
/// the coupled plots list vortex, quasi-steady, linear in that order, so a model keeps its colour.
pub(crate) const COLOURS: [RGBColor; 4] = [
    RGBColor(31, 119, 180),
    RGBColor(214, 39, 40),
    RGBColor(44, 160, 44),
    RGBColor(148, 103, 189),
];

/// The colours of a grouped plot's categories (one column in several series): the series
/// colours, then Tableau 10's brown and cyan, so that up to six groups (a field cable's modes)
/// are told apart by hue; more groups are shades of one sequential scale.
pub(crate) const GROUP_COLOURS: [RGBColor; 6] = [
    COLOURS[0],
    COLOURS[1],
    COLOURS[2],
    COLOURS[3],
    RGBColor(140, 86, 75),
    RGBColor(23, 190, 207),
];

/// Runs with more points than this are drawn one pixel wide (dense records look solid at one
/// pixel; see [`solid_line`]).
pub(crate) const DENSE: usize = 500;

/// A solid line through `run` in `colour`, `width` pixels wide, as elements to draw: one
/// segment per pair of points, so there are no joins. The bitmap backend draws wide polylines
/// with miter joins that throw spikes far outside the frame where a record turns sharply
/// (plotters issue 549); separate segments have no joins, and a dense run is drawn one pixel wide
/// (plotters draws those as plain lines).
pub(crate) fn solid_line(
    run: Vec<(f64, f64)>,
    colour: RGBColor,
    width: u32,
) -> Vec<PathElement<(f64, f64)>> {
    if run.len() > DENSE || width <= 1 {
        return vec![PathElement::new(run, colour.stroke_width(1))];
    }
    run.windows(2)
        .map(|pair| PathElement::new(pair.to_vec(), colour.stroke_width(width)))
        .collect()
}

/// The colour of column `k` of `columns`, the same for a quantity or a model wherever it
/// appears: C_l, C_d, C_m in the order of Figs 3 and 23; a coupled model (`vortex_`, `quasi_`,
/// `linear_`) in that order, a second quantity of the same model in a lighter shade of its
/// colour; any other column by its position.
pub(crate) fn colour_of(columns: &[&str], k: usize) -> RGBColor {
    const MODELS: [&str; 3] = ["vortex_", "quasi_", "linear_"];
    let column = columns[k];
    match column {
        "C_l" => return COLOURS[0],
        "C_d" => return COLOURS[1],
        "C_m" => return COLOURS[2],
        // the force coefficients of the coupled run: across-wind as the lift, along-wind as the
        // drag
        "C_y" => return COLOURS[0],
        "C_x" => return COLOURS[1],
        _ => {}
    }
    // a growth envelope is a reference, not a record: black in every panel
    if column.contains("_envelope") {
        return BLACK;
    }
    // a bifurcation diagram's categories keep their colour in every diagram, whichever of them
    // a diagram lists
    const CATEGORIES: [&str; 4] = [
        "stable_cycle",
        "unstable_cycle",
        "stable_equilibrium",
        "unstable_equilibrium",
    ];
    if let Some(k) = CATEGORIES.iter().position(|c| column.starts_with(c)) {
        return COLOURS[k];
    }
    match MODELS.iter().position(|m| column.starts_with(m)) {
        Some(model) => {
            let earlier = columns[..k].iter().any(|c| c.starts_with(MODELS[model]));
            if earlier {
                lighter(COLOURS[model])
            } else {
                COLOURS[model]
            }
        }
        None => COLOURS[k % COLOURS.len()],
    }
}

/// The dashes (dash, gap in pixels) of a coupled model's line: the vortex-driven run solid, the
/// quasi-steady run dashed, the linearised model dotted; a growth envelope long-dashed; other
/// columns solid.
pub(crate) fn model_dashes(column: &str) -> Option<(u32, u32)> {
    if column.contains("_envelope") {
        Some((16, 5))
    } else if column.starts_with("quasi_") {
        Some((9, 5))
    } else if column.starts_with("linear_") {
        Some((2, 4))
    } else {
        None
    }
}

/// The colour of group `k` of `n` on the sequential scale of the maps, from its dark end to
/// 85 % of the way (its last, pale yellow, is hard to see on white).
pub(crate) fn sequential_colour(k: usize, n: usize) -> RGBColor {
    let t = 0.85 * k as f64 / n.saturating_sub(1).max(1) as f64;
    crate::colour_bar::Scale::Sequential { lo: 0.0, hi: 1.0 }.colour(t)
}

/// Half way from `c` to white.
pub(crate) fn lighter(c: RGBColor) -> RGBColor {
    let half = |v: u8| ((u16::from(v) + 255) / 2) as u8;
    RGBColor(half(c.0), half(c.1), half(c.2))
}

/// Half way from `c` to black: a mean drawn over its own series stays its colour and shows.
pub(crate) fn darker(c: RGBColor) -> RGBColor {
    let half = |v: u8| v / 2;
    RGBColor(half(c.0), half(c.1), half(c.2))
}

#[cfg(test)]
mod tests {
    #[test]
    fn a_model_keeps_its_colour_and_a_quantity_its_colour_in_every_plot() {
        use super::{COLOURS, colour_of, lighter};
        let nonlinear = [
            "vortex_X_minus_X0_mm",
            "vortex_Y_minus_Y0_mm",
            "quasi_X_minus_X0_mm",
            "quasi_Y_minus_Y0_mm",
        ];
        let got: Vec<_> = (0..4).map(|k| colour_of(&nonlinear, k)).collect();
        let (blue, red) = (COLOURS[0], COLOURS[1]);
        assert_eq!(got, vec![blue, lighter(blue), red, lighter(red)]);
        let all = [
            "vortex_Y_minus_Y0_mm",
            "quasi_Y_minus_Y0_mm",
            "linear_Y_minus_Y0_mm",
        ];
        assert_eq!(colour_of(&all, 2), COLOURS[2]);
        assert_eq!(colour_of(&["linear_X_minus_X0_mm"], 0), COLOURS[2]);
        assert_eq!(colour_of(&["C_l", "C_d"], 1), colour_of(&["C_d"], 0));
        assert_eq!(colour_of(&["M1_Nm_per_m", "M2_Nm_per_m"], 1), COLOURS[1]);
    }
}
