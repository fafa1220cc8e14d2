//! Lowering of exact polynomials (and [`PowFrac`]s) into a [`Graph`].
//!
//! A polynomial is written in nested Horner form in the chosen variables, outermost first:
//! with `horner = [tau]`, `sum_e c_e(b) tau^e` becomes `c_0 + tau*(c_1 + tau*(c_2 + ...))`, where
//! each `c_e` is lowered the same way in the remaining Horner variables. Gaps in the exponents
//! multiply by a shared power (`c_0 + tau^3 * c_3`). Negative exponents are written in Horner
//! form in `1/tau` (one division, shared). Variables not in `horner` are expanded as a sum of
//! products `c * x^a * y^b`, the powers built by [`Graph::powi`] so they are shared, and the
//! products built left to right in variable order so that common prefixes are shared.
//! Coefficients are rounded to the nearest `f64` once, at the leaves.

use crate::graph::{Graph, NodeId};
use crate::{Poly, PowFrac, Var};
use num_traits::{One, Signed};

impl Graph {
    /// Lower a polynomial: `inputs` maps each symbol to a node; nested Horner form in the
    /// variables of `horner` (outermost first), remaining variables expanded as sums of products
    /// with shared powers. Constant folding (`x*1`, `x+0`, `0*x`) and hash-consing of equal
    /// subtrees come from the node constructors.
    ///
    /// ```
    /// use codegen::{q, Graph, Poly, Symbols};
    /// let mut s = Symbols::new();
    /// let (t, b) = (s.var("t"), s.var("b"));
    /// // p = 1 + 2 b t + 3 t^2
    /// let p = Poly::one() + Poly::monomial(q(2, 1), &[(b, 1), (t, 1)]) + Poly::monomial(q(3, 1), &[(t, 2)]);
    /// let mut g = Graph::new();
    /// let (tn, bn) = (g.input("t"), g.input("b"));
    /// let out = g.poly(&p, &|v| if v == t { tn } else { bn }, &[t]);
    /// let (lets, outs) = g.emit(&[out]);
    /// assert!(lets.is_empty());
    /// assert_eq!(outs[0].to_string(), "1.0f64 + t * (3.0f64 * t + 2.0f64 * b)");
    /// ```
    pub fn poly(&mut self, p: &Poly, inputs: &dyn Fn(Var) -> NodeId, horner: &[Var]) -> NodeId {
        self.lower(p, inputs, horner)
    }

    /// Lower `f.num / f.base^k` (numerator and base each by [`Graph::poly`], the power by
    /// [`Graph::powi`]).
    pub fn powfrac(
        &mut self,
        f: &PowFrac,
        inputs: &dyn Fn(Var) -> NodeId,
        horner: &[Var],
    ) -> NodeId {
        let n = self.poly(&f.num, inputs, horner);
        if f.k == 0 {
            return n;
        }
        let b = self.poly(&f.base, inputs, horner);
        let bk = self.powi(b, f.k as i32);
        self.div(n, bk)
    }

    fn lower(&mut self, p: &Poly, inputs: &dyn Fn(Var) -> NodeId, horner: &[Var]) -> NodeId {
        if p.is_zero() {
            return self.constant(0.0);
        }
        let Some((&v, rest)) = horner.split_first() else {
            return self.expand(p, inputs);
        };
        let coeffs = p.coeffs_in(v);
        if coeffs.len() == 1 && coeffs.contains_key(&0) {
            return self.lower(&coeffs[&0], inputs, rest);
        }
        let x = inputs(v);
        // Nonnegative exponents: Horner in x, highest first.
        let pos: Vec<(i32, &Poly)> = coeffs
            .iter()
            .rev()
            .filter(|(e, _)| **e >= 0)
            .map(|(e, c)| (*e, c))
            .collect();
        // Negative exponents: Horner in 1/x, most negative first.
        let neg: Vec<(i32, &Poly)> = coeffs
            .iter()
            .filter(|(e, _)| **e < 0)
            .map(|(e, c)| (-*e, c))
            .collect();
        let mut total = self.constant(0.0);
        if !pos.is_empty() {
            let h = self.horner(&pos, x, inputs, rest);
            total = self.add(total, h);
        }
        if !neg.is_empty() {
            let one = self.constant(1.0);
            let w = self.div(one, x);
            let h = self.horner(&neg, w, inputs, rest);
            total = self.add(total, h);
        }
        total
    }

    /// Horner form of `sum c_e x^e` with `es` sorted by decreasing exponent `e >= 0`.
    fn horner(
        &mut self,
        es: &[(i32, &Poly)],
        x: NodeId,
        inputs: &dyn Fn(Var) -> NodeId,
        rest: &[Var],
    ) -> NodeId {
        let (top, c_top) = es[0];
        let mut acc = self.lower(c_top, inputs, rest);
        let mut prev = top;
        for &(e, c) in &es[1..] {
            let xp = self.powi(x, prev - e);
            let scaled = self.mul(acc, xp);
            let ce = self.lower(c, inputs, rest);
            acc = self.add(scaled, ce);
            prev = e;
        }
        if prev > 0 {
            let xp = self.powi(x, prev);
            acc = self.mul(acc, xp);
        }
        acc
    }

    /// Expanded sum of products, terms in canonical order.
    fn expand(&mut self, p: &Poly, inputs: &dyn Fn(Var) -> NodeId) -> NodeId {
        let mut acc = self.constant(0.0);
        for (powers, c) in p.terms() {
            let mut prod = self.constant(1.0);
            for &(v, e) in powers {
                let x = inputs(v);
                let xe = self.powi(x, e);
                prod = self.mul(prod, xe);
            }
            let a = c.abs();
            let term = if a.is_one() {
                prod
            } else {
                let k = self.constant_q(&a);
                self.mul(k, prod)
            };
            acc = if c.is_negative() {
                self.sub(acc, term)
            } else {
                self.add(acc, term)
            };
        }
        acc
    }
}
