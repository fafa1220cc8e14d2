//! Real roots in `[0, 1]` of a polynomial of fixed degree ([`emit_isolation`]): what the
//! Bernstein subdivision of `planner::poly::bernstein` needs per degree, as generated code:
//! the basis change table and the de Casteljau halving, straight-line (the innermost step).
//! The method and its loops of constant trip counts (bounded time as if unrolled, one copy of
//! the code in flash) are the run-time's.

use proc_macro2::TokenStream;
use quote::{format_ident, quote};

use crate::lit;

/// Binomial coefficient as f64 (exact for the small arguments used).
fn binom(n: usize, k: usize) -> f64 {
    let mut r = 1.0f64;
    for i in 0..k {
        r = r * (n - i) as f64 / (i + 1) as f64;
    }
    r.round()
}

/// A module `pub mod bern{n}` with `pub fn unit_roots(a: &[f64; n+1]) -> Roots`: every real
/// root of the polynomial `a` (lowest power first) in `[0, 1]`, in bounded time, by the
/// run-time `planner::poly::bernstein` (see there for the method) given what depends on the
/// degree: the basis change table and the straight-line de Casteljau halving.
pub fn emit_isolation(n: usize) -> TokenStream {
    let m = format_ident!("bern{}", n);
    let n1 = lit(n + 1);
    let cap = lit(2 * n);
    // to_bernstein: row j holds binom(j, k) / binom(n, k) for k <= j (1 for k = 0), zeros above.
    let rows: Vec<TokenStream> = (0..=n)
        .map(|j| {
            let row = (0..=n).map(|k| {
                let c = if k <= j {
                    binom(j, k) / binom(n, k)
                } else {
                    0.0
                };
                codegen::float_literal(c)
            });
            quote! { [#(#row),*] }
        })
        .collect();
    // split at 1/2: straight-line, the innermost step of the subdivision
    let mut split = Vec::new();
    let name = |r: usize, i: usize| format_ident!("l{}_{}", r, i);
    for i in 0..=n {
        let nm = name(0, i);
        let il = lit(i);
        split.push(quote! { let #nm = b[#il]; });
    }
    for r in 1..=n {
        for i in 0..=n - r {
            let (nm, a, b) = (name(r, i), name(r - 1, i), name(r - 1, i + 1));
            split.push(quote! { let #nm = 0.5 * (#a + #b); });
        }
    }
    let left: Vec<_> = (0..=n).map(|r| name(r, 0)).collect();
    let right: Vec<_> = (0..=n).map(|r| name(n - r, r)).collect();
    let doc = format!(
        " Real roots in [0, 1] of polynomials of degree {n}: Bernstein subdivision (Descartes' rule) and bracketed Newton, `crate::poly::bernstein`."
    );
    quote! {
        #[doc = #doc]
        pub mod #m {
            use crate::poly::bernstein;
            /// Roots found, in no particular order.
            pub type Roots = bernstein::Roots<#cap>;
            /// `TO_BERNSTEIN[j][k] = binom(j, k) / binom(n, k)` (`k <= j`).
            const TO_BERNSTEIN: [[f64; #n1]; #n1] = [#(#rows),*];
            /// de Casteljau halving at 1/2: the Bernstein coefficients on both halves.
            #[inline(always)]
            fn split(b: &[f64; #n1]) -> ([f64; #n1], [f64; #n1]) {
                #(#split)*
                ([#(#left),*], [#(#right),*])
            }
            /// Every real root of `a[0] + a[1] x + ... + a[n] x^n` in [0, 1]. Never inlined: its
            /// stack of cells is live only during the call.
            #[inline(never)]
            pub fn unit_roots(a: &[f64; #n1]) -> Roots {
                bernstein::unit_roots(a, &TO_BERNSTEIN, split)
            }
        }
    }
}
