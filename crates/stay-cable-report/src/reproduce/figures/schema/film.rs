//! The CSV files of the rain figures: the film under the plain section's mean load (`film`) and
//! the self-consistent rivulet under the load of its own body (`rivulet`), and the film on the
//! moving cable (`film_cable`).

use stay_cable_plot::{CsvSchema, GUIDE_COLUMNS};

/// The film figure: the mean load of the vortex run round the plain section.
pub const FILM_LOAD: CsvSchema = CsvSchema {
    file: "film_load.csv",
    columns: &[
        "phi_deg",
        "C_p",
        "C_p_ci95",
        "cf_sqrt_Re_D",
        "cf_sqrt_Re_D_ci95",
    ],
};
/// The film figure: the steady film thickness round the section at each wind speed.
pub const FILM_PROFILES: CsvSchema = CsvSchema {
    file: "film_profiles.csv",
    columns: &["U_mps", "phi_deg", "thickness_mm"],
};
/// The film figure: every rivulet at each wind speed, by side (`upper`: 0 < phi < 180 degrees,
/// `lower` otherwise).
pub const FILM_RIVULETS: CsvSchema = CsvSchema {
    file: "film_rivulets.csv",
    columns: &[
        "side",
        "U_mps",
        "froude_number",
        "phi_deg",
        "peak_thickness_mm",
        "width_deg",
        "mass_kg_per_m",
    ],
};
/// The film figure: the upper rivulet over (U, rain intensity) on the same section and station
/// (`film::rain_map`); empty where there is none.
pub const FILM_RAIN_MAP: CsvSchema = CsvSchema {
    file: "film_rain_map.csv",
    columns: &[
        "U_mps",
        "rain_mm_per_h",
        "upper_mass_kg_per_m",
        "upper_phi_deg",
    ],
};
/// The film figure: the upper rivulet (the one holding the most water on the upper side)
/// against the wind speed (no mass and no angle, NaN, where there is none), beside the
/// frictionless phi0(U) of the scenario's rule (its assumed rivulet mass: the paper's Fig. 4),
/// and the linear model's Lambda with the film's rivulet (the scenario's section with the
/// film's m_r and in-plane gravity, at the film's phi0; R_c = 0).
pub const FILM_UPPER: CsvSchema = CsvSchema {
    file: "film_upper.csv",
    columns: &[
        "film_state",
        "U_mps",
        "froude_number",
        "upper_phi_deg",
        "frictionless_phi0_deg",
        "upper_mass_kg_per_m",
        "stability_index_with_film_rivulet",
    ],
};
/// The rivulet figure: the film under the load atlas at each searched body angle and speed:
/// the film's upper rivulet (empty where it forms none), its move from the body's angle, its
/// water and peak height over the radius, whether it holds (`held`: within one film cell of the
/// body's; `moved`; `none`), and Lambda with it (R_c = 0), again where it holds (empty
/// elsewhere, so that a line of it breaks where the rivulet moves).
pub const RIVULET_MAP: CsvSchema = CsvSchema {
    file: "rivulet_map.csv",
    columns: &[
        "film_rivulet",
        "U_mps",
        "body_phi_deg",
        "film_phi_deg",
        "film_minus_body_deg",
        "film_mass_kg_per_m",
        "film_height_over_radius",
        "stability_index_with_film_rivulet",
        "stability_index_where_held",
    ],
};
/// The rivulet figure: per speed, each held range of body angles (`widest`, or `other` where a
/// speed has several) with the range of Lambda over it (and over its angles from 40 to 100
/// degrees, the same for every held range of the figure's speeds) and of the film's rivulet
/// water, beside
/// the one-way film's upper rivulet (under the plain section's load: its angle, water and
/// Lambda) and the frictionless phi0 of the scenario's rule with the linear model's Lambda there
/// (its assumed rivulet water, R_c = 0; empty where there is no equilibrium).
pub const RIVULET_HELD: CsvSchema = CsvSchema {
    file: "rivulet_held.csv",
    columns: &[
        "range",
        "U_mps",
        "held_from_deg",
        "held_to_deg",
        "stability_index_min",
        "stability_index_max",
        "stability_index_40_100_deg_min",
        "stability_index_40_100_deg_max",
        "water_min_kg_per_m",
        "water_max_kg_per_m",
        "one_way_film_phi_deg",
        "one_way_film_water_kg_per_m",
        "one_way_film_stability_index",
        "frictionless_phi0_deg",
        "frictionless_stability_index",
    ],
};
/// The rivulet figure: the map's resolved fixed points (outside the held ranges), with their
/// slope and whether the iteration returns to them (`stable`: |slope| < 1).
pub const RIVULET_FIXED_POINTS: CsvSchema = CsvSchema {
    file: "rivulet_fixed_points.csv",
    columns: &[
        "iteration",
        "U_mps",
        "phi_star_deg",
        "mass_kg_per_m",
        "height_over_radius",
        "slope",
        "stability_index",
    ],
};
/// The rivulet figure's guides: one film cell either side of phi' = phi.
pub const RIVULET_GUIDES: CsvSchema = CsvSchema {
    file: "rivulet_guides.csv",
    columns: GUIDE_COLUMNS,
};
/// The rivulet figure's guides of its state plot: the stability boundary Lambda = 0 of the
/// paper's model's panel.
pub const RIVULET_STATE_GUIDES: CsvSchema = CsvSchema {
    file: "rivulet_state_guides.csv",
    columns: GUIDE_COLUMNS,
};
/// The film figure's guides: the stability boundary Lambda = 0 of the stability-index plot.
pub const FILM_GUIDES: CsvSchema = CsvSchema {
    file: "film_guides.csv",
    columns: GUIDE_COLUMNS,
};
/// The film_cable figure: the paper's light cable at the drawn speed, every recorded coupling
/// interval's end (every fourth, 20 ms apart), per load and rivulet motion (`film`: the film on
/// the moving section places it; `held`: fixed at the steady film's angle); `upper_rivulet`
/// says whether the film showed its upper rivulet then (`found`) or the section kept the last
/// one (`kept`); the amplitude of Y is sqrt(2) times its rms over the period across the wind
/// centred at the row (empty within half a period of either end).
pub const FILM_CABLE_HISTORY: CsvSchema = CsvSchema {
    file: "film_cable_history.csv",
    columns: &[
        "load",
        "rivulet_motion",
        "upper_rivulet",
        "time_s",
        "X_minus_X0_mm",
        "Y_minus_Y0_mm",
        "Y_amplitude_mm",
        "rivulet_phi_deg",
        "rivulet_mass_kg_per_m",
        "beta_deg",
    ],
};
/// The film_cable figure: one row per run (cable, load, rivulet motion, normal wind speed): the
/// steady film's rivulet at the start, the linear model's rate Lambda omega_x with it, the
/// growth rates of the rms displacement between the first and last windows (whole periods
/// across the wind), the rms at the end, the rivulet's motion at the frequency across the wind
/// over the last window (per millimetre of Y, and its phase ahead of Y), the share of interval
/// ends without an upper rivulet and the film's largest relative water drift.
pub const FILM_CABLE_SUMMARY: CsvSchema = CsvSchema {
    file: "film_cable_summary.csv",
    columns: &[
        "cable",
        "load",
        "rivulet_motion",
        "run_end",
        "U_normal_mps",
        "duration_s",
        "start_phi_deg",
        "start_mass_kg_per_m",
        "linear_rate_per_s",
        "growth_rate_X_per_s",
        "growth_rate_Y_per_s",
        "rms_X_end_mm",
        "rms_Y_end_mm",
        "rivulet_amplitude_deg_per_mm",
        "rivulet_phase_ahead_of_Y_deg",
        "share_without_upper_rivulet",
        "water_drift",
    ],
};
