//! Code export of an ik-spatial problem: the solver shape, one function from a 4×4 pose to
//! every joint vector that reaches it, written from the derived closed form (the formulas of
//! `kinematics::ik_spatial`, in the table's symbols, its numbers as named constants), in the
//! order `branches::solve` takes the steps: the base and tool frames undone, the wrist point,
//! joint 1 from A·cos q1 + B·sin q1 = C, then (spherical wrist) the reach for joint 3, joint 2
//! from the linear system, the wrist's Euler set on ³R₆ = (⁰R₃)ᵀR; or (parallel axes) the
//! wrist row for joints 5 and 6, the planar problem for joints 3 and 2, joint 4 off ³T₄.
//!
//! The file's own target is solved and verified first (as `check` does); the code does not
//! depend on it. Tolerances are those of `branches::solve`, relative to the arm's size S (the
//! sum of its |a| and |d|): a discriminant within 10⁻¹²·S^k of zero (k its dimension) is one
//! root, below that none.

use super::IkSpatial;
use crate::algebra::angle::AngleVar;
use crate::algebra::expr::Expr;
use crate::algebra::matrix::Matrix;
use crate::algebra::number::Number;
use crate::algebra::poly::{Atom, Poly};
use crate::algebra::symbol::Symbol;
use crate::codegen::solver::{Cmp, Cond, Operand, Solver, Stmt, Var, block};
use crate::kinematics::ik_spatial::classify::{Method, WristPart};
use crate::kinematics::ik_spatial::orientation::{Euler, Lined, Trig};
use crate::kinematics::ik_spatial::position::Norm;
use crate::kinematics::ik_spatial::{point_symbols, rotation_symbols, wrist_names, world_point};
use crate::kinds::kind::{ExportFn, ExportTable, Exported};
use crate::solution::SolveError;

impl Exported for IkSpatial {
    const FUNCTIONS: &'static [&'static str] = &["ik"];
    const SOLVER: bool = true;

    fn table(&self) -> ExportTable<'_> {
        ExportTable {
            chain: &self.chain,
            ends: &self.ends,
            robot: self.robot.as_deref(),
        }
    }

    fn functions(&self) -> Result<Vec<ExportFn>, SolveError> {
        Ok(Vec::new())
    }

    fn solver(&self) -> Result<Solver, SolveError> {
        super::derive::derive(self)?;
        build(self).map_err(|what| SolveError::Derivation { what })
    }
}

type Built<T> = Result<T, &'static str>;
type M4 = [[Expr; 4]; 4];

const UNKNOWN: &str = "the solver reads a value it has not computed";

/// The program being built: the variables each symbol and each solved joint's cosine and sine
/// stand for.
struct Ctx<'a> {
    s: Solver,
    syms: Vec<(Symbol, Var)>,
    trig: Vec<(Symbol, Var, Var)>,
    p: &'a IkSpatial,
    /// The arm's size S.
    scale: f64,
    /// K0, K1, K2 of the reach (|u|² = K0 + K1·cos q3 + K2·sin q3, or K0 + K1·d + K2·d²):
    /// a number, or a constant computed once.
    ks: [Expr; 3],
}

fn v(x: Var) -> Expr {
    Solver::expr(x)
}

fn mul(a: Expr, b: Expr) -> Expr {
    Expr::mul(vec![a, b])
}

fn sub(a: Expr, b: Expr) -> Expr {
    Expr::add(vec![a, b.negate()])
}

fn square(a: Expr) -> Expr {
    Expr::Pow(Box::new(a), 2)
}

fn over(a: Expr, b: Var) -> Expr {
    mul(a, Expr::Pow(Box::new(v(b)), -1))
}

fn signed(e: Expr, sign: i64) -> Expr {
    if sign < 0 { e.negate() } else { e }
}

fn num(x: i64) -> Expr {
    Expr::int(x)
}

fn mat_mul(a: &M4, b: &M4) -> M4 {
    std::array::from_fn(|i| {
        std::array::from_fn(|j| Expr::add((0..4).map(|k| mul(a[i][k].clone(), b[k][j].clone())).collect()))
    })
}

/// [R p; 0 1]⁻¹ = [Rᵀ −Rᵀp; 0 1].
fn rigid_inverse(m: &M4) -> M4 {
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
    fn var(&mut self, name: &str) -> Var {
        self.s.var(name)
    }

    fn sym(&self, s: &Symbol) -> Built<Var> {
        self.syms
            .iter()
            .find(|(t, _)| t == s)
            .map(|(_, x)| *x)
            .ok_or(UNKNOWN)
    }

    /// A canonical form in the program's variables.
    fn poly(&self, p: &Poly) -> Built<Expr> {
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

    fn polys<const N: usize>(&self, ps: &[Poly; N]) -> Built<[Expr; N]> {
        let mut out: [Expr; N] = std::array::from_fn(|_| num(0));
        for (o, p) in out.iter_mut().zip(ps) {
            *o = self.poly(p)?;
        }
        Ok(out)
    }

    /// The product of links `ks` in canonical form, inverted where asked (exactly, so that
    /// what cancels is gone before the code is written), in the program's variables.
    fn links(&self, ks: &[usize], inverse: bool) -> Built<M4> {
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

    fn matrix(&self, l: &Matrix<Poly>) -> Built<M4> {
        let mut out: M4 = std::array::from_fn(|_| std::array::from_fn(|_| num(0)));
        for (i, row) in out.iter_mut().enumerate() {
            for (j, e) in row.iter_mut().enumerate() {
                *e = self.poly(l.get(i, j))?;
            }
        }
        Ok(out)
    }

    /// An expression of the file (a base or tool frame's entry) in the program's variables.
    fn rename(&self, e: &Expr) -> Built<Expr> {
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

    fn frame(&self, m: &Matrix<Expr>) -> Built<M4> {
        let mut out: M4 = std::array::from_fn(|_| std::array::from_fn(|_| num(0)));
        for (i, row) in out.iter_mut().enumerate() {
            for (j, e) in row.iter_mut().enumerate() {
                *e = self.rename(m.get(i, j))?;
            }
        }
        Ok(out)
    }

    /// New variables defined by one block.
    fn define(&mut self, outs: Vec<(&str, Expr)>) -> (Stmt, Vec<Var>) {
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
    fn solved(&mut self, q: usize, c: Var, s: Var) -> (Stmt, Var) {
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
    fn tol(&self, k: i32) -> f64 {
        1e-12 * self.scale.powi(k)
    }
}

fn assign(outs: Vec<(Var, Expr)>) -> Stmt {
    block(outs.into_iter().map(|(x, e)| (x, e, true)).collect())
}

fn le(lhs: Var, rhs: f64) -> Cond {
    Cond {
        lhs,
        cmp: Cmp::Le,
        rhs: Operand::Num(rhs),
    }
}

/// The solver of an ik-spatial problem.
fn build(p: &IkSpatial) -> Built<Solver> {
    let arm = &p.arm;
    let size: f64 = p
        .chain
        .links
        .iter()
        .map(|l| {
            let at = |s: &Symbol| {
                if Some(s) == l.variable.as_ref() {
                    0.0
                } else {
                    p.values.float_of(s)
                }
            };
            l.a.eval(&at).abs() + l.d.eval(&at).abs()
        })
        .sum();
    let mut cx = Ctx {
        s: Solver::new("ik"),
        syms: Vec::new(),
        trig: Vec::new(),
        p,
        scale: size.max(1e-300),
        ks: [num(0), num(0), num(0)],
    };
    cx.s.joints = arm
        .joints
        .iter()
        .zip(&arm.prismatic)
        .map(|(q, pr)| (q.name().to_string(), *pr))
        .collect();
    cx.s.most = 8;
    cx.s.doc = doc(p);
    // The table's named numbers and the file's values: constants.
    for (s, e) in &p.named {
        let x = cx.var(s.name());
        cx.s.constants.push((x, p.values.float(e)));
        cx.syms.push((s.clone(), x));
    }
    for (s, n) in &p.values.0 {
        if cx.syms.iter().any(|(t, _)| t == s) {
            continue;
        }
        let x = cx.var(s.name());
        cx.s.constants.push((x, n.to_f64()));
        cx.syms.push((s.clone(), x));
    }
    let mut body = Vec::new();
    // The reach's coefficients, constants of the table: computed once.
    let ks = match &arm.two.reading {
        Norm::Revolute { k } | Norm::Prismatic { k } => k.clone(),
    };
    let mut outs = Vec::new();
    for (i, k) in ks.iter().enumerate() {
        let e = cx.poly(k)?;
        if matches!(e, Expr::Num(_)) {
            cx.ks[i] = e;
        } else {
            outs.push((i, e));
        }
    }
    let names: Vec<String> = outs.iter().map(|(i, _)| format!("K{i}")).collect();
    let (stmt, kv) = cx.define(
        names
            .iter()
            .zip(&outs)
            .map(|(n, (_, e))| (n.as_str(), e.clone()))
            .collect(),
    );
    body.push(stmt);
    for ((i, _), x) in outs.iter().zip(kv) {
        cx.ks[*i] = v(x);
    }
    // The pose of the chain: ⁰T₆ = base⁻¹·T·tool⁻¹ (T itself without base and tool frames).
    let r = rotation_symbols();
    let pt = point_symbols();
    let target = |i: usize, j: usize| if j < 3 { r[i][j].clone() } else { pt[i].clone() };
    if p.ends.is_empty() {
        for i in 0..3 {
            for j in 0..4 {
                let x = cx.var(target(i, j).name());
                cx.s.pose.push((x, i, j));
                cx.syms.push((target(i, j), x));
            }
        }
    } else {
        let mut world: M4 = std::array::from_fn(|_| std::array::from_fn(|_| num(0)));
        for (i, row) in world.iter_mut().enumerate().take(3) {
            for (j, e) in row.iter_mut().enumerate() {
                let x = cx.var(&format!("w{}{}", i + 1, j + 1));
                cx.s.pose.push((x, i, j));
                *e = v(x);
            }
        }
        world[3][3] = num(1);
        let mut t = world;
        if let Some(b) = &p.ends.base {
            t = mat_mul(&rigid_inverse(&cx.frame(&b.matrix())?), &t);
        }
        if let Some(f) = &p.ends.tool {
            t = mat_mul(&t, &rigid_inverse(&cx.frame(&f.matrix())?));
        }
        let mut outs = Vec::new();
        for (i, row) in t.iter().enumerate().take(3) {
            for (j, e) in row.iter().enumerate() {
                outs.push((target(i, j).name().to_string(), e.clone()));
            }
        }
        let (stmt, vars) = cx.define(outs.iter().map(|(n, e)| (n.as_str(), e.clone())).collect());
        body.push(stmt);
        for (k, x) in vars.into_iter().enumerate() {
            cx.syms.push((target(k / 4, k % 4), x));
        }
    }
    // The wrist point.
    let wp = cx.polys(&world_point(&arm.point.in_last))?;
    let names = wrist_names();
    let (stmt, wv) = cx.define(
        names
            .iter()
            .zip(wp)
            .map(|(n, e)| (n.name(), e))
            .collect(),
    );
    body.push(stmt);
    for (n, x) in names.iter().zip(wv) {
        cx.syms.push((n.clone(), x));
    }
    // Joint 1: A·cos q1 + B·sin q1 = C.
    let sh = &arm.shoulder;
    let (stmt, abc) = cx.define(vec![
        ("A1", cx.poly(&sh.a)?),
        ("B1", cx.poly(&sh.b)?),
        ("C1", cx.poly(&sh.c)?),
    ]);
    body.push(stmt);
    let (a, b, c) = (abc[0], abc[1], abc[2]);
    let (stmt, rd) = cx.define(vec![("rho1", Expr::add(vec![square(v(a)), square(v(b))]))]);
    body.push(stmt);
    let rho = rd[0];
    let (stmt, dd) = cx.define(vec![("D1", sub(v(rho), square(v(c))))]);
    body.push(stmt);
    let root = cx.var("r1");
    let c1 = cx.var("c1");
    let s1 = cx.var("s1");
    let mut inner = vec![
        Stmt::Declare(vec![c1, s1]),
        Stmt::If {
            // A = B = 0: the wrist point on axis 1, joint 1 free (shown at 0).
            cond: le(rho, cx.tol(1).powi(2)),
            then: vec![assign(vec![(c1, num(1)), (s1, num(0))])],
            otherwise: vec![assign(vec![
                (
                    c1,
                    over(sub(mul(v(a), v(c)), mul(v(b), v(root))), rho),
                ),
                (
                    s1,
                    over(Expr::add(vec![mul(v(b), v(c)), mul(v(a), v(root))]), rho),
                ),
            ])],
        },
    ];
    let (stmt, q1) = cx.solved(0, c1, s1);
    inner.push(stmt);
    let mut joints = vec![q1];
    let rest = match (&arm.method, &arm.wrist) {
        (Method::SphericalWrist, WristPart::Spherical { euler, lined, .. }) => {
            let u = cx.polys(&sh.lhs)?;
            let (stmt, uv) = cx.define(vec![("u1", u[0].clone()), ("u2", u[1].clone()), ("u3", u[2].clone())]);
            let mut steps = vec![stmt];
            let (euler, lined) = (euler.clone(), lined.clone());
            steps.extend(arm_joints(&mut cx, &uv, &mut joints, &mut |cx, joints| {
                spherical_wrist(cx, &euler, &lined, joints)
            })?);
            steps
        }
        (
            Method::ParallelAxes,
            WristPart::Parallel {
                lhs,
                pattern,
                point,
                single,
                ..
            },
        ) => {
            let row = cx.polys(lhs)?;
            let (stmt, rv) = cx.define(vec![("m1", row[0].clone()), ("m2", row[1].clone()), ("m3", row[2].clone())]);
            let mut steps = vec![stmt];
            steps.extend(parallel(&mut cx, pattern, &rv, point, single, &joints)?);
            steps
        }
        _ => return Err("the method and its wrist disagree"),
    };
    inner.extend(rest);
    body.push(Stmt::Roots {
        disc: dd[0],
        tol: cx.tol(2),
        root,
        body: inner,
    });
    cx.s.body = body;
    Ok(cx.s)
}

type Rest<'r> = dyn FnMut(&mut Ctx, &mut Vec<Var>) -> Built<Vec<Stmt>> + 'r;

/// Joints 3 and 2 from the point `u` in frame 1 (the reach, then the linear system), then
/// `rest` with them solved.
fn arm_joints(cx: &mut Ctx, u: &[Var], joints: &mut Vec<Var>, rest: &mut Rest) -> Built<Vec<Stmt>> {
    let p = cx.p;
    let arm = &p.arm;
    let two = arm.two.clone();
    let ks = match &two.reading {
        Norm::Revolute { k } | Norm::Prismatic { k } => k.clone(),
    };
    let kv = cx.ks.clone();
    let mut out = Vec::new();
    let n = Expr::add(u.iter().map(|x| square(v(*x))).collect());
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
fn after_third(cx: &mut Ctx, u: &[Var], joints: &mut Vec<Var>, rest: &mut Rest) -> Built<Vec<Stmt>> {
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
fn index(cx: &Ctx, q: &Symbol) -> Built<usize> {
    cx.p.arm.joints.iter().position(|t| t == q).ok_or(UNKNOWN)
}

/// The wrist of a spherical-wrist arm: ³R₆ = (⁰R₃)ᵀ·R read by its Euler set.
fn spherical_wrist(cx: &mut Ctx, e: &Euler, lined: &[Lined], joints: &[Var]) -> Built<Vec<Stmt>> {
    let t03 = cx.links(&[0, 1, 2], false)?;
    let mut outs = Vec::new();
    for (i, row) in t03.iter().enumerate().take(3) {
        for (j, x) in row.iter().enumerate().take(3) {
            outs.push((format!("r03_{}{}", i + 1, j + 1), x.clone()));
        }
    }
    let (stmt, r03) = cx.define(outs.iter().map(|(n, x)| (n.as_str(), x.clone())).collect());
    let mut out = vec![stmt];
    let rs = rotation_symbols();
    let mut rv = [[0usize; 3]; 3];
    for i in 0..3 {
        for j in 0..3 {
            rv[i][j] = cx.sym(&rs[i][j])?;
        }
    }
    // ³R₆[i][j] = Σ_l ⁰R₃[l][i]·R[l][j].
    let m = |i: usize, j: usize| -> Expr {
        Expr::add((0..3).map(|l| mul(v(r03[3 * l + i]), v(rv[l][j]))).collect())
    };
    let (i, j) = e.at;
    let others: Vec<usize> = (0..3).filter(|c| *c != j).collect();
    let col = e.col.as_ref().ok_or("a spherical wrist without a column pattern")?;
    let rows: Vec<usize> = (0..3).filter(|r| *r != i).collect();
    let mut outs = vec![
        ("tm".to_string(), signed(m(i, j), e.sign)),
        (format!("m{}{}", i + 1, others[0] + 1), m(i, others[0])),
        (format!("m{}{}", i + 1, others[1] + 1), m(i, others[1])),
    ];
    for r in &rows {
        outs.push((format!("m{}{}", r + 1, j + 1), m(*r, j)));
    }
    let (stmt, mv) = cx.define(outs.iter().map(|(n, x)| (n.as_str(), x.clone())).collect());
    out.push(stmt);
    let tm = mv[0];
    let at_row = |c: usize| mv[1 + others.iter().position(|o| *o == c).unwrap_or(0)];
    let at_col = |r: usize| mv[3 + rows.iter().position(|o| *o == r).unwrap_or(0)];
    let (stmt, u2) = cx.define(vec![(
        "u5sq",
        Expr::add(vec![square(v(mv[1])), square(v(mv[2]))]),
    )]);
    out.push(stmt);
    let u = cx.var("u5");
    let (im, ir, ic) = (index(cx, &e.middle)?, index(cx, &e.row.joint)?, index(cx, &col.joint)?);
    let p = cx.p;
    let qs: Vec<Var> = (3..6).map(|k| cx.var(p.arm.joints[k].name())).collect();
    let q = |k: usize| qs[k - 3];
    // Lined up: trig(q_m) = τ = ±1 and the outer joints turn as one by F; q_col shown at 0.
    let lined_arm = |cx: &mut Ctx, tau: i64| -> Built<Vec<Stmt>> {
        let (y, x) = match e.trig {
            Trig::Cos => (0.0, tau as f64),
            Trig::Sin => (tau as f64, 0.0),
        };
        let mut arm = vec![Stmt::Atan2 {
            var: q(im),
            y: Operand::Num(y),
            x: Operand::Num(x),
            assign: true,
        }];
        match lined.iter().find(|l| l.tau == tau) {
            Some(l) => {
                let entry = |(r, c, s): (usize, usize, i64)| signed(m(r, c), s);
                let (stmt, cf) = cx.define(vec![("cF", entry(l.cos_at)), ("sF", entry(l.sin_at))]);
                arm.push(stmt);
                let f = cx.var("F");
                arm.push(Stmt::Atan2 {
                    var: f,
                    y: Operand::Var(cf[1]),
                    x: Operand::Var(cf[0]),
                    assign: false,
                });
                let nb = l.form.coefficient(&cx.p.arm.joints[ir]);
                let constant = l.form.constant_part().eval(&|_| 0.0);
                let mut value = v(f);
                if constant != 0.0 {
                    let k = cx.var("F0");
                    cx.s.constants.push((k, constant));
                    value = sub(value, v(k));
                }
                if nb == 0 {
                    return Err("a lined-up wrist whose angle does not hold the row joint");
                }
                let value = mul(Expr::Num(Number::ratio(1, nb)), value);
                arm.push(assign(vec![(q(ic), num(0)), (q(ir), value)]));
            }
            None => arm.push(assign(vec![(q(ic), num(0)), (q(ir), num(0))])),
        }
        Ok(arm)
    };
    let plus = lined_arm(cx, 1)?;
    let minus = lined_arm(cx, -1)?;
    let lined_stmt = Stmt::If {
        cond: Cond {
            lhs: tm,
            cmp: Cmp::Ge,
            rhs: Operand::Num(0.0),
        },
        then: plus,
        otherwise: minus,
    };
    // Not lined up: u = ±√(e₁² + e₂²), trig(q_m) = sign·entry, the outer joints off the row
    // and the column divided by u.
    let (cm, sm) = match e.trig {
        Trig::Cos => (tm, u),
        Trig::Sin => (u, tm),
    };
    let (stmt, outer) = cx.define(vec![
        ("cr", over(signed(v(at_row(e.row.cos_at.0)), e.row.cos_at.1), u)),
        ("sr", over(signed(v(at_row(e.row.sin_at.0)), e.row.sin_at.1), u)),
        ("cc", over(signed(v(at_col(col.cos_at.0)), col.cos_at.1), u)),
        ("sc", over(signed(v(at_col(col.sin_at.0)), col.sin_at.1), u)),
    ]);
    let normal = vec![
        Stmt::Atan2 {
            var: q(im),
            y: Operand::Var(sm),
            x: Operand::Var(cm),
            assign: true,
        },
        stmt,
        Stmt::Atan2 {
            var: q(ir),
            y: Operand::Var(outer[1]),
            x: Operand::Var(outer[0]),
            assign: true,
        },
        Stmt::Atan2 {
            var: q(ic),
            y: Operand::Var(outer[3]),
            x: Operand::Var(outer[2]),
            assign: true,
        },
    ];
    let mut vector = joints.to_vec();
    vector.extend(qs.iter().copied());
    out.push(Stmt::Roots {
        disc: u2[0],
        tol: 1e-24,
        root: u,
        body: vec![
            Stmt::Declare(qs.clone()),
            Stmt::If {
                cond: le(u2[0], 1e-24),
                then: vec![lined_stmt],
                otherwise: normal,
            },
            Stmt::Push(vector),
        ],
    });
    Ok(out)
}

/// Three parallel axes: joints 5 and 6 from the row of the parallel direction, then the planar
/// problem of joints 3 and 2 at the point on axis 4, and joint 4 off ³T₄.
fn parallel(
    cx: &mut Ctx,
    e: &Euler,
    row: &[Var],
    point: &[Poly; 3],
    single: &crate::kinematics::ik_spatial::orientation::SingleJoint,
    joints: &[Var],
) -> Built<Vec<Stmt>> {
    let j = e.at.1;
    let others: Vec<usize> = (0..3).filter(|c| *c != j).collect();
    let (stmt, tv) = cx.define(vec![
        ("tm", signed(v(row[j]), e.sign)),
        (
            "u5sq",
            Expr::add(vec![square(v(row[others[0]])), square(v(row[others[1]]))]),
        ),
    ]);
    let mut out = vec![stmt];
    let (tm, u2) = (tv[0], tv[1]);
    let u = cx.var("u5");
    let (im, ir) = (index(cx, &e.middle)?, index(cx, &e.row.joint)?);
    let name = |cx: &Ctx, k: usize, t: &str| {
        let n = cx.p.arm.joints[k].name().to_string();
        let digits: String = n.chars().filter(char::is_ascii_digit).collect();
        format!("{t}{digits}")
    };
    let (cmn, smn, crn, srn) = (name(cx, im, "c"), name(cx, im, "s"), name(cx, ir, "c"), name(cx, ir, "s"));
    let cm = cx.var(&cmn);
    let sm = cx.var(&smn);
    let cr = cx.var(&crn);
    let sr = cx.var(&srn);
    let lined_mid = |tau: i64| match e.trig {
        Trig::Cos => vec![(cm, num(tau)), (sm, num(0))],
        Trig::Sin => vec![(cm, num(0)), (sm, num(tau))],
    };
    let mut then = vec![Stmt::If {
        cond: Cond {
            lhs: tm,
            cmp: Cmp::Ge,
            rhs: Operand::Num(0.0),
        },
        then: vec![assign(lined_mid(1))],
        otherwise: vec![assign(lined_mid(-1))],
    }];
    // Lined up: joint 6 free, shown at 0.
    then.push(assign(vec![(cr, num(1)), (sr, num(0))]));
    let (mc, ms) = match e.trig {
        Trig::Cos => (v(tm), v(u)),
        Trig::Sin => (v(u), v(tm)),
    };
    let otherwise = vec![assign(vec![
        (cm, mc),
        (sm, ms),
        (cr, over(signed(v(row[e.row.cos_at.0]), e.row.cos_at.1), u)),
        (sr, over(signed(v(row[e.row.sin_at.0]), e.row.sin_at.1), u)),
    ])];
    let mut body = vec![
        Stmt::Declare(vec![cm, sm, cr, sr]),
        Stmt::If {
            cond: le(u2, 1e-24),
            then,
            otherwise,
        },
    ];
    let (stmt, qm) = cx.solved(im, cm, sm);
    body.push(stmt);
    let (stmt, qr) = cx.solved(ir, cr, sr);
    body.push(stmt);
    // ¹T₄ = (⁰T₁)⁻¹·⁰T₆·(⁴T₆)⁻¹.
    let rs = rotation_symbols();
    let ps = point_symbols();
    let mut t06: M4 = std::array::from_fn(|_| std::array::from_fn(|_| num(0)));
    for i in 0..3 {
        for jj in 0..4 {
            let s = if jj < 3 { rs[i][jj].clone() } else { ps[i].clone() };
            t06[i][jj] = v(cx.sym(&s)?);
        }
    }
    t06[3][3] = num(1);
    let t14 = mat_mul(
        &mat_mul(&cx.links(&[0], true)?, &t06),
        &cx.links(&[4, 5], true)?,
    );
    let mut outs = Vec::new();
    for (i, r) in t14.iter().enumerate().take(3) {
        for (jj, x) in r.iter().enumerate() {
            outs.push((format!("t14_{}{}", i + 1, jj + 1), x.clone()));
        }
    }
    let (stmt, t14v) = cx.define(outs.iter().map(|(n, x)| (n.as_str(), x.clone())).collect());
    body.push(stmt);
    let at14 = |i: usize, jj: usize| -> Expr {
        if i == 3 {
            num(i64::from(jj == 3))
        } else {
            v(t14v[4 * i + jj])
        }
    };
    let vloc = cx.polys(point)?;
    let uexpr: Vec<Expr> = (0..3)
        .map(|i| {
            let mut ts = vec![at14(i, 3)];
            for (jj, x) in vloc.iter().enumerate() {
                ts.push(mul(at14(i, jj), x.clone()));
            }
            Expr::add(ts)
        })
        .collect();
    let (stmt, uv) = cx.define(vec![("u1", uexpr[0].clone()), ("u2", uexpr[1].clone()), ("u3", uexpr[2].clone())]);
    body.push(stmt);
    let mut vector = joints.to_vec();
    let (qm_at, qr_at) = (im, ir);
    let single = single.clone();
    let mut rest = |cx: &mut Ctx, js: &mut Vec<Var>| -> Built<Vec<Stmt>> {
        // ³T₄ = (¹T₃)⁻¹·¹T₄: joint 4 off its entries ±cos q4, ±sin q4.
        let inv = cx.links(&[1, 2], true)?;
        let t34 = |i: usize, jj: usize| -> Expr {
            Expr::add((0..4).map(|l| mul(inv[i][l].clone(), at14(l, jj))).collect())
        };
        let (i, jj, sc) = single.cos_at;
        let (i2, j2, ss) = single.sin_at;
        let (stmt, c4) = cx.define(vec![
            ("c4", signed(t34(i, jj), sc)),
            ("s4", signed(t34(i2, j2), ss)),
        ]);
        let mut out = vec![stmt];
        let k4 = index(cx, &single.q)?;
        let (stmt, q4) = cx.solved(k4, c4[0], c4[1]);
        out.push(stmt);
        let mut all = vec![0; 6];
        for (k, x) in js.iter().enumerate() {
            all[k] = *x;
        }
        all[k4] = q4;
        all[qm_at] = qm;
        all[qr_at] = qr;
        out.push(Stmt::Push(all));
        Ok(out)
    };
    body.extend(arm_joints(cx, &uv, &mut vector, &mut rest)?);
    out.push(Stmt::Roots {
        disc: u2,
        tol: 1e-24,
        root: u,
        body,
    });
    Ok(out)
}

/// The function's documentation: what it takes and returns, and how degenerate poses come back.
fn doc(p: &IkSpatial) -> Vec<String> {
    let arm = &p.arm;
    let names: Vec<&str> = arm.joints.iter().map(|q| q.name()).collect();
    let method = match arm.method {
        Method::SphericalWrist => "a spherical wrist (Pieper's decoupling: the wrist centre from T, joints 1 to 3 from its position, joints 4 to 6 from the wrist's Euler set on ³R₆ = (⁰R₃)ᵀR)",
        Method::ParallelAxes => "three parallel axes (joint 1 from the offset, joints 5 and 6 from the row of the parallel direction, joints 3 and 2 from the planar problem, joint 4 off ³T₄)",
    };
    let mut frames = "T is ⁰T₆ (the table has no base or tool frame)".to_string();
    if !p.ends.is_empty() {
        frames = "T is the tool frame in the world frame, T = base·⁰T₆·tool; the base and tool frames are undone first".into();
    }
    let wrist = match &arm.wrist {
        WristPart::Spherical { euler, .. } => {
            let name = |q: &Symbol| q.name().to_string();
            let col = euler.col.as_ref().map_or_else(String::new, |c| name(&c.joint));
            let at = match euler.trig {
                Trig::Cos => "0 or π, sin = 0",
                Trig::Sin => "±π/2, cos = 0",
            };
            format!(
                "the wrist lined up ({m} = {at}, a {set} wrist): one member of the family, {col} = 0 and {r} from the angle the two turn together by",
                m = name(&euler.middle),
                set = euler.name(),
                r = name(&euler.row.joint)
            )
        }
        WristPart::Parallel { pattern, .. } => format!(
            "the wrist lined up ({} where the axis of joint 6 lies along the parallel axes, so that it turns with them): one member of the family, {} = 0",
            pattern.middle.name(),
            pattern.row.joint.name()
        ),
    };
    vec![
        format!(
            "Every joint vector [{}] that reaches the 4×4 pose T, by the closed form for {method}; {frames}.",
            names.join(", ")
        ),
        "Returns up to 8 vectors in the table's joint order (radians for a revolute joint, a length for a prismatic one), each root taken + then −; none when the pose is out of reach.".into(),
        format!(
            "Degenerate poses give one representative each: {wrist}; the wrist point on axis 1 (joint 1 free): {} = 0; a double root (the elbow stretched, |D| within 1e-12·S^k of 0, S the arm's size) once.",
            arm.joints[0].name()
        ),
    ]
}
