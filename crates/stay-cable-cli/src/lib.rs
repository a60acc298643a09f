//! # stay-cable-cli
//!
//! The `stay-cable` command, `cargo install --path crates/stay-cable-cli`: a thin clap layer over
//! the commands of `stay-cable-report`, which `cargo xtask` shares (it adds the repository's own:
//! bench, long-tests).
//!
//! [`Command`] is the command line; [`run`] runs one; [`main_with`] parses, runs and maps a
//! failure to the exit code (2 for bad input, 3 for an output that could not be written, 1 for
//! any other failure; clap's 2 for a usage error).
//!
//! ```no_run
//! use clap::Parser;
//! use stay_cable_cli::{Command, run};
//!
//! #[derive(Parser)]
//! struct Cli {
//!     #[command(subcommand)]
//!     command: Command,
//! }
//! let cli = Cli::parse_from(["stay-cable", "assess", "--cables", "examples/cables.csv"]);
//! run(cli.command)?;
//! # Ok::<(), stay_cable_report::ReportError>(())
//! ```

use stay_cable_report::{ReportError, aero_from_vortex, assess, linear, reproduce, sweep};

/// The exit codes, as `--help` gives them (every command, `stay-cable` and `cargo xtask`).
pub const EXIT_CODES_HELP: &str = "Exit codes: 0 success; 2 bad input (a file or value refused, \
an output folder that cannot be created or written), refused before any work; 3 an output could \
not be written once the run had started (a full disk, an I/O error), with no temporary or \
truncated file left; 1 any other failure (a computation that broke down).";

/// The commands of `stay-cable`.
#[derive(clap::Subcommand)]
pub enum Command {
    /// Linear stability analysis of one case (TOML).
    #[command(after_help = EXIT_CODES_HELP)]
    Linear(linear::Args),
    /// Regenerate the paper's results as data and a report.
    #[command(after_help = EXIT_CODES_HELP)]
    Reproduce(reproduce::Args),
    /// Compute the default coefficient set with the vortex method and write it.
    #[command(after_help = EXIT_CODES_HELP)]
    AeroFromVortex(aero_from_vortex::Args),
    /// Assess the rain-wind risk of every cable of an inventory (CSV or TOML).
    #[command(after_help = EXIT_CODES_HELP)]
    Assess(assess::Args),
    /// Sweep a grid of operating points into a Parquet table, whole or one shard; or merge shards.
    #[command(after_help = EXIT_CODES_HELP)]
    Sweep(sweep::Args),
}

/// Run one command.
///
/// # Errors
/// The command's [`ReportError`].
pub fn run(command: Command) -> Result<(), ReportError> {
    match command {
        Command::Linear(args) => linear::run(&args),
        Command::Reproduce(args) => reproduce::run(&args),
        Command::AeroFromVortex(args) => aero_from_vortex::run(&args),
        Command::Assess(args) => assess::run(&args),
        Command::Sweep(args) => sweep::run(&args),
    }
}

/// Parse the process's command line as `P`, run it with `run_parsed`, print a failure and
/// return the exit code: 0 on success (and for `--help` and `--version`), clap's 2 for a usage
/// error, else [`ReportError::exit_code`].
pub fn main_with<P: clap::Parser>(
    run_parsed: impl FnOnce(P) -> Result<(), ReportError>,
) -> std::process::ExitCode {
    let parsed = match P::try_parse() {
        Ok(parsed) => parsed,
        Err(e) => {
            let _ = e.print();
            return std::process::ExitCode::from(if e.use_stderr() { 2 } else { 0 });
        }
    };
    match run_parsed(parsed) {
        Ok(()) => std::process::ExitCode::SUCCESS,
        Err(e) => {
            eprintln!("error: {e}");
            std::process::ExitCode::from(e.exit_code())
        }
    }
}
