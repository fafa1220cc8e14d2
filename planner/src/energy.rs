//! Minimal-energy and weighted planning (33)-(40).
//!
//! Under the hover model the energy index (34) is a Laurent polynomial in `t_f`:
//! `J(t_f) = sum_{p=0}^{8} e_p t_f^(1-p)` (`e_0 t_f` is the hover part `4 (g/u1max)^2 t_f`),
//! generated from the primitive (38) by planner-gen. With `s = 1/t_f` the objectives are
//!
//! * energy (39): `f(s) = J(s)`,
//! * weighted (40): `f(s) = alpha / s + (1 - alpha) J(s)`, `alpha` in `[0, 1]`,
//!
//! and `s^2 f'(s) = -alpha + (1 - alpha) sum_p (p - 1) e_p s^p` is a polynomial of degree 8.
//!
//! **Method (global over the feasible set).** The feasible set of `s` lies in
//! `[1/horizon, s*]`, `s*` the minimal-time answer (everything above it is certified
//! infeasible). The real roots of `s^2 f'` in that interval (the derivative ladder: closed-form
//! quartic, then bracketed safeguarded Newton up to degree 8, see the generated `ladder`)
//! split it into at most nine pieces on which `f` is monotone. On a piece where `f` increases
//! with `s` the best feasible point is the smallest feasible `s` of the piece, found by the
//! certified upward search of `feasible_set`; where it decreases, the largest, by the downward
//! search. Pieces are visited in the order of their lower bound (`f` at the piece's better
//! end) and skipped once that bound is no better than the best point found, so the answer is
//! the global minimum of `f` over the feasible `t_f`, up to the searches' certified precision.

use core::fmt;

use crate::build::energy_coeffs;
use crate::error::{Constraint, PlanError};
use crate::feasible_set::{self, At};
use crate::kernel::{with_pair, DegreePair, PairFn, NE};
use crate::plan::Plan;
use crate::poly::ladder::unit_roots_octic;
use crate::search::Walk;
use crate::{validate, Degrees, Mission};

/// A mission's energy index (34) as a function of `t_f` (hover model), from the generated
/// primitive (38).
///
/// ```
/// use planner::{Degrees, EnergyIndex, Mission};
/// let j = EnergyIndex::new(&Mission::table_i(Degrees::D5_9)).unwrap();
/// assert!((j.at(7.39) - 11.3833).abs() < 1e-4); // paper section V-C
/// ```
#[derive(Clone, Copy, Debug, PartialEq)]
pub struct EnergyIndex {
    e: [f64; NE],
    degrees: Degrees,
}

impl EnergyIndex {
    /// Validate `mission` (input checks only: the bounds do not matter here) and prepare `J`.
    pub fn new(mission: &Mission) -> Result<Self, PlanError> {
        input_checks(mission)?;
        struct Coeffs<'a>(&'a Mission);
        impl PairFn for Coeffs<'_> {
            type Output = [f64; NE];
            fn call<K: DegreePair>(self) -> [f64; NE] {
                energy_coeffs::<K>(self.0)
            }
        }
        Ok(EnergyIndex {
            e: with_pair(mission.degrees, Coeffs(mission)),
            degrees: mission.degrees,
        })
    }

    /// `J(t_f) = E(t_f) - E(t_0)` (37).
    pub fn at(&self, tf: f64) -> f64 {
        struct At<'a>(&'a [f64; NE], f64);
        impl PairFn for At<'_> {
            type Output = f64;
            fn call<K: DegreePair>(self) -> f64 {
                K::energy_at(self.0, self.1)
            }
        }
        with_pair(self.degrees, At(&self.e, tf))
    }

    /// The Laurent coefficients: `J(t_f) = sum_p coeffs[p] t_f^(1-p)`.
    pub fn coeffs(&self) -> &[f64; NE] {
        &self.e
    }
}

/// The checks of `validate::mission` that concern the input itself: hover and boundary-thrust
/// refusals (which come last) are constraints, not input errors, for the unconstrained query.
fn input_checks(m: &Mission) -> Result<(), PlanError> {
    match validate::mission(m) {
        Ok(())
        | Err(PlanError::HoverImpossible { .. })
        | Err(PlanError::BoundaryViolation { .. }) => {
            validate::hover_model_only(m, "the energy optimum under the small-angle model (5)")
        }
        Err(e) => Err(e),
    }
}

/// `f(s) = alpha / s + (1 - alpha) J(s)`.
#[inline]
fn objective<K: DegreePair>(e: &[f64; NE], alpha: f64, s: f64) -> f64 {
    let tf = 1.0 / s;
    let j = K::energy_at(e, tf);
    if alpha == 0.0 {
        j
    } else {
        alpha * tf + (1.0 - alpha) * j
    }
}

/// Whether `D` (degree 8, coefficients of magnitude at most 1) certainly has no root on
/// `[0, 1]`: its Bernstein coefficients `b_i = sum_{j <= i} C(i, j) / C(8, j) d_j` bound it
/// from both sides there (`min b_i <= D <= max b_i`), so if all of them are clearly of one
/// sign (beyond 1e-12, far above the rounding of the conversion) `D` is too. Most missions'
/// objectives are monotone over the feasible stretch, and this skips the derivative ladder.
fn no_root_on_unit(d: &[f64; NE]) -> bool {
    // C(8, j).
    const C8: [f64; NE] = [1.0, 8.0, 28.0, 56.0, 70.0, 56.0, 28.0, 8.0, 1.0];
    let mut a = [0.0; NE];
    for j in 0..NE {
        a[j] = d[j] / C8[j];
    }
    // b_i = sum_j C(i, j) a_j: the rows of Pascal's triangle, built in place.
    let (mut pos, mut neg) = (true, true);
    let mut row = [0.0; NE];
    row[0] = 1.0;
    for i in 0..NE {
        // Loops over the whole row with a guard: bounds LLVM can prove (no panic path).
        for j in (1..NE).rev() {
            if j <= i {
                row[j] += row[j - 1];
            }
        }
        let mut b = 0.0;
        for j in 0..NE {
            if j <= i {
                b += row[j] * a[j];
            }
        }
        pos &= b > 1e-12;
        neg &= b < -1e-12;
        if !pos && !neg {
            return false;
        }
    }
    true
}

/// The roots of `s^2 f'(s)` in `(lo, hi)`, ascending, with their count (candidates of the
/// ladder: every real root is among them; extra points only split a monotone piece).
fn stationary_points(e: &[f64; NE], alpha: f64, lo: f64, hi: f64) -> ([f64; 8], usize) {
    // d(s) = -alpha + (1 - alpha) sum_p (p - 1) e_p s^p.
    let mut d = [0.0; NE];
    for (p, dp) in d.iter_mut().enumerate() {
        *dp = (1.0 - alpha) * (p as f64 - 1.0) * e[p];
    }
    d[0] -= alpha;
    // D(sigma) = d(lo + sigma (hi - lo)), sigma in [0, 1].
    for i in 0..NE - 1 {
        for j in (i..NE - 1).rev() {
            d[j] += lo * d[j + 1];
        }
    }
    let h = hi - lo;
    let mut f = 1.0;
    let mut mag: f64 = 0.0;
    for dp in d.iter_mut() {
        *dp *= f;
        f *= h;
        // (Not `f64::max`: its NaN rule costs a compare and a blend; NaN is skipped alike.)
        if dp.abs() > mag {
            mag = dp.abs();
        }
    }
    let mut out = [0.0; 8];
    let mut n = 0;
    if mag == 0.0 {
        return (out, 0);
    }
    for dp in d.iter_mut() {
        *dp /= mag;
    }
    if no_root_on_unit(&d) {
        return (out, 0);
    }
    // At most 8 candidates; the previous one is carried, not indexed (no panic path).
    let mut last = f64::NEG_INFINITY;
    for r in unit_roots_octic(&d) {
        let x = lo + r * h;
        if r > 0.0 && r < 1.0 && (n == 0 || x > last) {
            if let Some(slot) = out.get_mut(n) {
                *slot = x;
                last = x;
                n += 1;
            }
        }
    }
    (out, n)
}

/// Global minimum of the weighted objective (40) (`alpha = 0`: energy (39)) over the
/// feasible `t_f`: see the module's method.
pub(crate) fn plan<K: DegreePair>(m: &Mission, alpha: f64) -> Result<Plan, PlanError> {
    crate::angles::check_boundary(m)?;
    let f = feasible_set::prepare::<K>(m);
    let (top, top_eval) = feasible_set::largest_feasible::<K>(m, &f)?;
    let lo = 1.0 / m.horizon;
    let e = energy_coeffs::<K>(m);
    let mut best = (objective::<K>(&e, alpha, top), top, top_eval);
    if top > lo {
        let (c, n) = stationary_points(&e, alpha, lo, top);
        // Pieces [pts[k], pts[k+1]] with their lower bound and search direction.
        let n = n.min(c.len());
        let mut pts = [0.0; 10];
        pts[0] = lo;
        for (i, &ci) in c.iter().enumerate() {
            if i < n {
                pts[i + 1] = ci;
            }
        }
        pts[n + 1] = top;
        let pieces = n + 1;
        let mut bound = [0.0; 9];
        let mut up = [false; 9];
        let mut done = [false; 9];
        for k in 0..pieces {
            let (fa, fb) = (
                objective::<K>(&e, alpha, pts[k]),
                objective::<K>(&e, alpha, pts[k + 1]),
            );
            up[k] = fa <= fb;
            bound[k] = if up[k] { fa } else { fb };
        }
        // (Indices through iterators and `get`: no panic path.)
        for _ in 0..pieces {
            let mut next: Option<(usize, f64)> = None;
            for (i, (&bi, &di)) in bound.iter().zip(done.iter()).enumerate().take(pieces) {
                let better = match next {
                    None => true,
                    Some((_, bk)) => bi < bk,
                };
                if !di && better {
                    next = Some((i, bi));
                }
            }
            let Some((k, bk)) = next else {
                break;
            };
            let (Some(dk), Some(&upk), Some(&pa), Some(&pb)) =
                (done.get_mut(k), up.get(k), pts.get(k), pts.get(k + 1))
            else {
                break;
            };
            *dk = true;
            if bk >= best.0 {
                break;
            }
            let mut at = At::new();
            let found = if upk {
                feasible_set::search_up::<K>(&f, pa, pb, &mut at)
            } else {
                feasible_set::search_down::<K>(&f, pb, pa, &mut at)
            };
            match found {
                Walk::Found(s) => {
                    let v = objective::<K>(&e, alpha, s);
                    if v < best.0 {
                        best = (v, s, at.take_eval(&f));
                    }
                }
                Walk::Empty => {}
                Walk::Budget(s) => return Err(PlanError::NotConverged { tf: 1.0 / s }),
            }
        }
    }
    // `e` is `energy_coeffs` of `m`: the plan's `J` from it (not computed again).
    Ok(feasible_set::assemble_energy::<K>(m, best.1, &best.2, &e))
}

/// A constraint that a plan violates, and by how much.
#[derive(Clone, Copy, Debug, PartialEq)]
pub struct Violation {
    /// The constraint (the most violated one).
    pub constraint: Constraint,
    /// When its extremum occurs, s.
    pub time: f64,
    /// The extremum (normalised thrust, or angle in rad).
    pub value: f64,
    /// The bound it crosses.
    pub bound: f64,
    /// `|value - bound|`, > 0.
    pub excess: f64,
}

/// The unconstrained minimum of the energy index (34) over `t_f` in `(0, horizon]`, and
/// whether the mission's bounds hold there.
#[derive(Clone, Copy, Debug, PartialEq)]
pub struct EnergyOptimum {
    /// The minimising `t_f`, s.
    pub tf: f64,
    /// `J` there.
    pub energy: f64,
    /// The trajectory at `tf` (bounds not enforced; `binding` is the worst constraint).
    pub plan: Plan,
    /// The most violated bound at `tf`, if any.
    pub violation: Option<Violation>,
}

impl fmt::Display for EnergyOptimum {
    fn fmt(&self, f: &mut fmt::Formatter<'_>) -> fmt::Result {
        write!(
            f,
            "unconstrained minimal energy: t_f = {:.4} s, J = {:.4}",
            self.tf, self.energy
        )?;
        match &self.violation {
            None => write!(f, " (every bound holds)"),
            Some(v) => write!(
                f,
                "; infeasible: the {} is exceeded by {:.4} ({:.4} against {} at t = {:.3} s)",
                v.constraint, v.excess, v.value, v.bound, v.time
            ),
        }
    }
}

/// The unconstrained minimal-energy `t_f` (paper §V-C, (39) without constraints): the global
/// minimum of `J(t_f)` over `(0, horizon]`, from the real roots of `dJ/dt_f` (a polynomial
/// after multiplying by `t_f^8`), with a readable account of the bound it violates, if any.
///
/// ```
/// use planner::{unconstrained_energy_optimum, Degrees, Mission};
/// let o = unconstrained_energy_optimum(&Mission::table_i(Degrees::D5_9)).unwrap();
/// assert!((o.tf - 5.9637).abs() < 1e-4 && (o.energy - 10.2393).abs() < 1e-4);
/// assert!(o.violation.is_some()); // faster than the minimal time 6.9622 s
/// ```
pub fn unconstrained_energy_optimum(mission: &Mission) -> Result<EnergyOptimum, PlanError> {
    input_checks(mission)?;
    if !crate::features::ENERGY {
        return Err(crate::features::energy_disabled());
    }
    struct Unconstrained<'a>(&'a Mission);
    impl PairFn for Unconstrained<'_> {
        type Output = Result<EnergyOptimum, PlanError>;
        fn call<K: DegreePair>(self) -> Self::Output {
            unconstrained::<K>(self.0)
        }
    }
    with_pair(mission.degrees, Unconstrained(mission))
}

fn unconstrained<K: DegreePair>(m: &Mission) -> Result<EnergyOptimum, PlanError> {
    let e = energy_coeffs::<K>(m);
    // s^2 J'(s) = sum_p (p - 1) e_p s^p: -e_0 at s = 0, and its leading coefficient
    // (p - 1) e_p > 0 (e_p is the integral of a square) when J depends on s at all.
    let top = (2..NE).rev().find(|&p| e[p] != 0.0);
    let Some(top) = top else {
        return Err(PlanError::NoMotion);
    };
    let lead = (top as f64 - 1.0) * e[top];
    let mut cauchy: f64 = 0.0;
    for (p, &ep) in e.iter().enumerate().take(top) {
        cauchy = cauchy.max(((p as f64 - 1.0) * ep / lead).abs());
    }
    let lo = 1.0 / m.horizon;
    let hi = (1.0 + cauchy).max(2.0 * lo);
    let (c, n) = stationary_points(&e, 0.0, lo, hi);
    let mut best = (objective::<K>(&e, 0.0, lo), lo);
    for &s in &c[..n] {
        let v = objective::<K>(&e, 0.0, s);
        if v < best.0 {
            best = (v, s);
        }
    }
    let f = feasible_set::prepare::<K>(m);
    let ev = feasible_set::eval::<K>(&f, best.1);
    let plan = feasible_set::assemble_energy::<K>(m, best.1, &ev, &e);
    let b = &plan.binding;
    let violation = {
        let w = &ev.worst;
        (w.violation > 0.0).then_some(Violation {
            constraint: b.constraint,
            time: b.time,
            value: b.value,
            bound: b.bound,
            excess: w.violation,
        })
    };
    Ok(EnergyOptimum {
        tf: plan.tf,
        energy: plan.energy,
        plan,
        violation,
    })
}
