//! The detached vortices' decay and cancellation ([`vortex2d::ShearLayer::Decay`] and
//! [`vortex2d::ShearLayer::Cancellation`]): the circulation each takes away, booked in the
//! circulation budget, and the loads it makes, the same by the library's route and the surface
//! pressure's (docs/vortex2d.md, "The shear-layer model").
#![allow(clippy::unwrap_used, clippy::expect_used, clippy::panic)]

use num_complex::Complex64;
use vortex2d::pressure::PressureSampler;
use vortex2d::{
    Flow, RivuletMap, ShearLayer, VortexError, VortexKind, VortexParams, VortexSimulation, driver,
};

const DENSITY: f64 = 1.293;
const SPEED: f64 = 10.5;
const RADIUS: f64 = 0.09;

/// Three free vortices behind the body (of both signs, net +0.2 m^2/s), as detached vortices.
fn free_vortices() -> [(Complex64, f64); 3] {
    [
        (Complex64::new(1.3 * RADIUS, 0.6 * RADIUS), -1.5),
        (Complex64::new(1.5 * RADIUS, -0.5 * RADIUS), 1.1),
        (Complex64::new(1.2 * RADIUS, -0.45 * RADIUS), 0.6),
    ]
}

fn free_flow(body: RivuletMap, layer: ShearLayer, time_step: f64) -> VortexSimulation {
    let params = VortexParams::plain_cylinder()
        .with_shedding(false)
        .with_time_step(time_step)
        .with_startup_duration(0.0)
        .with_surface_points(1024)
        .with_shear_layer(layer);
    let mut sim = VortexSimulation::new(params, body, Flow::new(DENSITY, SPEED)).unwrap();
    sim.add_vortices(free_vortices());
    sim
}

/// The largest per-step differences, library against surface pressure, of the force and the
/// torque coefficients over 20 steps, and the largest change the decay makes to the force.
fn route_gaps(body: RivuletMap, layer: ShearLayer, time_step: f64, points: usize) -> [f64; 3] {
    let wind = Complex64::new(SPEED, 0.0);
    let q = 0.5 * DENSITY * SPEED * SPEED * 2.0 * RADIUS;
    let mut sim = free_flow(body, layer, time_step);
    let mut lossless = free_flow(body, ShearLayer::Lossless, time_step);
    let mut sampler = PressureSampler::new(&body, points, SPEED).unwrap();
    let mut gaps = [0.0_f64; 3];
    for _ in 0..20 {
        let out = sim.step(wind).unwrap();
        let plain = lossless.step(wind).unwrap();
        let (cp, pressure) = sampler.instantaneous(&sim);
        let library = out.loads.force / q;
        let torque = out.loads.torque / (q * 2.0 * RADIUS);
        gaps[0] = gaps[0].max((library - pressure).norm());
        gaps[1] = gaps[1].max((torque - sampler.torque_of(&cp)).abs());
        gaps[2] = gaps[2].max((library - plain.loads.force / q).norm());
    }
    gaps
}

/// A fast decay (T = 0.5 R/U: dGamma/dT of 2 Gamma U/R) makes a force of order one (0.8 to 1.6
/// in C_F here), and both routes see the same one: its potential's cut is counted at the wall
/// point beneath each vortex (decay) or closed in the fluid (cancellation) alike by the contour
/// integrals and the pressure. What is left is discretisation: first order in Delta T, and for
/// the decay the pressure's trapezoidal rule across the jump its cut makes at the wall (measured:
/// 0.0074 and 0.0026 for the decay, 0.0026 and 0.0013 for the cancellation, at the two levels).
#[test]
fn a_decaying_or_cancelling_wake_has_the_surface_pressure_force_and_torque() {
    for relative_height in [0.0, 0.2] {
        let body = RivuletMap::new(RADIUS, relative_height, 1.0).unwrap();
        for layer in [
            ShearLayer::Decay {
                e_folding_time: 0.5,
            },
            ShearLayer::Cancellation {
                e_folding_time: 0.5,
            },
        ] {
            let coarse = route_gaps(body, layer, 0.005, 2048);
            let fine = route_gaps(body, layer, 0.0025, 8192);
            let case = format!("h_r {relative_height}, {layer:?}: {coarse:?} -> {fine:?}");
            assert!(fine[0] < 3e-3 && fine[1] < 3e-3, "{case}");
            assert!(fine[0] < 0.6 * coarse[0], "{case}");
            // the decay's share of the force is large, so the agreement means something
            assert!(fine[2] > 0.3, "{case}");
        }
    }
}

#[test]
fn each_detached_vortex_decays_at_the_rate_and_the_budget_closes() {
    let body = RivuletMap::new(RADIUS, 0.0, 0.0).unwrap();
    let wind = Complex64::new(SPEED, 0.0);
    let mut sim = free_flow(
        body,
        ShearLayer::Decay {
            e_folding_time: 2.0,
        },
        0.005,
    );
    let steps = 40;
    let mut decayed = 0.0;
    for _ in 0..steps {
        decayed += sim.step(wind).unwrap().budget.decayed;
    }
    let kept = (-0.005 * steps as f64 / 2.0).exp();
    for (v, (_, start)) in sim.vortices().iter().zip(free_vortices()) {
        assert!(
            (v.circulation - start * kept).abs() < 1e-12 * start.abs(),
            "{} against {}",
            v.circulation,
            start * kept
        );
    }
    let net: f64 = free_vortices().iter().map(|(_, g)| g).sum();
    assert!((decayed - net * (1.0 - kept)).abs() < 1e-12);
    let budget = sim.circulation_budget();
    assert!((budget.decayed - decayed).abs() < 1e-12);
}

#[test]
fn cancellation_takes_equal_amounts_of_each_sign_and_keeps_the_net_circulation() {
    let body = RivuletMap::new(RADIUS, 0.0, 0.0).unwrap();
    let wind = Complex64::new(SPEED, 0.0);
    let mut sim = free_flow(
        body,
        ShearLayer::Cancellation {
            e_folding_time: 2.0,
        },
        0.005,
    );
    let totals = |sim: &VortexSimulation| {
        sim.vortices().iter().fold((0.0, 0.0), |(p, n), v| {
            if v.circulation > 0.0 {
                (p + v.circulation, n)
            } else {
                (p, n - v.circulation)
            }
        })
    };
    let factor = (-0.005_f64 / 2.0).exp();
    for _ in 0..40 {
        let (p0, n0) = totals(&sim);
        let out = sim.step(wind).unwrap();
        let (p1, n1) = totals(&sim);
        let cancelled = (1.0 - factor) * p0.min(n0);
        assert!((p0 - p1 - cancelled).abs() < 1e-12, "{p0} -> {p1}");
        assert!((n0 - n1 - cancelled).abs() < 1e-12, "{n0} -> {n1}");
        assert!(out.budget.decayed.abs() < 1e-12);
    }
    // the two positive vortices keep their ratio: each loses its share of its sign's total
    let v = sim.vortices();
    assert!((v[1].circulation / v[2].circulation - 1.1 / 0.6).abs() < 1e-12);
}

/// With shedding, only the detached vortices decay: the attached sheets keep what they were born
/// with, and the budget closes to rounding.
#[test]
fn attached_sheets_do_not_decay_and_the_shedding_budget_closes() {
    let body = RivuletMap::new(RADIUS, 0.0, 0.0).unwrap();
    let wind = Complex64::new(SPEED, 0.0);
    for layer in [
        ShearLayer::Decay {
            e_folding_time: 10.0,
        },
        ShearLayer::Cancellation {
            e_folding_time: 10.0,
        },
    ] {
        let params = VortexParams::paper_step()
            .with_plain_cylinder()
            .with_shear_layer(layer);
        let mut sim = VortexSimulation::new(params, body, Flow::new(DENSITY, SPEED)).unwrap();
        let mut shed = Vec::new();
        let mut decayed = 0.0;
        driver::run_fixed(&mut sim, wind, DENSITY, 400, |o| {
            shed.push(o.shed);
            decayed += o.budget.decayed;
        })
        .unwrap();
        let mut sheet_vortices = 0;
        for v in sim.vortices() {
            if let VortexKind::Sheet { side, .. } = v.kind {
                let at_birth = shed[v.born as usize][usize::from(side == vortex2d::Side::Lower)];
                assert_eq!(v.circulation.to_bits(), at_birth.to_bits(), "{layer:?}");
                sheet_vortices += 1;
            }
        }
        assert!(sheet_vortices > 0);
        let budget = sim.circulation_budget();
        assert!(decayed.abs() > 0.0 || matches!(layer, ShearLayer::Cancellation { .. }));
        assert!(
            budget.residual().abs() < 1e-9 * budget.shed.abs().max(1.0),
            "{layer:?}: {budget:?}"
        );
    }
}

#[test]
fn a_bad_e_folding_time_is_refused_by_name() {
    let map = RivuletMap::new(RADIUS, 0.0, 0.0).unwrap();
    for bad in [0.0, -1.0, f64::NAN, f64::INFINITY] {
        for layer in [
            ShearLayer::Decay {
                e_folding_time: bad,
            },
            ShearLayer::Cancellation {
                e_folding_time: bad,
            },
        ] {
            let params = VortexParams::default().with_shear_layer(layer);
            match VortexSimulation::new(params, map, Flow::new(DENSITY, SPEED)) {
                Err(VortexError::InvalidParameter { name, .. }) => {
                    assert_eq!(name, "shear_layer e_folding_time");
                }
                other => panic!("{layer:?} accepted: {:?}", other.map(|_| ())),
            }
        }
    }
}
