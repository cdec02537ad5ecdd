//! Expression trees: the form results are written in (sums, products, powers, parameters and
//! sines and cosines of angle forms), as opposed to the expanded canonical [`Poly`].

use crate::algebra::angle::AngleForm;
use crate::algebra::number::Number;
use crate::algebra::poly::{MAX_TERMS, Poly, TooLarge};
use crate::algebra::symbol::Symbol;

/// An expression tree.
#[derive(Clone, PartialEq, Eq, Hash, Debug, PartialOrd, Ord)]
pub enum Expr {
    /// An exact number.
    Num(Number),
    /// A named symbol: a parameter or a joint variable.
    Param(Symbol),
    /// cos of a form that reads positive (see `AngleForm::normalised`).
    Cos(AngleForm),
    /// sin of a form that reads positive.
    Sin(AngleForm),
    /// A power with an integer exponent.
    Pow(Box<Expr>, i32),
    /// A product of the factors.
    Mul(Vec<Expr>),
    /// A sum of the terms.
    Add(Vec<Expr>),
}

impl Expr {
    /// The expression with each symbol `s` of `by` replaced by `k·h` (inside angles too:
    /// cos(θ2) becomes cos(2h)), the inverse of reading a half angle θ2/2 as h.
    pub(crate) fn with_symbols_scaled(&self, by: &[(Symbol, i64, Symbol)]) -> Expr {
        let angle = |f: &AngleForm| -> AngleForm {
            let mut terms: Vec<(Symbol, i64)> = Vec::with_capacity(f.terms().len());
            for (s, m) in f.terms() {
                match by.iter().find(|(t, ..)| t == s) {
                    Some((_, k, h)) => terms.push((h.clone(), m.saturating_mul(*k))),
                    None => terms.push((s.clone(), *m)),
                }
            }
            f.constant_part()
                .add_scaled(&AngleForm::of_symbols(terms), 1)
                .unwrap_or_else(|| f.clone())
        };
        match self {
            Expr::Num(_) => self.clone(),
            Expr::Param(s) => match by.iter().find(|(t, ..)| t == s) {
                Some((_, k, h)) => Expr::Mul(vec![Expr::int(*k), Expr::Param(h.clone())]),
                None => self.clone(),
            },
            Expr::Cos(f) => Expr::cos(&angle(f)),
            Expr::Sin(f) => Expr::sin(&angle(f)),
            Expr::Pow(b, n) => Expr::Pow(Box::new(b.with_symbols_scaled(by)), *n),
            Expr::Mul(fs) => Expr::Mul(fs.iter().map(|f| f.with_symbols_scaled(by)).collect()),
            Expr::Add(ts) => Expr::Add(ts.iter().map(|t| t.with_symbols_scaled(by)).collect()),
        }
    }

    pub(crate) fn int(n: i64) -> Expr {
        Expr::Num(Number::from_int(n))
    }

    /// The symbol of a name.
    pub fn param(name: &str) -> Expr {
        Expr::Param(Symbol::new(name))
    }

    /// cos f, with the sign of f normalised (cos is even).
    pub fn cos(f: &AngleForm) -> Expr {
        match trig_constant(f, true) {
            Some(n) => Expr::Num(n),
            None => Expr::Cos(f.normalised().0),
        }
    }

    /// sin f, with the sign of f normalised (sin is odd).
    pub(crate) fn sin(f: &AngleForm) -> Expr {
        if let Some(n) = trig_constant(f, false) {
            return Expr::Num(n);
        }
        let (g, flipped) = f.normalised();
        let s = Expr::Sin(g);
        if flipped { s.negate() } else { s }
    }

    pub(crate) fn negate(self) -> Expr {
        match self {
            Expr::Num(n) => Expr::Num(-&n),
            Expr::Mul(mut fs) => {
                if let Some(Expr::Num(n)) = fs.first_mut() {
                    *n = -&*n;
                    if n.is_one() {
                        fs.remove(0);
                    }
                    return Expr::mul(fs);
                }
                fs.insert(0, Expr::int(-1));
                Expr::Mul(fs)
            }
            e => Expr::Mul(vec![Expr::int(-1), e]),
        }
    }

    /// A product, flattening nested products and folding numbers into one leading coefficient.
    pub(crate) fn mul(factors: Vec<Expr>) -> Expr {
        let mut coef = Number::one();
        let mut rest = Vec::new();
        for f in factors {
            match f {
                Expr::Num(n) => coef = &coef * &n,
                Expr::Mul(inner) => {
                    for g in inner {
                        match g {
                            Expr::Num(n) => coef = &coef * &n,
                            g => rest.push(g),
                        }
                    }
                }
                f => rest.push(f),
            }
        }
        if coef.is_zero() {
            return Expr::int(0);
        }
        if !coef.is_one() || rest.is_empty() {
            rest.insert(0, Expr::Num(coef));
        }
        if rest.len() == 1 {
            rest.pop().expect("one factor")
        } else {
            Expr::Mul(rest)
        }
    }

    /// A sum, flattening nested sums and folding numbers into one constant term (last).
    pub(crate) fn add(terms: Vec<Expr>) -> Expr {
        let mut out = Vec::new();
        let mut constant = Number::zero();
        for t in terms {
            match t {
                Expr::Add(inner) => {
                    for u in inner {
                        match u {
                            Expr::Num(n) => constant = &constant + &n,
                            u => out.push(u),
                        }
                    }
                }
                Expr::Num(n) => constant = &constant + &n,
                t => out.push(t),
            }
        }
        if !constant.is_zero() {
            out.push(Expr::Num(constant));
        }
        match out.len() {
            0 => Expr::int(0),
            1 => out.pop().expect("one term"),
            _ => Expr::Add(out),
        }
    }

    pub(crate) fn is_zero(&self) -> bool {
        matches!(self, Expr::Num(n) if n.is_zero())
    }

    /// The leading numeric coefficient and the rest of a product.
    pub(crate) fn split_coefficient(&self) -> (Number, Vec<&Expr>) {
        match self {
            Expr::Num(n) => (n.clone(), Vec::new()),
            Expr::Mul(fs) => match fs.first() {
                Some(Expr::Num(n)) => (n.clone(), fs[1..].iter().collect()),
                _ => (Number::one(), fs.iter().collect()),
            },
            e => (Number::one(), vec![e]),
        }
    }

    /// Whether the printed form starts with a minus sign.
    pub(crate) fn looks_negative(&self) -> bool {
        match self {
            Expr::Num(n) => n.looks_negative(),
            Expr::Mul(fs) => fs.first().is_some_and(Expr::looks_negative),
            Expr::Add(ts) => ts.first().is_some_and(Expr::looks_negative),
            _ => false,
        }
    }

    /// The canonical form (full expansion), within the budgets of [`Poly`]: the term budget
    /// holds for every sum and product, the degree and number limits for every power.
    pub fn expand(&self) -> Result<Poly, TooLarge> {
        Ok(match self {
            Expr::Num(n) => {
                n.check().map_err(TooLarge::number)?;
                Poly::constant(n.clone())
            }
            Expr::Param(s) => Poly::param(s.clone()),
            Expr::Cos(f) => Poly::cos(f)?,
            Expr::Sin(f) => Poly::sin(f)?,
            Expr::Pow(b, e) => {
                if *e >= 0 {
                    b.expand()?.pow(*e as u32)?
                } else if let Expr::Param(s) = b.as_ref() {
                    Poly::param_inverse(s.clone()).pow(e.unsigned_abs())?
                } else if let Expr::Num(n) = b.as_ref() {
                    let inv = n.inverse().unwrap_or_else(Number::zero);
                    let p = inv.pow(e.unsigned_abs());
                    p.check().map_err(TooLarge::number)?;
                    Poly::constant(p)
                } else {
                    // Lowering only builds negative powers of parameters and numbers.
                    return Err(TooLarge::terms(0));
                }
            }
            Expr::Mul(fs) => {
                let mut p = Poly::int(1);
                for f in fs {
                    p = p.mul(&f.expand()?)?;
                }
                p
            }
            Expr::Add(ts) => {
                let mut p = Poly::zero();
                for t in ts {
                    p.add_assign(&t.expand()?, false);
                    if p.len() > MAX_TERMS {
                        return Err(TooLarge::terms(p.len()));
                    }
                }
                p.check_numbers()?;
                p
            }
        })
    }

    /// The numeric value, evaluated directly on the tree (not through the canonical form).
    pub fn eval(&self, value: &dyn Fn(&Symbol) -> f64) -> f64 {
        match self {
            Expr::Num(n) => n.to_f64(),
            Expr::Param(s) => value(s),
            Expr::Cos(f) => f.eval(value).cos(),
            Expr::Sin(f) => f.eval(value).sin(),
            Expr::Pow(b, e) => b.eval(value).powi(*e),
            Expr::Mul(fs) => fs.iter().map(|f| f.eval(value)).product(),
            Expr::Add(ts) => ts.iter().map(|t| t.eval(value)).sum(),
        }
    }

    /// What evaluating the tree exactly costs, in nodes: a node under a power counts the square
    /// of the power (the digits of an exact value grow with the power, and the work on them
    /// with the square of the digits), an angle form its terms.
    pub(crate) fn eval_cost(&self) -> u64 {
        fn cost(e: &Expr, power: u64) -> u64 {
            let leaf = power.saturating_mul(power);
            match e {
                Expr::Num(_) | Expr::Param(_) => leaf,
                Expr::Cos(f) | Expr::Sin(f) => leaf.saturating_mul(1 + f.terms().len() as u64),
                Expr::Pow(b, k) => cost(b, power.saturating_mul(u64::from(k.unsigned_abs()))),
                Expr::Mul(v) | Expr::Add(v) => {
                    v.iter().fold(1u64, |n, x| n.saturating_add(cost(x, power)))
                }
            }
        }
        cost(self, 1)
    }

    /// Every symbol in the expression, sorted.
    pub(crate) fn symbols(&self) -> Vec<Symbol> {
        let mut out = Vec::new();
        self.collect_symbols(&mut out);
        out.sort();
        out.dedup();
        out
    }

    fn collect_symbols(&self, out: &mut Vec<Symbol>) {
        match self {
            Expr::Num(_) => {}
            Expr::Param(s) => out.push(s.clone()),
            Expr::Cos(f) | Expr::Sin(f) => out.extend(f.terms().iter().map(|(s, _)| s.clone())),
            Expr::Pow(b, _) => b.collect_symbols(out),
            Expr::Mul(v) | Expr::Add(v) => v.iter().for_each(|e| e.collect_symbols(out)),
        }
    }

    /// Every angle form that appears under a cos or sin, in order of first appearance.
    pub(crate) fn angle_forms(&self, out: &mut Vec<AngleForm>) {
        match self {
            Expr::Cos(f) | Expr::Sin(f) if !out.contains(f) => out.push(f.clone()),
            Expr::Pow(b, _) => b.angle_forms(out),
            Expr::Mul(v) | Expr::Add(v) => v.iter().for_each(|e| e.angle_forms(out)),
            _ => {}
        }
    }

    /// The form of a canonical polynomial written out term by term (no compaction): the plain
    /// expansion that compact forms are measured against.
    pub fn from_poly(p: &Poly) -> Expr {
        use crate::algebra::poly::Atom;
        let terms = p
            .terms()
            .map(|(m, c)| {
                let mut fs = vec![Expr::Num(c.clone())];
                for (a, e) in &m.0 {
                    let base = match a {
                        Atom::Param(s) => Expr::Param(s.clone()),
                        Atom::Cos(v) => Expr::Cos(v.form()),
                        Atom::Sin(v) => Expr::Sin(v.form()),
                    };
                    fs.push(if *e == 1 {
                        base
                    } else {
                        Expr::Pow(Box::new(base), *e)
                    });
                }
                Expr::mul(fs)
            })
            .collect();
        Expr::add(terms)
    }
}

/// cos or sin of a constant multiple of 15°, or of zero, as an exact number.
fn trig_constant(f: &AngleForm, cos: bool) -> Option<Number> {
    if !f.is_constant() || !f.consts().is_empty() {
        return None;
    }
    let k = f.deg_in_fifteens()?;
    let (c, s) = crate::algebra::poly::exact_fifteens(k);
    Some(if cos { c } else { s })
}

#[cfg(test)]
mod tests {
    use super::*;

    #[test]
    fn trig_of_constants_and_signs() {
        let t = AngleForm::symbol(Symbol::new("t1"));
        let neg = t.neg();
        assert_eq!(Expr::cos(&neg), Expr::Cos(t.clone()));
        assert_eq!(
            Expr::sin(&neg),
            Expr::Mul(vec![Expr::int(-1), Expr::Sin(t)])
        );
        let d90 = AngleForm::degrees(num_rational::BigRational::from_integer(90.into()));
        assert_eq!(Expr::cos(&d90), Expr::int(0));
        assert_eq!(Expr::sin(&d90), Expr::int(1));
    }

    #[test]
    fn products_fold_numbers() {
        let e = Expr::mul(vec![Expr::int(2), Expr::param("a"), Expr::int(-3)]);
        assert_eq!(e, Expr::Mul(vec![Expr::int(-6), Expr::param("a")]));
        assert_eq!(
            Expr::mul(vec![Expr::int(0), Expr::param("a")]),
            Expr::int(0)
        );
        assert_eq!(Expr::param("a").negate().negate(), Expr::param("a"));
    }
}
