//! Fixed-step integrators: explicit Euler (the paper's MATLAB/Simulink ODE1) and RK4.
//!
//! The input is held constant over a step (sampled-data control: the controller runs once
//! per step on the measurement at the step's start).

use super::{Plant, SimVehicle, State};

/// The integration scheme (`"euler"` or `"rk4"` in scenario files).
#[derive(Clone, Copy, Debug, PartialEq, Eq, serde::Deserialize)]
#[serde(rename_all = "lowercase")]
pub enum Integrator {
    /// Explicit Euler, `s + h f(s)`: Simulink's ODE1, the paper's (§V).
    Euler,
    /// Classical fourth-order Runge-Kutta.
    Rk4,
}

impl Integrator {
    /// The name used in scenario files: `"euler"` or `"rk4"`.
    pub const fn name(self) -> &'static str {
        match self {
            Integrator::Euler => "euler",
            Integrator::Rk4 => "rk4",
        }
    }

    /// The state one step `h` later under the held input `u`.
    pub fn step(self, plant: Plant, v: &SimVehicle, s: &State, u: &[f64; 4], h: f64) -> State {
        let f = |x: &State| plant.derivative(v, x, u);
        match self {
            Integrator::Euler => *s + f(s) * h,
            Integrator::Rk4 => {
                let k1 = f(s);
                let k2 = f(&(*s + k1 * (0.5 * h)));
                let k3 = f(&(*s + k2 * (0.5 * h)));
                let k4 = f(&(*s + k3 * h));
                *s + (k1 + k2 * 2.0 + k3 * 2.0 + k4) * (h / 6.0)
            }
        }
    }
}
