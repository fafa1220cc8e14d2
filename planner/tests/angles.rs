//! Pitch and roll bounds (30)-(32): the generated extrema against dense evaluation on random
//! missions, and plans with angle bounds hold them and are minimal.

mod common;
#[path = "common/missions.rs"]
mod missions;
use common::{dense_violation, is_expected_refusal, Rng};
use missions::{dense_angle, dense_angle_violation, random_mission};
use planner::{
    evaluate_at, plan_min_time, AngleConstraints, Constraint, Degrees, Mission, PlanError, Side,
};

#[test]
fn generated_angle_extrema_equal_dense_evaluation() {
    let mut r = Rng(0x51_7cc1_b727_220a);
    let mut worst: f64 = 0.0;
    let mut moving = 0;
    for k in 0..1200 {
        let m = random_mission(&mut r, k);
        if m.start.x[1] != 0.0 {
            moving += 1;
        }
        let a = match AngleConstraints::new(&m) {
            Ok(a) => a,
            Err(e) => {
                assert!(is_expected_refusal(&e), "mission {k}: {e}");
                continue;
            }
        };
        let tf = r.range(2.0, 20.0);
        let p = evaluate_at(&m, tf).unwrap();
        let e = a.extrema_at(tf);
        for (i, ei) in e.iter().enumerate() {
            let (lo, hi) = dense_angle(&p, i, 4000);
            let err = (ei.max - hi).abs().max((ei.min - lo).abs());
            worst = worst.max(err);
            assert!(
                err < 1e-9,
                "mission {k} angle {i} tf {tf}: {ei:?} vs dense ({lo}, {hi})"
            );
            // The reported abscissae give the reported values.
            let at = |t: f64| {
                let v = p.angles(t);
                if i == 0 {
                    v.0
                } else {
                    v.1
                }
            };
            assert!((at(ei.t_max) - ei.max).abs() < 1e-12 * (1.0 + ei.max.abs()));
            assert!((at(ei.t_min) - ei.min).abs() < 1e-12 * (1.0 + ei.min.abs()));
        }
    }
    eprintln!("worst angle extrema error {worst:e}, {moving} moving starts");
    assert!(moving > 500);
}

#[test]
fn plans_with_angle_bounds_hold_them_and_are_minimal() {
    let mut r = Rng(0xdead_beef_1234_5678);
    let (mut planned, mut angle_bound) = (0, 0);
    for k in 0..1000 {
        let mut m = random_mission(&mut r, k);
        m.limits.pitch_max = Some(r.range(0.05, 0.4));
        m.limits.roll_max = Some(r.range(0.05, 0.4));
        let p = match plan_min_time(&m) {
            Ok(p) => p,
            Err(e) => {
                assert!(
                    is_expected_refusal(&e)
                        || matches!(e, PlanError::BoundaryAngleViolation { .. }),
                    "mission {k}: {e}"
                );
                continue;
            }
        };
        planned += 1;
        if matches!(
            p.binding.constraint,
            Constraint::Pitch { .. } | Constraint::Roll { .. }
        ) {
            angle_bound += 1;
        }
        let v = dense_violation(&p, 3000).max(dense_angle_violation(&p, 3000));
        assert!(
            v <= 1e-10,
            "mission {k}: violated by {v:e} at t_f = {}",
            p.tf
        );
        let below = evaluate_at(&m, p.tf * (1.0 - 1e-6))
            .unwrap_or_else(|e| panic!("mission {k}: {e} {p:?}"));
        let vb = dense_violation(&below, 3000).max(dense_angle_violation(&below, 3000));
        assert!(
            vb > 0.0,
            "mission {k}: still feasible at t_f (1 - 1e-6) = {}",
            p.tf
        );
        // Never faster than without the angle bounds.
        let mut free = m;
        free.limits.pitch_max = None;
        free.limits.roll_max = None;
        assert!(plan_min_time(&free).unwrap().tf <= p.tf * (1.0 + 1e-12));
    }
    eprintln!("planned {planned}, angle-bound {angle_bound}");
    assert!(
        planned >= 700 && angle_bound >= 200,
        "{planned} {angle_bound}"
    );
}

#[test]
fn table_i_with_angle_bounds_binds_on_an_angle() {
    for d in [Degrees::D5_9, Degrees::D3_7] {
        let mut m = Mission::table_i(d);
        m.limits.pitch_max = Some(0.1);
        m.limits.roll_max = Some(0.1);
        let p = plan_min_time(&m).unwrap();
        // y moves 30 m against x 20 m: the roll binds (rest to rest, phi* = -y''/g is
        // antisymmetric in time, so both of its bounds are met at once).
        assert!(
            matches!(p.binding.constraint, Constraint::Roll { .. }),
            "{d:?}: {:?}",
            p.binding
        );
        assert!((p.binding.value.abs() - 0.1).abs() < 1e-9);
        assert!(p.tf > plan_min_time(&Mission::table_i(d)).unwrap().tf);
    }
}

#[test]
fn boundary_acceleration_beyond_the_bound_is_refused() {
    let mut m = Mission::table_i(Degrees::D5_9);
    m.start.x[2] = 2.0; // theta*(0) = 2 / 9.8 > 0.1
    m.limits.pitch_max = Some(0.1);
    match plan_min_time(&m) {
        Err(PlanError::BoundaryAngleViolation {
            constraint: Constraint::Pitch { side: Side::Upper },
            angle,
            bound,
            ..
        }) => assert!((angle - 2.0 / 9.8).abs() < 1e-15 && bound == 0.1),
        other => panic!("{other:?}"),
    }
}
