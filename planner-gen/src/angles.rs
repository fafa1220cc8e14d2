//! The nominal pitch and roll (30) under the hover model, and their extrema (31).
//!
//! `theta* = F2''/g`, `phi* = -F3''/g`. On `tau = t/t_f`, `F'' = s^2 F_tautau` and the
//! reference polynomial's coefficients carry `t_f^j = s^-j` (`j <= k_xy`), so `theta*` has
//! `s`-powers `2 - k_xy ..= 2`. The generated coefficients are those of `s^2 theta*` (and
//! `s^2 phi*`), with `s`-powers `0..=4`: the bound `theta* <= theta_bar` is the polynomial
//! inequality `s^2 theta* - theta_bar s^2 <= 0`, quartic in `s` at fixed `tau`, the same form
//! as the thrust bounds, so the certified sweep's witness steps apply unchanged.
//!
//! In `tau`, `theta*` has degree `2 k_xy - 1`: 5 under 3/7 (extrema from the closed-form
//! quartic roots of its derivative) and 7 under 5/9 (extrema from the degree-6 derivative,
//! isolated through the derivative ladder of the runtime, `planner::poly::ladder`).

use codegen::{q, Graph, Poly};
use proc_macro2::TokenStream;
use quote::{format_ident, quote};

use crate::emit::{array_literal, inputs, lower, sparse_horner};
use crate::hermite::time_derivative;
use crate::model::{Pair, Syms};

/// Number of coefficients in `tau` of `theta*` for `pair`: `2 k_xy`.
pub fn na(pair: Pair) -> usize {
    2 * pair.k_xy()
}

/// `[s^2 theta*, s^2 phi*]` as polynomials in `(tau, s)`.
pub fn scaled_angles(sy: &Syms, pair: Pair) -> [Poly; 2] {
    let s2 = Poly::monomial(q(1, 1), &[(sy.s, 2)]);
    let inv_g = Poly::var(sy.w[5]);
    let f2 = time_derivative(&sy.reference(pair, 1), 2, sy.tau, sy.s);
    let f3 = time_derivative(&sy.reference(pair, 2), 2, sy.tau, sy.s);
    let theta = &(&f2 * &inv_g) * &s2;
    let phi = &(&(&f3 * &inv_g) * &s2) * &Poly::constant(q(-1, 1));
    [theta, phi]
}

/// `a[k][j][p]`: the coefficient of `tau^j s^p` in `s^2 theta*` (k = 0) or `s^2 phi*` (k = 1).
pub fn angle_coefficients(sy: &Syms, pair: Pair) -> Vec<Vec<[Poly; 5]>> {
    let n = na(pair);
    scaled_angles(sy, pair)
        .iter()
        .map(|a| {
            assert!(
                a.degree_in(sy.s).is_none_or(|(lo, hi)| lo >= 0 && hi <= 4),
                "s-powers of s^2 theta* outside 0..=4"
            );
            assert!(
                a.degree_in(sy.tau)
                    .is_none_or(|(lo, hi)| lo >= 0 && (hi as usize) < n),
                "tau-degree of theta* too high"
            );
            crate::model::collect_tau_s(sy, a, n)
        })
        .collect()
}

fn emit_coeffs(sy: &Syms, pair: Pair, a: &[Vec<[Poly; 5]>]) -> TokenStream {
    let n = proc_macro2::Literal::usize_unsuffixed(na(pair));
    let mut g = Graph::new();
    let mut vars = vec![sy.w[5]];
    for ax in [1, 2] {
        vars.extend(sy.start[ax].iter().copied());
        vars.extend(sy.goal[ax].iter().copied());
    }
    let map = inputs(&mut g, sy, vars);
    let mut outs = Vec::new();
    for ak in a {
        for aj in ak {
            for ap in aj {
                outs.push(lower(&mut g, ap, &map, &[sy.w[5]]));
            }
        }
    }
    let (stmts, exprs) = g.emit(&outs);
    let body = array_literal(&exprs, &[2, na(pair), 5]);
    quote! {
        /// `a[k][j][p]` multiplies `tau^j s^p` in `s^2 theta*` (k = 0) and `s^2 phi*` (k = 1),
        /// (30) under the hover model; `w[5] = 1/g`.
        pub fn angle_coeffs(start: &FlatState, goal: &FlatState, w: &[f64; 6]) -> [[[f64; 5]; #n]; 2] {
            #(#stmts)*
            #body
        }
    }
}

fn emit_at(pair: Pair, a: &[Vec<[Poly; 5]>]) -> TokenStream {
    let n = proc_macro2::Literal::usize_unsuffixed(na(pair));
    let mut g = Graph::new();
    let s = g.input("s");
    let is2 = g.input("is2");
    let mut outs = Vec::new();
    for (k, ak) in a.iter().enumerate() {
        for (j, aj) in ak.iter().enumerate() {
            let acc = sparse_horner(&mut g, aj, s, |p| format!("a[{k}][{j}][{p}]"));
            let v = match acc {
                Some(x) => g.mul(x, is2),
                None => g.constant(0.0),
            };
            outs.push(v);
        }
    }
    let (stmts, exprs) = g.emit(&outs);
    let body = array_literal(&exprs, &[2, na(pair)]);
    quote! {
        /// `theta*` and `phi*` as polynomials in `tau` at `s = 1/t_f` (rad): Horner in `s`,
        /// divided by `s^2`.
        pub fn angle_at(a: &[[[f64; 5]; #n]; 2], s: f64) -> [[f64; #n]; 2] {
            let is2 = 1.0 / (s * s);
            #(#stmts)*
            #body
        }
    }
}

/// The module `angles_<pair>` inside `angles`.
pub fn emit_pair(sy: &Syms, pair: Pair) -> TokenStream {
    let a = angle_coefficients(sy, pair);
    let n = proc_macro2::Literal::usize_unsuffixed(na(pair));
    let m = format_ident!("{}", pair.module());
    let coeffs = emit_coeffs(sy, pair, &a);
    let at = emit_at(pair, &a);
    let (ext, ext_doc) = match pair {
        Pair::D59 => (
            quote! { crate::poly::ladder::extrema_septic(p) },
            " Extrema over tau in [0, 1] of an angle septic (31): the roots of its degree-6 derivative by the derivative ladder.",
        ),
        Pair::D37 => (
            quote! { crate::poly::extrema::extrema_quintic(p) },
            " Extrema over tau in [0, 1] of an angle quintic (31): the closed-form quartic roots of its derivative.",
        ),
    };
    let doc = format!(" Pitch and roll (30) for degrees {}.", pair.name());
    quote! {
        #[doc = #doc]
        pub mod #m {
            use crate::FlatState;
            /// Number of coefficients in `tau` of `theta*`.
            pub const NA: usize = #n;
            #coeffs
            #at
            #[doc = #ext_doc]
            pub fn angle_extrema(p: &[f64; #n]) -> crate::poly::extrema::Extremum {
                #ext
            }
        }
    }
}

/// Both pairs, in a module `angles`.
pub fn emit(sy: &Syms) -> TokenStream {
    let pairs: Vec<TokenStream> = Pair::ALL.iter().map(|&p| emit_pair(sy, p)).collect();
    quote! {
        /// Nominal pitch and roll (30) under the hover model, and their extrema (31).
        pub mod angles {
            #(#pairs)*
        }
    }
}
