//! Expression graph with hash-consing, the intermediate form between exact polynomials and
//! straight-line Rust.
//!
//! Every node is created through a method of [`Graph`] that first folds constants and applies
//! exact floating-point identities, then looks the node up in a hash table: building the same
//! subexpression twice returns the same [`NodeId`], which is how common subexpressions are
//! shared. Nodes are stored in creation order, so operands always have smaller ids than the
//! nodes using them (a topological order, used by emission and the interpreter).
//!
//! Simplifications applied (all exact in IEEE 754 arithmetic for finite, nonzero-signed
//! values; the generated code only ever sees finite values):
//! - constant operands are folded (`+ - * /`, `sqrt`, `abs`, `min`, `max`, `<`, `select`);
//!   `cbrt` of a constant is not folded, since the run-time `libm::cbrt` is not guaranteed
//!   correctly rounded;
//! - `x + 0`, `x - 0`, `x * 1`, `x / 1` give `x`; `x * 0` and `0 / x` give `0`; `0 - x` is `-x`;
//! - negations move outward: `(-a) * b` is `-(a * b)`, `(-a) / b` is `-(a / b)`, `-(-a)` is `a`,
//!   and `a + (-b)` is `a - b`, `a - (-b)` is `a + b`; negative constants count as negations;
//! - `+`, `*`, `min`, `max` order their operands (constants first, then by id: commutativity);
//! - `select(c, x, x)` is `x`.

use crate::rational::{q_to_f64, Q};
use proc_macro2::TokenStream;
use std::collections::HashMap;

/// Handle of a node of a [`Graph`].
#[derive(Clone, Copy, PartialEq, Eq, Hash, Debug, PartialOrd, Ord)]
pub struct NodeId(pub(crate) u32);

impl NodeId {
    /// Position of the node in its graph (creation order).
    pub fn index(self) -> usize {
        self.0 as usize
    }
}

/// Unary floating-point operations.
#[derive(Clone, Copy, PartialEq, Eq, Hash, Debug)]
pub(crate) enum UnOp {
    Neg,
    Sqrt,
    Cbrt,
    Abs,
}

/// Binary floating-point operations.
#[derive(Clone, Copy, PartialEq, Eq, Hash, Debug)]
pub(crate) enum BinOp {
    Add,
    Sub,
    Mul,
    Div,
    Min,
    Max,
}

/// A node. `Const` holds the bits of an `f64` so that `Eq`/`Hash` are exact.
#[derive(Clone, PartialEq, Eq, Hash, Debug)]
pub(crate) enum Node {
    /// A Rust expression of the enclosing function's arguments, by its normalised token text.
    Input(String),
    Const(u64),
    Bool(bool),
    Unary(UnOp, NodeId),
    Binary(BinOp, NodeId, NodeId),
    Lt(NodeId, NodeId),
    Select(NodeId, NodeId, NodeId),
}

/// Type of a node's value.
#[derive(Clone, Copy, PartialEq, Eq, Hash, Debug)]
pub enum Kind {
    /// `f64`.
    Float,
    /// `bool` (from [`Graph::lt`]).
    Bool,
}

/// An input expression: as written by the caller, and as tokens ready to splice.
#[derive(Clone, Debug)]
pub(crate) struct InputExpr {
    pub(crate) text: String,
    pub(crate) tokens: TokenStream,
}

/// Expression graph with hash-consing (common subexpressions shared), for straight-line code.
///
/// ```
/// use codegen::Graph;
/// let mut g = Graph::new();
/// let x = g.input("x");
/// let y = g.input("y");
/// let s1 = g.add(x, y);
/// let s2 = g.add(y, x); // same node: + is commutative
/// assert_eq!(s1, s2);
/// let p = g.mul(s1, s2);
/// let (lets, outs) = g.emit(&[p]);
/// assert_eq!(lets.len(), 1); // x + y is used twice, so it is bound once
/// assert_eq!(g.eval_f64(p, &|name| if name == "x" { 1.0 } else { 2.0 }), 9.0);
/// # let _ = outs;
/// ```
#[derive(Clone, Debug, Default)]
pub struct Graph {
    pub(crate) nodes: Vec<Node>,
    pub(crate) kinds: Vec<Kind>,
    index: HashMap<Node, NodeId>,
    pub(crate) inputs: HashMap<NodeId, InputExpr>,
    /// Where [`Graph::emit`] calls `prod_plus`, `prod_minus` and `minus_prod` for a product
    /// summed once (see [`Graph::call_products_through`]); `None`: operators only.
    pub(crate) product_calls: Option<TokenStream>,
}

/// True if the expression needs no parentheses as an operand of any operator.
fn is_atomic(e: &syn::Expr) -> bool {
    matches!(
        e,
        syn::Expr::Path(_)
            | syn::Expr::Field(_)
            | syn::Expr::Index(_)
            | syn::Expr::MethodCall(_)
            | syn::Expr::Call(_)
            | syn::Expr::Paren(_)
            | syn::Expr::Macro(_)
    ) || matches!(e, syn::Expr::Lit(l) if !matches!(l.lit, syn::Lit::Verbatim(_)))
}

impl Graph {
    /// An empty graph.
    pub fn new() -> Self {
        Self::default()
    }

    /// Emit a product that is summed once, `a * b + c`, `c + a * b`, `a * b - c` and
    /// `c - a * b` (with `a * b` not bound by a `let`), as a call `{path}::prod_plus(a, b, c)`
    /// or `{path}::plus_prod(c, a, b)` (both `a * b + c`), `{path}::prod_minus(a, b, c)` or
    /// `{path}::take_from_prod(c, a, b)` (both `a * b - c`), or `{path}::minus_prod(c, a, b)`
    /// (`c - a * b`), functions the caller provides, which must compute
    /// exactly that: the product rounded, then the sum rounded (not a fused multiply-add), so
    /// the values are those of the operators. (Addition and multiplication are commutative in
    /// IEEE 754, so `c + a * b` is `prod_plus(a, b, c)` bit for bit, and `b * a` is `a * b`.)
    /// The deepest operand is passed first. Where
    /// floating point is a library call (a core without a double-precision FPU), one call of
    /// such a function in place of two operators saves the moves of the intermediate result;
    /// elsewhere the functions are inlined and the code is the operators'.
    ///
    /// # Panics
    /// Panics if `path` does not parse as a Rust path.
    pub fn call_products_through(&mut self, path: &str) {
        let p: syn::Path = syn::parse_str(path)
            .unwrap_or_else(|e| panic!("codegen::Graph: {path:?} is not a path: {e}"));
        self.product_calls = Some(quote::quote!(#p));
    }

    /// Number of nodes.
    pub fn len(&self) -> usize {
        self.nodes.len()
    }

    /// True if no node was created.
    pub fn is_empty(&self) -> bool {
        self.nodes.is_empty()
    }

    /// Type of the value of `id`.
    pub fn kind(&self, id: NodeId) -> Kind {
        self.kinds[id.index()]
    }

    pub(crate) fn node(&self, id: NodeId) -> &Node {
        &self.nodes[id.index()]
    }

    /// The value of `id` if it is a floating-point constant.
    pub fn as_constant(&self, id: NodeId) -> Option<f64> {
        match self.node(id) {
            Node::Const(bits) => Some(f64::from_bits(*bits)),
            _ => None,
        }
    }

    fn intern(&mut self, node: Node, kind: Kind) -> NodeId {
        if let Some(id) = self.index.get(&node) {
            return *id;
        }
        let id = NodeId(u32::try_from(self.nodes.len()).expect("codegen::Graph: too many nodes"));
        self.nodes.push(node.clone());
        self.kinds.push(kind);
        self.index.insert(node, id);
        id
    }

    fn expect_float(&self, id: NodeId, what: &str) {
        assert!(
            self.kind(id) == Kind::Float,
            "codegen::Graph::{what}: operand {id:?} is a boolean, expected f64"
        );
    }

    /// An input: a Rust expression of the enclosing function's arguments, such as `b[3]`, `s` or
    /// `v.inv_u1`. Equal token sequences give the same node (`b[3]` and `b [3]` are one input).
    /// An expression that is not atomic (e.g. `a + b`) is parenthesised when emitted.
    ///
    /// # Panics
    /// Panics if `rust_expr` does not parse as a Rust expression (see [`Graph::try_input`]).
    pub fn input(&mut self, rust_expr: &str) -> NodeId {
        self.try_input(rust_expr).unwrap_or_else(|e| {
            panic!("codegen::Graph::input: {rust_expr:?} is not a Rust expression: {e}")
        })
    }

    /// As [`Graph::input`], with a parse error instead of a panic.
    pub fn try_input(&mut self, rust_expr: &str) -> Result<NodeId, syn::Error> {
        let expr: syn::Expr = syn::parse_str(rust_expr)?;
        let tokens = if is_atomic(&expr) {
            quote::quote!(#expr)
        } else {
            quote::quote!((#expr))
        };
        let key = tokens.to_string();
        let id = self.intern(Node::Input(key), Kind::Float);
        self.inputs.entry(id).or_insert_with(|| InputExpr {
            text: rust_expr.trim().to_owned(),
            tokens,
        });
        Ok(id)
    }

    /// The constant `c` (stored by its bits: `0.0` and `-0.0` are different nodes).
    pub fn constant(&mut self, c: f64) -> NodeId {
        self.intern(Node::Const(c.to_bits()), Kind::Float)
    }

    /// The rational `c` rounded to the nearest `f64` ([`q_to_f64`]).
    pub fn constant_q(&mut self, c: &Q) -> NodeId {
        self.constant(q_to_f64(c))
    }

    /// A boolean constant.
    pub fn boolean(&mut self, b: bool) -> NodeId {
        self.intern(Node::Bool(b), Kind::Bool)
    }

    /// If `id` is a negation (`-x` or a negative constant), the negated operand.
    fn negated(&mut self, id: NodeId) -> Option<NodeId> {
        match *self.node(id) {
            Node::Unary(UnOp::Neg, a) => Some(a),
            Node::Const(bits) if f64::from_bits(bits) < 0.0 => {
                Some(self.constant(-f64::from_bits(bits)))
            }
            _ => None,
        }
    }

    fn is_const(&self, id: NodeId, value: f64) -> bool {
        self.as_constant(id) == Some(value)
    }

    /// Canonical operand order of a commutative operation: constants first, then by id.
    fn ordered(&self, a: NodeId, b: NodeId) -> (NodeId, NodeId) {
        let key = |id: NodeId| (self.as_constant(id).is_none(), id);
        if key(a) <= key(b) {
            (a, b)
        } else {
            (b, a)
        }
    }

    /// `a + b`.
    pub fn add(&mut self, a: NodeId, b: NodeId) -> NodeId {
        self.expect_float(a, "add");
        self.expect_float(b, "add");
        if let (Some(x), Some(y)) = (self.as_constant(a), self.as_constant(b)) {
            return self.constant(x + y);
        }
        if self.is_const(a, 0.0) {
            return b;
        }
        if self.is_const(b, 0.0) {
            return a;
        }
        if let Some(nb) = self.negated(b) {
            return self.sub(a, nb);
        }
        if let Some(na) = self.negated(a) {
            return self.sub(b, na);
        }
        let (a, b) = self.ordered(a, b);
        self.intern(Node::Binary(BinOp::Add, a, b), Kind::Float)
    }

    /// `a - b`.
    pub fn sub(&mut self, a: NodeId, b: NodeId) -> NodeId {
        self.expect_float(a, "sub");
        self.expect_float(b, "sub");
        if let (Some(x), Some(y)) = (self.as_constant(a), self.as_constant(b)) {
            return self.constant(x - y);
        }
        if self.is_const(b, 0.0) {
            return a;
        }
        if self.is_const(a, 0.0) {
            return self.neg(b);
        }
        if let Some(nb) = self.negated(b) {
            return self.add(a, nb);
        }
        if let Some(na) = self.negated(a) {
            // -x - b = -(x + b)
            let s = self.add(na, b);
            return self.neg(s);
        }
        self.intern(Node::Binary(BinOp::Sub, a, b), Kind::Float)
    }

    /// `a * b`.
    pub fn mul(&mut self, a: NodeId, b: NodeId) -> NodeId {
        self.expect_float(a, "mul");
        self.expect_float(b, "mul");
        if let (Some(x), Some(y)) = (self.as_constant(a), self.as_constant(b)) {
            return self.constant(x * y);
        }
        if self.is_const(a, 0.0) || self.is_const(b, 0.0) {
            return self.constant(0.0);
        }
        if self.is_const(a, 1.0) {
            return b;
        }
        if self.is_const(b, 1.0) {
            return a;
        }
        if let Some(na) = self.negated(a) {
            let m = self.mul(na, b);
            return self.neg(m);
        }
        if let Some(nb) = self.negated(b) {
            let m = self.mul(a, nb);
            return self.neg(m);
        }
        let (a, b) = self.ordered(a, b);
        self.intern(Node::Binary(BinOp::Mul, a, b), Kind::Float)
    }

    /// `a / b`.
    pub fn div(&mut self, a: NodeId, b: NodeId) -> NodeId {
        self.expect_float(a, "div");
        self.expect_float(b, "div");
        if let (Some(x), Some(y)) = (self.as_constant(a), self.as_constant(b)) {
            return self.constant(x / y);
        }
        if self.is_const(b, 1.0) {
            return a;
        }
        if self.is_const(a, 0.0) {
            return a;
        }
        if let Some(na) = self.negated(a) {
            let d = self.div(na, b);
            return self.neg(d);
        }
        if let Some(nb) = self.negated(b) {
            let d = self.div(a, nb);
            return self.neg(d);
        }
        self.intern(Node::Binary(BinOp::Div, a, b), Kind::Float)
    }

    /// `-a`.
    pub fn neg(&mut self, a: NodeId) -> NodeId {
        self.expect_float(a, "neg");
        if let Some(x) = self.as_constant(a) {
            return self.constant(-x);
        }
        if let Node::Unary(UnOp::Neg, inner) = *self.node(a) {
            return inner;
        }
        self.intern(Node::Unary(UnOp::Neg, a), Kind::Float)
    }

    /// `sqrt(a)`, emitted as `libm::sqrt(a)`.
    pub fn sqrt(&mut self, a: NodeId) -> NodeId {
        self.expect_float(a, "sqrt");
        if let Some(x) = self.as_constant(a) {
            // IEEE 754 sqrt is correctly rounded, as is libm::sqrt: folding is exact.
            return self.constant(x.sqrt());
        }
        self.intern(Node::Unary(UnOp::Sqrt, a), Kind::Float)
    }

    /// `cbrt(a)`, emitted as `libm::cbrt(a)` (never folded).
    pub fn cbrt(&mut self, a: NodeId) -> NodeId {
        self.expect_float(a, "cbrt");
        self.intern(Node::Unary(UnOp::Cbrt, a), Kind::Float)
    }

    /// `|a|`, emitted as `libm::fabs(a)`.
    pub fn abs(&mut self, a: NodeId) -> NodeId {
        self.expect_float(a, "abs");
        if let Some(x) = self.as_constant(a) {
            return self.constant(x.abs());
        }
        match *self.node(a) {
            Node::Unary(UnOp::Abs, _) => return a,
            Node::Unary(UnOp::Neg, inner) => return self.abs(inner),
            _ => {}
        }
        self.intern(Node::Unary(UnOp::Abs, a), Kind::Float)
    }

    /// `min(a, b)`, emitted as `f64::min(a, b)`.
    pub fn min(&mut self, a: NodeId, b: NodeId) -> NodeId {
        self.expect_float(a, "min");
        self.expect_float(b, "min");
        if let (Some(x), Some(y)) = (self.as_constant(a), self.as_constant(b)) {
            return self.constant(x.min(y));
        }
        if a == b {
            return a;
        }
        let (a, b) = self.ordered(a, b);
        self.intern(Node::Binary(BinOp::Min, a, b), Kind::Float)
    }

    /// `max(a, b)`, emitted as `f64::max(a, b)`.
    pub fn max(&mut self, a: NodeId, b: NodeId) -> NodeId {
        self.expect_float(a, "max");
        self.expect_float(b, "max");
        if let (Some(x), Some(y)) = (self.as_constant(a), self.as_constant(b)) {
            return self.constant(x.max(y));
        }
        if a == b {
            return a;
        }
        let (a, b) = self.ordered(a, b);
        self.intern(Node::Binary(BinOp::Max, a, b), Kind::Float)
    }

    /// The boolean `a < b`.
    pub fn lt(&mut self, a: NodeId, b: NodeId) -> NodeId {
        self.expect_float(a, "lt");
        self.expect_float(b, "lt");
        if let (Some(x), Some(y)) = (self.as_constant(a), self.as_constant(b)) {
            return self.boolean(x < y);
        }
        self.intern(Node::Lt(a, b), Kind::Bool)
    }

    /// `if cond { then } else { els }`; `then` and `els` must have the same [`Kind`].
    ///
    /// # Panics
    /// Panics if `cond` is not boolean or the branches differ in kind.
    pub fn select(&mut self, cond: NodeId, then: NodeId, els: NodeId) -> NodeId {
        assert!(
            self.kind(cond) == Kind::Bool,
            "codegen::Graph::select: condition {cond:?} is not boolean"
        );
        let kind = self.kind(then);
        assert!(
            kind == self.kind(els),
            "codegen::Graph::select: branches {then:?} and {els:?} differ in type"
        );
        if let Node::Bool(b) = *self.node(cond) {
            return if b { then } else { els };
        }
        if then == els {
            return then;
        }
        self.intern(Node::Select(cond, then, els), kind)
    }

    /// Sum of `terms` from left to right (0 for none).
    pub fn sum(&mut self, terms: &[NodeId]) -> NodeId {
        let mut acc = self.constant(0.0);
        for &t in terms {
            acc = self.add(acc, t);
        }
        acc
    }

    /// `x^n` for any integer `n` by repeated squaring, with every intermediate power shared
    /// (`x^4 = x^2 * x^2`, `x^5 = x^4 * x`); `x^-n = (1/x)^n`; `x^0 = 1`.
    pub fn powi(&mut self, x: NodeId, n: i32) -> NodeId {
        self.expect_float(x, "powi");
        if n == 0 {
            return self.constant(1.0);
        }
        if n < 0 {
            let one = self.constant(1.0);
            let inv = self.div(one, x);
            return self.powi(
                inv,
                n.checked_neg()
                    .expect("codegen::Graph::powi: exponent overflow"),
            );
        }
        if n == 1 {
            return x;
        }
        if n % 2 == 0 {
            let h = self.powi(x, n / 2);
            self.mul(h, h)
        } else {
            let p = self.powi(x, n - 1);
            self.mul(p, x)
        }
    }
}
