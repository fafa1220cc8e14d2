//! Mission files: the on-disk (TOML) and batch (JSON) form of a [`planner::Mission`]
//! (design.md §4).
//!
//! Every field is optional but `goal`; what is left out takes the paper's value (the
//! vehicle of its ref. \[18\], 5/9 polynomials, the hover model (6), minimal time (29),
//! margin `rho = 0.1`, no loss, horizon 1000 s).
//!
//! ```toml
//! degrees = "5/9"          # or "3/7"
//! model = "hover"          # "hover" = model (6), "small-angle" = model (5)
//! objective = "time"       # "time" (29) | "energy" (39) | { weighted = 0.5 } (40)
//! horizon = 1000.0         # largest t_f searched, s
//!
//! [vehicle]
//! mass = 2.0
//! arm = 0.2
//! inertia = [1.25, 1.25, 2.5]
//! yaw_moment = 1.0         # C of (2)
//! thrust_max = 8.0         # N, per rotor
//! gravity = 9.8
//!
//! [start]                  # value then derivatives; missing entries are 0
//! x = [0.0]
//!
//! [goal]
//! x = [20.0]
//! y = [30.0]
//! z = [4.0]
//!
//! [limits]
//! margin = 0.1             # rho of (29)
//! loss = [0.0, 0.0, 0.0, 0.25]   # delta_i of (41)/(47)
//! pitch_max = 0.3          # rad, (32)
//! roll_max = 0.3
//! ignore_upper = [2]       # rotor numbers (1..4) whose upper bound is left out
//! ```
//!
//! This layer checks the shape of the file (field names, types, list lengths, rotor
//! numbers); the numbers themselves (NaN, infinities, ranges, derivatives the chosen
//! degrees cannot impose) are checked by the planner, whose [`planner::PlanError`] names
//! the field the same way. A list may be as long as a [`FlatState`] holds (x, y: value and
//! 4 derivatives; z, yaw: value and 2 derivatives); under 3/7 the entries beyond what the
//! degrees carry must be 0, which the planner checks
//! ([`planner::PlanError::TooManyDerivatives`]).
//!
//! ```
//! let m = quadplan::mission_file::parse_toml("[goal]\nx = [20.0]\ny = [30.0]\nz = [4.0]\n")
//!     .unwrap();
//! assert_eq!(m, planner::Mission::table_i(planner::Degrees::D5_9));
//! ```

use core::fmt;

use planner::{Degrees, FlatState, Limits, Mission, Model, Objective, Vehicle};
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
}

/// `[start]` / `[goal]`: each flat output as its value then its time derivatives.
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
    /// The state at `t_f`: the one required table.
    pub goal: StateFile,
    /// The bounds (default: margin 0.1, no loss, no angle bounds).
    #[serde(default, skip_serializing_if = "Option::is_none")]
    pub limits: Option<LimitsFile>,
}

/// The text format a mission came in.
#[derive(Clone, Copy, Debug, PartialEq, Eq)]
pub enum Format {
    /// A `.toml` mission file.
    Toml,
    /// One JSON object (a line of a `--jsonl` batch).
    Json,
    /// An in-memory value of another serde data format (a Python dict, see [`decode`]).
    Value,
}

impl Format {
    fn name(self) -> &'static str {
        match self {
            Format::Toml => "TOML",
            Format::Json => "JSON",
            Format::Value => "mission",
        }
    }
}

/// Why a mission file does not describe a mission. `Display` is one line naming the field,
/// the value and the bound.
#[derive(Clone, Debug, PartialEq)]
pub enum MissionFileError {
    /// The text does not decode: malformed TOML/JSON, an unknown or missing field, a value of
    /// the wrong type or an unknown name (`degrees = "5/8"`).
    Decode {
        /// TOML or JSON.
        format: Format,
        /// Where in the mission the error is (`"limits.margin"`); empty at the top level.
        path: String,
        /// 1-based line of the text, when known.
        line: Option<usize>,
        /// 1-based column of the text, when known.
        column: Option<usize>,
        /// The decoder's message (`unknown field `foo`, expected one of ...`).
        message: String,
    },
    /// A flat output's list is longer than the degrees can carry.
    TooManyEntries {
        /// `"start.x"`, `"goal.z"` ...
        field: String,
        /// The number of entries given.
        len: usize,
        /// The mission's degrees.
        degrees: Degrees,
        /// The highest derivative the file accepts for that output.
        max_order: usize,
    },
    /// A fixed-length list (`vehicle.inertia`, `limits.loss`) has the wrong length.
    WrongLength {
        /// The field.
        field: &'static str,
        /// Entries required.
        expected: usize,
        /// Entries given.
        len: usize,
    },
    /// `limits.ignore_upper` names a rotor that does not exist.
    RotorNumber {
        /// The number given.
        value: i64,
    },
}

impl fmt::Display for MissionFileError {
    fn fmt(&self, f: &mut fmt::Formatter<'_>) -> fmt::Result {
        match self {
            MissionFileError::Decode {
                format,
                path,
                line,
                column,
                message,
            } => {
                // One line: the decoders' messages may span several.
                let message = one_line(message);
                if path.is_empty() && message.starts_with("missing field") {
                    return write!(f, "mission: {message}");
                }
                if path.is_empty() {
                    write!(f, "malformed {}", format.name())?;
                    match (line, column) {
                        (Some(l), Some(c)) => write!(f, " at line {l}, column {c}")?,
                        (Some(l), None) => write!(f, " at line {l}")?,
                        _ => {}
                    }
                    return write!(f, ": {message}");
                }
                write!(f, "{path}")?;
                match (line, column) {
                    (Some(l), Some(c)) => write!(f, " (line {l}, column {c})")?,
                    (Some(l), None) => write!(f, " (line {l})")?,
                    _ => {}
                }
                write!(f, ": {message}")
            }
            MissionFileError::TooManyEntries {
                field,
                len,
                degrees,
                max_order,
            } => {
                let output = field.rsplit('.').next().unwrap_or(field);
                write!(
                    f,
                    "{field} has {len} entries, but degrees {} carry {output} up to derivative {max_order} ({} entries)",
                    degrees.name(),
                    max_order + 1
                )
            }
            MissionFileError::WrongLength {
                field,
                expected,
                len,
            } => write!(f, "{field} must have {expected} entries, got {len}"),
            MissionFileError::RotorNumber { value } => write!(
                f,
                "limits.ignore_upper contains {value}, but the rotors are numbered 1 to 4"
            ),
        }
    }
}

impl std::error::Error for MissionFileError {}

/// The lines of a decoder's message joined with "; ".
fn one_line(message: &str) -> String {
    let parts: Vec<&str> = message
        .lines()
        .map(str::trim)
        .filter(|l| !l.is_empty())
        .collect();
    parts.join("; ")
}

/// Parse a TOML mission file into a [`Mission`].
///
/// TOML can write `nan` and `inf`; they are passed on, and the planner refuses them with
/// [`planner::PlanError::InvalidInput`].
pub fn parse_toml(text: &str) -> Result<Mission, MissionFileError> {
    decode_toml(text)?.to_mission()
}

/// Parse one JSON mission (the same structure as the TOML file) into a [`Mission`].
pub fn parse_json(text: &str) -> Result<Mission, MissionFileError> {
    decode_json(text)?.to_mission()
}

/// Decode a TOML mission file without converting it.
pub fn decode_toml(text: &str) -> Result<MissionFile, MissionFileError> {
    let de = toml::Deserializer::new(text);
    serde_path_to_error::deserialize(de).map_err(|e| {
        let path = path_string(e.path());
        let inner = e.into_inner();
        let (line, column) = match inner.span() {
            Some(span) => {
                let (l, c) = line_column(text, span.start);
                (Some(l), Some(c))
            }
            None => (None, None),
        };
        MissionFileError::Decode {
            format: Format::Toml,
            path,
            line,
            column,
            message: inner.message().to_string(),
        }
    })
}

/// Decode one JSON mission without converting it.
pub fn decode_json(text: &str) -> Result<MissionFile, MissionFileError> {
    let mut de = serde_json::Deserializer::from_str(text);
    let file: MissionFile = serde_path_to_error::deserialize(&mut de).map_err(|e| {
        let path = path_string(e.path());
        let inner = e.into_inner();
        // At the end of the text, or inside an unnamed place, the path means nothing.
        let path = if inner.is_eof() || path.contains('?') {
            String::new()
        } else {
            path
        };
        json_error(path, inner)
    })?;
    de.end().map_err(|e| json_error(String::new(), e))?;
    Ok(file)
}

/// Decode a mission from any serde deserializer, e.g. a Python dict (the Python package
/// decodes through this, so its dicts follow the file schema exactly). Errors name the path
/// of the failing field as for TOML and JSON, without a line.
pub fn decode<'de, D>(de: D) -> Result<MissionFile, MissionFileError>
where
    D: serde::Deserializer<'de>,
    D::Error: fmt::Display,
{
    serde_path_to_error::deserialize(de).map_err(|e| {
        let path = path_string(e.path());
        // Inside an unnamed place (a key that is not a string) the path means nothing.
        let path = if path.contains('?') {
            String::new()
        } else {
            path
        };
        MissionFileError::Decode {
            format: Format::Value,
            path,
            line: None,
            column: None,
            message: e.into_inner().to_string(),
        }
    })
}

fn json_error(path: String, e: serde_json::Error) -> MissionFileError {
    // serde_json's Display appends " at line L column C"; keep the bare message.
    let full = e.to_string();
    let message = match full.rfind(" at line ") {
        Some(i) if e.line() > 0 => full[..i].to_string(),
        _ => full,
    };
    let known = e.line() > 0;
    MissionFileError::Decode {
        format: Format::Json,
        path,
        line: known.then_some(e.line()),
        column: known.then_some(e.column()),
        message,
    }
}

/// `a.b[2].c` without the leading `.` serde_path_to_error gives the root.
fn path_string(path: &serde_path_to_error::Path) -> String {
    let s = path.to_string();
    if s == "." {
        String::new()
    } else {
        s
    }
}

/// 1-based line and column (in characters) of byte offset `at` of `text`.
fn line_column(text: &str, at: usize) -> (usize, usize) {
    let at = at.min(text.len());
    let before = text.get(..at).unwrap_or(text);
    let line = before.matches('\n').count() + 1;
    let column = before.rsplit('\n').next().map_or(0, |l| l.chars().count()) + 1;
    (line, column)
}

impl MissionFile {
    /// Convert to a [`Mission`], filling in the defaults and checking list lengths and rotor
    /// numbers. The numbers themselves are left to the planner.
    pub fn to_mission(&self) -> Result<Mission, MissionFileError> {
        let defaults = Mission::default();
        let degrees = self.degrees.map_or(defaults.degrees, Degrees::from);
        let model = self.model.map_or(defaults.model, Model::from);
        let objective = self.objective.map_or(defaults.objective, Objective::from);

        let mut vehicle = Vehicle::default();
        if let Some(v) = &self.vehicle {
            set(&mut vehicle.mass, v.mass);
            set(&mut vehicle.arm, v.arm);
            if let Some(j) = &v.inertia {
                vehicle.inertia = fixed("vehicle.inertia", j)?;
            }
            set(&mut vehicle.yaw_moment, v.yaw_moment);
            set(&mut vehicle.thrust_max, v.thrust_max);
            set(&mut vehicle.gravity, v.gravity);
        }

        let start = match &self.start {
            Some(s) => state("start", s, degrees)?,
            None => FlatState::default(),
        };
        let goal = state("goal", &self.goal, degrees)?;

        let mut limits = Limits::default();
        if let Some(l) = &self.limits {
            set(&mut limits.margin, l.margin);
            if let Some(loss) = &l.loss {
                limits.loss = fixed("limits.loss", loss)?;
            }
            limits.pitch_max = l.pitch_max;
            limits.roll_max = l.roll_max;
            for &rotor in l.ignore_upper.iter().flatten() {
                if !(1..=4).contains(&rotor) {
                    return Err(MissionFileError::RotorNumber { value: rotor });
                }
                limits.skip_upper[(rotor - 1) as usize] = true;
            }
        }

        Ok(Mission {
            degrees,
            model,
            objective,
            vehicle,
            start,
            goal,
            limits,
            horizon: self.horizon.unwrap_or(defaults.horizon),
        })
    }
}

fn set(target: &mut f64, value: Option<f64>) {
    if let Some(v) = value {
        *target = v;
    }
}

fn fixed<const N: usize>(field: &'static str, v: &[f64]) -> Result<[f64; N], MissionFileError> {
    v.try_into().map_err(|_| MissionFileError::WrongLength {
        field,
        expected: N,
        len: v.len(),
    })
}

/// One `[start]`/`[goal]` table: missing entries are 0.
fn state(table: &str, s: &StateFile, degrees: Degrees) -> Result<FlatState, MissionFileError> {
    let mut out = FlatState::default();
    fill(table, "x", &s.x, &mut out.x, degrees, degrees.k_xy())?;
    fill(table, "y", &s.y, &mut out.y, degrees, degrees.k_xy())?;
    fill(table, "z", &s.z, &mut out.z, degrees, degrees.k_z())?;
    fill(table, "yaw", &s.yaw, &mut out.yaw, degrees, degrees.k_z())?;
    Ok(out)
}

/// Copy a list into a state array. The file refuses lists longer than the state holds;
/// shorter ones, and under 3/7 nonzero entries beyond `k` (refused by the planner), pass.
fn fill<const N: usize>(
    table: &str,
    output: &str,
    given: &Option<Vec<f64>>,
    target: &mut [f64; N],
    degrees: Degrees,
    k: usize,
) -> Result<(), MissionFileError> {
    let Some(v) = given else { return Ok(()) };
    if v.len() > N {
        return Err(MissionFileError::TooManyEntries {
            field: format!("{table}.{output}"),
            len: v.len(),
            degrees,
            max_order: k,
        });
    }
    target[..v.len()].copy_from_slice(v);
    Ok(())
}

/// The file form of `mission`, every field written out (lists without trailing zeros).
/// `parse_toml(&toml::to_string(&to_file(&m))?) == Ok(m)` and likewise for JSON (for finite
/// numbers: JSON has no NaN).
pub fn to_file(mission: &Mission) -> MissionFile {
    let v = &mission.vehicle;
    let l = &mission.limits;
    let ignore: Vec<i64> = (0..4)
        .filter(|&i| l.skip_upper[i])
        .map(|i| i as i64 + 1)
        .collect();
    MissionFile {
        degrees: Some(mission.degrees.into()),
        model: Some(mission.model.into()),
        objective: Some(mission.objective.into()),
        horizon: Some(mission.horizon),
        vehicle: Some(VehicleFile {
            mass: Some(v.mass),
            arm: Some(v.arm),
            inertia: Some(v.inertia.to_vec()),
            yaw_moment: Some(v.yaw_moment),
            thrust_max: Some(v.thrust_max),
            gravity: Some(v.gravity),
        }),
        start: Some(state_file(&mission.start)),
        goal: state_file(&mission.goal),
        limits: Some(LimitsFile {
            margin: Some(l.margin),
            loss: Some(l.loss.to_vec()),
            pitch_max: l.pitch_max,
            roll_max: l.roll_max,
            ignore_upper: (!ignore.is_empty()).then_some(ignore),
        }),
    }
}

fn state_file(s: &FlatState) -> StateFile {
    StateFile {
        x: Some(trimmed(&s.x)),
        y: Some(trimmed(&s.y)),
        z: Some(trimmed(&s.z)),
        yaw: Some(trimmed(&s.yaw)),
    }
}

/// The list without trailing zeros, at least the value. NaN is not 0 and is kept.
fn trimmed(v: &[f64]) -> Vec<f64> {
    let len = v.iter().rposition(|&x| x != 0.0).map_or(1, |i| i + 1);
    v[..len].to_vec()
}

#[cfg(test)]
mod tests {
    use super::*;

    #[test]
    fn line_column_counts_from_one() {
        assert_eq!(line_column("ab\ncd", 0), (1, 1));
        assert_eq!(line_column("ab\ncd", 4), (2, 2));
        assert_eq!(line_column("ab", 99), (1, 3));
    }

    #[test]
    fn trimmed_keeps_value_and_nan() {
        assert_eq!(trimmed(&[0.0, 0.0, 0.0]), vec![0.0]);
        assert_eq!(trimmed(&[1.0, 2.0, 0.0]), vec![1.0, 2.0]);
        assert!(trimmed(&[0.0, f64::NAN])[1].is_nan());
    }
}
