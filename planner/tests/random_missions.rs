//! 1500 random missions (both degrees, moving starts with derivatives up to the degree's
//! limit, random vehicles, margins, losses and yaw goals), each checked against dense
//! evaluation: the plan holds its bounds at t_f, fails them at t_f (1 - 1e-6), no smaller t_f
//! on a grid is feasible, and the generated extrema equal the dense ones to 1e-9.

mod common;
use common::{dense_extrema, dense_violation, is_expected_refusal, Rng};
use planner::{evaluate_at, plan_min_time, Degrees, FlatState, Limits, Mission, Vehicle};

fn random_mission(r: &mut Rng, k: usize) -> Mission {
    let degrees = if k % 2 == 0 {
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
        let scales_xy = [pos, 2.0, 1.0, 0.8, 0.6];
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
    Mission {
        degrees,
        vehicle,
        start,
        goal,
        limits: Limits {
            margin: r.range(0.0, 0.15),
            loss,
            ..Limits::default()
        },
        ..Mission::default()
    }
}

#[test]
fn random_missions_against_dense_evaluation() {
    let mut r = Rng(0x9e37_79b9_7f4a_7c15);
    let (mut planned, mut refused) = (0, 0);
    let mut worst_ext: f64 = 0.0;
    for k in 0..1500 {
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
        assert!(p.tf > 0.0 && p.tf.is_finite());
        // Holds at t_f.
        let v = dense_violation(&p, 10_000);
        assert!(
            v <= 1e-10,
            "mission {k}: violated by {v:e} at t_f = {}",
            p.tf
        );
        // Generated extrema equal the dense ones.
        let d = dense_extrema(&p, 10_000);
        for i in 0..4 {
            let (e, de) = (&p.extrema[i], &d[i]);
            let err = (e.max - de.2).abs().max((e.min - de.0).abs());
            worst_ext = worst_ext.max(err);
            assert!(
                err < 1e-9,
                "mission {k} rotor {i}: generated {e:?} dense {de:?}"
            );
        }
        // Fails just below t_f.
        let below = evaluate_at(&m, p.tf * (1.0 - 1e-6)).unwrap();
        let vb = dense_violation(&below, 10_000);
        assert!(
            vb > 0.0,
            "mission {k}: still feasible at t_f (1 - 1e-6), t_f = {}",
            p.tf
        );
        // Global: no smaller t_f on a grid is feasible.
        for g in 1..40 {
            let t = p.tf * g as f64 / 40.0;
            let q = evaluate_at(&m, t).unwrap();
            assert!(
                dense_violation(&q, 1000) > 0.0,
                "mission {k}: t_f = {t} < {} is feasible",
                p.tf
            );
        }
    }
    eprintln!("planned {planned}, refused {refused}, worst extrema error {worst_ext:e}");
    assert!(
        planned >= 1000,
        "only {planned} of 1500 random missions planned"
    );
}
