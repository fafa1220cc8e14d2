//! Fixed-capacity polynomials in the normalised time `tau = t / t_f`, lowest power first.
//!
//! The reference polynomials (17)/(18) have at most 10 coefficients (degree 9); every
//! polynomial the baselines form from them (derivatives, thrusts (23)) fits in the same
//! fixed array, so nothing here allocates.

/// Largest number of coefficients of a reference polynomial (degree 9, (18)).
pub const CAP: usize = 10;

/// A polynomial `p(tau) = sum_j c[j] tau^j` with `len` coefficients in use.
#[derive(Clone, Copy, Debug, PartialEq)]
pub struct Poly {
    /// Coefficients, lowest power first; entries at and beyond `len` are 0.
    pub c: [f64; CAP],
    /// Number of coefficients in use (degree + 1; 0 for the zero polynomial).
    pub len: usize,
}

impl Poly {
    /// The zero polynomial with room for `len` coefficients.
    pub const fn zero(len: usize) -> Self {
        Poly { c: [0.0; CAP], len }
    }

    /// Value at `tau`, by Horner's rule.
    #[inline]
    pub fn eval(&self, tau: f64) -> f64 {
        horner(&self.c[..self.len], tau)
    }

    /// The derivative with respect to `tau`.
    pub fn derivative(&self) -> Poly {
        let mut d = Poly::zero(self.len.saturating_sub(1));
        for j in 1..self.len {
            d.c[j - 1] = self.c[j] * j as f64;
        }
        d
    }

    /// The `r`-th derivative with respect to **time** `t = tau t_f`, still as a polynomial
    /// in `tau`: `d^r p / dt^r = t_f^-r d^r p / dtau^r`.
    pub fn time_derivative(&self, r: usize, tf: f64) -> Poly {
        let mut p = *self;
        let inv = 1.0 / tf;
        for _ in 0..r {
            p = p.derivative();
            for c in &mut p.c[..p.len] {
                *c *= inv;
            }
        }
        p
    }

    /// `self + a * other`.
    pub fn add_scaled(&mut self, a: f64, other: &Poly) {
        if other.len > self.len {
            self.len = other.len;
        }
        for (s, o) in self.c.iter_mut().zip(&other.c[..other.len]) {
            *s += a * o;
        }
    }

    /// The product `self * other`; `None` when the product does not fit in [`CAP`].
    pub fn mul(&self, other: &Poly) -> Option<Poly> {
        if self.len == 0 || other.len == 0 {
            return Some(Poly::zero(0));
        }
        let len = self.len + other.len - 1;
        if len > CAP {
            return None;
        }
        let mut p = Poly::zero(len);
        for i in 0..self.len {
            for j in 0..other.len {
                p.c[i + j] += self.c[i] * other.c[j];
            }
        }
        Some(p)
    }
}

/// Horner's rule: `sum_j c[j] tau^j`.
#[inline]
pub fn horner(c: &[f64], tau: f64) -> f64 {
    let mut acc = 0.0;
    for &cj in c.iter().rev() {
        acc = acc * tau + cj;
    }
    acc
}

#[cfg(test)]
mod tests {
    use super::*;

    #[test]
    fn horner_and_derivative() {
        // p = 1 + 2 tau + 3 tau^2
        let mut p = Poly::zero(3);
        p.c[..3].copy_from_slice(&[1.0, 2.0, 3.0]);
        assert_eq!(p.eval(2.0), 17.0);
        let d = p.derivative();
        assert_eq!(d.len, 2);
        assert_eq!(d.eval(2.0), 14.0);
        // d/dt with t = tau tf: (2 + 6 tau) / tf
        assert!((p.time_derivative(1, 4.0).eval(0.5) - 5.0 / 4.0).abs() < 1e-15);
        let q = p.mul(&d).unwrap();
        assert_eq!(q.eval(2.0), 17.0 * 14.0);
    }
}
