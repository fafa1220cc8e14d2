//! What a run shows, in numbers: final error, thrust ranges, the replanned `t_f`.

use serde::Serialize;

use super::scenario::PaperFile;
use super::{Scenario, SimRun};

/// One rotor's thrusts over the run (normalised by `T_max`).
#[derive(Clone, Copy, Debug, PartialEq, Serialize)]
pub struct RotorSummary {
    /// 1-based rotor number, as in the paper.
    pub rotor: u8,
    /// Smallest delivered thrust `(1 - delta_i) sat(c_i)` (41).
    pub min: f64,
    /// Largest delivered thrust.
    pub max: f64,
    /// Smallest command sent (after accommodation, before saturation).
    pub command_min: f64,
    /// Largest command sent.
    pub command_max: f64,
    /// Steps at which the command was clipped to `[0, 1]`.
    pub saturated_steps: usize,
    /// The rotor's loss `delta_i` at the end of the run.
    pub final_loss: f64,
}

/// The replanning, in numbers.
#[derive(Clone, Debug, PartialEq, Serialize)]
pub struct ReplanSummary {
    /// When, s.
    pub time: f64,
    /// The replanned `t_f` (from the replanning instant), s, if a plan was found.
    pub tf: Option<f64>,
    /// When the replanned reference ends, s.
    pub end: Option<f64>,
    /// Why no plan was found.
    pub error: Option<String>,
    /// The vehicle's flat state it started from: x, y (0..=4), z, yaw (0..=2).
    pub start_x: [f64; 5],
    /// y and its derivatives.
    pub start_y: [f64; 5],
    /// z and its derivatives.
    pub start_z: [f64; 3],
    /// yaw and its derivatives.
    pub start_yaw: [f64; 3],
    /// The margin `rho` of (47).
    pub margin: f64,
    /// The losses `delta_i` of (47).
    pub loss: [f64; 4],
    /// Each rotor's thrusts from the replanning instant on.
    pub rotors_after: [RotorSummary; 4],
}

/// A run's summary (`quadplan simulate --json`).
#[derive(Clone, Debug, PartialEq, Serialize)]
pub struct Summary {
    /// Scenario name.
    pub scenario: String,
    /// `"nonlinear"` or `"linear"`.
    pub plant: &'static str,
    /// `"euler"` or `"rk4"`.
    pub integrator: &'static str,
    /// Controller design model.
    pub controller: &'static str,
    /// Step, s.
    pub step: f64,
    /// End of the run, s.
    pub t_end: f64,
    /// The planned `t_f` of each segment, s.
    pub planned_tf: Vec<f64>,
    /// The final waypoint.
    pub goal: [f64; 3],
    /// The vehicle's final position.
    pub final_position: [f64; 3],
    /// `|final position - goal|`, m.
    pub final_position_error: f64,
    /// The tolerance for `goal_reached`, m.
    pub goal_tolerance: f64,
    /// `final_position_error <= goal_tolerance`.
    pub goal_reached: bool,
    /// Largest `|position - reference position|` over the run, m.
    pub max_tracking_error: f64,
    /// The ground plane: `z = min(0, start z, goal z)`, m. The vehicle crashes when its `z`
    /// goes below it by more than `goal_tolerance`.
    pub ground: f64,
    /// The first time the vehicle is below the ground plane (a crash), s.
    pub crash_time: Option<f64>,
    /// Each rotor's thrusts.
    pub rotors: [RotorSummary; 4],
    /// Smallest delivered thrust of all rotors.
    pub thrust_min: f64,
    /// Largest delivered thrust of all rotors.
    pub thrust_max: f64,
    /// The replanning, if configured.
    pub replan: Option<ReplanSummary>,
    /// The paper's numbers for this scenario.
    pub paper: PaperFile,
}

/// The summary's numbers over a run, accumulated one record at a time, so that a run need not
/// keep its records ([`Scenario::run_streaming`]).
#[derive(Clone, Debug)]
pub struct Stats {
    goal_z: f64,
    tolerance: f64,
    /// `(replan.time, step)`: records from the replanning step on count in `rotors_after`.
    replan: Option<(f64, f64)>,
    ground: Option<f64>,
    max_tracking_error: f64,
    crash_time: Option<f64>,
    rotors: [RotorSummary; 4],
    rotors_after: [RotorSummary; 4],
    /// The latest record: its control is applied only if another record follows.
    last: Option<super::Record>,
}

fn empty_ranges() -> [RotorSummary; 4] {
    [0u8, 1, 2, 3].map(|i| RotorSummary {
        rotor: i + 1,
        min: f64::INFINITY,
        max: f64::NEG_INFINITY,
        command_min: f64::INFINITY,
        command_max: f64::NEG_INFINITY,
        saturated_steps: 0,
        final_loss: 0.0,
    })
}

fn add_range(rotors: &mut [RotorSummary; 4], r: &super::Record) {
    for (i, s) in rotors.iter_mut().enumerate() {
        s.min = s.min.min(r.rotors.thrust[i]);
        s.max = s.max.max(r.rotors.thrust[i]);
        s.command_min = s.command_min.min(r.rotors.command[i]);
        s.command_max = s.command_max.max(r.rotors.command[i]);
        s.saturated_steps += r.rotors.saturated[i] as usize;
    }
}

impl Stats {
    /// Nothing seen yet, for a flight of `scenario`.
    pub fn new(scenario: &Scenario) -> Self {
        let c = &scenario.config;
        Stats {
            goal_z: scenario.goal[2],
            tolerance: scenario.goal_tolerance,
            replan: c.replan.map(|r| (r.time, c.step)),
            ground: None,
            max_tracking_error: 0.0,
            crash_time: None,
            rotors: empty_ranges(),
            rotors_after: empty_ranges(),
            last: None,
        }
    }

    /// One more record (in time order).
    pub fn push(&mut self, r: &super::Record) {
        // The previous record's control was applied: it counts in the ranges.
        if let Some(p) = self.last.take() {
            add_range(&mut self.rotors, &p);
            if let Some((time, step)) = self.replan {
                if p.t + 0.5 * step >= time {
                    add_range(&mut self.rotors_after, &p);
                }
            }
        }
        let reference = [r.reference.x[0], r.reference.y[0], r.reference.z[0]];
        self.max_tracking_error = self.max_tracking_error.max(dist(&r.state.pos, &reference));
        let ground = *self
            .ground
            .get_or_insert(0f64.min(r.state.pos[2]).min(self.goal_z));
        let z = r.state.pos[2];
        if self.crash_time.is_none() && (z < ground - self.tolerance || z.is_nan()) {
            self.crash_time = Some(r.t);
        }
        self.last = Some(*r);
    }
}

impl Summary {
    /// The summary of `run`, a flight of `scenario`.
    pub fn new(scenario: &Scenario, run: &SimRun) -> Self {
        let mut stats = Stats::new(scenario);
        for r in &run.records {
            stats.push(r);
        }
        Summary::from_stats(scenario, run, stats)
    }

    /// The summary from the accumulated `stats` of every record (`run.records` may hold a
    /// part of them only).
    pub fn from_stats(scenario: &Scenario, run: &SimRun, stats: Stats) -> Self {
        let last = stats.last;
        let final_position = last.map(|r| r.state.pos).unwrap_or([f64::NAN; 3]);
        let e = dist(&final_position, &scenario.goal);
        let max_tracking_error = stats.max_tracking_error;
        let ground = stats.ground.unwrap_or(0f64.min(scenario.goal[2]));
        let crash_time = stats.crash_time;
        let final_loss = last.map(|r| r.loss).unwrap_or([0.0; 4]);
        let with_loss = |mut r: [RotorSummary; 4]| {
            for (s, &l) in r.iter_mut().zip(&final_loss) {
                s.final_loss = l;
            }
            r
        };
        let rotors = with_loss(stats.rotors);
        let thrust_min = rotors.iter().map(|r| r.min).fold(f64::INFINITY, f64::min);
        let thrust_max = rotors
            .iter()
            .map(|r| r.max)
            .fold(f64::NEG_INFINITY, f64::max);
        let rotors_after = with_loss(stats.rotors_after);
        let replan = run.replan.as_ref().map(|o| ReplanSummary {
            time: o.time,
            tf: o.result.as_ref().ok().map(|p| p.tf),
            end: o.result.as_ref().ok().map(|p| o.time + p.tf),
            error: o.result.as_ref().err().map(|e| e.to_string()),
            start_x: o.mission.start.x,
            start_y: o.mission.start.y,
            start_z: o.mission.start.z,
            start_yaw: o.mission.start.yaw,
            margin: o.mission.limits.margin,
            loss: o.mission.limits.loss,
            rotors_after,
        });
        let c = &scenario.config;
        Summary {
            scenario: scenario.name.clone(),
            plant: c.plant.name(),
            integrator: c.integrator.name(),
            controller: c.controller.design.name(),
            step: c.step,
            t_end: last.map(|r| r.t).unwrap_or(0.0),
            planned_tf: scenario.reference.segments().map(|(_, p)| p.tf).collect(),
            goal: scenario.goal,
            final_position,
            final_position_error: e,
            goal_tolerance: scenario.goal_tolerance,
            goal_reached: e <= scenario.goal_tolerance && crash_time.is_none(),
            max_tracking_error,
            ground,
            crash_time,
            rotors,
            thrust_min,
            thrust_max,
            replan,
            paper: scenario.paper,
        }
    }

    /// A few lines for people.
    pub fn text(&self) -> String {
        let mut s = format!(
            "{}: {} plant, {} at {} s, controller from model {}\n",
            self.scenario,
            self.plant,
            self.integrator,
            self.step,
            if self.controller == "hover" {
                "(6)"
            } else {
                "(4)"
            }
        );
        let tfs: Vec<String> = self.planned_tf.iter().map(|t| format!("{t:.4}")).collect();
        s += &format!("  planned t_f: {} s", tfs.join(" + "));
        if let Some(p) = self.paper.tf {
            s += &format!(" (paper: {p} s)");
        }
        s += "\n";
        if let Some(r) = &self.replan {
            match (r.tf, &r.error) {
                (Some(tf), _) => {
                    s += &format!(
                        "  replanned at {:.2} s (47) with rho = {}, delta = {:?}: t_f = {tf:.4} s",
                        r.time, r.margin, r.loss
                    );
                    if let Some(p) = self.paper.replanned_tf {
                        s += &format!(" (paper: {p} s)");
                    }
                    s += &format!(
                        "; from x = {:.3} m, x' = {:.3} m/s, y = {:.3} m, y' = {:.3} m/s\n",
                        r.start_x[0], r.start_x[1], r.start_y[0], r.start_y[1]
                    );
                    for a in &r.rotors_after {
                        s += &format!(
                            "    after replanning, rotor {}: thrust in [{:.4}, {:.4}] (bound 1 - delta = {}), saturated {} steps\n",
                            a.rotor, a.min, a.max, 1.0 - a.final_loss, a.saturated_steps
                        );
                    }
                }
                (None, Some(e)) => s += &format!("  replanning at {:.2} s failed: {e}\n", r.time),
                _ => {}
            }
        }
        if let Some(t) = self.crash_time {
            s += &format!(
                "  CRASHED at t = {t:.3} s: the vehicle went below the ground plane z = {} m\n",
                self.ground
            );
        }
        s += &format!(
            "  final position error {:.4} m at t = {:.2} s: goal {}reached (tolerance {} m); largest tracking error {:.3} m\n",
            self.final_position_error,
            self.t_end,
            if self.goal_reached { "" } else { "NOT " },
            self.goal_tolerance,
            self.max_tracking_error
        );
        for r in &self.rotors {
            s += &format!(
                "  rotor {}: thrust in [{:.4}, {:.4}], command in [{:.4}, {:.4}], saturated {} steps, loss {}\n",
                r.rotor, r.min, r.max, r.command_min, r.command_max, r.saturated_steps, r.final_loss
            );
        }
        s
    }
}

fn dist(a: &[f64; 3], b: &[f64; 3]) -> f64 {
    ((a[0] - b[0]).powi(2) + (a[1] - b[1]).powi(2) + (a[2] - b[2]).powi(2)).sqrt()
}
