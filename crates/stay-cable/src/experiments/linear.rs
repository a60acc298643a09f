//! The linear experiments of Sections 2-3 (Figs 3-15) and the (U, phi0) map beyond the paper.
//!
//! All rest on the linearised system w' = G w of eqs. (33)-(39) at phi0(U) from the scenario's
//! rule: Lambda = max Re(lambda_j) (eq. 40) decides stability, delta (the rivulet share of the
//! leading mode) its character.

use aero_data::CoefficientSample;
use aero_data::roots::RootScanParams;
use cable_linear::{
    Analysis, Deviation, StabilityIntervals, StabilityMap, StabilityProblem, TimeHistory,
    linear_history, stability_boundaries, sweep_speed_angle, sweep_speed_radius,
};

use crate::error::Result;
use crate::scenario::Scenario;

/// delta above which an unstable mode counts as a rivulet mode (the paper's Figs 6-7).
pub const RIVULET_MODE_CHARACTER: f64 = 0.9;

/// The start of the histories of Figs 8-9: the rivulet displaced by 0.1 rad, the cable at rest at
/// its equilibrium.
pub const RIVULET_START: Deviation = Deviation {
    x: 0.0,
    y: 0.0,
    phi: 0.1,
    x_rate: 0.0,
    y_rate: 0.0,
    phi_rate: 0.0,
};

/// The start of the histories of Figs 11-13 as their captions give it: X - X0 = 0.0072 m,
/// Y - Y0 = 0.009 m, phi - phi0 = 0.1 rad (the text says X - X0 = Y - Y0 = 0).
pub const FIGS_11_13_START: Deviation = Deviation {
    x: 0.0072,
    y: 0.009,
    ..RIVULET_START
};

/// The fitted coefficients sampled at `alphas` (radians): values and derivatives (Fig. 3).
///
/// # Errors
/// An angle outside the coefficient set.
pub fn coefficient_curve(
    scenario: &Scenario,
    alphas: &[f64],
) -> Result<Vec<(f64, CoefficientSample)>> {
    alphas
        .iter()
        .map(|&a| Ok((a, scenario.coefficients().sample(a)?)))
        .collect()
}

/// phi0(U) at each speed, or why the rule gave none there (Fig. 4).
pub fn phi0_curve(scenario: &Scenario, speeds: &[f64]) -> Vec<(f64, Option<f64>)> {
    speeds
        .iter()
        .map(|&u| (u, scenario.phi0_rule().phi0(u).ok()))
        .collect()
}

/// The stability intervals on one speed range with an equilibrium, at one R_c.
#[derive(Debug, Clone)]
pub struct RangeBoundaries {
    /// The speed range searched, m/s.
    pub range: (f64, f64),
    /// Where Lambda(U) changes sign and where it is negative.
    pub intervals: StabilityIntervals,
}

/// The stability boundaries at one characteristic radius, over every range with an equilibrium.
#[derive(Debug, Clone)]
pub struct RadiusBoundaries {
    /// R_c, m.
    pub characteristic_radius: f64,
    /// One entry per speed range with an equilibrium.
    pub ranges: Vec<RangeBoundaries>,
}

impl RadiusBoundaries {
    /// Every stable interval (m/s), in order.
    pub fn stable(&self) -> Vec<(f64, f64)> {
        self.ranges
            .iter()
            .flat_map(|r| r.intervals.stable.iter().copied())
            .collect()
    }

    /// Total length of the stable intervals, m/s.
    pub fn stable_length(&self) -> f64 {
        self.stable()
            .iter()
            .fold(0.0, |total, (a, b)| total + (b - a))
    }

    /// The widest stable interval, if any.
    pub fn widest_stable(&self) -> Option<(f64, f64)> {
        self.stable()
            .into_iter()
            .max_by(|x, y| (x.1 - x.0).total_cmp(&(y.1 - y.0)))
    }
}

/// The (U, R_c) study behind Figs 5-6 and 14-15: the map and its boundaries at a few radii.
#[derive(Debug, Clone)]
pub struct SpeedRadiusStudy {
    /// Lambda and delta on the grid.
    pub map: StabilityMap,
    /// The maximal runs of grid speeds at which phi0(U) exists, m/s.
    pub equilibrium_ranges: Vec<(f64, f64)>,
    /// The boundaries at each requested R_c.
    pub boundaries: Vec<RadiusBoundaries>,
}

impl SpeedRadiusStudy {
    /// Grid points with an analysis (phi0 existed).
    pub fn analysed_points(&self) -> usize {
        self.map
            .points
            .iter()
            .filter(|p| p.result.is_some())
            .count()
    }

    /// Analysed points with Lambda > 0.
    pub fn unstable_points(&self) -> usize {
        self.map.points.iter().filter(|p| p.is_unstable()).count()
    }

    /// Unstable points whose leading mode is a rivulet mode (delta > 0.9).
    pub fn rivulet_mode_points(&self) -> usize {
        self.map
            .points
            .iter()
            .filter_map(|p| p.result)
            .filter(|r| r.stability_index > 0.0 && r.mode_character > RIVULET_MODE_CHARACTER)
            .count()
    }

    /// The share of unstable points that are rivulet modes; `None` without unstable points.
    pub fn rivulet_mode_fraction(&self) -> Option<f64> {
        let unstable = self.unstable_points();
        (unstable > 0).then(|| self.rivulet_mode_points() as f64 / unstable as f64)
    }

    /// The boundaries at R_c = `rc` (exactly as requested), if computed.
    pub fn at_radius(&self, rc: f64) -> Option<&RadiusBoundaries> {
        self.boundaries
            .iter()
            .find(|b| b.characteristic_radius.total_cmp(&rc).is_eq())
    }

    /// The study restricted to the speeds `lo..=hi` (m/s): the grid points there, and every range,
    /// boundary and stable interval cut to the window. A study over a wider window restricted to
    /// the paper's 9-16 m/s judges the paper's claims on the paper's range.
    pub fn within(&self, (lo, hi): (f64, f64)) -> Self {
        let inside = |u: f64| u >= lo - WINDOW_TOLERANCE && u <= hi + WINDOW_TOLERANCE;
        let cut = |(a, b): (f64, f64)| {
            let (a, b) = (a.max(lo), b.min(hi));
            (b >= a).then_some((a, b))
        };
        let kept: Vec<usize> = (0..self.map.speeds.len())
            .filter(|&i| inside(self.map.speeds[i]))
            .collect();
        let map = StabilityMap {
            speeds: kept.iter().map(|&i| self.map.speeds[i]).collect(),
            second: self.map.second.clone(),
            points: kept
                .iter()
                .flat_map(|&i| (0..self.map.second.len()).map(move |j| (i, j)))
                .map(|(i, j)| *self.map.at(i, j))
                .collect(),
            skipped: self
                .map
                .skipped
                .iter()
                .filter(|s| inside(s.wind_speed))
                .cloned()
                .collect(),
        };
        let boundaries = self
            .boundaries
            .iter()
            .map(|b| RadiusBoundaries {
                characteristic_radius: b.characteristic_radius,
                ranges: b
                    .ranges
                    .iter()
                    .filter_map(|r| {
                        Some(RangeBoundaries {
                            range: cut(r.range)?,
                            intervals: StabilityIntervals {
                                boundaries: r
                                    .intervals
                                    .boundaries
                                    .iter()
                                    .copied()
                                    .filter(|&u| inside(u))
                                    .collect(),
                                stable: r
                                    .intervals
                                    .stable
                                    .iter()
                                    .filter_map(|&s| cut(s))
                                    .filter(|(a, b)| b > a)
                                    .collect(),
                            },
                        })
                    })
                    .collect(),
            })
            .collect();
        Self {
            map,
            equilibrium_ranges: self
                .equilibrium_ranges
                .iter()
                .filter_map(|&r| cut(r))
                .collect(),
            boundaries,
        }
    }
}

/// How far outside a speed window (m/s) a grid speed may lie and still count as inside it (the
/// rounding of evenly spaced grids).
const WINDOW_TOLERANCE: f64 = 1e-9;

/// Sweep Lambda, delta over `speeds` x `radii` and locate Lambda(U) = 0 at each of
/// `boundary_radii` on every speed range where phi0 exists (Figs 5-6, 14-15).
///
/// # Errors
/// Invalid cable or grid; a failed analysis or root search.
pub fn speed_radius_study(
    scenario: &Scenario,
    speeds: &[f64],
    radii: &[f64],
    boundary_radii: &[f64],
    scan: RootScanParams,
) -> Result<SpeedRadiusStudy> {
    let problem = StabilityProblem::new(*scenario.cable(), scenario.coefficients());
    let map = sweep_speed_radius(&problem, scenario.phi0_rule(), speeds, radii)?;
    let equilibrium_ranges = equilibrium_ranges(&map);
    let mut boundaries = Vec::with_capacity(boundary_radii.len());
    for &rc in boundary_radii {
        let mut ranges = Vec::new();
        for &range in equilibrium_ranges.iter().filter(|r| r.1 > r.0) {
            let intervals = stability_boundaries(&problem, scenario.phi0_rule(), rc, range, scan)?;
            ranges.push(RangeBoundaries { range, intervals });
        }
        boundaries.push(RadiusBoundaries {
            characteristic_radius: rc,
            ranges,
        });
    }
    Ok(SpeedRadiusStudy {
        map,
        equilibrium_ranges,
        boundaries,
    })
}

/// The maximal runs of grid speeds where the equilibrium rule gave an angle.
fn equilibrium_ranges(map: &StabilityMap) -> Vec<(f64, f64)> {
    let mut ranges: Vec<(f64, f64)> = Vec::new();
    let mut open = false;
    for (i, &u) in map.speeds.iter().enumerate() {
        let valid = map.at(i, 0).result.is_some();
        if valid && open {
            if let Some(last) = ranges.last_mut() {
                last.1 = u;
            }
        } else if valid {
            ranges.push((u, u));
        }
        open = valid;
    }
    ranges
}

/// A narrow speed range of Fig. 7: the map and the speeds at R_c = `radii[0]` where Lambda > 0 with
/// delta < 0.9 (a cable mode growing).
#[derive(Debug, Clone)]
pub struct NarrowRange {
    /// Lambda and delta on the grid.
    pub map: StabilityMap,
    /// Speeds (m/s) at the first radius with Lambda > 0 and delta < 0.9.
    pub cable_mode_speeds: Vec<f64>,
}

/// Fig. 7: the (U, R_c) map on a narrow range and its cable-mode speeds.
///
/// # Errors
/// Invalid grid; a failed analysis.
pub fn narrow_range(scenario: &Scenario, speeds: &[f64], radii: &[f64]) -> Result<NarrowRange> {
    let problem = StabilityProblem::new(*scenario.cable(), scenario.coefficients());
    let map = sweep_speed_radius(&problem, scenario.phi0_rule(), speeds, radii)?;
    let cable_mode_speeds = (0..speeds.len())
        .filter(|&i| {
            map.at(i, 0).result.is_some_and(|r| {
                r.stability_index > 0.0 && r.mode_character < RIVULET_MODE_CHARACTER
            })
        })
        .map(|i| speeds[i])
        .collect();
    Ok(NarrowRange {
        map,
        cable_mode_speeds,
    })
}

/// The speed bands where a cable mode grows (Lambda > 0 with delta < 0.9) at one R_c, found on a
/// grid of speeds: the paper's "two small ranges" of Fig. 7, sought over the whole grid rather
/// than inside the paper's two windows.
#[derive(Debug, Clone, PartialEq)]
pub struct CableModeBands {
    /// Each band's first and last flagged grid speed, m/s, in order. A band's true edges lie
    /// within one grid step outside these.
    pub bands: Vec<(f64, f64)>,
    /// The grid's step, m/s (its resolution).
    pub step: f64,
    /// The speeds searched, m/s.
    pub range: (f64, f64),
}

impl CableModeBands {
    /// The widest band with its width to within a grid step (last - first + step), m/s.
    pub fn widest(&self) -> Option<((f64, f64), f64)> {
        self.bands
            .iter()
            .map(|&(a, b)| ((a, b), b - a + self.step))
            .max_by(|x, y| x.1.total_cmp(&y.1))
    }
}

/// The cable-mode bands at R_c = `characteristic_radius` (m) on the uniform grid `speeds` (m/s,
/// increasing); speeds without an equilibrium are gaps.
///
/// # Errors
/// Fewer than two speeds; a failed analysis.
pub fn cable_mode_bands(
    scenario: &Scenario,
    speeds: &[f64],
    characteristic_radius: f64,
) -> Result<CableModeBands> {
    let flagged = narrow_range(scenario, speeds, &[characteristic_radius])?.cable_mode_speeds;
    let step = match speeds {
        [first, .., last] => (last - first) / (speeds.len() - 1) as f64,
        _ => {
            return Err(cable_linear::LinearError::InvalidGrid {
                axis: "cable-mode band speeds",
                problem: "fewer than two values",
            }
            .into());
        }
    };
    let mut bands: Vec<(f64, f64)> = Vec::new();
    for u in flagged {
        match bands.last_mut() {
            // the next grid speed continues the band
            Some(band) if u - band.1 < 1.5 * step => band.1 = u,
            _ => bands.push((u, u)),
        }
    }
    Ok(CableModeBands {
        bands,
        step,
        range: (speeds[0], speeds[speeds.len() - 1]),
    })
}

/// The linear analysis at U (m/s), R_c (m), phi0 from the scenario's rule.
///
/// # Errors
/// No equilibrium at U; invalid operating point; a failed eigen-analysis.
pub fn analyse(
    scenario: &Scenario,
    wind_speed: f64,
    characteristic_radius: f64,
) -> Result<Analysis> {
    let problem = StabilityProblem::new(*scenario.cable(), scenario.coefficients());
    Ok(problem.analyse_with(scenario.phi0_rule(), wind_speed, characteristic_radius)?)
}

/// A linear history (Figs 8-13) with the analysis behind it.
#[derive(Debug, Clone)]
pub struct LinearHistory {
    /// The analysis at the operating point.
    pub analysis: Analysis,
    /// The exact history exp(G t) w(0) in SI units.
    pub history: TimeHistory,
    /// Lambda in 1/s (Lambda times omega).
    pub growth_rate: f64,
    /// Whether the leading eigenvalue is complex (an oscillating mode).
    pub oscillatory: bool,
}

impl LinearHistory {
    /// The growth envelope A e^(Lambda omega t) of one record of the history at each of its
    /// times, A the smallest amplitude that keeps |value| under the line: a straight line on a
    /// logarithmic axis whose slope is the fitted rate (Figs 8-13).
    pub fn growth_envelope(&self, value: fn(&Deviation) -> f64) -> Vec<f64> {
        let h = &self.history;
        let rate = self.growth_rate;
        let amplitude = h
            .time
            .iter()
            .zip(&h.states)
            .map(|(t, s)| value(s).abs() * (-rate * t).exp())
            .fold(0.0f64, f64::max);
        h.time
            .iter()
            .map(|t| amplitude * (rate * t).exp())
            .collect()
    }
}

/// Peak |value| over the first and the last tenth of a history.
#[derive(Debug, Clone, Copy, PartialEq)]
pub struct EarlyLatePeaks {
    /// Over the first tenth.
    pub early: f64,
    /// Over the last tenth.
    pub late: f64,
}

impl LinearHistory {
    /// Peaks of |Y - Y0| (m).
    pub fn transverse_peaks(&self) -> EarlyLatePeaks {
        self.peaks(|s| s.y)
    }

    /// Peaks of |phi - phi0| (rad).
    pub fn rivulet_peaks(&self) -> EarlyLatePeaks {
        self.peaks(|s| s.phi)
    }

    fn peaks(&self, f: fn(&Deviation) -> f64) -> EarlyLatePeaks {
        let states = &self.history.states;
        let n = states.len();
        let peak = |range: std::ops::Range<usize>| {
            states[range].iter().map(|s| f(s).abs()).fold(0.0, f64::max)
        };
        EarlyLatePeaks {
            early: peak(0..n / 10),
            late: peak(n - n / 10..n),
        }
    }
}

/// The linear history from `initial` over `duration` s in steps of `step` s, given its analysis.
///
/// # Errors
/// Invalid duration or step.
pub fn linear_history_of(
    scenario: &Scenario,
    analysis: Analysis,
    initial: Deviation,
    duration: f64,
    step: f64,
) -> Result<LinearHistory> {
    let history = linear_history(
        &analysis,
        scenario.cable().diameter,
        initial,
        duration,
        step,
    )?;
    let growth_rate = analysis.growth_rate();
    let oscillatory = is_oscillatory(&analysis);
    Ok(LinearHistory {
        analysis,
        history,
        growth_rate,
        oscillatory,
    })
}

/// Whether the leading eigenvalue is complex (an oscillatory mode), beyond rounding.
pub fn is_oscillatory(analysis: &Analysis) -> bool {
    analysis.modes.eigenvalues[0].im.abs() > 1e-9
}

/// Beyond the paper: Lambda and delta over (U, phi0) at R_c, which needs no phi0(U).
///
/// # Errors
/// Invalid grid; a failed analysis.
pub fn speed_angle_map(
    scenario: &Scenario,
    characteristic_radius: f64,
    speeds: &[f64],
    angles: &[f64],
) -> Result<StabilityMap> {
    let problem = StabilityProblem::new(*scenario.cable(), scenario.coefficients());
    Ok(sweep_speed_angle(
        &problem,
        characteristic_radius,
        speeds,
        angles,
    )?)
}

/// The angles (radians) a phi0 can take with the scenario's coefficients: the data range within
/// [0, pi] (the bracket of the frictionless equilibrium, and the axis of the (U, phi0) map).
pub fn equilibrium_bracket(scenario: &Scenario) -> (f64, f64) {
    let (lo, hi) = scenario.coefficients().alpha_range();
    (lo.max(0.0), hi.min(std::f64::consts::PI))
}
