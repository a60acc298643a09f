//! The coupled nonlinear figures (24, 25), the three models side by side, and limit cycles.
//!
//! The run of Figs 24-25: U = 10.5 m/s, heavy damping, X - X0 = 0.02 m, Y - Y0 = 0.03 m,
//! phi(0) = 0.5 rad, rates zero. As for Figs 8-13 we read phi(0) as the deviation phi - phi0 (the
//! paper's phi in the linear model); phi0 is the frictionless equilibrium of the default set.
//! X0, Y0 are the quasi-steady equilibrium (36) with that set. The paper's equations keep the
//! rivulet on the surface whatever the normal force; so do these runs (unlimited adhesion), and
//! the findings say when N first fell below zero, where a rivulet without adhesion would leave.

use std::path::Path;

use aero_data::AeroCoefficients;
use cable_coupled::{
    AeroLoads, CableState, QuasiSteady, RunParams, SectionModel, Stop, Trajectory, VortexForces,
    run,
};
use cable_linear::{CableParams, Deviation, OperatingPoint, StabilityProblem, linear_history};
use serde_json::json;
use vortex2d::{RivuletMap, VortexSimulation};

use super::{Table, sidecar};
use crate::XtaskError;
use crate::aero_from_vortex::{self as afv, DENSITY, RADIUS, RIVULET_HEIGHT, SPEED};
use crate::reproduce::FigureOutcome;
use crate::reproduce::inputs::Inputs;

/// The set-up shared by the coupled runs at one wind speed.
struct Setup {
    params: CableParams,
    phi0: f64,
    model: SectionModel,
    rest: CableState,
}

fn setup(
    inputs: &Inputs,
    params: CableParams,
    speed: f64,
) -> Result<Result<Setup, String>, XtaskError> {
    let (coefficients, rule) = (&inputs.coefficients, &inputs.phi0);
    let phi0 = match rule.rule().phi0(speed) {
        Ok(p) => p,
        Err(e) => {
            return Ok(Err(format!(
                "no rivulet equilibrium at U = {speed} m/s: {e}"
            )));
        }
    };
    let sample = coefficients.sample(phi0)?;
    let model = SectionModel::new(params, speed, phi0, sample.moment.value)?;
    let q = 0.5 * params.air_density * speed * speed * params.diameter;
    let rest = model.equilibrium(&AeroLoads {
        force_x: q * sample.drag.value,
        force_y: q * sample.lift.value,
        moment: 0.0,
    });
    Ok(Ok(Setup {
        params,
        phi0,
        model,
        rest,
    }))
}

const INITIAL: Deviation = Deviation {
    x: 0.02,
    y: 0.03,
    phi: 0.5,
    x_rate: 0.0,
    y_rate: 0.0,
    phi_rate: 0.0,
};

fn start(s: &Setup) -> CableState {
    CableState {
        x: s.rest.x + INITIAL.x,
        y: s.rest.y + INITIAL.y,
        phi: s.phi0 + INITIAL.phi,
        ..s.rest
    }
}

/// Simulated time of the Fig. 24 run: 60 s, two decay times 1/(xi_x omega) = 28 s of the heavily
/// damped cable and about 300 periods of the rivulet mode, enough to see whether it settles.
/// The vortex model of the coupled run: the original model (the shedding rules before the
/// convergence work) at the paper's Delta T = 0.2 R/U, with phi* = 35 deg. With the converged
/// rules the coupled run stops at t = 0.19 s (no diverging stagnation point on the surface of the
/// moving cable), and 60 s of coupled flow at the converged 0.05 R/U would take about ten
/// minutes on 2 cores; docs/coupled.md and docs/vortex2d.md say so, and the report's sidecar
/// records these parameters.
fn coupled_vortex_params() -> vortex2d::VortexParams {
    vortex2d::VortexParams {
        upper_separation: afv::params_for(35.0).upper_separation,
        ..vortex2d::VortexParams::original()
    }
}

fn duration(inputs: &Inputs) -> f64 {
    if inputs.quick { 0.2 } else { 60.0 }
}

/// The vortex-driven run of Figs 24 and 25, computed once per process (both figures read it).
fn vortex_run(inputs: &Inputs, s: &Setup) -> Result<Result<Trajectory, String>, XtaskError> {
    static RUN: std::sync::OnceLock<Result<Trajectory, String>> = std::sync::OnceLock::new();
    if let Some(done) = RUN.get() {
        return Ok(done.clone());
    }
    let result = compute_vortex_run(inputs, s)?;
    Ok(RUN.get_or_init(|| result).clone())
}

fn compute_vortex_run(
    inputs: &Inputs,
    s: &Setup,
) -> Result<Result<Trajectory, String>, XtaskError> {
    let map = RivuletMap::new(RADIUS, RIVULET_HEIGHT, s.phi0 + INITIAL.phi)?;
    let simulation = VortexSimulation::new(coupled_vortex_params(), map, DENSITY, SPEED)?;
    let mut forces = VortexForces::new(simulation, SPEED);
    let settings = RunParams {
        duration: duration(inputs),
        step: forces.time_step(),
        record_every: 1,
        adhesion: f64::INFINITY,
    };
    let bar = indicatif::ProgressBar::new(1000).with_message("vortex-driven run (Figs 24-25)");
    bar.set_style(
        indicatif::ProgressStyle::with_template(
            "      {msg} [{bar:40}] {percent}% ({elapsed}, eta {eta})",
        )
        .unwrap_or_else(|_| indicatif::ProgressStyle::default_bar()),
    );
    let result = run(&s.model, &mut forces, start(s), settings, |f| {
        bar.set_position((f * 1000.0) as u64);
    });
    bar.finish_and_clear();
    Ok(result.map_err(|e| e.to_string()))
}

fn quasi_steady_run(
    inputs: &Inputs,
    s: &Setup,
    step: f64,
    length: f64,
    initial: CableState,
) -> Result<Trajectory, String> {
    let coefficients = &inputs.coefficients;
    let mut forces = QuasiSteady {
        params: s.params,
        coefficients,
        wind_speed: s.model.wind_speed,
        characteristic_radius: 0.0,
    };
    let settings = RunParams {
        duration: length,
        step,
        record_every: 1,
        adhesion: f64::INFINITY,
    };
    run(&s.model, &mut forces, initial, settings, |_| {}).map_err(|e| e.to_string())
}

fn stop_text(t: &Trajectory) -> String {
    let negative = t.samples.iter().find(|s| s.normal_force < 0.0);
    let minimum = t
        .samples
        .iter()
        .map(|s| s.normal_force)
        .fold(f64::INFINITY, f64::min);
    let normal = match negative {
        Some(s) => format!(
            "N < 0 first at {:.3} s (min N {minimum:.3} N/m): without adhesion the rivulet would leave there",
            s.time
        ),
        None => format!("N > 0 throughout (min {minimum:.3} N/m)"),
    };
    match t.stop {
        Stop::Completed => format!(
            "ran {:.2} s; {normal}",
            t.samples.last().map_or(0.0, |s| s.time)
        ),
        Stop::Detached { time, normal_force } => {
            format!("rivulet left the surface at {time:.3} s (N = {normal_force:.3} N/m)")
        }
    }
}

/// Peak deviations over the last fifth of a trajectory.
fn late_peaks(t: &Trajectory, rest: &CableState) -> [f64; 3] {
    let n = t.samples.len();
    t.samples[n - n / 5..].iter().fold([0.0; 3], |p, s| {
        [
            p[0].max((s.state.x - rest.x).abs()),
            p[1].max((s.state.y - rest.y).abs()),
            p[2].max((s.state.phi - rest.phi).abs()),
        ]
    })
}

/// The set-up and the vortex-driven run of Figs 24-25, or why there is none.
fn fig24_run(inputs: &Inputs) -> Result<Result<(Setup, Trajectory), String>, XtaskError> {
    let s = match setup(inputs, CableParams::heavy(), SPEED)? {
        Ok(s) => s,
        Err(reason) => return Ok(Err(reason)),
    };
    Ok(match vortex_run(inputs, &s)? {
        Ok(t) => Ok((s, t)),
        Err(reason) => Err(format!("the vortex-driven run failed: {reason}")),
    })
}

/// Fig. 24 (and the comparison beyond the paper): vortex-driven, quasi-steady and linear.
pub fn fig24(inputs: &Inputs, out: &Path) -> Result<FigureOutcome, XtaskError> {
    let (s, vortex) = match fig24_run(inputs)? {
        Ok(run) => run,
        Err(reason) => return Ok(FigureOutcome::not_computed(reason)),
    };
    let dt = vortex.samples[1].time - vortex.samples[0].time;
    let length = vortex.samples.last().map_or(0.0, |x| x.time);
    let quasi = quasi_steady_run(inputs, &s, dt, length, start(&s));
    let coefficients = &inputs.coefficients;
    let op = OperatingPoint {
        wind_speed: SPEED,
        characteristic_radius: 0.0,
        phi0: s.phi0,
    };
    let analysis = StabilityProblem::new(s.params, coefficients).analyse(op)?;
    let linear = linear_history(&analysis, s.params.diameter, INITIAL, length, dt)?;
    let mut t = Table::new(&[
        "time_s",
        "vortex_X_minus_X0_m",
        "vortex_Y_minus_Y0_m",
        "vortex_phi_minus_phi0_rad",
        "quasi_X_minus_X0_m",
        "quasi_Y_minus_Y0_m",
        "quasi_phi_minus_phi0_rad",
        "linear_X_minus_X0_m",
        "linear_Y_minus_Y0_m",
        "linear_phi_minus_phi0_rad",
    ]);
    let nan = f64::NAN;
    for (k, v) in vortex.samples.iter().enumerate() {
        let q = quasi.as_ref().ok().and_then(|q| q.samples.get(k));
        let l = linear.states.get(k);
        t.row(&[
            v.time,
            v.state.x - s.rest.x,
            v.state.y - s.rest.y,
            v.state.phi - s.phi0,
            q.map_or(nan, |q| q.state.x - s.rest.x),
            q.map_or(nan, |q| q.state.y - s.rest.y),
            q.map_or(nan, |q| q.state.phi - s.phi0),
            l.map_or(nan, |l| l.x),
            l.map_or(nan, |l| l.y),
            l.map_or(nan, |l| l.phi),
        ]);
    }
    let mut files = vec![t.write(out, "fig24_histories.csv")?];
    let vp = late_peaks(&vortex, &s.rest);
    // dominant frequencies over the second half
    let half = &vortex.samples[vortex.samples.len() / 2..];
    let frequency = |f: fn(&cable_coupled::Sample) -> f64| {
        let signal: Vec<f64> = half.iter().map(f).collect();
        vortex2d::statistics::spectral_peak(&signal, dt)
            .map_or("-".into(), |hz| format!("{hz:.3} Hz"))
    };
    let frequencies = format!(
        "dominant frequencies (second half): X {}, Y {}, phi {}",
        frequency(|x| x.state.x),
        frequency(|x| x.state.y),
        frequency(|x| x.state.phi)
    );
    let mut findings = vec![
        format!(
            "phi0 = {:.2} deg (frictionless, default set); linear: Lambda = {:+.3e}, delta = {:.3}",
            s.phi0.to_degrees(),
            analysis.stability_index(),
            analysis.mode_character()
        ),
        format!(
            "vortex-driven: {}; last fifth: max abs(X - X0) {:.2e} m, (Y - Y0) {:.2e} m, (phi - phi0) {:.3} rad",
            stop_text(&vortex),
            vp[0],
            vp[1],
            vp[2]
        ),
        frequencies,
    ];
    match &quasi {
        Ok(q) => {
            let qp = late_peaks(q, &s.rest);
            findings.push(format!(
                "quasi-steady: {}; last fifth: {:.2e} m, {:.2e} m, {:.3} rad",
                stop_text(q),
                qp[0],
                qp[1],
                qp[2]
            ));
        }
        Err(reason) => findings.push(format!("quasi-steady run stopped: {reason}")),
    }
    let n = linear.states.len();
    let lp = linear.states[n - n / 5..].iter().fold([0.0f64; 3], |p, l| {
        [
            p[0].max(l.x.abs()),
            p[1].max(l.y.abs()),
            p[2].max(l.phi.abs()),
        ]
    });
    findings.push(format!(
        "linear: last fifth: {:.2e} m, {:.2e} m, {:.3} rad",
        lp[0], lp[1], lp[2]
    ));
    files.push(sidecar(inputs, out, "24", &files, &json!({ "cable": s.params, "U_mps": SPEED, "initial": INITIAL, "phi0_rad": s.phi0, "step_s": dt, "duration_s": length, "vortex": coupled_vortex_params() }))?);
    let quasi_completed = if quasi.as_ref().is_ok_and(|q| q.stop == Stop::Completed) {
        1.0
    } else {
        0.0
    };
    let metrics = [
        ("lambda_linear", analysis.stability_index()),
        ("quasi_completed", quasi_completed),
        ("vortex_phi_late", vp[2]),
    ];
    Ok(FigureOutcome::computed(files, findings).with_metrics(&metrics))
}

/// Fig. 25: the dynamic loads of the vortex-driven run.
pub fn fig25(inputs: &Inputs, out: &Path) -> Result<FigureOutcome, XtaskError> {
    let (s, vortex) = match fig24_run(inputs)? {
        Ok(run) => run,
        Err(reason) => return Ok(FigureOutcome::not_computed(reason)),
    };
    let q = 0.5 * DENSITY * SPEED * SPEED;
    let d = 2.0 * RADIUS;
    let mut t = Table::new(&[
        "time_s",
        "f_x_N_per_m",
        "f_y_N_per_m",
        "M_Nm_per_m",
        "C_x",
        "C_y",
        "C_m",
        "normal_force_N_per_m",
    ]);
    for v in &vortex.samples[1..] {
        let l = v.loads;
        t.row(&[
            v.time,
            l.force_x,
            l.force_y,
            l.moment,
            l.force_x / (q * d),
            l.force_y / (q * d),
            l.moment / (q * d * d),
            v.normal_force,
        ]);
    }
    let mut files = vec![t.write(out, "fig25_loads.csv")?];
    let n = vortex.samples.len();
    let mean = |f: fn(&AeroLoads) -> f64| {
        vortex.samples[n / 2..]
            .iter()
            .map(|v| f(&v.loads))
            .sum::<f64>()
            / (n - n / 2) as f64
    };
    files.push(sidecar(
        inputs,
        out,
        "25",
        &files,
        &json!({ "cable": s.params, "U_mps": SPEED }),
    )?);
    Ok(FigureOutcome::computed(
        files,
        vec![format!(
            "second half means: C_x {:.3}, C_y {:.3}, C_m {:.4} ({})",
            mean(|l| l.force_x) / (q * d),
            mean(|l| l.force_y) / (q * d),
            mean(|l| l.moment) / (q * d * d),
            stop_text(&vortex)
        )],
    ))
}

/// Beyond the paper: quasi-steady limit-cycle amplitudes over the speeds where the linear model
/// (light damping, R_c = 0) is unstable.
pub fn limit_cycles(inputs: &Inputs, out: &Path) -> Result<FigureOutcome, XtaskError> {
    let coefficients = &inputs.coefficients;
    let rule = &inputs.phi0;
    let params = CableParams::light();
    let problem = StabilityProblem::new(params, coefficients);
    let speeds: Vec<f64> = (0..inputs.pick(57, 8))
        .map(|k| 9.0 + 0.125 * k as f64)
        .collect();
    let unstable: Vec<f64> = speeds
        .iter()
        .copied()
        .filter(|&u| {
            problem
                .analyse_with(rule.rule(), u, 0.0)
                .is_ok_and(|a| a.stability_index() > 0.0)
        })
        .collect();
    let mut t = Table::new(&[
        "U_mps",
        "Lambda",
        "X_amplitude_m",
        "Y_amplitude_m",
        "phi_amplitude_rad",
        "completed",
    ]);
    let mut findings = vec![format!(
        "linearly unstable (light damping, R_c = 0) at {} of {} speeds",
        unstable.len(),
        speeds.len()
    )];
    let length = if inputs.quick { 5.0 } else { 200.0 };
    for &u in &unstable {
        let s = match setup(inputs, params, u)? {
            Ok(s) => s,
            Err(_) => continue,
        };
        let lambda = problem.analyse_with(rule.rule(), u, 0.0)?.stability_index();
        let initial = CableState {
            phi: s.phi0 + 1e-3,
            ..s.rest
        };
        match quasi_steady_run(inputs, &s, 5e-3, length, initial) {
            Ok(traj) => {
                let p = late_peaks(&traj, &s.rest);
                let done = matches!(traj.stop, Stop::Completed);
                t.row(&[u, lambda, p[0], p[1], p[2], if done { 1.0 } else { 0.0 }]);
                findings.push(format!(
                    "U = {u:.3} m/s: {}; amplitudes X {:.2e} m, Y {:.2e} m, phi {:.3} rad",
                    stop_text(&traj),
                    p[0],
                    p[1],
                    p[2]
                ));
            }
            Err(reason) => findings.push(format!("U = {u:.3} m/s: stopped: {reason}")),
        }
    }
    let mut files = vec![t.write(out, "limit_cycles.csv")?];
    files.push(sidecar(inputs, out, "limit", &files, &json!({ "cable": params, "duration_s": length, "step_s": 5e-3, "initial_phi_deviation_rad": 1e-3 }))?);
    Ok(FigureOutcome::computed(files, findings))
}
