//! What the question templates of the kinds share: the problem file a template writes
//! ([`Draft`]) and the helpers that write its TOML and its statement's LaTeX. Each kind's
//! templates (its `practice.rs`) draw a problem file from parameter ranges that keep the hand
//! arithmetic clean (the special angles 0°, 30°, 45°, 60°, 90° … and small whole numbers or
//! one decimal), with its statement as an exam writes it.
//!
//! A template only writes the problem; the engine solves and verifies it, and its `results`
//! are the answer. Nothing here computes an answer.

use serde_json::Value;

use crate::algebra::lower;
use crate::print::latex::{Notation, latex};
use crate::print::legend::Legend;
use crate::print::sympy::sympy;

/// A question's problem file before it is solved.
#[derive(Clone, Debug)]
pub(crate) struct Draft {
    pub(crate) title: String,
    pub(crate) kind: &'static str,
    /// Markdown with inline and display math, as a problem's statement is written.
    pub(crate) statement: String,
    /// The kind's own keys (the TOML after the header).
    pub(crate) body: String,
}

impl Draft {
    /// The problem file's text.
    pub(crate) fn toml(&self) -> String {
        format!(
            "title = {}\nkind = {}\nstatement = {}\n\n{}",
            toml_str(&self.title),
            toml_str(self.kind),
            toml_str(&self.statement),
            self.body
        )
    }
}

/// A TOML basic string.
pub(crate) fn toml_str(s: &str) -> String {
    let mut out = String::with_capacity(s.len() + 2);
    out.push('"');
    for c in s.chars() {
        match c {
            '"' => out.push_str("\\\""),
            '\\' => out.push_str("\\\\"),
            '\n' => out.push_str("\\n"),
            '\t' => out.push_str("\\t"),
            c if c.is_control() => out.push_str(&format!("\\u{:04X}", c as u32)),
            c => out.push(c),
        }
    }
    out.push('"');
    out
}

/// A TOML array of strings.
pub(crate) fn toml_list<S: AsRef<str>>(xs: &[S]) -> String {
    let items: Vec<String> = xs.iter().map(|x| toml_str(x.as_ref())).collect();
    format!("[{}]", items.join(", "))
}

/// An angle in degrees, as a problem file writes it.
pub(crate) fn deg(d: i32) -> String {
    format!("{d}deg")
}

/// An angle in degrees in LaTeX.
pub(crate) fn deg_tex(d: i32) -> String {
    format!("{d}^{{\\circ}}")
}

/// A number of the input syntax (`2`, `-1.5`, `sqrt(3) + 1`) in LaTeX, as the pages print it.
pub(crate) fn tex(value: &str) -> String {
    match lower::printed_value(value) {
        Ok(e) => latex(&e, Notation::Full, &Legend::default()),
        Err(_) => value.to_string(),
    }
}

/// A row vector written as a column in a sentence: `\begin{bmatrix} 2 & 4 & 6 \end{bmatrix}^{T}`.
pub(crate) fn column_tex<S: AsRef<str>>(xs: &[S]) -> String {
    let items: Vec<String> = xs.iter().map(|x| tex(x.as_ref())).collect();
    format!(
        "\\begin{{bmatrix}} {} \\end{{bmatrix}}^{{T}}",
        items.join(" & ")
    )
}

/// A matrix as display math, one row a line.
pub(crate) fn matrix_tex<S: AsRef<str>>(name: Option<&str>, rows: &[Vec<S>]) -> String {
    matrix_tex_by(name, rows, tex)
}

/// A matrix as display math, one row a line, each entry written by `entry`.
pub(crate) fn matrix_tex_by<S: AsRef<str>>(
    name: Option<&str>,
    rows: &[Vec<S>],
    entry: fn(&str) -> String,
) -> String {
    let mut out = String::from("$$\n");
    if let Some(n) = name {
        out.push_str(n);
        out.push_str(" = ");
    }
    out.push_str("\\begin{bmatrix}\n");
    for (i, r) in rows.iter().enumerate() {
        let cells: Vec<String> = r.iter().map(|c| entry(c.as_ref())).collect();
        out.push_str(&cells.join(" & "));
        if i + 1 < rows.len() {
            out.push_str(" \\\\");
        }
        out.push('\n');
    }
    out.push_str("\\end{bmatrix}\n$$");
    out
}

/// The exact value of an expression of the input syntax, as SymPy text (`sqrt(3) + 1`).
pub(crate) fn exact(src: &str) -> String {
    let e = lower::value(src).expect("a template writes valid expressions");
    let p = e.expand().expect("a template's numbers are small");
    sympy(&crate::algebra::expr::Expr::from_poly(&p))
}

/// A part of a result as the JSON `results` print it (`null` where it does not print).
pub(crate) fn printed<T: serde::Serialize>(v: &T) -> Value {
    serde_json::to_value(v).unwrap_or(Value::Null)
}

/// A point's coordinates as the JSON `results` print them (SymPy texts).
pub(crate) fn coords(p: &crate::solution::present::LabelledPoint) -> Value {
    Value::Array(p.coords.iter().map(|e| Value::String(sympy(e))).collect())
}

/// The link lengths of the arms' questions.
pub(crate) const LENGTHS: &[&str] = &["1", "2", "3", "0.5", "1.5"];

#[cfg(test)]
mod tests {
    use super::*;

    #[test]
    fn toml_strings_escape_what_toml_needs() {
        assert_eq!(toml_str("a \"b\" \\c\nd"), "\"a \\\"b\\\" \\\\c\\nd\"");
        let v: toml::Value =
            toml::from_str(&format!("x = {}", toml_str("$\\lbrace 1 \\rbrace$\n"))).unwrap();
        assert_eq!(v["x"].as_str(), Some("$\\lbrace 1 \\rbrace$\n"));
    }

    #[test]
    fn exact_values_are_simplified() {
        assert_eq!(exact("2*cos(60deg) + cos(90deg)"), "1");
        assert_eq!(exact("2*sin(60deg)"), "sqrt(3)");
    }
}
