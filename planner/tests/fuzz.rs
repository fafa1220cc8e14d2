//! Fuzzing the planner (issue 13): arbitrary finite and non-finite values, and the ends of the
//! documented range, in every field of `Mission`. Never a panic, never a NaN or an infinity in
//! a plan, every plan certified by `verify::certify`, every "no plan" confirmed by
//! `verify::check_no_plan`. Fixed case counts and seed.

use core::f64::consts::FRAC_PI_2;

use planner::verify::{self, NoPlanCheck};
use planner::{plan, Degrees, FlatState, Limits, Mission, Model, Objective, PlanError, Vehicle};
use proptest::prelude::*;
use proptest::test_runner::{Config, RngSeed};

/// Values at the ends of the documented ranges, just beyond them, and non-finite ones.
const ENDS: [f64; 26] = [
    0.0,
    -0.0,
    1e-12,
    -1e-12,
    9.9e-13,
    1e6,
    -1e6,
    1.0000001e6,
    1e-6,
    1e-4,
    1e-3,
    1e-2,
    1e2,
    1e3,
    1e4,
    1e7,
    FRAC_PI_2,
    0.5,
    0.499_999_999,
    1.0,
    f64::MIN_POSITIVE,
    1e308,
    -1e308,
    f64::NAN,
    f64::INFINITY,
    f64::NEG_INFINITY,
];

/// Mostly `lo..hi`, sometimes (1 in 75) an end of a range or any float at all.
fn num(lo: f64, hi: f64) -> BoxedStrategy<f64> {
    prop_oneof![
        150 => lo..hi,
        1 => proptest::sample::select(ENDS.to_vec()),
        1 => any::<f64>(),
    ]
    .boxed()
}

fn state(pos: f64, degrees: Degrees) -> impl Strategy<Value = FlatState> {
    (
        proptest::collection::vec(num(-1.0, 1.0), 10),
        proptest::collection::vec(num(-1.0, 1.0), 4),
        (
            num(-pos, pos),
            num(-pos, pos),
            num(-pos, pos),
            num(-3.0, 3.0),
        ),
        any::<bool>(),
        prop::bool::weighted(0.05),
    )
        .prop_map(move |(xy, zyaw, (x, y, z, yaw), moving, extra)| {
            let mut s = FlatState::at_rest(x, y, z, yaw);
            if moving {
                let (kxy, kz) = (degrees.k_xy(), degrees.k_z());
                for j in 1..5 {
                    if j <= kxy || extra {
                        s.x[j] = xy[j - 1];
                        s.y[j] = xy[j + 4];
                    }
                }
                for j in 1..3 {
                    if j <= kz || extra {
                        s.z[j] = zyaw[j - 1];
                        s.yaw[j] = zyaw[j + 1];
                    }
                }
            }
            s
        })
}

fn mission() -> impl Strategy<Value = Mission> {
    (any::<bool>(), prop::bool::weighted(0.3), 0..4u8).prop_flat_map(|(d, sa, obj)| {
        let degrees = if d { Degrees::D5_9 } else { Degrees::D3_7 };
        let model = if sa { Model::SmallAngle } else { Model::Hover };
        (
            (num(0.5, 5.0), num(0.1, 0.5), num(0.5, 3.0), num(0.5, 2.0)),
            (num(0.3, 0.7), num(9.0, 10.0), num(0.0, 1.0)),
            state(5.0, degrees),
            state(50.0, degrees),
            (num(0.0, 0.2), proptest::collection::vec(num(0.0, 0.2), 4)),
            (
                proptest::option::weighted(0.15, num(0.05, 1.0)),
                proptest::option::weighted(0.15, num(0.05, 1.0)),
            ),
            (
                proptest::array::uniform4(prop::bool::weighted(0.1)),
                num(1.0, 1000.0),
            ),
        )
            .prop_map(
                move |(
                    (mass, arm, j, c),
                    (hover, gravity, alpha),
                    start,
                    goal,
                    (margin, loss),
                    (pitch, roll),
                    (skip, horizon),
                )| {
                    // thrust_max from a hover thrust in (0.3, 0.7) (or from the odd value).
                    let thrust_max = if (0.3..0.7).contains(&hover) {
                        mass * gravity / (4.0 * hover)
                    } else {
                        hover
                    };
                    let objective = match obj {
                        0 | 1 => Objective::Time,
                        2 => Objective::Energy,
                        _ => Objective::Weighted(alpha),
                    };
                    let angles = model == Model::Hover;
                    Mission {
                        degrees,
                        model,
                        objective: if angles { objective } else { Objective::Time },
                        vehicle: Vehicle {
                            mass,
                            arm,
                            inertia: [j, j * 1.1, 2.0 * j],
                            yaw_moment: c,
                            thrust_max,
                            gravity,
                        },
                        start,
                        goal,
                        limits: Limits {
                            margin,
                            loss: [loss[0], loss[1], loss[2], loss[3]],
                            pitch_max: if angles { pitch } else { None },
                            roll_max: if angles { roll } else { None },
                            skip_upper: skip,
                        },
                        horizon,
                    }
                },
            )
    })
}

fn finite_plan(p: &planner::Plan) -> bool {
    let polys = [&p.x, &p.y, &p.z, &p.yaw];
    p.tf.is_finite()
        && p.energy.is_finite()
        && polys.iter().all(|q| q.c.iter().all(|c| c.is_finite()))
        && p.extrema.iter().all(|e| {
            e.min.is_finite() && e.max.is_finite() && e.t_min.is_finite() && e.t_max.is_finite()
        })
        && p.binding.value.is_finite()
        && p.binding.time.is_finite()
}

proptest! {
    #![proptest_config(Config {
        cases: 600,
        rng_seed: RngSeed::Fixed(13),
        failure_persistence: None,
        ..Config::default()
    })]

    #[test]
    fn fuzz_every_mission_field_plan_is_finite_and_certified(m in mission()) {
        match plan(&m) {
            Ok(p) => {
                prop_assert!(finite_plan(&p), "non-finite plan {p:?}");
                let c = verify::certify(&p);
                prop_assert!(c.verified(), "{m:?}\n{c:?}");
            }
            Err(e @ PlanError::NotConverged { .. }) => prop_assert!(false, "{e}: {m:?}"),
            Err(e) => {
                let check = verify::check_no_plan(&m, &e);
                prop_assert!(check != NoPlanCheck::NotConfirmed, "{e}: {m:?}");
                let text = e.to_string();
                prop_assert!(text.len() < 400, "{text}");
            }
        }
    }
}
