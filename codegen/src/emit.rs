//! Emission of straight-line Rust from a [`Graph`]: `let` bindings for shared nodes, everything
//! else inlined, parentheses exactly where Rust's precedence needs them to keep the graph's
//! evaluation order (floating-point addition is not associative, so `a + (b + c)` keeps its
//! parentheses).

use crate::graph::{BinOp, Graph, Kind, Node, NodeId, UnOp};
use proc_macro2::{Ident, Literal, Span, TokenStream};
use quote::quote;
use std::str::FromStr;

/// A single-use subexpression nested deeper than this is still bound by a `let`, to keep every
/// generated expression shallow for the parser and formatter (values are unchanged).
pub const MAX_INLINE_DEPTH: u32 = 48;

/// Precedence of an emitted expression, lowest first.
#[derive(Clone, Copy, PartialEq, Eq, PartialOrd, Ord, Debug)]
enum Prec {
    /// `if c { a } else { b }`: parenthesised as any operand.
    Cond,
    /// `a < b`.
    Cmp,
    /// `a + b`, `a - b`.
    Sum,
    /// `a * b`, `a / b`.
    Product,
    /// `-a`.
    Unary,
    /// Names, literals, calls, indexing, field access, parenthesised expressions.
    Atom,
}

#[derive(Clone)]
struct Expr {
    tokens: TokenStream,
    prec: Prec,
    depth: u32,
}

impl Expr {
    fn atom(tokens: TokenStream) -> Self {
        Expr {
            tokens,
            prec: Prec::Atom,
            depth: 0,
        }
    }

    /// The tokens, parenthesised unless the precedence is at least `min`.
    fn at_least(&self, min: Prec) -> TokenStream {
        let t = &self.tokens;
        if self.prec >= min {
            t.clone()
        } else {
            quote!((#t))
        }
    }
}

/// A float literal that parses back to exactly the same bits: the shortest round-trip decimal
/// (`{:?}`) with an `f64` suffix, e.g. `0.1f64`, `1e-7f64`, `-2.5f64`; `f64::INFINITY` and
/// `f64::NAN` for the non-finite values.
///
/// ```
/// use codegen::float_literal;
/// assert_eq!(float_literal(0.1).to_string(), "0.1f64");
/// assert_eq!(float_literal(-2.5).to_string(), "- 2.5f64");
/// assert_eq!(float_literal(1e300).to_string(), "1e300f64");
/// ```
pub fn float_literal(x: f64) -> TokenStream {
    if x.is_nan() {
        return quote!(f64::NAN);
    }
    if x.is_infinite() {
        return if x > 0.0 {
            quote!(f64::INFINITY)
        } else {
            quote!(f64::NEG_INFINITY)
        };
    }
    let text = format!("{:?}f64", x.abs());
    let lit = Literal::from_str(&text).expect("Debug of a finite f64 is a float literal");
    if x.is_sign_negative() {
        quote!(-#lit)
    } else {
        quote!(#lit)
    }
}

impl Graph {
    /// Straight-line Rust for the given outputs: `let` statements (`let t0: f64 = ...;`, or
    /// `: bool` for comparisons) for every node used more than once (named `t0`, `t1`, ... in
    /// dependency order), single-use nodes inlined; returns (statements, output expressions).
    /// Inputs and constants are always inlined. A single-use node nested deeper than
    /// [`MAX_INLINE_DEPTH`] is bound as well. Input expressions must not use the names `t0`,
    /// `t1`, ... (see [`Graph::emit_with_prefix`]).
    pub fn emit(&self, outputs: &[NodeId]) -> (Vec<TokenStream>, Vec<TokenStream>) {
        self.emit_with_prefix(outputs, "t")
    }

    /// As [`Graph::emit`], with the bound names `{prefix}0`, `{prefix}1`, ...
    ///
    /// # Panics
    /// Panics if `prefix` followed by digits is not a Rust identifier.
    pub fn emit_with_prefix(
        &self,
        outputs: &[NodeId],
        prefix: &str,
    ) -> (Vec<TokenStream>, Vec<TokenStream>) {
        let (lets, outs) = self.emit_tagged(outputs, prefix);
        (lets.into_iter().map(|(_, t)| t).collect(), outs)
    }

    /// As [`Graph::emit_with_prefix`], each `let` with the index of the node it binds.
    fn emit_tagged(
        &self,
        outputs: &[NodeId],
        prefix: &str,
    ) -> (Vec<(usize, TokenStream)>, Vec<TokenStream>) {
        let n = self.len();
        let mut uses = vec![0u32; n];
        let mut reachable = vec![false; n];
        let mut stack: Vec<NodeId> = outputs.to_vec();
        for o in outputs {
            uses[o.index()] += 1;
        }
        while let Some(id) = stack.pop() {
            if std::mem::replace(&mut reachable[id.index()], true) {
                continue;
            }
            for op in self.operands(id) {
                uses[op.index()] += 1;
                if !reachable[op.index()] {
                    stack.push(op);
                }
            }
        }
        let mut exprs: Vec<Option<Expr>> = vec![None; n];
        let mut bound = vec![false; n];
        let mut statements = Vec::new();
        let mut next_name = 0usize;
        for i in 0..n {
            if !reachable[i] {
                continue;
            }
            let id = NodeId(i as u32);
            let e = self
                .render_product_call(id, &exprs, &bound)
                .unwrap_or_else(|| self.render(id, &exprs));
            let leaf = matches!(
                self.node(id),
                Node::Input(_) | Node::Const(_) | Node::Bool(_)
            );
            let bind = !leaf && (uses[i] > 1 || e.depth > MAX_INLINE_DEPTH);
            if bind {
                let name = Ident::new(&format!("{prefix}{next_name}"), Span::call_site());
                next_name += 1;
                let ty = match self.kind(id) {
                    Kind::Float => quote!(f64),
                    Kind::Bool => quote!(bool),
                };
                let body = &e.tokens;
                statements.push((i, quote!(let #name: #ty = #body;)));
                exprs[i] = Some(Expr::atom(quote!(#name)));
                bound[i] = true;
            } else {
                exprs[i] = Some(e);
            }
        }
        let outs = outputs
            .iter()
            .map(|o| exprs[o.index()].as_ref().expect("reachable").tokens.clone())
            .collect();
        (statements, outs)
    }

    /// As [`Graph::emit`], as statements only, for outputs that are assigned: `lhs = expr;`
    /// for each `(lhs, output)` in the order given, each preceded by the `let` bindings it is
    /// the first to need (not all bindings up front). The values are the same; what changes is
    /// how long each bound value lives: with outputs ordered so that those sharing
    /// subexpressions are adjacent, few values are live at once, which on a core whose f64
    /// arithmetic is library calls saves spilling them around every call; and the outputs can
    /// go straight into the caller's memory (`&mut` places), with no temporary array.
    pub fn emit_assignments(&self, outputs: &[(TokenStream, NodeId)]) -> Vec<TokenStream> {
        let ids: Vec<NodeId> = outputs.iter().map(|(_, id)| *id).collect();
        let (lets, exprs) = self.emit_tagged(&ids, "t");
        // The `let` of each bound node.
        let slot: std::collections::HashMap<usize, usize> =
            lets.iter().enumerate().map(|(k, (n, _))| (*n, k)).collect();
        let mut done = vec![false; lets.len()];
        let mut out = Vec::new();
        for ((lhs, id), expr) in outputs.iter().zip(&exprs) {
            // The bound nodes this output needs, transitively, not yet emitted.
            let mut need = Vec::new();
            let mut stack = vec![*id];
            let mut seen = std::collections::HashSet::new();
            while let Some(n) = stack.pop() {
                if !seen.insert(n) {
                    continue;
                }
                if let Some(&k) = slot.get(&n.index()) {
                    if done[k] {
                        continue;
                    }
                    need.push(k);
                }
                stack.extend(self.operands(n));
            }
            need.sort_unstable();
            for k in need {
                done[k] = true;
                out.push(lets[k].1.clone());
            }
            out.push(quote!(#lhs = #expr;));
        }
        out
    }

    /// Operands of a node.
    pub(crate) fn operands(&self, id: NodeId) -> Vec<NodeId> {
        match *self.node(id) {
            Node::Input(_) | Node::Const(_) | Node::Bool(_) => vec![],
            Node::Unary(_, a) => vec![a],
            Node::Binary(_, a, b) | Node::Lt(a, b) => vec![a, b],
            Node::Select(c, a, b) => vec![c, a, b],
        }
    }

    /// `a * b + c` (either order), `a * b - c` or `c - a * b` as a call of
    /// [`Graph::call_products_through`]'s functions, when set and `a * b` is not bound.
    /// The deepest operand is the first argument.
    fn render_product_call(
        &self,
        id: NodeId,
        exprs: &[Option<Expr>],
        bound: &[bool],
    ) -> Option<Expr> {
        let path = self.product_calls.as_ref()?;
        let Node::Binary(op @ (BinOp::Add | BinOp::Sub), a, b) = *self.node(id) else {
            return None;
        };
        // The operands of `x` if it is a product inlined into its one use.
        let product = |x: NodeId| match *self.node(x) {
            Node::Binary(BinOp::Mul, p, q) if !bound[x.index()] => Some((p, q)),
            _ => None,
        };
        let get = |x: NodeId| {
            exprs[x.index()]
                .as_ref()
                .expect("operands precede their users")
        };
        let (f, (p, q), c) = match (op, product(a), product(b)) {
            (BinOp::Add, Some(pq), _) => (quote!(prod_plus), pq, b),
            (BinOp::Add, None, Some(pq)) => (quote!(prod_plus), pq, a),
            (BinOp::Sub, Some(pq), _) => (quote!(prod_minus), pq, b),
            (BinOp::Sub, None, Some(pq)) => (quote!(minus_prod), pq, a),
            _ => return None,
        };
        let (mut p, mut q, c) = (get(p), get(q), get(c));
        // The deeper factor first (`a * b` is `b * a` bit for bit): where the functions are
        // library calls, a nested call's result is then already where the first argument
        // goes. For the same reason, with `c` the deepest, `c + a * b` is `plus_prod(c, a, b)`
        // and `a * b - c` is `take_from_prod(c, a, b)`.
        if q.depth > p.depth {
            std::mem::swap(&mut p, &mut q);
        }
        let f = match f.to_string().as_str() {
            "prod_plus" if c.depth > p.depth => quote!(plus_prod),
            "prod_minus" if c.depth > p.depth => quote!(take_from_prod),
            _ => f,
        };
        let depth = p.depth.max(q.depth).max(c.depth) + 2;
        let (tp, tq, tc) = (&p.tokens, &q.tokens, &c.tokens);
        let name = f.to_string();
        let tokens = if matches!(name.as_str(), "minus_prod" | "plus_prod" | "take_from_prod") {
            quote!(#path::#f(#tc, #tp, #tq))
        } else {
            quote!(#path::#f(#tp, #tq, #tc))
        };
        Some(Expr {
            tokens,
            prec: Prec::Atom,
            depth,
        })
    }

    fn render(&self, id: NodeId, exprs: &[Option<Expr>]) -> Expr {
        let get = |x: NodeId| {
            exprs[x.index()]
                .as_ref()
                .expect("operands precede their users")
        };
        match self.node(id) {
            Node::Input(_) => Expr::atom(self.inputs[&id].tokens.clone()),
            Node::Const(bits) => {
                let x = f64::from_bits(*bits);
                let prec = if x.is_sign_negative() && !x.is_nan() {
                    Prec::Unary
                } else {
                    Prec::Atom
                };
                Expr {
                    tokens: float_literal(x),
                    prec,
                    depth: 0,
                }
            }
            Node::Bool(b) => Expr::atom(if *b { quote!(true) } else { quote!(false) }),
            Node::Unary(op, a) => {
                let a = get(*a);
                let depth = a.depth + 1;
                match op {
                    UnOp::Neg => {
                        // `-(-x)` is folded away; parenthesise anything that is not an atom or
                        // a product so `-` binds as in the graph.
                        let t = a.at_least(Prec::Atom);
                        Expr {
                            tokens: quote!(-#t),
                            prec: Prec::Unary,
                            depth,
                        }
                    }
                    UnOp::Sqrt | UnOp::Cbrt | UnOp::Abs => {
                        let f = match op {
                            UnOp::Sqrt => quote!(libm::sqrt),
                            UnOp::Cbrt => quote!(libm::cbrt),
                            _ => quote!(libm::fabs),
                        };
                        let t = &a.tokens;
                        Expr {
                            tokens: quote!(#f(#t)),
                            prec: Prec::Atom,
                            depth,
                        }
                    }
                }
            }
            Node::Binary(op, a, b) => {
                let (a, b) = (get(*a), get(*b));
                let depth = a.depth.max(b.depth) + 1;
                let (prec, sym) = match op {
                    BinOp::Add => (Prec::Sum, quote!(+)),
                    BinOp::Sub => (Prec::Sum, quote!(-)),
                    BinOp::Mul => (Prec::Product, quote!(*)),
                    BinOp::Div => (Prec::Product, quote!(/)),
                    BinOp::Min | BinOp::Max => {
                        let f = if *op == BinOp::Min {
                            quote!(f64::min)
                        } else {
                            quote!(f64::max)
                        };
                        let (ta, tb) = (&a.tokens, &b.tokens);
                        return Expr {
                            tokens: quote!(#f(#ta, #tb)),
                            prec: Prec::Atom,
                            depth,
                        };
                    }
                };
                // Left operand: same precedence binds left-to-right, no parentheses needed.
                let ta = a.at_least(prec);
                // Right operand: parenthesised at equal precedence (a - (b - c), a / (b * c)).
                let tb = b.at_least(next(prec));
                Expr {
                    tokens: quote!(#ta #sym #tb),
                    prec,
                    depth,
                }
            }
            Node::Lt(a, b) => {
                let (a, b) = (get(*a), get(*b));
                let ta = a.at_least(Prec::Sum);
                let tb = b.at_least(Prec::Sum);
                Expr {
                    tokens: quote!(#ta < #tb),
                    prec: Prec::Cmp,
                    depth: a.depth.max(b.depth) + 1,
                }
            }
            Node::Select(c, a, b) => {
                let (c, a, b) = (get(*c), get(*a), get(*b));
                let tc = c.at_least(Prec::Cmp);
                let (ta, tb) = (&a.tokens, &b.tokens);
                Expr {
                    tokens: quote!(if #tc { #ta } else { #tb }),
                    prec: Prec::Cond,
                    depth: c.depth.max(a.depth).max(b.depth) + 1,
                }
            }
        }
    }
}

/// The next higher precedence (for right operands of left-associative operators).
fn next(p: Prec) -> Prec {
    match p {
        Prec::Cond => Prec::Cmp,
        Prec::Cmp => Prec::Sum,
        Prec::Sum => Prec::Product,
        Prec::Product => Prec::Unary,
        Prec::Unary | Prec::Atom => Prec::Atom,
    }
}
