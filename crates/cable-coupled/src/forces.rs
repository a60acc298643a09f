//! Aerodynamic force models: the interface the integrator calls, and three implementations.
//!
//! * [`NoWind`]: zero loads (structural checks);
//! * [`QuasiSteady`]: eqs. (15), (17)-(19), (28) exactly, with the coefficients of `aero-data` at
//!   alpha^ = phi - beta and the relative wind at the characteristic point C (the paper's first
//!   approach, not linearised); evaluated at every stage of the integrator;
//! * [`VortexForces`]: the flow of `vortex2d` advanced with the cable: relative inflow
//!   U - (X' + i Y'), the map turned to the instantaneous rivulet angle, the impulse force and the
//!   torque -M_1 + M_2 fed back (Figs 24-25).
//!
//! A user's model (for instance a measured-data model with memory) implements [`ForceModel`]
//! and plugs into [`crate::step`] unchanged.

use aero_data::AeroCoefficients;
use cable_linear::CableParams;
use cable_linear::quasi_steady::quasi_steady_loads;
use num_complex::Complex64;
use vortex2d::{StepOutput, VortexSimulation};

use crate::error::Result;
use crate::model::{AeroLoads, CableState};

/// How a force model is coupled in time.
#[derive(Debug, Clone, Copy, PartialEq, Eq)]
pub enum Coupling {
    /// Loads are a function of the instantaneous state: evaluated at every integrator stage.
    Instantaneous,
    /// Loads come from a model with its own state (a flow), advanced once per step from the state
    /// at the start of the step and held over the step.
    Staggered,
}

/// An aerodynamic force model.
pub trait ForceModel {
    /// How the integrator must couple it.
    fn coupling(&self) -> Coupling;

    /// The loads on the section in `state` at `time` (s). For [`Coupling::Staggered`] models,
    /// the loads of the last [`ForceModel::advance`].
    ///
    /// # Errors
    /// Whatever the model cannot evaluate (a coefficient outside its data, a flow failure).
    fn loads(&mut self, time: f64, state: &CableState) -> Result<AeroLoads>;

    /// The time step (s) the model's own state advances by, if it has one (a flow): the
    /// structure must then step with it, and [`crate::run`] refuses any other step.
    fn own_time_step(&self) -> Option<f64> {
        None
    }

    /// Advance the model's own state over [time, time + dt] from `state` (staggered models only).
    ///
    /// # Errors
    /// Whatever the model cannot evaluate.
    fn advance(&mut self, _time: f64, _dt: f64, _state: &CableState) -> Result<()> {
        Ok(())
    }
}

/// No aerodynamic loads.
#[derive(Debug, Clone, Copy, Default)]
pub struct NoWind;

impl ForceModel for NoWind {
    fn coupling(&self) -> Coupling {
        Coupling::Instantaneous
    }
    fn loads(&mut self, _time: f64, _state: &CableState) -> Result<AeroLoads> {
        Ok(AeroLoads::default())
    }
}

/// The quasi-steady model of Section 2, without linearisation.
pub struct QuasiSteady<'a> {
    /// The cable (diameter, air density).
    pub params: CableParams,
    /// C_l, C_d, C_m over alpha.
    pub coefficients: &'a dyn AeroCoefficients,
    /// U, m/s.
    pub wind_speed: f64,
    /// R_c, m.
    pub characteristic_radius: f64,
}

impl ForceModel for QuasiSteady<'_> {
    fn coupling(&self) -> Coupling {
        Coupling::Instantaneous
    }
    fn loads(&mut self, _time: f64, state: &CableState) -> Result<AeroLoads> {
        let l = quasi_steady_loads(
            &self.params,
            self.coefficients,
            self.wind_speed,
            self.characteristic_radius,
            state.phi,
            [state.x_rate, state.y_rate, state.phi_rate],
        )?;
        Ok(AeroLoads {
            force_x: l.force_x,
            force_y: l.force_y,
            moment: l.moment,
        })
    }
}

/// The vortex method driving the cable.
#[derive(Debug, Clone)]
pub struct VortexForces {
    /// The flow.
    pub simulation: VortexSimulation,
    /// U, m/s, along +x.
    pub wind_speed: f64,
    last: AeroLoads,
    /// Every flow step's output, when asked for ([`Self::logging`]).
    log: Option<Vec<StepOutput>>,
}

impl VortexForces {
    /// Drive the cable with `simulation` in a wind `wind_speed` along +x.
    pub fn new(simulation: VortexSimulation, wind_speed: f64) -> Self {
        Self {
            simulation,
            wind_speed,
            last: AeroLoads::default(),
            log: None,
        }
    }

    /// These forces keeping every flow step's output (its events: removals, cuts, the
    /// separation points), for tracing a load's spike to its cause.
    #[must_use]
    pub fn logging(mut self) -> Self {
        self.log = Some(Vec::new());
        self
    }

    /// The flow steps' outputs kept so far (none without [`Self::logging`]), emptied.
    pub fn take_log(&mut self) -> Vec<StepOutput> {
        self.log.as_mut().map(std::mem::take).unwrap_or_default()
    }

    /// The flow's time step, s: the coupled run uses it for the structure too.
    pub fn time_step(&self) -> f64 {
        self.simulation.time_step()
    }
}

impl ForceModel for VortexForces {
    fn coupling(&self) -> Coupling {
        Coupling::Staggered
    }
    fn own_time_step(&self) -> Option<f64> {
        Some(self.time_step())
    }
    fn loads(&mut self, _time: f64, _state: &CableState) -> Result<AeroLoads> {
        Ok(self.last)
    }
    fn advance(&mut self, _time: f64, _dt: f64, state: &CableState) -> Result<()> {
        self.simulation.set_rivulet_angle(state.phi)?;
        let relative = Complex64::new(self.wind_speed - state.x_rate, -state.y_rate);
        let out = self.simulation.step(relative)?;
        self.last = AeroLoads {
            force_x: out.loads.force.re,
            force_y: out.loads.force.im,
            moment: out.loads.torque,
        };
        if let Some(log) = &mut self.log {
            log.push(out);
        }
        Ok(())
    }
}
