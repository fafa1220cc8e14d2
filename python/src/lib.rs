//! The Python module `quadplan` (as `quadplan._quadplan`, re-exported by the package's
//! `__init__.py`): PyO3 bindings of the root crate `quadplan` and of `planner`.
//!
//! Nothing here re-implements the mission schema or the output: missions decode through
//! `quadplan::mission_file` (into a `MissionRoute`), planning is
//! `quadplan::trajectory::Trajectory::plan` (leg by leg, `planner::plan` each) or
//! `planner::evaluate_at`, `Plan.to_dict()` is `quadplan::cli::PlanSummary`, samples are
//! `planner::route_sample`.

mod batch;
mod errors;
mod mission;
mod plan;
mod pyde;

use planner::Leg;
use pyo3::prelude::*;
use quadplan::trajectory::Trajectory;

use errors::Failure;
use mission::{mission_of, PyMission};
use plan::PyPlan;

/// plan(mission) -> Plan
///
/// Plan `mission` (a dict in the mission-file schema, or a Mission) for its objective:
/// minimal time (29)/(32)/(47), minimal energy (39) or the weighted mix (40); with
/// waypoints, leg by leg (a leg with a `duration` keeps it and must stay within the
/// bounds). The GIL is released while planning. Raises InputError for a malformed mission
/// or a value the planner refuses, NoPlanError for a well-formed mission without a plan.
#[pyfunction(name = "plan")]
fn plan_one(py: Python<'_>, mission: &Bound<'_, PyAny>) -> PyResult<PyPlan> {
    let route = mission_of(mission).map_err(|f| f.to_pyerr(py))?;
    match py.detach(|| Trajectory::plan(route)) {
        Ok(inner) => Ok(PyPlan { inner }),
        Err(e) => Err(Failure::from(e).to_pyerr(py)),
    }
}

/// evaluate(mission, tf) -> Plan
///
/// The plan of `mission` at the given duration `tf` (s), without optimising (the library's
/// `evaluate_at`): its thrust extrema, the binding (closest) constraint and the energy. The
/// bounds are not enforced: a plan that violates them is returned as it is. One leg: raises
/// InputError for a mission with waypoints, a bad mission or a `tf` that is not finite and
/// > 0.
#[pyfunction]
fn evaluate(py: Python<'_>, mission: &Bound<'_, PyAny>, tf: f64) -> PyResult<PyPlan> {
    let route = mission_of(mission).map_err(|f| f.to_pyerr(py))?;
    if !route.waypoints.is_empty() {
        let message = "evaluate plans one leg: the mission has waypoints".to_string();
        return Err(Failure::input(Some("waypoints"), "malformed", message).to_pyerr(py));
    }
    let m = route.mission;
    let evaluated = py.detach(|| {
        let plan = planner::evaluate_at(&m, tf)?;
        let violation = planner::worst_violation(&plan)?;
        Ok::<_, planner::PlanError>(Leg {
            t0: 0.0,
            plan,
            fixed: true,
            violation,
        })
    });
    match evaluated {
        Ok(leg) => Ok(PyPlan {
            inner: Trajectory {
                route,
                legs: vec![leg],
            },
        }),
        Err(e) => Err(Failure::from(e).to_pyerr(py)),
    }
}

/// _time_planner(mission, calls) -> float
///
/// For benchmarks (private): seconds per call of the Rust `planner::plan` on `mission`, over
/// `calls` calls in a Rust loop (GIL released), the baseline of `plan`'s per-call overhead.
#[pyfunction]
fn _time_planner(py: Python<'_>, mission: &Bound<'_, PyAny>, calls: u32) -> PyResult<f64> {
    let m = mission_of(mission).map_err(|f| f.to_pyerr(py))?.mission;
    let calls = calls.max(1);
    Ok(py.detach(|| {
        let start = std::time::Instant::now();
        for _ in 0..calls {
            let _ = std::hint::black_box(planner::plan(std::hint::black_box(&m)));
        }
        start.elapsed().as_secs_f64() / f64::from(calls)
    }))
}

/// Flatness-based minimal-time / minimal-energy trajectory planning for a quadrotor
/// (Chamseddine et al., IEEE TAES 2012), on the Rust planner.
#[pymodule]
fn _quadplan(m: &Bound<'_, PyModule>) -> PyResult<()> {
    errors::register(m)?;
    m.add_class::<PyMission>()?;
    m.add_class::<PyPlan>()?;
    m.add_function(wrap_pyfunction!(plan_one, m)?)?;
    m.add_function(wrap_pyfunction!(evaluate, m)?)?;
    m.add_function(wrap_pyfunction!(batch::plan_many, m)?)?;
    m.add_function(wrap_pyfunction!(mission::load_mission, m)?)?;
    m.add_function(wrap_pyfunction!(_time_planner, m)?)?;
    m.add("COLUMNS", plan::columns())?;
    m.add("__version__", env!("CARGO_PKG_VERSION"))?;
    Ok(())
}
