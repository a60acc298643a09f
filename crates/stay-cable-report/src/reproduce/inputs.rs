//! The inputs of a reproduction: the scenario (coefficient set, phi0 rule), grid resolution,
//! revision.

use std::path::Path;

use stay_cable::aero_data::{CoefficientTable, FitMethod, Phi0Table};
use stay_cable::{CableParams, CoefficientSet, Phi0Source, Scenario};

use crate::ReportError;

/// Everything the figures read.
pub struct Inputs {
    /// The scenario of the light-damping figures (the heavy ones swap the cable).
    pub scenario: Scenario,
    /// The phi0 table, when given.
    pub phi0_table: Option<Phi0Table>,
    /// Where the coefficients came from (for the report).
    pub coefficient_origin: String,
    /// Coarse grids.
    pub quick: bool,
    /// Long vortex records (the convergence study).
    pub long: bool,
    /// `git describe` of the working tree, or "unknown".
    pub revision: String,
}

impl Inputs {
    /// Load the user's tables (if any).
    pub fn load(
        aero: Option<&Path>,
        phi0: Option<&Path>,
        quick: bool,
    ) -> Result<Self, ReportError> {
        let (scenario, phi0_table) = load_scenario(aero, phi0)?;
        let coefficient_origin = origin(aero, scenario.coefficient_set());
        Ok(Self {
            scenario,
            phi0_table,
            coefficient_origin,
            quick,
            long: false,
            revision: crate::output::revision(),
        })
    }

    /// The scenario with the paper's heavily damped cable (Figs 14, 15, 24, 25).
    pub fn heavy(&self) -> Result<Scenario, ReportError> {
        Ok(self.scenario.with_cable(CableParams::heavy())?)
    }

    /// The phi0 rule's description.
    pub fn phi0_text(&self) -> String {
        self.scenario.phi0_rule().describe()
    }

    /// The fit applied to the coefficient table.
    pub fn fit(&self) -> FitMethod {
        self.scenario.coefficient_set().fit()
    }

    /// Choose between the full and the quick resolution.
    pub fn pick(&self, full: usize, quick: usize) -> usize {
        if self.quick { quick } else { full }
    }
}

/// The scenario of `--aero FILE` and `--phi0 FILE` (`reproduce`, `sweep`): the light cable, the
/// user's coefficient table or the project's default set, the user's phi0(U) table or the
/// frictionless equilibrium; with the phi0 table, when given.
///
/// # Errors
/// An unreadable or invalid table (bad input, exit code 2).
pub fn load_scenario(
    aero: Option<&Path>,
    phi0: Option<&Path>,
) -> Result<(Scenario, Option<Phi0Table>), ReportError> {
    let set = match aero {
        Some(path) => CoefficientSet::from_table(CoefficientTable::from_path(path)?)?,
        None => CoefficientSet::project_default()?,
    };
    let phi0_table = phi0.map(Phi0Table::from_path).transpose()?;
    let scenario = Scenario::new(CableParams::light(), set)?;
    let scenario = match &phi0_table {
        Some(t) => scenario.with_phi0(Phi0Source::Table(t.clone()))?,
        None => scenario,
    };
    Ok((scenario, phi0_table))
}

fn origin(aero: Option<&Path>, set: &CoefficientSet) -> String {
    let (table, fit) = (set.table(), set.fit());
    let curves = set.fitted_curves();
    let chosen: Vec<String> = [
        ("C_l", &curves.lift.report),
        ("C_d", &curves.drag.report),
        ("C_m", &curves.moment.report),
    ]
    .iter()
    .filter_map(|(name, r)| r.lambda.map(|l| format!("{name} {l:.3e}")))
    .collect();
    let fit = if chosen.is_empty() {
        fit_in_words(&fit)
    } else {
        format!(
            "{} (lambda chosen: {})",
            fit_in_words(&fit),
            chosen.join(", ")
        )
    };
    match aero {
        Some(path) => format!(
            "user table {} (source: {}; method: {}), fitted by {fit}",
            path.display(),
            table.provenance.source,
            table.provenance.method
        ),
        None => format!(
            "the project's default set {} (source: {}; code revision {}), fitted by {fit}. \
             Its vortex method's birth offset (0.1 R) is a length the results depend on without \
             a limit, and it is not in the verdicts' probabilities: sets computed at 0.07 R and \
             0.2 R ship beside it (vortex-hr0.2-phistar35-offset0.07.csv and -offset0.2.csv, for \
             --aero), and docs/vortex2d.md gives the verdicts they change",
            stay_cable::aero_data::defaults::VORTEX_DEFAULT_NAME,
            table.provenance.source,
            table
                .provenance
                .extra
                .get("code_revision")
                .map_or("unknown", String::as_str)
        ),
    }
}

/// A coefficient fit in words for the report (its abscissa is the rivulet angle, in radians),
/// instead of the method's `Debug` form.
pub fn fit_in_words(fit: &FitMethod) -> String {
    use stay_cable::aero_data::{Kinks, Smoothing};
    match *fit {
        FitMethod::Polynomial { order } => format!("a least-squares polynomial of degree {order}"),
        FitMethod::Fourier { order } => {
            format!("a least-squares Fourier series up to harmonic {order}")
        }
        FitMethod::CubicSpline { smoothing } if smoothing <= 0.0 => {
            "the interpolating natural cubic spline".into()
        }
        FitMethod::CubicSpline { smoothing } => {
            format!("a natural cubic smoothing spline (lambda {smoothing:.3e})")
        }
        FitMethod::PenalizedSpline { smoothing, kinks } => {
            let lambda = match smoothing {
                Smoothing::Gcv => "smoothing chosen by generalised cross-validation".to_owned(),
                Smoothing::Ubre | Smoothing::Auto => {
                    "smoothing chosen by the unbiased risk estimate against the intervals"
                        .to_owned()
                }
                Smoothing::Fixed { lambda } => format!("smoothing lambda {lambda:.3e}"),
            };
            let breaks = match kinks {
                Kinks::None => "no slope break".to_owned(),
                Kinks::One { x } => format!("a slope break at {:.1} deg", x.to_degrees()),
                Kinks::Symmetric { x } => {
                    format!("slope breaks at +-{:.1} deg", x.to_degrees())
                }
            };
            format!("a penalised cubic spline weighted by the intervals ({lambda}, {breaks})")
        }
    }
}

#[cfg(test)]
mod tests {
    use stay_cable::aero_data::{FitMethod, Kinks, Smoothing};

    #[test]
    fn the_fit_is_described_in_words_not_debug_output() {
        let default = FitMethod::PenalizedSpline {
            smoothing: Smoothing::Auto,
            kinks: Kinks::Symmetric {
                x: 35f64.to_radians(),
            },
        };
        assert_eq!(
            super::fit_in_words(&default),
            "a penalised cubic spline weighted by the intervals (smoothing chosen by the unbiased \
             risk estimate against the intervals, slope breaks at +-35.0 deg)"
        );
        for fit in [
            default,
            FitMethod::CubicSpline { smoothing: 0.0 },
            FitMethod::CubicSpline { smoothing: 0.5 },
            FitMethod::Polynomial { order: 3 },
            FitMethod::Fourier { order: 4 },
        ] {
            let words = super::fit_in_words(&fit);
            assert!(!words.contains('{') && !words.contains("::"), "{words}");
        }
    }
}
