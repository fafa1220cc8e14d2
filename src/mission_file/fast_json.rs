//! The common JSON mission decoded straight from its bytes, without serde: one pass over the
//! text, numbers converted in place (the short ones such as `2.0` by Clinger's fast path, the
//! rest by `fast_float2`, all correctly rounded like serde_json's `float_roundtrip`; JSON's
//! grammar and serde's integers checked here), no intermediate value; in a batch, into one
//! reused [`MissionFile`] whose lists are kept from mission to mission ([`Spare`]). It accepts only what it can prove serde_json
//! decodes to the same [`MissionFile`] (and `plain_shapes` passes): plain keys of the schema
//! without escapes, each once; strings without escapes; numbers in JSON's grammar; no
//! `null`; no `waypoints`. Anything else gives `None`, and the caller takes serde's way,
//! which answers (and words every error) as before.

use super::schema::{
    DegreesName, LimitsFile, MissionFile, ModelName, ObjectiveSpec, StateFile, VehicleFile,
};

/// The mission in `text`, or `None` where serde's decoding must decide. What it decodes is
/// ASCII (every byte outside a string is JSON's, every string a key or a name of the schema),
/// so `text` need not be known as UTF-8 first.
pub(super) fn decode(text: &[u8]) -> Option<MissionFile> {
    let mut file = empty();
    decode_into(text, &mut Spare::default(), &mut file)?;
    Some(file)
}

/// A mission file with nothing in it (`goal` empty): where [`decode_into`] decodes.
pub(super) fn empty() -> MissionFile {
    MissionFile {
        degrees: None,
        model: None,
        objective: None,
        horizon: None,
        vehicle: None,
        start: None,
        waypoints: None,
        goal: StateFile::default(),
        limits: None,
    }
}

/// [`decode`] into `file` (as [`empty`] or [`Spare::recycle`] left it; after `None`, partly
/// filled), its lists of numbers taken from `spare` (where [`Spare::recycle`] put those of
/// the missions before): a batch's missions then decode without allocating or moving.
pub(super) fn decode_into(text: &[u8], spare: &mut Spare, file: &mut MissionFile) -> Option<()> {
    let mut p = Parser {
        b: text,
        i: 0,
        spare,
    };
    p.mission(file)?;
    p.ws();
    (p.i == p.b.len()).then_some(())
}

/// Emptied lists of numbers kept for the next mission: at most [`Spare::LISTS`], each of a
/// capacity of at most [`Spare::CAPACITY`] (what a mission's lists hold), so that the
/// memory kept stays small whatever a line held.
#[derive(Default)]
pub(super) struct Spare {
    lists: Vec<Vec<f64>>,
}

impl Spare {
    /// Lists kept at most: a mission without waypoints has at most 11 lists of numbers.
    const LISTS: usize = 16;
    /// The largest capacity kept (a state's list holds up to 5 numbers, `drag` 6).
    const CAPACITY: usize = 8;

    /// An empty list, kept or new.
    fn take(&mut self) -> Vec<f64> {
        self.lists
            .pop()
            .unwrap_or_else(|| Vec::with_capacity(Self::CAPACITY))
    }

    fn keep(&mut self, list: Option<Vec<f64>>) {
        if let Some(mut l) = list {
            if l.capacity() <= Self::CAPACITY && self.lists.len() < Self::LISTS {
                l.clear();
                self.lists.push(l);
            }
        }
    }

    fn keep_state(&mut self, s: &mut StateFile) {
        for l in [&mut s.x, &mut s.y, &mut s.z, &mut s.yaw] {
            self.keep(l.take());
        }
        s.duration = None;
    }

    /// Keeps the lists of numbers of `file` (decoded or not) for the next mission and leaves
    /// `file` as [`empty`].
    pub(super) fn recycle(&mut self, file: &mut MissionFile) {
        if let Some(mut v) = file.vehicle.take() {
            self.keep(v.inertia.take());
            self.keep(v.drag.take());
        }
        if let Some(mut s) = file.start.take() {
            self.keep_state(&mut s);
        }
        for mut w in file.waypoints.take().into_iter().flatten() {
            self.keep_state(&mut w);
        }
        self.keep_state(&mut file.goal);
        if let Some(mut l) = file.limits.take() {
            self.keep(l.loss.take());
        }
        // The lists were taken above; the rest holds no allocation.
        file.degrees = None;
        file.model = None;
        file.objective = None;
        file.horizon = None;
    }
}

struct Parser<'a, 's> {
    b: &'a [u8],
    i: usize,
    spare: &'s mut Spare,
}

/// A JSON number token: its bytes, and whether it is an integer (no fraction, no exponent).
struct Number<'a> {
    text: &'a [u8],
    integer: bool,
}

impl<'a> Parser<'a, '_> {
    #[inline]
    fn ws(&mut self) {
        while let Some(&c) = self.b.get(self.i) {
            // (Every byte of JSON's whitespace is at most a space: one test for the others.)
            if c <= b' ' && matches!(c, b' ' | b'\t' | b'\n' | b'\r') {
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
        // Eight bytes at a time up to the first that ends the string or refuses it.
        while let Some(&w) = self.b.get(self.i..).and_then(|r| r.first_chunk::<8>()) {
            let stop = string_stops(u64::from_le_bytes(w));
            if stop != 0 {
                self.i += (stop.trailing_zeros() / 8) as usize;
                break;
            }
            self.i += 8;
        }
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
    #[inline]
    fn number(&mut self) -> Option<Number<'a>> {
        self.ws();
        let b = self.b;
        let start = self.i;
        let int = start + usize::from(b.get(start) == Some(&b'-'));
        let mut i = digits(b, int);
        // At least one digit, and no leading zero.
        if i == int || (b[int] == b'0' && i > int + 1) {
            return None;
        }
        let mut integer = true;
        if b.get(i) == Some(&b'.') {
            let frac = i + 1;
            i = digits(b, frac);
            if i == frac {
                return None;
            }
            integer = false;
        }
        if let Some(b'e' | b'E') = b.get(i) {
            let mut exp = i + 1;
            if let Some(b'+' | b'-') = b.get(exp) {
                exp += 1;
            }
            i = digits(b, exp);
            if i == exp {
                return None;
            }
            integer = false;
        }
        self.i = i;
        Some(Number {
            text: &b[start..i],
            integer,
        })
    }

    /// An integer token's sign and digits as a `u64` (at most 18 digits: no overflow).
    fn significand(token: &[u8]) -> Option<(bool, u64)> {
        let (negative, digits) = match token.strip_prefix(b"-") {
            Some(d) => (true, d),
            None => (false, token),
        };
        if digits.len() > 18 {
            return None;
        }
        let mut v = 0u64;
        for &c in digits {
            v = v * 10 + u64::from(c - b'0');
        }
        Some((negative, v))
    }

    /// A number as serde_json gives an `f64`: a short one ([`Parser::short`]) by Clinger's
    /// fast path, an integer token through `u64` or `i64` (`-0` as `-0.0`; more than 18
    /// digits left to serde), any other correctly rounded (by `fast_float2`); out of range
    /// (infinite) is serde's error.
    ///
    /// The crate reads the longest number of its own grammar, `[+-]? [0-9]* (. [0-9]*)?
    /// ([eE] [+-]? [0-9]+)?` with at least one digit (or `inf`, `nan`), and converts it in
    /// the same pass; what JSON asks beyond that is checked here on the token it took: no
    /// sign but `-`, a digit first, no leading zero, a digit after the point. (Its exponent
    /// is JSON's; a token that stops short of JSON's, `1e`, leaves a byte that no list or
    /// object takes.)
    fn f64(&mut self) -> Option<f64> {
        self.ws();
        match self.short() {
            Some(v) => Some(v),
            None => self.long_f64(),
        }
    }

    /// Most of a mission's numbers, `[-]D.D`, `[-]D.DD` and `[-]DD.D` (`2.0`, `0.25`, `9.8`),
    /// consumed, by Clinger's fast path: their digits as an integer `m` and `10^k` (`k`
    /// digits after the point) are exact, so `m / 10^k` is correctly rounded, the value
    /// [`Parser::long_f64`] gives. A few byte tests tell the shape, so that a longer token
    /// (`None`, nothing consumed) loses little.
    #[inline(always)]
    fn short(&mut self) -> Option<f64> {
        let b = self.b.get(self.i..)?;
        let (negative, t) = match b.split_first() {
            Some((b'-', t)) => (true, t),
            _ => (false, b),
        };
        let digit = |k: usize| t.get(k).map(|c| c.wrapping_sub(b'0')).filter(|d| *d <= 9);
        let d0 = u32::from(digit(0)?);
        let (m, k, len) = if t.get(1) == Some(&b'.') {
            let d2 = u32::from(digit(2)?);
            match digit(3) {
                None => (d0 * 10 + d2, 1, 3),
                Some(d3) => (d0 * 100 + d2 * 10 + u32::from(d3), 2, 4),
            }
        } else if d0 != 0 && t.get(2) == Some(&b'.') {
            let (d1, d3) = (u32::from(digit(1)?), u32::from(digit(3)?));
            (d0 * 100 + d1 * 10 + d3, 1, 4)
        } else {
            return None;
        };
        // The token ends there (a byte that would continue it: the general way).
        if matches!(t.get(len), Some(b'0'..=b'9' | b'.' | b'e' | b'E')) {
            return None;
        }
        self.i += usize::from(negative) + len;
        let v = f64::from(m) / if k == 1 { 10.0 } else { 100.0 };
        Some(if negative { -v } else { v })
    }

    /// [`Parser::f64`] of a token that is not short: converted by `fast_float2`.
    #[inline(never)]
    fn long_f64(&mut self) -> Option<f64> {
        let rest = self.b.get(self.i..)?;
        let (v, len) = fast_float2::parse_partial::<f64, _>(rest).ok()?;
        let token = rest.get(..len)?;
        let int = usize::from(token.first() == Some(&b'-'));
        let end = digits(token, int);
        if end == int || (token[int] == b'0' && end > int + 1) {
            return None;
        }
        self.i += len;
        match token.get(end) {
            None => {
                return Some(match Self::significand(token)? {
                    (false, m) => m as f64,
                    (true, 0) => -0.0,
                    (true, m) => -(m as i64) as f64,
                })
            }
            Some(b'.') if !token.get(end + 1).is_some_and(u8::is_ascii_digit) => return None,
            _ => {}
        }
        v.is_finite().then_some(v)
    }

    /// An integer token as serde_json gives an `i64`.
    fn i64(&mut self) -> Option<i64> {
        let n = self.number()?;
        if !n.integer {
            return None;
        }
        match Self::significand(n.text)? {
            // `-0` is a float to serde_json: refused as an i64.
            (true, 0) => None,
            (true, v) => Some(-(v as i64)),
            (false, v) => Some(v as i64),
        }
    }

    /// A list of `item`s, into `out` (empty).
    fn list<T>(
        &mut self,
        mut out: Vec<T>,
        mut item: impl FnMut(&mut Self) -> Option<T>,
    ) -> Option<Vec<T>> {
        self.eat(b'[')?;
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
        let out = self.spare.take();
        self.list(out, Self::f64)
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

    fn state(&mut self, s: &mut StateFile) -> Option<()> {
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
        })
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
                    l.ignore_upper = Some(p.list(Vec::new(), Self::i64)?);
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

    fn mission(&mut self, m: &mut MissionFile) -> Option<()> {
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
                    p.state(m.start.insert(StateFile::default()))?;
                    32
                }
                b"goal" => {
                    p.state(&mut m.goal)?;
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
        goal.then_some(())
    }
}

/// The high bit of the lowest byte of `w` (little-endian) that is `"`, `\` or below
/// `0x20` (a byte [`Parser::string`] stops at) is set, and no bit below it: each test
/// `(x - 0x01..) & !x & 0x80..` marks its lowest match exactly (a borrow only runs upwards).
#[inline(always)]
fn string_stops(w: u64) -> u64 {
    const ONES: u64 = 0x0101_0101_0101_0101;
    const HIGH: u64 = 0x8080_8080_8080_8080;
    let zero = |x: u64| x.wrapping_sub(ONES) & !x & HIGH;
    let quote = zero(w ^ (ONES * u64::from(b'"')));
    let backslash = zero(w ^ (ONES * u64::from(b'\\')));
    let control = w.wrapping_sub(ONES * 0x20) & !w & HIGH;
    quote | backslash | control
}

/// The end of the ASCII digits from `i` on.
#[inline]
fn digits(b: &[u8], mut i: usize) -> usize {
    while b.get(i).is_some_and(u8::is_ascii_digit) {
        i += 1;
    }
    i
}

#[cfg(test)]
mod tests {
    use super::*;
    use rand::{Rng, SeedableRng};
    use rand_chacha::ChaCha8Rng;

    /// The conversion agrees with `str::parse` (correctly rounded) on the tokens of 17-19
    /// digit significands that were once rounded here by hand, and on shorter ones: random
    /// significands of every size, exponents around the fast path's, ties and near-ties.
    #[test]
    fn conversion_rounds_as_parse() {
        let mut r = ChaCha8Rng::seed_from_u64(1412);
        for k in 0..300_000u64 {
            let m: u64 = match k % 4 {
                0 => r.gen(),
                1 => r.gen_range(1..1u64 << 54),
                // Halfway cases between doubles (m = odd * 2^j around 2^54..2^64).
                2 => (r.gen_range(1u64 << 53..1u64 << 54) | 1) << r.gen_range(1..10),
                _ => r.gen_range(1..10_000_000_000_000_000_000),
            };
            let e = r.gen_range(-24..24);
            let token = format!("{m}e{e}");
            let want: f64 = token.parse().unwrap();
            let mut p = Parser {
                b: token.as_bytes(),
                i: 0,
                spare: &mut Spare::default(),
            };
            let v = p.f64().unwrap_or_else(|| panic!("{token}: not answered"));
            assert_eq!(v.to_bits(), want.to_bits(), "{token}");
            assert_eq!(p.i, token.len(), "{token}");
        }
    }

    /// What the decoder takes is ASCII, so a batch may give it bytes not yet known as UTF-8:
    /// a non-ASCII byte anywhere (in a key, a name, a number's place, whitespace; invalid
    /// UTF-8 or not) leaves the text to serde's way.
    #[test]
    fn only_ascii_is_decoded() {
        let base =
            r#"{"degrees":"5/9","model":"hover","goal":{"x":[1.5]},"limits":{"margin":0.1}}"#;
        assert!(decode(base.as_bytes()).is_some());
        for (at, c) in [
            (13, '\u{e9}'),
            (5, '\u{e9}'),
            (40, '\u{a0}'),
            (0, '\u{feff}'),
            (base.len(), '\u{2003}'),
        ] {
            let mut t = base.to_string();
            t.insert(at, c);
            assert!(decode(t.as_bytes()).is_none(), "{t}");
        }
        for at in 0..base.len() {
            for b in [0x80u8, 0xc3, 0xff] {
                let mut t = base.as_bytes().to_vec();
                t.insert(at, b);
                assert!(decode(&t).is_none(), "{at} {b:#x}");
            }
        }
    }

    /// A string's end is found wherever it falls among the eight bytes read at a time: each
    /// byte inserted at every place of a mission's text, decoded as serde_json decodes it or
    /// left to serde. (A backslash or a control byte the scan let through would only make a
    /// key or name unknown: also left to serde.)
    #[test]
    fn strings_end_where_serde_json_s_end() {
        let base = r#"{"degrees":"5/9","model":"small-angle","objective":"energy","goal":{"yaw":[1.5]},"limits":{"ignore_upper":[3]},"vehicle":{"yaw_moment":2.0}}"#;
        let whole = decode(base.as_bytes()).expect("decoded");
        assert_eq!(Some(whole), serde_json::from_str::<MissionFile>(base).ok());
        let mut decoded = 0;
        for at in 0..=base.len() {
            for b in [0x00u8, 0x1f, b'"', b'\\', 0x20, 0x7f, b'a', b'/'] {
                let mut t = base.as_bytes().to_vec();
                t.insert(at, b);
                if let Some(fast) = decode(&t) {
                    let serde = std::str::from_utf8(&t)
                        .ok()
                        .and_then(|t| serde_json::from_str::<MissionFile>(t).ok());
                    assert_eq!(Some(fast), serde, "{at} {b:#x}");
                    decoded += 1;
                }
            }
        }
        // Whitespace between tokens is still decoded.
        assert!(decoded > 20, "{decoded}");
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
            "1.e5",
            "-.5",
            "-",
            "-inf",
            "+inf",
            "infinity",
            "nan",
            "1.5e",
            "1e+5",
            "0e0",
            "-0e-0",
            "00",
            "-01",
            "0.",
            "1.5.3",
            "1ee5",
            "1e5.5",
            "-0.0e+00",
            "12345678901234567890.5",
            "0.000000000000000000000000000001",
            "1.00000000000000011102230246251565404236316680908203125",
            "1.00000000000000011102230246251565404236316680908203124",
            "2.4703282292062327208828439643411068618252990130716238221279284125033775364e-324",
        ]
        .iter()
        .map(|s| s.to_string())
        .collect();
        // Every short shape (`D.D`, `D.DD`, `DD.D`, signed or not) and its neighbours: one
        // digit more, a leading zero, an exponent, a second point.
        for a in 0..100 {
            for c in 0..10 {
                for t in [
                    format!("{}.{c}", a / 10),
                    format!("{}.{}{c}", a / 10, a % 10),
                    format!("{a}.{c}"),
                    format!("{a:02}.{c}"),
                    format!("{}.{}{c}5", a / 10, a % 10),
                    format!("{a}.{c}e1"),
                    format!("{}.{c}E-2", a / 10),
                    format!("{a}.{c}.5"),
                    format!("{a}{c}.{c}"),
                ] {
                    tokens.push(format!("-{t}"));
                    tokens.push(t);
                }
            }
        }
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
            if let Some(fast) = decode(text.as_bytes()) {
                let serde = serde.unwrap_or_else(|| panic!("{t}: serde refuses it"));
                let (a, b) = (&fast.goal.x.as_ref().unwrap()[0], &serde.goal.x.unwrap()[0]);
                assert_eq!(a.to_bits(), b.to_bits(), "{t}");
                assert_eq!(fast.limits, serde.limits, "{t}");
            }
            let float = format!(r#"{{"goal": {{"x": [{t}]}}}}"#);
            let serde = serde_json::from_str::<MissionFile>(&float).ok();
            match (decode(float.as_bytes()), serde) {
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
