//! `report.md`: every figure and every numerical claim of the paper beside what we computed.

use super::FigureOutcome;
use super::inputs::Inputs;

/// Why a claim cannot be checked number for number.
#[derive(Clone, Copy)]
enum Basis {
    /// Linear results: they depend on the coefficient set, which is not the paper's.
    Linear,
    /// Vortex results: the paper's figures exist only as pictures.
    Vortex,
}

/// The claims of the text (MODEL_NOTES.md section 4) and the figure that addresses each.
const CLAIMS: &[(&str, &str, Basis)] = &[
    (
        "5",
        "Stable for 9.3 to 12.5 m/s at small R_c; unstable for R_c > 0.012 m except near 12.5 m/s.",
        Basis::Linear,
    ),
    (
        "6",
        "In unstable regions delta > 0.9 mostly.",
        Basis::Linear,
    ),
    (
        "7",
        "delta < 0.9 with Lambda > 0 only in 9.25-9.26 and 12.60-12.64 m/s.",
        Basis::Linear,
    ),
    (
        "8",
        "U = 9.254 m/s, R_c = 0: transverse oscillation grows from phi(0) = 0.1 rad.",
        Basis::Linear,
    ),
    (
        "9",
        "U = 12.605 m/s, R_c = 0: transverse oscillation grows from phi(0) = 0.1 rad.",
        Basis::Linear,
    ),
    (
        "10",
        "U = 12.68 m/s: non-oscillatory growth of the rivulet angle.",
        Basis::Linear,
    ),
    ("11", "U = 10.5 m/s, R_c = 0: stable.", Basis::Linear),
    ("12", "U = 10.5 m/s, R_c = 0.005 m: stable.", Basis::Linear),
    (
        "13",
        "U = 10.5 m/s, R_c = 0.01 m: unstable with delta > 0.9; cable motion non-increasing in the first 50 s.",
        Basis::Linear,
    ),
    (
        "14",
        "Heavy damping still becomes unstable as R_c grows.",
        Basis::Linear,
    ),
    (
        "18",
        "Fixed rivulet at 40 deg, h_r = 0.2: the torque term M_1 dominates M_2.",
        Basis::Vortex,
    ),
    (
        "23",
        "phi* = 35 deg fits the measured averages (20-70 deg); histories insensitive to phi* +- 5 deg.",
        Basis::Vortex,
    ),
    (
        "24",
        "Coupled run at 10.5 m/s, heavy damping: the two approaches have a common overlap.",
        Basis::Vortex,
    ),
];

/// Agree, differ or cannot be compared, with the reason, from the figure's metrics.
fn verdict(id: &str, o: &FigureOutcome, basis: Basis) -> String {
    let m = |key: &str| o.metrics.get(key).copied().unwrap_or(f64::NAN);
    let why = match basis {
        Basis::Linear => {
            "our coefficients are the vortex-derived default set, not the paper's wind-tunnel data, and phi0(U) is the frictionless equilibrium, not Fig. 4"
        }
        Basis::Vortex => {
            "the paper does not state the numerical choices of its vortex method (birth offset, sheet cutting, time integration, averaging) and its figures exist only as pictures; ours are in docs/vortex2d.md"
        }
    };
    let verdict = |agrees: bool, ours: String| {
        if agrees {
            format!("**agrees** ({ours})")
        } else {
            format!("**differs** ({ours}; reason: {why})")
        }
    };
    match id {
        "5" => {
            let (a, b) = (m("widest_from_rc0"), m("widest_to_rc0"));
            verdict(
                (a - 9.3).abs() < 0.3 && (b - 12.5).abs() < 0.3,
                format!("widest stable interval at R_c = 0: {a:.3}-{b:.3} m/s"),
            )
        }
        "6" => verdict(
            m("rivulet_fraction") > 0.5,
            format!(
                "delta > 0.9 at {:.0} % of unstable points",
                100.0 * m("rivulet_fraction")
            ),
        ),
        "7" => verdict(
            m("flagged") > 0.0,
            format!(
                "{} grid points with Lambda > 0 and delta < 0.9 in the two ranges",
                m("flagged")
            ),
        ),
        "8" | "9" => verdict(m("lambda") > 0.0, format!("Lambda = {:+.3e}", m("lambda"))),
        "10" => verdict(
            m("lambda") > 0.0 && m("oscillatory") == 0.0,
            format!(
                "Lambda = {:+.3e}, leading eigenvalue {}",
                m("lambda"),
                if m("oscillatory") == 0.0 {
                    "real"
                } else {
                    "complex"
                }
            ),
        ),
        "11" | "12" => verdict(m("lambda") < 0.0, format!("Lambda = {:+.3e}", m("lambda"))),
        "13" => verdict(
            m("lambda") > 0.0 && m("delta") > 0.9,
            format!("Lambda = {:+.3e}, delta = {:.3}", m("lambda"), m("delta")),
        ),
        "14" => verdict(
            m("stable_length_rcmax") < m("stable_length_rc0"),
            format!(
                "stable length {:.3} m/s at R_c = 0, {:.3} m/s at 0.03 m",
                m("stable_length_rc0"),
                m("stable_length_rcmax")
            ),
        ),
        "18" => verdict(
            m("m1_over_m2") > 1.0,
            format!("rms M_1 / rms M_2 = {:.2}", m("m1_over_m2")),
        ),
        "23" => format!(
            "fit to measured averages **cannot be compared** (no data); insensitivity to phi*: {}",
            verdict(
                m("lift_spread_40") < 0.05,
                format!(
                    "C_l at 40 deg varies by {:.3} over phi* = 30-40 deg",
                    m("lift_spread_40")
                )
            )
        ),
        "24" => verdict(
            m("lambda_linear") < 0.0 && m("quasi_completed") > 0.5,
            format!(
                "linear Lambda = {:+.3e}, quasi-steady run {}, vortex-driven rivulet ends {:.2} rad from phi0",
                m("lambda_linear"),
                if m("quasi_completed") > 0.5 {
                    "completed"
                } else {
                    "left the coefficient table"
                },
                m("vortex_phi_late")
            ),
        ),
        _ => format!("qualitative only: {why}"),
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
        inputs.phi0.rule().describe(),
    ));
    md.push_str(
        "The wind-tunnel data of the paper's Figs 3 and 4 are not available as numbers \
         (MODEL_NOTES.md section 3), so every linear result below depends on the coefficient set \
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
    md.push_str("\n## Claims of the text\n\n| figure | the paper says | ours | verdict |\n|---|---|---|---|\n");
    for (id, claim, basis) in CLAIMS {
        let ours = outcomes.iter().find(|o| o.id == *id);
        let (text, verdict) = match ours {
            Some(o) if o.missing.is_none() => (o.findings.join("<br>"), verdict(id, o, *basis)),
            Some(o) => (
                "-".to_owned(),
                format!(
                    "cannot be compared: {}",
                    o.missing.clone().unwrap_or_default()
                ),
            ),
            None => ("-".to_owned(), "not run (filtered by --fig)".to_owned()),
        };
        md.push_str(&format!("| {id} | {claim} | {text} | {verdict} |\n"));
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
        escape(&inputs.phi0.rule().describe()),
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
