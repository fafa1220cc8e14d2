//! `quadplan plan`: one mission file, or a batch of JSON missions on stdin (`--jsonl`).

use std::fmt::Write as _;
use std::io::{self, BufRead, BufReader, BufWriter, Read, Write};
use std::path::PathBuf;

use clap::Args;
use serde::Serialize;

use super::summary::PlanSummary;
use super::{io_failure, plan_error_exit_code, print_error, EXIT_BAD_INPUT};
use crate::mission_file;

/// Arguments of `quadplan plan`.
#[derive(Args, Debug, Clone)]
pub struct PlanArgs {
    /// The mission file (TOML, see README.md); `-` reads it from stdin.
    #[arg(required_unless_present = "jsonl", conflicts_with = "jsonl")]
    pub mission: Option<PathBuf>,
    /// Print the plan as one JSON object instead of text.
    #[arg(long)]
    pub json: bool,
    /// Read one JSON mission per line from stdin and write one JSON result per line
    /// (`{"error": ...}` for a line that fails); empty lines are skipped.
    #[arg(long, conflicts_with = "json")]
    pub jsonl: bool,
    /// Instead of planning, report the unconstrained minimal-energy t_f of (39) (paper
    /// §V-C) and the bound it violates, if any.
    #[arg(long, conflicts_with = "jsonl")]
    pub unconstrained_energy: bool,
}

/// Run `quadplan plan`; returns the exit code.
pub fn run(args: &PlanArgs) -> i32 {
    if args.jsonl {
        let stdin = io::stdin().lock();
        let stdout = io::stdout().lock();
        return match batch(stdin, stdout) {
            Ok(()) => 0,
            Err(e) => io_failure(&e),
        };
    }
    // clap guarantees the path without --jsonl.
    let Some(path) = args.mission.as_ref() else {
        print_error(&"a mission file is required (or --jsonl)");
        return EXIT_BAD_INPUT;
    };
    let (name, text) = match read_mission(path) {
        Ok(t) => t,
        Err(e) => {
            print_error(&e);
            return EXIT_BAD_INPUT;
        }
    };
    let mission = match mission_file::parse_toml(&text) {
        Ok(m) => m,
        Err(e) => {
            print_error(&format_args!("{name}: {e}"));
            return EXIT_BAD_INPUT;
        }
    };
    if args.unconstrained_energy {
        return unconstrained_energy(&mission, args.json);
    }
    let plan = match planner::plan(&mission) {
        Ok(p) => p,
        Err(e) => {
            print_error(&e);
            return plan_error_exit_code(&e);
        }
    };
    let summary = PlanSummary::new(&plan);
    let mut out = io::stdout().lock();
    let written = if args.json {
        serde_json::to_writer(&mut out, &summary)
            .map_err(io::Error::from)
            .and_then(|()| out.write_all(b"\n"))
    } else {
        out.write_all(summary.text(&mission).as_bytes())
    };
    match written.and_then(|()| out.flush()) {
        Ok(()) => 0,
        Err(e) => io_failure(&e),
    }
}

/// The mission's display name and text.
fn read_mission(path: &PathBuf) -> Result<(String, String), String> {
    if path.as_os_str() == "-" {
        let mut text = String::new();
        io::stdin()
            .read_to_string(&mut text)
            .map_err(|e| format!("cannot read the mission from stdin: {e}"))?;
        return Ok(("<stdin>".to_string(), text));
    }
    let name = path.display().to_string();
    let text = std::fs::read_to_string(path).map_err(|e| format!("cannot read {name}: {e}"))?;
    Ok((name, text))
}

/// A line of a batch that has no plan.
#[derive(Serialize)]
struct LineError<'a> {
    /// The mission file error or the planner's `Display`.
    error: &'a str,
    /// `"input"` (malformed mission, or input the planner refuses) or `"plan"` (no plan).
    kind: &'static str,
    /// 1-based line of the input.
    line: u64,
}

/// The `--jsonl` loop: every non-empty input line gives exactly one output line.
///
/// Output is buffered and flushed whenever the input has no more lines waiting, so a
/// caller that writes one line and waits for the answer is served at once, and a large
/// batch is written in large blocks.
pub fn batch<R: Read, W: Write>(input: R, output: W) -> io::Result<()> {
    let mut input = BufReader::with_capacity(1 << 16, input);
    let mut out = BufWriter::with_capacity(1 << 16, output);
    let mut line = Vec::with_capacity(1024);
    let mut message = String::new();
    let mut number = 0u64;
    loop {
        if input.buffer().is_empty() {
            out.flush()?;
        }
        line.clear();
        if input.read_until(b'\n', &mut line)? == 0 {
            break;
        }
        number += 1;
        let text = match std::str::from_utf8(&line) {
            Ok(t) => t.trim(),
            Err(e) => {
                message.clear();
                let _ = write!(message, "line is not UTF-8: {e}");
                write_error(&mut out, &message, "input", number)?;
                continue;
            }
        };
        if text.is_empty() {
            continue;
        }
        match mission_file::parse_json(text) {
            Err(e) => {
                message.clear();
                let _ = write!(message, "{e}");
                write_error(&mut out, &message, "input", number)?;
            }
            Ok(mission) => match planner::plan(&mission) {
                Ok(plan) => {
                    serde_json::to_writer(&mut out, &PlanSummary::new(&plan))?;
                    out.write_all(b"\n")?;
                }
                Err(e) => {
                    message.clear();
                    let _ = write!(message, "{e}");
                    let kind = if plan_error_exit_code(&e) == EXIT_BAD_INPUT {
                        "input"
                    } else {
                        "plan"
                    };
                    write_error(&mut out, &message, kind, number)?;
                }
            },
        }
    }
    out.flush()
}

fn write_error<W: Write>(
    out: &mut W,
    error: &str,
    kind: &'static str,
    line: u64,
) -> io::Result<()> {
    serde_json::to_writer(&mut *out, &LineError { error, kind, line })?;
    out.write_all(b"\n")
}

/// `quadplan plan MISSION --unconstrained-energy [--json]`: the unconstrained minimal-energy
/// `t_f` (paper §V-C) and, when it is infeasible, which bound it violates and by how much.
fn unconstrained_energy(mission: &planner::Mission, json: bool) -> i32 {
    let o = match planner::unconstrained_energy_optimum(mission) {
        Ok(o) => o,
        Err(e) => {
            print_error(&e);
            return plan_error_exit_code(&e);
        }
    };
    let text = if json {
        let v = o.violation.map(|v| {
            let b = super::summary::BindingSummary::from_constraint(
                v.constraint,
                v.time,
                v.value,
                v.bound,
            );
            serde_json::json!({ "constraint": b, "excess": v.excess })
        });
        let j = serde_json::json!({ "tf": o.tf, "energy": o.energy, "feasible": v.is_none(), "violation": v });
        format!("{j}\n")
    } else {
        format!("{o}\n")
    };
    let mut out = io::stdout().lock();
    match out.write_all(text.as_bytes()).and_then(|()| out.flush()) {
        Ok(()) => 0,
        Err(e) => io_failure(&e),
    }
}
