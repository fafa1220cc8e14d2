//! Planning under the small-angle model (5): the paper's Table I figures, and random
//! missions (moving starts included) checked against dense evaluation of (19)-(21), (23).
#![allow(clippy::needless_range_loop)]

mod common;
#[path = "common/missions.rs"]
mod missions;
use planner::{plan_min_time, Degrees, Mission, Model};

fn table_i_sa(d: Degrees) -> Mission {
    Mission {
        model: Model::SmallAngle,
        ..Mission::table_i(d)
    }
}

#[test]
fn table_i_model_5() {
    let p37 = plan_min_time(&table_i_sa(Degrees::D3_7)).unwrap();
    let p59 = plan_min_time(&table_i_sa(Degrees::D5_9)).unwrap();
    eprintln!("3/7 {:.6} 5/9 {:.6}", p37.tf, p59.tf);
    assert!((p37.tf - 7.4484).abs() < 1e-4, "{}", p37.tf);
    assert!((p59.tf - 6.8820).abs() < 1e-4, "{}", p59.tf);
}

use common::{dense_extrema, dense_violation, is_expected_refusal, Rng};
use planner::{evaluate_at, PlanError, ThrustConstraints};

/// The random missions of the hover tests (x, y derivative scales 2, 1, 0.8, 0.6), planned
/// under model (5).
fn random_mission(r: &mut Rng, k: usize) -> Mission {
    Mission {
        model: Model::SmallAngle,
        ..missions::random_mission_with(r, k, [2.0, 1.0, 0.8, 0.6], None)
    }
}

/// 1200 random missions: the generated extrema equal dense evaluation of (19)-(21), (23)
/// (10^5 points, golden-section refinement at every grid peak) to 1e-8; the plan holds its
/// bounds and fails them at t_f (1 - 1e-6); no t_f on a coarse grid below it is feasible.
#[test]
fn random_missions_against_dense_evaluation() {
    let mut r = Rng(0x5a5a_1234_dead_beef);
    let (mut planned, mut refused, mut moving) = (0, 0, 0);
    let mut worst_ext: f64 = 0.0;
    for k in 0..1200 {
        let m = random_mission(&mut r, k);
        let p = match plan_min_time(&m) {
            Ok(p) => p,
            Err(e) => {
                assert!(is_expected_refusal(&e), "mission {k}: unexpected {e}");
                refused += 1;
                continue;
            }
        };
        planned += 1;
        if m.start.x[1] != 0.0 {
            moving += 1;
        }
        assert!(p.tf > 0.0 && p.tf.is_finite());
        let d = dense_extrema(&p, 100_000);
        let mut v = f64::NEG_INFINITY;
        for i in 0..4 {
            let (e, de) = (&p.extrema[i], &d[i]);
            let err = (e.max - de.2).abs().max((e.min - de.0).abs());
            worst_ext = worst_ext.max(err);
            assert!(
                err < 1e-8,
                "mission {k} rotor {i}: generated {e:?} dense {de:?}"
            );
            let (lo, hi) = m.limits.thrust_bounds(i);
            v = v.max(lo - de.0).max(de.2 - hi);
        }
        assert!(
            v <= 1e-10,
            "mission {k}: violated by {v:e} at t_f = {}",
            p.tf
        );
        let below = evaluate_at(&m, p.tf * (1.0 - 1e-6));
        let infeasible = match below {
            Ok(b) => dense_violation(&b, 20_000) > 0.0,
            Err(PlanError::CollectiveThrustNotPositive { .. }) => true,
            Err(e) => panic!("mission {k}: {e}"),
        };
        assert!(
            infeasible,
            "mission {k}: still feasible at t_f (1 - 1e-6), t_f = {}",
            p.tf
        );
        for g in 1..10 {
            let t = p.tf * g as f64 / 10.0;
            let ok = match evaluate_at(&m, t) {
                Ok(q) => dense_violation(&q, 1000) <= 0.0,
                Err(_) => false,
            };
            assert!(!ok, "mission {k}: t_f = {t} < {} is feasible", p.tf);
        }
    }
    eprintln!("planned {planned} (moving starts {moving}), refused {refused}, worst extrema error {worst_ext:e}");
    assert!(
        planned >= 1000,
        "only {planned} of 1200 random missions planned"
    );
}

#[test]
fn collective_thrust_precondition() {
    let mut m = table_i_sa(Degrees::D5_9);
    m.start.z[2] = -10.0;
    match plan_min_time(&m) {
        Err(PlanError::InvalidInput { field, index, .. }) => {
            assert_eq!((field, index), ("start.z", Some(2)))
        }
        other => panic!("{other:?}"),
    }
    // A fast descent: F1'' + g < 0 in mid-flight at a short t_f.
    let mut m = table_i_sa(Degrees::D5_9);
    m.goal.z[0] = -40.0;
    match evaluate_at(&m, 1.0) {
        Err(PlanError::CollectiveThrustNotPositive { tf, value }) => {
            assert_eq!(tf, 1.0);
            assert!(value <= 0.0);
        }
        other => panic!("{other:?}"),
    }
    let p = plan_min_time(&m).unwrap();
    assert!(p.tf > 1.0);
    let c = ThrustConstraints::new(&m).unwrap();
    assert!(c.extrema_at(1.0)[0].max.is_nan());
    let e = c.extrema_at(p.tf);
    for i in 0..4 {
        assert!((e[i].max - p.extrema[i].max).abs() < 1e-9);
    }
}

#[test]
fn energy_by_quadrature_matches_dense_trapezoid() {
    let p = plan_min_time(&table_i_sa(Degrees::D5_9)).unwrap();
    let n = 200_000;
    let h = p.tf / n as f64;
    let mut j = 0.0;
    for k in 0..=n {
        let t = p.thrust(k as f64 * h);
        let w = if k == 0 || k == n { 0.5 } else { 1.0 };
        j += w * t.iter().map(|x| x * x).sum::<f64>();
    }
    j *= h;
    assert!((p.energy - j).abs() < 1e-8 * j, "{} vs {j}", p.energy);
}

/// Missions around Table I (goals, moving starts, margins varied), both degree pairs: under
/// 3/7 the thrust at tau = 1 depends on t_f, and witnesses there can meet their bound to
/// rounding at the current point, whose root must not be taken for a step over everything
/// below (it once made feasible missions "infeasible up to the horizon"). Every one plans,
/// holds its bounds and fails them just below.
#[test]
fn missions_around_table_i() {
    for k in 0..64usize {
        let d = if k.is_multiple_of(2) {
            Degrees::D5_9
        } else {
            Degrees::D3_7
        };
        let mut m = table_i_sa(d);
        let f = |a: usize, b: usize| ((k * a + b) % 17) as f64 / 16.0 - 0.5;
        m.goal.x[0] += 20.0 * f(3, 1);
        m.goal.y[0] += 20.0 * f(5, 2);
        m.goal.z[0] += 6.0 * f(7, 3);
        m.start.x[1] = 2.0 * f(11, 4);
        m.start.y[1] = 2.0 * f(13, 5);
        m.start.z[1] = 0.8 * f(2, 6);
        m.limits.margin = 0.1 * (f(9, 7) + 0.5);
        let p = plan_min_time(&m).unwrap_or_else(|e| panic!("mission {k}: {e}"));
        assert!(dense_violation(&p, 20_000) <= 1e-10, "mission {k}");
        let below = evaluate_at(&m, p.tf * (1.0 - 1e-6)).unwrap();
        assert!(
            dense_violation(&below, 20_000) > 0.0,
            "mission {k}: t_f = {}",
            p.tf
        );
    }
}
