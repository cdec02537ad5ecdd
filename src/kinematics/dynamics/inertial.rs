//! Inertial data: a link's mass, its centre of mass and its inertia tensor about the centre of
//! mass, both in the link's own DH frame {i}; and what can be checked of a tensor before any
//! derivation: symmetry (exactly), and positive semi-definiteness (by its eigenvalues when it is
//! numeric; where it has symbols, what its form shows, the rest an assumption said on the page).

use crate::algebra::expr::Expr;
use crate::algebra::matrix::Matrix;
use crate::algebra::poly::Poly;

/// A link's inertial data, in the link's DH frame {i}.
#[derive(Clone, Debug)]
pub struct Body {
    /// The mass m_i.
    pub mass: Expr,
    /// The centre of mass, from the origin of frame {i}, in its axes.
    pub com: [Expr; 3],
    /// The inertia tensor about the centre of mass, in the axes of frame {i}.
    pub inertia: [[Expr; 3]; 3],
}

impl Body {
    /// Whether the link carries nothing: no mass and no inertia.
    pub fn is_empty(&self) -> bool {
        self.mass.is_zero() && self.inertia.iter().flatten().all(Expr::is_zero)
    }

    /// Whether the inertia tensor is diagonal (as written).
    pub fn is_diagonal(&self) -> bool {
        (0..3).all(|i| (0..3).all(|j| i == j || self.inertia[i][j].is_zero()))
    }

    /// The inertia tensor as a matrix.
    pub(crate) fn inertia_matrix(&self) -> Matrix<Expr> {
        Matrix::from_fn(3, 3, |i, j| self.inertia[i][j].clone())
    }

    /// Every expression of the body: the mass, the centre of mass, the tensor.
    pub(crate) fn exprs(&self) -> impl Iterator<Item = &Expr> {
        std::iter::once(&self.mass)
            .chain(self.com.iter())
            .chain(self.inertia.iter().flatten())
    }
}

/// What is known of an inertia tensor that passed the checks.
#[derive(Clone, Copy, Debug, PartialEq, Eq)]
pub enum Definiteness {
    /// Numeric, and its eigenvalues are ≥ 0: positive semi-definite.
    Proven,
    /// Diagonal, each entry a number ≥ 0 or a sum of products of symbols with positive
    /// coefficients: positive semi-definite when the symbols are positive (masses, lengths,
    /// moments of inertia).
    PositiveSymbols,
    /// Off-diagonal entries with symbols: positive semi-definite is assumed, not checked (what
    /// could be checked, the numeric diagonal entries and 2×2 blocks, was).
    Assumed,
}

/// Why an inertia tensor is refused.
#[derive(Clone, Debug, PartialEq)]
pub enum InertiaError {
    /// Entry (row, col) differs from entry (col, row), counted from 0.
    NotSymmetric {
        /// The row of the entry.
        row: usize,
        /// The column of the entry.
        col: usize,
    },
    /// A numeric tensor with a negative eigenvalue.
    NegativeEigenvalue {
        /// The eigenvalue.
        eigenvalue: f64,
    },
    /// A diagonal entry (counted from 0) that is negative: a number below 0, or a form whose
    /// every coefficient is negative (negative for any positive values of its symbols).
    NegativeDiagonal {
        /// The index of the entry on the diagonal.
        index: usize,
    },
    /// A numeric 2×2 block (rows and columns i, j) with a negative determinant.
    NegativeMinor {
        /// The first row and column of the block.
        i: usize,
        /// The second row and column of the block.
        j: usize,
    },
}

/// Whether an expression is a number, and its value.
fn numeric(e: &Expr) -> Option<f64> {
    e.symbols().is_empty().then(|| e.eval(&|_| f64::NAN))
}

/// The sign an expression has for positive values of its symbols, if its form shows one:
/// `Some(true)` when every coefficient of its canonical form is positive (or it is zero),
/// `Some(false)` when every one is negative, `None` otherwise (or when it has sines and cosines,
/// whose sign the form does not show).
pub(crate) fn sign_for_positive_symbols(e: &Expr) -> Option<bool> {
    let p: Poly = e.expand().ok()?;
    if p.is_zero() {
        return Some(true);
    }
    let mut signs = Vec::new();
    for (m, c) in p.terms() {
        if m.0
            .iter()
            .any(|(a, _)| !matches!(a, crate::algebra::poly::Atom::Param(_)))
        {
            return None;
        }
        if c.terms().len() != 1 {
            return None;
        }
        signs.push(!c.looks_negative());
    }
    if signs.iter().all(|s| *s) {
        Some(true)
    } else if signs.iter().all(|s| !*s) {
        Some(false)
    } else {
        None
    }
}

/// Checks an inertia tensor: symmetric exactly, and positive semi-definite as far as its form
/// allows ([`Definiteness`]). Numeric eigenvalues may fall below 0 by rounding: an eigenvalue is
/// negative when below −10⁻¹² of the largest one's size (or of 1).
#[allow(clippy::needless_range_loop)] // entries by row and column, as a tensor is read
pub fn check_inertia(t: &[[Expr; 3]; 3]) -> Result<Definiteness, InertiaError> {
    for row in 0..3 {
        for col in row + 1..3 {
            let (a, b) = (t[row][col].expand(), t[col][row].expand());
            if a.is_err() || b.is_err() || a != b {
                return Err(InertiaError::NotSymmetric { row, col });
            }
        }
    }
    let values: Vec<Option<f64>> = t.iter().flatten().map(numeric).collect();
    if values.iter().all(Option::is_some) {
        let m = nalgebra::Matrix3::from_fn(|i, j| values[3 * i + j].unwrap_or(f64::NAN));
        let eig = nalgebra::SymmetricEigen::new(m).eigenvalues;
        let scale = eig.iter().fold(1.0f64, |a, x| a.max(x.abs()));
        let least = eig.iter().copied().fold(f64::INFINITY, f64::min);
        if least.is_nan() || least < -1e-12 * scale {
            return Err(InertiaError::NegativeEigenvalue { eigenvalue: least });
        }
        return Ok(Definiteness::Proven);
    }
    for (index, row) in t.iter().enumerate() {
        let d = &row[index];
        match numeric(d) {
            Some(v) if v < 0.0 => return Err(InertiaError::NegativeDiagonal { index }),
            Some(_) => {}
            None => {
                if sign_for_positive_symbols(d) == Some(false) {
                    return Err(InertiaError::NegativeDiagonal { index });
                }
            }
        }
    }
    let diagonal = (0..3).all(|i| (0..3).all(|j| i == j || t[i][j].is_zero()));
    if diagonal {
        let positive = (0..3).all(|i| sign_for_positive_symbols(&t[i][i]) == Some(true));
        return Ok(if positive {
            Definiteness::PositiveSymbols
        } else {
            Definiteness::Assumed
        });
    }
    for i in 0..3 {
        for j in i + 1..3 {
            let block = [&t[i][i], &t[i][j], &t[j][j]].map(numeric);
            if let [Some(a), Some(b), Some(c)] = block
                && a * c - b * b < -1e-12 * (a * c).abs().max(b * b).max(1.0)
            {
                return Err(InertiaError::NegativeMinor { i, j });
            }
        }
    }
    Ok(Definiteness::Assumed)
}

#[cfg(test)]
mod tests {
    use super::*;
    use crate::algebra::lower::value;

    fn tensor(rows: [[&str; 3]; 3]) -> [[Expr; 3]; 3] {
        rows.map(|r| r.map(|e| value(e).unwrap()))
    }

    #[test]
    fn tensors_are_checked_as_far_as_their_form_allows() {
        type Case = ([[&'static str; 3]; 3], Result<Definiteness, InertiaError>);
        let cases: &[Case] = &[
            (
                [["0.13", "0", "0"], ["0", "0.524", "0"], ["0", "0", "0.539"]],
                Ok(Definiteness::Proven),
            ),
            (
                [["2", "1", "0"], ["1", "2", "0"], ["0", "0", "1"]],
                Ok(Definiteness::Proven),
            ),
            (
                [["1", "2", "0"], ["2", "1", "0"], ["0", "0", "1"]],
                Err(InertiaError::NegativeEigenvalue { eigenvalue: -1.0 }),
            ),
            (
                [["1", "0.5", "0"], ["0.4", "1", "0"], ["0", "0", "1"]],
                Err(InertiaError::NotSymmetric { row: 0, col: 1 }),
            ),
            (
                [
                    ["0", "0", "0"],
                    ["0", "m1*L1^2/12", "0"],
                    ["0", "0", "m1*L1^2/12"],
                ],
                Ok(Definiteness::PositiveSymbols),
            ),
            (
                [["Ixx1", "0", "0"], ["0", "Iyy1", "0"], ["0", "0", "-Izz1"]],
                Err(InertiaError::NegativeDiagonal { index: 2 }),
            ),
            (
                [["a - b", "0", "0"], ["0", "1", "0"], ["0", "0", "1"]],
                Ok(Definiteness::Assumed),
            ),
            (
                [["1", "2", "c"], ["2", "1", "0"], ["c", "0", "1"]],
                Err(InertiaError::NegativeMinor { i: 0, j: 1 }),
            ),
            (
                [["a", "b", "0"], ["b", "a", "0"], ["0", "0", "a"]],
                Ok(Definiteness::Assumed),
            ),
        ];
        for (rows, want) in cases {
            let got = check_inertia(&tensor(*rows));
            match (&got, want) {
                (
                    Err(InertiaError::NegativeEigenvalue { eigenvalue: a }),
                    Err(InertiaError::NegativeEigenvalue { eigenvalue: b }),
                ) => assert!((a - b).abs() < 1e-12, "{rows:?}: {got:?}"),
                _ => assert_eq!(&got, want, "{rows:?}"),
            }
        }
    }
}
