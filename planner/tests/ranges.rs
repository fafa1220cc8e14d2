//! The documented range of accepted values (`Mission`'s doc comment, README "Mission files"):
//! inside it the planner answers, beyond it `InvalidInput` names the field, the value and the
//! range. Regression tests of issue 13 item 5 (false answers for extreme magnitudes).

use planner::{plan, unconstrained_energy_optimum, verify, Degrees, Mission, Model, PlanError};

/// Changes one field of a mission.
type Setter = Box<dyn Fn(&mut Mission)>;

fn refused(m: &Mission, field: &str) -> String {
    match plan(m) {
        Err(e @ PlanError::InvalidInput { field: f, .. }) => {
            assert_eq!(f, field, "{e}");
            let text = e.to_string();
            assert!(text.contains("range") || text.contains("finite"), "{text}");
            assert!(text.len() < 200, "long message: {text}");
            text
        }
        other => panic!("{field}: expected InvalidInput, got {other:?}"),
    }
}

/// Answered, and the answer certified: a plan by `verify::certify`, a "no plan" by
/// `verify::check_no_plan`.
fn answered(m: &Mission) {
    match plan(m) {
        Err(e @ PlanError::InvalidInput { .. }) => panic!("refused inside the range: {e}"),
        Err(PlanError::NotConverged { .. }) => panic!("not converged: {m:?}"),
        Err(e) => assert_eq!(
            verify::check_no_plan(m, &e),
            verify::NoPlanCheck::Confirmed,
            "{e}: {m:?}"
        ),
        Ok(p) => {
            let c = verify::certify(&p);
            assert!(c.verified(), "{m:?}: {c:?}");
        }
    }
}

#[test]
fn documented_range_refuses_extreme_magnitudes_with_the_field() {
    let base = Mission::table_i(Degrees::D5_9);
    let cases: Vec<(&str, Setter)> = vec![
        ("goal.x", Box::new(|m| m.goal.x[0] = 1e308)),
        ("goal.x", Box::new(|m| m.goal.x[0] = 1e303)),
        ("goal.x", Box::new(|m| m.goal.x[0] = 1.000001e6)),
        ("start.y", Box::new(|m| m.start.y[2] = 1e7)),
        ("vehicle.arm", Box::new(|m| m.vehicle.arm = 1e-308)),
        ("vehicle.gravity", Box::new(|m| m.vehicle.gravity = 1e-308)),
        (
            "vehicle.inertia",
            Box::new(|m| m.vehicle.inertia[1] = 1e308),
        ),
        ("vehicle.mass", Box::new(|m| m.vehicle.mass = 1e5)),
        (
            "vehicle.thrust_max",
            Box::new(|m| m.vehicle.thrust_max = 1e8),
        ),
        (
            "vehicle.yaw_moment",
            Box::new(|m| m.vehicle.yaw_moment = 1e-5),
        ),
        ("horizon", Box::new(|m| m.horizon = 1e-320)),
        ("horizon", Box::new(|m| m.horizon = 1e-200)),
        ("horizon", Box::new(|m| m.horizon = 2e6)),
        (
            "limits.pitch_max",
            Box::new(|m| m.limits.pitch_max = Some(2.0)),
        ),
        (
            "limits.roll_max",
            Box::new(|m| m.limits.roll_max = Some(1e-7)),
        ),
    ];
    for (field, set) in cases {
        let mut m = base;
        set(&mut m);
        refused(&m, field);
        let mut sa = m;
        sa.model = Model::SmallAngle;
        sa.limits.pitch_max = None;
        sa.limits.roll_max = None;
        if !field.starts_with("limits") {
            let text = refused(&sa, field);
            assert!(!text.contains("NaN"), "{text}");
        }
    }
    // The unconstrained energy query refuses the same (it printed `"energy": null`).
    let mut m = base;
    m.goal.x[0] = 1e300;
    assert!(matches!(
        unconstrained_energy_optimum(&m),
        Err(PlanError::InvalidInput {
            field: "goal.x",
            ..
        })
    ));
}

#[test]
fn documented_range_messages_print_short_numbers() {
    let mut m = Mission::table_i(Degrees::D5_9);
    m.horizon = 1e-320;
    let text = plan(&m).unwrap_err().to_string();
    assert!(text.contains("1e-320"), "{text}");
    m.horizon = 1000.0;
    m.limits.margin = -0.0;
    // -0 is a valid margin (it is 0) and prints as 0 wherever it is named.
    m.limits.loss[3] = 0.9;
    let text = plan(&m).unwrap_err().to_string();
    assert!(text.contains("margin 0 ") && !text.contains("-0"), "{text}");
}

#[test]
fn documented_range_ends_are_answered() {
    let base = Mission::table_i(Degrees::D5_9);
    let ends: Vec<Setter> = vec![
        Box::new(|m| m.goal.x[0] = 1e6),
        Box::new(|m| m.goal.x[0] = -1e6),
        Box::new(|m| m.goal.y[0] = 1e-12),
        Box::new(|m| m.start.z[1] = 3.5e-17),
        Box::new(|m| m.start.x[0] = 1e6),
        Box::new(|m| m.vehicle.inertia = [1e-6; 3]),
        Box::new(|m| m.vehicle.inertia = [1e6; 3]),
        Box::new(|m| m.vehicle.arm = 1e2),
        Box::new(|m| m.vehicle.yaw_moment = 1e4),
        Box::new(|m| m.vehicle.yaw_moment = 1e-4),
        Box::new(|m| m.horizon = 1e-3),
        Box::new(|m| m.horizon = 1e6),
        Box::new(|m| m.limits.pitch_max = Some(core::f64::consts::FRAC_PI_2)),
        Box::new(|m| m.limits.roll_max = Some(1e-6)),
        Box::new(|m| {
            // The whole vehicle scaled to the ends, hover thrust kept.
            m.vehicle.mass = 1e4;
            m.vehicle.gravity = 1e3;
            m.vehicle.thrust_max = 1e7 * 0.4;
        }),
        Box::new(|m| {
            m.vehicle.mass = 1e-3;
            m.vehicle.gravity = 1e-2;
            m.vehicle.thrust_max = 1e-3;
            m.limits.margin = 0.0;
        }),
    ];
    for set in ends {
        for degrees in [Degrees::D5_9, Degrees::D3_7] {
            for model in [Model::Hover, Model::SmallAngle] {
                let mut m = base;
                m.degrees = degrees;
                m.model = model;
                set(&mut m);
                if model == Model::SmallAngle {
                    m.limits.pitch_max = None;
                    m.limits.roll_max = None;
                }
                answered(&m);
            }
        }
    }
}

/// Tiny moves are inside the range (issue 13 items 3 and 5): answered, and certified. Fails
/// until the t_f searches handle them (reproducers in notes/search-bugs.md).
#[test]
fn documented_range_tiny_moves_are_answered_correctly() {
    for gx in [1e-80, 1e-30, 1e-12, 1e-10, 1.778e-7] {
        for pitch in [None, Some(0.1)] {
            let mut m = Mission::table_i(Degrees::D5_9);
            m.goal = planner::FlatState::at_rest(gx, 0.0, 0.0, 0.0);
            m.limits.pitch_max = pitch;
            answered(&m);
            if let Ok(p) = plan(&m) {
                assert_eq!(
                    verify::minimality(&p),
                    verify::Minimality::Shown,
                    "goal.x = {gx}, pitch_max {pitch:?}: t_f {}",
                    p.tf
                );
            }
        }
    }
}
