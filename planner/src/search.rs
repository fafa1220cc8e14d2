//! The certified search over `s = 1/t_f`, once for every family of constraints: the hover
//! thrusts (29)/(47), the pitch and roll bounds (32), the energy objectives' feasible set and
//! the small-angle model (5). A family implements [`Constraints`]; [`walk`] and [`largest`]
//! are the search, with one set of rounding guards, one trace and one iteration budget.
//!
//! The walk steps from `s` towards `end` and never steps over a feasible `s`:
//!
//! 1. The witnesses at hand (carried from the last step, or from the start) are refined at
//!    the current `s`; each that still fails certifies the stretch from `s` to the nearest
//!    root of its witness polynomial infeasible, and the walk moves to the farthest such root
//!    of all (the nearest when none is certified beyond).
//! 2. Where none does, the family's probes (cheap witnesses at `s`: under (5), the most
//!    violated points of a grid) are refined and stepped the same way.
//! 3. Only a step that neither refutes pays for the family's exact check (the closed-form
//!    extrema of every constraint): no violation is the only way to declare `s` feasible;
//!    otherwise the violated extrema are the next witnesses.
//!
//! A witness polynomial touches the envelope of its constraint at `s` (envelope theorem), so
//! the steps converge quadratically once close. The families aim at bounds tightened by
//! [`TIGHTEN`] and declare feasibility against the true ones, so a returned `s` keeps them
//! exactly in floating point. Residual risk: a feasible stretch narrower than the rounding of
//! one root (relative ~1e-13) could be stepped over.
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

// `!(x >= y)` is meant: NaN fails the test.
#![allow(clippy::neg_cmp_op_on_partial_ord)]

use crate::kernel::NS;
use crate::poly::roots::unit_roots_quartic;

/// The most witnesses a walk carries (every side of every constraint of a family).
pub const MAX_W: usize = 12;

/// Where a witness's polynomial takes the walk.
pub(crate) enum Step {
    /// To this `s`: everything between is certified infeasible.
    To(f64),
    /// The witness fails all the way to the end of the walk.
    Never,
    /// The witness certifies a step, not as far as the walk's `reach` (not located): it is
    /// carried, the step is another's.
    // Only the small-angle family (model (5)) gives it.
    #[cfg_attr(not(feature = "small-angle"), allow(dead_code))]
    Short,
    /// Nothing certified (its sign at `s` is within rounding): no step.
    // Only the small-angle family (model (5)) gives it.
    #[cfg_attr(not(feature = "small-angle"), allow(dead_code))]
    Stay,
}

/// Witnesses carried from one step of a walk to the next.
#[derive(Clone, Copy)]
pub(crate) struct Carry<W> {
    w: [W; MAX_W],
    n: usize,
}

impl<W: Copy> Carry<W> {
    /// No witness; `none` fills the unused slots.
    pub fn empty(none: W) -> Self {
        Carry {
            w: [none; MAX_W],
            n: 0,
        }
    }
    /// Add a witness (beyond [`MAX_W`] it is dropped: the walk stays certified, only slower).
    pub fn push(&mut self, w: W) {
        if let Some(slot) = self.w.get_mut(self.n) {
            *slot = w;
            self.n += 1;
        }
    }
}

/// A family of constraints over `s`: what the walk needs of it.
pub(crate) trait Constraints {
    /// A constraint found violated at a known `tau`.
    type Witness: Copy;
    /// Everything the family evaluates at one `s` (the exact check's results included).
    type At;
    /// The family evaluated at `s`.
    fn at(&self, s: f64) -> Self::At;
    /// `*at = self.at(s)`, in place (a family whose `At` is large overrides it to write only
    /// what changes).
    #[inline]
    fn at_in(&self, at: &mut Self::At, s: f64) {
        *at = self.at(s);
    }
    /// A precondition that fails at `s` (under (5): `D > 0`), and where it takes the walk;
    /// the carried witnesses wait. `None`: it holds.
    fn singular(&self, _at: &mut Self::At, _s: f64, _end: f64) -> Option<Step> {
        None
    }
    /// The witness refined at `s` (towards its constraint's extremum), if it still fails
    /// there by more than [`REFUTE`] against the tightened bound.
    fn refine(&self, at: &mut Self::At, w: &Self::Witness) -> Option<Self::Witness>;
    /// Where the witness polynomial of `w` takes the walk from `s` towards `end`. The walk
    /// already goes to `reach` (another witness's step, or `s`): a step that would stop
    /// short of it may be answered [`Step::Short`] without locating it.
    fn step(&self, at: &mut Self::At, w: &Self::Witness, s: f64, end: f64, reach: f64) -> Step;
    /// Cheap witnesses at `s` for a walk step that no carried witness refutes (under (5): the
    /// most violated points of a grid), pushed to `out` (empty on entry); `true` if any. They
    /// refute `s` as carried ones do (refined, then stepped); only a step none of them
    /// certifies pays for the exact check.
    #[inline]
    fn probe(&self, _at: &mut Self::At, _s: f64, _out: &mut Carry<Self::Witness>) -> bool {
        false
    }
    /// The exact check at `s`: `true` if every constraint holds (against the true bounds);
    /// otherwise the violated constraints' witnesses are pushed to `out` (empty on entry).
    fn check(&self, at: &mut Self::At, s: f64, out: &mut Carry<Self::Witness>) -> bool;
    /// The asymptotic start: `s_0` with `(s_0, inf)` certified infeasible, and the witnesses
    /// that still fail at `s_0`.
    fn start(&self) -> Start<Self::Witness>;
}

/// Where a walk from `s = infinity` starts.
pub(crate) enum Start<W> {
    /// At `s_0`, everything above certified infeasible, with these witnesses.
    At(f64, Carry<W>),
    /// No constraint depends on `s` (start and goal the same state at rest).
    NoMotion,
    /// Certified infeasible for every `s > 0`.
    Infeasible,
    /// No certified start found (a limit of the family's start, reported as not converged).
    // Only the small-angle family (model (5)) gives it.
    #[cfg_attr(not(feature = "small-angle"), allow(dead_code))]
    Unresolved,
}

/// Outcome of the search for the largest feasible `s` (the minimal time).
pub(crate) enum Largest {
    /// The largest feasible `s` in `[s_min, inf)` (everything evaluated there is in `at`).
    Found(f64),
    /// No constraint depends on `s`.
    NoMotion,
    /// Certified: no feasible `s >= s_min`.
    Infeasible,
    /// Budget exhausted at this `s`.
    Budget(f64),
}

/// The largest feasible `s >= s_min`: the walk down from the asymptotic start, which
/// certifies everything above its answer infeasible.
#[inline]
pub(crate) fn largest<C: Constraints>(c: &C, s_min: f64, at: &mut C::At) -> Largest {
    largest_from(c, c.start(), s_min, at)
}

/// [`largest`] from the family's start, found by the caller (so that its frame and the
/// walk's need not be on the stack at once).
#[inline]
pub(crate) fn largest_from<C: Constraints>(
    c: &C,
    start: Start<C::Witness>,
    s_min: f64,
    at: &mut C::At,
) -> Largest {
    match start {
        Start::NoMotion => Largest::NoMotion,
        Start::Infeasible => Largest::Infeasible,
        Start::Unresolved => Largest::Budget(f64::INFINITY),
        // Below the horizon's end already (the walk would turn upwards).
        Start::At(s0, _) if !(s0 >= s_min) => Largest::Infeasible,
        Start::At(s0, carry) => match walk(c, s0, s_min, carry, at) {
            Walk::Found(s) => Largest::Found(s),
            Walk::Empty => Largest::Infeasible,
            Walk::Budget(s) => Largest::Budget(s),
        },
    }
}

/// A family's exact check at one `s`, for [`push`].
pub(crate) trait Slack {
    /// The worst slack of every bound at `s` (negative: all kept; the largest violation
    /// otherwise), `None` where the family does not push (its check loses accuracy there).
    fn slack(&mut self, s: f64) -> Option<f64>;
    /// The `s` last given to [`Slack::slack`] is the best so far: keep what was evaluated there.
    fn keep(&mut self);
}

/// How far [`push`] goes past a walk's margin.
#[derive(Clone, Copy)]
pub(crate) struct Push {
    /// The slack aimed at: every bound kept by `target` (the plan keeps `target / 2`).
    pub target: f64,
    /// The push is not tried where it would gain less than this (relative in `s`).
    pub gain: f64,
    /// The push goes at most this far beyond the walk's answer (relative in `s`).
    pub max: f64,
    /// Secant steps (exact checks) at most.
    pub steps: usize,
}

/// Past a walk's margin. A walk stops where its witnesses meet their tightened bounds: a long
/// way in `t_f` where the binding constraint barely depends on `s` (close to hover, or late in
/// a long move: `t_f` off by the margin over the slope). Secant steps on the worst slack, from
/// the walk's answer `s` (slack `v`, the binding constraint's slope `rate` in `s`) towards
/// `-target`, the first where `rate` puts it (a probe near `s` would see the slope drown in
/// the rounding of the slack close to hover); the largest `s'` whose exact check keeps every
/// bound by `target / 2` is returned, `s` if none, or where the push would gain less than
/// `gain` of `s`.
pub(crate) fn push(c: &mut dyn Slack, s: f64, v: f64, rate: f64, p: &Push) -> f64 {
    if !worth_pushing(s, v, rate, p) {
        return s;
    }
    let hi = s * (1.0 + p.max);
    let s1 = s + (-p.target - v) / rate;
    secant(c, (s, v), if s1 < hi { s1 } else { hi }, (s, hi), p)
}

/// Whether [`push`] from `(s, v)` with slope `rate` would gain `p.gain` of `s` at least.
pub(crate) fn worth_pushing(s: f64, v: f64, rate: f64, p: &Push) -> bool {
    rate > 0.0 && (-p.target - v) / rate >= p.gain * s
}

/// Doublings of `s` a [`climb`] takes at most (`2^64`: every `s` from the horizon's up).
const CLIMB: usize = 64;
/// Secant steps of a [`climb`] inside its last doubling (from its ends, farther from the
/// bound than a push's first point).
const CLIMB_STEPS: usize = 16;

/// Where a walk certifies every `s` down to `s_min` infeasible against its tightened bounds
/// but `s_min` keeps the true ones (slack `v`, at most `-target / 2`): a mission within the
/// walk's tightening of hover, whose binding constraint's slope is lost in the rounding of
/// its slack near `s_min`. `s` doubles while its exact check keeps the bounds, then secant
/// steps inside the last doubling go towards `-target`, as in [`push`]; the largest `s`
/// that keeps every bound by `target / 2` is returned.
pub(crate) fn climb(c: &mut dyn Slack, s_min: f64, v: f64, p: &Push) -> f64 {
    let (mut s0, mut v0) = (s_min, v);
    for _ in 0..CLIMB {
        let s1 = 2.0 * s0;
        let Some(v1) = c.slack(s1) else {
            return s0;
        };
        if !(v1 <= -0.5 * p.target) {
            // `(s0, s1)` holds the bound: its secant point first.
            let next = s0 + (-p.target - v0) * (s1 - s0) / (v1 - v0);
            if !(next > s0 && next < s1) {
                return s0;
            }
            let p = Push {
                steps: CLIMB_STEPS,
                ..*p
            };
            return secant(c, (s0, v0), next, (s0, s1), &p);
        }
        c.keep();
        (s0, v0) = (s1, v1);
    }
    s0
}

/// Secant steps on the worst slack towards `-p.target`, from `(s0, v0)` and the first
/// candidate `s1`, inside `(lo, hi)`: `lo` keeps every bound by `p.target / 2`, `hi` is the
/// range's end or does not. The bracket narrows with every check; a secant point outside it
/// (or none, two equal slacks) gives way to the bracket's midpoint. Returns the largest
/// candidate that keeps every bound by `p.target / 2` (`lo` if none does); it stops once a
/// candidate's slack is within `p.target / 4` of `-p.target`.
fn secant(c: &mut dyn Slack, (s0, v0): (f64, f64), s1: f64, (lo, hi): (f64, f64), p: &Push) -> f64 {
    let (mut s0, mut v0, mut s1, mut lo, mut hi) = (s0, v0, s1, lo, hi);
    for _ in 0..p.steps {
        let Some(v1) = c.slack(s1) else {
            break;
        };
        if v1 <= -0.5 * p.target {
            if s1 > lo {
                lo = s1;
                c.keep();
            }
        } else if s1 < hi {
            hi = s1;
        }
        if !(libm::fabs(v1 + p.target) > 0.25 * p.target) {
            break;
        }
        let mut next = s1 + (-p.target - v1) * (s1 - s0) / (v1 - v0);
        if !(next > lo && next < hi) {
            next = 0.5 * (lo + hi);
            if !(next > lo && next < hi) {
                break;
            }
        }
        (s0, v0, s1) = (s1, v1, next);
    }
    lo
}

/// Outcome of a walk.
pub(crate) enum Walk {
    /// The first feasible `s` on the way (everything evaluated there is in the walk's `at`).
    Found(f64),
    /// Certified: no feasible `s` between the start and the end.
    Empty,
    /// Budget exhausted at this `s`.
    Budget(f64),
}

/// The certified walk from `from` towards `end` (either direction; see the module). `at`
/// holds the family evaluated at the last `s` visited (at the answer, when one is found).
/// Out of line: its frame is not on the stack while the start is found.
#[inline(never)]
pub(crate) fn walk<C: Constraints>(
    c: &C,
    from: f64,
    end: f64,
    mut carry: Carry<C::Witness>,
    at: &mut C::At,
) -> Walk {
    let down = end < from;
    let mut s = from;
    let mut stall = STALL_MIN;
    for _ in 0..MAX_ITER {
        // Also catches s = NaN.
        if !(if down { s >= end } else { s <= end }) {
            return Walk::Empty;
        }
        let mut next = s;
        c.at_in(at, s);
        if let Some(step) = c.singular(at, s, end) {
            if certified(down, &mut next, step).is_none() {
                return Walk::Empty;
            }
        } else {
            // The carried witnesses that still refute s, compacted in place; where none does,
            // the family's probes, likewise.
            let Some(mut kept) = refute(c, at, &mut carry, (s, end, down), &mut next) else {
                return Walk::Empty;
            };
            if kept == 0 && c.probe(at, s, &mut carry) {
                let Some(k) = refute(c, at, &mut carry, (s, end, down), &mut next) else {
                    return Walk::Empty;
                };
                kept = k;
            }
            #[cfg(feature = "trace")]
            if kept > 0 {
                extern crate std;
                std::eprintln!(
                    "s = {s:.15e} tf = {:.12} refuted by {kept} carried or probe witness(es)",
                    1.0 / s
                );
            }
            if kept == 0 {
                let feasible = c.check(at, s, &mut carry);
                #[cfg(feature = "trace")]
                {
                    extern crate std;
                    std::eprintln!("s = {s:.15e} tf = {:.12} feasible: {feasible}", 1.0 / s);
                }
                if feasible {
                    return Walk::Found(s);
                }
                // The violated constraints' witnesses that certify a step. (Kept from a copy
                // of the found ones: compacted in place, the copy between slots of one
                // array was a call of memmove, 1.5 KB of flash on a Cortex-M. One loop shared
                // with the carried witnesses' above does that too: measured, it took the M4F
                // minimal image from 63 968 to 65 604 B, over its 64 KB.)
                let found = carry;
                carry.n = 0;
                for k in 0..MAX_W {
                    if k >= found.n {
                        break;
                    }
                    let w = found.w[k];
                    let step = c.step(at, &w, s, end, next);
                    match certified(down, &mut next, step) {
                        None => return Walk::Empty,
                        Some(true) => carry.push(w),
                        Some(false) => {}
                    }
                }
            }
        }
        if next == s {
            // Violated against the true bounds but not beyond rounding against the tightened
            // ones (or, under (5), where the witnesses' own evaluation cannot resolve what the
            // exact check found): step by a rounding-scale amount, growing while it repeats.
            next = if down {
                s * (1.0 - stall)
            } else {
                s * (1.0 + stall)
            };
            stall = (4.0 * stall).min(STALL_MAX);
        } else {
            stall = STALL_MIN;
        }
        s = next;
    }
    Walk::Budget(s)
}

/// Where a downward walk's budget ran out at `from` (under (5), close to where `D` vanishes at
/// a boundary state nearly at rest: every witness there is within its evaluation's rounding,
/// and the walk creeps by stall steps), the exact checks alone: at `from` (the walk's next
/// point, not yet checked), then at `from (1 - 2^k STALL_MAX)`, `k = 1, 2, ...` down to `end`,
/// then bisection between the last infeasible and the first feasible point, to `1e-13`
/// relative. The answer keeps every bound (the exact check passed
/// there, `at` holds its evaluation); it is the minimal time only if no feasible stretch lies
/// between the geometric points above the first feasible one, which nothing certifies.
/// `None` if none of them is feasible. Bounded: at most 64 checks of each kind. Out of line:
/// its frame (a `Carry`) is not on the walk's caller's stack where it does not run.
#[cfg(feature = "small-angle")]
#[inline(never)]
pub(crate) fn rescue<C: Constraints>(
    c: &C,
    from: f64,
    end: f64,
    at: &mut C::At,
    none: C::Witness,
) -> Option<f64> {
    let mut out = Carry::empty(none);
    // As the walk decides: not singular there, and the exact check passes.
    let mut feasible = |s: f64, at: &mut C::At| {
        c.at_in(at, s);
        out.n = 0;
        c.singular(at, s, end).is_none() && c.check(at, s, &mut out)
    };
    let (mut hi, mut lo) = (f64::INFINITY, f64::NAN);
    let mut step = 0.0;
    for _ in 0..MAX_ITER {
        let s = (from * (1.0 - step)).max(end);
        if !(s < hi) {
            return None;
        }
        if feasible(s, at) {
            lo = s;
            break;
        }
        if s <= end {
            return None;
        }
        hi = s;
        step = if step > 0.0 {
            2.0 * step
        } else {
            2.0 * STALL_MAX
        };
    }
    if !(lo > 0.0) {
        return None;
    }
    if !hi.is_finite() {
        // `from` itself is feasible (`at` holds it).
        return Some(lo);
    }
    let mut at_lo = true;
    for _ in 0..MAX_ITER {
        if hi - lo <= 1e-13 * hi {
            break;
        }
        let mid = 0.5 * (lo + hi);
        at_lo = feasible(mid, at);
        if at_lo {
            lo = mid;
        } else {
            hi = mid;
        }
    }
    if !at_lo && !feasible(lo, at) {
        return None;
    }
    Some(lo)
}

/// What a step certifies: `None` nothing feasible to the end; else whether its witness is
/// carried, `next` moved to its root if that goes further (`down`: the walk's direction).
#[inline(always)]
fn certified(down: bool, next: &mut f64, step: Step) -> Option<bool> {
    match step {
        Step::To(r) => {
            if (down && r < *next) || (!down && r > *next) {
                *next = r;
            }
            Some(true)
        }
        Step::Short => Some(true),
        Step::Stay => Some(false),
        Step::Never => None,
    }
}

/// The witnesses of `carry` that still refute `s` (refined there), compacted in place, each
/// step certified moving `next` ([`certified`]; the walk at `s` towards `end`, `down` its
/// direction); `None` if one certifies that nothing is feasible to `end`.
#[inline(always)]
fn refute<C: Constraints>(
    c: &C,
    at: &mut C::At,
    carry: &mut Carry<C::Witness>,
    (s, end, down): (f64, f64, bool),
    next: &mut f64,
) -> Option<usize> {
    // (Bounds LLVM can prove: k < MAX_W, kept <= k; no panic path.)
    let mut kept = 0;
    for k in 0..MAX_W {
        if k >= carry.n {
            break;
        }
        if let Some(w) = c.refine(at, &carry.w[k]) {
            let step = c.step(at, &w, s, end, *next);
            if certified(down, next, step)? {
                if let Some(slot) = carry.w.get_mut(kept) {
                    *slot = w;
                }
                kept += 1;
            }
        }
    }
    carry.n = kept;
    Some(kept)
}

/// The first uncertified step (relative) where no witness certifies one; it grows by 4 per
/// repetition up to [`STALL_MAX`]: the only steps that could step over a feasible stretch,
/// one of at most that relative width.
pub const STALL_MIN: f64 = 1e-15;
/// The largest uncertified step (relative).
pub const STALL_MAX: f64 = 1e-9;

/// How much the searches tighten every bound, so that they stop strictly inside them.
pub const TIGHTEN: f64 = 1e-12;
/// Iteration budget of a search (bounded time); typical missions need 4 to 10.
pub const MAX_ITER: usize = 64;
/// A witness refutes `s` only if it fails by more than this (normalised thrust or rad).
pub const REFUTE: f64 = 1e-13;

/// `q(x)` by Horner.
#[cfg_attr(not(soft_f64), inline)]
#[cfg_attr(soft_f64, inline(never))]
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

/// `q'(x)` by Horner.
#[inline]
pub(crate) fn slope(q: &[f64; NS], x: f64) -> f64 {
    ((4.0 * q[4] * x + 3.0 * q[3]) * x + 2.0 * q[2]) * x + q[1]
}

/// The Taylor coefficients of `q` about `x`: `q(x + t) = sum_k c_k t^k`.
#[inline]
fn taylor_shift(q: &[f64; NS], x: f64) -> [f64; NS] {
    let mut c = *q;
    for i in 0..NS - 1 {
        for j in (i..NS - 1).rev() {
            c[j] += x * c[j + 1];
        }
    }
    c
}

/// Where the witness polynomial `q` takes a walk from `s` towards `end`. `mag[p]` bounds the
/// magnitudes `q`'s coefficient `q[p]` was summed from: where they cancel (a thrust at
/// `tau = 1` does not depend on `s`, its higher coefficients are rounding), `q(s)` carries
/// an error of `~eps sum_p mag[p] s^p`, which at a huge `s` (a tiny move with moving ends)
/// exceeds `q(s)` itself. A `q` not positive at `s` certifies nothing (issue 13: such a
/// witness took a walk from `s = 2e5` to 0 past a feasible horizon); one positive only
/// within that error certifies only a step within [`NEAR`] of `s` (the step of a witness
/// that fails by a rounding-scale amount, next to its root).
pub(crate) fn witness_step(q: &[f64; NS], mag: &[f64; NS], s: f64, end: f64) -> Step {
    let v = horner(q, s);
    if !(v > 0.0) {
        return Step::Stay;
    }
    let sure = v > rounding(mag, s);
    match nearest_root(q, s, end) {
        Some(r) if sure || libm::fabs(r - s) <= NEAR * s => Step::To(r),
        None if sure => Step::Never,
        _ => Step::Stay,
    }
}

/// The longest step (relative) of a witness whose sign at `s` is within its rounding.
pub const NEAR: f64 = 1e-9;

/// One Newton step on `a` from `r`, kept only if it stays in `[0, 1]` and lowers `|a|`.
fn newton_toward(a: &[f64; NS], r: f64) -> f64 {
    let f = horner(a, r);
    let n = r - f / slope(a, r);
    if n.is_finite() && (0.0..=1.0).contains(&n) && libm::fabs(horner(a, n)) < libm::fabs(f) {
        n
    } else {
        r
    }
}

/// Given `q(s) > 0`: the root of `q` nearest to `s` on the way to `end` (either side of
/// `s`), or `None` if `q > 0` all the way to `end`.
///
/// Downwards (`0 <= end < s`) `q` is only scaled, `Q(sigma) = q(s sigma)` (no shift cancels;
/// a root below `end` ends the walk as `None` would); upwards it is shifted to `s` and scaled,
/// `Q(sigma) = q(s + sigma (end - s))`. A candidate counts where `Q` is at most the rounding
/// of the shift and its evaluation, `64 eps sum_p |q_p| (|b| + |h| sigma)^p` (`b` the base,
/// `h` the scale). A root next to `s` (which the closed form may round onto it) is polished by
/// two guarded Newton steps to its own tiny distance, and the answer is never `s` itself.
fn nearest_root_at_scale(q: &[f64; NS], s: f64, end: f64) -> Option<f64> {
    let down = end < s && end >= 0.0;
    let (b, h) = if down { (0.0, s) } else { (s, end - s) };
    // Taylor shift to b, then scale.
    let c = if b != 0.0 { taylor_shift(q, b) } else { *q };
    let mut a = [0.0; NS];
    let mut f = 1.0;
    for p in 0..NS {
        a[p] = c[p] * f;
        f *= h;
    }
    // Distance in sigma from the current point (sigma = 1 downwards, else 0).
    let dist = |r: f64| if down { 1.0 - r } else { r };
    let (ab, ah) = (libm::fabs(b), libm::fabs(h));
    let mut best = f64::INFINITY;
    let mut root = 0.0;
    for r in unit_roots_quartic(&a) {
        // A root that rounding put at (or clamped to) the current point is kept: it gives
        // the minimal step below.
        if (0.0..=1.0).contains(&r) && dist(r) < best {
            let v = horner(&a, r);
            if v <= 0.0 || v <= rounding(q, ab + ah * r) {
                best = dist(r);
                root = r;
            }
        }
    }
    if best > 1.0 {
        return None;
    }
    if best < 1e-8 {
        root = newton_toward(&a, newton_toward(&a, root));
    }
    // Never stay on the current point.
    let d = dist(root);
    let d = if d < 1e-15 { 1e-15 } else { d };
    let root = if down { 1.0 - d } else { d };
    Some(b + root * h)
}

/// Given `q(s) > 0`: the root of `q` nearest to `s` on the way to `end` (either side of
/// `s`), or `None` if `q > 0` all the way to `end` (see [`nearest_root_at_scale`]).
///
/// Downwards, Newton's method from `s` comes first ([`newton_root_below`]): where it certifies
/// the largest root of `q`, that is the answer, without the closed form. Otherwise a root far
/// below `s` (or none) is re-examined: the closed form on `[0, s]` loses roots where the
/// scaled coefficients are unbalanced (huge `s`, tiny high-order terms). `x` is halved from
/// `s` while Descartes' rule certifies `q > 0` on `[x / 2, s]`; then the solve is repeated on
/// `[0, x]`, at the root's own scale.
pub(crate) fn nearest_root(q: &[f64; NS], s: f64, end: f64) -> Option<f64> {
    let down = end < s && end >= 0.0;
    if down {
        if let Some(r) = newton_root_below(q, s) {
            return Some(r);
        }
    }
    let r = nearest_root_at_scale(q, s, end);
    let deep = match r {
        Some(r) => r < 0.0625 * s,
        None => true,
    };
    if !down || !deep {
        return r;
    }
    let mut x = s;
    for _ in 0..1100 {
        let half = 0.5 * x;
        if !(half > end && no_root_between(q, half, s)) {
            break;
        }
        x = half;
    }
    if x == s {
        // The closed form's answer stands (no certificate below s).
        return r;
    }
    if 0.5 * x <= end && no_root_between(q, end, s) {
        return None;
    }
    nearest_root_at_scale(q, x, end)
}

/// Newton steps that may certify a root in place of the closed form.
const NEWTON_DOWN: usize = 12;

/// Given `q(x) > 0` (`x > 0`): the root of `q` below `x` by Newton's method from `x`, where it
/// is certified to be the largest root of `q` (and so the nearest below `x`): `q` vanishes
/// there to the rounding of its evaluation ([`rounding`]), and every Taylor coefficient of `q`
/// about it beyond the constant one is positive by more than the rounding of the shift (so
/// `q(r + t) >= q(r) + c_1 t > 0` for every `t` beyond rounding). `None` where that does not
/// hold within [`NEWTON_DOWN`] steps (roots above `x`, a root near a turning point, slow
/// convergence) or the root is within `1e-15` of `x`: the caller's closed form decides.
///
/// Near a simple largest root of a quartic that grows beyond it, the usual case of a walk's
/// witness and of the asymptotic start, the iterates decrease to it quadratically: four or
/// five steps of a few operations each, and one Taylor shift, where the closed form takes a
/// resolvent cubic, square roots and a cube root.
fn newton_root_below(q: &[f64; NS], x: f64) -> Option<f64> {
    let mut r = x;
    let mut at_root = false;
    for _ in 0..NEWTON_DOWN {
        let f = horner(q, r);
        let d = slope(q, r);
        let n = r - f / d;
        if libm::fabs(f) <= rounding(q, r) {
            // At the root to rounding: one more step, kept if it lowers |q| (the closed
            // form's polish), so that the root is as exact as its evaluation allows.
            if n.is_finite() && libm::fabs(horner(q, n)) < libm::fabs(f) {
                r = n;
            }
            at_root = true;
            break;
        }
        // Downwards only, and not below 0.
        if !(f > 0.0 && d > 0.0 && n < r && n >= 0.0) {
            return None;
        }
        r = n;
    }
    if !(at_root && libm::fabs(horner(q, r)) <= rounding(q, r)) {
        return None;
    }
    if !(x - r >= 1e-15 * x) {
        return None;
    }
    // The Taylor coefficients about r, and the magnitudes each was summed from (about |r|:
    // the polish may leave a root at 0 a rounding below it).
    let c = taylor_shift(q, r);
    let m = taylor_shift(&q.map(libm::fabs), libm::fabs(r));
    let sure = |k: usize| m[k] == 0.0 || c[k] > 64.0 * f64::EPSILON * m[k];
    (c[1] > 64.0 * f64::EPSILON * m[1] && (2..NS).all(sure)).then_some(r)
}

/// `q` has no root in `(a, b)` (`0 <= a < b`, `q(a), q(b) > 0`), by Descartes' rule on
/// `(1 + u)^4 q((a + b u) / (1 + u))`: all its coefficients positive.
fn no_root_between(q: &[f64; NS], a: f64, b: f64) -> bool {
    // sum_k q_k (a + b u)^k (1 + u)^(4 - k), coefficients in u.
    let mut out = [0.0; NS];
    for (k, &qk) in q.iter().enumerate() {
        let mut p = [0.0; NS];
        p[0] = qk;
        for (len, f) in (1..).zip(0..NS - 1) {
            let (c0, c1) = if f < k { (a, b) } else { (1.0, 1.0) };
            for j in (0..=len).rev() {
                let hi = if j > 0 { p[j - 1] * c1 } else { 0.0 };
                let lo = if j < len { p[j] * c0 } else { 0.0 };
                p[j] = lo + hi;
            }
        }
        for (o, v) in out.iter_mut().zip(p) {
            *o += v;
        }
    }
    out.iter().all(|&v| v > 0.0)
}

/// `q(x + t) = sum_k c_k t^k` has no negative coefficient and `c_0 > 0`: then `q > 0` on
/// `[x, inf)` (Descartes' rule of signs).
fn positive_beyond(q: &[f64; NS], x: f64) -> bool {
    let c = taylor_shift(q, x);
    c[0] > 0.0 && c.iter().all(|&v| v >= 0.0)
}

/// For a witness `q` with positive leading coefficient `q[top]`: an `s_0` with `q > 0` on
/// `(s_0, inf)`, certified, as the largest root of `q` (`None`: no such root was found,
/// `q` may have none).
///
/// The positive roots lie below Kioustelidis' bound `B = 2 max_{q_k < 0} |q_k / q_top|^(1 /
/// (top - k))`; halving `x` from `B` while `q`'s Taylor coefficients at `x / 2` stay positive
/// brings the search to a scale `x` within a factor 2 of the largest root, where the closed
/// form is well conditioned. (One solve on the whole `[0, B]` lost roots far below `B`: a
/// tiny move with moving ends has `q_4` tiny and `B` huge, issue 13.) The root is Newton's
/// from `x` where that certifies it ([`newton_root_below`]), else the closed form's.
pub(crate) fn asymptotic_root(q: &[f64; NS], top: usize) -> Option<f64> {
    let lc = *q.get(top)?;
    if !(lc > 0.0) {
        return None;
    }
    let mut l: f64 = 0.0;
    for (k, &qk) in q.iter().enumerate().take(top) {
        if qk < 0.0 {
            let r = -qk / lc;
            let r = crate::poly::small_root(r, top - k);
            l = l.max(r);
        }
    }
    if l == 0.0 {
        // No negative coefficient: q > 0 for every s > 0.
        return Some(0.0);
    }
    let mut x = 2.0 * l;
    if !(x.is_finite() && positive_beyond(q, x)) {
        return None;
    }
    for _ in 0..1100 {
        let half = 0.5 * x;
        if !(half > 0.0 && positive_beyond(q, half)) {
            break;
        }
        x = half;
    }
    // q > 0 on [x, inf): the largest root lies below x.
    if let Some(r) = newton_root_below(q, x) {
        return Some(r);
    }
    Some(nearest_root_at_scale(q, x, 0.0).unwrap_or(0.0))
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

    /// A tiny move with moving ends (verifier mission 26): `q_4` tiny, the largest root 0.78
    /// far below the root bound 3.5e4 (one solve there returned 0.066).
    #[test]
    fn asymptotic_root_far_below_its_bound() {
        let q = [
            -0.1797882621132016,
            0.27865190241556614,
            -28.938005309329526,
            36.80536666427759,
            9.37030212415829e-8,
        ];
        let r = asymptotic_root(&q, 4).unwrap();
        assert!(horner(&q, r).abs() < 1e-12, "{r}: {}", horner(&q, r));
        assert!(horner(&q, r * (1.0 + 1e-9)) > 0.0 && r > 0.7, "{r}");
    }

    /// A root at 1e-2 far below the current point 1e5 (the energy mission with goal
    /// y' = 1e6 m/s): found at its own scale, and the stretch above it is root-free.
    #[test]
    fn deep_roots_below_the_current_point_are_found() {
        // q(s) = (s - 0.01)(s + 3) (1 + 1e-12 s^2): positive above 0.01.
        let q = [-0.03, 2.99, 1.0 - 0.03e-12, 2.99e-12, 1e-12];
        let r = nearest_root(&q, 1.0e5, 1e-3).unwrap();
        assert!((r - 0.01).abs() < 1e-15, "{r}");
        assert!(no_root_between(&q, 0.011, 1e5) && !no_root_between(&q, 0.009, 1e5));
        assert!(nearest_root(&q, 1.0e5, 0.02).is_none_or(|r| r < 0.02));
    }

    /// Newton's root below `x` is certified or declined: where it is given, `q` vanishes there
    /// to rounding, it is not the lower of two separated roots, and `q > 0` on a grid of 64
    /// points above it; it is declined with a root above `x`, at a double root, and for NaN.
    #[test]
    fn newton_root_below_is_the_largest_root_or_none() {
        let mut r = crate::poly::test_util::Lcg(14);
        let (mut given, mut declined) = (0, 0);
        for case in 0..20_000 {
            // (s - a)(s - b)(s^2 + c s + d) scaled, roots a < b in (0, 1) or complex pairs.
            let (a, b) = (r.next(), r.next());
            let (lo, hi) = if a < b { (a, b) } else { (b, a) };
            let (c, d) = (r.next() * 2.0 - 1.0, r.next() + 0.3);
            let k = 10f64.powi(case % 7 - 3);
            let quad = [lo * hi, -(lo + hi), 1.0];
            let other = [d, c, 1.0];
            let mut q = [0.0; NS];
            for (i, &u) in quad.iter().enumerate() {
                for (j, &v) in other.iter().enumerate() {
                    q[i + j] += k * u * v;
                }
            }
            let x = hi + (1.0 - hi) * r.next() + 1e-3;
            if !(horner(&q, x) > 0.0) {
                continue;
            }
            match newton_root_below(&q, x) {
                Some(root) => {
                    given += 1;
                    // The largest real root of q is hi (c^2 <= 1 < 4 d: the other factor has
                    // none): q vanishes there to rounding, and it is not the lower root.
                    assert!(
                        horner(&q, root).abs() <= rounding(&q, root),
                        "{q:?}: {root}"
                    );
                    assert!(
                        hi - lo < 1e-6 || root > 0.5 * (lo + hi),
                        "{q:?}: {root} vs {hi}"
                    );
                    for g in 1..=64 {
                        let t = root + (x - root) * g as f64 / 64.0;
                        assert!(horner(&q, t) > 0.0, "{q:?}: q({t}) <= 0 above {root}");
                    }
                }
                None => declined += 1,
            }
        }
        assert!(
            given > 10_000 && declined > 0,
            "{given} given, {declined} declined"
        );
        // A root above x: q = (s - 0.2)(s - 0.5)(s - 0.6)(s - 0.9), positive at 0.55.
        let q = [0.054, -0.528, 1.69, -2.2, 1.0];
        assert!(horner(&q, 0.55) > 0.0 && newton_root_below(&q, 0.55).is_none());
        // A double root: (s - 0.5)^2 (s + 1)^2.
        let q = [0.25, -0.5, -0.75, 1.0, 1.0];
        assert!(newton_root_below(&q, 0.9).is_none());
        assert!(newton_root_below(&[f64::NAN, 1.0, 0.0, 0.0, 1.0], 0.9).is_none());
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

#[cfg(test)]
mod push_tests {
    use super::*;

    /// The worst slack `a s^2 - delta` of a thrust `delta` above hover, as an exact check
    /// would give it (counting the checks).
    struct NearHover {
        a: f64,
        delta: f64,
        checks: usize,
        kept: f64,
        last: f64,
    }

    impl Slack for NearHover {
        fn slack(&mut self, s: f64) -> Option<f64> {
            self.checks += 1;
            self.last = s;
            Some(self.a * s * s - self.delta)
        }
        fn keep(&mut self) {
            self.kept = self.last;
        }
    }

    const P: Push = Push {
        target: 2e-14,
        gain: 1e-9,
        max: 1.0,
        steps: 6,
    };

    fn near_hover(delta: f64) -> NearHover {
        NearHover {
            a: 1.0,
            delta,
            checks: 0,
            kept: f64::NAN,
            last: f64::NAN,
        }
    }

    /// From a walk's answer `TIGHTEN` inside the bound, the push ends with the bound kept by
    /// `target / 2` to `5 target / 4`, and what it kept is what it returns; from the horizon,
    /// the climb does the same across many doublings.
    #[test]
    fn the_push_and_the_climb_end_at_the_final_margin() {
        for delta in [1e-4, 1e-7, 1e-10, 1e-11] {
            let mut c = near_hover(delta);
            // The walk's answer: slack `-TIGHTEN`.
            let s = ((delta - TIGHTEN) / c.a).sqrt();
            let v = c.slack(s).unwrap();
            let rate = 2.0 * c.a * s;
            let s1 = push(&mut c, s, v, rate, &P);
            let v1 = c.a * s1 * s1 - delta;
            assert!(
                (-1.25 * P.target..=-0.5 * P.target).contains(&v1),
                "{delta:e}: {v1:e}"
            );
            assert_eq!(c.kept, s1);
            assert!(c.checks <= 1 + P.steps);
        }
        // Within the walk's tightening of hover.
        for delta in [1e-4, 1e-7, 1e-10, 1e-12, 1e-13] {
            let mut c = near_hover(delta);
            let s_min = 1e-6 * (delta / c.a).sqrt();
            let v = c.slack(s_min).unwrap();
            let s2 = climb(&mut c, s_min, v, &P);
            let v2 = c.a * s2 * s2 - delta;
            assert!(
                (-1.25 * P.target..=-0.5 * P.target).contains(&v2),
                "{delta:e}: {v2:e}"
            );
            assert_eq!(c.kept, s2);
        }
        // Nothing to gain: the answer stays, unchecked.
        let mut c = near_hover(1e-2);
        let s = ((1e-2 - 1e-18) / c.a).sqrt();
        assert_eq!(push(&mut c, s, -1e-18, 2.0 * s, &P), s);
        assert_eq!(c.checks, 0);
    }
}

#[cfg(test)]
mod walk_tests {
    use super::*;

    /// A family infeasible wherever `s > s_star`, with one witness whose polynomial certifies
    /// a stretch of `frac` of the distance to `s_star` per step.
    struct Toy {
        s_star: f64,
        frac: f64,
    }

    impl Constraints for Toy {
        type Witness = ();
        type At = ();
        fn at(&self, _s: f64) {}
        fn refine(&self, _at: &mut (), _w: &()) -> Option<()> {
            None
        }
        fn step(&self, _at: &mut (), _w: &(), s: f64, _end: f64, _reach: f64) -> Step {
            Step::To(s - self.frac * (s - self.s_star))
        }
        fn check(&self, _at: &mut (), s: f64, out: &mut Carry<()>) -> bool {
            if s <= self.s_star {
                return true;
            }
            out.push(());
            false
        }
        fn start(&self) -> Start<()> {
            Start::At(1.0, Carry::empty(()))
        }
    }

    /// Two witnesses: 0 steps the walk to `s_star`, 1 only a little, and answers
    /// [`Step::Short`] once 0 has taken the walk past its step.
    struct ShortToy {
        s_star: f64,
        /// How often witness 1 was refined.
        refined: core::cell::Cell<usize>,
    }

    impl Constraints for ShortToy {
        type Witness = u8;
        type At = f64;
        fn at(&self, s: f64) -> f64 {
            s
        }
        fn refine(&self, at: &mut f64, w: &u8) -> Option<u8> {
            if *w == 1 {
                self.refined.set(self.refined.get() + 1);
            }
            (*at > self.s_star).then_some(*w)
        }
        fn step(&self, _at: &mut f64, w: &u8, s: f64, _end: f64, reach: f64) -> Step {
            match (*w, reach < s) {
                (0, _) => Step::To(self.s_star),
                (_, true) => Step::Short,
                (_, false) => Step::To(s * (1.0 - 1e-3)),
            }
        }
        fn check(&self, _at: &mut f64, s: f64, out: &mut Carry<u8>) -> bool {
            if s <= self.s_star {
                return true;
            }
            out.push(0);
            out.push(1);
            false
        }
        fn start(&self) -> Start<u8> {
            let mut c = Carry::empty(0);
            c.push(0);
            c.push(1);
            Start::At(1.0, c)
        }
    }

    /// Infeasible above `s_star`. Its probe offers a witness (`true`) wherever `s > s_star`,
    /// halving `s` down to `s_star` (or certifying nothing: `stays`); the exact check's
    /// witness (`false`) steps to `s_star`.
    struct ProbeToy {
        s_star: f64,
        stays: bool,
        checks: core::cell::Cell<usize>,
    }

    impl Constraints for ProbeToy {
        type Witness = bool;
        type At = f64;
        fn at(&self, s: f64) -> f64 {
            s
        }
        fn refine(&self, at: &mut f64, w: &bool) -> Option<bool> {
            (*at > self.s_star).then_some(*w)
        }
        fn step(&self, _at: &mut f64, w: &bool, s: f64, _end: f64, _reach: f64) -> Step {
            match (*w, self.stays) {
                (true, true) => Step::Stay,
                (true, false) => Step::To(self.s_star.max(0.5 * s)),
                (false, _) => Step::To(self.s_star),
            }
        }
        fn probe(&self, _at: &mut f64, s: f64, out: &mut Carry<bool>) -> bool {
            if s > self.s_star {
                out.push(true);
            }
            s > self.s_star
        }
        fn check(&self, _at: &mut f64, s: f64, out: &mut Carry<bool>) -> bool {
            self.checks.set(self.checks.get() + 1);
            if s <= self.s_star {
                return true;
            }
            out.push(false);
            false
        }
        fn start(&self) -> Start<bool> {
            Start::At(1.0, Carry::empty(false))
        }
    }

    /// Probes that certify steps spare the exact check until the answer; probes that certify
    /// nothing leave the step to the exact check (no uncertified stall step).
    #[test]
    fn probes_refute_as_carried_witnesses_and_the_exact_check_decides_the_rest() {
        for (stays, checks) in [(false, 1), (true, 2)] {
            let toy = ProbeToy {
                s_star: 0.25,
                stays,
                checks: core::cell::Cell::new(0),
            };
            let found = largest(&toy, 0.01, &mut 0.0);
            assert!(
                matches!(found, Largest::Found(s) if s == 0.25),
                "stays {stays}"
            );
            assert_eq!(toy.checks.get(), checks, "stays {stays}");
        }
    }

    /// A witness answering `Short` is carried (refined again at the next `s`) and does not
    /// hold the walk back.
    #[test]
    fn a_short_witness_is_carried_and_the_walk_takes_the_longer_step() {
        let toy = ShortToy {
            s_star: 0.25,
            refined: core::cell::Cell::new(0),
        };
        let found = largest(&toy, 0.01, &mut 0.0);
        assert!(matches!(found, Largest::Found(s) if s == 0.25));
        // At s = 1 (Short, carried) and at s = 0.25 (no longer failing).
        assert_eq!(toy.refined.get(), 2);
    }

    #[test]
    fn the_walk_finds_the_largest_feasible_s_and_reports_its_budget() {
        // Full steps: one step to s_star.
        let found = largest(
            &Toy {
                s_star: 0.25,
                frac: 1.0,
            },
            0.01,
            &mut (),
        );
        assert!(matches!(found, Largest::Found(s) if s == 0.25));
        // Steps of 1% of the distance do not arrive within the budget.
        let slow = largest(
            &Toy {
                s_star: 0.25,
                frac: 0.01,
            },
            0.01,
            &mut (),
        );
        assert!(matches!(slow, Largest::Budget(s) if s > 0.25));
        // The horizon's end above s_star: certified infeasible.
        let none = largest(
            &Toy {
                s_star: 0.25,
                frac: 1.0,
            },
            0.5,
            &mut (),
        );
        assert!(matches!(none, Largest::Infeasible));
    }
}
