//! The film equation discretised in space: conservative finite volumes on a uniform periodic
//! grid, fluxes at the cell faces, and the exact Jacobian of the discrete divergence.
//!
//! Cell i has centre theta_i = (i + 1/2) d, d = 2 pi / N, and face i+1/2 at theta = (i + 1) d.
//! At face i+1/2,
//!
//!   q = M3 / (3 mu) [ (sigma / R^3) (D1 h + D3 h) + (Pi(h_{i+1}) - Pi(h_i)) / (R d) ]
//!       + h_b^3 / (3 mu) b + h_t^2 / (2 mu) tau_a,
//!   b = -rho_w (g cos(theta) + a_x sin(theta) + a_y cos(theta)) - (1/R) dp_a/dtheta,
//!   D1 h = (h_{i+1} - h_i) / d,   D3 h = (h_{i+2} - 3 h_{i+1} + 3 h_i - h_{i-1}) / d^3,
//!
//! with a = (a_x, a_y) the section's acceleration (x downwind, y up; zero on a fixed section: in
//! the section's frame the water feels the gravity g_eff = (-a_x, -g - a_y), whose component
//! along the surface tangent (sin theta, cos theta) is the bracket), Pi the disjoining pressure of the precursor film (below), the capillary mobility M3 = (h_i^3 + h_{i+1}^3) / 2 (second order) and the driven fluxes
//! upwinded: h_b is the thickness of the cell the body force b pushes away from (h_i if b > 0,
//! else h_{i+1}), h_t likewise for the shear. b and tau_a do not depend on h, so each face's
//! upwind cell is fixed and the flux stays smooth in h. Upwinding is first order but monotone:
//! where two streams of water meet (the bottom of the section, a rivulet) the central mobility
//! grows an odd-even oscillation that empties alternate cells, the classic instability of
//! central differences at a cell Peclet number above 2, which surface tension damps only on much
//! finer grids.
//!
//! The precursor film: the liquid pressure also carries a repulsive disjoining pressure,
//! p = p_a + sigma (1/R - (h + h_thetatheta)/R^2) - Pi(h), with
//!
//!   Pi(h) = (sigma / h*) (h* / h)^6,
//!
//! as large as a capillary pressure on the scale h* where the film reaches the precursor
//! thickness h*, so a film never drains much below it (a pendant drop's capillary suction empties
//! its neighbours to zero otherwise), and negligible where h >> h*: its diffusion against
//! capillarity for mode n is 6 (h*/h)^6 R^2 / (h* h (n^2 - 1)), 5e-4 / (n^2 - 1) at h = 100 h*
//! on the paper's cable. It is purely repulsive: an attractive part (Schwartz and Eley's
//! (h*/h)^3 - (h*/h)^2, with a contact angle) makes a uniform film spinodally unstable on the
//! scale of the cable itself (measured: mode 1 of a 0.5 mm film grew at 3.5e-3 1/s), which is
//! not the physics this model is for. The water between rivulets is thus a wetted film of about
//! h*, and the model says nothing about contact lines or dewetting.
//!
//! dh_i/dt = -(q_{i+1/2} - q_{i-1/2}) / (R d). Every face flux enters two
//! cells with opposite signs, so the discrete water content sum_i h_i R d is conserved exactly
//! (to the rounding of the sums), and so is it by every Newton update (the Jacobian's columns
//! sum to zero).

use crate::banded::CyclicPentadiagonal;
use crate::loading::AirLoading;
use crate::params::FilmParams;

/// The face data that does not depend on h: the body force b and the shear tau_a at each face.
#[derive(Debug, Clone)]
pub(crate) struct Faces {
    /// b at face i+1/2, Pa/m (gravity along the surface and the air's pressure gradient).
    pub(crate) body: Vec<f64>,
    /// tau_a at face i+1/2, Pa.
    pub(crate) shear: Vec<f64>,
    /// sigma / R^3, Pa/m^2: the capillary factor.
    capillary: f64,
    /// The precursor thickness h*, m, and the disjoining pressure's scale sigma / h*, Pa.
    precursor: f64,
    disjoining_scale: f64,
    /// 1 / (3 mu), 1 / (2 mu).
    inv_3mu: f64,
    inv_2mu: f64,
    /// The cell width d, rad, and R d, m.
    d: f64,
    r_d: f64,
}

/// The angle of the centre of cell `i` of `n`, rad.
pub(crate) fn cell_centre(i: usize, n: usize) -> f64 {
    (i as f64 + 0.5) * std::f64::consts::TAU / n as f64
}

impl Faces {
    /// The faces of `n` cells under `loading` on a section accelerating at `acceleration`
    /// (a_x, a_y), m/s^2.
    pub(crate) fn new(
        params: &FilmParams,
        loading: &dyn AirLoading,
        acceleration: [f64; 2],
        n: usize,
        precursor: f64,
    ) -> Self {
        let d = std::f64::consts::TAU / n as f64;
        let [a_x, a_y] = acceleration;
        let (body, shear) = (0..n)
            .map(|i| {
                let theta = (i as f64 + 1.0) * d;
                let (sin, cos) = theta.sin_cos();
                let gravity = -params.water_density * ((params.gravity + a_y) * cos + a_x * sin);
                (
                    gravity - loading.pressure_gradient(theta) / params.radius,
                    loading.wall_shear(theta),
                )
            })
            .unzip();
        Self {
            body,
            shear,
            capillary: params.surface_tension / params.radius.powi(3),
            precursor,
            disjoining_scale: params.surface_tension / precursor,
            inv_3mu: 1.0 / (3.0 * params.viscosity),
            inv_2mu: 1.0 / (2.0 * params.viscosity),
            d,
            r_d: params.radius * d,
        }
    }

    fn n(&self) -> usize {
        self.body.len()
    }

    /// The surface's pressure gradient at face i+1/2: (sigma/R^3)(D1 h + D3 h) plus the
    /// disjoining term (Pi(h_{i+1}) - Pi(h_i)) / (R d), Pa/m.
    fn capillary_gradient(&self, h: &[f64], i: usize) -> f64 {
        let n = self.n();
        let (hm, h0, h1, h2) = (h[(i + n - 1) % n], h[i], h[(i + 1) % n], h[(i + 2) % n]);
        let d1 = (h1 - h0) / self.d;
        let d3 = (h2 - 3.0 * h1 + 3.0 * h0 - hm) / self.d.powi(3);
        self.capillary * (d1 + d3) + (self.disjoining(h1) - self.disjoining(h0)) / self.r_d
    }

    /// Pi(h), Pa.
    fn disjoining(&self, h: f64) -> f64 {
        self.disjoining_scale * (self.precursor / h).powi(6)
    }

    /// dPi/dh, Pa/m.
    fn disjoining_slope(&self, h: f64) -> f64 {
        -6.0 * self.disjoining(h) / h
    }

    /// The upwind cell of face i+1/2 for a push of sign `push`: 0 for cell i, 1 for cell i+1.
    fn upwind(push: f64) -> usize {
        usize::from(push < 0.0)
    }

    /// The face fluxes q_{i+1/2}, m^2/s.
    pub(crate) fn fluxes(&self, h: &[f64]) -> Vec<f64> {
        let n = self.n();
        (0..n)
            .map(|i| {
                let pair = [h[i], h[(i + 1) % n]];
                let m3 = 0.5 * (pair[0].powi(3) + pair[1].powi(3));
                let hb = pair[Self::upwind(self.body[i])];
                let ht = pair[Self::upwind(self.shear[i])];
                m3 * self.inv_3mu * self.capillary_gradient(h, i)
                    + hb.powi(3) * self.inv_3mu * self.body[i]
                    + ht * ht * self.inv_2mu * self.shear[i]
            })
            .collect()
    }

    /// dh_i/dt = -(q_{i+1/2} - q_{i-1/2}) / (R d), m/s.
    pub(crate) fn rate(&self, h: &[f64]) -> Vec<f64> {
        let q = self.fluxes(h);
        let n = self.n();
        (0..n)
            .map(|i| -(q[i] - q[(i + n - 1) % n]) / self.r_d)
            .collect()
    }

    /// The Jacobian of `rate` at `h`, scaled by `-factor` and with `diagonal` added:
    /// diagonal I - factor d(rate)/dh (the implicit step's matrix for factor = Delta t).
    pub(crate) fn step_matrix(&self, h: &[f64], factor: f64, diagonal: f64) -> CyclicPentadiagonal {
        let n = self.n();
        let mut a = CyclicPentadiagonal::zeros(n);
        let c = self.capillary;
        let (d, d3) = (self.d, self.d.powi(3));
        for i in 0..n {
            // dq_{i+1/2}/dh_{i+k}, k = -1..=2
            let pair = [h[i], h[(i + 1) % n]];
            let m3 = 0.5 * (pair[0].powi(3) + pair[1].powi(3));
            let gradient = self.capillary_gradient(h, i);
            let cap = m3 * self.inv_3mu * c;
            let mut dq = [
                -cap / d3,
                1.5 * pair[0] * pair[0] * self.inv_3mu * gradient + cap * (-1.0 / d + 3.0 / d3)
                    - m3 * self.inv_3mu * self.disjoining_slope(pair[0]) / self.r_d,
                1.5 * pair[1] * pair[1] * self.inv_3mu * gradient
                    + cap * (1.0 / d - 3.0 / d3)
                    + m3 * self.inv_3mu * self.disjoining_slope(pair[1]) / self.r_d,
                cap / d3,
            ];
            let (ub, ut) = (Self::upwind(self.body[i]), Self::upwind(self.shear[i]));
            dq[1 + ub] += 3.0 * pair[ub] * pair[ub] * self.inv_3mu * self.body[i];
            dq[1 + ut] += 2.0 * pair[ut] * self.inv_2mu * self.shear[i];
            // q_{i+1/2} leaves cell i (rate -q / (R d)) and enters cell i+1 (+q / (R d))
            let scale = factor / self.r_d;
            let into = (i + 1) % n;
            for (k, &dqk) in dq.iter().enumerate() {
                let offset = k as isize - 1; // the h index is i + offset
                a.add(i, offset, scale * dqk);
                a.add(into, offset - 1, -scale * dqk);
            }
        }
        for i in 0..n {
            a.add(i, 0, diagonal);
        }
        a
    }
}
