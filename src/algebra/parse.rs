//! The input syntax of expressions and angles, parsed into a tree that remembers where each
//! part stands, so that every error can point at the column it is about.
//!
//! Numbers (`2`, `0.8`, `1e-3`), angles with a unit (`90deg`, `90°`, `1.2rad`), `pi`, symbols
//! (`L11`, `L_11`, `theta1`, `θ1`), `+ - * / ^` (also `**`), parentheses and the functions
//! `sin`, `cos`, `sqrt`. Limits: `MAX_DEPTH` levels of nesting, `MAX_LEN` characters,
//! `MAX_DIGITS` digits in a number, exponents of numbers within ±`MAX_EXP10`. Sums and
//! products are n-ary nodes built in a loop, so a flat `x + x + … + x` is one level deep and no
//! walk over the tree (lowering, dropping it) recurses per term.
//!
//! The tokens are the one lexer's ([`crate::algebra::lex`], in its [`lex::SCALAR`] syntax); its
//! refusals are worded here ([`lex_error`]), for the lessons and the answers too.

use std::ops::Range;

use num_rational::BigRational;

use crate::algebra::lex::{self, LexError, Token};
pub(crate) use crate::algebra::lex::{MAX_DIGITS, MAX_EXP10, Unit, read_back, reading_back};
use crate::algebra::symbol::Symbol;

/// The deepest nesting of parentheses, functions and operators accepted.
pub(crate) const MAX_DEPTH: usize = 64;
/// The longest expression accepted, in bytes.
pub(crate) const MAX_LEN: usize = 10_000;
/// The nesting limit while reading back text that kinematex printed itself (see [`read_back`]).
pub(crate) const READ_BACK_DEPTH: usize = 512;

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

    /// The expression with each symbol of `by` written as its multiple of a new symbol
    /// (`theta2` as `2*h`), so that its half angles (`theta2/2`) are whole multiples of `h`.
    pub(crate) fn with_symbols_scaled(&self, by: &[(Symbol, i64, Symbol)]) -> Ast {
        let mut out = self.clone();
        out.scale_symbols(by);
        out
    }

    fn scale_symbols(&mut self, by: &[(Symbol, i64, Symbol)]) {
        if let Node::Sym(name) = &self.node {
            if let Some((_, k, h)) = by.iter().find(|(s, ..)| s.name() == name) {
                let at = |node| Ast {
                    span: self.span.clone(),
                    node,
                };
                self.node = Node::Product(vec![
                    (false, at(Node::Num(BigRational::from_integer((*k).into())))),
                    (false, at(Node::Sym(h.name().to_string()))),
                ]);
            }
            return;
        }
        self.for_each_child_mut(|c| c.scale_symbols(by));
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
    let toks = lex::tokens(src, &lex::SCALAR).map_err(|e| lex_error(src, e))?;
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
            Token::Op(')') => "unbalanced parenthesis: this `)` has no `(`".to_string(),
            _ => "expected an operator (`+ - * / ^`) or the end of the expression".to_string(),
        };
        let mut e = ExprError::new(span.clone(), msg);
        if matches!(t, Token::Name(_) | Token::Num(..) | Token::Op('(')) {
            e = e.with_hint("write products with `*`, e.g. `2*L1`");
        }
        return Err(e);
    }
    Ok(ast)
}

/// The scalar syntax's wording of a lexer's refusal.
pub(crate) fn lex_error(src: &str, e: LexError) -> ExprError {
    match e {
        LexError::Unexpected { at, c } => ExprError::new(at, format!("unexpected character `{c}`"))
            .with_hint(
                "expressions use numbers, symbols, `+ - * / ^`, parentheses, sin, cos and sqrt",
            ),
        LexError::TwoPoints { at, mantissa } => ExprError::new(
            at,
            format!(
                "`{}` is not a number: it has two decimal points",
                &src[mantissa]
            ),
        ),
        LexError::Digits { at, digits } => ExprError::new(
            at,
            format!("the number has {digits} digits; at most {MAX_DIGITS} are accepted"),
        ),
        LexError::NoDigits { at } => {
            let text = src[at.clone()].to_string();
            ExprError::new(at, format!("`{text}` is not a number"))
        }
        LexError::Exponent { at } => {
            let text = src[at.clone()].to_string();
            ExprError::new(
                at,
                format!("the number `{text}` is out of range: exponents go up to ±{MAX_EXP10}"),
            )
        }
        LexError::Letters { at, number } => {
            let (text, num, letters) = (
                &src[at.clone()],
                &src[number.clone()],
                &src[number.end..at.end],
            );
            ExprError::new(
                at.clone(),
                format!("`{text}` is not a number, a unit or a symbol"),
            )
            .with_hint(format!(
                "write products with `*` (`{num}*{letters}`); the units are `deg`, `°` and `rad`"
            ))
        }
        LexError::SpacedUnit { at, number, unit } => {
            let num = &src[number];
            ExprError::new(
                at,
                format!("a space between the number {num} and its unit `{unit}`"),
            )
            .with_hint(format!("write `{num}{unit}`, with no space"))
        }
        LexError::Spelling { at, message, hint } => ExprError::new(at, message).with_hint(hint),
    }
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
    toks: Vec<(Token, Range<usize>)>,
    pos: usize,
    depth: usize,
    end: usize,
}

impl Parser {
    fn peek(&self) -> Option<&Token> {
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
        while let Some(Token::Op(op @ ('+' | '-'))) = self.peek() {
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
        while let Some(Token::Op(op @ ('*' | '/'))) = self.peek() {
            let divides = *op == '/';
            self.pos += 1;
            factors.push((divides, self.unary()?));
        }
        Ok(flat(factors, Node::Product))
    }

    fn unary(&mut self) -> Result<Ast, ExprError> {
        match self.peek() {
            Some(Token::Op('-')) => {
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
            Some(Token::Op('+')) => {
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
        if let Some(Token::Op('^')) = self.peek() {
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
            Token::Num(Some(q), None) => Ok(Ast {
                span,
                node: Node::Num(q),
            }),
            Token::Num(Some(q), Some(u)) => Ok(Ast {
                span,
                node: Node::Angle(q, u),
            }),
            // The scalar syntax reads every number's value; a number without one is not a
            // number of it.
            Token::Num(None, _) => Err(ExprError::new(span, "expected a number")),
            Token::Name(name) => {
                if let Some(Token::Op('(')) = self.peek() {
                    if !FUNCTIONS.contains(&name.as_str()) {
                        return Err(ExprError::new(span, format!("unknown function `{name}`"))
                            .with_hint(format!("the functions are {}", FUNCTIONS.join(", "))));
                    }
                    self.pos += 1;
                    let arg = self.expr()?;
                    let close = self.here();
                    if self.peek() != Some(&Token::Op(')')) {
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
            Token::Op('(') => {
                let inner = self.expr()?;
                let close = self.here();
                if self.peek() != Some(&Token::Op(')')) {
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
            Token::Op(')') => Err(ExprError::new(
                span,
                "unbalanced parenthesis: `)` where a value was expected",
            )),
            Token::Op(c) => Err(ExprError::new(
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
