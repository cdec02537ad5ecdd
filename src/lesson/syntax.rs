//! The language of a lesson's ```` ```kinematex ```` blocks: one statement a line (a `\` at a
//! line's end continues it), blank lines and `# comments` skipped. A statement is an expression
//! to derive and show, a claim `A = B [= C …]`, `let NAME = EXPR` or
//! `with SYMBOL = VALUE, …`. Expressions are matrix expressions over the constructors
//! ([`CONSTRUCTORS`]), literal matrices `[a, b; c, d]`, `+ - * /`, `^` (a power, or `^T` for the
//! transpose), `inv()`, `det()`, `I3`, `I4` and the scalar syntax of the problem files, whose
//! maximal scalar parts are read by the problem files' own parser
//! ([`crate::algebra::parse`]).
//!
//! Every node keeps its byte span in the Markdown file, so that an error points at the line
//! and column of the `.md` file itself.

use std::ops::Range;

use crate::algebra::lex::{self, LexError, Token};
use crate::algebra::parse as scalar;
use crate::problem::diag::{Diagnostic, Source, nearest};

/// The deepest nesting accepted (as in the scalar syntax).
pub(crate) const MAX_DEPTH: usize = crate::algebra::parse::MAX_DEPTH;
/// The longest statement accepted, in bytes (as for one scalar expression).
pub(crate) const MAX_STATEMENT: usize = crate::algebra::parse::MAX_LEN;
/// The most entries a literal matrix may have.
pub(crate) const MAX_ENTRIES: usize = 256;

/// The functions of the block language besides the scalar ones, with their arities.
pub(crate) const CONSTRUCTORS: &[(&str, &str)] = &[
    ("Rx", "Rx(angle)"),
    ("Ry", "Ry(angle)"),
    ("Rz", "Rz(angle)"),
    ("Trans", "Trans(x, y, z)"),
    ("Tx", "Tx(a)"),
    ("Ty", "Ty(a)"),
    ("Tz", "Tz(a)"),
    ("H", "H(R) or H(R, [x; y; z])"),
    ("dh", "dh(a, alpha, d, theta)"),
    ("mdh", "mdh(a, alpha, d, theta)"),
    ("Rot2", "Rot2(angle)"),
    ("Trans2", "Trans2(tx, ty)"),
    ("Scale2", "Scale2(sx, sy)"),
    ("ShearX2", "ShearX2(k)"),
    ("ShearY2", "ShearY2(k)"),
    (
        "Reflect2",
        "Reflect2(x), Reflect2(y), Reflect2(origin), Reflect2(y = x) or Reflect2(y = -x)",
    ),
    ("inv", "inv(A)"),
    ("det", "det(A)"),
    ("sin", "sin(angle)"),
    ("cos", "cos(angle)"),
    ("sqrt", "sqrt(number)"),
];

/// Names with a fixed meaning: the identities.
pub(crate) const IDENTITIES: &[&str] = &["I2", "I3", "I4"];

/// What a name of the language is (a function, an identity, the constant π), if it is one:
/// such a name is neither a `let` name nor a symbol a `with` gives a value.
fn builtin(name: &str) -> Option<&'static str> {
    if name == "pi" || name == "π" {
        Some("the constant π")
    } else if IDENTITIES.contains(&name) {
        Some("an identity matrix of the language")
    } else if CONSTRUCTORS.iter().any(|(c, _)| *c == name) {
        Some("a function of the language")
    } else {
        None
    }
}

/// A node of an expression, with its span in the Markdown file.
#[derive(Clone, Debug, PartialEq)]
pub(crate) struct Ast {
    pub(crate) span: Range<usize>,
    pub(crate) node: Node,
}

#[derive(Clone, Debug, PartialEq)]
pub(crate) enum Node {
    /// A number, perhaps with a unit (`0.8`, `30deg`): its text is the span's.
    Num,
    /// A name: a `let` name, an identity, or a symbol.
    Name(String),
    Call {
        name: String,
        name_span: Range<usize>,
        args: Vec<Arg>,
    },
    /// Rows of entries.
    Matrix(Vec<Vec<Ast>>),
    Neg(Box<Ast>),
    /// Terms, each with whether it is subtracted.
    Sum(Vec<(bool, Ast)>),
    /// Factors, each with whether it divides.
    Product(Vec<(bool, Ast)>),
    Pow(Box<Ast>, Box<Ast>),
    Transpose(Box<Ast>),
    /// `( … )`: kept, so that the scalar text of a part can be read as written.
    Group(Box<Ast>),
}

/// An argument of a call, perhaps named (`a = L1`).
#[derive(Clone, Debug, PartialEq)]
pub(crate) struct Arg {
    pub(crate) name: Option<(String, Range<usize>)>,
    pub(crate) value: Ast,
}

/// One statement of a block.
#[derive(Clone, Debug, PartialEq)]
pub(crate) enum Statement {
    /// Derive and show.
    Show(Ast),
    /// Every side proven equal to the first.
    Claim(Vec<Ast>),
    Let {
        name: String,
        name_span: Range<usize>,
        expr: Ast,
    },
    With(Vec<(String, Range<usize>, Ast)>),
}

/// A statement with its span in the file.
#[derive(Clone, Debug, PartialEq)]
pub(crate) struct Located {
    pub(crate) span: Range<usize>,
    pub(crate) statement: Statement,
}

/// The statements of a block, for tests: `text` is the file, `content` the block's content.
#[cfg(test)]
pub(crate) fn statements(
    src: &Source,
    text: &str,
    content: Range<usize>,
) -> Result<Vec<Located>, Diagnostic> {
    let mut masked = text.as_bytes().to_vec();
    let ranges = lines(&mut masked, content);
    let masked = String::from_utf8(masked).unwrap_or_default();
    ranges
        .into_iter()
        .map(|range| statement(src, &masked, range))
        .collect()
}

/// The statements' ranges in a block's content: one a line, a line ending in `\` continued on
/// the next, blank lines skipped. Comments and the `\` of a continued line are blanked in
/// `text` (so that offsets stay the file's).
pub(crate) fn lines(text: &mut [u8], content: Range<usize>) -> Vec<Range<usize>> {
    let mut out = Vec::new();
    let mut start: Option<usize> = None;
    let mut at = content.start;
    while at < content.end {
        let end = text[at..content.end]
            .iter()
            .position(|b| *b == b'\n')
            .map_or(content.end, |i| at + i);
        if let Some(h) = text[at..end].iter().position(|b| *b == b'#') {
            for b in &mut text[at + h..end] {
                // Whole characters only: every byte of a multi-byte character becomes a space.
                *b = b' ';
            }
        }
        let line = &text[at..end];
        let trimmed_len = line
            .iter()
            .rposition(|b| !b.is_ascii_whitespace())
            .map_or(0, |i| i + 1);
        let continued = trimmed_len > 0 && line[trimmed_len - 1] == b'\\';
        if continued {
            text[at + trimmed_len - 1] = b' ';
        }
        let first = *start.get_or_insert(at);
        if !continued {
            start = None;
            if text[first..end].iter().any(|b| !b.is_ascii_whitespace()) {
                out.push(first..end);
            }
        }
        at = end + 1;
    }
    if let Some(first) = start
        && text[first..content.end]
            .iter()
            .any(|b| !b.is_ascii_whitespace())
    {
        out.push(first..content.end);
    }
    out
}

/// Parses one statement of `text` (the file with everything but the statements blanked).
pub(crate) fn statement(
    src: &Source,
    text: &str,
    range: Range<usize>,
) -> Result<Located, Diagnostic> {
    let s = &text[range.clone()];
    let lead = s.len() - s.trim_start().len();
    let span = range.start + lead..range.start + s.trim_end().len();
    if span.len() > MAX_STATEMENT {
        return Err(src
            .error(
                span.start..span.start + 1,
                format!(
                    "the statement is {} bytes long; at most {MAX_STATEMENT} are accepted",
                    span.len()
                ),
            )
            .hint("split it with `let` names"));
    }
    let toks = statement_tokens(src, text, span.clone())?;
    let mut p = Parser {
        src,
        toks,
        pos: 0,
        depth: 0,
        end: span.end,
    };
    let statement = p.statement()?;
    Ok(Located { span, statement })
}

/// The tokens of a statement, at their spans in the file; a refusal in the lesson's words.
fn statement_tokens(
    src: &Source,
    text: &str,
    span: Range<usize>,
) -> Result<Vec<(Token, Range<usize>)>, Diagnostic> {
    let shift = |r: Range<usize>| r.start + span.start..r.end + span.start;
    match lex::tokens(&text[span.clone()], &lex::LESSON) {
        Ok(toks) => Ok(toks.into_iter().map(|(t, r)| (t, shift(r))).collect()),
        Err(LexError::Unexpected { at, c }) => Err(src
            .error(shift(at), format!("unexpected character `{c}`"))
            .expected("a number, a name, `+ - * / ^`, parentheses, `[ ; ]`, `,` or `=`")
            .hint("one statement a line; `#` starts a comment")),
        // A misspelt name, and (should the lesson's syntax read numbers) a number's refusal,
        // in the scalar syntax's words.
        Err(e) => {
            let e = scalar::lex_error(text, e.shifted(span.start));
            let d = src.error(e.span, e.message);
            Err(match e.hint {
                Some(h) => d.hint(h),
                None => d,
            })
        }
    }
}

struct Parser<'a> {
    src: &'a Source<'a>,
    toks: Vec<(Token, Range<usize>)>,
    pos: usize,
    depth: usize,
    end: usize,
}

impl Parser<'_> {
    fn peek(&self) -> Option<&Token> {
        self.toks.get(self.pos).map(|t| &t.0)
    }

    fn peek_at(&self, k: usize) -> Option<&Token> {
        self.toks.get(self.pos + k).map(|t| &t.0)
    }

    fn here(&self) -> Range<usize> {
        self.toks
            .get(self.pos)
            .map_or(self.end..self.end, |t| t.1.clone())
    }

    fn is_op(&self, c: char) -> bool {
        self.peek() == Some(&Token::Op(c))
    }

    fn error(&self, span: Range<usize>, message: impl Into<String>) -> Diagnostic {
        self.src.error(span, message)
    }

    fn expect(&mut self, c: char, what: &str) -> Result<Range<usize>, Diagnostic> {
        if self.is_op(c) {
            let span = self.here();
            self.pos += 1;
            return Ok(span);
        }
        let found = self.found();
        Err(self
            .error(self.here(), format!("expected `{c}` {what}, found {found}"))
            .expected(format!("`{c}`")))
    }

    fn found(&self) -> String {
        match self.toks.get(self.pos) {
            None => "the end of the statement".to_string(),
            Some((_, span)) => format!("`{}`", &self.src.text[span.clone()]),
        }
    }

    fn enter(&mut self) -> Result<(), Diagnostic> {
        self.depth += 1;
        if self.depth > MAX_DEPTH {
            return Err(self
                .error(
                    self.here(),
                    format!("the expression nests more than {MAX_DEPTH} levels deep"),
                )
                .hint("split it with `let` names"));
        }
        Ok(())
    }

    fn statement(&mut self) -> Result<Statement, Diagnostic> {
        let keyword = match self.peek() {
            Some(Token::Name(k)) if (k == "let" || k == "with") => Some(k.clone()),
            _ => None,
        };
        let statement = match keyword.as_deref() {
            Some("let") if matches!(self.peek_at(1), Some(Token::Name(_))) => {
                self.pos += 1;
                let name_span = self.here();
                let Some(Token::Name(name)) = self.peek().cloned() else {
                    unreachable!("checked above")
                };
                self.pos += 1;
                // A name of the language keeps its meaning: a `let Rz` would stand for the
                // matrix where `Rz` is written alone and for the rotation where it is called.
                if let Some(what) = builtin(&name).or(["let", "with"]
                    .contains(&name.as_str())
                    .then_some("a keyword of the language"))
                {
                    return Err(self
                        .error(name_span, format!("`{name}` is {what}"))
                        .expected("a name of your own, such as M or T01")
                        .hint("choose another name"));
                }
                self.expect('=', "after the name of a `let`")?;
                let expr = self.expr()?;
                Statement::Let {
                    name,
                    name_span,
                    expr,
                }
            }
            Some("with")
                if matches!(self.peek_at(1), Some(Token::Name(_)))
                    && self.peek_at(2) == Some(&Token::Op('=')) =>
            {
                self.pos += 1;
                let mut subs = Vec::new();
                loop {
                    let span = self.here();
                    let Some(Token::Name(name)) = self.peek().cloned() else {
                        let found = self.found();
                        return Err(self
                            .error(span, format!("expected a symbol, found {found}"))
                            .expected("with SYMBOL = VALUE, SYMBOL = VALUE …")
                            .hint("e.g. with L1 = 2, theta1 = 45deg"));
                    };
                    if let Some(what) = builtin(&name) {
                        return Err(self
                            .error(span, format!("`{name}` is {what}, not a symbol"))
                            .expected("with SYMBOL = VALUE, for the symbols of the statements")
                            .hint("`with` gives values to symbols such as L1 or theta1"));
                    }
                    self.pos += 1;
                    self.expect('=', "after the symbol")?;
                    let value = self.expr()?;
                    if subs.iter().any(|(n, _, _)| *n == name) {
                        return Err(self
                            .error(span, format!("`{name}` is given twice"))
                            .hint("give each symbol one value"));
                    }
                    subs.push((name, span, value));
                    if self.is_op(',') {
                        self.pos += 1;
                    } else {
                        break;
                    }
                }
                Statement::With(subs)
            }
            Some(k) => {
                let usage = if k == "let" {
                    "let NAME = EXPR, as let M = Trans2(2, 3) * Rot2(30deg)"
                } else {
                    "with SYMBOL = VALUE, …, as with L1 = 2, theta1 = 45deg"
                };
                return Err(self
                    .error(self.here(), format!("a `{k}` statement is written {usage}"))
                    .expected(usage));
            }
            None => {
                let first = self.expr()?;
                let mut sides = vec![first];
                while self.is_op('=') {
                    self.pos += 1;
                    sides.push(self.expr()?);
                }
                if sides.len() == 1 {
                    Statement::Show(sides.pop().expect("one side"))
                } else {
                    Statement::Claim(sides)
                }
            }
        };
        if self.pos < self.toks.len() {
            let span = self.here();
            let found = self.found();
            let mut d = self.error(
                span,
                format!("expected an operator or the end of the statement, found {found}"),
            );
            d = match self.peek() {
                Some(Token::Op(')')) => d.hint("this `)` has no `(`"),
                Some(Token::Op(']')) => d.hint("this `]` has no `[`"),
                Some(Token::Op(',' | ';')) => {
                    d.hint("`,` and `;` separate arguments and the entries of a matrix `[a, b; c, d]`")
                }
                _ => d.hint("write products with `*` (juxtaposition is not a product): `Rz(a) * Rz(b)`; one statement a line"),
            };
            return Err(d);
        }
        Ok(statement)
    }

    fn expr(&mut self) -> Result<Ast, Diagnostic> {
        self.enter()?;
        let start = self.here().start;
        let mut terms = vec![(false, self.term()?)];
        while self.is_op('+') || self.is_op('-') {
            let minus = self.is_op('-');
            self.pos += 1;
            terms.push((minus, self.term()?));
        }
        self.depth -= 1;
        Ok(if terms.len() == 1 && !terms[0].0 {
            terms.pop().expect("one term").1
        } else {
            let end = terms.last().expect("terms").1.span.end;
            Ast {
                span: start..end,
                node: Node::Sum(terms),
            }
        })
    }

    fn term(&mut self) -> Result<Ast, Diagnostic> {
        let start = self.here().start;
        let mut factors = vec![(false, self.unary()?)];
        while self.is_op('*') || self.is_op('/') {
            let divides = self.is_op('/');
            self.pos += 1;
            factors.push((divides, self.unary()?));
        }
        Ok(if factors.len() == 1 {
            factors.pop().expect("one factor").1
        } else {
            let end = factors.last().expect("factors").1.span.end;
            Ast {
                span: start..end,
                node: Node::Product(factors),
            }
        })
    }

    fn unary(&mut self) -> Result<Ast, Diagnostic> {
        if self.is_op('-') {
            let start = self.here().start;
            self.pos += 1;
            self.enter()?;
            let inner = self.unary()?;
            self.depth -= 1;
            return Ok(Ast {
                span: start..inner.span.end,
                node: Node::Neg(Box::new(inner)),
            });
        }
        if self.is_op('+') {
            self.pos += 1;
            return self.unary();
        }
        self.power()
    }

    fn power(&mut self) -> Result<Ast, Diagnostic> {
        let base = self.atom()?;
        if !self.is_op('^') {
            return Ok(base);
        }
        self.pos += 1;
        if let Some(Token::Name(t)) = self.peek()
            && t == "T"
        {
            let end = self.here().end;
            self.pos += 1;
            let out = Ast {
                span: base.span.start..end,
                node: Node::Transpose(Box::new(base)),
            };
            if self.is_op('^') {
                return Err(self
                    .error(self.here(), "a power of a transpose needs parentheses")
                    .hint("write (A^T)^2"));
            }
            return Ok(out);
        }
        self.enter()?;
        let exp = self.unary()?;
        self.depth -= 1;
        Ok(Ast {
            span: base.span.start..exp.span.end,
            node: Node::Pow(Box::new(base), Box::new(exp)),
        })
    }

    fn atom(&mut self) -> Result<Ast, Diagnostic> {
        let span = self.here();
        match self.peek().cloned() {
            Some(Token::Num(..)) => {
                self.pos += 1;
                Ok(Ast {
                    span,
                    node: Node::Num,
                })
            }
            Some(Token::Name(name)) => {
                self.pos += 1;
                if !self.is_op('(') {
                    return Ok(Ast {
                        span,
                        node: Node::Name(name),
                    });
                }
                self.pos += 1;
                self.enter()?;
                let mut args = Vec::new();
                if !self.is_op(')') {
                    loop {
                        let named = match (self.peek(), self.peek_at(1)) {
                            (Some(Token::Name(n)), Some(Token::Op('='))) => {
                                let n = n.clone();
                                let s = self.here();
                                self.pos += 2;
                                Some((n, s))
                            }
                            _ => None,
                        };
                        let value = self.expr()?;
                        args.push(Arg { name: named, value });
                        if self.is_op(',') {
                            self.pos += 1;
                        } else {
                            break;
                        }
                    }
                }
                let close = self.expect(')', "to close the arguments")?;
                self.depth -= 1;
                if !CONSTRUCTORS.iter().any(|(c, _)| *c == name) {
                    let names: Vec<&str> = CONSTRUCTORS.iter().map(|(c, _)| *c).collect();
                    let lower: Vec<String> = names.iter().map(|n| n.to_lowercase()).collect();
                    let near = nearest(&name, &names).or_else(|| {
                        lower
                            .iter()
                            .position(|l| *l == name.to_lowercase())
                            .map(|i| names[i])
                    });
                    let mut d = self
                        .error(span.clone(), format!("unknown function `{name}`"))
                        .expected("Rx, Ry, Rz, Trans, Tx, Ty, Tz, H, dh, mdh, Rot2, Trans2, Scale2, ShearX2, ShearY2, Reflect2, inv, det, sin, cos or sqrt");
                    d = match near {
                        Some(n) => d.hint(format!("did you mean `{n}`?")),
                        None => d.hint("write products with `*`: `a * (b + c)`"),
                    };
                    return Err(d);
                }
                Ok(Ast {
                    span: span.start..close.end,
                    node: Node::Call {
                        name,
                        name_span: span,
                        args,
                    },
                })
            }
            Some(Token::Op('(')) => {
                self.pos += 1;
                self.enter()?;
                let inner = self.expr()?;
                let close = self.expect(')', "to close the parenthesis")?;
                self.depth -= 1;
                Ok(Ast {
                    span: span.start..close.end,
                    node: Node::Group(Box::new(inner)),
                })
            }
            Some(Token::Op('[')) => {
                self.pos += 1;
                self.enter()?;
                let mut rows: Vec<Vec<Ast>> = vec![Vec::new()];
                let mut count = 0;
                loop {
                    let e = self.expr()?;
                    count += 1;
                    if count > MAX_ENTRIES {
                        return Err(self
                            .error(
                                e.span,
                                format!("a matrix has at most {MAX_ENTRIES} entries"),
                            )
                            .hint("split it into smaller matrices"));
                    }
                    rows.last_mut().expect("a row").push(e);
                    if self.is_op(',') {
                        self.pos += 1;
                    } else if self.is_op(';') {
                        self.pos += 1;
                        rows.push(Vec::new());
                    } else {
                        break;
                    }
                }
                let close = self.expect(']', "to close the matrix")?;
                self.depth -= 1;
                let width = rows[0].len();
                if let Some(bad) = rows.iter().find(|r| r.len() != width) {
                    let at = bad.first().map_or(close.clone(), |e| e.span.clone());
                    return Err(self
                        .error(
                            at,
                            format!(
                                "this row has {} entries, but the first row has {width}",
                                bad.len()
                            ),
                        )
                        .expected("rows of the same length, separated by `;`: [a, b; c, d]"));
                }
                Ok(Ast {
                    span: span.start..close.end,
                    node: Node::Matrix(rows),
                })
            }
            _ => {
                let found = self.found();
                Err(self
                    .error(span, format!("expected a value, found {found}"))
                    .expected("a number, a symbol, a call such as Rz(theta), a matrix [a, b; c, d] or `(`"))
            }
        }
    }
}

#[cfg(test)]
mod tests {
    use super::*;

    fn parse(text: &str) -> Result<Vec<Located>, Diagnostic> {
        let src = Source { file: "l.md", text };
        statements(&src, text, 0..text.len())
    }

    fn shape(a: &Ast) -> String {
        match &a.node {
            Node::Num => "#".into(),
            Node::Name(n) => n.clone(),
            Node::Call { name, args, .. } => {
                let args: Vec<String> = args
                    .iter()
                    .map(|a| match &a.name {
                        Some((n, _)) => format!("{n}={}", shape(&a.value)),
                        None => shape(&a.value),
                    })
                    .collect();
                format!("{name}({})", args.join(","))
            }
            Node::Matrix(rows) => {
                let rows: Vec<String> = rows
                    .iter()
                    .map(|r| r.iter().map(shape).collect::<Vec<_>>().join(","))
                    .collect();
                format!("[{}]", rows.join(";"))
            }
            Node::Neg(a) => format!("-{}", shape(a)),
            Node::Sum(ts) => {
                let ts: Vec<String> = ts
                    .iter()
                    .map(|(m, t)| format!("{}{}", if *m { "-" } else { "+" }, shape(t)))
                    .collect();
                format!("sum({})", ts.join(""))
            }
            Node::Product(fs) => {
                let fs: Vec<String> = fs
                    .iter()
                    .map(|(d, f)| format!("{}{}", if *d { "/" } else { "*" }, shape(f)))
                    .collect();
                format!("prod({})", fs.join(""))
            }
            Node::Pow(b, e) => format!("pow({},{})", shape(b), shape(e)),
            Node::Transpose(a) => format!("T({})", shape(a)),
            Node::Group(a) => format!("({})", shape(a)),
        }
    }

    fn one(text: &str) -> String {
        let st = parse(text).unwrap_or_else(|d| panic!("{text}: {d}"));
        assert_eq!(st.len(), 1, "{text}");
        match &st[0].statement {
            Statement::Show(a) => shape(a),
            Statement::Claim(sides) => sides.iter().map(shape).collect::<Vec<_>>().join(" = "),
            Statement::Let { name, expr, .. } => format!("let {name} = {}", shape(expr)),
            Statement::With(subs) => {
                let s: Vec<String> = subs
                    .iter()
                    .map(|(n, _, v)| format!("{n}={}", shape(v)))
                    .collect();
                format!("with {}", s.join(","))
            }
        }
    }

    #[test]
    fn statements_and_constructors_parse() {
        // (statement, its shape)
        let cases: &[(&str, &str)] = &[
            (
                "Rz(a) * Rz(b) = Rz(a + b)",
                "prod(*Rz(a)*Rz(b)) = Rz(sum(+a+b))",
            ),
            ("Rx(t)", "Rx(t)"),
            ("Ry(30deg)", "Ry(#)"),
            ("Trans(x, y, z)", "Trans(x,y,z)"),
            ("Tx(a)*Ty(b)*Tz(c)", "prod(*Tx(a)*Ty(b)*Tz(c))"),
            ("H(Rz(t), [x; y; z])", "H(Rz(t),[x;y;z])"),
            (
                "dh(a = L1, alpha = 0, d = 0, theta = theta1)",
                "dh(a=L1,alpha=#,d=#,theta=theta1)",
            ),
            ("mdh(0, 90deg, d2, theta2)", "mdh(#,#,d2,theta2)"),
            ("Rot2(t) * Trans2(2, 3)", "prod(*Rot2(t)*Trans2(#,#))"),
            ("Scale2(2, 3)", "Scale2(#,#)"),
            ("ShearX2(k) * ShearY2(k)", "prod(*ShearX2(k)*ShearY2(k))"),
            ("Reflect2(y = -x)", "Reflect2(y=-x)"),
            ("Reflect2(origin)", "Reflect2(origin)"),
            ("[a, b; c, d]", "[a,b;c,d]"),
            ("A^T * inv(A) - I3", "sum(+prod(*T(A)*inv(A))-I3)"),
            (
                "det([a, b; c, d]) = a*d - b*c",
                "det([a,b;c,d]) = sum(+prod(*a*d)-prod(*b*c))",
            ),
            (
                "cos(a)^2 + sin(a)^2 = 1",
                "sum(+pow(cos(a),#)+pow(sin(a),#)) = #",
            ),
            ("3*0.8 + 2*0.6 = 3.6", "sum(+prod(*#*#)+prod(*#*#)) = #"),
            ("-x^2", "-pow(x,#)"),
            ("x/2", "prod(*x/#)"),
            ("(a + b) * c", "prod(*(sum(+a+b))*c)"),
            (
                "let M = Trans2(2, 3) * Rot2(30deg)",
                "let M = prod(*Trans2(#,#)*Rot2(#))",
            ),
            ("with L1 = 2, theta1 = 45deg", "with L1=#,theta1=#"),
            ("Rz(a) * \\\n  Rz(b)", "prod(*Rz(a)*Rz(b))"),
            ("Rz(a)  # a comment", "Rz(a)"),
            ("x ** 2", "pow(x,#)"),
            ("a = b = c", "a = b = c"),
        ];
        for (text, want) in cases {
            assert_eq!(one(text), *want, "{text}");
        }
        // Blank lines and comments are skipped.
        let st = parse("# title\n\nRz(a)\n\n  # more\nRx(b)\n").unwrap();
        assert_eq!(st.len(), 2);
    }

    #[test]
    fn errors_are_located_at_the_token() {
        // (text, line:column shown, a word of the message, a word of the hint)
        let cases: &[(&str, &str, &str, &str)] = &[
            (
                "Rzz(a)",
                "l.md:1:1",
                "unknown function `Rzz`",
                "did you mean `Rz`",
            ),
            ("rz(a)", "l.md:1:1", "unknown function", "did you mean `Rz`"),
            (
                "Rz(a) Rz(b)",
                "l.md:1:7",
                "expected an operator",
                "write products with `*`",
            ),
            ("Rz(a", "l.md:1:5", "expected `)`", ""),
            ("[a, b; c]", "l.md:1:8", "this row has 1 entries", ""),
            ("x $ y", "l.md:1:3", "unexpected character", ""),
            ("\nRz(a) * * Rz(b)", "l.md:2:9", "expected a value", ""),
            (
                "let I3 = 2",
                "l.md:1:5",
                "an identity matrix",
                "another name",
            ),
            // A built-in name is not shadowed: `Rz` alone and `Rz(b)` would mean two things.
            (
                "let Rz = Rx(a)",
                "l.md:1:5",
                "`Rz` is a function",
                "another name",
            ),
            (
                "let H = I4",
                "l.md:1:5",
                "`H` is a function",
                "another name",
            ),
            ("let pi = 3", "l.md:1:5", "the constant π", "another name"),
            ("let with = 3", "l.md:1:5", "a keyword", "another name"),
            // `with` gives values to symbols only: pi and the functions are not symbols.
            (
                "with pi = 3",
                "l.md:1:6",
                "`pi` is the constant π",
                "values to symbols",
            ),
            (
                "with a = 1, π = 3",
                "l.md:1:13",
                "the constant π, not a symbol",
                "",
            ),
            ("with cos = 1", "l.md:1:6", "a function of the language", ""),
            ("Rz(a))", "l.md:1:6", "expected an operator", "has no `(`"),
            ("with a", "l.md:1:1", "a `with` statement is written", ""),
            ("let = 2", "l.md:1:1", "a `let` statement is written", ""),
            (
                "let M",
                "l.md:1:6",
                "expected `=` after the name of a `let`",
                "",
            ),
        ];
        for (text, at, msg, hint) in cases {
            let d = parse(text).expect_err(text).to_string();
            assert!(d.contains(at), "{text}: {d}");
            assert!(d.contains(msg), "{text}: {d}");
            assert!(d.contains(hint), "{text}: {d}");
        }
    }

    #[test]
    fn deep_nesting_is_refused() {
        let text = format!("{}x{}", "(".repeat(200), ")".repeat(200));
        let d = parse(&text).expect_err("too deep");
        assert!(d.message.contains("nests more than"), "{d}");
    }
}
