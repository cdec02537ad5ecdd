//! Fields shared by the transformation kinds: coordinate vectors of a fixed dimension, point
//! labels, sample values for figures, and the check that a table carries only the keys its
//! operation accepts.

use std::collections::BTreeMap;

use toml::Spanned;

use crate::algebra::expr::Expr;
use crate::algebra::symbol::Symbol;
use crate::problem::diag::{Diagnostic, Source};
use crate::problem::value_field;

/// The most points a shape or a problem may list.
pub(crate) const MAX_POINTS: usize = 64;
/// The most operations, motions or rotations a problem may list.
pub(crate) const MAX_STEPS: usize = 32;

/// What a list of `N` expressions is, for its messages: "this has 3 coordinates, but a point
/// has 2".
#[derive(Clone, Copy, Debug)]
pub(crate) struct Entries {
    /// The thing: "a point", "a translation".
    pub(crate) what: &'static str,
    /// One entry and several: "coordinate", "coordinates".
    pub(crate) one: &'static str,
    pub(crate) many: &'static str,
    /// The entries' names, for the expected line: "x, y".
    pub(crate) names: &'static str,
}

impl Entries {
    pub(crate) const fn coords(what: &'static str, names: &'static str) -> Entries {
        Entries {
            what,
            one: "coordinate",
            many: "coordinates",
            names,
        }
    }
}

/// A vector of exactly `N` entries (coordinates, factors, coefficients), each an expression.
pub(crate) fn vector<const N: usize>(
    src: &Source,
    v: &Spanned<Vec<Spanned<String>>>,
    field: &str,
    kind: Entries,
) -> Result<[Expr; N], Diagnostic> {
    let items = v.get_ref();
    if items.len() != N {
        let unit = |n: usize| if n == 1 { kind.one } else { kind.many };
        return Err(src
            .error(
                v.span(),
                format!(
                    "this has {} {}, but {} has {N}",
                    items.len(),
                    unit(items.len()),
                    kind.what
                ),
            )
            .field(field)
            .expected(format!(
                "{N} {}, [{}], each a string",
                unit(N),
                kind.names
            ))
            .hint(if N == 2 {
                "2D problems take pairs [\"x\", \"y\"]; 3D frames take [\"x\", \"y\", \"z\"]"
            } else {
                "3D points and vectors take [\"x\", \"y\", \"z\"]; the homogeneous 1 is added for you"
            }));
    }
    let mut out = Vec::with_capacity(N);
    for (i, s) in items.iter().enumerate() {
        out.push(value_field(src, s, &format!("{field}[{}]", i + 1))?);
    }
    Ok(out
        .try_into()
        .unwrap_or_else(|_| unreachable!("length checked")))
}

/// A name for a point, a vector or a matrix (`noun` says which, for the message): a letter,
/// then letters or digits, at most 8 characters.
pub(crate) fn label(
    src: &Source,
    l: &Spanned<String>,
    field: &str,
    noun: &str,
) -> Result<String, Diagnostic> {
    let s = l.get_ref();
    let mut chars = s.chars();
    let ok = s.chars().count() <= 8
        && chars.next().is_some_and(|c| c.is_ascii_alphabetic())
        && chars.all(|c| c.is_ascii_alphanumeric());
    if ok {
        Ok(s.clone())
    } else {
        Err(src
            .error(l.span(), format!("`{s}` is not a valid {noun}"))
            .field(field)
            .expected(
                "an ASCII letter, then ASCII letters or digits, at most 8 characters: \"P\", \"A1\"",
            ))
    }
}

/// Keys of one table that its operation does not accept: the first is an error.
pub(crate) fn only<'a>(
    src: &Source,
    what: &str,
    allowed: &str,
    present: impl IntoIterator<Item = (&'a str, Option<std::ops::Range<usize>>)>,
    path: &dyn Fn(&str) -> String,
) -> Result<(), Diagnostic> {
    for (name, span) in present {
        if let Some(span) = span {
            return Err(src
                .error(span, format!("`{name}` does not apply to {what}"))
                .field(path(name))
                .expected(format!("for {what}: {allowed}"))
                .hint(format!("remove `{name}`, or check the operation's name")));
        }
    }
    Ok(())
}

/// A missing key of one table.
pub(crate) fn missing(
    src: &Source,
    span: std::ops::Range<usize>,
    what: &str,
    key: &str,
    field: String,
) -> Diagnostic {
    src.error(span, format!("{what} needs `{key}`"))
        .field(field)
        .expected(format!("`{key}` in this table"))
}

/// Sample values for drawing a symbolic problem: each symbol of the problem gets a number
/// (angles with a unit). Every symbol must have one, and no other may be named.
pub(crate) fn sample_values(
    src: &Source,
    values: &Spanned<BTreeMap<String, Spanned<String>>>,
    symbols: &[Symbol],
    angles: &[Symbol],
    field: &str,
) -> Result<Vec<(Symbol, f64)>, Diagnostic> {
    let mut out = Vec::new();
    for (name, v) in values.get_ref() {
        let sym = Symbol::new(name);
        let path = format!("{field}.{name}");
        if !symbols.contains(&sym) {
            return Err(src
                .error(
                    v.span(),
                    format!("`{name}` is not a symbol of this problem"),
                )
                .field(path)
                .expected(format!(
                    "values for: {}",
                    symbols
                        .iter()
                        .map(|s| s.name().to_string())
                        .collect::<Vec<_>>()
                        .join(", ")
                )));
        }
        let x = if angles.contains(&sym) {
            let f = crate::problem::angle_field(src, v, &path)?;
            f.is_constant().then(|| f.eval(&|_| f64::NAN))
        } else {
            let e = value_field(src, v, &path)?;
            e.symbols().is_empty().then(|| e.eval(&|_| f64::NAN))
        };
        let Some(x) = x.filter(|x| x.is_finite()) else {
            return Err(src
                .error(v.span(), "a sample value must be a number")
                .field(path)
                .expected(if angles.contains(&sym) {
                    "an angle such as \"60deg\""
                } else {
                    "a number such as \"2\" or \"1.5\""
                }));
        };
        out.push((sym, x));
    }
    if let Some(s) = symbols.iter().find(|s| !out.iter().any(|(t, _)| t == *s)) {
        return Err(src
            .error(values.span(), format!("no sample value for `{s}`"))
            .field(field)
            .expected("a value for every symbol of the problem"));
    }
    Ok(out)
}
