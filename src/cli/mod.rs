//! The command-line program `quadplan`.
//!
//! ```text
//! quadplan                        the paper report: the paper's numbers beside ours
//! quadplan report                 the same
//! quadplan plan MISSION.toml      plan one mission, for a person
//! quadplan plan MISSION.toml --json
//! quadplan plan --jsonl           one JSON mission per stdin line, one JSON result per line
//! quadplan validate --missions N --seed S [--json]   certify N random missions' answers
//! ```
//!
//! Exit codes: 0 success; 1 the planner found no plan (infeasible, hover impossible ...);
//! 2 bad input (unreadable or malformed mission file, a value the planner refuses as
//! input, bad command line).

pub mod batch;
mod plan;
pub mod report;
pub mod simulate;
mod summary;
pub mod table1;
pub mod validate;

use std::ffi::OsString;
use std::io::{self, Write};

use clap::{Parser, Subcommand};
use planner::PlanError;

pub use plan::{route_error, PlanArgs};
pub use summary::{BindingSummary, PlanSummary};

/// Exit code when the planner finds no plan for a well-formed mission.
pub const EXIT_NO_PLAN: i32 = 1;
/// Exit code for bad input: the mission file or command line, or a value the planner
/// refuses as input.
pub const EXIT_BAD_INPUT: i32 = 2;

/// Flatness-based minimal-time trajectory planning for a quadrotor (Chamseddine et al.,
/// IEEE TAES 2012). Without a command: the paper report.
#[derive(Parser, Debug)]
#[command(name = "quadplan", version, about, long_about = None)]
pub struct Cli {
    /// What to do (default: `report`).
    #[command(subcommand)]
    pub command: Option<Command>,
}

/// The subcommands.
#[derive(Subcommand, Debug)]
pub enum Command {
    /// Plan a mission file (TOML), or a batch of JSON missions from stdin with --jsonl.
    Plan(PlanArgs),
    /// Print the paper report (what `quadplan` without a command does).
    Report,
    /// Fly a scenario in closed loop: nonlinear model (1) or linear model (6), flatness-based
    /// controller (14)-(15), rotor faults (41), replanning (47); CSV log and SVG figures.
    Simulate(simulate::SimulateArgs),
    /// Reproduce the paper's Table I: computing time of the planning approaches (§VI), 100 runs
    /// per cell, medians of repeated batches, beside the paper's.
    Table1(table1::Table1Args),
    /// Plan random missions across everything the planner supports and certify each answer:
    /// every bound on all of [0, t_f] (planner::verify), the minimality of t_f, every "no
    /// plan" re-checked; prints the counts (exit 1 when a count that must be 0 is not).
    Validate(validate::ValidateArgs),
}

/// Entry point of the binary; returns the process exit code.
pub fn main() -> i32 {
    run(std::env::args_os())
}

/// Parse `args` (the program name first) and run the command; returns the exit code.
pub fn run<I, T>(args: I) -> i32
where
    I: IntoIterator<Item = T>,
    T: Into<OsString> + Clone,
{
    let cli = match Cli::try_parse_from(args) {
        Ok(cli) => cli,
        Err(e) => {
            // --help and --version land here too, with exit code 0.
            let _ = e.print();
            return e.exit_code();
        }
    };
    match cli.command {
        None | Some(Command::Report) => report(),
        Some(Command::Plan(args)) => plan::run(&args),
        Some(Command::Simulate(args)) => simulate::run(&args),
        Some(Command::Table1(args)) => table1::run(&args),
        Some(Command::Validate(args)) => validate::run(&args),
    }
}

fn report() -> i32 {
    let text = report::paper_report();
    let mut out = io::stdout().lock();
    match out.write_all(text.as_bytes()).and_then(|()| out.flush()) {
        Ok(()) => 0,
        Err(e) => io_failure(&e),
    }
}

/// The exit code for a planning error: [`EXIT_BAD_INPUT`] when the mission's numbers are
/// refused as input ([`PlanError::InvalidInput`], [`PlanError::TooManyDerivatives`]),
/// [`EXIT_NO_PLAN`] otherwise.
pub fn plan_error_exit_code(e: &PlanError) -> i32 {
    match e {
        PlanError::InvalidInput { .. } | PlanError::TooManyDerivatives { .. } => EXIT_BAD_INPUT,
        _ => EXIT_NO_PLAN,
    }
}

/// Print `error: message` on stderr.
fn print_error(message: &dyn std::fmt::Display) {
    let _ = writeln!(io::stderr().lock(), "error: {message}");
}

/// A failed write to stdout: a closed pipe (`quadplan ... | head`) is not an error.
fn io_failure(e: &io::Error) -> i32 {
    if e.kind() == io::ErrorKind::BrokenPipe {
        0
    } else {
        print_error(&format_args!("cannot write the output: {e}"));
        EXIT_NO_PLAN
    }
}
