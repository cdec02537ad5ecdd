//! The numeric confirmation of a graded answer: an answer's entry and the result's, evaluated
//! at deterministic sample values of their symbols, agree within a relative tolerance.

use crate::algebra::expr::Expr;
use crate::algebra::symbol::Symbol;

/// The tolerance of the numeric confirmation of an exact answer, relative.
pub(crate) const NUMERIC_TOLERANCE: f64 = 1e-9;

/// How many sampled values the numeric confirmation uses.
pub(crate) const SAMPLES: usize = 8;

/// Deterministic sample values for the numeric confirmation.
fn sample(i: usize, s: &Symbol, symbols: &[Symbol]) -> f64 {
    let k = symbols.iter().position(|t| t == s).unwrap_or(0) as u64;
    let mut x = (i as u64 + 1)
        .wrapping_mul(0x9E37_79B9_7F4A_7C15)
        .wrapping_add(k.wrapping_mul(0xBF58_476D_1CE4_E5B9));
    x ^= x >> 31;
    x = x.wrapping_mul(0x94D0_49BB_1331_11EB);
    x ^= x >> 29;
    0.2 + 1.6 * ((x >> 11) as f64 / (1u64 << 53) as f64)
}

/// Checks the entries numerically at [`SAMPLES`] values of their symbols.
pub(crate) fn numerically_equal(a: &Expr, b: &Expr) -> bool {
    let mut symbols = a.symbols();
    symbols.extend(b.symbols());
    symbols.sort();
    symbols.dedup();
    (0..SAMPLES).all(|i| {
        let v = |s: &Symbol| sample(i, s, &symbols);
        let (x, y) = (a.eval(&v), b.eval(&v));
        (x - y).abs() <= NUMERIC_TOLERANCE * x.abs().max(y.abs()).max(1.0)
    })
}
