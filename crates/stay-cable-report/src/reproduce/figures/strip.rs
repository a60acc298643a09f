//! The `strip` figure: three field cables of the example inventory as whole cables, from strips
//! along the span (`stay_cable::assess::strip`), beside the section model of each mode: Lambda
//! per mode against the free-stream speed.

use std::path::Path;

use serde_json::json;
use stay_cable::assess::inventory::read_csv;
use stay_cable::assess::{
    AssessParams, SpeedOutcome, StripParams, WetPlacement, assess_cable, assess_cable_strips,
    critical_wet_length, speed_grid,
};
use stay_cable_plot::{Spec, YScale, panels};

use super::plots::lines;
use super::schema as s;
use super::{Figure, INVENTORY, Table, sidecar, speed_ranges_text};
use crate::ReportError;
use crate::reproduce::FigureOutcome;
use crate::reproduce::inputs::Inputs;

/// The cables drawn: the observed mode 3 of Stavanger, a long Fred Hartman stay, the control.
const CABLES: [&str; 3] = ["Stavanger C1", "Fred Hartman 20S", "East China Sea CAC20"];

/// The figure (in the registry).
pub(super) const FIGURE: Figure = Figure {
    id: "strip",
    title: "The whole cable from strips beside the section model: Lambda per mode against U for three field cables",
    compute: strip,
    csv: &[s::STRIP_LAMBDA, s::STRIP_WET_LENGTH],
    plots: PLOTS,
};

/// The figure's plots: one row per cable, the strips on
/// the left and the sections on the right, a colour per mode in both.
pub(super) const PLOTS: &[Spec] = &[panels(
    "strip",
    &[
        cable_panel(
            STAVANGER,
            STRIPS,
            "Stavanger C1, 40 strips (observed: mode 3 at 8-12 m/s)",
        ),
        cable_panel(STAVANGER, SECTIONS, "Stavanger C1, each mode's section"),
        cable_panel(
            HARTMAN,
            STRIPS,
            "Fred Hartman 20S, 40 strips (observed: mostly mode 1, 10-15 m/s)",
        ),
        cable_panel(HARTMAN, SECTIONS, "Fred Hartman 20S, each mode's section"),
        cable_panel(
            CONTROL,
            STRIPS,
            "East China Sea CAC20, 40 strips (control: vortex-induced, 4-6 m/s)",
        ),
        cable_panel(
            CONTROL,
            SECTIONS,
            "East China Sea CAC20, each mode's section",
        ),
    ],
    2,
)
.titled(
    "Lambda per mode against U: the whole cable from strips (left) and each mode's section (right)",
)];

/// The strip figure's y axes run over +-this: the onset spikes (up to 0.14) would flatten the
/// bands of a few 1e-3 the findings list.
const STRIP_CLIP: f64 = 0.005;

const STAVANGER: &[(&str, &str)] = &[("cable", "Stavanger C1")];
const HARTMAN: &[(&str, &str)] = &[("cable", "Fred Hartman 20S")];
const CONTROL: &[(&str, &str)] = &[("cable", "East China Sea CAC20")];
const STRIPS: (&[&str], &str) = (&["strip_Lambda"], "Lambda_n, whole cable");
const SECTIONS: (&[&str], &str) = (&["section_Lambda"], "Lambda, each mode's section");

/// One cable's panel (its rows chosen by `cable`): one model's Lambda (`ys`: its column and its
/// axis title) per mode over 5-16 m/s.
const fn cable_panel(
    cable: &'static [(&'static str, &'static str)],
    ys: (&'static [&'static str], &'static str),
    title: &'static str,
) -> Spec {
    lines(s::STRIP_LAMBDA, "U_mps", ys.0, "strip")
        .with_y_title(ys.1)
        .with_y_scale(YScale::Clipped {
            lo: -STRIP_CLIP,
            hi: STRIP_CLIP,
        })
        .grouped_by("mode")
        .where_rows(cable)
        .from(5.0)
        .until(16.0)
        .titled(title)
}

/// Compute and write the figure.
pub fn strip(inputs: &Inputs, out: &Path) -> Result<FigureOutcome, ReportError> {
    let entries = read_csv(INVENTORY)?;
    // 40 strips in the quick run too: the control cable's mode 30 needs more than 30
    let (step, strips) = (if inputs.quick { 0.5 } else { 0.05 }, 40);
    let params = AssessParams::default().with_wind_speeds(speed_grid(step, 18.0));
    let strip = StripParams::default().with_strips(strips);
    let mut table = Table::of(&s::STRIP_LAMBDA);
    let mut lengths = Table::of(&s::STRIP_WET_LENGTH);
    let mut findings = Vec::new();
    for name in CABLES {
        let Some(entry) = entries.iter().find(|e| e.cable.name == name) else {
            continue;
        };
        let section = assess_cable(&inputs.scenario, &entry.cable, &params)?;
        let whole = assess_cable_strips(&inputs.scenario, &entry.cable, &params, &strip)?;
        let mut per_mode = Vec::new();
        for (index, mode) in section.modes.iter().enumerate() {
            let label = mode.section.mode.to_string();
            for (v, speed) in mode.speeds.iter().zip(&whole.speeds) {
                let section_lambda = match v.outcome {
                    SpeedOutcome::Analysed {
                        stability_index, ..
                    } => stability_index,
                    SpeedOutcome::NoEquilibrium => f64::NAN,
                };
                table.labelled_row(
                    &[name, &label],
                    &[
                        v.wind_speed,
                        speed.mode_indices[index],
                        section_lambda,
                        speed.wet_fraction,
                    ],
                );
            }
            per_mode.push(format!(
                "mode {}: strips {}, section {}",
                mode.section.mode,
                speed_ranges_text(&whole.unstable_ranges(index), "stable"),
                speed_ranges_text(&mode.unstable_ranges(), "stable"),
            ));
            // the shortest wet stretch, at the mode's worst speed with the whole span wet
            let worst = whole
                .speeds
                .iter()
                .filter(|v| v.wet_fraction >= 1.0 && v.mode_indices[index] > 0.0)
                .max_by(|a, b| a.mode_indices[index].total_cmp(&b.mode_indices[index]));
            if let Some(worst) = worst {
                let mut stretches = Vec::new();
                for placement in [
                    WetPlacement::FromLowerAnchorage,
                    WetPlacement::Centred,
                    WetPlacement::FromUpperAnchorage,
                ] {
                    let critical = critical_wet_length(
                        &inputs.scenario,
                        &entry.cable,
                        &params,
                        &strip,
                        worst.wind_speed,
                        index,
                        placement,
                    )?;
                    let (length, fraction, lambda) = critical
                        .map_or((f64::NAN, f64::NAN, f64::NAN), |c| {
                            (c.length, c.fraction, c.stability_index)
                        });
                    lengths.labelled_row(
                        &[name, &label, placement.name()],
                        &[worst.wind_speed, length, fraction, lambda],
                    );
                    stretches.push(format!(
                        "{} {}",
                        critical.map_or("none".to_owned(), |c| format!(
                            "{:.0} %",
                            100.0 * c.fraction
                        )),
                        placement.name()
                    ));
                }
                per_mode.push(format!(
                    "mode {} at {:.2} m/s needs a wet stretch of {}",
                    mode.section.mode,
                    worst.wind_speed,
                    stretches.join(", ")
                ));
            }
        }
        findings.push(format!("{name}: {}", per_mode.join("; ")));
    }
    findings.push(
        "one rivulet friction for the whole cable (the lowest assessed mode's c_phi, where each \
         mode's section has its own): the strips' second bands of the higher modes come from it, \
         not from the span (docs/assess.md); a uniform wind; the field cases' rivulet masses, \
         damping and (Fred Hartman) geometry are assumptions of the inventory"
            .to_owned(),
    );
    let files = vec![table.write(out)?, lengths.write(out)?];
    let sidecar_name = sidecar(
        inputs,
        out,
        "strip",
        &files,
        &json!({
            "cables": CABLES,
            "strips": strips,
            "speed_step_mps": step,
            "wind_profile": "uniform",
            "sag": true,
        }),
    )?;
    let mut files = files;
    files.push(sidecar_name);
    Ok(FigureOutcome::computed(files, findings))
}
