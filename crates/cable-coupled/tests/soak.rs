//! Soak: coupled runs of 1e5 steps, quasi-steady and vortex-driven, checking that the state stays
//! finite and bounded and the resident memory does not grow. Ignored in the normal suite; run with
//! `cargo test --release -p cable-coupled --test soak -- --ignored --nocapture` (`SOAK_STEPS` to
//! change the length). docs/coupled.md records the last result.
#![allow(
    clippy::unwrap_used,
    clippy::expect_used,
    clippy::panic,
    clippy::print_stderr
)]

use aero_data::AnalyticCoefficients;
use cable_coupled::{CableState, QuasiSteady, RunParams, SectionModel, Stop, VortexForces, run};
use cable_linear::CableParams;
use vortex2d::{Flow, RivuletMap, UpperSeparation, VortexParams, VortexSimulation};

fn steps() -> usize {
    std::env::var("SOAK_STEPS")
        .ok()
        .and_then(|v| v.parse().ok())
        .unwrap_or(100_000)
}

fn resident_kb() -> Option<u64> {
    let status = std::fs::read_to_string("/proc/self/status").ok()?;
    let line = status.lines().find(|l| l.starts_with("VmRSS:"))?;
    line.split_whitespace().nth(1)?.parse().ok()
}

fn check(trajectory: &cable_coupled::Trajectory, what: &str) {
    for s in &trajectory.samples {
        let a = s.state.to_array();
        assert!(
            a.iter().all(|v| v.is_finite()),
            "{what}: non-finite state at {} s",
            s.time
        );
        assert!(
            s.state.x.abs() < 1.0 && s.state.y.abs() < 1.0,
            "{what}: unbounded at {} s",
            s.time
        );
    }
}

#[test]
#[ignore = "a soak run of minutes: cargo test --release -p cable-coupled --test soak -- --ignored"]
fn coupled_runs_stay_finite_and_bounded_over_1e5_steps() {
    let n = steps();
    let params = CableParams::heavy();
    let coefficients = AnalyticCoefficients::test_set();
    let phi0 = 50f64.to_radians();
    let model = SectionModel::new(params, 10.5, phi0, -0.06).unwrap();
    let rest = model.equilibrium(&Default::default());
    let start = CableState {
        x: rest.x + 0.002,
        phi: phi0,
        ..rest
    };
    let before = resident_kb();
    let t0 = std::time::Instant::now();
    let mut quasi = QuasiSteady {
        params,
        coefficients: &coefficients,
        wind_speed: 10.5,
        characteristic_radius: 0.0,
    };
    let dt = 2e-3;
    let settings = RunParams::new(n as f64 * dt, dt).with_record_every(100);
    let q = run(&model, &mut quasi, start, settings, |_| {}).unwrap();
    check(&q, "quasi-steady");
    let quasi_seconds = t0.elapsed().as_secs_f64();
    // vortex-driven at the paper's step with the converged shedding rules, as the report's Fig. 24
    let vp = VortexParams::paper_step().with_upper_separation(UpperSeparation::RivuletHeuristic {
        phi_star: 35f64.to_radians(),
    });
    let map = RivuletMap::new(0.09, 0.2, phi0).unwrap();
    let sim = VortexSimulation::new(vp, map, Flow::new(1.293, 10.5)).unwrap();
    let mut forces = VortexForces::new(sim, 10.5);
    let settings =
        RunParams::following(&forces, n as f64 * forces.time_step(), 0.0).with_record_every(100);
    let t1 = std::time::Instant::now();
    let v = run(&model, &mut forces, start, settings, |_| {}).unwrap();
    check(&v, "vortex-driven");
    let vortex_seconds = t1.elapsed().as_secs_f64();
    let vortices = forces.simulation.vortices().len();
    assert!(vortices < 20_000, "{vortices} vortices");
    let after = resident_kb();
    if let (Some(b), Some(a)) = (before, after) {
        assert!(a < b + 200_000, "resident memory {b} -> {a} kB");
    }
    eprintln!(
        "soak: quasi-steady {n} steps ({:.0} s simulated) in {quasi_seconds:.1} s, stop {:?}; \
         vortex-driven {n} steps ({:.1} s simulated) in {vortex_seconds:.1} s, stop {:?}, {vortices} \
         vortices at the end; resident memory {before:?} -> {after:?} kB",
        n as f64 * dt,
        q.stop,
        n as f64 * forces.time_step(),
        v.stop
    );
    assert!(matches!(q.stop, Stop::Completed) || matches!(q.stop, Stop::Detached { .. }));
}
