//! Schema to planner types and back: defaults filled in, list lengths and rotor numbers
//! checked; the numbers themselves are left to the planner.

use planner::{Degrees, FlatState, Limits, Mission, Model, Objective, Route, Vehicle, Waypoint};

use super::{LimitsFile, MissionFile, MissionFileError, StateFile, VehicleFile};

/// A mission file's content: the mission (start, goal, vehicle, limits, objective) and the
/// waypoints between start and goal; one leg without waypoints.
#[derive(Clone, Debug, PartialEq)]
pub struct MissionRoute {
    /// The mission: `start` and `goal` are the route's ends.
    pub mission: Mission,
    /// The states visited in order between start and goal.
    pub waypoints: Vec<Waypoint>,
    /// `goal.duration`: the fixed duration of the last leg, s.
    pub goal_duration: Option<f64>,
}

impl MissionRoute {
    /// The planner's view of it.
    pub fn route(&self) -> Route<'_> {
        Route {
            mission: &self.mission,
            waypoints: &self.waypoints,
            goal_duration: self.goal_duration,
        }
    }

    /// Number of legs (`waypoints.len() + 1`).
    pub fn legs(&self) -> usize {
        self.waypoints.len() + 1
    }
}

impl VehicleFile {
    /// The planner's vehicle: the paper's values where left out; `inertia` must have 3
    /// entries. `drag` is left to [`VehicleFile::drag`].
    pub fn to_vehicle(&self) -> Result<Vehicle, MissionFileError> {
        let mut vehicle = Vehicle::default();
        set(&mut vehicle.mass, self.mass);
        set(&mut vehicle.arm, self.arm);
        if let Some(j) = &self.inertia {
            vehicle.inertia = fixed("vehicle.inertia", j)?;
        }
        set(&mut vehicle.yaw_moment, self.yaw_moment);
        set(&mut vehicle.thrust_max, self.thrust_max);
        set(&mut vehicle.gravity, self.gravity);
        Ok(vehicle)
    }

    /// The drag `k1..k6` of model (1), if given: exactly 6 entries.
    pub fn drag(&self) -> Result<Option<[f64; 6]>, MissionFileError> {
        self.drag
            .as_deref()
            .map(|d| fixed("vehicle.drag", d))
            .transpose()
    }
}

impl MissionFile {
    /// Convert to a [`MissionRoute`], filling in the defaults and checking list lengths and
    /// rotor numbers. The numbers themselves are left to the planner.
    pub fn to_route(&self) -> Result<MissionRoute, MissionFileError> {
        let defaults = Mission::default();
        let degrees = self.degrees.map_or(defaults.degrees, Degrees::from);
        let model = self.model.map_or(defaults.model, Model::from);
        let objective = self.objective.map_or(defaults.objective, Objective::from);

        let vehicle = match &self.vehicle {
            Some(v) if v.drag.is_some() => {
                return Err(MissionFileError::NotAllowed {
                    field: "vehicle.drag".to_string(),
                    reason: "the planning models (5)/(6) have no drag; give it in a scenario's [vehicle] for `quadplan simulate`",
                })
            }
            Some(v) => v.to_vehicle()?,
            None => Vehicle::default(),
        };

        let start = match &self.start {
            Some(s) if s.duration.is_some() => {
                return Err(MissionFileError::NotAllowed {
                    field: "start.duration".to_string(),
                    reason:
                        "no leg ends at the start; a duration belongs to a waypoint or the goal",
                })
            }
            Some(s) => state("start", s, degrees)?,
            None => FlatState::default(),
        };
        let goal = state("goal", &self.goal, degrees)?;
        let waypoints = self
            .waypoints
            .iter()
            .flatten()
            .enumerate()
            .map(|(i, w)| {
                Ok(Waypoint {
                    state: state(&format!("waypoints[{i}]"), w, degrees)?,
                    duration: w.duration,
                })
            })
            .collect::<Result<Vec<_>, MissionFileError>>()?;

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

        let mission = Mission {
            degrees,
            model,
            objective,
            vehicle,
            start,
            goal,
            limits,
            horizon: self.horizon.unwrap_or(defaults.horizon),
        };
        Ok(MissionRoute {
            mission,
            waypoints,
            goal_duration: self.goal.duration,
        })
    }

    /// Convert a one-leg mission file (no waypoints, no `goal.duration`) to a [`Mission`];
    /// see [`MissionFile::to_route`] for the general case.
    pub fn to_mission(&self) -> Result<Mission, MissionFileError> {
        let route = self.to_route()?;
        if !route.waypoints.is_empty() || route.goal_duration.is_some() {
            return Err(MissionFileError::NotAllowed {
                field: if route.waypoints.is_empty() {
                    "goal.duration"
                } else {
                    "waypoints"
                }
                .to_string(),
                reason: "a route, not a single mission: read it with parse_route_toml / parse_route_json",
            });
        }
        Ok(route.mission)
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
        waypoints: None,
        vehicle: Some(VehicleFile {
            mass: Some(v.mass),
            arm: Some(v.arm),
            inertia: Some(v.inertia.to_vec()),
            yaw_moment: Some(v.yaw_moment),
            thrust_max: Some(v.thrust_max),
            gravity: Some(v.gravity),
            drag: None,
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
        duration: None,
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
    fn trimmed_keeps_value_and_nan() {
        assert_eq!(trimmed(&[0.0, 0.0, 0.0]), vec![0.0]);
        assert_eq!(trimmed(&[1.0, 2.0, 0.0]), vec![1.0, 2.0]);
        assert!(trimmed(&[0.0, f64::NAN])[1].is_nan());
    }
}
