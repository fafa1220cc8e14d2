//! One function per section of a scenario file: defaults filled in, each number checked with
//! a one-line error naming the field, the value and the bound.

use planner::{plan_route, FixedLegs, Leg, Limits, Mission, Objective};

use super::schema::{
    AccommodationFile, ControllerFile, FaultFile, File, InitialFile, NoiseFile, PoleFile,
    ReplanFile,
};
use super::ScenarioError;
use crate::mission_file::{MissionRoute, VehicleFile};
use crate::sim::{
    Accommodation, DesignModel, Fault, FlatnessController, Integrator, NoiseConfig, PlanSequence,
    Plant, Pole, Poles, Replan, SimVehicle, State, DEFAULT_DRAG,
};

fn err<T>(msg: String) -> Result<T, ScenarioError> {
    Err(ScenarioError(msg))
}

/// `v` (or `default`) if finite and `ok`, else `invalid {field} = {v}: must be {req}`.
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

/// Every entry of `values` through [`num`], as `field[i]`.
fn each(field: &str, values: &[f64], ok: fn(f64) -> bool, req: &str) -> Result<(), ScenarioError> {
    for (i, v) in values.iter().enumerate() {
        num(&format!("{field}[{i}]"), Some(*v), 0.0, ok, req)?;
    }
    Ok(())
}

fn positive(x: f64) -> bool {
    x > 0.0
}
fn non_negative(x: f64) -> bool {
    x >= 0.0
}
fn any(_: f64) -> bool {
    true
}
fn unit_loss(x: f64) -> bool {
    (0.0..1.0).contains(&x)
}
fn margin(x: f64) -> bool {
    (0.0..0.5).contains(&x)
}

/// The top-level settings of the run.
pub(super) struct Run {
    pub plant: Plant,
    pub integrator: Integrator,
    pub step: f64,
    pub duration: Option<f64>,
    pub hold: f64,
    pub goal_tolerance: f64,
}

/// `plant`, `integrator`, `step`, `duration`, `hold`, `goal_tolerance`.
pub(super) fn run(f: &File) -> Result<Run, ScenarioError> {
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
    Ok(Run {
        plant: f.plant.unwrap_or(Plant::Nonlinear),
        integrator: f.integrator.unwrap_or(Integrator::Euler),
        step: num(
            "step",
            f.step,
            0.01,
            |x| x > 0.0 && x <= 0.1,
            "in (0, 0.1] s",
        )?,
        duration,
        hold: num(
            "hold",
            f.hold,
            3.0,
            |x| (0.0..=1e4).contains(&x),
            "in [0, 10000] s",
        )?,
        goal_tolerance: num(
            "goal_tolerance",
            f.goal_tolerance,
            0.05,
            positive,
            "finite and > 0 m",
        )?,
    })
}

/// `[vehicle]` (the mission file's schema, with `drag`): planned with and flown.
pub(super) fn vehicle(v: &VehicleFile) -> Result<SimVehicle, ScenarioError> {
    let file = |e: crate::mission_file::MissionFileError| ScenarioError(e.to_string());
    let vehicle = v.to_vehicle().map_err(file)?;
    let drag = v.drag().map_err(file)?.unwrap_or(DEFAULT_DRAG);
    let req = "finite and > 0";
    num("vehicle.mass", Some(vehicle.mass), 0.0, positive, req)?;
    num("vehicle.arm", Some(vehicle.arm), 0.0, positive, req)?;
    each("vehicle.inertia", &vehicle.inertia, positive, req)?;
    let (c, tmax, g) = (vehicle.yaw_moment, vehicle.thrust_max, vehicle.gravity);
    num("vehicle.yaw_moment", Some(c), 0.0, positive, req)?;
    num("vehicle.thrust_max", Some(tmax), 0.0, positive, req)?;
    num("vehicle.gravity", Some(g), 0.0, positive, req)?;
    each("vehicle.drag", &drag, non_negative, "finite and >= 0")?;
    Ok(SimVehicle { vehicle, drag })
}

/// `[trajectory]`: a mission file (start, waypoints, goal, limits ...) planned leg by leg
/// with `vehicle`. Fixed legs are kept even when they leave their bounds (a simulation may
/// study that); the summary shows the thrusts.
pub(super) fn reference(
    f: &File,
    vehicle: &SimVehicle,
) -> Result<(MissionRoute, PlanSequence), ScenarioError> {
    let t = &f.trajectory;
    if t.vehicle.is_some() {
        return err(
            "trajectory.vehicle is not allowed: the scenario's [vehicle] is planned with and flown"
                .into(),
        );
    }
    let mut route = t
        .to_route()
        .map_err(|e| ScenarioError(format!("trajectory.{e}")))?;
    route.mission.vehicle = vehicle.vehicle;
    let mut legs = vec![Leg::EMPTY; route.legs()];
    plan_route(&route.route(), FixedLegs::Report, &mut legs)
        .map_err(|e| ScenarioError(format!("trajectory: no reference: {e}")))?;
    let mut reference = PlanSequence::new();
    for leg in &legs {
        reference
            .push(leg.t0, leg.plan)
            .map_err(|e| ScenarioError(format!("trajectory: {e}")))?;
    }
    Ok((route, reference))
}

/// `[initial]`: the vehicle's start, offset from the trajectory's, with its velocity.
pub(super) fn initial(i: Option<&InitialFile>, m: &Mission) -> Result<State, ScenarioError> {
    let offset = i.and_then(|i| i.offset).unwrap_or([0.0; 3]);
    each("initial.offset", &offset, any, "finite")?;
    let s = &m.start;
    let yaw = num(
        "initial.yaw",
        i.and_then(|i| i.yaw),
        s.yaw[0],
        any,
        "finite",
    )?;
    let mut state = State::at_rest(
        s.x[0] + offset[0],
        s.y[0] + offset[1],
        s.z[0] + offset[2],
        yaw,
    );
    state.vel = [s.x[1], s.y[1], s.z[1]];
    Ok(state)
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

/// `[controller]`: (14)-(15) with the design model and the poles of each channel.
pub(super) fn controller(
    c: Option<&ControllerFile>,
    vehicle: SimVehicle,
) -> Result<FlatnessController, ScenarioError> {
    let default = ControllerFile::default();
    let c = c.unwrap_or(&default);
    let d = Poles::default();
    let poles = Poles {
        z: poles("z", &c.poles_z, c.pole_z, d.z.len(), 2.0)?,
        xy: poles("xy", &c.poles_xy, c.pole_xy, d.xy.len(), 4.0)?,
        yaw: poles("yaw", &c.poles_yaw, c.pole_yaw, d.yaw.len(), 3.0)?,
    };
    let gains = poles.gains().map_err(|e| ScenarioError(e.0))?;
    let design = c.model.unwrap_or(DesignModel::SmallAngle);
    Ok(FlatnessController::new(vehicle, design, gains))
}

/// `[[fault]]`: losses of effectiveness (41).
pub(super) fn faults(list: Option<&Vec<FaultFile>>) -> Result<Vec<Fault>, ScenarioError> {
    let mut faults = Vec::new();
    for (i, fl) in list.into_iter().flatten().enumerate() {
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
                non_negative,
                "finite and >= 0 s",
            )?,
        });
    }
    Ok(faults)
}

/// Each rotor's combined loss over all its faults.
pub(super) fn fault_loss(faults: &[Fault]) -> [f64; 4] {
    let mut loss = [0.0; 4];
    for fl in faults {
        loss[fl.rotor] = 1.0 - (1.0 - loss[fl.rotor]) * (1.0 - fl.loss);
    }
    loss
}

/// The faults' combined losses as the default of `section.loss`: a rotor lost entirely
/// (`fault.loss = 1`) cannot be accommodated or planned for, so say so in the user's terms.
fn derived_loss(loss: [f64; 4], section: &str) -> Result<[f64; 4], ScenarioError> {
    for (i, &l) in loss.iter().enumerate() {
        if !(0.0..1.0).contains(&l) {
            return err(format!(
                "{section}.loss is not given and defaults to the faults' losses, but the faults take rotor {} entirely (combined loss {l}): {section} needs a loss below 1; give {section}.loss",
                i + 1
            ));
        }
    }
    Ok(loss)
}

/// `[accommodation]`: from `time` (default: the first fault) on, command `i` is scaled by
/// `1 / (1 - loss[i])` (default: the faults' losses).
pub(super) fn accommodation(
    a: Option<&AccommodationFile>,
    faults: &[Fault],
) -> Result<Option<Accommodation>, ScenarioError> {
    let Some(a) = a else { return Ok(None) };
    let loss = match a.loss {
        Some(l) => l,
        None => derived_loss(fault_loss(faults), "accommodation")?,
    };
    each("accommodation.loss", &loss, unit_loss, "in [0, 1)")?;
    let first_fault = faults.iter().map(|f| f.time).fold(f64::INFINITY, f64::min);
    let default_time = if first_fault.is_finite() {
        first_fault
    } else {
        0.0
    };
    let time = num(
        "accommodation.time",
        a.time,
        default_time,
        non_negative,
        "finite and >= 0 s",
    )?;
    Ok(Some(Accommodation { time, loss }))
}

/// `[replan]`: minimal time (47) at `time` from the vehicle's flat state to the goal, with
/// the margin and losses given (default: the accommodation's, else the faults').
pub(super) fn replan(
    r: Option<&ReplanFile>,
    mission: &Mission,
    accommodation: Option<Accommodation>,
    faults: &[Fault],
) -> Result<Option<Replan>, ScenarioError> {
    let Some(r) = r else { return Ok(None) };
    let time = num(
        "replan.time",
        Some(r.time),
        0.0,
        non_negative,
        "finite and >= 0 s",
    )?;
    let margin = num("replan.margin", r.margin, 0.0, margin, "in [0, 0.5)")?;
    let loss = match (r.loss, accommodation) {
        (Some(l), _) => l,
        (None, Some(a)) => a.loss,
        (None, None) => derived_loss(fault_loss(faults), "replan")?,
    };
    each("replan.loss", &loss, unit_loss, "in [0, 1)")?;
    Ok(Some(Replan {
        time,
        mission: Mission {
            objective: Objective::Time,
            limits: Limits {
                margin,
                loss,
                ..mission.limits
            },
            ..*mission
        },
    }))
}

/// `[noise]`: band-limited white sensor noise, standard deviations.
pub(super) fn noise(
    n: Option<&NoiseFile>,
    step: f64,
) -> Result<Option<NoiseConfig>, ScenarioError> {
    let Some(n) = n else { return Ok(None) };
    let sd = |field: &str, v: Option<f64>| num(field, v, 0.0, non_negative, "finite and >= 0");
    Ok(Some(NoiseConfig {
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
    }))
}
