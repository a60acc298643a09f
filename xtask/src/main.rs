//! `cargo xtask`: the repository's commands, one module each, over the `stay-cable` command's.
//!
//! * every command of `stay-cable` (`crates/stay-cable-cli`): `linear`, `reproduce`,
//!   `aero-from-vortex`, `assess`, `sweep`, run by the same code (`stay-cable-report`);
//! * `bench`: the criterion benchmarks, summarised as analyses per second ([`mod@bench`]);
//! * `long-tests`: the soaks and the deep fuzzing that CI leaves out ([`long_tests`]).
//!
//! Exit codes: 0 success, 2 bad input (unreadable or invalid files, unknown options), 1 any
//! other failure.

mod bench;
mod long_tests;

use clap::{Parser, Subcommand};
use stay_cable_report::ReportError;

#[derive(Parser)]
#[command(
    name = "cargo xtask",
    about = "Stay-cable rain-wind project commands",
    after_help = stay_cable_cli::EXIT_CODES_HELP
)]
struct Cli {
    #[command(subcommand)]
    command: Command,
}

#[derive(Subcommand)]
enum Command {
    #[command(flatten)]
    User(stay_cable_cli::Command),
    /// Run the benchmarks and print analyses per second.
    Bench(bench::Args),
    /// Run the checks too long for CI: the soaks and the fuzzers at 20,000 cases.
    LongTests(long_tests::Args),
}

fn main() -> std::process::ExitCode {
    stay_cable_cli::main_with(|cli: Cli| -> Result<(), ReportError> {
        match cli.command {
            Command::User(command) => stay_cable_cli::run(command),
            Command::Bench(args) => bench::run(&args),
            Command::LongTests(args) => long_tests::run(&args),
        }
    })
}
