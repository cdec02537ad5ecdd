//! A student's joint values for an inverse-kinematics answer: the input syntax plus the
//! inverse functions a solution is written with (`atan2(y, x)`, `atan`, `acos`, `asin`),
//! evaluated twice: exactly (the cosine and sine of an angle as exact numbers, rationals with
//! square roots, wherever the engine's numbers hold them) and in floating point.
//!
//! `acos(1/32)` has cosine 1/32 and sine √1023/32; `atan2(y, x)` has cosine x/r and sine y/r
//! when r² = x² + y² is rational; `30deg` and `pi/6` have their special values; sums and
//! whole multiples of angles follow the addition formulas. A plain number is radians.

use std::ops::Range;

use num_bigint::BigInt;
use num_rational::BigRational;
use num_traits::{Signed, ToPrimitive, Zero};

use crate::algebra::lex::{self, LexError, Token, Unit};
use crate::algebra::number::Number;
use crate::algebra::parse::MAX_LEN;

/// An evaluation error at a byte range of the text, with a hint.
#[derive(Clone, Debug)]
pub(crate) struct EvalError {
    pub(crate) span: Range<usize>,
    pub(crate) message: String,
    pub(crate) hint: Option<String>,
}

fn error(span: Range<usize>, message: impl Into<String>) -> EvalError {
    EvalError {
        span,
        message: message.into(),
        hint: None,
    }
}

impl EvalError {
    fn hint(mut self, h: impl Into<String>) -> Self {
        self.hint = Some(h.into());
        self
    }
}

/// A scalar: exactly where possible, and in floating point.
#[derive(Clone, Debug)]
pub(crate) struct Scalar {
    pub(crate) exact: Option<Number>,
    pub(crate) float: f64,
}

/// An angle: its exact degrees where known (`30deg`, `pi/6`), its exact cosine and sine where
/// known, and its value in radians.
#[derive(Clone, Debug)]
pub(crate) struct Angle {
    deg: Option<BigRational>,
    cs: Option<(Number, Number)>,
    pub(crate) float: f64,
}

impl Angle {
    /// The exact cosine and sine, if known.
    pub(crate) fn cos_sin(&self) -> Option<(Number, Number)> {
        if let Some(cs) = &self.cs {
            return Some(cs.clone());
        }
        let d = self.deg.as_ref()?;
        let k = d / BigRational::from_integer(BigInt::from(15));
        if !k.is_integer() {
            return None;
        }
        Some(crate::algebra::poly::exact_fifteens(
            (k.to_integer() % BigInt::from(24)).to_i64()?,
        ))
    }

    fn of_radians(s: &Scalar) -> Angle {
        let zero = s.exact.as_ref().is_some_and(Number::is_zero);
        Angle {
            deg: zero.then(BigRational::zero),
            cs: zero.then(|| (Number::one(), Number::zero())),
            float: s.float,
        }
    }
}

#[derive(Clone, Debug)]
pub(crate) enum Val {
    S(Scalar),
    A(Angle),
}

impl Val {
    /// The value as an angle (a plain number is radians).
    pub(crate) fn angle(self) -> Angle {
        match self {
            Val::A(a) => a,
            Val::S(s) => Angle::of_radians(&s),
        }
    }

    /// The value as a scalar (an angle is its radians, not exact unless zero).
    pub(crate) fn scalar(self) -> Scalar {
        match self {
            Val::S(s) => s,
            Val::A(a) => Scalar {
                exact: a
                    .deg
                    .as_ref()
                    .filter(|d| d.is_zero())
                    .map(|_| Number::zero()),
                float: a.float,
            },
        }
    }
}

fn num(n: Number) -> Scalar {
    Scalar {
        float: n.to_f64(),
        exact: Some(n),
    }
}

fn rational(n: &Number) -> Option<BigRational> {
    n.as_rational()
}

fn sqrt(n: &Number) -> Option<Number> {
    let q = rational(n)?;
    if q.is_negative() {
        return None;
    }
    Number::sqrt_of(&q)
}

fn add_cs(a: &(Number, Number), b: &(Number, Number), sign: bool) -> (Number, Number) {
    let (c1, s1) = a;
    let (c2, s2) = if sign {
        b.clone()
    } else {
        (b.0.clone(), -&b.1)
    };
    (&(c1 * &c2) - &(s1 * &s2), &(s1 * &c2) + &(c1 * &s2))
}

fn combine(a: Angle, b: Angle, plus: bool) -> Angle {
    let deg = match (&a.deg, &b.deg) {
        (Some(x), Some(y)) => Some(if plus { x + y } else { x - y }),
        _ => None,
    };
    let cs = match (a.cos_sin(), b.cos_sin()) {
        (Some(x), Some(y)) => Some(add_cs(&x, &y, plus)),
        _ => None,
    };
    Angle {
        deg,
        cs,
        float: if plus {
            a.float + b.float
        } else {
            a.float - b.float
        },
    }
}

fn scale(a: Angle, k: &Scalar) -> Angle {
    let q = k.exact.as_ref().and_then(rational);
    let deg = match (&a.deg, &q) {
        (Some(d), Some(q)) => Some(d * q),
        _ => None,
    };
    let cs = match (&q, a.cos_sin()) {
        (Some(q), Some(cs))
            if q.is_integer() && q.abs() <= BigRational::from_integer(12.into()) =>
        {
            let n = q.to_integer().to_i64().unwrap_or(0);
            let mut acc = (Number::one(), Number::zero());
            for _ in 0..n.abs() {
                acc = add_cs(&acc, &cs, n > 0);
            }
            Some(acc)
        }
        _ => None,
    };
    Angle {
        deg,
        cs,
        float: a.float * k.float,
    }
}

/// The tokens of an answer; a refusal in the answers' words.
fn answer_tokens(src: &str) -> Result<Vec<(Token, Range<usize>)>, EvalError> {
    lex::tokens(src, &lex::ANSWER).map_err(|e| match e {
        LexError::Unexpected { at, c } => error(at, format!("unexpected character `{c}`"))
            .hint("write numbers, angles (30deg, pi/6), names and + - * / ^ ( )"),
        LexError::TwoPoints { at, .. }
        | LexError::Digits { at, .. }
        | LexError::NoDigits { at } => {
            let text = &src[at.clone()];
            error(at.clone(), format!("`{text}` is not a number"))
        }
        // Refusals of other syntaxes' rules, in the scalar syntax's words.
        e => {
            let e = crate::algebra::parse::lex_error(src, e);
            EvalError {
                span: e.span,
                message: e.message,
                hint: e.hint,
            }
        }
    })
}

/// Whether a text is a decimal answer: one number written with decimals, signed, in degrees
/// or radians (`1.0573`, `-88.209deg`, `60.58°`) — a rounded value, judged by the places it
/// gives. A formula is not one, whatever numbers it holds (`0.8*sin(theta2)`).
pub(crate) fn is_decimal_answer(text: &str) -> bool {
    decimal_places(text).is_some()
}

/// A decimal answer's places and whether it is in degrees (`-88.209deg`: 3, in degrees);
/// `None` for anything that is not one decimal number.
pub(crate) fn decimal_places(text: &str) -> Option<(u32, bool)> {
    let t = text.trim();
    let t = t.strip_prefix(['-', '+', '−']).unwrap_or(t).trim_start();
    let (t, degrees) = match ["deg", "°", "rad"]
        .iter()
        .find_map(|u| t.strip_suffix(u).map(|r| (r, *u)))
    {
        Some((r, u)) => (r.trim_end(), u != "rad"),
        None => (t, false),
    };
    let (a, b) = t.split_once('.')?;
    let digits = |s: &str| s.chars().all(|c| c.is_ascii_digit());
    (!b.is_empty() && digits(a) && digits(b))
        .then(|| (u32::try_from(b.len()).unwrap_or(u32::MAX), degrees))
}

/// How far a decimal with `places` places may be from the value it rounds: half a unit in its
/// last place (0.866 for √3/2 = 0.8660…, not 0.867), with room for the rounding of floating
/// point.
pub(crate) fn places_tolerance(places: u32) -> f64 {
    0.5 * 10f64.powi(-(places.min(300) as i32)) * (1.0 + 1e-9) + 1e-15
}

/// What a name stands for: a value, or unknown.
pub(crate) type Lookup<'a> = dyn Fn(&str) -> Option<Result<Val, EvalError>> + 'a;

struct P<'a> {
    toks: Vec<(Token, Range<usize>)>,
    pos: usize,
    end: usize,
    depth: usize,
    names: &'a Lookup<'a>,
}

/// Evaluates an answer's text; `names` gives the value of a name (a length, another joint).
pub(crate) fn eval(src: &str, names: &Lookup) -> Result<Val, EvalError> {
    // The limit of every expression of the input (the problem files' parser's).
    if src.len() > MAX_LEN {
        return Err(error(
            0..src.len(),
            format!(
                "the value is {} bytes long; at most {MAX_LEN} are accepted",
                src.len()
            ),
        )
        .hint("write the angle in a shorter form"));
    }
    let toks = answer_tokens(src)?;
    if toks.is_empty() {
        return Err(error(0..src.len(), "the value is empty")
            .hint("write an angle such as \"30deg\", \"pi/6\" or \"acos(1/32)\""));
    }
    let mut p = P {
        toks,
        pos: 0,
        end: src.len(),
        depth: 0,
        names,
    };
    let v = p.sum()?;
    if let Some((_, span)) = p.toks.get(p.pos) {
        return Err(
            error(span.clone(), "expected an operator or the end of the value")
                .hint("write products with `*`"),
        );
    }
    Ok(v)
}

impl P<'_> {
    fn peek(&self) -> Option<&Token> {
        self.toks.get(self.pos).map(|t| &t.0)
    }

    fn span(&self) -> Range<usize> {
        self.toks
            .get(self.pos)
            .map_or(self.end..self.end, |t| t.1.clone())
    }

    fn eat(&mut self, c: char) -> bool {
        if self.peek() == Some(&Token::Op(c)) {
            self.pos += 1;
            true
        } else {
            false
        }
    }

    fn sum(&mut self) -> Result<Val, EvalError> {
        self.depth += 1;
        if self.depth > 64 {
            return Err(error(self.span(), "the value nests more than 64 levels"));
        }
        let mut acc = self.product()?;
        loop {
            let plus = if self.eat('+') {
                true
            } else if self.eat('-') {
                false
            } else {
                break;
            };
            let rhs = self.product()?;
            acc = add(acc, rhs, plus);
        }
        self.depth -= 1;
        Ok(acc)
    }

    fn product(&mut self) -> Result<Val, EvalError> {
        let mut acc = self.unary()?;
        loop {
            let at = self.span();
            let times = if self.eat('*') {
                true
            } else if self.eat('/') {
                false
            } else {
                break;
            };
            let rhs = self.unary()?;
            acc = mul(acc, rhs, times).map_err(|m| error(at.start..self.span().start, m))?;
        }
        Ok(acc)
    }

    fn unary(&mut self) -> Result<Val, EvalError> {
        self.depth += 1;
        if self.depth > 64 {
            return Err(error(self.span(), "the value nests more than 64 levels"));
        }
        let v = if self.eat('-') {
            self.unary().map(neg)
        } else if self.eat('+') {
            self.unary()
        } else {
            self.power()
        };
        self.depth -= 1;
        v
    }

    fn power(&mut self) -> Result<Val, EvalError> {
        let base = self.atom()?;
        if self.eat('^') {
            let at = self.span();
            let e = self.unary()?.scalar();
            let k = e
                .exact
                .as_ref()
                .and_then(rational)
                .filter(|q| q.is_integer() && q.abs() <= BigRational::from_integer(32.into()))
                .and_then(|q| q.to_integer().to_i32())
                .ok_or_else(|| {
                    error(
                        at.clone(),
                        "an exponent must be a whole number from -32 to 32",
                    )
                })?;
            let s = match base {
                Val::S(s) => s,
                Val::A(_) => return Err(error(at, "an angle cannot be raised to a power")),
            };
            let exact = s.exact.as_ref().and_then(|n| {
                let n = if k < 0 { n.inverse()? } else { n.clone() };
                Some(n.pow(k.unsigned_abs()))
            });
            return Ok(Val::S(Scalar {
                exact,
                float: s.float.powi(k),
            }));
        }
        Ok(base)
    }

    fn args(&mut self, name: &str, n: usize, at: Range<usize>) -> Result<Vec<Val>, EvalError> {
        if !self.eat('(') {
            return Err(error(
                at,
                format!("`{name}` needs its argument in parentheses"),
            ));
        }
        let mut out = vec![self.sum()?];
        while self.eat(',') {
            out.push(self.sum()?);
        }
        if !self.eat(')') {
            return Err(error(self.span(), "expected `)`"));
        }
        if out.len() != n {
            return Err(error(
                at,
                format!(
                    "`{name}` takes {n} argument{}",
                    if n == 1 { "" } else { "s" }
                ),
            )
            .hint(if name == "atan2" {
                "atan2(y, x): y first"
            } else {
                "one argument: acos(1/32)"
            }));
        }
        Ok(out)
    }

    fn atom(&mut self) -> Result<Val, EvalError> {
        let Some((tok, span)) = self.toks.get(self.pos).cloned() else {
            return Err(error(self.end..self.end, "the value ends too early"));
        };
        self.pos += 1;
        match tok {
            Token::Num(None, _) => Err(error(span, "expected a number")),
            Token::Num(Some(q), unit) => {
                let n = Number::rational(q.clone());
                Ok(match unit {
                    Some(Unit::Deg) => Val::A(Angle {
                        float: q.to_f64().unwrap_or(f64::NAN).to_radians(),
                        cs: None,
                        deg: Some(q),
                    }),
                    Some(Unit::Rad) => Val::A(Angle::of_radians(&num(n))),
                    None => Val::S(num(n)),
                })
            }
            Token::Op('(') => {
                let v = self.sum()?;
                if !self.eat(')') {
                    return Err(error(self.span(), "expected `)`").hint("every `(` needs its `)`"));
                }
                Ok(v)
            }
            Token::Op(c) => Err(error(span, format!("unexpected `{c}`"))),
            Token::Name(w) => self.word(&w, span),
        }
    }

    fn word(&mut self, w: &str, span: Range<usize>) -> Result<Val, EvalError> {
        let f64_of = |v: &Scalar| v.float;
        match w {
            "pi" => Ok(Val::A(Angle {
                deg: Some(BigRational::from_integer(180.into())),
                cs: None,
                float: std::f64::consts::PI,
            })),
            "sin" | "cos" | "tan" => {
                let a = self.args(w, 1, span.clone())?.remove(0).angle();
                let cs = a.cos_sin();
                let (exact, float) = match w {
                    "sin" => (cs.map(|c| c.1), a.float.sin()),
                    "cos" => (cs.map(|c| c.0), a.float.cos()),
                    _ => (cs.and_then(|(c, s)| Some(&s * &c.inverse()?)), a.float.tan()),
                };
                Ok(Val::S(Scalar { exact, float }))
            }
            "sqrt" => {
                let s = self.args(w, 1, span.clone())?.remove(0).scalar();
                if s.float < 0.0 {
                    return Err(error(span, "sqrt() of a negative number"));
                }
                Ok(Val::S(Scalar {
                    exact: s.exact.as_ref().and_then(sqrt),
                    float: s.float.sqrt(),
                }))
            }
            "atan2" | "arctan2" => {
                let mut a = self.args("atan2", 2, span.clone())?;
                let x = a.pop().expect("two").scalar();
                let y = a.pop().expect("two").scalar();
                let cs = (|| {
                    let (xe, ye) = (x.exact.as_ref()?, y.exact.as_ref()?);
                    let r = sqrt(&(&(xe * xe) + &(ye * ye)))?;
                    let inv = r.inverse()?;
                    Some((xe * &inv, ye * &inv))
                })();
                Ok(Val::A(Angle {
                    deg: None,
                    cs,
                    float: f64_of(&y).atan2(f64_of(&x)),
                }))
            }
            "atan" | "arctan" | "acos" | "arccos" | "asin" | "arcsin" => {
                let t = self.args(w, 1, span.clone())?.remove(0).scalar();
                let one = Number::one();
                let (cs, float) = match w {
                    "atan" | "arctan" => (
                        t.exact.as_ref().and_then(|te| {
                            let r = sqrt(&(&one + &(te * te)))?;
                            let inv = r.inverse()?;
                            Some((inv.clone(), te * &inv))
                        }),
                        t.float.atan(),
                    ),
                    "acos" | "arccos" => {
                        if t.float.abs() > 1.0 + 1e-12 {
                            return Err(error(span, "acos() of a number outside [-1, 1]"));
                        }
                        (
                            t.exact.as_ref().and_then(|te| {
                                Some((te.clone(), sqrt(&(&one - &(te * te)))?))
                            }),
                            t.float.clamp(-1.0, 1.0).acos(),
                        )
                    }
                    _ => {
                        if t.float.abs() > 1.0 + 1e-12 {
                            return Err(error(span, "asin() of a number outside [-1, 1]"));
                        }
                        (
                            t.exact.as_ref().and_then(|te| {
                                Some((sqrt(&(&one - &(te * te)))?, te.clone()))
                            }),
                            t.float.clamp(-1.0, 1.0).asin(),
                        )
                    }
                };
                Ok(Val::A(Angle {
                    deg: None,
                    cs,
                    float,
                }))
            }
            _ => match (self.names)(w) {
                Some(v) => v.map_err(|mut e| {
                    e.span = span;
                    e
                }),
                None => Err(error(span, format!("unknown name `{w}`")).hint(
                    "use numbers, the problem's lengths, the other joints' names and sin, cos, tan, sqrt, atan2(y, x), atan, acos, asin, pi",
                )),
            },
        }
    }
}

fn neg(v: Val) -> Val {
    match v {
        Val::S(s) => Val::S(Scalar {
            exact: s.exact.map(|n| -&n),
            float: -s.float,
        }),
        Val::A(a) => Val::A(Angle {
            deg: a.deg.map(|d| -d),
            cs: a.cs.map(|(c, s)| (c, -&s)),
            float: -a.float,
        }),
    }
}

fn add(a: Val, b: Val, plus: bool) -> Val {
    match (a, b) {
        (Val::S(x), Val::S(y)) => Val::S(Scalar {
            exact: match (x.exact, y.exact) {
                (Some(p), Some(q)) => Some(if plus { &p + &q } else { &p - &q }),
                _ => None,
            },
            float: if plus {
                x.float + y.float
            } else {
                x.float - y.float
            },
        }),
        (a, b) => Val::A(combine(a.angle(), b.angle(), plus)),
    }
}

fn mul(a: Val, b: Val, times: bool) -> Result<Val, String> {
    Ok(match (a, b, times) {
        (Val::S(x), Val::S(y), _) => {
            let exact = match (x.exact, y.exact) {
                (Some(p), Some(q)) if times => Some(&p * &q),
                (Some(p), Some(q)) => {
                    if q.is_zero() {
                        return Err("division by zero".into());
                    }
                    q.inverse().map(|i| &p * &i)
                }
                _ => None,
            };
            Val::S(Scalar {
                exact,
                float: if times {
                    x.float * y.float
                } else {
                    x.float / y.float
                },
            })
        }
        (Val::S(k), Val::A(a), true) | (Val::A(a), Val::S(k), true) => Val::A(scale(a, &k)),
        (Val::A(a), Val::S(k), false) => {
            let inv = match k.exact.as_ref() {
                Some(n) if n.is_zero() => return Err("division by zero".into()),
                Some(n) => n.inverse(),
                None => None,
            };
            Val::A(scale(
                a,
                &Scalar {
                    exact: inv,
                    float: 1.0 / k.float,
                },
            ))
        }
        _ => return Err("a product of two angles is not an angle".into()),
    })
}

/// The exact cosine and sine of a sum of angles with integer coefficients.
pub(crate) fn cs_of_sum(terms: &[(&Angle, i64)]) -> Option<(Number, Number)> {
    let mut acc = (Number::one(), Number::zero());
    for (a, k) in terms {
        let cs = a.cos_sin()?;
        for _ in 0..k.abs() {
            acc = add_cs(&acc, &cs, *k > 0);
        }
    }
    Some(acc)
}

#[cfg(test)]
mod tests {
    use super::*;

    fn none(_: &str) -> Option<Result<Val, EvalError>> {
        None
    }

    fn angle(s: &str) -> Angle {
        eval(s, &none).unwrap().angle()
    }

    #[test]
    fn special_and_inverse_values_are_exact() {
        for (text, deg) in [
            ("30deg", 30.0),
            ("pi/6", 30.0),
            ("2*pi/3 - pi/2", 30.0),
            ("atan2(1, sqrt(3))", 30.0),
            ("acos(sqrt(3)/2)", 30.0),
            ("asin(1/2)", 30.0),
            ("atan(1)", 45.0),
            ("-45°", -45.0),
        ] {
            let a = angle(text);
            assert!((a.float.to_degrees() - deg).abs() < 1e-9, "{text}");
            let (c, s) = a.cos_sin().unwrap_or_else(|| panic!("{text} not exact"));
            assert!((c.to_f64() - a.float.cos()).abs() < 1e-12, "{text}");
            assert!((s.to_f64() - a.float.sin()).abs() < 1e-12, "{text}");
        }
        let a = angle("acos(1/32)");
        assert_eq!(a.cos_sin().unwrap().0, Number::ratio(1, 32));
        assert!(angle("1.0573").cos_sin().is_none());
        for d in ["1.0573", "-88.209deg", "60.58°", " .5 ", "-0.25rad"] {
            assert!(is_decimal_answer(d), "{d}");
        }
        // (text, its places, in degrees)
        let places: &[(&str, u32, bool)] = &[
            ("0.866", 3, false),
            ("-88.209deg", 3, true),
            ("60.58°", 2, true),
            ("1.5rad", 1, false),
            ("4.2206", 4, false),
            ("0.8660 deg", 4, true),
        ];
        for (text, n, deg) in places {
            assert_eq!(decimal_places(text), Some((*n, *deg)), "{text}");
        }
        // Half a unit in the last place: √3/2 is 0.866 and 0.87 and 0.8660, not 0.867 or 0.8661.
        let r3 = 3f64.sqrt() / 2.0;
        for (text, right) in [
            ("0.866", true),
            ("0.87", true),
            ("0.8660", true),
            ("0.867", false),
            ("0.8661", false),
            ("0.9", true),
            ("1.0", false),
        ] {
            let (n, _) = decimal_places(text).unwrap();
            let v: f64 = text.parse().unwrap();
            assert_eq!((v - r3).abs() <= places_tolerance(n), right, "{text}");
        }
        for f in [
            "acos(1/32)",
            "0.8*sin(theta2)",
            "2",
            "30deg",
            "1.2.3",
            "7 - 1.7",
        ] {
            assert!(!is_decimal_answer(f), "{f}");
        }
    }

    #[test]
    fn errors_are_located() {
        let e = eval("atan2(1)", &none).unwrap_err();
        assert_eq!(e.span, 0..5);
        let e = eval("30deg + foo", &none).unwrap_err();
        assert_eq!(e.span, 8..11);
        assert!(eval("acos(2)", &none).is_err());
        assert!(eval("(1 + 2", &none).is_err());
        let deep = format!("{}1", "-".repeat(100_000));
        assert!(eval(&deep, &none).is_err());
        let parens = format!("{}1{}", "(".repeat(100_000), ")".repeat(100_000));
        assert!(eval(&parens, &none).is_err());
        // A power too large for the exact numbers is only inexact, never a hang.
        let v = eval("((((1.5^32)^32)^32)^32)^32", &none).unwrap().scalar();
        assert!(v.exact.is_none_or(|n| n.is_out_of_range()));
    }

    #[test]
    fn numbers_have_the_input_syntax_limit_of_digits() {
        // 60 digits, the limit of every number of the input syntax, the point not counted.
        let sixty = format!("{}.{}", "1".repeat(30), "5".repeat(30));
        assert!(eval(&sixty, &none).is_ok(), "{sixty}");
        let e = eval(&format!("2*{sixty}5"), &none).unwrap_err();
        assert_eq!(e.span, 2..64);
        assert_eq!(e.message, format!("`{sixty}5` is not a number"));
        // A number's refusals in the answers' words, at the number.
        for (text, span, message) in [
            ("1 + 1.2.3", 4..9, "`1.2.3` is not a number"),
            ("2 * .", 4..5, "`.` is not a number"),
            ("30deg $", 6..7, "unexpected character `$`"),
        ] {
            let e = eval(text, &none).unwrap_err();
            assert_eq!((e.span, e.message.as_str()), (span, message), "{text}");
        }
    }
}
