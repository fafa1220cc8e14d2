//! Scenario files: a flight to simulate, in TOML (the files under `scenarios/`).
//!
//! Every field is optional except `trajectory.waypoints`; units SI, angles in rad, rotors
//! numbered 1..4 as in the paper.
//!
//! ```toml
//! name = "V-E with accommodation and replanning"
//! description = "free text"
//! plant = "linear"          # "nonlinear" = model (1) (default), "linear" = model (6)
//! integrator = "euler"      # "euler" (the paper's ODE1, default) or "rk4"
//! step = 0.01               # s, fixed step (default 0.01)
//! duration = 15.0           # s; default: end of the (re)planned reference + `hold`
//! hold = 3.0                # s flown after the reference ends (default 3)
//! goal_tolerance = 0.05     # m, final position error counted as "goal reached" (default 0.05)
//!
//! [vehicle]                 # defaults: the paper's quadrotor (design.md)
//! mass = 2.0
//! arm = 0.2
//! inertia = [1.25, 1.25, 2.5]
//! yaw_moment = 1.0          # C
//! thrust_max = 8.0
//! gravity = 9.8
//! drag = [0.01, 0.01, 0.01, 0.012, 0.012, 0.012]   # k1..k6 of (1)
//!
//! [trajectory]              # the reference: rest-to-rest plans through the waypoints
//! degrees = "5/9"           # or "3/7"
//! model = "hover"           # planning model: "hover" (6) or "small-angle" (5)
//! margin = 0.1              # rho of (29)
//! start = { x = 0.0, y = 0.0, z = 0.0, yaw = 0.0 }
//! waypoints = [             # each: position, and `duration` (s) or none = minimal time (29)
//!   { x = 20.0, y = 30.0, z = 0.0 },
//! ]
//!
//! [initial]                 # the vehicle's start, as an offset from trajectory.start
//! offset = [0.0, 0.0, 0.0]  # m
//! yaw = 0.0                 # rad
//!
//! [controller]              # (14)-(15)
//! model = "small-angle"     # design model: "small-angle" (4) (default) or "hover" (6)
//! pole_z = 2.0              # every pole of the z channel at -2 (default), likewise:
//! pole_xy = 4.0             # x and y channels (default 4)
//! pole_yaw = 3.0            # yaw channel (default 3)
//! # or explicit poles, a real or a complex pair [re, im]: poles_xy = [-1.0, -2.0, [-1.5, 0.5]]
//!
//! [[fault]]                 # loss of effectiveness (41); repeat for more rotors
//! rotor = 4
//! loss = 0.25
//! time = 2.0
//!
//! [accommodation]           # §V-E: faulty command scaled by 1/(1 - delta)
//! time = 2.0                # default: the earliest fault time
//! loss = [0.0, 0.0, 0.0, 0.25]   # identified losses; default: the faults'
//!
//! [replan]                  # (47) from the vehicle's flat state to the last waypoint
//! time = 2.5
//! margin = 0.0              # rho of (47) (default 0)
//! loss = [0.0, 0.0, 0.0, 0.25]   # delta_i of (47); default: the accommodation's, else the faults'
//!
//! [noise]                   # band-limited white sensor noise (standard deviations)
//! seed = 1
//! sample_time = 0.01
//! position = 0.001
//! velocity = 0.001
//! angle = 0.0005
//! rate = 0.0005
//!
//! [paper]                   # the paper's numbers, quoted beside ours in the summary
//! tf = 6.81
//! replanned_tf = 10.06
//! ```

use std::path::Path;

use planner::{Degrees, FlatState, Limits, Mission, Model, Vehicle};
use serde::Deserialize;

use super::{
    Accommodation, Actuators, DesignModel, Fault, FlatnessController, Integrator, NoiseConfig,
    PlanSequence, Plant, Pole, Poles, Replan, SimConfig, SimError, SimRun, SimVehicle, Simulator,
    State, Summary, DEFAULT_DRAG,
};

/// Why a scenario cannot be read or run; `Display` is one line naming the field.
#[derive(Clone, Debug, PartialEq)]
pub struct ScenarioError(pub String);

impl core::fmt::Display for ScenarioError {
    fn fmt(&self, f: &mut core::fmt::Formatter<'_>) -> core::fmt::Result {
        f.write_str(&self.0)
    }
}

impl std::error::Error for ScenarioError {}

impl From<SimError> for ScenarioError {
    fn from(e: SimError) -> Self {
        ScenarioError(e.0)
    }
}

#[derive(Deserialize)]
#[serde(deny_unknown_fields)]
struct File {
    name: Option<String>,
    description: Option<String>,
    plant: Option<String>,
    integrator: Option<String>,
    step: Option<f64>,
    duration: Option<f64>,
    hold: Option<f64>,
    goal_tolerance: Option<f64>,
    vehicle: Option<VehicleFile>,
    trajectory: TrajectoryFile,
    initial: Option<InitialFile>,
    controller: Option<ControllerFile>,
    fault: Option<Vec<FaultFile>>,
    accommodation: Option<AccommodationFile>,
    replan: Option<ReplanFile>,
    noise: Option<NoiseFile>,
    paper: Option<PaperFile>,
}

#[derive(Deserialize)]
#[serde(deny_unknown_fields)]
struct VehicleFile {
    mass: Option<f64>,
    arm: Option<f64>,
    inertia: Option<[f64; 3]>,
    yaw_moment: Option<f64>,
    thrust_max: Option<f64>,
    gravity: Option<f64>,
    drag: Option<[f64; 6]>,
}

#[derive(Deserialize)]
#[serde(deny_unknown_fields)]
struct Point {
    x: Option<f64>,
    y: Option<f64>,
    z: Option<f64>,
    yaw: Option<f64>,
    duration: Option<f64>,
}

#[derive(Deserialize)]
#[serde(deny_unknown_fields)]
struct TrajectoryFile {
    degrees: Option<String>,
    model: Option<String>,
    margin: Option<f64>,
    start: Option<Point>,
    waypoints: Vec<Point>,
}

#[derive(Deserialize)]
#[serde(deny_unknown_fields)]
struct InitialFile {
    offset: Option<[f64; 3]>,
    yaw: Option<f64>,
}

#[derive(Deserialize)]
#[serde(untagged)]
enum PoleFile {
    Real(f64),
    Pair([f64; 2]),
}

#[derive(Deserialize)]
#[serde(deny_unknown_fields)]
struct ControllerFile {
    model: Option<String>,
    pole_z: Option<f64>,
    pole_xy: Option<f64>,
    pole_yaw: Option<f64>,
    poles_z: Option<Vec<PoleFile>>,
    poles_xy: Option<Vec<PoleFile>>,
    poles_yaw: Option<Vec<PoleFile>>,
}

#[derive(Deserialize)]
#[serde(deny_unknown_fields)]
struct FaultFile {
    rotor: i64,
    loss: f64,
    time: f64,
}

#[derive(Deserialize)]
#[serde(deny_unknown_fields)]
struct AccommodationFile {
    time: Option<f64>,
    loss: Option<[f64; 4]>,
}

#[derive(Deserialize)]
#[serde(deny_unknown_fields)]
struct ReplanFile {
    time: f64,
    margin: Option<f64>,
    loss: Option<[f64; 4]>,
}

#[derive(Deserialize)]
#[serde(deny_unknown_fields)]
struct NoiseFile {
    seed: Option<u64>,
    sample_time: Option<f64>,
    position: Option<f64>,
    velocity: Option<f64>,
    angle: Option<f64>,
    rate: Option<f64>,
}

/// The paper's numbers for a scenario, quoted beside the simulated ones.
#[derive(Clone, Copy, Debug, PartialEq, Default, Deserialize, serde::Serialize)]
#[serde(deny_unknown_fields)]
pub struct PaperFile {
    /// The paper's planned `t_f`, s.
    pub tf: Option<f64>,
    /// The paper's replanned `t_f`, s (§V-E: 10.06).
    pub replanned_tf: Option<f64>,
}

/// A scenario ready to fly: the simulator's configuration and the planned reference.
#[derive(Clone, Debug)]
pub struct Scenario {
    /// Its name (the file's `name`, else the file stem).
    pub name: String,
    /// Free text.
    pub description: String,
    /// The closed loop.
    pub config: SimConfig,
    /// The planned reference: one plan per waypoint.
    pub reference: PlanSequence,
    /// Fly until this time if set; else until the active reference ends plus `hold`.
    pub duration: Option<f64>,
    /// Time flown after the reference ends, s.
    pub hold: f64,
    /// The final waypoint `(x, y, z)`.
    pub goal: [f64; 3],
    /// Final position error counted as reaching the goal, m.
    pub goal_tolerance: f64,
    /// The paper's numbers.
    pub paper: PaperFile,
}

/// A flown scenario.
#[derive(Clone, Debug)]
pub struct ScenarioOutcome {
    /// The log.
    pub run: SimRun,
    /// Its summary.
    pub summary: Summary,
}

fn err<T>(msg: String) -> Result<T, ScenarioError> {
    Err(ScenarioError(msg))
}

fn num(
    field: &str,
    v: Option<f64>,
    default: f64,
    ok: fn(f64) -> bool,
    req: &str,
) -> Result<f64, ScenarioError> {
    let x = v.unwrap_or(default);
    if x.is_finite() && ok(x) {
        Ok(x)
    } else {
        err(format!("invalid {field} = {x}: must be {req}"))
    }
}

fn positive(x: f64) -> bool {
    x > 0.0
}
fn any(_: f64) -> bool {
    true
}
fn unit_loss(x: f64) -> bool {
    (0.0..1.0).contains(&x)
}

fn poles(
    field: &str,
    list: &Option<Vec<PoleFile>>,
    uniform: Option<f64>,
    n: usize,
    default: f64,
) -> Result<Vec<Pole>, ScenarioError> {
    match (list, uniform) {
        (Some(_), Some(_)) => err(format!(
            "controller.pole_{field} and controller.poles_{field} are both given: use one"
        )),
        (Some(l), None) => Ok(l
            .iter()
            .map(|p| match *p {
                PoleFile::Real(r) => Pole::Real(r),
                PoleFile::Pair([re, im]) => Pole::Pair { re, im },
            })
            .collect()),
        (None, u) => {
            let p = num(
                &format!("controller.pole_{field}"),
                u,
                default,
                positive,
                "finite and > 0 (every pole at -p)",
            )?;
            Ok(vec![Pole::Real(-p); n])
        }
    }
}

impl Scenario {
    /// Reads the scenario file at `path`.
    pub fn from_path(path: &Path) -> Result<Self, ScenarioError> {
        let text = std::fs::read_to_string(path)
            .map_err(|e| ScenarioError(format!("cannot read {}: {e}", path.display())))?;
        let stem = path
            .file_stem()
            .and_then(|s| s.to_str())
            .unwrap_or("scenario");
        Self::from_toml(&text, stem)
            .map_err(|e| ScenarioError(format!("{}: {}", path.display(), e.0)))
    }

    /// Reads a scenario from TOML text; `default_name` names it if the file does not.
    pub fn from_toml(text: &str, default_name: &str) -> Result<Self, ScenarioError> {
        let f: File = toml::from_str(text).map_err(|e| {
            let msg = e.message().replace('\n', " ");
            let at = e
                .span()
                .map(|s| {
                    let line = text[..s.start.min(text.len())].matches('\n').count() + 1;
                    format!(" (line {line})")
                })
                .unwrap_or_default();
            ScenarioError(format!("invalid scenario TOML{at}: {msg}"))
        })?;
        Self::build(f, default_name)
    }

    fn build(f: File, default_name: &str) -> Result<Self, ScenarioError> {
        let plant = match f.plant.as_deref() {
            None | Some("nonlinear") => Plant::Nonlinear,
            Some("linear") => Plant::Linear,
            Some(o) => {
                return err(format!(
                    "invalid plant = \"{o}\": must be \"nonlinear\" or \"linear\""
                ))
            }
        };
        let integrator = match f.integrator.as_deref() {
            None | Some("euler") => Integrator::Euler,
            Some("rk4") => Integrator::Rk4,
            Some(o) => {
                return err(format!(
                    "invalid integrator = \"{o}\": must be \"euler\" or \"rk4\""
                ))
            }
        };
        let step = num(
            "step",
            f.step,
            0.01,
            |x| x > 0.0 && x <= 0.1,
            "in (0, 0.1] s",
        )?;
        let duration = match f.duration {
            None => None,
            Some(d) => Some(num(
                "duration",
                Some(d),
                0.0,
                |x| x > 0.0 && x <= 1e4,
                "in (0, 10000] s",
            )?),
        };
        let hold = num(
            "hold",
            f.hold,
            3.0,
            |x| (0.0..=1e4).contains(&x),
            "in [0, 10000] s",
        )?;
        let goal_tolerance = num(
            "goal_tolerance",
            f.goal_tolerance,
            0.05,
            positive,
            "finite and > 0 m",
        )?;

        // Vehicle.
        let d = Vehicle::default();
        let vf = f.vehicle.unwrap_or(VehicleFile {
            mass: None,
            arm: None,
            inertia: None,
            yaw_moment: None,
            thrust_max: None,
            gravity: None,
            drag: None,
        });
        let inertia = vf.inertia.unwrap_or(d.inertia);
        for (i, j) in inertia.iter().enumerate() {
            num(
                &format!("vehicle.inertia[{i}]"),
                Some(*j),
                0.0,
                positive,
                "finite and > 0",
            )?;
        }
        let drag = vf.drag.unwrap_or(DEFAULT_DRAG);
        for (i, k) in drag.iter().enumerate() {
            num(
                &format!("vehicle.drag[{i}]"),
                Some(*k),
                0.0,
                |x| x >= 0.0,
                "finite and >= 0",
            )?;
        }
        let vehicle = Vehicle {
            mass: num("vehicle.mass", vf.mass, d.mass, positive, "finite and > 0")?,
            arm: num("vehicle.arm", vf.arm, d.arm, positive, "finite and > 0")?,
            inertia,
            yaw_moment: num(
                "vehicle.yaw_moment",
                vf.yaw_moment,
                d.yaw_moment,
                positive,
                "finite and > 0",
            )?,
            thrust_max: num(
                "vehicle.thrust_max",
                vf.thrust_max,
                d.thrust_max,
                positive,
                "finite and > 0",
            )?,
            gravity: num(
                "vehicle.gravity",
                vf.gravity,
                d.gravity,
                positive,
                "finite and > 0",
            )?,
        };
        let sim_vehicle = SimVehicle { vehicle, drag };

        // Trajectory.
        let t = f.trajectory;
        let degrees = match t.degrees.as_deref() {
            None | Some("5/9") => Degrees::D5_9,
            Some("3/7") => Degrees::D3_7,
            Some(o) => {
                return err(format!(
                    "invalid trajectory.degrees = \"{o}\": must be \"5/9\" or \"3/7\""
                ))
            }
        };
        let model = match t.model.as_deref() {
            None | Some("hover") => Model::Hover,
            Some("small-angle") => Model::SmallAngle,
            Some(o) => {
                return err(format!(
                    "invalid trajectory.model = \"{o}\": must be \"hover\" or \"small-angle\""
                ))
            }
        };
        let margin = num(
            "trajectory.margin",
            t.margin,
            0.1,
            |x| (0.0..0.5).contains(&x),
            "in [0, 0.5)",
        )?;
        let point = |field: &str, p: &Point| -> Result<[f64; 4], ScenarioError> {
            Ok([
                num(&format!("{field}.x"), p.x, 0.0, any, "finite")?,
                num(&format!("{field}.y"), p.y, 0.0, any, "finite")?,
                num(&format!("{field}.z"), p.z, 0.0, any, "finite")?,
                num(&format!("{field}.yaw"), p.yaw, 0.0, any, "finite")?,
            ])
        };
        let start = match &t.start {
            Some(p) => {
                if p.duration.is_some() {
                    return err(
                        "trajectory.start.duration is not allowed: durations belong to waypoints"
                            .into(),
                    );
                }
                point("trajectory.start", p)?
            }
            None => [0.0; 4],
        };
        if t.waypoints.is_empty() {
            return err("trajectory.waypoints is empty: give at least one waypoint".into());
        }
        let limits = Limits {
            margin,
            ..Limits::default()
        };
        let mut reference = PlanSequence::new();
        let mut from = start;
        let mut at = 0.0;
        for (i, w) in t.waypoints.iter().enumerate() {
            let field = format!("trajectory.waypoints[{i}]");
            let to = point(&field, w)?;
            let mission = Mission {
                degrees,
                model,
                vehicle,
                start: FlatState::at_rest(from[0], from[1], from[2], from[3]),
                goal: FlatState::at_rest(to[0], to[1], to[2], to[3]),
                limits,
                ..Mission::default()
            };
            let plan = match w.duration {
                Some(tf) => {
                    let tf = num(
                        &format!("{field}.duration"),
                        Some(tf),
                        0.0,
                        positive,
                        "finite and > 0 s",
                    )?;
                    planner::evaluate_at(&mission, tf)
                }
                None => planner::plan_min_time(&mission),
            }
            .map_err(|e| ScenarioError(format!("{field}: no reference: {e}")))?;
            reference
                .push(at, plan)
                .map_err(|e| ScenarioError(format!("{field}: {e}")))?;
            at += plan.tf;
            from = to;
        }
        let goal = [from[0], from[1], from[2]];

        // Initial state.
        let (offset, yaw0) = match f.initial {
            Some(i) => (i.offset.unwrap_or([0.0; 3]), i.yaw),
            None => ([0.0; 3], None),
        };
        for (i, o) in offset.iter().enumerate() {
            num(
                &format!("initial.offset[{i}]"),
                Some(*o),
                0.0,
                any,
                "finite",
            )?;
        }
        let yaw0 = num("initial.yaw", yaw0, start[3], any, "finite")?;
        let initial = State::at_rest(
            start[0] + offset[0],
            start[1] + offset[1],
            start[2] + offset[2],
            yaw0,
        );

        // Controller.
        let (design, pz, pxy, pyaw) = match &f.controller {
            Some(c) => {
                let design = match c.model.as_deref() {
                    None | Some("small-angle") => DesignModel::SmallAngle,
                    Some("hover") => DesignModel::Hover,
                    Some(o) => {
                        return err(format!(
                        "invalid controller.model = \"{o}\": must be \"small-angle\" or \"hover\""
                    ))
                    }
                };
                (
                    design,
                    poles("z", &c.poles_z, c.pole_z, 2, 2.0)?,
                    poles("xy", &c.poles_xy, c.pole_xy, 4, 4.0)?,
                    poles("yaw", &c.poles_yaw, c.pole_yaw, 2, 3.0)?,
                )
            }
            None => {
                let d = Poles::default();
                (DesignModel::SmallAngle, d.z, d.xy, d.yaw)
            }
        };
        let gains = Poles {
            z: pz,
            xy: pxy,
            yaw: pyaw,
        }
        .gains()
        .map_err(|e| ScenarioError(e.0))?;
        let controller = FlatnessController::new(sim_vehicle, design, gains);

        // Faults, accommodation, replanning.
        let mut faults = Vec::new();
        for (i, fl) in f.fault.iter().flatten().enumerate() {
            if !(1..=4).contains(&fl.rotor) {
                return err(format!(
                    "invalid fault[{i}].rotor = {}: must be 1, 2, 3 or 4",
                    fl.rotor
                ));
            }
            faults.push(Fault {
                rotor: (fl.rotor - 1) as usize,
                loss: num(
                    &format!("fault[{i}].loss"),
                    Some(fl.loss),
                    0.0,
                    |x| (0.0..=1.0).contains(&x),
                    "in [0, 1]",
                )?,
                time: num(
                    &format!("fault[{i}].time"),
                    Some(fl.time),
                    0.0,
                    |x| x >= 0.0,
                    "finite and >= 0 s",
                )?,
            });
        }
        let mut fault_loss = [0.0; 4];
        for fl in &faults {
            fault_loss[fl.rotor] = 1.0 - (1.0 - fault_loss[fl.rotor]) * (1.0 - fl.loss);
        }
        let first_fault = faults.iter().map(|f| f.time).fold(f64::INFINITY, f64::min);
        let accommodation = match f.accommodation {
            None => None,
            Some(a) => {
                let loss = a.loss.unwrap_or(fault_loss);
                for (i, d) in loss.iter().enumerate() {
                    num(
                        &format!("accommodation.loss[{i}]"),
                        Some(*d),
                        0.0,
                        unit_loss,
                        "in [0, 1)",
                    )?;
                }
                let default_time = if first_fault.is_finite() {
                    first_fault
                } else {
                    0.0
                };
                let time = num(
                    "accommodation.time",
                    a.time,
                    default_time,
                    |x| x >= 0.0,
                    "finite and >= 0 s",
                )?;
                Some(Accommodation { time, loss })
            }
        };
        let replan = match f.replan {
            None => None,
            Some(r) => {
                let time = num(
                    "replan.time",
                    Some(r.time),
                    0.0,
                    |x| x >= 0.0,
                    "finite and >= 0 s",
                )?;
                let margin = num(
                    "replan.margin",
                    r.margin,
                    0.0,
                    |x| (0.0..0.5).contains(&x),
                    "in [0, 0.5)",
                )?;
                let loss = r
                    .loss
                    .or(accommodation.map(|a| a.loss))
                    .unwrap_or(fault_loss);
                for (i, d) in loss.iter().enumerate() {
                    num(
                        &format!("replan.loss[{i}]"),
                        Some(*d),
                        0.0,
                        unit_loss,
                        "in [0, 1)",
                    )?;
                }
                Some(Replan {
                    time,
                    mission: Mission {
                        degrees,
                        model,
                        vehicle,
                        goal: FlatState::at_rest(from[0], from[1], from[2], from[3]),
                        limits: Limits {
                            margin,
                            loss,
                            ..Limits::default()
                        },
                        ..Mission::default()
                    },
                })
            }
        };

        let noise = match f.noise {
            None => None,
            Some(n) => {
                let sd = |field: &str, v: Option<f64>| {
                    num(field, v, 0.0, |x| x >= 0.0, "finite and >= 0")
                };
                Some(NoiseConfig {
                    seed: n.seed.unwrap_or(1),
                    sample_time: num(
                        "noise.sample_time",
                        n.sample_time,
                        step,
                        positive,
                        "finite and > 0 s",
                    )?,
                    position: sd("noise.position", n.position)?,
                    velocity: sd("noise.velocity", n.velocity)?,
                    angle: sd("noise.angle", n.angle)?,
                    rate: sd("noise.rate", n.rate)?,
                })
            }
        };

        let config = SimConfig {
            vehicle: sim_vehicle,
            plant,
            integrator,
            step,
            duration: duration.unwrap_or(reference_end(&reference) + hold),
            controller,
            actuators: Actuators {
                faults,
                accommodation,
            },
            noise,
            initial,
            replan,
            planning_limits: Some(limits),
        };
        Ok(Scenario {
            name: f.name.unwrap_or_else(|| default_name.to_string()),
            description: f.description.unwrap_or_default(),
            config,
            reference,
            duration,
            hold,
            goal,
            goal_tolerance,
            paper: f.paper.unwrap_or_default(),
        })
    }

    /// Flies the scenario; `progress(step, estimated_total)` after each step.
    pub fn run(
        &self,
        mut progress: impl FnMut(usize, usize),
    ) -> Result<ScenarioOutcome, ScenarioError> {
        let mut sim = Simulator::new(self.config.clone())?;
        let h = self.config.step;
        let mut records = Vec::new();
        loop {
            let end = match self.duration {
                Some(d) => d,
                None => sim.reference_end(&self.reference) + self.hold,
            };
            let total = (end / h).round() as usize;
            if records.len() >= total {
                break;
            }
            records.push(sim.step(&self.reference)?);
            progress(records.len(), total);
        }
        let run = sim.finish(&self.reference, records);
        let summary = Summary::new(self, &run);
        Ok(ScenarioOutcome { run, summary })
    }
}

fn reference_end(r: &PlanSequence) -> f64 {
    use super::Reference;
    r.end_time()
}
