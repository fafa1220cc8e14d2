//! Model (6) (hovering assumption): the nominal thrusts (23) with the inputs (28) are
//! polynomials in `tau`, formed here once per candidate `t_f`.
//!
//! `u1* = F1'' + g`, `u2* = F2^(4) / g`, `u3* = -F3^(4) / g`, `u4* = F4''` (28), and
//! `T_i = u1/u1max + (s2 u2/u2max + s3 u3/u3max + s4 u4/u4max) / 2` (23).

use planner::{Vehicle, SIGNS};

use super::flat::FlatPolys;
use planner::TauPoly;

/// The constants of (28) and (23) for one vehicle.
#[derive(Clone, Copy, Debug, PartialEq)]
pub struct HoverModel {
    g: f64,
    /// The factors of `F1''`, `F2^(4)`, `F3^(4)`, `F4''` in `u_i / u_imax`.
    scale: [f64; 4],
    /// `g / u1max`, the hover thrust.
    hover: f64,
}

impl HoverModel {
    /// For `vehicle` (input bounds (7)).
    pub fn new(vehicle: &Vehicle) -> Self {
        let u = vehicle.u_max();
        let g = vehicle.gravity;
        HoverModel {
            g,
            scale: [1.0 / u[0], 1.0 / (g * u[1]), -1.0 / (g * u[2]), 1.0 / u[3]],
            hover: g / u[0],
        }
    }

    /// The four nominal thrusts `T_i(tau)` (23) with (28), for reference `f` of duration `tf`.
    #[inline]
    pub fn thrust_polys(&self, f: &FlatPolys, tf: f64) -> [TauPoly; 4] {
        let inputs = [
            f.z.time_derivative(2, tf),
            f.x.time_derivative(4, tf),
            f.y.time_derivative(4, tf),
            f.yaw.time_derivative(2, tf),
        ];
        let mut t = [TauPoly::zero(1); 4];
        for (i, ti) in t.iter_mut().enumerate() {
            ti.c[0] = self.hover;
            let s = SIGNS[i];
            let w = [1.0, 0.5 * s[0], 0.5 * s[1], 0.5 * s[2]];
            for j in 0..4 {
                ti.add_scaled(w[j] * self.scale[j], &inputs[j]);
            }
        }
        t
    }

    /// The nominal pitch and roll of (30) under the hovering assumption:
    /// `theta* = F2'' / g`, `phi* = -F3'' / g`.
    #[inline]
    pub fn angle_polys(&self, f: &FlatPolys, tf: f64) -> [TauPoly; 2] {
        let mut th = f.x.time_derivative(2, tf);
        let mut ph = f.y.time_derivative(2, tf);
        for c in &mut th.c[..th.len] {
            *c /= self.g;
        }
        for c in &mut ph.c[..ph.len] {
            *c /= -self.g;
        }
        [th, ph]
    }
}

#[cfg(test)]
mod tests {
    use super::super::flat::FlatReference;
    use super::*;
    use planner::{nominal_thrusts, Degrees, FlatSample, Mission, Model};

    #[test]
    fn agrees_with_the_planner_crate_formula() {
        let mut m = Mission::table_i(Degrees::D5_9);
        m.start.yaw = [0.0, 0.3, -0.1];
        m.start.x[4] = 0.2;
        let tf = 7.0;
        let f = FlatReference::new(&m).at(tf);
        let t = HoverModel::new(&m.vehicle).thrust_polys(&f, tf);
        for &tau in &[0.0, 0.13, 0.5, 0.77, 1.0] {
            let d = |p: &TauPoly| {
                let mut o = [0.0; 5];
                for (r, v) in o.iter_mut().enumerate() {
                    *v = p.time_derivative(r, tf).eval(tau);
                }
                o
            };
            let s = FlatSample {
                x: d(&f.x),
                y: d(&f.y),
                z: d(&f.z),
                yaw: d(&f.yaw),
            };
            let want = nominal_thrusts(&m.vehicle, Model::Hover, &s);
            for i in 0..4 {
                assert!(
                    (t[i].eval(tau) - want[i]).abs() < 1e-12,
                    "rotor {i} at {tau}"
                );
            }
        }
    }
}
