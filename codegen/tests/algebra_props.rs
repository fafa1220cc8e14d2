//! Property tests of the exact polynomial algebra: ring laws, evaluation as a ring
//! homomorphism, calculus identities, substitution and collection.

mod common;

use codegen::{q, AlgebraError, Poly, Var, Q};
use common::*;
use num_traits::{One, Zero};
use proptest::prelude::*;

proptest! {
    #![proptest_config(ProptestConfig { cases: 192, ..ProptestConfig::default() })]

    #[test]
    fn addition_is_commutative_and_associative(a in poly(5), b in poly(5), c in poly(5)) {
        prop_assert_eq!(&a + &b, &b + &a);
        prop_assert_eq!((&a + &b) + &c, &a + (&b + &c));
    }

    #[test]
    fn multiplication_is_commutative_and_associative(a in poly(4), b in poly(4), c in poly(4)) {
        prop_assert_eq!(&a * &b, &b * &a);
        prop_assert_eq!((&a * &b) * &c, &a * (&b * &c));
    }

    #[test]
    fn distributive(a in poly(4), b in poly(4), c in poly(4)) {
        prop_assert_eq!(&a * (&b + &c), &a * &b + &a * &c);
        prop_assert_eq!((&a - &b) * &c, &a * &c - &b * &c);
    }

    #[test]
    fn identities_and_inverse(a in poly(6)) {
        prop_assert_eq!(&a + Poly::zero(), a.clone());
        prop_assert_eq!(&a * Poly::one(), a.clone());
        prop_assert!((&a * Poly::zero()).is_zero());
        prop_assert!((&a + (-&a)).is_zero());
        prop_assert!((&a - &a).is_zero());
        prop_assert_eq!(-(-a.clone()), a.clone());
        prop_assert_eq!(a.scale(&q(-1, 1)), -&a);
        prop_assert_eq!(a.scale(&q(3, 7)), &a * Poly::constant(q(3, 7)));
    }

    #[test]
    fn owned_and_borrowed_operators_agree(a in poly(4), b in poly(4)) {
        let sum = &a + &b;
        prop_assert_eq!(a.clone() + b.clone(), sum.clone());
        prop_assert_eq!(a.clone() + &b, sum.clone());
        prop_assert_eq!(&a + b.clone(), sum.clone());
        let mut s = a.clone();
        s += &b;
        prop_assert_eq!(s, sum);
        let mut d = a.clone();
        d -= b.clone();
        prop_assert_eq!(d, a.clone() - &b);
        let mut m = a.clone();
        m *= &b;
        prop_assert_eq!(m, a.clone() * b.clone());
    }

    /// Evaluation is a ring homomorphism: this checks `+`, `*` and `pow` against exact arithmetic
    /// on numbers, independently of the polynomial representation.
    #[test]
    fn evaluation_is_a_homomorphism(a in poly(5), b in poly(5), pt in point(), n in 0u32..4) {
        let f = at(&pt);
        prop_assert_eq!((&a + &b).eval(&f), a.eval(&f) + b.eval(&f));
        prop_assert_eq!((&a - &b).eval(&f), a.eval(&f) - b.eval(&f));
        prop_assert_eq!((&a * &b).eval(&f), a.eval(&f) * b.eval(&f));
        let an = a.eval(&f);
        let mut expected = Q::one();
        for _ in 0..n { expected *= &an; }
        prop_assert_eq!(a.pow(n).eval(&f), expected);
    }

    #[test]
    fn canonical_form(a in poly(6)) {
        // Sorted, distinct monomials, nonzero coefficients, no zero exponent, vars sorted.
        let terms: Vec<_> = a.terms().collect();
        for w in terms.windows(2) {
            prop_assert!(w[0].0 < w[1].0);
        }
        for (m, c) in &terms {
            prop_assert!(!c.is_zero());
            for pair in m.windows(2) { prop_assert!(pair[0].0 < pair[1].0); }
            prop_assert!(m.iter().all(|&(_, e)| e != 0));
        }
        prop_assert_eq!(terms.len(), a.num_terms());
        // Rebuilding from the terms gives the same value.
        let rebuilt = Poly::from_terms(a.terms().map(|(m, c)| (m, c.clone())));
        prop_assert_eq!(rebuilt, a);
    }

    #[test]
    fn product_rule(a in poly(4), b in poly(4), v in var()) {
        prop_assert_eq!((&a * &b).deriv(v), a.deriv(v) * &b + &a * b.deriv(v));
    }

    #[test]
    fn derivative_is_linear_and_kills_constants(a in poly(5), b in poly(5), c in small_q(), v in var()) {
        prop_assert_eq!((&a + &b.scale(&c)).deriv(v), a.deriv(v) + b.deriv(v).scale(&c));
        prop_assert!(Poly::constant(c).deriv(v).is_zero());
    }

    #[test]
    fn derivative_of_integral(a in poly(6), v in var()) {
        // Drop the v^-1 terms, whose integral is a logarithm.
        let has_log = |m: &[(Var, i32)]| m.iter().any(|&(w, e)| w == v && e == -1);
        let clean = Poly::from_terms(a.terms().filter(|(m, _)| !has_log(m)).map(|(m, c)| (m, c.clone())));
        prop_assert_eq!(clean.integrate(v).unwrap().deriv(v), clean);
        // And the original errs exactly when it has such a term.
        let any_log = a.terms().any(|(m, _)| has_log(m));
        match a.integrate(v) {
            Ok(_) => prop_assert!(!any_log),
            Err(e) => {
                prop_assert!(any_log);
                prop_assert_eq!(e, AlgebraError::LogarithmicIntegral { var: v });
            }
        }
    }

    #[test]
    fn integral_of_derivative_up_to_constant(a in plain_poly(6), v in var()) {
        // For polynomials (no negative powers) integrate(deriv p) = p - p|_{v=0}.
        let back = a.deriv(v).integrate(v).unwrap();
        let at_zero = a.subst(v, &Poly::zero()).unwrap();
        prop_assert_eq!(back, &a - at_zero);
    }

    #[test]
    fn substitution_commutes_with_evaluation(a in poly(5), r in poly(3), v in var(), pt in point()) {
        let f = at(&pt);
        let negative = a.degree_in(v).is_some_and(|(lo, _)| lo < 0);
        match a.subst(v, &r) {
            Ok(s) => {
                prop_assert!(!negative || r.num_terms() == 1);
                let rv = r.eval(&f);
                let g = |w: Var| if w == v { rv.clone() } else { f(w) };
                prop_assert_eq!(s.eval(&f), a.eval(&g));
            }
            Err(e) => {
                prop_assert!(negative && r.num_terms() != 1, "unexpected {e}");
            }
        }
    }

    #[test]
    fn substitution_by_a_monomial_with_negative_powers(a in poly(5), c in nonzero_q(), ex in -2i32..=2, v in var(), pt in point()) {
        let f = at(&pt);
        let w = if v == X { Y } else { X };
        let r = Poly::monomial(c, &[(w, ex), (Z, 1)]);
        let s = a.subst(v, &r).unwrap();
        let rv = r.eval(&f);
        let g = |u: Var| if u == v { rv.clone() } else { f(u) };
        prop_assert_eq!(s.eval(&f), a.eval(&g));
    }

    #[test]
    fn coefficients_recombine(a in poly(6), v in var()) {
        let coeffs = a.coeffs_in(v);
        let mut sum = Poly::zero();
        for (e, c) in &coeffs {
            prop_assert!(!c.vars().contains(&v));
            prop_assert!(!c.is_zero());
            sum += c * Poly::monomial(Q::one(), &[(v, *e)]);
        }
        prop_assert_eq!(sum, a.clone());
        let range = coeffs.keys().next().map(|lo| (*lo, *coeffs.keys().last().unwrap()));
        prop_assert_eq!(a.degree_in(v), range);
    }

    #[test]
    fn vars_are_the_variables_that_occur(a in poly(6)) {
        for v in VARS {
            let occurs = a.degree_in(v).is_some_and(|(lo, hi)| lo != 0 || hi != 0);
            prop_assert_eq!(a.vars().contains(&v), occurs);
        }
    }

    #[test]
    fn eval_f64_close_to_exact(a in poly(6), pt in point()) {
        let f = at(&pt);
        let exact = codegen::q_to_f64(&a.eval(&f));
        let fp: Vec<f64> = pt.iter().map(codegen::q_to_f64).collect();
        let approx = a.eval_f64(&|v| fp[usize::from(v.0)]);
        let scale: f64 = a.terms().map(|(m, c)| {
            m.iter().fold(codegen::q_to_f64(c).abs(), |acc, &(v, e)| acc * fp[usize::from(v.0)].abs().powi(e))
        }).sum();
        prop_assert!((approx - exact).abs() <= 1e-13 * scale.max(1e-300), "{approx} vs {exact}");
    }
}

#[test]
fn powers_and_derivatives_of_monomials() {
    let x3 = Poly::monomial(q(1, 1), &[(X, 3)]);
    assert_eq!(x3.deriv(X), Poly::monomial(q(3, 1), &[(X, 2)]));
    let xm2 = Poly::monomial(q(1, 1), &[(X, -2)]);
    assert_eq!(xm2.deriv(X), Poly::monomial(q(-2, 1), &[(X, -3)]));
    assert_eq!(
        xm2.integrate(X).unwrap(),
        Poly::monomial(q(-1, 1), &[(X, -1)])
    );
    assert_eq!(x3.deriv_n(X, 3), Poly::int(6));
    assert!(x3.deriv_n(X, 4).is_zero());
    // powi of a monomial and of a sum.
    let m = Poly::monomial(q(2, 3), &[(X, 1), (Y, -1)]);
    assert_eq!(
        m.powi(-2).unwrap(),
        Poly::monomial(q(9, 4), &[(X, -2), (Y, 2)])
    );
    let s = Poly::var(X) + Poly::one();
    assert_eq!(
        s.powi(-1),
        Err(AlgebraError::NotInvertible {
            exponent: -1,
            terms: 2
        })
    );
    assert_eq!(s.pow(3), &s * &s * &s);
    assert_eq!(s.pow(0), Poly::one());
    // monomial normalises repeated variables and zero exponents.
    assert_eq!(
        Poly::monomial(q(1, 1), &[(X, 2), (Y, 0), (X, -2)]),
        Poly::one()
    );
    assert!(Poly::monomial(q(0, 1), &[(X, 2)]).is_zero());
}

#[test]
fn constants_and_accessors() {
    assert_eq!(Poly::zero().as_constant(), Some(Q::zero()));
    assert_eq!(Poly::int(-4).as_constant(), Some(q(-4, 1)));
    assert_eq!(Poly::var(X).as_constant(), None);
    assert_eq!(Poly::zero().degree_in(X), None);
    let p = Poly::monomial(q(1, 2), &[(X, -1), (Y, 2)]) + Poly::var(X).pow(3);
    assert_eq!(p.degree_in(X), Some((-1, 3)));
    assert_eq!(p.degree_in(Z), Some((0, 0)));
    assert_eq!(p.total_degree(), Some((1, 3)));
    assert_eq!(p.max_abs_coeff(), q(1, 1));
}

#[test]
fn errors_name_the_problem() {
    let p = Poly::monomial(q(1, 1), &[(X, -1)]);
    let e = p.integrate(X).unwrap_err();
    assert!(e.to_string().contains("#0^-1"), "{e}");
    let e = p.subst(X, &(Poly::var(Y) + Poly::one())).unwrap_err();
    assert_eq!(
        e,
        AlgebraError::NonMonomialInverse {
            var: X,
            exponent: -1,
            terms: 2
        }
    );
    assert!(e.to_string().contains("2 terms"), "{e}");
    assert_eq!(
        p.subst(X, &Poly::zero()).unwrap_err(),
        AlgebraError::DivisionByZero { var: X }
    );
    assert_eq!(
        p.try_eval(&|_| Q::zero()).unwrap_err(),
        AlgebraError::DivisionByZero { var: X }
    );
    // Substituting into a polynomial without negative powers of X accepts any replacement.
    let r = Poly::var(Y) + Poly::one();
    assert_eq!(Poly::var(X).pow(2).subst(X, &r).unwrap(), r.pow(2));
}

#[test]
fn display_uses_names() {
    let mut s = codegen::Symbols::new();
    let tf = s.var("t_f");
    let tau = s.var("tau");
    let p = Poly::monomial(q(-3, 2), &[(tf, -1), (tau, 2)]) + Poly::int(1) - Poly::var(tau);
    assert_eq!(p.display(&s), "1 - 3/2*t_f^-1*tau^2 - tau");
    assert_eq!(Poly::zero().display(&s), "0");
    assert_eq!((-Poly::one()).display(&s), "-1");
}
