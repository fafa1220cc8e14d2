//! `quadplan.Mission`, and the decoding of a mission dict through the root crate's mission
//! file schema (`quadplan::mission_file`): a dict is exactly the JSON form of a TOML file,
//! waypoints included (a `MissionRoute`).

use std::path::PathBuf;

use planner::{Degrees, Mission};
use pyo3::prelude::*;
use pyo3::types::{PyDict, PyTuple, PyType};
use quadplan::mission_file::MissionRoute;
use quadplan::mission_file::{self, MissionFile};
use serde::Deserialize;

use crate::errors::Failure;
use crate::pyde::PyDe;

/// A planning problem: the mission-file schema (design.md section 4) as a Python object.
///
/// Build it from a dict in the JSON form of a TOML mission file, or from keyword arguments::
///
///     m = quadplan.Mission({"goal": {"x": [20], "y": [30], "z": [4]}})
///     m = quadplan.Mission(goal={"x": [20], "y": [30], "z": [4]}, degrees="3/7")
///
/// Every field is optional but `goal`; what is left out takes the paper's value (its vehicle,
/// degrees 5/9, the hover model (6), minimal time, margin 0.1, horizon 1000 s). `waypoints`
/// (a list of states, each with an optional `duration` of the leg ending there) make a
/// multi-leg mission; `goal.duration` fixes the last leg. A Mission is immutable, compares
/// by value and pickles.
#[pyclass(module = "quadplan", name = "Mission", frozen, eq)]
#[derive(Clone, PartialEq)]
pub struct PyMission {
    /// The decoded mission and its waypoints.
    pub inner: MissionRoute,
}

/// The mission `obj` describes: a `Mission`, or a dict (any mapping) in the file schema.
pub fn mission_of(obj: &Bound<'_, PyAny>) -> Result<MissionRoute, Failure> {
    if let Ok(m) = obj.cast::<PyMission>() {
        return Ok(m.get().inner.clone());
    }
    decode(obj)
}

/// Decode a dict through the file schema, then fill in the defaults.
fn decode(obj: &Bound<'_, PyAny>) -> Result<MissionRoute, Failure> {
    if !obj.is_instance_of::<PyDict>() && obj.cast::<pyo3::types::PyMapping>().is_err() {
        let type_name = obj
            .get_type()
            .name()
            .map_or_else(|_| "?".to_string(), |n| n.to_string());
        return Err(Failure::input(
            None,
            "malformed",
            format!("a mission must be a dict or a quadplan.Mission, got {type_name}"),
        ));
    }
    // Without path tracking first (it costs more than the decoding); again with it, for
    // the message, when that fails.
    let file = match MissionFile::deserialize(PyDe(obj)) {
        Ok(f) => f,
        Err(_) => mission_file::decode(PyDe(obj))?,
    };
    Ok(file.to_route()?)
}

fn raise<T>(py: Python<'_>, r: Result<T, Failure>) -> PyResult<T> {
    r.map_err(|f| f.to_pyerr(py))
}

impl PyMission {
    /// The dict form of `m` (every field written out).
    pub fn dict_of<'py>(py: Python<'py>, m: &MissionRoute) -> PyResult<Bound<'py, PyAny>> {
        Ok(pythonize::pythonize(py, &mission_file::to_route_file(m))?)
    }

    /// A one-leg mission.
    pub fn one_leg(mission: Mission) -> Self {
        PyMission {
            inner: MissionRoute {
                mission,
                waypoints: Vec::new(),
                goal_duration: None,
            },
        }
    }
}

#[pymethods]
impl PyMission {
    /// Mission(mission=None, /, **fields)
    ///
    /// `mission` is a dict in the mission-file schema (or a Mission, copied); without it the
    /// keyword arguments are the dict's entries. Raises InputError for a malformed mission.
    #[new]
    #[pyo3(signature = (mission = None, /, **fields))]
    fn new(
        py: Python<'_>,
        mission: Option<&Bound<'_, PyAny>>,
        fields: Option<&Bound<'_, PyDict>>,
    ) -> PyResult<Self> {
        let fields = fields.filter(|f| !f.is_empty());
        let inner = match (mission, fields) {
            (Some(m), None) => raise(py, mission_of(m))?,
            (None, Some(f)) => raise(py, decode(f.as_any()))?,
            (None, None) => raise(py, decode(PyDict::new(py).as_any()))?,
            (Some(_), Some(_)) => {
                return Err(Failure::input(
                    None,
                    "malformed",
                    "give the mission as a dict or as keyword arguments, not both".to_string(),
                )
                .to_pyerr(py))
            }
        };
        Ok(PyMission { inner })
    }

    /// Mission.from_dict(d) -> Mission
    ///
    /// The mission of a dict in the mission-file schema (the JSON form of the TOML file).
    /// Raises InputError naming the field for a malformed one.
    #[staticmethod]
    fn from_dict(py: Python<'_>, d: &Bound<'_, PyAny>) -> PyResult<Self> {
        Ok(PyMission {
            inner: raise(py, decode(d))?,
        })
    }

    /// Mission.from_toml(text) -> Mission
    ///
    /// Parse the text of a TOML mission file.
    #[staticmethod]
    fn from_toml(py: Python<'_>, text: &str) -> PyResult<Self> {
        let inner = raise(
            py,
            mission_file::parse_route_toml(text).map_err(Failure::from),
        )?;
        Ok(PyMission { inner })
    }

    /// Mission.from_json(text) -> Mission
    ///
    /// Parse one JSON mission (a line of a `quadplan plan --jsonl` batch).
    #[staticmethod]
    fn from_json(py: Python<'_>, text: &str) -> PyResult<Self> {
        let inner = raise(
            py,
            mission_file::parse_route_json(text).map_err(Failure::from),
        )?;
        Ok(PyMission { inner })
    }

    /// Mission.table_i(degrees="5/9") -> Mission
    ///
    /// The paper's Table I mission: rest to rest from the origin to (x, y, z) = (20, 30, 4),
    /// margin 0.1, degrees "5/9" or "3/7".
    #[staticmethod]
    #[pyo3(signature = (degrees = "5/9"))]
    fn table_i(py: Python<'_>, degrees: &str) -> PyResult<Self> {
        let d = match degrees {
            "5/9" => Degrees::D5_9,
            "3/7" => Degrees::D3_7,
            other => {
                return Err(Failure::input(
                    Some("degrees"),
                    "malformed",
                    format!("degrees must be \"5/9\" or \"3/7\", got {other:?}"),
                )
                .to_pyerr(py))
            }
        };
        Ok(PyMission::one_leg(Mission::table_i(d)))
    }

    /// The number of legs: waypoints + 1.
    #[getter]
    fn legs(&self) -> usize {
        self.inner.legs()
    }

    /// to_dict() -> dict
    ///
    /// The dict form, every field written out (state lists without trailing zeros);
    /// `Mission.from_dict(m.to_dict()) == m`.
    fn to_dict<'py>(&self, py: Python<'py>) -> PyResult<Bound<'py, PyAny>> {
        Self::dict_of(py, &self.inner)
    }

    /// to_toml() -> str
    ///
    /// The mission as the text of a TOML mission file.
    fn to_toml(&self) -> PyResult<String> {
        toml::to_string(&mission_file::to_route_file(&self.inner))
            .map_err(|e| pyo3::exceptions::PyValueError::new_err(e.to_string()))
    }

    /// to_json() -> str
    ///
    /// The mission as one line of JSON (as `quadplan plan --jsonl` reads it). Raises
    /// ValueError for a mission holding NaN or infinities, which JSON cannot write.
    fn to_json(&self) -> PyResult<String> {
        let v = serde_json::to_value(mission_file::to_route_file(&self.inner))
            .map_err(|e| pyo3::exceptions::PyValueError::new_err(e.to_string()))?;
        if has_null_number(&v) {
            return Err(pyo3::exceptions::PyValueError::new_err(
                "the mission holds NaN or an infinity, which JSON cannot write",
            ));
        }
        Ok(v.to_string())
    }

    fn __repr__(&self, py: Python<'_>) -> PyResult<String> {
        Ok(format!("Mission({})", self.to_dict(py)?.repr()?))
    }

    /// Pickle support: rebuilt from its dict.
    fn __reduce__<'py>(
        slf: &Bound<'py, Self>,
    ) -> PyResult<(Bound<'py, PyType>, Bound<'py, PyTuple>)> {
        let py = slf.py();
        let d = Self::dict_of(py, &slf.get().inner)?;
        Ok((py.get_type::<PyMission>(), PyTuple::new(py, [d])?))
    }
}

/// serde_json writes a non-finite float as `null`: a `null` inside a number list (or where a
/// number belongs) means the mission cannot be written as JSON.
fn has_null_number(v: &serde_json::Value) -> bool {
    match v {
        serde_json::Value::Array(a) => a.iter().any(|x| x.is_null() || has_null_number(x)),
        serde_json::Value::Object(o) => o.values().any(|x| x.is_null() || has_null_number(x)),
        _ => false,
    }
}

/// load_mission(path) -> Mission
///
/// Read a mission file: TOML (design.md section 4), or one JSON object if the name ends in
/// `.json`. Raises InputError (message prefixed with the path) for a malformed file and
/// OSError if it cannot be read.
#[pyfunction]
pub fn load_mission(py: Python<'_>, path: PathBuf) -> PyResult<PyMission> {
    let text = std::fs::read_to_string(&path)?;
    let json = path.extension().is_some_and(|e| e == "json");
    let parsed = if json {
        mission_file::parse_route_json(&text)
    } else {
        mission_file::parse_route_toml(&text)
    };
    match parsed {
        Ok(inner) => Ok(PyMission { inner }),
        Err(e) => {
            let mut f = Failure::from(e);
            f.message = format!("{}: {}", path.display(), f.message);
            Err(f.to_pyerr(py))
        }
    }
}
