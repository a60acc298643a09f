//! The claims of the paper's text, each checked against typed evidence from an experiment.
//!
//! A claim is a sentence of the paper with the figure that supports it; its [`Evidence`] is a
//! struct of the numbers our experiment produced for it (no string keys, no NaN defaults), and
//! [`Claim::verdict`] says whether ours agree, differ (with the reason a difference is expected)
//! or cannot be compared.

use serde::{Deserialize, Serialize};

use crate::experiments::coupled::ModelComparison;
use crate::experiments::linear::{
    CableModeBands, LinearHistory, RIVULET_MODE_CHARACTER, SpeedRadiusStudy, is_oscillatory,
};
use crate::experiments::overlap::{OVERLAP_AGREES, OverlapNumbers, model_overlap};
use cable_coupled::Trajectory;
use cable_linear::Analysis;

use crate::text::signed;

mod words;

use words::{cable_trend_verdict, growth_text, mode_words, narrow_bands_verdict, shrink_verdict};

/// The smallest relative effect a trend claim needs to agree (claims 5 and 14: the stable length
/// must shrink by more than this fraction of its value at R_c = 0). A 0.1 % change is a trend of the
/// numerics' size, not the material effect the paper describes.
pub const MATERIAL_EFFECT: f64 = 0.05;

/// The widest a band of cable-mode instability may be and still count as one of the paper's
/// "small ranges" (claim 7), m/s: the paper's are 0.01 and 0.04 m/s wide; 0.1 m/s allows a
/// different coefficient set bands more than twice as wide, and is 1.4 % of the paper's 9-16 m/s.
pub const NARROW_BAND: f64 = 0.1;

/// The span of claim 13's cable-motion trend, s ("in the first 50 s").
pub const CABLE_TREND_SPAN: f64 = 50.0;

/// Why our numbers may differ from the paper's.
#[derive(Debug, Clone, Copy, PartialEq, Eq, Serialize, Deserialize)]
pub enum Basis {
    /// Linear results depend on the coefficient set, which is not the paper's.
    Linear,
    /// Vortex results: the paper's numerical choices are not stated and its figures are pictures.
    Vortex,
}

impl Basis {
    /// The reason a difference is expected.
    pub fn reason(self) -> &'static str {
        match self {
            Self::Linear => {
                "our coefficients are the vortex-derived default set, not the paper's wind-tunnel data, and phi0(U) is the frictionless equilibrium, not Fig. 4"
            }
            Self::Vortex => {
                "the paper does not state the numerical choices of its vortex method (birth offset, sheet cutting, time integration, averaging) and its figures exist only as pictures; ours are in docs/vortex2d.md"
            }
        }
    }
}

/// The numbers an experiment produced for the claims that rest on it.
#[derive(Debug, Clone, Copy, PartialEq, Serialize, Deserialize)]
pub enum Evidence {
    /// The widest stable speed interval at R_c = 0, m/s (Figs 5, 14).
    StableRange {
        /// The interval, if any speed is stable.
        widest_at_zero_radius: Option<(f64, f64)>,
    },
    /// The share of unstable grid points whose leading mode is a rivulet mode (delta > 0.9).
    RivuletModes {
        /// The share, if any point is unstable.
        fraction: Option<f64>,
    },
    /// The speed bands at R_c = 0 where a cable mode grows (Lambda > 0, delta < 0.9), sought over
    /// the whole speed range (Fig. 7; [`crate::experiments::linear::cable_mode_bands`]).
    CableModeBands {
        /// The number of bands.
        count: usize,
        /// The widest band's first and last flagged speed, m/s, and its width to within a grid
        /// step, m/s.
        widest: Option<((f64, f64), f64)>,
        /// The grid step, m/s.
        step: f64,
        /// The speeds searched, m/s.
        range: (f64, f64),
    },
    /// The cable's motion over the first 50 s of a linear history (Fig. 13): the peak of
    /// sqrt((X - X0)^2 + (Y - Y0)^2) over 0-25 s and over 25-50 s, m.
    CableMotionTrend {
        /// Over the first half.
        first_half: f64,
        /// Over the second half.
        second_half: f64,
    },
    /// The linear analysis of one history (Figs 8-13).
    Growth {
        /// Lambda (dimensionless time).
        lambda: f64,
        /// delta of the leading mode.
        delta: f64,
        /// Whether the leading eigenvalue is complex.
        oscillatory: bool,
        /// The real part of the runner-up mode (the leader's conjugate set aside).
        runner_up_lambda: f64,
        /// delta of the runner-up mode.
        runner_up_delta: f64,
    },
    /// Total stable length at R_c = 0 and at the largest R_c of a sweep, m/s.
    StableLengths {
        /// At R_c = 0.
        at_zero_radius: f64,
        /// At the largest R_c.
        at_largest_radius: f64,
    },
    /// rms M_1 / rms M_2 of a fixed-rivulet run (Fig. 18).
    TorqueRatio {
        /// The ratio.
        m1_over_m2: f64,
        /// Its 95 % half-width.
        ci95: f64,
    },
    /// The spread of mean C_l at 40 deg over phi* = 30-40 deg (Fig. 23).
    PhiStarSensitivity {
        /// max - min, if at least two series have the angle.
        lift_spread_at_40: Option<f64>,
    },
    /// The three models of the coupled run (Fig. 24).
    CoupledModels {
        /// Lambda of the linear model at the run's phi0.
        lambda_linear: f64,
        /// Whether the quasi-steady run completed.
        quasi_completed: bool,
        /// Peak |phi - phi0| of the vortex-driven run over its last fifth, rad.
        vortex_phi_late: f64,
        /// The end of the quasi-steady run, s (where it stopped, if it did).
        quasi_end: Option<f64>,
        /// The measured overlap of the vortex-driven and quasi-steady runs
        /// ([`crate::experiments::overlap`]).
        overlap: Option<OverlapNumbers>,
    },
}

impl Evidence {
    /// A (U, R_c) study's stable range and lengths at its first and last radius, rivulet modes.
    pub fn of_speed_radius(study: &SpeedRadiusStudy) -> Vec<Self> {
        let mut evidence = vec![Self::RivuletModes {
            fraction: study.rivulet_mode_fraction(),
        }];
        if let (Some(first), Some(last)) = (study.boundaries.first(), study.boundaries.last()) {
            evidence.push(Self::StableRange {
                widest_at_zero_radius: first.widest_stable(),
            });
            evidence.push(Self::StableLengths {
                at_zero_radius: first.stable_length(),
                at_largest_radius: last.stable_length(),
            });
        }
        evidence
    }

    /// The evidence of a linear history.
    pub fn of_history(history: &LinearHistory) -> Self {
        Self::of_analysis(&history.analysis)
    }

    /// The growth evidence of one linear analysis: its leading mode and the runner-up.
    pub fn of_analysis(analysis: &Analysis) -> Self {
        let runner_up = analysis.modes.runner_up();
        Self::Growth {
            lambda: analysis.stability_index(),
            delta: analysis.mode_character(),
            oscillatory: is_oscillatory(analysis),
            runner_up_lambda: runner_up.stability_index,
            runner_up_delta: runner_up.mode_character,
        }
    }

    /// The evidence of a search for cable-mode bands (claim 7).
    pub fn of_cable_mode_bands(bands: &CableModeBands) -> Self {
        Self::CableModeBands {
            count: bands.bands.len(),
            widest: bands.widest(),
            step: bands.step,
            range: bands.range,
        }
    }

    /// The cable's motion over the first 50 s of `history` (claim 13); `None` if it is shorter.
    pub fn of_cable_motion(history: &LinearHistory) -> Option<Self> {
        let h = &history.history;
        if h.time.last().is_none_or(|&t| t < CABLE_TREND_SPAN) {
            return None;
        }
        let peak = |lo: f64, hi: f64| {
            h.time
                .iter()
                .zip(&h.states)
                .filter(|(t, _)| (lo..=hi).contains(*t))
                .map(|(_, s)| s.x.hypot(s.y))
                .fold(0.0, f64::max)
        };
        let half = CABLE_TREND_SPAN / 2.0;
        Some(Self::CableMotionTrend {
            first_half: peak(0.0, half),
            second_half: peak(half, CABLE_TREND_SPAN),
        })
    }

    /// The evidence of the coupled comparison.
    pub fn of_coupled(comparison: &ModelComparison) -> Self {
        Self::CoupledModels {
            lambda_linear: comparison.analysis.stability_index(),
            quasi_completed: comparison.quasi_completed(),
            vortex_phi_late: comparison.setup.late_peaks(&comparison.vortex)[2],
            quasi_end: comparison.quasi.as_ref().ok().map(Trajectory::end_time),
            overlap: model_overlap(comparison).map(|o| o.numbers()),
        }
    }
}

/// How a verdict came out.
#[derive(Debug, Clone, Copy, PartialEq, Eq, Serialize, Deserialize)]
pub enum Outcome {
    /// Ours agree with the claim.
    Agrees,
    /// Ours differ (the verdict gives the reason a difference is expected).
    Differs,
    /// There is nothing to compare (no evidence, or the paper's data are missing).
    CannotBeCompared,
}

/// A claim's verdict: the outcome, our numbers in words, and the reason where one is due.
#[derive(Debug, Clone, PartialEq, Serialize, Deserialize)]
pub struct Verdict {
    /// Agree, differ, or cannot be compared.
    pub outcome: Outcome,
    /// Our numbers, in words.
    pub ours: String,
    /// Why ours may differ, or why there is nothing to compare.
    pub reason: Option<String>,
    /// A part of the claim that cannot be compared at all (the paper's data are missing).
    pub not_comparable: Option<&'static str>,
}

/// The claims of the paper.
#[derive(Debug, Clone, Copy, PartialEq, Eq, Serialize, Deserialize)]
pub enum Claim {
    /// Fig. 5: stable 9.3-12.5 m/s at small R_c.
    StableRangeLightDamping,
    /// Fig. 6: unstable regions mostly delta > 0.9.
    MostlyRivuletModes,
    /// Fig. 7: delta < 0.9 with Lambda > 0 only in two narrow ranges.
    NarrowCableModeRanges,
    /// Fig. 8: U = 9.254 m/s grows.
    GrowthAt9254,
    /// Fig. 9: U = 12.605 m/s grows.
    GrowthAt12605,
    /// Fig. 10: U = 12.68 m/s, non-oscillatory growth.
    MonotonicGrowthAt1268,
    /// Fig. 11: U = 10.5 m/s, R_c = 0 stable.
    StableAt105Rc0,
    /// Fig. 12: U = 10.5 m/s, R_c = 5 mm stable.
    StableAt105Rc5,
    /// Fig. 13: U = 10.5 m/s, R_c = 10 mm unstable rivulet mode.
    RivuletModeAt105Rc10,
    /// Fig. 14: heavy damping still becomes unstable as R_c grows.
    HeavyDampingRadius,
    /// Fig. 18: M_1 dominates M_2.
    TorqueM1Dominates,
    /// Fig. 23: phi* = 35 deg fits, histories insensitive to phi* +- 5 deg.
    PhiStarInsensitive,
    /// Fig. 24: the two approaches overlap.
    CoupledOverlap,
}

impl Claim {
    /// Every claim, in the paper's order.
    pub const ALL: [Claim; 13] = [
        Self::StableRangeLightDamping,
        Self::MostlyRivuletModes,
        Self::NarrowCableModeRanges,
        Self::GrowthAt9254,
        Self::GrowthAt12605,
        Self::MonotonicGrowthAt1268,
        Self::StableAt105Rc0,
        Self::StableAt105Rc5,
        Self::RivuletModeAt105Rc10,
        Self::HeavyDampingRadius,
        Self::TorqueM1Dominates,
        Self::PhiStarInsensitive,
        Self::CoupledOverlap,
    ];

    /// The figure that addresses it (the paper's number).
    pub fn figure(self) -> &'static str {
        match self {
            Self::StableRangeLightDamping => "5",
            Self::MostlyRivuletModes => "6",
            Self::NarrowCableModeRanges => "7",
            Self::GrowthAt9254 => "8",
            Self::GrowthAt12605 => "9",
            Self::MonotonicGrowthAt1268 => "10",
            Self::StableAt105Rc0 => "11",
            Self::StableAt105Rc5 => "12",
            Self::RivuletModeAt105Rc10 => "13",
            Self::HeavyDampingRadius => "14",
            Self::TorqueM1Dominates => "18",
            Self::PhiStarInsensitive => "23",
            Self::CoupledOverlap => "24",
        }
    }

    /// What the paper says.
    pub fn text(self) -> &'static str {
        match self {
            Self::StableRangeLightDamping => {
                "Stable for 9.3 to 12.5 m/s at small R_c; unstable for R_c > 0.012 m except near 12.5 m/s."
            }
            Self::MostlyRivuletModes => "In unstable regions delta > 0.9 mostly.",
            Self::NarrowCableModeRanges => {
                "delta < 0.9 with Lambda > 0 only in 9.25-9.26 and 12.60-12.64 m/s."
            }
            Self::GrowthAt9254 => {
                "U = 9.254 m/s, R_c = 0: transverse oscillation grows from phi(0) = 0.1 rad."
            }
            Self::GrowthAt12605 => {
                "U = 12.605 m/s, R_c = 0: transverse oscillation grows from phi(0) = 0.1 rad."
            }
            Self::MonotonicGrowthAt1268 => {
                "U = 12.68 m/s: non-oscillatory growth of the rivulet angle."
            }
            Self::StableAt105Rc0 => "U = 10.5 m/s, R_c = 0: stable.",
            Self::StableAt105Rc5 => "U = 10.5 m/s, R_c = 0.005 m: stable.",
            Self::RivuletModeAt105Rc10 => {
                "U = 10.5 m/s, R_c = 0.01 m: unstable with delta > 0.9; cable motion non-increasing in the first 50 s."
            }
            Self::HeavyDampingRadius => "Heavy damping still becomes unstable as R_c grows.",
            Self::TorqueM1Dominates => {
                "Fixed rivulet at 40 deg, h_r = 0.2: the torque term M_1 dominates M_2."
            }
            Self::PhiStarInsensitive => {
                "phi* = 35 deg fits the measured averages (20-70 deg); histories insensitive to phi* +- 5 deg."
            }
            Self::CoupledOverlap => {
                "Coupled run at 10.5 m/s, heavy damping: the two approaches have a common overlap."
            }
        }
    }

    /// Why a difference is expected.
    pub fn basis(self) -> Basis {
        match self {
            Self::TorqueM1Dominates | Self::PhiStarInsensitive | Self::CoupledOverlap => {
                Basis::Vortex
            }
            _ => Basis::Linear,
        }
    }

    /// The verdict from the evidence of the claim's figure.
    pub fn verdict(self, evidence: &[Evidence]) -> Verdict {
        match self.check(evidence) {
            Some((agrees, ours)) => {
                let mut v = Verdict {
                    outcome: if agrees {
                        Outcome::Agrees
                    } else {
                        Outcome::Differs
                    },
                    ours,
                    reason: (!agrees).then(|| self.basis().reason().to_owned()),
                    not_comparable: None,
                };
                if self == Self::PhiStarInsensitive {
                    v.not_comparable = Some("the fit to measured averages (no data)");
                }
                v
            }
            None => Verdict {
                outcome: Outcome::CannotBeCompared,
                ours: "-".into(),
                reason: Some(format!(
                    "figure {} produced no evidence for this claim",
                    self.figure()
                )),
                not_comparable: None,
            },
        }
    }

    /// (agrees, our numbers) if the evidence holds what the claim needs.
    fn check(self, evidence: &[Evidence]) -> Option<(bool, String)> {
        use Evidence as E;
        let find = |want: fn(&E) -> bool| evidence.iter().copied().find(&want);
        let growth = || find(|e| matches!(e, E::Growth { .. }));
        match self {
            Self::StableRangeLightDamping => {
                let range = match find(|e| matches!(e, E::StableRange { .. }))? {
                    E::StableRange {
                        widest_at_zero_radius: Some((a, b)),
                    } => Some((a, b)),
                    _ => None,
                };
                let lengths = find(|e| matches!(e, E::StableLengths { .. }));
                let (range_agrees, range_text) = match range {
                    Some((a, b)) => (
                        (a - 9.3).abs() < 0.3 && (b - 12.5).abs() < 0.3,
                        format!("widest stable interval at R_c = 0: {a:.3}-{b:.3} m/s"),
                    ),
                    None => (false, "no stable speed at R_c = 0".to_owned()),
                };
                // the second half, "unstable for R_c > 0.012 m", is a trend in R_c: it needs a
                // material shrink of the stable length
                let (trend_agrees, trend_text) = match lengths {
                    Some(E::StableLengths {
                        at_zero_radius,
                        at_largest_radius,
                    }) => shrink_verdict(at_zero_radius, at_largest_radius),
                    _ => (false, "no stable length at the largest R_c".to_owned()),
                };
                Some((
                    range_agrees && trend_agrees,
                    format!("{range_text}; {trend_text}"),
                ))
            }
            Self::MostlyRivuletModes => match find(|e| matches!(e, E::RivuletModes { .. }))? {
                E::RivuletModes { fraction: Some(f) } => Some((
                    f > 0.5,
                    format!(
                        "delta > {RIVULET_MODE_CHARACTER} at {:.0} % of unstable points",
                        100.0 * f
                    ),
                )),
                _ => Some((false, "no unstable grid point".into())),
            },
            Self::NarrowCableModeRanges => match find(|e| matches!(e, E::CableModeBands { .. }))? {
                E::CableModeBands {
                    count,
                    widest,
                    step,
                    range,
                } => Some(narrow_bands_verdict(count, widest, step, range)),
                _ => None,
            },
            // "growing transverse oscillations of the cable", at speeds the paper places in its
            // region of delta <= 0.9: a cable mode must grow
            Self::GrowthAt9254 | Self::GrowthAt12605 => match growth()? {
                E::Growth { lambda, delta, .. } => Some((
                    lambda > 0.0 && delta <= RIVULET_MODE_CHARACTER,
                    format!(
                        "Lambda = {}, delta = {delta:.3}: {}",
                        signed(lambda),
                        mode_words(lambda, delta)
                    ),
                )),
                _ => None,
            },
            Self::MonotonicGrowthAt1268 => match growth()? {
                E::Growth {
                    lambda,
                    oscillatory,
                    delta,
                    ..
                } => Some((
                    lambda > 0.0 && !oscillatory,
                    format!(
                        "Lambda = {}, leading eigenvalue {}, delta = {delta:.3}: {}",
                        signed(lambda),
                        if oscillatory { "complex" } else { "real" },
                        mode_words(lambda, delta)
                    ),
                )),
                _ => None,
            },
            Self::StableAt105Rc0 | Self::StableAt105Rc5 => match growth()? {
                E::Growth {
                    lambda,
                    delta,
                    runner_up_lambda,
                    runner_up_delta,
                    ..
                } => Some((
                    lambda < 0.0,
                    growth_text((lambda, delta), (runner_up_lambda, runner_up_delta)),
                )),
                _ => None,
            },
            // both halves: a rivulet mode grows, and the cable's motion does not grow in 50 s
            Self::RivuletModeAt105Rc10 => {
                let (mode_agrees, mode_text) = match growth()? {
                    E::Growth {
                        lambda,
                        delta,
                        runner_up_lambda,
                        runner_up_delta,
                        ..
                    } => (
                        lambda > 0.0 && delta > RIVULET_MODE_CHARACTER,
                        growth_text((lambda, delta), (runner_up_lambda, runner_up_delta)),
                    ),
                    _ => return None,
                };
                let (trend_agrees, trend_text) =
                    match find(|e| matches!(e, E::CableMotionTrend { .. })) {
                        Some(E::CableMotionTrend {
                            first_half,
                            second_half,
                        }) => cable_trend_verdict(first_half, second_half),
                        _ => (false, "no cable history over the first 50 s".to_owned()),
                    };
                Some((
                    mode_agrees && trend_agrees,
                    format!("{mode_text}; {trend_text}"),
                ))
            }
            Self::HeavyDampingRadius => match find(|e| matches!(e, E::StableLengths { .. }))? {
                E::StableLengths {
                    at_zero_radius,
                    at_largest_radius,
                } => Some(shrink_verdict(at_zero_radius, at_largest_radius)),
                _ => None,
            },
            // dominates: the ratio's whole 95 % interval above 1
            Self::TorqueM1Dominates => match find(|e| matches!(e, E::TorqueRatio { .. }))? {
                E::TorqueRatio { m1_over_m2, ci95 } => Some((
                    m1_over_m2 - ci95 > 1.0,
                    format!(
                        "rms M_1 / rms M_2 = {m1_over_m2:.2} +- {ci95:.2} at 95 %; M_1 dominates when \
                     that interval lies above 1"
                    ),
                )),
                _ => None,
            },
            Self::PhiStarInsensitive => {
                match find(|e| matches!(e, E::PhiStarSensitivity { .. }))? {
                    E::PhiStarSensitivity {
                        lift_spread_at_40: Some(spread),
                    } => Some((
                        spread < 0.05,
                        format!("C_l at 40 deg varies by {spread:.3} over phi* = 30-40 deg"),
                    )),
                    _ => Some((false, "fewer than two phi* series at 40 deg".into())),
                }
            }
            Self::CoupledOverlap => match find(|e| matches!(e, E::CoupledModels { .. }))? {
                E::CoupledModels {
                    lambda_linear,
                    quasi_completed,
                    vortex_phi_late,
                    quasi_end,
                    overlap,
                } => {
                    let quasi = match (quasi_completed, quasi_end) {
                        (true, _) => "completed".to_owned(),
                        (false, Some(end)) => format!("stopped at {end:.3} s"),
                        (false, None) => "did not start".to_owned(),
                    };
                    let models = format!(
                        "quasi-steady run {quasi}; linear Lambda = {}; \
                         vortex-driven rivulet ends {vortex_phi_late:.2} rad from phi0",
                        signed(lambda_linear)
                    );
                    Some(match overlap {
                        Some(o) => (
                            o.agrees(),
                            format!(
                                "over {:.3}-{:.3} s the ranges of Y - Y0 overlap {:.2} and of \
                                 phi - phi0 {:.2} (intersection over union; agree at \
                                 {OVERLAP_AGREES} and above); read as containment (the \
                                 narrower range's share inside the wider) {:.2} and {:.2}, which \
                                 would {}; rms quasi/vortex {:.2} (Y), {:.2} (phi); mean phi \
                                 {:.2} rad (vortex) against {:.2} rad (quasi); {models}",
                                o.window.0,
                                o.window.1,
                                o.overlaps.0,
                                o.overlaps.1,
                                o.containments.0,
                                o.containments.1,
                                if o.agrees_as_containment() {
                                    "agree"
                                } else {
                                    "differ"
                                },
                                o.rms_ratios.0,
                                o.rms_ratios.1,
                                o.mean_phi.0,
                                o.mean_phi.1,
                            ),
                        ),
                        None => (
                            false,
                            format!("no common window of the two runs to compare; {models}"),
                        ),
                    })
                }
                _ => None,
            },
        }
    }
}
