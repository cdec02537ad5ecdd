//! The `[values]` table of the kinds whose problems give numbers for their symbols
//! (ik-planar, ik-scara, ik-spatial): the exact numbers read, required and checked for use.

use std::collections::BTreeMap;
use std::ops::Range;

use toml::Spanned;

use crate::algebra::expr::Expr;
use crate::algebra::number::Number;
use crate::algebra::symbol::Symbol;
use crate::kinematics::ik::exact_value;
use crate::problem::diag::{Diagnostic, Source};
use crate::problem::value_field;

/// The numbers given under `[values]` for symbols, exact.
#[derive(Clone, Debug, Default)]
pub(crate) struct Values(pub Vec<(Symbol, Number)>);

impl Values {
    pub(crate) fn get(&self, s: &Symbol) -> Option<Number> {
        self.0.iter().find(|(t, _)| t == s).map(|(_, v)| v.clone())
    }

    /// The exact value of an expression, if it has one.
    pub(crate) fn exact(&self, e: &Expr) -> Option<Number> {
        exact_value(e, &|s| self.get(s))
    }

    /// The value of an expression in floating point (`pi` is π).
    pub(crate) fn float(&self, e: &Expr) -> f64 {
        e.eval(&|s| self.float_of(s))
    }

    pub(crate) fn float_of(&self, s: &Symbol) -> f64 {
        if s.name() == "pi" {
            return std::f64::consts::PI;
        }
        self.get(s).map_or(f64::NAN, |v| v.to_f64())
    }
}

/// Where each value under `[values]` was written.
pub(crate) type ValueSpans = Vec<(Symbol, Range<usize>)>;

/// Reads `[values]`: every entry a number (`"0.8"`, `"sqrt(2)/2"`), keyed by a symbol.
pub(crate) fn read_values(
    src: &Source,
    table: &Option<BTreeMap<String, Spanned<String>>>,
) -> Result<(Values, ValueSpans), Diagnostic> {
    let mut values = Vec::new();
    let mut spans = Vec::new();
    for (key, v) in table.iter().flatten() {
        let field = format!("values.{key}");
        if let Err(e) = crate::algebra::symbol::spelling(key) {
            return Err(src
                .error(v.span(), format!("the key `{key}`: {}", e.message))
                .field(field)
                .expected("a symbol name: an ASCII letter, then letters, digits or `_`")
                .hint(e.hint));
        }
        if !Symbol::is_identifier(key) {
            return Err(src
                .error(v.span(), format!("`{key}` is not a symbol name"))
                .field(field)
                .expected("a symbol name: an ASCII letter, then letters, digits or `_`")
                .hint("keys under [values] are the symbols of the lengths: L1 = \"1\""));
        }
        let e = value_field(src, v, &field)?;
        let Expr::Num(n) = e else {
            return Err(src
                .error(v.span(), format!("the value of `{key}` is not a number"))
                .field(field)
                .expected("a number such as \"0.8\" or \"sqrt(2)/2\"")
                .hint("values are numbers; symbols belong in the fields that use them"));
        };
        values.push((Symbol::new(key), n));
        spans.push((Symbol::new(key), v.span()));
    }
    Ok((Values(values), spans))
}

/// Checks that every symbol of `e` has a value (`pi` needs none).
pub(crate) fn require_values(
    src: &Source,
    e: &Expr,
    at: &Spanned<String>,
    field: &str,
    values: &Values,
) -> Result<(), Diagnostic> {
    for s in e.symbols() {
        if s.name() != "pi" && values.get(&s).is_none() {
            return Err(src
                .error(at.span(), format!("no value for `{s}`"))
                .field(field)
                .expected(format!("a number for `{s}` under [values]"))
                .hint(format!("add `{s} = \"1\"` (its length) under [values]")));
        }
    }
    Ok(())
}

/// Checks that a length is positive (exactly when it can be decided exactly). A length that
/// is one symbol is reported at its value under `[values]`, where the fix goes.
pub(crate) fn require_positive(
    src: &Source,
    e: &Expr,
    at: &Spanned<String>,
    field: &str,
    values: &Values,
    value_spans: &[(Symbol, Range<usize>)],
) -> Result<(), Diagnostic> {
    let positive = match values.exact(e) {
        Some(n) => n.signum() == std::cmp::Ordering::Greater,
        None => values.float(e) > 0.0,
    };
    if positive {
        return Ok(());
    }
    let shown = values.exact(e).map_or_else(
        || crate::print::numbers::trimmed(values.float(e), 6),
        |n| {
            n.as_rational()
                .and_then(|q| crate::algebra::angle::short_decimal(&q))
                .unwrap_or_else(|| n.to_string())
        },
    );
    let (span, field) = match e {
        Expr::Param(s) => match value_spans.iter().find(|(t, _)| t == s) {
            Some((_, span)) => (span.clone(), format!("values.{s}")),
            None => (at.span(), field.to_string()),
        },
        _ => (at.span(), field.to_string()),
    };
    let what = match e {
        Expr::Param(s) => format!("the length `{s}` is {shown}"),
        _ => format!("the length is {shown}"),
    };
    Err(src
        .error(span, format!("{what}; a link length must be positive"))
        .field(field)
        .expected("a positive length")
        .hint("lengths are distances between joint axes: write the magnitude, e.g. \"0.8\""))
}

/// Refuses values that nothing uses (a typo in a key would otherwise pass silently).
pub(crate) fn refuse_unused(
    src: &Source,
    spans: &[(Symbol, Range<usize>)],
    used: &[Symbol],
) -> Result<(), Diagnostic> {
    if let Some((s, span)) = spans.iter().find(|(s, _)| !used.contains(s)) {
        let names: Vec<String> = used.iter().map(|u| format!("`{u}`")).collect();
        return Err(src
            .error(span.clone(), format!("`{s}` has a value but is not used"))
            .field(format!("values.{s}"))
            .expected(if names.is_empty() {
                "no [values]: every length is a number".to_string()
            } else {
                format!("values for the symbols used: {}", names.join(", "))
            })
            .hint("check the spelling of the key, or remove it"));
    }
    Ok(())
}
