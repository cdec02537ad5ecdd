//! The recursive Newton–Euler algorithm, symbolically, every vector in its link's own frame {i}
//! and canonical in the joint angles. Gravity enters as an upward acceleration of the base,
//! v̇₀ = −g (g in frame {0}).
//!
//! With z = (0, 0, 1), R_i and p_i the rotation and translation of link i's transform (frame
//! {i} in frame {i−1}), s the rate ∂θ/∂q (or ∂d/∂q) of the joint, m_i, r_ci and I_i the link's
//! mass, centre of mass and inertia in {i}:
//!
//! **Standard DH** (Spong, Siciliano): joint i moves about z_{i−1}, which is b_i = R_iᵀ z in {i};
//! r_i = R_iᵀ p_i is the vector from o_{i−1} to o_i.
//!
//! ```text
//! ω_i = R_iᵀ (ω_{i−1} + s q̇_i z)                        (revolute; prismatic: R_iᵀ ω_{i−1})
//! ω̇_i = R_iᵀ (ω̇_{i−1} + s q̈_i z + ω_{i−1} × s q̇_i z)    (prismatic: R_iᵀ ω̇_{i−1})
//! v̇_i = R_iᵀ v̇_{i−1} + ω̇_i × r_i + ω_i × (ω_i × r_i)
//!       (prismatic: + R_iᵀ s q̈_i z + 2 ω_i × s q̇_i b_i)
//! v̇_ci = v̇_i + ω̇_i × r_ci + ω_i × (ω_i × r_ci)
//! f_i = R_{i+1} f_{i+1} + m_i v̇_ci
//! n_i = R_{i+1} n_{i+1} + r_i × R_{i+1} f_{i+1} + (r_i + r_ci) × m_i v̇_ci + I_i ω̇_i + ω_i × I_i ω_i
//! τ_i = s n_iᵀ b_i   (prismatic: s f_iᵀ b_i)
//! ```
//!
//! **Modified DH** (Craig eqs. 6.45–6.53): frame {i} sits on joint i's axis z.
//!
//! ```text
//! ω_i = R_iᵀ ω_{i−1} + s q̇_i z                                 (prismatic: R_iᵀ ω_{i−1})
//! ω̇_i = R_iᵀ ω̇_{i−1} + R_iᵀ ω_{i−1} × s q̇_i z + s q̈_i z       (prismatic: R_iᵀ ω̇_{i−1})
//! v̇_i = R_iᵀ (ω̇_{i−1} × p_i + ω_{i−1} × (ω_{i−1} × p_i) + v̇_{i−1})
//!       (prismatic: + 2 ω_i × s q̇_i z + s q̈_i z)
//! v̇_ci = ω̇_i × r_ci + ω_i × (ω_i × r_ci) + v̇_i
//! f_i = R_{i+1} f_{i+1} + m_i v̇_ci
//! n_i = I_i ω̇_i + ω_i × I_i ω_i + R_{i+1} n_{i+1} + r_ci × m_i v̇_ci + p_{i+1} × R_{i+1} f_{i+1}
//! τ_i = s n_iᵀ z   (prismatic: s f_iᵀ z)
//! ```
//!
//! n_i is the moment that link i − 1 exerts on link i about a point of joint i's axis (o_{i−1} in
//! the standard convention, o_i in the modified one), f_i the force.

use crate::algebra::matrix::Matrix;
use crate::algebra::poly::{Poly, TooLarge};
use crate::kinematics::dh::{Convention, Joint};
use crate::kinematics::dynamics::{
    Arm, V3, add3, column, cross, dot, mat_t_vec, mat_vec, rotation, scale3, zero3,
};

/// One link of the recursion, every vector in frame {i}.
#[derive(Clone, Debug)]
pub struct NeLink {
    /// ^{i−1}R_i and ^{i−1}p_i of the link's transform.
    pub rotation: Matrix<Poly>,
    /// ^{i−1}p_i, the origin of {i} in {i−1}.
    pub offset: V3,
    /// The joint axis in {i}: b_i = R_iᵀ z (standard) or z (modified).
    pub axis: V3,
    /// Outward: ω_i, ω̇_i, the acceleration v̇_i of the origin of {i}, and v̇_ci.
    pub omega: V3,
    /// ω̇_i.
    pub omega_dot: V3,
    /// v̇_i, the acceleration of the origin of {i}.
    pub accel: V3,
    /// v̇_ci, the acceleration of the centre of mass.
    pub accel_com: V3,
    /// The link's inertial force m_i v̇_ci and moment I_i ω̇_i + ω_i × I_i ω_i.
    pub force_inertial: V3,
    /// I_i ω̇_i + ω_i × I_i ω_i.
    pub moment_inertial: V3,
    /// Inward: the force and moment of link i − 1 on link i.
    pub force: V3,
    /// The moment of link i − 1 on link i.
    pub moment: V3,
}

/// The recursion and the joint torques.
#[derive(Clone, Debug)]
pub struct NewtonEuler {
    /// The DH convention of the chain.
    pub convention: Convention,
    /// g in frame {0}; the base accelerates by −g.
    pub gravity0: V3,
    /// The links of the recursion, from the base.
    pub links: Vec<NeLink>,
    /// τ, one a joint coordinate, canonical in the joint angles.
    pub torque: Vec<Poly>,
}

fn unit_z() -> V3 {
    [Poly::zero(), Poly::zero(), Poly::int(1)]
}

/// Runs the recursion on an arm.
pub fn newton_euler(arm: &Arm) -> Result<NewtonEuler, TooLarge> {
    let chain = &arm.chain;
    let coords = arm.coordinates()?;
    let g0 = arm.gravity_in_base();
    let gravity0: V3 = [g0[0].expand()?, g0[1].expand()?, g0[2].expand()?];
    let z = unit_z();
    let n = chain.links.len();
    let mut mats = Vec::with_capacity(n);
    for l in &chain.links {
        let a = l.matrix(chain.convention).expand()?;
        mats.push((rotation(&a), column(&a, 3)));
    }
    // Joint terms: (joint type, s q̇, s q̈) of each link.
    let joint_of = |i: usize| -> Result<(Joint, Poly, Poly), TooLarge> {
        match coords.iter().find(|c| c.link == i) {
            Some(c) => Ok((
                c.joint,
                c.rate.mul(&Poly::param(c.qd.clone()))?,
                c.rate.mul(&Poly::param(c.qdd.clone()))?,
            )),
            None => Ok((Joint::Fixed, Poly::zero(), Poly::zero())),
        }
    };
    let (mut w, mut wd) = (zero3(), zero3());
    let mut a = [gravity0[0].neg(), gravity0[1].neg(), gravity0[2].neg()];
    let mut links: Vec<NeLink> = Vec::with_capacity(n);
    let two = Poly::int(2);
    for (i, body) in arm.bodies.iter().enumerate() {
        let (r, p) = &mats[i];
        let (joint, rate, accel) = joint_of(i)?;
        let spin = scale3(&z, &rate)?;
        let spin_dot = scale3(&z, &accel)?;
        let (axis, omega, omega_dot, acc) = match chain.convention {
            Convention::Standard => {
                let b = mat_t_vec(r, &z)?;
                let off = mat_t_vec(r, p)?;
                let (omega, omega_dot) = if joint == Joint::Revolute {
                    let win = add3(&w, &spin);
                    let wdin = add3(&add3(&wd, &spin_dot), &cross(&w, &spin)?);
                    (mat_t_vec(r, &win)?, mat_t_vec(r, &wdin)?)
                } else {
                    (mat_t_vec(r, &w)?, mat_t_vec(r, &wd)?)
                };
                let mut acc = add3(
                    &add3(&mat_t_vec(r, &a)?, &cross(&omega_dot, &off)?),
                    &cross(&omega, &cross(&omega, &off)?)?,
                );
                if joint == Joint::Prismatic {
                    let slide = scale3(&cross(&omega, &scale3(&b, &rate)?)?, &two)?;
                    acc = add3(&add3(&acc, &mat_t_vec(r, &spin_dot)?), &slide);
                }
                (b, omega, omega_dot, acc)
            }
            Convention::Modified => {
                let w_in = mat_t_vec(r, &w)?;
                let (omega, omega_dot) = if joint == Joint::Revolute {
                    let omega = add3(&w_in, &spin);
                    let omega_dot =
                        add3(&add3(&mat_t_vec(r, &wd)?, &cross(&w_in, &spin)?), &spin_dot);
                    (omega, omega_dot)
                } else {
                    (w_in, mat_t_vec(r, &wd)?)
                };
                let inner = add3(&add3(&cross(&wd, p)?, &cross(&w, &cross(&w, p)?)?), &a);
                let mut acc = mat_t_vec(r, &inner)?;
                if joint == Joint::Prismatic {
                    let slide = scale3(&cross(&omega, &spin)?, &two)?;
                    acc = add3(&add3(&acc, &slide), &spin_dot);
                }
                (z.clone(), omega, omega_dot, acc)
            }
        };
        let r_c: V3 = [
            body.com[0].expand()?,
            body.com[1].expand()?,
            body.com[2].expand()?,
        ];
        let accel_com = add3(
            &add3(&acc, &cross(&omega_dot, &r_c)?),
            &cross(&omega, &cross(&omega, &r_c)?)?,
        );
        let m = body.mass.expand()?;
        let inertia = body.inertia_matrix().expand()?;
        let force_inertial = scale3(&accel_com, &m)?;
        let moment_inertial = add3(
            &mat_vec(&inertia, &omega_dot)?,
            &cross(&omega, &mat_vec(&inertia, &omega)?)?,
        );
        links.push(NeLink {
            rotation: r.clone(),
            offset: p.clone(),
            axis,
            omega: omega.clone(),
            omega_dot: omega_dot.clone(),
            accel: acc.clone(),
            accel_com,
            force_inertial,
            moment_inertial,
            force: zero3(),
            moment: zero3(),
        });
        w = omega;
        wd = omega_dot;
        a = acc;
    }
    // Inward.
    let (mut f_next, mut n_next) = (zero3(), zero3());
    for i in (0..n).rev() {
        let (r_next, p_next) = if i + 1 < n {
            (mats[i + 1].0.clone(), mats[i + 1].1.clone())
        } else {
            (Matrix::<Poly>::identity(3), zero3())
        };
        let f_out = mat_vec(&r_next, &f_next)?;
        let n_out = mat_vec(&r_next, &n_next)?;
        let l = &links[i];
        let r_c: V3 = [
            arm.bodies[i].com[0].expand()?,
            arm.bodies[i].com[1].expand()?,
            arm.bodies[i].com[2].expand()?,
        ];
        let force = add3(&f_out, &l.force_inertial);
        let moment = match chain.convention {
            Convention::Standard => {
                let off = mat_t_vec(&mats[i].0, &mats[i].1)?;
                add3(
                    &add3(&n_out, &cross(&off, &f_out)?),
                    &add3(
                        &cross(&add3(&off, &r_c), &l.force_inertial)?,
                        &l.moment_inertial,
                    ),
                )
            }
            Convention::Modified => add3(
                &add3(&l.moment_inertial, &n_out),
                &add3(&cross(&r_c, &l.force_inertial)?, &cross(&p_next, &f_out)?),
            ),
        };
        links[i].force = force.clone();
        links[i].moment = moment.clone();
        f_next = force;
        n_next = moment;
    }
    let mut torque = Vec::with_capacity(coords.len());
    for c in &coords {
        let l = &links[c.link];
        let along = if c.joint == Joint::Prismatic {
            &l.force
        } else {
            &l.moment
        };
        torque.push(dot(along, &l.axis)?.mul(&c.rate)?);
    }
    Ok(NewtonEuler {
        convention: chain.convention,
        gravity0,
        links,
        torque,
    })
}
