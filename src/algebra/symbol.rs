//! Symbols: parameters (`L11`, `d3`) and angles (`theta1`, `θ1`), one name each.
//!
//! Spellings are normalised so that `θ1`, `theta1` and `theta_1` are the same symbol, named
//! `theta1` (the SymPy name); symbols order naturally (`theta2` before `theta10`).

use std::cmp::Ordering;
use std::fmt;
use std::sync::Arc;

/// Greek letters by ASCII name and Unicode character.
const GREEK: &[(&str, char)] = &[
    ("alpha", 'α'),
    ("beta", 'β'),
    ("gamma", 'γ'),
    ("delta", 'δ'),
    ("epsilon", 'ε'),
    ("zeta", 'ζ'),
    ("eta", 'η'),
    ("theta", 'θ'),
    ("iota", 'ι'),
    ("kappa", 'κ'),
    ("lambda", 'λ'),
    ("mu", 'μ'),
    ("nu", 'ν'),
    ("xi", 'ξ'),
    ("rho", 'ρ'),
    ("sigma", 'σ'),
    ("tau", 'τ'),
    ("upsilon", 'υ'),
    ("phi", 'φ'),
    ("chi", 'χ'),
    ("psi", 'ψ'),
    ("omega", 'ω'),
];

/// A named symbol. Cheap to clone; compares by natural order of its name.
#[derive(Clone, PartialEq, Eq, Hash)]
pub struct Symbol(Arc<str>);

impl Symbol {
    /// The symbol for a spelling as written in an input (`θ_1`, `L_11`, `d3`).
    pub fn new(spelling: &str) -> Symbol {
        let mut name = String::with_capacity(spelling.len());
        for ch in spelling.chars() {
            match GREEK.iter().find(|(_, g)| *g == ch) {
                Some((ascii, _)) => name.push_str(ascii),
                None => name.push(ch),
            }
        }
        // An underscore before a trailing number is a subscript mark, not part of the name.
        if let Some(pos) = name.rfind('_') {
            let tail = &name[pos + 1..];
            if pos > 0 && !tail.is_empty() && tail.chars().all(|c| c.is_ascii_digit()) {
                name.remove(pos);
            }
        }
        Symbol(Arc::from(name))
    }

    pub fn name(&self) -> &str {
        &self.0
    }

    /// The name split into its stem and trailing digits: `theta12` → (`theta`, `12`).
    pub fn split(&self) -> (&str, &str) {
        let digits = self
            .0
            .chars()
            .rev()
            .take_while(|c| c.is_ascii_digit())
            .count();
        let cut = self.0.len() - digits;
        (&self.0[..cut], &self.0[cut..])
    }

    /// LaTeX: `theta1` → `\theta_{1}`, `L11` → `L_{11}`, `d3` → `d_{3}`, `Lab` → `\mathit{Lab}`.
    pub fn latex(&self) -> String {
        let (stem, digits) = self.split();
        let stem_tex = if GREEK.iter().any(|(g, _)| *g == stem) {
            format!("\\{stem}")
        } else if stem.chars().count() == 1 {
            stem.to_string()
        } else {
            format!("\\mathit{{{stem}}}")
        };
        if digits.is_empty() {
            stem_tex
        } else {
            format!("{stem_tex}_{{{digits}}}")
        }
    }

    /// The label used in the compact notation: the trailing number (`theta12` → `12`), or
    /// the LaTeX name when there is none.
    pub fn label(&self) -> String {
        let (_, digits) = self.split();
        if digits.is_empty() {
            self.latex()
        } else {
            digits.to_string()
        }
    }

    /// The symbol's name is a valid identifier of the input syntax.
    pub fn is_identifier(spelling: &str) -> bool {
        let mut chars = spelling.chars();
        matches!(chars.next(), Some(c) if c.is_alphabetic())
            && chars.all(|c| c.is_alphanumeric() || c == '_')
    }
}

impl Ord for Symbol {
    fn cmp(&self, other: &Self) -> Ordering {
        let (a, da) = self.split();
        let (b, db) = other.split();
        a.cmp(b)
            .then_with(|| da.len().cmp(&db.len()))
            .then_with(|| da.cmp(db))
            .then_with(|| self.0.cmp(&other.0))
    }
}

impl PartialOrd for Symbol {
    fn partial_cmp(&self, other: &Self) -> Option<Ordering> {
        Some(self.cmp(other))
    }
}

impl fmt::Display for Symbol {
    fn fmt(&self, f: &mut fmt::Formatter<'_>) -> fmt::Result {
        f.write_str(&self.0)
    }
}

impl fmt::Debug for Symbol {
    fn fmt(&self, f: &mut fmt::Formatter<'_>) -> fmt::Result {
        f.write_str(&self.0)
    }
}

#[cfg(test)]
mod tests {
    use super::*;

    #[test]
    fn spellings_normalise() {
        let cases = [
            ("θ1", "theta1"),
            ("theta_1", "theta1"),
            ("L_11", "L11"),
            ("d3", "d3"),
            ("q_a", "q_a"),
        ];
        for (spelling, name) in cases {
            assert_eq!(Symbol::new(spelling).name(), name, "{spelling}");
        }
    }

    #[test]
    fn latex_and_labels() {
        let cases = [
            ("theta1", "\\theta_{1}", "1"),
            ("L11", "L_{11}", "11"),
            ("d3", "d_{3}", "3"),
            ("psi", "\\psi", "\\psi"),
            ("len", "\\mathit{len}", "\\mathit{len}"),
        ];
        for (name, tex, label) in cases {
            let s = Symbol::new(name);
            assert_eq!(s.latex(), tex);
            assert_eq!(s.label(), label);
        }
    }

    #[test]
    fn natural_order() {
        let mut v: Vec<Symbol> = ["theta10", "theta2", "L1", "d3", "theta1"]
            .iter()
            .map(|s| Symbol::new(s))
            .collect();
        v.sort();
        let names: Vec<&str> = v.iter().map(|s| s.name()).collect();
        assert_eq!(names, ["L1", "d3", "theta1", "theta2", "theta10"]);
    }
}
