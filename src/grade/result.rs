//! The result an answer is graded against: the problem's printed form of each entry read
//! back, the target of an answer key, and a shape that does not fit.

use crate::algebra::expr::Expr;
use crate::kinds::Solved;
use crate::kinds::kind::AnswerKey;
use crate::problem::diag::{Diagnostic, Source};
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

/// A planar answer to a point in space: a point answered by (x, y) where the result is
/// (x, y, 0) is graded against (x, y), as a question about a planar arm asks for it. Any other
/// target is kept.
pub(super) fn planar(mut target: Vec<Vec<String>>, key: &str, rows: usize) -> Vec<Vec<String>> {
    let z_zero = target.get(2).is_some_and(|z| z.len() == 1 && z[0] == "0");
    if key == "point" && rows == 2 && target.len() == 3 && z_zero {
        target.truncate(2);
    }
    target
}

/// The result an answer key is graded against, as rows of SymPy strings: as the problem's
/// kind declares it, or none of a kind that is not graded.
pub(super) fn target_of(key: &str, r: &Solved) -> Result<Vec<Vec<String>>, String> {
    let k = match key {
        "matrix" => AnswerKey::Matrix,
        "inverse" => AnswerKey::Inverse,
        "value" => AnswerKey::Value,
        "torque" => AnswerKey::Torque,
        "gravity" => AnswerKey::Gravity,
        "coefficients" => AnswerKey::Coefficients,
        "position" => AnswerKey::Position,
        _ => AnswerKey::Point,
    };
    r.target(k)
}
