//! The running tally of a page's exact comparisons, and its numeric check: pairs of matrices
//! (an exact result evaluated, the same computed independently with nalgebra) compared at
//! sampled values.

use crate::algebra::expr::Expr;
use crate::algebra::matrix::Matrix;
use crate::algebra::poly::Poly;
use crate::algebra::symbol::Symbol;

use super::exact::{exact, same};
use super::models::Approx;
use super::numeric::judge;
use super::report::{TOLERANCE, Values, Verification, VerifyError};
use super::sample::{Sampler, lookup, sample_values};

/// Pairs (exact result evaluated, independent numeric result) to compare, each with an
/// entrywise bound on its rounding error.
pub(crate) type Pairs = Vec<(Approx, Approx)>;

/// A running tally of exact comparisons.
#[derive(Default)]
pub(crate) struct Tally {
    pub(crate) entries: usize,
    pub(crate) terms: usize,
}

impl Tally {
    /// Compares a textbook form with a canonical form computed on another path.
    pub(crate) fn closed(
        &mut self,
        closed: &Matrix<Expr>,
        canonical: &Matrix<Poly>,
    ) -> Result<(), VerifyError> {
        let (e, t) = exact(closed, canonical)?;
        self.entries += e;
        self.terms += t;
        Ok(())
    }

    /// Compares two canonical forms.
    pub(crate) fn same(
        &mut self,
        got: &Matrix<Poly>,
        want: &Matrix<Poly>,
    ) -> Result<(), VerifyError> {
        let (e, t) = same(got, want)?;
        self.entries += e;
        self.terms += t;
        Ok(())
    }

    /// The numeric check: at sampled values of the symbols (one sample when there are none),
    /// every pair (exact result evaluated, independent nalgebra result), each with its bound on
    /// its rounding error, agrees entry by entry to [`TOLERANCE`] relative plus twice both
    /// bounds relative to the entry ([`judge`]); returns the tolerance that was needed.
    pub(crate) fn numeric(
        self,
        symbols: &[Symbol],
        angles: &[Symbol],
        pairs: &dyn Fn(Values) -> Pairs,
    ) -> Result<Verification, VerifyError> {
        let samples = super::sample::sample_count(symbols);
        let mut rng = Sampler::new(0x7472_616E_7366_6F72);
        let mut max_error: f64 = 0.0;
        let mut tolerance = TOLERANCE;
        for sample in 0..samples {
            let values = sample_values(symbols, angles, &mut rng);
            let value = lookup(&values);
            let pairs = pairs(&value);
            let neighbours = pairs
                .iter()
                .map(|(_, n)| n.value.iter().fold(0.0f64, |a, x| a.max(x.abs())))
                .fold(0.0f64, f64::max);
            for (exact, numeric) in pairs {
                let (e, n) = (&exact.value, &numeric.value);
                if e.iter().chain(n.iter()).any(|x| x.is_infinite()) {
                    return Err(VerifyError::OutOfRange {
                        what: "a matrix".into(),
                        sample,
                    });
                }
                if e.shape() != n.shape() {
                    return Err(VerifyError::Numeric {
                        row: 1,
                        col: 1,
                        sample,
                        error: f64::INFINITY,
                    });
                }
                let scale = n.abs().max().max(neighbours);
                for i in 0..n.nrows() {
                    for j in 0..n.ncols() {
                        let (error, allow) = judge(
                            e[(i, j)],
                            exact.error[(i, j)],
                            n[(i, j)],
                            numeric.error[(i, j)],
                            scale,
                        );
                        if error > allow {
                            return Err(VerifyError::Numeric {
                                row: i + 1,
                                col: j + 1,
                                sample,
                                error,
                            });
                        }
                        if error > TOLERANCE {
                            tolerance = tolerance.max(allow);
                        }
                        max_error = max_error.max(error);
                    }
                }
            }
        }
        Ok(Verification {
            exact_entries: self.entries,
            canonical_terms: self.terms,
            numeric_samples: samples,
            tolerance,
            printed: 0,
            max_error,
        })
    }
}

#[cfg(test)]
mod tests {
    use super::*;
    use crate::algebra::lower::value;
    use crate::verify::models::bounded;

    fn matrix(rows: &[&[&str]]) -> Matrix<Expr> {
        Matrix::from_rows(
            rows.iter()
                .map(|r| r.iter().map(|e| value(e).unwrap()).collect())
                .collect(),
        )
    }

    /// The numeric check of A·B (compacted from the exact product) against nalgebra's product
    /// of the evaluated factors, with one entry of the result changed by `delta`.
    fn check(delta: Option<(usize, usize, &str)>) -> Result<Verification, VerifyError> {
        let a = matrix(&[&["cos(11*t)", "sin(17*t)"], &["-sin(17*t)", "L*cos(11*t)"]]);
        let b = matrix(&[&["cos(11*t)", "L*sin(17*t)"], &["sin(17*t)", "cos(11*t)"]]);
        let mut result = a
            .expand()
            .unwrap()
            .mul(&b.expand().unwrap())
            .unwrap()
            .compact();
        if let Some((i, j, d)) = delta {
            let mut rows = result.to_rows();
            rows[i][j] = Expr::add(vec![rows[i][j].clone(), value(d).unwrap()]);
            result = Matrix::from_rows(rows);
        }
        let (symbols, angles) = crate::verify::symbols_of(a.entries().chain(b.entries()));
        Tally::default().numeric(&symbols, &angles, &|v| {
            vec![(bounded(&result, v), bounded(&a, v).mul(&bounded(&b, v)))]
        })
    }

    #[test]
    fn high_multiples_pass_and_a_wrong_entry_fails() {
        // The product's entries in powers of cos t have terms 10⁵ times their value: the
        // tolerance grows with the bound of both evaluations, no more.
        let v = check(None).unwrap();
        assert!(v.tolerance < 1e-9, "{}", v.tolerance);
        for (i, j, d) in [
            (0, 1, "1/1000000000"),
            (1, 0, "cos(t)/10000000000"),
            (1, 1, "L/1000000000"),
        ] {
            assert!(
                matches!(
                    check(Some((i, j, d))),
                    Err(VerifyError::Numeric { row, col, .. }) if (row, col) == (i + 1, j + 1)
                ),
                "entry ({i}, {j}) off by {d}"
            );
        }
    }
}
