//! The input syntax of expressions and angles, parsed into a tree that remembers where each
//! part stands, so that every error can point at the column it is about.
//!
//! Numbers (`2`, `0.8`, `1e-3`), angles with a unit (`90deg`, `90°`, `1.2rad`), `pi`, symbols
//! (`L11`, `L_11`, `theta1`, `θ1`), `+ - * / ^` (also `**`), parentheses and the functions
//! `sin`, `cos`, `sqrt`. Limits: `MAX_DEPTH` levels of nesting, `MAX_LEN` characters,
//! `MAX_DIGITS` digits in a number, exponents of numbers within ±`MAX_EXP10`. Sums and
//! products are n-ary nodes built in a loop, so a flat `x + x + … + x` is one level deep and no
//! walk over the tree (lowering, dropping it) recurses per term.

use std::ops::Range;

use num_bigint::BigInt;
use num_rational::BigRational;

/// The deepest nesting of parentheses, functions and operators accepted.
pub(crate) const MAX_DEPTH: usize = 64;
/// The longest expression accepted, in bytes.
pub(crate) const MAX_LEN: usize = 10_000;
/// The most digits a number literal may have.
pub(crate) const MAX_DIGITS: usize = 60;
/// The largest decimal exponent of a number literal (`1e40`).
pub(crate) const MAX_EXP10: i64 = 40;

/// The nesting limit while reading back text that kinematex printed itself (see [`read_back`]).
pub(crate) const READ_BACK_DEPTH: usize = 512;

thread_local! {
    static READING_BACK: std::cell::Cell<bool> = const { std::cell::Cell::new(false) };
}

/// Runs `f` with the limits for reading back kinematex's own printed text: no limit on the
/// length, the digits of a number, the exponent of a power or the size of a constant angle
/// (the printed form of a result can be larger than any input), and nesting up to
/// [`READ_BACK_DEPTH`] levels. Inputs always get the documented limits.
pub(crate) fn read_back<T>(f: impl FnOnce() -> T) -> T {
    let before = READING_BACK.with(|r| r.replace(true));
    let out = f();
    READING_BACK.with(|r| r.set(before));
    out
}

/// Whether the input limits are lifted (inside [`read_back`]).
pub(crate) fn reading_back() -> bool {
    READING_BACK.with(|r| r.get())
}

/// An error located in the expression text (byte offsets).
#[derive(Debug, Clone, PartialEq, Eq)]
pub struct ExprError {
    /// The bytes of the text in error.
    pub span: Range<usize>,
    /// What is wrong.
    pub message: String,
    /// How to fix it, if there is a hint.
    pub hint: Option<String>,
}

impl ExprError {
    pub(crate) fn new(span: Range<usize>, message: impl Into<String>) -> Self {
        ExprError {
            span,
            message: message.into(),
            hint: None,
        }
    }

    pub(crate) fn with_hint(mut self, hint: impl Into<String>) -> Self {
        self.hint = Some(hint.into());
        self
    }
}

/// The unit written after a number.
#[derive(Debug, Clone, Copy, PartialEq, Eq)]
pub(crate) enum Unit {
    Deg,
    Rad,
}

/// A parsed expression with the byte span of each node.
#[derive(Debug, Clone, PartialEq)]
pub struct Ast {
    pub(crate) span: Range<usize>,
    pub(crate) node: Node,
}

#[derive(Debug, Clone, PartialEq)]
pub(crate) enum Node {
    Num(BigRational),
    Angle(BigRational, Unit),
    Pi,
    Sym(String),
    Neg(Box<Ast>),
    /// `a + b - c …`: the terms in order, each with whether it is subtracted. A flat sum is one
    /// node however long it is, so no walk over it recurses per term.
    Sum(Vec<(bool, Ast)>),
    /// `a * b / c …`: the factors in order, each with whether it divides.
    Product(Vec<(bool, Ast)>),
    Pow(Box<Ast>, Box<Ast>),
    Call(String, Box<Ast>),
}

impl Ast {
    /// Calls `f` with each symbol as it is written and where, in order: the names of the text,
    /// before lowering drops any (`0*theta3`).
    pub(crate) fn symbols(&self, f: &mut dyn FnMut(&str, &Range<usize>)) {
        match &self.node {
            Node::Sym(name) => f(name, &self.span),
            Node::Neg(x) | Node::Call(_, x) => x.symbols(f),
            Node::Pow(x, y) => {
                x.symbols(f);
                y.symbols(f);
            }
            Node::Sum(v) | Node::Product(v) => v.iter().for_each(|(_, x)| x.symbols(f)),
            Node::Num(_) | Node::Angle(..) | Node::Pi => {}
        }
    }

    /// Calls `f` on each child of the node, in order (none for a leaf).
    pub(crate) fn for_each_child_mut(&mut self, mut f: impl FnMut(&mut Ast)) {
        match &mut self.node {
            Node::Neg(x) | Node::Call(_, x) => f(x),
            Node::Pow(x, y) => {
                f(x);
                f(y);
            }
            Node::Sum(v) | Node::Product(v) => v.iter_mut().for_each(|(_, x)| f(x)),
            Node::Num(_) | Node::Angle(..) | Node::Pi | Node::Sym(_) => {}
        }
    }
}

#[derive(Debug, Clone, PartialEq)]
enum Tok {
    Num(BigRational, Option<Unit>),
    Ident(String),
    Op(char),
    Open,
    Close,
}

/// Function names the syntax knows.
pub(crate) const FUNCTIONS: &[&str] = &["sin", "cos", "sqrt"];

/// Parses an expression.
pub fn parse(src: &str) -> Result<Ast, ExprError> {
    if src.len() > MAX_LEN && !reading_back() {
        return Err(ExprError::new(
            0..src.len(),
            format!(
                "the expression is {} bytes long; at most {MAX_LEN} are accepted",
                src.len()
            ),
        ));
    }
    let toks = lex(src)?;
    if toks.is_empty() {
        return Err(ExprError::new(0..src.len(), "the expression is empty")
            .with_hint("write a number, a symbol or an angle such as \"0\", \"L1\" or \"90deg\""));
    }
    let mut p = Parser {
        toks,
        pos: 0,
        depth: 0,
        end: src.len(),
    };
    let ast = p.expr()?;
    if let Some((t, span)) = p.toks.get(p.pos) {
        let msg = match t {
            Tok::Close => "unbalanced parenthesis: this `)` has no `(`".to_string(),
            _ => "expected an operator (`+ - * / ^`) or the end of the expression".to_string(),
        };
        let mut e = ExprError::new(span.clone(), msg);
        if matches!(t, Tok::Ident(_) | Tok::Num(..) | Tok::Open) {
            e = e.with_hint("write products with `*`, e.g. `2*L1`");
        }
        return Err(e);
    }
    Ok(ast)
}

fn lex(src: &str) -> Result<Vec<(Tok, Range<usize>)>, ExprError> {
    let mut out = Vec::new();
    let chars: Vec<(usize, char)> = src.char_indices().collect();
    let at = |i: usize| chars.get(i).map(|c| c.1);
    let off = |i: usize| chars.get(i).map_or(src.len(), |c| c.0);
    let mut i = 0;
    while i < chars.len() {
        let c = chars[i].1;
        let start = off(i);
        if c.is_whitespace() {
            i += 1;
        } else if c.is_ascii_digit() || (c == '.' && at(i + 1).is_some_and(|d| d.is_ascii_digit()))
        {
            let mut j = i;
            while at(j).is_some_and(|d| d.is_ascii_digit() || d == '.') {
                j += 1;
            }
            let mantissa = &src[start..off(j)];
            let mut exp10: i64 = 0;
            // An exponent: e or E, an optional sign, digits (but not the `e` of a unit or name).
            if matches!(at(j), Some('e' | 'E')) {
                let mut k = j + 1;
                if matches!(at(k), Some('+' | '-')) {
                    k += 1;
                }
                if at(k).is_some_and(|d| d.is_ascii_digit()) {
                    while at(k).is_some_and(|d| d.is_ascii_digit()) {
                        k += 1;
                    }
                    let text = &src[off(j) + 1..off(k)];
                    exp10 = text.parse::<i64>().unwrap_or(i64::MAX);
                    if exp10.abs() > MAX_EXP10 && !reading_back() {
                        return Err(ExprError::new(
                            start..off(k),
                            format!(
                                "the number `{}` is out of range: exponents go up to ±{MAX_EXP10}",
                                &src[start..off(k)]
                            ),
                        ));
                    }
                    j = k;
                }
            }
            let value = decimal(mantissa, exp10).map_err(|m| ExprError::new(start..off(j), m))?;
            // A unit directly after the number.
            let rest = &src[off(j)..];
            let (unit, len) = if rest.starts_with("deg") && !ident_continues(&rest[3..]) {
                (Some(Unit::Deg), 3)
            } else if rest.starts_with('°') {
                (Some(Unit::Deg), 1)
            } else if rest.starts_with("rad") && !ident_continues(&rest[3..]) {
                (Some(Unit::Rad), 3)
            } else {
                (None, 0)
            };
            j += len;
            if unit.is_none() && at(j).is_some_and(|d| d.is_alphabetic() || d == '_') {
                let mut k = j;
                while at(k).is_some_and(|d| d.is_alphanumeric() || d == '_') {
                    k += 1;
                }
                return Err(ExprError::new(
                    start..off(k),
                    format!(
                        "`{}` is not a number, a unit or a symbol",
                        &src[start..off(k)]
                    ),
                )
                .with_hint(format!(
                    "write products with `*` (`{}*{}`); the units are `deg`, `°` and `rad`",
                    &src[start..off(j)],
                    &src[off(j)..off(k)]
                )));
            }
            if unit.is_none()
                && let Some(e) = spaced_unit(src, start..off(j), &src[off(j)..])
            {
                return Err(e);
            }
            out.push((Tok::Num(value, unit), start..off(j)));
            i = j;
        } else if c.is_alphabetic() || c == '_' {
            let mut j = i;
            while at(j).is_some_and(|d| d.is_alphanumeric() || d == '_') {
                j += 1;
            }
            let name = crate::algebra::symbol::spelling(&src[start..off(j)]).map_err(|e| {
                ExprError::new(start + e.at.start..start + e.at.end, e.message).with_hint(e.hint)
            })?;
            out.push((Tok::Ident(name), start..off(j)));
            i = j;
        } else if c == '*' && at(i + 1) == Some('*') {
            out.push((Tok::Op('^'), start..off(i + 2)));
            i += 2;
        } else if "+-*/^".contains(c) {
            out.push((Tok::Op(c), start..off(i + 1)));
            i += 1;
        } else if c == '−' {
            out.push((Tok::Op('-'), start..off(i + 1)));
            i += 1;
        } else if c == '(' {
            out.push((Tok::Open, start..off(i + 1)));
            i += 1;
        } else if c == ')' {
            out.push((Tok::Close, start..off(i + 1)));
            i += 1;
        } else {
            return Err(
                ExprError::new(start..off(i + 1), format!("unexpected character `{c}`")).with_hint(
                    "expressions use numbers, symbols, `+ - * / ^`, parentheses, sin, cos and sqrt",
                ),
            );
        }
    }
    Ok(out)
}

/// `90 deg`: a unit after a space, which would otherwise read as a second symbol.
fn spaced_unit(src: &str, number: Range<usize>, rest: &str) -> Option<ExprError> {
    let unit_at = rest.len() - rest.trim_start().len();
    let after = &rest[unit_at..];
    if unit_at == 0 {
        return None;
    }
    let unit = ["deg", "rad", "°"]
        .into_iter()
        .find(|u| after.starts_with(u) && (*u == "°" || !ident_continues(&after[u.len()..])))?;
    let end = number.end + unit_at + unit.len();
    let num = &src[number.clone()];
    Some(
        ExprError::new(
            number.start..end,
            format!("a space between the number {num} and its unit `{unit}`"),
        )
        .with_hint(format!("write `{num}{unit}`, with no space")),
    )
}

fn ident_continues(rest: &str) -> bool {
    rest.chars()
        .next()
        .is_some_and(|c| c.is_alphanumeric() || c == '_')
}

/// The exact value of a decimal literal `123.45` times 10^exp10.
fn decimal(text: &str, exp10: i64) -> Result<BigRational, String> {
    let (int, frac) = match text.split_once('.') {
        Some((a, b)) => (a, b),
        None => (text, ""),
    };
    if frac.contains('.') {
        return Err(format!(
            "`{text}` is not a number: it has two decimal points"
        ));
    }
    let digits = format!("{int}{frac}");
    if digits.len() > MAX_DIGITS && !reading_back() {
        return Err(format!(
            "the number has {} digits; at most {MAX_DIGITS} are accepted",
            digits.len()
        ));
    }
    let n: BigInt = digits
        .parse()
        .map_err(|_| format!("`{text}` is not a number"))?;
    let scale = exp10 - frac.len() as i64;
    let ten = BigInt::from(10);
    Ok(if scale >= 0 {
        BigRational::from_integer(n * ten.pow(scale as u32))
    } else {
        BigRational::new(n, ten.pow((-scale) as u32))
    })
}

/// One operand as itself, several as one n-ary node spanning them all.
fn flat(mut parts: Vec<(bool, Ast)>, node: fn(Vec<(bool, Ast)>) -> Node) -> Ast {
    if parts.len() == 1
        && let Some((_, only)) = parts.pop()
    {
        return only;
    }
    let start = parts.first().map_or(0, |p| p.1.span.start);
    let end = parts.last().map_or(0, |p| p.1.span.end);
    Ast {
        span: start..end,
        node: node(parts),
    }
}

struct Parser {
    toks: Vec<(Tok, Range<usize>)>,
    pos: usize,
    depth: usize,
    end: usize,
}

impl Parser {
    fn peek(&self) -> Option<&Tok> {
        self.toks.get(self.pos).map(|t| &t.0)
    }

    fn here(&self) -> Range<usize> {
        self.toks
            .get(self.pos)
            .map_or(self.end..self.end, |t| t.1.clone())
    }

    fn enter(&mut self) -> Result<(), ExprError> {
        self.depth += 1;
        let max = if reading_back() {
            READ_BACK_DEPTH
        } else {
            MAX_DEPTH
        };
        if self.depth > max {
            return Err(ExprError::new(
                self.here(),
                format!("the expression nests deeper than {max} levels"),
            ));
        }
        Ok(())
    }

    fn expr(&mut self) -> Result<Ast, ExprError> {
        self.enter()?;
        let first = self.term()?;
        let mut terms = vec![(false, first)];
        while let Some(Tok::Op(op @ ('+' | '-'))) = self.peek() {
            let minus = *op == '-';
            self.pos += 1;
            terms.push((minus, self.term()?));
        }
        self.depth -= 1;
        Ok(flat(terms, Node::Sum))
    }

    fn term(&mut self) -> Result<Ast, ExprError> {
        let first = self.unary()?;
        let mut factors = vec![(false, first)];
        while let Some(Tok::Op(op @ ('*' | '/'))) = self.peek() {
            let divides = *op == '/';
            self.pos += 1;
            factors.push((divides, self.unary()?));
        }
        Ok(flat(factors, Node::Product))
    }

    fn unary(&mut self) -> Result<Ast, ExprError> {
        match self.peek() {
            Some(Tok::Op('-')) => {
                let start = self.here().start;
                self.pos += 1;
                self.enter()?;
                let inner = self.unary()?;
                self.depth -= 1;
                Ok(Ast {
                    span: start..inner.span.end,
                    node: Node::Neg(Box::new(inner)),
                })
            }
            Some(Tok::Op('+')) => {
                self.pos += 1;
                self.enter()?;
                let inner = self.unary()?;
                self.depth -= 1;
                Ok(inner)
            }
            _ => self.power(),
        }
    }

    fn power(&mut self) -> Result<Ast, ExprError> {
        let base = self.atom()?;
        if let Some(Tok::Op('^')) = self.peek() {
            self.pos += 1;
            self.enter()?;
            let exp = self.unary()?;
            self.depth -= 1;
            let span = base.span.start..exp.span.end;
            return Ok(Ast {
                span,
                node: Node::Pow(Box::new(base), Box::new(exp)),
            });
        }
        Ok(base)
    }

    fn atom(&mut self) -> Result<Ast, ExprError> {
        let span = self.here();
        let Some((tok, _)) = self.toks.get(self.pos).cloned() else {
            return Err(
                ExprError::new(span, "the expression ends where a value was expected")
                    .with_hint("complete the expression after the last operator"),
            );
        };
        self.pos += 1;
        match tok {
            Tok::Num(q, None) => Ok(Ast {
                span,
                node: Node::Num(q),
            }),
            Tok::Num(q, Some(u)) => Ok(Ast {
                span,
                node: Node::Angle(q, u),
            }),
            Tok::Ident(name) => {
                if let Some(Tok::Open) = self.peek() {
                    if !FUNCTIONS.contains(&name.as_str()) {
                        return Err(ExprError::new(span, format!("unknown function `{name}`"))
                            .with_hint(format!("the functions are {}", FUNCTIONS.join(", "))));
                    }
                    self.pos += 1;
                    let arg = self.expr()?;
                    let close = self.here();
                    if self.peek() != Some(&Tok::Close) {
                        return Err(ExprError::new(
                            close,
                            format!("unbalanced parenthesis: `{name}(` is not closed"),
                        )
                        .with_hint("add the missing `)`"));
                    }
                    self.pos += 1;
                    return Ok(Ast {
                        span: span.start..close.end,
                        node: Node::Call(name, Box::new(arg)),
                    });
                }
                if FUNCTIONS.contains(&name.as_str()) {
                    return Err(ExprError::new(
                        span,
                        format!("`{name}` is a function and needs an argument"),
                    )
                    .with_hint(format!("write `{name}(…)`")));
                }
                let lower = name.to_ascii_lowercase();
                if ["nan", "inf", "infinity"].contains(&lower.as_str()) {
                    return Err(
                        ExprError::new(span, format!("`{name}` is not a finite number"))
                            .with_hint("values must be exact, finite numbers"),
                    );
                }
                if name == "pi" || name == "π" {
                    return Ok(Ast {
                        span,
                        node: Node::Pi,
                    });
                }
                Ok(Ast {
                    span,
                    node: Node::Sym(name),
                })
            }
            Tok::Open => {
                let inner = self.expr()?;
                let close = self.here();
                if self.peek() != Some(&Tok::Close) {
                    return Err(ExprError::new(
                        span,
                        "unbalanced parenthesis: this `(` is not closed",
                    )
                    .with_hint("add the missing `)`"));
                }
                self.pos += 1;
                Ok(Ast {
                    span: span.start..close.end,
                    node: inner.node,
                })
            }
            Tok::Close => Err(ExprError::new(
                span,
                "unbalanced parenthesis: `)` where a value was expected",
            )),
            Tok::Op(c) => Err(ExprError::new(
                span,
                format!("`{c}` where a value was expected"),
            )),
        }
    }
}

#[cfg(test)]
mod tests {
    use super::*;

    #[test]
    fn parses_the_input_syntax() {
        let ok = [
            "theta1",
            "θ1",
            "L_11",
            "q2 - 90deg",
            "-q1",
            "90°",
            "pi/2",
            "1.2rad",
            "2*L1^2",
            "sqrt(3)/2",
            "cos(theta1 + theta2) * L2",
            "a**2",
            "0.8",
            "1e-3",
            "−q1",
        ];
        for s in ok {
            assert!(parse(s).is_ok(), "{s}: {:?}", parse(s));
        }
    }

    #[test]
    fn decimals_are_exact() {
        let Node::Num(q) = parse("0.8").unwrap().node else {
            panic!()
        };
        assert_eq!(q, BigRational::new(4.into(), 5.into()));
        let Node::Num(q) = parse("2.5e2").unwrap().node else {
            panic!()
        };
        assert_eq!(q, BigRational::from_integer(250.into()));
    }

    #[test]
    fn errors_point_at_the_problem() {
        let cases: &[(&str, &str, Range<usize>)] = &[
            ("", "empty", 0..0),
            ("(a + b", "not closed", 0..1),
            ("a + b)", "has no `(`", 5..6),
            ("tan(x)", "unknown function `tan`", 0..3),
            ("a +", "ends where a value", 3..3),
            ("2L1", "not a number, a unit or a symbol", 0..3),
            ("nan", "not a finite number", 0..3),
            ("1e999", "out of range", 0..5),
            ("a $ b", "unexpected character", 2..3),
            ("1.2.3", "two decimal points", 0..5),
            ("sqrt", "needs an argument", 0..4),
        ];
        for (src, msg, span) in cases {
            let e = parse(src).unwrap_err();
            assert!(e.message.contains(msg), "{src}: {}", e.message);
            assert_eq!(&e.span, span, "{src}");
        }
    }

    #[test]
    fn nesting_is_limited() {
        let deep = format!("{}x{}", "(".repeat(200), ")".repeat(200));
        assert!(parse(&deep).unwrap_err().message.contains("nests deeper"));
        let minus = format!("{}x", "-".repeat(500));
        assert!(parse(&minus).is_err());
        let powers = format!("x{}", "^2".repeat(100));
        assert!(parse(&powers).unwrap_err().message.contains("nests deeper"));
    }

    #[test]
    fn flat_sums_and_products_are_one_node() {
        // 5,000 terms within the length limit: one node, not 5,000 levels.
        for (op, n) in [("+", 5000), ("-", 5000), ("*", 5000), ("/", 5000)] {
            let src = vec!["x"; n].join(op);
            assert!(src.len() < MAX_LEN);
            let ast = parse(&src).unwrap();
            let (Node::Sum(parts) | Node::Product(parts)) = &ast.node else {
                panic!("{op}: {:?}", ast.node)
            };
            assert_eq!(parts.len(), n, "{op}");
            assert_eq!(
                parts.iter().filter(|p| p.0).count(),
                if "-/".contains(op) { n - 1 } else { 0 }
            );
            assert_eq!(ast.span, 0..src.len());
        }
        let Node::Sum(parts) = parse("a - b*c/d + e").unwrap().node else {
            panic!()
        };
        let signs: Vec<bool> = parts.iter().map(|p| p.0).collect();
        assert_eq!(signs, [false, true, false]);
        assert!(matches!(&parts[1].1.node, Node::Product(f) if f.len() == 3 && f[2].0));
    }
}
