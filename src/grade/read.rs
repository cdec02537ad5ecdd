//! Reading an answer's entries: the names a problem allows, each entry's formula within its
//! budget, and where in the file a word stands.

use super::half::HalfAngles;
use super::verdict::Entry;
use crate::algebra::angle::AngleForm;
use crate::algebra::expr::Expr;
use crate::algebra::parse::ExprError;
use crate::algebra::poly::{Limit, Poly};
use crate::algebra::symbol::Symbol;
use crate::kinds::kind::PageNames;
use crate::problem::diag::{Diagnostic, Source, nearest};
use std::collections::BTreeMap;
use std::ops::Range;

/// The names an answer may use: the problem's symbols, and the abbreviations of its page.
pub(super) struct Names {
    pub(super) symbols: Vec<Symbol>,
    /// Abbreviation → meaning, from the page's legend.
    pub(super) legend: BTreeMap<String, Expr>,
    /// The legend of the result's expressions (for kinds whose results carry none).
    pub(super) built: crate::print::latex::Legend,
    /// The angle symbols by label (`1` → θ1), for c1, s23, C124 written out.
    pub(super) by_label: BTreeMap<String, Symbol>,
}

impl Names {
    pub(super) fn new<'a>(
        page: &PageNames,
        right: impl Iterator<Item = &'a Expr> + Clone,
    ) -> Names {
        let mut symbols: Vec<Symbol> = right.clone().flat_map(Expr::symbols).collect();
        symbols.extend(page.variables.iter().map(|v| Symbol::new(v)));
        symbols.sort();
        symbols.dedup();
        let mut legend = BTreeMap::new();
        for (k, v) in &page.abbreviations {
            if let Ok(e) = crate::algebra::lower::printed_value(v) {
                legend.insert(k.clone(), e);
            }
        }
        let exprs: Vec<Expr> = right.clone().cloned().collect();
        let built = crate::print::latex::Legend::for_exprs(exprs.iter());
        let mut forms = Vec::new();
        for e in right {
            e.angle_forms(&mut forms);
        }
        let mut by_label = BTreeMap::new();
        for f in &forms {
            for (s, _) in f.terms() {
                by_label.insert(s.label(), s.clone());
            }
        }
        for s in &symbols {
            let (letters, digits) = s.split();
            if !digits.is_empty() && matches!(letters, "theta" | "q") {
                by_label.entry(s.label()).or_insert_with(|| s.clone());
            }
        }
        Names {
            symbols,
            legend,
            built,
            by_label,
        }
    }

    /// What an unknown name stands for, if it is an abbreviation of the page.
    pub(super) fn abbreviation(&self, name: &str) -> Option<Expr> {
        if let Some(e) = self.legend.get(name) {
            return Some(e.clone());
        }
        let mut chars = name.chars();
        let letter = chars.next()?;
        let rest: String = chars.collect();
        if !matches!(letter, 'c' | 's' | 'C' | 'S') || rest.is_empty() {
            return None;
        }
        if let Some(e) = self.built.meaning_of(&format!("{letter}_{{{rest}}}")) {
            return Some(e.clone());
        }
        // c<labels>: cos of the sum of those joint angles (labels of one character).
        if !rest.chars().all(|c| c.is_ascii_digit()) {
            return None;
        }
        let mut terms = Vec::new();
        for c in rest.chars() {
            terms.push((self.by_label.get(&c.to_string())?.clone(), 1));
        }
        let f = AngleForm::of_symbols(terms);
        Some(if letter.eq_ignore_ascii_case(&'c') {
            Expr::cos(&f)
        } else {
            Expr::sin(&f)
        })
    }
}

/// A value and its canonical form, expanded once (None: too large to expand, so that nothing
/// equals it exactly).
pub(super) struct Valued {
    pub(super) value: Expr,
    pub(super) exact: Option<Poly>,
}

impl Valued {
    /// A result's value read for an answer's half angles ([`HalfAngles::valued`]): `None`
    /// where its expansion runs past the answer's budget.
    pub(super) fn for_answer(value: &Expr, half: &HalfAngles) -> Option<Valued> {
        half.valued(value)
            .map(|(value, exact)| Valued { value, exact })
    }
}

/// Reads one entry of the answer: parsed, its names checked as written (before anything
/// cancels), located on error, abbreviations expanded, its fractions of angles made whole
/// ([`HalfAngles`]), and expanded to its canonical form.
pub(super) fn read_entry(
    src: &Source,
    e: &Entry,
    names: &Names,
    half: &HalfAngles,
) -> Result<Valued, Diagnostic> {
    let inner = inner_offset(src, e);
    let located = |x: ExprError| {
        let span = match inner {
            Some(o) => o + x.span.start..o + x.span.end,
            None => e.span.clone(),
        };
        src.error(span, x.message)
            .field(&e.field)
            .expected("an expression in the problem files' syntax: \"c1*c2 - s1*s2\", \"cos(theta1 + theta2)\", \"sqrt(3)/2\"")
            .maybe_hint(x.hint)
    };
    let ast = crate::algebra::parse::parse(&e.text).map_err(located)?;
    let mut written: Vec<(Symbol, Range<usize>)> = Vec::new();
    ast.symbols(&mut |name, span| {
        let s = Symbol::new(name);
        if !written.iter().any(|(w, _)| *w == s) {
            written.push((s, span.clone()));
        }
    });
    let mut meanings: Vec<(Symbol, Expr)> = Vec::new();
    for (s, at) in written {
        if names.symbols.contains(&s) {
            continue;
        }
        match names.abbreviation(s.name()) {
            Some(m) => meanings.push((s, m)),
            None => {
                let span = inner.map_or_else(|| e.span.clone(), |o| o + at.start..o + at.end);
                let known: Vec<&str> = names.symbols.iter().map(Symbol::name).collect();
                let hint = match nearest(s.name(), &known) {
                    Some(n) => format!("did you mean `{n}`?"),
                    None => "abbreviations are written as the page writes them: c1, s1, C12, S124"
                        .into(),
                };
                return Err(src
                    .error(
                        span,
                        format!(
                            "unknown symbol `{}`: the problem has no such symbol",
                            s.name()
                        ),
                    )
                    .field(&e.field)
                    .expected(format!(
                        "the problem's symbols ({}) or the page's abbreviations (c1, s1, C12, …)",
                        known.join(", ")
                    ))
                    .hint(hint));
            }
        }
    }
    let parsed = crate::algebra::lower::lower_value(&half.ast(&ast)).map_err(located)?;
    let value = half.expr(&substitute(&parsed, &meanings));
    match value.expand() {
        Ok(exact) => Ok(Valued {
            value,
            exact: Some(exact),
        }),
        Err(t) => {
            let d = src
                .error(
                    e.span.clone(),
                    format!("the expression is too large to compare exactly: {t}"),
                )
                .field(&e.field);
            Err(match t.limit {
                Limit::Budget(spent) => d
                    .expected(format!(
                        "entries that together take at most {} term operations to expand",
                        spent.limit
                    ))
                    .hint("the budget is for all the entries of the answer together (the guide, Budgets and limits): write them in a shorter form"),
                _ => d.hint("write the entry in a shorter form"),
            })
        }
    }
}

/// The byte offset of a string value's first character, when the file holds it as written
/// (a basic or literal string without escapes).
pub(super) fn inner_offset(src: &Source, e: &Entry) -> Option<usize> {
    let raw = src.text.get(e.span.clone())?;
    let body = raw.get(1..raw.len().checked_sub(1)?)?;
    (body == e.text).then_some(e.span.start + 1)
}

/// The first place of `word` in `text` as a whole word.
pub(super) fn word_at(text: &str, word: &str) -> Option<Range<usize>> {
    let is_word = |c: char| c.is_alphanumeric() || c == '_';
    let mut from = 0;
    while let Some(i) = text[from..].find(word) {
        let (s, t) = (from + i, from + i + word.len());
        let before = text[..s].chars().next_back().is_none_or(|c| !is_word(c));
        let after = text[t..].chars().next().is_none_or(|c| !is_word(c));
        if before && after {
            return Some(s..t);
        }
        from = t;
    }
    None
}

pub(super) fn substitute(e: &Expr, m: &[(Symbol, Expr)]) -> Expr {
    if m.is_empty() {
        return e.clone();
    }
    match e {
        Expr::Param(s) => m
            .iter()
            .find(|(p, _)| p == s)
            .map_or_else(|| e.clone(), |(_, v)| v.clone()),
        Expr::Num(_) | Expr::Cos(_) | Expr::Sin(_) => e.clone(),
        Expr::Pow(b, k) => Expr::Pow(Box::new(substitute(b, m)), *k),
        Expr::Mul(fs) => Expr::Mul(fs.iter().map(|f| substitute(f, m)).collect()),
        Expr::Add(ts) => Expr::Add(ts.iter().map(|t| substitute(t, m)).collect()),
    }
}
