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
//! The derivation is symbolic (codegen's [`PowFrac`] with a total derivative over "atoms":
//! `D, D', D'', D'''`, `X, X', ...`), done once; the atom formula is then instantiated twice:
//! - over generic `tau`-polynomials (the pieces' coefficients at one `s`): `P_i(tau)` and
//!   `N_i(tau)`, for the extrema at one `t_f` ([`emit_pair`]: `sa_at`);
//! - over generic `s`-polynomials (the pieces' values at one `tau`): `P_i(tau*, s)` and
//!   `D(tau*, s)^3`, for the certified witness steps of the `t_f` sweep (`sa_witness`).
//!
//! The real roots of `N_i` on `[0, 1]` are found by straight-line generated code
//! ([`crate::bernstein::emit_isolation`]): Bernstein form, Descartes' rule of signs on the Bernstein
//! coefficients with de Casteljau halving to a fixed depth, and bracketed Newton.

use codegen::{q, Graph, NodeId, Poly, PowFrac, Symbols, Var, Q};
use proc_macro2::TokenStream;
use quote::{format_ident, quote};

use crate::hermite;
use crate::lit;
use crate::model::{Pair, Syms, SIGNS};

/// Degree of the witness polynomials in `s` (both degree pairs).
pub const WITNESS_DEGREE: usize = 8;
/// Laurent range of the pieces in `s`: powers `-2..=2`, stored at `p + 2`.
pub const NSP: usize = 5;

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

fn array_2d(exprs: &[TokenStream], inner: usize) -> TokenStream {
    let rows: Vec<TokenStream> = exprs.chunks(inner).map(|c| quote! { [#(#c),*] }).collect();
    quote! { [#(#rows),*] }
}

/// Degrees of `P_i` and `N_i` in tau for `shape` (number of coefficients).
pub fn tau_sizes(shape: Shape) -> (usize, usize) {
    // deg P = max(deg D^4, deg X D'^2) = max(4 (nd - 1), nx + 2 nd - 5);
    // deg N = deg P + deg D - 1 (the degree of P when D is linear).
    let np = (4 * (shape.nd - 1)).max(shape.nx + 2 * shape.nd - 5) + 1;
    let nn = np + shape.nd.max(2) - 2;
    (np, nn)
}

/// `sa_at`: `P_i` and `N_i` as polynomials in tau at one `s`, from the pieces at that `s`.
///
/// As in [`emit_sa_witness`], `P_i = sum_k c_ik w_k U_k` over rotor-independent numerators
/// `U_k = D^3 u_k`, and so `N_i = sum_k c_ik w_k V_k` with `V_k = U_k' D - 3 U_k D'`
/// (`d/dtau (U_k / D^3) = V_k / D^4`); both are built once as products of tau-polynomials
/// (the pieces' tau-derivatives) and combined per rotor, checked symbolically against
/// [`Atoms::numerators`].
fn emit_sa_at(at: &Atoms, shape: Shape) -> TokenStream {
    let (np, nn) = tau_sizes(shape);
    let t2 = Atoms::new();
    let _ = at;
    let mut g = Graph::new();
    let mut atoms = std::collections::HashMap::new();
    for (name, vars, n) in [
        ("d", t2.d.to_vec(), shape.nd),
        ("x", t2.x.to_vec(), shape.nx),
        ("y", t2.y.to_vec(), shape.nx),
        ("psi", t2.psi.to_vec(), shape.nd),
    ] {
        let inputs: Vec<NodeId> = (0..n)
            .map(|j| g.input(&format!("pc.{name}[{j}]")))
            .collect();
        for (r, &v) in vars.iter().enumerate() {
            // d^r/dtau^r: coefficient of tau^m is c[m + r] (m + r)! / m!.
            let mut c: Vec<NodeId> = (r..n)
                .map(|j| {
                    let f: f64 = ((j - r + 1)..=j).map(|x| x as f64).product();
                    let fc = g.constant(f);
                    g.mul(fc, inputs[j])
                })
                .collect();
            if c.is_empty() {
                c.push(g.constant(0.0));
            }
            atoms.insert(v, SPoly { lo: 0, c });
        }
    }
    let mut scalars = std::collections::HashMap::new();
    scalars.insert(t2.s, g.input("s"));
    let wn: Vec<NodeId> = (0..4).map(|k| g.input(&format!("w[{k}]"))).collect();
    let u = input_numerators(&t2);
    check_decomposition(&t2, &u, &|i| t2.numerators(i).0);
    let mut memo = std::collections::HashMap::new();
    let mut up = Vec::new();
    for p in &u {
        let m = eval_over_s(&mut g, p, None, &scalars, &atoms, &mut memo);
        up.push(dense(&mut g, &m, np));
    }
    let p_out = combine_rotors(&mut g, &wn, &up);
    // N_i = P_i' D - 3 P_i D' (d/dtau (P_i / D^3) = N_i / D^4), checked symbolically.
    for i in 0..4 {
        let (p, n) = t2.numerators(i);
        let d0 = Poly::var(t2.d[0]);
        let via = &(&t2.total_deriv(&p) * &d0) - &(&p * &Poly::var(t2.d[1])).scale(&q(3, 1));
        assert_eq!(via, n, "N_{i} is not P_{i}' D - 3 P_{i} D'");
    }
    let (dd, d1) = (atoms[&t2.d[0]].clone(), atoms[&t2.d[1]].clone());
    let three = g.constant(3.0);
    let mut n_out = Vec::new();
    for i in 0..4 {
        let pi = SPoly {
            lo: 0,
            c: p_out[i * np..(i + 1) * np].to_vec(),
        };
        let dpi = SPoly {
            lo: 0,
            c: (1..np)
                .map(|j| {
                    let f = g.constant(j as f64);
                    g.mul(f, pi.c[j])
                })
                .collect(),
        };
        let a = sp_mul(&mut g, &dpi, &dd);
        let b = sp_mul(&mut g, &pi, &d1);
        assert_eq!((a.c.len(), b.c.len()), (nn, nn));
        for j in 0..nn {
            let b3 = g.mul(three, b.c[j]);
            n_out.push(g.sub(a.c[j], b3));
        }
    }
    let all: Vec<NodeId> = p_out.iter().chain(&n_out).copied().collect();
    let (stmts, exprs) = g.emit(&all);
    let pe = array_2d(&exprs[..4 * np], np);
    let ne = array_2d(&exprs[4 * np..], nn);
    let (npl, nnl) = (lit(np), lit(nn));
    quote! {
        /// `P_i` and `N_i` in tau (lowest power first) at one `s`: `T_i = P_i / D^3` and
        /// `dT_i/dtau = N_i / D^4` under (5), (19)-(21), (23). Derived symbolically by
        /// planner-gen (`small_angle::Atoms`). `w = [1/u1max, 1/u2max, 1/u3max, 1/u4max, ..]`.
        pub fn sa_at(pc: &SaPieces, s: f64, w: &[f64; 6]) -> ([[f64; #npl]; 4], [[f64; #nnl]; 4]) {
            #(#stmts)*
            (#pe, #ne)
        }
    }
}

/// A polynomial in `s` with graph-node coefficients: `c[j]` multiplies `s^(lo + j)`.
#[derive(Clone)]
struct SPoly {
    lo: i32,
    c: Vec<NodeId>,
}

/// The product of two [`SPoly`] (Cauchy product, straight-line).
fn sp_mul(g: &mut Graph, a: &SPoly, b: &SPoly) -> SPoly {
    let n = a.c.len() + b.c.len() - 1;
    let c = (0..n)
        .map(|k| {
            let terms: Vec<NodeId> = (0..a.c.len())
                .filter(|&i| k >= i && k - i < b.c.len())
                .map(|i| g.mul(a.c[i], b.c[k - i]))
                .collect();
            g.sum(&terms)
        })
        .collect();
    SPoly { lo: a.lo + b.lo, c }
}

/// `p` (a polynomial in the atoms and `s` only) over `s`-polynomial atoms: each monomial's
/// atom product is built factor by factor (atoms in variable order), every prefix product
/// memoised, so that products shared between monomials are computed once.
///
/// `shift` (if any) is the polynomial's own variable (a power of it shifts the result);
/// `scalars` are variables entering as plain factors.
fn eval_over_s(
    g: &mut Graph,
    p: &Poly,
    shift_var: Option<Var>,
    scalars: &std::collections::HashMap<Var, NodeId>,
    atoms: &std::collections::HashMap<Var, SPoly>,
    memo: &mut std::collections::HashMap<Vec<Var>, SPoly>,
) -> std::collections::BTreeMap<i32, NodeId> {
    let mut out: std::collections::BTreeMap<i32, Vec<NodeId>> = Default::default();
    for (mono, c) in p.terms() {
        let mut factors = Vec::new();
        let mut shift = 0;
        let mut cn = g.constant_q(c);
        for &(v, e) in mono {
            if Some(v) == shift_var {
                shift += e;
            } else if let Some(&x) = scalars.get(&v) {
                let xe = g.powi(x, e);
                cn = g.mul(cn, xe);
            } else {
                assert!(e > 0 && atoms.contains_key(&v), "not an atom power");
                factors.extend(std::iter::repeat_n(v, e as usize));
            }
        }
        assert!(!factors.is_empty(), "a constant term in an atom polynomial");
        for k in 1..=factors.len() {
            if !memo.contains_key(&factors[..k]) {
                let prod = if k == 1 {
                    atoms[&factors[0]].clone()
                } else {
                    let prev = memo[&factors[..k - 1]].clone();
                    sp_mul(g, &prev, &atoms[&factors[k - 1]])
                };
                memo.insert(factors[..k].to_vec(), prod);
            }
        }
        let prod = &memo[&factors[..]];
        for (j, &node) in prod.c.iter().enumerate() {
            let t = g.mul(cn, node);
            out.entry(prod.lo + j as i32 + shift).or_default().push(t);
        }
    }
    out.into_iter().map(|(e, ts)| (e, g.sum(&ts))).collect()
}

/// The rotor-independent numerators `U_k = D^3 u_k` (`u_1 = D`, `u_2 = theta''`,
/// `u_3 = phi''`, `u_4 = Psi`) in the atoms and `s`.
fn input_numerators(t2: &Atoms) -> [Poly; 4] {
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
fn input_weight(i: usize, k: usize) -> Q {
    if k == 0 {
        q(1, 1)
    } else {
        q(SIGNS[i][k - 1], 2)
    }
}

/// Checks symbolically that `sum_k input_weight(i, k) w_k parts[k]` is `whole(i)`.
fn check_decomposition(t2: &Atoms, parts: &[Poly; 4], whole: &dyn Fn(usize) -> Poly) {
    for i in 0..4 {
        let mut sum = Poly::zero();
        for (k, u) in parts.iter().enumerate() {
            sum += &(u * &Poly::var(t2.w[k])).scale(&input_weight(i, k));
        }
        assert_eq!(sum, whole(i), "rotor {i} is not the weighted sum (23)");
    }
}

/// Per rotor and coefficient, `sum_k input_weight(i, k) w_k u[k][e]`.
#[allow(clippy::needless_range_loop)]
fn combine_rotors(g: &mut Graph, wn: &[NodeId], u: &[Vec<NodeId>]) -> Vec<NodeId> {
    let mut outs = Vec::new();
    for i in 0..4 {
        for e in 0..u[0].len() {
            let mut terms = Vec::new();
            for k in 0..4 {
                let cw = g.constant_q(&input_weight(i, k));
                let wk = g.mul(cw, wn[k]);
                terms.push(g.mul(wk, u[k][e]));
            }
            outs.push(g.sum(&terms));
        }
    }
    outs
}

/// Coefficients `0..n` of a sparse result; entries beyond must be constant zero.
fn dense(g: &mut Graph, m: &std::collections::BTreeMap<i32, NodeId>, n: usize) -> Vec<NodeId> {
    for (&e, &id) in m {
        assert!(
            (e >= 0 && (e as usize) < n) || g.as_constant(id) == Some(0.0),
            "power {e} out of range"
        );
    }
    (0..n)
        .map(|e| {
            m.get(&(e as i32))
                .copied()
                .unwrap_or_else(|| g.constant(0.0))
        })
        .collect()
}

/// `sa_witness`: `P_i(tau, s)` and `D(tau, s)^3` as polynomials in `s` at one `tau`.
///
/// `P_i = D^3 T_i` is a signed, weighted sum (23) of four rotor-independent numerators
/// `D^3 u_k` (`u_1 = D`, `u_2 = theta''`, `u_3 = phi''`, `u_4 = Psi`), so those are built once
/// as products of `s`-polynomials (the atoms at `tau`), then combined per rotor. The
/// decomposition is checked against [`Atoms::numerators`] symbolically.
fn emit_sa_witness(shape: Shape) -> TokenStream {
    let mut t2 = Atoms::new();
    let s = t2.s;
    let mut g = Graph::new();
    let mut atoms = std::collections::HashMap::new();
    // Atom A^(r) at tau*: sum over Laurent slots p of a_{r,p} s^(p-2). D and Psi carry
    // s^0..s^2 only (z and yaw have k_z <= 2); X, Y s^-2..s^2.
    // sa_atoms carries the atoms P_i needs: D, X, Y up to r = 2, Psi.
    for (name, vars) in [
        ("d", t2.d[..3].to_vec()),
        ("x", t2.x[..3].to_vec()),
        ("y", t2.y[..3].to_vec()),
        ("psi", t2.psi[..1].to_vec()),
    ] {
        let first = if name == "x" || name == "y" { 0 } else { 2 };
        for (r, &v) in vars.iter().enumerate() {
            let c = (first..NSP)
                .map(|slot| g.input(&format!("a.{name}[{r}][{slot}]")))
                .collect();
            atoms.insert(
                v,
                SPoly {
                    lo: first as i32 - 2,
                    c,
                },
            );
        }
    }
    let mut wn = Vec::new();
    for k in 0..4 {
        wn.push(g.input(&format!("w[{k}]")));
    }
    let inputs = input_numerators(&t2);
    check_decomposition(&t2, &inputs, &|i| t2.numerators(i).0);
    let none = std::collections::HashMap::new();
    let mut memo = std::collections::HashMap::new();
    let nw = WITNESS_DEGREE + 1;
    let mut u = Vec::new();
    for p in &inputs {
        let m = eval_over_s(&mut g, p, Some(s), &none, &atoms, &mut memo);
        u.push(dense(&mut g, &m, nw));
    }
    let mut outs = combine_rotors(&mut g, &wn, &u);
    let d0 = Poly::var(t2.d[0]);
    let d3 = eval_over_s(&mut g, &d0.pow(3), Some(s), &none, &atoms, &mut memo);
    outs.extend(dense(&mut g, &d3, 7));
    let d1 = eval_over_s(&mut g, &d0, Some(s), &none, &atoms, &mut memo);
    outs.extend(dense(&mut g, &d1, 3));
    let (stmts, exprs) = g.emit(&outs);
    let pe = array_2d(&exprs[..4 * nw], nw);
    let d3e = &exprs[4 * nw..4 * nw + 7];
    let d1e = &exprs[4 * nw + 7..];
    let nwl = lit(nw);
    let _ = (shape, &mut t2);
    quote! {
        /// At one `tau`: `P_i(tau, s)` (9 coefficients in `s`, lowest first), `D(tau, s)^3`
        /// (7) and `D(tau, s)` (3), from the pieces' tau-derivatives there (`sa_atoms`).
        pub fn sa_witness(a: &SaAtoms, w: &[f64; 6]) -> ([[f64; #nwl]; 4], [f64; 7], [f64; 3]) {
            #(#stmts)*
            (#pe, [#(#d3e),*], [#(#d1e),*])
        }
    }
}

/// The symbolic pieces `D = F1''(t) + g`, `X = F2''(t)`, `Y = F3''(t)`, `Psi = F4''(t)` of
/// `pair` as polynomials in (tau, s) (Laurent in s).
pub fn pieces(sy: &Syms, pair: Pair) -> [Poly; 4] {
    let d = |a: usize| hermite::time_derivative(&sy.reference(pair, a), 2, sy.tau, sy.s);
    [&d(0) + &Poly::var(sy.w[4]), d(1), d(2), d(3)]
}

/// `sa_coeffs`, `sa_pieces`, `sa_atoms`: the prepared pieces and their evaluation.
fn emit_pieces(sy: &Syms, pair: Pair, shape: Shape) -> TokenStream {
    let pcs = pieces(sy, pair);
    let sizes = [shape.nd, shape.nx, shape.nx, shape.nd];
    let names = ["d", "x", "y", "psi"];
    // sa_coeffs: c.<piece>[j][p + 2] = coefficient of tau^j s^p.
    let mut g = Graph::new();
    let mut vars: Vec<Var> = sy.w.to_vec();
    for a in 0..4 {
        vars.extend(sy.start[a].iter().copied());
        vars.extend(sy.goal[a].iter().copied());
    }
    let map: std::collections::HashMap<Var, NodeId> = vars
        .iter()
        .map(|&v| (v, g.input(&sy.rust_expr(v))))
        .collect();
    let mut fields = Vec::new();
    for (k, pc) in pcs.iter().enumerate() {
        let by_tau = pc.coeffs_in(sy.tau);
        assert!(by_tau.keys().all(|&e| e >= 0 && (e as usize) < sizes[k]));
        let mut exprs_nodes = Vec::new();
        for j in 0..sizes[k] {
            let cj = by_tau.get(&(j as i32)).cloned().unwrap_or_else(Poly::zero);
            let by_s = cj.coeffs_in(sy.s);
            assert!(by_s.keys().all(|&e| (-2..=2).contains(&e)));
            for slot in 0..NSP {
                let c = by_s
                    .get(&(slot as i32 - 2))
                    .cloned()
                    .unwrap_or_else(Poly::zero);
                exprs_nodes.push(g.poly(&c, &|v| map[&v], &[]));
            }
        }
        fields.push(exprs_nodes);
    }
    let all: Vec<NodeId> = fields.iter().flatten().copied().collect();
    let (stmts, exprs) = g.emit(&all);
    let mut off = 0;
    let mut inits = Vec::new();
    for (k, f) in fields.iter().enumerate() {
        let arr = array_2d(&exprs[off..off + f.len()], NSP);
        off += f.len();
        let name = format_ident!("{}", names[k]);
        inits.push(quote! { #name: #arr });
    }
    let (ndl, nxl) = (lit(shape.nd), lit(shape.nx));
    // sa_pieces: Horner in s, times tf^2 for the Laurent offset.
    let mut piece_vals = Vec::new();
    for (k, name) in names.iter().enumerate() {
        let field = format_ident!("{}", name);
        let vals: Vec<TokenStream> = (0..sizes[k])
            .map(|j| {
                let j = lit(j);
                quote! { ((((c.#field[#j][4] * s + c.#field[#j][3]) * s + c.#field[#j][2]) * s + c.#field[#j][1]) * s + c.#field[#j][0]) * tf2 }
            })
            .collect();
        piece_vals.push(quote! { #field: [#(#vals),*] });
    }
    // sa_atoms: at one tau, the r-th tau-derivative of every Laurent slot, as far as P_i
    // needs them (D, X, Y up to r = 2, Psi r = 0). D and Psi carry s^0..s^2 only.
    let mut atom_vals = Vec::new();
    for (k, name) in names.iter().enumerate() {
        let field = format_ident!("{}", name);
        let rmax = if k == 3 { 1 } else { 3 };
        let mut rs = Vec::new();
        for r in 0..rmax {
            let mut slots = Vec::new();
            for slot in 0..NSP {
                let sl = lit(slot);
                if (k == 0 || k == 3) && slot < 2 {
                    slots.push(quote! { 0.0 });
                    continue;
                }
                // sum_j j!/(j-r)! c[j][slot] tau^(j-r), Horner.
                let mut acc: Option<TokenStream> = None;
                for j in (r..sizes[k]).rev() {
                    let f: u64 = (j - r + 1..=j).map(|v| v as u64).product();
                    let jl = lit(j);
                    let coef = if f == 1 {
                        quote! { c.#field[#jl][#sl] }
                    } else {
                        let fl = codegen::float_literal(f as f64);
                        quote! { #fl * c.#field[#jl][#sl] }
                    };
                    acc = Some(match acc {
                        None => coef,
                        Some(a) => quote! { (#a) * tau + #coef },
                    });
                }
                slots.push(acc.unwrap_or_else(|| quote! { 0.0 }));
            }
            rs.push(quote! { [#(#slots),*] });
        }
        let rml = lit(rmax);
        let _ = rml;
        atom_vals.push(quote! { #field: [#(#rs),*] });
    }
    quote! {
        /// The prepared pieces of (5): `c.<piece>[j][p + 2]` multiplies `tau^j s^p` in
        /// `D = F1''(t) + g`, `X = F2''(t)`, `Y = F3''(t)`, `Psi = F4''(t)`.
        #[derive(Clone, Copy, Debug)]
        pub struct SaCoeffs {
            /// `D = F1'' + g`.
            pub d: [[f64; 5]; #ndl],
            /// `X = F2''`.
            pub x: [[f64; 5]; #nxl],
            /// `Y = F3''`.
            pub y: [[f64; 5]; #nxl],
            /// `Psi = F4''`.
            pub psi: [[f64; 5]; #ndl],
        }
        /// The pieces' coefficients in tau at one `s`.
        #[derive(Clone, Copy, Debug)]
        pub struct SaPieces {
            /// `D`.
            pub d: [f64; #ndl],
            /// `X`.
            pub x: [f64; #nxl],
            /// `Y`.
            pub y: [f64; #nxl],
            /// `Psi`.
            pub psi: [f64; #ndl],
        }
        /// The pieces' tau-derivatives `r` at one tau, per Laurent slot of `s`:
        /// `a.<piece>[r][p + 2]`.
        #[derive(Clone, Copy, Debug)]
        pub struct SaAtoms {
            /// `D^(r)`, r = 0..=2.
            pub d: [[f64; 5]; 3],
            /// `X^(r)`, r = 0..=2.
            pub x: [[f64; 5]; 3],
            /// `Y^(r)`, r = 0..=2.
            pub y: [[f64; 5]; 3],
            /// `Psi`.
            pub psi: [[f64; 5]; 1],
        }
        /// The prepared pieces from the boundary values and `w = [.., g, 1/g]`.
        pub fn sa_coeffs(start: &FlatState, goal: &FlatState, w: &[f64; 6]) -> SaCoeffs {
            #(#stmts)*
            SaCoeffs { #(#inits),* }
        }
        /// The pieces in tau at `s = 1/t_f` (Horner in `s`, Laurent offset `t_f^2`).
        pub fn sa_pieces(c: &SaCoeffs, s: f64) -> SaPieces {
            let tf2 = 1.0 / (s * s);
            SaPieces { #(#piece_vals),* }
        }
        /// The pieces' tau-derivatives at one `tau`, per power of `s`.
        pub fn sa_atoms(c: &SaCoeffs, tau: f64) -> SaAtoms {
            SaAtoms { #(#atom_vals),* }
        }
    }
}

/// The extrema over tau in [0, 1] of `T_i = P_i / D^3`, straight-line: the ends and every
/// root of `N_i`.
fn emit_sa_extrema(shape: Shape) -> TokenStream {
    let (np, nn) = tau_sizes(shape);
    let m = format_ident!("bern{}", nn - 1);
    let (npl, nnl, ndl) = (lit(np), lit(nn), lit(shape.nd));
    let hp: Vec<TokenStream> = (0..np - 1)
        .rev()
        .map(|k| {
            let kl = lit(k);
            quote! { v = v * x + p[#kl]; }
        })
        .collect();
    let hd: Vec<TokenStream> = (0..shape.nd - 1)
        .rev()
        .map(|k| {
            let kl = lit(k);
            quote! { e = e * x + d[#kl]; }
        })
        .collect();
    let (top_p, top_d) = (lit(np - 1), lit(shape.nd - 1));
    let cands: Vec<TokenStream> = (0..2 * (nn - 1))
        .map(|k| {
            let kl = lit(k);
            quote! {
                if #kl < r.len {
                    let x = r.r[#kl];
                    let v = t_at(p, d, x);
                    if v > hi.0 { hi = (v, x); }
                    if v < lo.0 { lo = (v, x); }
                }
            }
        })
        .collect();
    quote! {
        /// `P(x) / D(x)^3`.
        #[inline(always)]
        pub fn t_at(p: &[f64; #npl], d: &[f64; #ndl], x: f64) -> f64 {
            let mut v = p[#top_p];
            #(#hp)*
            let mut e = d[#top_d];
            #(#hd)*
            v / (e * e * e)
        }
        /// Extrema over tau in [0, 1] of `T = P / D^3` (requires `D > 0` there): the ends and
        /// every real root of `N` (`dT/dtau = N / D^4`).
        pub fn sa_extrema(p: &[f64; #npl], d: &[f64; #ndl], n: &[f64; #nnl]) -> super::extrema::Extremum {
            let r = super::#m::unit_roots(n);
            let v0 = t_at(p, d, 0.0);
            let v1 = t_at(p, d, 1.0);
            let mut hi = (v0, 0.0);
            let mut lo = (v0, 0.0);
            if v1 > hi.0 { hi = (v1, 1.0); }
            if v1 < lo.0 { lo = (v1, 1.0); }
            #(#cands)*
            super::extrema::Extremum { min: lo.0, at_min: lo.1, max: hi.0, at_max: hi.1 }
        }
    }
}

/// The small-angle module of one degree pair (`sa59`, `sa37`).
pub fn emit_pair(sy: &Syms, pair: Pair) -> TokenStream {
    let shape = Shape::of(pair);
    let (np, nn) = tau_sizes(shape);
    let at = Atoms::new();
    let pcs = emit_pieces(sy, pair, shape);
    let sa_at = emit_sa_at(&at, shape);
    let wit = emit_sa_witness(shape);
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
    let quad = emit_quadrature();
    quote! {
        #quad
        #(#isol)*
        #(#pairs)*
    }
}

/// Nodes and weights of the `n`-point Gauss-Legendre rule on [0, 1] (Newton on the
/// Legendre polynomial from the Chebyshev guesses, in f64).
pub fn gauss_legendre(n: usize) -> Vec<(f64, f64)> {
    let mut out = Vec::with_capacity(n);
    for i in 0..n {
        let mut x = (std::f64::consts::PI * (i as f64 + 0.75) / (n as f64 + 0.5)).cos();
        let mut dp = 1.0;
        for _ in 0..100 {
            let (mut p0, mut p1) = (1.0f64, x);
            for k in 2..=n {
                let p2 = ((2 * k - 1) as f64 * x * p1 - (k - 1) as f64 * p0) / k as f64;
                p0 = p1;
                p1 = p2;
            }
            dp = n as f64 * (x * p1 - p0) / (x * x - 1.0);
            let dx = p1 / dp;
            x -= dx;
            if dx.abs() < 1e-16 {
                break;
            }
        }
        let w = 2.0 / ((1.0 - x * x) * dp * dp);
        out.push((0.5 * (1.0 - x), 0.5 * w));
    }
    out
}

/// Points of the quadrature of the energy (34) under (5).
pub const QUADRATURE_POINTS: usize = 24;

/// `pub const GAUSS_LEGENDRE: [(f64, f64); QUADRATURE_POINTS]` on [0, 1].
pub fn emit_quadrature() -> TokenStream {
    let pts: Vec<TokenStream> = gauss_legendre(QUADRATURE_POINTS)
        .into_iter()
        .map(|(x, w)| {
            let (x, w) = (codegen::float_literal(x), codegen::float_literal(w));
            quote! { (#x, #w) }
        })
        .collect();
    let n = lit(QUADRATURE_POINTS);
    quote! {
        /// Gauss-Legendre nodes and weights on [0, 1] (node, weight), for the energy (34)
        /// under the small-angle model (5), whose thrusts are rational in tau.
        pub const GAUSS_LEGENDRE: [(f64, f64); #n] = [#(#pts),*];
    }
}
