//! `report.md` and `report.html`: every figure and every numerical claim of the paper beside
//! what we computed, each plot with its caption, and links to the data files small enough to
//! publish ([`super::publish`]).

use std::path::Path;

use stay_cable::claims::Basis;
use stay_cable::{Claim, Evidence, Outcome, Verdict};

use super::FigureOutcome;
use super::figures::captions::caption;
use super::inputs::Inputs;
use super::publish::{LINKED_FILE_LIMIT, linked};

/// A figure's name in the report: "Fig. 5" for a figure of the paper, its id for ours.
fn figure_name(id: &str) -> String {
    if id.chars().all(|c| c.is_ascii_digit()) {
        format!("Fig. {id}")
    } else {
        format!("`{id}`")
    }
}

/// Text for a cell of a Markdown table: a `|` in it (|phi - phi0|, |Lambda|) escaped, so that it
/// does not end the cell.
fn table_cell(text: &str) -> String {
    text.replace('|', "\\|")
}

/// The caption of the plot file `png` (`fig5.png`), or nothing.
fn caption_of(png: &str) -> &'static str {
    caption(png.trim_end_matches(".png")).unwrap_or("")
}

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

/// The claims of the text about figure `id`.
fn claims_of(id: &str) -> impl Iterator<Item = Claim> + '_ {
    Claim::ALL.into_iter().filter(move |c| c.figure() == id)
}

/// One claim of the text as the report shows it.
struct ClaimRow {
    /// Our findings for its figure.
    ours: String,
    /// The verdict as text.
    verdict: String,
    /// The share of coefficient sets that agree, as text.
    probability: String,
    /// The outcome, when the figure ran.
    outcome: Option<Outcome>,
    /// Whether a part of the claim cannot be compared (the outcome is the rest's).
    in_part: bool,
}

/// The ensemble's tally of `claim`, if the ensemble ran.
fn claim_tally(
    claim: Claim,
    outcomes: &[FigureOutcome],
) -> Option<&stay_cable::experiments::probability::ClaimTally> {
    outcomes
        .iter()
        .flat_map(|o| o.claim_tallies.iter())
        .find(|t| t.claim == claim)
}

fn claim_row(claim: Claim, outcomes: &[FigureOutcome]) -> ClaimRow {
    let probability = match claim_tally(claim, outcomes) {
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
    match outcomes.iter().find(|o| o.id == id) {
        Some(o) if o.missing.is_none() => {
            let verdict = claim.verdict(&o.evidence);
            ClaimRow {
                ours: o.findings.join("<br>"),
                verdict: verdict_text(&verdict),
                probability,
                outcome: Some(verdict.outcome),
                in_part: verdict.not_comparable.is_some(),
            }
        }
        Some(o) => ClaimRow {
            ours: "-".to_owned(),
            verdict: format!(
                "cannot be compared: {}",
                o.missing.clone().unwrap_or_default()
            ),
            probability,
            outcome: None,
            in_part: false,
        },
        None => ClaimRow {
            ours: "-".to_owned(),
            verdict: "not run (filtered by --fig)".to_owned(),
            probability,
            outcome: None,
            in_part: false,
        },
    }
}

/// The verdicts of every claim of the text, counted.
#[derive(Debug, Default, PartialEq)]
struct VerdictTally {
    agrees: usize,
    differs: usize,
    cannot_be_compared: usize,
    not_run: usize,
    /// Claims judged on the part that can be compared (counted above by that part's outcome).
    in_part: usize,
    /// P(agrees) of each claim judged over the coefficient ensemble.
    probabilities: Vec<f64>,
}

fn verdict_tally(outcomes: &[FigureOutcome]) -> VerdictTally {
    let mut tally = VerdictTally::default();
    for claim in Claim::ALL {
        let ran = outcomes.iter().any(|o| o.id == claim.figure());
        let row = claim_row(claim, outcomes);
        tally.in_part += usize::from(row.in_part);
        match row.outcome {
            Some(Outcome::Agrees) => tally.agrees += 1,
            Some(Outcome::Differs) => tally.differs += 1,
            Some(Outcome::CannotBeCompared) => tally.cannot_be_compared += 1,
            None if ran => tally.cannot_be_compared += 1,
            None => tally.not_run += 1,
        }
        if let Some(t) = claim_tally(claim, outcomes) {
            tally.probabilities.push(t.probability());
        }
    }
    tally
}

/// The tally as one sentence for the top of the report.
fn tally_text(t: &VerdictTally) -> String {
    let total = t.agrees + t.differs + t.cannot_be_compared + t.not_run;
    let mut text = format!(
        "Verdicts on the paper's {total} claims: {} agree, {} differ, {} cannot be compared",
        t.agrees, t.differs, t.cannot_be_compared
    );
    if t.not_run > 0 {
        text.push_str(&format!(", {} not run (filtered by --fig)", t.not_run));
    }
    if t.in_part > 0 {
        text.push_str(&format!(
            "; {} of them judged only on the part that can be compared, and counted by its verdict",
            t.in_part
        ));
    }
    text.push('.');
    if !t.probabilities.is_empty() {
        let expected: f64 = t.probabilities.iter().sum();
        text.push_str(&format!(
            " Over the coefficient ensemble, the {} claims judged per coefficient set agree for \
             {expected:.1} of them on average (P(agrees) from {:.0} % to {:.0} %).",
            t.probabilities.len(),
            100.0
                * t.probabilities
                    .iter()
                    .copied()
                    .fold(f64::INFINITY, f64::min),
            100.0 * t.probabilities.iter().copied().fold(0.0, f64::max),
        ));
    }
    text
}

/// The outcome in plain words, for the top of the report: which claims agree, why the others
/// differ, and the light cable's stable range at R_c = 0 beside the paper's (Fig. 5).
fn outcome_statement(outcomes: &[FigureOutcome]) -> String {
    let (mut agree, mut linear, mut vortex, mut open) = (Vec::new(), 0, 0, 0);
    for claim in Claim::ALL {
        match (claim_row(claim, outcomes).outcome, claim.basis()) {
            (Some(Outcome::Agrees), _) => agree.push(figure_name(claim.figure())),
            (Some(Outcome::Differs), Basis::Linear) => linear += 1,
            (Some(Outcome::Differs), Basis::Vortex) => vortex += 1,
            _ => open += 1,
        }
    }
    let judged = agree.len() + linear + vortex;
    let mut text = format!(
        "In short: {} of the {judged} claims judged agree with the paper{}; {} differ, {linear} of \
         them resting on the linear model with our vortex-derived coefficient set in place of the \
         paper's wind-tunnel data (which are not available as numbers) and {vortex} on the vortex \
         method, whose numerical choices the paper does not state.",
        agree.len(),
        if agree.is_empty() {
            String::new()
        } else {
            format!(" ({})", agree.join(", ").replace('`', ""))
        },
        linear + vortex,
    );
    if open > 0 {
        text.push_str(&format!(
            " {open} could not be judged (not run or without evidence)."
        ));
    }
    let stable = outcomes
        .iter()
        .find(|o| o.id == "5" && o.missing.is_none())
        .and_then(|o| {
            o.evidence.iter().find_map(|e| match e {
                Evidence::StableRange {
                    widest_at_zero_radius,
                } => Some(*widest_at_zero_radius),
                _ => None,
            })
        });
    match stable {
        Some(Some((a, b))) if b >= 16.0 - 1e-9 => text.push_str(&format!(
            " The light cable's widest stable interval at R_c = 0 on the paper's 9-16 m/s runs \
             from {a:.2} m/s to the window's end and beyond; the paper's is bounded, 9.3-12.5 m/s \
             (Fig. 5)."
        )),
        Some(Some((a, b))) => text.push_str(&format!(
            " The light cable's widest stable interval at R_c = 0 on the paper's 9-16 m/s is \
             {a:.2}-{b:.2} m/s; the paper's is 9.3-12.5 m/s (Fig. 5)."
        )),
        Some(None) => text.push_str(
            " The light cable has no stable speed at R_c = 0 on the paper's 9-16 m/s; the \
             paper's is stable for 9.3-12.5 m/s (Fig. 5).",
        ),
        None => {}
    }
    text
}

/// Render the report of the run in `out`.
pub fn render(inputs: &Inputs, outcomes: &[FigureOutcome], out: &Path) -> String {
    let mut md = String::from("# Reproduction report\n\n");
    md.push_str(&format!("{}\n\n", outcome_statement(outcomes)));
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
    md.push_str(&format!(
        "**{}** Each claim, its evidence and its verdict: the table at the end.\n\n",
        tally_text(&verdict_tally(outcomes))
    ));
    md.push_str(
        "The wind-tunnel data of the paper's Figs 3 and 4 are not available as numbers \
         (docs/paper-notes.md, \"The missing data\"), so every linear result below depends on the coefficient set \
         named above and can be compared with the paper only qualitatively unless that set is the \
         paper's own. Eigenvalues and Lambda are in the dimensionless time t = omega T, with \
         omega = sqrt(k_x/(m+m_r)) = 4.8417 rad/s (the paper prints 4.833). Each figure writes its \
         data (CSV), a sidecar (JSON) with its parameters and provenance, and its plots (SVG, PNG); \
         report.html shows them with a table of contents and the verdicts.\n\n## Figures\n\n",
    );
    md.push_str("| figure | what | status | our results | files |\n|---|---|---|---|---|\n");
    for o in outcomes {
        let status = if o.missing.is_some() {
            "not computed"
        } else {
            "computed"
        };
        let detail = o.missing.clone().unwrap_or_else(|| o.findings.join("<br>"));
        // a file small enough to publish is linked; a large one is named (in the run's folder)
        let files: Vec<String> = o
            .files
            .iter()
            .map(|f| {
                if linked(out, f) || f.ends_with(".png") {
                    format!("[{f}]({f})")
                } else {
                    format!("{f} (run's folder)")
                }
            })
            .collect();
        md.push_str(&format!(
            "| {} | {} | {status} | {} | {} |\n",
            figure_name(o.id),
            o.title,
            table_cell(&detail),
            files.join(", ")
        ));
    }
    md.push_str("\n## Plots\n\n");
    for o in outcomes {
        for file in o.files.iter().filter(|f| f.ends_with(".png")) {
            md.push_str(&format!(
                "**{}** {}\n\n![{file}]({file})\n\n*{}*\n\n",
                figure_name(o.id),
                o.title,
                caption_of(file)
            ));
        }
    }
    md.push_str("\n## Claims of the text\n\n| figure | the paper says | ours | verdict | P(agrees) over the coefficient ensemble |\n|---|---|---|---|---|\n");
    for claim in Claim::ALL {
        let row = claim_row(claim, outcomes);
        md.push_str(&format!(
            "| {} | {} | {} | {} | {} |\n",
            claim.figure(),
            table_cell(claim.text()),
            table_cell(&row.ours),
            table_cell(&row.verdict),
            row.probability
        ));
    }
    md
}

/// The report as HTML: the provenance of the inputs at the top, the verdict tally, a table of
/// contents with each figure's verdicts, then one section per figure with its findings, the
/// claims of the text about it (verdicts coloured), its plots side by side with their captions,
/// and links to its data files small enough to publish (the others named).
pub fn render_html(inputs: &Inputs, outcomes: &[FigureOutcome], out: &Path) -> String {
    let escape = |t: &str| {
        t.replace('&', "&amp;")
            .replace('<', "&lt;")
            .replace('>', "&gt;")
            .replace("&lt;br&gt;", "<br>")
    };
    let class = |o: Option<Outcome>| match o {
        Some(Outcome::Agrees) => "agrees",
        Some(Outcome::Differs) => "differs",
        _ => "open",
    };
    let mut html = String::from(
        "<!DOCTYPE html>\n<html lang=\"en\"><head><meta charset=\"utf-8\">\
         <meta name=\"viewport\" content=\"width=device-width, initial-scale=1\"><title>Reproduction report</title>\n\
         <style>body{font-family:sans-serif;max-width:1400px;margin:auto;padding:0 1em} \
         .statement{font-size:1.1em;padding:0.5em 0.8em;background:#f4f6fa;border-left:0.4em solid #36c} \
         img{max-width:100%;display:block;margin:0.5em 0} li{margin:0.2em 0} \
         .verdict{padding:0.3em 0.6em;border-left:0.4em solid #999;margin:0.4em 0} \
         .agrees{border-color:#1a7f37;background:#eef8f0} .differs{border-color:#b31b1b;background:#fbeeee} \
         .open{border-color:#888;background:#f3f3f3} .tag{font-size:0.85em;padding:0 0.4em;border-radius:0.3em} \
         .tag.agrees{background:#1a7f37;color:white} .tag.differs{background:#b31b1b;color:white} \
         .tag.open{background:#888;color:white} nav ul{columns:2;list-style:none;padding:0} \
         .plots{display:grid;grid-template-columns:repeat(auto-fit,minmax(min(660px,100%),1fr));gap:1em} \
         @media (max-width:600px){nav ul{columns:1}} \
         figure{margin:0} figcaption{font-size:0.9em;color:#333}</style></head><body>\n\
         <h1>Reproduction report</h1>\n",
    );
    html.push_str(&format!(
        "<p class=\"statement\">{}</p>\n",
        escape(&outcome_statement(outcomes))
    ));
    html.push_str(&format!(
        "<p>Code revision <code>{}</code>{}.</p><p>Coefficients: {}.</p><p>phi0(U): {}.</p>\n",
        escape(&inputs.revision),
        if inputs.quick { ", quick run" } else { "" },
        escape(&inputs.coefficient_origin),
        escape(&inputs.phi0_text()),
    ));
    html.push_str(&format!(
        "<p class=\"tally\"><b>{}</b></p>\n",
        escape(&tally_text(&verdict_tally(outcomes)))
    ));
    html.push_str("<nav><h2>Contents</h2><ul>\n");
    for o in outcomes {
        let tags: String = claims_of(o.id)
            .map(|c| {
                let row = claim_row(c, outcomes);
                let word = match row.outcome {
                    Some(Outcome::Agrees) => "agrees",
                    Some(Outcome::Differs) => "differs",
                    _ => "open",
                };
                format!(" <span class=\"tag {}\">{word}</span>", class(row.outcome))
            })
            .collect();
        html.push_str(&format!(
            "<li><a href=\"#fig-{id}\">{}: {}</a>{tags}</li>\n",
            escape(&figure_name(o.id).replace('`', "")),
            escape(o.title),
            id = escape(o.id)
        ));
    }
    html.push_str("</ul></nav>\n");
    for o in outcomes {
        html.push_str(&format!(
            "<section id=\"fig-{}\"><h2>{}: {}</h2>\n",
            escape(o.id),
            escape(&figure_name(o.id).replace('`', "")),
            escape(o.title)
        ));
        match &o.missing {
            Some(reason) => html.push_str(&format!(
                "<p><em>Not computed:</em> {}</p>\n",
                escape(reason)
            )),
            None => {
                html.push_str("<ul>");
                for finding in &o.findings {
                    html.push_str(&format!("<li>{}</li>", escape(finding)));
                }
                html.push_str("</ul>\n");
            }
        }
        for claim in claims_of(o.id) {
            let row = claim_row(claim, outcomes);
            html.push_str(&format!(
                "<div class=\"verdict {}\"><b>The paper says:</b> {}<br><b>Verdict:</b> {}<br>\
                 <b>P(agrees) over the coefficient ensemble:</b> {}</div>\n",
                class(row.outcome),
                escape(claim.text()),
                escape(&row.verdict.replace("**", "")),
                escape(&row.probability)
            ));
        }
        let pngs: Vec<&String> = o.files.iter().filter(|f| f.ends_with(".png")).collect();
        if !pngs.is_empty() {
            html.push_str("<div class=\"plots\">\n");
            for file in pngs {
                html.push_str(&format!(
                    "<figure><a href=\"{file}\" title=\"open full size\"><img src=\"{file}\" \
                     alt=\"{file}\"></a><figcaption>{}</figcaption></figure>\n",
                    escape(caption_of(file))
                ));
            }
            html.push_str("</div>\n");
        }
        let data: Vec<String> = o
            .files
            .iter()
            .filter(|f| f.ends_with(".csv") || f.ends_with(".json") || f.ends_with(".svg"))
            .map(|f| {
                if linked(out, f) {
                    format!("<a href=\"{f}\">{f}</a>")
                } else {
                    format!(
                        "{f} (over {} KB: in the run's folder)",
                        LINKED_FILE_LIMIT / 1024
                    )
                }
            })
            .collect();
        if !data.is_empty() {
            html.push_str(&format!("<p>Files: {}</p>\n", data.join(", ")));
        }
        html.push_str("</section>\n");
    }
    // a self-check read by the browser test (.ci/browser-check): after load, the body records
    // how many images there are and which did not load
    html.push_str(
        "<script>window.addEventListener('load',()=>{const i=[...document.images];\
         const b=i.filter(x=>!(x.complete&&x.naturalWidth>0)).map(x=>x.getAttribute('src'));\
         document.body.dataset.images=i.length;document.body.dataset.brokenImages=b.join(' ');\
         document.body.dataset.checked='yes';});</script>\n",
    );
    html.push_str("</body></html>\n");
    html
}

#[cfg(test)]
mod tests {
    use super::{VerdictTally, table_cell, tally_text};

    #[test]
    fn a_bar_in_a_cell_does_not_end_it() {
        assert_eq!(
            table_cell("|phi - phi0| passes 1 rad"),
            "\\|phi - phi0\\| passes 1 rad"
        );
    }

    #[test]
    fn the_tally_counts_every_claim_and_summarises_the_ensemble() {
        let tally = VerdictTally {
            agrees: 5,
            differs: 8,
            cannot_be_compared: 1,
            not_run: 1,
            in_part: 1,
            probabilities: vec![0.0, 0.5, 1.0],
        };
        assert_eq!(
            tally_text(&tally),
            "Verdicts on the paper's 15 claims: 5 agree, 8 differ, 1 cannot be compared, 1 not \
             run (filtered by --fig); 1 of them judged only on the part that can be compared, and \
             counted by its verdict. Over the coefficient ensemble, the 3 claims judged per \
             coefficient set agree for 1.5 of them on average (P(agrees) from 0 % to 100 %)."
        );
        let none = VerdictTally {
            agrees: 1,
            ..VerdictTally::default()
        };
        assert_eq!(
            tally_text(&none),
            "Verdicts on the paper's 1 claims: 1 agree, 0 differ, 0 cannot be compared."
        );
    }
}
