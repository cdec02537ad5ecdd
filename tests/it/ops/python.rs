//! The text: a Python expression, as SymPy's parser reads it (`+ - * / **`, calls, names,
//! integers; Python's precedence, `**` binding tighter than a unary minus on its left).

use num_bigint::BigInt;

#[derive(Debug)]
pub enum Ast {
    Int(BigInt),
    Name(String),
    Call(String, Vec<Ast>),
    Neg(Box<Ast>),
    Bin(char, Box<Ast>, Box<Ast>), // '+', '-', '*', '/', '^' (Python's `**`)
}

pub struct Parser<'a> {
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
    pub fn new(text: &'a str) -> Result<Self, String> {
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

    pub fn parse(mut self) -> Result<Ast, String> {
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
