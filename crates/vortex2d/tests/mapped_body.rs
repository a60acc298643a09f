//! The flow round the mapped body done in the physical plane (`MapTreatment::Exact`), each part
//! checked against a route that does not use its formula:
//!
//! * Routh's vortex velocity against the physical plane's own limit: the regular part of
//!   dw/dz^ - Gamma / (2 pi i (z^ - z^_k)) averaged over a small ring round the vortex in the
//!   physical plane (the mean-value property), with the circle-plane points of the ring from the
//!   inverse map;
//! * the physical Thwaites march against a march written on the physical contour itself (arc
//!   length from the chords of the mapped points, u_e = |dw/dz^| from the circle plane's velocity,
//!   du_e/ds by central differences);
//! * the inverse map and f'' against f and f'.
#![allow(clippy::unwrap_used, clippy::expect_used)]

use std::f64::consts::PI;

use num_complex::Complex64;
use proptest::prelude::*;
use vortex2d::kernel::VortexSet;
use vortex2d::separation::thwaites_march;
use vortex2d::surface::SurfaceFlow;
use vortex2d::{Flow, MapTreatment, RivuletMap, VortexParams, VortexSimulation};

const RADIUS: f64 = 1.0;
const WIND: Complex64 = Complex64::new(1.0, 0.0);

fn rivulet(phi_deg: f64) -> RivuletMap {
    RivuletMap::new(RADIUS, 0.2, phi_deg.to_radians()).unwrap()
}

/// Two vortices near the rivulet at 60 degrees, point vortices (no core), in `treatment`.
fn two_vortices(treatment: MapTreatment) -> (VortexSimulation, Vec<(Complex64, f64)>) {
    let map = rivulet(60.0);
    let params = VortexParams::default()
        .with_core_radius(0.0)
        .with_map_treatment(treatment);
    let mut sim = VortexSimulation::new(params, map, Flow::new(1.0, 1.0)).unwrap();
    // 0.1 R and 0.4 R off the crest, physically
    let crest = map.f(Complex64::from_polar(RADIUS, PI - 60f64.to_radians()));
    let out = crest / crest.norm();
    let vortices = vec![
        (map.inverse(crest + out * 0.1), -0.3),
        (
            map.inverse(crest + out * 0.4 + out * Complex64::i() * 0.3),
            0.2,
        ),
    ];
    sim.add_vortices(vortices.iter().copied());
    (sim, vortices)
}

/// The physical velocity dz^/dT of vortex `k` from the physical plane's limit (module docs).
fn physical_velocity_from_the_ring(
    map: &RivuletMap,
    vortices: &[(Complex64, f64)],
    k: usize,
) -> Complex64 {
    let (positions, circulations): (Vec<_>, Vec<_>) = vortices.iter().copied().unzip();
    let set = VortexSet::new(positions, circulations, RADIUS);
    let flow = SurfaceFlow {
        radius: RADIUS,
        incident: WIND,
        vortices: &set,
    };
    let (zk, gamma) = vortices[k];
    let centre = map.f(zk);
    let (ring, points) = (1e-3, 64);
    let regular: Complex64 = (0..points)
        .map(|j| {
            let zhat = centre
                + Complex64::from_polar(ring, std::f64::consts::TAU * j as f64 / points as f64);
            let z = map.inverse(zhat);
            flow.conj_velocity(z) / map.df(z)
                - gamma / (2.0 * PI * Complex64::i() * (zhat - centre))
        })
        .sum::<Complex64>()
        / points as f64;
    regular.conj()
}

#[test]
fn routh_velocity_is_the_physical_planes_limit() {
    let (sim, vortices) = two_vortices(MapTreatment::Exact);
    let map = *sim.map();
    let circle_plane = sim.vortex_velocities_now(WIND);
    for k in 0..vortices.len() {
        let expected = physical_velocity_from_the_ring(&map, &vortices, k);
        let got = map.df(vortices[k].0) * circle_plane[k];
        assert!(
            (got - expected).norm() < 1e-9 * expected.norm(),
            "vortex {k}: Routh {got} against the ring's {expected}"
        );
    }
    // the paper's circle-plane velocity is not the physical one near the rivulet
    let (paper, _) = two_vortices(MapTreatment::CirclePlane);
    let paper_velocity = map.df(vortices[0].0) * paper.vortex_velocities_now(WIND)[0];
    let expected = physical_velocity_from_the_ring(&map, &vortices, 0);
    assert!(
        (paper_velocity - expected).norm() > 0.05 * expected.norm(),
        "the circle plane's {paper_velocity} against {expected}"
    );
}

/// Thwaites' march written on the physical contour (module docs): psi of separation.
fn march_on_the_contour(map: &RivuletMap, direction: f64, n: usize) -> f64 {
    let set = VortexSet::new(Vec::new(), Vec::new(), RADIUS);
    let flow = SurfaceFlow {
        radius: RADIUS,
        incident: WIND,
        vortices: &set,
    };
    let h = PI / n as f64;
    let point = |k: usize| Complex64::from_polar(RADIUS, PI + direction * h * k as f64);
    let zhat: Vec<Complex64> = (0..=n).map(|k| map.f(point(k))).collect();
    let speed: Vec<f64> = (0..=n)
        .map(|k| (flow.conj_velocity(point(k)) / map.df(point(k))).norm())
        .collect();
    let mut s = vec![0.0; n + 1];
    for k in 1..=n {
        s[k] = s[k - 1] + (zhat[k] - zhat[k - 1]).norm();
    }
    let mut integral = 0.0;
    let mut previous = 0.075;
    for k in 1..n {
        integral += 0.5 * (speed[k - 1].powi(5) + speed[k].powi(5)) * (s[k] - s[k - 1]);
        let gradient = (speed[k + 1] - speed[k - 1]) / (s[k + 1] - s[k - 1]);
        let lambda = 0.45 * integral * gradient / speed[k].powi(6);
        if lambda < -0.09 {
            let t = (previous + 0.09) / (previous - lambda);
            return h * (k as f64 - 1.0 + t);
        }
        previous = lambda;
    }
    f64::NAN
}

#[test]
fn thwaites_on_the_physical_surface_matches_a_march_on_the_contour() {
    let set = VortexSet::new(Vec::new(), Vec::new(), RADIUS);
    let flow = SurfaceFlow {
        radius: RADIUS,
        incident: WIND,
        vortices: &set,
    };
    for phi_deg in [30.0, 60.0, 120.0] {
        let map = rivulet(phi_deg);
        let exact = thwaites_march(&flow, Some(&map), PI, -1.0, 720, -0.09).unwrap();
        let reference = march_on_the_contour(&map, -1.0, 200_000);
        assert!(
            (exact - reference).abs() < 0.1f64.to_radians(),
            "phi {phi_deg}: {} against {} deg",
            exact.to_degrees(),
            reference.to_degrees()
        );
        let circle = thwaites_march(&flow, None, PI, -1.0, 720, -0.09).unwrap();
        eprintln!(
            "phi {phi_deg}: physical {:.3} deg, contour {:.3}, circle plane {:.3}",
            exact.to_degrees(),
            reference.to_degrees(),
            circle.to_degrees()
        );
    }
}

#[test]
fn second_derivative_of_the_map_is_the_derivative_of_f_prime() {
    let map = rivulet(60.0);
    for z in [
        Complex64::new(1.2, 0.3),
        Complex64::new(-0.6, 0.9),
        Complex64::new(0.1, -1.4),
    ] {
        let eps = 1e-5;
        let fd = (map.df(z + eps) - map.df(z - eps)) / (2.0 * eps);
        assert!(
            (fd - map.d2f(z)).norm() < 1e-8,
            "{fd} against {}",
            map.d2f(z)
        );
    }
}

proptest! {
    #[test]
    fn the_inverse_map_returns_the_point_outside_the_circle(
        phi in 0.0..std::f64::consts::TAU,
        height in 0.01..0.24f64,
        r in 1.0..5.0f64,
        theta in 0.0..std::f64::consts::TAU,
    ) {
        let map = RivuletMap::new(RADIUS, height, phi).unwrap();
        let z = Complex64::from_polar(RADIUS * r, theta);
        let back = map.inverse(map.f(z));
        prop_assert!((back - z).norm() < 1e-9 * r, "{} back to {}", z, back);
    }
}

#[test]
fn turning_the_rivulet_keeps_the_vortices_where_they_are_physically() {
    for (treatment, keeps) in [
        (MapTreatment::Exact, true),
        (MapTreatment::CirclePlane, false),
    ] {
        let (mut sim, vortices) = two_vortices(treatment);
        let before: Vec<Complex64> = vortices.iter().map(|&(z, _)| sim.map().f(z)).collect();
        sim.set_rivulet_angle(65f64.to_radians()).unwrap();
        for (v, physical) in sim.vortices().iter().zip(&before) {
            let moved = (sim.map().f(v.position) - physical).norm();
            assert_eq!(moved < 1e-12, keeps, "{treatment:?}: moved {moved}");
        }
    }
}
