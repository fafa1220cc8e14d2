//! The derivative ladder: the real roots on [0, 1] of polynomials of degree 5 to 8,
//! straight-line (no loops, no allocation, no panics).
//!
//! The roots of p' split [0, 1] into pieces on which p is monotone, so each piece holds at
//! most one root of p, and one exactly when p changes sign over it. The ladder starts from the
//! closed-form roots of a quartic (`roots::unit_roots_quartic`) and climbs one degree at a
//! time: the quartic's roots bracket the monotone pieces of the quintic, whose roots bracket
//! those of the sextic, and so on. On a piece with a sign change the root is found by a
//! regula-falsi start and a fixed number of safeguarded Newton steps (a step that leaves the
//! current bracket is replaced by bisection; the bracket shrinks at every step). A piece
//! without a sign change returns the end with the smaller |p|, which is the root when p
//! touches zero there (a double root), and otherwise a harmless extra candidate.
//!
//! Results are candidates in the sense of `roots`: every real root in [0, 1] is among them
//! (to rounding), sorted ascending. Used for the extrema of the 5/9 pitch and roll septics
//! (31) and for the stationary points of the energy objectives (39)/(40).

use super::extrema::Extremum;
use super::roots::*;

#[inline(always)]
fn lad_mm(a: f64, b: f64) -> (f64, f64) {
    if b < a {
        (b, a)
    } else {
        (a, b)
    }
}

/// Ascending order of four values (a sorting network of five exchanges).
#[inline(always)]
fn lad_sort4(x: [f64; 4]) -> [f64; 4] {
    let (a, b) = lad_mm(x[0], x[1]);
    let (c, d) = lad_mm(x[2], x[3]);
    let (a, c) = lad_mm(a, c);
    let (b, d) = lad_mm(b, d);
    let (b, c) = lad_mm(b, c);
    [a, b, c, d]
}

/// `(p(x), p'(x))` for `n` coefficients, by Horner: one macro-free function per degree.
#[inline(always)]
fn lad_ev6(p: &[f64; 6], x: f64) -> (f64, f64) {
    let d = (((5.0 * p[5] * x + 4.0 * p[4]) * x + 3.0 * p[3]) * x + 2.0 * p[2]) * x + p[1];
    let f = ((((p[5] * x + p[4]) * x + p[3]) * x + p[2]) * x + p[1]) * x + p[0];
    (f, d)
}

#[inline(always)]
fn lad_ev7(p: &[f64; 7], x: f64) -> (f64, f64) {
    let d = ((((6.0 * p[6] * x + 5.0 * p[5]) * x + 4.0 * p[4]) * x + 3.0 * p[3]) * x + 2.0 * p[2])
        * x
        + p[1];
    let f = (((((p[6] * x + p[5]) * x + p[4]) * x + p[3]) * x + p[2]) * x + p[1]) * x + p[0];
    (f, d)
}

#[inline(always)]
fn lad_ev8(p: &[f64; 8], x: f64) -> (f64, f64) {
    let d = (((((7.0 * p[7] * x + 6.0 * p[6]) * x + 5.0 * p[5]) * x + 4.0 * p[4]) * x
        + 3.0 * p[3])
        * x
        + 2.0 * p[2])
        * x
        + p[1];
    let f = ((((((p[7] * x + p[6]) * x + p[5]) * x + p[4]) * x + p[3]) * x + p[2]) * x + p[1]) * x
        + p[0];
    (f, d)
}

#[inline(always)]
fn lad_ev9(p: &[f64; 9], x: f64) -> (f64, f64) {
    let d = ((((((8.0 * p[8] * x + 7.0 * p[7]) * x + 6.0 * p[6]) * x + 5.0 * p[5]) * x
        + 4.0 * p[4])
        * x
        + 3.0 * p[3])
        * x
        + 2.0 * p[2])
        * x
        + p[1];
    let f = (((((((p[8] * x + p[7]) * x + p[6]) * x + p[5]) * x + p[4]) * x + p[3]) * x + p[2])
        * x
        + p[1])
        * x
        + p[0];
    (f, d)
}

/// One safeguarded Newton step inside the bracket `[lo, hi]`, where `p(lo)` has the sign
/// `lo_neg`: the bracket shrinks to the side that keeps the sign change, a Newton step that
/// leaves it is replaced by bisection. The flag says the iterate has settled (an exact zero,
/// or a step below 1e-15).
#[inline(always)]
fn lad_step(fd: (f64, f64), lo: f64, hi: f64, x: f64, lo_neg: bool) -> (f64, f64, f64, bool) {
    let (f, d) = fd;
    if f == 0.0 {
        return (x, x, x, true);
    }
    let (lo, hi) = if (f < 0.0) == lo_neg {
        (x, hi)
    } else {
        (lo, x)
    };
    let n = x - f / d;
    // Closed bracket: a converged step (n == x, now an end) is kept.
    let n = if n >= lo && n <= hi {
        n
    } else {
        0.5 * (lo + hi)
    };
    (lo, hi, n, libm::fabs(n - x) <= 1e-15)
}

/// The start of a bracketed search: `(true, regula falsi point)` on a sign change, else
/// `(false, the end with the smaller |p|)`.
#[inline(always)]
fn lad_start(flo: f64, fhi: f64, lo: f64, hi: f64) -> (bool, f64) {
    if flo * fhi < 0.0 {
        let x = lo - flo * (hi - lo) / (fhi - flo);
        let x = if x > lo && x < hi { x } else { 0.5 * (lo + hi) };
        (true, x)
    } else if libm::fabs(flo) <= libm::fabs(fhi) {
        (false, lo)
    } else {
        (false, hi)
    }
}

/// The root of `p` (evaluated with its derivative by `ev`) on `[lo, hi]`, where `p` is
/// monotone (see the file's comment): a regula-falsi start, then at most 32 safeguarded
/// Newton steps, returning as soon as a step is below 1e-15 (typically after 4 to 6; the
/// budget covers the slow linear phase near clustered roots).
#[inline(always)]
fn lad_root<F: Fn(f64) -> (f64, f64)>(ev: F, lo: f64, hi: f64) -> f64 {
    let flo = ev(lo).0;
    let fhi = ev(hi).0;
    let (bracketed, x) = lad_start(flo, fhi, lo, hi);
    if !bracketed {
        return x;
    }
    let neg = flo < 0.0;
    let (lo, hi, x, done) = lad_step(ev(x), lo, hi, x, neg);
    if done {
        return x;
    }
    let (lo, hi, x, done) = lad_step(ev(x), lo, hi, x, neg);
    if done {
        return x;
    }
    let (lo, hi, x, done) = lad_step(ev(x), lo, hi, x, neg);
    if done {
        return x;
    }
    let (lo, hi, x, done) = lad_step(ev(x), lo, hi, x, neg);
    if done {
        return x;
    }
    let (lo, hi, x, done) = lad_step(ev(x), lo, hi, x, neg);
    if done {
        return x;
    }
    let (lo, hi, x, done) = lad_step(ev(x), lo, hi, x, neg);
    if done {
        return x;
    }
    let (lo, hi, x, done) = lad_step(ev(x), lo, hi, x, neg);
    if done {
        return x;
    }
    let (lo, hi, x, done) = lad_step(ev(x), lo, hi, x, neg);
    if done {
        return x;
    }
    let (lo, hi, x, done) = lad_step(ev(x), lo, hi, x, neg);
    if done {
        return x;
    }
    let (lo, hi, x, done) = lad_step(ev(x), lo, hi, x, neg);
    if done {
        return x;
    }
    let (lo, hi, x, done) = lad_step(ev(x), lo, hi, x, neg);
    if done {
        return x;
    }
    let (lo, hi, x, done) = lad_step(ev(x), lo, hi, x, neg);
    if done {
        return x;
    }
    let (lo, hi, x, done) = lad_step(ev(x), lo, hi, x, neg);
    if done {
        return x;
    }
    let (lo, hi, x, done) = lad_step(ev(x), lo, hi, x, neg);
    if done {
        return x;
    }
    let (lo, hi, x, done) = lad_step(ev(x), lo, hi, x, neg);
    if done {
        return x;
    }
    let (lo, hi, x, done) = lad_step(ev(x), lo, hi, x, neg);
    if done {
        return x;
    }
    let (lo, hi, x, done) = lad_step(ev(x), lo, hi, x, neg);
    if done {
        return x;
    }
    let (lo, hi, x, done) = lad_step(ev(x), lo, hi, x, neg);
    if done {
        return x;
    }
    let (lo, hi, x, done) = lad_step(ev(x), lo, hi, x, neg);
    if done {
        return x;
    }
    let (lo, hi, x, done) = lad_step(ev(x), lo, hi, x, neg);
    if done {
        return x;
    }
    let (lo, hi, x, done) = lad_step(ev(x), lo, hi, x, neg);
    if done {
        return x;
    }
    let (lo, hi, x, done) = lad_step(ev(x), lo, hi, x, neg);
    if done {
        return x;
    }
    let (lo, hi, x, done) = lad_step(ev(x), lo, hi, x, neg);
    if done {
        return x;
    }
    let (lo, hi, x, done) = lad_step(ev(x), lo, hi, x, neg);
    if done {
        return x;
    }
    let (lo, hi, x, done) = lad_step(ev(x), lo, hi, x, neg);
    if done {
        return x;
    }
    let (lo, hi, x, done) = lad_step(ev(x), lo, hi, x, neg);
    if done {
        return x;
    }
    let (lo, hi, x, done) = lad_step(ev(x), lo, hi, x, neg);
    if done {
        return x;
    }
    let (lo, hi, x, done) = lad_step(ev(x), lo, hi, x, neg);
    if done {
        return x;
    }
    let (lo, hi, x, done) = lad_step(ev(x), lo, hi, x, neg);
    if done {
        return x;
    }
    let (lo, hi, x, done) = lad_step(ev(x), lo, hi, x, neg);
    if done {
        return x;
    }
    let (lo, hi, x, done) = lad_step(ev(x), lo, hi, x, neg);
    if done {
        return x;
    }
    let (_, _, x, _) = lad_step(ev(x), lo, hi, x, neg);
    x
}

#[inline(always)]
fn lad_root6(p: &[f64; 6], lo: f64, hi: f64) -> f64 {
    lad_root(|x| lad_ev6(p, x), lo, hi)
}

#[inline(always)]
fn lad_root7(p: &[f64; 7], lo: f64, hi: f64) -> f64 {
    lad_root(|x| lad_ev7(p, x), lo, hi)
}

#[inline(always)]
fn lad_root8(p: &[f64; 8], lo: f64, hi: f64) -> f64 {
    lad_root(|x| lad_ev8(p, x), lo, hi)
}

#[inline(always)]
fn lad_root9(p: &[f64; 9], lo: f64, hi: f64) -> f64 {
    lad_root(|x| lad_ev9(p, x), lo, hi)
}

/// Candidates (ascending) for the real roots in [0, 1] of the quintic `p[0] + ... + p[5] x^5`:
/// the closed-form roots of its quartic derivative bracket its monotone pieces.
pub fn unit_roots_quintic(p: &[f64; 6]) -> [f64; 5] {
    let d = [p[1], 2.0 * p[2], 3.0 * p[3], 4.0 * p[4], 5.0 * p[5]];
    let c = lad_sort4(unit_roots_quartic(&d));
    [
        lad_root6(p, 0.0, c[0]),
        lad_root6(p, c[0], c[1]),
        lad_root6(p, c[1], c[2]),
        lad_root6(p, c[2], c[3]),
        lad_root6(p, c[3], 1.0),
    ]
}

/// Candidates (ascending) for the real roots in [0, 1] of the sextic `p[0] + ... + p[6] x^6`.
pub fn unit_roots_sextic(p: &[f64; 7]) -> [f64; 6] {
    let d = [
        p[1],
        2.0 * p[2],
        3.0 * p[3],
        4.0 * p[4],
        5.0 * p[5],
        6.0 * p[6],
    ];
    let c = unit_roots_quintic(&d);
    [
        lad_root7(p, 0.0, c[0]),
        lad_root7(p, c[0], c[1]),
        lad_root7(p, c[1], c[2]),
        lad_root7(p, c[2], c[3]),
        lad_root7(p, c[3], c[4]),
        lad_root7(p, c[4], 1.0),
    ]
}

/// Candidates (ascending) for the real roots in [0, 1] of the septic `p[0] + ... + p[7] x^7`.
pub fn unit_roots_septic(p: &[f64; 8]) -> [f64; 7] {
    let d = [
        p[1],
        2.0 * p[2],
        3.0 * p[3],
        4.0 * p[4],
        5.0 * p[5],
        6.0 * p[6],
        7.0 * p[7],
    ];
    let c = unit_roots_sextic(&d);
    [
        lad_root8(p, 0.0, c[0]),
        lad_root8(p, c[0], c[1]),
        lad_root8(p, c[1], c[2]),
        lad_root8(p, c[2], c[3]),
        lad_root8(p, c[3], c[4]),
        lad_root8(p, c[4], c[5]),
        lad_root8(p, c[5], 1.0),
    ]
}

/// Candidates (ascending) for the real roots in [0, 1] of the octic `p[0] + ... + p[8] x^8`.
pub fn unit_roots_octic(p: &[f64; 9]) -> [f64; 8] {
    let d = [
        p[1],
        2.0 * p[2],
        3.0 * p[3],
        4.0 * p[4],
        5.0 * p[5],
        6.0 * p[6],
        7.0 * p[7],
        8.0 * p[8],
    ];
    let c = unit_roots_septic(&d);
    [
        lad_root9(p, 0.0, c[0]),
        lad_root9(p, c[0], c[1]),
        lad_root9(p, c[1], c[2]),
        lad_root9(p, c[2], c[3]),
        lad_root9(p, c[3], c[4]),
        lad_root9(p, c[4], c[5]),
        lad_root9(p, c[5], c[6]),
        lad_root9(p, c[6], 1.0),
    ]
}

#[inline(always)]
fn lad_keep(best: (f64, f64, f64, f64), v: f64, x: f64) -> (f64, f64, f64, f64) {
    let (lo, at_lo, hi, at_hi) = best;
    let (lo, at_lo) = if v < lo { (v, x) } else { (lo, at_lo) };
    let (hi, at_hi) = if v > hi { (v, x) } else { (hi, at_hi) };
    (lo, at_lo, hi, at_hi)
}

/// Extrema over [0, 1] of the septic `p[0] + ... + p[7] x^7` (the 5/9 pitch and roll, (31)):
/// the endpoints and the roots of its degree-6 derivative from the ladder.
pub fn extrema_septic(p: &[f64; 8]) -> Extremum {
    let d = [
        p[1],
        2.0 * p[2],
        3.0 * p[3],
        4.0 * p[4],
        5.0 * p[5],
        6.0 * p[6],
        7.0 * p[7],
    ];
    let c = unit_roots_sextic(&d);
    let v0 = p[0];
    let b = (v0, 0.0, v0, 0.0);
    let b = lad_keep(b, lad_ev8(p, 1.0).0, 1.0);
    let b = lad_keep(b, lad_ev8(p, c[0]).0, c[0]);
    let b = lad_keep(b, lad_ev8(p, c[1]).0, c[1]);
    let b = lad_keep(b, lad_ev8(p, c[2]).0, c[2]);
    let b = lad_keep(b, lad_ev8(p, c[3]).0, c[3]);
    let b = lad_keep(b, lad_ev8(p, c[4]).0, c[4]);
    let b = lad_keep(b, lad_ev8(p, c[5]).0, c[5]);
    Extremum {
        min: b.0,
        at_min: b.1,
        max: b.2,
        at_max: b.3,
    }
}
