//! The position problem: a point fixed in the last frame (the wrist centre), the first joint
//! from the one component of its position that the next joints cannot change
//! (A·cos q1 + B·sin q1 = C), and the next two joints from the squared norm and a linear
//! system. Each builder checks the shape it reads exactly; each solver evaluates at numbers.

use std::cmp::Ordering;

use crate::algebra::angle::AngleVar;
use crate::algebra::matrix::Matrix;
use crate::algebra::poly::{Atom, Poly, TooLarge};
use crate::algebra::symbol::Symbol;
use crate::kinematics::ik::coefficient_of;

use super::value::{Env, Val};

pub(crate) fn cos_atom(q: &Symbol) -> Atom {
    Atom::Cos(AngleVar::Sym(q.clone()))
}

pub(crate) fn sin_atom(q: &Symbol) -> Atom {
    Atom::Sin(AngleVar::Sym(q.clone()))
}

/// Whether a canonical form depends on the joint `q` (its angle or, for a prismatic joint,
/// the symbol itself).
pub(crate) fn mentions(p: &Poly, q: &Symbol) -> bool {
    p.terms().any(|(m, _)| {
        m.0.iter().any(|(a, _)| match a {
            Atom::Param(s) => s == q,
            Atom::Cos(AngleVar::Sym(s)) | Atom::Sin(AngleVar::Sym(s)) => s == q,
            _ => false,
        })
    })
}

/// Whether a canonical form is free of every joint of `qs`.
pub(crate) fn free_of(p: &Poly, qs: &[Symbol]) -> bool {
    !qs.iter().any(|q| mentions(p, q))
}

/// p = A·cos q + B·sin q + R with A, B, R free of q, if p has that shape.
pub(crate) fn split_sinusoid(p: &Poly, q: &Symbol) -> Option<(Poly, Poly, Poly)> {
    let (c, s) = (cos_atom(q), sin_atom(q));
    for (m, _) in p.terms() {
        let (dc, ds) = (m.degree_of(&c), m.degree_of(&s));
        if dc > 1 || ds > 1 || dc + ds > 1 || m.degree_of(&Atom::Param(q.clone())) != 0 {
            return None;
        }
    }
    let a = coefficient_of(p, &c, 1);
    let b = coefficient_of(p, &s, 1);
    let rest = coefficient_of(&coefficient_of(p, &c, 0), &s, 0);
    Some((a, b, rest))
}

/// The coefficients of p as a polynomial of degree at most 2 in the symbol `d` (a prismatic
/// joint), if it is one.
pub(crate) fn split_quadratic(p: &Poly, d: &Symbol) -> Option<[Poly; 3]> {
    let atom = Atom::Param(d.clone());
    if p.terms()
        .any(|(m, _)| !(0..=2).contains(&m.degree_of(&atom)))
    {
        return None;
    }
    Some([0, 1, 2].map(|e| coefficient_of(p, &atom, e)))
}

/// The position column (first three rows of the last column) of a homogeneous transform.
pub(crate) fn position(t: &Matrix<Poly>) -> [Poly; 3] {
    [0, 1, 2].map(|i| t.get(i, 3).clone())
}

/// t·(x, y, z, 1), the first three entries.
pub(crate) fn apply(t: &Matrix<Poly>, p: &[Poly; 3]) -> Result<[Poly; 3], TooLarge> {
    let mut out = [Poly::zero(), Poly::zero(), Poly::zero()];
    for (i, o) in out.iter_mut().enumerate() {
        let mut v = t.get(i, 3).clone();
        for (j, pj) in p.iter().enumerate() {
            v = v.add(&t.get(i, j).mul(pj)?);
        }
        *o = v;
    }
    Ok(out)
}

/// The sum of the squares of three canonical forms.
pub(crate) fn norm_squared(v: &[Poly; 3]) -> Result<Poly, TooLarge> {
    let mut n = Poly::zero();
    for x in v {
        n = n.add(&x.mul(x)?);
    }
    Ok(n)
}

/// The first joint's equation: the component `k` of the wrist point in frame 1, which the
/// later joints cannot change: `lhs[k] = A·cos q1 + B·sin q1 + rest = rhs[k]`, so
/// A·cos q1 + B·sin q1 = C with C = rhs[k] − rest.
#[derive(Clone, Debug)]
pub(crate) struct Shoulder {
    /// The point in frame 1 from the target: (⁰T₁)⁻¹·⁰p, in the target's symbols and q1.
    pub(crate) lhs: [Poly; 3],
    /// The same point from the chain after joint 1, in the later joints.
    pub(crate) rhs: [Poly; 3],
    pub(crate) k: usize,
    pub(crate) a: Poly,
    pub(crate) b: Poly,
    pub(crate) c: Poly,
}

impl Shoulder {
    /// Finds the component of `rhs` free of the later joints `later` and reads the equation,
    /// checked exactly; `None` when no component has the shape.
    pub(crate) fn find(
        q: &Symbol,
        lhs: [Poly; 3],
        rhs: [Poly; 3],
        later: &[Symbol],
    ) -> Option<Shoulder> {
        for k in 0..3 {
            if !free_of(&rhs[k], later) || mentions(&rhs[k], q) {
                continue;
            }
            let Some((a, b, rest)) = split_sinusoid(&lhs[k], q) else {
                continue;
            };
            if a.is_zero() && b.is_zero() {
                continue;
            }
            let c = rhs[k].sub(&rest);
            return Some(Shoulder {
                lhs,
                rhs,
                k,
                a,
                b,
                c,
            });
        }
        None
    }
}

/// The solutions of A·cos q + B·sin q = C: q = atan2(B, A) ± atan2(√D, C), D = A² + B² − C².
#[derive(Clone, Debug)]
pub(crate) struct SinusoidRoots {
    pub(crate) a: Val,
    pub(crate) b: Val,
    pub(crate) c: Val,
    pub(crate) d: Val,
    /// How D compares with zero (decided exactly when it is exact).
    pub(crate) reach: Ordering,
    /// Whether A = B = 0 (then the equation says nothing about q, or is false).
    pub(crate) degenerate: bool,
    /// (sign of the root, cos q, sin q), one per solution: two for D > 0, one for D = 0.
    pub(crate) roots: Vec<(i64, Val, Val)>,
}

/// Solves A·cos q + B·sin q = C at numbers; `scale` sets the floating-point tolerance of the
/// verdicts (the size of A and B's terms).
pub(crate) fn sinusoid(a: Val, b: Val, c: Val, scale: f64) -> SinusoidRoots {
    let rho2 = a.square().add(&b.square());
    let d = rho2.sub(&c.square());
    let tol = 1e-12 * scale.max(f64::MIN_POSITIVE);
    let degenerate = rho2.sign(tol * tol) == Ordering::Equal;
    let reach = if degenerate {
        // A = B = 0: solvable (for every q) exactly when C = 0.
        match c.sign(tol) {
            Ordering::Equal => Ordering::Equal,
            _ => Ordering::Less,
        }
    } else {
        d.sign(tol * scale)
    };
    let mut roots = Vec::new();
    if !degenerate {
        let signs: &[i64] = match reach {
            Ordering::Greater => &[1, -1],
            Ordering::Equal => &[1],
            Ordering::Less => &[],
        };
        let root = if reach == Ordering::Equal {
            Val::int(0)
        } else {
            d.sqrt()
        };
        for &sg in signs {
            // cos q = (A·C − σB√D)/ρ², sin q = (B·C + σA√D)/ρ²
            let r = if sg > 0 { root.clone() } else { root.neg() };
            let cq = a.mul(&c).sub(&b.mul(&r)).div(&rho2);
            let sq = b.mul(&c).add(&a.mul(&r)).div(&rho2);
            roots.push((sg, cq, sq));
        }
    }
    SinusoidRoots {
        a,
        b,
        c,
        d,
        reach,
        degenerate,
        roots,
    }
}

/// How the second of the two arm joints (after the first) enters the squared norm of the arm
/// point: K0 + K1·cos q + K2·sin q for a revolute joint, K0 + K1·d + K2·d² for a prismatic one.
#[derive(Clone, Debug)]
pub(crate) enum Norm {
    Revolute { k: [Poly; 3] },
    Prismatic { k: [Poly; 3] },
}

/// Two joints (the 2nd and 3rd) that move a point in frame 1: its squared distance from a
/// point of axis 2 fixed in frame 1 (the centre) depends on the 3rd joint only, and two of its
/// components are linear in the cosine and sine of the 2nd.
#[derive(Clone, Debug)]
pub(crate) struct TwoJoint {
    /// The point in frame 1 in the two joints, and the component they cannot change.
    pub(crate) rhs: [Poly; 3],
    pub(crate) k: usize,
    /// The centre in frame 1: frame 1's origin (zero), or the origin of frame 2 where frame 1's
    /// is off axis 2 (a modified table's shoulder offset a₁ along x₁).
    pub(crate) centre: [Poly; 3],
    /// Σ (rhs_i − centre_i)², canonical, and its reading.
    pub(crate) norm: Poly,
    pub(crate) reading: Norm,
    /// The two other components: rhs_i = P·cos q + Q·sin q + R in the first joint.
    pub(crate) rows: [usize; 2],
    pub(crate) linear: [(Poly, Poly, Poly); 2],
}

impl TwoJoint {
    /// Reads the shape, checked exactly, with the first of the `centres` (points fixed in
    /// frame 1) from which the squared distance is free of the first joint; `Err` says what
    /// does not hold (for the first centre where none is).
    pub(crate) fn find(
        first: &Symbol,
        second: &Symbol,
        second_prismatic: bool,
        rhs: [Poly; 3],
        k: usize,
        centres: &[[Poly; 3]],
    ) -> Result<TwoJoint, TwoJointError> {
        let mut chosen = None;
        for c in centres {
            let from: [Poly; 3] = std::array::from_fn(|i| rhs[i].sub(&c[i]));
            let norm = norm_squared(&from).map_err(TwoJointError::TooLarge)?;
            if !mentions(&norm, first) {
                chosen = Some((c.clone(), norm));
                break;
            }
        }
        let Some((centre, norm)) = chosen else {
            return Err(TwoJointError::NormDepends);
        };
        let reading = if second_prismatic {
            Norm::Prismatic {
                k: split_quadratic(&norm, second).ok_or(TwoJointError::NormShape)?,
            }
        } else {
            let (a, b, r) = split_sinusoid(&norm, second).ok_or(TwoJointError::NormShape)?;
            if a.is_zero() && b.is_zero() {
                return Err(TwoJointError::NormShape);
            }
            Norm::Revolute { k: [r, a, b] }
        };
        let rows: Vec<usize> = (0..3).filter(|i| *i != k).collect();
        let rows = [rows[0], rows[1]];
        let mut linear = Vec::with_capacity(2);
        for &i in &rows {
            linear.push(split_sinusoid(&rhs[i], first).ok_or(TwoJointError::NotLinear)?);
        }
        let linear: [(Poly, Poly, Poly); 2] = [linear[0].clone(), linear[1].clone()];
        Ok(TwoJoint {
            rhs,
            k,
            centre,
            norm,
            reading,
            rows,
            linear,
        })
    }

    /// Whether the centre is frame 1's origin.
    pub(crate) fn centred_at_origin(&self) -> bool {
        self.centre.iter().all(Poly::is_zero)
    }

    /// The squared distance of the point `u` (in frame 1, at numbers) from the centre.
    pub(crate) fn distance_squared(&self, u: &[Val; 3], env: &Env) -> Val {
        let d: Vec<Val> = u
            .iter()
            .zip(&self.centre)
            .map(|(x, c)| {
                if c.is_zero() {
                    x.clone()
                } else {
                    x.sub(&env.eval(c))
                }
            })
            .collect();
        d[0].square().add(&d[1].square()).add(&d[2].square())
    }

    /// The coefficients of the norm's reading at numbers.
    pub(crate) fn norm_coefficients(&self, env: &Env) -> [Val; 3] {
        let k = match &self.reading {
            Norm::Revolute { k } | Norm::Prismatic { k } => k,
        };
        [env.eval(&k[0]), env.eval(&k[1]), env.eval(&k[2])]
    }
}

/// Why two joints do not make a two-joint position problem.
#[derive(Clone, Debug, PartialEq, Eq)]
pub(crate) enum TwoJointError {
    /// The squared norm of the point still depends on the 2nd joint.
    NormDepends,
    /// The squared norm is not K0 + K1 cos q + K2 sin q (or a quadratic in d).
    NormShape,
    /// A component is not linear in the cosine and sine of the 2nd joint.
    NotLinear,
    TooLarge(TooLarge),
}

/// The solutions of K2·d² + K1·d + K0 = N for a prismatic joint, with the discriminant's sign
/// decided exactly where it is exact. Each root is (σ, d).
#[derive(Clone, Debug)]
pub(crate) struct QuadraticRoots {
    pub(crate) discriminant: Val,
    pub(crate) roots: Vec<(i64, Val)>,
}

pub(crate) fn quadratic(k: &[Val; 3], n: &Val, scale: f64) -> QuadraticRoots {
    let [k0, k1, k2] = k;
    let c = k0.sub(n);
    let tol = 1e-12 * scale.max(f64::MIN_POSITIVE);
    if k2.sign(tol) == Ordering::Equal {
        // Linear: K1·d = N − K0.
        let roots = if k1.sign(tol) == Ordering::Equal {
            Vec::new()
        } else {
            vec![(1, c.neg().div(k1))]
        };
        let reach = if roots.is_empty() {
            Ordering::Less
        } else {
            Ordering::Greater
        };
        let _ = reach;
        return QuadraticRoots {
            discriminant: Val::int(1),
            roots,
        };
    }
    let disc = k1.square().sub(&Val::int(4).mul(k2).mul(&c));
    let reach = disc.sign(tol * scale * scale);
    let root = disc.sqrt();
    let two_a = Val::int(2).mul(k2);
    let signs: &[i64] = match reach {
        Ordering::Greater => &[1, -1],
        Ordering::Equal => &[1],
        Ordering::Less => &[],
    };
    let roots = signs
        .iter()
        .map(|&s| {
            let r = if reach == Ordering::Equal {
                Val::int(0)
            } else if s > 0 {
                root.clone()
            } else {
                root.neg()
            };
            (s, k1.neg().add(&r).div(&two_a))
        })
        .collect();
    QuadraticRoots {
        discriminant: disc,
        roots,
    }
}

/// The 2nd joint from the linear system u_i − R_i = P_i·c + Q_i·s (i over the two rows):
/// (cos q, sin q) by Cramer's rule, or `None` when the system is singular.
pub(crate) fn linear_pair(
    p: [&Val; 2],
    q: [&Val; 2],
    rhs: [&Val; 2],
    scale: f64,
) -> Option<(Val, Val, Val)> {
    let det = p[0].mul(q[1]).sub(&p[1].mul(q[0]));
    if det.sign(1e-12 * scale * scale) == Ordering::Equal {
        return None;
    }
    let c = rhs[0].mul(q[1]).sub(&rhs[1].mul(q[0])).div(&det);
    let s = p[0].mul(rhs[1]).sub(&p[1].mul(rhs[0])).div(&det);
    Some((c, s, det))
}

#[cfg(test)]
mod tests {
    use super::*;
    use crate::algebra::lower::value;
    use crate::algebra::number::Number;

    fn poly(s: &str) -> Poly {
        value(s).unwrap().expand().unwrap()
    }

    #[test]
    fn sinusoids_are_read_and_solved() {
        let q = Symbol::new("q1");
        let (a, b, r) = split_sinusoid(&poly("x*cos(q1) + y*sin(q1) + 3"), &q).unwrap();
        assert_eq!((a, b, r), (poly("x"), poly("y"), poly("3")));
        assert!(split_sinusoid(&poly("cos(q1)*sin(q1)"), &q).is_none());
        assert!(split_sinusoid(&poly("cos(q1)^2"), &q).is_none());
        // 3c + 4s = 5: one root (D = 0), exactly cos = 3/5, sin = 4/5.
        let r = sinusoid(Val::int(3), Val::int(4), Val::int(5), 5.0);
        assert_eq!((r.reach, r.roots.len()), (Ordering::Equal, 1));
        assert_eq!(r.roots[0].1.exact, Some(Number::ratio(3, 5)));
        // 3c + 4s = 0: two roots, each satisfying the equation.
        let r = sinusoid(Val::int(3), Val::int(4), Val::int(0), 5.0);
        assert_eq!(r.roots.len(), 2);
        for (_, c, s) in &r.roots {
            assert!((3.0 * c.float + 4.0 * s.float).abs() < 1e-15);
            assert!((c.float.powi(2) + s.float.powi(2) - 1.0).abs() < 1e-15);
        }
        // 3c + 4s = 6: beyond reach.
        let r = sinusoid(Val::int(3), Val::int(4), Val::int(6), 5.0);
        assert_eq!((r.reach, r.roots.len()), (Ordering::Less, 0));
        // A = B = 0: free when C = 0, impossible otherwise.
        let r = sinusoid(Val::int(0), Val::int(0), Val::int(0), 1.0);
        assert!(r.degenerate && r.reach == Ordering::Equal && r.roots.is_empty());
    }

    #[test]
    fn a_quadratic_in_a_prismatic_joint() {
        // d² + 0.154² = N with N = 0.154² + 0.25: d = ±0.5.
        let k = [
            Val::exact(Number::ratio(154 * 154, 1_000_000)),
            Val::int(0),
            Val::int(1),
        ];
        let n = k[0].add(&Val::exact(Number::ratio(1, 4)));
        let r = quadratic(&k, &n, 1.0);
        let ds: Vec<Option<Number>> = r.roots.iter().map(|(_, d)| d.exact.clone()).collect();
        assert_eq!(ds, [Some(Number::ratio(1, 2)), Some(Number::ratio(-1, 2))]);
    }
}
