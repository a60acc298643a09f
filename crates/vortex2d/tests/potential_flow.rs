//! Potential-flow checks: the map, d'Alembert, the Munk moment, the surface velocity, Thwaites.
#![allow(clippy::unwrap_used, clippy::expect_used, clippy::panic)]

use std::f64::consts::PI;

use num_complex::Complex64;
use vortex2d::kernel::VortexSet;
use vortex2d::loads::{contour_integrals, munk_moment};
use vortex2d::separation::{stagnation_point, thwaites_march};
use vortex2d::surface::{Quadrature, SurfaceFlow};
use vortex2d::{RivuletMap, VortexError};

const R: f64 = 0.09;

#[test]
fn map_geometry_and_validity() {
    let map = RivuletMap::new(R, 0.2, 40f64.to_radians()).unwrap();
    let direction = Complex64::from_polar(1.0, PI - 40f64.to_radians());
    // the rivulet tip stands h_r R off the circle in the direction of phi
    let tip = map.f(direction * R);
    assert!((tip - direction * (1.2 * R)).norm() < 1e-14);
    for z in map.critical_points() {
        assert!(z.norm() < R && map.df(z).norm() < 1e-12);
    }
    assert!(map.pole().norm() < R);
    // f' by finite differences
    let z = Complex64::new(0.03, 0.11);
    let h = 1e-7;
    let fd = (map.f(z + h) - map.f(z - h)) / (2.0 * h);
    assert!((fd - map.df(z)).norm() < 1e-7);
    // b + sqrt(a h_r) >= 1 puts a zero of f' on or outside the circle
    assert!(matches!(
        RivuletMap::new(R, 0.25, 0.5),
        Err(VortexError::InvalidMap { .. })
    ));
    assert!(matches!(
        RivuletMap::new(R, -0.1, 0.5),
        Err(VortexError::InvalidParameter { .. })
    ));
    assert_eq!(RivuletMap::new(R, 0.0, 1.0).unwrap().f(z), z);
    assert_eq!(map.contour(64).len(), 64);
}

#[test]
fn dalembert_and_munk_without_vortices() {
    let none = VortexSet::default();
    // The trapezoidal rule converges like (b + sqrt(a h_r))^N: the zeros of f' approach the circle.
    let quadrature = Quadrature::new(R, 2048);
    let rho = 1.293;
    for (h_r, phi_deg) in [
        (0.0, 0.0),
        (0.1, 45.0),
        (0.2, 40.0),
        (0.2, 100.0),
        (0.22, 10.0),
    ] {
        let map = RivuletMap::new(R, h_r, f64::to_radians(phi_deg)).unwrap();
        for wind in [Complex64::new(10.5, 0.0), Complex64::from_polar(8.0, 0.3)] {
            let flow = SurfaceFlow {
                radius: R,
                incident: wind,
                vortices: &none,
            };
            let c = contour_integrals(&map, &flow, &quadrature);
            let scale = rho * wind.norm_sqr() * R;
            assert!(
                (c.blasius * rho).norm() < 1e-10 * scale,
                "d'Alembert h_r {h_r} phi {phi_deg}: {}",
                c.blasius
            );
            let munk = munk_moment(&map, wind, rho);
            assert!(
                (-rho * c.m1 - munk).abs() < 1e-10 * scale * R,
                "h_r {h_r}: {} vs {munk}",
                -rho * c.m1
            );
            assert!(c.bound_circulation.abs() < 1e-12 * wind.norm() * R);
        }
    }
    // the plain cylinder has no moment; the rivulet at 45 degrees the largest
    let m = |phi: f64| {
        munk_moment(
            &RivuletMap::new(R, 0.2, phi).unwrap(),
            Complex64::new(10.0, 0.0),
            rho,
        )
    };
    assert!(m(0.0).abs() < 1e-12 && (m(PI / 4.0).abs() - m(PI / 8.0).abs()) > 0.0);
}

#[test]
fn surface_velocity_of_the_plain_cylinder() {
    let none = VortexSet::default();
    let u = 7.0;
    let flow = SurfaceFlow {
        radius: R,
        incident: Complex64::new(u, 0.0),
        vortices: &none,
    };
    for k in 0..36 {
        let theta = 2.0 * PI * k as f64 / 36.0;
        let (ut, dut) = flow.tangential(theta);
        assert!((ut + 2.0 * u * theta.sin()).abs() < 1e-12, "{theta}");
        assert!((dut + 2.0 * u * theta.cos()).abs() < 1e-12);
    }
}

#[test]
fn the_slip_velocity_alone_is_the_first_half_of_the_tangential_pair_to_the_bit() {
    // a few vortices near the surface, so the vortex sums are not trivial
    let positions = vec![
        Complex64::from_polar(1.2 * R, 0.3),
        Complex64::from_polar(1.5 * R, 2.0),
        Complex64::from_polar(2.5 * R, -1.1),
    ];
    let vortices = VortexSet::new(positions, vec![0.4, -0.7, 1.3], R);
    let flow = SurfaceFlow {
        radius: R,
        incident: Complex64::new(9.0, 1.5),
        vortices: &vortices,
    };
    for k in 0..72 {
        let theta = 2.0 * PI * k as f64 / 72.0;
        assert_eq!(
            flow.slip_velocity(theta).to_bits(),
            flow.tangential(theta).0.to_bits(),
            "{theta}"
        );
    }
}

/// I(psi) = integral_0^psi sin^5 = 8/15 - cos + (2/3) cos^3 - (1/5) cos^5.
fn sine_fifth_integral(psi: f64) -> f64 {
    let c = psi.cos();
    -c + 2.0 / 3.0 * c.powi(3) - c.powi(5) / 5.0 + 8.0 / 15.0
}

/// lambda(psi) for u_e = 2 U sin(psi), in closed form: 0.45 cos(psi) I(psi) / sin^6(psi).
fn exact_lambda(psi: f64) -> f64 {
    0.45 * psi.cos() * sine_fifth_integral(psi) / psi.sin().powi(6)
}

#[test]
fn thwaites_separates_at_103_1_degrees_in_potential_flow() {
    // reference: the root of the closed form, by bisection
    let (mut lo, mut hi) = (1.6f64, 2.0f64);
    for _ in 0..100 {
        let mid = 0.5 * (lo + hi);
        if exact_lambda(mid) > -0.09 {
            lo = mid;
        } else {
            hi = mid;
        }
    }
    let exact = lo.to_degrees();
    assert!((exact - 103.1).abs() < 0.05, "closed form gives {exact}");
    assert!(
        (exact_lambda(0.05) - 0.075).abs() < 2e-3,
        "{}",
        exact_lambda(0.05)
    );
    let none = VortexSet::default();
    for wind in [Complex64::new(10.0, 0.0), Complex64::from_polar(3.0, 1.0)] {
        let flow = SurfaceFlow {
            radius: R,
            incident: wind,
            vortices: &none,
        };
        let stagnation = stagnation_point(&flow, wind.arg() + PI, 720, 0.0).unwrap();
        assert!((stagnation - (wind.arg() + PI)).abs() < 1e-10);
        for direction in [1.0, -1.0] {
            let psi = thwaites_march(&flow, None, stagnation, direction, 720, -0.09)
                .unwrap()
                .to_degrees();
            assert!((psi - exact).abs() < 0.05, "march: {psi} vs {exact}");
        }
    }
    // coarser marches converge to it
    let flow = SurfaceFlow {
        radius: R,
        incident: Complex64::new(1.0, 0.0),
        vortices: &none,
    };
    let error = |n| {
        (thwaites_march(&flow, None, PI, 1.0, n, -0.09)
            .unwrap()
            .to_degrees()
            - exact)
            .abs()
    };
    assert!(error(90) > error(360) && error(360) > error(1440));
}

#[test]
fn rivulet_angle_conventions_agree_with_the_map() {
    use vortex2d::RivuletAngle;
    let r = 0.09;
    for phi_deg in [0.0f64, 30.0, 90.0, 150.0] {
        let phi = phi_deg.to_radians();
        // the bump of the map points along the polar angle pi - phi
        let map = RivuletMap::new(r, 0.2, phi).unwrap();
        let polar = RivuletAngle(phi).polar();
        assert!((map.pole().arg() - vortex2d::separation::wrap(polar)).abs() < 1e-12);
        // in a wind along +x the relative angle is phi itself
        let along_x = RivuletAngle(phi).relative_to(Complex64::new(10.0, 0.0));
        assert!((along_x - phi).abs() < 1e-12, "{phi_deg}: {along_x}");
        // a wind turned by +beta (counter-clockwise) moves its upwind side the same way, so the
        // rivulet's clockwise angle from it grows by beta
        let beta = 0.1;
        let turned = RivuletAngle(phi).relative_to(Complex64::from_polar(10.0, beta));
        assert!((turned - vortex2d::separation::wrap(phi + beta)).abs() < 1e-12);
    }
}

/// theta~^2 = theta_m^2 U / (nu R) for u_e = 2 U sin(psi), in closed form: 0.225 I(psi) / sin^6.
fn exact_scaled_thickness_squared(psi: f64) -> f64 {
    0.225 * sine_fifth_integral(psi) / psi.sin().powi(6)
}

/// c_f sqrt(Re_D) of Thwaites' method for u_e = 2 U sin(psi), from the closed forms.
fn exact_shear_parameter(psi: f64) -> f64 {
    let correlation = (exact_lambda(psi) + 0.09).max(0.0).powf(0.62);
    2.0 * std::f64::consts::SQRT_2 * 2.0 * psi.sin() * correlation
        / exact_scaled_thickness_squared(psi).sqrt()
}

#[test]
fn thwaites_wall_shear_matches_its_closed_form_and_the_hiemenz_solution() {
    use vortex2d::boundary_layer::{
        STAGNATION_LAMBDA, shear_at, shear_correlation, thwaites_profile, wall_shear,
    };
    let none = VortexSet::default();
    let speed = 10.0;
    let flow = SurfaceFlow {
        radius: R,
        incident: Complex64::new(speed, 0.0),
        vortices: &none,
    };
    let worst = |n: usize| {
        let profile = thwaites_profile(&flow, PI, 1.0, n, PI, speed);
        // the profile ends at separation (103.1 degrees), within one step
        let end = profile.last().unwrap().psi.to_degrees();
        assert!(
            end <= 103.1 && end > 103.1 - 360.0 / n as f64 - 0.05,
            "{end}"
        );
        (10..=100)
            .step_by(5)
            .map(|degrees| {
                let psi = f64::from(degrees).to_radians();
                let exact = exact_shear_parameter(psi);
                (shear_at(&profile, psi) - exact).abs() / exact
            })
            .fold(0.0, f64::max)
    };
    // the angles are grid points at 720 and 1440 points (every 0.5 and 0.25 degrees): the error
    // is the end-corrected trapezoidal rule's, fourth order
    let (coarse, fine) = (worst(720), worst(1440));
    assert!(coarse < 1e-4, "{coarse}");
    assert!(fine < 0.15 * coarse, "{coarse} -> {fine}");
    // at the stagnation point, against the exact (Hiemenz) solution: for u_e = a x,
    // tau_w = 1.232588 mu a x sqrt(a / nu), so with a = 2 U / R, c_f sqrt(Re_D) = 9.8607 psi,
    // where Thwaites (lambda = 0.075, theta~^2 = 0.075 U / a) gives
    // 2 sqrt(2) 2 l(0.075) / sqrt(0.0375) psi = 9.5587 psi: 3.1 % low, the method's known
    // accuracy there
    let thwaites = 2.0 * std::f64::consts::SQRT_2 * 2.0 * shear_correlation(STAGNATION_LAMBDA)
        / 0.0375f64.sqrt();
    let hiemenz = 8.0 * 1.232_588;
    assert!(
        (thwaites / hiemenz - 0.96937).abs() < 1e-4,
        "{}",
        thwaites / hiemenz
    );
    let profile = thwaites_profile(&flow, PI, 1.0, 2880, PI, speed);
    let psi = 3f64.to_radians();
    let slope = shear_at(&profile, psi) / psi.sin();
    assert!(
        (slope / thwaites - 1.0).abs() < 2e-3,
        "{slope} vs {thwaites}"
    );
    // pascals: c_f sqrt(Re_D) q / sqrt(Re_D)
    let tau = wall_shear(2.0, 1.2, 1.5e-5, 10.0, 0.2);
    let expected = 2.0 * 0.5 * 1.2 * 100.0 / (10.0f64 * 0.2 / 1.5e-5).sqrt();
    assert!((tau - expected).abs() < 1e-12 * expected);
}
