//! Velocity and statics in floating point, the independent side of their checks: the
//! Jacobian of a chain by central differences of the nalgebra chain (no symbolic entry in it),
//! the twist J q̇, the torques Jᵀ F, the joint rates of a twist (LU for a square block, the
//! pseudo-inverse by nalgebra's SVD for a redundant arm), and the manipulability ellipses of a
//! planar arm from the symmetric eigen-decomposition of J Jᵀ.

use nalgebra::{DMatrix, DVector, Matrix2, SymmetricEigen};

use crate::algebra::symbol::Symbol;
use crate::kinematics::dh::{Chain, Ends};
use crate::kinematics::dh_float::numeric_world;

/// The step of the central differences.
const STEP: f64 = 1e-6;

/// The 6×n Jacobian of the tool frame's origin in the world frame at `value`, by central
/// differences of the nalgebra chain: the linear rows from the position, the angular rows from
/// ω× = Ṙ Rᵀ.
pub(crate) fn numeric_jacobian(
    chain: &Chain,
    ends: &Ends,
    variables: &[Symbol],
    value: &dyn Fn(&Symbol) -> f64,
) -> DMatrix<f64> {
    let r = numeric_world(chain, ends, value);
    let mut j = DMatrix::zeros(6, variables.len());
    for (c, q) in variables.iter().enumerate() {
        let moved = |h: f64| {
            let v = |s: &Symbol| if s == q { value(s) + h } else { value(s) };
            numeric_world(chain, ends, &v)
        };
        let d = (moved(STEP) - moved(-STEP)) / (2.0 * STEP);
        let w = d.fixed_view::<3, 3>(0, 0) * r.fixed_view::<3, 3>(0, 0).transpose();
        let col = [
            d[(0, 3)],
            d[(1, 3)],
            d[(2, 3)],
            w[(2, 1)],
            w[(0, 2)],
            w[(1, 0)],
        ];
        for (row, x) in col.iter().enumerate() {
            j[(row, c)] = *x;
        }
    }
    j
}

/// The joint rates that give `xdot` in `rows` of `j`: the solution of the square block by LU,
/// or for more columns than rows the least-norm solution Jᵀ(JJᵀ)⁻¹ẋ by nalgebra's SVD
/// pseudo-inverse; `None` where the block is singular.
pub(crate) fn rates_of(j: &DMatrix<f64>, rows: &[usize], xdot: &[f64]) -> Option<DVector<f64>> {
    let b = DMatrix::from_fn(rows.len(), j.ncols(), |r, c| j[(rows[r], c)]);
    let x = DVector::from_column_slice(xdot);
    if b.nrows() == b.ncols() {
        b.lu().solve(&x)
    } else {
        let p = b.pseudo_inverse(1e-12).ok()?;
        Some(p * x)
    }
}

/// The manipulability ellipses of a planar arm at one configuration: the eigenvalues of
/// A = J Jᵀ (the 2×2 position block), largest first, and their unit eigenvectors. The velocity
/// ellipse {J q̇ : |q̇| = 1} has semi-axes √λ along them, the force ellipse {F : |Jᵀ F| = 1}
/// has semi-axes 1/√λ along the same directions.
#[derive(Clone, Debug, PartialEq)]
pub(crate) struct Ellipses {
    pub(crate) values: [f64; 2],
    pub(crate) vectors: [[f64; 2]; 2],
}

impl Ellipses {
    /// The velocity ellipse's semi-axes, √λ.
    pub(crate) fn velocity_axes(&self) -> [f64; 2] {
        self.values.map(f64::sqrt)
    }

    /// The force ellipse's semi-axes, 1/√λ.
    pub(crate) fn force_axes(&self) -> [f64; 2] {
        self.values.map(|l| 1.0 / l.sqrt())
    }

    /// The manipulability √det(J Jᵀ) = √(λ₁λ₂).
    pub(crate) fn manipulability(&self) -> f64 {
        (self.values[0] * self.values[1]).sqrt()
    }

    /// Points of an ellipse with the semi-axes `axes` along the eigenvectors, centred at `c`.
    pub(crate) fn outline(&self, axes: [f64; 2], c: (f64, f64), n: usize) -> Vec<(f64, f64)> {
        let [u, v] = self.vectors;
        (0..=n)
            .map(|k| {
                let t = std::f64::consts::TAU * k as f64 / n as f64;
                let (a, b) = (axes[0] * t.cos(), axes[1] * t.sin());
                (c.0 + a * u[0] + b * v[0], c.1 + a * u[1] + b * v[1])
            })
            .collect()
    }
}

/// The eigen-decomposition of the symmetric A = J Jᵀ, and its proof in floating point: each
/// vector is a unit eigenvector with its eigenvalue (|A v − λ v| small), the two orthogonal,
/// A⁻¹ v = v / λ (the force ellipse's axes are the reciprocals), λ₁λ₂ = det A. Returns the
/// largest residual relative to the largest eigenvalue, or the check that failed.
pub(crate) fn ellipses(a: Matrix2<f64>, tolerance: f64) -> Result<(Ellipses, f64), String> {
    let e = SymmetricEigen::new(a);
    let (mut i, mut k) = (0, 1);
    if e.eigenvalues[1] > e.eigenvalues[0] {
        (i, k) = (1, 0);
    }
    let values = [e.eigenvalues[i], e.eigenvalues[k]];
    if values[1] <= 0.0 || values.iter().any(|v| !v.is_finite()) {
        return Err("J Jᵀ is not positive definite: the arm is at a singular configuration".into());
    }
    let col = |c: usize| {
        let v = e.eigenvectors.column(c);
        // A fixed orientation, so that the page does not depend on nalgebra's sign choice.
        let s = if v[0] < 0.0 || (v[0] == 0.0 && v[1] < 0.0) {
            -1.0
        } else {
            1.0
        };
        [s * v[0], s * v[1]]
    };
    let vectors = [col(i), col(k)];
    let scale = values[0].max(1.0);
    let inverse = a
        .try_inverse()
        .ok_or("J Jᵀ has no inverse: the arm is at a singular configuration")?;
    let mut worst: f64 = 0.0;
    for (l, v) in values.iter().zip(&vectors) {
        let v = nalgebra::Vector2::new(v[0], v[1]);
        worst = worst.max((a * v - *l * v).norm() / scale);
        worst = worst.max((inverse * v - v / *l).norm() * values[1].min(1.0));
        worst = worst.max((v.norm() - 1.0).abs());
    }
    let [u, v] = vectors;
    worst = worst.max((u[0] * v[0] + u[1] * v[1]).abs());
    worst = worst.max((values[0] * values[1] - a.determinant()).abs() / (scale * scale));
    if worst > tolerance || !worst.is_finite() {
        return Err(format!(
            "the eigen-decomposition of J Jᵀ does not check: residual {worst:.3e}"
        ));
    }
    Ok((Ellipses { values, vectors }, worst))
}

#[cfg(test)]
mod tests {
    use super::*;

    #[test]
    fn ellipses_of_a_diagonal_block_are_its_axes() {
        let (e, _) = ellipses(Matrix2::new(4.0, 0.0, 0.0, 1.0), 1e-9).unwrap();
        assert_eq!(e.values, [4.0, 1.0]);
        assert_eq!(e.velocity_axes(), [2.0, 1.0]);
        assert_eq!(e.force_axes(), [0.5, 1.0]);
        assert_eq!(e.manipulability(), 2.0);
        assert!((e.vectors[0][0] - 1.0).abs() < 1e-12 && e.vectors[0][1].abs() < 1e-12);
    }

    #[test]
    fn a_singular_block_has_no_ellipses() {
        assert!(ellipses(Matrix2::new(1.0, 1.0, 1.0, 1.0), 1e-9).is_err());
    }

    #[test]
    fn rates_of_a_square_and_of_a_wide_block_give_the_twist_back() {
        let j = DMatrix::from_row_slice(2, 3, &[1.0, 2.0, 0.5, 0.0, 1.0, 3.0]);
        let q = rates_of(&j, &[0, 1], &[1.0, 2.0]).unwrap();
        assert!(((&j * &q) - DVector::from_column_slice(&[1.0, 2.0])).norm() < 1e-12);
        let sq = DMatrix::from_row_slice(2, 2, &[1.0, 2.0, 0.0, 1.0]);
        let q = rates_of(&sq, &[0, 1], &[3.0, 1.0]).unwrap();
        assert!((q[0] - 1.0).abs() < 1e-12 && (q[1] - 1.0).abs() < 1e-12);
    }
}
