//! The expression graph: lowering checked through the interpreter against exact evaluation,
//! sharing of common subexpressions, constant folding, float literals, and the loop check.

mod common;

use codegen::{float_literal, format_file, has_no_loops, q, q_to_f64, Graph, Poly, Q};
use common::*;
use proptest::prelude::*;

const NAMES: [&str; 3] = ["x[0]", "x[1]", "v.z"];

fn lower(g: &mut Graph, p: &Poly, horner: &[codegen::Var]) -> codegen::NodeId {
    let ids: Vec<_> = NAMES.iter().map(|n| g.input(n)).collect();
    g.poly(p, &|v| ids[usize::from(v.0)], horner)
}

/// Sum of |terms| at the point: the natural scale of the rounding error of any evaluation order.
fn abs_scale(p: &Poly, fp: &[f64; 3]) -> f64 {
    p.terms()
        .map(|(m, c)| {
            m.iter().fold(q_to_f64(c).abs(), |acc, &(v, e)| {
                acc * fp[usize::from(v.0)].abs().powi(e)
            })
        })
        .sum()
}

fn horner_choice() -> impl Strategy<Value = Vec<codegen::Var>> {
    prop_oneof![
        Just(vec![]),
        Just(vec![X]),
        Just(vec![Z, X]),
        Just(vec![X, Y, Z])
    ]
}

/// A point exactly representable in f64 (dyadic), nonzero.
fn dyadic_point() -> impl Strategy<Value = [f64; 3]> {
    let c = (1i32..=64, any::<bool>())
        .prop_map(|(n, s)| if s { -n as f64 / 16.0 } else { n as f64 / 16.0 });
    [c.clone(), c.clone(), c]
}

proptest! {
    #![proptest_config(ProptestConfig { cases: 160, ..ProptestConfig::default() })]

    #[test]
    fn interpreter_matches_exact_evaluation(p in poly(8), h in horner_choice(), fp in dyadic_point()) {
        let mut g = Graph::new();
        let out = lower(&mut g, &p, &h);
        let got = g.eval_f64(out, &|name| fp[NAMES.iter().position(|n| *n == name).unwrap()]);
        let exact_q = p.eval(&|v| Q::from_float(fp[usize::from(v.0)]).unwrap());
        let exact = q_to_f64(&exact_q);
        let tol = 1e-13 * abs_scale(&p, &fp).max(f64::MIN_POSITIVE);
        prop_assert!((got - exact).abs() <= tol, "{} vs {} (tol {}) for {:?} horner {:?}", got, exact, tol, p, h);
    }

    /// Lowering is deterministic and hash-consed: lowering again adds no node.
    #[test]
    fn relowering_adds_nothing(p in poly(8), h in horner_choice()) {
        let mut g = Graph::new();
        let a = lower(&mut g, &p, &h);
        let n = g.len();
        let b = lower(&mut g, &p, &h);
        prop_assert_eq!(a, b);
        prop_assert_eq!(g.len(), n);
    }

    /// Emitted code parses and has no loops, for any polynomial and Horner choice.
    #[test]
    fn emitted_functions_parse(p in poly(8), h in horner_choice()) {
        let mut g = Graph::new();
        let out = lower(&mut g, &p, &h);
        let (lets, outs) = g.emit(&[out]);
        let tokens = quote::quote! {
            pub fn f(x: &[f64; 2], v: &V) -> f64 { #(#lets)* #(#outs)* }
        };
        let text = format_file("test", tokens).unwrap();
        let file: syn::File = syn::parse_str(&text).unwrap();
        prop_assert!(has_no_loops(&file));
    }

    #[test]
    fn float_literals_round_trip(bits in any::<u64>()) {
        let x = f64::from_bits(bits);
        prop_assume!(x.is_finite());
        let tokens = float_literal(x);
        let e: syn::Expr = syn::parse2(tokens).unwrap();
        let (neg, lit) = match e {
            syn::Expr::Unary(u) => (true, *u.expr),
            other => (false, other),
        };
        let syn::Expr::Lit(syn::ExprLit { lit: syn::Lit::Float(f), .. }) = lit else {
            panic!("not a float literal");
        };
        prop_assert_eq!(f.suffix(), "f64");
        let mut y: f64 = f.base10_parse().unwrap();
        if neg { y = -y; }
        prop_assert_eq!(y.to_bits(), bits);
    }
}

#[test]
fn shared_subexpressions_give_fewer_nodes() {
    // Two outputs A + B*x and A - B*x with A, B polynomials in y, z: every product y^a z^b and
    // both A and B*x are shared, so one graph is much smaller than two.
    let a: Poly = (0..4)
        .flat_map(|i| {
            (0..3)
                .map(move |j| Poly::monomial(q(i + 2 * j + 1, 3), &[(Y, i as i32), (Z, j as i32)]))
        })
        .sum();
    let b = a.pow(2) - Poly::int(1);
    let bx = &b * Poly::var(X);
    let (p1, p2) = (&a + &bx, &a - &bx);
    let mut both = Graph::new();
    let o1 = lower(&mut both, &p1, &[X]);
    let o2 = lower(&mut both, &p2, &[X]);
    let (mut g1, mut g2) = (Graph::new(), Graph::new());
    lower(&mut g1, &p1, &[X]);
    lower(&mut g2, &p2, &[X]);
    assert!(
        both.len() + 20 < g1.len() + g2.len(),
        "shared {} vs separate {} + {}",
        both.len(),
        g1.len(),
        g2.len()
    );
    // A and B*x are each bound once in the emitted code (both are used twice): p and -p share
    // their nodes, so -B*x is the negation of B*x, folded into a subtraction.
    let (lets, outs) = both.emit(&[o1, o2]);
    assert!(lets.len() >= 2, "{lets:?}");
    let o1s = outs[0].to_string();
    let o2s = outs[1].to_string();
    // (Which of the two has the `+` depends on the sign of B's leading term: a polynomial with a
    // negative leading term is lowered as the negation of its opposite.)
    assert!(
        (o1s.contains('+') && o2s.contains('-')) || (o1s.contains('-') && o2s.contains('+')),
        "{o1s} | {o2s}"
    );
    assert!(
        o1s.len() < 12 && o2s.len() < 12,
        "outputs should be t_a ± t_b: {o1s} | {o2s}"
    );
}

#[test]
fn identical_subtrees_are_one_node() {
    let mut g = Graph::new();
    let x = g.input("x");
    let y = g.input("y");
    let s1 = g.add(x, y);
    let n = g.len();
    let s2 = g.add(y, x);
    let s3 = g.add(x, y);
    assert_eq!((s1, s1), (s2, s3));
    assert_eq!(g.len(), n);
    // `b[3]` and `b [ 3 ]` are the same input.
    assert_eq!(g.input("b[3]"), g.input("b [ 3 ]"));
    let sq = g.mul(s1, s2);
    let (lets, outs) = g.emit(&[sq]);
    assert_eq!(lets.len(), 1);
    assert_eq!(lets[0].to_string(), "let t0 : f64 = x + y ;");
    assert_eq!(outs[0].to_string(), "t0 * t0");
    // Shared powers: x^8 + x^4 + x^2 builds x^2, x^4, x^8 once each.
    let mut g = Graph::new();
    let xs = g.input("x");
    let p = Poly::var(X).pow(8) + Poly::var(X).pow(4) + Poly::var(X).pow(2);
    let before = g.len();
    g.poly(&p, &|_| xs, &[]);
    // 3 squarings + 2 additions, plus the 0 and 1 constants of the folds.
    assert!(g.len() - before <= 7, "{} nodes", g.len() - before);
}

#[test]
fn constant_folding() {
    let mut g = Graph::new();
    let x = g.input("x");
    let zero = g.constant(0.0);
    let one = g.constant(1.0);
    assert_eq!(g.add(x, zero), x);
    assert_eq!(g.mul(x, one), x);
    assert_eq!(g.mul(zero, x), zero);
    assert_eq!(g.div(x, one), x);
    let two = g.constant(2.0);
    let three = g.constant(3.0);
    let five = g.add(two, three);
    assert_eq!(g.as_constant(five), Some(5.0));
    let nx = g.neg(x);
    assert_eq!(g.neg(nx), x);
    // x + (-y) is x - y; (-x) * y is -(x * y).
    let y = g.input("y");
    let ny = g.neg(y);
    let d = g.add(x, ny);
    assert_eq!(d, g.sub(x, y));
    let m = g.mul(nx, y);
    let xy = g.mul(x, y);
    assert_eq!(m, g.neg(xy));
    // Constant conditions pick a branch.
    let c = g.lt(two, three);
    assert_eq!(g.select(c, x, y), x);
    let sq = g.sqrt(two);
    assert_eq!(g.as_constant(sq), Some(2f64.sqrt()));
    // Exact rationals round once.
    let tenth = g.constant_q(&q(1, 10));
    assert_eq!(g.as_constant(tenth), Some(0.1));
}

#[test]
fn loops_are_detected() {
    for src in [
        "fn f() { for i in 0..3 { let _ = i; } }",
        "fn f() { let mut i = 0; while i < 3 { i += 1; } }",
        "fn f() -> u8 { loop { break 1; } }",
        "fn f() { let g = || { loop {} }; g(); }",
        "mod m { impl S { fn f(&self) { for _ in [1] {} } } }",
    ] {
        let file: syn::File = syn::parse_str(src).unwrap();
        assert!(!has_no_loops(&file), "{src}");
    }
    let ok: syn::File =
        syn::parse_str("fn f(x: f64) -> f64 { if x < 0.0 { -x } else { x } }").unwrap();
    assert!(has_no_loops(&ok));
}

#[test]
fn precedence_keeps_the_tree() {
    // a - (b - c), a / (b * c), -(a + b), (a + b) < c must keep their grouping.
    let mut g = Graph::new();
    let (a, b, c) = (g.input("a"), g.input("b"), g.input("c"));
    let bc = g.sub(b, c);
    let e1 = g.sub(a, bc);
    let bm = g.mul(b, c);
    let e2 = g.div(a, bm);
    let ab = g.add(a, b);
    let e3 = g.neg(ab);
    let e4 = g.lt(ab, c);
    let e5 = g.select(e4, e1, e2);
    let (lets, outs) = g.emit(&[e1, e2, e3, e5]);
    let s: Vec<String> = outs.iter().map(|t| t.to_string()).collect();
    assert_eq!(lets.len(), 3, "{lets:?}"); // e1, e2 and a + b are used twice
    assert_eq!(lets[0].to_string(), "let t0 : f64 = a - (b - c) ;");
    assert_eq!(lets[1].to_string(), "let t1 : f64 = a / (b * c) ;");
    assert_eq!(lets[2].to_string(), "let t2 : f64 = a + b ;");
    assert_eq!(s[2], "- t2");
    assert_eq!(s[3], "if t2 < c { t0 } else { t1 }");
    let input = |n: &str| match n {
        "a" => 1.5,
        "b" => 0.25,
        _ => 2.0,
    };
    assert_eq!(g.eval_f64(e1, &input), 1.5 - (0.25 - 2.0));
    // a + b = 1.75 < c = 2: the then-branch.
    assert_eq!(g.eval_f64(e5, &input), 1.5 - (0.25 - 2.0));
    assert_eq!(
        g.eval_f64(e5, &|n| if n == "c" { 1.0 } else { input(n) }),
        1.5 / (0.25 * 1.0)
    );
}

#[test]
fn bad_input_expression_is_an_error() {
    let mut g = Graph::new();
    assert!(g.try_input("b[").is_err());
    assert!(g.try_input("a + b").is_ok());
}

#[test]
fn deep_single_use_chains_are_split() {
    // A left-nested sum of 300 distinct products: every node is used once, but the nesting is
    // cut into `let`s every MAX_INLINE_DEPTH levels so no expression gets deep.
    let mut g = Graph::new();
    let x = g.input("x");
    let mut acc = g.constant(0.0);
    for i in 1..=300 {
        let c = g.constant(i as f64);
        let t = g.mul(c, x);
        acc = g.add(acc, t);
    }
    let (lets, outs) = g.emit(&[acc]);
    let expected_min = 300 / (codegen::MAX_INLINE_DEPTH as usize + 1);
    assert!(lets.len() >= expected_min, "{} lets", lets.len());
    let body = quote::quote! { fn f(x: f64) -> f64 { #(#lets)* #(#outs)* } };
    let text = format_file("", body).unwrap();
    assert!(text.contains("let t0: f64 ="));
    // Same value as the straightforward sum.
    let want: f64 = (1..=300).fold(0.0, |a, i| a + i as f64 * 0.5);
    assert_eq!(g.eval_f64(acc, &|_| 0.5), want);
}
