//! Hand-written run-time polynomial tools on `[0, 1]`, called by the generated constraint
//! code (the generator emits only what it derives, as prost-build's output calls into the
//! `prost` runtime): closed-form real roots to degree 4 ([`roots`]), extrema from them
//! ([`extrema`]), the same for four polynomials at once in lanes ([`lanes`]), the derivative
//! ladder for degrees 5 to 8 ([`ladder`]), and the Bernstein subdivision behind the generated
//! `bern{n}` modules ([`bernstein`]); [`eval2`], a polynomial with its first two derivatives.
//! Bounded time (straight-line, or loops with constant trip counts), no allocation, no panics.
#![allow(clippy::all)]

pub mod bernstein;
pub mod extrema;
pub mod ladder;
pub mod lanes;
pub mod ops;
pub mod roots;

/// `(p, p', p'')` at `x` for a polynomial (coefficients lowest first; an array of the degree
/// pair's size).
#[cfg_attr(not(soft_f64), inline)]
#[cfg_attr(soft_f64, inline(never))]
pub(crate) fn eval2<C: AsRef<[f64]>>(c: &C, x: f64) -> (f64, f64, f64) {
    let (mut p, mut d, mut dd) = (0.0, 0.0, 0.0);
    for &cj in c.as_ref().iter().rev() {
        dd = dd * x + 2.0 * d;
        d = d * x + p;
        p = p * x + cj;
    }
    (p, d, dd)
}

/// `p(x)`: the value part of [`eval2`] (the same operations, so the same bits).
#[inline]
pub(crate) fn value<C: AsRef<[f64]>>(c: &C, x: f64) -> f64 {
    let mut p = 0.0;
    for &cj in c.as_ref().iter().rev() {
        p = p * x + cj;
    }
    p
}

#[cfg(test)]
mod ladder_test;
#[cfg(test)]
mod roots_test;
#[cfg(test)]
pub(crate) mod test_util;
