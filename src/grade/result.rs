//! The result an answer is graded against: the problem's printed form of each entry read
//! back, the target of an answer key, and a shape that does not fit.

use crate::algebra::expr::Expr;
use crate::problem::diag::{Diagnostic, Source};
use serde_json::{Map, Value};
use std::ops::Range;

/// An answer whose shape is not the result's.
pub(super) fn wrong_shape(
    src: &Source,
    whole: Range<usize>,
    key: &str,
    shape: (usize, usize),
    tshape: (usize, usize),
) -> Diagnostic {
    src.error(
        whole,
        format!(
            "the answer is {}×{}; the result is {}×{}",
            shape.0, shape.1, tshape.0, tshape.1
        ),
    )
    .field(key)
    .expected(format!("{} rows of {} entries", tshape.0, tshape.1))
}

/// A printed result (SymPy text) read back (every printed result reads back: the audit of
/// `solve` proves it; a text that does not is an expression nothing equals).
pub(super) fn read_printed(s: &str) -> Option<Expr> {
    crate::algebra::lower::printed_value(s).ok()
}

/// The result an answer key is graded against, as rows of SymPy strings.
pub(super) fn target_of(
    kind: &str,
    key: &str,
    r: &Map<String, Value>,
) -> Result<Vec<Vec<String>>, String> {
    let strings = |v: &Value| -> Option<Vec<Vec<String>>> {
        v.as_array()?
            .iter()
            .map(|row| {
                row.as_array()?
                    .iter()
                    .map(|e| e.as_str().map(str::to_string))
                    .collect()
            })
            .collect()
    };
    let column = |v: &Value| -> Option<Vec<Vec<String>>> {
        v.as_array()?
            .iter()
            .map(|e| Some(vec![e.as_str()?.to_string()]))
            .collect()
    };
    let field = |f: &str| r.get(f).and_then(strings);
    let none = |what: &str| format!("a {kind} problem has no {what} to grade");
    match key {
        "matrix" => {
            let f = match kind {
                "dh-forward" => "transform",
                "jacobian" => "jacobian",
                "matrix-product" => "product",
                "transform-2d" => "composite",
                "frames-3d" => "transform",
                "rotation-sequence" => "rotation",
                _ => return Err(none("matrix")),
            };
            field(f).ok_or_else(|| none("matrix"))
        }
        "inverse" => r
            .get("inverse")
            .and_then(strings)
            .ok_or_else(|| none("inverse (the problem does not ask for it)")),
        "value" => match kind {
            "jacobian" => r
                .get("determinant")
                .and_then(Value::as_str)
                .map(|s| vec![vec![s.to_string()]])
                .ok_or_else(|| none("determinant")),
            "matrix-product" => field("product")
                .filter(|m| m.len() == 1 && m[0].len() == 1)
                .ok_or_else(|| "the product is a matrix: answer with `matrix`".to_string()),
            _ => Err(none("scalar result")),
        },
        _ => match kind {
            "transform-2d" => {
                let images = r.get("images").and_then(Value::as_array);
                match images.map(Vec::as_slice) {
                    Some([one]) => one.get("coords").and_then(column),
                    _ => None,
                }
                .ok_or_else(|| "the problem maps more than one point: answer with `matrix`".into())
            }
            "frames-3d" => {
                let mut all = Vec::new();
                for k in ["points", "vectors"] {
                    if let Some(a) = r.get(k).and_then(Value::as_array) {
                        all.extend(a.iter());
                    }
                }
                match all.as_slice() {
                    [one] => one
                        .get("mapped")
                        .and_then(|m| m.get("coords"))
                        .and_then(column),
                    _ => None,
                }
                .ok_or_else(|| "the problem does not map exactly one point".into())
            }
            "dh-forward" => field("transform")
                .map(|t| t.iter().take(3).map(|row| vec![row[3].clone()]).collect())
                .ok_or_else(|| none("point")),
            _ => Err(none("point")),
        },
    }
}
