//! Tuning of the vortex model, every choice the paper leaves open, with its default.
//!
//! **Refinement that only refines.** Every rule is stated in convective time (units of R/|U|) or
//! in lengths (units of R), never in step or vortex counts, so that refining Delta T changes the
//! discretisation and nothing else. A duration d becomes round(d / time_step_factor) steps
//! ([`VortexParams::steps_for`]); at the paper's Delta T = 0.2 R/U the defaults give the step
//! counts of the original model (sheets younger than 5 steps are not cut, sheets of 150 vortices
//! are, 10 start-up steps).
//!
//! **The shedding rules.** Two rules decide whether the method converges in Delta T (measured
//! in docs/vortex2d.md, section "Convergence"):
//!
//! * [`VortexParams::sheet_formation_time`] tau: the Thwaites search (front stagnation point and
//!   both marches) runs on the flow without the attached-sheet vortices younger than tau. Those
//!   vortices stand for the vorticity that the boundary layer is discharging at separation, the
//!   forming free shear layer; held at `birth_offset` from the wall just downstream of the point,
//!   they induce an adverse slip gradient upstream of themselves that moves the separation point
//!   forward, more so the finer the step (more of them sit near the point). Thwaites' method
//!   models the layer's response to the outer flow; the layer's own discharged vorticity is not
//!   outer flow until it has left the separation region. tau is the time the young sheet needs to
//!   do so: at the default 0.2 R/U a nascent vortex convected at about half the slip speed
//!   (|u_s| ~ 1.3 U) has moved about 0.13 R = 1.3 birth offsets downstream, i.e. farther from the
//!   separation point than it is from the wall. The flux (eq. 44) and the loads still use the full
//!   flow. tau = 0 is the original model.
//! * [`NewbornStep::Half`]: a nascent vortex is convected for Delta T / 2 in its birth step, since
//!   it stands for the circulation released uniformly over the step, whose centroid has travelled
//!   half a step at the step's end. [`NewbornStep::Full`] (the original model) convects it a whole
//!   step, a first-order error in Delta T.

use serde::{Deserialize, Serialize};

use crate::error::{Result, VortexError, positive};
use crate::kernel::{Backend, CoreModel, Summation};
use crate::separation::UpperSeparation;

/// How far a nascent vortex is convected in the step it is born in.
#[derive(Debug, Clone, Copy, PartialEq, Eq, Serialize, Deserialize)]
pub enum NewbornStep {
    /// A whole step (the original model: first order in Delta T).
    Full,
    /// Half a step: the centroid of circulation released uniformly over the step.
    Half,
}

/// The speed u_s whose flux 1/2 u_s |u_s| (eq. 44) a separation point sheds.
#[derive(Debug, Clone, Copy, PartialEq, Eq, Serialize, Deserialize)]
pub enum ShedFlux {
    /// The slip of the full flow at the separation point (the paper's model): with the forming
    /// sheet present it is the wall speed under the sheet, on its inner side.
    WallSlip,
    /// The slip of the boundary layer's outer flow, the flow the separation search uses
    /// (without the forming sheet): the edge speed u_e the layer separates with.
    BoundaryLayerEdge,
}

/// How the rivulet's conformal map f (eq. 41) enters the flow's evolution. The loads use the
/// physical body either way.
///
/// The paper evolves the vortices by eq. (45), the circle plane's velocity with the pole taken
/// out in the circle plane, and takes the nascent vortex's strength (44) and the boundary layer
/// from the circle plane's slip "for simplicity", expecting the corrections to be minor (the
/// remark after eq. 45); then the rivulet changes the flow only through the upper separation
/// rule. [`MapTreatment::Exact`] makes them:
///
/// ```text
/// conj(dz^_k/dT) = W~'(z_k) / f'(z_k) - (Gamma_k / 2 pi i) f''(z_k) / (2 f'(z_k)^2)   (Routh)
/// dz_k/dT = conj(...) / f'(z_k)                                       (circle-plane motion)
/// u_e = u_theta / |f'|,   ds = |f'| R dtheta                     (the physical surface's layer)
/// ```
///
/// with W~' the circle plane's complex velocity less the vortex's own pole (its image kept).
/// Then the vortices move with the physical fluid (force-free, so the impulse force is the body's
/// force), the flux 1/2 u_s |u_s| is the physical layer's, and Thwaites' march runs on the
/// physical arc length. For h_r = 0 (f = z) the two coincide.
#[derive(Debug, Clone, Copy, PartialEq, Eq, Serialize, Deserialize)]
pub enum MapTreatment {
    /// The circle plane, as the paper does (eq. 45 and the remark after it).
    CirclePlane,
    /// The vortices move in the physical plane (Routh's formula, and a turning rivulet leaves
    /// them where they are physically); the layer, the flux and the birth point as the paper.
    PhysicalConvection,
    /// The physical plane throughout: Routh's formula, the physical slip, arc length and birth
    /// offset.
    Exact,
}

impl MapTreatment {
    /// Whether the vortices move with the physical fluid.
    pub fn physical_convection(self) -> bool {
        matches!(self, Self::PhysicalConvection | Self::Exact)
    }
    /// Whether the boundary layer, the flux and the birth offset are the physical surface's.
    pub fn physical_layer(self) -> bool {
        self == Self::Exact
    }
}

/// What becomes of the vorticity the boundary layer discharges at a separation point, the flux
/// 1/2 u_s |u_s| of eq. (44).
///
/// In sub-critical wakes only part of the vorticity the separating layers carry is found in the
/// shed vortices; the rest is cancelled by the opposite-sign vorticity of the rear surface, which
/// the reversed flow under the near wake generates and the forming shear layer entrains, and by
/// diffusion. The model represents neither, so [`ShearLayer::Survival`] takes that loss as a
/// constant fraction of the flux, the form discrete-vortex methods have used for it (a
/// circulation-reduction factor on the flux); the cancelled circulation is reported in the
/// circulation budget. docs/vortex2d.md ("The shear-layer model") gives the study of the fraction.
#[derive(Debug, Clone, Copy, PartialEq, Serialize, Deserialize)]
pub enum ShearLayer {
    /// All of the flux is shed (the paper's model).
    Lossless,
    /// The fraction `survival` (0 < survival <= 1) of the flux is shed; the rest is cancelled.
    Survival {
        /// The surviving fraction of the flux.
        survival: f64,
    },
    /// All of the flux is shed, and the detached vortices (the cut sheets' loci and the
    /// coalesced vortices; never an attached sheet, never at birth) lose circulation at the
    /// rate 1 / `e_folding_time`, dGamma/dT = -Gamma / T_d: the cancellation of the near wake's
    /// vorticity by the opposite-sign vorticity the rear surface raises, where it happens. The
    /// circulation a vortex loses in a step leaves it through a branch cut to the wall point
    /// beneath it (radially in the circle plane, the cut its potential's principal branch
    /// already has), and every route to the loads counts it there (docs/vortex2d.md, "The
    /// shear-layer model").
    Decay {
        /// T_d, R/U.
        e_folding_time: f64,
    },
    /// All of the flux is shed, and the detached vortices' positive and negative circulation
    /// cancel each other in the fluid: each step removes the same amount,
    /// (1 - exp(-Delta T / T_c)) min(P, N), from the positive total P and from the negative
    /// total N (each vortex its share of its sign's total), so the wake's net circulation and
    /// the body's bound circulation do not change. The cancelled circulation leaves every
    /// vortex through a branch cut in the fluid to one point far downstream, where the cuts
    /// close, so the wall sees no cut (docs/vortex2d.md, "The shear-layer model").
    Cancellation {
        /// T_c, R/U.
        e_folding_time: f64,
    },
}

impl ShearLayer {
    /// The fraction of the flux shed.
    pub fn survival(&self) -> f64 {
        match *self {
            Self::Lossless => 1.0,
            Self::Survival { survival } => survival,
            Self::Decay { .. } | Self::Cancellation { .. } => 1.0,
        }
    }

    /// The factor exp(-Delta T / T) over a step of `time_step_factor` R/U of the detached
    /// vortices' decay or cancellation, if there is one.
    pub fn decay_factor(&self, time_step_factor: f64) -> Option<f64> {
        match *self {
            Self::Decay { e_folding_time } | Self::Cancellation { e_folding_time } => {
                Some((-time_step_factor / e_folding_time).exp())
            }
            _ => None,
        }
    }
}

/// Parameters of [`crate::VortexSimulation`]. Lengths are in units of the radius R, times in
/// units of R/|U| (U the reference speed given to [`crate::VortexSimulation::new`]).
#[derive(Debug, Clone, Copy, PartialEq, Serialize, Deserialize)]
#[non_exhaustive]
pub struct VortexParams {
    /// Delta T = factor R / |U_ref| (the paper: 0.2; the default: the converged 0.05).
    pub time_step_factor: f64,
    /// Points on the circle for the surface velocity, Thwaites' march and the load integrals.
    pub surface_points: usize,
    /// Distance of a nascent vortex off the surface, in R (the paper leaves it open).
    pub birth_offset: f64,
    /// Core radius delta of the desingularised kernel for convection, in R.
    pub core_radius: f64,
    /// The smoothing of the convection kernel: Krasny's blob (the default, as in every result of
    /// this project) or a Rankine core (exactly the point vortex beyond delta, which lets
    /// [`Summation::Auto`] use the fast multipole method above `kernel::FMM_CROSSOVER` vortices).
    pub core_model: CoreModel,
    /// Thwaites' separation criterion (-0.09).
    pub lambda_separation: f64,
    /// The rule for the upper separation point.
    pub upper_separation: UpperSeparation,
    /// Vortices farther than this from the centre, in R, are removed (bounded vortex count).
    pub far_field: f64,
    /// tau, R/U: attached-sheet vortices younger than this are left out of the separation search
    /// (module docs; 0: the original model).
    pub sheet_formation_time: f64,
    /// How far a nascent vortex moves in its birth step (module docs).
    pub newborn_step: NewbornStep,
    /// How much of the boundary layer's vorticity flux is shed ([`ShearLayer`]).
    pub shear_layer: ShearLayer,
    /// The speed whose flux is shed ([`ShedFlux`]).
    pub shed_flux: ShedFlux,
    /// How the rivulet's map enters the evolution ([`MapTreatment`]).
    pub map_treatment: MapTreatment,
    /// An attached sheet fed for this long (R/U; its vortex count times Delta T) is cut
    /// regardless of the crossing criterion (30 R/U: 150 vortices at Delta T = 0.2 R/U).
    pub max_sheet_duration: f64,
    /// An attached sheet younger than this (R/U) is not cut (1 R/U: 5 steps at 0.2 R/U).
    pub min_sheet_duration: f64,
    /// For the first `startup_duration` the relative wind is turned by this angle (radians),
    /// so that a symmetric start breaks symmetry deterministically.
    pub startup_angle: f64,
    /// See `startup_angle`, R/U (2 R/U: 10 steps at 0.2 R/U).
    pub startup_duration: f64,
    /// Shed nascent vortices (false: only convect the vortices present, for tests of the loads).
    pub shedding: bool,
    /// How the vortex-vortex velocities are summed (direct below `kernel::FMM_CROSSOVER` vortices,
    /// FMM above); `Summation::Direct(backend)` also puts the surface sums on that backend.
    pub summation: Summation,
}

impl Default for VortexParams {
    /// The converged configuration: both shedding rules, Delta T = 0.05 R/U.
    fn default() -> Self {
        Self {
            time_step_factor: 0.05,
            surface_points: 720,
            birth_offset: 0.1,
            core_radius: 0.05,
            core_model: CoreModel::Krasny,
            lambda_separation: -0.09,
            upper_separation: UpperSeparation::RivuletHeuristic {
                phi_star: 35f64.to_radians(),
            },
            far_field: 60.0,
            sheet_formation_time: 0.2,
            newborn_step: NewbornStep::Half,
            shear_layer: ShearLayer::Lossless,
            shed_flux: ShedFlux::WallSlip,
            map_treatment: MapTreatment::PhysicalConvection,
            max_sheet_duration: 30.0,
            min_sheet_duration: 1.0,
            startup_angle: 5f64.to_radians(),
            startup_duration: 2.0,
            shedding: true,
            summation: Summation::Auto,
        }
    }
}

impl VortexParams {
    /// The paper's Delta T = 0.2 R/U with the converged shedding rules (to measure how far the
    /// paper's step is from the converged answer).
    pub fn paper_step() -> Self {
        Self::default().with_time_step(0.2)
    }

    /// The model before the convergence work: Delta T = 0.2 R/U, separation on the full flow,
    /// newborns convected a whole step, the flow evolved in the circle plane. It does not converge in Delta T (docs/vortex2d.md).
    pub fn original() -> Self {
        Self {
            sheet_formation_time: 0.0,
            newborn_step: NewbornStep::Full,
            map_treatment: MapTreatment::CirclePlane,
            ..Self::paper_step()
        }
    }

    /// The defaults with Thwaites' method on both sides (the plain cylinder).
    pub fn plain_cylinder() -> Self {
        Self::default().with_plain_cylinder()
    }

    /// These parameters with Thwaites' method on both sides.
    #[must_use]
    pub fn with_plain_cylinder(self) -> Self {
        Self {
            upper_separation: UpperSeparation::Thwaites,
            ..self
        }
    }

    /// These parameters with Delta T = `factor` R/U.
    #[must_use]
    pub fn with_time_step(self, factor: f64) -> Self {
        Self {
            time_step_factor: factor,
            ..self
        }
    }

    /// A duration in R/U as a whole number of steps (rounded to the nearest).
    pub fn steps_for(&self, duration: f64) -> u64 {
        (duration / self.time_step_factor).round().max(0.0) as u64
    }

    /// The instruction set of the surface sums: the backend forced by `summation`, else `Auto`.
    pub fn surface_backend(&self) -> Backend {
        match self.summation {
            Summation::Direct(backend) => backend,
            _ => Backend::Auto,
        }
    }

    /// Check every field.
    ///
    /// # Errors
    /// [`VortexError::InvalidParameter`] naming the first bad field.
    pub fn validate(&self) -> Result<()> {
        positive("time_step_factor", self.time_step_factor)?;
        positive("birth_offset", self.birth_offset)?;
        positive("far_field", self.far_field)?;
        positive("max_sheet_duration", self.max_sheet_duration)?;
        for (name, value) in [
            ("core_radius", self.core_radius),
            ("sheet_formation_time", self.sheet_formation_time),
            ("min_sheet_duration", self.min_sheet_duration),
            ("startup_duration", self.startup_duration),
        ] {
            if !(value.is_finite() && value >= 0.0) {
                return Err(VortexError::InvalidParameter {
                    name,
                    value,
                    requirement: "finite and >= 0",
                });
            }
        }
        if self.surface_points < 16 {
            return Err(VortexError::InvalidParameter {
                name: "surface_points",
                value: self.surface_points as f64,
                requirement: ">= 16",
            });
        }
        if !(self.lambda_separation.is_finite() && self.lambda_separation < 0.0) {
            return Err(VortexError::InvalidParameter {
                name: "lambda_separation",
                value: self.lambda_separation,
                requirement: "finite and < 0",
            });
        }
        if !self.startup_angle.is_finite() {
            return Err(VortexError::InvalidParameter {
                name: "startup_angle",
                value: self.startup_angle,
                requirement: "finite",
            });
        }
        if let UpperSeparation::RivuletHeuristic { phi_star } = self.upper_separation
            && !phi_star.is_finite()
        {
            return Err(VortexError::InvalidParameter {
                name: "phi_star",
                value: phi_star,
                requirement: "finite",
            });
        }
        if let ShearLayer::Survival { survival } = self.shear_layer
            && !(survival.is_finite() && survival > 0.0 && survival <= 1.0)
        {
            return Err(VortexError::InvalidParameter {
                name: "shear_layer survival",
                value: survival,
                requirement: "finite, > 0 and <= 1",
            });
        }
        if let ShearLayer::Decay { e_folding_time } | ShearLayer::Cancellation { e_folding_time } =
            self.shear_layer
            && !(e_folding_time.is_finite() && e_folding_time > 0.0)
        {
            return Err(VortexError::InvalidParameter {
                name: "shear_layer e_folding_time",
                value: e_folding_time,
                requirement: "finite and > 0",
            });
        }
        if let Summation::Fmm(fmm) = self.summation {
            fmm.validate()?;
        }
        Ok(())
    }
}

/// The flow a body sits in: the air density and the free-stream speed (which also sets the time
/// step Delta T = `time_step_factor` R / `speed`).
#[derive(Debug, Clone, Copy, PartialEq, Serialize, Deserialize)]
pub struct Flow {
    /// Air density rho, kg/m^3.
    pub density: f64,
    /// Free-stream (reference) speed U, m/s.
    pub speed: f64,
}

impl Flow {
    /// Air of `density` kg/m^3 moving at `speed` m/s.
    pub fn new(density: f64, speed: f64) -> Self {
        Self { density, speed }
    }
}

setters!(VortexParams {
    surface_points: usize => with_surface_points,
    birth_offset: f64 => with_birth_offset,
    core_radius: f64 => with_core_radius,
    core_model: CoreModel => with_core_model,
    lambda_separation: f64 => with_lambda_separation,
    upper_separation: UpperSeparation => with_upper_separation,
    far_field: f64 => with_far_field,
    sheet_formation_time: f64 => with_sheet_formation_time,
    newborn_step: NewbornStep => with_newborn_step,
    shear_layer: ShearLayer => with_shear_layer,
    shed_flux: ShedFlux => with_shed_flux,
    map_treatment: MapTreatment => with_map_treatment,
    max_sheet_duration: f64 => with_max_sheet_duration,
    min_sheet_duration: f64 => with_min_sheet_duration,
    startup_angle: f64 => with_startup_angle,
    startup_duration: f64 => with_startup_duration,
    shedding: bool => with_shedding,
    summation: Summation => with_summation,
});
