//! What a verification reports: its counts, its failures, the tolerances and their text.

use crate::algebra::poly::TooLarge;
use crate::algebra::symbol::Symbol;

/// The numeric tolerance, relative to the size of the quantity.
pub const TOLERANCE: f64 = 1e-12;
/// How closely forward kinematics must reproduce an inverse-kinematics target, relative to its
/// size.
pub const FK_TOLERANCE: f64 = 1e-9;
/// How closely central differences (`finite_differences`) must match a Jacobian, relative.
pub const FD_TOLERANCE: f64 = 1e-6;
/// How many sampled configurations the numeric check uses.
pub const SAMPLES: usize = 24;

/// Values of the symbols at one sample.
pub type Values<'a> = &'a dyn Fn(&Symbol) -> f64;

/// The record of a passed verification.
#[derive(Clone, Debug, PartialEq, serde::Serialize)]
pub struct Verification {
    /// How many results were compared exactly, and how many canonical terms that took.
    pub exact_entries: usize,
    pub(crate) canonical_terms: usize,
    /// How many sampled configurations were compared numerically, and to what tolerance.
    pub numeric_samples: usize,
    pub(crate) tolerance: f64,
    /// How many printed expressions (SymPy text and LaTeX) were read back and proven equal to
    /// the results they show.
    pub printed: usize,
    /// The largest relative difference seen (not printed on pages: it varies by platform).
    #[serde(skip)]
    pub max_error: f64,
}

/// A failed check.
#[derive(Clone, Debug, PartialEq, thiserror::Error)]
pub enum VerifyError {
    /// The closed form does not expand to the product, at an entry.
    #[error(
        "exact check failed: entry ({row}, {col}) of the closed form does not expand to the product"
    )]
    Exact {
        /// The row of the entry (from 1).
        row: usize,
        /// The column of the entry (from 1).
        col: usize,
    },
    /// An entry of the closed form differs numerically from the product at a sample.
    #[error(
        "numeric check failed: entry ({row}, {col}) differs by {error:.3e} (relative) at sample {sample}"
    )]
    Numeric {
        /// The row of the entry (from 1).
        row: usize,
        /// The column of the entry (from 1).
        col: usize,
        /// The index of the sample.
        sample: usize,
        /// The relative error.
        error: f64,
    },
    /// The determinant differs numerically from that of the Jacobian's block at a sample.
    #[error(
        "numeric check failed: the determinant differs from the determinant of the Jacobian's block by {error:.3e} (relative to the product of the columns' lengths) at sample {sample}"
    )]
    Determinant {
        /// The index of the sample.
        sample: usize,
        /// The error, relative to the product of the columns' lengths.
        error: f64,
    },
    /// The closed form is too large to expand for the exact check.
    #[error("the closed form is too large to expand for the exact check ({} terms)", .0.terms)]
    TooLarge(TooLarge),
    /// A printed expression is not the result it was printed from.
    #[error("printed {printer} text `{text}` is not the derived result: it {reason}")]
    Printed {
        /// The printer's name.
        printer: &'static str,
        /// The printed text.
        text: String,
        /// How it differs from the derived result.
        reason: String,
    },
    /// A value does not fit in floating point (beyond ±1.8e308): bad input, exit 2.
    #[error(
        "a value is out of range for the numeric check: {what} at sample {sample} is beyond the range of floating point (±1.8e308)"
    )]
    OutOfRange {
        /// The value that does not fit.
        what: String,
        /// The index of the sample.
        sample: usize,
    },
}

/// A tolerance as a page states it, rounded up to one digit: `$10^{-12}$` for [`TOLERANCE`],
/// `$10^{-9}$` for [`FK_TOLERANCE`], `$3\times 10^{-11}$` for a tolerance grown to 2.1·10⁻¹¹.
pub fn tolerance_tex(t: f64) -> String {
    let e = t.log10().floor();
    let m = (t / 10f64.powf(e) - 1e-9).ceil();
    let (m, e) = if m >= 10.0 { (1.0, e + 1.0) } else { (m, e) };
    if m == 1.0 {
        format!("$10^{{{e}}}$")
    } else {
        format!("${m}\\times 10^{{{e}}}$")
    }
}

#[cfg(test)]
mod tests {
    use super::*;

    #[test]
    fn tolerance_text_table() {
        let cases = [
            (TOLERANCE, "$10^{-12}$"),
            (FK_TOLERANCE, "$10^{-9}$"),
            (FD_TOLERANCE, "$10^{-6}$"),
            (crate::kinematics::ik::BOUNDARY_TOLERANCE, "$10^{-12}$"),
            (2.1e-11, "$3\\times 10^{-11}$"),
            (1e-10, "$10^{-10}$"),
            (9.5e-10, "$10^{-9}$"),
            (3e-9, "$3\\times 10^{-9}$"),
        ];
        for (t, want) in cases {
            assert_eq!(tolerance_tex(t), want, "{t:e}");
        }
    }
}
