//! Shared generators for the codegen integration tests: random small Laurent polynomials in
//! three variables with rational coefficients, random nonzero rational points, and a seeded
//! generator for the non-proptest tests.
#![allow(dead_code)]

use codegen::{q, Poly, Var, Q};
use proptest::prelude::*;

pub const X: Var = Var(0);
pub const Y: Var = Var(1);
pub const Z: Var = Var(2);
pub const VARS: [Var; 3] = [X, Y, Z];

/// A rational with small numerator and denominator.
pub fn small_q() -> impl Strategy<Value = Q> {
    (-12i64..=12, 1i64..=6).prop_map(|(n, d)| q(n, d))
}

/// A nonzero small rational (evaluation point: negative powers stay defined).
pub fn nonzero_q() -> impl Strategy<Value = Q> {
    ((1i64..=9), (1i64..=5), any::<bool>()).prop_map(|(n, d, neg)| q(if neg { -n } else { n }, d))
}

/// A polynomial of up to `max_terms` terms in x, y, z with exponents in -2..=3 (x, y) and
/// -1..=2 (z).
pub fn poly(max_terms: usize) -> impl Strategy<Value = Poly> {
    proptest::collection::vec((small_q(), -2i32..=3, -2i32..=3, -1i32..=2), 0..=max_terms).prop_map(
        |terms| {
            terms
                .into_iter()
                .map(|(c, a, b, e)| Poly::monomial(c, &[(X, a), (Y, b), (Z, e)]))
                .sum()
        },
    )
}

/// A polynomial with nonnegative exponents only.
pub fn plain_poly(max_terms: usize) -> impl Strategy<Value = Poly> {
    proptest::collection::vec((small_q(), 0i32..=3, 0i32..=3, 0i32..=2), 0..=max_terms).prop_map(
        |terms| {
            terms
                .into_iter()
                .map(|(c, a, b, e)| Poly::monomial(c, &[(X, a), (Y, b), (Z, e)]))
                .sum()
        },
    )
}

/// One of the three variables.
pub fn var() -> impl Strategy<Value = Var> {
    prop_oneof![Just(X), Just(Y), Just(Z)]
}

/// A point (values of x, y, z), all nonzero.
pub fn point() -> impl Strategy<Value = [Q; 3]> {
    [nonzero_q(), nonzero_q(), nonzero_q()]
}

/// The evaluation closure of a point.
pub fn at(p: &[Q; 3]) -> impl Fn(Var) -> Q + '_ {
    move |v: Var| p[usize::from(v.0)].clone()
}

/// SplitMix64: a seeded generator for deterministic tests.
pub struct Rng(pub u64);

impl Rng {
    pub fn next_u64(&mut self) -> u64 {
        self.0 = self.0.wrapping_add(0x9E37_79B9_7F4A_7C15);
        let mut z = self.0;
        z = (z ^ (z >> 30)).wrapping_mul(0xBF58_476D_1CE4_E5B9);
        z = (z ^ (z >> 27)).wrapping_mul(0x94D0_49BB_1331_11EB);
        z ^ (z >> 31)
    }
    /// Uniform integer in `lo..=hi`.
    pub fn range(&mut self, lo: i64, hi: i64) -> i64 {
        lo + (self.next_u64() % ((hi - lo + 1) as u64)) as i64
    }
    /// Uniform `f64` in `[lo, hi)`.
    pub fn uniform(&mut self, lo: f64, hi: f64) -> f64 {
        let u = (self.next_u64() >> 11) as f64 / (1u64 << 53) as f64;
        lo + (hi - lo) * u
    }
}
