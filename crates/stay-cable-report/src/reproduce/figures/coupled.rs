//! The coupled nonlinear figures (24, 25) and the three models side by side: each
//! calls its experiment in `stay_cable::experiments::coupled` and writes the result.
//!
//! The run of Figs 24-25: U = 10.5 m/s, heavy damping, X - X0 = 0.02 m, Y - Y0 = 0.03 m,
//! phi(0) = 0.5 rad, rates zero. As for Figs 8-13 we read phi(0) as the deviation phi - phi0 (the
//! paper's phi in the linear model); phi0 is the frictionless equilibrium of the default set.
//! X0, Y0 are the quasi-steady equilibrium (36) with that set. The paper's equations keep the
//! rivulet on the surface whatever the normal force; so do these runs (unlimited adhesion), and
//! the findings say when N first fell below zero, where a rivulet without adhesion would leave.

use std::path::Path;
use std::sync::{Arc, OnceLock};

use serde_json::json;
use stay_cable::cable_coupled::Stop;
use stay_cable::experiments::coupled::{
    FIG24_RELEASE, ModelComparison, NormalForceSummary, coupled_setup, fig24_vortex_params,
    load_coefficients, mean_load_coefficients,
};
use stay_cable::experiments::linear::RIVULET_MODE_CHARACTER;
use stay_cable::{Evidence, Trajectory};

use super::schema;
use super::vortex::SPEED;
use super::{Table, sidecar};
use crate::ReportError;
use crate::reproduce::FigureOutcome;
use crate::reproduce::inputs::Inputs;
use stay_cable_plot::GuideKind;

/// Simulated time of the Fig. 24 run: 60 s, two decay times 1/(xi_x omega) = 28 s of the heavily
/// damped cable and about 300 periods of the rivulet mode, enough to see whether it settles.
fn duration(inputs: &Inputs) -> f64 {
    if inputs.quick { 0.2 } else { 60.0 }
}

/// The band of the Fig. 24 amplitude spectra: the cable's modes (about 0.8 and 1.7 Hz), the
/// rivulet's (about 3 Hz) and vortex shedding (St U / D = 15 Hz for the model's St of 0.26 at
/// 10.5 m/s, D = 0.18 m) all lie below.
const SPECTRUM_BAND_HZ: f64 = 25.0;

/// The three-model comparison of Figs 24 and 25, computed once per process (both figures read
/// it), or why there is none.
fn comparison(inputs: &Inputs) -> Result<Result<Arc<ModelComparison>, String>, ReportError> {
    static RUN: OnceLock<Result<Arc<ModelComparison>, String>> = OnceLock::new();
    if let Some(done) = RUN.get() {
        return Ok(done.clone());
    }
    let scenario = inputs.heavy()?;
    let result = match coupled_setup(&scenario, SPEED)? {
        Err(no_equilibrium) => Err(no_equilibrium.to_string()),
        Ok(setup) => {
            let bar =
                indicatif::ProgressBar::new(1000).with_message("vortex-driven run (Figs 24-25)");
            bar.set_style(
                indicatif::ProgressStyle::with_template(
                    "      {msg} [{bar:40}] {percent}% ({elapsed}, eta {eta})",
                )
                .unwrap_or_else(|_| indicatif::ProgressStyle::default_bar()),
            );
            let run = ModelComparison::run(
                &scenario,
                setup,
                fig24_vortex_params(),
                FIG24_RELEASE,
                duration(inputs),
                |f| bar.set_position((f * 1000.0) as u64),
            )?;
            bar.finish_and_clear();
            run.map(Arc::new)
                .map_err(|reason| format!("the vortex-driven run failed: {reason}"))
        }
    };
    Ok(RUN.get_or_init(|| result).clone())
}

fn stop_text(t: &Trajectory) -> String {
    let n = NormalForceSummary::of(t);
    let minimum = n.minimum;
    let normal = match n.first_negative {
        Some(time) => format!(
            "N < 0 first at {time:.3} s (min N {minimum:.3} N/m): without adhesion the rivulet would leave there"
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
        Stop::Failed { time, .. } => format!(
            "stopped at {time:.3} s, its samples kept to there: {}; {normal}",
            t.failure.as_deref().unwrap_or("the next step failed")
        ),
    }
}

/// Fig. 24 (and the comparison beyond the paper): vortex-driven, quasi-steady and linear.
pub fn fig24(inputs: &Inputs, out: &Path) -> Result<FigureOutcome, ReportError> {
    let c = match comparison(inputs)? {
        Ok(c) => c,
        Err(reason) => return Ok(FigureOutcome::not_computed(reason)),
    };
    let (s, vortex) = (&c.setup, &c.vortex);
    let mut t = Table::of(&schema::FIG24_HISTORIES);
    let nan = [f64::NAN; 3];
    for (k, v) in vortex.samples.iter().enumerate() {
        let q = c.quasi.as_ref().ok().and_then(|q| q.samples.get(k));
        // X and Y in mm, phi in rad
        let [vx, vy, vphi] = s.deviation(&v.state);
        let [qx, qy, qphi] = q.map_or(nan, |q| s.deviation(&q.state));
        let [lx, ly, lphi] = c.linear.states.get(k).map_or(nan, |l| [l.x, l.y, l.phi]);
        t.row(&[
            v.time,
            MM * vx,
            MM * vy,
            vphi,
            MM * qx,
            MM * qy,
            qphi,
            MM * lx,
            MM * ly,
            lphi,
        ]);
    }
    let mut files = vec![t.write(out)?];
    // where N first fell below zero and where a run stopped early (written always, so a stale
    // file is never drawn)
    let mut events = Table::of(&schema::FIG24_EVENTS);
    // an event's deviations go in the columns of its model (vortex first), the others empty
    for (model, run, column) in [
        ("vortex-driven", Some(vortex), 0),
        ("quasi-steady", c.quasi.as_ref().ok(), 3),
    ] {
        let Some(run) = run else { continue };
        let detached = run.samples.iter().find(|p| p.normal_force < 0.0);
        let stopped = matches!(run.stop, Stop::Failed { .. })
            .then(|| run.samples.last())
            .flatten();
        for (what, sample) in [("N < 0 first", detached), ("stopped", stopped)] {
            let Some(sample) = sample else { continue };
            let mut row = [f64::NAN; 8];
            row[0] = sample.time;
            let [x, y, phi] = s.deviation(&sample.state);
            row[1 + column..4 + column].copy_from_slice(&[MM * x, MM * y, phi]);
            events.labelled_row(&[&format!("{model}: {what}")], &row);
        }
    }
    files.push(events.write(out)?);
    // written always (without rows when the record is too short for a spectrum), so a stale
    // file of an earlier run is never plotted
    let mut t = Table::of(&schema::FIG24_SPECTRA);
    let spectra = c.amplitude_spectra(SPECTRUM_BAND_HZ);
    if let Some(spectra) = &spectra {
        let nan = vec![f64::NAN; spectra.frequency_hz.len()];
        let quasi = spectra.quasi.as_ref();
        let [qx, qy, qphi] = quasi.map_or([&nan, &nan, &nan], |[x, y, phi]| [x, y, phi]);
        let [vx, vy, vphi] = &spectra.vortex;
        for (k, f) in spectra.frequency_hz.iter().enumerate() {
            t.row(&[
                *f,
                MM * vx[k],
                MM * vy[k],
                vphi[k],
                MM * qx[k],
                MM * qy[k],
                qphi[k],
            ]);
        }
    }
    files.push(t.write(out)?);
    files.push(frequencies(&c).write(out)?);
    let vp = s.late_peaks(vortex);
    let hz = |f: Option<f64>| f.map_or("-".into(), |hz| format!("{hz:.3} Hz"));
    let [fx, fy, fphi] = c.vortex_frequencies();
    let mut findings = vec![
        format!(
            "phi0 = {:.2} deg (frictionless, default set); linear: Lambda = {:+.3e}, delta = {:.3}",
            s.phi0.to_degrees(),
            c.analysis.stability_index(),
            c.analysis.mode_character()
        ),
        format!(
            "vortex-driven: {}; last fifth: max abs(X - X0) {:.2} mm, (Y - Y0) {:.2} mm, (phi - phi0) {:.3} rad",
            stop_text(vortex),
            MM * vp[0],
            MM * vp[1],
            vp[2]
        ),
        format!(
            "dominant frequencies (second half): X {}, Y {}, phi {}",
            hz(fx),
            hz(fy),
            hz(fphi)
        ),
    ];
    if spectra.is_none() {
        findings.push("no amplitude spectra: the second half of the run is too short".into());
    }
    let (vortex_phi, quasi_phi) = c.mean_rivulet_angles_second_half();
    findings.push(format!(
        "mean rivulet angle over the second half: {:.1} deg (vortex-driven), {} (quasi-steady), \
         against phi0 = {:.2} deg: the spectra's marked modes are the linearisation at phi0, which \
         describes a rivulet near phi0 only",
        vortex_phi.to_degrees(),
        quasi_phi.map_or("not run".to_owned(), |p| format!(
            "{:.1} deg",
            p.to_degrees()
        )),
        s.phi0.to_degrees()
    ));
    match &c.quasi {
        Ok(q) => {
            let qp = s.late_peaks(q);
            findings.push(format!(
                "quasi-steady: {}; last fifth: {:.2} mm, {:.2} mm, {:.3} rad",
                stop_text(q),
                MM * qp[0],
                MM * qp[1],
                qp[2]
            ));
        }
        Err(reason) => findings.push(format!("quasi-steady run stopped: {reason}")),
    }
    let lp = c.linear_late_peaks();
    findings.push(format!(
        "linear: last fifth: {:.2} mm, {:.2} mm, {:.3} rad",
        MM * lp[0],
        MM * lp[1],
        lp[2]
    ));
    let length = vortex.samples.last().map_or(0.0, |x| x.time);
    files.push(sidecar(inputs, out, "24", &files, &json!({ "cable": s.model.params, "U_mps": SPEED, "initial": FIG24_RELEASE, "phi0_rad": s.phi0, "step_s": c.time_step, "duration_s": length, "vortex": fig24_vortex_params() }))?);
    Ok(FigureOutcome::computed(files, findings).with_evidence([Evidence::of_coupled(&c)]))
}

/// Millimetres per metre: the histories' X and Y are in mm.
const MM: f64 = 1e3;

/// The frequencies marked on the spectra: the linear model's oscillatory modes at phi0 (named by
/// their torsional content delta) and the vortex-driven run's shedding.
fn frequencies(c: &ModelComparison) -> Table {
    let mut t = Table::of(&schema::FIG24_FREQUENCIES);
    for (hz, delta) in c.linear_mode_frequencies() {
        let kind = if delta > RIVULET_MODE_CHARACTER {
            "rivulet"
        } else {
            "cable"
        };
        let label = format!("linear {kind} mode at phi0: {hz:.2} Hz (delta = {delta:.2})");
        t.labelled_row(&[GuideKind::Frequency.name(), "", &label], &[hz, hz]);
    }
    if let Some(hz) = c.shedding_frequency() {
        let label = format!("vortex shedding of the run at {hz:.1} Hz");
        t.labelled_row(&[GuideKind::Frequency.name(), "", &label], &[hz, hz]);
    }
    t
}

/// Fig. 25: the dynamic loads of the vortex-driven run.
pub fn fig25(inputs: &Inputs, out: &Path) -> Result<FigureOutcome, ReportError> {
    let c = match comparison(inputs)? {
        Ok(c) => c,
        Err(reason) => return Ok(FigureOutcome::not_computed(reason)),
    };
    let scenario = inputs.heavy()?;
    let mut t = Table::of(&schema::FIG25_LOADS);
    for v in &c.vortex.samples[1..] {
        let l = v.loads;
        let k = load_coefficients(&scenario, SPEED, &l);
        t.row(&[
            v.time,
            l.force_x,
            l.force_y,
            l.moment,
            k.c_x,
            k.c_y,
            k.c_m,
            v.normal_force,
        ]);
    }
    let mut files = vec![t.write(out)?];
    let mean = mean_load_coefficients(&scenario, SPEED, &c.vortex);
    files.push(sidecar(
        inputs,
        out,
        "25",
        &files,
        &json!({ "cable": scenario.cable(), "U_mps": SPEED }),
    )?);
    Ok(FigureOutcome::computed(
        files,
        vec![format!(
            "second half means: C_x {:.3}, C_y {:.3}, C_m {:.4} ({})",
            mean.c_x,
            mean.c_y,
            mean.c_m,
            stop_text(&c.vortex)
        )],
    ))
}
