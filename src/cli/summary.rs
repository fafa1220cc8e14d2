//! What `quadplan plan` prints about a [`Plan`]: one JSON object (`--json`, `--jsonl`) or a
//! few lines for a person.

use std::fmt::Write as _;
use std::ops::Range;

use planner::{Leg, Mission, Plan};
use serde::Serialize;

use crate::mission_file::{DegreesName, ModelName, ObjectiveSpec};
pub use crate::trajectory::BindingSummary;
use crate::trajectory::{Segment, Trajectory};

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
    /// The piecewise trajectory, one segment per leg (one for a mission without waypoints).
    pub segments: Vec<Segment>,
}

impl PlanSummary {
    /// The summary of a one-leg `plan`.
    pub fn new(plan: &Plan) -> Self {
        let leg = Leg {
            t0: 0.0,
            plan: *plan,
            fixed: false,
            violation: None,
        };
        Self::of_legs(&[leg])
    }

    /// The summary of a planned route: `tf` the total duration, `energy` the sum over the
    /// legs, each rotor's extrema over all legs (times from the start), `binding` the leg
    /// binding closest to its bound (the first on a tie).
    pub fn from_trajectory(t: &Trajectory) -> Self {
        Self::of_legs(&t.legs)
    }

    /// `*self = PlanSummary::from_trajectory(t)`, with the lists of `self` reused (a batch's
    /// answers without allocating).
    pub fn set_trajectory(&mut self, t: &Trajectory) {
        let segments = std::mem::take(&mut self.segments);
        *self = Self::of_legs_reusing(&t.legs, segments);
    }

    fn of_legs(legs: &[Leg]) -> Self {
        Self::of_legs_reusing(legs, Vec::new())
    }

    /// [`PlanSummary::of_legs`] with its segments written over those of `segments`.
    fn of_legs_reusing(legs: &[Leg], mut segments: Vec<Segment>) -> Self {
        let m = &legs[0].plan.mission;
        let bounds = |i: usize| m.limits.thrust_bounds(i);
        let mut thrust_min = [f64::INFINITY; 4];
        let mut thrust_max = [f64::NEG_INFINITY; 4];
        let mut t_thrust_min = [0.0; 4];
        let mut t_thrust_max = [0.0; 4];
        for leg in legs {
            for (i, e) in leg.plan.extrema.iter().enumerate() {
                if e.min < thrust_min[i] {
                    thrust_min[i] = e.min;
                    t_thrust_min[i] = leg.t0 + e.t_min;
                }
                if e.max > thrust_max[i] {
                    thrust_max[i] = e.max;
                    t_thrust_max[i] = leg.t0 + e.t_max;
                }
            }
        }
        let slack = |l: &Leg| (l.plan.binding.value - l.plan.binding.bound).abs();
        let tight = legs
            .iter()
            .fold(&legs[0], |a, l| if slack(l) < slack(a) { l } else { a });
        let b = &tight.plan.binding;
        PlanSummary {
            tf: planner::route_duration(legs),
            energy: legs.iter().map(|l| l.plan.energy).sum(),
            thrust_min,
            thrust_max,
            t_thrust_min,
            t_thrust_max,
            thrust_lower: [bounds(0).0, bounds(1).0, bounds(2).0, bounds(3).0],
            thrust_upper: core::array::from_fn(|i| {
                (!m.limits.skip_upper[i]).then_some(bounds(i).1)
            }),
            binding: BindingSummary::from_constraint(
                b.constraint,
                tight.t0 + b.time,
                b.value,
                b.bound,
            ),
            objective: m.objective.into(),
            degrees: m.degrees.into(),
            model: m.model.into(),
            segments: {
                segments.truncate(legs.len());
                for (i, leg) in legs.iter().enumerate() {
                    match segments.get_mut(i) {
                        Some(g) => g.set_leg(leg),
                        None => segments.push(Segment::new(leg)),
                    }
                }
                segments
            },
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
        if self.segments.len() > 1 {
            let _ = writeln!(s);
            let _ = writeln!(s, "leg  t0 (s)      duration (s)              binding");
            for (i, g) in self.segments.iter().enumerate() {
                let b = &g.binding;
                let what = match b.rotor {
                    Some(r) => format!("rotor {r} {}", b.side),
                    None => format!("{} {}", b.side, b.constraint),
                };
                let _ = writeln!(
                    s,
                    "{:<3}  {:<11.6}  {:<12.6} {:<11}  {what} at t = {:.4} s: {:.6} against {:.6}",
                    i + 1,
                    g.t0,
                    g.duration,
                    if g.fixed { "(fixed)" } else { "(optimised)" },
                    b.time,
                    b.value,
                    b.bound
                );
            }
        }
        s
    }
}

/// `serde_json::to_writer` of a [`PlanSummary`], written directly: the same bytes (compact
/// form, fields in declaration order, numbers by serde_json's own formatter `zmij`, a
/// non-finite number as `null`), without serde's per-field calls and key escaping
/// (`tests::the_direct_json_is_serde_json_s`).
pub fn write_json(out: &mut Vec<u8>, s: &PlanSummary) {
    out.extend_from_slice(b"{\"tf\":");
    num(out, s.tf);
    out.extend_from_slice(b",\"energy\":");
    num(out, s.energy);
    out.extend_from_slice(b",\"thrust_min\":");
    let thrust_min = written(out, |out| nums(out, &s.thrust_min));
    out.extend_from_slice(b",\"thrust_max\":");
    let thrust_max = written(out, |out| nums(out, &s.thrust_max));
    out.extend_from_slice(b",\"t_thrust_min\":");
    nums(out, &s.t_thrust_min);
    out.extend_from_slice(b",\"t_thrust_max\":");
    nums(out, &s.t_thrust_max);
    out.extend_from_slice(b",\"thrust_lower\":");
    nums(out, &s.thrust_lower);
    out.extend_from_slice(b",\"thrust_upper\":[");
    for (i, u) in s.thrust_upper.iter().enumerate() {
        if i > 0 {
            out.push(b',');
        }
        match u {
            Some(v) => num(out, *v),
            None => out.extend_from_slice(b"null"),
        }
    }
    out.extend_from_slice(b"],\"binding\":");
    let top = written(out, |out| binding(out, &s.binding));
    out.extend_from_slice(b",\"objective\":");
    match s.objective {
        ObjectiveSpec::Time => out.extend_from_slice(b"\"time\""),
        ObjectiveSpec::Energy => out.extend_from_slice(b"\"energy\""),
        ObjectiveSpec::Weighted(a) => {
            out.extend_from_slice(b"{\"weighted\":");
            num(out, a);
            out.push(b'}');
        }
    }
    out.extend_from_slice(match s.degrees {
        DegreesName::D3_7 => b",\"degrees\":\"3/7\"",
        DegreesName::D5_9 => b",\"degrees\":\"5/9\"",
    });
    out.extend_from_slice(match s.model {
        ModelName::Hover => b",\"model\":\"hover\"".as_slice(),
        ModelName::SmallAngle => b",\"model\":\"small-angle\"".as_slice(),
    });
    out.extend_from_slice(b",\"segments\":[");
    for (i, g) in s.segments.iter().enumerate() {
        if i > 0 {
            out.push(b',');
        }
        out.extend_from_slice(b"{\"t0\":");
        num(out, g.t0);
        out.extend_from_slice(b",\"duration\":");
        num(out, g.duration);
        out.extend_from_slice(b",\"x\":");
        nums(out, &g.x);
        out.extend_from_slice(b",\"y\":");
        nums(out, &g.y);
        out.extend_from_slice(b",\"z\":");
        nums(out, &g.z);
        out.extend_from_slice(b",\"yaw\":");
        nums(out, &g.yaw);
        // A one-leg plan's segment repeats the plan's binding and extrema: their text again.
        out.extend_from_slice(b",\"binding\":");
        if same_binding(&g.binding, &s.binding) {
            out.extend_from_within(top.clone());
        } else {
            binding(out, &g.binding);
        }
        out.extend_from_slice(b",\"thrust_min\":");
        again(out, &g.thrust_min, &s.thrust_min, &thrust_min);
        out.extend_from_slice(b",\"thrust_max\":");
        again(out, &g.thrust_max, &s.thrust_max, &thrust_max);
        out.push(b'}');
    }
    out.extend_from_slice(b"]}");
}

/// Where `write` wrote in `out`.
fn written(out: &mut Vec<u8>, write: impl FnOnce(&mut Vec<u8>)) -> Range<usize> {
    let start = out.len();
    write(out);
    start..out.len()
}

/// `nums(v)`, as the text at `at` that `nums(same)` wrote where `v` is `same` bit for bit.
fn again(out: &mut Vec<u8>, v: &[f64; 4], same: &[f64; 4], at: &Range<usize>) {
    if v.iter().zip(same).all(|(a, b)| a.to_bits() == b.to_bits()) {
        out.extend_from_within(at.clone());
    } else {
        nums(out, v);
    }
}

/// `a` and `b` are written alike.
fn same_binding(a: &BindingSummary, b: &BindingSummary) -> bool {
    (a.constraint, a.rotor, a.side) == (b.constraint, b.rotor, b.side)
        && [a.time, a.value, a.bound]
            .iter()
            .zip([b.time, b.value, b.bound])
            .all(|(x, y)| x.to_bits() == y.to_bits())
}

/// A number as serde_json writes an `f64`.
#[inline]
fn num(out: &mut Vec<u8>, v: f64) {
    if v.is_finite() {
        let mut b = zmij::Buffer::new();
        out.extend_from_slice(b.format_finite(v).as_bytes());
    } else {
        out.extend_from_slice(b"null");
    }
}

fn nums(out: &mut Vec<u8>, v: &[f64]) {
    out.push(b'[');
    for (i, &x) in v.iter().enumerate() {
        if i > 0 {
            out.push(b',');
        }
        num(out, x);
    }
    out.push(b']');
}

/// A string as serde_json writes it (the plain ones directly, any other through serde_json).
pub(super) fn string(out: &mut Vec<u8>, s: &str) {
    if s.bytes().all(|b| b >= 0x20 && b != b'"' && b != b'\\') {
        out.push(b'"');
        out.extend_from_slice(s.as_bytes());
        out.push(b'"');
    } else {
        // Writing into a Vec cannot fail.
        let _ = serde_json::to_writer(&mut *out, s);
    }
}

fn binding(out: &mut Vec<u8>, b: &BindingSummary) {
    out.extend_from_slice(b"{\"constraint\":");
    string(out, b.constraint);
    out.extend_from_slice(b",\"rotor\":");
    match b.rotor {
        Some(r) => out.extend_from_slice(itoa::Buffer::new().format(r).as_bytes()),
        None => out.extend_from_slice(b"null"),
    }
    out.extend_from_slice(b",\"side\":");
    string(out, b.side);
    out.extend_from_slice(b",\"time\":");
    num(out, b.time);
    out.extend_from_slice(b",\"value\":");
    num(out, b.value);
    out.extend_from_slice(b",\"bound\":");
    num(out, b.bound);
    out.push(b'}');
}

#[cfg(test)]
mod tests {
    use super::*;
    use crate::cli::validate::random_mission;
    use crate::mission_file::MissionRoute;
    use crate::trajectory::Trajectory;

    /// The direct writer gives serde_json's bytes: planned random missions (both degrees and
    /// models, every objective, angle bounds, faults), and summaries with non-finite numbers,
    /// angles binding, unbounded rotors and several segments (a segment's binding and extrema
    /// written again as the plan's text where they are the plan's, bit for bit).
    #[test]
    fn the_direct_json_is_serde_json_s() {
        let check = |s: &PlanSummary| {
            let mut direct = Vec::new();
            write_json(&mut direct, s);
            let serde = serde_json::to_vec(s).unwrap();
            assert_eq!(
                String::from_utf8(direct).unwrap(),
                String::from_utf8(serde).unwrap()
            );
        };
        let mut planned = 0;
        for i in 0..2000 {
            let route = MissionRoute {
                mission: random_mission(5, i),
                waypoints: Vec::new(),
                goal_duration: None,
            };
            if let Ok(t) = Trajectory::plan(route) {
                let mut s = PlanSummary::from_trajectory(&t);
                check(&s);
                planned += 1;
                if i % 7 == 0 {
                    s.tf = f64::NAN;
                    s.energy = f64::INFINITY;
                    s.thrust_upper[1] = None;
                    s.objective = ObjectiveSpec::Weighted(0.25);
                    s.binding = BindingSummary::from_constraint(
                        planner::Constraint::Pitch {
                            side: planner::Side::Lower,
                        },
                        -0.0,
                        1e-300,
                        -1e300,
                    );
                    s.segments.push(s.segments[0].clone());
                    s.segments[1].x.clear();
                    s.segments[1].binding.constraint = "a \"quoted\"\n\\ name";
                    // Segments' extrema other than the plan's (0.0 and -0.0 differ in text).
                    s.thrust_max[3] = -0.0;
                    s.segments[1].thrust_min[0] = f64::NAN;
                    check(&s);
                }
            }
        }
        assert!(planned > 1000, "{planned}");
    }

    /// A summary set from one trajectory after another (`set_trajectory`, as the batch
    /// reuses its lists) is the one made afresh, to its bytes: routes of one to three legs
    /// (waypoints on the way to the goal), both degrees, in turn.
    #[test]
    fn a_reused_summary_is_made_afresh() {
        let mut reused: Option<PlanSummary> = None;
        let mut seen = [0; 4];
        for i in 0..600 {
            let mission = random_mission(11, i);
            let n = (i % 3) as usize;
            let waypoints = (1..=n)
                .map(|k| {
                    let f = k as f64 / (n + 1) as f64;
                    let on = |a: f64, b: f64| a + f * (b - a);
                    let mut state = planner::FlatState::default();
                    state.x[0] = on(mission.start.x[0], mission.goal.x[0]);
                    state.y[0] = on(mission.start.y[0], mission.goal.y[0]);
                    state.z[0] = on(mission.start.z[0], mission.goal.z[0]);
                    planner::Waypoint {
                        state,
                        duration: None,
                    }
                })
                .collect();
            let route = MissionRoute {
                mission,
                waypoints,
                goal_duration: None,
            };
            let Ok(t) = Trajectory::plan(route) else {
                continue;
            };
            let fresh = PlanSummary::from_trajectory(&t);
            let s = match &mut reused {
                Some(s) => {
                    s.set_trajectory(&t);
                    s
                }
                None => reused.insert(fresh.clone()),
            };
            assert_eq!(*s, fresh);
            assert_eq!(
                serde_json::to_vec(s).unwrap(),
                serde_json::to_vec(&fresh).unwrap()
            );
            seen[t.legs.len()] += 1;
        }
        assert!(seen[1] > 50 && seen[2] > 20 && seen[3] > 20, "{seen:?}");
    }
}
