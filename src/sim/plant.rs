//! The simulated plant: the nonlinear model (1) with drag, or the linear model (6).

use super::{SimVehicle, State};

/// Which model the simulator integrates (`"nonlinear"` or `"linear"` in scenario files).
#[derive(Clone, Copy, Debug, PartialEq, Eq, serde::Deserialize)]
#[serde(rename_all = "lowercase")]
pub enum Plant {
    /// The nonlinear model (1), with the drag terms `k1..k6`.
    Nonlinear,
    /// The linear hover model (6): `x'' = g theta`, `y'' = -g phi`, `z'' = u1 - g`,
    /// `theta'' = u2`, `phi'' = u3`, `psi'' = u4` (no drag), as in the paper's Figs. 5-6, 8-11.
    Linear,
}

impl Plant {
    /// The name used in scenario files: `"nonlinear"` or `"linear"`.
    pub const fn name(self) -> &'static str {
        match self {
            Plant::Nonlinear => "nonlinear",
            Plant::Linear => "linear",
        }
    }

    /// The time derivative of the state under the accelerations `u = (u1, u2, u3, u4)` of (2).
    ///
    /// Model (1):
    /// `x'' = u1 (cos phi sin theta cos psi + sin phi sin psi) - k1/m x'`,
    /// `y'' = u1 (cos phi sin theta sin psi - sin phi cos psi) - k2/m y'`,
    /// `z'' = -g + u1 cos phi cos theta - k3/m z'`,
    /// `theta'' = u2 - l k4/J1 theta'`, `phi'' = u3 - l k5/J2 phi'`, `psi'' = u4 - k6/J3 psi'`.
    pub fn derivative(self, v: &SimVehicle, s: &State, u: &[f64; 4]) -> State {
        let g = v.vehicle.gravity;
        let acc = match self {
            Plant::Nonlinear => {
                let [kx, ky, kz] = v.linear_drag();
                let [ka, kb, kc] = v.angular_drag();
                let [th, ph, ps] = s.att;
                let (sth, cth) = th.sin_cos();
                let (sph, cph) = ph.sin_cos();
                let (sps, cps) = ps.sin_cos();
                [
                    u[0] * (cph * sth * cps + sph * sps) - kx * s.vel[0],
                    u[0] * (cph * sth * sps - sph * cps) - ky * s.vel[1],
                    -g + u[0] * cph * cth - kz * s.vel[2],
                    u[1] - ka * s.rate[0],
                    u[2] - kb * s.rate[1],
                    u[3] - kc * s.rate[2],
                ]
            }
            Plant::Linear => [g * s.att[0], -g * s.att[1], u[0] - g, u[1], u[2], u[3]],
        };
        State {
            pos: s.vel,
            vel: [acc[0], acc[1], acc[2]],
            att: s.rate,
            rate: [acc[3], acc[4], acc[5]],
        }
    }
}
