//! A general numeric root finder: the real roots of a polynomial as the real eigenvalues
//! of its companion matrix, with nalgebra (what a user without a generator would write to
//! find the extrema of `T_i(t)` of model (6): the roots of `dT_i/dtau`).
//!
//! The companion (Frobenius) matrix of the monic `tau^n + b_{n-1} tau^{n-1} + ... + b_0`
//! has ones on its subdiagonal and `-b_0 .. -b_{n-1}` in its last column; its eigenvalues
//! are the roots. They come from nalgebra's real Schur decomposition (Hessenberg reduction,
//! then implicit double-shift QR), on a fixed-size matrix: no allocation.

use nalgebra::{Complex, SMatrix, Schur};

use planner::{TauPoly, MAX_COEFFS};

/// Iteration budget of the QR iteration; beyond it the polynomial is reported unsolved.
pub const MAX_QR_ITERATIONS: usize = 1000;

/// Coefficients below this fraction of the largest one are taken as zero when the
/// degree is found (so that a leading coefficient lost to rounding does not blow the
/// companion matrix up).
pub const DEGREE_TOL: f64 = 1e-13;

/// Eigenvalues whose imaginary part is below this (relative to `1 + |re|`) count as real.
/// Keeping a spurious near-real candidate is harmless: the extremum search evaluates the
/// polynomial there, and a value at any point is a lower bound of the maximum.
pub const REAL_TOL: f64 = 1e-6;

/// The real roots of `p` in `[0, 1]`, written to `out`; returns how many. `None` when the
/// QR iteration did not converge within [`MAX_QR_ITERATIONS`] or `p` is not finite.
pub fn unit_interval_roots(p: &TauPoly, out: &mut [f64; MAX_COEFFS]) -> Option<usize> {
    let c = &p.c[..p.len];
    let mut amax = 0.0f64;
    for &v in c {
        if !v.is_finite() {
            return None;
        }
        amax = amax.max(v.abs());
    }
    if amax == 0.0 {
        return Some(0);
    }
    let mut n = c.len() - 1;
    while n > 0 && c[n].abs() <= DEGREE_TOL * amax {
        n -= 1;
    }
    let mut monic = [0.0; MAX_COEFFS];
    for j in 0..n {
        monic[j] = c[j] / c[n];
    }
    match n {
        0 => Some(0),
        1 => companion_1(&monic, out),
        2 => companion_2(&monic, out),
        3 => companion_3(&monic, out),
        4 => companion_4(&monic, out),
        5 => companion_5(&monic, out),
        6 => companion_6(&monic, out),
        7 => companion_7(&monic, out),
        8 => companion_8(&monic, out),
        _ => companion_9(&monic, out),
    }
}

/// The companion matrix of the monic polynomial of degree `$n` with lower coefficients
/// `monic[..$n]`, its eigenvalues, and the real ones in `[0, 1]`.
macro_rules! companion {
    ($name:ident, $n:literal) => {
        #[allow(clippy::reversed_empty_ranges)] // no subdiagonal when $n = 1
        fn $name(monic: &[f64; MAX_COEFFS], out: &mut [f64; MAX_COEFFS]) -> Option<usize> {
            let mut m = SMatrix::<f64, $n, $n>::zeros();
            for i in 1..$n {
                m[(i, i - 1)] = 1.0;
            }
            for j in 0..$n {
                m[(j, $n - 1)] = -monic[j];
            }
            let eig = Schur::try_new(m, f64::EPSILON, MAX_QR_ITERATIONS)?.complex_eigenvalues();
            Some(keep_unit_real(eig.as_slice(), out))
        }
    };
}

companion!(companion_1, 1);
companion!(companion_2, 2);
companion!(companion_3, 3);
companion!(companion_4, 4);
companion!(companion_5, 5);
companion!(companion_6, 6);
companion!(companion_7, 7);
companion!(companion_8, 8);
companion!(companion_9, 9);

fn keep_unit_real(eig: &[Complex<f64>], out: &mut [f64; MAX_COEFFS]) -> usize {
    let mut count = 0;
    for z in eig {
        if z.im.abs() <= REAL_TOL * (1.0 + z.re.abs()) && (-1e-12..=1.0 + 1e-12).contains(&z.re) {
            out[count] = z.re.clamp(0.0, 1.0);
            count += 1;
        }
    }
    count
}

#[cfg(test)]
mod tests {
    use super::*;

    fn from_roots(r: &[f64], lead: f64) -> TauPoly {
        let mut p = TauPoly::zero(1);
        p.c[0] = lead;
        for &x in r {
            let mut f = TauPoly::zero(2);
            f.c[0] = -x;
            f.c[1] = 1.0;
            p = p.mul(&f).unwrap();
        }
        p
    }

    #[test]
    fn finds_the_roots_in_the_unit_interval() {
        let p = from_roots(&[0.1, 0.5, 0.9, 1.7, -0.3, 0.25], -3.0);
        let mut out = [0.0; MAX_COEFFS];
        let n = unit_interval_roots(&p, &mut out).unwrap();
        let mut r = out[..n].to_vec();
        r.sort_by(f64::total_cmp);
        assert_eq!(r.len(), 4);
        for (a, b) in r.iter().zip([0.1, 0.25, 0.5, 0.9]) {
            assert!((a - b).abs() < 1e-9, "{a} vs {b}");
        }
    }

    #[test]
    fn complex_pairs_are_left_out_and_degree_is_trimmed() {
        // (tau^2 + 1)(tau - 0.4), with a rounding-level leading term.
        let mut p = from_roots(&[0.4], 1.0)
            .mul(&{
                let mut q = TauPoly::zero(3);
                q.c[0] = 1.0;
                q.c[2] = 1.0;
                q
            })
            .unwrap();
        p.len = 5;
        p.c[4] = 1e-18;
        let mut out = [0.0; MAX_COEFFS];
        assert_eq!(unit_interval_roots(&p, &mut out), Some(1));
        assert!((out[0] - 0.4).abs() < 1e-12);
        assert_eq!(unit_interval_roots(&TauPoly::zero(3), &mut out), Some(0));
        let mut nan = TauPoly::zero(2);
        nan.c[1] = f64::NAN;
        assert_eq!(unit_interval_roots(&nan, &mut out), None);
    }
}
