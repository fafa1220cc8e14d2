//! The symbols of the derivation and the normalised thrusts (23) under the hover inputs (28).

use crate::hermite;
use codegen::{q, Poly, Symbols, Var, Q};

/// A degree pair of the reference polynomials (17)/(18).
#[derive(Clone, Copy, Debug, PartialEq, Eq)]
pub enum Pair {
    /// z, yaw degree 3; x, y degree 7.
    D37,
    /// z, yaw degree 5; x, y degree 9.
    D59,
}

impl Pair {
    /// Both pairs.
    pub const ALL: [Pair; 2] = [Pair::D37, Pair::D59];
    /// Highest boundary derivative of z and yaw.
    pub fn k_z(self) -> usize {
        match self {
            Pair::D37 => 1,
            Pair::D59 => 2,
        }
    }
    /// Highest boundary derivative of x and y.
    pub fn k_xy(self) -> usize {
        match self {
            Pair::D37 => 3,
            Pair::D59 => 4,
        }
    }
    /// Number of coefficients of a thrust polynomial in tau: x'''' has degree
    /// `2 k_xy + 1 - 4`, above z'' (degree `2 k_z - 1`).
    pub fn nt(self) -> usize {
        2 * self.k_xy() - 2
    }
    /// Name of the generated module.
    pub fn module(self) -> &'static str {
        match self {
            Pair::D37 => "d37",
            Pair::D59 => "d59",
        }
    }
    /// `"3/7"` or `"5/9"`.
    pub fn name(self) -> &'static str {
        match self {
            Pair::D37 => "3/7",
            Pair::D59 => "5/9",
        }
    }
}

/// Flat outputs in the order of the generated arrays: F1 = z, F2 = x, F3 = y, F4 = yaw.
pub const AXES: [&str; 4] = ["z", "x", "y", "yaw"];
/// Entries per axis in `planner::FlatState`.
pub const AXIS_LEN: [usize; 4] = [3, 5, 5, 3];
/// Signs of (u2, u3, u4) in T_i of (23).
pub const SIGNS: [[i64; 3]; 4] = [[-1, -1, 1], [-1, 1, -1], [1, 1, 1], [1, -1, -1]];

/// Every symbol of the derivation, with the Rust expression it stands for in generated code.
pub struct Syms {
    /// The symbol table.
    pub table: Symbols,
    /// Normalised time.
    pub tau: Var,
    /// `1 / t_f`.
    pub s: Var,
    /// `t_f` (for the flat coefficients, which are polynomials in it).
    pub tf: Var,
    /// `start.<axis>[j]`, per axis of [`AXES`].
    pub start: [Vec<Var>; 4],
    /// `goal.<axis>[j]`.
    pub goal: [Vec<Var>; 4],
    /// `w = [1/u1max, 1/u2max, 1/u3max, 1/u4max, g, 1/g]`.
    pub w: [Var; 6],
}

impl Syms {
    /// All symbols.
    pub fn new() -> Self {
        let mut table = Symbols::new();
        let tau = table.var("tau");
        let s = table.var("s");
        let tf = table.var("tf");
        let mut mk = |end: &str| -> [Vec<Var>; 4] {
            core::array::from_fn(|a| {
                (0..AXIS_LEN[a])
                    .map(|j| table.var(&format!("{end}_{}_{j}", AXES[a])))
                    .collect()
            })
        };
        let start = mk("start");
        let goal = mk("goal");
        let w = core::array::from_fn(|i| table.var(&format!("w_{i}")));
        Syms {
            table,
            tau,
            s,
            tf,
            start,
            goal,
            w,
        }
    }

    /// The Rust expression (over the generated functions' arguments) of a symbol.
    pub fn rust_expr(&self, v: Var) -> String {
        let name = self.table.name(v);
        if let Some(rest) = name
            .strip_prefix("start_")
            .or_else(|| name.strip_prefix("goal_"))
        {
            let end = if name.starts_with("start_") {
                "start"
            } else {
                "goal"
            };
            let (axis, j) = rest.rsplit_once('_').expect("symbol names are axis_j");
            format!("{end}.{axis}[{j}]")
        } else if let Some(i) = name.strip_prefix("w_") {
            format!("w[{i}]")
        } else {
            name.to_string()
        }
    }

    /// The reference polynomial of axis `a` (index into [`AXES`]) for `pair`, in (tau, s).
    pub fn reference(&self, pair: Pair, a: usize) -> Poly {
        let k = if a == 1 || a == 2 {
            pair.k_xy()
        } else {
            pair.k_z()
        };
        hermite::reference(
            k,
            self.tau,
            self.s,
            &self.start[a][..=k],
            &self.goal[a][..=k],
        )
    }
}

impl Default for Syms {
    fn default() -> Self {
        Self::new()
    }
}

/// The normalised hover inputs `u_k / u_kmax` of (28), weighted as they enter (23):
/// `[u1/u1max, u2/(2 u2max), u3/(2 u3max), u4/(2 u4max)]`, polynomials in (tau, s).
pub fn weighted_inputs(sy: &Syms, pair: Pair) -> [Poly; 4] {
    let d = |a: usize, r: u32| hermite::time_derivative(&sy.reference(pair, a), r, sy.tau, sy.s);
    let w = |i: usize| Poly::var(sy.w[i]);
    let half = Poly::constant(q(1, 2));
    // u1 = F1'' + g
    let u1 = &(&d(0, 2) + &w(4)) * &w(0);
    // u2 = F2'''' / g
    let u2 = &(&(&d(1, 4) * &w(5)) * &w(1)) * &half;
    // u3 = -F3'''' / g
    let u3 = &(&(&d(2, 4) * &w(5)) * &w(2)) * &Poly::constant(q(-1, 2));
    // u4 = F4''
    let u4 = &(&d(3, 2) * &w(3)) * &half;
    [u1, u2, u3, u4]
}

/// The nominal normalised thrusts `T_i` of (23) under (28), polynomials in (tau, s).
pub fn thrusts(sy: &Syms, pair: Pair) -> [Poly; 4] {
    let u = weighted_inputs(sy, pair);
    core::array::from_fn(|i| {
        let mut t = u[0].clone();
        for k in 0..3 {
            let sign = Poly::constant(Q::from_integer(SIGNS[i][k].into()));
            t = &t + &(&sign * &u[k + 1]);
        }
        t
    })
}

/// `c[j][p]`: the coefficient polynomial (in boundary values and weights) of `tau^j s^p`.
pub fn collect_tau_s(sy: &Syms, t: &Poly, nt: usize) -> Vec<[Poly; 5]> {
    let by_tau = t.coeffs_in(sy.tau);
    (0..nt)
        .map(|j| {
            let cj = by_tau.get(&(j as i32)).cloned().unwrap_or_else(Poly::zero);
            let by_s = cj.coeffs_in(sy.s);
            core::array::from_fn(|p| by_s.get(&(p as i32)).cloned().unwrap_or_else(Poly::zero))
        })
        .collect()
}

/// Check that a thrust polynomial has only the powers the kernel expects.
pub fn powers_in_range(sy: &Syms, t: &Poly, nt: usize) -> bool {
    let tau_ok = t
        .degree_in(sy.tau)
        .is_none_or(|(lo, hi)| lo >= 0 && (hi as usize) < nt);
    let s_ok = t.degree_in(sy.s).is_none_or(|(lo, hi)| lo >= 0 && hi <= 4);
    tau_ok && s_ok
}
