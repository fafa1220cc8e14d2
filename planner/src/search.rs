//! What every certified search over `s = 1/t_f` shares: the rounding guards, the iteration
//! budget, and the nearest root of a witness quartic in `s`.
//!
//! A witness is a constraint and a `tau*` where it fails at the current `s`; its polynomial
//! `q(s') = g(tau*, s')` is positive at `s`, so every `s'` between `s` and the nearest root of
//! `q` is infeasible as well. Two rounding guards keep the searches honest:
//!
//! * a witness refutes `s` only if it fails there by more than [`REFUTE`] (else its step
//!   would be lost in rounding, and the exact extrema decide);
//! * a candidate root counts only where `q` vanishes to the rounding of its own evaluation
//!   ([`rounding`]); a complex pair's real part where `q` merely comes close to 0 is no root.
//!   Counting such a point next to `s` (the old tolerance, `1e-9` of the largest coefficient)
//!   stalled the searches by steps of one ulp (issue 13, item 1).

use crate::generated::unit_roots_quartic;
use crate::kernel::NS;

/// How much the searches tighten every bound, so that they stop strictly inside them.
pub const TIGHTEN: f64 = 1e-12;
/// Iteration budget of a search (bounded time); typical missions need 4 to 10.
pub const MAX_ITER: usize = 64;
/// A witness refutes `s` only if it fails by more than this (normalised thrust or rad).
pub const REFUTE: f64 = 1e-13;

/// `q(x)` by Horner.
#[inline]
pub(crate) fn horner(q: &[f64; NS], x: f64) -> f64 {
    (((q[4] * x + q[3]) * x + q[2]) * x + q[1]) * x + q[0]
}

/// A bound on the rounding error of `q(x)` evaluated from coefficients that carry rounding
/// of their own: `64 eps sum_p |q_p| |x|^p`.
#[inline]
pub(crate) fn rounding(q: &[f64; NS], x: f64) -> f64 {
    let x = libm::fabs(x);
    let a = ((((libm::fabs(q[4]) * x + libm::fabs(q[3])) * x + libm::fabs(q[2])) * x
        + libm::fabs(q[1]))
        * x)
        + libm::fabs(q[0]);
    64.0 * f64::EPSILON * a
}

/// One Newton step on `a` from `r`, kept only if it stays in `[0, 1]` and lowers `|a|`.
fn newton_toward(a: &[f64; NS], r: f64) -> f64 {
    let f = horner(a, r);
    let d = ((4.0 * a[4] * r + 3.0 * a[3]) * r + 2.0 * a[2]) * r + a[1];
    let n = r - f / d;
    if n.is_finite() && (0.0..=1.0).contains(&n) && libm::fabs(horner(a, n)) < libm::fabs(f) {
        n
    } else {
        r
    }
}

/// Given `q(s) > 0`: the root of `q` nearest to `s` on the way to `end` (either side of
/// `s`), or `None` if `q > 0` all the way to `end`.
///
/// `q` is taken on `[s, end]` as `Q(sigma) = q(b + sigma (t - b))`, based at the end point
/// `b` of smaller magnitude (a walk down to 0 only scales `q`, no shift cancels). A candidate
/// counts where `Q` is at most the rounding of the shift and its evaluation,
/// `64 eps sum_p |q_p| (|b| + |t - b| sigma)^p`; the root found is polished by two guarded
/// Newton steps, so a root next to `s` is resolved to its own (tiny) distance, and the
/// answer is never `s` itself.
pub(crate) fn nearest_root(q: &[f64; NS], s: f64, end: f64) -> Option<f64> {
    let from_end = libm::fabs(end) < libm::fabs(s);
    let (b, t) = if from_end { (end, s) } else { (s, end) };
    let h = t - b;
    // Taylor shift to b, then scale.
    let mut c = *q;
    if b != 0.0 {
        for i in 0..NS - 1 {
            for j in (i..NS - 1).rev() {
                c[j] += b * c[j + 1];
            }
        }
    }
    let mut a = [0.0; NS];
    let mut f = 1.0;
    for p in 0..NS {
        a[p] = c[p] * f;
        f *= h;
    }
    // Distance in sigma from the current point (sigma = 1 when based at `end`, else 0).
    let dist = |r: f64| if from_end { 1.0 - r } else { r };
    let (ab, ah) = (libm::fabs(b), libm::fabs(h));
    let mut best = f64::INFINITY;
    let mut root = 0.0;
    for r in unit_roots_quartic(&a) {
        // A root that rounding put at (or clamped to) the current point is kept: it gives
        // the minimal step below.
        if (0.0..=1.0).contains(&r) && dist(r) < best && horner(&a, r) <= rounding(q, ab + ah * r) {
            best = dist(r);
            root = r;
        }
    }
    if best > 1.0 {
        return None;
    }
    let root = newton_toward(&a, newton_toward(&a, root));
    // Never stay on the current point.
    let d = dist(root);
    let d = if d < 1e-15 { 1e-15 } else { d };
    let root = if from_end { 1.0 - d } else { d };
    Some(b + root * h)
}

#[cfg(test)]
mod tests {
    use super::*;

    #[test]
    fn nearest_root_of_a_quartic_in_both_directions() {
        // q(s) = s^4 - 0.25 s^2 = s^2 (s - 0.5)(s + 0.5): positive above 0.5.
        let q = [0.0, 0.0, -0.25, 0.0, 1.0];
        let r = nearest_root(&q, 0.9, 0.01).unwrap();
        assert!((r - 0.5).abs() < 1e-14, "{r}");
        // q(s) = (s - 0.1)(s - 0.3) negative between: from 0.05 upwards, root at 0.1.
        let q = [0.03, -0.4, 1.0, 0.0, 0.0];
        let r = nearest_root(&q, 0.05, 0.2).unwrap();
        assert!((r - 0.1).abs() < 1e-14, "{r}");
        assert!(nearest_root(&q, 0.05, 0.08).is_none());
    }

    /// The witness of issue 13 item 1: three candidates clamped onto the current point,
    /// where `q` is 2.5e-12 (far above rounding), and the real root 5.9e-12 below it.
    #[test]
    fn near_root_candidates_at_the_current_point_are_not_roots() {
        let q = [
            -0.24203762959112607,
            2.3465267639650653,
            -8.076514751985442,
            265.1439040712828,
            90.54740846212137,
        ];
        let s = 7.443397969625386e-2;
        let r = nearest_root(&q, s, 0.0).unwrap();
        let rel = (s - r) / s;
        assert!((rel - 5.926e-12).abs() < 1e-14, "{rel:e}");
    }
}
