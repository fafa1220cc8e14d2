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
pub use mission::{Degrees, FlatState, Limits, Mission, Model, Objective, DEFAULT_HORIZON};
pub use plan::{Binding, FlatSample, Plan, RotorExtrema, TauPoly, MAX_COEFFS};
pub use thrust::{nominal_inputs, nominal_thrusts, thrusts_from_inputs, SIGNS};
pub use trajectory::{Sample, SampleTimes, Samples, TimePoly, TimePolys};
pub use vehicle::Vehicle;

/// Plan `mission` for its objective: the global minimum over the feasible `t_f` of the
/// time (29)/(32), the energy index (39), or `alpha t_f + (1 - alpha) J` (40) (see the
/// module `energy` for the method). `energy` in the result is the exact `J` at its `t_f`.
pub fn plan(mission: &Mission) -> Result<Plan, PlanError> {
    match mission.objective {
        Objective::Time => plan_min_time(mission),
        Objective::Energy => plan_weighted(mission, 0.0),
        Objective::Weighted(alpha) => plan_weighted(mission, alpha),
    }
}

fn plan_weighted(mission: &Mission, alpha: f64) -> Result<Plan, PlanError> {
    validate::mission(mission)?;
    features::check(mission)?;
    // A constant: without the feature `energy` the objectives are left out of the image.
    if !features::ENERGY {
        return Err(features::energy_disabled());
    }
    hover_model_only(
        mission,
        "the energy objectives (39)-(40) under the small-angle model (5)",
    )?;
    match mission.degrees {
        Degrees::D5_9 => energy::plan::<generated::D59, 6, 8>(mission, alpha),
        Degrees::D3_7 => energy::plan::<generated::D37, 4, 6>(mission, alpha),
    }
}

/// The smallest `t_f` in `(0, horizon]` for which every rotor's thrust stays within its
/// bounds for all `t` in `[0, t_f]` ((29) with the fault bounds of (47)), and, when
/// `limits.pitch_max` / `limits.roll_max` are set, `|theta*| <= pitch_max` and
/// `|phi*| <= roll_max` (30)-(32) as well (`binding` then may be an angle).
///
/// The minimum is global over `(0, horizon]`: see the module `search` for the certified
/// sweep that finds it, and its residual risk. `t_f` is found to about 1e-12 relative.
pub fn plan_min_time(mission: &Mission) -> Result<Plan, PlanError> {
    validate::mission(mission)?;
    features::check(mission)?;
    #[cfg(feature = "small-angle")]
    if mission.model == Model::SmallAngle {
        if mission.limits.pitch_max.is_some() || mission.limits.roll_max.is_some() {
            return Err(PlanError::Unsupported {
                feature: "the pitch and roll bounds (32) under the small-angle model (5)",
            });
        }
        return apart(small_angle::min_time, mission);
    }
    match mission.degrees {
        Degrees::D5_9 => apart(feasible_set::min_time::<generated::D59, 6, 8>, mission),
        Degrees::D3_7 => apart(feasible_set::min_time::<generated::D37, 4, 6>, mission),
    }
}

/// `plan(mission)` in a frame of its own (never inlined): each model and degree pair's search
/// keeps its state on the stack only while it runs, so a plan's stack is the deepest of them
/// rather than their sum (measured by `firmware/run.sh`).
#[inline(never)]
fn apart(
    plan: fn(&Mission) -> Result<Plan, PlanError>,
    mission: &Mission,
) -> Result<Plan, PlanError> {
    plan(mission)
}

/// The plan for `mission` at the given duration `tf`, without optimising: its thrust
/// extrema, binding (closest) constraint among thrusts and bounded angles, and energy. Input checks as for [`plan`]; the
/// bounds themselves are not enforced (a plan that violates them is returned as it is).
pub fn evaluate_at(mission: &Mission, tf: f64) -> Result<Plan, PlanError> {
    validate::mission(mission)?;
    if !(tf.is_finite() && tf > 0.0) {
        return Err(PlanError::InvalidInput {
            field: "tf",
            index: None,
            value: tf,
            requirement: "finite and > 0",
        });
    }
    features::check(mission)?;
    #[cfg(feature = "small-angle")]
    if mission.model == Model::SmallAngle {
        return small_angle::at(mission, 1.0 / tf);
    }
    match mission.degrees {
        Degrees::D5_9 => Ok(feasible_set::at::<generated::D59, 6, 8>(mission, 1.0 / tf)),
        Degrees::D3_7 => Ok(feasible_set::at::<generated::D37, 4, 6>(mission, 1.0 / tf)),
    }
}

/// The energy objectives and the angle bounds are planned under the hover model (6) only.
fn hover_model_only(mission: &Mission, what: &'static str) -> Result<(), PlanError> {
    if mission.model == Model::SmallAngle {
        return Err(PlanError::Unsupported { feature: what });
    }
    Ok(())
}

/// A mission's prepared thrust constraints (the part that depends on the mission alone),
/// for evaluating the exact thrust extrema at many candidate durations.
///
/// ```
/// use planner::{Degrees, Mission, ThrustConstraints};
/// let c = ThrustConstraints::new(&Mission::table_i(Degrees::D5_9)).unwrap();
/// let e = c.extrema_at(6.9622);
/// assert!((e[1].max - 0.9).abs() < 1e-4); // rotor 2 binds at its upper bound
/// ```
pub struct ThrustConstraints {
    inner: Prepared,
}

#[allow(clippy::large_enum_variant)]
enum Prepared {
    D59(thrust_bounds::Prepared<6>),
    D37(thrust_bounds::Prepared<4>),
    #[cfg(feature = "small-angle")]
    SmallAngle(small_angle::Prepared),
}

impl ThrustConstraints {
    /// Validate `mission` and prepare its constraints.
    pub fn new(mission: &Mission) -> Result<Self, PlanError> {
        validate::mission(mission)?;
        features::check(mission)?;
        #[cfg(feature = "small-angle")]
        if mission.model == Model::SmallAngle {
            let inner = Prepared::SmallAngle(small_angle::prepare(mission)?);
            return Ok(ThrustConstraints { inner });
        }
        let inner = match mission.degrees {
            Degrees::D5_9 => Prepared::D59(build::prepare::<generated::D59, 6>(mission)),
            Degrees::D3_7 => Prepared::D37(build::prepare::<generated::D37, 4>(mission)),
        };
        Ok(ThrustConstraints { inner })
    }

    /// Every rotor's exact thrust extrema over `[0, tf]` (times in s). Under the small-angle
    /// model (5), all NaN where the collective thrust `F1'' + g` is not positive.
    pub fn extrema_at(&self, tf: f64) -> [RotorExtrema; 4] {
        let s = 1.0 / tf;
        let e = match &self.inner {
            Prepared::D59(p) => thrust_bounds::all_extrema::<generated::D59, 6>(p, s),
            Prepared::D37(p) => thrust_bounds::all_extrema::<generated::D37, 4>(p, s),
            #[cfg(feature = "small-angle")]
            Prepared::SmallAngle(p) => small_angle::extrema_at(p, s),
        };
        build::rotor_extrema(&e, tf)
    }
}

#[cfg(doctest)]
#[doc = include_str!("../../README.md")]
struct ReadmeDoctests;
