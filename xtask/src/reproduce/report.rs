//! `report.md`: every figure and every numerical claim of the paper beside what we computed.

use super::FigureOutcome;
use super::inputs::Inputs;

/// The claims of the text (MODEL_NOTES.md section 4) and the figure that addresses each.
const CLAIMS: &[(&str, &str)] = &[
    (
        "5",
        "Stable for 9.3 to 12.5 m/s at small R_c; unstable for R_c > 0.012 m except near 12.5 m/s.",
    ),
    ("6", "In unstable regions delta > 0.9 mostly."),
    (
        "7",
        "delta < 0.9 with Lambda > 0 only in 9.25-9.26 and 12.60-12.64 m/s.",
    ),
    (
        "8",
        "U = 9.254 m/s, R_c = 0: transverse oscillation grows from phi(0) = 0.1 rad.",
    ),
    (
        "9",
        "U = 12.605 m/s, R_c = 0: transverse oscillation grows from phi(0) = 0.1 rad.",
    ),
    (
        "10",
        "U = 12.68 m/s: non-oscillatory growth of the rivulet angle.",
    ),
    ("11", "U = 10.5 m/s, R_c = 0: stable."),
    ("12", "U = 10.5 m/s, R_c = 0.005 m: stable."),
    (
        "13",
        "U = 10.5 m/s, R_c = 0.01 m: unstable with delta > 0.9; cable motion non-increasing in the first 50 s.",
    ),
    ("14", "Heavy damping still becomes unstable as R_c grows."),
    (
        "18",
        "Fixed rivulet at 40 deg, h_r = 0.2: the torque term M_1 dominates M_2.",
    ),
    (
        "23",
        "phi* = 35 deg fits the measured averages; histories insensitive to phi* +- 5 deg.",
    ),
    (
        "24",
        "Coupled run at 10.5 m/s, heavy damping: the two approaches have a common overlap.",
    ),
];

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
        inputs
            .phi0
            .as_ref()
            .map_or("none".into(), |r| r.rule().describe()),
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
    md.push_str("\n## Claims of the text\n\n| figure | the paper says | ours | verdict |\n|---|---|---|---|\n");
    for (id, claim) in CLAIMS {
        let ours = outcomes.iter().find(|o| o.id == *id);
        let (text, verdict) = match ours {
            Some(o) if o.missing.is_none() => (
                o.findings.join("<br>"),
                "compare by hand: our coefficient set is not the paper's (see above)".to_owned(),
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
        md.push_str(&format!("| {id} | {claim} | {text} | {verdict} |\n"));
    }
    md
}
