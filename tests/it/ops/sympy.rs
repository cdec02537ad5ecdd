//! SymPy's objects, and the evaluation that `parse_expr` and `count_ops` perform on them
//! (`Mul.flatten`, `Add.flatten`, `_keep_coeff`, `fraction`, negation), for what the printed
//! strings reach.

use num_bigint::BigInt;
use num_rational::BigRational;
use num_traits::{One, Signed, ToPrimitive, Zero};

use super::python::Ast;

#[derive(Clone, Debug, PartialEq, Eq, Hash)]
pub enum Node {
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
    pub fn is_one(&self) -> bool {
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

pub fn minus_one() -> Node {
    int(-1)
}

/// Names that `parse_expr` reads as SymPy objects rather than symbols (the ones a closed form
/// could plausibly hold); refused rather than guessed.
const SYMPY_NAMES: &[&str] = &[
    "E", "I", "N", "O", "Q", "S", "oo", "zoo", "nan", "beta", "gamma", "zeta", "lambda",
    "lerchphi", "exp", "ln", "log", "re", "im", "sign", "Abs", "pi_",
];

/// `parse_expr(…, evaluate=False)`: the tree its AST transformer builds.
pub fn build(ast: &Ast) -> Result<Node, String> {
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
pub fn coeff_isneg(a: &Node) -> bool {
    let a = match a {
        Node::Mul(f) => &f[0],
        a => a,
    };
    a.num().is_some_and(|q| q.is_negative())
}

/// `Mul.as_two_terms`.
pub fn as_two_terms(a: &Node) -> (Node, Node) {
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
pub fn neg(a: &Node) -> Result<Node, String> {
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
pub fn fraction(a: &Node) -> Result<(Node, Node), String> {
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
