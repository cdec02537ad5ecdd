//! Euler–Lagrange, step by step (Spong ch. 7, Siciliano ch. 7, Craig ch. 6):
//!
//! 1. each link's centre of mass in frame {0}, p_ci = o_i + R_i r_ci (r_ci given in {i});
//! 2. its velocity Jacobians: J_vi by differentiating p_ci (and checked against the columns
//!    z_j × (p_ci − o_j), z_j that the joint axes give), J_ωi from the axes (z_j for a revolute
//!    joint j up to link i, 0 for a prismatic one);
//! 3. the mass matrix M = Σ m_i J_viᵀ J_vi + J_ωiᵀ R_i I_i R_iᵀ J_ωi, the kinetic energy
//!    K = ½ q̇ᵀ M q̇;
//! 4. the potential energy P = −Σ m_i gᵀ p_ci (g in frame {0}) and G = ∂P/∂q;
//! 5. the Christoffel symbols c_ijk = ½ (∂M_kj/∂q_i + ∂M_ki/∂q_j − ∂M_ij/∂q_k), the matrix
//!    C_kj = Σ_i c_ijk q̇_i, and τ = M q̈ + C q̇ + G;
//! 6. independently of the Christoffel symbols, Lagrange's equations by the chain rule,
//!    τ_k = d/dt ∂L/∂q̇_k − ∂L/∂q_k with L = K − P, which must give the same τ.
//!
//! Everything is canonical in the chain's angle basis.

use crate::algebra::matrix::{Matrix, ProductError};
use crate::algebra::poly::{Poly, TooLarge};
use crate::algebra::symbol::Symbol;
use crate::kinematics::basis::Basis;
use crate::kinematics::dh::{Convention, Joint};
use crate::kinematics::dynamics::{
    Arm, Coordinate, V3, add3, column, cross, dot, half, mat_vec, rotation, scale3, sub3,
    time_derivative_of, zero3,
};

/// What one link contributes, in frame {0}.
#[derive(Clone, Debug)]
pub struct LinkTerms {
    /// The link (from 0).
    pub link: usize,
    /// ⁰R_i and o_i.
    pub rotation: Matrix<Poly>,
    /// The origin o_i of frame {i}.
    pub origin: V3,
    /// The centre of mass p_ci.
    pub com: V3,
    /// 3×n: ∂p_ci/∂q_j, and the angular velocity Jacobian.
    pub jv: Matrix<Poly>,
    /// 3×n: the angular velocity Jacobian J_ωi.
    pub jw: Matrix<Poly>,
    /// The inertia tensor in the axes of frame {0}: R_i I_i R_iᵀ.
    pub inertia_base: Matrix<Poly>,
    /// m_i J_viᵀ J_vi + J_ωiᵀ R_i I_i R_iᵀ J_ωi.
    pub mass_part: Matrix<Poly>,
    /// −m_i gᵀ p_ci.
    pub potential: Poly,
}

/// The Euler–Lagrange derivation.
#[derive(Clone, Debug)]
pub struct Lagrange {
    pub(crate) basis: Basis,
    /// The joint coordinates, one a moving joint.
    pub coords: Vec<Coordinate>,
    /// g in frame {0}.
    pub gravity0: V3,
    /// The terms of each link.
    pub links: Vec<LinkTerms>,
    /// n×n.
    pub mass: Matrix<Poly>,
    /// ∂M/∂q_i for each coordinate i.
    pub mass_partials: Vec<Matrix<Poly>>,
    /// The kinetic energy T = ½ q̇ᵀ M q̇.
    pub kinetic: Poly,
    /// The potential energy P = Σ −m_i gᵀ p_ci.
    pub potential: Poly,
    /// c_ijk, indexed `[i][j][k]`.
    pub christoffel: Vec<Vec<Vec<Poly>>>,
    /// n×n, C_kj = Σ_i c_ijk q̇_i.
    pub coriolis: Matrix<Poly>,
    /// C q̇.
    pub velocity: Vec<Poly>,
    /// G = ∂P/∂q.
    pub gravity: Vec<Poly>,
    /// τ = M q̈ + C q̇ + G.
    pub torque: Vec<Poly>,
    /// τ by Lagrange's equations directly: d/dt ∂L/∂q̇ − ∂L/∂q.
    pub torque_direct: Vec<Poly>,
}

/// Why the derivation stopped.
#[derive(Clone, Debug, PartialEq, Eq, thiserror::Error)]
pub enum DynamicsError {
    /// A product of matrices that cannot be formed or expanded within the budgets.
    #[error(transparent)]
    Product(#[from] ProductError),
    /// The Jacobian of a centre of mass from differentiation and from the axes differ (a bug,
    /// reported as a failed check).
    #[error(
        "exact check failed: the velocity Jacobian of the centre of mass of link {link} from differentiation and from the joint axes differ at row {row}, column {col}"
    )]
    Disagree {
        /// The link (from 1).
        link: usize,
        /// The row of the entry (from 1).
        row: usize,
        /// The column of the entry, the joint (from 1).
        col: usize,
    },
}

impl From<TooLarge> for DynamicsError {
    fn from(e: TooLarge) -> Self {
        DynamicsError::Product(ProductError::TooLarge(e))
    }
}

/// A matrix whose entries may fail to be formed within the budgets.
pub(crate) fn try_matrix(
    rows: usize,
    cols: usize,
    mut f: impl FnMut(usize, usize) -> Result<Poly, TooLarge>,
) -> Result<Matrix<Poly>, TooLarge> {
    let mut out = Vec::with_capacity(rows);
    for i in 0..rows {
        let mut row = Vec::with_capacity(cols);
        for j in 0..cols {
            row.push(f(i, j)?);
        }
        out.push(row);
    }
    Ok(if rows == 0 {
        Matrix::from_fn(0, cols, |_, _| Poly::zero())
    } else {
        Matrix::from_rows(out)
    })
}

/// The canonical form of an expression in the basis.
pub(crate) fn in_basis(b: &Basis, e: &crate::algebra::expr::Expr) -> Result<Poly, TooLarge> {
    b.to_basis(e).expand()
}

/// Derives the dynamics of an arm by Euler–Lagrange.
#[allow(clippy::needless_range_loop)] // entries by row and column, as the formulas index them
pub fn lagrange(arm: &Arm) -> Result<Lagrange, DynamicsError> {
    let chain = &arm.chain;
    let fwd = chain.forward()?;
    let basis = fwd.basis.clone();
    let coords = arm.coordinates()?;
    let n = coords.len();
    let g0 = arm.gravity_in_base();
    let gravity0: V3 = [
        in_basis(&basis, &g0[0])?,
        in_basis(&basis, &g0[1])?,
        in_basis(&basis, &g0[2])?,
    ];
    // ⁰T_0 … ⁰T_n.
    let mut frames = vec![Matrix::<Poly>::identity(4)];
    frames.extend(fwd.partials.iter().cloned());
    // The frame whose z axis and origin joint j moves about.
    let axis_frame = |c: &Coordinate| match chain.convention {
        Convention::Standard => c.link,
        Convention::Modified => c.link + 1,
    };
    let mut links = Vec::with_capacity(chain.links.len());
    let mut mass = Matrix::from_fn(n, n, |_, _| Poly::zero());
    let mut potential = Poly::zero();
    for (i, body) in arm.bodies.iter().enumerate() {
        let t = &frames[i + 1];
        let r = rotation(t);
        let origin = column(t, 3);
        let r_c: V3 = [
            in_basis(&basis, &body.com[0])?,
            in_basis(&basis, &body.com[1])?,
            in_basis(&basis, &body.com[2])?,
        ];
        let com = add3(&origin, &mat_vec(&r, &r_c)?);
        let m = in_basis(&basis, &body.mass)?;
        let inertia = body.inertia_matrix().try_map(|e| in_basis(&basis, e))?;
        let inertia_base = r.mul(&inertia)?.mul(&r.transpose())?;
        // The columns of the Jacobians, joint by joint.
        let mut jv_cols: Vec<V3> = Vec::with_capacity(n);
        let mut jw_cols: Vec<V3> = Vec::with_capacity(n);
        for (j, c) in coords.iter().enumerate() {
            let by_diff: V3 = [
                basis.diff(&com[0], &c.q)?,
                basis.diff(&com[1], &c.q)?,
                basis.diff(&com[2], &c.q)?,
            ];
            let moves = c.link <= i;
            let f = &frames[axis_frame(c)];
            let z = column(f, 2);
            let (geometric, angular) = match (moves, c.joint) {
                (false, _) => (zero3(), zero3()),
                (true, Joint::Prismatic) => (scale3(&z, &c.rate)?, zero3()),
                (true, _) => {
                    let arm_vec = sub3(&com, &column(f, 3));
                    (
                        scale3(&cross(&z, &arm_vec)?, &c.rate)?,
                        scale3(&z, &c.rate)?,
                    )
                }
            };
            for row in 0..3 {
                if by_diff[row] != geometric[row] {
                    return Err(DynamicsError::Disagree {
                        link: i + 1,
                        row: row + 1,
                        col: j + 1,
                    });
                }
            }
            jv_cols.push(by_diff);
            jw_cols.push(angular);
        }
        let jv = Matrix::from_fn(3, n, |r, c| jv_cols[c][r].clone());
        let jw = Matrix::from_fn(3, n, |r, c| jw_cols[c][r].clone());
        let linear = jv.transpose().mul(&jv)?;
        let angular = jw.transpose().mul(&inertia_base)?.mul(&jw)?;
        let part = try_matrix(n, n, |a, b| {
            Ok(linear.get(a, b).mul(&m)?.add(angular.get(a, b)))
        })?;
        mass = Matrix::from_fn(n, n, |a, b| mass.get(a, b).add(part.get(a, b)));
        let pot = dot(&gravity0, &com)?.mul(&m)?.neg();
        potential = potential.add(&pot);
        links.push(LinkTerms {
            link: i,
            rotation: r,
            origin,
            com,
            jv,
            jw,
            inertia_base,
            mass_part: part,
            potential: pot,
        });
    }
    let partial = |p: &Poly, x: &Symbol| basis.diff(p, x);
    let mass_partials: Vec<Matrix<Poly>> = coords
        .iter()
        .map(|c| mass.try_map(|e| partial(e, &c.q)))
        .collect::<Result<_, _>>()?;
    let qd: Vec<Poly> = coords.iter().map(|c| Poly::param(c.qd.clone())).collect();
    let qdd: Vec<Poly> = coords.iter().map(|c| Poly::param(c.qdd.clone())).collect();
    // K = ½ q̇ᵀ M q̇.
    let mut kinetic = Poly::zero();
    for a in 0..n {
        for b in 0..n {
            kinetic.add_assign(&mass.get(a, b).mul(&qd[a])?.mul(&qd[b])?, false);
        }
    }
    let kinetic = kinetic.mul(&half())?;
    let gravity: Vec<Poly> = coords
        .iter()
        .map(|c| partial(&potential, &c.q))
        .collect::<Result<_, _>>()?;
    // c_ijk = ½ (∂M_kj/∂q_i + ∂M_ki/∂q_j − ∂M_ij/∂q_k).
    let mut christoffel = vec![vec![vec![Poly::zero(); n]; n]; n];
    for i in 0..n {
        for j in 0..n {
            for k in 0..n {
                let s = mass_partials[i]
                    .get(k, j)
                    .add(mass_partials[j].get(k, i))
                    .sub(mass_partials[k].get(i, j));
                christoffel[i][j][k] = s.mul(&half())?;
            }
        }
    }
    let coriolis = try_matrix(n, n, |k, j| {
        let mut e = Poly::zero();
        for (i, rate) in qd.iter().enumerate() {
            e.add_assign(&christoffel[i][j][k].mul(rate)?, false);
        }
        Ok(e)
    })?;
    let mut velocity = Vec::with_capacity(n);
    let mut torque = Vec::with_capacity(n);
    for k in 0..n {
        let mut h = Poly::zero();
        let mut inertial = Poly::zero();
        for j in 0..n {
            h.add_assign(&coriolis.get(k, j).mul(&qd[j])?, false);
            inertial.add_assign(&mass.get(k, j).mul(&qdd[j])?, false);
        }
        torque.push(inertial.add(&h).add(&gravity[k]));
        velocity.push(h);
    }
    // Lagrange's equations by the chain rule.
    let lagrangian = kinetic.sub(&potential);
    let mut torque_direct = Vec::with_capacity(n);
    for c in &coords {
        let momentum = crate::algebra::diff::diff_poly(&lagrangian, &c.qd)?;
        let rate = time_derivative_of(&momentum, &coords, &partial)?;
        torque_direct.push(rate.sub(&partial(&lagrangian, &c.q)?));
    }
    Ok(Lagrange {
        basis,
        coords,
        gravity0,
        links,
        mass,
        mass_partials,
        kinetic,
        potential,
        christoffel,
        coriolis,
        velocity,
        gravity,
        torque,
        torque_direct,
    })
}
