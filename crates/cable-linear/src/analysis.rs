//! One complete linear analysis: build G at an operating point, eigen-decompose it, report
//! Lambda and delta (eq. 40). [`StabilityProblem`] ties a cable to a coefficient set so sweeps and
//! boundary searches only vary (U, R_c, phi0).

use aero_data::{AeroCoefficients, EquilibriumAngle};
use nalgebra::Matrix6;

use crate::error::Result;
use crate::matrices::LinearSystem;
use crate::modal::ModalAnalysis;
use crate::params::{CableParams, OperatingPoint};

/// The linear system at one operating point with its eigen-analysis.
#[derive(Debug, Clone, PartialEq)]
pub struct Analysis {
    /// The matrices of (34)-(36).
    pub system: LinearSystem,
    /// G of (39).
    pub system_matrix: Matrix6<f64>,
    /// Eigenvalues, eigenvectors and delta_j.
    pub modes: ModalAnalysis,
}

impl Analysis {
    /// Analyse a linear system.
    ///
    /// # Errors
    /// [`crate::LinearError::NonFiniteMatrix`], [`crate::LinearError::EigenNoConvergence`].
    pub fn of(system: LinearSystem) -> Result<Self> {
        let system_matrix = system.system_matrix()?;
        let modes = ModalAnalysis::of(&system_matrix)?;
        Ok(Self {
            system,
            system_matrix,
            modes,
        })
    }

    /// Lambda = max Re(lambda), dimensionless time.
    pub fn stability_index(&self) -> f64 {
        self.modes.stability_index()
    }

    /// delta of the mode attaining Lambda.
    pub fn mode_character(&self) -> f64 {
        self.modes.mode_character()
    }

    /// Lambda in physical time: Lambda omega, 1/s (the growth rate of the leading mode's
    /// amplitude when positive).
    pub fn growth_rate(&self) -> f64 {
        self.stability_index() * self.system.groups.omega
    }
}

/// A cable with a coefficient set: the inputs that stay fixed across a sweep.
#[derive(Clone, Copy)]
pub struct StabilityProblem<'a> {
    /// The cable.
    pub params: CableParams,
    /// C_l, C_d, C_m over alpha.
    pub coefficients: &'a dyn AeroCoefficients,
}

impl<'a> StabilityProblem<'a> {
    /// A problem for `params` and `coefficients`.
    pub fn new(params: CableParams, coefficients: &'a dyn AeroCoefficients) -> Self {
        Self {
            params,
            coefficients,
        }
    }

    /// The analysis at (U, R_c, phi0).
    ///
    /// # Errors
    /// Invalid parameters, phi0 outside the coefficient set, eigen failure.
    pub fn analyse(&self, operating_point: OperatingPoint) -> Result<Analysis> {
        let sample = self.coefficients.sample(operating_point.phi0)?;
        Analysis::of(LinearSystem::new(&self.params, operating_point, sample)?)
    }

    /// Whether the section is linearly stable at (U, R_c, phi0) (Lambda < 0), by the Routh
    /// criterion without an eigen-decomposition ([`crate::hurwitz::is_stable_sign_only`]).
    ///
    /// # Errors
    /// Invalid parameters, phi0 outside the coefficient set, a non-finite G.
    pub fn is_stable(&self, operating_point: OperatingPoint) -> Result<bool> {
        let sample = self.coefficients.sample(operating_point.phi0)?;
        let system = LinearSystem::new(&self.params, operating_point, sample)?;
        Ok(crate::hurwitz::is_stable_sign_only(
            &system.system_matrix()?,
        ))
    }

    /// The analysis at (U, R_c) with phi0 from `rule`.
    ///
    /// # Errors
    /// As [`Self::analyse`], and the errors of `rule`.
    pub fn analyse_with(
        &self,
        rule: &dyn EquilibriumAngle,
        wind_speed: f64,
        characteristic_radius: f64,
    ) -> Result<Analysis> {
        let phi0 = rule.phi0(wind_speed)?;
        self.analyse(OperatingPoint {
            wind_speed,
            characteristic_radius,
            phi0,
        })
    }
}
