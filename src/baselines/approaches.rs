//! The baselines of Table I as planners of the minimal-time problem (29)/(47), each a
//! different way of evaluating the constraints at a candidate `t_f`, all solved by the
//! same outer solver ([`super::solver::min_time`]):
//!
//! 1. [`Model5Sampled`]: model (5), thrusts (23) from (19)-(21), checked on a uniform grid;
//! 2. [`Model6Sampled`]: model (6), thrusts from (28), checked on the same grid;
//! 4. [`Model6NumericRoots`]: model (6), extrema at the real roots of `dT_i/dtau` in
//!    `[0, 1]` found as companion-matrix eigenvalues (nalgebra), plus the two ends: exact
//!    up to the root finder's rounding, like the generated planner (approach 3).
//!
//! Each is built from a [`Mission`] (input checks, the boundary-value basis) and then
//! solves from an initial guess. They solve the minimal-time problem whatever
//! `mission.objective` says, under the model they are named after whatever `mission.model`
//! says. The per-`t_f` work allocates nothing: fixed arrays, Horner evaluation.

use planner::{Constraint, Degrees, Mission, Model, PlanError, Side};

use super::bounds::{Bounds, Violation};
use super::flat::FlatReference;
use super::grid::{min_max, Grid};
use super::model5::{Model5Trajectory, SmallAngleModel};
use super::model6::HoverModel;
use super::roots::unit_interval_roots;
use super::solver::{self, Evaluation, Solution};
use planner::{TauPoly, MAX_COEFFS};

/// Largest number of grid points per evaluation (`horizon / step`).
pub const MAX_GRID_POINTS: f64 = 1e9;

/// A planner that evaluates the constraints of (29)/(47) at any `t_f` and hands them to
/// the shared outer solver.
pub trait Baseline {
    /// The constraint evaluation at `tf > 0`.
    fn violation(&self, tf: f64) -> Evaluation;
    /// Largest `t_f` searched.
    fn horizon(&self) -> f64;
    /// The minimal feasible `t_f` found from `guess` by [`solver::min_time`].
    fn solve(&self, guess: f64) -> Result<Solution, PlanError> {
        solver::min_time(guess, self.horizon(), |t| self.violation(t))
    }
}

/// The extrema of the four thrusts (and of pitch and roll when bounded) at one `t_f`.
#[derive(Clone, Copy, Debug, PartialEq)]
pub struct Extrema {
    /// Smallest thrust of each rotor.
    pub thrust_min: [f64; 4],
    /// Largest thrust of each rotor.
    pub thrust_max: [f64; 4],
    /// Smallest `(theta*, phi*)`; `+inf` when no angle is bounded.
    pub angle_min: [f64; 2],
    /// Largest `(theta*, phi*)`; `-inf` when no angle is bounded.
    pub angle_max: [f64; 2],
}

impl Extrema {
    fn violation(&self, bounds: &Bounds) -> Violation {
        let v = bounds.thrust_violation(&self.thrust_min, &self.thrust_max);
        let v = bounds.angle_violation(v, 0, self.angle_min[0], self.angle_max[0]);
        bounds.angle_violation(v, 1, self.angle_min[1], self.angle_max[1])
    }
}

fn grid_for(mission: &Mission, step: f64) -> Result<Grid, PlanError> {
    if !(step.is_finite() && step > 0.0 && mission.horizon / step <= MAX_GRID_POINTS) {
        return Err(PlanError::InvalidInput {
            field: "grid_step",
            index: None,
            value: step,
            requirement: "finite, > 0 and >= horizon / 1e9",
        });
    }
    Ok(Grid { step })
}

/// Approach 1 of Table I: model (5) without algebraic constraints.
#[derive(Clone, Copy, Debug)]
pub struct Model5Sampled {
    reference: FlatReference,
    model: SmallAngleModel,
    bounds: Bounds,
    grid: Grid,
    horizon: f64,
}

impl Model5Sampled {
    /// For `mission`, checked on a grid of `step` seconds.
    pub fn new(mission: &Mission, step: f64) -> Result<Self, PlanError> {
        super::validate::check(mission, Model::SmallAngle)?;
        Ok(Model5Sampled {
            reference: FlatReference::new(mission),
            model: SmallAngleModel::new(&mission.vehicle),
            bounds: Bounds::new(&mission.limits),
            grid: grid_for(mission, step)?,
            horizon: mission.horizon,
        })
    }

    /// The sampled extrema at `tf`, or (`Err`) the smallest `F1'' + g` where it is `<= 0`.
    pub fn extrema(&self, tf: f64) -> Result<Extrema, f64> {
        let f = self.reference.at(tf);
        let tr = Model5Trajectory::new(self.reference.degrees, &f, tf);
        let e = tr.sampled_extrema(&self.model, self.grid.points(tf), self.bounds.has_angles());
        if e.collective_min <= 0.0 || e.collective_min.is_nan() {
            return Err(e.collective_min);
        }
        Ok(Extrema {
            thrust_min: e.thrust_min,
            thrust_max: e.thrust_max,
            angle_min: e.angle_min,
            angle_max: e.angle_max,
        })
    }
}

impl Baseline for Model5Sampled {
    fn violation(&self, tf: f64) -> Evaluation {
        self.extrema(tf).map(|e| e.violation(&self.bounds))
    }
    fn horizon(&self) -> f64 {
        self.horizon
    }
}

#[derive(Clone, Copy, Debug)]
struct Hover {
    reference: FlatReference,
    model: HoverModel,
    bounds: Bounds,
    horizon: f64,
}

impl Hover {
    fn new(mission: &Mission) -> Result<Self, PlanError> {
        super::validate::check(mission, Model::Hover)?;
        Ok(Hover {
            reference: FlatReference::new(mission),
            model: HoverModel::new(&mission.vehicle),
            bounds: Bounds::new(&mission.limits),
            horizon: mission.horizon,
        })
    }
}

/// Approach 2 of Table I: model (6) without algebraic constraints.
#[derive(Clone, Copy, Debug)]
pub struct Model6Sampled {
    hover: Hover,
    grid: Grid,
}

impl Model6Sampled {
    /// For `mission`, checked on a grid of `step` seconds.
    pub fn new(mission: &Mission, step: f64) -> Result<Self, PlanError> {
        Ok(Model6Sampled {
            hover: Hover::new(mission)?,
            grid: grid_for(mission, step)?,
        })
    }

    /// The sampled extrema at `tf`.
    pub fn extrema(&self, tf: f64) -> Extrema {
        let h = &self.hover;
        let f = h.reference.at(tf);
        let t = h.model.thrust_polys(&f, tf);
        let pts = self.grid.points(tf);
        // T_i has 2 k_xy - 2 coefficients, the angles 2 k_xy.
        let (thrust_min, thrust_max) = match h.reference.degrees {
            Degrees::D3_7 => min_max::<4, 4>(&t, pts),
            Degrees::D5_9 => min_max::<4, 6>(&t, pts),
        };
        let (mut angle_min, mut angle_max) = ([f64::INFINITY; 2], [f64::NEG_INFINITY; 2]);
        if h.bounds.has_angles() {
            let a = h.model.angle_polys(&f, tf);
            (angle_min, angle_max) = match h.reference.degrees {
                Degrees::D3_7 => min_max::<2, 6>(&a, pts),
                Degrees::D5_9 => min_max::<2, 8>(&a, pts),
            };
        }
        Extrema {
            thrust_min,
            thrust_max,
            angle_min,
            angle_max,
        }
    }
}

impl Baseline for Model6Sampled {
    fn violation(&self, tf: f64) -> Evaluation {
        Ok(self.extrema(tf).violation(&self.hover.bounds))
    }
    fn horizon(&self) -> f64 {
        self.hover.horizon
    }
}

/// Approach 4 (beyond the paper): model (6), extrema from a general numeric root finder.
#[derive(Clone, Copy, Debug)]
pub struct Model6NumericRoots {
    hover: Hover,
}

/// Extrema of `p` over `[0, 1]`: at the ends and at the real roots of `p'` in `[0, 1]`.
/// `None` when the root finder fails.
#[inline]
fn poly_extrema(p: &TauPoly) -> Option<(f64, f64)> {
    let mut roots = [0.0; MAX_COEFFS];
    let n = unit_interval_roots(&p.derivative(), &mut roots)?;
    let (a, b) = (p.eval(0.0), p.eval(1.0));
    let (mut lo, mut hi) = (a.min(b), a.max(b));
    for &r in &roots[..n] {
        let v = p.eval(r);
        lo = lo.min(v);
        hi = hi.max(v);
    }
    Some((lo, hi))
}

impl Model6NumericRoots {
    /// For `mission`.
    pub fn new(mission: &Mission) -> Result<Self, PlanError> {
        Ok(Model6NumericRoots {
            hover: Hover::new(mission)?,
        })
    }

    /// The exact extrema at `tf`, or (`Err`) the constraint whose polynomial the root
    /// finder could not solve.
    pub fn extrema(&self, tf: f64) -> Result<Extrema, Constraint> {
        let h = &self.hover;
        let f = h.reference.at(tf);
        let t = h.model.thrust_polys(&f, tf);
        let mut e = Extrema {
            thrust_min: [0.0; 4],
            thrust_max: [0.0; 4],
            angle_min: [f64::INFINITY; 2],
            angle_max: [f64::NEG_INFINITY; 2],
        };
        for i in 0..4 {
            let (lo, hi) = poly_extrema(&t[i]).ok_or(Constraint::Thrust {
                rotor: i as u8,
                side: Side::Upper,
            })?;
            e.thrust_min[i] = lo;
            e.thrust_max[i] = hi;
        }
        if h.bounds.has_angles() {
            let a = h.model.angle_polys(&f, tf);
            let bounded = [h.bounds.pitch.is_some(), h.bounds.roll.is_some()];
            for i in 0..2 {
                if bounded[i] {
                    let (lo, hi) = poly_extrema(&a[i]).ok_or(if i == 0 {
                        Constraint::Pitch { side: Side::Upper }
                    } else {
                        Constraint::Roll { side: Side::Upper }
                    })?;
                    e.angle_min[i] = lo;
                    e.angle_max[i] = hi;
                }
            }
        }
        Ok(e)
    }
}

impl Baseline for Model6NumericRoots {
    fn violation(&self, tf: f64) -> Evaluation {
        Ok(match self.extrema(tf) {
            Ok(e) => e.violation(&self.hover.bounds),
            // An unsolved polynomial counts as violated (the solver moves towards larger t_f).
            Err(constraint) => Violation {
                value: f64::INFINITY,
                constraint,
            },
        })
    }
    fn horizon(&self) -> f64 {
        self.hover.horizon
    }
}
