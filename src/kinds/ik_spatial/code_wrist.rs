//! The end of the ik-spatial solver, by the method: the spherical wrist's Euler set on
//! ³R₆ = (⁰R₃)ᵀR, or (three parallel axes) the wrist row for joints 5 and 6, the planar problem
//! for joints 3 and 2, joint 4 off ³T₄.

use crate::algebra::expr::Expr;
use crate::algebra::number::Number;
use crate::algebra::poly::Poly;
use crate::kinds::common::solver::{Cmp, Cond, Operand, Stmt, Var};
use crate::kinematics::ik_spatial::orientation::{Euler, Lined, Trig};
use crate::kinematics::ik_spatial::{point_symbols, rotation_symbols};
use super::code_arm::*;

/// The wrist of a spherical-wrist arm: ³R₆ = (⁰R₃)ᵀ·R read by its Euler set.
pub(super) fn spherical_wrist(cx: &mut Ctx, e: &Euler, lined: &[Lined], joints: &[Var]) -> Built<Vec<Stmt>> {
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
pub(super) fn parallel(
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
