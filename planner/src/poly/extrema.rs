//! The extrema of a polynomial over [0, 1], straight-line: the endpoints and the candidates
//! for the real roots of its derivative (closed form, see `roots`). Used for every rotor's
//! normalised thrust T_i(tau) at one t_f, (25)-(26).

use super::roots::*;

/// A polynomial's smallest and largest value on [0, 1] and where they occur.
#[derive(Clone, Copy, Debug, PartialEq)]
pub struct Extremum {
    /// Smallest value.
    pub min: f64,
    /// Its abscissa in [0, 1].
    pub at_min: f64,
    /// Largest value.
    pub max: f64,
    /// Its abscissa in [0, 1].
    pub at_max: f64,
}

#[inline(always)]
fn horner5(p: &[f64; 6], x: f64) -> f64 {
    ((((p[5] * x + p[4]) * x + p[3]) * x + p[2]) * x + p[1]) * x + p[0]
}

#[inline(always)]
fn horner3(p: &[f64; 4], x: f64) -> f64 {
    ((p[3] * x + p[2]) * x + p[1]) * x + p[0]
}

/// Keep the larger of `(v, x)` and `(best, at)`.
#[cfg_attr(not(soft_f64), inline(always))]
#[cfg_attr(soft_f64, inline(never))]
fn upd_max(best: (f64, f64), v: f64, x: f64) -> (f64, f64) {
    if v > best.0 {
        (v, x)
    } else {
        best
    }
}

/// Keep the smaller.
#[cfg_attr(not(soft_f64), inline(always))]
#[cfg_attr(soft_f64, inline(never))]
fn upd_min(best: (f64, f64), v: f64, x: f64) -> (f64, f64) {
    if v < best.0 {
        (v, x)
    } else {
        best
    }
}

/// Extrema over [0, 1] of the quintic `p[0] + p[1] x + ... + p[5] x^5` (5/9 thrusts):
/// its derivative is a quartic, solved in closed form.
pub fn extrema_quintic(p: &[f64; 6]) -> Extremum {
    let d = [p[1], 2.0 * p[2], 3.0 * p[3], 4.0 * p[4], 5.0 * p[5]];
    let [c0, c1, c2, c3] = unit_roots_quartic(&d);
    let v0 = p[0];
    let v1 = horner5(p, 1.0);
    let (w0, w1, w2, w3) = (
        horner5(p, c0),
        horner5(p, c1),
        horner5(p, c2),
        horner5(p, c3),
    );
    let hi = upd_max((v0, 0.0), v1, 1.0);
    let hi = upd_max(hi, w0, c0);
    let hi = upd_max(hi, w1, c1);
    let hi = upd_max(hi, w2, c2);
    let hi = upd_max(hi, w3, c3);
    let lo = upd_min((v0, 0.0), v1, 1.0);
    let lo = upd_min(lo, w0, c0);
    let lo = upd_min(lo, w1, c1);
    let lo = upd_min(lo, w2, c2);
    let lo = upd_min(lo, w3, c3);
    Extremum {
        min: lo.0,
        at_min: lo.1,
        max: hi.0,
        at_max: hi.1,
    }
}

/// Extrema over [0, 1] of the cubic `p[0] + ... + p[3] x^3` (3/7 thrusts): its derivative
/// is a quadratic.
pub fn extrema_cubic(p: &[f64; 4]) -> Extremum {
    let d = [p[1], 2.0 * p[2], 3.0 * p[3]];
    let [c0, c1] = unit_roots_quadratic(&d);
    let v0 = p[0];
    let v1 = horner3(p, 1.0);
    let (w0, w1) = (horner3(p, c0), horner3(p, c1));
    let hi = upd_max((v0, 0.0), v1, 1.0);
    let hi = upd_max(hi, w0, c0);
    let hi = upd_max(hi, w1, c1);
    let lo = upd_min((v0, 0.0), v1, 1.0);
    let lo = upd_min(lo, w0, c0);
    let lo = upd_min(lo, w1, c1);
    Extremum {
        min: lo.0,
        at_min: lo.1,
        max: hi.0,
        at_max: hi.1,
    }
}
