//! From parsed input to algebra: value fields become [`Expr`]s, angle fields [`AngleForm`]s.
//!
//! Angles need a unit: `90deg`, `90°`, `pi/2`, `1.2rad` or a symbol; a bare non-zero number
//! where an angle is expected is an error, not a guess. Powers are limited to |n| ≤
//! `MAX_POWER`, powers of powers to a total exponent of `MAX_DEGREE`; division is by
//! non-zero numbers and by parameters only. A number that passes a limit of the exact numbers
//! (a radicand above `MAX_RADICAND`, products of square roots included, or more than
//! `MAX_BITS` bits) is refused at the part of the expression that formed it.

use std::collections::BTreeMap;
use std::ops::Range;

use num_bigint::BigInt;
use num_rational::BigRational;
use num_traits::{One, Signed, ToPrimitive, Zero};

use crate::algebra::angle::{AngleForm, Constant, short_decimal, split_degrees};
use crate::algebra::expr::Expr;
use crate::algebra::number::{MAX_BITS, MAX_RADICAND, Number, OutOfRange};
use crate::algebra::parse::{Ast, ExprError, Node, Unit, parse};
use crate::algebra::poly::MAX_DEGREE;
use crate::algebra::symbol::Symbol;

/// The largest constant in radians accepted in an angle (degrees and multiples of π have no
/// limit: they are reduced exactly).
pub(crate) const MAX_RADIANS: i64 = 1_000_000;

/// The largest exponent accepted in `x^n`.
pub(crate) const MAX_POWER: i64 = 32;

/// Parses and lowers a value expression (a length, a coordinate, a matrix entry).
pub fn value(src: &str) -> Result<Expr, ExprError> {
    lower_value(&parse(src)?)
}

/// Parses and lowers an expression as kinematex prints it in SymPy syntax, where a plain
/// number in an angle is radians (as SymPy reads it) and each constant of an angle is its
/// own atom: `cos(theta1 + 1/10 + 2*(1/5))`. Input files use [`value`], which refuses a plain
/// number in an angle.
pub fn printed_value(src: &str) -> Result<Expr, ExprError> {
    lower_value_in(&parse(src)?, Mode::Printed)
}

/// How plain numbers in an angle are read.
#[derive(Clone, Copy, PartialEq, Eq)]
enum Mode {
    /// Input: a plain number needs a unit.
    Input,
    /// Printed SymPy text: a plain number is radians.
    Printed,
}

/// Parses and lowers an angle.
pub fn angle(src: &str) -> Result<AngleForm, ExprError> {
    lower_angle(&parse(src)?)
}

pub(crate) fn lower_value(ast: &Ast) -> Result<Expr, ExprError> {
    lower_value_in(ast, Mode::Input)
}

fn lower_value_in(ast: &Ast, mode: Mode) -> Result<Expr, ExprError> {
    let lower_value = |a: &Ast| lower_value_in(a, mode);
    let span = ast.span.clone();
    Ok(match &ast.node {
        Node::Num(q) => Expr::Num(Number::rational(q.clone())),
        Node::Angle(q, u) => {
            return Err(ExprError::new(
                span,
                format!(
                    "an angle ({}) where a value was expected",
                    show_angle(q, *u)
                ),
            )
            .with_hint("angles go inside sin() or cos(), or in an angle field"));
        }
        Node::Pi => Expr::Param(Symbol::new("pi")),
        Node::Sym(name) => Expr::Param(Symbol::new(name)),
        Node::Neg(a) => lower_value(a)?.negate(),
        Node::Sum(terms) => {
            let mut out = Vec::with_capacity(terms.len());
            for (minus, t) in terms {
                let v = lower_value(t)?;
                out.push(if *minus { v.negate() } else { v });
            }
            in_range(Expr::add(out), &span)?
        }
        Node::Product(factors) => {
            // The numbers are multiplied as the factors come, so that a refusal points at the
            // first part of the product that passes a limit.
            let mut out = Vec::with_capacity(factors.len());
            let mut coef = Number::one();
            for (divides, f) in factors {
                let v = lower_value(f)?;
                let v = if *divides {
                    reciprocal(v, f.span.clone())?
                } else {
                    v
                };
                coef = &coef * &v.split_coefficient().0;
                in_range(Expr::Num(coef.clone()), &(span.start..f.span.end))?;
                out.push(v);
            }
            in_range(Expr::mul(out), &span)?
        }
        Node::Pow(b, e) => {
            let n = integer_exponent(e)?;
            let base = lower_value(b)?;
            if n < 0 {
                match &base {
                    Expr::Num(_) => {
                        let r = reciprocal(base, b.span.clone())?;
                        in_range(power(r, n.unsigned_abs() as i32, &span)?, &span)?
                    }
                    Expr::Param(_) => Expr::Pow(Box::new(base), n as i32),
                    Expr::Pow(inner, _) if matches!(inner.as_ref(), Expr::Param(_)) => {
                        power(base.clone(), n as i32, &span)?
                    }
                    _ => {
                        return Err(ExprError::new(span, "a negative power of an expression")
                            .with_hint(
                                "negative powers are allowed for numbers and symbols only",
                            ));
                    }
                }
            } else {
                in_range(power(base, n as i32, &span)?, &span)?
            }
        }
        Node::Call(f, arg) => {
            match f.as_str() {
                "sqrt" => {
                    let inner = lower_value(arg)?;
                    let q = match &inner {
                        Expr::Num(n) => n.as_rational(),
                        _ => None,
                    };
                    let Some(q) = q else {
                        return Err(ExprError::new(arg.span.clone(), "sqrt() of something that is not a rational number")
                        .with_hint("sqrt takes a number such as sqrt(3) or sqrt(1/2); symbols stay outside it"));
                    };
                    if q.is_negative() {
                        return Err(ExprError::new(
                            arg.span.clone(),
                            "sqrt() of a negative number",
                        ));
                    }
                    match Number::sqrt_of(&q) {
                        Some(n) => in_range(Expr::Num(n), &span)?,
                        None => {
                            return Err(ExprError::new(
                                arg.span.clone(),
                                format!(
                                    "sqrt() of a number whose square-free part exceeds {MAX_RADICAND}"
                                ),
                            ));
                        }
                    }
                }
                "cos" => Expr::cos(&lower_angle_in(arg, mode)?),
                "sin" => Expr::sin(&lower_angle_in(arg, mode)?),
                other => return Err(ExprError::new(span, format!("unknown function `{other}`"))),
            }
        }
    })
}

/// `base^n` (n ≥ 0 unless base is a parameter): numbers are raised at once (within
/// [`MAX_BITS`], see [`in_range`]), a power of a power multiplies the exponents, refused past
/// [`MAX_DEGREE`].
fn power(base: Expr, n: i32, span: &Range<usize>) -> Result<Expr, ExprError> {
    Ok(match (base, n) {
        (_, 0) => Expr::int(1),
        (base, 1) => base,
        (Expr::Num(x), _) => Expr::Num(x.pow(n.unsigned_abs())),
        (Expr::Pow(b, k), _) => {
            let total = i64::from(k) * i64::from(n);
            if total.abs() > i64::from(MAX_DEGREE) {
                return Err(degree_error(total, span));
            }
            match total {
                0 => Expr::int(1),
                1 => *b,
                t => Expr::Pow(b, t as i32),
            }
        }
        (base, _) => Expr::Pow(Box::new(base), n),
    })
}

fn degree_error(total: i64, span: &Range<usize>) -> ExprError {
    ExprError::new(
        span.clone(),
        format!("the power has the total exponent {total}; at most {MAX_DEGREE} is accepted (the degree limit)"),
    )
    .with_hint("powers of powers multiply their exponents: (x^32)^32 is x^1024")
}

/// The expression, or a located error when one of its numbers passed a limit of the exact
/// numbers ([`MAX_RADICAND`] for square roots and their products, [`MAX_BITS`] for sizes).
/// Children are checked when they are built, so the numbers of the top level suffice.
fn in_range(e: Expr, span: &Range<usize>) -> Result<Expr, ExprError> {
    let top: &[Expr] = match &e {
        Expr::Mul(v) | Expr::Add(v) => v,
        e => std::slice::from_ref(e),
    };
    for t in top {
        if let Expr::Num(n) = t
            && let Err(why) = n.check()
        {
            let hint = match why {
                OutOfRange::Radicand => format!(
                    "the square-free part of a square root, or of a product of square roots, may be at most {MAX_RADICAND}"
                ),
                OutOfRange::Bits => format!(
                    "exact numbers may have at most {MAX_BITS} bits (about 4,900 digits); write smaller powers"
                ),
            };
            return Err(
                ExprError::new(span.clone(), format!("the value is out of range: {why}"))
                    .with_hint(hint),
            );
        }
    }
    Ok(e)
}

fn reciprocal(den: Expr, span: Range<usize>) -> Result<Expr, ExprError> {
    match &den {
        Expr::Num(n) => match n.inverse() {
            Some(inv) => Ok(Expr::Num(inv)),
            None => Err(ExprError::new(span, "division by zero")),
        },
        Expr::Param(_) => Ok(Expr::Pow(Box::new(den), -1)),
        Expr::Pow(b, e) if matches!(b.as_ref(), Expr::Param(_)) => Ok(Expr::Pow(b.clone(), -e)),
        _ => Err(ExprError::new(
            span,
            "division by an expression that is not a number or a symbol",
        )
        .with_hint("divide by numbers or by single symbols, e.g. `x/(2*L1)` as `x/2/L1`")),
    }
}

fn integer_exponent(e: &Ast) -> Result<i64, ExprError> {
    let v = lower_value_in(e, Mode::Input)?;
    let n = match &v {
        Expr::Num(n) => n.as_i64(),
        _ => None,
    };
    match n {
        Some(n) if n.abs() <= MAX_POWER || crate::algebra::parse::reading_back() => Ok(n),
        Some(n) => Err(ExprError::new(
            e.span.clone(),
            format!("the exponent {n} is too large: at most {MAX_POWER} is accepted"),
        )),
        None => Err(ExprError::new(
            e.span.clone(),
            "an exponent must be a whole number",
        )),
    }
}

/// A linear combination under construction: rational coefficients on symbols and on constant
/// atoms, an exact part (multiples of 7.5°), constants not yet made atoms (`deg`, `rad`: a
/// subexpression such as `37*pi/180` becomes one atom once it meets a sum, a whole-number
/// multiple or the end), and a plain number (no unit).
#[derive(Clone, Default)]
struct Lin {
    syms: BTreeMap<Symbol, BigRational>,
    consts: BTreeMap<Constant, BigRational>,
    exact: BigRational,
    deg: BigRational,
    rad: BigRational,
    plain: BigRational,
}

impl Lin {
    fn is_plain(&self) -> bool {
        self.syms.is_empty()
            && self.consts.is_empty()
            && self.exact.is_zero()
            && self.deg.is_zero()
            && self.rad.is_zero()
    }

    /// Turns the pending constants into atoms (or exact degrees).
    fn finalize(mut self) -> Lin {
        let deg = std::mem::take(&mut self.deg);
        if !deg.is_zero() {
            let (whole, atom) = split_degrees(&deg);
            self.exact += whole;
            if let Some((c, n)) = atom {
                *self.consts.entry(c).or_insert_with(BigRational::zero) += rat(n);
            }
        }
        let rad = std::mem::take(&mut self.rad);
        if !rad.is_zero() {
            let n = if rad.is_negative() { -1 } else { 1 };
            *self
                .consts
                .entry(Constant::Rad(rad.abs()))
                .or_insert_with(BigRational::zero) += rat(n);
        }
        self.consts.retain(|_, c| !c.is_zero());
        self
    }

    /// Folds atoms and the exact part back into pending constants (before a scaling that is
    /// not by a whole number: (37°)/2 is the constant 18.5°).
    fn dissolve(mut self) -> Lin {
        self.deg += std::mem::take(&mut self.exact);
        for (c, n) in std::mem::take(&mut self.consts) {
            match c {
                Constant::Deg(d) => self.deg += d * n,
                Constant::Rad(r) => self.rad += r * n,
            }
        }
        self
    }

    /// A plain number read as radians (printed SymPy text).
    fn plain_as_radians(mut self) -> Lin {
        self.rad += std::mem::take(&mut self.plain);
        self.finalize()
    }

    fn add(self, o: Lin, sign: i64) -> Lin {
        let mut out = self.finalize();
        let o = o.finalize().scale(&rat(sign));
        // Only the entries that o touches can vanish: a long sum stays linear in its length.
        for (s, c) in o.syms {
            let e = out.syms.entry(s.clone()).or_insert_with(BigRational::zero);
            if e.is_zero() {
                *e = c;
            } else {
                *e += c;
            }
            if e.is_zero() {
                out.syms.remove(&s);
            }
        }
        for (k, c) in o.consts {
            let e = out
                .consts
                .entry(k.clone())
                .or_insert_with(BigRational::zero);
            *e += c;
            if e.is_zero() {
                out.consts.remove(&k);
            }
        }
        if !o.exact.is_zero() {
            out.exact += o.exact;
        }
        if !o.plain.is_zero() {
            out.plain += o.plain;
        }
        out
    }

    /// Times q: a whole number multiplies the atoms, any other number folds them first.
    fn times(self, q: &BigRational) -> Lin {
        if q.is_integer() {
            self.finalize().scale(q)
        } else {
            self.dissolve().scale(q)
        }
    }

    fn scale(mut self, q: &BigRational) -> Lin {
        if q.is_one() {
            return self;
        }
        for c in self.syms.values_mut() {
            *c *= q;
        }
        self.syms.retain(|_, c| !c.is_zero());
        for c in self.consts.values_mut() {
            *c *= q;
        }
        self.consts.retain(|_, c| !c.is_zero());
        // Zeros stay zero without the big-number work of a product.
        for x in [
            &mut self.exact,
            &mut self.deg,
            &mut self.rad,
            &mut self.plain,
        ] {
            if !x.is_zero() {
                *x *= q;
            }
        }
        self
    }
}

fn rat(n: i64) -> BigRational {
    BigRational::from_integer(BigInt::from(n))
}

/// The largest whole multiple of one constant angle kept as a multiple of its atom; a larger
/// one (`100*37deg`) becomes a constant of its own, so that its expansion stays small.
const MAX_CONSTANT_MULTIPLE: i64 = 8;

pub(crate) fn lower_angle(ast: &Ast) -> Result<AngleForm, ExprError> {
    lower_angle_in(ast, Mode::Input)
}

fn lower_angle_in(ast: &Ast, mode: Mode) -> Result<AngleForm, ExprError> {
    let mut lin = lin(ast, mode)?;
    if mode == Mode::Printed {
        lin = lin.plain_as_radians();
    }
    let bits = |q: &BigRational| q.numer().bits() + q.denom().bits();
    let widest = [&lin.deg, &lin.rad, &lin.plain, &lin.exact]
        .into_iter()
        .chain(lin.syms.values())
        .chain(lin.consts.values())
        .map(bits)
        .max()
        .unwrap_or(0);
    if widest > MAX_BITS {
        return Err(ExprError::new(
            ast.span.clone(),
            format!(
                "the angle is out of range: a number of more than {MAX_BITS} bits (the size limit of exact numbers)"
            ),
        ));
    }
    if !lin.plain.is_zero() {
        let shown = short_decimal(&lin.plain).unwrap_or_else(|| lin.plain.to_string());
        return Err(ExprError::new(
            ast.span.clone(),
            format!("the number {shown} has no unit where an angle is expected"),
        )
        .with_hint(format!(
            "write `{shown}deg` for degrees or `{shown}rad` for radians"
        )));
    }
    let mut lin = lin.finalize();
    // Large multiples of one constant become a constant of their own (exact for degrees,
    // whose sum is reduced by whole turns; for radians the sum stays exact too).
    let big: Vec<(Constant, BigRational)> = lin
        .consts
        .iter()
        .filter(|(_, n)| n.abs() > rat(MAX_CONSTANT_MULTIPLE))
        .map(|(c, n)| (c.clone(), n.clone()))
        .collect();
    for (c, n) in big {
        lin.consts.remove(&c);
        match c {
            Constant::Deg(d) => lin.deg += d * n,
            Constant::Rad(r) => lin.rad += r * n,
        }
    }
    let lin = lin.finalize();
    let radians: BigRational = lin
        .consts
        .iter()
        .filter_map(|(c, n)| match c {
            Constant::Rad(r) => Some(r * n.abs()),
            Constant::Deg(_) => None,
        })
        .sum();
    if radians > rat(MAX_RADIANS) && !crate::algebra::parse::reading_back() {
        return Err(ExprError::new(
            ast.span.clone(),
            format!("a constant of more than {MAX_RADIANS} radians cannot be evaluated accurately"),
        )
        .with_hint(
            "write large angles in degrees or as multiples of pi, which are reduced exactly",
        ));
    }
    let mut form = AngleForm::degrees(lin.exact);
    for (c, n) in lin.consts {
        let n = n
            .to_integer()
            .to_i64()
            .expect("at most MAX_CONSTANT_MULTIPLE");
        form = form
            .add_scaled(&AngleForm::constant(c, n), 1)
            .expect("small coefficients");
    }
    let mut syms = Vec::with_capacity(lin.syms.len());
    for (s, c) in lin.syms {
        let n = if c.is_integer() {
            c.to_integer().to_i64()
        } else {
            None
        };
        let Some(n) = n else {
            return Err(ExprError::new(
                ast.span.clone(),
                format!(
                    "the angle has the coefficient {c} on `{s}`; only whole multiples of an angle are supported"
                ),
            ));
        };
        syms.push((s, n));
    }
    form.add_scaled(&AngleForm::of_symbols(syms), 1)
        .ok_or_else(|| ExprError::new(ast.span.clone(), "an angle coefficient is too large"))
}

fn lin(ast: &Ast, mode: Mode) -> Result<Lin, ExprError> {
    let lin = |a: &Ast| lin(a, mode);
    let span = ast.span.clone();
    Ok(match &ast.node {
        Node::Num(q) => Lin {
            plain: q.clone(),
            ..Lin::default()
        },
        Node::Angle(q, Unit::Deg) => Lin {
            deg: q.clone(),
            ..Lin::default()
        },
        Node::Angle(q, Unit::Rad) => Lin {
            rad: q.clone(),
            ..Lin::default()
        },
        Node::Pi => Lin {
            deg: rat(180),
            ..Lin::default()
        },
        Node::Sym(name) => {
            let mut l = Lin::default();
            l.syms.insert(Symbol::new(name), rat(1));
            l
        }
        Node::Neg(a) => lin(a)?.times(&rat(-1)),
        Node::Sum(terms) => {
            // Left to right, as (((a ± b) ± c) …): the sum so far spans from the first term.
            let mut acc: Option<(Lin, Range<usize>)> = None;
            for (minus, t) in terms {
                let y = lin(t)?;
                acc = Some(match acc {
                    None if *minus => (y.times(&rat(-1)), t.span.clone()),
                    None => (y, t.span.clone()),
                    Some((x, xs)) => {
                        let s = xs.start..t.span.end;
                        let sign = if *minus { -1 } else { 1 };
                        (mixed(x, y, sign, &xs, &t.span, mode)?, s)
                    }
                });
            }
            acc.map(|a| a.0).unwrap_or_default()
        }
        Node::Product(factors) => {
            let mut acc: Option<Lin> = None;
            for (divides, f) in factors {
                let y = lin(f)?;
                acc = Some(match acc {
                    None => y,
                    Some(x) if *divides => {
                        if !y.is_plain() {
                            return Err(ExprError::new(f.span.clone(), "division by an angle"));
                        }
                        if y.plain.is_zero() {
                            return Err(ExprError::new(f.span.clone(), "division by zero"));
                        }
                        x.times(&y.plain.recip())
                    }
                    Some(x) => match (x.is_plain(), y.is_plain()) {
                        // Printed text: `2*(1/5)` is twice the atom 1/5 rad.
                        (true, true) if mode == Mode::Printed && x.plain.is_integer() => {
                            y.plain_as_radians().scale(&x.plain)
                        }
                        (true, _) => y.times(&x.plain),
                        (_, true) => x.times(&y.plain),
                        _ => {
                            return Err(ExprError::new(span, "a product of two angles is not an angle")
                                .with_hint("an angle is linear: a sum of whole multiples of angle symbols plus a constant"));
                        }
                    },
                });
            }
            acc.unwrap_or_default()
        }
        // A power of numbers is a number (`2*10^(1)*(1deg)`, as `2e1deg` is printed).
        Node::Pow(..) if let Ok(Expr::Num(n)) = lower_value_in(ast, mode) => {
            let Some(q) = n.as_rational() else {
                return Err(ExprError::new(span, "an irrational number in an angle")
                    .with_hint("write the angle in degrees or as a multiple of pi"));
            };
            Lin {
                plain: q,
                ..Lin::default()
            }
        }
        Node::Pow(..) | Node::Call(..) => {
            return Err(ExprError::new(span, "the angle is not linear in its symbols")
                .with_hint("an angle is a sum of whole multiples of angle symbols plus a constant, such as `q2 - 90deg`"));
        }
    })
}

/// For each symbol whose coefficient inside some `sin` or `cos` of `ast` is not whole, the
/// least common multiple of those coefficients' denominators (`cos(theta2/2)` gives
/// `theta2`: 2): taking the symbol as that multiple of a new one makes every angle whole. An
/// argument that is no angle is passed over (lowering refuses it where it stands).
pub(crate) fn angle_denominators(ast: &Ast) -> BTreeMap<Symbol, u64> {
    fn walk(ast: &Ast, out: &mut BTreeMap<Symbol, u64>) {
        if let Node::Call(f, arg) = &ast.node
            && matches!(f.as_str(), "sin" | "cos")
            && let Ok(l) = lin(arg, Mode::Input)
        {
            for (s, c) in l.syms {
                let Some(d) = c.denom().to_u64() else {
                    continue;
                };
                if d > 1 {
                    let e = out.entry(s).or_insert(1);
                    *e = num_integer::Integer::lcm(e, &d);
                }
            }
        }
        match &ast.node {
            Node::Neg(x) | Node::Call(_, x) => walk(x, out),
            Node::Pow(x, y) => {
                walk(x, out);
                walk(y, out);
            }
            Node::Sum(v) | Node::Product(v) => v.iter().for_each(|(_, x)| walk(x, out)),
            Node::Num(_) | Node::Angle(..) | Node::Pi | Node::Sym(_) => {}
        }
    }
    let mut out = BTreeMap::new();
    walk(ast, &mut out);
    out
}

/// A sum where at most one side is a plain number, which must then be zero.
fn mixed(
    x: Lin,
    y: Lin,
    sign: i64,
    a: &Range<usize>,
    b: &Range<usize>,
    mode: Mode,
) -> Result<Lin, ExprError> {
    if mode == Mode::Printed {
        return Ok(x.plain_as_radians().add(y.plain_as_radians(), sign));
    }
    for (side, at, other) in [(&x, a, &y), (&y, b, &x)] {
        if side.is_plain() && !side.plain.is_zero() && !other.is_plain() {
            let shown = short_decimal(&side.plain).unwrap_or_else(|| side.plain.to_string());
            return Err(ExprError::new(
                at.clone(),
                format!("the number {shown} has no unit where an angle is expected"),
            )
            .with_hint(format!(
                "write `{shown}deg` for degrees or `{shown}rad` for radians"
            )));
        }
    }
    Ok(x.add(y, sign))
}

fn show_angle(q: &BigRational, u: Unit) -> String {
    let v = short_decimal(q).unwrap_or_else(|| q.to_string());
    match u {
        Unit::Deg => format!("{v}deg"),
        Unit::Rad => format!("{v}rad"),
    }
}

#[cfg(test)]
mod tests {
    use super::*;

    #[test]
    fn the_denominators_of_half_angles() {
        // (text, symbol, the multiple it is taken of)
        let cases: &[(&str, &[(&str, u64)])] = &[
            ("1 - 2*sin(theta2/2)^2", &[("theta2", 2)]),
            (
                "cos(theta1/2 + theta2/3)*sin(theta1/4)",
                &[("theta1", 4), ("theta2", 3)],
            ),
            ("cos(theta1 + theta2)", &[]),
            ("L1*cos(2*theta1)", &[]),
            ("sin(0.5*q1)", &[("q1", 2)]),
        ];
        for (text, want) in cases {
            let got = angle_denominators(&crate::algebra::parse::parse(text).unwrap());
            let got: Vec<(&str, u64)> = got.iter().map(|(s, k)| (s.name(), *k)).collect();
            assert_eq!(&got, want, "{text}");
        }
    }

    #[test]
    fn angles_lower_with_units() {
        let cases = [
            ("theta1", "theta1"),
            ("q2 - 90deg", "q2 - pi/2"),
            ("-q1", "-q1"),
            ("pi/2", "pi/2"),
            ("90°", "pi/2"),
            ("2*pi/3", "2*pi/3"),
            ("1.2rad", "6/5"),
            ("0", "0"),
            ("theta1 + theta2 - theta4", "theta1 + theta2 - theta4"),
            ("(theta1 + 30deg)*2", "2*theta1 + pi/3"),
            // Powers of numbers are numbers: `2e1deg` is printed as 2·10¹°.
            ("(2*10^(1))*(1deg)", "pi/9"),
            ("2^2*theta1", "4*theta1"),
        ];
        for (src, want) in cases {
            assert_eq!(angle(src).unwrap().sympy(), want, "{src}");
        }
    }

    #[test]
    fn angle_errors() {
        let huge = format!("{}deg", vec!["1e40"; 200].join("*"));
        let cases = [
            ("90", "has no unit", Some("90deg")),
            ("theta1 + 30", "has no unit", Some("30deg")),
            ("theta1/2", "coefficient 1/2", None),
            ("theta1*theta2", "product of two angles", None),
            ("theta1^2", "not linear", None),
            ("2^theta1", "not linear", None),
            ("sqrt(2)^3*theta1", "irrational", None),
            ("theta1/0", "division by zero", None),
            (huge.as_str(), "out of range", None),
        ];
        for (src, msg, hint) in cases {
            let e = angle(src).unwrap_err();
            assert!(e.message.contains(msg), "{src}: {}", e.message);
            if let Some(h) = hint {
                assert!(
                    e.hint.as_deref().unwrap_or("").contains(h),
                    "{src}: {:?}",
                    e.hint
                );
            }
        }
    }

    #[test]
    fn values_lower() {
        assert_eq!(value("1/0").unwrap_err().message, "division by zero");
        assert!(
            value("x/(a+b)")
                .unwrap_err()
                .message
                .contains("not a number or a symbol")
        );
        assert!(value("x^100").unwrap_err().message.contains("too large"));
        assert!(value("x^0.5").unwrap_err().message.contains("whole number"));
        assert!(value("sqrt(x)").is_err());
        assert!(value("sqrt(-2)").is_err());
        assert!(value("90deg").unwrap_err().message.contains("an angle"));
        let cases: &[(&str, Option<&str>)] = &[
            (
                "sqrt(999983)*sqrt(999979)*sqrt(999961)*sqrt(999959)",
                Some("radicand limit"),
            ),
            ("sqrt(999983)*sqrt(999979)", Some("radicand limit")),
            ("sqrt(999983)*sqrt(999983)", None),
            (
                "(sqrt(999983) + sqrt(999979))*(sqrt(999983) - sqrt(999979))",
                None,
            ),
            ("(sqrt(999983) + sqrt(999979))^2", Some("radicand limit")),
            ("1/(sqrt(999983) + sqrt(999979))", None),
            ("((((2^32)^32)^32)^32)^32", Some("bits")),
            ("(2^32)^32", None),
            ("1e40^8", None),
            ("(1e40^8)^32", Some("bits")),
            ("(1e40^8)^8", None),
            ("((x^32)^32)^32", Some("degree limit")),
            ("(x^32)^32", Some("degree limit")),
            ("(x^32)^31", None),
            ("(x^-32)^-32", Some("degree limit")),
            ("(x^-32)^31", None),
            ("(x^-10)^-10", None),
            ("(x^10)^0", None),
        ];
        for (src, refusal) in cases {
            match (value(src), refusal) {
                (Ok(_), None) => {}
                (Err(e), Some(want)) => assert!(e.message.contains(want), "{src}: {}", e.message),
                (got, _) => panic!("{src}: {got:?}"),
            }
        }
        let e = value("sqrt(999983)*sqrt(999979)*2").unwrap_err();
        assert_eq!(e.span, 0..25, "the product that passed the limit");
        let e = value("sqrt(3)/2*L1 + cos(30deg)").unwrap();
        let v = e.eval(&|_| 2.0);
        assert!((v - (3f64.sqrt() + 3f64.sqrt() / 2.0)).abs() < 1e-12);
    }
}
