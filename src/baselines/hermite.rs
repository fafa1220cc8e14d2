//! The boundary-value ("Bezier", (16)-(18)) basis: the polynomials of degree `2k+1` in
//! `tau` that carry one boundary derivative each.
//!
//! `F(tau) = sum_{j<=k} F^(j)(0) t_f^j H0_j(tau) + F^(j)(t_f) t_f^j H1_j(tau)` is the unique
//! polynomial of degree `2k+1` meeting the derivatives `0..=k` at both ends (the factor
//! `t_f^j` turns time derivatives into `tau` derivatives). The basis is two-point Hermite
//! interpolation in closed form:
//!
//! `H0_j(tau) = tau^j / j! (1 - tau)^(k+1) sum_{m=0}^{k-j} C(k+m, m) tau^m`,
//! `H1_j(tau) = (-1)^j H0_j(1 - tau)`,
//!
//! so `d^i H0_j / dtau^i` is `delta_ij` at 0 and 0 at 1, and conversely for `H1_j`. It does
//! not depend on the mission's numbers: [`HermiteBasis::new`] expands it into monomial
//! coefficients once per mission, in f64 (binomial coefficients over `j!`).

use planner::{TauPoly, MAX_COEFFS};

/// Largest `k` of (17)/(18): degree 9 carries derivatives 0..=4.
pub const MAX_K: usize = (MAX_COEFFS - 2) / 2;

/// The basis `H0_j`, `H1_j`, `j = 0..=k`, for degree `2k+1`, as monomials in `tau`.
#[derive(Clone, Copy, Debug, PartialEq)]
pub struct HermiteBasis {
    /// Highest derivative imposed at each end.
    pub k: usize,
    /// `start[j] = H0_j`: derivative `j` at `tau = 0`.
    pub start: [TauPoly; MAX_K + 1],
    /// `goal[j] = H1_j`: derivative `j` at `tau = 1`.
    pub goal: [TauPoly; MAX_K + 1],
}

impl HermiteBasis {
    /// The basis of degree `2k+1`; `k` is clamped to [`MAX_K`]. A few hundred flops.
    pub fn new(k: usize) -> Self {
        let k = k.min(MAX_K);
        let n = 2 * k + 2;
        let mut start = [TauPoly::zero(0); MAX_K + 1];
        let mut goal = [TauPoly::zero(0); MAX_K + 1];
        let c = |a: usize, b: usize| PASCAL[a][b] as f64;
        let alt = |i: usize| if i & 1 == 0 { 1.0 } else { -1.0 };
        let mut fact = 1.0;
        for j in 0..=k {
            if j > 0 {
                fact *= j as f64;
            }
            let mut h0 = TauPoly::zero(n);
            let mut h1 = TauPoly::zero(n);
            for m in 0..=(k - j) {
                let w = c(k + m, m) / fact;
                // H0_j: tau^(j+m) (1 - tau)^(k+1)
                for i in 0..=(k + 1) {
                    h0.c[j + m + i] += w * c(k + 1, i) * alt(i);
                }
                // H1_j: (-1)^j tau^(k+1) (1 - tau)^(j+m)
                for i in 0..=(j + m) {
                    h1.c[k + 1 + i] += alt(j) * w * c(j + m, i) * alt(i);
                }
            }
            start[j] = h0;
            goal[j] = h1;
        }
        HermiteBasis { k, start, goal }
    }

    /// The reference polynomial in `tau` for duration `tf`, from the boundary time
    /// derivatives `start[0..=k]`, `goal[0..=k]` (entries beyond `k` are ignored).
    #[inline]
    pub fn reference(&self, start: &[f64], goal: &[f64], tf: f64) -> TauPoly {
        let mut p = TauPoly::zero(2 * self.k + 2);
        let mut scale = 1.0; // tf^j
        for j in 0..=self.k {
            let a = start.get(j).copied().unwrap_or(0.0) * scale;
            let b = goal.get(j).copied().unwrap_or(0.0) * scale;
            let (h0, h1) = (&self.start[j], &self.goal[j]);
            for m in 0..p.len {
                p.c[m] += a * h0.c[m] + b * h1.c[m];
            }
            scale *= tf;
        }
        p
    }
}

/// Binomial coefficients `C(n, r)`, `n < MAX_COEFFS + 2`.
const PASCAL: [[u64; MAX_COEFFS + 2]; MAX_COEFFS + 2] = {
    let mut t = [[0u64; MAX_COEFFS + 2]; MAX_COEFFS + 2];
    let mut n = 0;
    while n < MAX_COEFFS + 2 {
        t[n][0] = 1;
        let mut r = 1;
        while r <= n {
            t[n][r] = t[n - 1][r - 1] + t[n - 1][r];
            r += 1;
        }
        n += 1;
    }
    t
};

#[cfg(test)]
mod tests {
    use super::*;

    #[test]
    fn basis_meets_boundary_derivatives() {
        for k in 1..=MAX_K {
            let h = HermiteBasis::new(k);
            for j in 0..=k {
                let (mut p0, mut p1) = (h.start[j], h.goal[j]);
                for i in 0..=k {
                    let d = if i == j { 1.0 } else { 0.0 };
                    assert!((p0.eval(0.0) - d).abs() < 1e-12, "k{k} H0_{j}^({i})(0)");
                    assert!(p0.eval(1.0).abs() < 1e-10, "k{k} H0_{j}^({i})(1)");
                    assert!(p1.eval(0.0).abs() < 1e-12, "k{k} H1_{j}^({i})(0)");
                    assert!((p1.eval(1.0) - d).abs() < 1e-10, "k{k} H1_{j}^({i})(1)");
                    p0 = p0.derivative();
                    p1 = p1.derivative();
                }
            }
        }
    }

    #[test]
    fn cubic_is_the_classic_one() {
        let h = HermiteBasis::new(1);
        assert_eq!(&h.start[0].c[..4], &[1.0, 0.0, -3.0, 2.0]);
        assert_eq!(&h.start[1].c[..4], &[0.0, 1.0, -2.0, 1.0]);
        assert_eq!(&h.goal[0].c[..4], &[0.0, 0.0, 3.0, -2.0]);
        assert_eq!(&h.goal[1].c[..4], &[0.0, 0.0, -1.0, 1.0]);
    }
}
