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
    )?;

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
