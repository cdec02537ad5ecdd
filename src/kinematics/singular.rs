//! Where a Jacobian loses rank, with named factors.
//!
//! For a square Jacobian the determinant is split first by the arm's structure, then each part
//! is factored by the exact rules of [`crate::algebra::factor`]:
//!
//! - a spherical wrist (the last three axes through one point w, checked exactly): at w the
//!   Jacobian is block triangular, J_w = [[J₁₁, 0], [J₂₁, J₂₂]], and det J = det J_w (moving the
//!   point multiplies J by [[I, −[p − w]×], [0, I]], of determinant 1), so det J =
//!   det J₁₁ · det J₂₂: the arm and the wrist;
//! - an arm whose joints 2 and 3 turn about parallel axes (z₃ = ±z₂): with a_k = z_k × (w − o_k),
//!   (z × u) × (z × v) = (z · (u × v)) z gives det J₁₁ = (a₁ · z₂) · σ z₂ · ((w − o₂) × (w − o₃)):
//!   the shoulder (the wrist centre's moment arm about axis 1) and the elbow (o₂, o₃ and w in
//!   one line: the arm stretched out or folded back).
//!
//! Every split is proven by multiplying back to the determinant exactly; the named factors'
//! product, constant included, is proven equal to the determinant by the caller.
//!
//! The Jacobian is derived in the chain's angle basis; the factors are named in the joint
//! angles (a sine of θ_k is a joint's, a sine of a φ may not be), so the axes, the wrist
//! block and the determinant are written in the joint angles first
//! ([`Jacobian::axes_in_joint_angles`]); the maximal minors are taken in the basis, where the
//! entries are smaller, and each is written in the joint angles after.
//!
//! For a Jacobian with no square block the rank drops where every maximal minor vanishes: the
//! minors are taken and factored, and their common factors named.

use crate::algebra::angle::AngleVar;
use crate::algebra::factor::{Factors, factor};
use crate::algebra::matrix::Matrix;
use crate::algebra::number::Number;
use crate::algebra::poly::{Atom, Poly, TooLarge};
use crate::algebra::symbol::Symbol;
use crate::kinematics::dh::Joint;
use crate::kinematics::jacobian::{Axis, Jacobian, determinant};

/// What a factor of the determinant means for the arm.
#[derive(Clone, Debug, PartialEq, Eq)]
pub(crate) enum Role {
    /// Only parameters: a length of the arm (never zero for a real arm).
    Length,
    /// The wrist's determinant: the axes of joints `a` and `b` (1-based) line up.
    Wrist { a: usize, b: usize },
    /// The shoulder: the wrist centre on the axis of joint 1.
    Shoulder,
    /// The elbow: joints 2 and 3 and the wrist centre in one line.
    Elbow,
    /// sin q_k of a joint whose axis is parallel to the one before: links `prev` and `joint`
    /// in line.
    Aligned { prev: usize, joint: usize },
    /// sin q_k: the axes of joints `a` and `b` become parallel (checked numerically).
    Parallel { a: usize, b: usize },
    /// sin q_k with no simpler meaning found.
    Sin,
    /// cos q_k.
    Cos,
    /// A prismatic joint's variable: the joint at zero extension.
    Prismatic,
    /// Any other factor.
    Other,
}

/// A factor of the determinant.
#[derive(Clone, Debug)]
pub(crate) struct Singular {
    pub(crate) poly: Poly,
    pub(crate) power: u32,
    pub(crate) role: Role,
    /// The joint (column, 0-based) of a one-joint factor (sine, cosine, prismatic).
    pub(crate) joint: Option<usize>,
    /// Joint values (in column order, at the drawing's stand-in lengths) where the factor
    /// vanishes, if one was found; `None` for a length.
    pub(crate) config: Option<Vec<f64>>,
}

/// How the determinant was split before factoring.
#[derive(Clone, Debug, PartialEq, Eq)]
pub(crate) enum Split {
    /// Factored as a whole.
    None,
    /// det J = det J₁₁ · det J₂₂ at the wrist centre.
    Wrist,
    /// det J = shoulder · elbow · det J₂₂.
    ShoulderElbowWrist,
}

/// The factors of a square Jacobian's determinant.
#[derive(Clone, Debug)]
pub(crate) struct Singularities {
    pub(crate) constant: Number,
    pub(crate) factors: Vec<Singular>,
    pub(crate) split: Split,
    /// The parts the split multiplied (`j11`, `j22`, `shoulder`, `elbow`), each proven.
    pub(crate) parts: Vec<(&'static str, Poly)>,
}

impl Singularities {
    /// The product of the factors, constant included.
    pub(crate) fn product(&self) -> Result<Poly, TooLarge> {
        let mut out = Poly::constant(self.constant.clone());
        for f in &self.factors {
            out = out.mul(&f.poly.pow(f.power)?)?;
        }
        Ok(out)
    }
}

fn dot(a: &[Poly; 3], b: &[Poly; 3]) -> Result<Poly, TooLarge> {
    Ok(a[0]
        .mul(&b[0])?
        .add(&a[1].mul(&b[1])?)
        .add(&a[2].mul(&b[2])?))
}

fn cross(a: &[Poly; 3], b: &[Poly; 3]) -> Result<[Poly; 3], TooLarge> {
    Ok([
        a[1].mul(&b[2])?.sub(&a[2].mul(&b[1])?),
        a[2].mul(&b[0])?.sub(&a[0].mul(&b[2])?),
        a[0].mul(&b[1])?.sub(&a[1].mul(&b[0])?),
    ])
}

fn minus(a: &[Poly; 3], b: &[Poly; 3]) -> [Poly; 3] {
    [a[0].sub(&b[0]), a[1].sub(&b[1]), a[2].sub(&b[2])]
}

fn neg3(a: &[Poly; 3]) -> [Poly; 3] {
    [a[0].neg(), a[1].neg(), a[2].neg()]
}

fn is_zero3(a: &[Poly; 3]) -> bool {
    a.iter().all(Poly::is_zero)
}

/// The wrist centre: the point the last three (revolute) axes pass through, checked exactly.
fn wrist_centre(axes: &[Axis]) -> Result<Option<[Poly; 3]>, TooLarge> {
    let n = axes.len();
    if n != 6 || axes[3..].iter().any(|a| a.joint == Joint::Prismatic) {
        return Ok(None);
    }
    let w = axes[4].origin.clone();
    for a in &axes[3..] {
        if !is_zero3(&cross(&minus(&w, &a.origin), &a.z)?) {
            return Ok(None);
        }
    }
    Ok(Some(w))
}

/// The factors of the determinant `det` (canonical in the joint angles) of the whole (6×6) or
/// a square block of `j`, with `rows` the block's rows; `scale` is the stand-in length of the
/// figures.
pub(crate) fn singularities(
    j: &Jacobian,
    rows: &[usize],
    det: &Poly,
    scale: f64,
) -> Result<Singularities, TooLarge> {
    let axes = j.axes_in_joint_angles()?;
    let n = axes.len();
    // (factorisation, the role its joint-dependent factors take when none simpler is found)
    let mut parts: Vec<(Factors, Option<Role>)> = Vec::new();
    let mut split = Split::None;
    let mut named: Vec<(&'static str, Poly)> = Vec::new();
    let full = rows == [0, 1, 2, 3, 4, 5];
    if let (true, Some(w)) = (full, wrist_centre(&axes)?) {
        // J at the wrist centre: the linear part of each column for the point w.
        let lin: Vec<[Poly; 3]> = axes
            .iter()
            .map(|a| -> Result<[Poly; 3], TooLarge> {
                let v = match a.joint {
                    Joint::Prismatic => a.z.clone(),
                    _ => cross(&a.z, &minus(&w, &a.origin))?,
                };
                Ok([v[0].mul(&a.rate)?, v[1].mul(&a.rate)?, v[2].mul(&a.rate)?])
            })
            .collect::<Result<_, _>>()?;
        let j11 = Matrix::from_fn(3, 3, |r, c| lin[c][r].clone());
        let mut wrist_block = Vec::with_capacity(9);
        for r in 3..6 {
            for c in 3..6 {
                wrist_block.push(j.basis.to_joint_angles(j.canonical.get(r, c))?);
            }
        }
        let j22 = Matrix::from_fn(3, 3, |r, c| wrist_block[3 * r + c].clone());
        let (d11, d22) = (determinant(&j11)?, determinant(&j22)?);
        if d11.mul(&d22)? == *det {
            let mid = 5; // the middle wrist joint, 1-based
            let wrist = Role::Wrist {
                a: mid - 1,
                b: mid + 1,
            };
            split = Split::Wrist;
            named.push(("j11", d11.clone()));
            named.push(("j22", d22.clone()));
            let (a1, a2, a3) = (&axes[0], &axes[1], &axes[2]);
            let revolute = |a: &Axis| a.joint != Joint::Prismatic;
            let mut arm = None;
            if revolute(a1) && revolute(a2) && revolute(a3) {
                let sigma = if a3.z == a2.z {
                    Some(Poly::int(1))
                } else if a3.z == neg3(&a2.z) {
                    Some(Poly::int(-1))
                } else {
                    None
                };
                if let Some(sigma) = sigma {
                    let shoulder = dot(&lin[0], &a2.z)?;
                    let elbow = dot(
                        &a2.z,
                        &cross(&minus(&w, &a2.origin), &minus(&w, &a3.origin))?,
                    )?
                    .mul(&sigma)?
                    .mul(&a2.rate)?
                    .mul(&a3.rate)?;
                    if shoulder.mul(&elbow)? == d11 {
                        arm = Some((shoulder, elbow));
                    }
                }
            }
            match arm {
                Some((shoulder, elbow)) => {
                    split = Split::ShoulderElbowWrist;
                    named.push(("shoulder", shoulder.clone()));
                    named.push(("elbow", elbow.clone()));
                    parts.push((factor(&shoulder), Some(Role::Shoulder)));
                    parts.push((factor(&elbow), Some(Role::Elbow)));
                }
                None => parts.push((factor(&d11), None)),
            }
            parts.push((factor(&d22), Some(wrist)));
        }
    }
    if parts.is_empty() {
        parts.push((factor(det), None));
    }
    let vars: Vec<Symbol> = axes.iter().map(|a| a.variable.clone()).collect();
    let mut out = Singularities {
        constant: Number::one(),
        factors: Vec::new(),
        split,
        parts: named,
    };
    for (fs, role) in parts {
        out.constant = &out.constant * &fs.constant;
        for (p, e) in fs.factors {
            if let Some(f) = out.factors.iter_mut().find(|f| f.poly == p) {
                f.power += e;
                continue;
            }
            let (role, joint) = classify(&axes, &vars, &p, role.clone());
            let config = match role {
                Role::Length => None,
                _ => vanishing(&axes, &vars, &p, joint, scale),
            };
            out.factors.push(Singular {
                poly: p,
                power: e,
                role,
                joint,
                config,
            });
        }
    }
    debug_assert!(n == vars.len());
    // Lengths first, then the joints' factors in the order of the parts.
    out.factors.sort_by_key(|f| f.role != Role::Length);
    Ok(out)
}

/// The joint variables a polynomial depends on (column indices).
pub(crate) fn joints_of(p: &Poly, vars: &[Symbol]) -> Vec<usize> {
    let mut out: Vec<usize> = Vec::new();
    for (m, _) in p.terms() {
        for (a, _) in &m.0 {
            let s = match a {
                Atom::Param(s) | Atom::Cos(AngleVar::Sym(s)) | Atom::Sin(AngleVar::Sym(s)) => s,
                _ => continue,
            };
            if let Some(k) = vars.iter().position(|v| v == s)
                && !out.contains(&k)
            {
                out.push(k);
            }
        }
    }
    out.sort_unstable();
    out
}

/// The role of one factor: a single atom of a joint by its geometry, else the part's role.
fn classify(axes: &[Axis], vars: &[Symbol], p: &Poly, part: Option<Role>) -> (Role, Option<usize>) {
    let on = joints_of(p, vars);
    if on.is_empty() {
        return (Role::Length, None);
    }
    let single = p
        .terms()
        .next()
        .filter(|_| p.len() == 1)
        .map(|(m, _)| m.0.clone());
    let atom = match single.as_deref() {
        Some([(a, 1)]) => Some(a.clone()),
        _ => None,
    };
    let k = on[0];
    let role = match (&atom, part) {
        (Some(Atom::Param(_)), _) if axes[k].joint == Joint::Prismatic => Role::Prismatic,
        (Some(Atom::Cos(_)), None) => Role::Cos,
        (Some(Atom::Sin(_)), Some(Role::Wrist { a, b })) => Role::Wrist { a, b },
        (Some(Atom::Sin(_)), None) => {
            if k > 0
                && axes[k - 1].joint != Joint::Prismatic
                && (axes[k].z == axes[k - 1].z || axes[k].z == neg3(&axes[k - 1].z))
            {
                Role::Aligned {
                    prev: k,
                    joint: k + 1,
                }
            } else if k > 0 && k + 1 < axes.len() && parallel_at_zero(axes, vars, k) {
                Role::Parallel { a: k, b: k + 2 }
            } else {
                Role::Sin
            }
        }
        (_, Some(r)) => r,
        _ => Role::Other,
    };
    let joint = atom.is_some().then_some(k);
    (role, joint)
}

/// A generic configuration: joint k at 0.3 + 0.7·k radians (lengths at 1).
fn generic(vars: &[Symbol], s: &Symbol, scale: f64, q: &[f64]) -> f64 {
    match vars.iter().position(|v| v == s) {
        Some(k) => q[k],
        None => scale,
    }
}

fn eval3(v: &[Poly; 3], f: &dyn Fn(&Symbol) -> f64) -> [f64; 3] {
    [v[0].eval(f), v[1].eval(f), v[2].eval(f)]
}

fn cross_norm(a: [f64; 3], b: [f64; 3]) -> f64 {
    let c = [
        a[1] * b[2] - a[2] * b[1],
        a[2] * b[0] - a[0] * b[2],
        a[0] * b[1] - a[1] * b[0],
    ];
    (c[0] * c[0] + c[1] * c[1] + c[2] * c[2]).sqrt()
}

/// Whether the axes of joints k − 1 and k + 1 (0-based k) are parallel where q_k = 0 and
/// q_k = π, and not at a generic q_k, at a generic configuration of the others.
fn parallel_at_zero(axes: &[Axis], vars: &[Symbol], k: usize) -> bool {
    let at = |qk: f64| {
        let q: Vec<f64> = (0..vars.len())
            .map(|i| if i == k { qk } else { 0.3 + 0.7 * i as f64 })
            .collect();
        let f = |s: &Symbol| generic(vars, s, 1.0, &q);
        cross_norm(eval3(&axes[k - 1].z, &f), eval3(&axes[k + 1].z, &f))
    };
    at(0.0) < 1e-9 && at(std::f64::consts::PI) < 1e-9 && at(0.9) > 1e-6
}

/// Joint values where `p` vanishes, at stand-in lengths `scale` and the other joints at the
/// drawing's home (revolute 0, prismatic ¾ of the scale): the atom's zero for a one-joint
/// factor, else a root in one joint found by a 1° scan and bisection.
fn vanishing(
    axes: &[Axis],
    vars: &[Symbol],
    p: &Poly,
    joint: Option<usize>,
    scale: f64,
) -> Option<Vec<f64>> {
    let mut q: Vec<f64> = axes
        .iter()
        .map(|a| {
            if a.joint == Joint::Prismatic {
                0.75 * scale
            } else {
                0.0
            }
        })
        .collect();
    let val = |q: &[f64]| p.eval(&|s: &Symbol| generic(vars, s, scale, q));
    if let Some(k) = joint {
        q[k] = 0.0;
        if val(&q).abs() < 1e-9 {
            return Some(q);
        }
        q[k] = std::f64::consts::FRAC_PI_2;
        if val(&q).abs() < 1e-9 {
            return Some(q);
        }
    }
    for k in joints_of(p, vars).into_iter().rev() {
        if axes[k].joint == Joint::Prismatic {
            continue;
        }
        let base = q.clone();
        let f = |x: f64| {
            let mut r = base.clone();
            r[k] = x;
            val(&r)
        };
        // The root nearest 0: scan outwards in both directions.
        let step = 1f64.to_radians();
        for i in 0..180 {
            for (lo, hi) in [
                (i as f64 * step, (i + 1) as f64 * step),
                (-((i + 1) as f64) * step, -(i as f64) * step),
            ] {
                let (mut a, mut b) = (lo, hi);
                let (mut fa, fb) = (f(a), f(b));
                if fa.abs() < 1e-12 {
                    q[k] = a;
                    return Some(q);
                }
                if fa * fb > 0.0 {
                    continue;
                }
                for _ in 0..80 {
                    let m = 0.5 * (a + b);
                    let fm = f(m);
                    if fa * fm <= 0.0 {
                        b = m;
                    } else {
                        a = m;
                        fa = fm;
                    }
                }
                q[k] = 0.5 * (a + b);
                return (f(q[k]).abs() < 1e-9).then_some(q);
            }
        }
    }
    None
}

/// A maximal minor: its rows, its columns and its value.
pub(crate) type MaximalMinor = (Vec<usize>, Vec<usize>, Poly);

/// The maximal minors of the live rows of a Jacobian with no square block: (rows, columns,
/// the minor), each k×k with k = min(rows, columns), taken in the chain's angle basis and
/// written canonical in the joint angles.
pub(crate) fn maximal_minors(j: &Jacobian, live: &[usize]) -> Result<Vec<MaximalMinor>, TooLarge> {
    let n = j.canonical.cols();
    let k = live.len().min(n);
    let mut out = Vec::new();
    for rows in subsets(live.len(), k) {
        for cols in subsets(n, k) {
            let m = Matrix::from_fn(k, k, |r, c| j.canonical.get(live[rows[r]], cols[c]).clone());
            let d = j.basis.to_joint_angles(&determinant(&m)?)?;
            out.push((rows.iter().map(|&r| live[r]).collect(), cols, d));
        }
    }
    Ok(out)
}

/// Every k-subset of 0..n, in lexicographic order.
fn subsets(n: usize, k: usize) -> Vec<Vec<usize>> {
    fn go(start: usize, n: usize, k: usize, cur: &mut Vec<usize>, out: &mut Vec<Vec<usize>>) {
        if cur.len() == k {
            out.push(cur.clone());
            return;
        }
        for i in start..n {
            cur.push(i);
            go(i + 1, n, k, cur, out);
            cur.pop();
        }
    }
    let mut out = Vec::new();
    go(0, n, k, &mut Vec::new(), &mut out);
    out
}

#[cfg(test)]
mod tests {
    use super::*;

    #[test]
    fn subsets_are_all_and_ordered() {
        assert_eq!(subsets(3, 2), vec![vec![0, 1], vec![0, 2], vec![1, 2]]);
        assert_eq!(subsets(4, 4).len(), 1);
        assert_eq!(subsets(6, 3).len(), 20);
    }
}
