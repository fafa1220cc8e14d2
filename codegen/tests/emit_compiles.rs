//! Emitted code is real Rust: functions generated from random polynomials (fixed seed) are
//! written to a file, compiled with `rustc` (env `RUSTC`, else `rustc` on the path) and run; the
//! printed results must equal the graph interpreter to the bit and the exact rational value to
//! 1e-12 relative (relative to the sum of the terms' magnitudes, the scale of any rounding
//! error). Float literals must come back with the same bits.

mod common;

use codegen::{float_literal, format_file, has_no_loops, q, q_to_f64, Graph, NodeId, Poly, Var, Q};
use common::Rng;
use proc_macro2::TokenStream;
use quote::{format_ident, quote};
use std::process::Command;

const TAU: Var = Var(0);
const B: [Var; 3] = [Var(1), Var(2), Var(3)];
const TF: Var = Var(4);
const NPOLY: usize = 10;

/// A random polynomial in tau (degree <= 7), b0..b2 (degree <= 2) and tf (-3..=1).
fn random_poly(rng: &mut Rng) -> Poly {
    let n = rng.range(1, 14);
    (0..n)
        .map(|_| {
            let c = q(rng.range(-50, 50), rng.range(1, 13));
            let mut powers = vec![(TAU, rng.range(0, 7) as i32), (TF, rng.range(-3, 1) as i32)];
            for b in B {
                powers.push((b, rng.range(0, 2) as i32));
            }
            Poly::monomial(c, &powers)
        })
        .sum()
}

fn inputs(g: &mut Graph) -> impl Fn(Var) -> NodeId {
    let tau = g.input("tau");
    let b: Vec<NodeId> = (0..3).map(|i| g.input(&format!("b[{i}]"))).collect();
    let tf = g.input("tf");
    move |v: Var| match v.0 {
        0 => tau,
        1..=3 => b[usize::from(v.0) - 1],
        _ => tf,
    }
}

/// The input value for an input expression, from a point (tau, b0, b1, b2, tf).
fn lookup(pt: &[f64; 5]) -> impl Fn(&str) -> f64 + '_ {
    move |name: &str| match name {
        "tau" => pt[0],
        "b[0]" => pt[1],
        "b[1]" => pt[2],
        "b[2]" => pt[3],
        "tf" => pt[4],
        other => panic!("unknown input {other}"),
    }
}

struct Generated {
    name: String,
    graph: Graph,
    outputs: Vec<NodeId>,
    /// Emitted by `emit_assignments` (outputs assigned in reverse order), not `emit`.
    assigned: bool,
}

fn function(gen: &Generated) -> TokenStream {
    let name = format_ident!("{}", gen.name);
    let n = proc_macro2::Literal::usize_unsuffixed(gen.outputs.len());
    if gen.assigned {
        let assign: Vec<(TokenStream, NodeId)> = gen
            .outputs
            .iter()
            .enumerate()
            .rev()
            .map(|(k, &id)| {
                let k = proc_macro2::Literal::usize_unsuffixed(k);
                (quote!(out[#k]), id)
            })
            .collect();
        let stmts = gen.graph.emit_assignments(&assign);
        return quote! {
            pub fn #name(tau: f64, b: &[f64; 3], tf: f64) -> [f64; #n] {
                let mut out = [0.0f64; #n];
                #(#stmts)*
                out
            }
        };
    }
    let (lets, outs) = gen.graph.emit(&gen.outputs);
    quote! {
        pub fn #name(tau: f64, b: &[f64; 3], tf: f64) -> [f64; #n] {
            #(#lets)*
            [#(#outs),*]
        }
    }
}

fn tricky_constants() -> Vec<f64> {
    let mut v = vec![
        0.1,
        -0.1,
        1.0 / 3.0,
        2.0 / 3.0,
        -2.5e-300,
        5e-324,
        f64::MIN_POSITIVE,
        f64::MAX,
        -f64::MAX,
        1e22,
        1e23,
        123456789.12345679,
        9.8,
        -0.0,
        0.0,
        1.0,
        f64::EPSILON,
    ];
    for (n, d) in [
        (1, 7),
        (-22, 7),
        (355, 113),
        (1, 1 << 40),
        (i64::MAX, 3),
        (7, i64::MAX),
    ] {
        v.push(q_to_f64(&q(n, d)));
    }
    v
}

#[test]
fn emitted_code_compiles_and_matches_exact() {
    let mut rng = Rng(0x00c0_de6e_2012);
    let polys: Vec<Poly> = (0..NPOLY).map(|_| random_poly(&mut rng)).collect();

    // Three lowering strategies for the same polynomials, each one function with shared nodes.
    let mut gens = Vec::new();
    for (name, horner, calls, assigned) in [
        ("horner_tau", vec![TAU], false, false),
        ("horner_tau_tf", vec![TAU, TF], false, false),
        ("expanded", vec![], false, false),
        // Products summed once as calls of `ops` (defined below, out of line): the same bits.
        ("horner_tau_tf_calls", vec![TAU, TF], true, false),
        ("expanded_calls", vec![], true, false),
        // Outputs assigned one by one, bindings where first needed: the same bits.
        ("expanded_assigned", vec![], true, true),
    ] {
        let mut graph = Graph::new();
        if calls {
            graph.call_products_through("ops");
        }
        let inp = inputs(&mut graph);
        let outputs = polys.iter().map(|p| graph.poly(p, &inp, &horner)).collect();
        gens.push(Generated {
            name: name.into(),
            graph,
            outputs,
            assigned,
        });
    }
    // The non-polynomial operations: selects, comparisons, sqrt, cbrt, abs, min, max, division.
    {
        let mut g = Graph::new();
        let inp = inputs(&mut g);
        let p0 = g.poly(&polys[0], &inp, &[TAU]);
        let p1 = g.poly(&polys[1], &inp, &[TAU]);
        let a = g.abs(p0);
        let r = g.sqrt(a);
        let c = g.cbrt(p1);
        let lt = g.lt(p0, p1);
        let s = g.select(lt, r, c);
        let mn = g.min(p0, p1);
        let mx = g.max(p0, p1);
        let one = g.constant(1.0);
        let sq = g.mul(p0, p0);
        let den = g.add(one, sq);
        let d = g.div(mx, den);
        let diff = g.sub(mn, d);
        let neg = g.neg(diff);
        let pf = codegen::PowFrac::new(
            polys[2].clone(),
            polys[3].clone() * polys[3].clone() + Poly::one(),
            2,
        );
        let f = g.powfrac(&pf, &inp, &[TAU]);
        let zero = g.constant(0.0);
        let flag = g.select(lt, one, zero);
        gens.push(Generated {
            name: "special".into(),
            graph: g,
            outputs: vec![s, neg, c, f, flag],
            assigned: false,
        });
    }

    let functions: Vec<TokenStream> = gens.iter().map(function).collect();
    let consts = tricky_constants();
    let const_lits: Vec<TokenStream> = consts.iter().map(|&c| float_literal(c)).collect();
    let nconst = proc_macro2::Literal::usize_unsuffixed(consts.len());
    let generated = quote! {
        #(#functions)*
        pub fn constants() -> [f64; #nconst] { [#(#const_lits),*] }
    };
    let text =
        format_file("generated by codegen/tests/emit_compiles.rs", generated).expect("parses");
    assert!(text.starts_with("// generated by codegen/tests/emit_compiles.rs\n"));
    let file: syn::File = syn::parse_str(&text).unwrap();
    assert!(has_no_loops(&file), "generated code has a loop");
    for f in [
        "prod_plus",
        "plus_prod",
        "prod_minus",
        "take_from_prod",
        "minus_prod",
    ] {
        assert!(text.contains(&format!("ops::{f}(")), "no call of {f}");
    }

    // Evaluation points (tau, b0, b1, b2, tf).
    let points: Vec<[f64; 5]> = (0..8)
        .map(|_| {
            [
                rng.uniform(0.0, 1.0),
                rng.uniform(-2.0, 2.0),
                rng.uniform(-2.0, 2.0),
                rng.uniform(-2.0, 2.0),
                rng.uniform(0.5, 8.0),
            ]
        })
        .collect();
    let point_lits: Vec<TokenStream> = points
        .iter()
        .map(|p| {
            let l = p.iter().map(|&x| float_literal(x));
            quote!([#(#l),*])
        })
        .collect();
    let calls: Vec<TokenStream> = gens
        .iter()
        .map(|g| {
            let name = format_ident!("{}", g.name);
            quote! {
                for v in #name(p[0], &[p[1], p[2], p[3]], p[4]) { println!("{:016x}", v.to_bits()); }
            }
        })
        .collect();
    let npoints = proc_macro2::Literal::usize_unsuffixed(points.len());
    let main = quote! {
        mod ops {
            #[inline(never)]
            pub fn prod_plus(a: f64, b: f64, c: f64) -> f64 { a * b + c }
            #[inline(never)]
            pub fn plus_prod(c: f64, a: f64, b: f64) -> f64 { a * b + c }
            #[inline(never)]
            pub fn prod_minus(a: f64, b: f64, c: f64) -> f64 { a * b - c }
            #[inline(never)]
            pub fn take_from_prod(c: f64, a: f64, b: f64) -> f64 { a * b - c }
            #[inline(never)]
            pub fn minus_prod(c: f64, a: f64, b: f64) -> f64 { c - a * b }
        }
        mod libm {
            pub fn sqrt(x: f64) -> f64 { x.sqrt() }
            pub fn cbrt(x: f64) -> f64 { x.cbrt() }
            pub fn fabs(x: f64) -> f64 { x.abs() }
        }
        const POINTS: [[f64; 5]; #npoints] = [#(#point_lits),*];
        fn main() {
            for v in constants() { println!("{:016x}", v.to_bits()); }
            for p in POINTS { #(#calls)* }
        }
    };
    let program = format!(
        "#![allow(unused, clippy::all)]\n{text}\n{}",
        prettyplease::unparse(&syn::parse2(main).unwrap())
    );

    let dir = std::path::PathBuf::from(env!("CARGO_TARGET_TMPDIR")).join("emit_compiles");
    std::fs::create_dir_all(&dir).unwrap();
    let src = dir.join("generated.rs");
    let bin = dir.join("generated-bin");
    std::fs::write(&src, &program).unwrap();
    let rustc = std::env::var("RUSTC").unwrap_or_else(|_| "rustc".into());
    let out = Command::new(&rustc)
        .args(["--edition", "2021", "-C", "opt-level=1", "-o"])
        .arg(&bin)
        .arg(&src)
        .output()
        .expect("run rustc");
    assert!(
        out.status.success(),
        "rustc failed:\n{}",
        String::from_utf8_lossy(&out.stderr)
    );
    let run = Command::new(&bin).output().expect("run generated program");
    assert!(run.status.success());
    let stdout = String::from_utf8(run.stdout).unwrap();
    let mut values = stdout
        .lines()
        .map(|l| f64::from_bits(u64::from_str_radix(l, 16).unwrap()));

    // Constants come back with the same bits.
    for c in &consts {
        let got = values.next().unwrap();
        assert_eq!(
            got.to_bits(),
            c.to_bits(),
            "literal {c:?} came back as {got:?}"
        );
    }
    let mut checked = 0;
    for pt in &points {
        let exact_at = |v: Var| Q::from_float(pt[usize::from(v.0)]).unwrap();
        for gen in &gens {
            let interp = gen.graph.eval_many_f64(&gen.outputs, &lookup(pt));
            for (k, want) in interp.iter().enumerate() {
                let got = values.next().expect("one line per output");
                assert_eq!(
                    got.to_bits(),
                    want.to_bits(),
                    "{} output {k}: compiled {got} vs interpreter {want}",
                    gen.name
                );
                if gen.name != "special" {
                    let p = &polys[k];
                    let exact = q_to_f64(&p.eval(&exact_at));
                    let scale: f64 = p
                        .terms()
                        .map(|(m, c)| {
                            m.iter().fold(q_to_f64(c).abs(), |a, &(v, e)| {
                                a * pt[usize::from(v.0)].abs().powi(e)
                            })
                        })
                        .sum();
                    let tol = 1e-12 * exact.abs().max(scale);
                    assert!(
                        (got - exact).abs() <= tol,
                        "{} poly {k}: {got} vs exact {exact}",
                        gen.name
                    );
                    checked += 1;
                }
            }
        }
        // The special function against exact values where they are exact-checkable.
        let f = codegen::PowFrac::new(
            polys[2].clone(),
            polys[3].clone() * polys[3].clone() + Poly::one(),
            2,
        );
        let exact = q_to_f64(&f.eval(&exact_at).unwrap());
        let special = gens.iter().find(|g| g.name == "special").unwrap();
        let got = special.graph.eval_f64(special.outputs[3], &lookup(pt));
        assert!(
            (got - exact).abs() <= 1e-12 * exact.abs().max(1.0),
            "powfrac {got} vs {exact}"
        );
    }
    assert!(values.next().is_none(), "extra output lines");
    assert_eq!(checked, points.len() * 6 * NPOLY);
}
