//! Exact polynomial algebra over the rationals and emission of straight-line Rust.
//!
//! This crate runs at build time (from `planner-gen`, called by the planner's `build.rs`). The
//! data flow is one way:
//!
//! 1. [`Symbols`] name the variables; [`Poly`] is a sparse multivariate Laurent polynomial with
//!    exact rational coefficients [`Q`] (ring operations, `d/dv`, integration, substitution,
//!    collection by powers); [`PowFrac`] is `num / base^k` for the small-angle model (5).
//! 2. [`Graph::poly`] lowers a polynomial to an expression [`Graph`] in Horner form, with
//!    common subexpressions shared by hash-consing and coefficients rounded once ([`q_to_f64`]).
//! 3. [`Graph::emit`] writes straight-line Rust tokens (`let` bindings, arithmetic,
//!    `libm::sqrt`/`libm::cbrt`, `f64::min`/`f64::max`, `if`-selects; no loops), and
//!    [`format_file`] parses them back with `syn` and pretty-prints them; [`has_no_loops`]
//!    checks the straight-line property.
//!
//! ```
//! use codegen::{q, Graph, Poly, Symbols};
//! let mut s = Symbols::new();
//! let tau = s.var("tau");
//! let p = Poly::monomial(q(1, 2), &[(tau, 2)]) - Poly::var(tau);
//! let dp = p.deriv(tau); // tau - 1
//! let mut g = Graph::new();
//! let t = g.input("tau");
//! let out = g.poly(&dp, &|_| t, &[tau]);
//! let (lets, outs) = g.emit(&[out]);
//! let f = quote::quote! { pub fn dp(tau: f64) -> f64 { #(#lets)* #(#outs)* } };
//! let text = codegen::format_file("generated", f).unwrap();
//! assert!(text.contains("tau - 1.0f64"));
//! assert_eq!(g.eval_f64(out, &|_| 0.25), -0.75);
//! ```

mod emit;
mod error;
mod format;
mod graph;
mod interp;
mod lower;
mod poly;
mod poly_ops;
mod powfrac;
mod rational;
mod symbols;

pub use emit::{float_literal, MAX_INLINE_DEPTH};
pub use error::AlgebraError;
pub use format::{format_file, has_no_loops};
pub use graph::{Graph, Kind, NodeId};
pub use poly::Poly;
pub use powfrac::PowFrac;
pub use rational::{q, q_to_f64, Q};
pub use symbols::{Symbols, Var};
