//! Matrices of expressions: products that keep each entry's row-by-column expansion (for the
//! "multiplication trick" pages), transposes, and the inverse of a homogeneous transform.

use crate::algebra::compact::compact;
use crate::algebra::expr::Expr;
use crate::algebra::poly::{Limit, MAX_PAIRS, MAX_TERMS, Poly, TooLarge};

/// A dense row-major matrix.
#[derive(Clone, Debug, PartialEq)]
pub struct Matrix<T> {
    rows: usize,
    cols: usize,
    data: Vec<T>,
}

/// Two matrices whose shapes do not allow the product.
#[derive(Clone, Debug, PartialEq, Eq, thiserror::Error)]
#[error("cannot multiply a {}×{} matrix by a {}×{} matrix: the first has {} columns but the second has {} rows", .left.0, .left.1, .right.0, .right.1, .left.1, .right.0)]
pub struct ShapeError {
    pub(crate) left: (usize, usize),
    pub(crate) right: (usize, usize),
}

/// Why a product could not be formed.
#[derive(Clone, Debug, PartialEq, Eq, thiserror::Error)]
pub enum ProductError {
    #[error(transparent)]
    Shape(#[from] ShapeError),
    #[error("the product is too large to expand exactly: {0} (see the guide, Budgets and limits)")]
    TooLarge(TooLarge),
}

impl From<TooLarge> for ProductError {
    fn from(e: TooLarge) -> Self {
        ProductError::TooLarge(e)
    }
}

impl<T: Clone> Matrix<T> {
    /// A matrix of its rows; panics on rows of different lengths.
    pub fn from_rows(rows: Vec<Vec<T>>) -> Matrix<T> {
        let r = rows.len();
        let c = rows.first().map_or(0, Vec::len);
        assert!(rows.iter().all(|row| row.len() == c), "ragged rows");
        Matrix {
            rows: r,
            cols: c,
            data: rows.into_iter().flatten().collect(),
        }
    }

    /// A `rows`×`cols` matrix whose entry (i, j), from 0, is `f(i, j)`.
    pub fn from_fn(rows: usize, cols: usize, f: impl Fn(usize, usize) -> T) -> Matrix<T> {
        let mut data = Vec::with_capacity(rows * cols);
        for i in 0..rows {
            for j in 0..cols {
                data.push(f(i, j));
            }
        }
        Matrix { rows, cols, data }
    }

    pub(crate) fn rows(&self) -> usize {
        self.rows
    }

    pub(crate) fn cols(&self) -> usize {
        self.cols
    }

    pub(crate) fn shape(&self) -> (usize, usize) {
        (self.rows, self.cols)
    }

    /// The entry at row i, column j, from 0.
    pub fn get(&self, i: usize, j: usize) -> &T {
        &self.data[i * self.cols + j]
    }

    pub(crate) fn row(&self, i: usize) -> &[T] {
        &self.data[i * self.cols..(i + 1) * self.cols]
    }

    pub(crate) fn map<U: Clone>(&self, f: impl Fn(&T) -> U) -> Matrix<U> {
        Matrix {
            rows: self.rows,
            cols: self.cols,
            data: self.data.iter().map(f).collect(),
        }
    }

    pub(crate) fn try_map<U: Clone, E>(
        &self,
        f: impl Fn(&T) -> Result<U, E>,
    ) -> Result<Matrix<U>, E> {
        Ok(Matrix {
            rows: self.rows,
            cols: self.cols,
            data: self.data.iter().map(f).collect::<Result<_, _>>()?,
        })
    }

    pub(crate) fn transpose(&self) -> Matrix<T> {
        Matrix::from_fn(self.cols, self.rows, |i, j| self.get(j, i).clone())
    }

    pub(crate) fn entries(&self) -> impl Iterator<Item = &T> {
        self.data.iter()
    }

    /// The matrix as rows of entries.
    pub fn to_rows(&self) -> Vec<Vec<T>> {
        (0..self.rows).map(|i| self.row(i).to_vec()).collect()
    }
}

impl Matrix<Expr> {
    /// For each entry of self·other, its row-by-column pairs (a_ik, b_kj), k = 1…n.
    pub(crate) fn product_expansion(
        &self,
        other: &Matrix<Expr>,
    ) -> Result<Matrix<Vec<(Expr, Expr)>>, ShapeError> {
        check(self.shape(), other.shape())?;
        Ok(Matrix::from_fn(self.rows, other.cols, |i, j| {
            (0..self.cols)
                .map(|k| (self.get(i, k).clone(), other.get(k, j).clone()))
                .collect()
        }))
    }

    /// The canonical form of every entry.
    pub(crate) fn expand(&self) -> Result<Matrix<Poly>, TooLarge> {
        self.try_map(Expr::expand)
    }

    pub(crate) fn identity(n: usize) -> Matrix<Expr> {
        Matrix::from_fn(n, n, |i, j| Expr::int((i == j) as i64))
    }
}

impl Matrix<Poly> {
    /// The pairs of terms the product self·other multiplies, Σ_ij Σ_k |a_ik|·|b_kj|: an upper
    /// bound on the terms of the product, known before any work.
    pub(crate) fn product_pairs(&self, other: &Matrix<Poly>) -> usize {
        let mut total: usize = 0;
        for k in 0..self.cols.min(other.rows) {
            let col: usize = (0..self.rows).map(|i| self.get(i, k).len()).sum();
            let row: usize = (0..other.cols).map(|j| other.get(k, j).len()).sum();
            total = total.saturating_add(col.saturating_mul(row));
        }
        total
    }

    /// The exact product, refused before any work when it would multiply more than
    /// `MAX_PAIRS` pairs of terms, and as soon as its entries together hold more than
    /// `MAX_TERMS` terms.
    pub fn mul(&self, other: &Matrix<Poly>) -> Result<Matrix<Poly>, ProductError> {
        check(self.shape(), other.shape())?;
        let pairs = self.product_pairs(other);
        if pairs > MAX_PAIRS {
            return Err(ProductError::TooLarge(TooLarge {
                terms: pairs,
                limit: Limit::Pairs,
            }));
        }
        let mut data = Vec::with_capacity(self.rows * other.cols);
        let mut total = 0usize;
        for i in 0..self.rows {
            for j in 0..other.cols {
                let mut acc = Poly::zero();
                for k in 0..self.cols {
                    let (a, b) = (self.get(i, k), other.get(k, j));
                    if a.is_zero() || b.is_zero() {
                        continue;
                    }
                    acc.add_assign(&a.mul(b)?, false);
                    if total + acc.len() > MAX_TERMS {
                        return Err(ProductError::TooLarge(TooLarge::terms(total + acc.len())));
                    }
                }
                acc.check_numbers()?;
                total += acc.len();
                data.push(acc);
            }
        }
        Ok(Matrix {
            rows: self.rows,
            cols: other.cols,
            data,
        })
    }

    /// The matrix, or an error when its entries together hold more than `limit` terms: the
    /// guard of every running product (symbolic rotations about changing axes grow
    /// exponentially), so that it is refused before memory runs out.
    pub(crate) fn within(self, limit: usize) -> Result<Matrix<Poly>, ProductError> {
        let terms: usize = self.entries().map(Poly::len).sum();
        if terms > limit {
            return Err(ProductError::TooLarge(TooLarge::terms(terms)));
        }
        Ok(self)
    }

    /// Every entry compacted to the textbook form.
    pub fn compact(&self) -> Matrix<Expr> {
        self.map(compact)
    }

    /// The n×n identity matrix.
    pub fn identity(n: usize) -> Matrix<Poly> {
        Matrix::from_fn(n, n, |i, j| Poly::int((i == j) as i64))
    }

    /// The inverse of a 4×4 homogeneous transform [R d; 0 1]: [Rᵀ −Rᵀd; 0 1]. `None` if the
    /// matrix is not 4×4 with last row 0 0 0 1.
    pub fn htm_inverse(&self) -> Option<Result<Matrix<Poly>, TooLarge>> {
        self.is_htm().then(|| self.htm_inverse_unchecked())
    }

    /// Whether the matrix is 4×4 with last row 0 0 0 1.
    pub(crate) fn is_htm(&self) -> bool {
        self.shape() == (4, 4) && (0..4).all(|j| *self.get(3, j) == Poly::int((j == 3) as i64))
    }

    fn htm_inverse_unchecked(&self) -> Result<Matrix<Poly>, TooLarge> {
        let mut rows = Vec::with_capacity(4);
        for i in 0..3 {
            let mut row: Vec<Poly> = (0..3).map(|j| self.get(j, i).clone()).collect();
            let mut t = Poly::zero();
            for k in 0..3 {
                t = t.sub(&self.get(k, i).mul(self.get(k, 3))?);
            }
            row.push(t.within_budget()?);
            rows.push(row);
        }
        rows.push(vec![Poly::zero(), Poly::zero(), Poly::zero(), Poly::int(1)]);
        Ok(Matrix::from_rows(rows))
    }
}

fn check(left: (usize, usize), right: (usize, usize)) -> Result<(), ShapeError> {
    if left.1 == right.0 {
        Ok(())
    } else {
        Err(ShapeError { left, right })
    }
}

#[cfg(test)]
mod tests {
    use super::*;
    use crate::algebra::lower::value;

    fn m(rows: &[&[&str]]) -> Matrix<Expr> {
        Matrix::from_rows(
            rows.iter()
                .map(|r| r.iter().map(|s| value(s).unwrap()).collect())
                .collect(),
        )
    }

    fn rz(a: &str) -> Matrix<Expr> {
        let c = format!("cos({a})");
        let s = format!("sin({a})");
        let ns = format!("-sin({a})");
        m(&[
            &[&c, &ns, "0", "0"],
            &[&s, &c, "0", "0"],
            &["0", "0", "1", "0"],
            &["0", "0", "0", "1"],
        ])
    }

    #[test]
    fn rz_adds_angles() {
        let ab = rz("a")
            .expand()
            .unwrap()
            .mul(&rz("b").expand().unwrap())
            .unwrap();
        assert_eq!(ab, rz("a + b").expand().unwrap());
        assert_eq!(ab.compact(), rz("a + b"));
    }

    #[test]
    fn shape_errors_name_both_shapes() {
        let a = Matrix::from_fn(4, 3, |_, _| Expr::int(1));
        let b = Matrix::from_fn(2, 2, |_, _| Expr::int(1));
        let e = a.product_expansion(&b).unwrap_err();
        assert_eq!(
            e.to_string(),
            "cannot multiply a 4×3 matrix by a 2×2 matrix: the first has 3 columns but the second has 2 rows"
        );
    }

    #[test]
    fn htm_inverse_times_htm_is_identity() {
        let t = m(&[
            &["cos(q)", "-sin(q)", "0", "a"],
            &["sin(q)", "cos(q)", "0", "b"],
            &["0", "0", "1", "d"],
            &["0", "0", "0", "1"],
        ])
        .expand()
        .unwrap();
        let inv = t.htm_inverse().unwrap().unwrap();
        assert_eq!(inv.mul(&t).unwrap(), Matrix::<Poly>::identity(4));
        assert_eq!(t.mul(&inv).unwrap(), Matrix::<Poly>::identity(4));
    }
}
