//! The strip model of a whole cable in time: the nonlinear equations (23) of every strip with
//! quasi-steady loads, projected on the cable's modes (the linear model is `cable_linear::strip`).
//!
//! The coordinates are the modal amplitudes a_n (out of plane), b_n (in plane) and the absolute
//! angle phi_j of every wet strip's rivulet; strip j (length w_j, shapes psi_n(s_j)) moves with
//! X_j = sum_n psi^x_n a_n, Y_j = sum_n psi^y_n b_n. Its kinetic energy is the section's,
//!
//! ```text
//! T_j = 1/2 (m + m_r) (X_j'^2 + Y_j'^2) + m_r R phi_j' (sin(phi_j) X_j' + cos(phi_j) Y_j') + 1/2 m_r R^2 phi_j'^2,
//! ```
//!
//! (a dry strip: the first term with m alone), so Lagrange's equations of T = sum_j w_j T_j give
//! the projection of the section's rows (23) with their velocity terms m_r R phi'^2 (cos, -sin).
//! The potential is V = 1/2 sum_n (K^x_n a_n^2 + K^y_n b_n^2) + sum_j w_j (m_r g_j R sin(phi_j) +
//! F_0,j R phi_j), with the modes' stiffness K_n = omega_n^2 m_n of the linear strip model and
//! g_j the normal gravity of the strip; the cable's weight is carried by its static tension (the
//! modes are about the static shape), the rivulet's weight on its own angle is in V. What is not
//! conservative does the work
//!
//! ```text
//! P = sum_j w_j (f_x,j X_j' + f_y,j Y_j' - M^_j phi_j' - R c_phi phi_j'^2) - sum_n (C^x_n a_n'^2 + C^y_n b_n'^2),
//! ```
//!
//! the quasi-steady loads of eqs. (15), (17)-(19), (28) at each strip's normal wind (a dry strip:
//! the plain cylinder's drag along its relative wind, no lift), the rivulet's friction (26) and the
//! modes' damping C_n = 2 zeta_n omega_n m_n. [`StripRun`] integrates P along the run beside E, so
//! E(T) - E(0) = integral of P dT is a check of every step ([`StripRun::energy_residual`]).
//!
//! The mass matrix's rivulet block is diagonal (a rivulet sees only its own strip), so each
//! evaluation solves for the accelerations through the 2M x 2M Schur complement of that block.
//! Time stepping is the classical fourth-order Runge-Kutta method at a fixed step.

use aero_data::AeroCoefficients;
use cable_linear::quasi_steady::{quasi_steady_loads, relative_wind};
use cable_linear::{CableParams, StructuralMode};
use nalgebra::{DMatrix, DVector};
use serde::{Deserialize, Serialize};

use crate::error::{CoupledError, Result};

/// One strip of a cable in time.
#[derive(Debug, Clone, PartialEq, Serialize, Deserialize)]
pub struct DynamicStrip {
    /// The length of cable it stands for, m.
    pub length: f64,
    /// Its section (D, m, m_r, rho_a, its normal gravity, c_phi); stiffness and structural
    /// damping are the modes'.
    pub section: CableParams,
    /// Its normal wind speed, m/s.
    pub wind_speed: f64,
    /// R_c of the rivulet's aerodynamic damping, m.
    pub characteristic_radius: f64,
    /// The rivulet's equilibrium angle phi0 (its static friction F_0 of eq. 27 holds it there);
    /// `None`: a dry strip.
    pub rivulet_angle: Option<f64>,
    /// The plain cylinder's drag coefficient on a dry strip.
    pub dry_drag_coefficient: f64,
    /// Each mode's out-of-plane shape at the strip.
    pub out_of_plane_shape: Vec<f64>,
    /// Each mode's in-plane shape at the strip.
    pub in_plane_shape: Vec<f64>,
}

/// The strips and modes of a cable with its coefficient set, ready to integrate.
pub struct StripDynamics<'a> {
    strips: Vec<DynamicStrip>,
    modes: Vec<StructuralMode>,
    coefficients: &'a dyn AeroCoefficients,
    /// F_0 of each strip (0 for a dry one), N/m.
    static_friction: Vec<f64>,
    /// Each wet strip's rivulet coordinate.
    rivulet_index: Vec<Option<usize>>,
    /// m_n per mode and plane (K = omega^2 m, C = 2 zeta omega m).
    modal_mass: Vec<[f64; 2]>,
    /// The constant structural block of the mass matrix, 2M x 2M.
    structural_mass: DMatrix<f64>,
}

/// A state: coordinates (a, b, phi of the wet strips) then their rates.
pub type StripState = DVector<f64>;

impl<'a> StripDynamics<'a> {
    /// The model of `strips` and `modes` with C_l, C_d, C_m from `coefficients`.
    ///
    /// # Errors
    /// [`CoupledError::InvalidParameter`] for no strips or modes, a shape list of the wrong
    /// length or a strip length that is not positive; [`CoupledError::Linear`] for a section or
    /// rivulet angle the linear model refuses.
    pub fn new(
        strips: Vec<DynamicStrip>,
        modes: Vec<StructuralMode>,
        coefficients: &'a dyn AeroCoefficients,
    ) -> Result<Self> {
        let bad = |name: &'static str, value: f64, requirement: &'static str| {
            Err(CoupledError::InvalidParameter {
                name,
                value,
                requirement,
            })
        };
        if strips.is_empty() || modes.is_empty() {
            return bad("strips and modes", 0.0, "at least one of each");
        }
        let m = modes.len();
        let mut static_friction = Vec::with_capacity(strips.len());
        let mut rivulet_index = Vec::with_capacity(strips.len());
        let mut next = 2 * m;
        let mut modal_mass = vec![[0.0; 2]; m];
        let mut structural_mass = DMatrix::zeros(2 * m, 2 * m);
        for strip in &strips {
            if !(strip.length.is_finite() && strip.length > 0.0) {
                return bad("strip length (m)", strip.length, "finite and > 0");
            }
            if strip.out_of_plane_shape.len() != m || strip.in_plane_shape.len() != m {
                return bad(
                    "strip shape values",
                    strip.out_of_plane_shape.len() as f64,
                    "one per mode",
                );
            }
            strip.section.validate()?;
            let wet = strip.rivulet_angle.is_some();
            let mass = if wet {
                strip.section.total_mass()
            } else {
                strip.section.mass
            };
            for k in 0..m {
                for l in 0..m {
                    structural_mass[(k, l)] += strip.length
                        * mass
                        * strip.out_of_plane_shape[k]
                        * strip.out_of_plane_shape[l];
                    structural_mass[(m + k, m + l)] +=
                        strip.length * mass * strip.in_plane_shape[k] * strip.in_plane_shape[l];
                }
                modal_mass[k][0] += strip.length * mass * strip.out_of_plane_shape[k].powi(2);
                modal_mass[k][1] += strip.length * mass * strip.in_plane_shape[k].powi(2);
            }
            match strip.rivulet_angle {
                Some(phi0) => {
                    let cm0 = coefficients
                        .sample(phi0)
                        .map_err(cable_linear::LinearError::from)?
                        .moment
                        .value;
                    static_friction.push(strip.section.static_friction(
                        strip.wind_speed,
                        phi0,
                        cm0,
                    ));
                    rivulet_index.push(Some(next));
                    next += 1;
                }
                None => {
                    static_friction.push(0.0);
                    rivulet_index.push(None);
                }
            }
        }
        Ok(Self {
            strips,
            modes,
            coefficients,
            static_friction,
            rivulet_index,
            modal_mass,
            structural_mass,
        })
    }

    /// The number of coordinates (the state has twice as many).
    pub fn coordinate_count(&self) -> usize {
        2 * self.modes.len() + self.rivulet_index.iter().flatten().count()
    }

    /// The static equilibrium: every rivulet at its phi0 (held by its F_0) and the modes deflected
    /// by the mean loads, K_n a_n = sum_j w_j psi_n(s_j) f_j at rest (the quasi-steady loads of a
    /// cable at rest do not depend on where it is).
    ///
    /// # Errors
    /// As [`Self::derivative`].
    pub fn equilibrium(&self) -> Result<StripState> {
        let m = self.modes.len();
        let n = self.coordinate_count();
        let mut w = self.state_at_rest(&[]);
        let force = self.static_force(&w)?;
        for (k, mode) in self.modes.iter().enumerate() {
            for (plane, index) in [(mode.out_of_plane, k), (mode.in_plane, m + k)] {
                let modal = self.modal_mass[k][usize::from(index >= m)];
                w[index] = force[index] / (plane.circular_frequency.powi(2) * modal);
            }
        }
        debug_assert_eq!(w.len(), 2 * n);
        Ok(w)
    }

    /// The structural rows' loads of a cable at rest in `w` (only its rivulet angles matter).
    fn static_force(&self, w: &StripState) -> Result<DVector<f64>> {
        let m = self.modes.len();
        let mut force = DVector::zeros(2 * m);
        for (strip, index) in self.strips.iter().zip(&self.rivulet_index) {
            let p = &strip.section;
            let (f_x, f_y) = match index {
                Some(i) => {
                    let loads = quasi_steady_loads(
                        p,
                        self.coefficients,
                        strip.wind_speed,
                        strip.characteristic_radius,
                        w[*i],
                        [0.0; 3],
                    )?;
                    (loads.force_x, loads.force_y)
                }
                None => (
                    0.5 * p.air_density
                        * strip.wind_speed
                        * strip.wind_speed
                        * p.diameter
                        * strip.dry_drag_coefficient,
                    0.0,
                ),
            };
            for k in 0..m {
                force[k] += strip.length * strip.out_of_plane_shape[k] * f_x;
                force[m + k] += strip.length * strip.in_plane_shape[k] * f_y;
            }
        }
        Ok(force)
    }

    /// The state at rest with every rivulet at its phi0 and the modal amplitudes `amplitudes`
    /// (a then b, m; the rest 0).
    pub fn state_at_rest(&self, amplitudes: &[f64]) -> StripState {
        let n = self.coordinate_count();
        let mut w = DVector::zeros(2 * n);
        for (k, &a) in amplitudes.iter().enumerate().take(2 * self.modes.len()) {
            w[k] = a;
        }
        for (strip, index) in self.strips.iter().zip(&self.rivulet_index) {
            if let (Some(i), Some(phi0)) = (index, strip.rivulet_angle) {
                w[*i] = phi0;
            }
        }
        w
    }

    /// The strip's (X, Y, X', Y') from the modal state.
    fn strip_motion(&self, strip: &DynamicStrip, w: &StripState) -> [f64; 4] {
        let m = self.modes.len();
        let n = self.coordinate_count();
        let mut motion = [0.0; 4];
        for k in 0..m {
            let (px, py) = (strip.out_of_plane_shape[k], strip.in_plane_shape[k]);
            motion[0] += px * w[k];
            motion[1] += py * w[m + k];
            motion[2] += px * w[n + k];
            motion[3] += py * w[n + m + k];
        }
        motion
    }

    /// dw/dT and the non-conservative power P at `w`.
    ///
    /// # Errors
    /// [`CoupledError::Linear`] when a strip's angle of attack leaves the coefficient set.
    pub fn derivative(&self, w: &StripState) -> Result<(StripState, f64)> {
        let m = self.modes.len();
        let n = self.coordinate_count();
        let s = 2 * m;
        let mut force = DVector::<f64>::zeros(n);
        // coupling column of each wet strip's rivulet in the structural rows, and its own mass
        let mut coupling: Vec<(usize, DVector<f64>, f64)> = Vec::new();
        let mut power = 0.0;
        for ((strip, index), &f0) in self
            .strips
            .iter()
            .zip(&self.rivulet_index)
            .zip(&self.static_friction)
        {
            let [_, _, x_rate, y_rate] = self.strip_motion(strip, w);
            let p = &strip.section;
            let r = p.radius();
            let (f_x, f_y, phi_terms) = match index {
                Some(i) => {
                    let (phi, phi_rate) = (w[*i], w[n + *i]);
                    let loads = quasi_steady_loads(
                        p,
                        self.coefficients,
                        strip.wind_speed,
                        strip.characteristic_radius,
                        phi,
                        [x_rate, y_rate, phi_rate],
                    )?;
                    let (sin, cos) = phi.sin_cos();
                    let centripetal = p.rivulet_mass * r * phi_rate * phi_rate;
                    let friction = f0 + p.damping_rivulet * phi_rate;
                    let torque =
                        -r * friction - loads.moment - p.rivulet_mass * p.gravity * r * cos;
                    force[*i] = strip.length * torque;
                    power += strip.length
                        * (-loads.moment * phi_rate - r * p.damping_rivulet * phi_rate * phi_rate);
                    let mut column = DVector::zeros(s);
                    for k in 0..m {
                        column[k] =
                            strip.length * p.rivulet_mass * r * sin * strip.out_of_plane_shape[k];
                        column[m + k] =
                            strip.length * p.rivulet_mass * r * cos * strip.in_plane_shape[k];
                    }
                    coupling.push((*i, column, strip.length * p.rivulet_mass * r * r));
                    (
                        loads.force_x - centripetal * cos,
                        loads.force_y + centripetal * sin,
                        (loads.force_x, loads.force_y),
                    )
                }
                None => {
                    let wind = relative_wind(strip.wind_speed, 0.0, 0.0, [x_rate, y_rate, 0.0]);
                    let q = 0.5
                        * p.air_density
                        * wind.speed
                        * wind.speed
                        * p.diameter
                        * strip.dry_drag_coefficient;
                    let (sb, cb) = wind.beta.sin_cos();
                    (q * cb, -q * sb, (q * cb, -q * sb))
                }
            };
            power += strip.length * (phi_terms.0 * x_rate + phi_terms.1 * y_rate);
            for k in 0..m {
                force[k] += strip.length * strip.out_of_plane_shape[k] * f_x;
                force[m + k] += strip.length * strip.in_plane_shape[k] * f_y;
            }
        }
        for (k, mode) in self.modes.iter().enumerate() {
            for (plane, index) in [(mode.out_of_plane, k), (mode.in_plane, m + k)] {
                let modal = self.modal_mass[k][usize::from(index >= m)];
                let omega = plane.circular_frequency;
                let damping = 2.0 * plane.damping_ratio * omega * modal;
                force[index] -= omega * omega * modal * w[index] + damping * w[n + index];
                power -= damping * w[n + index] * w[n + index];
            }
        }
        // accelerations: the Schur complement of the rivulets' diagonal block
        let mut reduced = self.structural_mass.clone();
        let mut rhs = force.rows(0, s).into_owned();
        for (i, column, own) in &coupling {
            reduced -= column * column.transpose() / *own;
            rhs -= column * (force[*i] / own);
        }
        let structural = reduced
            .lu()
            .solve(&rhs)
            .ok_or(CoupledError::NonFinite { time: f64::NAN })?;
        let mut rate = DVector::zeros(2 * n);
        rate.rows_mut(0, n).copy_from(&w.rows(n, n));
        rate.rows_mut(n, s).copy_from(&structural);
        for (i, column, own) in &coupling {
            rate[n + *i] = (force[*i] - column.dot(&structural)) / own;
        }
        Ok((rate, power))
    }

    /// The mechanical energy E = T + V of the module's equations, J (per the whole cable).
    pub fn energy(&self, w: &StripState) -> f64 {
        let m = self.modes.len();
        let n = self.coordinate_count();
        let mut energy = 0.0;
        for (k, mode) in self.modes.iter().enumerate() {
            for (plane, index) in [(mode.out_of_plane, k), (mode.in_plane, m + k)] {
                let modal = self.modal_mass[k][usize::from(index >= m)];
                energy += 0.5 * plane.circular_frequency.powi(2) * modal * w[index] * w[index];
            }
        }
        let rates = w.rows(n, 2 * m);
        energy += 0.5 * rates.dot(&(&self.structural_mass * rates));
        for ((strip, index), &f0) in self
            .strips
            .iter()
            .zip(&self.rivulet_index)
            .zip(&self.static_friction)
        {
            if let Some(i) = index {
                let [_, _, x_rate, y_rate] = self.strip_motion(strip, w);
                let p = &strip.section;
                let r = p.radius();
                let (phi, phi_rate) = (w[*i], w[n + *i]);
                let (sin, cos) = phi.sin_cos();
                energy += strip.length
                    * (p.rivulet_mass * r * phi_rate * (sin * x_rate + cos * y_rate)
                        + 0.5 * p.rivulet_mass * r * r * phi_rate * phi_rate
                        + p.rivulet_mass * p.gravity * r * sin
                        + f0 * r * phi);
            }
        }
        energy
    }
}

/// A run of the strip model.
#[derive(Debug, Clone, PartialEq, Serialize, Deserialize)]
pub struct StripRun {
    /// The recorded times, s.
    pub times: Vec<f64>,
    /// The state at each recorded time.
    pub states: Vec<Vec<f64>>,
    /// E at each recorded time, J.
    pub energy: Vec<f64>,
    /// The work of P from the start to each recorded time (Simpson's rule on each step's RK4
    /// stages), J.
    pub work: Vec<f64>,
}

impl StripRun {
    /// max |E(T) - E(0) - W(T)| over the run, relative to the largest |E - E(0)| and |W|.
    pub fn energy_residual(&self) -> f64 {
        let e0 = self.energy.first().copied().unwrap_or(0.0);
        let (mut worst, mut scale) = (0.0f64, f64::MIN_POSITIVE);
        for (e, w) in self.energy.iter().zip(&self.work) {
            worst = worst.max((e - e0 - w).abs());
            scale = scale.max((e - e0).abs()).max(w.abs());
        }
        worst / scale
    }
}

/// Integrate `model` from `initial` for `duration` s at the step `step` s (classical RK4),
/// recording every `record_every` steps.
///
/// # Errors
/// [`CoupledError::InvalidParameter`] for a duration, step or record interval that is not
/// positive; the errors of [`StripDynamics::derivative`]; [`CoupledError::NonFinite`] if the state
/// blows up.
pub fn run_strips(
    model: &StripDynamics<'_>,
    initial: StripState,
    duration: f64,
    step: f64,
    record_every: usize,
) -> Result<StripRun> {
    for (name, value) in [("duration (s)", duration), ("step (s)", step)] {
        if !(value.is_finite() && value > 0.0) {
            return Err(CoupledError::InvalidParameter {
                name,
                value,
                requirement: "finite and > 0",
            });
        }
    }
    if record_every == 0 {
        return Err(CoupledError::InvalidParameter {
            name: "record_every",
            value: 0.0,
            requirement: "at least 1",
        });
    }
    let steps = (duration / step).round().max(1.0) as usize;
    let mut w = initial;
    let mut run = StripRun {
        times: vec![0.0],
        states: vec![w.as_slice().to_vec()],
        energy: vec![model.energy(&w)],
        work: vec![0.0],
    };
    let mut work = 0.0;
    for k in 1..=steps {
        let (k1, p1) = model.derivative(&w)?;
        let (k2, p2) = model.derivative(&(&w + &k1 * (0.5 * step)))?;
        let (k3, p3) = model.derivative(&(&w + &k2 * (0.5 * step)))?;
        let (k4, p4) = model.derivative(&(&w + &k3 * step))?;
        w += (k1 + k2 * 2.0 + k3 * 2.0 + k4) * (step / 6.0);
        work += step / 6.0 * (p1 + 2.0 * p2 + 2.0 * p3 + p4);
        if w.iter().any(|v| !v.is_finite()) {
            return Err(CoupledError::NonFinite {
                time: k as f64 * step,
            });
        }
        if k % record_every == 0 || k == steps {
            run.times.push(k as f64 * step);
            run.states.push(w.as_slice().to_vec());
            run.energy.push(model.energy(&w));
            run.work.push(work);
        }
    }
    Ok(run)
}
