//! `quadplan.Plan`: a planned reference trajectory, its `--json` summary and its samples.

use numpy::{AllowTypeChange, PyArray1, PyArrayDyn, PyArrayLikeDyn, PyArrayMethods};
use planner::{Binding, Constraint, Plan, RotorExtrema, Side, TauPoly, MAX_COEFFS};
use pyo3::prelude::*;
use pyo3::types::{PyDict, PyTuple};
use quadplan::cli::{BindingSummary, PlanSummary};

use crate::errors::Failure;
use crate::mission::PyMission;

/// The columns of `Plan.sample` (and of `quadplan plan --samples`, design.md 4b): the digit
/// is the derivative order.
pub const COLUMNS: [&str; 25] = [
    "t", "x", "x1", "x2", "x3", "x4", "y", "y1", "y2", "y3", "y4", "z", "z1", "z2", "z3", "z4",
    "yaw", "yaw1", "yaw2", "thrust1", "thrust2", "thrust3", "thrust4", "pitch", "roll",
];

/// The row of `COLUMNS` at time `t` (clamped to `[0, t_f]`; the `t` column keeps `t`).
fn row(plan: &Plan, t: f64) -> [f64; 25] {
    let f = plan.flat(t);
    let thrust = plan.thrust(t);
    let (pitch, roll) = plan.angles(t);
    let mut r = [0.0; 25];
    r[0] = t;
    r[1..6].copy_from_slice(&f.x);
    r[6..11].copy_from_slice(&f.y);
    r[11..16].copy_from_slice(&f.z);
    r[16..19].copy_from_slice(&f.yaw[..3]);
    r[19..23].copy_from_slice(&thrust);
    r[23] = pitch;
    r[24] = roll;
    r
}

/// Points per worker thread below which `sample` stays on one thread.
const PARALLEL_SAMPLES: usize = 1 << 15;

/// Fill the columns `cols` (one slice per column) with the rows at the times `ts`.
fn fill(plan: &Plan, ts: &[f64], cols: &mut [&mut [f64]]) {
    for (i, &t) in ts.iter().enumerate() {
        for (c, v) in cols.iter_mut().zip(row(plan, t)) {
            c[i] = v;
        }
    }
}

/// The columns at every time of `ts`, column-major (`out[k * n + i]`), on up to `threads`
/// threads.
fn sample_columns(plan: &Plan, ts: &[f64], threads: usize) -> Vec<f64> {
    let n = ts.len();
    let mut out = vec![0.0; 25 * n];
    let threads = threads.clamp(1, n.div_ceil(PARALLEL_SAMPLES).max(1));
    let chunk = n.div_ceil(threads).max(1);
    // Each thread's part of every column.
    let mut parts: Vec<Vec<&mut [f64]>> = (0..threads).map(|_| Vec::with_capacity(25)).collect();
    for col in out.chunks_mut(n.max(1)) {
        for (part, slot) in col.chunks_mut(chunk).zip(parts.iter_mut()) {
            slot.push(part);
        }
    }
    std::thread::scope(|s| {
        for (k, mut cols) in parts.into_iter().enumerate() {
            let ts = &ts[(k * chunk).min(n)..((k + 1) * chunk).min(n)];
            if k + 1 == threads {
                fill(plan, ts, &mut cols);
            } else {
                s.spawn(move || fill(plan, ts, &mut cols));
            }
        }
    });
    out
}

/// A planned reference trajectory: every flat output a polynomial (17)/(18) over `[0, tf]`,
/// every rotor thrust within its bounds.
///
/// Returned by `quadplan.plan`, `quadplan.evaluate` and `quadplan.plan_many`. Immutable,
/// compares by value and pickles.
#[pyclass(module = "quadplan", name = "Plan", frozen, eq)]
#[derive(Clone, PartialEq)]
pub struct PyPlan {
    /// The planner's answer.
    pub inner: Plan,
}

fn array4<'py>(py: Python<'py>, v: [f64; 4]) -> Bound<'py, PyArray1<f64>> {
    PyArray1::from_slice(py, &v)
}

#[pymethods]
impl PyPlan {
    /// The duration t_f, s.
    #[getter]
    fn tf(&self) -> f64 {
        self.inner.tf
    }

    /// The energy index J of (34) at t_f.
    #[getter]
    fn energy(&self) -> f64 {
        self.inner.energy
    }

    /// The mission this plan answers.
    #[getter]
    fn mission(&self) -> PyMission {
        PyMission {
            inner: self.inner.mission,
        }
    }

    /// The constraint that decides t_f, as in `--json`: a dict with `constraint`
    /// ("thrust", "pitch" or "roll"), `rotor` (1 to 4, None for an angle), `side`
    /// ("upper" or "lower"), `time` (s), `value` and `bound`.
    #[getter]
    fn binding<'py>(&self, py: Python<'py>) -> PyResult<Bound<'py, PyAny>> {
        let b = &self.inner.binding;
        let s = BindingSummary::from_constraint(b.constraint, b.time, b.value, b.bound);
        Ok(pythonize::pythonize(py, &s)?)
    }

    /// Each rotor's smallest normalised thrust (23) over [0, t_f], exact: array of 4.
    #[getter]
    fn thrust_min<'py>(&self, py: Python<'py>) -> Bound<'py, PyArray1<f64>> {
        array4(py, PlanSummary::new(&self.inner).thrust_min)
    }

    /// Each rotor's largest normalised thrust over [0, t_f], exact: array of 4.
    #[getter]
    fn thrust_max<'py>(&self, py: Python<'py>) -> Bound<'py, PyArray1<f64>> {
        array4(py, PlanSummary::new(&self.inner).thrust_max)
    }

    /// When each rotor's minimum occurs, s: array of 4.
    #[getter]
    fn t_thrust_min<'py>(&self, py: Python<'py>) -> Bound<'py, PyArray1<f64>> {
        array4(py, PlanSummary::new(&self.inner).t_thrust_min)
    }

    /// When each rotor's maximum occurs, s: array of 4.
    #[getter]
    fn t_thrust_max<'py>(&self, py: Python<'py>) -> Bound<'py, PyArray1<f64>> {
        array4(py, PlanSummary::new(&self.inner).t_thrust_max)
    }

    /// Each rotor's lower thrust bound rho (47): array of 4.
    #[getter]
    fn thrust_lower<'py>(&self, py: Python<'py>) -> Bound<'py, PyArray1<f64>> {
        array4(py, PlanSummary::new(&self.inner).thrust_lower)
    }

    /// Each rotor's upper thrust bound 1 - delta_i - rho (47), inf where the mission leaves
    /// it out (`limits.ignore_upper`; None in `to_dict()` as in `--json`): array of 4.
    #[getter]
    fn thrust_upper<'py>(&self, py: Python<'py>) -> Bound<'py, PyArray1<f64>> {
        let u = PlanSummary::new(&self.inner).thrust_upper;
        array4(py, u.map(|b| b.unwrap_or(f64::INFINITY)))
    }

    /// sample(t) -> dict[str, numpy.ndarray]
    ///
    /// The trajectory at the times `t` (a float, or an array of any shape), vectorised: a
    /// dict keyed by the columns of `quadplan plan --samples` (`quadplan.COLUMNS`: t, x,
    /// x1..x4, y, y1..y4, z, z1..z4, yaw, yaw1, yaw2, thrust1..thrust4, pitch, roll; the digit
    /// is the derivative order), each an array of t's shape (a numpy float for a float t).
    /// Times outside [0, t_f] are clamped to it (the `t` column keeps them). Thrusts are the
    /// normalised rotor thrusts (23) under the mission's model, pitch and roll the nominal
    /// angles (30), rad. Raises InputError for a NaN or infinite t.
    fn sample<'py>(
        &self,
        py: Python<'py>,
        t: PyArrayLikeDyn<'py, f64, AllowTypeChange>,
    ) -> PyResult<Bound<'py, PyDict>> {
        let view = t.as_array();
        let shape: Vec<usize> = view.shape().to_vec();
        let ts: Vec<f64> = view.iter().copied().collect();
        if let Some(&bad) = ts.iter().find(|v| !v.is_finite()) {
            let mut f = Failure::input(
                Some("t"),
                "invalid_input",
                format!("invalid t = {bad}: must be finite"),
            );
            f.value = Some(bad);
            return Err(f.to_pyerr(py));
        }
        let n = ts.len();
        let plan = self.inner;
        let threads = std::thread::available_parallelism().map_or(1, |n| n.get());
        let out = py.detach(|| sample_columns(&plan, &ts, threads));
        let d = PyDict::new(py);
        if shape.is_empty() {
            let all = PyArray1::from_vec(py, out);
            for (k, name) in COLUMNS.iter().enumerate() {
                d.set_item(*name, all.get_item(k)?)?;
            }
            return Ok(d);
        }
        for (k, name) in COLUMNS.iter().enumerate() {
            let col = PyArray1::from_slice(py, &out[k * n..(k + 1) * n]);
            let col: Bound<'py, PyArrayDyn<f64>> = col.reshape(shape.as_slice())?;
            d.set_item(*name, col)?;
        }
        Ok(d)
    }

    /// to_dict() -> dict
    ///
    /// The plan as `quadplan plan --json` prints it (the same keys and numbers).
    fn to_dict<'py>(&self, py: Python<'py>) -> PyResult<Bound<'py, PyAny>> {
        // Through serde_json's value, so arrays become lists as in the JSON text.
        let v = serde_json::to_value(PlanSummary::new(&self.inner))
            .map_err(|e| pyo3::exceptions::PyValueError::new_err(e.to_string()))?;
        Ok(pythonize::pythonize(py, &v)?)
    }

    fn __repr__(&self) -> String {
        let b = &self.inner.binding;
        format!(
            "Plan(tf={:.6}, energy={:.6}, binding='{} at t = {:.4} s')",
            self.inner.tf, self.inner.energy, b.constraint, b.time
        )
    }

    /// Pickle support: the plan's exact state (no replanning on load).
    fn __reduce__<'py>(
        slf: &Bound<'py, Self>,
    ) -> PyResult<(Bound<'py, PyAny>, Bound<'py, PyTuple>)> {
        let py = slf.py();
        let state = encode(&slf.get().inner);
        let restore = py.get_type::<PyPlan>().getattr("_from_state")?;
        let mission = Bound::new(
            py,
            PyMission {
                inner: slf.get().inner.mission,
            },
        )?;
        Ok((
            restore,
            PyTuple::new(
                py,
                [mission.into_any(), state.into_pyobject(py)?.into_any()],
            )?,
        ))
    }

    /// Rebuild a pickled plan (private).
    #[staticmethod]
    fn _from_state(mission: PyRef<'_, PyMission>, state: Vec<f64>) -> PyResult<Self> {
        decode(mission.inner, &state)
            .map(|inner| PyPlan { inner })
            .ok_or_else(|| pyo3::exceptions::PyValueError::new_err("corrupt Plan pickle"))
    }
}

/// The numbers of a plan but its mission, in a fixed order: tf, energy, 4 x (len, 10
/// coefficients) for z, x, y, yaw, 4 x (min, t_min, max, t_max), binding (code, time,
/// value, bound).
fn encode(p: &Plan) -> Vec<f64> {
    let mut v = vec![p.tf, p.energy];
    for poly in [&p.z, &p.x, &p.y, &p.yaw] {
        v.push(poly.len as f64);
        v.extend_from_slice(&poly.c);
    }
    for e in &p.extrema {
        v.extend_from_slice(&[e.min, e.t_min, e.max, e.t_max]);
    }
    let b = &p.binding;
    v.extend_from_slice(&[constraint_code(b.constraint), b.time, b.value, b.bound]);
    v
}

fn decode(mission: planner::Mission, v: &[f64]) -> Option<Plan> {
    const LEN: usize = 2 + 4 * (1 + MAX_COEFFS) + 16 + 4;
    if v.len() != LEN {
        return None;
    }
    let poly = |at: usize| -> Option<TauPoly> {
        let len = v[at];
        if !(0.0..=MAX_COEFFS as f64).contains(&len) || len.fract() != 0.0 {
            return None;
        }
        let mut c = [0.0; MAX_COEFFS];
        c.copy_from_slice(&v[at + 1..at + 1 + MAX_COEFFS]);
        Some(TauPoly {
            c,
            len: len as usize,
        })
    };
    let step = 1 + MAX_COEFFS;
    let e0 = 2 + 4 * step;
    let extrema: [RotorExtrema; 4] = core::array::from_fn(|i| {
        let e = &v[e0 + 4 * i..e0 + 4 * i + 4];
        RotorExtrema {
            min: e[0],
            t_min: e[1],
            max: e[2],
            t_max: e[3],
        }
    });
    let b = &v[e0 + 16..];
    Some(Plan {
        mission,
        tf: v[0],
        energy: v[1],
        z: poly(2)?,
        x: poly(2 + step)?,
        y: poly(2 + 2 * step)?,
        yaw: poly(2 + 3 * step)?,
        extrema,
        binding: Binding {
            constraint: constraint_of(b[0])?,
            time: b[1],
            value: b[2],
            bound: b[3],
        },
    })
}

/// 0..4: thrust lower of rotors 1..4, 4..8 thrust upper, 8/9 pitch lower/upper, 10/11 roll.
fn constraint_code(c: Constraint) -> f64 {
    let side = |s: Side| match s {
        Side::Lower => 0,
        Side::Upper => 1,
    };
    let code = match c {
        Constraint::Thrust { rotor, side: s } => 4 * side(s) + rotor as usize,
        Constraint::Pitch { side: s } => 8 + side(s),
        Constraint::Roll { side: s } => 10 + side(s),
    };
    code as f64
}

fn constraint_of(code: f64) -> Option<Constraint> {
    let side = |u: bool| if u { Side::Upper } else { Side::Lower };
    match code as i64 {
        c @ 0..=7 if code.fract() == 0.0 => Some(Constraint::Thrust {
            rotor: (c % 4) as u8,
            side: side(c >= 4),
        }),
        8 | 9 => Some(Constraint::Pitch {
            side: side(code == 9.0),
        }),
        10 | 11 => Some(Constraint::Roll {
            side: side(code == 11.0),
        }),
        _ => None,
    }
}
