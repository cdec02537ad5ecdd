//! The expression DAG code is generated from: every entry of the matrices lowered into one
//! hash-consed graph (equal subtrees are one node), repeated products and sums pulled out
//! greedily (the pair of factors, or of signed terms, that occurs in the most nodes becomes a
//! node of its own, until no pair occurs twice), and a schedule: each node used more than once
//! is a temporary, computed once, in the order a depth-first walk of the outputs (row by row)
//! first needs it; a node used once is written inline where it is used.
//!
//! Everything here is deterministic: node ids follow the order in which the lowering meets the
//! subtrees, ties between pairs are broken by their ids, and no hash map is iterated.

use std::collections::BTreeMap;

use num_bigint::BigInt;
use num_rational::BigRational;
use num_traits::ToPrimitive;
use rustc_hash::FxHashMap;

use crate::algebra::angle::AngleForm;
use crate::algebra::expr::Expr;
use crate::algebra::symbol::Symbol;

pub(crate) type Id = usize;

/// A node of the graph. Numbers are positive (signs live in [`Ref`] and in the terms of a
/// sum), by the bits of their `f64`.
#[derive(Clone, PartialEq, Eq, Hash, Debug)]
pub(crate) enum Node {
    /// The i-th input (joint values first, then parameters).
    Input(usize),
    /// A non-negative number (the bits of its `f64`).
    Num(u64),
    /// An angle: Σ n·x over inputs, plus a constant in radians (the bits of a signed `f64`).
    Angle(Vec<(i64, Id)>, Option<u64>),
    Cos(Id),
    Sin(Id),
    /// A product of at least two factors, sorted by id.
    Mul(Vec<Id>),
    /// A sum of at least two signed terms (`true`: subtracted), sorted by id.
    Add(Vec<(bool, Id)>),
    /// 1/x.
    Recip(Id),
}

impl Node {
    fn children(&self) -> Vec<Id> {
        match self {
            Node::Input(_) | Node::Num(_) => Vec::new(),
            Node::Angle(ts, _) => ts.iter().map(|(_, x)| *x).collect(),
            Node::Cos(x) | Node::Sin(x) | Node::Recip(x) => vec![*x],
            Node::Mul(fs) => fs.clone(),
            Node::Add(ts) => ts.iter().map(|(_, x)| *x).collect(),
        }
    }

    fn map_children(&self, f: &dyn Fn(Id) -> Id) -> Node {
        match self {
            Node::Input(_) | Node::Num(_) => self.clone(),
            Node::Angle(ts, c) => Node::Angle(ts.iter().map(|(n, x)| (*n, f(*x))).collect(), *c),
            Node::Cos(x) => Node::Cos(f(*x)),
            Node::Sin(x) => Node::Sin(f(*x)),
            Node::Recip(x) => Node::Recip(f(*x)),
            Node::Mul(fs) => {
                let mut v: Vec<Id> = fs.iter().map(|x| f(*x)).collect();
                v.sort_unstable();
                Node::Mul(v)
            }
            Node::Add(ts) => {
                let mut v: Vec<(bool, Id)> = ts.iter().map(|(s, x)| (*s, f(*x))).collect();
                v.sort_unstable_by_key(|(s, x)| (*x, *s));
                Node::Add(v)
            }
        }
    }

    /// Inputs and numbers are written where they are used, never as temporaries.
    pub(crate) fn is_leaf(&self) -> bool {
        matches!(self, Node::Input(_) | Node::Num(_))
    }
}

/// A signed reference to a node.
#[derive(Clone, Copy, PartialEq, Eq, Hash, Debug)]
pub(crate) struct Ref {
    pub(crate) neg: bool,
    pub(crate) id: Id,
}

impl Ref {
    fn pos(id: Id) -> Ref {
        Ref { neg: false, id }
    }
    fn flip(self, neg: bool) -> Ref {
        Ref {
            neg: self.neg != neg,
            id: self.id,
        }
    }
}

/// A symbol the graph does not know (the expression is not over the chain's inputs).
#[derive(Clone, Debug, PartialEq, Eq)]
pub(crate) struct UnknownSymbol(pub(crate) String);

/// The graph of every output entry.
#[derive(Clone, Debug, Default)]
pub(crate) struct Dag {
    nodes: Vec<Node>,
    index: FxHashMap<Node, Id>,
    /// Where a merged node went (itself when it was not merged).
    forward: Vec<Id>,
    inputs: Vec<Symbol>,
    pub(crate) outputs: Vec<Ref>,
}

/// The order in which the temporaries are computed, and which nodes are temporaries.
#[derive(Clone, Debug)]
pub(crate) struct Schedule {
    /// Temporaries in the order of computation.
    pub(crate) temps: Vec<Id>,
    /// How often each node is used (by other live nodes and the outputs).
    pub(crate) uses: Vec<usize>,
    /// The inputs the outputs depend on.
    pub(crate) used_inputs: Vec<bool>,
}

impl Dag {
    /// A graph over these inputs (joint values, then parameters).
    pub(crate) fn new(inputs: Vec<Symbol>) -> Dag {
        let mut d = Dag {
            inputs: inputs.clone(),
            ..Dag::default()
        };
        for i in 0..inputs.len() {
            d.intern(Node::Input(i));
        }
        d
    }

    pub(crate) fn node(&self, id: Id) -> &Node {
        &self.nodes[id]
    }

    fn intern(&mut self, n: Node) -> Id {
        if let Some(&id) = self.index.get(&n) {
            return id;
        }
        let id = self.nodes.len();
        self.nodes.push(n.clone());
        self.forward.push(id);
        self.index.insert(n, id);
        id
    }

    fn num(&mut self, v: f64) -> Ref {
        // −0.0 and 0.0 are one number.
        let neg = v < 0.0;
        let a = if v == 0.0 { 0.0 } else { v.abs() };
        Ref {
            neg,
            id: self.intern(Node::Num(a.to_bits())),
        }
    }

    /// Adds an output entry and returns its index.
    pub(crate) fn output(&mut self, e: &Expr) -> Result<usize, UnknownSymbol> {
        let r = self.lower(e)?;
        self.outputs.push(r);
        Ok(self.outputs.len() - 1)
    }

    fn input(&self, s: &Symbol) -> Result<Id, UnknownSymbol> {
        self.inputs
            .iter()
            .position(|t| t == s)
            .ok_or_else(|| UnknownSymbol(s.name().to_string()))
    }

    fn lower(&mut self, e: &Expr) -> Result<Ref, UnknownSymbol> {
        Ok(match e {
            Expr::Num(n) => self.num(n.to_f64()),
            Expr::Param(s) => Ref::pos(self.input(s)?),
            Expr::Cos(f) => {
                let a = self.angle(f)?;
                // The cosine of a constant angle (37°, 0.2 rad) is a number.
                if let Node::Num(b) = self.nodes[a.id] {
                    return Ok(self.num(f64::from_bits(b).cos()));
                }
                Ref::pos(self.intern(Node::Cos(a.id)))
            }
            Expr::Sin(f) => {
                let a = self.angle(f)?;
                if let Node::Num(b) = self.nodes[a.id] {
                    let v = f64::from_bits(b).sin();
                    return Ok(self.num(if a.neg { -v } else { v }));
                }
                Ref {
                    neg: a.neg,
                    id: self.intern(Node::Sin(a.id)),
                }
            }
            Expr::Pow(b, k) => {
                let base = self.lower(b)?;
                if *k == 0 {
                    return Ok(self.num(1.0));
                }
                let power = self.product(vec![base; k.unsigned_abs() as usize]);
                if *k > 0 {
                    power
                } else {
                    Ref {
                        neg: power.neg,
                        id: self.intern(Node::Recip(power.id)),
                    }
                }
            }
            Expr::Mul(fs) => {
                let mut refs = Vec::with_capacity(fs.len());
                for f in fs {
                    refs.push(self.lower(f)?);
                }
                self.product(refs)
            }
            Expr::Add(ts) => {
                let mut refs = Vec::with_capacity(ts.len());
                for t in ts {
                    refs.push(self.lower(t)?);
                }
                self.sum(refs)
            }
        })
    }

    /// The angle Σ n·x + constant: the input itself for ±x.
    fn angle(&mut self, f: &AngleForm) -> Result<Ref, UnknownSymbol> {
        let mut terms = Vec::with_capacity(f.terms().len());
        for (s, n) in f.terms() {
            terms.push((*n, self.input(s)?));
        }
        // The exact part reduced into [0°, 360°) exactly, then each constant atom.
        let turn = BigRational::from_integer(BigInt::from(360));
        let deg = f.deg() - (f.deg() / &turn).floor() * &turn;
        let mut c = deg.to_f64().unwrap_or(f64::NAN).to_radians();
        for (k, n) in f.consts() {
            c += *n as f64 * k.radians();
        }
        if c > std::f64::consts::PI {
            c -= 2.0 * std::f64::consts::PI;
        }
        let constant = (c != 0.0).then(|| c.to_bits());
        if constant.is_none()
            && let [(n, x)] = terms.as_slice()
            && n.abs() == 1
        {
            return Ok(Ref {
                neg: *n < 0,
                id: *x,
            });
        }
        if terms.is_empty() {
            return Ok(self.num(c));
        }
        let neg = terms[0].0 < 0;
        if neg {
            for t in &mut terms {
                t.0 = -t.0;
            }
        }
        let constant = constant.map(|b| {
            let v = f64::from_bits(b);
            (if neg { -v } else { v }).to_bits()
        });
        Ok(Ref {
            neg,
            id: self.intern(Node::Angle(terms, constant)),
        })
    }

    /// A product of signed factors: nested products flattened, ones dropped, zero absorbing.
    fn product(&mut self, refs: Vec<Ref>) -> Ref {
        let mut neg = false;
        let mut ids = Vec::with_capacity(refs.len());
        let mut coef = 1.0f64;
        let mut flat = Vec::with_capacity(refs.len());
        for r in refs {
            neg ^= r.neg;
            match &self.nodes[r.id] {
                Node::Mul(fs) => flat.extend(fs.iter().copied()),
                _ => flat.push(r.id),
            }
        }
        for id in flat {
            match &self.nodes[id] {
                Node::Num(b) => coef *= f64::from_bits(*b),
                _ => ids.push(id),
            }
        }
        if coef == 0.0 {
            return self.num(0.0);
        }
        if coef != 1.0 {
            let c = self.num(coef);
            ids.push(c.id);
        }
        ids.sort_unstable();
        let r = match ids.len() {
            0 => self.num(1.0),
            1 => Ref::pos(ids[0]),
            _ => Ref::pos(self.intern(Node::Mul(ids))),
        };
        r.flip(neg)
    }

    /// A sum of signed terms: nested sums flattened, zeros dropped, the sign normalised so that
    /// the term of the lowest id is added (x − y and y − x are one node).
    fn sum(&mut self, refs: Vec<Ref>) -> Ref {
        let mut terms: Vec<(bool, Id)> = Vec::with_capacity(refs.len());
        // Numbers are added up into one constant term.
        let mut constant = 0.0f64;
        for r in refs {
            match &self.nodes[r.id] {
                Node::Add(ts) => terms.extend(ts.iter().map(|(s, x)| (*s != r.neg, *x))),
                Node::Num(b) => {
                    let v = f64::from_bits(*b);
                    constant += if r.neg { -v } else { v };
                }
                _ => terms.push((r.neg, r.id)),
            }
        }
        if constant != 0.0 {
            let c = self.num(constant);
            terms.push((c.neg, c.id));
        }
        terms.sort_unstable_by_key(|(s, x)| (*x, *s));
        match terms.len() {
            0 => self.num(0.0),
            1 => Ref {
                neg: terms[0].0,
                id: terms[0].1,
            },
            _ => {
                let neg = terms[0].0;
                if neg {
                    for t in &mut terms {
                        t.0 = !t.0;
                    }
                }
                Ref {
                    neg,
                    id: self.intern(Node::Add(terms)),
                }
            }
        }
    }

    fn find(&self, mut id: Id) -> Id {
        while self.forward[id] != id {
            id = self.forward[id];
        }
        id
    }

    /// The live nodes (reachable from the outputs) in post-order: children before parents,
    /// outputs in order, children in their order.
    pub(crate) fn post_order(&self) -> Vec<Id> {
        let mut seen = vec![false; self.nodes.len()];
        let mut order = Vec::new();
        for r in &self.outputs {
            let root = self.find(r.id);
            if seen[root] {
                continue;
            }
            // An explicit stack: (node, whether its children are done).
            let mut stack = vec![(root, false)];
            while let Some((id, done)) = stack.pop() {
                if done {
                    order.push(id);
                    continue;
                }
                if seen[id] {
                    continue;
                }
                seen[id] = true;
                stack.push((id, true));
                let kids = self.nodes[id].children();
                for k in kids.into_iter().rev() {
                    let k = self.find(k);
                    if !seen[k] {
                        stack.push((k, false));
                    }
                }
            }
        }
        order
    }

    /// Resolves merged children and merges nodes that became equal (children first).
    fn rehash(&mut self) {
        let order = self.post_order();
        self.index.clear();
        for id in 0..self.inputs.len() {
            self.index.insert(Node::Input(id), id);
        }
        for id in order {
            let node = self.nodes[id].map_children(&|x| self.find(x));
            match self.index.get(&node) {
                Some(&other) if other != id => self.forward[id] = other,
                _ => {
                    self.index.insert(node.clone(), id);
                    self.nodes[id] = node;
                }
            }
        }
        let outputs: Vec<Ref> = self
            .outputs
            .iter()
            .map(|r| Ref {
                neg: r.neg,
                id: self.find(r.id),
            })
            .collect();
        self.outputs = outputs;
    }

    /// Pulls repeated pairs of factors and of terms out into nodes of their own until no pair
    /// occurs in two nodes. Each step saves at least one operation, so this ends.
    pub(crate) fn share(&mut self) {
        self.rehash();
        loop {
            let live = self.post_order();
            // Pair → the number of nodes it occurs in. BTreeMap: ties are broken by the ids.
            let mut products: BTreeMap<(Id, Id), usize> = BTreeMap::new();
            let mut sums: BTreeMap<(Id, Id, bool), usize> = BTreeMap::new();
            for &id in &live {
                match &self.nodes[id] {
                    Node::Mul(fs) => {
                        let mut pairs = Vec::new();
                        for i in 0..fs.len() {
                            for j in i + 1..fs.len() {
                                pairs.push((fs[i], fs[j]));
                            }
                        }
                        pairs.sort_unstable();
                        pairs.dedup();
                        for p in pairs {
                            *products.entry(p).or_default() += 1;
                        }
                    }
                    Node::Add(ts) => {
                        let mut pairs = Vec::new();
                        for i in 0..ts.len() {
                            for j in i + 1..ts.len() {
                                let (a, b) = (ts[i], ts[j]);
                                pairs.push((a.1, b.1, a.0 != b.0));
                            }
                        }
                        pairs.sort_unstable();
                        pairs.dedup();
                        for p in pairs {
                            *sums.entry(p).or_default() += 1;
                        }
                    }
                    _ => {}
                }
            }
            let best_product = best(&products);
            let best_sum = best(&sums);
            match (best_product, best_sum) {
                (None, None) => break,
                (Some((p, n)), Some((_, m))) if n >= m => self.pull_product(p, &live),
                (Some((p, _)), None) => self.pull_product(p, &live),
                (_, Some((s, _))) => self.pull_sum(s, &live),
            }
            self.rehash();
        }
    }

    fn pull_product(&mut self, (a, b): (Id, Id), live: &[Id]) {
        let pair = self.intern(Node::Mul(vec![a, b]));
        for &id in live {
            if id == pair {
                continue;
            }
            let Node::Mul(fs) = &self.nodes[id] else {
                continue;
            };
            let mut rest = fs.clone();
            let Some(i) = rest.iter().position(|x| *x == a) else {
                continue;
            };
            rest.remove(i);
            let Some(j) = rest.iter().position(|x| *x == b) else {
                continue;
            };
            rest.remove(j);
            rest.push(pair);
            rest.sort_unstable();
            self.nodes[id] = Node::Mul(rest);
        }
    }

    fn pull_sum(&mut self, (a, b, opposite): (Id, Id, bool), live: &[Id]) {
        let pair = self.intern(Node::Add(vec![(false, a), (opposite, b)]));
        for &id in live {
            if id == pair {
                continue;
            }
            let Node::Add(ts) = &self.nodes[id] else {
                continue;
            };
            let mut rest = ts.clone();
            let Some(i) = rest.iter().position(|t| t.1 == a) else {
                continue;
            };
            let sa = rest.remove(i).0;
            let Some(j) = rest
                .iter()
                .position(|t| t.1 == b && (t.0 != sa) == opposite)
            else {
                continue;
            };
            rest.remove(j);
            // sa·a ± sa·b = sa·(a ± b)
            rest.push((sa, pair));
            rest.sort_unstable_by_key(|(s, x)| (*x, *s));
            self.nodes[id] = Node::Add(rest);
        }
    }

    /// Which nodes are temporaries (used more than once, not a leaf) and the order in which
    /// they are computed.
    pub(crate) fn schedule(&self) -> Schedule {
        let live = self.post_order();
        let mut uses = vec![0usize; self.nodes.len()];
        for &id in &live {
            for k in self.nodes[id].children() {
                uses[k] += 1;
            }
        }
        for r in &self.outputs {
            uses[r.id] += 1;
        }
        let temps = live
            .iter()
            .copied()
            .filter(|&id| uses[id] >= 2 && !self.nodes[id].is_leaf())
            .collect();
        let used_inputs = (0..self.inputs.len()).map(|i| uses[i] > 0).collect();
        Schedule {
            temps,
            uses,
            used_inputs,
        }
    }

    /// The number of arithmetic operations (each +, −, ×, ÷ and each cos, sin) the schedule
    /// computes: each temporary once, everything inline where it is written.
    pub(crate) fn operations(&self, s: &Schedule) -> usize {
        let temp: Vec<bool> = {
            let mut t = vec![false; self.nodes.len()];
            for &id in &s.temps {
                t[id] = true;
            }
            t
        };
        fn cost(d: &Dag, id: Id, temp: &[bool], top: bool) -> usize {
            if temp[id] && !top {
                return 0;
            }
            let own = match d.node(id) {
                Node::Input(_) | Node::Num(_) => 0,
                Node::Angle(ts, c) => {
                    ts.iter().filter(|(n, _)| n.abs() != 1).count() + ts.len() - 1
                        + usize::from(c.is_some())
                }
                Node::Cos(_) | Node::Sin(_) | Node::Recip(_) => 1,
                Node::Mul(fs) => fs.len() - 1,
                Node::Add(ts) => ts.len() - 1,
            };
            own + d
                .node(id)
                .children()
                .into_iter()
                .map(|k| cost(d, k, temp, false))
                .sum::<usize>()
        }
        let mut n: usize = s.temps.iter().map(|&id| cost(self, id, &temp, true)).sum();
        for r in &self.outputs {
            n += cost(self, r.id, &temp, false) + usize::from(r.neg);
        }
        n
    }
}

/// The pair that occurs in the most nodes (at least two), the smallest on a tie.
fn best<K: Copy + Ord>(counts: &BTreeMap<K, usize>) -> Option<(K, usize)> {
    let mut out: Option<(K, usize)> = None;
    for (k, &n) in counts {
        if n >= 2 && out.is_none_or(|(_, m)| n > m) {
            out = Some((*k, n));
        }
    }
    out
}

#[cfg(test)]
mod tests {
    use super::*;
    use crate::algebra::lower::value;

    fn dag(inputs: &[&str], exprs: &[&str]) -> Dag {
        let mut d = Dag::new(inputs.iter().map(|s| Symbol::new(s)).collect());
        for e in exprs {
            d.output(&value(e).unwrap()).unwrap();
        }
        d.share();
        d
    }

    /// The node of each temporary, as a short text.
    fn describe(d: &Dag, id: Id) -> String {
        match d.node(id) {
            Node::Input(i) => d.inputs[*i].name().to_string(),
            Node::Num(b) => format!("{}", f64::from_bits(*b)),
            Node::Angle(ts, _) => ts
                .iter()
                .map(|(n, x)| format!("{n}*{}", describe(d, *x)))
                .collect::<Vec<_>>()
                .join("+"),
            Node::Cos(x) => format!("cos({})", describe(d, *x)),
            Node::Sin(x) => format!("sin({})", describe(d, *x)),
            Node::Recip(x) => format!("1/{}", describe(d, *x)),
            Node::Mul(fs) => fs
                .iter()
                .map(|x| describe(d, *x))
                .collect::<Vec<_>>()
                .join("*"),
            Node::Add(ts) => ts
                .iter()
                .map(|(s, x)| format!("{}{}", if *s { "-" } else { "+" }, describe(d, *x)))
                .collect::<Vec<_>>()
                .join(""),
        }
    }

    #[test]
    fn a_shared_subexpression_is_one_node_computed_once() {
        // The planar 2R: t1 + t2 is the angle of a cos and a sin, cos(t1 + t2) is an entry and
        // a factor; each is one node and one temporary. cos(t1) occurs once: inline.
        let d = dag(
            &["t1", "t2", "L1", "L2"],
            &[
                "L1*cos(t1) + L2*cos(t1 + t2)",
                "L1*sin(t1) + L2*sin(t1 + t2)",
                "cos(t1 + t2)",
            ],
        );
        let s = d.schedule();
        let temps: Vec<String> = s.temps.iter().map(|&t| describe(&d, t)).collect();
        assert_eq!(temps, ["1*t1+1*t2", "cos(1*t1+1*t2)"]);
        for &t in &s.temps {
            assert!(s.uses[t] >= 2);
        }
        let count =
            |f: &dyn Fn(&Node) -> bool| (0..d.nodes.len()).filter(|&i| f(d.node(i))).count();
        assert_eq!(
            count(&|n| matches!(n, Node::Cos(_))),
            2,
            "cos(t1), cos(t1 + t2)"
        );
        let cos1 = (0..d.nodes.len())
            .find(|&i| matches!(d.node(i), Node::Cos(x) if matches!(d.node(*x), Node::Input(0))))
            .unwrap();
        assert_eq!(s.uses[cos1], 1);
        assert!(!s.temps.contains(&cos1));
    }

    #[test]
    fn repeated_products_and_sums_are_pulled_out() {
        // a*b*c and a*b*d share a*b; (x + y) - z and (x + y) + w share x + y.
        let d = dag(
            &["a", "b", "c", "e", "x", "y", "z", "w"],
            &["a*b*c", "a*b*e", "x + y - z", "x + y + w"],
        );
        let s = d.schedule();
        let temps: Vec<String> = s.temps.iter().map(|&t| describe(&d, t)).collect();
        assert_eq!(temps, ["a*b", "+x+y"]);
        // A negated pair is the same pair: -x - y + z shares x + y.
        let d = dag(&["x", "y", "z", "w"], &["-x - y + z", "x + y + w"]);
        let temps: Vec<String> = d
            .schedule()
            .temps
            .iter()
            .map(|&t| describe(&d, t))
            .collect();
        assert_eq!(temps, ["+x+y"]);
    }

    #[test]
    fn equal_trees_merge_and_order_is_deterministic() {
        let exprs = [
            "c*cos(q1)*sin(q2) + c*cos(q1)*sin(q3)",
            "c*cos(q1)*sin(q2) - sin(q3)*c*cos(q1)",
            "cos(q1)^2",
        ];
        let d1 = dag(&["q1", "q2", "q3", "c"], &exprs);
        let d2 = dag(&["q1", "q2", "q3", "c"], &exprs);
        let t1: Vec<String> = d1
            .schedule()
            .temps
            .iter()
            .map(|&t| describe(&d1, t))
            .collect();
        let t2: Vec<String> = d2
            .schedule()
            .temps
            .iter()
            .map(|&t| describe(&d2, t))
            .collect();
        assert_eq!(t1, t2);
        // cos(q1) is computed once (it is squared, and used in the products).
        assert_eq!(t1.iter().filter(|t| *t == "cos(q1)").count(), 1);
        assert!(t1.contains(&"c*cos(q1)".to_string()), "{t1:?}");
    }

    #[test]
    fn operations_fall_when_sharing() {
        let exprs = ["a*b*c + a*b*e", "a*b*c - a*b*e"];
        let mut plain = Dag::new(
            ["a", "b", "c", "e"]
                .iter()
                .map(|s| Symbol::new(s))
                .collect(),
        );
        for e in exprs {
            plain.output(&value(e).unwrap()).unwrap();
        }
        let before = plain.operations(&plain.schedule());
        plain.share();
        let after = plain.operations(&plain.schedule());
        assert!(after < before, "{after} < {before}");
    }
}
