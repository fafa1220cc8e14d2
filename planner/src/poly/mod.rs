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

/// The square root, correctly rounded either way: `f64::sqrt` with `std` (an LLVM intrinsic,
/// which vectorises in the lanes and takes the target's encoding), else libm's. On x86
/// libm's is `sqrtsd` in inline assembly, always in the legacy SSE encoding: among the AVX
/// code of a `-C target-cpu=x86-64-v3` or `native` build it stalls on the vector registers'
/// upper halves (the Table I extrema 5 times slower than the SSE2 build, measured).
#[inline(always)]
pub(crate) fn sqrt(x: f64) -> f64 {
    #[cfg(feature = "std")]
    {
        extern crate std;
        x.sqrt()
    }
    #[cfg(not(feature = "std"))]
    {
        libm::sqrt(x)
    }
}

/// `r^(1/n)` for `n` from 1 to 4 (4 for every larger `n`): a root bound's term.
#[inline]
pub(crate) fn small_root(r: f64, n: usize) -> f64 {
    match n {
        1 => r,
        2 => sqrt(r),
        3 => roots::cbrt(r),
        _ => sqrt(sqrt(r)),
    }
}

/// `(p, p', p'')` at `x` for a polynomial (coefficients lowest first; an array of the degree
/// pair's size).
#[cfg_attr(not(soft_f64), inline)]
#[cfg_attr(soft_f64, inline(never))]
pub(crate) fn eval2<C: AsRef<[f64]>>(c: &C, x: f64) -> (f64, f64, f64) {
    // `h = p'' / 2` by Horner, doubled at the end: the bits of `p'' = p'' x + 2 p'` step by
    // step (doubling is exact and commutes with rounding above the subnormals), one
    // multiplication fewer a coefficient.
    let (mut p, mut d, mut h) = (0.0, 0.0, 0.0);
    for &cj in c.as_ref().iter().rev() {
        h = h * x + d;
        d = d * x + p;
        p = p * x + cj;
    }
    (p, d, 2.0 * h)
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

#[cfg(test)]
mod eval_test {
    use super::eval2;
    use crate::poly::test_util::Lcg;

    /// `eval2`'s halved second derivative, doubled at the end, is the textbook recurrence
    /// `p'' <- p'' x + 2 p'` bit for bit (on coefficients and points of every sign and of
    /// sizes from 1e-6 to 1e6), and its derivatives are the polynomial's.
    #[test]
    fn eval2_is_the_textbook_recurrence_bit_for_bit() {
        let mut rng = Lcg(34);
        for _ in 0..50_000 {
            let mut c = [0.0f64; 13];
            let scale = 10f64.powi((12.0 * rng.next()) as i32 - 6);
            for v in c.iter_mut() {
                *v = (rng.next() - 0.5) * scale;
            }
            let x = 2.0 * rng.next() - 0.5;
            let (mut p, mut d, mut dd) = (0.0f64, 0.0f64, 0.0f64);
            for &cj in c.iter().rev() {
                dd = dd * x + 2.0 * d;
                d = d * x + p;
                p = p * x + cj;
            }
            let e = eval2(&c, x);
            assert_eq!(
                [e.0.to_bits(), e.1.to_bits(), e.2.to_bits()],
                [p.to_bits(), d.to_bits(), dd.to_bits()],
                "{c:?} at {x}"
            );
        }
        // p = 1 + 2x + 3x^2 + 4x^3: p' = 2 + 6x + 12x^2, p'' = 6 + 24x.
        assert_eq!(eval2(&[1.0, 2.0, 3.0, 4.0], 0.5), (3.25, 8.0, 18.0));
    }
}
