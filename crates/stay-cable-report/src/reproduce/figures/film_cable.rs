//! The `film_cable` figure: the rain's film on the moving cable, both ways
//! (`stay_cable::experiments::film_on_cable`): the section driven by the quasi-steady loads
//! (eq. 28) at the film's rivulet in place of the rivulet's equation (23), the film loaded by the
//! relative wind (eq. 18) and by the section's acceleration; beside the same section with the
//! rivulet held at the steady film's angle. The paper's light cable at 10 and 12 m/s and one
//! field cable (Stavanger C1's observed mode 3), each under the vortex method's plain-cylinder
//! load and under a measured C_p.

use std::path::Path;

use rayon::prelude::*;
use serde_json::json;
use stay_cable::assess::AssessParams;
use stay_cable::assess::inventory::read_csv;
use stay_cable::experiments::film_load::mean_load;
use stay_cable::experiments::film_on_cable::{
    MovingCableRun, MovingCableStudy, RivuletMotion, RunEnd, film_on_moving_cable,
};
use stay_cable::film::RainSupply;
use stay_cable::{Scenario, StayCableError};
use stay_cable_plot::{Spec, panels};

use super::film::RAIN;
use super::plots::lines;
use super::schema as s;
use super::{Figure, INVENTORY, Table, sidecar};
use crate::ReportError;
use crate::reproduce::FigureOutcome;
use crate::reproduce::inputs::Inputs;

/// The loads: the vortex method's plain cylinder, and Norberg's measured C_p (Re = 3900, a
/// third party's digitisation) with the vortex method's wall shear.
const LOADS: [&str; 2] = ["vortex", NORBERG];
const NORBERG: &str = "measured:norberg1994_mesnardo";

/// The speed whose histories are written and drawn, m/s (the light cable's first).
const DRAWN_SPEED: f64 = 10.0;

/// The field cable: its name in the example inventory, the mode reported to vibrate, and the
/// normal wind speed of its run (inside the observed 8-12 m/s of wind).
const FIELD: (&str, u32, f64) = ("Stavanger C1", 3, 8.0);

/// Every this many coupling intervals' ends a history row is written (20 ms at the default 5 ms).
const HISTORY_STRIDE: usize = 4;

const VORTEX_ROWS: &[(&str, &str)] = &[("load", "vortex")];
const NORBERG_ROWS: &[(&str, &str)] = &[("load", NORBERG)];
const VORTEX_FILM_ROWS: &[(&str, &str)] = &[("load", "vortex"), ("rivulet_motion", "film")];
const NORBERG_FILM_ROWS: &[(&str, &str)] = &[("load", NORBERG), ("rivulet_motion", "film")];

/// The figure (in the registry).
pub(super) const FIGURE: Figure = Figure {
    id: "film_cable",
    title: "The rain's film on the moving cable, both ways: the section under the loads at the film's rivulet, the film under the relative wind and the section's acceleration",
    compute: film_cable,
    csv: &[s::FILM_CABLE_HISTORY, s::FILM_CABLE_SUMMARY],
    plots: PLOTS,
};

/// The figure's plots: the amplitude of Y - Y0 with the film's and the held rivulet, and the
/// film's rivulet angle, under each load.
pub(super) const PLOTS: &[Spec] = &[panels(
    "film_cable",
    &[
        amplitude(VORTEX_ROWS, "amplitude of Y, the vortex method's load"),
        amplitude(NORBERG_ROWS, "amplitude of Y, measured C_p (Norberg)"),
        rivulet(
            VORTEX_FILM_ROWS,
            "the film's rivulet angle, the vortex method's load",
        ),
        rivulet(
            NORBERG_FILM_ROWS,
            "the film's rivulet angle, measured C_p (Norberg)",
        ),
    ],
    2,
)
.titled("The rain's film on the moving light cable at 10 m/s, 10 mm/h")];

const fn amplitude(rows: &'static [(&'static str, &'static str)], title: &'static str) -> Spec {
    lines(
        s::FILM_CABLE_HISTORY,
        "time_s",
        &["Y_amplitude_mm"],
        "film_cable",
    )
    .grouped_by("rivulet_motion")
    .where_rows(rows)
    .with_y_title("amplitude of Y - Y0 (mm)")
    .titled(title)
}

const fn rivulet(rows: &'static [(&'static str, &'static str)], title: &'static str) -> Spec {
    lines(
        s::FILM_CABLE_HISTORY,
        "time_s",
        &["rivulet_phi_deg"],
        "film_cable",
    )
    .where_rows(rows)
    .with_y_title("rivulet angle (deg)")
    .titled(title)
}

/// A cable of the figure: its name in the files, its scenario, its rain and its runs' speeds.
type FigureCable = (String, Scenario, RainSupply, Vec<f64>);

/// One run of the figure.
struct Job {
    cable: String,
    scenario: Scenario,
    rain: RainSupply,
    speed: f64,
    load: &'static str,
    motion: RivuletMotion,
    /// Whether its history is written (the light cable at the drawn speed).
    drawn: bool,
}

/// Compute and write the figure.
pub fn film_cable(inputs: &Inputs, out: &Path) -> Result<FigureOutcome, ReportError> {
    let (speeds, duration, field): (&[f64], f64, bool) = if inputs.quick {
        (&[DRAWN_SPEED], 2.0, false)
    } else {
        (&[DRAWN_SPEED, 12.0], 60.0, true)
    };
    let (intensity, inclination_deg, station) = RAIN;
    let light_rain = RainSupply::new(intensity, inclination_deg.to_radians(), station)
        .map_err(StayCableError::from)?;
    let mut cables: Vec<FigureCable> = vec![(
        "the paper's light cable".to_owned(),
        inputs.scenario.clone(),
        light_rain,
        speeds.to_vec(),
    )];
    let mut findings = Vec::new();
    if field {
        match field_cable(&inputs.scenario, intensity)? {
            Some(cable) => cables.push(cable),
            None => findings.push(format!(
                "{} has no mode {} in the example inventory: its runs are left out",
                FIELD.0, FIELD.1
            )),
        }
    }
    let mut jobs = Vec::new();
    for (k, (cable, scenario, rain, speeds)) in cables.iter().enumerate() {
        for (n, &speed) in speeds.iter().enumerate() {
            for load in LOADS {
                for motion in [RivuletMotion::Film, RivuletMotion::Held] {
                    jobs.push(Job {
                        cable: cable.clone(),
                        scenario: scenario.clone(),
                        rain: *rain,
                        speed,
                        load,
                        motion,
                        drawn: k == 0 && n == 0,
                    });
                }
            }
        }
    }
    let runs: Vec<MovingCableRun> = jobs
        .par_iter()
        .map(|job| {
            let mut study = MovingCableStudy::new(job.speed, job.rain);
            study.duration = duration;
            study.rivulet = job.motion;
            film_on_moving_cable(&job.scenario, &mean_load(job.load)?, &study)
        })
        .collect::<Result<_, StayCableError>>()?;
    let mut history = Table::of(&s::FILM_CABLE_HISTORY);
    let mut summary = Table::of(&s::FILM_CABLE_SUMMARY);
    // the jobs come in pairs, the film's run and then the held one
    for (pair, pair_runs) in jobs.chunks(2).zip(runs.chunks(2)) {
        for (job, run) in pair.iter().zip(pair_runs) {
            let motion = motion_name(job.motion);
            let end = end_name(run.end);
            let mut values = vec![job.speed];
            values.extend(summary_row(run, duration));
            summary.labelled_row(&[&job.cable, job.load, motion, &end], &values);
            if job.drawn {
                write_history(run, job.load, motion, &mut history);
            }
        }
        findings.push(run_text(&pair[0], &pair_runs[0], pair_runs.get(1)));
    }
    findings.push(
        "what this leaves out: the rivulet's inertia in the section's equations (the film's few \
         hundredths of a kilogram per metre against the section's mass), the film's own inertia \
         (the lubrication equation), the loads' dependence on the rivulet's size (the coefficient \
         set's rivulet) and the unsteady flow (the film sees the mean flow's load at the relative \
         wind); growth rates are of the rms displacement between the first and last windows of \
         whole periods across the wind (at most 10 s)"
            .to_owned(),
    );
    // the runs' study but for speed, duration and rivulet motion
    let defaults = MovingCableStudy::new(DRAWN_SPEED, light_rain);
    let mut files = vec![history.write(out)?, summary.write(out)?];
    files.push(sidecar(
        inputs,
        out,
        "film_cable",
        &files,
        &json!({
            "speeds_mps": speeds,
            "duration_s": duration,
            "coupling_interval_s": defaults.coupling_interval,
            "film_cells": defaults.film.numerics.cells,
            "rain_mm_per_h": intensity,
            "light_cable_rain": {"inclination_deg": inclination_deg, "station_m": station},
            "field_cable": if field { json!({"name": FIELD.0, "mode": FIELD.1, "U_normal_mps": FIELD.2}) } else { json!(null) },
            "loads": LOADS,
            "history_every_intervals": HISTORY_STRIDE,
        }),
    )?);
    Ok(FigureOutcome::computed(files, findings))
}

/// The field cable's mode section as `stay-cable assess` builds it (the default air and
/// gravity), in the scenario's coefficient set, with the rain of `intensity` mm/h drained at
/// its mid-length, and the speed of its run; `None` if the inventory lacks the cable or the mode.
fn field_cable(scenario: &Scenario, intensity: f64) -> Result<Option<FigureCable>, ReportError> {
    let (name, mode, speed) = FIELD;
    let params = AssessParams::default();
    let Some(cable) = read_csv(INVENTORY)?
        .into_iter()
        .map(|e| e.cable)
        .find(|c| c.name == name)
    else {
        return Ok(None);
    };
    let Some(section) = cable.mode_section(mode, params.air_density, params.gravity)? else {
        return Ok(None);
    };
    let rain = RainSupply::new(intensity, cable.inclination, 0.5 * cable.length)
        .map_err(StayCableError::from)?;
    Ok(Some((
        format!("{name} mode {mode}"),
        scenario.with_cable(section.section)?,
        rain,
        vec![speed],
    )))
}

fn motion_name(motion: RivuletMotion) -> &'static str {
    match motion {
        RivuletMotion::Film => "film",
        RivuletMotion::Held => "held",
    }
}

fn end_name(end: RunEnd) -> String {
    match end {
        RunEnd::Completed => "completed".to_owned(),
        RunEnd::NoRivuletAtStart => "no upper rivulet at the start".to_owned(),
        RunEnd::RivuletLost { time } => format!("rivulet lost at {time:.2} s"),
    }
}

/// The summary's numbers after the speed (NaN where a run has none).
fn summary_row(run: &MovingCableRun, duration: f64) -> Vec<f64> {
    let nan = f64::NAN;
    let window = run.standard_window();
    let end = run.records.last().map_or(0.0, |r| r.time);
    let rms = run.rms_displacement(end - window, end + 1e-9);
    let growth = run.growth_rate(window).unwrap_or([nan; 2]);
    let response = run.rivulet_response(end - window, end + 1e-9, run.natural_frequencies[1]);
    vec![
        duration,
        run.start_rivulet.map_or(nan, |r| r.angle.to_degrees()),
        run.start_rivulet.map_or(nan, |r| r.mass_per_length),
        run.linear_rate().unwrap_or(nan),
        growth[0],
        growth[1],
        1e3 * rms[0],
        1e3 * rms[1],
        response.map_or(nan, |r| r.per_displacement().to_degrees() / 1e3),
        response.map_or(nan, |r| r.phase_ahead_of_y.to_degrees()),
        run.share_without_rivulet(),
        if run.records.is_empty() {
            nan
        } else {
            run.water_drift()
        },
    ]
}

/// Every `HISTORY_STRIDE`-th record, with the amplitude of Y: sqrt(2) times its rms over the
/// period across the wind centred there (NaN within half a period of either end).
fn write_history(run: &MovingCableRun, load: &str, motion: &str, table: &mut Table) {
    for r in run.records.iter().step_by(HISTORY_STRIDE) {
        let amplitude = run.amplitude_across(r.time).map_or(f64::NAN, |a| 1e3 * a);
        table.labelled_row(
            &[load, motion, if r.rivulet_found { "found" } else { "kept" }],
            &[
                r.time,
                1e3 * r.displacement[0],
                1e3 * r.displacement[1],
                amplitude,
                r.rivulet_angle.to_degrees(),
                r.rivulet_mass,
                r.beta.to_degrees(),
            ],
        );
    }
}

/// The finding of one coupled run, beside its held run.
fn run_text(job: &Job, run: &MovingCableRun, held: Option<&MovingCableRun>) -> String {
    let head = format!(
        "{}, {} m/s normal, load `{}`",
        job.cable, job.speed, job.load
    );
    let Some(start) = run.start_rivulet else {
        return format!("{head}: no upper rivulet in the steady film, nothing run");
    };
    let window = run.standard_window();
    let rate = |r: &MovingCableRun| r.growth_rate(window).map_or(f64::NAN, |g| g[1]);
    let end = run.records.last().map_or(0.0, |r| r.time);
    let response = run
        .rivulet_response(end - window, end + 1e-9, run.natural_frequencies[1])
        .map_or("no rivulet response read".to_owned(), |r| {
            format!(
                "the rivulet rocks {:.2} deg per mm of Y, {:.0} deg ahead of Y",
                r.per_displacement().to_degrees() / 1e3,
                r.phase_ahead_of_y.to_degrees()
            )
        });
    format!(
        "{head}: rivulet at {:.1} deg with {:.3} kg/m at the start; growth rate of Y {:+.4} 1/s \
         with the film's rivulet, {:+.4} held, the linear model's {:+.4}; {response}; no upper \
         rivulet at {:.1} % of the intervals' ends; water drift {:.0e}; {}",
        start.angle.to_degrees(),
        start.mass_per_length,
        rate(run),
        held.map_or(f64::NAN, rate),
        run.linear_rate().unwrap_or(f64::NAN),
        100.0 * run.share_without_rivulet(),
        run.water_drift(),
        end_name(run.end)
    )
}
