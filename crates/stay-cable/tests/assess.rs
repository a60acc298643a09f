//! The cable assessment: the section of a mode, the required damping, the damper, the inventory.
#![allow(clippy::unwrap_used, clippy::expect_used, clippy::panic)]

use std::f64::consts::{PI, TAU};

use proptest::prelude::*;
use stay_cable::assess::inventory::{read_csv, read_toml};
use stay_cable::assess::{
    AssessParams, Cable, DampedString, Damping, DampingSearch, Frequencies, RequiredDamping,
    RivuletInput, SpeedOutcome, assess_cable, assess_cable_with_ensemble, damping,
    required_damping, scruton, smallest_damper,
};
use stay_cable::cable_linear::StabilityProblem;
use stay_cable::error::{CableField, InventoryProblem};
use stay_cable::experiments::probability::speed_radius_probability;
use stay_cable::uncertainty::{EnsembleParams, ensemble};
use stay_cable::{CableParams, OperatingPoint, Scenario, StayCableError};

const PAPER_DENSITY: f64 = 1.293;

/// The cable whose single mode is the paper's section: D, m, m_r of Section 3, f_x from
/// omega = sqrt(k_x / (m + m_r)), gamma = 2.2, the damping ratios of c_x = 0.96 N s/m^2,
/// c_y = 0.96 gamma; horizontal, wind across it (U_N = U, full gravity).
fn paper_equivalent(light: &CableParams) -> Cable {
    let total = light.mass + light.rivulet_mass;
    let omega = (light.stiffness_x / total).sqrt();
    let omega_y = omega * light.frequency_ratio;
    Cable {
        name: "paper section".into(),
        diameter: light.diameter,
        mass: light.mass,
        length: 100.0,
        inclination: 0.0,
        wind_yaw: 0.5 * PI,
        frequencies: Frequencies::Measured {
            out_of_plane: vec![omega / TAU],
            in_plane: vec![omega_y / TAU],
        },
        damping: Damping {
            out_of_plane: light.damping_x / (2.0 * total * omega),
            in_plane: light.damping_y / (2.0 * total * omega_y),
            rivulet: light.damping_rivulet / (2.0 * light.rivulet_mass * light.radius() * omega),
        },
        rivulet: RivuletInput::Mass(light.rivulet_mass),
        modes: vec![1],
    }
}

fn close(a: f64, b: f64, rel: f64) -> bool {
    (a - b).abs() <= rel * b.abs().max(1e-300)
}

#[test]
fn the_equivalent_cable_reproduces_the_papers_section() {
    for preset in [CableParams::light(), CableParams::heavy()] {
        let cable = paper_equivalent(&preset);
        let sections = cable.mode_sections(PAPER_DENSITY, preset.gravity).unwrap();
        let s = sections[0].section;
        for (name, got, want) in [
            ("D", s.diameter, preset.diameter),
            ("m", s.mass, preset.mass),
            ("m_r", s.rivulet_mass, preset.rivulet_mass),
            ("k_x", s.stiffness_x, preset.stiffness_x),
            ("gamma", s.frequency_ratio, preset.frequency_ratio),
            ("c_x", s.damping_x, preset.damping_x),
            ("c_y", s.damping_y, preset.damping_y),
            // the heavy preset's c_phi = 0.05 N s/m: the section takes the cable's own
            ("c_phi", s.damping_rivulet, preset.damping_rivulet),
            ("g", s.gravity, preset.gravity),
            ("rho", s.air_density, preset.air_density),
        ] {
            assert!(close(got, want, 1e-12), "{name}: {got} against {want}");
        }
        assert!(close(cable.normal_wind().speed_ratio, 1.0, 1e-15));
    }
}

#[test]
fn the_papers_two_damping_cases_straddle_the_scruton_criterion() {
    // Sc = m zeta / (rho D^2): about 2.4 (light) and 11.8 (heavy), on either side of 10
    let sc = |preset: &CableParams| {
        let cable = paper_equivalent(preset);
        scruton(&cable, cable.damping.out_of_plane, PAPER_DENSITY)
    };
    let (light, heavy) = (sc(&CableParams::light()), sc(&CableParams::heavy()));
    assert!((light - 2.36).abs() < 0.01, "light: Sc = {light}");
    assert!((heavy - 11.8).abs() < 0.05, "heavy: Sc = {heavy}");
}

#[test]
fn irvine_sag_correction_has_its_classical_limits() {
    let mut cable = paper_equivalent(&CableParams::light());
    let (mass, length, tension): (f64, f64, f64) = (60.0, 150.0, 3.0e6);
    let taut = (tension / mass).sqrt() / (2.0 * length);
    cable.mass = mass;
    cable.length = length;
    cable.modes = vec![1, 2, 3];
    // lambda^2 = (m g L)^2 EA / T^3: choose EA for lambda^2 = 4 pi^2, where the first symmetric
    // in-plane mode reaches twice the taut fundamental (the antisymmetric one's frequency)
    let g = 9.81;
    let ea = 4.0 * PI * PI * tension.powi(3) / (mass * g * length).powi(2);
    cable.frequencies = Frequencies::Tension {
        tension,
        axial_stiffness: Some(ea),
    };
    assert!(close(
        cable.irvine_parameter(g).unwrap(),
        4.0 * PI * PI,
        1e-12
    ));
    let modes = cable.mode_sections(1.25, g).unwrap();
    assert!(close(modes[0].frequency_in_plane, 2.0 * taut, 1e-9));
    assert!(close(modes[0].frequency_out_of_plane, taut, 1e-12));
    // antisymmetric in-plane modes are not affected
    assert!(close(modes[1].frequency_in_plane, 2.0 * taut, 1e-12));
    // a very stiff... very slack limit: tiny lambda^2 gives the taut string back
    cable.frequencies = Frequencies::Tension {
        tension,
        axial_stiffness: Some(ea * 1e-8),
    };
    let modes = cable.mode_sections(1.25, g).unwrap();
    assert!(close(modes[0].frequency_in_plane, taut, 1e-6));
    assert!(close(modes[2].frequency_in_plane, 3.0 * taut, 1e-6));
}

#[test]
fn the_normal_wind_follows_the_independence_principle() {
    let mut cable = paper_equivalent(&CableParams::light());
    cable.inclination = 30f64.to_radians();
    cable.wind_yaw = 0.0;
    let w = cable.normal_wind();
    // wind along the cable plane: U_N = U sin(theta), all of it in the section's vertical
    assert!(close(w.speed_ratio, 0.5, 1e-12));
    assert!(close(w.elevation_in_section, 0.5 * PI, 1e-12));
    assert!(close(w.cable_wind_angle, 30f64.to_radians(), 1e-12));
    cable.wind_yaw = 0.5 * PI;
    let w = cable.normal_wind();
    assert!(close(w.speed_ratio, 1.0, 1e-12) && w.elevation_in_section.abs() < 1e-15);
}

#[test]
fn the_universal_damper_curve_matches_the_exact_damped_string() {
    for relative_position in [0.005, 0.01, 0.02] {
        for n in 1..=3 {
            let string = DampedString {
                tension: 3.0e6,
                mass: 60.0,
                length: 150.0,
                relative_position,
            };
            for kappa in [0.2, 1.0, 5.0] {
                let c = kappa * string.optimal_coefficient(n);
                let exact = string.exact_damping(n, c).unwrap();
                let asymptotic = string.asymptotic_damping(n, c);
                // Krenk's form is the leading term in x_d / L: the relative difference is of that
                // order (measured: 0.13-1.3 x_d / L over these cases, largest at kappa = 1)
                let bound = 2.0 * relative_position;
                assert!(
                    exact > 0.0 && ((exact - asymptotic) / exact).abs() < bound,
                    "x_d/L = {relative_position}, n = {n}, kappa = {kappa}: exact {exact}, \
                     asymptotic {asymptotic}"
                );
            }
            // the optimum is (x_d / L) / 2 at kappa = 1
            let c = string.optimal_coefficient(n);
            assert!(close(
                string.asymptotic_damping(n, c),
                0.5 * relative_position,
                1e-12
            ));
        }
    }
}

#[test]
fn the_smallest_damper_meets_every_requirement_and_a_smaller_one_does_not() {
    let (tension, mass, length) = (3.0e6, 60.0, 150.0);
    let requirements = [(1, 0.001, 0.006), (2, 0.001, 0.004), (3, 0.001, 0.003)];
    let design = smallest_damper(tension, mass, length, &requirements, 1e-6).unwrap();
    assert!(design.margin >= 0.0 && design.margin < 1e-5, "{design:?}");
    // one mode alone: x_d / L = 2 (required - own) at the optimum
    let single = smallest_damper(tension, mass, length, &[(1, 0.001, 0.006)], 1e-7).unwrap();
    assert!(close(single.relative_position, 0.01, 1e-4), "{single:?}");
    assert!(smallest_damper(tension, mass, length, &[(1, 0.0, 0.3)], 1e-6).is_none());
}

fn light_scenario() -> Scenario {
    Scenario::paper_light().unwrap()
}

#[test]
fn with_almost_no_wind_no_damping_is_needed() {
    let cable = paper_equivalent(&CableParams::light());
    let params = AssessParams::default().with_wind_speeds(vec![1e-3, 0.1]);
    let a = assess_cable(&light_scenario(), &cable, &params).unwrap();
    for v in &a.modes[0].speeds {
        assert!(
            v.required_ratio() == 0.0 && !v.is_unstable(),
            "{v:?}: damping required with no wind"
        );
    }
}

#[test]
fn the_assessment_of_the_papers_section_agrees_with_the_linear_model() {
    let scenario = light_scenario();
    let cable = paper_equivalent(&CableParams::light());
    let speeds: Vec<f64> = (36..=64).map(|k| 0.25 * f64::from(k)).collect();
    let params = AssessParams::default()
        .with_wind_speeds(speeds)
        .with_air_density(PAPER_DENSITY);
    let a = assess_cable(&scenario, &cable, &params).unwrap();
    for v in &a.modes[0].speeds {
        let direct = stay_cable::experiments::linear::analyse(&scenario, v.wind_speed, 0.0);
        match (v.outcome, direct) {
            (SpeedOutcome::NoEquilibrium, Err(_)) => {}
            (
                SpeedOutcome::Analysed {
                    stability_index, ..
                },
                Ok(analysis),
            ) => assert!(
                close(stability_index, analysis.stability_index(), 1e-9),
                "U = {}: {stability_index} against {}",
                v.wind_speed,
                analysis.stability_index()
            ),
            (outcome, direct) => panic!("U = {}: {outcome:?} against {direct:?}", v.wind_speed),
        }
    }
}

/// Lambda of `section` with damping ratio `ratio` at `point`, by the eigen-decomposition (the
/// search itself uses the Routh criterion).
fn lambda(scenario: &Scenario, section: &CableParams, ratio: f64, point: OperatingPoint) -> f64 {
    let damped = damping::with_damping_ratio(section, ratio);
    StabilityProblem::new(damped, scenario.coefficients())
        .analyse(point)
        .unwrap()
        .stability_index()
}

proptest! {
    #![proptest_config(ProptestConfig::with_cases(24))]

    /// The required damping is where Lambda changes sign: stable just above it, unstable just
    /// below (eigenvalues, independent of the Routh test the search uses), and no scanned
    /// ratio above it is unstable. Damping can destabilise a coupled system (the section stable
    /// without it and unstable with a little): the search then reports the smaller stable ratio
    /// beside the required one, and it must be stable. (The regression file holds such a case:
    /// D 0.184 m, m 32.6 kg/m, f 1.78 Hz, gamma 1.43, U 15.3 m/s: stable at 0 and from 0.063 %.)
    #[test]
    fn the_required_damping_is_where_lambda_changes_sign(
        diameter in 0.1..0.25f64,
        mass in 30.0..100.0f64,
        frequency in 0.5..3.0f64,
        gamma in 0.9..2.5f64,
        speed in 8.0..16.0f64,
        rc in 0.0..0.015f64,
    ) {
        let scenario = light_scenario();
        let omega = TAU * frequency;
        let section = CableParams::light()
            .with_diameter(diameter)
            .with_mass(mass)
            .with_stiffness_x((mass + 0.254) * omega * omega)
            .with_frequency_ratio(gamma);
        let member = scenario.with_cable(section).unwrap();
        let Ok(phi0) = member.phi0_rule().phi0(speed) else { return Ok(()); };
        let point = OperatingPoint { wind_speed: speed, characteristic_radius: rc, phi0 };
        let search = DampingSearch::default();
        match required_damping(&section, member.coefficients(), point, search).unwrap() {
            RequiredDamping::None => prop_assert!(lambda(&member, &section, 0.0, point) < 0.0),
            RequiredDamping::Ratio { ratio, also_stable_at } => {
                prop_assert!(lambda(&member, &section, ratio, point) < 1e-12);
                prop_assert!(lambda(&member, &section, ratio - search.tolerance, point) > -1e-12);
                for r in [ratio * 1.5, ratio * 3.0, search.max_ratio] {
                    prop_assert!(lambda(&member, &section, r, point) < 0.0, "unstable at {r}");
                }
                if let Some(lower) = also_stable_at {
                    prop_assert!(lower < ratio);
                    prop_assert!(
                        lambda(&member, &section, lower, point) < 1e-12,
                        "reported stable at {lower} below {ratio}, but unstable there"
                    );
                }
            }
            RequiredDamping::Unreachable { max_ratio } => {
                prop_assert!(lambda(&member, &section, max_ratio, point) > 0.0);
            }
        }
    }
}

const INVENTORY_CSV: &str = "\
name,diameter_m,mass_kg_per_m,length_m,inclination_deg,wind_yaw_deg,tension_N,frequency_Hz,damping_ratio_out_of_plane,rivulet_mass_kg_per_m,modes,source
A,0.16,60,150,30,60,,0.8,0.002,0.2,1 2,illustrative
B,0.2,70,180,25,45,3.5e6,,0.001,0.3,1;2;3,illustrative
";

const INVENTORY_TOML: &str = "\
[[cable]]
name = \"A\"
diameter_m = 0.16
mass_kg_per_m = 60
length_m = 150
inclination_deg = 30
wind_yaw_deg = 60
frequency_Hz = 0.8
damping_ratio_out_of_plane = 0.002
rivulet_mass_kg_per_m = 0.2
modes = [1, 2]
source = \"illustrative\"

[[cable]]
name = \"B\"
diameter_m = 0.2
mass_kg_per_m = 70
length_m = 180
inclination_deg = 25
wind_yaw_deg = 45
tension_N = 3.5e6
damping_ratio_out_of_plane = 0.001
rivulet_mass_kg_per_m = 0.3
modes = [1, 2, 3]
source = \"illustrative\"
";

#[test]
fn csv_and_toml_inventories_read_the_same_cables() {
    let (csv, toml) = (
        read_csv(INVENTORY_CSV).unwrap(),
        read_toml(INVENTORY_TOML).unwrap(),
    );
    assert_eq!(csv, toml);
    assert_eq!(csv.len(), 2);
    assert_eq!(csv[1].cable.modes, vec![1, 2, 3]);
    assert!(close(csv[0].cable.inclination, 30f64.to_radians(), 1e-15));
}

#[test]
fn a_bad_inventory_row_is_refused_with_its_row_column_and_value() {
    let bad = INVENTORY_CSV.replace("B,0.2,70,180,25", "B,0.2,70,180,95");
    match read_csv(&bad) {
        Err(StayCableError::Inventory {
            row: 2,
            column,
            problem: InventoryProblem::OutOfRange { value, .. },
        }) => {
            assert_eq!(column, CableField::Inclination.column());
            assert!(close(value, 95.0, 1e-12));
        }
        other => panic!("{other:?}"),
    }
    let bad = INVENTORY_CSV.replace("A,0.16,60", "A,0.16,sixty");
    assert!(matches!(
        read_csv(&bad),
        Err(StayCableError::Inventory { row: 1, ref column, problem: InventoryProblem::NotANumber { ref value } })
            if column == "mass_kg_per_m" && value == "sixty"
    ));
    let bad = INVENTORY_CSV.replace(",0.8,0.002", ",0.8,1.5");
    assert!(matches!(
        read_csv(&bad),
        Err(StayCableError::Inventory {
            row: 1,
            problem: InventoryProblem::OutOfRange { .. },
            ..
        })
    ));
    let both = INVENTORY_CSV.replace("3.5e6,,", "3.5e6,0.9,");
    assert!(matches!(
        read_csv(&both),
        Err(StayCableError::Inventory {
            row: 2,
            problem: InventoryProblem::FrequencySource { found: 2 },
            ..
        })
    ));
}

#[test]
fn a_file_that_is_not_an_inventory_is_refused_not_read_as_empty() {
    let header_only = INVENTORY_CSV.lines().next().unwrap().to_owned() + "\n";
    for (what, text) in [
        ("empty", String::new()),
        ("comments only", "# a comment\n# another\n".to_owned()),
        ("header only", header_only),
    ] {
        assert!(
            matches!(
                read_csv(&text),
                Err(StayCableError::Inventory {
                    row: 0,
                    problem: InventoryProblem::NoCables { format: "CSV" }
                        | InventoryProblem::MissingColumns { .. },
                    ..
                })
            ),
            "{what}: {:?}",
            read_csv(&text)
        );
    }
    // another table: the missing columns are named
    match read_csv("U_mps,phi0_deg\n8,50\n10,55\n") {
        Err(StayCableError::Inventory {
            problem: InventoryProblem::MissingColumns { missing, found },
            ..
        }) => {
            assert!(
                missing.contains(&"diameter_m") && missing.contains(&"tension_N or frequency_Hz")
            );
            assert_eq!(found, vec!["U_mps", "phi0_deg"]);
        }
        other => panic!("{other:?}"),
    }
    assert!(matches!(
        read_toml("title = \"no cables here\"\ncable = []\n"),
        Err(StayCableError::Inventory {
            problem: InventoryProblem::NoCables { format: "TOML" },
            ..
        })
    ));
    let message = read_csv("").unwrap_err().to_string();
    assert!(
        message.contains("no cable") || message.contains("lacks"),
        "{message}"
    );
}

proptest! {
    #![proptest_config(ProptestConfig::with_cases(fuzz_cases()))]

    /// Random bytes read as text (the command reads the file as UTF-8, lossily here to reach the
    /// parser with anything): a typed error or cables, never a panic and never an empty list.
    #[test]
    fn arbitrary_bytes_never_pass_as_an_inventory(bytes in proptest::collection::vec(any::<u8>(), 0..600)) {
        let text = String::from_utf8_lossy(&bytes);
        for entries in [read_csv(&text), read_toml(&text)].into_iter().flatten() {
            prop_assert!(!entries.is_empty());
        }
    }

    /// The example inventory with a few characters replaced or lines dropped: the same.
    #[test]
    fn mutated_inventories_never_panic_or_pass_empty(
        edits in proptest::collection::vec((0usize..2000, any::<char>()), 0..8),
        dropped in proptest::collection::vec(0usize..12, 0..3),
    ) {
        for base in [INVENTORY_CSV, INVENTORY_TOML] {
            let mut chars: Vec<char> = base.chars().collect();
            for (at, c) in &edits {
                let i = at % chars.len();
                chars[i] = *c;
            }
            let text: String = chars.into_iter().collect();
            let text: String = text
                .lines()
                .enumerate()
                .filter(|(i, _)| !dropped.contains(i))
                .map(|(_, l)| format!("{l}\n"))
                .collect();
            for entries in [read_csv(&text), read_toml(&text)].into_iter().flatten() {
                prop_assert!(!entries.is_empty());
            }
        }
    }
}

/// Proptest cases: `FUZZ_CASES` (cargo xtask long-tests sets 20,000), 64 by default.
fn fuzz_cases() -> u32 {
    std::env::var("FUZZ_CASES")
        .ok()
        .and_then(|v| v.parse().ok())
        .unwrap_or(64)
}

#[test]
fn an_ensemble_of_copies_gives_the_deterministic_verdicts_as_probabilities() {
    let scenario = light_scenario();
    let cable = paper_equivalent(&CableParams::light());
    let params = AssessParams::default()
        .with_wind_speeds((36..=64).map(|k| 0.25 * f64::from(k)).collect())
        .with_air_density(PAPER_DENSITY);
    let copies = vec![scenario.clone(); 3];
    let a = assess_cable_with_ensemble(&scenario, &copies, &cable, &params).unwrap();
    let mode = &a.modes[0];
    for v in &mode.speeds {
        let want = if v.is_unstable() { 1.0 } else { 0.0 };
        assert_eq!(v.probability_unstable, Some(want), "U = {}", v.wind_speed);
    }
    assert_eq!(
        mode.probability_at_risk,
        Some(if mode.at_risk() { 1.0 } else { 0.0 })
    );
    let none = assess_cable(&scenario, &cable, &params).unwrap();
    assert!(
        none.modes[0]
            .speeds
            .iter()
            .all(|v| v.probability_unstable.is_none())
    );
}

#[test]
fn the_assessment_probabilities_match_the_probability_map_of_the_report() {
    // two independent paths to P(unstable) over the same members: the assessment of the
    // paper-equivalent cable, and the (U, R_c) probability map of the linear experiments
    let scenario = light_scenario();
    let members = ensemble(
        &scenario,
        EnsembleParams {
            members: 20,
            ..EnsembleParams::default()
        },
    )
    .unwrap()
    .unwrap();
    let speeds: Vec<f64> = (36..=64).map(|k| 0.25 * f64::from(k)).collect();
    let cable = paper_equivalent(&CableParams::light());
    let params = AssessParams::default()
        .with_wind_speeds(speeds.clone())
        .with_air_density(PAPER_DENSITY);
    let a = assess_cable_with_ensemble(&scenario, &members, &cable, &params).unwrap();
    let map = speed_radius_probability(&members, &speeds, &[0.0]).unwrap();
    for (i, v) in a.modes[0].speeds.iter().enumerate() {
        let p = v.probability_unstable.unwrap();
        assert!(
            (p - map.unstable_at(i, 0)).abs() < 1e-12,
            "U = {}: {p} against {}",
            v.wind_speed,
            map.unstable_at(i, 0)
        );
    }
}
