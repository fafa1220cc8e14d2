//! The independent certificate (`planner::verify`): it proves the planner's plans, finds the
//! violations of plans that are not feasible, and the minimality evidence fails for a
//! duration that is not minimal.

use planner::verify::{self, Condition, Minimality, NoPlanCheck, Verdict};
use planner::{evaluate_at, plan, Degrees, Mission, Model, PlanError};

fn missions() -> Vec<Mission> {
    let mut out = Vec::new();
    for degrees in [Degrees::D5_9, Degrees::D3_7] {
        for model in [Model::Hover, Model::SmallAngle] {
            let mut m = Mission::table_i(degrees);
            m.model = model;
            out.push(m);
        }
        let mut m = Mission::table_i(degrees);
        m.limits.pitch_max = Some(0.2);
        m.limits.roll_max = Some(0.25);
        out.push(m);
    }
    out
}

#[test]
fn certificate_proves_table_i_plans_with_tight_slack() {
    for m in missions() {
        let p = plan(&m).unwrap();
        let c = verify::certify(&p);
        assert!(c.verified(), "{m:?}: {c:?}");
        // The binding constraint's slack is proved within [0, 1e-9]: t_f is tight.
        let tight = c.iter().any(|(_, v)| {
            matches!(v, Verdict::Holds { slack_lo, slack_hi } if *slack_lo >= 0.0 && *slack_hi < 1e-9)
        });
        assert!(tight, "{m:?}: {c:?}");
        if m.model == Model::SmallAngle {
            assert_eq!(c.results[0].0, Condition::CollectiveThrust);
        }
        assert_eq!(verify::minimality(&p), Minimality::Shown, "{m:?}");
    }
}

#[test]
fn certificate_finds_the_violation_of_a_too_short_duration() {
    for m in missions() {
        let p = plan(&m).unwrap();
        let short = evaluate_at(&m, 0.98 * p.tf).unwrap();
        let c = verify::certify(&short);
        let (cond, v) = c.violation().expect("a violation");
        match v {
            Verdict::Fails {
                t_from,
                t_to,
                slack_hi,
            } => {
                assert!(
                    slack_hi < 0.0 && t_from <= t_to && t_to <= short.tf,
                    "{cond:?} {v:?}"
                );
            }
            _ => unreachable!(),
        }
        assert!(verify::witness(&short, None).is_some());
    }
}

#[test]
fn minimality_evidence_fails_for_a_duration_that_is_not_minimal() {
    let m = Mission::table_i(Degrees::D5_9);
    let p = plan(&m).unwrap();
    let long = evaluate_at(&m, 1.05 * p.tf).unwrap();
    assert!(verify::certify(&long).verified());
    assert!(matches!(
        verify::minimality(&long),
        Minimality::NoWitness { .. }
    ));
}

#[test]
fn no_plan_answers_are_rechecked() {
    // Hover impossible (46): rotor 4 lost 50 %.
    let mut m = Mission::table_i(Degrees::D5_9);
    m.limits.loss[3] = 0.5;
    let e = plan(&m).unwrap_err();
    assert!(matches!(e, PlanError::HoverImpossible { .. }));
    assert_eq!(verify::check_no_plan(&m, &e), NoPlanCheck::Confirmed);
    // A horizon too short.
    let mut m = Mission::table_i(Degrees::D5_9);
    m.horizon = 3.0;
    let e = plan(&m).unwrap_err();
    assert_eq!(verify::check_no_plan(&m, &e), NoPlanCheck::Confirmed);
    // A false "no feasible t_f" for a feasible mission is not confirmed.
    let m = Mission::table_i(Degrees::D3_7);
    let fake = PlanError::NoFeasibleTime {
        horizon: m.horizon,
        constraint: planner::Constraint::Thrust {
            rotor: 0,
            side: planner::Side::Upper,
        },
        violation: 1.0,
    };
    assert_eq!(verify::check_no_plan(&m, &fake), NoPlanCheck::NotConfirmed);
    // A false "hover impossible".
    let fake = PlanError::HoverImpossible {
        rotor: 0,
        hover_thrust: 0.6,
        loss: 0.0,
        margin: 0.1,
        max_loss: 0.3,
    };
    assert_eq!(verify::check_no_plan(&m, &fake), NoPlanCheck::NotConfirmed);
}

#[test]
fn ignore_upper_drops_the_upper_condition() {
    let mut m = Mission::table_i(Degrees::D5_9);
    m.limits.skip_upper[1] = true;
    let p = plan(&m).unwrap();
    let c = verify::certify(&p);
    assert!(c.verified());
    assert_eq!(c.len, 7);
    assert!(!c.iter().any(|(cond, _)| matches!(
        cond,
        Condition::Bound(planner::Constraint::Thrust {
            rotor: 1,
            side: planner::Side::Upper
        })
    )));
}

#[test]
fn certificate_encloses_the_energy_index() {
    for degrees in [Degrees::D5_9, Degrees::D3_7] {
        let m = Mission::table_i(degrees);
        let p = plan(&m).unwrap();
        let j = verify::certify(&p).energy.unwrap();
        assert!(j.lo <= j.hi && j.hi - j.lo < 1e-12 * j.hi, "{j:?}");
        assert!(
            (p.energy - j.lo).abs() < 1e-9 * j.hi,
            "{} vs {j:?}",
            p.energy
        );
        // Paper §V-C: J(7.39 s) = 11.3833 under 5/9.
        if degrees == Degrees::D5_9 {
            let q = evaluate_at(&m, 7.39).unwrap();
            let j = verify::certify(&q).energy.unwrap();
            assert!((j.lo - 11.3833).abs() < 1e-4, "{j:?}");
        }
    }
}
