//! The sums of one product that the generated code calls (`codegen`'s
//! `Graph::call_products_through`): each is exactly its operators, the product rounded and
//! then the sum rounded (not a fused multiply-add), so a call gives the bits the operators
//! give, on every target.
//!
//! Inlined wherever f64 is hardware (the code is then the operators'). Out of line where f64
//! is a library call (`cfg(soft_f64)`, set by `build.rs`: a Cortex-M without a
//! double-precision FPU), and with the base procedure-call standard (`extern "aapcs"`: the
//! arguments and the result in core registers, where the library's routines take and give
//! them): one call in place of two saves the moves of the product between them, a few KB of
//! the generated code's flash on a Cortex-M4F.

macro_rules! op {
    ($(#[$doc:meta])* $name:ident($a:ident, $b:ident, $c:ident) $body:expr) => {
        $(#[$doc])*
        #[cfg(soft_f64)]
        #[inline(never)]
        pub extern "aapcs" fn $name($a: f64, $b: f64, $c: f64) -> f64 {
            $body
        }
        $(#[$doc])*
        #[cfg(not(soft_f64))]
        #[inline(always)]
        pub fn $name($a: f64, $b: f64, $c: f64) -> f64 {
            $body
        }
    };
}

op!(
    /// `a * b + c`.
    prod_plus(a, b, c) a * b + c
);
op!(
    /// `c + a * b` (`prod_plus` with the sum's operand first).
    plus_prod(c, a, b) a * b + c
);
op!(
    /// `a * b - c`.
    prod_minus(a, b, c) a * b - c
);
op!(
    /// `a * b - c` (`prod_minus` with the difference's operand first).
    take_from_prod(c, a, b) a * b - c
);
op!(
    /// `c - a * b`.
    minus_prod(c, a, b) c - a * b
);
