//! From parsed input to algebra: value fields become [`Expr`]s, angle fields [`AngleForm`]s.
//!
//! Angles need a unit: `90deg`, `90°`, `pi/2`, `1.2rad` or a symbol; a bare non-zero number
//! where an angle is expected is an error, not a guess. Powers are limited to |n| ≤
//! [`MAX_POWER`]; division is by non-zero numbers and by parameters only.

use std::collections::BTreeMap;
use std::ops::Range;

use num_bigint::BigInt;
use num_rational::BigRational;
use num_traits::{Signed, ToPrimitive, Zero};

use crate::algebra::angle::{AngleForm, short_decimal};
use crate::algebra::expr::Expr;
use crate::algebra::number::{MAX_RADICAND, Number};
use crate::algebra::parse::{Ast, ExprError, Node, Unit, parse};
use crate::algebra::symbol::Symbol;

/// The largest constant in radians accepted in an angle (degrees and multiples of π have no
/// limit: they are reduced exactly).
pub const MAX_RADIANS: i64 = 1_000_000;

/// The largest exponent accepted in `x^n`.
pub const MAX_POWER: i64 = 32;

/// Parses and lowers a value expression (a length, a coordinate, a matrix entry).
pub fn value(src: &str) -> Result<Expr, ExprError> {
    lower_value(&parse(src)?)
}

/// Parses and lowers an angle.
pub fn angle(src: &str) -> Result<AngleForm, ExprError> {
    lower_angle(&parse(src)?)
}

pub fn lower_value(ast: &Ast) -> Result<Expr, ExprError> {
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
        Node::Add(a, b) => Expr::add(vec![lower_value(a)?, lower_value(b)?]),
        Node::Sub(a, b) => Expr::add(vec![lower_value(a)?, lower_value(b)?.negate()]),
        Node::Mul(a, b) => Expr::mul(vec![lower_value(a)?, lower_value(b)?]),
        Node::Div(a, b) => {
            let num = lower_value(a)?;
            let den = lower_value(b)?;
            Expr::mul(vec![num, reciprocal(den, b.span.clone())?])
        }
        Node::Pow(b, e) => {
            let n = integer_exponent(e)?;
            let base = lower_value(b)?;
            if n < 0 {
                match &base {
                    Expr::Num(_) => {
                        let r = reciprocal(base, b.span.clone())?;
                        power(r, n.unsigned_abs() as i32)
                    }
                    Expr::Param(_) => Expr::Pow(Box::new(base), n as i32),
                    _ => {
                        return Err(ExprError::new(span, "a negative power of an expression")
                            .with_hint(
                                "negative powers are allowed for numbers and symbols only",
                            ));
                    }
                }
            } else {
                power(base, n as i32)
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
                        Some(n) => Expr::Num(n),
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
                "cos" => Expr::cos(&lower_angle(arg)?),
                "sin" => Expr::sin(&lower_angle(arg)?),
                other => return Err(ExprError::new(span, format!("unknown function `{other}`"))),
            }
        }
    })
}

fn power(base: Expr, n: i32) -> Expr {
    match (&base, n) {
        (_, 0) => Expr::int(1),
        (_, 1) => base,
        (Expr::Num(x), _) => Expr::Num(x.pow(n as u32)),
        _ => Expr::Pow(Box::new(base), n),
    }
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
    let v = lower_value(e)?;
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

/// A linear combination under construction: rational coefficients, constant in degrees and
/// radians, and whether it carries a unit at all (a plain number does not).
#[derive(Clone, Default)]
struct Lin {
    syms: BTreeMap<Symbol, BigRational>,
    deg: BigRational,
    rad: BigRational,
    plain: BigRational,
}

impl Lin {
    fn is_plain(&self) -> bool {
        self.syms.is_empty() && self.deg.is_zero() && self.rad.is_zero()
    }

    fn add(mut self, o: Lin, sign: i64) -> Lin {
        let k = BigRational::from_integer(BigInt::from(sign));
        for (s, c) in o.syms {
            let e = self.syms.entry(s).or_insert_with(BigRational::zero);
            *e += c * &k;
        }
        self.syms.retain(|_, c| !c.is_zero());
        self.deg += o.deg * &k;
        self.rad += o.rad * &k;
        self.plain += o.plain * &k;
        self
    }

    fn scale(mut self, q: &BigRational) -> Lin {
        for c in self.syms.values_mut() {
            *c *= q;
        }
        self.syms.retain(|_, c| !c.is_zero());
        self.deg *= q;
        self.rad *= q;
        self.plain *= q;
        self
    }
}

pub fn lower_angle(ast: &Ast) -> Result<AngleForm, ExprError> {
    let mut lin = lin(ast)?;
    if crate::algebra::parse::reading_back() {
        // Printed SymPy text writes radians as plain numbers, as SymPy reads them.
        lin.rad = &lin.rad + &lin.plain;
        lin.plain = BigRational::zero();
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
    if lin.rad.abs() > BigRational::from_integer(BigInt::from(MAX_RADIANS))
        && !crate::algebra::parse::reading_back()
    {
        return Err(ExprError::new(
            ast.span.clone(),
            format!("a constant of more than {MAX_RADIANS} radians cannot be evaluated accurately"),
        )
        .with_hint(
            "write large angles in degrees or as multiples of pi, which are reduced exactly",
        ));
    }
    let mut form = AngleForm::degrees(lin.deg)
        .add_scaled(&AngleForm::radians(lin.rad), 1)
        .expect("no symbols");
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
        form = form
            .add_scaled(&AngleForm::symbol(s), n)
            .ok_or_else(|| ExprError::new(ast.span.clone(), "an angle coefficient is too large"))?;
    }
    Ok(form)
}

fn lin(ast: &Ast) -> Result<Lin, ExprError> {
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
            deg: BigRational::from_integer(BigInt::from(180)),
            ..Lin::default()
        },
        Node::Sym(name) => {
            let mut l = Lin::default();
            l.syms.insert(
                Symbol::new(name),
                BigRational::from_integer(BigInt::from(1)),
            );
            l
        }
        Node::Neg(a) => lin(a)?.scale(&BigRational::from_integer(BigInt::from(-1))),
        Node::Add(a, b) => mixed(lin(a)?, lin(b)?, 1, a, b)?,
        Node::Sub(a, b) => mixed(lin(a)?, lin(b)?, -1, a, b)?,
        Node::Mul(a, b) => {
            let (x, y) = (lin(a)?, lin(b)?);
            match (x.is_plain(), y.is_plain()) {
                (true, _) => y.scale(&x.plain),
                (_, true) => x.scale(&y.plain),
                _ => {
                    return Err(ExprError::new(span, "a product of two angles is not an angle")
                        .with_hint("an angle is linear: a sum of whole multiples of angle symbols plus a constant"));
                }
            }
        }
        Node::Div(a, b) => {
            let (x, y) = (lin(a)?, lin(b)?);
            if !y.is_plain() {
                return Err(ExprError::new(b.span.clone(), "division by an angle"));
            }
            if y.plain.is_zero() {
                return Err(ExprError::new(b.span.clone(), "division by zero"));
            }
            x.scale(&y.plain.recip())
        }
        Node::Pow(..) | Node::Call(..) => {
            return Err(ExprError::new(span, "the angle is not linear in its symbols")
                .with_hint("an angle is a sum of whole multiples of angle symbols plus a constant, such as `q2 - 90deg`"));
        }
    })
}

/// A sum where at most one side is a plain number, which must then be zero.
fn mixed(x: Lin, y: Lin, sign: i64, a: &Ast, b: &Ast) -> Result<Lin, ExprError> {
    for (side, ast, other) in [(&x, a, &y), (&y, b, &x)] {
        if crate::algebra::parse::reading_back() {
            break;
        }
        if side.is_plain() && !side.plain.is_zero() && !other.is_plain() {
            let shown = short_decimal(&side.plain).unwrap_or_else(|| side.plain.to_string());
            return Err(ExprError::new(
                ast.span.clone(),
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
        ];
        for (src, want) in cases {
            assert_eq!(angle(src).unwrap().sympy(), want, "{src}");
        }
    }

    #[test]
    fn angle_errors() {
        let cases = [
            ("90", "has no unit", Some("90deg")),
            ("theta1 + 30", "has no unit", Some("30deg")),
            ("theta1/2", "coefficient 1/2", None),
            ("theta1*theta2", "product of two angles", None),
            ("theta1^2", "not linear", None),
            ("theta1/0", "division by zero", None),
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
        let e = value("sqrt(3)/2*L1 + cos(30deg)").unwrap();
        let v = e.eval(&|_| 2.0);
        assert!((v - (3f64.sqrt() + 3f64.sqrt() / 2.0)).abs() < 1e-12);
    }
}
