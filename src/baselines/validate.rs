//! The input checks the baselines make before planning: the planner's own
//! ([`planner::validate`]) under the model the baseline plans for, and something to plan.

use planner::{FlatState, Mission, Model, PlanError};

/// Checks `mission` for planning under `model`; `Ok` when it can be planned.
pub fn check(mission: &Mission, model: Model) -> Result<(), PlanError> {
    planner::validate(&Mission { model, ..*mission })?;
    let at_rest = |s: &FlatState| {
        s.x[1..]
            .iter()
            .chain(&s.y[1..])
            .chain(&s.z[1..])
            .chain(&s.yaw[1..])
            .all(|&v| v == 0.0)
    };
    if mission.start == mission.goal && at_rest(&mission.start) {
        return Err(PlanError::NoMotion);
    }
    Ok(())
}

#[cfg(test)]
mod tests {
    use super::*;
    use planner::{Degrees, End};

    #[test]
    fn names_the_field_value_and_bound() {
        let mut m = Mission::table_i(Degrees::D3_7);
        assert_eq!(check(&m, Model::Hover), Ok(()));
        m.vehicle.inertia[1] = -1.0;
        let e = check(&m, Model::Hover).unwrap_err();
        assert_eq!(
            e.to_string(),
            "invalid vehicle.inertia[1] = -1: must be finite and > 0"
        );
        let mut m = Mission::table_i(Degrees::D3_7);
        m.start.x[4] = 1.0;
        assert!(matches!(
            check(&m, Model::Hover),
            Err(PlanError::TooManyDerivatives {
                field: "start.x",
                order: 4,
                max_order: 3,
                ..
            })
        ));
        let mut m = Mission::table_i(Degrees::D5_9);
        m.limits.loss[3] = 0.35;
        assert!(matches!(
            check(&m, Model::Hover),
            Err(PlanError::HoverImpossible { rotor: 3, .. })
        ));
        let mut m = Mission::table_i(Degrees::D5_9);
        m.goal = m.start;
        assert_eq!(check(&m, Model::SmallAngle), Err(PlanError::NoMotion));
        let mut m = Mission::table_i(Degrees::D5_9);
        m.start.z[2] = 8.0;
        assert!(matches!(
            check(&m, Model::Hover),
            Err(PlanError::BoundaryViolation {
                end: End::Start,
                ..
            })
        ));
    }
}
