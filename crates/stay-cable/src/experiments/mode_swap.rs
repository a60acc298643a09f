//! Jumps of the mode character delta (eq. 40) over a stability map, told apart: a swap of which of
//! two nearly equal modes leads, or a change of one mode's make-up.
//!
//! delta is the torsional content of the mode attaining Lambda = max_j Re(lambda_j). Where two
//! modes have nearly equal real parts, a small change of (U, R_c) can hand the lead from one to the
//! other, and delta jumps while Lambda barely moves. Between neighbouring analysed grid points a
//! and b (along either axis) with leading characters delta_a, delta_b and runner-up characters
//! delta2_a, delta2_b ([`cable_linear::RunnerUp`]), a jump is |delta_b - delta_a| > [`DELTA_JUMP`];
//! it is a swap when pairing the leader of each point with the runner-up of the other matches the
//! characters better than pairing leader with leader:
//!
//!   |delta_b - delta2_a| + |delta2_b - delta_a| < |delta_b - delta_a| + |delta2_b - delta2_a|,
//!
//! and the gap Lambda - Re(lambda_runner-up) at the two points says how nearly the modes tie.

use cable_linear::{PointResult, StabilityMap};
use serde::{Deserialize, Serialize};

/// The smallest change of delta between neighbouring grid points that counts as a jump.
pub const DELTA_JUMP: f64 = 0.5;

/// A jump of delta between two neighbouring grid points.
#[derive(Debug, Clone, Copy, PartialEq, Serialize, Deserialize)]
pub struct DeltaJump {
    /// (U in m/s, the map's second coordinate in its unit) of the first point.
    pub from: (f64, f64),
    /// The same of the second point.
    pub to: (f64, f64),
    /// delta of the leading mode at the two points.
    pub leading_delta: (f64, f64),
    /// delta of the runner-up mode at the two points.
    pub runner_up_delta: (f64, f64),
    /// Lambda minus the runner-up's real part at the two points (dimensionless time, >= 0).
    pub gap: (f64, f64),
    /// Whether the two modes exchange the lead (the crossed pairing of characters fits better).
    pub swap: bool,
}

/// Every jump of delta between neighbouring analysed points of `map`, along U and along the
/// second axis; points without an analysis (no equilibrium) are skipped.
pub fn delta_jumps(map: &StabilityMap) -> Vec<DeltaJump> {
    let (n_u, n_s) = (map.speeds.len(), map.second.len());
    let mut jumps = Vec::new();
    for i in 0..n_u {
        for j in 0..n_s {
            let neighbours = [
                (i + 1 < n_u).then(|| (i + 1, j)),
                (j + 1 < n_s).then(|| (i, j + 1)),
            ];
            for (k, l) in neighbours.into_iter().flatten() {
                let (Some(a), Some(b)) = (map.at(i, j).result, map.at(k, l).result) else {
                    continue;
                };
                if (b.mode_character - a.mode_character).abs() > DELTA_JUMP {
                    jumps.push(jump(
                        (map.speeds[i], map.second[j]),
                        (map.speeds[k], map.second[l]),
                        &a,
                        &b,
                    ));
                }
            }
        }
    }
    jumps
}

fn jump(from: (f64, f64), to: (f64, f64), a: &PointResult, b: &PointResult) -> DeltaJump {
    let (d_a, d_b) = (a.mode_character, b.mode_character);
    let (r_a, r_b) = (a.runner_up.mode_character, b.runner_up.mode_character);
    let crossed = (d_b - r_a).abs() + (r_b - d_a).abs();
    let straight = (d_b - d_a).abs() + (r_b - r_a).abs();
    DeltaJump {
        from,
        to,
        leading_delta: (d_a, d_b),
        runner_up_delta: (r_a, r_b),
        gap: (
            a.stability_index - a.runner_up.stability_index,
            b.stability_index - b.runner_up.stability_index,
        ),
        swap: crossed < straight,
    }
}

/// The jumps of a map in numbers.
#[derive(Debug, Clone, Copy, PartialEq, Serialize, Deserialize)]
pub struct JumpSummary {
    /// Jumps of delta by more than [`DELTA_JUMP`] between neighbouring points.
    pub jumps: usize,
    /// Of them, swaps of the leading mode.
    pub swaps: usize,
    /// The largest gap between the two modes' real parts at the points of a swap.
    pub largest_gap_at_swaps: Option<f64>,
    /// The median of those gaps.
    pub median_gap_at_swaps: Option<f64>,
    /// The largest |Lambda| of the map, the scale the gaps are read against.
    pub largest_lambda: f64,
}

impl JumpSummary {
    /// Summarise `jumps` of `map`.
    pub fn of(map: &StabilityMap, jumps: &[DeltaJump]) -> Self {
        let mut gaps: Vec<f64> = jumps
            .iter()
            .filter(|j| j.swap)
            .map(|j| j.gap.0.max(j.gap.1))
            .collect();
        gaps.sort_by(f64::total_cmp);
        let largest_lambda = map
            .points
            .iter()
            .filter_map(|p| p.stability_index())
            .fold(0.0, |m: f64, l| m.max(l.abs()));
        Self {
            jumps: jumps.len(),
            swaps: gaps.len(),
            largest_gap_at_swaps: gaps.last().copied(),
            median_gap_at_swaps: gaps.get(gaps.len() / 2).copied(),
            largest_lambda,
        }
    }
}

#[cfg(test)]
#[allow(clippy::unwrap_used)]
mod tests {
    use super::*;
    use cable_linear::{RunnerUp, SweepPoint};

    fn point(u: f64, leading: (f64, f64), runner_up: (f64, f64)) -> SweepPoint {
        SweepPoint {
            wind_speed: u,
            characteristic_radius: 0.0,
            result: Some(PointResult {
                phi0: 1.0,
                stability_index: leading.0,
                mode_character: leading.1,
                runner_up: RunnerUp {
                    stability_index: runner_up.0,
                    mode_character: runner_up.1,
                },
            }),
        }
    }

    fn map(points: Vec<SweepPoint>) -> StabilityMap {
        StabilityMap {
            speeds: points.iter().map(|p| p.wind_speed).collect(),
            second: vec![0.0],
            points,
            skipped: Vec::new(),
        }
    }

    #[test]
    fn a_swap_of_two_nearly_equal_modes_is_told_from_a_change_of_one_mode() {
        // 1 -> 2: the rivulet mode (delta 0.95) and a cable mode (0.1) exchange the lead;
        // 2 -> 3: no jump; 3 -> 4: the leader's make-up changes, the runner-up stays
        let m = map(vec![
            point(9.0, (-1.0e-3, 0.95), (-1.1e-3, 0.10)),
            point(9.1, (-1.0e-3, 0.10), (-1.05e-3, 0.95)),
            point(9.2, (-0.9e-3, 0.20), (-2.0e-3, 0.90)),
            point(9.3, (-0.8e-3, 0.85), (-2.0e-3, 0.90)),
        ]);
        let jumps = delta_jumps(&m);
        assert_eq!(jumps.len(), 2);
        assert!(jumps[0].swap && jumps[0].from == (9.0, 0.0) && jumps[0].to == (9.1, 0.0));
        assert!((jumps[0].gap.0 - 1.0e-4).abs() < 1e-12);
        assert!(!jumps[1].swap && jumps[1].from == (9.2, 0.0));
        let summary = JumpSummary::of(&m, &jumps);
        assert_eq!((summary.jumps, summary.swaps), (2, 1));
        assert!((summary.largest_gap_at_swaps.unwrap() - 1.0e-4).abs() < 1e-12);
        assert!((summary.largest_lambda - 1.0e-3).abs() < 1e-15);
    }

    #[test]
    fn points_without_an_analysis_make_no_jump() {
        let mut points = vec![
            point(9.0, (-1.0e-3, 0.95), (-1.1e-3, 0.10)),
            point(9.1, (-1.0e-3, 0.10), (-1.05e-3, 0.95)),
        ];
        points[1].result = None;
        assert!(delta_jumps(&map(points)).is_empty());
    }
}
