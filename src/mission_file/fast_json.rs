//! The common JSON mission decoded straight from its bytes, without serde: one pass over the
//! text, numbers parsed in place (`str::parse::<f64>`, correctly rounded like serde_json's
//! `float_roundtrip`), no intermediate value. It accepts only what it can prove serde_json
//! decodes to the same [`MissionFile`] (and `plain_shapes` passes): plain keys of the schema
//! without escapes, each once; strings without escapes; numbers in JSON's grammar; no
//! `null`; no `waypoints`. Anything else gives `None`, and the caller takes serde's way,
//! which answers (and words every error) as before.

use super::schema::{
    DegreesName, LimitsFile, MissionFile, ModelName, ObjectiveSpec, StateFile, VehicleFile,
};

/// The mission in `text`, or `None` where serde's decoding must decide.
pub(super) fn decode(text: &str) -> Option<MissionFile> {
    let mut p = Parser {
        text,
        b: text.as_bytes(),
        i: 0,
    };
    let file = p.mission()?;
    p.ws();
    (p.i == p.b.len()).then_some(file)
}

struct Parser<'a> {
    text: &'a str,
    b: &'a [u8],
    i: usize,
}

/// A JSON number token: its text, and whether it is an integer (no fraction, no exponent).
struct Number<'a> {
    text: &'a str,
    integer: bool,
}

impl<'a> Parser<'a> {
    #[inline]
    fn ws(&mut self) {
        while let Some(&c) = self.b.get(self.i) {
            if matches!(c, b' ' | b'\t' | b'\n' | b'\r') {
                self.i += 1;
            } else {
                break;
            }
        }
    }

    /// The next byte after whitespace (not consumed).
    #[inline]
    fn peek(&mut self) -> Option<u8> {
        self.ws();
        self.b.get(self.i).copied()
    }

    #[inline]
    fn eat(&mut self, c: u8) -> Option<()> {
        (self.peek()? == c).then(|| self.i += 1)
    }

    /// A string without escapes, its bytes between the quotes (control characters, which
    /// JSON refuses, are left to serde).
    #[inline]
    fn string(&mut self) -> Option<&'a [u8]> {
        self.eat(b'"')?;
        let start = self.i;
        loop {
            match *self.b.get(self.i)? {
                b'"' => break,
                b'\\' => return None,
                c if c < 0x20 => return None,
                _ => self.i += 1,
            }
        }
        let s = &self.b[start..self.i];
        self.i += 1;
        Some(s)
    }

    /// The members of an object: `member` is called with each key (the parser then at its
    /// value) and must consume the value; a key seen twice gives `None` (serde refuses it).
    fn object(&mut self, mut member: impl FnMut(&mut Self, &'a [u8]) -> Option<u32>) -> Option<()> {
        self.eat(b'{')?;
        if self.peek()? == b'}' {
            self.i += 1;
            return Some(());
        }
        let mut seen = 0u32;
        loop {
            let key = self.string()?;
            self.eat(b':')?;
            let bit = member(self, key)?;
            if seen & bit != 0 {
                return None;
            }
            seen |= bit;
            match self.peek()? {
                b',' => self.i += 1,
                b'}' => {
                    self.i += 1;
                    return Some(());
                }
                _ => return None,
            }
        }
    }

    /// A number in JSON's grammar: `-? (0 | [1-9][0-9]*) (. [0-9]+)? ([eE] [+-]? [0-9]+)?`.
    fn number(&mut self) -> Option<Number<'a>> {
        self.ws();
        let b = self.b;
        let start = self.i;
        let mut i = start;
        let digit = |i: usize| b.get(i).is_some_and(u8::is_ascii_digit);
        if b.get(i) == Some(&b'-') {
            i += 1;
        }
        match b.get(i)? {
            b'0' => {
                i += 1;
                if digit(i) {
                    return None;
                }
            }
            b'1'..=b'9' => {
                while digit(i) {
                    i += 1;
                }
            }
            _ => return None,
        }
        let mut integer = true;
        if b.get(i) == Some(&b'.') {
            i += 1;
            if !digit(i) {
                return None;
            }
            while digit(i) {
                i += 1;
            }
            integer = false;
        }
        if matches!(b.get(i), Some(b'e' | b'E')) {
            i += 1;
            if matches!(b.get(i), Some(b'+' | b'-')) {
                i += 1;
            }
            if !digit(i) {
                return None;
            }
            while digit(i) {
                i += 1;
            }
            integer = false;
        }
        self.i = i;
        Some(Number {
            text: self.text.get(start..i)?,
            integer,
        })
    }

    /// An integer token's sign and digits as a `u64` (at most 18 digits: no overflow).
    fn significand(n: &Number) -> Option<(bool, u64)> {
        let (negative, digits) = match n.text.strip_prefix('-') {
            Some(d) => (true, d),
            None => (false, n.text),
        };
        if digits.len() > 18 {
            return None;
        }
        let mut v = 0u64;
        for c in digits.bytes() {
            v = v * 10 + u64::from(c - b'0');
        }
        Some((negative, v))
    }

    /// A number as serde_json gives an `f64`: an integer token through `u64` or `i64` (`-0`
    /// as `-0.0`), any other correctly rounded; out of range (infinite) is serde's error.
    ///
    /// One pass over the digits: a decimal of at most 19 significant digits whose significand
    /// `m <= 2^53` and exponent `|e| <= 22` is `m * 10^e` or `m / 10^-e` exactly rounded, both
    /// operands being exact (Clinger's fast path); any other is `str::parse` of the token.
    fn f64(&mut self) -> Option<f64> {
        /// `10^k`, exact in `f64` up to `k = 22`.
        const POW10: [f64; 23] = [
            1e0, 1e1, 1e2, 1e3, 1e4, 1e5, 1e6, 1e7, 1e8, 1e9, 1e10, 1e11, 1e12, 1e13, 1e14, 1e15,
            1e16, 1e17, 1e18, 1e19, 1e20, 1e21, 1e22,
        ];
        self.ws();
        let b = self.b;
        let start = self.i;
        let mut i = start;
        let at = |i: usize| b.get(i).copied().unwrap_or(0);
        let negative = at(i) == b'-';
        if negative {
            i += 1;
        }
        // The significand of the significant digits (from the first non-zero one), their
        // count, and the power of ten of its last digit.
        let (mut m, mut nd, mut e10) = (0u64, 0u32, 0i32);
        match at(i) {
            b'0' => {
                i += 1;
                if at(i).is_ascii_digit() {
                    return None;
                }
            }
            b'1'..=b'9' => {
                while let Some(d) = eight_digits(b, i) {
                    m = m.wrapping_mul(100_000_000).wrapping_add(d);
                    nd += 8;
                    i += 8;
                }
                while at(i).is_ascii_digit() {
                    m = m.wrapping_mul(10).wrapping_add(u64::from(at(i) - b'0'));
                    nd += 1;
                    i += 1;
                }
            }
            _ => return None,
        }
        let mut integer = true;
        if at(i) == b'.' {
            i += 1;
            if !at(i).is_ascii_digit() {
                return None;
            }
            if m == 0 {
                // Leading zeros: not significant.
                while at(i) == b'0' {
                    e10 -= 1;
                    i += 1;
                }
            }
            while let Some(d) = eight_digits(b, i) {
                m = m.wrapping_mul(100_000_000).wrapping_add(d);
                nd += 8;
                e10 -= 8;
                i += 8;
            }
            while at(i).is_ascii_digit() {
                m = m.wrapping_mul(10).wrapping_add(u64::from(at(i) - b'0'));
                nd += 1;
                e10 -= 1;
                i += 1;
            }
            integer = false;
        }
        let mut exp = 0i32;
        if matches!(at(i), b'e' | b'E') {
            i += 1;
            let minus = at(i) == b'-';
            if matches!(at(i), b'+' | b'-') {
                i += 1;
            }
            if !at(i).is_ascii_digit() {
                return None;
            }
            while at(i).is_ascii_digit() {
                // Saturated far beyond any finite double's exponent.
                exp = (exp * 10 + i32::from(at(i) - b'0')).min(100_000);
                i += 1;
            }
            if minus {
                exp = -exp;
            }
            integer = false;
        }
        self.i = i;
        if integer {
            // serde_json: through u64 (i64 when negative); more than 18 digits left to it.
            if nd > 18 {
                return None;
            }
            return Some(match (negative, m) {
                (false, m) => m as f64,
                (true, 0) => -0.0,
                (true, m) => -(m as i64) as f64,
            });
        }
        let e = e10 + exp;
        if nd <= 19 && m <= 1 << 53 && (-22..=22).contains(&e) {
            let v = m as f64;
            let v = if e >= 0 {
                v * POW10[e as usize]
            } else {
                v / POW10[(-e) as usize]
            };
            return Some(if negative { -v } else { v });
        }
        if nd <= 19 {
            if let Some(v) = exact_decimal(m, e) {
                return Some(if negative { -v } else { v });
            }
        }
        let v: f64 = self.text.get(start..i)?.parse().ok()?;
        v.is_finite().then_some(v)
    }

    /// An integer token as serde_json gives an `i64`.
    fn i64(&mut self) -> Option<i64> {
        let n = self.number()?;
        if !n.integer {
            return None;
        }
        match Self::significand(&n)? {
            // `-0` is a float to serde_json: refused as an i64.
            (true, 0) => None,
            (true, v) => Some(-(v as i64)),
            (false, v) => Some(v as i64),
        }
    }

    /// A list of `item`s.
    fn list<T>(&mut self, mut item: impl FnMut(&mut Self) -> Option<T>) -> Option<Vec<T>> {
        self.eat(b'[')?;
        // A state's list holds up to 5 numbers: one allocation.
        let mut out = Vec::with_capacity(5);
        if self.peek()? == b']' {
            self.i += 1;
            return Some(out);
        }
        loop {
            out.push(item(self)?);
            match self.peek()? {
                b',' => self.i += 1,
                b']' => {
                    self.i += 1;
                    return Some(out);
                }
                _ => return None,
            }
        }
    }

    fn floats(&mut self) -> Option<Vec<f64>> {
        self.list(Self::f64)
    }

    fn vehicle(&mut self) -> Option<VehicleFile> {
        let mut v = VehicleFile::default();
        self.object(|p, key| {
            Some(match key {
                b"mass" => {
                    v.mass = Some(p.f64()?);
                    1
                }
                b"arm" => {
                    v.arm = Some(p.f64()?);
                    2
                }
                b"inertia" => {
                    v.inertia = Some(p.floats()?);
                    4
                }
                b"yaw_moment" => {
                    v.yaw_moment = Some(p.f64()?);
                    8
                }
                b"thrust_max" => {
                    v.thrust_max = Some(p.f64()?);
                    16
                }
                b"gravity" => {
                    v.gravity = Some(p.f64()?);
                    32
                }
                b"drag" => {
                    v.drag = Some(p.floats()?);
                    64
                }
                _ => return None,
            })
        })?;
        Some(v)
    }

    fn state(&mut self) -> Option<StateFile> {
        let mut s = StateFile::default();
        self.object(|p, key| {
            Some(match key {
                b"x" => {
                    s.x = Some(p.floats()?);
                    1
                }
                b"y" => {
                    s.y = Some(p.floats()?);
                    2
                }
                b"z" => {
                    s.z = Some(p.floats()?);
                    4
                }
                b"yaw" => {
                    s.yaw = Some(p.floats()?);
                    8
                }
                b"duration" => {
                    s.duration = Some(p.f64()?);
                    16
                }
                _ => return None,
            })
        })?;
        Some(s)
    }

    fn limits(&mut self) -> Option<LimitsFile> {
        let mut l = LimitsFile::default();
        self.object(|p, key| {
            Some(match key {
                b"margin" => {
                    l.margin = Some(p.f64()?);
                    1
                }
                b"loss" => {
                    l.loss = Some(p.floats()?);
                    2
                }
                b"pitch_max" => {
                    l.pitch_max = Some(p.f64()?);
                    4
                }
                b"roll_max" => {
                    l.roll_max = Some(p.f64()?);
                    8
                }
                b"ignore_upper" => {
                    l.ignore_upper = Some(p.list(Self::i64)?);
                    16
                }
                _ => return None,
            })
        })?;
        Some(l)
    }

    /// `"time"`, `"energy"` or `{"weighted": alpha}`.
    fn objective(&mut self) -> Option<ObjectiveSpec> {
        if self.peek()? == b'"' {
            return match self.string()? {
                b"time" => Some(ObjectiveSpec::Time),
                b"energy" => Some(ObjectiveSpec::Energy),
                _ => None,
            };
        }
        let mut alpha = None;
        self.object(|p, key| match key {
            b"weighted" => {
                alpha = Some(p.f64()?);
                Some(1)
            }
            _ => None,
        })?;
        alpha.map(ObjectiveSpec::Weighted)
    }

    fn mission(&mut self) -> Option<MissionFile> {
        let mut m = MissionFile {
            degrees: None,
            model: None,
            objective: None,
            horizon: None,
            vehicle: None,
            start: None,
            waypoints: None,
            goal: StateFile::default(),
            limits: None,
        };
        let mut goal = false;
        self.object(|p, key| {
            Some(match key {
                b"degrees" => {
                    m.degrees = Some(match p.string()? {
                        b"3/7" => DegreesName::D3_7,
                        b"5/9" => DegreesName::D5_9,
                        _ => return None,
                    });
                    1
                }
                b"model" => {
                    m.model = Some(match p.string()? {
                        b"hover" => ModelName::Hover,
                        b"small-angle" => ModelName::SmallAngle,
                        _ => return None,
                    });
                    2
                }
                b"objective" => {
                    m.objective = Some(p.objective()?);
                    4
                }
                b"horizon" => {
                    m.horizon = Some(p.f64()?);
                    8
                }
                b"vehicle" => {
                    m.vehicle = Some(p.vehicle()?);
                    16
                }
                b"start" => {
                    m.start = Some(p.state()?);
                    32
                }
                b"goal" => {
                    m.goal = p.state()?;
                    goal = true;
                    64
                }
                b"limits" => {
                    m.limits = Some(p.limits()?);
                    128
                }
                _ => return None,
            })
        })?;
        goal.then_some(m)
    }
}

/// `m 10^e` correctly rounded to nearest (ties to even), for `m > 0` and `-20 <= e <= 19`
/// (else `None`), by integer arithmetic: `m 10^e` exactly in a `u128` (`e >= 0`), or the
/// quotient of `m 2^(64 + z)` (`m` shifted to the top of its word) by `10^-e` with at least
/// 60 significant bits and the remainder as the sticky bit; then rounded to 53 bits.
fn exact_decimal(m: u64, e: i32) -> Option<f64> {
    const P10: [u128; 21] = {
        let mut t = [1u128; 21];
        let mut k = 1;
        while k < 21 {
            t[k] = t[k - 1] * 10;
            k += 1;
        }
        t
    };
    if m == 0 {
        return None;
    }
    let (q, sticky, exp2) = if e >= 0 {
        // 10^19 < 2^64: the product fits.
        let p = *P10.get(usize::try_from(e).ok().filter(|&e| e <= 19)?)?;
        (u128::from(m) * p, false, 0i32)
    } else {
        let d = *P10.get(usize::try_from(-e).ok()?)?;
        let z = m.leading_zeros();
        let num = u128::from(m << z) << 64;
        // num >= 2^127 and d <= 10^20 < 2^67: q >= 2^60.
        (num / d, num % d != 0, -(z as i32) - 64)
    };
    let bits = 128 - q.leading_zeros();
    if bits <= 53 {
        // Exact (only for e >= 0: the quotient has more bits).
        return (!sticky).then(|| q as f64 * pow2(exp2));
    }
    let drop = bits - 53;
    let mant = q >> drop;
    let rem = q & ((1u128 << drop) - 1);
    let half = 1u128 << (drop - 1);
    let up = rem > half || (rem == half && (sticky || mant & 1 == 1));
    // At most 2^53: exact as an f64; the scale is a power of two in the normal range.
    let mant = (mant + u128::from(up)) as f64;
    Some(mant * pow2(exp2 + drop as i32))
}

/// `2^k` for a `k` of a normal double.
fn pow2(k: i32) -> f64 {
    f64::from_bits(((k + 1023) as u64) << 52)
}

/// The eight bytes at `i` as the value of eight decimal digits, if they are ASCII digits
/// (all eight at once in a `u64`, little-endian: the first digit in the lowest byte).
#[inline]
fn eight_digits(b: &[u8], i: usize) -> Option<u64> {
    let chunk: [u8; 8] = b.get(i..i.checked_add(8)?)?.try_into().ok()?;
    let v = u64::from_le_bytes(chunk);
    const HIGH: u64 = 0xF0F0_F0F0_F0F0_F0F0;
    const ZEROS: u64 = 0x3030_3030_3030_3030;
    // Each byte in 0x30..=0x39: high nibble 3, and still 3 after adding 6.
    if v & HIGH != ZEROS || v.wrapping_add(0x0606_0606_0606_0606) & HIGH != ZEROS {
        return None;
    }
    let v = v - ZEROS;
    // Pairs, then fours, then the eight (each step a multiply-add of neighbours).
    let v = v.wrapping_mul(10).wrapping_add(v >> 8);
    let lo = (v & 0x0000_00FF_0000_00FF).wrapping_mul(100 + (1_000_000 << 32));
    let hi = ((v >> 16) & 0x0000_00FF_0000_00FF).wrapping_mul(1 + (10_000 << 32));
    Some(lo.wrapping_add(hi) >> 32)
}

#[cfg(test)]
mod tests {
    use super::*;
    use rand::{Rng, SeedableRng};
    use rand_chacha::ChaCha8Rng;

    /// The integer rounding agrees with `str::parse` (correctly rounded) everywhere it answers:
    /// random significands of every size, every exponent it takes, ties and near-ties.
    #[test]
    fn exact_decimal_rounds_as_parse() {
        let mut r = ChaCha8Rng::seed_from_u64(1412);
        let mut answered = 0;
        for k in 0..300_000u64 {
            let m: u64 = match k % 4 {
                0 => r.gen(),
                1 => r.gen_range(1..1u64 << 54),
                // Halfway cases between doubles (m = odd * 2^j around 2^54..2^64).
                2 => (r.gen_range(1u64 << 53..1u64 << 54) | 1) << r.gen_range(1..10),
                _ => r.gen_range(1..10_000_000_000_000_000_000),
            };
            let e = r.gen_range(-24..24);
            let want: f64 = format!("{m}e{e}").parse().unwrap();
            if let Some(v) = exact_decimal(m, e) {
                assert_eq!(v.to_bits(), want.to_bits(), "{m}e{e}");
                answered += 1;
            } else {
                assert!(!(-20..=19).contains(&e), "{m}e{e}");
            }
        }
        assert!(answered > 200_000, "{answered}");
    }

    #[test]
    fn eight_digits_at_once() {
        assert_eq!(eight_digits(b"12345678", 0), Some(12_345_678));
        assert_eq!(eight_digits(b"x00000009", 1), Some(9));
        assert_eq!(eight_digits(b"99999999", 0), Some(99_999_999));
        assert_eq!(eight_digits(b"1234567", 0), None);
        for bad in [b"1234:678", b"1234/678", b"1234e678", b"\xff2345678"] {
            assert_eq!(eight_digits(bad, 0), None);
        }
    }

    /// Numbers of every form JSON allows (and some it does not): each decoded as serde_json
    /// decodes it, or left to serde.
    #[test]
    fn numbers_as_serde_json_reads_them() {
        let mut r = ChaCha8Rng::seed_from_u64(14);
        let mut tokens: Vec<String> = [
            "0",
            "-0",
            "0.0",
            "-0.0",
            "1",
            "-1",
            "1e400",
            "-1e400",
            "1e-400",
            "4.9e-324",
            "2.2250738585072011e-308",
            "1.7976931348623157e308",
            "1.7976931348623159e308",
            "9007199254740993",
            "18446744073709551615",
            "18446744073709551616",
            "123456789012345678",
            "1234567890123456789",
            "-9223372036854775808",
            "01",
            "1.",
            ".5",
            "+1",
            "1e",
            "1e+",
            "1E5",
            "1e-5",
            "0.1",
            "inf",
            "NaN",
            "1_0",
            "0x10",
            "--1",
            "1.5e3",
            "2.5E-3",
        ]
        .iter()
        .map(|s| s.to_string())
        .collect();
        for _ in 0..20_000 {
            let v: f64 = match r.gen_range(0..4) {
                0 => r.gen_range(-1e3..1e3),
                1 => f64::from_bits(r.gen()),
                2 => r.gen_range(-1.0..1.0) * 10f64.powi(r.gen_range(-330..310)),
                _ => r.gen_range(-1e6..1e6f64).round(),
            };
            tokens.push(format!("{v}"));
            tokens.push(format!("{v:e}"));
            tokens.push(format!("{v:.25e}"));
            let digits: String = (0..r.gen_range(1..40))
                .map(|_| char::from(b'0' + r.gen_range(0..10u8)))
                .collect();
            tokens.push(format!(
                "{}.{digits}e{}",
                r.gen_range(1..10),
                r.gen_range(-320..310)
            ));
            tokens.push(format!("1{digits}"));
            let sig: u64 = r.gen_range(1u64 << 53..u64::MAX / 10);
            let sig = sig.to_string();
            let cut = r.gen_range(0..sig.len());
            tokens.push(format!("{}.{}", &sig[..cut.max(1)], &sig[cut.max(1)..]));
            tokens.push(format!("0.{}{sig}", "0".repeat(r.gen_range(0..4))));
            tokens.push(format!("{sig}e{}", r.gen_range(-45..25)));
            tokens.push(format!(
                "-{}e-{}",
                &sig[..17.min(sig.len())],
                r.gen_range(0..22)
            ));
        }
        for t in &tokens {
            let text =
                format!(r#"{{"goal": {{"x": [{t}]}}, "limits": {{"ignore_upper": [{t}]}}}}"#);
            let serde = serde_json::from_str::<MissionFile>(&text).ok();
            if let Some(fast) = decode(&text) {
                let serde = serde.unwrap_or_else(|| panic!("{t}: serde refuses it"));
                let (a, b) = (&fast.goal.x.as_ref().unwrap()[0], &serde.goal.x.unwrap()[0]);
                assert_eq!(a.to_bits(), b.to_bits(), "{t}");
                assert_eq!(fast.limits, serde.limits, "{t}");
            }
            let float = format!(r#"{{"goal": {{"x": [{t}]}}}}"#);
            let serde = serde_json::from_str::<MissionFile>(&float).ok();
            match (decode(&float), serde) {
                (Some(a), Some(b)) => {
                    let (a, b) = (a.goal.x.unwrap()[0], b.goal.x.unwrap()[0]);
                    assert_eq!(a.to_bits(), b.to_bits(), "{t}");
                }
                (Some(_), None) => panic!("{t}: serde refuses it"),
                // Only the integers beyond 18 digits are left to serde among valid numbers.
                (None, Some(_)) => assert!(t.len() > 18, "{t}: left to serde"),
                (None, None) => {}
            }
        }
    }
}
