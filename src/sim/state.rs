//! The vehicle's state: position, velocity, attitude and angular rates.

use core::ops::{Add, Mul};

/// The 12 states of model (1): positions `(x, y, z)`, their velocities, the attitude
/// `(theta, phi, psi)` (pitch, roll, yaw, 3-2-1 rotation) and the attitude rates.
#[derive(Clone, Copy, Debug, PartialEq, Default)]
pub struct State {
    /// `(x, y, z)` in m, Earth frame.
    pub pos: [f64; 3],
    /// `(x', y', z')` in m/s.
    pub vel: [f64; 3],
    /// `(theta, phi, psi)` in rad.
    pub att: [f64; 3],
    /// `(theta', phi', psi')` in rad/s.
    pub rate: [f64; 3],
}

impl State {
    /// At rest (hovering, level) at `(x, y, z)` with yaw `psi`.
    pub const fn at_rest(x: f64, y: f64, z: f64, psi: f64) -> Self {
        State {
            pos: [x, y, z],
            vel: [0.0; 3],
            att: [0.0, 0.0, psi],
            rate: [0.0; 3],
        }
    }

    /// The state as one vector `(pos, vel, att, rate)`.
    pub fn to_array(&self) -> [f64; 12] {
        let mut a = [0.0; 12];
        a[0..3].copy_from_slice(&self.pos);
        a[3..6].copy_from_slice(&self.vel);
        a[6..9].copy_from_slice(&self.att);
        a[9..12].copy_from_slice(&self.rate);
        a
    }

    /// Inverse of [`State::to_array`].
    pub fn from_array(a: &[f64; 12]) -> Self {
        let p = |i: usize| [a[i], a[i + 1], a[i + 2]];
        State {
            pos: p(0),
            vel: p(3),
            att: p(6),
            rate: p(9),
        }
    }

    /// Whether every component is finite.
    pub fn is_finite(&self) -> bool {
        self.to_array().iter().all(|v| v.is_finite())
    }
}

impl Add for State {
    type Output = State;
    fn add(self, o: State) -> State {
        let (a, b) = (self.to_array(), o.to_array());
        let mut c = [0.0; 12];
        for i in 0..12 {
            c[i] = a[i] + b[i];
        }
        State::from_array(&c)
    }
}

impl Mul<f64> for State {
    type Output = State;
    fn mul(self, k: f64) -> State {
        let mut a = self.to_array();
        for v in a.iter_mut() {
            *v *= k;
        }
        State::from_array(&a)
    }
}
