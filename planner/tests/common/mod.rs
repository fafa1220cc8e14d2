//! Dense evaluation of a plan's thrusts, independent of the generated extrema: the thrusts
//! come from the flat outputs' derivatives through (23), sampled on a fine grid and refined
//! by golden-section search around every local extremum of the grid.
#![allow(dead_code)]

use planner::{Plan, PlanError};

/// Dense extrema of rotor `i`: (min, t_min, max, t_max).
pub fn dense_extrema(p: &Plan, n: usize) -> [(f64, f64, f64, f64); 4] {
    let tf = p.tf;
    let ts: Vec<f64> = (0..=n).map(|k| tf * k as f64 / n as f64).collect();
    let vals: Vec<[f64; 4]> = ts.iter().map(|&t| p.thrust(t)).collect();
    core::array::from_fn(|i| {
        let f = |t: f64| p.thrust(t)[i];
        let mut best = (f64::INFINITY, 0.0, f64::NEG_INFINITY, 0.0);
        for k in 0..=n {
            let v = vals[k][i];
            if v < best.0 {
                best.0 = v;
                best.1 = ts[k];
            }
            if v > best.2 {
                best.2 = v;
                best.3 = ts[k];
            }
            if k > 0 && k < n {
                let (a, b, c) = (vals[k - 1][i], v, vals[k + 1][i]);
                if b >= a && b >= c {
                    let (t, val) = golden(&f, ts[k - 1], ts[k + 1], true);
                    if val > best.2 {
                        best.2 = val;
                        best.3 = t;
                    }
                }
                if b <= a && b <= c {
                    let (t, val) = golden(&f, ts[k - 1], ts[k + 1], false);
                    if val < best.0 {
                        best.0 = val;
                        best.1 = t;
                    }
                }
            }
        }
        best
    })
}

/// Golden-section search for the maximum (`max`) or minimum of `f` on `[a, b]`: `(t, f(t))`.
pub fn golden(f: &dyn Fn(f64) -> f64, mut a: f64, mut b: f64, max: bool) -> (f64, f64) {
    let sgn = if max { -1.0 } else { 1.0 };
    let r = 0.5 * (5f64.sqrt() - 1.0);
    let mut c = b - r * (b - a);
    let mut d = a + r * (b - a);
    let (mut fc, mut fd) = (sgn * f(c), sgn * f(d));
    for _ in 0..80 {
        if fc < fd {
            b = d;
            d = c;
            fd = fc;
            c = b - r * (b - a);
            fc = sgn * f(c);
        } else {
            a = c;
            c = d;
            fc = fd;
            d = a + r * (b - a);
            fd = sgn * f(d);
        }
    }
    let t = 0.5 * (a + b);
    (t, f(t))
}

/// Largest violation of the plan's mission bounds found densely (positive: violated).
pub fn dense_violation(p: &Plan, n: usize) -> f64 {
    let l = &p.mission.limits;
    let e = dense_extrema(p, n);
    let mut v = f64::NEG_INFINITY;
    for (i, ei) in e.iter().enumerate() {
        let (lo, hi) = l.thrust_bounds(i);
        v = v.max(lo - ei.0);
        if !l.skip_upper[i] {
            v = v.max(ei.2 - hi);
        }
    }
    v
}

/// Tiny deterministic generator for reproducible random missions.
pub struct Rng(pub u64);
impl Rng {
    pub fn next(&mut self) -> f64 {
        self.0 ^= self.0 << 13;
        self.0 ^= self.0 >> 7;
        self.0 ^= self.0 << 17;
        (self.0 >> 11) as f64 / (1u64 << 53) as f64
    }
    pub fn range(&mut self, a: f64, b: f64) -> f64 {
        a + (b - a) * self.next()
    }
    pub fn sym(&mut self, a: f64) -> f64 {
        self.range(-a, a)
    }
}

pub fn is_expected_refusal(e: &PlanError) -> bool {
    matches!(
        e,
        PlanError::BoundaryViolation { .. }
            | PlanError::NoFeasibleTime { .. }
            | PlanError::HoverImpossible { .. }
    )
}
