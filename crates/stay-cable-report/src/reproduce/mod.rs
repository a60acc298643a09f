//! `cargo xtask reproduce`: the paper's results as data (CSV + JSON sidecar) and a report.
//!
//! Every figure of the paper with results (3-15, 17-25) has an entry in `figures::FIGURES`.
//! Each entry either computes its data from the project's crates or states why it cannot yet
//! (the wind-tunnel data of Figs 3-4 are not available, docs/model.md; the vortex and
//! coupled results need the `vortex2d` and `cable-coupled` crates). `report.md` lists every
//! figure and every numerical claim of the text with our number or the reason there is none.
//!
//! Options: `--out DIR` (default `target/reproduce`), `--fig N` (repeatable), `--list`, `--quick`
//! (coarse grids, for CI), `--long` (long vortex records for the convergence study), `--aero FILE` and `--phi0 FILE` (users' tables in the formats of
//! `aero-data`), `--fresh`. Outputs are written atomically; bad input exits with code 2. A run
//! that is interrupted and started again keeps the figures an earlier run finished with the same
//! inputs and code revision (`resume`).

pub(crate) mod figures;
pub(crate) mod inputs;
pub(crate) mod lock;
pub mod publish;
mod report;
mod resume;

use std::path::{Path, PathBuf};
use std::time::Instant;

use crate::ReportError;
use crate::case::CaseError;
use crate::output::write_atomic;
use figures::Figure;

/// Arguments of `reproduce`.
#[derive(clap::Args)]
pub struct Args {
    /// Output folder.
    #[arg(long, default_value = "target/reproduce")]
    out: PathBuf,
    /// Only these figures (repeatable): a figure number, or `map` for the (U, phi0) map.
    #[arg(long = "fig")]
    figures: Vec<String>,
    /// List the figures and exit.
    #[arg(long)]
    list: bool,
    /// Coarse grids and short runs (a smoke test).
    #[arg(long)]
    quick: bool,
    /// Long vortex records (about 100 shedding periods, and Delta T down to 0.025 R/U) for the
    /// convergence study `conv` (docs/vortex2d.md, which gives its run time).
    #[arg(long, conflicts_with = "quick")]
    long: bool,
    /// A coefficient table (CSV or JSON) replacing the default set.
    #[arg(long)]
    aero: Option<PathBuf>,
    /// A phi0(U) table (CSV or JSON) replacing the frictionless equilibrium.
    #[arg(long)]
    phi0: Option<PathBuf>,
    /// Recompute every figure, even those an earlier run with the same inputs finished.
    #[arg(long)]
    fresh: bool,
    /// Also copy the reports, the PNG plots and the data files the reports link (each at most
    /// 256 KB) into this folder (e.g. docs/reproduction), replacing the plots and data files an
    /// earlier publication left there.
    #[arg(long)]
    publish: Option<PathBuf>,
}

/// What one figure produced.
#[derive(Default, serde::Serialize, serde::Deserialize)]
pub struct FigureOutcome {
    /// The figure's id (its number in the paper, or a name for results beyond it).
    #[serde(skip)]
    pub id: &'static str,
    /// Its title.
    #[serde(skip)]
    pub title: &'static str,
    /// Files written, relative to the output folder.
    pub files: Vec<String>,
    /// One line per result, for the report.
    pub findings: Vec<String>,
    /// Why nothing (or only part) could be computed, if so.
    pub missing: Option<String>,
    /// What the figure's experiment produced for the claims of the paper that rest on it.
    #[serde(default)]
    pub evidence: Vec<stay_cable::Evidence>,
    /// The linear claims' verdicts across the coefficient ensemble (the `prob` figure).
    #[serde(default)]
    pub claim_tallies: Vec<stay_cable::experiments::probability::ClaimTally>,
    /// Wall time, s.
    pub seconds: f64,
}

impl FigureOutcome {
    /// A computed figure: its files and findings.
    pub fn computed(files: Vec<String>, findings: Vec<String>) -> Self {
        Self {
            files,
            findings,
            ..Self::default()
        }
    }

    /// The same with the evidence for the claims of the paper.
    pub fn with_evidence(
        mut self,
        evidence: impl IntoIterator<Item = stay_cable::Evidence>,
    ) -> Self {
        self.evidence.extend(evidence);
        self
    }

    /// A figure that could not be computed, and why.
    pub fn not_computed(reason: impl Into<String>) -> Self {
        Self {
            missing: Some(reason.into()),
            ..Self::default()
        }
    }
}

/// Run the command.
pub fn run(args: &Args) -> Result<(), ReportError> {
    if args.list {
        #[allow(clippy::print_stdout)] // the command's output
        for figure in figures::FIGURES {
            let files: Vec<&str> = figure.csv.iter().map(|c| c.file).collect();
            println!("{:>5}  {} [{}]", figure.id, figure.title, files.join(", "));
        }
        return Ok(());
    }
    for id in &args.figures {
        if !figures::FIGURES.iter().any(|f| f.id == id) {
            return Err(CaseError::UnknownFigure { id: id.clone() }.into());
        }
    }
    let mut inputs = inputs::Inputs::load(args.aero.as_deref(), args.phi0.as_deref(), args.quick)?;
    let _lock = lock::prepare(&args.out)?;
    inputs.long = args.long;
    let selected: Vec<_> = figures::FIGURES
        .iter()
        .filter(|f| args.figures.is_empty() || args.figures.iter().any(|id| id == f.id))
        .collect();
    let mut outcomes = Vec::new();
    let key = resume::key(&inputs);
    for figure in selected {
        let start = Instant::now();
        if !args.fresh
            && let Some(done) = resume::finished(&args.out, figure.id, &key)
        {
            eprintln!(
                "{:>4}: {} (finished by an earlier run, kept)",
                figure.id, figure.title
            );
            outcomes.push(FigureOutcome {
                id: figure.id,
                title: figure.title,
                ..done
            });
            continue;
        }
        eprintln!("{:>4}: {}", figure.id, figure.title);
        let mut outcome = (figure.compute)(&inputs, &args.out)?;
        outcome.id = figure.id;
        outcome.title = figure.title;
        if outcome.missing.is_none() {
            outcome.files.extend(plot_figure(&args.out, figure)?);
        }
        outcome.seconds = start.elapsed().as_secs_f64();
        resume::record(&args.out, &key, &outcome)?;
        outcomes.push(outcome);
    }
    let text = report::render(&inputs, &outcomes, &args.out);
    write_atomic(&args.out.join("report.md"), text.as_bytes())?;
    let html = report::render_html(&inputs, &outcomes, &args.out);
    write_atomic(&args.out.join("report.html"), html.as_bytes())?;
    if let Some(dest) = &args.publish {
        publish::publish(&args.out, &outcomes, dest)?;
    }
    eprintln!("\nwall time per figure:");
    for o in &outcomes {
        let note = if o.missing.is_some() {
            " (not computed)"
        } else {
            ""
        };
        eprintln!("  {:>4}: {:8.3} s{note}", o.id, o.seconds);
    }
    eprintln!("report: {}", args.out.join("report.md").display());
    Ok(())
}

/// Draw every plot of `figure` from its CSVs in `out` and write them there; returns the files
/// written. Figs 3, 4 and the (U, phi0) map say in their titles that the data are ours, not the
/// paper's.
fn plot_figure(out: &Path, figure: &Figure) -> Result<Vec<String>, ReportError> {
    let mut files = Vec::new();
    for spec in figure.plots {
        let (id, title) = (figure.id, figure.title);
        let caption = match (id, spec.plot_title()) {
            ("3" | "4" | "map", _) => format!("Fig. {id}: {title} [our data, not the paper's]"),
            (_, Some(plot_title)) => format!("Fig. {id}: {plot_title}"),
            (_, None) => format!("Fig. {id}: {title}"),
        };
        for file in stay_cable_plot::render(out, spec, &caption)? {
            write_atomic(&out.join(&file.name), &file.bytes)?;
            files.push(file.name);
        }
    }
    Ok(files)
}
