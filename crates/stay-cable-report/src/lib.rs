//! # stay-cable-report
//!
//! The project's outputs as a library: every file format and every report the commands write,
//! shared by the `stay-cable` command (`crates/stay-cable-cli`), `cargo xtask` and any other
//! front end.
//!
//! * [`assess`]: the rain-wind risk of an inventory of real cables (CSV or TOML), its report;
//! * [`sweep`]: linear sweeps over a grid of operating points as Parquet tables, whole or in
//!   shards for job arrays, and the merge of shards;
//! * [`linear`]: one linear stability analysis of a case file ([`case`]);
//! * [`reproduce`]: the paper's results as data and a report: the figure registry and its CSV
//!   schemas, the plots (pure-Rust SVG and PNG with an embedded font), the report writer;
//! * [`aero_from_vortex`]: the default coefficient set from the vortex method;
//! * [`output`]: atomic file writing and CSV helpers shared by all of them;
//! * [`error`]: [`ReportError`] and its exit code (2 for bad input, 3 for an output that could
//!   not be written, 1 for any other failure).
//!
//! Each command is an `Args` struct (clap, so front ends share the options and their help) and a
//! `run(&Args)`:
//!
//! ```no_run
//! use std::path::PathBuf;
//! use clap::Parser;
//!
//! #[derive(Parser)]
//! struct Assess {
//!     #[command(flatten)]
//!     args: stay_cable_report::assess::Args,
//! }
//! let parsed = Assess::parse_from(["assess", "--cables", "examples/cables.csv", "--out", "out"]);
//! stay_cable_report::assess::run(&parsed.args)?;
//! # Ok::<(), stay_cable_report::ReportError>(())
//! ```

pub mod aero_from_vortex;
pub mod assess;
pub mod case;
pub mod error;
pub mod linear;
pub mod output;
pub mod reproduce;
pub mod sweep;

pub use error::{EXIT_BAD_INPUT, EXIT_FAILURE, EXIT_WRITE_FAILED, ReportError};
