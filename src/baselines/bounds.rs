//! The bounds of (29)/(32)/(47) and how far a trajectory is from keeping them.

use planner::{Constraint, Limits, Side};

/// The admissible intervals of one mission.
#[derive(Clone, Copy, Debug, PartialEq)]
pub struct Bounds {
    /// Rotor `i`'s lower bound `rho`.
    pub lower: [f64; 4],
    /// Rotor `i`'s upper bound `1 - delta_i - rho` (47); `+inf` when `skip_upper[i]`.
    pub upper: [f64; 4],
    /// `|theta*| <= pitch_max` (32), when set.
    pub pitch: Option<f64>,
    /// `|phi*| <= roll_max` (32), when set.
    pub roll: Option<f64>,
}

/// The largest violation of any constraint: `value <= 0` means every bound is kept.
#[derive(Clone, Copy, Debug, PartialEq)]
pub struct Violation {
    /// `max(lower - min, max - upper)` over the constraints (thrust or angle units).
    pub value: f64,
    /// The constraint that attains it.
    pub constraint: Constraint,
}

impl Bounds {
    /// From the mission's limits.
    pub fn new(limits: &Limits) -> Self {
        let mut lower = [0.0; 4];
        let mut upper = [0.0; 4];
        for i in 0..4 {
            let (lo, hi) = limits.thrust_bounds(i);
            lower[i] = lo;
            upper[i] = if limits.skip_upper[i] {
                f64::INFINITY
            } else {
                hi
            };
        }
        Bounds {
            lower,
            upper,
            pitch: limits.pitch_max,
            roll: limits.roll_max,
        }
    }

    /// The worst thrust violation given each rotor's smallest and largest thrust.
    #[inline]
    pub fn thrust_violation(&self, min: &[f64; 4], max: &[f64; 4]) -> Violation {
        let mut worst = Violation {
            value: f64::NEG_INFINITY,
            constraint: Constraint::Thrust {
                rotor: 0,
                side: Side::Lower,
            },
        };
        for i in 0..4 {
            let lo = self.lower[i] - min[i];
            let hi = max[i] - self.upper[i];
            // A NaN extremum counts as a violation.
            if lo > worst.value || lo.is_nan() {
                worst = Violation {
                    value: lo,
                    constraint: Constraint::Thrust {
                        rotor: i as u8,
                        side: Side::Lower,
                    },
                };
            }
            if hi > worst.value || hi.is_nan() {
                worst = Violation {
                    value: hi,
                    constraint: Constraint::Thrust {
                        rotor: i as u8,
                        side: Side::Upper,
                    },
                };
            }
        }
        worst
    }

    /// `worst` updated with the pitch (`angle = 0`) or roll (`angle = 1`) range `[min, max]`.
    #[inline]
    pub fn angle_violation(&self, worst: Violation, angle: usize, min: f64, max: f64) -> Violation {
        let bound = if angle == 0 { self.pitch } else { self.roll };
        let Some(b) = bound else { return worst };
        let make = |side| {
            if angle == 0 {
                Constraint::Pitch { side }
            } else {
                Constraint::Roll { side }
            }
        };
        let mut w = worst;
        let lo = -b - min;
        let hi = max - b;
        if lo > w.value || lo.is_nan() {
            w = Violation {
                value: lo,
                constraint: make(Side::Lower),
            };
        }
        if hi > w.value || hi.is_nan() {
            w = Violation {
                value: hi,
                constraint: make(Side::Upper),
            };
        }
        w
    }

    /// Whether any angle bound is set.
    pub fn has_angles(&self) -> bool {
        self.pitch.is_some() || self.roll.is_some()
    }
}
