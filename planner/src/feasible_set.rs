//! The feasible set of `s = 1/t_f` under every constraint of (32)/(47) (hover model): the
//! thrusts and, when bounded, pitch and roll, as one family for the certified search
//! ([`crate::search`]), and the minimal-time plan.
//!
//! Every constraint has the form `g(tau, s) = sum_{j,p} a[j][p] tau^j s^p <= 0` with `p <= 4`
//! (thrusts: `T_i - (1 - delta_i - rho)` and `rho - T_i`; angles: `s^2 theta* - theta_bar s^2`
//! and the mirrors, see `angles`). At a given `s` the exact extrema over `tau` tell whether `s`
//! is feasible; when it is not, each violated constraint has a witness `tau*` (where its
//! extremum is) and the quartic `q(s') = g(tau*, s')` is positive at `s`, so every `s'` between
//! `s` and the nearest root of `q` (in the direction searched) is infeasible as well.
//!
//! * [`largest_feasible`]: the minimal time, from the asymptotic start;
//! * [`search_down`] / [`search_up`]: the largest / smallest feasible `s` in `[lo, hi]` (the
//!   energy objectives' pieces).

use crate::angles;
use crate::build;
use crate::error::{Constraint, PlanError, Side};
use crate::features::ANGLES;
use crate::kernel::{fill, AngleCoeffs, Coeffs, DegreePair, ThrustCoeffs, NS};
use crate::plan::{Binding, Plan};
use crate::poly::extrema::Extremum;
use crate::poly::lanes::{four, l, L, SIMD};
use crate::poly::{eval2, value};
use crate::search::{
    self, asymptotic_root, horner, nearest_root, Carry, Constraints, Largest, Slack, Start, Step,
    Walk, MAX_W, REFUTE, TIGHTEN,
};
use crate::thrust_bounds::{self, Prepared};
use crate::Mission;

/// A mission's prepared constraints: thrusts, and pitch and roll.
pub(crate) struct Feasible<K: DegreePair> {
    /// Thrust constraints (29)/(47).
    pub p: Prepared<K>,
    /// Pitch and roll (30).
    pub a: AngleCoeffs<K>,
    /// `[pitch_max, roll_max]`, `+inf` when unbounded.
    pub amax: [f64; 2],
}

impl<K: DegreePair> Feasible<K> {
    /// Whether pitch (`k = 0`) or roll (`k = 1`) is bounded; never without the feature
    /// `angles` (a constant then: the angle code is left out of the image).
    fn bounded(&self, k: usize) -> bool {
        ANGLES && self.amax[k & 1].is_finite()
    }

    fn angles_bounded(&self) -> bool {
        self.bounded(0) || self.bounded(1)
    }
}

pub(crate) fn prepare<K: DegreePair>(m: &Mission) -> Feasible<K> {
    let amax = angles::bounds(m);
    // The angle coefficients only when an angle is bounded (they are not used otherwise).
    let a = if ANGLES && (amax[0].is_finite() || amax[1].is_finite()) {
        angles::prepare::<K>(m)
    } else {
        [K::AngleS::ZERO; 2]
    };
    Feasible {
        p: thrust_bounds::prepare::<K>(m),
        a,
        amax,
    }
}

const NONE: Extremum = Extremum {
    min: 0.0,
    at_min: 0.0,
    max: 0.0,
    at_max: 0.0,
};

/// The exact extrema at one `s`: thrusts, and the angles that are bounded; and the
/// constraint closest to binding.
pub(crate) struct Eval {
    pub thrust: [Extremum; 4],
    pub angle: [Extremum; 2],
    /// The most violated constraint, or the one with the smallest slack.
    pub worst: Worst,
}

pub(crate) fn eval<K: DegreePair>(f: &Feasible<K>, s: f64) -> Eval {
    let family = Family::<K>::of(f);
    let mut at = family.at(s);
    family.evaluate(&mut at)
}

/// The constraint with the largest violation (or smallest slack), its violation, abscissa
/// `tau`, value and bound.
pub(crate) struct Worst {
    pub constraint: Constraint,
    pub violation: f64,
    pub tau: f64,
    pub value: f64,
    pub bound: f64,
}

fn worst<K: DegreePair>(f: &Feasible<K>, thrust: &[Extremum; 4], angle: &[Extremum; 2]) -> Worst {
    let (constraint, violation, tau) = thrust_bounds::worst(f.p.lower, &f.p.upper, thrust);
    let (value, bound) = match constraint {
        Constraint::Thrust { rotor, side } => {
            let r = usize::from(rotor & 3);
            let x = &thrust[r];
            match side {
                Side::Lower => (x.min, f.p.lower),
                Side::Upper => (x.max, f.p.upper[r]),
            }
        }
        _ => (0.0, 0.0),
    };
    let mut w = Worst {
        constraint,
        violation,
        tau,
        value,
        bound,
    };
    for (k, x) in angle.iter().enumerate() {
        let b = f.amax[k];
        if !f.bounded(k) {
            continue;
        }
        let mk = |side| {
            if k == 0 {
                Constraint::Pitch { side }
            } else {
                Constraint::Roll { side }
            }
        };
        if x.max - b > w.violation {
            w = Worst {
                constraint: mk(Side::Upper),
                violation: x.max - b,
                tau: x.at_max,
                value: x.max,
                bound: b,
            };
        }
        if -b - x.min > w.violation {
            w = Worst {
                constraint: mk(Side::Lower),
                violation: -b - x.min,
                tau: x.at_min,
                value: x.min,
                bound: -b,
            };
        }
    }
    w
}

/// `sign * (T_i(tau, s) - bound)` in powers of `s`, and the magnitudes its coefficients were
/// summed from (see [`search::witness_step`]).
#[inline(always)]
fn thrust_witness<K: DegreePair>(
    c: &ThrustCoeffs<K>,
    i: usize,
    tau: f64,
    bound: f64,
    sign: f64,
) -> ([f64; NS], [f64; NS]) {
    let (mut q, mut mag) = in_s(&c[i & 3], tau, sign);
    q[0] -= sign * bound;
    mag[0] += libm::fabs(bound);
    (q, mag)
}

/// `sign * s^2 theta*(tau, s) - bound s^2` in powers of `s` (angle `k`: 0 pitch, 1 roll), and
/// its coefficients' magnitudes.
#[inline(always)]
fn angle_witness<K: DegreePair>(
    a: &AngleCoeffs<K>,
    k: usize,
    tau: f64,
    bound: f64,
    sign: f64,
) -> ([f64; NS], [f64; NS]) {
    let (mut q, mut mag) = in_s(&a[k & 1], tau, sign);
    q[2] -= bound;
    mag[2] += libm::fabs(bound);
    (q, mag)
}

/// `sign * sum_j c[j][p] tau^j` for every power `p` of `s`, and `sum_j |c[j][p]| tau^j`.
#[cfg_attr(not(soft_f64), inline(always))]
#[cfg_attr(soft_f64, inline(never))]
fn in_s<C: Coeffs<[f64; NS]>>(c: &C, tau: f64, sign: f64) -> ([f64; NS], [f64; NS]) {
    // Row by row (Horner in `tau`), every power of `s` at once: the same operations per `p`.
    let mut acc = [0.0; NS];
    let mut abs = [0.0; NS];
    let t = libm::fabs(tau);
    for row in c.as_ref().iter().rev() {
        for p in 0..NS {
            acc[p] = acc[p] * tau + row[p];
            abs[p] = abs[p] * t + libm::fabs(row[p]);
        }
    }
    (acc.map(|v| sign * v), abs)
}

/// A constraint found violated at a known `tau`, carried to the next step of a search:
/// `idx` 0..4 is a rotor's thrust, 4 and 5 are pitch and roll; `upper` the side.
#[derive(Clone, Copy)]
pub(crate) struct Witness {
    idx: u8,
    upper: bool,
    tau: f64,
}

const NO_WITNESS: Witness = Witness {
    idx: 0,
    upper: true,
    tau: 0.0,
};

impl<K: DegreePair> Feasible<K> {
    /// `(sign, B)`: the witness fails against the tightened bound where `sign * v > B`.
    fn tight(&self, w: &Witness) -> (f64, f64) {
        match (w.idx as usize, w.upper) {
            (i @ 0..=3, true) => (1.0, self.p.upper[i] - TIGHTEN),
            (0..=3, false) => (-1.0, -(self.p.lower + TIGHTEN)),
            (k, true) => (1.0, self.amax[(k - 4) & 1] - TIGHTEN),
            (k, false) => (-1.0, self.amax[(k - 4) & 1] - TIGHTEN),
        }
    }

    /// The witness quartic in `s`, positive where the tightened bound fails at `w.tau`, and
    /// the magnitudes its coefficients were summed from.
    #[inline(always)]
    fn quartic(&self, w: &Witness) -> ([f64; NS], [f64; NS]) {
        let (sign, b) = self.tight(w);
        let idx = w.idx as usize;
        if idx < 4 || !ANGLES {
            thrust_witness::<K>(&self.p.c, idx, w.tau, sign * b, sign)
        } else {
            angle_witness::<K>(&self.a, idx - 4, w.tau, b, sign)
        }
    }
}

/// Move `tau` towards a local maximum (`upper`) or minimum of `c` on [0, 1] by two guarded
/// Newton steps on the derivative; returns the point and the value there.
fn refine<C: Coeffs<f64>>(c: &C, tau: f64, upper: bool) -> (f64, f64) {
    let sign = if upper { 1.0 } else { -1.0 };
    let (mut x, (mut v, mut d, mut dd)) = (tau, eval2(c, tau));
    for _ in 0..2 {
        if sign * dd < 0.0 {
            let y = (x - d / dd).clamp(0.0, 1.0);
            let e = eval2(c, y);
            if sign * e.0 > sign * v {
                x = y;
                (v, d, dd) = e;
            }
        }
    }
    (x, v)
}

/// `((tau, max), (tau, min))` of `c` on [0, 1], from a 9-point grid refined by Newton.
fn grid_extremes<C: Coeffs<f64>>(c: &C) -> ((f64, f64), (f64, f64)) {
    let (mut hi, mut lo) = ((0.0, f64::NEG_INFINITY), (0.0, f64::INFINITY));
    for k in 0..=8 {
        let x = k as f64 / 8.0;
        let v = value(c, x);
        if v > hi.1 {
            hi = (x, v);
        }
        if v < lo.1 {
            lo = (x, v);
        }
    }
    (refine(c, hi.0, true), refine(c, lo.0, false))
}

/// [`eval2`] of four polynomials (one per lane, `c[j]` the coefficients of `tau^j`) at `x`.
#[inline(always)]
fn eval2_4<C: Coeffs<L>>(c: &C, x: L) -> (L, L, L) {
    // (`h = p'' / 2`, doubled at the end, as `eval2`.)
    let (mut p, mut d, mut h) = ([0.0; 4], [0.0; 4], [0.0; 4]);
    let mut j = C::LEN;
    while j > 0 {
        j -= 1;
        let cj = c.as_ref().get(j).copied().unwrap_or([0.0; 4]);
        h = l(|k| h[k] * x[k] + d[k]);
        d = l(|k| d[k] * x[k] + p[k]);
        p = l(|k| p[k] * x[k] + cj[k]);
    }
    (p, d, l(|k| 2.0 * h[k]))
}

/// [`refine`] of four polynomials in lanes (bit-for-bit the scalar one per lane).
#[inline(always)]
fn refine4<C: Coeffs<L>>(c: &C, tau: L, upper: bool) -> (L, L) {
    let sign = if upper { 1.0 } else { -1.0 };
    let (mut x, (mut v, mut d, mut dd)) = (tau, eval2_4(c, tau));
    for _ in 0..2 {
        let y = l(|k| (x[k] - d[k] / dd[k]).clamp(0.0, 1.0));
        let e = eval2_4(c, y);
        let take = |k: usize| sign * dd[k] < 0.0 && sign * e.0[k] > sign * v[k];
        let t = four(take);
        x = l(|k| if t[k] { y[k] } else { x[k] });
        v = l(|k| if t[k] { e.0[k] } else { v[k] });
        d = l(|k| if t[k] { e.1[k] } else { d[k] });
        dd = l(|k| if t[k] { e.2[k] } else { dd[k] });
    }
    (x, v)
}

/// [`grid_extremes`] of four polynomials in lanes: `((tau, max), (tau, min))` per lane.
fn grid_extremes4<C: Coeffs<L>>(c: &C) -> ((L, L), (L, L)) {
    let (mut hi, mut lo) = (
        ([0.0; 4], [f64::NEG_INFINITY; 4]),
        ([0.0; 4], [f64::INFINITY; 4]),
    );
    for k in 0..=8 {
        let x = k as f64 / 8.0;
        // The value part of `eval2` (the same operations).
        let mut v = [0.0; 4];
        for cj in c.as_ref().iter().rev() {
            v = l(|i| v[i] * x + cj[i]);
        }
        let up = four(|i| v[i] > hi.1[i]);
        hi = (
            l(|i| if up[i] { x } else { hi.0[i] }),
            l(|i| if up[i] { v[i] } else { hi.1[i] }),
        );
        let down = four(|i| v[i] < lo.1[i]);
        lo = (
            l(|i| if down[i] { x } else { lo.0[i] }),
            l(|i| if down[i] { v[i] } else { lo.1[i] }),
        );
    }
    (refine4(c, hi.0, true), refine4(c, lo.0, false))
}

/// The highest power of `s` in rotor `i`'s thrust (0: none), and the four rotors' extremes
/// over `tau` of the coefficient polynomial of that power, `((tau, max), (tau, min))` in lanes
/// (closed form for a cubic, else a 9-point grid refined by Newton).
fn thrust_tops<K: DegreePair>(c: &ThrustCoeffs<K>) -> ([usize; 4], (L, L), (L, L)) {
    // Iterators, not indices: no bounds check is left to the inliner (opt-level "s" on the
    // firmware keeps `array::from_fn`'s closures, and with them a panic path).
    let mut tops = [0usize; 4];
    let mut tp = [K::Thrust::ZERO; 4];
    for ((top, t), ci) in tops.iter_mut().zip(tp.iter_mut()).zip(c) {
        for pw in 1..NS {
            if ci.as_ref().iter().any(|row| row[pw] != 0.0) {
                *top = pw;
            }
        }
        for (x, row) in t.as_mut().iter_mut().zip(ci.as_ref()) {
            *x = row.get(*top).copied().unwrap_or(0.0);
        }
    }
    if K::Thrust::LEN <= 4 {
        // Cubics: their closed-form extrema are cheaper than a grid.
        let e = K::thrust_extrema4(&tp);
        let hi = (l(|i| e[i].at_max), l(|i| e[i].max));
        let lo = (l(|i| e[i].at_min), l(|i| e[i].min));
        (tops, hi, lo)
    } else if !SIMD {
        // No f64 vectors (Cortex-M): the scalar grid per rotor, bit for bit the lanes' answers
        // in a fifth of their flash.
        let (mut hi, mut lo) = (([0.0; 4], [0.0; 4]), ([0.0; 4], [0.0; 4]));
        for (i, t) in tp.iter().enumerate() {
            let ((ah, vh), (al, vl)) = grid_extremes(t);
            let i = i & 3;
            (hi.0[i], hi.1[i], lo.0[i], lo.1[i]) = (ah, vh, al, vl);
        }
        (tops, hi, lo)
    } else {
        let mut cols = K::ThrustLanes::ZERO;
        for (i, t) in tp.iter().enumerate() {
            for (col, &v) in cols.as_mut().iter_mut().zip(t.as_ref()) {
                col[i & 3] = v;
            }
        }
        let (hi, lo) = grid_extremes4(&cols);
        (tops, hi, lo)
    }
}

/// The constraints of (32)/(47) as a family for the certified search ([`crate::search`]).
pub(crate) struct Family<'a, K: DegreePair> {
    f: &'a Feasible<K>,
}

impl<'a, K: DegreePair> Family<'a, K> {
    pub(crate) fn of(f: &'a Feasible<K>) -> Self {
        Family { f }
    }
}

/// The thrusts and angles in `tau` at one `s` (computed when first needed), and the exact
/// extrema once checked.
pub(crate) struct At<K: DegreePair> {
    s: f64,
    /// Rotor `i`'s thrust in `tau` at `s` where bit `i` of `have` is set.
    t: [K::Thrust; 4],
    have: u8,
    a: Option<[K::Angle; 2]>,
    /// The exact extrema, after [`Constraints::check`].
    pub eval: Option<Eval>,
}

impl<K: DegreePair> At<K> {
    /// Nothing evaluated yet.
    pub(crate) fn new() -> Self {
        At {
            s: 0.0,
            t: [K::Thrust::ZERO; 4],
            have: 0,
            a: None,
            eval: None,
        }
    }

    /// The exact extrema at the walk's answer (computed there if the walk did not).
    pub(crate) fn take_eval(&mut self, f: &Feasible<K>) -> Eval {
        match self.eval.take() {
            Some(e) => e,
            None => eval(f, self.s),
        }
    }
}

impl<K: DegreePair> Family<'_, K> {
    /// Rotor `i`'s thrust at `at.s` (a walk's refinement needs only the witness's rotor).
    fn thrust<'b>(&self, at: &'b mut At<K>, i: usize) -> &'b K::Thrust {
        let i = i & 3;
        if at.have & (1 << i) == 0 {
            at.t[i] = K::thrust_at_rotor(&self.f.p.c[i], i, at.s);
            at.have |= 1 << i;
        }
        &at.t[i]
    }
    /// The four rotors' thrusts at `at.s`.
    fn thrusts<'b>(&self, at: &'b mut At<K>) -> &'b [K::Thrust; 4] {
        if at.have == 0 {
            at.t = K::thrust_at(&self.f.p.c, at.s);
            at.have = 15;
        } else {
            for i in 0..4 {
                self.thrust(at, i);
            }
        }
        &at.t
    }
    fn angles<'b>(&self, at: &'b mut At<K>) -> &'b [K::Angle; 2] {
        at.a.get_or_insert_with(|| K::angle_at(&self.f.a, at.s))
    }

    /// The exact extrema of every constraint at `at.s`. (Out of line with software `f64`:
    /// one copy for the walk's check and the push, in the flash of a Cortex-M4F.)
    #[cfg_attr(not(soft_f64), inline)]
    #[cfg_attr(soft_f64, inline(never))]
    fn evaluate(&self, at: &mut At<K>) -> Eval {
        let t = self.thrusts(at);
        let thrust = K::thrust_extrema4(t);
        let f = self.f;
        let angle = if f.angles_bounded() {
            let a = self.angles(at);
            let e = |k: usize| {
                if f.bounded(k) {
                    K::angle_extrema(&a[k])
                } else {
                    NONE
                }
            };
            [e(0), e(1)]
        } else {
            [NONE; 2]
        };
        let worst = worst(f, &thrust, &angle);
        Eval {
            thrust,
            angle,
            worst,
        }
    }
}

impl<K: DegreePair> Constraints for Family<'_, K> {
    type Witness = Witness;
    type At = At<K>;

    #[inline]
    fn at(&self, s: f64) -> At<K> {
        At {
            s,
            t: [K::Thrust::ZERO; 4],
            have: 0,
            a: None,
            eval: None,
        }
    }

    /// Only `s` and the options' tags are written (not a whole `At` of ~600 bytes).
    #[inline]
    fn at_in(&self, at: &mut At<K>, s: f64) {
        at.s = s;
        at.have = 0;
        at.a = None;
        at.eval = None;
    }

    #[inline]
    fn refine(&self, at: &mut At<K>, w: &Witness) -> Option<Witness> {
        let idx = w.idx as usize;
        let (tau, v) = if idx < 4 || !ANGLES {
            refine(self.thrust(at, idx), w.tau, w.upper)
        } else {
            refine(&self.angles(at)[(idx - 4) & 1], w.tau, w.upper)
        };
        let w = Witness { tau, ..*w };
        let (sign, b) = self.f.tight(&w);
        (sign * v - b > REFUTE).then_some(w)
    }

    /// (`reach` unused: a quartic's root costs little more than the test that would skip it,
    /// measured on Table I.)
    fn step(&self, _at: &mut At<K>, w: &Witness, s: f64, end: f64, _reach: f64) -> Step {
        let (q, mag) = self.f.quartic(w);
        search::witness_step(&q, &mag, s, end)
    }

    #[inline]
    fn check(&self, at: &mut At<K>, _s: f64, out: &mut Carry<Witness>) -> bool {
        let f = self.f;
        let e = self.evaluate(at);
        let feasible = e.worst.violation <= 0.0;
        if !feasible {
            // Witnesses of the constraints violated against the true bounds, aimed at the
            // tightened ones: each quartic is then clearly positive at `s`.
            let mut add = |idx: usize, upper: bool, tau: f64, violated: bool| {
                if violated {
                    let idx = idx as u8;
                    out.push(Witness { idx, upper, tau });
                }
            };
            for (i, x) in e.thrust.iter().enumerate() {
                add(i, true, x.at_max, x.max > f.p.upper[i]);
                add(i, false, x.at_min, x.min < f.p.lower);
            }
            for k in 0..2 {
                let (b, x) = (f.amax[k], &e.angle[k]);
                if f.bounded(k) {
                    add(4 + k, true, x.at_max, x.max > b);
                    add(4 + k, false, x.at_min, x.min < -b);
                }
            }
        }
        at.eval = Some(e);
        feasible
    }

    /// The start from `s = infinity` under every constraint: for each constraint, the
    /// coefficient polynomial of its highest power of `s` (above the bound's own power: 0 for
    /// a thrust, 2 for an angle, see `angles`) is positive (negative) somewhere unless it
    /// vanishes; at such a `tau_a` (its extreme value: closed form for a cubic, else on a
    /// 9-point grid refined by Newton) the upper (lower) bound fails for every `s` beyond the
    /// largest root of the witness quartic. Any one witness certifies `(root, inf)`; the one
    /// taken has the smallest root as estimated from its two dominant terms, and only its
    /// quartic is solved. The others that still fail at the start are carried into the walk.
    fn start(&self) -> Start<Witness> {
        let f = self.f;
        // (witness, quartic, estimate, top)
        let mut cands = [(NO_WITNESS, [0.0; NS], 0.0, 0usize); MAX_W];
        let mut n = 0;
        let mut moving = false;
        let (tops, thi, tlo) = thrust_tops::<K>(&f.p.c);
        for idx in 0..6 {
            let angle = idx >= 4;
            if angle && !f.bounded(idx - 4) {
                continue;
            }
            // `get`: j runs to the angle's or the thrust's length by the kind of constraint (no panic path).
            let coef = |j: usize, p: usize| {
                let row = if angle {
                    f.a[(idx - 4) & 1].as_ref().get(j)
                } else {
                    f.p.c[idx & 3].as_ref().get(j)
                };
                row.and_then(|r| r.get(p)).copied().unwrap_or(0.0)
            };
            let nj = if angle { K::Angle::LEN } else { K::Thrust::LEN };
            let base = if angle { 2 } else { 0 };
            let mut top = 0;
            if angle {
                for pw in 1..NS {
                    if (0..nj).any(|j| coef(j, pw) != 0.0) {
                        top = pw;
                    }
                }
            } else {
                top = tops[idx & 3];
            }
            if !angle && top > 0 {
                moving = true;
            }
            if top <= base {
                continue;
            }
            let (hi, lo) = if angle {
                grid_extremes(&fill::<K::Angle>(|j| coef(j, top)))
            } else {
                let i = idx & 3;
                ((thi.0[i], thi.1[i]), (tlo.0[i], tlo.1[i]))
            };
            let upper_finite = angle || f.p.upper[idx].is_finite();
            for (ok, upper, (tau, val)) in [
                (hi.1 > 0.0 && upper_finite, true, hi),
                (lo.1 < 0.0, false, lo),
            ] {
                if !ok {
                    continue;
                }
                let w = Witness {
                    idx: idx as u8,
                    upper,
                    tau,
                };
                let (q, _) = f.quartic(&w);
                let est = root_estimate(&q, base, top, val);
                if let Some(c) = cands.get_mut(n) {
                    *c = (w, q, est, top);
                    n += 1;
                }
            }
        }
        if !moving || n == 0 {
            // No thrust depends on `s`, or every highest-power polynomial vanished on the
            // grid: treated as no motion.
            return Start::NoMotion;
        }
        start_from(&cands, n)
    }
}

/// The smallest root of the witness `q` (coefficient `val` of its power `top` above `base`) as
/// estimated from its two dominant terms, `q(s) ~ q[base] s^base + |val| s^top`; 0 if
/// `q[base] > 0`. (Not generic over the degree pair: one copy in flash.)
fn root_estimate(q: &[f64; NS], base: usize, top: usize, val: f64) -> f64 {
    let lead = libm::fabs(val);
    let qb = q.get(base).copied().unwrap_or(0.0);
    if qb < 0.0 {
        crate::poly::small_root(-qb / lead, top - base)
    } else {
        0.0
    }
}

/// The start from the candidate witnesses `cands[..n]` (witness, quartic, root estimate, top
/// power): the one with the smallest estimate certifies `(root, inf)`; the others that still
/// fail there are carried. (Not generic over the degree pair: one copy in flash.)
fn start_from(cands: &[(Witness, [f64; NS], f64, usize); MAX_W], n: usize) -> Start<Witness> {
    let mut best = 0;
    for k in 1..n.min(MAX_W) {
        if cands[k].2 < cands[best].2 {
            best = k;
        }
    }
    let (_, q, _, top) = cands[best];
    let s0 = match asymptotic_root(&q, top) {
        Some(s0) => s0,
        None => {
            // Cauchy's bound on the roots (the leading coefficient was not positive or
            // the certificate failed to rounding): the largest root below it.
            let lc = libm::fabs(q.get(top).copied().unwrap_or(f64::NAN));
            let mut b: f64 = 0.0;
            for &qp in q.iter().take(top) {
                b = b.max(libm::fabs(qp / lc));
            }
            match nearest_root(&q, 1.0 + b, 0.0) {
                Some(s0) => s0,
                None => return Start::Infeasible,
            }
        }
    };
    let mut carry = Carry::empty(NO_WITNESS);
    for (k, c) in cands.iter().enumerate().take(n) {
        if k == best || horner(&c.1, s0) > 0.0 {
            carry.push(c.0);
        }
    }
    Start::At(s0, carry)
}

/// The largest feasible `s` in `[lo, hi]`, walking down from `hi` (`at`: the extrema there).
pub(crate) fn search_down<K: DegreePair>(
    f: &Feasible<K>,
    hi: f64,
    lo: f64,
    at: &mut At<K>,
) -> Walk {
    let family = Family::<K>::of(f);
    search::walk(&family, hi, lo, Carry::empty(NO_WITNESS), at)
}

/// The smallest feasible `s` in `[lo, hi]`, walking up from `lo` (`at`: the extrema there).
pub(crate) fn search_up<K: DegreePair>(f: &Feasible<K>, lo: f64, hi: f64, at: &mut At<K>) -> Walk {
    let family = Family::<K>::of(f);
    search::walk(&family, lo, hi, Carry::empty(NO_WITNESS), at)
}

/// The largest feasible `s` (the minimal time) under every constraint, and the exact
/// extrema there.
#[inline]
pub(crate) fn largest_feasible<K: DegreePair>(
    m: &Mission,
    f: &Feasible<K>,
) -> Result<(f64, Eval), PlanError> {
    let mut at = At::new();
    let s = largest_feasible_in::<K>(m, f, &mut at)?;
    Ok((s, at.take_eval(f)))
}

/// [`largest_feasible`] into `at` (at the answer, with its exact extrema), the walk's answer
/// pushed past its margin ([`push`]). Where the walk certifies every `s` down to the
/// horizon's infeasible against its tightened bounds, the horizon may still keep the true
/// ones (a mission within [`TIGHTEN`] of hover): the push starts there.
#[inline]
fn largest_feasible_in<K: DegreePair>(
    m: &Mission,
    f: &Feasible<K>,
    at: &mut At<K>,
) -> Result<f64, PlanError> {
    let family = Family::<K>::of(f);
    let s_min = 1.0 / m.horizon;
    let (s, horizon) = match search::largest(&family, s_min, at) {
        Largest::Found(s) => (s, false),
        Largest::NoMotion => return Err(PlanError::NoMotion),
        Largest::Infeasible => (s_min, true),
        Largest::Budget(s) => return Err(PlanError::NotConverged { tf: 1.0 / s }),
    };
    if at.s != s {
        family.at_in(at, s);
    }
    if at.eval.is_none() {
        at.eval = Some(family.evaluate(at));
    }
    // (Always evaluated just above; read in place, not moved out and back: two copies of
    // an `Eval` on every plan.)
    let (constraint, violation) = match &at.eval {
        Some(e) => (e.worst.constraint, e.worst.violation),
        None => (
            Constraint::Thrust {
                rotor: 0,
                side: Side::Upper,
            },
            f64::NAN,
        ),
    };
    push(f, s, at, horizon).ok_or(PlanError::NoFeasibleTime {
        horizon: m.horizon,
        constraint,
        violation,
    })
}

/// The push's margin over the rounding scale of the binding constraint's value (the sum of
/// its terms' magnitudes): above the rounding of the extrema, and of the plan's coefficients
/// that a verifier rebuilds the constraint from.
const PUSH_ROUNDING: f64 = 256.0 * f64::EPSILON;
/// The push past the walk's margin: towards the binding bound kept by `2e-14`, or by
/// [`PUSH_ROUNDING`] of the binding constraint's rounding scale where that is more, by up to
/// 6 exact checks, as far as twice the walk's `s`.
const PUSH: search::Push = search::Push {
    target: 2e-14,
    gain: 1e-9,
    max: 1.0,
    steps: 6,
};

/// Past the walk's margin ([`search::push`]): the walk stops where its witnesses meet the
/// bounds tightened by [`TIGHTEN`], `TIGHTEN` over the binding constraint's slope from the
/// true bound in `s`: close to hover (slope `2 delta` for `delta` of headroom) or late in a
/// long move, a large part of `t_f`. `at` holds the exact check at `s` on entry, and at the
/// returned `s` on return. From the horizon (`horizon`: the walk found every `s` infeasible
/// against its tightened bounds), [`search::climb`], if the horizon keeps the push's margins
/// (else `None`: no plan).
fn push<K: DegreePair>(f: &Feasible<K>, s: f64, at: &mut At<K>, horizon: bool) -> Option<f64> {
    let family = Family::<K>::of(f);
    let e = at.eval.as_ref()?;
    let w = &e.worst;
    let (idx, upper) = match w.constraint {
        Constraint::Thrust { rotor, side } => (rotor, side == Side::Upper),
        Constraint::Pitch { side } => (4, side == Side::Upper),
        Constraint::Roll { side } => (5, side == Side::Upper),
    };
    let witness = Witness {
        idx: idx & 7,
        upper,
        tau: w.tau,
    };
    let angle = ANGLES && idx >= 4;
    let v = push_slack(f, e, angle);
    // Most answers gain too little to push: told here from the witness alone where `f64` is
    // hardware (the test is in `push_with` as well; with software `f64` only there: one copy
    // in flash).
    if !cfg!(soft_f64) && !horizon {
        let (q, _) = f.quartic(&witness);
        if !search::worth_pushing(s, v, binding_slope(&q, s, angle), &PUSH) {
            return Some(s);
        }
    }
    let (q, mag) = f.quartic(&witness);
    let pushed = push_with(
        &mut |s1| {
            family.at_in(at, s1);
            let e = family.evaluate(at);
            let v = push_slack(f, &e, angle);
            (e, v)
        },
        (&q, &mag, angle),
        (s, v),
        horizon,
    )?;
    Some(match pushed {
        Some((best, e)) => {
            if at.s != best {
                family.at_in(at, best);
            }
            at.eval = Some(e);
            best
        }
        None => s,
    })
}

/// The slack [`push`] drives: the worst of the binding constraint's kind (thrusts, or the
/// angles where `angle`); the other kind's with the walk's margin ([`TIGHTEN`]) kept, so that
/// the push takes them no closer than the walk (the margin the push aims at is scaled by the
/// binding constraint's rounding; the angles' extrema's, from a long move's coefficients,
/// reached 5e-14 rad).
fn push_slack<K: DegreePair>(f: &Feasible<K>, e: &Eval, angle: bool) -> f64 {
    if !f.angles_bounded() {
        // (The thrusts' worst is the worst.)
        return e.worst.violation;
    }
    let mut angles = f64::NEG_INFINITY;
    for (k, x) in e.angle.iter().enumerate() {
        if f.bounded(k) {
            let b = f.amax[k & 1];
            angles = angles.max(x.max - b).max(-b - x.min);
        }
    }
    if ANGLES && angle {
        let thrust = thrust_bounds::worst(f.p.lower, &f.p.upper, &e.thrust).1;
        angles.max(thrust + TIGHTEN)
    } else {
        // (The worst is the thrusts' or, if an angle's, then `angles + TIGHTEN` is larger.)
        e.worst.violation.max(angles + TIGHTEN)
    }
}

/// The slope in `s` of the binding constraint's slack at `s`, from its witness polynomial `q`:
/// its derivative (no constant term, which would cancel near hover); an angle's witness is
/// `s^2` times its slack.
fn binding_slope(q: &[f64; NS], s: f64, angle: bool) -> f64 {
    let rate = search::slope(q, s);
    if ANGLES && angle {
        (rate - 2.0 * horner(q, s) / s) / (s * s)
    } else {
        rate
    }
}

/// [`push`] with the exact check `eval` at any `s` (and its [`push_slack`]), the binding
/// constraint's witness polynomial `q` and its terms' magnitudes `mag` (its value's rounding
/// scale; `angle`: an angle's, `s^2` times its slack), and the push's slack `v` at `s`. The
/// margin aimed at is [`PUSH`]'s, or `PUSH_ROUNDING` of the rounding scale where that is
/// larger. `None`: the horizon does not keep it (no plan); `Some(None)`: nothing was
/// evaluated, `s` stays; else the answer and its exact check. (Not generic over the degree
/// pair: one copy in flash.)
#[inline(never)]
fn push_with(
    eval: &mut dyn FnMut(f64) -> (Eval, f64),
    (q, mag, angle): (&[f64; NS], &[f64; NS], bool),
    (s, v): (f64, f64),
    horizon: bool,
) -> Option<Option<(f64, Eval)>> {
    let rate = binding_slope(q, s, angle);
    // (The smallest margin first: where even that gains too little, nothing else is needed.)
    if !horizon && !search::worth_pushing(s, v, rate, &PUSH) {
        return Some(None);
    }
    let scale = horner(mag, s);
    let target = PUSH_ROUNDING
        * if ANGLES && angle {
            scale / (s * s)
        } else {
            scale
        };
    let p = search::Push {
        target: if target > PUSH.target {
            target
        } else {
            PUSH.target
        },
        ..PUSH
    };
    if horizon {
        // (A NaN keeps nothing.)
        let kept = v <= -0.5 * p.target;
        if !kept {
            return None;
        }
    } else if !search::worth_pushing(s, v, rate, &p) {
        return Some(None);
    }
    struct Check<'a> {
        eval: &'a mut dyn FnMut(f64) -> (Eval, f64),
        last: Option<Eval>,
        best: Option<Eval>,
    }
    impl Slack for Check<'_> {
        fn slack(&mut self, s: f64) -> Option<f64> {
            let (e, v) = (self.eval)(s);
            self.last = Some(e);
            Some(v)
        }
        fn keep(&mut self) {
            self.best = self.last.take();
        }
    }
    let mut c = Check {
        eval,
        last: None,
        best: None,
    };
    let best = if horizon {
        search::climb(&mut c, s, v, &p)
    } else {
        search::push(&mut c, s, v, rate, &p)
    };
    Some(Some(match c.best {
        Some(e) if best != s => (best, e),
        // Nothing kept: the exact check at `s` again (the same values).
        _ => (s, (c.eval)(s).0),
    }))
}

/// Minimal time under thrust and angle bounds (32)/(47).
pub(crate) fn min_time<K: DegreePair>(m: &Mission) -> Result<Plan, PlanError> {
    angles::check_boundary(m)?;
    let f = prepare::<K>(m);
    // The thrusts and extrema at the answer are used where the walk left them.
    let mut at = At::new();
    let s = largest_feasible_in::<K>(m, &f, &mut at)?;
    let family = Family::<K>::of(&f);
    let energy = build::energy_of_thrusts::<K>(family.thrusts(&mut at), s);
    let e = at.eval.get_or_insert_with(|| eval(&f, s));
    Ok(assemble_at::<K>(m, s, e, energy))
}

/// The plan at `s`, with the binding (closest) constraint among thrusts and bounded angles,
/// and the energy index `J(t_f)` of (34) from the thrusts ([`build::energy_of`]).
pub(crate) fn assemble<K: DegreePair>(m: &Mission, f: &Feasible<K>, s: f64) -> Plan {
    assemble_with::<K>(m, f, s, &eval::<K>(f, s))
}

/// [`assemble`] with the extrema at `s` known.
pub(crate) fn assemble_with<K: DegreePair>(m: &Mission, f: &Feasible<K>, s: f64, e: &Eval) -> Plan {
    assemble_at::<K>(m, s, e, build::energy_of::<K>(&f.p.c, s))
}

/// [`assemble_with`] with the energy index's coefficients known (`build::energy_coeffs` of
/// `m`): the same plan, bit for bit, without computing them again.
pub(crate) fn assemble_energy<K: DegreePair>(
    m: &Mission,
    s: f64,
    e: &Eval,
    energy: &[f64; crate::kernel::NE],
) -> Plan {
    assemble_at::<K>(m, s, e, K::energy_at(energy, 1.0 / s))
}

/// The plan at `s` from the extrema there and its energy index.
fn assemble_at<K: DegreePair>(m: &Mission, s: f64, e: &Eval, energy: f64) -> Plan {
    let tf = 1.0 / s;
    let w = &e.worst;
    let binding = Binding {
        constraint: w.constraint,
        time: w.tau * tf,
        value: w.value,
        bound: w.bound,
    };
    build::plan_from::<K>(m, tf, &e.thrust, binding, energy)
}

/// The plan at `s`, bounds not enforced.
pub(crate) fn at<K: DegreePair>(m: &Mission, s: f64) -> Plan {
    let f = prepare::<K>(m);
    assemble::<K>(m, &f, s)
}
