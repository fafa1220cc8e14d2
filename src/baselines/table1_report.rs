//! Measuring Table I on this machine and printing it in the paper's layout, beside the
//! paper's figures, with the speed-up ratios between rows; or as JSON.

use std::fmt::Write as _;
use std::time::Duration;

use planner::Degrees;
use serde_json::{json, Map, Value};

use super::grid::PAPER_STEP;
use super::solver::{BRACKET_FACTOR, REL_TOL};
use super::table1::{
    bench_id, degrees_id, time_interleaved, Approach, Batch, Config, Timing, DEGREES,
    GUESS_INTERVAL,
};

/// The ratios reported: `(numerator, denominator)`, time over time.
pub const RATIOS: [(Approach, Approach); 6] = [
    (Approach::Model6Sampled, Approach::Model6Algebraic),
    (Approach::Model5Sampled, Approach::Model6Algebraic),
    (Approach::Model5Sampled, Approach::Model6Sampled),
    (Approach::Model6NumericRoots, Approach::Model6Algebraic),
    (Approach::Model6Sampled, Approach::Model6NumericRoots),
    (Approach::Model5Sampled, Approach::Model5Algebraic),
];

/// Least batches timed per cell.
pub const MIN_BATCHES: usize = 5;

/// What was measured for one cell.
#[derive(Clone, Debug, PartialEq)]
pub struct CellData {
    /// Median time of a batch of `runs` runs, s.
    pub time_s: f64,
    /// Fastest batch, s.
    pub min_time_s: f64,
    /// Batches timed.
    pub batches: usize,
    /// `t_f` of the first run, s.
    pub tf_s: f64,
    /// Largest minus smallest `t_f` over the runs, s.
    pub tf_spread_s: f64,
    /// Mean constraint evaluations per run (0 for the generated planner).
    pub evaluations_per_run: f64,
}

/// One cell: its measurement, or why it could not be measured.
#[derive(Clone, Debug, PartialEq)]
pub struct Cell {
    /// The row.
    pub approach: Approach,
    /// The column pair.
    pub degrees: Degrees,
    /// The measurement, or the planner's error.
    pub outcome: Result<CellData, String>,
}

/// Table I as measured here.
#[derive(Clone, Debug, PartialEq)]
pub struct Table1 {
    /// Cells in table order (approach-major).
    pub cells: Vec<Cell>,
    /// The CPU it ran on.
    pub machine: String,
    /// The setup.
    pub config: Config,
    /// Measuring time per cell, s.
    pub budget_s: f64,
}

/// The paper's ratio `time(num) / time(den)` for `degrees`, if it has both rows.
pub fn paper_ratio(num: Approach, den: Approach, degrees: Degrees) -> Option<f64> {
    Some(num.paper(degrees)?.time_s / den.paper(degrees)?.time_s)
}

/// The CPU model and number of logical CPUs, from `/proc/cpuinfo` where there is one.
pub fn machine() -> String {
    let cpus = std::thread::available_parallelism().map_or(1, |n| n.get());
    let model = std::fs::read_to_string("/proc/cpuinfo")
        .ok()
        .and_then(|s| {
            s.lines()
                .find(|l| l.starts_with("model name"))
                .and_then(|l| l.split(':').nth(1))
                .map(|m| m.trim().to_string())
        })
        .unwrap_or_else(|| std::env::consts::ARCH.to_string());
    format!("{model}, {cpus} logical CPUs, {}", std::env::consts::OS)
}

fn cell_data(batch: &Batch, timing: Timing) -> Result<CellData, String> {
    let runs = batch.runs().map_err(|e| e.to_string())?;
    let (mut lo, mut hi, mut evals) = (f64::INFINITY, f64::NEG_INFINITY, 0u64);
    for r in &runs {
        lo = lo.min(r.tf);
        hi = hi.max(r.tf);
        evals += u64::from(r.evaluations);
    }
    Ok(CellData {
        time_s: timing.median_s,
        min_time_s: timing.min_s,
        batches: timing.batches,
        tf_s: runs.first().map_or(batch.optimum, |r| r.tf),
        tf_spread_s: if runs.is_empty() { 0.0 } else { hi - lo },
        evaluations_per_run: evals as f64 / runs.len().max(1) as f64,
    })
}

fn fmt_time(s: f64) -> String {
    if s >= 1.0 {
        format!("{s:.3} s")
    } else if s >= 1e-3 {
        format!("{:.3} ms", s * 1e3)
    } else {
        format!("{:.2} us", s * 1e6)
    }
}

impl Table1 {
    /// Measures every cell, `budget` of batches each (plus one warm-up batch), all cells
    /// in turn ([`time_interleaved`]).
    pub fn measure(config: &Config, budget: Duration) -> Table1 {
        let mut made = Vec::new();
        for approach in Approach::ALL {
            for degrees in DEGREES {
                made.push((approach, degrees, Batch::new(approach, degrees, config)));
            }
        }
        let ready: Vec<Batch> = made
            .iter()
            .filter_map(|(_, _, b)| b.as_ref().ok().cloned())
            .collect();
        let mut timings = time_interleaved(&ready, budget, MIN_BATCHES).into_iter();
        let mut ready = ready.iter();
        let cells = made
            .into_iter()
            .map(|(approach, degrees, b)| {
                let outcome = match b {
                    Err(e) => Err(e.to_string()),
                    Ok(_) => match (ready.next(), timings.next()) {
                        (Some(batch), Some(Ok(t))) => cell_data(batch, t),
                        (_, Some(Err(e))) => Err(e.to_string()),
                        _ => Err("not timed".to_string()),
                    },
                };
                Cell {
                    approach,
                    degrees,
                    outcome,
                }
            })
            .collect();
        Table1 {
            cells,
            machine: machine(),
            config: *config,
            budget_s: budget.as_secs_f64(),
        }
    }

    /// The measurement of a cell, if it succeeded.
    pub fn cell(&self, approach: Approach, degrees: Degrees) -> Option<&CellData> {
        self.cells
            .iter()
            .find(|c| c.approach == approach && c.degrees == degrees)
            .and_then(|c| c.outcome.as_ref().ok())
    }

    /// Our ratio `time(num) / time(den)` for `degrees`.
    pub fn ratio(&self, num: Approach, den: Approach, degrees: Degrees) -> Option<f64> {
        Some(self.cell(num, degrees)?.time_s / self.cell(den, degrees)?.time_s)
    }

    /// Whether every cell was measured.
    pub fn complete(&self) -> bool {
        self.cells.iter().all(|c| c.outcome.is_ok())
    }

    /// The table as text, in the paper's layout (ours beside the paper's).
    pub fn text(&self) -> String {
        let mut o = String::new();
        let runs = self.config.runs;
        let _ = writeln!(
            o,
            "Computing time of {runs} runs (median of repeated batches) and nominal solution t_f;\npaper: MATLAB fmincon on a Pentium M 1.6 GHz. Here: {}.",
            self.machine
        );
        let _ = writeln!(o);
        let _ = writeln!(
            o,
            "{:<40} | {:^45} | {:^45}",
            "", "polynomials 3 (F1/F4) and 7 (F2/F3)", "polynomials 5 (F1/F4) and 9 (F2/F3)"
        );
        let _ = writeln!(
            o,
            "{:<40} | {:>11} {:>9} {:>10} {:>6} {:>5} | {:>11} {:>9} {:>10} {:>6} {:>5}",
            "approach",
            "time",
            "paper",
            "t_f",
            "paper",
            "evals",
            "time",
            "paper",
            "t_f",
            "paper",
            "evals"
        );
        let _ = writeln!(o, "{}", "-".repeat(40 + 3 + 45 + 3 + 45));
        for approach in Approach::ALL {
            let _ = write!(o, "{:<40}", approach.title());
            for degrees in DEGREES {
                let paper = approach.paper(degrees);
                let (pt, ptf) = match paper {
                    Some(p) => (format!("{} s", p.time_s), format!("{:.2}", p.tf_s)),
                    None => ("-".into(), "-".into()),
                };
                let c = self
                    .cells
                    .iter()
                    .find(|c| c.approach == approach && c.degrees == degrees);
                match c.map(|c| &c.outcome) {
                    Some(Ok(d)) => {
                        let ev = if d.evaluations_per_run > 0.0 {
                            format!("{:.1}", d.evaluations_per_run)
                        } else {
                            "-".into()
                        };
                        let _ = write!(
                            o,
                            " | {:>11} {:>9} {:>8.4} s {:>6} {:>5}",
                            fmt_time(d.time_s),
                            pt,
                            d.tf_s,
                            ptf,
                            ev
                        );
                    }
                    _ => {
                        let _ = write!(
                            o,
                            " | {:>11} {:>9} {:>10} {:>6} {:>5}",
                            "failed", pt, "-", ptf, ""
                        );
                    }
                }
            }
            let _ = writeln!(o);
        }
        for c in &self.cells {
            if let Err(e) = &c.outcome {
                let _ = writeln!(o, "  {}: {e}", bench_id(c.approach, c.degrees));
            }
        }
        let _ = writeln!(o);
        let _ = writeln!(o, "Where the time goes (ours): per run, and per constraint evaluation of the outer solver:");
        for approach in Approach::ALL {
            let _ = write!(o, "  {:<22}", approach.id());
            for degrees in DEGREES {
                match self.cell(approach, degrees) {
                    Some(d) => {
                        let per_run = d.time_s / runs.max(1) as f64;
                        let per_eval = if d.evaluations_per_run > 0.0 {
                            format!("{:>10}/eval", fmt_time(per_run / d.evaluations_per_run))
                        } else {
                            format!("{:>15}", "search internal")
                        };
                        let _ = write!(
                            o,
                            "  {}: {:>10}/run {}",
                            degrees.name(),
                            fmt_time(per_run),
                            per_eval
                        );
                    }
                    None => {
                        let _ = write!(o, "  {}: {:>30}", degrees.name(), "n/a");
                    }
                }
            }
            let _ = writeln!(o);
        }
        let _ = writeln!(o);
        let _ = writeln!(o, "Speed-up ratios (time / time), ours (paper's):");
        for (num, den) in RATIOS {
            let _ = write!(o, "  {:<42}", format!("{} / {}", num.id(), den.id()));
            for degrees in DEGREES {
                let ours = self
                    .ratio(num, den, degrees)
                    .map_or("n/a".to_string(), |r| format!("{r:.1}"));
                let paper =
                    paper_ratio(num, den, degrees).map_or("-".to_string(), |r| format!("{r:.1}"));
                let _ = write!(o, "  {}: {:>8} ({:>5})", degrees.name(), ours, paper);
            }
            let _ = writeln!(o);
        }
        let _ = writeln!(o);
        let (lo, hi) = GUESS_INTERVAL;
        let _ = writeln!(
            o,
            "Setup: mission (20, 30, 4), rho = 0.1, all four rotors' bounds. Each run plans from scratch.\n\
             Initial guesses uniform in [{lo}, {hi}] x the cell's optimum (ChaCha8, seed {}); the generated\n\
             planner takes no initial guess. Sampled rows: uniform grid of {} s (the paper's simulation step)\n\
             plus t_f. Rows 1, 2, 4 share one outer solver: bracketing by factor {BRACKET_FACTOR} from the guess,\n\
             then Illinois regula falsi on the largest violation to {REL_TOL:e} relative; evals = constraint\n\
             evaluations per run. The paper's 5/9 model (6) t_f of 6.67 s leaves rotor 2's upper bound out\n\
             (all four rotors: 6.9622 s). Measured {:.2} s per cell, all cells in turn, at least {MIN_BATCHES} batches each.",
            self.config.seed,
            self.config.grid_step,
            self.budget_s
        );
        if self.config.grid_step != PAPER_STEP {
            let _ = writeln!(
                o,
                "Note: grid step {} s differs from the paper's {PAPER_STEP} s.",
                self.config.grid_step
            );
        }
        o
    }

    /// The table for machines: cells keyed by bench id, times and `t_f` in seconds.
    pub fn json(&self) -> Value {
        let mut cells = Map::new();
        for c in &self.cells {
            let paper = c.approach.paper(c.degrees);
            let mut v = match &c.outcome {
                Ok(d) => json!({
                    "time_s": d.time_s,
                    "min_time_s": d.min_time_s,
                    "batches": d.batches,
                    "tf_s": d.tf_s,
                    "tf_spread_s": d.tf_spread_s,
                    "evaluations_per_run": d.evaluations_per_run,
                    "time_per_run_s": d.time_s / self.config.runs.max(1) as f64,
                    "time_per_evaluation_s": (d.evaluations_per_run > 0.0)
                        .then(|| d.time_s / self.config.runs.max(1) as f64 / d.evaluations_per_run),
                }),
                Err(e) => json!({ "error": e }),
            };
            v["paper_time_s"] = json!(paper.map(|p| p.time_s));
            v["paper_tf_s"] = json!(paper.map(|p| p.tf_s));
            cells.insert(bench_id(c.approach, c.degrees), v);
        }
        let mut ratios = Map::new();
        for (num, den) in RATIOS {
            let mut per = Map::new();
            for degrees in DEGREES {
                per.insert(
                    degrees_id(degrees).to_string(),
                    json!({
                        "ours": self.ratio(num, den, degrees),
                        "paper": paper_ratio(num, den, degrees),
                    }),
                );
            }
            ratios.insert(format!("{}/{}", num.id(), den.id()), Value::Object(per));
        }
        json!({
            "machine": self.machine,
            "runs": self.config.runs,
            "seed": self.config.seed,
            "grid_step_s": self.config.grid_step,
            "guess_interval": [GUESS_INTERVAL.0, GUESS_INTERVAL.1],
            "budget_per_cell_s": self.budget_s,
            "cells": Value::Object(cells),
            "ratios": Value::Object(ratios),
        })
    }
}
