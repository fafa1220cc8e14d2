//! Helpers shared by the emitters: graph inputs for the symbols, lowering of exact
//! polynomials, nested array literals, and Horner in `s` over the nonzero powers.

use std::collections::HashMap;

use codegen::{Graph, NodeId, Poly, Var};
use proc_macro2::TokenStream;
use quote::quote;

use crate::model::Syms;

/// A graph whose products summed once are emitted as calls of the runtime's
/// `crate::poly::ops` (the operators' values bit for bit; less flash where f64 is software).
pub fn graph() -> Graph {
    let mut g = Graph::new();
    g.call_products_through("crate::poly::ops");
    g
}

/// Input nodes for every symbol of `sy` (by its Rust expression).
pub fn inputs(
    g: &mut Graph,
    sy: &Syms,
    vars: impl IntoIterator<Item = Var>,
) -> HashMap<Var, NodeId> {
    vars.into_iter()
        .map(|v| (v, g.input(&sy.rust_expr(v))))
        .collect()
}

pub fn lower(g: &mut Graph, p: &Poly, map: &HashMap<Var, NodeId>, horner: &[Var]) -> NodeId {
    let f = |v: Var| map[&v];
    g.poly(p, &f, horner)
}

/// Nested array literal of `dims` from a flat list of expressions.
pub fn array_literal(exprs: &[TokenStream], dims: &[usize]) -> TokenStream {
    if dims.len() == 1 {
        return quote! { [#(#exprs),*] };
    }
    let inner: usize = dims[1..].iter().product();
    let parts: Vec<TokenStream> = exprs
        .chunks(inner)
        .map(|c| array_literal(c, &dims[1..]))
        .collect();
    quote! { [#(#parts),*] }
}

/// `sum_p c_p s^p` in Horner form over the powers whose coefficient `coeffs[p]` is not
/// identically zero (the others are left out); `name(p)` is the Rust expression of `c_p`.
/// `None` when every coefficient vanishes.
pub fn sparse_horner(
    g: &mut Graph,
    coeffs: &[Poly],
    s: NodeId,
    name: impl Fn(usize) -> String,
) -> Option<NodeId> {
    let mut acc: Option<NodeId> = None;
    for p in (0..coeffs.len()).rev() {
        if let Some(a) = acc {
            acc = Some(g.mul(a, s));
        }
        if !coeffs[p].is_zero() {
            let term = g.input(&name(p));
            acc = Some(match acc {
                Some(a) => g.add(a, term),
                None => term,
            });
        }
    }
    acc
}
