//! The strip model of a whole cable (`stay_cable::assess::strip`): a uniform cable is the section
//! model at every speed, the strips converge at second order, the mode shapes are the sagging
//! cable's (against a finite-difference eigenproblem), a rivulet over part of the span, and the
//! refusals.
#![allow(clippy::unwrap_used, clippy::expect_used, clippy::panic)]

use nalgebra::{DMatrix, SymmetricEigen};
use stay_cable::Scenario;
use stay_cable::assess::{
    AssessParams, Cable, Damping, Frequencies, ModeShape, RivuletInput, STANDARD_GRAVITY,
    StripParams, WindProfile, assess_cable, assess_cable_strips,
};

fn cable(modes: Vec<u32>, frequencies: Frequencies) -> Cable {
    Cable {
        name: "strip test".into(),
        diameter: 0.16,
        mass: 60.0,
        length: 150.0,
        inclination: 30f64.to_radians(),
        wind_yaw: 60f64.to_radians(),
        frequencies,
        damping: Damping::both(0.002),
        rivulet: RivuletInput::Mass(0.2),
        modes,
    }
}

fn speeds() -> Vec<f64> {
    (16..=64).map(|k| 0.25 * f64::from(k)).collect()
}

#[test]
fn a_uniform_cable_is_the_section_model_at_every_speed() {
    let scenario = Scenario::paper_light().unwrap();
    let cable = cable(vec![2], Frequencies::Fundamental { frequency: 0.8 });
    let params = AssessParams::default().with_wind_speeds(speeds());
    let strip = StripParams::default().with_strips(12).with_sag(false);
    let strips = assess_cable_strips(&scenario, &cable, &params, &strip).unwrap();
    let section = assess_cable(&scenario, &cable, &params).unwrap();
    let (mut compared, mut unstable) = (0, 0);
    for (s, v) in strips.speeds.iter().zip(&section.modes[0].speeds) {
        match v.outcome {
            stay_cable::assess::SpeedOutcome::Analysed {
                stability_index,
                required,
                ..
            } => {
                assert!((s.wet_fraction - 1.0).abs() < 1e-12);
                let lambda = s.mode_indices[0];
                assert!(
                    (lambda - stability_index).abs() < 1e-9 * (1.0 + stability_index.abs()),
                    "U = {}: strips {lambda:e}, section {stability_index:e}",
                    s.wind_speed
                );
                compared += 1;
                // the modal system's required damping is the section's (both bisected to 1e-6)
                if stability_index > 0.0 {
                    let (strip, section) = (s.required_damping.ratio(), required.ratio());
                    assert!(
                        (strip - section).abs() < 3e-6,
                        "U = {}: required {strip} against {section}",
                        s.wind_speed
                    );
                    unstable += 1;
                }
            }
            stay_cable::assess::SpeedOutcome::NoEquilibrium => {
                assert!(s.wet_fraction.abs() < 1e-12, "U = {}", s.wind_speed);
            }
        }
    }
    assert!(compared > 20, "only {compared} speeds with a rivulet");
    assert!(
        unstable > 0,
        "no unstable speed to compare the required damping at"
    );
}

/// A sagging cable in a sheared wind: Lambda_1 at one speed for N strips.
fn sheared_lambda(strips: usize) -> (f64, f64) {
    let scenario = Scenario::paper_light().unwrap();
    let cable = cable(
        vec![1, 2, 3],
        Frequencies::Tension {
            tension: 3.0e6,
            axial_stiffness: Some(2.0e9),
        },
    );
    let params = AssessParams::default().with_wind_speeds(vec![10.0]);
    let strip = StripParams::default().with_strips(strips).with_profile(
        WindProfile::PowerLaw { exponent: 0.16 },
        10.0,
        20.0,
    );
    let a = assess_cable_strips(&scenario, &cable, &params, &strip).unwrap();
    (a.speeds[0].mode_indices[0], a.speeds[0].wet_fraction)
}

#[test]
fn the_strips_converge_at_second_order() {
    let levels: Vec<(f64, f64)> = [10, 20, 40, 80].into_iter().map(sheared_lambda).collect();
    for (lambda, wet) in &levels {
        assert!(lambda.is_finite());
        assert!(
            (wet - 1.0).abs() < 1e-12,
            "a dry strip at this speed: {wet}"
        );
    }
    let differences: Vec<f64> = levels.windows(2).map(|w| (w[1].0 - w[0].0).abs()).collect();
    // the midpoint rule: each halving of the strip length divides the change by 4 or more (the
    // sines' products vanish at the anchorages, so the h^2 term of Euler-Maclaurin nearly does)
    for pair in differences.windows(2) {
        let ratio = pair[0] / pair[1];
        assert!(ratio > 3.5, "changes {differences:?}, ratio {ratio}");
    }
    // at the default 40 strips Lambda_1 is within 1e-6 of its value with twice as many
    let default = StripParams::default().strips;
    assert_eq!(default, 40);
    assert!(
        differences[2] < 1e-6 * levels[3].0.abs().max(1e-3),
        "{differences:?}"
    );
}

#[test]
fn the_sagging_cables_mode_is_irvines() {
    // a finite-difference sagging cable (Irvine's linear theory): H v'' + (m g cos(theta) / H) h
    // = m v_TT with h = (EA / L) (m g cos(theta) / H) integral v ds, fixed ends
    let tension = 1.5e6;
    let ea = 2.0e9;
    let c = Cable {
        mass: 80.0,
        length: 200.0,
        ..cable(
            vec![1],
            Frequencies::Tension {
                tension,
                axial_stiffness: Some(ea),
            },
        )
    };
    let lambda2 = c.irvine_parameter(STANDARD_GRAVITY).unwrap();
    assert!((5.0..20.0).contains(&lambda2), "lambda^2 {lambda2}");
    let nodes = 400;
    let h = c.length / (nodes as f64 + 1.0);
    let weight = c.mass * STANDARD_GRAVITY * c.inclination.cos() / tension;
    let rank_one = ea / c.length * weight * weight * h;
    let stiffness = DMatrix::from_fn(nodes, nodes, |i, k| {
        let string = match i.abs_diff(k) {
            0 => 2.0 * tension / (h * h),
            1 => -tension / (h * h),
            _ => 0.0,
        };
        (string + rank_one) / c.mass
    });
    let eigen = SymmetricEigen::new(stiffness);
    // the lowest mode symmetric about mid-span
    let symmetric = (0..nodes)
        .filter(|&j| {
            let v = eigen.eigenvectors.column(j);
            (v[0] - v[nodes - 1]).abs() < 1e-6 * v.amax()
        })
        .min_by(|&a, &b| eigen.eigenvalues[a].total_cmp(&eigen.eigenvalues[b]))
        .unwrap();
    let fd_frequency = eigen.eigenvalues[symmetric].sqrt() / std::f64::consts::TAU;
    let sections = c.mode_sections(1.25, STANDARD_GRAVITY).unwrap();
    let irvine = sections[0].frequency_in_plane;
    assert!(
        (fd_frequency - irvine).abs() < 2e-5 * irvine,
        "finite differences {fd_frequency} Hz, Irvine {irvine} Hz"
    );
    let taut = sections[0].frequency_out_of_plane;
    assert!(
        irvine > 1.05 * taut,
        "the sag should stiffen the mode: {irvine} against {taut}"
    );
    let (out_of_plane, in_plane) = c.mode_shapes(1, STANDARD_GRAVITY);
    assert!(matches!(in_plane, ModeShape::IrvineSymmetric { .. }));
    assert!(matches!(out_of_plane, ModeShape::Sine { number: 1, .. }));
    let v = eigen.eigenvectors.column(symmetric);
    let middle = v[nodes / 2 - 1].max(v[nodes / 2]).abs().max(v.amax());
    let sign = if v[nodes / 2] > 0.0 { 1.0 } else { -1.0 };
    let worst = (0..nodes)
        .map(|i| {
            let s = (i as f64 + 1.0) * h;
            (sign * v[i] / middle - in_plane.at(s)).abs()
        })
        .fold(0.0, f64::max);
    assert!(worst < 1e-4, "shape differs by {worst}");
    // the ends are fixed and mid-span is 1
    assert!(in_plane.at(0.0).abs() < 1e-12 && in_plane.at(c.length).abs() < 1e-10);
    assert!((in_plane.at(0.5 * c.length) - 1.0).abs() < 1e-12);
}

#[test]
fn a_rivulet_over_part_of_the_span() {
    let scenario = Scenario::paper_light().unwrap();
    let c = cable(vec![1], Frequencies::Fundamental { frequency: 0.8 });
    let params = AssessParams::default().with_wind_speeds(vec![10.0]);
    let whole = StripParams::default().with_strips(20).with_sag(false);
    let part = whole.with_wet_span(0.0, 0.25 * c.length);
    let full = assess_cable_strips(&scenario, &c, &params, &whole).unwrap();
    let quarter = assess_cable_strips(&scenario, &c, &params, &part).unwrap();
    assert!((full.speeds[0].wet_fraction - 1.0).abs() < 1e-12);
    assert!((quarter.speeds[0].wet_fraction - 0.25).abs() < 1e-12);
    let amplitude = &quarter.speeds[0].rivulet_amplitude;
    assert!(amplitude[5..].iter().all(|&a| a == 0.0));
    // the rivulet on a quarter of the span changes the cable's damping, and a wet span that
    // takes in every station is the whole cable's to the bit
    let dry = assess_cable_strips(
        &scenario,
        &c,
        &params,
        &whole.with_wet_span(c.length - 1e-3, c.length),
    )
    .unwrap();
    assert!(dry.speeds[0].wet_fraction.abs() < 1e-12);
    let (d, q, f) = (
        dry.speeds[0].mode_indices[0],
        quarter.speeds[0].mode_indices[0],
        full.speeds[0].mode_indices[0],
    );
    assert!(
        (q - d).abs() > 1e-6 && (q - f).abs() > 1e-6,
        "dry {d}, quarter {q}, whole {f}"
    );
    let all =
        assess_cable_strips(&scenario, &c, &params, &whole.with_wet_span(0.0, c.length)).unwrap();
    assert_eq!(all.speeds[0], full.speeds[0]);
}

#[test]
fn bad_strip_inputs_are_refused_by_name() {
    let scenario = Scenario::paper_light().unwrap();
    let c = cable(vec![1], Frequencies::Fundamental { frequency: 0.8 });
    let params = AssessParams::default().with_wind_speeds(vec![10.0]);
    let refused = |strip: StripParams| {
        assess_cable_strips(&scenario, &c, &params, &strip)
            .unwrap_err()
            .to_string()
    };
    assert!(refused(StripParams::default().with_strips(0)).contains("strips"));
    // no more strips than the highest mode's number: its shape would alias onto a lower mode's
    // (10 strips gave the control cable's mode 20 Lambda = 8e5)
    let high = cable(vec![1, 12], Frequencies::Fundamental { frequency: 0.8 });
    let aliased = assess_cable_strips(
        &scenario,
        &high,
        &params,
        &StripParams::default().with_strips(12),
    )
    .unwrap_err()
    .to_string();
    assert!(
        aliased.contains("strips") && aliased.contains("12"),
        "{aliased}"
    );
    assert!(
        assess_cable_strips(
            &scenario,
            &high,
            &params,
            &StripParams::default().with_strips(13)
        )
        .is_ok()
    );
    assert!(refused(StripParams::default().with_wet_span(100.0, 50.0)).contains("wet span end"));
    let profile = WindProfile::PowerLaw { exponent: -0.2 };
    assert!(refused(StripParams::default().with_profile(profile, 10.0, 10.0)).contains("exponent"));
    let log = WindProfile::Logarithmic {
        roughness_length: 20.0,
    };
    assert!(refused(StripParams::default().with_profile(log, 10.0, 10.0)).contains("roughness"));
}

#[test]
fn a_rain_forms_the_strips_rivulets_from_its_film_along_the_span() {
    let scenario = Scenario::paper_light().unwrap();
    let dry_cable = cable(vec![1], Frequencies::Fundamental { frequency: 0.8 });
    let rain = Cable {
        rivulet: RivuletInput::rain_at_mid_length(10.0, dry_cable.length),
        ..dry_cable.clone()
    };
    let params = AssessParams::default().with_wind_speeds((10..=16).map(f64::from).collect());
    let strip = StripParams::default().with_strips(10);
    let rained = assess_cable_strips(&scenario, &rain, &params, &strip).unwrap();
    let assumed = assess_cable_strips(&scenario, &dry_cable, &params, &strip).unwrap();
    // the film's upper rivulet forms on the span at some speeds, its angle and water are the
    // film's, not the assumed mass's equilibrium
    assert!(rained.speeds.iter().any(|s| s.wet_fraction > 0.0));
    for s in &rained.speeds {
        assert!((0.0..=1.0).contains(&s.wet_fraction) && s.growth_rate.is_finite());
    }
    assert!(
        rained
            .speeds
            .iter()
            .zip(&assumed.speeds)
            .any(|(r, a)| r.mode_indices != a.mode_indices)
    );
    // a run in time takes the rain too
    let run = stay_cable::assess::strip_run(
        &scenario,
        &rain,
        &params,
        &strip,
        14.0,
        &stay_cable::assess::StripRunParams::default().with_duration(5.0),
    )
    .unwrap();
    assert!(run.energy_residual < 1e-5, "{:e}", run.energy_residual);
}

/// Fred Hartman 13S of the example inventory (its assumed values).
fn hartman_13s() -> Cable {
    Cable {
        name: "Fred Hartman 13S".into(),
        diameter: 0.19,
        mass: 32.5,
        length: 59.523,
        inclination: 30f64.to_radians(),
        wind_yaw: 45f64.to_radians(),
        frequencies: Frequencies::Tension {
            tension: 1.65e6,
            axial_stiffness: None,
        },
        damping: Damping::both(0.0015),
        rivulet: RivuletInput::Mass(0.283),
        modes: vec![1, 2, 3],
    }
}

#[test]
fn a_run_in_time_decays_at_the_linear_strip_models_rate_and_keeps_its_energy_balance() {
    use stay_cable::assess::{StripRunParams, strip_run};
    let scenario = Scenario::paper_light().unwrap();
    let params = AssessParams::default();
    let strip = StripParams::default().with_strips(10);
    let run = strip_run(
        &scenario,
        &hartman_13s(),
        &params,
        &strip,
        12.0,
        &StripRunParams::default().with_duration(120.0),
    )
    .unwrap();
    assert!((run.wet_fraction - 1.0).abs() < 1e-12);
    assert!(run.linear_growth_rate < 0.0);
    // once the faster modes have died away the envelope decays at the leading eigenvalue's rate
    let late = run.envelope_growth(72.0, 120.0);
    assert!(
        (late - run.linear_growth_rate).abs() < 0.02 * run.linear_growth_rate.abs(),
        "envelope {late:e} 1/s against the linear {:e} 1/s",
        run.linear_growth_rate
    );
    assert!(
        run.energy_residual < 1e-5,
        "energy residual {:e}",
        run.energy_residual
    );
    // a bad run is refused by name
    let message = strip_run(
        &scenario,
        &hartman_13s(),
        &params,
        &strip,
        12.0,
        &StripRunParams::default().with_duration(-1.0),
    )
    .unwrap_err()
    .to_string();
    assert!(message.contains("run duration (s)"), "{message}");
}

#[test]
fn the_critical_wet_length_is_the_first_stretch_that_goes_unstable() {
    use stay_cable::assess::{WetPlacement, critical_wet_length};
    let scenario = Scenario::paper_light().unwrap();
    let cable = hartman_13s();
    let params = AssessParams::default().with_wind_speeds(vec![10.2]);
    let strip = StripParams::default().with_strips(10).with_sag(false);
    let whole = assess_cable_strips(&scenario, &cable, &params, &strip).unwrap();
    assert!(whole.speeds[0].mode_indices[0] > 0.0 && whole.speeds[0].wet_fraction >= 1.0);
    let width = cable.length / 10.0;
    for placement in [
        WetPlacement::FromLowerAnchorage,
        WetPlacement::Centred,
        WetPlacement::FromUpperAnchorage,
    ] {
        let critical = critical_wet_length(&scenario, &cable, &params, &strip, 10.2, 0, placement)
            .unwrap()
            .unwrap();
        assert!(critical.stability_index > 0.0 && critical.fraction <= 1.0);
        // one strip shorter is not unstable (or there is nothing shorter)
        let strips = (critical.length / width).round() as usize;
        if strips > 1 {
            let (from, to) = placement.span((strips - 1) as f64 * width, cable.length);
            let shorter = strip.with_wet_span(
                (from + 0.25 * width).max(0.0),
                (to - 0.25 * width).min(cable.length),
            );
            let a = assess_cable_strips(&scenario, &cable, &params, &shorter).unwrap();
            assert!(a.speeds[0].mode_indices[0] <= 0.0, "{placement:?}");
        }
    }
    // without sag or a profile the cable is symmetric: the stretch from either end is as long
    let lower = critical_wet_length(
        &scenario,
        &cable,
        &params,
        &strip,
        10.2,
        0,
        WetPlacement::FromLowerAnchorage,
    )
    .unwrap()
    .unwrap();
    let upper = critical_wet_length(
        &scenario,
        &cable,
        &params,
        &strip,
        10.2,
        0,
        WetPlacement::FromUpperAnchorage,
    )
    .unwrap()
    .unwrap();
    assert!(
        (lower.length - upper.length).abs() < 1e-9,
        "{} against {}",
        lower.length,
        upper.length
    );
    assert!(
        critical_wet_length(
            &scenario,
            &cable,
            &params,
            &strip,
            10.2,
            3,
            WetPlacement::Centred
        )
        .is_err()
    );
}
