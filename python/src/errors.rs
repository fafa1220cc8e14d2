//! The exceptions `quadplan.Error`, `InputError(Error, ValueError)` and
//! `NoPlanError(Error, RuntimeError)`, and [`Failure`]: a mission that failed, as plain Rust
//! data (it crosses the worker threads of `plan_many` without the GIL).

use planner::{End, LegFailure, PlanError, RouteError, Stop};
use pyo3::exceptions::{PyException, PyRuntimeError, PyValueError};
use pyo3::prelude::*;
use pyo3::sync::PyOnceLock;
use pyo3::types::{PyDict, PyTuple, PyType};
use quadplan::cli::{plan_error_exit_code, route_error, EXIT_BAD_INPUT};
use quadplan::mission_file::MissionFileError;

/// Which exception class a failure raises.
#[derive(Clone, Copy, Debug, PartialEq, Eq)]
pub enum Kind {
    /// `InputError`: a malformed mission or a value the planner refuses (CLI exit code 2).
    Input,
    /// `NoPlanError`: a well-formed mission without a plan (CLI exit code 1).
    NoPlan,
}

/// Why a mission has no plan: the message the CLI prints, and its parts as attributes.
#[derive(Clone, Debug, PartialEq)]
pub struct Failure {
    /// The exception class.
    pub kind: Kind,
    /// The one-line message (as `quadplan plan` prints it after `error: `).
    pub message: String,
    /// The mission field concerned (`"limits.margin"`, `"goal.x"` ...), if one is.
    pub field: Option<String>,
    /// The index inside `field` (a rotor number minus one, a derivative order), if any.
    pub index: Option<u8>,
    /// A stable code for the cause (`"invalid_input"`, `"hover_impossible"` ...).
    pub reason: &'static str,
    /// The offending value, if the message names one.
    pub value: Option<f64>,
    /// The leg (1-based) of a mission with waypoints, if the failure is one leg's.
    pub leg: Option<usize>,
}

impl Failure {
    /// An input failure without a planner error behind it (a bad argument, not a dict).
    pub fn input(field: Option<&str>, reason: &'static str, message: String) -> Self {
        Failure {
            kind: Kind::Input,
            message,
            field: field.map(str::to_string),
            index: None,
            reason,
            value: None,
            leg: None,
        }
    }

    /// The exception instance (not raised).
    pub fn to_object<'py>(&self, py: Python<'py>) -> PyResult<Bound<'py, PyAny>> {
        let class = match self.kind {
            Kind::Input => input_error(py),
            Kind::NoPlan => no_plan_error(py),
        };
        let e = class.call1((self.message.as_str(),))?;
        e.setattr("field", self.field.as_deref())?;
        e.setattr("index", self.index)?;
        e.setattr("reason", self.reason)?;
        e.setattr("value", self.value)?;
        e.setattr("leg", self.leg)?;
        Ok(e)
    }

    /// The exception, to raise.
    pub fn to_pyerr(&self, py: Python<'_>) -> PyErr {
        match self.to_object(py) {
            Ok(e) => PyErr::from_value(e),
            Err(e) => e,
        }
    }
}

impl From<PlanError> for Failure {
    fn from(e: PlanError) -> Self {
        let kind = if plan_error_exit_code(&e) == EXIT_BAD_INPUT {
            Kind::Input
        } else {
            Kind::NoPlan
        };
        let end = |end: End| match end {
            End::Start => "start",
            End::Goal => "goal",
        };
        let (field, index, reason, value): (Option<&str>, Option<u8>, &'static str, Option<f64>) =
            match e {
                PlanError::InvalidInput {
                    field,
                    index,
                    value,
                    ..
                } => (Some(field), index, "invalid_input", Some(value)),
                PlanError::TooManyDerivatives { field, order, .. } => {
                    (Some(field), Some(order), "too_many_derivatives", None)
                }
                PlanError::HoverImpossible { rotor, loss, .. } => (
                    Some("limits.loss"),
                    Some(rotor),
                    "hover_impossible",
                    Some(loss),
                ),
                PlanError::BoundaryViolation {
                    end: at,
                    rotor,
                    thrust,
                    ..
                } => (
                    Some(end(at)),
                    Some(rotor),
                    "boundary_violation",
                    Some(thrust),
                ),
                PlanError::BoundaryAngleViolation { end: at, angle, .. } => {
                    (Some(end(at)), None, "boundary_angle_violation", Some(angle))
                }
                PlanError::NoFeasibleTime { horizon, .. } => {
                    (Some("horizon"), None, "no_feasible_time", Some(horizon))
                }
                PlanError::NoMotion => (Some("goal"), None, "no_motion", None),
                PlanError::CollectiveThrustNotPositive { value, .. } => {
                    (None, None, "collective_thrust_not_positive", Some(value))
                }
                PlanError::Unsupported { .. } => (None, None, "unsupported", None),
                PlanError::NotConverged { tf } => (None, None, "not_converged", Some(tf)),
                _ => (None, None, "no_plan", None),
            };
        Failure {
            kind,
            message: e.to_string(),
            field: field.map(str::to_string),
            index,
            reason,
            value,
            leg: None,
        }
    }
}

impl From<RouteError> for Failure {
    /// As `quadplan plan` reports it: a one-leg mission keeps the planner's message, a leg of
    /// a route is named (`leg 2 (waypoint 1 -> goal): ...`).
    fn from(e: RouteError) -> Self {
        let (message, code) = route_error(&e);
        let kind = if code == EXIT_BAD_INPUT {
            Kind::Input
        } else {
            Kind::NoPlan
        };
        let mut f = match e {
            RouteError::Leg {
                failure: LegFailure::Plan(p),
                ..
            } => Failure::from(p),
            RouteError::Leg {
                to,
                failure: LegFailure::Violated { duration, .. },
                ..
            } => Failure {
                kind,
                message: String::new(),
                field: Some(match to {
                    Stop::Waypoint(n) => format!("waypoints[{}].duration", n - 1),
                    _ => "goal.duration".to_string(),
                }),
                index: None,
                reason: "fixed_leg_violated",
                value: Some(duration),
                leg: None,
            },
            RouteError::TooFewSlots { .. } => Failure::input(None, "internal", String::new()),
        };
        if let RouteError::Leg { leg, from, to, .. } = e {
            // A mission without waypoints has one leg: nothing to name.
            if !matches!((from, to), (Stop::Start, Stop::Goal)) {
                f.leg = Some(leg);
            }
        }
        f.kind = kind;
        f.message = message;
        f
    }
}

impl From<MissionFileError> for Failure {
    fn from(e: MissionFileError) -> Self {
        let (field, reason, value) = match &e {
            MissionFileError::Decode { path, .. } => {
                ((!path.is_empty()).then(|| path.clone()), "malformed", None)
            }
            MissionFileError::TooManyEntries { field, len, .. } => {
                (Some(field.clone()), "too_many_entries", Some(*len as f64))
            }
            MissionFileError::WrongLength { field, len, .. } => {
                (Some(field.to_string()), "wrong_length", Some(*len as f64))
            }
            MissionFileError::NotAllowed { field, .. } => {
                (Some(field.clone()), "not_allowed", None)
            }
            MissionFileError::RotorNumber { value } => (
                Some("limits.ignore_upper".to_string()),
                "rotor_number",
                Some(*value as f64),
            ),
        };
        Failure {
            kind: Kind::Input,
            message: e.to_string(),
            field,
            index: None,
            reason,
            value,
            leg: None,
        }
    }
}

static ERROR: PyOnceLock<Py<PyType>> = PyOnceLock::new();
static INPUT_ERROR: PyOnceLock<Py<PyType>> = PyOnceLock::new();
static NO_PLAN_ERROR: PyOnceLock<Py<PyType>> = PyOnceLock::new();

const ERROR_DOC: &str = "\
Base class of the errors of quadplan.

Attributes (None where they do not apply):
    field: the mission field concerned, as in mission files ('limits.margin', 'goal.x', ...).
    index: the index inside `field` (0-based rotor, derivative order), if any.
    reason: a stable code for the cause ('invalid_input', 'malformed', 'hover_impossible',
        'no_feasible_time', ...).
    value: the offending value, if the message names one.
    leg: for a mission with waypoints, the leg (1-based) that failed.

str(error) is the one-line message of `quadplan plan`, naming the field, the value and the
bound.";

const INPUT_ERROR_DOC: &str = "\
A malformed mission (unknown field, wrong type, wrong list length) or a value the planner
refuses as input (NaN, a negative mass, a margin outside [0, 0.5), a derivative the degrees
cannot carry). Also a ValueError.";

const NO_PLAN_ERROR_DOC: &str = "\
A well-formed mission without a plan: hover impossible (46), the start or goal already outside
the bounds, no feasible t_f up to the horizon, start = goal at rest, ... Also a RuntimeError.";

/// A class made by `type(name, bases, dict)`: multiple bases, which `create_exception!`
/// cannot give.
fn make_class<'py>(
    py: Python<'py>,
    name: &str,
    bases: Bound<'py, PyTuple>,
    doc: &str,
    attributes: bool,
) -> PyResult<Py<PyType>> {
    let dict = PyDict::new(py);
    dict.set_item("__module__", "quadplan")?;
    dict.set_item("__doc__", doc)?;
    if attributes {
        for a in ["field", "index", "reason", "value", "leg"] {
            dict.set_item(a, py.None())?;
        }
    }
    let class = py.get_type::<PyType>().call1((name, bases, dict))?;
    Ok(class.cast_into::<PyType>()?.unbind())
}

/// Create the three classes (once per process) and add them to the module.
pub fn register(m: &Bound<'_, PyModule>) -> PyResult<()> {
    let py = m.py();
    let error = ERROR.get_or_try_init(py, || {
        let bases = PyTuple::new(py, [py.get_type::<PyException>()])?;
        make_class(py, "Error", bases, ERROR_DOC, true)
    })?;
    let base = error.bind(py);
    let input = INPUT_ERROR.get_or_try_init(py, || {
        let bases = PyTuple::new(py, [base.clone(), py.get_type::<PyValueError>()])?;
        make_class(py, "InputError", bases, INPUT_ERROR_DOC, false)
    })?;
    let no_plan = NO_PLAN_ERROR.get_or_try_init(py, || {
        let bases = PyTuple::new(py, [base.clone(), py.get_type::<PyRuntimeError>()])?;
        make_class(py, "NoPlanError", bases, NO_PLAN_ERROR_DOC, false)
    })?;
    m.add("Error", base)?;
    m.add("InputError", input.bind(py))?;
    m.add("NoPlanError", no_plan.bind(py))?;
    Ok(())
}

fn input_error(py: Python<'_>) -> &Bound<'_, PyType> {
    INPUT_ERROR
        .get(py)
        .expect("quadplan module initialised")
        .bind(py)
}

fn no_plan_error(py: Python<'_>) -> &Bound<'_, PyType> {
    NO_PLAN_ERROR
        .get(py)
        .expect("quadplan module initialised")
        .bind(py)
}
