//! The answer forms of a motion in time: a polynomial's `coefficients` (one list, or one list a
//! segment) and `position`, q(t) as an expression in `t` (one, or one a segment), read into
//! the entries a matrix answer has.

use std::ops::Range;

use toml::Spanned;

use super::verdict::{Entry, OneOrList};
use crate::problem::diag::{Diagnostic, Source};

/// The entries of an answer, its shape (rows, columns) and the span of the whole.
pub(super) type Read = ((Vec<Entry>, (usize, usize)), Range<usize>);

fn entry(text: &str, span: Range<usize>, field: String, at: [usize; 2]) -> Entry {
    Entry {
        text: text.to_string(),
        span,
        field,
        at,
    }
}

/// `coefficients = ["a0", "a1", …]` (one row) or `[["a0", …], ["b0", …]]` (a row a segment).
pub(super) fn coefficients(
    src: &Source,
    v: Spanned<Vec<Spanned<OneOrList>>>,
) -> Result<Read, Diagnostic> {
    let whole = v.span();
    let items = v.into_inner();
    let nested = matches!(
        items.first().map(Spanned::get_ref),
        Some(OneOrList::List(_))
    );
    let mut out = Vec::new();
    let mut cols = None;
    for (i, item) in items.iter().enumerate() {
        match (item.get_ref(), nested) {
            (OneOrList::One(s), false) => out.push(entry(
                s,
                item.span(),
                format!("coefficients[{}]", i + 1),
                [1, i + 1],
            )),
            (OneOrList::List(row), true) => {
                if *cols.get_or_insert(row.len()) != row.len() {
                    return Err(src
                        .error(
                            item.span(),
                            format!(
                                "segment {} has {} coefficients, segment 1 has {}",
                                i + 1,
                                row.len(),
                                cols.unwrap_or(0)
                            ),
                        )
                        .field(format!("coefficients[{}]", i + 1))
                        .expected("one list of equal length a segment"));
                }
                for (j, e) in row.iter().enumerate() {
                    out.push(entry(
                        e.get_ref(),
                        e.span(),
                        format!("coefficients[{}][{}]", i + 1, j + 1),
                        [i + 1, j + 1],
                    ));
                }
            }
            _ => {
                return Err(src
                    .error(item.span(), "the coefficients mix strings and lists")
                    .field(format!("coefficients[{}]", i + 1))
                    .expected("coefficients = [\"a0\", \"a1\", …] for one polynomial, or [[\"a0\", …], [\"b0\", …]] one list a segment"));
            }
        }
    }
    let shape = if nested {
        (items.len(), cols.unwrap_or(0))
    } else {
        (1, items.len())
    };
    Ok(((out, shape), whole))
}

/// `position = "…"` (q(t) in t) or `["…", "…"]` (one a segment).
pub(super) fn position(v: Spanned<OneOrList>) -> Read {
    let whole = v.span();
    let out = match v.into_inner() {
        OneOrList::One(s) => vec![entry(&s, whole.clone(), "position".into(), [1, 1])],
        OneOrList::List(xs) => (xs.iter().enumerate())
            .map(|(i, e)| {
                entry(
                    e.get_ref(),
                    e.span(),
                    format!("position[{}]", i + 1),
                    [i + 1, 1],
                )
            })
            .collect(),
    };
    let n = out.len();
    ((out, (n, 1)), whole)
}
