//! The limit-cycle branch's envelope rules on trajectories of known shape: a settled swing, a
//! decay, a growth, a rivulet running round the cable, one that migrated to another angle, and
//! the basin bracket of the unstable cycle.
#![allow(
    clippy::unwrap_used,
    clippy::expect_used,
    clippy::panic,
    clippy::float_cmp
)] // exact test values

use stay_cable::cable_coupled::{AeroLoads, CableState, Sample, Stop, Trajectory};
use stay_cable::experiments::bifurcation::{
    BranchRun, CycleOutcome, SpeedBranch, classify, windows,
};
use stay_cable::experiments::coupled::NormalForceSummary;

/// A trajectory whose phi is `mean(t) + amplitude(t) sin(2 pi t)`, sampled at 100 Hz for
/// `duration` s.
fn swinging(
    duration: f64,
    mean: impl Fn(f64) -> f64,
    amplitude: impl Fn(f64) -> f64,
) -> Trajectory {
    let samples = (0..=(duration * 100.0).round() as usize)
        .map(|i| {
            let time = i as f64 / 100.0;
            let swing = (std::f64::consts::TAU * (time + 0.25)).sin();
            Sample {
                time,
                state: CableState {
                    phi: mean(time) + amplitude(time) * swing,
                    ..CableState::default()
                },
                loads: AeroLoads::default(),
                normal_force: 1.0,
                energy: 0.0,
            }
        })
        .collect();
    Trajectory {
        samples,
        stop: Stop::Completed,
        failure: None,
    }
}

fn outcome(
    duration: f64,
    mean: impl Fn(f64) -> f64,
    amplitude: impl Fn(f64) -> f64,
) -> CycleOutcome {
    classify(&windows(&swinging(duration, mean, amplitude), 20.0), 0.02)
}

#[test]
fn the_envelope_tells_a_limit_cycle_from_decay_growth_and_circulation() {
    let envelope = windows(
        &swinging(100.0, |_| 1.0, |t| 0.2 * (1.0 - (-t / 5.0).exp())),
        20.0,
    );
    assert_eq!(envelope.len(), 5);
    assert!((envelope[4].mean_phi - 1.0).abs() < 1e-3);
    let CycleOutcome::Saturated { amplitudes } = classify(&envelope, 0.02) else {
        panic!("{envelope:?}");
    };
    assert!((amplitudes[2] - 0.2).abs() < 1e-3, "{amplitudes:?}");
    // a decay of 1 % per second changes the envelope by 18 % a window
    assert_eq!(
        outcome(100.0, |_| 1.0, |t| 0.2 * (-t / 100.0).exp()).label(),
        "decaying"
    );
    assert_eq!(
        outcome(100.0, |_| 1.0, |t| 1e-3 * (t / 50.0).exp()).label(),
        "growing"
    );
    // a run too short for two windows has not shown that it saturates
    assert_eq!(outcome(30.0, |_| 1.0, |_| 0.2).label(), "growing");
    // a rivulet running round the cable once every 5 s
    assert_eq!(
        outcome(100.0, |t| 1.0 + 1.25 * t, |_| 0.1).label(),
        "circulating"
    );
}

#[test]
fn the_swing_is_measured_about_its_own_mean_so_a_migrated_rivulet_is_not_a_cycle() {
    // the rivulet settles 2.4 rad from phi0 = 1 with a dying swing
    let migrated = swinging(
        100.0,
        |t| 1.0 + 2.4 * (1.0 - (-t).exp()),
        |t| 0.1 * (-t / 20.0).exp(),
    );
    let envelope = windows(&migrated, 20.0);
    assert!(envelope[4].half_range[2] < 0.01, "{envelope:?}");
    let run = BranchRun {
        start: 0.3,
        outcome: classify(&envelope, 0.02),
        mean_phi_shift: envelope[4].mean_phi - 1.0,
        envelope,
        length: 100.0,
        normal_force: NormalForceSummary {
            first_negative: None,
            minimum: 1.0,
        },
    };
    assert_eq!(run.outcome.label(), "decaying");
    assert!((run.mean_phi_shift - 2.4).abs() < 1e-3);
    assert!(!run.about_equilibrium());
}

fn run(start: f64, outcome: CycleOutcome, mean_phi_shift: f64) -> BranchRun {
    BranchRun {
        start,
        outcome,
        envelope: Vec::new(),
        mean_phi_shift,
        length: 300.0,
        normal_force: NormalForceSummary {
            first_negative: None,
            minimum: 1.0,
        },
    }
}

#[test]
fn the_unstable_cycle_bounds_the_basin_of_the_equilibrium() {
    let a = [0.0, 0.0, 0.1];
    let branch = SpeedBranch {
        wind_speed: 10.0,
        lambda: Some(-1e-3),
        runs: vec![
            run(1e-3, CycleOutcome::Decaying { amplitudes: a }, 0.0),
            run(0.05, CycleOutcome::Decaying { amplitudes: a }, 0.0),
            run(0.3, CycleOutcome::Saturated { amplitudes: a }, 0.0),
            run(0.5, CycleOutcome::Saturated { amplitudes: a }, 0.0),
        ],
    };
    assert_eq!(branch.unstable_cycle_between(), Some((0.05, 0.3)));
    assert_eq!(branch.stable_cycle(), Some(a));
    // a start that migrated to another angle also left the basin
    let migrated = SpeedBranch {
        runs: vec![
            run(1e-3, CycleOutcome::Decaying { amplitudes: a }, 0.0),
            run(0.3, CycleOutcome::Decaying { amplitudes: a }, 2.4),
        ],
        ..branch
    };
    assert_eq!(migrated.unstable_cycle_between(), Some((1e-3, 0.3)));
    assert_eq!(migrated.stable_cycle(), None);
    let supercritical = SpeedBranch {
        runs: vec![
            run(1e-3, CycleOutcome::Saturated { amplitudes: a }, 0.0),
            run(0.3, CycleOutcome::Saturated { amplitudes: a }, 0.0),
        ],
        ..branch
    };
    assert_eq!(supercritical.unstable_cycle_between(), None);
    // an unstable equilibrium has no basin: a start still settling onto the cycle from above is
    // not the edge of one
    let unstable_equilibrium = SpeedBranch {
        lambda: Some(1.2e-3),
        ..branch.clone()
    };
    assert_eq!(unstable_equilibrium.unstable_cycle_between(), None);
    // a run the windows cannot resolve is not a cycle, nor the edge of the basin
    let unresolved = SpeedBranch {
        runs: vec![
            run(0.05, CycleOutcome::Decaying { amplitudes: a }, 0.0),
            run(0.3, CycleOutcome::Unresolved { amplitudes: a }, 0.0),
        ],
        ..branch
    };
    assert_eq!(unresolved.unstable_cycle_between(), None);
    assert_eq!(unresolved.stable_cycle(), None);
}
