//! Emission of one degree pair's kernel: the prepared thrust coefficients, their evaluation
//! at one `s = 1/t_f`, the flat outputs' coefficients, and the extrema.

use codegen::{NodeId, Poly, Var};
use proc_macro2::TokenStream;
use quote::{format_ident, quote};

use crate::emit::{array_literal, inputs, lower, sparse_horner};
use crate::lit;
use crate::model::{collect_tau_s, powers_in_range, thrusts, Pair, Syms};

/// The symbolic thrust coefficients `c[i][j][p]` of `pair`.
pub fn thrust_coefficients(sy: &Syms, pair: Pair) -> Vec<Vec<[Poly; 5]>> {
    let nt = pair.nt();
    thrusts(sy, pair)
        .iter()
        .map(|t| {
            assert!(powers_in_range(sy, t, nt), "thrust powers out of range");
            collect_tau_s(sy, t, nt)
        })
        .collect()
}

/// `pub fn thrust_coeffs(start, goal, w) -> [[[f64; 5]; NT]; 4]`.
fn emit_thrust_coeffs(sy: &Syms, pair: Pair, c: &[Vec<[Poly; 5]>]) -> TokenStream {
    let nt = proc_macro2::Literal::usize_unsuffixed(pair.nt());
    let mut g = crate::emit::graph();
    let mut vars: Vec<Var> = sy.w.to_vec();
    for a in 0..4 {
        vars.extend(sy.start[a].iter().copied());
        vars.extend(sy.goal[a].iter().copied());
    }
    let map = inputs(&mut g, sy, vars);
    // Horner in the weights first: every coefficient is a weight times a linear form.
    let horner: Vec<Var> = sy.w.to_vec();
    let mut outs = Vec::new();
    for (i, ci) in c.iter().enumerate() {
        for (j, cj) in ci.iter().enumerate() {
            for (p, cp) in cj.iter().enumerate() {
                outs.push(((j, p, i), lower(&mut g, cp, &map, &horner)));
            }
        }
    }
    // Assigned by the power of `tau` and `s`, the four rotors together: they share the terms of
    // a coefficient, which then live only while it is assigned.
    outs.sort_by_key(|&(k, _)| k);
    let assign: Vec<(TokenStream, NodeId)> = outs
        .iter()
        .map(|&((j, p, i), id)| {
            let (i, j, p) = (lit(i), lit(j), lit(p));
            (quote!(c[#i][#j][#p]), id)
        })
        .collect();
    let stmts = g.emit_assignments(&assign);
    let doc = format!(
        " The prepared thrust coefficients of degrees {}: `c[i][j][p]` multiplies `tau^j s^p`\n in rotor `i`'s normalised thrust (23) under the hover inputs (28), `s = 1/t_f`.\n `w = [1/u1max, 1/u2max, 1/u3max, 1/u4max, g, 1/g]` (7).",
        pair.name()
    );
    quote! {
        #[doc = #doc]
        pub fn thrust_coeffs(start: &FlatState, goal: &FlatState, w: &[f64; 6]) -> [[[f64; 5]; #nt]; 4] {
            let mut c = [[[0.0f64; 5]; #nt]; 4];
            #(#stmts)*
            c
        }
    }
}

/// `pub fn thrust_at_rotor(c, i, s) -> [f64; NT]` (rotor `i`) and `pub fn thrust_at(c, s) ->
/// [[f64; NT]; 4]` (the four through it): Horner in `s`, structural zeros left out.
fn emit_thrust_at(pair: Pair, c: &[Vec<[Poly; 5]>]) -> TokenStream {
    let nt = proc_macro2::Literal::usize_unsuffixed(pair.nt());
    let bodies: Vec<TokenStream> = c
        .iter()
        .map(|ci| {
            let mut g = crate::emit::graph();
            let s_node = g.input("s");
            let outs: Vec<NodeId> = ci
                .iter()
                .enumerate()
                .map(|(j, cj)| {
                    let acc = sparse_horner(&mut g, cj, s_node, |p| format!("c[{j}][{p}]"));
                    acc.unwrap_or_else(|| g.constant(0.0))
                })
                .collect();
            let (stmts, exprs) = g.emit(&outs);
            let body = array_literal(&exprs, &[pair.nt()]);
            quote! { #(#stmts)* #body }
        })
        .collect();
    // One body when the rotors' structural zeros agree, else one arm per rotor.
    let same = bodies
        .iter()
        .all(|b| b.to_string() == bodies[0].to_string());
    let (body, i_arg, which) = if same {
        let b = &bodies[0];
        let which = " The rotors' structural zeros agree: one body for all (`_i` unused).";
        (quote! { #b }, quote! { _i: usize }, which)
    } else {
        let arms = bodies.iter().enumerate().map(|(i, b)| {
            let i = lit(i);
            quote! { #i => { #b } }
        });
        let which = " One arm per rotor (their structural zeros differ).";
        (
            quote! { match i & 3 { #(#arms)* _ => [0.0; #nt] } },
            quote! { i: usize },
            which,
        )
    };
    quote! {
        /// Rotor `i`'s thrust coefficients in `tau` at `s = 1/t_f` (`c`: its prepared
        /// coefficients): Horner in `s` (the powers that vanish identically are left out).
        #[doc = #which]
        #[inline]
        pub fn thrust_at_rotor(c: &[[f64; 5]; #nt], #i_arg, s: f64) -> [f64; #nt] {
            #body
        }
        /// The four rotors' thrust coefficients in `tau` at `s` ([`thrust_at_rotor`] of each).
        #[inline]
        pub fn thrust_at(c: &[[[f64; 5]; #nt]; 4], s: f64) -> [[f64; #nt]; 4] {
            [
                thrust_at_rotor(&c[0], 0, s),
                thrust_at_rotor(&c[1], 1, s),
                thrust_at_rotor(&c[2], 2, s),
                thrust_at_rotor(&c[3], 3, s),
            ]
        }
    }
}

/// `pub fn flat_coeffs(start, goal, tf) -> [[f64; 10]; 4]`: the reference polynomials'
/// coefficients in `tau` for z, x, y, yaw, Horner in `t_f`.
fn emit_flat_coeffs(sy: &Syms, pair: Pair) -> TokenStream {
    let mut g = crate::emit::graph();
    let mut vars: Vec<Var> = vec![sy.tf];
    for a in 0..4 {
        vars.extend(sy.start[a].iter().copied());
        vars.extend(sy.goal[a].iter().copied());
    }
    let map = inputs(&mut g, sy, vars);
    let mut outs = Vec::new();
    for a in 0..4 {
        // Replace s^-j by tf^j: F(tau) as a polynomial in (tau, tf).
        let f = sy.reference(pair, a);
        let f = f
            .subst(sy.s, &Poly::monomial(codegen::q(1, 1), &[(sy.tf, -1)]))
            .expect("s appears with nonpositive powers only");
        let by_tau = f.coeffs_in(sy.tau);
        for m in 0..10 {
            let cm = by_tau.get(&m).cloned().unwrap_or_else(Poly::zero);
            outs.push(lower(&mut g, &cm, &map, &[sy.tf]));
        }
    }
    let (stmts, exprs) = g.emit(&outs);
    let body = array_literal(&exprs, &[4, 10]);
    let doc = format!(
        " Coefficients in `tau` (lowest first) of the reference polynomials (17)/(18) of z, x, y,\n yaw for degrees {} and duration `tf`: the Hermite basis times the boundary values\n scaled by `tf^j`.",
        pair.name()
    );
    quote! {
        #[doc = #doc]
        pub fn flat_coeffs(start: &FlatState, goal: &FlatState, tf: f64) -> [[f64; 10]; 4] {
            #(#stmts)*
            #body
        }
    }
}

/// The whole module of one degree pair.
pub fn emit_pair(sy: &Syms, pair: Pair) -> TokenStream {
    let c = thrust_coefficients(sy, pair);
    let nt = proc_macro2::Literal::usize_unsuffixed(pair.nt());
    let m = format_ident!("{}", pair.module());
    let coeffs = emit_thrust_coeffs(sy, pair, &c);
    let at = emit_thrust_at(pair, &c);
    let flat = emit_flat_coeffs(sy, pair);
    let ext = match pair {
        Pair::D59 => quote! { crate::poly::extrema::extrema_quintic(p) },
        Pair::D37 => quote! { crate::poly::extrema::extrema_cubic(p) },
    };
    let doc = format!(
        " Constraint kernel of degrees {} (z, yaw / x, y).",
        pair.name()
    );
    let ext_doc = match pair {
        Pair::D59 => " Extrema over tau in [0, 1] of a thrust quintic: its derivative's quartic roots in closed form.",
        Pair::D37 => " Extrema over tau in [0, 1] of a thrust cubic: its derivative's quadratic roots in closed form.",
    };
    quote! {
        #[doc = #doc]
        pub mod #m {
            use crate::FlatState;
            /// Number of coefficients in `tau` of a thrust polynomial.
            pub const NT: usize = #nt;
            #coeffs
            #at
            #flat
            #[doc = #ext_doc]
            pub fn extrema(p: &[f64; #nt]) -> crate::poly::extrema::Extremum {
                #ext
            }
        }
    }
}
