//! The vortex method's convergence study: the same bodies at refined time steps, surface points,
//! sheet formation times, birth offsets and core radii, with the original shedding rules beside them, and an
//! ensemble of independent start-ups that checks the batch-means standard error.
//!
//! Every run is a fixed body in the steady wind of the study; every average carries its 95 %
//! interval, so a change that stays inside the intervals is not a change (docs/vortex2d.md).

use vortex2d::VortexParams;
use vortex2d::driver::{FixedBodyRun, startup_ensemble};

use super::vortex::{Averaging, FixedBody, fixed_body_runs};
use crate::error::Result;
use crate::scenario::Scenario;

/// A body of the study.
#[derive(Debug, Clone, Copy, PartialEq)]
pub struct StudyBody {
    /// Its name in the outputs.
    pub name: &'static str,
    /// Rivulet height h_r (0: the plain cylinder).
    pub rivulet_height: f64,
    /// Rivulet angle, degrees.
    pub phi_deg: f64,
}

/// The three bodies: the plain cylinder and the rivulet at 40 and 60 degrees.
pub fn study_bodies(scenario: &Scenario) -> [StudyBody; 3] {
    let h = scenario.vortex().rivulet_height;
    [
        StudyBody {
            name: "plain cylinder",
            rivulet_height: 0.0,
            phi_deg: 0.0,
        },
        StudyBody {
            name: "rivulet at 40 deg",
            rivulet_height: h,
            phi_deg: 40.0,
        },
        StudyBody {
            name: "rivulet at 60 deg",
            rivulet_height: h,
            phi_deg: 60.0,
        },
    ]
}

/// How much of the study to run.
#[derive(Debug, Clone, Copy, PartialEq, Eq)]
pub enum StudyLevel {
    /// Two time steps, short records, every sensitivity once (a smoke test).
    Quick,
    /// Delta T = 0.4 ... 0.05 R/U, 1-s records, no sensitivity rows.
    Standard,
    /// Delta T down to 0.025 R/U, 7-s records (about 100 shedding periods), every sensitivity.
    Long,
}

impl StudyLevel {
    /// Transient and averaging interval of the level.
    pub fn averaging(self) -> Averaging {
        let (transient, average) = match self {
            Self::Quick => (0.05, 0.2),
            Self::Standard => (0.5, 1.0),
            Self::Long => (1.0, 7.0),
        };
        Averaging { transient, average }
    }
}

/// Which shedding rules a case uses.
#[derive(Debug, Clone, Copy, PartialEq, Eq)]
pub enum SheddingRules {
    /// The converged rules (the defaults).
    Converged,
    /// The model before the convergence work (`VortexParams::original`).
    Original,
}

impl SheddingRules {
    /// The label in the outputs.
    pub fn label(self) -> &'static str {
        match self {
            Self::Converged => "converged",
            Self::Original => "original",
        }
    }
}

/// The resolution parameter a case varies.
#[derive(Debug, Clone, Copy, PartialEq, Eq)]
pub enum StudyParameter {
    /// Delta T, R/U.
    TimeStep,
    /// Surface quadrature points.
    SurfacePoints,
    /// The sheet formation time tau, R/U.
    SheetFormationTime,
    /// The birth offset, R.
    BirthOffset,
    /// The core radius delta of the desingularised convection kernel, R.
    CoreRadius,
}

impl StudyParameter {
    /// The column name in the outputs (with its unit).
    pub fn label(self) -> &'static str {
        match self {
            Self::TimeStep => "time_step_R_over_U",
            Self::SurfacePoints => "surface_points",
            Self::SheetFormationTime => "sheet_formation_time_R_over_U",
            Self::BirthOffset => "birth_offset_R",
            Self::CoreRadius => "core_radius_R",
        }
    }
}

/// One run of the study.
#[derive(Debug, Clone, Copy, PartialEq)]
pub struct StudyCase {
    /// Index into [`study_bodies`].
    pub body: usize,
    /// The parameter varied.
    pub parameter: StudyParameter,
    /// Its value.
    pub value: f64,
    /// The shedding rules.
    pub rules: SheddingRules,
    /// The full parameters.
    pub params: VortexParams,
}

fn base(scenario: &Scenario, body: &StudyBody) -> VortexParams {
    if body.rivulet_height == 0.0 {
        scenario.vortex().params.with_plain_cylinder()
    } else {
        scenario.vortex().params
    }
}

/// The cases of a level, in output order.
pub fn study_cases(scenario: &Scenario, level: StudyLevel) -> Vec<StudyCase> {
    let bodies = study_bodies(scenario);
    let steps: &[f64] = match level {
        StudyLevel::Quick => &[0.2, 0.1],
        StudyLevel::Long => &[0.4, 0.2, 0.1, 0.05, 0.025],
        StudyLevel::Standard => &[0.4, 0.2, 0.1, 0.05],
    };
    let fine = if level == StudyLevel::Quick {
        0.1
    } else {
        0.05
    };
    let mut cases = Vec::new();
    for (body, b) in bodies.iter().enumerate() {
        for &dt in steps {
            cases.push(StudyCase {
                body,
                parameter: StudyParameter::TimeStep,
                value: dt,
                rules: SheddingRules::Converged,
                params: base(scenario, b).with_time_step(dt),
            });
        }
    }
    for &dt in steps.iter().filter(|&&dt| (0.05..=0.2).contains(&dt)) {
        cases.push(StudyCase {
            body: 0,
            parameter: StudyParameter::TimeStep,
            value: dt,
            rules: SheddingRules::Original,
            params: VortexParams::original()
                .with_plain_cylinder()
                .with_time_step(dt),
        });
    }
    if level == StudyLevel::Standard {
        return cases;
    }
    let at_fine = |body: usize| base(scenario, &bodies[body]).with_time_step(fine);
    let mut sensitivity = |body: usize, parameter: StudyParameter, value: f64, params| {
        cases.push(StudyCase {
            body,
            parameter,
            value,
            rules: SheddingRules::Converged,
            params,
        });
    };
    for body in [0, 1] {
        for n in [360usize, 1440] {
            let params = at_fine(body).with_surface_points(n);
            sensitivity(body, StudyParameter::SurfacePoints, n as f64, params);
        }
    }
    for tau in [0.1, 0.4] {
        let params = at_fine(0).with_sheet_formation_time(tau);
        sensitivity(0, StudyParameter::SheetFormationTime, tau, params);
    }
    for h in [0.05, 0.2] {
        let params = at_fine(0).with_birth_offset(h);
        sensitivity(0, StudyParameter::BirthOffset, h, params);
    }
    for body in [0, 1] {
        for delta in [0.025, 0.1] {
            let params = at_fine(body).with_core_radius(delta);
            sensitivity(body, StudyParameter::CoreRadius, delta, params);
        }
    }
    cases
}

fn body_of(body: &StudyBody, params: VortexParams) -> FixedBody {
    if body.rivulet_height == 0.0 {
        FixedBody::Plain { params }
    } else {
        FixedBody::Rivulet {
            phi_deg: body.phi_deg,
            params,
        }
    }
}

/// Run every case in parallel at wind speed `wind_speed` (m/s).
///
/// # Errors
/// The first failed run.
pub fn run_study(
    scenario: &Scenario,
    cases: &[StudyCase],
    wind_speed: f64,
    averaging: Averaging,
) -> Result<Vec<FixedBodyRun>> {
    let bodies = study_bodies(scenario);
    let jobs: Vec<FixedBody> = cases
        .iter()
        .map(|c| body_of(&bodies[c.body], c.params))
        .collect();
    fixed_body_runs(scenario, &jobs, wind_speed, averaging)
}

/// An ensemble of independent start-ups of the plain cylinder.
#[derive(Debug, Clone)]
pub struct StartupEnsemble {
    /// Each member's parameters (they differ in the start-up perturbation).
    pub members: Vec<VortexParams>,
    /// Each member's run.
    pub runs: Vec<FixedBodyRun>,
}

impl StartupEnsemble {
    /// Standard deviation of the members' mean C_d.
    pub fn drag_spread(&self) -> f64 {
        let means: Vec<f64> = self.runs.iter().map(|r| r.drag.mean).collect();
        let n = means.len() as f64;
        let mean = means.iter().sum::<f64>() / n;
        (means.iter().map(|m| (m - mean).powi(2)).sum::<f64>() / (n - 1.0)).sqrt()
    }

    /// The members' mean batch-means standard error of C_d.
    pub fn mean_standard_error(&self) -> f64 {
        self.runs.iter().map(|r| r.drag.std_error).sum::<f64>() / self.runs.len() as f64
    }

    /// [`Self::drag_spread`] / [`Self::mean_standard_error`]: about 1 when the batch-means
    /// error is right.
    pub fn spread_to_error_ratio(&self) -> f64 {
        self.drag_spread() / self.mean_standard_error()
    }

    /// Relative uncertainty of a standard deviation from this many members, 1/sqrt(2 (n - 1)).
    pub fn ratio_uncertainty(&self) -> f64 {
        1.0 / (2.0 * (self.runs.len() as f64 - 1.0)).sqrt()
    }
}

/// `members` start-ups of the plain cylinder at Delta T = `time_step` R/U.
///
/// # Errors
/// The first failed run.
pub fn startup_study(
    scenario: &Scenario,
    members: usize,
    time_step: f64,
    wind_speed: f64,
    averaging: Averaging,
) -> Result<StartupEnsemble> {
    let members = startup_ensemble(
        scenario
            .vortex()
            .params
            .with_plain_cylinder()
            .with_time_step(time_step),
        members,
    );
    let jobs: Vec<FixedBody> = members
        .iter()
        .map(|&params| FixedBody::Plain { params })
        .collect();
    let runs = fixed_body_runs(scenario, &jobs, wind_speed, averaging)?;
    Ok(StartupEnsemble { members, runs })
}
