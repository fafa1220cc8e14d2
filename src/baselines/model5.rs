//! Model (5) (small angles, no hovering assumption): the nominal inputs (19)-(21) and the
//! thrusts (23) they give. They are rational in the flat outputs' derivatives: `u2* =
//! theta*''` of (20) and `u3* = phi*''` of (21) divide by powers of `F1'' + g` and carry
//! `F1^(3)` and `F1^(4)`, which is why the paper could not give their extrema algebraically.
//!
//! [`SmallAngleModel::thrusts`] evaluates them at one instant; [`Model5Trajectory`] along a
//! reference for a given `t_f`; [`Model5Trajectory::sampled_extrema`] is the constraint
//! evaluation of Table I's first row (on a grid).

use planner::{Degrees, Vehicle, SIGNS};

use super::flat::FlatPolys;
use super::grid::{fixed, for_each_chunk, horner_chunk, GridPoints, MinMax, CHUNK};
use planner::TauPoly;

/// The flat-output derivatives that (19)-(21) need at one instant.
#[derive(Clone, Copy, Debug, Default, PartialEq)]
pub struct Model5Flat {
    /// `F1'', F1^(3), F1^(4)` (z).
    pub z: [f64; 3],
    /// `F2'', F2^(3), F2^(4)` (x).
    pub x: [f64; 3],
    /// `F3'', F3^(3), F3^(4)` (y).
    pub y: [f64; 3],
    /// `F4''` (yaw).
    pub yaw2: f64,
}

/// The constants of (19)-(21) and (23) for one vehicle.
#[derive(Clone, Copy, Debug, PartialEq)]
pub struct SmallAngleModel {
    g: f64,
    inv_umax: [f64; 4],
}

impl SmallAngleModel {
    /// For `vehicle` (input bounds (7)).
    pub fn new(vehicle: &Vehicle) -> Self {
        let u = vehicle.u_max();
        SmallAngleModel {
            g: vehicle.gravity,
            inv_umax: [1.0 / u[0], 1.0 / u[1], 1.0 / u[2], 1.0 / u[3]],
        }
    }

    /// The collective `F1'' + g`; model (5) is singular where it is not positive.
    #[inline]
    pub fn collective(&self, d: &Model5Flat) -> f64 {
        d.z[0] + self.g
    }

    /// The nominal inputs (19) with `theta*''` (20) and `phi*''` (21). Meaningful only
    /// where [`Self::collective`] is positive.
    #[inline(always)]
    pub fn inputs(&self, d: &Model5Flat) -> [f64; 4] {
        let c = d.z[0] + self.g;
        let inv = 1.0 / c;
        let (z3, z4) = (d.z[1], d.z[2]);
        // F^(4)/c - 2 F^(3) F1^(3)/c^2 + 2 F'' (F1^(3))^2/c^3 - F'' F1^(4)/c^2, Horner in 1/c.
        let second = |f: &[f64; 3]| {
            inv * (f[2] + inv * (-2.0 * f[1] * z3 - f[0] * z4 + 2.0 * f[0] * z3 * z3 * inv))
        };
        [c, second(&d.x), -second(&d.y), d.yaw2]
    }

    /// The nominal thrusts (23) with the inputs (19)-(21).
    #[inline(always)]
    pub fn thrusts(&self, d: &Model5Flat) -> [f64; 4] {
        let u = self.inputs(d);
        let n = [
            u[0] * self.inv_umax[0],
            u[1] * self.inv_umax[1],
            u[2] * self.inv_umax[2],
            u[3] * self.inv_umax[3],
        ];
        let mut t = [0.0; 4];
        for (i, ti) in t.iter_mut().enumerate() {
            let s = SIGNS[i];
            *ti = n[0] + 0.5 * (s[0] * n[1] + s[1] * n[2] + s[2] * n[3]);
        }
        t
    }

    /// The nominal pitch and roll of (30) under model (5):
    /// `theta* = F2'' / (F1'' + g)`, `phi* = -F3'' / (F1'' + g)`.
    #[inline(always)]
    pub fn angles(&self, d: &Model5Flat) -> [f64; 2] {
        let inv = 1.0 / (d.z[0] + self.g);
        [d.x[0] * inv, -d.y[0] * inv]
    }
}

/// Extrema over a set of instants: of each thrust (23), of pitch and roll (30), and the
/// smallest collective `F1'' + g`.
#[derive(Clone, Copy, Debug, PartialEq)]
pub struct Model5Extrema {
    /// Smallest thrust of each rotor.
    pub thrust_min: [f64; 4],
    /// Largest thrust of each rotor.
    pub thrust_max: [f64; 4],
    /// Smallest `(theta*, phi*)` (only when asked for).
    pub angle_min: [f64; 2],
    /// Largest `(theta*, phi*)` (only when asked for).
    pub angle_max: [f64; 2],
    /// Smallest `F1'' + g`.
    pub collective_min: f64,
}

/// The model-(5) quantities along one reference trajectory: the time derivatives that
/// (19)-(21) need, as polynomials in `tau`, formed once per `t_f`.
#[derive(Clone, Copy, Debug, PartialEq)]
pub struct Model5Trajectory {
    degrees: Degrees,
    /// `[F1'', F1^(3), F1^(4), F4'']` in `tau`.
    pub z_yaw: [TauPoly; 4],
    /// `[F2'', F2^(3), F2^(4), F3'', F3^(3), F3^(4)]` in `tau`.
    pub xy: [TauPoly; 6],
}

impl Model5Trajectory {
    /// The derivative polynomials of reference `f` of duration `tf`.
    #[inline]
    pub fn new(degrees: Degrees, f: &FlatPolys, tf: f64) -> Self {
        let d = |p: &TauPoly, r| p.time_derivative(r, tf);
        Model5Trajectory {
            degrees,
            z_yaw: [d(&f.z, 2), d(&f.z, 3), d(&f.z, 4), d(&f.yaw, 2)],
            xy: [
                d(&f.x, 2),
                d(&f.x, 3),
                d(&f.x, 4),
                d(&f.y, 2),
                d(&f.y, 3),
                d(&f.y, 4),
            ],
        }
    }

    /// The derivatives at `tau`.
    pub fn flat_at(&self, tau: f64) -> Model5Flat {
        let zy: [f64; 4] = core::array::from_fn(|i| self.z_yaw[i].eval(tau));
        let xy: [f64; 6] = core::array::from_fn(|i| self.xy[i].eval(tau));
        to_flat(&zy, &xy)
    }

    /// Extrema of the thrusts (and, with `angles`, of pitch and roll) over `grid`.
    pub fn sampled_extrema(
        &self,
        model: &SmallAngleModel,
        grid: GridPoints,
        angles: bool,
    ) -> Model5Extrema {
        // Coefficient counts of F1'', F1^(3), F1^(4) (F4'' as F1'') and F2'', F2^(3), F2^(4)
        // (F3 as F2); F1^(4) of a cubic is zero (one zero coefficient).
        match self.degrees {
            Degrees::D3_7 => self.sampled::<2, 1, 1, 6, 5, 4>(model, grid, angles),
            Degrees::D5_9 => self.sampled::<4, 3, 2, 8, 7, 6>(model, grid, angles),
        }
    }

    #[inline]
    fn sampled<
        const Z2: usize,
        const Z3: usize,
        const Z4: usize,
        const X2: usize,
        const X3: usize,
        const X4: usize,
    >(
        &self,
        model: &SmallAngleModel,
        grid: GridPoints,
        angles: bool,
    ) -> Model5Extrema {
        let zy = &self.z_yaw;
        let (z2, z3, z4, w2) = (
            fixed::<Z2>(&zy[0]),
            fixed::<Z3>(&zy[1]),
            fixed::<Z4>(&zy[2]),
            fixed::<Z2>(&zy[3]),
        );
        let xy = &self.xy;
        let (x2, x3, x4) = (
            fixed::<X2>(&xy[0]),
            fixed::<X3>(&xy[1]),
            fixed::<X4>(&xy[2]),
        );
        let (y2, y3, y4) = (
            fixed::<X2>(&xy[3]),
            fixed::<X3>(&xy[4]),
            fixed::<X4>(&xy[5]),
        );
        let mut thrust = [MinMax::default(); 4];
        let mut angle = [MinMax::default(); 2];
        let mut collective = MinMax::default();
        for_each_chunk(grid, |tau| {
            let (vz2, vz3, vz4, vw2) = (
                horner_chunk(&z2, tau),
                horner_chunk(&z3, tau),
                horner_chunk(&z4, tau),
                horner_chunk(&w2, tau),
            );
            let (vx2, vx3, vx4) = (
                horner_chunk(&x2, tau),
                horner_chunk(&x3, tau),
                horner_chunk(&x4, tau),
            );
            let (vy2, vy3, vy4) = (
                horner_chunk(&y2, tau),
                horner_chunk(&y3, tau),
                horner_chunk(&y4, tau),
            );
            let flat = |i: usize| Model5Flat {
                z: [vz2[i], vz3[i], vz4[i]],
                x: [vx2[i], vx3[i], vx4[i]],
                y: [vy2[i], vy3[i], vy4[i]],
                yaw2: vw2[i],
            };
            let mut t = [[0.0; CHUNK]; 4];
            let mut c = [0.0; CHUNK];
            for i in 0..CHUNK {
                let d = flat(i);
                c[i] = model.collective(&d);
                let ti = model.thrusts(&d);
                for r in 0..4 {
                    t[r][i] = ti[r];
                }
            }
            collective.add(&c);
            for r in 0..4 {
                thrust[r].add(&t[r]);
            }
            if angles {
                let mut a = [[0.0; CHUNK]; 2];
                for i in 0..CHUNK {
                    let ai = model.angles(&flat(i));
                    a[0][i] = ai[0];
                    a[1][i] = ai[1];
                }
                angle[0].add(&a[0]);
                angle[1].add(&a[1]);
            }
        });
        let mut e = Model5Extrema {
            thrust_min: [0.0; 4],
            thrust_max: [0.0; 4],
            angle_min: [f64::INFINITY; 2],
            angle_max: [f64::NEG_INFINITY; 2],
            collective_min: collective.get().0,
        };
        for r in 0..4 {
            (e.thrust_min[r], e.thrust_max[r]) = thrust[r].get();
        }
        if angles {
            for r in 0..2 {
                (e.angle_min[r], e.angle_max[r]) = angle[r].get();
            }
        }
        e
    }
}

#[inline(always)]
fn to_flat(zy: &[f64; 4], xy: &[f64; 6]) -> Model5Flat {
    Model5Flat {
        z: [zy[0], zy[1], zy[2]],
        x: [xy[0], xy[1], xy[2]],
        y: [xy[3], xy[4], xy[5]],
        yaw2: zy[3],
    }
}

#[cfg(test)]
mod tests {
    use super::super::flat::FlatReference;
    use super::super::grid::Grid;
    use super::*;
    use planner::{nominal_thrusts, FlatSample, Mission, Model};

    #[test]
    fn agrees_with_the_planner_crate_formula() {
        for deg in [Degrees::D3_7, Degrees::D5_9] {
            let mut m = Mission::table_i(deg);
            m.start.yaw = [0.0, 0.3, 0.0];
            m.goal.x[1] = 0.4;
            let tf = 6.0;
            let f = FlatReference::new(&m).at(tf);
            let tr = Model5Trajectory::new(deg, &f, tf);
            let model = SmallAngleModel::new(&m.vehicle);
            for &tau in &[0.0, 0.21, 0.5, 0.9, 1.0] {
                let d = |p: &TauPoly| -> [f64; 5] {
                    core::array::from_fn(|r| p.time_derivative(r, tf).eval(tau))
                };
                let s = FlatSample {
                    x: d(&f.x),
                    y: d(&f.y),
                    z: d(&f.z),
                    yaw: d(&f.yaw),
                };
                let want = nominal_thrusts(&m.vehicle, Model::SmallAngle, &s);
                let got = model.thrusts(&tr.flat_at(tau));
                for i in 0..4 {
                    assert!(
                        (got[i] - want[i]).abs() < 1e-12,
                        "{deg:?} rotor {i} at {tau}"
                    );
                }
            }
            // The chunked sampler sees the same values as the plain evaluation.
            let grid = Grid { step: 0.05 }.points(tf);
            let e = tr.sampled_extrema(&model, grid, true);
            let mut max0 = f64::NEG_INFINITY;
            for k in 0..grid.regular {
                max0 = max0.max(model.thrusts(&tr.flat_at(k as f64 * grid.dtau))[0]);
            }
            assert!((e.thrust_max[0] - max0).abs() < 1e-12);
        }
    }
}
