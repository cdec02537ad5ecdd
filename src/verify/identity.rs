//! The check of identities a page writes out beside its results (the sum-of-angles identities of
//! a product, a cross product's components): each `left = right` expands to one canonical form,
//! and the two sides agree in floating point at [`SAMPLES`] sampled values to [`TOLERANCE`].

use crate::algebra::expr::Expr;

use super::numeric::{eval_accurately, magnitude, relative_error};
use super::report::{SAMPLES, TOLERANCE, VerifyError};
use super::sample::{Sampler, lookup, sample_values, symbols_of};

/// Checks each identity `(left, right)` exactly and numerically; returns how many sides were
/// compared. The error names the identity (row, from 1) that failed.
pub(crate) fn identities(pairs: &[(Expr, Expr)]) -> Result<usize, VerifyError> {
    for (k, (left, right)) in pairs.iter().enumerate() {
        let a = left.expand().map_err(VerifyError::TooLarge)?;
        let b = right.expand().map_err(VerifyError::TooLarge)?;
        if a != b {
            return Err(VerifyError::Exact { row: k + 1, col: 1 });
        }
        let (symbols, angles) = symbols_of([left, right]);
        let mut rng = Sampler::new(0x1d3_0000 + k as u64);
        for sample in 0..SAMPLES {
            let values = sample_values(&symbols, &angles, &mut rng);
            let at = lookup(&values);
            let (l, r) = (eval_accurately(left, &at), eval_accurately(right, &at));
            let scale = magnitude(left, &at).max(magnitude(right, &at)).max(1.0);
            let error = relative_error(l, r, scale);
            if error > TOLERANCE {
                return Err(VerifyError::Numeric {
                    row: k + 1,
                    col: 1,
                    sample,
                    error,
                });
            }
        }
    }
    Ok(2 * pairs.len())
}

#[cfg(test)]
mod tests {
    use super::*;
    use crate::algebra::lower::value;

    #[test]
    fn true_identities_pass_and_a_wrong_sign_fails() {
        let pair = |l: &str, r: &str| (value(l).unwrap(), value(r).unwrap());
        let right = [
            pair("cos(a)*cos(b) - sin(a)*sin(b)", "cos(a + b)"),
            pair("sin(a + b)*cos(c) - cos(a + b)*sin(c)", "sin(a + b - c)"),
        ];
        assert_eq!(identities(&right), Ok(4));
        let wrong = [
            right[0].clone(),
            pair("cos(a)*cos(b) + sin(a)*sin(b)", "cos(a + b)"),
        ];
        assert!(matches!(
            identities(&wrong),
            Err(VerifyError::Exact { row: 2, .. })
        ));
    }
}
