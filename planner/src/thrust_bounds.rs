//! The thrust constraints (29)/(47) of one mission under the hover model: the prepared
//! coefficients `c[i][j][p]` of `tau^j s^p` in every rotor's thrust, the exact extrema at one
//! `s = 1/t_f`, and the constraint closest to binding. The search over `s` is
//! [`crate::search`], with these constraints as part of the family in `feasible_set`.

use crate::error::{Constraint, Side};
use crate::kernel::{weights, DegreePair, ThrustCoeffs};
use crate::poly::extrema::Extremum;
use crate::Mission;

/// A mission's prepared constraints for one degree pair.
pub(crate) struct Prepared<K: DegreePair> {
    pub c: ThrustCoeffs<K>,
    pub lower: f64,
    /// Upper bound per rotor; `+inf` when left out.
    pub upper: [f64; 4],
}

/// The lower bound `rho` and each rotor's upper bound `1 - delta_i - rho` (47), `+inf` where
/// `ignore_upper` leaves it out.
pub(crate) fn bounds(m: &Mission) -> (f64, [f64; 4]) {
    let l = &m.limits;
    let mut upper = [f64::INFINITY; 4];
    for (i, u) in upper.iter_mut().enumerate() {
        if !l.skip_upper[i] {
            *u = l.thrust_bounds(i).1;
        }
    }
    (l.margin, upper)
}

/// The prepared thrust constraints of `m` (of the move relative to the start).
pub(crate) fn prepare<K: DegreePair>(m: &Mission) -> Prepared<K> {
    let (lower, upper) = bounds(m);
    let (start, goal) = m.relative_ends();
    Prepared {
        c: K::thrust_coeffs(&start, &goal, &weights(m)),
        lower,
        upper,
    }
}

/// Every rotor's exact thrust extrema over `tau` at `s`.
pub(crate) fn all_extrema<K: DegreePair>(p: &Prepared<K>, s: f64) -> [Extremum; 4] {
    K::thrust_extrema4(&K::thrust_at(&p.c, s))
}

/// The constraint with the largest violation (or smallest slack) at these extrema.
pub(crate) fn worst(p_lower: f64, upper: &[f64; 4], ext: &[Extremum; 4]) -> (Constraint, f64, f64) {
    let mut best = (
        Constraint::Thrust {
            rotor: 0,
            side: Side::Lower,
        },
        f64::NEG_INFINITY,
        0.0,
    );
    // A NaN (an overflow on absurd inputs) counts as an infinite violation: never feasible.
    let nan_is_inf = |v: f64| if v.is_nan() { f64::INFINITY } else { v };
    for (i, e) in ext.iter().enumerate() {
        let lo = nan_is_inf(p_lower - e.min);
        if lo > best.1 {
            best = (
                Constraint::Thrust {
                    rotor: i as u8,
                    side: Side::Lower,
                },
                lo,
                e.at_min,
            );
        }
        let hi = if upper[i].is_finite() {
            nan_is_inf(e.max - upper[i])
        } else {
            f64::NEG_INFINITY
        };
        if hi > best.1 {
            best = (
                Constraint::Thrust {
                    rotor: i as u8,
                    side: Side::Upper,
                },
                hi,
                e.at_max,
            );
        }
    }
    best
}
