//! An independent certificate for a [`Plan`]: every bound of (29)/(32)/(47) holds on all of
//! `[0, t_f]`, proved from the plan's polynomial coefficients alone.
//!
//! Nothing here is shared with the planner's search, its extrema, its root finders or the
//! generated code: the constraint functions are rebuilt from `Plan::{z, x, y, yaw}` (the flat
//! outputs in `tau = t / t_f`) and the mission's vehicle and limits.
//!
//! - Hover model (6), inputs (28): `u1 = F1'' + g`, `u2 = F2''''/g`, `u3 = -F3''''/g`,
//!   `u4 = F4''`, time derivatives `d^k/dt^k = s^k d^k/dtau^k` with `s = 1/t_f`. Each thrust
//!   (23) `T_i = u1/u1max + (S_i2 u2/u2max + S_i3 u3/u3max + S_i4 u4/u4max)/2` is a polynomial
//!   in `tau`; the bounds are `T_i - rho >= 0` and `1 - delta_i - rho - T_i >= 0` (47) (the
//!   latter left out for `skip_upper`). The angles (30) `theta* = F2''/g`, `phi* = -F3''/g`
//!   give `theta_bar -+ theta* >= 0`, `phi_bar -+ phi* >= 0` (32).
//! - Small-angle model (5), inputs (19)-(21): with `D = F1'' + g`, `X = F2''`, `Y = F3''`
//!   (time derivatives), `u2 = theta'' = N_X / D^3` with
//!   `N_X = X'' D^2 - 2 X' D' D + 2 X D'^2 - X D'' D` (and `u3 = -N_Y / D^3`), so
//!   `T_i = P_i / D^3`, `P_i = D^4/u1max + (S_i2 N_X/u2max - S_i3 N_Y/u3max + S_i4 F4'' D^3/u4max)/2`.
//!   The verifier first proves `D > 0` on `[0, 1]`, then `P_i - rho D^3 >= 0` and
//!   `(1 - delta_i - rho) D^3 - P_i >= 0`, all polynomials in `tau`.
//!
//! Every polynomial is computed in ball arithmetic and converted to the Bernstein basis on
//! `[0, 1]`; its range over a cell lies in the hull of its Bernstein coefficients, and de
//! Casteljau halving gives the coefficients on each half. A cell is accepted when the hull is
//! `>= 0`; a violation is proved by a point (a cell end, whose value is the first or last
//! Bernstein coefficient, or a sample) whose whole ball is `< 0`.
//!
//! # Rounding-error analysis
//!
//! The plan's coefficients are floats, hence exact inputs; so are the vehicle's parameters, the
//! limits and `t_f`. Every quantity derived from them is a *ball* `(m1 + m2) +- r`: a
//! double-double midpoint and a radius such that the exact real value lies in
//! `[m1 + m2 - r, m1 + m2 + r]`. Rust has no directed rounding, so the radius is a proven bound
//! under IEEE 754 round-to-nearest (each `+ - * /` within `2^-53` relative of its exact result,
//! plus at most `2^-1074` absolute on underflow):
//!
//! - TwoSum (Knuth) and TwoProduct (Dekker's split, `|a|, |b| < 1e290`) are exact; beyond
//!   `1e290` a ball becomes NaN, and a NaN anywhere makes the verdict [`Verdict::Undecided`].
//! - Sum: `(s, e) = TwoSum(x1, y1)`, `t = (e + x2) + y2` (two roundings: error
//!   `<= 2^-52 (|e| + |x2| + |y2|)`), then an exact TwoSum; radius `rx + ry + 2.3e-16 (...)`.
//! - Product: `(p, e) = TwoProduct(x1, y1)`, `t = ((e + x1 y2) + x2 y1) + x2 y2` (six
//!   roundings: error `<= 4.6e-16 (|e| + |x1 y2| + |x2 y1| + |x2 y2|)`), radius
//!   `|x| ry + |y| rx + rx ry` plus that error.
//! - Reciprocal: `q1 = 1/x1`, `q2 = (1 - q1 (x1 + x2)) / x1` with the residual from TwoProduct;
//!   error `<= |q2| (|x2/x1| + 9.2e-16)`, and `rx / low^2` for the radius (`low` a lower bound
//!   of `|x|`); refused (NaN) unless `low > 0`.
//! - Every radius is itself computed in floats from at most eight nonnegative terms, each
//!   rounding within `2^-53`; multiplying by `1 + 2e-15` and adding `1e-290` (underflow) makes
//!   it an upper bound.
//! - Lower and upper ends of a ball for comparisons: `next_down(next_down(m1 + m2) - r)` and the
//!   mirror (`next_down` / `next_up` step one float, which covers one rounding to nearest).
//!
//! By induction every ball contains the exact value of its expression, so the verdicts are
//! statements about real numbers: the trajectory these coefficients define keeps (or breaks)
//! the bound. The radii stay near `1e-30` relative to the terms, so a slack is decided when it
//! exceeds about `1e-28` of the thrusts' power-basis coefficients; below that (or at a slack of
//! exactly 0) the verdict is [`Verdict::Undecided`] after [`MAX_DEPTH`] halvings.
//!
//! What is *not* proved: that the coefficients are the interpolant of the mission's boundary
//! states ([`Certificate::boundary_mismatch`] checks that to a relative 1e-8, in the
//! natural scale of each derivative, without a proof).

use crate::error::{Constraint, Side};
use crate::{Mission, Model, Objective, Plan, PlanError, TauPoly};

/// Signs of the `(u2, u3, u4)` terms in `T_i` of (23) (restated here, not shared).
const S: [[f64; 3]; 4] = [
    [-1.0, -1.0, 1.0],
    [-1.0, 1.0, -1.0],
    [1.0, 1.0, 1.0],
    [1.0, -1.0, -1.0],
];

/// Most coefficients of a constraint polynomial (degree 12 under model (5), 5/9).
const N: usize = 17;
/// Deepest subdivision: cells of width `2^-MAX_DEPTH` in `tau`.
pub const MAX_DEPTH: usize = 52;
/// From this depth on, a cell with a nonnegative hull is accepted whatever its slack.
const ACCEPT_DEPTH: usize = 36;
/// At most this many conditions per plan: 8 thrust bounds, 4 angle bounds, `D > 0`.
pub const MAX_CONDITIONS: usize = 13;

/// A closed interval `[lo, hi]` of reals, with floating-point ends.
#[derive(Clone, Copy, Debug, PartialEq)]
pub struct Interval {
    /// Lower end.
    pub lo: f64,
    /// Upper end.
    pub hi: f64,
}

/// The next float above `x` (`inf` and NaN unchanged).
fn next_up(x: f64) -> f64 {
    if x.is_nan() || x == f64::INFINITY {
        return x;
    }
    if x == 0.0 {
        return f64::from_bits(1);
    }
    let b = x.to_bits();
    if x > 0.0 {
        f64::from_bits(b + 1)
    } else {
        f64::from_bits(b - 1)
    }
}

fn next_down(x: f64) -> f64 {
    -next_up(-x)
}

/// `min` that propagates NaN.
fn min_nan(a: f64, b: f64) -> f64 {
    if a.is_nan() || b.is_nan() {
        f64::NAN
    } else if a < b {
        a
    } else {
        b
    }
}

fn max_nan(a: f64, b: f64) -> f64 {
    -min_nan(-a, -b)
}

type Iv = Ball;

/// Above `2^-52 (1 + 2^-52)`: a bound on the relative error of two rounded operations.
const U: f64 = 2.3e-16;
/// Absolute slack for underflow in the error-free transformations.
const TINY: f64 = 1e-290;
/// Beyond this magnitude Dekker's split could overflow: the ball becomes NaN.
const BIG: f64 = 1e290;

/// `s + e = a + b` exactly (Knuth's TwoSum).
fn two_sum(a: f64, b: f64) -> (f64, f64) {
    let s = a + b;
    let bb = s - a;
    (s, (a - (s - bb)) + (b - bb))
}

fn split(a: f64) -> (f64, f64) {
    let c = 134_217_729.0 * a;
    let h = c - (c - a);
    (h, a - h)
}

/// `p + e = a b` exactly (Dekker's TwoProduct) for `|a|, |b| < BIG` without underflow.
fn two_prod(a: f64, b: f64) -> (f64, f64) {
    let p = a * b;
    let (ah, al) = split(a);
    let (bh, bl) = split(b);
    (p, ((ah * bh - p) + ah * bl + al * bh) + al * bl)
}

/// `1 + 2e-15`: a sum or product of at most 8 nonnegative rounded terms (each rounding
/// within `2^-53` relative) times `RUP` is above the exact value.
const RUP: f64 = 1.000_000_000_000_002;

/// An upper bound of a radius computed in floats from at most 8 roundings of nonnegative
/// terms: `v RUP + TINY` (the `TINY` covers underflow, at most `2^-1074` per operation).
fn up(v: f64) -> f64 {
    v * RUP + TINY
}

/// A ball: the exact value lies in `[m1 + m2 - r, m1 + m2 + r]` (double-double midpoint,
/// rigorous radius). See the module docs for the error bounds.
#[derive(Clone, Copy, Debug, PartialEq)]
struct Ball {
    m1: f64,
    m2: f64,
    r: f64,
}

impl Ball {
    const ZERO: Ball = Ball {
        m1: 0.0,
        m2: 0.0,
        r: 0.0,
    };
    const NAN: Ball = Ball {
        m1: f64::NAN,
        m2: f64::NAN,
        r: f64::NAN,
    };

    const fn point(x: f64) -> Ball {
        Ball {
            m1: x,
            m2: 0.0,
            r: 0.0,
        }
    }
    fn mag(self) -> f64 {
        libm::fabs(self.m1) + libm::fabs(self.m2)
    }
    fn add(self, o: Ball) -> Ball {
        let (s, e) = two_sum(self.m1, o.m1);
        let t = (e + self.m2) + o.m2;
        let (m1, m2) = two_sum(s, t);
        // t is within 2 roundings (2^-52) of e + m2 + o.m2, the second TwoSum is exact.
        let err = (libm::fabs(e) + libm::fabs(self.m2) + libm::fabs(o.m2)) * U;
        Ball {
            m1,
            m2,
            r: up(self.r + o.r + err),
        }
    }
    fn neg(self) -> Ball {
        Ball {
            m1: -self.m1,
            m2: -self.m2,
            r: self.r,
        }
    }
    fn sub(self, o: Ball) -> Ball {
        self.add(o.neg())
    }
    fn mul(self, o: Ball) -> Ball {
        if !(libm::fabs(self.m1) < BIG && libm::fabs(o.m1) < BIG) {
            return Ball::NAN;
        }
        let (p, e) = two_prod(self.m1, o.m1);
        let (a, b, c) = (self.m1 * o.m2, self.m2 * o.m1, self.m2 * o.m2);
        let t = ((e + a) + b) + c;
        let (m1, m2) = two_sum(p, t);
        // Three products and three sums, each within 2^-53 of its result: 2 U of the terms.
        let terms = libm::fabs(e) + libm::fabs(a) + libm::fabs(b) + libm::fabs(c);
        let r = up(self.mag() * o.r + o.mag() * self.r + self.r * o.r + terms * (2.0 * U));
        Ball { m1, m2, r }
    }
    /// `1 / self`, NaN unless `|self| > r` clearly.
    fn recip(self) -> Ball {
        let a = libm::fabs(self.m1);
        let low = next_down(next_down(a - libm::fabs(self.m2)) - self.r);
        if !(low > 0.0 && a < BIG && a > 1e-280) {
            return Ball::NAN;
        }
        let q1 = 1.0 / self.m1;
        // rem = 1 - q1 (m1 + m2), nearly exact; q2 = rem / m1.
        let (p, e) = two_prod(q1, self.m1);
        let rem = ((1.0 - p) - e) - q1 * self.m2;
        let q2 = rem / self.m1;
        let (m1, m2) = two_sum(q1, q2);
        // |1/(m1+m2) - (q1 + q2)| <= |q2| (|m2/m1| + 4 U) (rounding of rem and q2, and
        // rem / m1 against rem / (m1 + m2)); the radius: |1/x - 1/m| <= r / (|m| (|m| - r)).
        let rel = up(libm::fabs(self.m2) / a + 4.0 * U);
        let err = up(libm::fabs(q2) * rel);
        let spread = up(self.r / low / low);
        Ball {
            m1,
            m2,
            r: up(err + spread),
        }
    }
    fn div(self, o: Ball) -> Ball {
        self.mul(o.recip())
    }
    /// Exact halving (up to underflow).
    fn half(self) -> Ball {
        Ball {
            m1: 0.5 * self.m1,
            m2: 0.5 * self.m2,
            r: up(0.5 * self.r),
        }
    }
    fn is_nan(self) -> bool {
        !(self.m1.is_finite() && self.m2.is_finite() && self.r.is_finite())
    }
    /// A lower bound of the ball (NaN for a NaN ball).
    fn lo(self) -> f64 {
        if self.is_nan() {
            return f64::NAN;
        }
        next_down(next_down(self.m1 + self.m2) - self.r)
    }
    /// An upper bound of the ball.
    fn hi(self) -> f64 {
        if self.is_nan() {
            return f64::NAN;
        }
        next_up(next_up(self.m1 + self.m2) + self.r)
    }
    fn iv(self) -> Interval {
        Interval {
            lo: self.lo(),
            hi: self.hi(),
        }
    }
    /// Midpoint (for searching, not for proofs).
    fn mid(self) -> f64 {
        self.m1 + self.m2
    }
}

/// A polynomial in `tau` with interval coefficients, lowest power first.
#[derive(Clone, Copy, Debug)]
struct IPoly {
    c: [Iv; N],
    n: usize,
}

impl IPoly {
    fn constant(v: Iv) -> IPoly {
        let mut c = [Iv::ZERO; N];
        c[0] = v;
        IPoly { c, n: 1 }
    }
    fn from_tau(p: &TauPoly) -> IPoly {
        let mut c = [Iv::ZERO; N];
        let n = p.len.min(p.c.len());
        for (cj, &v) in c.iter_mut().zip(&p.c[..n]) {
            *cj = Iv::point(v);
        }
        IPoly { c, n: n.max(1) }
    }
    /// `d/dtau`, `k` times.
    fn deriv(&self, k: usize) -> IPoly {
        let mut p = *self;
        for _ in 0..k {
            if p.n <= 1 {
                return IPoly::constant(Iv::ZERO);
            }
            for j in 1..p.n {
                p.c[j - 1] = p.c[j].mul(Iv::point(j as f64));
            }
            p.n -= 1;
            p.c[p.n] = Iv::ZERO;
        }
        p
    }
    fn scale(&self, v: Iv) -> IPoly {
        let mut p = *self;
        for c in p.c[..p.n].iter_mut() {
            *c = c.mul(v);
        }
        p
    }
    fn add(&self, o: &IPoly) -> IPoly {
        let n = self.n.max(o.n);
        let mut c = [Iv::ZERO; N];
        for (j, cj) in c[..n].iter_mut().enumerate() {
            *cj = self.c[j].add(o.c[j]);
        }
        IPoly { c, n }
    }
    fn sub(&self, o: &IPoly) -> IPoly {
        self.add(&o.scale(Iv::point(-1.0)))
    }
    /// Product; `None` beyond `N` coefficients.
    fn mul(&self, o: &IPoly) -> Option<IPoly> {
        let n = self.n + o.n - 1;
        if n > N {
            return None;
        }
        let mut c = [Iv::ZERO; N];
        for a in 0..self.n {
            for b in 0..o.n {
                c[a + b] = c[a + b].add(self.c[a].mul(o.c[b]));
            }
        }
        Some(IPoly { c, n })
    }
    /// Interval value at the float `tau` (Horner).
    fn at(&self, tau: f64) -> Iv {
        let t = Iv::point(tau);
        let mut acc = Iv::ZERO;
        for j in (0..self.n).rev() {
            acc = acc.mul(t).add(self.c[j]);
        }
        acc
    }
    /// Bernstein coefficients on `[0, 1]`: `b_k = sum_{j <= k} C(k, j) / C(n, j) a_j`,
    /// `n` the degree.
    fn bernstein(&self) -> [Iv; N] {
        let deg = self.n - 1;
        let mut b = [Iv::ZERO; N];
        for (k, bk) in b[..self.n].iter_mut().enumerate() {
            let mut acc = Iv::ZERO;
            for j in 0..=k {
                let r = Iv::point(binom(k, j)).div(Iv::point(binom(deg, j)));
                acc = acc.add(r.mul(self.c[j]));
            }
            *bk = acc;
        }
        b
    }
}

/// `C(n, k)` as a float, exact for `n < N`.
fn binom(n: usize, k: usize) -> f64 {
    let mut r = 1.0;
    for i in 0..k {
        r = r * (n - i) as f64 / (i + 1) as f64;
    }
    r
}

/// What one condition of the certificate is about.
#[derive(Clone, Copy, Debug, PartialEq, Eq)]
pub enum Condition {
    /// A thrust bound (47) or an angle bound (32).
    Bound(Constraint),
    /// `D = F1'' + g > 0` on `[0, t_f]`, where model (5) is defined.
    CollectiveThrust,
}

/// The verdict on one condition.
#[derive(Clone, Copy, Debug, PartialEq)]
pub enum Verdict {
    /// Proved on all of `[0, t_f]`. The smallest slack (bound minus value, thrust units or
    /// rad; for [`Condition::CollectiveThrust`] the smallest `D`, m/s^2) lies in
    /// `[slack_lo, slack_hi]`; `slack_lo >= 0` (`> 0` for `D`).
    Holds {
        /// A proved lower bound of the smallest slack.
        slack_lo: f64,
        /// A proved upper bound of the smallest slack (a value attained).
        slack_hi: f64,
    },
    /// Proved violated on `[t_from, t_to]` (s; a single time when `t_from == t_to`), where
    /// the slack is below `slack_hi < 0` (`<= 0` for `D`).
    Fails {
        /// Start of the interval, s.
        t_from: f64,
        /// End of the interval, s.
        t_to: f64,
        /// Proved upper bound of the slack there.
        slack_hi: f64,
    },
    /// The rounding bound prevents a verdict on `[t_from, t_to]` (s).
    Undecided {
        /// Start of the cell, s.
        t_from: f64,
        /// End of the cell, s.
        t_to: f64,
    },
    /// Not checked: under model (5) the thrusts are checked only once `D > 0` is proved.
    NotChecked,
}

/// The verdicts on every condition of one plan.
#[derive(Clone, Copy, Debug, PartialEq)]
pub struct Certificate {
    /// `(condition, verdict)`, the first `len` entries in use.
    pub results: [(Condition, Verdict); MAX_CONDITIONS],
    /// Number of conditions.
    pub len: usize,
    /// The first boundary derivative where the plan's polynomials miss the mission's start or
    /// goal by more than 1e-8 (relative): `(axis 0..4 = z, x, y, yaw, order, at_goal)`.
    pub boundary_mismatch: Option<(u8, u8, bool)>,
    /// Under the hover model, a proved enclosure `[lo, hi]` of the energy index
    /// `J = t_f int_0^1 sum_i T_i(tau)^2 dtau` (34) of the plan, for checking `Plan::energy`.
    pub energy: Option<Interval>,
}

impl Certificate {
    /// The conditions and their verdicts.
    pub fn iter(&self) -> impl Iterator<Item = &(Condition, Verdict)> {
        self.results[..self.len].iter()
    }
    /// Every condition proved and the boundary states met.
    pub fn verified(&self) -> bool {
        self.boundary_mismatch.is_none()
            && self.iter().all(|(_, v)| matches!(v, Verdict::Holds { .. }))
    }
    /// The first condition proved violated.
    pub fn violation(&self) -> Option<(Condition, Verdict)> {
        self.iter()
            .find(|(_, v)| matches!(v, Verdict::Fails { .. }))
            .copied()
    }
    /// Whether some condition could not be decided (and none is violated).
    pub fn undecided(&self) -> bool {
        self.violation().is_none()
            && self
                .iter()
                .any(|(_, v)| matches!(v, Verdict::Undecided { .. } | Verdict::NotChecked))
    }
}

/// The constraint functions of one plan (or of a mission at one duration).
struct Functions {
    tf: f64,
    hover: bool,
    /// `T_i` (hover) or `P_i` (model (5)).
    t: [IPoly; 4],
    /// `D^3` (model (5)).
    d3: IPoly,
    /// `D`.
    d: IPoly,
    /// `theta*`, `phi*` (hover).
    angle: [IPoly; 2],
    lower: Iv,
    upper: [Option<Iv>; 4],
    angle_max: [Option<Iv>; 2],
}

impl Functions {
    /// The functions of `plan`: polynomials in `tau`, or with `at = Some(tau)` their values
    /// at `tau` (constant polynomials; cheap, for witnesses).
    fn new(plan: &Plan, at: Option<f64>) -> Option<Functions> {
        let m = &plan.mission;
        let v = &m.vehicle;
        let tf = plan.tf;
        if !(tf.is_finite() && tf > 0.0) {
            return None;
        }
        let s = Iv::point(tf).recip();
        let s2 = s.mul(s);
        let s3 = s2.mul(s);
        let s4 = s2.mul(s2);
        let g = Iv::point(v.gravity);
        let w = inverse_input_bounds(v);
        let (z, x, y, yaw) = (
            IPoly::from_tau(&plan.z),
            IPoly::from_tau(&plan.x),
            IPoly::from_tau(&plan.y),
            IPoly::from_tau(&plan.yaw),
        );
        let dv = |p: &IPoly, k: usize| match at {
            Some(tau) => IPoly::constant(p.deriv(k).at(tau)),
            None => p.deriv(k),
        };
        let d = dv(&z, 2).scale(s2).add(&IPoly::constant(g));
        let psi2 = dv(&yaw, 2).scale(s2);
        let half = Iv::point(0.5);
        let hover = m.model == Model::Hover;
        let (t, d3, angle);
        if hover {
            let n1 = d.scale(w[0]);
            let n2 = dv(&x, 4).scale(s4).scale(w[1].div(g));
            let n3 = dv(&y, 4)
                .scale(s4)
                .scale(w[2].div(g))
                .scale(Iv::point(-1.0));
            let n4 = psi2.scale(w[3]);
            t = core::array::from_fn(|i| {
                let sg = S[i];
                let mix = n2
                    .scale(Iv::point(sg[0]))
                    .add(&n3.scale(Iv::point(sg[1])))
                    .add(&n4.scale(Iv::point(sg[2])));
                n1.add(&mix.scale(half))
            });
            d3 = IPoly::constant(Iv::point(1.0));
            let x2 = dv(&x, 2).scale(s2).scale(g.recip());
            angle = [x2, dv(&y, 2).scale(s2).scale(g.recip().neg())];
        } else {
            let dd = dv(&z, 3).scale(s3);
            let ddd = dv(&z, 4).scale(s4);
            let d2 = d.mul(&d)?;
            let dd2 = dd.mul(&dd)?;
            d3 = d2.mul(&d)?;
            let d4 = d2.mul(&d2)?;
            // N_X = X'' D^2 - 2 X' D' D + 2 X D'^2 - X D'' D.
            let numer = |f: &IPoly| -> Option<IPoly> {
                let f0 = dv(f, 2).scale(s2);
                let f1 = dv(f, 3).scale(s3);
                let f2 = dv(f, 4).scale(s4);
                let two = Iv::point(2.0);
                let a = f2.mul(&d2)?;
                let b = f1.mul(&dd)?.mul(&d)?.scale(two);
                let c = f0.mul(&dd2)?.scale(two);
                let e = f0.mul(&ddd)?.mul(&d)?;
                Some(a.sub(&b).add(&c).sub(&e))
            };
            let nx = numer(&x)?.scale(w[1]);
            let ny = numer(&y)?.scale(w[2]).scale(Iv::point(-1.0));
            let n4 = psi2.mul(&d3)?.scale(w[3]);
            let n1 = d4.scale(w[0]);
            t = core::array::from_fn(|i| {
                let sg = S[i];
                let mix = nx
                    .scale(Iv::point(sg[0]))
                    .add(&ny.scale(Iv::point(sg[1])))
                    .add(&n4.scale(Iv::point(sg[2])));
                n1.add(&mix.scale(half))
            });
            angle = [IPoly::constant(Iv::ZERO); 2];
        }
        let l = &m.limits;
        let lower = Iv::point(l.margin);
        let upper = core::array::from_fn(|i| {
            if l.skip_upper[i] {
                None
            } else {
                Some(Iv::point(1.0).sub(Iv::point(l.loss[i])).sub(lower))
            }
        });
        let angle_max = if hover {
            [l.pitch_max.map(Iv::point), l.roll_max.map(Iv::point)]
        } else {
            [None, None]
        };
        Some(Functions {
            tf,
            hover,
            t,
            d3,
            d,
            angle,
            lower,
            upper,
            angle_max,
        })
    }

    /// The conditions in a fixed order: `D > 0` (model (5)), the thrust bounds, the angles.
    fn conditions(&self) -> ([Condition; MAX_CONDITIONS], usize) {
        let mut out = [Condition::CollectiveThrust; MAX_CONDITIONS];
        let mut n = 0;
        let mut push = |c: Condition| {
            out[n] = c;
            n += 1;
        };
        if !self.hover {
            push(Condition::CollectiveThrust);
        }
        for rotor in 0..4u8 {
            push(Condition::Bound(Constraint::Thrust {
                rotor,
                side: Side::Lower,
            }));
            if self.upper[rotor as usize].is_some() {
                push(Condition::Bound(Constraint::Thrust {
                    rotor,
                    side: Side::Upper,
                }));
            }
        }
        for (k, b) in self.angle_max.iter().enumerate() {
            if b.is_some() {
                for side in [Side::Lower, Side::Upper] {
                    push(Condition::Bound(if k == 0 {
                        Constraint::Pitch { side }
                    } else {
                        Constraint::Roll { side }
                    }));
                }
            }
        }
        (out, n)
    }

    /// `(f, w)`: the condition is `f >= 0` (`f > 0` for `D`), its slack `f / w` with `w > 0`
    /// (`w = D^3` under model (5), else 1).
    fn poly(&self, c: Condition) -> (IPoly, IPoly) {
        let one = IPoly::constant(Iv::point(1.0));
        match c {
            Condition::CollectiveThrust => (self.d, one),
            Condition::Bound(Constraint::Thrust { rotor, side }) => {
                let t = &self.t[rotor as usize];
                let bound = match side {
                    Side::Lower => self.lower,
                    Side::Upper => self.upper[rotor as usize].unwrap_or(Iv::point(f64::NAN)),
                };
                let bw = self.d3.scale(bound);
                let f = match side {
                    Side::Lower => t.sub(&bw),
                    Side::Upper => bw.sub(t),
                };
                (f, if self.hover { one } else { self.d3 })
            }
            Condition::Bound(Constraint::Pitch { side }) => self.angle_poly(0, side),
            Condition::Bound(Constraint::Roll { side }) => self.angle_poly(1, side),
        }
    }

    fn angle_poly(&self, k: usize, side: Side) -> (IPoly, IPoly) {
        let b = IPoly::constant(self.angle_max[k].unwrap_or(Iv::point(f64::NAN)));
        let a = &self.angle[k];
        let f = match side {
            Side::Lower => b.add(a),
            Side::Upper => b.sub(a),
        };
        (f, IPoly::constant(Iv::point(1.0)))
    }
}

/// One cell of the subdivision: Bernstein coefficients of `f` and `w` on `[a, a + 2^-depth]`.
#[derive(Clone, Copy)]
struct Cell {
    f: [Iv; N],
    w: [Iv; N],
    a: f64,
    depth: usize,
}

/// de Casteljau halving of Bernstein coefficients `b[..n]`: (left half, right half).
fn halve(b: &[Iv; N], n: usize) -> ([Iv; N], [Iv; N]) {
    let mut left = [Iv::ZERO; N];
    let mut right = [Iv::ZERO; N];
    let mut work = *b;
    for r in 0..n {
        left[r] = work[0];
        right[n - 1 - r] = work[n - 1 - r];
        for j in 0..n - 1 - r {
            work[j] = work[j].add(work[j + 1]).half();
        }
    }
    (left, right)
}

fn hull(b: &[Iv; N], n: usize) -> Interval {
    let mut h = b[0].iv();
    for v in &b[1..n] {
        h = Interval {
            lo: min_nan(h.lo, v.lo()),
            hi: max_nan(h.hi, v.hi()),
        };
    }
    h
}

/// Upper bound of `f / w` at a point (`w > 0` known), widened.
fn ratio_hi(f: Interval, w: Interval) -> f64 {
    if f.hi >= 0.0 {
        if w.lo > 0.0 {
            next_up(f.hi / w.lo)
        } else {
            f64::INFINITY
        }
    } else {
        next_up(f.hi / w.hi)
    }
}

/// Decide `f >= 0` (`strict`: `f > 0`) on `tau` in `[0, 1]`, the slack being `f / w`.
fn decide(f: &IPoly, w: &IPoly, strict: bool, tf: f64) -> Verdict {
    let fails = |v: f64| if strict { v <= 0.0 } else { v < 0.0 };
    let holds = |v: f64| if strict { v > 0.0 } else { v >= 0.0 };
    // Dense samples: a first upper bound of the smallest slack, or a violation.
    let mut best = f64::INFINITY;
    for k in 0..=32 {
        let tau = k as f64 / 32.0;
        let (fv, wv) = (f.at(tau).iv(), w.at(tau).iv());
        if fv.lo.is_nan() || wv.lo.is_nan() {
            return Verdict::Undecided {
                t_from: 0.0,
                t_to: tf,
            };
        }
        if fails(fv.hi) {
            return Verdict::Fails {
                t_from: tau * tf,
                t_to: tau * tf,
                slack_hi: ratio_hi(fv, wv),
            };
        }
        best = min_nan(best, ratio_hi(fv, wv));
    }
    let mut stack = [Cell {
        f: [Iv::ZERO; N],
        w: [Iv::ZERO; N],
        a: 0.0,
        depth: 0,
    }; MAX_DEPTH + 2];
    stack[0] = Cell {
        f: f.bernstein(),
        w: w.bernstein(),
        a: 0.0,
        depth: 0,
    };
    let mut sp = 1;
    let mut lower = f64::INFINITY;
    while sp > 0 {
        sp -= 1;
        let cell = stack[sp];

        let h = libm::ldexp(1.0, -(cell.depth as i32));
        let (fh, wh) = (hull(&cell.f, f.n), hull(&cell.w, w.n));
        let undecided = Verdict::Undecided {
            t_from: cell.a * tf,
            t_to: (cell.a + h) * tf,
        };
        if fh.lo.is_nan() || wh.lo.is_nan() || fh.hi.is_nan() || wh.hi.is_nan() {
            return undecided;
        }
        for (fv, wv, tau) in [
            (cell.f[0].iv(), cell.w[0].iv(), cell.a),
            (cell.f[f.n - 1].iv(), cell.w[w.n - 1].iv(), cell.a + h),
        ] {
            if fails(fv.hi) {
                let whole = fails(fh.hi);
                return Verdict::Fails {
                    t_from: if whole { cell.a * tf } else { tau * tf },
                    t_to: if whole { (cell.a + h) * tf } else { tau * tf },
                    slack_hi: ratio_hi(fv, wv),
                };
            }
            best = min_nan(best, ratio_hi(fv, wv));
        }
        if holds(fh.lo) {
            let lb = if wh.hi > 0.0 {
                next_down(fh.lo / wh.hi)
            } else {
                0.0
            };
            if lb >= 0.5 * best || cell.depth >= ACCEPT_DEPTH {
                lower = min_nan(lower, lb.max(0.0));
                continue;
            }
        }
        if cell.depth >= MAX_DEPTH {
            return undecided;
        }
        let (fl, fr) = halve(&cell.f, f.n);
        let (wl, wr) = halve(&cell.w, w.n);
        let depth = cell.depth + 1;
        stack[sp] = Cell {
            f: fr,
            w: wr,
            a: cell.a + 0.5 * h,
            depth,
        };
        stack[sp + 1] = Cell {
            f: fl,
            w: wl,
            a: cell.a,
            depth,
        };
        sp += 2;
    }
    Verdict::Holds {
        slack_lo: lower,
        slack_hi: best,
    }
}

/// Whether the plan's polynomials meet the mission's boundary states (to 1e-8 relative).
fn boundary_mismatch(plan: &Plan) -> Option<(u8, u8, bool)> {
    let m = &plan.mission;
    let s = 1.0 / plan.tf;
    let axes: [(&TauPoly, &[f64], &[f64]); 4] = [
        (&plan.z, &m.start.z, &m.goal.z),
        (&plan.x, &m.start.x, &m.goal.x),
        (&plan.y, &m.start.y, &m.goal.y),
        (&plan.yaw, &m.start.yaw, &m.goal.yaw),
    ];
    for (axis, (p, start, goal)) in axes.into_iter().enumerate() {
        let k_max = (p.len.saturating_sub(2)) / 2;
        for order in 0..=k_max.min(start.len() - 1) {
            let poly = IPoly::from_tau(p).deriv(order);
            // The natural scale of this derivative: sum_j |a_j| (tau-derivative coefficients).
            let mut scale = 0.0;
            for c in &poly.c[..poly.n] {
                scale += libm::fabs(c.mid());
            }
            let sk = libm::pow(s, order as f64);
            for (at_goal, tau, want) in [(false, 0.0, start[order]), (true, 1.0, goal[order])] {
                let got = poly.at(tau).mid() * sk;
                let tol = 1e-8 * (scale * sk + libm::fabs(want)) + f64::MIN_POSITIVE;
                if libm::fabs(got - want) > tol || got.is_nan() {
                    return Some((axis as u8, order as u8, at_goal));
                }
            }
        }
    }
    None
}

/// `J = t_f sum_i int_0^1 T_i^2 dtau = t_f sum_i sum_{a,b} c_a c_b / (a + b + 1)` (34).
fn energy(f: &Functions) -> Ball {
    let mut j = Ball::ZERO;
    for t in &f.t {
        for a in 0..t.n {
            for b in 0..t.n {
                let w = Ball::point((a + b + 1) as f64).recip();
                j = j.add(t.c[a].mul(t.c[b]).mul(w));
            }
        }
    }
    j.mul(Ball::point(f.tf))
}

/// Certify `plan`: every thrust bound (47) (and, under the hover model, every angle bound
/// (32)) on all of `[0, t_f]`, from the plan's coefficients alone (module docs).
///
/// ```
/// use planner::{plan_min_time, verify, Degrees, Mission};
/// let plan = plan_min_time(&Mission::table_i(Degrees::D5_9)).unwrap();
/// let c = verify::certify(&plan);
/// assert!(c.verified());
/// ```
pub fn certify(plan: &Plan) -> Certificate {
    let mut out = Certificate {
        results: [(Condition::CollectiveThrust, Verdict::NotChecked); MAX_CONDITIONS],
        len: 0,
        boundary_mismatch: boundary_mismatch(plan),
        energy: None,
    };
    let Some(f) = Functions::new(plan, None) else {
        out.results[0].1 = Verdict::Undecided {
            t_from: 0.0,
            t_to: plan.tf,
        };
        out.len = 1;
        return out;
    };
    if f.hover {
        out.energy = Some(energy(&f).iv());
    }
    let (conds, n) = f.conditions();
    let mut d_ok = f.hover;
    for (k, &c) in conds[..n].iter().enumerate() {
        let verdict = if c == Condition::CollectiveThrust {
            let (p, w) = f.poly(c);
            let v = decide(&p, &w, true, f.tf);
            d_ok = matches!(v, Verdict::Holds { .. });
            v
        } else if d_ok {
            let (p, w) = f.poly(c);
            decide(&p, &w, false, f.tf)
        } else {
            Verdict::NotChecked
        };
        out.results[k] = (c, verdict);
    }
    out.len = n;
    out
}

/// A proved violation at one instant: the condition, the time (s) and a proved upper bound
/// of the slack there (`< 0`; `<= 0` for `D`).
#[derive(Clone, Copy, Debug, PartialEq)]
pub struct Witness {
    /// The violated condition.
    pub condition: Condition,
    /// `tau = t / t_f` of the violation.
    pub tau: f64,
    /// Proved upper bound of the slack there.
    pub slack_hi: f64,
}

/// Proved slack bound of condition `c` at `tau`, if violated there.
fn violated_at(f: &Functions, c: Condition, tau: f64) -> Option<f64> {
    if !f.hover && c != Condition::CollectiveThrust {
        // Under (5) a thrust violation needs D > 0 there.
        let d = f.d.at(tau).lo();
        if d.is_nan() || d <= 0.0 {
            return None;
        }
    }
    let (p, w) = f.poly(c);
    let (v, wv) = (p.at(tau).iv(), w.at(tau).iv());
    let strict = c == Condition::CollectiveThrust;
    let bad = if strict { v.hi <= 0.0 } else { v.hi < 0.0 };
    if bad && !v.lo.is_nan() && !wv.lo.is_nan() {
        Some(ratio_hi(v, wv))
    } else {
        None
    }
}

/// A witness that `plan` (any duration, e.g. from [`crate::evaluate_at`]) violates one of its
/// bounds: a dense search of 64 cells, refined by golden section, then proved in interval
/// arithmetic. `hint` (a condition and `tau` of an earlier witness) is tried first.
pub fn witness(plan: &Plan, hint: Option<(Condition, f64)>) -> Option<Witness> {
    if let Some((c, tau)) = hint {
        let at = Functions::new(plan, Some(tau))?;
        if let Some(sl) = violated_at(&at, c, tau) {
            return Some(Witness {
                condition: c,
                tau,
                slack_hi: sl,
            });
        }
    }
    let f = Functions::new(plan, None)?;
    let (conds, n) = f.conditions();
    for &c in &conds[..n] {
        let (p, w) = f.poly(c);
        let val = |tau: f64| -> f64 {
            let (a, b) = (p.at(tau).mid(), w.at(tau).mid());
            if b > 0.0 {
                a / b
            } else {
                a
            }
        };
        // The samples' local minima, the smallest [`REFINED`] of them each refined by golden
        // section (a violation may sit at a narrow dip that is not the grid's lowest point).
        const CELLS: usize = 128;
        let mut vals = [0.0; CELLS + 1];
        for (k, v) in vals.iter_mut().enumerate() {
            *v = val(k as f64 / CELLS as f64);
        }
        let mut mins = [(f64::INFINITY, 0usize); REFINED];
        for k in 0..=CELLS {
            let left = if k > 0 { vals[k - 1] } else { f64::INFINITY };
            let right = if k < CELLS {
                vals[k + 1]
            } else {
                f64::INFINITY
            };
            let v = vals[k];
            if !(v <= left && v <= right) {
                continue;
            }
            // Insert into the sorted list of the smallest.
            let mut item = (v, k);
            for slot in mins.iter_mut() {
                if item.0 < slot.0 {
                    core::mem::swap(slot, &mut item);
                }
            }
        }
        let mut cands = [f64::NAN; 2 * REFINED];
        for (j, &(v, k)) in mins.iter().enumerate() {
            if v.is_nan() || v == f64::INFINITY {
                continue;
            }
            cands[2 * j] = k as f64 / CELLS as f64;
            cands[2 * j + 1] = golden_min(&val, k, CELLS);
        }
        for tau in cands.into_iter().filter(|t| !t.is_nan()) {
            if let Some(sl) = violated_at(&f, c, tau) {
                return Some(Witness {
                    condition: c,
                    tau,
                    slack_hi: sl,
                });
            }
        }
    }
    None
}

/// Local minima of the samples refined in [`witness`].
const REFINED: usize = 3;

/// The minimum of `val` near sample `k` of `cells` by golden section on its neighbours.
fn golden_min(val: &dyn Fn(f64) -> f64, k: usize, cells: usize) -> f64 {
    let (mut a, mut b) = (
        k.saturating_sub(1) as f64 / cells as f64,
        (k + 1).min(cells) as f64 / cells as f64,
    );
    let r = 0.618_033_988_749_894_9;
    let (mut x1, mut x2) = (b - r * (b - a), a + r * (b - a));
    let (mut f1, mut f2) = (val(x1), val(x2));
    for _ in 0..60 {
        if f1 < f2 {
            b = x2;
            x2 = x1;
            f2 = f1;
            x1 = b - r * (b - a);
            f1 = val(x1);
        } else {
            a = x1;
            x1 = x2;
            f1 = f2;
            x2 = a + r * (b - a);
            f2 = val(x2);
        }
    }
    if f1 < f2 {
        x1
    } else {
        x2
    }
}

/// Number of points of the geometric grid below `t_f` in [`minimality`].
pub const GRID: usize = 200;

/// The evidence that a minimal-time plan's `t_f` is minimal, or where it is missing.
#[derive(Clone, Copy, Debug, PartialEq)]
pub enum Minimality {
    /// Every duration of the grid has a witness.
    Shown,
    /// No witness was found for this duration (s): it may be feasible.
    NoWitness {
        /// The duration, s.
        tf: f64,
    },
}

/// The durations checked below `t`: `t (1 - 1e-7)` and `t 100^(-k/200)`, `k = 1..=200`.
pub fn grid(t: f64, k: usize) -> f64 {
    if k == 0 {
        t * (1.0 - 1e-7)
    } else {
        t * libm::pow(0.01, k as f64 / GRID as f64)
    }
}

/// The plan of `mission` at duration `tf`, for witnesses. Under model (5) where
/// [`crate::evaluate_at`] refuses a singular `D`, the same flat outputs from the hover model
/// (the reference polynomials do not depend on the model).
fn plan_at(mission: &Mission, tf: f64) -> Option<Plan> {
    if mission.model == Model::SmallAngle {
        // The hover model's evaluation is cheaper and gives the same flat outputs.
        let mut h = *mission;
        h.model = Model::Hover;
        h.objective = Objective::Time;
        h.limits = crate::Limits {
            margin: 0.0,
            loss: [0.0; 4],
            pitch_max: None,
            roll_max: None,
            skip_upper: [true; 4],
        };
        if let Ok(mut p) = crate::evaluate_at(&h, tf) {
            p.mission = *mission;
            return Some(p);
        }
        if let Ok(p) = crate::evaluate_at(mission, tf) {
            return Some(p);
        }
        // A singular D: the hover model with tiny inertias (so that the boundary thrusts,
        // dominated by z'' + g > 0, pass the input checks) gives the same flat outputs.
        h.vehicle.inertia = [1e-6; 3];
        let mut p = crate::evaluate_at(&h, tf).ok()?;
        p.mission = *mission;
        return Some(p);
    }
    crate::evaluate_at(mission, tf).ok()
}

/// Evidence that no duration in `t 100^(-k/200)`, `k = 0..=200` (plus `t (1 - 1e-7)` when
/// `below` is set) is feasible for `mission`: a witness at each.
pub fn infeasible_below(mission: &Mission, t: f64, below: bool) -> Minimality {
    let mut hint = None;
    let first = if below { 0 } else { 1 };
    let mut ks = first..=GRID;
    let mut next = if below { None } else { Some(t) };
    loop {
        let tf = match next.take() {
            Some(t0) => t0,
            None => match ks.next() {
                Some(k) => grid(t, k),
                None => return Minimality::Shown,
            },
        };
        // A witness is about the mission only if the polynomials meet its boundary states.
        let Some(p) = plan_at(mission, tf).filter(|p| boundary_mismatch(p).is_none()) else {
            return Minimality::NoWitness { tf };
        };
        match witness(&p, hint) {
            Some(w) => hint = Some((w.condition, w.tau)),
            None => return Minimality::NoWitness { tf },
        }
    }
}

/// Minimality evidence for a minimal-time plan: every duration of the grid below `t_f`
/// ([`grid`]) is infeasible by a witness.
pub fn minimality(plan: &Plan) -> Minimality {
    infeasible_below(&plan.mission, plan.tf, true)
}

/// How an independent re-check of a "no plan" answer ended.
#[derive(Clone, Copy, Debug, PartialEq)]
pub enum NoPlanCheck {
    /// The answer is confirmed.
    Confirmed,
    /// The answer could not be confirmed (it may be wrong).
    NotConfirmed,
    /// Not a "no plan" answer: a refusal of the input, an unsupported feature, or a search
    /// that did not converge.
    NotApplicable,
}

/// Interval hover thrust `m g / (4 T_max)` (44) and the bounds of rotor `i`.
fn hover_and_bounds(m: &Mission, i: usize) -> (Iv, Iv, Option<Iv>) {
    let v = &m.vehicle;
    let h = Iv::point(v.mass)
        .mul(Iv::point(v.gravity))
        .div(Iv::point(4.0).mul(Iv::point(v.thrust_max)));
    let lo = Iv::point(m.limits.margin);
    let hi =
        (!m.limits.skip_upper[i]).then(|| Iv::point(1.0).sub(Iv::point(m.limits.loss[i])).sub(lo));
    (h, lo, hi)
}

/// Re-check a "no plan" answer of [`crate::plan()`] for `mission` independently: hover
/// impossible (46) from the vehicle, a boundary thrust or angle from the boundary state, no
/// motion from the states, and "no feasible t_f" by witnesses at the horizon and on the
/// geometric grid below it.
pub fn check_no_plan(mission: &Mission, e: &PlanError) -> NoPlanCheck {
    let ok = |b: bool| {
        if b {
            NoPlanCheck::Confirmed
        } else {
            NoPlanCheck::NotConfirmed
        }
    };
    match *e {
        PlanError::HoverImpossible { .. } => ok((0..4).any(|i| {
            let (h, lo, hi) = hover_and_bounds(mission, i);
            h.hi() < lo.lo() || hi.is_some_and(|hi| h.lo() > hi.hi())
        })),
        PlanError::BoundaryViolation { .. } => ok(boundary_thrust_violated(mission)),
        PlanError::BoundaryAngleViolation { .. } => {
            let g = Iv::point(mission.vehicle.gravity);
            let l = &mission.limits;
            ok([&mission.start, &mission.goal].iter().any(|s| {
                let th = Iv::point(s.x[2]).div(g);
                let ph = Iv::point(s.y[2]).div(g);
                let beyond = |a: Iv, b: Option<f64>| b.is_some_and(|b| a.lo() > b || a.hi() < -b);
                beyond(th, l.pitch_max) || beyond(ph, l.roll_max)
            }))
        }
        PlanError::NoMotion => ok(mission.start == mission.goal
            && mission.start.x[1..] == [0.0; 4]
            && mission.start.y[1..] == [0.0; 4]
            && mission.start.z[1..] == [0.0; 2]
            && mission.start.yaw[1..] == [0.0; 2]),
        PlanError::NoFeasibleTime { .. } | PlanError::CollectiveThrustNotPositive { .. } => {
            ok(infeasible_below(mission, mission.horizon, false) == Minimality::Shown)
        }
        _ => NoPlanCheck::NotApplicable,
    }
}

/// Under 5/9 and the hover model the thrusts at the ends do not depend on `t_f`: (23) from the
/// boundary state, `T_i = (z'' + g)/u1max + (S x''''/(g u2max) - S y''''/(g u3max) + S yaw''/u4max)/2`.
/// `1 / u_kmax` of (7), `k = 1..4`, in interval arithmetic.
fn inverse_input_bounds(v: &crate::Vehicle) -> [Iv; 4] {
    let thrust = Iv::point(v.thrust_max);
    let two_t = Iv::point(2.0).mul(thrust);
    [
        Iv::point(v.mass).div(Iv::point(4.0).mul(thrust)),
        Iv::point(v.inertia[0]).div(Iv::point(v.arm).mul(two_t)),
        Iv::point(v.inertia[1]).div(Iv::point(v.arm).mul(two_t)),
        Iv::point(v.inertia[2]).div(Iv::point(v.yaw_moment).mul(two_t)),
    ]
}

fn boundary_thrust_violated(m: &Mission) -> bool {
    if m.model != Model::Hover || m.degrees != crate::Degrees::D5_9 {
        return false;
    }
    let v = &m.vehicle;
    let g = Iv::point(v.gravity);
    let w = inverse_input_bounds(v);
    [&m.start, &m.goal].iter().any(|s| {
        let n1 = Iv::point(s.z[2]).add(g).mul(w[0]);
        let n2 = Iv::point(s.x[4]).div(g).mul(w[1]);
        let n3 = Iv::point(s.y[4]).div(g).mul(w[2]).neg();
        let n4 = Iv::point(s.yaw[2]).mul(w[3]);
        (0..4).any(|i| {
            let sg = S[i];
            let t = n1.add(
                n2.mul(Iv::point(sg[0]))
                    .add(n3.mul(Iv::point(sg[1])))
                    .add(n4.mul(Iv::point(sg[2])))
                    .mul(Iv::point(0.5)),
            );
            let (_, lo, hi) = hover_and_bounds(m, i);
            t.hi() < lo.lo() || hi.is_some_and(|hi| t.lo() > hi.hi())
        })
    })
}

#[cfg(test)]
mod tests {
    use super::*;

    #[test]
    fn widening_contains_the_exact_sum() {
        // 1 + 2^-60 is not a float: the widened interval must contain it.
        let a = Iv::point(1.0).add(Iv::point(libm::ldexp(1.0, -60)));
        assert!(a.lo() < 1.0 && a.hi() > 1.0 && a.m2 == libm::ldexp(1.0, -60));
        let z = Iv::point(0.0).mul(Iv::point(f64::INFINITY));
        assert!(z.is_nan());
        // 1/3 in double-double: 3 * (1/3) within 1e-30 of 1.
        let third = Iv::point(3.0).recip();
        let one = third.mul(Iv::point(3.0)).sub(Iv::point(1.0));
        assert!(one.lo() <= 0.0 && one.hi() >= 0.0 && one.hi() - one.lo() < 1e-30);
    }

    #[test]
    fn bernstein_hull_contains_values() {
        // (tau - 1/2)^2 + 1e-9 = 0.25 + 1e-9 - tau + tau^2: Bernstein 0.25, -0.25, 0.25 (+1e-9).
        let mut p = IPoly::constant(Iv::point(0.25 + 1e-9));
        p.c[1] = Iv::point(-1.0);
        p.c[2] = Iv::point(1.0);
        p.n = 3;
        let b = p.bernstein();
        assert!(b[1].lo() <= -0.25 + 1e-9 && b[1].hi() >= -0.25 + 1e-9);
        let one = IPoly::constant(Iv::point(1.0));
        match decide(&p, &one, false, 2.0) {
            Verdict::Holds { slack_lo, slack_hi } => {
                assert!(
                    slack_lo > 0.4e-9 && slack_lo <= 1.01e-9 && (1e-9..2e-9).contains(&slack_hi),
                    "{slack_lo} {slack_hi}"
                )
            }
            v => panic!("{v:?}"),
        }
        let q = p.sub(&IPoly::constant(Iv::point(2e-9)));
        match decide(&q, &one, false, 2.0) {
            Verdict::Fails {
                t_from, slack_hi, ..
            } => {
                assert!((t_from - 1.0).abs() < 1e-3 && slack_hi < 0.0)
            }
            v => panic!("{v:?}"),
        }
    }
}
