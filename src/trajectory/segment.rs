//! One segment of the piecewise trajectory, as `--json` prints it (design.md §4b).

use planner::{Constraint, Leg, Side};
use serde::Serialize;

/// A constraint tight (or closest to it), in the JSON output.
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
            side: match side {
                Side::Lower => "lower",
                Side::Upper => "upper",
            },
            time,
            value,
            bound,
        }
    }
}

/// One leg: `{t0, duration, x, y, z, yaw, binding, thrust_min, thrust_max}`.
///
/// `x`, `y`, `z`, `yaw` are the coefficients of the polynomial in `t - t0` (s), lowest power
/// first (degree + 1 entries); times (`t0`, `binding.time`) are from the trajectory's start.
#[derive(Serialize, Clone, Debug, PartialEq)]
pub struct Segment {
    /// Start time, s.
    pub t0: f64,
    /// Duration, s.
    pub duration: f64,
    /// x(t) coefficients, m s^-j.
    pub x: Vec<f64>,
    /// y(t) coefficients.
    pub y: Vec<f64>,
    /// z(t) coefficients.
    pub z: Vec<f64>,
    /// yaw(t) coefficients, rad s^-j.
    pub yaw: Vec<f64>,
    /// The leg's binding constraint (for a fixed leg or an energy objective: the closest).
    pub binding: BindingSummary,
    /// Each rotor's smallest normalised thrust (23) over the leg.
    pub thrust_min: [f64; 4],
    /// Each rotor's largest normalised thrust over the leg.
    pub thrust_max: [f64; 4],
    /// Whether the duration was given (not in the JSON: the mission file says it).
    #[serde(skip)]
    pub fixed: bool,
}

/// The coefficients into `out` (emptied first), -0 written as 0.
fn coefficients(p: &planner::TimePoly, mut out: Vec<f64>) -> Vec<f64> {
    out.clear();
    out.extend(p.coefficients().iter().map(|c| c + 0.0));
    out
}

impl Segment {
    /// The segment of `leg`.
    pub fn new(leg: &Leg) -> Self {
        Self::with_lists(leg, Default::default())
    }

    /// `*self = Segment::new(leg)`, with the coefficient lists of `self` reused.
    pub fn set_leg(&mut self, leg: &Leg) {
        let lists = [&mut self.x, &mut self.y, &mut self.z, &mut self.yaw].map(std::mem::take);
        *self = Self::with_lists(leg, lists);
    }

    /// The segment of `leg`, its coefficients written into `[x, y, z, yaw]`.
    fn with_lists(leg: &Leg, [x, y, z, yaw]: [Vec<f64>; 4]) -> Self {
        let p = &leg.plan;
        let polys = p.time_polys();
        let b = &p.binding;
        Segment {
            t0: leg.t0,
            duration: p.tf,
            x: coefficients(&polys.x, x),
            y: coefficients(&polys.y, y),
            z: coefficients(&polys.z, z),
            yaw: coefficients(&polys.yaw, yaw),
            binding: BindingSummary::from_constraint(
                b.constraint,
                leg.t0 + b.time,
                b.value,
                b.bound,
            ),
            thrust_min: p.extrema.map(|e| e.min),
            thrust_max: p.extrema.map(|e| e.max),
            fixed: leg.fixed,
        }
    }
}
