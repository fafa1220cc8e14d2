//! Hand-written run-time polynomial tools on `[0, 1]`, called by the generated constraint
//! code (the generator emits only what it derives, as prost-build's output calls into the
//! `prost` runtime): closed-form real roots to degree 4 ([`roots`]), extrema from them
//! ([`extrema`]), the same for four polynomials at once in lanes ([`lanes`]), and the derivative ladder for degrees 5 to 8 ([`ladder`]). Straight-line:
//! no loops, no allocation, no panics.
#![allow(clippy::all)]

pub mod extrema;
pub mod ladder;
pub mod lanes;
pub mod roots;

#[cfg(test)]
mod ladder_test;
#[cfg(test)]
mod roots_test;
#[cfg(test)]
mod test_util;
