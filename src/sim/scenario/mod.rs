//! Scenario files: a flight to simulate, in TOML (the files under `scenarios/`).
//!
//! Every field is optional except `trajectory.goal`; units SI, angles in rad, rotors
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
//! drag = [0.01, 0.01, 0.01, 0.012, 0.012, 0.012]   # k1..k6 of (1): the mission file's
//!                           # [vehicle] plus drag
//!
//! [trajectory]            # a mission file (README.md, design.md §4), planned leg by leg
//! degrees = "5/9"           # or "3/7"
//! model = "hover"           # planning model: "hover" (6) or "small-angle" (5)
//! objective = "time"        # of the free legs
//! limits = { margin = 0.1 } # rho of (29), loss, pitch_max, roll_max ...
//! start = { x = [0.0], y = [0.0], z = [0.0] }
//! waypoints = [             # full flat states; `duration` (s) fixes the leg ending there
//!   { x = [5.0], y = [5.0], z = [5.0], duration = 8.0 },
//! ]
//! goal = { x = [20.0], y = [30.0], z = [0.0] }   # `duration` too
//!
//! [initial]                 # the vehicle's start: trajectory.start's position and velocity
//!                           # plus an offset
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
//! [replan]                  # (47) from the vehicle's flat state to trajectory.goal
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

mod schema;
mod sections;

use std::path::Path;

use super::{Actuators, PlanSequence, Reference, SimConfig, SimError, SimRun, Simulator, Summary};
use crate::mission_file::decode_toml_as;
use schema::File;
pub use schema::PaperFile;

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

/// The most steps a run may take (`duration / step`). `quadplan simulate` streams the log
/// ([`Scenario::run_streaming`]), so its memory does not grow with the steps, but the log does
/// (about 0.7 KB a step: 140 MB at the limit); [`Scenario::run`] keeps every record (about
/// 0.5 KB each). Scenarios beyond it are refused.
pub const MAX_STEPS: usize = 200_000;

/// A scenario ready to fly: the simulator's configuration and the planned reference.
#[derive(Clone, Debug)]
pub struct Scenario {
    /// Its name (the file's `name`, else the file stem).
    pub name: String,
    /// Free text.
    pub description: String,
    /// The closed loop.
    pub config: SimConfig,
    /// The planned reference: one plan per leg.
    pub reference: PlanSequence,
    /// Fly until this time if set; else until the active reference ends plus `hold`.
    pub duration: Option<f64>,
    /// Time flown after the reference ends, s.
    pub hold: f64,
    /// The goal's position `(x, y, z)`.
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
        let f: File = decode_toml_as(text).map_err(|e| ScenarioError(e.to_string()))?;
        Self::build(f, default_name)
    }

    /// The sections in dependency order: the vehicle before the reference planned with it,
    /// the faults before the accommodation and the replanning that default to their losses.
    fn build(f: File, default_name: &str) -> Result<Self, ScenarioError> {
        let run = sections::run(&f)?;
        let vehicle = sections::vehicle(&f.vehicle.clone().unwrap_or_default())?;
        let (route, reference) = sections::reference(&f, &vehicle)?;
        let mission = &route.mission;
        let faults = sections::faults(f.fault.as_ref())?;
        let accommodation = sections::accommodation(f.accommodation.as_ref(), &faults)?;
        let duration = run.duration.unwrap_or(reference.end_time() + run.hold);
        if run.duration.is_none() && (duration.is_nan() || duration > 1e4) {
            return Err(ScenarioError(format!(
                "the reference ends at {} s and hold = {} s: the run would last {duration} s, more than the 10000 s a run may last (set duration, or shorten the trajectory)",
                reference.end_time(),
                run.hold
            )));
        }
        let steps = duration / run.step;
        if steps.is_nan() || steps > MAX_STEPS as f64 {
            return Err(ScenarioError(format!(
                "{duration} s at step = {} s is {} steps, more than the limit of {MAX_STEPS} steps per run (use a larger step or a shorter duration)",
                run.step,
                steps.ceil()
            )));
        }
        let config = SimConfig {
            vehicle,
            plant: run.plant,
            integrator: run.integrator,
            step: run.step,
            duration,
            controller: sections::controller(f.controller.as_ref(), vehicle)?,
            noise: sections::noise(f.noise.as_ref(), run.step)?,
            initial: sections::initial(f.initial.as_ref(), mission)?,
            replan: sections::replan(f.replan.as_ref(), mission, accommodation, &faults)?,
            actuators: Actuators {
                faults,
                accommodation,
            },
            planning_limits: Some(mission.limits),
        };
        let g = &mission.goal;
        Ok(Scenario {
            name: f.name.unwrap_or_else(|| default_name.to_string()),
            description: f.description.unwrap_or_default(),
            config,
            reference,
            duration: run.duration,
            hold: run.hold,
            goal: [g.x[0], g.y[0], g.z[0]],
            goal_tolerance: run.goal_tolerance,
            paper: f.paper.unwrap_or_default(),
        })
    }

    /// Flies the scenario, handing every record to `sink` as it is made and keeping at most
    /// `2 keep` of them in the returned run (every `stride`-th, the stride doubling as the run
    /// grows; the last record always), so the memory does not grow with the steps; the
    /// summary counts every record. `progress(step, estimated_total)` after each step.
    pub fn run_streaming(
        &self,
        mut progress: impl FnMut(usize, usize),
        sink: &mut dyn FnMut(&crate::sim::Record) -> std::io::Result<()>,
        keep: usize,
    ) -> Result<ScenarioOutcome, ScenarioError> {
        let keep = keep.max(2);
        let mut sim = Simulator::new(self.config.clone())?;
        let h = self.config.step;
        let mut stats = super::summary::Stats::new(self);
        let mut kept = Vec::with_capacity(2 * keep + 1);
        let mut stride = 1usize;
        let mut steps = 0usize;
        let io = |e: std::io::Error| ScenarioError(format!("cannot write the log: {e}"));
        loop {
            let end = match self.duration {
                Some(d) => d,
                None => sim.reference_end(&self.reference) + self.hold,
            };
            let total = (end / h).round() as usize;
            if steps >= total.min(MAX_STEPS) {
                break;
            }
            let r = sim.step(&self.reference)?;
            sink(&r).map_err(io)?;
            stats.push(&r);
            if steps.is_multiple_of(stride) {
                kept.push(r);
                if kept.len() >= 2 * keep {
                    // Every other kept record, and twice the stride from now on.
                    let mut i = 0;
                    kept.retain(|_| {
                        i += 1;
                        (i - 1) % 2 == 0
                    });
                    stride *= 2;
                }
            }
            steps += 1;
            progress(steps, total);
        }
        let run = sim.finish(&self.reference, Vec::new());
        let last = run.records[0];
        sink(&last).map_err(io)?;
        stats.push(&last);
        kept.push(last);
        let run = crate::sim::SimRun {
            records: kept,
            replan: run.replan,
        };
        let summary = Summary::from_stats(self, &run, stats);
        Ok(ScenarioOutcome { run, summary })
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
            // A replanned reference may end later: never beyond MAX_STEPS.
            if records.len() >= total.min(MAX_STEPS) {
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
