//! The numeric check of a Jacobian: central differences of the independent nalgebra chain
//! ([`numeric_chain`]) at sampled configurations, linear rows from the position and angular rows
//! from ω× = Ṙ Rᵀ.

use crate::algebra::symbol::Symbol;
use crate::kinematics::dh::{Chain, Ends};
use crate::kinematics::jacobian::Jacobian;
use crate::kinematics::velocity::numeric_jacobian;

use super::report::{FD_TOLERANCE, VerifyError};
use super::sample::{Sampler, lookup, sample_values};

/// Checks the compacted Jacobian against central differences (step 10⁻⁶) of the independent
/// nalgebra chain at `samples` seeded configurations, to [`FD_TOLERANCE`] relative to the
/// largest entry of the column (or 1); returns the largest relative difference. A disagreement
/// is a failed numeric check at that row and column.
pub(crate) fn finite_differences(
    chain: &Chain,
    ends: &Ends,
    j: &Jacobian,
    samples: usize,
) -> Result<f64, VerifyError> {
    let (symbols, angles) = super::forward::world_symbols(chain, ends);
    let mut rng = Sampler::new(0x6A61_636F_6269_616E);
    let variables: Vec<Symbol> = j.axes.iter().map(|ax| ax.variable.clone()).collect();
    let mut worst: f64 = 0.0;
    for sample in 0..samples {
        let values = sample_values(&symbols, &angles, &mut rng);
        let value = lookup(&values);
        let numeric = numeric_jacobian(chain, ends, &variables, &value);
        for c in 0..variables.len() {
            let fd: Vec<f64> = numeric.column(c).iter().copied().collect();
            let scale = 1.0f64.max(fd.iter().fold(0.0f64, |a, v| a.max(v.abs())));
            for (row, want) in fd.iter().enumerate() {
                let got = j.compact.get(row, c).eval(&value);
                let error = (got - want).abs() / scale;
                if error.is_nan() || error > FD_TOLERANCE {
                    return Err(VerifyError::Numeric {
                        row: row + 1,
                        col: c + 1,
                        sample,
                        error,
                    });
                }
                worst = worst.max(error);
            }
        }
    }
    Ok(worst)
}

/// Checks a determinant against the determinant of the Jacobian's block computed in floating
/// point (nalgebra's LU) from the verified entries, at `samples` seeded configurations, to
/// [`FD_TOLERANCE`] relative to Hadamard's bound (the product of the columns' lengths), which
/// bounds both determinants whatever the conditioning; returns the largest relative difference.
pub(crate) fn determinant(
    chain: &Chain,
    ends: &Ends,
    j: &Jacobian,
    rows: &[usize],
    det: &crate::algebra::expr::Expr,
    samples: usize,
) -> Result<f64, VerifyError> {
    let (symbols, angles) = super::forward::world_symbols(chain, ends);
    let mut rng = Sampler::new(0x6465_7465_726D);
    let mut worst: f64 = 0.0;
    for sample in 0..samples {
        let values = sample_values(&symbols, &angles, &mut rng);
        let value = lookup(&values);
        let n = rows.len();
        let m = nalgebra::DMatrix::from_fn(n, n, |r, c| {
            super::numeric::eval_accurately(j.compact.get(rows[r], c), &value)
        });
        let hadamard: f64 = m.column_iter().map(|c| c.norm()).product();
        let got = super::numeric::eval_accurately(det, &value);
        let error = (got - m.determinant()).abs() / hadamard.max(f64::MIN_POSITIVE);
        if !error.is_finite() || error > FD_TOLERANCE {
            return Err(VerifyError::Determinant { sample, error });
        }
        worst = worst.max(error);
    }
    Ok(worst)
}

#[cfg(test)]
mod tests {
    use super::*;
    use crate::algebra::expr::Expr;
    use crate::algebra::lower::{angle, value};
    use crate::kinematics::dh::{Convention, Joint, Link};
    use crate::kinematics::jacobian::jacobian;
    use crate::verify::SAMPLES;

    fn arm() -> Chain {
        let link = |j, a: &str, alpha: &str, d: &str, theta: &str| {
            Link::new(
                j,
                value(a).unwrap(),
                angle(alpha).unwrap(),
                value(d).unwrap(),
                angle(theta).unwrap(),
            )
            .unwrap()
        };
        Chain {
            convention: Convention::Standard,
            links: vec![
                link(Joint::Revolute, "L1", "90deg", "0", "q1"),
                link(Joint::Revolute, "L2", "0", "0", "q2"),
                link(Joint::Prismatic, "0", "0", "d3", "0"),
            ],
        }
    }

    #[test]
    fn the_jacobian_passes_and_a_wrong_entry_is_found() {
        let chain = arm();
        let j = jacobian(&chain).unwrap();
        let worst = finite_differences(&chain, &Ends::default(), &j, SAMPLES).unwrap();
        assert!(worst < FD_TOLERANCE, "{worst}");
        // A linear and an angular entry each off by a little more than the tolerance allows.
        for (row, col) in [(0, 1), (4, 0)] {
            let mut bad = j.clone();
            let mut rows = bad.compact.to_rows();
            rows[row][col] = Expr::add(vec![rows[row][col].clone(), value("1/10000").unwrap()]);
            bad.compact = crate::algebra::matrix::Matrix::from_rows(rows);
            assert!(
                matches!(
                    finite_differences(&chain, &Ends::default(), &bad, SAMPLES),
                    Err(VerifyError::Numeric { row: r, col: c, .. }) if (r, c) == (row + 1, col + 1)
                ),
                "entry ({row}, {col})"
            );
        }
    }
}
