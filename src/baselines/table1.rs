//! The experiment of the paper's §VI, Table I: the computing time of 100 runs of each
//! planning approach on the same minimal-time problem (29) (rest to rest from the origin
//! to (x, y, z) = (20, 30, 4), yaw 0, rho = 0.1), for degrees 3/7 and 5/9.
//!
//! Each run plans the mission from scratch, as a user would call the planner: input
//! checks, the boundary-value basis, the `t_f` search. The sampled and numeric-roots
//! approaches start from a random initial guess drawn uniformly in
//! [`GUESS_INTERVAL`] times the cell's own optimum (ChaCha8, seeded), the paper's "random
//! initial guesses in an interval around the optimal solution"; the generated planner
//! ([`planner::plan_min_time`]) takes no initial guess, so its runs repeat the same call.
//! A cell's time is that of its batch of 100 runs; [`time_interleaved`] takes the median of
//! repeated batches (of all cells in turn), as criterion does in `benches/table_i.rs` with
//! the same [`Batch::run`].

use std::hint::black_box;
use std::time::{Duration, Instant};

use planner::{Degrees, Mission, PlanError};
use rand::{Rng, SeedableRng};
use rand_chacha::ChaCha8Rng;

use super::approaches::{Baseline, Model5Sampled, Model6NumericRoots, Model6Sampled};
use super::grid::PAPER_STEP;

/// Runs per cell (the paper's 10^2).
pub const RUNS: usize = 100;
/// Initial guesses are drawn uniformly in this interval times the cell's optimum.
pub const GUESS_INTERVAL: (f64, f64) = (0.5, 1.5);
/// Default seed of the initial guesses.
pub const SEED: u64 = 2012;
/// The initial guess from which a cell's own optimum is found before the runs (s).
pub const REFERENCE_GUESS: f64 = 1.0;

/// The degree pairs of Table I, in its column order.
pub const DEGREES: [Degrees; 2] = [Degrees::D3_7, Degrees::D5_9];

/// A row of Table I (and one beyond it).
#[derive(Clone, Copy, Debug, PartialEq, Eq, Hash)]
pub enum Approach {
    /// Model (5) without algebraic constraints: (19)-(21) checked on a grid.
    Model5Sampled,
    /// Model (6) without algebraic constraints: (28) checked on a grid.
    Model6Sampled,
    /// Model (6) with algebraic constraints: the generated planner, as shipped.
    Model6Algebraic,
    /// Model (6), extrema from companion-matrix eigenvalues (not in the paper).
    Model6NumericRoots,
    /// Model (5) with exact extrema: the generated planner under the small-angle model (the
    /// row the paper could not have).
    Model5Algebraic,
}

/// One cell of the paper's Table I.
#[derive(Clone, Copy, Debug, PartialEq)]
pub struct PaperCell {
    /// Computing time of 100 runs, s (MATLAB fmincon, Pentium M 1.6 GHz).
    pub time_s: f64,
    /// The `t_f` it reports, s.
    pub tf_s: f64,
}

impl Approach {
    /// The rows in table order.
    pub const ALL: [Approach; 5] = [
        Approach::Model5Sampled,
        Approach::Model6Sampled,
        Approach::Model6Algebraic,
        Approach::Model6NumericRoots,
        Approach::Model5Algebraic,
    ];

    /// The id used by the bench and the JSON output.
    pub fn id(self) -> &'static str {
        match self {
            Approach::Model5Sampled => "model5-sampled",
            Approach::Model6Sampled => "model6-sampled",
            Approach::Model6Algebraic => "model6-algebraic",
            Approach::Model6NumericRoots => "model6-numeric-roots",
            Approach::Model5Algebraic => "model5-algebraic",
        }
    }

    /// The row title, as in the paper.
    pub fn title(self) -> &'static str {
        match self {
            Approach::Model5Sampled => "Model (5) (no algebraic constraints)",
            Approach::Model6Sampled => "Model (6) (no algebraic constraints)",
            Approach::Model6Algebraic => "Model (6) (with algebraic constraints)",
            Approach::Model6NumericRoots => "Model (6) (numeric roots; not in paper)",
            Approach::Model5Algebraic => "Model (5) (exact extrema; not in paper)",
        }
    }

    /// The paper's figures for this cell, if the paper has the row.
    pub fn paper(self, degrees: Degrees) -> Option<PaperCell> {
        let (time_s, tf_s) = match (self, degrees) {
            (Approach::Model5Sampled, Degrees::D3_7) => (23.67, 7.44),
            (Approach::Model5Sampled, Degrees::D5_9) => (60.44, 6.88),
            (Approach::Model6Sampled, Degrees::D3_7) => (3.21, 7.52),
            (Approach::Model6Sampled, Degrees::D5_9) => (5.71, 6.67),
            (Approach::Model6Algebraic, Degrees::D3_7) => (0.0372, 7.52),
            (Approach::Model6Algebraic, Degrees::D5_9) => (0.244, 6.67),
            (Approach::Model6NumericRoots, _) | (Approach::Model5Algebraic, _) => return None,
        };
        Some(PaperCell { time_s, tf_s })
    }
}

/// `"3-7"` or `"5-9"`, as in the bench ids.
pub fn degrees_id(degrees: Degrees) -> &'static str {
    match degrees {
        Degrees::D3_7 => "3-7",
        Degrees::D5_9 => "5-9",
    }
}

/// The criterion id of a cell: `table_i/{approach}/{degrees}`.
pub fn bench_id(approach: Approach, degrees: Degrees) -> String {
    format!("table_i/{}/{}", approach.id(), degrees_id(degrees))
}

/// How the experiment is set up.
#[derive(Clone, Copy, Debug, PartialEq)]
pub struct Config {
    /// Runs per batch.
    pub runs: usize,
    /// Seed of the initial guesses.
    pub seed: u64,
    /// Grid step of the sampled approaches, s.
    pub grid_step: f64,
}

impl Default for Config {
    fn default() -> Self {
        Config {
            runs: RUNS,
            seed: SEED,
            grid_step: PAPER_STEP,
        }
    }
}

/// What one run found.
#[derive(Clone, Copy, Debug, PartialEq)]
pub struct Run {
    /// The minimal `t_f`, s.
    pub tf: f64,
    /// Constraint evaluations of the outer solver (0 for the generated planner, whose
    /// search is internal).
    pub evaluations: u32,
}

/// The runs of one cell, ready to be timed.
#[derive(Clone, Debug, PartialEq)]
pub struct Batch {
    /// The row.
    pub approach: Approach,
    /// The Table I mission for the cell's degrees.
    pub mission: Mission,
    /// Grid step of the sampled approaches, s.
    pub grid_step: f64,
    /// The cell's own optimum, found once from [`REFERENCE_GUESS`] (untimed).
    pub optimum: f64,
    /// One initial guess per run (unused by the generated planner).
    pub guesses: Vec<f64>,
}

impl Batch {
    /// The cell `(approach, degrees)`: its optimum, then `config.runs` seeded guesses.
    pub fn new(approach: Approach, degrees: Degrees, config: &Config) -> Result<Self, PlanError> {
        let mission = Mission::table_i(degrees);
        let mut b = Batch {
            approach,
            mission,
            grid_step: config.grid_step,
            optimum: 0.0,
            guesses: Vec::new(),
        };
        b.optimum = b.solve(REFERENCE_GUESS)?.tf;
        let mut rng = ChaCha8Rng::seed_from_u64(config.seed);
        let (lo, hi) = GUESS_INTERVAL;
        b.guesses = (0..config.runs)
            .map(|_| (rng.gen_range(lo..hi) * b.optimum).min(mission.horizon))
            .collect();
        Ok(b)
    }

    /// One run from `guess`: the planner built from the mission, then solved.
    #[inline]
    pub fn solve(&self, guess: f64) -> Result<Run, PlanError> {
        let m = black_box(&self.mission);
        let from = |s: super::Solution| Run {
            tf: s.tf,
            evaluations: s.evaluations,
        };
        match self.approach {
            Approach::Model5Sampled => Model5Sampled::new(m, self.grid_step)?
                .solve(guess)
                .map(from),
            Approach::Model6Sampled => Model6Sampled::new(m, self.grid_step)?
                .solve(guess)
                .map(from),
            Approach::Model6NumericRoots => Model6NumericRoots::new(m)?.solve(guess).map(from),
            Approach::Model6Algebraic => planner::plan_min_time(m).map(|p| Run {
                tf: p.tf,
                evaluations: 0,
            }),
            Approach::Model5Algebraic => planner::plan_min_time(&planner::Mission {
                model: planner::Model::SmallAngle,
                ..*m
            })
            .map(|p| Run {
                tf: p.tf,
                evaluations: 0,
            }),
        }
    }

    /// All runs, as timed: returns the sum of their `t_f` (so that none is optimised away).
    pub fn run(&self) -> Result<f64, PlanError> {
        let mut sum = 0.0;
        for &g in &self.guesses {
            sum += self.solve(black_box(g))?.tf;
        }
        Ok(sum)
    }

    /// All runs, with what they found (untimed).
    pub fn runs(&self) -> Result<Vec<Run>, PlanError> {
        self.guesses.iter().map(|&g| self.solve(g)).collect()
    }
}

/// The median time of repeated batches.
#[derive(Clone, Copy, Debug, PartialEq)]
pub struct Timing {
    /// Median over the batches, s.
    pub median_s: f64,
    /// Fastest batch, s.
    pub min_s: f64,
    /// Number of batches timed.
    pub batches: usize,
}

/// Each cell runs batches for at least this long per round of [`time_interleaved`].
pub const SLICE: Duration = Duration::from_millis(20);

/// Times `batch.run()` after one warm-up batch: at least `min_batches` batches and at
/// least `budget` in all.
pub fn time_batch(
    batch: &Batch,
    budget: Duration,
    min_batches: usize,
) -> Result<Timing, PlanError> {
    time_interleaved(core::slice::from_ref(batch), budget, min_batches)
        .pop()
        .unwrap_or(Err(PlanError::NotConverged { tf: 0.0 }))
}

/// Times several cells together, so that a change of load on a shared machine affects
/// them alike (their ratios are measured in one run): after one warm-up batch each, rounds
/// in which every cell runs batches for at least [`SLICE`] (at least one batch), until
/// every cell has `min_batches` batches and the rounds have taken `budget` per cell.
/// Each cell's median is over its own batches.
pub fn time_interleaved(
    batches: &[Batch],
    budget: Duration,
    min_batches: usize,
) -> Vec<Result<Timing, PlanError>> {
    let mut times: Vec<Result<Vec<f64>, PlanError>> = batches
        .iter()
        .map(|b| b.run().map(|_| Vec::new()))
        .collect();
    let total = budget.saturating_mul(batches.len().max(1) as u32);
    let start = Instant::now();
    loop {
        let mut live = false;
        for (b, t) in batches.iter().zip(times.iter_mut()) {
            let Ok(list) = t else { continue };
            live = true;
            let slice = Instant::now();
            loop {
                let t0 = Instant::now();
                match b.run() {
                    Ok(v) => {
                        black_box(v);
                        list.push(t0.elapsed().as_secs_f64());
                    }
                    Err(e) => {
                        *t = Err(e);
                        break;
                    }
                }
                if slice.elapsed() >= SLICE || list.len() >= 1_000_000 {
                    break;
                }
            }
        }
        let enough = times
            .iter()
            .all(|t| t.as_ref().map_or(true, |l| l.len() >= min_batches.max(1)));
        if !live || (enough && start.elapsed() >= total) {
            break;
        }
    }
    times
        .into_iter()
        .map(|t| {
            let mut t = t?;
            t.sort_by(f64::total_cmp);
            let n = t.len();
            let median_s = if n % 2 == 1 {
                t[n / 2]
            } else {
                0.5 * (t[n / 2 - 1] + t[n / 2])
            };
            Ok(Timing {
                median_s,
                min_s: t[0],
                batches: n,
            })
        })
        .collect()
}
