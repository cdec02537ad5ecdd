//! The properties a student is taught to check, proven on the canonical forms (exactly): the
//! mass matrix is symmetric, Ṁ − 2C is skew-symmetric (so q̇ᵀ(Ṁ − 2C)q̇ = 0: the Coriolis and
//! centrifugal forces do no work), and the torques of Newton–Euler are those of Euler–Lagrange,
//! which are also those of Lagrange's equations taken directly. That M is positive definite
//! is a numeric check at sampled configurations (see `verify::dynamics`).

use crate::algebra::matrix::Matrix;
use crate::algebra::poly::{Poly, TooLarge};
use crate::kinematics::dynamics::lagrange::{Lagrange, try_matrix};
use crate::kinematics::dynamics::newton_euler::NewtonEuler;

/// The proven properties, with what the page shows of them.
#[derive(Clone, Debug)]
pub struct Proofs {
    /// Ṁ = Σ_i ∂M/∂q_i q̇_i, by the chain rule.
    pub mass_dot: Matrix<Poly>,
    /// Ṁ − 2C, skew-symmetric.
    pub skew: Matrix<Poly>,
    /// Newton–Euler's torques in the chain's angle basis (identical to Lagrange's).
    pub torque_ne: Vec<Poly>,
    /// How many entries and canonical terms the proofs compared.
    pub entries: usize,
    /// The canonical terms compared.
    pub terms: usize,
}

/// A property that does not hold (a bug of a derivation: a failed check).
#[derive(Clone, Debug, PartialEq, Eq, thiserror::Error)]
pub enum PropertyFailure {
    /// The mass matrix is not symmetric at an entry.
    #[error("exact check failed: the mass matrix is not symmetric at ({row}, {col})")]
    NotSymmetric {
        /// The row of the entry (from 1).
        row: usize,
        /// The column of the entry (from 1).
        col: usize,
    },
    /// Ṁ − 2C is not skew-symmetric at an entry.
    #[error("exact check failed: Ṁ − 2C is not skew-symmetric at ({row}, {col})")]
    NotSkew {
        /// The row of the entry (from 1).
        row: usize,
        /// The column of the entry (from 1).
        col: usize,
    },
    /// Newton–Euler and Euler–Lagrange give a joint different torques.
    #[error(
        "exact check failed: the torque of joint {joint} by Newton–Euler differs from the one by Euler–Lagrange"
    )]
    Methods {
        /// The joint (from 1).
        joint: usize,
    },
    /// The torque from the Christoffel symbols differs from Lagrange's equations taken directly.
    #[error(
        "exact check failed: the torque of joint {joint} from the Christoffel symbols differs from the one by Lagrange's equations taken directly"
    )]
    Direct {
        /// The joint (from 1).
        joint: usize,
    },
    /// The properties are too large to prove exactly.
    #[error("the properties are too large to prove exactly: {0}")]
    TooLarge(TooLarge),
}

impl From<TooLarge> for PropertyFailure {
    fn from(e: TooLarge) -> Self {
        PropertyFailure::TooLarge(e)
    }
}

/// Proves the properties of a Lagrangian derivation and its agreement with Newton–Euler.
pub fn prove(l: &Lagrange, ne: &NewtonEuler) -> Result<Proofs, PropertyFailure> {
    let n = l.coords.len();
    let (mut entries, mut terms) = (0, 0);
    for row in 0..n {
        for col in row + 1..n {
            if l.mass.get(row, col) != l.mass.get(col, row) {
                return Err(PropertyFailure::NotSymmetric {
                    row: row + 1,
                    col: col + 1,
                });
            }
            entries += 1;
            terms += l.mass.get(row, col).len();
        }
    }
    let rates: Vec<Poly> = l.coords.iter().map(|c| Poly::param(c.qd.clone())).collect();
    let mass_dot = try_matrix(n, n, |a, b| {
        let mut e = Poly::zero();
        for (i, r) in rates.iter().enumerate() {
            e.add_assign(&l.mass_partials[i].get(a, b).mul(r)?, false);
        }
        Ok(e)
    })?;
    let two = Poly::int(2);
    let skew = try_matrix(n, n, |a, b| {
        Ok(mass_dot.get(a, b).sub(&l.coriolis.get(a, b).mul(&two)?))
    })?;
    for row in 0..n {
        for col in row..n {
            if !skew.get(row, col).add(skew.get(col, row)).is_zero() {
                return Err(PropertyFailure::NotSkew {
                    row: row + 1,
                    col: col + 1,
                });
            }
            entries += 1;
            terms += skew.get(row, col).len();
        }
    }
    let mut torque_ne = Vec::with_capacity(n);
    for k in 0..n {
        let t = l.basis.poly_to_basis(&ne.torque[k])?;
        if t != l.torque[k] {
            return Err(PropertyFailure::Methods { joint: k + 1 });
        }
        if l.torque_direct[k] != l.torque[k] {
            return Err(PropertyFailure::Direct { joint: k + 1 });
        }
        entries += 2;
        terms += 2 * t.len();
        torque_ne.push(t);
    }
    Ok(Proofs {
        mass_dot,
        skew,
        torque_ne,
        entries,
        terms,
    })
}
