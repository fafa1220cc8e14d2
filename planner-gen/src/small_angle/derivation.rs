//! The derivation of the thrusts (23) under the small-angle model (5) with the inputs
//! (19)-(21), symbolically over "atoms" (`D` and its tau-derivatives, `X`, `Y`, `Psi`, `s`, the
//! weights): `T_i = P_i / D^3`, `dT_i/dtau = N_i / D^4`, and the decomposition of `P_i` into
//! four rotor-independent numerators that the emitters build once.

use codegen::{q, Poly, PowFrac, Symbols, Var, Q};

use crate::hermite;
use crate::model::{Pair, Syms, SIGNS};

/// The atoms of the derivation: `D^(r)`, `X^(r)`, `Y^(r)` (r = 0..=3), `Psi^(r)` (r = 0, 1),
/// as `tau`-derivatives, and `s`, the weights `w0..w3` = `1/u_kmax`.
pub struct Atoms {
    /// Symbol table.
    pub table: Symbols,
    /// `D = F1'' + g` and its tau-derivatives.
    pub d: [Var; 4],
    /// `X = F2''` and its tau-derivatives.
    pub x: [Var; 4],
    /// `Y = F3''` and its tau-derivatives.
    pub y: [Var; 4],
    /// `Psi = F4''` and its tau-derivative.
    pub psi: [Var; 2],
    /// `s = 1/t_f`.
    pub s: Var,
    /// `1/u1max .. 1/u4max`.
    pub w: [Var; 4],
}

impl Atoms {
    /// All atoms.
    pub fn new() -> Self {
        let mut table = Symbols::new();
        let mut four =
            |n: &str| -> [Var; 4] { core::array::from_fn(|r| table.var(&format!("{n}{r}"))) };
        let d = four("D");
        let x = four("X");
        let y = four("Y");
        let psi = [table.var("Psi0"), table.var("Psi1")];
        let s = table.var("s");
        let w = core::array::from_fn(|i| table.var(&format!("w{i}")));
        Atoms {
            table,
            d,
            x,
            y,
            psi,
            s,
            w,
        }
    }

    /// `d/dtau` of a polynomial in the atoms (chain rule: `A^(r) -> A^(r+1)`).
    pub fn total_deriv(&self, p: &Poly) -> Poly {
        let mut out = Poly::zero();
        for chain in [&self.d[..], &self.x[..], &self.y[..], &self.psi[..]] {
            for r in 0..chain.len() - 1 {
                let part = p.deriv(chain[r]);
                if !part.is_zero() {
                    out += &part * &Poly::var(chain[r + 1]);
                }
            }
            assert!(
                p.deriv(chain[chain.len() - 1]).is_zero(),
                "the derivation needs a higher atom"
            );
        }
        out
    }

    /// `d/dtau` of `num / D^k` by the quotient rule with `D' = D1`.
    pub fn deriv_frac(&self, f: &PowFrac) -> PowFrac {
        let num = self.total_deriv(&f.num);
        if f.k == 0 {
            return PowFrac::new(num, f.base.clone(), 0);
        }
        let k = Q::from_integer(f.k.into());
        let n = &num * &f.base - (&f.num * &Poly::var(self.d[1])).scale(&k);
        PowFrac::new(n, f.base.clone(), f.k + 1)
    }

    /// `d^2/dtau^2 (A / D)` for `A = a[0]`, over `D^3`.
    pub fn second_deriv_over_d(&self, a: &[Var; 4]) -> PowFrac {
        let f = PowFrac::new(Poly::var(a[0]), Poly::var(self.d[0]), 1);
        self.deriv_frac(&self.deriv_frac(&f))
    }

    /// `T_i` of (23) under (5), over `D^3`: `P_i / D^3`.
    pub fn thrust(&self, rotor: usize) -> PowFrac {
        let base = Poly::var(self.d[0]);
        let w = |k: usize| Poly::var(self.w[k]);
        let sign = |k: usize| Poly::constant(q(SIGNS[rotor][k], 2));
        let s2 = Poly::monomial(q(1, 1), &[(self.s, 2)]);
        // u1 / u1max = w0 D; u4 / (2 u4max) = w3 Psi / 2.
        let poly_part =
            &(&w(0) * &Poly::var(self.d[0])) + &(&(&sign(2) * &w(3)) * &Poly::var(self.psi[0]));
        // u2 = theta'' = s^2 (X/D)''; u3 = phi'' = -s^2 (Y/D)''.
        let th = self
            .second_deriv_over_d(&self.x)
            .mul_poly(&(&(&sign(0) * &w(1)) * &s2));
        let ph = self
            .second_deriv_over_d(&self.y)
            .mul_poly(&(&(&sign(1) * &w(2)) * &s2))
            .neg();
        PowFrac::from_poly(poly_part, base).add(&th).add(&ph)
    }

    /// `(P_i, N_i)`: `T_i = P_i / D^3`, `dT_i/dtau = N_i / D^4`, in the atoms.
    pub fn numerators(&self, rotor: usize) -> (Poly, Poly) {
        let t = self.thrust(rotor);
        assert_eq!(t.k, 3);
        let dt = self.deriv_frac(&t);
        assert_eq!(dt.k, 4);
        (t.num, dt.num)
    }
}

impl Default for Atoms {
    fn default() -> Self {
        Self::new()
    }
}

/// The rotor-independent numerators `U_k = D^3 u_k` (`u_1 = D`, `u_2 = theta''`,
/// `u_3 = phi''`, `u_4 = Psi`) in the atoms and `s`.
pub(crate) fn input_numerators(t2: &Atoms) -> [Poly; 4] {
    let d0 = Poly::var(t2.d[0]);
    let s2 = Poly::monomial(q(1, 1), &[(t2.s, 2)]);
    [
        d0.pow(4),
        &t2.second_deriv_over_d(&t2.x).num * &s2,
        -&(&t2.second_deriv_over_d(&t2.y).num * &s2),
        &Poly::var(t2.psi[0]) * &d0.pow(3),
    ]
}

/// The weight of `U_k` in rotor `i`'s `P_i` (23), times `w_k`: 1 for `k = 0`, else
/// `s_k / 2` with the rotor's sign.
pub(crate) fn input_weight(i: usize, k: usize) -> Q {
    if k == 0 {
        q(1, 1)
    } else {
        q(SIGNS[i][k - 1], 2)
    }
}

/// Checks symbolically that `sum_k input_weight(i, k) w_k parts[k]` is `whole(i)`.
pub(crate) fn check_decomposition(t2: &Atoms, parts: &[Poly; 4], whole: &dyn Fn(usize) -> Poly) {
    for i in 0..4 {
        let mut sum = Poly::zero();
        for (k, u) in parts.iter().enumerate() {
            sum += &(u * &Poly::var(t2.w[k])).scale(&input_weight(i, k));
        }
        assert_eq!(sum, whole(i), "rotor {i} is not the weighted sum (23)");
    }
}

/// The symbolic pieces `D = F1''(t) + g`, `X = F2''(t)`, `Y = F3''(t)`, `Psi = F4''(t)` of
/// `pair` as polynomials in (tau, s) (Laurent in s).
pub fn pieces(sy: &Syms, pair: Pair) -> [Poly; 4] {
    let d = |a: usize| hermite::time_derivative(&sy.reference(pair, a), 2, sy.tau, sy.s);
    [&d(0) + &Poly::var(sy.w[4]), d(1), d(2), d(3)]
}
