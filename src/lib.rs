//! quadplan: the command-line program, simulation, baselines and experiments around the
//! `planner` crate.

pub mod baselines;
pub mod cli;
pub mod energy_report;
pub mod mission_file;
mod plot;
pub mod report;
pub mod sim;
pub mod trajectory;
