//! Principal rotations Rx, Ry, Rz and sequences of them about fixed or about moving axes: about
//! fixed axes each new rotation premultiplies (the first goes last), about moving axes it
//! postmultiplies. Also the rotation of a frame derived from the dot products of unit vectors.

use crate::algebra::angle::AngleForm;
use crate::algebra::expr::Expr;
use crate::algebra::matrix::{Matrix, ProductError};
use crate::algebra::poly::Poly;

/// A principal axis.
#[derive(Clone, Copy, Debug, PartialEq, Eq, serde::Serialize)]
#[serde(rename_all = "kebab-case")]
pub(crate) enum Axis {
    X,
    Y,
    Z,
}

impl Axis {
    pub(crate) const ALL: [Axis; 3] = [Axis::X, Axis::Y, Axis::Z];

    pub(crate) fn name(self) -> &'static str {
        match self {
            Axis::X => "x",
            Axis::Y => "y",
            Axis::Z => "z",
        }
    }

    pub(crate) fn parse(s: &str) -> Option<Axis> {
        match s {
            "x" | "X" => Some(Axis::X),
            "y" | "Y" => Some(Axis::Y),
            "z" | "Z" => Some(Axis::Z),
            _ => None,
        }
    }

    /// The axis index and the two that follow it cyclically: (k, i, j) with i → j anticlockwise
    /// seen from k.
    fn cyclic(self) -> (usize, usize, usize) {
        match self {
            Axis::X => (0, 1, 2),
            Axis::Y => (1, 2, 0),
            Axis::Z => (2, 0, 1),
        }
    }
}

/// Whether a sequence turns about the fixed axes of the first frame or about the moving axes.
#[derive(
    Clone, Copy, Debug, PartialEq, Eq, serde::Serialize, strum::EnumString, strum::VariantNames,
)]
#[serde(rename_all = "kebab-case")]
#[strum(serialize_all = "kebab-case")]
pub(crate) enum Axes {
    Fixed,
    /// The rotated frame's axes, also read as `current`.
    #[strum(to_string = "moving", serialize = "current")]
    Moving,
}

/// The principal rotation about an axis: Rx = [[1, 0, 0], [0, c, −s], [0, s, c]] and cyclically.
pub(crate) fn principal(axis: Axis, angle: &AngleForm) -> Matrix<Expr> {
    let (k, i, j) = axis.cyclic();
    let (c, s) = (Expr::cos(angle), Expr::sin(angle));
    Matrix::from_fn(3, 3, |r, col| {
        if r == k || col == k {
            Expr::int((r == col) as i64)
        } else if r == col {
            c.clone()
        } else if r == j && col == i {
            s.clone()
        } else {
            s.clone().negate()
        }
    })
}

/// The angles between the axes x̂, ŷ, ẑ of the first frame (rows) and û, v̂, ŵ of a frame
/// turned by θ about one of them (columns): the entry of ¹R₂ is the cosine of each.
pub(crate) fn axis_angles(axis: Axis, angle: &AngleForm) -> Matrix<AngleForm> {
    let (k, i, j) = axis.cyclic();
    let deg = |d: i64| AngleForm::degrees(num_rational::BigRational::from_integer(d.into()));
    Matrix::from_fn(3, 3, |r, c| {
        if r == k && c == k {
            deg(0)
        } else if r == k || c == k {
            deg(90)
        } else if r == c {
            angle.clone()
        } else if r == i && c == j {
            deg(90).add_scaled(angle, 1).expect("small coefficients")
        } else {
            deg(90).add_scaled(angle, -1).expect("small coefficients")
        }
    })
}

/// The cosines of the axis angles, written out (cos 90° is 0, cos(90° + θ) is −sin θ).
pub(crate) fn from_dot_products(angles: &Matrix<AngleForm>) -> Result<Matrix<Poly>, ProductError> {
    Ok(angles.try_map(Poly::cos)?)
}

/// A sequence of principal rotations.
#[derive(Clone, Debug)]
pub(crate) struct Sequence {
    pub(crate) axes: Axes,
    pub(crate) rotations: Vec<(Axis, AngleForm)>,
}

impl Sequence {
    /// The indices of the rotations in the order their matrices are multiplied, left to right.
    pub(crate) fn product_order(&self) -> Vec<usize> {
        let n = self.rotations.len();
        match self.axes {
            Axes::Fixed => (0..n).rev().collect(),
            Axes::Moving => (0..n).collect(),
        }
    }

    /// The principal matrix of each rotation, in the order given.
    pub(crate) fn factors(&self) -> Vec<Matrix<Expr>> {
        self.rotations
            .iter()
            .map(|(a, f)| principal(*a, f))
            .collect()
    }

    /// The product in canonical form.
    pub(crate) fn canonical(&self) -> Result<Matrix<Poly>, ProductError> {
        let factors = self.factors();
        let mut m = Matrix::<Poly>::identity(3);
        for i in self.product_order() {
            m = m
                .mul(&factors[i].expand()?)?
                .within(crate::kinematics::dh::MAX_CHAIN_TERMS)?;
        }
        Ok(m)
    }
}

/// The homogeneous 4×4 transform [R d; 0 1] of a 3×3 rotation and a translation.
pub(crate) fn homogeneous<T: Clone>(r: &Matrix<T>, d: [&T; 3], zero: T, one: T) -> Matrix<T> {
    Matrix::from_fn(4, 4, |i, j| match (i, j) {
        (3, 3) => one.clone(),
        (3, _) => zero.clone(),
        (_, 3) => d[i].clone(),
        _ => r.get(i, j).clone(),
    })
}

#[cfg(test)]
mod tests {
    use super::*;
    use crate::algebra::lower::angle;
    use crate::print::sympy::sympy;

    fn rows(m: &Matrix<Expr>) -> Vec<Vec<String>> {
        m.to_rows()
            .iter()
            .map(|r| r.iter().map(sympy).collect())
            .collect()
    }

    #[test]
    fn principal_rotations_match_the_notes() {
        let t = angle("t").unwrap();
        let cases = [
            (
                Axis::X,
                [
                    ["1", "0", "0"],
                    ["0", "cos(t)", "-sin(t)"],
                    ["0", "sin(t)", "cos(t)"],
                ],
            ),
            (
                Axis::Y,
                [
                    ["cos(t)", "0", "sin(t)"],
                    ["0", "1", "0"],
                    ["-sin(t)", "0", "cos(t)"],
                ],
            ),
            (
                Axis::Z,
                [
                    ["cos(t)", "-sin(t)", "0"],
                    ["sin(t)", "cos(t)", "0"],
                    ["0", "0", "1"],
                ],
            ),
        ];
        for (axis, want) in cases {
            assert_eq!(
                rows(&principal(axis, &t)),
                want.map(|r| r.map(String::from).to_vec()).to_vec()
            );
            let derived = from_dot_products(&axis_angles(axis, &t)).unwrap();
            assert_eq!(derived, principal(axis, &t).expand().unwrap(), "{axis:?}");
        }
    }

    #[test]
    fn fixed_axes_first_goes_last() {
        let seq = Sequence {
            axes: Axes::Fixed,
            rotations: vec![
                (Axis::X, angle("theta1").unwrap()),
                (Axis::Y, angle("theta2").unwrap()),
            ],
        };
        assert_eq!(seq.product_order(), vec![1, 0]);
        let r = seq.canonical().unwrap().compact();
        assert_eq!(
            rows(&r),
            [
                [
                    "cos(theta2)",
                    "sin(theta1)*sin(theta2)",
                    "cos(theta1)*sin(theta2)"
                ],
                ["0", "cos(theta1)", "-sin(theta1)"],
                [
                    "-sin(theta2)",
                    "sin(theta1)*cos(theta2)",
                    "cos(theta1)*cos(theta2)"
                ],
            ]
            .map(|r| r.map(String::from).to_vec())
            .to_vec()
        );
    }
}
