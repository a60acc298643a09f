//! Coefficient uncertainty carried to the verdicts: an ensemble of plausible coefficient sets.
//!
//! A parametric bootstrap of the averaged points: member k replaces every tabulated value y_i by
//!
//! ```text
//! y_i* = y_i + sigma_i z_ik,   sigma_i = (95 % half-width)_i / 1.96,   z_ik ~ N(0, 1) independent,
//! ```
//!
//! then prepares (mirrors) and refits the table exactly as the scenario's own set was (a fit
//! chosen by the data is chosen again for each member), and recomputes the frictionless phi0(U)
//! for it. Every analysis run over the members gives a distribution; a verdict's probability is the
//! share of members that reach it. The normal model treats each half-width as an independent
//! standard error; for the default set the half-widths include a discretisation part (the grid
//! convergence index) that is correlated across angles, so the members are noisier in slope than
//! the discretisation error alone would make them (docs/model.md discusses it).
//!
//! The random numbers are a SplitMix64 stream with Box-Muller normals, seeded per member, so an
//! ensemble is the same on every machine and does not depend on the thread count.

use rayon::prelude::*;

use aero_data::{CoefficientIntervals, CoefficientTable, Z_95};

use crate::error::{Result, require};
use crate::scenario::Scenario;

/// How many members, from which seed.
#[derive(Debug, Clone, Copy, PartialEq, Eq, serde::Serialize)]
pub struct EnsembleParams {
    /// Number of members (at least 2).
    pub members: usize,
    /// The seed of member 0 (member k uses seed + k).
    pub seed: u64,
}

impl Default for EnsembleParams {
    /// 200 members from seed 2004 (the paper's year).
    fn default() -> Self {
        Self {
            members: 200,
            seed: 2004,
        }
    }
}

/// A deterministic stream of standard normal numbers (SplitMix64, Box-Muller).
#[derive(Debug, Clone)]
pub struct Normals {
    state: u64,
    spare: Option<f64>,
}

impl Normals {
    /// The stream of `seed`.
    pub fn new(seed: u64) -> Self {
        Self {
            state: seed,
            spare: None,
        }
    }

    fn uniform(&mut self) -> f64 {
        self.state = self.state.wrapping_add(0x9E37_79B9_7F4A_7C15);
        let mut z = self.state;
        z = (z ^ (z >> 30)).wrapping_mul(0xBF58_476D_1CE4_E5B9);
        z = (z ^ (z >> 27)).wrapping_mul(0x94D0_49BB_1331_11EB);
        z ^= z >> 31;
        // in (0, 1): never 0, so the logarithm below is finite
        ((z >> 11) as f64 + 0.5) / (1u64 << 53) as f64
    }

    /// The next standard normal number.
    pub fn next_normal(&mut self) -> f64 {
        if let Some(s) = self.spare.take() {
            return s;
        }
        let (u, v) = (self.uniform(), self.uniform());
        let r = (-2.0 * u.ln()).sqrt();
        let (s, c) = (std::f64::consts::TAU * v).sin_cos();
        self.spare = Some(r * s);
        r * c
    }
}

/// `table` with every value moved by its standard error times a standard normal number; `None`
/// when the table has no intervals. With `odd_fixed_on_axis` (a table to be mirrored) C_l and C_m
/// at alpha = 0 and, when tabulated, at alpha = pi (the lee axis) keep their values: the symmetry
/// fixes them at zero there.
///
/// # Errors
/// When the perturbed table fails validation (it cannot: same angles, finite values).
pub fn resample_table(
    table: &CoefficientTable,
    normals: &mut Normals,
    odd_fixed_on_axis: bool,
) -> Result<Option<CoefficientTable>> {
    let Some(ci) = table.intervals() else {
        return Ok(None);
    };
    let axes = if odd_fixed_on_axis {
        table.mirror_axis_rows()
    } else {
        Vec::new()
    };
    let mut draw = |values: &[f64], half: &[f64], odd: bool| -> Vec<f64> {
        values
            .iter()
            .zip(half)
            .enumerate()
            .map(|(i, (v, h))| {
                let z = normals.next_normal();
                if odd && axes.contains(&i) {
                    *v
                } else {
                    v + h / Z_95 * z
                }
            })
            .collect()
    };
    let lift = draw(table.lift(), &ci.lift, true);
    let drag = draw(table.drag(), &ci.drag, false);
    let moment = draw(table.moment(), &ci.moment, true);
    let mut provenance = table.provenance.clone();
    provenance.set(
        "resampled",
        "parametric bootstrap member: y + sigma z, sigma = ci95 / 1.96",
    );
    let resampled = CoefficientTable::new(provenance, table.alpha().to_vec(), lift, drag, moment)?
        .with_intervals(CoefficientIntervals {
            lift: ci.lift.clone(),
            drag: ci.drag.clone(),
            moment: ci.moment.clone(),
        })?;
    Ok(Some(resampled))
}

/// The ensemble of `scenario`: one scenario per member, differing only in the coefficient set
/// (and the frictionless phi0 that follows from it); `None` when the scenario's table has no
/// intervals (its answers are then deterministic).
///
/// # Errors
/// [`crate::StayCableError::InvalidParameter`] for fewer than 2 members; a member's refit failing.
pub fn ensemble(scenario: &Scenario, params: EnsembleParams) -> Result<Option<Vec<Scenario>>> {
    require(
        "members",
        params.members as f64,
        params.members >= 2,
        "at least 2",
    )?;
    let set = scenario.coefficient_set();
    if set.source().intervals().is_none() {
        return Ok(None);
    }
    let members = (0..params.members)
        .into_par_iter()
        .map(|k| -> Result<Scenario> {
            let mut normals = Normals::new(params.seed.wrapping_add(k as u64));
            let mirrored = set.preparation() == crate::scenario::Preparation::Mirrored;
            let source = resample_table(set.source(), &mut normals, mirrored)?
                .unwrap_or_else(|| set.source().clone());
            scenario.with_coefficients(set.with_source(source)?)
        })
        .collect::<Result<Vec<_>>>()?;
    Ok(Some(members))
}
