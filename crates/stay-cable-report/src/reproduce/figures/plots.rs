//! The building blocks of the registry's plots: the column lists, plot constructors, contour
//! levels and marks, and the macros of the figures that repeat one layout (Figs 8-13, 20-22).

use super::schema::{self as s, CsvSchema};
pub(super) use stay_cable_plot::lines;
use stay_cable_plot::{Contour, Levels, Marks, Spec, YScale, map};

pub(super) const HISTORY_XY: &[&str] = &["X_minus_X0_mm", "Y_minus_Y0_mm"];
pub(super) const HISTORY_PHI: &[&str] = &["phi_minus_phi0_rad"];
pub(super) const ENVELOPE_Y: &[&str] = &["X_minus_X0_mm", "Y_minus_Y0_mm", "Y_growth_envelope_mm"];
pub(super) const ENVELOPE_PHI: &[&str] = &["phi_minus_phi0_rad", "phi_growth_envelope_rad"];
/// The first seconds of a linear history the panels show (the envelopes show all of it).
pub(super) const HISTORY_START_S: f64 = 30.0;
/// The lift and drag of Figs 20-22 (C_l blue, C_d red as in Figs 3 and 23), and their moment.
pub(super) const LIFT_DRAG: &[&str] = &["C_l", "C_d"];
pub(super) const MOMENT: &[&str] = &["C_m"];

/// Fig. 24's quantities of the three models, vortex-driven, quasi-steady, linearised in that
/// order (each model keeps its colour), and the stops' columns drawn over them.
pub(super) const COUPLED_X: &[&str] = &[
    "vortex_X_minus_X0_mm",
    "quasi_X_minus_X0_mm",
    "linear_X_minus_X0_mm",
];
pub(super) const COUPLED_Y: &[&str] = &[
    "vortex_Y_minus_Y0_mm",
    "quasi_Y_minus_Y0_mm",
    "linear_Y_minus_Y0_mm",
];
pub(super) const COUPLED_PHI: &[&str] = &[
    "vortex_phi_minus_phi0_rad",
    "quasi_phi_minus_phi0_rad",
    "linear_phi_minus_phi0_rad",
];
pub(super) const EVENTS_X: &[&str] = &["time_s", "vortex_X_minus_X0_mm", "quasi_X_minus_X0_mm"];
pub(super) const EVENTS_Y: &[&str] = &[
    "time_s",
    "vortex_Y_minus_Y0_mm",
    "quasi_Y_minus_Y0_mm",
    "linear_Y_minus_Y0_mm",
];
pub(super) const EVENTS_PHI: &[&str] = &[
    "time_s",
    "vortex_phi_minus_phi0_rad",
    "quasi_phi_minus_phi0_rad",
];
pub(super) const SPECTRA_X: &[&str] = &["vortex_X_amplitude_mm", "quasi_X_amplitude_mm"];
pub(super) const SPECTRA_Y: &[&str] = &["vortex_Y_amplitude_mm", "quasi_Y_amplitude_mm"];
pub(super) const SPECTRA_PHI: &[&str] = &["vortex_phi_amplitude_rad", "quasi_phi_amplitude_rad"];
/// Fig. 25's detail panels show this last part of the run (2 s of the 60 s run).
pub(super) const LOADS_LAST_PART: f64 = 1.0 / 30.0;
/// The phase portrait shows this last part of the run (10 s of the 60 s run).
pub(super) const PHASE_LAST_PART: f64 = 1.0 / 6.0;

/// One mean of the convergence study against the time step, one series per body, converged
/// shedding rules (with its 95 % intervals).
pub(super) const fn time_step_study(ys: &'static [&'static str], stem: &'static str) -> Spec {
    convergence_study(
        ys,
        stem,
        "body",
        &[
            ("parameter", "time_step_R_over_U"),
            ("shedding_rules", "converged"),
        ],
    )
}

/// The time-step study's rows without the plain cylinder (its C_m is zero by symmetry).
pub(super) const CONV_C_M_ROWS: &[(&str, &str)] = &[
    ("parameter", "time_step_R_over_U"),
    ("shedding_rules", "converged"),
    ("body", "!plain cylinder"),
];

/// Means of the convergence file against the time step, one series per value of `group`, of the
/// rows the filter keeps.
pub(super) const fn convergence_study(
    ys: &'static [&'static str],
    stem: &'static str,
    group: &'static str,
    rows_where: &'static [(&'static str, &'static str)],
) -> Spec {
    // the groups 0.006 R/U apart about the step computed, so that their bars stand apart
    lines(s::CONVERGENCE, "time_step_R_over_U", ys, stem)
        .grouped_by(group)
        .with_group_offset(0.006)
        .where_rows(rows_where)
}

/// Amplitude spectra of the Fig. 24 runs against frequency, on a logarithmic amplitude axis.
pub(super) const fn spectrum(ys: &'static [&'static str], stem: &'static str) -> Spec {
    lines(s::FIG24_SPECTRA, "frequency_Hz", ys, stem).with_y_scale(YScale::Log)
}

/// A map over (U, R_c) of `z`.
pub(super) const fn speed_radius_map(csv: CsvSchema, z: &'static str, stem: &'static str) -> Spec {
    map(csv, ("U_mps", "R_c_mm", z), stem)
}

/// The stability boundary Lambda = 0 and the rivulet-mode threshold delta = 0.9, over a map.
pub(super) const BOUNDARY: &[Contour] = &[
    Contour {
        column: "Lambda",
        levels: Levels::At(&[0.0]),
    },
    Contour {
        column: "delta",
        levels: Levels::At(&[0.9]),
    },
];

/// The contour figures (Figs 6, 15): Lambda at round levels of each sign and zero, delta at 0.5
/// and 0.9.
pub(super) const CONTOURS: &[Contour] = &[
    Contour {
        column: "Lambda",
        levels: Levels::Signed,
    },
    Contour {
        column: "delta",
        levels: Levels::At(&[0.5, 0.9]),
    },
];

/// The paper's boundary speeds at small R_c, light damping (Section 3).
pub(super) const PAPER_BOUNDARIES: Marks = Marks {
    xs: &[9.3, 12.5],
    label: "the paper's boundaries at small R_c (9.3, 12.5 m/s)",
};

/// P(unstable) = 0.05, 0.5 and 0.95: the 90 % band of the boundary and its middle.
pub(super) const PROBABILITY_BAND: &[Contour] = &[Contour {
    column: "P_unstable",
    levels: Levels::At(&[0.05, 0.5, 0.95]),
}];
/// The same lines on a map blank where no set has an equilibrium.
pub(super) const PROBABILITY_BAND_WHERE_EQUILIBRIUM: &[Contour] = &[Contour {
    column: "P_unstable_where_equilibrium",
    levels: Levels::At(&[0.05, 0.5, 0.95]),
}];

/// Fig. 7's `ys` against U over one narrow range, one line per R_c.
/// Its threshold (Lambda = 0 or delta = 0.9) is drawn from `guides`, so the axis reaches it.
/// One panel of Figs 5 and 14's cuts: `column` (Lambda, or its change from R_c = 0, where lines
/// that lie on one another in Lambda come apart) against U, one line per radius.
pub(super) const fn radius_cut(
    csv: CsvSchema,
    column: &'static [&'static str],
    stem: &'static str,
    title: &'static str,
) -> Spec {
    lines(csv, "U_mps", column, stem)
        .grouped_by("R_c_mm")
        .titled(title)
}

pub(super) const fn narrow_range(
    (csv, guides): (CsvSchema, CsvSchema),
    ys: &'static [&'static str],
    title: &'static str,
) -> Spec {
    lines(csv, "U_mps", ys, "fig7")
        .grouped_by("R_c_mm")
        .titled(title)
        .with_guides(guides)
}
