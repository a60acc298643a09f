//! The inputs of a reproduction: coefficient set, equilibrium rule, grid resolution, revision.

use std::path::Path;

use aero_data::{
    AeroCoefficients, CoefficientTable, EquilibriumAngle, FitMethod, FittedCoefficients,
    FrictionlessEquilibrium, Phi0Table, RivuletBalance, RootChoice,
};
use cable_linear::CableParams;

use crate::XtaskError;

/// Where phi0(U) comes from: a user's table, fitted, or the frictionless equilibrium of the
/// coefficient set in use.
pub struct Phi0Rule(Box<dyn EquilibriumAngle>);

impl Phi0Rule {
    /// As a trait object.
    pub fn rule(&self) -> &dyn EquilibriumAngle {
        self.0.as_ref()
    }
}

/// Everything the figures read.
pub struct Inputs {
    /// The coefficient set (the user's, or the default).
    pub coefficients: FittedCoefficients,
    /// The table behind it.
    pub table: CoefficientTable,
    /// The equilibrium rule (the user's table, or the frictionless equilibrium).
    pub phi0: Phi0Rule,
    /// The phi0 table, when given.
    pub phi0_table: Option<Phi0Table>,
    /// Where the coefficients came from (for the report).
    pub coefficient_origin: String,
    /// The fit applied to the coefficient table.
    pub fit: FitMethod,
    /// Coarse grids.
    pub quick: bool,
    /// Long vortex records (the convergence study).
    pub long: bool,
    /// `git describe` of the working tree, or "unknown".
    pub revision: String,
}

/// The fit used for users' coefficient tables (the default set has its own, see aero-data).
pub const FIT: FitMethod = FitMethod::CubicSpline { smoothing: 0.0 };

impl Inputs {
    /// Load the user's tables (if any).
    pub fn load(aero: Option<&Path>, phi0: Option<&Path>, quick: bool) -> Result<Self, XtaskError> {
        let (table, fit) = match aero {
            Some(path) => (CoefficientTable::from_path(path)?, FIT),
            None => (
                aero_data::defaults::vortex_default()?,
                aero_data::defaults::VORTEX_DEFAULT_FIT,
            ),
        };
        let coefficients = table.fit(fit)?;
        let phi0_table = phi0.map(Phi0Table::from_path).transpose()?;
        let rule = match &phi0_table {
            Some(t) => Phi0Rule(Box::new(t.fit(FitMethod::default())?)),
            None => {
                let (lo, hi) = coefficients.alpha_range();
                let bracket = (lo.max(0.0), hi.min(std::f64::consts::PI));
                let cable = CableParams::light();
                let balance = RivuletBalance {
                    rivulet_mass: cable.rivulet_mass,
                    air_density: cable.air_density,
                    diameter: cable.diameter,
                    gravity: cable.gravity,
                };
                Phi0Rule(Box::new(
                    FrictionlessEquilibrium::new(coefficients.clone(), balance, bracket)?
                        .with_choice(RootChoice::StaticallyStable),
                ))
            }
        };
        let coefficient_origin = match aero {
            Some(path) => format!(
                "user table {} (source: {}; method: {}), fitted by {fit:?}",
                path.display(),
                table.provenance.source,
                table.provenance.method
            ),
            None => format!(
                "the project's default set {} (source: {}; code revision {}), fitted by {fit:?}",
                aero_data::defaults::VORTEX_DEFAULT_NAME,
                table.provenance.source,
                table
                    .provenance
                    .extra
                    .get("code_revision")
                    .map_or("unknown", String::as_str)
            ),
        };
        Ok(Self {
            coefficients,
            table,
            phi0: rule,
            phi0_table,
            coefficient_origin,
            fit,
            quick,
            long: false,
            revision: crate::output::revision(),
        })
    }

    /// Choose between the full and the quick resolution.
    pub fn pick(&self, full: usize, quick: usize) -> usize {
        if self.quick { quick } else { full }
    }
}
