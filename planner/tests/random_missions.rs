//! 1500 random missions (both degrees, moving starts with derivatives up to the degree's
//! limit, random vehicles, margins, losses and yaw goals), each checked against dense
//! evaluation: the plan holds its bounds at t_f, fails them at t_f (1 - 1e-6), no smaller t_f
//! on a grid is feasible, and the generated extrema equal the dense ones to 1e-9.

mod common;
#[path = "common/missions.rs"]
mod missions;
use common::{dense_extrema, dense_violation, is_expected_refusal, Rng};
use planner::{evaluate_at, plan_min_time, Mission};

/// The missions of this test: x, y derivative scales 2, 1, 0.8, 0.6; the default horizon.
fn random_mission(r: &mut Rng, k: usize) -> Mission {
    missions::random_mission_with(r, k, [2.0, 1.0, 0.8, 0.6], None)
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
        for (i, (e, de)) in p.extrema.iter().zip(&d).enumerate() {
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
