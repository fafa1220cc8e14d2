//! Minimal-time planning under the small-angle model (5) with the inputs (19)-(21).
//!
//! Under (5) the normalised thrusts (23) are rational: `T_i(tau, s) = P_i(tau, s) / D^3`
//! with the collective thrust `D = F1'' + g` (a polynomial in tau and `s = 1/t_f`) and
//! `dT_i/dtau = N_i / D^4`. planner-gen derives `P_i`, `N_i` symbolically and generates
//! straight-line code for every real root of `N_i` on `[0, 1]` (Bernstein subdivision with
//! Descartes' rule, then bracketed Newton), so the extrema of every `T_i` at one `t_f` are
//! exact (to rounding), as under the hover model.
//!
//! # The sweep over `s` (global)
//!
//! As in [`crate::search`], `s` walks down from a certified start and never steps over a
//! feasible value. Feasibility at `s` means: `D(tau, s) >= D_MIN` on `[0, 1]` (the precondition
//! of (5); it follows from the thrust bounds anyway, since `sum_i T_i = 4 D / u1max`) and
//! every thrust bound. At an infeasible `s_k`:
//!
//! - if `D` is too small at `tau*`, the quadratic `q(s) = D_MIN - D(tau*, s)` is positive at
//!   `s_k`, and so on the whole interval down to its largest root below `s_k`: all infeasible;
//! - otherwise each violated bound has a witness `tau*` (the extremum's abscissa) and the
//!   polynomial `q(s) = sign (P_i(tau*, s) - bound D(tau*, s)^3)` of degree 8 in `s` is positive
//!   at `s_k`. Wherever `q(s) > 0`, either `D(tau*, s) > 0` and the bound fails at `tau*`, or
//!   `D(tau*, s) <= 0` and `D` fails: infeasible either way. The next `s` is the smallest
//!   largest-root-below-`s_k` over all witnesses.
//!
//! Roots in `s` are isolated by the same generated Bernstein code (degree 8, on
//! `sigma = s / s_k`), conservatively: a cell left unresolved at the deepest level counts
//! as a root at its right end; a witness whose sign at `s_k` is within its evaluation's
//! rounding certifies nothing and gives no step. The start: at 5 fixed `tau`, every witness
//! polynomial whose leading coefficient is positive is positive beyond its largest root;
//! the one with the smallest (Fujiwara) root bound gives `s_0`, and per rotor and side the
//! grid witness failing most at `s_0` certifies the first step as it is.
//!
//! As in [`crate::search`], the witnesses of one step are carried: refined at the next
//! `s` by two guarded Newton steps on `N_i` and, while they still fail (by more than
//! `1e-13`), they certify that step by themselves. Where they cannot, a probe does what it
//! can first: per rotor and side the most violated point of a 4-point grid of `P_i / D^3`,
//! refined and stepped as a carried witness (exact checks that fail, often by far: by up to
//! 1e4 after the start, seen; on random missions the probe spares 85 % of them). Only a step
//! neither refutes pays for the exact extrema of every rotor, the only place feasibility is
//! declared; the plan reuses them. The Table I missions take 4 (5/9) and 2 (3/7) steps and
//! one exact-extrema evaluation.
//!
//! Residual risk, as under (6): a feasible interval of `s` narrower than the rounding of one
//! root (relative ~1e-13) could be stepped over, and, where no witness certifies a step,
//! one of at most [`crate::search::STALL_MAX`]. The walk runs against bounds tightened by
//! [`GUARD`] + [`crate::search::TIGHTEN`] and accepts the first `s` whose extrema keep every
//! bound by `GUARD / 2`; beyond, its witnesses fail by more than `GUARD / 2`, far above their
//! rounding, so every step they certify makes progress. Where the binding thrust barely
//! depends on `s`, that margin costs much of `t_f`: a push by secant steps (each `s` checked
//! in full) takes the plan to within its final margin of the bound, eight times a bound on the
//! extrema's rounding (running error analysis from the pieces' magnitudes, [`Rounded`]),
//! between 2e-14 and [`FINAL_GUARD`].
//!
//! The extrema's values (issue 13): `P_i / D^3` in powers of `tau` cancels (numerators with
//! coefficients up to ~1e10: values off by up to 1.6e-8), so the check evaluates each
//! extremum from the pieces `D, X, Y, Psi` expanded about the nearer end (exact at the
//! boundary states, where `D` is often smallest), by (20)-(21) and (23) as the plan's own
//! samples are. Where `D < 0.25 g` somewhere, the roots of `N_i` lose their place as well: a
//! 64-point grid of the accurate thrusts and a polish (Brent's method) near a bound find the
//! extrema.

// `!(x > 0.0)` is meant: NaN fails the test.
#![allow(clippy::neg_cmp_op_on_partial_ord)]

use crate::build;
use crate::error::{Constraint, PlanError, Side};
use crate::generated::{bern8, GAUSS_LEGENDRE};
use crate::kernel::{weights, Coeffs, DegreePair, SaPieces, ND1, ND3, NW};
use crate::plan::{Binding, Plan};
use crate::poly::eval2;
use crate::poly::extrema::Extremum;
use crate::search::{self, largest_from, Carry, Constraints, Largest, Slack, Start, Step, REFUTE};
use crate::thrust::{small_angle_inputs, thrusts_in, Arith, Rounded};
use crate::{FlatState, Vehicle};

/// The margin of the walk under (5): a plan keeps every thrust bound by at least `GUARD / 2`
/// in its computed extrema, above their rounding error (seen up to 4e-12: verifier mission
/// 3776 of seed 0), and no step stalls on a witness within rounding (mission 2599).
pub(crate) const GUARD: f64 = 1e-10;
/// The largest margin a plan under (5) keeps after the push past the walk's ([`push`]):
/// every bound by at least `FINAL_GUARD / 2` in its computed extrema (their rounding seen up
/// to 4e-12 with large coefficients); less where their rounding bound is smaller
/// ([`final_margin`]).
const FINAL_GUARD: f64 = 2e-12;
/// The final margin over the extrema's rounding bound ([`extrema_rounding`]): a plan keeps
/// every bound by four times it.
const FINAL_ROUNDING: f64 = 8.0;
/// The smallest final margin (the hover model's push: 2e-14).
const FINAL_FLOOR: f64 = 2e-14;
/// The push past the walk's margin ([`push`]): towards `FINAL_GUARD`, by up to 6 exact checks,
/// as far as twice the walk's `s` (the walk's margin costs `GUARD` over the binding thrust's
/// slope: near hover a large part of `s`).
const PUSH: search::Push = search::Push {
    target: FINAL_GUARD,
    gain: 1e-9,
    max: 1.0,
    steps: 6,
};
/// The step (relative in `s`) of the binding thrust's slope for the push: its change over the
/// step stays above the thrust's rounding (`1e-16`) down to `1e-11` of headroom above hover.
const RATE_PROBE: f64 = 1e-4;
/// The walk's tightening under (5): [`GUARD`] and the search's own.
const TIGHTEN: f64 = GUARD + crate::search::TIGHTEN;
use crate::thrust_bounds::{self, worst};
use crate::Mission;

/// Smallest admissible collective thrust `D = F1'' + g`, relative to `g`: the precondition
/// `D > 0` of (5) is enforced as `D >= D_MIN_REL g`.
pub const D_MIN_REL: f64 = 1e-9;

/// A witness step shorter than this (relative) is no step ([`Family`]'s `step`).
const UNRESOLVED: f64 = 1e-13;

/// The reversed move (goal to start, in `1 - tau`) relative to the goal: odd derivatives
/// change sign.
fn reversed_ends(start: &FlatState, goal: &FlatState) -> (FlatState, FlatState) {
    let flip = |f: &FlatState| {
        let mut r = *f;
        // Constant indices, not a loop over [1, 3]: no bounds check, no panic path (the
        // panic-never firmware image).
        r.x[1] = -r.x[1];
        r.x[3] = -r.x[3];
        r.y[1] = -r.y[1];
        r.y[3] = -r.y[3];
        r.z[1] = -r.z[1];
        r.yaw[1] = -r.yaw[1];
        r
    };
    let (mut rs, mut rg) = (flip(goal), flip(start));
    rg.x[0] -= rs.x[0];
    rg.y[0] -= rs.y[0];
    rg.z[0] -= rs.z[0];
    rg.yaw[0] -= rs.yaw[0];
    rs.x[0] = 0.0;
    rs.y[0] = 0.0;
    rs.z[0] = 0.0;
    rs.yaw[0] = 0.0;
    (rs, rg)
}

/// A piece and its first two `tau`-derivatives at `tau`.
fn piece_at<C: AsRef<[f64]>>(c: &C, tau: f64) -> [f64; 3] {
    let (v, v1, v2) = eval2(c, tau);
    [v, v1, v2]
}

/// Where `D` is small: extrema within this of their bound are polished.
const POLISH_SMALL_D: f64 = 1e-2;
/// Evaluations of the polish at most (golden-section steps alone take two grid cells to
/// ~1e-12 of them in 56).
const POLISH_STEPS: usize = 56;
/// The polish stops once its bracket is within this of its best point (in `tau`): the value
/// there is then off by `T_i'' tol^2 / 2`, far below its rounding.
const POLISH_TOL: f64 = 1e-10;
/// `D` below this times `g` somewhere: the extrema are also sought on a grid.
const SMALL_D: f64 = 0.25;
/// Cells of that grid.
const GRID_SMALL_D: usize = 64;

fn horner_s(q: &[f64; NW], x: f64) -> f64 {
    let mut acc = 0.0;
    let mut j = NW;
    while j > 0 {
        j -= 1;
        acc = acc * x + q[j];
    }
    acc
}

/// The largest root of `q` in `[0, scale)` given `q(scale) > 0` (0 if none): `q > 0` on
/// `(root, scale]`. Conservative: an unresolved cell counts as a root at its right end.
///
/// Bernstein coefficients carry an absolute rounding error of about `eps max_k |a_k|`, which
/// can hide a root where `|q|` is far below its largest scaled coefficient (roots near 0 of
/// a polynomial dominated by high powers). So a root found below `scale / 4`, or none, is
/// re-examined: `q` is probed at `scale 2^-j`, and the search repeats on `[0, 2 x]` around the
/// largest probe `x` with `q(x) <= 0` (or around the root found), where the coefficients are
/// balanced.
///
/// A `q` not positive at `scale` beyond its evaluation's rounding (`64 eps sum_k |q_k|
/// scale^k`: a bound met to rounding, found violated by an ulp) certifies nothing, and its
/// root so close to `scale` would be lost in the Bernstein coefficients' rounding: the
/// answer is `scale` itself, no step.
fn largest_root_below(q: &[f64; NW], scale: f64) -> f64 {
    let (mut v, mut a) = (0.0, 0.0);
    let mut j = NW;
    while j > 0 {
        j -= 1;
        v = v * scale + q[j];
        a = a * scale + q[j].abs();
    }
    if !(v > 64.0 * f64::EPSILON * a) {
        return scale;
    }
    let mut hi = scale;
    let mut r = largest_root_scaled(q, hi);
    for _ in 0..8 {
        if r > 0.25 * hi {
            break;
        }
        let mut probe = r;
        let mut x = 0.5 * hi;
        for _ in 0..60 {
            if x <= r {
                break;
            }
            if horner_s(q, x) <= 0.0 {
                probe = x;
                break;
            }
            x *= 0.5;
        }
        let next_hi = if probe > r { 2.0 * probe } else { 2.0 * r };
        if !(next_hi > 0.0) || next_hi >= hi {
            break;
        }
        hi = next_hi;
        r = largest_root_scaled(q, hi);
    }
    r
}

fn horner_s7(q: &[f64; ND3], x: f64) -> f64 {
    let mut acc = 0.0;
    let mut j = ND3;
    while j > 0 {
        j -= 1;
        acc = acc * x + q[j];
    }
    acc
}

/// One isolation pass of [`largest_root_below`] on `[0, scale]`.
fn largest_root_scaled(q: &[f64; NW], scale: f64) -> f64 {
    let mut a = [0.0; NW];
    let mut f = 1.0;
    let mut mag: f64 = 0.0;
    for p in 0..NW {
        a[p] = q[p] * f;
        // (As in `asymptotic_log_bound`: not `f64::max`.)
        if a[p].abs() > mag {
            mag = a[p].abs();
        }
        f *= scale;
    }
    if !(mag > 0.0 && mag.is_finite()) {
        return scale * (1.0 - 1e-15);
    }
    for ap in a.iter_mut() {
        *ap /= mag;
    }
    let r = bern8::unit_roots(&a);
    let mut best: f64 = 0.0;
    for &x in r.r.iter().take(r.len) {
        if x > best && x <= 1.0 {
            best = x;
        }
    }
    if r.unresolved_hi > best {
        best = r.unresolved_hi;
    }
    if best > 1.0 - 1e-15 {
        best = 1.0 - 1e-15;
    }
    best * scale
}

/// `q / D^2` with `D = d1[0] + d1[1] s + d1[2] s^2` (padded), when `D^2` divides `q` to
/// rounding (the remainder below `1e-10` of `q`'s terms at `s`); `None` otherwise.
fn deflate_d2(q: &[f64; NW], d1: &[f64; 3], s: f64) -> Option<[f64; NW]> {
    // D^2 in powers of s, and its degree.
    let e = [
        d1[0] * d1[0],
        2.0 * d1[0] * d1[1],
        d1[1] * d1[1] + 2.0 * d1[0] * d1[2],
        2.0 * d1[1] * d1[2],
        d1[2] * d1[2],
    ];
    let mut m = 0;
    for (k, &c) in e.iter().enumerate() {
        if c != 0.0 {
            m = k;
        }
    }
    let lead = *e.get(m)?;
    if m == 0 {
        return None;
    }
    // Long division from the top (`get`: no bounds check, no panic path).
    let mut r = *q;
    let mut out = [0.0; NW];
    for k in (m..NW).rev() {
        let c = r.get(k).copied().unwrap_or(0.0) / lead;
        if let Some(o) = out.get_mut(k - m) {
            *o = c;
        }
        for (j, &ej) in e.iter().enumerate().take(m + 1) {
            if let Some(x) = r.get_mut(k - m + j) {
                *x -= c * ej;
            }
        }
    }
    let (mut rem, mut mag) = (0.0, 0.0);
    let mut x = 1.0;
    for (k, (&rk, &qk)) in r.iter().zip(q.iter()).enumerate() {
        if k < m {
            rem += libm::fabs(rk) * x;
        }
        mag += libm::fabs(qk) * x;
        x *= s;
    }
    (rem <= 1e-10 * mag && out.iter().all(|c| c.is_finite())).then_some(out)
}

/// `D_MIN - D(tau, s)` as a witness polynomial in `s` (degree 2, padded).
fn d_witness(d1: &[f64; ND1], d_min: f64) -> [f64; NW] {
    let mut q = [0.0; NW];
    q[0] = d_min - d1[0];
    q[1] = -d1[1];
    q[2] = -d1[2];
    q
}

/// `sign (P(tau, s) - bound D(tau, s)^3)` in `s`.
/// (Beyond `D^3`'s degree the terms are `sign p[k]`: `bound * 0` is `+0` for the positive
/// bounds used here, and `p[k] - 0` is `p[k]`, zeros' signs included.)
fn thrust_witness(p: &[f64; NW], d3: &[f64; ND3], bound: f64, sign: f64) -> [f64; NW] {
    core::array::from_fn(|k| match d3.get(k) {
        Some(&b) => sign * (p[k] - bound * b),
        None => sign * p[k],
    })
}

/// Fujiwara's bound for a witness `q` with positive leading coefficient: `q > 0` for every
/// `s` beyond it. `None` if the leading coefficient is not positive.
#[cfg(test)]
fn asymptotic_bound(q: &[f64; NW]) -> Option<f64> {
    bound_from_log(q, asymptotic_log_bound(q, f64::INFINITY)?)
}

/// `log2` of (an upper bound within a factor 1.1 on) half of Fujiwara's bound
/// `2 max_k |q_k / q_top|^(1 / (top - k))` on the roots of `q`, if it is below `below`;
/// `None` if not, or unless the leading coefficient is positive. Cheap enough to rank many
/// witnesses (one that the term next to the top already puts at `below` or beyond takes
/// no other term); [`bound_from_log`] turns it into the bound.
fn asymptotic_log_bound(q: &[f64; NW], below: f64) -> Option<f64> {
    let mut mag: f64 = 0.0;
    for v in q {
        // (Not `f64::max`: its NaN rule costs a compare and a blend; NaN is skipped alike.)
        if v.abs() > mag {
            mag = v.abs();
        }
    }
    if !(mag > 0.0 && mag.is_finite()) {
        return None;
    }
    let mut top = NW;
    for k in (1..NW).rev() {
        if q[k].abs() > 1e-12 * mag {
            top = k;
            break;
        }
    }
    if top == NW || q[top] <= 0.0 {
        return None;
    }
    // The rounding-level coefficients above `top` are covered by the check in
    // `bound_from_log`. Evaluated in log2 with upper bounds, no `pow`.
    let inv = 1.0 / q[top];
    let mut l = f64::NEG_INFINITY;
    // The term next to the top first: the others cannot lower the bound.
    if let Some(&next) = q.get(top - 1) {
        if next != 0.0 && !(log2_upper((next * inv).abs()) < below) {
            return None;
        }
    }
    for (k, &v) in q.iter().enumerate().take(top) {
        if v != 0.0 {
            let lk = log2_upper((v * inv).abs()) / (top - k) as f64;
            if lk > l {
                l = lk;
            }
        }
    }
    if l < below {
        Some(l)
    } else {
        None
    }
}

/// The root bound from [`asymptotic_log_bound`], `None` unless `q` is positive there.
fn bound_from_log(q: &[f64; NW], l: f64) -> Option<f64> {
    // (1 + 1e-9) covers the rounding of the ratios and logs above.
    let scale = 2.0 * exp2_upper(l) * (1.0 + 1e-9) + f64::MIN_POSITIVE;
    if !(horner_s(q, scale) > 0.0) {
        return None;
    }
    Some(scale)
}

/// An upper bound on `log2 x` (x > 0 finite) within 0.09: `x = m 2^e`, `m` in `[1, 2)`,
/// and `log2 m <= (m - 1) + 0.0861` (the largest gap of the concave `log2` over its chord).
fn log2_upper(x: f64) -> f64 {
    let bits = x.to_bits();
    let e = ((bits >> 52) & 0x7ff) as i64;
    if e == 0 {
        // Zero or subnormal: below 2^-1022.
        return -1022.0;
    }
    let m = f64::from_bits((bits & ((1u64 << 52) - 1)) | (1023u64 << 52));
    (e - 1023) as f64 + (m - 1.0) + 0.0862
}

/// An upper bound on `2^y` within a factor 1.07: `2^floor(y) (1 + frac(y))` (`2^f <= 1 + f`
/// on `[0, 1]` by convexity).
fn exp2_upper(y: f64) -> f64 {
    if !(y < 1023.0) {
        return f64::INFINITY;
    }
    if y < -1022.0 {
        return f64::MIN_POSITIVE;
    }
    let i = libm::floor(y);
    let p = f64::from_bits(((i as i64 + 1023) as u64) << 52);
    p * (1.0 + (y - i))
}

/// The largest root of a witness beyond which it stays positive (see [`asymptotic_bound`]).
#[cfg(test)]
fn asymptotic_root(q: &[f64; NW]) -> Option<f64> {
    let scale = asymptotic_bound(q)?;
    Some(largest_root_below(q, scale))
}

/// Points of the walk's probe grid in tau (ends included): [`Family`]'s `probe`.
const PROBE_GRID: usize = 4;

/// Points of the start's uniform grid in tau (ends included).
const START_GRID: usize = 5;

/// The `g`-th of `points` uniform grid points in tau (ends included).
fn grid_tau(g: usize, points: usize) -> f64 {
    g as f64 / (points - 1) as f64
}

/// The start grid's `g`-th point.
fn start_tau(g: usize) -> f64 {
    grid_tau(g, START_GRID)
}

/// A bound found violated at a known `tau`, carried to the next step of the sweep.
#[derive(Clone, Copy)]
pub(crate) struct Witness {
    rotor: usize,
    upper: bool,
    tau: f64,
}

/// A mission's prepared constraints under (5).
pub(crate) struct Prepared<K: DegreePair> {
    pub c: K::SaCoeffs,
    /// The pieces of the reversed move ([`reversed_ends`]), in `1 - tau`.
    pub rev: K::SaCoeffs,
    pub vehicle: Vehicle,
    pub w: [f64; 6],
    pub lower: f64,
    pub upper: [f64; 4],
    pub d_min: f64,
}

/// Everything at one `s`.
pub(crate) struct At<K: DegreePair> {
    /// `D`, `X`, `Y` and `Psi` in `tau`.
    pub pc: SaPieces<K>,
    /// The same in `1 - tau` (exact at the goal).
    pub rev: SaPieces<K>,
    pub p: [K::SaP; 4],
    pub n: [K::SaN; 4],
}

impl<K: DegreePair> At<K> {
    /// All zero.
    const ZERO: Self = At {
        pc: SaPieces::ZERO,
        rev: SaPieces::ZERO,
        p: [K::SaP::ZERO; 4],
        n: [K::SaN::ZERO; 4],
    };
}

/// The prepared constraints of `m` under (5) (its ends checked: [`check_ends`]).
// Out of line (as `push`): its temporaries are not in the search's frame.
#[inline(never)]
pub(crate) fn prepare_checked<K: DegreePair>(m: &Mission) -> Prepared<K> {
    let (lower, upper) = thrust_bounds::bounds(m);
    let w = weights(m);
    let (start, goal) = m.relative_ends();
    let (rs, rg) = reversed_ends(&start, &goal);
    Prepared {
        c: K::sa_coeffs(&start, &goal, &w),
        rev: K::sa_coeffs(&rs, &rg, &w),
        vehicle: m.vehicle,
        w,
        lower,
        upper,
        d_min: D_MIN_REL * m.vehicle.gravity,
    }
}

#[inline(never)]
fn at_s<K: DegreePair>(p: &Prepared<K>, s: f64) -> At<K> {
    let mut a = At::ZERO;
    at_s_into(p, s, &mut a);
    a
}

/// [`at_s`] into `a`.
#[inline(never)]
fn at_s_into<K: DegreePair>(p: &Prepared<K>, s: f64, a: &mut At<K>) {
    K::sa_at(&p.c, s, &p.w, &mut a.pc, &mut a.p);
    complete(p, s, a);
}

/// The rest of [`at_s_into`] after [`DegreePair::sa_at`]: `N_i` and the reversed pieces.
fn complete<K: DegreePair>(p: &Prepared<K>, s: f64, a: &mut At<K>) {
    for (n, pi) in a.n.iter_mut().zip(a.p.iter()) {
        *n = K::sa_n(&a.pc, pi);
    }
    a.rev = K::sa_pieces(&p.rev, s);
}

/// Smallest `D` over tau in [0, 1] and where.
fn d_min<K: DegreePair>(a: &At<K>) -> (f64, f64) {
    K::sa_d_min(&a.pc.d)
}

/// `D`, `X`, `Y`, `Psi` with their `tau`-derivatives at `tau`, from the expansion
/// about the nearer end: its values there are the boundary state's own, where the
/// other's coefficients (up to 5e4 seen) cancel to noise that (20) then divides by
/// `D^3` (4e-7 in `T_i` at `D = 0.002 g`, item 2 of issue 13).
fn pieces_at<K: DegreePair>(pc: &SaPieces<K>, rev: &SaPieces<K>, tau: f64) -> [[f64; 3]; 4] {
    pieces_from(pc, rev, tau, tau <= 0.5)
}

/// [`pieces_at`] from the expansion about `tau = 0` (`forward`) or about `tau = 1`.
#[inline(always)]
fn pieces_from<K: DegreePair>(
    pc: &SaPieces<K>,
    rev: &SaPieces<K>,
    tau: f64,
    forward: bool,
) -> [[f64; 3]; 4] {
    let (pc, x, sign) = if forward {
        (pc, tau, 1.0)
    } else {
        (rev, 1.0 - tau, -1.0)
    };
    let flip = |v: [f64; 3]| [v[0], sign * v[1], v[2]];
    [
        flip(piece_at(&pc.d, x)),
        flip(piece_at(&pc.x, x)),
        flip(piece_at(&pc.y, x)),
        flip(piece_at(&pc.psi, x)),
    ]
}

/// The thrusts (23) under (5) at `tau` from the pieces at `s` ([`pieces_at`];
/// `d/dt = s d/dtau`), by [`crate::thrust::nominal_thrusts`].
fn thrusts_at<K: DegreePair>(p: &Prepared<K>, a: &At<K>, s: f64, tau: f64) -> [f64; 4] {
    thrusts_from_pieces(p, &a.pc, &a.rev, s, tau)
}

/// [`thrusts_at`] from the two expansions of the pieces at `s` alone.
fn thrusts_from_pieces<K: DegreePair>(
    p: &Prepared<K>,
    pc: &SaPieces<K>,
    rev: &SaPieces<K>,
    s: f64,
    tau: f64,
) -> [f64; 4] {
    thrusts_of(&p.vehicle, pieces_at(pc, rev, tau), s)
}

/// The thrusts (23) under (5) from `D, X, Y, Psi` and their first two `tau`-derivatives at one
/// `tau` (`z'' = D - g`, `d/dt = s d/dtau`), by (19)-(21), in either arithmetic.
#[inline]
fn thrusts_of<T: Arith>(vehicle: &Vehicle, [d, x, y, psi]: [[T; 3]; 4], s: f64) -> [T; 4] {
    let (s, g) = (T::exact(s), T::exact(vehicle.gravity));
    let s2 = s * s;
    let sample = |v: [T; 3]| [v[0], s * v[1], s2 * v[2]];
    let [dv, d1, d2] = sample(d);
    let u = small_angle_inputs(g, sample(x), sample(y), [dv - g, d1, d2], psi[0]);
    thrusts_in(vehicle, &u)
}

/// The rounding of a piece's value and `tau`-derivatives over the magnitudes they are summed
/// from ([`DegreePair::sa_pieces_magnitude`], then Horner in `tau`): their evaluation (about
/// 20 operations deep) and, with room, the coefficients' own from the boundary states, which
/// a verifier rebuilds the thrusts from.
const PIECE_ROUNDING: f64 = 32.0 * f64::EPSILON;

/// [`thrusts_from_pieces`] at `tau` from the expansion about the start (`forward`) or the
/// goal, and bounds on their rounding (`mag`: the magnitudes of the two expansions' pieces at
/// `s`): each piece within [`PIECE_ROUNDING`] of its magnitude, then the same operations in
/// [`Rounded`] arithmetic. (Out of line: one copy a degree pair in flash.)
#[inline(never)]
fn thrust_rounding<K: DegreePair>(
    p: &Prepared<K>,
    a: &At<K>,
    mag: (&SaPieces<K>, &SaPieces<K>),
    s: f64,
    (tau, forward): (f64, bool),
) -> [Rounded; 4] {
    let v = pieces_from(&a.pc, &a.rev, tau, forward);
    let m = pieces_from(mag.0, mag.1, tau, forward);
    let r = |v: f64, m: f64| Rounded {
        v,
        e: PIECE_ROUNDING * libm::fabs(m),
    };
    let r3 = |[v0, v1, v2]: [f64; 3], [m0, m1, m2]: [f64; 3]| [r(v0, m0), r(v1, m1), r(v2, m2)];
    let [d, x, y, psi] = v;
    let [md, mx, my, mpsi] = m;
    rounded_thrusts(
        &p.vehicle,
        [r3(d, md), r3(x, mx), r3(y, my), r3(psi, mpsi)],
        s,
    )
}

/// [`thrusts_of`] in [`Rounded`] arithmetic: one copy for both degree pairs (flash).
#[inline(never)]
fn rounded_thrusts(vehicle: &Vehicle, pieces: [[Rounded; 3]; 4], s: f64) -> [Rounded; 4] {
    thrusts_of(vehicle, pieces, s)
}

/// The largest bound on the rounding of the extrema `ext` at `s` ([`thrust_rounding`] at each
/// one's `tau`), the binding one's first (rotor `i` at `tau`): `None` where `worth` refuses
/// its margin ([`final_margin`]; the largest bound's is no smaller). Out of line: the
/// magnitudes are not in the push's frame.
#[inline(never)]
fn extrema_rounding<K: DegreePair>(
    p: &Prepared<K>,
    a: &At<K>,
    s: f64,
    ext: &[Extremum; 4],
    (i, tau): (usize, f64),
    worth: &dyn Fn(f64) -> bool,
) -> Option<f64> {
    let mag = (
        K::sa_pieces_magnitude(&p.c, s),
        K::sa_pieces_magnitude(&p.rev, s),
    );
    let at = |tau: f64| {
        let [t0, t1, t2, t3] = thrust_rounding(p, a, (&mag.0, &mag.1), s, (tau, tau <= 0.5));
        [t0.e, t1.e, t2.e, t3.e]
    };
    let first = at(tau);
    let mut worst = first[i & 3];
    if !worth(final_margin(worst)) {
        return None;
    }
    // The four rotors' bounds at each `tau` once (extrema often share one: an end).
    let mut seen = [(tau, first); 8];
    let mut n = 1;
    for (k, e) in ext.iter().enumerate() {
        for t in [e.at_min, e.at_max] {
            let b = match seen.iter().take(n).find(|(x, _)| *x == t) {
                Some((_, b)) => b[k & 3],
                None => {
                    let b = at(t);
                    if let Some(slot) = seen.get_mut(n) {
                        *slot = (t, b);
                        n += 1;
                    }
                    b[k & 3]
                }
            };
            // (A NaN bound is the largest.)
            if !(b <= worst) {
                worst = b;
            }
        }
    }
    Some(worst)
}

/// The margin a plan under (5) keeps after the push ([`push`]): [`FINAL_ROUNDING`] of its
/// extrema's rounding bound, at least [`FINAL_FLOOR`] and at most [`FINAL_GUARD`].
fn final_margin(rounding: f64) -> f64 {
    let m = FINAL_ROUNDING * rounding;
    if !(m < FINAL_GUARD) {
        FINAL_GUARD
    } else if m > FINAL_FLOOR {
        m
    } else {
        FINAL_FLOOR
    }
}

/// `D < SMALL_D g` somewhere on `[0, 1]`: the roots of `N_i` lose their place, and the
/// extrema's values their accuracy.
fn d_is_small<K: DegreePair>(p: &Prepared<K>, a: &At<K>) -> bool {
    d_min(a).0 < SMALL_D * p.vehicle.gravity
}

/// The exact extrema at `s`: where they are from the roots of `N_i`, their values
/// from the pieces ([`thrusts_at`]) and the ends (`P_i / D^3` in powers of `tau`
/// cancels: its values were off by up to 1.6e-8, issue 13); near a bound, polished.
fn extrema<K: DegreePair>(p: &Prepared<K>, a: &At<K>, s: f64) -> [Extremum; 4] {
    let mut e: [Extremum; 4] = core::array::from_fn(|i| K::sa_extrema(&a.p[i], &a.pc.d, &a.n[i]));
    for (i, x) in e.iter_mut().enumerate() {
        x.min = thrusts_at(p, a, s, x.at_min)[i];
        x.max = thrusts_at(p, a, s, x.at_max)[i];
    }
    // The ends; and where `D` is small (the roots of `N_i` lose their digits), a
    // grid of the accurate thrusts as well.
    let small_d = d_is_small(p, a);
    let k = if small_d { GRID_SMALL_D } else { 1 };
    // Elsewhere the roots of `N_i` are where the extrema are (the failures seen
    // there were off in value, from `P_i / D^3`, not in place).
    let near = if small_d { POLISH_SMALL_D } else { -1.0 };
    for j in 0..=k {
        let tau = j as f64 / k as f64;
        let t = thrusts_at(p, a, s, tau);
        for (x, &ti) in e.iter_mut().zip(t.iter()) {
            if ti < x.min {
                (x.min, x.at_min) = (ti, tau);
            }
            if ti > x.max {
                (x.max, x.at_max) = (ti, tau);
            }
        }
    }
    for (i, x) in e.iter_mut().enumerate() {
        if x.min - p.lower < near {
            (x.at_min, x.min) = polish(p, a, s, i, x.at_min, x.min, -1.0);
        }
        if p.upper[i] - x.max < near {
            (x.at_max, x.max) = polish(p, a, s, i, x.at_max, x.max, 1.0);
        }
    }
    e
}

/// Rotor `i`'s extremum near `(tau, v)` (`sign` 1: a maximum, -1: a minimum) by Brent's
/// method (parabolic steps, golden-section ones where a parabola does not shrink the bracket)
/// on [`thrusts_at`] within a grid cell either side: where `D` is small the roots of `N_i`
/// are off (by 1.3e-4 in `tau`, 1.5e-6 in `T_i`, seen). At most [`POLISH_STEPS`]
/// evaluations; it stops once the bracket is within [`POLISH_TOL`] of the best point. The
/// most extreme value evaluated is kept.
fn polish<K: DegreePair>(
    p: &Prepared<K>,
    a: &At<K>,
    s: f64,
    i: usize,
    tau: f64,
    v: f64,
    sign: f64,
) -> (f64, f64) {
    // Brent's minimisation of `f = -sign T_i` (R. P. Brent, Algorithms for Minimization
    // without Derivatives, 1973, ch. 5): `x` the best point, `w` the second best, `v` the
    // previous `w`.
    let f = |t: f64| -sign * thrusts_at(p, a, s, t)[i & 3];
    let h = 1.0 / GRID_SMALL_D as f64;
    let (mut lo, mut hi) = ((tau - h).max(0.0), (tau + h).min(1.0));
    let golden = 0.381_966_011_250_105_1;
    let (mut x, mut fx) = (tau, -sign * v);
    let (mut w, mut fw, mut xv, mut fv) = (x, fx, x, fx);
    let (mut d, mut e) = (0.0f64, 0.0f64);
    for _ in 0..POLISH_STEPS {
        let mid = 0.5 * (lo + hi);
        let tol = POLISH_TOL + 4.0 * f64::EPSILON * libm::fabs(x);
        if libm::fabs(x - mid) <= 2.0 * tol - 0.5 * (hi - lo) {
            break;
        }
        let mut parabolic = false;
        if libm::fabs(e) > tol {
            // The parabola through x, w, v: its vertex at x + p / q.
            let r = (x - w) * (fx - fv);
            let q = (x - xv) * (fx - fw);
            let mut pp = (x - xv) * q - (x - w) * r;
            let mut q = 2.0 * (q - r);
            if q > 0.0 {
                pp = -pp;
            }
            q = libm::fabs(q);
            // Taken only if it moves less than half the step before last, inside the bracket.
            if libm::fabs(pp) < libm::fabs(0.5 * q * e) && pp > q * (lo - x) && pp < q * (hi - x) {
                e = d;
                d = pp / q;
                let u = x + d;
                if u - lo < 2.0 * tol || hi - u < 2.0 * tol {
                    d = if mid > x { tol } else { -tol };
                }
                parabolic = true;
            }
        }
        if !parabolic {
            e = if x >= mid { lo - x } else { hi - x };
            d = golden * e;
        }
        let u = if libm::fabs(d) >= tol {
            x + d
        } else if d > 0.0 {
            x + tol
        } else {
            x - tol
        };
        let fu = f(u);
        if fu <= fx {
            if u >= x {
                lo = x;
            } else {
                hi = x;
            }
            (xv, fv, w, fw, x, fx) = (w, fw, x, fx, u, fu);
        } else {
            if u < x {
                lo = u;
            } else {
                hi = u;
            }
            if fu <= fw || w == x {
                (xv, fv, w, fw) = (w, fw, u, fu);
            } else if fu <= fv || xv == x || xv == w {
                (xv, fv) = (u, fu);
            }
        }
    }
    (x, -sign * fx)
}

/// `P_i(tau, s)`, `D(tau, s)^3` and `D(tau, s)` in `s` at one `tau`.
type WitnessPolys = ([[f64; NW]; 4], [f64; ND3], [f64; ND1]);

/// `(P_i(tau, .), D(tau, .)^3, D(tau, .))` in `s`.
#[inline(never)]
fn witness_polys<K: DegreePair>(p: &Prepared<K>, tau: f64) -> WitnessPolys {
    K::sa_witness(&p.c, tau, &p.w)
}

/// The start's witness polynomials at its grid points ([`start_tau`]): the first four in
/// lanes where the target has them ([`DegreePair::sa_witness4`], lane by lane the bits of
/// [`witness_polys`]). Inlined: where there are no lanes, the start's frame is as before.
#[inline(always)]
fn start_grid<K: DegreePair>(p: &Prepared<K>, grid: &mut [WitnessPolys; START_GRID]) {
    let mut from = 0;
    if crate::poly::lanes::SIMD {
        let (pw, d3, d1) = K::sa_witness4(&p.c, crate::poly::lanes::l(start_tau), &p.w);
        for (g, (gp, gd3, gd1)) in grid.iter_mut().take(4).enumerate() {
            for (q, lanes) in gp.iter_mut().zip(pw.iter()) {
                for (v, l) in q.iter_mut().zip(lanes.iter()) {
                    *v = l[g];
                }
            }
            for (v, l) in gd3.iter_mut().zip(d3.iter()) {
                *v = l[g];
            }
            for (v, l) in gd1.iter_mut().zip(d1.iter()) {
                *v = l[g];
            }
        }
        from = 4;
    }
    for (g, polys) in grid.iter_mut().enumerate().skip(from) {
        *polys = witness_polys(p, start_tau(g));
    }
}

/// Start of the sweep: `(s_0, inf)` certified infeasible, the first step taken by
/// the start's witnesses, and the thrust witnesses that still fail there.
///
/// At 9 fixed `tau`, every witness polynomial whose leading coefficient is
/// positive is positive beyond its largest root. Per candidate (the `D` bound,
/// each rotor and side), the grid point with the smallest root bound is kept; only
/// the candidate with the smallest bound overall gets its largest root isolated
/// (any one certifies `(root, inf)`). Every other thrust candidate that still
/// fails at `s_0` is handed to the sweep's first step.
///
/// The grid holds each point's `P_i`, `D^3` and `D` only; a candidate's witness
/// polynomial is formed from them where it is used ([`start_candidate`], a few
/// operations, the same bits each time), not held for every point at once: a
/// fraction of the stack (the deepest frame of a model-(5) plan, 8 KB on a Cortex-M).
#[allow(clippy::needless_range_loop)]
#[inline(never)]
fn start<K: DegreePair>(p: &Prepared<K>) -> Option<(f64, Carry<Witness>)> {
    let bounds = (p.d_min, p.lower, &p.upper);
    let mut grid = [([[0.0; NW]; 4], [0.0; ND3], [0.0; ND1]); START_GRID];
    start_grid(p, &mut grid);
    // Per candidate the grid point with the smallest root bound.
    let mut best = [(f64::INFINITY, 0usize); 9];
    for (g, polys) in grid.iter().enumerate() {
        for (k, b) in best.iter_mut().enumerate() {
            if let Some(l) = asymptotic_log_bound(&start_candidate(bounds, polys, k), b.0) {
                *b = (l, g);
            }
        }
    }
    // The candidate with the smallest bound that checks out.
    let (s0, _) = loop {
        let mut first = 0;
        for k in 1..9 {
            if best[k].0 < best[first].0 {
                first = k;
            }
        }
        let (l, g0) = best[first];
        if !(l < f64::INFINITY) {
            return None;
        }
        let q = start_candidate(bounds, grid.get(g0)?, first);
        match bound_from_log(&q, l) {
            Some(b) => break (largest_root_below(&q, b), first),
            None => best[first].0 = f64::INFINITY,
        }
    };
    // Carry, per rotor and side, the grid point violating the bound most at s0,
    // with its witness polynomial (positive at s0: it certifies the first step).
    let none = Witness {
        rotor: 0,
        upper: true,
        tau: 0.0,
    };
    let mut carry = [none; 8];
    // Each carried witness's candidate and grid point.
    let mut at = [(0usize, 0usize, 0.0f64); 8];
    let mut n = 0;
    // `P_i` and `D^3` at s0 per grid point: a candidate's witness there is
    // `sign (P_i - b D^3)` of them ([`thrust_witness`], evaluated once per rotor, not per
    // candidate).
    let mut at_s0 = [([0.0; 4], 0.0); START_GRID];
    for ((pi, d3), polys) in at_s0.iter_mut().zip(grid.iter()) {
        *pi = core::array::from_fn(|i| horner_s(&polys.0[i], s0));
        *d3 = horner_s7(&polys.1, s0);
    }
    for k in 1..9 {
        let mut top = (0.0, 0usize);
        // (No upper bound: no witness, as `start_candidate`'s zeros.)
        if let Some((i, sign, bound)) = thrust_candidate(bounds, k) {
            for (g, (pi, d3)) in at_s0.iter().enumerate() {
                let q = sign * (pi[i] - bound * d3);
                if *d3 > 0.0 && q > 0.0 && q > top.0 * d3 {
                    top = (q / d3, g);
                }
            }
        }
        // (`get_mut`: n < 8 holds, as n <= k - 1; no panic path.)
        if let (true, Some(c), Some(kg)) = (top.0 > 0.0, carry.get_mut(n), at.get_mut(n)) {
            *c = Witness {
                rotor: (k - 1) / 2,
                upper: k % 2 == 0,
                tau: start_tau(top.1),
            };
            *kg = (k, top.1, top.0);
            n += 1;
        }
    }
    // The carried witnesses come with their grid polynomials, positive at s0: they
    // certify the first step as they are (refined from the next step on). Each is
    // isolated below the step so far, `s1`: positive there, it certifies down to its largest
    // root below `s1`, and with the steps before (s1, s0) the union.
    // (One not positive at `s1` has its largest root at or above it: not isolated. A NaN
    // there decides nothing: isolated.)
    let mut s1 = s0;
    // The most violated first: its step is likely the longest, and the others' then need
    // no isolation.
    let mut order = [0usize; 8];
    for (j, o) in order.iter_mut().enumerate().take(n) {
        *o = j;
    }
    for a in 1..n.min(8) {
        let mut b = a;
        while b > 0 && at[order[b - 1] & 7].2 < at[order[b] & 7].2 {
            order.swap(b - 1, b);
            b -= 1;
        }
    }
    for &o in order.iter().take(n) {
        let (k, g, _) = at[o & 7];
        if let Some(polys) = grid.get(g) {
            let q = start_candidate(bounds, polys, k);
            if s1 == s0 || !(horner_s(&q, s1) <= 0.0) {
                s1 = largest_root_below(&q, s1);
            }
        }
    }
    if s1 >= s0 {
        s1 = s0 * (1.0 - 1e-15);
    }
    let mut c = Carry::empty(none);
    for w in carry.iter().take(n) {
        c.push(*w);
    }
    Some((s1, c))
}

/// `(T, N, N')` at `x` from `P` and `D` there: `T = P / D^3` (the bits of
/// [`DegreePair::sa_thrust`]), `N = P' D - 3 P D'`, `N' = P'' D - 2 P' D' - 3 P D''` (the
/// walk's steps refuted by carried witnesses need no `N_i` in `tau`).
fn thrust_slope<P: Coeffs<f64>, D: Coeffs<f64>>(p: &P, d: &D, x: f64) -> (f64, f64, f64) {
    let (p0, p1, p2) = eval2(p, x);
    let (d0, d1, d2) = eval2(d, x);
    (
        p0 / (d0 * d0 * d0),
        p1 * d0 - 3.0 * p0 * d1,
        p2 * d0 - 2.0 * p1 * d1 - 3.0 * p0 * d2,
    )
}

/// Move a witness's `tau` towards the local maximum (`upper`) or minimum of
/// `T_i` at this `s` by two guarded Newton steps on `N_i` (`dT_i/dtau = N_i / D^4`,
/// `D > 0`); returns the point and `T_i` there.
fn refine<K: DegreePair>(a: &At<K>, w: &Witness) -> (f64, f64) {
    let (pi, d) = (&a.p[w.rotor & 3], &a.pc.d);
    let sign = if w.upper { 1.0 } else { -1.0 };
    let mut x = w.tau;
    let (mut v, mut f, mut df) = thrust_slope(pi, d, x);
    for step in 0..2 {
        // Towards the extremum where the curvature has the right sign (else the second
        // step would see the same `N`, `N'`: none).
        if !(sign * df < 0.0) {
            break;
        }
        let y = x - f / df;
        let y = if y > 1.0 {
            1.0
        } else if y > 0.0 {
            y
        } else {
            0.0
        };
        // (The last step needs only `T`.)
        let (vy, fy, dfy) = if step == 0 {
            thrust_slope(pi, d, y)
        } else {
            (K::sa_thrust(pi, d, y), f, df)
        };
        if sign * vy > sign * v {
            (x, v, f, df) = (y, vy, fy, dfy);
        }
    }
    (x, v)
}

/// The witness of candidate `k` at one tau: 0 the `D` bound, `1 + 2 i` rotor `i`'s lower
/// bound, `2 + 2 i` its upper bound (zero where it is left out).
#[inline(always)]
fn start_candidate(
    bounds: (f64, f64, &[f64; 4]),
    (pw, d3, d1): &WitnessPolys,
    k: usize,
) -> [f64; NW] {
    match (k, thrust_candidate(bounds, k)) {
        (0, _) => d_witness(d1, bounds.0),
        (_, Some((i, sign, bound))) => thrust_witness(&pw[i], d3, bound, sign),
        _ => [0.0; NW],
    }
}

/// Thrust candidate `k` (1..=8, as in [`start_candidate`]): its rotor, the witness's sign and
/// the tightened bound; `None` for an upper bound that is left out (not finite).
#[inline(always)]
fn thrust_candidate(
    (_, lower, upper): (f64, f64, &[f64; 4]),
    k: usize,
) -> Option<(usize, f64, f64)> {
    let i = (k.saturating_sub(1) / 2) & 3;
    if k % 2 == 1 {
        Some((i, -1.0, lower + TIGHTEN))
    } else if upper[i].is_finite() {
        Some((i, 1.0, upper[i] - TIGHTEN))
    } else {
        None
    }
}

/// True if no thrust depends on `s` (start and goal at rest at the same point). Out of line:
/// its three sets of witness polynomials are not in the caller's frame.
#[inline(never)]
fn no_motion<K: DegreePair>(p: &Prepared<K>) -> bool {
    let (pw, d3, _) = witness_polys(p, 0.5);
    let (pa, _, _) = witness_polys(p, 0.25);
    let flat = |q: &[f64; NW], d: &[f64; 7]| {
        // P / D^3 constant in s: P proportional to D^3.
        let r = if d[0] != 0.0 { q[0] / d[0] } else { 0.0 };
        (1..NW).all(|k| {
            let dk = if k < 7 { d[k] } else { 0.0 };
            (q[k] - r * dk).abs() <= 1e-14 * (1.0 + q[0].abs())
        })
    };
    let (_, d3a, _) = witness_polys(p, 0.25);
    (0..4).all(|i| flat(&pw[i], &d3) && flat(&pa[i], &d3a))
}

/// The thrust bounds under (5) and the precondition `D > 0` as a family for the
/// certified search ([`crate::search`]).
struct Family<'a, K: DegreePair>(&'a Prepared<K>);

/// Everything at one `s`, the witness polynomials of the last `tau` used
/// (witnesses often share it), and the exact extrema once checked.
struct AtS<K: DegreePair> {
    a: At<K>,
    /// `a.n` and `a.rev` are at this `s` (the walk's steps refuted by carried witnesses need
    /// only the pieces and `P_i`: the rest is evaluated for the exact check).
    complete: bool,
    cached: Option<(f64, WitnessPolys)>,
    ext: Option<[Extremum; 4]>,
}

impl<K: DegreePair> AtS<K> {
    /// Nothing evaluated yet.
    fn empty() -> Self {
        AtS {
            a: At::ZERO,
            complete: false,
            cached: None,
            ext: None,
        }
    }

    /// `a` complete at `s` ([`complete`]), if it is not yet.
    fn completed(&mut self, p: &Prepared<K>, s: f64) -> &At<K> {
        if !self.complete {
            complete(p, s, &mut self.a);
            self.complete = true;
        }
        &self.a
    }
}

impl<K: DegreePair> Family<'_, K> {
    fn bound(&self, w: &Witness) -> (f64, f64) {
        if w.upper {
            (self.0.upper[w.rotor & 3] - TIGHTEN, 1.0)
        } else {
            (self.0.lower + TIGHTEN, -1.0)
        }
    }
}

impl<K: DegreePair> Constraints for Family<'_, K> {
    type Witness = Witness;
    type At = AtS<K>;

    fn at(&self, s: f64) -> AtS<K> {
        AtS {
            a: at_s(self.0, s),
            complete: true,
            cached: None,
            ext: None,
        }
    }

    /// In place: an `AtS` is 1.8 KB, and the walk's frame is a model-(5) plan's deepest.
    /// `N_i` and the reversed pieces wait for the exact check ([`AtS::completed`]).
    fn at_in(&self, at: &mut AtS<K>, s: f64) {
        let p = self.0;
        let a = &mut at.a;
        K::sa_at(&p.c, s, &p.w, &mut a.pc, &mut a.p);
        at.complete = false;
        at.cached = None;
        at.ext = None;
    }

    /// `D` too small at its minimum: the quadratic `D_MIN - D(tau*, s)` steps.
    fn singular(&self, at: &mut AtS<K>, s: f64, _end: f64) -> Option<Step> {
        let (dm, tdm) = d_min(&at.a);
        if dm < self.0.d_min {
            let (_, _, d1) = witness_polys(self.0, tdm);
            return Some(Step::To(largest_root_below(
                &d_witness(&d1, self.0.d_min),
                s,
            )));
        }
        None
    }

    fn refine(&self, at: &mut AtS<K>, w: &Witness) -> Option<Witness> {
        let (tau, v) = refine(&at.a, w);
        let (b, sign) = self.bound(w);
        (sign * (v - b) > REFUTE).then_some(Witness { tau, ..*w })
    }

    /// A witness whose sign at `s` is lost in rounding refutes nothing; one not positive at
    /// `reach < s` has its largest root at or above it: [`Step::Short`], not isolated.
    fn step(&self, at: &mut AtS<K>, w: &Witness, s: f64, _end: f64, reach: f64) -> Step {
        // (By reference: the polynomials are not copied out of the cache.)
        let (pw, d3, d1) = match at.cached {
            Some((t, ref polys)) if t == w.tau => polys,
            _ => &at.cached.insert((w.tau, witness_polys(self.0, w.tau))).1,
        };
        let (b, sign) = self.bound(w);
        let q = thrust_witness(&pw[w.rotor & 3], d3, b, sign);
        if reach < s && horner_s(&q, reach) <= 0.0 {
            return Step::Short;
        }
        let mut r = largest_root_below(&q, s);
        // A double root of `D` just above `s` (at a boundary at rest under 3/7,
        // `P_i` has the factor `D^2`, `T_i ~ 1/D`) hides the root below: the
        // quotient by `D^2` has the same sign where `D > 0`.
        if !(r < s * (1.0 - UNRESOLVED)) {
            if let Some(qd) = deflate_d2(&q, d1, s) {
                r = largest_root_below(&qd, s);
            }
        }
        // A root within rounding of `s` (an unresolved cell at its end) is no
        // progress: the walk's growing stall steps take over.
        if r < s * (1.0 - UNRESOLVED) {
            Step::To(r)
        } else {
            Step::Stay
        }
    }

    /// Per rotor and side, the point of a uniform grid ([`PROBE_GRID`]) where `T_i = P_i /
    /// D^3` (as the carried witnesses are refined) fails its tightened bound most: a step
    /// that no carried witness refutes, far from the answer, is refuted so without the exact
    /// extrema.
    fn probe(&self, at: &mut AtS<K>, _s: f64, out: &mut Carry<Witness>) -> bool {
        let a = &at.a;
        // (Violation, tau) per rotor, upper then lower.
        let mut most = [[(0.0f64, 0.0f64); 2]; 4];
        for g in 0..PROBE_GRID {
            let tau = grid_tau(g, PROBE_GRID);
            for (rotor, (m, pi)) in most.iter_mut().zip(a.p.iter()).enumerate() {
                let t = K::sa_thrust(pi, &a.pc.d, tau);
                for (mk, upper) in m.iter_mut().zip([true, false]) {
                    let (b, sign) = self.bound(&Witness { rotor, upper, tau });
                    if sign * (t - b) > mk.0 {
                        *mk = (sign * (t - b), tau);
                    }
                }
            }
        }
        let mut any = false;
        for (rotor, m) in most.iter().enumerate() {
            for (&(v, tau), upper) in m.iter().zip([true, false]) {
                if v > REFUTE {
                    out.push(Witness { rotor, upper, tau });
                    any = true;
                }
            }
        }
        any
    }

    fn check(&self, at: &mut AtS<K>, s: f64, out: &mut Carry<Witness>) -> bool {
        let p = self.0;
        let ext = extrema(p, at.completed(p, s), s);
        let (_c, v, _t) = worst(p.lower, &p.upper, &ext);
        #[cfg(feature = "trace")]
        {
            extern crate std;
            std::eprintln!(
                "check s={s:e} worst {_c:?} v={v:e} tau={_t} ext={ext:?} dmin={:?}",
                d_min(&at.a)
            );
        }
        at.ext = Some(ext);
        if v <= -0.5 * GUARD {
            return true;
        }
        for (i, e) in ext.iter().enumerate() {
            for (upper, tau, val) in [(true, e.at_max, e.max), (false, e.at_min, e.min)] {
                let w = Witness {
                    rotor: i,
                    upper,
                    tau,
                };
                let (b, sign) = self.bound(&w);
                if sign * (val - b) > 0.0 {
                    out.push(w);
                }
            }
        }
        false
    }

    fn start(&self) -> Start<Witness> {
        match start(self.0) {
            Some((s1, carry)) => Start::At(s1, carry),
            None if no_motion(self.0) => Start::NoMotion,
            None => Start::Unresolved,
        }
    }
}

/// Past the walk's margin ([`crate::search::push`]): the walk stops [`GUARD`] inside the
/// bounds, a long way in `t_f` where the binding thrust barely depends on it (5e-6 relative
/// seen, 2.5e-3 close to hover). Towards the final margin ([`final_margin`] of the extrema's
/// rounding at `s`), each `s` taken only if the exact check keeps every bound by half of it
/// there and `D` its minimum; not where `D` is small (the extrema's values are less accurate
/// there). Where the rounding bound at the answer is more than twice that at `s`, the push is
/// made again towards [`FINAL_GUARD`]. `a` and `ext` are those at `s` on entry, and at the returned `s`
/// on return (in place: an `At` is 1.3 KB of stack). From the horizon (`horizon`: the walk
/// found every `s` infeasible against its tightened bounds, and the horizon keeps the final
/// margin), [`search::climb`].
#[inline(never)]
fn push<K: DegreePair>(
    p: &Prepared<K>,
    s: f64,
    a: &mut At<K>,
    ext: &mut [Extremum; 4],
    horizon: bool,
) -> f64 {
    if d_is_small(p, a) {
        return s;
    }
    let (constraint, v, tau) = worst(p.lower, &p.upper, ext);
    // The binding thrust's slope in `s` (from the pieces alone).
    let Constraint::Thrust { rotor, side } = constraint else {
        return s;
    };
    // (Not from the horizon: the climb needs no slope.)
    let rate = if horizon {
        0.0
    } else {
        let i = usize::from(rotor & 3);
        let sign = if side == Side::Upper { 1.0 } else { -1.0 };
        let s1 = s * (1.0 + RATE_PROBE);
        let (pc1, rev1) = (K::sa_pieces(&p.c, s1), K::sa_pieces(&p.rev, s1));
        let t0 = thrusts_at(p, a, s, tau)[i];
        let t1 = thrusts_from_pieces(p, &pc1, &rev1, s1, tau)[i];
        sign * (t1 - t0) / (s1 - s)
    };
    // (The smallest margin first, then the binding extremum's: where that gains too little,
    // the other extrema's rounding is not needed.)
    let worth = |target: f64| {
        horizon || search::worth_pushing(s, v, rate, &search::Push { target, ..PUSH })
    };
    if !worth(FINAL_FLOOR) {
        return s;
    }
    let binding = (usize::from(rotor & 3), tau);
    let Some(rounding) = extrema_rounding(p, a, s, ext, binding, &worth) else {
        return s;
    };
    let target = final_margin(rounding);
    let best = push_to(p, (s, v, rate), a, ext, horizon, target);
    // (The plan keeps half the margin, four times the rounding bound at `s`: kept by twice it
    // where the bound at most doubled on the way.)
    if target < FINAL_GUARD
        && best != s
        && extrema_rounding(p, a, best, ext, binding, &|_| true)
            .is_some_and(|r| final_margin(r) > 2.0 * target)
    {
        // The rounding bound grew on the way: from `s` again, towards the largest margin.
        at_s_into(p, s, a);
        *ext = extrema(p, a, s);
        if horizon && !(v <= -0.5 * FINAL_GUARD) {
            return s;
        }
        return push_to(p, (s, v, rate), a, ext, horizon, FINAL_GUARD);
    }
    best
}

/// [`push`] towards `target` from `s` (slack `v`, the binding thrust's slope `rate`).
fn push_to<K: DegreePair>(
    p: &Prepared<K>,
    (s, v, rate): (f64, f64, f64),
    a: &mut At<K>,
    ext: &mut [Extremum; 4],
    horizon: bool,
    target: f64,
) -> f64 {
    // Each candidate is evaluated into `a` itself (no second `At` on the stack: a model-(5)
    // plan's deepest frame); `a` is evaluated again at the best `s` if the last candidate
    // was not it (the same values: the evaluation is a function of `s`).
    struct Check<'a, K: DegreePair> {
        p: &'a Prepared<K>,
        a: &'a mut At<K>,
        ext: &'a mut [Extremum; 4],
        held: f64,
        last: [Extremum; 4],
    }
    impl<K: DegreePair> Slack for Check<'_, K> {
        fn slack(&mut self, s: f64) -> Option<f64> {
            at_s_into(self.p, s, self.a);
            self.held = s;
            if d_is_small(self.p, self.a) {
                return None;
            }
            self.last = extrema(self.p, self.a, s);
            Some(worst(self.p.lower, &self.p.upper, &self.last).1)
        }
        fn keep(&mut self) {
            *self.ext = self.last;
        }
    }
    let last = *ext;
    let mut c = Check {
        p,
        a,
        ext,
        held: s,
        last,
    };
    let push = search::Push { target, ..PUSH };
    let best = if horizon {
        search::climb(&mut c, s, v, &push)
    } else {
        search::push(&mut c, s, v, rate, &push)
    };
    if c.held != best {
        at_s_into(p, best, c.a);
    }
    best
}

/// The plan at `s`, or the precondition's error.
fn assemble<K: DegreePair>(m: &Mission, p: &Prepared<K>, s: f64) -> Result<Plan, PlanError> {
    let a = at_s(p, s);
    let (dm, _) = d_min(&a);
    if !(dm > 0.0) {
        return Err(PlanError::CollectiveThrustNotPositive {
            tf: 1.0 / s,
            value: dm,
        });
    }
    let ext = extrema(p, &a, s);
    plan_at(m, p, s, &a, &ext)
}

/// `Ok(assemble_at(..))` in a frame of its own (the plan is built there, not in the walk's).
#[inline(never)]
fn plan_at<K: DegreePair>(
    m: &Mission,
    p: &Prepared<K>,
    s: f64,
    a: &At<K>,
    ext: &[Extremum; 4],
) -> Result<Plan, PlanError> {
    Ok(assemble_at(m, p, s, a, ext))
}

/// The plan at `s` from everything computed there (`D > 0` checked). Out of line: its
/// temporaries are not in the search's frame.
#[inline(never)]
fn assemble_at<K: DegreePair>(
    m: &Mission,
    p: &Prepared<K>,
    s: f64,
    a: &At<K>,
    ext: &[Extremum; 4],
) -> Plan {
    let tf = 1.0 / s;
    let (constraint, slack_neg, at_tau) = worst(p.lower, &p.upper, ext);
    let (value, bound) = match constraint {
        Constraint::Thrust { rotor, side } => {
            let r = usize::from(rotor & 3);
            let e = &ext[r];
            match side {
                Side::Lower => (e.min, p.lower),
                Side::Upper => (e.max, p.upper[r]),
            }
        }
        _ => (slack_neg, 0.0),
    };
    // J = t_f int_0^1 sum_i T_i^2 dtau (34), by Gauss-Legendre quadrature.
    let mut j = 0.0;
    for &(x, wq) in GAUSS_LEGENDRE.iter() {
        for pi in &a.p {
            let t = K::sa_thrust(pi, &a.pc.d, x);
            j += wq * t * t;
        }
    }
    build::plan_from::<K>(
        m,
        tf,
        ext,
        Binding {
            constraint,
            time: at_tau * tf,
            value,
            bound,
        },
        j * tf,
    )
}

/// Minimal-time plan under (5) (mission already validated).
pub(crate) fn min_time<K: DegreePair>(m: &Mission) -> Result<Plan, PlanError> {
    check_ends(m)?;
    let p = prepare_checked::<K>(m);
    // The start here, the walk in a frame of its own: the start's grid and the walk's `At`
    // are not on the stack at once.
    let start = Family(&p).start();
    walk_from(m, &p, start)
}

/// Where the walk's budget ran out at `s`: [`search::rescue`]'s answer, if it finds one. Out
/// of line, as the rescue: nothing of it is on the walk's stack where it does not run.
#[inline(never)]
fn rescued<K: DegreePair>(p: &Prepared<K>, s: f64, s_min: f64, last: &mut AtS<K>) -> Option<f64> {
    if !s.is_finite() {
        return None;
    }
    let none = Witness {
        rotor: 0,
        upper: false,
        tau: 0.0,
    };
    search::rescue(&Family(p), s, s_min, last, none)
}

/// The walk from the start, the final push and the plan (or the error).
#[inline(never)]
fn walk_from<K: DegreePair>(
    m: &Mission,
    p: &Prepared<K>,
    start: Start<Witness>,
) -> Result<Plan, PlanError> {
    let s_min = 1.0 / m.horizon;
    let mut last = AtS::empty();
    match largest_from(&Family(p), start, s_min, &mut last) {
        Largest::Found(s) => found(m, p, s, &mut last),
        Largest::NoMotion => Err(PlanError::NoMotion),
        Largest::Infeasible => {
            // (Into `last`, done with: a second `At` would be 1.3 KB more of this frame.)
            at_s_into(p, s_min, &mut last.a);
            let a = &last.a;
            let (dm, _) = d_min(a);
            if !(dm > 0.0) {
                return Err(PlanError::CollectiveThrustNotPositive {
                    tf: m.horizon,
                    value: dm,
                });
            }
            let mut ext = extrema(p, a, s_min);
            let (constraint, violation, tau) = worst(p.lower, &p.upper, &ext);
            // Within the walk's tightening of hover, the horizon may keep the true bounds by
            // the final margin: the push starts there.
            let kept = |margin: f64| violation <= -0.5 * margin;
            let binding = match constraint {
                Constraint::Thrust { rotor, .. } => (usize::from(rotor & 3), tau),
                _ => (0, tau),
            };
            if kept(FINAL_FLOOR)
                && !d_is_small(p, a)
                && extrema_rounding(p, a, s_min, &ext, binding, &kept)
                    .is_some_and(|r| kept(final_margin(r)))
            {
                let s = push(p, s_min, &mut last.a, &mut ext, true);
                return plan_at(m, p, s, &last.a, &ext);
            }
            Err(PlanError::NoFeasibleTime {
                horizon: m.horizon,
                constraint,
                violation,
            })
        }
        Largest::Budget(s) => match rescued(p, s, s_min, &mut last) {
            Some(s) => found(m, p, s, &mut last),
            None => Err(PlanError::NotConverged { tf: 1.0 / s }),
        },
    }
}

/// The plan from the walk's answer `s` (evaluated in `last`): past the walk's margin
/// ([`push`]), assembled.
#[inline(never)]
fn found<K: DegreePair>(
    m: &Mission,
    p: &Prepared<K>,
    s: f64,
    last: &mut AtS<K>,
) -> Result<Plan, PlanError> {
    let mut ext = match last.ext {
        Some(ext) => ext,
        None => extrema(p, last.completed(p, s), s),
    };
    let s = push(p, s, &mut last.a, &mut ext, false);
    plan_at(m, p, s, &last.a, &ext)
}

/// Extrema at `t_f = 1/s`, NaN where `D <= 0` makes (5) singular.
pub(crate) fn extrema_at<K: DegreePair>(p: &Prepared<K>, s: f64) -> [Extremum; 4] {
    let a = at_s(p, s);
    let (dm, _) = d_min(&a);
    if !(dm > 0.0) {
        let nan = Extremum {
            min: f64::NAN,
            at_min: f64::NAN,
            max: f64::NAN,
            at_max: f64::NAN,
        };
        return [nan; 4];
    }
    extrema(p, &a, s)
}

/// The collective thrust at the ends is `start.z[2] + g` and `goal.z[2] + g`, whatever `t_f`.
pub(crate) fn check_ends(m: &Mission) -> Result<(), PlanError> {
    let g = m.vehicle.gravity;
    for (field, v) in [("start.z", m.start.z[2]), ("goal.z", m.goal.z[2])] {
        if !(v + g > D_MIN_REL * g) {
            return Err(PlanError::InvalidInput {
                field,
                index: Some(2),
                value: v,
                requirement: "> -g under the small-angle model (5): the collective thrust F1'' + g must stay positive",
            });
        }
    }
    Ok(())
}

/// The plan at `t_f = 1/s` under (5), bounds not enforced; `D > 0` is.
pub(crate) fn at<K: DegreePair>(m: &Mission, s: f64) -> Result<Plan, PlanError> {
    check_ends(m)?;
    assemble(m, &prepare_checked::<K>(m), s)
}

#[cfg(test)]
mod tests {
    use super::*;
    use crate::kernel::D59;
    use crate::{Degrees, Model};

    /// The thrusts from the expansion about the start and about the goal are two evaluations
    /// of one function: they differ by at most the sum of their rounding bounds
    /// ([`thrust_rounding`]), and agree with [`thrusts_from_pieces`] bit for bit. Moves of up
    /// to 5 km from moving starts, `s` over six decades. The gaps reach 2.5 % of the
    /// bounds (79 % with one ulp in place of [`PIECE_ROUNDING`]'s 32: the rest is room for
    /// the coefficients' own rounding); with half an ulp the test fails.
    #[test]
    fn the_thrusts_rounding_bound_holds_between_the_two_expansions() {
        fn check<K: DegreePair>(d: Degrees) -> (f64, f64) {
            let mut seed = 0x9e37_79b9_7f4a_7c15u64;
            let mut next = move || {
                seed ^= seed << 13;
                seed ^= seed >> 7;
                seed ^= seed << 17;
                (seed >> 11) as f64 / (1u64 << 53) as f64 - 0.5
            };
            let (mut worst, mut tightest) = (0.0f64, f64::INFINITY);
            for k in 0..400 {
                let mut m = Mission::table_i(d);
                m.model = Model::SmallAngle;
                let reach = 10f64.powi(k % 5);
                m.goal.x[0] = reach * next();
                m.goal.y[0] = reach * next();
                m.goal.z[0] = 0.2 * reach * next();
                m.start.x[1] = 4.0 * next();
                m.start.y[1] = 4.0 * next();
                m.start.z[1] = next();
                m.start.x[2] = next();
                let p = prepare_checked::<K>(&m);
                for e in -4..2 {
                    let s = 10f64.powi(e) * (1.0 + next());
                    let a = at_s(&p, s);
                    if d_is_small(&p, &a) {
                        continue;
                    }
                    let mag = (
                        K::sa_pieces_magnitude(&p.c, s),
                        K::sa_pieces_magnitude(&p.rev, s),
                    );
                    for j in 0..=32 {
                        let tau = j as f64 / 32.0;
                        let f = thrust_rounding(&p, &a, (&mag.0, &mag.1), s, (tau, true));
                        let r = thrust_rounding(&p, &a, (&mag.0, &mag.1), s, (tau, false));
                        let t = thrusts_from_pieces(&p, &a.pc, &a.rev, s, tau);
                        for i in 0..4 {
                            let near = if tau <= 0.5 { f[i] } else { r[i] };
                            assert_eq!(near.v.to_bits(), t[i].to_bits());
                            let gap = (f[i].v - r[i].v).abs();
                            let room = f[i].e + r[i].e;
                            assert!(
                                gap <= room,
                                "mission {k}, s {s:e}, tau {tau}, rotor {i}: {gap:e} > {room:e}"
                            );
                            worst = worst.max(gap / room);
                            tightest = tightest.min(room);
                        }
                    }
                }
            }
            (worst, tightest)
        }
        let (w59, t59) = check::<D59>(Degrees::D5_9);
        let (w37, t37) = check::<crate::kernel::D37>(Degrees::D3_7);
        // The bounds are not vacuous: the two expansions come within a few percent of them.
        assert!(w59 > 0.01 && w37 > 0.01, "{w59} {w37}");
        assert!(t59 < 1e-13 && t37 < 1e-13, "{t59:e} {t37:e}");
    }

    /// The witness polynomials in `s` (at one tau) agree with the tau-polynomials at one `s`.
    #[test]
    #[allow(clippy::needless_range_loop)]
    fn witness_matches_extrema_polys() {
        let mut m = Mission::table_i(Degrees::D5_9);
        m.model = Model::SmallAngle;
        m.start.z[1] = 0.7;
        m.start.x[3] = -0.4;
        let p = prepare_checked::<D59>(&m);
        for &tau in &[0.0, 0.3327, 0.81, 1.0] {
            let (pw, d3, _) = witness_polys(&p, tau);
            for &s in &[0.1, 0.1453, 0.2, 0.5] {
                let at = at_s(&p, s);
                let mut dd3 = 0.0;
                for k in (0..7).rev() {
                    dd3 = dd3 * s + d3[k];
                }
                for i in 0..4 {
                    let t = D59::sa_thrust(&at.p[i], &at.pc.d, tau);
                    let tw = horner_s(&pw[i], s) / dd3;
                    assert!((t - tw).abs() < 1e-9 * (1.0 + t.abs()), "{t} {tw}");
                }
            }
        }
    }

    /// The witness polynomials in lanes (`sa_witness4`) are, lane by lane, the bits of
    /// `sa_witness` at each lane's `tau`, for both degree pairs and varied missions.
    #[test]
    fn witness_polys_in_lanes_are_the_scalar_ones_bit_for_bit() {
        fn check<K: DegreePair>(d: Degrees) {
            let mut rng = crate::poly::test_util::Lcg(7);
            for _ in 0..200 {
                let mut m = Mission::table_i(d);
                m.model = Model::SmallAngle;
                m.goal.x[0] = 60.0 * rng.next() - 30.0;
                m.goal.y[0] = 60.0 * rng.next() - 30.0;
                m.goal.z[0] = 10.0 * rng.next() - 5.0;
                m.goal.yaw[0] = 2.0 * rng.next() - 1.0;
                m.start.x[1] = 4.0 * rng.next() - 2.0;
                m.start.z[1] = rng.next() - 0.5;
                let p = prepare_checked::<K>(&m);
                let tau = crate::poly::lanes::l(|_| rng.next());
                let (pw, d3, d1) = K::sa_witness4(&p.c, tau, &p.w);
                for (g, &t) in tau.iter().enumerate() {
                    let (qw, q3, q1) = K::sa_witness(&p.c, t, &p.w);
                    let bits =
                        |v: &[f64]| v.iter().map(|x| x.to_bits()).collect::<std::vec::Vec<_>>();
                    for i in 0..4 {
                        let lane: std::vec::Vec<f64> = pw[i].iter().map(|l| l[g]).collect();
                        assert_eq!(bits(&lane), bits(&qw[i]), "rotor {i} at tau {t}");
                    }
                    let lane3: std::vec::Vec<f64> = d3.iter().map(|l| l[g]).collect();
                    let lane1: std::vec::Vec<f64> = d1.iter().map(|l| l[g]).collect();
                    assert_eq!(bits(&lane3), bits(&q3));
                    assert_eq!(bits(&lane1), bits(&q1));
                }
            }
        }
        check::<D59>(Degrees::D5_9);
        check::<crate::kernel::D37>(Degrees::D3_7);
    }

    /// The expansion about the goal (reversed move) agrees with the one about the start.
    #[test]
    fn reversed_pieces_match_the_forward_ones() {
        let mut m = Mission::table_i(Degrees::D5_9);
        m.model = Model::SmallAngle;
        m.start.z[1] = 0.7;
        m.start.x[3] = -0.4;
        m.goal.x[1] = 0.3;
        m.goal.y[2] = -0.2;
        m.goal.z[1] = 0.1;
        let p = prepare_checked::<D59>(&m);
        for &s in &[0.1, 0.1453, 0.5] {
            let at = at_s(&p, s);
            for &tau in &[0.0, 0.3, 0.5, 0.51, 0.8, 1.0] {
                let fwd: [[f64; 3]; 4] = [
                    piece_at(&at.pc.d, tau),
                    piece_at(&at.pc.x, tau),
                    piece_at(&at.pc.y, tau),
                    piece_at(&at.pc.psi, tau),
                ];
                let rev: [[f64; 3]; 4] = [
                    piece_at(&at.rev.d, 1.0 - tau),
                    piece_at(&at.rev.x, 1.0 - tau),
                    piece_at(&at.rev.y, 1.0 - tau),
                    piece_at(&at.rev.psi, 1.0 - tau),
                ];
                for (f, r) in fwd.iter().zip(rev.iter()) {
                    for (k, sign) in [(0, 1.0), (1, -1.0), (2, 1.0)] {
                        let (a, b) = (f[k], sign * r[k]);
                        assert!(
                            (a - b).abs() < 1e-9 * (1.0 + a.abs()),
                            "s {s} tau {tau} k {k}: {a} vs {b}"
                        );
                    }
                }
            }
        }
    }

    /// Where `D` is small, the polish finds each rotor's extremum near a grid point at least
    /// as extreme as a dense sampling of its two cells (spacing 1.6e-6: below the true
    /// extremum by `T'' 3e-13` at most), and reports the thrust where it is.
    #[test]
    fn polish_finds_the_extremum_of_its_cells() {
        let mut m = Mission::rest_to_rest(FlatState::at_rest(20.0, 0.0, 4.0, 0.0));
        m.model = Model::SmallAngle;
        m.goal.z[2] = -9.75;
        m.start.y[1] = 0.3;
        let p = prepare_checked::<D59>(&m);
        let h = 1.0 / GRID_SMALL_D as f64;
        let mut polished = 0;
        for s in [0.08, 0.1, 0.15, 0.2] {
            let a = at_s(&p, s);
            assert!(d_is_small(&p, &a), "s = {s}");
            for i in 0..4 {
                for sign in [1.0, -1.0] {
                    let t = |x: f64| thrusts_at(&p, &a, s, x)[i];
                    // The grid's most extreme point, and the dense sampling around it.
                    let g = (0..=GRID_SMALL_D).map(|j| j as f64 * h).fold(0.0, |b, x| {
                        if sign * t(x) > sign * t(b) {
                            x
                        } else {
                            b
                        }
                    });
                    let (lo, hi) = ((g - h).max(0.0), (g + h).min(1.0));
                    let dense = (0..=20_000)
                        .map(|k| sign * t(lo + (hi - lo) * k as f64 / 20_000.0))
                        .fold(f64::NEG_INFINITY, f64::max);
                    let (at, v) = polish(&p, &a, s, i, g, t(g), sign);
                    assert_eq!(v, t(at), "s = {s}, rotor {i}, sign {sign}");
                    assert!(
                        sign * v >= dense - 1e-15 * (1.0 + dense.abs()),
                        "s = {s}, rotor {i}, sign {sign}: {} against {dense}",
                        sign * v
                    );
                    polished += usize::from(at != g);
                }
            }
        }
        assert!(polished > 16, "{polished}");
    }

    /// A root at the current point's scale, found to full precision (Newton must not be
    /// thrown off once converged).
    #[test]
    fn witness_root_to_full_precision() {
        let q = [
            -187.08141776195228,
            -53.18377301769715,
            8977.755334782723,
            6754.195013969237,
            466977.75521890016,
            124943.90392197846,
            -6748475.860820329,
            -1037926.9904873751,
            22087524.784223933,
        ];
        let r = largest_root_below(&q, 0.14510873702003188);
        assert!(horner_s(&q, r).abs() < 1e-10, "{r} {}", horner_s(&q, r));
        // Badly scaled: the root far below the scale.
        let q = [
            -270.5926999990588,
            -0.0,
            432.17999999481344,
            -0.0,
            -52298.34503905299,
            -0.0,
            -188034.35097656833,
            -0.0,
            691778.28515625,
        ];
        let r = asymptotic_root(&q).unwrap();
        assert!(horner_s(&q, r).abs() < 1e-8, "{r}");
        assert!(horner_s(&q, 1.000001 * r) > 0.0);
    }
}
