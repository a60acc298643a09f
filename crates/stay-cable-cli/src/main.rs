//! `stay-cable`: the rain-wind model of bridge stay cables on the command line.
//!
//! `stay-cable assess --cables FILE`, `stay-cable sweep --grid FILE.toml`, `stay-cable linear
//! --case FILE.toml`, `stay-cable reproduce`, `stay-cable aero-from-vortex`; `stay-cable --help`
//! for the options. Exit codes: 0 success, 2 bad input, 3 an output that could not be
//! written (a full disk), 1 any other failure.

use clap::Parser;
use stay_cable_cli::{Command, main_with, run};

/// The version and the git revision it was built from (build.rs).
const VERSION: &str = concat!(
    env!("CARGO_PKG_VERSION"),
    " (",
    env!("STAY_CABLE_GIT_REVISION"),
    ")"
);

#[derive(Parser)]
#[command(
    name = "stay-cable",
    version = VERSION,
    about = "Rain-wind induced vibration of bridge stay cables: assess cables, sweep operating points, reproduce the paper",
    after_help = stay_cable_cli::EXIT_CODES_HELP
)]
struct Cli {
    #[command(subcommand)]
    command: Command,
}

fn main() -> std::process::ExitCode {
    main_with(|cli: Cli| run(cli.command))
}
