//! The legend of a document: the abbreviation (`c_{1}`, `C_{12}`, `S_{12-4}`) of each angle form
//! it uses, what each abbreviation stands for, and its definition in the input syntax. The LaTeX
//! printer ([`crate::print::latex`]) writes by it and prints its lines; the read-back
//! ([`crate::print::readback`]) reads by it.
//!
//! Names: the labels of the angles joined (`124` for θ1 + θ2 − θ4, with commas when a label has
//! more than one character: `C_{10,11}`). When two forms of one document would get the same
//! name, the forms with a minus get a signed name (`C_{12-4}`); forms with multiples or
//! constants are written in full.

use std::collections::BTreeMap;

use crate::algebra::angle::AngleForm;
use crate::algebra::expr::Expr;

/// The abbreviation of each angle form used in a document.
#[derive(Clone, Debug, Default)]
pub struct Legend {
    names: BTreeMap<AngleForm, String>,
    /// Each abbreviation as printed (`C_{12}`) and its definition in the input syntax.
    definitions: BTreeMap<String, (String, Expr)>,
}

impl Legend {
    /// Names every abbreviable angle form that occurs in the expressions.
    pub(crate) fn for_exprs<'a>(exprs: impl IntoIterator<Item = &'a Expr>) -> Legend {
        let mut forms = Vec::new();
        let mut symbols = std::collections::BTreeSet::new();
        for e in exprs {
            e.angle_forms(&mut forms);
            symbols.extend(e.symbols().iter().map(|s| s.latex()));
        }
        let mut by_base: BTreeMap<String, Vec<AngleForm>> = BTreeMap::new();
        for f in forms {
            if let Some(base) = base_name(&f, false) {
                by_base.entry(base).or_default().push(f);
            }
        }
        let mut names = BTreeMap::new();
        for (base, fs) in by_base {
            if fs.len() == 1 {
                names.insert(fs[0].clone(), base);
                continue;
            }
            for f in fs {
                if let Some(signed) = base_name(&f, true) {
                    names.insert(f, signed);
                }
            }
        }
        // Signed names could still meet (never with coefficients ±1); drop any duplicate.
        let mut seen = BTreeMap::new();
        names.retain(|f, n| seen.insert(n.clone(), f.clone()).is_none());
        // A symbol that prints like an abbreviation (a length named `c1`, `C12`) keeps its
        // name; the sine and cosine it would be confused with are written in full.
        names.retain(|f, n| {
            !abbreviations(f, n)
                .iter()
                .any(|a| symbols.contains(&a.latex))
        });
        let mut definitions = BTreeMap::new();
        for (f, n) in &names {
            for a in abbreviations(f, n) {
                definitions.insert(a.latex, (format!("{}({})", a.func, f.sympy()), a.meaning));
            }
        }
        Legend { names, definitions }
    }

    /// The definition, in the input syntax, of an abbreviation as printed (`C_{12}` →
    /// `cos(theta1 + theta2)`).
    pub(crate) fn definition_of(&self, tex: &str) -> Option<&str> {
        self.definitions.get(tex).map(|d| d.0.as_str())
    }

    /// What an abbreviation as printed stands for (`C_{12}` → cos(θ1 + θ2)); the legend's own
    /// lines, which say so on the page, are read back and proven separately.
    pub(crate) fn meaning_of(&self, tex: &str) -> Option<&Expr> {
        self.definitions.get(tex).map(|d| &d.1)
    }

    /// The subscript of a form, if it has an abbreviation.
    pub(crate) fn name(&self, f: &AngleForm) -> Option<&str> {
        self.names.get(f).map(String::as_str)
    }

    /// The named forms in document order (single angles first, then by form), each with its
    /// name and its two abbreviations.
    pub(super) fn named(&self) -> Vec<(&AngleForm, &str, [Abbreviation; 2])> {
        let mut v: Vec<(&AngleForm, &String)> = self.names.iter().collect();
        v.sort_by_key(|(f, _)| (f.terms().len(), (*f).clone()));
        v.into_iter()
            .map(|(f, n)| (f, n.as_str(), abbreviations(f, n)))
            .collect()
    }
}

/// One abbreviation of a named form: its function, its letter, how it is printed and what it
/// stands for.
pub(super) struct Abbreviation {
    pub(super) func: &'static str,
    pub(super) letter: &'static str,
    pub(super) latex: String,
    pub(super) meaning: Expr,
}

/// The cosine and sine abbreviations of a form named `n`: `c_{1}`, `s_{1}` for a single angle,
/// `C_{12}`, `S_{12}` for a sum.
fn abbreviations(f: &AngleForm, n: &str) -> [Abbreviation; 2] {
    let (c, s) = if f.terms().len() == 1 {
        ("c", "s")
    } else {
        ("C", "S")
    };
    [
        ("cos", c, Expr::Cos(f.clone())),
        ("sin", s, Expr::Sin(f.clone())),
    ]
    .map(|(func, letter, meaning)| Abbreviation {
        func,
        letter,
        latex: format!("{letter}_{{{n}}}"),
        meaning,
    })
}

/// The name of a form: labels joined, signed (`12-4`) if asked. `None` for forms that have a
/// constant or a multiple.
fn base_name(f: &AngleForm, signed: bool) -> Option<String> {
    if !f.is_constant_free() || f.terms().iter().any(|(_, n)| n.abs() != 1) || f.terms().is_empty()
    {
        return None;
    }
    let labels: Vec<String> = f.terms().iter().map(|(s, _)| s.label()).collect();
    let sep = if labels.iter().any(|l| l.chars().count() > 1) {
        ","
    } else {
        ""
    };
    let mut out = String::new();
    for (i, ((_, n), l)) in f.terms().iter().zip(&labels).enumerate() {
        if i > 0 {
            if signed && *n < 0 {
                out.push('-');
            } else {
                out.push_str(sep);
            }
        }
        out.push_str(l);
    }
    Some(out)
}
