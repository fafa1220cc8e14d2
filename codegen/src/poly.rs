//! Sparse multivariate Laurent polynomials over the rationals [`Q`].
//!
//! A [`Poly`] is a finite sum of terms `c * x1^e1 * ... * xn^en` with `c` a nonzero rational and
//! integer exponents `ei` (negative allowed, so `1/t_f` is a monomial). The representation is
//! canonical, so `==` and `Hash` are equality of polynomials:
//! - a monomial is a list of `(Var, exponent)` sorted by variable, with no zero exponent;
//! - the terms are sorted by monomial, each monomial appears once, no coefficient is zero.
//!
//! The arithmetic operators live in `poly_ops.rs`.

use crate::rational::{q_to_f64, Q};
use crate::{AlgebraError, Symbols, Var};
use num_traits::{One, Signed, Zero};
use std::collections::{BTreeMap, BTreeSet};

/// A monomial: `(variable, exponent)` pairs sorted by variable, exponents nonzero.
pub(crate) type Mono = Vec<(Var, i32)>;

/// Sparse multivariate Laurent polynomial over [`Q`] (exponents `i32`, negative allowed).
///
/// ```
/// use codegen::{q, Poly, Symbols};
/// let mut s = Symbols::new();
/// let (x, y) = (s.var("x"), s.var("y"));
/// let p = (Poly::var(x) + Poly::var(y)).pow(2);
/// assert_eq!(p.num_terms(), 3);
/// assert_eq!(p.deriv(x), Poly::var(x).scale(&q(2, 1)) + Poly::var(y).scale(&q(2, 1)));
/// assert_eq!(p.display(&s), "2*x*y + x^2 + y^2"); // canonical order
/// let inv = Poly::monomial(q(1, 2), &[(x, -1)]);
/// assert_eq!(inv.display(&s), "1/2*x^-1");
/// ```
#[derive(Clone, PartialEq, Eq, Hash, Debug, Default)]
pub struct Poly {
    /// Sorted by monomial, monomials distinct, coefficients nonzero.
    pub(crate) terms: Vec<(Mono, Q)>,
}

/// Product of two monomials (merge of sorted lists, zero exponents removed).
pub(crate) fn mono_mul(a: &[(Var, i32)], b: &[(Var, i32)]) -> Mono {
    let mut out = Vec::with_capacity(a.len() + b.len());
    let (mut i, mut j) = (0, 0);
    while i < a.len() && j < b.len() {
        match a[i].0.cmp(&b[j].0) {
            std::cmp::Ordering::Less => {
                out.push(a[i]);
                i += 1;
            }
            std::cmp::Ordering::Greater => {
                out.push(b[j]);
                j += 1;
            }
            std::cmp::Ordering::Equal => {
                let e = a[i]
                    .1
                    .checked_add(b[j].1)
                    .expect("codegen::Poly: exponent overflow");
                if e != 0 {
                    out.push((a[i].0, e));
                }
                i += 1;
                j += 1;
            }
        }
    }
    out.extend_from_slice(&a[i..]);
    out.extend_from_slice(&b[j..]);
    out
}

impl Poly {
    /// Build from `(monomial, coefficient)` pairs in any order, with repeats and zeros allowed:
    /// sums repeated monomials and drops zero coefficients.
    pub(crate) fn from_map(map: BTreeMap<Mono, Q>) -> Self {
        Poly {
            terms: map.into_iter().filter(|(_, c)| !c.is_zero()).collect(),
        }
    }

    /// Build from terms `(powers, coefficient)` in any order; powers may repeat a variable and
    /// contain zero exponents, repeated monomials are summed.
    pub fn from_terms<'a, I>(terms: I) -> Self
    where
        I: IntoIterator<Item = (&'a [(Var, i32)], Q)>,
    {
        let mut map: BTreeMap<Mono, Q> = BTreeMap::new();
        for (powers, c) in terms {
            let m = Self::normal_mono(powers);
            *map.entry(m).or_insert_with(Q::zero) += c;
        }
        Self::from_map(map)
    }

    fn normal_mono(powers: &[(Var, i32)]) -> Mono {
        let mut m: BTreeMap<Var, i32> = BTreeMap::new();
        for &(v, e) in powers {
            let slot = m.entry(v).or_insert(0);
            *slot = slot
                .checked_add(e)
                .expect("codegen::Poly: exponent overflow");
        }
        m.into_iter().filter(|&(_, e)| e != 0).collect()
    }

    /// The zero polynomial.
    pub fn zero() -> Self {
        Poly { terms: Vec::new() }
    }

    /// The constant 1.
    pub fn one() -> Self {
        Self::constant(Q::one())
    }

    /// The constant `c`.
    pub fn constant(c: Q) -> Self {
        if c.is_zero() {
            Self::zero()
        } else {
            Poly {
                terms: vec![(Vec::new(), c)],
            }
        }
    }

    /// The integer constant `i`.
    pub fn int(i: i64) -> Self {
        Self::constant(Q::from_integer(i.into()))
    }

    /// The polynomial `v`.
    pub fn var(v: Var) -> Self {
        Poly {
            terms: vec![(vec![(v, 1)], Q::one())],
        }
    }

    /// The single term `c * prod v^e`; `powers` may be in any order, repeat a variable (exponents
    /// add) and hold zero exponents.
    pub fn monomial(c: Q, powers: &[(Var, i32)]) -> Self {
        if c.is_zero() {
            return Self::zero();
        }
        Poly {
            terms: vec![(Self::normal_mono(powers), c)],
        }
    }

    /// True for the zero polynomial.
    pub fn is_zero(&self) -> bool {
        self.terms.is_empty()
    }

    /// The value if the polynomial is a constant (`Some(0)` for zero).
    pub fn as_constant(&self) -> Option<Q> {
        match self.terms.as_slice() {
            [] => Some(Q::zero()),
            [(m, c)] if m.is_empty() => Some(c.clone()),
            _ => None,
        }
    }

    /// The single term `(coefficient, powers)` if the polynomial is one nonzero monomial.
    pub fn as_monomial(&self) -> Option<(&Q, &[(Var, i32)])> {
        match self.terms.as_slice() {
            [(m, c)] => Some((c, m.as_slice())),
            _ => None,
        }
    }

    /// `c * self`.
    pub fn scale(&self, c: &Q) -> Self {
        if c.is_zero() {
            return Self::zero();
        }
        Poly {
            terms: self.terms.iter().map(|(m, k)| (m.clone(), k * c)).collect(),
        }
    }

    /// `self^n` by repeated squaring (`self^0 = 1`, also for zero).
    pub fn pow(&self, n: u32) -> Self {
        let mut result = Self::one();
        let mut base = self.clone();
        let mut n = n;
        while n > 0 {
            if n & 1 == 1 {
                result = &result * &base;
            }
            n >>= 1;
            if n > 0 {
                base = &base * &base;
            }
        }
        result
    }

    /// `self^n` for any integer `n`.
    ///
    /// # Errors
    /// [`AlgebraError::NotInvertible`] if `n < 0` and `self` is not a single monomial.
    pub fn powi(&self, n: i32) -> Result<Self, AlgebraError> {
        if n >= 0 {
            return Ok(self.pow(n as u32));
        }
        match self.as_monomial() {
            Some((c, m)) => {
                let inv: Vec<(Var, i32)> = m.iter().map(|&(v, e)| (v, -e)).collect();
                Ok(Self::monomial(c.recip(), &inv).pow(n.unsigned_abs()))
            }
            None => Err(AlgebraError::NotInvertible {
                exponent: n,
                terms: self.num_terms(),
            }),
        }
    }

    /// Partial derivative `d self / d v` (Laurent terms included: `d v^-2 = -2 v^-3`).
    pub fn deriv(&self, v: Var) -> Self {
        let mut map = BTreeMap::new();
        for (m, c) in &self.terms {
            if let Some(pos) = m.iter().position(|&(w, _)| w == v) {
                let e = m[pos].1;
                let mut nm = m.clone();
                if e == 1 {
                    nm.remove(pos);
                } else {
                    nm[pos].1 = e - 1;
                }
                map.insert(nm, c * Q::from_integer(e.into()));
            }
        }
        Self::from_map(map)
    }

    /// `n`-th partial derivative in `v`.
    pub fn deriv_n(&self, v: Var, n: u32) -> Self {
        let mut p = self.clone();
        for _ in 0..n {
            p = p.deriv(v);
        }
        p
    }

    /// The antiderivative in `v` with zero constant of integration: `v^e -> v^(e+1)/(e+1)`.
    ///
    /// # Errors
    /// [`AlgebraError::LogarithmicIntegral`] if a term holds `v^-1`.
    pub fn integrate(&self, v: Var) -> Result<Self, AlgebraError> {
        let mut map = BTreeMap::new();
        for (m, c) in &self.terms {
            let e = m.iter().find(|&&(w, _)| w == v).map_or(0, |&(_, e)| e);
            if e == -1 {
                return Err(AlgebraError::LogarithmicIntegral { var: v });
            }
            let nm = mono_mul(m, &[(v, 1)]);
            map.insert(nm, c / Q::from_integer((e + 1).into()));
        }
        Ok(Self::from_map(map))
    }

    /// The definite integral over `v` from `lo` to `hi` (polynomials substituted for the limits).
    ///
    /// # Errors
    /// As [`Poly::integrate`] and [`Poly::subst`].
    pub fn integrate_between(&self, v: Var, lo: &Poly, hi: &Poly) -> Result<Self, AlgebraError> {
        let f = self.integrate(v)?;
        Ok(f.subst(v, hi)? - f.subst(v, lo)?)
    }

    /// Replace `v` by the polynomial `by` and expand.
    ///
    /// # Errors
    /// [`AlgebraError::NonMonomialInverse`] if `v` appears with a negative exponent and `by` is
    /// not a single monomial; [`AlgebraError::DivisionByZero`] if it does and `by` is zero.
    pub fn subst(&self, v: Var, by: &Poly) -> Result<Self, AlgebraError> {
        let mut map = BTreeMap::new();
        let Some((lo, _)) = self.degree_in(v) else {
            return Ok(Self::zero());
        };
        let inverse = if lo < 0 {
            match by.as_monomial() {
                Some(_) => Some(by.powi(-1).expect("monomial is invertible")),
                None if by.is_zero() => return Err(AlgebraError::DivisionByZero { var: v }),
                None => {
                    return Err(AlgebraError::NonMonomialInverse {
                        var: v,
                        exponent: lo,
                        terms: by.num_terms(),
                    })
                }
            }
        } else {
            None
        };
        // Powers of `by` (and of its inverse) are computed once each.
        let mut powers: BTreeMap<i32, Poly> = BTreeMap::new();
        for (e, coeff) in self.coeffs_in(v) {
            let pe = powers
                .entry(e)
                .or_insert_with(|| match (&inverse, e >= 0) {
                    (_, true) => by.pow(e as u32),
                    (Some(inv), false) => inv.pow(e.unsigned_abs()),
                    (None, false) => unreachable!("lo < 0 sets inverse"),
                })
                .clone();
            for (m, c) in (&coeff * &pe).terms {
                let slot = map.entry(m).or_insert_with(Q::zero);
                *slot += c;
            }
        }
        Ok(Self::from_map(map))
    }

    /// Collect by powers of `v`: `self = sum_e coeffs[e] * v^e`, each coefficient free of `v`.
    /// Terms without `v` go to exponent 0; the zero polynomial gives an empty map.
    pub fn coeffs_in(&self, v: Var) -> BTreeMap<i32, Poly> {
        let mut groups: BTreeMap<i32, BTreeMap<Mono, Q>> = BTreeMap::new();
        for (m, c) in &self.terms {
            let (e, rest) = match m.iter().position(|&(w, _)| w == v) {
                Some(pos) => {
                    let mut r = m.clone();
                    let (_, e) = r.remove(pos);
                    (e, r)
                }
                None => (0, m.clone()),
            };
            groups.entry(e).or_default().insert(rest, c.clone());
        }
        groups
            .into_iter()
            .map(|(e, g)| (e, Self::from_map(g)))
            .collect()
    }

    /// `(min, max)` exponent of `v` over all terms (0 for terms without `v`); `None` for zero.
    pub fn degree_in(&self, v: Var) -> Option<(i32, i32)> {
        self.terms
            .iter()
            .map(|(m, _)| m.iter().find(|&&(w, _)| w == v).map_or(0, |&(_, e)| e))
            .fold(None, |acc, e| match acc {
                None => Some((e, e)),
                Some((lo, hi)) => Some((lo.min(e), hi.max(e))),
            })
    }

    /// Total degree range `(min, max)` of the monomials (sum of exponents); `None` for zero.
    pub fn total_degree(&self) -> Option<(i32, i32)> {
        self.terms
            .iter()
            .map(|(m, _)| m.iter().map(|&(_, e)| e).sum::<i32>())
            .fold(None, |acc, e| match acc {
                None => Some((e, e)),
                Some((lo, hi)) => Some((lo.min(e), hi.max(e))),
            })
    }

    /// The variables that occur.
    pub fn vars(&self) -> BTreeSet<Var> {
        self.terms
            .iter()
            .flat_map(|(m, _)| m.iter().map(|&(v, _)| v))
            .collect()
    }

    /// Exact value with every variable `v` replaced by `f(v)`.
    ///
    /// # Errors
    /// [`AlgebraError::DivisionByZero`] if a variable with a negative exponent is zero.
    pub fn try_eval(&self, f: &dyn Fn(Var) -> Q) -> Result<Q, AlgebraError> {
        let mut values: BTreeMap<Var, Q> = BTreeMap::new();
        let mut sum = Q::zero();
        for (m, c) in &self.terms {
            let mut t = c.clone();
            for &(v, e) in m {
                let x = values.entry(v).or_insert_with(|| f(v));
                if e < 0 && x.is_zero() {
                    return Err(AlgebraError::DivisionByZero { var: v });
                }
                t *= num_traits::pow::Pow::pow(&*x, e);
            }
            sum += t;
        }
        Ok(sum)
    }

    /// Exact value with every variable `v` replaced by `f(v)`.
    ///
    /// # Panics
    /// Panics if a variable with a negative exponent evaluates to zero (use
    /// [`Poly::try_eval`] to get an error instead).
    pub fn eval(&self, f: &dyn Fn(Var) -> Q) -> Q {
        self.try_eval(f)
            .unwrap_or_else(|e| panic!("codegen::Poly::eval: {e}"))
    }

    /// Floating-point value (coefficients rounded to nearest, powers by `powi`, terms summed in
    /// canonical order). For checks; generated code uses [`crate::Graph::poly`].
    pub fn eval_f64(&self, f: &dyn Fn(Var) -> f64) -> f64 {
        let mut values: BTreeMap<Var, f64> = BTreeMap::new();
        self.terms
            .iter()
            .map(|(m, c)| {
                m.iter().fold(q_to_f64(c), |acc, &(v, e)| {
                    acc * values.entry(v).or_insert_with(|| f(v)).powi(e)
                })
            })
            .sum()
    }

    /// The terms `(powers, coefficient)` in canonical order.
    pub fn terms(&self) -> impl Iterator<Item = (&[(Var, i32)], &Q)> {
        self.terms.iter().map(|(m, c)| (m.as_slice(), c))
    }

    /// Number of terms.
    pub fn num_terms(&self) -> usize {
        self.terms.len()
    }

    /// Largest absolute value of a coefficient (0 for zero).
    pub fn max_abs_coeff(&self) -> Q {
        self.terms
            .iter()
            .map(|(_, c)| c.abs())
            .max()
            .unwrap_or_else(Q::zero)
    }

    /// Human-readable form, e.g. `3/2*x^2*y^-1 - z + 1`, terms in canonical order.
    pub fn display(&self, s: &Symbols) -> String {
        if self.terms.is_empty() {
            return "0".to_owned();
        }
        let mut out = String::new();
        for (i, (m, c)) in self.terms.iter().enumerate() {
            let negative = c.is_negative();
            if i == 0 {
                if negative {
                    out.push('-');
                }
            } else {
                out.push_str(if negative { " - " } else { " + " });
            }
            let a = c.abs();
            let mut factors: Vec<String> = Vec::new();
            if !a.is_one() || m.is_empty() {
                factors.push(a.to_string());
            }
            for &(v, e) in m {
                if e == 1 {
                    factors.push(s.name(v).to_owned());
                } else {
                    factors.push(format!("{}^{}", s.name(v), e));
                }
            }
            out.push_str(&factors.join("*"));
        }
        out
    }
}

impl From<Var> for Poly {
    fn from(v: Var) -> Self {
        Poly::var(v)
    }
}

impl From<Q> for Poly {
    fn from(c: Q) -> Self {
        Poly::constant(c)
    }
}

impl From<i64> for Poly {
    fn from(i: i64) -> Self {
        Poly::int(i)
    }
}
