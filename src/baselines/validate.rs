//! The input checks the baselines make before planning, with the planner's error type:
//! every number finite and in range, no boundary derivative the degrees cannot carry,
//! hover possible with each rotor's loss (46)/(47), the boundary thrusts of model (6)
//! inside their bounds, and something to plan.

use planner::{Degrees, End, FlatState, Mission, Model, PlanError, Vehicle};

fn invalid(
    field: &'static str,
    index: Option<u8>,
    value: f64,
    requirement: &'static str,
) -> PlanError {
    PlanError::InvalidInput {
        field,
        index,
        value,
        requirement,
    }
}

fn positive(field: &'static str, index: Option<u8>, v: f64) -> Result<(), PlanError> {
    if v.is_finite() && v > 0.0 {
        Ok(())
    } else {
        Err(invalid(field, index, v, "finite and > 0"))
    }
}

fn vehicle(v: &Vehicle) -> Result<(), PlanError> {
    positive("vehicle.mass", None, v.mass)?;
    positive("vehicle.arm", None, v.arm)?;
    for (i, &j) in v.inertia.iter().enumerate() {
        positive("vehicle.inertia", Some(i as u8), j)?;
    }
    positive("vehicle.yaw_moment", None, v.yaw_moment)?;
    positive("vehicle.thrust_max", None, v.thrust_max)?;
    positive("vehicle.gravity", None, v.gravity)
}

fn state(s: &FlatState, names: [&'static str; 4], degrees: Degrees) -> Result<(), PlanError> {
    let outputs: [(&'static str, &[f64], usize); 4] = [
        (names[0], &s.x, degrees.k_xy()),
        (names[1], &s.y, degrees.k_xy()),
        (names[2], &s.z, degrees.k_z()),
        (names[3], &s.yaw, degrees.k_z()),
    ];
    for (field, values, k) in outputs {
        for (order, &v) in values.iter().enumerate() {
            if !v.is_finite() {
                return Err(invalid(field, Some(order as u8), v, "finite"));
            }
            if order > k && v != 0.0 {
                return Err(PlanError::TooManyDerivatives {
                    field,
                    order: order as u8,
                    max_order: k as u8,
                    degrees,
                });
            }
        }
    }
    Ok(())
}

/// Checks `mission` for planning under `model`; `Ok` when it can be planned.
pub fn check(mission: &Mission, model: Model) -> Result<(), PlanError> {
    vehicle(&mission.vehicle)?;
    let d = mission.degrees;
    state(
        &mission.start,
        ["start.x", "start.y", "start.z", "start.yaw"],
        d,
    )?;
    state(&mission.goal, ["goal.x", "goal.y", "goal.z", "goal.yaw"], d)?;
    let l = &mission.limits;
    if !(l.margin.is_finite() && (0.0..0.5).contains(&l.margin)) {
        return Err(invalid("limits.margin", None, l.margin, "in [0, 0.5)"));
    }
    for (i, &v) in l.loss.iter().enumerate() {
        if !(v.is_finite() && (0.0..1.0).contains(&v)) {
            return Err(invalid("limits.loss", Some(i as u8), v, "in [0, 1)"));
        }
    }
    if let Some(p) = l.pitch_max {
        positive("limits.pitch_max", None, p)?;
    }
    if let Some(r) = l.roll_max {
        positive("limits.roll_max", None, r)?;
    }
    positive("horizon", None, mission.horizon)?;
    let v = &mission.vehicle;
    let hover = v.hover_thrust();
    for i in 0..4 {
        let (lo, hi) = l.thrust_bounds(i);
        let hi = if l.skip_upper[i] { f64::INFINITY } else { hi };
        if hover < lo || hover > hi {
            return Err(PlanError::HoverImpossible {
                rotor: i as u8,
                hover_thrust: hover,
                loss: l.loss[i],
                margin: l.margin,
                max_loss: 1.0 - hover - l.margin,
            });
        }
    }
    if model == Model::Hover {
        // Under (28) the boundary thrusts do not depend on t_f.
        let g = v.gravity;
        for (end, s) in [(End::Start, &mission.start), (End::Goal, &mission.goal)] {
            let u = [s.z[2] + g, s.x[4] / g, -s.y[4] / g, s.yaw[2]];
            let t = planner::thrusts_from_inputs(v, &u);
            for (i, &ti) in t.iter().enumerate() {
                let (lo, hi) = l.thrust_bounds(i);
                let over = !l.skip_upper[i] && ti > hi;
                if ti < lo || over {
                    return Err(PlanError::BoundaryViolation {
                        end,
                        rotor: i as u8,
                        thrust: ti,
                        lower: lo,
                        upper: hi,
                    });
                }
            }
        }
    }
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
