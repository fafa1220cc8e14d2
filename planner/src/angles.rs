//! The nominal pitch and roll (30) under the hover model and their exact extrema (31).
//!
//! `theta* = F2''/g`, `phi* = -F3''/g`. The generated code holds the coefficients of
//! `s^2 theta*` and `s^2 phi*` in `tau^j s^p` (`s = 1/t_f`, `p <= 4`), so that the bounds
//! `|theta*| <= theta_bar`, `|phi*| <= phi_bar` of (32) become `s^2 theta* - theta_bar s^2 <= 0`
//! (and the mirror): quartic in `s` at a fixed `tau`, like the thrust bounds. Their extrema over
//! `tau` are exact: the closed-form quartic roots of the derivative under 3/7 (degree 5), the
//! derivative ladder under 5/9 (degree 7, see the generated `ladder` module).

use crate::error::{Constraint, End, PlanError, Side};
use crate::kernel::{weights, AngleCoeffs, ByPair, DegreePair, PairMake, PairVisit, PerPair};
use crate::poly::extrema::Extremum;
use crate::{validate, Mission};

/// `[pitch_max, roll_max]`, `+inf` where no bound is given.
pub(crate) fn bounds(m: &Mission) -> [f64; 2] {
    [
        m.limits.pitch_max.unwrap_or(f64::INFINITY),
        m.limits.roll_max.unwrap_or(f64::INFINITY),
    ]
}

/// Under the hover model `theta*(t0) = x''(t0)/g` and `theta*(t_f) = x''(t_f)/g` (and the same
/// for the roll) do not depend on `t_f`: a boundary acceleration beyond the bound makes every
/// `t_f` infeasible.
pub(crate) fn check_boundary(m: &Mission) -> Result<(), PlanError> {
    let g = m.vehicle.gravity;
    let [pmax, rmax] = bounds(m);
    for (end, s) in [(End::Start, &m.start), (End::Goal, &m.goal)] {
        let cases = [(s.x[2] / g, pmax, true), (-s.y[2] / g, rmax, false)];
        for (angle, bound, pitch) in cases {
            if libm::fabs(angle) > bound {
                let side = if angle > 0.0 {
                    Side::Upper
                } else {
                    Side::Lower
                };
                let constraint = if pitch {
                    Constraint::Pitch { side }
                } else {
                    Constraint::Roll { side }
                };
                return Err(PlanError::BoundaryAngleViolation {
                    end,
                    constraint,
                    angle,
                    bound,
                });
            }
        }
    }
    Ok(())
}

/// One angle's extrema over `[0, t_f]`, exact (not sampled), rad and s.
#[derive(Clone, Copy, Debug, PartialEq)]
pub struct AngleExtrema {
    /// Smallest angle, rad.
    pub min: f64,
    /// When it occurs, s.
    pub t_min: f64,
    /// Largest angle, rad.
    pub max: f64,
    /// When it occurs, s.
    pub t_max: f64,
}

/// The prepared angle coefficients of one degree pair.
struct Prepared;
impl PerPair for Prepared {
    type Of<K: DegreePair> = AngleCoeffs<K>;
}

/// The prepared angle coefficients of `m` (of the move relative to the start).
pub(crate) fn prepare<K: DegreePair>(m: &Mission) -> AngleCoeffs<K> {
    let (start, goal) = m.relative_ends();
    K::angle_coeffs(&start, &goal, &weights(m))
}

/// A mission's prepared pitch and roll (30), for their exact extrema (31) at any `t_f`
/// (hover model).
///
/// ```
/// use planner::{AngleConstraints, Degrees, Mission};
/// let a = AngleConstraints::new(&Mission::table_i(Degrees::D5_9)).unwrap();
/// let [pitch, roll] = a.extrema_at(10.0);
/// assert!(pitch.max > 0.0 && roll.min < 0.0); // x and y increase
/// ```
pub struct AngleConstraints {
    inner: ByPair<Prepared>,
}

fn to_extrema(e: &Extremum, tf: f64) -> AngleExtrema {
    AngleExtrema {
        min: e.min,
        t_min: e.at_min * tf,
        max: e.max,
        t_max: e.at_max * tf,
    }
}

struct Prepare<'a>(&'a Mission);
impl PairMake<Prepared> for Prepare<'_> {
    fn make<K: DegreePair>(self) -> AngleCoeffs<K> {
        prepare::<K>(self.0)
    }
}

/// `[pitch, roll]` extrema over `[0, tf]` at `s = 1/tf`.
struct ExtremaAt(f64);
impl PairVisit<Prepared> for ExtremaAt {
    type Output = [AngleExtrema; 2];
    fn visit<K: DegreePair>(self, a: &AngleCoeffs<K>) -> [AngleExtrema; 2] {
        let tf = self.0;
        let t = K::angle_at(a, 1.0 / tf);
        [
            to_extrema(&K::angle_extrema(&t[0]), tf),
            to_extrema(&K::angle_extrema(&t[1]), tf),
        ]
    }
}

impl AngleConstraints {
    /// Validate `mission` (as [`crate::evaluate_at`]) and prepare its angles.
    pub fn new(mission: &Mission) -> Result<Self, PlanError> {
        validate::mission(mission)?;
        if !crate::features::ANGLES {
            return Err(crate::features::angles_disabled());
        }
        validate::hover_model_only(
            mission,
            "the pitch and roll bounds (32) under the small-angle model (5)",
        )?;
        let inner = ByPair::new(mission.degrees, Prepare(mission));
        Ok(AngleConstraints { inner })
    }

    /// `[pitch, roll]` extrema over `[0, tf]`.
    pub fn extrema_at(&self, tf: f64) -> [AngleExtrema; 2] {
        self.inner.visit(ExtremaAt(tf))
    }
}
