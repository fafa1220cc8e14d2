//! The feasible set of `s = 1/t_f` under every constraint of (32)/(47): thrusts and, when
//! bounded, pitch and roll; and certified searches inside it.
//!
//! Every constraint has the form `g(tau, s) = sum_{j,p} a[j][p] tau^j s^p <= 0` with `p <= 4`
//! (thrusts: `T_i - (1 - delta_i - rho)` and `rho - T_i`; angles: `s^2 theta* - theta_bar s^2`
//! and the mirrors, see `angles`). At a given `s` the exact extrema over `tau` tell whether `s`
//! is feasible; when it is not, each violated constraint has a witness `tau*` (where its
//! extremum is) and the quartic `q(s') = g(tau*, s')` is positive at `s`, so every `s'` between
//! `s` and the nearest root of `q` (in the direction searched) is infeasible as well. The
//! searches step from root to root and so never step over a feasible `s`:
//!
//! * [`search_down`]: the largest feasible `s` in `[lo, hi]`, walking down from `hi`;
//! * [`search_up`]: the smallest feasible `s` in `[lo, hi]`, walking up from `lo`.
//!
//! As in `min_time`, the steps aim at bounds tightened by `TIGHTEN` and a point counts as
//! feasible against the true bounds, so a returned `s` holds them exactly in floating point.
//! Residual risk, as there: a feasible stretch narrower than the rounding of one quartic root.

use crate::angles::{self, AngleCoeffs, AngleKernel};
use crate::build;
use crate::energy::EnergyKernel;
use crate::error::{Constraint, PlanError, Side};
use crate::generated::{unit_roots_quartic, Extremum};
use crate::kernel::{Kernel, ThrustCoeffs, NS};
use crate::min_time::{self, Prepared, Sweep, MAX_ITER, TIGHTEN};
use crate::plan::{Binding, Plan};
use crate::Mission;

/// A mission's prepared constraints: thrusts, and pitch and roll.
pub(crate) struct Feasible<const NT: usize, const NA: usize> {
    /// Thrust constraints (29)/(47).
    pub p: Prepared<NT>,
    /// Pitch and roll (30).
    pub a: AngleCoeffs<NA>,
    /// `[pitch_max, roll_max]`, `+inf` when unbounded.
    pub amax: [f64; 2],
}

impl<const NT: usize, const NA: usize> Feasible<NT, NA> {
    fn angles_bounded(&self) -> bool {
        self.amax[0].is_finite() || self.amax[1].is_finite()
    }
}

/// Every kernel the feasible set needs.
pub(crate) trait FullKernel<const NT: usize, const NA: usize>:
    Kernel<NT> + AngleKernel<NA> + EnergyKernel
{
}
impl<K: Kernel<NT> + AngleKernel<NA> + EnergyKernel, const NT: usize, const NA: usize>
    FullKernel<NT, NA> for K
{
}

pub(crate) fn prepare<K: FullKernel<NT, NA>, const NT: usize, const NA: usize>(
    m: &Mission,
) -> Feasible<NT, NA> {
    Feasible {
        p: build::prepare::<K, NT>(m),
        a: K::angle_coeffs(&m.start, &m.goal, &build::weights(m)),
        amax: angles::bounds(m),
    }
}

const NONE: Extremum = Extremum {
    min: 0.0,
    at_min: 0.0,
    max: 0.0,
    at_max: 0.0,
};

/// The exact extrema at one `s`: thrusts, and the angles that are bounded.
pub(crate) struct Eval {
    pub thrust: [Extremum; 4],
    pub angle: [Extremum; 2],
}

pub(crate) fn eval<K: FullKernel<NT, NA>, const NT: usize, const NA: usize>(
    f: &Feasible<NT, NA>,
    s: f64,
) -> Eval {
    let thrust = min_time::all_extrema::<K, NT>(&f.p, s);
    let angle = if f.angles_bounded() {
        let t = K::angle_at(&f.a, s);
        let e = |k: usize| {
            if f.amax[k].is_finite() {
                K::angle_extrema(&t[k])
            } else {
                NONE
            }
        };
        [e(0), e(1)]
    } else {
        [NONE; 2]
    };
    Eval { thrust, angle }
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

pub(crate) fn worst<const NT: usize, const NA: usize>(f: &Feasible<NT, NA>, e: &Eval) -> Worst {
    let (constraint, violation, tau) = min_time::worst(f.p.lower, &f.p.upper, &e.thrust);
    let (value, bound) = match constraint {
        Constraint::Thrust { rotor, side } => {
            let x = &e.thrust[rotor as usize];
            match side {
                Side::Lower => (x.min, f.p.lower),
                Side::Upper => (x.max, f.p.upper[rotor as usize]),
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
    for k in 0..2 {
        let b = f.amax[k];
        if !b.is_finite() {
            continue;
        }
        let x = &e.angle[k];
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

/// `sign * (T_i(tau, s) - bound)` in powers of `s`.
fn thrust_witness<const NT: usize>(
    c: &ThrustCoeffs<NT>,
    i: usize,
    tau: f64,
    bound: f64,
    sign: f64,
) -> [f64; NS] {
    let mut q = [0.0; NS];
    for (p, qp) in q.iter_mut().enumerate() {
        let mut acc = 0.0;
        for j in (0..NT).rev() {
            acc = acc * tau + c[i][j][p];
        }
        *qp = sign * acc;
    }
    q[0] -= sign * bound;
    q
}

/// `sign * s^2 theta*(tau, s) - bound s^2` in powers of `s` (angle `k`).
fn angle_witness<const NA: usize>(
    a: &AngleCoeffs<NA>,
    k: usize,
    tau: f64,
    bound: f64,
    sign: f64,
) -> [f64; NS] {
    let mut q = [0.0; NS];
    for (p, qp) in q.iter_mut().enumerate() {
        let mut acc = 0.0;
        for j in (0..NA).rev() {
            acc = acc * tau + a[k][j][p];
        }
        *qp = sign * acc;
    }
    q[2] -= bound;
    q
}

fn horner(q: &[f64; NS], x: f64) -> f64 {
    (((q[4] * x + q[3]) * x + q[2]) * x + q[1]) * x + q[0]
}

/// One Newton step on `a` from `r`, kept only if it stays in `[0, 1]` and lowers `|a|`.
fn newton_toward(a: &[f64; NS], r: f64) -> f64 {
    let f = horner(a, r);
    let d = ((4.0 * a[4] * r + 3.0 * a[3]) * r + 2.0 * a[2]) * r + a[1];
    let n = r - f / d;
    if n.is_finite() && (0.0..=1.0).contains(&n) && horner(a, n).abs() < f.abs() {
        n
    } else {
        r
    }
}

/// Given `q(s) > 0`: the root of `q` nearest to `s` on the way to `end` (either side of
/// `s`), or `None` if `q > 0` all the way to `end`. Candidates that are no roots (complex real
/// parts) are taken only where `q` is within rounding of 0, which only shortens the step.
fn nearest_root(q: &[f64; NS], s: f64, end: f64) -> Option<f64> {
    let h = end - s;
    // Taylor shift to s, then scale: Q(sigma) = q(s + sigma h), sigma in [0, 1].
    let mut c = *q;
    for i in 0..NS - 1 {
        for j in (i..NS - 1).rev() {
            c[j] += s * c[j + 1];
        }
    }
    let mut a = [0.0; NS];
    let mut f = 1.0;
    let mut mag: f64 = 0.0;
    for p in 0..NS {
        a[p] = c[p] * f;
        mag = mag.max(a[p].abs());
        f *= h;
    }
    let tol = 1e-9 * mag;
    let mut best = f64::INFINITY;
    for r in unit_roots_quartic(&a) {
        // A root that rounding put at (or clamped to) 0 is the current point: kept, it gives
        // the minimal step below.
        if r >= 0.0 && r < best && horner(&a, r) <= tol {
            best = r;
        }
    }
    if best > 1.0 {
        return None;
    }
    // Two guarded Newton steps on Q itself: a root next to the current point, which the
    // closed form may round onto 0, is resolved to its own (tiny) distance.
    let best = newton_toward(&a, best);
    let best = newton_toward(&a, best);
    // Never stay on the current point.
    let best = if best < 1e-15 { 1e-15 } else { best };
    Some(s + best * h)
}

/// Outcome of a search.
pub(crate) enum Search {
    /// The feasible `s` found.
    Found(f64),
    /// Certified: no feasible `s` in the interval.
    Empty,
    /// Budget exhausted at this `s`.
    Budget(f64),
}

/// Step from `s` towards `end` past every violated constraint's certified-infeasible stretch:
/// the farthest of the nearest witness roots, or `None` when one of them reaches `end`.
fn witness_step<const NT: usize, const NA: usize>(
    f: &Feasible<NT, NA>,
    e: &Eval,
    s: f64,
    end: f64,
) -> Option<f64> {
    let down = end < s;
    let mut next = s;
    let mut take = |r: Option<f64>| -> bool {
        match r {
            Some(r) => {
                if (down && r < next) || (!down && r > next) {
                    next = r;
                }
                true
            }
            None => false,
        }
    };
    // Witnesses of the constraints violated against the true bounds, aimed at the tightened
    // ones: each quartic is then clearly positive at `s`.
    for (i, x) in e.thrust.iter().enumerate() {
        if x.max > f.p.upper[i] {
            let q = thrust_witness(&f.p.c, i, x.at_max, f.p.upper[i] - TIGHTEN, 1.0);
            if !take(nearest_root(&q, s, end)) {
                return None;
            }
        }
        if x.min < f.p.lower {
            let q = thrust_witness(&f.p.c, i, x.at_min, f.p.lower + TIGHTEN, -1.0);
            if !take(nearest_root(&q, s, end)) {
                return None;
            }
        }
    }
    for k in 0..2 {
        let b = f.amax[k];
        if !b.is_finite() {
            continue;
        }
        let x = &e.angle[k];
        if x.max > b {
            let q = angle_witness(&f.a, k, x.at_max, b - TIGHTEN, 1.0);
            if !take(nearest_root(&q, s, end)) {
                return None;
            }
        }
        if x.min < -b {
            let q = angle_witness(&f.a, k, x.at_min, b - TIGHTEN, -1.0);
            if !take(nearest_root(&q, s, end)) {
                return None;
            }
        }
    }
    if next == s {
        // Violated against the true bounds but not the tightened ones: rounding only.
        next = if down {
            s * (1.0 - 1e-15)
        } else {
            s * (1.0 + 1e-15)
        };
    }
    Some(next)
}

fn search<K: FullKernel<NT, NA>, const NT: usize, const NA: usize>(
    f: &Feasible<NT, NA>,
    from: f64,
    end: f64,
    budget: usize,
) -> Search {
    let down = end < from;
    let mut s = from;
    for _ in 0..budget {
        if s.is_nan() || (down && s < end) || (!down && s > end) {
            return Search::Empty;
        }
        let e = eval::<K, NT, NA>(f, s);
        let w = worst(f, &e);
        #[cfg(feature = "trace")]
        {
            extern crate std;
            std::eprintln!(
                "search s = {s:.15e} tf = {:.12} v = {:e} {:?}",
                1.0 / s,
                w.violation,
                w.constraint
            );
        }
        if w.violation <= 0.0 {
            return Search::Found(s);
        }
        match witness_step(f, &e, s, end) {
            Some(n) => s = n,
            None => return Search::Empty,
        }
    }
    Search::Budget(s)
}

/// The largest feasible `s` in `[lo, hi]`.
pub(crate) fn search_down<K: FullKernel<NT, NA>, const NT: usize, const NA: usize>(
    f: &Feasible<NT, NA>,
    hi: f64,
    lo: f64,
) -> Search {
    search::<K, NT, NA>(f, hi, lo, MAX_ITER)
}

/// The smallest feasible `s` in `[lo, hi]`.
pub(crate) fn search_up<K: FullKernel<NT, NA>, const NT: usize, const NA: usize>(
    f: &Feasible<NT, NA>,
    lo: f64,
    hi: f64,
) -> Search {
    search::<K, NT, NA>(f, lo, hi, MAX_ITER)
}

fn no_feasible<K: FullKernel<NT, NA>, const NT: usize, const NA: usize>(
    m: &Mission,
    f: &Feasible<NT, NA>,
) -> PlanError {
    let e = eval::<K, NT, NA>(f, 1.0 / m.horizon);
    let w = worst(f, &e);
    PlanError::NoFeasibleTime {
        horizon: m.horizon,
        constraint: w.constraint,
        violation: w.violation,
    }
}

/// The largest feasible `s` (the minimal time): the thrust-only sweep of `min_time` certifies
/// everything above its answer infeasible; from there the search walks down under every
/// constraint.
pub(crate) fn largest_feasible<K: FullKernel<NT, NA>, const NT: usize, const NA: usize>(
    m: &Mission,
    f: &Feasible<NT, NA>,
) -> Result<f64, PlanError> {
    let s_min = 1.0 / m.horizon;
    let top = match min_time::sweep::<K, NT>(&f.p, s_min, MAX_ITER) {
        Sweep::Feasible(s, _) => s,
        Sweep::NoMotion => return Err(PlanError::NoMotion),
        Sweep::Infeasible => return Err(no_feasible::<K, NT, NA>(m, f)),
        Sweep::Budget(s) => return Err(PlanError::NotConverged { tf: 1.0 / s }),
    };
    if !f.angles_bounded() {
        return Ok(top);
    }
    match search_down::<K, NT, NA>(f, top, s_min) {
        Search::Found(s) => Ok(s),
        Search::Empty => Err(no_feasible::<K, NT, NA>(m, f)),
        Search::Budget(s) => Err(PlanError::NotConverged { tf: 1.0 / s }),
    }
}

/// Minimal time under thrust and angle bounds (32)/(47).
pub(crate) fn min_time<K: FullKernel<NT, NA>, const NT: usize, const NA: usize>(
    m: &Mission,
) -> Result<Plan, PlanError> {
    angles::check_boundary(m)?;
    let f = prepare::<K, NT, NA>(m);
    let s = largest_feasible::<K, NT, NA>(m, &f)?;
    Ok(assemble::<K, NT, NA>(m, &f, s))
}

/// The plan at `s`, with the binding (closest) constraint among thrusts and bounded angles,
/// and the generated energy index `J(t_f)`.
pub(crate) fn assemble<K: FullKernel<NT, NA>, const NT: usize, const NA: usize>(
    m: &Mission,
    f: &Feasible<NT, NA>,
    s: f64,
) -> Plan {
    let mut plan = build::assemble::<K, NT>(m, &f.p, s);
    let e = eval::<K, NT, NA>(f, s);
    let w = worst(f, &e);
    plan.binding = Binding {
        constraint: w.constraint,
        time: w.tau * plan.tf,
        value: w.value,
        bound: w.bound,
    };
    plan.energy = crate::energy::energy_of::<K>(m, plan.tf);
    plan
}

/// The plan at `s`, bounds not enforced.
pub(crate) fn at<K: FullKernel<NT, NA>, const NT: usize, const NA: usize>(
    m: &Mission,
    s: f64,
) -> Plan {
    let f = prepare::<K, NT, NA>(m);
    assemble::<K, NT, NA>(m, &f, s)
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
}
