//! Real roots in `[0, 1]` by Bernstein subdivision: the run-time half of the generated
//! `bern{n}` modules (planner-gen/src/bernstein.rs), which supply what depends on the degree:
//! the basis change table and the straight-line de Casteljau halving.
//!
//! Method: the Bernstein coefficients on `[0, 1]`; a cell whose coefficients have no sign
//! variation holds no root; exactly one variation, exactly one root (Descartes' rule in the
//! Bernstein basis), found by at most [`NEWTON_STEPS`] bracketed Newton steps on the power
//! form, started where the control polygon crosses zero; two or more, the cell is halved, down
//! to [`DEPTH`] levels. A zero at a halving point is recorded. A cell still holding two or
//! more variations at depth [`DEPTH`] (roots closer than `2^-DEPTH`, or a multiple root) gives
//! one Newton candidate and is reported in [`Roots::unresolved_hi`], so that callers can stay
//! conservative.
//!
//! Bounded time with loops of constant trip counts: the cells are visited depth first, the
//! left half before the right one (the order of the roots found), from a stack holding at
//! most one waiting right half per level, and the loop over cells is bounded by the
//! `2^(DEPTH + 1) - 1` cells of the complete tree. In exact arithmetic the variations of the
//! two halves never exceed the parent's, so at most `n / 2` cells per level are halved and at
//! most `n` cells are solved. No allocation, no panics.

/// Depth of the de Casteljau halving: cells of width `2^-DEPTH` at the deepest level.
pub const DEPTH: usize = 10;
/// Bracketed Newton steps per isolated root (Newton inside the bracket, else bisection; the
/// remaining steps are skipped once a step moves less than 4 ulp, or once two Newton steps in
/// a row predict the next one below an ulp).
pub const NEWTON_STEPS: usize = 24;
/// Every cell of the complete subdivision tree: the bound of the loop over cells.
const CELLS: usize = (1 << (DEPTH + 1)) - 1;

/// Roots found, in no particular order (`CAP = 2 n` for degree `n`).
#[derive(Clone, Copy, Debug)]
pub struct Roots<const CAP: usize> {
    /// `r[..len]` are the roots (and candidates of unresolved cells).
    pub r: [f64; CAP],
    /// Number of entries in use.
    pub len: usize,
    /// Right end of the rightmost cell left with two or more sign variations at the deepest
    /// level (`-1` if none): roots may hide anywhere in such a cell.
    pub unresolved_hi: f64,
}

impl<const CAP: usize> Roots<CAP> {
    #[inline(always)]
    fn push(&mut self, x: f64) {
        if let Some(slot) = self.r.get_mut(self.len) {
            *slot = x;
            self.len += 1;
        }
    }
}

/// Bernstein coefficients on [0, 1] of the power-form polynomial `a`:
/// `b[j] = a[0] + sum_{k=1}^{j} table[j][k] a[k]` (`table[j][k] = binom(j, k) / binom(n, k)`),
/// summed left to right.
#[inline]
pub fn to_bernstein<const N1: usize>(a: &[f64; N1], table: &[[f64; N1]; N1]) -> [f64; N1] {
    let mut b = [0.0f64; N1];
    for (j, (bj, row)) in b.iter_mut().zip(table.iter()).enumerate() {
        let mut acc = a[0];
        for (&c, &x) in row[1..=j].iter().zip(&a[1..=j]) {
            acc += c * x;
        }
        *bj = acc;
    }
    b
}

/// Bit `k` set where `b[k] > 0`, and whether some `b[k] == 0` (the generated degrees have at
/// most 32 coefficients).
#[inline(always)]
fn sign_masks<const N1: usize>(b: &[f64; N1]) -> (u32, bool) {
    const { assert!(N1 >= 1 && N1 <= 32) };
    // `x > 0.0` is the complement of `x`'s sign bit for every `x` but zeros and NaN (a
    // shift and an `or` a coefficient, no compare-and-set); where one occurs, the
    // comparisons themselves.
    let mut neg = 0u32;
    let mut odd = false;
    for (k, &x) in b.iter().enumerate() {
        neg |= ((x.to_bits() >> 63) as u32) << k;
        odd |= x == 0.0 || x.is_nan();
    }
    let pos = !neg & (u32::MAX >> (32 - N1));
    if odd {
        // (A zero or a NaN: the comparisons themselves.)
        let mut pos = 0u32;
        for (k, &x) in b.iter().enumerate() {
            pos |= u32::from(x > 0.0) << k;
        }
        return (pos, b.iter().any(|&x| x == 0.0));
    }
    (pos, false)
}

/// Bit `k` set where `b[k]` and `b[k + 1]` differ in sign, from [`sign_masks`]'s `pos` of a
/// `b` without zeros.
#[inline(always)]
fn changes<const N1: usize>(pos: u32) -> u32 {
    (pos ^ (pos >> 1)) & ((1u32 << (N1 - 1)) - 1)
}

/// Sign variations of `b` (zeros skipped) and whether the first nonzero is positive, given
/// its [`sign_masks`].
#[inline(always)]
fn variations<const N1: usize>(b: &[f64; N1], (pos, zero): (u32, bool)) -> (u32, bool) {
    // No zero (the usual case): neighbours compared in the mask.
    if !zero {
        return (changes::<N1>(pos).count_ones(), pos & 1 != 0);
    }
    let mut v = 0u32;
    let mut last = 0.0f64;
    let mut first_pos = false;
    for &x in b {
        if x != 0.0 {
            if last != 0.0 && ((x > 0.0) != (last > 0.0)) {
                v += 1;
            }
            if last == 0.0 {
                first_pos = x > 0.0;
            }
            last = x;
        }
    }
    (v, first_pos)
}

/// `(p(x), p'(x))` by Horner.
#[inline(always)]
fn fd<const N1: usize>(a: &[f64; N1], x: f64) -> (f64, f64) {
    let mut c = a.iter().rev();
    let mut f = c.next().copied().unwrap_or(0.0);
    let mut d = 0.0f64;
    for &ak in c {
        d = d * x + f;
        f = f * x + ak;
    }
    (f, d)
}

/// Where the control polygon of `b` crosses zero (its last sign change, zeros skipped), in
/// units of the coefficients' index (`n / 2` if it does not): Newton's start in [`solve`],
/// usually close to the root. `masks` are `b`'s [`sign_masks`].
#[inline(always)]
fn crossing<const N1: usize>(b: &[f64; N1], (pos, zero): (u32, bool)) -> f64 {
    let mut t = 0.5 * N1.saturating_sub(1) as f64;
    if !zero {
        // No zero (the usual case): the last neighbours of opposite signs, from the masks
        // (`t` as below, with `k - last_i = 1`).
        let c = changes::<N1>(pos);
        if c != 0 {
            let k = (31 - c.leading_zeros()) as usize;
            if let (Some(&lb), Some(&c)) = (b.get(k), b.get(k + 1)) {
                t = k as f64 + lb / (lb - c);
            }
        }
        return t;
    }
    let mut last_i = -1.0f64;
    let mut last_b = 0.0f64;
    for (k, &c) in b.iter().enumerate() {
        if c != 0.0 {
            let k = k as f64;
            if last_i >= 0.0 && ((c > 0.0) != (last_b > 0.0)) {
                t = last_i + (k - last_i) * (last_b / (last_b - c));
            }
            last_i = k;
            last_b = c;
        }
    }
    t
}

/// Bracketed Newton in `[lo, hi]` on the power form `a` of degree `n`, started at `t / n` of
/// the cell ([`crossing`] of its Bernstein coefficients), where the polynomial has the sign
/// `pos_at_lo` just right of `lo` (Horner unrolled for the degree: the hot loop under (5)).
#[inline(never)]
fn solve<const N1: usize>(a: &[f64; N1], t: f64, lo: f64, hi: f64, pos_at_lo: bool) -> f64 {
    let n = N1.saturating_sub(1) as f64;
    let (mut lo, mut hi) = (lo, hi);
    let x = lo + (hi - lo) * (t / n);
    let mut x = if x > lo && x < hi { x } else { 0.5 * (lo + hi) };
    // The last Newton step's length (0 after a bisection: no convergence seen).
    let mut last = 0.0f64;
    for _ in 0..NEWTON_STEPS {
        let (f, d) = fd(a, x);
        if f == 0.0 {
            break;
        }
        if (f > 0.0) == pos_at_lo {
            lo = x;
        } else {
            hi = x;
        }
        let step = f / d;
        let len = libm::fabs(step);
        if len <= 4.0 * f64::EPSILON * libm::fabs(x) || hi - lo <= 4.0 * f64::EPSILON {
            break;
        }
        let xn = x - step;
        // Newton inside the bracket, else bisection of the bracket.
        if xn > lo && xn < hi {
            x = xn;
            // Converging as Newton does (`e' = K e^2`, `K` about `len / last^2`), this step
            // leaves `len^3 / last^2`: below an ulp of `x`, no step is left to take.
            if len * len * len <= f64::EPSILON * libm::fabs(x) * (last * last) {
                break;
            }
            last = len;
        } else {
            x = 0.5 * (lo + hi);
            last = 0.0;
        }
    }
    x
}

/// A cell still to visit: its Bernstein coefficients, its ends and its level.
#[derive(Clone, Copy)]
struct Cell<const N1: usize> {
    b: [f64; N1],
    lo: f64,
    hi: f64,
    level: usize,
}

/// Every real root in [0, 1] of `a[0] + a[1] x + ... + a[n] x^n` (`N1 = n + 1`), given the
/// degree's basis change `table` (see [`to_bernstein`]) and its de Casteljau halving `split`
/// at 1/2 (see the module).
#[inline(always)]
pub fn unit_roots<const N1: usize, const CAP: usize>(
    a: &[f64; N1],
    table: &[[f64; N1]; N1],
    split: impl Fn(&[f64; N1]) -> ([f64; N1], [f64; N1]),
) -> Roots<CAP> {
    let mut out = Roots {
        r: [0.0; CAP],
        len: 0,
        unresolved_hi: -1.0,
    };
    let whole = Cell {
        b: to_bernstein(a, table),
        lo: 0.0,
        hi: 1.0,
        level: 0,
    };
    // Depth first, left halves first: at most one right half waits per level.
    let mut stack = [whole; DEPTH + 1];
    let mut len = 1usize;
    for _ in 0..CELLS {
        // The cell on top, read in place (not copied out: the stack is the frame's bulk).
        let Some(c) = len.checked_sub(1).and_then(|i| stack.get(i)) else {
            break;
        };
        let (lo, hi, at_depth) = (c.lo, c.hi, c.level);
        len -= 1;
        let masks = sign_masks(&c.b);
        let (v, pos) = variations(&c.b, masks);
        if v == 0 {
            continue;
        }
        if v == 1 || at_depth == DEPTH {
            out.push(solve(a, crossing(&c.b, masks), lo, hi, pos));
            if v > 1 && hi > out.unresolved_hi {
                out.unresolved_hi = hi;
            }
            continue;
        }
        let (l, r) = split(&c.b);
        let mid = 0.5 * (lo + hi);
        if l.last().is_some_and(|&x| x == 0.0) {
            out.push(mid);
        }
        let level = at_depth + 1;
        // The right half waits, the left one is next (each written into its slot: no copies
        // of the cells on the stack besides the stack itself).
        if let Some(slot) = stack.get_mut(len) {
            *slot = Cell {
                b: r,
                lo: mid,
                hi,
                level,
            };
            len += 1;
        }
        if let Some(slot) = stack.get_mut(len) {
            *slot = Cell {
                b: l,
                lo,
                hi: mid,
                level,
            };
            len += 1;
        }
    }
    out
}

#[cfg(test)]
mod tests {
    use crate::generated::bern8;
    use crate::poly::test_util::{from_roots, ref_roots, Lcg};

    /// The sign masks are their definition (`x > 0.0` bit by bit, and whether some `x ==
    /// 0.0`), whether they come from the sign bits or not: cells of ordinary coefficients of
    /// random signs and sizes, and cells with zeros and NaN of both signs, infinities and
    /// subnormals among them. Where a cell has no zero and no NaN, the masks' variations and
    /// crossing are those of the general loops (which skip zeros, and hold for any
    /// coefficients). For every generated degree (5, 8 and 14: the mask's width is the
    /// degree's).
    #[test]
    fn masks_are_their_definition_and_count_as_the_general_loops() {
        fn check<const N1: usize>(rng: &mut Lcg) {
            use super::{crossing, sign_masks, variations};
            let special = [
                0.0,
                -0.0,
                f64::NAN,
                -f64::NAN,
                f64::INFINITY,
                f64::NEG_INFINITY,
                f64::MIN_POSITIVE / 4.0,
                -f64::MIN_POSITIVE / 4.0,
            ];
            for cell in 0..40_000 {
                let mut b = [0.0f64; N1];
                for x in b.iter_mut() {
                    let u = rng.next();
                    *x = if cell % 2 == 1 && u < 0.1 {
                        special[(80.0 * u) as usize & 7]
                    } else {
                        (rng.next() - 0.5) * 10f64.powi((8.0 * rng.next()) as i32 - 4)
                    };
                }
                let mut pos = 0u32;
                for (k, &x) in b.iter().enumerate() {
                    pos |= u32::from(x > 0.0) << k;
                }
                let zero = b.iter().any(|&x| x == 0.0);
                assert_eq!(sign_masks(&b), (pos, zero), "{b:?}");
                if zero || b.iter().any(|x| x.is_nan()) {
                    continue;
                }
                let general = (pos, true);
                assert_eq!(
                    variations(&b, (pos, zero)),
                    variations(&b, general),
                    "{b:?}"
                );
                assert_eq!(
                    crossing(&b, (pos, zero)).to_bits(),
                    crossing(&b, general).to_bits(),
                    "{b:?}"
                );
            }
        }
        let mut rng = Lcg(7);
        check::<6>(&mut rng);
        check::<9>(&mut rng);
        check::<15>(&mut rng);
    }

    /// Every root in [0, 1] of random octics with separated simple roots is found, each as
    /// close to the bisection reference (to the last ulp, on the same Horner evaluation) as
    /// the evaluation's rounding allows: Newton's early stop takes no root short of it.
    #[test]
    fn roots_are_found_to_the_rounding_of_the_evaluation() {
        let mut rng = Lcg(2012);
        let mut checked = 0;
        for _ in 0..20_000 {
            // Roots spread over [-0.5, 1.5], at least 0.02 apart; a random scale.
            let mut r = [0.0f64; 8];
            for x in r.iter_mut() {
                *x = -0.5 + 2.0 * rng.next();
            }
            r.sort_by(f64::total_cmp);
            if r.windows(2).any(|w| w[1] - w[0] < 0.02)
                || r.iter().any(|x| x.abs() < 1e-3 || (x - 1.0).abs() < 1e-3)
            {
                continue;
            }
            let c = from_roots(1e3 * (rng.next() - 0.5), &r);
            let mut a = [0.0f64; 9];
            a.copy_from_slice(&c);
            let want = ref_roots(&a);
            let got = bern8::unit_roots(&a);
            assert_eq!(got.len, want.len(), "{a:?}");
            assert!(got.unresolved_hi < 0.0);
            let mut found: std::vec::Vec<f64> = got.r[..got.len].to_vec();
            found.sort_by(f64::total_cmp);
            for (&f, &w) in found.iter().zip(&want) {
                // The width within which Horner's sign is rounding: eps sum |a_k x^k| / |p'|.
                let mag: f64 = a
                    .iter()
                    .enumerate()
                    .map(|(k, c)| (c * w.powi(k as i32)).abs())
                    .sum();
                let slope: f64 = (1..9).map(|k| k as f64 * a[k] * w.powi(k as i32 - 1)).sum();
                let tol = 16.0 * f64::EPSILON * (mag / slope.abs() + w.abs());
                assert!(
                    (f - w).abs() <= tol,
                    "{f} against {w} (tol {tol:e}) in {a:?}"
                );
                checked += 1;
            }
        }
        assert!(checked > 10_000, "{checked}");
    }
}
