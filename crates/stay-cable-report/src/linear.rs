//! `stay-cable linear --case FILE.toml [--json]`: one linear stability analysis.
//!
//! The JSON object (a contract) holds `omega` (rad/s), `eigenvalues` ([re, im] pairs in the
//! dimensionless time t = omega T, sorted by decreasing real part), `delta` (same order),
//! `stability_index`, `mode_character`, `x0`, `y0` (eq. 36, for x^ = y^ = 0), `stable`, and
//! further diagnostics: `routh_hurwitz_stable`, `eigen_residual`, `growth_rate_per_s`, `phi0_deg`,
//! `U`, `R_c`, `preset`, `coefficients`.

use std::path::PathBuf;

use stay_cable::cable_linear::hurwitz::is_hurwitz;
use stay_cable::cable_linear::{Analysis, LinearSystem};

use crate::ReportError;
use crate::case::Case;

/// Arguments of `linear`.
#[derive(clap::Args)]
pub struct Args {
    /// The case file (TOML).
    #[arg(long)]
    case: PathBuf,
    /// Print one JSON object instead of a summary.
    #[arg(long)]
    json: bool,
}

/// Run the command.
pub fn run(args: &Args) -> Result<(), ReportError> {
    let case = Case::load(&args.case)?;
    let system = LinearSystem::new(&case.params, case.operating_point, case.coefficients)?;
    let analysis = Analysis::of(system)?;
    let modes = &analysis.modes;
    let omega = analysis.system.groups.omega;
    let lambda = analysis.stability_index();
    let report = serde_json::json!({
        "omega": omega,
        "eigenvalues": modes.eigenvalues.iter().map(|e| [e.re, e.im]).collect::<Vec<_>>(),
        "delta": modes.delta,
        "stability_index": lambda,
        "mode_character": analysis.mode_character(),
        "x0": analysis.system.equilibrium[0],
        "y0": analysis.system.equilibrium[1],
        "stable": modes.is_stable(),
        "routh_hurwitz_stable": is_hurwitz(&analysis.system_matrix),
        "eigen_residual": modes.relative_residual(&analysis.system_matrix),
        "growth_rate_per_s": analysis.growth_rate(),
        "preset": case.preset,
        "U": case.operating_point.wind_speed,
        "R_c": case.operating_point.characteristic_radius,
        "phi0_deg": case.operating_point.phi0.to_degrees(),
        "coefficients": case.coefficients,
        "coefficient_source": case.coefficient_source,
    });
    let text = if args.json {
        serde_json::to_string_pretty(&report)?
    } else {
        summary(&case, &analysis)
    };
    #[allow(clippy::print_stdout)] // the command's output
    {
        println!("{text}");
    }
    Ok(())
}

fn summary(case: &Case, analysis: &Analysis) -> String {
    let op = case.operating_point;
    let g = &analysis.system.groups;
    let mut out = format!(
        "Linear analysis ({} damping preset, coefficients from {})\n\
         U = {} m/s, R_c = {} m, phi0 = {:.4} deg, omega = {:.5} rad/s{}\n\
         x0 = {:.6e}, y0 = {:.6e} (X0 = {:.4e} m, Y0 = {:.4e} m)\n\
         eigenvalues (dimensionless time t = omega T):\n",
        case.preset,
        case.coefficient_source,
        op.wind_speed,
        op.characteristic_radius,
        op.phi0.to_degrees(),
        g.omega,
        if case.params.omega_override.is_some() {
            " (override)"
        } else {
            " (sqrt(k_x/(m+m_r)))"
        },
        analysis.system.equilibrium[0],
        analysis.system.equilibrium[1],
        analysis.system.equilibrium[0] * case.params.diameter,
        analysis.system.equilibrium[1] * case.params.diameter,
    );
    for (lambda, delta) in analysis.modes.eigenvalues.iter().zip(analysis.modes.delta) {
        out.push_str(&format!(
            "  {:+.6e} {:+.6e} i   delta = {delta:.4}\n",
            lambda.re, lambda.im
        ));
    }
    out.push_str(&format!(
        "stability index Lambda = {:+.6e} ({:+.4e} 1/s), mode character delta = {:.4}: {}",
        analysis.stability_index(),
        analysis.growth_rate(),
        analysis.mode_character(),
        if analysis.modes.is_stable() {
            "STABLE"
        } else {
            "UNSTABLE"
        }
    ));
    out
}
