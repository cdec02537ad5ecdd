//! The context of the ik-spatial solver's builder (the variables each symbol and each solved
//! joint's cosine and sine stand for, the table's matrices in them) and the arm's steps shared by
//! both methods: joints 3 and 2 from the point in frame 1 (the reach, then the linear system).

use super::IkSpatial;
use crate::algebra::angle::AngleVar;
use crate::algebra::expr::Expr;
use crate::algebra::matrix::Matrix;
use crate::algebra::poly::{Atom, Poly};
use crate::algebra::symbol::Symbol;
use crate::kinds::common::solver::{Cmp, Cond, Operand, Solver, Stmt, Var, block};
use crate::kinematics::ik_spatial::position::Norm;

pub(super) type Built<T> = Result<T, &'static str>;
pub(super) type M4 = [[Expr; 4]; 4];

pub(super) const UNKNOWN: &str = "the solver reads a value it has not computed";

/// The program being built: the variables each symbol and each solved joint's cosine and sine
/// stand for.
pub(super) struct Ctx<'a> {
    pub(super) s: Solver,
    pub(super) syms: Vec<(Symbol, Var)>,
    pub(super) trig: Vec<(Symbol, Var, Var)>,
    pub(super) p: &'a IkSpatial,
    /// The arm's size S.
    pub(super) scale: f64,
    /// K0, K1, K2 of the reach (|u|² = K0 + K1·cos q3 + K2·sin q3, or K0 + K1·d + K2·d²):
    /// a number, or a constant computed once.
    pub(super) ks: [Expr; 3],
}

pub(super) fn v(x: Var) -> Expr {
    Solver::expr(x)
}

pub(super) fn mul(a: Expr, b: Expr) -> Expr {
    Expr::mul(vec![a, b])
}

pub(super) fn sub(a: Expr, b: Expr) -> Expr {
    Expr::add(vec![a, b.negate()])
}

pub(super) fn square(a: Expr) -> Expr {
    Expr::Pow(Box::new(a), 2)
}

pub(super) fn over(a: Expr, b: Var) -> Expr {
    mul(a, Expr::Pow(Box::new(v(b)), -1))
}

pub(super) fn signed(e: Expr, sign: i64) -> Expr {
    if sign < 0 { e.negate() } else { e }
}

pub(super) fn num(x: i64) -> Expr {
    Expr::int(x)
}

pub(super) fn mat_mul(a: &M4, b: &M4) -> M4 {
    std::array::from_fn(|i| {
        std::array::from_fn(|j| Expr::add((0..4).map(|k| mul(a[i][k].clone(), b[k][j].clone())).collect()))
    })
}

/// [R p; 0 1]⁻¹ = [Rᵀ −Rᵀp; 0 1].
pub(super) fn rigid_inverse(m: &M4) -> M4 {
    std::array::from_fn(|i| {
        std::array::from_fn(|j| match (i, j) {
            (3, j) => num(i64::from(j == 3)),
            (i, 3) => Expr::add(
                (0..3)
                    .map(|l| mul(m[l][i].clone(), m[l][3].clone()).negate())
                    .collect(),
            ),
            (i, j) => m[j][i].clone(),
        })
    })
}

impl Ctx<'_> {
    pub(super) fn var(&mut self, name: &str) -> Var {
        self.s.var(name)
    }

    pub(super) fn sym(&self, s: &Symbol) -> Built<Var> {
        self.syms
            .iter()
            .find(|(t, _)| t == s)
            .map(|(_, x)| *x)
            .ok_or(UNKNOWN)
    }

    /// A canonical form in the program's variables.
    pub(super) fn poly(&self, p: &Poly) -> Built<Expr> {
        let mut terms = Vec::new();
        for (m, c) in p.terms() {
            let mut fs = vec![Expr::Num(c.clone())];
            for (a, e) in &m.0 {
                let base = match a {
                    Atom::Param(s) => v(self.sym(s)?),
                    Atom::Cos(AngleVar::Sym(q)) | Atom::Sin(AngleVar::Sym(q)) => {
                        let (_, c, s) = self.trig.iter().find(|(t, _, _)| t == q).ok_or(UNKNOWN)?;
                        v(if matches!(a, Atom::Cos(_)) { *c } else { *s })
                    }
                    Atom::Cos(k) => Expr::cos(&k.form()),
                    Atom::Sin(k) => Expr::sin(&k.form()),
                };
                fs.push(if *e == 1 {
                    base
                } else {
                    Expr::Pow(Box::new(base), *e)
                });
            }
            terms.push(Expr::mul(fs));
        }
        Ok(Expr::add(terms))
    }

    pub(super) fn polys<const N: usize>(&self, ps: &[Poly; N]) -> Built<[Expr; N]> {
        let mut out: [Expr; N] = std::array::from_fn(|_| num(0));
        for (o, p) in out.iter_mut().zip(ps) {
            *o = self.poly(p)?;
        }
        Ok(out)
    }

    /// The product of links `ks` in canonical form, inverted where asked (exactly, so that
    /// what cancels is gone before the code is written), in the program's variables.
    pub(super) fn links(&self, ks: &[usize], inverse: bool) -> Built<M4> {
        let mut t = Matrix::<Poly>::identity(4);
        for &k in ks {
            t = t
                .mul(&self.p.arm.links[k])
                .map_err(|_| "a product of link transforms is too large")?;
        }
        if inverse {
            t = t
                .htm_inverse()
                .ok_or("a link transform is not homogeneous")?
                .map_err(|_| "an inverse of link transforms is too large")?;
        }
        self.matrix(&t)
    }

    pub(super) fn matrix(&self, l: &Matrix<Poly>) -> Built<M4> {
        let mut out: M4 = std::array::from_fn(|_| std::array::from_fn(|_| num(0)));
        for (i, row) in out.iter_mut().enumerate() {
            for (j, e) in row.iter_mut().enumerate() {
                *e = self.poly(l.get(i, j))?;
            }
        }
        Ok(out)
    }

    /// An expression of the file (a base or tool frame's entry) in the program's variables.
    pub(super) fn rename(&self, e: &Expr) -> Built<Expr> {
        Ok(match e {
            Expr::Num(_) => e.clone(),
            Expr::Param(s) => v(self.sym(s)?),
            Expr::Cos(f) | Expr::Sin(f) => {
                if !f.terms().is_empty() {
                    return Err("an angle of a frame is not a number");
                }
                e.clone()
            }
            Expr::Pow(b, k) => Expr::Pow(Box::new(self.rename(b)?), *k),
            Expr::Mul(fs) => Expr::mul(fs.iter().map(|f| self.rename(f)).collect::<Built<_>>()?),
            Expr::Add(ts) => Expr::add(ts.iter().map(|t| self.rename(t)).collect::<Built<_>>()?),
        })
    }

    pub(super) fn frame(&self, m: &Matrix<Expr>) -> Built<M4> {
        let mut out: M4 = std::array::from_fn(|_| std::array::from_fn(|_| num(0)));
        for (i, row) in out.iter_mut().enumerate() {
            for (j, e) in row.iter_mut().enumerate() {
                *e = self.rename(m.get(i, j))?;
            }
        }
        Ok(out)
    }

    /// New variables defined by one block.
    pub(super) fn define(&mut self, outs: Vec<(&str, Expr)>) -> (Stmt, Vec<Var>) {
        let mut vars = Vec::new();
        let mut list = Vec::new();
        for (name, e) in outs {
            let x = self.var(name);
            vars.push(x);
            list.push((x, e, false));
        }
        (block(list), vars)
    }

    /// The cosine and sine of a joint, found: its angle by atan2, and both for what follows.
    pub(super) fn solved(&mut self, q: usize, c: Var, s: Var) -> (Stmt, Var) {
        let joint = self.p.arm.joints[q].clone();
        let angle = self.var(joint.name());
        self.trig.push((joint, c, s));
        (
            Stmt::Atan2 {
                var: angle,
                y: Operand::Var(s),
                x: Operand::Var(c),
                assign: false,
            },
            angle,
        )
    }

    /// The tolerance of a value of dimension length^k.
    pub(super) fn tol(&self, k: i32) -> f64 {
        1e-12 * self.scale.powi(k)
    }
}

pub(super) fn assign(outs: Vec<(Var, Expr)>) -> Stmt {
    block(outs.into_iter().map(|(x, e)| (x, e, true)).collect())
}

pub(super) fn le(lhs: Var, rhs: f64) -> Cond {
    Cond {
        lhs,
        cmp: Cmp::Le,
        rhs: Operand::Num(rhs),
    }
}

pub(super) type Rest<'r> = dyn FnMut(&mut Ctx, &mut Vec<Var>) -> Built<Vec<Stmt>> + 'r;

/// Joints 3 and 2 from the point `u` in frame 1 (the reach, then the linear system), then
/// `rest` with them solved.
pub(super) fn arm_joints(cx: &mut Ctx, u: &[Var], joints: &mut Vec<Var>, rest: &mut Rest) -> Built<Vec<Stmt>> {
    let p = cx.p;
    let arm = &p.arm;
    let two = arm.two.clone();
    let ks = match &two.reading {
        Norm::Revolute { k } | Norm::Prismatic { k } => k.clone(),
    };
    let kv = cx.ks.clone();
    let mut out = Vec::new();
    // |u − centre|², the centre on axis 2 (frame 1's origin, or a modified table's shoulder).
    let mut from = Vec::with_capacity(3);
    for (x, c) in u.iter().zip(&two.centre) {
        from.push(if c.is_zero() { v(*x) } else { sub(v(*x), cx.poly(c)?) });
    }
    let n = Expr::add(from.into_iter().map(square).collect());
    let third = arm.joints[2].clone();
    let (roots_body, disc, tol, root): (Vec<Stmt>, Var, f64, Var);
    let mut at3 = Vec::new();
    match &two.reading {
        Norm::Revolute { .. } => {
            // K0 + K1·cos q3 + K2·sin q3 = |u|².
            let (stmt, cv) = cx.define(vec![("E3", sub(n, kv[0].clone()))]);
            out.push(stmt);
            let (stmt, rv) = cx.define(vec![("rho3", Expr::add(vec![square(kv[1].clone()), square(kv[2].clone())]))]);
            out.push(stmt);
            let (stmt, dv) = cx.define(vec![("D3", sub(v(rv[0]), square(v(cv[0]))))]);
            out.push(stmt);
            let r3 = cx.var("r3");
            let (stmt, cs) = cx.define(vec![
                (
                    "c3",
                    over(sub(mul(kv[1].clone(), v(cv[0])), mul(kv[2].clone(), v(r3))), rv[0]),
                ),
                (
                    "s3",
                    over(Expr::add(vec![mul(kv[2].clone(), v(cv[0])), mul(kv[1].clone(), v(r3))]), rv[0]),
                ),
            ]);
            at3.push(stmt);
            let (stmt, q3) = cx.solved(2, cs[0], cs[1]);
            at3.push(stmt);
            joints.push(q3);
            disc = dv[0];
            tol = cx.tol(4);
            root = r3;
        }
        Norm::Prismatic { .. } => {
            // K2·d² + K1·d + K0 = |u|².
            let k2 = ks[2]
                .eval(&|s| {
                    p.named
                        .iter()
                        .find(|(t, _)| t == s)
                        .map_or_else(|| p.values.float_of(s), |(_, e)| p.values.float(e))
                })
                .abs();
            let (stmt, cv) = cx.define(vec![("E3", sub(kv[0].clone(), n))]);
            out.push(stmt);
            if k2 <= cx.tol(0) {
                // Linear: K1·d = |u|² − K0, one root.
                let (stmt, dv) = cx.define(vec![(third.name(), mul(v(cv[0]).negate(), Expr::Pow(Box::new(kv[1].clone()), -1)))]);
                out.push(stmt);
                cx.syms.push((third, dv[0]));
                joints.push(dv[0]);
                out.extend(after_third(cx, u, joints, rest)?);
                return Ok(out);
            }
            let (stmt, dv) = cx.define(vec![(
                "D3",
                sub(square(kv[1].clone()), Expr::mul(vec![num(4), kv[2].clone(), v(cv[0])])),
            )]);
            out.push(stmt);
            let (stmt, tw) = cx.define(vec![("twoK2", mul(num(2), kv[2].clone()))]);
            out.push(stmt);
            let r3 = cx.var("r3");
            let (stmt, d3) = cx.define(vec![(
                third.name(),
                over(sub(v(r3), kv[1].clone()), tw[0]),
            )]);
            at3.push(stmt);
            cx.syms.push((third, d3[0]));
            joints.push(d3[0]);
            disc = dv[0];
            tol = cx.tol(3);
            root = r3;
        }
    }
    at3.extend(after_third(cx, u, joints, rest)?);
    roots_body = at3;
    out.push(Stmt::Roots {
        disc,
        tol,
        root,
        body: roots_body,
    });
    Ok(out)
}

/// Joint 2 from the linear system P·cos q2 + Q·sin q2 = u_i − R (two rows), then `rest`.
pub(super) fn after_third(cx: &mut Ctx, u: &[Var], joints: &mut Vec<Var>, rest: &mut Rest) -> Built<Vec<Stmt>> {
    let two = cx.p.arm.two.clone();
    let mut outs = Vec::new();
    for (r, name) in [(0usize, "0"), (1, "1")] {
        let (pp, qq, rr) = &two.linear[r];
        outs.push((format!("P{name}"), cx.poly(pp)?));
        outs.push((format!("Q{name}"), cx.poly(qq)?));
        outs.push((format!("e{name}"), sub(v(u[two.rows[r]]), cx.poly(rr)?)));
    }
    let (stmt, lv) = cx.define(outs.iter().map(|(n, e)| (n.as_str(), e.clone())).collect());
    let mut out = vec![stmt];
    let (p0, q0, e0, p1, q1, e1) = (lv[0], lv[1], lv[2], lv[3], lv[4], lv[5]);
    let (stmt, det) = cx.define(vec![("det2", sub(mul(v(p0), v(q1)), mul(v(p1), v(q0))))]);
    out.push(stmt);
    let (stmt, det_sq) = cx.define(vec![("det2sq", square(v(det[0])))]);
    out.push(stmt);
    let c2 = cx.var("c2");
    let s2 = cx.var("s2");
    out.push(Stmt::Declare(vec![c2, s2]));
    out.push(Stmt::If {
        // A singular system: the point on axis 2, joint 2 free (shown at 0).
        cond: le(det_sq[0], cx.tol(2).powi(2)),
        then: vec![assign(vec![(c2, num(1)), (s2, num(0))])],
        otherwise: vec![assign(vec![
            (c2, over(sub(mul(v(e0), v(q1)), mul(v(e1), v(q0))), det[0])),
            (s2, over(sub(mul(v(p0), v(e1)), mul(v(p1), v(e0))), det[0])),
        ])],
    });
    let (stmt, q2) = cx.solved(1, c2, s2);
    out.push(stmt);
    // Joint 2 before joint 3 in the vector.
    let q3 = joints.pop().ok_or(UNKNOWN)?;
    joints.push(q2);
    joints.push(q3);
    out.extend(rest(cx, joints)?);
    Ok(out)
}

/// The index of a joint.
pub(super) fn index(cx: &Ctx, q: &Symbol) -> Built<usize> {
    cx.p.arm.joints.iter().position(|t| t == q).ok_or(UNKNOWN)
}
