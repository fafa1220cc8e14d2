//! What `quadplan plan` prints about a [`Plan`]: one JSON object (`--json`, `--jsonl`) or a
//! few lines for a person.

use std::fmt::Write as _;

use planner::{Constraint, Mission, Plan, Side};
use serde::Serialize;

use crate::mission_file::{DegreesName, ModelName, ObjectiveSpec};

/// The constraint that decides `t_f`, in the JSON output.
#[derive(Serialize, Clone, Debug, PartialEq)]
pub struct BindingSummary {
    /// `"thrust"`, `"pitch"` or `"roll"`.
    pub constraint: &'static str,
    /// 1-based rotor number for a thrust constraint, `null` for an angle.
    pub rotor: Option<u8>,
    /// `"upper"` or `"lower"`.
    pub side: &'static str,
    /// When the constraint is tight, s.
    pub time: f64,
    /// The thrust (or angle, rad) there.
    pub value: f64,
    /// The bound it meets.
    pub bound: f64,
}

/// A plan, as `quadplan plan --json` prints it (one object, one line).
///
/// Arrays are per rotor, rotor 1 first. `thrust_upper[i]` is `null` when rotor `i + 1`'s
/// upper bound is left out (`limits.ignore_upper`).
#[derive(Serialize, Clone, Debug, PartialEq)]
pub struct PlanSummary {
    /// The duration `t_f`, s.
    pub tf: f64,
    /// The energy index `J` of (34) at `t_f`.
    pub energy: f64,
    /// Each rotor's smallest normalised thrust (23) over `[0, t_f]`.
    pub thrust_min: [f64; 4],
    /// Each rotor's largest normalised thrust over `[0, t_f]`.
    pub thrust_max: [f64; 4],
    /// When each minimum occurs, s.
    pub t_thrust_min: [f64; 4],
    /// When each maximum occurs, s.
    pub t_thrust_max: [f64; 4],
    /// Each rotor's lower bound `rho` (47).
    pub thrust_lower: [f64; 4],
    /// Each rotor's upper bound `1 - delta_i - rho` (47), `null` where left out.
    pub thrust_upper: [Option<f64>; 4],
    /// The binding constraint.
    pub binding: BindingSummary,
    /// The objective, as in mission files.
    pub objective: ObjectiveSpec,
    /// `"5/9"` or `"3/7"`.
    pub degrees: DegreesName,
    /// `"hover"` or `"small-angle"`.
    pub model: ModelName,
}

impl BindingSummary {
    /// A constraint tight (or violated) at `time` with `value` against `bound`.
    pub fn from_constraint(c: Constraint, time: f64, value: f64, bound: f64) -> Self {
        let (constraint, rotor, side) = match c {
            Constraint::Thrust { rotor, side } => ("thrust", Some(rotor + 1), side),
            Constraint::Pitch { side } => ("pitch", None, side),
            Constraint::Roll { side } => ("roll", None, side),
        };
        BindingSummary {
            constraint,
            rotor,
            side: side_name(side),
            time,
            value,
            bound,
        }
    }
}

impl PlanSummary {
    /// The summary of `plan`.
    pub fn new(plan: &Plan) -> Self {
        let m = &plan.mission;
        let b = &plan.binding;
        let e = &plan.extrema;
        let bounds = |i: usize| m.limits.thrust_bounds(i);
        PlanSummary {
            tf: plan.tf,
            energy: plan.energy,
            thrust_min: [e[0].min, e[1].min, e[2].min, e[3].min],
            thrust_max: [e[0].max, e[1].max, e[2].max, e[3].max],
            t_thrust_min: [e[0].t_min, e[1].t_min, e[2].t_min, e[3].t_min],
            t_thrust_max: [e[0].t_max, e[1].t_max, e[2].t_max, e[3].t_max],
            thrust_lower: [bounds(0).0, bounds(1).0, bounds(2).0, bounds(3).0],
            thrust_upper: core::array::from_fn(|i| {
                (!m.limits.skip_upper[i]).then_some(bounds(i).1)
            }),
            binding: BindingSummary::from_constraint(b.constraint, b.time, b.value, b.bound),
            objective: m.objective.into(),
            degrees: m.degrees.into(),
            model: m.model.into(),
        }
    }

    /// The plan for a person: a few lines, each rotor's extrema in a table.
    pub fn text(&self, mission: &Mission) -> String {
        let mut s = String::new();
        let model = match self.model {
            ModelName::Hover => "hover, model (6)",
            ModelName::SmallAngle => "small-angle, model (5)",
        };
        let objective = match self.objective {
            ObjectiveSpec::Time => "minimal time (29)".to_string(),
            ObjectiveSpec::Energy => "minimal energy (39)".to_string(),
            ObjectiveSpec::Weighted(a) => format!("weighted, alpha = {a} (40)"),
        };
        let degrees = match self.degrees {
            DegreesName::D3_7 => "3/7",
            DegreesName::D5_9 => "5/9",
        };
        let _ = writeln!(s, "t_f       {:.6} s", self.tf);
        let b = &self.binding;
        let what = match b.rotor {
            Some(r) => format!("rotor {r} {} thrust bound", b.side),
            None => format!("{} {} bound", b.side, b.constraint),
        };
        let _ = writeln!(
            s,
            "binding   {what} at t = {:.6} s: {:.6} against {:.6}",
            b.time, b.value, b.bound
        );
        let _ = writeln!(s, "energy    J = {:.6} (34)", self.energy);
        let _ = writeln!(
            s,
            "planning  degrees {degrees}, {model}, {objective}, margin {}, horizon {} s",
            // `+ 0.0`: a margin of -0 prints as 0.
            mission.limits.margin + 0.0,
            mission.horizon
        );
        let _ = writeln!(s);
        let _ = writeln!(
            s,
            "rotor  thrust min  at t (s)   thrust max  at t (s)   bounds (47)"
        );
        for i in 0..4 {
            let upper = match self.thrust_upper[i] {
                Some(u) => format!("{u:.4}"),
                None => "none (ignored)".to_string(),
            };
            let _ = writeln!(
                s,
                "{:<5}  {:<10.6}  {:<9.4}  {:<10.6}  {:<9.4}  [{:.4}, {upper}]",
                i + 1,
                self.thrust_min[i],
                self.t_thrust_min[i],
                self.thrust_max[i],
                self.t_thrust_max[i],
                self.thrust_lower[i],
            );
        }
        s
    }
}

fn side_name(side: Side) -> &'static str {
    match side {
        Side::Lower => "lower",
        Side::Upper => "upper",
    }
}
