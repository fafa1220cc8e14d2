//! Rational functions `num / base^k` over one fixed base polynomial.
//!
//! The small-angle model (5) with inputs (19)-(21) divides by `u1 = F1'' + g`: the pitch and roll
//! references `theta = F2'' / (F1'' + g)`-style expressions and their time derivatives are all of
//! the form `num / (F1'' + g)^k`. That set is closed under `+`, `*` and `d/dx` (the quotient rule
//! keeps the base and raises `k` by one), so no general rational-function arithmetic (and no
//! polynomial gcd) is needed.

use crate::rational::Q;
use crate::{Poly, Var};
use num_traits::Zero;

/// The rational function `num / base^k` (with `base^0 = 1`).
///
/// Operations between two `PowFrac`s require the same `base` (checked, panics otherwise: mixing
/// bases is a bug in the derivation). The representation is not reduced: `x*b / b^2` and
/// `x / b` are different values of this struct; compare with [`PowFrac::equals`].
///
/// ```
/// use codegen::{q, Poly, PowFrac, Symbols};
/// let mut s = Symbols::new();
/// let (x, b) = (s.var("x"), s.var("b"));
/// // f = x / b, df/db = -x / b^2
/// let f = PowFrac::new(Poly::var(x), Poly::var(b), 1);
/// let df = f.deriv(b);
/// assert!(df.equals(&PowFrac::new(-Poly::var(x), Poly::var(b), 2)));
/// let at = |v| if v == x { q(3, 1) } else { q(2, 1) };
/// assert_eq!(df.eval(&at), Some(q(-3, 4)));
/// ```
#[derive(Clone, Debug, PartialEq, Eq, Hash)]
pub struct PowFrac {
    /// Numerator.
    pub num: Poly,
    /// Base of the denominator.
    pub base: Poly,
    /// Power of the base in the denominator.
    pub k: u32,
}

impl PowFrac {
    /// `num / base^k`.
    pub fn new(num: Poly, base: Poly, k: u32) -> Self {
        PowFrac { num, base, k }
    }

    /// The polynomial `p` as `p / base^0`.
    pub fn from_poly(p: Poly, base: Poly) -> Self {
        PowFrac { num: p, base, k: 0 }
    }

    fn check_base(&self, o: &Self) {
        assert!(
            self.base == o.base,
            "codegen::PowFrac: operands have different bases"
        );
    }

    /// Numerator of `self` rewritten over `base^k` for `k >= self.k`.
    fn num_over(&self, k: u32) -> Poly {
        debug_assert!(k >= self.k);
        if k == self.k {
            self.num.clone()
        } else {
            &self.num * self.base.pow(k - self.k)
        }
    }

    /// `self + o` over `base^max(k)`.
    pub fn add(&self, o: &Self) -> Self {
        self.check_base(o);
        let k = self.k.max(o.k);
        PowFrac::new(self.num_over(k) + o.num_over(k), self.base.clone(), k)
    }

    /// `self - o` over `base^max(k)`.
    pub fn sub(&self, o: &Self) -> Self {
        self.check_base(o);
        let k = self.k.max(o.k);
        PowFrac::new(self.num_over(k) - o.num_over(k), self.base.clone(), k)
    }

    /// `-self`.
    pub fn neg(&self) -> Self {
        PowFrac::new(-&self.num, self.base.clone(), self.k)
    }

    /// `self * o` over `base^(k1 + k2)`.
    pub fn mul(&self, o: &Self) -> Self {
        self.check_base(o);
        PowFrac::new(&self.num * &o.num, self.base.clone(), self.k + o.k)
    }

    /// `self * p` for a polynomial `p`.
    pub fn mul_poly(&self, p: &Poly) -> Self {
        PowFrac::new(&self.num * p, self.base.clone(), self.k)
    }

    /// `c * self`.
    pub fn scale(&self, c: &Q) -> Self {
        PowFrac::new(self.num.scale(c), self.base.clone(), self.k)
    }

    /// Partial derivative by the quotient rule:
    /// `d(n / b^k) = (n' b - k n b') / b^(k+1)`, and `n'` over `b^0` when `k = 0`.
    pub fn deriv(&self, v: Var) -> Self {
        if self.k == 0 {
            return PowFrac::new(self.num.deriv(v), self.base.clone(), 0);
        }
        let kq = Q::from_integer(self.k.into());
        let num = &self.num.deriv(v) * &self.base - (&self.num * &self.base.deriv(v)).scale(&kq);
        PowFrac::new(num, self.base.clone(), self.k + 1)
    }

    /// Equality as rational functions (same base required):
    /// `n1 b^k2 == n2 b^k1`.
    pub fn equals(&self, o: &Self) -> bool {
        self.check_base(o);
        let k = self.k.max(o.k);
        self.num_over(k) == o.num_over(k)
    }

    /// Exact value; `None` when `k > 0` and the base evaluates to zero, or when a negative power
    /// of a variable meets zero.
    pub fn eval(&self, f: &dyn Fn(Var) -> Q) -> Option<Q> {
        let n = self.num.try_eval(f).ok()?;
        if self.k == 0 {
            return Some(n);
        }
        let b = self.base.try_eval(f).ok()?;
        if b.is_zero() {
            return None;
        }
        Some(n / num_traits::pow::Pow::pow(&b, self.k))
    }

    /// Floating-point value (`num / base^k` with `powi`).
    pub fn eval_f64(&self, f: &dyn Fn(Var) -> f64) -> f64 {
        let n = self.num.eval_f64(f);
        if self.k == 0 {
            return n;
        }
        n / self.base.eval_f64(f).powi(self.k as i32)
    }

    /// True if the numerator is zero.
    pub fn is_zero(&self) -> bool {
        self.num.is_zero()
    }

    /// The same value written over `base^k`, for `k >= self.k` (numerator multiplied by
    /// `base^(k - self.k)`); `None` for `k < self.k` (no division is attempted).
    pub fn with_k(&self, k: u32) -> Option<Self> {
        if k >= self.k {
            return Some(PowFrac::new(self.num_over(k), self.base.clone(), k));
        }
        None
    }
}
