//! Real roots in `[0, 1]` of a polynomial of fixed degree, as straight-line generated code:
//! Bernstein form, Descartes' rule of signs on the Bernstein coefficients with de Casteljau
//! halving to a fixed depth, and bracketed Newton ([`emit_isolation`]).

use proc_macro2::TokenStream;
use quote::{format_ident, quote};

use crate::lit;

/// Depth of the de Casteljau halving: cells of width `2^-DEPTH` at the deepest level.
pub const DEPTH: usize = 10;
/// Bracketed Newton steps per isolated root (Newton inside the bracket, else bisection; the remaining steps are skipped once a step moves less than 4 ulp).
pub const NEWTON_STEPS: usize = 24;

/// Binomial coefficient as f64 (exact for the small arguments used).
fn binom(n: usize, k: usize) -> f64 {
    let mut r = 1.0f64;
    for i in 0..k {
        r = r * (n - i) as f64 / (i + 1) as f64;
    }
    r.round()
}

/// A module `pub mod bern{n}` with `pub fn unit_roots(a: &[f64; n+1]) -> Roots`: every real
/// root of the polynomial `a` (lowest power first) in `[0, 1]`, straight-line.
///
/// Method: Bernstein coefficients on `[0, 1]`; a cell whose Bernstein coefficients have no
/// sign variation holds no root; exactly one variation, exactly one root (Descartes' rule in
/// the Bernstein basis), found by at most [`NEWTON_STEPS`] bracketed Newton steps on the
/// power form, started where the control polygon crosses zero;
/// two or more, the cell is halved by de Casteljau, down to [`DEPTH`] levels. A zero at a
/// halving point is recorded. A cell still holding two or more variations at depth
/// [`DEPTH`] (roots closer than `2^-DEPTH`, or a multiple root) gives one Newton candidate
/// and is reported in `Roots::unresolved_hi`, so that callers can stay conservative.
///
/// Worst case: since the variations of the two halves never exceed the parent's, at most
/// `n / 2` cells per level are halved and at most `n` cells are solved.
pub fn emit_isolation(n: usize) -> TokenStream {
    let m = format_ident!("bern{}", n);
    let n1 = lit(n + 1);
    let nl = lit(n);
    let cap = lit(2 * n);
    // to_bernstein
    let mut bern = Vec::new();
    for j in 0..=n {
        let terms: Vec<TokenStream> = (0..=j)
            .map(|k| {
                let c = binom(j, k) / binom(n, k);
                let kl = lit(k);
                if c == 1.0 {
                    quote! { a[#kl] }
                } else {
                    let cl = codegen::float_literal(c);
                    quote! { #cl * a[#kl] }
                }
            })
            .collect();
        bern.push(quote! { #(#terms)+* });
    }
    // split at 1/2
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
    // variations
    let var_steps: Vec<TokenStream> = (0..=n)
        .map(|k| {
            let kl = lit(k);
            let keep = if k < n {
                quote! { last = b[#kl]; }
            } else {
                quote! {}
            };
            quote! {
                if b[#kl] != 0.0 {
                    if last != 0.0 && ((b[#kl] > 0.0) != (last > 0.0)) { v += 1; }
                    if last == 0.0 { first_pos = b[#kl] > 0.0; }
                    #keep
                }
            }
        })
        .collect();
    // f, f' by Horner
    let mut fd = vec![quote! { let mut f = a[#nl]; let mut d = 0.0f64; }];
    for k in (0..n).rev() {
        let kl = lit(k);
        fd.push(quote! { d = d * x + f; f = f * x + a[#kl]; });
    }
    let newton_step = quote! {
        if !done {
            let (f, d) = fd(a, x);
            if f == 0.0 {
                done = true;
            } else {
                if (f > 0.0) == pos_at_lo { lo = x; } else { hi = x; }
                let step = f / d;
                if libm::fabs(step) <= 4.0 * f64::EPSILON * libm::fabs(x) || hi - lo <= 4.0 * f64::EPSILON {
                    done = true;
                }
                let xn = x - step;
                // Newton inside the bracket, else bisection of the bracket.
                let xn = if done { x } else if xn > lo && xn < hi { xn } else { 0.5 * (lo + hi) };
                x = xn;
            }
        }
    };
    let steps: Vec<TokenStream> = (0..NEWTON_STEPS).map(|_| newton_step.clone()).collect();
    // Start of Newton: where the control polygon crosses zero (last sign change of the
    // Bernstein coefficients, zeros skipped), usually close to the root.
    let cross_steps: Vec<TokenStream> = (0..=n)
        .map(|k| {
            let kl = lit(k);
            let kf = codegen::float_literal(k as f64);
            let keep = if k < n {
                quote! { last_i = #kf; last_b = b[#kl]; }
            } else {
                quote! {}
            };
            quote! {
                if b[#kl] != 0.0 {
                    if last_i >= 0.0 && ((b[#kl] > 0.0) != (last_b > 0.0)) {
                        t = last_i + (#kf - last_i) * (last_b / (last_b - b[#kl]));
                    }
                    #keep
                }
            }
        })
        .collect();
    let nf = codegen::float_literal(n as f64);
    // cells
    let mut cells = Vec::new();
    for k in 0..=DEPTH {
        let nm = format_ident!("cell{}", k);
        let body = if k < DEPTH {
            let next = format_ident!("cell{}", k + 1);
            quote! {
                let _ = pos;
                let (l, r) = split(b);
                let mid = 0.5 * (lo + hi);
                if l[#nl] == 0.0 { out.push(mid); }
                #next(a, &l, lo, mid, out);
                #next(a, &r, mid, hi, out);
            }
        } else {
            quote! {
                out.push(solve(a, b, lo, hi, pos));
                if hi > out.unresolved_hi { out.unresolved_hi = hi; }
            }
        };
        cells.push(quote! {
            fn #nm(a: &[f64; #n1], b: &[f64; #n1], lo: f64, hi: f64, out: &mut Roots) {
                let (v, pos) = variations(b);
                if v == 0 { return; }
                if v == 1 { out.push(solve(a, b, lo, hi, pos)); return; }
                #body
            }
        });
    }
    let doc = format!(
        " Real roots in [0, 1] of polynomials of degree {n}: Bernstein subdivision (Descartes' rule) to depth {DEPTH}, then {NEWTON_STEPS} bracketed Newton steps per root."
    );
    quote! {
        #[doc = #doc]
        pub mod #m {
            /// Roots found, in no particular order.
            #[derive(Clone, Copy, Debug)]
            pub struct Roots {
                /// `r[..len]` are the roots (and candidates of unresolved cells).
                pub r: [f64; #cap],
                /// Number of entries in use.
                pub len: usize,
                /// Right end of the rightmost cell left with two or more sign variations at
                /// the deepest level (`-1` if none): roots may hide anywhere in such a cell.
                pub unresolved_hi: f64,
            }
            impl Roots {
                #[inline(always)]
                fn push(&mut self, x: f64) {
                    if let Some(slot) = self.r.get_mut(self.len) {
                        *slot = x;
                        self.len += 1;
                    }
                }
            }
            /// Bernstein coefficients on [0, 1] of the power-form polynomial `a`.
            #[inline(always)]
            pub fn to_bernstein(a: &[f64; #n1]) -> [f64; #n1] {
                [#(#bern),*]
            }
            /// de Casteljau halving at 1/2: the Bernstein coefficients on both halves.
            #[inline(always)]
            fn split(b: &[f64; #n1]) -> ([f64; #n1], [f64; #n1]) {
                #(#split)*
                ([#(#left),*], [#(#right),*])
            }
            /// Sign variations of `b` (zeros skipped) and whether the first nonzero is positive.
            #[inline(always)]
            fn variations(b: &[f64; #n1]) -> (u32, bool) {
                let mut v = 0u32;
                let mut last = 0.0f64;
                let mut first_pos = false;
                #(#var_steps)*
                (v, first_pos)
            }
            #[inline(always)]
            fn fd(a: &[f64; #n1], x: f64) -> (f64, f64) {
                #(#fd)*
                (f, d)
            }
            /// Bracketed Newton in `[lo, hi]`, where the polynomial has the sign `pos_at_lo`
            /// just right of `lo`.
            #[inline(always)]
            fn solve(a: &[f64; #n1], b: &[f64; #n1], lo: f64, hi: f64, pos_at_lo: bool) -> f64 {
                let mut t = 0.5 * #nf;
                let mut last_i = -1.0f64;
                let mut last_b = 0.0f64;
                #(#cross_steps)*
                let (mut lo, mut hi) = (lo, hi);
                let x = lo + (hi - lo) * (t / #nf);
                let mut x = if x > lo && x < hi { x } else { 0.5 * (lo + hi) };
                let mut done = false;
                #(#steps)*
                let _ = done;
                x
            }
            #(#cells)*
            /// Every real root of `a[0] + a[1] x + ... + a[n] x^n` in [0, 1] (see the module).
            pub fn unit_roots(a: &[f64; #n1]) -> Roots {
                let mut out = Roots { r: [0.0; #cap], len: 0, unresolved_hi: -1.0 };
                let b = to_bernstein(a);
                cell0(a, &b, 0.0, 1.0, &mut out);
                out
            }
        }
    }
}
