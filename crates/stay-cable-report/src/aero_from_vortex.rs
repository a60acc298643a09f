//! `cargo xtask aero-from-vortex`: the project's default coefficient set, computed by the vortex
//! method for a fixed cylinder with a fixed rivulet (Section 4, h_r = 0.2, the paper's d/D = 0.1),
//! time-averaged at each rivulet angle, written as an `aero-data` CSV with interval columns and
//! its provenance (command, parameters, run lengths, interval rule, code revision), a JSON
//! sidecar with every estimate behind it, and the load atlas beside them (`...-load-atlas.csv`):
//! the mean surface pressure C_p and wall shear c_f sqrt(Re_D) of each angle's run with the rivulet
//! on the body, every 5 degrees round it, with their 95 % intervals (the same runs, which sample
//! their surface while they average; docs/film.md).
//!
//! alpha = phi: for a fixed rivulet in a wind along +x the angle of attack is the rivulet angle.
//!
//! **The interval of each value** (docs/vortex2d.md, "The default coefficient set") combines the
//! statistical and the discretisation error; the runs and the rule are
//! `stay_cable::experiments::default_set`, this command parses, labels and writes.

use std::path::{Path, PathBuf};

use stay_cable::Scenario;
use stay_cable::aero_data::{AngleUnit, Provenance};
use stay_cable::experiments::default_set::{
    ATLAS_POINTS, AtlasAngle, default_set_runs, default_set_table, method_text,
};
use stay_cable::experiments::vortex::Averaging;
use stay_cable::grid::stepped;

use crate::ReportError;
use crate::case::CaseError;
use crate::output::{prepare_output_folder, revision, write_atomic};

/// The committed default coefficient file, relative to the workspace root.
pub const DEFAULT_FILE: &str = "crates/aero-data/data/vortex-hr0.2-phistar35.csv";

use stay_cable::experiments::vortex::PAPER_WIND_SPEED as SPEED;

/// Arguments of `aero-from-vortex`.
#[derive(clap::Args, Clone)]
pub struct Args {
    /// Output CSV (default: the committed default set of aero-data).
    #[arg(long)]
    pub out: Option<PathBuf>,
    /// phi* of the upper-separation heuristic, degrees.
    #[arg(long, default_value_t = 35.0)]
    pub phi_star: f64,
    /// First rivulet angle, degrees (the paper's Fig. 23 starts at 20; the linear and coupled
    /// models need margin around phi0, so the default set starts at 0).
    #[arg(long, default_value_t = 0.0)]
    pub from: f64,
    /// Last rivulet angle, degrees (the paper's Fig. 23 ends at 100; 180, the lee axis, lets
    /// the mirrored set cover the circle, so that no run stops at its edge).
    #[arg(long, default_value_t = 180.0)]
    pub to: f64,
    /// Angle step, degrees.
    #[arg(long, default_value_t = 5.0)]
    pub step: f64,
    /// Start-up transient left out of the averages, s.
    #[arg(long, default_value_t = 0.5)]
    pub transient: f64,
    /// Averaging interval, s (7 s: about 100 shedding periods).
    #[arg(long, default_value_t = 7.0)]
    pub average: f64,
    /// The nascent vortex's distance off the wall, in R (default: the vortex method's 0.1); a
    /// set at another offset measures how much the results depend on it (docs/vortex2d.md).
    #[arg(long)]
    pub birth_offset: Option<f64>,
}

/// Check the flags before anything runs (bad input: exit code 2).
fn validate(args: &Args) -> Result<(), CaseError> {
    let check = |flag, value: f64, ok: bool, requirement| {
        if ok {
            Ok(())
        } else {
            Err(CaseError::InvalidFlag {
                flag,
                value,
                requirement,
            })
        }
    };
    let angle = |v: f64| v.is_finite() && (-180.0..=180.0).contains(&v);
    check(
        "phi-star",
        args.phi_star,
        angle(args.phi_star),
        "an angle in [-180, 180] deg",
    )?;
    check(
        "from",
        args.from,
        angle(args.from),
        "an angle in [-180, 180] deg",
    )?;
    check(
        "to",
        args.to,
        angle(args.to) && args.to >= args.from,
        "an angle in [--from, 180] deg",
    )?;
    check(
        "step",
        args.step,
        args.step.is_finite() && args.step > 0.0 && args.step <= 180.0,
        "in (0, 180] deg",
    )?;
    check(
        "transient",
        args.transient,
        args.transient.is_finite() && args.transient >= 0.0,
        "finite and >= 0 s",
    )?;
    check(
        "average",
        args.average,
        args.average.is_finite() && args.average > 0.0,
        "finite and > 0 s",
    )?;
    let offset = args.birth_offset.unwrap_or(0.1);
    check(
        "birth-offset",
        offset,
        offset.is_finite() && offset > 0.0 && offset <= 0.5,
        "in (0, 0.5] (units of R)",
    )
}

/// The angles of a sweep, degrees.
fn angles(args: &Args) -> Vec<f64> {
    let n = ((args.to - args.from) / args.step).round() as usize + 1;
    stepped(args.from, args.step, n)
}

/// The provenance lines of the set.
fn provenance(scenario: &Scenario, averaging: Averaging) -> Provenance {
    let mut provenance = Provenance::new(
        "vortex2d: discrete-vortex model of Section 4, fixed cylinder with fixed rivulet",
    );
    provenance.method = method_text(scenario, SPEED, averaging);
    provenance.angle_convention =
        "alpha = rivulet angle phi, clockwise from the upwind direction".into();
    provenance.units = "alpha in degrees; coefficients on 1/2 rho U^2 D (C_m on D^2)".into();
    provenance.set("command", crate::output::command_as_typed());
    provenance.set(
        "parameters",
        serde_json::to_string(&scenario.vortex().params).unwrap_or_default(),
    );
    provenance.set(
        "rivulet",
        format!(
            "h_r = {}, R = {} m, a = 0.25, b = 0.75",
            scenario.vortex().rivulet_height,
            scenario.cable().radius()
        ),
    );
    provenance.set("code_revision", revision());
    provenance.set("note", "the paper finds agreement with wind-tunnel data for 20-70 degrees (Fig. 23); not measured data");
    provenance
}

/// The load atlas beside the set `out`: `NAME-load-atlas.csv` for `NAME.csv`.
pub fn atlas_path(out: &Path) -> PathBuf {
    let stem = out
        .file_stem()
        .map(|s| s.to_string_lossy().into_owned())
        .unwrap_or_default();
    out.with_file_name(format!("{stem}-load-atlas.csv"))
}

/// The atlas as CSV: `#` lines with the set's provenance and what the columns are, then one row
/// per rivulet angle and sample angle.
fn atlas_csv(atlas: &[AtlasAngle], provenance: &Provenance) -> String {
    let mut text = String::from(
        "# The load atlas of the default coefficient set: the mean surface pressure C_p and the \
         Thwaites wall shear c_f sqrt(Re_D) (towards increasing phi; zero beyond separation) of \
         each rivulet angle's fine run, with the rivulet on the body, with their 95 % half-widths \
         (batch means); phi_deg the sample angle on the circle plane, surface_angle_deg the \
         polar angle of that point on the body (both from the wind, clockwise). Computed, not \
         measured.\n",
    );
    for (key, value) in [
        ("source", provenance.source.as_str()),
        ("method", provenance.method.as_str()),
    ] {
        text.push_str(&format!("# {key}: {value}\n"));
    }
    for (key, value) in &provenance.extra {
        text.push_str(&format!("# {key}: {value}\n"));
    }
    text.push_str(
        "rivulet_phi_deg,phi_deg,surface_angle_deg,C_p,C_p_ci95,cf_sqrt_Re_D,cf_sqrt_Re_D_ci95\n",
    );
    for angle in atlas {
        let s = &angle.surface;
        for k in 0..s.angles.len() {
            text.push_str(&format!(
                "{},{:.1},{:.3},{:.5},{:.5},{:.4},{:.4}\n",
                angle.phi_deg,
                s.angles[k].to_degrees(),
                angle.surface_angles[k].to_degrees(),
                s.pressure[k].mean,
                s.pressure[k].ci95,
                s.wall_shear[k].mean,
                s.wall_shear[k].ci95,
            ));
        }
    }
    text
}

/// Run the command.
pub fn run(args: &Args) -> Result<(), ReportError> {
    // the workspace root: this crate is crates/stay-cable-report
    let root = Path::new(env!("CARGO_MANIFEST_DIR"))
        .ancestors()
        .nth(2)
        .map(Path::to_owned)
        .unwrap_or_default();
    let out = args.out.clone().unwrap_or_else(|| root.join(DEFAULT_FILE));
    validate(args)?;
    // a folder that cannot take the set is refused now, not after minutes of vortex runs
    if let Some(folder) = out.parent().filter(|p| !p.as_os_str().is_empty()) {
        prepare_output_folder(folder)?;
    }
    let started = std::time::Instant::now();
    let base = Scenario::paper_light()?;
    let mut vortex = base.vortex().with_phi_star(args.phi_star);
    if let Some(offset) = args.birth_offset {
        vortex = vortex.with_birth_offset(offset);
    }
    let scenario = base.with_vortex(vortex)?;
    let averaging = Averaging {
        transient: args.transient,
        average: args.average,
    };
    let runs = default_set_runs(
        &scenario,
        &angles(args),
        SPEED,
        averaging,
        Some(ATLAS_POINTS),
    )?;
    let provenance = provenance(&scenario, averaging);
    let table = default_set_table(&runs.records, provenance.clone())?;
    write_atomic(&out, table.to_csv_string(AngleUnit::Deg).as_bytes())?;
    let sidecar = out.with_extension("json");
    let text = serde_json::to_string_pretty(&runs.records)?;
    write_atomic(&sidecar, text.as_bytes())?;
    let atlas = atlas_path(&out);
    write_atomic(&atlas, atlas_csv(&runs.atlas, &provenance).as_bytes())?;
    eprintln!(
        "wrote {}, {} and {} in {:.1} s",
        out.display(),
        sidecar.display(),
        atlas.display(),
        started.elapsed().as_secs_f64()
    );
    Ok(())
}
