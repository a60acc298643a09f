//! A scenario: one cable, one coefficient set, one rule for phi0(U) and one vortex configuration.
//!
//! Every experiment of [`crate::experiments`] takes a [`Scenario`] and derives what it needs from
//! it, so nothing is given twice: the vortex body is the cable's own section (radius D/2) with the
//! configured rivulet height, the air density is the cable's rho_a, and the frictionless phi0(U)
//! balances the cable's own rivulet weight (eq. 27 with F_0 = 0):
//!
//! ```text
//! m_r g cos(phi0) + rho_a D U^2 C_m(phi0) = 0,   statically stable root in the data range ∩ [0, pi].
//! ```

use std::sync::Arc;

use aero_data::{
    AeroCoefficients, CoefficientTable, EquilibriumAngle, FitMethod, FittedCoefficients, Phi0Table,
};
use cable_linear::{CableParams, FrictionlessEquilibrium, RootChoice};
use vortex2d::{RivuletMap, UpperSeparation, VortexParams};

use crate::error::{Result, require};

/// The coefficient set of a scenario: the table, the fit chosen for it, and the fitted curves.
#[derive(Debug, Clone)]
pub struct CoefficientSet {
    /// The table as measured or computed, before any extension.
    source: CoefficientTable,
    /// How `source` became `table`.
    preparation: Preparation,
    table: CoefficientTable,
    fit: FitMethod,
    fitted: FittedCoefficients,
}

/// How a coefficient set's table is made from its source table.
#[derive(Debug, Clone, Copy, PartialEq, Eq)]
pub enum Preparation {
    /// Used as given.
    AsGiven,
    /// Extended to negative angles by its mirror symmetry (`CoefficientTable::mirrored`).
    Mirrored,
}

impl CoefficientSet {
    /// The project's default set (the vortex method's, committed in `aero-data`) with its fit.
    ///
    /// # Errors
    /// Only if the embedded file fails to parse or fit (a build defect).
    pub fn project_default() -> Result<Self> {
        Self::prepared(
            aero_data::defaults::vortex_default()?,
            Preparation::Mirrored,
            aero_data::defaults::VORTEX_DEFAULT_FIT,
        )
    }

    /// A user's table with the fit of [`user_table_fit`].
    ///
    /// # Errors
    /// When the fit fails (too few points for the method).
    pub fn from_table(table: CoefficientTable) -> Result<Self> {
        let fit = user_table_fit(&table);
        Self::fitted(table, fit)
    }

    /// A table with a chosen fit.
    ///
    /// # Errors
    /// When the fit fails.
    pub fn fitted(table: CoefficientTable, fit: FitMethod) -> Result<Self> {
        Self::prepared(table, Preparation::AsGiven, fit)
    }

    /// `source` prepared by `preparation`, then fitted.
    ///
    /// # Errors
    /// When the preparation or the fit fails.
    pub fn prepared(
        source: CoefficientTable,
        preparation: Preparation,
        fit: FitMethod,
    ) -> Result<Self> {
        let table = match preparation {
            Preparation::AsGiven => source.clone(),
            Preparation::Mirrored => source.mirrored()?,
        };
        let fitted = table.fit(fit)?;
        Ok(Self {
            source,
            preparation,
            table,
            fit,
            fitted,
        })
    }

    /// The same set made from another source table (a resampled one), prepared and fitted the
    /// same way (a fit chosen by the data is chosen again).
    ///
    /// # Errors
    /// When the preparation or the fit fails.
    pub fn with_source(&self, source: CoefficientTable) -> Result<Self> {
        Self::prepared(source, self.preparation, self.fit)
    }

    /// The table as measured or computed, before any extension.
    pub fn source(&self) -> &CoefficientTable {
        &self.source
    }

    /// How the table was made from the source.
    pub fn preparation(&self) -> Preparation {
        self.preparation
    }

    /// The table as loaded.
    pub fn table(&self) -> &CoefficientTable {
        &self.table
    }

    /// The fit method applied.
    pub fn fit(&self) -> FitMethod {
        self.fit
    }

    /// The fitted curves, with values and derivatives per radian.
    pub fn fitted_curves(&self) -> &FittedCoefficients {
        &self.fitted
    }

    /// The fitted set as the trait every model consumes.
    pub fn coefficients(&self) -> &dyn AeroCoefficients {
        &self.fitted
    }
}

/// The fit applied to a user's coefficient table: with interval columns, the penalised spline
/// weighted by them with its smoothing chosen by the unbiased risk estimate against them (the
/// intervals are the noise);
/// without, the interpolating natural cubic spline (nothing to weigh the scatter by).
pub fn user_table_fit(table: &CoefficientTable) -> FitMethod {
    if table.intervals().is_some() {
        FitMethod::PenalizedSpline {
            smoothing: aero_data::Smoothing::Auto,
            kinks: aero_data::Kinks::None,
        }
    } else {
        FitMethod::CubicSpline { smoothing: 0.0 }
    }
}

/// Where phi0(U) comes from.
#[derive(Debug, Clone)]
pub enum Phi0Source {
    /// The frictionless equilibrium of the scenario's cable and coefficient set (the default).
    Frictionless,
    /// A measured phi0(U) table, fitted by the default method of `aero-data`.
    Table(Phi0Table),
}

/// The vortex configuration: the rivulet on the section and the numerical parameters.
#[derive(Debug, Clone, Copy, PartialEq, serde::Serialize)]
pub struct VortexConfig {
    /// Rivulet height h_r of the conformal map (41), relative to R (the paper's runs: 0.2,
    /// i.e. d/D = 0.1).
    pub rivulet_height: f64,
    /// The vortex method's parameters (time step, shedding rules, separation model).
    pub params: VortexParams,
}

impl Default for VortexConfig {
    /// h_r = 0.2 and the converged parameters with the upper-separation heuristic (46)-(47) at
    /// phi* = 35 deg, as in the paper's Figs 18-25.
    fn default() -> Self {
        Self {
            rivulet_height: 0.2,
            params: VortexConfig::params_for_phi_star(35.0),
        }
    }
}

impl VortexConfig {
    /// The converged default parameters with the heuristic (46)-(47) at `phi_star_deg` degrees.
    pub fn params_for_phi_star(phi_star_deg: f64) -> VortexParams {
        VortexParams::default().with_upper_separation(UpperSeparation::RivuletHeuristic {
            phi_star: phi_star_deg.to_radians(),
        })
    }

    /// The same configuration with the nascent vortex born `birth_offset` R off the wall
    /// (`VortexParams::birth_offset`, 0.1 by default; docs/vortex2d.md, "The nascent shear
    /// layer", says what it sets).
    pub fn with_birth_offset(self, birth_offset: f64) -> Self {
        Self {
            params: self.params.with_birth_offset(birth_offset),
            ..self
        }
    }

    /// The same configuration with phi* = `phi_star_deg` degrees.
    pub fn with_phi_star(self, phi_star_deg: f64) -> Self {
        Self {
            params: self
                .params
                .with_upper_separation(UpperSeparation::RivuletHeuristic {
                    phi_star: phi_star_deg.to_radians(),
                }),
            ..self
        }
    }
}

/// One cable, one coefficient set, one phi0 rule, one vortex configuration.
#[derive(Clone)]
pub struct Scenario {
    cable: CableParams,
    coefficients: Arc<CoefficientSet>,
    phi0_source: Phi0Source,
    phi0_rule: Arc<dyn EquilibriumAngle>,
    /// The same rule as its solver when it is the frictionless equilibrium (another cable reuses
    /// its scan of C_m).
    frictionless: FrictionlessSolver,
    vortex: VortexConfig,
}

/// The frictionless equilibrium on a scenario's fitted set.
type Frictionless = FrictionlessEquilibrium<FittedCoefficients>;

/// A scenario's phi0 rule as its frictionless solver, if it is one.
type FrictionlessSolver = Option<Arc<Frictionless>>;

impl std::fmt::Debug for Scenario {
    fn fmt(&self, f: &mut std::fmt::Formatter<'_>) -> std::fmt::Result {
        f.debug_struct("Scenario")
            .field("cable", &self.cable)
            .field("coefficients", &self.coefficients.table.provenance.source)
            .field("phi0", &self.phi0_rule.describe())
            .field("vortex", &self.vortex)
            .finish()
    }
}

impl Scenario {
    /// A scenario with the frictionless phi0(U) and the default vortex configuration.
    ///
    /// # Errors
    /// Invalid cable parameters, or a coefficient set the equilibrium cannot bracket.
    pub fn new(cable: CableParams, coefficients: CoefficientSet) -> Result<Self> {
        Self::with_parts(
            cable,
            Arc::new(coefficients),
            Phi0Source::Frictionless,
            VortexConfig::default(),
        )
    }

    /// The paper's light-damping cable (Section 3) with the project's default coefficient set.
    ///
    /// # Errors
    /// Only if the embedded default set fails to load (a build defect).
    pub fn paper_light() -> Result<Self> {
        Self::new(CableParams::light(), CoefficientSet::project_default()?)
    }

    fn with_parts(
        cable: CableParams,
        coefficients: Arc<CoefficientSet>,
        phi0_source: Phi0Source,
        vortex: VortexConfig,
    ) -> Result<Self> {
        cable.validate()?;
        let (phi0_rule, frictionless) = phi0_rule(&cable, &coefficients, &phi0_source)?;
        Ok(Self {
            cable,
            coefficients,
            phi0_source,
            phi0_rule,
            frictionless,
            vortex,
        })
    }

    /// The same scenario with another cable (phi0 rebuilt for it when frictionless, from the
    /// same scan of C_m; a phi0(U) table does not depend on the cable and is kept).
    ///
    /// # Errors
    /// Invalid cable parameters.
    pub fn with_cable(&self, cable: CableParams) -> Result<Self> {
        cable.validate()?;
        let (phi0_rule, frictionless): (Arc<dyn EquilibriumAngle>, _) = match &self.frictionless {
            Some(solver) => {
                let solver = Arc::new(solver.for_cable(cable)?);
                (solver.clone(), Some(solver))
            }
            None => (Arc::clone(&self.phi0_rule), None),
        };
        Ok(Self {
            cable,
            phi0_rule,
            frictionless,
            ..self.clone()
        })
    }

    /// The same scenario with phi0(U) from `source`.
    ///
    /// # Errors
    /// When the table cannot be fitted.
    pub fn with_phi0(&self, source: Phi0Source) -> Result<Self> {
        Self::with_parts(
            self.cable,
            Arc::clone(&self.coefficients),
            source,
            self.vortex,
        )
    }

    /// The same scenario with another coefficient set (phi0 rebuilt when frictionless).
    ///
    /// # Errors
    /// When the equilibrium cannot be set up for the new set.
    pub fn with_coefficients(&self, coefficients: CoefficientSet) -> Result<Self> {
        Self::with_parts(
            self.cable,
            Arc::new(coefficients),
            self.phi0_source.clone(),
            self.vortex,
        )
    }

    /// The same scenario with another vortex configuration.
    ///
    /// # Errors
    /// [`crate::StayCableError::InvalidParameter`] for a negative or non-finite rivulet height.
    pub fn with_vortex(&self, vortex: VortexConfig) -> Result<Self> {
        require(
            "rivulet_height",
            vortex.rivulet_height,
            vortex.rivulet_height.is_finite() && vortex.rivulet_height >= 0.0,
            "finite and >= 0",
        )?;
        Ok(Self {
            vortex,
            ..self.clone()
        })
    }

    /// The cable.
    pub fn cable(&self) -> &CableParams {
        &self.cable
    }

    /// The coefficient set.
    pub fn coefficient_set(&self) -> &CoefficientSet {
        &self.coefficients
    }

    /// The fitted coefficients as the trait every model consumes.
    pub fn coefficients(&self) -> &dyn AeroCoefficients {
        self.coefficients.coefficients()
    }

    /// Where phi0(U) comes from.
    pub fn phi0_source(&self) -> &Phi0Source {
        &self.phi0_source
    }

    /// The rule giving phi0(U).
    pub fn phi0_rule(&self) -> &dyn EquilibriumAngle {
        self.phi0_rule.as_ref()
    }

    /// The vortex configuration.
    pub fn vortex(&self) -> &VortexConfig {
        &self.vortex
    }

    /// The vortex body: the cable's section (R = D/2) with a rivulet of the configured height at
    /// `phi` (radians, clockwise from the wind).
    ///
    /// # Errors
    /// A rivulet height or angle the map (41) does not accept.
    pub fn vortex_body(&self, phi: f64) -> Result<RivuletMap> {
        Ok(RivuletMap::new(
            self.cable.radius(),
            self.vortex.rivulet_height,
            phi,
        )?)
    }

    /// The plain cylinder of the cable's section (no rivulet).
    ///
    /// # Errors
    /// Never for a validated cable; kept fallible as the map is.
    pub fn plain_body(&self) -> Result<RivuletMap> {
        Ok(RivuletMap::new(self.cable.radius(), 0.0, 0.0)?)
    }
}

/// The rule of `source`, and its solver when it is the frictionless equilibrium.
fn phi0_rule(
    cable: &CableParams,
    coefficients: &CoefficientSet,
    source: &Phi0Source,
) -> Result<(Arc<dyn EquilibriumAngle>, FrictionlessSolver)> {
    Ok(match source {
        Phi0Source::Table(table) => (Arc::new(table.fit(FitMethod::default())?), None),
        Phi0Source::Frictionless => {
            let (lo, hi) = coefficients.fitted.alpha_range();
            let bracket = (lo.max(0.0), hi.min(std::f64::consts::PI));
            let solver = Arc::new(
                FrictionlessEquilibrium::new(coefficients.fitted.clone(), *cable, bracket)?
                    .with_choice(RootChoice::StaticallyStable),
            );
            (solver.clone(), Some(solver))
        }
    })
}
