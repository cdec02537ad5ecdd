//! Angles from a numeric rotation matrix: ZYZ Euler angles (R = Rz(φ)·Ry(θ)·Rz(ψ)) and roll,
//! pitch, yaw (R = Rz(yaw)·Ry(pitch)·Rx(roll)). Two solutions exist away from the singular
//! poses; at them one angle is free and is set to 0. Angles that are multiples of 15° are
//! recognised exactly, by rebuilding R from them exactly.

use num_bigint::BigInt;
use num_rational::BigRational;

use crate::algebra::angle::AngleForm;
use crate::algebra::matrix::Matrix;
use crate::algebra::number::Number;
use crate::algebra::poly::Poly;
use crate::kinematics::rotation::{Axes, Axis, Sequence};

/// The two angle sets the issue asks for.
#[derive(Clone, Copy, Debug, PartialEq, Eq, serde::Serialize)]
#[serde(rename_all = "kebab-case")]
pub(crate) enum Convention {
    /// R = Rz(φ)·Ry(θ)·Rz(ψ).
    Zyz,
    /// R = Rz(yaw)·Ry(pitch)·Rx(roll).
    RollPitchYaw,
}

impl Convention {
    /// The axes of the three angles, in the order of their matrices in the product.
    pub(crate) fn axes(self) -> [Axis; 3] {
        match self {
            Convention::Zyz => [Axis::Z, Axis::Y, Axis::Z],
            Convention::RollPitchYaw => [Axis::Z, Axis::Y, Axis::X],
        }
    }
}

/// One solution: the three angles in radians, in the order of the product's factors, and
/// their exact forms when all three are multiples of 15° that rebuild R exactly.
#[derive(Clone, Debug, PartialEq)]
pub(crate) struct Angles {
    pub(crate) radians: [f64; 3],
    pub(crate) exact: Option<[AngleForm; 3]>,
}

/// The solutions of an extraction.
#[derive(Clone, Debug, PartialEq)]
pub(crate) struct Extraction {
    pub(crate) convention: Convention,
    pub(crate) solutions: Vec<Angles>,
    /// The pose is singular: one angle is free (set to 0) and only one solution is listed.
    pub(crate) singular: bool,
}

/// Extracts the angles of a numeric rotation matrix.
pub(crate) fn extract(r: &Matrix<Number>, convention: Convention) -> Extraction {
    let f = |i: usize, j: usize| r.get(i - 1, j - 1).to_f64();
    let n = |i: usize, j: usize| r.get(i - 1, j - 1).clone();
    let (sols, singular): (Vec<[f64; 3]>, bool) = match convention {
        Convention::Zyz => {
            let s2 = &(&n(1, 3) * &n(1, 3)) + &(&n(2, 3) * &n(2, 3));
            if s2.is_zero() {
                let up = f(3, 3) > 0.0;
                let psi = if up {
                    f(2, 1).atan2(f(1, 1))
                } else {
                    -(-f(1, 2)).atan2(-f(1, 1))
                };
                let theta = if up { 0.0 } else { std::f64::consts::PI };
                (vec![[0.0, theta, psi]], true)
            } else {
                let s = s2.to_f64().sqrt();
                (
                    vec![
                        [
                            f(2, 3).atan2(f(1, 3)),
                            s.atan2(f(3, 3)),
                            f(3, 2).atan2(-f(3, 1)),
                        ],
                        [
                            (-f(2, 3)).atan2(-f(1, 3)),
                            (-s).atan2(f(3, 3)),
                            (-f(3, 2)).atan2(f(3, 1)),
                        ],
                    ],
                    false,
                )
            }
        }
        Convention::RollPitchYaw => {
            let c2 = &(&n(1, 1) * &n(1, 1)) + &(&n(2, 1) * &n(2, 1));
            if c2.is_zero() {
                let pitch = (-f(3, 1)).atan2(0.0);
                (vec![[0.0, pitch, (-f(2, 3)).atan2(f(2, 2))]], true)
            } else {
                let c = c2.to_f64().sqrt();
                (
                    vec![
                        [
                            f(2, 1).atan2(f(1, 1)),
                            (-f(3, 1)).atan2(c),
                            f(3, 2).atan2(f(3, 3)),
                        ],
                        [
                            (-f(2, 1)).atan2(-f(1, 1)),
                            (-f(3, 1)).atan2(-c),
                            (-f(3, 2)).atan2(-f(3, 3)),
                        ],
                    ],
                    false,
                )
            }
        }
    };
    let canonical = r.map(|x| Poly::constant(x.clone()));
    let solutions = sols
        .into_iter()
        .map(|radians| Angles {
            radians,
            exact: exact_angles(&radians, convention, &canonical),
        })
        .collect();
    Extraction {
        convention,
        solutions,
        singular,
    }
}

/// The angles as exact multiples of 15°, if each is one and they rebuild R exactly.
fn exact_angles(
    radians: &[f64; 3],
    convention: Convention,
    r: &Matrix<Poly>,
) -> Option<[AngleForm; 3]> {
    let mut forms = Vec::with_capacity(3);
    for x in radians {
        let deg = x.to_degrees();
        let k = (deg / 15.0).round();
        if (deg - 15.0 * k).abs() > 1e-9 {
            return None;
        }
        let d = BigRational::from_integer(BigInt::from(15 * k as i64));
        forms.push(AngleForm::degrees(d));
    }
    let axes = convention.axes();
    let seq = Sequence {
        axes: Axes::Moving,
        rotations: axes.iter().copied().zip(forms.iter().cloned()).collect(),
    };
    let rebuilt = seq.canonical().ok()?;
    (&rebuilt == r).then(|| [forms[0].clone(), forms[1].clone(), forms[2].clone()])
}

#[cfg(test)]
mod tests {
    use super::*;
    use crate::algebra::lower::angle;

    fn numeric(axes: [Axis; 3], degs: [&str; 3]) -> Matrix<Number> {
        let seq = Sequence {
            axes: Axes::Moving,
            rotations: axes
                .iter()
                .zip(degs)
                .map(|(a, d)| (*a, angle(d).unwrap()))
                .collect(),
        };
        seq.canonical()
            .unwrap()
            .map(|p| p.as_constant().expect("numeric"))
    }

    #[test]
    fn recovers_both_solutions_and_singular_poses() {
        type Case<'a> = (Convention, [&'a str; 3], usize, [f64; 3]);
        let cases: &[Case] = &[
            (
                Convention::Zyz,
                ["30deg", "45deg", "60deg"],
                2,
                [30.0, 45.0, 60.0],
            ),
            (Convention::Zyz, ["0", "0", "75deg"], 1, [0.0, 0.0, 75.0]),
            (
                Convention::Zyz,
                ["0", "180deg", "30deg"],
                1,
                [0.0, 180.0, 30.0],
            ),
            (
                Convention::RollPitchYaw,
                ["60deg", "-30deg", "15deg"],
                2,
                [60.0, -30.0, 15.0],
            ),
            (
                Convention::RollPitchYaw,
                ["0", "90deg", "45deg"],
                1,
                [0.0, 90.0, 45.0],
            ),
        ];
        for (conv, degs, count, first) in cases {
            let r = numeric(conv.axes(), *degs);
            let e = extract(&r, *conv);
            assert_eq!(e.solutions.len(), *count, "{degs:?}");
            let got = e.solutions[0].radians.map(f64::to_degrees);
            for (g, w) in got.iter().zip(first) {
                assert!((g - w).abs() < 1e-9, "{degs:?}: {got:?}");
            }
            for s in &e.solutions {
                assert!(s.exact.is_some(), "{degs:?}: {s:?}");
            }
        }
    }
}
