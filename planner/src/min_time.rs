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
//! 2. A *witness* is a bound and a `tau*` where it fails at the current `s_k`: the quartic
//!    `q(s) = T_i(tau*, s) - bound` is positive at `s_k`, so every `s` between `s_k` and the
//!    largest root of `q` below `s_k` is infeasible too. The next `s` is the smallest of those
//!    roots over the witnesses at hand.
//! 3. The witnesses of one step are refined (Newton on `dT_i/dtau` at the new `s`) and, while
//!    they still fail, certify the next step by themselves. When they no longer do, the
//!    closed-form extrema of every rotor decide: no violation means `s_k` is feasible and,
//!    since everything above it is certified infeasible, it is the global optimum; otherwise
//!    the violated extrema are the new witnesses.
//!
//! A witness quartic touches the envelope `max_tau T_i(tau, s)` at `s_k` (envelope theorem),
//! so the steps converge quadratically once close. The sweep runs against bounds tightened by
//! [`TIGHTEN`](crate::search::TIGHTEN) and stops at the first `s` that keeps the true bounds, so the returned plan
//! holds them exactly in floating point. Residual risk: a feasible interval of `s` narrower
//! than the rounding of one quartic root (relative ~1e-13) could be stepped over. For the
//! Table I missions the sweep takes 2-3 steps and one evaluation of the closed-form extrema.

use crate::error::{Constraint, Side};
use crate::generated::Extremum;
use crate::kernel::{Kernel, ThrustCoeffs, NS};
use crate::search::{horner, nearest_root, REFUTE, TIGHTEN};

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

/// Start of the sweep: `(s_0, inf)` certified infeasible, and the witnesses that still fail
/// at `s_0`. `None`: no thrust depends on `s`.
///
/// Every rotor's highest power of `s` has a coefficient polynomial in `tau` that is positive
/// (negative) somewhere unless it vanishes; at such a `tau_a` (its largest (smallest) value:
/// closed form for a cubic, else on a 9-point grid refined by Newton) the upper (lower) bound fails for all `s` beyond the
/// largest positive root of `q(s) = T_i(tau_a, s) - bound`. Any one such witness certifies
/// `(root, inf)`; the one taken is the witness whose root, as estimated from its two extreme
/// terms, is smallest, and only its quartic is solved. The other witnesses that still fail at
/// `s_0` are handed to the sweep's first step.
fn asymptotic_start<K: Kernel<NT>, const NT: usize>(
    p: &Prepared<NT>,
) -> Option<(f64, [Witness; 8], usize)> {
    let none = Witness {
        rotor: 0,
        upper: true,
        tau: 0.0,
    };
    // (witness, witness quartic, estimate, top, lead value)
    let mut cands = [(none, [0.0; NS], 0.0, 0usize, 0.0); 8];
    let mut n = 0;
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
        let (hi, lo) = if NT <= 4 {
            // A cubic: its closed-form extrema are cheaper than a grid.
            let e = K::extrema(&lead);
            ((e.at_max, e.max), (e.at_min, e.min))
        } else {
            let (mut hi, mut lo) = ((0.0, f64::NEG_INFINITY), (0.0, f64::INFINITY));
            for k in 0..=8 {
                let x = k as f64 / 8.0;
                let v = eval2(&lead, x).0;
                if v > hi.1 {
                    hi = (x, v);
                }
                if v < lo.1 {
                    lo = (x, v);
                }
            }
            (refine(&lead, hi.0, true), refine(&lead, lo.0, false))
        };
        let sides = [
            (
                hi.1 > 0.0 && p.upper[i].is_finite(),
                true,
                hi,
                p.upper[i] - TIGHTEN,
                1.0,
            ),
            (lo.1 < 0.0, false, lo, p.lower + TIGHTEN, -1.0),
        ];
        for (ok, upper, (tau, val), bound, sign) in sides {
            if !ok {
                continue;
            }
            let lead_val = sign * val;
            let q = witness(&p.c, i, tau, bound, sign);
            // q(s) ~ q[0] + lead s^top: root estimate (-q[0] / lead)^(1/top), 0 if q[0] > 0.
            let est = if q[0] < 0.0 {
                let r = -q[0] / lead_val;
                match top {
                    1 => r,
                    2 => libm::sqrt(r),
                    3 => libm::cbrt(r),
                    _ => libm::sqrt(libm::sqrt(r)),
                }
            } else {
                0.0
            };
            cands[n] = (
                Witness {
                    rotor: i,
                    upper,
                    tau,
                },
                q,
                est,
                top,
                lead_val,
            );
            n += 1;
        }
    }
    if n == 0 {
        return None;
    }
    let mut best = 0;
    for k in 1..n {
        if cands[k].2 < cands[best].2 {
            best = k;
        }
    }
    let (_, q, _, top, lead_val) = cands[best];
    // Cauchy bound on the positive roots of q (leading coefficient q[top] ~ lead_val > 0).
    let lc = if q[top] > 0.0 { q[top] } else { lead_val };
    let mut b: f64 = 0.0;
    for &qp in q.iter().take(top) {
        b = b.max((qp / lc).abs());
    }
    let s0 = nearest_root(&q, 1.0 + b, 0.0).unwrap_or(0.0);
    // Carry the chosen witness and every other one that still fails at s0.
    let mut carry = [none; 8];
    let mut m = 0;
    for (k, c) in cands.iter().enumerate().take(n) {
        let fails = k == best || horner(&c.1, s0) > 0.0;
        if fails {
            carry[m] = c.0;
            m += 1;
        }
    }
    Some((s0, carry, m))
}

/// A bound found violated at a known `tau`, carried to the next step of the sweep.
#[derive(Clone, Copy)]
struct Witness {
    rotor: usize,
    upper: bool,
    tau: f64,
}

/// `(p, p', p'')` at `x` for a polynomial with `NT` coefficients.
fn eval2<const NT: usize>(c: &[f64; NT], x: f64) -> (f64, f64, f64) {
    let (mut p, mut d, mut dd) = (0.0, 0.0, 0.0);
    let mut j = NT;
    while j > 0 {
        j -= 1;
        dd = dd * x + 2.0 * d;
        d = d * x + p;
        p = p * x + c[j];
    }
    (p, d, dd)
}

/// Move `tau` towards a local maximum (`upper`) or minimum of `c` on [0, 1] by two guarded
/// Newton steps on the derivative; returns the point and the value there.
fn refine<const NT: usize>(c: &[f64; NT], tau: f64, upper: bool) -> (f64, f64) {
    let sign = if upper { 1.0 } else { -1.0 };
    let (mut x, (mut v, mut d, mut dd)) = (tau, eval2(c, tau));
    for _ in 0..2 {
        // A step towards the extremum: Newton where the curvature has the right sign.
        if sign * dd < 0.0 {
            let y = x - d / dd;
            let y = if y > 1.0 {
                1.0
            } else if y > 0.0 {
                y
            } else {
                0.0
            };
            let e = eval2(c, y);
            if sign * e.0 > sign * v {
                x = y;
                (v, d, dd) = e;
            }
        }
    }
    (x, v)
}

/// Run the sweep for `s >= s_min`.
pub(crate) fn sweep<K: Kernel<NT>, const NT: usize>(
    p: &Prepared<NT>,
    s_min: f64,
    max_iter: usize,
) -> Sweep {
    let Some((mut s, mut carry, mut n_carry)) = asymptotic_start::<K, NT>(p) else {
        return Sweep::NoMotion;
    };
    let tight_upper = [
        p.upper[0] - TIGHTEN,
        p.upper[1] - TIGHTEN,
        p.upper[2] - TIGHTEN,
        p.upper[3] - TIGHTEN,
    ];
    let tight_lower = p.lower + TIGHTEN;
    let bound = |w: &Witness| {
        if w.upper {
            (tight_upper[w.rotor], 1.0)
        } else {
            (tight_lower, -1.0)
        }
    };
    // Witnesses of the last step: refined at the next s, they usually still fail, which
    // certifies the next step without the closed-form extrema of every rotor. Only a step
    // they cannot refute pays for the full extrema, and only that can declare feasibility.
    for _ in 0..max_iter {
        // Also catches s = NaN.
        if s.is_nan() || s < s_min {
            return Sweep::Infeasible;
        }
        let mut next = s;
        let mut refuted = 0;
        if n_carry > 0 {
            let t = K::thrust_at(&p.c, s);
            for k in 0..n_carry {
                let w = carry[k];
                let (tau, v) = refine(&t[w.rotor], w.tau, w.upper);
                let (b, sign) = bound(&w);
                // Well above rounding, or the step would be negligible.
                if sign * (v - b) > REFUTE {
                    let q = witness(&p.c, w.rotor, tau, b, sign);
                    next = next.min(nearest_root(&q, s, 0.0).unwrap_or(0.0));
                    carry[refuted] = Witness { tau, ..w };
                    refuted += 1;
                }
            }
        }
        n_carry = refuted;
        if refuted == 0 {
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
            for (i, e) in ext.iter().enumerate() {
                for w in [
                    Witness {
                        rotor: i,
                        upper: true,
                        tau: e.at_max,
                    },
                    Witness {
                        rotor: i,
                        upper: false,
                        tau: e.at_min,
                    },
                ] {
                    let (b, sign) = bound(&w);
                    let val = if w.upper { e.max } else { e.min };
                    if sign * (val - b) > 0.0 {
                        let q = witness(&p.c, i, w.tau, b, sign);
                        next = next.min(nearest_root(&q, s, 0.0).unwrap_or(0.0));
                        carry[n_carry] = w;
                        n_carry += 1;
                    }
                }
            }
        }
        #[cfg(feature = "trace")]
        if refuted > 0 {
            extern crate std;
            std::eprintln!(
                "s = {s:.15e} tf = {:.12} refuted by {refuted} carried witness(es)",
                1.0 / s
            );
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
    use crate::search::MAX_ITER;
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
