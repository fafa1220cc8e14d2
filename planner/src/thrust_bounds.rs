//! The thrust constraints (29)/(47) of one mission under the hover model: the prepared
//! coefficients `c[i][j][p]` of `tau^j s^p` in every rotor's thrust, the exact extrema at one
//! `s = 1/t_f`, and the constraint closest to binding. The search over `s` is
//! [`crate::search`], with these constraints as part of the family in `feasible_set`.

use crate::error::{Constraint, Side};
use crate::kernel::{Kernel, ThrustCoeffs};
use crate::poly::extrema::Extremum;

/// A mission's prepared constraints for one degree pair.
pub(crate) struct Prepared<const NT: usize> {
    pub c: ThrustCoeffs<NT>,
    pub lower: f64,
    /// Upper bound per rotor; `+inf` when left out.
    pub upper: [f64; 4],
}

/// Value of the worst violation at `s` (positive: violated) and the extrema.
pub(crate) fn all_extrema<K: Kernel<NT>, const NT: usize>(
    p: &Prepared<NT>,
    s: f64,
) -> [Extremum; 4] {
    K::extrema4(&K::thrust_at(&p.c, s))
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
