//! The nominal normalised thrusts (23) from the flat outputs, under model (6) or (5).

use crate::{FlatSample, Model, Vehicle};

/// Signs of `(u2, u3, u4)` in `T_i` of (23); each of them enters with weight 1/2.
pub const SIGNS: [[f64; 3]; 4] = [
    [-1.0, -1.0, 1.0],
    [-1.0, 1.0, -1.0],
    [1.0, 1.0, 1.0],
    [1.0, -1.0, -1.0],
];

/// The arithmetic the thrust formulas are written in: `f64`, or `f64` with a bound on its
/// rounding ([`Rounded`]). The same operations in the same order for both.
pub(crate) trait Arith:
    Copy
    + core::ops::Add<Output = Self>
    + core::ops::Sub<Output = Self>
    + core::ops::Mul<Output = Self>
    + core::ops::Div<Output = Self>
    + core::ops::Neg<Output = Self>
{
    /// An exact constant (`2.0`, `0.5`, `+-1`).
    fn exact(x: f64) -> Self;
    /// A value computed once, within an ulp of its exact value (`u_max`).
    fn approx(x: f64) -> Self;
}

impl Arith for f64 {
    #[inline(always)]
    fn exact(x: f64) -> Self {
        x
    }
    #[inline(always)]
    fn approx(x: f64) -> Self {
        x
    }
}

/// A computed value and a bound on its distance from the exact value of the same formula
/// (running error analysis: each operation adds the rounding of its result, `eps |v|`, to the
/// propagated errors of its operands, to first order and beyond for products and quotients).
#[cfg(feature = "small-angle")]
#[derive(Clone, Copy, Debug)]
pub(crate) struct Rounded {
    pub v: f64,
    pub e: f64,
}

#[cfg(feature = "small-angle")]
impl Rounded {
    /// The result `v` of an operation whose operands carried the error `e`: plus its own
    /// rounding.
    fn after_op(v: f64, e: f64) -> Self {
        Rounded {
            v,
            e: e + f64::EPSILON * libm::fabs(v),
        }
    }
}

#[cfg(feature = "small-angle")]
impl core::ops::Add for Rounded {
    type Output = Self;
    fn add(self, b: Self) -> Self {
        Rounded::after_op(self.v + b.v, self.e + b.e)
    }
}

#[cfg(feature = "small-angle")]
impl core::ops::Sub for Rounded {
    type Output = Self;
    fn sub(self, b: Self) -> Self {
        Rounded::after_op(self.v - b.v, self.e + b.e)
    }
}

#[cfg(feature = "small-angle")]
impl core::ops::Mul for Rounded {
    type Output = Self;
    fn mul(self, b: Self) -> Self {
        let e = libm::fabs(self.v) * b.e + libm::fabs(b.v) * self.e + self.e * b.e;
        Rounded::after_op(self.v * b.v, e)
    }
}

#[cfg(feature = "small-angle")]
impl core::ops::Div for Rounded {
    type Output = Self;
    /// `|a/b - (a + da)/(b + db)| <= (|da| + |a/b| |db|) / (|b| - |db|)`; unbounded (`inf`)
    /// where `b`'s error reaches zero.
    fn div(self, b: Self) -> Self {
        let v = self.v / b.v;
        let room = libm::fabs(b.v) - b.e;
        let e = if room > 0.0 {
            (self.e + libm::fabs(v) * b.e) / room
        } else {
            f64::INFINITY
        };
        Rounded::after_op(v, e)
    }
}

#[cfg(feature = "small-angle")]
impl core::ops::Neg for Rounded {
    type Output = Self;
    fn neg(self) -> Self {
        Rounded {
            v: -self.v,
            e: self.e,
        }
    }
}

#[cfg(feature = "small-angle")]
impl Arith for Rounded {
    fn exact(x: f64) -> Self {
        Rounded { v: x, e: 0.0 }
    }
    fn approx(x: f64) -> Self {
        Rounded::after_op(x, 0.0)
    }
}

/// The inputs (19)-(21) of the small-angle model (5): `[D, theta, phi, psi'']` with `D = z'' +
/// g`, from `x = [x'', x''', x'''']`, the same of `y` and `z`, and `psi''`.
#[inline]
pub(crate) fn small_angle_inputs<T: Arith>(
    g: T,
    x: [T; 3],
    y: [T; 3],
    z: [T; 3],
    yaw2: T,
) -> [T; 4] {
    let two = T::exact(2.0);
    let d = z[0] + g;
    let (z3, z4) = (z[1], z[2]);
    // (20) and (21).
    let th = x[2] / d - two * x[1] * z3 / (d * d) + two * x[0] * z3 * z3 / (d * d * d)
        - x[0] * z4 / (d * d);
    let ph = -(y[2] / d - two * y[1] * z3 / (d * d) + two * y[0] * z3 * z3 / (d * d * d)
        - y[0] * z4 / (d * d));
    [d, th, ph, yaw2]
}

/// The nominal inputs `u*` of (28) (hover) or (19)-(21) (small angle) from flat outputs.
pub fn nominal_inputs(vehicle: &Vehicle, model: Model, f: &FlatSample) -> [f64; 4] {
    let g = vehicle.gravity;
    match model {
        Model::Hover => [f.z[2] + g, f.x[4] / g, -f.y[4] / g, f.yaw[2]],
        Model::SmallAngle => small_angle_inputs(
            g,
            [f.x[2], f.x[3], f.x[4]],
            [f.y[2], f.y[3], f.y[4]],
            [f.z[2], f.z[3], f.z[4]],
            f.yaw[2],
        ),
    }
}

/// The normalised thrusts `T_i = T_i / T_max` of (23) for given inputs `u`.
pub fn thrusts_from_inputs(vehicle: &Vehicle, u: &[f64; 4]) -> [f64; 4] {
    thrusts_in(vehicle, u)
}

/// [`thrusts_from_inputs`] in either arithmetic.
#[inline]
pub(crate) fn thrusts_in<T: Arith>(vehicle: &Vehicle, u: &[T; 4]) -> [T; 4] {
    let um = vehicle.u_max();
    let n = [
        u[0] / T::approx(um[0]),
        u[1] / T::approx(um[1]),
        u[2] / T::approx(um[2]),
        u[3] / T::approx(um[3]),
    ];
    let half = T::exact(0.5);
    let mut t = [T::exact(0.0); 4];
    for (i, ti) in t.iter_mut().enumerate() {
        let s = SIGNS[i];
        *ti = n[0] + half * (T::exact(s[0]) * n[1] + T::exact(s[1]) * n[2] + T::exact(s[2]) * n[3]);
    }
    t
}

/// The nominal normalised thrusts (23) along flat outputs `f`.
#[inline]
pub fn nominal_thrusts(vehicle: &Vehicle, model: Model, f: &FlatSample) -> [f64; 4] {
    thrusts_from_inputs(vehicle, &nominal_inputs(vehicle, model, f))
}
