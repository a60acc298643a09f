//! `report.md`: every figure and every numerical claim of the paper beside what we computed.

use stay_cable::{Claim, Outcome, Verdict};

use super::FigureOutcome;
use super::inputs::Inputs;

/// A verdict as report text: "**agrees** (ours)", "**differs** (ours; reason: ...)", or why it
/// cannot be compared.
fn verdict_text(v: &Verdict) -> String {
    let checked = match (v.outcome, &v.reason) {
        (Outcome::Agrees, _) => format!("**agrees** ({})", v.ours),
        (Outcome::Differs, Some(why)) => format!("**differs** ({}; reason: {why})", v.ours),
        (Outcome::Differs, None) => format!("**differs** ({})", v.ours),
        (Outcome::CannotBeCompared, why) => format!(
            "**cannot be compared** ({})",
            why.as_deref().unwrap_or("no evidence")
        ),
    };
    match v.not_comparable {
        Some(part) => format!("{part}: **cannot be compared**; the rest: {checked}"),
        None => checked,
    }
}

/// Render the report.
pub fn render(inputs: &Inputs, outcomes: &[FigureOutcome]) -> String {
    let mut md = String::from("# Reproduction report\n\n");
    md.push_str(&format!(
        "Code revision `{}`{}.\n\nCoefficients: {}.\n\nphi0(U): {}.\n\n",
        inputs.revision,
        if inputs.quick {
            ", **quick run** (coarse grids, short histories)"
        } else {
            ""
        },
        inputs.coefficient_origin,
        inputs.phi0_text(),
    ));
    md.push_str(
        "The wind-tunnel data of the paper's Figs 3 and 4 are not available as numbers \
         (docs/paper-notes.md, \"The missing data\"), so every linear result below depends on the coefficient set \
         named above and can be compared with the paper only qualitatively unless that set is the \
         paper's own. Eigenvalues and Lambda are in the dimensionless time t = omega T, with \
         omega = sqrt(k_x/(m+m_r)) = 4.8417 rad/s (the paper prints 4.833). Plots come with the \
         reproduction issue; this run writes data (CSV) and sidecars (JSON).\n\n## Figures\n\n",
    );
    md.push_str("| figure | what | status | our results | files |\n|---|---|---|---|---|\n");
    for o in outcomes {
        let status = if o.missing.is_some() {
            "not computed"
        } else {
            "computed"
        };
        let detail = o.missing.clone().unwrap_or_else(|| o.findings.join("<br>"));
        md.push_str(&format!(
            "| {} | {} | {status} | {} | {} |\n",
            o.id,
            o.title,
            detail,
            o.files.join(", ")
        ));
    }
    md.push_str("\n## Plots\n\n");
    for o in outcomes {
        for file in o.files.iter().filter(|f| f.ends_with(".png")) {
            md.push_str(&format!(
                "**{}** {}: `{file}`\n\n![{file}]({file})\n\n",
                o.id, o.title
            ));
        }
    }
    md.push_str("\n## Claims of the text\n\n| figure | the paper says | ours | verdict | P(agrees) over the coefficient ensemble |\n|---|---|---|---|---|\n");
    let tallies: Vec<_> = outcomes
        .iter()
        .flat_map(|o| o.claim_tallies.iter())
        .collect();
    for claim in Claim::ALL {
        let probability = match tallies.iter().find(|t| t.claim == claim) {
            Some(t) => format!(
                "{:.0} % ({} of {} sets agree{})",
                100.0 * t.probability(),
                t.agrees,
                t.agrees + t.differs + t.no_evidence,
                if t.no_evidence > 0 {
                    format!("; {} without an equilibrium there", t.no_evidence)
                } else {
                    String::new()
                }
            ),
            None if stay_cable::experiments::probability::is_linear(claim) => {
                "- (the ensemble was not run: `prob` filtered out, or no intervals)".to_owned()
            }
            None => "- (vortex runs are not repeated per coefficient set)".to_owned(),
        };
        let id = claim.figure();
        let ours = outcomes.iter().find(|o| o.id == id);
        let (text, verdict) = match ours {
            Some(o) if o.missing.is_none() => (
                o.findings.join("<br>"),
                verdict_text(&claim.verdict(&o.evidence)),
            ),
            Some(o) => (
                "-".to_owned(),
                format!(
                    "cannot be compared: {}",
                    o.missing.clone().unwrap_or_default()
                ),
            ),
            None => ("-".to_owned(), "not run (filtered by --fig)".to_owned()),
        };
        md.push_str(&format!(
            "| {id} | {} | {text} | {verdict} | {probability} |\n",
            claim.text()
        ));
    }
    md
}

/// The report as HTML, with the plots inline.
pub fn render_html(inputs: &Inputs, outcomes: &[FigureOutcome]) -> String {
    let escape = |t: &str| {
        t.replace('&', "&amp;")
            .replace('<', "&lt;")
            .replace('>', "&gt;")
    };
    let mut html = String::from(
        "<!DOCTYPE html>\n<html><head><meta charset=\"utf-8\"><title>Reproduction report</title>\n\
         <style>body{font-family:sans-serif;max-width:1000px;margin:auto} img{max-width:100%} \
         li{margin:0.2em 0}</style></head><body>\n<h1>Reproduction report</h1>\n",
    );
    html.push_str(&format!(
        "<p>Code revision <code>{}</code>{}.</p><p>Coefficients: {}.</p><p>phi0(U): {}.</p>\n",
        escape(&inputs.revision),
        if inputs.quick { ", quick run" } else { "" },
        escape(&inputs.coefficient_origin),
        escape(&inputs.phi0_text()),
    ));
    for o in outcomes {
        html.push_str(&format!("<h2>{}: {}</h2>\n", escape(o.id), escape(o.title)));
        match &o.missing {
            Some(reason) => html.push_str(&format!(
                "<p><em>Not computed:</em> {}</p>\n",
                escape(reason)
            )),
            None => {
                html.push_str("<ul>");
                for finding in &o.findings {
                    html.push_str(&format!(
                        "<li>{}</li>",
                        escape(finding).replace("&lt;br&gt;", "<br>")
                    ));
                }
                html.push_str("</ul>\n");
            }
        }
        for file in o.files.iter().filter(|f| f.ends_with(".png")) {
            html.push_str(&format!("<img src=\"{file}\" alt=\"{file}\">\n"));
        }
    }
    html.push_str("</body></html>\n");
    html
}
