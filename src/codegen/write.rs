//! What the language writers share: the program (header, signature, functions), the choice of
//! identifiers, and the writing of expressions, whose syntax differs between the languages only
//! in the calls of cos and sin.

use std::collections::BTreeSet;

use crate::algebra::dag::{Dag, Id, Node, Ref, Schedule};
pub(crate) use crate::kinds::kind::Takes;

/// What a function's input is.
#[derive(Clone, Copy, Debug, PartialEq, Eq)]
pub enum InputKind {
    /// A revolute joint's angle, in radians.
    Revolute,
    /// A prismatic joint's offset, a length.
    Prismatic,
    /// A constant length (a link's `a` or `d`).
    Length,
    /// A constant angle (a symbol in a twist or in a fixed joint's θ), in radians.
    Angle,
}

/// One input of the generated functions.
#[derive(Clone, Debug, PartialEq, Eq)]
pub struct Input {
    /// The symbol's name in the problem (`theta1`, `a2`).
    pub name: String,
    /// What the input is.
    pub kind: InputKind,
}

/// A constant of the dynamics beyond the chain's symbols: a mass, a centre of mass's
/// coordinate, an inertia, gravity.
#[derive(Clone, Debug, PartialEq, Eq)]
pub struct Constant {
    /// The symbol's name in the problem (`m1`, `Izz2`, `g`).
    pub name: String,
    /// What it is, as the code's header says it (`mass`).
    pub what: &'static str,
}

/// The inputs of the generated functions: the joint values in link order (`q`), then the
/// problem's other symbols in their natural order (`a2`, `a3`, `d3`, `d4`); the dynamics'
/// functions also take the joint rates (`qd`) and accelerations (`qdd`), and its constants
/// after the chain's symbols.
#[derive(Clone, Debug, PartialEq, Eq)]
pub struct Signature {
    /// The joint values, in link order.
    pub joints: Vec<Input>,
    /// The problem's other symbols.
    pub params: Vec<Input>,
    /// The constants of the dynamics, after the parameters (none for a chain's transform).
    pub constants: Vec<Constant>,
    /// The joint rates, in link order (none for a chain's transform).
    pub rates: Vec<Input>,
    /// The joint accelerations, in link order (none for a chain's transform).
    pub accels: Vec<Input>,
}

impl Signature {
    /// The names of every input in the order of a function's graph: the joints, the
    /// parameters, the constants, the rates, the accelerations.
    pub(crate) fn names(&self) -> Vec<&str> {
        (self
            .joints
            .iter()
            .chain(&self.params)
            .map(|i| i.name.as_str()))
        .chain(self.constants.iter().map(|c| c.name.as_str()))
        .chain(
            self.rates
                .iter()
                .chain(&self.accels)
                .map(|i| i.name.as_str()),
        )
        .collect()
    }

    /// How many scalar inputs follow the joint values: the parameters and the constants.
    pub(crate) fn scalars(&self) -> usize {
        self.params.len() + self.constants.len()
    }
}

/// One generated function: its graph and schedule.
pub(crate) struct Function {
    /// The matrix's symbol in the comments (`T`, `J`).
    pub(crate) symbol: &'static str,
    pub(crate) name: String,
    pub(crate) rows: usize,
    pub(crate) cols: usize,
    /// One line saying what the function returns.
    pub(crate) doc: String,
    pub(crate) dag: Dag,
    pub(crate) schedule: Schedule,
    /// What it takes beyond the joint values and the scalars, and whether it returns a vector.
    pub(crate) takes: Takes,
}

/// Everything a language writer needs.
pub(crate) struct Program {
    pub(crate) header: Vec<String>,
    pub(crate) signature: Signature,
    pub(crate) functions: Vec<Function>,
}

/// The text with its first letter in upper case.
pub(crate) fn capitalised(s: &str) -> String {
    let mut c = s.chars();
    match c.next() {
        Some(f) => f.to_uppercase().collect::<String>() + c.as_str(),
        None => String::new(),
    }
}

/// A text on one line: its runs of white space (line breaks and separators too) one space.
pub(crate) fn one_line(s: &str) -> String {
    s.split_whitespace().collect::<Vec<_>>().join(" ")
}

/// Characters beyond ASCII, letters and digits that a comment keeps as they are: typographic
/// punctuation and the signs of mathematics that titles and the generated notes use.
const KEPT: &[char] = &[
    '·', '×', '÷', '−', '–', '—', '‘', '’', '“', '”', '«', '»', '…', '°', '±', '≤', '≥', '≠', '≈',
    '→', '←', '↔', '′', '″', '√', '∞', '∂', '∠', '⊥', '∥',
];

/// A text as it may stand inside a comment of any of the languages, on one line: composed
/// (NFC), it keeps printable ASCII, letters, digits and [`KEPT`]; every other character (line
/// breaks and separators, controls, NUL, bidirectional and other invisible format characters,
/// lone combining marks) is written as `<U+2028>`. Each language's writer adds its own rules
/// (C's `*/`, a Python docstring's quotes).
pub(crate) fn inert(s: &str) -> String {
    use std::fmt::Write;
    use unicode_normalization::UnicodeNormalization;
    let mut out = String::with_capacity(s.len());
    for c in s.nfc() {
        let kept = c == ' '
            || c.is_ascii_graphic()
            || (!c.is_ascii() && (c.is_alphanumeric() || KEPT.contains(&c)));
        if kept {
            out.push(c);
        } else {
            let _ = write!(out, "<U+{:04X}>", c as u32);
        }
    }
    out
}

/// A symbol's name as an identifier of the languages: ASCII letters, digits and `_`,
/// starting with a letter or `_`.
fn sanitised(name: &str) -> String {
    let mut s: String = name
        .chars()
        .map(|c| {
            if c.is_ascii_alphanumeric() || c == '_' {
                c
            } else {
                '_'
            }
        })
        .collect();
    if s.is_empty() || s.starts_with(|c: char| c.is_ascii_digit()) {
        s.insert(0, '_');
    }
    s
}

/// Chooses identifiers: each name checked against the language's keywords and reserved
/// words and against every name given before; a name taken gets `_`, then `_2`, `_3` …
pub(crate) struct Namer<'a> {
    reserved: &'a dyn Fn(&str) -> bool,
    used: BTreeSet<String>,
}

impl<'a> Namer<'a> {
    pub(crate) fn new(reserved: &'a dyn Fn(&str) -> bool, fixed: &[&str]) -> Namer<'a> {
        Namer {
            reserved,
            used: fixed.iter().map(|s| s.to_string()).collect(),
        }
    }

    pub(crate) fn name(&mut self, wanted: &str) -> String {
        let free = |s: &str| !(self.reserved)(s) && !self.used.contains(s);
        // A base that no suffix can free (C reserves every `__x`) is tried again as `v__x`.
        let mut found = None;
        'bases: for base in [sanitised(wanted), format!("v{}", sanitised(wanted))] {
            for k in 0..=self.used.len() + 1 {
                let name = match k {
                    0 => base.clone(),
                    1 => format!("{base}_"),
                    k => format!("{base}_{k}"),
                };
                if free(&name) {
                    found = Some(name);
                    break 'bases;
                }
            }
        }
        // Among used.len() + 2 suffixes one is free, unless the language reserves them all.
        let name = found.unwrap_or_else(|| format!("v{}_{}", sanitised(wanted), self.used.len()));
        self.used.insert(name.clone());
        name
    }
}

/// A function's identifiers in a language: its inputs (the joints, then the parameters) and
/// its temporaries by node id, none a word the language reserves or a generated function's name.
pub(crate) fn identifiers(
    p: &Program,
    f: &Function,
    reserved: &dyn Fn(&str) -> bool,
) -> (Vec<String>, Vec<Option<String>>) {
    let mut fixed: Vec<&str> = p.functions.iter().map(|f| f.name.as_str()).collect();
    // The dynamics' own names: its arrays and the matrices and vectors it returns.
    if !p.signature.rates.is_empty() {
        fixed.extend(["qd", "qdd", "_qd", "_qdd"]);
        fixed.extend(p.functions.iter().map(|f| f.symbol));
    }
    let mut namer = Namer::new(reserved, &fixed);
    let inputs: Vec<String> = (p.signature.names().into_iter())
        .map(|i| namer.name(i))
        .collect();
    let names = names(f, &p.signature, &inputs, &mut namer);
    (inputs, names)
}

/// The names of a function's inputs and temporaries, by node id.
fn names(
    f: &Function,
    sig: &Signature,
    inputs: &[String],
    namer: &mut Namer,
) -> Vec<Option<String>> {
    let dag = &f.dag;
    let mut out: Vec<Option<String>> = vec![None; f.schedule.uses.len()];
    for (i, n) in inputs.iter().enumerate() {
        out[i] = Some(n.clone());
    }
    let labels: Vec<Option<String>> = (sig.names().into_iter())
        .map(|name| {
            let digits: String = name
                .chars()
                .rev()
                .take_while(|c| c.is_ascii_digit())
                .collect::<Vec<_>>()
                .into_iter()
                .rev()
                .collect();
            (!digits.is_empty()).then_some(digits)
        })
        .collect();
    let angle_label = |id: Id| -> Option<(String, bool)> {
        match dag.node(id) {
            Node::Input(i) => Some((labels[*i].clone()?, false)),
            Node::Angle(ts, None) if ts.iter().all(|(n, _)| n.abs() == 1) => {
                let parts: Vec<(bool, String)> = ts
                    .iter()
                    .map(|(n, x)| match dag.node(*x) {
                        Node::Input(i) => labels[*i].clone().map(|l| (*n < 0, l)),
                        _ => None,
                    })
                    .collect::<Option<_>>()?;
                let sep = if parts.iter().any(|(_, l)| l.len() > 1) {
                    "_"
                } else {
                    ""
                };
                let mut s = String::new();
                for (k, (neg, l)) in parts.iter().enumerate() {
                    if *neg {
                        s.push('m');
                    } else if k > 0 {
                        s.push_str(sep);
                    }
                    s.push_str(l);
                }
                Some((s, true))
            }
            _ => None,
        }
    };
    let mut k = 0;
    for &id in &f.schedule.temps {
        let wanted = match dag.node(id) {
            Node::Cos(x) => match angle_label(*x) {
                Some((l, true)) => format!("C{l}"),
                Some((l, false)) => format!("c{l}"),
                None => {
                    k += 1;
                    format!("ct{k}")
                }
            },
            Node::Sin(x) => match angle_label(*x) {
                Some((l, true)) => format!("S{l}"),
                Some((l, false)) => format!("s{l}"),
                None => {
                    k += 1;
                    format!("st{k}")
                }
            },
            Node::Angle(..) => match angle_label(id) {
                Some((l, _)) => format!("th{l}"),
                None => {
                    k += 1;
                    format!("a{k}")
                }
            },
            _ => {
                k += 1;
                format!("t{k}")
            }
        };
        out[id] = Some(namer.name(&wanted));
    }
    out
}

/// Writes expressions of a function's graph in a language's syntax: `call` writes cos/sin.
pub(crate) struct Writer<'a> {
    pub(crate) dag: &'a Dag,
    pub(crate) names: &'a [Option<String>],
    pub(crate) call: &'a dyn Fn(&str, &str) -> String,
}

/// Precedence of a written expression: a sum, a product (or quotient), an atom.
#[derive(Clone, Copy, PartialEq, Eq, PartialOrd, Ord)]
enum Prec {
    Sum,
    Product,
    Atom,
}

/// A number as a literal all three languages read as the same `f64`: the shortest decimal
/// that reads back exactly (at most 17 significant digits), always with a point or exponent.
pub(crate) fn literal(v: f64) -> String {
    let s = format!("{v:?}");
    if s.contains(['.', 'e', 'E']) || !v.is_finite() {
        s
    } else {
        format!("{s}.0")
    }
}

impl Writer<'_> {
    /// The expression of a signed reference, e.g. an output entry.
    pub(crate) fn entry(&self, r: Ref) -> String {
        // A negated sum written inline is written with its signs flipped: `b - a`, not `-(a - b)`.
        if r.neg
            && self.names[r.id].is_none()
            && let Node::Add(ts) = self.dag.node(r.id)
        {
            let flipped: Vec<(bool, Id)> = ts.iter().map(|(s, x)| (!s, *x)).collect();
            return self.sum(&flipped);
        }
        let (s, p) = self.operand(r.id);
        if r.neg {
            format!("-{}", wrap(s, p, Prec::Product))
        } else {
            s
        }
    }

    /// The definition of a temporary (its own expression, not its name).
    pub(crate) fn definition(&self, id: Id) -> String {
        self.inline(id).0
    }

    fn operand(&self, id: Id) -> (String, Prec) {
        match &self.names[id] {
            Some(n) => (n.clone(), Prec::Atom),
            None => self.inline(id),
        }
    }

    fn inline(&self, id: Id) -> (String, Prec) {
        match self.dag.node(id) {
            Node::Input(_) => (self.names[id].clone().unwrap_or_default(), Prec::Atom),
            Node::Num(b) => (literal(f64::from_bits(*b)), Prec::Atom),
            Node::Angle(ts, c) => {
                let mut s = String::new();
                for (k, (n, x)) in ts.iter().enumerate() {
                    let (xs, xp) = self.operand(*x);
                    let body = if n.abs() == 1 {
                        xs
                    } else {
                        format!(
                            "{}*{}",
                            literal(n.unsigned_abs() as f64),
                            wrap(xs, xp, Prec::Atom)
                        )
                    };
                    push_term(&mut s, k == 0, *n < 0, &body);
                }
                if let Some(b) = c {
                    let v = f64::from_bits(*b);
                    push_term(&mut s, false, v < 0.0, &literal(v.abs()));
                }
                let p = if ts.len() == 1 && c.is_none() && ts[0].0.abs() != 1 {
                    Prec::Product
                } else {
                    Prec::Sum
                };
                (s, p)
            }
            Node::Cos(x) => (self.call_of("cos", *x), Prec::Atom),
            Node::Sin(x) => (self.call_of("sin", *x), Prec::Atom),
            Node::Recip(x) => {
                let (s, p) = self.operand(*x);
                (format!("1.0/{}", wrap(s, p, Prec::Atom)), Prec::Product)
            }
            Node::Mul(fs) => {
                let mut nums = Vec::new();
                let mut rest = Vec::new();
                let mut dens = Vec::new();
                for &f in fs {
                    match self.dag.node(f) {
                        Node::Num(_) => nums.push(f),
                        Node::Recip(x) if self.names[f].is_none() => dens.push(*x),
                        _ => rest.push(f),
                    }
                }
                let mut parts: Vec<String> = nums
                    .into_iter()
                    .chain(rest)
                    .map(|f| {
                        let (s, p) = self.operand(f);
                        wrap(s, p, Prec::Product)
                    })
                    .collect();
                if parts.is_empty() {
                    parts.push("1.0".into());
                }
                let mut s = parts.join("*");
                for d in dens {
                    let (ds, dp) = self.operand(d);
                    s.push('/');
                    s.push_str(&wrap(ds, dp, Prec::Atom));
                }
                (s, Prec::Product)
            }
            Node::Add(ts) => (self.sum(ts), Prec::Sum),
        }
    }

    /// A sum, its added terms first.
    fn sum(&self, ts: &[(bool, Id)]) -> String {
        let mut s = String::new();
        let ordered = ts.iter().filter(|t| !t.0).chain(ts.iter().filter(|t| t.0));
        for (k, (neg, x)) in ordered.enumerate() {
            let (xs, xp) = self.operand(*x);
            // A subtracted sum needs parentheses; an added one has them too, for clarity.
            push_term(&mut s, k == 0, *neg, &wrap(xs, xp, Prec::Product));
        }
        s
    }

    fn call_of(&self, f: &str, x: Id) -> String {
        let (s, _) = self.operand(x);
        (self.call)(f, &s)
    }
}

fn wrap(s: String, p: Prec, need: Prec) -> String {
    if p < need { format!("({s})") } else { s }
}

fn push_term(s: &mut String, first: bool, neg: bool, body: &str) {
    match (first, neg) {
        (true, false) => s.push_str(body),
        (true, true) => {
            s.push('-');
            s.push_str(body);
        }
        (false, false) => {
            s.push_str(" + ");
            s.push_str(body);
        }
        (false, true) => {
            s.push_str(" - ");
            s.push_str(body);
        }
    }
}

/// Splits a long expression (a sum of many terms) over lines at its top-level ` + ` / ` - `,
/// so that no line of the code is very long; `indent` starts each continuation line.
pub(crate) fn wrap_lines(expr: &str, width: usize, indent: &str) -> String {
    if expr.len() <= width {
        return expr.to_string();
    }
    let mut out = String::new();
    let mut line = String::new();
    let mut depth = 0i32;
    let bytes: Vec<char> = expr.chars().collect();
    let mut i = 0;
    while i < bytes.len() {
        let c = bytes[i];
        match c {
            '(' | '[' => depth += 1,
            ')' | ']' => depth -= 1,
            _ => {}
        }
        let at_op = depth == 0
            && c == ' '
            && i + 2 < bytes.len()
            && matches!(bytes[i + 1], '+' | '-')
            && bytes[i + 2] == ' ';
        if at_op && line.len() >= width {
            out.push_str(line.trim_end());
            out.push('\n');
            out.push_str(indent);
            line.clear();
            i += 1;
            continue;
        }
        line.push(c);
        i += 1;
    }
    out.push_str(&line);
    out
}

#[cfg(test)]
mod tests {
    use super::*;

    #[test]
    fn inert_text_has_no_line_breaks_controls_or_invisible_characters() {
        // (text, as a comment shows it)
        let cases: &[(&str, &str)] = &[
            ("PUMA 560 — Craig's θ₁", "PUMA 560 — Craig's θ₁"),
            ("a\nb", "a<U+000A>b"),
            ("a\r\nb", "a<U+000D><U+000A>b"),
            ("a\u{2028}b\u{2029}c\u{85}d", "a<U+2028>b<U+2029>c<U+0085>d"),
            (
                "a\u{0}b\u{b}c\u{c}d\te",
                "a<U+0000>b<U+000B>c<U+000C>d<U+0009>e",
            ),
            ("x\u{202e}y\u{2066}z\u{feff}", "x<U+202E>y<U+2066>z<U+FEFF>"),
            // Composed first: e and a combining acute are é; a lone mark is escaped.
            ("e\u{301}", "é"),
            ("\u{301}", "<U+0301>"),
            ("*/ /* \"\"\" ''' # \\", "*/ /* \"\"\" ''' # \\"),
        ];
        for (text, want) in cases {
            assert_eq!(inert(text), *want, "{text:?}");
        }
    }
}
