//! The Cargo features `angles`, `energy` and `small-angle`: a mission that asks for one left
//! out of the build is refused with `PlanError::FeatureDisabled` naming the feature and the
//! field; with the feature in, the same mission plans. Written for every combination of
//! features: `cargo test -p planner --test features` (all on) and
//! `cargo test -p planner --no-default-features --test features` (all off, run by `.ci/run`).

use planner::{
    evaluate_at, plan, plan_min_time, unconstrained_energy_optimum, AngleConstraints, Degrees,
    EnergyIndex, Mission, Model, Objective, PlanError, ThrustConstraints,
};

/// A mission asking for one optional part, with the feature, the field and whether what
/// `plan_min_time` and `evaluate_at` plan depends on it (not for an objective).
struct Asks {
    mission: Mission,
    feature: &'static str,
    field: &'static str,
    enabled: bool,
    constraint: bool,
}

fn asks() -> Vec<Asks> {
    let mut out = Vec::new();
    for degrees in [Degrees::D3_7, Degrees::D5_9] {
        let base = Mission::table_i(degrees);
        let mut m = base;
        m.model = Model::SmallAngle;
        out.push(Asks {
            mission: m,
            feature: "small-angle",
            field: "model",
            enabled: cfg!(feature = "small-angle"),
            constraint: true,
        });
        let mut m = base;
        m.limits.pitch_max = Some(0.3);
        out.push(Asks {
            mission: m,
            feature: "angles",
            field: "limits.pitch_max",
            enabled: cfg!(feature = "angles"),
            constraint: true,
        });
        let mut m = base;
        m.limits.roll_max = Some(0.3);
        out.push(Asks {
            mission: m,
            feature: "angles",
            field: "limits.roll_max",
            enabled: cfg!(feature = "angles"),
            constraint: true,
        });
        for objective in [Objective::Energy, Objective::Weighted(0.5)] {
            let mut m = base;
            m.objective = objective;
            out.push(Asks {
                mission: m,
                feature: "energy",
                field: "objective",
                enabled: cfg!(feature = "energy"),
                constraint: false,
            });
        }
    }
    out
}

fn is_refusal(r: &Result<impl Sized, PlanError>, a: &Asks) -> bool {
    match r {
        Err(e @ PlanError::FeatureDisabled { feature, field, .. }) => {
            let msg = e.to_string();
            assert_eq!((*feature, *field), (a.feature, a.field), "{msg}");
            // The message names the field and how to get the feature.
            assert!(msg.starts_with(a.field), "{msg}");
            assert!(
                msg.contains(&format!("Cargo feature `{}`", a.feature)),
                "{msg}"
            );
            true
        }
        _ => false,
    }
}

#[test]
fn a_mission_asking_for_a_feature_left_out_is_refused_and_names_it() {
    for a in asks() {
        let r = plan(&a.mission);
        if a.enabled {
            let p = r.unwrap_or_else(|e| panic!("{} {}: {e}", a.feature, a.field));
            assert!(p.tf.is_finite() && p.tf > 0.0);
        } else {
            assert!(
                is_refusal(&r, &a),
                "{} {}: {:?}",
                a.feature,
                a.field,
                r.err()
            );
        }
        // What does not depend on the objective.
        let refused = !a.enabled && a.constraint;
        assert_eq!(is_refusal(&plan_min_time(&a.mission), &a), refused);
        assert_eq!(is_refusal(&evaluate_at(&a.mission, 8.0), &a), refused);
        let c = ThrustConstraints::new(&a.mission);
        assert_eq!(is_refusal(&c, &a), refused);
        if !refused {
            let e = c.unwrap().extrema_at(8.0);
            assert!(e.iter().all(|r| r.min.is_finite() && r.max.is_finite()));
        }
    }
}

#[test]
fn the_query_apis_of_a_feature_left_out_refuse_too() {
    let m = Mission::table_i(Degrees::D5_9);
    let r = AngleConstraints::new(&m);
    if cfg!(feature = "angles") {
        let [pitch, roll] = r.unwrap().extrema_at(7.0);
        assert!(pitch.max > 0.0 && roll.min < 0.0);
    } else {
        assert!(matches!(
            r.err(),
            Some(PlanError::FeatureDisabled {
                feature: "angles",
                ..
            })
        ));
    }
    let r = unconstrained_energy_optimum(&m);
    if cfg!(feature = "energy") {
        assert!((r.unwrap().tf - 5.9637).abs() < 1e-4); // paper section V-C
    } else {
        assert!(matches!(
            r.err(),
            Some(PlanError::FeatureDisabled {
                feature: "energy",
                ..
            })
        ));
    }
    // J (34) of a plan is always there.
    let j = EnergyIndex::new(&m).unwrap();
    assert!((j.at(7.39) - 11.3833).abs() < 1e-4);
}

#[test]
fn the_hover_minimal_time_planner_is_always_there() {
    // Table I, hover model (6): 3/7 and 5/9 (paper-numbers.md).
    for (degrees, tf) in [(Degrees::D3_7, 7.5253), (Degrees::D5_9, 6.9622)] {
        let m = Mission::table_i(degrees);
        let p = plan(&m).unwrap();
        assert!((p.tf - tf).abs() < 1e-4, "{}", p.tf);
        assert_eq!(plan_min_time(&m).unwrap().tf, p.tf);
        let b = evaluate_at(&m, p.tf).unwrap().binding;
        assert!((b.value - b.bound).abs() < 1e-9, "{b:?}");
    }
}

/// The energy `J` (34) of a plan is there in every build: by quadrature of its thrusts, the
/// generated primitive's (37) value to rounding.
#[test]
fn a_plan_has_its_energy_in_every_build() {
    for degrees in [Degrees::D3_7, Degrees::D5_9] {
        for moving in [false, true] {
            let mut m = Mission::table_i(degrees);
            if moving {
                m.start.x[1] = 1.5;
                m.start.z[1] = -0.3;
                m.goal.yaw[0] = 0.7;
                m.limits.loss[2] = 0.2;
            }
            let p = plan_min_time(&m).unwrap();
            let j = EnergyIndex::new(&m).unwrap().at(p.tf);
            assert!((p.energy - j).abs() <= 1e-12 * j, "{} vs {j}", p.energy);
            let e = evaluate_at(&m, 1.3 * p.tf).unwrap().energy;
            let j = EnergyIndex::new(&m).unwrap().at(1.3 * p.tf);
            assert!((e - j).abs() <= 1e-12 * j, "{e} vs {j}");
        }
    }
}

#[test]
fn bad_input_is_named_before_a_missing_feature() {
    let mut m = Mission::table_i(Degrees::D5_9);
    m.objective = Objective::Energy;
    m.model = Model::SmallAngle;
    m.limits.pitch_max = Some(0.2);
    m.vehicle.mass = f64::NAN;
    assert!(matches!(
        plan(&m).unwrap_err(),
        PlanError::InvalidInput {
            field: "vehicle.mass",
            ..
        }
    ));
}
