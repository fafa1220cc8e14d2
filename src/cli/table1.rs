//! `quadplan table1`: measures Table I of the paper on this machine (see
//! [`crate::baselines::table1`]) and prints it, or its JSON; and its section of the default report.

use std::time::Duration;

use crate::baselines::grid::PAPER_STEP;
use crate::baselines::table1::{Config, RUNS, SEED};
use crate::baselines::table1_report::Table1;

/// Default measuring time per cell, s (8 cells: a few seconds in all).
pub const DEFAULT_TIME_PER_CELL: f64 = 0.4;

/// Arguments of `quadplan table1`.
#[derive(clap::Args, Clone, Debug, PartialEq)]
pub struct Table1Args {
    /// Print the table as JSON (cells keyed by bench id, times and t_f in seconds).
    #[arg(long)]
    pub json: bool,
    /// Seed of the random initial guesses.
    #[arg(long, default_value_t = SEED)]
    pub seed: u64,
    /// Grid step of the sampled approaches, s.
    #[arg(long, default_value_t = PAPER_STEP)]
    pub grid_step: f64,
    /// Measuring time per cell, s (the median of as many batches of 100 runs as fit, at least 5).
    #[arg(long, default_value_t = DEFAULT_TIME_PER_CELL)]
    pub time_per_cell: f64,
}

impl Default for Table1Args {
    fn default() -> Self {
        Table1Args {
            json: false,
            seed: SEED,
            grid_step: PAPER_STEP,
            time_per_cell: DEFAULT_TIME_PER_CELL,
        }
    }
}

fn check(args: &Table1Args) -> Result<(), String> {
    if !(args.grid_step.is_finite() && args.grid_step > 0.0) {
        return Err(format!(
            "invalid --grid-step {}: must be finite and > 0 (s)",
            args.grid_step
        ));
    }
    if !(args.time_per_cell.is_finite() && args.time_per_cell > 0.0 && args.time_per_cell <= 600.0)
    {
        return Err(format!(
            "invalid --time-per-cell {}: must be in (0, 600] (s)",
            args.time_per_cell
        ));
    }
    Ok(())
}

/// Measures the table with `args`' setup.
pub fn measure(args: &Table1Args) -> Result<Table1, String> {
    check(args)?;
    let config = Config {
        runs: RUNS,
        seed: args.seed,
        grid_step: args.grid_step,
    };
    Ok(Table1::measure(
        &config,
        Duration::from_secs_f64(args.time_per_cell),
    ))
}

/// Runs `quadplan table1`; the exit code: 0, 1 when a cell could not be measured, 2 for
/// bad arguments.
pub fn run(args: &Table1Args) -> i32 {
    let table = match measure(args) {
        Ok(t) => t,
        Err(e) => {
            eprintln!("quadplan table1: {e}");
            return 2;
        }
    };
    if args.json {
        match serde_json::to_string_pretty(&table.json()) {
            Ok(s) => println!("{s}"),
            Err(e) => {
                eprintln!("quadplan table1: {e}");
                return 1;
            }
        }
    } else {
        print!("{}", table.text());
    }
    if table.complete() {
        0
    } else {
        1
    }
}

/// The Table I section of the default report: `(title, body)`. Measures with the
/// defaults (a few seconds).
pub fn report_section() -> (String, String) {
    let title = "Table I: computing time of the planning approaches (§VI)".to_string();
    match measure(&Table1Args::default()) {
        Ok(t) => (title, t.text()),
        Err(e) => (title, format!("not measured: {e}\n")),
    }
}

/// [`report_section`] as a section of the default report ([`super::report::SECTIONS`]).
pub fn table1_section() -> crate::report::Section {
    let (title, body) = report_section();
    crate::report::Section::new(title, body)
}
