//! Boundary-layer separation on the circle: the front stagnation point, Thwaites' method on each
//! side, and the rivulet heuristic of eqs. (46)-(47) for the upper point.
//!
//! **Thwaites' method** ([`crate::boundary_layer`]). Marching from the front stagnation point along
//! a side with edge velocity u_e(s) = |u_theta| and arc length s,
//!
//!   theta_m^2 = 0.45 nu u_e^-6 integral_0^s u_e^5 ds,   lambda = theta_m^2 (du_e/ds) / nu,
//!
//! and the boundary layer separates where lambda first falls below -0.09. nu cancels, so the point
//! does not depend on the Reynolds number; with s = R psi, lambda = 0.45 u_e^-6 (int u_e^5 dpsi)
//! du_e/dpsi. For u_e = 2 U sin(psi) separation is at psi = 103.1 degrees, and lambda -> 0.075 at the
//! stagnation point. The integral is accumulated by the trapezoidal rule on steps of 2 pi / N and
//! du_e/dpsi is the analytic derivative of the surface velocity; the crossing is interpolated
//! linearly. If u_e falls back to zero before lambda reaches -0.09 (another stagnation point), the
//! layer separates there.
//!
//! **Angles.** theta is the polar angle of the circle plane (counter-clockwise from +x). The
//! separation angles zeta of the paper are measured from the upwind direction of the relative wind
//! theta_up = arg(U) + pi: clockwise over the upper side (like the rivulet angle phi), counter-
//! clockwise over the lower side. The lower point zeta_+ is Thwaites'; the upper point is
//! Thwaites' zeta_T, or with the rivulet heuristic (46)-(47)
//!
//!   zeta_- = min(zeta_0, zeta_T),   zeta_0 = pi/4 + |phi* - phi|,
//!
//! with phi the rivulet angle measured like zeta from the upwind direction.
//!
//! **Front stagnation point.** The zero of u_theta where it increases through zero (the flow
//! divides there), nearest to theta_up, located on the N-point grid and refined by Brent's method.

use std::f64::consts::{FRAC_PI_4, PI, TAU};

use serde::{Deserialize, Serialize};

use crate::boundary_layer::{STAGNATION_LAMBDA, ThwaitesMarch};
use num_complex::Complex64;

use crate::error::{Result, VortexError};
use crate::map::RivuletMap;
use crate::surface::SurfaceFlow;

/// How the upper separation point is found.
#[derive(Debug, Clone, Copy, PartialEq, Serialize, Deserialize)]
pub enum UpperSeparation {
    /// Thwaites' method, ignoring the rivulet (the plain cylinder).
    Thwaites,
    /// The rivulet heuristic of eqs. (46)-(47) with parameter phi* (radians).
    RivuletHeuristic {
        /// phi*, radians (the paper: 35 degrees).
        phi_star: f64,
    },
}

impl UpperSeparation {
    /// The upper separation angle zeta_- (radians from the upwind direction) for rivulet angle
    /// `rivulet_angle` when Thwaites' march gives `zeta_thwaites`: Thwaites' own angle, or the
    /// heuristic of eqs. (46)-(47), zeta_- = min(pi/4 + |phi* - phi|, zeta_T).
    pub fn zeta_minus(&self, rivulet_angle: f64, zeta_thwaites: f64) -> f64 {
        match *self {
            Self::Thwaites => zeta_thwaites,
            Self::RivuletHeuristic { phi_star } => {
                let zeta_0 = FRAC_PI_4 + (phi_star - rivulet_angle).abs();
                zeta_0.min(zeta_thwaites)
            }
        }
    }
}

/// Where the boundary layers separate at one instant (all zero when shedding is off).
#[derive(Debug, Clone, Copy, PartialEq, Default, Serialize, Deserialize)]
pub struct Separation {
    /// Polar angle of the front stagnation point, radians.
    pub stagnation: f64,
    /// Polar angle of the lower separation point zeta_+, radians.
    pub lower: f64,
    /// Polar angle of the upper separation point zeta_-, radians.
    pub upper: f64,
    /// zeta_+ from the upwind direction (counter-clockwise), radians.
    pub zeta_plus: f64,
    /// zeta_- from the upwind direction (clockwise), radians.
    pub zeta_minus: f64,
    /// Thwaites' upper point zeta_T from the upwind direction (clockwise), radians.
    pub zeta_thwaites: f64,
}

/// Wrap an angle into (-pi, pi].
pub fn wrap(angle: f64) -> f64 {
    let a = angle.rem_euclid(TAU);
    if a > PI { a - TAU } else { a }
}

/// The front stagnation point: the diverging zero of u_theta nearest to `upwind`.
///
/// # Errors
/// [`VortexError::NoStagnationPoint`] if u_theta has no increasing zero crossing.
pub fn stagnation_point(
    flow: &SurfaceFlow<'_>,
    upwind: f64,
    points: usize,
    time: f64,
) -> Result<f64> {
    let h = TAU / points as f64;
    let u = |theta: f64| flow.slip_velocity(theta);
    let theta = |k: usize| upwind - PI + h * k as f64;
    // Grid intervals [k - 1, k], k = 1..=points, visited in increasing distance |h (k - 1/2) - pi|
    // of their midpoints from the upwind point (ties: lower k first), so the first diverging
    // zero found is the nearest; u is evaluated only where the scan has been.
    let centre = PI / h + 0.5;
    let mut values = vec![f64::NAN; points + 1];
    let mut at = |k: usize| {
        if values[k].is_nan() {
            values[k] = u(theta(k));
        }
        values[k]
    };
    let (mut lo, mut hi) = (centre.floor() as usize, centre.floor() as usize + 1);
    let mut best = None;
    while lo >= 1 || hi <= points {
        let take_lo = lo >= 1 && (hi > points || centre - lo as f64 <= hi as f64 - centre);
        let k = if take_lo { lo } else { hi };
        if at(k - 1) <= 0.0 && at(k) > 0.0 {
            best = Some(((), theta(k - 1), theta(k)));
            break;
        }
        if take_lo {
            lo -= 1;
        } else {
            hi += 1;
        }
    }
    let (_, a, b) = best.ok_or(VortexError::NoStagnationPoint { time })?;
    let mut convergency = roots::SimpleConvergency {
        eps: 1e-13,
        max_iter: 100,
    };
    Ok(roots::find_root_brent(a, b, u, &mut convergency).unwrap_or(0.5 * (a + b)))
}

/// Thwaites' march from `stagnation` along one side (`direction` +1: increasing theta, the lower
/// side for wind along +x; -1: the upper side). Returns the angle psi from the stagnation point.
///
/// With `body` the march runs on that mapped body's physical surface: u_e = u_theta / |f'| and
/// ds = |f'| R dpsi ([`crate::MapTreatment::Exact`]); without, on the circle.
pub fn thwaites_march(
    flow: &SurfaceFlow<'_>,
    body: Option<&RivuletMap>,
    stagnation: f64,
    direction: f64,
    points: usize,
    lambda_separation: f64,
) -> Option<f64> {
    let h = TAU / points as f64;
    let body = body.filter(|map| map.relative_height() > 0.0);
    // (u_e, du_e/dpsi, metric) at psi
    let edge = |psi: f64| {
        let theta = stagnation + direction * psi;
        let (u, du) = flow.tangential(theta);
        let u = direction * u;
        match body {
            None => (u, du, 1.0),
            Some(map) => {
                let z = Complex64::from_polar(flow.radius, theta);
                let df = map.df(z);
                let metric = df.norm();
                // dm/dpsi = direction Re(conj(f') f'' i z) / |f'|
                let dmetric = direction * (df.conj() * map.d2f(z) * Complex64::i() * z).re / metric;
                (
                    u / metric,
                    du / metric - u * dmetric / (metric * metric),
                    metric,
                )
            }
        }
    };
    let (u0, du0, _) = edge(0.0);
    let mut march = ThwaitesMarch::new(h, u0, du0);
    let mut u_prev = u0;
    let mut lambda_prev = STAGNATION_LAMBDA;
    for k in 1..=points / 2 {
        let psi = h * k as f64;
        let (u, du, metric) = edge(psi);
        if u <= 0.0 {
            // the edge velocity falls back to zero: the layer separates at that stagnation point
            return Some(psi - h * u / (u - u_prev));
        }
        let lambda = march.advance_on(u, du, metric);
        if lambda < lambda_separation {
            let t = (lambda_prev - lambda_separation) / (lambda_prev - lambda);
            return Some(psi - h + t * h);
        }
        u_prev = u;
        lambda_prev = lambda;
    }
    None
}

/// Both separation points at one instant.
///
/// `rivulet_angle` is phi (clockwise from the upwind direction of the relative wind), used only
/// by the heuristic; `body` as in [`thwaites_march`].
///
/// # Errors
/// [`VortexError::NoStagnationPoint`], [`VortexError::NoSeparation`].
pub fn separation_points(
    flow: &SurfaceFlow<'_>,
    body: Option<&RivuletMap>,
    upper_rule: UpperSeparation,
    rivulet_angle: f64,
    points: usize,
    lambda_separation: f64,
    time: f64,
) -> Result<Separation> {
    let upwind = flow.incident.arg() + PI;
    let stagnation = stagnation_point(flow, upwind, points, time)?;
    // the two sides' marches are independent and sequential within: run side by side, they give
    // the same separation points as one after the other
    let (lower_psi, upper_psi) = rayon::join(
        || thwaites_march(flow, body, stagnation, 1.0, points, lambda_separation),
        || thwaites_march(flow, body, stagnation, -1.0, points, lambda_separation),
    );
    let lower_psi = lower_psi.ok_or(VortexError::NoSeparation {
        side: "lower",
        time,
    })?;
    let upper_psi = upper_psi.ok_or(VortexError::NoSeparation {
        side: "upper",
        time,
    })?;
    let lower = stagnation + lower_psi;
    let thwaites_upper = stagnation - upper_psi;
    let zeta_thwaites = wrap(upwind - thwaites_upper);
    let zeta_minus = upper_rule.zeta_minus(rivulet_angle, zeta_thwaites);
    Ok(Separation {
        stagnation,
        lower,
        upper: upwind - zeta_minus,
        zeta_plus: wrap(lower - upwind),
        zeta_minus,
        zeta_thwaites,
    })
}
