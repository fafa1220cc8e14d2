//! Helpers shared by the emitters: graph inputs for the symbols, lowering of exact
//! polynomials, nested array literals, and Horner in `s` over the nonzero powers.

use std::collections::{HashMap, HashSet};

use codegen::{Graph, NodeId, Poly, Var};
use proc_macro2::{Delimiter, Group, TokenStream, TokenTree};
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

/// The lane form of straight-line scalar code (four values at once, `crate::poly::lanes`):
/// each `let tN: f64 = e;` becomes `let tN: L = l(|k| e');`, where `e'` is `e` with every
/// per-lane value indexed by the lane `k`: the bound names `t0`, `t1`, ... of lane values, the
/// names in `lane_names` (e.g. `tau`), and the places `base.field[i]...` of the bases in
/// `lane_bases` (e.g. `a`, for `a.d[0][2][k]`). A `let` of no lane value stays as it is
/// (`w[1]`, literals). Each lane computes exactly the scalar code's operations, so the lanes
/// are the scalar code bit for bit. Returns the statements and the names bound to scalars.
pub fn lanes_of_lets(
    stmts: &[TokenStream],
    lane_names: &[&str],
    lane_bases: &[&str],
) -> (Vec<TokenStream>, HashSet<String>) {
    let mut scalars = HashSet::new();
    let out = stmts
        .iter()
        .map(|st| {
            let tt: Vec<TokenTree> = st.clone().into_iter().collect();
            // `let` name `:` type `=` body... `;`
            let is = |i: usize, s: &str| tt.get(i).is_some_and(|t| t.to_string() == s);
            assert!(
                is(0, "let") && is(2, ":") && is(4, "=") && is(tt.len() - 1, ";"),
                "a `let name: ty = e;` statement: {st}"
            );
            let name = &tt[1];
            let body: TokenStream = tt[5..tt.len() - 1].iter().cloned().collect();
            match lanes_of_expr(body, lane_names, lane_bases, &scalars) {
                Some(body) => {
                    quote! { let #name: crate::poly::lanes::L = crate::poly::lanes::l(|k| #body); }
                }
                None => {
                    scalars.insert(name.to_string());
                    st.clone()
                }
            }
        })
        .collect();
    (out, scalars)
}

/// An expression of [`lanes_of_lets`]'s code (`scalars` its scalar names) as a lane value:
/// `l(|k| e')`, or `[e; 4]` if it holds no lane value.
pub fn lanes_of(
    e: &TokenStream,
    lane_names: &[&str],
    lane_bases: &[&str],
    scalars: &HashSet<String>,
) -> TokenStream {
    match lanes_of_expr(e.clone(), lane_names, lane_bases, scalars) {
        Some(body) => quote! { crate::poly::lanes::l(|k| #body) },
        None => quote! { [#e; 4] },
    }
}

/// `e` with its per-lane values indexed by `k` (see [`lanes_of_lets`]); `None` if it has none.
fn lanes_of_expr(
    e: TokenStream,
    lane_names: &[&str],
    lane_bases: &[&str],
    scalars: &HashSet<String>,
) -> Option<TokenStream> {
    let tt: Vec<TokenTree> = e.into_iter().collect();
    let mut out: Vec<TokenTree> = Vec::new();
    let mut lanes = false;
    let k = || -> TokenTree { Group::new(Delimiter::Bracket, quote!(k)).into() };
    let mut i = 0;
    while i < tt.len() {
        match &tt[i] {
            TokenTree::Group(g) => {
                let inner = match lanes_of_expr(g.stream(), lane_names, lane_bases, scalars) {
                    Some(inner) => {
                        lanes = true;
                        inner
                    }
                    None => g.stream(),
                };
                let mut ng = Group::new(g.delimiter(), inner);
                ng.set_span(g.span());
                out.push(ng.into());
                i += 1;
            }
            TokenTree::Ident(id) => {
                let s = id.to_string();
                let after_dot =
                    matches!(out.last(), Some(TokenTree::Punct(p)) if p.as_char() == '.');
                let bound = s.len() > 1
                    && s.starts_with('t')
                    && s[1..].bytes().all(|b| b.is_ascii_digit())
                    && !scalars.contains(&s);
                if !after_dot && lane_bases.contains(&s.as_str()) {
                    // `base.field[i][j]...`: the whole place, then `[k]`.
                    out.push(tt[i].clone());
                    i += 1;
                    while i < tt.len() {
                        let dot_field = matches!(&tt[i], TokenTree::Punct(p) if p.as_char() == '.')
                            && matches!(tt.get(i + 1), Some(TokenTree::Ident(_)));
                        let index = matches!(&tt[i], TokenTree::Group(g) if g.delimiter() == Delimiter::Bracket);
                        if dot_field {
                            out.push(tt[i].clone());
                            out.push(tt[i + 1].clone());
                            i += 2;
                        } else if index {
                            out.push(tt[i].clone());
                            i += 1;
                        } else {
                            break;
                        }
                    }
                    out.push(k());
                    lanes = true;
                } else if !after_dot && (bound || lane_names.contains(&s.as_str())) {
                    out.push(tt[i].clone());
                    out.push(k());
                    lanes = true;
                    i += 1;
                } else {
                    out.push(tt[i].clone());
                    i += 1;
                }
            }
            t => {
                out.push(t.clone());
                i += 1;
            }
        }
    }
    lanes.then(|| out.into_iter().collect())
}

#[cfg(test)]
mod tests {
    use super::*;

    fn text(t: &TokenStream) -> String {
        t.to_string().replace(' ', "")
    }

    /// Lane values are indexed by `k` (bound names, listed names, whole places of a listed
    /// base), scalars are not, and a `let` of scalars stays scalar for the lets after it.
    #[test]
    fn lanes_index_lane_values_only() {
        let stmts = [
            quote! { let t0: f64 = a.d[0][2] * a.d[0][3]; },
            quote! { let t1: f64 = 0.5f64 * w[1]; },
            quote! { let t2: f64 = (t0 + c.x[1]) * t1 - tau; },
        ];
        let (lanes, scalars) = lanes_of_lets(&stmts, &["tau"], &["a"]);
        assert_eq!(
            text(&lanes[0]),
            "lett0:crate::poly::lanes::L=crate::poly::lanes::l(|k|a.d[0][2][k]*a.d[0][3][k]);"
        );
        assert_eq!(text(&lanes[1]), text(&stmts[1]));
        assert_eq!(
            text(&lanes[2]),
            "lett2:crate::poly::lanes::L=crate::poly::lanes::l(|k|(t0[k]+c.x[1])*t1-tau[k]);"
        );
        assert!(scalars.contains("t1") && !scalars.contains("t0"));
        assert_eq!(
            text(&lanes_of(
                &quote! { t1 + 1.0f64 },
                &["tau"],
                &["a"],
                &scalars
            )),
            "[t1+1.0f64;4]"
        );
        assert_eq!(
            text(&lanes_of(&quote! { t2 }, &["tau"], &["a"], &scalars)),
            "crate::poly::lanes::l(|k|t2[k])"
        );
    }
}
