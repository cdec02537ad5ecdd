//! Helpers the transformation kinds share to write up a solution: numbers as the notes write
//! them (exact decimals such as 0.8 and 3.6 stay decimals), coordinate columns, JSON forms of
//! results, and the verification step that states a [`Verification`].

use serde_json::{Value, json};

use crate::algebra::expr::Expr;
use crate::algebra::matrix::Matrix;
use crate::print::latex::{Legend, Notation, latex};
use crate::print::sympy::sympy;
use crate::solution::words::{Msg, Words};
use crate::solution::{Block, bmatrix};
use crate::verify::{Verification, tolerance_tex};

/// An expression in the notes' notation; a rational number with a short exact decimal is
/// written as that decimal (0.8, −0.2), as the notes do.
pub(crate) fn tex(e: &Expr, legend: &Legend) -> String {
    if let Expr::Num(n) = e
        && let Some(q) = n.as_rational()
        && !q.is_integer()
        && let Some(d) = crate::algebra::angle::short_decimal(&q)
    {
        return d;
    }
    latex(e, Notation::Compact, legend)
}

/// A matrix in the notes' notation.
pub(crate) fn matrix(m: &Matrix<Expr>, legend: &Legend) -> String {
    bmatrix(&m.map(|e| tex(e, legend)).to_rows())
}

/// A column of entries.
pub(crate) fn column(v: &[Expr], legend: &Legend) -> String {
    let rows: Vec<Vec<String>> = v.iter().map(|e| vec![tex(e, legend)]).collect();
    bmatrix(&rows)
}

/// A point as (x, y) or (x, y, z).
pub(crate) fn point(v: &[Expr], legend: &Legend) -> String {
    let parts: Vec<String> = v.iter().map(|e| tex(e, legend)).collect();
    format!("({})", parts.join(", "))
}

/// A number at three decimals, trailing zeros dropped: 13.464, 0.5, −6.
pub(crate) fn decimal(x: f64) -> String {
    crate::print::numbers::trimmed(x, 3)
}

/// The approximate value of a numeric expression that is not already a short decimal.
pub(crate) fn approx(e: &Expr) -> Option<String> {
    if !e.symbols().is_empty() {
        return None;
    }
    if let Expr::Num(n) = e
        && let Some(q) = n.as_rational()
        && (q.is_integer() || crate::algebra::angle::short_decimal(&q).is_some())
    {
        return None;
    }
    Some(decimal(e.eval(&|_| f64::NAN)))
}

/// The approximate point, if any coordinate needs one: ≈ (9, 1.804, 13.464).
pub(crate) fn approx_point(v: &[Expr]) -> Option<String> {
    if v.iter().all(|e| approx(e).is_none()) || v.iter().any(|e| !e.symbols().is_empty()) {
        return None;
    }
    let parts: Vec<String> = v.iter().map(|e| decimal(e.eval(&|_| f64::NAN))).collect();
    Some(format!("\\approx ({})", parts.join(", ")))
}

/// The matrix at three decimals, if it is numeric and some entry is not a short decimal.
pub(crate) fn approx_matrix(m: &Matrix<Expr>) -> Option<String> {
    if m.entries().all(|e| approx(e).is_none()) || m.entries().any(|e| !e.symbols().is_empty()) {
        return None;
    }
    let rows: Vec<Vec<String>> = m
        .to_rows()
        .iter()
        .map(|r| r.iter().map(|e| decimal(e.eval(&|_| f64::NAN))).collect())
        .collect();
    Some(bmatrix(&rows))
}

/// An expression in JSON: its SymPy string.
pub(crate) fn expr_json(e: &Expr) -> Value {
    json!(sympy(e))
}

/// The value of an expression in JSON: a number if it has no symbol, else null.
pub(crate) fn value_json(e: &Expr) -> Value {
    if e.symbols().is_empty() {
        // Twelve decimals, so the JSON does not depend on the platform's last bits.
        json!(crate::print::numbers::round12(e.eval(&|_| f64::NAN)))
    } else {
        Value::Null
    }
}

/// Writes a matrix in JSON as rows of SymPy strings (for `#[serde(serialize_with)]`).
pub(crate) fn ser_matrix<S: serde::Serializer>(m: &Matrix<Expr>, s: S) -> Result<S::Ok, S::Error> {
    serde::Serialize::serialize(&matrix_json(m), s)
}

/// Writes a matrix in JSON as rows of SymPy strings, or null if there is none.
pub(crate) fn ser_opt_matrix<S: serde::Serializer>(
    m: &Option<Matrix<Expr>>,
    s: S,
) -> Result<S::Ok, S::Error> {
    serde::Serialize::serialize(&m.as_ref().map(matrix_json), s)
}

/// Writes a matrix's values in JSON, or null if it has symbols.
pub(crate) fn ser_matrix_values<S: serde::Serializer>(
    m: &Matrix<Expr>,
    s: S,
) -> Result<S::Ok, S::Error> {
    serde::Serialize::serialize(&matrix_values(m), s)
}

/// A labelled point (or vector) of a result; in JSON as [`point_json`] writes it.
#[derive(Clone, Debug)]
pub(crate) struct LabelledPoint {
    pub(crate) label: String,
    pub(crate) coords: Vec<Expr>,
}

impl LabelledPoint {
    pub(crate) fn new(label: impl Into<String>, coords: &[Expr]) -> LabelledPoint {
        LabelledPoint {
            label: label.into(),
            coords: coords.to_vec(),
        }
    }
}

impl serde::Serialize for LabelledPoint {
    fn serialize<S: serde::Serializer>(&self, s: S) -> Result<S::Ok, S::Error> {
        serde::Serialize::serialize(&point_json(&self.label, &self.coords), s)
    }
}

/// A matrix as rows of SymPy strings.
pub(crate) fn matrix_json(m: &Matrix<Expr>) -> Value {
    Value::Array(
        m.to_rows()
            .iter()
            .map(|r| Value::Array(r.iter().map(expr_json).collect()))
            .collect(),
    )
}

/// A matrix's values, or null if it has symbols.
pub(crate) fn matrix_values(m: &Matrix<Expr>) -> Value {
    if m.entries().any(|e| !e.symbols().is_empty()) {
        return Value::Null;
    }
    Value::Array(
        m.to_rows()
            .iter()
            .map(|r| Value::Array(r.iter().map(value_json).collect()))
            .collect(),
    )
}

/// A labelled point in JSON: its coordinates as SymPy strings and, if numeric, as numbers.
pub(crate) fn point_json(label: &str, v: &[Expr]) -> Value {
    let value = if v.iter().all(|e| e.symbols().is_empty()) {
        Value::Array(v.iter().map(value_json).collect())
    } else {
        Value::Null
    };
    json!({
        "label": label,
        "coords": v.iter().map(expr_json).collect::<Vec<_>>(),
        "value": value,
    })
}

/// The verification of a page (the registry makes it the last step): what was checked,
/// exactly and numerically.
pub(crate) fn verification_blocks(v: &Verification, exact: Msg, numeric: Msg) -> Vec<Block> {
    vec![
        Block::Text(
            Words::new(exact)
                .with("entries", v.exact_entries.to_string())
                .with("terms", v.canonical_terms.to_string()),
        ),
        Block::Text(
            Words::new(numeric)
                .with("samples", v.numeric_samples.to_string())
                .with("tolerance", tolerance_tex(v.tolerance)),
        ),
    ]
}
