//! The small-angle model (5) with the inputs (19)-(21): exact thrust extrema.
//!
//! Under (5), `u1 = F1'' + g =: D`, `u2 = theta''` with `theta = F2'' / D` (20), and
//! `u3 = phi''` with `phi = -F3'' / D` (21). With `tau = t / t_f` and `s = 1/t_f`,
//! `d/dt = s d/dtau`, so
//!
//! `theta'' = s^2 (X'' D^2 - 2 X' D' D + 2 X D'^2 - X D'' D) / D^3`
//!
//! where `X = F2''(t)`, `D` are seen as polynomials in `tau` at fixed `s` and `'` is
//! `d/dtau`. The normalised thrust (23) is then `T_i = P_i / D^3` and its derivative
//! `dT_i/dtau = N_i / D^4` with polynomials `P_i` (degree 12 under 5/9, 5 under 3/7) and
//! `N_i` (degree 14, resp. 5). Since `D > 0` on any flyable trajectory, the extrema of
//! `T_i` over `[0, 1]` lie at the ends or at real roots of `N_i`.
//!
//! The derivation is symbolic ([`codegen::PowFrac`] with a total derivative over "atoms":
//! `D, D', D'', D'''`, `X, X', ...`), done once; the atom formula is then instantiated twice:
//! - over generic `tau`-polynomials (the pieces' coefficients at one `s`): `P_i(tau)` and
//!   `N_i(tau)`, for the extrema at one `t_f` ([`emit_pair`]: `sa_at`);
//! - over generic `s`-polynomials (the pieces' values at one `tau`): `P_i(tau*, s)` and
//!   `D(tau*, s)^3`, for the certified witness steps of the `t_f` sweep (`sa_witness`).
//!
//! The real roots of `N_i` on `[0, 1]` are found by straight-line generated code
//! ([`crate::bernstein::emit_isolation`]): Bernstein form, Descartes' rule of signs on the Bernstein
//! coefficients with de Casteljau halving to a fixed depth, and bracketed Newton.
//!
//! Files by idea: [`derivation`] (the symbolic derivation), [`spoly`] (algebra on polynomials
//! in `s` over the expression graph), [`emitters`] (the generated functions).

pub mod derivation;
pub mod emitters;
pub mod spoly;

use proc_macro2::TokenStream;
use quote::{format_ident, quote};

use crate::lit;
use crate::model::{Pair, Syms};
use emitters::{emit_pieces, emit_sa_at, emit_sa_extrema, emit_sa_n, emit_sa_witness};

pub use derivation::{pieces, Atoms};

/// Degree of the witness polynomials in `s` (both degree pairs).
pub const WITNESS_DEGREE: usize = 8;

/// Laurent range of the pieces in `s`: powers `-2..=2`, stored at `p + 2`.
pub const NSP: usize = 5;

/// Sizes of one degree pair's small-angle arrays.
#[derive(Clone, Copy, Debug)]
pub struct Shape {
    /// Coefficients in tau of `D` and of `Psi` (degree `2 k_z - 1`).
    pub nd: usize,
    /// Coefficients in tau of `X`, `Y` (degree `2 k_xy - 1`).
    pub nx: usize,
}

impl Shape {
    /// The shape of `pair`.
    pub fn of(pair: Pair) -> Self {
        Shape {
            nd: 2 * pair.k_z(),
            nx: 2 * pair.k_xy(),
        }
    }
}

/// Degrees of `P_i` and `N_i` in tau for `shape` (number of coefficients).
pub fn tau_sizes(shape: Shape) -> (usize, usize) {
    // deg P = max(deg D^4, deg X D'^2) = max(4 (nd - 1), nx + 2 nd - 5);
    // deg N = deg P + deg D - 1 (the degree of P when D is linear).
    let np = (4 * (shape.nd - 1)).max(shape.nx + 2 * shape.nd - 5) + 1;
    let nn = np + shape.nd.max(2) - 2;
    (np, nn)
}

/// The small-angle module of one degree pair (`sa59`, `sa37`).
pub fn emit_pair(sy: &Syms, pair: Pair) -> TokenStream {
    let shape = Shape::of(pair);
    let (np, nn) = tau_sizes(shape);
    let at = Atoms::new();
    let pcs = emit_pieces(sy, pair, shape);
    let sa_at = emit_sa_at(&at, shape);
    let sa_n = emit_sa_n(&at, shape);
    let wit = emit_sa_witness(&at);
    let ext = emit_sa_extrema(shape);
    let m = format_ident!("sa{}", &pair.module()[1..]);
    let (npl, nnl, ndl, nxl) = (lit(np), lit(nn), lit(shape.nd), lit(shape.nx));
    let doc = format!(
        " Small-angle model (5) kernel of degrees {}: T_i = P_i / D^3 with P_i of degree {}, dT_i/dtau = N_i / D^4 with N_i of degree {}.",
        pair.name(),
        np - 1,
        nn - 1
    );
    quote! {
        #[doc = #doc]
        pub mod #m {
            use crate::FlatState;
            /// Coefficients in tau of `P_i`.
            pub const NP: usize = #npl;
            /// Coefficients in tau of `N_i`.
            pub const NN: usize = #nnl;
            /// Coefficients in tau of `D` and `Psi`.
            pub const ND: usize = #ndl;
            /// Coefficients in tau of `X`, `Y`.
            pub const NX: usize = #nxl;
            #pcs
            #sa_at
            #sa_n
            #wit
            #ext
        }
    }
}

/// Every small-angle item of the generated file: the root isolation modules and both pairs.
pub fn emit_all(sy: &Syms) -> TokenStream {
    let mut degs: Vec<usize> = Pair::ALL
        .iter()
        .map(|&p| tau_sizes(Shape::of(p)).1 - 1)
        .collect();
    degs.push(WITNESS_DEGREE);
    degs.sort_unstable();
    degs.dedup();
    let isol: Vec<TokenStream> = degs
        .iter()
        .map(|&n| crate::bernstein::emit_isolation(n))
        .collect();
    let pairs: Vec<TokenStream> = Pair::ALL.iter().map(|&p| emit_pair(sy, p)).collect();
    let quad = crate::quadrature::emit_quadrature();
    quote! {
        #quad
        #(#isol)*
        #(#pairs)*
    }
}
