//! The dynamics of a serial arm given by a DH chain and the inertial data of its links: the
//! joint torques τ = M(q) q̈ + C(q, q̇) q̇ + G(q), derived exactly twice.
//!
//! - [`inertial`]: each link's mass, centre of mass and inertia tensor (in the link's own DH
//!   frame), and what can be checked of a tensor (symmetric, positive semi-definite).
//! - [`lagrange`]: Euler–Lagrange, step by step: each centre of mass and its velocity
//!   Jacobians, the mass matrix, the potential energy, the Christoffel symbols, C and G.
//! - [`newton_euler`]: the recursive Newton–Euler algorithm in each link's frame, in the form of
//!   the chain's convention (Spong and Siciliano's for standard DH, Craig's for modified DH).
//! - [`properties`]: M = Mᵀ, Ṁ − 2C skew-symmetric, and τ by both methods identical, proven on
//!   the canonical forms.
//!
//! Joint rates and accelerations are symbols of their own, named after the joint variable
//! (`crate::algebra::symbol::time_derivative`: θ1 → `thetadot1`, `thetaddot1`, printed
//! θ̇₁, θ̈₁), and a time derivative is the chain rule, d/dt f = Σ ∂f/∂q_j q̇_j + ∂f/∂q̇_j q̈_j.
//! The world-frame quantities of the Lagrangian route are canonical in the chain's angle basis
//! (`crate::kinematics::basis`); the link-frame quantities of Newton–Euler in the joint angles.

pub mod inertial;
pub mod lagrange;
pub mod newton_euler;
pub mod properties;

use crate::algebra::expr::Expr;
use crate::algebra::matrix::Matrix;
use crate::algebra::number::Number;
use crate::algebra::poly::{Poly, TooLarge};
use crate::algebra::symbol::{Symbol, time_derivative};
use crate::kinematics::dh::{Chain, Ends, Joint};

pub use inertial::Body;

/// An arm: its chain, the frames at its ends, a body for each link and the gravity vector.
#[derive(Clone, Debug)]
pub struct Arm {
    /// The DH chain.
    pub chain: Chain,
    /// The base frame places frame {0} in the world; the tool frame carries no mass and does
    /// not enter the dynamics.
    pub ends: Ends,
    /// The inertial data of each link, in the link's own DH frame, one a link.
    pub bodies: Vec<Body>,
    /// The gravitational acceleration in the world frame (frame {0} without a base frame):
    /// `[0, 0, -g]` for z up.
    pub gravity: [Expr; 3],
}

/// A joint coordinate: the variable, its rate and acceleration, and how the link moves with it.
#[derive(Clone, Debug, PartialEq)]
pub struct Coordinate {
    /// The link (from 0) whose joint this is.
    pub link: usize,
    /// The type of the joint.
    pub joint: Joint,
    /// The joint variable q.
    pub q: Symbol,
    /// Its rate q̇.
    pub qd: Symbol,
    /// Its acceleration q̈.
    pub qdd: Symbol,
    /// ∂θ/∂q (revolute) or ∂d/∂q (prismatic): ±1 for the usual tables.
    pub rate: Poly,
}

impl Arm {
    /// The joint coordinates in link order.
    pub fn coordinates(&self) -> Result<Vec<Coordinate>, TooLarge> {
        let mut out = Vec::new();
        for (k, l) in self.chain.links.iter().enumerate() {
            let Some(q) = &l.variable else { continue };
            let rate = match l.joint {
                Joint::Prismatic => crate::algebra::diff::diff_poly(&l.d.expand()?, q)?,
                _ => Poly::int(l.theta.coefficient(q)),
            };
            out.push(Coordinate {
                link: k,
                joint: l.joint,
                q: q.clone(),
                qd: time_derivative(q, 1),
                qdd: time_derivative(q, 2),
                rate,
            });
        }
        Ok(out)
    }

    /// The gravity vector in frame {0}: g itself, or R_baseᵀ g with a base frame.
    pub(crate) fn gravity_in_base(&self) -> [Expr; 3] {
        match &self.ends.base {
            None => self.gravity.clone(),
            Some(f) => {
                let m = f.matrix();
                std::array::from_fn(|i| {
                    Expr::add(
                        (0..3)
                            .map(|k| Expr::mul(vec![m.get(k, i).clone(), self.gravity[k].clone()]))
                            .collect(),
                    )
                })
            }
        }
    }
}

/// A vector of three canonical polynomials.
pub type V3 = [Poly; 3];

pub(crate) fn zero3() -> V3 {
    [Poly::zero(), Poly::zero(), Poly::zero()]
}

pub(crate) fn add3(a: &V3, b: &V3) -> V3 {
    std::array::from_fn(|i| a[i].add(&b[i]))
}

pub(crate) fn sub3(a: &V3, b: &V3) -> V3 {
    std::array::from_fn(|i| a[i].sub(&b[i]))
}

pub(crate) fn scale3(a: &V3, k: &Poly) -> Result<V3, TooLarge> {
    Ok([a[0].mul(k)?, a[1].mul(k)?, a[2].mul(k)?])
}

pub(crate) fn cross(a: &V3, b: &V3) -> Result<V3, TooLarge> {
    Ok([
        a[1].mul(&b[2])?.sub(&a[2].mul(&b[1])?),
        a[2].mul(&b[0])?.sub(&a[0].mul(&b[2])?),
        a[0].mul(&b[1])?.sub(&a[1].mul(&b[0])?),
    ])
}

pub(crate) fn dot(a: &V3, b: &V3) -> Result<Poly, TooLarge> {
    let mut out = Poly::zero();
    for i in 0..3 {
        out.add_assign(&a[i].mul(&b[i])?, false);
    }
    Ok(out)
}

/// R·v for a 3×3 (or the upper-left block of a 4×4) matrix.
pub(crate) fn mat_vec(r: &Matrix<Poly>, v: &V3) -> Result<V3, TooLarge> {
    let row = |i: usize| -> Result<Poly, TooLarge> {
        let mut out = Poly::zero();
        for (k, x) in v.iter().enumerate() {
            out.add_assign(&r.get(i, k).mul(x)?, false);
        }
        Ok(out)
    };
    Ok([row(0)?, row(1)?, row(2)?])
}

/// Rᵀ·v for a 3×3 (or the upper-left block of a 4×4) matrix.
pub(crate) fn mat_t_vec(r: &Matrix<Poly>, v: &V3) -> Result<V3, TooLarge> {
    let col = |j: usize| -> Result<Poly, TooLarge> {
        let mut out = Poly::zero();
        for (k, x) in v.iter().enumerate() {
            out.add_assign(&r.get(k, j).mul(x)?, false);
        }
        Ok(out)
    };
    Ok([col(0)?, col(1)?, col(2)?])
}

/// Column j (0–3) of the upper three rows of a 4×4 transform.
pub(crate) fn column(t: &Matrix<Poly>, j: usize) -> V3 {
    [
        t.get(0, j).clone(),
        t.get(1, j).clone(),
        t.get(2, j).clone(),
    ]
}

/// The rotation block of a 4×4 transform.
pub(crate) fn rotation(t: &Matrix<Poly>) -> Matrix<Poly> {
    Matrix::from_fn(3, 3, |i, j| t.get(i, j).clone())
}

/// ½ as a polynomial.
pub(crate) fn half() -> Poly {
    Poly::constant(Number::ratio(1, 2))
}

/// The time derivative by the chain rule, d/dt f = Σ_j ∂f/∂q_j q̇_j + ∂f/∂q̇_j q̈_j, with the
/// partial derivatives `partial` takes (in the chain's angle basis or in the joint angles).
pub(crate) fn time_derivative_of(
    f: &Poly,
    coords: &[Coordinate],
    partial: &dyn Fn(&Poly, &Symbol) -> Result<Poly, TooLarge>,
) -> Result<Poly, TooLarge> {
    let mut out = Poly::zero();
    for c in coords {
        let dq = partial(f, &c.q)?;
        if !dq.is_zero() {
            out.add_assign(&dq.mul(&Poly::param(c.qd.clone()))?, false);
        }
        let dqd = crate::algebra::diff::diff_poly(f, &c.qd)?;
        if !dqd.is_zero() {
            out.add_assign(&dqd.mul(&Poly::param(c.qdd.clone()))?, false);
        }
    }
    Ok(out)
}

#[cfg(test)]
pub(crate) mod tests {
    use super::*;
    use crate::algebra::lower::{angle, value};
    use crate::kinematics::dh::{Convention, Link};

    /// A row: (joint, a, alpha, d, theta, mass, com, diagonal inertia).
    type Row<'a> = (
        Joint,
        &'a str,
        &'a str,
        &'a str,
        &'a str,
        &'a str,
        [&'a str; 3],
        [&'a str; 3],
    );

    /// An arm from rows.
    pub(crate) fn arm(convention: Convention, rows: &[Row], gravity: [&str; 3]) -> Arm {
        let v = |s: &str| value(s).unwrap();
        let links = rows
            .iter()
            .map(|(j, a, al, d, th, ..)| {
                Link::new(*j, v(a), angle(al).unwrap(), v(d), angle(th).unwrap()).unwrap()
            })
            .collect();
        let bodies = rows
            .iter()
            .map(|(.., m, c, i)| Body {
                mass: v(m),
                com: c.map(v),
                inertia: std::array::from_fn(|r| {
                    std::array::from_fn(|k| if r == k { v(i[r]) } else { Expr::int(0) })
                }),
            })
            .collect();
        Arm {
            chain: Chain { convention, links },
            ends: Ends::default(),
            bodies,
            gravity: gravity.map(v),
        }
    }

    /// Craig's planar 2R with point masses at the ends of its links (eq. 6.60), in both
    /// conventions: the masses sit at the origins of standard frames {1}, {2}, and at l1, l2
    /// along x of modified frames {1}, {2}.
    pub(crate) fn craig_2r(convention: Convention) -> Arm {
        let z = ["0", "0", "0"];
        match convention {
            Convention::Standard => arm(
                convention,
                &[
                    (Joint::Revolute, "l1", "0", "0", "theta1", "m1", z, z),
                    (Joint::Revolute, "l2", "0", "0", "theta2", "m2", z, z),
                ],
                ["0", "-g", "0"],
            ),
            Convention::Modified => arm(
                convention,
                &[
                    (
                        Joint::Revolute,
                        "0",
                        "0",
                        "0",
                        "theta1",
                        "m1",
                        ["l1", "0", "0"],
                        z,
                    ),
                    (
                        Joint::Revolute,
                        "l1",
                        "0",
                        "0",
                        "theta2",
                        "m2",
                        ["l2", "0", "0"],
                        z,
                    ),
                ],
                ["0", "-g", "0"],
            ),
        }
    }

    pub(crate) const CRAIG_6_60: [&str; 2] = [
        "m2*l2^2*(thetaddot1 + thetaddot2) + m2*l1*l2*cos(theta2)*(2*thetaddot1 + thetaddot2) + (m1 + m2)*l1^2*thetaddot1 - m2*l1*l2*sin(theta2)*thetadot2^2 - 2*m2*l1*l2*sin(theta2)*thetadot1*thetadot2 + m2*l2*g*cos(theta1 + theta2) + (m1 + m2)*l1*g*cos(theta1)",
        "m2*l1*l2*cos(theta2)*thetaddot1 + m2*l1*l2*sin(theta2)*thetadot1^2 + m2*l2*g*cos(theta1 + theta2) + m2*l2^2*(thetaddot1 + thetaddot2)",
    ];

    #[test]
    fn both_methods_give_craigs_two_link_arm_in_both_conventions() {
        for convention in [Convention::Standard, Convention::Modified] {
            let a = craig_2r(convention);
            let l = lagrange::lagrange(&a).unwrap();
            let ne = newton_euler::newton_euler(&a).unwrap();
            let proofs = properties::prove(&l, &ne).unwrap();
            for (k, tau) in CRAIG_6_60.iter().enumerate() {
                let want = value(tau).unwrap().expand().unwrap();
                assert_eq!(
                    ne.torque[k],
                    want,
                    "{convention:?}: τ{} by Newton–Euler",
                    k + 1
                );
                assert_eq!(
                    proofs.torque_ne[k],
                    l.basis.poly_to_basis(&want).unwrap(),
                    "{convention:?}: τ{}",
                    k + 1
                );
            }
        }
    }
}
