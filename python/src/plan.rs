//! `quadplan.Plan`: a planned trajectory (one leg per segment), its `--json` summary, its
//! segments and its samples, all from the root crate's `quadplan::trajectory`.

use numpy::{AllowTypeChange, PyArray1, PyArrayDyn, PyArrayLikeDyn, PyArrayMethods};
use planner::{
    route_sample, Binding, Constraint, Leg, Plan, RotorExtrema, Sample, Side, TauPoly, Violation,
    MAX_COEFFS,
};
use pyo3::prelude::*;
use pyo3::types::{PyDict, PyList, PyTuple};
use quadplan::cli::PlanSummary;
use quadplan::trajectory::{Trajectory, SAMPLE_HEADER};

use crate::errors::Failure;
use crate::mission::PyMission;

/// The columns of `Plan.sample`: those of `quadplan plan --samples` (design.md 4b).
pub fn columns() -> Vec<&'static str> {
    SAMPLE_HEADER.split(',').collect()
}

/// A [`Sample`]'s numbers in the order of the columns.
fn row(s: &Sample) -> [f64; 25] {
    let mut r = [0.0; 25];
    r[0] = s.t;
    r[1..6].copy_from_slice(&s.x);
    r[6..11].copy_from_slice(&s.y);
    r[11..16].copy_from_slice(&s.z);
    r[16..19].copy_from_slice(&s.yaw);
    r[19..23].copy_from_slice(&s.thrust);
    r[23] = s.pitch;
    r[24] = s.roll;
    r
}

/// Points per worker thread below which `sample` stays on one thread.
const PARALLEL_SAMPLES: usize = 1 << 15;

/// Fill the columns `cols` (one slice per column) with the rows at the times `ts`.
fn fill(legs: &[Leg], ts: &[f64], cols: &mut [&mut [f64]]) {
    for (i, &t) in ts.iter().enumerate() {
        let Some(s) = route_sample(legs, t) else {
            return;
        };
        for (c, v) in cols.iter_mut().zip(row(&s)) {
            c[i] = v;
        }
    }
}

/// The columns at every time of `ts`, column-major (`out[k * n + i]`), on up to `threads`
/// threads.
fn sample_columns(legs: &[Leg], ts: &[f64], threads: usize) -> Vec<f64> {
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
                fill(legs, ts, &mut cols);
            } else {
                s.spawn(move || fill(legs, ts, &mut cols));
            }
        }
    });
    out
}

/// A planned trajectory: every flat output a polynomial (17)/(18) per leg (one leg, over
/// `[0, tf]`, for a mission without waypoints), every rotor thrust within its bounds.
///
/// Returned by `quadplan.plan`, `quadplan.evaluate` and `quadplan.plan_many`. Immutable,
/// compares by value and pickles.
#[pyclass(module = "quadplan", name = "Plan", frozen, eq)]
#[derive(Clone)]
pub struct PyPlan {
    /// The planned route.
    pub inner: Trajectory,
}

impl PartialEq for PyPlan {
    fn eq(&self, other: &Self) -> bool {
        self.inner.route == other.inner.route && self.inner.legs == other.inner.legs
    }
}

impl PyPlan {
    fn summary(&self) -> PlanSummary {
        PlanSummary::from_trajectory(&self.inner)
    }
}

fn array4<'py>(py: Python<'py>, v: [f64; 4]) -> Bound<'py, PyArray1<f64>> {
    PyArray1::from_slice(py, &v)
}

fn to_py<'py, T: serde::Serialize>(py: Python<'py>, v: &T) -> PyResult<Bound<'py, PyAny>> {
    // Through serde_json's value, so arrays become lists as in the JSON text.
    let v = serde_json::to_value(v)
        .map_err(|e| pyo3::exceptions::PyValueError::new_err(e.to_string()))?;
    Ok(pythonize::pythonize(py, &v)?)
}

#[pymethods]
impl PyPlan {
    /// The duration t_f, s (for a mission with waypoints: of all legs).
    #[getter]
    fn tf(&self) -> f64 {
        self.inner.duration()
    }

    /// The energy index J of (34) (summed over the legs).
    #[getter]
    fn energy(&self) -> f64 {
        self.summary().energy
    }

    /// The mission this plan answers.
    #[getter]
    fn mission(&self) -> PyMission {
        PyMission {
            inner: self.inner.route.clone(),
        }
    }

    /// The constraint that decides t_f, as in `--json`: a dict with `constraint`
    /// ("thrust", "pitch" or "roll"), `rotor` (1 to 4, None for an angle), `side`
    /// ("upper" or "lower"), `time` (s), `value` and `bound`. With waypoints: the leg's
    /// binding closest to its bound.
    #[getter]
    fn binding<'py>(&self, py: Python<'py>) -> PyResult<Bound<'py, PyAny>> {
        to_py(py, &self.summary().binding)
    }

    /// Each rotor's smallest normalised thrust (23) over [0, t_f], exact: array of 4.
    #[getter]
    fn thrust_min<'py>(&self, py: Python<'py>) -> Bound<'py, PyArray1<f64>> {
        array4(py, self.summary().thrust_min)
    }

    /// Each rotor's largest normalised thrust over [0, t_f], exact: array of 4.
    #[getter]
    fn thrust_max<'py>(&self, py: Python<'py>) -> Bound<'py, PyArray1<f64>> {
        array4(py, self.summary().thrust_max)
    }

    /// When each rotor's minimum occurs, s: array of 4.
    #[getter]
    fn t_thrust_min<'py>(&self, py: Python<'py>) -> Bound<'py, PyArray1<f64>> {
        array4(py, self.summary().t_thrust_min)
    }

    /// When each rotor's maximum occurs, s: array of 4.
    #[getter]
    fn t_thrust_max<'py>(&self, py: Python<'py>) -> Bound<'py, PyArray1<f64>> {
        array4(py, self.summary().t_thrust_max)
    }

    /// Each rotor's lower thrust bound rho (47): array of 4.
    #[getter]
    fn thrust_lower<'py>(&self, py: Python<'py>) -> Bound<'py, PyArray1<f64>> {
        array4(py, self.summary().thrust_lower)
    }

    /// Each rotor's upper thrust bound 1 - delta_i - rho (47), inf where the mission leaves
    /// it out (`limits.ignore_upper`; None in `to_dict()` as in `--json`): array of 4.
    #[getter]
    fn thrust_upper<'py>(&self, py: Python<'py>) -> Bound<'py, PyArray1<f64>> {
        let u = self.summary().thrust_upper;
        array4(py, u.map(|b| b.unwrap_or(f64::INFINITY)))
    }

    /// The polynomial pieces, one per leg, as in `--json`: dicts with `t0` and `duration`
    /// (s), `x`, `y`, `z`, `yaw` (numpy arrays of the coefficients of the polynomial in
    /// t - t0, lowest power first), `binding` (dict), `thrust_min`, `thrust_max` (arrays of
    /// 4). Times are from the trajectory's start.
    #[getter]
    fn segments<'py>(&self, py: Python<'py>) -> PyResult<Bound<'py, PyList>> {
        let out = PyList::empty(py);
        for seg in self.inner.segments() {
            let d = PyDict::new(py);
            d.set_item("t0", seg.t0)?;
            d.set_item("duration", seg.duration)?;
            for (name, c) in [
                ("x", &seg.x),
                ("y", &seg.y),
                ("z", &seg.z),
                ("yaw", &seg.yaw),
            ] {
                d.set_item(name, PyArray1::from_slice(py, c))?;
            }
            d.set_item("binding", to_py(py, &seg.binding)?)?;
            d.set_item("thrust_min", array4(py, seg.thrust_min))?;
            d.set_item("thrust_max", array4(py, seg.thrust_max))?;
            out.append(d)?;
        }
        Ok(out)
    }

    /// sample(t) -> dict[str, numpy.ndarray]
    ///
    /// The trajectory at the times `t` (a float, or an array of any shape), vectorised: a
    /// dict keyed by the columns of `quadplan plan --samples` (`quadplan.COLUMNS`: t, x,
    /// x1..x4, y, y1..y4, z, z1..z4, yaw, yaw1, yaw2, thrust1..thrust4, pitch, roll; the digit
    /// is the derivative order), each an array of t's shape (a numpy float for a float t).
    /// Times outside [0, t_f] are clamped to it (the `t` column keeps them). Thrusts are the
    /// normalised rotor thrusts (23) under the mission's model, pitch and roll the nominal
    /// angles (30), rad. Large arrays are sampled on every core, without the GIL. Raises
    /// InputError for a NaN or infinite t.
    fn sample<'py>(
        &self,
        py: Python<'py>,
        t: PyArrayLikeDyn<'py, f64, AllowTypeChange>,
    ) -> PyResult<Bound<'py, PyDict>> {
        let view = t.as_array();
        let shape: Vec<usize> = view.shape().to_vec();
        let ts: Vec<f64> = match view.as_slice() {
            Some(s) => s.to_vec(),
            None => view.iter().copied().collect(),
        };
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
        let legs = &self.inner.legs;
        let threads = std::thread::available_parallelism().map_or(1, |n| n.get());
        let out = py.detach(|| sample_columns(legs, &ts, threads));
        let d = PyDict::new(py);
        if shape.is_empty() {
            let all = PyArray1::from_vec(py, out);
            for (k, name) in columns().into_iter().enumerate() {
                d.set_item(name, all.get_item(k)?)?;
            }
            return Ok(d);
        }
        for (k, name) in columns().into_iter().enumerate() {
            let col = PyArray1::from_slice(py, &out[k * n..(k + 1) * n]);
            let col: Bound<'py, PyArrayDyn<f64>> = col.reshape(shape.as_slice())?;
            d.set_item(name, col)?;
        }
        Ok(d)
    }

    /// to_dict() -> dict
    ///
    /// The plan as `quadplan plan --json` prints it (the same keys and numbers, `segments`
    /// included, lists where the JSON has arrays).
    fn to_dict<'py>(&self, py: Python<'py>) -> PyResult<Bound<'py, PyAny>> {
        to_py(py, &self.summary())
    }

    fn __repr__(&self) -> String {
        let b = self.summary().binding;
        let what = match b.rotor {
            Some(r) => format!("rotor {r} {} thrust", b.side),
            None => format!("{} {}", b.side, b.constraint),
        };
        let legs = match self.inner.legs.len() {
            1 => String::new(),
            n => format!(", legs={n}"),
        };
        format!(
            "Plan(tf={:.6}, energy={:.6}, binding='{what} at t = {:.4} s'{legs})",
            self.inner.duration(),
            self.summary().energy,
            b.time
        )
    }

    /// Pickle support: the plan's exact state (no replanning on load).
    fn __reduce__<'py>(
        slf: &Bound<'py, Self>,
    ) -> PyResult<(Bound<'py, PyAny>, Bound<'py, PyTuple>)> {
        let py = slf.py();
        let t = &slf.get().inner;
        let state: Vec<f64> = t.legs.iter().flat_map(encode).collect();
        let restore = py.get_type::<PyPlan>().getattr("_from_state")?;
        let mission = Bound::new(
            py,
            PyMission {
                inner: t.route.clone(),
            },
        )?;
        let args = [mission.into_any(), state.into_pyobject(py)?.into_any()];
        Ok((restore, PyTuple::new(py, args)?))
    }

    /// Rebuild a pickled plan (private).
    #[staticmethod]
    fn _from_state(mission: PyRef<'_, PyMission>, state: Vec<f64>) -> PyResult<Self> {
        let route = mission.inner.clone();
        let n = route.legs();
        let corrupt = || pyo3::exceptions::PyValueError::new_err("corrupt Plan pickle");
        if state.len() != n * LEG_LEN {
            return Err(corrupt());
        }
        let legs = state
            .chunks(LEG_LEN)
            .enumerate()
            .map(|(i, s)| decode(route.route().leg(i)?.0, s))
            .collect::<Option<Vec<Leg>>>()
            .ok_or_else(corrupt)?;
        Ok(PyPlan {
            inner: Trajectory { route, legs },
        })
    }
}

/// Numbers of an encoded leg.
const LEG_LEN: usize = 8 + 2 + 4 * (1 + MAX_COEFFS) + 16 + 4;

/// The numbers of a leg but its mission, in a fixed order: t0, fixed, violation (present,
/// code, time, value, bound, excess), the plan's tf, energy, 4 x (len, 10 coefficients) for
/// z, x, y, yaw, 4 x (min, t_min, max, t_max), binding (code, time, value, bound).
fn encode(leg: &Leg) -> Vec<f64> {
    let p = &leg.plan;
    let mut v = vec![leg.t0, f64::from(u8::from(leg.fixed))];
    match &leg.violation {
        Some(w) => v.extend_from_slice(&[
            1.0,
            constraint_code(w.constraint),
            w.time,
            w.value,
            w.bound,
            w.excess,
        ]),
        None => v.extend_from_slice(&[0.0; 6]),
    }
    v.extend_from_slice(&[p.tf, p.energy]);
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

fn decode(mission: planner::Mission, leg: &[f64]) -> Option<Leg> {
    let v = leg;
    let fixed = match v[1] {
        0.0 => false,
        1.0 => true,
        _ => return None,
    };
    let violation = match v[2] {
        0.0 => None,
        _ => Some(Violation {
            constraint: constraint_of(v[3])?,
            time: v[4],
            value: v[5],
            bound: v[6],
            excess: v[7],
        }),
    };
    let v = &v[8..];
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
    let plan = Plan {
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
    };
    Some(Leg {
        t0: leg[0],
        plan,
        fixed,
        violation,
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
