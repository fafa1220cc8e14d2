//! What the planner is asked: boundary states of the flat outputs, the vehicle, the limits.

use crate::Vehicle;

/// The degrees of the reference polynomials (17)/(18).
///
/// Each flat output is the unique polynomial of degree `2k+1` that meets the derivatives
/// `0..=k` at both ends.
#[derive(Clone, Copy, Debug, PartialEq, Eq, Hash)]
pub enum Degrees {
    /// z and yaw of degree 3 (k = 1), x and y of degree 7 (k = 3).
    D3_7,
    /// z and yaw of degree 5 (k = 2), x and y of degree 9 (k = 4): the paper's choice.
    D5_9,
}

impl Degrees {
    /// Highest derivative imposed at each end for z and yaw (F1, F4).
    pub const fn k_z(self) -> usize {
        match self {
            Degrees::D3_7 => 1,
            Degrees::D5_9 => 2,
        }
    }
    /// Highest derivative imposed at each end for x and y (F2, F3).
    pub const fn k_xy(self) -> usize {
        match self {
            Degrees::D3_7 => 3,
            Degrees::D5_9 => 4,
        }
    }
    /// The name used in mission files: `"3/7"` or `"5/9"`.
    pub const fn name(self) -> &'static str {
        match self {
            Degrees::D3_7 => "3/7",
            Degrees::D5_9 => "5/9",
        }
    }
}

/// The planning model: which inputs parametrise the thrusts.
#[derive(Clone, Copy, Debug, PartialEq, Eq, Hash)]
pub enum Model {
    /// Model (6), inputs (28): hovering assumption, every thrust a polynomial in t.
    Hover,
    /// Model (5), inputs (19)-(21): small angles, thrusts rational in the flat outputs.
    SmallAngle,
}

/// What the planner minimises over the feasible `t_f`.
#[derive(Clone, Copy, Debug, PartialEq)]
pub enum Objective {
    /// The mission time `t_f - t0`, problem (29)/(32)/(47).
    Time,
    /// The energy index `J` of (34), problem (39).
    Energy,
    /// `alpha (t_f - t0) + (1 - alpha) J`, problem (40), `alpha` in `[0, 1]`.
    Weighted(f64),
}

/// A state of the four flat outputs: value then derivatives with respect to time.
///
/// `x[0]` is the position, `x[1]` the velocity, ... `x[4]` the snap. Under 3/7 the
/// reference polynomials carry x, y up to the 3rd and z, yaw up to the 1st derivative; a
/// nonzero entry beyond that is refused ([`crate::PlanError::TooManyDerivatives`]).
#[derive(Clone, Copy, Debug, PartialEq, Default)]
pub struct FlatState {
    /// F2 = x and its derivatives up to the 4th (m, m/s, ...).
    pub x: [f64; 5],
    /// F3 = y and its derivatives up to the 4th.
    pub y: [f64; 5],
    /// F1 = z and its derivatives up to the 2nd.
    pub z: [f64; 3],
    /// F4 = yaw (rad) and its derivatives up to the 2nd.
    pub yaw: [f64; 3],
}

/// The flat outputs and their time derivatives `0..=4` at one instant.
#[derive(Clone, Copy, Debug, PartialEq, Default)]
pub struct FlatSample {
    /// x and its derivatives.
    pub x: [f64; 5],
    /// y and its derivatives.
    pub y: [f64; 5],
    /// z and its derivatives.
    pub z: [f64; 5],
    /// yaw and its derivatives.
    pub yaw: [f64; 5],
}

impl FlatState {
    /// At rest at the given position and yaw.
    pub const fn at_rest(x: f64, y: f64, z: f64, yaw: f64) -> Self {
        FlatState {
            x: [x, 0.0, 0.0, 0.0, 0.0],
            y: [y, 0.0, 0.0, 0.0, 0.0],
            z: [z, 0.0, 0.0],
            yaw: [yaw, 0.0, 0.0],
        }
    }
}

/// Constraints on the trajectory.
#[derive(Clone, Copy, Debug, PartialEq)]
pub struct Limits {
    /// Safety margin `rho` of (29): every normalised thrust in `[rho, 1 - delta_i - rho]`.
    /// Must lie in `[0, 0.5)`.
    pub margin: f64,
    /// Loss of effectiveness `delta_i` of each rotor (41), in `[0, 1)`: the upper bound of
    /// rotor `i` becomes `1 - delta_i - rho` (47).
    pub loss: [f64; 4],
    /// Bound on the nominal pitch `|theta*|` of (30)-(32), rad.
    pub pitch_max: Option<f64>,
    /// Bound on the nominal roll `|phi*|` of (30)-(32), rad.
    pub roll_max: Option<f64>,
    /// Leave out rotor `i`'s upper thrust bound. Not for flight: it reproduces the paper's
    /// 6.67 s and 7.39 s, which hold only without rotor 2's upper bound (paper-numbers.md).
    pub skip_upper: [bool; 4],
}

impl Default for Limits {
    fn default() -> Self {
        Limits {
            margin: 0.1,
            loss: [0.0; 4],
            pitch_max: None,
            roll_max: None,
            skip_upper: [false; 4],
        }
    }
}

impl Limits {
    /// The admissible interval `[lower, upper]` of rotor `i`'s normalised thrust (47).
    /// (`+ 0.0` makes a margin of `-0` the bound `0`.)
    pub fn thrust_bounds(&self, rotor: usize) -> (f64, f64) {
        // A rotor beyond 0..4 has no bounds (NaN), never a panic.
        let loss = self.loss.get(rotor).copied().unwrap_or(f64::NAN);
        (self.margin + 0.0, 1.0 - loss - self.margin)
    }
}

/// Default upper end of the searched interval of `t_f`, in s.
pub const DEFAULT_HORIZON: f64 = 1000.0;

/// A planning problem: from `start` at `t0 = 0` to `goal` at `t_f`.
///
/// # Accepted values
///
/// The planner answers for missions inside these ranges and refuses the rest with
/// [`crate::PlanError::InvalidInput`], naming the field, the value and the range:
///
/// | field | range |
/// |---|---|
/// | every entry of `start` and `goal` (positions, derivatives, yaw) | `[-1e6, 1e6]` (m, m/s, ..., rad) |
/// | `vehicle.mass` | `[1e-3, 1e4]` kg |
/// | `vehicle.arm` | `[1e-3, 1e2]` m |
/// | `vehicle.inertia` | `[1e-6, 1e6]` kg m^2 each |
/// | `vehicle.yaw_moment` | `[1e-4, 1e4]` |
/// | `vehicle.thrust_max` | `[1e-3, 1e7]` N |
/// | `vehicle.gravity` | `[1e-2, 1e3]` m/s^2 |
/// | `horizon` | `[1e-3, 1e6]` s |
/// | `limits.margin` | `[0, 0.5)` |
/// | `limits.loss` | `[0, 1)` each |
/// | `limits.pitch_max`, `limits.roll_max` | `[1e-6, pi/2]` rad |
/// | `objective` weighted `alpha` | `[0, 1]` |
///
/// ```
/// use planner::{Mission, FlatState};
/// let m = Mission::rest_to_rest(FlatState::at_rest(20.0, 30.0, 4.0, 0.0));
/// assert_eq!(m.limits.margin, 0.1);
/// ```
#[derive(Clone, Copy, Debug, PartialEq)]
pub struct Mission {
    /// Degrees of the reference polynomials.
    pub degrees: Degrees,
    /// Planning model.
    pub model: Model,
    /// What to minimise.
    pub objective: Objective,
    /// The vehicle.
    pub vehicle: Vehicle,
    /// Flat state at `t0 = 0`.
    pub start: FlatState,
    /// Flat state at `t_f`.
    pub goal: FlatState,
    /// Bounds to keep.
    pub limits: Limits,
    /// Largest `t_f` searched, s.
    pub horizon: f64,
}

impl Default for Mission {
    fn default() -> Self {
        Mission {
            degrees: Degrees::D5_9,
            model: Model::Hover,
            objective: Objective::Time,
            vehicle: Vehicle::default(),
            start: FlatState::default(),
            goal: FlatState::default(),
            limits: Limits::default(),
            horizon: DEFAULT_HORIZON,
        }
    }
}

impl Mission {
    /// From rest at the origin to `goal`, everything else default (5/9, hover model, rho = 0.1).
    pub fn rest_to_rest(goal: FlatState) -> Self {
        Mission {
            goal,
            ..Mission::default()
        }
    }

    /// The paper's Table I mission: rest to rest from the origin to (x, y, z) = (20, 30, 4),
    /// rho = 0.1, with the given degrees.
    pub fn table_i(degrees: Degrees) -> Self {
        Mission {
            degrees,
            ..Mission::rest_to_rest(FlatState::at_rest(20.0, 30.0, 4.0, 0.0))
        }
    }

    /// Start and goal relative to the start's position (x, y, z and yaw values): the
    /// dynamics are translation invariant (only derivatives enter (23) and (30)), and the
    /// generated coefficients then see the move itself, not two large nearby numbers. The
    /// offset returns only in the plan's polynomials' constant terms ([`Mission::offset`]).
    pub(crate) fn relative_ends(&self) -> (FlatState, FlatState) {
        let o = self.offset();
        let mut start = self.start;
        let mut goal = self.goal;
        for (k, &ok) in o.iter().enumerate() {
            let (a, b) = match k {
                0 => (&mut start.z[0], &mut goal.z[0]),
                1 => (&mut start.x[0], &mut goal.x[0]),
                2 => (&mut start.y[0], &mut goal.y[0]),
                _ => (&mut start.yaw[0], &mut goal.yaw[0]),
            };
            *a = 0.0;
            *b -= ok;
        }
        (start, goal)
    }

    /// The start's z, x, y and yaw values (the order of the generated flat outputs).
    pub(crate) fn offset(&self) -> [f64; 4] {
        [
            self.start.z[0],
            self.start.x[0],
            self.start.y[0],
            self.start.yaw[0],
        ]
    }
}
