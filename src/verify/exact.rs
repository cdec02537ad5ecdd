//! The exact checks: a textbook form expands to the canonical form computed on another path,
//! or two canonical forms are identical; each returns how many entries and terms it compared.

use crate::algebra::expr::Expr;
use crate::algebra::matrix::Matrix;
use crate::algebra::poly::Poly;

use super::report::VerifyError;

/// The exact check: each entry of `closed` expands to the same canonical form as `canonical`.
pub(crate) fn exact(
    closed: &Matrix<Expr>,
    canonical: &Matrix<Poly>,
) -> Result<(usize, usize), VerifyError> {
    let mut terms = 0;
    for i in 0..closed.rows() {
        for j in 0..closed.cols() {
            let p = closed.get(i, j).expand().map_err(VerifyError::TooLarge)?;
            // A number past its limits keeps no value: two of them must never compare equal.
            canonical
                .get(i, j)
                .check_numbers()
                .map_err(VerifyError::TooLarge)?;
            if &p != canonical.get(i, j) {
                return Err(VerifyError::Exact {
                    row: i + 1,
                    col: j + 1,
                });
            }
            terms += p.len();
        }
    }
    Ok((closed.rows() * closed.cols(), terms))
}

/// Exact check: two canonical matrices are identical. Returns (entries, terms) compared.
pub(crate) fn same(got: &Matrix<Poly>, want: &Matrix<Poly>) -> Result<(usize, usize), VerifyError> {
    let mut terms = 0;
    for i in 0..want.rows() {
        for j in 0..want.cols() {
            if got.shape() != want.shape() || got.get(i, j) != want.get(i, j) {
                return Err(VerifyError::Exact {
                    row: i + 1,
                    col: j + 1,
                });
            }
            terms += want.get(i, j).len();
        }
    }
    Ok((want.rows() * want.cols(), terms))
}
