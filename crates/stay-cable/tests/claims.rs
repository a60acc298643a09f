//! Every claim verdict: agreeing evidence agrees, contrary evidence differs with the reason a
//! difference is expected, missing evidence cannot be compared.
#![allow(clippy::unwrap_used, clippy::expect_used, clippy::panic)]

use stay_cable::claims::Basis;
use stay_cable::experiments::overlap::{OverlapNumbers, interval_containment, interval_overlap};
use stay_cable::{Claim, Evidence, Outcome};

/// Evidence that satisfies the claim, and evidence that contradicts it.
fn cases(claim: Claim) -> (Vec<Evidence>, Vec<Evidence>) {
    use Evidence as E;
    let (good, bad) = match claim {
        // the stable range and the trend in R_c both
        Claim::StableRangeLightDamping => {
            return (
                vec![
                    E::StableRange {
                        widest_at_zero_radius: Some((9.35, 12.4)),
                    },
                    E::StableLengths {
                        at_zero_radius: 3.0,
                        at_largest_radius: 1.0,
                    },
                ],
                vec![
                    E::StableRange {
                        widest_at_zero_radius: Some((9.9, 16.0)),
                    },
                    E::StableLengths {
                        at_zero_radius: 6.0,
                        at_largest_radius: 6.0,
                    },
                ],
            );
        }
        // a rivulet mode grows, and the cable's motion does not
        Claim::RivuletModeAt105Rc10 => {
            return (
                vec![growth(1e-3, 0.95, true), trend(0.010, 0.0102)],
                vec![growth(1e-3, 0.95, true), trend(0.010, 0.03)],
            );
        }
        other => single_cases(other),
    };
    (vec![good], vec![bad])
}

/// The cable-motion trend of claim 13 with these peaks over 0-25 s and 25-50 s, m.
fn trend(first_half: f64, second_half: f64) -> Evidence {
    Evidence::CableMotionTrend {
        first_half,
        second_half,
    }
}

/// Cable-mode bands: `count` of them, the widest `width` m/s wide.
fn bands(count: usize, width: f64) -> Evidence {
    Evidence::CableModeBands {
        count,
        widest: (count > 0).then_some(((9.25, 9.25 + width - 0.0025), width)),
        step: 0.0025,
        range: (6.0, 18.0),
    }
}

fn growth(lambda: f64, delta: f64, oscillatory: bool) -> Evidence {
    Evidence::Growth {
        lambda,
        delta,
        oscillatory,
        runner_up_lambda: lambda - 1e-4,
        runner_up_delta: 0.1,
    }
}

/// The cases of the claims that rest on one piece of evidence.
fn single_cases(claim: Claim) -> (Evidence, Evidence) {
    use Evidence as E;
    match claim {
        Claim::MostlyRivuletModes => (
            E::RivuletModes {
                fraction: Some(0.8),
            },
            E::RivuletModes {
                fraction: Some(0.2),
            },
        ),
        Claim::NarrowCableModeRanges => (bands(2, 0.04), bands(3, 1.2)),
        // a cable mode must grow: a growing rivulet mode is contrary evidence
        Claim::GrowthAt9254 | Claim::GrowthAt12605 => {
            (growth(1e-3, 0.5, true), growth(1e-3, 0.99, true))
        }
        Claim::MonotonicGrowthAt1268 => (growth(1e-3, 0.99, false), growth(1e-3, 0.99, true)),
        Claim::StableAt105Rc0 | Claim::StableAt105Rc5 => {
            (growth(-1e-3, 0.5, true), growth(1e-3, 0.5, true))
        }
        Claim::HeavyDampingRadius => (
            E::StableLengths {
                at_zero_radius: 3.0,
                at_largest_radius: 1.0,
            },
            E::StableLengths {
                at_zero_radius: 3.0,
                at_largest_radius: 3.5,
            },
        ),
        Claim::TorqueM1Dominates => (
            E::TorqueRatio {
                m1_over_m2: 4.0,
                ci95: 0.1,
            },
            // above 1 but not beyond its interval: not shown to dominate
            E::TorqueRatio {
                m1_over_m2: 1.05,
                ci95: 0.1,
            },
        ),
        Claim::PhiStarInsensitive => (
            E::PhiStarSensitivity {
                lift_spread_at_40: Some(0.01),
            },
            E::PhiStarSensitivity {
                lift_spread_at_40: Some(0.5),
            },
        ),
        Claim::CoupledOverlap => (
            E::CoupledModels {
                lambda_linear: -1e-3,
                quasi_completed: true,
                vortex_phi_late: 0.1,
                quasi_end: Some(60.0),
                overlap: Some(overlap(0.8, 0.6)),
            },
            // the quasi-steady run completed, but its rivulet covers another range
            E::CoupledModels {
                lambda_linear: -1e-3,
                quasi_completed: true,
                vortex_phi_late: 0.1,
                quasi_end: Some(60.0),
                overlap: Some(overlap(0.8, 0.3)),
            },
        ),
        Claim::StableRangeLightDamping | Claim::RivuletModeAt105Rc10 => {
            unreachable!("two pieces of evidence")
        }
    }
}

/// The overlap numbers with these overlaps of Y - Y0 and phi - phi0 (the rest illustrative).
fn overlap(transverse: f64, rivulet: f64) -> OverlapNumbers {
    OverlapNumbers {
        window: (30.0, 60.0),
        overlaps: (transverse, rivulet),
        containments: (1.0, 1.0),
        rms_ratios: (1.0, 1.0),
        mean_phi: (1.0, 1.1),
    }
}

#[test]
fn every_claim_agrees_with_agreeing_evidence_and_differs_with_contrary_evidence() {
    for claim in Claim::ALL {
        let (good, bad) = cases(claim);
        let agrees = claim.verdict(&good);
        assert_eq!(agrees.outcome, Outcome::Agrees, "{claim:?}: {agrees:?}");
        assert!(agrees.reason.is_none(), "{claim:?}");
        let differs = claim.verdict(&bad);
        assert_eq!(differs.outcome, Outcome::Differs, "{claim:?}: {differs:?}");
        assert_eq!(
            differs.reason.as_deref(),
            Some(claim.basis().reason()),
            "{claim:?}"
        );
        assert!(!differs.ours.is_empty());
    }
}

#[test]
fn a_claim_without_its_evidence_cannot_be_compared() {
    for claim in Claim::ALL {
        // evidence of another kind only
        let other = if matches!(claim, Claim::TorqueM1Dominates) {
            bands(1, 0.01)
        } else {
            Evidence::TorqueRatio {
                m1_over_m2: 2.0,
                ci95: 0.1,
            }
        };
        let v = claim.verdict(&[other]);
        assert_eq!(v.outcome, Outcome::CannotBeCompared, "{claim:?}: {v:?}");
        assert!(v.reason.unwrap_or_default().contains(claim.figure()));
        assert_eq!(claim.verdict(&[]).outcome, Outcome::CannotBeCompared);
    }
}

#[test]
fn the_claim_picks_its_own_kind_among_several() {
    let evidence = [
        Evidence::RivuletModes {
            fraction: Some(0.9),
        },
        Evidence::StableRange {
            widest_at_zero_radius: Some((9.3, 12.5)),
        },
        Evidence::StableLengths {
            at_zero_radius: 3.2,
            at_largest_radius: 0.0,
        },
    ];
    for claim in [
        Claim::StableRangeLightDamping,
        Claim::MostlyRivuletModes,
        Claim::HeavyDampingRadius,
    ] {
        assert_eq!(
            claim.verdict(&evidence).outcome,
            Outcome::Agrees,
            "{claim:?}"
        );
    }
}

#[test]
fn borderline_and_absent_values_are_verdicts_not_panics() {
    // no stable speed at all, no unstable point, fewer than two phi* series: each a difference
    let none = [
        (
            Claim::StableRangeLightDamping,
            Evidence::StableRange {
                widest_at_zero_radius: None,
            },
        ),
        (
            Claim::MostlyRivuletModes,
            Evidence::RivuletModes { fraction: None },
        ),
        (
            Claim::PhiStarInsensitive,
            Evidence::PhiStarSensitivity {
                lift_spread_at_40: None,
            },
        ),
    ];
    for (claim, evidence) in none {
        assert_eq!(
            claim.verdict(&[evidence]).outcome,
            Outcome::Differs,
            "{claim:?}"
        );
    }
    // Lambda exactly 0 is neither growth nor stability
    let zero = growth(0.0, 0.5, true);
    assert_eq!(
        Claim::GrowthAt9254.verdict(&[zero]).outcome,
        Outcome::Differs
    );
    assert_eq!(
        Claim::StableAt105Rc0.verdict(&[zero]).outcome,
        Outcome::Differs
    );
    // a trend of the numerics' size is not the claim's material effect: the committed full
    // run's stable length shrank from 6.579 to 6.573 m/s (0.1 %), which differs; 6 % agrees
    let shrink = |to: f64| {
        Claim::HeavyDampingRadius.verdict(&[Evidence::StableLengths {
            at_zero_radius: 6.579,
            at_largest_radius: to,
        }])
    };
    let tiny = shrink(6.573);
    assert_eq!(tiny.outcome, Outcome::Differs);
    assert!(tiny.ours.contains("shrinks by 0.1 %"), "{}", tiny.ours);
    assert_eq!(shrink(6.579 * 0.94).outcome, Outcome::Agrees);
    assert_eq!(shrink(6.579 * 0.96).outcome, Outcome::Differs);
}

#[test]
fn claim_5_needs_the_papers_range_and_a_material_trend_in_r_c() {
    let verdict = |range: (f64, f64), lengths: (f64, f64)| {
        Claim::StableRangeLightDamping.verdict(&[
            Evidence::StableRange {
                widest_at_zero_radius: Some(range),
            },
            Evidence::StableLengths {
                at_zero_radius: lengths.0,
                at_largest_radius: lengths.1,
            },
        ])
    };
    // the committed full run's R_c effect: the stable length grows by 0.1 %
    let immaterial = verdict((9.35, 12.4), (6.001, 6.005));
    assert_eq!(immaterial.outcome, Outcome::Differs);
    assert!(
        immaterial.ours.contains("grows by 0.1 %"),
        "{}",
        immaterial.ours
    );
    assert_eq!(verdict((9.35, 12.4), (3.1, 2.0)).outcome, Outcome::Agrees);
    // a material trend does not rescue the wrong range
    assert_eq!(verdict((9.9, 16.0), (3.1, 2.0)).outcome, Outcome::Differs);
    // without the trend's evidence the range alone does not agree
    let range_only = Claim::StableRangeLightDamping.verdict(&[Evidence::StableRange {
        widest_at_zero_radius: Some((9.35, 12.4)),
    }]);
    assert_eq!(range_only.outcome, Outcome::Differs);
}

#[test]
fn a_growth_verdict_names_the_runner_up_mode() {
    let v = Claim::StableAt105Rc0.verdict(&[growth(-4.7e-3, 0.803, true)]);
    assert!(
        v.ours
            .contains("runner-up mode Lambda = -0.00480, delta = 0.100"),
        "{}",
        v.ours
    );
    assert!(v.ours.contains("gap 2.1 % of |Lambda|"), "{}", v.ours);
}

#[test]
fn claims_are_listed_once_each_in_the_papers_order() {
    let figures: Vec<u32> = Claim::ALL
        .iter()
        .map(|c| c.figure().parse().unwrap_or(0))
        .collect();
    assert!(figures.windows(2).all(|w| w[0] < w[1]), "{figures:?}");
    let vortex = Claim::ALL
        .iter()
        .filter(|c| c.basis() == Basis::Vortex)
        .count();
    assert_eq!(vortex, 3);
    assert!(
        Claim::PhiStarInsensitive
            .verdict(&cases(Claim::PhiStarInsensitive).0)
            .not_comparable
            .is_some()
    );
}

#[test]
fn the_overlap_of_two_ranges_is_their_intersection_over_their_union() {
    assert!((interval_overlap((0.0, 2.0), (1.0, 3.0)) - 1.0 / 3.0).abs() < 1e-15);
    assert!((interval_overlap((0.0, 1.0), (0.0, 1.0)) - 1.0).abs() < 1e-15);
    assert!(interval_overlap((0.0, 1.0), (2.0, 3.0)).abs() < 1e-15);
    assert!((interval_overlap((0.0, 4.0), (1.0, 2.0)) - 0.25).abs() < 1e-15);
    assert!((interval_overlap((0.5, 0.5), (0.5, 0.5)) - 1.0).abs() < 1e-15);
}

#[test]
fn the_containment_of_two_ranges_is_the_narrower_ones_share_inside_the_wider() {
    // one inside the other: containment 1 where the overlap is 0.25
    assert!((interval_containment((0.0, 4.0), (1.0, 2.0)) - 1.0).abs() < 1e-15);
    assert!((interval_containment((0.0, 2.0), (1.0, 3.0)) - 0.5).abs() < 1e-15);
    assert!(interval_containment((0.0, 1.0), (2.0, 3.0)).abs() < 1e-15);
    assert!((interval_containment((0.5, 0.5), (0.0, 1.0)) - 1.0).abs() < 1e-15);
    assert!(interval_containment((1.5, 1.5), (0.0, 1.0)).abs() < 1e-15);
    // the claim names both readings and keeps the overlap's verdict
    let numbers = OverlapNumbers {
        containments: (1.0, 0.9),
        ..overlap(0.25, 0.3)
    };
    assert!(!numbers.agrees() && numbers.agrees_as_containment());
}

#[test]
fn claim_7_refuses_no_band_a_wide_band_and_too_many_bands() {
    let claim = Claim::NarrowCableModeRanges;
    for (evidence, outcome) in [
        (bands(1, 0.01), Outcome::Agrees),
        (bands(2, 0.1), Outcome::Agrees),
        (bands(0, 0.0), Outcome::Differs),
        (bands(2, 0.11), Outcome::Differs),
        (bands(3, 0.01), Outcome::Differs),
    ] {
        let v = claim.verdict(&[evidence]);
        assert_eq!(v.outcome, outcome, "{evidence:?}: {v:?}");
    }
}

#[test]
fn claims_about_a_mode_name_its_character_and_claim_13_needs_both_halves() {
    let v = Claim::GrowthAt9254.verdict(&[growth(1e-3, 0.99, true)]);
    assert!(v.ours.contains("a rivulet mode grows"), "{v:?}");
    let v = Claim::MonotonicGrowthAt1268.verdict(&[growth(1e-3, 0.5, false)]);
    assert!(v.ours.contains("a cable mode grows"), "{v:?}");
    // the mode agrees, but the cable history is missing: differs, and says so
    let v = Claim::RivuletModeAt105Rc10.verdict(&[growth(1e-3, 0.95, true)]);
    assert_eq!(v.outcome, Outcome::Differs);
    assert!(v.ours.contains("no cable history"), "{v:?}");
    // the cable's motion agrees, but the growing mode is a cable mode
    let v = Claim::RivuletModeAt105Rc10.verdict(&[growth(1e-3, 0.5, true), trend(0.01, 0.009)]);
    assert_eq!(v.outcome, Outcome::Differs);
}
