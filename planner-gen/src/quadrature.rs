//! Gauss-Legendre quadrature on [0, 1]: the nodes and weights of the energy (34) under the
//! small-angle model (5), whose thrusts are rational in tau, and the short rule that
//! integrates the hover thrusts' squares exactly (the energy of a plan in builds without the
//! generated energy primitive, the feature `energy` off).

use proc_macro2::TokenStream;
use quote::quote;

use crate::lit;

/// Nodes and weights of the `n`-point Gauss-Legendre rule on [0, 1] (Newton on the
/// Legendre polynomial from the Chebyshev guesses, in f64).
pub fn gauss_legendre(n: usize) -> Vec<(f64, f64)> {
    let mut out = Vec::with_capacity(n);
    for i in 0..n {
        let mut x = (std::f64::consts::PI * (i as f64 + 0.75) / (n as f64 + 0.5)).cos();
        let mut dp = 1.0;
        for _ in 0..100 {
            let (mut p0, mut p1) = (1.0f64, x);
            for k in 2..=n {
                let p2 = ((2 * k - 1) as f64 * x * p1 - (k - 1) as f64 * p0) / k as f64;
                p0 = p1;
                p1 = p2;
            }
            dp = n as f64 * (x * p1 - p0) / (x * x - 1.0);
            let dx = p1 / dp;
            x -= dx;
            if dx.abs() < 1e-16 {
                break;
            }
        }
        let w = 2.0 / ((1.0 - x * x) * dp * dp);
        out.push((0.5 * (1.0 - x), 0.5 * w));
    }
    out
}

/// Points of the quadrature of the energy (34) under (5).
pub const QUADRATURE_POINTS: usize = 24;

/// `pub const GAUSS_LEGENDRE: [(f64, f64); QUADRATURE_POINTS]` on [0, 1].
pub fn emit_quadrature() -> TokenStream {
    let pts: Vec<TokenStream> = gauss_legendre(QUADRATURE_POINTS)
        .into_iter()
        .map(|(x, w)| {
            let (x, w) = (codegen::float_literal(x), codegen::float_literal(w));
            quote! { (#x, #w) }
        })
        .collect();
    let n = lit(QUADRATURE_POINTS);
    quote! {
        /// Gauss-Legendre nodes and weights on [0, 1] (node, weight), for the energy (34)
        /// under the small-angle model (5), whose thrusts are rational in tau.
        pub const GAUSS_LEGENDRE: [(f64, f64); #n] = [#(#pts),*];
    }
}

/// Points of the rule exact for the squares of the hover thrusts (23)/(28): degree at most
/// 10 in tau (quintics under 5/9), and an `n`-point rule is exact to degree `2 n - 1`.
pub const HOVER_QUADRATURE_POINTS: usize = 6;

/// `pub const GAUSS_LEGENDRE_HOVER: [(f64, f64); HOVER_QUADRATURE_POINTS]` on [0, 1].
pub fn emit_hover_quadrature() -> TokenStream {
    let pts: Vec<TokenStream> = gauss_legendre(HOVER_QUADRATURE_POINTS)
        .into_iter()
        .map(|(x, w)| {
            let (x, w) = (codegen::float_literal(x), codegen::float_literal(w));
            quote! { (#x, #w) }
        })
        .collect();
    let n = lit(HOVER_QUADRATURE_POINTS);
    quote! {
        /// Gauss-Legendre nodes and weights on [0, 1] (node, weight), exact for the squares
        /// of the hover thrusts (degree <= 10 in tau): the energy (34) of a plan in builds
        /// without the feature `energy` (and so without the generated primitive (37)).
        pub const GAUSS_LEGENDRE_HOVER: [(f64, f64); #n] = [#(#pts),*];
    }
}
