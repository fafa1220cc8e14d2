//! Property tests of `PowFrac` (`num / base^k`, the small-angle model (5)): the quotient rule
//! checked against the product rule on the multiplied-out form, and `+`, `*` checked against
//! exact evaluation.

mod common;

use codegen::{q, Poly, PowFrac, Var};
use common::*;
use num_traits::Zero;
use proptest::prelude::*;

/// A base that is not zero (as a polynomial), e.g. F1'' + g.
fn base() -> impl Strategy<Value = Poly> {
    (plain_poly(3), 1i64..=20).prop_map(|(p, g)| p + Poly::constant(q(g, 2)))
}

fn frac(b: Poly) -> impl Strategy<Value = PowFrac> {
    (poly(4), 0u32..=3).prop_map(move |(n, k)| PowFrac::new(n, b.clone(), k))
}

/// Two fractions over a common base.
fn pair() -> impl Strategy<Value = (PowFrac, PowFrac)> {
    base().prop_flat_map(|b| (frac(b.clone()), frac(b)))
}

proptest! {
    #![proptest_config(ProptestConfig { cases: 128, ..ProptestConfig::default() })]

    /// f = n / b^k satisfies f * b^k = n; differentiating by the product rule gives
    /// f' b^k + f (b^k)' = n'. This checks the quotient rule without using its formula.
    #[test]
    fn quotient_rule_against_multiplied_out_form((f, _) in pair(), v in var()) {
        let b = f.base.clone();
        let bk = b.pow(f.k);
        let lhs = f.deriv(v).mul(&PowFrac::from_poly(bk.clone(), b.clone()))
            .add(&f.mul(&PowFrac::from_poly(bk.deriv(v), b.clone())));
        prop_assert!(lhs.equals(&PowFrac::from_poly(f.num.deriv(v), b)));
    }

    #[test]
    fn product_and_sum_rules((f, g) in pair(), v in var()) {
        let d_prod = f.mul(&g).deriv(v);
        let rule = f.deriv(v).mul(&g).add(&f.mul(&g.deriv(v)));
        prop_assert!(d_prod.equals(&rule));
        prop_assert!(f.add(&g).deriv(v).equals(&f.deriv(v).add(&g.deriv(v))));
        prop_assert!(f.sub(&g).deriv(v).equals(&f.deriv(v).sub(&g.deriv(v))));
    }

    #[test]
    fn operations_agree_with_exact_evaluation((f, g) in pair(), pt in point()) {
        let at = at(&pt);
        let (Some(fv), Some(gv)) = (f.eval(&at), g.eval(&at)) else {
            // Only when the base vanishes at the point.
            prop_assert!(f.base.eval(&at).is_zero());
            return Ok(());
        };
        prop_assert_eq!(f.add(&g).eval(&at), Some(&fv + &gv));
        prop_assert_eq!(f.sub(&g).eval(&at), Some(&fv - &gv));
        prop_assert_eq!(f.mul(&g).eval(&at), Some(&fv * &gv));
        prop_assert_eq!(f.neg().eval(&at), Some(-&fv));
        prop_assert_eq!(f.scale(&q(5, 3)).eval(&at), Some(&fv * q(5, 3)));
        let with = f.with_k(f.k + 2).unwrap();
        prop_assert!(with.equals(&f));
        prop_assert_eq!(with.eval(&at), Some(fv));
    }

    /// The derivative in a variable the fraction does not contain is zero; in a variable only the
    /// numerator contains, it is the numerator's derivative over the same power.
    #[test]
    fn derivative_in_numerator_only_variable(n in poly(4), k in 0u32..3, g in 1i64..10) {
        let w = Var(7);
        let b = Poly::var(w) + Poly::constant(q(g, 1));
        let f = PowFrac::new(n.clone(), b.clone(), k);
        let d = f.deriv(X);
        prop_assert!(d.equals(&PowFrac::new(n.deriv(X), b, k)));
        prop_assert!(f.deriv(Var(9)).is_zero());
    }
}

#[test]
fn eval_is_none_where_the_base_vanishes() {
    let b = Poly::var(X) - Poly::int(2);
    let f = PowFrac::new(Poly::one(), b.clone(), 2);
    assert_eq!(f.eval(&|_| q(2, 1)), None);
    assert_eq!(f.eval(&|_| q(3, 1)), Some(q(1, 1)));
    assert_eq!(f.eval(&|_| q(4, 1)), Some(q(1, 4)));
    // k = 0 never divides.
    assert_eq!(
        PowFrac::from_poly(Poly::int(5), b).eval(&|_| q(2, 1)),
        Some(q(5, 1))
    );
    // eval_f64 agrees.
    assert_eq!(f.eval_f64(&|_| 4.0), 0.25);
}

#[test]
fn known_derivative() {
    // d/dx (x / (x + 1)) = 1 / (x + 1)^2
    let b = Poly::var(X) + Poly::one();
    let f = PowFrac::new(Poly::var(X), b.clone(), 1);
    let d = f.deriv(X);
    assert_eq!(d.k, 2);
    assert!(d.equals(&PowFrac::new(Poly::one(), b, 2)));
}

#[test]
#[should_panic(expected = "different bases")]
fn mixing_bases_is_a_bug() {
    let f = PowFrac::new(Poly::one(), Poly::var(X), 1);
    let g = PowFrac::new(Poly::one(), Poly::var(Y), 1);
    let _ = f.add(&g);
}
