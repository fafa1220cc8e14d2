//! Why a mission has no plan, with the numbers that explain it.

use core::fmt;

use crate::Degrees;

/// The end of the trajectory a boundary check refers to.
#[derive(Clone, Copy, Debug, PartialEq, Eq)]
pub enum End {
    /// `t = t0 = 0`.
    Start,
    /// `t = t_f`.
    Goal,
}

/// Which side of an interval a value leaves.
#[derive(Clone, Copy, Debug, PartialEq, Eq)]
pub enum Side {
    /// Below the lower bound.
    Lower,
    /// Above the upper bound.
    Upper,
}

/// A constraint of (29)/(32)/(47).
#[derive(Clone, Copy, Debug, PartialEq, Eq)]
pub enum Constraint {
    /// Rotor `rotor` (0-based: 0 is rotor 1)'s normalised thrust, at its lower or upper bound.
    Thrust {
        /// 0-based rotor index.
        rotor: u8,
        /// Which bound.
        side: Side,
    },
    /// The nominal pitch `theta* = F2''/g` of (30).
    Pitch {
        /// Which bound (`-pitch_max` or `+pitch_max`).
        side: Side,
    },
    /// The nominal roll `phi* = -F3''/g` of (30).
    Roll {
        /// Which bound.
        side: Side,
    },
}

impl fmt::Display for Constraint {
    fn fmt(&self, f: &mut fmt::Formatter<'_>) -> fmt::Result {
        let side = |s: &Side| match s {
            Side::Lower => "lower",
            Side::Upper => "upper",
        };
        match self {
            Constraint::Thrust { rotor, side: s } => {
                write!(f, "rotor {} {} thrust bound", rotor + 1, side(s))
            }
            Constraint::Pitch { side: s } => write!(f, "{} pitch bound", side(s)),
            Constraint::Roll { side: s } => write!(f, "{} roll bound", side(s)),
        }
    }
}

/// Why [`crate::plan()`] found no plan.
///
/// Every variant carries the values that explain it; its `Display` is one line that names
/// the field, the value and the bound.
#[derive(Clone, Copy, Debug, PartialEq)]
#[non_exhaustive]
pub enum PlanError {
    /// A number of the mission is NaN, infinite, or outside its admissible range.
    InvalidInput {
        /// The field, as in mission files (`"vehicle.mass"`, `"start.x"`, `"limits.loss"` ...).
        field: &'static str,
        /// Index inside the field when it is an array.
        index: Option<u8>,
        /// The offending value.
        value: f64,
        /// What it must be, for the message (`"finite and > 0"`, `"in [0, 0.5)"` ...).
        requirement: &'static str,
    },
    /// A boundary state gives a derivative the chosen degree cannot impose.
    TooManyDerivatives {
        /// `"start.x"`, `"goal.z"` ...
        field: &'static str,
        /// The order of the derivative given (nonzero).
        order: u8,
        /// The highest order the degree can carry for that output.
        max_order: u8,
        /// The degrees of the mission.
        degrees: Degrees,
    },
    /// Rotor `rotor` cannot hold hover with its loss: the hover thrust `m g / (4 T_max)` is
    /// outside `[rho, 1 - delta_i - rho]` (46)/(47).
    HoverImpossible {
        /// 0-based rotor index.
        rotor: u8,
        /// `m g / (4 T_max)`.
        hover_thrust: f64,
        /// The rotor's loss `delta_i`.
        loss: f64,
        /// The margin `rho`.
        margin: f64,
        /// `1 - m g / (4 T_max) - rho`: the largest loss hover allows with this margin.
        max_loss: f64,
    },
    /// The thrust at the start or the goal is already outside a rotor's bounds. Under the
    /// hover model it does not depend on `t_f`, so no `t_f` can help.
    BoundaryViolation {
        /// Which end.
        end: End,
        /// 0-based rotor index.
        rotor: u8,
        /// The thrust there.
        thrust: f64,
        /// The rotor's lower bound `rho`.
        lower: f64,
        /// The rotor's upper bound `1 - delta_i - rho`.
        upper: f64,
    },
    /// The pitch or roll at the start or goal is already outside its bound.
    BoundaryAngleViolation {
        /// Which end.
        end: End,
        /// The constraint.
        constraint: Constraint,
        /// The angle there, rad.
        angle: f64,
        /// The bound, rad.
        bound: f64,
    },
    /// No `t_f` in `(0, horizon]` keeps every bound.
    NoFeasibleTime {
        /// The horizon searched, s.
        horizon: f64,
        /// A constraint violated at the horizon.
        constraint: Constraint,
        /// By how much it is violated there.
        violation: f64,
    },
    /// Start and goal are the same state at rest: every `t_f > 0` is feasible and the
    /// infimum 0 is not attained.
    NoMotion,
    /// The collective thrust `F1'' + g` reaches zero on the trajectory, where model (5)
    /// is singular (small-angle model only).
    CollectiveThrustNotPositive {
        /// The `t_f` at which it happened, s.
        tf: f64,
        /// The smallest `F1'' + g` there.
        value: f64,
    },
    /// The mission asks for something this version does not plan yet.
    Unsupported {
        /// What, for the message (`"the energy objective"` ...).
        feature: &'static str,
    },
    /// The mission asks for a part of the planner that this build leaves out: one of the
    /// Cargo features of `planner` (all on by default) is turned off.
    FeatureDisabled {
        /// The Cargo feature: `"angles"`, `"energy"` or `"small-angle"`.
        feature: &'static str,
        /// The mission field that asks for it (`"objective"`, `"model"`, `"limits.pitch_max"`,
        /// `"limits.roll_max"`).
        field: &'static str,
        /// What the feature plans, for the message (`"the energy objectives (39)-(40)"` ...).
        what: &'static str,
    },
    /// The search for `t_f` did not settle within its fixed iteration budget.
    NotConverged {
        /// The last candidate `t_f`, s.
        tf: f64,
    },
}

/// A number for a message: plain decimal where that is short, else scientific (`1e-200`, not
/// two hundred digits), and `0` for `-0`.
pub(crate) struct Num(pub f64);

impl fmt::Display for Num {
    fn fmt(&self, f: &mut fmt::Formatter<'_>) -> fmt::Result {
        let v = if self.0 == 0.0 { 0.0 } else { self.0 };
        let a = libm::fabs(v);
        if v == 0.0 || !v.is_finite() || (1e-4..1e16).contains(&a) {
            write!(f, "{v}")
        } else {
            write!(f, "{v:e}")
        }
    }
}

impl fmt::Display for PlanError {
    fn fmt(&self, f: &mut fmt::Formatter<'_>) -> fmt::Result {
        match *self {
            PlanError::InvalidInput {
                field,
                index,
                value,
                requirement,
            } => {
                write!(f, "invalid {field}")?;
                if let Some(i) = index {
                    write!(f, "[{i}]")?;
                }
                write!(f, " = {}: must be {requirement}", Num(value))
            }
            PlanError::TooManyDerivatives {
                field,
                order,
                max_order,
                degrees,
            } => write!(
                f,
                "{field} gives derivative {order}, but degrees {} carry at most derivative {max_order} for it",
                degrees.name()
            ),
            PlanError::HoverImpossible {
                rotor,
                hover_thrust,
                loss,
                margin,
                max_loss,
            } => write!(
                f,
                "hover impossible: rotor {} with loss {} and margin {} cannot give the hover thrust {hover_thrust:.6} (largest loss with this margin: {max_loss:.6}, (46))",
                rotor + 1,
                Num(loss),
                Num(margin)
            ),
            PlanError::BoundaryViolation {
                end,
                rotor,
                thrust,
                lower,
                upper,
            } => write!(
                f,
                "the {} state already violates rotor {}'s bounds: thrust {thrust:.6} outside [{}, {}]",
                match end {
                    End::Start => "start",
                    End::Goal => "goal",
                },
                rotor + 1,
                Num(lower),
                Num(upper)
            ),
            PlanError::BoundaryAngleViolation {
                end,
                constraint,
                angle,
                bound,
            } => write!(
                f,
                "the {} state already violates the {constraint}: angle {angle:.6} rad beyond {} rad",
                match end {
                    End::Start => "start",
                    End::Goal => "goal",
                },
                Num(bound)
            ),
            PlanError::NoFeasibleTime {
                horizon,
                constraint,
                violation,
            } if violation <= 0.0 => write!(
                f,
                "no feasible t_f up to the horizon {} s: at the horizon the {constraint} is kept by only {:.3e}, inside the margin a plan keeps above the rounding of its extrema",
                Num(horizon),
                -violation
            ),
            PlanError::NoFeasibleTime {
                horizon,
                constraint,
                violation,
            } => write!(
                f,
                "no feasible t_f up to the horizon {} s: at the horizon the {constraint} is still violated by {violation:.3e}",
                Num(horizon)
            ),
            PlanError::NoMotion => write!(
                f,
                "start and goal are the same state at rest: there is nothing to plan (every t_f > 0 is feasible)"
            ),
            PlanError::CollectiveThrustNotPositive { tf, value } => write!(
                f,
                "model (5) is singular: F1'' + g reaches {value:.6} <= 0 at t_f = {} s",
                Num(tf)
            ),
            PlanError::Unsupported { feature } => {
                write!(f, "{feature} is not implemented yet")
            }
            PlanError::FeatureDisabled {
                feature,
                field,
                what,
            } => write!(
                f,
                "{field} asks for {what}, which this build of the planner leaves out: enable the Cargo feature `{feature}` of the crate `planner` (on by default)"
            ),
            PlanError::NotConverged { tf } => write!(
                f,
                "the t_f search did not settle within its iteration budget (last candidate {} s)",
                Num(tf)
            ),
        }
    }
}

#[cfg(feature = "std")]
extern crate std;

#[cfg(feature = "std")]
impl std::error::Error for PlanError {}
