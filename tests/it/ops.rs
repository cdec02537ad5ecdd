//! SymPy's `count_ops`, in Rust, for the strings kinematex prints (`solve --format json`).
//!
//! The compactness figures of the README are SymPy's `count_ops(parse_expr(s, evaluate=False))`
//! summed over the entries of a closed form. This module reproduces that count without Python,
//! so that the compactness test runs from a clone alone; `compactness.rs` cross-checks it
//! against SymPy wherever SymPy is installed.
//!
//! The count is of SymPy's tree, not of the text, so the module models what SymPy builds:
//! - `parse_expr(…, evaluate=False)` turns `a + b`, `a*b`, `a**b` into unevaluated `Add`, `Mul`,
//!   `Pow` (nested sums and products written in a row are flattened), `a - b` into
//!   `Add(a, Mul(-1, b))`, `a/b` into `Mul(a, Pow(b, -1))` and `sqrt(x)` into `Pow(x, 1/2)`; a
//!   unary minus is Python's negation, which *does* evaluate: `-(a + b)` distributes into
//!   `-a - b`, `-3` is the number −3, `-x` is `Mul(-1, x)`.
//! - `count_ops` then counts: a negative number NEG, a fraction DIV; a sum of k terms k − 1
//!   ADD or SUB, plus NEG when every term is negative; a product MUL for each factor after the
//!   first, a leading negative coefficient NEG, a denominator DIV (SymPy's `fraction`, which
//!   multiplies the numerator and the denominator out with its evaluating `Mul`); `x**-1` DIV;
//!   any other power or function one op.
//!
//! What SymPy's evaluation does here is modelled for the numbers kinematex prints (rationals
//! and square roots of integers), symbols, `pi`, `sin`, `cos` and powers with rational
//! exponents; anything else (a float, an unknown function, a name SymPy reads as one of its
//! own objects) is refused with an error rather than counted wrongly.

use num_bigint::BigInt;
use num_rational::BigRational;
use num_traits::{One, Signed, ToPrimitive, Zero};

/// SymPy's `count_ops(parse_expr(text, evaluate=False))`.
pub fn count_ops(text: &str) -> Result<usize, String> {
    let ast = Parser::new(text)?.parse()?;
    let node = build(&ast)?;
    let mut ops: i64 = 0;
    let mut stack = vec![node];
    while let Some(mut a) = stack.pop() {
        if let Node::Num(q) = &a {
            if !q.is_one() {
                ops += i64::from(q.is_negative()) + i64::from(!q.denom().is_one());
                continue;
            }
        } else if let Node::Mul(_) = a {
            if coeff_isneg(&a) {
                ops += 1; // NEG
                a = if matches!(&a, Node::Mul(f) if f[0] == minus_one()) {
                    as_two_terms(&a).1
                } else {
                    neg(&a)?
                };
            }
            let (n, d) = fraction(&a)?;
            if let Node::Num(k) = &n
                && k.is_integer()
            {
                ops += 1 + i64::from(k.is_negative()); // DIV (and NEG)
                stack.push(d);
                continue;
            } else if !d.is_one() {
                if !matches!(&d, Node::Num(k) if k.is_integer()) {
                    stack.push(d);
                }
                ops += 1; // DIV
                stack.push(n);
                continue;
            }
        } else if let Node::Add(terms) = &a {
            let negs = terms.iter().filter(|t| coeff_isneg(t)).count();
            for t in terms {
                stack.push(if coeff_isneg(t) { neg(t)? } else { t.clone() });
            }
            ops += terms.len() as i64 - 1 + i64::from(negs == terms.len());
            continue;
        }
        if let Node::Pow(b, e) = &a
            && **e == minus_one()
        {
            ops += 1; // DIV
            stack.push((**b).clone());
            continue;
        }
        match a {
            Node::Mul(f) => {
                ops += f.len() as i64 - 1;
                stack.extend(f);
            }
            Node::Pow(b, e) => {
                ops += 1;
                stack.push(*b);
                stack.push(*e);
            }
            Node::Func(_, args) => {
                ops += 1;
                stack.extend(args);
            }
            Node::Add(_) | Node::Num(_) | Node::Sym(_) | Node::Pi => {}
        }
    }
    usize::try_from(ops).map_err(|_| "a negative count".to_string())
}

// ---------------------------------------------------------------------------------------------
// The text: a Python expression (what SymPy's parser reads).

#[derive(Debug)]
enum Ast {
    Int(BigInt),
    Name(String),
    Call(String, Vec<Ast>),
    Neg(Box<Ast>),
    Bin(char, Box<Ast>, Box<Ast>), // '+', '-', '*', '/', '^' (Python's `**`)
}

struct Parser<'a> {
    toks: Vec<Tok<'a>>,
    at: usize,
}

#[derive(Clone, Copy, Debug, PartialEq)]
enum Tok<'a> {
    Int(&'a str),
    Name(&'a str),
    Op(&'a str),
}

impl<'a> Parser<'a> {
    fn new(text: &'a str) -> Result<Self, String> {
        let b = text.as_bytes();
        let mut toks = Vec::new();
        let mut i = 0;
        while i < b.len() {
            let c = b[i];
            let start = i;
            if c == b' ' {
                i += 1;
                continue;
            } else if c.is_ascii_digit() {
                while i < b.len() && b[i].is_ascii_digit() {
                    i += 1;
                }
                if i < b.len() && (b[i] == b'.' || b[i] == b'e' || b[i] == b'E') {
                    return Err(format!(
                        "a float in `{text}`: SymPy's Float is not modelled"
                    ));
                }
                toks.push(Tok::Int(&text[start..i]));
            } else if c.is_ascii_alphabetic() || c == b'_' {
                while i < b.len() && (b[i].is_ascii_alphanumeric() || b[i] == b'_') {
                    i += 1;
                }
                toks.push(Tok::Name(&text[start..i]));
            } else if text[i..].starts_with("**") {
                i += 2;
                toks.push(Tok::Op("**"));
            } else if b"+-*/(),".contains(&c) {
                i += 1;
                toks.push(Tok::Op(&text[start..i]));
            } else {
                return Err(format!("unexpected `{}` in `{text}`", &text[i..]));
            }
        }
        Ok(Parser { toks, at: 0 })
    }

    fn parse(mut self) -> Result<Ast, String> {
        let e = self.sum()?;
        match self.toks.get(self.at) {
            None => Ok(e),
            Some(t) => Err(format!("unexpected {t:?}")),
        }
    }

    fn peek_op(&self, op: &str) -> bool {
        self.toks.get(self.at) == Some(&Tok::Op(op))
    }

    fn expect(&mut self, op: &str) -> Result<(), String> {
        if !self.peek_op(op) {
            return Err(format!("expected `{op}`"));
        }
        self.at += 1;
        Ok(())
    }

    fn sum(&mut self) -> Result<Ast, String> {
        let mut e = self.product()?;
        while self.peek_op("+") || self.peek_op("-") {
            let op = if self.peek_op("+") { '+' } else { '-' };
            self.at += 1;
            e = Ast::Bin(op, Box::new(e), Box::new(self.product()?));
        }
        Ok(e)
    }

    fn product(&mut self) -> Result<Ast, String> {
        let mut e = self.unary()?;
        while self.peek_op("*") || self.peek_op("/") {
            let op = if self.peek_op("*") { '*' } else { '/' };
            self.at += 1;
            e = Ast::Bin(op, Box::new(e), Box::new(self.unary()?));
        }
        Ok(e)
    }

    fn unary(&mut self) -> Result<Ast, String> {
        if self.peek_op("-") {
            self.at += 1;
            return Ok(Ast::Neg(Box::new(self.unary()?)));
        }
        if self.peek_op("+") {
            self.at += 1;
            return self.unary();
        }
        self.power()
    }

    fn power(&mut self) -> Result<Ast, String> {
        let base = self.atom()?;
        if self.peek_op("**") {
            self.at += 1;
            return Ok(Ast::Bin('^', Box::new(base), Box::new(self.unary()?)));
        }
        Ok(base)
    }

    fn atom(&mut self) -> Result<Ast, String> {
        let t = self.toks.get(self.at).copied().ok_or("unexpected end")?;
        self.at += 1;
        match t {
            Tok::Int(s) => Ok(Ast::Int(s.parse().map_err(|_| "a bad integer")?)),
            Tok::Name(n) if self.peek_op("(") => {
                self.at += 1;
                let mut args = vec![self.sum()?];
                while self.peek_op(",") {
                    self.at += 1;
                    args.push(self.sum()?);
                }
                self.expect(")")?;
                Ok(Ast::Call(n.to_string(), args))
            }
            Tok::Name(n) => Ok(Ast::Name(n.to_string())),
            Tok::Op("(") => {
                let e = self.sum()?;
                self.expect(")")?;
                Ok(e)
            }
            Tok::Op(o) => Err(format!("unexpected `{o}`")),
        }
    }
}

// ---------------------------------------------------------------------------------------------
// SymPy's objects, and the evaluation that `parse_expr` and `count_ops` perform on them.

#[derive(Clone, Debug, PartialEq, Eq, Hash)]
enum Node {
    /// Integer or Rational (SymPy keeps no Rational with denominator 1).
    Num(BigRational),
    Sym(String),
    Pi,
    Func(&'static str, Vec<Node>),
    Add(Vec<Node>),
    Mul(Vec<Node>),
    Pow(Box<Node>, Box<Node>),
}

impl Node {
    fn is_one(&self) -> bool {
        matches!(self, Node::Num(q) if q.is_one())
    }
    fn is_zero(&self) -> bool {
        matches!(self, Node::Num(q) if q.is_zero())
    }
    fn num(&self) -> Option<&BigRational> {
        match self {
            Node::Num(q) => Some(q),
            _ => None,
        }
    }
}

fn int(n: i64) -> Node {
    Node::Num(BigRational::from_integer(n.into()))
}

fn minus_one() -> Node {
    int(-1)
}

/// Names that `parse_expr` reads as SymPy objects rather than symbols (the ones a closed form
/// could plausibly hold); refused rather than guessed.
const SYMPY_NAMES: &[&str] = &[
    "E", "I", "N", "O", "Q", "S", "oo", "zoo", "nan", "beta", "gamma", "zeta", "lambda",
    "lerchphi", "exp", "ln", "log", "re", "im", "sign", "Abs", "pi_",
];

/// `parse_expr(…, evaluate=False)`: the tree its AST transformer builds.
fn build(ast: &Ast) -> Result<Node, String> {
    Ok(match ast {
        Ast::Int(n) => Node::Num(BigRational::from_integer(n.clone())),
        Ast::Name(n) if n == "pi" => Node::Pi,
        Ast::Name(n) if SYMPY_NAMES.contains(&n.as_str()) => {
            return Err(format!("SymPy reads `{n}` as its own object"));
        }
        Ast::Name(n) => Node::Sym(n.clone()),
        Ast::Call(f, args) => {
            let args = args.iter().map(build).collect::<Result<Vec<_>, _>>()?;
            match (f.as_str(), args.len()) {
                ("sqrt", 1) => Node::Pow(Box::new(args[0].clone()), Box::new(half())),
                ("sin", 1) => Node::Func("sin", args),
                ("cos", 1) => Node::Func("cos", args),
                ("tan", 1) => Node::Func("tan", args),
                _ => return Err(format!("the function `{f}` is not modelled")),
            }
        }
        // Python's unary minus on the built object (this one evaluates).
        Ast::Neg(x) => neg(&build(x)?)?,
        Ast::Bin(op, l, r) => {
            let (lb, rb) = (build(l)?, build(r)?);
            match op {
                '+' => add_raw(flat_args('+', l, lb).chain([rb]).collect()),
                '-' => add_raw(
                    flat_args('+', l, lb)
                        .chain([mul_raw(vec![minus_one(), rb])])
                        .collect(),
                ),
                '*' => mul_raw(flat_args('*', l, lb).chain(flat_args('*', r, rb)).collect()),
                '/' => mul_raw(
                    flat_args('*', l, lb)
                        .chain([Node::Pow(Box::new(rb), Box::new(minus_one()))])
                        .collect(),
                ),
                _ => Node::Pow(Box::new(lb), Box::new(rb)),
            }
        }
    })
}

/// The transformer flattens an operand written as the same operation (`a + b` in `a + b + c`,
/// `a/b` in `a/b*c`): its arguments are spliced in. A parenthesised operand is the same AST.
fn flat_args(op: char, ast: &Ast, built: Node) -> Box<dyn Iterator<Item = Node>> {
    match (op, ast, built) {
        ('+', Ast::Bin('+' | '-', ..), Node::Add(ts)) => Box::new(ts.into_iter()),
        ('*', Ast::Bin('*' | '/', ..), Node::Mul(fs)) => Box::new(fs.into_iter()),
        (_, _, b) => Box::new(std::iter::once(b)),
    }
}

fn half() -> Node {
    Node::Num(BigRational::new(1.into(), 2.into()))
}

/// `Mul._from_args`: no evaluation; one argument is itself, none is 1.
fn mul_raw(mut args: Vec<Node>) -> Node {
    match args.len() {
        0 => int(1),
        1 => args.pop().unwrap(),
        _ => Node::Mul(args),
    }
}

/// `Add._from_args`: no evaluation; one argument is itself, none is 0.
fn add_raw(mut args: Vec<Node>) -> Node {
    match args.len() {
        0 => int(0),
        1 => args.pop().unwrap(),
        _ => Node::Add(args),
    }
}

/// `_coeff_isneg`: a negative number, or a product whose first factor is one.
fn coeff_isneg(a: &Node) -> bool {
    let a = match a {
        Node::Mul(f) => &f[0],
        a => a,
    };
    a.num().is_some_and(|q| q.is_negative())
}

/// `Mul.as_two_terms`.
fn as_two_terms(a: &Node) -> (Node, Node) {
    match a {
        Node::Mul(f) if f.len() == 2 => (f[0].clone(), f[1].clone()),
        Node::Mul(f) => (f[0].clone(), mul_raw(f[1..].to_vec())),
        a => (int(1), a.clone()),
    }
}

/// `Mul.as_coeff_Mul()`: the leading number and the rest (raw).
fn as_coeff_mul(a: &Node) -> (BigRational, Node) {
    match a {
        Node::Mul(f) => match f[0].num() {
            Some(q) => (q.clone(), mul_raw(f[1..].to_vec())),
            None => (BigRational::one(), a.clone()),
        },
        Node::Num(q) => (q.clone(), int(1)),
        a => (BigRational::one(), a.clone()),
    }
}

/// Python's `-a`: numbers negate, `Mul.__neg__` adjusts the coefficient without evaluating,
/// `Add.__neg__` is the evaluating `Mul(-1, a)` (which distributes), anything else `Mul(-1, a)`.
fn neg(a: &Node) -> Result<Node, String> {
    Ok(match a {
        Node::Num(q) => Node::Num(-q),
        Node::Mul(f) => {
            let (c, args): (BigRational, Vec<Node>) = match f[0].num() {
                Some(q) => (q.clone(), f[1..].to_vec()),
                None => (BigRational::one(), f.clone()),
            };
            let c = -c;
            let mut args = args;
            if !c.is_one() {
                if let Some(first) = args.first().and_then(Node::num) {
                    args[0] = Node::Num(first * &c);
                } else {
                    args.insert(0, Node::Num(c));
                }
            }
            mul_raw(args)
        }
        Node::Add(_) => mul_eval(vec![minus_one(), a.clone()])?,
        a => mul_raw(vec![minus_one(), a.clone()]),
    })
}

/// `Pow.as_base_exp` (and `(a, 1)` for anything else).
fn as_base_exp(a: &Node) -> (Node, Node) {
    match a {
        Node::Pow(b, e) => {
            if let Some(q) = b.num()
                && q.numer().is_one()
                && !q.denom().is_one()
            {
                return (
                    Node::Num(BigRational::from_integer(q.denom().clone())),
                    neg_num(e),
                );
            }
            ((**b).clone(), (**e).clone())
        }
        a => (a.clone(), int(1)),
    }
}

fn neg_num(e: &Node) -> Node {
    match e {
        Node::Num(q) => Node::Num(-q),
        e => Node::Mul(vec![minus_one(), e.clone()]),
    }
}

/// The rational exponent, or a refusal.
fn rat(e: &Node) -> Result<BigRational, String> {
    e.num()
        .cloned()
        .ok_or_else(|| format!("a symbolic exponent ({e:?}) is not modelled"))
}

/// Rational power of a rational with an integer exponent.
fn rat_pow(b: &BigRational, e: &BigInt) -> Result<BigRational, String> {
    let k = e.to_i32().ok_or("an exponent too large")?;
    if b.is_zero() && k < 0 {
        return Err("a division by zero".into());
    }
    Ok(num_traits::pow::Pow::pow(b, k))
}

/// The evaluating `Pow(b, e)` for the cases that occur: symbolic bases with rational exponents,
/// powers of powers with integer exponents, square roots of integers.
fn pow_eval(b: &Node, e: &BigRational) -> Result<Node, String> {
    if e.is_zero() {
        return Ok(int(1));
    }
    if e.is_one() {
        return Ok(b.clone());
    }
    match b {
        Node::Num(q) if e.is_integer() => Ok(Node::Num(rat_pow(q, e.numer())?)),
        Node::Num(q)
            if q.is_integer() && q.is_positive() && *e == half().num().unwrap().clone() =>
        {
            let (outside, inside) = square_free(q.numer())?;
            let root = if inside.is_one() {
                int(1)
            } else {
                Node::Pow(
                    Box::new(Node::Num(BigRational::from_integer(inside))),
                    Box::new(half()),
                )
            };
            if outside.is_one() {
                Ok(root)
            } else if root.is_one() {
                Ok(Node::Num(BigRational::from_integer(outside)))
            } else {
                Ok(Node::Mul(vec![
                    Node::Num(BigRational::from_integer(outside)),
                    root,
                ]))
            }
        }
        Node::Num(_) => Err(format!("the power {b:?}**{e} is not modelled")),
        Node::Pow(b0, e0) if e.is_integer() => {
            let e0 = rat(e0)?;
            pow_eval(b0, &(e0 * e))
        }
        Node::Mul(_) | Node::Pow(..) => Err(format!("the power {b:?}**{e} is not modelled")),
        _ => Ok(Node::Pow(
            Box::new(b.clone()),
            Box::new(Node::Num(e.clone())),
        )),
    }
}

/// n = outside² · inside with inside square-free (trial division; small radicands only).
fn square_free(n: &BigInt) -> Result<(BigInt, BigInt), String> {
    let mut n = n.clone();
    if n.bits() > 48 {
        return Err(format!("the radicand {n} is too large to factor here"));
    }
    let (mut outside, mut inside) = (BigInt::one(), BigInt::one());
    let mut p = BigInt::from(2);
    while &p * &p <= n {
        let mut k = 0;
        while (&n % &p).is_zero() {
            n /= &p;
            k += 1;
        }
        for _ in 0..k / 2 {
            outside *= &p;
        }
        if k % 2 == 1 {
            inside *= &p;
        }
        p += 1;
    }
    Ok((outside, inside * n))
}

/// `Mul(*args)`, evaluated: `AssocOp.__new__` and the parts of `Mul.flatten` that the printed
/// strings reach.
fn mul_eval(args: Vec<Node>) -> Result<Node, String> {
    let mut seq: Vec<Node> = args.into_iter().filter(|a| !a.is_one()).collect();
    if seq.len() <= 1 {
        return Ok(mul_raw(seq));
    }
    if seq.len() == 2 {
        if seq[1].num().is_some() {
            seq.swap(0, 1);
        }
        if let Some(a) = seq[0].num().filter(|a| !a.is_zero()) {
            let (r, b) = as_coeff_mul(&seq[1]);
            if let Node::Add(terms) = &b {
                if !r.is_one() {
                    let ar = a * r;
                    return Ok(if ar.is_one() {
                        b.clone()
                    } else {
                        Node::Mul(vec![Node::Num(ar), b.clone()])
                    });
                }
                let a = a.clone();
                return add_eval(
                    terms
                        .iter()
                        .map(|t| keep_coeff(&a, t))
                        .collect::<Result<_, _>>()?,
                );
            }
        }
    }
    let mut coeff = BigRational::one();
    let mut c_powers: Vec<(Node, BigRational)> = Vec::new();
    let mut pnum_rat: Vec<(BigRational, BigRational)> = Vec::new();
    let mut i = 0;
    while i < seq.len() {
        let o = seq[i].clone();
        i += 1;
        match &o {
            Node::Mul(f) => seq.extend(f.iter().cloned()),
            Node::Num(q) => coeff *= q,
            Node::Pow(b, e) if b.num().is_some() => {
                let (b, e) = (b.num().unwrap(), rat(e)?);
                if e.is_integer() {
                    coeff *= rat_pow(b, e.numer())?;
                } else if e.is_negative() || b.is_negative() {
                    return Err(format!("the power {b}**{e} is not modelled"));
                } else if !b.is_one() {
                    match pnum_rat.iter_mut().find(|(pb, _)| pb == b) {
                        Some((_, pe)) => *pe += e,
                        None => pnum_rat.push((b.clone(), e)),
                    }
                }
            }
            o => {
                let (b, e) = as_base_exp(o);
                let e = rat(&e)?;
                match c_powers.iter_mut().find(|(pb, _)| *pb == b) {
                    Some((_, pe)) => *pe += e,
                    None => c_powers.push((b, e)),
                }
            }
        }
    }
    let mut c_part = Vec::new();
    for (b, e) in c_powers {
        if e.is_zero() {
            continue;
        }
        if e.is_one()
            && let Some(q) = b.num()
        {
            coeff *= q;
            continue;
        }
        if matches!(b, Node::Pow(..)) && !e.is_integer() {
            return Err("a fractional power of a power is not modelled".into());
        }
        c_part.push(pow_eval(&b, &e)?);
    }
    // Numeric bases with rational exponents: grouped by exponent, the bases multiplied.
    let mut by_exp: Vec<(BigRational, BigRational)> = Vec::new();
    for (b, e) in pnum_rat {
        match by_exp.iter_mut().find(|(pe, _)| *pe == e) {
            Some((_, pb)) => *pb *= b,
            None => by_exp.push((e, b)),
        }
    }
    if by_exp.len() > 1 {
        return Err("square roots with different exponents are not modelled".into());
    }
    for (e, b) in by_exp {
        let whole = e.to_integer();
        let frac = e - BigRational::from_integer(whole.clone());
        coeff *= rat_pow(&b, &whole)?;
        if frac.is_zero() {
            continue;
        }
        if frac != *half().num().unwrap() || !b.is_integer() {
            return Err(format!("the power {b}**{frac} is not modelled"));
        }
        match pow_eval(&Node::Num(b), &frac)? {
            Node::Num(q) => coeff *= q,
            Node::Mul(f) => {
                coeff *= f[0].num().unwrap();
                c_part.push(f[1].clone());
            }
            p => c_part.push(p),
        }
    }
    if coeff.is_zero() {
        return Ok(int(0));
    }
    let mut out: Vec<Node> = Vec::new();
    for p in c_part {
        match p {
            Node::Num(q) => coeff *= q,
            p => out.push(p),
        }
    }
    if !coeff.is_one() {
        out.insert(0, Node::Num(coeff.clone()));
    }
    if out.len() == 2
        && out[0].num().is_some()
        && let Node::Add(terms) = &out[1]
    {
        let c = Node::Num(coeff);
        return add_eval(
            terms
                .iter()
                .map(|f| mul_eval(vec![c.clone(), f.clone()]))
                .collect::<Result<_, _>>()?,
        );
    }
    Ok(mul_raw(out))
}

/// `Add(*args)`, evaluated (`Add.flatten`): like terms collected, numbers summed.
fn add_eval(args: Vec<Node>) -> Result<Node, String> {
    let mut seq: Vec<Node> = args.into_iter().filter(|a| !a.is_zero()).collect();
    if seq.len() <= 1 {
        return Ok(add_raw(seq));
    }
    if seq.len() == 2 {
        if seq[1].num().is_some() {
            seq.swap(0, 1);
        }
        if seq[0].num().is_some() && matches!(seq[1], Node::Mul(_)) {
            return Ok(Node::Add(seq));
        }
    }
    let mut coeff = BigRational::zero();
    let mut terms: Vec<(Node, BigRational)> = Vec::new();
    let mut i = 0;
    while i < seq.len() {
        let o = seq[i].clone();
        i += 1;
        let (c, s) = match &o {
            Node::Num(q) => {
                coeff += q;
                continue;
            }
            Node::Add(ts) => {
                seq.extend(ts.iter().cloned());
                continue;
            }
            Node::Mul(_) => as_coeff_mul(&o),
            Node::Pow(b, e) if b.num().is_some() => {
                let e = rat(e)?;
                if e.is_integer() {
                    seq.push(Node::Num(rat_pow(b.num().unwrap(), e.numer())?));
                    continue;
                } else if e.is_negative() {
                    return Err("a negative fractional power of a number is not modelled".into());
                }
                (BigRational::one(), o.clone())
            }
            _ => (BigRational::one(), o.clone()),
        };
        match terms.iter_mut().find(|(ts, _)| *ts == s) {
            Some((_, tc)) => *tc += c,
            None => terms.push((s, c)),
        }
    }
    let mut out = Vec::new();
    for (s, c) in terms {
        if c.is_zero() {
            continue;
        }
        out.push(if c.is_one() {
            s
        } else {
            match s {
                Node::Mul(f) => Node::Mul([Node::Num(c)].into_iter().chain(f).collect()),
                Node::Add(_) => Node::Mul(vec![Node::Num(c), s]),
                s => mul_eval(vec![Node::Num(c), s])?,
            }
        });
    }
    if !coeff.is_zero() {
        out.insert(0, Node::Num(coeff));
    }
    Ok(add_raw(out))
}

/// `_keep_coeff(coeff, factors)`: the coefficient kept on the factor without evaluating it.
fn keep_coeff(coeff: &BigRational, factors: &Node) -> Result<Node, String> {
    if factors.is_one() {
        return Ok(Node::Num(coeff.clone()));
    }
    if coeff.is_one() {
        return Ok(factors.clone());
    }
    if *coeff == -BigRational::one() {
        return neg(factors);
    }
    Ok(match factors {
        Node::Add(_) => Node::Mul(vec![Node::Num(coeff.clone()), factors.clone()]),
        Node::Mul(f) => {
            let mut m = f.clone();
            if let Some(q) = m[0].num() {
                let k = q * coeff;
                if k.is_one() {
                    m.remove(0);
                } else {
                    m[0] = Node::Num(k);
                }
            } else {
                m.insert(0, Node::Num(coeff.clone()));
            }
            mul_raw(m)
        }
        f => {
            let m = mul_eval(vec![Node::Num(coeff.clone()), f.clone()])?;
            if m.num().is_some() && f.num().is_none() {
                Node::Mul(vec![Node::Num(coeff.clone()), f.clone()])
            } else {
                m
            }
        }
    })
}

/// `fraction(a)`: numerator and denominator, each multiplied out by the evaluating `Mul`.
fn fraction(a: &Node) -> Result<(Node, Node), String> {
    let terms = match a {
        Node::Mul(f) => f.clone(),
        a => vec![a.clone()],
    };
    let (mut numer, mut denom) = (Vec::new(), Vec::new());
    for t in terms {
        match &t {
            Node::Pow(..) => {
                let (b, ex) = as_base_exp(&t);
                match ex.num() {
                    Some(q) if *q == -BigRational::one() => denom.push(b),
                    Some(q) if q.is_negative() => denom.push(pow_eval(&b, &-q)?),
                    Some(_) => numer.push(t.clone()),
                    None => return Err("a symbolic exponent is not modelled".into()),
                }
            }
            Node::Num(q) if !q.is_integer() => {
                if !q.numer().is_one() {
                    numer.push(Node::Num(BigRational::from_integer(q.numer().clone())));
                }
                denom.push(Node::Num(BigRational::from_integer(q.denom().clone())));
            }
            _ => numer.push(t.clone()),
        }
    }
    Ok((mul_eval(numer)?, mul_eval(denom)?))
}

/// (expression, SymPy's count, read off SymPy 1.14: `count_ops(parse_expr(s, evaluate=False))`).
pub const CASES: &[(&str, usize)] = &[
    ("x", 0),
    ("-x", 1),
    ("x - y", 1),
    ("-x - y", 2),
    ("x/2", 1),
    ("3*x/4", 2),
    ("-3*x/4", 3),
    ("sqrt(3)/2", 3),
    ("-2", 1),
    ("-1/2", 2),
    ("pi/2", 1),
    ("-pi/2", 2),
    ("x**(-1)", 1),
    ("1/x", 1),
    ("2*x**2", 2),
    ("x*x/y", 2),
    ("-(a + b)", 2),
    ("-(a - b)", 1),
    ("-(-a - b)", 1),
    ("-(a + b)*c", 3),
    ("3*(a + b)/2", 4),
    ("-(2*x - 3*y)/4", 4),
    ("-(3*sqrt(2)/16 - sqrt(6)/16)", 8),
    ("(sqrt(2)/4 + sqrt(6)/4)*x", 8),
    ("-sqrt(2)/2*x", 5),
    ("x**2*L1**(-1)", 2),
    ("cos(q2 - pi/2 + 6/5)", 5),
    ("L1*cos(theta1) + L2*cos(theta1 + theta2)", 6),
];

#[cfg(test)]
mod tests {
    use super::{CASES, count_ops};

    #[test]
    fn counts_as_sympy_does() {
        for (text, want) in CASES {
            assert_eq!(count_ops(text), Ok(*want), "{text}");
        }
    }

    #[test]
    fn refuses_what_it_does_not_model() {
        for text in ["1.5*x", "exp(x)", "atan2(y, x)", "x +", "E*x", "x $ y"] {
            assert!(count_ops(text).is_err(), "{text}");
        }
    }
}
