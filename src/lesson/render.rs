//! The Markdown of a lesson's blocks: each statement as display math in the book's notation,
//! `notation = written-out factors = result = other sides`, matrices one row a line; a `with`
//! as a line of its values. The results and the factors are printed by the project's printers
//! ([`crate::solution::present::tex`]), so that the read-back audit proves what the page shows;
//! a scalar written in the scalar syntax is printed from the way it is written and read back
//! against its value too.

use std::collections::BTreeSet;

use crate::algebra::expr::Expr;
use crate::algebra::matrix::Matrix;
use crate::algebra::symbol::Symbol;
use crate::lesson::derive::{Derived, Formula, Shown};
use crate::lesson::syntax::{Ast, IDENTITIES, Node};
use crate::print::latex::Legend;
use crate::solution::present::{approx, approx_matrix, decimal, tex};
use crate::solution::{Lang, Msg, Words};

/// How tightly a printed part binds: a sum, a product, a sign, a power, an atom.
#[derive(Clone, Copy, PartialEq, Eq, PartialOrd, Ord)]
pub(crate) enum Prec {
    Sum,
    Product,
    Neg,
    Pow,
    Atom,
}

/// A matrix in LaTeX, one row a line, each row but the last ending in `\\`.
pub(crate) fn bmatrix(rows: &[Vec<String>]) -> String {
    let lines: Vec<String> = rows.iter().map(|r| r.join(" & ")).collect();
    format!(
        "\\begin{{bmatrix}}\n{}\n\\end{{bmatrix}}",
        lines.join(" \\\\\n")
    )
}

/// A matrix of expressions in the page's notation.
pub(crate) fn matrix(m: &Matrix<Expr>, legend: &Legend) -> String {
    bmatrix(&m.map(|e| tex(e, legend)).to_rows())
}

/// A `let` name as LaTeX: as a symbol is written (`H`, `T_{01}`, `\theta`).
pub(crate) fn name_tex(n: &str) -> String {
    Symbol::new(n).latex()
}

/// The notation of the statements as written.
pub(crate) struct Notation<'a> {
    /// The Markdown file (numbers are printed as written).
    pub(crate) text: &'a str,
    pub(crate) lets: &'a BTreeSet<String>,
    /// The `with` values to print in place of their symbols, if any.
    pub(crate) subs: &'a [(String, Ast)],
    /// The values to print in place of sine and cosine calls (by where each is written), and
    /// the legend they are printed with.
    pub(crate) specials: &'a [(usize, Expr)],
    pub(crate) legend: Option<&'a Legend>,
}

fn number(text: &str) -> String {
    let (body, unit) = if let Some(b) = text.strip_suffix("deg") {
        (b, "^{\\circ}")
    } else if let Some(b) = text.strip_suffix('°') {
        (b, "^{\\circ}")
    } else if let Some(b) = text.strip_suffix("rad") {
        (b, "\\,\\mathrm{rad}")
    } else {
        (text, "")
    };
    let body = match body.find(['e', 'E']) {
        Some(i) => {
            let exp = body[i + 1..].trim_start_matches('+');
            let power = format!("{} \\cdot 10^{{{exp}}}", &body[..i]);
            // A unit after the power is a second superscript: the number is bracketed.
            if unit.is_empty() { power } else { paren(power) }
        }
        None => body.to_string(),
    };
    format!("{body}{unit}")
}

fn paren(s: String) -> String {
    format!("\\left({s}\\right)")
}

impl Notation<'_> {
    fn wrap(&self, a: &Ast, at_least: Prec) -> String {
        let (s, p) = self.tex(a);
        if p < at_least { paren(s) } else { s }
    }

    /// Whether a part prints as a matrix (a factor joined by a thin space).
    fn matrix_like(&self, a: &Ast) -> bool {
        match &a.node {
            Node::Name(n) => self.lets.contains(n) || IDENTITIES.contains(&n.as_str()),
            Node::Call { name, .. } => !matches!(name.as_str(), "sin" | "cos" | "sqrt" | "det"),
            Node::Matrix(_) | Node::Transpose(_) => true,
            Node::Group(x) | Node::Neg(x) => self.matrix_like(x),
            Node::Pow(b, _) => self.matrix_like(b),
            Node::Product(fs) => fs.iter().any(|(_, f)| self.matrix_like(f)),
            Node::Sum(ts) => ts.iter().any(|(_, t)| self.matrix_like(t)),
            Node::Num => false,
        }
    }

    fn args(&self, args: &[crate::lesson::syntax::Arg]) -> String {
        let parts: Vec<String> = args.iter().map(|a| self.tex(&a.value).0).collect();
        parts.join(", ")
    }

    /// The LaTeX of a part as written, and how tightly it binds.
    pub(crate) fn tex(&self, a: &Ast) -> (String, Prec) {
        match &a.node {
            Node::Num => (number(self.text[a.span.clone()].trim()), Prec::Atom),
            Node::Name(n) => {
                if let Some((_, v)) = self
                    .subs
                    .iter()
                    .find(|(s, _)| Symbol::new(s).name() == Symbol::new(n).name())
                    && !self.lets.contains(n)
                {
                    let plain = Notation {
                        text: self.text,
                        lets: self.lets,
                        subs: &[],
                        specials: &[],
                        legend: None,
                    };
                    let (s, p) = plain.tex(v);
                    return if p < Prec::Atom || s.starts_with('-') {
                        (paren(s), Prec::Atom)
                    } else {
                        (s, Prec::Atom)
                    };
                }
                if n == "pi" {
                    return ("\\pi".into(), Prec::Atom);
                }
                if let Some(k) = IDENTITIES.iter().find(|i| **i == n).map(|i| &i[1..]) {
                    return (format!("I_{{{k}}}"), Prec::Atom);
                }
                (name_tex(n), Prec::Atom)
            }
            Node::Group(x) => (paren(self.tex(x).0), Prec::Atom),
            Node::Neg(x) => (format!("-{}", self.wrap(x, Prec::Product)), Prec::Neg),
            Node::Transpose(x) => (format!("{}^{{T}}", self.wrap(x, Prec::Atom)), Prec::Pow),
            Node::Pow(b, e) => {
                let exp = self.tex(e).0;
                if let Node::Call { name, args, .. } = &b.node
                    && matches!(name.as_str(), "sin" | "cos")
                    && args.len() == 1
                {
                    return (
                        format!("\\{name}^{{{exp}}}{}", self.trig_arg(&args[0].value)),
                        Prec::Pow,
                    );
                }
                (format!("{}^{{{exp}}}", self.wrap(b, Prec::Atom)), Prec::Pow)
            }
            Node::Sum(terms) => {
                let mut out = String::new();
                for (i, (minus, t)) in terms.iter().enumerate() {
                    let s = self.wrap(t, Prec::Product);
                    let s = if i > 0 && s.starts_with('-') {
                        paren(s)
                    } else {
                        s
                    };
                    if i == 0 {
                        if *minus {
                            out.push('-');
                        }
                    } else {
                        out.push_str(if *minus { " - " } else { " + " });
                    }
                    out.push_str(&s);
                }
                (out, Prec::Sum)
            }
            Node::Product(factors) => {
                let top: Vec<&Ast> = factors.iter().filter(|(d, _)| !d).map(|(_, f)| f).collect();
                let bottom: Vec<&Ast> =
                    factors.iter().filter(|(d, _)| *d).map(|(_, f)| f).collect();
                if bottom.is_empty() {
                    return (self.joined(&top), Prec::Product);
                }
                // A fraction's bar groups: no parentheses around a whole numerator or denominator.
                let bare = |v: &[&Ast]| match v {
                    [one] => match &one.node {
                        Node::Group(inner) => self.tex(inner).0,
                        _ => self.tex(one).0,
                    },
                    _ => self.joined(v),
                };
                // One denominator of the numbers, or of one symbol alone; a further divisor is
                // a factor `\frac{1}{L}` of its own, as the scalar syntax divides (by numbers
                // and by single symbols), so that the fraction reads back as written.
                let (numbers, others): (Vec<&Ast>, Vec<&Ast>) =
                    bottom.iter().partition(|f| matches!(f.node, Node::Num));
                let (den, rest): (Vec<&Ast>, Vec<&Ast>) = if numbers.is_empty() {
                    (others[..1].to_vec(), others[1..].to_vec())
                } else {
                    (numbers, others)
                };
                let mut out = format!("\\frac{{{}}}{{{}}}", bare(&top), bare(&den));
                for r in rest {
                    out.push_str(&format!(" \\cdot \\frac{{1}}{{{}}}", self.tex(r).0));
                }
                (
                    out,
                    if bottom.len() == den.len() {
                        Prec::Atom
                    } else {
                        Prec::Product
                    },
                )
            }
            Node::Matrix(rows) => {
                let rows: Vec<Vec<String>> = rows
                    .iter()
                    .map(|r| r.iter().map(|e| self.tex(e).0).collect())
                    .collect();
                (bmatrix(&rows), Prec::Atom)
            }
            Node::Call { name, args, .. } => {
                let first = || args.first().map(|a| &a.value);
                let s = match name.as_str() {
                    "sin" | "cos" => {
                        if let Some((_, e)) =
                            self.specials.iter().find(|(at, _)| *at == a.span.start)
                            && let Some(legend) = self.legend
                        {
                            let t = tex(e, legend);
                            // A value of several terms or with a sign is bracketed.
                            let bare =
                                !t.starts_with('-') && !t.contains(" + ") && !t.contains(" - ");
                            return if bare {
                                (t, Prec::Atom)
                            } else {
                                (paren(t), Prec::Atom)
                            };
                        }
                        let arg = first().map(|x| self.trig_arg(x)).unwrap_or_default();
                        return (format!("\\{name}{arg}"), Prec::Pow);
                    }
                    "sqrt" => format!("\\sqrt{{{}}}", self.args(args)),
                    "Rx" | "Ry" | "Rz" => {
                        format!("R_{}({})", &name[1..], self.args(args))
                    }
                    "Tx" | "Ty" | "Tz" => {
                        format!("T_{}({})", &name[1..], self.args(args))
                    }
                    "Trans" => format!("\\mathrm{{Trans}}({})", self.args(args)),
                    "dh" => format!("\\mathrm{{DH}}({})", self.args(args)),
                    "mdh" => format!("\\mathrm{{MDH}}({})", self.args(args)),
                    "Rot2" => format!("R({})", self.args(args)),
                    "Trans2" => format!("T({})", self.args(args)),
                    "Scale2" => format!("S({})", self.args(args)),
                    "ShearX2" => format!("\\mathrm{{Sh}}_x({})", self.args(args)),
                    "ShearY2" => format!("\\mathrm{{Sh}}_y({})", self.args(args)),
                    "Reflect2" => {
                        let sub = match args.first() {
                            Some(a) if a.name.is_some() => match &a.value.node {
                                Node::Neg(_) => "y=-x",
                                _ => "y=x",
                            },
                            Some(a) => match &a.value.node {
                                Node::Name(n) if n == "y" => "y",
                                Node::Name(n) if n == "origin" => "O",
                                _ => "x",
                            },
                            None => "x",
                        };
                        format!("\\mathrm{{Ref}}_{{{sub}}}")
                    }
                    "H" => {
                        let r = args
                            .first()
                            .map(|a| self.tex(&a.value).0)
                            .unwrap_or_default();
                        let d = args
                            .get(1)
                            .map_or("0".to_string(), |a| self.tex(&a.value).0);
                        bmatrix(&[vec![r, d], vec!["0".into(), "1".into()]])
                    }
                    "inv" => {
                        let x = first()
                            .map(|x| self.wrap(x, Prec::Atom))
                            .unwrap_or_default();
                        return (format!("{x}^{{-1}}"), Prec::Pow);
                    }
                    "det" => {
                        let x = first()
                            .map(|x| self.tex(x))
                            .unwrap_or(("".into(), Prec::Atom));
                        let name = first().is_some_and(|a| matches!(a.node, Node::Name(_)));
                        return if name {
                            (format!("\\det {}", x.0), Prec::Pow)
                        } else {
                            (format!("\\det\\left({}\\right)", x.0), Prec::Pow)
                        };
                    }
                    other => format!("\\mathrm{{{other}}}({})", self.args(args)),
                };
                (s, Prec::Atom)
            }
        }
    }

    /// The argument of a sine or cosine: `\cos \theta_{1}`, `\cos\left(30^{\circ}\right)`,
    /// `\cos\left(a + b\right)`.
    fn trig_arg(&self, x: &Ast) -> String {
        let (s, p) = self.tex(x);
        // A number with its unit is bracketed, as the read-back reads `\cos(30^{\circ})`.
        let simple = matches!(x.node, Node::Name(_))
            && p == Prec::Atom
            && !s.starts_with("\\left")
            && !s.starts_with(|c: char| c.is_ascii_digit());
        if simple { format!(" {s}") } else { paren(s) }
    }

    /// Factors side by side: a thin space between matrices, `\cdot` before a number, a space
    /// between symbols.
    fn joined(&self, factors: &[&Ast]) -> String {
        let mut out = String::new();
        let mut prev: Option<&Ast> = None;
        for f in factors {
            let s = self.wrap(f, Prec::Neg);
            let s = if prev.is_some() && s.starts_with('-') {
                paren(s)
            } else {
                s
            };
            if let Some(p) = prev {
                // A number next to a number or a fraction takes a dot: 3 \cdot 0.8, 2 \cdot \frac{1}{2}.
                let left_number = out.ends_with(|c: char| c.is_ascii_digit() || c == '}');
                let digit = s.starts_with(|c: char| c.is_ascii_digit())
                    || matches!(f.node, Node::Num)
                    || (left_number
                        && !self.matrix_like(f)
                        && (s.starts_with("\\frac") || s.starts_with("\\sqrt")));
                if digit {
                    out.push_str(" \\cdot ");
                } else if self.matrix_like(f) || self.matrix_like(p) {
                    out.push_str("\\,");
                } else {
                    out.push(' ');
                }
            }
            out.push_str(&s);
            prev = Some(f);
        }
        out
    }
}

/// A scalar or a matrix value in the page's notation.
fn value_tex(v: &Shown, legend: &Legend) -> String {
    if v.scalar {
        tex(v.shown.get(0, 0), legend)
    } else {
        matrix(&v.shown, legend)
    }
}

/// Whether two printed sides are the same text but for spacing (`A\,B` and `A B`).
fn same_text(a: &str, b: &str) -> bool {
    let squeeze = |s: &str| -> String {
        s.replace("\\,", "")
            .replace("\\;", "")
            .chars()
            .filter(|c| !c.is_whitespace())
            .collect()
    };
    squeeze(a) == squeeze(b)
}

/// The display math of a formula.
pub(crate) fn formula(f: &Formula, text: &str, lets: &BTreeSet<String>, legend: &Legend) -> String {
    let plain = Notation {
        text,
        lets,
        subs: &[],
        specials: &[],
        legend: None,
    };
    let with = Notation {
        text,
        lets,
        subs: &f.subs,
        specials: &[],
        legend: None,
    };
    let special = Notation {
        text,
        lets,
        subs: &f.subs,
        specials: &f.specials,
        legend: Some(legend),
    };
    let mut chain: Vec<(&str, String)> = Vec::new();
    if let Some(n) = &f.name {
        chain.push(("=", name_tex(n)));
    }
    let side = |i: usize, chain: &mut Vec<(&str, String)>| {
        let written = plain.tex(&f.sides[i]).0;
        let (as_written, substituted) = &f.readings[i];
        // A scalar printed from the way it is written reads back to its value.
        if let Some(e) = as_written {
            crate::print::audit::latex_printed(e, &written, legend);
        }
        chain.push(("=", written));
        if !f.subs.is_empty() {
            for n in [&with, &special] {
                let s = n.tex(&f.sides[i]).0;
                if let Some(e) = substituted {
                    crate::print::audit::latex_printed(e, &s, legend);
                }
                chain.push(("=", s));
            }
        }
    };
    side(0, &mut chain);
    if let Some(factors) = &f.factors {
        let parts: Vec<String> = factors
            .iter()
            .map(|v| {
                let t = value_tex(v, legend);
                if v.scalar && (matches!(v.shown.get(0, 0), Expr::Add(_)) || t.starts_with('-')) {
                    paren(t)
                } else {
                    t
                }
            })
            .collect();
        chain.push(("=", parts.join(" ")));
    }
    let result = if f.scalar {
        tex(f.result.get(0, 0), legend)
    } else {
        matrix(&f.result, legend)
    };
    // The engine's closed form is shown unless a written side already says it.
    let mut written = Vec::new();
    for i in 1..f.sides.len() {
        side(i, &mut written);
    }
    if !chain
        .iter()
        .chain(&written)
        .any(|(_, s)| same_text(s, &result))
    {
        chain.push(("=", result));
    }
    chain.extend(written);
    let approximate = if f.scalar {
        approx(f.result.get(0, 0))
    } else {
        approx_matrix(&f.result).map(|_| {
            let rows: Vec<Vec<String>> = f
                .result
                .to_rows()
                .iter()
                .map(|r| r.iter().map(|e| decimal(e.eval(&|_| f64::NAN))).collect())
                .collect();
            bmatrix(&rows)
        })
    };
    if let Some(a) = approximate {
        chain.push(("\\approx", a));
    }
    // No side next to the same text (a literal's factors are the literal).
    chain.dedup_by(|b, a| same_text(&a.1, &b.1));
    let multiline =
        chain.len() > 2 && (chain.iter().any(|(_, s)| s.contains('\n')) || chain.len() > 3);
    let mut out = String::new();
    if multiline {
        out.push_str("\\begin{aligned}\n");
        for (i, (rel, s)) in chain.iter().enumerate() {
            match i {
                0 => out.push_str(s),
                1 => out.push_str(&format!(" &{rel} {s}")),
                _ => out.push_str(&format!(" \\\\\n&{rel} {s}")),
            }
        }
        out.push_str("\n\\end{aligned}");
    } else {
        for (i, (rel, s)) in chain.iter().enumerate() {
            if i > 0 {
                out.push_str(&format!(" {rel} "));
            }
            out.push_str(s);
        }
    }
    format!("$$\n{out}\n$$")
}

/// The Markdown of one block.
pub(crate) fn block(
    derived: &[Derived],
    text: &str,
    lets: &BTreeSet<String>,
    legend: &Legend,
    lang: Lang,
) -> String {
    let mut parts = Vec::new();
    for d in derived {
        match d {
            Derived::With(values) => {
                let plain = Notation {
                    text,
                    lets,
                    subs: &[],
                    specials: &[],
                    legend: None,
                };
                let shown: Vec<String> = values
                    .iter()
                    .map(|(n, v)| format!("${} = {}$", name_tex(n), plain.tex(v).0))
                    .collect();
                parts.push(
                    Words::new(Msg::LessonWith)
                        .with("values", shown.join(", "))
                        .say(lang),
                );
            }
            Derived::Formula(f) => parts.push(formula(f, text, lets, legend)),
        }
    }
    parts.join("\n\n")
}

/// Every expression a block prints, for the page's legend.
pub(crate) fn printed<'a>(derived: &'a [Derived], out: &mut Vec<&'a Expr>) {
    for d in derived {
        if let Derived::Formula(f) = d {
            out.extend(f.result.entries());
            for v in f.factors.iter().flatten() {
                out.extend(v.shown.entries());
            }
        }
    }
}

#[cfg(test)]
mod tests {
    use super::*;

    #[test]
    fn matrices_are_one_row_a_line() {
        let m = bmatrix(&[vec!["a".into(), "b".into()], vec!["c".into(), "d".into()]]);
        assert_eq!(m, "\\begin{bmatrix}\na & b \\\\\nc & d\n\\end{bmatrix}");
    }

    #[test]
    fn numbers_are_printed_as_written() {
        // (as written, as printed)
        let cases = [
            ("0.8", "0.8"),
            ("30deg", "30^{\\circ}"),
            ("45°", "45^{\\circ}"),
            ("1.2rad", "1.2\\,\\mathrm{rad}"),
            ("1e-3", "1 \\cdot 10^{-3}"),
            ("2e1deg", "\\left(2 \\cdot 10^{1}\\right)^{\\circ}"),
            (
                "1.5E+2rad",
                "\\left(1.5 \\cdot 10^{2}\\right)\\,\\mathrm{rad}",
            ),
            ("0.4318", "0.4318"),
        ];
        for (text, want) in cases {
            assert_eq!(number(text), want, "{text}");
        }
    }
}
