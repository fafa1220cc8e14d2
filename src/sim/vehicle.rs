//! The simulated vehicle: the planner's [`Vehicle`] plus the drag coefficients of model (1).

use planner::Vehicle;

/// Drag coefficients `k1..k6` of model (1): `k1..k3` on the translational velocities
/// (N s/m), `k4..k6` on the angular rates.
///
/// The default is the paper's (its ref. \[18\]): `k1 = k2 = k3 = 0.01`, `k4 = k5 = k6 = 0.012`.
pub const DEFAULT_DRAG: [f64; 6] = [0.01, 0.01, 0.01, 0.012, 0.012, 0.012];

/// A quadrotor as the simulator sees it: the physical parameters of the planner's
/// [`Vehicle`] (mass, arm, inertia, `C`, `T_max`, `g`) and the drag of model (1).
///
/// ```
/// let v = quadplan::sim::SimVehicle::default();
/// assert_eq!(v.drag[0], 0.01);
/// assert_eq!(v.vehicle.mass, 2.0);
/// ```
#[derive(Clone, Copy, Debug, PartialEq)]
pub struct SimVehicle {
    /// Mass, arm, inertia, `C`, `T_max`, `g`.
    pub vehicle: Vehicle,
    /// Drag coefficients `k1..k6` of (1).
    pub drag: [f64; 6],
}

impl Default for SimVehicle {
    fn default() -> Self {
        SimVehicle {
            vehicle: Vehicle::default(),
            drag: DEFAULT_DRAG,
        }
    }
}

impl SimVehicle {
    /// Translational drag accelerations per unit velocity `k_i / m`, i = 1..3, of (1).
    pub fn linear_drag(&self) -> [f64; 3] {
        let m = self.vehicle.mass;
        [self.drag[0] / m, self.drag[1] / m, self.drag[2] / m]
    }

    /// Rotational drag accelerations per unit rate of (1): `l k4 / J1`, `l k5 / J2`, `k6 / J3`.
    pub fn angular_drag(&self) -> [f64; 3] {
        let v = &self.vehicle;
        [
            v.arm * self.drag[3] / v.inertia[0],
            v.arm * self.drag[4] / v.inertia[1],
            self.drag[5] / v.inertia[2],
        ]
    }

    /// The accelerations `(u1, u2, u3, u4)` of (2) produced by rotor thrusts `T` in N.
    ///
    /// The yaw row uses `C / J3`, consistent with `u4max = 2 C T_max / J3` of (7) (the
    /// printed (2) has `J2` there, a typo).
    pub fn inputs_from_thrusts(&self, t: &[f64; 4]) -> [f64; 4] {
        let v = &self.vehicle;
        let (l, c) = (v.arm, v.yaw_moment);
        let [j1, j2, j3] = v.inertia;
        [
            (t[0] + t[1] + t[2] + t[3]) / v.mass,
            l / j1 * (-t[0] - t[1] + t[2] + t[3]),
            l / j2 * (-t[0] + t[1] + t[2] - t[3]),
            c / j3 * (t[0] - t[1] + t[2] - t[3]),
        ]
    }
}
