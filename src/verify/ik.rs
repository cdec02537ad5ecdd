//! The numeric check of inverse-kinematics solutions: each one put back into the chain,
//! computed independently with nalgebra ([`numeric_chain`]), must reach the target to
//! [`FK_TOLERANCE`].

use nalgebra::Matrix4;

use crate::algebra::symbol::Symbol;
use crate::kinematics::dh::{Chain, Ends};
use crate::kinematics::dh_float::{numeric_chain, numeric_world};
use crate::kinematics::ik::{Branch, wrap};

use super::report::{FK_TOLERANCE, TOLERANCE, Values, Verification, VerifyError};

/// The target every solution must reach: the end's position (x, y, or x, y, z) and, if fixed,
/// its heading (the angle of the tool's x axis from x0, in the base's xy plane).
#[derive(Clone, Copy, Debug)]
pub(crate) struct Target<'a> {
    pub(crate) position: &'a [f64],
    pub(crate) heading: Option<f64>,
}

/// Forward kinematics of each solution (the `joints` from the solution, every other symbol from
/// `others`): the end's position must match the target relative to the arm's size (Σ|a| + |d|,
/// or the target's largest coordinate if larger; no floor of 1, so a tiny arm is held to its own
/// size), and its heading to the radian; NaN counts as failure. `exact` is the (entries, terms)
/// the derivation compared exactly.
pub(crate) fn verify_ik(
    chain: &Chain,
    joints: &[Symbol],
    others: Values,
    solutions: &[(Branch, Vec<f64>)],
    target: Target,
    exact: (usize, usize),
) -> Result<Verification, VerifyError> {
    let mut max_error: f64 = 0.0;
    for (k, (_, q)) in solutions.iter().enumerate() {
        let value = |s: &Symbol| {
            joints
                .iter()
                .position(|t| t == s)
                .map_or_else(|| others(s), |i| q[i])
        };
        let m = numeric_chain(chain, &value);
        let size: f64 = chain
            .links
            .iter()
            .map(|l| l.a.eval(&value).abs() + l.d.eval(&value).abs())
            .sum();
        let scale = target
            .position
            .iter()
            .fold(size, |s, x| s.max(x.abs()))
            .max(f64::MIN_POSITIVE);
        let mut errors: Vec<f64> = target
            .position
            .iter()
            .enumerate()
            .map(|(i, x)| (m[(i, 3)] - x).abs() / scale)
            .collect();
        if let Some(h) = target.heading {
            errors.push(wrap(m[(1, 0)].atan2(m[(0, 0)]) - h).abs());
        }
        let err = if errors.iter().any(|e| e.is_nan()) {
            f64::NAN
        } else {
            errors.iter().fold(0.0f64, |a, e| a.max(*e))
        };
        if err.is_nan() || err > FK_TOLERANCE {
            return Err(VerifyError::Numeric {
                row: 1,
                col: 4,
                sample: k,
                error: err,
            });
        }
        max_error = max_error.max(err);
    }
    Ok(Verification {
        exact_entries: exact.0,
        canonical_terms: exact.1,
        numeric_samples: solutions.len(),
        tolerance: FK_TOLERANCE,
        printed: 0,
        max_error,
    })
}

/// Forward kinematics of each joint vector of a six-joint arm (base·⁰T₆·tool computed with
/// nalgebra from the table's rows, not from any closed form) against the whole target pose:
/// every rotation entry to [`TOLERANCE`] and every position entry to [`TOLERANCE`] relative to
/// the arm's size (Σ|a| + |d| at the solution, or the target's largest coordinate if larger).
/// `exact` is the (entries, terms) compared exactly; the largest error is reported.
pub(crate) fn verify_pose(
    chain: &Chain,
    ends: &Ends,
    joints: &[Symbol],
    others: Values,
    solutions: &[Vec<f64>],
    target: &Matrix4<f64>,
    exact: (usize, usize),
) -> Result<Verification, VerifyError> {
    let mut max_error: f64 = 0.0;
    for (k, q) in solutions.iter().enumerate() {
        let value = |s: &Symbol| {
            joints
                .iter()
                .position(|t| t == s)
                .map_or_else(|| others(s), |i| q[i])
        };
        let m = numeric_world(chain, ends, &value);
        let size: f64 = chain
            .links
            .iter()
            .map(|l| l.a.eval(&value).abs() + l.d.eval(&value).abs())
            .sum();
        let scale = (0..3)
            .fold(size, |s, i| s.max(target[(i, 3)].abs()))
            .max(f64::MIN_POSITIVE);
        for i in 0..3 {
            for j in 0..4 {
                let d = (m[(i, j)] - target[(i, j)]).abs();
                let err = if j == 3 { d / scale } else { d };
                if err.is_nan() || err > TOLERANCE {
                    return Err(VerifyError::Numeric {
                        row: i + 1,
                        col: j + 1,
                        sample: k,
                        error: err,
                    });
                }
                max_error = max_error.max(err);
            }
        }
    }
    Ok(Verification {
        exact_entries: exact.0,
        canonical_terms: exact.1,
        numeric_samples: solutions.len(),
        tolerance: TOLERANCE,
        printed: 0,
        max_error,
    })
}

#[cfg(test)]
mod tests {
    use super::*;
    use crate::algebra::lower::{angle, value};
    use crate::kinematics::dh::{Convention, Joint, Link};

    fn arm() -> Chain {
        let link = |a: &str, theta: &str| {
            Link::new(
                Joint::Revolute,
                value(a).unwrap(),
                angle("0").unwrap(),
                value("0").unwrap(),
                angle(theta).unwrap(),
            )
            .unwrap()
        };
        Chain {
            convention: Convention::Standard,
            links: vec![link("L1", "t1"), link("L2", "t2")],
        }
    }

    #[test]
    fn a_solution_passes_and_a_wrong_one_fails() {
        let chain = arm();
        let joints = [Symbol::new("t1"), Symbol::new("t2")];
        let others = |_: &Symbol| 1.0;
        // θ = (0, 90°) puts the end at (1, 1) with heading 90°.
        let right = vec![(Branch::ElbowDown, vec![0.0, std::f64::consts::FRAC_PI_2])];
        let cases: [(&[f64], Option<f64>, f64, bool); 6] = [
            (&[1.0, 1.0], None, 0.0, true),
            (&[1.0, 1.0], Some(std::f64::consts::FRAC_PI_2), 0.0, true),
            (&[1.0, 1.0 + 1e-6], None, 0.0, false),
            (&[1.0, 1.0], Some(1.5), 0.0, false),
            // A NaN coordinate of the solution is no solution, whatever the other entries say.
            (&[1.0, 1.0], None, f64::NAN, false),
            (
                &[1.0, 1.0],
                Some(std::f64::consts::FRAC_PI_2),
                f64::NAN,
                false,
            ),
        ];
        for (position, heading, shift, ok) in cases {
            let mut solutions = right.clone();
            solutions[0].1[1] += shift;
            let target = Target { position, heading };
            let got = verify_ik(&chain, &joints, &others, &solutions, target, (3, 7));
            assert_eq!(got.is_ok(), ok, "{position:?} {heading:?} {shift}");
            if let Ok(v) = got {
                assert_eq!((v.exact_entries, v.canonical_terms), (3, 7));
                assert_eq!((v.numeric_samples, v.tolerance), (1, FK_TOLERANCE));
            }
        }
    }
}
