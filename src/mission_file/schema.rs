//! The serde form of a mission file (design.md §4): what the TOML/JSON text holds, before
//! defaults are filled in.

use planner::{Degrees, Model, Objective};
use serde::{Deserialize, Serialize};

/// The degrees of the reference polynomials (17)/(18), as written in files.
#[derive(Serialize, Deserialize, Clone, Copy, Debug, PartialEq, Eq)]
pub enum DegreesName {
    /// z, yaw of degree 3; x, y of degree 7.
    #[serde(rename = "3/7")]
    D3_7,
    /// z, yaw of degree 5; x, y of degree 9.
    #[serde(rename = "5/9")]
    D5_9,
}

/// The planning model, as written in files.
#[derive(Serialize, Deserialize, Clone, Copy, Debug, PartialEq, Eq)]
pub enum ModelName {
    /// Model (6) with the inputs (28).
    #[serde(rename = "hover")]
    Hover,
    /// Model (5) with the inputs (19)-(21).
    #[serde(rename = "small-angle")]
    SmallAngle,
}

/// The objective, as written in files: `"time"`, `"energy"` or `{ weighted = alpha }`.
#[derive(Serialize, Deserialize, Clone, Copy, Debug, PartialEq)]
#[serde(rename_all = "lowercase")]
pub enum ObjectiveSpec {
    /// Minimal time (29)/(32)/(47).
    Time,
    /// Minimal energy (39).
    Energy,
    /// `alpha t_f + (1 - alpha) J` of (40).
    Weighted(f64),
}

impl From<Degrees> for DegreesName {
    fn from(d: Degrees) -> Self {
        match d {
            Degrees::D3_7 => DegreesName::D3_7,
            Degrees::D5_9 => DegreesName::D5_9,
        }
    }
}

impl From<DegreesName> for Degrees {
    fn from(d: DegreesName) -> Self {
        match d {
            DegreesName::D3_7 => Degrees::D3_7,
            DegreesName::D5_9 => Degrees::D5_9,
        }
    }
}

impl From<Model> for ModelName {
    fn from(m: Model) -> Self {
        match m {
            Model::Hover => ModelName::Hover,
            Model::SmallAngle => ModelName::SmallAngle,
        }
    }
}

impl From<ModelName> for Model {
    fn from(m: ModelName) -> Self {
        match m {
            ModelName::Hover => Model::Hover,
            ModelName::SmallAngle => Model::SmallAngle,
        }
    }
}

impl From<Objective> for ObjectiveSpec {
    fn from(o: Objective) -> Self {
        match o {
            Objective::Time => ObjectiveSpec::Time,
            Objective::Energy => ObjectiveSpec::Energy,
            Objective::Weighted(a) => ObjectiveSpec::Weighted(a),
        }
    }
}

impl From<ObjectiveSpec> for Objective {
    fn from(o: ObjectiveSpec) -> Self {
        match o {
            ObjectiveSpec::Time => Objective::Time,
            ObjectiveSpec::Energy => Objective::Energy,
            ObjectiveSpec::Weighted(a) => Objective::Weighted(a),
        }
    }
}

/// `[vehicle]`: the quadrotor's parameters; each left out takes the paper's value.
#[derive(Serialize, Deserialize, Clone, Debug, PartialEq, Default)]
#[serde(deny_unknown_fields)]
pub struct VehicleFile {
    /// `m`, kg.
    #[serde(default, skip_serializing_if = "Option::is_none")]
    pub mass: Option<f64>,
    /// `l`, m.
    #[serde(default, skip_serializing_if = "Option::is_none")]
    pub arm: Option<f64>,
    /// `(J1, J2, J3)`, kg m^2: exactly 3 entries.
    #[serde(default, skip_serializing_if = "Option::is_none")]
    pub inertia: Option<Vec<f64>>,
    /// `C` of (2).
    #[serde(default, skip_serializing_if = "Option::is_none")]
    pub yaw_moment: Option<f64>,
    /// `T_max`, N per rotor.
    #[serde(default, skip_serializing_if = "Option::is_none")]
    pub thrust_max: Option<f64>,
    /// `g`, m/s^2.
    #[serde(default, skip_serializing_if = "Option::is_none")]
    pub gravity: Option<f64>,
    /// Drag `k1..k6` of model (1): exactly 6 entries. Scenarios only (the simulated plant);
    /// a mission file refuses it, the planning models (5)/(6) have no drag.
    #[serde(default, skip_serializing_if = "Option::is_none")]
    pub drag: Option<Vec<f64>>,
}

/// `[start]` / `[goal]` / `[[waypoints]]`: each flat output as its value then its time
/// derivatives, and for a waypoint or the goal the optional fixed duration of the leg that
/// ends there.
#[derive(Serialize, Deserialize, Clone, Debug, PartialEq, Default)]
#[serde(deny_unknown_fields)]
pub struct StateFile {
    /// F2 = x, up to 5 entries.
    #[serde(default, skip_serializing_if = "Option::is_none")]
    pub x: Option<Vec<f64>>,
    /// F3 = y, up to 5 entries.
    #[serde(default, skip_serializing_if = "Option::is_none")]
    pub y: Option<Vec<f64>>,
    /// F1 = z, up to 3 entries.
    #[serde(default, skip_serializing_if = "Option::is_none")]
    pub z: Option<Vec<f64>>,
    /// F4 = yaw (rad), up to 3 entries.
    #[serde(default, skip_serializing_if = "Option::is_none")]
    pub yaw: Option<Vec<f64>>,
    /// The duration of the leg ending here, s (waypoints and goal; refused for the start).
    /// Without it the leg is optimised for the mission's objective.
    #[serde(default, skip_serializing_if = "Option::is_none")]
    pub duration: Option<f64>,
}

/// `[limits]`: the bounds (29)/(32)/(47).
#[derive(Serialize, Deserialize, Clone, Debug, PartialEq, Default)]
#[serde(deny_unknown_fields)]
pub struct LimitsFile {
    /// `rho`.
    #[serde(default, skip_serializing_if = "Option::is_none")]
    pub margin: Option<f64>,
    /// `delta_i` of each rotor: exactly 4 entries.
    #[serde(default, skip_serializing_if = "Option::is_none")]
    pub loss: Option<Vec<f64>>,
    /// Bound on `|theta*|` (32), rad.
    #[serde(default, skip_serializing_if = "Option::is_none")]
    pub pitch_max: Option<f64>,
    /// Bound on `|phi*|` (32), rad.
    #[serde(default, skip_serializing_if = "Option::is_none")]
    pub roll_max: Option<f64>,
    /// Rotor numbers (1 to 4) whose upper thrust bound is left out ([`Limits::skip_upper`]).
    #[serde(default, skip_serializing_if = "Option::is_none")]
    pub ignore_upper: Option<Vec<i64>>,
}

/// A mission file as written: the serde form of [`Mission`].
#[derive(Serialize, Deserialize, Clone, Debug, PartialEq)]
#[serde(deny_unknown_fields)]
pub struct MissionFile {
    /// `"5/9"` (default) or `"3/7"`.
    #[serde(default, skip_serializing_if = "Option::is_none")]
    pub degrees: Option<DegreesName>,
    /// `"hover"` (default) or `"small-angle"`.
    #[serde(default, skip_serializing_if = "Option::is_none")]
    pub model: Option<ModelName>,
    /// `"time"` (default), `"energy"` or `{ weighted = alpha }`.
    #[serde(default, skip_serializing_if = "Option::is_none")]
    pub objective: Option<ObjectiveSpec>,
    /// Largest `t_f` searched, s (default 1000).
    #[serde(default, skip_serializing_if = "Option::is_none")]
    pub horizon: Option<f64>,
    /// The vehicle (default: the paper's).
    #[serde(default, skip_serializing_if = "Option::is_none")]
    pub vehicle: Option<VehicleFile>,
    /// The state at `t0 = 0` (default: at rest at the origin, yaw 0).
    #[serde(default, skip_serializing_if = "Option::is_none")]
    pub start: Option<StateFile>,
    /// Intermediate full flat states visited in order between start and goal.
    #[serde(default, skip_serializing_if = "Option::is_none")]
    pub waypoints: Option<Vec<StateFile>>,
    /// The state at `t_f`: the one required table.
    pub goal: StateFile,
    /// The bounds (default: margin 0.1, no loss, no angle bounds).
    #[serde(default, skip_serializing_if = "Option::is_none")]
    pub limits: Option<LimitsFile>,
}
