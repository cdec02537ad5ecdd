//! Reading printed LaTeX back: the LaTeX that [`crate::print::latex`] writes is translated,
//! token by token, into the input syntax and parsed by the project's own parser, the way a
//! reader reads the page: `+` and `−` between terms, juxtaposition as a product, `\frac`,
//! `\sqrt`, powers, and each abbreviation (`C_{12}`) replaced by the definition its legend gives.
//!
//! The translation decides nothing about grouping: a missing parenthesis in the LaTeX is a
//! missing parenthesis in the input text, so the parsed value is what the page says, not what
//! the printer meant.

use crate::print::legend::Legend;

/// Why a LaTeX text could not be read.
pub(crate) type ReadError = String;

#[derive(Clone, Debug, PartialEq)]
enum Tok {
    /// A command such as `\frac`, `\theta`, `\left`.
    Cmd(String),
    /// A letter.
    Letter(char),
    /// A run of digits and decimal points.
    Number(String),
    /// One of `+ - ( ) ^ _ { } ,` and the like.
    Punct(char),
    /// White space (a boundary between factors).
    Space,
}

fn lex(src: &str) -> Result<Vec<Tok>, ReadError> {
    let chars: Vec<char> = src.chars().collect();
    let mut out = Vec::new();
    let mut i = 0;
    while i < chars.len() {
        let c = chars[i];
        if c.is_whitespace() {
            while i < chars.len() && chars[i].is_whitespace() {
                i += 1;
            }
            out.push(Tok::Space);
        } else if c == '\\' {
            let mut j = i + 1;
            if j < chars.len() && chars[j].is_ascii_alphabetic() {
                while j < chars.len() && chars[j].is_ascii_alphabetic() {
                    j += 1;
                }
            } else {
                j += 1; // a control symbol: `\,`, `\;`, `\ `, `\{`
            }
            out.push(Tok::Cmd(chars[i + 1..j.min(chars.len())].iter().collect()));
            i = j;
        } else if c.is_ascii_digit() || c == '.' {
            let mut j = i;
            while j < chars.len() && (chars[j].is_ascii_digit() || chars[j] == '.') {
                j += 1;
            }
            out.push(Tok::Number(chars[i..j].iter().collect()));
            i = j;
        } else if c.is_alphabetic() {
            out.push(Tok::Letter(c));
            i += 1;
        } else if "+-()^_{},=".contains(c) {
            out.push(Tok::Punct(c));
            i += 1;
        } else {
            return Err(format!("unexpected character `{c}`"));
        }
    }
    Ok(out)
}

/// Translates printed LaTeX into the input syntax, with the legend's definitions for the
/// abbreviations.
pub(crate) fn to_input(src: &str, legend: &Legend) -> Result<String, ReadError> {
    Ok(read(src, legend, false)?.0)
}

/// The name that stands for the i-th abbreviation of a text read by [`with_placeholders`].
pub(crate) fn placeholder(i: usize) -> String {
    format!("{PLACEHOLDER}{i}")
}

/// The stem of the placeholder names.
pub(crate) const PLACEHOLDER: &str = "kinematexabbreviation";

/// Like [`to_input`], but each abbreviation becomes a placeholder symbol ([`placeholder`]),
/// returned with the abbreviations in order, so that a long definition is not parsed again at
/// every use (the caller substitutes what the legend says each stands for).
pub(crate) fn with_placeholders(
    src: &str,
    legend: &Legend,
) -> Result<(String, Vec<String>), ReadError> {
    read(src, legend, true)
}

fn read(
    src: &str,
    legend: &Legend,
    placeholders: bool,
) -> Result<(String, Vec<String>), ReadError> {
    let toks = lex(src)?;
    let mut r = Reader {
        toks,
        pos: 0,
        legend,
        placeholders,
        used: Vec::new(),
    };
    let out = r.sequence(None)?;
    if r.pos < r.toks.len() {
        return Err(format!("unexpected `{:?}`", r.toks[r.pos]));
    }
    Ok((out, r.used))
}

/// A unit after a number literal joins it (`37deg`); elsewhere it multiplies (`*(1deg)`).
fn joined(operand: String, after_literal: bool) -> String {
    match operand.as_str() {
        "*(1deg)" if after_literal => "deg".into(),
        "*(1rad)" if after_literal => "rad".into(),
        _ => operand,
    }
}

struct Reader<'a> {
    toks: Vec<Tok>,
    pos: usize,
    legend: &'a Legend,
    /// Write abbreviations as placeholder symbols, recorded in `used`.
    placeholders: bool,
    used: Vec<String>,
}

impl Reader<'_> {
    fn peek(&self) -> Option<&Tok> {
        self.toks.get(self.pos)
    }

    fn next(&mut self) -> Option<Tok> {
        let t = self.toks.get(self.pos).cloned();
        self.pos += 1;
        t
    }

    fn skip_space(&mut self) {
        while self.peek() == Some(&Tok::Space) {
            self.pos += 1;
        }
    }

    fn expect(&mut self, want: Tok) -> Result<(), ReadError> {
        self.skip_space();
        match self.next() {
            Some(t) if t == want => Ok(()),
            other => Err(format!("expected {want:?}, found {other:?}")),
        }
    }

    /// A `{…}` group, translated.
    fn group(&mut self) -> Result<String, ReadError> {
        self.expect(Tok::Punct('{'))?;
        let inner = self.sequence(Some(Tok::Punct('}')))?;
        self.expect(Tok::Punct('}'))?;
        Ok(inner)
    }

    /// A `{…}` group taken as raw text (a subscript or a name).
    fn raw_group(&mut self) -> Result<String, ReadError> {
        self.expect(Tok::Punct('{'))?;
        let mut out = String::new();
        loop {
            match self.next() {
                Some(Tok::Punct('}')) => return Ok(out),
                Some(Tok::Letter(c)) => out.push(c),
                Some(Tok::Number(n)) => out.push_str(&n),
                Some(Tok::Punct(c)) if c == ',' || c == '-' || c == '_' => out.push(c),
                Some(Tok::Cmd(c)) if c == "_" => out.push('_'),
                Some(Tok::Cmd(c)) => {
                    out.push('\\');
                    out.push_str(&c);
                }
                other => return Err(format!("unexpected {other:?} in a subscript")),
            }
        }
    }

    /// Operands and operators up to `end` (or the end of the text), with `*` written between
    /// two operands that stand side by side.
    fn sequence(&mut self, end: Option<Tok>) -> Result<String, ReadError> {
        let mut out = String::new();
        let mut after_operand = false;
        // Whether the last operand was a number literal, which a unit then joins (`37deg`, one
        // constant, not 37 times 1°).
        let mut after_literal = false;
        while let Some(t) = self.peek().cloned() {
            if Some(&t) == end.as_ref() {
                break;
            }
            match t {
                Tok::Space => {
                    self.pos += 1;
                }
                Tok::Punct('+') | Tok::Punct('-') => {
                    self.pos += 1;
                    out.push(if t == Tok::Punct('+') { '+' } else { '-' });
                    after_operand = false;
                }
                Tok::Punct(')') => break,
                Tok::Cmd(ref c) if c == "right" => break,
                Tok::Cmd(ref c) if c == "cdot" || c == "times" => {
                    self.pos += 1;
                    out.push('*');
                    after_operand = false;
                }
                Tok::Cmd(ref c) if c == "," || c == ";" || c == " " => {
                    self.pos += 1;
                }
                Tok::Punct('^') => {
                    self.pos += 1;
                    if !after_operand {
                        return Err("a power without a base".into());
                    }
                    out.push_str(&joined(self.exponent()?, after_literal));
                    after_literal = false;
                }
                _ => {
                    let operand = self.operand()?;
                    // A unit (`*(1deg)`) carries its own product sign.
                    if after_operand && !operand.starts_with('*') {
                        out.push('*');
                    }
                    out.push_str(&joined(operand.clone(), after_literal));
                    after_literal = operand.chars().all(|c| c.is_ascii_digit() || c == '.');
                    after_operand = true;
                }
            }
        }
        Ok(out)
    }

    /// `^{k}` (already past the `^`): `^(k)`, or a degree sign.
    fn exponent(&mut self) -> Result<String, ReadError> {
        self.skip_space();
        if self.peek() == Some(&Tok::Punct('{')) {
            // `^{\circ}` is the degree sign.
            if self.toks.get(self.pos + 1) == Some(&Tok::Cmd("circ".into()))
                && self.toks.get(self.pos + 2) == Some(&Tok::Punct('}'))
            {
                self.pos += 3;
                return Ok("*(1deg)".into());
            }
            let g = self.group()?;
            return Ok(format!("^({g})"));
        }
        match self.next() {
            Some(Tok::Number(n)) if n.len() == 1 => Ok(format!("^{n}")),
            other => Err(format!("unexpected exponent {other:?}")),
        }
    }

    /// One operand: a number, a symbol, an abbreviation, a function, a fraction, a root or a
    /// parenthesised sequence.
    fn operand(&mut self) -> Result<String, ReadError> {
        match self.next() {
            Some(Tok::Number(n)) => Ok(n),
            Some(Tok::Punct('(')) => {
                let inner = self.sequence(Some(Tok::Punct(')')))?;
                self.expect(Tok::Punct(')'))?;
                Ok(format!("({inner})"))
            }
            Some(Tok::Punct('{')) => {
                let inner = self.sequence(Some(Tok::Punct('}')))?;
                self.expect(Tok::Punct('}'))?;
                Ok(format!("({inner})"))
            }
            Some(Tok::Letter(c)) => self.symbol_or_abbreviation(c.to_string()),
            Some(Tok::Cmd(c)) => match c.as_str() {
                "left" => {
                    self.expect(Tok::Punct('('))?;
                    let inner = self.sequence(Some(Tok::Cmd("right".into())))?;
                    self.expect(Tok::Cmd("right".into()))?;
                    self.expect(Tok::Punct(')'))?;
                    Ok(format!("({inner})"))
                }
                "frac" | "tfrac" | "dfrac" => {
                    let a = self.group()?;
                    let b = self.group()?;
                    Ok(format!("(({a})/({b}))"))
                }
                "sqrt" => {
                    let a = self.group()?;
                    Ok(format!("sqrt({a})"))
                }
                "cos" | "sin" => self.function(&c),
                "dot" | "ddot" => self.dotted(&c),
                "pi" => Ok("pi".into()),
                "mathit" | "mathrm" => {
                    let name = self.raw_group()?;
                    if c == "mathrm" && name == "rad" {
                        return Ok("*(1rad)".into());
                    }
                    self.symbol_or_abbreviation(name)
                }
                greek
                    if crate::algebra::symbol::GREEK
                        .iter()
                        .any(|(g, _)| *g == greek) =>
                {
                    self.symbol_or_abbreviation(format!("\\{greek}"))
                }
                other => Err(format!("unknown command \\{other}")),
            },
            other => Err(format!("unexpected {other:?}")),
        }
    }

    /// `\cos` or `\sin`, an optional power, then its argument: `\left(…\right)` or one symbol.
    fn function(&mut self, name: &str) -> Result<String, ReadError> {
        let mut power = String::new();
        if self.peek() == Some(&Tok::Punct('^')) {
            self.pos += 1;
            power = self.exponent()?;
        }
        self.skip_space();
        let arg = match self.peek() {
            Some(Tok::Cmd(c)) if c == "left" => self.operand()?,
            _ => {
                let a = self.operand()?;
                format!("({a})")
            }
        };
        Ok(format!("({name}{arg}{power})"))
    }

    /// `\dot{…}` or `\ddot{…}` (already past the command) over a letter or a Greek letter,
    /// with an optional subscript of digits: the rate or acceleration symbol (`thetadot1`).
    fn dotted(&mut self, accent: &str) -> Result<String, ReadError> {
        self.expect(Tok::Punct('{'))?;
        self.skip_space();
        let base = match self.next() {
            Some(Tok::Letter(c)) if c.is_ascii_alphabetic() => c.to_string(),
            Some(Tok::Cmd(g)) if crate::algebra::symbol::GREEK.iter().any(|(n, _)| *n == g) => g,
            other => return Err(format!("unexpected {other:?} under \\{accent}")),
        };
        self.expect(Tok::Punct('}'))?;
        let mut name = format!("{base}{accent}");
        if self.peek() == Some(&Tok::Punct('_')) {
            self.pos += 1;
            let sub = self.raw_group()?;
            if sub.is_empty() || !sub.chars().all(|c| c.is_ascii_digit()) {
                return Err(format!("`\\{accent}{{{base}}}_{{{sub}}}` is not a symbol"));
            }
            name.push_str(&sub);
        }
        Ok(name)
    }

    /// A letter or command name with an optional subscript: a symbol of the input, or (when the
    /// legend defines it) an abbreviation.
    fn symbol_or_abbreviation(&mut self, stem: String) -> Result<String, ReadError> {
        let mut sub = None;
        if self.peek() == Some(&Tok::Punct('_')) {
            self.pos += 1;
            sub = Some(self.raw_group()?);
        }
        if let Some(s) = &sub {
            let tex = format!("{stem}_{{{s}}}");
            if self.placeholders && self.legend.meaning_of(&tex).is_some() {
                let i = match self.used.iter().position(|u| *u == tex) {
                    Some(i) => i,
                    None => {
                        self.used.push(tex);
                        self.used.len() - 1
                    }
                };
                return Ok(placeholder(i));
            }
            if let Some(def) = self.legend.definition_of(&tex) {
                return Ok(format!("({def})"));
            }
        }
        let base = stem.trim_start_matches('\\');
        if base.is_empty() || !base.chars().all(|c| c.is_alphanumeric() || c == '_') {
            return Err(format!("`{stem}` is not a symbol"));
        }
        Ok(match sub {
            Some(s) if s.chars().all(|c| c.is_ascii_digit()) => format!("{base}{s}"),
            // A letter with a letter as its subscript: a two-letter name (`x_{p}` is `xp`).
            Some(s)
                if !stem.starts_with('\\')
                    && crate::algebra::symbol::subscripted(&format!("{base}{s}")).is_some() =>
            {
                format!("{base}{s}")
            }
            Some(s) => {
                return Err(format!(
                    "`{stem}_{{{s}}}` is neither a symbol nor in the legend"
                ));
            }
            None => base.to_string(),
        })
    }
}

#[cfg(test)]
mod tests {
    use super::*;

    #[test]
    fn translates_the_notation() {
        let legend = Legend::default();
        let cases = [
            ("L_{11} \\cos \\theta_{1}", "L11*(cos(theta1))"),
            ("-\\frac{\\sqrt{3}}{2} a", "-((sqrt(3))/(2))*a"),
            ("3\\sqrt{2}", "3*sqrt(2)"),
            ("\\cos^{2}\\left(2t_{1}\\right)", "(cos(2*t1)^(2))"),
            ("q_{2}-90^{\\circ}", "q2-90deg"),
            ("1.2\\,\\mathrm{rad}", "1.2rad"),
            ("\\tfrac{1}{3}^{\\circ}", "((1)/(3))*(1deg)"),
            ("\\mathit{Lab}^{-1}", "Lab^(-1)"),
            ("x_{p} - S_{y}^{2}", "xp-Sy^(2)"),
            (
                "\\dot{\\theta}_{1}^{2} \\ddot{q}_{12}",
                "thetadot1^(2)*qddot12",
            ),
            ("\\dot{d}_{3} + \\ddot{d}_{3}", "ddot3+dddot3"),
            (
                "- \\frac{3\\sqrt{2}}{16} - \\frac{\\sqrt{6}}{16}",
                "-((3*sqrt(2))/(16))-((sqrt(6))/(16))",
            ),
        ];
        for (tex, want) in cases {
            assert_eq!(to_input(tex, &legend).unwrap(), want, "{tex}");
        }
    }

    #[test]
    fn refuses_what_it_cannot_read() {
        let legend = Legend::default();
        for tex in [
            "\\frac{1}",
            "c_{X}",
            "\\theta_{p}",
            "l_{n}",
            "\\begin{bmatrix}",
            "a & b",
            "\\dot{xy}",
            "\\dot{q}_{a}",
        ] {
            assert!(to_input(tex, &legend).is_err(), "{tex}");
        }
    }
}
