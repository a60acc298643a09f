//! `cargo xtask`: the project's commands, one module each.
//!
//! * `linear --case FILE.toml [--json]`: one linear stability analysis ([`linear`]);
//! * `bench`: the criterion benchmarks, summarised as analyses per second ([`mod@bench`]);
//! * `reproduce`: the paper's results as data and a report ([`reproduce`]);
//! * `aero-from-vortex`: the default coefficient set from the vortex method ([`aero_from_vortex`]).
//!
//! Exit codes: 0 success, 2 bad input (unreadable or invalid files, unknown options), 1 any
//! other failure.

mod aero_from_vortex;
mod bench;
mod case;
mod linear;
mod output;
mod reproduce;

use std::process::ExitCode;

use clap::{Parser, Subcommand};

#[derive(Parser)]
#[command(name = "cargo xtask", about = "Stay-cable rain-wind project commands")]
struct Cli {
    #[command(subcommand)]
    command: Command,
}

#[derive(Subcommand)]
enum Command {
    /// Linear stability analysis of one case (TOML).
    Linear(linear::Args),
    /// Run the benchmarks and print analyses per second.
    Bench(bench::Args),
    /// Regenerate the paper's results as data and a report.
    Reproduce(reproduce::Args),
    /// Compute the default coefficient set with the vortex method and write it.
    AeroFromVortex(aero_from_vortex::Args),
}

/// Errors of the commands, split by exit code.
#[derive(Debug, thiserror::Error)]
pub enum XtaskError {
    /// Bad input: exit code 2.
    #[error(transparent)]
    Input(#[from] case::CaseError),
    /// Bad data files: exit code 2.
    #[error(transparent)]
    Data(#[from] aero_data::AeroError),
    /// Anything else: exit code 1.
    #[error("{0}")]
    Failed(String),
    /// An analysis failed: exit code 1.
    #[error(transparent)]
    Linear(#[from] cable_linear::LinearError),
    /// Writing output failed: exit code 1.
    #[error("cannot write {path}: {source}")]
    Write {
        /// The file.
        path: std::path::PathBuf,
        /// The error.
        source: std::io::Error,
    },
}

fn main() -> ExitCode {
    let cli = match Cli::try_parse() {
        Ok(cli) => cli,
        Err(e) => {
            let _ = e.print();
            return ExitCode::from(if e.use_stderr() { 2 } else { 0 });
        }
    };
    let result = match cli.command {
        Command::Linear(args) => linear::run(&args),
        Command::Bench(args) => bench::run(&args),
        Command::Reproduce(args) => reproduce::run(&args),
        Command::AeroFromVortex(args) => aero_from_vortex::run(&args),
    };
    match result {
        Ok(()) => ExitCode::SUCCESS,
        Err(e) => {
            eprintln!("error: {e}");
            match e {
                XtaskError::Input(_) | XtaskError::Data(_) => ExitCode::from(2),
                _ => ExitCode::from(1),
            }
        }
    }
}
