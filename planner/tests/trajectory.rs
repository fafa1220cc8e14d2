//! The trajectory handed over: coefficients in t against `Plan::flat`, samples and their
//! grid, multi-leg routes (continuity at the junctions, free legs minimal, fixed legs kept),
//! and every error of the new API.

mod common;
#[path = "common/missions.rs"]
mod missions;
use common::Rng;
use planner::{
    evaluate_at, plan, plan_min_time, plan_route, route_duration, route_samples, worst_violation,
    Constraint, Degrees, FixedLegs, FlatState, Leg, LegFailure, Mission, PlanError, Route,
    RouteError, SampleTimes, Stop, TimePoly, Waypoint,
};

/// The magnitude of the terms of derivative `d` of `p` at `t`: the scale of its rounding.
fn term_scale(p: &TimePoly, d: usize, t: f64) -> f64 {
    let mut s = 0.0;
    for j in d..p.len {
        let falling: f64 = (j - d + 1..=j).map(|v| v as f64).product();
        s += (p.c[j] * falling).abs() * t.powi((j - d) as i32);
    }
    s
}

#[test]
fn coefficients_in_t_reproduce_flat_at_10_4_points() {
    let mut r = Rng(0x2545_f491_4f6c_dd1d);
    let mut checked = 0;
    let mut worst: f64 = 0.0;
    for k in 0..60 {
        let m = missions::random_mission(&mut r, k);
        let Ok(p) = plan_min_time(&m) else { continue };
        checked += 1;
        let polys = p.time_polys();
        let deg = |l: usize| l - 1;
        assert_eq!(deg(polys.x.len), 2 * m.degrees.k_xy() + 1);
        assert_eq!(deg(polys.z.len), 2 * m.degrees.k_z() + 1);
        for i in 0..=10_000 {
            let t = p.tf * i as f64 / 10_000.0;
            let f = p.flat(t);
            for (poly, want) in [
                (&polys.x, f.x),
                (&polys.y, f.y),
                (&polys.z, f.z),
                (&polys.yaw, f.yaw),
            ] {
                let got = poly.derivatives(t);
                assert_eq!(got[0], poly.eval(t));
                for d in 0..5 {
                    let scale = term_scale(poly, d, t).max(f64::MIN_POSITIVE);
                    let rel = (got[d] - want[d]).abs() / scale;
                    worst = worst.max(rel);
                    assert!(
                        rel <= 1e-12,
                        "mission {k}, t = {t}, derivative {d}: {} vs {} (rel {rel:e})",
                        got[d],
                        want[d]
                    );
                }
            }
        }
    }
    assert!(checked >= 30, "only {checked} missions planned");
    eprintln!("{checked} missions, worst relative difference {worst:e}");
}

#[test]
fn samples_cover_the_grid_and_the_end() {
    let p = plan_min_time(&Mission::table_i(Degrees::D5_9)).unwrap();
    for dt in [
        0.1,
        0.37,
        1.0,
        p.tf,
        2.0 * p.tf,
        p.tf / 7.0,
        1e300,
        p.tf * (1.0 + 1e-7),
    ] {
        let rows: Vec<_> = p.samples(dt).unwrap().collect();
        assert_eq!(rows[0].t, 0.0);
        assert_eq!(rows.last().unwrap().t, p.tf);
        for (i, s) in rows.iter().enumerate().take(rows.len() - 1) {
            assert_eq!(s.t, i as f64 * dt);
            assert!(s.t < p.tf);
        }
        let expected = SampleTimes::count(p.tf, dt);
        assert_eq!(rows.len() as f64, expected, "dt = {dt}");
        assert!(rows.len() >= 2);
        for s in &rows {
            assert_eq!(s.thrust, p.thrust(s.t));
            assert_eq!((s.pitch, s.roll), p.angles(s.t));
            assert_eq!(s.x, p.flat(s.t).x);
        }
    }
    // A zero-length grid is the one row t = 0.
    let zero: Vec<f64> = SampleTimes::new(0.0, 0.5).unwrap().collect();
    assert_eq!(zero, vec![0.0]);
    assert_eq!(SampleTimes::count(0.0, 0.5), 1.0);
    for dt in [0.0, -1.0, f64::NAN, f64::INFINITY] {
        match p.samples(dt) {
            Err(PlanError::InvalidInput { field: "dt", .. }) => {}
            other => panic!("dt = {dt}: {:?}", other.map(|_| ())),
        }
    }
}

/// A random full flat state near `(x, y, z)` with derivatives the degrees carry.
fn state(r: &mut Rng, d: Degrees, pos: [f64; 3]) -> FlatState {
    let mut s = FlatState::at_rest(pos[0], pos[1], pos[2], r.sym(0.5));
    let scales = [1.0, 0.4, 0.2, 0.1];
    for j in 1..=d.k_xy() {
        s.x[j] = r.sym(scales[j - 1]);
        s.y[j] = r.sym(scales[j - 1]);
    }
    for j in 1..=d.k_z() {
        s.z[j] = r.sym(0.3 * scales[j - 1]);
        s.yaw[j] = r.sym(0.1 * scales[j - 1]);
    }
    s
}

#[test]
fn routes_are_continuous_free_legs_minimal_fixed_legs_kept() {
    let mut r = Rng(0x9e37_79b9_7f4a_7c15);
    let mut routes = 0;
    for k in 0..40 {
        let d = if k % 2 == 0 {
            Degrees::D5_9
        } else {
            Degrees::D3_7
        };
        let mut m = Mission {
            degrees: d,
            ..Mission::default()
        };
        m.start = state(&mut r, d, [0.0, 0.0, 0.0]);
        let pos = [r.sym(20.0), r.sym(20.0), r.sym(5.0)];
        m.goal = state(&mut r, d, pos);
        let n = 1 + k % 3;
        let mut waypoints = [Waypoint::default(); 3];
        for w in waypoints.iter_mut().take(n) {
            let pos = [r.sym(20.0), r.sym(20.0), r.sym(5.0)];
            w.state = state(&mut r, d, pos);
        }
        // Fix every other leg at 1.5 times its minimal duration.
        let mut fixed = [false; 4];
        for i in (1..=n).step_by(2) {
            let route = Route {
                mission: &m,
                waypoints: &waypoints[..n],
                goal_duration: None,
            };
            let (leg, _) = route.leg(i).unwrap();
            let Ok(p) = plan(&leg) else { continue };
            fixed[i] = true;
            if i < n {
                waypoints[i].duration = Some(1.5 * p.tf);
            }
        }
        let goal_duration = if fixed[n] {
            let route = Route {
                mission: &m,
                waypoints: &waypoints[..n],
                goal_duration: None,
            };
            plan(&route.leg(n).unwrap().0).ok().map(|p| 1.5 * p.tf)
        } else {
            None
        };
        let route = Route {
            mission: &m,
            waypoints: &waypoints[..n],
            goal_duration,
        };
        let mut legs = [Leg::EMPTY; 4];
        let count = match plan_route(&route, FixedLegs::Enforce, &mut legs) {
            Ok(c) => c,
            Err(RouteError::Leg {
                failure: LegFailure::Plan(e),
                ..
            }) if common::is_expected_refusal(&e) => continue,
            Err(e) => panic!("route {k}: {e}"),
        };
        routes += 1;
        assert_eq!(count, n + 1);
        let legs = &legs[..count];
        for (i, leg) in legs.iter().enumerate() {
            let (mission, duration) = route.leg(i).unwrap();
            assert_eq!(leg.plan.mission, mission);
            if i > 0 {
                assert_eq!(leg.t0, legs[i - 1].end());
            }
            match duration {
                Some(dur) => {
                    assert!(leg.fixed);
                    assert_eq!(leg.plan.tf, dur, "route {k} leg {i}: the duration is kept");
                    assert!(leg.violation.is_none());
                }
                None => {
                    assert!(!leg.fixed);
                    // Minimal: 1e-6 shorter violates a bound.
                    let shorter = evaluate_at(&mission, leg.plan.tf * (1.0 - 1e-6)).unwrap();
                    assert!(
                        worst_violation(&shorter).unwrap().is_some(),
                        "route {k} leg {i}: not minimal"
                    );
                    assert!(worst_violation(&leg.plan).unwrap().is_none());
                }
            }
        }
        // Continuity at the junctions of every derivative the degrees impose.
        for pair in legs.windows(2) {
            let (a, b) = (&pair[0].plan, &pair[1].plan);
            let (fa, fb) = (a.flat(a.tf), b.flat(0.0));
            let check = |name: &str, u: &[f64; 5], v: &[f64; 5], upto: usize| {
                for j in 0..=upto {
                    let tol = 1e-9 * (1.0 + u[j].abs());
                    assert!(
                        (u[j] - v[j]).abs() <= tol,
                        "route {k}: {name} derivative {j} jumps {} -> {}",
                        u[j],
                        v[j]
                    );
                }
            };
            check("x", &fa.x, &fb.x, d.k_xy());
            check("y", &fa.y, &fb.y, d.k_xy());
            check("z", &fa.z, &fb.z, d.k_z());
            check("yaw", &fa.yaw, &fb.yaw, d.k_z());
        }
        // Samples across the legs end at the route's end.
        let rows: Vec<_> = route_samples(legs, 0.25).unwrap().collect();
        assert_eq!(rows.last().unwrap().t, route_duration(legs));
        assert!(rows.windows(2).all(|w| w[0].t < w[1].t));
        for row in &rows {
            for (i, &u) in row.thrust.iter().enumerate() {
                let (lo, hi) = m.limits.thrust_bounds(i);
                assert!(
                    u >= lo - 1e-9 && u <= hi + 1e-9,
                    "route {k}, t = {}: thrust {} = {u}",
                    row.t,
                    i + 1
                );
            }
        }
    }
    assert!(routes >= 20, "only {routes} routes planned");
}

#[test]
fn route_errors_name_the_leg() {
    let m = Mission::table_i(Degrees::D5_9);
    let w = [Waypoint::free(FlatState::at_rest(5.0, 5.0, 2.0, 0.0))];
    let route = Route {
        mission: &m,
        waypoints: &w,
        goal_duration: None,
    };
    let mut one = [Leg::EMPTY; 1];
    assert_eq!(
        plan_route(&route, FixedLegs::Enforce, &mut one),
        Err(RouteError::TooFewSlots {
            needed: 2,
            given: 1
        })
    );
    let mut legs = [Leg::EMPTY; 3];

    // A too short fixed leg: refused under Enforce, kept and reported under Report.
    let short = [Waypoint {
        duration: Some(1.0),
        ..w[0]
    }];
    let route = Route {
        waypoints: &short,
        ..route
    };
    let e = plan_route(&route, FixedLegs::Enforce, &mut legs).unwrap_err();
    let text = e.to_string();
    assert!(
        text.starts_with("leg 1 (start -> waypoint 1): duration = 1 s violates the rotor "),
        "{text}"
    );
    assert!(matches!(
        e,
        RouteError::Leg {
            leg: 1,
            from: Stop::Start,
            to: Stop::Waypoint(1),
            failure: LegFailure::Violated { duration, .. }
        } if duration == 1.0
    ));
    let n = plan_route(&route, FixedLegs::Report, &mut legs).unwrap();
    assert_eq!(n, 2);
    let v = legs[0].violation.expect("reported");
    assert!(v.excess > 0.0);

    // An angle bound is checked too: the thrust-minimal duration with a tight pitch bound.
    let thrust_only = plan(&route.leg(0).unwrap().0).unwrap().tf;
    assert!(route.leg(2).is_none());
    let mut tight = m;
    tight.limits.pitch_max = Some(0.05);
    let at_thrust_min = [Waypoint {
        duration: Some(thrust_only),
        ..w[0]
    }];
    let route_p = Route {
        mission: &tight,
        waypoints: &at_thrust_min,
        goal_duration: None,
    };
    match plan_route(&route_p, FixedLegs::Enforce, &mut legs) {
        Err(RouteError::Leg {
            leg: 1,
            failure: LegFailure::Violated { violation, .. },
            ..
        }) => assert!(matches!(violation.constraint, Constraint::Pitch { .. })),
        other => panic!("{other:?}"),
    }

    // Durations so short that the thrusts overflow are violations, not plans.
    for tiny in [1e-300, 1e-200, 1e-100] {
        let at = [Waypoint {
            duration: Some(tiny),
            ..w[0]
        }];
        let route = Route {
            waypoints: &at,
            ..route
        };
        match plan_route(&route, FixedLegs::Report, &mut legs) {
            Err(RouteError::Leg {
                failure: LegFailure::Violated { violation, .. },
                ..
            }) => assert!(violation.excess > 0.0),
            Err(RouteError::Leg {
                failure:
                    LegFailure::Plan(PlanError::InvalidInput {
                        field: "duration", ..
                    }),
                ..
            }) => {}
            Ok(_) if legs[0].violation.is_some() => {}
            other => panic!("duration {tiny}: {other:?}"),
        }
    }

    // A bad duration, and a leg with nothing to plan, name their leg.
    for bad in [0.0, -2.0, f64::NAN] {
        let route = Route {
            waypoints: &w,
            goal_duration: Some(bad),
            ..route
        };
        let e = plan_route(&route, FixedLegs::Enforce, &mut legs).unwrap_err();
        assert!(
            e.to_string()
                .starts_with("leg 2 (waypoint 1 -> goal): invalid duration = "),
            "{e}"
        );
    }
    let same = [Waypoint::free(FlatState::default())];
    let route = Route {
        waypoints: &same,
        goal_duration: None,
        ..route
    };
    let e = plan_route(&route, FixedLegs::Enforce, &mut legs).unwrap_err();
    assert!(matches!(
        e,
        RouteError::Leg {
            leg: 1,
            failure: LegFailure::Plan(PlanError::NoMotion),
            ..
        }
    ));
    assert!(e
        .to_string()
        .starts_with("leg 1 (start -> waypoint 1): start and goal are the same"));

    // Three legs: the middle one is "waypoint 1 -> waypoint 2".
    let w3 = [
        Waypoint::free(FlatState::at_rest(5.0, 5.0, 2.0, 0.0)),
        Waypoint::free(FlatState::at_rest(5.0, 5.0, 2.0, 0.0)),
    ];
    let route = Route {
        mission: &m,
        waypoints: &w3,
        goal_duration: None,
    };
    let e = plan_route(&route, FixedLegs::Enforce, &mut legs).unwrap_err();
    assert!(
        e.to_string()
            .starts_with("leg 2 (waypoint 1 -> waypoint 2): "),
        "{e}"
    );
}

#[test]
fn a_route_without_waypoints_is_the_plan() {
    let m = Mission::table_i(Degrees::D3_7);
    let route = Route {
        mission: &m,
        waypoints: &[],
        goal_duration: None,
    };
    let mut legs = [Leg::EMPTY; 1];
    assert_eq!(plan_route(&route, FixedLegs::Enforce, &mut legs), Ok(1));
    assert_eq!(legs[0].plan, plan(&m).unwrap());
    let route = Route {
        goal_duration: Some(9.0),
        ..route
    };
    plan_route(&route, FixedLegs::Enforce, &mut legs).unwrap();
    assert_eq!(legs[0].plan, evaluate_at(&m, 9.0).unwrap());
}

/// `TauPoly`'s algebra: Horner, the derivative in tau and in t, products (checked by hand).
#[test]
fn tau_poly_horner_derivative_product() {
    // p = 1 + 2 tau + 3 tau^2
    let mut p = planner::TauPoly::zero(3);
    p.c[..3].copy_from_slice(&[1.0, 2.0, 3.0]);
    assert_eq!(p.eval(2.0), 17.0);
    let d = p.derivative();
    assert_eq!(d.len, 2);
    assert_eq!(d.eval(2.0), 14.0);
    // d/dt with t = tau tf: (2 + 6 tau) / tf
    assert!((p.time_derivative(1, 4.0).eval(0.5) - 5.0 / 4.0).abs() < 1e-15);
    let q = p.mul(&d).unwrap();
    assert_eq!(q.eval(2.0), 17.0 * 14.0);
    let mut s = d;
    s.add_scaled(2.0, &p);
    assert_eq!((s.len, s.eval(2.0)), (3, 14.0 + 34.0));
    // Degree 9 times degree 1 does not fit.
    assert!(planner::TauPoly::zero(10).mul(&d).is_none());
    // The derivatives in t agree with `derivatives`.
    let v = p.derivatives(0.3, 2.0);
    for (r, &vr) in v.iter().enumerate() {
        assert!(
            (p.time_derivative(r, 2.0).eval(0.3) - vr).abs() < 1e-15,
            "{r}"
        );
    }
}
