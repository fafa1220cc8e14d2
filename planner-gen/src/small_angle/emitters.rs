//! The emitters of one degree pair's small-angle code: the prepared pieces (`sa_coeffs`,
//! `sa_pieces`, `sa_atoms`), `P_i` and `N_i` in tau at one `s` (`sa_at`), the witness
//! polynomials in `s` at one tau (`sa_witness`) and the extrema (`t_at`, `sa_extrema`).

use std::collections::{HashMap, HashSet};

use codegen::{q, Graph, NodeId, Poly, Var};
use proc_macro2::TokenStream;
use quote::{format_ident, quote};

use super::derivation::{check_decomposition, input_numerators, pieces, Atoms};
use super::spoly::{combine_rotors, dense, eval_over_s, sp_mul, SPoly};
use super::{tau_sizes, Shape, NSP, WITNESS_DEGREE};
use crate::emit::array_literal;
use crate::lit;
use crate::model::{Pair, Syms};

/// `sa_coeffs`, `sa_pieces`, `sa_atoms`: the prepared pieces and their evaluation.
pub(crate) fn emit_pieces(sy: &Syms, pair: Pair, shape: Shape) -> TokenStream {
    let ty = format_ident!("{}", pair.module().to_uppercase());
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
    let map: HashMap<Var, NodeId> = vars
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
        let arr = array_literal(&exprs[off..off + f.len()], &[f.len() / NSP, NSP]);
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
    // The same in lanes, at four tau at once (`sa_atoms4`).
    let mut atom_vals4 = Vec::new();
    for (k, name) in names.iter().enumerate() {
        let field = format_ident!("{}", name);
        let rmax = if k == 3 { 1 } else { 3 };
        let mut rs = Vec::new();
        let mut rs4 = Vec::new();
        for r in 0..rmax {
            let mut slots = Vec::new();
            let mut slots4 = Vec::new();
            for slot in 0..NSP {
                let sl = lit(slot);
                if (k == 0 || k == 3) && slot < 2 {
                    let zero = quote! { 0.0 };
                    slots4.push(crate::emit::lanes_of(&zero, &["tau"], &[], &HashSet::new()));
                    slots.push(zero);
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
                let acc = acc.unwrap_or_else(|| quote! { 0.0 });
                slots4.push(crate::emit::lanes_of(&acc, &["tau"], &[], &HashSet::new()));
                slots.push(acc);
            }
            rs.push(quote! { [#(#slots),*] });
            rs4.push(quote! { [#(#slots4),*] });
        }
        atom_vals.push(quote! { #field: [#(#rs),*] });
        atom_vals4.push(quote! { #field: [#(#rs4),*] });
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
        /// The pieces' coefficients in tau at one `s` (the runtime's type).
        pub type SaPieces = crate::kernel::SaPieces<crate::kernel::#ty>;
        /// The pieces' tau-derivatives `r` at one tau, per Laurent slot of `s`:
        /// `a.<piece>[r][p + 2]` (`T`: `f64`, or four tau at once in lanes, [`SaAtoms4`]).
        #[derive(Clone, Copy, Debug)]
        pub struct SaAtoms<T = f64> {
            /// `D^(r)`, r = 0..=2.
            pub d: [[T; 5]; 3],
            /// `X^(r)`, r = 0..=2.
            pub x: [[T; 5]; 3],
            /// `Y^(r)`, r = 0..=2.
            pub y: [[T; 5]; 3],
            /// `Psi`.
            pub psi: [[T; 5]; 1],
        }
        /// [`SaAtoms`] at four `tau` at once, one per lane.
        pub type SaAtoms4 = SaAtoms<crate::poly::lanes::L>;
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
        /// [`sa_atoms`] at four `tau` at once: lane by lane its bits.
        pub fn sa_atoms4(c: &SaCoeffs, tau: crate::poly::lanes::L) -> SaAtoms4 {
            SaAtoms { #(#atom_vals4),* }
        }
    }
}

/// The pieces' tau-derivatives as polynomials in tau at one `s`, from the pieces' inputs
/// `pc.{d,x,y,psi}[j]`: `atoms[v]` for each atom `v` of `t2` (the `r`-th derivative of a
/// piece).
fn tau_atoms(g: &mut Graph, t2: &Atoms, shape: Shape) -> HashMap<Var, SPoly> {
    let mut atoms = HashMap::new();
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
    atoms
}

/// `P_i` in tau at one `s` (`np` coefficients per rotor) as graph nodes, from the pieces.
fn p_nodes(g: &mut Graph, t2: &Atoms, shape: Shape, atoms: &HashMap<Var, SPoly>) -> Vec<NodeId> {
    let (np, _) = tau_sizes(shape);
    let mut scalars = HashMap::new();
    scalars.insert(t2.s, g.input("s"));
    let wn: Vec<NodeId> = (0..4).map(|k| g.input(&format!("w[{k}]"))).collect();
    let u = input_numerators(t2);
    check_decomposition(t2, &u, &|i| t2.numerators(i).0);
    let mut memo = HashMap::new();
    let mut up = Vec::new();
    for p in &u {
        let m = eval_over_s(g, p, None, &scalars, atoms, &mut memo);
        up.push(dense(g, &m, np));
    }
    combine_rotors(g, &wn, &up)
}

/// `sa_at`: `P_i` as polynomials in tau at one `s`, from the pieces at that `s`.
///
/// As in [`emit_sa_witness`], `P_i = sum_k c_ik w_k U_k` over rotor-independent numerators
/// `U_k = D^3 u_k`, built once as products of tau-polynomials (the pieces' tau-derivatives)
/// and combined per rotor, checked symbolically against [`Atoms::numerators`].
pub(crate) fn emit_sa_at(t2: &Atoms, shape: Shape) -> TokenStream {
    let (np, _) = tau_sizes(shape);
    let mut g = Graph::new();
    let atoms = tau_atoms(&mut g, t2, shape);
    let p_out = p_nodes(&mut g, t2, shape, &atoms);
    // Assigned into the caller's array (no temporary: it is 400 B under 5/9), each binding
    // just before its first use.
    let mut assign: Vec<(TokenStream, NodeId)> = Vec::new();
    for i in 0..4 {
        for j in 0..np {
            let (il, jl) = (lit(i), lit(j));
            assign.push((quote!(p[#il][#jl]), p_out[i * np + j]));
        }
    }
    let stmts = g.emit_assignments(&assign);
    let npl = lit(np);
    quote! {
        /// `P_i` in tau (lowest power first) at one `s`, into `p`: `T_i = P_i / D^3` under
        /// (5), (19)-(21), (23). Derived symbolically by planner-gen (`small_angle::Atoms`).
        /// `w = [1/u1max, 1/u2max, 1/u3max, 1/u4max, ..]`.
        pub fn sa_at(pc: &SaPieces, s: f64, w: &[f64; 6], p: &mut [[f64; #npl]; 4]) {
            #(#stmts)*
        }
    }
}

/// `sa_n`: one rotor's `N_i = P_i' D - 3 P_i D'` in tau (`d/dtau (P_i / D^3) = N_i / D^4`),
/// from its `P_i` and the pieces, checked symbolically against [`Atoms::numerators`]. The
/// four rotors' `P_i` have the same structural zeros (asserted), which stay zeros here.
pub(crate) fn emit_sa_n(t2: &Atoms, shape: Shape) -> TokenStream {
    let (np, nn) = tau_sizes(shape);
    for i in 0..4 {
        let (p, n) = t2.numerators(i);
        let d0 = Poly::var(t2.d[0]);
        let via = &(&t2.total_deriv(&p) * &d0) - &(&p * &Poly::var(t2.d[1])).scale(&q(3, 1));
        assert_eq!(via, n, "N_{i} is not P_{i}' D - 3 P_{i} D'");
    }
    let mut g = Graph::new();
    let atoms = tau_atoms(&mut g, t2, shape);
    // The structural zeros of P_i (the same for every rotor).
    let zero: Vec<bool> = {
        let mut gp = Graph::new();
        let atoms_p = tau_atoms(&mut gp, t2, shape);
        let p_out = p_nodes(&mut gp, t2, shape, &atoms_p);
        let zero = |i: usize, j: usize| gp.as_constant(p_out[i * np + j]) == Some(0.0);
        for i in 1..4 {
            assert!(
                (0..np).all(|j| zero(i, j) == zero(0, j)),
                "P_{i} and P_0 differ in their structural zeros"
            );
        }
        (0..np).map(|j| zero(0, j)).collect()
    };
    let pi = SPoly {
        lo: 0,
        c: (0..np)
            .map(|j| {
                if zero[j] {
                    g.constant(0.0)
                } else {
                    g.input(&format!("p[{j}]"))
                }
            })
            .collect(),
    };
    let (dd, d1) = (atoms[&t2.d[0]].clone(), atoms[&t2.d[1]].clone());
    let three = g.constant(3.0);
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
    let n_out: Vec<NodeId> = (0..nn)
        .map(|j| {
            let b3 = g.mul(three, b.c[j]);
            g.sub(a.c[j], b3)
        })
        .collect();
    let (stmts, vals) = g.emit(&n_out);
    let (npl, nnl) = (lit(np), lit(nn));
    quote! {
        /// One rotor's `N_i` in tau (lowest power first) from its `P_i` ([`sa_at`]) and the
        /// pieces at the same `s`: `N_i = P_i' D - 3 P_i D'`, `dT_i/dtau = N_i / D^4`.
        pub fn sa_n(pc: &SaPieces, p: &[f64; #npl]) -> [f64; #nnl] {
            #(#stmts)*
            [#(#vals),*]
        }
    }
}

/// `sa_witness`: `P_i(tau, s)` and `D(tau, s)^3` as polynomials in `s` at one `tau`.
///
/// `P_i = D^3 T_i` is a signed, weighted sum (23) of four rotor-independent numerators
/// `D^3 u_k` (`u_1 = D`, `u_2 = theta''`, `u_3 = phi''`, `u_4 = Psi`), so those are built once
/// as products of `s`-polynomials (the atoms at `tau`), then combined per rotor. The
/// decomposition is checked against [`Atoms::numerators`] symbolically.
pub(crate) fn emit_sa_witness(t2: &Atoms) -> TokenStream {
    let s = t2.s;
    let mut g = Graph::new();
    let mut atoms = HashMap::new();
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
    let inputs = input_numerators(t2);
    check_decomposition(t2, &inputs, &|i| t2.numerators(i).0);
    let none = HashMap::new();
    let mut memo = HashMap::new();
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
    let pe = array_literal(&exprs[..4 * nw], &[4, nw]);
    let d3e = &exprs[4 * nw..4 * nw + 7];
    let d1e = &exprs[4 * nw + 7..];
    let nwl = lit(nw);
    // The same in lanes (`sa_witness4`).
    let (stmts4, scalars) = crate::emit::lanes_of_lets(&stmts, &[], &["a"]);
    let exprs4: Vec<TokenStream> = exprs
        .iter()
        .map(|e| crate::emit::lanes_of(e, &[], &["a"], &scalars))
        .collect();
    let pe4 = array_literal(&exprs4[..4 * nw], &[4, nw]);
    let d3e4 = &exprs4[4 * nw..4 * nw + 7];
    let d1e4 = &exprs4[4 * nw + 7..];
    quote! {
        /// At one `tau`: `P_i(tau, s)` (9 coefficients in `s`, lowest first), `D(tau, s)^3`
        /// (7) and `D(tau, s)` (3), from the pieces' tau-derivatives there (`sa_atoms`).
        pub fn sa_witness(a: &SaAtoms, w: &[f64; 6]) -> ([[f64; #nwl]; 4], [f64; 7], [f64; 3]) {
            #(#stmts)*
            (#pe, [#(#d3e),*], [#(#d1e),*])
        }
        /// [`sa_witness`] at four `tau` at once (from [`sa_atoms4`]): lane by lane its bits.
        pub fn sa_witness4(a: &SaAtoms4, w: &[f64; 6]) -> crate::kernel::WitnessPolys4 {
            #(#stmts4)*
            (#pe4, [#(#d3e4),*], [#(#d1e4),*])
        }
    }
}

/// The extrema over tau in [0, 1] of `T_i = P_i / D^3`, straight-line: the ends and every
/// root of `N_i`.
pub(crate) fn emit_sa_extrema(shape: Shape) -> TokenStream {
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
        pub fn sa_extrema(p: &[f64; #npl], d: &[f64; #ndl], n: &[f64; #nnl]) -> crate::poly::extrema::Extremum {
            let r = super::#m::unit_roots(n);
            let v0 = t_at(p, d, 0.0);
            let v1 = t_at(p, d, 1.0);
            let mut hi = (v0, 0.0);
            let mut lo = (v0, 0.0);
            if v1 > hi.0 { hi = (v1, 1.0); }
            if v1 < lo.0 { lo = (v1, 1.0); }
            #(#cands)*
            crate::poly::extrema::Extremum { min: lo.0, at_min: lo.1, max: hi.0, at_max: hi.1 }
        }
    }
}
