//! Random missions (both degrees, moving starts and goals with derivatives up to the degree's
//! limit, random vehicles, margins, losses, yaw), and dense evaluation of a plan's pitch and
//! roll (30) from the flat outputs, independent of the generated extrema.
#![allow(dead_code, clippy::needless_range_loop)]

use super::common::{golden, Rng};
use planner::{Degrees, FlatState, Limits, Mission, Plan, Vehicle};

/// A random mission with the x, y derivative scales `[pos, 2.0, 0.5, 0.4, 0.3]` and a random
/// horizon in [30, 200] s.
pub fn random_mission(r: &mut Rng, k: usize) -> Mission {
    random_mission_with(r, k, [2.0, 0.5, 0.4, 0.3], Some((30.0, 200.0)))
}

/// A random mission: degrees alternate with `k`; `xy_scales` bound the start's and goal's x, y
/// derivatives 1..=4; the horizon is drawn from `horizon` (or left at its default).
pub fn random_mission_with(
    r: &mut Rng,
    k: usize,
    xy_scales: [f64; 4],
    horizon: Option<(f64, f64)>,
) -> Mission {
    let degrees = if k.is_multiple_of(2) {
        Degrees::D5_9
    } else {
        Degrees::D3_7
    };
    let mass = r.range(1.0, 3.0);
    let gravity = if r.next() < 0.5 { 9.8 } else { 9.81 };
    let hover = r.range(0.3, 0.6);
    let vehicle = Vehicle {
        mass,
        arm: r.range(0.15, 0.35),
        inertia: [r.range(0.5, 3.0), r.range(0.5, 3.0), r.range(0.8, 4.0)],
        yaw_moment: r.range(0.5, 1.5),
        thrust_max: mass * gravity / (4.0 * hover),
        gravity,
    };
    let kz = degrees.k_z();
    let kxy = degrees.k_xy();
    let state = |r: &mut Rng, pos: f64, moving: bool| {
        let mut s = FlatState::default();
        let scales_xy = [pos, xy_scales[0], xy_scales[1], xy_scales[2], xy_scales[3]];
        let scales_z = [pos * 0.3, 0.8, 0.8];
        let scales_yaw = [1.5, 0.4, 0.2];
        for j in 0..=kxy {
            let on = j == 0 || moving;
            s.x[j] = if on { r.sym(scales_xy[j]) } else { 0.0 };
            s.y[j] = if on { r.sym(scales_xy[j]) } else { 0.0 };
        }
        for j in 0..=kz {
            let on = j == 0 || moving;
            s.z[j] = if on { r.sym(scales_z[j]) } else { 0.0 };
            s.yaw[j] = if on { r.sym(scales_yaw[j]) } else { 0.0 };
        }
        s
    };
    let moving_start = r.next() < 0.7;
    let start = state(r, 10.0, moving_start);
    let moving_goal = r.next() < 0.3;
    let goal = state(r, 30.0, moving_goal);
    let mut loss = [0.0; 4];
    for l in loss.iter_mut() {
        if r.next() < 0.4 {
            *l = r.range(0.0, 0.2);
        }
    }
    let limits = Limits {
        margin: r.range(0.0, 0.15),
        loss,
        ..Limits::default()
    };
    let horizon = match horizon {
        Some((a, b)) => r.range(a, b),
        None => planner::DEFAULT_HORIZON,
    };
    Mission {
        degrees,
        vehicle,
        start,
        goal,
        limits,
        horizon,
        ..Mission::default()
    }
}

/// Dense `(min, max)` of pitch (k = 0) or roll (k = 1) over `[0, t_f]`: a grid of `n`
/// intervals, refined by golden-section search around every local extremum of the grid.
pub fn dense_angle(p: &Plan, k: usize, n: usize) -> (f64, f64) {
    let tf = p.tf;
    let f = |t: f64| {
        let a = p.angles(t);
        if k == 0 {
            a.0
        } else {
            a.1
        }
    };
    let ts: Vec<f64> = (0..=n).map(|i| tf * i as f64 / n as f64).collect();
    let v: Vec<f64> = ts.iter().map(|&t| f(t)).collect();
    let (mut lo, mut hi) = (f64::INFINITY, f64::NEG_INFINITY);
    for i in 0..=n {
        lo = lo.min(v[i]);
        hi = hi.max(v[i]);
        if i > 0 && i < n {
            if v[i] >= v[i - 1] && v[i] >= v[i + 1] {
                hi = hi.max(golden(&f, ts[i - 1], ts[i + 1], true).1);
            }
            if v[i] <= v[i - 1] && v[i] <= v[i + 1] {
                lo = lo.min(golden(&f, ts[i - 1], ts[i + 1], false).1);
            }
        }
    }
    (lo, hi)
}

/// Largest violation of the plan's angle bounds found densely (positive: violated).
pub fn dense_angle_violation(p: &Plan, n: usize) -> f64 {
    let l = &p.mission.limits;
    let mut v = f64::NEG_INFINITY;
    for (k, b) in [l.pitch_max, l.roll_max].into_iter().enumerate() {
        if let Some(b) = b {
            let (lo, hi) = dense_angle(p, k, n);
            v = v.max(hi - b).max(-b - lo);
        }
    }
    v
}
