//! The nominal normalised thrusts (23) from the flat outputs, under model (6) or (5).

use crate::{FlatSample, Model, Vehicle};

/// Signs of `(u2, u3, u4)` in `T_i` of (23); each of them enters with weight 1/2.
pub const SIGNS: [[f64; 3]; 4] = [
    [-1.0, -1.0, 1.0],
    [-1.0, 1.0, -1.0],
    [1.0, 1.0, 1.0],
    [1.0, -1.0, -1.0],
];

/// The nominal inputs `u*` of (28) (hover) or (19)-(21) (small angle) from flat outputs.
pub fn nominal_inputs(vehicle: &Vehicle, model: Model, f: &FlatSample) -> [f64; 4] {
    let g = vehicle.gravity;
    match model {
        Model::Hover => [f.z[2] + g, f.x[4] / g, -f.y[4] / g, f.yaw[2]],
        Model::SmallAngle => {
            let d = f.z[2] + g;
            let (z3, z4) = (f.z[3], f.z[4]);
            // (20) and (21).
            let th = f.x[4] / d - 2.0 * f.x[3] * z3 / (d * d)
                + 2.0 * f.x[2] * z3 * z3 / (d * d * d)
                - f.x[2] * z4 / (d * d);
            let ph = -(f.y[4] / d - 2.0 * f.y[3] * z3 / (d * d)
                + 2.0 * f.y[2] * z3 * z3 / (d * d * d)
                - f.y[2] * z4 / (d * d));
            [d, th, ph, f.yaw[2]]
        }
    }
}

/// The normalised thrusts `T_i = T_i / T_max` of (23) for given inputs `u`.
pub fn thrusts_from_inputs(vehicle: &Vehicle, u: &[f64; 4]) -> [f64; 4] {
    let um = vehicle.u_max();
    let n = [u[0] / um[0], u[1] / um[1], u[2] / um[2], u[3] / um[3]];
    let mut t = [0.0; 4];
    for (i, ti) in t.iter_mut().enumerate() {
        let s = SIGNS[i];
        *ti = n[0] + 0.5 * (s[0] * n[1] + s[1] * n[2] + s[2] * n[3]);
    }
    t
}

/// The nominal normalised thrusts (23) along flat outputs `f`.
#[inline]
pub fn nominal_thrusts(vehicle: &Vehicle, model: Model, f: &FlatSample) -> [f64; 4] {
    thrusts_from_inputs(vehicle, &nominal_inputs(vehicle, model, f))
}
