//! Regression tests of the t_f searches (issue 13, items 1-4): each guards against one wrong
//! answer found by random validation, and each failed before its fix.

mod common;
#[path = "common/missions.rs"]
mod missions;
use common::dense_violation;
use missions::dense_angle_violation;
use planner::verify::certify;
use planner::{
    evaluate_at, plan, Constraint, Degrees, FlatState, Mission, Model, Objective, Plan, Side,
};

/// Dense check of every bound of the plan's mission (thrusts and bounded angles).
fn violation(p: &Plan) -> f64 {
    dense_violation(p, 4000).max(dense_angle_violation(p, 4000))
}

/// The plan keeps its bounds (to 1e-10) and a slightly shorter duration does not.
fn assert_minimal(p: &Plan, what: &str) {
    let v = violation(p);
    assert!(v <= 1e-10, "{what}: t_f {} violates a bound by {v:e}", p.tf);
    let shorter = evaluate_at(&p.mission, p.tf * (1.0 - 1e-5)).unwrap();
    let v = violation(&shorter);
    assert!(
        v > 0.0,
        "{what}: t_f {} is not minimal ({v:e} at 0.99999 t_f)",
        p.tf
    );
}

/// `J = int_0^tf sum_i T_i^2 dt` (34) by composite Simpson on the plan's own thrusts.
fn energy_by_quadrature(p: &Plan) -> f64 {
    let n = 4000;
    let h = p.tf / n as f64;
    let mut j = 0.0;
    for k in 0..=n {
        let w = if k == 0 || k == n {
            1.0
        } else if k % 2 == 1 {
            4.0
        } else {
            2.0
        };
        j += w * p.thrust(k as f64 * h).iter().map(|t| t * t).sum::<f64>();
    }
    j * h / 3.0
}

/// Item 1: a feasible mission whose search ended "out of iteration budget" within 4e-10 of
/// its minimum 13.4347243569 s.
#[test]
fn feasible_mission_is_not_refused_for_the_iteration_budget() {
    let mut goal = FlatState::at_rest(20.0, 30.0, 4.0, 0.0);
    goal.x = [20.0, 30.0, 10.0, 5.0, 2.0];
    goal.y = [30.0, -20.0, 5.0, 1.0, 1.0];
    goal.z = [4.0, 10.0, 2.0];
    let p = plan(&Mission::rest_to_rest(goal)).unwrap();
    assert!((p.tf - 13.4347243569).abs() < 1e-9, "{}", p.tf);
    assert_minimal(&p, "item 1");
}

fn small_angle_descent(z2: f64, margin: f64) -> Mission {
    let mut m = Mission::rest_to_rest(FlatState::at_rest(20.0, 0.0, 4.0, 0.0));
    m.model = Model::SmallAngle;
    m.goal.z[2] = z2;
    m.limits.margin = margin;
    m
}

/// Item 1 under model (5): goal z'' near -g (g = 9.8) converges (no "iteration budget").
#[test]
fn small_angle_search_converges_as_goal_acceleration_nears_minus_g() {
    for k in 0..=80 {
        let z2 = -9.0 - 0.79 * k as f64 / 80.0;
        for x in [20.0, 3.0, 0.5] {
            let mut m = small_angle_descent(z2, 0.0);
            m.goal.x[0] = x;
            m.start.y[1] = 0.3;
            let p = plan(&m).unwrap_or_else(|e| panic!("z'' = {z2}, x = {x}: {e}"));
            assert!(p.tf.is_finite() && p.tf > 0.0);
        }
    }
}

/// Item 2: under model (5), with `z'' -> -g` at the goal, the plan kept its lower bound only
/// by its reported extrema (rotor 3 went to -3.05e-4 with margin 0). `P_i / D^3` in powers of
/// `tau` and the pieces expanded about the start both lose their digits near the goal where
/// `D` is small; the planner evaluates the extrema from the expansion about the nearer end.
/// Checked by the verifier (double-double ball arithmetic on the plan's coefficients): an `f64`
/// evaluation of the plan near the goal is itself off by ~1e-8 here.
#[test]
fn small_angle_plan_keeps_its_lower_bound_as_collective_thrust_nears_zero() {
    for z2 in [-9.70, -9.75, -9.78, -9.79, -9.795] {
        let p = plan(&small_angle_descent(z2, 0.0)).unwrap();
        let cert = planner::verify::certify(&p);
        assert!(
            cert.violation().is_none(),
            "z'' = {z2}: t_f {}: {:?}",
            p.tf,
            cert.violation()
        );
        // The lower bound (margin 0) binds: the lowest reported thrust is just above it.
        let lowest = p
            .extrema
            .iter()
            .map(|e| e.min)
            .fold(f64::INFINITY, f64::min);
        assert!(
            (0.0..1e-3).contains(&lowest),
            "z'' = {z2}: lowest thrust {lowest}"
        );
    }
}

/// Item 3: pitch/roll bounds with tiny moves (a negative "violation" at 1e-10 m, t_f 12 times
/// the minimum at 1.778e-7 m); every distance from 1e-12 m to 1e3 m.
#[test]
fn angle_bounds_give_the_minimum_for_tiny_moves() {
    let mut dists = vec![1e-10, 1.778e-7];
    dists.extend((0..=75).map(|k| 10f64.powf(-12.0 + 15.0 * k as f64 / 75.0)));
    for d in dists {
        for (pitch, roll) in [(Some(0.1), None), (Some(0.3), Some(0.05))] {
            let mut m = Mission::rest_to_rest(FlatState::at_rest(d, 0.5 * d, 0.0, 0.0));
            m.limits.pitch_max = pitch;
            m.limits.roll_max = roll;
            let p = plan(&m).unwrap_or_else(|e| panic!("goal.x = {d:e}: {e}"));
            assert_minimal(&p, &format!("goal.x = {d:e}"));
        }
    }
}

/// `m` translated by `off` in every position (x, y, z, yaw).
fn translated(m: &Mission, off: f64) -> Mission {
    let mut t = *m;
    for s in [&mut t.start, &mut t.goal] {
        s.x[0] += off;
        s.y[0] += off;
        s.z[0] += off;
        s.yaw[0] += off;
    }
    t
}

/// Item 4: the same move gives the same plan anywhere (the dynamics are translation
/// invariant): z from 20 to 19.999999, and at 1e6 m.
#[test]
fn plans_do_not_depend_on_where_the_move_happens() {
    // (1e6 m is the end of the documented range of positions.)
    for (start, goal) in [(20.0, 19.999999), (1e6, 1e6 - 1e-6), (-3e5, -3e5 + 2e-7)] {
        for model in [Model::Hover, Model::SmallAngle] {
            let mut m = Mission::rest_to_rest(FlatState::at_rest(0.0, 0.0, start, 0.0));
            m.start.z[0] = start;
            m.goal.z[0] = goal;
            m.model = model;
            let p = plan(&m).unwrap();
            let v = violation(&p);
            assert!(v <= 1e-12, "z {start} -> {goal}: violation {v:e}");
            // The same move, exactly (Sterbenz), from the origin.
            let mut at0 = m;
            at0.start.z[0] = 0.0;
            at0.goal.z[0] = goal - start;
            let q = plan(&at0).unwrap();
            assert!(
                (p.tf - q.tf).abs() <= 1e-12 * q.tf,
                "z {start} -> {goal}: t_f {} vs {} at the origin",
                p.tf,
                q.tf
            );
            assert_eq!(p.z.c[0], start, "the plan starts where the mission does");
            assert_eq!(p.mission, m);
        }
    }
}

/// Item 4, energy: J of x 100 -> 100.000001 was 3.8% high (cancellation in the energy path).
#[test]
fn energy_is_exact_away_from_the_origin() {
    let mut m = Mission::rest_to_rest(FlatState::at_rest(100.000001, 0.0, 0.0, 0.0));
    m.start.x[0] = 100.0;
    for objective in [Objective::Energy, Objective::Time, Objective::Weighted(0.5)] {
        m.objective = objective;
        let p = plan(&m).unwrap();
        let j = energy_by_quadrature(&p);
        assert!(
            (p.energy - j).abs() < 1e-9 * j,
            "{objective:?}: J = {} vs {j} by quadrature",
            p.energy
        );
    }
    // And a translated mission with derivatives.
    let mut m = Mission::table_i(planner::Degrees::D5_9);
    m.goal.x[1] = 0.5;
    m.start.y[2] = 0.3;
    m.objective = Objective::Energy;
    let p = plan(&m).unwrap();
    let q = plan(&translated(&m, 1e5)).unwrap();
    assert!((p.tf - q.tf).abs() <= 1e-12 * p.tf, "{} vs {}", p.tf, q.tf);
    assert!((p.energy - q.energy).abs() <= 1e-12 * p.energy);
}

/// The Table I vehicle with `delta` of thrust headroom above hover (`margin = 1 - h -
/// delta`), a 1 cm move, under `model`.
fn close_to_hover(d: Degrees, model: Model, delta: f64) -> Mission {
    let mut m = Mission::table_i(d);
    m.model = model;
    m.goal.x[0] = 0.01;
    m.goal.y[0] = 0.0;
    m.goal.z[0] = 0.0;
    m.horizon = 1e4;
    let h = m.vehicle.mass * m.vehicle.gravity / (4.0 * m.vehicle.thrust_max);
    m.limits.margin = 1.0 - h - delta;
    m
}

/// The smallest slack of the plan's own extrema against its bounds.
fn slack(p: &Plan) -> f64 {
    let l = &p.mission.limits;
    let mut v = f64::NEG_INFINITY;
    for (i, e) in p.extrema.iter().enumerate() {
        v = v.max(l.margin - e.min);
        if !l.skip_upper[i] {
            v = v.max(e.max - (1.0 - l.loss[i] - l.margin));
        }
    }
    v
}

/// Close to hover the binding thrust barely depends on t_f (its slope in `ln s` is `2
/// delta`), so the walk's margin (its bounds tightened by 1e-12, under (5) by 1e-10) cost
/// `t_f` up to 2.5e-3 (hover, `delta` = 1e-10) and 4.8e-3 (model (5), 1e-8); within the
/// walk's tightening of hover (model (5), `delta` = 1e-10) the answer was "no plan". Under (5)
/// a fixed final margin of 2e-12 still gave "no plan" at `delta` = 1e-12 and cost 5e-6 of
/// `t_f` at `delta` = 1e-7. The plan keeps its binding bound by the final margin only (under
/// (6) 256 ulp of the binding thrust's terms, 7e-14 here; under (5) eight times its
/// extrema's rounding bound, 4e-14 here: each to within half of it), and is certified.
#[test]
fn close_to_hover_the_plan_reaches_its_bound() {
    for (model, target) in [(Model::Hover, 7e-14), (Model::SmallAngle, 4e-14)] {
        for d in [Degrees::D5_9, Degrees::D3_7] {
            for delta in [1e-4, 1e-7, 1e-10, 1e-12] {
                let m = close_to_hover(d, model, delta);
                let what = format!("{model:?} {d:?} delta {delta:e}");
                let p = plan(&m).unwrap_or_else(|e| panic!("{what}: {e}"));
                let v = slack(&p);
                assert!(
                    v <= -0.5 * target && v >= -1.5 * target,
                    "{what}: slack {v:e}"
                );
                assert!(certify(&p).verified(), "{what}: not certified");
            }
        }
    }
    // Within the final margin of hover under (5): no plan, and the message says why.
    let m = close_to_hover(Degrees::D5_9, Model::SmallAngle, 1e-14);
    let e = plan(&m).unwrap_err().to_string();
    assert!(e.contains("upper thrust bound is kept by only 9.88"), "{e}");
}

/// The same for tight pitch and roll bounds: the angle's slope in `ln s` is twice the bound,
/// so the walk's 1e-12 margin cost `t_f` 5e-7 at a bound of 1e-6 rad (the smallest accepted).
/// The plan keeps its binding angle bound by the push's margin only (2e-14 here, to within
/// half of it), and is certified.
#[test]
fn tight_angle_bounds_reach_their_bound() {
    for d in [Degrees::D5_9, Degrees::D3_7] {
        for amax in [1e-4, 1e-6] {
            let mut m = Mission::table_i(d);
            m.goal.x[0] = 1.0;
            m.goal.y[0] = 0.5;
            m.goal.z[0] = 0.0;
            m.horizon = 1e6;
            m.limits.pitch_max = Some(amax);
            m.limits.roll_max = Some(amax);
            let what = format!("{d:?} angle bound {amax:e}");
            let p = plan(&m).unwrap_or_else(|e| panic!("{what}: {e}"));
            let b = p.binding;
            let v = match b.constraint {
                Constraint::Pitch { side } | Constraint::Roll { side } => match side {
                    Side::Upper => b.value - b.bound,
                    Side::Lower => b.bound - b.value,
                },
                c => panic!("{what}: binds {c:?}"),
            };
            assert!((-3e-14..=-1e-14).contains(&v), "{what}: slack {v:e}");
            assert!(certify(&p).verified(), "{what}: not certified");
        }
    }
}
