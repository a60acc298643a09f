//! The laminar boundary layer by Thwaites' method: the momentum thickness, the pressure-gradient
//! parameter and the wall shear upstream of separation.
//!
//! Marching from the front stagnation point along a side, edge velocity u_e(s), arc length s =
//! R psi, kinematic viscosity nu (Thwaites 1949):
//!
//!   theta_m^2 = 0.45 nu u_e^-6 integral_0^s u_e^5 ds,   lambda = (theta_m^2 / nu) du_e/ds,
//!   tau_w = mu u_e l(lambda) / theta_m,   l(lambda) = (lambda + 0.09)^0.62,
//!
//! the shear correlation l being White's fit to Thwaites' tabulated function (zero at the
//! separation value lambda = -0.09). In the units of the flow (U the reference speed, D = 2R,
//! Re_D = U D / nu), theta_m^2 = (nu R / U) theta~^2 with theta~^2 = 0.45 U u_e^-6 integral u_e^5
//! dpsi, and the skin-friction coefficient c_f = tau_w / (1/2 rho U^2) scales as Re_D^-1/2:
//!
//!   c_f sqrt(Re_D) = 2 sqrt(2) (u_e / U) l(lambda) / theta~,
//!
//! a number that does not depend on the Reynolds number; [`LayerPoint::shear_parameter`] is it,
//! and [`wall_shear`] turns it into pascals. At the stagnation point (u_e = a psi) the march gives
//! lambda = 0.075 and theta~^2 = 0.075 U / a, and c_f vanishes linearly in psi.
//!
//! The integral is accumulated on steps of 2 pi / N by the trapezoidal rule with its
//! Euler-Maclaurin end correction (fourth order; [`ThwaitesMarch`]) and du_e/dpsi is the analytic
//! derivative of the surface velocity. The separation search of [`crate::separation`] runs on the
//! same one-step march without the correction (the model as it was calibrated and converged: at
//! the separation angle the correction is below 1e-4 of the integral for N = 720).

use crate::surface::SurfaceFlow;

/// lambda at the stagnation point (the limit of the march as u_e -> a psi).
pub const STAGNATION_LAMBDA: f64 = 0.075;

/// Thwaites' shear correlation l(lambda) = (lambda + 0.09)^0.62, zero at and below separation.
pub fn shear_correlation(lambda: f64) -> f64 {
    (lambda + 0.09).max(0.0).powf(0.62)
}

/// The running integral of Thwaites' march: one step at a time, separate from the loops that
/// drive it (the separation search, the wall-shear profile).
///
/// [`ThwaitesMarch::advance`] gives lambda on the trapezoidal integral (the model's separation
/// search, second order); [`ThwaitesMarch::corrected`] adds the Euler-Maclaurin end correction
/// -(h^2 / 12) [(u^5)'(psi) - (u^5)'(0)], which makes the integral fourth order. The correction
/// matters near the stagnation point, where u_e^5 grows like psi^5 and the trapezoidal integral
/// over the first k steps is wrong by about 2.5 / k^2 of itself.
#[derive(Debug, Clone, Copy)]
pub struct ThwaitesMarch {
    /// integral_0^psi u_e^5 m dpsi by the trapezoidal rule, (m/s)^5 (m the metric ds / R dpsi).
    integral: f64,
    /// u_e at the last point, m/s.
    previous_speed: f64,
    /// The metric at the last point (1 on the circle).
    previous_metric: f64,
    /// (u_e^5)' = 5 u_e^4 du_e/dpsi at the first point.
    start_slope: f64,
    /// The step, rad.
    step: f64,
}

/// Thwaites' quantities at one point of a march.
#[derive(Debug, Clone, Copy, PartialEq)]
pub struct ThwaitesValues {
    /// lambda.
    pub lambda: f64,
    /// theta~^2 = theta_m^2 U / (nu R).
    pub scaled_momentum_thickness_squared: f64,
}

impl ThwaitesMarch {
    /// A march on steps of `step` radians from a point of edge speed `speed` (zero at a
    /// stagnation point) and gradient `gradient` = du_e/dpsi.
    pub fn new(step: f64, speed: f64, gradient: f64) -> Self {
        Self {
            integral: 0.0,
            previous_speed: speed,
            previous_metric: 1.0,
            start_slope: 5.0 * speed.powi(4) * gradient,
            step,
        }
    }

    /// Advance one step to a point of edge speed `speed` > 0 and gradient `gradient` (m/s per
    /// radian); returns lambda there on the trapezoidal integral.
    pub fn advance(&mut self, speed: f64, gradient: f64) -> f64 {
        self.advance_on(speed, gradient, 1.0)
    }

    /// [`Self::advance`] on a surface whose arc length is ds = `metric` R dpsi (the physical
    /// surface of a mapped body: metric |f'|): lambda = 0.45 u_e^-6 (integral u_e^5 m dpsi)
    /// (du_e/dpsi) / m, with `speed` and `gradient` the physical u_e and du_e/dpsi. (At the
    /// stagnation point u_e = 0, so the first point's metric does not enter.)
    pub fn advance_on(&mut self, speed: f64, gradient: f64, metric: f64) -> f64 {
        self.integral += 0.5
            * self.step
            * (self.previous_speed.powi(5) * self.previous_metric + speed.powi(5) * metric);
        self.previous_speed = speed;
        self.previous_metric = metric;
        0.45 * self.integral * gradient / (speed.powi(6) * metric)
    }

    /// lambda and theta~^2 at the last point (of edge speed `speed` and gradient `gradient`, as
    /// given to the last [`ThwaitesMarch::advance`]) on the end-corrected integral, for the
    /// reference speed `reference`.
    pub fn corrected(&self, speed: f64, gradient: f64, reference: f64) -> ThwaitesValues {
        let slope = 5.0 * speed.powi(4) * gradient;
        let integral = self.integral - self.step * self.step / 12.0 * (slope - self.start_slope);
        let scaled = integral / speed.powi(6);
        ThwaitesValues {
            lambda: 0.45 * scaled * gradient,
            scaled_momentum_thickness_squared: 0.45 * reference * scaled,
        }
    }
}

/// One point of a boundary-layer profile.
#[derive(Debug, Clone, Copy, PartialEq)]
pub struct LayerPoint {
    /// Angle from the front stagnation point along the side, rad.
    pub psi: f64,
    /// Edge speed u_e, m/s.
    pub edge_speed: f64,
    /// Thwaites' lambda.
    pub lambda: f64,
    /// theta_m / sqrt(nu R / U): the momentum thickness in viscous units of the flow.
    pub scaled_momentum_thickness: f64,
    /// c_f sqrt(Re_D) (module docs), >= 0; zero at the stagnation point and at separation.
    pub shear_parameter: f64,
}

/// The wall shear in Pa of a shear parameter c_f sqrt(Re_D), for air of `density` (kg/m^3) and
/// kinematic viscosity `viscosity` (m^2/s) at the reference speed `speed` (m/s) round a cylinder
/// of diameter `diameter` (m): tau_w = (c_f sqrt(Re_D)) (1/2 rho U^2) / sqrt(U D / nu).
pub fn wall_shear(
    shear_parameter: f64,
    density: f64,
    viscosity: f64,
    speed: f64,
    diameter: f64,
) -> f64 {
    let reynolds = speed * diameter / viscosity;
    shear_parameter * 0.5 * density * speed * speed / reynolds.sqrt()
}

/// Thwaites' profile from `stagnation` (polar angle, rad) along one side (`direction` +1:
/// increasing polar angle; -1: decreasing), on steps of 2 pi / `points`, up to `until` radians
/// from the stagnation point or to where lambda falls below -0.09 or u_e to zero, whichever comes
/// first; the first point is the stagnation point itself. `reference` is the speed U of the
/// scaled quantities.
pub fn thwaites_profile(
    flow: &SurfaceFlow<'_>,
    stagnation: f64,
    direction: f64,
    points: usize,
    until: f64,
    reference: f64,
) -> Vec<LayerPoint> {
    let h = std::f64::consts::TAU / points as f64;
    let edge = |psi: f64| {
        let (u, du) = flow.tangential(stagnation + direction * psi);
        (direction * u, du)
    };
    let (u0, du0) = edge(0.0);
    let mut march = ThwaitesMarch::new(h, u0, du0);
    let mut profile = vec![LayerPoint {
        psi: 0.0,
        edge_speed: u0.max(0.0),
        lambda: STAGNATION_LAMBDA,
        scaled_momentum_thickness: 0.0,
        shear_parameter: 0.0,
    }];
    for k in 1..=points / 2 {
        let psi = h * k as f64;
        if psi > until {
            break;
        }
        let (u, du) = edge(psi);
        if u <= 0.0 {
            break;
        }
        march.advance(u, du);
        let values = march.corrected(u, du, reference);
        if values.lambda < -0.09 {
            break;
        }
        let thickness = values.scaled_momentum_thickness_squared.sqrt();
        profile.push(LayerPoint {
            psi,
            edge_speed: u,
            lambda: values.lambda,
            scaled_momentum_thickness: thickness,
            shear_parameter: 2.0
                * std::f64::consts::SQRT_2
                * (u / reference)
                * shear_correlation(values.lambda)
                / thickness,
        });
    }
    profile
}

/// The shear parameter of `profile` at `psi` radians from its stagnation point: linear between
/// its points, zero beyond its last point (the separated region, where the laminar layer's shear
/// is not modelled).
pub fn shear_at(profile: &[LayerPoint], psi: f64) -> f64 {
    let Some(last) = profile.last() else {
        return 0.0;
    };
    if psi > last.psi || psi < 0.0 {
        return 0.0;
    }
    let k = profile.partition_point(|p| p.psi <= psi);
    if k == 0 || k >= profile.len() {
        return last.shear_parameter;
    }
    let (a, b) = (profile[k - 1], profile[k]);
    let t = (psi - a.psi) / (b.psi - a.psi);
    a.shear_parameter + t * (b.shear_parameter - a.shear_parameter)
}
