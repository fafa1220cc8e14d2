//! The flat state of the simulated vehicle: where a replanned reference must start.
//!
//! The positions and their first derivatives are states; the higher derivatives come from the
//! state and the applied input through the controller's design model ((4) or (6)):
//!
//! - `z'' = u1 - g - k3/m z'`, `psi'' = u4 - k6/J3 psi'`;
//! - `x'' = U theta - k1/m x'`, `x''' = U' theta + U theta' - k1/m x''`,
//!   `x'''' = U'' theta + 2 U' theta' + U theta'' - k1/m x'''` with `theta'' = u2 - l k4/J1 theta'`;
//! - `y'' = -U phi - k2/m y'` and so on;
//!
//! where `U = u1` (model (4)) or `g` (model (6), no drag), `u` the input delivered over the
//! last step, and `U'`, `U''` the collective's rates as the controller last computed them
//! ([`super::ControlOutput::collective`]). On the linear plant (6) with the hover design model
//! these are the plant's exact derivatives.

use planner::{Degrees, FlatState};

use super::{DesignModel, FlatnessController, State};

/// The vehicle's flat state (x, y to the 4th derivative, z and yaw to the 2nd) from its state
/// `s`, the delivered input `u` and the collective rates `(U', U'')`.
pub fn vehicle_flat_state(
    ctrl: &FlatnessController,
    s: &State,
    u: &[f64; 4],
    collective_rates: [f64; 2],
) -> FlatState {
    let g = ctrl.vehicle.vehicle.gravity;
    let ([kx, ky, kz], [ka, kb, kc]) = ctrl.design_drag();
    let (cu, cu_d, cu_dd) = match ctrl.design {
        DesignModel::SmallAngle => (u[0], collective_rates[0], collective_rates[1]),
        DesignModel::Hover => (g, 0.0, 0.0),
    };
    let (th, th_d) = (s.att[0], s.rate[0]);
    let th_dd = u[1] - ka * th_d;
    let x2 = cu * th - kx * s.vel[0];
    let x3 = cu_d * th + cu * th_d - kx * x2;
    let x4 = cu_dd * th + 2.0 * cu_d * th_d + cu * th_dd - kx * x3;

    let (ph, ph_d) = (s.att[1], s.rate[1]);
    let ph_dd = u[2] - kb * ph_d;
    let y2 = -cu * ph - ky * s.vel[1];
    let y3 = -cu_d * ph - cu * ph_d - ky * y2;
    let y4 = -cu_dd * ph - 2.0 * cu_d * ph_d - cu * ph_dd - ky * y3;

    FlatState {
        x: [s.pos[0], s.vel[0], x2, x3, x4],
        y: [s.pos[1], s.vel[1], y2, y3, y4],
        z: [s.pos[2], s.vel[2], u[0] - g - kz * s.vel[2]],
        yaw: [s.att[2], s.rate[2], u[3] - kc * s.rate[2]],
    }
}

/// `f` without the derivatives the degrees cannot impose (x, y beyond the 3rd and z, yaw
/// beyond the 1st under 3/7): the planner refuses them ([`planner::PlanError::TooManyDerivatives`]).
pub fn truncate_to(degrees: Degrees, f: &FlatState) -> FlatState {
    let mut out = *f;
    let (kxy, kz) = (degrees.k_xy(), degrees.k_z());
    for i in (kxy + 1)..5 {
        out.x[i] = 0.0;
        out.y[i] = 0.0;
    }
    for i in (kz + 1)..3 {
        out.z[i] = 0.0;
        out.yaw[i] = 0.0;
    }
    out
}
