//! Algebra on polynomials in `s` whose coefficients are nodes of codegen's expression graph:
//! the straight-line products behind `sa_at` and `sa_witness`.

use std::collections::{BTreeMap, HashMap};

use codegen::{Graph, NodeId, Poly, Var};

use super::derivation::input_weight;

/// A polynomial in `s` with graph-node coefficients: `c[j]` multiplies `s^(lo + j)`.
#[derive(Clone)]
pub(crate) struct SPoly {
    pub lo: i32,
    pub c: Vec<NodeId>,
}

/// The product of two [`SPoly`] (Cauchy product, straight-line).
pub(crate) fn sp_mul(g: &mut Graph, a: &SPoly, b: &SPoly) -> SPoly {
    let n = a.c.len() + b.c.len() - 1;
    let c = (0..n)
        .map(|k| {
            let terms: Vec<NodeId> = (0..a.c.len())
                .filter(|&i| k >= i && k - i < b.c.len())
                .map(|i| g.mul(a.c[i], b.c[k - i]))
                .collect();
            g.sum(&terms)
        })
        .collect();
    SPoly { lo: a.lo + b.lo, c }
}

/// `p` (a polynomial in the atoms and `s` only) over `s`-polynomial atoms: each monomial's
/// atom product is built factor by factor (atoms in variable order), every prefix product
/// memoised, so that products shared between monomials are computed once.
///
/// `shift` (if any) is the polynomial's own variable (a power of it shifts the result);
/// `scalars` are variables entering as plain factors.
pub(crate) fn eval_over_s(
    g: &mut Graph,
    p: &Poly,
    shift_var: Option<Var>,
    scalars: &HashMap<Var, NodeId>,
    atoms: &HashMap<Var, SPoly>,
    memo: &mut HashMap<Vec<Var>, SPoly>,
) -> BTreeMap<i32, NodeId> {
    let mut out: BTreeMap<i32, Vec<NodeId>> = Default::default();
    for (mono, c) in p.terms() {
        let mut factors = Vec::new();
        let mut shift = 0;
        let mut cn = g.constant_q(c);
        for &(v, e) in mono {
            if Some(v) == shift_var {
                shift += e;
            } else if let Some(&x) = scalars.get(&v) {
                let xe = g.powi(x, e);
                cn = g.mul(cn, xe);
            } else {
                assert!(e > 0 && atoms.contains_key(&v), "not an atom power");
                factors.extend(std::iter::repeat_n(v, e as usize));
            }
        }
        assert!(!factors.is_empty(), "a constant term in an atom polynomial");
        for k in 1..=factors.len() {
            if !memo.contains_key(&factors[..k]) {
                let prod = if k == 1 {
                    atoms[&factors[0]].clone()
                } else {
                    let prev = memo[&factors[..k - 1]].clone();
                    sp_mul(g, &prev, &atoms[&factors[k - 1]])
                };
                memo.insert(factors[..k].to_vec(), prod);
            }
        }
        let prod = &memo[&factors[..]];
        for (j, &node) in prod.c.iter().enumerate() {
            let t = g.mul(cn, node);
            out.entry(prod.lo + j as i32 + shift).or_default().push(t);
        }
    }
    out.into_iter().map(|(e, ts)| (e, g.sum(&ts))).collect()
}

/// Per rotor and coefficient, `sum_k input_weight(i, k) w_k u[k][e]`.
#[allow(clippy::needless_range_loop)]
pub(crate) fn combine_rotors(g: &mut Graph, wn: &[NodeId], u: &[Vec<NodeId>]) -> Vec<NodeId> {
    let mut outs = Vec::new();
    for i in 0..4 {
        for e in 0..u[0].len() {
            let mut terms = Vec::new();
            for k in 0..4 {
                let cw = g.constant_q(&input_weight(i, k));
                let wk = g.mul(cw, wn[k]);
                terms.push(g.mul(wk, u[k][e]));
            }
            outs.push(g.sum(&terms));
        }
    }
    outs
}

/// Coefficients `0..n` of a sparse result; entries beyond must be constant zero.
pub(crate) fn dense(g: &mut Graph, m: &BTreeMap<i32, NodeId>, n: usize) -> Vec<NodeId> {
    for (&e, &id) in m {
        assert!(
            (e >= 0 && (e as usize) < n) || g.as_constant(id) == Some(0.0),
            "power {e} out of range"
        );
    }
    (0..n)
        .map(|e| {
            m.get(&(e as i32))
                .copied()
                .unwrap_or_else(|| g.constant(0.0))
        })
        .collect()
}
