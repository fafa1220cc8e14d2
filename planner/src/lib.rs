//! # planner: flatness-based minimal-time trajectory planning for a quadrotor
//!
//! The runtime half of quadplan: `#![no_std]`, no allocation, no panics on the planning
//! path. It plans the reference trajectories of Chamseddine et al., "Flatness-Based
//! Trajectory Planning/Replanning for a Quadrotor UAV" (IEEE TAES 48(4), 2012): each flat
//! output (z, x, y, yaw) is the polynomial of degree `2k+1` (17)/(18) that meets the given
//! boundary derivatives, and the planner chooses the duration `t_f` so that every normalised
//! rotor thrust (23) stays within `[rho, 1 - delta_i - rho]` (29)/(47) over the whole
//! trajectory.
//!
//! The constraint code (the thrust polynomials' coefficients as functions of the boundary
//! values, and their closed-form extrema) is generated at build time by `planner-gen` and
//! included from `OUT_DIR`.
//!
//! ```
//! use planner::{plan_min_time, Degrees, FlatState, Mission};
//!
//! let mission = Mission::table_i(Degrees::D3_7); // rest to rest, (0,0,0) -> (20,30,4)
//! let plan = plan_min_time(&mission).unwrap();
//! assert!((plan.tf - 7.5253).abs() < 1e-4);
//! let thrusts = plan.thrust(0.5 * plan.tf);
//! assert!(thrusts.iter().all(|&t| (0.1 - 1e-9..=0.9 + 1e-9).contains(&t)));
//! ```
#![no_std]
#![deny(missing_docs)]
#![forbid(unsafe_code)]

#[cfg(test)]
extern crate std;

mod angles;
mod build;
mod energy;
mod error;
mod feasible_set;
mod features;
mod generated;
mod kernel;
mod legs;
mod mission;
mod plan;
mod planning;
mod poly;
mod search;
#[cfg(feature = "small-angle")]
mod small_angle;
mod thrust;
mod thrust_bounds;
mod trajectory;
mod validate;
mod vehicle;
pub mod verify;

pub use angles::{AngleConstraints, AngleExtrema};
pub use energy::{unconstrained_energy_optimum, EnergyIndex, EnergyOptimum, Violation};
pub use error::{Constraint, End, PlanError, Side};
pub use legs::{
    leg_at, plan_route, route_duration, route_sample, route_samples, worst_violation, FixedLegs,
    Leg, LegFailure, Route, RouteError, RouteSamples, Stop, Waypoint, BOUND_TOLERANCE,
};
pub use mission::{
    Degrees, FlatSample, FlatState, Limits, Mission, Model, Objective, DEFAULT_HORIZON,
};
pub use plan::{Binding, Plan, RotorExtrema, TauPoly, MAX_COEFFS};
pub use planning::{evaluate_at, plan, plan_min_time, validate, ThrustConstraints};
pub use thrust::{nominal_inputs, nominal_thrusts, thrusts_from_inputs, SIGNS};
pub use trajectory::{Sample, SampleTimes, Samples, TimePoly, TimePolys};
pub use vehicle::Vehicle;

#[cfg(doctest)]
#[doc = include_str!("../../README.md")]
struct ReadmeDoctests;
