//! One time step of the discrete-vortex model, separate from any driver loop.
//!
//! A step from T to T + Delta T:
//!
//! 1. the separation points from the instantaneous surface flow ([`crate::separation`]), on the
//!    flow without the attached-sheet vortices younger than `sheet_formation_time` (the forming
//!    shear layer, see [`crate::params`]; if that search fails, on the full flow);
//! 2. a nascent vortex at each, `birth_offset` R off the surface (on |z| = R it would cancel its
//!    own image; off the physical surface with [`crate::MapTreatment::Exact`]), with strength Gamma = 1/2 u_theta |u_theta| Delta T (eq. 44: the vorticity flux
//!    of the boundary layer, its sign that of the slip velocity u_theta: positive from the lower
//!    side for wind along +x; u_theta of the full flow or of the boundary layer's outer flow,
//!    [`crate::params::ShedFlux`]), times the surviving fraction of
//!    [`crate::params::ShearLayer`] (1 in the paper's model);
//! 3. every vortex convected by eq. (45) (the velocity without its self term, its own image
//!    included, desingularised kernel of core `core_radius` R), or by Routh's formula with the
//!    pole taken out in the physical plane ([`crate::MapTreatment`], `motion.rs`), with Heun's method (explicit
//!    trapezoidal rule, second order), a nascent vortex for Delta T / 2 with
//!    [`crate::params::NewbornStep::Half`] (both stages use every vortex's predicted position);
//!    then the detached vortices' decay or cancellation over the step, if
//!    [`crate::params::ShearLayer`] has one (`sheets.rs`);
//! 4. the loads of [`crate::loads`] over the step, each birth counted from its separation point
//!    (the impulse force less the cut force of the nascent vortices, the torque's births from
//!    z_s), so that they are the loads of the surface pressure;
//! 5. events: vortices inside the body (|z| < R) are removed with their images and their
//!    circulation recorded as absorbed; vortices beyond `far_field` R are removed but their
//!    images, which have reached the centre, are kept as one vortex at the origin (so the body
//!    keeps its bound circulation); attached sheets are cut and the detached locus coalesced
//!    (Fig. 16: a side's sheet is cut when the opposite shear layer has been drawn across the
//!    wake, Gerrard's mechanism; the detached locus becomes one vortex at its circulation
//!    centroid, and the impulse jump this makes is reported).
//!
//! Kelvin's theorem holds by construction: every vortex has its image of opposite strength. The
//! diagnostics of [`crate::output`] are recorded at every step without changing the dynamics.

mod births;
mod motion;
mod sheets;

pub use births::Birth;

use num_complex::Complex64;
use serde::{Deserialize, Serialize};

use crate::error::{Result, VortexError, positive};
use crate::kernel::VortexSet;
use crate::loads::{ContourIntegrals, impulse, impulse_of};
use crate::map::{RivuletAngle, RivuletMap};
use crate::output::{CirculationBudget, StepBudget, StepLoads, StepOutput};
use crate::params::{Flow, NewbornStep, ShedFlux, VortexParams};
use crate::separation::{Separation, separation_points};
use crate::surface::{Quadrature, SurfaceFlow};

/// The side of the body a vortex was shed from.
#[derive(Debug, Clone, Copy, PartialEq, Eq, Serialize, Deserialize)]
pub enum Side {
    /// The upper separation point zeta_-.
    Upper,
    /// The lower separation point zeta_+.
    Lower,
}

impl Side {
    fn index(self) -> usize {
        match self {
            Self::Upper => 0,
            Self::Lower => 1,
        }
    }
}

/// The role of a vortex in the wake structure of Fig. 16.
#[derive(Debug, Clone, Copy, PartialEq, Eq, Serialize, Deserialize)]
pub enum VortexKind {
    /// Part of the attached sheet of a side.
    Sheet {
        /// The side.
        side: Side,
        /// The sheet's number on that side.
        generation: u32,
    },
    /// Part of the detached locus.
    Detached,
    /// A coalesced vortex.
    Coalesced,
}

/// A point vortex in the circle plane.
#[derive(Debug, Clone, Copy, PartialEq, Serialize, Deserialize)]
pub struct Vortex {
    /// Position z, m.
    pub position: Complex64,
    /// Circulation Gamma, m^2/s, counter-clockwise positive.
    pub circulation: f64,
    /// Its role.
    pub kind: VortexKind,
    /// The step it was born in.
    pub born: u64,
}

/// The discrete-vortex flow round a fixed or translating cylinder with a rivulet.
#[derive(Debug, Clone)]
pub struct VortexSimulation {
    params: VortexParams,
    map: RivuletMap,
    density: f64,
    time_step: f64,
    quadrature: Quadrature,
    vortices: Vec<Vortex>,
    step: u64,
    time: f64,
    generation: [u32; 2],
    sheet_start: [u64; 2],
    counts: StepCounts,
    budget: CirculationBudget,
    central: f64,
    velocity_scratch: Vec<Complex64>,
    /// The contour integrals at the end of the last step and its wind, when no event changed
    /// the vortices after them: the next step's start-of-step integrals.
    end_integrals: Option<(Complex64, ContourIntegrals)>,
    /// The vortices born in the last step.
    births: Vec<Birth>,
    /// The circulation the detached vortices lost in the last step (`ShearLayer::Decay`).
    decays: Vec<Birth>,
}

/// The durations of [`VortexParams`] as step and vortex counts at this Delta T.
#[derive(Debug, Clone, Copy)]
struct StepCounts {
    startup_steps: u64,
    min_sheet_steps: u64,
    max_sheet_vortices: u64,
    formation_steps: u64,
}

impl VortexSimulation {
    /// A flow with no vortices round the body `map` in `flow` (its density, and its speed as
    /// the reference for Delta T = `time_step_factor` R / U).
    ///
    /// # Errors
    /// [`VortexError::InvalidParameter`] for bad parameters.
    pub fn new(params: VortexParams, map: RivuletMap, flow: Flow) -> Result<Self> {
        params.validate()?;
        let density = positive("air density", flow.density)?;
        let reference_speed = positive("reference speed", flow.speed)?;
        let time_step = params.time_step_factor * map.radius() / reference_speed;
        Ok(Self {
            params,
            quadrature: Quadrature::new(map.radius(), params.surface_points),
            map,
            density,
            time_step,
            vortices: Vec::new(),
            step: 0,
            time: 0.0,
            generation: [0; 2],
            sheet_start: [0; 2],
            counts: StepCounts {
                startup_steps: params.steps_for(params.startup_duration),
                min_sheet_steps: params.steps_for(params.min_sheet_duration),
                max_sheet_vortices: params.steps_for(params.max_sheet_duration).max(1),
                formation_steps: params.steps_for(params.sheet_formation_time),
            },
            budget: CirculationBudget::default(),
            central: 0.0,
            velocity_scratch: Vec::new(),
            end_integrals: None,
            births: Vec::new(),
            decays: Vec::new(),
        })
    }

    /// Delta T, s.
    pub fn time_step(&self) -> f64 {
        self.time_step
    }
    /// The time T at the start of the next step, s.
    pub fn time(&self) -> f64 {
        self.time
    }
    /// The body.
    pub fn map(&self) -> &RivuletMap {
        &self.map
    }
    /// The parameters.
    pub fn params(&self) -> &VortexParams {
        &self.params
    }
    /// The vortices alive.
    pub fn vortices(&self) -> &[Vortex] {
        &self.vortices
    }
    /// The vortices born in the last step, where they were born (they have moved since).
    pub fn last_births(&self) -> &[Birth] {
        &self.births
    }
    /// The circulation the detached vortices lost in the last step
    /// ([`crate::ShearLayer::Decay`]), each as a birth of the (negative) change at the vortex's
    /// end-of-step position fed from the wall point beneath it: the potential that appeared in
    /// the step, which the surface pressure and the loads count like a birth's.
    pub fn last_decays(&self) -> &[Birth] {
        &self.decays
    }

    /// The vortices alive as a [`VortexSet`] with their images and the centre's circulation.
    pub fn vortex_set(&self) -> VortexSet {
        self.set_of(self.vortices.iter())
    }

    /// Steps taken so far (a vortex shed in the last step has `born` = this minus 1).
    pub fn steps_taken(&self) -> u64 {
        self.step
    }

    /// The flow speed |dw/dz^| = |V(z)| / |f'(z)| on the body at the circle-plane points
    /// z = R e^{i theta} for each `theta` of `circle_angles` (counter-clockwise from +x), for the
    /// relative wind `incident`, with the vortices alive now (singular kernel, as every surface
    /// quantity of the model), written to `out`, m/s.
    pub fn surface_speeds(&self, incident: Complex64, circle_angles: &[f64], out: &mut Vec<f64>) {
        let set = self.set_of(self.vortices.iter());
        let flow = SurfaceFlow {
            radius: self.map.radius(),
            incident,
            vortices: &set,
        };
        out.clear();
        out.extend(circle_angles.iter().map(|&theta| {
            let z = Complex64::from_polar(self.map.radius(), theta);
            flow.conj_velocity(z).norm() / self.map.df(z).norm()
        }));
    }
    /// Where the circulation shed so far went ([`CirculationBudget::residual`] closes it).
    pub fn circulation_budget(&self) -> CirculationBudget {
        CirculationBudget {
            in_wake: self.vortices.iter().map(|v| v.circulation).sum(),
            far_field: -self.central,
            ..self.budget
        }
    }

    /// Add free vortices (for tests and initial conditions); they belong to no sheet.
    pub fn add_vortices(&mut self, vortices: impl IntoIterator<Item = (Complex64, f64)>) {
        self.end_integrals = None;
        for (position, circulation) in vortices {
            self.vortices.push(Vortex {
                position,
                circulation,
                kind: VortexKind::Coalesced,
                born: self.step,
            });
        }
    }

    fn set_of<'a>(&self, vortices: impl Iterator<Item = &'a Vortex> + Clone) -> VortexSet {
        let mut set = VortexSet::new(
            vortices.clone().map(|v| v.position).collect(),
            vortices.map(|v| v.circulation).collect(),
            self.map.radius(),
        );
        set.central = self.central;
        set.backend = self.params.surface_backend();
        set
    }

    /// Whether `v` belongs to the forming shear layer left out of the separation search.
    fn is_forming_sheet(&self, v: &Vortex) -> bool {
        matches!(v.kind, VortexKind::Sheet { .. })
            && v.born + self.counts.formation_steps >= self.step
    }

    /// The separation points: on the flow of the `outer` vortices (without the forming sheet,
    /// [`Self::outer_set`]), or on `full` if there is none or that search fails (the second value
    /// says so).
    fn find_separation(
        &self,
        full: &SurfaceFlow<'_>,
        outer: Option<&VortexSet>,
        rivulet: f64,
    ) -> Result<(Separation, bool)> {
        let p = &self.params;
        let body = p.map_treatment.physical_layer().then_some(&self.map);
        let search = |flow: &SurfaceFlow<'_>| {
            separation_points(
                flow,
                body,
                p.upper_separation,
                rivulet,
                p.surface_points,
                p.lambda_separation,
                self.time,
            )
        };
        if let Some(outer) = outer {
            let flow = SurfaceFlow {
                vortices: outer,
                ..*full
            };
            if let Ok(found) = search(&flow) {
                return Ok((found, false));
            }
            return search(full).map(|found| (found, true));
        }
        search(full).map(|found| (found, false))
    }

    /// The vortices without the forming sheet, if there is one: the outer flow of the boundary
    /// layer (see [`crate::params`], `sheet_formation_time`).
    fn outer_set(&self) -> Option<VortexSet> {
        let forming = self.counts.formation_steps > 0
            && self.vortices.iter().any(|v| self.is_forming_sheet(v));
        forming.then(|| self.set_of(self.vortices.iter().filter(|v| !self.is_forming_sheet(v))))
    }

    /// The boundary layer's outer flow now, for the relative wind `incident`: the vortex set the
    /// next step's separation search would use (without the forming sheet, or all vortices if
    /// there is none or that search fails) and the separation points found on it.
    ///
    /// # Errors
    /// The separation errors.
    pub fn boundary_layer_flow(&self, incident: Complex64) -> Result<(VortexSet, Separation)> {
        let all = self.set_of(self.vortices.iter());
        let full = SurfaceFlow {
            radius: self.map.radius(),
            incident,
            vortices: &all,
        };
        let rivulet = RivuletAngle(self.map.rivulet_angle()).relative_to(incident);
        let outer = self.outer_set();
        let (separation, fell_back) = self.find_separation(&full, outer.as_ref(), rivulet)?;
        let set = match outer {
            Some(outer) if !fell_back => outer,
            _ => all,
        };
        Ok((set, separation))
    }

    /// The circulation kept at the centre for vortices removed in the far field, m^2/s.
    pub fn central_circulation(&self) -> f64 {
        self.central
    }

    /// Advance the flow by one step with relative wind `incident` (m/s, complex u + i v).
    ///
    /// # Errors
    /// The separation errors, or [`VortexError::NonFinite`] if the state blows up.
    pub fn step(&mut self, incident: Complex64) -> Result<StepOutput> {
        let wind = if self.step < self.counts.startup_steps {
            incident * Complex64::from_polar(1.0, self.params.startup_angle)
        } else {
            incident
        };
        let dt = self.time_step;
        let radius = self.map.radius();
        // 1. the flow at the start of the step
        let start = self.set_of(self.vortices.iter());
        let flow = SurfaceFlow {
            radius,
            incident: wind,
            vortices: &start,
        };
        let rivulet = RivuletAngle(self.map.rivulet_angle()).relative_to(wind);
        let outer = self.params.shedding.then(|| self.outer_set()).flatten();
        let (separation, separation_fallback) = if self.params.shedding {
            self.find_separation(&flow, outer.as_ref(), rivulet)?
        } else {
            (Separation::default(), false)
        };
        // the flow whose slip is shed (ShedFlux): the full flow, or the one separation was found on
        let edge_flow = match (&outer, self.params.shed_flux) {
            (Some(outer), ShedFlux::BoundaryLayerEdge) if !separation_fallback => SurfaceFlow {
                vortices: outer,
                ..flow
            },
            _ => flow,
        };
        let at_start = match self.end_integrals.take() {
            Some((w, integrals)) if w == wind => integrals,
            _ => self.integrals_of(&flow),
        };
        let kelvin_residual =
            at_start.bound_circulation + start.circulations().iter().sum::<f64>() - self.central;
        let impulse_start = impulse(&start);
        // 2. nascent vortices
        let old = self.vortices.len();
        let (mut shed, mut slip, mut cancelled) = ([0.0; 2], [0.0; 2], [0.0; 2]);
        let survival = self.params.shear_layer.survival();
        let sites = [
            (Side::Upper, separation.upper),
            (Side::Lower, separation.lower),
        ];
        self.births.clear();
        for (side, theta) in sites.into_iter().filter(|_| self.params.shedding) {
            let separation_point = Complex64::from_polar(radius, theta);
            // the physical slip on a mapped body (MapTreatment::Exact), else the circle plane's
            let metric = if self.params.map_treatment.physical_layer() {
                self.map.df(separation_point).norm()
            } else {
                1.0
            };
            let u = edge_flow.slip_velocity(theta) / metric;
            let flux = 0.5 * u * u.abs() * dt;
            let circulation = survival * flux;
            cancelled[side.index()] = flux - circulation;
            self.budget.cancelled += flux - circulation;
            shed[side.index()] = circulation;
            slip[side.index()] = u;
            self.budget.shed += circulation;
            let point = self.birth_point(separation_point, theta);
            self.births.push(Birth {
                point,
                separation_point,
                circulation,
            });
            self.vortices.push(Vortex {
                position: point,
                circulation,
                kind: VortexKind::Sheet {
                    side,
                    generation: self.generation[side.index()],
                },
                born: self.step,
            });
        }
        let births = births::birth_loads(&self.map, &self.births);
        // 3. Heun's method; a newborn moves half a step with NewbornStep::Half
        let newborn_dt = match self.params.newborn_step {
            NewbornStep::Full => dt,
            NewbornStep::Half => 0.5 * dt,
        };
        let step_of = |k: usize| if k >= old { newborn_dt } else { dt };
        let z0: Vec<Complex64> = self.vortices.iter().map(|v| v.position).collect();
        let mut k1 = Vec::new();
        self.vortex_velocities(&z0, wind, &mut k1);
        let predicted: Vec<Complex64> = z0
            .iter()
            .zip(&k1)
            .enumerate()
            .map(|(k, (z, v))| z + v * step_of(k))
            .collect();
        let mut k2 = Vec::new();
        self.vortex_velocities(&predicted, wind, &mut k2);
        for (k, (v, ((z, a), b))) in self
            .vortices
            .iter_mut()
            .zip(z0.iter().zip(&k1).zip(&k2))
            .enumerate()
        {
            v.position = z + (a + b) * (0.5 * step_of(k));
        }
        if self
            .vortices
            .iter()
            .any(|v| !v.position.re.is_finite() || !v.position.im.is_finite())
        {
            return Err(VortexError::NonFinite { step: self.step });
        }
        // the detached vortices' decay over the step (ShearLayer::Decay), at their end positions
        let sink = wind * (self.params.far_field * radius / wind.norm().max(f64::MIN_POSITIVE));
        let decayed = self.decay_detached(sink);
        let decays = births::birth_loads(&self.map, &self.decays);
        // 4. loads over the step; the d/dT terms over the vortices present during it, the
        //    newborns from their separation points and a vortex that ends the step inside the
        //    body at the wall point it crossed (births and removals themselves excluded: a pole
        //    crossing the contour would make the contour integrals jump by its residue)
        let end = self.set_of(self.vortices.iter());
        let inside = self.vortices.iter().any(|v| v.position.norm() < radius);
        let at_end = if inside {
            let outside = self.set_of(self.vortices.iter().filter(|v| v.position.norm() >= radius));
            let mut at = self.integrals_of(&SurfaceFlow {
                radius,
                incident: wind,
                vortices: &outside,
            });
            for v in self.vortices.iter().filter(|v| v.position.norm() < radius) {
                let wall = v.position * (radius / v.position.norm().max(f64::MIN_POSITIVE));
                births::add_wall_limit(&mut at, &self.map, wall, v.circulation);
            }
            at
        } else {
            self.integrals_of(&SurfaceFlow {
                radius,
                incident: wind,
                vortices: &end,
            })
        };
        let rho = self.density;
        // The vortices removed far away would go on carrying their impulse downstream at the
        // relative wind: the Kutta-Joukowski force of the circulation kept at the centre.
        let far_wake = -Complex64::i() * rho * self.central * wind;
        // (summed in two parts, survivors then newborns, as it always was: same rounding)
        let impulse_end = impulse_of(&end, 0..old) + impulse_of(&end, old..end.positions().len());
        let cut_force = Complex64::i() * rho * (births.cut_moment + decays.cut_moment) / dt;
        let impulse_force =
            Complex64::i() * rho * (impulse_end - impulse_start) / dt + far_wake - cut_force;
        let m1 = 0.5 * rho * (at_start.m1 + at_end.m1);
        let m2 = rho
            * (at_end.m2_potential
                - at_start.m2_potential
                - births.at_separation.m2_potential
                - decays.at_separation.m2_potential)
            / dt;
        let contour_conj = 0.5 * rho * (at_start.blasius + at_end.blasius)
            - rho
                * (at_end.force_potential
                    - at_start.force_potential
                    - births.at_separation.force_potential
                    - decays.at_separation.force_potential)
                / dt;
        let loads = StepLoads {
            force: contour_conj.conj(),
            impulse_force,
            birth_force: Complex64::i() * rho * births.impulse / dt,
            cut_force,
            torque: -m1 + m2,
            m1,
            m2,
        };
        // 5. events
        let far = self.params.far_field * radius;
        let (mut removed_inside, mut removed_far) = (0, 0);
        let mut budget = StepBudget {
            shed,
            cancelled,
            decayed,
            ..StepBudget::default()
        };
        self.budget.decayed += decayed;
        self.vortices.retain(|v| {
            let r = v.position.norm();
            if r < radius {
                removed_inside += 1;
                budget.absorbed += v.circulation;
                budget.absorbed_absolute += v.circulation.abs();
                false
            } else if r > far {
                removed_far += 1;
                budget.far_field += v.circulation;
                budget.far_field_absolute += v.circulation.abs();
                false
            } else {
                true
            }
        });
        self.budget.absorbed += budget.absorbed;
        self.central -= budget.far_field;
        let cuts = self.cut_sheets(wind);
        if removed_inside + removed_far + cuts.cuts == 0 {
            self.end_integrals = Some((wind, at_end));
        }
        budget.lost_at_cuts = cuts.lost;
        budget.merged_absolute = cuts.merged_absolute;
        self.budget.lost_at_cuts += cuts.lost;
        self.step += 1;
        let time = self.time + 0.5 * dt;
        self.time += dt;
        Ok(StepOutput {
            time,
            incident: wind,
            loads,
            separation,
            separation_fallback,
            slip,
            shed,
            budget,
            cut_impulse_jump: cuts.impulse_jump,
            vortex_count: self.vortices.len(),
            removed_inside,
            removed_far,
            cuts: cuts.cuts,
            kelvin_residual,
        })
    }
}
