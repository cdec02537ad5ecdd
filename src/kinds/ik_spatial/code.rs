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
use crate::algebra::expr::Expr;
use crate::algebra::symbol::Symbol;
use crate::kinds::common::solver::{Solver, Stmt};
use crate::kinematics::ik_spatial::classify::{Method, WristPart};
use crate::kinematics::ik_spatial::orientation::Trig;
use crate::kinematics::ik_spatial::position::Norm;
use crate::kinematics::ik_spatial::{point_symbols, rotation_symbols, wrist_names, world_point};
use crate::kinds::kind::{ExportFn, ExportTable, Exported};
use crate::solution::SolveError;
use super::code_arm::*;
use super::code_wrist::{parallel, spherical_wrist};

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
