//! Multi-leg missions (the paper's §V-A flies through waypoints): a route from the
//! mission's start through full flat states to its goal, planned leg by leg into a
//! caller-provided slice.
//!
//! Each leg is an ordinary [`Mission`] between consecutive states, so the piecewise
//! trajectory is continuous in every derivative the degrees impose at the ends (17)/(18):
//! x, y up to `k_xy`, z, yaw up to `k_z`. A free leg gets the mission's objective under its
//! limits ([`crate::plan()`]); a leg with a `duration` is evaluated there
//! ([`crate::evaluate_at`]) and its bounds are checked.
//!
//! ```
//! use planner::{plan_route, FixedLegs, FlatState, Leg, Mission, Route, Waypoint};
//!
//! let mission = Mission::rest_to_rest(FlatState::at_rest(0.0, 0.0, 0.0, 0.0));
//! let waypoints = [
//!     Waypoint::free(FlatState::at_rest(5.0, 5.0, 5.0, 0.0)),
//!     Waypoint { state: FlatState::at_rest(10.0, 0.0, 5.0, 0.0), duration: Some(8.0) },
//! ];
//! let route = Route { mission: &mission, waypoints: &waypoints, goal_duration: None };
//! let mut legs = [Leg::EMPTY; 3];
//! let n = plan_route(&route, FixedLegs::Enforce, &mut legs).unwrap();
//! assert_eq!(n, 3);
//! assert_eq!(legs[1].plan.tf, 8.0);
//! assert_eq!(legs[2].t0, legs[0].plan.tf + 8.0);
//! ```

use core::fmt;

use crate::trajectory::{Sample, SampleTimes};
use crate::{
    evaluate_at, plan, AngleConstraints, AngleExtrema, Binding, Constraint, FlatState, Mission,
    Model, Plan, PlanError, RotorExtrema, Side, TauPoly, Violation, MAX_COEFFS,
};

/// A fixed leg may exceed a bound by this much (normalised thrust, or rad) before it counts
/// as violated: rounding of the exact extrema.
pub const BOUND_TOLERANCE: f64 = 1e-12;

/// An intermediate state of a route and, optionally, the fixed duration of the leg that
/// ends there.
#[derive(Clone, Copy, Debug, PartialEq, Default)]
pub struct Waypoint {
    /// The full flat state (value, then derivatives) the route passes through.
    pub state: FlatState,
    /// The leg's duration, s; `None`: optimised for the mission's objective.
    pub duration: Option<f64>,
}

impl Waypoint {
    /// A waypoint whose leg is optimised.
    pub const fn free(state: FlatState) -> Self {
        Waypoint {
            state,
            duration: None,
        }
    }
}

/// `mission.start` -> `waypoints[0]` -> ... -> `mission.goal`.
#[derive(Clone, Copy, Debug)]
pub struct Route<'a> {
    /// The start, goal, vehicle, limits, objective and horizon of every leg.
    pub mission: &'a Mission,
    /// The states visited in order between start and goal.
    pub waypoints: &'a [Waypoint],
    /// The fixed duration of the last leg (to the goal), s; `None`: optimised.
    pub goal_duration: Option<f64>,
}

/// What to do with a fixed leg that violates a bound.
#[derive(Clone, Copy, Debug, PartialEq, Eq)]
pub enum FixedLegs {
    /// Refuse it ([`LegFailure::Violated`]): every leg keeps its bounds.
    Enforce,
    /// Keep it and report the violation in [`Leg::violation`] (for simulation studies).
    Report,
}

/// An end of a leg.
#[derive(Clone, Copy, Debug, PartialEq, Eq)]
pub enum Stop {
    /// The mission's start.
    Start,
    /// Waypoint `n`, 1-based.
    Waypoint(usize),
    /// The mission's goal.
    Goal,
}

impl fmt::Display for Stop {
    fn fmt(&self, f: &mut fmt::Formatter<'_>) -> fmt::Result {
        match self {
            Stop::Start => f.write_str("start"),
            Stop::Waypoint(n) => write!(f, "waypoint {n}"),
            Stop::Goal => f.write_str("goal"),
        }
    }
}

/// One planned leg: a segment of the piecewise trajectory.
#[derive(Clone, Copy, Debug, PartialEq)]
pub struct Leg {
    /// Start time of the leg, s from the route's start.
    pub t0: f64,
    /// The leg's plan, in its own time `t - t0` (its `tf` is the leg's duration).
    pub plan: Plan,
    /// Whether the duration was given (else optimised).
    pub fixed: bool,
    /// For a fixed leg, the most violated bound, if any (always `None` for a free leg).
    pub violation: Option<Violation>,
}

impl Leg {
    /// A placeholder to initialise the slice handed to [`plan_route`].
    pub const EMPTY: Leg = Leg {
        t0: 0.0,
        plan: EMPTY_PLAN,
        fixed: false,
        violation: None,
    };

    /// End time of the leg, s from the route's start.
    pub fn end(&self) -> f64 {
        self.t0 + self.plan.tf
    }
}

const EMPTY_POLY: TauPoly = TauPoly {
    c: [0.0; MAX_COEFFS],
    len: 0,
};
const EMPTY_EXTREMA: RotorExtrema = RotorExtrema {
    min: 0.0,
    t_min: 0.0,
    max: 0.0,
    t_max: 0.0,
};
const EMPTY_MISSION: Mission = Mission {
    degrees: crate::Degrees::D5_9,
    model: Model::Hover,
    objective: crate::Objective::Time,
    vehicle: crate::Vehicle {
        mass: 0.0,
        arm: 0.0,
        inertia: [0.0; 3],
        yaw_moment: 0.0,
        thrust_max: 0.0,
        gravity: 0.0,
    },
    start: FlatState::at_rest(0.0, 0.0, 0.0, 0.0),
    goal: FlatState::at_rest(0.0, 0.0, 0.0, 0.0),
    limits: crate::Limits {
        margin: 0.0,
        loss: [0.0; 4],
        pitch_max: None,
        roll_max: None,
        skip_upper: [false; 4],
    },
    horizon: 0.0,
};
const EMPTY_PLAN: Plan = Plan {
    mission: EMPTY_MISSION,
    tf: 0.0,
    z: EMPTY_POLY,
    x: EMPTY_POLY,
    y: EMPTY_POLY,
    yaw: EMPTY_POLY,
    extrema: [EMPTY_EXTREMA; 4],
    binding: Binding {
        constraint: Constraint::Thrust {
            rotor: 0,
            side: Side::Upper,
        },
        time: 0.0,
        value: 0.0,
        bound: 0.0,
    },
    energy: 0.0,
};

/// Why a leg has no plan.
#[derive(Clone, Copy, Debug, PartialEq)]
pub enum LegFailure {
    /// The planner's answer for the leg's mission.
    Plan(PlanError),
    /// The leg's fixed duration violates a bound ([`FixedLegs::Enforce`]).
    Violated {
        /// The duration given, s.
        duration: f64,
        /// The most violated bound (time in s from the leg's start).
        violation: Violation,
    },
}

/// Why a route has no plan. `Display` is one line naming the leg.
#[derive(Clone, Copy, Debug, PartialEq)]
pub enum RouteError {
    /// The output slice is shorter than the route.
    TooFewSlots {
        /// Legs of the route (`waypoints.len() + 1`).
        needed: usize,
        /// Slots given.
        given: usize,
    },
    /// Leg `leg` (1-based) from `from` to `to` has no plan.
    Leg {
        /// 1-based leg number.
        leg: usize,
        /// Where it starts.
        from: Stop,
        /// Where it ends.
        to: Stop,
        /// Why.
        failure: LegFailure,
    },
}

impl fmt::Display for LegFailure {
    fn fmt(&self, f: &mut fmt::Formatter<'_>) -> fmt::Result {
        match self {
            LegFailure::Plan(e) => write!(f, "{e}"),
            LegFailure::Violated {
                duration,
                violation: v,
            } => write!(
                f,
                "duration = {duration} s violates the {}: {} {} the bound {} at t = {} s into the leg (give a longer duration, or none to optimise it)",
                v.constraint,
                v.value,
                if v.value > v.bound { "above" } else { "below" },
                v.bound,
                v.time
            ),
        }
    }
}

impl fmt::Display for RouteError {
    fn fmt(&self, f: &mut fmt::Formatter<'_>) -> fmt::Result {
        match self {
            RouteError::TooFewSlots { needed, given } => write!(
                f,
                "the route has {needed} legs but the output holds {given}"
            ),
            RouteError::Leg {
                leg,
                from,
                to,
                failure,
            } => {
                write!(f, "leg {leg} ({from} -> {to}): ")?;
                match failure {
                    LegFailure::Plan(e) => leg_plan_error(f, e, *from, *to),
                    _ => write!(f, "{failure}"),
                }
            }
        }
    }
}

/// The field of a leg's boundary state as the mission file names it: the leg's `start.x` is
/// `waypoints[0].x` when the leg starts at waypoint 1.
struct StopField(&'static str, Stop, Stop);

impl fmt::Display for StopField {
    fn fmt(&self, f: &mut fmt::Formatter<'_>) -> fmt::Result {
        let StopField(field, from, to) = *self;
        let (stop, rest) = match field.split_once('.') {
            Some(("start", rest)) => (from, rest),
            Some(("goal", rest)) => (to, rest),
            _ => return f.write_str(field),
        };
        match stop {
            Stop::Start => write!(f, "start.{rest}"),
            Stop::Waypoint(n) => write!(f, "waypoints[{}].{rest}", n - 1),
            Stop::Goal => write!(f, "goal.{rest}"),
        }
    }
}

/// A leg's planner error, its boundary-state fields named as in the mission file.
fn leg_plan_error(f: &mut fmt::Formatter<'_>, e: &PlanError, from: Stop, to: Stop) -> fmt::Result {
    match *e {
        PlanError::InvalidInput {
            field,
            index,
            value,
            requirement,
        } => {
            write!(f, "invalid {}", StopField(field, from, to))?;
            if let Some(i) = index {
                write!(f, "[{i}]")?;
            }
            write!(f, " = {value}: must be {requirement}")
        }
        PlanError::TooManyDerivatives {
            field,
            order,
            max_order,
            degrees,
        } => write!(
            f,
            "{} gives derivative {order}, but degrees {} carry at most derivative {max_order} for it",
            StopField(field, from, to),
            degrees.name()
        ),
        _ => write!(f, "{e}"),
    }
}

#[cfg(feature = "std")]
extern crate std;

#[cfg(feature = "std")]
impl std::error::Error for RouteError {}

impl Route<'_> {
    /// Number of legs: `waypoints.len() + 1`.
    pub fn legs(&self) -> usize {
        self.waypoints.len() + 1
    }

    /// The ends of leg `i` (0-based).
    pub fn stops(&self, i: usize) -> (Stop, Stop) {
        let from = if i == 0 {
            Stop::Start
        } else {
            Stop::Waypoint(i)
        };
        let to = if i + 1 >= self.legs() {
            Stop::Goal
        } else {
            Stop::Waypoint(i + 1)
        };
        (from, to)
    }

    fn waypoint(&self, n: usize) -> Option<&Waypoint> {
        n.checked_sub(1).and_then(|k| self.waypoints.get(k))
    }

    fn state(&self, stop: Stop) -> Option<FlatState> {
        match stop {
            Stop::Start => Some(self.mission.start),
            Stop::Waypoint(n) => self.waypoint(n).map(|w| w.state),
            Stop::Goal => Some(self.mission.goal),
        }
    }

    /// Leg `i`'s (0-based) own mission and its fixed duration, if any; `None` past the
    /// last leg.
    pub fn leg(&self, i: usize) -> Option<(Mission, Option<f64>)> {
        if i >= self.legs() {
            return None;
        }
        let (from, to) = self.stops(i);
        let mission = Mission {
            start: self.state(from)?,
            goal: self.state(to)?,
            ..*self.mission
        };
        let duration = match to {
            Stop::Waypoint(n) => self.waypoint(n)?.duration,
            _ => self.goal_duration,
        };
        Some((mission, duration))
    }
}

/// Plan every leg of `route` into `out[..n]`, `n = route.legs()`; returns `n`.
pub fn plan_route(route: &Route, fixed: FixedLegs, out: &mut [Leg]) -> Result<usize, RouteError> {
    let n = route.legs();
    if out.len() < n {
        return Err(RouteError::TooFewSlots {
            needed: n,
            given: out.len(),
        });
    }
    let mut t0 = 0.0;
    for (i, slot) in out.iter_mut().enumerate().take(n) {
        let (from, to) = route.stops(i);
        let fail = |failure| RouteError::Leg {
            leg: i + 1,
            from,
            to,
            failure,
        };
        let Some((mission, duration)) = route.leg(i) else {
            break; // i < n = route.legs(): not reached
        };
        let leg = match duration {
            None => Leg {
                t0,
                plan: plan(&mission).map_err(|e| fail(LegFailure::Plan(e)))?,
                fixed: false,
                violation: None,
            },
            Some(d) => {
                let mut plan =
                    evaluate_at(&mission, d).map_err(|e| fail(LegFailure::Plan(rename_tf(e))))?;
                // evaluate_at works in s = 1 / t_f: keep the duration given to the last bit.
                plan.tf = d;
                if !finite(&plan) {
                    return Err(fail(LegFailure::Plan(PlanError::InvalidInput {
                        field: "duration",
                        index: None,
                        value: d,
                        requirement:
                            "long enough that the trajectory's coefficients in t are finite",
                    })));
                }
                let violation = worst_violation(&plan).map_err(|e| fail(LegFailure::Plan(e)))?;
                if let (Some(v), FixedLegs::Enforce) = (violation, fixed) {
                    return Err(fail(LegFailure::Violated {
                        duration: d,
                        violation: v,
                    }));
                }
                Leg {
                    t0,
                    plan,
                    fixed: true,
                    violation,
                }
            }
        };
        t0 = leg.end();
        *slot = leg;
    }
    Ok(n)
}

/// Whether the plan's coefficients in t and its energy are finite (a duration near 0
/// overflows them, and extrema computed from overflowed numbers mean nothing).
fn finite(plan: &Plan) -> bool {
    let p = plan.time_polys();
    [p.x, p.y, p.z, p.yaw]
        .iter()
        .all(|q| q.coefficients().iter().all(|c| c.is_finite()))
        && plan.energy.is_finite()
}

/// [`evaluate_at`] calls the duration `tf`; in a route it is the waypoint's `duration`.
fn rename_tf(e: PlanError) -> PlanError {
    match e {
        PlanError::InvalidInput {
            field: "tf",
            index,
            value,
            requirement,
        } => PlanError::InvalidInput {
            field: "duration",
            index,
            value,
            requirement,
        },
        e => e,
    }
}

/// The most violated bound of `plan` (thrusts (29)/(47), and pitch/roll (32) when bounded),
/// beyond [`BOUND_TOLERANCE`]; a NaN extremum counts as violated (`excess` infinite).
pub fn worst_violation(plan: &Plan) -> Result<Option<Violation>, PlanError> {
    let m = &plan.mission;
    let mut worst: Option<Violation> = None;
    let mut consider = |constraint, time, value: f64, bound: f64| {
        let excess = match constraint {
            Constraint::Thrust {
                side: Side::Upper, ..
            }
            | Constraint::Pitch { side: Side::Upper }
            | Constraint::Roll { side: Side::Upper } => value - bound,
            _ => bound - value,
        };
        // A NaN extremum (a duration so short that the thrusts overflow) violates.
        let excess = if excess.is_nan() {
            f64::INFINITY
        } else {
            excess
        };
        if excess > BOUND_TOLERANCE && !matches!(worst, Some(w) if w.excess >= excess) {
            worst = Some(Violation {
                constraint,
                time,
                value,
                bound,
                excess,
            });
        }
    };
    for (i, e) in plan.extrema.iter().enumerate() {
        let (lower, upper) = m.limits.thrust_bounds(i);
        let rotor = i as u8;
        let lo = Constraint::Thrust {
            rotor,
            side: Side::Lower,
        };
        consider(lo, e.t_min, e.min, lower);
        if !m.limits.skip_upper[i] {
            let up = Constraint::Thrust {
                rotor,
                side: Side::Upper,
            };
            consider(up, e.t_max, e.max, upper);
        }
    }
    if m.limits.pitch_max.is_some() || m.limits.roll_max.is_some() {
        let [pitch, roll] = AngleConstraints::new(m)?.extrema_at(plan.tf);
        type Angle = fn(Side) -> Constraint;
        let pairs: [(Option<f64>, AngleExtrema, Angle); 2] = [
            (m.limits.pitch_max, pitch, |side| Constraint::Pitch { side }),
            (m.limits.roll_max, roll, |side| Constraint::Roll { side }),
        ];
        for (bound, e, angle) in pairs {
            if let Some(b) = bound {
                consider(angle(Side::Upper), e.t_max, e.max, b);
                consider(angle(Side::Lower), e.t_min, e.min, -b);
            }
        }
    }
    Ok(worst)
}

/// Total duration of planned legs, s.
pub fn route_duration(legs: &[Leg]) -> f64 {
    legs.last().map_or(0.0, Leg::end)
}

/// The leg flown at route time `t`: the last leg starting at or before `t` (the first one
/// before the start).
pub fn leg_at(legs: &[Leg], t: f64) -> Option<&Leg> {
    let i = legs.partition_point(|l| l.t0 <= t);
    legs.get(i.saturating_sub(1))
}

/// The reference at route time `t` (clamped to the route), `None` without legs.
pub fn route_sample(legs: &[Leg], t: f64) -> Option<Sample> {
    leg_at(legs, t).map(|l| Sample::of(&l.plan, t - l.t0, t))
}

/// [`Sample`]s of a route at `t = 0, dt, 2 dt, ...` and always its end, across all legs.
#[derive(Clone, Debug)]
pub struct RouteSamples<'a> {
    legs: &'a [Leg],
    times: SampleTimes,
}

/// Samples of `legs` (as [`plan_route`] leaves them) with step `dt` (finite, > 0).
pub fn route_samples(legs: &[Leg], dt: f64) -> Result<RouteSamples<'_>, PlanError> {
    Ok(RouteSamples {
        legs,
        times: SampleTimes::new(route_duration(legs), dt)?,
    })
}

impl Iterator for RouteSamples<'_> {
    type Item = Sample;
    fn next(&mut self) -> Option<Sample> {
        let t = self.times.next()?;
        route_sample(self.legs, t)
    }
}
