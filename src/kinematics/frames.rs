//! Frames in 3D: frame {2} described in frame {1} by translations and principal rotations,
//! its homogeneous transform ¹T₂ = [¹R₂ ¹D₂; 0 1], the inverse ²T₁ = [Rᵀ −Rᵀd; 0 1] in closed
//! form, and the mapping of points (w = 1) and free vectors (w = 0) between the frames.

use crate::algebra::angle::AngleForm;
use crate::algebra::expr::Expr;
use crate::algebra::matrix::{Matrix, ProductError};
use crate::algebra::poly::{Poly, TooLarge};
use crate::kinematics::rotation::{Axes, Axis, homogeneous, principal};

/// One elementary motion of a frame.
// A frame has a few motions; boxing the translation would only add noise.
#[allow(clippy::large_enum_variant)]
#[derive(Clone, Debug)]
pub(crate) enum Motion {
    Translate([Expr; 3]),
    Rotate(Axis, AngleForm),
}

impl Motion {
    /// The homogeneous 4×4 matrix of the motion.
    pub(crate) fn matrix(&self) -> Matrix<Expr> {
        match self {
            Motion::Translate(d) => homogeneous(
                &Matrix::<Expr>::identity(3),
                [&d[0], &d[1], &d[2]],
                Expr::int(0),
                Expr::int(1),
            ),
            Motion::Rotate(a, f) => homogeneous(
                &principal(*a, f),
                [&Expr::int(0), &Expr::int(0), &Expr::int(0)],
                Expr::int(0),
                Expr::int(1),
            ),
        }
    }
}

/// The transform of a list of motions: about fixed axes each premultiplies, about moving axes
/// each postmultiplies. Returns the canonical transform after each motion (the last is ¹T₂).
pub(crate) fn compose(axes: Axes, motions: &[Motion]) -> Result<Vec<Matrix<Poly>>, ProductError> {
    let mut t = Matrix::<Poly>::identity(4);
    let mut out = Vec::with_capacity(motions.len());
    for m in motions {
        let h = m.matrix().expand()?;
        t = match axes {
            Axes::Fixed => h.mul(&t)?.within(crate::kinematics::dh::MAX_CHAIN_TERMS)?,
            Axes::Moving => t.mul(&h)?.within(crate::kinematics::dh::MAX_CHAIN_TERMS)?,
        };
        out.push(t.clone());
    }
    Ok(out)
}

/// The rotation part R and the translation part d of a 4×4 transform.
pub(crate) fn split(t: &Matrix<Poly>) -> (Matrix<Poly>, Matrix<Poly>) {
    (
        Matrix::from_fn(3, 3, |i, j| t.get(i, j).clone()),
        Matrix::from_fn(3, 1, |i, _| t.get(i, 3).clone()),
    )
}

/// The closed-form inverse's parts: Rᵀ and −Rᵀd.
pub(crate) fn inverse_parts(
    t: &Matrix<Poly>,
) -> Result<(Matrix<Poly>, Matrix<Poly>), ProductError> {
    let (r, d) = split(t);
    let rt = r.transpose();
    let minus = rt.mul(&d)?.map(Poly::neg);
    Ok((rt, minus))
}

/// A point (w = 1) or a free vector (w = 0) as a homogeneous column, canonical.
pub(crate) fn column(v: &[Expr; 3], w: i64) -> Result<Matrix<Poly>, TooLarge> {
    Ok(Matrix::from_rows(vec![
        vec![v[0].expand()?],
        vec![v[1].expand()?],
        vec![v[2].expand()?],
        vec![Poly::int(w)],
    ]))
}

#[cfg(test)]
mod tests {
    use super::*;
    use crate::algebra::lower::{angle, value};

    #[test]
    fn inverse_parts_invert() {
        let motions = [
            Motion::Rotate(Axis::X, angle("q").unwrap()),
            Motion::Translate([
                value("a").unwrap(),
                value("2").unwrap(),
                value("c").unwrap(),
            ]),
            Motion::Rotate(Axis::Z, angle("60deg").unwrap()),
        ];
        for axes in [Axes::Fixed, Axes::Moving] {
            let t = compose(axes, &motions).unwrap().pop().unwrap();
            let (rt, m) = inverse_parts(&t).unwrap();
            let inv = homogeneous(
                &rt,
                [m.get(0, 0), m.get(1, 0), m.get(2, 0)],
                Poly::zero(),
                Poly::int(1),
            );
            assert_eq!(inv.mul(&t).unwrap(), Matrix::<Poly>::identity(4));
            assert_eq!(Some(Ok(inv)), t.htm_inverse());
        }
    }
}
