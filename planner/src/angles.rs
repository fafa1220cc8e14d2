//! The nominal pitch and roll (30) under the hover model and their exact extrema (31).
//!
//! `theta* = F2''/g`, `phi* = -F3''/g`. The generated code holds the coefficients of
//! `s^2 theta*` and `s^2 phi*` in `tau^j s^p` (`s = 1/t_f`, `p <= 4`), so that the bounds
//! `|theta*| <= theta_bar`, `|phi*| <= phi_bar` of (32) become `s^2 theta* - theta_bar s^2 <= 0`
//! (and the mirror): quartic in `s` at a fixed `tau`, like the thrust bounds. Their extrema over
//! `tau` are exact: the closed-form quartic roots of the derivative under 3/7 (degree 5), the
//! derivative ladder under 5/9 (degree 7, see the generated `ladder` module).

use crate::build::weights;
use crate::error::{Constraint, End, PlanError, Side};
use crate::generated::{code, Extremum, D37, D59};
use crate::kernel::NS;
use crate::validate;
use crate::{Degrees, FlatState, Mission};

/// `a[k][j][p]`: coefficient of `tau^j s^p` in `s^2 theta*` (k = 0) and `s^2 phi*` (k = 1).
pub(crate) type AngleCoeffs<const NA: usize> = [[[f64; NS]; NA]; 2];

/// What the generated code provides for the angles of one degree pair.
pub(crate) trait AngleKernel<const NA: usize> {
    /// The prepared coefficients.
    fn angle_coeffs(start: &FlatState, goal: &FlatState, w: &[f64; 6]) -> AngleCoeffs<NA>;
    /// `theta*` and `phi*` in `tau` at `s`.
    fn angle_at(a: &AngleCoeffs<NA>, s: f64) -> [[f64; NA]; 2];
    /// Exact extrema over `tau` in `[0, 1]`.
    fn angle_extrema(p: &[f64; NA]) -> Extremum;
}

impl AngleKernel<8> for D59 {
    #[inline]
    fn angle_coeffs(start: &FlatState, goal: &FlatState, w: &[f64; 6]) -> AngleCoeffs<8> {
        code::angles::d59::angle_coeffs(start, goal, w)
    }
    #[inline]
    fn angle_at(a: &AngleCoeffs<8>, s: f64) -> [[f64; 8]; 2] {
        code::angles::d59::angle_at(a, s)
    }
    #[inline]
    fn angle_extrema(p: &[f64; 8]) -> Extremum {
        code::angles::d59::angle_extrema(p)
    }
}

impl AngleKernel<6> for D37 {
    #[inline]
    fn angle_coeffs(start: &FlatState, goal: &FlatState, w: &[f64; 6]) -> AngleCoeffs<6> {
        code::angles::d37::angle_coeffs(start, goal, w)
    }
    #[inline]
    fn angle_at(a: &AngleCoeffs<6>, s: f64) -> [[f64; 6]; 2] {
        code::angles::d37::angle_at(a, s)
    }
    #[inline]
    fn angle_extrema(p: &[f64; 6]) -> Extremum {
        code::angles::d37::angle_extrema(p)
    }
}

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

#[allow(clippy::large_enum_variant)]
enum Prepared {
    D59(AngleCoeffs<8>),
    D37(AngleCoeffs<6>),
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
    inner: Prepared,
}

fn to_extrema(e: &Extremum, tf: f64) -> AngleExtrema {
    AngleExtrema {
        min: e.min,
        t_min: e.at_min * tf,
        max: e.max,
        t_max: e.at_max * tf,
    }
}

impl AngleConstraints {
    /// Validate `mission` (as [`crate::evaluate_at`]) and prepare its angles.
    pub fn new(mission: &Mission) -> Result<Self, PlanError> {
        validate::mission(mission)?;
        if !crate::features::ANGLES {
            return Err(crate::features::angles_disabled());
        }
        crate::hover_model_only(
            mission,
            "the pitch and roll bounds (32) under the small-angle model (5)",
        )?;
        let w = weights(mission);
        let (start, goal) = mission.relative_ends();
        let inner = match mission.degrees {
            Degrees::D5_9 => Prepared::D59(D59::angle_coeffs(&start, &goal, &w)),
            Degrees::D3_7 => Prepared::D37(D37::angle_coeffs(&start, &goal, &w)),
        };
        Ok(AngleConstraints { inner })
    }

    /// `[pitch, roll]` extrema over `[0, tf]`.
    pub fn extrema_at(&self, tf: f64) -> [AngleExtrema; 2] {
        let s = 1.0 / tf;
        match &self.inner {
            Prepared::D59(a) => {
                let t = D59::angle_at(a, s);
                [
                    to_extrema(&D59::angle_extrema(&t[0]), tf),
                    to_extrema(&D59::angle_extrema(&t[1]), tf),
                ]
            }
            Prepared::D37(a) => {
                let t = D37::angle_at(a, s);
                [
                    to_extrema(&D37::angle_extrema(&t[0]), tf),
                    to_extrema(&D37::angle_extrema(&t[1]), tf),
                ]
            }
        }
    }
}
