//! The time-averaged surface pressure of a fixed body, C_p(phi), and its laminar wall shear,
//! with their 95 % intervals, and the force the pressure integrates to.
//!
//! On the body the flow is potential (the vortices are off the wall), so the unsteady Bernoulli
//! equation holds at each surface point,
//!
//!   C_p = (p - p_inf) / (1/2 rho U^2) = 1 - |u|^2 / U^2 - (2 / U^2) d(phi_v)/dt,
//!
//! u the flow velocity on the body (|V(z)| / |f'(z)| at the circle-plane point z) and phi_v the
//! velocity potential there. Each vortex and its image add
//! phi_j = (Gamma_j / 2 pi) [arg(z - z_j) - arg(z - z_j*)], z_j* = R^2 / conj(z_j), so at a fixed
//! surface point
//!
//!   d(phi_v)/dt = sum_j (Gamma_j / 2 pi) Im[ dz_j*/dt / (z - z_j*) - (dz_j/dt) / (z - z_j) ],
//!   dz_j*/dt = -R^2 conj(dz_j/dt) / conj(z_j)^2,
//!
//! with dz_j/dt the velocity that convects vortex j (eq. 45), plus the potential of the vortices
//! shed in the last step, at their birth points z_b, divided by the step (their potential appears
//! with them: the principal branch of arg((z - z_b)/(z - z_b*)) puts the cut between a newborn and
//! its image across the wall at its separation point, as continuity in time requires; their move
//! since their birth is in the first term). Merges and far-field removals are
//! left out: a merge keeps the merged vortices' circulation and first moment, and a vortex removed
//! far downstream would, had it stayed, have gone on adding almost nothing (arg(z - z_j) no longer
//! changes there); the centre's circulation does not move. This unsteady term is what makes the base pressure: the vortices
//! carried away from the wall by the shear layers raise the potential of the base region against
//! the front at the rate of the shed circulation, and without it the mean base pressure of the
//! plain cylinder would read C_p = +0.93 (the dead water's low speed) where the pressure of the same
//! run integrates to the impulse drag only with it (`tests/pressure.rs`).
//!
//! phi is the rivulet angle's convention: from the windward stagnation direction of the circle
//! plane, clockwise (the upper side first), so the sample point is z = R e^{i (pi - phi)} in the
//! circle plane and f(z) on the body. The force of a pressure on the body (counter-clockwise
//! contour, outward normal n = -i dz^/ds) is F = i closed-integral p dz^; with z^ = f(z),
//! z = R e^{i theta}, the constant part integrates to zero and
//!
//!   C_F = (F_x + i F_y) / (1/2 rho U^2 D) = -(1/D) closed-integral C_p f'(z) z dtheta,
//!
//! by the trapezoidal rule on the sample points (spectrally accurate for a smooth C_p). For the
//! circle without vortices, C_p = 1 - 4 sin^2(phi) and C_F = 0 (d'Alembert).
//!
//! **Wall shear.** At each sampled step, Thwaites' profile ([`crate::boundary_layer`]) is marched
//! from the front stagnation point along both sides on the boundary layer's outer flow (the flow
//! the model's separation search uses: without the forming sheet), up to that step's separation
//! points; the wall shear is zero beyond them (the separated region's reversed, much weaker shear
//! is not modelled). It is reported as c_f sqrt(Re_D) (independent of the Reynolds number, see
//! [`crate::boundary_layer::wall_shear`] for pascals), signed towards increasing phi: positive on
//! the upper side, where the flow runs from the front over the top, negative on the lower. Like
//! the model's separation search, the layer is marched in the circle plane (exact for the plain
//! cylinder; on a rivulet body it neglects the map's stretching |f'|).

use std::f64::consts::TAU;

use num_complex::Complex64;
use serde::{Deserialize, Serialize};

use crate::driver::{Averaging, FixedBodyRun, fixed_body_sampled};
use crate::error::{Result, VortexError};
use crate::map::RivuletMap;
use crate::params::{Flow, VortexParams};
use crate::simulation::VortexSimulation;
use crate::statistics::{MeanEstimate, mean_estimate};

/// The polar angle on the body of `map` of each sample angle `angles` (rad, the rivulet-angle
/// convention of the circle plane: the point R e^{i (pi - phi)}), in the same convention and in
/// [0, 2 pi): where the sample point f(z) lies on the physical body, seen from its centre.
pub fn surface_angles(map: &RivuletMap, angles: &[f64]) -> Vec<f64> {
    angles
        .iter()
        .map(|&a| {
            let z = Complex64::from_polar(map.radius(), std::f64::consts::PI - a);
            (std::f64::consts::PI - map.f(z).arg()).rem_euclid(TAU)
        })
        .collect()
}

/// The mean surface pressure of a run.
#[derive(Debug, Clone, PartialEq, Serialize, Deserialize)]
pub struct SurfacePressure {
    /// Sample angles phi_k = 2 pi k / N, rad (rivulet-angle convention, see the module docs).
    pub angles: Vec<f64>,
    /// Mean C_p at each angle, with its 95 % interval (batch means).
    pub pressure: Vec<MeanEstimate>,
    /// Mean drag coefficient of the pressure (along the wind).
    pub pressure_drag: MeanEstimate,
    /// Mean lift coefficient of the pressure (k x wind).
    pub pressure_lift: MeanEstimate,
    /// Mean of (pressure drag - the library's drag, [`crate::loads`]) per step.
    pub drag_difference: MeanEstimate,
    /// Mean torque coefficient of the pressure about the centre, counter-clockwise, on
    /// 1/2 rho U^2 D^2.
    pub pressure_torque: MeanEstimate,
    /// Mean of (pressure C_m - the library's C_m, [`crate::loads`]) per step.
    pub torque_difference: MeanEstimate,
    /// Mean drag coefficient of the forces on the vortices ([`PressureSampler::vortex_force`]).
    pub vortex_drag: MeanEstimate,
    /// Mean wall shear c_f sqrt(Re_D) at each angle, towards increasing phi (module docs), with
    /// its 95 % interval.
    pub wall_shear: Vec<MeanEstimate>,
    /// Sampled steps at which the wall shear could not be computed (no separation point found
    /// on the outer flow): left out of its means.
    pub wall_shear_failures: usize,
}

impl SurfacePressure {
    /// The mean C_p at the sample angle nearest the base (phi = 180 degrees).
    pub fn base(&self) -> MeanEstimate {
        self.pressure[self.angles.len() / 2]
    }

    /// The mean C_p on the upper side, from the front (phi = 0) to the base (phi = pi): (phi,
    /// rad; C_p with its interval).
    pub fn upper_side(&self) -> impl Iterator<Item = (f64, MeanEstimate)> + '_ {
        let n = self.angles.len();
        self.angles
            .iter()
            .copied()
            .zip(self.pressure.iter().copied())
            .take(n / 2 + 1)
    }

    /// The lowest mean C_p on the upper side and its angle phi, rad.
    pub fn upper_suction_peak(&self) -> (f64, MeanEstimate) {
        self.upper_side()
            .min_by(|a, b| a.1.mean.total_cmp(&b.1.mean))
            .unwrap_or((std::f64::consts::PI, self.base()))
    }
}

/// Samples the surface pressure of a running simulation.
#[derive(Debug, Clone)]
pub struct PressureSampler {
    angles: Vec<f64>,
    circle_angles: Vec<f64>,
    /// f'(z) z at each sample point, m (the force weights).
    weights: Vec<Complex64>,
    /// Re(conj(f(z)) f'(z) i z) at each sample point, m^2 (the torque weights).
    torque_weights: Vec<f64>,
    speed: f64,
    diameter: f64,
    /// C_p per step, per angle.
    series: Vec<Vec<f64>>,
    drag: Vec<f64>,
    lift: Vec<f64>,
    torque: Vec<f64>,
    /// Drag coefficient of the forces on the vortices, i rho Gamma_j (dz_j/dt - w_j), per step.
    vortex_drag: Vec<f64>,
    /// c_f sqrt(Re_D) per step, per angle.
    shear: Vec<Vec<f64>>,
    shear_failures: usize,
    scratch: Vec<f64>,
    /// Every how many steps of the record a sample was taken (1: every step): [`Self::finish`]
    /// pairs the samples with the record's steps at this stride.
    stride: usize,
}

impl PressureSampler {
    /// `points` equally spaced angles round the body of `map`, for the wind speed `speed`.
    ///
    /// # Errors
    /// [`VortexError::InvalidParameter`] for fewer than 8 points or a speed that is not positive.
    pub fn new(map: &RivuletMap, points: usize, speed: f64) -> Result<Self> {
        if points < 8 {
            return Err(VortexError::InvalidParameter {
                name: "surface pressure points",
                value: points as f64,
                requirement: ">= 8",
            });
        }
        if !(speed.is_finite() && speed > 0.0) {
            return Err(VortexError::InvalidParameter {
                name: "wind speed (m/s)",
                value: speed,
                requirement: "finite and > 0",
            });
        }
        let angles: Vec<f64> = (0..points)
            .map(|k| TAU * k as f64 / points as f64)
            .collect();
        let circle_angles: Vec<f64> = angles.iter().map(|p| std::f64::consts::PI - p).collect();
        let weights = circle_angles
            .iter()
            .map(|&theta| {
                let z = Complex64::from_polar(map.radius(), theta);
                map.df(z) * z
            })
            .collect();
        let torque_weights = circle_angles
            .iter()
            .map(|&theta| {
                let z = Complex64::from_polar(map.radius(), theta);
                (map.f(z).conj() * map.df(z) * Complex64::i() * z).re
            })
            .collect();
        Ok(Self {
            angles,
            circle_angles,
            weights,
            torque_weights,
            speed,
            diameter: 2.0 * map.radius(),
            series: Vec::new(),
            drag: Vec::new(),
            lift: Vec::new(),
            torque: Vec::new(),
            vortex_drag: Vec::new(),
            shear: Vec::new(),
            shear_failures: 0,
            scratch: Vec::new(),
            stride: 1,
        })
    }

    /// C_p at every angle now (both terms of the module docs), and its force coefficient.
    pub fn instantaneous(&mut self, simulation: &VortexSimulation) -> (Vec<f64>, Complex64) {
        let velocities = simulation.vortex_velocities_now(Complex64::new(self.speed, 0.0));
        self.instantaneous_with(simulation, &velocities)
    }

    /// [`PressureSampler::instantaneous`] with the vortices' convection velocities given.
    fn instantaneous_with(
        &mut self,
        simulation: &VortexSimulation,
        velocities: &[Complex64],
    ) -> (Vec<f64>, Complex64) {
        let wind = Complex64::new(self.speed, 0.0);
        simulation.surface_speeds(wind, &self.circle_angles, &mut self.scratch);
        let rates = self.potential_rates(simulation, velocities);
        let u2 = self.speed * self.speed;
        let cp: Vec<f64> = self
            .scratch
            .iter()
            .zip(&rates)
            .map(|(u, rate)| 1.0 - u * u / u2 - 2.0 * rate / u2)
            .collect();
        // C_F = -(1/D) closed-integral C_p f'(z) z dtheta: the trapezoidal rule over a whole
        // period, 2 pi / N times the sum, whatever the order of the points
        let step = TAU / cp.len() as f64;
        let force: Complex64 = cp
            .iter()
            .zip(&self.weights)
            .map(|(c, w)| w * *c)
            .sum::<Complex64>()
            * (-step / self.diameter);
        (cp, force)
    }

    /// d(phi_v)/dt at every sample point, m^2/s^2.
    fn potential_rates(&self, simulation: &VortexSimulation, velocities: &[Complex64]) -> Vec<f64> {
        let r2 = simulation.map().radius().powi(2);
        let pairs: Vec<(Complex64, Complex64, Complex64, Complex64, f64)> = simulation
            .vortices()
            .iter()
            .zip(velocities)
            .map(|(v, dz)| {
                let image = r2 / v.position.conj();
                let d_image = -r2 * dz.conj() / (v.position.conj() * v.position.conj());
                let strength = v.circulation / TAU;
                (v.position, *dz, image, d_image, strength)
            })
            .collect();
        // the vortices shed in the last step: their potential appeared in it, at their birth
        // points (their move since is in the motion term)
        // (and the detached vortices' decay, a birth of the change at their end positions)
        let newborns: Vec<(Complex64, Complex64, f64)> = simulation
            .last_births()
            .iter()
            .chain(simulation.last_decays())
            .filter(|b| b.cut_ends_on_wall(simulation.map().radius()))
            .map(|b| (b.point, r2 / b.point.conj(), b.circulation / TAU))
            .collect();
        // a cancellation's cuts run in the fluid from each vortex to one point far downstream
        // (and inside the body between their images), so they close there and miss the wall
        let cancelled: Vec<(Complex64, Complex64, Complex64, Complex64, f64)> = simulation
            .last_decays()
            .iter()
            .filter(|b| !b.cut_ends_on_wall(simulation.map().radius()))
            .map(|b| {
                let (p, s) = (b.point, b.separation_point);
                (p, r2 / p.conj(), s, r2 / s.conj(), b.circulation / TAU)
            })
            .collect();
        let dt = simulation.time_step();
        self.circle_angles
            .iter()
            .map(|&theta| {
                let z = Complex64::from_polar(simulation.map().radius(), theta);
                let motion: f64 = pairs
                    .iter()
                    .map(|(zj, dzj, zi, dzi, g)| g * (dzi / (z - zi) - dzj / (z - zj)).im)
                    .sum();
                // the principal branch cuts each newborn's potential across the wall between it
                // and its image, at its birth point
                let births: f64 = newborns
                    .iter()
                    .map(|(zj, zi, g)| g * ((z - zj) / (z - zi)).arg())
                    .sum::<f64>()
                    + cancelled
                        .iter()
                        .map(|(zj, zi, s, si, g)| {
                            g * (((z - zj) / (z - s)).arg() - ((z - zi) / (z - si)).arg())
                        })
                        .sum::<f64>();
                motion + births / dt
            })
            .collect()
    }

    /// The torque coefficient of a pressure distribution `cp` (at the sample angles) about the
    /// centre, counter-clockwise: (1/D^2) closed-integral C_p Re(conj(f) f' i z) dtheta (the
    /// moment Im(conj(z^) dF) of dF = i p dz^), by the trapezoidal rule.
    pub fn torque_of(&self, cp: &[f64]) -> f64 {
        let step = TAU / cp.len() as f64;
        cp.iter()
            .zip(&self.torque_weights)
            .map(|(c, w)| c * w)
            .sum::<f64>()
            * step
            / (self.diameter * self.diameter)
    }

    /// Record one step.
    pub fn sample(&mut self, simulation: &VortexSimulation) {
        // one velocity sum per step serves the potential's rate and the vortices' force
        let velocities = simulation.vortex_velocities_now(Complex64::new(self.speed, 0.0));
        let (cp, force) = self.instantaneous_with(simulation, &velocities);
        self.torque.push(self.torque_of(&cp));
        self.series.push(cp);
        self.drag.push(force.re);
        self.lift.push(force.im);
        self.vortex_drag
            .push(self.vortex_force_with(simulation, &velocities).re);
        match self.wall_shear_now(simulation) {
            Ok(shear) => self.shear.push(shear),
            Err(_) => self.shear_failures += 1,
        }
    }

    /// c_f sqrt(Re_D) at every sample angle now, towards increasing phi (module docs).
    ///
    /// # Errors
    /// The separation errors of the outer flow.
    pub fn wall_shear_now(&self, simulation: &VortexSimulation) -> Result<Vec<f64>> {
        use crate::boundary_layer::{shear_at, thwaites_profile};
        use crate::separation::wrap;
        let wind = Complex64::new(self.speed, 0.0);
        let (set, separation) = simulation.boundary_layer_flow(wind)?;
        let flow = crate::surface::SurfaceFlow {
            radius: simulation.map().radius(),
            incident: wind,
            vortices: &set,
        };
        let points = simulation.params().surface_points;
        let stagnation = separation.stagnation;
        let side = |direction: f64, separation_angle: f64| {
            let until = wrap(direction * (separation_angle - stagnation)).rem_euclid(TAU);
            thwaites_profile(&flow, stagnation, direction, points, until, self.speed)
        };
        // the lower side runs towards increasing polar angle (decreasing phi), the upper side
        // towards decreasing polar angle (increasing phi)
        let lower = side(1.0, separation.lower);
        let upper = side(-1.0, separation.upper);
        Ok(self
            .circle_angles
            .iter()
            .map(|&theta| {
                let offset = wrap(theta - stagnation);
                if offset >= 0.0 {
                    -shear_at(&lower, offset)
                } else {
                    shear_at(&upper, -offset)
                }
            })
            .collect())
    }

    /// The force coefficient of the fluid on the vortices, sum_j i Gamma_j (dz_j/dt - w_j) on
    /// 1/2 U^2 D (Kutta-Joukowski): w_j the flow's velocity at vortex j without its own (singular
    /// kernel), dz_j/dt the velocity that convects it (the desingularised kernel). Zero for
    /// vortices that move with the flow; the part of the impulse force the wall pressure does not
    /// carry.
    pub fn vortex_force(&self, simulation: &VortexSimulation) -> Complex64 {
        let velocities = simulation.vortex_velocities_now(Complex64::new(self.speed, 0.0));
        self.vortex_force_with(simulation, &velocities)
    }

    fn vortex_force_with(
        &self,
        simulation: &VortexSimulation,
        velocities: &[Complex64],
    ) -> Complex64 {
        let wind = Complex64::new(self.speed, 0.0);
        let set = simulation.vortex_set();
        let flow = crate::surface::SurfaceFlow {
            radius: simulation.map().radius(),
            incident: wind,
            vortices: &set,
        };
        let total: Complex64 = simulation
            .vortices()
            .iter()
            .zip(velocities)
            .map(|(v, dz)| {
                let w = flow.conj_velocity(v.position).conj();
                Complex64::i() * v.circulation * (dz - w)
            })
            .sum();
        total / (0.5 * self.speed * self.speed * self.diameter)
    }

    /// The means over the steps recorded, and the difference of the pressure drag from the
    /// impulse drag of `run` over the same steps (the run's records after `run.average_from`).
    pub fn finish(self, run: &FixedBodyRun) -> SurfacePressure {
        let n = self.angles.len();
        let pressure = (0..n)
            .map(|k| {
                let values: Vec<f64> = self.series.iter().map(|row| row[k]).collect();
                mean_estimate(&values)
            })
            .collect();
        let impulse: Vec<f64> = run
            .records
            .iter()
            .filter(|r| r.time >= run.average_from)
            .step_by(self.stride)
            .map(|r| r.c_d)
            .collect();
        let difference: Vec<f64> = self.drag.iter().zip(&impulse).map(|(p, i)| p - i).collect();
        let library_torque = run
            .records
            .iter()
            .filter(|r| r.time >= run.average_from)
            .step_by(self.stride)
            .map(|r| r.c_m);
        let torque_difference: Vec<f64> = self
            .torque
            .iter()
            .zip(library_torque)
            .map(|(p, l)| p - l)
            .collect();
        let wall_shear = (0..n)
            .map(|k| {
                let values: Vec<f64> = self.shear.iter().map(|row| row[k]).collect();
                mean_estimate(&values)
            })
            .collect();
        SurfacePressure {
            wall_shear,
            wall_shear_failures: self.shear_failures,
            angles: self.angles,
            pressure,
            pressure_drag: mean_estimate(&self.drag),
            pressure_lift: mean_estimate(&self.lift),
            drag_difference: mean_estimate(&difference),
            pressure_torque: mean_estimate(&self.torque),
            torque_difference: mean_estimate(&torque_difference),
            vortex_drag: mean_estimate(&self.vortex_drag),
        }
    }
}

/// A fixed-body run ([`crate::driver::fixed_body`]) that also averages the surface pressure and
/// the wall shear at `points` angles.
///
/// # Errors
/// As [`crate::driver::fixed_body`], and [`PressureSampler::new`]'s.
pub fn fixed_body_with_pressure(
    map: RivuletMap,
    params: VortexParams,
    flow: Flow,
    averaging: Averaging,
    points: usize,
) -> Result<(FixedBodyRun, SurfacePressure)> {
    fixed_body_with_pressure_every(map, params, flow, averaging, points, 1)
}

/// [`fixed_body_with_pressure`] sampling every `stride`-th step of the averaging interval (1:
/// every step). Each sample costs a velocity sum over the vortices, about a step's own work; the
/// means of a subsample of a stationary record are unbiased and the batch-means intervals account
/// for the correlation that remains, so a stride of a few steps (160 steps per shedding period
/// at 0.05 R/U) keeps the averages and cuts the cost. The flow is the same step for step.
///
/// # Errors
/// As [`fixed_body_with_pressure`], and [`VortexError::InvalidParameter`] for a zero stride.
pub fn fixed_body_with_pressure_every(
    map: RivuletMap,
    params: VortexParams,
    flow: Flow,
    averaging: Averaging,
    points: usize,
    stride: usize,
) -> Result<(FixedBodyRun, SurfacePressure)> {
    if stride == 0 {
        return Err(VortexError::InvalidParameter {
            name: "pressure sampling stride",
            value: 0.0,
            requirement: ">= 1 step",
        });
    }
    let mut sampler = PressureSampler::new(&map, points, flow.speed)?;
    sampler.stride = stride;
    let mut step = 0_usize;
    let run = fixed_body_sampled(map, params, flow, averaging, |_, simulation| {
        if step.is_multiple_of(stride) {
            sampler.sample(simulation);
        }
        step += 1;
    })?;
    let pressure = sampler.finish(&run);
    Ok((run, pressure))
}
