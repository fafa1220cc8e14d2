//! The boundary-value ("Bezier" in the paper) polynomials (16)-(18), exactly.
//!
//! For a flat output of degree `2k+1` on normalised time `tau = t / t_f`, the polynomial is
//! `F(tau) = sum_{j<=k} (F^(j)(t0) t_f^j A_j(tau) + F^(j)(t_f) t_f^j B_j(tau))`, where the
//! Hermite basis `A_j`, `B_j` has `d^r A_j/dtau^r (0) = [r == j]`, `d^r A_j/dtau^r (1) = 0`
//! (and the mirror for `B_j`) for `r <= k`. The basis is solved here over the rationals.

use codegen::{q, Poly, Var, Q};
use num_traits::{One, Zero};

/// Coefficients (lowest power first, `2k+2` of them) of the Hermite basis of degree `2k+1`:
/// `basis.0[j]` is `A_j`, `basis.1[j]` is `B_j`.
pub fn basis(k: usize) -> (Vec<Vec<Q>>, Vec<Vec<Q>>) {
    let n = 2 * k + 2;
    // Row r of the condition matrix: derivative `order` of tau^m at 0 or 1.
    let cond = |order: usize, at1: bool, m: usize| -> Q {
        if m < order {
            return Q::zero();
        }
        let mut f = Q::one();
        for i in 0..order {
            f *= q((m - i) as i64, 1);
        }
        if at1 || m == order {
            f
        } else {
            Q::zero()
        }
    };
    let mut rows: Vec<Vec<Q>> = Vec::with_capacity(n);
    for r in 0..n {
        let (order, at1) = if r <= k {
            (r, false)
        } else {
            (r - k - 1, true)
        };
        rows.push((0..n).map(|m| cond(order, at1, m)).collect());
    }
    let inv = invert(rows);
    // Column `col` of the inverse holds the coefficients of the basis polynomial whose
    // condition `col` is 1.
    let column = |col: usize| -> Vec<Q> { (0..n).map(|m| inv[m][col].clone()).collect() };
    let a = (0..=k).map(column).collect();
    let b = (0..=k).map(|j| column(k + 1 + j)).collect();
    (a, b)
}

/// Exact Gauss-Jordan inverse of a nonsingular rational matrix.
fn invert(mut m: Vec<Vec<Q>>) -> Vec<Vec<Q>> {
    let n = m.len();
    let mut inv: Vec<Vec<Q>> = (0..n)
        .map(|i| {
            (0..n)
                .map(|j| if i == j { Q::one() } else { Q::zero() })
                .collect()
        })
        .collect();
    for col in 0..n {
        let piv = (col..n)
            .find(|&r| !m[r][col].is_zero())
            .expect("the Hermite condition matrix is nonsingular");
        m.swap(col, piv);
        inv.swap(col, piv);
        let p = m[col][col].clone();
        for j in 0..n {
            m[col][j] = &m[col][j] / &p;
            inv[col][j] = &inv[col][j] / &p;
        }
        for r in 0..n {
            if r != col && !m[r][col].is_zero() {
                let f = m[r][col].clone();
                for j in 0..n {
                    let a = &m[col][j] * &f;
                    m[r][j] -= a;
                    let b = &inv[col][j] * &f;
                    inv[r][j] -= b;
                }
            }
        }
    }
    inv
}

/// The symbolic reference polynomial of one flat output as a polynomial in `tau` and `s = 1/t_f`
/// (Laurent: `t_f^j = s^-j`), with boundary symbols `start[j]`, `goal[j]`.
pub fn reference(k: usize, tau: Var, s: Var, start: &[Var], goal: &[Var]) -> Poly {
    let (a, b) = basis(k);
    let mut f = Poly::zero();
    for j in 0..=k {
        let tfj = Poly::monomial(Q::one(), &[(s, -(j as i32))]);
        let pa = tau_poly(&a[j], tau);
        let pb = tau_poly(&b[j], tau);
        f = f + &(&(&Poly::var(start[j]) * &pa) + &(&Poly::var(goal[j]) * &pb)) * &tfj;
    }
    f
}

/// `sum_m c[m] tau^m`.
pub fn tau_poly(c: &[Q], tau: Var) -> Poly {
    let mut p = Poly::zero();
    for (m, cm) in c.iter().enumerate() {
        if !cm.is_zero() {
            p = p + Poly::monomial(cm.clone(), &[(tau, m as i32)]);
        }
    }
    p
}

/// The `r`-th derivative with respect to **t** of a reference polynomial in `(tau, s)`:
/// `d^r F/dt^r = s^r d^r F/dtau^r`.
pub fn time_derivative(f: &Poly, r: u32, tau: Var, s: Var) -> Poly {
    let mut d = f.clone();
    for _ in 0..r {
        d = d.deriv(tau);
    }
    &d * &Poly::monomial(Q::one(), &[(s, r as i32)])
}
