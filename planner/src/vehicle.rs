//! The quadrotor's physical parameters and the normalisation (7)-(8) of its inputs.

/// Physical parameters of the quadrotor (paper §II, model (1)-(2)).
///
/// The default is the paper's vehicle (its ref. \[18\], with `T_max = 8 N`).
///
/// ```
/// let v = planner::Vehicle::default();
/// assert_eq!(v.mass, 2.0);
/// assert!((v.hover_thrust() - 0.6125).abs() < 1e-12); // m g / (4 T_max)
/// ```
#[derive(Clone, Copy, Debug, PartialEq)]
pub struct Vehicle {
    /// Mass `m` in kg.
    pub mass: f64,
    /// Arm length `l` (centre of gravity to rotor) in m.
    pub arm: f64,
    /// Moments of inertia `(J1, J2, J3)` in kg m^2.
    pub inertia: [f64; 3],
    /// Thrust-to-moment scaling factor `C` of (2).
    pub yaw_moment: f64,
    /// Largest thrust of one healthy rotor, `T_max`, in N.
    pub thrust_max: f64,
    /// Gravitational acceleration `g` in m/s^2.
    pub gravity: f64,
}

impl Default for Vehicle {
    fn default() -> Self {
        Vehicle {
            mass: 2.0,
            arm: 0.2,
            inertia: [1.25, 1.25, 2.5],
            yaw_moment: 1.0,
            thrust_max: 8.0,
            gravity: 9.8,
        }
    }
}

impl Vehicle {
    /// The input bounds `(u1max, u2max, u3max, u4max)` of (7):
    /// `4 T_max / m`, `2 l T_max / J1`, `2 l T_max / J2`, `2 C T_max / J3`.
    pub fn u_max(&self) -> [f64; 4] {
        let t = self.thrust_max;
        [
            4.0 * t / self.mass,
            2.0 * self.arm * t / self.inertia[0],
            2.0 * self.arm * t / self.inertia[1],
            2.0 * self.yaw_moment * t / self.inertia[2],
        ]
    }

    /// The normalised thrust every rotor gives in hover, `g / u1max = m g / (4 T_max)` (44).
    pub fn hover_thrust(&self) -> f64 {
        self.gravity / self.u_max()[0]
    }

    /// The largest loss of effectiveness that still lets the vehicle hold its height,
    /// `1 - m g / (4 T_max)` (46).
    ///
    /// ```
    /// assert!((planner::Vehicle::default().max_loss() - 0.3875).abs() < 1e-12);
    /// ```
    pub fn max_loss(&self) -> f64 {
        1.0 - self.hover_thrust()
    }
}
