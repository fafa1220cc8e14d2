//! The derivative ladder: the real roots on [0, 1] of polynomials of degree 5 to 8, in
//! bounded time (loops with constant trip counts only; no allocation, no panics).
//!
//! The roots of p' split [0, 1] into pieces on which p is monotone, so each piece holds at
//! most one root of p, and one exactly when p changes sign over it. The ladder starts from the
//! closed-form roots of a quartic (`roots::unit_roots_quartic`) and climbs one degree at a
//! time: the quartic's roots bracket the monotone pieces of the quintic, whose roots bracket
//! those of the sextic, and so on. On a piece with a sign change the root is found by a
//! regula-falsi start and at most [`NEWTON_STEPS`] safeguarded Newton steps (a step that
//! leaves the current bracket is replaced by bisection; the bracket shrinks at every step),
//! a loop with a constant bound: the time is bounded as if it were unrolled, and the code is
//! one loop per degree instead of 32 copies per piece (flash on a flight controller). A piece
//! without a sign change returns the end with the smaller |p|, which is the root when p
//! touches zero there (a double root), and otherwise a harmless extra candidate.
//!
//! Results are candidates in the sense of `roots`: every real root in [0, 1] is among them
//! (to rounding), sorted ascending. Used for the extrema of the 5/9 pitch and roll septics
//! (31) and for the stationary points of the energy objectives (39)/(40).

use super::extrema::Extremum;
use super::roots::*;

/// The budget of Newton steps per piece: a step below 1e-15 ends the search earlier
/// (typically after 4 to 6); the budget covers the slow linear phase near clustered roots.
pub const NEWTON_STEPS: usize = 32;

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

/// `(p(x), p'(x))` by Horner (coefficients lowest power first), `dp` the coefficients of `p'`
/// ([`lad_deriv`], `dp[j] = (j + 1) p[j + 1]`): side by side, the products `j p[j]` taken
/// from `dp` rather than formed at every evaluation (the same operations on the same
/// values, so the same bits).
#[inline]
fn lad_ev(p: &[f64], dp: &[f64], x: f64) -> (f64, f64) {
    (lad_val(p, x), lad_val(dp, x))
}

/// `p(x)` by Horner.
#[inline]
fn lad_val(p: &[f64], x: f64) -> f64 {
    let mut it = p.iter().rev();
    let mut f = it.next().copied().unwrap_or(0.0);
    for &c in it {
        f = f * x + c;
    }
    f
}

/// The coefficients of `p'` (`M = N - 1` of them).
#[inline]
fn lad_deriv<const N: usize, const M: usize>(p: &[f64; N]) -> [f64; M] {
    core::array::from_fn(|j| (j + 1) as f64 * p.get(j + 1).copied().unwrap_or(0.0))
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

/// The root of `p` on `[lo, hi]`, where `p` is monotone (see the file's comment): a
/// regula-falsi start, then at most [`NEWTON_STEPS`] safeguarded Newton steps, returning as
/// soon as a step is below 1e-15. Over a slice: one copy of the code for every degree. `dp`:
/// the coefficients of `p'`.
/// `flo`, `fhi`: `p(lo)`, `p(hi)` (each piece's end is the next one's start: evaluated once).
fn lad_root(p: &[f64], dp: &[f64], (lo, flo): (f64, f64), (hi, fhi): (f64, f64)) -> f64 {
    let (bracketed, mut x) = lad_start(flo, fhi, lo, hi);
    if !bracketed {
        return x;
    }
    let neg = flo < 0.0;
    let (mut lo, mut hi) = (lo, hi);
    for _ in 0..NEWTON_STEPS {
        let (l, h, n, done) = lad_step(lad_ev(p, dp, x), lo, hi, x, neg);
        if done {
            return n;
        }
        (lo, hi, x) = (l, h, n);
    }
    x
}

/// One rung: the roots of `p` (`N` coefficients, `R = N - 1` pieces) from the ascending roots
/// `c` of `p'` (`R - 1` of them), one per monotone piece `[0, c0], [c0, c1], ..., [c_last, 1]`;
/// `dp` the coefficients of `p'`.
#[inline]
fn lad_rung<const N: usize, const R: usize>(p: &[f64; N], dp: &[f64], c: &[f64]) -> [f64; R] {
    let mut out = [0.0; R];
    let mut lo = (0.0, lad_val(p, 0.0));
    for (k, o) in out.iter_mut().enumerate() {
        let x = c.get(k).copied().unwrap_or(1.0);
        let hi = (x, lad_val(p, x));
        *o = lad_root(p, dp, lo, hi);
        lo = hi;
    }
    out
}

/// Candidates (ascending) for the real roots in [0, 1] of the quintic `p[0] + ... + p[5] x^5`:
/// the closed-form roots of its quartic derivative bracket its monotone pieces.
pub fn unit_roots_quintic(p: &[f64; 6]) -> [f64; 5] {
    let dp: [f64; 5] = lad_deriv(p);
    let c = lad_sort4(unit_roots_quartic(&dp));
    lad_rung(p, &dp, &c)
}

/// Candidates (ascending) for the real roots in [0, 1] of the sextic `p[0] + ... + p[6] x^6`.
pub fn unit_roots_sextic(p: &[f64; 7]) -> [f64; 6] {
    let dp: [f64; 6] = lad_deriv(p);
    lad_rung(p, &dp, &unit_roots_quintic(&dp))
}

/// Candidates (ascending) for the real roots in [0, 1] of the septic `p[0] + ... + p[7] x^7`.
pub fn unit_roots_septic(p: &[f64; 8]) -> [f64; 7] {
    let dp: [f64; 7] = lad_deriv(p);
    lad_rung(p, &dp, &unit_roots_sextic(&dp))
}

/// Candidates (ascending) for the real roots in [0, 1] of the octic `p[0] + ... + p[8] x^8`.
pub fn unit_roots_octic(p: &[f64; 9]) -> [f64; 8] {
    let dp: [f64; 8] = lad_deriv(p);
    lad_rung(p, &dp, &unit_roots_septic(&dp))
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
    let c = unit_roots_sextic(&lad_deriv(p));
    let v0 = p[0];
    let mut b = (v0, 0.0, v0, 0.0);
    b = lad_keep(b, lad_val(p, 1.0), 1.0);
    for x in c {
        b = lad_keep(b, lad_val(p, x), x);
    }
    Extremum {
        min: b.0,
        at_min: b.1,
        max: b.2,
        at_max: b.3,
    }
}
