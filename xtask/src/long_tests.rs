//! `cargo xtask long-tests`: the checks too long for CI, in one command.
//!
//! CI runs the fast suite (`cargo test --workspace`, under 12 minutes for the whole of `.ci/run`
//! on 2 cores). This command runs, in release builds, what it leaves out:
//!
//! * the soaks: the `#[ignore]`d tests of every crate (`-- --ignored`), among them the vortex
//!   engine and the coupled integrator over 1e5 steps with their memory and invariant checks;
//! * the fuzzers at depth: every proptest that reads `FUZZ_CASES` (the table and case parsers)
//!   with 20,000 cases instead of CI's 64.
//!
//! `cargo xtask reproduce --long` (the 100-period vortex convergence study) is the third long
//! check; it writes results rather than passing or failing, so it stays a reproduce option.

use std::process::Command;

use clap::Parser;

use crate::bench::{run_tool, workspace_root};
use stay_cable_report::ReportError;

/// Options of `cargo xtask long-tests`.
#[derive(Parser)]
pub struct Args {
    /// Cases of each `FUZZ_CASES` proptest.
    #[arg(long, default_value_t = 20_000)]
    fuzz_cases: u32,
    /// Skip the soaks (the ignored tests).
    #[arg(long)]
    no_soak: bool,
    /// Skip the deep fuzzing.
    #[arg(long)]
    no_fuzz: bool,
}

/// Run the command.
pub fn run(args: &Args) -> Result<(), ReportError> {
    let root = workspace_root();
    let cargo = std::env::var("CARGO").unwrap_or_else(|_| "cargo".into());
    if !args.no_soak {
        run_tool(Command::new(&cargo).current_dir(&root).args([
            "test",
            "--release",
            "--workspace",
            "--",
            "--ignored",
        ]))?;
    }
    if !args.no_fuzz {
        let cases = args.fuzz_cases.to_string();
        // (package, test target, name filter): the tests that read FUZZ_CASES
        let fuzzers = [
            ("aero-data", "--test=fuzz", ""),
            ("stay-cable-report", "--lib", "never_panic"),
            ("stay-cable-cli", "--test=sweep_cli", "never_crash"),
            ("stay-cable-cli", "--test=assess_cli", "never_crash"),
            ("stay-cable", "--test=assess", "never_pass"),
        ];
        for (package, target, filter) in fuzzers {
            run_tool(
                Command::new(&cargo)
                    .current_dir(&root)
                    .env("FUZZ_CASES", &cases)
                    .args(["test", "--release", "-p", package, target, "--", filter]),
            )?;
        }
    }
    Ok(())
}
