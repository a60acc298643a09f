//! Batch linear analysis: many operating points (U, R_c, phi0) of one cable at once, with the
//! six eigenvalues of G (eq. 39), Lambda and delta (eq. 40) of each. Strict where a sweep is
//! lenient: a point that cannot be analysed (no equilibrium, a value out of range) is an error
//! naming its index, never a silent NaN.

use cable_linear::{OperatingPoint, StabilityProblem};
use num_complex::Complex64;
use rayon::prelude::*;

use crate::error::{Result, StayCableError};
use crate::scenario::Scenario;

/// The analyses of a batch, one entry per point, in input order.
#[derive(Debug, Clone, Default, PartialEq)]
pub struct BatchAnalysis {
    /// phi0 of each point, radians (given, or from the scenario's rule).
    pub phi0: Vec<f64>,
    /// The eigenvalues of G, sorted by decreasing real part, dimensionless time.
    pub eigenvalues: Vec<[Complex64; 6]>,
    /// Lambda, dimensionless time.
    pub stability_index: Vec<f64>,
    /// Lambda omega, 1/s.
    pub growth_rate: Vec<f64>,
    /// delta of the mode attaining Lambda.
    pub mode_character: Vec<f64>,
}

/// Analyse the points (`speeds[i]` m/s, `radii[i]` m, `phi0[i]` rad) of `scenario`'s cable, in
/// parallel on the current rayon pool; without `phi0`, phi0 = the scenario's rule at each U.
///
/// # Errors
/// [`StayCableError::LengthMismatch`] for arrays of different lengths;
/// [`StayCableError::BatchPoint`] naming the first point that failed and why (a value out of
/// range, no equilibrium at its U, phi0 outside the coefficient data).
pub fn analyse_batch(
    scenario: &Scenario,
    speeds: &[f64],
    radii: &[f64],
    phi0: Option<&[f64]>,
) -> Result<BatchAnalysis> {
    let n = speeds.len();
    for (name, len) in [("R_c", radii.len()), ("phi0", phi0.map_or(n, <[f64]>::len))] {
        if len != n {
            return Err(StayCableError::LengthMismatch {
                name,
                len,
                expected: n,
            });
        }
    }
    let problem = StabilityProblem::new(*scenario.cable(), scenario.coefficients());
    let results: Vec<_> = (0..n)
        .into_par_iter()
        .map(|i| {
            let analyse = || -> Result<_> {
                let phi0 = match phi0 {
                    Some(p) => p[i],
                    None => scenario.phi0_rule().phi0(speeds[i])?,
                };
                let analysis = problem.analyse(OperatingPoint {
                    wind_speed: speeds[i],
                    characteristic_radius: radii[i],
                    phi0,
                })?;
                Ok((phi0, analysis))
            };
            analyse().map_err(|source| StayCableError::BatchPoint {
                index: i,
                source: Box::new(source),
            })
        })
        .collect::<Result<_>>()?;
    let mut out = BatchAnalysis::default();
    for (phi0, analysis) in results {
        out.phi0.push(phi0);
        out.eigenvalues.push(analysis.modes.eigenvalues);
        out.stability_index.push(analysis.stability_index());
        out.growth_rate.push(analysis.growth_rate());
        out.mode_character.push(analysis.mode_character());
    }
    Ok(out)
}
