//! The proof of a conversion: the converted problem's end-effector transform (and what its
//! kind keeps: a Jacobian, the joint torques) identical to the original's, exactly.

use super::error::ConvertError;
use crate::algebra::matrix::{Matrix, ProductError};
use crate::algebra::poly::Poly;
use crate::kinds::Problem;
use crate::kinds::kind::{DhTable, Kept};
use crate::kinematics::dh::{Chain, Ends};

/// Proves two DH problems give the same end-effector transform (and the same of what their
/// kind keeps: a Jacobian, the joint torques), exactly: in the chains' angle basis when both chains have the same one (a
/// conversion keeps the twists between the joints, so it usually does; there a long planar
/// chain stays small), else in the joint angles themselves.
pub(super) fn same(file: &str, a: &Problem, b: &Problem) -> Result<(), ConvertError> {
    let disproved = |what: &'static str, detail: String| ConvertError::Disproved {
        file: file.to_string(),
        what,
        detail,
    };
    let too_large = |e: ProductError| ConvertError::TooLarge {
        file: file.to_string(),
        detail: e.to_string(),
    };
    let (ta, tb) = match (in_basis(a), in_basis(b)) {
        (Some(Ok((ba, ta))), Some(Ok((bb, tb)))) if ba == bb => (ta, tb),
        (Some(Err(e)), _) | (_, Some(Err(e))) => return Err(too_large(e)),
        _ => match (end_effector(a), end_effector(b)) {
            (Some(Ok(x)), Some(Ok(y))) => (x, y),
            (Some(Err(e)), _) | (_, Some(Err(e))) => return Err(too_large(e)),
            _ => {
                return Err(disproved(
                    "end-effector transform",
                    "not a DH problem".into(),
                ));
            }
        },
    };
    if let Some((i, j)) = first_difference(&ta, &tb) {
        return Err(disproved(
            "end-effector transform",
            format!("entry ({}, {}) differs", i + 1, j + 1),
        ));
    }
    match (a.kept(), b.kept()) {
        (Some(Ok(ka)), Some(Ok(kb))) => {
            for (x, y) in ka.iter().zip(&kb) {
                match (x, y) {
                    (Kept::Matrix(what, ma), Kept::Matrix(_, mb)) => {
                        if let Some((i, k)) = first_difference(ma, mb) {
                            return Err(disproved(
                                what,
                                format!("entry ({}, {}) differs", i + 1, k + 1),
                            ));
                        }
                    }
                    (Kept::Torques(ta), Kept::Torques(tb)) => {
                        if let Some(k) = (0..ta.len()).find(|&k| tb.get(k) != Some(&ta[k])) {
                            return Err(disproved(
                                "joint torques",
                                format!("the torque of joint {} differs", k + 1),
                            ));
                        }
                    }
                    _ => return Err(disproved("problem", "its kind changed".into())),
                }
            }
        }
        (Some(Err(detail)), _) | (_, Some(Err(detail))) => {
            return Err(ConvertError::TooLarge {
                file: file.to_string(),
                detail,
            });
        }
        _ => {}
    }
    Ok(())
}

/// The chain's angle basis and T = base·⁰T_n·tool canonical in it.
pub(super) fn in_basis(
    p: &Problem,
) -> Option<Result<(crate::kinematics::basis::Basis, Matrix<Poly>), ProductError>> {
    let DhTable { chain, ends, .. } = p.dh_table()?;
    Some(
        chain
            .forward()
            .and_then(|f| Ok((f.basis.clone(), f.world(ends)?.canonical_basis))),
    )
}

pub(super) fn first_difference(a: &Matrix<Poly>, b: &Matrix<Poly>) -> Option<(usize, usize)> {
    if a.shape() != b.shape() {
        return Some((0, 0));
    }
    (0..a.rows())
        .flat_map(|i| (0..a.cols()).map(move |j| (i, j)))
        .find(|&(i, j)| a.get(i, j) != b.get(i, j))
}

/// The end-effector transform T = base·⁰T_n·tool of a problem whose kind has a DH table, in
/// canonical form in the joint angles (so that two conventions, whose angle bases differ,
/// compare entry by entry); `None` for a problem of a kind without one.
pub fn end_effector(p: &Problem) -> Option<Result<Matrix<Poly>, ProductError>> {
    let DhTable { chain, ends, .. } = p.dh_table()?;
    Some(whole(chain, ends))
}

pub(super) fn whole(chain: &Chain, ends: &Ends) -> Result<Matrix<Poly>, ProductError> {
    let mut t = match &ends.base {
        Some(b) => b.matrix().expand()?,
        None => Matrix::<Poly>::identity(4),
    };
    for l in &chain.links {
        t = t.mul(&l.matrix(chain.convention).expand()?)?;
    }
    if let Some(f) = &ends.tool {
        t = t.mul(&f.matrix().expand()?)?;
    }
    Ok(t)
}
