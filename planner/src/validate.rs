//! Input checks: every number finite and in range, derivatives the degree can carry, hover
//! possible with the losses (46), and (under 5/9) the boundary thrusts inside their bounds.

use crate::error::{End, PlanError};
use crate::{thrust, Degrees, FlatSample, FlatState, Mission, Model, Objective};

fn finite(field: &'static str, index: Option<u8>, v: f64) -> Result<(), PlanError> {
    if v.is_finite() {
        Ok(())
    } else {
        Err(PlanError::InvalidInput {
            field,
            index,
            value: v,
            requirement: "finite",
        })
    }
}

fn positive(field: &'static str, index: Option<u8>, v: f64) -> Result<(), PlanError> {
    if v.is_finite() && v > 0.0 {
        Ok(())
    } else {
        Err(PlanError::InvalidInput {
            field,
            index,
            value: v,
            requirement: "finite and > 0",
        })
    }
}

/// The documented ranges of the mission's numbers ([`crate::Mission`]): `(min, max, requirement)`.
pub(crate) mod range {
    /// Largest magnitude of a state entry (position, derivative, yaw), m, m/s, ... rad.
    pub const STATE_MAX: f64 = 1e6;
    /// `vehicle.mass`, kg.
    pub const MASS: (f64, f64, &str) = (1e-3, 1e4, "in [1e-3, 1e4] kg (the documented range)");
    /// `vehicle.arm`, m.
    pub const ARM: (f64, f64, &str) = (1e-3, 1e2, "in [1e-3, 1e2] m (the documented range)");
    /// `vehicle.inertia`, kg m^2.
    pub const INERTIA: (f64, f64, &str) =
        (1e-6, 1e6, "in [1e-6, 1e6] kg m^2 (the documented range)");
    /// `vehicle.yaw_moment` (C of (2)).
    pub const YAW_MOMENT: (f64, f64, &str) = (1e-4, 1e4, "in [1e-4, 1e4] (the documented range)");
    /// `vehicle.thrust_max`, N.
    pub const THRUST_MAX: (f64, f64, &str) = (1e-3, 1e7, "in [1e-3, 1e7] N (the documented range)");
    /// `vehicle.gravity`, m/s^2.
    pub const GRAVITY: (f64, f64, &str) =
        (1e-2, 1e3, "in [1e-2, 1e3] m/s^2 (the documented range)");
    /// `horizon`, s.
    pub const HORIZON: (f64, f64, &str) = (1e-3, 1e6, "in [1e-3, 1e6] s (the documented range)");
    /// `limits.pitch_max`, `limits.roll_max`, rad.
    pub const ANGLE: (f64, f64, &str) = (
        1e-6,
        core::f64::consts::FRAC_PI_2,
        "in [1e-6, pi/2] rad (the documented range)",
    );
}

/// `v` positive and finite, then inside its documented range.
fn in_range(
    field: &'static str,
    index: Option<u8>,
    v: f64,
    (lo, hi, requirement): (f64, f64, &'static str),
) -> Result<(), PlanError> {
    positive(field, index, v)?;
    if (lo..=hi).contains(&v) {
        Ok(())
    } else {
        Err(PlanError::InvalidInput {
            field,
            index,
            value: v,
            requirement,
        })
    }
}

fn state(fields: [&'static str; 4], s: &FlatState, degrees: Degrees) -> Result<(), PlanError> {
    let axes: [(&'static str, &[f64], usize); 4] = [
        (fields[0], &s.x, degrees.k_xy()),
        (fields[1], &s.y, degrees.k_xy()),
        (fields[2], &s.z, degrees.k_z()),
        (fields[3], &s.yaw, degrees.k_z()),
    ];
    for (field, values, k) in axes {
        for (i, &v) in values.iter().enumerate() {
            finite(field, Some(i as u8), v)?;
            let a = libm::fabs(v);
            if a > range::STATE_MAX {
                return Err(PlanError::InvalidInput {
                    field,
                    index: Some(i as u8),
                    value: v,
                    requirement: "in [-1e6, 1e6] (the documented range)",
                });
            }
            if i > k && v != 0.0 {
                return Err(PlanError::TooManyDerivatives {
                    field,
                    order: i as u8,
                    max_order: k as u8,
                    degrees,
                });
            }
        }
    }
    Ok(())
}

/// Check everything about `m` that does not depend on `t_f`.
pub(crate) fn mission(m: &Mission) -> Result<(), PlanError> {
    // Nearly every mission passes: the ranges are tested at once, without a branch per
    // field; only a mission that fails one takes the field-by-field way, which names it.
    // (Not where f64 is software: there every comparison is a call, and the combined test
    // would only add flash.)
    if cfg!(soft_f64) || !numbers_in_range(m) {
        numbers(m)?;
    }
    hover_and_ends(m)
}

/// `true` only if [`numbers`] accepts `m` (the same tests, combined without a branch or an
/// error per field: each range's lower end is positive, so `lo <= v <= hi` is also
/// "finite and > 0", and `|v| <= STATE_MAX` is also "finite"; NaN fails every comparison).
fn numbers_in_range(m: &Mission) -> bool {
    let v = &m.vehicle;
    let within = |x: f64, (lo, hi, _): (f64, f64, &str)| lo <= x && x <= hi;
    let mut ok = within(v.mass, range::MASS)
        & within(v.arm, range::ARM)
        & within(v.inertia[0], range::INERTIA)
        & within(v.inertia[1], range::INERTIA)
        & within(v.inertia[2], range::INERTIA)
        & within(v.yaw_moment, range::YAW_MOMENT)
        & within(v.thrust_max, range::THRUST_MAX)
        & within(v.gravity, range::GRAVITY)
        & within(m.horizon, range::HORIZON);
    let l = &m.limits;
    ok &= (0.0..0.5).contains(&l.margin);
    for d in l.loss {
        ok &= (0.0..1.0).contains(&d);
    }
    for a in [l.pitch_max, l.roll_max] {
        ok &= !matches!(a, Some(a) if !within(a, range::ANGLE));
    }
    if let Objective::Weighted(a) = m.objective {
        ok &= (0.0..=1.0).contains(&a);
    }
    let (kxy, kz) = (m.degrees.k_xy(), m.degrees.k_z());
    for s in [&m.start, &m.goal] {
        let axes: [(&[f64], usize); 4] = [(&s.x, kxy), (&s.y, kxy), (&s.z, kz), (&s.yaw, kz)];
        for (values, k) in axes {
            for (i, &x) in values.iter().enumerate() {
                ok &= (libm::fabs(x) <= range::STATE_MAX) & (i <= k || x == 0.0);
            }
        }
    }
    ok
}

/// The numbers' checks of [`mission`], field by field: the first that fails is the error.
fn numbers(m: &Mission) -> Result<(), PlanError> {
    let v = &m.vehicle;
    in_range("vehicle.mass", None, v.mass, range::MASS)?;
    in_range("vehicle.arm", None, v.arm, range::ARM)?;
    for (i, &j) in v.inertia.iter().enumerate() {
        in_range("vehicle.inertia", Some(i as u8), j, range::INERTIA)?;
    }
    in_range("vehicle.yaw_moment", None, v.yaw_moment, range::YAW_MOMENT)?;
    in_range("vehicle.thrust_max", None, v.thrust_max, range::THRUST_MAX)?;
    in_range("vehicle.gravity", None, v.gravity, range::GRAVITY)?;
    in_range("horizon", None, m.horizon, range::HORIZON)?;
    let l = &m.limits;
    if !(l.margin.is_finite() && (0.0..0.5).contains(&l.margin)) {
        return Err(PlanError::InvalidInput {
            field: "limits.margin",
            index: None,
            value: l.margin,
            requirement: "in [0, 0.5)",
        });
    }
    for (i, &d) in l.loss.iter().enumerate() {
        if !(d.is_finite() && (0.0..1.0).contains(&d)) {
            return Err(PlanError::InvalidInput {
                field: "limits.loss",
                index: Some(i as u8),
                value: d,
                requirement: "in [0, 1)",
            });
        }
    }
    if let Some(p) = l.pitch_max {
        in_range("limits.pitch_max", None, p, range::ANGLE)?;
    }
    if let Some(r) = l.roll_max {
        in_range("limits.roll_max", None, r, range::ANGLE)?;
    }
    if let Objective::Weighted(a) = m.objective {
        if !(a.is_finite() && (0.0..=1.0).contains(&a)) {
            return Err(PlanError::InvalidInput {
                field: "objective.weighted",
                index: None,
                value: a,
                requirement: "in [0, 1]",
            });
        }
    }
    state(
        ["start.x", "start.y", "start.z", "start.yaw"],
        &m.start,
        m.degrees,
    )?;
    state(
        ["goal.x", "goal.y", "goal.z", "goal.yaw"],
        &m.goal,
        m.degrees,
    )
}

/// The checks of [`mission`] that need the numbers in range: hover possible with each
/// rotor's loss, and (5/9, hover model) the boundary thrusts inside their bounds.
fn hover_and_ends(m: &Mission) -> Result<(), PlanError> {
    let (v, l) = (&m.vehicle, &m.limits);
    // (46)/(47): steady hover needs rho <= m g / (4 T_max) <= 1 - delta_i - rho.
    let h = v.hover_thrust();
    for i in 0..4 {
        let (lo, hi) = l.thrust_bounds(i);
        let upper_ok = l.skip_upper[i] || h <= hi;
        if !upper_ok || h < lo {
            return Err(PlanError::HoverImpossible {
                rotor: i as u8,
                hover_thrust: h,
                loss: l.loss[i],
                margin: l.margin,
                max_loss: 1.0 - h - l.margin,
            });
        }
    }

    // Under 5/9 the thrusts at tau = 0 and tau = 1 are fixed by the boundary values.
    if m.degrees == Degrees::D5_9 && m.model == Model::Hover {
        for (end, s) in [(End::Start, &m.start), (End::Goal, &m.goal)] {
            let f = FlatSample {
                x: s.x,
                y: s.y,
                z: [s.z[0], s.z[1], s.z[2], 0.0, 0.0],
                yaw: [s.yaw[0], s.yaw[1], s.yaw[2], 0.0, 0.0],
            };
            let t = thrust::nominal_thrusts(v, Model::Hover, &f);
            for (i, &ti) in t.iter().enumerate() {
                let (lo, hi) = l.thrust_bounds(i);
                if ti < lo || (!l.skip_upper[i] && ti > hi) {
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
    Ok(())
}

/// The energy objectives and the angle bounds are planned under the hover model (6) only.
pub(crate) fn hover_model_only(mission: &Mission, what: &'static str) -> Result<(), PlanError> {
    if mission.model == Model::SmallAngle {
        return Err(PlanError::Unsupported { feature: what });
    }
    Ok(())
}

#[cfg(test)]
mod tests {
    use super::*;
    use std::boxed::Box;
    use std::vec::Vec;

    /// One change to a mission: the field set to a value.
    type Edit = Box<dyn Fn(&mut Mission, f64)>;

    /// The combined test accepts exactly what the field-by-field checks accept: every field
    /// at, just inside and just outside its range ends, NaN, infinities and zeros, under both
    /// degree pairs and objectives.
    #[test]
    fn the_combined_ranges_are_the_checks() {
        let values = |lo: f64, hi: f64| {
            [
                lo,
                hi,
                lo * (1.0 - 1e-16),
                hi * (1.0 + 1e-15),
                0.5 * (lo + hi),
                0.0,
                -0.0,
                -1.0,
                f64::NAN,
                f64::INFINITY,
                f64::NEG_INFINITY,
                1e300,
            ]
        };
        let mut cases = 0;
        for d in [Degrees::D5_9, Degrees::D3_7] {
            let base = Mission::table_i(d);
            let mut edits: Vec<Edit> = std::vec![
                Box::new(|m, x| m.vehicle.mass = x),
                Box::new(|m, x| m.vehicle.arm = x),
                Box::new(|m, x| m.vehicle.inertia[2] = x),
                Box::new(|m, x| m.vehicle.yaw_moment = x),
                Box::new(|m, x| m.vehicle.thrust_max = x),
                Box::new(|m, x| m.vehicle.gravity = x),
                Box::new(|m, x| m.horizon = x),
                Box::new(|m, x| m.limits.margin = x),
                Box::new(|m, x| m.limits.loss[3] = x),
                Box::new(|m, x| m.limits.pitch_max = Some(x)),
                Box::new(|m, x| m.limits.roll_max = Some(x)),
                Box::new(|m, x| m.objective = Objective::Weighted(x)),
            ];
            for k in 0..5 {
                edits.push(Box::new(move |m, x| m.goal.x[k] = x));
                edits.push(Box::new(move |m, x| m.start.y[k] = x));
            }
            for k in 0..3 {
                edits.push(Box::new(move |m, x| m.start.z[k] = x));
                edits.push(Box::new(move |m, x| m.goal.yaw[k] = x));
            }
            let ranges = [
                range::MASS,
                range::ARM,
                range::INERTIA,
                range::YAW_MOMENT,
                range::THRUST_MAX,
                range::GRAVITY,
                range::HORIZON,
                range::ANGLE,
            ]
            .map(|(lo, hi, _)| (lo, hi));
            let more = [(0.0, 0.5), (0.0, 1.0), (1.0, range::STATE_MAX)];
            for edit in &edits {
                for &(lo, hi) in ranges.iter().chain(&more) {
                    for x in values(lo, hi) {
                        let mut m = base;
                        edit(&mut m, x);
                        assert_eq!(numbers_in_range(&m), numbers(&m).is_ok(), "{x} in {m:?}");
                        cases += 1;
                    }
                }
            }
        }
        assert!(cases > 5000, "{cases}");
    }
}
