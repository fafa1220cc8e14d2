//! `quadplan plan`: one mission file, or a batch of JSON missions on stdin (`--jsonl`).

use std::io::{self, Read, Write};
use std::path::{Path, PathBuf};

use clap::Args;

use super::summary::PlanSummary;
use super::{io_failure, plan_error_exit_code, print_error, EXIT_BAD_INPUT};
use crate::mission_file;
use crate::trajectory::{self, svg, ExportError, Trajectory};
use planner::{LegFailure, RouteError, Stop};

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
    /// Sample the trajectory every DT seconds (and at its end): a CSV time series with the
    /// header t,x,x1,...,pitch,roll (README.md), on stdout or into --out.
    #[arg(long, value_name = "DT", allow_negative_numbers = true,
          conflicts_with_all = ["jsonl", "unconstrained_energy", "export"])]
    pub samples: Option<f64>,
    /// Export the trajectory for a vehicle: `crazyflie` (piecewise polynomials of degree 7,
    /// one CSV row per segment; 3/7 plans only), on stdout or into --out.
    #[arg(long, value_name = "FORMAT", conflicts_with_all = ["jsonl", "unconstrained_energy"])]
    pub export: Option<ExportFormat>,
    /// Write the --samples or --export CSV into FILE instead of stdout.
    #[arg(long, value_name = "FILE")]
    pub out: Option<PathBuf>,
    /// Write figures of the plan into DIR: thrusts.svg, path.svg, and angles.svg when pitch
    /// or roll are bounded.
    #[arg(long, value_name = "DIR", conflicts_with_all = ["jsonl", "unconstrained_energy"])]
    pub svg: Option<PathBuf>,
}

/// The vehicle formats of `--export`.
#[derive(clap::ValueEnum, Clone, Copy, Debug, PartialEq, Eq)]
pub enum ExportFormat {
    /// The Crazyflie's piecewise-polynomial CSV (`Duration,x^0,...,yaw^7`).
    Crazyflie,
}

/// Run `quadplan plan`; returns the exit code.
pub fn run(args: &PlanArgs) -> i32 {
    if args.jsonl {
        return match super::batch::batch(io::stdin(), io::stdout().lock()) {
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
    let route = match mission_file::parse_route_toml(&text) {
        Ok(m) => m,
        Err(e) => {
            print_error(&format_args!("{name}: {e}"));
            return EXIT_BAD_INPUT;
        }
    };
    if args.unconstrained_energy {
        if route.legs() > 1 || route.goal_duration.is_some() {
            print_error(&"--unconstrained-energy plans one free leg: the mission has waypoints or a goal.duration");
            return EXIT_BAD_INPUT;
        }
        return unconstrained_energy(&name, &route.mission, args.json);
    }
    let csv_to_stdout = (args.samples.is_some() || args.export.is_some()) && args.out.is_none();
    if args.out.is_some() && args.samples.is_none() && args.export.is_none() {
        print_error(&"--out names the file of --samples or --export: give one of them");
        return EXIT_BAD_INPUT;
    }
    if csv_to_stdout && args.json {
        print_error(&"--json and the CSV would both go to stdout: write the CSV with --out FILE");
        return EXIT_BAD_INPUT;
    }
    let trajectory = match Trajectory::plan(route) {
        Ok(t) => t,
        Err(e) => {
            let (message, code) = route_error(&e);
            print_error(&format_args!("{name}: {message}"));
            return code;
        }
    };
    if let Some(dir) = &args.svg {
        let title = mission_title(path);
        if let Err(e) = svg::write_figures(dir, &title, &trajectory) {
            print_error(&e);
            return super::EXIT_NO_PLAN;
        }
    }
    if let Some(code) = write_csv(args, &trajectory) {
        if code != 0 || csv_to_stdout {
            return code;
        }
    }
    let summary = PlanSummary::from_trajectory(&trajectory);
    let mut out = io::stdout().lock();
    let written = if args.json {
        serde_json::to_writer(&mut out, &summary)
            .map_err(io::Error::from)
            .and_then(|()| out.write_all(b"\n"))
    } else {
        out.write_all(summary.text(&trajectory.route.mission).as_bytes())
    };
    match written.and_then(|()| out.flush()) {
        Ok(()) => 0,
        Err(e) => io_failure(&e),
    }
}

/// `--samples` / `--export` into `--out` or stdout: `None` when neither is asked for, else
/// the exit code.
fn write_csv(args: &PlanArgs, t: &Trajectory) -> Option<i32> {
    let write = |out: &mut dyn Write| match (args.samples, args.export) {
        (Some(dt), _) => trajectory::write_samples(t, dt, out),
        (None, Some(ExportFormat::Crazyflie)) => trajectory::write_crazyflie(t, out),
        (None, None) => Ok(()),
    };
    if args.samples.is_none() && args.export.is_none() {
        return None;
    }
    let result = match &args.out {
        Some(file) => match std::fs::File::create(file) {
            Ok(mut f) => write(&mut f),
            Err(e) => {
                print_error(&format_args!("cannot create {}: {e}", file.display()));
                return Some(EXIT_BAD_INPUT);
            }
        },
        None => write(&mut io::stdout().lock()),
    };
    Some(match result {
        Ok(()) => 0,
        Err(ExportError::Refused(m)) => {
            print_error(&m);
            EXIT_BAD_INPUT
        }
        Err(ExportError::Io(e)) => io_failure(&e),
    })
}

/// The figures' title: the mission file's stem.
fn mission_title(path: &Path) -> String {
    path.file_stem()
        .and_then(|s| s.to_str())
        .filter(|s| *s != "-")
        .unwrap_or("mission")
        .to_string()
}

/// The message and exit code of a route without plan. A one-leg mission keeps the
/// planner's own message; with waypoints the message names the leg.
pub fn route_error(e: &RouteError) -> (String, i32) {
    let (message, code) = route_error_parts(e);
    (message.to_string(), code)
}

/// [`route_error`]'s message (to be written) and exit code.
pub fn route_error_parts(e: &RouteError) -> (&dyn std::fmt::Display, i32) {
    match e {
        RouteError::Leg {
            leg: 1,
            from: Stop::Start,
            to: Stop::Goal,
            failure: LegFailure::Plan(p),
        } => (p, plan_error_exit_code(p)),
        RouteError::Leg {
            failure: LegFailure::Plan(p),
            ..
        } => (e, plan_error_exit_code(p)),
        _ => (e, super::EXIT_NO_PLAN),
    }
}

/// The mission's display name and text.
fn read_mission(path: &PathBuf) -> Result<(String, String), String> {
    let limit = mission_file::MAX_MISSION_BYTES as u64;
    let too_large =
        |name: &str| format!("{name}: the mission is more than {limit} bytes (1 MiB), the limit");
    let mut text = String::new();
    if path.as_os_str() == "-" {
        io::stdin()
            .take(limit + 1)
            .read_to_string(&mut text)
            .map_err(|e| format!("cannot read the mission from stdin: {e}"))?;
        if text.len() as u64 > limit {
            return Err(too_large("<stdin>"));
        }
        return Ok(("<stdin>".to_string(), text));
    }
    let name = path.display().to_string();
    // Read at most the limit (and one byte more to tell): `plan /dev/zero` ends here.
    std::fs::File::open(path)
        .and_then(|f| f.take(limit + 1).read_to_string(&mut text))
        .map_err(|e| format!("cannot read {name}: {e}"))?;
    if text.len() as u64 > limit {
        return Err(too_large(&name));
    }
    Ok((name, text))
}

/// `quadplan plan MISSION --unconstrained-energy [--json]`: the unconstrained minimal-energy
/// `t_f` (paper §V-C) and, when it is infeasible, which bound it violates and by how much.
fn unconstrained_energy(name: &str, mission: &planner::Mission, json: bool) -> i32 {
    let o = match planner::unconstrained_energy_optimum(mission) {
        Ok(o) => o,
        Err(e) => {
            print_error(&format_args!("{name}: {e}"));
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
