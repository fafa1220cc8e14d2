//! Interpreter of a [`Graph`] in `f64`, performing exactly the operations the emitted code
//! performs, in the same order (for tests: emitted code and interpreter agree to the bit, except
//! that `cbrt` here is `f64::cbrt`, which may differ from `libm::cbrt` in the last place).

use crate::graph::{BinOp, Graph, Node, NodeId, UnOp};

impl Graph {
    /// Value of `node`, with each input looked up by the expression text it was first created
    /// with (as passed to [`Graph::input`], trimmed). Booleans evaluate to `1.0` / `0.0`.
    /// Only the inputs `node` depends on are looked up.
    pub fn eval_f64(&self, node: NodeId, inputs: &dyn Fn(&str) -> f64) -> f64 {
        self.eval_many_f64(&[node], inputs)[0]
    }

    /// Values of several nodes at once (inputs looked up once each).
    pub fn eval_many_f64(&self, nodes: &[NodeId], inputs: &dyn Fn(&str) -> f64) -> Vec<f64> {
        let top = nodes.iter().map(|n| n.index() + 1).max().unwrap_or(0);
        let mut reachable = vec![false; top];
        let mut stack: Vec<NodeId> = nodes.to_vec();
        while let Some(id) = stack.pop() {
            if std::mem::replace(&mut reachable[id.index()], true) {
                continue;
            }
            stack.extend(self.operands(id));
        }
        let mut val = vec![0.0f64; top];
        for i in 0..top {
            if !reachable[i] {
                continue;
            }
            let id = NodeId(i as u32);
            let v = |x: NodeId| val[x.index()];
            val[i] = match *self.node(id) {
                Node::Input(_) => inputs(&self.inputs[&id].text),
                Node::Const(bits) => f64::from_bits(bits),
                Node::Bool(b) => f64::from(u8::from(b)),
                Node::Unary(op, a) => {
                    let a = v(a);
                    match op {
                        UnOp::Neg => -a,
                        UnOp::Sqrt => a.sqrt(),
                        UnOp::Cbrt => a.cbrt(),
                        UnOp::Abs => a.abs(),
                    }
                }
                Node::Binary(op, a, b) => {
                    let (a, b) = (v(a), v(b));
                    match op {
                        BinOp::Add => a + b,
                        BinOp::Sub => a - b,
                        BinOp::Mul => a * b,
                        BinOp::Div => a / b,
                        BinOp::Min => a.min(b),
                        BinOp::Max => a.max(b),
                    }
                }
                Node::Lt(a, b) => f64::from(u8::from(v(a) < v(b))),
                Node::Select(c, a, b) => {
                    if v(c) != 0.0 {
                        v(a)
                    } else {
                        v(b)
                    }
                }
            };
        }
        nodes.iter().map(|n| val[n.index()]).collect()
    }
}
