//! The interface between the solver and the generated constraint code of one degree pair.

use crate::poly::extrema::Extremum;
use crate::FlatState;

/// Powers of `s = 1/t_f` in the thrust coefficients: `0..=4` for both degree pairs.
pub const NS: usize = 5;

/// The prepared, mission-only part of the thrust constraints: `c[i][j][p]` is the
/// coefficient of `tau^j s^p` in rotor `i`'s normalised thrust (23) under model (6).
pub type ThrustCoeffs<const NT: usize> = [[[f64; NS]; NT]; 4];

/// What the generated code of one degree pair provides.
pub trait Kernel<const NT: usize> {
    /// `c[i][j][p]` from the boundary values and the vehicle weights
    /// `w = [1/u1max, 1/u2max, 1/u3max, 1/u4max, g, 1/g]`.
    fn thrust_coeffs(start: &FlatState, goal: &FlatState, w: &[f64; 6]) -> ThrustCoeffs<NT>;
    /// The thrusts' coefficients in `tau` at `s = 1/t_f` (Horner in `s`).
    fn thrust_at(c: &ThrustCoeffs<NT>, s: f64) -> [[f64; NT]; 4];
    /// Extrema over `tau` in `[0, 1]` of a polynomial with `NT` coefficients.
    fn extrema(p: &[f64; NT]) -> Extremum;
    /// [`Kernel::extrema`] of the four rotors' polynomials at once (in lanes where the degree
    /// pair has them, `poly::lanes`): bit-for-bit four calls of it.
    #[inline]
    fn extrema4(t: &[[f64; NT]; 4]) -> [Extremum; 4] {
        let [a, b, c, d] = t;
        [
            Self::extrema(a),
            Self::extrema(b),
            Self::extrema(c),
            Self::extrema(d),
        ]
    }
    /// Coefficients in `tau` of z, x, y, yaw (lowest first, 10 slots) at duration `tf`.
    fn flat_coeffs(start: &FlatState, goal: &FlatState, tf: f64) -> [[f64; 10]; 4];
}
