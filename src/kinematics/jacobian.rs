//! The geometric Jacobian of a DH chain, derived twice: from the joint axes (revolute columns
//! z × (p_n − o), z; prismatic columns z, 0) and, for the linear part, by differentiating the
//! closed-form position; the two must have identical canonical forms.
//!
//! Joint i turns about z_{i−1} through o_{i−1} in the standard convention, and about z_i
//! through o_i in the modified (Craig) one, where frame i sits on joint i's axis.
//!
//! Both derivations work in the chain's angle basis (`crate::kinematics::basis`), where the
//! frames are the forward kinematics' own partial products, already small. The cross product is
//! taken in the joint's frame, where the axis is (0, 0, 1) and the point is the position of
//! the rest of the chain: z × (p − o) = R·(−y, x, 0) with (x, y) from ⁱp = A_{i+1}⋯A_n·p_tool, so
//! no large products cancel. A base frame rotates the whole Jacobian of frame {0}:
//! J_W = diag(R_b, R_b)·J_0.

use crate::algebra::angle::AngleForm;
use crate::algebra::compact::compact_mapped;
use crate::algebra::diff::diff_poly;
use crate::algebra::expr::Expr;
use crate::algebra::matrix::{Matrix, ProductError};
use crate::algebra::number::Number;
use crate::algebra::poly::{Poly, TooLarge};
use crate::algebra::symbol::Symbol;
use crate::kinematics::basis::Basis;
use crate::kinematics::dh::{Chain, Convention, Ends, Forward, Joint, World};

/// A column of the Jacobian: where its joint's axis comes from.
#[derive(Clone, Debug)]
pub(crate) struct Axis {
    pub(crate) variable: Symbol,
    pub(crate) joint: Joint,
    /// The frame whose z axis and origin the joint moves about (i − 1 or i).
    pub(crate) frame: usize,
    /// ∂θ/∂q (revolute) or ∂d/∂q (prismatic): ±1 for the usual tables; the column is the
    /// axis's velocity times this rate. Free of joint angles, so the same in every basis.
    pub(crate) rate: Poly,
    /// The axis z and origin o of that frame, in the world frame, canonical in the basis.
    pub(crate) z: [Poly; 3],
    pub(crate) origin: [Poly; 3],
}

/// The derived Jacobian.
#[derive(Clone, Debug)]
pub struct Jacobian {
    pub(crate) axes: Vec<Axis>,
    /// The chain's angle basis, in which every canonical form here is written.
    pub(crate) basis: Basis,
    /// The chain, for the determinant of a six-row block (see [`square_block`]).
    chain: Chain,
    /// 6×n, rows (v_x, v_y, v_z, ω_x, ω_y, ω_z), canonical in the basis.
    pub(crate) canonical: Matrix<Poly>,
    /// With a base frame: the Jacobian of the same point in frame {0} and the base's rotation
    /// R_b, canonical in the basis, so that `canonical` = diag(R_b, R_b)·J_0.
    pub(crate) in_frame_zero: Option<(Matrix<Poly>, Matrix<Poly>)>,
    /// The same, compacted (in the joint angles).
    pub compact: Matrix<Expr>,
    /// 3×n, ∂p_n/∂q_j by differentiation of the closed form, canonical in the basis.
    pub by_differentiation: Matrix<Poly>,
}

impl Jacobian {
    /// The canonical Jacobian in the joint angles themselves (expanded on demand: larger than
    /// the form in the basis), to compare the Jacobians of two chains whose bases differ.
    pub fn in_joint_angles(&self) -> Result<Matrix<Poly>, TooLarge> {
        self.canonical.try_map(|p| self.basis.to_joint_angles(p))
    }

    /// The axes with z and o written in the joint angles (expanded like
    /// [`Jacobian::in_joint_angles`]), for reasoning whose sines and cosines must be the joints'.
    pub(crate) fn axes_in_joint_angles(&self) -> Result<Vec<Axis>, TooLarge> {
        let expand = |v: &[Poly; 3]| -> Result<[Poly; 3], TooLarge> {
            Ok([
                self.basis.to_joint_angles(&v[0])?,
                self.basis.to_joint_angles(&v[1])?,
                self.basis.to_joint_angles(&v[2])?,
            ])
        };
        self.axes
            .iter()
            .map(|a| {
                Ok(Axis {
                    z: expand(&a.z)?,
                    origin: expand(&a.origin)?,
                    ..a.clone()
                })
            })
            .collect()
    }
}

/// The two derivations of the linear part disagree (a bug, reported as a failed check).
#[derive(Clone, Debug, PartialEq, Eq, thiserror::Error)]
#[error("the linear part from the axes and from differentiation differ at row {row}, column {col}")]
pub struct Disagreement {
    pub(crate) row: usize,
    pub(crate) col: usize,
}

/// Why a Jacobian could not be derived.
#[derive(Clone, Debug, PartialEq, Eq, thiserror::Error)]
pub enum JacobianError {
    /// A product of matrices that cannot be formed or expanded within the budgets.
    #[error(transparent)]
    Product(#[from] ProductError),
    /// Two derivations of the linear part disagree.
    #[error(transparent)]
    Disagree(#[from] Disagreement),
}

impl From<TooLarge> for JacobianError {
    fn from(e: TooLarge) -> Self {
        JacobianError::Product(ProductError::TooLarge(e))
    }
}

fn column(t: &Matrix<Poly>, j: usize) -> [Poly; 3] {
    [
        t.get(0, j).clone(),
        t.get(1, j).clone(),
        t.get(2, j).clone(),
    ]
}

/// a·x + b·y, entry by entry.
fn combine(a: &Poly, x: &[Poly; 3], b: &Poly, y: &[Poly; 3]) -> Result<[Poly; 3], TooLarge> {
    let one = |k: usize| -> Result<Poly, TooLarge> {
        let mut p = a.mul(&x[k])?;
        p.add_assign(&b.mul(&y[k])?, false);
        p.within_budget()
    };
    Ok([one(0)?, one(1)?, one(2)?])
}

/// R·v for a 3×3 block R of a canonical matrix.
fn rotate(r: &Matrix<Poly>, v: &[Poly; 3]) -> Result<[Poly; 3], TooLarge> {
    let row = |i: usize| -> Result<Poly, TooLarge> {
        let mut p = Poly::zero();
        for (k, x) in v.iter().enumerate() {
            if !x.is_zero() && !r.get(i, k).is_zero() {
                p.add_assign(&r.get(i, k).mul(x)?, false);
            }
        }
        p.within_budget()
    };
    Ok([row(0)?, row(1)?, row(2)?])
}

/// Derives the Jacobian of a chain with respect to its joint variables, in link order.
pub fn jacobian(chain: &Chain) -> Result<Jacobian, JacobianError> {
    jacobian_with(chain, &Ends::default())
}

/// The Jacobian of the tool frame's origin, in the world frame, of a chain between its base
/// and tool frames: the axes are the DH frames' carried by the base (z_w = R_base·z,
/// o_w = base·o), the point is the tool origin p = base·⁰T_n·p_tool. The tool's rotation does
/// not change ω, its offset moves the point.
pub fn jacobian_with(chain: &Chain, ends: &Ends) -> Result<Jacobian, JacobianError> {
    let fwd = chain.forward()?;
    let world = fwd.world(ends)?;
    jacobian_of(chain, ends, &fwd, &world)
}

/// [`jacobian_with`] from the chain's forward kinematics and whole transform, already derived.
pub(crate) fn jacobian_of(
    chain: &Chain,
    ends: &Ends,
    fwd: &Forward,
    world: &World,
) -> Result<Jacobian, JacobianError> {
    let basis = &fwd.basis;
    let in_basis = |m: Matrix<Expr>| m.map(|e| basis.to_basis(e)).expand();
    // The position of the tool point in each frame f: ᶠp = A_{f+1}⋯A_n·p_tool, built from the
    // end, so that each step multiplies one small link matrix by a column.
    let mut tail = match &ends.tool {
        Some(f) => {
            let t = in_basis(f.matrix())?;
            Matrix::from_fn(4, 1, |i, _| t.get(i, 3).clone())
        }
        None => Matrix::from_fn(4, 1, |i, _| Poly::int(i64::from(i == 3))),
    };
    let mut tails = vec![tail.clone()];
    for link in chain.links.iter().rev() {
        tail = in_basis(link.matrix(chain.convention))?.mul(&tail)?;
        tails.push(tail.clone());
    }
    tails.reverse();
    // ⁰T_f for f = 0 … n: the forward kinematics' partial products.
    let identity = Matrix::<Poly>::identity(4);
    let frame = |f: usize| {
        if f == 0 {
            &identity
        } else {
            &fwd.partials[f - 1]
        }
    };

    // J_0, column by column: the joint's axis and the point in its own frame.
    let mut axes = Vec::new();
    let mut cols: Vec<[Poly; 6]> = Vec::new();
    for (i, link) in chain.links.iter().enumerate() {
        let Some(var) = &link.variable else { continue };
        let f = match chain.convention {
            Convention::Standard => i,
            Convention::Modified => i + 1,
        };
        // ∂θ/∂q (revolute) or ∂d/∂q (prismatic): ±1 for the usual tables.
        let rate = match link.joint {
            Joint::Prismatic => diff_poly(&link.d.expand()?, var)?,
            _ => Poly::int(link.theta.coefficient(var)),
        };
        let t = frame(f);
        let z = column(t, 2);
        let scale = |v: &[Poly; 3]| -> Result<[Poly; 3], TooLarge> {
            Ok([v[0].mul(&rate)?, v[1].mul(&rate)?, v[2].mul(&rate)?])
        };
        let (lin, ang) = match link.joint {
            Joint::Prismatic => (scale(&z)?, [Poly::zero(), Poly::zero(), Poly::zero()]),
            _ => {
                // z × (p − o) = R·(e_z × ᶠp) = −y·x̂ + x·ŷ, with x̂, ŷ the frame's axes.
                let (x, y) = (tails[f].get(0, 0), tails[f].get(1, 0));
                let v = combine(&y.neg(), &column(t, 0), x, &column(t, 1))?;
                (scale(&v)?, scale(&z)?)
            }
        };
        let [l0, l1, l2] = lin;
        let [a0, a1, a2] = ang;
        cols.push([l0, l1, l2, a0, a1, a2]);
        axes.push(Axis {
            variable: var.clone(),
            joint: link.joint,
            frame: f,
            rate,
            z,
            origin: column(t, 3),
        });
    }
    let j0 = Matrix::from_fn(6, cols.len(), |r, c| cols[c][r].clone());

    // The base frame turns every column (and moves every origin): J_W = diag(R_b, R_b)·J_0.
    let (canonical, in_frame_zero) = match &ends.base {
        None => (j0, None),
        Some(b) => {
            let b = in_basis(b.matrix())?;
            let r = Matrix::from_fn(3, 3, |i, k| b.get(i, k).clone());
            let mut out: Vec<[Poly; 6]> = Vec::with_capacity(j0.cols());
            for c in 0..j0.cols() {
                let lin = rotate(&r, &[0, 1, 2].map(|k| j0.get(k, c).clone()))?;
                let ang = rotate(&r, &[3, 4, 5].map(|k| j0.get(k, c).clone()))?;
                let [l0, l1, l2] = lin;
                let [a0, a1, a2] = ang;
                out.push([l0, l1, l2, a0, a1, a2]);
            }
            for ax in &mut axes {
                let o = rotate(&r, &ax.origin)?;
                ax.z = rotate(&r, &ax.z)?;
                ax.origin = [0, 1, 2].map(|k| o[k].add(b.get(k, 3)));
            }
            let jw = Matrix::from_fn(6, out.len(), |r, c| out[c][r].clone());
            (jw, Some((j0, r)))
        }
    };

    // The linear part again: the derivative of the whole transform's position. A joint angle
    // q is a sum of φ's in the basis, so ∂/∂q = Σ_k (∂φ_k/∂q)·∂/∂φ_k (and ∂/∂q itself for a
    // symbol q outside the basis: a prismatic joint's d, or q also used as a length).
    let end = column(&world.canonical_basis, 3);
    let by_phi: Vec<(&AngleForm, [Poly; 3])> = basis
        .phis()
        .map(|(phi, def)| {
            Ok((
                def,
                [
                    diff_poly(&end[0], phi)?,
                    diff_poly(&end[1], phi)?,
                    diff_poly(&end[2], phi)?,
                ],
            ))
        })
        .collect::<Result<_, TooLarge>>()?;
    let mut diff_cols = Vec::with_capacity(axes.len());
    for ax in &axes {
        let mut col = Vec::with_capacity(3);
        for (k, p) in end.iter().enumerate() {
            let mut d = diff_poly(p, &ax.variable)?;
            for (def, dp) in &by_phi {
                let c = def.coefficient(&ax.variable);
                if c != 0 {
                    d.add_assign(&dp[k].scale(&Number::from_int(c)), false);
                }
            }
            col.push(d);
        }
        diff_cols.push(col);
    }
    let by_differentiation = Matrix::from_fn(3, axes.len(), |r, c| diff_cols[c][r].clone());
    for r in 0..3 {
        for c in 0..axes.len() {
            if by_differentiation.get(r, c) != canonical.get(r, c) {
                return Err(Disagreement {
                    row: r + 1,
                    col: c + 1,
                }
                .into());
            }
        }
    }
    let compact = canonical.map(|p| compact_mapped(p, &|f| basis.joint_form_of(f)));
    Ok(Jacobian {
        axes,
        basis: basis.clone(),
        chain: chain.clone(),
        canonical,
        in_frame_zero,
        compact,
        by_differentiation,
    })
}

/// A square block of the Jacobian whose determinant says where the chain is singular.
#[derive(Clone, Debug)]
pub struct SquareBlock {
    /// The rows taken (0–5: v_x, v_y, v_z, ω_x, ω_y, ω_z).
    pub rows: Vec<usize>,
    /// The angle basis `det` is written in: the chain's, or the joint angles themselves (the
    /// empty basis) for a determinant taken in a frame of the chain's middle.
    pub(crate) basis: Basis,
    /// The determinant, canonical in `basis`, and compacted (in the joint angles).
    pub(crate) det: Poly,
    pub(crate) det_compact: Expr,
}

impl SquareBlock {
    /// The determinant in canonical form in the joint angles.
    pub fn determinant(&self) -> Result<Poly, TooLarge> {
        self.det_compact.expand()
    }
}

/// The rows of J that are not identically zero.
pub(crate) fn live_rows(j: &Jacobian) -> Vec<usize> {
    (0..6)
        .filter(|&r| (0..j.canonical.cols()).any(|c| !j.canonical.get(r, c).is_zero()))
        .collect()
}

/// The square block to take the determinant of: the live linear rows if they are as many as
/// the joints (the planar 2R arm), else all live rows if they are (planar 3R, SCARA, 6-axis
/// arms); `None` when neither is square.
pub fn square_rows(j: &Jacobian) -> Option<Vec<usize>> {
    let n = j.canonical.cols();
    let live = live_rows(j);
    let linear: Vec<usize> = live.iter().copied().filter(|&r| r < 3).collect();
    if linear.len() == n {
        Some(linear)
    } else if live.len() == n {
        Some(live)
    } else {
        None
    }
}

/// The determinant of the chosen square block, by Laplace expansion along the first column
/// with memoised minors (exact, no division), of the smallest of three matrices with the same
/// determinant:
///
/// - all six rows: the Jacobian written in the frame k of the chain where its entries are
///   fewest, with the linear velocity taken at that frame's origin. A change of frame is
///   diag(Rᵀ, Rᵀ) and a change of the reference point `[[I, −[r]×], [0, I]]`, both of
///   determinant 1, so det J is the same for every k, with or without base and tool frames;
///   in a frame of the chain's middle each column is a short product of link matrices.
/// - with a base frame and rows that are whole triples (all of v or all of ω): the block of
///   J_W = diag(R_b, R_b)·J_0 is R_b (or diag(R_b, R_b)) times J_0's, and det R_b = 1
///   (checked exactly here).
/// - otherwise the block of J itself.
pub fn square_block(j: &Jacobian, rows: &[usize]) -> Result<SquareBlock, TooLarge> {
    let n = rows.len();
    let whole = |range: std::ops::Range<usize>| {
        let k = rows.iter().filter(|r| range.contains(r)).count();
        k == 0 || k == 3
    };
    let (det, basis) = if n == 6 {
        (determinant(&smallest_frame(&j.chain)?)?, Basis::default())
    } else {
        let source = match &j.in_frame_zero {
            Some((j0, r)) if whole(0..3) && whole(3..6) && determinant(r)? == Poly::int(1) => j0,
            _ => &j.canonical,
        };
        let m = Matrix::from_fn(n, n, |r, c| source.get(rows[r], c).clone());
        (determinant(&m)?, j.basis.clone())
    };
    Ok(SquareBlock {
        rows: rows.to_vec(),
        det_compact: compact_mapped(&det, &|f| basis.joint_form_of(f)),
        det,
        basis,
    })
}

/// The Jacobian of a chain in frame k with the linear velocity at frame k's origin, canonical
/// in the joint angles: revolute columns (o × z, z), prismatic (z, 0), each joint's axis z and
/// origin o written in frame k (ᵏT_f = A_{k+1}⋯A_f beyond k, A_k⁻¹⋯A_{f+1}⁻¹ before it,
/// applied to the axis and the origin as columns), for the k that splits the chain in the
/// middle, where the entries are fewest.
fn smallest_frame(chain: &Chain) -> Result<Matrix<Poly>, TooLarge> {
    let links: Vec<Matrix<Poly>> = chain
        .links
        .iter()
        .map(|l| l.matrix(chain.convention).expand())
        .collect::<Result<_, _>>()?;
    let inverses: Vec<Matrix<Poly>> = links
        .iter()
        .map(|a| a.htm_inverse().expect("a link matrix is homogeneous"))
        .collect::<Result<_, _>>()?;
    let apply = |m: &Matrix<Poly>, v: &[Poly; 4]| -> Result<[Poly; 4], TooLarge> {
        let row = |i: usize| -> Result<Poly, TooLarge> {
            let mut p = Poly::zero();
            for (k, x) in v.iter().enumerate() {
                if !x.is_zero() && !m.get(i, k).is_zero() {
                    p.add_assign(&m.get(i, k).mul(x)?, false);
                }
            }
            p.within_budget()
        };
        Ok([row(0)?, row(1)?, row(2)?, row(3)?])
    };
    let unit = |i: usize| [0, 1, 2, 3].map(|k| Poly::int(i64::from(k == i)));
    // The frame that splits the chain into two halves of about equal size: a product grows
    // about as the product of its factors' sizes, so the halves are weighed in logarithms.
    let weight: Vec<f64> = links
        .iter()
        .map(|a| (a.entries().map(Poly::len).sum::<usize>() as f64).ln())
        .collect();
    let total: f64 = weight.iter().sum();
    let k = (0..=links.len())
        .min_by(|&a, &b| {
            let side = |k: usize| {
                let left: f64 = weight[..k].iter().sum();
                left.max(total - left)
            };
            side(a).total_cmp(&side(b))
        })
        .unwrap_or(0);
    let mut cols: Vec<[Poly; 6]> = Vec::new();
    for (i, link) in chain.links.iter().enumerate() {
        let Some(var) = &link.variable else { continue };
        let f = match chain.convention {
            Convention::Standard => i,
            Convention::Modified => i + 1,
        };
        let (mut z, mut o) = (unit(2), unit(3));
        if f >= k {
            for a in links[k..f].iter().rev() {
                (z, o) = (apply(a, &z)?, apply(a, &o)?);
            }
        } else {
            for a in &inverses[f..k] {
                (z, o) = (apply(a, &z)?, apply(a, &o)?);
            }
        }
        let rate = match link.joint {
            Joint::Prismatic => diff_poly(&link.d.expand()?, var)?,
            _ => Poly::int(link.theta.coefficient(var)),
        };
        let zr = [0, 1, 2].map(|r| z[r].clone());
        let col = match link.joint {
            Joint::Prismatic => [
                zr[0].clone(),
                zr[1].clone(),
                zr[2].clone(),
                Poly::zero(),
                Poly::zero(),
                Poly::zero(),
            ],
            _ => {
                let cross = |a: usize, b: usize| -> Result<Poly, TooLarge> {
                    let mut p = o[a].mul(&zr[b])?;
                    p.add_assign(&o[b].mul(&zr[a])?, true);
                    Ok(p)
                };
                [
                    cross(1, 2)?,
                    cross(2, 0)?,
                    cross(0, 1)?,
                    zr[0].clone(),
                    zr[1].clone(),
                    zr[2].clone(),
                ]
            }
        };
        let [c0, c1, c2, c3, c4, c5] = col;
        cols.push([
            c0.mul(&rate)?,
            c1.mul(&rate)?,
            c2.mul(&rate)?,
            c3.mul(&rate)?,
            c4.mul(&rate)?,
            c5.mul(&rate)?,
        ]);
    }
    Ok(Matrix::from_fn(6, cols.len(), |r, c| cols[c][r].clone()))
}

/// The determinant of a square matrix of polynomials.
pub(crate) fn determinant(m: &Matrix<Poly>) -> Result<Poly, TooLarge> {
    let n = m.rows();
    // minors[mask] = det of the rows in `mask` against the last popcount(mask) columns.
    let mut minors: Vec<Option<Poly>> = vec![None; 1 << n];
    minors[0] = Some(Poly::int(1));
    for size in 1..=n {
        let col = n - size;
        for mask in 0usize..(1 << n) {
            if mask.count_ones() as usize != size {
                continue;
            }
            let mut acc = Poly::zero();
            for (k, r) in (0..n).filter(|r| mask & (1 << r) != 0).enumerate() {
                let e = m.get(r, col);
                if e.is_zero() {
                    continue;
                }
                let sub = minors[mask & !(1 << r)]
                    .as_ref()
                    .expect("smaller minors first");
                let t = e.mul(sub)?;
                acc = if k % 2 == 0 { acc.add(&t) } else { acc.sub(&t) };
            }
            minors[mask] = Some(acc);
        }
    }
    Ok(minors[(1 << n) - 1].take().unwrap_or_else(Poly::zero))
}

/// The factors of a compacted determinant that depend on the joint variables.
pub(crate) fn singular_factors(det: &Expr, variables: &[Symbol]) -> Vec<Expr> {
    let factors: Vec<&Expr> = match det {
        Expr::Mul(fs) => fs.iter().collect(),
        e => vec![e],
    };
    let mut out: Vec<Expr> = Vec::new();
    for f in factors {
        let base = match f {
            Expr::Pow(b, k) if *k > 0 => b.as_ref(),
            f => f,
        };
        if base.symbols().iter().any(|s| variables.contains(s)) && !out.contains(base) {
            out.push(base.clone());
        }
    }
    out
}

#[cfg(test)]
mod tests {
    use super::*;
    use crate::algebra::lower::{angle, value};
    use crate::kinematics::dh::Link;

    fn chain(convention: Convention, rows: &[(Joint, &str, &str, &str, &str)]) -> Chain {
        let links = rows
            .iter()
            .map(|(j, a, al, d, th)| {
                Link::new(
                    *j,
                    value(a).unwrap(),
                    angle(al).unwrap(),
                    value(d).unwrap(),
                    angle(th).unwrap(),
                )
                .unwrap()
            })
            .collect();
        Chain { convention, links }
    }

    #[test]
    fn two_link_determinant() {
        let c = chain(
            Convention::Standard,
            &[
                (Joint::Revolute, "L1", "0", "0", "theta1"),
                (Joint::Revolute, "L2", "0", "0", "theta2"),
            ],
        );
        let j = jacobian(&c).unwrap();
        let rows = square_rows(&j).unwrap();
        assert_eq!(rows, [0, 1]);
        let b = square_block(&j, &rows).unwrap();
        assert_eq!(
            b.determinant().unwrap(),
            value("L1*L2*sin(theta2)").unwrap().expand().unwrap()
        );
        let f = singular_factors(&b.det_compact, &c.variables());
        assert_eq!(f, [Expr::Sin(angle("theta2").unwrap())]);
    }

    #[test]
    fn a_six_row_determinant_is_the_jacobians_own() {
        // The determinant taken in the chain's middle frame is the determinant of J itself,
        // with or without base and tool frames, in either convention, with prismatic joints.
        use crate::kinematics::dh::Frame;
        let r = Joint::Revolute;
        let p = Joint::Prismatic;
        type Row<'a> = (Joint, &'a str, &'a str, &'a str, &'a str);
        let chains: &[(Convention, &[Row])] = &[
            (
                Convention::Standard,
                &[
                    (r, "0", "-90deg", "0.3", "q1"),
                    (r, "0.4", "0", "0", "q2 + 0.2rad"),
                    (r, "0.1", "90deg", "0", "q3"),
                    (r, "0", "-90deg", "0.5", "q4"),
                    (r, "0", "90deg", "0", "q5"),
                    (r, "0", "0", "0.2", "q6"),
                ],
            ),
            (
                Convention::Modified,
                &[
                    (r, "0", "0", "0", "q1"),
                    (r, "0", "-90deg", "0.2", "q2"),
                    (p, "0", "90deg", "d3", "0"),
                    (r, "0", "0", "0", "q4"),
                    (r, "0", "-90deg", "0", "q5"),
                    (r, "0", "90deg", "0", "q6"),
                ],
            ),
        ];
        let ends = Ends {
            base: Some(Frame::xyz_rpy(
                [
                    value("0.1").unwrap(),
                    value("0").unwrap(),
                    value("1").unwrap(),
                ],
                [
                    angle("0").unwrap(),
                    angle("30deg").unwrap(),
                    angle("0").unwrap(),
                ],
            )),
            tool: Some(Frame::xyz_rpy(
                [
                    value("0").unwrap(),
                    value("0").unwrap(),
                    value("0.3").unwrap(),
                ],
                [
                    angle("0").unwrap(),
                    angle("0").unwrap(),
                    angle("0").unwrap(),
                ],
            )),
        };
        for (convention, rows) in chains {
            let c = chain(*convention, rows);
            for e in [Ends::default(), ends.clone()] {
                let j = jacobian_with(&c, &e).unwrap();
                let all: Vec<usize> = (0..6).collect();
                let direct =
                    determinant(&Matrix::from_fn(6, 6, |r, k| j.canonical.get(r, k).clone()))
                        .unwrap();
                let b = square_block(&j, &all).unwrap();
                assert_eq!(
                    b.determinant().unwrap(),
                    j.basis.to_joint_angles(&direct).unwrap(),
                    "{convention:?}, ends {}",
                    !e.is_empty()
                );
                assert!(!b.det.is_zero());
            }
        }
    }

    #[test]
    fn determinant_table() {
        let cases: &[(&[&[i64]], i64)] = &[
            (&[&[2]], 2),
            (&[&[1, 2], &[3, 4]], -2),
            (&[&[2, 0, 1], &[1, 3, 2], &[1, 1, 1]], 0),
            (&[&[1, 2, 3], &[0, 1, 4], &[5, 6, 0]], 1),
        ];
        for (rows, want) in cases {
            let m = Matrix::from_rows(
                rows.iter()
                    .map(|r| r.iter().map(|v| Poly::int(*v)).collect())
                    .collect(),
            );
            assert_eq!(determinant(&m).unwrap(), Poly::int(*want), "{rows:?}");
        }
    }

    #[test]
    fn prismatic_and_signed_joints() {
        // A Cartesian-like chain: a prismatic joint along z, then a joint turning about −z.
        let c = chain(
            Convention::Standard,
            &[
                (Joint::Prismatic, "0", "0", "d1", "0"),
                (Joint::Revolute, "L2", "0", "0", "-q2"),
            ],
        );
        let j = jacobian(&c).unwrap();
        assert_eq!(j.canonical.get(2, 0), &Poly::int(1));
        assert_eq!(j.canonical.get(5, 1), &Poly::int(-1));
        assert_eq!(j.in_joint_angles().unwrap().get(5, 1), &Poly::int(-1));
    }
}
