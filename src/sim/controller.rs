//! The flatness-based tracking controller (13)-(15).
//!
//! Derived for model (4) (small angles, drag kept, yaw 0), the flat outputs' derivatives
//! are computed from the (measured) state through that model:
//!
//! - z: `e1 = F1* - z`, `u1_bar = F1*'' + K11 e1' + K12 e1` (14), `u1 = u1_bar + k3/m z' + g` (15).
//!   In closed loop `z'' = u1_bar`, hence `u1' = u1_bar' + k3/m u1_bar` with
//!   `u1_bar' = F1*''' + K11 (F1*'' - u1_bar) + K12 (F1*' - z')`, and `u1''` likewise.
//! - x: `x'' = u1 theta - k1/m x'`, `x''' = u1' theta + u1 theta' - k1/m x''` (model (4));
//!   `u2_bar = F2*'''' + K21 e2''' + K22 e2'' + K23 e2' + K24 e2` (14). Imposing
//!   `x'''' = u1'' theta + 2 u1' theta' + u1 theta'' - k1/m x''' = u2_bar` gives the
//!   `theta''` of (12) with `F2''''` replaced by `u2_bar` (the `theta_bar''` of (15)), and
//!   `u2 = theta_bar'' + l k4/J1 theta'` (15).
//! - y: the same with `y'' = -u1 phi - k2/m y'`, `u3 = phi_bar'' + l k5/J2 phi'` (15).
//! - yaw: `u4_bar = F4*'' + K41 e4' + K42 e4`, `u4 = u4_bar + k6/J3 psi'` (15).
//!
//! With the hover design model (6) instead (the paper's for its linear-model runs, §V-D/E)
//! `u1` is replaced by `g` in the x/y channels (so `u1' = u1'' = 0`) and the drag by 0:
//! `u2 = u2_bar / g - ...`, exactly the inverse of (6).

use planner::FlatSample;

use super::{Gains, SimVehicle, State};

/// The model the controller is derived from (`"small-angle"` or `"hover"` in scenario
/// files).
#[derive(Clone, Copy, Debug, PartialEq, Eq, serde::Deserialize)]
#[serde(rename_all = "kebab-case")]
pub enum DesignModel {
    /// Model (4): small angles, drag kept, yaw 0 (the paper's §III controller).
    SmallAngle,
    /// Model (6): hovering assumption `u1 = g` in x/y, no drag.
    Hover,
}

impl DesignModel {
    /// The name used in scenario files: `"small-angle"` or `"hover"`.
    pub const fn name(self) -> &'static str {
        match self {
            DesignModel::SmallAngle => "small-angle",
            DesignModel::Hover => "hover",
        }
    }
}

/// The smallest collective acceleration, as a fraction of `g`, the x/y channels divide by.
/// Below it (free fall, flip) the inversion of (12) is meaningless; the division is guarded.
pub const MIN_COLLECTIVE: f64 = 0.1;

/// The flatness-based controller (14)-(15).
///
/// ```
/// use quadplan::sim::{DesignModel, FlatnessController, Poles, SimVehicle, State};
/// use planner::FlatSample;
///
/// let c = FlatnessController::new(SimVehicle::default(), DesignModel::SmallAngle,
///                                 Poles::default().gains().unwrap());
/// let r = FlatSample { z: [1.0, 0.0, 0.0, 0.0, 0.0], ..FlatSample::default() };
/// let out = c.control(&State::at_rest(0.0, 0.0, 1.0, 0.0), &r);
/// // at rest on the reference: hover, every rotor at m g / (4 T_max)
/// assert!(out.thrusts.iter().all(|t| (t - 0.6125).abs() < 1e-12));
/// ```
#[derive(Clone, Copy, Debug, PartialEq)]
pub struct FlatnessController {
    /// The vehicle it is designed for (mass, inertia, drag ...).
    pub vehicle: SimVehicle,
    /// The design model.
    pub design: DesignModel,
    /// The gains `K_ij` of (14).
    pub gains: Gains,
}

/// What the controller computes in one call.
#[derive(Clone, Copy, Debug, PartialEq)]
pub struct ControlOutput {
    /// The accelerations `(u1, u2, u3, u4)` of (15).
    pub u: [f64; 4],
    /// The normalised rotor thrusts `T_i / T_max` that give `u`, by (23).
    pub thrusts: [f64; 4],
    /// The auxiliary inputs `(u1_bar, u2_bar, u3_bar, u4_bar)` of (14).
    pub aux: [f64; 4],
    /// The vehicle's flat outputs as the controller computes them from the state:
    /// x, y to the 3rd derivative, z to the 2nd (`= u1_bar`), yaw to the 1st; higher
    /// entries 0.
    pub flat: FlatSample,
    /// The collective acceleration acting in x/y and its first two derivatives,
    /// `(u1, u1', u1'')` (model (4)) or `(g, 0, 0)` (model (6)).
    pub collective: [f64; 3],
}

impl FlatnessController {
    /// A controller for `vehicle`, derived from `design`, with `gains`.
    pub fn new(vehicle: SimVehicle, design: DesignModel, gains: Gains) -> Self {
        FlatnessController {
            vehicle,
            design,
            gains,
        }
    }

    /// The drag terms the design model keeps: `(k1/m, k2/m, k3/m)` and
    /// `(l k4/J1, l k5/J2, k6/J3)`, or zeros under model (6).
    pub fn design_drag(&self) -> ([f64; 3], [f64; 3]) {
        match self.design {
            DesignModel::SmallAngle => (self.vehicle.linear_drag(), self.vehicle.angular_drag()),
            DesignModel::Hover => ([0.0; 3], [0.0; 3]),
        }
    }

    /// The control (14)-(15) for the measured state `s` and the reference `r` at the same time.
    pub fn control(&self, s: &State, r: &FlatSample) -> ControlOutput {
        let g = self.vehicle.vehicle.gravity;
        let k = &self.gains;
        let ([kx, ky, kz], [ka, kb, kc]) = self.design_drag();

        // z channel (14)-(15).
        let (z0, z1) = (s.pos[2], s.vel[2]);
        let u1b = r.z[2] + k.z[0] * (r.z[1] - z1) + k.z[1] * (r.z[0] - z0);
        let u1 = u1b + kz * z1 + g;
        // closed loop z'' = u1_bar, z''' = u1_bar'.
        let u1b_d = r.z[3] + k.z[0] * (r.z[2] - u1b) + k.z[1] * (r.z[1] - z1);
        let u1b_dd = r.z[4] + k.z[0] * (r.z[3] - u1b_d) + k.z[1] * (r.z[2] - u1b);
        let collective = match self.design {
            DesignModel::SmallAngle => [u1, u1b_d + kz * u1b, u1b_dd + kz * u1b_d],
            DesignModel::Hover => [g, 0.0, 0.0],
        };
        let [cu, cu_d, cu_dd] = collective;
        let cu_div = cu.max(MIN_COLLECTIVE * g);

        // x channel: x'' = U theta - kx x', x''' = U' theta + U theta' - kx x''.
        let (th, th_d) = (s.att[0], s.rate[0]);
        let x = [
            s.pos[0],
            s.vel[0],
            cu * th - kx * s.vel[0],
            0.0, // filled below
        ];
        let x3 = cu_d * th + cu * th_d - kx * x[2];
        let x = [x[0], x[1], x[2], x3];
        let u2b = r.x[4] + dot4(&k.x, &err4(&r.x, &x));
        let th_dd = (u2b - cu_dd * th - 2.0 * cu_d * th_d + kx * x[3]) / cu_div;
        let u2 = th_dd + ka * th_d;

        // y channel: y'' = -U phi - ky y'.
        let (ph, ph_d) = (s.att[1], s.rate[1]);
        let y2 = -cu * ph - ky * s.vel[1];
        let y3 = -cu_d * ph - cu * ph_d - ky * y2;
        let y = [s.pos[1], s.vel[1], y2, y3];
        let u3b = r.y[4] + dot4(&k.y, &err4(&r.y, &y));
        let ph_dd = -(u3b + cu_dd * ph + 2.0 * cu_d * ph_d + ky * y[3]) / cu_div;
        let u3 = ph_dd + kb * ph_d;

        // yaw channel.
        let (ps, ps_d) = (s.att[2], s.rate[2]);
        let u4b = r.yaw[2] + k.yaw[0] * (r.yaw[1] - ps_d) + k.yaw[1] * (r.yaw[0] - ps);
        let u4 = u4b + kc * ps_d;

        let u = [u1, u2, u3, u4];
        ControlOutput {
            u,
            thrusts: planner::thrusts_from_inputs(&self.vehicle.vehicle, &u),
            aux: [u1b, u2b, u3b, u4b],
            flat: FlatSample {
                x: [x[0], x[1], x[2], x[3], 0.0],
                y: [y[0], y[1], y[2], y[3], 0.0],
                z: [z0, z1, u1b, 0.0, 0.0],
                yaw: [ps, ps_d, 0.0, 0.0, 0.0],
            },
            collective,
        }
    }
}

/// Errors `(e''', e'', e', e)` of a 4th-order channel, `e = F* - F`.
fn err4(r: &[f64; 5], f: &[f64; 4]) -> [f64; 4] {
    [r[3] - f[3], r[2] - f[2], r[1] - f[1], r[0] - f[0]]
}

fn dot4(a: &[f64; 4], b: &[f64; 4]) -> f64 {
    a[0] * b[0] + a[1] * b[1] + a[2] * b[2] + a[3] * b[3]
}
