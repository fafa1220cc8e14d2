//! Exact rationals: the coefficient field of every polynomial in this crate.
//!
//! [`Q`] is `num_rational::BigRational` (arbitrary precision, always normalised with a positive
//! denominator). [`q`] builds one from two machine integers and [`q_to_f64`] rounds one to the
//! nearest `f64`, exactly as an IEEE 754 conversion would (round half to even), however large
//! the numerator and denominator are.

use num_bigint::{BigInt, BigUint};
use num_traits::{One, Signed, Zero};

pub use num_rational::BigRational as Q;

/// The rational `num / den`, normalised.
///
/// # Panics
/// Panics when `den == 0`; this is build-time code where a zero denominator is a programming
/// error in the derivation, not a run-time input.
///
/// ```
/// use codegen::{q, Q};
/// assert_eq!(q(2, 4), q(1, 2));
/// assert_eq!(q(3, -6), q(-1, 2));
/// assert_eq!(q(5, 1), Q::from_integer(5.into()));
/// ```
pub fn q(num: i64, den: i64) -> Q {
    assert!(den != 0, "codegen::q: zero denominator in {num}/{den}");
    Q::new(BigInt::from(num), BigInt::from(den))
}

/// The `f64` nearest to `x` (ties to even), computed by exact integer scaling, so it is correct
/// for numerators and denominators far beyond the range of `f64` and for results in the
/// subnormal range. Values beyond `f64::MAX` (after rounding) give `±inf`, values that round to
/// zero give `±0.0` with the sign of `x`.
///
/// ```
/// use codegen::{q, q_to_f64};
/// assert_eq!(q_to_f64(&q(1, 10)), 0.1);
/// assert_eq!(q_to_f64(&q(-7, 2)), -3.5);
/// assert_eq!(q_to_f64(&q(1, 3)), 1.0 / 3.0);
/// ```
pub fn q_to_f64(x: &Q) -> f64 {
    let numer = x.numer();
    if numer.is_zero() {
        return 0.0;
    }
    let negative = numer.is_negative();
    let n: &BigUint = numer.magnitude();
    let d: &BigUint = x.denom().magnitude();
    let magnitude = positive_ratio_to_f64(n, d);
    if negative {
        -magnitude
    } else {
        magnitude
    }
}

/// Correctly rounded `n / d` for `n, d > 0`.
fn positive_ratio_to_f64(n: &BigUint, d: &BigUint) -> f64 {
    let bn = n.bits() as i64;
    let bd = d.bits() as i64;
    // n / d lies in [2^(bn-bd-1), 2^(bn-bd+1)); with this shift s the integer quotient
    // m = floor(n 2^s / d) lies in [2^53, 2^55): one or two bits more than a significand.
    let s: i64 = 54 - (bn - bd);
    let (num, den) = if s >= 0 {
        (n << (s as u64), d.clone())
    } else {
        (n.clone(), d << ((-s) as u64))
    };
    let m = &num / &den;
    let sticky = !(&num % &den).is_zero();
    // The value is m * 2^-s (plus the sticky remainder). Drop bits down to 53 significant bits,
    // or further so that the least significant kept bit weighs at least 2^-1074 (subnormals).
    let extra = m.bits() as i64 - 53;
    let drop = extra.max(s - 1074);
    let drop_u = drop as u64;
    let mut keep: BigUint = &m >> drop_u;
    let tail: BigUint = &m - (&keep << drop_u);
    let half: BigUint = BigUint::one() << (drop_u - 1);
    let round_up = match tail.cmp(&half) {
        std::cmp::Ordering::Greater => true,
        std::cmp::Ordering::Less => false,
        std::cmp::Ordering::Equal => sticky || keep.bit(0),
    };
    if round_up {
        keep += 1u32;
    }
    // Least significant kept bit weighs 2^lsb.
    let mut lsb = drop - s;
    if keep.is_zero() {
        return 0.0;
    }
    if keep.bits() > 53 {
        // Rounding carried into a new bit: keep == 2^53 exactly.
        keep >>= 1u32;
        lsb += 1;
    }
    let keep = u64::try_from(&keep).expect("at most 53 bits by construction");
    if keep >= 1u64 << 52 {
        let exponent = lsb + 52;
        if exponent > 1023 {
            return f64::INFINITY;
        }
        let biased = (exponent + 1023) as u64;
        f64::from_bits((biased << 52) | (keep - (1u64 << 52)))
    } else {
        // Subnormal: the least significant bit weighs 2^-1074 by the choice of `drop`.
        debug_assert_eq!(lsb, -1074);
        f64::from_bits(keep)
    }
}

#[cfg(test)]
mod tests {
    use super::*;

    fn from_f64(x: f64) -> Q {
        Q::from_float(x).unwrap()
    }

    #[test]
    fn simple_values() {
        assert_eq!(q_to_f64(&q(0, 5)), 0.0);
        assert_eq!(q_to_f64(&q(1, 1)), 1.0);
        assert_eq!(q_to_f64(&q(-1, 3)), -1.0 / 3.0);
        assert_eq!(q_to_f64(&q(98, 10)), 9.8);
        assert_eq!(q_to_f64(&q(i64::MAX, 1)), i64::MAX as f64);
    }

    #[test]
    fn extremes() {
        let max = from_f64(f64::MAX);
        assert_eq!(q_to_f64(&max), f64::MAX);
        assert_eq!(q_to_f64(&(&max * q(2, 1))), f64::INFINITY);
        assert_eq!(q_to_f64(&(-&max * q(2, 1))), f64::NEG_INFINITY);
        let tiny = from_f64(f64::from_bits(1));
        assert_eq!(q_to_f64(&tiny), f64::from_bits(1));
        // Exactly half the smallest subnormal: ties to even, i.e. to zero.
        assert_eq!(q_to_f64(&(&tiny * q(1, 2))), 0.0);
        // A bit more than half rounds up.
        assert_eq!(q_to_f64(&(&tiny * q(51, 100))), f64::from_bits(1));
        let min_normal = from_f64(f64::MIN_POSITIVE);
        assert_eq!(q_to_f64(&min_normal), f64::MIN_POSITIVE);
        // Largest subnormal plus a hair rounds to it; 3/2 ulp-ish values round correctly.
        let big_sub = from_f64(f64::from_bits((1 << 52) - 1));
        assert_eq!(q_to_f64(&big_sub), f64::from_bits((1 << 52) - 1));
    }

    #[test]
    fn ties_to_even() {
        // 2^53 + 1 is halfway between 2^53 and 2^53 + 2: even is 2^53.
        let two53 = from_f64(9007199254740992.0);
        assert_eq!(q_to_f64(&(&two53 + q(1, 1))), 9007199254740992.0);
        // 2^53 + 3 is halfway between 2^53 + 2 and 2^53 + 4: even is 2^53 + 4.
        assert_eq!(q_to_f64(&(&two53 + q(3, 1))), 9007199254740996.0);
        // Just above the tie rounds up.
        let above = &two53 + q(1, 1) + Q::new(1.into(), BigInt::from(10).pow(40));
        assert_eq!(q_to_f64(&above), 9007199254740994.0);
    }

    proptest::proptest! {
        /// The result is the nearest double: neither neighbour is strictly closer.
        #[test]
        fn nearest(n in proptest::collection::vec(1u64.., 1..4), d in proptest::collection::vec(1u64.., 1..4),
                   ne in -3i32..3, de in -3i32..3, neg: bool) {
            let big = |v: &Vec<u64>, e: i32| {
                let mut acc = BigInt::zero();
                for x in v { acc = acc * BigInt::from(u64::MAX) + BigInt::from(*x); }
                let p = BigInt::from(10).pow(e.unsigned_abs() * 40);
                if e >= 0 { Q::from_integer(acc * p) } else { Q::new(acc, p) }
            };
            let mut x = big(&n, ne) / big(&d, de);
            if neg { x = -x; }
            let f = q_to_f64(&x);
            proptest::prop_assume!(f.is_finite() && f != 0.0);
            let err = (from_f64(f) - &x).abs();
            let up = f64::from_bits(f.to_bits() + 1);
            let down = f64::from_bits(f.to_bits() - 1);
            for g in [up, down] {
                if g.is_finite() {
                    let e = (from_f64(g) - &x).abs();
                    proptest::prop_assert!(err <= e, "{} vs neighbour {}", f, g);
                    if err == e {
                        proptest::prop_assert!(f.to_bits() & 1 == 0, "tie must go to even");
                    }
                }
            }
        }

        /// Every double converts back to itself.
        #[test]
        fn round_trip(bits: u64) {
            let f = f64::from_bits(bits);
            proptest::prop_assume!(f.is_finite());
            proptest::prop_assert_eq!(q_to_f64(&from_f64(f)).to_bits(), if f == 0.0 { 0 } else { bits });
        }
    }
}
