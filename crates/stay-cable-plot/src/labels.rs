//! The axis titles and key labels of CSV columns: symbol and unit from the column's name, or a
//! phrase for the columns whose names do not read as one.

/// An axis title with symbol and unit for a CSV column: `U_mps` -> `U (m/s)`,
/// `vortex_Y_minus_Y0_m` -> `vortex: Y - Y0 (m)`; a name without a unit suffix is kept.
pub(crate) fn axis_label(column: &str) -> String {
    match column {
        "U_mps" => return "U (m/s)".into(),
        "t_U_over_D" => return "t U / D".into(),
        "time_step_R_over_U" => return "Delta T (R/U)".into(),
        "shedding_rules" => return "shedding rules".into(),
        "P_unstable" | "P_unstable_where_equilibrium" => return "P(unstable)".into(),
        "P_equilibrium" => return "P(equilibrium exists)".into(),
        "cf_sqrt_Re_D" => return "c_f sqrt(Re_D)".into(),
        "thickness_mm" => return "film thickness (mm)".into(),
        "Lambda_change_from_R_c_0" => return "Lambda(R_c) - Lambda(0)".into(),
        "body_phi_deg" => return "the body's rivulet angle phi (deg)".into(),
        "film_minus_body_deg" => {
            return "phi' - phi: the film's rivulet from the body's (deg)".into();
        }
        "held_from_deg" => return "held range: first angle (deg)".into(),
        "held_to_deg" => return "held range: last angle (deg)".into(),
        "one_way_film_phi_deg" => return "one-way film's rivulet (deg)".into(),
        "one_way_film_water_kg_per_m" => return "one-way film's rivulet water (kg/m)".into(),
        "one_way_film_stability_index" => return "Lambda, one-way film's rivulet".into(),
        "frictionless_stability_index" => {
            return "Lambda, frictionless phi0 with the assumed water".into();
        }
        "stability_index_40_100_deg_min" => return "Lambda, held at 40-100 deg: least".into(),
        "stability_index_40_100_deg_max" => {
            return "Lambda, held at 40-100 deg: greatest".into();
        }
        "water_min_kg_per_m" => return "held range: least water (kg/m)".into(),
        "water_max_kg_per_m" => return "held range: most water (kg/m)".into(),
        "rivulet_phi_deg" => return "rivulet angle (deg)".into(),
        "Y_amplitude_mm" => return "amplitude of Y - Y0 (mm)".into(),
        "rivulet_motion" => return "rivulet".into(),
        // the coupled run's force coefficients in the wind's axes, named as what they are
        "C_x" => return "C_x (drag, along the wind)".into(),
        "C_y" => return "C_y (lift, across the wind)".into(),
        "upper_phi_deg" => return "upper rivulet angle (deg)".into(),
        "upper_mass_kg_per_m" => return "rivulet water (kg/m)".into(),
        "frictionless_phi0_deg" => return "frictionless phi0 (deg)".into(),
        "rain_mm_per_h" => return "rain intensity (mm/h)".into(),
        "phi0_p05_deg" => return "phi0, 5 % quantile (deg)".into(),
        "phi0_median_deg" => return "phi0, median (deg)".into(),
        "phi0_p95_deg" => return "phi0, 95 % quantile (deg)".into(),
        "stability_index_with_film_rivulet" | "stability_index_where_held" => {
            return "Lambda with the film's rivulet".into();
        }
        "Y_growth_envelope_mm" => return "envelope at Lambda omega: Y - Y0 (mm)".into(),
        "phi_growth_envelope_rad" => return "envelope at Lambda omega: phi - phi0 (rad)".into(),
        "stable_cycle_phi_rad" => return "stable cycle: half-range (rad)".into(),
        "unstable_cycle_phi_rad" => return "unstable cycle, bracketed: half-range (rad)".into(),
        "stable_equilibrium_rad" => return "equilibrium, linearly stable: half-range (rad)".into(),
        "unstable_equilibrium_rad" => {
            return "equilibrium, linearly unstable: half-range (rad)".into();
        }
        "stable_cycle_Y_mm" => return "stable cycle: half-range (mm)".into(),
        "stable_equilibrium_mm" => return "equilibrium, linearly stable: half-range (mm)".into(),
        "unstable_equilibrium_mm" => {
            return "equilibrium, linearly unstable: half-range (mm)".into();
        }
        // a moment coefficient, not a length in metres
        c if c == "C_m" || c.ends_with("_C_m") => {
            return c.replace("_C_m", ": C_m").replace("_minus_", " - ");
        }
        _ => {}
    }
    const UNITS: [(&str, &str); 10] = [
        ("_Hz", "Hz"),
        ("_kg_per_m", "kg/m"),
        ("_mm", "mm"),
        ("_Nm_per_m", "N m/m"),
        ("_N_per_m", "N/m"),
        ("_mps", "m/s"),
        ("_deg", "deg"),
        ("_rad", "rad"),
        ("_m", "m"),
        ("_s", "s"),
    ];
    let (stem, unit) = UNITS
        .iter()
        .find_map(|(suffix, unit)| column.strip_suffix(suffix).map(|stem| (stem, Some(*unit))))
        .unwrap_or((column, None));
    let stem = stem
        .replace("_minus_", " - ")
        .replace("_amplitude", " amplitude");
    let stem = ["vortex_", "quasi_", "linear_"]
        .iter()
        .find_map(|model| {
            stem.strip_prefix(model)
                .map(|rest| format!("{}: {rest}", model.trim_end_matches('_')))
        })
        .unwrap_or(stem);
    match unit {
        Some(unit) => format!("{stem} ({unit})"),
        None => stem,
    }
}
