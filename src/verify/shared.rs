//! The proof of a shared form ([`crate::algebra::cse`]): each entry of the matrix with the
//! named subexpressions substituted back has the canonical form of the entry without names.
//! The rewriting is the algebra's; the proof is here, beside the other exact checks.

use crate::algebra::cse::{Shared, share};
use crate::algebra::expr::Expr;
use crate::algebra::matrix::Matrix;
use crate::algebra::poly::Poly;
use crate::algebra::symbol::Symbol;
use crate::kinematics::basis::Basis;
use crate::kinematics::dh::Forward;

use super::exact::exact;
use super::report::VerifyError;

/// The shared form of a chain's end-effector transform `t` (⁰T_n, or base·⁰T_n·tool), with
/// names avoiding `taken` and the transform's symbols, proven: each entry with the definitions
/// substituted back has the canonical form `canonical` of `t`'s entry in the chain's angle
/// `basis`. Returns it with the entries and canonical terms compared.
pub(crate) fn share_proven_in(
    t: &Matrix<Expr>,
    canonical: &Matrix<Poly>,
    basis: &Basis,
    taken: &[Symbol],
) -> Result<(Shared, usize, usize), VerifyError> {
    let mut taken = taken.to_vec();
    taken.extend(t.entries().flat_map(Expr::symbols));
    let shared = share(t, &taken);
    if shared.definitions.is_empty() {
        return Ok((shared, 0, 0));
    }
    let full = shared.expanded().map(|e| basis.to_basis(e));
    let (entries, terms) = exact(&full, canonical)?;
    Ok((shared, entries, terms))
}

/// The shared form of a chain's ⁰T_n, proven (`share_proven_in` without base and tool frames).
pub fn share_proven(
    fwd: &Forward,
    taken: &[Symbol],
) -> Result<(Shared, usize, usize), VerifyError> {
    share_proven_in(fwd.transform(), &fwd.canonical_basis, &fwd.basis, taken)
}
