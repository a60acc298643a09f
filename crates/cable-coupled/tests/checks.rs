//! Checks of the coupled integrator: exact oscillator, Jacobian against G, small amplitudes
//! against the linear model, growth at the stability index, energy, detachment, vortex wiring.
#![allow(clippy::unwrap_used, clippy::expect_used, clippy::panic)]

use aero_data::{AeroCoefficients, AnalyticCoefficients};
use cable_coupled::{
    AeroLoads, CableState, CoupledError, ForceModel, NoWind, QuasiSteady, RunParams, SectionModel,
    Stop, VortexForces, run, step,
};
use cable_linear::{
    CableParams, Deviation, LinearSystem, OperatingPoint, StabilityProblem, linear_history,
};
use nalgebra::Matrix6;
use num_complex::Complex64;

fn settings(duration: f64, dt: f64) -> RunParams {
    RunParams::new(duration, dt)
}

#[test]
fn no_wind_and_no_rivulet_mass_is_a_damped_two_degree_of_freedom_oscillator() {
    // c_phi = 0: with a vanishing rivulet mass its friction would be an infinitely stiff damper
    let params = CableParams::light()
        .with_rivulet_mass(1e-9)
        .with_damping_rivulet(0.0);
    let model = SectionModel::new(params, 0.0, 1.0, 0.0).unwrap();
    let rest = model.equilibrium(&AeroLoads::default());
    let initial = CableState {
        x: rest.x + 0.02,
        y: rest.y - 0.01,
        ..rest
    };
    let t = run(&model, &mut NoWind, initial, settings(10.0, 1e-3), |_| {}).unwrap();
    let m = params.total_mass();
    let exact = |a0: f64, k: f64, c: f64, time: f64| {
        let w0 = (k / m).sqrt();
        let zeta = c / (2.0 * m * w0);
        let wd = w0 * (1.0 - zeta * zeta).sqrt();
        a0 * (-zeta * w0 * time).exp() * ((wd * time).cos() + zeta * w0 / wd * (wd * time).sin())
    };
    let mut worst: f64 = 0.0;
    for s in &t.samples {
        let ex = exact(0.02, model.stiffness_x(), params.damping_x, s.time);
        let ey = exact(-0.01, model.stiffness_y(), params.damping_y, s.time);
        worst = worst
            .max((s.state.x - rest.x - ex).abs())
            .max((s.state.y - rest.y - ey).abs());
    }
    assert!(
        worst < 1e-9,
        "largest deviation from the exact solution {worst:e} m"
    );
    assert_eq!(t.stop, Stop::Completed);
}

fn quasi_steady_setup(rc: f64) -> (CableParams, OperatingPoint, AnalyticCoefficients) {
    let op = OperatingPoint {
        wind_speed: 10.5,
        characteristic_radius: rc,
        phi0: 50f64.to_radians(),
    };
    (CableParams::light(), op, AnalyticCoefficients::test_set())
}

fn model_for(
    params: CableParams,
    op: OperatingPoint,
    c: &AnalyticCoefficients,
) -> (SectionModel, CableState) {
    let sample = c.sample(op.phi0).unwrap();
    let model = SectionModel::new(params, op.wind_speed, op.phi0, sample.moment.value).unwrap();
    let q = 0.5 * params.air_density * op.wind_speed.powi(2) * params.diameter;
    let rest = model.equilibrium(&AeroLoads {
        force_x: q * sample.drag.value,
        force_y: q * sample.lift.value,
        moment: 0.0,
    });
    (model, rest)
}

#[test]
fn jacobian_at_equilibrium_is_the_linear_system_matrix() {
    for rc in [0.0, 0.005, 0.01] {
        let (params, op, c) = quasi_steady_setup(rc);
        let (model, rest) = model_for(params, op, &c);
        let mut forces = QuasiSteady {
            params,
            coefficients: &c,
            wind_speed: op.wind_speed,
            characteristic_radius: rc,
        };
        let g = LinearSystem::new(&params, op, c.sample(op.phi0).unwrap())
            .unwrap()
            .system_matrix()
            .unwrap();
        let (d, w) = (params.diameter, params.omega());
        let scale = [d, d, 1.0, d * w, d * w, w];
        let rhs = |forces: &mut QuasiSteady<'_>, s: &CableState| {
            let a = model
                .accelerations(s, &forces.loads(0.0, s).unwrap())
                .unwrap();
            [s.x_rate, s.y_rate, s.phi_rate, a[0], a[1], a[2]]
        };
        assert!(
            rhs(&mut forces, &rest).iter().all(|v| v.abs() < 1e-10),
            "not an equilibrium"
        );
        let mut jac = Matrix6::zeros();
        for j in 0..6 {
            let h = 1e-6;
            let mut plus = rest.to_array();
            let mut minus = rest.to_array();
            plus[j] += h * scale[j];
            minus[j] -= h * scale[j];
            let fp = rhs(&mut forces, &CableState::from_array(plus));
            let fm = rhs(&mut forces, &CableState::from_array(minus));
            for i in 0..6 {
                // dimensionless: w = T^-1 s, d/dt = (1/omega) d/dT
                jac[(i, j)] = (fp[i] - fm[i]) / (2.0 * h) / scale[i] / w;
            }
        }
        let error = (jac - g).norm() / g.norm();
        assert!(error < 1e-7, "R_c = {rc}: |J - G| / |G| = {error:e}");
    }
}

#[test]
fn small_amplitudes_follow_the_linear_history_and_grow_at_the_stability_index() {
    for rc in [0.005, 0.01] {
        let (params, op, c) = quasi_steady_setup(rc);
        let (model, rest) = model_for(params, op, &c);
        let mut forces = QuasiSteady {
            params,
            coefficients: &c,
            wind_speed: op.wind_speed,
            characteristic_radius: rc,
        };
        let deviation = Deviation {
            x: 1e-6,
            y: 2e-6,
            phi: 1e-5,
            ..Deviation::default()
        };
        let initial = CableState {
            x: rest.x + deviation.x,
            y: rest.y + deviation.y,
            phi: rest.phi + deviation.phi,
            ..rest
        };
        let (duration, dt) = (30.0, 2e-3);
        let t = run(&model, &mut forces, initial, settings(duration, dt), |_| {}).unwrap();
        let analysis = StabilityProblem::new(params, &c).analyse(op).unwrap();
        let linear = linear_history(&analysis, params.diameter, deviation, duration, dt).unwrap();
        let peak = linear
            .states
            .iter()
            .map(|s| s.phi.abs())
            .fold(0.0, f64::max);
        let mut worst: f64 = 0.0;
        for (s, l) in t.samples.iter().zip(&linear.states) {
            worst = worst.max((s.state.phi - rest.phi - l.phi).abs());
        }
        assert!(
            worst < 1e-3 * peak,
            "R_c = {rc}: nonlinear vs linear {worst:e} (peak {peak:e})"
        );
        if analysis.stability_index() > 0.0 {
            let envelope = |a: usize, b: usize| {
                t.samples[a..b]
                    .iter()
                    .map(|s| (s.state.phi - rest.phi).abs())
                    .fold(0.0, f64::max)
            };
            let n = t.samples.len();
            let measured = (envelope(n - 2500, n) / envelope(n - 5000, n - 2500)).ln() / 5.0;
            let predicted = analysis.stability_index() * params.omega();
            assert!(
                (measured - predicted).abs() < 0.05 * predicted,
                "growth {measured} vs {predicted} 1/s"
            );
        }
    }
}

#[test]
fn energy_is_conserved_to_fourth_order_without_wind_and_damping() {
    let params = CableParams::light()
        .with_damping_x(0.0)
        .with_damping_y(0.0)
        .with_damping_rivulet(0.0);
    let model = SectionModel::new(params, 0.0, 1.0, 0.0).unwrap();
    let rest = model.equilibrium(&AeroLoads::default());
    let initial = CableState {
        x: rest.x + 0.02,
        y: rest.y + 0.03,
        phi: 1.3,
        ..rest
    };
    let drift = |dt: f64| {
        let t = run(&model, &mut NoWind, initial, settings(5.0, dt), |_| {}).unwrap();
        let e0 = t.samples[0].energy;
        t.samples
            .iter()
            .map(|s| (s.energy - e0).abs())
            .fold(0.0, f64::max)
    };
    let (coarse, fine) = (drift(2e-3), drift(1e-3));
    let order = (coarse / fine).log2();
    let scale = 0.5 * model.stiffness_x() * 0.02f64.powi(2);
    assert!(
        fine < 1e-4 * scale,
        "energy drift {fine:e} J/m against {scale:e}"
    );
    assert!(
        (3.5..4.6).contains(&order),
        "observed order {order} ({coarse:e} -> {fine:e})"
    );
}

#[test]
fn a_rivulet_that_must_be_pulled_onto_the_surface_detaches() {
    // on the lower half at rest the surface must pull: N = m_r g sin(phi) < 0
    let model = SectionModel::new(CableParams::light(), 0.0, -0.5, 0.0).unwrap();
    let rest = model.equilibrium(&AeroLoads::default());
    let settings = RunParams::new(1.0, 1e-3)
        .with_record_every(10)
        .with_adhesion(0.0);
    let t = run(&model, &mut NoWind, rest, settings, |_| {}).unwrap();
    match t.stop {
        Stop::Detached { normal_force, time } => {
            assert!(normal_force < 0.0 && time <= 2e-3);
        }
        other => panic!("{other:?}"),
    }
}

/// The flow round the cable's section with a rivulet at 0.7 rad, U = 10.5 m/s.
fn fixed_rivulet_flow() -> vortex2d::VortexSimulation {
    let map = vortex2d::RivuletMap::new(0.09, 0.2, 0.7).unwrap();
    vortex2d::VortexSimulation::new(
        vortex2d::VortexParams::default(),
        map,
        vortex2d::Flow::new(1.293, 10.5),
    )
    .unwrap()
}

#[test]
fn vortex_forces_on_a_fixed_cable_are_the_fixed_cylinder_loads() {
    let sim = fixed_rivulet_flow();
    let mut reference = sim.clone();
    let mut forces = VortexForces::new(sim, 10.5);
    let held = CableState {
        phi: 0.7,
        ..CableState::default()
    };
    let model = SectionModel::new(CableParams::light(), 10.5, 0.7, 0.0).unwrap();
    let dt = forces.time_step();
    for k in 0..50 {
        let time = k as f64 * dt;
        step(&model, &mut forces, &held, time, dt).unwrap();
        let loads = forces.loads(time, &held).unwrap();
        let expected = reference.step(Complex64::new(10.5, 0.0)).unwrap().loads;
        assert_eq!(loads.force_x.to_bits(), expected.force.re.to_bits());
        assert_eq!(loads.moment.to_bits(), expected.torque.to_bits());
    }
}

#[test]
fn logging_vortex_forces_keep_each_flow_step_and_change_no_load() {
    let sim = fixed_rivulet_flow();
    let mut plain = VortexForces::new(sim.clone(), 10.5);
    let mut logging = VortexForces::new(sim, 10.5).logging();
    let held = CableState {
        phi: 0.7,
        ..CableState::default()
    };
    let model = SectionModel::new(CableParams::light(), 10.5, 0.7, 0.0).unwrap();
    let dt = plain.time_step();
    for k in 0..5 {
        let time = k as f64 * dt;
        step(&model, &mut plain, &held, time, dt).unwrap();
        step(&model, &mut logging, &held, time, dt).unwrap();
        let (a, b) = (
            plain.loads(time, &held).unwrap(),
            logging.loads(time, &held).unwrap(),
        );
        assert_eq!(a.force_x.to_bits(), b.force_x.to_bits());
    }
    let log = logging.take_log();
    assert_eq!(log.len(), 5);
    assert!(log.windows(2).all(|w| w[1].time > w[0].time));
    // the last kept step's loads are the ones applied
    let last = logging.loads(4.0 * dt, &held).unwrap();
    assert_eq!(log[4].loads.torque.to_bits(), last.moment.to_bits());
    assert!(logging.take_log().is_empty() && plain.take_log().is_empty());
}

#[test]
fn a_vortex_driven_run_refuses_a_step_other_than_the_flows() {
    let sim = fixed_rivulet_flow();
    let mut forces = VortexForces::new(sim, 10.5);
    let model = SectionModel::new(CableParams::light(), 10.5, 0.7, 0.0).unwrap();
    let start = CableState {
        phi: 0.7,
        ..CableState::default()
    };
    let dt = forces.time_step();
    let drifted = settings(10.0 * dt, 1.01 * dt);
    let err = run(&model, &mut forces, start, drifted, |_| {}).unwrap_err();
    assert!(
        matches!(err, CoupledError::InvalidParameter { name: "step", .. }),
        "{err:?}"
    );
    // the settings that follow the flow run
    let following = RunParams::following(&forces, 5.0 * dt, 1.0);
    assert_eq!(following.step.to_bits(), dt.to_bits());
    let t = run(&model, &mut forces, start, following, |_| {}).unwrap();
    assert_eq!(t.samples.len(), 6);
}

#[test]
fn non_finite_loads_are_reported_with_the_state_and_the_loads() {
    let model = SectionModel::new(CableParams::light(), 10.5, 0.9, -0.05).unwrap();
    let state = CableState {
        phi: 0.9,
        ..CableState::default()
    };
    let loads = AeroLoads {
        force_x: f64::NAN,
        force_y: 1.0,
        moment: 0.0,
    };
    match model.accelerations(&state, &loads) {
        Err(CoupledError::NonFiniteAccelerations { state: s, loads: l }) => {
            assert!((s[2] - 0.9).abs() < 1e-15);
            assert!(l[0].is_nan() && (l[1] - 1.0).abs() < 1e-15);
        }
        other => panic!("{other:?}"),
    }
}

/// No loads, but data only for phi below `edge` (rad): a stand-in for a coefficient table's edge.
struct TableEdge {
    edge: f64,
}

impl ForceModel for TableEdge {
    fn coupling(&self) -> cable_coupled::Coupling {
        cable_coupled::Coupling::Instantaneous
    }
    fn loads(&mut self, _time: f64, state: &CableState) -> cable_coupled::Result<AeroLoads> {
        if state.phi > self.edge {
            return Err(
                cable_linear::LinearError::Aero(aero_data::AeroError::OutOfRange {
                    quantity: "rivulet angle (rad)",
                    value: state.phi,
                    min: -self.edge,
                    max: self.edge,
                })
                .into(),
            );
        }
        Ok(AeroLoads::default())
    }
}

/// A run whose rivulet swings past the data's edge keeps every sample to its last good state
/// and says why and where it stopped; the samples are the same as a run without the edge.
#[test]
fn a_run_that_leaves_the_data_keeps_its_samples_and_a_typed_stop() {
    let params = CableParams::light();
    let model = SectionModel::new(params, 0.0, 1.0, 0.0).unwrap();
    let rest = model.equilibrium(&AeroLoads::default());
    // the rivulet swings about the bottom of the section (phi = -pi/2 in the section's frame of
    // a still cable) from phi = 1 with a rate that carries it past 1.2
    let start = CableState {
        phi: 1.0,
        phi_rate: 3.0,
        ..rest
    };
    let record = settings(5.0, 1e-3).with_record_every(10);
    let edged = run(&model, &mut TableEdge { edge: 1.2 }, start, record, |_| {}).unwrap();
    let free = run(&model, &mut NoWind, start, record, |_| {}).unwrap();
    let Stop::Failed { time, cause } = edged.stop else {
        panic!("expected a failed stop, got {:?}", edged.stop);
    };
    match cause {
        cable_coupled::StopCause::OutsideData { value, highest, .. } => {
            assert!(value > 1.2 && (highest - 1.2).abs() < 1e-15);
        }
        other => panic!("{other:?}"),
    }
    assert!(edged.failure.as_deref().unwrap().contains("rivulet angle"));
    // the last sample is the last good state, at the stop's time, inside the data
    let last = edged.samples.last().unwrap();
    assert_eq!(last.time.to_bits(), time.to_bits());
    assert!(last.state.phi <= 1.2);
    assert!(time > 0.0 && time < 5.0 && !edged.completed());
    // every recorded sample before it is the free run's
    for (a, b) in edged.samples[..edged.samples.len() - 1]
        .iter()
        .zip(&free.samples)
    {
        assert_eq!(a, b);
    }
    assert!(free.completed());
}
