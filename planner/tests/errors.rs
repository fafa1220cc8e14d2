//! Every PlanError the library can return, reached through the public API, with its message.

use planner::{plan, plan_min_time, Degrees, End, FlatState, Mission, Model, Objective, PlanError};

fn err(m: &Mission) -> PlanError {
    plan_min_time(m).expect_err("mission must be refused")
}

#[test]
fn invalid_input_names_field_value_and_bound() {
    let mut m = Mission::table_i(Degrees::D5_9);
    m.vehicle.mass = f64::NAN;
    let e = err(&m);
    assert!(matches!(
        e,
        PlanError::InvalidInput {
            field: "vehicle.mass",
            ..
        }
    ));
    assert_eq!(
        e.to_string(),
        "invalid vehicle.mass = NaN: must be finite and > 0"
    );

    let mut m = Mission::table_i(Degrees::D5_9);
    m.limits.margin = 0.5;
    assert_eq!(
        err(&m).to_string(),
        "invalid limits.margin = 0.5: must be in [0, 0.5)"
    );

    let mut m = Mission::table_i(Degrees::D5_9);
    m.limits.loss[2] = 1.0;
    assert_eq!(
        err(&m).to_string(),
        "invalid limits.loss[2] = 1: must be in [0, 1)"
    );

    let mut m = Mission::table_i(Degrees::D5_9);
    m.goal.x[0] = f64::INFINITY;
    assert_eq!(
        err(&m).to_string(),
        "invalid goal.x[0] = inf: must be finite"
    );

    let mut m = Mission::table_i(Degrees::D5_9);
    m.vehicle.inertia[1] = -1.0;
    assert!(err(&m).to_string().contains("vehicle.inertia[1] = -1"));

    let mut m = Mission::table_i(Degrees::D5_9);
    m.horizon = 0.0;
    assert!(matches!(
        err(&m),
        PlanError::InvalidInput {
            field: "horizon",
            ..
        }
    ));
}

#[test]
fn too_many_derivatives_for_the_degree() {
    let mut m = Mission::table_i(Degrees::D3_7);
    m.start.x[4] = 0.1;
    let e = err(&m);
    assert_eq!(
        e,
        PlanError::TooManyDerivatives {
            field: "start.x",
            order: 4,
            max_order: 3,
            degrees: Degrees::D3_7
        }
    );
    assert!(e
        .to_string()
        .contains("degrees 3/7 carry at most derivative 3"));
    let mut m = Mission::table_i(Degrees::D3_7);
    m.goal.z[2] = 1.0;
    assert!(matches!(
        err(&m),
        PlanError::TooManyDerivatives {
            field: "goal.z",
            order: 2,
            ..
        }
    ));
}

#[test]
fn hover_impossible_with_that_loss() {
    let mut m = Mission::table_i(Degrees::D5_9);
    m.limits.loss[3] = 0.3;
    m.limits.margin = 0.1; // 0.6125 > 1 - 0.3 - 0.1
    match err(&m) {
        PlanError::HoverImpossible {
            rotor,
            hover_thrust,
            max_loss,
            ..
        } => {
            assert_eq!(rotor, 3);
            assert!((hover_thrust - 0.6125).abs() < 1e-12);
            assert!((max_loss - 0.2875).abs() < 1e-12);
        }
        e => panic!("{e}"),
    }
    // With no margin the largest loss is 0.3875 (46).
    m.limits.margin = 0.0;
    m.limits.loss[3] = 0.38;
    assert!(plan_min_time(&m).is_ok());
    m.limits.loss[3] = 0.3875 - 1e-12;
    assert!(!matches!(
        plan_min_time(&m),
        Err(PlanError::HoverImpossible { .. })
    ));
    m.limits.loss[3] = 0.3876;
    assert!(matches!(err(&m), PlanError::HoverImpossible { .. }));
}

#[test]
fn start_state_outside_a_rotor_bound() {
    let mut m = Mission::table_i(Degrees::D5_9);
    m.start.z[2] = 8.0; // (8 + 9.8) / 16 = 1.1125 > 0.9 on every rotor
    match err(&m) {
        PlanError::BoundaryViolation {
            end, rotor, thrust, ..
        } => {
            assert_eq!(end, End::Start);
            assert_eq!(rotor, 0);
            assert!((thrust - 1.1125).abs() < 1e-12);
        }
        e => panic!("{e}"),
    }
    let mut m = Mission::table_i(Degrees::D5_9);
    m.goal.x[4] = -40.0;
    assert!(matches!(
        err(&m),
        PlanError::BoundaryViolation { end: End::Goal, .. }
    ));
}

#[test]
fn no_feasible_time_up_to_the_horizon() {
    let mut m = Mission::table_i(Degrees::D5_9);
    m.horizon = 5.0;
    match err(&m) {
        PlanError::NoFeasibleTime {
            horizon, violation, ..
        } => {
            assert_eq!(horizon, 5.0);
            assert!(violation > 0.0);
        }
        e => panic!("{e}"),
    }
    m.horizon = 7.0;
    assert!(plan_min_time(&m).is_ok());
}

#[test]
fn no_motion() {
    let mut m = Mission::table_i(Degrees::D5_9);
    m.goal = FlatState::default();
    assert_eq!(err(&m), PlanError::NoMotion);
}

#[test]
fn objectives_and_models_not_yet_available_are_refused_clearly() {
    let mut m = Mission::table_i(Degrees::D5_9);
    m.objective = Objective::Weighted(1.5);
    let e = plan(&m).unwrap_err().to_string();
    assert!(e.contains("objective.weighted") && e.contains("1.5"), "{e}");
    // The small-angle model (5) plans minimal time; with nothing to do it says so.
    let mut m = Mission::table_i(Degrees::D5_9);
    m.model = Model::SmallAngle;
    assert!(plan(&m).is_ok());
    m.goal = FlatState::default();
    assert_eq!(err(&m), PlanError::NoMotion);
}

#[test]
fn what_the_small_angle_model_does_not_plan_is_refused_clearly() {
    let mut m = Mission::table_i(Degrees::D5_9);
    m.model = Model::SmallAngle;
    m.objective = Objective::Energy;
    let e = plan(&m).unwrap_err();
    assert!(matches!(e, PlanError::Unsupported { .. }), "{e}");
    let mut m = Mission::table_i(Degrees::D5_9);
    m.model = Model::SmallAngle;
    m.limits.pitch_max = Some(0.2);
    assert!(matches!(
        plan(&m).unwrap_err(),
        PlanError::Unsupported { .. }
    ));
}

/// Extreme but finite inputs: every answer is a plan with finite numbers or an error;
/// never a panic, never a NaN.
#[test]
fn extreme_inputs_give_finite_plans_or_errors() {
    let mut seed = 0x2545_f491_4f6c_dd1du64;
    let mut next = move || {
        seed ^= seed << 13;
        seed ^= seed >> 7;
        seed ^= seed << 17;
        seed
    };
    let value = |next: &mut dyn FnMut() -> u64| -> f64 {
        let r = next();
        let mag = [0.0, 1e-300, 1e-12, 1e-3, 1.0, 1e3, 1e12, 1e300][(r % 8) as usize];
        if r & 8 == 0 {
            mag
        } else {
            -mag
        }
    };
    for k in 0..3000 {
        let mut m = Mission::table_i(if k % 2 == 0 {
            Degrees::D5_9
        } else {
            Degrees::D3_7
        });
        if k % 3 == 0 {
            m.model = Model::SmallAngle;
        }
        let kxy = m.degrees.k_xy();
        let kz = m.degrees.k_z();
        for j in 0..=kxy {
            m.start.x[j] = value(&mut next);
            m.goal.y[j] = value(&mut next);
        }
        for j in 0..=kz {
            m.goal.z[j] = value(&mut next);
            m.start.yaw[j] = value(&mut next);
        }
        if k % 7 == 1 {
            m.objective = Objective::Energy;
        }
        if k % 11 == 2 {
            m.limits.pitch_max = Some(0.2);
        }
        if k % 5 == 0 {
            m.vehicle.mass = value(&mut next).abs().max(1e-300);
            m.vehicle.inertia[0] = value(&mut next).abs().max(1e-300);
        }
        match plan(&m) {
            Ok(p) => {
                assert!(p.tf.is_finite() && p.tf > 0.0, "mission {k}: t_f {}", p.tf);
                assert!(
                    p.energy.is_finite(),
                    "mission {k}: J {} t_f {} {m:?}",
                    p.energy,
                    p.tf
                );
                for e in &p.extrema {
                    assert!(e.min.is_finite() && e.max.is_finite(), "mission {k}: {e:?}");
                }
            }
            Err(e) => {
                let _ = e.to_string();
            }
        }
    }
}
