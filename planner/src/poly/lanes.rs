//! Four polynomials at once, one per lane (the four rotors' thrusts at one `s`): the closed
//! forms of [`super::roots`] and the extrema of [`super::extrema`] over `[f64; 4]`. Every
//! branch of the scalar code is a per-lane select here (both arms computed, one kept), so
//! LLVM keeps the lanes in vector registers: two per register on baseline x86-64 (SSE2; the
//! `-C target-cpu=native` build of this AVX-512 machine was slower, README "Speed"). Each lane computes exactly the floating-point operations of the scalar code, so
//! the results are bit-for-bit those of [`super::roots::unit_roots_quartic`] and
//! [`super::extrema::extrema_quintic`] (tested). The rare paths stay scalar: a lane whose
//! leading coefficient is below `EPS_LEAD` (the degraded formulas) is recomputed by the scalar
//! code, and `cbrt` (Cardano's branch of the resolvent cubic) is called only in the lanes
//! that take that branch.

use super::extrema::Extremum;
#[cfg(doc)]
use super::extrema::{extrema_cubic, extrema_quintic};
use super::roots::{cos_third_acos, max_abs, unit_roots_quadratic, unit_roots_quartic, EPS_LEAD};

/// Whether the target has f64 vectors for the lanes to fill (x86 SSE2, AArch64 NEON); elsewhere
/// (Cortex-M: no f64 SIMD, soft or scalar FPU) the lanes' entry points run the scalar code, bit
/// for bit the same answers, in a fraction of the flash.
pub(crate) const SIMD: bool = cfg!(any(
    target_arch = "x86_64",
    target_arch = "x86",
    target_arch = "aarch64"
));

/// One value per lane.
pub type L = [f64; 4];

/// Lane by lane.
/// (Written out: `core::array::from_fn` leaves its closure calls to LLVM's inliner, which
/// gives up on the larger ones.)
#[inline(always)]
pub(crate) fn l(mut f: impl FnMut(usize) -> f64) -> L {
    [f(0), f(1), f(2), f(3)]
}

/// Four of anything, written out.
#[inline(always)]
pub(crate) fn four<T>(mut f: impl FnMut(usize) -> T) -> [T; 4] {
    [f(0), f(1), f(2), f(3)]
}

/// [`super::sqrt`] lane by lane.
#[inline(always)]
fn sqrt(x: L) -> L {
    l(|k| super::sqrt(x[k]))
}

/// `quadratic_real_parts` of `roots` in lanes: the real roots of `b2 x^2 + b1 x + b0` by the
/// cancellation-free formula, a complex pair's real part twice.
#[inline(always)]
fn quadratic_real_parts(b2: L, b1: L, b0: L) -> [L; 2] {
    let disc = l(|k| b1[k] * b1[k] - 4.0 * b2[k] * b0[k]);
    let sq = sqrt(disc);
    let t = l(|k| -0.5 * (b1[k] + if b1[k] >= 0.0 { sq[k] } else { -sq[k] }));
    let real = |k: usize| disc[k] >= 0.0;
    let re = l(|k| -0.5 * b1[k] / b2[k]);
    let r1 = l(|k| t[k] / b2[k]);
    // Every division in all lanes, then the select: a division under a condition stays a
    // scalar branch.
    let q = l(|k| b0[k] / t[k]);
    let r2 = l(|k| if t[k] != 0.0 { q[k] } else { r1[k] });
    [
        l(|k| if real(k) { r1[k] } else { re[k] }),
        l(|k| if real(k) { r2[k] } else { re[k] }),
    ]
}

/// `cubic_largest_root` of `roots` in lanes: the largest real root of the monic cubic
/// `m^3 + a m^2 + b m + c`, trigonometric or Cardano form, one Newton step.
#[inline(always)]
fn cubic_largest_root(a: L, b: L, c: L) -> L {
    let a3 = l(|k| a[k] / 3.0);
    let p = l(|k| b[k] - a[k] * a3[k]);
    let q = l(|k| 2.0 * a3[k] * a3[k] * a3[k] - a3[k] * b[k] + c[k]);
    let h = l(|k| 0.25 * q[k] * q[k] + p[k] * p[k] * p[k] / 27.0);
    // Each form only when a lane takes it (the lanes that take it compute exactly what they
    // would with both: the same bits, fewer operations in the common case).
    // Cardano (h > 0): cbrt only where taken.
    let cardano = if h.iter().any(|&h| h > 0.0) {
        let sq = sqrt(h);
        let u = l(|k| {
            if h[k] > 0.0 {
                super::roots::cbrt(-0.5 * q[k] - if q[k] >= 0.0 { sq[k] } else { -sq[k] })
            } else {
                0.0
            }
        });
        let pu = l(|k| p[k] / (3.0 * u[k]));
        l(|k| if u[k] != 0.0 { u[k] - pu[k] } else { 0.0 })
    } else {
        [0.0; 4]
    };
    // Trigonometric (h <= 0, p < 0).
    let trig = if (0..4).any(|k| !(h[k] > 0.0) && p[k] < 0.0) {
        let r = sqrt(l(|k| -p[k] / 3.0));
        let arg = l(|k| -0.5 * q[k] / (r[k] * r[k] * r[k]));
        let arg = l(|k| {
            if arg[k] > 1.0 {
                1.0
            } else if arg[k] < -1.0 {
                -1.0
            } else {
                arg[k]
            }
        });
        l(|k| 2.0 * r[k] * cos_third_acos(arg[k]))
    } else {
        [0.0; 4]
    };
    let w = l(|k| {
        if h[k] > 0.0 {
            cardano[k]
        } else if p[k] < 0.0 {
            trig[k]
        } else {
            0.0
        }
    });
    let m = l(|k| w[k] - a3[k]);
    newton_cubic(a, b, c, m)
}

/// `newton_cubic` of `roots` in lanes: one guarded Newton step on `m^3 + a m^2 + b m + c`.
#[inline(always)]
fn newton_cubic(a: L, b: L, c: L, m: L) -> L {
    let f = l(|k| ((m[k] + a[k]) * m[k] + b[k]) * m[k] + c[k]);
    let d = l(|k| (3.0 * m[k] + 2.0 * a[k]) * m[k] + b[k]);
    let fd = l(|k| f[k] / d[k]);
    let n = l(|k| if d[k] != 0.0 { m[k] - fd[k] } else { m[k] });
    let fnew = l(|k| ((n[k] + a[k]) * n[k] + b[k]) * n[k] + c[k]);
    l(|k| {
        if n[k].is_finite() && fnew[k].abs() < f[k].abs() {
            n[k]
        } else {
            m[k]
        }
    })
}

/// `quartic_real_parts` of `roots` in lanes: the four (real parts of the) roots of the monic
/// quartic `x^4 + b x^3 + c x^2 + d x + e` by Ferrari's method.
#[inline(always)]
fn quartic_real_parts(b: L, c: L, d: L, e: L) -> [L; 4] {
    let b4 = l(|k| 0.25 * b[k]);
    let bb = l(|k| b4[k] * b4[k]);
    let p = l(|k| c[k] - 6.0 * bb[k]);
    let q = l(|k| d[k] - 2.0 * c[k] * b4[k] + 8.0 * bb[k] * b4[k]);
    let r = l(|k| e[k] - d[k] * b4[k] + c[k] * bb[k] - 3.0 * bb[k] * bb[k]);
    let m = cubic_largest_root(
        p,
        l(|k| 0.25 * p[k] * p[k] - r[k]),
        l(|k| -0.125 * q[k] * q[k]),
    );
    let m = l(|k| if m[k] > 0.0 { m[k] } else { 0.0 });
    let sq = sqrt(l(|k| 2.0 * m[k]));
    let sqr = sqrt(l(|k| r[k].abs()));
    let ferrari = |k: usize| sq[k] > 1e-9 * (1.0 + p[k].abs() + sqr[k]);
    let one = [1.0; 4];
    // Each form only when a lane takes it (as in `cubic_largest_root`).
    // Ferrari: two quadratics.
    let [y1, y2, y3, y4] = if (0..4).any(ferrari) {
        let h = l(|k| 0.5 * p[k] + m[k]);
        let kk = l(|k| 0.5 * q[k] / sq[k]);
        let [y1, y2] = quadratic_real_parts(one, l(|k| -sq[k]), l(|k| h[k] + kk[k]));
        let [y3, y4] = quadratic_real_parts(one, sq, l(|k| h[k] - kk[k]));
        [y1, y2, y3, y4]
    } else {
        [[0.0; 4]; 4]
    };
    // Biquadratic: y^2 = (-p +- sqrt(p^2 - 4r)) / 2.
    let [v1, v2] = if (0..4).any(|k| !ferrari(k)) {
        let [u1, u2] = quadratic_real_parts(one, p, r);
        let v1 = sqrt(u1);
        let v2 = sqrt(u2);
        [
            l(|k| if u1[k] > 0.0 { v1[k] } else { 0.0 }),
            l(|k| if u2[k] > 0.0 { v2[k] } else { 0.0 }),
        ]
    } else {
        [[0.0; 4]; 2]
    };
    let pick = |f: L, bi: L| l(|k| if ferrari(k) { f[k] } else { bi[k] } - b4[k]);
    [
        pick(y1, v1),
        pick(y2, l(|k| -v1[k])),
        pick(y3, v2),
        pick(y4, l(|k| -v2[k])),
    ]
}

/// `clamp01` of `roots` in lanes: into [0, 1], NaN to 0.
#[inline(always)]
fn clamp01_4(v: L) -> L {
    l(|k| {
        if v[k] >= 1.0 {
            1.0
        } else if v[k] > 0.0 {
            v[k]
        } else {
            0.0
        }
    })
}

/// `eval4` of `roots` in lanes.
#[inline(always)]
fn eval4_4(a: &[L; 5], x: L) -> L {
    l(|k| (((a[4][k] * x[k] + a[3][k]) * x[k] + a[2][k]) * x[k] + a[1][k]) * x[k] + a[0][k])
}

/// `polish_unit` of `roots` in lanes: clamp, one guarded Newton step (`polish4`), clamp.
#[inline(always)]
fn polish_unit(a: &[L; 5], x: L) -> L {
    let x = clamp01_4(x);
    let f = eval4_4(a, x);
    let d = l(|k| ((4.0 * a[4][k] * x[k] + 3.0 * a[3][k]) * x[k] + 2.0 * a[2][k]) * x[k] + a[1][k]);
    let fd = l(|k| f[k] / d[k]);
    let n = l(|k| if d[k] != 0.0 { x[k] - fd[k] } else { x[k] });
    let fnew = eval4_4(a, n);
    clamp01_4(l(|k| {
        if n[k].is_finite() && fnew[k].abs() < f[k].abs() {
            n[k]
        } else {
            x[k]
        }
    }))
}

/// [`unit_roots_quartic`] of four quartics at once: `a[lane]` the coefficients (lowest first),
/// the answer `[lane][candidate]`, bit-for-bit the scalar one.
#[inline]
pub fn unit_roots_quartic4(a: &[[f64; 5]; 4]) -> [[f64; 4]; 4] {
    let col = |j: usize| l(|k| a[k][j]);
    let c: [L; 5] = [col(0), col(1), col(2), col(3), col(4)];
    let m = l(|k| {
        max_abs(
            max_abs(max_abs(max_abs(c[0][k].abs(), c[1][k]), c[2][k]), c[3][k]),
            c[4][k],
        )
    });
    let im = l(|k| 1.0 / m[k]);
    let inv = l(|k| if m[k] > 0.0 { im[k] } else { 0.0 });
    let nj = |j: usize| l(|k| c[j][k] * inv[k]);
    let n: [L; 5] = [nj(0), nj(1), nj(2), nj(3), nj(4)];
    let i4 = l(|k| 1.0 / n[4][k]);
    let raw = quartic_real_parts(
        l(|k| n[3][k] * i4[k]),
        l(|k| n[2][k] * i4[k]),
        l(|k| n[1][k] * i4[k]),
        l(|k| n[0][k] * i4[k]),
    );
    let r = [
        polish_unit(&n, raw[0]),
        polish_unit(&n, raw[1]),
        polish_unit(&n, raw[2]),
        polish_unit(&n, raw[3]),
    ];
    let mut out: [[f64; 4]; 4] = four(|k| [r[0][k], r[1][k], r[2][k], r[3][k]]);
    for (k, o) in out.iter_mut().enumerate() {
        // The degraded cases (and NaN): the scalar code's lower-degree formulas.
        if !(n[4][k].abs() >= EPS_LEAD) {
            *o = unit_roots_quartic(&a[k]);
        }
    }
    out
}

/// Keep the larger (`max`) or smaller of `(v, x)` and `best`, lane by lane.
#[inline(always)]
fn upd(best: (L, L), v: L, x: L, max: bool) -> (L, L) {
    let take = |k: usize| {
        if max {
            v[k] > best.0[k]
        } else {
            v[k] < best.0[k]
        }
    };
    (
        l(|k| if take(k) { v[k] } else { best.0[k] }),
        l(|k| if take(k) { x[k] } else { best.1[k] }),
    )
}

/// The extrema of `v` at the endpoints and the candidates `x`, lane by lane in the order of
/// the scalar code (0, 1, then the candidates).
#[inline(always)]
fn pick_extrema<const R: usize>(v0: L, v1: L, w: &[L; R], x: &[L; R]) -> [Extremum; 4] {
    let mut hi = upd((v0, [0.0; 4]), v1, [1.0; 4], true);
    let mut lo = upd((v0, [0.0; 4]), v1, [1.0; 4], false);
    for i in 0..R {
        hi = upd(hi, w[i], x[i], true);
        lo = upd(lo, w[i], x[i], false);
    }
    four(|k| Extremum {
        min: lo.0[k],
        at_min: lo.1[k],
        max: hi.0[k],
        at_max: hi.1[k],
    })
}

/// [`extrema_quintic`] of four quintics at once (the 5/9 thrusts of the four rotors).
#[inline]
pub fn extrema_quintic4(p: &[[f64; 6]; 4]) -> [Extremum; 4] {
    if !SIMD {
        // No f64 vectors to fill (Cortex-M): the scalar code, the same answers, less flash.
        return p.each_ref().map(super::extrema::extrema_quintic);
    }
    let d: [[f64; 5]; 4] = four(|k| {
        let p = &p[k];
        [p[1], 2.0 * p[2], 3.0 * p[3], 4.0 * p[4], 5.0 * p[5]]
    });
    let c = unit_roots_quartic4(&d);
    let x: [L; 4] = four(|i| l(|k| c[k][i]));
    let col = |j: usize| l(|k| p[k][j]);
    let pc: [L; 6] = [col(0), col(1), col(2), col(3), col(4), col(5)];
    let horner5 = |x: L| {
        l(|k| {
            ((((pc[5][k] * x[k] + pc[4][k]) * x[k] + pc[3][k]) * x[k] + pc[2][k]) * x[k] + pc[1][k])
                * x[k]
                + pc[0][k]
        })
    };
    let w: [L; 4] = four(|i| horner5(x[i]));
    pick_extrema(pc[0], horner5([1.0; 4]), &w, &x)
}

/// [`extrema_cubic`] of four cubics at once (the 3/7 thrusts of the four rotors).
#[inline]
pub fn extrema_cubic4(p: &[[f64; 4]; 4]) -> [Extremum; 4] {
    if !SIMD {
        return p.each_ref().map(super::extrema::extrema_cubic);
    }
    let pc: [L; 4] = four(|j| l(|k| p[k][j]));
    // unit_roots_quadratic of the derivative, in lanes.
    let d = [pc[1], l(|k| 2.0 * pc[2][k]), l(|k| 3.0 * pc[3][k])];
    let m = l(|k| max_abs(max_abs(d[0][k].abs(), d[1][k]), d[2][k]));
    let im = l(|k| 1.0 / m[k]);
    let inv = l(|k| if m[k] > 0.0 { im[k] } else { 0.0 });
    let nj = |j: usize| l(|k| d[j][k] * inv[k]);
    let n: [L; 3] = [nj(0), nj(1), nj(2)];
    let [r0, r1] = quadratic_real_parts(n[2], n[1], n[0]);
    let mut x = [clamp01_4(r0), clamp01_4(r1)];
    for k in 0..4 {
        // The degraded (linear) case: the scalar code.
        if !(n[2][k].abs() >= EPS_LEAD) {
            let [a, b] = unit_roots_quadratic(&[d[0][k], d[1][k], d[2][k]]);
            x[0][k] = a;
            x[1][k] = b;
        }
    }
    let horner3 = |x: L| l(|k| ((pc[3][k] * x[k] + pc[2][k]) * x[k] + pc[1][k]) * x[k] + pc[0][k]);
    let w = [horner3(x[0]), horner3(x[1])];
    pick_extrema(pc[0], horner3([1.0; 4]), &w, &x)
}

#[cfg(test)]
mod tests {
    use super::*;
    use crate::poly::extrema::{extrema_cubic, extrema_quintic};
    use crate::poly::test_util::Lcg;

    /// Random polynomials of every kind the scalar tests use (roots in and around [0, 1],
    /// complex pairs, double roots, tiny and vanishing leading coefficients, zero): the lanes
    /// agree with the scalar code to the bit.
    #[test]
    fn lanes_are_the_scalar_code_bit_for_bit() {
        let mut r = Lcg(2012);
        let mut coef = |case: usize, j: usize| {
            let v = r.next() - 0.5;
            match case % 6 {
                0 => v,
                1 => v * 1e3,
                2 if j == 5 || j == 3 => v * 1e-9,
                3 if j >= 4 => 0.0,
                4 if j % 2 == 1 => 0.0,
                5 => (v * 8.0).round() / 8.0,
                _ => v,
            }
        };
        let bits = |e: &Extremum| [e.min, e.at_min, e.max, e.at_max].map(f64::to_bits);
        for case in 0..40_000 {
            let p: [[f64; 6]; 4] =
                core::array::from_fn(|k| core::array::from_fn(|j| coef(case + k, j)));
            let lanes = extrema_quintic4(&p);
            for k in 0..4 {
                assert_eq!(bits(&lanes[k]), bits(&extrema_quintic(&p[k])), "{:?}", p[k]);
            }
            let q: [[f64; 4]; 4] = core::array::from_fn(|k| core::array::from_fn(|j| p[k][j]));
            let lanes = extrema_cubic4(&q);
            for k in 0..4 {
                assert_eq!(bits(&lanes[k]), bits(&extrema_cubic(&q[k])), "{:?}", q[k]);
            }
            let d: [[f64; 5]; 4] = core::array::from_fn(|k| core::array::from_fn(|j| p[k][j]));
            let lanes = unit_roots_quartic4(&d);
            for k in 0..4 {
                assert_eq!(
                    lanes[k].map(f64::to_bits),
                    unit_roots_quartic(&d[k]).map(f64::to_bits),
                    "{:?}",
                    d[k]
                );
            }
        }
        // Zeros and non-finite values.
        for v in [0.0, f64::NAN, f64::INFINITY, -0.0] {
            let p = [[v; 6], [1.0, -3.0, 0.5, 2.0, v, 0.1], [0.0; 6], [1.0; 6]];
            let lanes = extrema_quintic4(&p);
            for k in 0..4 {
                assert_eq!(bits(&lanes[k]), bits(&extrema_quintic(&p[k])));
            }
        }
    }
}
