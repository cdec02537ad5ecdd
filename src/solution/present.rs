//! Helpers the transformation kinds share to write up a solution: numbers as the notes write
//! them (exact decimals such as 0.8 and 3.6 stay decimals), coordinate columns, JSON forms of
//! results, and the exact and numeric checks that fill a [`Verification`].

use nalgebra::DMatrix;
use serde_json::{Value, json};

use crate::algebra::expr::Expr;
use crate::algebra::matrix::Matrix;
use crate::algebra::poly::Poly;
use crate::algebra::symbol::Symbol;
use crate::kinematics::numeric::difference;
use crate::print::latex::{Legend, Notation, latex};
use crate::print::sympy::sympy;
use crate::solution::words::{Msg, Words};
use crate::solution::{Block, Step, bmatrix};
use crate::verify::{
    SAMPLES, Sampler, TOLERANCE, Verification, VerifyError, lookup, sample_values,
};

/// An expression in the notes' notation; a rational number with a short exact decimal is
/// written as that decimal (0.8, −0.2), as the notes do.
pub fn tex(e: &Expr, legend: &Legend) -> String {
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
pub fn matrix(m: &Matrix<Expr>, legend: &Legend) -> String {
    bmatrix(&m.map(|e| tex(e, legend)).to_rows())
}

/// A column of entries.
pub fn column(v: &[Expr], legend: &Legend) -> String {
    let rows: Vec<Vec<String>> = v.iter().map(|e| vec![tex(e, legend)]).collect();
    bmatrix(&rows)
}

/// A point as (x, y) or (x, y, z).
pub fn point(v: &[Expr], legend: &Legend) -> String {
    let parts: Vec<String> = v.iter().map(|e| tex(e, legend)).collect();
    format!("({})", parts.join(", "))
}

/// A number at three decimals, trailing zeros dropped: 13.464, 0.5, −6.
pub fn decimal(x: f64) -> String {
    let s = format!("{x:.3}");
    let s = s.trim_end_matches('0').trim_end_matches('.');
    if s == "-0" { "0".into() } else { s.to_string() }
}

/// The approximate value of a numeric expression that is not already a short decimal.
pub fn approx(e: &Expr) -> Option<String> {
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
pub fn approx_point(v: &[Expr]) -> Option<String> {
    if v.iter().all(|e| approx(e).is_none()) || v.iter().any(|e| !e.symbols().is_empty()) {
        return None;
    }
    let parts: Vec<String> = v.iter().map(|e| decimal(e.eval(&|_| f64::NAN))).collect();
    Some(format!("\\approx ({})", parts.join(", ")))
}

/// The matrix at three decimals, if it is numeric and some entry is not a short decimal.
pub fn approx_matrix(m: &Matrix<Expr>) -> Option<String> {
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
pub fn expr_json(e: &Expr) -> Value {
    json!(sympy(e))
}

/// The value of an expression in JSON: a number if it has no symbol, else null.
pub fn value_json(e: &Expr) -> Value {
    if e.symbols().is_empty() {
        // Twelve decimals, so the JSON does not depend on the platform's last bits.
        json!(crate::kinds::ik_steps::round12(e.eval(&|_| f64::NAN)))
    } else {
        Value::Null
    }
}

/// Writes a matrix in JSON as rows of SymPy strings (for `#[serde(serialize_with)]`).
pub fn ser_matrix<S: serde::Serializer>(m: &Matrix<Expr>, s: S) -> Result<S::Ok, S::Error> {
    serde::Serialize::serialize(&matrix_json(m), s)
}

/// Writes a matrix in JSON as rows of SymPy strings, or null if there is none.
pub fn ser_opt_matrix<S: serde::Serializer>(
    m: &Option<Matrix<Expr>>,
    s: S,
) -> Result<S::Ok, S::Error> {
    serde::Serialize::serialize(&m.as_ref().map(matrix_json), s)
}

/// Writes a matrix's values in JSON, or null if it has symbols.
pub fn ser_matrix_values<S: serde::Serializer>(m: &Matrix<Expr>, s: S) -> Result<S::Ok, S::Error> {
    serde::Serialize::serialize(&matrix_values(m), s)
}

/// A labelled point (or vector) of a result; in JSON as [`point_json`] writes it.
#[derive(Clone, Debug)]
pub struct LabelledPoint {
    pub label: String,
    pub coords: Vec<Expr>,
}

impl LabelledPoint {
    pub fn new(label: impl Into<String>, coords: &[Expr]) -> LabelledPoint {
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
pub fn matrix_json(m: &Matrix<Expr>) -> Value {
    Value::Array(
        m.to_rows()
            .iter()
            .map(|r| Value::Array(r.iter().map(expr_json).collect()))
            .collect(),
    )
}

/// A matrix's values, or null if it has symbols.
pub fn matrix_values(m: &Matrix<Expr>) -> Value {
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
pub fn point_json(label: &str, v: &[Expr]) -> Value {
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

/// Exact check: two canonical matrices are identical. Returns (entries, terms) compared.
pub fn same(got: &Matrix<Poly>, want: &Matrix<Poly>) -> Result<(usize, usize), VerifyError> {
    let mut terms = 0;
    for i in 0..want.rows() {
        for j in 0..want.cols() {
            if got.shape() != want.shape() || got.get(i, j) != want.get(i, j) {
                return Err(VerifyError::Exact {
                    row: i + 1,
                    col: j + 1,
                });
            }
            terms += want.get(i, j).len();
        }
    }
    Ok((want.rows() * want.cols(), terms))
}

/// Values of the symbols at one sample.
pub type Values<'a> = &'a dyn Fn(&Symbol) -> f64;

/// Pairs (exact result evaluated, independent numeric result) to compare.
pub type Pairs = Vec<(DMatrix<f64>, DMatrix<f64>)>;

/// A running tally of exact comparisons.
#[derive(Default)]
pub struct Tally {
    pub entries: usize,
    pub terms: usize,
}

impl Tally {
    /// Compares a textbook form with a canonical form computed on another path.
    pub fn closed(
        &mut self,
        closed: &Matrix<Expr>,
        canonical: &Matrix<Poly>,
    ) -> Result<(), VerifyError> {
        let (e, t) = crate::verify::exact(closed, canonical)?;
        self.entries += e;
        self.terms += t;
        Ok(())
    }

    /// Compares two canonical forms.
    pub fn same(&mut self, got: &Matrix<Poly>, want: &Matrix<Poly>) -> Result<(), VerifyError> {
        let (e, t) = same(got, want)?;
        self.entries += e;
        self.terms += t;
        Ok(())
    }

    /// The numeric check: at sampled values of the symbols (one sample when there are none),
    /// every pair (exact result evaluated, independent nalgebra result) agrees to 1e-12.
    pub fn numeric(
        self,
        symbols: &[Symbol],
        angles: &[Symbol],
        pairs: &dyn Fn(Values) -> Pairs,
    ) -> Result<Verification, VerifyError> {
        let samples = if symbols.iter().all(|s| s.name() == "pi") {
            1
        } else {
            SAMPLES
        };
        let mut rng = Sampler::new(0x7472_616E_7366_6F72);
        let mut max_error: f64 = 0.0;
        for sample in 0..samples {
            let values = sample_values(symbols, angles, &mut rng);
            let value = lookup(&values);
            for (exact, numeric) in pairs(&value) {
                if exact.iter().chain(numeric.iter()).any(|x| x.is_infinite()) {
                    return Err(VerifyError::OutOfRange {
                        what: "a matrix".into(),
                        sample,
                    });
                }
                let (error, row, col) = if exact.shape() == numeric.shape() {
                    difference(&exact, &numeric)
                } else {
                    (f64::INFINITY, 0, 0)
                };
                if error > TOLERANCE {
                    return Err(VerifyError::Numeric {
                        row: row + 1,
                        col: col + 1,
                        sample,
                        error,
                    });
                }
                max_error = max_error.max(error);
            }
        }
        Ok(Verification {
            exact_entries: self.entries,
            canonical_terms: self.terms,
            numeric_samples: samples,
            tolerance: TOLERANCE,
            printed: 0,
            max_error,
        })
    }
}

/// The last step of every page: what was checked, exactly and numerically.
pub fn verification_step(v: &Verification, exact: Msg, numeric: Msg) -> Step {
    Step {
        heading: Words::new(Msg::Verification),
        blocks: vec![
            Block::Text(
                Words::new(exact)
                    .with("entries", v.exact_entries.to_string())
                    .with("terms", v.canonical_terms.to_string()),
            ),
            Block::Text(
                Words::new(numeric)
                    .with("samples", v.numeric_samples.to_string())
                    .with("tolerance", crate::verify::tolerance_tex(v.tolerance)),
            ),
        ],
    }
}

/// Every symbol of some expressions (`pi` included, which the sampler sets to π), and those
/// that occur inside a sine or cosine (sampled as angles).
pub fn symbols_of<'a>(exprs: impl IntoIterator<Item = &'a Expr>) -> (Vec<Symbol>, Vec<Symbol>) {
    let mut all = Vec::new();
    let mut angles = Vec::new();
    for e in exprs {
        all.extend(e.symbols());
        let mut forms = Vec::new();
        e.angle_forms(&mut forms);
        for f in forms {
            angles.extend(f.terms().iter().map(|(s, _)| s.clone()));
        }
    }
    angles.retain(|s| s.name() != "pi");
    for v in [&mut all, &mut angles] {
        v.sort();
        v.dedup();
    }
    (all, angles)
}
