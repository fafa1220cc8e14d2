//! The planning approaches of the paper's Table I (§VI) other than the generated planner,
//! written independently of the generated code, and the Table I experiment around them.
//!
//! The paper compares three ways of solving the same minimal-time problem (29): model (5)
//! with its constraints checked on a time grid, model (6) likewise, and model (6) with the
//! constraints replaced by their algebraic extrema (the generated planner,
//! [`planner::plan_min_time`]). [`approaches`] holds the first two and a fourth beyond the
//! paper, model (6) with the extrema from a general numeric root finder; [`table1`] runs
//! the paper's experiment (100 runs from random initial guesses) and prints the table.
//!
//! ```
//! use quadplan::baselines::{Baseline, Model6NumericRoots};
//! use planner::{Degrees, Mission};
//!
//! let exact = Model6NumericRoots::new(&Mission::table_i(Degrees::D3_7)).unwrap();
//! let s = exact.solve(9.0).unwrap();
//! assert!((s.tf - 7.5253).abs() < 1e-4);
//! ```

// Lane and rotor loops index several fixed arrays in step, on purpose.
#![allow(clippy::needless_range_loop)]

pub mod approaches;
pub mod bounds;
pub mod flat;
pub mod grid;
pub mod hermite;
pub mod model5;
pub mod model6;
pub mod roots;
pub mod solver;
pub mod table1;
pub mod table1_report;
pub mod validate;

pub use approaches::{Baseline, Extrema, Model5Sampled, Model6NumericRoots, Model6Sampled};
pub use grid::PAPER_STEP;
pub use solver::Solution;
