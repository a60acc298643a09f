//! The CSV files of the reproduction: each file's name and columns, declared once. The figures
//! write with them ([`super::Table::of`]), the registry lists them per figure, and a test checks
//! that every plot reads columns its file has.

mod cable;
mod film;

pub use cable::*;
pub use film::*;
pub use stay_cable_plot::CsvSchema;
use stay_cable_plot::GUIDE_COLUMNS;

/// The columns of a stability map over (U, R_c) or (U, phi0).
const MAP_COLUMNS: &[&str] = &[
    "U_mps",
    "R_c_mm",
    "phi0_deg",
    "Lambda",
    "delta",
    "Lambda_runner_up",
    "delta_runner_up",
];
/// The columns of a linear history (deviations from the equilibrium).
/// The growth envelopes are A e^(Lambda omega t) with the fitted rate Lambda omega, A the
/// smallest that keeps the record's magnitude under the line.
const LINEAR_HISTORY_COLUMNS: &[&str] = &[
    "time_s",
    "X_minus_X0_mm",
    "Y_minus_Y0_mm",
    "phi_minus_phi0_rad",
    "Y_growth_envelope_mm",
    "phi_growth_envelope_rad",
];
/// The columns of a fixed-body vortex run's history.
const VORTEX_HISTORY_COLUMNS: &[&str] = &[
    "time_s",
    "t_U_over_D",
    "C_d",
    "C_l",
    "C_m",
    "M1_Nm_per_m",
    "M2_Nm_per_m",
    "vortices",
];

/// The coefficient table in use, as tabulated.
pub const FIG3_DATA: CsvSchema = CsvSchema {
    file: "fig3_data.csv",
    columns: &[
        "alpha_deg",
        "C_l",
        "C_d",
        "C_m",
        "C_l_ci95",
        "C_d_ci95",
        "C_m_ci95",
    ],
};
/// Its fit with first derivatives.
pub const FIG3_FIT: CsvSchema = CsvSchema {
    file: "fig3_fit.csv",
    columns: &[
        "alpha_deg",
        "C_l",
        "C_d",
        "C_m",
        "dC_l_per_rad",
        "dC_d_per_rad",
        "dC_m_per_rad",
    ],
};
/// phi0(U) in use.
pub const FIG4_PHI0: CsvSchema = CsvSchema {
    file: "fig4_phi0.csv",
    columns: &["U_mps", "phi0_deg"],
};
/// The phi0 table given, as tabulated.
pub const FIG4_DATA: CsvSchema = CsvSchema {
    file: "fig4_data.csv",
    columns: &["U_mps", "phi0_deg"],
};
/// Lambda and delta over (U, R_c), light damping.
pub const FIG5_MAP: CsvSchema = CsvSchema {
    file: "fig5_map.csv",
    columns: MAP_COLUMNS,
};
/// Lambda and delta against U at R_c = 0, 6 and 12 mm (from the Fig. 5 sweep).
pub const FIG5_CUTS: CsvSchema = CsvSchema {
    file: "fig5_cuts.csv",
    columns: CUT_COLUMNS,
};
/// The columns of Lambda, delta against U at a few R_c, and Lambda's change from R_c = 0.
const CUT_COLUMNS: &[&str] = &[
    "U_mps",
    "R_c_mm",
    "Lambda",
    "delta",
    "Lambda_change_from_R_c_0",
];
/// The same sweep as Fig. 5.
pub const FIG6_MAP: CsvSchema = CsvSchema {
    file: "fig6_map.csv",
    columns: MAP_COLUMNS,
};
/// Fig. 7's Lambda panels' threshold: Lambda = 0.
pub const FIG7_LAMBDA_GUIDES: CsvSchema = CsvSchema {
    file: "fig7_lambda_guides.csv",
    columns: GUIDE_COLUMNS,
};
/// Fig. 7's delta panels' threshold: delta = 0.9.
pub const FIG7_DELTA_GUIDES: CsvSchema = CsvSchema {
    file: "fig7_delta_guides.csv",
    columns: GUIDE_COLUMNS,
};
/// The narrow range near 9.25 m/s.
pub const FIG7A_MAP: CsvSchema = CsvSchema {
    file: "fig7a_map.csv",
    columns: MAP_COLUMNS,
};
/// The narrow range near 12.6 m/s.
pub const FIG7B_MAP: CsvSchema = CsvSchema {
    file: "fig7b_map.csv",
    columns: MAP_COLUMNS,
};
/// Linear history, Fig. 8.
pub const FIG8_HISTORY: CsvSchema = CsvSchema {
    file: "fig8_history.csv",
    columns: LINEAR_HISTORY_COLUMNS,
};
/// Linear history, Fig. 9.
pub const FIG9_HISTORY: CsvSchema = CsvSchema {
    file: "fig9_history.csv",
    columns: LINEAR_HISTORY_COLUMNS,
};
/// Linear history, Fig. 10.
pub const FIG10_HISTORY: CsvSchema = CsvSchema {
    file: "fig10_history.csv",
    columns: LINEAR_HISTORY_COLUMNS,
};
/// Linear history, Fig. 11.
pub const FIG11_HISTORY: CsvSchema = CsvSchema {
    file: "fig11_history.csv",
    columns: LINEAR_HISTORY_COLUMNS,
};
/// Linear history, Fig. 12.
pub const FIG12_HISTORY: CsvSchema = CsvSchema {
    file: "fig12_history.csv",
    columns: LINEAR_HISTORY_COLUMNS,
};
/// Linear history, Fig. 13.
pub const FIG13_HISTORY: CsvSchema = CsvSchema {
    file: "fig13_history.csv",
    columns: LINEAR_HISTORY_COLUMNS,
};
/// Fig. 8's guides: where the linear model stops being valid.
pub const FIG8_GUIDES: CsvSchema = CsvSchema {
    file: "fig8_guides.csv",
    columns: GUIDE_COLUMNS,
};
/// Fig. 9's guides: where the linear model stops being valid.
pub const FIG9_GUIDES: CsvSchema = CsvSchema {
    file: "fig9_guides.csv",
    columns: GUIDE_COLUMNS,
};
/// Fig. 10's guides: where the linear model stops being valid.
pub const FIG10_GUIDES: CsvSchema = CsvSchema {
    file: "fig10_guides.csv",
    columns: GUIDE_COLUMNS,
};
/// Fig. 11's guides: where the linear model stops being valid.
pub const FIG11_GUIDES: CsvSchema = CsvSchema {
    file: "fig11_guides.csv",
    columns: GUIDE_COLUMNS,
};
/// Fig. 12's guides: where the linear model stops being valid.
pub const FIG12_GUIDES: CsvSchema = CsvSchema {
    file: "fig12_guides.csv",
    columns: GUIDE_COLUMNS,
};
/// Fig. 13's guides: where the linear model stops being valid.
pub const FIG13_GUIDES: CsvSchema = CsvSchema {
    file: "fig13_guides.csv",
    columns: GUIDE_COLUMNS,
};
/// Lambda and delta over (U, R_c), heavy damping.
pub const FIG14_MAP: CsvSchema = CsvSchema {
    file: "fig14_map.csv",
    columns: MAP_COLUMNS,
};
/// Lambda and delta against U at R_c = 0, 15 and 30 mm (from the Fig. 14 sweep).
pub const FIG14_CUTS: CsvSchema = CsvSchema {
    file: "fig14_cuts.csv",
    columns: CUT_COLUMNS,
};
/// The same sweep as Fig. 14.
pub const FIG15_MAP: CsvSchema = CsvSchema {
    file: "fig15_map.csv",
    columns: MAP_COLUMNS,
};
/// The body contour f(C).
pub const FIG17_CONTOUR: CsvSchema = CsvSchema {
    file: "fig17_contour.csv",
    columns: &["x_m", "y_m"],
};
/// The pole of f and the zeros of f', named.
pub const FIG17_POINTS: CsvSchema = CsvSchema {
    file: "fig17_points.csv",
    columns: &["point", "x_m", "y_m"],
};
/// Fixed rivulet at 40 deg.
pub const FIG18_HISTORY: CsvSchema = CsvSchema {
    file: "fig18_history.csv",
    columns: VORTEX_HISTORY_COLUMNS,
};
/// Fig. 18's guides: the start-up window, s.
pub const FIG18_GUIDES: CsvSchema = CsvSchema {
    file: "fig18_guides.csv",
    columns: GUIDE_COLUMNS,
};
/// The heuristic (46)-(47).
pub const FIG19_HEURISTIC: CsvSchema = CsvSchema {
    file: "fig19_heuristic.csv",
    columns: &["phi_deg", "zeta_T_deg", "zeta_minus_deg"],
};
/// Fixed rivulet at 40 deg.
pub const FIG20_HISTORY: CsvSchema = CsvSchema {
    file: "fig20_history.csv",
    columns: VORTEX_HISTORY_COLUMNS,
};
/// Fixed rivulet at 50 deg.
pub const FIG21_HISTORY: CsvSchema = CsvSchema {
    file: "fig21_history.csv",
    columns: VORTEX_HISTORY_COLUMNS,
};
/// Fixed rivulet at 60 deg.
pub const FIG22_HISTORY: CsvSchema = CsvSchema {
    file: "fig22_history.csv",
    columns: VORTEX_HISTORY_COLUMNS,
};
/// The guides of Figs 20-22 (the start-up window and each coefficient's mean with its 95 %
/// interval), in t U / D and coefficient units.
pub const FIG20_GUIDES: CsvSchema = CsvSchema {
    file: "fig20_guides.csv",
    columns: GUIDE_COLUMNS,
};
/// Fig. 21's guides.
pub const FIG21_GUIDES: CsvSchema = CsvSchema {
    file: "fig21_guides.csv",
    columns: GUIDE_COLUMNS,
};
/// Fig. 22's guides.
pub const FIG22_GUIDES: CsvSchema = CsvSchema {
    file: "fig22_guides.csv",
    columns: GUIDE_COLUMNS,
};
/// Averages versus phi for three phi*.
pub const FIG23_AVERAGES: CsvSchema = CsvSchema {
    file: "fig23_averages.csv",
    columns: &[
        "source",
        "phi_star_deg",
        "phi_deg",
        "C_l",
        "C_l_ci95",
        "C_d",
        "C_d_ci95",
        "C_m",
        "C_m_ci95",
    ],
};
/// The three models side by side.
pub const FIG24_HISTORIES: CsvSchema = CsvSchema {
    file: "fig24_histories.csv",
    columns: &[
        "time_s",
        "vortex_X_minus_X0_mm",
        "vortex_Y_minus_Y0_mm",
        "vortex_phi_minus_phi0_rad",
        "quasi_X_minus_X0_mm",
        "quasi_Y_minus_Y0_mm",
        "quasi_phi_minus_phi0_rad",
        "linear_X_minus_X0_mm",
        "linear_Y_minus_Y0_mm",
        "linear_phi_minus_phi0_rad",
    ],
};
/// The events of Fig. 24's nonlinear runs, drawn as circles over the histories: where the normal
/// force on the rivulet first fell below zero (without adhesion it would leave the cable there)
/// and where a run stopped early, one row each (the other model's columns empty).
pub const FIG24_EVENTS: CsvSchema = CsvSchema {
    file: "fig24_events.csv",
    columns: &[
        "event",
        "time_s",
        "vortex_X_minus_X0_mm",
        "vortex_Y_minus_Y0_mm",
        "vortex_phi_minus_phi0_rad",
        "quasi_X_minus_X0_mm",
        "quasi_Y_minus_Y0_mm",
        "quasi_phi_minus_phi0_rad",
        "linear_Y_minus_Y0_mm",
    ],
};
/// Amplitude spectra of the coupled runs over their second halves (Hann window; a sine of
/// amplitude a on a bin reads a), X and Y in mm.
pub const FIG24_SPECTRA: CsvSchema = CsvSchema {
    file: "fig24_spectra.csv",
    columns: &[
        "frequency_Hz",
        "vortex_X_amplitude_mm",
        "vortex_Y_amplitude_mm",
        "vortex_phi_amplitude_rad",
        "quasi_X_amplitude_mm",
        "quasi_Y_amplitude_mm",
        "quasi_phi_amplitude_rad",
    ],
};
/// The frequencies marked on the Fig. 24 spectra (Hz): the linear model's modes at the run's
/// phi0 and vortex shedding.
pub const FIG24_FREQUENCIES: CsvSchema = CsvSchema {
    file: "fig24_frequencies.csv",
    columns: GUIDE_COLUMNS,
};
/// The loads of the vortex-driven run.
pub const FIG25_LOADS: CsvSchema = CsvSchema {
    file: "fig25_loads.csv",
    columns: &[
        "time_s",
        "f_x_N_per_m",
        "f_y_N_per_m",
        "M_Nm_per_m",
        "C_x",
        "C_y",
        "C_m",
        "normal_force_N_per_m",
    ],
};
/// The plain cylinder.
pub const PLAIN_HISTORY: CsvSchema = CsvSchema {
    file: "plain_history.csv",
    columns: VORTEX_HISTORY_COLUMNS,
};
/// The plain cylinder's guides: the start-up window and each mean with its 95 % interval.
pub const PLAIN_GUIDES: CsvSchema = CsvSchema {
    file: "plain_guides.csv",
    columns: GUIDE_COLUMNS,
};
/// Every run of the quasi-steady limit-cycle branch: how its envelope ended.
pub const LIMIT_CYCLES: CsvSchema = CsvSchema {
    file: "limit_cycles.csv",
    columns: &[
        "damping",
        "run_end",
        "R_c_mm",
        "U_mps",
        "Lambda",
        "start_phi_deviation_rad",
        "run_end_s",
        "X_amplitude_mm",
        "Y_amplitude_mm",
        "phi_amplitude_rad",
        "mean_phi_shift_rad",
        "first_negative_normal_force_s",
        "min_normal_force_N_per_m",
    ],
};
/// The limit-cycle branch per damping, R_c and speed: the bifurcation diagram.
pub const LIMIT_BRANCH: CsvSchema = CsvSchema {
    file: "limit_branch.csv",
    columns: &[
        "damping",
        "R_c_mm",
        "U_mps",
        "Lambda",
        "stable_cycle_Y_mm",
        "stable_cycle_phi_rad",
        "unstable_cycle_phi_rad",
        "unstable_cycle_phi_rad_bracket_half",
        "stable_equilibrium_rad",
        "unstable_equilibrium_rad",
        "stable_equilibrium_mm",
        "unstable_equilibrium_mm",
    ],
};
/// The light-damping diagrams' guides: the linear stability boundaries at R_c = 0.
pub const LIMIT_GUIDES_LIGHT: CsvSchema = CsvSchema {
    file: "limit_guides_light.csv",
    columns: GUIDE_COLUMNS,
};
/// The heavy-damping diagrams' guides: the linear stability boundaries at R_c = 0.
pub const LIMIT_GUIDES_HEAVY: CsvSchema = CsvSchema {
    file: "limit_guides_heavy.csv",
    columns: GUIDE_COLUMNS,
};
/// Lambda and delta over (U, phi0), R_c = 0.
pub const MAP_RC0: CsvSchema = CsvSchema {
    file: "map_rc0mm.csv",
    columns: MAP_COLUMNS,
};
/// Lambda and delta over (U, phi0), R_c = 10 mm.
pub const MAP_RC10: CsvSchema = CsvSchema {
    file: "map_rc10mm.csv",
    columns: MAP_COLUMNS,
};
/// Independent start-ups of the plain cylinder.
pub const CONVERGENCE_ENSEMBLE: CsvSchema = CsvSchema {
    file: "convergence_ensemble.csv",
    columns: &[
        "member",
        "startup_angle_deg",
        "C_d",
        "C_d_std_error",
        "C_d_ci95",
        "C_l_rms",
        "C_l_rms_std_error",
    ],
};
/// The convergence study, one row per run.
pub const CONVERGENCE: CsvSchema = CsvSchema {
    file: "convergence.csv",
    columns: &[
        "body",
        "parameter",
        "shedding_rules",
        "value",
        "time_step_R_over_U",
        "surface_points",
        "birth_offset_R",
        "core_radius_R",
        "sheet_formation_time_R_over_U",
        "averaged_s",
        "C_d",
        "C_d_ci95",
        "C_l",
        "C_l_ci95",
        "C_m",
        "C_m_ci95",
        "C_l_rms",
        "C_l_rms_ci95",
        "St_centroid",
        "St_centroid_ci95",
        "St_peak",
        "zeta_upper_deg",
        "zeta_upper_ci95_deg",
        "zeta_lower_deg",
        "zeta_lower_ci95_deg",
        "slip_upper_over_U",
        "slip_lower_over_U",
        "shed_rate_upper_over_U2",
        "shed_rate_lower_over_U2",
        "absorbed_rate_over_U2",
        "far_field_rate_over_U2",
        "lost_at_cuts_rate_over_U2",
        "merged_rate_over_U2",
        "cut_frequency_Hz",
        "cut_jump_C_d",
        "birth_C_d",
        "C_d_autocorrelation_time_s",
        "separation_fallbacks",
        "budget_residual_m2_per_s",
        "final_vortices",
    ],
};
/// P(unstable), P(stable), P(no equilibrium) over (U, R_c), light damping, across the ensemble;
/// the map draws `P_unstable_where_equilibrium`, P(unstable) where at least one set has an
/// equilibrium and NaN where none has (there P(unstable) = 0 says nothing about stability).
pub const PROB_SPEED_RADIUS: CsvSchema = CsvSchema {
    file: "prob_map_rc.csv",
    columns: &[
        "U_mps",
        "R_c_mm",
        "P_unstable",
        "P_stable",
        "P_no_equilibrium",
        "P_unstable_where_equilibrium",
    ],
};
/// P(unstable), P(stable) over (U, phi0) at R_c = 0 across the ensemble.
pub const PROB_SPEED_ANGLE: CsvSchema = CsvSchema {
    file: "prob_map_phi0.csv",
    columns: &["U_mps", "phi0_deg", "P_unstable", "P_stable"],
};
/// The share of members with a frictionless equilibrium, and its quantiles.
pub const PROB_EQUILIBRIUM: CsvSchema = CsvSchema {
    file: "prob_equilibrium.csv",
    columns: &[
        "U_mps",
        "P_equilibrium",
        "phi0_p05_deg",
        "phi0_median_deg",
        "phi0_p95_deg",
    ],
};
/// Each linear claim's verdict across the members.
pub const PROB_CLAIMS: CsvSchema = CsvSchema {
    file: "prob_claims.csv",
    columns: &[
        "figure",
        "P_agrees",
        "members_agreeing",
        "members_differing",
        "members_without_evidence",
    ],
};
/// The 90 % band of the stability boundary at each R_c: the speed ranges where
/// 0.05 < P(unstable) < 0.95.
pub const PROB_BOUNDARY: CsvSchema = CsvSchema {
    file: "prob_boundary.csv",
    columns: &["R_c_mm", "band_from_mps", "band_to_mps"],
};
/// The validation figure: the model's mean C_p on the upper side and the measured distributions,
/// one `source` each (the measured ones without an interval).
pub const VALIDATION_CP: CsvSchema = CsvSchema {
    file: "validation_cp.csv",
    columns: &["source", "phi_deg", "C_p", "C_p_ci95", "reynolds_number"],
};
/// The validation table: each quantity, its verdict, the model's value with its 95 % half-width
/// (empty for none) and the band (angles in degrees, as the quantity's name says).
pub const VALIDATION_TABLE: CsvSchema = CsvSchema {
    file: "validation.csv",
    columns: &[
        "quantity",
        "verdict",
        "model",
        "model_ci95",
        "band_low",
        "band_high",
    ],
};
