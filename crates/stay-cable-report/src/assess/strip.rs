//! `assess --model strip`: every cable also assessed as a whole, from strips along its span
//! (`stay_cable::assess::strip`), beside the section model of each mode.
//!
//! Writes `strip_modes.csv` (one row per cable, mode and wind speed: Lambda_n from the strips and
//! Lambda from the section) and `strip_speeds.csv` (one row per cable and wind speed: the strip
//! model's leading eigenvalue, the mode and plane that lead it, its rivulet share and the wetted
//! share of the span), and a section of `report.md` comparing the unstable speeds of each mode.

use std::fmt::Write as _;

use rayon::prelude::*;
use stay_cable::assess::{
    AssessParams, CableAssessment, SpeedOutcome, StripAssessment, StripParams, WindProfile,
    assess_cable_strips,
};
use stay_cable::{Scenario, StayCableError};

use super::{csv_bytes, number};
use crate::ReportError;
use crate::output::write_atomic;
use crate::reproduce::figures::speed_ranges_text;

/// `--model`.
#[derive(Clone, Copy, Debug, PartialEq, Eq, clap::ValueEnum)]
pub enum Model {
    /// Each mode as a section at one station (the paper's model projected on a string mode).
    Section,
    /// Also the whole cable from strips along the span, beside the section model.
    Strip,
}

/// The strip model's flags.
#[derive(clap::Args)]
pub struct StripArgs {
    /// `section` (each mode a section at one station) or `strip` (also the whole cable from
    /// strips along the span, beside the section model; a rain's rivulet from its film at five
    /// stations along the span).
    #[arg(long, value_enum, default_value_t = Model::Section)]
    model: Model,
    /// Strips along the span (`--model strip`).
    #[arg(long, default_value_t = 40)]
    strips: usize,
    /// The wind's profile with height (`--model strip`): `uniform`, `power:A` (U (z / z_ref)^A)
    /// or `log:Z0` (U ln(z / Z0) / ln(z_ref / Z0), Z0 in m).
    #[arg(long, default_value = "uniform", value_parser = parse_profile)]
    wind_profile: WindProfile,
    /// The height at which the wind speeds are given, m (`--model strip`).
    #[arg(long, default_value_t = 10.0)]
    reference_height: f64,
    /// The lower anchorage's height above the ground or water, m (`--model strip`).
    #[arg(long, default_value_t = 10.0)]
    deck_height: f64,
}

fn parse_profile(text: &str) -> Result<WindProfile, String> {
    text.parse().map_err(|e: StayCableError| e.to_string())
}

impl StripArgs {
    /// Whether the strip model was asked for.
    pub fn wanted(&self) -> bool {
        self.model == Model::Strip
    }

    fn params(&self) -> StripParams {
        StripParams::default()
            .with_strips(self.strips)
            .with_profile(self.wind_profile, self.reference_height, self.deck_height)
    }
}

/// Run the strip model on every cable, write its tables, and return the report's section.
///
/// # Errors
/// A strip parameter out of range, a strip section refused, an output not written.
pub fn strip_outputs(
    args: &StripArgs,
    scenario: &Scenario,
    sections: &[CableAssessment],
    params: &AssessParams,
    out: &std::path::Path,
) -> Result<String, ReportError> {
    let strip = args.params();
    let started = std::time::Instant::now();
    let strips = sections
        .par_iter()
        .map(|a| assess_cable_strips(scenario, &a.cable, params, &strip))
        .collect::<Result<Vec<_>, StayCableError>>()?;
    let seconds = started.elapsed().as_secs_f64();
    write_atomic(&out.join("strip_modes.csv"), &modes_csv(sections, &strips)?)?;
    write_atomic(&out.join("strip_speeds.csv"), &speeds_csv(&strips)?)?;
    Ok(report_section(&strip, sections, &strips, seconds))
}

fn section_lambda(outcome: SpeedOutcome) -> f64 {
    match outcome {
        SpeedOutcome::Analysed {
            stability_index, ..
        } => stability_index,
        SpeedOutcome::NoEquilibrium => f64::NAN,
    }
}

fn modes_csv(
    sections: &[CableAssessment],
    strips: &[StripAssessment],
) -> Result<Vec<u8>, ReportError> {
    let mut rows = vec![
        [
            "cable",
            "mode",
            "wind_speed_m_per_s",
            "strip_Lambda",
            "section_Lambda",
            "strip_wet_fraction",
        ]
        .map(str::to_owned)
        .to_vec(),
    ];
    for (a, s) in sections.iter().zip(strips) {
        for (index, mode) in a.modes.iter().enumerate() {
            for (v, speed) in mode.speeds.iter().zip(&s.speeds) {
                rows.push(vec![
                    a.cable.name.clone(),
                    mode.section.mode.to_string(),
                    number(v.wind_speed),
                    number(speed.mode_indices[index]),
                    number(section_lambda(v.outcome)),
                    number(speed.wet_fraction),
                ]);
            }
        }
    }
    csv_bytes(rows)
}

fn speeds_csv(strips: &[StripAssessment]) -> Result<Vec<u8>, ReportError> {
    let mut rows = vec![
        [
            "cable",
            "wind_speed_m_per_s",
            "growth_rate_per_s",
            "leading_mode",
            "leading_plane",
            "leading_frequency_Hz",
            "leading_rivulet_share",
            "wet_fraction",
            "required_damping_status",
            "required_damping_ratio",
        ]
        .map(str::to_owned)
        .to_vec(),
    ];
    for s in strips {
        for speed in &s.speeds {
            let plane = if speed.leading_mode.1 == 0 {
                "out_of_plane"
            } else {
                "in_plane"
            };
            rows.push(vec![
                s.cable.clone(),
                number(speed.wind_speed),
                number(speed.growth_rate),
                speed.leading_mode.0.to_string(),
                plane.to_owned(),
                number(speed.leading_frequency),
                number(speed.leading_rivulet_share),
                number(speed.wet_fraction),
                speed.required_damping.status().to_owned(),
                number(speed.required_damping.ratio()),
            ]);
        }
    }
    csv_bytes(rows)
}

fn profile_text(strip: &StripParams) -> String {
    match strip.profile {
        WindProfile::Uniform => "a uniform wind".to_owned(),
        WindProfile::PowerLaw { exponent } => format!(
            "a power-law wind U (z / {} m)^{exponent} over a lower anchorage at {} m",
            strip.reference_height, strip.deck_height
        ),
        WindProfile::Logarithmic { roughness_length } => format!(
            "a logarithmic wind (z_0 = {roughness_length} m) given at {} m over a lower anchorage \
             at {} m",
            strip.reference_height, strip.deck_height
        ),
    }
}

fn report_section(
    strip: &StripParams,
    sections: &[CableAssessment],
    strips: &[StripAssessment],
    seconds: f64,
) -> String {
    let mut md = String::new();
    let _ = writeln!(
        md,
        "\n## The strip model: the whole cable\n\n{} strips along each span, {}, the sag's slope \
         in each strip's inclination, each strip's rivulet at the equilibrium of its own normal \
         speed (dry where there is none), projected on the modes (Irvine's shapes for the \
         symmetric in-plane modes under sag); one rivulet friction c_phi for the whole cable, the \
         lowest assessed mode's (the section model gives each mode its own); {seconds:.2} s. \
         Lambda_n is the leading eigenvalue each mode leads, Re(lambda) / omega_x,n. Tables: \
         `strip_modes.csv`, `strip_speeds.csv`; the model: docs/assess.md.\n",
        strip.strips,
        profile_text(strip),
    );
    md.push_str(
        "| cable | mode | unstable at U, section | unstable at U, strips | largest Lambda_n, strips | \
         wetted span there |\n|---|---|---|---|---|---|\n",
    );
    for (a, s) in sections.iter().zip(strips) {
        for (index, mode) in a.modes.iter().enumerate() {
            let worst = s
                .speeds
                .iter()
                .filter(|v| v.mode_indices[index].is_finite())
                .max_by(|x, y| x.mode_indices[index].total_cmp(&y.mode_indices[index]));
            let _ = writeln!(
                md,
                "| {} | {} | {} | {} | {} | {} |",
                a.cable.name,
                mode.section.mode,
                speed_ranges_text(&mode.unstable_ranges(), "none"),
                speed_ranges_text(&s.unstable_ranges(index), "none"),
                worst.map_or("-".to_owned(), |v| format!(
                    "{:.2e} at {:.1} m/s",
                    v.mode_indices[index], v.wind_speed
                )),
                worst.map_or("-".to_owned(), |v| format!(
                    "{:.0} %",
                    100.0 * v.wet_fraction
                )),
            );
        }
    }
    md.push_str(
        "\nThe modal system's required damping: the smallest ratio, the same for every mode in \
         both planes, at which no mode leads a growing eigenvalue, over the speeds (bisected to \
         the section search's tolerance).\n\n| cable | required zeta, strips | at U (m/s) | own \
         zeta |\n|---|---|---|---|\n",
    );
    for (a, s) in sections.iter().zip(strips) {
        let worst = s.speeds.iter().max_by(|x, y| {
            x.required_damping
                .ratio()
                .total_cmp(&y.required_damping.ratio())
        });
        let (required, at) = match worst {
            Some(v) if v.required_damping.ratio() > 0.0 => (
                match v.required_damping.ratio() {
                    r if r.is_finite() => format!("{:.3} %", 100.0 * r),
                    _ => "not by cable damping".to_owned(),
                },
                format!("{:.1}", v.wind_speed),
            ),
            _ => ("none".to_owned(), "-".to_owned()),
        };
        let own = a.cable.damping.out_of_plane.min(a.cable.damping.in_plane);
        let _ = writeln!(
            md,
            "| {} | {required} | {at} | {:.3} % |",
            a.cable.name,
            100.0 * own
        );
    }
    md
}
