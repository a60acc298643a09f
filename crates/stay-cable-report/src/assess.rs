//! `stay-cable assess --cables FILE [--out DIR]`: the rain-wind risk of every cable of an
//! inventory (CSV or TOML, `stay_cable::assess::inventory`), with the damping each mode needs and
//! the damper that gives it; with `--model strip` also the whole cable from strips along its span
//! beside the section model (the `strip` module).
//!
//! Writes `assessment.csv` (one row per cable and mode), `speeds.csv` (one row per cable, mode
//! and wind speed), one plot per cable (required damping against wind speed, with the cable's
//! own damping and the Sc = 10 criterion as lines) and `report.md`, all atomically. A bad
//! inventory is refused with exit code 2 and a message naming the row, the column and the value.

use std::fmt::Write as _;
use std::path::{Path, PathBuf};

use rayon::prelude::*;
use stay_cable::assess::inventory::{InventoryEntry, read_csv, read_toml};
use stay_cable::assess::{
    AssessParams, CableAssessment, FilmCoupling, ModeAssessment, RequiredDamping, RivuletInput,
    SCRUTON_CRITERION, SpeedOutcome, assess_cable_with_ensemble, scruton, speed_grid,
};
use stay_cable::experiments::film_load::mean_load;
use stay_cable::uncertainty::{EnsembleParams, ensemble};
use stay_cable::{Scenario, StayCableError};
use stay_cable_plot::{Chart, ChartLevel, ChartSeries, LevelStyle, render_chart};

mod rain;
mod strip;

use rain::{rain, rivulet_source, rivulet_text, with_rain};
use strip::{StripArgs, strip_outputs};

use crate::ReportError;
use crate::case::CaseError;
use crate::output::{prepare_output_folder, revision, write_atomic};
use crate::reproduce::figures::speed_ranges_text;

/// Arguments of `assess`.
#[derive(clap::Args)]
pub struct Args {
    /// The cable inventory: CSV with a header row, or TOML with `[[cable]]` tables (by extension).
    #[arg(long)]
    cables: PathBuf,
    /// Output folder.
    #[arg(long, default_value = "target/assess")]
    out: PathBuf,
    /// R_c of the rivulet's aerodynamic damping, m.
    #[arg(long, default_value_t = 0.0)]
    characteristic_radius: f64,
    /// Air density, kg/m^3.
    #[arg(long, default_value_t = 1.25)]
    air_density: f64,
    /// Step of the free-stream wind speeds, m/s.
    #[arg(long, default_value_t = 0.1)]
    speed_step: f64,
    /// Largest free-stream wind speed, m/s.
    #[arg(long, default_value_t = 30.0)]
    max_speed: f64,
    /// Coefficient sets in the ensemble behind the probabilities (0: none).
    #[arg(long, default_value_t = 200)]
    members: usize,
    /// Rain intensity, mm/h: every cable's rivulet is then the one the rain's water film forms
    /// (the film rule, docs/film.md), at the cable's own `rain_station_m` or at mid-length, in
    /// place of its assumed `rivulet_mass_kg_per_m`.
    #[arg(long, allow_hyphen_values = true)]
    rain_intensity: Option<f64>,
    /// The air's mean load on the rain's film: `vortex` (the vortex method's plain cylinder,
    /// the default), `measured:SET` (a measured C_p set of crates/aero-data/data/measured with
    /// the vortex method's wall shear, e.g. `measured:norberg1994_mesnardo`), `atlas:PHI` (the
    /// vortex method's load with the rivulet on the body at PHI degrees), or a CSV file with
    /// the columns phi_deg, C_p and (optional) cf_sqrt_Re_D, `#` lines its provenance.
    #[arg(long)]
    mean_load: Option<String>,
    /// How the rain's film and the mean flow are coupled: `one-way` (the film under the load
    /// named by --mean-load) or `both-ways` (then each rivulet carried to where the film under
    /// the load of its own body, the default set's load atlas, holds it; docs/film.md).
    #[arg(long, value_enum, default_value_t = Coupling::OneWay)]
    film_coupling: Coupling,
    /// The strip model of the whole cable (`--model strip`).
    #[command(flatten)]
    strip: StripArgs,
}

/// `--film-coupling`.
#[derive(Clone, Copy, Debug, PartialEq, Eq, clap::ValueEnum)]
pub enum Coupling {
    /// The film under the mean load alone.
    OneWay,
    /// The rivulet carried to where the film under its own body holds it.
    BothWays,
}

/// Run the command.
pub fn run(args: &Args) -> Result<(), ReportError> {
    // the flag is refused as given, in mm/h, before anything is read or computed
    if let Some(intensity) = args.rain_intensity
        && !(intensity.is_finite() && intensity > 0.0)
    {
        return Err(CaseError::InvalidFlag {
            flag: "rain-intensity",
            value: intensity,
            requirement: "finite and > 0 (mm/h)",
        }
        .into());
    }
    let text = std::fs::read_to_string(&args.cables).map_err(|source| ReportError::InputFile {
        path: args.cables.clone(),
        source,
    })?;
    let is_toml = args.cables.extension().is_some_and(|e| e == "toml");
    let entries = if is_toml {
        read_toml(&text)?
    } else {
        read_csv(&text)?
    };
    let entries = with_rain(entries, args.rain_intensity);
    let load = args.mean_load.as_deref().map(mean_load).transpose()?;
    // a folder that cannot take the outputs is refused before the assessment runs
    prepare_output_folder(&args.out)?;
    let mut params = AssessParams::default()
        .with_wind_speeds(speed_grid(args.speed_step, args.max_speed))
        .with_characteristic_radius(args.characteristic_radius)
        .with_air_density(args.air_density);
    if let Some(load) = load {
        params = params.with_mean_load(load);
    }
    if args.film_coupling == Coupling::BothWays {
        params = params.with_film_coupling(FilmCoupling::BothWays);
    }
    let scenario = Scenario::paper_light()?;
    let started = std::time::Instant::now();
    let members = match args.members {
        0 => Vec::new(),
        n => {
            let ensemble_params = EnsembleParams {
                members: n,
                ..EnsembleParams::default()
            };
            ensemble(&scenario, ensemble_params)?.unwrap_or_default()
        }
    };
    let assessments = entries
        .par_iter()
        .map(|e| assess_cable_with_ensemble(&scenario, &members, &e.cable, &params))
        .collect::<Result<Vec<_>, StayCableError>>()?;
    let seconds = started.elapsed().as_secs_f64();
    let out = &args.out;
    write_atomic(
        &out.join("assessment.csv"),
        &summary_csv(&entries, &assessments, &params)?,
    )?;
    write_atomic(&out.join("speeds.csv"), &speeds_csv(&assessments)?)?;
    let mut plots = Vec::new();
    for a in &assessments {
        plots.push(plot_required_damping(out, a, &params)?);
    }
    let mut report = report(
        args,
        members.len(),
        &entries,
        &assessments,
        &params,
        &plots,
        seconds,
    );
    if args.strip.wanted() {
        report.push_str(&strip_outputs(
            &args.strip,
            &scenario,
            &assessments,
            &params,
            out,
        )?);
    }
    write_atomic(&out.join("report.md"), report.as_bytes())?;
    #[allow(clippy::print_stdout)] // the command's output
    {
        println!(
            "assessed {} cables ({} modes) in {seconds:.2} s; wrote {}",
            assessments.len(),
            assessments.iter().map(|a| a.modes.len()).sum::<usize>(),
            out.join("report.md").display()
        );
    }
    Ok(())
}

fn yes_no(b: bool) -> &'static str {
    if b { "yes" } else { "no" }
}

fn csv_bytes(rows: Vec<Vec<String>>) -> Result<Vec<u8>, ReportError> {
    let mut writer = csv::Writer::from_writer(Vec::new());
    for row in rows {
        writer
            .write_record(&row)
            .map_err(|e| ReportError::Incomplete {
                path: PathBuf::from("assessment csv"),
                missing: e.to_string(),
            })?;
    }
    writer.into_inner().map_err(|e| ReportError::Incomplete {
        path: PathBuf::from("assessment csv"),
        missing: e.to_string(),
    })
}

fn number(x: f64) -> String {
    if x.is_finite() {
        format!("{x:.6e}")
    } else {
        String::new()
    }
}

/// The required damping of a mode as a status word and a number.
fn required_text(mode: &ModeAssessment) -> (&'static str, f64) {
    let (ratio, _) = mode.required_damping();
    if !mode.at_risk() && ratio == 0.0 {
        ("none", 0.0)
    } else if ratio.is_finite() {
        ("ratio", ratio)
    } else {
        ("unreachable", f64::NAN)
    }
}

fn summary_csv(
    entries: &[InventoryEntry],
    assessments: &[CableAssessment],
    params: &AssessParams,
) -> Result<Vec<u8>, ReportError> {
    let header = [
        "cable",
        "mode",
        "frequency_out_of_plane_Hz",
        "frequency_in_plane_Hz",
        "normal_wind_ratio",
        "at_risk",
        "P_at_risk",
        "unstable_free_stream_speeds",
        "worst_wind_speed_mps",
        "worst_stability_index",
        "worst_reduced_velocity",
        "rivulet_mode_unstable",
        "required_damping",
        "required_damping_ratio",
        "required_damping_at_mps",
        "damping_non_monotone",
        "required_scruton",
        "own_damping_ratio",
        "rivulet_damping_ratio",
        "rivulet_damping_N_s_per_m",
        "rivulet_source",
        "assumed_rivulet_mass_kg_per_m",
        "rain_intensity_mm_per_h",
        "rain_station_m",
        "rain_film_water_kg_per_m",
        "film_onset_normal_speed_mps",
        "own_scruton",
        "meets_scruton_criterion",
        "damping_margin",
        "damper_relative_position",
        "damper_coefficient_N_s_per_m",
        "source",
    ];
    let mut rows = vec![header.iter().map(|s| (*s).to_owned()).collect()];
    for (entry, a) in entries.iter().zip(assessments) {
        let own = a.cable.damping.out_of_plane.min(a.cable.damping.in_plane);
        for m in &a.modes {
            let worst = m.worst();
            let (status, ratio) = required_text(m);
            let (_, at) = m.required_damping();
            let worst_lambda = worst.and_then(|v| match v.outcome {
                SpeedOutcome::Analysed {
                    stability_index, ..
                } => Some(stability_index),
                SpeedOutcome::NoEquilibrium => None,
            });
            rows.push(vec![
                a.cable.name.clone(),
                m.section.mode.to_string(),
                number(m.section.frequency_out_of_plane),
                number(m.section.frequency_in_plane),
                number(a.normal_wind.speed_ratio),
                yes_no(m.at_risk()).to_owned(),
                m.probability_at_risk.map_or(String::new(), number),
                speed_ranges_text(&m.unstable_ranges(), "none"),
                worst.map_or(String::new(), |v| number(v.wind_speed)),
                worst_lambda.map_or(String::new(), number),
                worst.map_or(String::new(), |v| number(v.reduced_velocity)),
                yes_no(m.has_rivulet_mode()).to_owned(),
                status.to_owned(),
                number(ratio),
                at.map_or(String::new(), number),
                yes_no(m.damping_non_monotone()).to_owned(),
                number(scruton(&a.cable, ratio, params.air_density)),
                number(own),
                number(a.cable.damping.rivulet),
                // with a rain film m_r, and so c_phi, changes with the speed
                match a.cable.rivulet {
                    RivuletInput::Mass(_) => number(m.section.section.damping_rivulet),
                    RivuletInput::Rain { .. } => String::new(),
                },
                rivulet_source(a).to_owned(),
                a.cable.rivulet.assumed_mass().map_or(String::new(), number),
                rain(a).map_or(String::new(), |(i, _)| number(i)),
                rain(a).map_or(String::new(), |(_, s)| number(s)),
                a.film
                    .as_ref()
                    .map_or(String::new(), |f| number(f.supply.water_per_length)),
                a.film
                    .as_ref()
                    .and_then(|f| f.onset_normal_speed())
                    .map_or(String::new(), number),
                number(a.scruton_number),
                yes_no(a.scruton_number >= SCRUTON_CRITERION).to_owned(),
                number(own - ratio),
                a.damper
                    .map_or(String::new(), |d| number(d.relative_position)),
                a.damper.map_or(String::new(), |d| number(d.coefficient)),
                entry.source.clone(),
            ]);
        }
    }
    csv_bytes(rows)
}

fn speeds_csv(assessments: &[CableAssessment]) -> Result<Vec<u8>, ReportError> {
    let header = [
        "cable",
        "mode",
        "U_mps",
        "U_normal_mps",
        "reduced_velocity",
        "outcome",
        "phi0_deg",
        "rivulet_mass_kg_per_m",
        "stability_index",
        "mode_character",
        "required_damping",
        "required_damping_ratio",
        "also_stable_at_ratio",
        "P_unstable",
    ];
    let mut rows = vec![header.iter().map(|s| (*s).to_owned()).collect()];
    for a in assessments {
        for m in &a.modes {
            for v in &m.speeds {
                let mut row = vec![
                    a.cable.name.clone(),
                    m.section.mode.to_string(),
                    number(v.wind_speed),
                    number(v.normal_wind_speed),
                    number(v.reduced_velocity),
                ];
                match v.outcome {
                    SpeedOutcome::NoEquilibrium => {
                        let none = match a.cable.rivulet {
                            RivuletInput::Mass(_) => "no equilibrium",
                            RivuletInput::Rain { .. } => "no upper rivulet",
                        };
                        row.extend([none.to_owned(), String::new(), String::new()]);
                        row.extend([String::new(), String::new(), String::new(), String::new()]);
                        row.push(String::new());
                    }
                    SpeedOutcome::Analysed {
                        phi0,
                        rivulet_mass,
                        stability_index,
                        mode_character,
                        required,
                    } => {
                        let also = match required {
                            RequiredDamping::Ratio { also_stable_at, .. } => also_stable_at,
                            _ => None,
                        };
                        // the status names an unreachable ratio; the number column stays empty
                        let ratio = Some(required.ratio()).filter(|r| r.is_finite());
                        row.extend([
                            (if stability_index > 0.0 {
                                "unstable"
                            } else {
                                "stable"
                            })
                            .to_owned(),
                            number(phi0.to_degrees()),
                            number(rivulet_mass),
                            number(stability_index),
                            number(mode_character),
                            required.status().to_owned(),
                            ratio.map_or(String::new(), number),
                            also.map_or(String::new(), number),
                        ]);
                    }
                }
                row.push(v.probability_unstable.map_or(String::new(), number));
                rows.push(row);
            }
        }
    }
    csv_bytes(rows)
}

/// Required damping ratio (%) against U for each mode, with the cable's own damping and the
/// Sc = 10 damping as horizontal lines; speeds without an equilibrium or beyond reach are gaps.
/// Writes the SVG and the PNG; returns the SVG's name (the report links it).
fn plot_required_damping(
    out: &Path,
    a: &CableAssessment,
    params: &AssessParams,
) -> Result<String, ReportError> {
    let own = 100.0 * a.cable.damping.out_of_plane.min(a.cable.damping.in_plane);
    let criterion = 100.0 * SCRUTON_CRITERION / scruton(&a.cable, 1.0, params.air_density);
    let series: Vec<ChartSeries> = a
        .modes
        .iter()
        .map(|m| {
            // one run per stretch of speeds with a finite requirement: gaps are not joined
            let mut runs: Vec<Vec<(f64, f64)>> = vec![Vec::new()];
            for v in &m.speeds {
                let r = 100.0 * v.required_ratio();
                let analysed = matches!(v.outcome, SpeedOutcome::Analysed { .. });
                match (analysed && r.is_finite(), runs.last_mut()) {
                    (true, Some(run)) => run.push((v.wind_speed, r)),
                    (false, Some(run)) if !run.is_empty() => runs.push(Vec::new()),
                    _ => {}
                }
            }
            ChartSeries {
                label: format!("mode {}", m.section.mode),
                runs,
            }
        })
        .collect();
    let top = series
        .iter()
        .flat_map(|s| s.runs.iter().flatten().map(|&(_, r)| r))
        .fold(own.max(criterion), f64::max)
        .max(1e-3)
        * 1.15;
    let (u_lo, u_hi) = params
        .wind_speeds
        .iter()
        .fold((f64::INFINITY, f64::NEG_INFINITY), |(a, b), &u| {
            (a.min(u), b.max(u))
        });
    let stem: String = a
        .cable
        .name
        .chars()
        .map(|c| if c.is_ascii_alphanumeric() { c } else { '_' })
        .collect();
    let chart = Chart {
        stem: format!("required_damping_{stem}"),
        title: format!(
            "{}: damping needed against rain-wind instability",
            a.cable.name
        ),
        x_title: "U, free stream (m/s)".to_owned(),
        y_title: "required damping ratio (% of critical)".to_owned(),
        x_range: (u_lo, u_hi),
        y_range: (0.0, top),
        series,
        levels: vec![
            ChartLevel {
                value: own,
                label: "cable's own damping".to_owned(),
                style: LevelStyle::Own,
            },
            ChartLevel {
                value: criterion,
                label: "Sc = 10 (FHWA)".to_owned(),
                style: LevelStyle::Criterion,
            },
        ],
    };
    let files = render_chart(&chart)?;
    for file in &files {
        write_atomic(&out.join(&file.name), &file.bytes)?;
    }
    Ok(format!("{}.svg", chart.stem))
}

fn report(
    args: &Args,
    members: usize,
    entries: &[InventoryEntry],
    assessments: &[CableAssessment],
    params: &AssessParams,
    plots: &[String],
    seconds: f64,
) -> String {
    let mut md = String::new();
    let _ = writeln!(
        md,
        "# Rain-wind assessment of {}\n\nCode revision {}; {} cables, {} wind speeds from {} to {} m/s \
         (free stream), R_c = {} m, air density {} kg/m^3; the project's default coefficient set; \
         {members} coefficient sets behind P(at risk) (parametric bootstrap within the set's \
         intervals, seed 2004; none if 0); {seconds:.2} s. Scruton number Sc = m zeta / (rho D^2) (FHWA-HRT-05-083; criterion Sc >= \
         {SCRUTON_CRITERION}). The model, its approximations and how to read this table: \
         docs/assess.md of the project.\n",
        args.cables.display(),
        revision(),
        entries.len(),
        params.wind_speeds.len(),
        params.wind_speeds.first().copied().unwrap_or(f64::NAN),
        params.wind_speeds.last().copied().unwrap_or(f64::NAN),
        params.characteristic_radius,
        params.air_density,
        members = members,
    );
    let paper = stay_cable::assess::paper_rivulet_damping_ratio();
    let given: Vec<&str> = assessments
        .iter()
        .filter(|a| a.cable.damping.rivulet.to_bits() != paper.to_bits())
        .map(|a| a.cable.name.as_str())
        .collect();
    let _ = writeln!(
        md,
        "Rivulet damping: zeta_phi = c_phi / (2 m_r R omega_x) = {paper:.4} (the paper's light case) \
         for every cable{}; its c_phi in N s/m per mode is in `assessment.csv` \
         (`rivulet_damping_N_s_per_m`).\n",
        if given.is_empty() {
            String::new()
        } else {
            format!(" but {} (their `rivulet_damping_ratio`)", given.join(", "))
        }
    );
    md.push_str(&rivulet_text(assessments));
    md.push_str(
        "| cable | mode | f_x (Hz) | at risk | P(at risk) | unstable at U (free stream) | worst U (m/s) | U/(f D) there | \
         required zeta | own zeta | own Sc | damper x_d/L | source |\n|---|---|---|---|---|---|---|---|---|---|---|---|---|\n",
    );
    for (entry, a) in entries.iter().zip(assessments) {
        let own = a.cable.damping.out_of_plane.min(a.cable.damping.in_plane);
        for m in &a.modes {
            let worst = m.worst();
            let (status, ratio) = required_text(m);
            let required = match status {
                "ratio" => format!("{:.3} %", 100.0 * ratio),
                "unreachable" => "not by cable damping".to_owned(),
                _ => "none".to_owned(),
            };
            let _ = writeln!(
                md,
                "| {} | {} | {:.3} | {} | {} | {} | {} | {} | {required} | {:.3} % | {:.2} | {} | {} |",
                a.cable.name,
                m.section.mode,
                m.section.frequency_out_of_plane,
                yes_no(m.at_risk()),
                m.probability_at_risk
                    .map_or("-".to_owned(), |p| format!("{:.0} %", 100.0 * p)),
                speed_ranges_text(&m.unstable_ranges(), "none"),
                worst.map_or("-".to_owned(), |v| format!("{:.1}", v.wind_speed)),
                worst.map_or("-".to_owned(), |v| format!("{:.0}", v.reduced_velocity)),
                100.0 * own,
                a.scruton_number,
                a.damper
                    .map_or("-".to_owned(), |d| format!("{:.4}", d.relative_position)),
                entry.source,
            );
        }
    }
    md.push_str("\n## Required damping against wind speed\n\n");
    for plot in plots {
        let _ = writeln!(md, "![{plot}]({plot})\n");
    }
    md
}
