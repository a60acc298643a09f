//! The registry: every figure with its computation, the CSV files it writes and its plots.
//!
//! Every result figure of the paper (1, 2 and 16 are sketches) has an entry, then our additions.
//! A plot names the schema it reads, so a plot of a column its file lacks is caught by the test
//! below, not skipped at run time.

use std::path::Path;

use super::plots::*;
use super::schema::{self as s, CsvSchema};
use super::{
    branch, convergence, coupled, film, film_cable, linear, linear_history, probability, rivulet,
    strip, validation, vortex,
};
use crate::ReportError;
use crate::reproduce::FigureOutcome;
use crate::reproduce::inputs::Inputs;
use stay_cable_plot::{Spec, YScale, map, panels};

/// One figure: its id, title, computation, files and plots.
pub struct Figure {
    /// The paper's figure number, or a name for results beyond the paper.
    pub id: &'static str,
    /// What it shows.
    pub title: &'static str,
    /// Compute and write it.
    pub compute: fn(&Inputs, &Path) -> Result<FigureOutcome, ReportError>,
    /// The CSV files it may write (a user's phi0 table adds `fig4_data.csv`; a quick or long
    /// convergence study adds the ensemble).
    pub csv: &'static [CsvSchema],
    /// Its plots.
    pub plots: &'static [Spec],
}

macro_rules! history {
    ($id:literal, $title:literal, $compute:path, ($csv:path, $guides:path)) => {
        Figure {
            id: $id,
            title: $title,
            compute: $compute,
            csv: &[$csv, $guides],
            // the first 30 s on the left, the whole record's magnitudes on a log axis on the
            // right, where the envelope's slope is the growth rate Lambda omega
            plots: &[panels(
                concat!("fig", $id),
                &[
                    lines($csv, "time_s", HISTORY_XY, "")
                        .until(HISTORY_START_S)
                        .titled("cable displacements, first 30 s"),
                    lines($csv, "time_s", ENVELOPE_Y, "")
                        .with_y_scale(YScale::LogMagnitude)
                        .with_guides($guides)
                        .titled("|X - X0|, |Y - Y0| and the envelope at the rate Lambda omega"),
                    lines($csv, "time_s", HISTORY_PHI, "")
                        .until(HISTORY_START_S)
                        .titled("rivulet angle, first 30 s"),
                    lines($csv, "time_s", ENVELOPE_PHI, "")
                        .with_y_scale(YScale::LogMagnitude)
                        .with_guides($guides)
                        .titled("|phi - phi0| and the envelope at the rate Lambda omega"),
                ],
                2,
            )],
        }
    };
}

macro_rules! fixed_rivulet {
    ($id:literal, $title:literal, $compute:path, ($csv:path, $guides:path), $stem:literal) => {
        Figure {
            id: $id,
            title: $title,
            compute: $compute,
            csv: &[$csv, $guides],
            // C_m on a panel of its own (a tenth of the others' size), time in t U / D, the
            // start-up shaded and each mean with its 95 % interval over the averaging window
            plots: &[panels(
                $stem,
                &[
                    lines($csv, "t_U_over_D", LIFT_DRAG, "")
                        .with_guides($guides)
                        .titled("lift and drag"),
                    lines($csv, "t_U_over_D", MOMENT, "")
                        .with_guides($guides)
                        .titled("moment about the axis"),
                ],
                1,
            )],
        }
    };
}

/// Every figure, in the report's order.
pub const FIGURES: &[Figure] = &[
    Figure {
        id: "3",
        title: "Aerodynamic coefficients C_l, C_d, C_m versus alpha",
        compute: linear::fig3,
        csv: &[s::FIG3_DATA, s::FIG3_FIT],
        // the tabulated values the curves were fitted to, as points
        // C_m on a panel of its own: a tenth of the others' size, its intervals would be a pixel
        plots: &[panels(
            "fig3",
            &[
                lines(s::FIG3_FIT, "alpha_deg", &["C_l", "C_d"], "fig3")
                    .with_overlay((s::FIG3_DATA, &["alpha_deg", "C_l", "C_d"]))
                    .titled("C_l and C_d"),
                lines(s::FIG3_FIT, "alpha_deg", &["C_m"], "fig3")
                    .with_overlay((s::FIG3_DATA, &["alpha_deg", "C_m"]))
                    .titled("C_m"),
            ],
            2,
        )],
    },
    Figure {
        id: "4",
        title: "Equilibrium rivulet angle phi0 versus U",
        compute: linear::fig4,
        csv: &[s::FIG4_PHI0, s::FIG4_DATA],
        plots: &[lines(s::FIG4_PHI0, "U_mps", &["phi0_deg"], "fig4")],
    },
    Figure {
        id: "5",
        title: "Stability range Lambda(U, R_c) < 0, light damping",
        compute: linear::fig5,
        csv: &[s::FIG5_MAP, s::FIG5_CUTS],
        plots: &[
            speed_radius_map(s::FIG5_MAP, "Lambda", "fig5")
                .with_contours(BOUNDARY)
                .with_marks(PAPER_BOUNDARIES),
            // R_c changes Lambda little: Lambda(U) at three radii, and the change itself
            panels(
                "fig5_cuts",
                &[
                    radius_cut(s::FIG5_CUTS, &["Lambda"], "fig5_cuts", "Lambda"),
                    radius_cut(
                        s::FIG5_CUTS,
                        &["Lambda_change_from_R_c_0"],
                        "fig5_cuts",
                        "the change of Lambda from R_c = 0",
                    ),
                ],
                1,
            )
            .titled("Lambda(U) at R_c = 0, 6 and 12 mm, light damping"),
        ],
    },
    Figure {
        id: "6",
        title: "Contours of Lambda and delta over (U, R_c), light damping",
        compute: linear::fig6,
        csv: &[s::FIG6_MAP],
        plots: &[
            speed_radius_map(s::FIG6_MAP, "Lambda", "fig6")
                .lines_only()
                .with_contours(CONTOURS)
                .with_marks(PAPER_BOUNDARIES),
            speed_radius_map(s::FIG6_MAP, "delta", "fig6_delta")
                .with_contours(BOUNDARY)
                .titled("delta, the rivulet's share of the leading mode, light damping"),
        ],
    },
    Figure {
        id: "7",
        title: "Lambda and delta near U = 9.25 and 12.6 m/s, light damping",
        compute: linear::fig7,
        csv: &[
            s::FIG7A_MAP,
            s::FIG7B_MAP,
            s::FIG7_LAMBDA_GUIDES,
            s::FIG7_DELTA_GUIDES,
        ],
        plots: &[panels(
            "fig7",
            &[
                narrow_range(
                    (s::FIG7A_MAP, s::FIG7_LAMBDA_GUIDES),
                    &["Lambda"],
                    "Lambda, 9.2-9.3 m/s",
                ),
                narrow_range(
                    (s::FIG7B_MAP, s::FIG7_LAMBDA_GUIDES),
                    &["Lambda"],
                    "Lambda, 12.55-12.70 m/s",
                ),
                narrow_range(
                    (s::FIG7A_MAP, s::FIG7_DELTA_GUIDES),
                    &["delta"],
                    "delta, 9.2-9.3 m/s",
                ),
                narrow_range(
                    (s::FIG7B_MAP, s::FIG7_DELTA_GUIDES),
                    &["delta"],
                    "delta, 12.55-12.70 m/s",
                ),
            ],
            2,
        )],
    },
    history!(
        "8",
        "Linear history, U = 9.254 m/s, R_c = 0",
        linear_history::fig8,
        (s::FIG8_HISTORY, s::FIG8_GUIDES)
    ),
    history!(
        "9",
        "Linear history, U = 12.605 m/s, R_c = 0",
        linear_history::fig9,
        (s::FIG9_HISTORY, s::FIG9_GUIDES)
    ),
    history!(
        "10",
        "Linear history, U = 12.68 m/s, R_c = 0",
        linear_history::fig10,
        (s::FIG10_HISTORY, s::FIG10_GUIDES)
    ),
    history!(
        "11",
        "Linear history, U = 10.5 m/s, R_c = 0",
        linear_history::fig11,
        (s::FIG11_HISTORY, s::FIG11_GUIDES)
    ),
    history!(
        "12",
        "Linear history, U = 10.5 m/s, R_c = 0.005 m",
        linear_history::fig12,
        (s::FIG12_HISTORY, s::FIG12_GUIDES)
    ),
    history!(
        "13",
        "Linear history, U = 10.5 m/s, R_c = 0.01 m",
        linear_history::fig13,
        (s::FIG13_HISTORY, s::FIG13_GUIDES)
    ),
    Figure {
        id: "14",
        title: "Stability range Lambda(U, R_c) < 0, heavy damping",
        compute: linear::fig14,
        csv: &[s::FIG14_MAP, s::FIG14_CUTS],
        plots: &[
            speed_radius_map(s::FIG14_MAP, "Lambda", "fig14").with_contours(BOUNDARY),
            panels(
                "fig14_cuts",
                &[
                    radius_cut(s::FIG14_CUTS, &["Lambda"], "fig14_cuts", "Lambda"),
                    radius_cut(
                        s::FIG14_CUTS,
                        &["Lambda_change_from_R_c_0"],
                        "fig14_cuts",
                        "the change of Lambda from R_c = 0",
                    ),
                ],
                1,
            )
            .titled("Lambda(U) at R_c = 0, 15 and 30 mm, heavy damping"),
        ],
    },
    Figure {
        id: "15",
        title: "Contours of Lambda and delta over (U, R_c), heavy damping",
        compute: linear::fig15,
        csv: &[s::FIG15_MAP],
        plots: &[
            speed_radius_map(s::FIG15_MAP, "Lambda", "fig15")
                .lines_only()
                .with_contours(CONTOURS),
            speed_radius_map(s::FIG15_MAP, "delta", "fig15_delta")
                .with_contours(BOUNDARY)
                .titled("delta, the rivulet's share of the leading mode, heavy damping"),
        ],
    },
    Figure {
        id: "17",
        title: "Conformal map of the cable with rivulet",
        compute: vortex::fig17,
        csv: &[s::FIG17_CONTOUR, s::FIG17_POINTS],
        plots: &[Spec::Shape {
            csv: s::FIG17_CONTOUR,
            x: "x_m",
            y: "y_m",
            points: Some((s::FIG17_POINTS, &["point", "x_m", "y_m"])),
            stem: "fig17",
            plot_title: None,
        }],
    },
    Figure {
        id: "18",
        title: "Torque components M_1, M_2, fixed rivulet at 40 deg",
        compute: vortex::fig18,
        csv: &[s::FIG18_HISTORY, s::FIG18_GUIDES],
        plots: &[lines(
            s::FIG18_HISTORY,
            "time_s",
            &["M1_Nm_per_m", "M2_Nm_per_m"],
            "fig18",
        )
        .with_guides(s::FIG18_GUIDES)],
    },
    Figure {
        id: "19",
        title: "Upper separation point zeta_- versus zeta_T and phi",
        compute: vortex::fig19,
        csv: &[s::FIG19_HEURISTIC],
        plots: &[map(
            s::FIG19_HEURISTIC,
            ("zeta_T_deg", "phi_deg", "zeta_minus_deg"),
            "fig19",
        )],
    },
    fixed_rivulet!(
        "20",
        "C_d, C_l, C_m histories, fixed rivulet at 40 deg",
        vortex::fig20,
        (s::FIG20_HISTORY, s::FIG20_GUIDES),
        "fig20"
    ),
    fixed_rivulet!(
        "21",
        "C_d, C_l, C_m histories, fixed rivulet at 50 deg",
        vortex::fig21,
        (s::FIG21_HISTORY, s::FIG21_GUIDES),
        "fig21"
    ),
    fixed_rivulet!(
        "22",
        "C_d, C_l, C_m histories, fixed rivulet at 60 deg",
        vortex::fig22,
        (s::FIG22_HISTORY, s::FIG22_GUIDES),
        "fig22"
    ),
    Figure {
        id: "23",
        title: "Time-averaged C_l, C_d, C_m versus rivulet angle",
        compute: vortex::fig23,
        csv: &[s::FIG23_AVERAGES],
        // one series per phi*, 1 degree apart; C_m (what sets phi0) on its own panel and scale
        plots: &[panels(
            "fig23",
            &[
                lines(s::FIG23_AVERAGES, "phi_deg", &["C_l", "C_d"], "fig23")
                    .grouped_by("phi_star_deg")
                    .noting_groups_by("source")
                    .with_group_offset(1.0)
                    .titled("lift and drag"),
                lines(s::FIG23_AVERAGES, "phi_deg", &["C_m"], "fig23")
                    .grouped_by("phi_star_deg")
                    .noting_groups_by("source")
                    .coloured_by_quantity()
                    .with_group_offset(1.0)
                    .titled("moment about the axis"),
            ],
            1,
        )],
    },
    Figure {
        id: "24",
        title: "Coupled nonlinear displacement histories, U = 10.5 m/s",
        compute: coupled::fig24,
        csv: &[
            s::FIG24_HISTORIES,
            s::FIG24_EVENTS,
            s::FIG24_SPECTRA,
            s::FIG24_FREQUENCIES,
        ],
        plots: &[
            // X, Y and phi of the three models on one time axis, a model in one colour and line
            // style throughout, a circle where N first fell below zero or a run stopped
            panels(
                "fig24",
                &[
                    lines(s::FIG24_HISTORIES, "time_s", COUPLED_X, "")
                        .with_overlay((s::FIG24_EVENTS, EVENTS_X))
                        .titled("along-wind displacement X - X0"),
                    lines(s::FIG24_HISTORIES, "time_s", COUPLED_Y, "")
                        .with_overlay((s::FIG24_EVENTS, EVENTS_Y))
                        .titled("across-wind displacement Y - Y0"),
                    lines(s::FIG24_HISTORIES, "time_s", COUPLED_PHI, "")
                        .with_overlay((s::FIG24_EVENTS, EVENTS_PHI))
                        .titled("rivulet angle phi - phi0"),
                ],
                1,
            )
            .titled(
                "the three models at 10.5 m/s, heavy damping (o: N < 0 first, or a run's stop)",
            ),
            // one panel per model, each on its own scale: the vortex-driven path is a few
            // hundredths of the quasi-steady cycle's size
            panels(
                "fig24_phase",
                &[
                    Spec::Phase {
                        csv: s::FIG24_HISTORIES,
                        pairs: &[("vortex_phi_minus_phi0_rad", "vortex_Y_minus_Y0_mm")],
                        last_part: Some(("time_s", PHASE_LAST_PART)),
                        stem: "fig24_phase",
                        plot_title: Some("vortex-driven"),
                    },
                    Spec::Phase {
                        csv: s::FIG24_HISTORIES,
                        pairs: &[("quasi_phi_minus_phi0_rad", "quasi_Y_minus_Y0_mm")],
                        last_part: Some(("time_s", PHASE_LAST_PART)),
                        stem: "fig24_phase",
                        plot_title: Some("quasi-steady"),
                    },
                ],
                2,
            )
            .titled(
                "phase portraits of the last sixth of the run (10 s of 60): Y - Y0 against phi - phi0 (dot: its start)",
            ),
            // the spectra with the linear model's modal frequencies and the run's shedding marked
            panels(
                "fig24_spectra",
                &[
                    spectrum(SPECTRA_X, "")
                        .with_guides(s::FIG24_FREQUENCIES)
                        .titled("X - X0"),
                    spectrum(SPECTRA_Y, "")
                        .with_guides(s::FIG24_FREQUENCIES)
                        .titled("Y - Y0"),
                    spectrum(SPECTRA_PHI, "")
                        .with_guides(s::FIG24_FREQUENCIES)
                        .titled("phi - phi0"),
                ],
                1,
            )
            .titled("amplitude spectra over the second half of the runs"),
        ],
    },
    Figure {
        id: "25",
        title: "Coupled nonlinear lift, drag and torque, U = 10.5 m/s",
        compute: coupled::fig25,
        csv: &[s::FIG25_LOADS],
        // each coefficient on its own panel and scale (one axis drew C_m flat under the lift),
        // the whole run on the left, its last 2 s on the right, where the shedding cycles show
        plots: &[panels(
            "fig25",
            &[
                lines(s::FIG25_LOADS, "time_s", &["C_x"], "").titled("C_x, drag: the whole run"),
                lines(s::FIG25_LOADS, "time_s", &["C_x"], "")
                    .last_part(LOADS_LAST_PART)
                    .titled("C_x, drag: the last 2 s"),
                lines(s::FIG25_LOADS, "time_s", &["C_y"], "").titled("C_y, lift: the whole run"),
                lines(s::FIG25_LOADS, "time_s", &["C_y"], "")
                    .last_part(LOADS_LAST_PART)
                    .titled("C_y, lift: the last 2 s"),
                lines(s::FIG25_LOADS, "time_s", MOMENT, "").titled("C_m, the whole run"),
                lines(s::FIG25_LOADS, "time_s", MOMENT, "")
                    .last_part(LOADS_LAST_PART)
                    .titled("C_m, the last 2 s"),
            ],
            2,
        )],
    },
    Figure {
        id: "plain",
        title: "Plain cylinder: C_d, C_l histories and their means",
        compute: vortex::plain,
        csv: &[s::PLAIN_HISTORY, s::PLAIN_GUIDES],
        // as Figs 20-22: time in t U / D, the start-up shaded, each mean with its interval
        plots: &[
            lines(s::PLAIN_HISTORY, "t_U_over_D", LIFT_DRAG, "plain").with_guides(s::PLAIN_GUIDES)
        ],
    },
    Figure {
        id: "validation",
        title: "Vortex method against the measured sub-critical cylinder: mean C_p, drag, St, base pressure, rms lift, separation",
        compute: validation::validation,
        csv: &[s::VALIDATION_CP, s::VALIDATION_TABLE],
        plots: &[
            lines(s::VALIDATION_CP, "phi_deg", &["C_p"], "validation_cp")
                .grouped_by("source")
                .titled("mean C_p on the upper side: the model and the measured distributions"),
        ],
    },
    Figure {
        id: "conv",
        title: "Vortex method: convergence in the time step and the shedding rules plotted; surface points, sheet formation time, birth offset and core radius with intervals and shedding diagnostics in convergence.csv",
        compute: convergence::convergence,
        csv: &[s::CONVERGENCE, s::CONVERGENCE_ENSEMBLE],
        plots: &[
            time_step_study(&["C_d"], "conv_time_step_C_d")
                .titled("mean C_d against the time step, converged shedding rules"),
            time_step_study(&["C_l"], "conv_time_step_C_l")
                .titled("mean C_l against the time step, converged shedding rules"),
            convergence_study(&["C_m"], "conv_time_step_C_m", "body", CONV_C_M_ROWS)
                .titled("mean C_m against the time step, converged shedding rules"),
            convergence_study(
                &["C_d"],
                "conv_rules_C_d",
                "shedding_rules",
                &[
                    ("parameter", "time_step_R_over_U"),
                    ("body", "plain cylinder"),
                ],
            )
            .titled("plain cylinder, mean C_d against the time step: the two shedding rules"),
        ],
    },
    Figure {
        id: "limit",
        title: "Quasi-steady limit-cycle branch: bifurcation diagrams of light and heavy damping",
        compute: branch::limit_branch_figure,
        csv: &[
            s::LIMIT_CYCLES,
            s::LIMIT_BRANCH,
            s::LIMIT_GUIDES_LIGHT,
            s::LIMIT_GUIDES_HEAVY,
        ],
        plots: branch::PLOTS,
    },
    Figure {
        id: "map",
        title: "Stability over (U, phi0) with the phi0(U) curve in use",
        compute: linear::map,
        csv: &[s::MAP_RC0, s::MAP_RC10],
        // the equilibrium curve phi0(U) in use, when Fig. 4 was computed
        plots: &[
            map(s::MAP_RC0, ("U_mps", "phi0_deg", "Lambda"), "map_rc0mm")
                .with_contours(BOUNDARY)
                .with_curve((s::FIG4_PHI0, &["U_mps", "phi0_deg"])),
        ],
    },
    Figure {
        id: "prob",
        title: "Linear verdicts with their probability over coefficient sets consistent with the intervals",
        compute: probability::probability,
        csv: &[
            s::PROB_SPEED_RADIUS,
            s::PROB_BOUNDARY,
            s::PROB_SPEED_ANGLE,
            s::PROB_EQUILIBRIUM,
            s::PROB_CLAIMS,
        ],
        plots: &[
            speed_radius_map(
                s::PROB_SPEED_RADIUS,
                "P_unstable_where_equilibrium",
                "prob_map_rc",
            )
            .with_contours(PROBABILITY_BAND_WHERE_EQUILIBRIUM)
            .titled("P(unstable) over (U, R_c), light damping, with its 5 %, 50 % and 95 % lines"),
            map(
                s::PROB_SPEED_ANGLE,
                ("U_mps", "phi0_deg", "P_unstable"),
                "prob_map_phi0",
            )
            .with_contours(PROBABILITY_BAND)
            .with_curve((s::FIG4_PHI0, &["U_mps", "phi0_deg"]))
            .titled("P(unstable) over (U, phi0), light damping, with the phi0(U) in use"),
            lines(
                s::PROB_EQUILIBRIUM,
                "U_mps",
                &["phi0_p05_deg", "phi0_median_deg", "phi0_p95_deg"],
                "prob_phi0_band",
            )
            .titled("phi0 over the coefficient ensemble: 5 %, 50 % and 95 % quantiles"),
        ],
    },
    Figure {
        id: "film",
        title: "Rain water film under the mean air load: profiles and the upper rivulet",
        compute: film::film,
        csv: &[
            s::FILM_LOAD,
            s::FILM_PROFILES,
            s::FILM_RIVULETS,
            s::FILM_UPPER,
            s::FILM_RAIN_MAP,
            s::FILM_GUIDES,
        ],
        plots: film::PLOTS,
    },
    rivulet::FIGURE,
    film_cable::FIGURE,
    strip::FIGURE,
];

#[cfg(test)]
#[path = "registry_tests.rs"]
mod tests;
