//! The minimal `t_f` of (29)/(47): a certified sweep over `s = 1/t_f`.
//!
//! Under the hover model every thrust is a polynomial in `tau` **and** in `s = 1/t_f`:
//! `T_i(tau, s) = sum_{j,p} c[i][j][p] tau^j s^p` with `p <= 4`. The smallest feasible `t_f`
//! is the largest feasible `s`. The sweep walks `s` downwards from infinity and never steps
//! over a feasible `s`:
//!
//! 1. At `s -> infinity` the highest power of `s` dominates: where its coefficient
//!    polynomial is positive (negative) at some `tau_a`, the upper (lower) bound fails for all
//!    `s` beyond the largest root of the quartic `q(s) = T_i(tau_a, s) - bound`. That gives
//!    the start `s_0`, with `(s_0, inf)` certified infeasible.
//! 2. At the current `s_k`, the closed-form extrema of every rotor give the worst violation.
//!    If none, `s_k` is feasible and, since everything above it is certified infeasible, it
//!    is the global optimum. Otherwise, each violated bound has a witness `tau*` (the
//!    extremum's abscissa): the quartic `q(s) = T_i(tau*, s) - bound` is positive at `s_k`,
//!    so every `s` between `s_k` and the largest root of `q` below `s_k` is infeasible too.
//!    The next `s` is the smallest of those roots over all violated bounds.
//!
//! The witness quartic touches the envelope `max_tau T_i(tau, s)` at `s_k` (envelope
//! theorem), so the steps converge quadratically once close. The sweep runs against bounds
//! tightened by [`TIGHTEN`] and stops at the first `s` that keeps the true bounds, so the
//! returned plan holds them exactly in floating point. Residual risk: a feasible interval of
//! `s` narrower than the rounding of one quartic root (relative ~1e-13) could be stepped over.

use crate::error::{Constraint, Side};
use crate::generated::{unit_roots_quartic, Extremum};
use crate::kernel::{Kernel, ThrustCoeffs, NS};

/// How much the sweep tightens every bound, so that it stops strictly inside them.
pub const TIGHTEN: f64 = 1e-12;
/// Iteration budget of the sweep (bounded time); typical missions need 4 to 10.
pub const MAX_ITER: usize = 64;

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
    let t = K::thrust_at(&p.c, s);
    [
        K::extrema(&t[0]),
        K::extrema(&t[1]),
        K::extrema(&t[2]),
        K::extrema(&t[3]),
    ]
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
    for (i, e) in ext.iter().enumerate() {
        let lo = p_lower - e.min;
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
        let hi = e.max - upper[i];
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

/// Coefficients in `s` of `sign * (T_i(tau, s) - bound)`.
fn witness<const NT: usize>(
    c: &ThrustCoeffs<NT>,
    rotor: usize,
    tau: f64,
    bound: f64,
    sign: f64,
) -> [f64; NS] {
    let mut q = [0.0; NS];
    for (p, qp) in q.iter_mut().enumerate() {
        let mut acc = 0.0;
        let mut j = NT;
        while j > 0 {
            j -= 1;
            acc = acc * tau + c[rotor][j][p];
        }
        *qp = sign * acc;
    }
    q[0] -= sign * bound;
    q
}

fn horner(q: &[f64; NS], x: f64) -> f64 {
    (((q[4] * x + q[3]) * x + q[2]) * x + q[1]) * x + q[0]
}

/// The largest root of `q` in `[0, scale)` given `q(scale) > 0`, or 0 if there is none:
/// `q > 0` on `(root, scale]`. Candidates that are not roots (complex real parts) are
/// accepted only if `q` is within rounding of 0 there, which only shortens the step.
fn largest_root_below(q: &[f64; NS], scale: f64) -> f64 {
    // Q(sigma) = q(scale sigma), sigma in [0, 1].
    let mut a = [0.0; NS];
    let mut f = 1.0;
    let mut mag: f64 = 0.0;
    for p in 0..NS {
        a[p] = q[p] * f;
        mag = mag.max(a[p].abs());
        f *= scale;
    }
    let tol = 1e-9 * mag;
    let mut best = 0.0;
    for r in unit_roots_quartic(&a) {
        // A root within rounding of the current point (r = 1 after clamping) counts too:
        // skipping it would step over the whole interval below it.
        if r > best && r <= 1.0 && horner(&a, r) <= tol {
            best = r;
        }
    }
    // Never step onto the current point itself.
    let best = if best > 1.0 - 1e-15 {
        1.0 - 1e-15
    } else {
        best
    };
    best * scale
}

/// Outcome of the sweep.
pub(crate) enum Sweep {
    /// Feasible at this `s`, the largest feasible one; the extrema there.
    Feasible(f64, [Extremum; 4]),
    /// Certified infeasible for every `s >= s_min` (within the horizon).
    Infeasible,
    /// The thrusts do not depend on `t_f` at all.
    NoMotion,
    /// Budget exhausted at this `s`.
    Budget(f64),
}

/// Start of the sweep: `(s_0, inf)` certified infeasible. `None`: no thrust depends on `s`.
///
/// Every rotor's highest power of `s` has a coefficient polynomial in `tau` that is positive
/// (negative) somewhere unless it vanishes; at its extremum `tau_a` the upper (lower) bound
/// fails for all `s` beyond the largest positive root of `q(s) = T_i(tau_a, s) - bound`. Any
/// one such witness certifies `(root, inf)`; the one taken is the witness whose root, as
/// estimated from its two extreme terms, is smallest, so that the sweep starts close to the
/// answer. Only that witness's quartic is solved.
fn asymptotic_start<K: Kernel<NT>, const NT: usize>(p: &Prepared<NT>) -> Option<f64> {
    // (estimate, rotor, tau, bound, sign, top, lead value)
    let mut best: Option<(f64, usize, f64, f64, f64, usize, f64)> = None;
    for i in 0..4 {
        // Highest power of s with a nonzero coefficient polynomial.
        let mut top = 0;
        for pw in 1..NS {
            if (0..NT).any(|j| p.c[i][j][pw] != 0.0) {
                top = pw;
            }
        }
        if top == 0 {
            continue;
        }
        let mut lead = [0.0; NT];
        for (j, l) in lead.iter_mut().enumerate() {
            *l = p.c[i][j][top];
        }
        let e = K::extrema(&lead);
        let cands = [
            (
                e.max > 0.0 && p.upper[i].is_finite(),
                e.at_max,
                p.upper[i] - TIGHTEN,
                1.0,
                e.max,
            ),
            (e.min < 0.0, e.at_min, p.lower + TIGHTEN, -1.0, -e.min),
        ];
        for (ok, tau, bound, sign, lead_val) in cands {
            if !ok {
                continue;
            }
            let q = witness(&p.c, i, tau, bound, sign);
            // q(s) ~ q[0] + lead s^top: root estimate (-q[0] / lead)^(1/top), 0 if q[0] > 0.
            let est = if q[0] < 0.0 {
                libm::pow(-q[0] / lead_val, 1.0 / top as f64)
            } else {
                0.0
            };
            if best.is_none_or(|b| est < b.0) {
                best = Some((est, i, tau, bound, sign, top, lead_val));
            }
        }
    }
    let (_, i, tau, bound, sign, top, lead_val) = best?;
    let q = witness(&p.c, i, tau, bound, sign);
    // Cauchy bound on the positive roots of q (leading coefficient q[top] ~ lead_val > 0).
    let lc = if q[top] > 0.0 { q[top] } else { lead_val };
    let mut b: f64 = 0.0;
    for &qp in q.iter().take(top) {
        b = b.max((qp / lc).abs());
    }
    Some(largest_root_below(&q, 1.0 + b))
}

/// Run the sweep for `s >= s_min`.
pub(crate) fn sweep<K: Kernel<NT>, const NT: usize>(
    p: &Prepared<NT>,
    s_min: f64,
    max_iter: usize,
) -> Sweep {
    let Some(mut s) = asymptotic_start::<K, NT>(p) else {
        return Sweep::NoMotion;
    };
    let tight_upper = [
        p.upper[0] - TIGHTEN,
        p.upper[1] - TIGHTEN,
        p.upper[2] - TIGHTEN,
        p.upper[3] - TIGHTEN,
    ];
    let tight_lower = p.lower + TIGHTEN;
    for _ in 0..max_iter {
        // Also catches s = NaN.
        if s.is_nan() || s < s_min {
            return Sweep::Infeasible;
        }
        let ext = all_extrema::<K, NT>(p, s);
        let (_, v, _) = worst(p.lower, &p.upper, &ext);
        #[cfg(feature = "trace")]
        {
            extern crate std;
            std::eprintln!("s = {s:.15e} tf = {:.12} v = {v:e}", 1.0 / s);
        }
        if v <= 0.0 {
            return Sweep::Feasible(s, ext);
        }
        let mut next = s;
        for (i, e) in ext.iter().enumerate() {
            if e.max > tight_upper[i] {
                let q = witness(&p.c, i, e.at_max, tight_upper[i], 1.0);
                next = next.min(largest_root_below(&q, s));
            }
            if e.min < tight_lower {
                let q = witness(&p.c, i, e.at_min, tight_lower, -1.0);
                next = next.min(largest_root_below(&q, s));
            }
        }
        if next >= s {
            // Violated against the true bounds but not the tightened ones: impossible unless
            // rounding; step by one ulp-scale amount.
            next = s * (1.0 - 1e-15);
        }
        s = next;
    }
    Sweep::Budget(s)
}

#[cfg(test)]
mod tests {
    use super::*;
    use crate::build::prepare;
    use crate::generated::D59;
    use crate::{Degrees, Mission};

    #[test]
    fn budget_exhaustion_is_reported() {
        let m = Mission::table_i(Degrees::D5_9);
        let p = prepare::<D59, 6>(&m);
        assert!(matches!(sweep::<D59, 6>(&p, 1e-3, 1), Sweep::Budget(_)));
        match sweep::<D59, 6>(&p, 1e-3, MAX_ITER) {
            Sweep::Feasible(s, _) => assert!((1.0 / s - 6.9622).abs() < 1e-4),
            _ => panic!("the Table I mission is feasible"),
        }
    }
}
