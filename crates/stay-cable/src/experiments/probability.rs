//! Stability verdicts with their probability: the linear analyses of Sections 2-3 run over an
//! ensemble of plausible coefficient sets (`crate::uncertainty`), each with its own frictionless
//! phi0(U).
//!
//! A map holds, at each grid point, the share of members for which the point is unstable
//! (Lambda > 0, eq. 40), stable, or has no rivulet equilibrium at all; a boundary band is the range
//! of speeds where the share of unstable members lies strictly between 5 % and 95 % (the 90 %
//! band of the stability boundary); a claim's probability is the share of members whose evidence
//! agrees with the paper.

use aero_data::roots::RootScanParams;
use rayon::prelude::*;

use super::linear::{
    FIGS_11_13_START, analyse, cable_mode_bands, linear_history_of, speed_radius_study,
};
use crate::claims::{Basis, CABLE_TREND_SPAN, Claim, Evidence, Outcome};
use crate::error::{Result, StayCableError};
use crate::grid::{MAP_SPEED_RANGE, PAPER_SPEED_RANGE, linspace};
use crate::scenario::Scenario;

/// Shares of members over a grid, row-major like `cable_linear::StabilityMap`.
#[derive(Debug, Clone, PartialEq)]
pub struct ProbabilityMap {
    /// U, m/s.
    pub speeds: Vec<f64>,
    /// R_c (m) or phi0 (rad).
    pub second: Vec<f64>,
    /// Share of members with Lambda > 0 at each point.
    pub unstable: Vec<f64>,
    /// Share with Lambda < 0.
    pub stable: Vec<f64>,
    /// Share without a rivulet equilibrium (only over (U, R_c)).
    pub no_equilibrium: Vec<f64>,
    /// Number of members.
    pub members: usize,
}

/// The sign-only verdict at one grid point of one member.
#[derive(Debug, Clone, Copy, PartialEq, Eq)]
enum Verdict {
    Stable,
    Unstable,
    NoEquilibrium,
}

impl ProbabilityMap {
    fn from_verdicts(speeds: &[f64], second: &[f64], members: &[Vec<Verdict>]) -> Self {
        let n = speeds.len() * second.len();
        let share = |v: Verdict| -> Vec<f64> {
            (0..n)
                .map(|k| members.iter().filter(|m| m[k] == v).count() as f64 / members.len() as f64)
                .collect()
        };
        Self {
            speeds: speeds.to_vec(),
            second: second.to_vec(),
            unstable: share(Verdict::Unstable),
            stable: share(Verdict::Stable),
            no_equilibrium: share(Verdict::NoEquilibrium),
            members: members.len(),
        }
    }

    /// The share unstable at (`speeds[i]`, `second[j]`).
    pub fn unstable_at(&self, i: usize, j: usize) -> f64 {
        self.unstable[i * self.second.len() + j]
    }

    /// The speed ranges (m/s) in column `j` where the share unstable lies strictly between
    /// `lo` and `hi` (0.05 and 0.95 for the 90 % band of the boundary), merged over adjacent grid
    /// speeds.
    pub fn uncertain_ranges(&self, j: usize, lo: f64, hi: f64) -> Vec<(f64, f64)> {
        let mut ranges: Vec<(f64, f64)> = Vec::new();
        let mut open = false;
        for (i, &u) in self.speeds.iter().enumerate() {
            let p = self.unstable_at(i, j);
            let uncertain = p > lo && p < hi;
            match (uncertain, open, ranges.last_mut()) {
                (true, true, Some(last)) => last.1 = u,
                (true, _, _) => ranges.push((u, u)),
                _ => {}
            }
            open = uncertain;
        }
        ranges
    }
}

fn sign(
    problem: &cable_linear::StabilityProblem<'_>,
    op: cable_linear::OperatingPoint,
) -> Result<Verdict> {
    Ok(if problem.is_stable(op)? {
        Verdict::Stable
    } else {
        Verdict::Unstable
    })
}

/// Shares of unstable, stable and equilibrium-free members over (U, R_c), by the sign-only
/// decision (the Routh criterion; Lambda = 0 exactly counts as unstable).
///
/// # Errors
/// A member's analysis failing (phi0 outside its coefficient set).
pub fn speed_radius_probability(
    members: &[Scenario],
    speeds: &[f64],
    radii: &[f64],
) -> Result<ProbabilityMap> {
    let verdicts = members
        .par_iter()
        .map(|m| -> Result<Vec<Verdict>> {
            let problem = cable_linear::StabilityProblem::new(*m.cable(), m.coefficients());
            let mut out = Vec::with_capacity(speeds.len() * radii.len());
            for &wind_speed in speeds {
                let phi0 = m.phi0_rule().phi0(wind_speed).ok();
                for &characteristic_radius in radii {
                    out.push(match phi0 {
                        None => Verdict::NoEquilibrium,
                        Some(phi0) => sign(
                            &problem,
                            cable_linear::OperatingPoint {
                                wind_speed,
                                characteristic_radius,
                                phi0,
                            },
                        )?,
                    });
                }
            }
            Ok(out)
        })
        .collect::<Result<Vec<_>>>()?;
    Ok(ProbabilityMap::from_verdicts(speeds, radii, &verdicts))
}

/// Where a set sits in its ensemble at each speed: the share of the members with an equilibrium
/// whose growth rate Lambda is below the set's own, at characteristic radius `radius` (m), each
/// member at its own phi0(U). 0.5 is the middle; a set more unstable than most members is near 1.
/// `None` where the set or every member has no equilibrium.
///
/// # Errors
/// An analysis failing.
pub fn growth_rate_percentiles(
    set: &Scenario,
    members: &[Scenario],
    speeds: &[f64],
    radius: f64,
) -> Result<Vec<Option<f64>>> {
    let rates = |m: &Scenario| -> Result<Vec<Option<f64>>> {
        let problem = cable_linear::StabilityProblem::new(*m.cable(), m.coefficients());
        speeds
            .iter()
            .map(|&wind_speed| {
                let Ok(phi0) = m.phi0_rule().phi0(wind_speed) else {
                    return Ok(None);
                };
                let analysis = problem.analyse(cable_linear::OperatingPoint {
                    wind_speed,
                    characteristic_radius: radius,
                    phi0,
                })?;
                Ok(Some(analysis.growth_rate()))
            })
            .collect()
    };
    let own = rates(set)?;
    let all = members.par_iter().map(rates).collect::<Result<Vec<_>>>()?;
    Ok(own
        .iter()
        .enumerate()
        .map(|(i, lambda)| {
            let lambda = (*lambda)?;
            let member_rates: Vec<f64> = all.iter().filter_map(|m| m[i]).collect();
            (!member_rates.is_empty()).then(|| {
                member_rates.iter().filter(|&&r| r < lambda).count() as f64
                    / member_rates.len() as f64
            })
        })
        .collect())
}

/// Shares of unstable and stable members over (U, phi0) at R_c (no phi0(U) needed), by the
/// sign-only decision.
///
/// # Errors
/// A member's analysis failing (phi0 outside its coefficient set).
pub fn speed_angle_probability(
    members: &[Scenario],
    characteristic_radius: f64,
    speeds: &[f64],
    angles: &[f64],
) -> Result<ProbabilityMap> {
    let verdicts = members
        .par_iter()
        .map(|m| -> Result<Vec<Verdict>> {
            let problem = cable_linear::StabilityProblem::new(*m.cable(), m.coefficients());
            let mut out = Vec::with_capacity(speeds.len() * angles.len());
            for &wind_speed in speeds {
                for &phi0 in angles {
                    let op = cable_linear::OperatingPoint {
                        wind_speed,
                        characteristic_radius,
                        phi0,
                    };
                    out.push(sign(&problem, op)?);
                }
            }
            Ok(out)
        })
        .collect::<Result<Vec<_>>>()?;
    Ok(ProbabilityMap::from_verdicts(speeds, angles, &verdicts))
}

/// The frictionless equilibrium across the members at each speed.
#[derive(Debug, Clone, PartialEq)]
pub struct EquilibriumBand {
    /// U, m/s.
    pub speeds: Vec<f64>,
    /// Share of members with an equilibrium.
    pub exists: Vec<f64>,
    /// The 5 %, 50 % and 95 % quantiles of phi0 (rad) over the members that have one.
    pub quantiles: Vec<Option<[f64; 3]>>,
}

/// The share of members with an equilibrium at each speed, and its spread.
pub fn equilibrium_band(members: &[Scenario], speeds: &[f64]) -> EquilibriumBand {
    let per_speed: Vec<Vec<f64>> = speeds
        .par_iter()
        .map(|&u| {
            let mut v: Vec<f64> = members
                .iter()
                .filter_map(|m| m.phi0_rule().phi0(u).ok())
                .collect();
            v.sort_by(f64::total_cmp);
            v
        })
        .collect();
    EquilibriumBand {
        speeds: speeds.to_vec(),
        exists: per_speed
            .iter()
            .map(|v| v.len() as f64 / members.len() as f64)
            .collect(),
        quantiles: per_speed
            .iter()
            .map(|v| {
                (!v.is_empty()).then(|| [quantile(v, 0.05), quantile(v, 0.5), quantile(v, 0.95)])
            })
            .collect(),
    }
}

/// The `q` quantile of sorted `v` (linear interpolation between order statistics).
pub fn quantile(v: &[f64], q: f64) -> f64 {
    let pos = q * (v.len() - 1) as f64;
    let (i, f) = (pos.floor() as usize, pos - pos.floor());
    if i + 1 < v.len() {
        v[i] * (1.0 - f) + v[i + 1] * f
    } else {
        v[i]
    }
}

/// How a claim's verdict falls across the members.
#[derive(Debug, Clone, Copy, PartialEq, Eq, serde::Serialize, serde::Deserialize)]
pub struct ClaimTally {
    /// The claim.
    pub claim: Claim,
    /// Members whose evidence agrees.
    pub agrees: usize,
    /// Members whose evidence differs.
    pub differs: usize,
    /// Members without evidence (no equilibrium where the claim needs one).
    pub no_evidence: usize,
}

impl ClaimTally {
    /// The share of members that agree.
    pub fn probability(&self) -> f64 {
        self.agrees as f64 / (self.agrees + self.differs + self.no_evidence).max(1) as f64
    }
}

/// The time step of claim 13's cable history per member, s (the figures' is 0.02 s).
const CABLE_TREND_STEP: f64 = 0.05;

/// The resolution of the per-member claim experiments (coarser than the figures').
#[derive(Debug, Clone, Copy, PartialEq, Eq)]
pub struct ClaimGrid {
    /// Speeds over 9-16 m/s for the stable ranges.
    pub speeds: usize,
    /// Radii for the rivulet-mode share.
    pub radii: usize,
    /// Speeds over the map's 6-18 m/s searched for cable-mode bands (claim 7).
    pub band_speeds: usize,
}

impl Default for ClaimGrid {
    fn default() -> Self {
        Self {
            speeds: 57,
            radii: 7,
            band_speeds: 2401,
        }
    }
}

/// The evidence of a linear claim for one member: empty for the vortex claims, which rest on
/// runs that are not repeated per member, and where the member has no equilibrium.
///
/// # Errors
/// A member's analysis failing for a reason other than a missing equilibrium.
pub fn linear_evidence(
    light: &Scenario,
    heavy: &Scenario,
    claim: Claim,
    grid: ClaimGrid,
) -> Result<Vec<Evidence>> {
    use Claim as C;
    let growth = |u: f64, rc: f64| -> Vec<Evidence> {
        analyse(light, u, rc)
            .ok()
            .map(|a| Evidence::of_analysis(&a))
            .into_iter()
            .collect()
    };
    let study = |s: &Scenario, max_radius: f64| {
        let speeds = linspace(PAPER_SPEED_RANGE.0, PAPER_SPEED_RANGE.1, grid.speeds);
        let radii = linspace(0.0, max_radius, grid.radii);
        let scan = RootScanParams {
            samples: grid.speeds,
            ..RootScanParams::default()
        };
        speed_radius_study(s, &speeds, &radii, &[0.0, max_radius], scan)
    };
    // a member whose equilibrium is ambiguous somewhere in a searched range (several statically
    // stable roots) gives no evidence for the claims that need the whole range
    let pick = |s: &Scenario, max_radius: f64| -> Result<Vec<Evidence>> {
        match study(s, max_radius) {
            Ok(st) => Ok(Evidence::of_speed_radius(&st)),
            Err(e) if is_equilibrium_failure(&e) => Ok(Vec::new()),
            Err(e) => Err(e),
        }
    };
    Ok(match claim {
        C::StableRangeLightDamping | C::MostlyRivuletModes => pick(light, 0.012)?,
        C::HeavyDampingRadius => pick(heavy, 0.03)?,
        C::NarrowCableModeRanges => {
            let speeds = linspace(MAP_SPEED_RANGE.0, MAP_SPEED_RANGE.1, grid.band_speeds);
            vec![Evidence::of_cable_mode_bands(&cable_mode_bands(
                light, &speeds, 0.0,
            )?)]
        }
        C::GrowthAt9254 => growth(9.254, 0.0),
        C::GrowthAt12605 => growth(12.605, 0.0),
        C::MonotonicGrowthAt1268 => growth(12.68, 0.0),
        C::StableAt105Rc0 => growth(10.5, 0.0),
        C::StableAt105Rc5 => growth(10.5, 0.005),
        C::RivuletModeAt105Rc10 => match analyse(light, 10.5, 0.01) {
            Ok(analysis) => {
                let mut evidence = vec![Evidence::of_analysis(&analysis)];
                let history = linear_history_of(
                    light,
                    analysis,
                    FIGS_11_13_START,
                    CABLE_TREND_SPAN,
                    CABLE_TREND_STEP,
                )?;
                evidence.extend(Evidence::of_cable_motion(&history));
                evidence
            }
            Err(_) => Vec::new(),
        },
        C::TorqueM1Dominates | C::PhiStarInsensitive | C::CoupledOverlap => Vec::new(),
    })
}

/// Whether `e` says the rivulet equilibrium is missing or ambiguous (no root, several roots).
pub fn is_equilibrium_failure(e: &StayCableError) -> bool {
    use aero_data::AeroError as A;
    let data = match e {
        StayCableError::Aero(a) | StayCableError::Linear(cable_linear::LinearError::Aero(a)) => a,
        _ => return false,
    };
    matches!(data, A::NoRoot { .. } | A::MultipleRoots { .. })
}

/// Whether a claim's probability can be estimated per member: the linear claims
/// ([`Claim::basis`]); the vortex claims rest on runs that are not repeated per member.
pub fn is_linear(claim: Claim) -> bool {
    claim.basis() == Basis::Linear
}

/// The tally of every linear claim over the members (`heavy` are the same members with the
/// heavily damped cable).
///
/// # Errors
/// A member's analysis failing.
pub fn claim_tallies(
    light: &[Scenario],
    heavy: &[Scenario],
    grid: ClaimGrid,
) -> Result<Vec<ClaimTally>> {
    Claim::ALL
        .iter()
        .copied()
        .filter(|&c| is_linear(c))
        .map(|claim| {
            let outcomes = light
                .par_iter()
                .zip(heavy)
                .map(|(l, h)| {
                    let evidence = linear_evidence(l, h, claim, grid)?;
                    Ok((!evidence.is_empty()).then(|| claim.verdict(&evidence).outcome))
                })
                .collect::<Result<Vec<_>>>()?;
            let count = |o: Outcome| outcomes.iter().filter(|x| **x == Some(o)).count();
            Ok(ClaimTally {
                claim,
                agrees: count(Outcome::Agrees),
                differs: count(Outcome::Differs),
                no_evidence: outcomes.iter().filter(|x| x.is_none()).count(),
            })
        })
        .collect()
}
