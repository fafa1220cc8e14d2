//! Closed-form real roots of polynomials of degree <= 4 on the unit interval, in bounded time.
//!
//! Every function here takes coefficients lowest power first and returns *candidates*:
//! points of [0, 1] that include (to rounding) every real root of the polynomial in [0, 1].
//! A complex pair contributes its real part, so a near-double real root that rounding turned
//! complex is never lost; a candidate that is no root is harmless to a caller that evaluates a
//! function there. Each candidate is polished by guarded Newton steps on the original
//! polynomial (a loop of constant bound). No allocation, no panics.

/// Relative size under which a leading coefficient is treated as zero: the lower-degree
/// formula then gives starting points for the roots in [0, 1] (the root the leading term
/// adds lies far outside), which extra Newton steps on the full polynomial refine. Above it
/// the closed form is well conditioned enough (monic coefficients below 1e3) for two steps.
pub(super) const EPS_LEAD: f64 = 1e-3;

/// `max(m, |x|)` for `m >= 0` (NaN in `x` is ignored).
#[inline(always)]
pub(super) fn max_abs(m: f64, x: f64) -> f64 {
    let a = libm::fabs(x);
    if a > m {
        a
    } else {
        m
    }
}

/// Clamp to [0, 1]; NaN goes to 0.
#[cfg_attr(not(soft_f64), inline(always))]
#[cfg_attr(soft_f64, inline(never))]
fn clamp01(v: f64) -> f64 {
    if v >= 1.0 {
        1.0
    } else if v > 0.0 {
        v
    } else {
        0.0
    }
}

/// Real root(s) of `b2 x^2 + b1 x + b0` by the cancellation-free formula; a complex pair
/// gives its real part twice. Requires `b2 != 0`.
#[cfg_attr(not(soft_f64), inline(always))]
#[cfg_attr(soft_f64, inline(never))]
fn quadratic_real_parts(b2: f64, b1: f64, b0: f64) -> [f64; 2] {
    let disc = b1 * b1 - 4.0 * b2 * b0;
    if disc >= 0.0 {
        let sq = super::sqrt(disc);
        let t = -0.5 * (b1 + if b1 >= 0.0 { sq } else { -sq });
        let r1 = t / b2;
        let r2 = if t != 0.0 { b0 / t } else { r1 };
        [r1, r2]
    } else {
        let re = -0.5 * b1 / b2;
        [re, re]
    }
}

/// The cube root (its sign kept; NaN, infinities and zeros as they are): libm's, correctly
/// rounded, where `f64` is hardware. With software `f64` (`cfg(soft_f64)`: a Cortex-M4F)
/// libm's needs a software fused multiply-add as well, 3 KB of flash; there the high word of
/// the bits divided by three (within 4 % of the root) and four Newton steps (`e -> e^2`)
/// give it to an ulp or two, in a tenth of that (the firmware's answers are checked against
/// the host's to 1e-12).
#[cfg(not(soft_f64))]
#[inline(always)]
pub(crate) fn cbrt(x: f64) -> f64 {
    libm::cbrt(x)
}

/// See the hardware `cbrt` above.
#[cfg(soft_f64)]
#[inline(never)]
pub(crate) fn cbrt(x: f64) -> f64 {
    cbrt_by_newton(x)
}

/// The software-`f64` cube root ([`cbrt`] with `cfg(soft_f64)`), on every target for its test.
#[cfg(any(soft_f64, test))]
#[inline(always)]
fn cbrt_by_newton(x: f64) -> f64 {
    if x == 0.0 || !x.is_finite() {
        return x;
    }
    let a = libm::fabs(x);
    // Subnormals: scaled by 2^54 first, the root by 2^-18 after.
    let (a, back) = if a < f64::MIN_POSITIVE {
        (a * 18_014_398_509_481_984.0, 1.0 / 262_144.0)
    } else {
        (a, 1.0)
    };
    // (The high word alone: a 32-bit division is one instruction there, a 64-bit one 1 KB.)
    let hi = (a.to_bits() >> 32) as u32;
    let mut y = f64::from_bits(u64::from(hi / 3 + 0x2A9F_7893) << 32);
    for _ in 0..4 {
        y += (a / (y * y) - y) / 3.0;
    }
    let y = y * back;
    if x < 0.0 {
        -y
    } else {
        y
    }
}

#[cfg(test)]
mod cbrt_tests {
    use super::cbrt_by_newton;
    use crate::poly::test_util::Lcg;

    /// Within an ulp of libm's correctly rounded cube root: random bit patterns (every
    /// exponent, subnormals included), values across 1e-40..1e40 of both signs, and the
    /// special values as they are. It fails with three Newton steps (tried).
    #[test]
    fn the_software_cube_root_is_within_an_ulp() {
        let mut r = Lcg(20261220);
        let mut worst: f64 = 0.0;
        for i in 0..400_000 {
            let x = if i % 2 == 0 {
                let bits =
                    ((r.next() * 4294967296.0) as u64) << 32 | (r.next() * 4294967296.0) as u64;
                f64::from_bits(bits)
            } else {
                (r.next() - 0.5) * 10f64.powi((i % 81) as i32 - 40)
            };
            if !x.is_finite() {
                continue;
            }
            let (y, t) = (cbrt_by_newton(x), libm::cbrt(x));
            if t != 0.0 {
                worst = worst.max(((y - t) / t).abs() / f64::EPSILON);
            }
        }
        assert!(worst <= 1.0, "{worst} ulp");
        for x in [
            0.0,
            -0.0,
            f64::INFINITY,
            f64::NEG_INFINITY,
            27.0,
            -8.0,
            5e-320,
        ] {
            let (y, t) = (cbrt_by_newton(x), libm::cbrt(x));
            assert!(
                y == t || ((y - t) / t).abs() <= f64::EPSILON,
                "{x}: {y} {t}"
            );
        }
        assert!(cbrt_by_newton(f64::NAN).is_nan());
    }
}

/// Largest real root of the monic cubic `m^3 + a m^2 + b m + c` (it always has one),
/// by the trigonometric or Cardano form, polished by one Newton step (the form is within 4e-9;
/// a second step left the quartic's polished roots as they were, to their 99.99th percentile
/// on 680 000 roots with neighbours 1e-6 to 0.1 away).
#[inline]
fn cubic_largest_root(a: f64, b: f64, c: f64) -> f64 {
    let a3 = a / 3.0;
    let p = b - a * a3;
    let q = 2.0 * a3 * a3 * a3 - a3 * b + c;
    let h = 0.25 * q * q + p * p * p / 27.0;
    let w = if h > 0.0 {
        let sq = super::sqrt(h);
        let u = cbrt(-0.5 * q - if q >= 0.0 { sq } else { -sq });
        if u != 0.0 {
            u - p / (3.0 * u)
        } else {
            0.0
        }
    } else if p < 0.0 {
        let r = super::sqrt(-p / 3.0);
        let arg = -0.5 * q / (r * r * r);
        let arg = if arg > 1.0 {
            1.0
        } else if arg < -1.0 {
            -1.0
        } else {
            arg
        };
        2.0 * r * cos_third_acos(arg)
    } else {
        0.0
    };
    newton_cubic(a, b, c, w - a3)
}

/// `cos(acos(x) / 3)` for `x` in [-1, 1]: the largest root of Chebyshev's `4c^3 - 3c = x`.
/// As a function of `u = sqrt((1 + x) / 2)` it is analytic on [0, 1]; this degree-8
/// interpolant at Chebyshev nodes is within 4e-9 of it, and the caller polishes the cubic's
/// root by Newton steps. Cheaper than `acos` and `cos`.
#[inline(always)]
pub(super) fn cos_third_acos(x: f64) -> f64 {
    let u = super::sqrt(0.5 * (1.0 + x));
    0.5000000037331843
        + u * (0.5773496613984053
            + u * (-0.11109449276736458
                + u * (0.053279350849311666
                    + u * (-0.03192541214311058
                        + u * (0.019600320935692174
                            + u * (-0.01023750832617285
                                + u * (0.00365411956618189 + u * -0.0006260453227772546)))))))
}

#[cfg_attr(not(soft_f64), inline(always))]
#[cfg_attr(soft_f64, inline(never))]
fn newton_cubic(a: f64, b: f64, c: f64, m: f64) -> f64 {
    let f = ((m + a) * m + b) * m + c;
    let d = (3.0 * m + 2.0 * a) * m + b;
    let n = if d != 0.0 { m - f / d } else { m };
    let fn_ = ((n + a) * n + b) * n + c;
    if n.is_finite() && libm::fabs(fn_) < libm::fabs(f) {
        n
    } else {
        m
    }
}

/// All four (real parts of the) roots of the monic quartic `x^4 + b x^3 + c x^2 + d x + e`
/// by Ferrari's method with the largest root of the resolvent cubic.
#[inline(always)]
fn quartic_real_parts(b: f64, c: f64, d: f64, e: f64) -> [f64; 4] {
    let b4 = 0.25 * b;
    let bb = b4 * b4;
    // Depressed quartic y^4 + p y^2 + q y + r, x = y - b/4.
    let p = c - 6.0 * bb;
    let q = d - 2.0 * c * b4 + 8.0 * bb * b4;
    let r = e - d * b4 + c * bb - 3.0 * bb * bb;
    // Resolvent m^3 + p m^2 + (p^2/4 - r) m - q^2/8 = 0, root m >= 0.
    let m = cubic_largest_root(p, 0.25 * p * p - r, -0.125 * q * q);
    let m = if m > 0.0 { m } else { 0.0 };
    let sq = super::sqrt(2.0 * m);
    let scale = 1.0 + libm::fabs(p) + super::sqrt(libm::fabs(r));
    let [y1, y2, y3, y4] = if sq > 1e-9 * scale {
        let h = 0.5 * p + m;
        let k = 0.5 * q / sq;
        let [y1, y2] = quadratic_real_parts(1.0, -sq, h + k);
        let [y3, y4] = quadratic_real_parts(1.0, sq, h - k);
        [y1, y2, y3, y4]
    } else {
        // Biquadratic: y^2 = (-p +- sqrt(p^2 - 4r)) / 2.
        let [u1, u2] = quadratic_real_parts(1.0, p, r);
        let y1 = if u1 > 0.0 { super::sqrt(u1) } else { 0.0 };
        let y2 = if u2 > 0.0 { super::sqrt(u2) } else { 0.0 };
        [y1, -y1, y2, -y2]
    };
    [y1 - b4, y2 - b4, y3 - b4, y4 - b4]
}

/// `p(x)` for `p = a0 + a1 x + a2 x^2 + a3 x^3 + a4 x^4`.
#[inline(always)]
fn eval4(a: &[f64; 5], x: f64) -> f64 {
    (((a[4] * x + a[3]) * x + a[2]) * x + a[1]) * x + a[0]
}

/// One guarded Newton step on `a0 + a1 x + ... + a4 x^4` from `(x, p(x))`: taken only if it
/// lowers |p| and stays finite. Returns the new point and `p` there.
#[inline(always)]
fn polish4(a: &[f64; 5], (x, f): (f64, f64)) -> (f64, f64) {
    let d = ((4.0 * a[4] * x + 3.0 * a[3]) * x + 2.0 * a[2]) * x + a[1];
    let n = if d != 0.0 { x - f / d } else { x };
    let fnew = eval4(a, n);
    if n.is_finite() && libm::fabs(fnew) < libm::fabs(f) {
        (n, fnew)
    } else {
        (x, f)
    }
}

/// Candidates for the real roots in [0, 1] of `a[0] + a[1] x + ... + a[4] x^4`.
///
/// Degrades to the cubic, quadratic and linear cases when leading coefficients vanish
/// (relative to the largest); an identically zero polynomial gives all candidates 0.
pub fn unit_roots_quartic(a: &[f64; 5]) -> [f64; 4] {
    let m = max_abs(
        max_abs(max_abs(max_abs(libm::fabs(a[0]), a[1]), a[2]), a[3]),
        a[4],
    );
    let inv = if m > 0.0 { 1.0 / m } else { 0.0 };
    let n = [a[0] * inv, a[1] * inv, a[2] * inv, a[3] * inv, a[4] * inv];
    let raw = if libm::fabs(n[4]) >= EPS_LEAD {
        let i4 = 1.0 / n[4];
        quartic_real_parts(n[3] * i4, n[2] * i4, n[1] * i4, n[0] * i4)
    } else if libm::fabs(n[3]) >= EPS_LEAD {
        let [r1, r2, r3] = cubic_real_parts(n[3], n[2], n[1], n[0]);
        [r1, r2, r3, r3]
    } else if libm::fabs(n[2]) >= EPS_LEAD {
        let [r1, r2] = quadratic_real_parts(n[2], n[1], n[0]);
        [r1, r2, r2, r2]
    } else if libm::fabs(n[1]) >= EPS_LEAD {
        let r = -n[0] / n[1];
        [r, r, r, r]
    } else {
        [0.0; 4]
    };
    // One polishing step per candidate, three in the degraded cases (a loop of constant
    // bound: one copy of the step in flash).
    let passes = if libm::fabs(n[4]) < EPS_LEAD { 3 } else { 1 };
    let mut r = raw;
    for _ in 0..passes {
        for x in r.iter_mut() {
            *x = polish_unit(&n, *x);
        }
    }
    r
}

/// Clamp into [0, 1], then one guarded Newton step (the closed form is accurate enough that
/// one step reaches rounding for a simple root), then clamp again.
#[inline(always)]
fn polish_unit(n: &[f64; 5], x: f64) -> f64 {
    let x = clamp01(x);
    let (x, _) = polish4(n, (x, eval4(n, x)));
    clamp01(x)
}

/// All three (real parts of the) roots of `c3 x^3 + c2 x^2 + c1 x + c0`, `c3 != 0`: the
/// largest real root, then the quadratic left after deflating by it.
#[inline(always)]
fn cubic_real_parts(c3: f64, c2: f64, c1: f64, c0: f64) -> [f64; 3] {
    let i3 = 1.0 / c3;
    let (a, b, c) = (c2 * i3, c1 * i3, c0 * i3);
    let r1 = cubic_largest_root(a, b, c);
    // x^3 + a x^2 + b x + c = (x - r1)(x^2 + (a + r1) x + (b + (a + r1) r1)).
    let e1 = a + r1;
    let e0 = b + e1 * r1;
    let [r2, r3] = quadratic_real_parts(1.0, e1, e0);
    [r1, r2, r3]
}

/// Candidates for the real roots in [0, 1] of `a[0] + a[1] x + a[2] x^2`.
pub fn unit_roots_quadratic(a: &[f64; 3]) -> [f64; 2] {
    let m = max_abs(max_abs(libm::fabs(a[0]), a[1]), a[2]);
    let inv = if m > 0.0 { 1.0 / m } else { 0.0 };
    let n = [a[0] * inv, a[1] * inv, a[2] * inv];
    let raw = if libm::fabs(n[2]) >= EPS_LEAD {
        quadratic_real_parts(n[2], n[1], n[0])
    } else if libm::fabs(n[1]) >= EPS_LEAD {
        let r = -n[0] / n[1];
        [r, r]
    } else {
        [0.0; 2]
    };
    // The cancellation-free formula is accurate to rounding: only the degraded (linear)
    // case needs Newton steps on the full quadratic.
    if libm::fabs(n[2]) < EPS_LEAD {
        [
            polish_unit2(&n, polish_unit2(&n, raw[0])),
            polish_unit2(&n, polish_unit2(&n, raw[1])),
        ]
    } else {
        [clamp01(raw[0]), clamp01(raw[1])]
    }
}

/// [`polish_unit`] for a quadratic.
#[cfg_attr(not(soft_f64), inline(always))]
#[cfg_attr(soft_f64, inline(never))]
fn polish_unit2(n: &[f64; 3], x: f64) -> f64 {
    let mut x = clamp01(x);
    for _ in 0..2 {
        let f = (n[2] * x + n[1]) * x + n[0];
        let d = 2.0 * n[2] * x + n[1];
        let y = if d != 0.0 { x - f / d } else { x };
        let fy = (n[2] * y + n[1]) * y + n[0];
        if y.is_finite() && libm::fabs(fy) < libm::fabs(f) {
            x = y;
        }
    }
    clamp01(x)
}
