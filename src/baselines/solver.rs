//! The outer solver shared by the baselines of Table I (approaches 1, 2 and 4): the role
//! fmincon plays in the paper, for the one-variable problem
//!
//! `minimise t_f  subject to  c(t_f) <= 0`, `c` = the largest constraint violation (29)/(47).
//!
//! From the initial guess it brackets the feasibility boundary (geometric steps of
//! [`BRACKET_FACTOR`], down from a feasible guess, up from an infeasible one, never beyond
//! the horizon), then closes the bracket `[infeasible, feasible]` with the Illinois variant
//! of regula falsi on `c` (bisection where `c` is not finite, e.g. where model (5) is
//! singular, or where the secant step leaves the bracket) until its width is at most
//! [`REL_TOL`] `t_f`. It returns the feasible end. When `c` changes sign more than once
//! (possible for general boundary states, never for rest-to-rest) this is the boundary
//! nearest the guess: a local solution, as fmincon's is.
//!
//! Because all three baselines share it, their comparison isolates how the constraints are
//! evaluated.

use planner::{Constraint, PlanError};

use super::bounds::Violation;

/// Relative width of the final bracket.
pub const REL_TOL: f64 = 1e-9;
/// Step factor of the bracketing search.
pub const BRACKET_FACTOR: f64 = 1.25;
/// Constraint evaluations allowed per solve.
pub const MAX_EVALUATIONS: u32 = 200;
/// The bracketing search down from a feasible guess stops below this `t_f` (s).
pub const MIN_TF: f64 = 1e-6;

/// A solution of the minimal-time problem.
#[derive(Clone, Copy, Debug, PartialEq)]
pub struct Solution {
    /// The minimal feasible `t_f`, s.
    pub tf: f64,
    /// The constraint closest to binding at `t_f`.
    pub binding: Constraint,
    /// Its violation there (`<= 0`).
    pub violation: f64,
    /// How many times the constraints were evaluated.
    pub evaluations: u32,
}

/// What a constraint evaluation at one `t_f` found: the worst violation, or (`Err`) that
/// the model is singular there (model (5): `F1'' + g` reaches the value given, `<= 0`).
pub type Evaluation = Result<Violation, f64>;

fn value(e: &Evaluation) -> f64 {
    match e {
        Ok(v) if v.value.is_nan() => f64::INFINITY,
        Ok(v) => v.value,
        Err(_) => f64::INFINITY,
    }
}

/// The smallest feasible `t_f` near `guess`, in `(0, horizon]`, for constraint evaluation `c`.
pub fn min_time<F: FnMut(f64) -> Evaluation>(
    guess: f64,
    horizon: f64,
    mut c: F,
) -> Result<Solution, PlanError> {
    if !(guess.is_finite() && guess > 0.0 && guess <= horizon) {
        return Err(PlanError::InvalidInput {
            field: "initial_guess",
            index: None,
            value: guess,
            requirement: "finite, > 0 and <= horizon",
        });
    }
    let mut evaluations = 0u32;
    let mut eval = |t: f64, n: &mut u32| {
        *n += 1;
        c(t)
    };
    // Bracket: lo infeasible, hi feasible.
    let first = eval(guess, &mut evaluations);
    let (mut lo, mut clo, mut hi, mut ehi);
    if value(&first) <= 0.0 {
        hi = guess;
        ehi = first;
        loop {
            let t = hi / BRACKET_FACTOR;
            if t < MIN_TF {
                return Err(PlanError::NotConverged { tf: hi });
            }
            let e = eval(t, &mut evaluations);
            if value(&e) > 0.0 {
                lo = t;
                clo = value(&e);
                break;
            }
            hi = t;
            ehi = e;
        }
    } else {
        lo = guess;
        clo = value(&first);
        let mut last = first;
        loop {
            if lo >= horizon {
                let (constraint, violation) = match last {
                    Ok(v) => (v.constraint, v.value),
                    Err(c) => {
                        return Err(PlanError::CollectiveThrustNotPositive { tf: lo, value: c })
                    }
                };
                return Err(PlanError::NoFeasibleTime {
                    horizon,
                    constraint,
                    violation,
                });
            }
            let t = (lo * BRACKET_FACTOR).min(horizon);
            let e = eval(t, &mut evaluations);
            if value(&e) <= 0.0 {
                hi = t;
                ehi = e;
                break;
            }
            lo = t;
            clo = value(&e);
            last = e;
        }
    }
    // Illinois regula falsi on [lo, hi].
    let mut chi = value(&ehi);
    let mut side = 0i8; // which end moved last: -1 lo, +1 hi
    while hi - lo > REL_TOL * hi {
        if evaluations >= MAX_EVALUATIONS {
            return Err(PlanError::NotConverged { tf: hi });
        }
        let mid = 0.5 * (lo + hi);
        let mut t = if clo.is_finite() && clo > chi {
            (lo * chi - hi * clo) / (chi - clo)
        } else {
            mid
        };
        if !(t > lo && t < hi) {
            t = mid;
        }
        // At least a fraction of the tolerance away from either end (as in Brent's
        // method): once one end sits on the boundary, the next point settles the other.
        let min_step = 0.4 * REL_TOL * hi;
        t = t.clamp(lo + min_step, hi - min_step);
        let e = eval(t, &mut evaluations);
        let v = value(&e);
        if v <= 0.0 {
            hi = t;
            chi = v;
            ehi = e;
            if side == 1 {
                clo *= 0.5;
            }
            side = 1;
        } else {
            lo = t;
            clo = v;
            if side == -1 {
                chi *= 0.5;
            }
            side = -1;
        }
    }
    match ehi {
        Ok(v) => Ok(Solution {
            tf: hi,
            binding: v.constraint,
            violation: v.value,
            evaluations,
        }),
        // Unreachable: the feasible end always has a finite violation <= 0.
        Err(c) => Err(PlanError::CollectiveThrustNotPositive { tf: hi, value: c }),
    }
}

#[cfg(test)]
mod tests {
    use super::*;
    use planner::Side;

    fn viol(value: f64) -> Evaluation {
        Ok(Violation {
            value,
            constraint: Constraint::Thrust {
                rotor: 1,
                side: Side::Upper,
            },
        })
    }

    #[test]
    fn finds_the_feasibility_boundary_from_either_side() {
        // c(t) = 50 / t^2 - 1: boundary at sqrt(50).
        let root = 50f64.sqrt();
        for guess in [1.0, 3.0, 7.0, 7.2, 20.0, 900.0] {
            let s = min_time(guess, 1000.0, |t| viol(50.0 / (t * t) - 1.0)).unwrap();
            assert!(
                s.tf >= root && s.tf - root <= 2e-9 * root,
                "{guess}: {}",
                s.tf
            );
            assert!(s.violation <= 0.0);
            assert!(s.evaluations < 60, "{guess}: {}", s.evaluations);
        }
    }

    #[test]
    fn singular_region_and_errors() {
        // Singular below 2, violated below 3.
        let c = |t: f64| if t < 2.0 { Err(-1.0) } else { viol(3.0 - t) };
        let s = min_time(1.0, 10.0, c).unwrap();
        assert!((s.tf - 3.0).abs() < 1e-8);
        let s = min_time(9.0, 10.0, c).unwrap();
        assert!((s.tf - 3.0).abs() < 1e-8);
        assert!(matches!(
            min_time(1.0, 10.0, |_| viol(1.0)),
            Err(PlanError::NoFeasibleTime { horizon, violation, .. }) if horizon == 10.0 && violation == 1.0
        ));
        assert!(matches!(
            min_time(f64::NAN, 10.0, |_| viol(-1.0)),
            Err(PlanError::InvalidInput {
                field: "initial_guess",
                ..
            })
        ));
        assert!(matches!(
            min_time(1.0, 10.0, |_| viol(-1.0)),
            Err(PlanError::NotConverged { .. })
        ));
    }
}
