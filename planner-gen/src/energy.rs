//! The energy index (33)-(38) under the hover inputs (28), as a Laurent polynomial in `t_f`.
//!
//! With `Q = I_4`, (35) gives `sum_i T_i^2 = 4 u1^2 + u2^2 + u3^2 + u4^2` (normalised inputs
//! `u_k / u_kmax`). On normalised time `tau = t / t_f`, `dt = t_f dtau`, so the primitive (38)
//! is `E(t) = t_f Ebar(tau)` with `Ebar(tau) = int (4 u1^2 + ...) dtau`, and (37) becomes
//! `J(t_f) = t_f (Ebar(1) - Ebar(0))`. Every input is a polynomial in `tau` and in
//! `s = 1/t_f` with `s`-powers `0..=4`, so `J = sum_{p=0}^{8} e_p s^(p-1)`: a Laurent
//! polynomial in `t_f` from `t_f^1` (the hover part `4 (g/u1max)^2 t_f`) down to `t_f^-7`.
//! The coefficients `e_p` are emitted as straight-line code in the boundary values and the
//! vehicle weights; `J(t_f)` is then nine multiply-adds.

use codegen::{q, Graph, Poly, Q};
use proc_macro2::TokenStream;
use quote::{format_ident, quote};

use crate::emit::{inputs, lower};
use crate::model::{weighted_inputs, Pair, Syms};

/// Number of Laurent coefficients of `J`: `e_p` multiplies `s^(p-1) = t_f^(1-p)`, `p = 0..=8`.
pub const NE: usize = 9;

/// `sum_i T_i^2` by (35): `4 u1^2 + u2^2 + u3^2 + u4^2` in the normalised inputs.
/// `weighted_inputs` holds `[u1, u2/2, u3/2, u4/2]`, so this is `4` times their squares.
pub fn sum_of_squares(sy: &Syms, pair: Pair) -> Poly {
    let u = weighted_inputs(sy, pair);
    let mut acc = Poly::zero();
    for uk in &u {
        acc += &(uk * uk) * &Poly::constant(q(4, 1));
    }
    acc
}

/// The primitive `Ebar(tau)` of (38) in normalised time (zero constant of integration).
pub fn primitive(sy: &Syms, pair: Pair) -> Poly {
    sum_of_squares(sy, pair)
        .integrate(sy.tau)
        .expect("tau appears with nonnegative powers only")
}

/// `J = t_f (Ebar(1) - Ebar(0))` of (37), a Laurent polynomial in `s` (no `tau`).
pub fn energy(sy: &Syms, pair: Pair) -> Poly {
    let e = primitive(sy, pair);
    let one = Poly::constant(Q::from_integer(1.into()));
    let zero = Poly::zero();
    let diff = &e.subst(sy.tau, &one).expect("polynomial in tau")
        - &e.subst(sy.tau, &zero).expect("polynomial in tau");
    &diff * &Poly::monomial(q(1, 1), &[(sy.s, -1)])
}

/// `e[p]`: the coefficient of `s^(p-1)` in `J`.
pub fn energy_coefficients(sy: &Syms, pair: Pair) -> Vec<Poly> {
    let j = energy(sy, pair);
    let by_s = j.coeffs_in(sy.s);
    assert!(
        by_s.keys().all(|&e| (-1..=7).contains(&e)),
        "J has s-powers outside -1..=7"
    );
    (0..NE)
        .map(|p| {
            by_s.get(&(p as i32 - 1))
                .cloned()
                .unwrap_or_else(Poly::zero)
        })
        .collect()
}

/// The module `energy_<pair>`: `energy_coeffs` and `energy_at`.
pub fn emit_pair(sy: &Syms, pair: Pair) -> TokenStream {
    let e = energy_coefficients(sy, pair);
    let mut g = Graph::new();
    let mut vars = sy.w.to_vec();
    for a in 0..4 {
        vars.extend(sy.start[a].iter().copied());
        vars.extend(sy.goal[a].iter().copied());
    }
    let map = inputs(&mut g, sy, vars);
    let horner = sy.w.to_vec();
    let outs: Vec<_> = e
        .iter()
        .map(|ep| lower(&mut g, ep, &map, &horner))
        .collect();
    let (stmts, exprs) = g.emit(&outs);
    let m = format_ident!("{}", pair.module());
    let doc = format!(
        " The energy index J of (34)/(37) under (28) for degrees {}: `J(t_f) = sum_p e[p] t_f^(1 - p)`.",
        pair.name()
    );
    quote! {
        #[doc = #doc]
        pub mod #m {
            use crate::FlatState;
            /// The Laurent coefficients `e[p]` of `J` (`e[p]` multiplies `t_f^(1-p)`), from the
            /// boundary values and `w = [1/u1max, 1/u2max, 1/u3max, 1/u4max, g, 1/g]`.
            pub fn energy_coeffs(start: &FlatState, goal: &FlatState, w: &[f64; 6]) -> [f64; 9] {
                #(#stmts)*
                [#(#exprs),*]
            }
            /// `J(t_f) = E(t_f) - E(t_0)` (37): `t_f e[0] + e[1] + s (e[2] + s (... + s e[8]))`,
            /// `s = 1/t_f`.
            pub fn energy_at(e: &[f64; 9], tf: f64) -> f64 {
                let s = 1.0 / tf;
                tf * e[0]
                    + (e[1]
                        + s * (e[2]
                            + s * (e[3]
                                + s * (e[4]
                                    + s * (e[5] + s * (e[6] + s * (e[7] + s * e[8])))))))
            }
        }
    }
}

/// Both pairs, in a module `energy`.
pub fn emit(sy: &Syms) -> TokenStream {
    let pairs: Vec<TokenStream> = Pair::ALL.iter().map(|&p| emit_pair(sy, p)).collect();
    quote! {
        /// The energy index (33)-(38): `J(t_f)` as a Laurent polynomial in `t_f`.
        pub mod energy {
            #(#pairs)*
        }
    }
}
